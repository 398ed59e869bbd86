/* foilx basins --certify (the certified basins, foilx_basins_certify): its
   options (one line in cmd_basins' table) and its run, called by cmd_basins
   after the floating-point grid, which it uses as the hint. Public types
   only (a client of the public API). */
#ifndef FOILX_BASINS_CERTIFY_H
#define FOILX_BASINS_CERTIFY_H

#include <foilx/foilx.h>
#include "cli_opts.h"

#define BASINS_CERTIFY_OPTS \
    { "certify", NULL, "certify every pixel by validated integration (notes/validated.md)" }, \
    { "json", NULL, "with --certify: the report as JSON on standard output" }, \
    { "valid-method", "M", "with --certify: wrapping control, direct or lohner (default: see notes/validated.md)" }, \
    { "passes", "P", "with --certify: 1..4 precision escalations for undecided pixels (default 2)" }

/* The exit status: 0 every pixel decided and every output written, 1 some
   undecided (outputs written) or a failure, 2 bad input. fig, csv, grid are
   the checked output paths (or NULL); title the figure's parameter line;
   tmax the time limit of every run (--tmax). */
int basins_certify_run(const cli_t c, const foilx_params *p, const foilx_basins_t H,
                       const foilx_basins_opts_t bo, double tmax, const char *fig, const char *csv, const char *grid,
                       const char *title);

#endif
