/* INTERNAL (not installed): the bridges between the library's internal
   types and the public ones, for the façade (src/api) and the command-line
   files that are not yet clients of the public API (notes/api.md): the
   library's own result of poly_equilibria_solve moved into the public type,
   the public integrator options from the internal ones. */
#ifndef FOILX_API_BRIDGE_H
#define FOILX_API_BRIDGE_H

#include <foilx/foilx_equilibria.h>
#include <foilx/foilx_dynamics.h>
#include "poly_equilibria.h"
#include "dyn_integrate.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Moves the balls of r into res (r keeps valid, unspecified balls; clear or
   reuse it as usual) and maps the status, types and excluded reasons.
   Returns res->status. */
foilx_status api_equilibria_take(foilx_equilibria_t res, poly_equilibria_t r);

/* The public integrator options from the internal ones (the fields they
   share; d->stepper is not copied, o->method points to it). */
void api_dyn_opts_public(foilx_dyn_opts_t o, const dyn_opts_t d);

#ifdef __cplusplus
}
#endif

#endif
