/* foilx sweep: outcome fractions of the starts of Figs. 5, 6, 7 across one
   parameter (a, q2, E or V), on a grid of parameter values, with the values
   where a fraction appears or vanishes bracketed by bisection (heuristic).
   Units (parameter value x block of starts) run on the local cores, or
   across MPI ranks (sweep_run.h); --resume checkpoints, --shard / foilx
   merge split the run into independent jobs. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "dyn_cli.h"
#include "dyn_sweep.h"
#include "fig.h"
#include "figx_plot.h"
#include "output.h"
#include "sweep_run.h"
#include "sweep_cmd.h"

static const char usage_text[] =
    "Usage: foilx sweep --param a|q2|E|V --range LO:HI [--values N] [--bisect K]\n"
    "                   [--param2 a|q2|E|V --range2 LO:HI [--values2 N2]]\n"
    "                   [--init rest|aimed|scatter] [--n N | --nx NX --ny NY] [--x LO:HI] [--y LO:HI]\n"
    "                   [--samples S [--seed SEED]] [--blocks B] [--csv FILE] [--json FILE] [--out FIG]\n"
    "                   [--resume FILE] [--shard I/N --part FILE] [parameters] [integrator options]\n\n"
    "Outcome fractions (falls-left, falls-right, escapes, undecided) of a set of starts for N\n"
    "values of one parameter, LO + k (HI - LO)/(N - 1) (exact rationals; q2 is swept with q1\n"
    "fixed, k = q2/q1 is reported). HEURISTIC floating-point integration (foilx orbit).\n"
    "Starts: --init rest, p = 0 (Fig. 5); aimed, speed V at the origin (2.5) (Fig. 6);\n"
    "scatter, from (b0, y0) upwards at energy E (Fig. 7, --n impact parameters over --b0).\n"
    "By default the starts are a grid (pixel centres; fractions are counts over the grid, no\n"
    "sampling interval); --samples S draws S uniform starts per value instead (seeded,\n"
    "the same starts for every value) with Wilson score 95 % intervals. Where a fraction is\n"
    "zero at one grid value and not at the next, the value where it appears or vanishes is\n"
    "bracketed by K bisection steps (heuristic: the same starts decide, and a fraction that\n"
    "appears and vanishes again between two grid values is not seen).\n"
    "With --param2 the values form an N x N2 grid of both parameters; the transitions are\n"
    "located along every grid line of either parameter, and --out draws one heat map of\n"
    "the fraction per outcome.\n"
    "Under mpirun (build with FOILX_MPI) the units (one value x one block of starts) are\n"
    "shared among the ranks; files are the same whatever the number of ranks or threads.\n"
    "--resume FILE appends completed units to FILE and skips those already in it;\n"
    "--shard I/N computes the I-th of N shares of the grid values' units into --part FILE,\n"
    "and 'foilx merge PART...' completes the run from the parts.";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "param", "NAME", "the parameter swept: a, q2, E (scatter) or V (aimed)" },
    { "range", "LO:HI", "its range (exact rationals)" },
    { "values", "N", "number of grid values of the parameter (default 11)" },
    { "param2", "NAME", "a second parameter (a grid of both): a, q2, E (scatter) or V (aimed)" },
    { "range2", "LO:HI", "its range (exact rationals)" },
    { "values2", "N2", "number of grid values of the second parameter (default 11)" },
    { "bisect", "K", "bisection steps per transition (default 6; 0 = none)" },
    { "init", "KIND", "rest (Fig. 5, default), aimed (Fig. 6) or scatter (Fig. 7)" },
    { "n", "N", "grid N x N of starts (rest, aimed; default 40) or N impact parameters (scatter; default 200)" },
    { "nx", "NX", "pixels along x" },
    { "ny", "NY", "pixels along y" },
    { "x", "LO:HI", "window of x (default -5:5)" },
    { "y", "LO:HI", "window of y (default -4:4)" },
    { "V", "V", "speed for --init aimed (default 1.5)" },
    { "E", "E", "energy for --init scatter (default 1)" },
    { "b0", "LO:HI", "impact parameters for --init scatter (default -6:6)" },
    { "y0", "Y0", "start line for --init scatter (default -30)" },
    { "samples", "S", "Monte Carlo: S uniform starts per value instead of the grid" },
    { "seed", "SEED", "seed of the Monte Carlo starts (default 1)" },
    { "blocks", "B", "units per parameter value (default 4)" },
    { "stride", "S", "grid: coarse lattice stride of the refinement (default 1 = every pixel)" },
    { "no-symmetry", NULL, "do not use the mirror symmetries" },
    { "early", NULL, "early classification by proven capture annuli (certified per unit: pays for large units)" },
    DYN_CLI_OPTS,
    { "csv", "FILE", "CSV, one row per parameter value (- for standard output)" },
    { "json", "FILE", "JSON: points and transitions" },
    { "out", "FIG", "stacked fractions against the parameter (.png, .svg, .pdf)" },
    { "resume", "FILE", "checkpoint: append completed units, skip those already there" },
    { "shard", "I/N", "compute only share I (0 <= I < N) of the grid values' units" },
    { "part", "FILE", "the partial result file of --shard" },
    { "no-progress", NULL, "no progress line on stderr" },
    { NULL, NULL, NULL }
};

/* The options that determine the results (the spec of unit files). */
static const char *const spec_opts[] = {
    "a", "q1", "q2", "R", "rho", "m", "param", "range", "values", "param2", "range2", "values2", "bisect", "init", "n", "nx", "ny",
    "x", "y", "V", "E", "b0", "y0", "samples", "seed", "blocks", "stride", "no-symmetry", "early",
    "stepper", "epsabs", "epsrel", "tmax", "contact-gap", "r-far", NULL
};

static const char *const frac_name[4] = { "falls-left", "falls-right", "escapes", "undecided" };

static int build_spec(char *spec, size_t len, const cli_t c)
{
    size_t n = 0;
    spec[0] = '\0';
    for (int k = 0; spec_opts[k] != NULL; k++)
    {
        if (!cli_has(c, spec_opts[k]))
            continue;
        const char *v = NULL;
        for (int j = 0; opts[j].name != NULL; j++)
            if (!strcmp(opts[j].name, spec_opts[k]) && opts[j].arg != NULL)
                v = cli_str(c, spec_opts[k], "");
        if (v != NULL && (strchr(v, '\t') || strchr(v, '\n') || v[0] == '\0'))
            return 0;
        int m = snprintf(spec + n, len - n, "%s--%s%s%s", n ? "\t" : "", spec_opts[k], v ? "\t" : "",
                         v ? v : "");
        if (m < 0 || (size_t) m >= len - n)
            return 0;
        n += m;
    }
    return 1;
}

typedef struct
{
    fmpq_t v, v2;      /* the values of the parameter(s) (v2 = 0 with one) */
    char *vs;          /* the unit key: "V" or "V,V2" */
    char *v1s, *v2s;   /* the values as text */
    int bisection;
    dyn_sweep_count c;
}
point;

typedef struct
{
    point *p;
    long n, alloc;
    int two;           /* two parameters */
}
pointlist;

static long points_find(const pointlist *L, const fmpq_t v, const fmpq_t v2)
{
    for (long k = 0; k < L->n; k++)
        if (fmpq_equal(L->p[k].v, v) && fmpq_equal(L->p[k].v2, v2))
            return k;
    return -1;
}

static point *points_add(pointlist *L, const fmpq_t v, const fmpq_t v2, int bisection)
{
    if (L->n == L->alloc)
    {
        long na = L->alloc ? 2 * L->alloc : 64;
        point *np = realloc(L->p, na * sizeof *np);
        if (np == NULL)
            return NULL;
        L->p = np;
        L->alloc = na;
    }
    point *q = L->p + L->n++;
    fmpq_init(q->v);
    fmpq_init(q->v2);
    fmpq_set(q->v, v);
    fmpq_set(q->v2, v2);
    q->v1s = fmpq_get_str(NULL, 10, v);
    q->v2s = fmpq_get_str(NULL, 10, v2);
    q->vs = flint_malloc(strlen(q->v1s) + strlen(q->v2s) + 2);
    if (L->two)
        sprintf(q->vs, "%s,%s", q->v1s, q->v2s);
    else
        strcpy(q->vs, q->v1s);
    q->bisection = bisection;
    dyn_sweep_count_zero(&q->c);
    return q;
}

static void points_clear(pointlist *L)
{
    for (long k = 0; k < L->n; k++)
    {
        fmpq_clear(L->p[k].v);
        fmpq_clear(L->p[k].v2);
        flint_free(L->p[k].vs);
        flint_free(L->p[k].v1s);
        flint_free(L->p[k].v2s);
    }
    free(L->p);
    L->p = NULL;
    L->n = L->alloc = 0;
}

/* Rows by the second parameter, then the first. */
static int point_cmp(const void *a, const void *b)
{
    int c = fmpq_cmp(((const point *) a)->v2, ((const point *) b)->v2);
    return c ? c : fmpq_cmp(((const point *) a)->v, ((const point *) b)->v);
}

/* Units of the points first..last-1 (all blocks); units with index
   u % shard_n != shard_i are left out when shard_n > 0. */
static int run_points(sweep_run_t r, pointlist *L, long first, long last, long shard_i, long shard_n,
                      const char *phase, long *nunits_out, char ***values_out, int **blocks_out,
                      dyn_sweep_count **c_out, char *msg, size_t len)
{
    int B = r->sp->blocks;
    long nu = 0, total = (last - first) * B;
    char **values = calloc(total > 0 ? total : 1, sizeof(char *));
    int *blocks = calloc(total > 0 ? total : 1, sizeof(int));
    dyn_sweep_count *c = calloc(total > 0 ? total : 1, sizeof(dyn_sweep_count));
    if (values == NULL || blocks == NULL || c == NULL)
    {
        free(values); free(blocks); free(c);
        snprintf(msg, len, "out of memory");
        return -1;
    }
    for (long u = 0; u < total; u++)
        if (shard_n <= 0 || u % shard_n == shard_i)
        {
            values[nu] = L->p[first + u / B].vs;
            blocks[nu] = (int) (u % B);
            nu++;
        }
    int st = sweep_run_units(r, nu, values, blocks, c, phase, msg, len);
    if (st == 0 && shard_n <= 0)
        for (long u = 0; u < nu; u++)
            dyn_sweep_count_add(&L->p[first + u / B].c, c + u);
    if (st == 0 && nunits_out != NULL)
    {
        *nunits_out = nu;
        *values_out = values;
        *blocks_out = blocks;
        *c_out = c;
        return 0;
    }
    free(values); free(blocks); free(c);
    return st;
}

typedef struct
{
    int f;          /* fraction index */
    int axis;       /* 0: along the first parameter (at v2 = at), 1: along the second (at v = at) */
    fmpq_t at;
    fmpq_t lo, hi;
    int zlo;        /* fraction zero at lo */
    int active;
    int steps;
}
chain;

static double ratd(const fmpq_t q)
{
    return fmpq_get_d(q);
}

/* The second parameter of a two-parameter sweep (param < 0: none). */
typedef struct
{
    int param;
    fmpq_t lo, hi;
    long n;
}
second_param;

/* isq2: which parameter is q2 (1 the first, 2 the second, 0 neither). */
static void write_csv(FILE *fp, const pointlist *L, const char *hdr, int mc, int isq2, const fmpq_t q1)
{
    fputs(hdr, fp);
    fprintf(fp, "index,kind,value,value_double,%s%sstarts,in_disc,falls_left,falls_right,escapes,undecided,failed",
            L->two ? "value2,value2_double," : "", isq2 ? "k,k_double," : "");
    for (int f = 0; f < 4; f++)
        fprintf(fp, ",f_%s,f_%s_lo,f_%s_hi", f == 0 ? "left" : f == 1 ? "right" : f == 2 ? "escapes" : "undecided",
                f == 0 ? "left" : f == 1 ? "right" : f == 2 ? "escapes" : "undecided",
                f == 0 ? "left" : f == 1 ? "right" : f == 2 ? "escapes" : "undecided");
    fprintf(fp, ",max_drift,trajectories,steps,decided_early\n");
    fmpq_t k;
    fmpq_init(k);
    for (long i = 0; i < L->n; i++)
    {
        const point *p = L->p + i;
        const dyn_sweep_count *c = &p->c;
        long n = dyn_sweep_count_physical(c);
        double f[4];
        dyn_sweep_fractions(f, c);
        fprintf(fp, "%ld,%s,%s,%.17g,", i, p->bisection ? "bisection" : "grid", p->v1s, ratd(p->v));
        if (L->two)
            fprintf(fp, "%s,%.17g,", p->v2s, ratd(p->v2));
        if (isq2)
        {
            if (fmpq_is_zero(q1))
                fprintf(fp, ",,");
            else
            {
                fmpq_div(k, isq2 == 2 ? p->v2 : p->v, q1);
                char *ks = fmpq_get_str(NULL, 10, k);
                fprintf(fp, "%s,%.17g,", ks, ratd(k));
                flint_free(ks);
            }
        }
        fprintf(fp, "%ld,%ld,%ld,%ld,%ld,%ld,%ld", n, c->count[5], c->count[0], c->count[1], c->count[2],
                c->count[3], c->count[4]);
        for (int j = 0; j < 4; j++)
        {
            long x = j < 3 ? c->count[j] : c->count[3] + c->count[4];
            fprintf(fp, ",%.9g", f[j]);
            if (mc)
            {
                double lo, hi;
                dyn_sweep_wilson(&lo, &hi, x, n, DYN_SWEEP_Z95);
                fprintf(fp, ",%.9g,%.9g", lo, hi);
            }
            else
                fprintf(fp, ",,");
        }
        fprintf(fp, ",%.3e,%ld,%ld,%ld\n", c->max_drift, c->ntraj, c->nsteps, c->nearly);
    }
    fmpq_clear(k);
}

static void json_rat(FILE *fp, const fmpq_t q)
{
    char *s = fmpq_get_str(NULL, 10, q);
    foilx_json_string(fp, s);
    flint_free(s);
}

static void write_json(FILE *fp, const pointlist *L, chain *ch, long nch, const dyn_sweep_spec_t sp,
                       const foilx_params_t p, const dyn_opts_t o, const fmpq_t lo, const fmpq_t hi,
                       long nvalues, long bisect, const second_param *S2)
{
    int mc = sp->samples > 0;
    fprintf(fp, "{\n  \"command\": \"sweep\",\n  \"heuristic\": true,\n  \"parameter\": \"%s\",\n",
            dyn_sweep_param_name(sp->param));
    fprintf(fp, "  \"range\": [");
    json_rat(fp, lo);
    fprintf(fp, ", ");
    json_rat(fp, hi);
    fprintf(fp, "],\n  \"grid_values\": %ld,\n", nvalues);
    if (S2->param >= 0)
    {
        fprintf(fp, "  \"parameter2\": \"%s\",\n  \"range2\": [", dyn_sweep_param_name(S2->param));
        json_rat(fp, S2->lo);
        fprintf(fp, ", ");
        json_rat(fp, S2->hi);
        fprintf(fp, "],\n  \"grid_values2\": %ld,\n", S2->n);
    }
    fprintf(fp, "  \"bisection_steps\": %ld,\n  \"blocks\": %d,\n", bisect, sp->blocks);
    fprintf(fp, "  \"parameters\": {\"a\": ");
    foilx_json_string(fp, p->a_text);
    fprintf(fp, ", \"q1\": ");
    foilx_json_string(fp, p->q1_text);
    fprintf(fp, ", \"q2\": ");
    foilx_json_string(fp, p->q2_text);
    fprintf(fp, ", \"R\": ");
    foilx_json_string(fp, p->R_text);
    fprintf(fp, ", \"rho\": ");
    foilx_json_string(fp, p->rho_text);
    fprintf(fp, ", \"m\": ");
    foilx_json_string(fp, p->m_text);
    fprintf(fp, "},\n  \"starts\": {\"kind\": \"%s\", \"method\": \"%s\"", dyn_sweep_starts_name(sp->starts),
            mc ? "monte-carlo" : "grid");
    if (mc)
        fprintf(fp, ", \"samples\": %ld, \"seed\": %llu, \"interval\": \"Wilson score, 95 %%\"", sp->samples,
                (unsigned long long) sp->seed);
    else if (sp->starts == DYN_SWEEP_SCATTER)
        fprintf(fp, ", \"n\": %d, \"interval\": null", sp->nx);
    else
        fprintf(fp, ", \"nx\": %d, \"ny\": %d, \"stride\": %d, \"interval\": null", sp->nx, sp->ny, sp->stride);
    if (sp->starts == DYN_SWEEP_SCATTER)
        fprintf(fp, ", \"b0\": [%.17g, %.17g], \"y0\": %.17g", sp->blo, sp->bhi, sp->y0);
    else
        fprintf(fp, ", \"window\": [%.17g, %.17g, %.17g, %.17g]", sp->xlo, sp->xhi, sp->ylo, sp->yhi);
    if (sp->starts == DYN_SWEEP_AIMED && sp->param != DYN_SWEEP_PARAM_V)
        fprintf(fp, ", \"V\": %.17g", sp->V);
    if (sp->starts == DYN_SWEEP_SCATTER && sp->param != DYN_SWEEP_PARAM_E)
        fprintf(fp, ", \"E\": %.17g", sp->E);
    fprintf(fp, ", \"symmetry\": %s, \"early\": %s},\n", sp->symmetry ? "true" : "false",
            sp->early ? "true" : "false");
    fprintf(fp, "  \"integrator\": {\"stepper\": \"%s\", \"epsabs\": %.17g, \"epsrel\": %.17g, \"tmax\": %.17g, "
            "\"contact_gap\": %.17g, \"r_far\": %.17g},\n", o->stepper, o->epsabs, o->epsrel, o->tmax,
            o->contact_gap, o->r_far);
    fprintf(fp, "  \"points\": [");
    for (long i = 0; i < L->n; i++)
    {
        const point *q = L->p + i;
        const dyn_sweep_count *c = &q->c;
        long n = dyn_sweep_count_physical(c);
        double f[4];
        dyn_sweep_fractions(f, c);
        fprintf(fp, "%s\n    {\"value\": ", i ? "," : "");
        foilx_json_string(fp, q->v1s);
        fprintf(fp, ", \"value_double\": %.17g", ratd(q->v));
        if (L->two)
        {
            fprintf(fp, ", \"value2\": ");
            foilx_json_string(fp, q->v2s);
            fprintf(fp, ", \"value2_double\": %.17g", ratd(q->v2));
        }
        fprintf(fp, ", \"kind\": \"%s\", \"starts\": %ld, \"in_disc\": %ld, \"counts\": {",
                q->bisection ? "bisection" : "grid", n, c->count[5]);
        for (int j = 0; j < 5; j++)
            fprintf(fp, "%s\"%s\": %ld", j ? ", " : "", j < 4 ? frac_name[j] : "failed", c->count[j]);
        fprintf(fp, "}, \"fractions\": {");
        for (int j = 0; j < 4; j++)
            fprintf(fp, "%s\"%s\": %.9g", j ? ", " : "", frac_name[j], f[j]);
        fprintf(fp, "}");
        if (mc)
        {
            fprintf(fp, ", \"intervals\": {");
            for (int j = 0; j < 4; j++)
            {
                double lo2, hi2;
                long x = j < 3 ? c->count[j] : c->count[3] + c->count[4];
                dyn_sweep_wilson(&lo2, &hi2, x, n, DYN_SWEEP_Z95);
                fprintf(fp, "%s\"%s\": [%.9g, %.9g]", j ? ", " : "", frac_name[j], lo2, hi2);
            }
            fprintf(fp, "}");
        }
        fprintf(fp, ", \"max_drift\": %.3e, \"trajectories\": %ld, \"steps\": %ld, \"decided_early\": %ld}",
                c->max_drift, c->ntraj, c->nsteps, c->nearly);
    }
    fprintf(fp, "\n  ],\n  \"transitions\": [");
    for (long k = 0; k < nch; k++)
    {
        fmpq_t mid;
        fmpq_init(mid);
        fmpq_add(mid, ch[k].lo, ch[k].hi);
        fmpq_div_2exp(mid, mid, 1);
        fprintf(fp, "%s\n    {\"fraction\": \"%s\", \"event\": \"%s\", ", k ? "," : "",
                frac_name[ch[k].f], ch[k].zlo ? "appears" : "vanishes");
        if (S2->param >= 0)
        {
            fprintf(fp, "\"along\": \"%s\", \"at\": {\"parameter\": \"%s\", \"value\": ",
                    dyn_sweep_param_name(ch[k].axis ? (dyn_sweep_param) S2->param : sp->param),
                    dyn_sweep_param_name(ch[k].axis ? sp->param : (dyn_sweep_param) S2->param));
            json_rat(fp, ch[k].at);
            fprintf(fp, ", \"value_double\": %.17g}, ", ratd(ch[k].at));
        }
        fprintf(fp, "\"between\": [");
        json_rat(fp, ch[k].lo);
        fprintf(fp, ", ");
        json_rat(fp, ch[k].hi);
        fprintf(fp, "], \"between_double\": [%.17g, %.17g], \"estimate\": %.17g, \"bisection_steps\": %d, "
                "\"method\": \"bisection between grid values (heuristic)\"}",
                ratd(ch[k].lo), ratd(ch[k].hi), ratd(mid), ch[k].steps);
        fmpq_clear(mid);
    }
    fprintf(fp, "%s]\n}\n", nch ? "\n  " : "");
}

static int draw(const char *path, const pointlist *L, const dyn_sweep_spec_t sp, const char *title,
                char *msg, size_t len)
{
    fig_t f;
    if (fig_open(f, path, FIG_COLUMN_WIDTH, 420, msg, len) != 0)
        return -1;
    double x0 = ratd(L->p[0].v), x1 = ratd(L->p[L->n - 1].v);
    if (!(x1 > x0))
        x1 = x0 + 1;
    plschr(0, 0.8);
    figx_frame(x0, x1, 0, 1, 0, 0.22);
    /* Colours 2..5: left, right, escapes, undecided. */
    plscol0(2, 90, 90, 90);
    plscol0(3, 190, 190, 190);
    plscol0(4, 120, 170, 230);
    plscol0(5, 230, 140, 0);
    double *bot = calloc(L->n, sizeof(double));
    PLFLT *px = malloc((2 * L->n + 2) * sizeof(PLFLT)), *py = malloc((2 * L->n + 2) * sizeof(PLFLT));
    if (bot == NULL || px == NULL || py == NULL)
    {
        free(bot); free(px); free(py);
        fig_abort(f);
        snprintf(msg, len, "out of memory");
        return -1;
    }
    for (int j = 0; j < 4; j++)
    {
        int m = 0;
        double fr[4];
        for (long i = 0; i < L->n; i++)
        {
            dyn_sweep_fractions(fr, &L->p[i].c);
            px[m] = ratd(L->p[i].v);
            py[m++] = bot[i] + fr[j];
        }
        for (long i = L->n - 1; i >= 0; i--)
        {
            px[m] = ratd(L->p[i].v);
            py[m++] = bot[i];
        }
        plcol0(2 + j);
        if (L->n >= 2)
            plfill(m, px, py);
        for (long i = 0; i < L->n; i++)
        {
            dyn_sweep_fractions(fr, &L->p[i].c);
            bot[i] += fr[j];
        }
    }
    plcol0(1);
    plbox("bcnst", 0, 0, "bcnstv", 0, 0);
    char xl[64];
    snprintf(xl, sizeof xl, "%s", sp->param == DYN_SWEEP_PARAM_Q2 ? "q#d2#u (q#d1#u fixed)" : dyn_sweep_param_name(sp->param));
    pllab(xl, "fraction of the starts", "");
    plmtex("t", 1.0, 0.5, 0.5, title);
    const char *text[4] = { "falls onto the left source", "falls onto the right source", "escapes to infinity",
                            "undecided (time limit)" };
    const char kind[4] = { 'b', 'b', 'b', 'b' };
    const int col[4] = { 2, 3, 4, 5 };
    figx_legend_below(4, text, kind, col, NULL, 2);
    free(bot); free(px); free(py);
    return figx_close(f, path, msg, len);
}

/* Two parameters: one heat map per outcome of its fraction over the grid of
   (first, second) values (grey: 0 white, 1 black; bisection points are in
   the files only), with the level 1/2 drawn in orange. gf[4 (j n1 + i) + f]. */
static int draw2(const char *path, const double *gf, long n1, long n2, const fmpq_t lo, const fmpq_t hi,
                 const dyn_sweep_spec_t sp, const second_param *S2, const char *title, char *msg, size_t len)
{
    fig_t f;
    double x0 = ratd(lo), x1 = ratd(hi), y0 = ratd(S2->lo), y1 = ratd(S2->hi);
    double hx = n1 > 1 ? (x1 - x0) / (n1 - 1) : 1, hy = n2 > 1 ? (y1 - y0) / (n2 - 1) : 1;
    double ex0 = x0 - hx / 2, ex1 = x1 + hx / 2, ey0 = y0 - hy / 2, ey1 = y1 + hy / 2;
    PLFLT **img;
    plAlloc2dGrid(&img, n1, n2);
    if (fig_open(f, path, FIG_COLUMN_WIDTH, 640, msg, len) != 0)
    {
        plFree2dGrid(img, n1, n2);
        return -1;
    }
    pladv(0);
    plschr(0, 0.65);
    figx_cmap1_grey(1.0, 0.0);
    plscol0(5, 230, 120, 0);
    const char *text[4] = { "falls onto the left source", "falls onto the right source", "escapes to infinity",
                            "undecided (time limit)" };
    char xl[64], yl[64];
    snprintf(xl, sizeof xl, "%s", sp->param == DYN_SWEEP_PARAM_Q2 ? "q#d2#u" : dyn_sweep_param_name(sp->param));
    snprintf(yl, sizeof yl, "%s", S2->param == DYN_SWEEP_PARAM_Q2 ? "q#d2#u" : dyn_sweep_param_name(S2->param));
    for (int k = 0; k < 4; k++)
    {
        double vx0 = k % 2 ? 0.57 : 0.10, vy1 = k < 2 ? 0.91 : 0.51;
        figx_frame_at(ex0, ex1, ey0, ey1, vx0, vx0 + 0.36, vy1 - 0.31, vy1);
        /* One filled cell per grid point, centred on it. */
        for (long i = 0; i < n1; i++)
            for (long j = 0; j < n2; j++)
            {
                img[i][j] = gf[4 * (j * n1 + i) + k];
                double cx = x0 + i * hx, cy = y0 + j * hy;
                PLFLT bx[4] = { cx - hx / 2, cx + hx / 2, cx + hx / 2, cx - hx / 2 };
                PLFLT by[4] = { cy - hy / 2, cy - hy / 2, cy + hy / 2, cy + hy / 2 };
                plcol1(img[i][j]);
                plfill(4, bx, by);
            }
        if (n1 >= 2 && n2 >= 2)
        {
            figx_field_t F;
            if (figx_field_init(F, n1, n2, x0, x1, y0, y1) == 0)
            {
                for (long i = 0; i < n1; i++)
                    for (long j = 0; j < n2; j++)
                        F->z[i][j] = img[i][j];
                PLFLT half = 0.5;
                figx_contour(F, &half, 1, 5, 1, 1.5);
                figx_field_clear(F);
            }
        }
        plcol0(1);
        plbox("bcnst", 0, 0, "bcnstv", 0, 0);
        pllab(xl, yl, "");
        plmtex("t", 0.8, 0.5, 0.5, text[k]);
    }
    plvpor(0.10, 0.93, 0.04, 0.08);
    plwind(0, 1, 0, 1);
    for (int m = 0; m <= 100; m++)
    {
        PLFLT bx[4] = { m / 101.0, (m + 1) / 101.0, (m + 1) / 101.0, m / 101.0 }, by[4] = { 0, 0, 1, 1 };
        plcol1(m / 100.0);
        plfill(4, bx, by);
    }
    plcol0(1);
    plprec(1, 2);
    plbox("bcnt", 0.25, 0, "bc", 0, 0);
    plprec(0, 0);
    plmtex("t", 0.5, 0.5, 0.5, "fraction of the starts (0 white, 1 black); orange: fraction 1/2");
    plvpor(0.10, 0.93, 0.04, 0.96);
    plmtex("t", 0.2, 0.5, 0.5, title);
    plFree2dGrid(img, n1, n2);
    return figx_close(f, path, msg, len);
}

/* dyn_sweep_value_check at (v, v2), v2 the second parameter's value (param2 >= 0). */
static int value_check(const dyn_sweep_spec_t sp, const foilx_params_t p, int param2, const fmpq_t v,
                       const fmpq_t v2, char *msg, size_t len)
{
    if (param2 < 0)
        return dyn_sweep_value_check(sp, p, v, msg, len);
    dyn_sweep_spec_t sp2;
    foilx_params_t p2;
    foilx_params_init(p2);
    sweep_apply2(sp2, p2, sp, p, param2, v2);
    char m[768];
    int ok = dyn_sweep_value_check(sp2, p2, v, m, sizeof m);
    if (!ok)
    {
        char *s2 = fmpq_get_str(NULL, 10, v2);
        snprintf(msg, len, "at %s = %s: %s", dyn_sweep_param_name(param2), s2, m);
        flint_free(s2);
    }
    foilx_params_clear(p2);
    return ok;
}

int sweep_core(int argc, char **argv, char *const *parts, int nparts, int rank, int size)
{
    cli_t c;
    foilx_params_t p;
    dyn_opts_t o;
    dyn_sweep_spec_t sp;
    fmpq_t lo, hi, step;
    long nvalues, bisect, n, nx, ny, samples, seed, blocks, stride, shard_i = -1, shard_n = 0;
    const char *param, *init;
    char msg[1024], spec[8192];
    int st = cli_parse(c, "sweep", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    foilx_params_init(p);
    dyn_opts_init(o);
    dyn_sweep_spec_init(sp);
    fmpq_init(lo); fmpq_init(hi); fmpq_init(step);
    pointlist L = { NULL, 0, 0, 0 };
    second_param S2;
    S2.param = -1;
    S2.n = 1;
    fmpq_init(S2.lo); fmpq_init(S2.hi);
    fmpq_t step2;
    fmpq_init(step2);
    double *gridf = NULL;
    chain *ch = NULL;
    long nch = 0;
    sweep_run_t r;
    int run_inited = 0;
    if (!cli_has(c, "param") || !cli_has(c, "range"))
    {
        cli_error(c, "--param and --range are required");
        goto out;
    }
    if (!cli_choice(&init, c, "init", "rest", "rest|aimed|scatter")
        || !cli_choice(&param, c, "param", "a", "a|q2|E|V"))
        goto out;
    sp->starts = !strcmp(init, "aimed") ? DYN_SWEEP_AIMED : !strcmp(init, "scatter") ? DYN_SWEEP_SCATTER
                                                                                   : DYN_SWEEP_REST;
    sp->param = !strcmp(param, "q2") ? DYN_SWEEP_PARAM_Q2 : !strcmp(param, "E") ? DYN_SWEEP_PARAM_E
              : !strcmp(param, "V") ? DYN_SWEEP_PARAM_V : DYN_SWEEP_PARAM_A;
    if (cli_has(c, "param2") || cli_has(c, "range2") || cli_has(c, "values2"))
    {
        const char *param2;
        if (!cli_has(c, "param2") || !cli_has(c, "range2"))
        {
            cli_error(c, "--param2 and --range2 go together");
            goto out;
        }
        if (!cli_choice(&param2, c, "param2", "a", "a|q2|E|V") || !cli_range(S2.lo, S2.hi, c, "range2", "0:1")
            || !cli_long(&S2.n, c, "values2", 11, 1, 100000))
            goto out;
        S2.param = !strcmp(param2, "q2") ? DYN_SWEEP_PARAM_Q2 : !strcmp(param2, "E") ? DYN_SWEEP_PARAM_E
                 : !strcmp(param2, "V") ? DYN_SWEEP_PARAM_V : DYN_SWEEP_PARAM_A;
        if (S2.param == (int) sp->param)
        {
            cli_error(c, "--param2 %s is the parameter of --param", param2);
            goto out;
        }
        L.two = 1;
    }
    if (sp->starts == DYN_SWEEP_SCATTER)
        o->r_far = 300;
    if (!cli_params(p, c) || !dyn_cli_opts(o, c, sp->starts == DYN_SWEEP_SCATTER ? 2000 : 200)
        || !cli_range(lo, hi, c, "range", "0:1")
        || !cli_long(&nvalues, c, "values", 11, 1, 100000) || !cli_long(&bisect, c, "bisect", 6, 0, 60)
        || !cli_long(&n, c, "n", sp->starts == DYN_SWEEP_SCATTER ? 200 : 40, 1, 100000000)
        || !cli_long(&nx, c, "nx", n, 1, 100000) || !cli_long(&ny, c, "ny", n, 1, 100000)
        || !cli_long(&samples, c, "samples", 0, 1, 1000000000L)
        || !cli_long(&seed, c, "seed", 1, 0, 0x7fffffffffffffffL)
        || !cli_long(&blocks, c, "blocks", 4, 1, 100000) || !cli_long(&stride, c, "stride", 1, 1, 1024)
        || !dyn_cli_number(&sp->V, c, "V", "1.5") || !dyn_cli_number(&sp->E, c, "E", "1")
        || !dyn_cli_number(&sp->y0, c, "y0", "-30"))
        goto out;
    {
        double w[4];
        fmpq_t blo, bhi;
        if (!dyn_cli_window(w, c, "-5:5", "-4:4"))
            goto out;
        sp->xlo = w[0]; sp->xhi = w[1]; sp->ylo = w[2]; sp->yhi = w[3];
        fmpq_init(blo); fmpq_init(bhi);
        int ok = cli_range(blo, bhi, c, "b0", "-6:6");
        sp->blo = fmpq_get_d(blo);
        sp->bhi = fmpq_get_d(bhi);
        fmpq_clear(blo); fmpq_clear(bhi);
        if (!ok)
            goto out;
    }
    if (sp->starts == DYN_SWEEP_SCATTER)
    {
        if (cli_has(c, "nx") || cli_has(c, "ny"))
        {
            cli_error(c, "--nx/--ny are for a grid of positions; scatter takes --n");
            goto out;
        }
        nx = n;
        ny = 1;
    }
    else if (n > 100000)
    {
        cli_error(c, "grid %ld x %ld is too large", n, n);
        goto out;
    }
    sp->nx = (int) nx;
    sp->ny = (int) ny;
    sp->samples = cli_has(c, "samples") ? samples : 0;
    sp->seed = (uint64_t) seed;
    sp->blocks = (int) blocks;
    sp->stride = (int) stride;
    sp->symmetry = !cli_has(c, "no-symmetry");
    sp->early = cli_has(c, "early");
    if (!dyn_sweep_spec_validate(sp, msg, sizeof msg))
    {
        cli_error(c, "%s", msg);
        goto out;
    }
    if (S2.param >= 0)
    {
        /* The second parameter's own constraints (E: scatter, V: aimed). */
        dyn_sweep_spec_t t;
        *t = *sp;
        t->param = (dyn_sweep_param) S2.param;
        if (!dyn_sweep_spec_validate(t, msg, sizeof msg))
        {
            cli_error(c, "--param2: %s", msg);
            goto out;
        }
        if (nvalues * S2.n > 100000)
        {
            cli_error(c, "--values %ld x --values2 %ld: at most 100000 points", nvalues, S2.n);
            goto out;
        }
    }
    if (cli_has(c, "shard"))
    {
        const char *s = cli_str(c, "shard", "");
        char extra;
        if (sscanf(s, "%ld/%ld%c", &shard_i, &shard_n, &extra) != 2 || shard_n < 1 || shard_i < 0
            || shard_i >= shard_n)
        {
            cli_error(c, "--shard %s: need I/N with 0 <= I < N", s);
            goto out;
        }
        if (!cli_has(c, "part"))
        {
            cli_error(c, "--shard needs --part FILE (the partial result)");
            goto out;
        }
        if (nparts > 0)
        {
            cli_error(c, "a merge cannot be sharded again");
            goto out;
        }
    }
    else if (cli_has(c, "part"))
    {
        cli_error(c, "--part goes with --shard I/N");
        goto out;
    }
    const char *fig = NULL;
    if (!dyn_cli_figure(&fig, c, 0))
        goto out;
    if (!build_spec(spec, sizeof spec, c))
    {
        cli_error(c, "an option value is empty or contains a tab or a newline");
        goto out;
    }
    /* The grid of parameter values. */
    if (nvalues > 1)
    {
        fmpq_sub(step, hi, lo);
        fmpz_t d;
        fmpz_init_set_si(d, nvalues - 1);
        fmpq_div_fmpz(step, step, d);
        fmpz_clear(d);
    }
    if (S2.n > 1)
    {
        fmpq_sub(step2, S2.hi, S2.lo);
        fmpz_t d;
        fmpz_init_set_si(d, S2.n - 1);
        fmpq_div_fmpz(step2, step2, d);
        fmpz_clear(d);
    }
    /* Grid point (i, j) is L.p[j * nvalues + i] until the sort. */
    for (long j = 0; j < S2.n; j++)
        for (long k = 0; k < nvalues; k++)
        {
            fmpq_t v, v2;
            fmpq_init(v);
            fmpq_init(v2);
            fmpq_mul_si(v, step, k);
            fmpq_add(v, v, lo);
            if (k == nvalues - 1 && nvalues > 1)
                fmpq_set(v, hi);
            if (S2.param >= 0)
            {
                fmpq_mul_si(v2, step2, j);
                fmpq_add(v2, v2, S2.lo);
                if (j == S2.n - 1 && S2.n > 1)
                    fmpq_set(v2, S2.hi);
            }
            int ok = value_check(sp, p, S2.param, v, v2, msg, sizeof msg);
            if (ok && points_add(&L, v, v2, 0) == NULL)
            {
                snprintf(msg, sizeof msg, "out of memory");
                ok = 0;
            }
            fmpq_clear(v);
            fmpq_clear(v2);
            if (!ok)
            {
                cli_error(c, "%s", msg);
                goto out;
            }
        }

    sweep_run_init(r, sp, p, o, rank, size);
    r->param2 = S2.param;
    run_inited = 1;
    if (rank != 0)
    {
        status = sweep_run_worker(r) == 0 ? 0 : 1;
        goto out;
    }
    r->progress = !cli_has(c, "no-progress");
    status = 1;
    /* Parts of a merge: the same spec, every shard once. */
    if (nparts > 0)
    {
        long nsh = 0;
        char *seen = NULL;
        for (int k = 0; k < nparts; k++)
        {
            long end, si, sn;
            int missing;
            if (!sweep_run_load(r, parts[k], spec, &end, &missing, &si, &sn, NULL, 0, msg, sizeof msg))
            {
                cli_error(c, "%s", msg);
                free(seen);
                status = 2;
                goto stop;
            }
            if (sn < 1 || (nsh && sn != nsh) || si < 0 || si >= sn)
            {
                cli_error(c, "%s: not a part of the same sharding", parts[k]);
                free(seen);
                status = 2;
                goto stop;
            }
            if (!nsh)
            {
                nsh = sn;
                seen = calloc(nsh, 1);
                if (seen == NULL)
                    goto stop;
            }
            if (seen[si])
            {
                cli_error(c, "%s: shard %ld/%ld given twice", parts[k], si, sn);
                free(seen);
                status = 2;
                goto stop;
            }
            seen[si] = 1;
        }
        for (long k = 0; k < nsh; k++)
            if (!seen[k])
            {
                cli_error(c, "shard %ld/%ld is missing", k, nsh);
                free(seen);
                status = 2;
                goto stop;
            }
        free(seen);
        /* Every grid unit must be present: merge computes only the bisection. */
        for (long u = 0; u < L.n * sp->blocks; u++)
        {
            int found = 0;
            for (long k = 0; k < r->nknown && !found; k++)
                found = r->known[k].block == (int) (u % sp->blocks) && !strcmp(r->known[k].value, L.p[u / sp->blocks].vs);
            if (!found)
            {
                cli_error(c, "the parts lack unit %ld (value %s, block %ld)", u, L.p[u / sp->blocks].vs,
                          u % sp->blocks);
                status = 2;
                goto stop;
            }
        }
    }
    const char *resume = cli_str(c, "resume", NULL);
    if (resume != NULL && !sweep_run_checkpoint(r, resume, spec, msg, sizeof msg))
    {
        cli_error(c, "%s", msg);
        status = 2;
        goto stop;
    }
    double t0 = foilx_wall_seconds();
    if (shard_n > 0)
    {
        long nu;
        char **values;
        int *bl;
        dyn_sweep_count *cu;
        const char *part = cli_str(c, "part", NULL);
        if (run_points(r, &L, 0, L.n, shard_i, shard_n, "grid", &nu, &values, &bl, &cu, msg, sizeof msg) != 0)
        {
            cli_error(c, "%s", msg);
            goto stop;
        }
        foilx_outfile_t op;
        FILE *fp = foilx_outfile_open(op, part);
        if (fp == NULL)
            cli_error(c, "%s: cannot be written", part);
        else
        {
            sweep_run_write_units(fp, spec, shard_i, shard_n, nu, values, bl, cu);
            if (foilx_outfile_commit(op) != 0)
                cli_error(c, "%s: cannot be written", part);
            else
            {
                long traj = 0;
                for (long u = 0; u < nu; u++)
                    traj += cu[u].ntraj;
                printf("shard %ld/%ld: %ld units, %ld trajectories, %.2f s\npart: %s\n", shard_i, shard_n, nu,
                       traj, foilx_wall_seconds() - t0, part);
                status = 0;
            }
        }
        free(values); free(bl); free(cu);
        goto stop;
    }
    if (run_points(r, &L, 0, L.n, -1, 0, "grid", NULL, NULL, NULL, NULL, msg, sizeof msg) != 0)
    {
        cli_error(c, "%s", msg);
        goto stop;
    }
    /* Transitions between neighbouring grid values: along the first
       parameter on every grid line of the second, then (two parameters)
       along the second on every line of the first. */
    ch = calloc(L.n * 6 + 1, sizeof(chain));
    if (ch == NULL)
        goto stop;
    for (int axis = 0; axis < (L.two ? 2 : 1); axis++)
    {
        long nl = axis ? nvalues : S2.n, nk = axis ? S2.n : nvalues;
        for (long l = 0; l < nl; l++)
            for (long k = 0; k + 1 < nk; k++)
            {
                long g0 = axis ? k * nvalues + l : l * nvalues + k;
                long g1 = axis ? g0 + nvalues : g0 + 1;
                for (int f = 0; f < 3; f++)
                {
                    int z0 = L.p[g0].c.count[f] == 0, z1 = L.p[g1].c.count[f] == 0;
                    if (z0 == z1)
                        continue;
                    chain *q = ch + nch++;
                    q->f = f;
                    q->axis = axis;
                    fmpq_init(q->at); fmpq_init(q->lo); fmpq_init(q->hi);
                    fmpq_set(q->at, axis ? L.p[g0].v : L.p[g0].v2);
                    fmpq_set(q->lo, axis ? L.p[g0].v2 : L.p[g0].v);
                    fmpq_set(q->hi, axis ? L.p[g1].v2 : L.p[g1].v);
                    q->zlo = z0;
                    q->active = 1;
                }
            }
    }
    for (long level = 0; level < bisect; level++)
    {
        long first = L.n;
        fmpq_t mid;
        fmpq_init(mid);
        for (long k = 0; k < nch; k++)
        {
            if (!ch[k].active)
                continue;
            fmpq_add(mid, ch[k].lo, ch[k].hi);
            fmpq_div_2exp(mid, mid, 1);
            const fmpq *x = ch[k].axis ? ch[k].at : mid, *y = ch[k].axis ? mid : ch[k].at;
            if (points_find(&L, x, y) >= 0)
                continue;
            if (!value_check(sp, p, S2.param, x, y, msg, sizeof msg))
            {
                ch[k].active = 0;
                continue;
            }
            if (points_add(&L, x, y, 1) == NULL)
            {
                fmpq_clear(mid);
                goto stop;
            }
        }
        char phase[64];
        snprintf(phase, sizeof phase, "bisection %ld/%ld", level + 1, bisect);
        if (L.n > first && run_points(r, &L, first, L.n, -1, 0, phase, NULL, NULL, NULL, NULL, msg, sizeof msg) != 0)
        {
            fmpq_clear(mid);
            cli_error(c, "%s", msg);
            goto stop;
        }
        for (long k = 0; k < nch; k++)
        {
            if (!ch[k].active)
                continue;
            fmpq_add(mid, ch[k].lo, ch[k].hi);
            fmpq_div_2exp(mid, mid, 1);
            long m = ch[k].axis ? points_find(&L, ch[k].at, mid) : points_find(&L, mid, ch[k].at);
            if (m < 0)
                continue;
            int zm = L.p[m].c.count[ch[k].f] == 0;
            if (zm == ch[k].zlo)
                fmpq_set(ch[k].lo, mid);
            else
                fmpq_set(ch[k].hi, mid);
            ch[k].steps++;
        }
        fmpq_clear(mid);
    }
    if (L.two)
    {
        /* The grid's fractions for the heat maps (grid points are first). */
        gridf = malloc(4 * nvalues * S2.n * sizeof(double));
        if (gridf == NULL)
            goto stop;
        for (long g = 0; g < nvalues * S2.n; g++)
            dyn_sweep_fractions(gridf + 4 * g, &L.p[g].c);
    }
    double seconds = foilx_wall_seconds() - t0;
    sweep_run_stop(r);  /* the other ranks are done (and their last requests counted) */
    qsort(L.p, L.n, sizeof(point), point_cmp);

    /* Outputs. */
    {
        const char *csv = cli_str(c, "csv", NULL), *json = cli_str(c, "json", NULL);
        char hdr[8192], title[1024], starts[1024];
        int mc = sp->samples > 0;
#define SWEPT(x) (sp->param == (x) || S2.param == (int) (x))
        if (sp->starts == DYN_SWEEP_SCATTER)
            snprintf(starts, sizeof starts, "scattering runs from (b0, %g) upwards (Fig. 7)%s%s, b0 in [%g, %g]",
                     sp->y0, SWEPT(DYN_SWEEP_PARAM_E) ? "" : " at E = ",
                     SWEPT(DYN_SWEEP_PARAM_E) ? "" : cli_str(c, "E", "1"), sp->blo, sp->bhi);
        else
            snprintf(starts, sizeof starts, "%s over [%g, %g] x [%g, %g]",
                     sp->starts == DYN_SWEEP_REST ? "rest starts p = 0 (Fig. 5)"
                     : sp->param == DYN_SWEEP_PARAM_V ? "aimed starts (2.5) (Fig. 6)" : "aimed starts (2.5) (Fig. 6)",
                     sp->xlo, sp->xhi, sp->ylo, sp->yhi);
        char method[256];
        if (mc)
            snprintf(method, sizeof method, "Monte Carlo: %ld uniform starts per value (seed %llu), Wilson score 95 %% "
                     "intervals", sp->samples, (unsigned long long) sp->seed);
        else if (sp->starts == DYN_SWEEP_SCATTER)
            snprintf(method, sizeof method, "grid of %d impact parameters (counts over the grid, no interval)", sp->nx);
        else
            snprintf(method, sizeof method, "grid of %d x %d pixel centres, stride %d (counts over the grid, no interval)",
                     sp->nx, sp->ny, sp->stride);
        char *los = fmpq_get_str(NULL, 10, lo), *his = fmpq_get_str(NULL, 10, hi);
        char second[512] = "";
        if (L.two)
        {
            char *l2 = fmpq_get_str(NULL, 10, S2.lo), *h2 = fmpq_get_str(NULL, 10, S2.hi);
            snprintf(second, sizeof second, " x parameter %s over [%s, %s], %ld grid values (transitions along "
                     "every grid line of either)", dyn_sweep_param_name(S2.param), l2, h2, S2.n);
            flint_free(l2);
            flint_free(h2);
        }
        {
            char at[80] = "", q2t[80] = "", vt[80] = "";
            if (!SWEPT(DYN_SWEEP_PARAM_A))
                snprintf(at, sizeof at, "a=%s ", p->a_text);
            if (!SWEPT(DYN_SWEEP_PARAM_Q2))
                snprintf(q2t, sizeof q2t, "q2=%s ", p->q2_text);
            if (sp->starts == DYN_SWEEP_AIMED && !SWEPT(DYN_SWEEP_PARAM_V))
                snprintf(vt, sizeof vt, "; V=%s", cli_str(c, "V", "1.5"));
            else if (sp->starts == DYN_SWEEP_SCATTER && !SWEPT(DYN_SWEEP_PARAM_E))
                snprintf(vt, sizeof vt, "; E=%s", cli_str(c, "E", "1"));
            snprintf(title, sizeof title, "%sq1=%s %sR=%s rho=%s m=%s%s; %s starts, %s%s%s swept", at, p->q1_text,
                     q2t, p->R_text, p->rho_text, p->m_text, vt, dyn_sweep_starts_name(sp->starts),
                     dyn_sweep_param_name(sp->param), L.two ? " and " : "",
                     L.two ? dyn_sweep_param_name(S2.param) : "");
        }
        snprintf(hdr, sizeof hdr,
                 "# foilx sweep (heuristic integration: GSL %s, epsabs %g, epsrel %g, tmax %g, contact gap %g, r_far %g%s)\n"
                 "# %s; parameter %s over [%s, %s], %ld grid values%s, %ld bisection steps per transition (heuristic)\n"
                 "# starts: %s; %s; %d units per value\n"
                 "# fractions over the physical starts (in_disc excluded); undecided includes failed runs\n",
                 o->stepper, o->epsabs, o->epsrel, o->tmax, o->contact_gap, o->r_far,
                 o->r_far > 0 ? "" : " = automatic, 10 (a + R)", title,
                 dyn_sweep_param_name(sp->param), los, his, nvalues, second, bisect, starts, method, sp->blocks);
        flint_free(los);
        flint_free(his);
        foilx_outfile_t oc, oj;
        FILE *fc = NULL, *fj = NULL;
        if (csv != NULL && (fc = foilx_outfile_open(oc, csv)) == NULL)
        {
            cli_error(c, "%s: cannot be written", csv);
            goto stop;
        }
        if (json != NULL && (fj = foilx_outfile_open(oj, json)) == NULL)
        {
            if (fc) foilx_outfile_abort(oc);
            cli_error(c, "%s: cannot be written", json);
            goto stop;
        }
        if (fc) write_csv(fc, &L, hdr, mc, sp->param == DYN_SWEEP_PARAM_Q2 ? 1 : S2.param == DYN_SWEEP_PARAM_Q2 ? 2 : 0,
                          p->q1);
        if (fj) write_json(fj, &L, ch, nch, sp, p, o, lo, hi, nvalues, bisect, &S2);
        if (fig != NULL && (L.two ? draw2(fig, gridf, nvalues, S2.n, lo, hi, sp, &S2, title, msg, sizeof msg)
                                  : draw(fig, &L, sp, title, msg, sizeof msg)) != 0)
        {
            if (fc) foilx_outfile_abort(oc);
            if (fj) foilx_outfile_abort(oj);
            cli_error(c, "%s", msg);
            goto stop;
        }
        if ((fc && foilx_outfile_commit(oc) != 0) || (fj && foilx_outfile_commit(oj) != 0))
        {
            if (fj) foilx_outfile_abort(oj);
            cli_error(c, "an output file cannot be written");
            goto stop;
        }
        FILE *so = (csv != NULL && !strcmp(csv, "-")) || (json != NULL && !strcmp(json, "-")) ? stderr : stdout;
        fputs(hdr, so);
        long traj = 0, steps = 0;
        double drift = 0;
        for (long i = 0; i < L.n; i++)
        {
            double f[4];
            dyn_sweep_fractions(f, &L.p[i].c);
            traj += L.p[i].c.ntraj;
            steps += L.p[i].c.nsteps;
            drift = fmax(drift, L.p[i].c.max_drift);
            if (L.two)
                fprintf(so, "%s = %-10s %s = %-10s ", dyn_sweep_param_name(sp->param), L.p[i].v1s,
                        dyn_sweep_param_name(S2.param), L.p[i].v2s);
            else
                fprintf(so, "%s = %-12s ", dyn_sweep_param_name(sp->param), L.p[i].v1s);
            fprintf(so, "%-9s left %.4f right %.4f escapes %.4f undecided %.4f (%ld starts, drift %.1e)\n",
                    L.p[i].bisection ? "bisection" : "grid", f[0],
                    f[1], f[2], f[3], dyn_sweep_count_physical(&L.p[i].c), L.p[i].c.max_drift);
        }
        for (long k = 0; k < nch; k++)
        {
            int pa = ch[k].axis ? S2.param : (int) sp->param, pb = ch[k].axis ? (int) sp->param : S2.param;
            fprintf(so, "transition (heuristic): %s %s between %s = %.10g and %.10g", frac_name[ch[k].f],
                    ch[k].zlo ? "appears" : "vanishes", dyn_sweep_param_name((dyn_sweep_param) pa), ratd(ch[k].lo), ratd(ch[k].hi));
            if (L.two)
                fprintf(so, " at %s = %.10g", dyn_sweep_param_name((dyn_sweep_param) pb), ratd(ch[k].at));
            fprintf(so, " (%d bisection steps)\n", ch[k].steps);
        }
        fprintf(so, "%ld points, %ld trajectories integrated (%ld units computed now, %ld taken from files), "
                "largest drift %.3e, %.2f s, %.0f trajectories/s computed now\n",
                L.n, traj, r->units_done, (long) (L.n * sp->blocks) - r->units_done, drift, seconds,
                r->traj_done / fmax(seconds, 1e-9));
        if (size > 1)
            fprintf(so, "ranks %d: %ld messages, %.0f bytes between rank 0 and the others, %.1f bytes per trajectory "
                    "computed by the others (%ld)\n", size, r->messages, r->bytes,
                    r->remote_traj > 0 ? r->bytes / r->remote_traj : 0.0, r->remote_traj);
        if (fig) fprintf(so, "figure: %s\n", fig);
        if (csv && strcmp(csv, "-")) fprintf(so, "csv: %s\n", csv);
        if (json && strcmp(json, "-")) fprintf(so, "json: %s\n", json);
        (void) steps;
    }
    status = 0;
stop:
    sweep_run_stop(r);
out:
    if (run_inited)
        sweep_run_clear(r);
    for (long k = 0; k < nch; k++)
    {
        fmpq_clear(ch[k].at);
        fmpq_clear(ch[k].lo);
        fmpq_clear(ch[k].hi);
    }
    free(ch);
    free(gridf);
    points_clear(&L);
    fmpq_clear(lo); fmpq_clear(hi); fmpq_clear(step);
    fmpq_clear(S2.lo); fmpq_clear(S2.hi); fmpq_clear(step2);
    foilx_params_clear(p);
    return status;
}

int cmd_sweep(int argc, char **argv)
{
    int rank, size;
    sweep_mpi_start(&argc, &argv, &rank, &size);
    int st = sweep_core(argc, argv, NULL, 0, rank, size);
    sweep_mpi_end();
    return st;
}
