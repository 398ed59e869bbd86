/* foilx: the public interface, one header per module of the pipeline
   model -> exact systems -> certified isolation -> branches -> dynamics. */
#ifndef FOILX_H
#define FOILX_H

#include "params.h"          /* exact parameters */
#include "model.h"           /* U, grad U, Hess U, the flow (double and balls) */
#include "poly_system.h"     /* exact critical-point systems */
#include "poly_equilibria.h" /* certified, complete lists of equilibria */
#include "cont.h"            /* continuation of branches (heuristic) */
#include "cont_bif.h"        /* certified bifurcation values */
#include "dipole.h"          /* the dipole limit */
#include "dyn_integrate.h"   /* trajectories (heuristic) */
#include "output.h"

#endif
