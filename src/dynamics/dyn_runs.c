#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "dyn_runs.h"

int dyn_runs_local(void *data, dyn_result_struct *res, const model_d_struct *M,
                   const dyn_opts_struct *o, const double *s, long n)
{
    (void) data;
    if (n <= 0)
        return 0;
    int nthreads = 1;
#ifdef _OPENMP
    nthreads = omp_get_max_threads();
    if (nthreads > n)
        nthreads = (int) n;
#endif
    /* One integrator per thread on its own cache lines (false sharing of the
       integrators' counters, see dyn_sweep.c). */
    size_t stride = (sizeof(dyn_integrator_struct) + 127) / 128 * 128 + 128;
    char *buf = aligned_alloc(128, stride * nthreads);
    if (buf == NULL)
        return -1;
    memset(buf, 0, stride * nthreads);
#define INTEG(t) ((dyn_integrator_struct *) (buf + (size_t) (t) * stride))
    int bad = 0;
    for (int t = 0; t < nthreads; t++)
        if (dyn_integrator_init(INTEG(t), M, o) != 0)
            bad = 1;
    if (!bad)
    {
#pragma omp parallel for schedule(dynamic, 1) num_threads(nthreads)
        for (long k = 0; k < n; k++)
        {
            int tid = 0;
#ifdef _OPENMP
            tid = omp_get_thread_num();
#endif
            dyn_integrator_run(res + k, INTEG(tid), s + 4 * k, NULL, NULL);
        }
    }
    for (int t = 0; t < nthreads; t++)
        dyn_integrator_clear(INTEG(t));
#undef INTEG
    free(buf);
    return bad ? -1 : 0;
}
