/* Certified classification of an equilibrium of the foil from a box that
   contains it: Hess U, its eigenvalues h0 <= h1, lambda_i = sqrt(-h_i/mu)
   and the types, from the literal potential's jets (model_arb_eval). */
#ifndef FOILX_POLY_CLASSIFY_H
#define FOILX_POLY_CLASSIFY_H

#include "model.h"
#include "poly_equilibria.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Fills e->U, e->hess, e->h, e->lambda and the types from the box (e->x, e->y).
   det > 0, tr < 0: maximum / saddle-saddle; det > 0, tr > 0: minimum /
   center-center; det < 0: saddle / saddle-center (signs proven in balls);
   lambda is real when h < 0 and imaginary when h > 0 (the other part exactly
   0). exact_zero (on the axis only, where U_xy = 0 exactly): bit 1 if
   U_xx = 0 exactly, bit 2 if U_yy = 0 exactly (proven by the caller); the
   point is then degenerate. Returns 1 if the types are decided (or exactly
   degenerate), 0 if the sign of det could not be proven (types undecided). */
int poly_equilibrium_classify(poly_equilibrium_struct *e, int exact_zero, const model_arb_t M, slong prec);

/* The type of U at the box (x, y) from the proven signs of det and trace of
   Hess U: POTENTIAL_SADDLE (det < 0), POTENTIAL_MAXIMUM / _MINIMUM (det > 0,
   trace < 0 / > 0), else POTENTIAL_UNDECIDED (counting tables use this). */
int poly_hessian_type(const model_arb_t M, const arb_t x, const arb_t y, slong prec);

#ifdef __cplusplus
}
#endif

#endif
