/* The exact critical-point system of U, derived in code from the logarithms
   of (1.4) with exact rational functions (poly_ratfunc.h).

   With V = q1^2 ln g1 + q2^2 ln g2 + q1 q2 ln g3, U = rho/(4 pi) V,
     g1 = 1 - R^2/D1, g2 = 1 - R^2/D2, g3 = 1 + (R^4 - 2R^2(x^2+y^2-a^2))/(D1 D2),
     D1 = (x+a)^2 + y^2, D2 = (x-a)^2 + y^2,
   the gradient is built as dV = sum_k w_k (dg_k)/g_k, each partial reduced
   to lowest terms, and then put over the common denominator den:

     dU/dx = rho/(4 pi) * px / den,   dU/dy = rho/(4 pi) * py / den,   py = y * g.

   den is monic in the context's ordering (lex, x > y > ...). Generically
   deg px = 9, deg py = 9, deg g = 8 (degrees in x, y) and den factors as
   D1 D2 (D1 - R^2)(D2 - R^2) N3 with N3 = (a^2+R^2-x^2-y^2)^2 + 4a^2y^2
   (see notes/poly.md); special parameters (q1 = -q2, q1 q2 = 0, ...) cancel
   more and give lower degrees, which is why the factors are computed, not
   assumed.

   On the invariant line y = 0: dU/dx(x, 0) = rho/(4 pi) * line / line_den
   in lowest terms (line: generically the quintic; line_den: the part of
   den(x, 0) that the numerator does not cancel).

   Two kinds of context:
   - numeric (poly_system_init_params): variables x, y (indices 0, 1), the
     parameters a, q1, q2, R are exact rationals;
   - symbolic (poly_system_init_symbolic): variables in this fixed order
     x, y, a, q1, q2, R (indices POLY_VAR_X .. POLY_VAR_R), for elimination
     in a parameter. The symbolic system is valid for generic parameters;
     for a specific parameter set it equals the numeric one up to factors
     that cancel at those values (the rational functions px/den agree).

   Threads (the rule of the library; notes/poly.md, "Threads"): any thread
   may call any entry point concurrently on its own objects; objects (systems,
   parameters, results) are not shared between threads without the caller's
   locking; any thread may call flint_cleanup() when it exits. The one piece
   of process-wide data, the symbolic system shared by
   poly_system_init_params_fast and bif_system_init, is built once under a
   mutex, then only read, and never registered with FLINT's (per-thread)
   cleanup list: it lives until process exit (an atexit handler frees it) or
   until poly_system_cache_clear(). */
#ifndef FOILX_POLY_SYSTEM_H
#define FOILX_POLY_SYSTEM_H

#include <stdio.h>
#include <flint/fmpq_poly.h>
#include <flint/fmpq_mpoly.h>
#include <flint/fmpq_mpoly_factor.h>
#include "params.h"
#include "poly_ratfunc.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { POLY_VAR_X = 0, POLY_VAR_Y = 1, POLY_VAR_A = 2, POLY_VAR_Q1 = 3, POLY_VAR_Q2 = 4,
       POLY_VAR_R = 5 };

typedef struct
{
    fmpq_mpoly_ctx_t ctx;       /* 2 variables (numeric) or 6 (symbolic) */
    int symbolic;
    fmpq_mpoly_t px, py, den;   /* grad U = rho/(4 pi) (px, py) / den */
    fmpq_mpoly_t g;             /* py = y * g */
    fmpq_mpoly_factor_t den_factors;  /* den = constant * prod factor^exp */
    fmpq_mpoly_t line, line_den;      /* dU/dx(x, 0) = rho/(4 pi) line / line_den, lowest terms */
    poly_ratfunc_t ux, uy;      /* (4 pi / rho) dU/dx and dU/dy, each in lowest terms */
}
poly_system_struct;

typedef poly_system_struct poly_system_t[1];

/* Numeric parameters: context in x, y. Uses a, q1, q2, R of p (rho and m
   only scale U or do not enter). */
void poly_system_init_params(poly_system_t S, const foilx_params_t p);
/* The same system, much faster: the symbolic system is derived once per
   process (poly_system_symbolic_shared) and specialised at p, and the
   factors of its denominator that divide a specialised numerator are
   cancelled by exact division. The result equals poly_system_init_params
   (same canonical forms; tests/t_poly_system.c checks it). */
void poly_system_init_params_fast(poly_system_t S, const foilx_params_t p);
/* The part of poly_system_init_params_fast that the enumeration reads: ux,
   uy, line and line_den are set (equal to poly_system_init_params'); px, py,
   den and g are zero and den_factors is empty. poly_system_clear as usual. */
void poly_system_init_params_gradient(poly_system_t S, const foilx_params_t p);
/* Symbolic parameters: context in x, y, a, q1, q2, R (this order). */
void poly_system_init_symbolic(poly_system_t S);
void poly_system_clear(poly_system_t S);

/* The symbolic system of the process (that of poly_system_init_symbolic),
   loaded on the first call (under a mutex) from the data written at build
   time (poly_system_data.h; derived at run time only if none is embedded)
   and then read-only: callers must not modify it or its context. Safe to
   call from any thread. */
const poly_system_struct *poly_system_symbolic_shared(void);
/* Frees the shared symbolic system now (the next use builds it again).
   Optional: an atexit handler frees it anyway, so programs are clean under
   valgrind / LeakSanitizer without it. Call it only while no other thread
   uses the library (e.g. at the end of main, after joining the threads). */
void poly_system_cache_clear(void);

/* Names of the context's variables ("x", "y", "a", "q1", "q2", "R"). */
const char **poly_system_var_names(void);
slong poly_system_nvars(const poly_system_t S);

/* Total degree of f in x and y only (parameters not counted); -1 for 0. */
slong poly_system_degree_xy(const fmpq_mpoly_t f, const poly_system_t S);

/* Substitutes the parameters of p into a polynomial f of the symbolic
   system Ssym, giving res in the context of the numeric system Snum. */
void poly_system_specialise(fmpq_mpoly_t res, const fmpq_mpoly_t f, const poly_system_t Ssym,
                            const foilx_params_t p, const poly_system_t Snum);

/* Numeric systems only: a univariate polynomial in x of the context
   (line, line_den) as an fmpq_poly. Returns 0 if f depends on y. */
int poly_system_get_fmpq_poly_x(fmpq_poly_t res, const fmpq_mpoly_t f, const poly_system_t S);

#ifdef __cplusplus
}
#endif

#endif
