/* Seeding the continuation: the equilibria at the start value of the
   parameter. When the core's certified enumeration (poly_equilibria_solve)
   is available and certifies the count, its boxes are the seeds, so no
   branch present at the start value is missed; otherwise a grid of Newton
   starts is used (heuristic) and the result says so. */
#ifndef FOILX_CONT_SEED_H
#define FOILX_CONT_SEED_H

#include "cont.h"
#include "params.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Runs cont_d_run on p (the parameter o->param at o->lo) with the best
   seeds available. Returns 0 on success. */
int cont_seed_run(cont_result_t r, const foilx_params_t p, const model_d_t M, const cont_opts_t o);

#ifdef __cplusplus
}
#endif

#endif
