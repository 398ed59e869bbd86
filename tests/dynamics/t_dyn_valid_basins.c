/* Certified basins (dyn_valid_basins.h): the certified labels against the
   floating-point basins (brute force, stride 1) wherever both decide, on small
   grids of Figs. 5 and 6; the exact pixel centres; the symmetries against
   runs without them; independence of the thread count; single pixels
   recomputed by dyn_valid_outcome. */
#include <math.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <flint/fmpq.h>
#include "harness.h"
#include "dyn_basins.h"
#include "dyn_valid_basins.h"

static void fp_basins(dyn_basins_t H, const foilx_params_t p, const dyn_basins_opts_t bo)
{
    model_d_t M;
    dyn_opts_t o;
    dyn_basins_opts_struct b = *bo;
    model_d_init(M, p);
    dyn_opts_init(o);
    b.stride = 1;
    b.early = 0;
    dyn_basins_init(H);
    TEST_CHECK(dyn_basins_compute(H, M, o, &b) == 0, "floating-point basins failed");
}

/* every pixel: certified labels equal the floating-point ones where both decide */
static void check_agree(const dyn_valid_basins_t B, const dyn_basins_t H, const dyn_basins_opts_t bo,
                        const char *what, double min_frac)
{
    long both = 0, cert = 0, dom = 0;
    for (int j = 0; j < bo->ny; j++)
        for (int i = 0; i < bo->nx; i++)
        {
            long k = (long) j * bo->nx + i;
            int l = B->label[k], h = H->label[k];
            TEST_CHECK((l == DYN_LABEL_FORBIDDEN) == (h == DYN_LABEL_FORBIDDEN),
                       "%s pixel (%d, %d): in-disc certified %d, floating point %d", what, i, j, l, h);
            if (l == DYN_LABEL_FORBIDDEN)
                continue;
            dom++;
            if (l <= DYN_VALID_ESCAPES)
            {
                cert++;
                TEST_CHECK(B->t_lo[k] <= B->t_hi[k], "%s pixel (%d, %d): time interval [%g, %g]", what, i, j,
                           B->t_lo[k], B->t_hi[k]);
                if (l == DYN_VALID_ESCAPES)
                    TEST_CHECK(B->r_esc[k] > 0, "%s pixel (%d, %d): escape without radius", what, i, j);
                else
                    TEST_CHECK(B->gap[k] > 0, "%s pixel (%d, %d): fall without annulus", what, i, j);
            }
            else
                TEST_CHECK(B->reason[k] != NULL, "%s pixel (%d, %d): undecided without a reason", what, i, j);
            if (l <= DYN_VALID_ESCAPES && h <= DYN_ESCAPES)
            {
                both++;
                TEST_CHECK(l == h, "%s pixel (%d, %d) at (%g, %g): certified %s, floating point %s", what, i, j,
                           dyn_basins_x(bo, i), dyn_basins_y(bo, j), dyn_valid_status_name(l),
                           dyn_outcome_name(h));
                /* a floating-point fall happens inside the certified contact-time interval
                   up to its event gap (d = R (1 + 1e-4) is reached a little earlier) */
                if (l != DYN_VALID_ESCAPES)
                    TEST_CHECK(H->time[k] <= B->t_hi[k] && H->time[k] >= B->t_lo[k] - 0.05,
                               "%s pixel (%d, %d): fp time %g, certified [%g, %g]", what, i, j, H->time[k],
                               B->t_lo[k], B->t_hi[k]);
            }
        }
    TEST_CHECK(B->ndomain == dom && B->ncert == cert, "%s: counts %ld/%ld, recounted %ld/%ld", what, B->ncert,
               B->ndomain, cert, dom);
    TEST_CHECK(cert >= min_frac * dom, "%s: only %ld of %ld certified", what, cert, dom);
    TEST_CHECK(B->hint_disagree == 0, "%s: %ld disagreements counted", what, B->hint_disagree);
    printf("%s: %ld of %ld certified, %ld compared with floating point, all agree\n", what, cert, dom, both);
}

static int same_grid(const dyn_valid_basins_t A, const dyn_valid_basins_t B)
{
    long N = (long) A->nx * A->ny;
    return memcmp(A->label, B->label, N) == 0;
}

int main(void)
{
    foilx_params_t p;
    dyn_basins_opts_t bo;
    dyn_valid_basins_opts_t vo;
    foilx_params_init(p);
    dyn_valid_basins_opts_init(vo);

    /* 1. the exact pixel centres */
    {
        dyn_basins_opts_init(bo);
        bo->nx = 7;
        bo->ny = 3;
        bo->xlo = -5;
        bo->xhi = 4.5;
        arb_struct s[4];
        fmpq_t q, t;
        fmpq_init(q);
        fmpq_init(t);
        for (int c = 0; c < 4; c++)
            arb_init(s + c);
        for (int i = 0; i < 7; i++)
        {
            dyn_valid_basins_initial(s, p, bo, i, 2, 64);
            /* x_i = -5 + (2i + 1) 9.5/14, y_2 = -4 + 5 * 8/6 */
            fmpq_set_si(q, 19 * (2 * i + 1), 28);
            fmpq_sub_si(q, q, 5);
            fmpq_set_si(t, 8, 3);
            TEST_CHECK(arb_contains_fmpq(s + 0, q) && arb_contains_fmpq(s + 1, t) && arb_is_zero(s + 2)
                       && arb_is_zero(s + 3) && mag_cmp_2exp_si(arb_radref(s + 0), -50) < 0,
                       "pixel (%d, 2): centre not enclosed", i);
        }
        /* aimed: |p| = V mu, p parallel to -z */
        bo->init = DYN_INIT_AIMED;
        bo->V = 1.5;
        dyn_valid_basins_initial(s, p, bo, 5, 0, 64);
        arb_t u;
        arb_init(u);
        arb_mul(u, s + 2, s + 2, 64);
        arb_addmul(u, s + 3, s + 3, 64);
        arb_sqrt(u, u, 64);
        /* mu = m rho/(1 + rho) ... taken from the model: compare with V mu */
        model_arb_t M;
        model_arb_init(M, p, 64);
        arb_t w;
        arb_init(w);
        arb_mul_ui(w, M->mu, 3, 64);
        arb_mul_2exp_si(w, w, -1);
        TEST_CHECK(arb_overlaps(u, w) && arb_is_negative(s + 2) && arb_is_positive(s + 3),
                   "aimed momentum wrong");
        arb_clear(u);
        arb_clear(w);
        model_arb_clear(M);
        for (int c = 0; c < 4; c++)
            arb_clear(s + c);
        fmpq_clear(q);
        fmpq_clear(t);
    }

    /* 2. Fig. 5 on 14 x 12 (mirror symmetry on) against floating point */
    dyn_basins_opts_init(bo);
    bo->nx = 14;
    bo->ny = 12;
    {
        dyn_basins_t H;
        dyn_valid_basins_t B;
        fp_basins(H, p, bo);
        dyn_valid_basins_init(B);
        TEST_CHECK(dyn_valid_basins_compute(B, p, bo, vo, H->label) == 0, "compute failed");
        check_agree(B, H, bo, "Fig. 5 14 x 12", 0.95);
        TEST_CHECK(B->count[DYN_VALID_FALLS_LEFT] > 0 && B->count[DYN_VALID_FALLS_RIGHT] > 0,
                   "both basins expected");
        /* single pixels recomputed (incl. mirrored rows) */
        int pix[4][2] = { { 3, 1 }, { 3, 10 }, { 11, 5 }, { 12, 7 } };
        arb_struct s[4];
        for (int c = 0; c < 4; c++)
            arb_init(s + c);
        for (int q = 0; q < 4; q++)
        {
            int i = pix[q][0], j = pix[q][1];
            long k = (long) j * bo->nx + i;
            dyn_valid_result_t r;
            dyn_valid_result_init(r);
            dyn_valid_basins_initial(s, p, bo, i, j, 64);
            dyn_valid_opts_struct o = vo->v;
            int st = dyn_valid_outcome(r, p, s, &o);
            if (st <= DYN_VALID_ESCAPES)
                TEST_CHECK(st == B->label[k], "pixel (%d, %d): alone %d, in the grid %d", i, j, st, B->label[k]);
            dyn_valid_result_clear(r);
        }
        for (int c = 0; c < 4; c++)
            arb_clear(s + c);
        dyn_valid_basins_clear(B);
        dyn_basins_clear(H);
    }

    /* 3. symmetry off = on, 1 thread = 2 threads (Fig. 5, 8 x 6) */
    bo->nx = 8;
    bo->ny = 6;
    {
        dyn_valid_basins_t A, B;
        dyn_valid_basins_init(A);
        dyn_valid_basins_init(B);
        dyn_valid_basins_compute(A, p, bo, vo, NULL);
        bo->symmetry = 0;
#ifdef _OPENMP
        int nt = omp_get_max_threads();
        omp_set_num_threads(nt > 1 ? 1 : 2);
#endif
        dyn_valid_basins_compute(B, p, bo, vo, NULL);
#ifdef _OPENMP
        omp_set_num_threads(nt);
#endif
        TEST_CHECK(A->ncert >= A->ndomain - 2 && B->ncert >= B->ndomain - 2, "too few certified");
        for (long k = 0; k < 48; k++)
            if (A->label[k] <= DYN_VALID_ESCAPES && B->label[k] <= DYN_VALID_ESCAPES)
                TEST_CHECK(A->label[k] == B->label[k], "pixel %ld: with symmetry %d, without %d", k, A->label[k],
                           B->label[k]);
        bo->symmetry = 1;
        dyn_valid_basins_clear(A);
        dyn_valid_basins_compute(A, p, bo, vo, NULL);
        dyn_valid_basins_compute(B, p, bo, vo, NULL);
        TEST_CHECK(same_grid(A, B), "two runs differ");
        dyn_valid_basins_clear(A);
        dyn_valid_basins_clear(B);
    }

    /* 4. q1 = q2: x -> -x with the sources swapped, against no symmetry */
    {
        foilx_params_t pe;
        foilx_params_init(pe);
        foilx_params_set_str(pe, "q2", "5");
        dyn_valid_basins_t A, B;
        dyn_valid_basins_init(A);
        dyn_valid_basins_init(B);
        bo->nx = 6;
        bo->ny = 4;
        dyn_valid_basins_compute(A, pe, bo, vo, NULL);
        bo->symmetry = 0;
        dyn_valid_basins_compute(B, pe, bo, vo, NULL);
        bo->symmetry = 1;
        for (long k = 0; k < 24; k++)
            if (A->label[k] <= DYN_VALID_ESCAPES && B->label[k] <= DYN_VALID_ESCAPES)
                TEST_CHECK(A->label[k] == B->label[k], "q1 = q2, pixel %ld: with symmetry %d, without %d", k,
                           A->label[k], B->label[k]);
        TEST_CHECK(A->count[0] == A->count[1], "q1 = q2: left %ld, right %ld", A->count[0], A->count[1]);
        dyn_valid_basins_clear(A);
        dyn_valid_basins_clear(B);
        foilx_params_clear(pe);
    }

    /* 5. Fig. 6 (a = 1.5, aimed, V = 1.5) on 10 x 10 over [-6, 6]^2: escapes too */
    {
        foilx_params_t p6;
        foilx_params_init(p6);
        foilx_params_set_str(p6, "a", "1.5");
        dyn_basins_opts_init(bo);
        bo->nx = bo->ny = 10;
        bo->xlo = bo->ylo = -6;
        bo->xhi = bo->yhi = 6;
        bo->init = DYN_INIT_AIMED;
        bo->V = 1.5;
        dyn_basins_t H;
        dyn_valid_basins_t B;
        fp_basins(H, p6, bo);
        dyn_valid_basins_init(B);
        TEST_CHECK(dyn_valid_basins_compute(B, p6, bo, vo, H->label) == 0, "compute failed");
        check_agree(B, H, bo, "Fig. 6 10 x 10", 0.9);
        TEST_CHECK(B->count[DYN_VALID_ESCAPES] > 0, "escapes expected");
        dyn_valid_basins_clear(B);
        dyn_basins_clear(H);
        foilx_params_clear(p6);
    }

    /* 6. bad options */
    {
        char msg[128];
        vo->passes = 0;
        TEST_CHECK(!dyn_valid_basins_opts_validate(vo, msg, sizeof msg), "passes 0 accepted");
        dyn_valid_basins_t B;
        dyn_valid_basins_init(B);
        TEST_CHECK(dyn_valid_basins_compute(B, p, bo, vo, NULL) == -1, "bad options accepted");
    }
    foilx_params_clear(p);
    return foilx_test_finish("t_dyn_valid_basins");
}
