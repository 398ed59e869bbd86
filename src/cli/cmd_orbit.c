/* foilx orbit: one trajectory of (1.5): outcome, event time, energy drift,
   the trajectory as CSV and optionally a figure over the contours of U. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "dyn_cli.h"
#include "fig.h"
#include "figx_plot.h"
#include "output.h"
#include "dyn_reproduce.h"
#include "dyn_valid.h"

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

typedef struct
{
    double *v;   /* rows of 6: t x y px py H */
    long n, alloc;
    const model_d_struct *M;
    int oom;
}
track_struct;

static int record(void *arg, double t, const double *s)
{
    track_struct *tr = arg;
    if (tr->n == tr->alloc)
    {
        long na = tr->alloc ? 2 * tr->alloc : 1024;
        double *nv = realloc(tr->v, na * 6 * sizeof(double));
        if (nv == NULL)
        {
            tr->oom = 1;
            return 1;
        }
        tr->v = nv;
        tr->alloc = na;
    }
    double *r = tr->v + 6 * tr->n++;
    r[0] = t;
    memcpy(r + 1, s, 4 * sizeof(double));
    r[5] = model_d_hamiltonian(tr->M, s);
    return 0;
}

static void write_csv(FILE *fp, const track_struct *tr, const dyn_result_t res, const char *params)
{
    fprintf(fp, "# foilx orbit (heuristic integration); %s\n# outcome %s, event time %.12g, "
                "relative energy drift %.3e\n", params, dyn_outcome_name(res->outcome), res->t, res->drift);
    fprintf(fp, "t,x,y,px,py,H\n");
    for (long k = 0; k < tr->n; k++)
    {
        const double *r = tr->v + 6 * k;
        fprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", r[0], r[1], r[2], r[3], r[4], r[5]);
    }
}

static int draw(const char *path, const model_d_t M, const track_struct *tr, const dyn_result_t res,
                const char *params, char *msg, size_t len)
{
    double xlo = -M->a - 1.5 * M->R, xhi = M->a + 1.5 * M->R, ylo = -1.5 * M->R, yhi = 1.5 * M->R;
    for (long k = 0; k < tr->n; k++)
    {
        const double *r = tr->v + 6 * k;
        xlo = fmin(xlo, r[1]); xhi = fmax(xhi, r[1]);
        ylo = fmin(ylo, r[2]); yhi = fmax(yhi, r[2]);
    }
    double pad = 0.06 * fmax(xhi - xlo, yhi - ylo);
    xlo -= pad; xhi += pad; ylo -= pad; yhi += pad;
    yhi += 0.3 * (yhi - ylo);  /* room for the legend */
    /* Equal axes: the page follows the box's aspect (within limits). */
    double aspect = fmin(1.4, fmax(0.45, (yhi - ylo) / (xhi - xlo)));
    int height = (int) (FIG_COLUMN_WIDTH * aspect * 0.92 + 60);
    fig_t f;
    figx_field_t F;
    if (figx_field_init(F, 240, 240, xlo, xhi, ylo, yhi) != 0)
    {
        snprintf(msg, len, "out of memory");
        return -1;
    }
    figx_field_set_U(F, M);
    if (fig_open(f, path, FIG_COLUMN_WIDTH, height, msg, len) != 0)
    {
        figx_field_clear(F);
        return -1;
    }
    PLFLT lev[16];
    int nl = figx_levels_quantile(lev, 16, F, 0.03, 0.97);
    plschr(0, 0.8);
    plenv(xlo, xhi, ylo, yhi, 1, 0);
    pllab("x#dc#u [L]", "y#dc#u [L]", "");
    plmtex("t", 1.2, 0.5, 0.5, params);
    figx_contour(F, lev, nl, 3, 1, 1);
    figx_contact_circles(M, 5, 1, 2, 0);
    PLFLT *x = malloc(tr->n * sizeof(PLFLT)), *y = malloc(tr->n * sizeof(PLFLT));
    if (x != NULL && y != NULL && tr->n > 0)
    {
        for (long k = 0; k < tr->n; k++)
        {
            x[k] = tr->v[6 * k + 1];
            y[k] = tr->v[6 * k + 2];
        }
        plcol0(6);
        plwidth(2);
        plline(tr->n, x, y);
        plwidth(1);
        double sx = x[0], sy = y[0], ex = x[tr->n - 1], ey = y[tr->n - 1];
        figx_points(1, &sx, &sy, 1, 1.0);
        figx_points(1, &ex, &ey, 5, 1.0);
    }
    free(x);
    free(y);
    char out[96];
    snprintf(out, sizeof out, "trajectory: %s at t = %.4g", dyn_outcome_name(res->outcome), res->t);
    const char *text[4] = { out, "start", "contact circles (2.2)", "contours of U" };
    const char kind[4] = { 'l', 's', 'l', 'l' };
    const int col[4] = { 6, 1, 5, 3 };
    figx_legend(4, text, kind, col, NULL, PL_POSITION_TOP | PL_POSITION_RIGHT);
    figx_field_clear(F);
    return figx_close(f, path, msg, len);
}

static void print_ball(FILE *fp, const char *name, const arb_t x, int json)
{
    char *m = foilx_arb_mid_str(x, 17), *r = foilx_arb_rad_str(x, 17);
    if (json)
        fprintf(fp, "\"%s\": \"%s\", \"%s_radius\": \"%s\"", name, m, name, r);
    else
        fprintf(fp, "%s = %s +/- %s", name, m, r);
    flint_free(m);
    flint_free(r);
}

/* foilx orbit --certify: returns the exit status (0 decided, 1 undecided/failed, 2 usage). */
static int certify_run(cli_t c, const foilx_params_t p, double tmax)
{
    static const char *names[4] = { "x0", "y0", "px0", "py0" };
    static const char *sn[4] = { "x", "y", "px", "py" };
    arb_struct s[4];
    fmpq_t q;
    dyn_valid_opts_t o;
    dyn_valid_result_t res;
    int json = cli_has(c, "json"), status = 2;
    fmpq_init(q);
    for (int i = 0; i < 4; i++)
        arb_init(s + i);
    for (int i = 0; i < 4; i++)
    {
        if (!foilx_rational_parse(q, cli_str(c, names[i], "0")))
        {
            cli_error(c, "--%s %s: not a number", names[i], cli_str(c, names[i], "0"));
            goto out;
        }
        arb_set_fmpq(s + i, q, 128);
    }
    const char *meth;
    if (!cli_choice(&meth, c, "valid-method", "auto", "auto|direct|lohner"))
        goto out;
    dyn_valid_opts_init(o);
    o->tmax = tmax;
    if (strcmp(meth, "auto"))
        dyn_valid_method_from_name(&o->method, meth);
    dyn_valid_result_init(res);
    double t0 = foilx_wall_seconds();
    int st = dyn_valid_outcome(res, p, s, o);
    /* auto: the Lohner method where the direct enclosure outgrew (long runs) */
    if (!strcmp(meth, "auto") && st == DYN_VALID_UNDECIDED && res->reason != NULL
        && (strstr(res->reason, "max_rad") || strstr(res->reason, "underflow")))
    {
        o->method = DYN_VALID_LOHNER;
        st = dyn_valid_outcome(res, p, s, o);
    }
    double secs = foilx_wall_seconds() - t0;
    int decided = st <= DYN_VALID_ESCAPES;
    FILE *fp = stdout;
    if (json)
    {
        fprintf(fp, "{\"command\": \"orbit --certify\", \"certified\": %s, \"outcome\": \"%s\", \"reason\": ",
                decided ? "true" : "false", dyn_valid_status_name(st));
        if (res->reason)
            foilx_json_string(fp, res->reason);
        else
            fprintf(fp, "null");
        fprintf(fp, ",\n  \"parameters\": {\"a\": \"%s\", \"q1\": \"%s\", \"q2\": \"%s\", \"R\": \"%s\", "
                    "\"rho\": \"%s\", \"m\": \"%s\"},\n  ", p->a_text, p->q1_text, p->q2_text, p->R_text,
                p->rho_text, p->m_text);
        print_ball(fp, st == DYN_VALID_FALLS_LEFT || st == DYN_VALID_FALLS_RIGHT ? "contact_time" : "time",
                   res->t, 1);
        fprintf(fp, ",\n  ");
        print_ball(fp, "H", res->H0, 1);
        fprintf(fp, ",\n  \"state_time\": ");
        {
            /* t_state is an exact dyadic number: its decimal (rounded) and its exact value */
            char *m = foilx_arb_mid_str(res->t_state, 30);
            fmpz_t man, ex;
            fmpz_init(man);
            fmpz_init(ex);
            arf_get_fmpz_2exp(man, ex, arb_midref(res->t_state));
            char *ms = fmpz_get_str(NULL, 10, man), *es = fmpz_get_str(NULL, 10, ex);
            fprintf(fp, "\"%s\", \"state_time_exact\": \"%s*2^%s\", \"state\": {", m, ms, es);
            flint_free(ms);
            flint_free(es);
            fmpz_clear(man);
            fmpz_clear(ex);
            flint_free(m);
        }
        for (int i = 0; i < 4; i++)
        {
            print_ball(fp, sn[i], res->s + i, 1);
            fprintf(fp, i < 3 ? ", " : "},\n  ");
        }
        fprintf(fp, "\"annulus_gap\": %.17g, \"escape_radius\": %.17g, \"steps\": %ld, \"order\": %ld, "
                    "\"prec\": %ld, \"method\": \"%s\", \"seconds\": %.6f}\n", res->gap, res->r_esc, res->nsteps,
                (long) o->order, (long) o->prec, dyn_valid_method_name(o->method), secs);
    }
    else
    {
        fprintf(fp, "# foilx orbit --certify: validated Taylor integration in Arb balls (%s method, order %ld, %ld bits), "
                    "CERTIFIED unless undecided\n", dyn_valid_method_name(o->method), (long) o->order, (long) o->prec);
        fprintf(fp, "# parameters (exact rationals) a=%s q1=%s q2=%s R=%s rho=%s m=%s; initial state exact decimals\n",
                p->a_text, p->q1_text, p->q2_text, p->R_text, p->rho_text, p->m_text);
        fprintf(fp, "energy: ");
        print_ball(fp, "H", res->H0, 0);
        fprintf(fp, "\noutcome: %s%s%s%s\n", dyn_valid_status_name(st), decided ? " (certified)" : "",
                res->reason ? " - " : "", res->reason ? res->reason : "");
        if (st == DYN_VALID_FALLS_LEFT || st == DYN_VALID_FALLS_RIGHT)
        {
            fprintf(fp, "contact time (the foil touches the circle): ");
            print_ball(fp, "t", res->t, 0);
            fprintf(fp, "\n  the momentum is unbounded at the contact; state enclosure at the last validated time,\n"
                        "  inside the annulus d <= R (1 + %g) moving inwards:\n", res->gap);
        }
        else if (st == DYN_VALID_ESCAPES)
            fprintf(fp, "escape proven: |z| >= %g with z.p > 0 and H > 0 (never returns); state there:\n", res->r_esc);
        else
            fprintf(fp, "last validated state:\n");
        {
            char *m = foilx_arb_mid_str(res->t_state, 30);
            fprintf(fp, "  t = %s (an exact dyadic number, shown to 30 digits)\n", m);
            flint_free(m);
        }
        for (int i = 0; i < 4; i++)
        {
            fprintf(fp, "  ");
            print_ball(fp, sn[i], res->s + i, 0);
            fprintf(fp, "\n");
        }
        fprintf(fp, "steps: %ld validated, %.3f s\n", res->nsteps, secs);
    }
    status = decided ? 0 : 1;
    dyn_valid_result_clear(res);
out:
    fmpq_clear(q);
    for (int i = 0; i < 4; i++)
        arb_clear(s + i);
    return status;
}

int cmd_orbit(int argc, char **argv)
{
    cli_t c;
    foilx_params_t p;
    dyn_opts_t o;
    double s0[4];
    int st = cli_parse(c, "orbit", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    foilx_params_init(p);
    dyn_opts_init(o);
    if (!cli_params(p, c))
        goto out;
    if (!cli_has(c, "x0") || !cli_has(c, "y0"))
    {
        cli_error(c, "--x0 and --y0 are required");
        goto out;
    }
    if (!dyn_cli_number(s0 + 0, c, "x0", NULL) || !dyn_cli_number(s0 + 1, c, "y0", NULL)
        || !dyn_cli_number(s0 + 2, c, "px0", "0") || !dyn_cli_number(s0 + 3, c, "py0", "0")
        || !dyn_cli_opts(o, c, 200))
        goto out;
    const char *fig;
    char msg[512], csvbuf[4096];
    if (!dyn_cli_figure(&fig, c, 0))
        goto out;
    const char *csv = dyn_cli_csv(csvbuf, sizeof csvbuf, c, fig);
    if (!dyn_cli_outputs(c, fig, csv, cli_has(c, "csv") ? "--csv" : "the CSV beside --out"))
        goto out;
    model_d_t M;
    model_d_init(M, p);
    if (!model_d_in_domain(M, s0[0], s0[1]))
    {
        cli_error(c, "initial position (%s, %s) is inside a contact disc (x -+ a)^2 + y^2 <= R^2",
                  cli_show(cli_str(c, "x0", "")), cli_show(cli_str(c, "y0", "")));
        goto out;
    }
    if (cli_has(c, "certify"))
    {
        status = certify_run(c, p, o->tmax);
        goto out;
    }
    dyn_integrator_t I;
    dyn_result_t res;
    track_struct tr = { NULL, 0, 0, M, 0 };
    if (dyn_integrator_init(I, M, o) != 0)
    {
        cli_error(c, "cannot allocate the integrator");
        status = 1;
        goto out;
    }
    dyn_integrator_run(res, I, s0, record, &tr);
    dyn_integrator_clear(I);
    status = 1;
    if (tr.oom)
    {
        cli_error(c, "out of memory recording the trajectory");
        free(tr.v);
        goto out;
    }
    static char params[32768];
    snprintf(params, sizeof params, "a=%s q1=%s q2=%s R=%s rho=%s m=%s", cli_param_text(c, p, "a"), cli_param_text(c, p, "q1"),
             cli_param_text(c, p, "q2"), cli_param_text(c, p, "R"), cli_param_text(c, p, "rho"), cli_param_text(c, p, "m"));
    foilx_outfile_t oc;
    FILE *fc = NULL;
    /* The CSV and the figure land together or not at all. */
    foilx_outfile_group_begin();
    if (csv != NULL)
    {
        fc = foilx_outfile_open(oc, csv);
        if (fc == NULL)
        {
            cli_error(c, "%s: cannot be written (%s)", cli_show(csv), strerror(errno));
            foilx_outfile_group_end(0);
            status = 2;
            free(tr.v);
            goto out;
        }
        write_csv(fc, &tr, res, params);
    }
    if (fig != NULL && draw(fig, M, &tr, res, params, msg, sizeof msg) != 0)
    {
        if (fc != NULL)
            foilx_outfile_abort(oc);
        foilx_outfile_group_end(0);
        cli_error(c, "%s", msg);
        free(tr.v);
        goto out;
    }
    if (fc != NULL && foilx_outfile_commit(oc) != 0)
    {
        foilx_outfile_group_end(0);
        cli_write_error(c, csv);
        free(tr.v);
        goto out;
    }
    if (foilx_outfile_group_end(1) != 0)
    {
        cli_write_error(c, fig != NULL ? fig : csv);
        free(tr.v);
        goto out;
    }
    free(tr.v);
    FILE *so = (csv != NULL && !strcmp(csv, "-")) ? stderr : stdout;
    fprintf(so, "# foilx orbit: parameters (exact rationals, rounded to double) %s\n", params);
    fprintf(so, "# heuristic: GSL %s, epsabs %g, epsrel %g, contact at d = R(1 + %g), tmax %g\n",
           o->stepper, o->epsabs, o->epsrel, o->contact_gap, o->tmax);
    fprintf(so, "initial state: x = %.17g, y = %.17g, px = %.17g, py = %.17g\n", s0[0], s0[1], s0[2], s0[3]);
    fprintf(so, "energy H(0): %.17g\n", res->H0);
    fprintf(so, "outcome: %s%s%s\n", dyn_outcome_name(res->outcome), res->reason ? " - " : "",
           res->reason ? res->reason : "");
    fprintf(so, "event time: %.12g\n", res->t);
    if (res->outcome == DYN_FALLS_LEFT || res->outcome == DYN_FALLS_RIGHT)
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
    status = (res->outcome == DYN_FAILED || res->outcome == DYN_UNDECIDED) ? 1 : 0;
out:
    foilx_params_clear(p);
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
