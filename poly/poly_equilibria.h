/* Certified enumeration of the equilibria (critical points of U) in the
   physical domain: strictly outside both closed discs (x -+ a)^2 + y^2 <= R^2.

   Contract of poly_equilibria_solve: when res->status == POLY_CERTIFIED,
   res->eq lists every equilibrium of the physical domain exactly once; each
   box (x, y) provably contains exactly one zero of grad U (Krawczyk / interval
   Newton) and no other; U, the Hessian eigenvalues and the flow eigenvalues
   are balls containing the true values at that zero; the types are proven
   from certified signs. Roots of the cleared system that are not physical
   equilibria (inside a disc, exactly on a contact circle, or where a cleared
   denominator vanishes) are recognised exactly and listed in res->excluded.
   When the precision budget is exhausted first, status is POLY_UNDECIDED and
   res->reason says what could not be decided; the lists are then partial and
   must not be reported as complete. */
#ifndef FOILX_POLY_EQUILIBRIA_H
#define FOILX_POLY_EQUILIBRIA_H

#include <arb.h>
#include <acb.h>
#include "params.h"

#ifdef __cplusplus
extern "C" {
#endif

/* POLY_ERROR: the input was refused (res->reason says why); nothing is certified. */
enum { POLY_CERTIFIED = 0, POLY_UNDECIDED = 1, POLY_ERROR = 2 };

typedef enum
{
    POTENTIAL_MAXIMUM, POTENTIAL_MINIMUM, POTENTIAL_SADDLE, POTENTIAL_DEGENERATE,
    POTENTIAL_UNDECIDED
}
poly_potential_type;

typedef enum
{
    PHASE_SADDLE_SADDLE, PHASE_SADDLE_CENTER, PHASE_CENTER_CENTER, PHASE_DEGENERATE,
    PHASE_UNDECIDED
}
poly_phase_type;

typedef struct
{
    arb_t x, y;           /* the certified box */
    arb_t U;              /* U at the equilibrium */
    arb_t hess[3];        /* Hess U: xx, xy, yy */
    arb_t h[2];           /* eigenvalues of Hess U, h[0] <= h[1] */
    acb_t lambda[2];      /* sqrt(-h[i]/mu): the flow's eigenvalues are +-lambda[i] */
    poly_potential_type potential_type;
    poly_phase_type phase_type;
    int on_axis;          /* 1 if y = 0 exactly (a root of the invariant-line polynomial) */
}
poly_equilibrium_struct;

typedef struct
{
    arb_t x, y;           /* enclosure of the excluded root */
    char reason[160];     /* e.g. "inside the left contact disc", "on the right contact circle (exact)" */
}
poly_excluded_struct;

typedef struct
{
    int status;           /* POLY_CERTIFIED, POLY_UNDECIDED or POLY_ERROR */
    char reason[256];     /* why undecided; empty when certified */
    slong n;
    poly_equilibrium_struct *eq;   /* sorted by x, then y */
    slong nexcluded;
    poly_excluded_struct *excluded;
    slong prec;           /* working precision that succeeded (bits) */
    int count_certified;  /* 1 if the list eq is proven complete and each box proven, even
                             when status is POLY_UNDECIDED only because a type could not be
                             decided (added field; see notes/poly.md) */
}
poly_equilibria_struct;

typedef poly_equilibria_struct poly_equilibria_t[1];

/* How poly_equilibria_solve enumerates (notes/poly.md, section 8):
   AUTO: the closed forms of the strip first, the resultant core whenever a
   condition of their proof fails or a sign is undecided (the default);
   RESULTANT: the core only (resultants, grid, Krawczyk); CLOSED: the closed
   forms only, POLY_UNDECIDED with the reason when they do not apply. */
enum { POLY_EQUILIBRIA_METHOD_AUTO = 0, POLY_EQUILIBRIA_METHOD_RESULTANT = 1, POLY_EQUILIBRIA_METHOD_CLOSED = 2 };

typedef struct
{
    slong digits;         /* refine every box to this many significant digits (default 15) */
    slong prec_max;       /* precision budget in bits (default 4096) */
    int method;           /* POLY_EQUILIBRIA_METHOD_* (default AUTO) */
}
poly_equilibria_opts_struct;

typedef poly_equilibria_opts_struct poly_equilibria_opts_t[1];

void poly_equilibria_opts_init(poly_equilibria_opts_t opts);
void poly_equilibria_init(poly_equilibria_t res);
void poly_equilibria_clear(poly_equilibria_t res);

/* Returns res->status. p and opts are checked first (poly_equilibria_input_check):
   invalid or too large input gives POLY_ERROR with the reason in plain words. res must have
   been initialised; previous contents are cleared, so it can be reused.
   eq is sorted by x, then y (midpoints); on-axis points have y exactly 0 and,
   for q1 = q2, points on x = 0 have x exactly 0 when proven. The excluded
   reasons are listed in notes/poly.md (section 6). Thread-safe. */
int poly_equilibria_solve(poly_equilibria_t res, const foilx_params_t p,
                          const poly_equilibria_opts_t opts);

/* "auto", "resultant", "closed"; NULL for another value */
const char *poly_equilibria_method_name(int method);

const char *poly_potential_type_name(poly_potential_type t);  /* "maximum", ... */
const char *poly_phase_type_name(poly_phase_type t);          /* "saddle-saddle", ... */

#ifdef __cplusplus
}
#endif

#endif
