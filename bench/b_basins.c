/* Benchmark of the basins of Fig. 5 (parameters (2.1), p = 0) and Fig. 6.
   Usage: b_basins [N [SAMPLES [fig5|fig6]]] (default 1000 10000 fig5).
   1. The N x N grid with the defaults of foilx basins (rk8pd, tolerances
      1e-12 at the production setting of `foilx basins`, coarse stride 8,
      halo 1, mirror symmetry): wall time, trajectories integrated, rate.
   2. Agreement with brute force at tight tolerance, on a random subsample of
      SAMPLES pixels (fixed seed): each sampled pixel is integrated on its own
      with epsabs = epsrel = 1e-14 and its outcome compared with the label
      of run 1 (inferred or integrated). Pixels inside a contact disc are not
      sampled. Prints the fraction of equal labels.
   3. Full brute force on a smaller grid (N3 x N3, default 200): every pixel
      integrated on its own at tolerance 1e-14 (stride 1, no symmetry, no
      early classification) against the defaults; fraction of equal labels.
   Usage: b_basins [N [SAMPLES [fig5|fig6 [N3]]]].
   Threads: OMP_NUM_THREADS (default: all cores). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <flint/flint.h>
#include <gsl/gsl_errno.h>
#include "dyn_basins.h"
#include "output.h"

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    int n = argc > 1 ? atoi(argv[1]) : 1000;
    long samples = argc > 2 ? atol(argv[2]) : 10000;
    int fig6 = argc > 3 && !strcmp(argv[3], "fig6");
    foilx_params_t p;
    model_d_t M;
    dyn_opts_t o, tight;
    dyn_basins_opts_t bo;
    dyn_basins_t B;
    foilx_params_init(p);
    if (fig6)
        fmpq_set_si(p->a, 3, 2);
    model_d_init(M, p);
    dyn_opts_init(o);
    o->tmax = fig6 ? 100 : 200;
    dyn_basins_opts_init(bo);
    bo->nx = bo->ny = n;
    if (fig6)
    {
        bo->init = DYN_INIT_AIMED;
        bo->V = 1.5;
        bo->xlo = -6; bo->xhi = 6; bo->ylo = -6; bo->yhi = 6;
    }
    dyn_basins_init(B);
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    if (dyn_basins_compute(B, M, o, bo) != 0)
    {
        fprintf(stderr, "b_basins: compute failed\n");
        return 1;
    }
    printf("b_basins %s: %d x %d grid [%g,%g]x[%g,%g], %d threads: %.2f s wall, %ld trajectories "
           "integrated (%.1f%% of %ld pixels), %.0f trajectories/s, max drift %.2e\n",
           fig6 ? "fig6" : "fig5", n, n, bo->xlo, bo->xhi, bo->ylo, bo->yhi, threads, B->seconds,
           B->ntraj, 100.0 * B->ntraj / ((double) n * n), (long) n * n, B->ntraj / B->seconds,
           B->max_drift);
    printf("  labels: left %ld, right %ld, escapes %ld, undecided %ld, failed %ld, in discs %ld; %ld decided early "
           "(capture annuli %g, %g for E <= %g)\n",
           B->count[0], B->count[1], B->count[2], B->count[3], B->count[4], B->count[5], B->nearly,
           B->early.ok[0] ? B->early.w[0] : 0.0, B->early.ok[1] ? B->early.w[1] : 0.0, B->early.E_max);

    /* Agreement on a subsample, brute force at tight tolerance. */
    dyn_opts_init(tight);
    tight->tmax = o->tmax;
    tight->epsabs = tight->epsrel = 1e-14;
    flint_rand_t st;
    flint_randinit(st);
    int *si = malloc(samples * sizeof(int)), *sj = malloc(samples * sizeof(int));
    long m = 0;
    while (m < samples)
    {
        int i = (int) n_randint(st, n), j = (int) n_randint(st, n);
        if (B->label[(long) j * n + i] == DYN_LABEL_FORBIDDEN)
            continue;
        si[m] = i;
        sj[m] = j;
        m++;
    }
    long agree = 0, agree_inferred = 0, inferred = 0;
    double t0 = foilx_wall_seconds();
#pragma omp parallel reduction(+:agree, agree_inferred, inferred)
    {
        dyn_integrator_t I;
        dyn_integrator_init(I, M, tight);
#pragma omp for schedule(dynamic, 8)
        for (long q = 0; q < m; q++)
        {
            double s0[4];
            dyn_result_t r;
            dyn_basins_initial(s0, M, bo, si[q], sj[q]);
            dyn_integrator_run(r, I, s0, NULL, NULL);
            long k = (long) sj[q] * n + si[q];
            int eq = B->label[k] == (int) r->outcome;
            agree += eq;
            if (!B->integrated[k])
            {
                inferred++;
                agree_inferred += eq;
            }
        }
        dyn_integrator_clear(I);
    }
    printf("  agreement with brute force at tolerance 1e-14 on %ld random pixels: %.4f%% "
           "(%ld differ; of the %ld sampled pixels whose label was inferred by refinement, %ld differ) [%.1f s]\n",
           m, 100.0 * agree / m, m - agree, inferred, inferred - agree_inferred,
           foilx_wall_seconds() - t0);
    free(si);
    free(sj);

    /* 3. Full brute force on a smaller grid. */
    int n3 = argc > 4 ? atoi(argv[4]) : 200;
    if (n3 > 0)
    {
        dyn_basins_opts_t b3;
        dyn_basins_t D1, D2;
        *b3 = *bo;
        b3->nx = b3->ny = n3;
        b3->progress = 0;
        dyn_basins_init(D1);
        dyn_basins_init(D2);
        dyn_basins_compute(D1, M, o, b3);
        b3->stride = 1; b3->symmetry = 0; b3->early = 0;
        dyn_basins_compute(D2, M, tight, b3);
        long eq = 0, N3 = (long) n3 * n3, phys = 0;
        for (long k = 0; k < N3; k++)
            if (D2->label[k] != DYN_LABEL_FORBIDDEN)
            {
                phys++;
                eq += D1->label[k] == D2->label[k];
            }
        printf("  full brute force %d x %d at tolerance 1e-14 (%ld trajectories, %.1f s) vs defaults (%.2f s): "
               "%.4f%% of %ld physical pixels equal (%ld differ)\n", n3, n3, D2->ntraj, D2->seconds, D1->seconds,
               100.0 * eq / phys, phys, phys - eq);
        dyn_basins_clear(D1);
        dyn_basins_clear(D2);
    }
    flint_randclear(st);
    dyn_basins_clear(B);
    foilx_params_clear(p);
    flint_cleanup();
    return 0;
}
