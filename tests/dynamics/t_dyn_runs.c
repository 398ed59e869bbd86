/* dyn_runs: the runs of a batch do not depend on how it is split. A
   dyn_runs_fn that cuts each batch into random pieces (fixed seed) and runs
   them in reverse order, each piece through dyn_runs_local with its own
   integrators, gives dyn_basins_compute and dyn_scatter_compute exactly the
   labels, times, angles and sums of their own OpenMP loop (as MPI ranks
   would); and dyn_runs_local agrees with dyn_integrator_run run by run. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "harness.h"
#include "dyn_basins.h"
#include "dyn_scatter.h"

typedef struct
{
    unsigned long long seed;
    long calls, pieces;
}
split_data;

static unsigned long long next(unsigned long long *s)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return *s >> 33;
}

static int split_runs(void *data, dyn_result_struct *res, const model_d_struct *M, const dyn_opts_struct *o,
                      const double *s, long n)
{
    split_data *D = data;
    D->calls++;
    long cut[64], m = 0;
    cut[m++] = n;
    for (long e = n; e > 0 && m < 63;)
    {
        e -= 1 + (long) (next(&D->seed) % 17);
        cut[m++] = e > 0 ? e : 0;
        if (e <= 0)
            break;
    }
    if (cut[m - 1] != 0)
        cut[m++] = 0;
    /* Pieces [cut[k+1], cut[k]) from the end of the batch to its start. */
    for (long k = 0; k + 1 < m; k++)
    {
        long a = cut[k + 1], b = cut[k];
        if (dyn_runs_local(NULL, res + a, M, o, s + 4 * a, b - a) != 0)
            return -1;
        D->pieces++;
    }
    return 0;
}

int main(void)
{
    gsl_set_error_handler_off();
    foilx_params_t p;
    model_d_t M;
    dyn_opts_t o;
    foilx_params_init(p);
    foilx_params_set_str(p, "a", "3/2");
    model_d_init(M, p);
    dyn_opts_init(o);

    /* Basins: Fig. 6 starts, refinement and early annuli on. */
    dyn_basins_opts_t bo;
    dyn_basins_opts_init(bo);
    bo->nx = 40; bo->ny = 30; bo->stride = 4;
    bo->xlo = -6; bo->xhi = 6; bo->ylo = -6; bo->yhi = 6;
    bo->init = DYN_INIT_AIMED; bo->V = 1.5;
    dyn_basins_t B1, B2;
    dyn_basins_init(B1);
    dyn_basins_init(B2);
    TEST_CHECK(dyn_basins_compute(B1, M, o, bo) == 0, "basins, own loop");
    split_data D = { 20261216ULL, 0, 0 };
    bo->runs = split_runs;
    bo->runs_data = &D;
    TEST_CHECK(dyn_basins_compute(B2, M, o, bo) == 0, "basins, split runs");
    TEST_CHECK(D.calls == 3, "one call per level (stride 4, 2, 1): %ld", D.calls);
    TEST_CHECK(D.pieces > D.calls, "batches were split: %ld pieces", D.pieces);
    long N = (long) bo->nx * bo->ny, diff = 0;
    for (long k = 0; k < N && B1->label && B2->label; k++)
        diff += B1->label[k] != B2->label[k] || B1->integrated[k] != B2->integrated[k]
             || memcmp(B1->time + k, B2->time + k, sizeof(float)) != 0;
    TEST_CHECK(diff == 0, "%ld pixels differ between the own loop and the split runs", diff);
    TEST_CHECK(B1->ntraj == B2->ntraj && B1->nsteps == B2->nsteps && B1->nearly == B2->nearly
               && B1->max_drift == B2->max_drift, "sums: %ld/%ld trajectories, %ld/%ld steps, drift %g/%g",
               B1->ntraj, B2->ntraj, B1->nsteps, B2->nsteps, B1->max_drift, B2->max_drift);
    TEST_CHECK(B1->count[DYN_ESCAPES] > 0 && B1->count[DYN_FALLS_LEFT] > 0, "a grid with escapes and falls");
    dyn_basins_clear(B1);
    dyn_basins_clear(B2);

    /* Scattering runs. */
    dyn_scatter_opts_t so;
    dyn_scatter_opts_init(so);
    so->n = 150;
    so->E = 2;
    o->r_far = 300;
    o->tmax = 2000;
    dyn_scatter_t S1, S2;
    dyn_scatter_init(S1);
    dyn_scatter_init(S2);
    TEST_CHECK(dyn_scatter_compute(S1, M, o, so) == 0, "scatter, own loop");
    so->runs = split_runs;
    so->runs_data = &D;
    D.calls = D.pieces = 0;
    TEST_CHECK(dyn_scatter_compute(S2, M, o, so) == 0, "scatter, split runs");
    TEST_CHECK(D.calls == 1 && D.pieces > 1, "%ld calls, %ld pieces", D.calls, D.pieces);
    long sd = 0, nfall = 0;
    for (long k = 0; k < so->n && S1->outcome && S2->outcome; k++)
    {
        sd += S1->outcome[k] != S2->outcome[k] || memcmp(S1->t + k, S2->t + k, sizeof(double))
            || memcmp(S1->theta + k, S2->theta + k, sizeof(double)) || memcmp(S1->b1 + k, S2->b1 + k, sizeof(double))
            || memcmp(S1->drift + k, S2->drift + k, sizeof(double));
        nfall += S1->outcome[k] == DYN_FALLS_LEFT || S1->outcome[k] == DYN_FALLS_RIGHT;
    }
    TEST_CHECK(sd == 0, "%ld runs differ", sd);
    TEST_CHECK(nfall > 0 && nfall < so->n, "falls and escapes among the runs: %ld falls", nfall);
    TEST_CHECK(S1->nsteps == S2->nsteps && S1->nearly == S2->nearly && S1->max_drift == S2->max_drift,
               "scatter sums");

    /* dyn_runs_local against dyn_integrator_run, one by one. */
    {
        double s[4 * 5];
        dyn_result_struct res[5];
        for (int k = 0; k < 5; k++)
            dyn_scatter_initial(s + 4 * k, M, 2, -4 + 2 * k, -30);
        TEST_CHECK(dyn_runs_local(NULL, res, M, o, s, 5) == 0, "runs_local");
        dyn_integrator_t I;
        TEST_CHECK(dyn_integrator_init(I, M, o) == 0, "integrator");
        for (int k = 0; k < 5; k++)
        {
            dyn_result_t r;
            dyn_integrator_run(r, I, s + 4 * k, NULL, NULL);
            TEST_CHECK(r->outcome == res[k].outcome && r->t == res[k].t && r->nsteps == res[k].nsteps
                       && !memcmp(r->s, res[k].s, sizeof r->s), "run %d: outcome %d/%d, t %.17g/%.17g", k,
                       r->outcome, res[k].outcome, r->t, res[k].t);
        }
        dyn_integrator_clear(I);
        TEST_CHECK(dyn_runs_local(NULL, res, M, o, s, 0) == 0, "an empty batch");
    }
    dyn_scatter_clear(S1);
    dyn_scatter_clear(S2);
    foilx_params_clear(p);
    return foilx_test_finish("t_dyn_runs");
}
