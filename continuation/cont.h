/* Numerical (heuristic) pseudo-arclength continuation of the equilibria
   grad U(x, y; lambda) = 0 of (1.4) in one parameter lambda (a, q1 or q2).

   Everything here is floating point (cont_d_*): no result is certified.
   Predictor: unit tangent of the solution curve in (x, y, lambda), from the
   bordered system [J; t_prev^T] t = e_3 (GSL LU). Corrector: Newton on
   [grad U; t^T (u - u_pred)] = 0. Step control: AUTO's rule (grow after
   fast convergence, halve after failure or a sharp turn).

   Test functions along a branch: the lambda-component of the tangent
   (folds) and the bordered determinant det [J; t^T] (branch points). Folds
   are refined by Newton on (U_x, U_y, det Hess U) = 0; pitchforks of the
   y -> -y symmetry on the axis subspace (U_x, U_yy)(x, 0, lambda) = 0 and,
   for q1 = q2, pitchforks of x -> -x on (U_y, U_xx)(0, y, lambda) = 0: those
   systems are regular at a symmetry-breaking pitchfork, so Newton converges
   quadratically and the location is reported with the last Newton step.
   At a pitchfork all four emanating half-branches are followed, also when
   it is met first from a side branch. */
#ifndef FOILX_CONT_H
#define FOILX_CONT_H

#include <stdio.h>
#include <flint/flint.h>
#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum { CONT_PARAM_A = 0, CONT_PARAM_Q1 = 1, CONT_PARAM_Q2 = 2 } cont_param;

/* Heuristic classification from the floating-point Hessian. */
typedef enum
{
    CONT_POT_MAXIMUM, CONT_POT_MINIMUM, CONT_POT_SADDLE, CONT_POT_DEGENERATE
}
cont_pot_type;

typedef enum
{
    CONT_SP_START,          /* a seed equilibrium */
    CONT_SP_FOLD,           /* limit point in lambda */
    CONT_SP_PITCHFORK_Y,    /* branch point breaking y -> -y */
    CONT_SP_PITCHFORK_X,    /* branch point breaking x -> -x (q1 = q2) */
    CONT_SP_BRANCH_POINT,   /* bordered determinant changed sign, unclassified */
    CONT_SP_TYPE_CHANGE,    /* Hessian type changed (det Hess U = 0) */
    CONT_SP_RANGE_END,      /* lambda reached the end of the range */
    CONT_SP_CONTACT,        /* the equilibrium reached a contact circle */
    CONT_SP_ESCAPE,         /* the equilibrium left every bounded box */
    CONT_SP_STALLED         /* step below the minimum (reason in note) */
}
cont_special_kind;

typedef struct
{
    double lambda, x, y, U;
    double h[2];           /* eigenvalues of Hess U, h[0] <= h[1] */
    cont_pot_type type;
    int certified;         /* 1: a Krawczyk box proven to hold exactly one equilibrium at this
                              lambda (exactly the double value); -1: not proven; 0: not tried */
}
cont_point_struct;

typedef struct
{
    cont_special_kind kind;
    double lambda, x, y;
    double dlambda;        /* last Newton correction of lambda (refined points) */
    double residual;       /* max-norm of the refined system's residual */
    int branch;            /* branch on which it was met (-1: none) */
    slong index;           /* index of the point after it on that branch */
    int refined;           /* 1 if Newton on the extended system converged */
    /* contact and escape events: where the branch meets the boundary, estimated
       by extrapolating along the last tangent (contact: the gap to 0; escape:
       1/|(x, y)| to 0); NAN if the branch does not head there */
    double lambda_end;
    double gap;            /* contact: distance to the nearest circle minus R at the last point */
    int circle;            /* contact: -1 the circle around (-a, 0), +1 around (a, 0), 2 both
                              (they touch at the origin, a = R); 0 otherwise */
    char note[160];
}
cont_special_struct;

typedef struct
{
    slong n, alloc;
    cont_point_struct *pt;
    cont_special_kind end;   /* why the branch stopped */
    int from_special;        /* index into the specials it starts at, or -1 */
}
cont_branch_struct;

typedef struct
{
    slong nbranch, alloc_branch;
    cont_branch_struct *br;
    slong nspecial, alloc_special;
    cont_special_struct *sp;
    slong nseeds;
    int certified_seeds;     /* 1 if the seeds came from the certified enumeration */
}
cont_result_struct;

typedef cont_result_struct cont_result_t[1];

typedef struct
{
    cont_param param;
    double lo, hi;           /* the range of lambda */
    double h0, hmin, hmax;   /* arclength steps (hmax 0: (hi - lo)/40) */
    slong max_steps;         /* per branch */
    slong max_branches;
    double newton_tol;       /* on the Newton step (max-norm) */
    double refine_tol;       /* wanted |Delta lambda| of refined special points */
    double escape;           /* stop when |(x, y)| exceeds this (0: 50 (a + R)) */
    int seed_samples;        /* values of lambda seeded (>= 1; ends included) */
}
cont_opts_struct;

typedef cont_opts_struct cont_opts_t[1];

void cont_opts_init(cont_opts_t o);   /* param a, range [1, 3] */
void cont_result_init(cont_result_t r);
void cont_result_clear(cont_result_t r);

const char *cont_param_name(cont_param p);
const char *cont_pot_type_name(cont_pot_type t);
/* Type of the linearised 4-D flow at a critical point of U of that type:
   maximum -> saddle-saddle, saddle -> saddle-center, minimum -> center-center. */
const char *cont_phase_type_name(cont_pot_type t);
const char *cont_special_kind_name(cont_special_kind k);

/* The model at parameter value lambda (the base model with one field replaced). */
void cont_d_model_at(model_d_t M, const model_d_t base, cont_param param, double lambda);
/* F = grad U (2), J = [dF/dx dF/dy dF/dlambda] (2 x 3, row-major). J may be
   NULL. dF/dlambda is a central difference (heuristic). */
void cont_d_eval(double *F, double *J, const model_d_t base, cont_param param, const double *u);
cont_pot_type cont_d_classify(double *h, const double *hess);
void cont_d_point_set(cont_point_struct *p, const model_d_t base, cont_param param, const double *u);

/* Equilibria at lambda found by Newton from a grid of starts (heuristic):
   writes up to nmax points (x, y) into xy, returns how many. */
slong cont_d_seed_grid(double *xy, slong nmax, const model_d_t base, cont_param param, double lambda);

/* Newton at fixed lambda from (x, y); returns 1 on convergence. */
int cont_d_newton_fixed(double *xy, const model_d_t base, cont_param param, double lambda, double tol);

/* Refinements; u = (x, y, lambda) in and out. Each returns 1 on convergence
   and stores the last |Delta lambda| and the residual. */
int cont_d_refine_fold(double *u, double *dlam, double *res, const model_d_t base, cont_param param, double tol);
int cont_d_refine_pitchfork_y(double *u, double *dlam, double *res, const model_d_t base, cont_param param, double tol);
int cont_d_refine_pitchfork_x(double *u, double *dlam, double *res, const model_d_t base, cont_param param, double tol);

/* Runs the whole continuation: seeds at opts->seed_samples values of lambda
   (the given seeds xy[nseed] at lambda = lo are used first if nseed > 0,
   e.g. certified equilibria; certified flags the result accordingly), both
   directions from each seed not already on a traced branch, and all
   branches through the pitchforks met. Returns 0 on success. */
int cont_d_run(cont_result_t res, const model_d_t base, const double *xy, slong nseed,
               int certified, const cont_opts_t opts);

/* On request: certifies every continued point with the core's Krawczyk
   test (poly_krawczyk_step on grad U from model_arb_eval) on a box of
   radius 1e-8 (1 + |(x, y)|) around it, with the parameter equal to the
   point's double value as an exact rational; p gives the other parameters.
   Sets pt->certified and returns the number of certified points. */
slong cont_certify_points(cont_result_t r, const foilx_params_t p, cont_param param);

/* CSV (one row per point) and JSON (branches, points, special points). */
void cont_write_csv(FILE *fp, const cont_result_t r, cont_param param);
void cont_write_json(FILE *fp, const cont_result_t r, cont_param param, const char *params_text);

#ifdef __cplusplus
}
#endif

#endif
