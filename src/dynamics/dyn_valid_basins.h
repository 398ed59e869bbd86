/* Certified basins (Figs. 5, 6): every pixel centre of a dyn_basins grid is
   given the CERTIFIED outcome of dyn_valid_outcome (falls-left, falls-right,
   escapes: a theorem about the exact solution), or is marked undecided /
   failed with the reason.

   The start of pixel (i, j) is the exact rational point
     x_i = xlo + (2i + 1)(xhi - xlo)/(2 nx),  y_j = ylo + (2j + 1)(yhi - ylo)/(2 ny)
   (xlo, ... the doubles of the window, exact dyadic numbers), enclosed in a
   ball; at rest (Fig. 5) or with p = -V mu (x, y)/|(x, y)| (2.5) (Fig. 6),
   V the double bo->V, enclosed likewise (p = (-V mu, 0) at the origin, as the
   floating-point code). Each outcome holds for every point of that ball, so
   in particular for the exact centre.

   Speed-ups, each exact:
   - mirror symmetry y -> -y when ylo = -yhi exactly (then y_{ny-1-j} = -y_j
     exactly; U(x, -y) = U(x, y), the initial momenta mirror), and x -> -x
     with left/right swapped when q1 = q2 (exact rationals) and xlo = -xhi;
   - the capture lemmas and the escape radius are proven once for the energy
     range of the whole grid (dyn_valid_events_prepare) instead of per pixel;
   - escalation: a pixel left undecided by pass 1 (vo->v: by default the
     cheap direct method) is retried by pass 2 with vo->escalate (by default
     the Lohner method, whose enclosures grow far slower on the long runs
     near the separating curve), then passes 3, 4 at twice the precision,
     order + 10 and step_tol times 1e-15 each (if escalate is the pass-1
     method, the doubling starts at pass 2).
   The floating-point labels of dyn_basins (HEURISTIC) can be passed as a
   hint; they are only compared (agreement counts), never used as a proof.
   Parallel over pixels with OpenMP; the result does not depend on the number
   of threads (each pixel is computed independently, Arb is deterministic). */
#ifndef FOILX_DYN_VALID_BASINS_H
#define FOILX_DYN_VALID_BASINS_H

#include "dyn_basins.h"
#include "dyn_valid.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    dyn_valid_opts_struct v;  /* pass 1 options (default: dyn_valid_opts_init, method direct,
                                 with t_tol 1: the label needs no tight contact-time ball;
                                 the first certified ball is usually ~0.01 wide anyway) */
    int passes;               /* 1..4 (default 2), see above */
    dyn_valid_method escalate; /* method of passes 2.. (default DYN_VALID_LOHNER) */
    double min_certified;     /* informative target fraction (default 0.99) */
}
dyn_valid_basins_opts_struct;

typedef dyn_valid_basins_opts_struct dyn_valid_basins_opts_t[1];

void dyn_valid_basins_opts_init(dyn_valid_basins_opts_t vo);
/* 1 if usable, else 0 with a one-line reason. */
int dyn_valid_basins_opts_validate(const dyn_valid_basins_opts_t vo, char *msg, size_t len);

/* The options of pass q (1..passes). */
void dyn_valid_basins_pass_opts(dyn_valid_opts_struct *o, const dyn_valid_basins_opts_t vo, int pass);

/* Per pixel k = j * nx + i. */
typedef struct
{
    int nx, ny;
    unsigned char *label;   /* dyn_valid_status, or DYN_LABEL_FORBIDDEN (proven inside a disc) */
    unsigned char *pass;    /* the pass that decided (1..), or the last tried; 0: not integrated */
    double *t_lo, *t_hi;    /* falls: contact time T* in [t_lo, t_hi] (outward rounded);
                               escapes: t_lo = t_hi = the time the criterion was proven;
                               otherwise the time reached (t_hi) */
    float *gap;             /* falls: annulus width of the capture lemma */
    float *r_esc;           /* escapes: the proven escape radius */
    int *nsteps;            /* validated steps */
    const char **reason;    /* undecided/failed: why (static strings); else NULL */
    long count[6];          /* pixels per label (0..4 dyn_valid_status, 5 in-disc) */
    long ndomain;           /* pixels not in a disc */
    long ncert;             /* certified pixels (falls-left, falls-right, escapes) */
    long nrun[4];           /* validated runs per pass */
    double pass_cpu[4];     /* process CPU seconds per pass */
    long hint_agree, hint_disagree;  /* against the floating-point labels, where both decide */
    long hint_undecided;    /* certified here, undecided in floating point */
    double seconds;         /* wall clock */
    double cpu_seconds;     /* process CPU time (all threads) */
    int threads;
}
dyn_valid_basins_struct;

typedef dyn_valid_basins_struct dyn_valid_basins_t[1];

void dyn_valid_basins_init(dyn_valid_basins_t B);
void dyn_valid_basins_clear(dyn_valid_basins_t B);

/* The exact pixel centre (balls) and initial state s[4] of pixel (i, j). */
void dyn_valid_basins_initial(arb_ptr s, const foilx_params_t p, const dyn_basins_opts_t bo,
                              int i, int j, slong prec);

/* Computes the grid of bo (its stride/halo/early fields are ignored: every
   pixel is certified by itself). hint: the floating-point labels (nx*ny,
   dyn_basins), or NULL. Returns 0, -1 for invalid options / out of memory,
   or -2 when bo->progress returned nonzero (B cleared). */
int dyn_valid_basins_compute(dyn_valid_basins_t B, const foilx_params_t p, const dyn_basins_opts_t bo,
                             const dyn_valid_basins_opts_t vo, const unsigned char *hint);

#ifdef __cplusplus
}
#endif

#endif
