/* Trajectories across MPI ranks: a foilx_runs_fn (the runs hook of the
   public basins and scattering computations, <foilx/foilx_dynamics.h>) that
   cuts each batch into small index slices and hands them out through the
   work queue of par_run.h (dynamic load balancing: runs near basin
   boundaries cost 100x the others). A slice's payload
   (foilx_runs_batch_pack) carries everything a rank needs, so the other
   ranks only serve (par_runs_serve, through foilx_runs_compute_packed). The
   results are stored bit for bit: the labels, times and sums are those of
   one process. In one process (--resume without mpirun) the chunks of a
   batch are computed several at once, one per OpenMP thread, each appended
   to the checkpoint as it finishes. In public types only (a client of the
   public API). */
#ifndef FOILX_PAR_RUNS_H
#define FOILX_PAR_RUNS_H

#include <stdio.h>
#include <foilx/foilx.h>

typedef struct
{
    long chunk;                 /* runs per chunk; 0: from the batch size */
    /* Checkpoint (par_runs_resume): completed chunks are appended to ck and
       chunks found in the table are not recomputed. */
    FILE *ck;
    struct par_runs_entry *table;
    long tsize, tcount;
    long chunks_known, chunks_total;
    long remote_runs;           /* runs computed by the other ranks */
}
par_runs_struct;

void par_runs_init(par_runs_struct *P);
void par_runs_clear(par_runs_struct *P);

/* --resume FILE: reads the chunks of FILE (a new file is created with its
   header line), truncating a partial last line (a killed run), and opens it
   for appending. A chunk is reused only when its payload (model, integrator
   options, capture annuli and initial states) is the same bit for bit (a
   128-bit hash of it keys the file). Returns 1, or 0 with a reason. */
int par_runs_resume(par_runs_struct *P, const char *path, char *msg, size_t len);
/* With a checkpoint, one line on fp: the chunks taken from it. */
void par_runs_report(FILE *fp, const par_runs_struct *P, const char *path);

/* The foilx_runs_fn; arg is a par_runs_struct. 0, or -1 (a chunk failed,
   the checkpoint could not be written, or progress cancelled). */
int par_runs(void *arg, foilx_runs_batch *batch);
/* Ranks other than 0: serve chunks until rank 0 stops. */
int par_runs_serve(void);

#endif
