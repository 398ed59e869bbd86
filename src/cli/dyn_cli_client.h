/* Command-line helpers shared by the dynamics/figure commands, in public
   types only (dyn_cli.h adds those in the library's internal types): the
   options of the integrator (orbit, basins, scatter: --stepper --epsabs
   --epsrel --tmax --contact-gap --r-far), the plotting window --x/--y and
   the figure path --out. */
#ifndef FOILX_DYN_CLI_CLIENT_H
#define FOILX_DYN_CLI_CLIENT_H

#include <stdio.h>
#include <foilx/foilx.h>
#include "cli_opts.h"

#define DYN_CLI_OPTS \
    { "stepper", "NAME", "GSL stepper: rk8pd (default), rkck, rkf45, rk4, rk2, rk4imp, bsimp, msadams" }, \
    { "epsabs", "TOL", "absolute tolerance per step (default 1e-12)" }, \
    { "epsrel", "TOL", "relative tolerance per step (default 1e-12)" }, \
    { "tmax", "T", "time limit: still running then = undecided" }, \
    { "contact-gap", "G", "contact event at distance R(1+G) from a source (default 1e-4)" }, \
    { "r-far", "R", "escape radius (default 10 (a + R); scatter and dimension --fig 7: 300)" }

/* Reads the integrator options into the public o (tmax_def is the
   command's default time limit; the rest over foilx_dyn_opts_init) and
   validates them; 1 on success, else 0 after a one-line error (exit 2). */
int dyn_cli_opts_public(foilx_dyn_opts_t o, const cli_t c, double tmax_def);

/* The progress reports of the long computations (basins, scatter) on stderr:
   a bar on a terminal; otherwise one line every 10 s once a run has lasted
   10 s, so that no run stays silent for a minute. */
typedef struct { double t0, last; int tty, open; } dyn_cli_progress_struct;
void dyn_cli_progress_init(dyn_cli_progress_struct *P);
void dyn_cli_progress(void *data, const char *stage, long done, long total);
void dyn_cli_progress_end(dyn_cli_progress_struct *P);

/* Reads an initial-condition number (an exact rational, rounded to the
   nearest double); 1 on success. */
int dyn_cli_number(double *res, const cli_t c, const char *name, const char *def);

/* Reads the window --x LO:HI and --y LO:HI (exact rationals, rounded to
   the nearest doubles; xdef, ydef the defaults) into w = { xlo, xhi, ylo,
   yhi }; 1 on success, else 0 after a one-line error. */
int dyn_cli_window(double *w, const cli_t c, const char *xdef, const char *ydef);

/* Reads --out into *fig and checks that its extension names a figure format
   (.png, .svg, .pdf). With required set, a missing --out is an error;
   otherwise *fig may be NULL. 1 on success, else 0 after a one-line error. */
int dyn_cli_figure(const char **fig, const cli_t c, int required);
/* The required --out figure and the CSV beside it, both checked writable and
   distinct before any work (dyn_cli_outputs). Returns 1, or 0 after the message. */
int dyn_cli_figure_with_csv(const char **fig, const cli_t c);

/* The data file: --csv if given, else (with a figure) the CSV beside fig
   (figx_data_path, written into buf), else NULL. */
const char *dyn_cli_csv(char *buf, size_t len, const cli_t c, const char *fig);

/* Checks before any work that the figure fig and the data file csv (either
   may be NULL; csv_what names it in messages, e.g. "--csv") can be created
   and are not the same file; 1, else 0 after a one-line error (exit 2). */
int dyn_cli_outputs(const cli_t c, const char *fig, const char *csv, const char *csv_what);

/* The writers of a grid command's three outputs (each may be unused). */
typedef struct
{
    void (*write_csv)(FILE *fp, void *data);
    void (*write_grid)(FILE *fp, void *data);
    int (*draw)(const char *path, void *data, char *msg, size_t len);   /* 0, or -1 with msg */
    void *data;
}
dyn_cli_writers;

/* Writes the CSV csv, the binary grid grid and the figure fig (any may be
   NULL) together: all of them appear, or none (a foilx_outfile group).
   0 on success; 2 when a file cannot be opened; 1 when a write or the
   figure failed; one line on stderr for either failure. */
int dyn_cli_write_group(const cli_t c, const char *fig, const char *csv, const char *grid, const dyn_cli_writers *w);

/* Runs cmd(argc, argv) with its standard output going to the file
   logpath (written whole or not at all: temporary file + rename); for the
   reproduce jobs, which keep each command's printed values beside its
   figure. Returns the command's status (1 if the log cannot be written). */
int dyn_cli_run_logged(int (*cmd)(int, char **), int argc, char **argv, const char *logpath);

#endif
