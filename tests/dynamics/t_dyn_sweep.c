/* dyn_sweep: fractions sum to 1; the mirror symmetry x -> -x for q1 = q2
   gives equal left and right fractions for rest starts on a grid symmetric
   in x (brute force, no shortcut, and with the shortcuts); the Wilson score
   interval against hand-computed values; the Monte Carlo starts depend on
   (seed, index) only; the units of a value add up whatever the blocks. */
#include <math.h>
#include <gsl/gsl_errno.h>
#include "harness.h"
#include "dyn_sweep.h"

static void check_sum(const dyn_sweep_count *c, const char *what)
{
    double f[4];
    dyn_sweep_fractions(f, c);
    TEST_CHECK(fabs(f[0] + f[1] + f[2] + f[3] - 1) < 1e-12, "%s: fractions sum to %.17g", what,
               f[0] + f[1] + f[2] + f[3]);
    TEST_CHECK(dyn_sweep_count_physical(c) > 0, "%s: no physical start", what);
}

static int value_counts(dyn_sweep_count *acc, const dyn_sweep_spec_t sp, const foilx_params_t p,
                        const dyn_opts_t o, const char *value)
{
    fmpq_t v;
    fmpq_init(v);
    foilx_rational_parse(v, value);
    dyn_sweep_count_zero(acc);
    int st = 0;
    for (int b = 0; b < sp->blocks && st == 0; b++)
    {
        dyn_sweep_count c;
        st = dyn_sweep_unit(&c, sp, p, o, v, b);
        dyn_sweep_count_add(acc, &c);
    }
    fmpq_clear(v);
    return st;
}

int main(void)
{
    gsl_set_error_handler_off();
    foilx_params_t p;
    dyn_opts_t o;
    dyn_sweep_spec_t sp;
    dyn_sweep_count c, c2;
    foilx_params_init(p);
    dyn_opts_init(o);

    /* Wilson score intervals, computed by hand from the formula
       (centre +- half-width, z = 1.959963984540054). */
    {
        double lo, hi;
        dyn_sweep_wilson(&lo, &hi, 7, 20, DYN_SWEEP_Z95);
        TEST_CHECK(fabs(lo - 0.181191824101082) < 1e-12 && fabs(hi - 0.567145723314764) < 1e-12,
                   "7/20: [%.15f, %.15f]", lo, hi);
        dyn_sweep_wilson(&lo, &hi, 0, 50, DYN_SWEEP_Z95);
        TEST_CHECK(lo == 0 && fabs(hi - 0.071347599133359) < 1e-12, "0/50: [%.15f, %.15f]", lo, hi);
        dyn_sweep_wilson(&lo, &hi, 123, 1000, DYN_SWEEP_Z95);
        TEST_CHECK(fabs(lo - 0.104074143251073) < 1e-12 && fabs(hi - 0.144811232647036) < 1e-12,
                   "123/1000: [%.15f, %.15f]", lo, hi);
        dyn_sweep_wilson(&lo, &hi, 50, 50, DYN_SWEEP_Z95);
        TEST_CHECK(hi == 1 && lo > 0.9 && lo < 1, "50/50: [%.15f, %.15f]", lo, hi);
        dyn_sweep_wilson(&lo, &hi, 0, 0, DYN_SWEEP_Z95);
        TEST_CHECK(lo == 0 && hi == 1, "0/0: [%g, %g]", lo, hi);
    }

    /* Counter-based samples: in [0, 1), reproducible, seed-dependent. */
    {
        double u[2], v[2], w[2];
        int ok = 1;
        for (long k = 0; k < 10000; k++)
        {
            dyn_sweep_uniform2(u, 3, k);
            ok &= u[0] >= 0 && u[0] < 1 && u[1] >= 0 && u[1] < 1;
        }
        dyn_sweep_uniform2(u, 3, 1234);
        dyn_sweep_uniform2(v, 3, 1234);
        dyn_sweep_uniform2(w, 4, 1234);
        TEST_CHECK(ok && u[0] == v[0] && u[1] == v[1] && u[0] != w[0], "uniform2");
    }

    /* Fractions sum to 1: grid of rest starts (Fig. 5, (2.1)), aimed, Monte Carlo. */
    dyn_sweep_spec_init(sp);
    sp->nx = 16;
    sp->ny = 12;
    sp->blocks = 3;
    TEST_CHECK(value_counts(&c, sp, p, o, "2") == 0, "rest grid unit failed");
    check_sum(&c, "rest grid a = 2");
    TEST_CHECK(c.count[0] + c.count[1] + c.count[2] + c.count[3] + c.count[4] + c.count[5] == 16 * 12,
               "every pixel counted once: %ld", c.count[0] + c.count[1] + c.count[2] + c.count[3] + c.count[4] + c.count[5]);
    TEST_CHECK(c.count[2] == 0, "no escape from rest for (2.1)");
    /* The same grid in one block (the sums do not depend on the blocks at stride 1 up to
       the pixel centres' rounding; the labels here are far from boundaries but allow 2). */
    sp->blocks = 1;
    TEST_CHECK(value_counts(&c2, sp, p, o, "2") == 0, "one block failed");
    TEST_CHECK(labs(c2.count[0] - c.count[0]) <= 2 && c2.count[5] == c.count[5],
               "blocks 1 vs 3: left %ld vs %ld", c2.count[0], c.count[0]);
    sp->blocks = 3;
    sp->starts = DYN_SWEEP_AIMED;
    sp->param = DYN_SWEEP_PARAM_V;
    sp->xlo = sp->ylo = -6;
    sp->xhi = sp->yhi = 6;
    TEST_CHECK(value_counts(&c, sp, p, o, "3/2") == 0, "aimed grid unit failed");
    check_sum(&c, "aimed grid V = 3/2");
    sp->samples = 150;
    sp->seed = 11;
    TEST_CHECK(value_counts(&c, sp, p, o, "3/2") == 0, "aimed Monte Carlo unit failed");
    check_sum(&c, "aimed Monte Carlo V = 3/2");
    TEST_CHECK(dyn_sweep_count_physical(&c) + c.count[5] == 150, "150 samples: %ld",
               dyn_sweep_count_physical(&c) + c.count[5]);
    /* Sample positions do not depend on the blocks: counts add up the same. */
    sp->blocks = 5;
    TEST_CHECK(value_counts(&c2, sp, p, o, "3/2") == 0, "aimed Monte Carlo, 5 blocks");
    for (int k = 0; k < 6; k++)
        TEST_CHECK(c.count[k] == c2.count[k], "MC blocks 3 vs 5: count[%d] %ld vs %ld", k, c.count[k], c2.count[k]);

    /* q1 = q2: x -> -x swaps the sources, so on a grid symmetric in x the
       left and right fractions of the rest starts are equal. Checked with
       every pixel integrated (no symmetry shortcut) and with the shortcuts. */
    dyn_sweep_spec_init(sp);
    sp->param = DYN_SWEEP_PARAM_Q2;
    sp->nx = 20;
    sp->ny = 10;
    sp->xlo = -5; sp->xhi = 5; sp->ylo = -3; sp->yhi = 3;
    sp->blocks = 2;
    for (int sym = 0; sym <= 1; sym++)
    {
        sp->symmetry = sym;
        TEST_CHECK(value_counts(&c, sp, p, o, "5") == 0, "q1 = q2 unit failed");
        check_sum(&c, "q1 = q2");
        TEST_CHECK(c.count[0] == c.count[1] && c.count[0] > 0,
                   "q1 = q2 = 5, symmetry %d: left %ld right %ld", sym, c.count[0], c.count[1]);
    }
    /* Monte Carlo under q1 = q2: the fractions agree within their intervals. */
    sp->samples = 400;
    sp->symmetry = 1;
    TEST_CHECK(value_counts(&c, sp, p, o, "5") == 0, "q1 = q2 Monte Carlo failed");
    {
        long n = dyn_sweep_count_physical(&c);
        double l0, h0, l1, h1;
        dyn_sweep_wilson(&l0, &h0, c.count[0], n, DYN_SWEEP_Z95);
        dyn_sweep_wilson(&l1, &h1, c.count[1], n, DYN_SWEEP_Z95);
        TEST_CHECK(l0 <= h1 && l1 <= h0, "q1 = q2 MC: left [%g, %g] right [%g, %g]", l0, h0, l1, h1);
    }

    /* Values that are not usable. */
    {
        char msg[256];
        fmpq_t v;
        fmpq_init(v);
        dyn_sweep_spec_init(sp);
        fmpq_set_si(v, -1, 1);
        TEST_CHECK(!dyn_sweep_value_check(sp, p, v, msg, sizeof msg), "a = -1 accepted");
        sp->param = DYN_SWEEP_PARAM_E;
        TEST_CHECK(!dyn_sweep_spec_validate(sp, msg, sizeof msg), "E with rest starts accepted");
        sp->starts = DYN_SWEEP_SCATTER;
        TEST_CHECK(dyn_sweep_spec_validate(sp, msg, sizeof msg), "E with scatter refused: %s", msg);
        TEST_CHECK(!dyn_sweep_value_check(sp, p, v, msg, sizeof msg), "E = -1 accepted");
        fmpq_clear(v);
    }
    foilx_params_clear(p);
    return foilx_test_finish("t_dyn_sweep");
}
