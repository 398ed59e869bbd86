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

/* ---- hooks of the long computations (basins, scattering, certified basins) ----

   Progress: called from the calling thread only, with the runs done so far
   of the current stage ("basins, stride 8" .. "basins, stride 1" for the
   levels of the refinement, "scatter", "certify, pass 1 (direct 64)", ...):
   done increases within a stage and ends at total. A nonzero return cancels:
   the runs in flight finish, the function returns FOILX_ECANCELED and the
   result is left empty (no partial result is ever returned as complete).

   Runs: where the trajectories of a computation are integrated. A basins
   grid is computed level by level (the coarse lattice, then the nodes the
   refinement cannot infer), a scattering set in one batch; each batch of
   independent runs is handed to runs(runs_arg, batch) when runs is set
   (default NULL: here, OpenMP). The hook cuts the batch into index slices
   [lo, hi) in any way, turns each into a self-contained payload
   (foilx_runs_batch_pack), has it computed anywhere
   (foilx_runs_compute_packed: another thread, another process of the same
   build, or a checkpoint file of an earlier run keyed by the payload) and
   stores the result bytes back (foilx_runs_batch_unpack), then returns 0.
   The result of a run depends on its payload only, so every slicing, order
   and placement gives the same grid, bit for bit, as the runs done here. The
   library reports progress from foilx_runs_batch_unpack (done = runs stored
   of the batch), whose FOILX_ECANCELED the hook should pass on by returning
   nonzero; a hook returning nonzero cancels (FOILX_ECANCELED). */
typedef int (*foilx_progress_fn)(void *arg, const char *stage, long done, long total);

typedef struct foilx_runs_batch_struct foilx_runs_batch;   /* opaque */
typedef int (*foilx_runs_fn)(void *arg, foilx_runs_batch *batch);

/* The runs of the batch (indices 0 .. size - 1) and its stage name (as for
   progress; valid while the hook runs). */
FOILX_API long foilx_runs_batch_size(const foilx_runs_batch *batch);
FOILX_API const char *foilx_runs_batch_stage(const foilx_runs_batch *batch);
/* The payload of runs [lo, hi) (0 <= lo < hi <= size): the model, the
   integrator options, the proven capture annuli and the initial states,
   malloc'ed (free it). The bytes are the library's structs: they are read
   by the same build only. FOILX_OK, FOILX_EOPTION (bad slice), FOILX_ENOMEM. */
FOILX_API foilx_status foilx_runs_batch_pack(void **payload, size_t *len, const foilx_runs_batch *batch,
                                             long lo, long hi);
/* Integrates a payload (OpenMP over its runs): the result bytes, malloc'ed
   (free it). Needs no batch: any thread or process may call it. FOILX_OK,
   FOILX_EBADVALUE (not a payload of this build), FOILX_ENOMEM. */
FOILX_API foilx_status foilx_runs_compute_packed(void **result, size_t *len, const void *payload, size_t payload_len);
/* Stores the result of runs [lo, hi) (computed from their payload) into
   the batch and reports progress. FOILX_OK, FOILX_EOPTION (bad slice),
   FOILX_EBADVALUE (result of another length), FOILX_ECANCELED (progress
   asked to stop: return nonzero from the hook). Slices may be stored in any
   order; each run must be stored once at least before the hook returns 0. */
FOILX_API foilx_status foilx_runs_batch_unpack(foilx_runs_batch *batch, long lo, long hi, const void *result,
                                               size_t len);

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
    foilx_progress_fn progress;    /* default NULL; see the hooks above */
    void *progress_arg;
    foilx_runs_fn runs;            /* default NULL: the runs here (OpenMP) */
    void *runs_arg;
}
foilx_basins_opts_struct;

typedef foilx_basins_opts_struct foilx_basins_opts_t[1];

FOILX_API void foilx_basins_opts_init(foilx_basins_opts_t bo);

/* Checks bo as foilx_basins_compute does (before any work): FOILX_OK,
   FOILX_EOPTION or FOILX_ELIMIT with a line in msg (may be NULL). */
FOILX_API foilx_status foilx_basins_opts_verify(char *msg, size_t msg_len, const foilx_basins_opts_t bo);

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
    /* the capture annuli used (proven in ball arithmetic for every initial
       energy <= early_E_max): source k (0 left, 1 right) has one when
       early_ok[k], R (1 + contact_gap) <= d <= R + early_w[k] */
    double early_E_max;
    int early_ok[2];
    double early_w[2];
}
foilx_basins_struct;

typedef foilx_basins_struct foilx_basins_t[1];

FOILX_API void foilx_basins_init(foilx_basins_t B);
FOILX_API void foilx_basins_clear(foilx_basins_t B);

/* Parallel over the pixels (OpenMP, the caller's OMP_NUM_THREADS). Statuses
   as foilx_orbit_compute (no FOILX_ELIMIT but for more than 10^8 pixels),
   FOILX_ECANCELED (progress or runs asked to stop) and FOILX_EBADVALUE (p
   NULL, or runs returned 0 without storing every run); B is empty unless
   FOILX_OK. */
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
    foilx_progress_fn progress;    /* default NULL; see the hooks above */
    void *progress_arg;
    foilx_runs_fn runs;            /* default NULL: the runs here (OpenMP) */
    void *runs_arg;
}
foilx_scatter_opts_struct;

typedef foilx_scatter_opts_struct foilx_scatter_opts_t[1];

FOILX_API void foilx_scatter_opts_init(foilx_scatter_opts_t so);

/* Checks so as foilx_scatter_compute does, but for the starts (below):
   FOILX_OK, FOILX_EOPTION or FOILX_ELIMIT with a line in msg (may be NULL). */
FOILX_API foilx_status foilx_scatter_opts_verify(char *msg, size_t msg_len, const foilx_scatter_opts_t so);

/* The initial state s = (b0, y0, 0, mu v) of a scattering run at energy E
   (E = mu v^2 / 2 + U(b0, y0)): FOILX_OK, or FOILX_EDOMAIN when (b0, y0) is
   in a contact disc or E <= U there (s unchanged), or p is refused. */
FOILX_API foilx_status foilx_scatter_start(double s[4], const foilx_params *p, double E, double b0, double y0);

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
   FOILX_EDOMAIN also when E <= U somewhere on the start line;
   FOILX_ECANCELED and FOILX_EBADVALUE as for basins; S is empty unless
   FOILX_OK. */
FOILX_API foilx_status foilx_scatter_compute(foilx_scatter_t S, const foilx_params *p, const foilx_dyn_opts_t o,
                                             const foilx_scatter_opts_t so, char *msg, size_t msg_len);

/* The maximal runs k = first .. last of consecutive falls of S (either
   source): writes the first max pairs (first, last) to ranges[0 .. 2 max - 1]
   (may be NULL when max is 0) and returns how many there are. */
FOILX_API long foilx_scatter_fall_ranges(long *ranges, long max, const foilx_scatter_t S);

/* ---- certified basins (basins --certify) ----

   CERTIFIED: every pixel centre of a basins grid (the window, nx, ny, start
   and V of foilx_basins_opts_t; stride, halo and early are not used, every
   pixel is certified on its own) gets the outcome of a validated Taylor
   integration in Arb balls, a theorem about the exact solution from the
   exact rational pixel centre: FOILX_OUTCOME_FALLS_LEFT / _FALLS_RIGHT /
   _ESCAPES, or FOILX_OUTCOME_FORBIDDEN (proven inside a disc), or
   _UNDECIDED / _FAILED with the reason (notes/validated.md). Pixels left
   undecided by the enclosures are retried by later passes (pass 2: the
   Lohner method; 3, 4: twice the precision, order + 10). Mirror symmetries
   are used only where exact. */
typedef enum foilx_valid_method
{
    FOILX_VALID_DIRECT = 0,    /* one box per time (the default of pass 1) */
    FOILX_VALID_LOHNER = 1     /* Lohner QR parallelepipeds */
}
foilx_valid_method;

typedef struct
{
    int passes;                    /* 1 .. 4 (default 2) */
    foilx_valid_method method;     /* pass 1 (default FOILX_VALID_DIRECT) */
    double tmax;                   /* time limit of every run (default 200) */
    foilx_progress_fn progress;    /* default NULL; see the hooks above */
    void *progress_arg;
}
foilx_basins_cert_opts_struct;

typedef foilx_basins_cert_opts_struct foilx_basins_cert_opts_t[1];

FOILX_API void foilx_basins_cert_opts_init(foilx_basins_cert_opts_t co);

/* Pass q (1 .. co->passes) of co: its method name ("direct", "lohner"),
   precision in bits and Taylor order. FOILX_OK or FOILX_EOPTION. */
FOILX_API foilx_status foilx_basins_cert_pass(const char **method, long *prec, long *order,
                                              const foilx_basins_cert_opts_t co, int pass);

typedef struct
{
    int nx, ny;
    unsigned char *label;  /* label[j * nx + i]: a foilx_outcome, as above */
    unsigned char *pass;   /* the pass that decided (1 ..), or the last tried; 0: not integrated */
    double *t_lo, *t_hi;   /* falls: contact time in [t_lo, t_hi] (outward rounded doubles);
                              escapes: t_lo = t_hi = the time the escape was proven;
                              otherwise t_hi the time reached; NaN when not integrated */
    float *gap;            /* falls: annulus width of the capture lemma */
    float *r_esc;          /* escapes: the proven escape radius */
    int *nsteps;           /* validated steps */
    const char **reason;   /* undecided / failed: why (string constants); else NULL */
    long count[6];         /* pixels per label */
    long ndomain;          /* pixels outside the discs */
    long ncert;            /* certified pixels (falls-left, falls-right, escapes) */
    long nrun[4];          /* validated runs per pass */
    long hint_agree, hint_disagree;  /* against the hint's labels, where both decide */
    long hint_undecided;   /* certified here, undecided in the hint */
    double seconds, cpu_seconds;
    int threads;
}
foilx_basins_cert_struct;

typedef foilx_basins_cert_struct foilx_basins_cert_t[1];

FOILX_API void foilx_basins_cert_init(foilx_basins_cert_t C);
FOILX_API void foilx_basins_cert_clear(foilx_basins_cert_t C);

/* bo NULL: the default grid; co NULL: the defaults. hint: the labels of a
   floating-point foilx_basins_compute of the same grid (nx * ny), only
   compared (hint_* counts), never used as a proof; or NULL. Parallel over
   the pixels (OpenMP); the result does not depend on the threads.
   FOILX_OK (every pixel decided), FOILX_UNDECIDED (some undecided or
   failed: see label and reason), FOILX_EDOMAIN (p), FOILX_EOPTION,
   FOILX_ELIMIT (more than 400000 pixels: about 5 ms each per core),
   FOILX_ENOMEM, FOILX_ECANCELED (C empty). */
FOILX_API foilx_status foilx_basins_certify(foilx_basins_cert_t C, const foilx_params *p,
                                            const foilx_basins_opts_t bo, const foilx_basins_cert_opts_t co,
                                            const unsigned char *hint, char *msg, size_t msg_len);

#ifdef __cplusplus
}
#endif

#endif
