/* The exact system of the bifurcation module (the core's symbolic system
   specialised in q1, q2, R, a kept, y^2 -> Y):
   - against the model: at random points, U_x / (P / prod f) and
     U_y / (y G / prod f) are constant at fixed a (P, G are normalised monic),
     and U_x y G / (U_y P) is one constant over all points, where U_x, U_y come
     from the jets of model_d (an independent derivation). For q1 = -q2 the
     common factor a^2 D1 D2 was removed, so only the direction test applies;
   - against the core's numeric constructor (poly_system_init_params, derived
     with all four parameters numeric, not by specialisation): at rational a0,
     P(x, y^2, a0) g(x, y) = G(x, y^2, a0) px(x, y) exactly (same direction of
     grad U as polynomials), with P, G nonzero there. */
#include <math.h>
#include "harness.h"
#include "cont_bif.h"
#include "model.h"
#include "poly_system.h"

/* f(x, Y, a0) of the bifurcation context as a polynomial in x, y (Y = y^2)
   of the numeric system's context */
static void at_a(fmpq_mpoly_t res, const fmpq_mpoly_t f, const bif_system_t S, const fmpq_t a0,
                 const poly_system_t N)
{
    fmpq_mpoly_t t;
    fmpq_t c;
    ulong e[3], ex[2];
    fmpq_mpoly_init(t, S->ctx);
    fmpq_init(c);
    fmpq_mpoly_evaluate_one_fmpq(t, f, BIF_VAR_A, a0, S->ctx);
    fmpq_mpoly_zero(res, N->ctx);
    for (slong i = 0; i < fmpq_mpoly_length(t, S->ctx); i++)
    {
        fmpq_mpoly_get_term_coeff_fmpq(c, t, i, S->ctx);
        fmpq_mpoly_get_term_exp_ui(e, t, i, S->ctx);
        ex[0] = e[BIF_VAR_X];
        ex[1] = 2 * e[BIF_VAR_Y];
        fmpq_mpoly_push_term_fmpq_ui(res, c, ex, N->ctx);
    }
    fmpq_mpoly_sort_terms(res, N->ctx);
    fmpq_mpoly_combine_like_terms(res, N->ctx);
    fmpq_mpoly_clear(t, S->ctx);
    fmpq_clear(c);
}

static double eval3(const fmpq_mpoly_t A, double x, double Y, double a, const fmpq_mpoly_ctx_t ctx)
{
    double s = 0;
    fmpq_t c;
    ulong e[3];
    fmpq_init(c);
    for (slong i = 0; i < fmpq_mpoly_length(A, ctx); i++)
    {
        fmpq_mpoly_get_term_coeff_fmpq(c, A, i, ctx);
        fmpq_mpoly_get_term_exp_ui(e, A, i, ctx);
        s += fmpq_get_d(c) * pow(x, e[0]) * pow(Y, e[1]) * pow(a, e[2]);
    }
    fmpq_clear(c);
    return s;
}

int main(void)
{
    const char *cases[6][3] = { { "1", "1", "1" }, { "5", "1", "1" }, { "-2", "3/2", "1/2" }, { "3/2", "0", "2" },
                                { "1", "-1", "1" }, { "-7/3", "7/3", "3/2" } };
    flint_rand_t st;
    flint_randinit(st);
    for (int k = 0; k < 6; k++)
    {
        foilx_params_t p;
        foilx_params_init(p);
        foilx_params_set_str(p, "q1", cases[k][0]);
        foilx_params_set_str(p, "q2", cases[k][1]);
        foilx_params_set_str(p, "R", cases[k][2]);
        bif_system_t S;
        bif_system_init(S, p);
        TEST_CHECK(S->ok, "case %d: derivation checks failed", k);
        /* batches at a fixed a: the removed content (e.g. a^2 for q1 = -q2) depends on a only */
        double worst = 0, worst_dir = 0, rdir = NAN;
        int used = 0;
        for (int batch = 0; batch < TEST_ITERS(4); batch++)
        {
            double a = 0.5 + 3.0 * n_randint(st, 1000) / 1000.0, rx = NAN, ry = NAN;
            for (int t = 0; t < 8; t++)
            {
                double x = -4 + 8.0 * n_randint(st, 1000) / 1000.0, y = 0.1 + 4.0 * n_randint(st, 1000) / 1000.0;
                model_d_t M;
                model_d_init(M, p);
                M->a = a;
                if (!model_d_in_domain(M, x, y))
                    continue;
                double g[2], R2 = M->R * M->R;
                model_d_eval(NULL, g, NULL, M, x, y);
                double D1 = (x + a) * (x + a) + y * y, D2 = (x - a) * (x - a) + y * y;
                double N3 = D1 * D2 + R2 * R2 - 2 * R2 * (x * x + y * y - a * a);
                double prodf = (D1 - R2) * D1 * (D2 - R2) * D2 * N3;
                double P = eval3(S->P, x, y * y, a, S->ctx), G = eval3(S->G, x, y * y, a, S->ctx);
                double cx = g[0] * prodf / P, cy = g[1] * prodf / (y * G);
                /* the direction of grad U: common factors cancel, only constants remain */
                double dir = g[0] * y * G / (g[1] * P);
                if (isnan(rdir))
                    rdir = dir;
                worst_dir = fmax(worst_dir, fabs(dir / rdir - 1));
                if (isnan(rx))
                {
                    rx = cx;
                    ry = cy;
                    continue;
                }
                used++;
                worst = fmax(worst, fmax(fabs(cx / rx - 1), fabs(cy / ry - 1)));
            }
        }
        TEST_CHECK(used >= 10, "case %d: only %d comparisons", k, used);
        TEST_CHECK(worst_dir < 1e-8, "case %d: direction ratio varies by %g", k, worst_dir);
        /* with no common factor (all but q1 = -q2, where D1 D2 a^2 cancels, and
           q1 q2 = 0, where D2 (D2 - R^2) N3 cancel for q2 = 0) also the scale */
        if (k < 3)
            TEST_CHECK(worst < 1e-8, "case %d: ratio varies by %g", k, worst);
        /* exact: the same direction as the core's numeric system at rational a0 */
        for (int j = 0; j < TEST_ITERS(2); j++)
        {
            fmpq_set_si(p->a, 1 + (slong) n_randint(st, 40), 1 + n_randint(st, 9));
            poly_system_t N;
            fmpq_mpoly_t Pa, Ga, lhs, rhs;
            poly_system_init_params(N, p);
            fmpq_mpoly_init(Pa, N->ctx); fmpq_mpoly_init(Ga, N->ctx);
            fmpq_mpoly_init(lhs, N->ctx); fmpq_mpoly_init(rhs, N->ctx);
            at_a(Pa, S->P, S, p->a, N);
            at_a(Ga, S->G, S, p->a, N);
            fmpq_mpoly_mul(lhs, Pa, N->g, N->ctx);
            fmpq_mpoly_mul(rhs, Ga, N->px, N->ctx);
            TEST_CHECK(!fmpq_mpoly_is_zero(Pa, N->ctx) && !fmpq_mpoly_is_zero(Ga, N->ctx)
                       && fmpq_mpoly_equal(lhs, rhs, N->ctx),
                       "case %d, a = %s: P g != G px (P, G zero: %d %d)", k, fmpq_get_str(NULL, 10, p->a),
                       fmpq_mpoly_is_zero(Pa, N->ctx), fmpq_mpoly_is_zero(Ga, N->ctx));
            fmpq_mpoly_clear(Pa, N->ctx); fmpq_mpoly_clear(Ga, N->ctx);
            fmpq_mpoly_clear(lhs, N->ctx); fmpq_mpoly_clear(rhs, N->ctx);
            poly_system_clear(N);
        }
        bif_system_clear(S);
        foilx_params_clear(p);
    }
    /* no sources: the library reports failure instead of aborting */
    {
        foilx_params_t p;
        bif_system_t S;
        foilx_params_init(p);
        fmpq_zero(p->q1);
        fmpq_zero(p->q2);
        bif_system_init(S, p);
        TEST_CHECK(!S->ok, "q1 = q2 = 0 must give ok = 0");
        bif_system_clear(S);
        foilx_params_clear(p);
    }
    flint_randclear(st);
    return foilx_test_finish("t_bif_system");
}
