/* foilx dimension: smooth or fractal, measured (issue 11, part 5): the
   box-counting dimension and the uncertainty exponent of the basin
   boundaries of Figs. 5, 6 and of the singular set of theta(b0) of Fig. 7. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "dyn_cli.h"
#include "dyn_fractal_fig.h"
#include "dyn_scatter.h"
#include "output.h"

static const char usage_text[] =
    "Usage: foilx dimension --fig 5|6|7 [--lines M] [--kmax K] [--seed S] [--nboot B]\n"
    "                       [--x LO:HI] [--y LO:HI] [--V V] [--E E] [--y0 Y0] [--format text|json]\n"
    "                       [parameters] [integrator options]\n\n"
    "Measures whether a basin boundary is smooth or fractal (HEURISTIC: statistics of\n"
    "floating-point integration outcomes; method in notes/dynamics.md):\n"
    "- the box-counting dimension, by refinement of the label changes along M lines (Figs. 5, 6:\n"
    "  random horizontal lines of the window, plane dimension = 1 + that of a slice; Fig. 7:\n"
    "  the b0 range cut into M pieces, the set where the outcome of the scattering run changes);\n"
    "- the uncertainty exponent alpha, f(eps) ~ eps^alpha for the fraction of eps-uncertain\n"
    "  points, by stratified random sampling; dimension D - alpha.\n"
    "Intervals: 95 % percentile bootstrap over the lines (B resamples, seeded), widened to\n"
    "contain the slopes of the two halves of the fitted levels. A smooth boundary has\n"
    "plane dimension 1 (Fig. 7: 0) and alpha = 1.\n"
    "Defaults: --fig 5: (2.1), p = 0, window -5:5 x -4:4; --fig 6: a = 3/2, speed V = 3/2 aimed\n"
    "at the origin, window -6:6 x -6:6; --fig 7: E = 1, y0 = -30, b0 in -6:6 (--x).";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "fig", "5|6|7", "which figure's boundary (required)" },
    { "lines", "M", "lines (clusters of the bootstrap) (default 16)" },
    { "kmax", "K", "finest level: eps = length 2^-K (default 30)" },
    { "k0", "K", "first level, 2^K boxes per line (default 6)" },
    { "seed", "S", "seed of the lines, samples and bootstrap (default 1)" },
    { "nboot", "B", "bootstrap resamples (default 2000)" },
    { "max-boxes", "N", "boxes per line and level before the line stops (default 4000)" },
    { "x", "LO:HI", "window x range (Fig. 7: the b0 range)" },
    { "y", "LO:HI", "window y range (Figs. 5, 6)" },
    { "V", "V", "Fig. 6: initial speed (default 3/2)" },
    { "E", "E", "Fig. 7: energy (default 1)" },
    { "y0", "Y0", "Fig. 7: start line (default -30)" },
    { "no-early", NULL, "no early classification by the proven capture annuli" },
    { "no-progress", NULL, "no progress reports (a bar on a terminal, else a line every 10 s)" },
    DYN_CLI_OPTS,
    { "format", "FMT", "text (default) or json" },
    { NULL, NULL, NULL }
};

static void fit_text(FILE *fp, const char *name, const dyn_fractal_fit *f, double offset, double sign)
{
    double v = offset + sign * f->value, a = offset + sign * f->lo, b = offset + sign * f->hi;
    fprintf(fp, "%s %.4f, interval [%.4f, %.4f] (bootstrap [%.4f, %.4f]; halves of the levels %.4f, %.4f; OLS se %.4f; levels %d-%d, %d points)\n",
            name, v, fmin(a, b), fmax(a, b), fmin(offset + sign * f->boot_lo, offset + sign * f->boot_hi),
            fmax(offset + sign * f->boot_lo, offset + sign * f->boot_hi), offset + sign * f->half1,
            offset + sign * f->half2, f->se, f->lfrom, f->lto, f->npoints);
}

static void fit_json(FILE *fp, const char *name, const dyn_fractal_fit *f, double offset, double sign, int last)
{
    double v = offset + sign * f->value, a = offset + sign * f->lo, b = offset + sign * f->hi;
    double ba = offset + sign * f->boot_lo, bb = offset + sign * f->boot_hi;
    fprintf(fp, "  \"%s\": {\"value\": \"%.6g\", \"lo\": \"%.6g\", \"hi\": \"%.6g\", \"bootstrap_lo\": \"%.6g\", "
            "\"bootstrap_hi\": \"%.6g\", \"half1\": \"%.6g\", \"half2\": \"%.6g\", \"ols_se\": \"%.3g\", "
            "\"level_from\": %d, \"level_to\": %d, \"points\": %d}%s\n",
            name, v, fmin(a, b), fmax(a, b), fmin(ba, bb), fmax(ba, bb), offset + sign * f->half1,
            offset + sign * f->half2, f->se, f->lfrom, f->lto, f->npoints, last ? "" : ",");
}

int cmd_dimension(int argc, char **argv)
{
    cli_t c;
    foilx_params_t p;
    dyn_opts_t o;
    dyn_fractal_opts_t fo;
    long fig, lines, kmax, k0, seed, nboot, maxb;
    const char *format;
    int st = cli_parse(c, "dimension", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    foilx_params_init(p);
    dyn_opts_init(o);
    dyn_fractal_opts_init(fo);
    static dyn_fractal_fig_struct fg;
    memset(&fg, 0, sizeof fg);
    if (!cli_has(c, "fig"))
    {
        cli_error(c, "--fig 5|6|7 is required");
        goto out;
    }
    if (!cli_long(&fig, c, "fig", 5, 5, 7))
        goto out;
    if (fig == 6 && !cli_has(c, "a"))
        foilx_params_set_str(p, "a", "3/2");
    if (!cli_params(p, c) || !dyn_cli_opts(o, c, 2000)
        || !cli_long(&lines, c, "lines", 16, 2, 256) || !cli_long(&kmax, c, "kmax", 30, 4, 48)
        || !cli_long(&k0, c, "k0", 6, 1, 20) || !cli_long(&seed, c, "seed", 1, 0, 1000000000)
        || !cli_long(&nboot, c, "nboot", 2000, 10, 1000000) || !cli_long(&maxb, c, "max-boxes", 4000, 16, 100000)
        || !cli_choice(&format, c, "format", "text", "text|json")
        || !dyn_cli_number(&fg.V, c, "V", "3/2") || !dyn_cli_number(&fg.E, c, "E", "1")
        || !dyn_cli_number(&fg.y0, c, "y0", "-30"))
        goto out;
    if (fig == 5 && cli_has(c, "V"))
    {
        cli_error(c, "--V is for --fig 6 (Fig. 5 starts at rest)");
        goto out;
    }
    if (fig != 7 && (cli_has(c, "E") || cli_has(c, "y0")))
    {
        cli_error(c, "--E and --y0 are for --fig 7");
        goto out;
    }
    if (fig == 7 && cli_has(c, "y"))
    {
        cli_error(c, "--y is for --fig 5 and 6 (Fig. 7 is a line: --x is the b0 range)");
        goto out;
    }
    double w[4];
    const char *xd = fig == 6 ? "-6:6" : fig == 7 ? "-6:6" : "-5:5", *yd = fig == 6 ? "-6:6" : "-4:4";
    if (!dyn_cli_window(w, c, xd, yd))
        goto out;
    if (fig == 7)
    {
        o->r_far = cli_has(c, "r-far") ? o->r_far : 300;   /* as foilx scatter */
        if (!(fg.E > 0))
        {
            cli_error(c, "--E %g must be > 0", fg.E);
            goto out;
        }
    }
    fg.fig = (int) fig;
    fg.xlo = w[0]; fg.xhi = w[1]; fg.ylo = w[2]; fg.yhi = w[3];
    fg.init = fig == 6 ? DYN_INIT_AIMED : DYN_INIT_REST;
    fg.early = !cli_has(c, "no-early");
    fo->nlines = (int) lines;
    fo->kmax = (int) kmax;
    fo->k0 = (int) k0;
    fo->seed = (unsigned long) seed;
    fo->nboot = (int) nboot;
    fo->max_boxes = maxb;
    char msg[256];
    if (!dyn_fractal_opts_validate(fo, msg, sizeof msg))
    {
        cli_error(c, "%s", msg);
        goto out;
    }
    model_d_t M;
    model_d_init(M, p);
    if (fig == 7)
    {
        double s[4];
        for (int i = 0; i <= 64; i++)
            if (dyn_scatter_initial(s, M, fg.E, fg.xlo + i * (fg.xhi - fg.xlo) / 64, fg.y0) != 0)
            {
                cli_error(c, "--E %g: not above U on the start line y0 = %g (or a start in a disc)", fg.E, fg.y0);
                goto out;
            }
    }
    status = 1;
    dyn_fractal_t F;
    dyn_fractal_init(F);
    dyn_cli_progress_struct prog;
    dyn_cli_progress_init(&prog);
    if (!cli_has(c, "no-progress"))
    {
        fo->progress = dyn_cli_progress;
        fo->progress_data = &prog;
    }
    int fr = dyn_fractal_fig_compute(F, &fg, M, o, fo);
    dyn_cli_progress_end(&prog);
    if (fr != 0)
    {
        cli_error(c, "the computation failed (out of memory?)");
        goto out;
    }
    double Dd = fig == 7 ? 0 : 1;   /* plane dimension = Dd + d_line */
    FILE *so = stdout;
    char params[512];
    snprintf(params, sizeof params, "a=%s q1=%s q2=%s R=%s rho=%s m=%s", cli_param_text(c, p, "a"),
             cli_param_text(c, p, "q1"), cli_param_text(c, p, "q2"), cli_param_text(c, p, "R"),
             cli_param_text(c, p, "rho"), cli_param_text(c, p, "m"));
    if (!strcmp(format, "json"))
    {
        fprintf(so, "{\n  \"computation\": \"heuristic (statistics of floating-point integration outcomes)\",\n");
        fprintf(so, "  \"fig\": %ld,\n  \"parameters\": \"%s\",\n", fig, params);
        fprintf(so, "  \"window\": [\"%.17g\", \"%.17g\", \"%.17g\", \"%.17g\"],\n", fg.xlo, fg.xhi, fg.ylo, fg.yhi);
        if (fig == 6) fprintf(so, "  \"V\": \"%.17g\",\n", fg.V);
        if (fig == 7) fprintf(so, "  \"E\": \"%.17g\", \"y0\": \"%.17g\",\n", fg.E, fg.y0);
        fprintf(so, "  \"integrator\": {\"stepper\": \"%s\", \"epsabs\": \"%g\", \"epsrel\": \"%g\", \"tmax\": \"%g\"},\n",
                o->stepper, o->epsabs, o->epsrel, o->tmax);
        fprintf(so, "  \"lines\": %d, \"line_length\": \"%.17g\", \"seed\": %lu, \"nboot\": %d, \"k0\": %d, \"kmax\": %d, \"level_reached\": %d,\n",
                fo->nlines, fg.len, fo->seed, fo->nboot, fo->k0, fo->kmax, F->ltop);
        fprintf(so, "  \"line_y\": [");
        for (int i = 0; i < fo->nlines; i++)
            fprintf(so, "%s\"%.17g\"", i ? ", " : "", fg.Y[i]);
        fprintf(so, "],\n");
        fit_json(so, "box_dimension", &F->dbox, Dd, 1, 0);
        fit_json(so, "uncertainty_exponent", &F->alpha, 0, 1, 0);
        fit_json(so, "uncertainty_dimension", &F->alpha, Dd + 1, -1, 0);
        fprintf(so, "  \"levels\": [");
        for (int l = fo->k0; l <= F->ltop; l++)
            fprintf(so, "%s\n    {\"level\": %d, \"eps\": \"%.6g\", \"boxes\": %ld, \"examined\": %ld}", l > fo->k0 ? "," : "",
                    l, ldexp(fg.len, -l), F->N[l], F->examined[l]);
        fprintf(so, "\n  ],\n  \"uncertainty\": [");
        for (int u = 0; u < F->nunc; u++)
            fprintf(so, "%s\n    {\"level\": %d, \"eps\": \"%.6g\", \"f\": \"%.6g\", \"samples\": %ld, \"uncertain\": %ld, \"uncertain_outside_stratum\": %ld}",
                    u ? "," : "", F->ulevel[u], ldexp(fg.len, -F->ulevel[u]), F->f[u], F->nsamp[u], F->nhit[u], F->nhit_out[u]);
        fprintf(so, "\n  ],\n  \"trajectories\": %ld, \"seconds\": \"%.3f\"\n}\n", F->nevals, F->seconds);
    }
    else
    {
        fprintf(so, "# foilx dimension --fig %ld (HEURISTIC: statistics of floating-point integration outcomes, GSL %s,\n"
                "# epsabs %g, epsrel %g, tmax %g); %s\n", fig, o->stepper, o->epsabs, o->epsrel, o->tmax, params);
        if (fig == 7)
            fprintf(so, "# singular set of theta(b0): outcome changes of the scattering runs, E = %g, y0 = %g, b0 in [%g, %g] cut into %d pieces\n",
                    fg.E, fg.y0, fg.xlo, fg.xhi, fo->nlines);
        else
            fprintf(so, "# basin boundary, %s, window [%g, %g] x [%g, %g], %d random lines y = Y_i (seed %lu)\n",
                    fig == 5 ? "p = 0" : "speed V aimed at the origin", fg.xlo, fg.xhi, fg.ylo, fg.yhi, fo->nlines, fo->seed);
        if (fig == 6)
            fprintf(so, "# V = %g\n", fg.V);
        fprintf(so, "# levels %d-%d (eps = %.4g to %.4g), reached by every line: %d; bootstrap %d resamples, seed %lu\n",
                fo->k0, fo->kmax, ldexp(fg.len, -fo->k0), ldexp(fg.len, -fo->kmax), F->ltop, fo->nboot, fo->seed);
        fit_text(so, fig == 7 ? "box-counting dimension:" : "box-counting dimension (plane):", &F->dbox, Dd, 1);
        fit_text(so, "uncertainty exponent alpha:", &F->alpha, 0, 1);
        fit_text(so, fig == 7 ? "dimension 1 - alpha:" : "dimension 2 - alpha:", &F->alpha, Dd + 1, -1);
        fprintf(so, "%6s %12s %10s %10s\n", "level", "eps", "boxes", "examined");
        for (int l = fo->k0; l <= F->ltop; l++)
            fprintf(so, "%6d %12.4e %10ld %10ld\n", l, ldexp(fg.len, -l), F->N[l], F->examined[l]);
        fprintf(so, "%6s %12s %12s %9s %9s %9s\n", "level", "eps", "f(eps)", "samples", "uncertain", "outside");
        for (int u = 0; u < F->nunc; u++)
            fprintf(so, "%6d %12.4e %12.4e %9ld %9ld %9ld\n", F->ulevel[u], ldexp(fg.len, -F->ulevel[u]), F->f[u],
                    F->nsamp[u], F->nhit[u], F->nhit_out[u]);
        fprintf(so, "trajectories integrated: %ld in %.2f s\n", F->nevals, F->seconds);
    }
    status = 0;
    dyn_fractal_clear(F);
out:
    foilx_params_clear(p);
    return status;
}
