/* The certified bifurcation table: for q1 = q2 the critical values contain
   sqrt(2) R and sqrt(1 + sqrt(2)) R (computed here in ball arithmetic), the
   counts are 0 / 1 / 5 / 3 (a < R, R < a < sqrt2 R, then 5, then 3), the
   claim that all equilibria lie on the axes is proven; counts at random
   rationals inside each cell agree with the core's enumeration; for (5, 1)
   the continuation's fold and pitchfork lie in certified critical balls. */
#include <math.h>
#include "harness.h"
#include "cont_bif.h"
#include "cont.h"

static int contains_d(const arb_t x, double v, double tol)
{
    return fabs(arf_get_d(arb_midref(x), ARF_RND_NEAR) - v) <= tol;
}

static slong cell_count_at(const bif_table_t T, double a)
{
    for (slong i = 0; i < T->ncell; i++)
    {
        double l = i == 0 ? -1 : arf_get_d(arb_midref(T->crit[i - 1].value), ARF_RND_NEAR);
        double u = i == T->ncrit ? 1e300 : arf_get_d(arb_midref(T->crit[i].value), ARF_RND_NEAR);
        if (a > l && a < u)
            return T->cell[i].count.n_axis + T->cell[i].count.n_off;
    }
    return -1;
}

static void check_equal(const char *Rs, slong Rn, slong Rd)
{
    foilx_params_t p;
    bif_table_t T;
    bif_opts_t o;
    foilx_params_init(p);
    foilx_params_set_str(p, "q1", "1");
    foilx_params_set_str(p, "q2", "1");
    foilx_params_set_str(p, "R", Rs);
    bif_opts_init(o);
    bif_table_init(T);
    TEST_CHECK(bif_table_compute(T, p, o) == BIF_OK, "R=%s: %s", Rs, T->reason);
    arb_t s2, s12, R;
    arb_init(s2); arb_init(s12); arb_init(R);
    arb_set_si(R, Rn);
    arb_div_si(R, R, Rd, 128);
    arb_sqrt_ui(s2, 2, 128);
    arb_add_ui(s12, s2, 1, 128);
    arb_sqrt(s12, s12, 128);
    arb_mul(s2, s2, R, 128);
    arb_mul(s12, s12, R, 128);
    int f2 = 0, f12 = 0, fR = 0;
    for (slong i = 0; i < T->ncrit; i++)
    {
        f2 |= arb_overlaps(T->crit[i].value, s2);
        f12 |= arb_overlaps(T->crit[i].value, s12);
        fR |= arb_overlaps(T->crit[i].value, R);
        TEST_CHECK(arb_rel_accuracy_bits(T->crit[i].value) > 60, "c%ld not accurate", (long) i + 1);
    }
    TEST_CHECK(f2 && f12 && fR, "R=%s: sqrt2 R %d, sqrt(1+sqrt2) R %d, R %d among the critical values", Rs, f2, f12, fR);
    double r = (double) Rn / Rd;
    TEST_CHECK(cell_count_at(T, 0.9 * r) == 0, "R=%s: count below R is %ld", Rs, cell_count_at(T, 0.9 * r));
    TEST_CHECK(cell_count_at(T, 1.2 * r) == 1, "R=%s: count at 1.2R is %ld", Rs, cell_count_at(T, 1.2 * r));
    TEST_CHECK(cell_count_at(T, 1.5 * r) == 5, "R=%s: count at 1.5R is %ld", Rs, cell_count_at(T, 1.5 * r));
    TEST_CHECK(cell_count_at(T, 2.0 * r) == 3, "R=%s: count at 2R is %ld", Rs, cell_count_at(T, 2.0 * r));
    TEST_CHECK(T->claim_checked && T->claim_proven, "R=%s: claim not proven: %s", Rs, T->claim_text);
    for (slong i = 0; i < T->ncell; i++)
    {
        const bif_count_struct *c = &T->cell[i].count;
        TEST_CHECK(c->own_certified && c->core_certified && c->n_core == c->n_axis + c->n_off,
                   "R=%s cell %ld: own %d core %d counts %ld vs %ld", Rs, (long) i, c->own_certified,
                   c->core_certified, (long) (c->n_axis + c->n_off), (long) c->n_core);
        TEST_CHECK(c->n_off == c->n_off_x0, "R=%s cell %ld: off-axis equilibria off x = 0", Rs, (long) i);
    }
    arb_clear(s2); arb_clear(s12); arb_clear(R);
    bif_table_clear(T);
    bif_opts_clear(o);
    foilx_params_clear(p);
}

int main(void)
{
    check_equal("1", 1, 1);
    check_equal("3/2", 3, 2);

    /* (5, 1): random rationals inside each cell; the continuation's special points */
    foilx_params_t p;
    bif_table_t T;
    bif_opts_t o;
    flint_rand_t st;
    flint_randinit(st);
    foilx_params_init(p);
    bif_opts_init(o);
    bif_table_init(T);
    TEST_CHECK(bif_table_compute(T, p, o) == BIF_OK, "(5,1): %s", T->reason);
    bif_system_t S;
    bif_system_init(S, p);
    for (slong i = 0; i < T->ncell; i++)
    {
        if (i == 0 || i == T->ncrit)
            continue;
        for (int k = 0; k < TEST_ITERS(1); k++)
        {
            /* a rational strictly inside (hi of c_i, lo of c_{i+1}) */
            fmpq_t w, d;
            fmpq_init(w); fmpq_init(d);
            fmpq_sub(d, T->crit[i].lo, T->crit[i - 1].hi);
            fmpq_mul_ui(d, d, 1 + n_randint(st, 99));
            fmpq_div_fmpz(d, d, (fmpz[]) { 100 });
            fmpq_add(w, T->crit[i - 1].hi, d);
            bif_count_struct c;
            bif_count_at(&c, S, w, p);
            TEST_CHECK(c.own_certified && c.core_certified && c.n_core == c.n_axis + c.n_off
                           && c.n_core == T->cell[i].count.n_core,
                       "(5,1) cell %ld at a=%s: own %ld, core %ld, witness %ld", (long) i, fmpq_get_str(NULL, 10, w),
                       (long) (c.n_axis + c.n_off), (long) c.n_core, (long) T->cell[i].count.n_core);
            fmpq_clear(w); fmpq_clear(d);
        }
    }
    bif_system_clear(S);
    cont_result_t r;
    cont_opts_t co;
    model_d_t M;
    model_d_init(M, p);
    cont_opts_init(co);
    co->lo = 1.01;
    co->hi = 3;
    cont_result_init(r);
    cont_d_run(r, M, NULL, 0, 0, co);
    int nsp = 0;
    for (slong i = 0; i < r->nspecial; i++)
    {
        const cont_special_struct *s = r->sp + i;
        if (s->kind != CONT_SP_FOLD && s->kind != CONT_SP_PITCHFORK_Y)
            continue;
        nsp++;
        int hit = 0;
        for (slong j = 0; j < T->ncrit; j++)
            hit |= contains_d(T->crit[j].value, s->lambda, 1e-12);
        TEST_CHECK(hit, "(5,1): %s at a=%.17g is not a certified critical value", cont_special_kind_name(s->kind), s->lambda);
    }
    TEST_CHECK(nsp == 3, "(5,1): %d folds/pitchforks (expected 2 folds and 1 pitchfork)", nsp);
    cont_result_clear(r);
    bif_table_clear(T);
    bif_opts_clear(o);
    foilx_params_clear(p);
    flint_randclear(st);

    /* other intensities: every fold/pitchfork met by the continuation is a
       certified critical value, and the continuation's number of branches at
       each witness equals the certified count */
    const char *q1s[3] = { "2", "1/3", "-2" };
    for (int k = 0; k < 3; k++)
    {
        foilx_params_init(p);
        foilx_params_set_str(p, "q1", q1s[k]);
        bif_opts_init(o);
        bif_table_init(T);
        TEST_CHECK(bif_table_compute(T, p, o) == BIF_OK, "q1=%s: %s", q1s[k], T->reason);
        model_d_init(M, p);
        cont_opts_init(co);
        co->lo = 1.05;
        co->hi = 4.9;
        co->seed_samples = 5;
        cont_result_init(r);
        cont_d_run(r, M, NULL, 0, 0, co);
        for (slong i = 0; i < r->nspecial; i++)
        {
            const cont_special_struct *s = r->sp + i;
            if (s->kind != CONT_SP_FOLD && s->kind != CONT_SP_PITCHFORK_Y && s->kind != CONT_SP_BRANCH_POINT)
                continue;
            int hit = 0;
            for (slong j = 0; j < T->ncrit; j++)
                hit |= contains_d(T->crit[j].value, s->lambda, 1e-10);
            TEST_CHECK(hit, "q1=%s: %s at a=%.17g is not a certified critical value", q1s[k],
                       cont_special_kind_name(s->kind), s->lambda);
        }
        for (slong i = 0; i < T->ncell; i++)
        {
            double w = fmpq_get_d(T->cell[i].witness);
            if (w <= co->lo || w >= co->hi)
                continue;
            slong n = 0;
            for (slong b = 0; b < r->nbranch; b++)
                for (slong j = 0; j + 1 < r->br[b].n; j++)
                {
                    double l0 = r->br[b].pt[j].lambda, l1 = r->br[b].pt[j + 1].lambda;
                    n += (l0 - w) * (l1 - w) < 0;
                }
            slong cc = T->cell[i].count.n_axis + T->cell[i].count.n_off;
            TEST_CHECK(n == cc, "q1=%s: continuation has %ld equilibria at a=%g, certified %ld", q1s[k], (long) n, w, (long) cc);
        }
        cont_result_clear(r);
        bif_table_clear(T);
        bif_opts_clear(o);
        foilx_params_clear(p);
    }
    return foilx_test_finish("t_bif_table");
}
