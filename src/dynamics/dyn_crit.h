/* Critical points of U (equilibria) in FLOATING POINT, for marking figures
   while no certified list is at hand: Newton's method on grad U = 0 (the
   Hessian from model_d_eval) from a grid of seeds, deduplicated. HEURISTIC:
   no completeness, no enclosure; every figure and table that uses these
   says "floating point, not certified". The certified list is
   poly/poly_equilibria.h. */
#ifndef FOILX_DYN_CRIT_H
#define FOILX_DYN_CRIT_H

#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    double x, y, U;
    double hess[3];
    int index;   /* Morse index: 0 minimum, 1 saddle, 2 maximum, -1 degenerate */
    int certified;  /* 1: from poly_equilibria (x, y, U the midpoints of certified
                       balls, the type proven); 0: floating point */
    double xrad, yrad;  /* radii of the certified box (0 for floating point) */
}
dyn_crit_point;

/* Finds critical points in [xlo, xhi] x [ylo, yhi] (seeds on an n x n grid
   and 4n on each of the lines y = 0 and x = 0);
   writes at most max of them sorted by x then y, returns how many were
   found. y -> -y symmetric pairs are both listed. */
int dyn_crit_d_find(dyn_crit_point *pts, int max, const model_d_t M, double xlo, double xhi,
                    double ylo, double yhi, int n);

/* The equilibria for figures: the certified list of poly_equilibria_solve
   when it is certified (then *certified = 1 and the list is provably
   complete); otherwise the floating-point search above over
   [-4(a+R), 4(a+R)]^2 (*certified = 0, reason written). Returns the count. */
int dyn_crit_find(dyn_crit_point *pts, int max, int *certified, char *reason, size_t len,
                  const foilx_params_t p);

/* "certified (complete list, poly_equilibria)" or "floating point, not certified". */
const char *dyn_crit_label(int certified);

/* Zeros of U_x(x, 0) on the invariant line in (lo, hi), by sign changes on
   n samples and bisection; returns how many (at most max). */
int dyn_crit_d_line(double *xs, int max, const model_d_t M, double lo, double hi, int n);

#ifdef __cplusplus
}
#endif

#endif
