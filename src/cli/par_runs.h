/* Trajectories across MPI ranks: a dyn_runs_fn (dyn_runs.h) that cuts a
   batch of runs into small chunks and hands them out through the work queue
   of par_run.h (dynamic load balancing: runs near basin boundaries cost
   100x the others). A chunk's payload carries everything a rank needs (the
   model, the integrator options, the proven capture annuli and the initial
   states), so the other ranks only serve (par_runs_serve). The results are
   copied bit for bit: the labels, times and sums are those of one process. */
#ifndef FOILX_PAR_RUNS_H
#define FOILX_PAR_RUNS_H

#include "dyn_runs.h"

typedef struct
{
    dyn_progress_fn progress;   /* called with the runs done (may be NULL) */
    void *progress_data;
    const char *stage;
    long chunk;                 /* runs per chunk; 0: from the batch size and the ranks */
}
par_runs_struct;

/* The dyn_runs_fn; data is a par_runs_struct. */
int par_runs(void *data, dyn_result_struct *res, const model_d_struct *M, const dyn_opts_struct *o,
             const double *s, long n);
/* Ranks other than 0: serve chunks until rank 0 stops. */
int par_runs_serve(void);

#endif
