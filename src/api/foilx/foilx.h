/* foilx: certified equilibria and dynamics of a circular foil between two
   point sources in an ideal fluid. The public interface of libfoilx
   (pkg-config foilx); the reference is notes/api.md.

   Every name is prefixed foilx_ / FOILX_. Exact inputs are FLINT fmpq_t
   rationals, certified outputs Arb balls (arb_t, acb_t): link FLINT and Arb
   as pkg-config says. The headers compile as C11 and as C++.

   Threads. Any thread may call any function concurrently on its own
   objects (parameters, solvers, results, options); an object is not shared
   between threads without the caller's locking (reading one object from
   several threads at once is fine). The one process-wide datum is the
   symbolic polynomial system of the equilibria (embedded at build time):
   the first solver made (or the first solve) loads it once, under a lock,
   and it is then only read; it is freed at exit. Any thread may call flint_cleanup()
   before it exits. The progress callbacks and runs hooks of the long
   computations (foilx_dynamics.h) are called from the calling thread only;
   foilx_runs_compute_packed may run on any thread. The library never prints, never exits, installs no
   signal handler and never sets GSL's error handler (foilx_dynamics.h says
   how GSL errors come back). */
#ifndef FOILX_FOILX_H
#define FOILX_FOILX_H

#include "foilx_export.h"
#include "foilx_status.h"
#include "foilx_params.h"
#include "foilx_equilibria.h"
#include "foilx_dynamics.h"
#include "foilx_bifurcation.h"
#include "foilx_potential.h"
#include "foilx_ball.h"
/* <foilx/foilx_system.h> (the exact polynomial system) is included on its
   own: FLINT's multivariate headers name parameters I, which <complex.h>
   defines as a macro. */

/* The version of the headers; foilx_version() is the library's. */
#define FOILX_VERSION_STRING "0.1.0"

#ifdef __cplusplus
extern "C" {
#endif

/* "0.1.0" (a string constant). */
FOILX_API const char *foilx_version(void);

#ifdef __cplusplus
}
#endif

#endif
