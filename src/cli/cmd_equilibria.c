/* foilx equilibria: the certified table of equilibria, in text, JSON, CSV or
   LaTeX; also the "equilibria" part of foilx reproduce. A client of the
   public API (notes/api.md): one set through foilx_equilibria_solve,
   --batch through a foilx_solver_t per thread (or per item under mpirun). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <foilx/foilx.h>
#include "cli_client.h"
#include "commands.h"
#include "cmd_reproduce.h"
#include "par_run.h"

static const char usage_text[] =
    "Usage: foilx equilibria [--a A --q1 Q --q2 Q --R R --rho RHO --m M] [--digits N]\n"
    "                        [--format text|json|csv|latex] [--all] [--out FILE]\n"
    "       foilx equilibria --batch FILE|- [--R R --rho RHO --m M] [--digits N] [--all] [--out FILE]\n\n"
    "Finds every equilibrium of the foil (critical point of U) strictly outside both contact\n"
    "discs, proves the list complete, encloses each point in a certified box and classifies\n"
    "it: the critical point of U (maximum, minimum, saddle) and the equilibrium of the 4-D\n"
    "Hamiltonian flow (saddle-saddle, saddle-center, center-center), with the eigenvalues\n"
    "+-sqrt(-h/mu) (h: eigenvalues of Hess U). Status 'undecided' (exit 1) says what could\n"
    "not be decided within the precision budget. Defaults: the paper's (2.1).\n\n"
    "--batch reads one parameter set per line, CSV 'a,q1,q2[,R[,rho[,m]]]' or a JSON object\n"
    "{\"a\": \"2\", \"q1\": 5, ...}, and writes one JSON line per set in input order (the object of\n"
    "--format json plus \"line\": its input line), solving the sets in parallel (OpenMP; across\n"
    "the ranks under mpirun, with the same output). Missing\n"
    "values take the parameter options or the defaults. Every line is checked before any is\n"
    "solved: a bad line is exit 2 and no output; any undecided set is exit 1.";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "digits", "N", "significant digits of each box (default 15)" },
    { "format", "FMT", "text, json, csv or latex (default text)" },
    { "all", NULL, "also list the excluded roots of the cleared system and why" },
    { "out", "FILE", "write to FILE instead of standard output" },
    { "batch", "FILE", "solve every parameter set of FILE (- for standard input), one per line; JSON lines out" },
    { NULL, NULL, NULL }
};

typedef enum { FMT_TEXT, FMT_JSON, FMT_CSV, FMT_LATEX } eq_format;

static const char *param_names[6] = { "a", "q1", "q2", "R", "rho", "m" };

/* The printed midpoint of x, and with rad its radius (foilx_ball_get_strs:
   malloc'ed). Out of memory aborts, as FLINT's own allocations do. */
static char *ball_strs(char **rad, const arb_t x, slong digits)
{
    char *m = NULL;
    if (foilx_ball_get_strs(&m, rad, x, digits) == FOILX_ENOMEM)
        flint_abort();
    return m;
}

static char *mid_str(const arb_t x, slong digits)
{
    return ball_strs(NULL, x, digits);
}

/* Eigenvalue lambda (and -lambda) as "re", "im" midpoint strings. */
static void lambda_strings(char **re, char **im, const acb_t l, slong digits)
{
    *re = mid_str(acb_realref(l), digits);
    *im = mid_str(acb_imagref(l), digits);
}

/* the midpoint string of -v from that of v (malloc'ed): "0" stays */
static char *negated_str(const char *s)
{
    size_t n = strlen(s);
    char *r = malloc(n + 2);
    if (r == NULL)
        flint_abort();
    if (s[0] == '-')
        memcpy(r, s + 1, n);
    else if (strcmp(s, "0") == 0)
        memcpy(r, s, n + 1);
    else
    {
        r[0] = '-';
        memcpy(r + 1, s, n + 1);
    }
    return r;
}

/* The exact value of parameter i, "n" or "n/d" (malloc'ed). */
static char *param_exact(const foilx_params *p, int i)
{
    char *s = foilx_params_get_string(p, param_names[i]);
    if (s == NULL)
        flint_abort();
    return s;
}

/* texts: the six parameters as given (uncut), in every writer. */
static void write_params_line(FILE *fp, const foilx_params *p, const char *const *texts, const char *prefix)
{
    fprintf(fp, "%sparameters (read as exact rationals):", prefix);
    for (int i = 0; i < 6; i++)
    {
        char *s = param_exact(p, i);
        fprintf(fp, " %s=%s", param_names[i], texts[i]);
        if (strcmp(s, texts[i]))
            fprintf(fp, " (=%s)", s);
        free(s);
    }
    fputc('\n', fp);
}

static void write_text(FILE *fp, const foilx_params *p, const char *const *texts, const foilx_equilibria_t res,
                       slong digits, int all)
{
    write_params_line(fp, p, texts, "# ");
    if (res->status == FOILX_OK)
        fprintf(fp, "# status: certified (the list is provably complete; each box contains exactly one equilibrium)\n");
    else if (res->count_certified)
        fprintf(fp, "# status: undecided (%s); the list and its boxes ARE proven complete, a type is not\n", res->reason);
    else
        fprintf(fp, "# status: undecided (%s); the list below is NOT proven complete\n", res->reason);
    fprintf(fp, "# count: %ld\n", (long) res->n);
    for (slong i = 0; i < res->n; i++)
    {
        const foilx_equilibrium_struct *e = res->eq + i;
        char *xr, *yr, *x = ball_strs(&xr, e->x, digits), *y = ball_strs(&yr, e->y, digits);
        char *U = mid_str(e->U, digits);
        fprintf(fp, "\nequilibrium %ld%s\n", (long) i + 1, e->on_axis ? " (on the axis y = 0)" : "");
        fprintf(fp, "  x = %s +/- %s\n  y = %s +/- %s\n  U = %s\n", x, xr, y, yr, U);
        fprintf(fp, "  potential: %s; flow: %s\n", foilx_potential_type_name(e->potential_type),
                foilx_phase_type_name(e->phase_type));
        for (int k = 0; k < 2; k++)
        {
            char *h = mid_str(e->h[k], digits), *re, *im;
            lambda_strings(&re, &im, e->lambda[k], digits);
            if (!strcmp(im, "0"))
                fprintf(fp, "  h%d = %s  ->  lambda = +-%s (real: a saddle direction)\n", k + 1, h, re);
            else if (!strcmp(re, "0"))
                fprintf(fp, "  h%d = %s  ->  lambda = +-%s i (imaginary: a centre direction)\n", k + 1, h, im);
            else
                fprintf(fp, "  h%d = %s  ->  lambda = +-(%s + %s i)\n", k + 1, h, re, im);
            free(h); free(re); free(im);
        }
        free(x); free(y); free(xr); free(yr); free(U);
    }
    if (all)
    {
        fprintf(fp, "\n# excluded roots of the cleared system: %ld\n", (long) res->nexcluded);
        for (slong i = 0; i < res->nexcluded; i++)
        {
            char *x = mid_str(res->excluded[i].x, digits);
            char *y = mid_str(res->excluded[i].y, digits);
            fprintf(fp, "  (%s, %s): %s\n", x, y, foilx_excluded_reason_text(res->excluded[i].reason));
            free(x); free(y);
        }
    }
}

static void write_json(FILE *fp, const foilx_params *p, const char *const *texts, const foilx_equilibria_t res,
                       slong digits, int all)
{
    fprintf(fp, "{\n  \"status\": \"%s\",\n  \"reason\": ", res->status == FOILX_OK ? "certified" : "undecided");
    cli_json_string(fp, res->status == FOILX_OK ? "" : res->reason);
    fprintf(fp, ",\n  \"count\": %ld,\n  \"count_certified\": %s,\n  \"digits\": %ld,\n  \"parameters\": {",
            (long) res->n, (res->status == FOILX_OK || res->count_certified) ? "true" : "false", (long) digits);
    for (int i = 0; i < 6; i++)
    {
        fprintf(fp, "%s\"%s\": ", i ? ", " : "", param_names[i]);
        cli_json_string(fp, texts[i]);
    }
    fprintf(fp, "},\n  \"parameters_exact\": {");
    for (int i = 0; i < 6; i++)
    {
        char *s = param_exact(p, i);
        fprintf(fp, "%s\"%s\": \"%s\"", i ? ", " : "", param_names[i], s);
        free(s);
    }
    fprintf(fp, "},\n  \"equilibria\": [");
    for (slong i = 0; i < res->n; i++)
    {
        const foilx_equilibrium_struct *e = res->eq + i;
        char *x, *y, *xr, *yr, *U, *Ur;   /* each midpoint converted once (arb_get_str is the cost) */
        x = ball_strs(&xr, e->x, digits);
        y = ball_strs(&yr, e->y, digits);
        U = ball_strs(&Ur, e->U, digits);
        fprintf(fp, "%s\n    {\"x\": \"%s\", \"y\": \"%s\", \"x_radius\": \"%s\", \"y_radius\": \"%s\", "
                    "\"U\": \"%s\", \"U_radius\": \"%s\", \"on_axis\": %s,\n     \"potential_type\": \"%s\", "
                    "\"phase_type\": \"%s\",\n     \"hessian_eigenvalues\": [",
                i ? "," : "", x, y, xr, yr, U, Ur, e->on_axis ? "true" : "false",
                foilx_potential_type_name(e->potential_type), foilx_phase_type_name(e->phase_type));
        for (int k = 0; k < 2; k++)
        {
            char *h = mid_str(e->h[k], digits);
            fprintf(fp, "%s\"%s\"", k ? ", " : "", h);
            free(h);
        }
        fprintf(fp, "],\n     \"eigenvalues\": [");
        for (int k = 0; k < 2; k++)
        {
            /* +lambda and -lambda: arb_get_str prints |mid| with its sign in
               front, so the strings of -lambda are those of lambda negated */
            char *re, *im, *nre, *nim;
            lambda_strings(&re, &im, e->lambda[k], digits);
            nre = negated_str(re);
            nim = negated_str(im);
            fprintf(fp, "%s{\"re\": \"%s\", \"im\": \"%s\"}, {\"re\": \"%s\", \"im\": \"%s\"}",
                    k ? ", " : "", re, im, nre, nim);
            free(re); free(im); free(nre); free(nim);
        }
        fprintf(fp, "]}");
        free(x); free(y); free(xr); free(yr); free(U); free(Ur);
    }
    fprintf(fp, "%s]", res->n ? "\n  " : "");
    if (all)
    {
        fprintf(fp, ",\n  \"excluded\": [");
        for (slong i = 0; i < res->nexcluded; i++)
        {
            char *x = mid_str(res->excluded[i].x, digits);
            char *y = mid_str(res->excluded[i].y, digits);
            fprintf(fp, "%s\n    {\"x\": \"%s\", \"y\": \"%s\", \"reason\": ", i ? "," : "", x, y);
            cli_json_string(fp, foilx_excluded_reason_text(res->excluded[i].reason));
            fputc('}', fp);
            free(x); free(y);
        }
        fprintf(fp, "%s]", res->nexcluded ? "\n  " : "");
    }
    fprintf(fp, "\n}\n");
}

static void write_csv(FILE *fp, const foilx_equilibria_t res, slong digits, int all)
{
    fprintf(fp, "kind,x,y,x_radius,y_radius,U,potential_type,phase_type,h1,h2,"
                "lambda1_re,lambda1_im,lambda2_re,lambda2_im,status,reason\n");
    const char *status = res->status == FOILX_OK ? "certified" : "undecided";
    for (slong i = 0; i < res->n; i++)
    {
        const foilx_equilibrium_struct *e = res->eq + i;
        char *v[13];
        v[0] = ball_strs(&v[2], e->x, digits); v[1] = ball_strs(&v[3], e->y, digits);
        v[4] = mid_str(e->U, digits);
        v[5] = mid_str(e->h[0], digits); v[6] = mid_str(e->h[1], digits);
        lambda_strings(&v[7], &v[8], e->lambda[0], digits);
        lambda_strings(&v[9], &v[10], e->lambda[1], digits);
        fprintf(fp, "equilibrium,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,\n", v[0], v[1], v[2], v[3], v[4],
                foilx_potential_type_name(e->potential_type), foilx_phase_type_name(e->phase_type),
                v[5], v[6], v[7], v[8], v[9], v[10], status);
        for (int k = 0; k < 11; k++)
            free(v[k]);
    }
    if (all)
        for (slong i = 0; i < res->nexcluded; i++)
        {
            char *x = mid_str(res->excluded[i].x, digits);
            char *y = mid_str(res->excluded[i].y, digits);
            fprintf(fp, "excluded,%s,%s,,,,,,,,,,,,%s,\"%s\"\n", x, y, status, foilx_excluded_reason_text(res->excluded[i].reason));
            free(x); free(y);
        }
}

/* Midpoint in LaTeX: mantissa and \times 10^{e}. */
static void latex_num(FILE *fp, const arb_t v, slong digits)
{
    char *s = mid_str(v, digits);
    size_t e = strcspn(s, "e");   /* an index, not a pointer: GCC took one for a dangling one */
    if (s[e] != '\0')
    {
        s[e] = '\0';
        fprintf(fp, "%s \\times 10^{%d}", s, atoi(s + e + 1));
    }
    else
        fputs(s, fp);
    free(s);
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

static void write_latex(FILE *fp, const foilx_params *p, const char *const *texts, const foilx_equilibria_t res,
                        slong digits)
{
    fprintf(fp, "%% foilx equilibria, ");
    write_params_line(fp, p, texts, "");
    fprintf(fp, "%% status: %s%s%s\n", res->status == FOILX_OK ? "certified" : "undecided: ",
            res->status == FOILX_OK ? "" : res->reason, "");
    fprintf(fp, "\\begin{tabular}{rrrll}\n\\hline\n"
                "$x_c$ & $y_c$ & $U$ & type of $U$ & flow, $\\pm\\lambda_1, \\pm\\lambda_2$ \\\\\n\\hline\n");
    for (slong i = 0; i < res->n; i++)
    {
        const foilx_equilibrium_struct *e = res->eq + i;
        fputc('$', fp); latex_num(fp, e->x, digits); fputs("$ & $", fp);
        latex_num(fp, e->y, digits); fputs("$ & $", fp);
        latex_num(fp, e->U, digits);
        fprintf(fp, "$ & %s & %s, $\\pm ", foilx_potential_type_name(e->potential_type),
                foilx_phase_type_name(e->phase_type));
        latex_lambda(fp, e->lambda[0], digits);
        fputs("$, $\\pm ", fp);
        latex_lambda(fp, e->lambda[1], digits);
        fputs("$ \\\\\n", fp);
    }
    fprintf(fp, "\\hline\n\\end{tabular}\n");
}

static int solve_and_write(FILE *fp, const foilx_params *p, const char *const *texts, eq_format fmt,
                           slong digits, int all, int *status)
{
    foilx_equilibria_t res;
    foilx_solver_opts_t o;
    foilx_solver_opts_init(o);
    o->digits = digits;
    foilx_equilibria_init(res);
    *status = foilx_equilibria_solve(res, p, o);
    switch (fmt)
    {
        case FMT_TEXT: write_text(fp, p, texts, res, digits, all); break;
        case FMT_JSON: write_json(fp, p, texts, res, digits, all); break;
        case FMT_CSV: write_csv(fp, res, digits, all); break;
        case FMT_LATEX: write_latex(fp, p, texts, res, digits); break;
    }
    slong n = res->n;
    foilx_equilibria_clear(res);
    return (int) n;
}

/* --batch: one parameter set per line in, one JSON line per set out. */

#define BATCH_MAX_SETS 1000000L
#define BATCH_MAX_LINE 65536           /* bytes of one line, its newline not counted */
#define BATCH_MAX_INPUT (256L << 20)   /* bytes of the whole input */
#define BATCH_CHUNK 4096               /* sets solved (and held in memory) between writes */
#define BATCH_MAX_VALUE 4000           /* foilx_rational_parse's limit (params.c) */

typedef struct
{
    long line;              /* its line number in the input, from 1 */
    char *buf;              /* the values given on the line (text points into it), malloc'ed */
    const char *text[6];    /* a, q1, q2, R, rho, m as given, or the defaults */
}
batch_set;

/* A value on a line: where it starts and its length; start NULL when absent. */
typedef struct
{
    const char *start;
    size_t len;
}
batch_span;

static const char batch_csv_form[] = "a,q1,q2[,R[,rho[,m]]]";

static int param_index(const char *s, size_t n)
{
    for (int i = 0; i < 6; i++)
        if (strlen(param_names[i]) == n && !strncmp(s, param_names[i], n))
            return i;
    return -1;
}

/* s[0..n) as a string for a message (a static buffer of cli_show's). */
static const char *show_span(const char *s, size_t n)
{
    static char tmp[128];
    char *t;
    const char *r;
    if (n < sizeof tmp)
    {
        memcpy(tmp, s, n);
        tmp[n] = '\0';
        return cli_show(tmp);
    }
    if ((t = malloc(n + 1)) == NULL)
        return "(a long value)";
    memcpy(t, s, n);
    t[n] = '\0';
    r = cli_show(t);
    free(t);
    return r;
}

static int is_blank(char ch)
{
    return ch == ' ' || ch == '\t';
}

/* A CSV line: 1 and the values in v, 2 for a header line, 0 after an error. */
static int batch_csv(batch_span *v, const char *s, const cli_t c, long line)
{
    batch_span f[6];
    int n = 0;
    for (const char *p = s;;)
    {
        const char *end = strchr(p, ','), *b = p, *e;
        if (end == NULL)
            end = p + strlen(p);
        if (n == 6)
        {
            cli_error(c, "line %ld: more than 6 fields; a CSV line is %s", line, batch_csv_form);
            return 0;
        }
        e = end;
        while (b < e && is_blank(*b))
            b++;
        while (e > b && is_blank(e[-1]))
            e--;
        f[n].start = b;
        f[n++].len = (size_t) (e - b);
        if (*end == '\0')
            break;
        p = end + 1;
    }
    if (f[0].len == 1 && f[0].start[0] == 'a')
    {
        for (int i = 0; i < n; i++)
            if (param_index(f[i].start, f[i].len) != i)
            {
                cli_error(c, "line %ld: a header is %s in this order; field %d is '%s', not %s", line,
                          batch_csv_form, i + 1, show_span(f[i].start, f[i].len), param_names[i]);
                return 0;
            }
        if (n < 3)
        {
            cli_error(c, "line %ld: a header is %s", line, batch_csv_form);
            return 0;
        }
        return 2;
    }
    if (n < 3)
    {
        cli_error(c, "line %ld: %d field%s; a CSV line is %s", line, n, n == 1 ? "" : "s", batch_csv_form);
        return 0;
    }
    for (int i = 0; i < n; i++)
    {
        if (f[i].len == 0)
        {
            cli_error(c, "line %ld: field %d (%s) is empty", line, i + 1, param_names[i]);
            return 0;
        }
        v[i] = f[i];
    }
    return 1;
}

static const char *skip_ws(const char *p)
{
    while (is_blank(*p))
        p++;
    return p;
}

/* A JSON string at p (after its opening quote) without escapes: its end
   (the closing quote), or NULL with *why set. */
static const char *json_plain_string(const char *p, const char **why)
{
    for (; *p != '"'; p++)
    {
        if (*p == '\0')
        {
            *why = "a closing quote";
            return NULL;
        }
        if (*p == '\\')
        {
            *why = "no backslash escape (keys and values are plain text)";
            return NULL;
        }
        if ((unsigned char) *p < 0x20)
        {
            *why = "no control character in a string";
            return NULL;
        }
    }
    return p;
}

/* The end of the JSON number at p, or NULL if there is none. */
static const char *json_number(const char *p)
{
    if (*p == '-')
        p++;
    if (*p == '0')
        p++;
    else if (*p >= '1' && *p <= '9')
        while (*p >= '0' && *p <= '9')
            p++;
    else
        return NULL;
    if (*p == '.')
    {
        if (!(p[1] >= '0' && p[1] <= '9'))
            return NULL;
        for (p++; *p >= '0' && *p <= '9'; p++)
            ;
    }
    if (*p == 'e' || *p == 'E')
    {
        p++;
        if (*p == '+' || *p == '-')
            p++;
        if (!(*p >= '0' && *p <= '9'))
            return NULL;
        while (*p >= '0' && *p <= '9')
            p++;
    }
    return p;
}

/* A JSON line: a flat object of the keys a, q1, q2, R, rho, m, each a
   string or a number. 1 and the values in v, or 0 after an error. */
static int batch_json(batch_span *v, const char *s, const cli_t c, long line)
{
    const char *p = skip_ws(s) + 1, *why = NULL;   /* after the '{' */
    p = skip_ws(p);
    if (*p == '}')
        p++;
    else
        for (;;)
        {
            const char *key, *end;
            int k;
            if (*p != '"')
            {
                why = "a key in quotes";
                break;
            }
            key = p + 1;
            if ((end = json_plain_string(key, &why)) == NULL)
                break;
            if ((k = param_index(key, (size_t) (end - key))) < 0)
            {
                cli_error(c, "line %ld: unknown key '%s' (the keys are a, q1, q2, R, rho, m)", line,
                          show_span(key, (size_t) (end - key)));
                return 0;
            }
            if (v[k].start != NULL)
            {
                cli_error(c, "line %ld: key %s given twice", line, param_names[k]);
                return 0;
            }
            p = skip_ws(end + 1);
            if (*p != ':')
            {
                why = "':' after the key";
                break;
            }
            p = skip_ws(p + 1);
            if (*p == '"')
            {
                if ((end = json_plain_string(p + 1, &why)) == NULL)
                    break;
                v[k].start = p + 1;
                v[k].len = (size_t) (end - p - 1);
                p = end + 1;
            }
            else if ((end = json_number(p)) != NULL)
            {
                v[k].start = p;
                v[k].len = (size_t) (end - p);
                p = end;
            }
            else
            {
                const char *e = p;
                while (*e != '\0' && *e != ',' && *e != '}')
                    e++;
                cli_error(c, "line %ld: the value of %s is not a string or a JSON number: '%s'", line,
                          param_names[k], show_span(p, (size_t) (e - p)));
                return 0;
            }
            p = skip_ws(p);
            if (*p == ',')
            {
                p = skip_ws(p + 1);
                continue;
            }
            if (*p == '}')
            {
                p++;
                break;
            }
            why = "',' or '}' after a value";
            break;
        }
    if (why == NULL && *skip_ws(p) != '\0')
    {
        p = skip_ws(p);
        why = "nothing after the closing '}'";
    }
    if (why != NULL)
    {
        cli_error(c, "line %ld: not a flat JSON object of parameters: expected %s at column %ld", line, why,
                  (long) (p - s) + 1);
        return 0;
    }
    return 1;
}

/* Reads one line of at most BATCH_MAX_LINE bytes into buf (terminated, the
   newline and a trailing '\r' removed). 1 for a line, 0 at the end of the
   input, -1 too long, -2 a NUL byte, -3 a read error. */
static int batch_read_line(char *buf, size_t *len, FILE *fp, long *total)
{
    size_t n = 0;
    int ch, got = 0, nul = 0;
    while ((ch = getc(fp)) != EOF)
    {
        got = 1;
        (*total)++;
        if (ch == '\n')
            break;
        if (ch == '\0')
            nul = 1;
        if (n == BATCH_MAX_LINE)
        {
            /* too long: read to the end of the line for nothing */
            return -1;
        }
        buf[n++] = (char) ch;
    }
    if (ferror(fp))
        return -3;
    if (!got)
        return 0;
    if (n > 0 && buf[n - 1] == '\r')
        n--;
    buf[n] = '\0';
    *len = n;
    return nul ? -2 : 1;
}

static void batch_free(batch_set *sets, long n)
{
    for (long i = 0; i < n; i++)
        free(sets[i].buf);
    free(sets);
}

/* Reads and checks every line. Returns the sets (*n of them; NULL and *n = 0
   for none), or NULL with *n = -1 after a one-line error. */
static batch_set *batch_read(long *n, const cli_t c, const char *path, const char *const *defaults)
{
    int stdin_in = !strcmp(path, "-");
    FILE *fp = stdin_in ? stdin : fopen(path, "r");
    char *buf = malloc(BATCH_MAX_LINE + 1);
    foilx_params *p = foilx_params_new();   /* each line's values, checked */
    batch_set *sets = NULL;
    long nsets = 0, cap = 0, line = 0, total = 0;
    int ok = 0;
    *n = -1;
    if (fp == NULL || buf == NULL || p == NULL)
    {
        if (fp == NULL)
            cli_error(c, "--batch '%s': cannot be read (%s)", cli_show(path), strerror(errno));
        else
            cli_error(c, "out of memory");
        if (fp != NULL && !stdin_in)
            fclose(fp);
        free(buf);
        foilx_params_free(p);
        return NULL;
    }
    for (;;)
    {
        size_t len = 0;
        int r = batch_read_line(buf, &len, fp, &total), kind;
        batch_span v[6];
        const char *s;
        if (r == 0)
        {
            ok = 1;
            break;
        }
        line++;
        if (r == -3)
        {
            cli_error(c, "--batch '%s': read failed at line %ld (%s)", cli_show(path), line, strerror(errno));
            break;
        }
        if (r == -1)
        {
            cli_error(c, "line %ld is too long (a line has at most %d bytes)", line, BATCH_MAX_LINE);
            break;
        }
        if (r == -2)
        {
            cli_error(c, "line %ld holds a NUL byte", line);
            break;
        }
        if (total > BATCH_MAX_INPUT)
        {
            cli_error(c, "the input is larger than %ld MiB (at line %ld): split it", BATCH_MAX_INPUT >> 20, line);
            break;
        }
        s = skip_ws(buf);
        if (*s == '\0' || *s == '#')
            continue;
        for (int i = 0; i < 6; i++)
            v[i].start = NULL, v[i].len = 0;
        kind = *s == '{' ? batch_json(v, buf, c, line) : batch_csv(v, buf, c, line);
        if (kind == 0)
            break;
        if (kind == 2)
            continue;
        if (nsets == BATCH_MAX_SETS)
        {
            cli_error(c, "more than %ld parameter sets (line %ld): split the input", BATCH_MAX_SETS, line);
            break;
        }
        if (nsets == cap)
        {
            long ncap = cap ? 2 * cap : 256;
            batch_set *t = realloc(sets, (size_t) ncap * sizeof *sets);
            if (t == NULL)
            {
                cli_error(c, "out of memory at line %ld", line);
                break;
            }
            sets = t;
            cap = ncap;
        }
        /* the values given, each terminated, in one block */
        size_t need = 0, off = 0;
        for (int i = 0; i < 6; i++)
            if (v[i].start != NULL)
                need += v[i].len + 1;
        batch_set *b = sets + nsets;
        b->line = line;
        b->buf = malloc(need + 1);
        if (b->buf == NULL)
        {
            cli_error(c, "out of memory at line %ld", line);
            break;
        }
        nsets++;
        for (int i = 0; i < 6; i++)
        {
            if (v[i].start == NULL)
            {
                b->text[i] = defaults[i];
                continue;
            }
            memcpy(b->buf + off, v[i].start, v[i].len);
            b->buf[off + v[i].len] = '\0';
            b->text[i] = b->buf + off;
            off += v[i].len + 1;
        }
        /* each value an exact rational, the set in the domain */
        char msg[320];
        int good = 1;
        for (int i = 0; i < 6 && good; i++)
        {
            const char *t = b->text[i];
            if (strlen(t) > BATCH_MAX_VALUE)
            {
                cli_error(c, "line %ld: %s '%s' is too long (a number has at most %d characters)", line,
                          param_names[i], cli_show(t), BATCH_MAX_VALUE);
                good = 0;
            }
            else if (foilx_params_set_string(p, param_names[i], t) != FOILX_OK)
            {
                cli_error(c, "line %ld: %s '%s' is not a rational number (examples: 2, -1.5, 2.5e-3, 143/100)",
                          line, param_names[i], cli_show(t));
                good = 0;
            }
        }
        if (good && foilx_params_verify(msg, sizeof msg, p) != FOILX_OK)
        {
            /* "NAME = VALUE: why" or "NAME is too large: ...": show the value as given */
            int k = -1;
            for (int i = 0; i < 6; i++)
            {
                size_t l = strlen(param_names[i]);
                if (!strncmp(msg, param_names[i], l) && msg[l] == ' ')
                    k = i;
            }
            if (k >= 0)
                cli_error(c, "line %ld: %s '%s': %s", line, param_names[k], cli_show(b->text[k]), msg);
            else
                cli_error(c, "line %ld: q1 '%s', q2 '%s': %s", line, cli_show(b->text[1]), cli_show(b->text[2]),
                          msg);
            good = 0;
        }
        if (!good)
            break;
    }
    if (!stdin_in)
        fclose(fp);
    free(buf);
    foilx_params_free(p);
    if (!ok)
    {
        batch_free(sets, nsets);
        return NULL;
    }
    *n = nsets;
    return sets;
}

/* The multi-line JSON of write_json as one line, "line": N first: each
   newline and the indentation after it is dropped after '{' or '[' and
   before '}' or ']', and is one space elsewhere. Returns a malloc'ed line
   ending in '\n', or NULL. */
static char *batch_one_line(const char *json, long line)
{
    size_t n = strlen(json), k = 0;
    char *out = malloc(n + 40);
    const char *p = json;
    if (out == NULL)
        return NULL;
    while (*p == ' ' || *p == '\n')
        p++;
    if (*p != '{')
    {
        free(out);
        return NULL;
    }
    k = (size_t) sprintf(out, "{\"line\": %ld, ", line);
    for (p++; *p == ' ' || *p == '\n'; p++)
        ;
    for (; *p; p++)
    {
        if (*p != '\n')
        {
            out[k++] = *p;
            continue;
        }
        const char *q = p + 1;
        while (*q == ' ')
            q++;
        char prev = k ? out[k - 1] : '\0';
        if (!(prev == '{' || prev == '[' || *q == '}' || *q == ']' || *q == '\0' || *q == '\n'))
            out[k++] = ' ';
        p = q - 1;
    }
    out[k++] = '\n';
    out[k] = '\0';
    return out;
}

/* What one thread (or one item under mpirun) solves with: a public solver,
   its result and a parameter set, each reused from set to set. */
typedef struct
{
    foilx_solver_t s;
    foilx_equilibria_t res;
    foilx_params *p;
    int ready;
}
batch_worker;

static void batch_worker_init(batch_worker *w, slong digits)
{
    foilx_solver_opts_t o;
    foilx_solver_opts_init(o);
    o->digits = digits;
    w->ready = foilx_solver_init(w->s, o) == FOILX_OK;   /* cleared in any case */
    foilx_equilibria_init(w->res);
    w->p = foilx_params_new();
    w->ready = w->ready && w->p != NULL;
}

static void batch_worker_clear(batch_worker *w)
{
    foilx_solver_clear(w->s);
    foilx_equilibria_clear(w->res);
    foilx_params_free(w->p);
}

/* One set solved and written as its JSON line (malloc'ed), or NULL (out of
   memory). *status: foilx_solver_solve's. */
static char *batch_solve(batch_worker *w, const batch_set *b, slong digits, int all, int *status)
{
    char *json = NULL, *line = NULL;
    size_t len = 0;
    FILE *mem;
    *status = FOILX_ENOMEM;
    if (!w->ready)
        return NULL;
    /* the texts were checked when read (batch_read) */
    for (int i = 0; i < 6; i++)
        if (foilx_params_set_string(w->p, param_names[i], b->text[i]) != FOILX_OK)
            return NULL;
    *status = foilx_solver_solve(w->res, w->s, w->p);
    if ((mem = open_memstream(&json, &len)) != NULL)
    {
        write_json(mem, w->p, b->text, w->res, digits, all);
        if (fclose(mem) == 0 && json != NULL)
            line = batch_one_line(json, b->line);
    }
    free(json);
    return line;
}

/* mpirun (par_run.h): a set travels as "LINE DIGITS ALL" and its six
   texts, each ended by a newline (a value never holds one); its result is
   the status (one byte) and the JSON line. */
typedef struct
{
    const batch_set *sets;
    long digits, all, start;
    char **lines;
    int undecided;
}
batch_job;

static int batch_payload(void *ctx, long k, void **buf, size_t *len)
{
    const batch_job *J = ctx;
    const batch_set *b = J->sets + J->start + k;
    size_t n = 64;
    for (int i = 0; i < 6; i++)
        n += strlen(b->text[i]) + 1;
    char *p = malloc(n);
    if (p == NULL)
        return -1;
    size_t m = (size_t) snprintf(p, n, "%ld %ld %ld\n", b->line, J->digits, J->all);
    for (int i = 0; i < 6; i++)
        m += (size_t) snprintf(p + m, n - m, "%s\n", b->text[i]);
    *buf = p;
    *len = m;
    return 0;
}

static int batch_compute(void *ctx, const void *in, size_t inlen, void **out, size_t *outlen)
{
    (void) ctx;
    char *p = malloc(inlen + 1), *q, *t;
    batch_set b;
    long digits, all;
    if (p == NULL)
        return -1;
    memcpy(p, in, inlen);
    p[inlen] = '\0';
    int ok = sscanf(p, "%ld %ld %ld", &b.line, &digits, &all) == 3 && (q = strchr(p, '\n')) != NULL;
    for (int i = 0; i < 6 && ok; i++)
    {
        b.text[i] = ++q;
        ok = (t = strchr(q, '\n')) != NULL;
        if (ok)
            *t = '\0';
        q = t;
    }
    char *line = NULL;
    int st = 0;
    if (ok)
    {
        batch_worker w;
        batch_worker_init(&w, digits);
        line = batch_solve(&w, &b, digits, (int) all, &st);
        batch_worker_clear(&w);
    }
    free(p);
    if (line == NULL)
        return -1;
    size_t n = strlen(line);
    char *r = malloc(n + 1);
    if (r == NULL)
    {
        free(line);
        return -1;
    }
    r[0] = st == FOILX_OK ? 'c' : 'u';
    memcpy(r + 1, line, n);
    free(line);
    *out = r;
    *outlen = n + 1;
    return 0;
}

static int batch_store(void *ctx, long k, const void *res, size_t len, int remote, char *msg, size_t mlen)
{
    batch_job *S = ctx;
    (void) remote;
    if (len < 2 || (S->lines[k] = malloc(len)) == NULL)
    {
        snprintf(msg, mlen, "out of memory");
        return -1;
    }
    memcpy(S->lines[k], (const char *) res + 1, len - 1);
    S->lines[k][len - 1] = '\0';
    if (((const char *) res)[0] != 'c')
        S->undecided = 1;
    return 0;
}

static int run_batch_here(const cli_t c, const foilx_params *defaults_p, slong digits, int all);

/* Under mpirun (FOILX_MPI) the sets are shared among the ranks, rank 0
   reading and writing; the output is the same bytes. */
static int run_batch(const cli_t c, const foilx_params *defaults_p, slong digits, int all)
{
    par_mpi_start(NULL, NULL);
    int st;
    if (par_size() > 1 && par_rank() != 0)
        st = par_serve(batch_compute, NULL) == 0 ? 0 : 1;
    else
        st = run_batch_here(c, defaults_p, digits, all);
    par_mpi_end();
    return st;
}

static int run_batch_here(const cli_t c, const foilx_params *defaults_p, slong digits, int all)
{
    const char *in = cli_str(c, "batch", NULL), *out = cli_str(c, "out", NULL), *what = "--out";
    const char *defaults[6];
    batch_set *sets;
    long n;
    cli_out *o;
    FILE *fp;
    int undecided = 0, failed = 0;
    for (int i = 0; i < 6; i++)
        defaults[i] = cli_param_given(c, defaults_p, param_names[i]);
    if (!cli_outputs(c, 1, &out, &what))
        return 2;
    if ((sets = batch_read(&n, c, in, defaults)) == NULL && n < 0)
        return 2;
    if ((fp = cli_out_open(&o, out)) == NULL)
    {
        batch_free(sets, n);
        return cli_error(c, "--out '%s': cannot be written (%s)", cli_show(out), strerror(errno));
    }
    char **lines = calloc(BATCH_CHUNK, sizeof *lines);
    if (lines == NULL && n > 0)
        failed = 1;
    for (long start = 0; start < n && !failed; start += BATCH_CHUNK)
    {
        long m = FLINT_MIN((long) BATCH_CHUNK, n - start);
        if (par_size() > 1)
        {
            batch_job S = { sets, (long) digits, all, start, lines, 0 };
            par_job job = { batch_payload, batch_compute, batch_store, &S };
            char msg[256];
            if (par_map(m, &job, msg, sizeof msg) != 0)
                failed = 1;
            undecided |= S.undecided;
        }
        else
        {
#pragma omp parallel reduction(|:undecided, failed)
        {
            batch_worker w;
            batch_worker_init(&w, digits);
#pragma omp for schedule(dynamic)
            for (long i = 0; i < m; i++)
            {
                int st;
                lines[i] = batch_solve(&w, sets + start + i, digits, all, &st);
                if (lines[i] == NULL)
                    failed = 1;
                if (st != FOILX_OK)
                    undecided = 1;
            }
            batch_worker_clear(&w);
        }
        }
        for (long i = 0; i < m; i++)
        {
            if (lines[i] != NULL && !failed)
                fputs(lines[i], fp);
            free(lines[i]);
            lines[i] = NULL;
        }
    }
    free(lines);
    batch_free(sets, n);
#ifdef _OPENMP
    /* the worker threads' FLINT caches (the main thread's go in main); the
       master construct, not omp.h, which a client does not include */
#pragma omp parallel
    {
        int main_thread = 0;
#pragma omp master
        main_thread = 1;
        if (!main_thread)
            flint_cleanup();
    }
#endif
    if (failed)
    {
        cli_out_abort(o);
        cli_error(c, "out of memory while writing the results");
        return 1;
    }
    if (cli_out_commit(o) != 0)
        return cli_write_error(c, out);
    return undecided ? 1 : 0;
}

int cmd_equilibria(int argc, char **argv)
{
    cli_t c;
    foilx_params *p;
    long digits;
    const char *fmts;
    int st = cli_parse(c, "equilibria", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    if ((p = cli_params_new(c)) == NULL)
        return 2;
    if (cli_long(&digits, c, "digits", 15, 1, 300) && cli_choice(&fmts, c, "format", "text", "text|json|csv|latex"))
    {
        if (cli_has(c, "batch"))
        {
            if (cli_has(c, "format") && strcmp(fmts, "json"))
                status = cli_error(c, "--batch writes JSON lines: --format %s cannot be used with it",
                                   cli_show(fmts));
            else
                status = run_batch(c, p, digits, cli_has(c, "all"));
            foilx_params_free(p);
            return status;
        }
        eq_format fmt = !strcmp(fmts, "json") ? FMT_JSON : !strcmp(fmts, "csv") ? FMT_CSV
                      : !strcmp(fmts, "latex") ? FMT_LATEX : FMT_TEXT;
        const char *out = cli_str(c, "out", NULL), *what = "--out";
        cli_out *o;
        FILE *fp;
        if (!cli_outputs(c, 1, &out, &what))
            status = 2;
        else if ((fp = cli_out_open(&o, out)) == NULL)
            status = cli_error(c, "--out '%s': cannot be written (%s)", cli_show(out), strerror(errno));
        else
        {
            /* the parameters as given on the command line, uncut */
            const char *texts[6];
            int solved;
            for (int i = 0; i < 6; i++)
                texts[i] = cli_param_given(c, p, param_names[i]);
            solve_and_write(fp, p, texts, fmt, digits, cli_has(c, "all"), &solved);
            if (cli_out_commit(o) != 0)
                status = cli_write_error(c, out);
            else
                status = solved == FOILX_OK ? 0 : 1;
        }
    }
    foilx_params_free(p);
    return status;
}

/* The paper's cases: (2.1); q1 = q2 at a = 2 and a = sqrt(2) + 0.01 ~ 1.4242;
   q1 = -q2 at a = 2. R = rho = m = 1, the defaults. */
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
        const char *texts[6] = { cases[i].a, cases[i].q1, cases[i].q2, "1", "1", "1" };
        foilx_params *p = foilx_params_new();
        if (p == NULL)
            return 1;
        for (int k = 0; k < 6; k++)
            foilx_params_set_string(p, param_names[k], texts[k]);
        reproduce_add_text(r, "**%s**:", cases[i].what);
        for (size_t k = 0; k < 4; k++)
        {
            char name[128], path[4096], desc[256];
            int solved, n;
            cli_out *o;
            snprintf(name, sizeof name, "%s.%s", cases[i].name, formats[k].ext);
            reproduce_path(path, sizeof path, r, name);
            FILE *fp = cli_out_open(&o, path);
            if (fp == NULL)
            {
                failed = 1;
                continue;
            }
            n = solve_and_write(fp, p, texts, formats[k].fmt, 15, 1, &solved);
            if (cli_out_commit(o) != 0)
            {
                failed = 1;
                continue;
            }
            snprintf(desc, sizeof desc, "%d equilibria, %s", n,
                     solved == FOILX_OK ? "certified complete" : "UNDECIDED");
            reproduce_add_file(r, name, desc);
            if (solved != FOILX_OK)
                failed = 1;
        }
        foilx_params_free(p);
    }
    return failed;
}
