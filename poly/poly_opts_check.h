/* Validation of the inputs of poly_equilibria_solve (issue 9): the
   parameters (foilx_params_check, params.h) and the options. The checks live
   here so that poly_equilibria_solve can call them first (one call:
   poly_equilibria_input_check) and refuse invalid input instead of
   certifying it. Thread-safe (no state). */
#ifndef FOILX_POLY_OPTS_CHECK_H
#define FOILX_POLY_OPTS_CHECK_H

#include <stddef.h>
#include "params.h"
#include "poly_equilibria.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The ranges of the options (notes/poly.md, "Limits"): digits of each box
   1 .. POLY_DIGITS_MAX; precision budget POLY_PREC_MIN .. POLY_PREC_LIMIT bits
   (the working precision starts at 64 bits and doubles up to prec_max). */
#define POLY_DIGITS_MAX 2000
#define POLY_PREC_MIN 64
#define POLY_PREC_LIMIT 65536

/* FOILX_PARAMS_OK (0), or FOILX_PARAMS_OUT_OF_DOMAIN with a one-line reason
   in plain words in msg (if not NULL). opts must not be NULL. */
int poly_equilibria_opts_check(char *msg, size_t len, const poly_equilibria_opts_struct *opts);

/* foilx_params_check(p), then poly_equilibria_opts_check(opts): the first
   error code (params.h) with its reason, or FOILX_PARAMS_OK. */
int poly_equilibria_input_check(char *msg, size_t len, const foilx_params_t p,
                                const poly_equilibria_opts_struct *opts);

#ifdef __cplusplus
}
#endif

#endif
