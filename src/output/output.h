/* Output that is all or nothing: every file is written to a temporary name
   beside its target and renamed into place on commit, so an error or Ctrl-C
   leaves no partial output; every write is checked. Standard output ("-" or
   NULL path) is buffered in memory and printed on commit. */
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
    char *path;   /* the file written: the target, a symlink resolved; NULL for standard output */
    char *tmp;    /* temporary file beside path; NULL for standard output or a direct write */
    char *buf;    /* memory buffer for standard output */
    size_t len;
    int direct;   /* path exists and is not a regular file (a device, a FIFO): written in place */
}
foilx_outfile_struct;

typedef foilx_outfile_struct foilx_outfile_t[1];

/* Opens path ("-" or NULL: standard output). A new or regular file is
   written to a temporary file ".foilx.XXXXXX" in the same directory (mkstemp)
   and renamed into place on commit; a symlink is resolved and its target
   written the same way (a dangling symlink is refused); an existing file that
   is not regular (a device such as /dev/null, a FIFO) is opened and written in
   place, never replaced. Returns the stream, or NULL with errno set ("" is
   ENOENT, a directory EISDIR). */
FILE *foilx_outfile_open(foilx_outfile_t o, const char *path);
/* Opens path for a writer that opens the file by name itself (PLplot): as
   foilx_outfile_open, but the temporary file (or, written in place, path) is
   closed again; the writer writes o->tmp if set, else o->path. Returns 0, or
   -1 with errno set. */
int foilx_outfile_open_named(foilx_outfile_t o, const char *path);
/* Checks, without writing anything, that path could be opened by
   foilx_outfile_open: 0, or -1 with errno set. */
int foilx_outfile_probe(const char *path);
/* Flushes and closes, checking every write (fflush, ferror, fclose; for
   standard output also the flush of stdout), and renames the temporary file
   into place (or prints the buffer). Inside a group the rename (or print) is
   deferred to foilx_outfile_group_end. Returns 0 on success; on failure
   removes the temporary file and returns -1 with errno set. */
int foilx_outfile_commit(foilx_outfile_t o);
/* Closes and removes the temporary file. Safe to call after commit. */
void foilx_outfile_abort(foilx_outfile_t o);

/* Groups of files that land together or not at all (a figure and its CSV):
   between group_begin and group_end, commits only complete and check their
   files; group_end(1) then renames all of them into place (0 on success),
   group_end(0) removes them (returns 0). Groups do not nest. */
void foilx_outfile_group_begin(void);
int foilx_outfile_group_end(int commit);

/* Removes every temporary file still open or pending (async-signal-safe). */
void foilx_outfile_remove_all(void);

/* 1 if paths a and b name the same file (after resolving symlinks and
   ".."; for files that do not exist yet, their directories resolved), else 0.
   "-" (standard output) equals only "-". */
int foilx_path_same(const char *a, const char *b);

/* Flushes standard output and checks it for write errors; 0 if all was
   written, -1 (errno set) otherwise. */
int foilx_stdout_check(void);

/* Installs SIGINT/SIGTERM/SIGHUP/SIGPIPE handlers that remove every open
   temporary file and exit with status 128 + the signal number (130, 143,
   129, 141). */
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
