#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <arf.h>
#include "cli.h"

/* foilx_rational_parse refuses longer text (params.c). */
#define RATIONAL_MAX_LEN 4000
/* Values longer than this are shown shortened in messages. */
#define SHOW_MAX 40

static int find(const cli_t c, const char *name)
{
    for (int i = 0; i < c->nopts; i++)
        if (!strcmp(c->opts[i].name, name))
            return i;
    return -1;
}

void cli_print_help(const cli_t c, FILE *fp)
{
    fprintf(fp, "%s\n\nOptions:\n", c->usage);
    for (int i = 0; i < c->nopts; i++)
    {
        char left[64];
        snprintf(left, sizeof left, "--%s%s%s", c->opts[i].name,
                 c->opts[i].arg ? " " : "", c->opts[i].arg ? c->opts[i].arg : "");
        fprintf(fp, "  %-22s %s\n", left, c->opts[i].help);
    }
    fprintf(fp, "  %-22s %s\n", "--help", "show this help");
    fprintf(fp, "\nNumbers are read as exact rationals: 2, -1.5, 2.5e-3, 143/100.\n");
}

/* Length of the valid UTF-8 sequence at s (1 to 4), or 0 if there is none. */
static int utf8_len(const unsigned char *s)
{
    int n;
    if (s[0] < 0x80)
        return 1;
    if (s[0] >= 0xc2 && s[0] <= 0xdf)
        n = 2;
    else if (s[0] >= 0xe0 && s[0] <= 0xef)
        n = 3;
    else if (s[0] >= 0xf0 && s[0] <= 0xf4)
        n = 4;
    else
        return 0;
    for (int i = 1; i < n; i++)
        if ((s[i] & 0xc0) != 0x80)
            return 0;
    if (n == 3 && ((s[0] == 0xe0 && s[1] < 0xa0) || (s[0] == 0xed && s[1] >= 0xa0)))
        return 0;   /* overlong, surrogate */
    if (n == 4 && ((s[0] == 0xf0 && s[1] < 0x90) || (s[0] == 0xf4 && s[1] >= 0x90)))
        return 0;
    return n;
}

/* Appends s escaped (C style: \n \t \r \\ and \xHH for other control and
   non-UTF-8 bytes) to buf of size len (always terminated). */
static void escape_into(char *buf, size_t len, const char *s, size_t n, int backslash)
{
    size_t used = strlen(buf);
    const unsigned char *p = (const unsigned char *) s, *end = p + n;
    while (p < end && used + 5 < len)
    {
        int k = utf8_len(p);
        if (k > 1 && p + k <= end)
        {
            memcpy(buf + used, p, (size_t) k);
            used += (size_t) k;
            p += k;
            continue;
        }
        if (k == 1 && *p >= 0x20 && *p != 0x7f && (*p != '\\' || !backslash))
            buf[used++] = (char) *p;
        else if (*p == '\n')
            used += (size_t) sprintf(buf + used, "\\n");
        else if (*p == '\t')
            used += (size_t) sprintf(buf + used, "\\t");
        else if (*p == '\r')
            used += (size_t) sprintf(buf + used, "\\r");
        else if (*p == '\\')
            used += (size_t) sprintf(buf + used, "\\\\");
        else
            used += (size_t) sprintf(buf + used, "\\x%02X", *p);
        p++;
    }
    buf[used] = '\0';
}

const char *cli_show(const char *s)
{
    static char ring[8][4 * SHOW_MAX + 64];
    static int next;
    char *buf = ring[next];
    size_t n;
    next = (next + 1) % 8;
    buf[0] = '\0';
    if (s == NULL)
        return buf;
    n = strlen(s);
    if (n <= SHOW_MAX)
        escape_into(buf, sizeof ring[0], s, n, 1);
    else
    {
        size_t cut = SHOW_MAX;
        while (cut > 0 && ((unsigned char) s[cut] & 0xc0) == 0x80)
            cut--;   /* do not split a UTF-8 character */
        escape_into(buf, sizeof ring[0], s, cut, 1);
        snprintf(buf + strlen(buf), sizeof ring[0] - strlen(buf), "... (%zu characters)", n);
    }
    return buf;
}

int cli_error(const cli_t c, const char *fmt, ...)
{
    va_list ap;
    char *msg = NULL, *line;
    size_t n = 0;
    FILE *fp = open_memstream(&msg, &n);
    if (fp != NULL)
    {
        va_start(ap, fmt);
        vfprintf(fp, fmt, ap);
        va_end(ap);
        fclose(fp);
    }
    /* One line, whatever the values in it hold. */
    line = malloc(4 * n + 8);
    if (line != NULL && msg != NULL)
    {
        line[0] = '\0';
        escape_into(line, 4 * n + 8, msg, n, 0);   /* values already shown by cli_show */
        fprintf(stderr, "foilx %s: %s\n", c->cmd, line);
    }
    else
        fprintf(stderr, "foilx %s: error\n", c->cmd);
    free(line);
    free(msg);
    return FOILX_EXIT_USAGE;
}

/* A usage error: one line and the hint. */
static int usage_error(const cli_t c, const char *what, const char *arg)
{
    cli_error(c, "%s%s; try 'foilx %s --help'", what, arg, c->cmd);
    return FOILX_EXIT_USAGE;
}

int cli_parse(cli_t c, const char *cmd, const char *usage, const cli_opt *opts,
              int argc, char **argv)
{
    int n = 0;
    while (opts[n].name != NULL)
        n++;
    c->cmd = cmd;
    c->usage = usage;
    c->opts = opts;
    c->nopts = n < CLI_MAX_OPTS ? n : CLI_MAX_OPTS;
    for (int i = 0; i < CLI_MAX_OPTS; i++)
    {
        c->value[i] = NULL;
        c->given[i] = 0;
    }
    for (int i = 1; i < argc; i++)
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h"))
        {
            cli_print_help(c, stdout);
            return 1;
        }
    for (int i = 1; i < argc; i++)
    {
        const char *s = argv[i], *eq;
        char name[64], quoted[200];
        int k;
        if (strncmp(s, "--", 2) != 0)
        {
            snprintf(quoted, sizeof quoted, "'%s'", cli_show(s));
            return usage_error(c, "unexpected argument ", quoted);
        }
        s += 2;
        eq = strchr(s, '=');
        size_t len = eq ? (size_t) (eq - s) : strlen(s);
        k = -1;
        if (len < sizeof name)
        {
            memcpy(name, s, len);
            name[len] = '\0';
            k = find(c, name);
        }
        else
            snprintf(name, sizeof name, "%.40s", s);
        if (k < 0)
        {
            char shown[64];
            snprintf(shown, sizeof shown, "%.*s", (int) (len < 40 ? len : 40), s);
            snprintf(quoted, sizeof quoted, "'--%s%s'", cli_show(shown), len > 40 ? "..." : "");
            return usage_error(c, "unknown option ", quoted);
        }
        snprintf(quoted, sizeof quoted, "'--%s'", name);
        if (c->given[k])
            return usage_error(c, quoted, " given twice");
        c->given[k] = 1;
        if (c->opts[k].arg == NULL)
        {
            if (eq != NULL)
                return usage_error(c, quoted, " takes no value");
            continue;
        }
        if (eq != NULL)
            c->value[k] = eq + 1;
        else if (i + 1 < argc)
            c->value[k] = argv[++i];
        else
        {
            char what[256];
            snprintf(what, sizeof what, "option %s needs a value ", quoted);
            return usage_error(c, what, c->opts[k].arg);
        }
    }
    return 0;
}

int cli_has(const cli_t c, const char *name)
{
    int k = find(c, name);
    return k >= 0 && c->given[k];
}

const char *cli_str(const cli_t c, const char *name, const char *def)
{
    int k = find(c, name);
    return (k >= 0 && c->given[k] && c->value[k] != NULL) ? c->value[k] : def;
}

int cli_value_rational(fmpq_t res, const cli_t c, const char *name, const char *s)
{
    size_t n = s ? strlen(s) : 0;
    if (n > RATIONAL_MAX_LEN)
    {
        cli_error(c, "--%s '%s' is too long (a number has at most %d characters)", name,
                  cli_show(s), RATIONAL_MAX_LEN);
        return 0;
    }
    if (s == NULL || !foilx_rational_parse(res, s))
    {
        cli_error(c, "--%s '%s' is not a rational number (examples: 2, -1.5, 2.5e-3, 143/100)",
                  name, cli_show(s ? s : ""));
        return 0;
    }
    return 1;
}

int cli_q_double(double *res, const cli_t c, const char *name, const char *s, const fmpq_t q)
{
    arf_t t;
    double d;
    if (fmpq_is_zero(q))
    {
        *res = 0;
        return 1;
    }
    arf_init(t);
    arf_fmpz_div_fmpz(t, fmpq_numref(q), fmpq_denref(q), 53, ARF_RND_NEAR);
    d = arf_get_d(t, ARF_RND_NEAR);
    arf_clear(t);
    if (!isfinite(d) || fabs(d) > DBL_MAX)
    {
        cli_error(c, "--%s '%s' is too large for double precision (|x| <= %.3g)", name, cli_show(s), DBL_MAX);
        return 0;
    }
    if (fabs(d) < DBL_MIN)
    {
        cli_error(c, "--%s '%s' is too small for double precision (0 or |x| >= %.3g)", name, cli_show(s),
                  DBL_MIN);
        return 0;
    }
    *res = d;
    return 1;
}

int cli_value_double(double *res, const cli_t c, const char *name, const char *s)
{
    fmpq_t q;
    int ok;
    fmpq_init(q);
    ok = cli_value_rational(q, c, name, s) && cli_q_double(res, c, name, s, q);
    fmpq_clear(q);
    return ok;
}

int cli_rational(fmpq_t res, const cli_t c, const char *name, const char *def)
{
    return cli_value_rational(res, c, name, cli_str(c, name, def));
}

int cli_long(long *res, const cli_t c, const char *name, long def, long lo, long hi)
{
    const char *s = cli_str(c, name, NULL);
    fmpq_t q;
    int ok = 0;
    if (s == NULL)
    {
        *res = def;
        return 1;
    }
    fmpq_init(q);
    if (!cli_value_rational(q, c, name, s))
        goto done;
    if (!fmpz_is_one(fmpq_denref(q)))
    {
        cli_error(c, "--%s '%s' is not an integer", name, cli_show(s));
        goto done;
    }
    if (fmpz_cmp_si(fmpq_numref(q), lo) < 0 || fmpz_cmp_si(fmpq_numref(q), hi) > 0)
    {
        cli_error(c, "--%s %s is out of range [%ld, %ld]", name, cli_show(s), lo, hi);
        goto done;
    }
    *res = fmpz_get_si(fmpq_numref(q));
    ok = 1;
done:
    fmpq_clear(q);
    return ok;
}

int cli_double(double *res, const cli_t c, const char *name, double def)
{
    const char *s = cli_str(c, name, NULL);
    if (s == NULL)
    {
        *res = def;
        return 1;
    }
    return cli_value_double(res, c, name, s);
}

int cli_range(fmpq_t lo, fmpq_t hi, const cli_t c, const char *name, const char *def)
{
    const char *s = cli_str(c, name, def), *colon;
    if (s == NULL || (colon = strchr(s, ':')) == NULL)
    {
        cli_error(c, "--%s '%s' is not a range LO:HI", name, cli_show(s ? s : ""));
        return 0;
    }
    size_t n = (size_t) (colon - s);
    char *left = malloc(n + 1);
    int ok;
    if (left == NULL)
    {
        cli_error(c, "out of memory");
        return 0;
    }
    memcpy(left, s, n);
    left[n] = '\0';
    if (strlen(s) > RATIONAL_MAX_LEN)
    {
        cli_error(c, "--%s '%s' is too long (a range has at most %d characters)", name, cli_show(s),
                  RATIONAL_MAX_LEN);
        ok = 0;
    }
    else if (!foilx_rational_parse(lo, left) || !foilx_rational_parse(hi, colon + 1))
    {
        cli_error(c, "--%s '%s' is not a range LO:HI of rational numbers", name, cli_show(s));
        ok = 0;
    }
    else if (fmpq_cmp(lo, hi) >= 0)
    {
        cli_error(c, "--%s '%s' is an empty or reversed range (need LO < HI)", name, cli_show(s));
        ok = 0;
    }
    else
        ok = 1;
    free(left);
    return ok;
}

char *cli_list_item(const char **s)
{
    const char *p = *s, *comma;
    size_t n;
    char *item;
    if (p == NULL)
        return NULL;
    comma = strchr(p, ',');
    n = comma ? (size_t) (comma - p) : strlen(p);
    item = malloc(n + 1);
    if (item == NULL)
        return NULL;
    memcpy(item, p, n);
    item[n] = '\0';
    *s = comma ? comma + 1 : NULL;
    return item;
}

int cli_choice(const char **res, const cli_t c, const char *name, const char *def,
               const char *choices)
{
    const char *s = cli_str(c, name, def), *p = choices;
    size_t n = strlen(s);
    while (p != NULL && *p)
    {
        const char *bar = strchr(p, '|');
        size_t len = bar ? (size_t) (bar - p) : strlen(p);
        if (len == n && !strncmp(p, s, n))
        {
            *res = s;
            return 1;
        }
        p = bar ? bar + 1 : NULL;
    }
    cli_error(c, "--%s '%s' is not one of %s", name, cli_show(s), choices);
    return 0;
}

int cli_params(foilx_params_t p, const cli_t c)
{
    static const char *names[] = { "a", "q1", "q2", "R", "rho", "m" };
    char msg[256];
    for (int i = 0; i < 6; i++)
    {
        const char *s = cli_str(c, names[i], NULL);
        fmpq_t q;
        int ok;
        if (s == NULL)
            continue;
        fmpq_init(q);
        ok = cli_value_rational(q, c, names[i], s) && foilx_params_set_str(p, names[i], s);
        fmpq_clear(q);
        if (!ok)
            return 0;
    }
    if (!foilx_params_validate(p, msg, sizeof msg))
    {
        /* "--NAME TEXT: why": TEXT is cut at 63 characters there; show the value given. */
        const char *why = strstr(msg, ": ");
        if (!strncmp(msg, "--", 2) && why != NULL)
        {
            char name[16];
            size_t n = strcspn(msg + 2, " ");
            snprintf(name, sizeof name, "%.*s", (int) (n < 15 ? n : 15), msg + 2);
            const char *s = cli_str(c, name, NULL);
            if (s != NULL)
            {
                cli_error(c, "--%s %s%s", name, cli_show(s), why);
                return 0;
            }
        }
        cli_error(c, "%s", msg);
        return 0;
    }
    return 1;
}

const char *cli_param_text(const cli_t c, const foilx_params_t p, const char *name)
{
    const char *t = !strcmp(name, "a") ? p->a_text : !strcmp(name, "q1") ? p->q1_text
                  : !strcmp(name, "q2") ? p->q2_text : !strcmp(name, "R") ? p->R_text
                  : !strcmp(name, "rho") ? p->rho_text : p->m_text;
    return cli_str(c, name, t);
}

int cli_outputs(const cli_t c, int n, const char *const *paths, const char *const *what)
{
    for (int i = 0; i < n; i++)
    {
        if (paths[i] == NULL)
            continue;
        if (foilx_outfile_probe(paths[i]) != 0)
        {
            cli_error(c, "%s '%s': cannot be written (%s)", what[i], cli_show(paths[i]), strerror(errno));
            return 0;
        }
        for (int j = 0; j < i; j++)
            if (paths[j] != NULL && strcmp(paths[i], "-") && foilx_path_same(paths[i], paths[j]))
            {
                cli_error(c, "%s '%s' and %s '%s' are the same file", what[j], cli_show(paths[j]), what[i],
                          cli_show(paths[i]));
                return 0;
            }
    }
    return 1;
}

int cli_write_error(const cli_t c, const char *path)
{
    int to_stdout = path == NULL || !strcmp(path, "-");
    cli_error(c, "%s: write failed (%s)", to_stdout ? "standard output" : cli_show(path), strerror(errno));
    if (to_stdout)
        clearerr(stdout);   /* reported: main does not report it again */
    return 1;
}

int cli_range_d(double *lo, double *hi, const cli_t c, const char *name, const char *def)
{
    fmpq_t a, b;
    const char *s = cli_str(c, name, def);
    int ok;
    fmpq_init(a);
    fmpq_init(b);
    ok = cli_range(a, b, c, name, def) && cli_q_double(lo, c, name, s, a) && cli_q_double(hi, c, name, s, b);
    fmpq_clear(a);
    fmpq_clear(b);
    return ok;
}
