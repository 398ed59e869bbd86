/* Trajectories of the foil: numerical integration of (1.5) with GSL odeiv2,
   with located events. HEURISTIC (floating point, no enclosure): the outcome
   of a run is what the integrator saw, within its tolerances.

   Events, checked after every accepted step and located inside the step by
   regula falsi (Illinois) on re-taken single steps from the step's start:
   - falls onto the left/right source: the distance d from the centre to the
     source reaches R (1 + contact_gap). U -> -inf at d = R (a logarithmic
     singularity) and 1 - R^2/d^2 loses digits in double as d -> R, so the
     event is declared at the small relative gap contact_gap (default 1e-4);
     the foil is then moving into the source, and reaches d = R after a
     further time of about contact_gap R / |d'| (res->t_contact; an upper
     bound when the radial acceleration points into the source, as it does
     near the contact where the attraction ~ 1/(d - R) dominates). The gap
     1e-4 keeps the drift of the paper's cases below 1e-9 (at 1e-6 the
     conditioning of U near the circle, ~ q^2 eps / gap, gives ~1e-8).
   - escapes to infinity: E = H > 0, |z| >= r_far, z.p > 0 (moving out), and
     |U| + |z.grad U| <= E/2 at the current point. Then d(z.p)/dt = 2(E - U) -
     z.grad U >= E > 0 while that bound holds, so |z| grows for ever provided
     |U| and |z.grad U| (both O(1/|z|^2) at large |z|) keep decreasing beyond
     r_far: the one assumption (stated, not proven) of this test.
   - time limit tmax: "undecided".
   - with opts->early (dyn_early.h): entering a proven capture annulus of a
     source while moving towards it decides the fall at once.
   The relative energy drift of a run is max over accepted steps of
   |H(t) - H(0)| / (T(0) + |U(0)|) with T the kinetic energy.
   GSL: the options are validated before GSL sees them and the right-hand
   side reports states outside the domain by return codes, so the steppers
   come back with return codes and GSL's error handler is not reached
   (tests/api/t_api_dynamics.c counts its calls over every method: none);
   the library never sets the handler (the command line switches it off
   anyway, as a second line of defence). */
#ifndef FOILX_DYN_INTEGRATE_H
#define FOILX_DYN_INTEGRATE_H

#include <gsl/gsl_odeiv2.h>
#include "model.h"
#include "dyn_early.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Progress report: called now and then (from one thread) with the work done
   of the current stage; NULL (the default): silent. The library never prints. */
typedef void (*dyn_progress_fn)(void *data, const char *stage, long done, long total);

typedef enum
{
    DYN_FALLS_LEFT = 0, DYN_FALLS_RIGHT = 1, DYN_ESCAPES = 2, DYN_UNDECIDED = 3, DYN_FAILED = 4
}
dyn_outcome;

/* "falls-left", "falls-right", "escapes", "undecided", "failed". */
const char *dyn_outcome_name(dyn_outcome o);

/* The method table: name, GSL stepper, and whether it needs the Jacobian. */
typedef struct
{
    const char *name;
    const gsl_odeiv2_step_type **type;
    int implicit;
    const char *description;
}
dyn_method;

/* NULL-terminated table; the first entry (rk8pd) is the default. */
extern const dyn_method dyn_methods[];
const dyn_method *dyn_method_find(const char *name);
/* Names joined by '|' (a constant built once, thread-safe), for help texts and cli_choice. */
const char *dyn_method_names(void);

typedef struct
{
    const char *stepper;  /* a dyn_methods name (default "rk8pd") */
    double epsabs;        /* absolute tolerance per step (default 1e-12) */
    double epsrel;        /* relative tolerance per step (default 1e-12) */
    double h0;            /* first step (default 1e-3) */
    double tmax;          /* time limit (default 200) */
    double contact_gap;   /* relative gap d/R - 1 of the contact event (default 1e-4) */
    double r_far;         /* escape radius; <= 0: automatic, 10 (a + R) */
    long max_steps;       /* accepted-step budget, then "undecided" (default 10^6) */
    int locate;           /* locate events inside the step (default 1) */
    const dyn_early_struct *early;  /* proven capture annuli (dyn_early.h), or NULL (default) */
}
dyn_opts_struct;

typedef dyn_opts_struct dyn_opts_t[1];

void dyn_opts_init(dyn_opts_t o);
/* 1 if the options are usable; otherwise 0 with a one-line reason naming
   the bad value in msg. */
int dyn_opts_validate(const dyn_opts_t o, char *msg, size_t len);

typedef struct
{
    dyn_outcome outcome;
    double t;             /* event time (or the time reached) */
    double t_contact;     /* falls: t + (d - R)/|d'|, the extrapolated contact */
    double s[4];          /* state at t */
    double H0;            /* H at t = 0 */
    double drift;         /* relative energy drift, see above */
    int early;            /* 1 if the fall was decided by a capture annulus (then t is the
                             time of the decision and t_contact a proven upper bound of
                             the time the contact event is reached) */
    long nsteps;          /* accepted steps */
    long nrhs;            /* right-hand side evaluations */
    const char *reason;   /* for undecided/failed: why (static string) */
}
dyn_result_struct;

typedef dyn_result_struct dyn_result_t[1];

/* The time a run is reported with (basins, scatter): t, or for a fall
   decided early the proven upper bound t_contact of its contact time. */
static inline double dyn_result_time(const dyn_result_t r)
{
    return r->early ? r->t_contact : r->t;
}

/* Called with every accepted state (t = 0 first, the event state last);
   a non-zero return stops the run as "undecided" (reason "stopped"). */
typedef int (*dyn_observer)(void *arg, double t, const double *s);

typedef struct
{
    model_d_struct M;
    dyn_opts_struct opts;
    const dyn_method *method;
    gsl_odeiv2_system sys;
    gsl_odeiv2_driver *drv;
    gsl_odeiv2_step *loc;  /* rk8pd stepper used to locate events */
    double r_far;
    long nrhs;
}
dyn_integrator_struct;

typedef dyn_integrator_struct dyn_integrator_t[1];

/* Returns 0, or -1 if the options are invalid or allocation failed. One
   integrator per thread. */
int dyn_integrator_init(dyn_integrator_t integ, const model_d_t M, const dyn_opts_t o);
void dyn_integrator_clear(dyn_integrator_t integ);

/* Integrates from s0 = (x, y, p_x, p_y). s0 must lie in the physical domain
   (outside both contact discs); otherwise the outcome is DYN_FAILED. */
void dyn_integrator_run(dyn_result_t res, dyn_integrator_t integ, const double *s0,
                        dyn_observer obs, void *arg);

/* grad U (and U if not NULL) at (x, y) by first-order forward automatic
   differentiation of (1.4): the same expression as model_d_eval, without
   the Hessian (about twice as fast). */
void dyn_d_grad(double *U, double *grad, const model_d_t M, double x, double y);

/* The event function of the contact with source k (0 left, 1 right):
   d_k / R - 1 - contact_gap. */
double dyn_d_contact_gap(const model_d_t M, int k, double gap, double x, double y);

#ifdef __cplusplus
}
#endif

#endif
