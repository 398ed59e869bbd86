/* Basin boundaries as curves (Figs. 5, 6; issue 11): points where the
   outcome of the trajectory from the initial position (x, y) changes, found
   by bisection on the outcome along transversal segments. HEURISTIC: the
   outcome is that of the floating-point integration (dyn_integrate.h), so a
   point is a bracket [lo, hi] whose two ends the integrator labels
   differently, not a proof.

   How close to the boundary a label can be trusted: near the boundary the
   outcome is decided by long trajectories, and a label is only as good as
   the integration. Every final bracket end is re-integrated with the check
   integrators dyn_boundary_checks (the primary method at tolerances 1e-10
   and 1e-13, and another method, rkck, at 1e-12); a bracket is "trusted"
   when every check gives the label the primary integrator gave. If an end
   is not confirmed, the bisection steps back through its history to the
   smallest bracket whose two ends are confirmed, and reports that width
   (the achieved tolerance). With tol = 0 the bisection runs to the
   resolution of double precision first, so the reported width measures
   the scale down to which labels are trustworthy at that point.

   Initial momenta as dyn_basins: p = 0 (DYN_INIT_REST, Fig. 5) or speed V
   aimed at the origin (DYN_INIT_AIMED, (2.5), Fig. 6).

   Two modes:
   - dyn_boundary_line: every crossing of the horizontal line y = Y inside
     [xlo, xhi]: labels on nscan + 1 equally spaced samples, each adjacent
     pair with two different decided labels bisected (crossings closer than
     the sample spacing can be missed).
   - dyn_boundary_trace: continuation along the curves through the
     crossings of the seed lines y = seed_y[i] (a crossing on a curve
     already traced is skipped): predict along the secant,
     bisect on the segment through the prediction perpendicular to it (half
     width = the step), halve the step when the ends do not carry the two
     labels of the curve or the curve turns by more than max_turn, grow it
     (x 1.5, up to hmax) after easy steps; a branch ends when it leaves the
     window, meets a contact disc or another branch, the step falls below
     hmin, or after max_points. The curve is first traced to a coarse
     tolerance (1% of the step; the two branches of a seed in parallel),
     then every point is refined to tol
     on its own segment (parallel over points). Output is deterministic:
     each task writes its own slot, the order is fixed. */
#ifndef FOILX_DYN_BOUNDARY_H
#define FOILX_DYN_BOUNDARY_H

#include "dyn_basins.h"

#ifdef __cplusplus
extern "C" {
#endif

#define DYN_BOUNDARY_MAX_SEEDS 16

typedef struct
{
    dyn_init_kind init;
    double V;                  /* speed for DYN_INIT_AIMED */
    double xlo, xhi, ylo, yhi; /* window */
    double tol;                /* bracket width to reach (default 1e-9; 0: to double resolution) */
    int check;                 /* confirm the final end labels with the check integrators (default 1) */
    double h0, hmin, hmax;     /* continuation steps; <= 0: automatic (diagonal of the
                                  window times 0.005, 1e-5, 0.02) */
    double max_turn;           /* largest turn per step in radians (default 0.3) */
    long max_points;           /* per branch (default 4000) */
    int nscan;                 /* samples along a line (default 400) */
    int nseed;                 /* seed lines of the continuation: seed_y[0 .. nseed-1]; 0 (default): the
                                  lines at 1/2, 1/4, 3/4, 1/8, 7/8 of the window's height, in this order */
    double seed_y[DYN_BOUNDARY_MAX_SEEDS];
    int early;                 /* proven capture annuli (default 1) */
    dyn_progress_fn progress;  /* progress report from thread 0 (default NULL: none) */
    void *progress_data;
}
dyn_boundary_opts_struct;

typedef dyn_boundary_opts_struct dyn_boundary_opts_t[1];

void dyn_boundary_opts_init(dyn_boundary_opts_t bo);
/* 1 if usable; otherwise 0 with a one-line reason naming the bad value. */
int dyn_boundary_opts_validate(const dyn_boundary_opts_t bo, char *msg, size_t len);

/* The initial state at (x, y): the momenta of dyn_basins_initial. */
void dyn_boundary_initial(double *s, const model_d_t M, dyn_init_kind init, double V, double x, double y);

/* The label of the point (x, y): a dyn_outcome, or DYN_LABEL_FORBIDDEN
   inside a contact disc. */
int dyn_boundary_label(dyn_result_t r, dyn_integrator_t integ, dyn_init_kind init, double V,
                       double x, double y);

/* Capture annuli (dyn_early.h) for (a little above) the largest initial
   energy on a 201 x 201 sample of the window of bo; returns the number of
   sources with a proven annulus. A start of higher energy is simply not
   decided early (dyn_early_decided checks E <= E_max). */
int dyn_boundary_early(dyn_early_t e, const model_d_t M, const dyn_opts_t o, const dyn_boundary_opts_t bo);

/* The check integrators: NDYN_BOUNDARY_CHECKS variants of the primary
   options (stepper, epsabs = epsrel). */
#define NDYN_BOUNDARY_CHECKS 3
typedef struct { const char *stepper; double eps; } dyn_boundary_check;
/* The i-th check for the primary stepper: (primary, 1e-10), (primary, 1e-13),
   and rkck at 1e-12 (rk8pd at 1e-12 when the primary is rkck). */
dyn_boundary_check dyn_boundary_check_get(const char *primary, int i);

/* Why a point's bisection stopped. */
typedef enum
{
    DYN_BND_OK = 0,          /* width <= tol, ends confirmed (or check off) */
    DYN_BND_BACKED_OFF = 1,  /* ends of the tol bracket not confirmed: the smallest confirmed bracket */
    DYN_BND_UNTRUSTED = 2,   /* no bracket of the history has confirmed ends */
    DYN_BND_THIRD = 3,       /* a midpoint carried a third label (undecided at tmax, another
                                outcome, in a disc): stopped there */
    DYN_BND_RESOLUTION = 4   /* tol below double resolution: stopped where the midpoint rounds to an end */
}
dyn_bnd_status;

const char *dyn_bnd_status_name(dyn_bnd_status s);

typedef struct
{
    double x, y;               /* midpoint of the bracket */
    double lo[2], hi[2];       /* bracket ends (lo carries label_lo) */
    double width;              /* |hi - lo| */
    int label_lo, label_hi;    /* labels of the ends (dyn_outcome values) */
    int trusted;               /* 1: both end labels confirmed by every check integrator; 0: not
                                  confirmed; -1: not checked */
    double t_lo, t_hi;         /* event times of the ends (primary integrator) */
    int branch;                /* branch index (line mode: 0) */
    int status;                /* dyn_bnd_status */
    int label_third;           /* DYN_BND_THIRD: the label met at the midpoint; else -1 */
    long nevals;               /* trajectories integrated for this point */
}
dyn_boundary_point;

typedef struct
{
    int seed;                  /* the seed crossing it starts from */
    int dir;                   /* +1 / -1 along the seed's tangent */
    long first, n;             /* its points pt[first .. first + n - 1]: a seed's curve is its -1
                                  branch (stored reversed, towards the seed) then its +1 branch */
    const char *end;           /* why it ended (static string) */
}
dyn_boundary_branch;

typedef struct
{
    long n;
    dyn_boundary_point *pt;
    int nbranch;
    dyn_boundary_branch *branch;
    long nsamples;             /* line samples */
    long nundecided;           /* line samples labelled undecided or failed */
    long nevals;               /* trajectories integrated in all */
    long ntrusted;             /* points with trusted = 1 */
    double max_width;          /* largest achieved bracket width */
    double max_drift;          /* largest relative energy drift of the primary runs */
    double max_time;           /* longest event time of a bracket end */
    dyn_early_struct early;    /* capture annuli used (ok[] = 0 when off) */
    double seconds;
}
dyn_boundary_struct;

typedef dyn_boundary_struct dyn_boundary_t[1];

void dyn_boundary_init(dyn_boundary_t B);
void dyn_boundary_clear(dyn_boundary_t B);

/* Crossings of y = Y inside [xlo, xhi]. Returns 0, or -1 (invalid options,
   allocation). OpenMP over samples and crossings. */
int dyn_boundary_line(dyn_boundary_t B, const model_d_t M, const dyn_opts_t o,
                      const dyn_boundary_opts_t bo, double Y);

/* Continuation from the crossings of the seed lines. Returns 0 or -1. */
int dyn_boundary_trace(dyn_boundary_t B, const model_d_t M, const dyn_opts_t o,
                       const dyn_boundary_opts_t bo);

/* Bisection of one segment from a (label la) to b (label lb != la), both in
   the window's initial-condition plane, with the integrators integ[0]
   (primary) and integ[1..NDYN_BOUNDARY_CHECKS] (checks; unused when
   bo->check = 0). Fills pt (branch 0). For tests and the fractal measures. */
void dyn_boundary_bisect(dyn_boundary_point *pt, dyn_integrator_struct *integ,
                         const dyn_boundary_opts_t bo, const double *a, int la, const double *b,
                         int lb, double tol);

/* One segment [a, b]: both ends labelled; if they carry two different
   decided labels, bisected as above into *pt (branch 0). Returns 1 with a
   crossing, 0 without (same or undecided labels; *pt then holds the end
   labels in label_lo / label_hi and width = -1), -1 on invalid options or
   allocation failure. Sets its own capture annuli and integrators. */
int dyn_boundary_segment(dyn_boundary_point *pt, const model_d_t M, const dyn_opts_t o,
                         const dyn_boundary_opts_t bo, const double *a, const double *b);

#ifdef __cplusplus
}
#endif

#endif
