/* The one file between the Python extension (_foilx.c) and libfoilx: plain C
   types in and out (decimal strings, doubles, byte arrays), so that the
   extension never sees an Arb, FLINT or foilx type. pyfx_glue.c is written
   against the public API (<foilx/foilx.h>) only.

   Every function validates its inputs and returns 0 on success, or
   PYFX_BAD_INPUT with a one-line message naming the bad value in msg (the
   library's own message where it has one), or PYFX_FAILED (out of memory).
   None takes the GIL or any Python object: the extension calls them with
   the GIL released. Results are freed by their _clear function. */
#ifndef PYFX_GLUE_H
#define PYFX_GLUE_H

#include <stddef.h>

enum { PYFX_OK = 0, PYFX_FAILED = 1, PYFX_BAD_INPUT = 2, PYFX_CANCELLED = 3 };

/* The progress callback of basins and scattering runs (foilx_progress_fn):
   called from the calling thread; nonzero cancels (PYFX_CANCELLED). */
typedef int (*pyfx_progress_fn)(void *arg, const char *stage, long done, long total);
#define PYFX_MSG 1024

const char *pyfx_version(void);

/* exact parameters a, q1, q2, R, rho, m (in this order), each the text of
   an exact rational ("2", "1.43", "143/100") */
typedef struct pyfx_params pyfx_params;
#define PYFX_NPARAMS 6
extern const char *const pyfx_param_names[PYFX_NPARAMS];
/* NULL on bad input (msg says which value and why) */
pyfx_params *pyfx_params_new(const char *const text[PYFX_NPARAMS], char *msg, size_t len);
void pyfx_params_free(pyfx_params *p);
/* the exact value of parameter i as "p/q" or "p" (malloc'ed; free) */
char *pyfx_params_get(const pyfx_params *p, int i);
/* an exact rational from text as "p/q" (malloc'ed), or NULL if not one */
char *pyfx_rational_normalise(const char *text);

/* a printed ball: [mid - rad, mid + rad], the decimals read exactly,
   contains the true value (foilx_ball_get_strs) */
typedef struct { char *mid, *rad; } pyfx_ball;

typedef struct
{
    pyfx_ball x, y, U, h[2];
    pyfx_ball lambda_re[2], lambda_im[2];   /* the flow's eigenvalues are +-lambda[i] */
    const char *potential, *phase;          /* "maximum", "saddle-center", ... */
    int on_axis;
}
pyfx_equilibrium;

typedef struct { pyfx_ball x, y; char *reason; } pyfx_excluded;

typedef struct
{
    int status;                 /* 0 certified, 1 undecided */
    int count_certified;        /* the list is proven complete (types may be undecided) */
    char *reason;
    long n, nexcluded, prec;
    pyfx_equilibrium *eq;
    pyfx_excluded *excluded;
}
pyfx_equilibria;

int pyfx_equilibria_solve(pyfx_equilibria *res, const pyfx_params *p, long digits,
                          char *msg, size_t len);
void pyfx_equilibria_clear(pyfx_equilibria *res);

/* ---- the certified bifurcation table in a (a of p is not used) ---- */
typedef struct
{
    char *polynomial;           /* e.g. "8*a^2-1" */
    char *coefficients;         /* FLINT's "len c0 c1 ..." */
    pyfx_ball value;
    char *lo, *hi;              /* isolating interval, exact */
    char *closed, *origin;
    int at_status;              /* 0: the count at the value itself certified, 1: not */
    long at_n_axis, at_n_off, at_n_saddle, at_n_max, at_n_min, at_n_degenerate;
    char *at_text;
}
pyfx_critical;

typedef struct
{
    char *witness;
    int status;                 /* 0 certified */
    long n_axis, n_off, n_off_x0, n_max, n_min, n_saddle, n_type_undecided, n_core;
    int own_certified, core_certified;
    char *reason;
}
pyfx_cell;

typedef struct
{
    int status;                 /* 0 certified, 1 undecided */
    char *reason;
    char *lo, *hi;
    long ncrit, ncell, npolys;
    pyfx_critical *crit;
    pyfx_cell *cell;
    int claim_checked, claim_proven;
    char *claim_text;
    double seconds;
}
pyfx_bifurcation;

int pyfx_bifurcation_compute(pyfx_bifurcation *res, const pyfx_params *p, const char *lo,
                             const char *hi, long prec, long digits, char *msg, size_t len);
void pyfx_bifurcation_clear(pyfx_bifurcation *res);

/* ---- dynamics (HEURISTIC floating-point integration, foilx_dynamics.h) ---- */
typedef struct
{
    const char *stepper;
    double epsabs, epsrel, tmax, contact_gap, r_far;
    long max_steps;
}
pyfx_dyn_opts;

/* the library's defaults, with tmax as given */
void pyfx_dyn_opts_init(pyfx_dyn_opts *o, double tmax);
/* the stepper names joined by '|' (call with the GIL held: a static buffer) */
const char *pyfx_steppers(void);

typedef struct
{
    const char *outcome;        /* "falls-left", "falls-right", "escapes", "undecided", "failed" */
    const char *reason;         /* for undecided/failed, else "" */
    double t, t_contact, H0, drift;
    long nsteps, npoints;
    double *states;             /* npoints x 6: t, x, y, px, py, H */
}
pyfx_trajectory;

/* every accepted state is kept, at most max_points of them: a longer run
   stops there with outcome "undecided", reason "more states than max_points" */
int pyfx_trajectory_run(pyfx_trajectory *res, const pyfx_params *p, const double s0[4],
                        const pyfx_dyn_opts *o, long max_points, char *msg, size_t len);
void pyfx_trajectory_clear(pyfx_trajectory *res);

typedef struct
{
    int nx, ny;
    double xlo, xhi, ylo, yhi;
    int aimed;                  /* 0: p = 0 (Fig. 5); 1: speed V at the origin (Fig. 6) */
    double V;
    int stride, halo, symmetry, early;
    pyfx_progress_fn progress;  /* NULL: none */
    void *progress_arg;
}
pyfx_basins_opts;

void pyfx_basins_opts_init(pyfx_basins_opts *bo);

typedef struct
{
    int nx, ny;
    unsigned char *label;       /* label[j * nx + i]: 0..4 outcomes, 5 in-disc */
    float *time;
    unsigned char *integrated;
    double *x, *y;              /* pixel centres */
    long count[6], ntraj, nearly;
    double max_drift, seconds;
    void *handle;
}
pyfx_basins;

const char *pyfx_label_name(int label);
int pyfx_basins_compute(pyfx_basins *res, const pyfx_params *p, const pyfx_dyn_opts *o,
                        const pyfx_basins_opts *bo, char *msg, size_t len);
void pyfx_basins_clear(pyfx_basins *res);

typedef struct
{
    double E, y0, blo, bhi;
    long n;
    int early;
    pyfx_progress_fn progress;  /* NULL: none */
    void *progress_arg;
}
pyfx_scatter_opts;

void pyfx_scatter_opts_init(pyfx_scatter_opts *so);

typedef struct
{
    long n;
    double *b0, *theta, *b1, *t, *drift;
    unsigned char *outcome;     /* 0..4 as the labels */
    long nearly;
    double max_drift, seconds;
    void *handle;
}
pyfx_scatter;

int pyfx_scatter_compute(pyfx_scatter *res, const pyfx_params *p, const pyfx_dyn_opts *o,
                         const pyfx_scatter_opts *so, char *msg, size_t len);
void pyfx_scatter_clear(pyfx_scatter *res);

/* ---- CERTIFIED basins (foilx_basins_certify, validated Taylor integration
   in Arb balls): the window, nx, ny, start and V of bo; stride, halo,
   symmetry and early are not used ---- */
typedef struct
{
    int passes;                 /* 1 .. 4 */
    int lohner;                 /* pass 1 by the Lohner method (else direct) */
    double tmax;
    pyfx_progress_fn progress;  /* NULL: none */
    void *progress_arg;
}
pyfx_cert_opts;

void pyfx_cert_opts_init(pyfx_cert_opts *co);
/* what pass q (1 .. passes) of co runs: "direct"/"lohner", bits, order;
   PYFX_OK or PYFX_BAD_INPUT */
int pyfx_cert_pass(const char **method, long *prec, long *order, const pyfx_cert_opts *co, int pass);

typedef struct
{
    int nx, ny;
    unsigned char *label;       /* label[j * nx + i]: 0..4 outcomes, 5 in-disc (proven) */
    unsigned char *pass;        /* the pass that decided, or the last tried; 0 not integrated */
    double *t_lo, *t_hi;        /* falls: contact time in [t_lo, t_hi]; escapes: the time proven */
    int *nsteps;
    unsigned char *reason;      /* 0: none (decided or in-disc), else 1 + index into reasons */
    const char **reasons;       /* the distinct reasons (string constants of the library) */
    int nreasons;
    double *x, *y;              /* pixel centres */
    long count[6], ndomain, ncert, nrun[4];
    long hint_agree, hint_disagree, hint_undecided;
    double seconds, cpu_seconds;
    int threads;
    void *handle;
}
pyfx_basins_cert;

/* hint: nx * ny labels of a floating-point basins of the same grid (only
   compared), or NULL */
int pyfx_basins_certify(pyfx_basins_cert *res, const pyfx_params *p, const pyfx_basins_opts *bo,
                        const pyfx_cert_opts *co, const unsigned char *hint, char *msg, size_t len);
void pyfx_basins_cert_clear(pyfx_basins_cert *res);

#endif
