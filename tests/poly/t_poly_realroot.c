/* poly_realroot_isolate against Arb's complex root finder (the reference):
   same number of real roots, each reference root inside exactly one returned
   ball, balls disjoint and ascending, accuracy as requested; polynomials with
   rational roots (found exactly), a root at 0, clusters of close roots. */
#include <flint/flint.h>
#include <flint/fmpz_poly_factor.h>
#include <arb_fmpz_poly.h>
#include "harness.h"
#include "poly_realroot.h"

static void check(const fmpz_poly_t f, slong bits)
{
    slong d = fmpz_poly_degree(f), n, nref = 0;
    if (d < 1)
        return;
    arb_ptr r = _arb_vec_init(d);
    acb_ptr z = _acb_vec_init(d);
    n = poly_realroot_isolate(r, f, bits);
    arb_fmpz_poly_complex_roots(z, f, 0, 64);
    while (nref < d && acb_is_real(z + nref))
        nref++;
    char *s = fmpz_poly_get_str(f);
    TEST_CHECK(n == nref, "%ld real roots, reference %ld: f = %s", n, nref, s);
    for (slong i = 0; i < n && n == nref; i++)
    {
        TEST_CHECK(arb_overlaps(r + i, acb_realref(z + i)), "root %ld does not match the reference: f = %s", i, s);
        TEST_CHECK(i == 0 || arb_lt(r + i - 1, r + i), "roots %ld, %ld not disjoint ascending: f = %s", i - 1, i, s);
        TEST_CHECK(arb_rel_accuracy_bits(r + i) >= bits - 2 || arb_is_exact(r + i)
                   || mag_cmp_2exp_si(arb_radref(r + i), -bits) <= 0,
                   "root %ld: accuracy %ld bits < %ld: f = %s", i, arb_rel_accuracy_bits(r + i), bits, s);
    }
    flint_free(s);
    _arb_vec_clear(r, d);
    _acb_vec_clear(z, d);
}

int main(void)
{
    flint_rand_t st;
    fmpz_poly_t f, g, h;
    fmpz_poly_factor_t fac;
    flint_randinit(st);
    fmpz_poly_init(f); fmpz_poly_init(g); fmpz_poly_init(h);
    for (slong iter = 0; iter < TEST_ITERS(400); iter++)
    {
        slong bits = 16 + n_randint(st, 200);
        if (iter % 3 == 0)
        {
            /* a product of linear factors (q x - p) and random quadratics */
            fmpz_poly_one(f);
            for (slong k = 0; k < 1 + (slong) n_randint(st, 6); k++)
            {
                fmpz_poly_zero(g);
                fmpz_poly_set_coeff_si(g, 1, 1 + n_randint(st, 20));
                fmpz_poly_set_coeff_si(g, 0, (slong) n_randint(st, 41) - 20);
                fmpz_poly_mul(f, f, g);
            }
            if (n_randint(st, 2))
            {
                fmpz_poly_randtest(g, st, 3, 20);
                if (!fmpz_poly_is_zero(g))
                    fmpz_poly_mul(f, f, g);
            }
        }
        else if (iter % 3 == 1)
        {
            /* two close roots: (x - a/b)(x - a/b - 2^-e) times noise */
            slong e = 10 + n_randint(st, 120);
            fmpz_poly_zero(f);
            fmpz_poly_set_coeff_si(f, 1, 7);
            fmpz_poly_set_coeff_si(f, 0, -3);
            fmpz_poly_zero(g);
            fmpz_t t;
            fmpz_init(t);
            fmpz_one(t);
            fmpz_mul_2exp(t, t, e);
            fmpz_mul_si(t, t, 7);
            fmpz_poly_set_coeff_fmpz(g, 1, t);
            fmpz_one(t);
            fmpz_mul_2exp(t, t, e);
            fmpz_mul_si(t, t, -3);
            fmpz_sub_ui(t, t, 7);
            fmpz_poly_set_coeff_fmpz(g, 0, t);
            fmpz_poly_mul(f, f, g);
            fmpz_poly_randtest(g, st, 1 + n_randint(st, 6), 30);
            if (!fmpz_poly_is_zero(g))
                fmpz_poly_mul(f, f, g);
            if (n_randint(st, 3) == 0)
                fmpz_poly_shift_left(f, f, 1);
            fmpz_clear(t);
        }
        else
            fmpz_poly_randtest(f, st, 2 + n_randint(st, 14), 1 + n_randint(st, 80));
        /* squarefree parts */
        if (fmpz_poly_degree(f) < 1)
            continue;
        fmpz_poly_factor_init(fac);
        fmpz_poly_factor_squarefree(fac, f);
        for (slong i = 0; i < fac->num; i++)
            check(fac->p + i, bits);
        fmpz_poly_factor_clear(fac);
    }
    fmpz_poly_clear(f); fmpz_poly_clear(g); fmpz_poly_clear(h);
    flint_randclear(st);
    return foilx_test_finish("t_poly_realroot");
}
