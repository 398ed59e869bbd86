/* foilx system: the exact critical-point system of U derived from (1.4),
   through foilx_system_derive (a client of the public API). */
#include <stdio.h>
#include <string.h>
#include <foilx/foilx.h>
#include <foilx/foilx_system.h>
#include "cli_client.h"
#include "commands.h"

static const char usage_text[] =
    "Usage: foilx system [--a A --q1 Q --q2 Q --R R --rho RHO --m M] [--symbolic] [--format text|json]\n\n"
    "Prints the exact polynomial system of the equilibria, derived in exact rational\n"
    "arithmetic from the logarithms of (1.4): grad U = rho/(4 pi) (px, py)/den with\n"
    "py = y g, the factors of den with multiplicities, and the invariant-line\n"
    "polynomial: dU/dx(x, 0) = rho/(4 pi) line/line_den in lowest terms.\n"
    "Parameters are exact rationals; rho and m do not enter the polynomials.\n"
    "With --symbolic, a, q1, q2, R are variables (order x, y, a, q1, q2, R).";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "symbolic", NULL, "keep a, q1, q2, R as variables (ignores the parameter values)" },
    { "format", "FMT", "text or json (default text)" },
    { NULL, NULL, NULL }
};

static void put_poly(FILE *fp, int json, const char *name, const char *what,
                     const fmpq_mpoly_t f, const foilx_system_t S, int last)
{
    char *s = fmpq_mpoly_get_str_pretty(f, foilx_system_var_names(), S->ctx);
    slong d = foilx_system_degree_xy(f, S);
    if (json)
    {
        fprintf(fp, "  \"%s\": {\"degree\": %ld, \"terms\": %ld, \"poly\": ", name, d,
                fmpq_mpoly_length(f, S->ctx));
        cli_json_string(fp, s);
        fprintf(fp, "}%s\n", last ? "" : ",");
    }
    else
        fprintf(fp, "%s (%s; degree %ld in x, y; %ld terms):\n  %s\n", name, what, d,
                fmpq_mpoly_length(f, S->ctx), s);
    flint_free(s);
}

int cmd_system(int argc, char **argv)
{
    cli_t c;
    foilx_params *p = NULL;
    foilx_system_t S;
    const char *fmt;
    char msg[320];
    int st = cli_parse(c, "system", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    foilx_system_init(S);
    if ((p = cli_params_new(c)) == NULL || !cli_choice(&fmt, c, "format", "text", "text|json"))
        goto out;
    int json = !strcmp(fmt, "json"), sym = cli_has(c, "symbolic");
    foilx_status ss = foilx_system_derive(S, sym ? NULL : p, msg, sizeof msg);
    if (ss != FOILX_OK)
    {
        cli_error(c, "%s", msg);
        goto out;
    }

    cli_out *o;
    FILE *fp = cli_out_open(&o, NULL);
    if (fp == NULL)
    {
        status = cli_write_error(c, NULL);
        goto out;
    }
    char *cst = fmpq_get_str(NULL, 10, S->den_factors->constant);
    if (json)
    {
        fprintf(fp, "{\n  \"exact\": true,\n  \"symbolic\": %s,\n", sym ? "true" : "false");
        if (!sym)
        {
            fprintf(fp, "  \"parameters\": {\"a\": ");
            cli_json_string(fp, cli_param_given(c, p, "a"));
            fprintf(fp, ", \"q1\": "); cli_json_string(fp, cli_param_given(c, p, "q1"));
            fprintf(fp, ", \"q2\": "); cli_json_string(fp, cli_param_given(c, p, "q2"));
            fprintf(fp, ", \"R\": "); cli_json_string(fp, cli_param_given(c, p, "R"));
            fprintf(fp, ", \"rho\": "); cli_json_string(fp, cli_param_given(c, p, "rho"));
            fprintf(fp, ", \"m\": "); cli_json_string(fp, cli_param_given(c, p, "m"));
            fprintf(fp, "},\n");
        }
        fprintf(fp, "  \"variables\": [");
        for (slong i = 0; i < S->nvars; i++)
            fprintf(fp, "%s\"%s\"", i ? ", " : "", foilx_system_var_names()[i]);
        fprintf(fp, "],\n  \"meaning\": \"grad U = rho/(4 pi) (px, py)/den, py = y g, "
                    "dU/dx(x,0) = rho/(4 pi) line/line_den\",\n");
        put_poly(fp, 1, "px", "", S->px, S, 0);
        put_poly(fp, 1, "py", "", S->py, S, 0);
        put_poly(fp, 1, "g", "", S->g, S, 0);
        put_poly(fp, 1, "den", "", S->den, S, 0);
        fprintf(fp, "  \"den_constant\": \"%s\",\n  \"den_factors\": [", cst);
        for (slong i = 0; i < S->den_factors->num; i++)
        {
            char *s = fmpq_mpoly_get_str_pretty(S->den_factors->poly + i, foilx_system_var_names(), S->ctx);
            fprintf(fp, "%s\n    {\"degree\": %ld, \"multiplicity\": %ld, \"poly\": ", i ? "," : "",
                    foilx_system_degree_xy(S->den_factors->poly + i, S),
                    fmpz_get_si(S->den_factors->exp + i));
            cli_json_string(fp, s);
            fprintf(fp, "}");
            flint_free(s);
        }
        fprintf(fp, "\n  ],\n");
        put_poly(fp, 1, "line", "", S->line, S, 0);
        put_poly(fp, 1, "line_den", "", S->line_den, S, 1);
        fprintf(fp, "}\n");
    }
    else
    {
        if (sym)
            fprintf(fp, "# symbolic parameters: variables x, y, a, q1, q2, R (in this order)\n");
        else
            fprintf(fp, "# parameters (exact rationals): a=%s q1=%s q2=%s R=%s (rho=%s and m=%s do not enter)\n",
                    cli_param_given(c, p, "a"), cli_param_given(c, p, "q1"), cli_param_given(c, p, "q2"), cli_param_given(c, p, "R"), cli_param_given(c, p, "rho"), cli_param_given(c, p, "m"));
        fprintf(fp, "# derived from the logarithms of (1.4) in exact arithmetic:\n"
                    "#   grad U = rho/(4 pi) (px, py) / den,  py = y g,\n"
                    "#   dU/dx(x, 0) = rho/(4 pi) line / line_den (lowest terms)\n");
        put_poly(fp, 0, "px", "numerator of dU/dx", S->px, S, 0);
        put_poly(fp, 0, "py", "numerator of dU/dy", S->py, S, 0);
        put_poly(fp, 0, "g", "py / y", S->g, S, 0);
        put_poly(fp, 0, "den", "common denominator, monic", S->den, S, 0);
        fprintf(fp, "den = %s * product of %ld factors:\n", cst, S->den_factors->num);
        for (slong i = 0; i < S->den_factors->num; i++)
        {
            char *s = fmpq_mpoly_get_str_pretty(S->den_factors->poly + i, foilx_system_var_names(), S->ctx);
            fprintf(fp, "  (%s)^%ld   [degree %ld]\n", s, fmpz_get_si(S->den_factors->exp + i),
                    foilx_system_degree_xy(S->den_factors->poly + i, S));
            flint_free(s);
        }
        put_poly(fp, 0, "line", "invariant-line polynomial", S->line, S, 0);
        put_poly(fp, 0, "line_den", "its denominator", S->line_den, S, 0);
    }
    flint_free(cst);
    status = cli_out_commit(o) == 0 ? 0 : cli_write_error(c, NULL);
out:
    foilx_system_clear(S);
    foilx_params_free(p);
    return status;
}
