/* A batch of independent trajectories (HEURISTIC floating-point
   integration, dyn_integrate.h): res[k] is dyn_integrator_run from the
   state s[4k .. 4k+3] with the model M and the options o. The result of a
   run depends on its initial state and (M, o) only, not on which thread or
   process computes it, so a batch may be split in any way: dyn_basins and
   dyn_scatter take a dyn_runs_fn to hand their batches elsewhere (foilx
   under mpirun sends them to other ranks). */
#ifndef FOILX_DYN_RUNS_H
#define FOILX_DYN_RUNS_H

#include "dyn_integrate.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Computes the n runs into res (reason may be NULL). Returns 0, or -1
   (allocation failure). */
typedef int (*dyn_runs_fn)(void *data, dyn_result_struct *res, const model_d_struct *M,
                           const dyn_opts_struct *o, const double *s, long n);

/* The runs on this process, OpenMP over the runs (data unused). */
int dyn_runs_local(void *data, dyn_result_struct *res, const model_d_struct *M,
                   const dyn_opts_struct *o, const double *s, long n);

#ifdef __cplusplus
}
#endif

#endif
