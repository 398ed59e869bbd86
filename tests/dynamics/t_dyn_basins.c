/* dyn_basins and dyn_scatter: a brute-force grid without the symmetry is
   mirror-symmetric in y (the physics, not the code's shortcut); the refined
   grid with the symmetry agrees with it; for q1 = q2 the x-mirror swaps
   left and right; scattering far from the sources goes straight (theta ~ 0,
   b1 ~ b0) and is odd in b0 for q1 = q2; fall ranges; bad grids refused. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "harness.h"
#include "dyn_basins.h"
#include "dyn_scatter.h"

static int swapped(int a, int b)
{
    if (a == DYN_FALLS_LEFT) return b == DYN_FALLS_RIGHT;
    if (a == DYN_FALLS_RIGHT) return b == DYN_FALLS_LEFT;
    return a == b;
}

int main(void)
{
    gsl_set_error_handler_off();
    foilx_params_t p;
    model_d_t M;
    dyn_opts_t o;
    dyn_basins_opts_t bo;
    dyn_basins_t B1, B2;
    char msg[256];
    foilx_params_init(p);
    model_d_init(M, p);
    dyn_opts_init(o);
    dyn_basins_opts_init(bo);
    bo->nx = 48; bo->ny = 36; bo->progress = 0;
    bo->stride = 1; bo->symmetry = 0;
    dyn_basins_init(B1);
    dyn_basins_init(B2);
    TEST_CHECK(dyn_basins_compute(B1, M, o, bo) == 0, "brute force");
    int asym = 0;
    for (int j = 0; j < bo->ny; j++)
        for (int i = 0; i < bo->nx; i++)
            asym += B1->label[j * bo->nx + i] != B1->label[(bo->ny - 1 - j) * bo->nx + i];
    TEST_CHECK(asym == 0, "%d pixels differ from their y-mirror", asym);
    TEST_CHECK(B1->count[DYN_FALLS_LEFT] > 0 && B1->count[DYN_FALLS_RIGHT] > 0 && B1->count[DYN_LABEL_FORBIDDEN] > 0,
               "expected both basins and the discs: %ld %ld %ld", B1->count[0], B1->count[1], B1->count[5]);
    TEST_CHECK(B1->count[DYN_ESCAPES] == 0, "p = 0 has E < 0: nothing escapes (%ld)", B1->count[DYN_ESCAPES]);
    TEST_CHECK(B1->max_drift < 1e-9, "drift %.3e", B1->max_drift);
    bo->stride = 4; bo->symmetry = 1;
    TEST_CHECK(dyn_basins_compute(B2, M, o, bo) == 0, "refined");
    long diff = 0;
    for (long k = 0; k < (long) bo->nx * bo->ny; k++)
        diff += B1->label[k] != B2->label[k];
    TEST_CHECK(diff <= (long) bo->nx * bo->ny / 100, "refined differs from brute force at %ld pixels", diff);
    TEST_CHECK(B2->ntraj < B1->ntraj, "refinement integrated %ld >= %ld", B2->ntraj, B1->ntraj);

    /* Fig. 6-type run for q1 = q2: x-mirror swaps the sources. */
    foilx_params_set_str(p, "q1", "1");
    foilx_params_set_str(p, "a", "3/2");
    model_d_init(M, p);
    bo->stride = 1; bo->symmetry = 0; bo->init = DYN_INIT_AIMED; bo->V = 1;
    bo->xlo = -4; bo->xhi = 4; bo->ylo = -3; bo->yhi = 3; bo->nx = 40; bo->ny = 30;
    TEST_CHECK(dyn_basins_compute(B1, M, o, bo) == 0, "aimed");
    int bad = 0;
    for (int j = 0; j < bo->ny; j++)
        for (int i = 0; i < bo->nx; i++)
            bad += !swapped(B1->label[j * bo->nx + i], B1->label[j * bo->nx + bo->nx - 1 - i]);
    TEST_CHECK(bad == 0, "%d pixels are not the x-mirror (left <-> right) of their partner", bad);
    /* ... and the run using both mirror symmetries gives the same grid. */
    bo->symmetry = 1;
    TEST_CHECK(dyn_basins_compute(B2, M, o, bo) == 0, "aimed, symmetric");
    diff = 0;
    for (long k = 0; k < (long) bo->nx * bo->ny; k++)
        diff += B1->label[k] != B2->label[k];
    TEST_CHECK(diff <= (long) bo->nx * bo->ny / 200 && B2->ntraj * 3 < B1->ntraj,
               "with both symmetries: %ld pixels differ, %ld vs %ld trajectories", diff, B2->ntraj, B1->ntraj);

    /* Bad grids. */
    bo->nx = 0;
    TEST_CHECK(!dyn_basins_opts_validate(bo, msg, sizeof msg) && strstr(msg, "empty"), "empty grid: %s", msg);
    TEST_CHECK(dyn_basins_compute(B1, M, o, bo) == -1 && B1->label == NULL, "empty grid computed");
    bo->nx = 10; bo->stride = 3;
    TEST_CHECK(!dyn_basins_opts_validate(bo, msg, sizeof msg), "stride 3 accepted");
    dyn_basins_clear(B1);
    dyn_basins_clear(B2);

    /* Scattering, q1 = q2 = 1, a = 3/2. */
    dyn_scatter_opts_t so;
    dyn_scatter_t S;
    dyn_scatter_opts_init(so);
    dyn_scatter_init(S);
    so->progress = 0;
    so->E = 1;
    so->blo = -6; so->bhi = 6; so->n = 121;
    o->r_far = 300; o->tmax = 2000;
    TEST_CHECK(dyn_scatter_compute(S, M, o, so) == 0, "scatter");
    int odd = 1, nf = 0;
    for (long k = 0; k < so->n; k++)
    {
        long m = so->n - 1 - k;
        nf += S->outcome[k] <= DYN_FALLS_RIGHT;
        if (isfinite(S->theta[k]))
            odd &= isfinite(S->theta[m]) && fabs(S->theta[k] + S->theta[m]) < 1e-7 && fabs(S->b1[k] + S->b1[m]) < 1e-6;
        else
            odd &= !isfinite(S->theta[m]);
    }
    TEST_CHECK(odd, "theta, b1 not odd in b0 for q1 = q2");
    TEST_CHECK(nf > 0, "no run falls");
    long rg[16];
    long nr = dyn_scatter_fall_ranges(rg, 8, S);
    long covered = 0;
    for (long r = 0; r < nr && r < 8; r++)
        covered += rg[2 * r + 1] - rg[2 * r] + 1;
    TEST_CHECK(nr >= 1 && covered == nf, "fall ranges cover %ld of %d falls", covered, nf);
    so->blo = 60; so->bhi = 61; so->n = 3;
    TEST_CHECK(dyn_scatter_compute(S, M, o, so) == 0, "scatter far");
    for (long k = 0; k < so->n; k++)
        TEST_CHECK(S->outcome[k] == DYN_ESCAPES && fabs(S->theta[k]) < 1e-3 && fabs(S->b1[k] - S->b0[k]) < 1e-2,
                   "far run b0 = %g: theta %g, b1 %g", S->b0[k], S->theta[k], S->b1[k]);
    so->E = -1;
    TEST_CHECK(!dyn_scatter_opts_validate(so, msg, sizeof msg), "E < 0 accepted");
    dyn_scatter_clear(S);
    foilx_params_clear(p);
    return foilx_test_finish("t_dyn_basins");
}
