/* The glue of the Python extension to libfoilx (see pyfx_glue.h): written
   against the library's internal headers until the public API lands. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <flint/flint.h>
#include <flint/fmpz_poly.h>
#include <gsl/gsl_errno.h>
#include "params.h"
#include "poly_equilibria.h"
#include "cont_bif.h"
#include "model.h"
#include "dyn_integrate.h"
#include "dyn_basins.h"
#include "dyn_scatter.h"
#include "output.h"
#include "pyfx_glue.h"

struct pyfx_params { foilx_params_t p; };

const char *const pyfx_param_names[PYFX_NPARAMS] = { "a", "q1", "q2", "R", "rho", "m" };

static const char not_rational[] =
    "is not an exact rational (an integer, a decimal such as 1.43 or 2.5e-3, or a fraction such as 143/100)";

void pyfx_setup(void)
{
    gsl_set_error_handler_off();
}

const char *pyfx_version(void)
{
    return FOILX_VERSION;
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

static fmpq *param_ref(foilx_params_t p, int i)
{
    fmpq *v[PYFX_NPARAMS] = { p->a, p->q1, p->q2, p->R, p->rho, p->m };
    return v[i];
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
    if (foilx_rational_parse(q, text))
        r = q_str(q);
    fmpq_clear(q);
    return r;
}

pyfx_params *pyfx_params_new(const char *const text[PYFX_NPARAMS], char *msg, size_t len)
{
    pyfx_params *P = malloc(sizeof *P);
    char shown[96];
    if (P == NULL)
    {
        snprintf(msg, len, "out of memory");
        return NULL;
    }
    foilx_params_init(P->p);
    for (int i = 0; i < PYFX_NPARAMS; i++)
        if (text[i] != NULL && !foilx_params_set_str(P->p, pyfx_param_names[i], text[i]))
        {
            show(shown, sizeof shown, text[i]);
            snprintf(msg, len, "%s = %s %s", pyfx_param_names[i], shown, not_rational);
            pyfx_params_free(P);
            return NULL;
        }
    /* the exact values: *_text is cut at 63 characters, the fmpq is whole */
    for (int i = 0; i < PYFX_NPARAMS; i++)
        if (text[i] != NULL && !foilx_rational_parse(param_ref(P->p, i), text[i]))
        {
            pyfx_params_free(P);
            snprintf(msg, len, "%s: cannot be read", pyfx_param_names[i]);
            return NULL;
        }
    if (foilx_params_check(msg, len, P->p) != FOILX_PARAMS_OK)
    {
        pyfx_params_free(P);
        return NULL;
    }
    return P;
}

void pyfx_params_free(pyfx_params *P)
{
    if (P == NULL) return;
    foilx_params_clear(P->p);
    free(P);
}

char *pyfx_params_get(const pyfx_params *P, int i)
{
    const fmpq *v[PYFX_NPARAMS] = { P->p->a, P->p->q1, P->p->q2, P->p->R, P->p->rho, P->p->m };
    return q_str(v[i]);
}

static void ball_set(pyfx_ball *b, const arb_t x, long digits)
{
    char *m, *r;
    foilx_arb_get_strs(&m, &r, x, digits);
    b->mid = from_flint(m);
    b->rad = from_flint(r);
}

static void ball_clear(pyfx_ball *b)
{
    free(b->mid);
    free(b->rad);
}

/* ---- equilibria ---- */

int pyfx_equilibria_solve(pyfx_equilibria *res, const pyfx_params *P, long digits, char *msg, size_t len)
{
    poly_equilibria_opts_t opts;
    poly_equilibria_t E;
    memset(res, 0, sizeof *res);
    if (digits < 1 || digits > 1000)
    {
        snprintf(msg, len, "digits = %ld: must be in 1 .. 1000", digits);
        return PYFX_BAD_INPUT;
    }
    poly_equilibria_opts_init(opts);
    opts->digits = digits;
    poly_equilibria_init(E);
    int st = poly_equilibria_solve(E, P->p, opts);
    if (st == POLY_ERROR)
    {
        snprintf(msg, len, "%s", E->reason);
        poly_equilibria_clear(E);
        return PYFX_BAD_INPUT;
    }
    res->status = st == POLY_CERTIFIED ? 0 : 1;
    res->count_certified = E->count_certified;
    res->reason = dup_str(E->reason);
    res->n = E->n;
    res->nexcluded = E->nexcluded;
    res->prec = E->prec;
    res->eq = calloc(E->n + 1, sizeof *res->eq);
    res->excluded = calloc(E->nexcluded + 1, sizeof *res->excluded);
    for (slong i = 0; i < E->n; i++)
    {
        const poly_equilibrium_struct *e = E->eq + i;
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
        r->potential = poly_potential_type_name(e->potential_type);
        r->phase = poly_phase_type_name(e->phase_type);
        r->on_axis = e->on_axis;
    }
    for (slong i = 0; i < E->nexcluded; i++)
    {
        ball_set(&res->excluded[i].x, E->excluded[i].x, digits);
        ball_set(&res->excluded[i].y, E->excluded[i].y, digits);
        res->excluded[i].reason = dup_str(E->excluded[i].reason);
    }
    poly_equilibria_clear(E);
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
    bif_opts_t o;
    bif_table_t T;
    char shown[96];
    memset(res, 0, sizeof *res);
    if (digits < 1 || digits > 1000)
    {
        snprintf(msg, len, "digits = %ld: must be in 1 .. 1000", digits);
        return PYFX_BAD_INPUT;
    }
    bif_opts_init(o);
    o->prec = prec;
    if (!foilx_rational_parse(o->lo, lo) || !foilx_rational_parse(o->hi, hi))
    {
        const char *bad = foilx_rational_parse(o->lo, lo) ? hi : lo;
        show(shown, sizeof shown, bad);
        snprintf(msg, len, "a_range %s = %s %s", bad == lo ? "low end" : "high end", shown, not_rational);
        bif_opts_clear(o);
        return PYFX_BAD_INPUT;
    }
    if (bif_params_check(msg, len, P->p, o) != FOILX_PARAMS_OK)
    {
        bif_opts_clear(o);
        return PYFX_BAD_INPUT;
    }
    bif_table_init(T);
    int st = bif_table_compute(T, P->p, o);
    bif_opts_clear(o);
    if (st == BIF_ERROR)
    {
        snprintf(msg, len, "%s", T->reason);
        bif_table_clear(T);
        return PYFX_BAD_INPUT;
    }
    res->status = st == BIF_OK ? 0 : 1;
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
        const bif_critical_struct *c = T->crit + i;
        pyfx_critical *r = res->crit + i;
        r->polynomial = from_flint(fmpz_poly_get_str_pretty(c->poly, "a"));
        r->coefficients = from_flint(fmpz_poly_get_str(c->poly));
        ball_set(&r->value, c->value, digits);
        r->lo = q_str(c->lo);
        r->hi = q_str(c->hi);
        r->closed = dup_str(c->closed);
        r->origin = dup_str(c->origin);
    }
    for (slong i = 0; i < T->ncell; i++)
    {
        const bif_cell_struct *c = T->cell + i;
        pyfx_cell *r = res->cell + i;
        r->witness = q_str(c->witness);
        r->status = c->count.status == BIF_OK ? 0 : 1;
        r->n_axis = c->count.n_axis;
        r->n_off = c->count.n_off;
        r->n_off_x0 = c->count.n_off_x0;
        r->n_max = c->count.n_max;
        r->n_min = c->count.n_min;
        r->n_saddle = c->count.n_saddle;
        r->n_type_undecided = c->count.n_type_undecided;
        r->n_core = c->count.n_core;
        r->own_certified = c->count.own_certified;
        r->core_certified = c->count.core_certified;
        r->reason = dup_str(c->count.reason);
    }
    bif_table_clear(T);
    return PYFX_OK;
}

void pyfx_bifurcation_clear(pyfx_bifurcation *res)
{
    for (long i = 0; res->crit && i < res->ncrit; i++)
    {
        pyfx_critical *r = res->crit + i;
        free(r->polynomial); free(r->coefficients); ball_clear(&r->value);
        free(r->lo); free(r->hi); free(r->closed); free(r->origin);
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
    dyn_opts_t d;
    dyn_opts_init(d);
    o->stepper = d->stepper;
    o->epsabs = d->epsabs;
    o->epsrel = d->epsrel;
    o->tmax = tmax;
    o->contact_gap = d->contact_gap;
    o->r_far = d->r_far;
    o->max_steps = d->max_steps;
}

const char *pyfx_steppers(void)
{
    return dyn_method_names();
}

static int dyn_opts_from(dyn_opts_t d, const pyfx_dyn_opts *o, char *msg, size_t len)
{
    dyn_opts_init(d);
    if (dyn_method_find(o->stepper) == NULL)
    {
        char shown[96];
        size_t u;
        show(shown, sizeof shown, o->stepper);
        u = (size_t) snprintf(msg, len, "stepper = %s is not one of", shown);
        for (const dyn_method *m = dyn_methods; m->name != NULL && u < len; m++)
            u += (size_t) snprintf(msg + u, len - u, " %s", m->name);
        return 0;
    }
    d->stepper = o->stepper;
    d->epsabs = o->epsabs;
    d->epsrel = o->epsrel;
    d->tmax = o->tmax;
    d->contact_gap = o->contact_gap;
    d->r_far = o->r_far;
    d->max_steps = o->max_steps;
    return dyn_opts_validate(d, msg, len);
}

typedef struct
{
    double *v;
    long n, alloc, max;
    const model_d_struct *M;
    int full;
}
track_struct;

static int record(void *arg, double t, const double *s)
{
    track_struct *tr = arg;
    if (tr->n == tr->max)
    {
        tr->full = 1;
        return 1;
    }
    if (tr->n == tr->alloc)
    {
        long na = tr->alloc ? 2 * tr->alloc : 1024;
        if (na > tr->max) na = tr->max;
        double *nv = realloc(tr->v, (size_t) na * 6 * sizeof(double));
        if (nv == NULL)
        {
            tr->full = 2;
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

static int finite4(const double *s)
{
    return isfinite(s[0]) && isfinite(s[1]) && isfinite(s[2]) && isfinite(s[3]);
}

int pyfx_trajectory_run(pyfx_trajectory *res, const pyfx_params *P, const double s0[4],
                        const pyfx_dyn_opts *o, long max_points, char *msg, size_t len)
{
    dyn_opts_t d;
    model_d_t M;
    dyn_integrator_t I;
    dyn_result_t r;
    memset(res, 0, sizeof *res);
    if (!dyn_opts_from(d, o, msg, len))
        return PYFX_BAD_INPUT;
    if (max_points < 2 || max_points > 100000000)
    {
        snprintf(msg, len, "max_points = %ld: must be in 2 .. 10^8", max_points);
        return PYFX_BAD_INPUT;
    }
    if (!finite4(s0))
    {
        snprintf(msg, len, "initial state (%g, %g, %g, %g) is not finite", s0[0], s0[1], s0[2], s0[3]);
        return PYFX_BAD_INPUT;
    }
    model_d_init(M, P->p);
    if (!model_d_in_domain(M, s0[0], s0[1]))
    {
        snprintf(msg, len, "initial position (%.17g, %.17g) is inside a contact disc (x -+ a)^2 + y^2 <= R^2",
                 s0[0], s0[1]);
        return PYFX_BAD_INPUT;
    }
    if (dyn_integrator_init(I, M, d) != 0)
    {
        snprintf(msg, len, "cannot allocate the integrator");
        return PYFX_FAILED;
    }
    track_struct tr = { NULL, 0, 0, max_points, M, 0 };
    dyn_integrator_run(r, I, s0, record, &tr);
    dyn_integrator_clear(I);
    if (tr.full == 2)
    {
        free(tr.v);
        snprintf(msg, len, "out of memory");
        return PYFX_FAILED;
    }
    res->outcome = dyn_outcome_name(r->outcome);
    res->reason = tr.full ? "more states than max_points" : r->reason ? r->reason : "";
    res->t = r->t;
    res->t_contact = r->t_contact;
    res->H0 = r->H0;
    res->drift = r->drift;
    res->nsteps = r->nsteps;
    res->npoints = tr.n;
    res->states = tr.v;
    return PYFX_OK;
}

void pyfx_trajectory_clear(pyfx_trajectory *res)
{
    free(res->states);
    memset(res, 0, sizeof *res);
}

void pyfx_basins_opts_init(pyfx_basins_opts *b)
{
    dyn_basins_opts_t bo;
    dyn_basins_opts_init(bo);
    b->nx = bo->nx; b->ny = bo->ny;
    b->xlo = bo->xlo; b->xhi = bo->xhi; b->ylo = bo->ylo; b->yhi = bo->yhi;
    b->aimed = bo->init == DYN_INIT_AIMED;
    b->V = bo->V;
    b->stride = bo->stride; b->halo = bo->halo; b->symmetry = bo->symmetry; b->early = bo->early;
}

const char *pyfx_label_name(int l)
{
    return l == DYN_LABEL_FORBIDDEN ? "in-disc" : l >= 0 && l <= DYN_FAILED ? dyn_outcome_name((dyn_outcome) l) : "unknown";
}

int pyfx_basins_compute(pyfx_basins *res, const pyfx_params *P, const pyfx_dyn_opts *o,
                        const pyfx_basins_opts *b, char *msg, size_t len)
{
    dyn_opts_t d;
    dyn_basins_opts_t bo;
    model_d_t M;
    memset(res, 0, sizeof *res);
    if (!dyn_opts_from(d, o, msg, len))
        return PYFX_BAD_INPUT;
    dyn_basins_opts_init(bo);
    bo->nx = b->nx; bo->ny = b->ny;
    bo->xlo = b->xlo; bo->xhi = b->xhi; bo->ylo = b->ylo; bo->yhi = b->yhi;
    bo->init = b->aimed ? DYN_INIT_AIMED : DYN_INIT_REST;
    bo->V = b->V;
    bo->stride = b->stride; bo->halo = b->halo; bo->symmetry = b->symmetry; bo->early = b->early;
    if (b->halo != 0 && b->halo != 1)
    {
        snprintf(msg, len, "halo = %d: must be 0 or 1", b->halo);
        return PYFX_BAD_INPUT;
    }
    if (!(isfinite(b->xlo) && isfinite(b->xhi) && isfinite(b->ylo) && isfinite(b->yhi)))
    {
        snprintf(msg, len, "the region [%g, %g] x [%g, %g] is not finite", b->xlo, b->xhi, b->ylo, b->yhi);
        return PYFX_BAD_INPUT;
    }
    if (!dyn_basins_opts_validate(bo, msg, len))
        return PYFX_BAD_INPUT;
    dyn_basins_struct *B = malloc(sizeof *B);
    res->x = malloc((size_t) b->nx * sizeof(double));
    res->y = malloc((size_t) b->ny * sizeof(double));
    if (B == NULL || res->x == NULL || res->y == NULL)
    {
        free(B);
        pyfx_basins_clear(res);
        snprintf(msg, len, "out of memory");
        return PYFX_FAILED;
    }
    model_d_init(M, P->p);
    dyn_basins_init(B);
    res->handle = B;
    if (dyn_basins_compute(B, M, d, bo) != 0)
    {
        pyfx_basins_clear(res);
        snprintf(msg, len, "the basins computation failed (out of memory?)");
        return PYFX_FAILED;
    }
    for (int i = 0; i < b->nx; i++) res->x[i] = dyn_basins_x(bo, i);
    for (int j = 0; j < b->ny; j++) res->y[j] = dyn_basins_y(bo, j);
    res->nx = B->nx; res->ny = B->ny;
    res->label = B->label; res->time = B->time; res->integrated = B->integrated;
    memcpy(res->count, B->count, sizeof res->count);
    res->ntraj = B->ntraj; res->nearly = B->nearly;
    res->max_drift = B->max_drift; res->seconds = B->seconds;
    return PYFX_OK;
}

void pyfx_basins_clear(pyfx_basins *res)
{
    if (res->handle)
    {
        dyn_basins_clear(res->handle);
        free(res->handle);
    }
    free(res->x);
    free(res->y);
    memset(res, 0, sizeof *res);
}

void pyfx_scatter_opts_init(pyfx_scatter_opts *s)
{
    dyn_scatter_opts_t so;
    dyn_scatter_opts_init(so);
    s->E = so->E; s->y0 = so->y0; s->blo = so->blo; s->bhi = so->bhi; s->n = so->n; s->early = so->early;
}

int pyfx_scatter_compute(pyfx_scatter *res, const pyfx_params *P, const pyfx_dyn_opts *o,
                         const pyfx_scatter_opts *s, char *msg, size_t len)
{
    dyn_opts_t d;
    dyn_scatter_opts_t so;
    model_d_t M;
    memset(res, 0, sizeof *res);
    if (!dyn_opts_from(d, o, msg, len))
        return PYFX_BAD_INPUT;
    dyn_scatter_opts_init(so);
    so->E = s->E; so->y0 = s->y0; so->blo = s->blo; so->bhi = s->bhi; so->n = s->n; so->early = s->early;
    if (s->n < 1 || s->n > 100000000)
    {
        snprintf(msg, len, "n = %ld: must be in 1 .. 10^8", s->n);
        return PYFX_BAD_INPUT;
    }
    if (!(isfinite(s->E) && isfinite(s->y0) && isfinite(s->blo) && isfinite(s->bhi)))
    {
        snprintf(msg, len, "E, y0 and the b0 range must be finite");
        return PYFX_BAD_INPUT;
    }
    if (!dyn_scatter_opts_validate(so, msg, len))
        return PYFX_BAD_INPUT;
    model_d_init(M, P->p);
    for (long k = 0; k < so->n; k++)
    {
        double b = so->n == 1 ? so->blo : so->blo + (so->bhi - so->blo) * k / (so->n - 1), s0[4];
        if (dyn_scatter_initial(s0, M, so->E, b, so->y0) != 0)
        {
            snprintf(msg, len, "start (b0, y0) = (%.17g, %.17g) is inside a contact disc or has U >= E = %.17g",
                     b, so->y0, so->E);
            return PYFX_BAD_INPUT;
        }
    }
    dyn_scatter_struct *S = malloc(sizeof *S);
    if (S == NULL)
    {
        snprintf(msg, len, "out of memory");
        return PYFX_FAILED;
    }
    dyn_scatter_init(S);
    res->handle = S;
    if (dyn_scatter_compute(S, M, d, so) != 0)
    {
        pyfx_scatter_clear(res);
        snprintf(msg, len, "the scattering computation failed (out of memory?)");
        return PYFX_FAILED;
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
        dyn_scatter_clear(res->handle);
        free(res->handle);
    }
    memset(res, 0, sizeof *res);
}
