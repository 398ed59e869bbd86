/* The public trajectories, basins and scattering runs over dyn_integrate,
   dyn_basins and dyn_scatter (HEURISTIC floating point; see
   foilx_dynamics.h). Options are checked here first, so that every refusal
   has its own status and GSL never sees a bad argument. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <foilx/foilx_dynamics.h>
#include "params.h"
#include "model.h"
#include "dyn_integrate.h"
#include "dyn_basins.h"
#include "dyn_scatter.h"
#include "api_internal.h"
#include "api_bridge.h"
#include "api_runs.h"

_Static_assert((int) FOILX_OUTCOME_FALLS_LEFT == (int) DYN_FALLS_LEFT
               && (int) FOILX_OUTCOME_FALLS_RIGHT == (int) DYN_FALLS_RIGHT
               && (int) FOILX_OUTCOME_ESCAPES == (int) DYN_ESCAPES
               && (int) FOILX_OUTCOME_UNDECIDED == (int) DYN_UNDECIDED
               && (int) FOILX_OUTCOME_FAILED == (int) DYN_FAILED
               && (int) FOILX_OUTCOME_FORBIDDEN == (int) DYN_LABEL_FORBIDDEN, "outcomes");

#define ORBIT_MAX_RECORD 10000000L

static foilx_status say(char *msg, size_t len, foilx_status st, const char *what)
{
    if (msg != NULL && len > 0)
        snprintf(msg, len, "%s", what);
    return st;
}

const char *foilx_outcome_name(foilx_outcome o)
{
    if (o == FOILX_OUTCOME_FORBIDDEN)
        return "forbidden";
    if ((unsigned) o > (unsigned) FOILX_OUTCOME_FAILED)
        return "unknown";
    return dyn_outcome_name((dyn_outcome) o);
}

int foilx_dyn_method_count(void)
{
    int n = 0;
    while (dyn_methods[n].name != NULL)
        n++;
    return n;
}

const char *foilx_dyn_method_name(int i)
{
    return i >= 0 && i < foilx_dyn_method_count() ? dyn_methods[i].name : NULL;
}

const char *foilx_dyn_method_description(int i)
{
    return i >= 0 && i < foilx_dyn_method_count() ? dyn_methods[i].description : NULL;
}

void foilx_dyn_opts_init(foilx_dyn_opts_t o)
{
    dyn_opts_t d;
    dyn_opts_init(d);
    api_dyn_opts_public(o, d);
}

void api_dyn_opts_public(foilx_dyn_opts_t o, const dyn_opts_t d)
{
    o->method = d->stepper;
    o->epsabs = d->epsabs;
    o->epsrel = d->epsrel;
    o->h0 = d->h0;
    o->tmax = d->tmax;
    o->contact_gap = d->contact_gap;
    o->r_far = d->r_far;
    o->max_steps = d->max_steps;
}

/* The internal options from o (NULL: defaults), checked. */
static foilx_status dyn_opts_from(dyn_opts_t d, const foilx_dyn_opts_struct *o, char *msg, size_t len)
{
    char buf[256];
    dyn_opts_init(d);
    if (o != NULL)
    {
        if (o->method == NULL || dyn_method_find(o->method) == NULL)
            return say(msg, len, FOILX_EBADNAME, "unknown integration method (see foilx_dyn_method_name)");
        d->stepper = o->method;
        d->epsabs = o->epsabs;
        d->epsrel = o->epsrel;
        d->h0 = o->h0;
        d->tmax = o->tmax;
        d->contact_gap = o->contact_gap;
        d->r_far = o->r_far;
        d->max_steps = o->max_steps;
    }
    if (!dyn_opts_validate(d, buf, sizeof buf))
        return say(msg, len, FOILX_EOPTION, buf);
    return say(msg, len, FOILX_OK, "");
}

static foilx_status params_ok(const foilx_params *p, char *msg, size_t len)
{
    char buf[320];
    if (p == NULL)
        return say(msg, len, FOILX_EBADVALUE, "no parameter set (NULL)");
    int code = foilx_params_check(buf, sizeof buf, p);
    if (code != FOILX_PARAMS_OK)
        return say(msg, len, api_params_status(code), buf);
    return FOILX_OK;
}

void foilx_orbit_init(foilx_orbit_t orb)
{
    memset(orb, 0, sizeof *orb);
    orb->reason = "";
}

void foilx_orbit_clear(foilx_orbit_t orb)
{
    free(orb->times);
    free(orb->states);
    foilx_orbit_init(orb);
}

typedef struct
{
    foilx_orbit_struct *orb;
    int failed;
}
recorder;

static int record_state(void *arg, double t, const double *s)
{
    recorder *r = (recorder *) arg;
    foilx_orbit_struct *o = r->orb;
    if (o->n == o->alloc)
    {
        long na = o->alloc ? 2 * o->alloc : 1024;
        double *tt = realloc(o->times, (size_t) na * sizeof *tt);
        if (tt != NULL)
            o->times = tt;
        double *ss = tt != NULL ? realloc(o->states, (size_t) na * 4 * sizeof *ss) : NULL;
        if (ss == NULL)
        {
            r->failed = 1;
            return 1;   /* stops the run */
        }
        o->states = ss;
        o->alloc = na;
    }
    o->times[o->n] = t;
    memcpy(o->states + 4 * o->n, s, 4 * sizeof *s);
    o->n++;
    return 0;
}

foilx_status foilx_orbit_compute(foilx_orbit_t orb, const foilx_params *p, const double s0[4],
                                 const foilx_dyn_opts_t o, int record, char *msg, size_t msg_len)
{
    dyn_opts_t d;
    model_d_t M;
    dyn_integrator_t I;
    dyn_result_t r;
    recorder rec = { orb, 0 };
    foilx_status st;
    orb->n = 0;
    orb->outcome = FOILX_OUTCOME_FAILED;
    orb->reason = "not run";
    if ((st = params_ok(p, msg, msg_len)) != FOILX_OK || (st = dyn_opts_from(d, o, msg, msg_len)) != FOILX_OK)
        return st;
    if (record && d->max_steps > ORBIT_MAX_RECORD)
        return say(msg, msg_len, FOILX_ELIMIT, "recording allows at most 10^7 steps (max_steps)");
    char buf[256];
    for (int k = 0; k < 4; k++)
        if (!isfinite(s0[k]))
        {
            snprintf(buf, sizeof buf, "the initial state (%g, %g, %g, %g) is not finite", s0[0], s0[1], s0[2], s0[3]);
            return say(msg, msg_len, FOILX_EDOMAIN, buf);
        }
    model_d_init(M, p);
    if (!model_d_in_domain(M, s0[0], s0[1]))
    {
        snprintf(buf, sizeof buf, "the initial position (%.17g, %.17g) is inside a contact disc (x -+ a)^2 + y^2 <= R^2",
                 s0[0], s0[1]);
        return say(msg, msg_len, FOILX_EDOMAIN, buf);
    }
    if (dyn_integrator_init(I, M, d) != 0)
        return say(msg, msg_len, FOILX_ENUMERIC, "GSL could not set up the integrator");
    dyn_integrator_run(r, I, s0, record ? record_state : NULL, record ? &rec : NULL);
    dyn_integrator_clear(I);
    if (rec.failed)
    {
        orb->n = 0;
        return say(msg, msg_len, FOILX_ENOMEM, "out of memory while recording the states");
    }
    orb->outcome = (foilx_outcome) r->outcome;
    orb->t = r->t;
    orb->t_contact = r->t_contact;
    memcpy(orb->s, r->s, sizeof orb->s);
    orb->H0 = r->H0;
    orb->drift = r->drift;
    orb->nsteps = r->nsteps;
    orb->nrhs = r->nrhs;
    orb->reason = r->reason != NULL ? r->reason : "";
    return say(msg, msg_len, FOILX_OK, "");
}

double foilx_hamiltonian_d(const foilx_params *p, const double s[4])
{
    model_d_t M;
    model_d_init(M, p);
    if (!model_d_in_domain(M, s[0], s[1]))
        return NAN;
    return model_d_hamiltonian(M, s);
}

void foilx_hamiltonian_d_array(double *H, const foilx_params *p, const double *s, long n)
{
    model_d_t M;
    model_d_init(M, p);
    for (long k = 0; k < n; k++)
        H[k] = model_d_in_domain(M, s[4 * k], s[4 * k + 1]) ? model_d_hamiltonian(M, s + 4 * k) : NAN;
}

void foilx_basins_opts_init(foilx_basins_opts_t bo)
{
    dyn_basins_opts_t d;
    dyn_basins_opts_init(d);
    bo->nx = d->nx; bo->ny = d->ny;
    bo->xlo = d->xlo; bo->xhi = d->xhi; bo->ylo = d->ylo; bo->yhi = d->yhi;
    bo->start = d->init == DYN_INIT_AIMED ? FOILX_START_AIMED : FOILX_START_AT_REST;
    bo->V = d->V;
    bo->stride = d->stride;
    bo->halo = d->halo;
    bo->symmetry = d->symmetry;
    bo->early = d->early;
    bo->progress = NULL;
    bo->progress_arg = NULL;
    bo->runs = NULL;
    bo->runs_arg = NULL;
}

/* A failed internal run loop (-1 / -2 with the hooks H) as a status. */
static foilx_status run_failure(const api_hooks *H, int code, char *msg, size_t len)
{
    if (code == -2 || H->cancelled)
        return say(msg, len, FOILX_ECANCELED, "cancelled by the caller (progress or runs hook)");
    if (H->incomplete)
        return say(msg, len, FOILX_EBADVALUE, "the runs hook returned 0 without storing every run of a batch");
    return say(msg, len, FOILX_ENOMEM, "out of memory");
}

/* the same expressions as dyn_basins_x, dyn_basins_y (bit for bit) */
double foilx_basins_x(const foilx_basins_opts_t bo, int i)
{
    return bo->xlo + (i + 0.5) * (bo->xhi - bo->xlo) / bo->nx;
}

double foilx_basins_y(const foilx_basins_opts_t bo, int j)
{
    return bo->ylo + (j + 0.5) * (bo->yhi - bo->ylo) / bo->ny;
}

void foilx_basins_init(foilx_basins_t B)
{
    memset(B, 0, sizeof *B);
}

void foilx_basins_clear(foilx_basins_t B)
{
    free(B->label);
    free(B->time);
    free(B->how);
    memset(B, 0, sizeof *B);
}

/* The internal grid options from bo (NULL: defaults), checked (no hooks). */
foilx_status api_basins_opts_from(dyn_basins_opts_t b, const foilx_basins_opts_struct *bo, char *msg, size_t msg_len)
{
    char buf[256];
    dyn_basins_opts_init(b);
    if (bo != NULL)
    {
        if (bo->start != FOILX_START_AT_REST && bo->start != FOILX_START_AIMED)
            return say(msg, msg_len, FOILX_EOPTION, "start must be FOILX_START_AT_REST or FOILX_START_AIMED");
        if (bo->halo != 0 && bo->halo != 1)
        {
            snprintf(buf, sizeof buf, "halo = %d: must be 0 or 1", bo->halo);
            return say(msg, msg_len, FOILX_EOPTION, buf);
        }
        b->nx = bo->nx; b->ny = bo->ny;
        b->xlo = bo->xlo; b->xhi = bo->xhi; b->ylo = bo->ylo; b->yhi = bo->yhi;
        b->init = bo->start == FOILX_START_AIMED ? DYN_INIT_AIMED : DYN_INIT_REST;
        b->V = bo->V;
        b->stride = bo->stride;
        b->halo = bo->halo;
        b->symmetry = bo->symmetry != 0;
        b->early = bo->early != 0;
    }
    if (!(isfinite(b->xlo) && isfinite(b->xhi) && isfinite(b->ylo) && isfinite(b->yhi)))
    {
        snprintf(buf, sizeof buf, "the region [%g, %g] x [%g, %g] is not finite", b->xlo, b->xhi, b->ylo, b->yhi);
        return say(msg, msg_len, FOILX_EOPTION, buf);
    }
    if (b->nx >= 1 && b->ny >= 1 && (double) b->nx * b->ny > 1e8)
    {
        snprintf(buf, sizeof buf, "grid %d x %d is too large (at most 10^8 pixels)", b->nx, b->ny);
        return say(msg, msg_len, FOILX_ELIMIT, buf);
    }
    if (!dyn_basins_opts_validate(b, buf, sizeof buf))
        return say(msg, msg_len, FOILX_EOPTION, buf);
    return FOILX_OK;
}

foilx_status foilx_basins_opts_verify(char *msg, size_t msg_len, const foilx_basins_opts_t bo)
{
    dyn_basins_opts_t b;
    foilx_status st = api_basins_opts_from(b, bo, msg, msg_len);
    return st != FOILX_OK ? st : say(msg, msg_len, FOILX_OK, "");
}

foilx_status foilx_basins_compute(foilx_basins_t B, const foilx_params *p, const foilx_dyn_opts_t o,
                                  const foilx_basins_opts_t bo, char *msg, size_t msg_len)
{
    dyn_opts_t d;
    dyn_basins_opts_t b;
    dyn_basins_t R;
    model_d_t M;
    foilx_status st;
    foilx_basins_clear(B);
    if ((st = params_ok(p, msg, msg_len)) != FOILX_OK || (st = dyn_opts_from(d, o, msg, msg_len)) != FOILX_OK)
        return st;
    if ((st = api_basins_opts_from(b, bo, msg, msg_len)) != FOILX_OK)
        return st;
    api_hooks H;
    api_hooks_init(&H, bo != NULL ? bo->progress : NULL, bo != NULL ? bo->progress_arg : NULL,
                   bo != NULL ? bo->runs : NULL, bo != NULL ? bo->runs_arg : NULL);
    if (H.progress != NULL || H.runs != NULL)
    {
        b->progress = api_hooks_progress;
        b->progress_data = &H;
    }
    if (H.runs != NULL)
    {
        b->runs = api_hooks_runs;
        b->runs_data = &H;
    }
    model_d_init(M, p);
    dyn_basins_init(R);
    int code = dyn_basins_compute(R, M, d, b);
    if (code != 0)
    {
        dyn_basins_clear(R);
        return run_failure(&H, code, msg, msg_len);
    }
    B->nx = R->nx;
    B->ny = R->ny;
    B->label = R->label; R->label = NULL;
    B->time = R->time; R->time = NULL;
    B->how = R->integrated; R->integrated = NULL;
    for (int k = 0; k < 6; k++)
        B->count[k] = R->count[k];
    B->ntraj = R->ntraj;
    B->nsteps = R->nsteps;
    B->nearly = R->nearly;
    B->max_drift = R->max_drift;
    B->seconds = R->seconds;
    B->early_E_max = R->early.E_max;
    for (int k = 0; k < 2; k++)
    {
        B->early_ok[k] = R->early.ok[k];
        B->early_w[k] = R->early.w[k];
    }
    dyn_basins_clear(R);
    return say(msg, msg_len, FOILX_OK, "");
}

void foilx_scatter_opts_init(foilx_scatter_opts_t so)
{
    dyn_scatter_opts_t d;
    dyn_scatter_opts_init(d);
    so->E = d->E;
    so->y0 = d->y0;
    so->blo = d->blo;
    so->bhi = d->bhi;
    so->n = d->n;
    so->early = d->early;
    so->progress = NULL;
    so->progress_arg = NULL;
    so->runs = NULL;
    so->runs_arg = NULL;
}

void foilx_scatter_init(foilx_scatter_t S)
{
    memset(S, 0, sizeof *S);
}

void foilx_scatter_clear(foilx_scatter_t S)
{
    free(S->b0); free(S->theta); free(S->b1); free(S->t); free(S->drift); free(S->outcome);
    memset(S, 0, sizeof *S);
}

/* The internal scattering options of so (NULL: defaults), checked. */
static foilx_status scatter_opts_from(dyn_scatter_opts_t c, const foilx_scatter_opts_struct *so, char *msg, size_t len)
{
    char buf[256];
    dyn_scatter_opts_init(c);
    if (so != NULL)
    {
        c->E = so->E;
        c->y0 = so->y0;
        c->blo = so->blo;
        c->bhi = so->bhi;
        c->n = so->n;
        c->early = so->early != 0;
    }
    if (c->n > 100000000)
        return say(msg, len, FOILX_ELIMIT, "at most 10^8 runs");
    if (!dyn_scatter_opts_validate(c, buf, sizeof buf))
        return say(msg, len, FOILX_EOPTION, buf);
    return say(msg, len, FOILX_OK, "");
}

foilx_status foilx_scatter_opts_verify(char *msg, size_t msg_len, const foilx_scatter_opts_t so)
{
    dyn_scatter_opts_t c;
    return scatter_opts_from(c, so, msg, msg_len);
}

foilx_status foilx_scatter_start(double s[4], const foilx_params *p, double E, double b0, double y0)
{
    model_d_t M;
    double t[4];
    if (params_ok(p, NULL, 0) != FOILX_OK)
        return FOILX_EDOMAIN;
    model_d_init(M, p);
    if (!(isfinite(E) && isfinite(b0) && isfinite(y0)) || dyn_scatter_initial(t, M, E, b0, y0) != 0)
        return FOILX_EDOMAIN;
    memcpy(s, t, sizeof t);
    return FOILX_OK;
}

foilx_status foilx_scatter_compute(foilx_scatter_t S, const foilx_params *p, const foilx_dyn_opts_t o,
                                   const foilx_scatter_opts_t so, char *msg, size_t msg_len)
{
    dyn_opts_t d;
    dyn_scatter_opts_t c;
    dyn_scatter_t R;
    model_d_t M;
    char buf[256];
    foilx_status st;
    foilx_scatter_clear(S);
    if ((st = params_ok(p, msg, msg_len)) != FOILX_OK || (st = dyn_opts_from(d, o, msg, msg_len)) != FOILX_OK)
        return st;
    if ((st = scatter_opts_from(c, so, msg, msg_len)) != FOILX_OK)
        return st;
    model_d_init(M, p);
    for (long k = 0; k < c->n; k++)
    {
        double s[4], b0 = c->n == 1 ? c->blo : c->blo + (c->bhi - c->blo) * k / (c->n - 1);
        if (dyn_scatter_initial(s, M, c->E, b0, c->y0) != 0)
        {
            snprintf(buf, sizeof buf, "start (b0, y0) = (%.17g, %.17g) of run %ld is inside a contact disc or has U >= E = %.17g",
                     b0, c->y0, k, c->E);
            return say(msg, msg_len, FOILX_EDOMAIN, buf);
        }
    }
    api_hooks H;
    api_hooks_init(&H, so != NULL ? so->progress : NULL, so != NULL ? so->progress_arg : NULL,
                   so != NULL ? so->runs : NULL, so != NULL ? so->runs_arg : NULL);
    if (H.progress != NULL || H.runs != NULL)
    {
        c->progress = api_hooks_progress;
        c->progress_data = &H;
    }
    if (H.runs != NULL)
    {
        c->runs = api_hooks_runs;
        c->runs_data = &H;
    }
    dyn_scatter_init(R);
    int code = dyn_scatter_compute(R, M, d, c);
    if (code != 0)
    {
        dyn_scatter_clear(R);
        return run_failure(&H, code, msg, msg_len);
    }
    S->n = R->n;
    S->b0 = R->b0; R->b0 = NULL;
    S->theta = R->theta; R->theta = NULL;
    S->b1 = R->b1; R->b1 = NULL;
    S->t = R->t; R->t = NULL;
    S->drift = R->drift; R->drift = NULL;
    S->outcome = R->outcome; R->outcome = NULL;
    S->nsteps = R->nsteps;
    S->nearly = R->nearly;
    S->max_drift = R->max_drift;
    S->seconds = R->seconds;
    dyn_scatter_clear(R);
    return say(msg, msg_len, FOILX_OK, "");
}

long foilx_scatter_fall_ranges(long *ranges, long max, const foilx_scatter_t S)
{
    dyn_scatter_t R;
    memset(R, 0, sizeof R);
    R->n = S->n;
    R->outcome = S->outcome;
    return dyn_scatter_fall_ranges(ranges, max < 0 ? 0 : max, R);
}
