/* The bifurcation curves in (a, k) from the elimination, against the
   one-parameter certified tables on the paper's slices k = 1 and k = 1/5:
   - disc_x Q = 16 a^2 (k - 1)^2 F with F = (4a^2 k - (k+1)^2)^2 - 4k (k+1)^2
     (exact identity);
   - every value of a where the count or the types change in
     `bif_table_compute` for (q1, q2) = (1, 1) and (5, 1) (to a -> infinity)
     lies on one of the curves at that k: the fold F = 0, the pitchfork on
     y = 0 Res_x(Q, U0 + V0 x) = 0, the on-axis fold disc_x L5 = 0, the
     on-axis contact L5(+-a +-1) = 0, the pitchfork on x = 0 Q(0) = 0 (ball
     evaluation at the certified critical value contains 0), and the values
     the curves predict are met: on k = 1/5 the fold is a root of F(a, 1/5);
   - off the axis, crossing x = 0, escape to infinity and contact with a
     circle happen only on the special lines k = 0, 1, -1 (exact forms). */
#include "harness.h"
#include "cont_atlas.h"
#include "cont_bif.h"

/* A(a, k) at a ball a and rational k */
static void eval_ak(arb_t v, const fmpz_mpoly_t A, const arb_t a, const fmpq_t k, const fmpz_mpoly_ctx_t ctx, slong prec)
{
    ulong e[4];
    fmpz_t c;
    arb_t t, u;
    fmpz_init(c);
    arb_init(t); arb_init(u);
    arb_zero(v);
    for (slong i = 0; i < fmpz_mpoly_length(A, ctx); i++)
    {
        fmpz_mpoly_get_term_coeff_fmpz(c, A, i, ctx);
        fmpz_mpoly_get_term_exp_ui(e, A, i, ctx);
        arb_set_fmpz(t, c);
        arb_pow_ui(u, a, e[ATLAS_VAR_A], prec);
        arb_mul(t, t, u, prec);
        arb_set_fmpq(u, k, prec);
        arb_pow_ui(u, u, e[ATLAS_VAR_K], prec);
        arb_mul(t, t, u, prec);
        arb_add(v, v, t, prec);
    }
    fmpz_clear(c);
    arb_clear(t); arb_clear(u);
}

int main(void)
{
    poly_atlas_system_t S;
    poly_atlas_elim_t E;
    poly_atlas_system_init(S);
    poly_atlas_elim_init(E, S);
    TEST_CHECK(E->ok, "elimination: %s", E->reason);
    if (!E->ok)
        return foilx_test_finish("t_atlas_curves");
    const fmpz_mpoly_ctx_struct *ctx = S->ctx;
    const char **v = poly_atlas_var_names();
    fmpz_mpoly_t D, F, t, Rp, dL, x, c[4], Ycl;
    fmpz_mpoly_init(D, ctx); fmpz_mpoly_init(F, ctx); fmpz_mpoly_init(t, ctx); fmpz_mpoly_init(Rp, ctx);
    fmpz_mpoly_init(dL, ctx); fmpz_mpoly_init(x, ctx); fmpz_mpoly_init(Ycl, ctx);
    for (int i = 0; i < 4; i++)
        fmpz_mpoly_init(c[i], ctx);
    fmpz_mpoly_discriminant(D, E->Q, ATLAS_VAR_X, ctx);
    fmpz_mpoly_set_str_pretty(F, "(4*a^2*k - (k+1)^2)^2 - 4*k*(k+1)^2", v, ctx);
    fmpz_mpoly_set_str_pretty(t, "16*a^2*(k-1)^2", v, ctx);
    fmpz_mpoly_mul(t, t, F, ctx);
    int eq = fmpz_mpoly_equal(D, t, ctx);
    fmpz_mpoly_neg(t, t, ctx);
    eq |= fmpz_mpoly_equal(D, t, ctx);
    TEST_CHECK(eq, "disc_x Q is not 16 a^2 (k-1)^2 F");
    /* the pitchfork on y = 0: Res_x(Q, U0 + V0 x) */
    fmpz_mpoly_gen(x, ATLAS_VAR_X, ctx);
    fmpz_mpoly_mul(Ycl, E->V0, x, ctx);
    fmpz_mpoly_add(Ycl, Ycl, E->U0, ctx);
    fmpz_mpoly_resultant(Rp, E->Q, Ycl, ATLAS_VAR_X, ctx);
    fmpz_mpoly_discriminant(dL, E->L5, ATLAS_VAR_X, ctx);
    /* L5 at x = s1 a + s2 */
    for (int s = 0; s < 4; s++)
    {
        fmpz_mpoly_t img[4], one, a;
        fmpz_mpoly_struct *pi[4];
        fmpz_mpoly_init(one, ctx); fmpz_mpoly_init(a, ctx);
        fmpz_mpoly_one(one, ctx);
        fmpz_mpoly_gen(a, ATLAS_VAR_A, ctx);
        for (int j = 0; j < 4; j++)
        {
            fmpz_mpoly_init(img[j], ctx);
            fmpz_mpoly_gen(img[j], j, ctx);
            pi[j] = img[j];
        }
        fmpz_mpoly_scalar_mul_si(img[0], a, s & 1 ? -1 : 1, ctx);
        if (s & 2)
            fmpz_mpoly_sub(img[0], img[0], one, ctx);
        else
            fmpz_mpoly_add(img[0], img[0], one, ctx);
        fmpz_mpoly_compose_fmpz_mpoly(c[s], E->L5, pi, ctx, ctx);
        for (int j = 0; j < 4; j++)
            fmpz_mpoly_clear(img[j], ctx);
        fmpz_mpoly_clear(one, ctx); fmpz_mpoly_clear(a, ctx);
    }
    fmpz_mpoly_t Q0;
    fmpz_mpoly_init(Q0, ctx);
    fmpz_mpoly_evaluate_one_fmpz(Q0, E->Q, ATLAS_VAR_X, (fmpz[]) { 0 }, ctx);
    /* the off-axis events confined to the special lines: Q(0) = (4a^2+1)(k-1)^2(k+1) (x = 0 only on k = +-1),
       lc_x Q = 16 a^2 k (k+1) (infinity only on k = 0, -1), and the contact curves are a power of a times a
       polynomial in k dividing (k^3 - k)^12 (contact only on k = 0, +-1) */
    fmpz_mpoly_set_str_pretty(t, "(4*a^2+1)*(k-1)^2*(k+1)", v, ctx);
    TEST_CHECK(fmpz_mpoly_equal(Q0, t, ctx), "Q(0) is not (4a^2+1)(k-1)^2(k+1)");
    {
        slong vx = ATLAS_VAR_X;
        ulong e2 = 2;
        fmpz_mpoly_t lc;
        fmpz_mpoly_init(lc, ctx);
        fmpz_mpoly_get_coeff_vars_ui(lc, E->Q, &vx, &e2, 1, ctx);
        fmpz_mpoly_set_str_pretty(t, "16*a^2*k*(k+1)", v, ctx);
        TEST_CHECK(fmpz_mpoly_equal(lc, t, ctx), "lc_x Q is not 16 a^2 k (k+1)");
        fmpz_mpoly_clear(lc, ctx);
    }
    for (int s = -1; s <= 1; s += 2)
    {
        fmpz_mpoly_t u, w, g, kk;
        fmpz_mpoly_init(u, ctx); fmpz_mpoly_init(w, ctx); fmpz_mpoly_init(g, ctx); fmpz_mpoly_init(kk, ctx);
        fmpz_mpoly_gen(x, ATLAS_VAR_X, ctx);
        fmpz_mpoly_set_str_pretty(u, s > 0 ? "(x - a)^2" : "(x + a)^2", v, ctx);
        fmpz_mpoly_mul(u, u, E->W, ctx);
        fmpz_mpoly_add(u, u, Ycl, ctx);
        fmpz_mpoly_sub(u, u, E->W, ctx);
        fmpz_mpoly_resultant(w, E->Q, u, ATLAS_VAR_X, ctx);
        /* divide out the largest power of a */
        fmpz_mpoly_set_str_pretty(g, "a", v, ctx);
        while (fmpz_mpoly_divides(u, w, g, ctx))
            fmpz_mpoly_swap(u, w, ctx);
        fmpz_mpoly_set_str_pretty(kk, "(k^3 - k)^12", v, ctx);
        if (!fmpz_mpoly_is_zero(w, ctx))
            fmpz_mpoly_scalar_mul_fmpz(kk, kk, fmpz_mpoly_leadcoeff(w), ctx);   /* the integer content of w */
        TEST_CHECK(fmpz_mpoly_degree_si(w, ATLAS_VAR_A, ctx) == 0 && fmpz_mpoly_divides(u, kk, w, ctx),
                   "the %s contact curve is not confined to k in {0, 1, -1}", s > 0 ? "right" : "left");
        fmpz_mpoly_clear(u, ctx); fmpz_mpoly_clear(w, ctx); fmpz_mpoly_clear(g, ctx); fmpz_mpoly_clear(kk, ctx);
    }
    const char *q1s[2] = { "1", "5" };
    const slong kd[2] = { 1, 5 };
    for (int sl = 0; sl < 2; sl++)
    {
        foilx_params_t p;
        bif_table_t T;
        bif_opts_t o;
        fmpq_t k;
        fmpq_init(k);
        fmpq_set_si(k, 1, kd[sl]);
        foilx_params_init(p);
        foilx_params_set_str(p, "q1", q1s[sl]);
        foilx_params_set_str(p, "q2", "1");
        bif_opts_init(o);
        bif_table_init(T);
        TEST_CHECK(bif_table_compute(T, p, o) == BIF_OK, "k = 1/%ld: table %s", (long) kd[sl], T->reason);
        int nfold = 0;
        for (slong i = 0; i < T->ncrit; i++)
        {
            if (!bif_table_value_changes(T, i))
                continue;
            arb_t val;
            arb_init(val);
            const fmpz_mpoly_struct *curves[8] = { F, Rp, dL, c[0], c[1], c[2], c[3], Q0 };
            int hit = 0;
            for (int j = 0; j < 8; j++)
            {
                eval_ak(val, curves[j], T->crit[i].value, k, ctx, 256);
                if (arb_contains_zero(val))
                {
                    hit = 1;
                    nfold += j == 0;
                }
            }
            TEST_CHECK(hit, "k = 1/%ld: the change at c%ld = %s lies on no curve", (long) kd[sl], (long) i + 1,
                       arb_get_str(T->crit[i].value, 20, 0));
            arb_clear(val);
        }
        TEST_CHECK(nfold == 1, "k = 1/%ld: %d changes on the fold curve F = 0 (one expected)", (long) kd[sl], nfold);
        bif_table_clear(T);
        bif_opts_clear(o);
        foilx_params_clear(p);
        fmpq_clear(k);
    }
    fmpz_mpoly_clear(Q0, ctx);
    fmpz_mpoly_clear(D, ctx); fmpz_mpoly_clear(F, ctx); fmpz_mpoly_clear(t, ctx); fmpz_mpoly_clear(Rp, ctx);
    fmpz_mpoly_clear(dL, ctx); fmpz_mpoly_clear(x, ctx); fmpz_mpoly_clear(Ycl, ctx);
    for (int i = 0; i < 4; i++)
        fmpz_mpoly_clear(c[i], ctx);
    poly_atlas_elim_clear(E, S);
    poly_atlas_system_clear(S);
    return foilx_test_finish("t_atlas_curves");
}
