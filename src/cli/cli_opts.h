/* Command-line option parsing shared by every foilx command, in public
   and FLINT types only (cli.h adds the internal parameter type).
   Errors are one line on stderr naming the bad value (escaped, shortened);
   usage errors add "try 'foilx CMD --help'". Functions return status codes;
   nothing here exits. Exit statuses (notes/cli.md): 0 done, 1 undecided or
   could not finish (a write failing mid-way), 2 bad input (an output that
   cannot be created included), 128 + n on signal n. */
#ifndef FOILX_CLI_OPTS_H
#define FOILX_CLI_OPTS_H

#include <stdio.h>
#include <flint/fmpq.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CLI_MAX_OPTS 64
#define FOILX_EXIT_USAGE 2

typedef struct
{
    const char *name;  /* without the leading "--" */
    const char *arg;   /* metavariable, or NULL for a flag */
    const char *help;
}
cli_opt;

typedef struct
{
    const char *cmd;     /* e.g. "equilibria" */
    const char *usage;   /* synopsis and description printed by --help */
    const cli_opt *opts;
    int nopts;
    const char *value[CLI_MAX_OPTS];
    int given[CLI_MAX_OPTS];
}
cli_struct;

typedef cli_struct cli_t[1];

/* Parses argv[1..argc-1] (argv[0] is the command name). Returns 0 on
   success, 1 when --help was printed (exit 0), FOILX_EXIT_USAGE on a usage
   error (one line on stderr). */
int cli_parse(cli_t c, const char *cmd, const char *usage, const cli_opt *opts,
              int argc, char **argv);
void cli_print_help(const cli_t c, FILE *fp);

int cli_has(const cli_t c, const char *name);
const char *cli_str(const cli_t c, const char *name, const char *def);

/* Every number goes through foilx_rational_parse (exact), with one rule:
   a double is the exact rational rounded to nearest, refused if it overflows
   or is below the normal range (exact 0 excepted); an integer must be an exact
   integer in range. Each returns 1 on success, 0 after printing a one-line
   error naming the bad value. Absent options take def (a string parsed as the
   option's value). */
/* s as the value of --name: "too long" and "not a rational" told apart. */
int cli_value_rational(fmpq_t res, const cli_t c, const char *name, const char *s);
/* q (the value s of --name) as a double by the rule above. */
int cli_q_double(double *res, const cli_t c, const char *name, const char *s, const fmpq_t q);
int cli_value_double(double *res, const cli_t c, const char *name, const char *s);
int cli_rational(fmpq_t res, const cli_t c, const char *name, const char *def);
int cli_long(long *res, const cli_t c, const char *name, long def, long lo, long hi);
int cli_double(double *res, const cli_t c, const char *name, double def);
/* "lo:hi" with lo < hi, exact rationals. */
int cli_range(fmpq_t lo, fmpq_t hi, const cli_t c, const char *name, const char *def);
/* The same, each end rounded to a double by the rule above. */
int cli_range_d(double *lo, double *hi, const cli_t c, const char *name, const char *def);
/* One of the '|'-separated words in choices, e.g. "text|json|csv|latex". */
int cli_choice(const char **res, const cli_t c, const char *name, const char *def,
               const char *choices);

/* The next item of a comma-separated list at *s, whole (malloc'ed; free
   it), advancing *s (NULL after the last item); NULL at the end. "" gives
   one empty item, "1," two. */
char *cli_list_item(const char **s);

/* s escaped for a message (C-style \n, \xHH for control and non-UTF-8
   bytes) and, beyond 40 characters, shortened to "first 40... (N characters)".
   A static buffer (8 in rotation). */
const char *cli_show(const char *s);

/* Checks the n output paths (NULL entries skipped; what[i] names each in
   messages, e.g. "--out"): each can be created, and no two are the same
   file. 1 on success, else 0 after a one-line error (exit status 2). */
int cli_outputs(const cli_t c, int n, const char *const *paths, const char *const *what);

/* "PATH: write failed (strerror(errno))" as one line; returns 1 (the exit
   status of a write failing mid-way). */
int cli_write_error(const cli_t c, const char *path);

/* Options for the six model parameters, to splice into option tables. */
#define CLI_PARAM_OPTS \
    { "a", "A", "half the distance between the sources (default 2)" }, \
    { "q1", "Q", "intensity of the left source at (-a, 0) (default 5)" }, \
    { "q2", "Q", "intensity of the right source at (a, 0) (default 1)" }, \
    { "R", "R", "radius of the foil (default 1)" }, \
    { "rho", "RHO", "fluid density (default 1)" }, \
    { "m", "M", "mass of the foil (default 1)" }

/* Prints "foilx CMD: message" as one line on stderr; returns FOILX_EXIT_USAGE. */
int cli_error(const cli_t c, const char *fmt, ...);

#ifdef __cplusplus
}
#endif

#endif
