/* foilx bifurcation: the certified table of critical values of a and of the
   number of equilibria on each interval between them, through
   foilx_bifurcation_compute (a client of the public API). */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <foilx/foilx.h>
#include "bif_write.h"
#include "cli_client.h"
#include "commands.h"

static const char usage_text[] =
    "Usage: foilx bifurcation [--q1 Q --q2 Q --R R] [--a-range LO:HI|LO:inf] [--all] [--format text|json|latex] [--out FILE]\n\n"
    "Certified bifurcation table in the parameter a for exact rational q1, q2, R: every\n"
    "value of a in (LO, HI) where the number of physical equilibria can change (real roots\n"
    "of exactly computed critical polynomials: degenerate critical points, contact with a\n"
    "source, arrival on y = 0, escape to infinity), each as an algebraic number (defining\n"
    "polynomial, isolating interval, closed form where cheap), and on each interval between\n"
    "them the number of equilibria and their types, certified at a rational witness.\n"
    "With HI = inf (the default) the last cell is proven to extend to a -> infinity (all roots\n"
    "of the critical polynomials isolated, a root bound). The text lists the values where the\n"
    "count or the types change; --all also the potential values where nothing changes.\n"
    "For q1 = q2 it also decides the claim of Sec. 2.1 that all equilibria lie on the axes.";

static const cli_opt opts[] = {
    { "q1", "Q", "intensity of the left source (default 5)" },
    { "q2", "Q", "intensity of the right source (default 1)" },
    { "R", "R", "radius of the foil (default 1)" },
    { "a-range", "LO:HI", "range of a (default 0:inf; LO >= 0; HI a rational or inf)" },
    { "all", NULL, "text: list every critical value, also those where nothing changes" },
    { "format", "FMT", "text, json or latex (default text)" },
    { "out", "FILE", "write to FILE instead of standard output" },
    { NULL, NULL, NULL }
};

int cmd_bifurcation(int argc, char **argv)
{
    cli_t c;
    foilx_params *p = NULL;
    const char *fmt;
    foilx_bifurcation_opts_t o;
    int st = cli_parse(c, "bifurcation", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    foilx_bifurcation_opts_init(o);
    if ((p = cli_params_new(c)) == NULL || !cli_choice(&fmt, c, "format", "text", "text|json|latex"))
        goto out;
    const char *ar = cli_str(c, "a-range", "0:inf"), *colon = strchr(ar, ':');
    if (colon != NULL && (!strcmp(colon + 1, "inf") || !strcmp(colon + 1, "infinity")))
    {
        char left[256];
        if ((size_t) (colon - ar) >= sizeof left)
        {
            cli_error(c, "--a-range '%s' is too long", cli_show(ar));
            goto out;
        }
        memcpy(left, ar, (size_t) (colon - ar));
        left[colon - ar] = '\0';
        if (!cli_value_rational(o->lo, c, "a-range", left))
            goto out;
        o->hi_inf = 1;
    }
    else
    {
        o->hi_inf = 0;
        if (!cli_range(o->lo, o->hi, c, "a-range", "0:inf"))
            goto out;
    }
    if (fmpq_sgn(o->lo) < 0)
    {
        cli_error(c, "--a-range %s: a must be > 0 (LO >= 0 needed)", cli_show(cli_str(c, "a-range", "")));
        goto out;
    }
    const char *path = cli_str(c, "out", NULL), *what = "--out";
    if (!cli_outputs(c, 1, &path, &what))
        goto out;
    foilx_bifurcation_t T;
    foilx_bifurcation_init(T);
    foilx_status bs = foilx_bifurcation_compute(T, p, o);
    if (bs != FOILX_OK && bs != FOILX_UNDECIDED)
    {
        cli_error(c, "%s", T->reason[0] ? T->reason : foilx_strerror(bs));
        foilx_bifurcation_clear(T);
        goto out;
    }
    cli_out *f;
    FILE *fp = cli_out_open(&f, path);
    if (fp == NULL)
    {
        cli_error(c, "--out '%s': cannot be written (%s)", cli_show(path), strerror(errno));
        foilx_bifurcation_clear(T);
        goto out;
    }
    bif_write(fp, T, cli_param_given(c, p, "q1"), cli_param_given(c, p, "q2"), cli_param_given(c, p, "R"), fmt,
              cli_has(c, "all"));
    status = cli_out_commit(f) ? cli_write_error(c, path) : (bs == FOILX_OK ? 0 : 1);
    foilx_bifurcation_clear(T);
out:
    foilx_params_free(p);
    foilx_bifurcation_opts_clear(o);
    return status;
}

/* reproduce: the certified tables for q1 = q2 and for (5, 1) */
#include "cmd_reproduce.h"

int reproduce_bifurcation(reproduce_t r)
{
    const char *cases[2][3] = { { "1", "1", "bifurcation_q1_eq_q2" }, { "5", "1", "bifurcation_q1_5_q2_1" } };
    int status = 0;
    for (int k = 0; k < 2; k++)
    {
        foilx_params *p = foilx_params_new();
        foilx_bifurcation_t T;
        if (p == NULL)
            return 1;
        foilx_params_set_string(p, "q1", cases[k][0]);
        foilx_params_set_string(p, "q2", cases[k][1]);
        foilx_bifurcation_init(T);
        foilx_status st = foilx_bifurcation_compute(T, p, NULL);
        const char *ext[3] = { "txt", "json", "tex" }, *fmt[3] = { "text", "json", "latex" };
        for (int e = 0; e < 3; e++)
        {
            char name[128], path[4096];
            cli_out *f;
            snprintf(name, sizeof name, "%s.%s", cases[k][2], ext[e]);
            reproduce_path(path, sizeof path, r, name);
            FILE *fp = cli_out_open(&f, path);
            if (fp == NULL)
            {
                status = 1;
                continue;
            }
            bif_write(fp, T, cases[k][0], cases[k][1], "1", fmt[e], 0);
            if (cli_out_commit(f) != 0)
                status = 1;
            else
                reproduce_add_file(r, name, e == 0 ? "certified bifurcation table (text)"
                                              : e == 1 ? "the same table (JSON)" : "the same table (LaTeX)");
        }
        reproduce_add_text(r, "q1 = %s, q2 = %s, R = 1, a in (0, infinity): %s, %ld critical values, %ld cells, %.2f s.%s%s",
                           cases[k][0], cases[k][1], st == FOILX_OK ? "certified" : "UNDECIDED", (long) T->ncrit,
                           (long) T->ncell, T->seconds, T->claim_checked ? " Axes claim of Sec. 2.1: " : "",
                           T->claim_checked ? (T->claim_proven ? "proven for all a > 0." : "not proven.") : "");
        status |= st != FOILX_OK;
        foilx_bifurcation_clear(T);
        foilx_params_free(p);
    }
    return status;
}
