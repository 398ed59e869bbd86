#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>
#include <math.h>
#include "cli.h"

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

int cli_error(const cli_t c, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "foilx %s: ", c->cmd);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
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
    {
        const char *s = argv[i], *eq;
        char name[64];
        int k;
        if (!strcmp(s, "--help") || !strcmp(s, "-h"))
        {
            cli_print_help(c, stdout);
            return 1;
        }
        if (strncmp(s, "--", 2) != 0)
        {
            cli_error(c, "unexpected argument '%s'", s);
            cli_print_help(c, stderr);
            return FOILX_EXIT_USAGE;
        }
        s += 2;
        eq = strchr(s, '=');
        snprintf(name, sizeof name, "%.*s", (int) (eq ? (size_t) (eq - s) : strlen(s)), s);
        k = find(c, name);
        if (k < 0)
        {
            cli_error(c, "unknown option '--%s'", name);
            cli_print_help(c, stderr);
            return FOILX_EXIT_USAGE;
        }
        if (c->given[k])
        {
            cli_error(c, "option '--%s' given twice", name);
            return FOILX_EXIT_USAGE;
        }
        c->given[k] = 1;
        if (c->opts[k].arg == NULL)
        {
            if (eq != NULL)
            {
                cli_error(c, "option '--%s' takes no value", name);
                return FOILX_EXIT_USAGE;
            }
            continue;
        }
        if (eq != NULL)
            c->value[k] = eq + 1;
        else if (i + 1 < argc)
            c->value[k] = argv[++i];
        else
        {
            cli_error(c, "option '--%s' needs a value %s", name, c->opts[k].arg);
            cli_print_help(c, stderr);
            return FOILX_EXIT_USAGE;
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

int cli_rational(fmpq_t res, const cli_t c, const char *name, const char *def)
{
    const char *s = cli_str(c, name, def);
    if (s == NULL || !foilx_rational_parse(res, s))
    {
        cli_error(c, "--%s '%s' is not a rational number (examples: 2, -1.5, 143/100)",
                  name, s ? s : "");
        return 0;
    }
    return 1;
}

int cli_long(long *res, const cli_t c, const char *name, long def, long lo, long hi)
{
    const char *s = cli_str(c, name, NULL);
    char *end;
    long v;
    if (s == NULL)
    {
        *res = def;
        return 1;
    }
    errno = 0;
    v = strtol(s, &end, 10);
    if (*s == '\0' || *end != '\0' || errno != 0)
    {
        cli_error(c, "--%s '%s' is not an integer", name, s);
        return 0;
    }
    if (v < lo || v > hi)
    {
        cli_error(c, "--%s %s is out of range [%ld, %ld]", name, s, lo, hi);
        return 0;
    }
    *res = v;
    return 1;
}

int cli_double(double *res, const cli_t c, const char *name, double def)
{
    const char *s = cli_str(c, name, NULL);
    char *end;
    double v;
    if (s == NULL)
    {
        *res = def;
        return 1;
    }
    errno = 0;
    v = strtod(s, &end);
    if (*s == '\0' || *end != '\0' || errno != 0 || !isfinite(v))
    {
        cli_error(c, "--%s '%s' is not a finite number", name, s);
        return 0;
    }
    *res = v;
    return 1;
}

int cli_range(fmpq_t lo, fmpq_t hi, const cli_t c, const char *name, const char *def)
{
    const char *s = cli_str(c, name, def), *colon;
    char left[256];
    if (s == NULL || (colon = strchr(s, ':')) == NULL || (size_t) (colon - s) >= sizeof left)
    {
        cli_error(c, "--%s '%s' is not a range LO:HI", name, s ? s : "");
        return 0;
    }
    snprintf(left, sizeof left, "%.*s", (int) (colon - s), s);
    if (!foilx_rational_parse(lo, left) || !foilx_rational_parse(hi, colon + 1))
    {
        cli_error(c, "--%s '%s' is not a range LO:HI of rational numbers", name, s);
        return 0;
    }
    if (fmpq_cmp(lo, hi) >= 0)
    {
        cli_error(c, "--%s '%s' is an empty or reversed range (need LO < HI)", name, s);
        return 0;
    }
    return 1;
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
    cli_error(c, "--%s '%s' is not one of %s", name, s, choices);
    return 0;
}

int cli_params(foilx_params_t p, const cli_t c)
{
    static const char *names[] = { "a", "q1", "q2", "R", "rho", "m" };
    char msg[256];
    for (int i = 0; i < 6; i++)
    {
        const char *s = cli_str(c, names[i], NULL);
        if (s != NULL && !foilx_params_set_str(p, names[i], s))
        {
            cli_error(c, "--%s '%s' is not a rational number (examples: 2, -1.5, 143/100)",
                      names[i], s);
            return 0;
        }
    }
    if (!foilx_params_validate(p, msg, sizeof msg))
    {
        cli_error(c, "%s", msg);
        return 0;
    }
    return 1;
}
