/* INTERNAL (not installed): for the command line, which links the library
   statically and keeps internal solvers where it needs them (--batch): the
   library's own result of poly_equilibria_solve moved into the public type,
   so that one set of writers serves both. */
#ifndef FOILX_API_BRIDGE_H
#define FOILX_API_BRIDGE_H

#include <foilx/foilx_equilibria.h>
#include "poly_equilibria.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Moves the balls of r into res (r keeps valid, unspecified balls; clear or
   reuse it as usual) and maps the status, types and excluded reasons.
   Returns res->status. */
foilx_status api_equilibria_take(foilx_equilibria_t res, poly_equilibria_t r);

#ifdef __cplusplus
}
#endif

#endif
