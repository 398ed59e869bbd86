/* Taylor coefficients of the solution of (1.5) AND of their derivatives with
   respect to the initial state (the variational equations), by forward-mode
   differentiation of the series recurrence of dyn_valid_taylor: every series
   of the recurrence carries its four partial derivatives (dual numbers), so
   that dcoef encloses d F_k(s0)/d s0 over every point s0 of the box.
   Used by the Lohner wrapping control (dyn_valid.c) and the periodic-orbit
   proofs (dyn_valid_periodic.h). */
#ifndef FOILX_DYN_VALID_C1_H
#define FOILX_DYN_VALID_C1_H

#include <arb.h>
#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct dyn_valid_c1_struct dyn_valid_c1_struct;
typedef dyn_valid_c1_struct *dyn_valid_c1_ptr;

/* Workspace for orders up to Kmax. */
dyn_valid_c1_ptr dyn_valid_c1_new(const model_arb_t M, slong Kmax, slong prec);
void dyn_valid_c1_free(dyn_valid_c1_ptr C);

/* coef[i*(K+1) + k] encloses the k-th coefficient of component i and
   dcoef[(4 i + j)*(K+1) + k] its derivative with respect to s_j, k = 0..K,
   for every initial point of the box s[4]. Returns 1, or 0 if the box is not
   proven to lie in the domain. K <= Kmax. */
int dyn_valid_c1_taylor(arb_ptr coef, arb_ptr dcoef, dyn_valid_c1_ptr C, arb_srcptr s, slong K);

#ifdef __cplusplus
}
#endif

#endif
