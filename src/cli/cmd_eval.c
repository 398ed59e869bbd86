/* foilx eval: certified U, grad U and Hess U at one exact point, through
   foilx_potential_eval (a client of the public API). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <foilx/foilx.h>
#include "cli_client.h"
#include "commands.h"

static const char usage_text[] =
    "Usage: foilx eval --x X --y Y [--a A --q1 Q --q2 Q --R R --rho RHO --m M] [--digits N] [--format text|json]\n\n"
    "Evaluates the potential U of (1.4), its gradient and its Hessian at the exact\n"
    "point (X, Y) in ball arithmetic: each printed value is the midpoint of a ball\n"
    "proven to contain the true value, with the ball's radius.";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "x", "X", "x-coordinate of the foil's centre (exact rational)" },
    { "y", "Y", "y-coordinate of the foil's centre (exact rational)" },
    { "digits", "N", "significant digits wanted (default 15)" },
    { "format", "FMT", "text or json (default text)" },
    { NULL, NULL, NULL }
};

int cmd_eval(int argc, char **argv)
{
    cli_t c;
    foilx_params *p = NULL;
    fmpq_t x, y;
    long digits;
    const char *fmt;
    int st = cli_parse(c, "eval", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    fmpq_init(x); fmpq_init(y);
    if ((p = cli_params_new(c)) == NULL || !cli_long(&digits, c, "digits", 15, 1, 1000)
        || !cli_choice(&fmt, c, "format", "text", "text|json"))
        goto out;
    if (!cli_has(c, "x") || !cli_has(c, "y"))
    {
        cli_error(c, "--x and --y are required");
        goto out;
    }
    if (!cli_rational(x, c, "x", NULL) || !cli_rational(y, c, "y", NULL))
        goto out;

    foilx_potential_t V;
    foilx_potential_init(V);
    foilx_status es = foilx_potential_eval(V, p, x, y, digits, NULL, 0);
    if (es == FOILX_EDOMAIN)
    {
        char *sx = fmpq_get_str(NULL, 10, x), *sy = fmpq_get_str(NULL, 10, y);
        cli_error(c, "point (%s, %s) is not outside both contact discs (x -+ a)^2 + y^2 <= R^2", sx, sy);
        flint_free(sx); flint_free(sy);
    }
    else if (es == FOILX_OK || es == FOILX_UNDECIDED)
    {
        static const char *names[6] = { "U", "U_x", "U_y", "U_xx", "U_xy", "U_yy" };
        arb_srcptr v[6] = { V->U, V->grad[0], V->grad[1], V->hess[0], V->hess[1], V->hess[2] };
        int ok = es == FOILX_OK;
        cli_out *o;
        FILE *fp = cli_out_open(&o, NULL);
        if (fp == NULL)
            status = cli_write_error(c, NULL);
        else if (!strcmp(fmt, "json"))
        {
            fprintf(fp, "{\"status\": \"%s\", \"digits\": %ld", ok ? "certified" : "undecided", digits);
            for (int i = 0; i < 6; i++)
            {
                char *m = NULL, *r = NULL;
                foilx_ball_get_strs(&m, &r, v[i], digits);
                fprintf(fp, ", \"%s\": \"%s\", \"%s_radius\": \"%s\"", names[i], m, names[i], r);
                free(m); free(r);
            }
            fprintf(fp, "}\n");
        }
        else
        {
            fprintf(fp, "# parameters (exact rationals): a=%s q1=%s q2=%s R=%s rho=%s m=%s; point (%s, %s)\n",
                    cli_param_given(c, p, "a"), cli_param_given(c, p, "q1"), cli_param_given(c, p, "q2"),
                    cli_param_given(c, p, "R"), cli_param_given(c, p, "rho"), cli_param_given(c, p, "m"),
                    cli_str(c, "x", ""), cli_str(c, "y", ""));
            fprintf(fp, "# status: %s\n", ok ? "certified (each ball contains the true value)"
                                             : "undecided (requested accuracy not reached)");
            for (int i = 0; i < 6; i++)
            {
                fprintf(fp, "%-5s = ", names[i]);
                cli_print_ball(fp, "%s +/- %s\n", v[i], digits);
            }
        }
        if (fp != NULL)
            status = cli_out_commit(o) == 0 ? (ok ? 0 : 1) : cli_write_error(c, NULL);
    }
    else
        cli_error(c, "%s", foilx_strerror(es));
    foilx_potential_clear(V);
out:
    foilx_params_free(p);
    fmpq_clear(x); fmpq_clear(y);
    return status;
}
