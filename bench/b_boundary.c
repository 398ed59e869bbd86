/* Benchmark of foilx boundary on Fig. 5 (parameters (2.1), p = 0, window
   [-5, 5] x [-4, 4], the paper's window as foilx reproduce draws it).
   Usage: b_boundary [HMAX [REPS]] (default 0.02 3).
   1. The traced curve at tol 1e-9 with the checks (the defaults of foilx
      boundary, --hmax HMAX): wall time on 1 thread and on all threads
      (OMP_NUM_THREADS, default all cores), REPS runs each, alternating;
      points, largest bracket width, points confirmed, trajectories.
   2. Determinism: the points of the 1-thread and the many-thread runs are
      bitwise equal.
   3. The trust scale: the same curve at tol 0 (bisection to double
      resolution, then back to the smallest bracket whose ends every check
      confirms): quantiles of the achieved widths. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <flint/flint.h>
#include <gsl/gsl_errno.h>
#include "dyn_boundary.h"
#include "output.h"

static int cmp(const void *a, const void *b)
{
    double x = *(const double *) a, y = *(const double *) b;
    return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    double hmax = argc > 1 ? atof(argv[1]) : 0.02;
    int reps = argc > 2 ? atoi(argv[2]) : 3;
    foilx_params_t p;
    model_d_t M;
    dyn_opts_t o;
    dyn_boundary_opts_t bo;
    foilx_params_init(p);
    model_d_init(M, p);
    dyn_opts_init(o);
    o->tmax = 2000;
    dyn_boundary_opts_init(bo);
    bo->hmax = hmax;
    int nmax = 1;
#ifdef _OPENMP
    nmax = omp_get_max_threads();
#endif
    dyn_boundary_t B1, Bn;
    dyn_boundary_init(B1);
    dyn_boundary_init(Bn);
    double t1[64], tn[64];
    if (reps > 64) reps = 64;
    for (int r = 0; r < reps; r++)
    {
#ifdef _OPENMP
        omp_set_num_threads(1);
#endif
        if (dyn_boundary_trace(B1, M, o, bo) != 0) return 1;
        t1[r] = B1->seconds;
#ifdef _OPENMP
        omp_set_num_threads(nmax);
#endif
        if (dyn_boundary_trace(Bn, M, o, bo) != 0) return 1;
        tn[r] = Bn->seconds;
    }
    qsort(t1, reps, sizeof(double), cmp);
    qsort(tn, reps, sizeof(double), cmp);
    printf("Fig. 5 boundary, window [-5, 5] x [-4, 4], tol 1e-9, checks on, hmax %g\n", hmax);
    printf("points %ld (branches %d), confirmed %ld, largest width %.3e, trajectories %ld, longest end time %.1f\n",
           Bn->n, Bn->nbranch, Bn->ntrusted, Bn->max_width, Bn->nevals, Bn->max_time);
    printf("wall 1 thread: median %.2f s (min %.2f, max %.2f); %d threads: median %.2f s (min %.2f, max %.2f); ratio %.2f\n",
           t1[reps / 2], t1[0], t1[reps - 1], nmax, tn[reps / 2], tn[0], tn[reps - 1], t1[reps / 2] / tn[reps / 2]);
    int same = B1->n == Bn->n;
    for (long k = 0; same && k < B1->n; k++)
        same = !memcmp(B1->pt[k].lo, Bn->pt[k].lo, sizeof B1->pt[k].lo) && !memcmp(B1->pt[k].hi, Bn->pt[k].hi, sizeof B1->pt[k].hi)
               && B1->pt[k].status == Bn->pt[k].status;
    printf("1 thread and %d threads bitwise equal: %s\n", nmax, same ? "yes" : "NO");

    bo->tol = 0;
    if (dyn_boundary_trace(Bn, M, o, bo) != 0) return 1;
    double *w = malloc(Bn->n * sizeof(double));
    long m = 0, nres = 0;
    for (long k = 0; k < Bn->n; k++)
    {
        if (Bn->pt[k].status == DYN_BND_RESOLUTION) nres++;
        w[m++] = Bn->pt[k].width;
    }
    qsort(w, m, sizeof(double), cmp);
    printf("trust scale (tol 0, %ld points, %ld at double resolution, %.2f s): min %.2e median %.2e p90 %.2e p99 %.2e max %.2e\n",
           m, nres, Bn->seconds, w[0], w[m / 2], w[(long) (0.9 * m)], w[(long) (0.99 * m)], w[m - 1]);
    free(w);
    dyn_boundary_clear(B1);
    dyn_boundary_clear(Bn);
    foilx_params_clear(p);
    flint_cleanup();
    return same ? 0 : 1;
}
