/* foilx surface: the potential U as a 3-D surface and a shaded map with
   contours (Fig. 2), or for several a side by side with the sections x = 0
   (Fig. 11). */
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

#define MAX_A 5

static const char usage_text[] =
    "Usage: foilx surface [--a-list A1,A2,..] [--x LO:HI] [--y LO:HI] [--clip U] [--n N]\n"
    "                     --out FIG [parameters]\n\n"
    "Without --a-list (Fig. 2): U of (1.4) as a 3-D surface seen from two sides and as a\n"
    "shaded map with contours, the critical points marked as black dots. With --a-list\n"
    "(Fig. 11): for each a a surface and, below it, the section by the plane x = 0.\n"
    "U -> -inf at the contact circles: the surface is cut at --clip (default: 4 times the\n"
    "lowest critical value, or -1). Critical points: the certified list of poly_equilibria\n"
    "(or, if undecided, a floating-point search, labelled so).\n"
    "The CSV beside the figure holds the grids of U (a, x, y, U).";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "a-list", "A1,A2,..", "several values of a side by side, with the sections x = 0 (Fig. 11)" },
    { "x", "LO:HI", "range of x (default -5:5)" },
    { "y", "LO:HI", "range of y (default -4:4)" },
    { "clip", "U", "lower cut of the surface (default: automatic)" },
    { "n", "N", "grid points per axis (default 90 for surfaces)" },
    { "out", "FIG", "figure (.png, .svg, .pdf); the CSV beside it" },
    { NULL, NULL, NULL }
};

/* U clipped below at zc (and at zc inside the discs). */
static void clipped(figx_field_t F, const model_d_t M, double zc)
{
    figx_field_set_U(F, M);
    for (int i = 0; i < F->nx; i++)
        for (int j = 0; j < F->ny; j++)
            if (!isfinite(F->z[i][j]) || F->z[i][j] < zc)
                F->z[i][j] = zc;
}

static void surface_panel(const figx_field_t F, double zc, double alt, double az,
                          const dyn_crit_point *pts, int np, const char *lab, double vx0, double vx1,
                          double vy0, double vy1)
{
    plvpor(vx0, vx1, vy0, vy1);
    plwind(-1.0, 1.0, -0.9, 1.5);
    plcol0(1);
    plw3d(1.0, 1.0, 1.0, F->xlo, F->xhi, F->ylo, F->yhi, zc, 0, alt, az);
    /* Two to four U ticks at a 1-2-5 step, in plain decimals (an exponent
       label "(x10^k)" would run into the panel title). */
    double zt = pow(10, floor(log10(-zc / 2)));
    zt *= -zc / 2 > 5 * zt ? 5 : (-zc / 2 > 2 * zt ? 2 : 1);
    plszax(6, 0);
    plbox3("bnstu", "x#dc#u [L]", 0, 0, "bnstu", "y#dc#u [L]", 0, 0, "bnstu", "U [E]", zt, 2);
    plszax(0, 0);
    figx_cmap1_grey(0.95, 0.25);
    PLFLT lev[1] = { 0 };
    plsurf3d(F->xg, F->yg, (PLFLT_MATRIX) F->z, F->nx, F->ny, MAG_COLOR | FACETED * 0, lev, 0);
    plcol0(1);
    for (int k = 0; k < np; k++)
    {
        PLFLT x = pts[k].x, y = pts[k].y, z = pts[k].U;
        plstring3(1, &x, &y, &z, "\xe2\x97\x8f");
    }
    plmtex("t", 0.5, 0.5, 0.5, lab);
}

int cmd_surface(int argc, char **argv)
{
    cli_t c;
    foilx_params_t p;
    fmpq_t q;
    long n;
    int st = cli_parse(c, "surface", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    /* The report reaches standard output only when the command succeeds
       (standard output through foilx_outfile is held until commit). */
    foilx_outfile_t report;
    FILE *so = foilx_outfile_open(report, NULL);
    if (so == NULL)
        return 1;
    foilx_params_init(p);
    fmpq_init(q);
    if (!cli_params(p, c) || !cli_long(&n, c, "n", 90, 4, 2000))
        goto out;
    double w[4], clip = NAN;
    if (!dyn_cli_window(w, c, "-5:5", "-4:4"))
        goto out;
    double xlo = w[0], xhi = w[1], ylo = w[2], yhi = w[3];
    if (cli_has(c, "clip") && (!cli_double(&clip, c, "clip", 0) || !(clip < 0)))
    {
        if (isfinite(clip))
            cli_error(c, "--clip %g must be negative (U < 0 everywhere)", clip);
        goto out;
    }
    const char *fig;
    if (!dyn_cli_figure_with_csv(&fig, c))
        goto out;
    /* The parameter sets: one, or one per a. */
    foilx_params_struct ps[MAX_A];
    const char *atext[MAX_A];
    int na = 0, multi = cli_has(c, "a-list");
    char *abuf[MAX_A] = { NULL };
    if (multi)
    {
        const char *s = cli_str(c, "a-list", "");
        char *item;
        while ((item = cli_list_item(&s)) != NULL)
        {
            if (na == MAX_A)
            {
                cli_error(c, "--a-list: at most %d values", MAX_A);
                free(item);
                for (int k = 0; k < na; k++) { foilx_params_clear(ps + k); free(abuf[k]); }
                goto out;
            }
            abuf[na] = item;
            foilx_params_init(ps + na);
            foilx_params_set(ps + na, p);
            char m2[256];
            double d;
            int ok = cli_value_rational(q, c, "a-list", item) && cli_q_double(&d, c, "a-list", item, q);
            if (ok && (!foilx_params_set_str(ps + na, "a", item) || !foilx_params_validate(ps + na, m2, sizeof m2)))
            {
                cli_error(c, "--a-list: '%s' is not a valid a (positive rational)", cli_show(item));
                ok = 0;
            }
            if (!ok)
            {
                for (int k = 0; k <= na; k++) { foilx_params_clear(ps + k); free(abuf[k]); }
                goto out;
            }
            atext[na] = abuf[na];
            na++;
        }
        if (na == 0)
        {
            cli_error(c, "--a-list: no value given");
            goto out;
        }
    }
    else
    {
        foilx_params_init(ps);
        foilx_params_set(ps, p);
        atext[0] = cli_param_text(c, p, "a");
        na = 1;
    }
    status = 1;
    char msg[512], csvpath[4096], title[512];
    figx_data_path(csvpath, sizeof csvpath, fig, "");
    foilx_outfile_t oc;
    FILE *fc = foilx_outfile_open(oc, csvpath);
    fig_t f;
    int opened = 0;
    if (fc == NULL)
    {
        cli_error(c, "%s: cannot be written (%s)", cli_show(csvpath), strerror(errno));
        status = 2;
        goto clear;
    }
    snprintf(title, sizeof title, "%sq1=%s q2=%s R=%s rho=%s%s", multi ? "" : "U(x, y): ", cli_param_text(c, p, "q1"),
             cli_param_text(c, p, "q2"), cli_param_text(c, p, "R"), cli_param_text(c, p, "rho"), multi ? "; sections x = 0 below" : "");
    if (!multi)
    {
        char t2[600];
        snprintf(t2, sizeof t2, "U(x, y): a=%s q1=%s q2=%s R=%s rho=%s", cli_param_text(c, p, "a"), cli_param_text(c, p, "q1"), cli_param_text(c, p, "q2"), cli_param_text(c, p, "R"), cli_param_text(c, p, "rho"));
        strcpy(title, t2);
    }
    fprintf(fc, "# foilx surface: %s\n", title);
    /* With --a-list: up to two a per row, each a cell with its surface above
       its section, so that the 3-D panels stay readable at the column width
       (four a: 2 x 2 cells on a page 504 x 635 points, within the text height
       of a journal page). */
    int ncol = multi && na > 1 ? 2 : 1, nrow = (na + ncol - 1) / ncol;
    int height = multi ? (int) (FIG_COLUMN_HEIGHT * (0.12 + 0.78 * nrow)) : (int) (FIG_COLUMN_HEIGHT * 1.25);
    if (multi && na == 1)
        height = (int) (FIG_COLUMN_HEIGHT * 1.25);
    if (fig_open(f, fig, FIG_COLUMN_WIDTH, height, msg, sizeof msg) != 0)
    {
        foilx_outfile_abort(oc);
        cli_error(c, "%s", msg);
        goto clear;
    }
    opened = 1;
    pladv(0);
    plschr(0, 0.65);
    fprintf(so, "# foilx surface: %s (exact rationals, rounded to double)\n", title);
    for (int e = 0; e < na; e++)
    {
        model_d_t M;
        model_d_init(M, ps + e);
        dyn_crit_point pts[64];
        int cert;
        char creason[320];
        int np = dyn_crit_find(pts, 64, &cert, creason, sizeof creason, ps + e);
        /* Keep the points inside the drawn box. */
        int m = 0;
        for (int k = 0; k < np; k++)
            if (pts[k].x >= xlo && pts[k].x <= xhi && pts[k].y >= ylo && pts[k].y <= yhi)
                pts[m++] = pts[k];
        np = m;
        double umin = 0;
        for (int k = 0; k < np; k++)
            umin = fmin(umin, pts[k].U);
        double zc = isfinite(clip) ? clip : (np > 0 ? 4 * umin : -1);
        figx_field_t F;
        if (figx_field_init(F, (int) n, (int) n, xlo, xhi, ylo, yhi) != 0)
        {
            cli_error(c, "out of memory");
            goto fail;
        }
        clipped(F, M, zc);
        fprintf(fc, "# a = %s: U clipped below at %.6g; %d critical point(s) in the box (%s)%s%s:", atext[e], zc, np,
                dyn_crit_label(cert), creason[0] ? "; " : "", creason);
        for (int k = 0; k < np; k++)
            fprintf(fc, " (%.12g, %.12g) U=%.12g index %d;", pts[k].x, pts[k].y, pts[k].U, pts[k].index);
        fprintf(fc, "\n");
        fprintf(so, "a = %s: %d critical point(s) in the box (%s)%s%s", atext[e], np, dyn_crit_label(cert),
               creason[0] ? "; " : "", creason);
        for (int k = 0; k < np; k++)
            fprintf(so, " (%.9g, %.9g) U=%.9g index %d;", pts[k].x, pts[k].y, pts[k].U, pts[k].index);
        fprintf(so, "\n");
        if (e == 0)
            fprintf(fc, "a,x,y,U\n");
        for (int i = 0; i < F->nx; i++)
            for (int j = 0; j < F->ny; j++)
            {
                double u = model_d_in_domain(M, F->xg[i], F->yg[j]) ? model_d_U(M, F->xg[i], F->yg[j]) : NAN;
                if (isfinite(u))
                    fprintf(fc, "%s,%.10g,%.10g,%.12g\n", atext[e], F->xg[i], F->yg[j], u);
                else
                    fprintf(fc, "%s,%.10g,%.10g,\n", atext[e], F->xg[i], F->yg[j]);
            }
        if (!multi)
        {
            surface_panel(F, zc, 35, 30, pts, np, "(a) view from azimuth 30 deg", 0.0, 0.5, 0.48, 0.95);
            surface_panel(F, zc, 35, 210, pts, np, "(b) view from azimuth 210 deg", 0.5, 1.0, 0.48, 0.95);
            /* (c) shaded map with contours. */
            figx_field_t G;
            if (figx_field_init(G, 300, 300, xlo, xhi, ylo, yhi) == 0)
            {
                figx_field_set_U(G, M);
                PLFLT lev[16];
                int nl = figx_levels_quantile(lev, 16, G, 0.03, 0.97);
                PLFLT **img;
                plAlloc2dGrid(&img, G->nx, G->ny);
                double lo2 = lev[0], hi2 = 0;
                for (int i = 0; i < G->nx; i++)
                    for (int j = 0; j < G->ny; j++)
                        img[i][j] = isfinite(G->z[i][j]) ? fmax(lo2, G->z[i][j]) : lo2;
                figx_cmap1_grey(0.25, 0.97);
                plcol0(1);
                plvpas(0.08, 0.86, 0.06, 0.44, (yhi - ylo) / (xhi - xlo));
                plwind(xlo, xhi, ylo, yhi);
                plimage((PLFLT_MATRIX) img, G->nx, G->ny, xlo, xhi, ylo, yhi, lo2, hi2, xlo, xhi, ylo, yhi);
                figx_contour(G, lev, nl, 1, 1, 0.6);
                figx_contact_circles(M, 5, 1, 1.5, 1);
                double px[64], py[64];
                for (int k = 0; k < np; k++) { px[k] = pts[k].x; py[k] = pts[k].y; }
                figx_points(np, px, py, 1, 1.0);
                plcol0(1);
                plbox("bcnst", 0, 0, "bcnstv", 0, 0);
                pllab("x#dc#u [L]", "y#dc#u [L]", "");
                plmtex("t", 1.2, 0.5, 0.5, "(c) shaded map with contours (cut below at the lowest contour)");
                figx_colorbar(lo2, hi2, "U [E]");
                plFree2dGrid(img, G->nx, G->ny);
                figx_field_clear(G);
            }
        }
        else
        {
            /* Cell (row, col) of the page below the title strip. */
            double top = 0.955, bottom = 0.015, cw = 1.0 / ncol, ch = (top - bottom) / nrow;
            int row = e / ncol, col = e % ncol;
            double cx0 = col * cw, cx1 = cx0 + cw, cy1 = top - row * ch, cy0 = cy1 - ch;
            char lab[80];
            snprintf(lab, sizeof lab, "(%c) a = %s: surface U(x#dc#u, y#dc#u)", 'a' + e, atext[e]);
            surface_panel(F, zc, 35, 30, pts, np, lab, cx0 + 0.01 * cw, cx1 - 0.01 * cw, cy0 + 0.44 * ch,
                          cy1 - 0.05 * ch);
            /* Section x = 0. */
            enum { NS = 400 };
            PLFLT sy[NS], su[NS];
            int ns = 0;
            double smin = 0;
            for (int k = 0; k < NS; k++)
            {
                double y = ylo + (yhi - ylo) * k / (NS - 1);
                double u = model_d_in_domain(M, 0, y) ? model_d_U(M, 0, y) : NAN;
                sy[k] = y;
                su[k] = isfinite(u) ? fmax(u, zc) : zc;
                ns++;
                smin = fmin(smin, su[k]);
            }
            plcol0(1);
            /* Window: down to twice the lowest critical value on the section
               (or the sampled minimum), so that the critical points show. */
            double cmin = 0;
            for (int k = 0; k < np; k++)
                if (fabs(pts[k].x) < 1e-9)
                    cmin = fmin(cmin, pts[k].U);
            double slo = cmin < 0 ? 2 * cmin : smin;
            for (int k = 0; k < ns; k++)
                su[k] = fmax(su[k], slo);
            plvpor(cx0 + 0.19 * cw, cx1 - 0.05 * cw, cy0 + 0.10 * ch, cy0 + 0.36 * ch);
            plwind(ylo, yhi, slo, 0.05 * fabs(slo));
            /* Plain decimals on the U axis: no "(x10^-2)" above the box,
               where it would run into the surface. */
            plsyax(6, 0);
            plbox("bcnst", 0, 0, "bcnstv", 0, 0);
            plsyax(0, 0);
            plcol0(6);
            plwidth(1.5);
            plline(ns, sy, su);
            plwidth(1);
            double cx[64], cu[64];
            int nc = 0;
            for (int k = 0; k < np; k++)
                if (fabs(pts[k].x) < 1e-9)
                {
                    cx[nc] = pts[k].y;
                    cu[nc++] = pts[k].U;
                }
            figx_points(nc, cx, cu, 1, 1.0);
            plcol0(1);
            pllab("y#dc#u [L]", "U(0, y#dc#u) [E]", "");
            plmtex("t", 1.0, 0.5, 0.5, "section x#dc#u = 0 (dots: critical points)");
        }
        figx_field_clear(F);
    }
    plvpor(0, 1, 0, 1);
    plwind(0, 1, 0, 1);
    plcol0(1);
    plschr(0, 0.75);
    if (multi)
    {
        char ftitle[600];
        snprintf(ftitle, sizeof ftitle, "U of (1.4): q1=%s q2=%s R=%s rho=%s; each surface with its section x = 0 below",
                 cli_param_text(c, p, "q1"), cli_param_text(c, p, "q2"), cli_param_text(c, p, "R"), cli_param_text(c, p, "rho"));
        plmtex("t", -1.2, 0.5, 0.5, ftitle);
    }
    else
        plmtex("t", -1.2, 0.5, 0.5, title);
    opened = 0;
    if (!dyn_cli_commit_figure(f, oc, c, fig, csvpath))
        goto clear;
    fprintf(so, "figure: %s\ncsv: %s\n", fig, csvpath);
    status = 0;
    goto clear;
fail:
    if (opened)
        fig_abort(f);
    foilx_outfile_abort(oc);
clear:
    for (int k = 0; k < na; k++)
    {
        foilx_params_clear(ps + k);
        free(abuf[k]);
    }
out:
    foilx_params_clear(p);
    fmpq_clear(q);
    if (status != 0)
        foilx_outfile_abort(report);
    else if (foilx_outfile_commit(report) != 0)
        status = cli_write_error(c, NULL);
    return status;
}

#include "dyn_reproduce.h"

int reproduce_dyn_surfaces(reproduce_t r)
{
    const char *a2[] = { "surface", "--out", "@/fig2.png", NULL };
    const char *a11[] = { "surface", "--q1", "1", "--q2", "1", "--a-list", "1.2,1.4242136,1.6,2",
                          "--x", "-3:3", "--y", "-3:3", "--out", "@/fig11.png", NULL };
    int st = reproduce_dyn_figure(r, cmd_surface, "fig2.txt", a2, "fig2.png",
                                  "Fig. 2. The surface of the potential (1.4) for the parameters (2.1) "
                                  "(on different sides). Black dots: the critical points (certified list of foilx equilibria, "
                                  "see fig2.txt).",
                                  "fig2.csv", "grid of U (a, x, y, U)");
    int st2 = reproduce_dyn_figure(r, cmd_surface, "fig11.txt", a11, "fig11.png",
                                  "Fig. 11. Surfaces of the potential U for R = 1 and different values of the "
                                  "parameter a and sections formed by the intersection of this surface with the plane "
                                  "x_c = 0 (q1 = q2 = 1, rho = 1; a = 1.4242136 stands for sqrt(2) + 0.01).",
                                  "fig11.csv", "grids of U for each a");
    return st || st2;
}
