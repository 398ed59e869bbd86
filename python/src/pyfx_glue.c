/* The glue of the Python extension to libfoilx (see pyfx_glue.h), written
   against the public API only (<foilx/foilx.h>): the library validates,
   computes and prints the balls; the glue turns its results into plain C
   types and adds the messages that speak of Python's own arguments. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <flint/flint.h>
#include <flint/fmpz_poly.h>
#include <foilx/foilx.h>
#include "pyfx_glue.h"

struct pyfx_params { foilx_params *p; };

const char *const pyfx_param_names[PYFX_NPARAMS] = { "a", "q1", "q2", "R", "rho", "m" };

static const char not_rational[] =
    "is not an exact rational (an integer, a decimal such as 1.43 or 2.5e-3, or a fraction such as 143/100)";

const char *pyfx_version(void)
{
    return foilx_version();
}

static char *dup_str(const char *s)
{
    size_t n = strlen(s) + 1;
    char *r = malloc(n);
    if (r) memcpy(r, s, n);
    return r;
}

/* a FLINT-allocated string as a malloc'ed one */
static char *from_flint(char *s)
{
    char *r = dup_str(s);
    flint_free(s);
    return r;
}

static char *q_str(const fmpq_t q)
{
    return from_flint(fmpq_get_str(NULL, 10, q));
}

/* text shown in a message: at most 40 characters */
static void show(char *buf, size_t len, const char *s)
{
    size_t n = strlen(s);
    if (n <= 40)
        snprintf(buf, len, "'%s'", s);
    else
        snprintf(buf, len, "'%.40s...' (%zu characters)", s, n);
}

char *pyfx_rational_normalise(const char *text)
{
    fmpq_t q;
    char *r = NULL;
    fmpq_init(q);
    if (foilx_rational_set_string(q, text) == FOILX_OK)
        r = q_str(q);
    fmpq_clear(q);
    return r;
}

pyfx_params *pyfx_params_new(const char *const text[PYFX_NPARAMS], char *msg, size_t len)
{
    pyfx_params *P = malloc(sizeof *P);
    char shown[96];
    if (P == NULL || (P->p = foilx_params_new()) == NULL)
    {
        free(P);
        snprintf(msg, len, "out of memory");
        return NULL;
    }
    for (int i = 0; i < PYFX_NPARAMS; i++)
        if (text[i] != NULL && foilx_params_set_string(P->p, pyfx_param_names[i], text[i]) != FOILX_OK)
        {
            show(shown, sizeof shown, text[i]);
            snprintf(msg, len, "%s = %s %s", pyfx_param_names[i], shown, not_rational);
            pyfx_params_free(P);
            return NULL;
        }
    if (foilx_params_verify(msg, len, P->p) != FOILX_OK)
    {
        pyfx_params_free(P);
        return NULL;
    }
    return P;
}

void pyfx_params_free(pyfx_params *P)
{
    if (P == NULL) return;
    foilx_params_free(P->p);
    free(P);
}

char *pyfx_params_get(const pyfx_params *P, int i)
{
    return foilx_params_get_string(P->p, pyfx_param_names[i]);
}

static void ball_set(pyfx_ball *b, const arb_t x, long digits)
{
    b->mid = b->rad = NULL;
    foilx_ball_get_strs(&b->mid, &b->rad, x, digits);
}

static void ball_clear(pyfx_ball *b)
{
    free(b->mid);
    free(b->rad);
}

/* a refusal of the library as the glue's code: out of memory or a failed
   integrator setup, else bad input (msg already says why) */
static int glue_code(foilx_status st)
{
    return st == FOILX_ECANCELED ? PYFX_CANCELLED
         : st == FOILX_ENOMEM || st == FOILX_ENUMERIC ? PYFX_FAILED : PYFX_BAD_INPUT;
}

/* a refusal of the library: bad input, or out of memory */
static int refused(foilx_status st, const char *why, char *msg, size_t len)
{
    snprintf(msg, len, "%s", why[0] ? why : foilx_strerror(st));
    return glue_code(st);
}

/* ---- equilibria ---- */

int pyfx_equilibria_solve(pyfx_equilibria *res, const pyfx_params *P, long digits, char *msg, size_t len)
{
    foilx_solver_opts_t o;
    foilx_equilibria_t E;
    memset(res, 0, sizeof *res);
    foilx_solver_opts_init(o);
    o->digits = digits;
    foilx_equilibria_init(E);
    foilx_status st = foilx_equilibria_solve(E, P->p, o);
    if (st != FOILX_OK && st != FOILX_UNDECIDED)
    {
        int r = refused(st, E->reason, msg, len);
        foilx_equilibria_clear(E);
        return r;
    }
    res->status = st == FOILX_OK ? 0 : 1;
    res->count_certified = E->count_certified;
    res->reason = dup_str(E->reason);
    res->n = E->n;
    res->nexcluded = E->nexcluded;
    res->prec = E->prec;
    res->eq = calloc(E->n + 1, sizeof *res->eq);
    res->excluded = calloc(E->nexcluded + 1, sizeof *res->excluded);
    for (slong i = 0; i < E->n; i++)
    {
        const foilx_equilibrium_struct *e = E->eq + i;
        pyfx_equilibrium *r = res->eq + i;
        ball_set(&r->x, e->x, digits);
        ball_set(&r->y, e->y, digits);
        ball_set(&r->U, e->U, digits);
        for (int k = 0; k < 2; k++)
        {
            ball_set(&r->h[k], e->h[k], digits);
            ball_set(&r->lambda_re[k], acb_realref(e->lambda[k]), digits);
            ball_set(&r->lambda_im[k], acb_imagref(e->lambda[k]), digits);
        }
        r->potential = foilx_potential_type_name(e->potential_type);
        r->phase = foilx_phase_type_name(e->phase_type);
        r->on_axis = e->on_axis;
    }
    for (slong i = 0; i < E->nexcluded; i++)
    {
        ball_set(&res->excluded[i].x, E->excluded[i].x, digits);
        ball_set(&res->excluded[i].y, E->excluded[i].y, digits);
        res->excluded[i].reason = dup_str(foilx_excluded_reason_text(E->excluded[i].reason));
    }
    foilx_equilibria_clear(E);
    return PYFX_OK;
}

void pyfx_equilibria_clear(pyfx_equilibria *res)
{
    for (long i = 0; res->eq && i < res->n; i++)
    {
        pyfx_equilibrium *r = res->eq + i;
        ball_clear(&r->x); ball_clear(&r->y); ball_clear(&r->U);
        for (int k = 0; k < 2; k++)
        {
            ball_clear(&r->h[k]); ball_clear(&r->lambda_re[k]); ball_clear(&r->lambda_im[k]);
        }
    }
    for (long i = 0; res->excluded && i < res->nexcluded; i++)
    {
        ball_clear(&res->excluded[i].x); ball_clear(&res->excluded[i].y);
        free(res->excluded[i].reason);
    }
    free(res->eq);
    free(res->excluded);
    free(res->reason);
    memset(res, 0, sizeof *res);
}

/* ---- bifurcation table ---- */

int pyfx_bifurcation_compute(pyfx_bifurcation *res, const pyfx_params *P, const char *lo,
                             const char *hi, long prec, long digits, char *msg, size_t len)
{
    foilx_bifurcation_opts_t o;
    foilx_bifurcation_t T;
    char shown[96];
    memset(res, 0, sizeof *res);
    if (digits < 1 || digits > 1000)
    {
        snprintf(msg, len, "digits = %ld: must be in 1 .. 1000", digits);
        return PYFX_BAD_INPUT;
    }
    foilx_bifurcation_opts_init(o);
    o->prec = prec;
    o->hi_inf = 0;
    int lo_ok = foilx_rational_set_string(o->lo, lo) == FOILX_OK;
    if (!lo_ok || foilx_rational_set_string(o->hi, hi) != FOILX_OK)
    {
        const char *bad = lo_ok ? hi : lo;
        show(shown, sizeof shown, bad);
        snprintf(msg, len, "a_range %s = %s %s", bad == lo ? "low end" : "high end", shown, not_rational);
        foilx_bifurcation_opts_clear(o);
        return PYFX_BAD_INPUT;
    }
    foilx_bifurcation_init(T);
    foilx_status st = foilx_bifurcation_compute(T, P->p, o);
    foilx_bifurcation_opts_clear(o);
    if (st != FOILX_OK && st != FOILX_UNDECIDED)
    {
        int r = refused(st, T->reason, msg, len);
        foilx_bifurcation_clear(T);
        return r;
    }
    res->status = st == FOILX_OK ? 0 : 1;
    res->reason = dup_str(T->reason);
    res->lo = q_str(T->lo);
    res->hi = q_str(T->hi);
    res->ncrit = T->ncrit;
    res->ncell = T->ncell;
    res->npolys = T->npolys;
    res->seconds = T->seconds;
    res->claim_checked = T->claim_checked;
    res->claim_proven = T->claim_proven;
    res->claim_text = dup_str(T->claim_text);
    res->crit = calloc(T->ncrit + 1, sizeof *res->crit);
    res->cell = calloc(T->ncell + 1, sizeof *res->cell);
    for (slong i = 0; i < T->ncrit; i++)
    {
        const foilx_critical_value_struct *c = T->crit + i;
        pyfx_critical *r = res->crit + i;
        r->polynomial = from_flint(fmpz_poly_get_str_pretty(c->poly, "a"));
        r->coefficients = from_flint(fmpz_poly_get_str(c->poly));
        ball_set(&r->value, c->value, digits);
        r->lo = q_str(c->lo);
        r->hi = q_str(c->hi);
        r->closed = dup_str(c->closed_form);
        r->origin = dup_str(c->origin);
        r->at_status = c->at_status == FOILX_OK ? 0 : 1;
        r->at_n_axis = c->at_n_axis;
        r->at_n_off = c->at_n_off;
        r->at_n_saddle = c->at_n_saddle;
        r->at_n_max = c->at_n_max;
        r->at_n_min = c->at_n_min;
        r->at_n_degenerate = c->at_n_degenerate;
        r->at_text = dup_str(c->at_text);
    }
    for (slong i = 0; i < T->ncell; i++)
    {
        const foilx_cell_struct *c = T->cell + i;
        pyfx_cell *r = res->cell + i;
        r->witness = q_str(c->witness);
        r->status = c->status == FOILX_OK ? 0 : 1;
        r->n_axis = c->n_axis;
        r->n_off = c->n_off;
        r->n_off_x0 = c->n_off_x0;
        r->n_max = c->n_max;
        r->n_min = c->n_min;
        r->n_saddle = c->n_saddle;
        r->n_type_undecided = c->n_type_undecided;
        r->n_core = c->n_core;
        r->own_certified = c->own_certified;
        r->core_certified = c->core_certified;
        r->reason = dup_str(c->reason);
    }
    foilx_bifurcation_clear(T);
    return PYFX_OK;
}

void pyfx_bifurcation_clear(pyfx_bifurcation *res)
{
    for (long i = 0; res->crit && i < res->ncrit; i++)
    {
        pyfx_critical *r = res->crit + i;
        free(r->polynomial); free(r->coefficients); ball_clear(&r->value);
        free(r->lo); free(r->hi); free(r->closed); free(r->origin); free(r->at_text);
    }
    for (long i = 0; res->cell && i < res->ncell; i++)
    {
        free(res->cell[i].witness);
        free(res->cell[i].reason);
    }
    free(res->crit); free(res->cell);
    free(res->reason); free(res->lo); free(res->hi); free(res->claim_text);
    memset(res, 0, sizeof *res);
}

/* ---- dynamics ---- */

void pyfx_dyn_opts_init(pyfx_dyn_opts *o, double tmax)
{
    foilx_dyn_opts_t d;
    foilx_dyn_opts_init(d);
    o->stepper = d->method;
    o->epsabs = d->epsabs;
    o->epsrel = d->epsrel;
    o->tmax = tmax;
    o->contact_gap = d->contact_gap;
    o->r_far = d->r_far;
    o->max_steps = d->max_steps;
}

const char *pyfx_steppers(void)
{
    static char buf[512];
    size_t u = 0;
    buf[0] = '\0';
    for (int i = 0; i < foilx_dyn_method_count() && u < sizeof buf; i++)
        u += (size_t) snprintf(buf + u, sizeof buf - u, "%s%s", i ? "|" : "", foilx_dyn_method_name(i));
    return buf;
}

/* The public options from o; the stepper is checked here for a message that
   lists the names (the library's check says only that it is unknown). */
static int dyn_opts_from(foilx_dyn_opts_t d, const pyfx_dyn_opts *o, char *msg, size_t len)
{
    int known = 0;
    for (int i = 0; i < foilx_dyn_method_count(); i++)
        known |= !strcmp(o->stepper, foilx_dyn_method_name(i));
    if (!known)
    {
        char shown[96];
        size_t u;
        show(shown, sizeof shown, o->stepper);
        u = (size_t) snprintf(msg, len, "stepper = %s is not one of", shown);
        for (int i = 0; i < foilx_dyn_method_count() && u < len; i++)
            u += (size_t) snprintf(msg + u, len - u, " %s", foilx_dyn_method_name(i));
        return 0;
    }
    foilx_dyn_opts_init(d);
    d->method = o->stepper;
    d->epsabs = o->epsabs;
    d->epsrel = o->epsrel;
    d->tmax = o->tmax;
    d->contact_gap = o->contact_gap;
    d->r_far = o->r_far;
    d->max_steps = o->max_steps;
    return 1;
}

int pyfx_trajectory_run(pyfx_trajectory *res, const pyfx_params *P, const double s0[4],
                        const pyfx_dyn_opts *o, long max_points, char *msg, size_t len)
{
    foilx_dyn_opts_t d;
    foilx_orbit_t orb;
    memset(res, 0, sizeof *res);
    if (!dyn_opts_from(d, o, msg, len))
        return PYFX_BAD_INPUT;
    if (max_points < 2 || max_points > 10000000)
    {
        snprintf(msg, len, "max_points = %ld: must be in 2 .. 10^7", max_points);
        return PYFX_BAD_INPUT;
    }
    /* the start and one state per accepted step: at most max_points states */
    int capped = d->max_steps > max_points - 1;
    if (capped)
        d->max_steps = max_points - 1;
    foilx_orbit_init(orb);
    foilx_status st = foilx_orbit_compute(orb, P->p, s0, d, 1, msg, len);
    if (st != FOILX_OK)
    {
        foilx_orbit_clear(orb);
        return glue_code(st);
    }
    long n = orb->n < max_points ? orb->n : max_points;
    int full = orb->n > max_points
               || (capped && orb->outcome == FOILX_OUTCOME_UNDECIDED && orb->nsteps >= d->max_steps);
    res->states = malloc((size_t) (n > 0 ? n : 1) * 6 * sizeof(double));
    if (res->states == NULL)
    {
        foilx_orbit_clear(orb);
        snprintf(msg, len, "out of memory");
        return PYFX_FAILED;
    }
    foilx_hamiltonian_d_array(res->states, P->p, orb->states, n);   /* H first, then spread */
    for (long k = n - 1; k >= 0; k--)
    {
        double *r = res->states + 6 * k, H = res->states[k];
        r[0] = orb->times[k];
        memcpy(r + 1, orb->states + 4 * k, 4 * sizeof(double));
        r[5] = H;
    }
    res->outcome = foilx_outcome_name(full ? FOILX_OUTCOME_UNDECIDED : orb->outcome);
    res->reason = full ? "more states than max_points" : orb->reason;
    res->t = orb->t;
    res->t_contact = orb->t_contact;
    res->H0 = orb->H0;
    res->drift = orb->drift;
    res->nsteps = orb->nsteps;
    res->npoints = n;
    foilx_orbit_clear(orb);
    return PYFX_OK;
}

void pyfx_trajectory_clear(pyfx_trajectory *res)
{
    free(res->states);
    memset(res, 0, sizeof *res);
}

void pyfx_basins_opts_init(pyfx_basins_opts *b)
{
    foilx_basins_opts_t bo;
    foilx_basins_opts_init(bo);
    b->nx = bo->nx; b->ny = bo->ny;
    b->xlo = bo->xlo; b->xhi = bo->xhi; b->ylo = bo->ylo; b->yhi = bo->yhi;
    b->aimed = bo->start == FOILX_START_AIMED;
    b->V = bo->V;
    b->stride = bo->stride; b->halo = bo->halo; b->symmetry = bo->symmetry; b->early = bo->early;
    b->progress = NULL;
    b->progress_arg = NULL;
}

const char *pyfx_label_name(int l)
{
    return l == FOILX_OUTCOME_FORBIDDEN ? "in-disc"
         : l >= 0 && l <= FOILX_OUTCOME_FAILED ? foilx_outcome_name((foilx_outcome) l) : "unknown";
}

int pyfx_basins_compute(pyfx_basins *res, const pyfx_params *P, const pyfx_dyn_opts *o,
                        const pyfx_basins_opts *b, char *msg, size_t len)
{
    foilx_dyn_opts_t d;
    foilx_basins_opts_t bo;
    memset(res, 0, sizeof *res);
    if (!dyn_opts_from(d, o, msg, len))
        return PYFX_BAD_INPUT;
    foilx_basins_opts_init(bo);
    bo->nx = b->nx; bo->ny = b->ny;
    bo->xlo = b->xlo; bo->xhi = b->xhi; bo->ylo = b->ylo; bo->yhi = b->yhi;
    bo->start = b->aimed ? FOILX_START_AIMED : FOILX_START_AT_REST;
    bo->V = b->V;
    bo->stride = b->stride; bo->halo = b->halo; bo->symmetry = b->symmetry; bo->early = b->early;
    bo->progress = b->progress;
    bo->progress_arg = b->progress_arg;
    foilx_basins_struct *B = malloc(sizeof *B);
    if (B == NULL)
    {
        snprintf(msg, len, "out of memory");
        return PYFX_FAILED;
    }
    foilx_basins_init(B);
    res->handle = B;
    foilx_status st = foilx_basins_compute(B, P->p, d, bo, msg, len);
    if (st != FOILX_OK)
    {
        pyfx_basins_clear(res);
        return glue_code(st);
    }
    res->x = malloc((size_t) B->nx * sizeof(double));
    res->y = malloc((size_t) B->ny * sizeof(double));
    if (res->x == NULL || res->y == NULL)
    {
        pyfx_basins_clear(res);
        snprintf(msg, len, "out of memory");
        return PYFX_FAILED;
    }
    for (int i = 0; i < B->nx; i++) res->x[i] = foilx_basins_x(bo, i);
    for (int j = 0; j < B->ny; j++) res->y[j] = foilx_basins_y(bo, j);
    res->nx = B->nx; res->ny = B->ny;
    res->label = B->label; res->time = B->time; res->integrated = B->how;
    memcpy(res->count, B->count, sizeof res->count);
    res->ntraj = B->ntraj; res->nearly = B->nearly;
    res->max_drift = B->max_drift; res->seconds = B->seconds;
    return PYFX_OK;
}

void pyfx_basins_clear(pyfx_basins *res)
{
    if (res->handle)
    {
        foilx_basins_clear(res->handle);
        free(res->handle);
    }
    free(res->x);
    free(res->y);
    memset(res, 0, sizeof *res);
}

void pyfx_scatter_opts_init(pyfx_scatter_opts *s)
{
    foilx_scatter_opts_t so;
    foilx_scatter_opts_init(so);
    s->E = so->E; s->y0 = so->y0; s->blo = so->blo; s->bhi = so->bhi; s->n = so->n; s->early = so->early;
    s->progress = NULL;
    s->progress_arg = NULL;
}

int pyfx_scatter_compute(pyfx_scatter *res, const pyfx_params *P, const pyfx_dyn_opts *o,
                         const pyfx_scatter_opts *s, char *msg, size_t len)
{
    foilx_dyn_opts_t d;
    foilx_scatter_opts_t so;
    memset(res, 0, sizeof *res);
    if (!dyn_opts_from(d, o, msg, len))
        return PYFX_BAD_INPUT;
    foilx_scatter_opts_init(so);
    so->E = s->E; so->y0 = s->y0; so->blo = s->blo; so->bhi = s->bhi; so->n = s->n; so->early = s->early;
    so->progress = s->progress;
    so->progress_arg = s->progress_arg;
    foilx_scatter_struct *S = malloc(sizeof *S);
    if (S == NULL)
    {
        snprintf(msg, len, "out of memory");
        return PYFX_FAILED;
    }
    foilx_scatter_init(S);
    res->handle = S;
    foilx_status st = foilx_scatter_compute(S, P->p, d, so, msg, len);
    if (st != FOILX_OK)
    {
        pyfx_scatter_clear(res);
        return glue_code(st);
    }
    res->n = S->n;
    res->b0 = S->b0; res->theta = S->theta; res->b1 = S->b1; res->t = S->t; res->drift = S->drift;
    res->outcome = S->outcome;
    res->nearly = S->nearly;
    res->max_drift = S->max_drift;
    res->seconds = S->seconds;
    return PYFX_OK;
}

void pyfx_scatter_clear(pyfx_scatter *res)
{
    if (res->handle)
    {
        foilx_scatter_clear(res->handle);
        free(res->handle);
    }
    memset(res, 0, sizeof *res);
}

/* ---- certified basins ---- */

void pyfx_cert_opts_init(pyfx_cert_opts *c)
{
    foilx_basins_cert_opts_t co;
    foilx_basins_cert_opts_init(co);
    c->passes = co->passes;
    c->lohner = co->method == FOILX_VALID_LOHNER;
    c->tmax = co->tmax;
    c->progress = NULL;
    c->progress_arg = NULL;
}

static void cert_opts_from(foilx_basins_cert_opts_t co, const pyfx_cert_opts *c)
{
    foilx_basins_cert_opts_init(co);
    co->passes = c->passes;
    co->method = c->lohner ? FOILX_VALID_LOHNER : FOILX_VALID_DIRECT;
    co->tmax = c->tmax;
    co->progress = c->progress;
    co->progress_arg = c->progress_arg;
}

int pyfx_cert_pass(const char **method, long *prec, long *order, const pyfx_cert_opts *c, int pass)
{
    foilx_basins_cert_opts_t co;
    cert_opts_from(co, c);
    return foilx_basins_cert_pass(method, prec, order, co, pass) == FOILX_OK ? PYFX_OK : PYFX_BAD_INPUT;
}

static void basins_opts_from(foilx_basins_opts_t bo, const pyfx_basins_opts *b)
{
    foilx_basins_opts_init(bo);
    bo->nx = b->nx; bo->ny = b->ny;
    bo->xlo = b->xlo; bo->xhi = b->xhi; bo->ylo = b->ylo; bo->yhi = b->yhi;
    bo->start = b->aimed ? FOILX_START_AIMED : FOILX_START_AT_REST;
    bo->V = b->V;
    bo->stride = b->stride; bo->halo = b->halo; bo->symmetry = b->symmetry; bo->early = b->early;
}

int pyfx_basins_certify(pyfx_basins_cert *res, const pyfx_params *P, const pyfx_basins_opts *b,
                        const pyfx_cert_opts *c, const unsigned char *hint, char *msg, size_t len)
{
    foilx_basins_opts_t bo;
    foilx_basins_cert_opts_t co;
    memset(res, 0, sizeof *res);
    basins_opts_from(bo, b);
    cert_opts_from(co, c);
    foilx_basins_cert_struct *C = malloc(sizeof *C);
    if (C == NULL)
    {
        snprintf(msg, len, "out of memory");
        return PYFX_FAILED;
    }
    foilx_basins_cert_init(C);
    res->handle = C;
    foilx_status st = foilx_basins_certify(C, P->p, bo, co, hint, msg, len);
    if (st != FOILX_OK && st != FOILX_UNDECIDED)
    {
        pyfx_basins_cert_clear(res);
        return glue_code(st);
    }
    size_t N = (size_t) C->nx * (size_t) C->ny;
    res->reason = calloc(N > 0 ? N : 1, 1);
    res->x = malloc((size_t) C->nx * sizeof(double));
    res->y = malloc((size_t) C->ny * sizeof(double));
    /* codes 1 .. 255 for the distinct reasons (the library has a few dozen);
       the reasons are the library's string constants */
    res->reasons = calloc(255, sizeof *res->reasons);
    if (res->reason == NULL || res->x == NULL || res->y == NULL || res->reasons == NULL)
    {
        pyfx_basins_cert_clear(res);
        snprintf(msg, len, "out of memory");
        return PYFX_FAILED;
    }
    for (size_t k = 0; k < N; k++)
    {
        const char *r = C->reason[k];
        if (r == NULL)
            continue;
        int q = 0;
        while (q < res->nreasons && strcmp(res->reasons[q], r) != 0)
            q++;
        if (q == res->nreasons)
        {
            if (res->nreasons == 255)
            {
                pyfx_basins_cert_clear(res);
                snprintf(msg, len, "more than 255 distinct reasons of undecided pixels");
                return PYFX_FAILED;
            }
            res->reasons[res->nreasons++] = r;
        }
        res->reason[k] = (unsigned char) (q + 1);
    }
    for (int i = 0; i < C->nx; i++) res->x[i] = foilx_basins_x(bo, i);
    for (int j = 0; j < C->ny; j++) res->y[j] = foilx_basins_y(bo, j);
    res->nx = C->nx; res->ny = C->ny;
    res->label = C->label; res->pass = C->pass; res->t_lo = C->t_lo; res->t_hi = C->t_hi;
    res->nsteps = C->nsteps;
    memcpy(res->count, C->count, sizeof res->count);
    memcpy(res->nrun, C->nrun, sizeof res->nrun);
    res->ndomain = C->ndomain; res->ncert = C->ncert;
    res->hint_agree = C->hint_agree; res->hint_disagree = C->hint_disagree;
    res->hint_undecided = C->hint_undecided;
    res->seconds = C->seconds; res->cpu_seconds = C->cpu_seconds; res->threads = C->threads;
    return PYFX_OK;
}

void pyfx_basins_cert_clear(pyfx_basins_cert *res)
{
    if (res->handle)
    {
        foilx_basins_cert_clear(res->handle);
        free(res->handle);
    }
    free(res->reason);
    free(res->reasons);
    free(res->x);
    free(res->y);
    memset(res, 0, sizeof *res);
}
