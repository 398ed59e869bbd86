/* foilx diagram: the bifurcation diagram of the equilibria against a
   parameter, from the continuation, with the certified critical values. */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "fig.h"
#include "cont.h"
#include "cont_cli.h"
#include "cont_fig.h"
#include "cont_seed.h"
#include "cont_bif.h"

static const char usage_text[] =
    "Usage: foilx diagram --a LO:HI --out FILE.svg|.png|.pdf [--q1 Q --q2 Q --R R --rho RHO --m M]\n"
    "                     [--param a|q1|q2] [--no-certified]\n\n"
    "The bifurcation diagram: the coordinates x_c and y_c of the equilibria against the\n"
    "parameter, drawn from the (heuristic) continuation, line style by the type of the\n"
    "critical point of U (saddle solid, maximum dashed, minimum dotted), folds and\n"
    "pitchforks marked, and, for --param a, the certified critical values of a from\n"
    "'foilx bifurcation' as vertical lines (unless --no-certified).";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "param", "P", "the parameter on the horizontal axis: a, q1 or q2 (default a)" },
    { "out", "FILE", "the figure (.svg, .png or .pdf; required)" },
    { "no-certified", NULL, "do not compute and mark the certified critical values" },
    { NULL, NULL, NULL }
};

int cmd_diagram(int argc, char **argv)
{
    cli_t c;
    foilx_params_t p;
    fmpq_t lo, hi;
    cont_param param;
    int st = cli_parse(c, "diagram", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    foilx_params_init(p);
    fmpq_init(lo);
    fmpq_init(hi);
    if (!cont_cli_params_range(p, lo, hi, &param, c, "1.01:3"))
        goto out;
    const char *path = cli_str(c, "out", NULL);
    if (path == NULL)
    {
        cli_error(c, "--out FILE is required");
        goto out;
    }
    if (fig_device_for_path(path) == NULL)
    {
        cli_error(c, "--out '%s': unsupported figure format (use .png, .svg or .pdf)", cli_show(path));
        goto out;
    }
    const char *what = "--out";
    if (!cli_outputs(c, 1, &path, &what))
        goto out;
    model_d_t M;
    model_d_init(M, p);
    cont_opts_t o;
    cont_cli_opts(o, c, param, lo, hi);
    cont_result_t r;
    cont_result_init(r);
    cont_seed_run(r, p, M, o);

    double marks[256];
    slong nmarks = 0;
    int cert_note = 0;
    if (param == CONT_PARAM_A && !cli_has(c, "no-certified"))
    {
        bif_table_t T;
        bif_opts_t bo;
        bif_table_init(T);
        bif_opts_init(bo);
        fmpq_set(bo->lo, lo);
        fmpq_set(bo->hi, hi);
        bo->hi_inf = 0;
        if (bif_table_compute(T, p, bo) == BIF_OK)
            nmarks = bif_table_critical_doubles(marks, 256, T);
        else
            cert_note = 1;
        bif_table_clear(T);
    }
    char title[256], msg[512];
    snprintf(title, sizeof title, "Equilibria: q#d1#u=%s, q#d2#u=%s, R=%s%s", cli_param_text(c, p, "q1"), cli_param_text(c, p, "q2"), cli_param_text(c, p, "R"),
             cert_note ? " (certified values unavailable)" : "");
    if (cont_fig_diagram(path, r, param, marks, nmarks, title, msg, sizeof msg) != 0)
    {
        cli_error(c, "%s", msg);
        status = 1;
    }
    else
    {
        printf("wrote %s: %ld branches, %ld special points, %ld certified critical values marked\n", path,
               (long) r->nbranch, (long) r->nspecial, (long) nmarks);
        status = 0;
    }
    cont_result_clear(r);
out:
    foilx_params_clear(p);
    fmpq_clear(lo);
    fmpq_clear(hi);
    return status;
}

/* reproduce: Fig. 10 (q1 = q2 = 1, R = 1, a in [1.01, 3]) and the (5, 1) diagram */
#include "cmd_reproduce.h"

static int diagram_job(reproduce_t rr, const char *q1, const char *q2, const char *name, const char *caption)
{
    foilx_params_t p;
    char path[4096], msg[512], title[128];
    int status = 1;
    foilx_params_init(p);
    foilx_params_set_str(p, "q1", q1);
    foilx_params_set_str(p, "q2", q2);
    foilx_params_set_str(p, "a", "101/100");
    model_d_t M;
    model_d_init(M, p);
    cont_opts_t o;
    cont_opts_init(o);
    o->lo = 1.01;
    o->hi = 3;
    cont_result_t r;
    cont_result_init(r);
    cont_seed_run(r, p, M, o);
    bif_table_t T;
    bif_opts_t bo;
    bif_table_init(T);
    bif_opts_init(bo);
    fmpq_set_si(bo->lo, 101, 100);
    fmpq_set_si(bo->hi, 3, 1);
    bo->hi_inf = 0;
    double marks[256];
    slong nmarks = bif_table_compute(T, p, bo) == BIF_OK ? bif_table_critical_doubles(marks, 256, T) : 0;
    snprintf(title, sizeof title, "Equilibria: q#d1#u=%s, q#d2#u=%s, R=1", q1, q2);
    reproduce_path(path, sizeof path, rr, name);
    if (cont_fig_diagram(path, r, CONT_PARAM_A, marks, nmarks, title, msg, sizeof msg) == 0)
    {
        reproduce_add_figure(rr, name, caption);
        status = 0;
    }
    else
        fprintf(stderr, "foilx reproduce: %s\n", msg);
    bif_table_clear(T);
    bif_opts_clear(bo);
    cont_result_clear(r);
    foilx_params_clear(p);
    return status;
}

int reproduce_fig10(reproduce_t r)
{
    int s = diagram_job(r, "1", "1", "fig10_bifurcation_q1_eq_q2.png",
                        "Fig. 10: coordinates of the equilibria against a for q1 = q2 = 1, R = 1 (continuation, "
                        "heuristic), solid: saddle of U, dashed: maximum of U; red dashed lines: certified critical "
                        "values of a (some are only potential: the count does not change there, see the table).");
    s |= diagram_job(r, "5", "1", "diagram_q1_5_q2_1.png",
                     "The same diagram for the paper's (2.1): q1 = 5, q2 = 1, R = 1 (not in the paper).");
    return s;
}
