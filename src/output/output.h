/* Output that is all or nothing: every file is written to a temporary name
   beside its target and renamed into place on commit, so an error or Ctrl-C
   leaves no partial output. Standard output ("-" or NULL path) is buffered
   in memory and printed on commit. */
#ifndef FOILX_OUTPUT_H
#define FOILX_OUTPUT_H

#include <stdio.h>
#include <arb.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    FILE *fp;
    char *path;   /* target, NULL for standard output */
    char *tmp;    /* temporary file name, NULL for standard output */
    char *buf;    /* memory buffer for standard output */
    size_t len;
}
foilx_outfile_struct;

typedef foilx_outfile_struct foilx_outfile_t[1];

/* Opens path ("-" or NULL: standard output). Returns the stream, or NULL
   with errno set if the temporary file cannot be created. */
FILE *foilx_outfile_open(foilx_outfile_t o, const char *path);
/* Closes and renames into place (or prints). Returns 0 on success. */
int foilx_outfile_commit(foilx_outfile_t o);
/* Closes and removes the temporary file. Safe to call after commit. */
void foilx_outfile_abort(foilx_outfile_t o);

/* Installs SIGINT/SIGTERM handlers that remove every open temporary file
   and exit with status 130. */
void foilx_signals_install(void);

/* Creates directory path and its parents if missing. Returns 0 on success. */
int foilx_mkdir_p(const char *path);

/* Writes s as a JSON string literal (with quotes). */
void foilx_json_string(FILE *fp, const char *s);
/* Decimal string of the midpoint of x with digits significant digits, or
   "0" when |midpoint| < radius/256 (then "0 +/- foilx_arb_rad_str(x)" still
   encloses x); the caller frees it with flint_free. */
char *foilx_arb_mid_str(const arb_t x, slong digits);
/* Upper bound of the radius of x as a short decimal string (flint_free). */
char *foilx_arb_rad_str(const arb_t x);

/* Monotonic wall-clock seconds, for timings reported in indexes. */
double foilx_wall_seconds(void);

#ifdef __cplusplus
}
#endif

#endif
