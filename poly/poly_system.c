/* Derivation of the critical-point system from the logarithms of (1.4):
   see poly_system.h and notes/poly.md. */
#include <pthread.h>
#include <stdlib.h>
#include <flint/fmpq.h>
#include <flint/fmpq_vec.h>
#include <flint/fmpz_vec.h>
#include "poly_system.h"
#include "poly_system_data.h"

static const char *var_names[6] = { "x", "y", "a", "q1", "q2", "R" };

const char **poly_system_var_names(void)
{
    return var_names;
}

slong poly_system_nvars(const poly_system_t S)
{
    return fmpq_mpoly_ctx_nvars(S->ctx);
}

/* The three arguments g_k of the logarithms of (1.4), as rational functions,
   from x, y and the parameters given as polynomials of the context. */
static void build_logs(poly_ratfunc_t g1, poly_ratfunc_t g2, poly_ratfunc_t g3,
                       const fmpq_mpoly_t x, const fmpq_mpoly_t y, const fmpq_mpoly_t a,
                       const fmpq_mpoly_t R, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t D1, D2, t, u, R2;
    poly_ratfunc_t f, h;
    fmpq_mpoly_init(D1, ctx); fmpq_mpoly_init(D2, ctx); fmpq_mpoly_init(t, ctx);
    fmpq_mpoly_init(u, ctx); fmpq_mpoly_init(R2, ctx);
    poly_ratfunc_init(f, ctx); poly_ratfunc_init(h, ctx);

    fmpq_mpoly_mul(R2, R, R, ctx);
    fmpq_mpoly_mul(u, y, y, ctx);
    fmpq_mpoly_add(t, x, a, ctx);               /* D1 = (x + a)^2 + y^2 */
    fmpq_mpoly_mul(D1, t, t, ctx);
    fmpq_mpoly_add(D1, D1, u, ctx);
    fmpq_mpoly_sub(t, x, a, ctx);               /* D2 = (x - a)^2 + y^2 */
    fmpq_mpoly_mul(D2, t, t, ctx);
    fmpq_mpoly_add(D2, D2, u, ctx);

    /* g1 = 1 - R^2 / D1 */
    poly_ratfunc_set_mpoly(h, R2, ctx);
    fmpq_mpoly_set(f->num, D1, ctx); fmpq_mpoly_one(f->den, ctx);
    poly_ratfunc_div(h, h, f, ctx);
    fmpq_mpoly_one(t, ctx);
    poly_ratfunc_set_mpoly(f, t, ctx);
    poly_ratfunc_sub(g1, f, h, ctx);
    /* g2 = 1 - R^2 / D2 */
    poly_ratfunc_set_mpoly(h, R2, ctx);
    fmpq_mpoly_set(f->num, D2, ctx); fmpq_mpoly_one(f->den, ctx);
    poly_ratfunc_div(h, h, f, ctx);
    poly_ratfunc_set_mpoly(f, t, ctx);
    poly_ratfunc_sub(g2, f, h, ctx);
    /* g3 = 1 + (R^4 - 2 R^2 (x^2 + y^2 - a^2)) / (D1 D2) */
    fmpq_mpoly_mul(t, x, x, ctx);
    fmpq_mpoly_add(t, t, u, ctx);
    fmpq_mpoly_mul(u, a, a, ctx);
    fmpq_mpoly_sub(t, t, u, ctx);
    fmpq_mpoly_mul(t, t, R2, ctx);
    fmpq_mpoly_scalar_mul_si(t, t, 2, ctx);
    fmpq_mpoly_mul(u, R2, R2, ctx);
    fmpq_mpoly_sub(u, u, t, ctx);
    poly_ratfunc_set_mpoly(h, u, ctx);
    fmpq_mpoly_mul(t, D1, D2, ctx);
    poly_ratfunc_set_mpoly(f, t, ctx);
    poly_ratfunc_div(h, h, f, ctx);
    fmpq_mpoly_one(t, ctx);
    poly_ratfunc_set_mpoly(f, t, ctx);
    poly_ratfunc_add(g3, f, h, ctx);

    fmpq_mpoly_clear(D1, ctx); fmpq_mpoly_clear(D2, ctx); fmpq_mpoly_clear(t, ctx);
    fmpq_mpoly_clear(u, ctx); fmpq_mpoly_clear(R2, ctx);
    poly_ratfunc_clear(f, ctx); poly_ratfunc_clear(h, ctx);
}

/* (4 pi / rho) dU/d(var) = q1^2 g1'/g1 + q2^2 g2'/g2 + q1 q2 g3'/g3. */
static void build_partial(poly_ratfunc_t r, const poly_ratfunc_t *g, const fmpq_mpoly_t *w,
                          slong var, const fmpq_mpoly_ctx_t ctx)
{
    poly_ratfunc_t t;
    poly_ratfunc_init(t, ctx);
    fmpq_mpoly_zero(r->num, ctx);
    fmpq_mpoly_one(r->den, ctx);
    for (int k = 0; k < 3; k++)
    {
        if (fmpq_mpoly_is_zero(w[k], ctx))
            continue;
        poly_ratfunc_log_derivative(t, g[k], var, ctx);
        poly_ratfunc_scalar_mul_mpoly(t, t, w[k], ctx);
        poly_ratfunc_add(r, r, t, ctx);
    }
    poly_ratfunc_clear(t, ctx);
}

static void build(poly_system_t S, const fmpq_mpoly_t a, const fmpq_mpoly_t q1,
                  const fmpq_mpoly_t q2, const fmpq_mpoly_t R)
{
    fmpq_mpoly_t x, y, w[3], cx, cy, t;
    poly_ratfunc_t g[3];
    fmpq_t zero;
    fmpq_mpoly_init(x, S->ctx); fmpq_mpoly_init(y, S->ctx);
    fmpq_mpoly_init(cx, S->ctx); fmpq_mpoly_init(cy, S->ctx); fmpq_mpoly_init(t, S->ctx);
    fmpq_init(zero);
    for (int k = 0; k < 3; k++)
    {
        fmpq_mpoly_init(w[k], S->ctx);
        poly_ratfunc_init(g[k], S->ctx);
    }
    fmpq_mpoly_gen(x, POLY_VAR_X, S->ctx);
    fmpq_mpoly_gen(y, POLY_VAR_Y, S->ctx);
    build_logs(g[0], g[1], g[2], x, y, a, R, S->ctx);
    fmpq_mpoly_mul(w[0], q1, q1, S->ctx);
    fmpq_mpoly_mul(w[1], q2, q2, S->ctx);
    fmpq_mpoly_mul(w[2], q1, q2, S->ctx);

    poly_ratfunc_init(S->ux, S->ctx);
    poly_ratfunc_init(S->uy, S->ctx);
    build_partial(S->ux, (const poly_ratfunc_t *) g, (const fmpq_mpoly_t *) w, POLY_VAR_X, S->ctx);
    build_partial(S->uy, (const poly_ratfunc_t *) g, (const fmpq_mpoly_t *) w, POLY_VAR_Y, S->ctx);

    /* common denominator: den = lcm(den_x, den_y), monic */
    fmpq_mpoly_init(S->px, S->ctx); fmpq_mpoly_init(S->py, S->ctx);
    fmpq_mpoly_init(S->den, S->ctx); fmpq_mpoly_init(S->g, S->ctx);
    fmpq_mpoly_init(S->line, S->ctx); fmpq_mpoly_init(S->line_den, S->ctx);
    fmpq_mpoly_gcd(t, S->ux->den, S->uy->den, S->ctx);
    fmpq_mpoly_divides(cx, S->uy->den, t, S->ctx);   /* den = den_x * cx = den_y * cy */
    fmpq_mpoly_divides(cy, S->ux->den, t, S->ctx);
    fmpq_mpoly_mul(S->den, S->ux->den, cx, S->ctx);
    fmpq_mpoly_mul(S->px, S->ux->num, cx, S->ctx);
    fmpq_mpoly_mul(S->py, S->uy->num, cy, S->ctx);
    if (!fmpq_mpoly_divides(S->g, S->py, y, S->ctx))
        flint_abort();  /* U is even in y, so dU/dy is odd: cannot happen */

    fmpq_mpoly_factor_init(S->den_factors, S->ctx);
    fmpq_mpoly_factor(S->den_factors, S->den, S->ctx);
    fmpq_mpoly_factor_make_monic(S->den_factors, S->ctx);   /* den is monic: constant 1 */
    fmpq_mpoly_factor_sort(S->den_factors, S->ctx);

    /* the invariant line: (4 pi / rho) dU/dx at y = 0, in lowest terms */
    {
        poly_ratfunc_t l;
        poly_ratfunc_init(l, S->ctx);
        fmpq_mpoly_evaluate_one_fmpq(l->num, S->ux->num, POLY_VAR_Y, zero, S->ctx);
        fmpq_mpoly_evaluate_one_fmpq(l->den, S->ux->den, POLY_VAR_Y, zero, S->ctx);
        poly_ratfunc_canonicalise(l, S->ctx);
        fmpq_mpoly_swap(S->line, l->num, S->ctx);
        fmpq_mpoly_swap(S->line_den, l->den, S->ctx);
        poly_ratfunc_clear(l, S->ctx);
    }

    fmpq_mpoly_clear(x, S->ctx); fmpq_mpoly_clear(y, S->ctx);
    fmpq_mpoly_clear(cx, S->ctx); fmpq_mpoly_clear(cy, S->ctx); fmpq_mpoly_clear(t, S->ctx);
    fmpq_clear(zero);
    for (int k = 0; k < 3; k++)
    {
        fmpq_mpoly_clear(w[k], S->ctx);
        poly_ratfunc_clear(g[k], S->ctx);
    }
}

/* The parameters the exact systems are derived from: (q1, q2) = s (n1, n2)
   with n1, n2 coprime integers (foilx_params_normalise_q). The gradient
   numerators are homogeneous of degree 2 in (q1, q2) and the denominators do
   not depend on them, so the system of p is that of pn with every numerator
   times s^2; in fmpq_mpoly (content times a primitive integer polynomial)
   that product only touches the content: q1 = 10^100, q2 = 5 10^100 costs
   what (1, 5) costs, and the result is the same canonical system. */
static void normalised(foilx_params_t pn, fmpq_t s2, const foilx_params_t p)
{
    fmpq_t s;
    fmpq_init(s);
    foilx_params_init(pn);
    foilx_params_set(pn, p);
    foilx_params_normalise_q(pn->q1, pn->q2, s, p);
    fmpq_mul(s2, s, s);
    fmpq_clear(s);
}

static void scale_numerators(poly_system_t S, const fmpq_t s2)
{
    if (fmpq_is_one(s2))
        return;
    fmpq_mpoly_struct *num[6] = { S->ux->num, S->uy->num, S->px, S->py, S->g, S->line };
    for (int i = 0; i < 6; i++)
        fmpq_mpoly_scalar_mul_fmpq(num[i], num[i], s2, S->ctx);
}

void poly_system_init_params(poly_system_t S, const foilx_params_t p)
{
    fmpq_mpoly_t a, q1, q2, R;
    foilx_params_t pn;
    fmpq_t s2;
    fmpq_init(s2);
    normalised(pn, s2, p);
    fmpq_mpoly_ctx_init(S->ctx, 2, ORD_LEX);
    S->symbolic = 0;
    fmpq_mpoly_init(a, S->ctx); fmpq_mpoly_init(q1, S->ctx);
    fmpq_mpoly_init(q2, S->ctx); fmpq_mpoly_init(R, S->ctx);
    fmpq_mpoly_set_fmpq(a, pn->a, S->ctx);
    fmpq_mpoly_set_fmpq(q1, pn->q1, S->ctx);
    fmpq_mpoly_set_fmpq(q2, pn->q2, S->ctx);
    fmpq_mpoly_set_fmpq(R, pn->R, S->ctx);
    build(S, a, q1, q2, R);
    scale_numerators(S, s2);
    fmpq_mpoly_clear(a, S->ctx); fmpq_mpoly_clear(q1, S->ctx);
    fmpq_mpoly_clear(q2, S->ctx); fmpq_mpoly_clear(R, S->ctx);
    foilx_params_clear(pn);
    fmpq_clear(s2);
}

void poly_system_init_symbolic(poly_system_t S)
{
    fmpq_mpoly_t a, q1, q2, R;
    fmpq_mpoly_ctx_init(S->ctx, 6, ORD_LEX);
    S->symbolic = 1;
    fmpq_mpoly_init(a, S->ctx); fmpq_mpoly_init(q1, S->ctx);
    fmpq_mpoly_init(q2, S->ctx); fmpq_mpoly_init(R, S->ctx);
    fmpq_mpoly_gen(a, POLY_VAR_A, S->ctx);
    fmpq_mpoly_gen(q1, POLY_VAR_Q1, S->ctx);
    fmpq_mpoly_gen(q2, POLY_VAR_Q2, S->ctx);
    fmpq_mpoly_gen(R, POLY_VAR_R, S->ctx);
    build(S, a, q1, q2, R);
    fmpq_mpoly_clear(a, S->ctx); fmpq_mpoly_clear(q1, S->ctx);
    fmpq_mpoly_clear(q2, S->ctx); fmpq_mpoly_clear(R, S->ctx);
}

void poly_system_clear(poly_system_t S)
{
    fmpq_mpoly_clear(S->px, S->ctx); fmpq_mpoly_clear(S->py, S->ctx);
    fmpq_mpoly_clear(S->den, S->ctx); fmpq_mpoly_clear(S->g, S->ctx);
    fmpq_mpoly_clear(S->line, S->ctx); fmpq_mpoly_clear(S->line_den, S->ctx);
    fmpq_mpoly_factor_clear(S->den_factors, S->ctx);
    poly_ratfunc_clear(S->ux, S->ctx);
    poly_ratfunc_clear(S->uy, S->ctx);
    fmpq_mpoly_ctx_clear(S->ctx);
}

slong poly_system_degree_xy(const fmpq_mpoly_t f, const poly_system_t S)
{
    slong n = fmpq_mpoly_length(f, S->ctx), best = -1;
    slong exp[6];
    for (slong i = 0; i < n; i++)
    {
        fmpq_mpoly_get_term_exp_si(exp, f, i, S->ctx);
        if (exp[0] + exp[1] > best)
            best = exp[0] + exp[1];
    }
    return best;
}

void poly_system_specialise(fmpq_mpoly_t res, const fmpq_mpoly_t f, const poly_system_t Ssym,
                            const foilx_params_t p, const poly_system_t Snum)
{
    /* term by term: c x^i y^j a^k q1^l q2^m R^n -> (c a^k q1^l q2^m R^n) x^i y^j.
       f = content * (integer polynomial) and a parameter n/d to the power k
       is n^k d^(K-k) / d^K (K its degree in f): the terms are integers times
       one common rational factor, from tables of integer powers (fmpz
       products instead of fmpq products with their gcds); fmpq_mpoly_reduce
       then gives the canonical form, the same as exact rational arithmetic. */
    const fmpq *par[4] = { p->a, p->q1, p->q2, p->R };
    const fmpz_mpoly_ctx_struct *zs = Ssym->ctx->zctx, *zn = Snum->ctx->zctx;
    slong n = fmpz_mpoly_length(f->zpoly, zs), deg[4];
    fmpz *pw[4];
    fmpz_t c, den;
    ulong e[6], ex[2];
    fmpz_init(c); fmpz_init(den);
    fmpz_one(den);
    for (int v = 0; v < 4; v++)
    {
        const fmpz *pn = fmpq_numref(par[v]), *pd = fmpq_denref(par[v]);
        deg[v] = FLINT_MAX(0, fmpq_mpoly_degree_si(f, 2 + v, Ssym->ctx));
        pw[v] = _fmpz_vec_init(deg[v] + 1);
        /* pw[v][k] = n^k d^(K-k) */
        fmpz_one(pw[v] + 0);
        for (slong k = 1; k <= deg[v]; k++)
            fmpz_mul(pw[v] + k, pw[v] + k - 1, pn);
        if (!fmpz_is_one(pd))
        {
            fmpz_one(c);
            for (slong k = deg[v]; k >= 0; k--)
            {
                fmpz_mul(pw[v] + k, pw[v] + k, c);
                fmpz_mul(c, c, pd);
            }
            /* c = d^(K+1): the common denominator takes d^K */
            fmpz_divexact(c, c, pd);
            fmpz_mul(den, den, c);
        }
    }
    /* Both contexts are lex with x > y first, so the terms of f with the same
       (i, j) are consecutive and come in the numeric context's order: sum
       each run and push the nonzero sums, already sorted and combined. */
    int sorted = zs->minfo->ord == ORD_LEX && zn->minfo->ord == ORD_LEX;
    fmpz_t sum;
    fmpz_init(sum);
    fmpq_mpoly_zero(res, Snum->ctx);
    ex[0] = ex[1] = 0;
    for (slong i = 0; i <= n; i++)
    {
        if (i < n)
            fmpz_mpoly_get_term_exp_ui(e, f->zpoly, i, zs);
        if (i == n || !sorted || e[0] != ex[0] || e[1] != ex[1])
        {
            /* the run of (ex[0], ex[1]) ends */
            if (i > 0 && !fmpz_is_zero(sum))
                fmpz_mpoly_push_term_fmpz_ui(res->zpoly, sum, ex, zn);
            fmpz_zero(sum);
            if (i == n)
                break;
            ex[0] = e[0];
            ex[1] = e[1];
        }
        fmpz_set(c, f->zpoly->coeffs + i);
        for (int v = 0; v < 4; v++)
            if (deg[v] > 0)
                fmpz_mul(c, c, pw[v] + e[2 + v]);
        fmpz_add(sum, sum, c);
    }
    fmpz_clear(sum);
    if (!sorted)
    {
        fmpz_mpoly_sort_terms(res->zpoly, zn);
        fmpz_mpoly_combine_like_terms(res->zpoly, zn);
    }
    if (fmpz_mpoly_is_zero(res->zpoly, zn))
        fmpq_zero(res->content);
    else
    {
        fmpq_div_fmpz(res->content, f->content, den);
        fmpq_mpoly_reduce(res, Snum->ctx);
    }
    for (int v = 0; v < 4; v++)
        _fmpz_vec_clear(pw[v], deg[v] + 1);
    fmpz_clear(c); fmpz_clear(den);
}

int poly_system_get_fmpq_poly_x(fmpq_poly_t res, const fmpq_mpoly_t f, const poly_system_t S)
{
    if (S->symbolic || !fmpq_mpoly_is_fmpq_poly(f, POLY_VAR_X, S->ctx))
        return 0;
    return fmpq_mpoly_get_fmpq_poly(res, f, POLY_VAR_X, S->ctx);
}

/* ------------------------------------------------------------------ */
/* The fast constructor: the symbolic system is derived once (from the
   logarithms, as above), kept, and specialised; the only cancellations a
   special parameter set can add are by the known denominator factors, which
   are tested by exact division. */

/* The cache is process-wide: built once under cache_lock by whichever thread
   first needs it, then only read (by any number of threads at once: the
   readers take cache_lock to learn that it is built, which orders the build
   before their reads). It is never registered with
   flint_register_cleanup_function: FLINT keeps that list per thread and runs
   it in flint_cleanup(), which every thread may call when it exits, so the
   cache would be freed under the feet of the other threads (issue 9). It is
   freed at process exit (atexit) or by poly_system_cache_clear(). */
static pthread_mutex_t cache_lock = PTHREAD_MUTEX_INITIALIZER;
static int cache_have = 0, cache_atexit = 0;
static poly_system_t cache_sym;
static slong cache_ex[POLY_DATA_MAX_FACTORS], cache_ey[POLY_DATA_MAX_FACTORS];   /* exponent of each den factor in den_x, den_y */

void poly_system_cache_clear(void)
{
    pthread_mutex_lock(&cache_lock);
    if (cache_have)
        poly_system_clear(cache_sym);
    cache_have = 0;
    pthread_mutex_unlock(&cache_lock);
}

static void cache_at_exit(void)
{
    poly_system_cache_clear();
}

static slong multiplicity(const fmpq_mpoly_t f, const fmpq_mpoly_t d, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t q, r;
    slong e = 0;
    fmpq_mpoly_init(q, ctx); fmpq_mpoly_init(r, ctx);
    fmpq_mpoly_set(r, f, ctx);
    while (!fmpq_mpoly_is_zero(r, ctx) && fmpq_mpoly_divides(q, r, d, ctx))
    {
        fmpq_mpoly_swap(r, q, ctx);
        e++;
    }
    fmpq_mpoly_clear(q, ctx); fmpq_mpoly_clear(r, ctx);
    return e;
}

void poly_system_den_exponents(slong *ex, slong *ey, const poly_system_t S)
{
    for (slong k = 0; k < S->den_factors->num; k++)
    {
        ex[k] = multiplicity(S->ux->den, S->den_factors->poly + k, S->ctx);
        ey[k] = multiplicity(S->uy->den, S->den_factors->poly + k, S->ctx);
    }
}

const poly_system_struct *poly_system_symbolic_shared(void)
{
    pthread_mutex_lock(&cache_lock);
    if (!cache_have)
    {
        /* the system written at build time by this file's own derivation
           (poly/gen/gen_system.c); derived here only if none is embedded */
        if (!poly_system_init_symbolic_embedded(cache_sym, cache_ex, cache_ey))
        {
            poly_system_init_symbolic(cache_sym);
            if (cache_sym->den_factors->num > POLY_DATA_MAX_FACTORS)
                flint_abort();
            poly_system_den_exponents(cache_ex, cache_ey, cache_sym);
        }
        if (cache_sym->den_factors->num > POLY_DATA_MAX_FACTORS || !fmpq_is_one(cache_sym->den_factors->constant))
            flint_abort();   /* the symbolic denominator is D1 D2 (D1-R^2)(D2-R^2) N3 */
        cache_have = 1;
        if (!cache_atexit && atexit(cache_at_exit) == 0)
            cache_atexit = 1;
    }
    pthread_mutex_unlock(&cache_lock);
    return cache_sym;
}

static void restrict_to_line(fmpz_poly_t r, const fmpq_mpoly_t f, slong var, const fmpq_mpoly_ctx_t ctx)
{
    /* the terms of f's integer polynomial free of var, as a polynomial in the
       other variable (the content is dropped: a nonzero scalar) */
    const fmpz_mpoly_ctx_struct *z = ctx->zctx;
    ulong e[2];
    fmpz_poly_zero(r);
    for (slong i = 0; i < fmpz_mpoly_length(f->zpoly, z); i++)
    {
        fmpz_mpoly_get_term_exp_ui(e, f->zpoly, i, z);
        if (e[var] == 0)
            fmpz_poly_set_coeff_fmpz(r, e[1 - var], f->zpoly->coeffs + i);
    }
}

/* a necessary condition for F | f (numeric context in x, y), cheap: F | f on
   the line var = 0, over Q (univariate, by the pseudo-remainder) */
static int divides_on_line(const fmpq_mpoly_t f, const fmpq_mpoly_t F, slong var,
                           const fmpq_mpoly_ctx_t ctx)
{
    fmpz_poly_t u, v, r;
    ulong d;
    int ok;
    fmpz_poly_init(u); fmpz_poly_init(v); fmpz_poly_init(r);
    restrict_to_line(u, f, var, ctx);
    restrict_to_line(v, F, var, ctx);
    if (fmpz_poly_is_zero(u))
        ok = 1;
    else if (fmpz_poly_is_zero(v))
        ok = 0;
    else if (fmpz_poly_degree(v) > fmpz_poly_degree(u))
        ok = 0;
    else
    {
        fmpz_poly_pseudo_rem(r, &d, u, v);
        ok = fmpz_poly_is_zero(r);
    }
    fmpz_poly_clear(u); fmpz_poly_clear(v); fmpz_poly_clear(r);
    return ok;
}

/* f /= F^e as long as F divides f, at most e times; returns the exponent left */
static slong cancel(fmpq_mpoly_t f, const fmpq_mpoly_t F, slong e, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t q;
    fmpq_mpoly_init(q, ctx);
    while (e > 0 && divides_on_line(f, F, POLY_VAR_Y, ctx) && divides_on_line(f, F, POLY_VAR_X, ctx)
           && fmpq_mpoly_divides(q, f, F, ctx))
    {
        fmpq_mpoly_swap(f, q, ctx);
        e--;
    }
    fmpq_mpoly_clear(q, ctx);
    return e;
}

/* the reduced line (numeric systems): univariate gcd */
static void line_univariate(poly_system_t S)
{
    fmpq_t zero, lc;
    fmpq_mpoly_t e;
    fmpq_poly_t n, d, g;
    fmpq_init(zero); fmpq_init(lc);
    fmpq_mpoly_init(e, S->ctx);
    fmpq_poly_init(n); fmpq_poly_init(d); fmpq_poly_init(g);
    fmpq_mpoly_evaluate_one_fmpq(e, S->ux->num, POLY_VAR_Y, zero, S->ctx);
    fmpq_mpoly_get_fmpq_poly(n, e, POLY_VAR_X, S->ctx);
    fmpq_mpoly_evaluate_one_fmpq(e, S->ux->den, POLY_VAR_Y, zero, S->ctx);
    fmpq_mpoly_get_fmpq_poly(d, e, POLY_VAR_X, S->ctx);
    fmpq_poly_gcd(g, n, d);
    fmpq_poly_div(n, n, g);
    fmpq_poly_div(d, d, g);
    fmpq_poly_get_coeff_fmpq(lc, d, fmpq_poly_degree(d));
    fmpq_poly_scalar_div_fmpq(n, n, lc);
    fmpq_poly_scalar_div_fmpq(d, d, lc);
    if (fmpq_poly_is_zero(n))
        fmpq_poly_one(d);
    fmpq_mpoly_set_fmpq_poly(e, n, POLY_VAR_X, S->ctx);
    fmpq_mpoly_swap(S->line, e, S->ctx);
    fmpq_mpoly_set_fmpq_poly(e, d, POLY_VAR_X, S->ctx);
    fmpq_mpoly_swap(S->line_den, e, S->ctx);
    fmpq_clear(zero); fmpq_clear(lc);
    fmpq_mpoly_clear(e, S->ctx);
    fmpq_poly_clear(n); fmpq_poly_clear(d); fmpq_poly_clear(g);
}

static void make_den_monic(poly_ratfunc_t u, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_t lc;
    fmpq_init(lc);
    fmpq_mpoly_get_term_coeff_fmpq(lc, u->den, 0, ctx);
    fmpq_mpoly_scalar_div_fmpq(u->num, u->num, lc, ctx);
    fmpq_mpoly_scalar_div_fmpq(u->den, u->den, lc, ctx);
    if (fmpq_mpoly_is_zero(u->num, ctx))
        fmpq_mpoly_one(u->den, ctx);
    fmpq_clear(lc);
}

static void mul_pow(fmpq_mpoly_t r, const fmpq_mpoly_t F, slong e, const fmpq_mpoly_ctx_t ctx)
{
    for (slong i = 0; i < e; i++)
        fmpq_mpoly_mul(r, r, F, ctx);
}

/* full = 0: the gradient only (ux, uy, line, line_den), for the enumeration */
static void init_fast(poly_system_t S, const foilx_params_t p_given, int full)
{
    const poly_system_struct *C = poly_system_symbolic_shared();
    foilx_params_t p;   /* normalised (q1, q2); the numerators are scaled back at the end */
    fmpq_t s2;
    fmpq_init(s2);
    normalised(p, s2, p_given);
    slong nf = C->den_factors->num, ex[8], ey[8], ed[8];
    fmpq_mpoly_t F[8], t, y;
    fmpq_t lc;
    fmpq_mpoly_ctx_init(S->ctx, 2, ORD_LEX);
    S->symbolic = 0;
    poly_ratfunc_init(S->ux, S->ctx);
    poly_ratfunc_init(S->uy, S->ctx);
    fmpq_mpoly_init(S->px, S->ctx); fmpq_mpoly_init(S->py, S->ctx);
    fmpq_mpoly_init(S->den, S->ctx); fmpq_mpoly_init(S->g, S->ctx);
    fmpq_mpoly_init(S->line, S->ctx); fmpq_mpoly_init(S->line_den, S->ctx);
    fmpq_mpoly_factor_init(S->den_factors, S->ctx);
    fmpq_mpoly_init(t, S->ctx); fmpq_mpoly_init(y, S->ctx);
    fmpq_init(lc);

    for (slong k = 0; k < nf; k++)
    {
        fmpq_mpoly_init(F[k], S->ctx);
        poly_system_specialise(F[k], C->den_factors->poly + k, C, p, S);
    }
    poly_system_specialise(S->ux->num, C->ux->num, C, p, S);
    poly_system_specialise(S->uy->num, C->uy->num, C, p, S);
    fmpq_mpoly_set_ui(S->ux->den, 1, S->ctx);
    fmpq_mpoly_set_ui(S->uy->den, 1, S->ctx);
    fmpq_mpoly_set_ui(S->den, 1, S->ctx);
    for (slong k = 0; k < nf; k++)
    {
        ex[k] = cancel(S->ux->num, F[k], cache_ex[k], S->ctx);
        ey[k] = cancel(S->uy->num, F[k], cache_ey[k], S->ctx);
        ed[k] = FLINT_MAX(ex[k], ey[k]);
        mul_pow(S->ux->den, F[k], ex[k], S->ctx);
        mul_pow(S->uy->den, F[k], ey[k], S->ctx);
        if (full)
            mul_pow(S->den, F[k], ed[k], S->ctx);
    }
    /* canonical: monic denominators (the factors are monic; keep it exact anyway) */
    make_den_monic(S->ux, S->ctx);
    make_den_monic(S->uy, S->ctx);
    if (!full)
    {
        fmpq_mpoly_zero(S->den, S->ctx);
        goto line;
    }
    fmpq_mpoly_get_term_coeff_fmpq(lc, S->den, 0, S->ctx);
    fmpq_mpoly_scalar_div_fmpq(S->den, S->den, lc, S->ctx);
    /* px = nx den/den_x, py = ny den/den_y */
    fmpq_mpoly_divides(t, S->den, S->ux->den, S->ctx);
    fmpq_mpoly_mul(S->px, S->ux->num, t, S->ctx);
    fmpq_mpoly_divides(t, S->den, S->uy->den, S->ctx);
    fmpq_mpoly_mul(S->py, S->uy->num, t, S->ctx);
    fmpq_mpoly_gen(y, POLY_VAR_Y, S->ctx);
    if (!fmpq_mpoly_divides(S->g, S->py, y, S->ctx))
        flint_abort();  /* dU/dy is odd in y */
    /* the factors, as fmpq_mpoly_factor would list them */
    fmpq_one(S->den_factors->constant);
    for (slong k = 0; k < nf; k++)
        if (ed[k] > 0)
        {
            slong i = S->den_factors->num;
            fmpq_mpoly_factor_fit_length(S->den_factors, i + 1, S->ctx);
            fmpq_mpoly_set(S->den_factors->poly + i, F[k], S->ctx);
            fmpz_set_si(S->den_factors->exp + i, ed[k]);
            S->den_factors->num = i + 1;
        }
    fmpq_mpoly_factor_sort(S->den_factors, S->ctx);
line:
    line_univariate(S);
    scale_numerators(S, s2);

    for (slong k = 0; k < nf; k++)
        fmpq_mpoly_clear(F[k], S->ctx);
    foilx_params_clear(p);
    fmpq_clear(s2);
    fmpq_mpoly_clear(t, S->ctx); fmpq_mpoly_clear(y, S->ctx);
    fmpq_clear(lc);
}

void poly_system_init_params_fast(poly_system_t S, const foilx_params_t p)
{
    init_fast(S, p, 1);
}

void poly_system_init_params_gradient(poly_system_t S, const foilx_params_t p)
{
    init_fast(S, p, 0);
}
