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
/* Printed balls (issue 9: a printed ball is a ball). foilx_arb_get_strs
   sets *mid and *rad (flint_free both) to the pair printed as
   "mid +/- rad" for the ball x at digits significant digits, such that the
   closed interval [mid - rad, mid + rad], the decimals read exactly,
   contains the whole ball x (hence the true value it encloses):
   - mid is the midpoint of x rounded to digits significant digits
     (arb_get_str), or "0" when |midpoint| < radius/256 (noise, e.g. a
     coordinate on an axis);
   - rad is a decimal d.dd e+-XX (the style of %.2e), rounded up, that is
     >= |mid - midpoint(x)| + radius(x): the printed midpoint is read back
     exactly and the difference bounded in ball arithmetic (mag, rounding
     up). It is "0.00e+00" only when x is exact and mid is exactly its
     midpoint, and "inf" when x is not finite.
   The radius therefore depends on the digits of the midpoint: print a mid
   and a rad only from the same digits. Either pointer may be NULL (that
   string is not made). Returns 1 if the radius is finite, 0 if "inf".
   Tested by tests/output/t_output.c (exact check on random balls) and
   tests/cli/cli_enclosures.sh (every command that prints balls). */
int foilx_arb_get_strs(char **mid, char **rad, const arb_t x, slong digits);
/* The mid of foilx_arb_get_strs alone: a value rounded to digits, which
   encloses nothing by itself (print no radius with it but the one below). */
char *foilx_arb_mid_str(const arb_t x, slong digits);
/* The rad of foilx_arb_get_strs alone, for the midpoint printed at the same
   digits (flint_free). */
char *foilx_arb_rad_str(const arb_t x, slong digits);

/* Monotonic wall-clock seconds, for timings reported in indexes. */
double foilx_wall_seconds(void);

#ifdef __cplusplus
}
#endif

#endif
