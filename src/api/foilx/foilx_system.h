/* The exact polynomial system of the equilibria, derived in exact rational
   arithmetic from the logarithms of (1.4): grad U = rho/(4 pi) (px, py)/den
   with py = y g, den = constant * prod factor^multiplicity, and the
   invariant-line polynomial dU/dx(x, 0) = rho/(4 pi) line/line_den in
   lowest terms. FLINT multivariate polynomials over Q. */
#ifndef FOILX_SYSTEM_PUBLIC_H
#define FOILX_SYSTEM_PUBLIC_H

#include <flint/fmpq_mpoly.h>
#include <flint/fmpq_mpoly_factor.h>
#include "foilx_export.h"
#include "foilx_status.h"
#include "foilx_params.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Read-only views into the system (owned by it, valid until the clear):
   pass them wherever FLINT takes a const fmpq_mpoly_t, with ctx. */
typedef struct
{
    int symbolic;          /* 1: variables x, y, a, q1, q2, R; 0: x, y (the parameters' values) */
    slong nvars;
    const fmpq_mpoly_ctx_struct *ctx;
    const fmpq_mpoly_struct *px, *py, *g, *den, *line, *line_den;
    const fmpq_mpoly_factor_struct *den_factors;   /* constant, num, poly[i], exp[i] */
    void *priv;            /* private */
}
foilx_system_struct;

typedef foilx_system_struct foilx_system_t[1];

FOILX_API void foilx_system_init(foilx_system_t S);
FOILX_API void foilx_system_clear(foilx_system_t S);

/* Derives the system for a, q1, q2, R of p (rho and m do not enter), or,
   with p NULL, with a, q1, q2, R as variables. S is overwritten. Returns
   FOILX_OK, FOILX_EDOMAIN or FOILX_ELIMIT (p refused; msg, may be NULL,
   says why) or FOILX_ENOMEM. */
FOILX_API foilx_status foilx_system_derive(foilx_system_t S, const foilx_params *p, char *msg, size_t msg_len);

/* The names of the variables in order ("x", "y", "a", "q1", "q2", "R"; the
   first S->nvars are S's), for fmpq_mpoly_get_str_pretty. Constants. */
FOILX_API const char **foilx_system_var_names(void);

/* The total degree of f (a polynomial of S) in x and y together; -1 for 0. */
FOILX_API slong foilx_system_degree_xy(const fmpq_mpoly_t f, const foilx_system_t S);

#ifdef __cplusplus
}
#endif

#endif
