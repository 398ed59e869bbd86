/* Early classification of falls, proven (ball arithmetic) for the given
   parameters: the "capture annuli".

   Around source k (at s_k) write d = |z - s_k|. With T = E - U >= mu d^2
   phidot^2 / 2, the radial equation gives
       mu d'' = mu d phidot^2 - dU/dd <= (2 (E - U) - d dU/dd) / d.
   If  F(z) = d dU/dd - 2 (E_max - U) > 0  on the whole annulus
   A_k = { R (1 + gap) <= d <= R + w_k }, then for every motion of energy
   E <= E_max, d'' < 0 while in A_k: a foil in A_k with d' <= 0 keeps
   d' < 0, cannot leave A_k outwards, and reaches d = R (1 + gap) (the contact
   event) before the time t + (d - R(1 + gap)) / |d'| (if d' < 0). So it
   falls onto source k: decided. dyn_early_certify proves F > 0 on A_k with
   model_arb_eval over polar boxes (subdivided), for the widest w_k in
   {R/2, R/4, R/8, R/16, R/32} that it can prove; a source without a proven
   annulus is not used. This is a proof about the exact ODE (1.5), not
   about the integrator: the integrated trajectory up to the entry into A_k
   remains a HEURISTIC floating-point computation. */
#ifndef FOILX_DYN_EARLY_H
#define FOILX_DYN_EARLY_H

#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    int ok[2];        /* annulus proven around the left (0) / right (1) source */
    double w[2];      /* its width beyond R (rounded down to a double) */
    double E_max;     /* valid for energies E <= E_max */
    double gap;       /* inner radius R (1 + gap) */
    long boxes;       /* boxes evaluated */
}
dyn_early_struct;

typedef dyn_early_struct dyn_early_t[1];

/* Proves the annuli for energies <= E_max (p must be valid). Returns the
   number of sources with a proven annulus (0, 1 or 2). */
int dyn_early_certify(dyn_early_t e, const foilx_params_t p, double E_max, double gap, slong prec);

/* For a state s of energy E: 0 (left) or 1 (right) if the fall onto that
   source is decided by its annulus (then *t_bound = t + the time bound),
   else -1. */
int dyn_early_decided(double *t_bound, const dyn_early_t e, const model_d_t M, double E,
                      double t, const double *s);

/* The exact rationals equal to the doubles of M (a, q1, q2, R, rho, m), for
   proofs about the model as it is integrated. Initialises p. */
void dyn_early_params(foilx_params_t p, const model_d_t M);

/* U and dU/dd at the point at distance d, angle phi from source k, from the
   polar form used by the proof (midpoints; for tests against model_d). */
void dyn_early_polar_d(double *U, double *dU, const foilx_params_t p, int k, double d, double phi);

#ifdef __cplusplus
}
#endif

#endif
