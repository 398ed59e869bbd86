/* Certified enumeration of the equilibria: see poly_equilibria.h and
   notes/poly.md (algorithm and proof of completeness).

   Outline. S = poly_system (exact). On the axis y = 0, dU/dy = 0 identically
   and dU/dx = 0 exactly at the roots of the invariant-line polynomial L, whose
   real roots are isolated in Arb. Off the axis, with Y = y^2, the cleared
   system is P(x, Y) = G(x, Y) = 0 (P = numerator of dU/dx, G = numerator of
   dU/dy divided by y); every real solution with Y > 0 has x a real root of
   Res_Y(P, G) and Y a positive root of Res_x(P, G), so it lies in one cell of
   the grid of their (disjoint) isolating balls, and each cell holds at most
   one candidate point. A cell is decided by exclusion (P or G has no zero on
   it) or by the Krawczyk test (exactly one solution). Roots of the cleared
   system on a contact circle or where a cleared denominator vanishes are
   found exactly (gcds) and listed as excluded. Everything is retried at
   doubled precision until decided or opts->prec_max is exceeded. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdatomic.h>
#include <flint/fmpz_mpoly.h>
#include <flint/fmpz_poly_factor.h>
#include <arb_fmpz_poly.h>
#include "poly_equilibria.h"
#include "poly_system.h"
#include "poly_bivar.h"
#include "poly_krawczyk.h"
#include "poly_realroot.h"
#include "poly_classify.h"
#include "model.h"

/* ------------------------------------------------------------------ */
/* options, init, clear, names                                          */

void poly_equilibria_opts_init(poly_equilibria_opts_t opts)
{
    opts->digits = 15;
    opts->prec_max = 4096;
}

void poly_equilibria_init(poly_equilibria_t res)
{
    res->status = POLY_UNDECIDED;
    res->reason[0] = '\0';
    res->n = 0;
    res->eq = NULL;
    res->nexcluded = 0;
    res->excluded = NULL;
    res->prec = 0;
    res->count_certified = 0;
}

static void eq_init(poly_equilibrium_struct *e)
{
    arb_init(e->x); arb_init(e->y); arb_init(e->U);
    for (int i = 0; i < 3; i++) arb_init(e->hess[i]);
    arb_init(e->h[0]); arb_init(e->h[1]);
    acb_init(e->lambda[0]); acb_init(e->lambda[1]);
    e->potential_type = POTENTIAL_UNDECIDED;
    e->phase_type = PHASE_UNDECIDED;
    e->on_axis = 0;
}

static void eq_clear(poly_equilibrium_struct *e)
{
    arb_clear(e->x); arb_clear(e->y); arb_clear(e->U);
    for (int i = 0; i < 3; i++) arb_clear(e->hess[i]);
    arb_clear(e->h[0]); arb_clear(e->h[1]);
    acb_clear(e->lambda[0]); acb_clear(e->lambda[1]);
}

void poly_equilibria_clear(poly_equilibria_t res)
{
    for (slong i = 0; i < res->n; i++)
        eq_clear(res->eq + i);
    for (slong i = 0; i < res->nexcluded; i++)
    {
        arb_clear(res->excluded[i].x);
        arb_clear(res->excluded[i].y);
    }
    flint_free(res->eq);
    flint_free(res->excluded);
    poly_equilibria_init(res);
}

const char *poly_potential_type_name(poly_potential_type t)
{
    switch (t)
    {
        case POTENTIAL_MAXIMUM: return "maximum";
        case POTENTIAL_MINIMUM: return "minimum";
        case POTENTIAL_SADDLE: return "saddle";
        case POTENTIAL_DEGENERATE: return "degenerate";
        default: return "undecided";
    }
}

const char *poly_phase_type_name(poly_phase_type t)
{
    switch (t)
    {
        case PHASE_SADDLE_SADDLE: return "saddle-saddle";
        case PHASE_SADDLE_CENTER: return "saddle-center";
        case PHASE_CENTER_CENTER: return "center-center";
        case PHASE_DEGENERATE: return "degenerate";
        default: return "undecided";
    }
}

/* ------------------------------------------------------------------ */
/* growing lists inside the result                                      */

/* internal per-equilibrium data kept beside res->eq */
typedef struct
{
    int kind;          /* 0: Krawczyk-verified; 1: on-axis, U_xx = 0 exactly; 2: on-axis, U_yy = 0 exactly; 3: both */
    slong piece;       /* on-axis: index of the squarefree piece of L */
    slong root;        /* and of the real root in it (ascending) */
}
eq_info;

typedef struct
{
    poly_equilibria_struct *res;
    eq_info *info;
    slong alloc_eq, alloc_ex;
}
lists;

static poly_equilibrium_struct *push_eq(lists *L, const eq_info *inf)
{
    poly_equilibria_struct *r = L->res;
    if (r->n == L->alloc_eq)
    {
        L->alloc_eq = 2 * L->alloc_eq + 4;
        r->eq = flint_realloc(r->eq, L->alloc_eq * sizeof(poly_equilibrium_struct));
        L->info = flint_realloc(L->info, L->alloc_eq * sizeof(eq_info));
    }
    eq_init(r->eq + r->n);
    L->info[r->n] = *inf;
    return r->eq + r->n++;
}

static void push_ex(lists *L, const arb_t x, const arb_t y, const char *reason)
{
    poly_equilibria_struct *r = L->res;
    if (r->nexcluded == L->alloc_ex)
    {
        L->alloc_ex = 2 * L->alloc_ex + 4;
        r->excluded = flint_realloc(r->excluded, L->alloc_ex * sizeof(poly_excluded_struct));
    }
    poly_excluded_struct *e = r->excluded + r->nexcluded++;
    arb_init(e->x); arb_init(e->y);
    arb_set(e->x, x);
    arb_set(e->y, y);
    snprintf(e->reason, sizeof e->reason, "%s", reason);
}

static void lists_reset(lists *L)
{
    poly_equilibria_struct *r = L->res;
    for (slong i = 0; i < r->n; i++)
        eq_clear(r->eq + i);
    for (slong i = 0; i < r->nexcluded; i++)
    {
        arb_clear(r->excluded[i].x);
        arb_clear(r->excluded[i].y);
    }
    r->n = 0;
    r->nexcluded = 0;
}

/* ------------------------------------------------------------------ */
/* certified real roots of squarefree integer polynomials               */

typedef struct
{
    slong n, alloc;
    arb_ptr x;
    slong *piece;   /* which input polynomial */
    slong *index;   /* index among that polynomial's real roots (ascending) */
}
rootlist;

static void rootlist_init(rootlist *R)
{
    R->n = R->alloc = 0;
    R->x = NULL;
    R->piece = R->index = NULL;
}

static void rootlist_clear(rootlist *R)
{
    if (R->x != NULL)
        _arb_vec_clear(R->x, R->alloc);
    flint_free(R->piece);
    flint_free(R->index);
    rootlist_init(R);
}

/* The real roots of the squarefree polynomials f[0..nf-1] (pairwise coprime
   when sorted is set), computed to about prec bits (poly_realroot_isolate:
   exact Descartes isolation, then interval Newton). With sorted: one ascending list, and 0
   is returned unless consecutive balls are disjoint. */
static int real_roots(rootlist *R, const fmpz_poly_struct *f, slong nf, int sorted, slong prec)
{
    slong total = 0, k = 0;
    rootlist_clear(R);
    for (slong i = 0; i < nf; i++)
        total += FLINT_MAX(0, fmpz_poly_degree(f + i));
    R->alloc = FLINT_MAX(total, 1);
    R->x = _arb_vec_init(R->alloc);
    R->piece = flint_malloc(R->alloc * sizeof(slong));
    R->index = flint_malloc(R->alloc * sizeof(slong));
    for (slong i = 0; i < nf; i++)
    {
        slong d = fmpz_poly_degree(f + i);
        if (d < 1)
            continue;
        /* isolating balls of the real roots, ascending and disjoint (poly_realroot.h) */
        arb_ptr r = _arb_vec_init(d);
        slong nr = poly_realroot_isolate(r, f + i, prec);
        for (slong j = 0; j < nr; j++)
        {
            arb_swap(R->x + k, r + j);
            R->piece[k] = i;
            R->index[k] = j;
            k++;
        }
        _arb_vec_clear(r, d);
    }
    R->n = k;
    if (!sorted)
        return 1;
    /* insertion sort by midpoint */
    for (slong i = 1; i < R->n; i++)
        for (slong j = i; j > 0 && arf_cmp(arb_midref(R->x + j - 1), arb_midref(R->x + j)) > 0; j--)
        {
            arb_swap(R->x + j - 1, R->x + j);
            slong t = R->piece[j - 1]; R->piece[j - 1] = R->piece[j]; R->piece[j] = t;
            t = R->index[j - 1]; R->index[j - 1] = R->index[j]; R->index[j] = t;
        }
    for (slong i = 1; i < R->n; i++)
        if (arb_overlaps(R->x + i - 1, R->x + i))
            return 0;
    return 1;
}

/* ------------------------------------------------------------------ */
/* the functions for Krawczyk                                           */

typedef struct
{
    const foilx_params_struct *p;
    model_arb_t M;
    slong prec;
    int have;
}
gradU_data;

static void gradU_data_init(gradU_data *d, const foilx_params_t p)
{
    d->p = p;
    d->have = 0;
    d->prec = 0;
}

static void gradU_data_clear(gradU_data *d)
{
    if (d->have)
        model_arb_clear(d->M);
    d->have = 0;
}

static void gradU_data_prec(gradU_data *d, slong prec)
{
    if (d->have && d->prec >= prec)
        return;
    if (d->have)
        model_arb_clear(d->M);
    model_arb_init(d->M, d->p, prec);
    d->have = 1;
    d->prec = prec;
}

typedef struct
{
    const poly_bivar_struct *P, *G;
}
PG_data;

/* the cleared system (P, G) in (x, Y) */
static void PG_fn(arb_ptr f, arb_ptr J, const arb_t x, const arb_t Y, void *data, slong prec)
{
    PG_data *d = data;
    poly_bivar_evaluate_arb(f ? f + 0 : NULL, J ? J + 0 : NULL, J ? J + 1 : NULL, d->P, x, Y, prec);
    poly_bivar_evaluate_arb(f ? f + 1 : NULL, J ? J + 2 : NULL, J ? J + 3 : NULL, d->G, x, Y, prec);
}

/* The cleared numerators of grad U in (x, y): F = (P(x, y^2), y G(x, y^2)).
   In the physical domain the denominators do not vanish, so on a box inside
   the domain the zeros of F are exactly the zeros of grad U; a Krawczyk
   proof for F there is one for grad U (and polynomials are much cheaper to
   evaluate than the logarithms). */
static void numer_fn(arb_ptr f, arb_ptr J, const arb_t x, const arb_t y, void *data, slong prec)
{
    PG_data *d = data;
    arb_t Y, p, px, pY, g, gx, gY;
    arb_init(Y); arb_init(p); arb_init(px); arb_init(pY); arb_init(g); arb_init(gx); arb_init(gY);
    arb_sqr(Y, y, prec);
    /* P's value only for f; G's value also for J (the y-derivative of y G) */
    poly_bivar_evaluate_arb(f ? p : NULL, J ? px : NULL, J ? pY : NULL, d->P, x, Y, prec);
    poly_bivar_evaluate_arb(g, J ? gx : NULL, J ? gY : NULL, d->G, x, Y, prec);
    if (f != NULL)
    {
        arb_set(f + 0, p);
        arb_mul(f + 1, y, g, prec);
    }
    if (J != NULL)
    {
        arb_set(J + 0, px);
        arb_mul(J + 1, y, pY, prec);
        arb_mul_2exp_si(J + 1, J + 1, 1);
        arb_mul(J + 2, y, gx, prec);
        arb_mul(J + 3, Y, gY, prec);
        arb_mul_2exp_si(J + 3, J + 3, 1);
        arb_add(J + 3, J + 3, g, prec);
    }
    arb_clear(Y); arb_clear(p); arb_clear(px); arb_clear(pY); arb_clear(g); arb_clear(gx); arb_clear(gY);
}

/* ------------------------------------------------------------------ */
/* exact preparation                                                    */

/* a squarefree piece of the line polynomial: its roots have multiplicity
   mult in L; yy_zero: U_yy vanishes exactly there (G(x, 0) = 0) */
typedef struct
{
    fmpz_poly_t f;
    slong mult;
    int yy_zero;
}
line_piece;

/* a spurious on-axis root family: factor of gcd(px(x,0), den_x(x,0)) */
typedef struct
{
    fmpz_poly_t f;
    char reason[120];
}
spurious_piece;

typedef struct
{
    poly_system_t S;
    poly_bivar_t P, G;
    line_piece *lp;
    slong nlp;
    spurious_piece *sp;
    slong nsp;
    fmpz_poly_struct *rx, *ry;   /* squarefree factors of Res_Y (in x), Res_x (in Y, Y-free) */
    slong nrx, nry;
    fmpz_poly_t hcirc[2];        /* left, right: x of exact on-circle roots (squarefree, Y0 != 0) */
    fmpq_poly_t T[2];            /* Y = T_c(x) on circle c */
    arb_t a, R;                  /* exact parameters put in balls at the current precision */
    int offaxis_none;            /* G is a nonzero constant: no off-axis solution */
    char undecided[256];         /* an exact obstruction (common factor) */
}
prep_struct;

static void fmpz_poly_from_fmpq_poly(fmpz_poly_t r, const fmpq_poly_t f)
{
    fmpq_poly_get_numerator(r, f);
    fmpz_poly_primitive_part(r, r);
}

/* squarefree factors (exponents dropped) of f into a new array */
static slong sqfree_parts(fmpz_poly_struct **out, const fmpz_poly_t f)
{
    fmpz_poly_factor_t fac;
    slong n = 0;
    fmpz_poly_factor_init(fac);
    if (fmpz_poly_degree(f) >= 1)
        fmpz_poly_factor_squarefree(fac, f);
    *out = flint_malloc(FLINT_MAX(fac->num, 1) * sizeof(fmpz_poly_struct));
    for (slong i = 0; i < fac->num; i++)
        if (fmpz_poly_degree(fac->p + i) >= 1)
        {
            fmpz_poly_init((*out) + n);
            fmpz_poly_set((*out) + n, fac->p + i);
            n++;
        }
    fmpz_poly_factor_clear(fac);
    return n;
}

/* (x + s a)^2 - R^2 or x + s a as fmpz_poly (primitive) */
static void geometric_poly(fmpz_poly_t r, const foilx_params_t p, int s, int circle)
{
    fmpq_poly_t t, u;
    fmpq_poly_init(t); fmpq_poly_init(u);
    fmpq_poly_set_coeff_si(t, 1, 1);
    fmpq_poly_set_coeff_fmpq(u, 0, p->a);
    if (s > 0)
        fmpq_poly_add(t, t, u);
    else
        fmpq_poly_sub(t, t, u);
    if (circle)
    {
        fmpq_t R2;
        fmpq_init(R2);
        fmpq_mul(R2, p->R, p->R);
        fmpq_poly_mul(t, t, t);
        fmpq_poly_zero(u);
        fmpq_poly_set_coeff_fmpq(u, 0, R2);
        fmpq_poly_sub(t, t, u);
        fmpq_clear(R2);
    }
    fmpz_poly_from_fmpq_poly(r, t);
    fmpq_poly_clear(t); fmpq_poly_clear(u);
}

static atomic_long solve_calls = 0;

static void prep_clear(prep_struct *W)
{
    poly_system_clear(W->S);
    poly_bivar_clear(W->P);
    poly_bivar_clear(W->G);
    for (slong i = 0; i < W->nlp; i++) fmpz_poly_clear(W->lp[i].f);
    flint_free(W->lp);
    for (slong i = 0; i < W->nsp; i++) fmpz_poly_clear(W->sp[i].f);
    flint_free(W->sp);
    for (slong i = 0; i < W->nrx; i++) fmpz_poly_clear(W->rx + i);
    flint_free(W->rx);
    for (slong i = 0; i < W->nry; i++) fmpz_poly_clear(W->ry + i);
    flint_free(W->ry);
    for (int c = 0; c < 2; c++)
    {
        fmpz_poly_clear(W->hcirc[c]);
        fmpq_poly_clear(W->T[c]);
    }
    arb_clear(W->a); arb_clear(W->R);
}

/* The system S (exact), the cleared system in (x, Y): P = num(dU/dx),
   G = num(dU/dy)/y, each reduced; every other field of W empty. */
static void prep_system(prep_struct *W, const foilx_params_t p)
{
    fmpq_mpoly_t gy, y;

    /* The first call of a process derives the numeric system directly (cheaper
       than deriving the symbolic one); later calls use the symbolic derivation,
       made once and specialised (poly_system_init_params_fast). Both give the
       same canonical system (tests/t_poly_system.c). */
    if (atomic_fetch_add(&solve_calls, 1) == 0)
        poly_system_init_params(W->S, p);
    else
        poly_system_init_params_fast(W->S, p);
    poly_bivar_init(W->P);
    poly_bivar_init(W->G);
    W->lp = NULL; W->nlp = 0;
    W->sp = NULL; W->nsp = 0;
    W->rx = W->ry = NULL; W->nrx = W->nry = 0;
    for (int c = 0; c < 2; c++)
    {
        fmpz_poly_init(W->hcirc[c]);
        fmpq_poly_init(W->T[c]);
    }
    arb_init(W->a); arb_init(W->R);
    W->offaxis_none = 0;
    W->undecided[0] = '\0';

    const fmpq_mpoly_ctx_struct *ctx = W->S->ctx;
    fmpq_mpoly_init(gy, ctx); fmpq_mpoly_init(y, ctx);
    fmpq_mpoly_gen(y, POLY_VAR_Y, ctx);
    if (!fmpq_mpoly_divides(gy, W->S->uy->num, y, ctx))
        flint_abort();  /* dU/dy is odd in y */
    poly_bivar_set_fmpq_mpoly_even(W->P, W->S->ux->num, ctx);
    poly_bivar_set_fmpq_mpoly_even(W->G, gy, ctx);
    fmpq_mpoly_clear(gy, ctx); fmpq_mpoly_clear(y, ctx);
}

/* On the axis: the squarefree pieces of the line polynomial L, each split by
   its gcd with G(x, 0), into W->lp. Lz (initialised by the caller) is set to
   L made primitive. */
static void prep_line_pieces(prep_struct *W, fmpz_poly_t Lz)
{
    fmpq_poly_t L;
    fmpz_poly_t G0, t, u;
    fmpz_poly_factor_t fac;
    fmpq_poly_init(L);
    fmpz_poly_init(G0); fmpz_poly_init(t); fmpz_poly_init(u);

    poly_system_get_fmpq_poly_x(L, W->S->line, W->S);
    fmpz_poly_from_fmpq_poly(Lz, L);
    if (W->G->len > 0)
        fmpz_poly_set(G0, W->G->c + 0);
    fmpz_poly_factor_init(fac);
    if (fmpz_poly_degree(Lz) >= 1)
        fmpz_poly_factor_squarefree(fac, Lz);
    W->lp = flint_malloc(2 * FLINT_MAX(fac->num, 1) * sizeof(line_piece));
    for (slong i = 0; i < fac->num; i++)
    {
        if (fmpz_poly_degree(fac->p + i) < 1)
            continue;
        /* split off the roots where U_yy = G(x,0)/den = 0 exactly */
        fmpz_poly_gcd(t, fac->p + i, G0);
        if (fmpz_poly_degree(t) >= 1)
        {
            fmpz_poly_init(W->lp[W->nlp].f);
            fmpz_poly_set(W->lp[W->nlp].f, t);
            W->lp[W->nlp].mult = fac->exp[i];
            W->lp[W->nlp].yy_zero = 1;
            W->nlp++;
            fmpz_poly_divides(u, fac->p + i, t);
        }
        else
            fmpz_poly_set(u, fac->p + i);
        if (fmpz_poly_degree(u) >= 1)
        {
            fmpz_poly_init(W->lp[W->nlp].f);
            fmpz_poly_set(W->lp[W->nlp].f, u);
            W->lp[W->nlp].mult = fac->exp[i];
            W->lp[W->nlp].yy_zero = 0;
            W->nlp++;
        }
    }
    fmpz_poly_factor_clear(fac);

    fmpq_poly_clear(L);
    fmpz_poly_clear(G0); fmpz_poly_clear(t); fmpz_poly_clear(u);
}

/* Splits gz (the spurious on-axis roots, nonconstant) by the geometric
   factors it shares (exact gcds), into W->sp: the sources x = -+a, the
   circles (x +- a)^2 = R^2 (both at once when they meet on the axis), and
   the rest (the factor N3). */
static void prep_split_spurious(prep_struct *W, const foilx_params_t p, const fmpz_poly_t gz)
{
    static const char *names[5] = {
        "on both contact circles: the cleared denominator vanishes (exact)",
        "on the left contact circle: the cleared denominator vanishes (exact)",
        "on the right contact circle: the cleared denominator vanishes (exact)",
        "at the left source (-a, 0): the cleared denominator vanishes (exact)",
        "at the right source (a, 0): the cleared denominator vanishes (exact)" };
    fmpz_poly_t geo[5], sq, t, u;
    fmpz_poly_init(sq); fmpz_poly_init(t); fmpz_poly_init(u);
    for (int k = 0; k < 5; k++)
        fmpz_poly_init(geo[k]);
    geometric_poly(geo[1], p, 1, 1);
    geometric_poly(geo[2], p, -1, 1);
    fmpz_poly_gcd(geo[0], geo[1], geo[2]);
    geometric_poly(geo[3], p, 1, 0);
    geometric_poly(geo[4], p, -1, 0);
    /* squarefree part of gz */
    fmpz_poly_derivative(t, gz);
    fmpz_poly_gcd(t, gz, t);
    fmpz_poly_divides(sq, gz, t);
    W->sp = flint_malloc(6 * sizeof(spurious_piece));
    for (int k = 0; k < 6; k++)
    {
        if (k < 5)
        {
            if (fmpz_poly_degree(geo[k]) < 1)
                continue;
            fmpz_poly_gcd(u, sq, geo[k]);
            if (fmpz_poly_degree(u) < 1)
                continue;
            fmpz_poly_divides(sq, sq, u);
        }
        else
        {
            if (fmpz_poly_degree(sq) < 1)
                continue;
            fmpz_poly_set(u, sq);
        }
        fmpz_poly_init(W->sp[W->nsp].f);
        fmpz_poly_set(W->sp[W->nsp].f, u);
        snprintf(W->sp[W->nsp].reason, sizeof W->sp[W->nsp].reason, "%s",
                 k < 5 ? names[k] : "where the factor N3 of the cleared denominator vanishes (exact)");
        W->nsp++;
    }
    for (int k = 0; k < 5; k++)
        fmpz_poly_clear(geo[k]);
    fmpz_poly_clear(sq); fmpz_poly_clear(t); fmpz_poly_clear(u);
}

/* Spurious on-axis roots: px(x,0) = 0 where den_x(x,0) = 0, those of L
   (Lz) removed, split by prep_split_spurious. */
static void prep_spurious_pieces(prep_struct *W, const foilx_params_t p, const fmpz_poly_t Lz)
{
    const fmpq_mpoly_ctx_struct *ctx = W->S->ctx;
    fmpq_poly_t q, nx0, dx0;
    fmpz_poly_t t, gz;
    fmpq_mpoly_t e;
    fmpq_t zero;
    fmpq_poly_init(q); fmpq_poly_init(nx0); fmpq_poly_init(dx0);
    fmpz_poly_init(t); fmpz_poly_init(gz);
    fmpq_init(zero);

    fmpq_mpoly_init(e, ctx);
    fmpq_mpoly_evaluate_one_fmpq(e, W->S->ux->num, POLY_VAR_Y, zero, ctx);
    poly_system_get_fmpq_poly_x(nx0, e, W->S);
    fmpq_mpoly_evaluate_one_fmpq(e, W->S->ux->den, POLY_VAR_Y, zero, ctx);
    poly_system_get_fmpq_poly_x(dx0, e, W->S);
    fmpq_mpoly_clear(e, ctx);
    fmpq_poly_gcd(q, nx0, dx0);
    fmpz_poly_from_fmpq_poly(gz, q);
    /* roots already of L are reported from there: remove them */
    for (;;)
    {
        fmpz_poly_gcd(t, gz, Lz);
        if (fmpz_poly_degree(t) < 1)
            break;
        fmpz_poly_divides(gz, gz, t);
    }
    if (fmpz_poly_degree(gz) >= 1)
        prep_split_spurious(W, p, gz);

    fmpq_poly_clear(q); fmpq_poly_clear(nx0); fmpq_poly_clear(dx0);
    fmpz_poly_clear(t); fmpz_poly_clear(gz);
    fmpq_clear(zero);
}

/* Off the axis: the squarefree factors of Res_Y(P, G) (W->rx, in x) and of
   Res_x(P, G) with the factor Y removed (W->ry, in Y). Returns 1, or 0 with
   W->undecided set when a resultant vanishes identically. */
static int prep_resultants(prep_struct *W)
{
    fmpz_mpoly_ctx_t z;
    fmpz_mpoly_t Pz, Gz, r;
    fmpz_poly_t rp;
    int ok = 1;
    fmpz_mpoly_ctx_init(z, 2, ORD_LEX);
    fmpz_mpoly_init(Pz, z); fmpz_mpoly_init(Gz, z); fmpz_mpoly_init(r, z);
    fmpz_poly_init(rp);
    poly_bivar_get_fmpz_mpoly(Pz, W->P, z);
    poly_bivar_get_fmpz_mpoly(Gz, W->G, z);
    /* P and G have a nonconstant common factor iff one of the two
       resultants vanishes identically (a factor of positive degree in Y
       kills Res_Y, one free of Y has positive degree in x and kills Res_x) */
    if (!fmpz_mpoly_resultant(r, Pz, Gz, 1, z) || fmpz_mpoly_is_zero(r, z)
        || !fmpz_mpoly_get_fmpz_poly(rp, r, 0, z))
    {
        snprintf(W->undecided, sizeof W->undecided, "the cleared numerators of dU/dx and dU/dy share a "
                 "factor (Res_Y vanishes identically; the solution set contains a curve): not handled");
        ok = 0;
    }
    else
        W->nrx = sqfree_parts(&W->rx, rp);
    if (ok && (!fmpz_mpoly_resultant(r, Pz, Gz, 0, z) || fmpz_mpoly_is_zero(r, z)
               || !fmpz_mpoly_get_fmpz_poly(rp, r, 1, z)))
    {
        snprintf(W->undecided, sizeof W->undecided, "the cleared numerators of dU/dx and dU/dy share a "
                 "factor (Res_x vanishes identically; the solution set contains a curve): not handled");
        ok = 0;
    }
    else if (ok)
    {
        /* Y = 0 is not off the axis: remove the factor Y exactly */
        while (fmpz_poly_length(rp) > 0 && fmpz_is_zero(rp->coeffs + 0))
            fmpz_poly_shift_right(rp, rp, 1);
        W->nry = sqfree_parts(&W->ry, rp);
    }
    fmpz_mpoly_clear(Pz, z); fmpz_mpoly_clear(Gz, z); fmpz_mpoly_clear(r, z);
    fmpz_mpoly_ctx_clear(z);
    fmpz_poly_clear(rp);
    return ok;
}

/* Exact roots of the cleared system on the contact circles, Y = R^2 - (x +- a)^2:
   W->T[c] and the x of those off the axis, W->hcirc[c] (squarefree). Returns
   1, or 0 with W->undecided set when the system vanishes on a whole circle. */
static int prep_circle_roots(prep_struct *W, const foilx_params_t p)
{
    for (int c = 0; c < 2; c++)
    {
        fmpq_poly_t pc, gc, h, tc;
        fmpq_t R2;
        int ok = 1;
        fmpq_poly_init(pc); fmpq_poly_init(gc); fmpq_poly_init(h); fmpq_poly_init(tc);
        fmpq_init(R2);
        fmpq_mul(R2, p->R, p->R);
        fmpq_poly_set_coeff_fmpq(tc, 0, p->a);    /* x + a (left), x - a (right) */
        if (c == 1)
            fmpq_poly_neg(tc, tc);
        fmpq_poly_set_coeff_si(tc, 1, 1);
        fmpq_poly_mul(tc, tc, tc);
        fmpq_poly_neg(tc, tc);
        fmpq_poly_zero(h);
        fmpq_poly_set_coeff_fmpq(h, 0, R2);
        fmpq_poly_add(W->T[c], tc, h);       /* T_c = R^2 - (x -+ a)^2 */
        poly_bivar_compose_fmpq_poly(pc, W->P, W->T[c]);
        poly_bivar_compose_fmpq_poly(gc, W->G, W->T[c]);
        fmpq_poly_gcd(h, pc, gc);
        if (fmpq_poly_is_zero(h))
        {
            snprintf(W->undecided, sizeof W->undecided,
                     "the cleared system vanishes on a whole contact circle: not handled");
            ok = 0;
        }
        else
        {
            /* drop the on-axis points of the circle (Y = 0), then keep the squarefree part */
            fmpq_poly_t g2;
            fmpq_poly_init(g2);
            for (;;)
            {
                fmpq_poly_gcd(g2, h, W->T[c]);
                if (fmpq_poly_degree(g2) < 1)
                    break;
                fmpq_poly_div(h, h, g2);
            }
            fmpq_poly_derivative(g2, h);
            fmpq_poly_gcd(g2, h, g2);
            if (fmpq_poly_degree(g2) >= 1)
                fmpq_poly_div(h, h, g2);
            fmpz_poly_from_fmpq_poly(W->hcirc[c], h);
            fmpq_poly_clear(g2);
        }
        fmpq_poly_clear(pc); fmpq_poly_clear(gc); fmpq_poly_clear(h); fmpq_poly_clear(tc);
        fmpq_clear(R2);
        if (!ok)
            return 0;
    }
    return 1;
}

/* Everything exact: returns 1, or 0 with W->undecided set. */
static int prep_init(prep_struct *W, const foilx_params_t p)
{
    fmpz_poly_t Lz;

    prep_system(W, p);

    /* ---- on the axis ---- */
    fmpz_poly_init(Lz);
    prep_line_pieces(W, Lz);
    prep_spurious_pieces(W, p, Lz);
    fmpz_poly_clear(Lz);

    /* ---- off the axis ---- */
    if (W->G->len == 0 || W->P->len == 0)
    {
        snprintf(W->undecided, sizeof W->undecided,
                 "a cleared numerator is identically zero (dU/dx or dU/dy vanishes identically)");
        return 0;
    }
    if (W->G->len == 1 && fmpz_poly_degree(W->G->c + 0) == 0)
    {
        W->offaxis_none = 1;   /* G is a nonzero constant */
        return 1;
    }
    return prep_resultants(W) && prep_circle_roots(W, p);
}

/* ------------------------------------------------------------------ */
/* one attempt at a fixed precision                                     */

/* d = (x + s a)^2 + Y - R^2 */
static void disc_value(arb_t d, const arb_t x, const arb_t Y, const prep_struct *W, int s, slong prec)
{
    arb_t t;
    arb_init(t);
    if (s > 0)
        arb_add(t, x, W->a, prec);
    else
        arb_sub(t, x, W->a, prec);
    arb_mul(d, t, t, prec);
    arb_add(d, d, Y, prec);
    arb_mul(t, W->R, W->R, prec);
    arb_sub(d, d, t, prec);
    arb_clear(t);
}

/* 1 outside both discs, -1 inside the left, -2 inside the right, -3 inside
   both, 0 undecided */
static int locate(const arb_t x, const arb_t Y, const prep_struct *W, slong prec)
{
    arb_t d1, d2;
    int r;
    arb_init(d1); arb_init(d2);
    disc_value(d1, x, Y, W, 1, prec);
    disc_value(d2, x, Y, W, -1, prec);
    if (arb_is_positive(d1) && arb_is_positive(d2))
        r = 1;
    else if (arb_is_negative(d1) && arb_is_negative(d2))
        r = -3;
    else if (arb_is_negative(d1))
        r = -1;
    else if (arb_is_negative(d2))
        r = -2;
    else
        r = 0;
    arb_clear(d1); arb_clear(d2);
    return r;
}

static const char *inside_reason(int loc)
{
    return loc == -1 ? "inside the left contact disc"
         : loc == -2 ? "inside the right contact disc" : "inside both contact discs";
}

/* sets b to the ball m +- r */
static void ball_around(arb_t b, const arb_t m, const mag_t r)
{
    arb_set(b, m);
    mag_add(arb_radref(b), arb_radref(b), r);
}

/* Krawczyk on grad U near (x, y): boxes tried from a little above the given
   radius; on success (bx, by) is the box proven to hold exactly one zero. */
static int verify_gradU(arb_t bx, arb_t by, PG_data *pg, const prep_struct *W, const arb_t x,
                        const arb_t y, slong prec)
{
    arb_t kx, ky;
    mag_t r, s;
    int ok = 0;
    arb_init(kx); arb_init(ky); mag_init(r); mag_init(s);
    /* start from the larger radius, at least 2^(-prec/2) relative to the size of the point */
    mag_max(r, arb_radref(x), arb_radref(y));
    arb_get_mag(s, x);
    mag_max(s, s, arb_radref(y));
    {
        mag_t t;
        mag_init(t);
        arb_get_mag(t, y);
        mag_max(s, s, t);
        mag_one(t);
        mag_max(s, s, t);
        mag_mul_2exp_si(s, s, -prec / 2);
        mag_max(r, r, s);
        mag_clear(t);
    }
    for (int k = 0; k < 6 && !ok; k++)
    {
        arb_get_mid_arb(bx, x);
        arb_get_mid_arb(by, y);
        ball_around(bx, bx, r);
        ball_around(by, by, r);
        mag_add(arb_radref(bx), arb_radref(bx), arb_radref(x));
        mag_add(arb_radref(by), arb_radref(by), arb_radref(y));
        arb_sqr(kx, by, prec);
        if (locate(bx, kx, W, prec) == 1   /* inside the domain: zeros of F = zeros of grad U */
            && poly_krawczyk_step(kx, ky, numer_fn, pg, bx, by, prec) == POLY_KRAWCZYK_UNIQUE)
            ok = 1;
        else
            mag_mul_2exp_si(r, r, 4);
    }
    arb_clear(kx); arb_clear(ky); mag_clear(r); mag_clear(s);
    return ok;
}

static void describe_point(char *buf, size_t n, const char *what, const arb_t x, const arb_t y)
{
    snprintf(buf, n, "%s near (x, y) = (%.10g, %.10g)", what,
             arf_get_d(arb_midref(x), ARF_RND_NEAR), arf_get_d(arb_midref(y), ARF_RND_NEAR));
}

/* On the axis: the real roots of each piece of L, located; a physical one is
   an equilibrium, verified by Krawczyk unless exactly degenerate. Returns 1,
   or 0 with reason set. */
static int attempt_axis(lists *Ls, const prep_struct *W, PG_data *pg, slong prec, slong rootprec,
                        char *reason, size_t rlen)
{
    arb_t zero, bx, by;
    int ok = 1;
    arb_init(zero); arb_init(bx); arb_init(by);
    for (slong i = 0; i < W->nlp && ok; i++)
    {
        rootlist rl;
        rootlist_init(&rl);
        real_roots(&rl, W->lp[i].f, 1, 0, rootprec);
        for (slong j = 0; j < rl.n && ok; j++)
        {
            int loc = locate(rl.x + j, zero, W, prec);
            if (loc == 0)
            {
                describe_point(reason, rlen, "could not decide whether the on-axis root lies outside the contact discs",
                               rl.x + j, zero);
                ok = 0;
            }
            else if (loc < 0)
                push_ex(Ls, rl.x + j, zero, inside_reason(loc));
            else
            {
                eq_info inf = { 0, i, j };
                int degenerate = W->lp[i].mult > 1 || W->lp[i].yy_zero;
                if (degenerate)
                {
                    inf.kind = (W->lp[i].mult > 1 ? 1 : 0) + (W->lp[i].yy_zero ? 2 : 0);
                    poly_equilibrium_struct *e = push_eq(Ls, &inf);
                    arb_set(e->x, rl.x + j);
                    arb_zero(e->y);
                    e->on_axis = 1;
                }
                else if (verify_gradU(bx, by, pg, W, rl.x + j, zero, prec))
                {
                    poly_equilibrium_struct *e = push_eq(Ls, &inf);
                    arb_set(e->x, bx);
                    arb_set(e->y, by);
                    e->on_axis = 1;
                }
                else
                {
                    describe_point(reason, rlen, "Krawczyk could not verify the on-axis equilibrium",
                                   rl.x + j, zero);
                    ok = 0;
                }
            }
        }
        rootlist_clear(&rl);
    }
    arb_clear(zero); arb_clear(bx); arb_clear(by);
    return ok;
}

/* spurious on-axis roots (a cleared denominator vanishes): all excluded */
static void attempt_spurious(lists *Ls, const prep_struct *W, slong rootprec)
{
    arb_t zero;
    arb_init(zero);
    for (slong i = 0; i < W->nsp; i++)
    {
        rootlist rl;
        rootlist_init(&rl);
        real_roots(&rl, W->sp[i].f, 1, 0, rootprec);
        for (slong j = 0; j < rl.n; j++)
            push_ex(Ls, rl.x + j, zero, W->sp[i].reason);
        rootlist_clear(&rl);
    }
    arb_clear(zero);
}

/* Off the axis, the grid: xr, the real roots of the resultant in x; yr, the
   positive real roots of the one in Y; each sorted and disjoint. Returns 1,
   or 0 with reason set. */
static int attempt_grid_setup(rootlist *xr, rootlist *yr, const prep_struct *W, slong prec,
                              slong rootprec, char *reason, size_t rlen)
{
    if (!real_roots(xr, W->rx, W->nrx, 1, rootprec) || !real_roots(yr, W->ry, W->nry, 1, rootprec))
    {
        snprintf(reason, rlen, "the real roots of the resultants are not separated at %ld bits", prec);
        return 0;
    }
    /* keep the positive Y roots (0 is not a root: removed exactly); the list
       stays sorted and disjoint */
    slong k = 0;
    for (slong j = 0; j < yr->n; j++)
    {
        if (arb_is_positive(yr->x + j))
            arb_swap(yr->x + k++, yr->x + j);
        else if (!arb_is_negative(yr->x + j))
        {
            snprintf(reason, rlen, "the sign of a root Y = y^2 of the x-resultant is not decided at %ld bits", prec);
            return 0;
        }
    }
    yr->n = k;   /* the allocation (yr->alloc) is unchanged */
    return 1;
}

/* Exact on-circle roots: locates each in exactly one cell of the grid
   (xr, yr), marking oncirc[i * yr->n + j] (bit 1: left, bit 2: right).
   Returns 1, or 0 with reason set. */
static int attempt_match_circle_roots(int *oncirc, const rootlist *xr, const rootlist *yr,
                                      const prep_struct *W, slong prec, slong rootprec,
                                      char *reason, size_t rlen)
{
    rootlist cr[2];
    arb_t Y0;
    int ok = 1;
    arb_init(Y0);
    rootlist_init(cr + 0); rootlist_init(cr + 1);
    for (int c = 0; c < 2 && ok; c++)
    {
        real_roots(cr + c, W->hcirc[c], 1, 0, rootprec);
        for (slong k = 0; k < cr[c].n && ok; k++)
        {
            /* Y0 = T_c(x0) */
            {
                fmpz_poly_t Tn;
                fmpz_t den;
                fmpz_poly_init(Tn); fmpz_init(den);
                fmpq_poly_get_numerator(Tn, W->T[c]);
                fmpz_set(den, fmpq_poly_denref(W->T[c]));
                arb_fmpz_poly_evaluate_arb(Y0, Tn, cr[c].x + k, prec);
                arb_div_fmpz(Y0, Y0, den, prec);
                fmpz_poly_clear(Tn); fmpz_clear(den);
            }
            if (arb_is_negative(Y0))
                continue;   /* not a real point of the plane */
            if (!arb_is_positive(Y0))
            {
                snprintf(reason, rlen, "the sign of y^2 at an exact on-circle root is not decided at %ld bits", prec);
                ok = 0;
                break;
            }
            slong hit = -1, nhit = 0;
            for (slong i = 0; i < xr->n; i++)
                if (arb_overlaps(xr->x + i, cr[c].x + k))
                    for (slong j = 0; j < yr->n; j++)
                        if (arb_overlaps(yr->x + j, Y0))
                        {
                            hit = i * yr->n + j;
                            nhit++;
                        }
            if (nhit != 1)
            {
                snprintf(reason, rlen, "an exact on-circle root could not be matched to one cell at %ld bits", prec);
                ok = 0;
                break;
            }
            oncirc[hit] |= 1 << c;
        }
    }
    rootlist_clear(cr + 0); rootlist_clear(cr + 1);
    arb_clear(Y0);
    return ok;
}

/* Krawczyk on the cell (i, j) of the grid (given a positive radius: exact
   roots come as points), then on enlarged boxes; a box that is not inside the
   cell must meet no other cell, so that a solution found in it is the cell's
   candidate. Returns the status of the last step; (bx, by) = K when UNIQUE. */
static int attempt_cell_krawczyk(arb_t bx, arb_t by, PG_data *pg, const rootlist *xr,
                                 const rootlist *yr, slong i, slong j, slong prec, slong rootprec)
{
    arb_srcptr X = xr->x + i, Yc = yr->x + j;
    int st = POLY_KRAWCZYK_UNKNOWN;
    arb_t ex, ey;
    mag_t ux, uy;
    arb_init(ex); arb_init(ey); mag_init(ux); mag_init(uy);
    arb_get_mag(ux, X);
    arb_get_mag(uy, Yc);
    {
        mag_t one;
        mag_init(one);
        mag_one(one);
        arb_get_mag(uy, Yc);
        mag_max(ux, ux, one);
        mag_max(uy, uy, one);
        mag_clear(one);
    }
    mag_mul_2exp_si(ux, ux, -rootprec);
    mag_mul_2exp_si(uy, uy, -rootprec);
    for (int k = 0; k < 5 && st != POLY_KRAWCZYK_UNIQUE; k++)
    {
        arb_set(ex, X);
        arb_set(ey, Yc);
        mag_max(arb_radref(ex), arb_radref(ex), ux);
        mag_max(arb_radref(ey), arb_radref(ey), uy);
        mag_mul_2exp_si(arb_radref(ex), arb_radref(ex), 4 * k);
        mag_mul_2exp_si(arb_radref(ey), arb_radref(ey), 4 * k);
        if (!arb_contains(X, ex) || !arb_contains(Yc, ey))
        {
            /* a solution found in the enlarged box must be a grid
               candidate: Y > 0 there, and no other cell met */
            int alone = arb_is_positive(ey);
            for (slong i2 = 0; i2 < xr->n; i2++)
                alone &= i2 == i || !arb_overlaps(ex, xr->x + i2);
            for (slong j2 = 0; j2 < yr->n; j2++)
                alone &= j2 == j || !arb_overlaps(ey, yr->x + j2);
            if (!alone)
                break;
        }
        st = poly_krawczyk_step(bx, by, PG_fn, pg, ex, ey, prec);
        if (st == POLY_KRAWCZYK_NONE)
            break;   /* no solution in a box containing the cell */
    }
    arb_clear(ex); arb_clear(ey); mag_clear(ux); mag_clear(uy);
    return st;
}

/* A solution (x*, Y*) proven unique in (bx, by): located (tightening the box
   if needed); inside a disc, the pair (x*, +-sqrt(Y*)) is excluded, outside it
   is verified on grad U and pushed with its mirror. t and u are the caller's
   scratch balls. Returns 1, or 0 with reason set. */
static int attempt_cell_solution(lists *Ls, const prep_struct *W, PG_data *pg, arb_t bx, arb_t by,
                                 arb_t t, arb_t u, slong prec, char *reason, size_t rlen)
{
    int ok = 1;
    int loc = locate(bx, by, W, prec);
    for (int k = 0; k < 8 && loc == 0; k++)
    {
        poly_krawczyk_step(t, u, PG_fn, pg, bx, by, prec);
        arb_intersection(bx, bx, t, prec);
        arb_intersection(by, by, u, prec);
        loc = locate(bx, by, W, prec);
    }
    arb_sqrtpos(u, by, prec);
    if (loc == 0)
    {
        describe_point(reason, rlen, "could not decide whether an off-axis solution lies outside the contact discs",
                       bx, u);
        return 0;
    }
    if (loc < 0)
    {
        push_ex(Ls, bx, u, inside_reason(loc));
        arb_neg(t, u);
        push_ex(Ls, bx, t, inside_reason(loc));
        return 1;
    }
    /* a physical pair (x*, +-sqrt(Y*)): verify on grad U */
    arb_t gx, gy;
    arb_init(gx); arb_init(gy);
    if (!verify_gradU(gx, gy, pg, W, bx, u, prec))
    {
        describe_point(reason, rlen, "Krawczyk could not verify an off-axis equilibrium", bx, u);
        ok = 0;
    }
    else
    {
        eq_info inf = { 0, -1, -1 };
        poly_equilibrium_struct *e = push_eq(Ls, &inf);
        arb_set(e->x, gx);
        arb_set(e->y, gy);
        e = push_eq(Ls, &inf);   /* U is even in y: the mirror box */
        arb_set(e->x, gx);
        arb_neg(e->y, gy);
    }
    arb_clear(gx); arb_clear(gy);
    return ok;
}

/* Decides the cell (i, j) of the grid (oncirc: its mark from
   attempt_match_circle_roots): on a circle, by exclusion, or by Krawczyk
   and then located and verified. Returns 1, or 0 with reason set. */
static int attempt_decide_cell(lists *Ls, const prep_struct *W, PG_data *pg, const rootlist *xr,
                               const rootlist *yr, slong i, slong j, int oncirc, slong prec,
                               slong rootprec, char *reason, size_t rlen)
{
    arb_srcptr X = xr->x + i, Yc = yr->x + j;
    arb_t t, u, bx, by;
    int ok = 1, st;
    arb_init(t); arb_init(u); arb_init(bx); arb_init(by);
    arb_sqrtpos(u, Yc, prec);
    if (oncirc)
    {
        const char *why = oncirc == 3 ? "on both contact circles (exact)"
                        : oncirc == 1 ? "on the left contact circle (exact)"
                                      : "on the right contact circle (exact)";
        push_ex(Ls, X, u, why);
        arb_neg(t, u);
        push_ex(Ls, X, t, why);
        goto out;
    }
    /* cheap exclusion */
    poly_bivar_evaluate_arb(t, NULL, NULL, W->P, X, Yc, prec);
    if (!arb_contains_zero(t))
        goto out;
    poly_bivar_evaluate_arb(t, NULL, NULL, W->G, X, Yc, prec);
    if (!arb_contains_zero(t))
        goto out;
    st = attempt_cell_krawczyk(bx, by, pg, xr, yr, i, j, prec, rootprec);
    if (st == POLY_KRAWCZYK_NONE)
        goto out;
    if (st != POLY_KRAWCZYK_UNIQUE)
    {
        describe_point(reason, rlen, "a cell of the resultant grid is undecided (possibly a multiple solution)",
                       X, u);
        ok = 0;
        goto out;
    }
    /* a solution (x*, Y*) in (bx, by): where is it? */
    ok = attempt_cell_solution(Ls, W, pg, bx, by, t, u, prec, reason, rlen);
out:
    arb_clear(t); arb_clear(u); arb_clear(bx); arb_clear(by);
    return ok;
}

/* Returns 1 when every candidate was decided at this precision. */
static int attempt(lists *Ls, prep_struct *W, gradU_data *gd, const foilx_params_t p, slong prec,
                   char *reason, size_t rlen)
{
    rootlist xr, yr;
    int ok;
    slong rootprec = FLINT_MAX(32, prec / 2);
    rootlist_init(&xr); rootlist_init(&yr);
    PG_data pg = { W->P, W->G };
    lists_reset(Ls);
    arb_set_fmpq(W->a, p->a, prec);
    arb_set_fmpq(W->R, p->R, prec);
    gradU_data_prec(gd, prec);

    /* ---- on the axis: roots of L, then the spurious roots ---- */
    ok = attempt_axis(Ls, W, &pg, prec, rootprec, reason, rlen);
    if (ok)
        attempt_spurious(Ls, W, rootprec);

    /* ---- off the axis: the grid, its exact on-circle roots, each cell ---- */
    if (ok && !W->offaxis_none)
        ok = attempt_grid_setup(&xr, &yr, W, prec, rootprec, reason, rlen);
    if (ok && !W->offaxis_none)
    {
        slong ncell = xr.n * yr.n;
        int *oncirc = flint_calloc(FLINT_MAX(ncell, 1), sizeof(int));
        ok = attempt_match_circle_roots(oncirc, &xr, &yr, W, prec, rootprec, reason, rlen);
        for (slong i = 0; i < xr.n && ok; i++)
            for (slong j = 0; j < yr.n && ok; j++)
                ok = attempt_decide_cell(Ls, W, &pg, &xr, &yr, i, j, oncirc[i * yr.n + j], prec,
                                         rootprec, reason, rlen);
        flint_free(oncirc);
    }
    rootlist_clear(&xr);
    rootlist_clear(&yr);
    return ok;
}

/* ------------------------------------------------------------------ */
/* refinement and classification                                        */

static int cmp_ball(const arb_t a, const arb_t b)
{
    return arf_cmp(arb_midref(a), arb_midref(b));
}

/* sort key: x, then y (midpoints) */
static int cmp_eq(const void *A, const void *B)
{
    const poly_equilibrium_struct *a = A, *b = B;
    int c = arb_overlaps(a->x, b->x) ? 0 : cmp_ball(a->x, b->x);
    return c ? c : cmp_ball(a->y, b->y);
}

static int cmp_ex(const void *A, const void *B)
{
    const poly_excluded_struct *a = A, *b = B;
    int c = arb_overlaps(a->x, b->x) ? 0 : cmp_ball(a->x, b->x);
    return c ? c : cmp_ball(a->y, b->y);
}

/* sort eq together with its info */
static void sort_eq(lists *Ls)
{
    poly_equilibria_struct *r = Ls->res;
    for (slong i = 1; i < r->n; i++)
        for (slong j = i; j > 0 && cmp_eq(r->eq + j - 1, r->eq + j) > 0; j--)
        {
            poly_equilibrium_struct t = r->eq[j - 1];
            r->eq[j - 1] = r->eq[j];
            r->eq[j] = t;
            eq_info u = Ls->info[j - 1];
            Ls->info[j - 1] = Ls->info[j];
            Ls->info[j] = u;
        }
    qsort(r->excluded, r->nexcluded, sizeof(poly_excluded_struct), cmp_ex);
}

/* Refines the box of e (found at prec) to bits; on the axis y = 0 exactly,
   and for q1 = q2 x = 0 exactly when proven. Returns 0 when the box could
   not reach bits (it is still valid). */
static int solve_refine_box(poly_equilibrium_struct *e, const eq_info *inf, const prep_struct *W,
                            PG_data *pg, const foilx_params_t p, const poly_equilibria_opts_t opts,
                            slong prec, slong bits, const arb_t scale)
{
    int ok;
    if (inf->kind != 0)
    {
        /* exactly degenerate on-axis point: the root of its piece of L, to the digits */
        rootlist rl;
        rootlist_init(&rl);
        real_roots(&rl, W->lp[inf->piece].f, 1, 0, bits + 16);
        arb_set(e->x, rl.x + inf->root);
        arb_zero(e->y);
        rootlist_clear(&rl);
        ok = 1;
    }
    else
    {
        ok = poly_krawczyk_refine(e->x, e->y, numer_fn, pg, bits, scale, FLINT_MAX(prec, bits + 32),
                                  FLINT_MAX(opts->prec_max, 2 * prec));
        if (e->on_axis)
            arb_zero(e->y);   /* the unique zero in the box is the on-axis one */
        /* q1 = q2: U is even in x too. If Krawczyk proves a single zero in
           the box made symmetric in x, that zero is its own mirror: x = 0 */
        if (fmpq_equal(p->q1, p->q2) && arb_contains_zero(e->x))
        {
            arb_t sx, sy, kx, ky;
            arb_init(sx); arb_init(sy); arb_init(kx); arb_init(ky);
            arb_zero(sx);
            arb_get_mag(arb_radref(sx), e->x);
            arb_set(sy, e->y);
            if (e->on_axis)
                mag_set(arb_radref(sy), arb_radref(sx));
            if (poly_krawczyk_step(kx, ky, numer_fn, pg, sx, sy, FLINT_MAX(prec, bits + 32))
                == POLY_KRAWCZYK_UNIQUE)
                arb_zero(e->x);
            arb_clear(sx); arb_clear(sy); arb_clear(kx); arb_clear(ky);
        }
    }
    return ok;
}

/* Classifies e, refining its box further (Krawczyk-verified points only)
   and raising the precision up to the budget until the signs are proven.
   Returns 1 when the type is decided. */
static int solve_classify_box(poly_equilibrium_struct *e, const eq_info *inf, gradU_data *gd,
                              PG_data *pg, const poly_equilibria_opts_t opts, slong prec,
                              slong bits, const arb_t scale)
{
    int decided = 0;
    for (slong cp = FLINT_MAX(prec, bits + 32); cp <= FLINT_MAX(opts->prec_max, bits + 32); cp *= 2)
    {
        gradU_data_prec(gd, cp);
        decided = poly_equilibrium_classify(e, inf->kind, gd->M, cp);
        if (decided || inf->kind != 0)
            break;
        /* a tighter box for the Hessian's signs */
        poly_krawczyk_refine(e->x, e->y, numer_fn, pg, 2 * cp, scale, 2 * cp, 4 * cp);
        if (e->on_axis)
            arb_zero(e->y);
    }
    return decided;
}

/* refine each box to the requested digits, then classify; the first failure
   makes the status undecided, with its reason */
static void solve_refine_classify(lists *Ls, const prep_struct *W, gradU_data *gd,
                                  const foilx_params_t p, const poly_equilibria_opts_t opts,
                                  slong prec, slong bits)
{
    poly_equilibria_struct *res = Ls->res;
    PG_data pg = { W->P, W->G };
    arb_t scale;
    arb_init(scale);
    arb_set_fmpq(scale, p->R, prec);
    for (slong i = 0; i < res->n; i++)
    {
        poly_equilibrium_struct *e = res->eq + i;
        eq_info *inf = Ls->info + i;
        int ok = solve_refine_box(e, inf, W, &pg, p, opts, prec, bits, scale);
        if (!ok && res->status == POLY_CERTIFIED)
        {
            res->status = POLY_UNDECIDED;
            describe_point(res->reason, sizeof res->reason,
                           "an equilibrium box could not be refined to the requested digits", e->x, e->y);
        }
        int decided = solve_classify_box(e, inf, gd, &pg, opts, prec, bits, scale);
        if (!decided && res->status == POLY_CERTIFIED)
        {
            res->status = POLY_UNDECIDED;
            describe_point(res->reason, sizeof res->reason,
                           "the sign of det Hess U could not be proven (type undecided)", e->x, e->y);
        }
    }
    arb_clear(scale);
}

/* distinct zeros must have disjoint boxes (each holds exactly one) */
static void solve_check_disjoint(poly_equilibria_struct *res)
{
    for (slong i = 0; i < res->n; i++)
        for (slong j = i + 1; j < res->n; j++)
            if (arb_overlaps(res->eq[i].x, res->eq[j].x) && arb_overlaps(res->eq[i].y, res->eq[j].y))
            {
                res->status = POLY_UNDECIDED;
                res->count_certified = 0;
                describe_point(res->reason, sizeof res->reason, "two equilibrium boxes overlap",
                               res->eq[i].x, res->eq[i].y);
            }
}

int poly_equilibria_solve(poly_equilibria_t res, const foilx_params_t p,
                          const poly_equilibria_opts_t opts)
{
    prep_struct W;
    gradU_data gd;
    lists Ls;
    slong prec, bits;
    char reason[256] = "";
    int done = 0;

    poly_equilibria_clear(res);
    Ls.res = res;
    Ls.info = NULL;
    Ls.alloc_eq = Ls.alloc_ex = 0;
    gradU_data_init(&gd, p);
    bits = (slong) (opts->digits * 3.3219280948873623) + 4;

    if (!prep_init(&W, p))
    {
        res->status = POLY_UNDECIDED;
        snprintf(res->reason, sizeof res->reason, "%s", W.undecided);
        prep_clear(&W);
        gradU_data_clear(&gd);
        return res->status;
    }
    for (prec = 64; prec <= opts->prec_max; prec *= 2)
        if (attempt(&Ls, &W, &gd, p, prec, reason, sizeof reason))
        {
            done = 1;
            break;
        }
    if (!done)
    {
        res->status = POLY_UNDECIDED;
        res->count_certified = 0;
        snprintf(res->reason, sizeof res->reason, "%.200s (precision budget %ld bits exhausted)",
                 reason, opts->prec_max);
    }
    else
    {
        res->prec = prec;
        res->status = POLY_CERTIFIED;
        res->count_certified = 1;
        solve_refine_classify(&Ls, &W, &gd, p, opts, prec, bits);
        sort_eq(&Ls);
        solve_check_disjoint(res);
    }
    flint_free(Ls.info);
    prep_clear(&W);
    gradU_data_clear(&gd);
    return res->status;
}
