/* The variational series (dyn_valid_c1.h): the values agree with
   dyn_valid_taylor, order 1 of the derivatives is the Jacobian of (1.5)
   (model_arb's Hessian), and every derivative satisfies the mean-value
   inclusion F_k(s + h e_j) - F_k(s) in h dF_k/ds_j(hull(s, s + h e_j)) (a
   theorem that a wrong derivative violates), on fixed-seed random points. */
#include <math.h>
#include "harness.h"
#include "dyn_valid.h"
#include "dyn_valid_c1.h"

static double rnd(flint_rand_t st, double lo, double hi)
{
    return lo + (hi - lo) * (double) n_randint(st, 1u << 30) / (double) (1u << 30);
}

int main(void)
{
    const slong K = 8, prec = 128;
    flint_rand_t st;
    foilx_params_t p;
    model_arb_t M;
    model_d_t Md;
    flint_randinit(st);
    foilx_params_init(p);
    model_arb_init(M, p, prec);
    model_d_init(Md, p);
    dyn_valid_c1_ptr C = dyn_valid_c1_new(M, K, prec);
    arb_ptr c = _arb_vec_init(4 * (K + 1)), c2 = _arb_vec_init(4 * (K + 1)), c3 = _arb_vec_init(4 * (K + 1));
    arb_ptr dc = _arb_vec_init(16 * (K + 1)), dh = _arb_vec_init(16 * (K + 1));
    arb_struct s[4], s2[4], hb[4], g[2], H[3];
    arb_t u, v;
    arb_init(u);
    arb_init(v);
    for (int i = 0; i < 4; i++)
    {
        arb_init(s + i); arb_init(s2 + i); arb_init(hb + i);
    }
    arb_init(g + 0); arb_init(g + 1);
    for (int i = 0; i < 3; i++)
        arb_init(H + i);
    long checked = 0;
    for (long it = 0; it < TEST_ITERS(40); it++)
    {
        double d[4] = { rnd(st, -6, 6), rnd(st, -5, 5), rnd(st, -2, 2), rnd(st, -2, 2) };
        if (!model_d_in_domain(Md, d[0], d[1]) || !model_d_in_domain(Md, d[0] + 1e-3, d[1] + 1e-3))
            continue;
        for (int i = 0; i < 4; i++)
            arb_set_d(s + i, d[i]);
        TEST_CHECK(dyn_valid_c1_taylor(c, dc, C, s, K), "c1 series refused (%g, %g)", d[0], d[1]);
        TEST_CHECK(dyn_valid_taylor(c2, M, s, K, prec), "series refused");
        for (long q = 0; q < 4 * (K + 1); q++)
            TEST_CHECK(arb_overlaps(c + q, c2 + q), "value %ld differs at (%g, %g, %g, %g)", q, d[0], d[1], d[2], d[3]);
        /* order 1: d(x')/d(px) = 1/mu, d(px')/d(x) = -U_xx, ... */
        model_arb_eval(u, g, H, M, s + 0, s + 1, prec);
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
            {
                if (i < 2)
                {
                    if (j == i + 2)
                        arb_inv(v, M->mu, prec);
                    else
                        arb_zero(v);
                }
                else if (j < 2)
                    arb_neg(v, H + (i - 2) + j);  /* H = (Uxx, Uxy, Uyy) */
                else
                    arb_zero(v);
                TEST_CHECK(arb_overlaps(v, dc + (4 * i + j) * (K + 1) + 1),
                           "Jacobian (%d, %d) at (%g, %g)", i, j, d[0], d[1]);
            }
        /* mean value inclusion in every direction */
        for (int j = 0; j < 4; j++)
        {
            double h = 1e-3;
            for (int i = 0; i < 4; i++)
            {
                arb_set(s2 + i, s + i);
                arb_set(hb + i, s + i);
            }
            arb_set_d(u, h);
            arb_add(s2 + j, s + j, u, prec);
            arb_union(hb + j, s + j, s2 + j, prec);
            TEST_CHECK(dyn_valid_taylor(c3, M, s2, K, prec), "series refused");
            TEST_CHECK(dyn_valid_c1_taylor(NULL, dh, C, hb, K), "c1 series over the hull refused");
            for (int i = 0; i < 4; i++)
                for (slong k = 0; k <= K; k++)
                {
                    arb_sub(v, c3 + i * (K + 1) + k, c2 + i * (K + 1) + k, prec);
                    arb_set_d(u, h);
                    arb_mul(u, u, dh + (4 * i + j) * (K + 1) + k, prec);
                    TEST_CHECK(arb_overlaps(v, u), "mean value: component %d order %ld direction %d at (%g, %g, %g, %g)",
                               i, (long) k, j, d[0], d[1], d[2], d[3]);
                    checked++;
                }
        }
    }
    TEST_CHECK(checked > 1000, "only %ld inclusions checked", checked);
    printf("%ld mean-value inclusions checked\n", checked);
    /* a box meeting a disc is refused */
    arb_set_d(s + 0, 2.0);
    arb_set_d(s + 1, 0.0);
    TEST_CHECK(!dyn_valid_c1_taylor(c, dc, C, s, K), "a point in a disc accepted");
    dyn_valid_c1_free(C);
    _arb_vec_clear(c, 4 * (K + 1)); _arb_vec_clear(c2, 4 * (K + 1)); _arb_vec_clear(c3, 4 * (K + 1));
    _arb_vec_clear(dc, 16 * (K + 1)); _arb_vec_clear(dh, 16 * (K + 1));
    for (int i = 0; i < 4; i++)
    {
        arb_clear(s + i); arb_clear(s2 + i); arb_clear(hb + i);
    }
    arb_clear(g + 0); arb_clear(g + 1);
    for (int i = 0; i < 3; i++)
        arb_clear(H + i);
    arb_clear(u); arb_clear(v);
    model_arb_clear(M);
    foilx_params_clear(p);
    flint_randclear(st);
    return foilx_test_finish("t_dyn_valid_c1");
}
