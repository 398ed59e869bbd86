/* The command-line helpers of cli_opts.h, plus those in the library's
   internal parameter type (for the commands that are not yet clients of the
   public API: notes/api.md). */
#ifndef FOILX_CLI_H
#define FOILX_CLI_H

#include <flint/fmpq.h>
#include "cli_opts.h"
#include "params.h"
#include "output.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The text parameter name was given as, uncut ("a", "q1", ... ). */
const char *cli_param_text(const cli_t c, const foilx_params_t p, const char *name);

/* Reads --a --q1 --q2 --R --rho --m (paper defaults (2.1)) and validates them. */
int cli_params(foilx_params_t p, const cli_t c);

#ifdef __cplusplus
}
#endif

#endif
