/* Smooth or fractal, measured (issue 11, part 5): the box-counting
   dimension and the uncertainty exponent of the set where a label function
   changes, sampled on lines. HEURISTIC (statistics of floating-point
   labels; for the dynamics the labels are integrator outcomes).

   The data: M lines (clusters), each the parameter interval t in [0, 1];
   label(arg, tid, line, t) is any int (equal ints = the same outcome).
   For a plane set the lines are horizontal slices y = Y_i and, for a
   boundary of box dimension d, a slice has dimension d - 1 (slicing; an
   assumption for box dimensions, exact for the test systems); for a 1-D
   set (Fig. 7's theta(b0)) the lines are M consecutive pieces of the range.

   Box counting by refinement, per line: the 2^k0 boxes of level k0, then
   level by level the two children of every flagged box (its ends and
   2^probe_depth - 1 equally spaced inner points do not all carry one
   label) and (halo) of its two neighbours. N(eps_L) = the boxes of level L with
   different end labels, summed over lines; d_line = slope of log N against
   log(1/eps). A boundary box whose probes all agree, next to no flagged
   box, is missed: the assumption of the
   refinement, as in dyn_basins. The tests check the estimator on a set of
   known dimension (a middle-thirds Cantor set, ln 2 / ln 3).

   Uncertainty exponent, by stratified sampling per line and eps = 2^-L: a
   point x (uniform on [0, 1 - eps]) is eps-uncertain if label(x) !=
   label(x + eps). Stratum S = the boxes i - 1 and i of each flagged box i
   (every uncertain x whose crossing lies in a flagged box is in S); n_in
   samples in S, n_out in the rest, f_line = |S| f_in + (1 - |S|) f_out
   (lengths relative to 1 - eps). This is unbiased whatever the refinement
   missed (uncertain points outside S are found by the n_out samples, with
   less precision). f(eps) = mean over lines; alpha = slope of log f
   against log eps, f ~ eps^alpha, and d = D - alpha.

   Intervals: the 95 % percentile bootstrap over lines (nboot resamples of
   the M lines with replacement, fixed seed) captures the sampling of lines
   and points, not the choice of the fitted levels: self-similar sets have
   log-periodic oscillations of N and f, so the slope depends a little on
   the fit range. The interval reported is the bootstrap interval widened
   to contain the slopes fitted on the first and the second half of the
   levels. The OLS standard error of each slope is printed beside it for
   information (the levels are not independent). */
#ifndef FOILX_DYN_FRACTAL_H
#define FOILX_DYN_FRACTAL_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The label at parameter t in [0, 1] of line `line`, on thread tid (0 ..
   omp_get_max_threads() - 1). Must be deterministic. */
typedef int (*dyn_fractal_label_fn)(void *arg, int tid, int line, double t);

#define DYN_FRACTAL_MAX_LEVELS 60

typedef struct
{
    int nlines;          /* lines M (default 16) */
    int k0;              /* first level: 2^k0 boxes (default 6) */
    int kmax;            /* last level (default 30; at most 52) */
    int fit_from;        /* first level of the fits (default k0 + 2) */
    int halo;            /* refine the neighbours of flagged boxes too (default 1) */
    int probe_depth;     /* a box is flagged when its 2^probe_depth + 1 equally spaced labels
                            are not all equal (default 2: the ends and 3 inside) */
    long max_boxes;      /* boxes examined per line and level; beyond, the line stops (default 100000) */
    int n_in, n_out;     /* uncertainty samples per line and eps inside / outside S (default 24, 8) */
    int unc_every;       /* f(eps) at every unc_every-th level from fit_from (default 2) */
    int nboot;           /* bootstrap resamples (default 2000) */
    unsigned long seed;  /* samples and bootstrap (default 1) */
    void (*progress)(void *data, const char *stage, long done, long total);  /* from thread 0, or NULL */
    void *progress_data;
}
dyn_fractal_opts_struct;

typedef dyn_fractal_opts_struct dyn_fractal_opts_t[1];

void dyn_fractal_opts_init(dyn_fractal_opts_t fo);
int dyn_fractal_opts_validate(const dyn_fractal_opts_t fo, char *msg, size_t len);

typedef struct
{
    double value, lo, hi;  /* estimate and its interval: the 95 % bootstrap interval widened
                              to contain half1 and half2 */
    double boot_lo, boot_hi;  /* the 95 % percentile bootstrap interval over lines */
    double half1, half2;   /* the slopes fitted on the first and the second half of the levels */
    double se;             /* OLS standard error of the slope (information) */
    int lfrom, lto;        /* levels fitted */
    int npoints;           /* points in the fit */
}
dyn_fractal_fit;

typedef struct
{
    int nlines, k0, kmax;
    int ltop;                /* deepest level reached by every line (the fits stop there) */
    /* box counting, per level L = k0 .. kmax */
    long N[DYN_FRACTAL_MAX_LEVELS];        /* flagged boxes over all lines */
    long examined[DYN_FRACTAL_MAX_LEVELS]; /* boxes examined over all lines */
    long *Nline;             /* nlines x (kmax + 1): flagged boxes per line and level (-1: not reached) */
    dyn_fractal_fit dbox;    /* d_line: slope of log N vs log(1/eps) */
    /* uncertainty exponent */
    int nunc;
    int ulevel[DYN_FRACTAL_MAX_LEVELS];    /* the levels sampled */
    double f[DYN_FRACTAL_MAX_LEVELS];      /* f(eps) (mean over lines) */
    long nsamp[DYN_FRACTAL_MAX_LEVELS];    /* samples (pairs) over all lines */
    long nhit[DYN_FRACTAL_MAX_LEVELS];     /* uncertain pairs found */
    long nhit_out[DYN_FRACTAL_MAX_LEVELS]; /* of those, outside the stratum */
    double *fline;           /* nlines x nunc */
    dyn_fractal_fit alpha;   /* slope of log f vs log eps */
    long nevals;             /* label calls */
    double seconds;
}
dyn_fractal_struct;

typedef dyn_fractal_struct dyn_fractal_t[1];

void dyn_fractal_init(dyn_fractal_t F);
void dyn_fractal_clear(dyn_fractal_t F);

/* Runs both estimators; OpenMP over lines (deterministic: each line has its
   own random stream). Returns 0, or -1 (invalid options, allocation). */
int dyn_fractal_compute(dyn_fractal_t F, dyn_fractal_label_fn label, void *arg,
                        const dyn_fractal_opts_t fo);

/* OLS slope of y on x over n points with its standard error. */
void dyn_fractal_ols(double *slope, double *se, const double *x, const double *y, int n);

#ifdef __cplusplus
}
#endif

#endif
