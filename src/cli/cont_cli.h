/* Command-line helpers shared by the continuation, diagram and bifurcation
   commands: the active parameter given as a range LO:HI. */
#ifndef FOILX_CONT_CLI_H
#define FOILX_CONT_CLI_H

#include "cli.h"
#include "cont.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Reads --param (a|q1|q2, default a) into *param, the range of that
   parameter from its own option (e.g. --a 1.01:3, default def_range) into
   lo < hi, and the other parameters as exact values. Both ends of the range
   must be valid parameters (a > 0; for q1 or q2 the range may not meet
   q1 = q2 = 0). p is left with the parameter at lo. Returns 1 on success, 0
   after a one-line error on stderr. */
int cont_cli_params_range(foilx_params_t p, fmpq_t lo, fmpq_t hi, cont_param *param, cli_t c,
                          const char *def_range);

/* "a=1.01:3 q1=1 q2=1 R=1 rho=1 m=1 (exact rationals)" into buf. */
/* Default continuation options for param over [lo, hi] (checked by
   cont_cli_params_range; the ends rounded to double by the one rule). */
void cont_cli_opts(cont_opts_t o, const cli_t c, cont_param param, const fmpq_t lo, const fmpq_t hi);

void cont_cli_params_text(char *buf, size_t n, const foilx_params_t p, cont_param param,
                          const cli_t c);

#ifdef __cplusplus
}
#endif

#endif
