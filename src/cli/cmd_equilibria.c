/* foilx equilibria: the certified table of equilibria, in text, JSON, CSV or
   LaTeX; also the "equilibria" part of foilx reproduce. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "cmd_reproduce.h"
#include "output.h"
#include "poly_equilibria.h"

static const char usage_text[] =
    "Usage: foilx equilibria [--a A --q1 Q --q2 Q --R R --rho RHO --m M] [--digits N]\n"
    "                        [--format text|json|csv|latex] [--all] [--out FILE]\n\n"
    "Finds every equilibrium of the foil (critical point of U) strictly outside both contact\n"
    "discs, proves the list complete, encloses each point in a certified box and classifies\n"
    "it: the critical point of U (maximum, minimum, saddle) and the equilibrium of the 4-D\n"
    "Hamiltonian flow (saddle-saddle, saddle-center, center-center), with the eigenvalues\n"
    "+-sqrt(-h/mu) (h: eigenvalues of Hess U). Status 'undecided' (exit 1) says what could\n"
    "not be decided within the precision budget. Defaults: the paper's (2.1).";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "digits", "N", "significant digits of each box (default 15)" },
    { "format", "FMT", "text, json, csv or latex (default text)" },
    { "all", NULL, "also list the excluded roots of the cleared system and why" },
    { "out", "FILE", "write to FILE instead of standard output" },
    { NULL, NULL, NULL }
};

typedef enum { FMT_TEXT, FMT_JSON, FMT_CSV, FMT_LATEX } eq_format;

static const char *param_names[6] = { "a", "q1", "q2", "R", "rho", "m" };

/* The command's options while it writes: the parameters as given, uncut. */
static const cli_struct *given;

static const char *param_text(const foilx_params_t p, int i)
{
    const char *t[6] = { p->a_text, p->q1_text, p->q2_text, p->R_text, p->rho_text, p->m_text };
    return given != NULL ? cli_param_text(given, p, param_names[i]) : t[i];
}

static const fmpq *param_value(const foilx_params_t p, int i)
{
    const fmpq *v[6] = { p->a, p->q1, p->q2, p->R, p->rho, p->m };
    return v[i];
}

/* Eigenvalue lambda (and -lambda) as "re", "im" midpoint strings. */
static void lambda_strings(char **re, char **im, const acb_t l, slong digits)
{
    *re = foilx_arb_mid_str(acb_realref(l), digits);
    *im = foilx_arb_mid_str(acb_imagref(l), digits);
}

static void write_params_line(FILE *fp, const foilx_params_t p, const char *prefix)
{
    fprintf(fp, "%sparameters (read as exact rationals):", prefix);
    for (int i = 0; i < 6; i++)
    {
        char *s = fmpq_get_str(NULL, 10, param_value(p, i));
        fprintf(fp, " %s=%s", param_names[i], param_text(p, i));
        if (strcmp(s, param_text(p, i)))
            fprintf(fp, " (=%s)", s);
        flint_free(s);
    }
    fputc('\n', fp);
}

static void write_text(FILE *fp, const foilx_params_t p, const poly_equilibria_t res, slong digits, int all)
{
    write_params_line(fp, p, "# ");
    if (res->status == POLY_CERTIFIED)
        fprintf(fp, "# status: certified (the list is provably complete; each box contains exactly one equilibrium)\n");
    else if (res->count_certified)
        fprintf(fp, "# status: undecided (%s); the list and its boxes ARE proven complete, a type is not\n", res->reason);
    else
        fprintf(fp, "# status: undecided (%s); the list below is NOT proven complete\n", res->reason);
    fprintf(fp, "# count: %ld\n", (long) res->n);
    for (slong i = 0; i < res->n; i++)
    {
        const poly_equilibrium_struct *e = res->eq + i;
        char *x = foilx_arb_mid_str(e->x, digits), *y = foilx_arb_mid_str(e->y, digits);
        char *xr = foilx_arb_rad_str(e->x, digits), *yr = foilx_arb_rad_str(e->y, digits);
        char *U = foilx_arb_mid_str(e->U, digits);
        fprintf(fp, "\nequilibrium %ld%s\n", (long) i + 1, e->on_axis ? " (on the axis y = 0)" : "");
        fprintf(fp, "  x = %s +/- %s\n  y = %s +/- %s\n  U = %s\n", x, xr, y, yr, U);
        fprintf(fp, "  potential: %s; flow: %s\n", poly_potential_type_name(e->potential_type),
                poly_phase_type_name(e->phase_type));
        for (int k = 0; k < 2; k++)
        {
            char *h = foilx_arb_mid_str(e->h[k], digits), *re, *im;
            lambda_strings(&re, &im, e->lambda[k], digits);
            if (!strcmp(im, "0"))
                fprintf(fp, "  h%d = %s  ->  lambda = +-%s (real: a saddle direction)\n", k + 1, h, re);
            else if (!strcmp(re, "0"))
                fprintf(fp, "  h%d = %s  ->  lambda = +-%s i (imaginary: a centre direction)\n", k + 1, h, im);
            else
                fprintf(fp, "  h%d = %s  ->  lambda = +-(%s + %s i)\n", k + 1, h, re, im);
            flint_free(h); flint_free(re); flint_free(im);
        }
        flint_free(x); flint_free(y); flint_free(xr); flint_free(yr); flint_free(U);
    }
    if (all)
    {
        fprintf(fp, "\n# excluded roots of the cleared system: %ld\n", (long) res->nexcluded);
        for (slong i = 0; i < res->nexcluded; i++)
        {
            char *x = foilx_arb_mid_str(res->excluded[i].x, digits);
            char *y = foilx_arb_mid_str(res->excluded[i].y, digits);
            fprintf(fp, "  (%s, %s): %s\n", x, y, res->excluded[i].reason);
            flint_free(x); flint_free(y);
        }
    }
}

static void write_json(FILE *fp, const foilx_params_t p, const poly_equilibria_t res, slong digits, int all)
{
    fprintf(fp, "{\n  \"status\": \"%s\",\n  \"reason\": ", res->status == POLY_CERTIFIED ? "certified" : "undecided");
    foilx_json_string(fp, res->status == POLY_CERTIFIED ? "" : res->reason);
    fprintf(fp, ",\n  \"count\": %ld,\n  \"count_certified\": %s,\n  \"digits\": %ld,\n  \"parameters\": {",
            (long) res->n, (res->status == POLY_CERTIFIED || res->count_certified) ? "true" : "false", (long) digits);
    for (int i = 0; i < 6; i++)
    {
        fprintf(fp, "%s\"%s\": ", i ? ", " : "", param_names[i]);
        foilx_json_string(fp, param_text(p, i));
    }
    fprintf(fp, "},\n  \"parameters_exact\": {");
    for (int i = 0; i < 6; i++)
    {
        char *s = fmpq_get_str(NULL, 10, param_value(p, i));
        fprintf(fp, "%s\"%s\": \"%s\"", i ? ", " : "", param_names[i], s);
        flint_free(s);
    }
    fprintf(fp, "},\n  \"equilibria\": [");
    for (slong i = 0; i < res->n; i++)
    {
        const poly_equilibrium_struct *e = res->eq + i;
        char *x = foilx_arb_mid_str(e->x, digits), *y = foilx_arb_mid_str(e->y, digits);
        char *xr = foilx_arb_rad_str(e->x, digits), *yr = foilx_arb_rad_str(e->y, digits);
        char *U = foilx_arb_mid_str(e->U, digits), *Ur = foilx_arb_rad_str(e->U, digits);
        fprintf(fp, "%s\n    {\"x\": \"%s\", \"y\": \"%s\", \"x_radius\": \"%s\", \"y_radius\": \"%s\", "
                    "\"U\": \"%s\", \"U_radius\": \"%s\", \"on_axis\": %s,\n     \"potential_type\": \"%s\", "
                    "\"phase_type\": \"%s\",\n     \"hessian_eigenvalues\": [",
                i ? "," : "", x, y, xr, yr, U, Ur, e->on_axis ? "true" : "false",
                poly_potential_type_name(e->potential_type), poly_phase_type_name(e->phase_type));
        for (int k = 0; k < 2; k++)
        {
            char *h = foilx_arb_mid_str(e->h[k], digits);
            fprintf(fp, "%s\"%s\"", k ? ", " : "", h);
            flint_free(h);
        }
        fprintf(fp, "],\n     \"eigenvalues\": [");
        for (int k = 0; k < 4; k++)
        {
            acb_t l;
            char *re, *im;
            acb_init(l);
            acb_set(l, e->lambda[k / 2]);
            if (k % 2)
                acb_neg(l, l);
            lambda_strings(&re, &im, l, digits);
            fprintf(fp, "%s{\"re\": \"%s\", \"im\": \"%s\"}", k ? ", " : "", re, im);
            flint_free(re); flint_free(im);
            acb_clear(l);
        }
        fprintf(fp, "]}");
        flint_free(x); flint_free(y); flint_free(xr); flint_free(yr); flint_free(U); flint_free(Ur);
    }
    fprintf(fp, "%s]", res->n ? "\n  " : "");
    if (all)
    {
        fprintf(fp, ",\n  \"excluded\": [");
        for (slong i = 0; i < res->nexcluded; i++)
        {
            char *x = foilx_arb_mid_str(res->excluded[i].x, digits);
            char *y = foilx_arb_mid_str(res->excluded[i].y, digits);
            fprintf(fp, "%s\n    {\"x\": \"%s\", \"y\": \"%s\", \"reason\": ", i ? "," : "", x, y);
            foilx_json_string(fp, res->excluded[i].reason);
            fputc('}', fp);
            flint_free(x); flint_free(y);
        }
        fprintf(fp, "%s]", res->nexcluded ? "\n  " : "");
    }
    fprintf(fp, "\n}\n");
}

static void write_csv(FILE *fp, const poly_equilibria_t res, slong digits, int all)
{
    fprintf(fp, "kind,x,y,x_radius,y_radius,U,potential_type,phase_type,h1,h2,"
                "lambda1_re,lambda1_im,lambda2_re,lambda2_im,status,reason\n");
    const char *status = res->status == POLY_CERTIFIED ? "certified" : "undecided";
    for (slong i = 0; i < res->n; i++)
    {
        const poly_equilibrium_struct *e = res->eq + i;
        char *v[13];
        v[0] = foilx_arb_mid_str(e->x, digits); v[1] = foilx_arb_mid_str(e->y, digits);
        v[2] = foilx_arb_rad_str(e->x, digits); v[3] = foilx_arb_rad_str(e->y, digits);
        v[4] = foilx_arb_mid_str(e->U, digits);
        v[5] = foilx_arb_mid_str(e->h[0], digits); v[6] = foilx_arb_mid_str(e->h[1], digits);
        lambda_strings(&v[7], &v[8], e->lambda[0], digits);
        lambda_strings(&v[9], &v[10], e->lambda[1], digits);
        fprintf(fp, "equilibrium,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,\n", v[0], v[1], v[2], v[3], v[4],
                poly_potential_type_name(e->potential_type), poly_phase_type_name(e->phase_type),
                v[5], v[6], v[7], v[8], v[9], v[10], status);
        for (int k = 0; k < 11; k++)
            flint_free(v[k]);
    }
    if (all)
        for (slong i = 0; i < res->nexcluded; i++)
        {
            char *x = foilx_arb_mid_str(res->excluded[i].x, digits);
            char *y = foilx_arb_mid_str(res->excluded[i].y, digits);
            fprintf(fp, "excluded,%s,%s,,,,,,,,,,,,%s,\"%s\"\n", x, y, status, res->excluded[i].reason);
            flint_free(x); flint_free(y);
        }
}

/* Midpoint in LaTeX: mantissa and \times 10^{e}. */
static void latex_num(FILE *fp, const arb_t v, slong digits)
{
    char *s = foilx_arb_mid_str(v, digits), *e = strchr(s, 'e');
    if (e != NULL)
    {
        *e = '\0';
        fprintf(fp, "%s \\times 10^{%d}", s, atoi(e + 1));
    }
    else
        fputs(s, fp);
    flint_free(s);
}

static void latex_lambda(FILE *fp, const acb_t l, slong digits)
{
    if (arb_is_zero(acb_imagref(l)))
        latex_num(fp, acb_realref(l), digits);
    else if (arb_is_zero(acb_realref(l)))
    {
        latex_num(fp, acb_imagref(l), digits);
        fputs("\\,i", fp);
    }
    else
    {
        latex_num(fp, acb_realref(l), digits);
        fputs(" + ", fp);
        latex_num(fp, acb_imagref(l), digits);
        fputs("\\,i", fp);
    }
}

static void write_latex(FILE *fp, const foilx_params_t p, const poly_equilibria_t res, slong digits)
{
    fprintf(fp, "%% foilx equilibria, ");
    write_params_line(fp, p, "");
    fprintf(fp, "%% status: %s%s%s\n", res->status == POLY_CERTIFIED ? "certified" : "undecided: ",
            res->status == POLY_CERTIFIED ? "" : res->reason, "");
    fprintf(fp, "\\begin{tabular}{rrrll}\n\\hline\n"
                "$x_c$ & $y_c$ & $U$ & type of $U$ & flow, $\\pm\\lambda_1, \\pm\\lambda_2$ \\\\\n\\hline\n");
    for (slong i = 0; i < res->n; i++)
    {
        const poly_equilibrium_struct *e = res->eq + i;
        fputc('$', fp); latex_num(fp, e->x, digits); fputs("$ & $", fp);
        latex_num(fp, e->y, digits); fputs("$ & $", fp);
        latex_num(fp, e->U, digits);
        fprintf(fp, "$ & %s & %s, $\\pm ", poly_potential_type_name(e->potential_type),
                poly_phase_type_name(e->phase_type));
        latex_lambda(fp, e->lambda[0], digits);
        fputs("$, $\\pm ", fp);
        latex_lambda(fp, e->lambda[1], digits);
        fputs("$ \\\\\n", fp);
    }
    fprintf(fp, "\\hline\n\\end{tabular}\n");
}

static int solve_and_write(FILE *fp, const foilx_params_t p, eq_format fmt, slong digits, int all,
                           int *status)
{
    poly_equilibria_t res;
    poly_equilibria_opts_t o;
    poly_equilibria_opts_init(o);
    o->digits = digits;
    poly_equilibria_init(res);
    *status = poly_equilibria_solve(res, p, o);
    switch (fmt)
    {
        case FMT_TEXT: write_text(fp, p, res, digits, all); break;
        case FMT_JSON: write_json(fp, p, res, digits, all); break;
        case FMT_CSV: write_csv(fp, res, digits, all); break;
        case FMT_LATEX: write_latex(fp, p, res, digits); break;
    }
    slong n = res->n;
    poly_equilibria_clear(res);
    return (int) n;
}

int cmd_equilibria(int argc, char **argv)
{
    cli_t c;
    foilx_params_t p;
    long digits;
    const char *fmts;
    int st = cli_parse(c, "equilibria", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    foilx_params_init(p);
    if (cli_params(p, c) && cli_long(&digits, c, "digits", 15, 1, 300)
        && cli_choice(&fmts, c, "format", "text", "text|json|csv|latex"))
    {
        eq_format fmt = !strcmp(fmts, "json") ? FMT_JSON : !strcmp(fmts, "csv") ? FMT_CSV
                      : !strcmp(fmts, "latex") ? FMT_LATEX : FMT_TEXT;
        const char *out = cli_str(c, "out", NULL), *what = "--out";
        foilx_outfile_t o;
        FILE *fp;
        if (!cli_outputs(c, 1, &out, &what))
            status = 2;
        else if ((fp = foilx_outfile_open(o, out)) == NULL)
            status = cli_error(c, "--out '%s': cannot be written (%s)", cli_show(out), strerror(errno));
        else
        {
            int solved;
            given = c;
            solve_and_write(fp, p, fmt, digits, cli_has(c, "all"), &solved);
            given = NULL;
            if (foilx_outfile_commit(o) != 0)
                status = cli_write_error(c, out);
            else
                status = solved == POLY_CERTIFIED ? 0 : 1;
        }
    }
    foilx_params_clear(p);
    return status;
}

/* The paper's cases: (2.1); q1 = q2 at a = 2 and a = sqrt(2) + 0.01 ~ 1.4242;
   q1 = -q2 at a = 2. */
int reproduce_equilibria(reproduce_t r)
{
    static const struct { const char *name, *a, *q1, *q2, *what; } cases[] = {
        { "eq_2.1", "2", "5", "1", "parameters (2.1): a = 2, q1 = 5, q2 = 1, R = rho = m = 1" },
        { "eq_equal_a2", "2", "1", "1", "q1 = q2 = 1 at a = 2 (Fig. 9a, section 2.1)" },
        { "eq_equal_a1.4242", "1.4242", "1", "1",
          "q1 = q2 = 1 at a = 1.4242, the rational standing for sqrt(2) + 0.01 (Fig. 9b, 9c)" },
        { "eq_opposite_a2", "2", "1", "-1", "q1 = -q2 = 1 at a = 2 (Fig. 12, section 2.2)" },
    };
    static const struct { const char *ext; eq_format fmt; } formats[] = {
        { "txt", FMT_TEXT }, { "csv", FMT_CSV }, { "json", FMT_JSON }, { "tex", FMT_LATEX } };
    int failed = 0;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
    {
        foilx_params_t p;
        foilx_params_init(p);
        foilx_params_set_str(p, "a", cases[i].a);
        foilx_params_set_str(p, "q1", cases[i].q1);
        foilx_params_set_str(p, "q2", cases[i].q2);
        reproduce_add_text(r, "**%s**:", cases[i].what);
        for (size_t k = 0; k < 4; k++)
        {
            char name[128], path[4096], desc[256];
            int solved, n;
            foilx_outfile_t o;
            snprintf(name, sizeof name, "%s.%s", cases[i].name, formats[k].ext);
            reproduce_path(path, sizeof path, r, name);
            FILE *fp = foilx_outfile_open(o, path);
            if (fp == NULL)
            {
                failed = 1;
                continue;
            }
            n = solve_and_write(fp, p, formats[k].fmt, 15, 1, &solved);
            if (foilx_outfile_commit(o) != 0)
            {
                failed = 1;
                continue;
            }
            snprintf(desc, sizeof desc, "%d equilibria, %s", n,
                     solved == POLY_CERTIFIED ? "certified complete" : "UNDECIDED");
            reproduce_add_file(r, name, desc);
            if (solved != POLY_CERTIFIED)
                failed = 1;
        }
        foilx_params_clear(p);
    }
    return failed;
}
