/* Validated integration of (1.5) in Arb ball arithmetic (CERTIFIED where the
   status says so), Taylor-model style as in CAPD's C0 direct method.

   State s = (x, y, p_x, p_y) as four balls. One step from a box X0 at the
   exact time t (a dyadic number):
     1. Taylor coefficients F_k(X0), k <= K, of the solution by automatic
        differentiation of series: grad U of (1.4) is written as rational
        functions of the squared distances D1, D2 and of W = D1 D2 + N3 (the
        argument of the third logarithm times D1 D2), whose series and
        reciprocals are built coefficient by coefficient (dyn_valid_taylor).
     2. A priori enclosure: a box B with X0 + [0,h] f(B) contained in B and
        D1 - R^2, D2 - R^2, W proven positive on B (first-order Picard test).
        Then every solution from X0 exists on [t, t+h] and stays in B.
     3. X(t+h) = sum_k F_k(X0) h^k + F_{K+1}(B) h^(K+1) (Lagrange remainder;
        the system is autonomous, so the (K+1)-th coefficient at any point of
        the solution is F_{K+1} there, and that point lies in B).
   Wrapping: plain interval (direct) method, no Lohner QR (notes/validated.md
   says why and what it costs). The energy H(X(t)) is checked against H(X0)
   (disjoint balls = failure, a bug); with opts->energy_tighten the larger
   momentum component is intersected with its value from the energy integral.

   Outcomes (dyn_valid_outcome), each a theorem about the exact solution of
   (1.5) from every point of the initial box:
   - falls left/right: the solution exists with both distances d_k > R on
     [0, t_lo] and reaches d_k = R (the contact circle) at a time T* in the
     ball res->t (lower end >= t_lo). Proof at the event: the state box at
     t_lo lies in the annulus A_k = {R < d_k <= R (1 + gap)} and moves towards
     source k (d_k' < 0), and in A_k, for every state of energy <= E_max,
     d_k'' < 0 (the capture lemma of notes/validated.md, proven in Arb over
     sectors covering A_k). Then T* <= t_lo + (d_k - R)/|d_k'|, and T* is at
     least t_lo plus a lower sum of int dd / w(d), w the bound of |d_k'| from
     the energy (notes/validated.md). The momentum
     is unbounded at T* (U -> -inf logarithmically at d_k = R), so the state
     enclosure is the one at t_lo (res->s, res->t_state).
   - escapes: H > 0 is proven, and at t = res->t_state the state box has
     |z| >= r_esc and z.p > 0, where r_esc is chosen so that
     2 H - 2 sup |U| - sup |z.grad U| > 0 for |z| >= r_esc (explicit bounds,
     notes/validated.md): |z| then grows for ever, no contact occurs.
   - undecided (res->reason says why): time limit, step budget, enclosure
     radius above max_rad (1 + |x_i|), step size underflow, a contact whose
     capture lemma cannot be proven (e.g. q_k = 0): long runs (t ~ 30 near
     Fig. 5's separating curve) outgrow max_rad with the direct method.
   - failed: the initial box is not proven to lie in the physical domain, or
     the energy check failed (never expected). */
#ifndef FOILX_DYN_VALID_H
#define FOILX_DYN_VALID_H

#include <arb.h>
#include "params.h"
#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Same numbering as dyn_outcome (dyn_integrate.h). */
typedef enum
{
    DYN_VALID_FALLS_LEFT = 0, DYN_VALID_FALLS_RIGHT = 1, DYN_VALID_ESCAPES = 2,
    DYN_VALID_UNDECIDED = 3, DYN_VALID_FAILED = 4
}
dyn_valid_status;

/* "falls-left", "falls-right", "escapes", "undecided", "failed". */
const char *dyn_valid_status_name(dyn_valid_status s);

/* Wrapping control (notes/validated.md, section 3). */
typedef enum
{
    DYN_VALID_DIRECT = 0,   /* one box per time, coefficients over that box */
    DYN_VALID_LOHNER = 1,   /* Lohner QR parallelepiped with the variational series */
    DYN_VALID_METHODS
}
dyn_valid_method;

/* "direct", "lohner" */
const char *dyn_valid_method_name(dyn_valid_method m);
/* 0 and *m set, or -1 for an unknown name */
int dyn_valid_method_from_name(dyn_valid_method *m, const char *name);

typedef struct
{
    dyn_valid_method method; /* default DYN_VALID_DIRECT */
    slong prec;          /* working precision in bits (default 64) */
    slong order;         /* Taylor order K (default 20, range 2..60) */
    double step_tol;     /* target radius of the remainder per step, relative to
                            1 + |state| (default 1e-15) */
    double tmax;         /* time limit (default 200) */
    double max_rad;      /* undecided when a state ball is wider: radius > max_rad (1 + |x_i|)
                            for a component x_i (default 1e-4) */
    long max_steps;      /* step budget (default 100000) */
    double contact_gap;  /* largest annulus width g: A_k = {R < d_k <= R (1 + g)}; if its
                            lemma is not proven, g/4, g/16, ... down to 1e-8 g are tried
                            (default 0.1) */
    double t_tol;        /* after the contact is certified, steps continue inside the
                            annulus until the contact-time ball is narrower (radius)
                            than t_tol or a step fails (default 1e-6) */
    long refine_steps;   /* at most this many such steps (default 400) */
    int energy_tighten;  /* intersect the larger momentum component with its value from the
                            energy integral (default 1; never replaces the enclosure) */
    double remainder_scale; /* TEST HOOK (mutation test only): the remainder is
                            multiplied by it. Anything but 1 voids every guarantee.
                            Default 1. */
}
dyn_valid_opts_struct;

typedef dyn_valid_opts_struct dyn_valid_opts_t[1];

void dyn_valid_opts_init(dyn_valid_opts_t o);

typedef struct
{
    dyn_valid_status status;
    arb_t t;             /* falls: ball containing the contact time T*; escapes: the
                            (exact) time the criterion was proven; otherwise the time
                            reached */
    arb_t t_state;       /* exact time of the state enclosure res->s */
    arb_struct s[4];     /* enclosure of the state at t_state, for every initial point */
    arb_t H0;            /* enclosure of the energy of the initial box */
    double gap;          /* falls: the annulus width g used */
    double r_esc;        /* escape radius (0 when H > 0 was not proven) */
    long nsteps;         /* validated steps (including the refinement at a contact) */
    double max_rad;      /* largest state radius seen */
    const char *reason;  /* undecided/failed: why (static string); falls: why the refinement
                            of the contact-time ball stopped before t_tol, or NULL */
}
dyn_valid_result_struct;

typedef dyn_valid_result_struct dyn_valid_result_t[1];

void dyn_valid_result_init(dyn_valid_result_t r);
void dyn_valid_result_clear(dyn_valid_result_t r);

/* Called after every validated step with the exact times t0 < t1, the
   enclosure of all solutions over [t0, t1] (box B, 4 balls) and the state
   enclosure at t1; a non-zero return stops the run (undecided, "stopped"). */
typedef int (*dyn_valid_observer)(void *arg, const arb_t t0, const arb_t t1,
                                  arb_srcptr B, arb_srcptr s1);

/* The certified outcome from the state box state0[4] (it may be wide; points
   are balls of radius 0). Returns res->status. */
int dyn_valid_outcome(dyn_valid_result_t res, const foilx_params_t p, arb_srcptr state0,
                      const dyn_valid_opts_t o);
int dyn_valid_outcome_obs(dyn_valid_result_t res, const foilx_params_t p, arb_srcptr state0,
                          const dyn_valid_opts_t o, dyn_valid_observer obs, void *arg);

/* Event data shared by many starts (basins): the capture lemmas of both
   sources proven for energies <= E_max (widths gap[k], lower bounds vmin[k] of
   the regular part V over the annuli) and the escape radius for energies
   >= E_lo (0 if E_lo <= 0 or none found). A start whose energy ball is above
   E_max (or below E_lo) computes its own. */
typedef struct
{
    arb_t E_max, E_lo;
    int lemma[2];
    double gap[2];
    arf_struct vmin[2];
    double r_esc;
}
dyn_valid_events_struct;

typedef dyn_valid_events_struct dyn_valid_events_t[1];

void dyn_valid_events_init(dyn_valid_events_t ev);
void dyn_valid_events_clear(dyn_valid_events_t ev);
/* Proves the lemmas (widths o->contact_gap, /4, ...) and the escape radius
   at precision o->prec. */
void dyn_valid_events_prepare(dyn_valid_events_t ev, const foilx_params_t p, const arb_t E_lo,
                              const arb_t E_max, const dyn_valid_opts_t o);
/* dyn_valid_outcome_obs with shared event data (ev may be NULL, obs may be NULL). */
int dyn_valid_outcome_ev(dyn_valid_result_t res, const foilx_params_t p, arb_srcptr state0,
                         const dyn_valid_opts_t o, const dyn_valid_events_t ev,
                         dyn_valid_observer obs, void *arg);

/* Taylor coefficients of the solution of (1.5) through every point of the box
   s[4]: coef[i*(K+1) + k] encloses the k-th coefficient of component i, for
   k = 0..K. Returns 1, or 0 if the box is not proven to lie in the domain
   (D_k > R^2, W > 0 on it). */
int dyn_valid_taylor(arb_ptr coef, const model_arb_t M, arb_srcptr s, slong K, slong prec);

/* The capture lemma of source k (0 left, 1 right) on the annulus
   R < d_k <= R (1 + gap) for energies <= E_max: 1 if proven, else 0. */
int dyn_valid_capture_lemma(const model_arb_t M, int k, double gap, const arb_t E_max, slong prec);

/* Escape radius for energies >= E_lo > 0: an r (power of 2 times a + R) with
   2 E_lo - 2 sup|U| - sup|z.grad U| > 0 on |z| >= r, or 0 if none found. */
double dyn_valid_escape_radius(const model_arb_t M, const arb_t E_lo, slong prec);

#ifdef __cplusplus
}
#endif

#endif
