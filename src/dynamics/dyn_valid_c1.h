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
#include "dyn_valid.h"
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

/* The flow of the box X0 to the exact time T >= 0 with one tangent vector v0
   (4 balls), Lohner method for the state and for the tangent (o->method is
   ignored; o->prec, order, step_tol, max_rad, max_steps, remainder_scale are
   used): X1 encloses Phi(x0, T) and V1 encloses DPhi(x0, T) v for every x0 in
   X0 and v in v0. With dT (exact, may be NULL or 0) > 0, also Nw encloses
   Phi(x0, t) and Vw encloses DPhi(x0, t) v for every t in [T, T + dT].
   obs (may be NULL) gets every step: exact times t0 < t1, the enclosure over
   [t0, t1] and the state box at t1. *nsteps (may be NULL) is increased by the
   steps taken, *max_rad (may be NULL) raised to the largest state radius.
   Returns 1, or 0 with *reason (static string) when a step fails. */
int dyn_valid_flow_tangent(arb_ptr X1, arb_ptr V1, arb_ptr Nw, arb_ptr Vw, const foilx_params_t p,
                           arb_srcptr X0, arb_srcptr v0, const arf_t T, const arf_t dT,
                           const dyn_valid_opts_t o, dyn_valid_observer obs, void *arg,
                           long *nsteps, double *max_rad, const char **reason);

#ifdef __cplusplus
}
#endif

#endif
