/* Certified periodic orbits of (1.5) by the reversing symmetries (CERTIFIED
   where res->proven says so; notes/validated.md, "Certified periodic orbits").

   U is even in y, so (1.5) has two reversors: R2 (x, y, p, t) -> (x, y, -p, -t)
   (time reversal, Fix R2 = {p = 0}) and R1 (x, y, p_x, p_y, t) ->
   (x, -y, -p_x, p_y, -t) (Fix R1 = {y = 0, p_x = 0}). A solution meeting
   Fix R2 at t = 0 and a fixed set again at t = tau > 0 is periodic:
   - DYN_VALID_BRAKE: p(tau) = 0: a brake orbit of period 2 tau, turning at
     z(0) and z(tau) (the Lyapunov orbits of the saddle x centre equilibria);
   - DYN_VALID_BRAKE_MIRROR: y(tau) = 0, p_x(tau) = 0: R1 R2 (the mirror
     y -> -y) maps the orbit to itself shifted by 2 tau, period 4 tau, turning
     at (x0, +-y0) (the symmetric orbits above the maximum's energy).
   The starts are the rest starts (x0, y0, 0, 0) of Fig. 5 on a line y = y0
   (the energy is U(x0, y0)); the unknowns (x0, tau), the two equations
   G(x0, tau) = (two components of Phi(x0, y0, 0, 0; tau)) = 0.

   Proof (2-D Krawczyk): with m = (x~, t~) (exact dyadics, refined by Newton
   from the guess), C ~ (mid DG(m))^-1 exact, the box X = m +- r and
     K = m - C G(m) + (I - C DG(X)) (X - m),
   K inside the interior of X proves a unique zero of G in X, lying in K.
   G(m) and DG(X) come from validated integrations of the state and ONE
   tangent vector d/dx0 (dyn_valid_flow_tangent, Lohner for both): G(m) from
   the point start to the exact time t~, DG(X) = [dPhi/dx0 | f(Phi)] (rows of
   the two components) over every x0 in X_x and t in X_t, i.e. a box run to
   t~ - r_t and the enclosures over the window [t~ - r_t, t~ + r_t]. G is C1 on
   X since every solution from X_x is proven to exist in the domain up to
   t~ + r_t. y0 may be a ball (a rational such as 1.8): everything is proven
   for every y0 in it.

   At a given energy E (dyn_valid_periodic_prove_energy, 3-D Krawczyk, the
   same routine): unknowns (x0, y0, tau), equations the two components of the
   kind and U(x0, y0) - E = 0 (the start (x0, y0, 0, 0) then has energy E).
   DG(X) = [dPhi/dx0 | dPhi/dy0 | f(Phi)] for the two rows (two tangent runs,
   v0 = e_x and e_y, over the start box X_x x X_y and the time window) and
   (U_x, U_y, 0) over X_x x X_y (model_arb_eval) for the energy row.

   Least period (res->least): p != 0 on (0, tau*) (brake) or (0, tau*] (mirror,
   y0 != 0) proves 2 tau* (4 tau*) least by the same reversors; p != 0 comes
   from the tube's step enclosures (mean value form at t = 0 and, brake, at
   tau*; tightened momentum enclosures between). Else least = 0, least_reason.

   Gives up (proven = 0, res->reason) when: the guess is invalid; a validated
   integration fails (a step, a disc, max_rad); Newton moves the guess by more
   than shift_tol (1 + |.|) (no orbit of this kind near the guess) or is
   singular; Krawczyk fails for every box radius up to r_max (1 + |m_i|). */
#ifndef FOILX_DYN_VALID_PERIODIC_H
#define FOILX_DYN_VALID_PERIODIC_H

#include "dyn_valid.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum
{
    DYN_VALID_BRAKE = 0,         /* p(tau) = 0, period 2 tau */
    DYN_VALID_BRAKE_MIRROR = 1,  /* y(tau) = p_x(tau) = 0, period 4 tau */
    DYN_VALID_PERIODIC_KINDS
}
dyn_valid_periodic_kind;

/* "brake", "mirror" */
const char *dyn_valid_periodic_kind_name(dyn_valid_periodic_kind k);
/* 0 and *k set, or -1 for an unknown name */
int dyn_valid_periodic_kind_from_name(dyn_valid_periodic_kind *k, const char *name);

typedef struct
{
    dyn_valid_opts_struct v; /* integrator (the method is always Lohner; defaults of
                                dyn_valid_opts_init: 64 bits, order 20, step_tol 1e-15) */
    int newton_iters;        /* Newton refinements of the guess (default 6) */
    double shift_tol;        /* largest total Newton correction, relative to 1 + |.| (default 1e-4) */
    double r_max;            /* largest Krawczyk box radius, relative to 1 + |m_i| (default 1e-6) */
    int mutate;              /* TEST HOOK (mutation test only, default 0): 1 flips the sign of
                                dG/dx0 in DG(X); 2 widens the momentum enclosure of the middle
                                tube step to contain 0 (a fake extra zero of p: the least-period
                                check must give up). Anything but 0 voids the proof. */
}
dyn_valid_periodic_opts_struct;

typedef dyn_valid_periodic_opts_struct dyn_valid_periodic_opts_t[1];

void dyn_valid_periodic_opts_init(dyn_valid_periodic_opts_t o);

typedef struct
{
    int proven;              /* 1: the theorem below holds; 0: could not decide (reason) */
    const char *reason;      /* static string when proven = 0, else NULL */
    dyn_valid_periodic_kind kind;
    int dim;                 /* 2: on the line y0 (unknowns x0, tau); 3: at the energy E (x0, y0, tau) */
    arb_t y0;                /* dim 2: the line (as given); dim 3, proven: contains y0* */
    arb_t x0;                /* proven: contains x0* (the turning point (x0*, y0)) */
    arb_t tau;               /* proven: contains tau* (the half period, or the quarter for mirror) */
    arb_t T;                 /* proven: contains the period 2 tau* (4 tau* for mirror) */
    arb_t E;                 /* proven: dim 2, contains the energy U(x0*, y0); dim 3, the given E */
    arb_struct ret[4];       /* proven: contains the state at tau* (brake: the other turning
                                point, p = 0 there; mirror: the axis crossing) */
    arb_struct box[3];       /* the Krawczyk box X ((x0, tau) or (x0, y0, tau)), unique zero of G in it */
    arb_struct dg[9];        /* DG(X) row-major, dim x dim (dim 2: dG_1/dx0, dG_1/dt, dG_2/dx0,
                                dG_2/dt; dim 3: columns x0, y0, t, rows G_1, G_2, U - E), for tests */
    double shift;            /* largest relative Newton correction of the guess */
    double r;                /* the relative box radius that succeeded (or the last tried) */
    int least;               /* 1: T is proven the LEAST period (p != 0 on (0, tau*) for brake,
                                on (0, tau*] for mirror, from the tube; see the notes);
                                0: not decided (least_reason) */
    const char *least_reason;/* static string when least = 0, else NULL */
    double least_t0, least_t1; /* least = 1: p != 0 on (0, least_t0] by the mean value form at
                                t = 0, on the steps up to least_t1 by the enclosures, and after
                                (brake) by the mean value form at tau* (floating point, for output) */
    double tube_rad;         /* largest radius of a state box or step enclosure along the tube run */
    long nsteps;             /* validated steps of all runs */
}
dyn_valid_periodic_result_struct;

typedef dyn_valid_periodic_result_struct dyn_valid_periodic_result_t[1];

void dyn_valid_periodic_result_init(dyn_valid_periodic_result_t r);
void dyn_valid_periodic_result_clear(dyn_valid_periodic_result_t r);

/* The proof from the guess (x_guess, t_guess) (floating point, e.g. from
   dyn_periodic_d_brake_on_line) on the line y0. On success the observer (may be
   NULL) has received every step of the tube run: the solutions from every
   start in res->x0 on [0, sup tau] (the step enclosures cover the orbit's
   first half (quarter); the rest is its image under R2 (and R1)).
   When proven, res->least says whether 2 tau* (4 tau*) is also proven to be
   the least period (from the tube's step enclosures; else least_reason).
   Returns res->proven (1 or 0). */
int dyn_valid_periodic_prove(dyn_valid_periodic_result_t res, const foilx_params_t p, const arb_t y0,
                             double x_guess, double t_guess, dyn_valid_periodic_kind kind,
                             const dyn_valid_periodic_opts_t o, dyn_valid_observer obs, void *arg);

/* The proof at the given energy E (a ball, e.g. an exact rational) from the
   guess (x_guess, y_guess, t_guess) (floating point; heuristic, e.g. a member
   of the Lyapunov family corrected to the energy E, dyn_periodic_d_correct).
   Proven: a unique zero (x0*, y0*, tau*) in res->box; res->x0, res->y0,
   res->tau contain it; the tube run is from the start box res->x0 x res->y0.
   Returns res->proven (1 or 0). */
int dyn_valid_periodic_prove_energy(dyn_valid_periodic_result_t res, const foilx_params_t p, const arb_t E,
                                    double x_guess, double y_guess, double t_guess, dyn_valid_periodic_kind kind,
                                    const dyn_valid_periodic_opts_t o, dyn_valid_observer obs, void *arg);

/* G(x0, t) and DG at the point x0 (exact) and exact time t from the same
   validated integration (2 + 4 balls, DG row-major); for the tests'
   mean-value check. Returns 1, or 0 with *reason. */
int dyn_valid_periodic_eval(arb_ptr G, arb_ptr DG, const foilx_params_t p, const arb_t x0, const arb_t y0,
                            const arf_t t, dyn_valid_periodic_kind kind, const dyn_valid_opts_t o,
                            const char **reason);

/* The same for the energy system: G(x0, y0, t) (3 balls) and DG (9, row-major). */
int dyn_valid_periodic_eval_energy(arb_ptr G, arb_ptr DG, const foilx_params_t p, const arb_t x0, const arb_t y0,
                                   const arb_t E, const arf_t t, dyn_valid_periodic_kind kind,
                                   const dyn_valid_opts_t o, const char **reason);

#ifdef __cplusplus
}
#endif

#endif
