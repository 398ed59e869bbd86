/* model: jets against finite differences, balls at two precisions overlap and
   contain the double values, the symmetry x -> -x with q1 <-> q2, and the
   Hamiltonian right-hand side against -grad H. */
#include <math.h>
#include <flint/flint.h>
#include "harness.h"
#include "harness_params.h"
#include "model.h"

/* A random rational point outside both contact discs. */
static void random_point(fmpq_t x, fmpq_t y, const model_d_t M, flint_rand_t st)
{
    double span = 3 * (M->a + M->R) + 1;
    do {
        fmpq_set_si(x, (slong) n_randint(st, 2001) - 1000, 1000);
        fmpq_set_si(y, (slong) n_randint(st, 2001) - 1000, 1000);
        fmpz_mul_si(fmpq_numref(x), fmpq_numref(x), (slong) ceil(span));
        fmpz_mul_si(fmpq_numref(y), fmpq_numref(y), (slong) ceil(span));
        fmpq_canonicalise(x); fmpq_canonicalise(y);
    } while (!model_d_in_domain(M, fmpq_get_d(x), fmpq_get_d(y))
             || fabs(hypot(fmpq_get_d(x) + M->a, fmpq_get_d(y)) - M->R) < 0.05 * M->R
             || fabs(hypot(fmpq_get_d(x) - M->a, fmpq_get_d(y)) - M->R) < 0.05 * M->R);
}

int main(void)
{
    flint_rand_t st;
    foilx_params_t p;
    fmpq_t x, y;
    flint_randinit(st);
    foilx_params_init(p);
    fmpq_init(x); fmpq_init(y);

    for (long iter = 0; iter < TEST_ITERS(300); iter++)
    {
        model_d_t M;
        foilx_test_random_params(p, st);
        model_d_init(M, p);
        random_point(x, y, M, st);
        double x0 = fmpq_get_d(x), y0 = fmpq_get_d(y), U, g[2], h[3], gp[2], gm[2];
        model_d_eval(&U, g, h, M, x0, y0);
        char *px = fmpq_get_str(NULL, 10, x), *py = fmpq_get_str(NULL, 10, y);
        char *pa = fmpq_get_str(NULL, 10, p->a), *p1 = fmpq_get_str(NULL, 10, p->q1);
        char *p2 = fmpq_get_str(NULL, 10, p->q2), *pR = fmpq_get_str(NULL, 10, p->R);

        /* central differences of U and of grad U */
        double e = 1e-5 * (1 + fabs(x0) + fabs(y0));
        double fdx = (model_d_U(M, x0 + e, y0) - model_d_U(M, x0 - e, y0)) / (2 * e);
        double fdy = (model_d_U(M, x0, y0 + e) - model_d_U(M, x0, y0 - e)) / (2 * e);
        double scale = fabs(U) + fabs(g[0]) + fabs(g[1]) + 1e-300;
        TEST_CHECK(fabs(fdx - g[0]) <= 1e-5 * scale + 1e-9 && fabs(fdy - g[1]) <= 1e-5 * scale + 1e-9,
                   "grad: a=%s q1=%s q2=%s R=%s at (%s,%s): jet (%g,%g) fd (%g,%g)",
                   pa, p1, p2, pR, px, py, g[0], g[1], fdx, fdy);
        model_d_eval(NULL, gp, NULL, M, x0 + e, y0);
        model_d_eval(NULL, gm, NULL, M, x0 - e, y0);
        double hs = fabs(h[0]) + fabs(h[1]) + fabs(h[2]) + 1e-300;
        TEST_CHECK(fabs((gp[0] - gm[0]) / (2 * e) - h[0]) <= 1e-4 * hs + 1e-9
                   && fabs((gp[1] - gm[1]) / (2 * e) - h[1]) <= 1e-4 * hs + 1e-9,
                   "hess: a=%s q1=%s q2=%s R=%s at (%s,%s)", pa, p1, p2, pR, px, py);

        /* balls: two precisions overlap, contain the double results */
        model_arb_t A, B;
        arb_struct va[6], vb[6];
        arb_t bx, by;
        for (int i = 0; i < 6; i++) { arb_init(va + i); arb_init(vb + i); }
        arb_init(bx); arb_init(by);
        model_arb_init(A, p, 64);
        model_arb_init(B, p, 256);
        arb_set_fmpq(bx, x, 64); arb_set_fmpq(by, y, 64);
        model_arb_eval(va + 0, va + 1, va + 3, A, bx, by, 64);
        arb_set_fmpq(bx, x, 256); arb_set_fmpq(by, y, 256);
        model_arb_eval(vb + 0, vb + 1, vb + 3, B, bx, by, 256);
        double dv[6] = { U, g[0], g[1], h[0], h[1], h[2] };
        for (int i = 0; i < 6; i++)
        {
            TEST_CHECK(arb_is_finite(va + i) && arb_overlaps(va + i, vb + i),
                       "precision overlap, component %d: a=%s q1=%s q2=%s R=%s at (%s,%s)",
                       i, pa, p1, p2, pR, px, py);
            double mid = arf_get_d(arb_midref(vb + i), ARF_RND_NEAR);
            TEST_CHECK(fabs(mid - dv[i]) <= 1e-8 * (fabs(mid) + 1e-300) + 1e-12,
                       "double vs ball, component %d: %.17g vs %.17g (a=%s q1=%s q2=%s R=%s at (%s,%s))",
                       i, dv[i], mid, pa, p1, p2, pR, px, py);
        }
        TEST_CHECK(model_arb_box_in_domain(B, bx, by, 256), "domain predicate at (%s,%s)", px, py);

        /* mirror: U(x, y; q1, q2) = U(-x, y; q2, q1) = U(x, -y; q1, q2) */
        {
            foilx_params_t pm;
            model_d_t Mm;
            foilx_params_init(pm);
            foilx_params_set(pm, p);
            fmpq_swap(pm->q1, pm->q2);
            model_d_init(Mm, pm);
            double Um, gm2[2];
            model_d_eval(&Um, gm2, NULL, Mm, -x0, y0);
            TEST_CHECK(fabs(Um - U) <= 1e-12 * (fabs(U) + 1e-300) + 1e-300 && fabs(gm2[0] + g[0]) <= 1e-10 * scale,
                       "mirror symmetry a=%s q1=%s q2=%s R=%s at (%s,%s)", pa, p1, p2, pR, px, py);
            TEST_CHECK(fabs(model_d_U(M, x0, -y0) - U) <= 1e-13 * fabs(U) + 1e-300,
                       "y -> -y symmetry at (%s,%s)", px, py);
            foilx_params_clear(pm);
        }

        /* (1.5): ds = (p/mu, -grad U) */
        {
            double s[4] = { x0, y0, 0.3, -0.7 }, ds[4];
            model_d_rhs(ds, M, s);
            TEST_CHECK(ds[0] == 0.3 / M->mu && ds[1] == -0.7 / M->mu && ds[2] == -g[0] && ds[3] == -g[1],
                       "rhs at (%s,%s)", px, py);
        }
        model_arb_clear(A); model_arb_clear(B);
        for (int i = 0; i < 6; i++) { arb_clear(va + i); arb_clear(vb + i); }
        arb_clear(bx); arb_clear(by);
        flint_free(px); flint_free(py); flint_free(pa); flint_free(p1); flint_free(p2); flint_free(pR);
    }

    /* An exact value: q1 = q2 = 1, a = 2, R = rho = 1 at the origin,
       U = (1/4pi) [2 ln(3/4) + ln(1 + (1 + 8)/16)] = (1/4pi) ln(9/16 * 25/16). */
    {
        model_arb_t A;
        arb_t U, z, ref, t;
        arb_init(U); arb_init(z); arb_init(ref); arb_init(t);
        foilx_params_set_str(p, "a", "2"); foilx_params_set_str(p, "q1", "1");
        foilx_params_set_str(p, "q2", "1"); foilx_params_set_str(p, "R", "1");
        foilx_params_set_str(p, "rho", "1");
        model_arb_init(A, p, 128);
        model_arb_eval(U, NULL, NULL, A, z, z, 128);
        arb_set_ui(ref, 225);
        arb_div_ui(ref, ref, 256, 128);
        arb_log(ref, ref, 128);
        arb_const_pi(t, 128);
        arb_mul_2exp_si(t, t, 2);
        arb_div(ref, ref, t, 128);
        TEST_CHECK(arb_overlaps(U, ref) && arb_rel_accuracy_bits(U) > 100, "U at origin");
        model_arb_clear(A);
        arb_clear(U); arb_clear(z); arb_clear(ref); arb_clear(t);
    }

    fmpq_clear(x); fmpq_clear(y);
    foilx_params_clear(p);
    flint_randclear(st);
    return foilx_test_finish("t_model");
}
