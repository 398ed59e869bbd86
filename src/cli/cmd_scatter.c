/* foilx scatter: scattering angle theta(b0) and deviation b1(b0) (Figs. 7, 8).
   A client of the public API (foilx_scatter_compute with its progress and
   runs hooks; under mpirun and with --resume the runs go through par_runs). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <foilx/foilx.h>
#include "cli_client.h"
#include "cli_opts.h"
#include "commands.h"
#include "dyn_cli_client.h"
#include "par_run.h"
#include "par_runs.h"
#include "scatter_figure.h"

#define MAX_E SCATTER_MAX_E

static const char usage_text[] =
    "Usage: foilx scatter [--E E1,E2,...] [--b0 LO:HI] [--n N] [--y0 Y0] [--out FIG] [--out-b1 FIG]\n"
    "                     [--resume FILE] [parameters] [integrator options]\n\n"
    "Scattering runs of Appendix A: start at (b0, y0) with velocity (0, v), v from the\n"
    "energy E; HEURISTIC integration until the foil escapes or falls onto a source.\n"
    "theta = atan2(-xdot, ydot) at the escape (= -arctan(xdot/ydot) of the paper when\n"
    "ydot > 0); b1 = signed distance from the origin to the final line of motion (b1 = b0\n"
    "for the incoming line). Ranges of b0 that fall onto a singularity are listed and\n"
    "bounded by dotted lines. --out draws theta(b0) (Fig. 7), --out-b1 b1(b0) (Fig. 8);\n"
    "the CSV (E, b0, outcome, theta, b1, t, drift) is written beside the first figure.\n"
    "Under mpirun (build with FOILX_MPI) the runs are shared among the ranks, with the same\n"
    "files; --resume FILE keeps completed chunks of runs and reuses them.";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "E", "E1,E2,..", "energies, comma-separated, each > 0 (default 0.5,1,2,4)" },
    { "b0", "LO:HI", "range of impact parameters (default -6:6)" },
    { "n", "N", "impact parameters per energy (default 1201)" },
    { "y0", "Y0", "start line y = y0 (default -30)" },
    { "resume", "FILE", "checkpoint: append completed chunks of trajectories, reuse those already there" },
    { "no-progress", NULL, "no progress report" },
    { "no-early", NULL, "no early classification of falls by the proven capture annuli" },
    DYN_CLI_OPTS,
    { "out", "FIG", "theta(b0) figure (.png, .svg, .pdf); the CSV is written beside it" },
    { "out-b1", "FIG", "b1(b0) figure" },
    { "csv", "FILE", "CSV of all runs (- for standard output)" },
    { NULL, NULL, NULL }
};

/* the progress bar (never cancels) */
static int progress_bar(void *arg, const char *stage, long done, long total)
{
    dyn_cli_progress(arg, stage, done, total);
    return 0;
}

static int scatter_main(int argc, char **argv)
{
    cli_t c;
    foilx_params *p = NULL;
    foilx_dyn_opts_t o;
    foilx_scatter_opts_t so;
    fmpq_t lo, hi, q;
    long n;
    double E[MAX_E];
    int nE = 0;
    foilx_scatter_struct S[MAX_E];
    dyn_cli_progress_struct prog;
    par_runs_struct pr;
    int st = cli_parse(c, "scatter", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    par_runs_init(&pr);
    memset(S, 0, sizeof S);
    fmpq_init(lo); fmpq_init(hi); fmpq_init(q);
    foilx_scatter_opts_init(so);
    if ((p = cli_params_new(c)) == NULL || !dyn_cli_opts_public(o, c, 2000))
        goto out;
    if (!cli_has(c, "r-far"))
        o->r_far = 300;   /* scatter's default escape radius */
    if (!cli_long(&n, c, "n", 1201, 0, 100000000)
        || !cli_range(lo, hi, c, "b0", "-6:6") || !dyn_cli_number(&so->y0, c, "y0", "-30"))
        goto out;
    if (!cli_q_double(&so->blo, c, "b0", cli_str(c, "b0", "-6:6"), lo)
        || !cli_q_double(&so->bhi, c, "b0", cli_str(c, "b0", "-6:6"), hi))
        goto out;
    so->n = n;
    dyn_cli_progress_init(&prog);
    so->progress = progress_bar;
    so->progress_arg = &prog;
    if (cli_has(c, "no-progress"))
        so->progress = NULL;
    if (cli_has(c, "no-early"))
        so->early = 0;
    {
        const char *s = cli_str(c, "E", "0.5,1,2,4");
        char *item;
        while ((item = cli_list_item(&s)) != NULL)
        {
            int ok = 0;
            if (nE == MAX_E)
                cli_error(c, "--E: at most %d energies", MAX_E);
            else if (cli_value_rational(q, c, "E", item))
            {
                if (fmpq_sgn(q) <= 0)
                    cli_error(c, "--E '%s' is not a positive rational number", cli_show(item));
                else
                    ok = cli_q_double(E + nE, c, "E", item, q);
            }
            free(item);
            if (!ok)
                goto out;
            nE++;
        }
        if (nE == 0)
        {
            cli_error(c, "--E: no energy given");
            goto out;
        }
    }
    char msg[512];
    so->E = E[0];
    if (foilx_scatter_opts_verify(msg, sizeof msg, so) != FOILX_OK)
    {
        cli_error(c, "%s", msg);
        goto out;
    }
    const char *fig = cli_str(c, "out", NULL), *fig1 = cli_str(c, "out-b1", NULL);
    char csvbuf[4096];
    if ((fig && !scatter_figure_format_ok(fig)) || (fig1 && !scatter_figure_format_ok(fig1)))
    {
        cli_error(c, "'%s': unsupported figure format (use .png, .svg or .pdf)",
                  cli_show(fig && !scatter_figure_format_ok(fig) ? fig : fig1));
        goto out;
    }
    const char *csv = dyn_cli_csv(csvbuf, sizeof csvbuf, c, fig ? fig : fig1);
    {
        const char *paths[3] = { fig, fig1, csv };
        const char *what[3] = { "--out", "--out-b1", cli_has(c, "csv") ? "--csv" : "the CSV beside the figure" };
        if (!cli_outputs(c, 3, paths, what))
            goto out;
    }
    for (long k = 0; k < so->n; k++)
    {
        double b = so->n == 1 ? so->blo : so->blo + (so->bhi - so->blo) * k / (so->n - 1), s0[4];
        for (int e = 0; e < nE; e++)
            if (foilx_scatter_start(s0, p, E[e], b, so->y0) != FOILX_OK)
            {
                cli_error(c, "start (b0, y0) = (%g, %g) is inside a contact disc or has U >= E = %g", b, so->y0, E[e]);
                goto out;
            }
    }
    /* mpirun: the runs across the ranks (par_runs.h). */
    const char *resume = cli_str(c, "resume", NULL);
    if (par_size() > 1 && par_rank() != 0)
    {
        status = par_runs_serve() == 0 ? 0 : 1;
        goto out;
    }
    if (resume != NULL && !par_runs_resume(&pr, resume, msg, sizeof msg))
    {
        cli_error(c, "%s", msg);
        status = 2;
        goto out;
    }
    if (par_size() > 1 || resume != NULL)
    {
        so->runs = par_runs;
        so->runs_arg = &pr;
    }
    status = 1;
    double total = 0;
    long steps = 0;
    for (int e = 0; e < nE; e++)
    {
        so->E = E[e];
        foilx_scatter_init(S + e);
        foilx_status computed = foilx_scatter_compute(S + e, p, o, so, msg, sizeof msg);
        dyn_cli_progress_end(&prog);
        if (computed != FOILX_OK)
        {
            cli_error(c, "the computation failed for E = %g: %s", E[e], msg);
            goto out;
        }
        total += S[e].seconds;
        steps += S[e].nsteps;
    }
    char title[512];
    snprintf(title, sizeof title, "a=%s q1=%s q2=%s R=%s rho=%s m=%s; y0=%g", cli_param_given(c, p, "a"), cli_param_given(c, p, "q1"),
             cli_param_given(c, p, "q2"), cli_param_given(c, p, "R"), cli_param_given(c, p, "rho"), cli_param_given(c, p, "m"), so->y0);
    cli_out *oc = NULL;
    FILE *fc = NULL;
    /* The figures and the CSV land together or not at all. */
    cli_out_group_begin();
    if (csv && (fc = cli_out_open(&oc, csv)) == NULL)
    {
        cli_error(c, "%s: cannot be written (%s)", cli_show(csv), strerror(errno));
        cli_out_group_end(0);
        status = 2;
        goto out;
    }
    if (fc)
    {
        fprintf(fc, "# foilx scatter (heuristic integration: GSL %s, epsabs %g, epsrel %g, tmax %g, r_far %g); %s\n"
                    "# theta = atan2(-xdot, ydot) at escape; b1 = (x ydot - y xdot)/|v| (signed); empty when the run falls\n"
                    "# t: escape or contact time; for falls decided early by a proven capture annulus, a proven upper bound\n",
                o->method, o->epsabs, o->epsrel, o->tmax, o->r_far, title);
        fprintf(fc, "E,b0,outcome,theta,b1,t,drift\n");
        for (int e = 0; e < nE; e++)
            for (long k = 0; k < S[e].n; k++)
            {
                fprintf(fc, "%.10g,%.12g,%s,", E[e], S[e].b0[k], foilx_outcome_name((foilx_outcome) S[e].outcome[k]));
                if (isfinite(S[e].theta[k]))
                    fprintf(fc, "%.12g,%.12g,", S[e].theta[k], S[e].b1[k]);
                else
                    fprintf(fc, ",,");
                fprintf(fc, "%.10g,%.3e\n", S[e].t[k], S[e].drift[k]);
            }
    }
    if ((fig && scatter_figure_draw(fig, 0, nE, E, S, so->blo, so->bhi, title, msg, sizeof msg) != 0)
        || (fig1 && scatter_figure_draw(fig1, 1, nE, E, S, so->blo, so->bhi, title, msg, sizeof msg) != 0))
    {
        if (fc) cli_out_abort(oc);
        cli_out_group_end(0);
        cli_error(c, "%s", msg);
        goto out;
    }
    if (fc && cli_out_commit(oc) != 0)
    {
        cli_out_group_end(0);
        cli_write_error(c, csv);
        goto out;
    }
    if (cli_out_group_end(1) != 0)
    {
        cli_write_error(c, fig ? fig : fig1 ? fig1 : csv);
        goto out;
    }
    FILE *out = (csv && !strcmp(csv, "-")) ? stderr : stdout;
    fprintf(out, "# foilx scatter: %s (exact rationals, rounded to double); heuristic GSL %s, epsabs %g, epsrel %g\n",
            title, o->method, o->epsabs, o->epsrel);
    for (int e = 0; e < nE; e++)
    {
        long rg[64], nr = foilx_scatter_fall_ranges(rg, 32, S + e), nf = 0, nu = 0;
        for (long k = 0; k < S[e].n; k++)
        {
            nf += S[e].outcome[k] == FOILX_OUTCOME_FALLS_LEFT || S[e].outcome[k] == FOILX_OUTCOME_FALLS_RIGHT;
            nu += S[e].outcome[k] >= FOILX_OUTCOME_UNDECIDED;
        }
        fprintf(out, "E = %g: %ld runs, %ld fall (%ld decided early), %ld undecided/failed, max drift %.2e; b0 ranges that fall:",
                E[e], S[e].n, nf, S[e].nearly, nu, S[e].max_drift);
        for (long r = 0; r < nr && r < 32; r++)
        {
            int l = 0, rr = 0;
            for (long k = rg[2 * r]; k <= rg[2 * r + 1]; k++)
            {
                l |= S[e].outcome[k] == FOILX_OUTCOME_FALLS_LEFT;
                rr |= S[e].outcome[k] == FOILX_OUTCOME_FALLS_RIGHT;
            }
            fprintf(out, " [%.6g, %.6g] (%s)", S[e].b0[rg[2 * r]], S[e].b0[rg[2 * r + 1]],
                    l && rr ? "left and right" : l ? "falls-left" : "falls-right");
        }
        if (nr > 32)
            fprintf(out, " ... (%ld ranges)", nr);
        fprintf(out, nr ? "\n" : " none\n");
    }
    fprintf(out, "%ld trajectories in %.2f s (%.0f trajectories/s), %ld steps\n", (long) nE * so->n, total,
            nE * so->n / fmax(total, 1e-9), steps);
    par_traffic_line(out, pr.remote_runs, "trajectory computed by the others");
    par_runs_report(out, &pr, resume);
    if (fig) fprintf(out, "figure: %s\n", fig);
    if (fig1) fprintf(out, "figure: %s\n", fig1);
    if (csv && strcmp(csv, "-")) fprintf(out, "csv: %s\n", csv);
    status = 0;
out:
    par_runs_clear(&pr);
    for (int e = 0; e < nE; e++)
        foilx_scatter_clear(S + e);
    foilx_params_free(p);
    fmpq_clear(lo); fmpq_clear(hi); fmpq_clear(q);
    return status;
}

/* Under mpirun (FOILX_MPI) every rank parses the same arguments; rank 0
   computes and writes, the others integrate the runs it sends. */
int cmd_scatter(int argc, char **argv)
{
    par_mpi_start(&argc, &argv);
    int st = scatter_main(argc, argv);
    par_mpi_end();
    return st;
}

#include "dyn_reproduce.h"

int reproduce_dyn_scatter(reproduce_t r)
{
    const char *a7[] = { "scatter", "--E", "0.5,1,2,4", "--b0", "-6:6", "--n", "2401", "--no-progress",
                         "--out", "@/fig7.png", "--out-b1", "@/fig8.png", NULL };
    /* The data file is listed after both figures (the same runs). */
    int st = reproduce_dyn_figure(r, cmd_scatter, "fig7.txt", a7, "fig7.png",
                                  "Fig. 7. Dependence of the scattering angle on the impact parameter b0 "
                                  "(parameters (2.1), a = 2, y0 = -30; energies E = 0.5, 1, 2, 4 chosen here, the paper gives "
                                  "none). Dotted lines bound the b0 ranges that fall onto a singularity.",
                                  NULL, NULL);
    if (st == 0)
    {
        reproduce_add_figure(r, "fig8.png", "Fig. 8. Dependence of the deviation on the impact parameter b0 (same runs; "
                             "b1 signed, |b1| is the paper's distance).");
        reproduce_add_file(r, "fig7.csv", "every run: E, b0, outcome, theta, b1, time, drift");
    }
    return st;
}
