/* foilx orbit: one trajectory of (1.5): outcome, event time, energy drift,
   the trajectory as CSV and optionally a figure over the contours of U,
   through foilx_orbit_compute (a client of the public API; the figure and
   --certify are CLI helpers over internals the API does not cover). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <foilx/foilx.h>
#include "cli_client.h"
#include "commands.h"
#include "dyn_cli_client.h"
#include "dyn_reproduce.h"
#include "orbit_certify.h"
#include "orbit_figure.h"

static const char usage_text[] =
    "Usage: foilx orbit --x0 X --y0 Y [--px0 P --py0 P] [--tmax T] [--csv FILE] [--out FIG]\n"
    "                   [parameters] [integrator options]\n\n"
    "Integrates the equations of motion (1.5) from (x0, y0, px0, py0) with GSL odeiv2\n"
    "(HEURISTIC: floating point within the step tolerances) until the foil falls onto\n"
    "the left or right source, escapes to infinity, or the time limit (undecided).\n"
    "Prints the outcome, the event time and the relative energy drift; --csv writes\n"
    "the trajectory (t, x, y, px, py, H); --out draws it (.png/.svg/.pdf) over the\n"
    "contours of U with the contact circles, and writes its CSV beside the image.\n"
    "--certify: instead, the validated integrator (dyn_valid.h, CERTIFIED): the proven\n"
    "outcome, the contact-time ball and the state enclosure (text, or JSON with --json);\n"
    "exit status 1 when undecided.";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "x0", "X", "initial x of the foil's centre" },
    { "y0", "Y", "initial y of the foil's centre" },
    { "px0", "P", "initial momentum p_x (default 0)" },
    { "py0", "P", "initial momentum p_y (default 0)" },
    DYN_CLI_OPTS,
    { "csv", "FILE", "write the trajectory as CSV (- for standard output)" },
    { "out", "FIG", "draw the orbit into FIG (.png, .svg or .pdf); CSV beside it" },
    { "certify", NULL, "certified outcome by validated integration (notes/validated.md)" },
    { "json", NULL, "with --certify: print JSON" },
    { "valid-method", "M", "with --certify: auto (default: direct, then lohner if the enclosure outgrew), direct, lohner" },
    { NULL, NULL, NULL }
};

/* rows of 6: t x y px py H */
typedef struct
{
    double *v;
    long n;
}
track_struct;

static void write_csv(FILE *fp, const track_struct *tr, const foilx_orbit_t res, const char *params)
{
    fprintf(fp, "# foilx orbit (heuristic integration); %s\n# outcome %s, event time %.12g, "
                "relative energy drift %.3e\n", params, foilx_outcome_name(res->outcome), res->t, res->drift);
    fprintf(fp, "t,x,y,px,py,H\n");
    for (long k = 0; k < tr->n; k++)
    {
        const double *r = tr->v + 6 * k;
        fprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", r[0], r[1], r[2], r[3], r[4], r[5]);
    }
}

/* the recorded states of orb as rows of 6 with H */
static int track_of(track_struct *tr, const foilx_orbit_t orb, const foilx_params *p)
{
    double *H = malloc((size_t) (orb->n > 0 ? orb->n : 1) * sizeof *H);
    tr->n = orb->n;
    tr->v = malloc((size_t) (orb->n > 0 ? orb->n : 1) * 6 * sizeof(double));
    if (H == NULL || tr->v == NULL)
    {
        free(H);
        return -1;
    }
    foilx_hamiltonian_d_array(H, p, orb->states, orb->n);
    for (long k = 0; k < orb->n; k++)
    {
        double *r = tr->v + 6 * k;
        r[0] = orb->times[k];
        memcpy(r + 1, orb->states + 4 * k, 4 * sizeof(double));
        r[5] = H[k];
    }
    free(H);
    return 0;
}

int cmd_orbit(int argc, char **argv)
{
    cli_t c;
    foilx_params *p = NULL;
    foilx_dyn_opts_t o;
    foilx_orbit_t res;
    track_struct tr = { NULL, 0 };
    double s0[4];
    int st = cli_parse(c, "orbit", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    foilx_orbit_init(res);
    if ((p = cli_params_new(c)) == NULL)
        goto out;
    if (!cli_has(c, "x0") || !cli_has(c, "y0"))
    {
        cli_error(c, "--x0 and --y0 are required");
        goto out;
    }
    if (!dyn_cli_number(s0 + 0, c, "x0", NULL) || !dyn_cli_number(s0 + 1, c, "y0", NULL)
        || !dyn_cli_number(s0 + 2, c, "px0", "0") || !dyn_cli_number(s0 + 3, c, "py0", "0")
        || !dyn_cli_opts_public(o, c, 200))
        goto out;
    const char *fig;
    char msg[512], csvbuf[4096];
    if (!dyn_cli_figure(&fig, c, 0))
        goto out;
    const char *csv = dyn_cli_csv(csvbuf, sizeof csvbuf, c, fig);
    if (!dyn_cli_outputs(c, fig, csv, cli_has(c, "csv") ? "--csv" : "the CSV beside --out"))
        goto out;
    if (isnan(foilx_hamiltonian_d(p, s0)))   /* NaN exactly inside a disc */
    {
        cli_error(c, "initial position (%s, %s) is inside a contact disc (x -+ a)^2 + y^2 <= R^2",
                  cli_show(cli_str(c, "x0", "")), cli_show(cli_str(c, "y0", "")));
        goto out;
    }
    if (cli_has(c, "certify"))
    {
        status = orbit_certify_run(c, p, o->tmax);
        goto out;
    }
    foilx_status os = foilx_orbit_compute(res, p, s0, o, 1, msg, sizeof msg);
    status = 1;
    if (os == FOILX_ENOMEM || (os == FOILX_OK && track_of(&tr, res, p) != 0))
    {
        cli_error(c, "out of memory recording the trajectory");
        goto out;
    }
    if (os == FOILX_ENUMERIC)
    {
        cli_error(c, "cannot allocate the integrator");
        goto out;
    }
    if (os != FOILX_OK)
    {
        cli_error(c, "%s", msg);
        status = 2;
        goto out;
    }
    static char params[32768];
    snprintf(params, sizeof params, "a=%s q1=%s q2=%s R=%s rho=%s m=%s", cli_param_given(c, p, "a"),
             cli_param_given(c, p, "q1"), cli_param_given(c, p, "q2"), cli_param_given(c, p, "R"),
             cli_param_given(c, p, "rho"), cli_param_given(c, p, "m"));
    cli_out *oc = NULL;
    FILE *fc = NULL;
    /* The CSV and the figure land together or not at all. */
    cli_out_group_begin();
    if (csv != NULL)
    {
        fc = cli_out_open(&oc, csv);
        if (fc == NULL)
        {
            cli_error(c, "%s: cannot be written (%s)", cli_show(csv), strerror(errno));
            cli_out_group_end(0);
            status = 2;
            goto out;
        }
        write_csv(fc, &tr, res, params);
    }
    if (fig != NULL
        && orbit_draw(fig, p, tr.v, tr.n, foilx_outcome_name(res->outcome), res->t, params, msg, sizeof msg) != 0)
    {
        if (fc != NULL)
            cli_out_abort(oc);
        cli_out_group_end(0);
        cli_error(c, "%s", msg);
        goto out;
    }
    if (fc != NULL && cli_out_commit(oc) != 0)
    {
        cli_out_group_end(0);
        cli_write_error(c, csv);
        goto out;
    }
    if (cli_out_group_end(1) != 0)
    {
        cli_write_error(c, fig != NULL ? fig : csv);
        goto out;
    }
    FILE *so = (csv != NULL && !strcmp(csv, "-")) ? stderr : stdout;
    const char *why = res->reason;
    fprintf(so, "# foilx orbit: parameters (exact rationals, rounded to double) %s\n", params);
    fprintf(so, "# heuristic: GSL %s, epsabs %g, epsrel %g, contact at d = R(1 + %g), tmax %g\n",
           o->method, o->epsabs, o->epsrel, o->contact_gap, o->tmax);
    fprintf(so, "initial state: x = %.17g, y = %.17g, px = %.17g, py = %.17g\n", s0[0], s0[1], s0[2], s0[3]);
    fprintf(so, "energy H(0): %.17g\n", res->H0);
    fprintf(so, "outcome: %s%s%s\n", foilx_outcome_name(res->outcome), why[0] ? " - " : "", why);
    fprintf(so, "event time: %.12g\n", res->t);
    if (res->outcome == FOILX_OUTCOME_FALLS_LEFT || res->outcome == FOILX_OUTCOME_FALLS_RIGHT)
        fprintf(so, "contact (d = R) extrapolated at: %.12g\n", res->t_contact);
    fprintf(so, "final state: x = %.12g, y = %.12g, px = %.12g, py = %.12g\n", res->s[0], res->s[1],
           res->s[2], res->s[3]);
    fprintf(so, "relative energy drift: %.3e\n", res->drift);
    fprintf(so, "steps: %ld accepted, %ld right-hand side evaluations\n", res->nsteps, res->nrhs);
    if (csv != NULL && strcmp(csv, "-"))
        fprintf(so, "trajectory: %s\n", csv);
    if (fig != NULL)
        fprintf(so, "figure: %s\n", fig);
    /* undecided (still running at tmax) or failed: not done */
    status = (res->outcome == FOILX_OUTCOME_FAILED || res->outcome == FOILX_OUTCOME_UNDECIDED) ? 1 : 0;
out:
    free(tr.v);
    foilx_orbit_clear(res);
    foilx_params_free(p);
    return status;
}

int reproduce_dyn_run(reproduce_t r, int (*cmd)(int, char **), const char *log, const char *const *args)
{
    enum { MAXA = 48 };
    char *argv[MAXA + 1], logpath[4096];
    int argc = 0, st;
    for (; args[argc] != NULL && argc < MAXA; argc++)
    {
        const char *at = strchr(args[argc], '@');
        size_t n = strlen(args[argc]) + strlen(r->outdir) + 1;
        argv[argc] = malloc(n);
        if (at != NULL)
            snprintf(argv[argc], n, "%.*s%s%s", (int) (at - args[argc]), args[argc], r->outdir, at + 1);
        else
            snprintf(argv[argc], n, "%s", args[argc]);
    }
    argv[argc] = NULL;
    reproduce_path(logpath, sizeof logpath, r, log);
    st = dyn_cli_run_logged(cmd, argc, argv, logpath);
    if (st == 0)
    {
        fprintf(r->index, "\nCommand (DIR = the output directory): `foilx");
        for (int k = 0; k < argc; k++)
        {
            const char *at = strchr(args[k], '@');
            if (at != NULL)
                fprintf(r->index, " %.*sDIR%s", (int) (at - args[k]), args[k], at + 1);
            else
                fprintf(r->index, " %s", args[k]);
        }
        fprintf(r->index, "`\n\n");
        /* The values the command printed, in the index. */
        FILE *fp = fopen(logpath, "r");
        if (fp != NULL)
        {
            char line[1024];
            fprintf(r->index, "```\n");
            while (fgets(line, sizeof line, fp) != NULL)
                fputs(line, r->index);
            fprintf(r->index, "```\n\n");
            fclose(fp);
        }
        reproduce_add_file(r, log, "the values printed by the command (parameters, energies, checks)");
    }
    for (int k = 0; k < argc; k++)
        free(argv[k]);
    return st;
}

int reproduce_dyn_figure(reproduce_t r, int (*cmd)(int, char **), const char *log, const char *const *args,
                         const char *fig, const char *caption, const char *csv, const char *csv_description)
{
    int st = reproduce_dyn_run(r, cmd, log, args);
    if (st == 0)
    {
        reproduce_add_figure(r, fig, caption);
        if (csv != NULL)
            reproduce_add_file(r, csv, csv_description);
    }
    return st;
}
