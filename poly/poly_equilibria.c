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
   doubled precision until decided or opts->prec_max is exceeded.

   With the default method (AUTO) the closed forms of the strip are tried
   first (poly_equilibria_closed.c, notes/poly.md section 8), and this path
   runs only when a condition of their proof fails.

   Files (poly_equilibria_internal.h): this one holds the public API, the
   result lists and the driver poly_equilibria_solve (the precision loop,
   then refinement and classification of each box, then the disjointness
   check); the exact step is poly_equilibria_exact.c, the geometric step at
   one precision poly_equilibria_grid.c. */
#include <stdio.h>
#include <stdlib.h>
#include "poly_equilibria_internal.h"
#include "poly_krawczyk.h"
#include "poly_classify.h"
#include "poly_opts_check.h"

/* ------------------------------------------------------------------ */
/* options, init, clear, names                                          */

void poly_equilibria_opts_init(poly_equilibria_opts_t opts)
{
    opts->digits = 15;
    opts->prec_max = 4096;
    opts->method = POLY_EQUILIBRIA_METHOD_AUTO;
}

const char *poly_equilibria_method_name(int method)
{
    switch (method)
    {
        case POLY_EQUILIBRIA_METHOD_AUTO: return "auto";
        case POLY_EQUILIBRIA_METHOD_RESULTANT: return "resultant";
        case POLY_EQUILIBRIA_METHOD_CLOSED: return "closed";
        default: return NULL;
    }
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

poly_equilibrium_struct *poly_eq_push_eq(lists *L, const eq_info *inf)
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

void poly_eq_push_ex(lists *L, const arb_t x, const arb_t y, const char *reason)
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

void poly_eq_lists_reset(lists *L)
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

void poly_eq_describe_point(char *buf, size_t n, const char *what, const arb_t x, const arb_t y)
{
    snprintf(buf, n, "%s near (x, y) = (%.10g, %.10g)", what,
             arf_get_d(arb_midref(x), ARF_RND_NEAR), arf_get_d(arb_midref(y), ARF_RND_NEAR));
}

/* ------------------------------------------------------------------ */
/* the literal potential at a working precision                         */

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

void poly_eq_gradU_data_prec(gradU_data *d, slong prec)
{
    if (d->have && d->prec >= prec)
        return;
    if (d->have)
        model_arb_clear(d->M);
    model_arb_init(d->M, d->p, prec);
    d->have = 1;
    d->prec = prec;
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
        poly_eq_rootlist_init(&rl);
        poly_eq_real_roots(&rl, W->lp[inf->piece].f, 1, 0, bits + 16);
        arb_set(e->x, rl.x + inf->root);
        arb_zero(e->y);
        poly_eq_rootlist_clear(&rl);
        ok = 1;
    }
    else
    {
        ok = poly_krawczyk_refine(e->x, e->y, poly_eq_numer_fn, pg, bits, scale, FLINT_MAX(prec, bits + 32),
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
            if (poly_krawczyk_step(kx, ky, poly_eq_numer_fn, pg, sx, sy, FLINT_MAX(prec, bits + 32))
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
        poly_eq_gradU_data_prec(gd, cp);
        decided = poly_equilibrium_classify(e, inf->kind, gd->M, cp);
        if (decided || inf->kind != 0)
            break;
        /* a tighter box for the Hessian's signs */
        poly_krawczyk_refine(e->x, e->y, poly_eq_numer_fn, pg, 2 * cp, scale, 2 * cp, 4 * cp);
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
            poly_eq_describe_point(res->reason, sizeof res->reason,
                                   "an equilibrium box could not be refined to the requested digits", e->x, e->y);
        }
        int decided = solve_classify_box(e, inf, gd, &pg, opts, prec, bits, scale);
        if (!decided && res->status == POLY_CERTIFIED)
        {
            res->status = POLY_UNDECIDED;
            poly_eq_describe_point(res->reason, sizeof res->reason,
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
                poly_eq_describe_point(res->reason, sizeof res->reason, "two equilibrium boxes overlap",
                                       res->eq[i].x, res->eq[i].y);
            }
}

/* The closed path (poly_equilibria_closed.c): 1 when it certified the
   result (sorted, boxes disjoint), else 0 with why (lists reset). */
static int solve_closed(lists *Ls, const foilx_params_t p, const poly_equilibria_opts_t opts, unsigned drop,
                        char *why, size_t wlen)
{
    poly_equilibria_struct *res = Ls->res;
    if (!poly_eq_closed_attempt(Ls, p, opts, drop, why, wlen))
        return 0;
    res->status = POLY_CERTIFIED;
    res->count_certified = 1;
    sort_eq(Ls);
    solve_check_disjoint(res);
    if (res->status != POLY_CERTIFIED)
    {
        snprintf(why, wlen, "%s", res->reason);
        poly_eq_lists_reset(Ls);
        res->reason[0] = '\0';
        res->status = POLY_UNDECIDED;
        res->count_certified = 0;
        return 0;
    }
    return 1;
}

static int solve_method(poly_equilibria_t res, const foilx_params_t p, const poly_equilibria_opts_t opts,
                        unsigned drop);

int poly_equilibria_solve(poly_equilibria_t res, const foilx_params_t p,
                          const poly_equilibria_opts_t opts)
{
    return solve_method(res, p, opts, 0);
}

int poly_equilibria_solve_closed_drop(poly_equilibria_t res, const foilx_params_t p,
                                      const poly_equilibria_opts_t opts, unsigned drop)
{
    poly_equilibria_opts_t o;
    *o = *opts;
    o->method = POLY_EQUILIBRIA_METHOD_CLOSED;
    return solve_method(res, p, o, drop);
}

static int solve_method(poly_equilibria_t res, const foilx_params_t p, const poly_equilibria_opts_t opts,
                        unsigned drop)
{
    prep_struct W;
    gradU_data gd;
    lists Ls;
    slong prec, bits;
    char reason[256] = "";
    int done = 0;

    poly_equilibria_clear(res);
    if (poly_equilibria_input_check(res->reason, sizeof res->reason, p, opts) != FOILX_PARAMS_OK)
    {
        res->status = POLY_ERROR;     /* refused: res->reason says why */
        res->count_certified = 0;
        return res->status;
    }
    Ls.res = res;
    Ls.info = NULL;
    Ls.alloc_eq = Ls.alloc_ex = 0;
    bits = (slong) (opts->digits * 3.3219280948873623) + 4;
    if (opts->method != POLY_EQUILIBRIA_METHOD_RESULTANT)
    {
        char why[256] = "";
        int ok = solve_closed(&Ls, p, opts, drop, why, sizeof why);
        if (ok || opts->method == POLY_EQUILIBRIA_METHOD_CLOSED)
        {
            if (!ok)
            {
                res->status = POLY_UNDECIDED;
                res->count_certified = 0;
                snprintf(res->reason, sizeof res->reason, "the closed form does not apply: %.200s", why);
            }
            flint_free(Ls.info);
            return res->status;
        }
    }
    gradU_data_init(&gd, p);

    if (!poly_eq_prep_init(&W, p))
    {
        res->status = POLY_UNDECIDED;
        snprintf(res->reason, sizeof res->reason, "%s", W.undecided);
        poly_eq_prep_clear(&W);
        gradU_data_clear(&gd);
        return res->status;
    }
    for (prec = 64; prec <= opts->prec_max; prec *= 2)
        if (poly_eq_attempt(&Ls, &W, &gd, p, prec, reason, sizeof reason))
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
    poly_eq_prep_clear(&W);
    gradU_data_clear(&gd);
    return res->status;
}
