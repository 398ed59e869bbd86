/* The exact critical-point system in x, Y = y^2 and a, derived from (1.4)
   with exact multivariate polynomials (the parameter a kept symbolic).

   (1.4) is U = rho/(4 pi) [q1^2 ln g1 + q2^2 ln g2 + q1 q2 ln g3] with
   g1 = 1 - R^2/D1 = (D1 - R^2)/D1, g2 = (D2 - R^2)/D2 and
   g3 = 1 + (R^4 - 2R^2(r^2 - a^2))/(D1 D2) = N3/(D1 D2). Hence
   V = sum_i w_i ln f_i over f = (D1 - R^2, D1, D2 - R^2, D2, N3) with
   w = (q1^2, -q1^2 - q1 q2, q2^2, -q2^2 - q1 q2, q1 q2), and
   prod f * dV/dv = sum_i w_i (df_i/dv) prod_{j != i} f_j for v = x, y.
   The program builds the f_i from their definitions, not from a typed-in
   gradient. */
#include <string.h>
#include <flint/fmpz_mpoly.h>
#include "cont_bif.h"

void bif_system_init(bif_system_t S, const foilx_params_t p)
{
    fmpq_mpoly_ctx_struct *ctx = S->ctx;
    fmpq_mpoly_ctx_init(ctx, 3, ORD_LEX);
    fmpq_mpoly_init(S->P, ctx);
    fmpq_mpoly_init(S->G, ctx);
    fmpq_mpoly_init(S->L, ctx);
    fmpq_init(S->q1); fmpq_init(S->q2); fmpq_init(S->R);
    fmpq_set(S->q1, p->q1); fmpq_set(S->q2, p->q2); fmpq_set(S->R, p->R);
    S->ok = 1;

    fmpq_mpoly_t x, y, a, t, u, r2, num, f[5], df, term, grad[2];
    fmpq_t R2, w[5], c;
    fmpq_mpoly_init(x, ctx); fmpq_mpoly_init(y, ctx); fmpq_mpoly_init(a, ctx);
    fmpq_mpoly_init(t, ctx); fmpq_mpoly_init(u, ctx); fmpq_mpoly_init(r2, ctx);
    fmpq_mpoly_init(num, ctx); fmpq_mpoly_init(df, ctx); fmpq_mpoly_init(term, ctx);
    fmpq_mpoly_init(grad[0], ctx); fmpq_mpoly_init(grad[1], ctx);
    for (int i = 0; i < 5; i++)
    {
        fmpq_mpoly_init(f[i], ctx);
        fmpq_init(w[i]);
    }
    fmpq_init(R2); fmpq_init(c);
    /* in this block variable 1 is y itself; it becomes Y = y^2 below */
    fmpq_mpoly_gen(x, BIF_VAR_X, ctx);
    fmpq_mpoly_gen(y, BIF_VAR_Y, ctx);
    fmpq_mpoly_gen(a, BIF_VAR_A, ctx);
    /* local copies through fmpz (avoids a GCC 12 -O3 false -Wstringop-overread) */
    fmpq_t pq1, pq2, pR;
    fmpq_init(pq1); fmpq_init(pq2); fmpq_init(pR);
    fmpz_set(fmpq_numref(pq1), fmpq_numref(p->q1)); fmpz_set(fmpq_denref(pq1), fmpq_denref(p->q1));
    fmpz_set(fmpq_numref(pq2), fmpq_numref(p->q2)); fmpz_set(fmpq_denref(pq2), fmpq_denref(p->q2));
    fmpz_set(fmpq_numref(pR), fmpq_numref(p->R)); fmpz_set(fmpq_denref(pR), fmpq_denref(p->R));
    fmpq_mul(R2, pR, pR);
    /* D1 = (x + a)^2 + y^2 -> f[1], D2 = (x - a)^2 + y^2 -> f[3] */
    fmpq_mpoly_mul(u, y, y, ctx);
    fmpq_mpoly_add(t, x, a, ctx); fmpq_mpoly_mul(f[1], t, t, ctx); fmpq_mpoly_add(f[1], f[1], u, ctx);
    fmpq_mpoly_sub(t, x, a, ctx); fmpq_mpoly_mul(f[3], t, t, ctx); fmpq_mpoly_add(f[3], f[3], u, ctx);
    fmpq_mpoly_sub_fmpq(f[0], f[1], R2, ctx);
    fmpq_mpoly_sub_fmpq(f[2], f[3], R2, ctx);
    /* N3 = D1 D2 + R^4 - 2R^2 (x^2 + y^2 - a^2): g3 = N3/(D1 D2) */
    fmpq_mpoly_mul(r2, x, x, ctx); fmpq_mpoly_add(r2, r2, u, ctx);
    fmpq_mpoly_mul(t, a, a, ctx); fmpq_mpoly_sub(num, r2, t, ctx);
    fmpq_mpoly_scalar_mul_fmpq(num, num, R2, ctx);
    fmpq_mpoly_scalar_mul_si(num, num, -2, ctx);
    fmpq_mul(c, R2, R2);
    fmpq_mpoly_add_fmpq(num, num, c, ctx);        /* R^4 - 2R^2(r^2 - a^2) */
    fmpq_mpoly_mul(f[4], f[1], f[3], ctx);
    fmpq_mpoly_add(f[4], f[4], num, ctx);
    /* weights: q1^2 ln(D1-R^2) - q1^2 ln D1 + q2^2 ln(D2-R^2) - q2^2 ln D2
       + q1 q2 (ln N3 - ln D1 - ln D2) */
    fmpq_mul(w[0], pq1, pq1);
    fmpq_mul(c, pq1, pq2);
    fmpq_add(w[1], w[0], c); fmpq_neg(w[1], w[1]);
    fmpq_mul(w[2], pq2, pq2);
    fmpq_add(w[3], w[2], c); fmpq_neg(w[3], w[3]);
    fmpq_set(w[4], c);
    for (int v = 0; v < 2; v++)
    {
        fmpq_mpoly_zero(grad[v], ctx);
        for (int i = 0; i < 5; i++)
        {
            if (fmpq_is_zero(w[i]))
                continue;
            fmpq_mpoly_derivative(df, f[i], v, ctx);
            fmpq_mpoly_scalar_mul_fmpq(term, df, w[i], ctx);
            for (int j = 0; j < 5; j++)
                if (j != i)
                    fmpq_mpoly_mul(term, term, f[j], ctx);
            fmpq_mpoly_add(grad[v], grad[v], term, ctx);
        }
    }
    /* remove common factors (they divide prod f: checked) */
    fmpq_mpoly_gcd(t, grad[0], grad[1], ctx);
    if (!fmpq_mpoly_is_fmpq(t, ctx))
    {
        fmpq_mpoly_one(u, ctx);
        for (int i = 0; i < 5; i++)
            fmpq_mpoly_mul(u, u, f[i], ctx);
        fmpq_mpoly_pow_ui(u, u, 8, ctx);
        /* the content in a (e.g. a^2 for q1 = -q2) is a nonzero factor for
           a > 0; the rest must divide a power of prod f */
        slong xyv[2] = { BIF_VAR_X, BIF_VAR_Y };
        fmpq_mpoly_t cont, tq;
        fmpq_mpoly_init(cont, ctx);
        fmpq_mpoly_init(tq, ctx);
        fmpq_mpoly_content_vars(cont, t, xyv, 2, ctx);
        fmpq_mpoly_divides(tq, t, cont, ctx);
        if (!fmpq_mpoly_divides(num, u, tq, ctx))
            S->ok = 0;
        fmpq_mpoly_clear(cont, ctx);
        fmpq_mpoly_clear(tq, ctx);
        fmpq_mpoly_divides(num, grad[0], t, ctx); fmpq_mpoly_swap(num, grad[0], ctx);
        fmpq_mpoly_divides(num, grad[1], t, ctx); fmpq_mpoly_swap(num, grad[1], ctx);
    }
    /* dV/dy = y G: divide by y */
    if (!fmpq_mpoly_divides(num, grad[1], y, ctx))
        S->ok = 0;
    fmpq_mpoly_swap(num, grad[1], ctx);
    /* P and G are even in y (checked term by term): deflate y^2 -> Y */
    fmpz shift[3] = { 0, 0, 0 }, stride[3] = { 1, 2, 1 };
    for (int v = 0; v < 2; v++)
    {
        fmpq_mpoly_struct *dst = v == 0 ? S->P : S->G;
        fmpq_mpoly_set(dst, grad[v], ctx);
        fmpz_mpoly_deflate(dst->zpoly, grad[v]->zpoly, shift, stride, ctx->zctx);
        for (slong i = 0; i < fmpq_mpoly_length(grad[v], ctx); i++)
        {
            ulong e[3];
            fmpq_mpoly_get_term_exp_ui(e, grad[v], i, ctx);
            if (e[BIF_VAR_Y] % 2)
                S->ok = 0;   /* not even in y */
        }
        fmpq_mpoly_make_monic(dst, dst, ctx);
    }
    fmpq_zero(c);
    fmpq_mpoly_evaluate_one_fmpq(S->L, S->P, BIF_VAR_Y, c, ctx);

    fmpq_mpoly_clear(x, ctx); fmpq_mpoly_clear(y, ctx); fmpq_mpoly_clear(a, ctx);
    fmpq_mpoly_clear(t, ctx); fmpq_mpoly_clear(u, ctx); fmpq_mpoly_clear(r2, ctx);
    fmpq_mpoly_clear(num, ctx); fmpq_mpoly_clear(df, ctx); fmpq_mpoly_clear(term, ctx);
    fmpq_mpoly_clear(grad[0], ctx); fmpq_mpoly_clear(grad[1], ctx);
    for (int i = 0; i < 5; i++)
    {
        fmpq_mpoly_clear(f[i], ctx);
        fmpq_clear(w[i]);
    }
    fmpq_clear(R2); fmpq_clear(c);
    fmpq_clear(pq1); fmpq_clear(pq2); fmpq_clear(pR);
}

void bif_system_clear(bif_system_t S)
{
    fmpq_mpoly_clear(S->P, S->ctx);
    fmpq_mpoly_clear(S->G, S->ctx);
    fmpq_mpoly_clear(S->L, S->ctx);
    fmpq_clear(S->q1); fmpq_clear(S->q2); fmpq_clear(S->R);
    fmpq_mpoly_ctx_clear(S->ctx);
}
