/* Canonical rational functions over Q: see poly_ratfunc.h. */
#include <flint/fmpq.h>
#include "poly_ratfunc.h"

void poly_ratfunc_init(poly_ratfunc_t f, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_init(f->num, ctx);
    fmpq_mpoly_init(f->den, ctx);
    fmpq_mpoly_one(f->den, ctx);
}

void poly_ratfunc_clear(poly_ratfunc_t f, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_clear(f->num, ctx);
    fmpq_mpoly_clear(f->den, ctx);
}

void poly_ratfunc_set(poly_ratfunc_t f, const poly_ratfunc_t g, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_set(f->num, g->num, ctx);
    fmpq_mpoly_set(f->den, g->den, ctx);
}

void poly_ratfunc_set_mpoly(poly_ratfunc_t f, const fmpq_mpoly_t p, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_set(f->num, p, ctx);
    fmpq_mpoly_one(f->den, ctx);
}

/* Kept out of line: inlined into its callers (as hidden visibility allows), GCC 12
   misreads FLINT's inline fmpq_mpoly_one there (-Wstringop-overflow false positive). */
__attribute__((noinline))
void poly_ratfunc_canonicalise(poly_ratfunc_t f, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t g;
    fmpq_t lc;
    if (fmpq_mpoly_is_zero(f->num, ctx))
    {
        fmpq_mpoly_one(f->den, ctx);
        return;
    }
    fmpq_mpoly_init(g, ctx);
    fmpq_init(lc);
    if (!fmpq_mpoly_gcd(g, f->num, f->den, ctx))
        flint_abort();  /* FLINT's gcd fails only on exponent overflow; degrees here are tiny */
    if (!fmpq_mpoly_is_one(g, ctx))
    {
        fmpq_mpoly_divides(f->num, f->num, g, ctx);
        fmpq_mpoly_divides(f->den, f->den, g, ctx);
    }
    fmpq_mpoly_get_term_coeff_fmpq(lc, f->den, 0, ctx);
    if (!fmpq_is_one(lc))
    {
        fmpq_mpoly_scalar_div_fmpq(f->num, f->num, lc, ctx);
        fmpq_mpoly_scalar_div_fmpq(f->den, f->den, lc, ctx);
    }
    fmpq_clear(lc);
    fmpq_mpoly_clear(g, ctx);
}

/* r = f +- g with the denominators' lcm, then reduced. */
static void addsub(poly_ratfunc_t r, const poly_ratfunc_t f, const poly_ratfunc_t g, int sub,
                   const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t d, cf, cg, t, u;
    fmpq_mpoly_init(d, ctx); fmpq_mpoly_init(cf, ctx); fmpq_mpoly_init(cg, ctx);
    fmpq_mpoly_init(t, ctx); fmpq_mpoly_init(u, ctx);
    fmpq_mpoly_gcd(d, f->den, g->den, ctx);
    fmpq_mpoly_divides(cf, g->den, d, ctx);   /* lcm = f->den * cf = g->den * cg */
    fmpq_mpoly_divides(cg, f->den, d, ctx);
    fmpq_mpoly_mul(t, f->num, cf, ctx);
    fmpq_mpoly_mul(u, g->num, cg, ctx);
    if (sub)
        fmpq_mpoly_sub(t, t, u, ctx);
    else
        fmpq_mpoly_add(t, t, u, ctx);
    fmpq_mpoly_mul(u, f->den, cf, ctx);
    fmpq_mpoly_swap(r->num, t, ctx);
    fmpq_mpoly_swap(r->den, u, ctx);
    poly_ratfunc_canonicalise(r, ctx);
    fmpq_mpoly_clear(d, ctx); fmpq_mpoly_clear(cf, ctx); fmpq_mpoly_clear(cg, ctx);
    fmpq_mpoly_clear(t, ctx); fmpq_mpoly_clear(u, ctx);
}

void poly_ratfunc_add(poly_ratfunc_t r, const poly_ratfunc_t f, const poly_ratfunc_t g,
                      const fmpq_mpoly_ctx_t ctx)
{
    addsub(r, f, g, 0, ctx);
}

void poly_ratfunc_sub(poly_ratfunc_t r, const poly_ratfunc_t f, const poly_ratfunc_t g,
                      const fmpq_mpoly_ctx_t ctx)
{
    addsub(r, f, g, 1, ctx);
}

void poly_ratfunc_mul(poly_ratfunc_t r, const poly_ratfunc_t f, const poly_ratfunc_t g,
                      const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t n, d;
    fmpq_mpoly_init(n, ctx); fmpq_mpoly_init(d, ctx);
    fmpq_mpoly_mul(n, f->num, g->num, ctx);
    fmpq_mpoly_mul(d, f->den, g->den, ctx);
    fmpq_mpoly_swap(r->num, n, ctx);
    fmpq_mpoly_swap(r->den, d, ctx);
    poly_ratfunc_canonicalise(r, ctx);
    fmpq_mpoly_clear(n, ctx); fmpq_mpoly_clear(d, ctx);
}

int poly_ratfunc_div(poly_ratfunc_t r, const poly_ratfunc_t f, const poly_ratfunc_t g,
                     const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t n, d;
    if (fmpq_mpoly_is_zero(g->num, ctx))
        return 0;
    fmpq_mpoly_init(n, ctx); fmpq_mpoly_init(d, ctx);
    fmpq_mpoly_mul(n, f->num, g->den, ctx);
    fmpq_mpoly_mul(d, f->den, g->num, ctx);
    fmpq_mpoly_swap(r->num, n, ctx);
    fmpq_mpoly_swap(r->den, d, ctx);
    poly_ratfunc_canonicalise(r, ctx);
    fmpq_mpoly_clear(n, ctx); fmpq_mpoly_clear(d, ctx);
    return 1;
}

void poly_ratfunc_scalar_mul_mpoly(poly_ratfunc_t r, const poly_ratfunc_t f, const fmpq_mpoly_t c,
                                   const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_mul(r->num, f->num, c, ctx);
    if (r != f)
        fmpq_mpoly_set(r->den, f->den, ctx);
    poly_ratfunc_canonicalise(r, ctx);
}

void poly_ratfunc_derivative(poly_ratfunc_t r, const poly_ratfunc_t f, slong var,
                             const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t dn, dd, t;
    fmpq_mpoly_init(dn, ctx); fmpq_mpoly_init(dd, ctx); fmpq_mpoly_init(t, ctx);
    fmpq_mpoly_derivative(dn, f->num, var, ctx);
    fmpq_mpoly_derivative(dd, f->den, var, ctx);
    fmpq_mpoly_mul(dn, dn, f->den, ctx);
    fmpq_mpoly_mul(t, f->num, dd, ctx);
    fmpq_mpoly_sub(dn, dn, t, ctx);          /* (n' d - n d') / d^2 */
    fmpq_mpoly_mul(dd, f->den, f->den, ctx);
    fmpq_mpoly_swap(r->num, dn, ctx);
    fmpq_mpoly_swap(r->den, dd, ctx);
    poly_ratfunc_canonicalise(r, ctx);
    fmpq_mpoly_clear(dn, ctx); fmpq_mpoly_clear(dd, ctx); fmpq_mpoly_clear(t, ctx);
}

int poly_ratfunc_log_derivative(poly_ratfunc_t r, const poly_ratfunc_t f, slong var,
                                const fmpq_mpoly_ctx_t ctx)
{
    poly_ratfunc_t d;
    int ok;
    if (fmpq_mpoly_is_zero(f->num, ctx))
        return 0;
    poly_ratfunc_init(d, ctx);
    poly_ratfunc_derivative(d, f, var, ctx);
    ok = poly_ratfunc_div(r, d, f, ctx);
    poly_ratfunc_clear(d, ctx);
    return ok;
}

int poly_ratfunc_equal(const poly_ratfunc_t f, const poly_ratfunc_t g, const fmpq_mpoly_ctx_t ctx)
{
    return fmpq_mpoly_equal(f->num, g->num, ctx) && fmpq_mpoly_equal(f->den, g->den, ctx);
}
