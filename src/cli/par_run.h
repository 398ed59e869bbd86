/* The work queue shared by foilx sweep, basins, scatter and equilibria
   --batch: in a build with FOILX_MPI under mpirun (N >= 2 ranks), rank 0
   hands out items one at a time to each rank that asks (dynamic load
   balancing: a slow item only delays its own rank), computes items itself
   in a second thread, and alone receives the results; without MPI, or
   with one rank, the items run one after the other in this process.
   An item is a byte string (its payload) turned into a byte string (its
   result) by the command's compute function; a result depends on the
   payload only, so files do not depend on the ranks or on the order of
   completion. One queue per process (MPI is process-wide). In C types
   only, so that a client of the public API can use it (the clients block of
   notes/architecture.md); MPI stays in par_run.c. */
#ifndef FOILX_PAR_RUN_H
#define FOILX_PAR_RUN_H

#include <stddef.h>
#include <stdio.h>

/* Computes the result of a payload into a malloc'ed buffer (*out, *outlen).
   Returns 0, or -1 (the item failed). Runs on any rank, on rank 0 in a
   second thread: it must not touch what store() changes. */
typedef int (*par_compute_fn)(void *ctx, const void *in, size_t inlen, void **out, size_t *outlen);

typedef struct
{
    /* Rank 0: the payload of item k (malloc'ed). Returns 0 or -1. */
    int (*payload)(void *ctx, long k, void **buf, size_t *len);
    par_compute_fn compute;
    /* Rank 0, main thread, in completion order: the result of item k.
       Returns 0, or -1 to stop handing out items (message in msg). */
    int (*store)(void *ctx, long k, const void *res, size_t len, int remote, char *msg, size_t mlen);
    void *ctx;
}
par_job;

/* Initialises MPI if the build has it and a launcher started the process
   (idempotent). Ranks other than 0 get standard output and error sent to
   /dev/null. */
void par_mpi_start(int *argc, char ***argv);
/* Rank 0: par_stop(); then MPI_Finalize if par_mpi_start initialised it. */
void par_mpi_end(void);
int par_rank(void);
int par_size(void);
int par_mpi_built(void);

/* Rank 0: computes items 0..n-1 of job (across the ranks when there are
   several). Returns 0, or -1 (an item failed or store refused; msg). */
int par_map(long n, const par_job *job, char *msg, size_t len);
/* Rank 0: tells the other ranks to stop (once; later calls do nothing). */
void par_stop(void);
/* Ranks other than 0: compute what rank 0 sends until told to stop.
   Returns 0, or -1 if an item failed here. */
int par_serve(par_compute_fn compute, void *ctx);

/* Rank 0's traffic so far: messages, payload bytes sent and received, and
   the items computed by the other ranks. */
void par_traffic(long *messages, double *bytes, long *remote_items);
/* Under several ranks, one line on fp: the ranks, messages, bytes, and the
   bytes per unit of work (n units, named what, e.g. "trajectory"). */
void par_traffic_line(FILE *fp, long n, const char *what);

#endif
