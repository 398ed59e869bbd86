/* Scattering runs (Appendix A, Figs. 7, 8, 14): the foil starts on the line
   y = y0 (default -30) at x = b0 with velocity (0, v), v from the energy
   E = mu v^2 / 2 + U(b0, y0), and is integrated (HEURISTIC, dyn_integrate.h)
   until it escapes or falls. For an escaping run, at the escape time T
   (|z| >= r_far, moving out, |U| + |z.grad U| <= E/2):
     theta = atan2(-xdot, ydot), which is -arctan(xdot/ydot) of Appendix A
             when ydot > 0 and extends it to back-scattering (ydot < 0);
     b1 = (x ydot - y xdot) / |v|, the signed distance from the origin to the
             line of the final motion (|b1| is the paper's deviation; with
             this sign convention the incoming line has b1 = b0).
   Runs whose outcome is a fall have theta = b1 = NaN. Falls are decided
   early on entering a capture annulus proven for the energy E (dyn_early.h). */
#ifndef FOILX_DYN_SCATTER_H
#define FOILX_DYN_SCATTER_H

#include "dyn_integrate.h"
#include "dyn_runs.h"

#ifdef __cplusplus
extern "C" {
#endif

/* As dyn_basins_progress_fn: a nonzero return stops (-2). */
typedef int (*dyn_scatter_progress_fn)(void *data, const char *stage, long done, long total);

typedef struct
{
    double E;          /* energy (> U(b0, y0) for every b0) */
    double y0;         /* start line (default -30) */
    double blo, bhi;   /* impact parameters b0_k = blo + k (bhi - blo)/(n - 1) */
    long n;
    dyn_scatter_progress_fn progress;   /* progress report (default NULL: none); nonzero stops */
    void *progress_data;
    int early;         /* decide falls early by proven capture annuli (default 1) */
    dyn_runs_fn runs;  /* where the runs are computed (default NULL: here, OpenMP; the
                          results are the same, dyn_runs.h; progress is then runs' job) */
    void *runs_data;
}
dyn_scatter_opts_struct;

typedef dyn_scatter_opts_struct dyn_scatter_opts_t[1];

void dyn_scatter_opts_init(dyn_scatter_opts_t so);
int dyn_scatter_opts_validate(const dyn_scatter_opts_t so, char *msg, size_t len);

typedef struct
{
    long n;
    double *b0, *theta, *b1, *t, *drift;
    unsigned char *outcome;
    long nsteps;
    long nearly;       /* falls decided early (their t is a proven upper bound of the contact time) */
    dyn_early_struct early;
    double max_drift, seconds;
}
dyn_scatter_struct;

typedef dyn_scatter_struct dyn_scatter_t[1];

void dyn_scatter_init(dyn_scatter_t S);
void dyn_scatter_clear(dyn_scatter_t S);

/* The initial state of a run: (b0, y0, 0, mu v). Returns 0, or -1 if
   E <= U(b0, y0) or (b0, y0) is not in the domain. */
int dyn_scatter_initial(double *s, const model_d_t M, double E, double b0, double y0);

/* Returns 0, -1 (invalid options, E too low, allocation, runs failed) or
   -2 (stopped by progress, or by runs returning -2); S cleared unless 0. OpenMP. */
int dyn_scatter_compute(dyn_scatter_t S, const model_d_t M, const dyn_opts_t o,
                        const dyn_scatter_opts_t so);

/* The maximal runs of consecutive falls: writes up to max pairs of indices
   (first, last) into ranges and returns how many there are. */
long dyn_scatter_fall_ranges(long *ranges, long max, const dyn_scatter_t S);

#ifdef __cplusplus
}
#endif

#endif
