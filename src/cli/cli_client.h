/* The command line's helpers for the commands that are clients of the
   public API (notes/api.md): public types only, so that a command written
   against <foilx/...> and this header sees no internal type. The rule is
   checked by tests/check_includes.sh (the "clients" block of
   notes/architecture.md). */
#ifndef FOILX_CLI_CLIENT_H
#define FOILX_CLI_CLIENT_H

#include <stdio.h>
#include <foilx/foilx.h>
#include "cli_opts.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Reads --a --q1 --q2 --R --rho --m (paper defaults (2.1)) into a new
   public parameter set and validates it (the messages of every command);
   NULL after a one-line error (exit status 2). foilx_params_free it. */
foilx_params *cli_params_new(const cli_t c);

/* The text parameter name was given as on the command line, uncut, or the
   default's text ("2", "5", "1") when not given. */
const char *cli_param_given(const cli_t c, const foilx_params *p, const char *name);

/* Whole-or-absent output (a temporary file renamed into place on commit;
   "-" or NULL: standard output, printed on commit). cli_out_open returns
   the stream and sets *o, or NULL with errno set. cli_out_commit checks
   every write and frees o: 0, or -1 with errno set (the file removed). */
typedef struct cli_out_struct cli_out;
FILE *cli_out_open(cli_out **o, const char *path);
int cli_out_commit(cli_out *o);
/* Removes the temporary file and frees o. */
void cli_out_abort(cli_out *o);
/* Files that land together or not at all (a figure and its CSV): between
   begin and end, commits only complete and check their files; end(1) then
   renames all of them into place (0 on success), end(0) removes them. */
void cli_out_group_begin(void);
int cli_out_group_end(int commit);

/* s as a JSON string literal (with the quotes). */
void cli_json_string(FILE *fp, const char *s);

/* Prints the ball x as "mid +/- rad" at digits (foilx_ball_get_strs:
   the printed radius covers the rounding of the printed midpoint) with
   fmt a printf format taking the two strings, e.g. "%s +/- %s". */
void cli_print_ball(FILE *fp, const char *fmt, const arb_t x, long digits);

#ifdef __cplusplus
}
#endif

#endif
