/* INTERNAL to src/api: the public hooks (progress, runs) over the internal
   run loops of dyn_basins, dyn_scatter and dyn_valid_basins. */
#ifndef FOILX_API_RUNS_H
#define FOILX_API_RUNS_H

#include <foilx/foilx_dynamics.h>
#include "dyn_runs.h"
#include "dyn_basins.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    foilx_progress_fn progress;
    void *progress_arg;
    foilx_runs_fn runs;
    void *runs_arg;
    char stage[64];        /* the stage last reported (the stage of the next batch) */
    int cancelled;         /* progress or runs asked to stop */
    int incomplete;        /* runs returned 0 without storing every run */
}
api_hooks;

void api_hooks_init(api_hooks *H, foilx_progress_fn progress, void *progress_arg, foilx_runs_fn runs, void *runs_arg);
/* The internal progress callback (data an api_hooks): forwards, records the
   stage, and returns nonzero (stop) once the caller asked to cancel. */
int api_hooks_progress(void *data, const char *stage, long done, long total);
/* The internal dyn_runs_fn (data an api_hooks): one public batch handed to
   H->runs. 0, -2 (cancelled) or -1 (incomplete, or out of memory). */
int api_hooks_runs(void *data, dyn_result_struct *res, const model_d_struct *M, const dyn_opts_struct *o,
                   const double *s, long n);

/* The internal grid options of the public bo (NULL: the defaults),
   checked, without hooks; FOILX_OK or FOILX_EOPTION / FOILX_ELIMIT (msg). */
foilx_status api_basins_opts_from(dyn_basins_opts_t b, const foilx_basins_opts_struct *bo, char *msg, size_t msg_len);

#ifdef __cplusplus
}
#endif

#endif
