/* Derivation of the critical-point system from the logarithms of (1.4):
   see poly_system.h and notes/poly.md. */
#include <flint/fmpq.h>
#include "poly_system.h"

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

void poly_system_init_params(poly_system_t S, const foilx_params_t p)
{
    fmpq_mpoly_t a, q1, q2, R;
    fmpq_mpoly_ctx_init(S->ctx, 2, ORD_LEX);
    S->symbolic = 0;
    fmpq_mpoly_init(a, S->ctx); fmpq_mpoly_init(q1, S->ctx);
    fmpq_mpoly_init(q2, S->ctx); fmpq_mpoly_init(R, S->ctx);
    fmpq_mpoly_set_fmpq(a, p->a, S->ctx);
    fmpq_mpoly_set_fmpq(q1, p->q1, S->ctx);
    fmpq_mpoly_set_fmpq(q2, p->q2, S->ctx);
    fmpq_mpoly_set_fmpq(R, p->R, S->ctx);
    build(S, a, q1, q2, R);
    fmpq_mpoly_clear(a, S->ctx); fmpq_mpoly_clear(q1, S->ctx);
    fmpq_mpoly_clear(q2, S->ctx); fmpq_mpoly_clear(R, S->ctx);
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
    fmpq_mpoly_struct *vals[6];
    fmpq_mpoly_t v[6];
    for (int i = 0; i < 6; i++)
    {
        fmpq_mpoly_init(v[i], Snum->ctx);
        vals[i] = v[i];
    }
    fmpq_mpoly_gen(v[0], 0, Snum->ctx);
    fmpq_mpoly_gen(v[1], 1, Snum->ctx);
    fmpq_mpoly_set_fmpq(v[2], p->a, Snum->ctx);
    fmpq_mpoly_set_fmpq(v[3], p->q1, Snum->ctx);
    fmpq_mpoly_set_fmpq(v[4], p->q2, Snum->ctx);
    fmpq_mpoly_set_fmpq(v[5], p->R, Snum->ctx);
    fmpq_mpoly_compose_fmpq_mpoly(res, f, vals, Ssym->ctx, Snum->ctx);
    for (int i = 0; i < 6; i++)
        fmpq_mpoly_clear(v[i], Snum->ctx);
}

int poly_system_get_fmpq_poly_x(fmpq_poly_t res, const fmpq_mpoly_t f, const poly_system_t S)
{
    if (S->symbolic || !fmpq_mpoly_is_fmpq_poly(f, POLY_VAR_X, S->ctx))
        return 0;
    return fmpq_mpoly_get_fmpq_poly(res, f, POLY_VAR_X, S->ctx);
}
