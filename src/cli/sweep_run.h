/* Running the units of foilx sweep (dyn_sweep.h): on the local cores
   (OpenMP inside each unit), or, in a build with FOILX_MPI under mpirun,
   across ranks with dynamic load balancing (rank 0 hands out one unit at a
   time to each rank that asks, computes units itself in a second thread,
   and alone writes files). Completed units can be appended to a checkpoint
   file (--resume) and units can be preloaded from checkpoints or from the
   partial files of --shard (foilx merge). The results of a unit depend on
   the unit only, so files do not depend on the ranks, the threads or the
   order of completion. */
#ifndef FOILX_SWEEP_RUN_H
#define FOILX_SWEEP_RUN_H

#include <stdio.h>
#include <flint/fmpq.h>
#include "dyn_sweep.h"

typedef struct
{
    char *value;   /* canonical fmpq string */
    int block;
    dyn_sweep_count c;
}
sweep_unit_rec;

typedef struct
{
    const dyn_sweep_spec_struct *sp;
    const foilx_params_struct *p;
    const dyn_opts_struct *o;
    sweep_unit_rec *known;      /* preloaded units */
    long nknown, aknown;
    FILE *ck;                   /* checkpoint appended to, or NULL */
    int progress;               /* 1: progress line allowed */
    int rank, size;             /* MPI (0, 1 without MPI) */
    int param2;                 /* the second parameter swept (dyn_sweep_param), or -1 */
    double t0, last_progress;
    long units_done, units_total, traj_done;
    double bytes;               /* bytes sent and received by rank 0 (par_traffic) */
    long messages, remote_units;
    long remote_traj;           /* trajectories computed by other ranks */
    int stopped;                /* the other ranks were told to stop */
}
sweep_run_struct;

typedef sweep_run_struct sweep_run_t[1];

/* MPI: initialises it if the build has it (idempotent); *rank, *size (0, 1
   without MPI). Ranks other than 0 get standard output and error sent to
   /dev/null. */
void sweep_mpi_start(int *argc, char ***argv, int *rank, int *size);
void sweep_mpi_end(void);
/* 1 if the build has MPI. */
int sweep_mpi_built(void);

/* A unit's value key: "V1" (one parameter) or "V1,V2" (two), exact
   rationals. Returns the number of values read (1, 2), or 0 if malformed. */
int sweep_key_parse(fmpq_t v1, fmpq_t v2, const char *key);
/* The spec and parameters at the value v2 of the second parameter param2
   (a dyn_sweep_param; -1: copies): sp2->V / sp2->E or p2's a / q2 set from
   v2. p2 must be initialised. */
void sweep_apply2(dyn_sweep_spec_t sp2, foilx_params_t p2, const dyn_sweep_spec_t sp,
                  const foilx_params_t p, int param2, const fmpq_t v2);

void sweep_run_init(sweep_run_t r, const dyn_sweep_spec_t sp, const foilx_params_t p,
                    const dyn_opts_t o, int rank, int size);
void sweep_run_clear(sweep_run_t r);

/* Adds a known unit (copying value). */
int sweep_run_add_known(sweep_run_t r, const char *value, int block, const dyn_sweep_count *c);

/* Reads a unit file (checkpoint or part): first line "FOILX-SWEEP-UNITS 1",
   then "spec\t..." which must equal spec, optional "shard I N", then one
   line per unit. Units are added as known. A trailing incomplete or
   malformed line (a killed run) ends the reading; *good_end is the byte
   offset after the last good line. Returns 1, or 0 with a one-line reason
   (missing file: 0 with *missing = 1). shard_i / shard_n get the shard
   line (-1 when absent). */
int sweep_run_load(sweep_run_t r, const char *path, const char *spec, long *good_end,
                   int *missing, long *shard_i, long *shard_n, char *spec_out, size_t spec_len,
                   char *msg, size_t len);

/* Opens the checkpoint for appending (creating it with its header when new,
   truncating a partial last line of an old one). Returns 1, or 0 with a
   reason. */
int sweep_run_checkpoint(sweep_run_t r, const char *path, const char *spec, char *msg, size_t len);

/* Writes the header and the units of a partial file (shard) to fp. */
void sweep_run_write_units(FILE *fp, const char *spec, long shard_i, long shard_n, long n,
                           char **values, const int *blocks, const dyn_sweep_count *c);

/* Rank 0 (or without MPI): computes units i < n (value strings, blocks)
   into out[i], taking known ones from the known list. Returns 0, or -1 on
   failure (message in msg). */
int sweep_run_units(sweep_run_t r, long n, char **values, const int *blocks,
                    dyn_sweep_count *out, const char *phase, char *msg, size_t len);
/* Rank 0: tells every other rank to stop (once; later calls do nothing). */
void sweep_run_stop(sweep_run_t r);
/* Ranks other than 0: compute what rank 0 sends until told to stop. */
int sweep_run_worker(sweep_run_t r);

#endif
