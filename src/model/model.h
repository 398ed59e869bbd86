/* The potential U of (1.4), its derivatives and the Hamiltonian flow (1.5),
   in double precision (model_d_*) and in Arb balls (model_arb_*).

   Both are computed from the literal form of (1.4) with second-order
   automatic differentiation (jet.h), so gradient and Hessian are derived in
   code, never typed in. The model_d_* functions are plain floating point
   (no guarantee); the model_arb_* functions are certified: every output ball
   contains the exact value for every point of the input balls, or is
   indeterminate (non-finite) where the input meets a contact disc. */
#ifndef FOILX_MODEL_H
#define FOILX_MODEL_H

#include <arb.h>
#include "params.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    double a, q1, q2, R, rho, m;
    double mu;  /* effective mass m + rho*pi*R^2 */
    double c;   /* rho / (4 pi) */
}
model_d_struct;

typedef model_d_struct model_d_t[1];

/* Rounds the exact parameters to the nearest doubles. */
void model_d_init(model_d_t M, const foilx_params_t p);

/* U, grad U = (U_x, U_y) and Hess U = (U_xx, U_xy, U_yy) at (x, y); any
   output may be NULL. Outside the physical domain the result is NaN/inf. */
void model_d_eval(double *U, double *grad, double *hess, const model_d_t M, double x, double y);
double model_d_U(const model_d_t M, double x, double y);

/* 1 if (x, y) lies strictly outside both closed discs (x -+ a)^2 + y^2 <= R^2. */
int model_d_in_domain(const model_d_t M, double x, double y);

/* Distances from (x, y) to the left source (-a, 0) and the right source (a, 0). */
void model_d_source_distances(double *d_left, double *d_right, const model_d_t M, double x, double y);

/* State s = (x, y, p_x, p_y). H of (1.6) and the right-hand side of (1.5). */
double model_d_hamiltonian(const model_d_t M, const double *s);
void model_d_rhs(double *ds, const model_d_t M, const double *s);

typedef struct
{
    arb_t a, q1, q2, R, rho, m, mu, c;
}
model_arb_struct;

typedef model_arb_struct model_arb_t[1];

void model_arb_init(model_arb_t M, const foilx_params_t p, slong prec);
void model_arb_clear(model_arb_t M);

/* Certified U, grad (2 balls) and Hess (3 balls: xx, xy, yy) over the box
   x times y; any output may be NULL. */
void model_arb_eval(arb_t U, arb_ptr grad, arb_ptr hess, const model_arb_t M,
                    const arb_t x, const arb_t y, slong prec);

/* Certified predicate: 1 if every point of the box lies strictly outside both
   closed contact discs, 0 if that could not be decided (never "false"). */
int model_arb_box_in_domain(const model_arb_t M, const arb_t x, const arb_t y, slong prec);

/* Certified H and right-hand side of (1.5) for a state box s[4]. */
void model_arb_hamiltonian(arb_t H, const model_arb_t M, arb_srcptr s, slong prec);
void model_arb_rhs(arb_ptr ds, const model_arb_t M, arb_srcptr s, slong prec);

#ifdef __cplusplus
}
#endif

#endif
