/* The foil and a fixed dipole (section 3), derived from (1.4) in code as the
   limit q1 = -q2 = M/(2a), a -> 0 (sources at (-+a, 0)).

   dyn_dipole_arb_U evaluates (1.4) in ball arithmetic (model_arb_eval) at
   a = 2^-shift with q1 = -q2 = M/(2a) at the point (r, 0): the result
   encloses U_a(r, 0), which differs from the limit U_0(r) by O(a^2) (U_a is
   even and smooth in a at fixed r > R). The default shift 40 makes that
   difference ~1e-24 relative at moderate r, far below double precision, but
   it is a truncation, not an enclosure of the limit: HEURISTIC in the sense
   of foilx (a limit taken numerically), used for figures. The radial
   symmetry of the limit is checked by tests (U_a(r cos t, r sin t)).
   The reduced system (3.3) on the level K = k of the angular momentum:
     H_k(r, p_r) = p_r^2/(2 mu) + k^2/(2 mu r^2) + U_0(r),  r > R. */
#ifndef FOILX_DYN_DIPOLE_H
#define FOILX_DYN_DIPOLE_H

#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    double M, R, rho, m, mu;
    model_arb_struct A;     /* (1.4) with a = 2^-shift, q1 = -q2 = M/(2a) */
    slong prec;
}
dyn_dipole_struct;

typedef dyn_dipole_struct dyn_dipole_t[1];

/* M, R, rho, m exact rationals given as foilx parameters: the dipole
   strength is read from p->q1 (M), R, rho, m from p; p->a, p->q2 are
   ignored. */
void dyn_dipole_init(dyn_dipole_t D, const foilx_params_t p, slong shift, slong prec);
void dyn_dipole_clear(dyn_dipole_t D);

/* U_a and dU_a/dr at (r cos t, r sin t), rounded to double (NaN if r <= R). */
void dyn_dipole_U(double *U, double *dU, dyn_dipole_t D, double r, double t);

/* U_a and grad U_a at the point (x, y), rounded to double (NaN inside). */
void dyn_dipole_grad(double *U, double *g, dyn_dipole_t D, double x, double y);

/* H_k(r, p_r) of the reduced system. */
double dyn_dipole_H(dyn_dipole_t D, double k, double r, double pr);

/* Fixed points of (3.3) (p_r = 0, dH_k/dr = 0) with r in (R, rmax): by
   sign changes on n samples and bisection (floating point). Returns count. */
int dyn_dipole_fixed_points(double *r, int max, dyn_dipole_t D, double k, double rmax, int n);

#ifdef __cplusplus
}
#endif

#endif
