/* foilx eval: certified U, grad U and Hess U at one exact point. */
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "model.h"
#include "output.h"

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

/* Each ball's radius is below 2^-bits times the largest magnitude among the
   values (so exact zeros, e.g. U_y on the axis, count as accurate). */
static int accurate(arb_srcptr v, int n, slong bits)
{
    arb_t scale, t;
    int ok = 1;
    arb_init(scale); arb_init(t);
    for (int i = 0; i < n; i++)
    {
        if (!arb_is_finite(v + i))
            ok = 0;
        arb_get_abs_ubound_arf(arb_midref(t), v + i, 30);
        if (arf_cmp(arb_midref(t), arb_midref(scale)) > 0)
            arf_set(arb_midref(scale), arb_midref(t));
    }
    arf_mul_2exp_si(arb_midref(scale), arb_midref(scale), -bits);
    for (int i = 0; ok && i < n; i++)
    {
        arf_set_mag(arb_midref(t), arb_radref(v + i));
        if (arf_cmp(arb_midref(t), arb_midref(scale)) > 0)
            ok = 0;
    }
    arb_clear(scale); arb_clear(t);
    return ok;
}

int cmd_eval(int argc, char **argv)
{
    cli_t c;
    foilx_params_t p;
    fmpq_t x, y;
    long digits;
    const char *fmt;
    int st = cli_parse(c, "eval", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    foilx_params_init(p);
    fmpq_init(x); fmpq_init(y);
    if (!cli_params(p, c) || !cli_long(&digits, c, "digits", 15, 1, 1000)
        || !cli_choice(&fmt, c, "format", "text", "text|json"))
        goto out;
    if (!cli_has(c, "x") || !cli_has(c, "y"))
    {
        cli_error(c, "--x and --y are required");
        goto out;
    }
    if (!cli_rational(x, c, "x", NULL) || !cli_rational(y, c, "y", NULL))
        goto out;

    arb_struct v[6];  /* U, Ux, Uy, Uxx, Uxy, Uyy */
    arb_t bx, by;
    model_arb_t M;
    slong bits = (slong) (digits * 3.33) + 4, prec;
    for (int i = 0; i < 6; i++) arb_init(v + i);
    arb_init(bx); arb_init(by);
    int inside = 0, ok = 0;
    for (prec = bits + 32; prec <= 16 * bits + 4096; prec *= 2)
    {
        model_arb_init(M, p, prec);
        arb_set_fmpq(bx, x, prec);
        arb_set_fmpq(by, y, prec);
        if (!model_arb_box_in_domain(M, bx, by, prec))
        {
            inside = 1;
            model_arb_clear(M);
            break;
        }
        model_arb_eval(v + 0, v + 1, v + 3, M, bx, by, prec);
        model_arb_clear(M);
        if (accurate(v, 6, bits))
        {
            ok = 1;
            break;
        }
    }
    if (inside)
    {
        char *sx = fmpq_get_str(NULL, 10, x), *sy = fmpq_get_str(NULL, 10, y);
        cli_error(c, "point (%s, %s) is not outside both contact discs (x -+ a)^2 + y^2 <= R^2", sx, sy);
        flint_free(sx); flint_free(sy);
    }
    else
    {
        static const char *names[6] = { "U", "U_x", "U_y", "U_xx", "U_xy", "U_yy" };
        foilx_outfile_t o;
        FILE *fp = foilx_outfile_open(o, NULL);
        if (!strcmp(fmt, "json"))
        {
            fprintf(fp, "{\"status\": \"%s\", \"digits\": %ld", ok ? "certified" : "undecided", digits);
            for (int i = 0; i < 6; i++)
            {
                char *m, *r;
                foilx_arb_get_strs(&m, &r, v + i, digits);
                fprintf(fp, ", \"%s\": \"%s\", \"%s_radius\": \"%s\"", names[i], m, names[i], r);
                flint_free(m); flint_free(r);
            }
            fprintf(fp, "}\n");
        }
        else
        {
            fprintf(fp, "# parameters (exact rationals): a=%s q1=%s q2=%s R=%s rho=%s m=%s; point (%s, %s)\n",
                    cli_param_text(c, p, "a"), cli_param_text(c, p, "q1"), cli_param_text(c, p, "q2"), cli_param_text(c, p, "R"), cli_param_text(c, p, "rho"), cli_param_text(c, p, "m"),
                    cli_str(c, "x", ""), cli_str(c, "y", ""));
            fprintf(fp, "# status: %s\n", ok ? "certified (each ball contains the true value)"
                                             : "undecided (requested accuracy not reached)");
            for (int i = 0; i < 6; i++)
            {
                char *m, *r;
                foilx_arb_get_strs(&m, &r, v + i, digits);
                fprintf(fp, "%-5s = %s +/- %s\n", names[i], m, r);
                flint_free(m); flint_free(r);
            }
        }
        status = foilx_outfile_commit(o) == 0 ? (ok ? 0 : 1) : cli_write_error(c, NULL);
    }
    for (int i = 0; i < 6; i++) arb_clear(v + i);
    arb_clear(bx); arb_clear(by);
out:
    foilx_params_clear(p);
    fmpq_clear(x); fmpq_clear(y);
    return status;
}
