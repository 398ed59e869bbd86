/* Periodic orbits of (1.5) in FLOATING POINT (heuristic, no enclosure):
   single shooting on the flow and its variational equations (GSL rk8pd),
   Gauss-Newton on an over-determined system, pseudo-arclength continuation
   of the Lyapunov families born at the equilibria of flow type
   saddle x centre (the paper's "saddle", a saddle of U), Floquet
   multipliers from the monodromy matrix, and the brake (turning) points of
   the orbits, where p = 0. Every number here is what the floating-point
   computation converged to; the certified counterpart (a Krawczyk proof
   from an approximate orbit, a point and a period) is dyn_valid.h's
   business, so orbits are reported at full precision (%.17g).

   The shooting system for u = (s[4], T, E):
     phi_T(s) - s = 0                 (4 equations, rank 3 on a family)
     <s - s_ref, f(s_ref)> = 0        (phase condition)
     H(s) - E = 0                     (energy)
   plus, in continuation, <u - u_pred, t>_W = 0 (pseudo-arclength, weights W).
   The least-squares Newton step (QR) needs no choice of which closure
   equation to drop. Folds in energy are passed because the step is in
   arclength, not in E. */
#ifndef FOILX_DYN_PERIODIC_H
#define FOILX_DYN_PERIODIC_H

#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    double epsabs;      /* integrator tolerances for the 20-dim flow (default 1e-13) */
    double epsrel;      /* (default 1e-13) */
    double tol;         /* Newton: converged when the closure |phi_T(s) - s| <= tol after a step
                           <= 1e-8 (default 1e-10) */
    int newton_max;     /* Newton iterations per member (default 12) */
    long max_steps;     /* accepted steps per integration (default 10^6) */
}
dyn_periodic_opts_struct;

typedef dyn_periodic_opts_struct dyn_periodic_opts_t[1];

void dyn_periodic_opts_init(dyn_periodic_opts_t o);

/* Integrates (1.5) and its variational equation from s0 over [0, T]
   (T may be negative: backwards). Writes s1 = phi_T(s0), Phi (row-major
   4x4, may be NULL: then the state alone is integrated) and, if drift is
   not NULL, max_t |H(t) - H(0)|. Returns 0, or -1 if the integration failed
   (left the domain, step budget). */
int dyn_periodic_d_flow(double *s1, double *Phi, double *drift, const model_d_t M, const double *s0,
                        double T, const dyn_periodic_opts_t o);

/* The accepted steps of the run from s0 over [0, T] (T < 0: backwards) as
   rows (t, x, y, px, py), malloc'ed into *rows (free it), *n of them.
   Returns 0, or -1 when the run stopped early (a contact, the step budget):
   the rows up to there are kept. */
int dyn_periodic_d_track(double **rows, long *n, const model_d_t M, const double *s0, double T,
                         const dyn_periodic_opts_t o);

/* One rk8pd step of length tau (either sign) from s0 into s1; 0 or -1. */
int dyn_periodic_d_step(double *s1, const model_d_t M, const double *s0, double tau);

/* The right-hand side f(s) of (1.5). */
void dyn_periodic_d_field(double *f, const model_d_t M, const double *s);

/* Why a family ended. */
typedef enum
{
    DYN_PERIODIC_END_MEMBERS = 0,   /* the requested number of members was reached */
    DYN_PERIODIC_END_CONTACT,       /* an orbit came within the contact gap of a circle (2.2) */
    DYN_PERIODIC_END_EQUILIBRIUM,   /* the orbit approaches another equilibrium (period grows without bound) */
    DYN_PERIODIC_END_INFINITY,      /* the orbit left the bounding radius, or E >= 0 */
    DYN_PERIODIC_END_BIFURCATION,   /* a Floquet multiplier crossed +1 or -1 (stop_at_bifurcation) */
    DYN_PERIODIC_END_PERIOD,        /* the period exceeded T_max */
    DYN_PERIODIC_END_NEWTON         /* the corrector failed at the smallest step */
}
dyn_periodic_end;

/* "members", "contact", "equilibrium", "infinity", "bifurcation", "period", "newton". */
const char *dyn_periodic_end_name(dyn_periodic_end e);

typedef struct
{
    double s[4];        /* the shooting point (x, y, px, py) on the orbit */
    double T;           /* period */
    double E;           /* energy H(s) */
    double Phi[16];     /* monodromy matrix, row-major */
    double mult_re[4], mult_im[4];  /* Floquet multipliers: [0], [1] the trivial pair (closest
                                       to 1), [2], [3] the non-trivial pair */
    double trace;       /* tr Phi - 2 = sum of the non-trivial pair (2 cosh(lambda T) for a saddle) */
    double det;         /* det Phi (1 for a symplectic map) */
    double closure;     /* |phi_T(s) - s| (max norm) */
    double drift;       /* max_t |H(t) - H(0)| over the period */
    int stable;         /* 1 if |trace| < 2 (elliptic: linearly stable), else 0 */
    int nrest;          /* brake points found (0..2): where p = 0 on the orbit */
    double rest[2][2];  /* their positions (x, y) */
    double rest_t[2];   /* their times after s */
    double rest_p[2];   /* |p| there (0 for an exact brake orbit; a measure of the locating) */
    double gap_min;     /* min over the orbit of d_k / R - 1 (distance to the contact circles) */
    double eq_min;      /* min over the orbit of the distance to the other equilibria */
    double box[4];      /* xmin, xmax, ymin, ymax of the orbit */
}
dyn_periodic_orbit_struct;

typedef dyn_periodic_orbit_struct dyn_periodic_orbit_t[1];

/* Newton at fixed energy E from the guess (s, T): phase condition through
   s_ref (the guess itself when s_ref is NULL). On success (return 0) the
   orbit's s, T, E are set and dyn_periodic_d_measure has been called;
   -1 if Newton did not converge. */
int dyn_periodic_d_correct(dyn_periodic_orbit_t orb, const model_d_t M, const double *s, double T, double E,
                           const double *s_ref, const dyn_periodic_opts_t o);

/* Fills the derived fields of orb (monodromy, multipliers, closure, drift,
   brake points, distances, box) from orb->s, orb->T; eq (n points, x y
   pairs) are the equilibria whose distance eq_min reports (may be n = 0).
   Returns 0, or -1 if the integration failed. */
int dyn_periodic_d_measure(dyn_periodic_orbit_t orb, const model_d_t M, const double *eq, int neq,
                           const dyn_periodic_opts_t o);

/* The linear limit at the equilibrium (ex, ey) with Hess U = hess there:
   the centre eigenvector v of Hess U (positive eigenvalue h), omega =
   sqrt(h / mu) (pass the certified value; <= 0: from hess), and the start
   at rest s = (e + A v, 0) with period 2 pi / omega. Returns 0, or -1 if
   Hess U has no positive eigenvalue. */
int dyn_periodic_d_linear(double *s, double *T, double *v, const model_d_t M, double ex, double ey,
                          const double *hess, double omega, double amplitude);

typedef struct
{
    int members;        /* members to compute (default 200) */
    double amplitude;   /* amplitude of the first member along v, in units of R (default 1e-3) */
    double ds;          /* first arclength step, weighted norm (default 0.02) */
    double ds_min;      /* (default 1e-6) */
    double ds_max;      /* (default 0.2) */
    double gap_stop;    /* stop when an orbit comes within d_k/R - 1 < gap_stop of a circle (1e-4) */
    double eq_stop;     /* stop when an orbit comes within eq_stop of another equilibrium (1e-4 R) */
    double r_stop;      /* stop when an orbit leaves |z| <= r_stop (default 10 (a + R)) */
    double T_max;       /* stop when T > T_max (default 50 T0) */
    int stop_at_bifurcation;  /* end the family at the first multiplier crossing of +-1 (default 0) */
    int brake;          /* when full-period shooting fails, continue the brake orbits by half-period
                           shooting from a turning point of the last member (default 1; its own
                           steps: 0.01 down to 1e-6, up to ds_max, in units of R and T0) */
    dyn_periodic_opts_struct shoot;
}
dyn_periodic_family_opts_struct;

typedef dyn_periodic_family_opts_struct dyn_periodic_family_opts_t[1];

void dyn_periodic_family_opts_init(dyn_periodic_family_opts_t o);
/* 1 if usable, else 0 with a one-line reason naming the bad value. */
int dyn_periodic_family_opts_validate(const dyn_periodic_family_opts_t o, char *msg, size_t len);

/* A bifurcation detected between members k-1 and k: trace - 2 (multiplier
   +1) or trace + 2 (multiplier -1) changed sign. */
typedef struct
{
    int member;         /* k */
    int multiplier;     /* +1 or -1 */
    double E;           /* energy, by linear interpolation of the trace */
}
dyn_periodic_bif;

typedef struct
{
    double eq[2];       /* the equilibrium the family is born at */
    double U0;          /* U there */
    double omega;       /* the linear frequency used (certified midpoint when given) */
    double T0;          /* 2 pi / omega */
    double v[2];        /* the centre eigenvector */
    int n, alloc;
    dyn_periodic_orbit_struct *orb;
    dyn_periodic_end end;
    char end_reason[512];
    int nbif;
    dyn_periodic_bif bif[16];
    int nfolds;         /* turning points of E along the family (E' changes sign) */
    int brake_from;     /* members from this index on were found by half-period brake shooting
                           (n when none) */
    double seconds;
}
dyn_periodic_family_struct;

typedef dyn_periodic_family_struct dyn_periodic_family_t[1];

void dyn_periodic_family_init(dyn_periodic_family_t F);
void dyn_periodic_family_clear(dyn_periodic_family_t F);

/* Continues the Lyapunov family born at the equilibrium (ex, ey) (its
   Hess U hess, omega the certified sqrt(h / mu) of the centre direction or
   <= 0 to take it from hess; others: the other equilibria, nothers (x, y)
   pairs, for the end test). Returns 0 when at least the first member was
   found (F->end says why it stopped), -1 on invalid options or when the
   first member did not converge (F->end_reason says why). */
int dyn_periodic_family_compute(dyn_periodic_family_t F, const model_d_t M, double ex, double ey,
                                const double *hess, double omega, const double *others, int nothers,
                                const dyn_periodic_family_opts_t o);

/* Brake orbits through the line y = y0: Newton on (x, t) for
   p(t) = 0 from the rest start (x, y0, 0, 0), from the guess (x, t).
   A solution is a brake orbit of period 2 t (by time reversibility) with
   turning points (x, y0) and phi_t(x, y0, 0, 0). Returns 0 with x, t
   and the final |p| in *pres, -1 if Newton did not converge. */
int dyn_periodic_d_brake_on_line(double *x, double *t, double *pres, const model_d_t M, double y0,
                                 const dyn_periodic_opts_t o);

/* Brake orbits symmetric under the mirror y -> -y through the line
   y = y0: Newton on (x, t) for y(t) = 0, p_x(t) = 0 from the rest start
   (x, y0, 0, 0) (the fixed set of the mirror composed with time reversal).
   A solution is a brake orbit of period 4 t from (x, y0) to (x, -y0) and
   back, crossing the axis perpendicularly. Returns 0 with x, t and the
   final |(y, p_x)| in *pres, -1 if Newton did not converge. */
int dyn_periodic_d_brake_mirror_on_line(double *x, double *t, double *pres, const model_d_t M, double y0,
                                        const dyn_periodic_opts_t o);

/* From the rest start (x, y, 0, 0): the time of the first local minimum of
   |p| after t_skip (a brake-orbit half period when the start lies on one),
   within tmax; writes |p| there into *pmin. Returns 0, -1 if none. */
int dyn_periodic_d_next_rest(double *t, double *pmin, const model_d_t M, double x, double y, double t_skip,
                             double tmax, const dyn_periodic_opts_t o);

#ifdef __cplusplus
}
#endif

#endif
