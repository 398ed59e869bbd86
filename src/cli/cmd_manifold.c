/* foilx manifold: the invariant set behind Fig. 5's separating curve,
   numerically (dyn_manifold.h): on N horizontal lines of the window, the
   left/right boundary of the rest starts by bisection on the outcome, and,
   independently, the brake point of the periodic orbit through the line by
   Newton; their distance, the orbit's kind, energy and period. Text, JSON,
   CSV, and Fig. 5 with the curve and the orbits drawn over it. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "dyn_basins.h"
#include "dyn_cli.h"
#include "dyn_crit.h"
#include "dyn_manifold.h"
#include "fig.h"
#include "figx_plot.h"
#include "output.h"

static const char usage_text[] =
    "Usage: foilx manifold [--x LO:HI] [--y LO:HI] [--lines N] [--scan N] [--bracket TOL]\n"
    "                      [--json] [--csv FILE] [--out FIG] [--n N] [parameters]\n\n"
    "NUMERICAL (floating point, heuristic): Fig. 5's curve separating the rest starts that\n"
    "fall onto the left and onto the right source, identified. On N lines y = const of\n"
    "the window: the boundary by bisection on the outcome (to --bracket), and the point\n"
    "of the line where a periodic brake orbit turns (p = 0) by Newton: by half-period\n"
    "shooting (kind half-period; for (2.1) Lyapunov orbits of the saddle x centre\n"
    "equilibria) or as a brake orbit symmetric under y -> -y (kind mirror, quarter\n"
    "period). Prints both, their distance,\n"
    "E and the period. --out draws Fig. 5 (basins at --n x --n) with the curve, the\n"
    "boundary points and every few orbits; the CSV of the lines goes beside it.";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "x", "LO:HI", "the x range scanned on each line (default -5:5)" },
    { "y", "LO:HI", "the lines' y range (default -3.9:3.9)" },
    { "lines", "N", "number of lines (default 27, at most 2000)" },
    { "scan", "N", "rest starts scanned per line before bisection (default 200)" },
    { "bracket", "TOL", "bisection width (default 1e-10)" },
    { "tmax", "T", "time limit of each rest start (default 400)" },
    { "n", "N", "basins grid of the figure (default 300)" },
    { "json", NULL, "print JSON instead of text" },
    { "csv", "FILE", "CSV of the lines (- for standard output)" },
    { "out", "FIG", "Fig. 5 with the curve and the orbits (.png/.svg/.pdf); CSV beside it" },
    { NULL, NULL, NULL }
};

static const char *kind_name(int k)
{
    return k == 1 ? "half-period" : k == 2 ? "mirror" : "none";
}

static int draw(const char *path, const model_d_t M, const foilx_params_t p, const dyn_manifold_point_struct *pt,
                int np, const double *w, int n, const char *title, char *msg, size_t len)
{
    dyn_opts_t o;
    dyn_opts_init(o);
    dyn_basins_opts_t bo;
    dyn_basins_opts_init(bo);
    bo->nx = bo->ny = n;
    bo->xlo = -5; bo->xhi = 5; bo->ylo = -4; bo->yhi = 4;
    dyn_basins_t B;
    dyn_basins_init(B);
    if (dyn_basins_compute(B, M, o, bo) != 0)
    {
        snprintf(msg, len, "the basins could not be computed (out of memory?)");
        dyn_basins_clear(B);
        return -1;
    }
    (void) w;
    PLFLT **img;
    plAlloc2dGrid(&img, n, n);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            img[i][j] = B->label[(long) j * n + i];
    fig_t f;
    if (fig_open(f, path, FIG_COLUMN_WIDTH, (int) (0.85 * FIG_COLUMN_WIDTH * 0.8 / 0.70), msg, len) != 0)
    {
        plFree2dGrid(img, n, n);
        dyn_basins_clear(B);
        return -1;
    }
    PLINT r[6] = { 90, 190, 255, 230, 200, 255 }, g[6] = { 90, 190, 255, 140, 0, 255 }, b[6] = { 90, 190, 255, 0, 0, 255 };
    plscmap1n(6);
    plscmap1(r, g, b, 6);
    plschr(0, 0.8);
    figx_frame(bo->xlo, bo->xhi, bo->ylo, bo->yhi, 1, 0.22);
    plimage((PLFLT_MATRIX) img, n, n, bo->xlo, bo->xhi, bo->ylo, bo->yhi, 0, 5, bo->xlo, bo->xhi, bo->ylo, bo->yhi);
    plcol0(1);
    plbox("bcnst", 0, 0, "bcnstv", 0, 0);
    figx_contact_circles(M, 5, 1, 2, 0);
    /* own colours: Lyapunov orbits orange, mirror orbits blue, brake points magenta */
    plscol0(10, 230, 120, 0);
    plscol0(11, 0, 90, 255);
    plscol0(12, 210, 0, 210);
    /* every third orbit, integrated again for drawing */
    dyn_periodic_opts_t so;
    dyn_periodic_opts_init(so);
    for (int k = 0; k < np; k += 3)
    {
        if (!pt[k].kind)
            continue;
        enum { NS = 600 };
        PLFLT x[NS + 1], y[NS + 1];
        double s[4] = { pt[k].x_orbit, pt[k].y, 0, 0 };
        x[0] = s[0]; y[0] = s[1];
        int ok = 1;
        for (int i = 1; i <= NS && ok; i++)
        {
            ok = dyn_periodic_d_flow(s, NULL, NULL, M, s, pt[k].T / NS, so) == 0;
            x[i] = s[0]; y[i] = s[1];
        }
        if (ok)
        {
            plcol0(pt[k].kind == 1 ? 10 : 11);
            plline(NS + 1, x, y);
        }
    }
    /* the brake points of the orbits (the curve) and the bisected boundary points */
    double bx[4096], by[4096], ox[4096], oy[4096];
    int nb = 0, no = 0;
    for (int k = 0; k < np && nb < 4096; k++)
    {
        bx[nb] = pt[k].x_boundary;
        by[nb++] = pt[k].y;
        if (pt[k].kind)
        {
            ox[no] = pt[k].x_orbit;
            oy[no++] = pt[k].y;
        }
    }
    figx_points(nb, bx, by, 1, 0.5);
    figx_points(no, ox, oy, 12, 0.8);
    dyn_crit_point cp[64];
    int cert, nc = dyn_crit_find(cp, 64, &cert, NULL, 0, p);
    double ex[64], ey[64];
    for (int k = 0; k < nc; k++)
    {
        ex[k] = cp[k].x;
        ey[k] = cp[k].y;
    }
    figx_points(nc, ex, ey, 7, 1.0);
    plcol0(1);
    pllab("x#dc#u(0) [L]", "y#dc#u(0) [L]", "");
    plmtex("t", 1.0, 0.5, 0.5, title);
    const char *text[7] = { "falls onto the left source", "falls onto the right source", "boundary by bisection (numerical)",
                            "brake points of periodic orbits (Newton)", "half-period brake orbits (Lyapunov)",
                            "mirror-symmetric brake orbits", cert ? "equilibria (certified)" : "equilibria (floating point)" };
    const char kind[7] = { 'b', 'b', 's', 's', 'l', 'l', 's' };
    const int col[7] = { 2, 4, 1, 12, 10, 11, 7 };
    plscol0(2, 90, 90, 90);
    plscol0(4, 190, 190, 190);
    figx_legend_below(7, text, kind, col, NULL, 2);
    plFree2dGrid(img, n, n);
    dyn_basins_clear(B);
    return figx_close(f, path, msg, len);
}

static void write_csv(FILE *fp, const dyn_manifold_point_struct *pt, int np, const char *hdr)
{
    fputs(hdr, fp);
    fprintf(fp, "y,label_changes,x_boundary,bracket,kind,x_orbit,distance,E,T,residual,other_x,other_y\n");
    for (int k = 0; k < np; k++)
        fprintf(fp, "%.17g,%d,%.17g,%.3e,%s,%.17g,%.3e,%.17g,%.17g,%.3e,%.15g,%.15g\n", pt[k].y, pt[k].nchanges,
                pt[k].x_boundary, pt[k].bracket, kind_name(pt[k].kind), pt[k].x_orbit, pt[k].dist, pt[k].E, pt[k].T,
                pt[k].residual, pt[k].other[0], pt[k].other[1]);
}

/* dyn_cli_write_group's writers */
typedef struct
{
    const model_d_struct *M;
    const foilx_params_struct *p;
    const dyn_manifold_point_struct *pt;
    int np;
    const double *w;
    int n;
    const char *hdr, *title;
}
manifold_out_struct;

static void manifold_write_csv(FILE *fp, void *data)
{
    manifold_out_struct *m = data;
    write_csv(fp, m->pt, m->np, m->hdr);
}

static int manifold_draw(const char *path, void *data, char *msg, size_t len)
{
    manifold_out_struct *m = data;
    return draw(path, m->M, m->p, m->pt, m->np, m->w, m->n, m->title, msg, len);
}

int cmd_manifold(int argc, char **argv)
{
    cli_t c;
    foilx_params_t p;
    long lines, scan, n;
    double w[4], bracket, tmax;
    int st = cli_parse(c, "manifold", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    foilx_params_init(p);
    dyn_manifold_point_struct *pt = NULL;
    if (!cli_params(p, c) || !cli_long(&lines, c, "lines", 27, 1, 2000) || !cli_long(&scan, c, "scan", 200, 2, 100000)
        || !cli_long(&n, c, "n", 300, 16, 2000) || !dyn_cli_number(&bracket, c, "bracket", "1e-10")
        || !dyn_cli_number(&tmax, c, "tmax", "400") || !dyn_cli_window(w, c, "-5:5", "-3.9:3.9"))
        goto out;
    if (!(bracket >= 1e-14 && bracket <= 1e-2))
    {
        cli_error(c, "--bracket %s: must lie in [1e-14, 1e-2]", cli_show(cli_str(c, "bracket", "")));
        goto out;
    }
    if (!(tmax > 0 && tmax <= 1e5))
    {
        cli_error(c, "--tmax %s: must lie in (0, 1e5]", cli_show(cli_str(c, "tmax", "")));
        goto out;
    }
    if (lines * scan > 2000000)
    {
        cli_error(c, "--lines %ld x --scan %ld: more than 2 x 10^6 rest starts (minutes); use fewer", lines, scan);
        goto out;
    }
    const char *fig;
    char csvbuf[4096];
    if (!dyn_cli_figure(&fig, c, 0))
        goto out;
    const char *csv = dyn_cli_csv(csvbuf, sizeof csvbuf, c, fig);
    if (!dyn_cli_outputs(c, fig, csv, cli_has(c, "csv") ? "--csv" : "the CSV beside --out"))
        goto out;
    status = 1;
    model_d_t M;
    model_d_init(M, p);
    dyn_opts_t io;
    dyn_opts_init(io);
    io->tmax = tmax;
    dyn_periodic_opts_t po;
    dyn_periodic_opts_init(po);
    pt = calloc((size_t) lines, sizeof *pt);
    if (pt == NULL)
    {
        cli_error(c, "out of memory");
        goto out;
    }
    double t0 = foilx_wall_seconds(), dmax = 0;
    int nsolved = 0, nmulti = 0, nnone = 0;
    for (long k = 0; k < lines; k++)
    {
        double y = lines == 1 ? 0.5 * (w[2] + w[3]) : w[2] + (w[3] - w[2]) * k / (lines - 1);
        if (dyn_manifold_fig5_line(&pt[k], M, y, w[0], w[1], (int) scan, bracket, io, po) != 0)
            nnone++;
        if (pt[k].kind)
        {
            nsolved++;
            dmax = fmax(dmax, pt[k].dist);
        }
        if (pt[k].nchanges > 1)
            nmulti++;
    }
    /* The other candidate: the stable manifolds of the Lyapunov orbits. For
       a few lines, W^s of the line's orbit, both branches, grown from d and
       d/2: brake points found away from the orbit, and the smallest |p|
       passed (O(d) when the only approaches to p = 0 are the orbit's own
       turning points). */
    enum { NWS = 8 };
    struct { double y, E, pm[2][2]; int nb[2][2]; } ws[NWS];
    int nws = 0;
    {
        dyn_manifold_opts_t mo;
        dyn_manifold_opts_init(mo);
        mo->nu = 100;
        mo->tmax = 300;
        int nk = 0;
        for (long k = 0; k < lines; k++)
            nk += pt[k].kind == 1;
        int every = nk > NWS ? (nk + NWS - 1) / NWS : 1, seen = 0;
        for (long k = 0; k < lines && nws < NWS; k++)
        {
            if (pt[k].kind != 1 || seen++ % every != 0)
                continue;
            dyn_periodic_orbit_struct orb;
            memset(&orb, 0, sizeof orb);
            orb.s[0] = pt[k].x_orbit;
            orb.s[1] = pt[k].y;
            orb.T = pt[k].T;
            if (dyn_periodic_d_measure(&orb, M, NULL, 0, po) != 0 || orb.stable)
                continue;
            ws[nws].y = pt[k].y;
            ws[nws].E = pt[k].E;
            for (int br = 0; br < 2; br++)
                for (int h = 0; h < 2; h++)
                {
                    dyn_manifold_brake_struct b[16];
                    mo->branch = br ? 1 : -1;
                    mo->d = h ? 5e-7 : 1e-6;
                    ws[nws].nb[br][h] = dyn_manifold_orbit_brake(b, 16, &ws[nws].pm[br][h], M, &orb, mo);
                }
            nws++;
        }
    }
    double secs = foilx_wall_seconds() - t0;
    char title[512], hdr[2048];
    snprintf(title, sizeof title, "a=%s q1=%s q2=%s R=%s rho=%s m=%s; p(0) = 0", cli_param_text(c, p, "a"),
             cli_param_text(c, p, "q1"), cli_param_text(c, p, "q2"), cli_param_text(c, p, "R"), cli_param_text(c, p, "rho"),
             cli_param_text(c, p, "m"));
    snprintf(hdr, sizeof hdr,
             "# foilx manifold: NUMERICAL (floating point, not certified); %s\n"
             "# lines y in [%g, %g] (%ld), x scanned on [%g, %g] at %ld rest starts, bisection to %g, tmax %g\n"
             "# kind half-period: brake orbit found by half-period shooting (for (2.1) the Lyapunov orbits of the\n"
             "# saddle x centre equilibria); kind mirror: brake orbit symmetric under y -> -y found by quarter-period\n"
             "# shooting (crossing y = 0 with p_x = 0; for (2.1) above the saddle x saddle energy)\n",
             title, w[2], w[3], lines, w[0], w[1], scan, bracket, tmax);
    manifold_out_struct mw = { M, p, pt, (int) lines, w, (int) n, hdr, title };
    const dyn_cli_writers wr = { manifold_write_csv, NULL, manifold_draw, &mw };
    int wst = dyn_cli_write_group(c, fig, csv, NULL, &wr);
    if (wst != 0)
    {
        status = wst;
        goto out;
    }
    FILE *so = (csv != NULL && !strcmp(csv, "-")) ? stderr : stdout;
    if (cli_has(c, "json"))
    {
        fprintf(so, "{\"command\": \"manifold\", \"numerical\": true, \"certified\": false, \"parameters\": {\"a\": ");
        foilx_json_string(so, cli_param_text(c, p, "a"));
        fprintf(so, ", \"q1\": ");
        foilx_json_string(so, cli_param_text(c, p, "q1"));
        fprintf(so, ", \"q2\": ");
        foilx_json_string(so, cli_param_text(c, p, "q2"));
        fprintf(so, ", \"R\": ");
        foilx_json_string(so, cli_param_text(c, p, "R"));
        fprintf(so, ", \"rho\": ");
        foilx_json_string(so, cli_param_text(c, p, "rho"));
        fprintf(so, ", \"m\": ");
        foilx_json_string(so, cli_param_text(c, p, "m"));
        fprintf(so, "},\n  \"bracket\": %.3e, \"max_distance\": %.3e, \"solved\": %d, \"lines\": %ld, "
                    "\"lines_with_several_changes\": %d, \"seconds\": %.3f,\n",
                bracket, dmax, nsolved, lines, nmulti, secs);
        fprintf(so, "  \"stable_manifolds\": [");
        for (int i = 0; i < nws; i++)
            fprintf(so, "%s{\"y\": %.10g, \"E\": %.12g, \"brake_points\": [%d, %d, %d, %d], \"min_p\": [%.3e, %.3e, %.3e, %.3e]}",
                    i ? ", " : "", ws[i].y, ws[i].E, ws[i].nb[0][0], ws[i].nb[0][1], ws[i].nb[1][0], ws[i].nb[1][1],
                    ws[i].pm[0][0], ws[i].pm[0][1], ws[i].pm[1][0], ws[i].pm[1][1]);
        fprintf(so, "],\n  \"points\": [\n");
        for (long k = 0; k < lines; k++)
            fprintf(so, "    {\"y\": %.17g, \"label_changes\": %d, \"x_boundary\": %.17g, \"bracket\": %.3e, \"kind\": \"%s\", "
                        "\"x_orbit\": %.17g, \"distance\": %.3e, \"E\": %.17g, \"T\": %.17g}%s\n",
                    pt[k].y, pt[k].nchanges, pt[k].x_boundary, pt[k].bracket, kind_name(pt[k].kind), pt[k].x_orbit,
                    pt[k].dist, pt[k].E, pt[k].T, k + 1 < lines ? "," : "");
        fprintf(so, "  ]}\n");
    }
    else
    {
        fputs(hdr, so);
        fprintf(so, "%10s %3s %20s %9s %8s %20s %9s %16s %12s\n", "y", "chg", "x boundary", "bracket", "kind", "x orbit",
                "distance", "E", "T");
        for (long k = 0; k < lines; k++)
            fprintf(so, "%10.6f %3d %20.15f %9.2e %8s %20.15f %9.2e %16.12f %12.6f\n", pt[k].y, pt[k].nchanges,
                    pt[k].x_boundary, pt[k].bracket, kind_name(pt[k].kind), pt[k].x_orbit, pt[k].dist, pt[k].E, pt[k].T);
        fprintf(so, "lines: %ld; brake orbit found on %d; largest distance boundary - brake point: %.3e (bracket %.1e)\n",
                lines, nsolved, dmax, bracket);
        fprintf(so, "lines with more than one left/right change on the scan: %d; lines without a change: %d\n", nmulti, nnone);
        fprintf(so, "stable manifolds of the Lyapunov orbits (grown from d = 1e-6 and d/2 along the monodromy's\n"
                    "stable eigenvector, backwards for t <= 300; brake points = zeros of the tangential momentum at\n"
                    "the minima of |p|; min |p| proportional to d = only the orbit's own turning points approached):\n");
        for (int i = 0; i < nws; i++)
            for (int br = 0; br < 2; br++)
                fprintf(so, "  y %9.5f E %.10f branch %+d: brake points %d, %d; min |p| %.3e (d), %.3e (d/2), ratio %.3f\n",
                        ws[i].y, ws[i].E, br ? 1 : -1, ws[i].nb[br][0], ws[i].nb[br][1], ws[i].pm[br][0], ws[i].pm[br][1],
                        ws[i].pm[br][0] / ws[i].pm[br][1]);
        fprintf(so, "time: %.2f s\n", secs);
        if (fig) fprintf(so, "figure: %s\n", fig);
        if (csv && strcmp(csv, "-")) fprintf(so, "csv: %s\n", csv);
    }
    status = 0;
out:
    free(pt);
    foilx_params_clear(p);
    return status;
}
