/* The certified atlas of the equilibria over the whole parameter space
   (notes/atlas.md).

   The parameter space: the equilibria of (1.4) and their types depend only
   on A = a/R and on k = q2/q1 with |k| <= 1 (atlas_reduce_params), by three
   exact symmetries of U (checked in tests/continuation/t_atlas_symmetry.c):
   scaling U(lx, ly; la, lR, mq1, mq2) = m^2 U(x, y; a, R, q1, q2), the mirror
   U(-x, y; q2, q1) = U(x, y; q1, q2), and the sign (q1, q2) -> (-q1, -q2)
   (U unchanged, a special case of the scaling with m = -1). */
#ifndef FOILX_CONT_ATLAS_H
#define FOILX_CONT_ATLAS_H

#include <flint/fmpq.h>
#include "params.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The point of the strip {A > 0, -1 <= k <= 1} equivalent to p: A = a/R,
   k = q2/q1 when |q2| <= |q1| (mirrored = 0), else k = q1/q2 (mirrored = 1:
   the equilibria of p are those of (A, k) mirrored x -> -x, then scaled by R).
   Returns 0 (and sets nothing) when q1 = q2 = 0 or a, R are not positive. */
int atlas_reduce_params(fmpq_t A, fmpq_t k, int *mirrored, const foilx_params_t p);

#ifdef __cplusplus
}
#endif

#endif
