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
#include "poly_atlas.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The point of the strip {A > 0, -1 <= k <= 1} equivalent to p: A = a/R,
   k = q2/q1 when |q2| <= |q1| (mirrored = 0), else k = q1/q2 (mirrored = 1:
   the equilibria of p are those of (A, k) mirrored x -> -x, then scaled by R).
   Returns 0 (and sets nothing) when q1 = q2 = 0 or a, R are not positive. */
int atlas_reduce_params(fmpq_t A, fmpq_t k, int *mirrored, const foilx_params_t p);

/* ---- the count from the closed forms (cont_atlas_count.c) ---- */

enum { ATLAS_OK = 0, ATLAS_UNDECIDED = 1, ATLAS_ERROR = 2 };

typedef struct
{
    int status;                /* ATLAS_OK: complete and certified */
    slong n_axis, n_off;       /* on y = 0; off it (y and -y counted) */
    slong n_saddle, n_max, n_min, n_type_undecided;   /* types of U */
    char reason[200];
}
atlas_count_struct;

/* The certified number and types of the equilibria at (a, k) = (a0, k0)
   (R = 1, q1 = 1, q2 = k0) from the elimination E: on the axis the real
   roots of the carrier L5(x, a0, k0) outside the discs; off it the two roots
   x of Q(x, a0, k0) with y^2 = (U0 + V0 x)/W (closed form, radicals of
   degree 2), kept when real, y^2 > 0 and outside the discs. Certified
   (ATLAS_OK) when the exact conditions under which the generic
   factorisation specialises hold at the point (notes/atlas.md: k0 not in
   {0, -1, 1}, Q(., a0, k0) square-free and prime to the other factors of
   Res_Y(P, G), the leading coefficients in y^2 of P and G not zero there,
   the fibres over the spurious abscissae as generic); otherwise
   ATLAS_UNDECIDED with the reason (the general enumeration decides there).
   ATLAS_ERROR: a0 <= 0 or E not proven. */
int atlas_count_closed(atlas_count_struct *res, const poly_atlas_system_t S, const poly_atlas_elim_t E,
                       const fmpq_t a0, const fmpq_t k0);

#ifdef __cplusplus
}
#endif

#endif
