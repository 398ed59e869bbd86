/* foilx boundary: basin boundaries of Figs. 5, 6 as curves (issue 11):
   bisection on the outcome along transversals, continuation along the
   curve; text, JSON, CSV and an overlay on the basins image. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "dyn_basins.h"
#include "dyn_boundary.h"
#include "dyn_cli.h"
#include "dyn_crit.h"
#include "fig.h"
#include "figx_plot.h"
#include "output.h"

static const char usage_text[] =
    "Usage: foilx boundary [--y Y | --y LO:HI] [--x LO:HI] [--init rest|aimed] [--V V]\n"
    "                      [--tol TOL] [--no-check] [--format text|json|csv] [--csv FILE]\n"
    "                      [--out FIG [--n N]] [continuation options] [parameters] [integrator options]\n\n"
    "Traces the boundary between the basins of Figs. 5, 6 (the outcomes falls-left, falls-right,\n"
    "escapes of the trajectory from the initial position) as points found by bisection on the\n"
    "outcome (HEURISTIC floating-point integration, see foilx orbit). Each point is a bracket\n"
    "[lo, hi] whose ends carry the two labels; the ends are re-integrated with three check\n"
    "integrators (the stepper at tolerances 1e-10 and 1e-13, and rkck at 1e-12) and, if they\n"
    "disagree, the bisection steps back to the smallest bracket whose ends all agree\n"
    "(status backed-off; the achieved width is reported). --tol 0 bisects to double\n"
    "resolution first: the width reported then measures how close to the boundary the labels\n"
    "are still trustworthy.\n"
    "--y Y (one number): every crossing of the line y = Y inside --x (samples --nscan);\n"
    "otherwise --y LO:HI is the window and the curves through the crossings of the seed lines\n"
    "(--seed-y, default 5 lines across the window) are continued in both directions.\n"
    "--out draws the curves over the basins image (.png/.svg/.pdf, grid --n) and writes the\n"
    "points' CSV beside it. Columns in notes/dynamics.md. Exit status 1 if a point is untrusted.";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "x", "LO:HI", "range of x (default -5:5)" },
    { "y", "Y|LO:HI", "the line y = Y, or the window's y range (default -4:4)" },
    { "init", "KIND", "rest (p = 0, Fig. 5) or aimed (speed V at the origin, Fig. 6)" },
    { "V", "V", "initial speed for --init aimed (default 1.5)" },
    { "tol", "TOL", "bracket width to reach (default 1e-9; 0: to double resolution)" },
    { "no-check", NULL, "do not confirm the end labels with the check integrators" },
    { "nscan", "N", "samples along a line (default 400)" },
    { "seed-y", "Y1,Y2,..", "seed lines of the continuation (default at 1/2, 1/4, 3/4, 1/8, 7/8 of the height)" },
    { "h0", "H", "first continuation step (default 0.005 x the window's diagonal)" },
    { "hmin", "H", "smallest step (default 1e-5 x diagonal)" },
    { "hmax", "H", "largest step (default 0.02 x diagonal)" },
    { "max-turn", "RAD", "largest turn of the curve per step (default 0.3)" },
    { "max-points", "N", "points per branch (default 4000)" },
    { "no-early", NULL, "no early classification by the proven capture annuli" },
    { "no-progress", NULL, "no progress reports (a bar on a terminal, else a line every 10 s)" },
    DYN_CLI_OPTS,
    { "format", "FMT", "text (default), json or csv on standard output" },
    { "csv", "FILE", "CSV of the points (- for standard output)" },
    { "out", "FIG", "the curves over the basins image (.png, .svg, .pdf); CSV beside it" },
    { "n", "N", "basins grid N x N for --out (default 200)" },
    { NULL, NULL, NULL }
};

static const char *label_name(int l)
{
    return l == DYN_LABEL_FORBIDDEN ? "in-disc" : dyn_outcome_name((dyn_outcome) l);
}

/* An equilibrium of the certified list checked against the boundary: the
   crossing of y = y_e between x_e - r and x_e + r. */
typedef struct
{
    dyn_crit_point e;
    int crosses;          /* 1: the labels at x_e -+ r differ and were bisected */
    dyn_boundary_point pt;
    double dist;          /* |crossing - x_e| (NaN if none) */
}
eq_check;

static int check_equilibria(eq_check *eq, int max, int *cert, const model_d_t M, const foilx_params_t p,
                            const dyn_opts_t o, const dyn_boundary_opts_t bo)
{
    dyn_crit_point pts[64];
    int np = dyn_crit_find(pts, 64, cert, NULL, 0, p), n = 0;
    double r = 1e-3 * hypot(bo->xhi - bo->xlo, bo->yhi - bo->ylo);
    for (int k = 0; k < np && n < max; k++)
    {
        if (pts[k].x < bo->xlo || pts[k].x > bo->xhi || pts[k].y < bo->ylo || pts[k].y > bo->yhi)
            continue;
        eq_check *q = eq + n++;
        q->e = pts[k];
        q->dist = NAN;
        double a[2] = { pts[k].x - r, pts[k].y }, b[2] = { pts[k].x + r, pts[k].y };
        q->crosses = dyn_boundary_segment(&q->pt, M, o, bo, a, b) == 1;
        if (q->crosses)
            q->dist = fabs(q->pt.x - pts[k].x);
    }
    return n;
}

static int curve_of(const dyn_boundary_t B, long k)
{
    return B->nbranch > 0 ? B->branch[B->pt[k].branch].seed : (int) k;
}

static void write_csv(FILE *fp, const dyn_boundary_t B, const char *hdr)
{
    fputs(hdr, fp);
    fprintf(fp, "index,curve,branch,x,y,x_lo,y_lo,x_hi,y_hi,width,label_lo,label_hi,trusted,status,t_lo,t_hi,nevals,label_third\n");
    for (long k = 0; k < B->n; k++)
    {
        const dyn_boundary_point *q = B->pt + k;
        fprintf(fp, "%ld,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.3e,%s,%s,%d,%s,%.9g,%.9g,%ld,%s\n", k,
                curve_of(B, k), q->branch, q->x, q->y, q->lo[0], q->lo[1], q->hi[0], q->hi[1], q->width,
                label_name(q->label_lo), label_name(q->label_hi), q->trusted,
                dyn_bnd_status_name((dyn_bnd_status) q->status), q->t_lo, q->t_hi, q->nevals,
                q->label_third >= 0 ? label_name(q->label_third) : "");
    }
}

static void json_num(FILE *fp, const char *key, double v, int last)
{
    if (isfinite(v))
        fprintf(fp, "\"%s\": \"%.17g\"%s", key, v, last ? "" : ", ");
    else
        fprintf(fp, "\"%s\": null%s", key, last ? "" : ", ");
}

static void write_json(FILE *fp, const dyn_boundary_t B, const cli_t c, const foilx_params_t p,
                       const dyn_opts_t o, const dyn_boundary_opts_t bo, int line, double Y,
                       const eq_check *eq, int neq, int cert)
{
    fprintf(fp, "{\n  \"computation\": \"heuristic (floating-point integration, GSL)\",\n");
    fprintf(fp, "  \"mode\": \"%s\",\n", line ? "line" : "trace");
    fprintf(fp, "  \"parameters\": {\"a\": \"%s\", \"q1\": \"%s\", \"q2\": \"%s\", \"R\": \"%s\", \"rho\": \"%s\", \"m\": \"%s\"},\n",
            cli_param_text(c, p, "a"), cli_param_text(c, p, "q1"), cli_param_text(c, p, "q2"),
            cli_param_text(c, p, "R"), cli_param_text(c, p, "rho"), cli_param_text(c, p, "m"));
    fprintf(fp, "  \"init\": \"%s\", ", bo->init == DYN_INIT_AIMED ? "aimed" : "rest");
    json_num(fp, "V", bo->init == DYN_INIT_AIMED ? bo->V : NAN, 1);
    fprintf(fp, ",\n  \"window\": {");
    json_num(fp, "xlo", bo->xlo, 0); json_num(fp, "xhi", bo->xhi, 0);
    json_num(fp, "ylo", bo->ylo, 0); json_num(fp, "yhi", bo->yhi, 1);
    fprintf(fp, "},\n  ");
    if (line)
        json_num(fp, "line_y", Y, 0);
    else
    {
        fprintf(fp, "\"seed_y\": [");
        static const double frac[5] = { 0.5, 0.25, 0.75, 0.125, 0.875 };
        for (int i = 0; i < (bo->nseed ? bo->nseed : 5); i++)
            fprintf(fp, "%s\"%.17g\"", i ? ", " : "", bo->nseed ? bo->seed_y[i] : bo->ylo + frac[i] * (bo->yhi - bo->ylo));
        fprintf(fp, "], ");
    }
    (void) Y;
    json_num(fp, "tol", bo->tol, 1);
    fprintf(fp, ",\n  \"integrator\": {\"stepper\": \"%s\", ", o->stepper);
    json_num(fp, "epsabs", o->epsabs, 0); json_num(fp, "epsrel", o->epsrel, 0);
    json_num(fp, "tmax", o->tmax, 0); json_num(fp, "contact_gap", o->contact_gap, 1);
    fprintf(fp, "},\n  \"checks\": [");
    for (int i = 0; i < NDYN_BOUNDARY_CHECKS && bo->check; i++)
    {
        dyn_boundary_check ck = dyn_boundary_check_get(o->stepper, i);
        fprintf(fp, "%s{\"stepper\": \"%s\", \"eps\": \"%g\"}", i ? ", " : "", ck.stepper, ck.eps);
    }
    fprintf(fp, "],\n  \"summary\": {\"points\": %ld, \"trusted\": %ld, ", B->n, B->ntrusted);
    json_num(fp, "max_width", B->max_width, 0);
    json_num(fp, "max_time", B->max_time, 0);
    json_num(fp, "max_drift", B->max_drift, 0);
    fprintf(fp, "\"trajectories\": %ld, ", B->nevals);
    json_num(fp, "seconds", B->seconds, 1);
    fprintf(fp, "},\n  \"branches\": [");
    for (int q = 0; q < B->nbranch; q++)
    {
        fprintf(fp, "%s\n    {\"curve\": %d, \"dir\": %d, \"first\": %ld, \"n\": %ld, \"end\": ", q ? "," : "",
                B->branch[q].seed, B->branch[q].dir, B->branch[q].first, B->branch[q].n);
        foilx_json_string(fp, B->branch[q].end);
        fprintf(fp, "}");
    }
    fprintf(fp, "%s],\n  \"equilibria\": [", B->nbranch ? "\n  " : "");
    for (int k = 0; k < neq; k++)
    {
        fprintf(fp, "%s\n    {", k ? "," : "");
        json_num(fp, "x", eq[k].e.x, 0);
        json_num(fp, "y", eq[k].e.y, 0);
        fprintf(fp, "\"certified\": %s, \"on_boundary\": %s, ", cert ? "true" : "false",
                eq[k].crosses ? "true" : "false");
        json_num(fp, "crossing_x", eq[k].crosses ? eq[k].pt.x : NAN, 0);
        json_num(fp, "crossing_width", eq[k].crosses ? eq[k].pt.width : NAN, 0);
        json_num(fp, "distance", eq[k].dist, 1);
        fprintf(fp, "}");
    }
    fprintf(fp, "%s],\n  \"points\": [", neq ? "\n  " : "");
    for (long k = 0; k < B->n; k++)
    {
        const dyn_boundary_point *q = B->pt + k;
        fprintf(fp, "%s\n    {\"curve\": %d, \"branch\": %d, ", k ? "," : "", curve_of(B, k), q->branch);
        json_num(fp, "x", q->x, 0); json_num(fp, "y", q->y, 0);
        json_num(fp, "x_lo", q->lo[0], 0); json_num(fp, "y_lo", q->lo[1], 0);
        json_num(fp, "x_hi", q->hi[0], 0); json_num(fp, "y_hi", q->hi[1], 0);
        json_num(fp, "width", q->width, 0);
        fprintf(fp, "\"label_lo\": \"%s\", \"label_hi\": \"%s\", \"trusted\": %d, \"status\": \"%s\", ",
                label_name(q->label_lo), label_name(q->label_hi), q->trusted,
                dyn_bnd_status_name((dyn_bnd_status) q->status));
        json_num(fp, "t_lo", q->t_lo, 0); json_num(fp, "t_hi", q->t_hi, 0);
        fprintf(fp, "\"label_third\": ");
        foilx_json_string(fp, q->label_third >= 0 ? label_name(q->label_third) : "");
        fprintf(fp, "}");
    }
    fprintf(fp, "%s]\n}\n", B->n ? "\n  " : "");
}

static int draw(const char *path, const model_d_t M, const dyn_basins_t G, const dyn_basins_opts_t go,
                const dyn_boundary_t B, const eq_check *eq, int neq, int cert, const char *title,
                char *msg, size_t len)
{
    fig_t f;
    if (figx_basins_open(f, path, G->label, G->nx, G->ny, go->xlo, go->xhi, go->ylo, go->yhi, msg, len) != 0)
        return -1;
    figx_contact_circles(M, 5, 1, 2, 0);
    /* The traced curves: one polyline per run of points of one curve. */
    plscol0(3, 0, 70, 200);
    plcol0(3);
    plwidth(2);
    long k0 = 0;
    for (long k = 1; k <= B->n; k++)
        if (k == B->n || curve_of(B, k) != curve_of(B, k0) || B->nbranch == 0)
        {
            long m = k - k0;
            if (m >= 2)
            {
                PLFLT *xs = malloc(m * sizeof(PLFLT)), *ys = malloc(m * sizeof(PLFLT));
                if (xs && ys)
                {
                    for (long i = 0; i < m; i++)
                    {
                        xs[i] = B->pt[k0 + i].x;
                        ys[i] = B->pt[k0 + i].y;
                    }
                    plline((PLINT) m, xs, ys);
                }
                free(xs);
                free(ys);
            }
            k0 = k;
        }
    plwidth(1);
    if (B->nbranch == 0 && B->n > 0)
    {
        double *xs = malloc(B->n * sizeof(double)), *ys = malloc(B->n * sizeof(double));
        if (xs && ys)
        {
            for (long i = 0; i < B->n; i++)
            {
                xs[i] = B->pt[i].x;
                ys[i] = B->pt[i].y;
            }
            figx_points((int) B->n, xs, ys, 3, 0.6);
        }
        free(xs);
        free(ys);
    }
    double ex[64], ey[64];
    for (int k = 0; k < neq; k++)
    {
        ex[k] = eq[k].e.x;
        ey[k] = eq[k].e.y;
    }
    figx_points(neq, ex, ey, 7, 1.0);
    plcol0(1);
    plbox("bcnst", 0, 0, "bcnstv", 0, 0);
    pllab("x#dc#u(0) [L]", "y#dc#u(0) [L]", "");
    plmtex("t", 1.0, 0.5, 0.5, title);
    const char *text[7] = { "falls onto the left source", "falls onto the right source", "escapes to infinity (white)",
                            "undecided (time limit)", "contact circles (2.2)", "traced boundary (bisection)",
                            cert ? "equilibria (certified)" : "equilibria (floating point)" };
    const char kind[7] = { 'b', 'b', 'b', 'b', 'l', 'l', 's' };
    const int col[7] = { 2, 4, 0, 8, 5, 3, 7 };
    const int show[7] = { G->count[0] != 0, G->count[1] != 0, G->count[2] != 0, G->count[3] != 0, 1, 1,
                          neq != 0 };
    figx_basins_legend(7, text, kind, col, show);
    return figx_close(f, path, msg, len);
}

int cmd_boundary(int argc, char **argv)
{
    cli_t c;
    foilx_params_t p;
    dyn_opts_t o;
    dyn_boundary_opts_t bo;
    long n, nscan, maxp;
    const char *init, *format;
    int st = cli_parse(c, "boundary", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    foilx_params_init(p);
    dyn_opts_init(o);
    dyn_boundary_opts_init(bo);
    double Y = NAN;
    int line = 0;
    if (!cli_params(p, c) || !dyn_cli_opts(o, c, 2000)
        || !cli_long(&n, c, "n", 200, 2, 4000)
        || !cli_long(&nscan, c, "nscan", 400, 2, 100000)
        || !cli_long(&maxp, c, "max-points", 4000, 1, 100000)
        || !cli_choice(&init, c, "init", "rest", "rest|aimed")
        || !cli_choice(&format, c, "format", "text", "text|json|csv")
        || !dyn_cli_number(&bo->V, c, "V", "1.5")
        || !dyn_cli_number(&bo->tol, c, "tol", "1e-9")
        || !dyn_cli_number(&bo->h0, c, "h0", "0") || !dyn_cli_number(&bo->hmin, c, "hmin", "0")
        || !dyn_cli_number(&bo->hmax, c, "hmax", "0")
        || !dyn_cli_number(&bo->max_turn, c, "max-turn", "0.3"))
        goto out;
    if (cli_has(c, "seed-y"))
    {
        const char *sl = cli_str(c, "seed-y", "");
        char *item;
        int ok = 1;
        while (ok && (item = cli_list_item(&sl)) != NULL)
        {
            if (bo->nseed == DYN_BOUNDARY_MAX_SEEDS)
            {
                cli_error(c, "--seed-y: more than %d lines", DYN_BOUNDARY_MAX_SEEDS);
                ok = 0;
            }
            else if (!cli_value_double(bo->seed_y + bo->nseed, c, "seed-y", item))
                ok = 0;
            else
                bo->nseed++;
            free(item);
        }
        if (!ok)
            goto out;
    }
    /* --y Y (no colon) is a line; --y LO:HI the window. */
    const char *ys = cli_str(c, "y", NULL);
    double w[4];
    if (ys != NULL && strchr(ys, ':') == NULL)
    {
        line = 1;
        if (!cli_value_double(&Y, c, "y", ys))
            goto out;
        fmpq_t lo, hi;
        fmpq_init(lo); fmpq_init(hi);
        const char *xs = cli_str(c, "x", "-5:5");
        int ok = cli_range(lo, hi, c, "x", "-5:5") && cli_q_double(w + 0, c, "x", xs, lo)
                 && cli_q_double(w + 1, c, "x", xs, hi);
        fmpq_clear(lo); fmpq_clear(hi);
        if (!ok)
            goto out;
        w[2] = fmin(-4, Y - 1);
        w[3] = fmax(4, Y + 1);
    }
    else if (!dyn_cli_window(w, c, "-5:5", "-4:4"))
        goto out;
    bo->xlo = w[0]; bo->xhi = w[1]; bo->ylo = w[2]; bo->yhi = w[3];
    bo->init = !strcmp(init, "aimed") ? DYN_INIT_AIMED : DYN_INIT_REST;
    bo->nscan = (int) nscan;
    bo->max_points = maxp;
    if (cli_has(c, "no-check"))
        bo->check = 0;
    if (cli_has(c, "no-early"))
        bo->early = 0;
    char msg[512];
    if (!dyn_boundary_opts_validate(bo, msg, sizeof msg))
    {
        cli_error(c, "%s", msg);
        goto out;
    }
    if (line && cli_has(c, "seed-y"))
    {
        cli_error(c, "--seed-y is for the continuation; with --y Y the line is the transversal");
        goto out;
    }
    const char *fig;
    char csvbuf[4096];
    if (!dyn_cli_figure(&fig, c, 0))
        goto out;
    const char *csv = dyn_cli_csv(csvbuf, sizeof csvbuf, c, fig);
    int csv_stdout = csv != NULL && !strcmp(csv, "-");
    if (csv_stdout && strcmp(format, "text"))
    {
        cli_error(c, "--csv - and --format %s both write standard output", format);
        goto out;
    }
    {
        const char *paths[2] = { fig, csv };
        const char *what[2] = { "--out", cli_has(c, "csv") ? "--csv" : "the CSV beside --out" };
        if (!cli_outputs(c, 2, paths, what))
            goto out;
    }
    model_d_t M;
    model_d_init(M, p);
    dyn_boundary_t B;
    dyn_boundary_init(B);
    dyn_basins_t G;
    dyn_basins_init(G);
    status = 1;
    dyn_cli_progress_struct prog;
    dyn_cli_progress_init(&prog);
    if (!cli_has(c, "no-progress"))
    {
        bo->progress = dyn_cli_progress;
        bo->progress_data = &prog;
    }
    int r = line ? dyn_boundary_line(B, M, o, bo, Y) : dyn_boundary_trace(B, M, o, bo);
    dyn_cli_progress_end(&prog);
    if (r != 0)
    {
        cli_error(c, "the computation failed (out of memory?)");
        goto done;
    }
    eq_check eq[64];
    int neq = 0, cert = 0;
    if (!line && bo->init == DYN_INIT_REST)
        neq = check_equilibria(eq, 64, &cert, M, p, o, bo);
    char title[512], hdr[4096];
    snprintf(title, sizeof title, "a=%s q1=%s q2=%s R=%s rho=%s m=%s; %s", cli_param_text(c, p, "a"),
             cli_param_text(c, p, "q1"), cli_param_text(c, p, "q2"), cli_param_text(c, p, "R"),
             cli_param_text(c, p, "rho"), cli_param_text(c, p, "m"),
             bo->init == DYN_INIT_REST ? "p(0) = 0" : "speed V at the origin (2.5)");
    char checks[256] = "";
    for (int i = 0; i < NDYN_BOUNDARY_CHECKS && bo->check; i++)
    {
        dyn_boundary_check ck = dyn_boundary_check_get(o->stepper, i);
        size_t l = strlen(checks);
        snprintf(checks + l, sizeof checks - l, "%s%s %g", i ? ", " : "", ck.stepper, ck.eps);
    }
    double Yline = line ? Y : bo->nseed ? bo->seed_y[0] : 0.5 * (bo->ylo + bo->yhi);
    char speed[64] = "";
    if (bo->init == DYN_INIT_AIMED)
        snprintf(speed, sizeof speed, ", V = %g", bo->V);
    snprintf(hdr, sizeof hdr,
             "# foilx boundary (HEURISTIC: bisection on the outcome of floating-point integration, GSL %s,\n"
             "# epsabs %g, epsrel %g, tmax %g, contact gap %g)\n"
             "# %s%s; window [%g, %g] x [%g, %g]; %s y = %.17g\n"
             "# tol %g; end labels checked with: %s\n",
             o->stepper, o->epsabs, o->epsrel, o->tmax, o->contact_gap, title, speed,
             bo->xlo, bo->xhi, bo->ylo, bo->yhi, line ? "crossings of the line" : "continuation; first seed line",
             Yline, bo->tol, bo->check ? checks : "none (--no-check)");
    if (fig != NULL)
    {
        dyn_basins_opts_t go;
        dyn_basins_opts_init(go);
        go->nx = go->ny = (int) n;
        go->xlo = bo->xlo; go->xhi = bo->xhi; go->ylo = bo->ylo; go->yhi = bo->yhi;
        go->init = bo->init;
        go->V = bo->V;
        go->early = bo->early;
        dyn_opts_t og;
        *og = *o;
        og->tmax = fmin(o->tmax, 200);
        if (dyn_basins_compute(G, M, og, go) != 0)
        {
            cli_error(c, "the basins image failed (out of memory?)");
            goto done;
        }
        foilx_outfile_t oc;
        FILE *fc;
        foilx_outfile_group_begin();
        if ((fc = foilx_outfile_open(oc, csv)) == NULL)
        {
            cli_error(c, "%s: cannot be written (%s)", cli_show(csv), strerror(errno));
            foilx_outfile_group_end(0);
            status = 2;
            goto done;
        }
        write_csv(fc, B, hdr);
        if (draw(fig, M, G, go, B, eq, neq, cert, title, msg, sizeof msg) != 0)
        {
            foilx_outfile_abort(oc);
            foilx_outfile_group_end(0);
            cli_error(c, "%s", msg);
            goto done;
        }
        if (foilx_outfile_commit(oc) != 0)
        {
            foilx_outfile_group_end(0);
            cli_write_error(c, csv);
            goto done;
        }
        if (foilx_outfile_group_end(1) != 0)
        {
            cli_write_error(c, fig);
            goto done;
        }
    }
    else if (csv != NULL)
    {
        foilx_outfile_t oc;
        FILE *fc = foilx_outfile_open(oc, csv);
        if (fc == NULL)
        {
            cli_error(c, "%s: cannot be written (%s)", cli_show(csv), strerror(errno));
            status = 2;
            goto done;
        }
        write_csv(fc, B, hdr);
        if (foilx_outfile_commit(oc) != 0)
        {
            cli_write_error(c, csv);
            goto done;
        }
    }
    FILE *so = csv_stdout ? stderr : stdout;
    if (!strcmp(format, "json"))
        write_json(so, B, c, p, o, bo, line, Yline, eq, neq, cert);
    else if (!strcmp(format, "csv"))
        write_csv(so, B, hdr);
    else
    {
        fputs(hdr, so);
        fprintf(so, "points: %ld (%ld with both end labels confirmed by the checks); largest bracket width %.3e\n",
                B->n, B->ntrusted, B->max_width);
        fprintf(so, "trajectories integrated: %ld in %.2f s; longest event time at a bracket end %.4g; "
                "largest relative energy drift %.3e\n", B->nevals, B->seconds, B->max_time, B->max_drift);
        if (line)
            fprintf(so, "line samples: %ld (%ld undecided or failed)\n", B->nsamples, B->nundecided);
        for (int q = 0; q < B->nbranch; q++)
            fprintf(so, "curve %d, branch %+d: %ld points, ended: %s\n", B->branch[q].seed, B->branch[q].dir,
                    B->branch[q].n, B->branch[q].end);
        for (int k = 0; k < neq; k++)
        {
            if (eq[k].crosses)
                fprintf(so, "equilibrium (%.15g, %.15g) (%s): on the boundary; crossing of y = y_e at distance %.2e "
                        "(bracket width %.2e, %s)\n", eq[k].e.x, eq[k].e.y, dyn_crit_label(cert), eq[k].dist,
                        eq[k].pt.width, dyn_bnd_status_name((dyn_bnd_status) eq[k].pt.status));
            else
                fprintf(so, "equilibrium (%.15g, %.15g) (%s): not on the boundary (labels %s | %s at x_e -+ r)\n",
                        eq[k].e.x, eq[k].e.y, dyn_crit_label(cert), label_name(eq[k].pt.label_lo),
                        label_name(eq[k].pt.label_hi));
        }
        fprintf(so, "%6s %-22s %-22s %-9s %-11s %-11s %s\n", "index", "x", "y", "width", "label_lo", "label_hi", "status");
        for (long k = 0; k < B->n; k++)
        {
            const dyn_boundary_point *q = B->pt + k;
            fprintf(so, "%6ld %-22.17g %-22.17g %-9.2e %-11s %-11s %s\n", k, q->x, q->y, q->width,
                    label_name(q->label_lo), label_name(q->label_hi), dyn_bnd_status_name((dyn_bnd_status) q->status));
        }
        if (fig) fprintf(so, "figure: %s\n", fig);
        if (csv && !csv_stdout) fprintf(so, "csv: %s\n", csv);
    }
    status = 0;
    for (long k = 0; k < B->n; k++)
        if (B->pt[k].status == DYN_BND_UNTRUSTED)
            status = 1;
done:
    dyn_boundary_clear(B);
    dyn_basins_clear(G);
out:
    foilx_params_clear(p);
    return status;
}
