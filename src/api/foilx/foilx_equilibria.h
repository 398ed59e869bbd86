/* Certified equilibria: every critical point of U strictly outside both
   closed contact discs (x -+ a)^2 + y^2 <= R^2, each in a box proven to
   contain exactly one, classified, and the list proven complete.

   A result with status FOILX_OK is certified: eq[0..n-1] lists every
   equilibrium exactly once (sorted by x, then y); each box (x, y) contains
   exactly one zero of grad U; U, the Hessian, its eigenvalues h and the
   flow's eigenvalues +-lambda are balls containing the true values there;
   the types are proven. FOILX_UNDECIDED: the precision budget ran out;
   reason says what was not decided, and count_certified says whether the
   list and its boxes are nevertheless proven (then only a type is
   undecided). Any other status: nothing was computed (reason says why). */
#ifndef FOILX_EQUILIBRIA_PUBLIC_H
#define FOILX_EQUILIBRIA_PUBLIC_H

#include <arb.h>
#include <acb.h>
#include "foilx_export.h"
#include "foilx_status.h"
#include "foilx_params.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The critical point of U. */
typedef enum foilx_potential_type
{
    FOILX_POTENTIAL_MAXIMUM = 0, FOILX_POTENTIAL_MINIMUM = 1, FOILX_POTENTIAL_SADDLE = 2,
    FOILX_POTENTIAL_DEGENERATE = 3, FOILX_POTENTIAL_UNDECIDED = 4
}
foilx_potential_type;

/* The equilibrium of the Hamiltonian flow (a maximum of U is a
   saddle-saddle, a saddle of U a saddle-center, a minimum a center-center). */
typedef enum foilx_phase_type
{
    FOILX_PHASE_SADDLE_SADDLE = 0, FOILX_PHASE_SADDLE_CENTER = 1, FOILX_PHASE_CENTER_CENTER = 2,
    FOILX_PHASE_DEGENERATE = 3, FOILX_PHASE_UNDECIDED = 4
}
foilx_phase_type;

/* "maximum", "minimum", "saddle", "degenerate", "undecided". */
FOILX_API const char *foilx_potential_type_name(foilx_potential_type t);
/* "saddle-saddle", "saddle-center", "center-center", "degenerate", "undecided". */
FOILX_API const char *foilx_phase_type_name(foilx_phase_type t);

typedef struct
{
    arb_t x, y;            /* the certified box */
    arb_t U;               /* U there */
    arb_t hess[3];         /* Hess U: xx, xy, yy */
    arb_t h[2];            /* its eigenvalues, h[0] <= h[1] */
    acb_t lambda[2];       /* sqrt(-h[i]/mu): the flow's eigenvalues are +-lambda[i] */
    foilx_potential_type potential_type;
    foilx_phase_type phase_type;
    int on_axis;           /* 1 when y = 0 exactly */
}
foilx_equilibrium_struct;

/* Why a real root of the cleared polynomial system is not an equilibrium. */
typedef enum foilx_excluded_reason
{
    FOILX_EXCLUDED_INSIDE_LEFT_DISC = 0,
    FOILX_EXCLUDED_INSIDE_RIGHT_DISC,
    FOILX_EXCLUDED_INSIDE_BOTH_DISCS,
    FOILX_EXCLUDED_ON_LEFT_CIRCLE,        /* exactly on the circle */
    FOILX_EXCLUDED_ON_RIGHT_CIRCLE,
    FOILX_EXCLUDED_ON_BOTH_CIRCLES,
    FOILX_EXCLUDED_AT_LEFT_SOURCE,        /* a cleared denominator vanishes there */
    FOILX_EXCLUDED_AT_RIGHT_SOURCE,
    FOILX_EXCLUDED_DENOMINATOR_LEFT_CIRCLE,
    FOILX_EXCLUDED_DENOMINATOR_RIGHT_CIRCLE,
    FOILX_EXCLUDED_DENOMINATOR_BOTH_CIRCLES,
    FOILX_EXCLUDED_DENOMINATOR_N3,
    FOILX_EXCLUDED_OTHER                  /* none of the above (not met; kept for safety) */
}
foilx_excluded_reason;

/* The reason in plain words, e.g. "inside the left contact disc" (a string
   constant). */
FOILX_API const char *foilx_excluded_reason_text(foilx_excluded_reason r);

typedef struct
{
    arb_t x, y;            /* an enclosure of the root (y = 0 exactly on the axis) */
    foilx_excluded_reason reason;
}
foilx_excluded_struct;

typedef struct
{
    foilx_status status;   /* as returned by the solve */
    int count_certified;   /* 1 when eq is proven complete and every box proven */
    slong n;
    foilx_equilibrium_struct *eq;
    slong nexcluded;
    foilx_excluded_struct *excluded;
    slong prec;            /* the working precision that succeeded (bits) */
    char *reason;          /* why undecided or refused; "" when FOILX_OK (owned by the result) */
    slong alloc_eq, alloc_ex;   /* private */
}
foilx_equilibria_struct;

typedef foilx_equilibria_struct foilx_equilibria_t[1];

FOILX_API void foilx_equilibria_init(foilx_equilibria_t res);
FOILX_API void foilx_equilibria_clear(foilx_equilibria_t res);

typedef struct
{
    slong digits;          /* refine each box to this many significant digits (default 15, 1..300) */
    slong prec_max;        /* precision budget in bits (default 4096, 64..65536) */
}
foilx_solver_opts_struct;

typedef foilx_solver_opts_struct foilx_solver_opts_t[1];

FOILX_API void foilx_solver_opts_init(foilx_solver_opts_t o);

/* A reusable solver for scans: its options are checked once and its
   scratch results are kept between solves. The process-wide symbolic
   system is derived at build time and embedded in the library; the first
   solver (or solve) of a process loads it once (under a lock, thread-safe)
   and every solve, the first included, only specialises it. A solver is used by one thread
   at a time; make one per thread. */
typedef struct
{
    foilx_solver_opts_struct opts;
    void *priv;            /* private */
}
foilx_solver_struct;

typedef foilx_solver_struct foilx_solver_t[1];

/* FOILX_OK, FOILX_EOPTION (digits or prec_max out of range; s is then
   still initialised: clear it) or FOILX_ENOMEM. o NULL: the defaults. */
FOILX_API foilx_status foilx_solver_init(foilx_solver_t s, const foilx_solver_opts_t o);
FOILX_API void foilx_solver_clear(foilx_solver_t s);

/* Solves for p. Returns res->status: FOILX_OK (certified), FOILX_UNDECIDED,
   FOILX_EDOMAIN or FOILX_ELIMIT (p refused, res->reason says why),
   FOILX_EOPTION (the solver's options were refused) or FOILX_ENOMEM.
   res is overwritten (it can be reused without clearing). */
FOILX_API foilx_status foilx_solver_solve(foilx_equilibria_t res, foilx_solver_t s, const foilx_params *p);

/* One solve without a solver (o NULL: the defaults). */
FOILX_API foilx_status foilx_equilibria_solve(foilx_equilibria_t res, const foilx_params *p,
                                              const foilx_solver_opts_t o);

#ifdef __cplusplus
}
#endif

#endif
