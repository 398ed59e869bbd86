/* The exact system of the bifurcation module against the model: at random
   points, U_x / (P / prod f) and U_y / (y G / prod f) are constant at fixed a
   (P, G are normalised monic), and U_x y G / (U_y P) is one constant over all
   points, where U_x, U_y come from the jets of model_d (an independent
   derivation). For q1 = -q2 the common factor a^2 D1 D2 was removed, so only
   the direction test applies. */
#include <math.h>
#include "harness.h"
#include "cont_bif.h"
#include "model.h"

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
    const char *cases[4][3] = { { "1", "1", "1" }, { "5", "1", "1" }, { "-2", "3/2", "1/2" }, { "1", "-1", "1" } };
    flint_rand_t st;
    flint_randinit(st);
    for (int k = 0; k < 4; k++)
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
        /* with no common factor (all but q1 = -q2, where D1 D2 a^2 cancels) also the scale */
        if (k < 3)
            TEST_CHECK(worst < 1e-8, "case %d: ratio varies by %g", k, worst);
        bif_system_clear(S);
        foilx_params_clear(p);
    }
    flint_randclear(st);
    return foilx_test_finish("t_bif_system");
}
