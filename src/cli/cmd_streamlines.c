/* foilx streamlines: the flow around the foil held at a position (an
   equilibrium for Figs. 9, 12), from the complex potential of section 1
   with u = 0. */
#include <errno.h>
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "dyn_cli.h"
#include "dyn_flow.h"
#include "fig.h"
#include "figx_plot.h"
#include "output.h"

static const char usage_text[] =
    "Usage: foilx streamlines --xc X --yc Y [--lines N] [--x LO:HI] [--y LO:HI] --out FIG\n"
    "                         [parameters]\n\n"
    "Streamlines of the fluid with the foil at rest at (xc, yc) (at an equilibrium of U\n"
    "for Figs. 9, 12), from the complex potential of section 1 with u = 0 (built by the\n"
    "circle theorem, see notes/dynamics.md). The streamlines are traced in floating point\n"
    "from seeds around the sources, N per unit |q| (equal flux). Prints the largest\n"
    "normal velocity on the foil's boundary relative to the speed there (the boundary is\n"
    "a streamline: this is zero up to rounding). The CSV beside the figure holds the\n"
    "traced points (line, x, y).";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "xc", "X", "x of the foil's centre" },
    { "yc", "Y", "y of the foil's centre" },
    { "lines", "N", "streamlines per unit |q| (default 12)" },
    { "x", "LO:HI", "range of x (default -4:4)" },
    { "y", "LO:HI", "range of y (default -3:3)" },
    { "out", "FIG", "figure (.png, .svg, .pdf); the CSV beside it" },
    { NULL, NULL, NULL }
};

/* max over the boundary of |u . n| / |u| (where |u| is not tiny). */
static double boundary_check(const dyn_flow_t F, int n)
{
    double worst = 0, umax = 0;
    for (int k = 0; k < n; k++)
    {
        double complex e = cexp(I * 2 * M_PI * (k + 0.5) / n);
        umax = fmax(umax, cabs(dyn_flow_dw(F, F->zc + F->R * e)));
    }
    for (int k = 0; k < n; k++)
    {
        double complex e = cexp(I * 2 * M_PI * (k + 0.5) / n), z = F->zc + F->R * e;
        double complex dw = dyn_flow_dw(F, z);
        /* normal velocity u.n = Re(w'(z) (z - zc)) / R */
        worst = fmax(worst, fabs(creal(dw * e)) / umax);
    }
    return worst;
}

int cmd_streamlines(int argc, char **argv)
{
    cli_t c;
    foilx_params_t p;
    long nl;
    double xc, yc;
    int st = cli_parse(c, "streamlines", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    foilx_params_init(p);
    if (!cli_params(p, c) || !cli_long(&nl, c, "lines", 12, 1, 1000))
        goto out;
    if (!cli_has(c, "xc") || !cli_has(c, "yc"))
    {
        cli_error(c, "--xc and --yc are required (the foil's position)");
        goto out;
    }
    if (!dyn_cli_number(&xc, c, "xc", NULL) || !dyn_cli_number(&yc, c, "yc", NULL))
        goto out;
    double w[4];
    if (!dyn_cli_window(w, c, "-4:4", "-3:3"))
        goto out;
    double xlo = w[0], xhi = w[1], ylo = w[2], yhi = w[3];
    const char *fig;
    if (!dyn_cli_figure_with_csv(&fig, c))
        goto out;
    model_d_t M;
    model_d_init(M, p);
    if (!model_d_in_domain(M, xc, yc))
    {
        cli_error(c, "foil centre (%s, %s) is inside a contact disc: a source would be inside the foil",
                  cli_show(cli_str(c, "xc", "")), cli_show(cli_str(c, "yc", "")));
        goto out;
    }
    status = 1;
    dyn_flow_t F;
    dyn_flow_init(F, M, xc, yc);
    double check = boundary_check(F, 720);
    double g[2];
    model_d_eval(NULL, g, NULL, M, xc, yc);
    char csvpath[4096], msg[512], title[512];
    figx_data_path(csvpath, sizeof csvpath, fig, "");
    foilx_outfile_t oc;
    FILE *fc = foilx_outfile_open(oc, csvpath);
    if (fc == NULL)
    {
        cli_error(c, "%s: cannot be written (%s)", cli_show(csvpath), strerror(errno));
        status = 2;
        goto out;
    }
    snprintf(title, sizeof title, "a=%s q1=%s q2=%s R=%s; foil at (%s, %s)", cli_param_text(c, p, "a"), cli_param_text(c, p, "q1"),
             cli_param_text(c, p, "q2"), cli_param_text(c, p, "R"), cli_str(c, "xc", ""), cli_str(c, "yc", ""));
    fprintf(fc, "# foilx streamlines: %s; |grad U| there = %.3e; max |u.n|/max|u| on the boundary = %.3e\n",
            title, hypot(g[0], g[1]), check);
    fprintf(fc, "line,x,y\n");
    fig_t f;
    double aspect = (yhi - ylo) / (xhi - xlo);
    if (fig_open(f, fig, FIG_COLUMN_WIDTH, (int) (FIG_COLUMN_WIDTH * aspect * 0.9 + 40), msg, sizeof msg) != 0)
    {
        foilx_outfile_abort(oc);
        cli_error(c, "%s", msg);
        goto out;
    }
    plschr(0, 0.8);
    figx_frame(xlo, xhi, ylo, yhi, 1, 0.10);
    pllab("x [L]", "y [L]", "");
    plmtex("t", 1.0, 0.5, 0.5, title);
    enum { NMAX = 20000 };
    double *xs = malloc(2 * NMAX * sizeof(double)), *ys = xs + NMAX;
    double h = 0.004 * fmax(xhi - xlo, yhi - ylo), eps = 0.02 * M->R;
    double src[2] = { -M->a, M->a }, qs[2] = { M->q1, M->q2 };
    int line = 0;
    plcol0(6);
    for (int s = 0; s < 2 && xs; s++)
    {
        if (qs[s] == 0)
            continue;
        int nseeds = (int) ceil(nl * fabs(qs[s]));
        int dir = qs[s] > 0 ? 1 : -1;
        for (int k = 0; k < nseeds; k++)
        {
            double t = 2 * M_PI * (k + 0.5) / nseeds;
            double complex z0 = src[s] + eps * cexp(I * t);
            if (cabs(z0 - F->zc) <= M->R)
                continue;
            int m = dyn_flow_trace(xs, ys, NMAX, F, z0, dir, h, xlo - 1, xhi + 1, ylo - 1, yhi + 1, 0.5 * eps);
            if (m < 2)
                continue;
            /* A line traced back from a sink that started at a source was
               drawn from that source already. */
            if (dir < 0)
            {
                int dup = 0;
                for (int o2 = 0; o2 < 2; o2++)
                    dup |= qs[o2] > 0 && hypot(xs[m - 1] - src[o2], ys[m - 1]) < eps;
                if (dup)
                    continue;
            }
            plline(m, xs, ys);
            for (int i = 0; i < m; i++)
                fprintf(fc, "%d,%.8g,%.8g\n", line, xs[i], ys[i]);
            line++;
        }
    }
    free(xs);
    /* The foil (grey disc) and the sources. */
    {
        enum { N = 181 };
        PLFLT cx[N], cy[N];
        for (int k = 0; k < N; k++)
        {
            cx[k] = xc + M->R * cos(2 * M_PI * k / (N - 1));
            cy[k] = yc + M->R * sin(2 * M_PI * k / (N - 1));
        }
        plcol0(4);
        plfill(N, cx, cy);
        plcol0(1);
        plwidth(2);
        plline(N, cx, cy);
        plwidth(1);
        double sx[2] = { -M->a, M->a }, sy[2] = { 0, 0 };
        figx_points(2, sx, sy, 5, 1.0);
    }
    const char *text[3] = { "streamlines", "foil", M->q1 * M->q2 < 0 ? "source and sink" : "sources" };
    const char kind[3] = { 'l', 'b', 's' };
    const int col[3] = { 6, 4, 5 };
    figx_legend(3, text, kind, col, NULL, PL_POSITION_TOP | PL_POSITION_RIGHT);
    if (!dyn_cli_commit_figure(f, oc, c, fig, csvpath))
        goto out;
    printf("# foilx streamlines: %s (exact rationals, rounded to double)\n", title);
    printf("|grad U| at the foil's centre: %.3e (an equilibrium when ~0)\n", hypot(g[0], g[1]));
    printf("boundary is a streamline: max |u.n| / max |u| on |z - zc| = R: %.3e\n", check);
    printf("%d streamlines\nfigure: %s\ncsv: %s\n", line, fig, csvpath);
    status = 0;
out:
    foilx_params_clear(p);
    return status;
}

#include "dyn_reproduce.h"
#include "dyn_crit.h"

int reproduce_dyn_streamlines(reproduce_t r)
{
    int st = 0;
    const char *a9a[] = { "streamlines", "--a", "2", "--q1", "1", "--q2", "1", "--xc", "0", "--yc", "0",
                          "--out", "@/fig9a.png", NULL };
    if (reproduce_dyn_figure(r, cmd_streamlines, "fig9a.txt", a9a, "fig9a.png",
                             "Fig. 9 (a). Equilibrium (0, 0) of the foil, R = 1, q1 = q2 = 1, a = 2, "
                             "with streamlines.",
                             NULL, NULL) != 0)
        st = 1;
    /* (b), (c): a = sqrt(2) + 0.01, here the rational 1.4242136; the
       equilibria on x = 0 with y > 0, from the certified list (midpoints of
       the boxes, passed on as decimals). */
    foilx_params_t p;
    foilx_params_init(p);
    foilx_params_set_str(p, "a", "1.4242136");
    foilx_params_set_str(p, "q1", "1");
    foilx_params_set_str(p, "q2", "1");
    model_d_t M;
    model_d_init(M, p);
    dyn_crit_point pts[32];
    int cert;
    int np = dyn_crit_find(pts, 32, &cert, NULL, 0, p);
    double ys[2];
    int ny = 0;
    for (int k = 0; k < np && ny < 2; k++)
        if (fabs(pts[k].x) <= pts[k].xrad + 1e-300 && pts[k].y > 0)
            ys[ny++] = pts[k].y;
    foilx_params_clear(p);
    (void) M;
    if (ny == 2 && cert)
    {
        /* (b) the upper point sqrt(R^2 + ...), (c) the lower sqrt(R^2 - ...) */
        double yb = ys[0] > ys[1] ? ys[0] : ys[1], yc = ys[0] > ys[1] ? ys[1] : ys[0];
        char b[64], c[64];
        snprintf(b, sizeof b, "%.17g", yb);
        snprintf(c, sizeof c, "%.17g", yc);
        const char *a9b[] = { "streamlines", "--a", "1.4242136", "--q1", "1", "--q2", "1", "--xc", "0", "--yc", b,
                              "--x", "-3.5:3.5", "--y", "-2.5:3.5", "--out", "@/fig9b.png", NULL };
        const char *a9c[] = { "streamlines", "--a", "1.4242136", "--q1", "1", "--q2", "1", "--xc", "0", "--yc", c,
                              "--x", "-3.5:3.5", "--y", "-2.5:3.5", "--out", "@/fig9c.png", NULL };
        if (reproduce_dyn_figure(r, cmd_streamlines, "fig9b.txt", a9b, "fig9b.png",
                                 "Fig. 9 (b). Equilibrium (0, sqrt(R^2 + sqrt(a^4 - 2R^2a^2))) for "
                                 "a = sqrt(2) + 0.01 (here 1.4242136), with streamlines (position: midpoint of the certified box).",
                                 NULL, NULL) != 0)
            st = 1;
        if (reproduce_dyn_figure(r, cmd_streamlines, "fig9c.txt", a9c, "fig9c.png",
                                 "Fig. 9 (c). Equilibrium (0, sqrt(R^2 - sqrt(a^4 - 2R^2a^2))) for "
                                 "a = sqrt(2) + 0.01 (here 1.4242136), with streamlines.",
                                 NULL, NULL) != 0)
            st = 1;
    }
    else
    {
        reproduce_add_text(r, "Fig. 9 (b), (c): the two equilibria on x = 0, y > 0 were not certified (%d found).", ny);
        st = 1;
    }
    const char *a12[] = { "streamlines", "--a", "2", "--q1", "1", "--q2", "-1", "--xc", "0", "--yc", "0",
                          "--out", "@/fig12.png", NULL };
    if (reproduce_dyn_figure(r, cmd_streamlines, "fig12.txt", a12, "fig12.png",
                             "Fig. 12. Equilibrium point (0, 0) of a foil of radius R = 1, q1 = -q2 = 1, "
                             "a = 2, together with streamlines.",
                             NULL, NULL) != 0)
        st = 1;
    return st;
}
