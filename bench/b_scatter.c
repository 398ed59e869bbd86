/* Benchmark of the scattering runs of Fig. 7: parameters (2.1), a = 2,
   y0 = -30, E = 1, N impact parameters in [-6, 6] with the defaults of
   foilx scatter (rk8pd, tolerances 1e-12, r_far 300).
   Usage: b_scatter [N [E]] (default 100000 1). Threads: OMP_NUM_THREADS. */
#include <stdio.h>
#include <stdlib.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <flint/flint.h>
#include <gsl/gsl_errno.h>
#include "dyn_scatter.h"

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    long n = argc > 1 ? atol(argv[1]) : 100000;
    double E = argc > 2 ? atof(argv[2]) : 1.0;
    foilx_params_t p;
    model_d_t M;
    dyn_opts_t o;
    dyn_scatter_opts_t so;
    dyn_scatter_t S;
    foilx_params_init(p);
    model_d_init(M, p);
    dyn_opts_init(o);
    o->r_far = 300;
    o->tmax = 2000;
    dyn_scatter_opts_init(so);
    so->n = n;
    so->E = E;
    so->progress = 0;
    dyn_scatter_init(S);
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    if (dyn_scatter_compute(S, M, o, so) != 0)
    {
        fprintf(stderr, "b_scatter: failed\n");
        return 1;
    }
    long fall = 0, und = 0;
    for (long k = 0; k < n; k++)
    {
        fall += S->outcome[k] <= DYN_FALLS_RIGHT;
        und += S->outcome[k] >= DYN_UNDECIDED;
    }
    printf("b_scatter: %ld impact parameters in [%g, %g], E = %g, y0 = %g, %d threads: %.2f s wall, "
           "%.0f trajectories/s, %.1f steps/trajectory, %ld fall (%ld decided early, annuli %g, %g), %ld undecided, "
           "max drift %.2e\n",
           n, so->blo, so->bhi, E, so->y0, threads, S->seconds, n / S->seconds,
           (double) S->nsteps / n, fall, S->nearly, S->early.ok[0] ? S->early.w[0] : 0.0,
           S->early.ok[1] ? S->early.w[1] : 0.0, und, S->max_drift);
    dyn_scatter_clear(S);
    foilx_params_clear(p);
    flint_cleanup();
    return 0;
}
