/* Trajectories, basins and scattering runs of the foil: numerical
   integration of the Hamiltonian flow (1.5) with GSL's odeiv2 steppers.
   HEURISTIC: floating point, no enclosure; an outcome is what the
   integrator saw within its tolerances (the falls decided "early" by a
   proven capture annulus are the exception, flagged as such).

   State s = (x, y, p_x, p_y). Events: the foil falls onto the left or right
   source when its distance d to the source reaches R (1 + contact_gap)
   (default gap 1e-4); it escapes when E > 0, |z| >= r_far, z.p > 0 and
   |U| + |z.grad U| <= E/2 (then |z| grows for ever, provided those terms
   keep decreasing beyond r_far: the one stated assumption); otherwise the
   outcome is undecided at tmax or after max_steps.

   GSL: the library never calls gsl_set_error_handler. Every failure of an
   integration comes back as an outcome FOILX_OUTCOME_FAILED with a reason,
   or as FOILX_ENUMERIC: the options are checked before GSL sees them and
   the right-hand side reports singular states through return codes, so
   GSL's error handler (which aborts by default) is not reached
   (tests/api/t_api_dynamics.c counts its calls over every method, falls,
   escapes and extreme tolerances: none). */
#ifndef FOILX_DYNAMICS_PUBLIC_H
#define FOILX_DYNAMICS_PUBLIC_H

#include <stddef.h>
#include "foilx_export.h"
#include "foilx_status.h"
#include "foilx_params.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum foilx_outcome
{
    FOILX_OUTCOME_FALLS_LEFT = 0, FOILX_OUTCOME_FALLS_RIGHT = 1, FOILX_OUTCOME_ESCAPES = 2,
    FOILX_OUTCOME_UNDECIDED = 3, FOILX_OUTCOME_FAILED = 4,
    FOILX_OUTCOME_FORBIDDEN = 5       /* basins only: the pixel lies inside a contact disc */
}
foilx_outcome;

/* "falls-left", "falls-right", "escapes", "undecided", "failed", "forbidden". */
FOILX_API const char *foilx_outcome_name(foilx_outcome o);

/* The integration methods: names i = 0 .. foilx_dyn_method_count() - 1
   ("rk8pd", the default, "rkck", "rkf45", "rk4", "rk2", "rk4imp", "bsimp",
   "msadams"); NULL out of range. String constants. */
FOILX_API int foilx_dyn_method_count(void);
FOILX_API const char *foilx_dyn_method_name(int i);
FOILX_API const char *foilx_dyn_method_description(int i);

typedef struct
{
    const char *method;    /* a method name (default "rk8pd"); not copied */
    double epsabs;         /* absolute tolerance per step (default 1e-12) */
    double epsrel;         /* relative tolerance per step (default 1e-12) */
    double h0;             /* first step (default 1e-3) */
    double tmax;           /* time limit (default 200) */
    double contact_gap;    /* relative gap d/R - 1 of the contact event (default 1e-4) */
    double r_far;          /* escape radius; 0: automatic, 10 (a + R) */
    long max_steps;        /* accepted-step budget (default 10^6) */
}
foilx_dyn_opts_struct;

typedef foilx_dyn_opts_struct foilx_dyn_opts_t[1];

FOILX_API void foilx_dyn_opts_init(foilx_dyn_opts_t o);

/* ---- one trajectory ---- */

typedef struct
{
    foilx_outcome outcome;
    double t;              /* the event time (or the time reached) */
    double t_contact;      /* falls: t + (d - R)/|d'|, the extrapolated contact time */
    double s[4];           /* the state at t */
    double H0;             /* the energy H at t = 0 */
    double drift;          /* max |H(t) - H(0)| / (T(0) + |U(0)|) over the accepted steps */
    long nsteps, nrhs;     /* accepted steps, right-hand side evaluations */
    const char *reason;    /* undecided or failed: why (a string constant); else "" */
    /* the accepted states, when recorded: times[k], states[4k .. 4k+3],
       k = 0 .. n-1, t = 0 first and the event state last */
    long n;
    double *times, *states;
    long alloc;            /* private */
}
foilx_orbit_struct;

typedef foilx_orbit_struct foilx_orbit_t[1];

FOILX_API void foilx_orbit_init(foilx_orbit_t orb);
FOILX_API void foilx_orbit_clear(foilx_orbit_t orb);

/* Integrates from s0 (o NULL: the defaults); with record, keeps every
   accepted state in orb->times / orb->states. Returns FOILX_OK (the run
   was made; its outcome may be undecided or failed), FOILX_EBADNAME (an
   unknown method), FOILX_EOPTION (a tolerance, step, time or budget out of
   range; msg says which), FOILX_EDOMAIN (p refused, or s0 not finite or
   inside a contact disc), FOILX_ELIMIT (record with more than 10^7 steps
   allowed), FOILX_ENOMEM or FOILX_ENUMERIC (GSL could not set up the
   stepper). msg (may be NULL) gets one line for errors, "" otherwise. */
FOILX_API foilx_status foilx_orbit_compute(foilx_orbit_t orb, const foilx_params *p, const double s0[4],
                                           const foilx_dyn_opts_t o, int record, char *msg, size_t msg_len);

/* The energy H(s) = |p|^2 / (2 mu) + U(x, y) in double (NaN inside a disc). */
FOILX_API double foilx_hamiltonian_d(const foilx_params *p, const double s[4]);
/* H[k] = H(s[4k .. 4k+3]) for k < n (e.g. along orb->states). */
FOILX_API void foilx_hamiltonian_d_array(double *H, const foilx_params *p, const double *s, long n);

/* ---- basins (Figs. 5, 6) ---- */

typedef enum foilx_basin_start
{
    FOILX_START_AT_REST = 0,   /* p = 0 */
    FOILX_START_AIMED = 1      /* speed V towards the origin: p = -V mu (cos phi, sin phi) */
}
foilx_basin_start;

typedef struct
{
    int nx, ny;                    /* pixels (default 200 x 200; at most 10^8 in all) */
    double xlo, xhi, ylo, yhi;     /* window (default [-5, 5] x [-4, 4]) */
    foilx_basin_start start;       /* default FOILX_START_AT_REST */
    double V;                      /* speed for FOILX_START_AIMED (default 1) */
    int stride;                    /* coarse lattice, a power of 2 in 1..1024; 1: every pixel
                                      integrated (default 8: inferred inside uniform cells, heuristic) */
    int halo;                      /* 0 or 1 (default 1) */
    int symmetry;                  /* use y -> -y on symmetric windows (exact; default 1) */
    int early;                     /* decide falls by proven capture annuli (default 1) */
}
foilx_basins_opts_struct;

typedef foilx_basins_opts_struct foilx_basins_opts_t[1];

FOILX_API void foilx_basins_opts_init(foilx_basins_opts_t bo);

/* The centre of pixel column i, xlo + (i + 1/2)(xhi - xlo)/nx, and of row
   j, ylo + (j + 1/2)(yhi - ylo)/ny: the starting points of the basins. */
FOILX_API double foilx_basins_x(const foilx_basins_opts_t bo, int i);
FOILX_API double foilx_basins_y(const foilx_basins_opts_t bo, int j);

typedef struct
{
    int nx, ny;
    unsigned char *label;  /* label[j * nx + i]: a foilx_outcome, pixel centre
                              (xlo + (i + 1/2)(xhi - xlo)/nx, ylo + (j + 1/2)(yhi - ylo)/ny) */
    float *time;           /* the event time; NaN where not integrated */
    unsigned char *how;    /* 1 integrated, 2 decided early (proven annulus), 0 inferred */
    long count[6];         /* pixels per label */
    long ntraj, nsteps;
    long nearly;           /* trajectories decided early (proven capture annulus) */
    double max_drift, seconds;
}
foilx_basins_struct;

typedef foilx_basins_struct foilx_basins_t[1];

FOILX_API void foilx_basins_init(foilx_basins_t B);
FOILX_API void foilx_basins_clear(foilx_basins_t B);

/* Parallel over the pixels (OpenMP, the caller's OMP_NUM_THREADS). Statuses
   as foilx_orbit_compute (no FOILX_ELIMIT but for more than 10^8 pixels). */
FOILX_API foilx_status foilx_basins_compute(foilx_basins_t B, const foilx_params *p, const foilx_dyn_opts_t o,
                                            const foilx_basins_opts_t bo, char *msg, size_t msg_len);

/* ---- scattering (Figs. 7, 8) ---- */

typedef struct
{
    double E;              /* energy > 0; must exceed U on the start line (default 1) */
    double y0;             /* start line y = y0 (default -30) */
    double blo, bhi;       /* impact parameters b0_k = blo + k (bhi - blo)/(n - 1) (default -6, 6) */
    long n;                /* runs (default 1201, at most 10^8) */
    int early;             /* decide falls by proven capture annuli (default 1) */
}
foilx_scatter_opts_struct;

typedef foilx_scatter_opts_struct foilx_scatter_opts_t[1];

FOILX_API void foilx_scatter_opts_init(foilx_scatter_opts_t so);

typedef struct
{
    long n;
    double *b0;            /* impact parameter of run k */
    double *theta;         /* scattering angle atan2(-xdot, ydot) at the escape; NaN for falls */
    double *b1;            /* signed deviation (x ydot - y xdot)/|v| at the escape; NaN for falls */
    double *t, *drift;
    unsigned char *outcome;   /* a foilx_outcome */
    long nsteps;
    long nearly;           /* falls decided early: their t is a proven upper bound of the contact time */
    double max_drift, seconds;
}
foilx_scatter_struct;

typedef foilx_scatter_struct foilx_scatter_t[1];

FOILX_API void foilx_scatter_init(foilx_scatter_t S);
FOILX_API void foilx_scatter_clear(foilx_scatter_t S);

/* Parallel over the runs (OpenMP). Statuses as foilx_orbit_compute;
   FOILX_EDOMAIN also when E <= U somewhere on the start line. */
FOILX_API foilx_status foilx_scatter_compute(foilx_scatter_t S, const foilx_params *p, const foilx_dyn_opts_t o,
                                             const foilx_scatter_opts_t so, char *msg, size_t msg_len);

#ifdef __cplusplus
}
#endif

#endif
