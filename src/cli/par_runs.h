/* Trajectories across MPI ranks: a dyn_runs_fn (dyn_runs.h) that cuts a
   batch of runs into small chunks and hands them out through the work queue
   of par_run.h (dynamic load balancing: runs near basin boundaries cost
   100x the others). A chunk's payload carries everything a rank needs (the
   model, the integrator options, the proven capture annuli and the initial
   states), so the other ranks only serve (par_runs_serve). The results are
   copied bit for bit: the labels, times and sums are those of one process. */
#ifndef FOILX_PAR_RUNS_H
#define FOILX_PAR_RUNS_H

#include <stdio.h>
#include "dyn_runs.h"

typedef struct
{
    dyn_progress_fn progress;   /* called with the runs done (may be NULL) */
    void *progress_data;
    const char *stage;
    long chunk;                 /* runs per chunk; 0: from the batch size and the ranks */
    /* Checkpoint (par_runs_resume): completed chunks are appended to ck and
       chunks found in the table are not recomputed. */
    FILE *ck;
    struct par_runs_entry *table;
    long tsize, tcount;
    long chunks_known, chunks_total;
    long remote_runs;           /* runs computed by the other ranks */
}
par_runs_struct;

void par_runs_init(par_runs_struct *P, dyn_progress_fn progress, void *progress_data, const char *stage);
void par_runs_clear(par_runs_struct *P);

/* --resume FILE: reads the chunks of FILE (a new file is created with its
   header line), truncating a partial last line (a killed run), and opens it
   for appending. A chunk is reused only when its payload (model, integrator
   options, capture annuli and initial states) is the same bit for bit (a
   128-bit hash of it keys the file). Returns 1, or 0 with a reason. */
int par_runs_resume(par_runs_struct *P, const char *path, char *msg, size_t len);
/* With a checkpoint, one line on fp: the chunks taken from it. */
void par_runs_report(FILE *fp, const par_runs_struct *P, const char *path);

/* The dyn_runs_fn; data is a par_runs_struct. */
int par_runs(void *data, dyn_result_struct *res, const model_d_struct *M, const dyn_opts_struct *o,
             const double *s, long n);
/* Ranks other than 0: serve chunks until rank 0 stops. */
int par_runs_serve(void);

#endif
