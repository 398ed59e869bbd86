/* foilx portrait: phase portraits as level sets of H: the invariant line
   y = p_y = 0, system (2.4) (Fig. 3), and the reduced dipole system (3.3)
   (Fig. 13). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "dyn_crit.h"
#include "dyn_dipole.h"
#include "dipole.h"
#include "dyn_cli.h"
#include "fig.h"
#include "figx_plot.h"
#include "output.h"

#define MAX_K 4

static const char usage_text[] =
    "Usage: foilx portrait [--line | --dipole [--k K1,K2,..]] [--x LO:HI] [--p LO:HI] [--n N]\n"
    "                      [--out FIG] [parameters]\n\n"
    "--line (default): the phase portrait of the motion on the invariant line y = p_y = 0\n"
    "(2.4) in (x, p_x), drawn as level sets of H = p_x^2/(2 mu) + U(x, 0); the fixed\n"
    "points (the equilibria on y = 0 of the certified list of poly_equilibria) are red dots and\n"
    "the separatrices through them are the level sets of H at their energies (thick);\n"
    "the contact boundaries x = -+a -+ R are red dashed lines.\n"
    "--dipole: the reduced system (3.3) of the foil and a dipole of strength M = --q1\n"
    "(default 1) on the level K = k of the angular momentum, in (r, p_r): level sets of\n"
    "H_k = p_r^2/(2 mu) + k^2/(2 mu r^2) + U_0(r), with U_0 derived from (1.4) as the limit\n"
    "q1 = -q2 = M/(2a), a -> 0 (see notes/dynamics.md); one panel per k.\n"
    "--out writes the figure and its CSV (grid of H) beside it.";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "line", NULL, "portrait of the invariant line (2.4) (Fig. 3; default)" },
    { "dipole", NULL, "portrait of the reduced dipole system (3.3) (Fig. 13)" },
    { "k", "K1,K2,..", "angular momenta for --dipole (default 0,1)" },
    { "x", "LO:HI", "range of x (--line, default -6:6) or r (--dipole, default R:4R)" },
    { "p", "LO:HI", "range of the momentum (default -5:5 for --line, -3:3 for --dipole)" },
    { "n", "N", "grid points per axis (default 400)" },
    { "out", "FIG", "figure (.png, .svg, .pdf); its CSV beside it" },
    { NULL, NULL, NULL }
};

static void draw_vline(double x, double lo, double hi, int col, int sty)
{
    PLFLT px[2] = { x, x }, py[2] = { lo, hi };
    plcol0(col);
    pllsty(sty);
    plwidth(1.5);
    plline(2, px, py);
    pllsty(1);
    plwidth(1);
}

/* Level sets of F plus the separatrix levels sep (thick black) (dipole). */
static void draw_levels(const figx_field_t F, const double *sep, int nsep)
{
    PLFLT lev[24];
    int nl = figx_levels_quantile(lev, 24, F, 0.02, 0.98);
    figx_contour(F, lev, nl, 3, 1, 1);
    for (int s = 0; s < nsep; s++)
    {
        PLFLT l = sep[s];
        figx_contour(F, &l, 1, 1, 1, 2.5);
    }
}

static void csv_grid(FILE *fp, const figx_field_t F, const char *xn, const char *pn, const char *hn, double k, int with_k)
{
    for (int i = 0; i < F->nx; i++)
        for (int j = 0; j < F->ny; j++)
        {
            if (with_k)
                fprintf(fp, "%g,", k);
            if (isfinite(F->z[i][j]))
                fprintf(fp, "%.10g,%.10g,%.12g\n", F->xg[i], F->yg[j], F->z[i][j]);
            else
                fprintf(fp, "%.10g,%.10g,\n", F->xg[i], F->yg[j]);
        }
    (void) xn; (void) pn; (void) hn;
}

int cmd_portrait(int argc, char **argv)
{
    cli_t c;
    foilx_params_t p;
    fmpq_t lo, hi, q;
    long n;
    int st = cli_parse(c, "portrait", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    /* The report reaches standard output only when the command succeeds
       (standard output through foilx_outfile is held until commit). */
    foilx_outfile_t report;
    FILE *so = foilx_outfile_open(report, NULL);
    if (so == NULL)
        return 1;
    foilx_params_init(p);
    fmpq_init(lo); fmpq_init(hi); fmpq_init(q);
    int dipole = cli_has(c, "dipole");
    if (dipole && cli_has(c, "line"))
    {
        cli_error(c, "--line and --dipole exclude each other");
        goto out;
    }
    if (dipole && !cli_has(c, "q1"))
        foilx_params_set_str(p, "q1", "1");  /* dipole strength M = 1 by default (3.6) */
    if (!cli_params(p, c) || !cli_long(&n, c, "n", 400, 2, 5000))
        goto out;
    if (dipole && fmpq_is_zero(p->q1))
    {
        cli_error(c, "--q1 0: the dipole strength M must be non-zero");
        goto out;
    }
    const char *fig = cli_str(c, "out", NULL);
    if (fig == NULL)
    {
        cli_error(c, "--out FIG is required (the portrait is a figure)");
        goto out;
    }
    char msg[512], csvpath[4096], title[512];
    if (fig_device_for_path(fig) == NULL)
    {
        cli_error(c, "--out '%s': unsupported figure format (use .png, .svg or .pdf)", cli_show(fig));
        goto out;
    }
    figx_data_path(csvpath, sizeof csvpath, fig, "");
    if (!dyn_cli_outputs(c, fig, csvpath, "the CSV beside --out"))
        goto out;
    model_d_t M;
    model_d_init(M, p);
    double xlo, xhi, plo, phi;
    char def[64];
    snprintf(def, sizeof def, "%s", dipole ? "-3:3" : "-5:5");
    if (!cli_range_d(&plo, &phi, c, "p", def))
        goto out;
    if (dipole)
    {
        if (cli_has(c, "x"))
        {
            if (!cli_range_d(&xlo, &xhi, c, "x", NULL))
                goto out;
        }
        else
        {
            xlo = M->R;
            xhi = 4 * M->R;
        }
        if (xlo < M->R)
            xlo = M->R;
        if (!(xhi > xlo))
        {
            cli_error(c, "--x: the range of r must reach beyond R = %g", M->R);
            goto out;
        }
    }
    else
    {
        if (!cli_range_d(&xlo, &xhi, c, "x", "-6:6"))
            goto out;
    }
    foilx_outfile_t oc;
    FILE *fc = foilx_outfile_open(oc, csvpath);
    if (fc == NULL)
    {
        cli_error(c, "%s: cannot be written (%s)", cli_show(csvpath), strerror(errno));
        goto out;
    }
    status = 1;
    fig_t f;
    if (!dipole)
    {
        figx_field_t F;
        if (figx_field_init(F, (int) n, (int) n, xlo, xhi, plo, phi) != 0)
        {
            foilx_outfile_abort(oc);
            cli_error(c, "out of memory");
            goto out;
        }
        for (int i = 0; i < F->nx; i++)
        {
            double x = F->xg[i];
            double U = model_d_in_domain(M, x, 0) ? model_d_U(M, x, 0) : NAN;
            for (int j = 0; j < F->ny; j++)
                F->z[i][j] = F->yg[j] * F->yg[j] / (2 * M->mu) + U;
        }
        /* Fixed points of (2.4): the equilibria on the axis y = 0, from the
           certified list (floating-point zeros of U_x(x, 0) if undecided). */
        double xs[16], Hs[16];
        dyn_crit_point pts[64];
        int cert, nfix = 0;
        char creason[320];
        int np = dyn_crit_find(pts, 64, &cert, creason, sizeof creason, p);
        if (cert)
        {
            for (int k = 0; k < np && nfix < 16; k++)
                if (pts[k].y == 0 && pts[k].yrad == 0 && pts[k].x > xlo && pts[k].x < xhi)
                    xs[nfix++] = pts[k].x;
        }
        else
            nfix = dyn_crit_d_line(xs, 16, M, xlo, xhi, 20000);
        for (int k = 0; k < nfix; k++)
            Hs[k] = model_d_U(M, xs[k], 0);
        snprintf(title, sizeof title, "invariant line (2.4): a=%s q1=%s q2=%s R=%s rho=%s m=%s",
                 cli_param_text(c, p, "a"), cli_param_text(c, p, "q1"), cli_param_text(c, p, "q2"), cli_param_text(c, p, "R"), cli_param_text(c, p, "rho"), cli_param_text(c, p, "m"));
        fprintf(fc, "# foilx portrait --line: %s\n# H = p_x^2/(2 mu) + U(x, 0), mu = %.17g\n", title, M->mu);
        for (int k = 0; k < nfix; k++)
            fprintf(fc, "# fixed point (%s): x* = %.15g, H* = %.15g\n", dyn_crit_label(cert), xs[k], Hs[k]);
        fprintf(fc, "x,p_x,H\n");
        csv_grid(fc, F, "x", "p_x", "H", 0, 0);
        if (fig_open(f, fig, FIG_COLUMN_WIDTH, FIG_COLUMN_HEIGHT, msg, sizeof msg) != 0)
        {
            figx_field_clear(F);
            foilx_outfile_abort(oc);
            cli_error(c, "%s", msg);
            goto out;
        }
        plschr(0, 0.8);
        figx_frame(xlo, xhi, plo, phi, 0, 0.25);
        pllab("x#dc#u [L]", "p#dx#u [M L/T]", "");
        plmtex("t", 1.0, 0.5, 0.5, title);
        /* One field per interval of (2.4)'s domain, so that no contour is
           drawn along a contact boundary; common levels. */
        PLFLT lev[24];
        int nl = figx_levels_quantile(lev, 24, F, 0.02, 0.98);
        double edges[6] = { -HUGE_VAL, -M->a - M->R, -M->a + M->R, M->a - M->R, M->a + M->R, HUGE_VAL };
        for (int e = 0; e < 6; e += 2)
        {
            double L = fmax(xlo, edges[e]), Rr = fmin(xhi, edges[e + 1]);
            if (e == 2 && !(M->a > M->R))
                continue;
            double eps = 1e-4 * (xhi - xlo);
            if (isfinite(edges[e])) L = fmax(L, edges[e] + eps);
            if (isfinite(edges[e + 1])) Rr = fmin(Rr, edges[e + 1] - eps);
            if (!(Rr > L))
                continue;
            figx_field_t G;
            int ni = (int) fmax(16, n * (Rr - L) / (xhi - xlo));
            if (figx_field_init(G, ni, (int) n, L, Rr, plo, phi) != 0)
                continue;
            for (int i = 0; i < G->nx; i++)
            {
                double U = model_d_U(M, G->xg[i], 0);
                for (int j = 0; j < G->ny; j++)
                    G->z[i][j] = G->yg[j] * G->yg[j] / (2 * M->mu) + U;
            }
            figx_contour(G, lev, nl, 3, 1, 1);
            for (int k = 0; k < nfix; k++)
                if (xs[k] > L && xs[k] < Rr)
                {
                    PLFLT l = Hs[k];
                    figx_contour(G, &l, 1, 1, 1, 2.5);
                }
            figx_field_clear(G);
        }
        for (int e = 1; e < 5; e++)
            if (edges[e] > xlo && edges[e] < xhi && (M->a > M->R || e == 1 || e == 4))
                draw_vline(edges[e], plo, phi, 5, 2);
        figx_points(nfix, xs, (double[16]) { 0 }, 5, 1.2);
        const char *text[4] = { "level sets of H", "separatrices (H = H* of the fixed point)",
                                "contact with a source", cert ? "fixed point (x*, 0), certified" : "fixed point (x*, 0), floating point" };
        const char kind[4] = { 'l', 'l', 'l', 's' };
        const int col[4] = { 3, 1, 5, 5 }, sty[4] = { 1, 1, 2, 1 };
        figx_legend_below(4, text, kind, col, sty, 2);
        figx_field_clear(F);
        fprintf(so, "# foilx portrait --line: %s\n", title);
        for (int k = 0; k < nfix; k++)
            fprintf(so, "fixed point (%s): x* = %.15g, H* = U(x*, 0) = %.15g\n", dyn_crit_label(cert), xs[k], Hs[k]);
        if (creason[0])
            fprintf(so, "%s\n", creason);
    }
    else
    {
        double ks[MAX_K];
        fmpq ksq[MAX_K];
        int nk = 0;
        const char *s = cli_str(c, "k", "0,1");
        char *item;
        while ((item = cli_list_item(&s)) != NULL)
        {
            int ok = 0;
            if (nk == MAX_K)
                cli_error(c, "--k: at most 4 values");
            else
                ok = cli_value_rational(q, c, "k", item) && cli_q_double(ks + nk, c, "k", item, q);
            free(item);
            if (!ok)
            {
                foilx_outfile_abort(oc);
                for (int e = 0; e < nk; e++)
                    fmpq_clear(ksq + e);
                status = 2;
                goto out;
            }
            fmpq_init(ksq + nk);
            fmpq_set(ksq + nk, q);
            nk++;
        }
        /* U_0 from the exact derivation of src/dipole.h (the continuation
           module); dyn_dipole (the numerical limit a = 2^-40 of (1.4) in
           balls) is the independent cross-check printed beside it. */
        dipole_t DX;
        if (!dipole_init(DX, p->q1, p->R, p->rho, p->m))
        {
            dipole_clear(DX);
            for (int e = 0; e < nk; e++) fmpq_clear(ksq + e);
            foilx_outfile_abort(oc);
            cli_error(c, "the exact derivation of the dipole limit failed its identity checks");
            goto out;
        }
        dyn_dipole_t D;
        dyn_dipole_init(D, p, 40, 256);
        /* U_0 on the r grid, once. */
        figx_field_t F;
        double r0 = xlo + 1e-3 * (xhi - xlo);  /* first node just outside the contact r = R */
        if (figx_field_init(F, (int) n, (int) n, r0, xhi, plo, phi) != 0)
        {
            dyn_dipole_clear(D);
            dipole_clear(DX);
            for (int e = 0; e < nk; e++) fmpq_clear(ksq + e);
            foilx_outfile_abort(oc);
            cli_error(c, "out of memory");
            goto out;
        }
        double *U0 = malloc(F->nx * sizeof(double)), cross = 0;
        for (int i = 0; i < F->nx; i++)
        {
            double Ulim;
            U0[i] = dipole_d_U(DX, F->xg[i], 0);
            dyn_dipole_U(&Ulim, NULL, D, F->xg[i], 0);
            cross = fmax(cross, fabs(Ulim - U0[i]) / fabs(U0[i]));
        }
        snprintf(title, sizeof title, "dipole (3.3): M=%s R=%s rho=%s m=%s", cli_param_text(c, p, "q1"), cli_param_text(c, p, "R"),
                 cli_param_text(c, p, "rho"), cli_param_text(c, p, "m"));
        fprintf(fc, "# foilx portrait --dipole: %s; U_0 = the limit a -> 0 of (1.4) with q1 = -q2 = M/(2a), derived\n"
                    "# exactly (src/dipole.h); largest relative difference from (1.4) evaluated at a = 2^-40: %.2e\n"
                    "# H_k = p_r^2/(2 mu) + k^2/(2 mu r^2) + U_0(r), mu = %.17g\n", title, cross, D->mu);
        if (fig_open(f, fig, FIG_COLUMN_WIDTH, (int) (FIG_COLUMN_HEIGHT * (nk > 1 ? 0.85 : 1.0)), msg, sizeof msg) != 0)
        {
            free(U0);
            figx_field_clear(F);
            dyn_dipole_clear(D);
            dipole_clear(DX);
            for (int e = 0; e < nk; e++) fmpq_clear(ksq + e);
            foilx_outfile_abort(oc);
            cli_error(c, "%s", msg);
            goto out;
        }
        pladv(0);
        plschr(0, 0.8);
        fprintf(so, "# foilx portrait --dipole: %s (exact rationals, rounded to double)\n", title);
        for (int kk = 0; kk < nk; kk++)
        {
            double k = ks[kk];
            for (int i = 0; i < F->nx; i++)
                for (int j = 0; j < F->ny; j++)
                    F->z[i][j] = F->yg[j] * F->yg[j] / (2 * D->mu) + k * k / (2 * D->mu * F->xg[i] * F->xg[i]) + U0[i];
            /* The fixed point, certified by dipole_arb_orbit. */
            double rs[8], Hs[8];
            int nfix = 0;
            dipole_orbit_t orb;
            dipole_orbit_init(orb);
            dipole_arb_orbit(orb, DX, ksq + kk, 60, 4096);
            char cert[256];
            if (orb->status == DIPOLE_ORBIT_CERTIFIED)
            {
                char *mid, *rad;
                foilx_arb_get_strs(&mid, &rad, orb->r, 17);
                rs[0] = arf_get_d(arb_midref(orb->r), ARF_RND_NEAR);
                Hs[0] = ks[kk] * ks[kk] / (2 * D->mu * rs[0] * rs[0]) + dipole_d_U(DX, rs[0], 0);
                nfix = rs[0] < xhi ? 1 : 0;
                snprintf(cert, sizeof cert, "certified: exactly one fixed point, r* = %s +/- %s (%s), H* = %.15g",
                         mid, rad, dipole_orbit_type_name(orb->type), Hs[0]);
                flint_free(mid);
                flint_free(rad);
            }
            else if (orb->status == DIPOLE_ORBIT_NONE)
                snprintf(cert, sizeof cert, "certified: no fixed point with r > R");
            else
                snprintf(cert, sizeof cert, "undecided: %s", orb->reason);
            dipole_orbit_clear(orb);
            fprintf(fc, "# k = %g: %s\n", k, cert);
            fprintf(so, "k = %g: %s\n", k, cert);
            double w = 0.88 / nk;
            figx_frame_at(xlo, xhi, plo, phi, 0.08 + kk * w + (kk ? 0.05 : 0), 0.08 + (kk + 1) * w - 0.01,
                          0.34, 0.90);
            /* One p_r label: the panels share the window (a second would
               run into the left panel). */
            pllab("r [L]", kk == 0 ? "p#dr#u [M L/T]" : "", "");
            char sub[64];
            snprintf(sub, sizeof sub, "(%c) k = %g", 'a' + kk, k);
            plmtex("t", 1.0, 0.5, 0.5, sub);
            draw_levels(F, Hs, nfix);
            draw_vline(M->R, plo, phi, 5, 2);
            figx_points(nfix, rs, (double[8]) { 0 }, 5, 1.2);
            if (kk == 0)
            {
                fprintf(fc, "k,r,p_r,H\n");
            }
            csv_grid(fc, F, "r", "p_r", "H", k, 1);
        }
        plvpor(0.09, 0.95, 0.34, 0.90);
        plwind(0, 1, 0, 1);
        plcol0(1);
        plmtex("t", 2.2, 0.5, 0.5, title);
        {
            const char *text[4] = { "level sets of H#dk#u", "separatrices (H#dk#u = H*)", "contact r = R",
                                    "fixed point (certified)" };
            const char kind[4] = { 'l', 'l', 'l', 's' };
            const int col[4] = { 3, 1, 5, 5 }, sty[4] = { 1, 1, 2, 1 };
            /* Two columns below the panels (one column was cramped: the
               subscripts ran into the next line). */
            plvpor(0.09, 0.95, 0.30, 0.90);
            plwind(0, 1, 0, 1);
            figx_legend_below(4, text, kind, col, sty, 2);
        }
        free(U0);
        figx_field_clear(F);
        dyn_dipole_clear(D);
        dipole_clear(DX);
        for (int e = 0; e < nk; e++)
            fmpq_clear(ksq + e);
    }
    if (!dyn_cli_commit_figure(f, oc, c, fig, csvpath))
        goto out;
    fprintf(so, "figure: %s\ncsv: %s\n", fig, csvpath);
    status = 0;
out:
    foilx_params_clear(p);
    fmpq_clear(lo); fmpq_clear(hi); fmpq_clear(q);
    if (status != 0)
        foilx_outfile_abort(report);
    else if (foilx_outfile_commit(report) != 0)
        status = cli_write_error(c, NULL);
    return status;
}

#include "dyn_reproduce.h"

int reproduce_dyn_portraits(reproduce_t r)
{
    const char *a3[] = { "portrait", "--line", "--n", "400", "--out", "@/fig3.png", NULL };
    const char *a13[] = { "portrait", "--dipole", "--k", "0,1", "--n", "300", "--out", "@/fig13.png", NULL };
    int st = reproduce_dyn_figure(r, cmd_portrait, "fig3.txt", a3, "fig3.png",
                                  "Fig. 3. Phase portrait of the system (2.4) for the parameters (2.1), m = 1. "
                                  "Red dashed: contact of the foil with a source; red dot: the fixed point (x*, 0) "
                                  "(certified, see fig3.txt); thick: the separatrices H = H*.",
                                  "fig3.csv", "grid of H(x, p_x)");
    int st2 = reproduce_dyn_figure(r, cmd_portrait, "fig13.txt", a13, "fig13.png",
                                  "Fig. 13. Phase portraits of the system (3.3) with the parameters (3.6) "
                                  "M = R = m = rho = 1: (a) k = 0, (b) k = 1. Red dot: the unstable fixed point (certified "
                                  "enclosure by dipole_arb_orbit).",
                                  "fig13.csv", "grids of H_k(r, p_r)");
    return st || st2;
}
