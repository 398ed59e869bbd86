/* The bifurcation table on (lo, infinity): the Fujiwara root bound bounds
   every complex root (random integer polynomials, fixed seed; tight on a
   linear factor); the tables of several (q1, q2) are certified to infinity;
   their critical values below 5 are those of the finite table (0, 5); the
   certified count at large rationals a (independent counts, far beyond the
   last critical value and the root bound) equals the last cell's count; a
   range starting beyond the last critical value has one cell. */
#include "harness.h"
#include "cont_bif.h"
#include <arb_fmpz_poly.h>
#include <acb.h>

static void check_root_bound(flint_rand_t st)
{
    fmpz_poly_t f;
    fmpq_t B;
    arb_t b, t;
    fmpz_poly_init(f);
    fmpq_init(B);
    arb_init(b); arb_init(t);
    for (int it = 0; it < TEST_ITERS(200); it++)
    {
        slong d = 1 + (slong) n_randint(st, 12);
        do
            fmpz_poly_randtest(f, st, d + 1, 1 + n_randint(st, 30));
        while (fmpz_poly_degree(f) < 1 || !fmpz_poly_is_squarefree(f));   /* complex_roots needs square-free */
        d = fmpz_poly_degree(f);
        bif_root_bound(B, f);
        arb_set_fmpq(b, B, 128);
        acb_ptr z = _acb_vec_init(d);
        arb_fmpz_poly_complex_roots(z, f, 0, 128);
        for (slong k = 0; k < d; k++)
        {
            acb_abs(t, z + k, 128);
            TEST_CHECK(arb_le(t, b), "iteration %d: root %ld of %s has modulus above the bound %s", it, (long) k,
                       fmpz_poly_get_str_pretty(f, "a"), fmpq_get_str(NULL, 10, B));
        }
        _acb_vec_clear(z, d);
    }
    /* 2 a - 6: Fujiwara gives exactly 3, rounded up by at most 1/16 */
    fmpz_poly_zero(f);
    fmpz_poly_set_coeff_si(f, 0, -6);
    fmpz_poly_set_coeff_si(f, 1, 2);
    bif_root_bound(B, f);
    TEST_CHECK(fmpq_cmp_si(B, 3) >= 0 && fmpq_get_d(B) <= 3.0 * 17 / 16, "bound of 2a - 6: %s", fmpq_get_str(NULL, 10, B));
    fmpz_poly_clear(f);
    fmpq_clear(B);
    arb_clear(b); arb_clear(t);
}

static slong total(const bif_count_struct *c)
{
    return c->n_axis + c->n_off;
}

static void check_table(const char *q1, const char *q2)
{
    foilx_params_t p;
    bif_opts_t o, of;
    bif_table_t T, Tf;
    foilx_params_init(p);
    foilx_params_set_str(p, "q1", q1);
    foilx_params_set_str(p, "q2", q2);
    bif_opts_init(o);
    bif_opts_init(of);
    of->hi_inf = 0;   /* (0, 5) */
    bif_table_init(T);
    bif_table_init(Tf);
    TEST_CHECK(o->hi_inf, "the default range is not unbounded");
    TEST_CHECK(bif_table_compute(T, p, o) == BIF_OK && T->tail_proven, "(%s, %s) to infinity: %s / %s", q1, q2,
               T->reason, T->tail_text);
    TEST_CHECK(bif_table_compute(Tf, p, of) == BIF_OK, "(%s, %s) on (0, 5): %s", q1, q2, Tf->reason);
    /* the finite table is the part below 5 of the unbounded one */
    slong nb = 0;
    for (slong i = 0; i < T->ncrit; i++)
        if (fmpq_cmp_si(T->crit[i].hi, 5) < 0)
        {
            TEST_CHECK(nb < Tf->ncrit && fmpz_poly_equal(T->crit[i].poly, Tf->crit[nb].poly)
                           && arb_overlaps(T->crit[i].value, Tf->crit[nb].value),
                       "(%s, %s): critical value %ld differs from the finite table's", q1, q2, (long) i + 1);
            nb++;
        }
    TEST_CHECK(nb == Tf->ncrit, "(%s, %s): %ld critical values below 5, the finite table has %ld", q1, q2, (long) nb,
               (long) Tf->ncrit);
    /* every critical value lies below the root bound */
    for (slong i = 0; i < T->ncrit; i++)
        TEST_CHECK(fmpq_cmp(T->crit[i].hi, T->root_bound) <= 0, "(%s, %s): c%ld beyond the root bound", q1, q2, (long) i + 1);
    /* far out in the last cell: certified counts (this module's boxes and the
       core's enumeration) equal the witness count */
    bif_system_t S;
    bif_system_init(S, p);
    const bif_count_struct *last = &T->cell[T->ncrit].count;
    const slong far[4] = { 7, 40, 1000, 123457 };
    for (int k = 0; k < 4; k++)
    {
        fmpq_t a;
        fmpq_init(a);
        fmpq_mul_si(a, T->root_bound, far[k]);
        fmpq_add_si(a, a, 1);
        fmpq_div_fmpz(a, a, (fmpz[]) { 3 });
        if (fmpq_cmp(a, T->root_bound) < 0)
            fmpq_add(a, a, T->root_bound);
        bif_count_struct c;
        bif_count_at(&c, S, a, p);
        TEST_CHECK(c.status == BIF_OK && c.own_certified && c.core_certified && total(&c) == total(last)
                       && c.n_core == total(last) && c.n_saddle == last->n_saddle && c.n_max == last->n_max,
                   "(%s, %s) at a = %s: %ld (own %d, core %ld %d), last cell %ld", q1, q2, fmpq_get_str(NULL, 10, a),
                   (long) total(&c), c.own_certified, (long) c.n_core, c.core_certified, (long) total(last));
        fmpq_clear(a);
    }
    bif_system_clear(S);
    /* a range starting at the last critical value's upper end: one cell */
    if (T->ncrit > 0)
    {
        bif_table_t T1;
        bif_table_init(T1);
        fmpq_set(o->lo, T->crit[T->ncrit - 1].hi);
        TEST_CHECK(bif_table_compute(T1, p, o) == BIF_OK && T1->ncrit == 0 && T1->ncell == 1
                       && total(&T1->cell[0].count) == total(last),
                   "(%s, %s) from the last value on: %ld values, count %ld", q1, q2, (long) T1->ncrit,
                   T1->ncell ? (long) total(&T1->cell[0].count) : -1L);
        bif_table_clear(T1);
    }
    bif_table_clear(T);
    bif_table_clear(Tf);
    bif_opts_clear(o);
    bif_opts_clear(of);
    foilx_params_clear(p);
}

int main(void)
{
    flint_rand_t st;
    flint_randinit(st);
    check_root_bound(st);
    flint_randclear(st);
    check_table("5", "1");
    check_table("1", "1");
    check_table("1", "-1");
    check_table("-2", "1");
    check_table("1", "0");
    return foilx_test_finish("t_bif_infinity");
}
