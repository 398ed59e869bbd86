/* foilx orbit --certify (orbit_certify.c; the validated integrator is not in
   the public API): prints the certified outcome of the orbit from the exact
   initial state of --x0 --y0 --px0 --py0 up to tmax. Returns the exit status
   (0 decided, 1 undecided or failed, 2 usage). */
#ifndef FOILX_ORBIT_CERTIFY_H
#define FOILX_ORBIT_CERTIFY_H

#include <foilx/foilx.h>
#include "cli_opts.h"

int orbit_certify_run(cli_t c, const foilx_params *p, double tmax);

#endif
