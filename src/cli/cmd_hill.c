/* foilx hill: Hill regions U < E (Fig. 4). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "dyn_crit.h"
#include "fig.h"
#include "figx_plot.h"
#include "dyn_cli.h"
#include "output.h"

#define MAX_E 9

static const char usage_text[] =
    "Usage: foilx hill [--E E1,E2,...] [--x LO:HI] [--y LO:HI] [--n N] --out FIG [parameters]\n\n"
    "Draws the Hill regions U < E (grey; the motion with energy E stays there) for\n"
    "several energies, one panel each, with the contact circles and the critical points\n"
    "of U. Without --E the energies are chosen at and between the critical values of U\n"
    "(plus one below all and one between the largest and 0) and printed. The critical\n"
    "points are the certified complete list of poly_equilibria (foilx equilibria); if that\n"
    "is undecided, a floating-point search, labelled so. The CSV beside the figure holds\n"
    "the grid of U.";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "E", "E1,E2,..", "energies (default: at and between the critical values of U)" },
    { "x", "LO:HI", "range of x (default -5:5)" },
    { "y", "LO:HI", "range of y (default -4:4)" },
    { "n", "N", "grid points per axis (default 300)" },
    { "out", "FIG", "figure (.png, .svg, .pdf); the CSV beside it" },
    { NULL, NULL, NULL }
};

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *) a, y = *(const double *) b;
    return (x > y) - (x < y);
}

int cmd_hill(int argc, char **argv)
{
    cli_t c;
    foilx_params_t p;
    fmpq_t q;
    long n;
    double E[MAX_E];
    const char *why[MAX_E];
    int nE = 0;
    int st = cli_parse(c, "hill", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    foilx_params_init(p);
    fmpq_init(q);
    if (!cli_params(p, c) || !cli_long(&n, c, "n", 300, 2, 4000))
        goto out;
    double w[4];
    if (!dyn_cli_window(w, c, "-5:5", "-4:4"))
        goto out;
    double xlo = w[0], xhi = w[1], ylo = w[2], yhi = w[3];
    const char *fig;
    if (!dyn_cli_figure_with_csv(&fig, c))
        goto out;
    if (cli_has(c, "E"))
    {
        const char *s = cli_str(c, "E", "");
        char *item;
        while ((item = cli_list_item(&s)) != NULL)
        {
            int ok = 0;
            if (nE == MAX_E)
                cli_error(c, "--E: at most 9 energies");
            else
                ok = cli_value_rational(q, c, "E", item) && cli_q_double(E + nE, c, "E", item, q);
            free(item);
            if (!ok)
                goto out;
            why[nE++] = "given";
        }
        if (nE == 0)
        {
            cli_error(c, "--E: no energy given");
            goto out;
        }
    }
    model_d_t M;
    model_d_init(M, p);
    dyn_crit_point pts[64];
    int cert;
    char creason[320];
    int np = dyn_crit_find(pts, 64, &cert, creason, sizeof creason, p);
    double cv[64];
    int ncv = 0;
    for (int k = 0; k < np; k++)
    {
        int dup = 0;
        for (int l = 0; l < ncv; l++)
            dup |= fabs(cv[l] - pts[k].U) <= 1e-12 * fabs(pts[k].U);
        if (!dup)
            cv[ncv++] = pts[k].U;
    }
    qsort(cv, ncv, sizeof(double), cmp_d);
    if (nE == 0)
    {
        if (ncv == 0)
        {
            E[nE] = -0.1; why[nE++] = "no critical point found";
            E[nE] = -0.01; why[nE++] = "no critical point found";
        }
        else
        {
            E[nE] = 1.5 * cv[0]; why[nE++] = "below every critical value";
            for (int l = 0; l < ncv && nE < MAX_E - 2; l++)
            {
                E[nE] = cv[l]; why[nE++] = "at a critical value";
                if (l + 1 < ncv)
                {
                    E[nE] = 0.5 * (cv[l] + cv[l + 1]); why[nE++] = "between critical values";
                }
            }
            E[nE] = 0.5 * cv[ncv - 1]; why[nE++] = "between the largest critical value and 0";
        }
    }
    figx_field_t F;
    char msg[512], csvpath[4096];
    figx_data_path(csvpath, sizeof csvpath, fig, "");
    if (figx_field_init(F, (int) n, (int) n, xlo, xhi, ylo, yhi) != 0)
    {
        cli_error(c, "out of memory");
        status = 1;
        goto out;
    }
    figx_field_set_U(F, M);
    status = 1;
    foilx_outfile_t oc;
    FILE *fc = foilx_outfile_open(oc, csvpath);
    if (fc == NULL)
    {
        figx_field_clear(F);
        cli_error(c, "%s: cannot be written (%s)", cli_show(csvpath), strerror(errno));
        status = 2;
        goto out;
    }
    char title[512];
    snprintf(title, sizeof title, "Hill regions U < E: a=%s q1=%s q2=%s R=%s rho=%s", cli_param_text(c, p, "a"),
             cli_param_text(c, p, "q1"), cli_param_text(c, p, "q2"), cli_param_text(c, p, "R"), cli_param_text(c, p, "rho"));
    fprintf(fc, "# foilx hill: %s\n", title);
    for (int k = 0; k < np; k++)
        fprintf(fc, "# critical point (%s): (%.15g, %.15g), U = %.15g, Morse index %d\n",
                dyn_crit_label(cert), pts[k].x, pts[k].y, pts[k].U, pts[k].index);
    if (creason[0])
        fprintf(fc, "# %s\n", creason);
    for (int e = 0; e < nE; e++)
        fprintf(fc, "# E%d = %.15g (%s)\n", e + 1, E[e], why[e]);
    fprintf(fc, "x,y,U\n");
    for (int i = 0; i < F->nx; i++)
        for (int j = 0; j < F->ny; j++)
        {
            if (isfinite(F->z[i][j]))
                fprintf(fc, "%.10g,%.10g,%.12g\n", F->xg[i], F->yg[j], F->z[i][j]);
            else
                fprintf(fc, "%.10g,%.10g,\n", F->xg[i], F->yg[j]);
        }
    int ncol = nE <= 2 ? nE : nE <= 4 ? 2 : 3, nrow = (nE + ncol - 1) / ncol;
    double aspect = (yhi - ylo) / (xhi - xlo);
    int height = (int) (FIG_COLUMN_WIDTH * aspect * nrow / ncol * 1.05 + 70);
    fig_t f;
    if (fig_open(f, fig, FIG_COLUMN_WIDTH, height, msg, sizeof msg) != 0)
    {
        figx_field_clear(F);
        foilx_outfile_abort(oc);
        cli_error(c, "%s", msg);
        goto out;
    }
    pladv(0);
    plschr(0, 0.7);
    PLFLT **img;
    plAlloc2dGrid(&img, F->nx, F->ny);
    PLINT r[2] = { 255, 170 }, g[2] = { 255, 170 }, b[2] = { 255, 170 };
    double top = 1 - 40.0 / height, bottom = 0.08;
    double ph = (top - bottom) / nrow, pw = 0.92 / ncol;
    for (int e = 0; e < nE; e++)
    {
        int row = e / ncol, col = e % ncol;
        double vx0 = 0.06 + col * pw + 0.02, vx1 = 0.06 + (col + 1) * pw - 0.01;
        double vy1 = top - row * ph - 0.035, vy0 = top - (row + 1) * ph + 0.03;
        plscmap1n(2);
        plscmap1(r, g, b, 2);
        plcol0(1);
        plvpas(vx0, vx1, vy0, vy1, aspect);
        plwind(xlo, xhi, ylo, yhi);
        for (int i = 0; i < F->nx; i++)
            for (int j = 0; j < F->ny; j++)
                img[i][j] = isfinite(F->z[i][j]) && F->z[i][j] < E[e] ? 1 : 0;
        plimage((PLFLT_MATRIX) img, F->nx, F->ny, xlo, xhi, ylo, yhi, 0, 1, xlo, xhi, ylo, yhi);
        PLFLT lev = E[e];
        figx_contour(F, &lev, 1, 1, 1, 1);
        figx_contact_circles(M, 5, 1, 1.5, 1);
        double px[64], py[64];
        for (int k = 0; k < np; k++)
        {
            px[k] = pts[k].x;
            py[k] = pts[k].y;
        }
        figx_points(np, px, py, 1, 0.8);
        plcol0(1);
        plbox("bcnst", 0, 0, "bcnstv", 0, 0);
        char lab[96];
        snprintf(lab, sizeof lab, "(%c) E = %.5g", 'a' + e, E[e]);
        plmtex("t", 0.6, 0.5, 0.5, lab);
        if (row == nrow - 1)
            plmtex("b", 3.4, 0.5, 0.5, "x#dc#u [L]");
        if (col == 0)
            plmtex("l", 3.0, 0.5, 0.5, "y#dc#u [L]");
    }
    plFree2dGrid(img, F->nx, F->ny);
    const char *key = cert ? "grey: U < E; black line: U = E; dots: the critical points (certified complete list); red: contact circles"
                           : "grey: U < E; black line: U = E; dots: critical points (floating point, not certified); red: contact circles";
    int free_cell = nE % ncol != 0;
    if (free_cell)
    {
        /* The key as a legend in the empty last cell, readable at the
           column width (the line under the title is small). */
        int row = nrow - 1, col = ncol - 1;
        plvpor(0.06 + col * pw + 0.02, 0.06 + (col + 1) * pw - 0.01, top - (row + 1) * ph + 0.03,
               top - row * ph - 0.035);
        plwind(0, 1, 0, 1);
        const char *text[4] = { "U < E (grey)", "U = E", cert ? "critical points (certified)" : "critical points (not certified)",
                                "contact circles (2.2)" };
        const char kind[4] = { 'b', 'l', 's', 'l' };
        const int kcol[4] = { 4, 1, 1, 5 };
        plscol0(4, 170, 170, 170);  /* the grey of the regions */
        figx_legend(4, text, kind, kcol, NULL, PL_POSITION_TOP | PL_POSITION_LEFT);
    }
    plvpor(0, 1, 0, 1);
    plwind(0, 1, 0, 1);
    plcol0(1);
    plschr(0, 0.75);
    plmtex("t", -1.3, 0.5, 0.5, title);
    if (!free_cell)
    {
        plschr(0, 0.6);
        plmtex("t", -3.0, 0.5, 0.5, key);
    }
    figx_field_clear(F);
    if (!dyn_cli_commit_figure(f, oc, c, fig, csvpath))
        goto out;
    printf("# foilx hill: %s (exact rationals, rounded to double)\n", title);
    for (int k = 0; k < np; k++)
        printf("critical point (%s): (%.12g, %.12g), U = %.12g, Morse index %d\n",
               dyn_crit_label(cert), pts[k].x, pts[k].y, pts[k].U, pts[k].index);
    if (creason[0])
        printf("%s\n", creason);
    for (int e = 0; e < nE; e++)
        printf("E%d = %.12g (%s)\n", e + 1, E[e], why[e]);
    printf("figure: %s\ncsv: %s\n", fig, csvpath);
    status = 0;
out:
    foilx_params_clear(p);
    fmpq_clear(q);
    return status;
}

#include "dyn_reproduce.h"

int reproduce_dyn_hill(reproduce_t r)
{
    const char *a4[] = { "hill", "--n", "300", "--out", "@/fig4.png", NULL };
    int st = reproduce_dyn_figure(r, cmd_hill, "fig4.txt", a4, "fig4.png",
                                  "Fig. 4. The Hill regions with parameters (2.1) and different E (the paper "
                                  "gives no values: energies at and between the critical values of U, listed below).",
                                  "fig4.csv", "grid of U and the energies used");
    return st;
}
