/* Parameter sweeps of outcome fractions (HEURISTIC floating-point
   integration, dyn_integrate.h): for one parameter value, the outcomes
   (falls-left / falls-right / escapes / undecided) of a set of starts:
   - DYN_SWEEP_REST: rest starts p = 0 on the plane of initial positions (Fig. 5);
   - DYN_SWEEP_AIMED: speed V aimed at the origin, (2.5) (Fig. 6);
   - DYN_SWEEP_SCATTER: scattering runs from (b0, y0) at energy E (Fig. 7).
   The starts are either the pixel centres of an nx x ny grid (the b0 grid
   b0_k = blo + k (bhi - blo)/(n - 1) for scatter), computed with
   dyn_basins_compute band by band (its mirror symmetries and refinement,
   dyn_basins.h), or Monte Carlo samples, uniform on the window (on
   [blo, bhi] for scatter), drawn by a counter-based generator from (seed,
   sample index): a sample's position does not depend on the blocks, the
   threads or the processes.
   The work is cut into units: one parameter value x one block of starts
   (a band of grid rows, a run of b0 indices or of sample indices). The
   result of a unit is a function of its inputs only (OpenMP inside, results
   by index), so any distribution of the units gives the same sums. */
#ifndef FOILX_DYN_SWEEP_H
#define FOILX_DYN_SWEEP_H

#include <stdint.h>
#include <flint/fmpq.h>
#include "dyn_basins.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum { DYN_SWEEP_PARAM_A = 0, DYN_SWEEP_PARAM_Q2 = 1, DYN_SWEEP_PARAM_E = 2,
               DYN_SWEEP_PARAM_V = 3 } dyn_sweep_param;
typedef enum { DYN_SWEEP_REST = 0, DYN_SWEEP_AIMED = 1, DYN_SWEEP_SCATTER = 2 } dyn_sweep_starts;

/* "a", "q2", "E", "V"; "rest", "aimed", "scatter". */
const char *dyn_sweep_param_name(dyn_sweep_param p);
const char *dyn_sweep_starts_name(dyn_sweep_starts s);

typedef struct
{
    dyn_sweep_param param;
    dyn_sweep_starts starts;
    int nx, ny;                  /* grid (rest, aimed); nx = number of b0 values (scatter) */
    double xlo, xhi, ylo, yhi;   /* window (rest, aimed) */
    double V;                    /* aimed speed when V is not the parameter */
    double E, y0, blo, bhi;      /* scatter: energy (when not the parameter), start line, b0 range */
    long samples;                /* > 0: Monte Carlo samples per value; 0: the grid */
    uint64_t seed;
    int blocks;                  /* units per parameter value */
    int stride, symmetry, early; /* grid: dyn_basins options (stride 1 = every pixel) */
}
dyn_sweep_spec_struct;

typedef dyn_sweep_spec_struct dyn_sweep_spec_t[1];

void dyn_sweep_spec_init(dyn_sweep_spec_t sp);
/* 1 if usable; else 0 with a one-line reason. */
int dyn_sweep_spec_validate(const dyn_sweep_spec_t sp, char *msg, size_t len);

/* Outcome counts of a set of starts. count[0..4]: dyn_outcome (left, right,
   escapes, undecided, failed); count[5]: starts inside a contact disc (not
   physical: outside every fraction). */
typedef struct
{
    long count[6];
    long ntraj, nsteps, nearly;  /* trajectories integrated, accepted steps, decided early */
    double max_drift;            /* largest relative energy drift */
}
dyn_sweep_count;

void dyn_sweep_count_zero(dyn_sweep_count *c);
/* acc += u (sums, and the max of the drifts: independent of the order). */
void dyn_sweep_count_add(dyn_sweep_count *acc, const dyn_sweep_count *u);
/* Physical starts: count[0] + ... + count[4]. */
long dyn_sweep_count_physical(const dyn_sweep_count *c);
/* The four fractions over the physical starts: left, right, escapes,
   undecided (undecided includes failed runs). All 0 when there is none. */
void dyn_sweep_fractions(double *f, const dyn_sweep_count *c);

/* The Wilson score interval of a binomial proportion with x successes in n
   trials at normal quantile z (1.959963984540054 for 95 %):
   centre (x/n + z^2/(2n)) / (1 + z^2/n), half-width
   z / (1 + z^2/n) sqrt(x/n (1 - x/n)/n + z^2/(4 n^2)). n = 0 gives [0, 1]. */
void dyn_sweep_wilson(double *lo, double *hi, long x, long n, double z);
#define DYN_SWEEP_Z95 1.959963984540054

/* Two uniform numbers in [0, 1) for sample index k (splitmix64 of the seed
   and the index; 53-bit mantissas). */
void dyn_sweep_uniform2(double *u, uint64_t seed, long k);

/* The parameters and integrator settings of one parameter value: sets the
   swept parameter of p (a, q2) or *V / *E from the exact value. */
void dyn_sweep_apply(foilx_params_t p, double *V, double *E, const dyn_sweep_spec_t sp,
                     const fmpq_t value);

/* 1 if the value is usable (parameters valid, V >= 0, scatter starts with
   U(b0, y0) < E and outside the discs); else 0 with a one-line reason. */
int dyn_sweep_value_check(const dyn_sweep_spec_t sp, const foilx_params_t p, const fmpq_t value,
                          char *msg, size_t len);

/* Number of starts of one value, and the range [*first, *last) of block b
   (grid rows of the computed band, b0 indices or sample indices). */
long dyn_sweep_nstarts(const dyn_sweep_spec_t sp);
void dyn_sweep_block_range(long *first, long *last, const dyn_sweep_spec_t sp, int b);

/* The counts of unit (value, block b), p the base parameters. OpenMP
   inside. Returns 0, or -1 (invalid input, allocation failure). */
int dyn_sweep_unit(dyn_sweep_count *res, const dyn_sweep_spec_t sp, const foilx_params_t p,
                   const dyn_opts_t o, const fmpq_t value, int b);

#ifdef __cplusplus
}
#endif

#endif
