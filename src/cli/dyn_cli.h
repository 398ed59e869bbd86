/* The helpers of dyn_cli_client.h, plus those in the library's internal
   types (for the commands that are not yet clients of the public API). */
#ifndef FOILX_DYN_CLI_H
#define FOILX_DYN_CLI_H

#include "cli.h"
#include "dyn_cli_client.h"
#include "dyn_integrate.h"
#include "fig.h"
#include "output.h"

/* Reads the options over the defaults already in o (tmax_def is the
   command's default time limit) and validates them; 1 on success, else 0
   after a one-line error (exit status 2). */
int dyn_cli_opts(dyn_opts_t o, const cli_t c, double tmax_def);

/* Ends a figure command: closes the figure f (path fig), then commits its
   data file oc (path csv). Both appear, or neither: on failure oc is
   aborted and a one-line error names the file that could not be written.
   1 on success, else 0. */
int dyn_cli_commit_figure(fig_t f, foilx_outfile_t oc, const cli_t c, const char *fig, const char *csv);

#endif
