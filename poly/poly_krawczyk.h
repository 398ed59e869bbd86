/* The Krawczyk operator for square systems of two equations in two unknowns,
   in Arb balls (certified).

   For F: R^2 -> R^2 with Jacobian J, a box B = bx times by with midpoint m and
   a fixed real matrix C (approximate inverse of J(m)):
       K(B) = m - C F(m) + (I - C J(B)) (B - m).
   If K(B) lies in the interior of B, F has exactly one zero in B, and it lies
   in K(B). If K(B) and B are disjoint, F has no zero in B. (Krawczyk 1969,
   Moore; see notes/poly.md.) */
#ifndef FOILX_POLY_KRAWCZYK_H
#define FOILX_POLY_KRAWCZYK_H

#include <arb.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Evaluates F (f[2], may be NULL) and its Jacobian (jac[4] row-major:
   dF0/dx, dF0/dy, dF1/dx, dF1/dy; may be NULL) over the box x times y.
   The enclosures must contain the values at every point of the box;
   non-finite balls are allowed (the test then fails). */
typedef void (*poly_krawczyk_fn)(arb_ptr f, arb_ptr jac, const arb_t x, const arb_t y,
                                 void *data, slong prec);

enum { POLY_KRAWCZYK_UNKNOWN = 0, POLY_KRAWCZYK_UNIQUE = 1, POLY_KRAWCZYK_NONE = -1 };

/* One Krawczyk step on the box (bx, by). Returns POLY_KRAWCZYK_UNIQUE (then
   (kx, ky) = K(B) encloses the unique zero of F in B), POLY_KRAWCZYK_NONE
   (F has no zero in B) or POLY_KRAWCZYK_UNKNOWN. kx, ky may alias bx, by. */
int poly_krawczyk_step(arb_t kx, arb_t ky, poly_krawczyk_fn F, void *data,
                       const arb_t bx, const arb_t by, slong prec);

/* Given a box (x, y) already proven to hold exactly one zero of F, shrinks it
   by iterating B <- K(B) ∩ B (each iterate still holds the zero) until the
   radii are at most 2^-bits max(|mid|, scale), raising the working precision
   from prec up to prec_max when an iteration stops contracting. Returns 1
   when the accuracy is reached, 0 otherwise (the box is then still valid). */
int poly_krawczyk_refine(arb_t x, arb_t y, poly_krawczyk_fn F, void *data, slong bits,
                         const arb_t scale, slong prec, slong prec_max);

#ifdef __cplusplus
}
#endif

#endif
