/* foilx continue: numerical continuation of the equilibria in one parameter. */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "cont.h"
#include "cont_cli.h"
#include "cont_seed.h"
#include "output.h"

static const char usage_text[] =
    "Usage: foilx continue --a LO:HI [--q1 Q --q2 Q --R R --rho RHO --m M] [--param a|q1|q2]\n"
    "                      [--out PREFIX] [--format text|csv|json] [--seeds N] [--certify]\n\n"
    "Pseudo-arclength continuation of the equilibria (grad U = 0) in one parameter:\n"
    "the option of that parameter takes the range LO:HI (for --param q1: --q1 LO:HI).\n"
    "Floating point and heuristic (not certified). Branches start from the certified\n"
    "equilibria at LO when the core's enumeration is available (else from a grid of\n"
    "Newton starts) and from further seeds inside the range; folds and the pitchforks\n"
    "of the symmetries y -> -y and (q1 = q2) x -> -x are located by Newton on the\n"
    "extended systems, and every branch through a pitchfork is followed.\n"
    "--out PREFIX writes PREFIX.csv (one row per point) and PREFIX.json (branches and\n"
    "special points); otherwise the chosen format goes to standard output. --certify\n"
    "proves for each point, with the parameter equal to its double value exactly, that a\n"
    "box of radius 1e-8 around it holds exactly one equilibrium (Krawczyk).";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "param", "P", "the continuation parameter: a, q1 or q2 (default a)" },
    { "out", "PREFIX", "write PREFIX.csv and PREFIX.json" },
    { "format", "FMT", "text, csv or json on standard output (default text)" },
    { "seeds", "N", "values of the parameter seeded with equilibria, ends included (default 5)" },
    { "certify", NULL, "certify every continued point with a Krawczyk box (core's test)" },
    { NULL, NULL, NULL }
};

static slong ncertified = -1;

static void write_text(FILE *fp, const cont_result_t r, cont_param param, const char *ptext)
{
    const char *pn = cont_param_name(param);
    fprintf(fp, "# parameters: %s\n", ptext);
    fprintf(fp, "# method: pseudo-arclength continuation in double precision (heuristic, not certified)\n");
    fprintf(fp, "# seeds: %ld (%s)\n", (long) r->nseeds,
            r->certified_seeds ? "certified equilibria at the start value, grid Newton elsewhere"
                               : "grid Newton, heuristic");
    if (ncertified >= 0)
    {
        slong np = 0;
        for (slong i = 0; i < r->nbranch; i++)
            np += r->br[i].n;
        fprintf(fp, "# Krawczyk: %ld of %ld points certified (box radius 1e-8, parameter exact)\n", (long) ncertified,
                (long) np);
    }
    fprintf(fp, "branches: %ld\n", (long) r->nbranch);
    for (slong i = 0; i < r->nbranch; i++)
    {
        const cont_branch_struct *b = r->br + i;
        const cont_point_struct *p = b->pt, *q = b->pt + b->n - 1;
        fprintf(fp, "  branch %ld: %ld points, %s %.10g (%.8g, %.8g) %s -> %s %.10g (%.8g, %.8g) %s, ends: %s\n",
                (long) i, (long) b->n, pn, p->lambda, p->x, p->y, cont_pot_type_name(p->type), pn, q->lambda,
                q->x, q->y, cont_pot_type_name(q->type), cont_special_kind_name(b->end));
    }
    fprintf(fp, "special points:\n");
    for (slong i = 0; i < r->nspecial; i++)
    {
        const cont_special_struct *s = r->sp + i;
        if (s->kind == CONT_SP_RANGE_END)
            continue;
        fprintf(fp, "  %-12s %s = %.16g at (%.12g, %.12g)", cont_special_kind_name(s->kind), pn, s->lambda, s->x, s->y);
        if (s->refined && s->kind != CONT_SP_START)
            fprintf(fp, " [refined: last |d%s| = %.1e, residual %.1e]", pn, s->dlambda, s->residual);
        fprintf(fp, " %s\n", s->note);
    }
}

int cmd_continue(int argc, char **argv)
{
    cli_t c;
    foilx_params_t p;
    fmpq_t lo, hi;
    cont_param param;
    const char *fmt;
    long seeds;
    int st = cli_parse(c, "continue", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    foilx_params_init(p);
    fmpq_init(lo);
    fmpq_init(hi);
    if (!cont_cli_params_range(p, lo, hi, &param, c, "1.01:3")
        || !cli_choice(&fmt, c, "format", "text", "text|csv|json")
        || !cli_long(&seeds, c, "seeds", 5, 1, 100))
        goto out;

    const char *prefix = cli_str(c, "out", NULL);
    char path[2][4096];
    if (prefix != NULL)
    {
        const char *slash = strrchr(prefix, '/'), *what[2] = { "--out PREFIX: the file", "--out PREFIX: the file" };
        const char *paths[2] = { path[0], path[1] };
        if (*(slash ? slash + 1 : prefix) == '\0')
        {
            cli_error(c, "--out '%s': the prefix needs a file name (PREFIX.csv, PREFIX.json)", cli_show(prefix));
            goto out;
        }
        if (strlen(prefix) + 6 > sizeof path[0])
        {
            cli_error(c, "--out '%s': too long", cli_show(prefix));
            goto out;
        }
        snprintf(path[0], sizeof path[0], "%s.csv", prefix);
        snprintf(path[1], sizeof path[1], "%s.json", prefix);
        if (!cli_outputs(c, 2, paths, what))
            goto out;
    }
    static char ptext[32768];
    cont_cli_params_text(ptext, sizeof ptext, p, param, c);
    model_d_t M;
    model_d_init(M, p);
    cont_opts_t o;
    cont_cli_opts(o, c, param, lo, hi);
    o->seed_samples = (int) seeds;
    cont_result_t r;
    cont_result_init(r);
    cont_seed_run(r, p, M, o);
    ncertified = -1;
    if (cli_has(c, "certify"))
        ncertified = cont_certify_points(r, p, param);

    if (prefix != NULL)
    {
        foilx_outfile_t f[2];
        FILE *fp[2];
        fp[0] = foilx_outfile_open(f[0], path[0]);
        fp[1] = fp[0] ? foilx_outfile_open(f[1], path[1]) : NULL;
        if (fp[0] == NULL || fp[1] == NULL)
        {
            cli_error(c, "%s: cannot be written (%s)", cli_show(fp[0] ? path[1] : path[0]), strerror(errno));
            if (fp[0] != NULL)
                foilx_outfile_abort(f[0]);
            status = 2;
        }
        else
        {
            /* both files land, or neither */
            cont_write_csv(fp[0], r, param);
            cont_write_json(fp[1], r, param, ptext);
            foilx_outfile_group_begin();
            if (foilx_outfile_commit(f[0]) != 0)
            {
                status = cli_write_error(c, path[0]);
                foilx_outfile_abort(f[1]);
            }
            else if (foilx_outfile_commit(f[1]) != 0)
                status = cli_write_error(c, path[1]);
            else
                status = 0;
            if (foilx_outfile_group_end(status == 0) != 0)
                status = cli_write_error(c, path[0]);
            if (status == 0)
            {
                foilx_outfile_t so;
                FILE *sf = foilx_outfile_open(so, NULL);
                write_text(sf, r, param, ptext);
                fprintf(sf, "wrote %s and %s\n", path[0], path[1]);
                if (foilx_outfile_commit(so) != 0)
                    status = cli_write_error(c, NULL);
            }
        }
    }
    else
    {
        foilx_outfile_t so;
        FILE *sf = foilx_outfile_open(so, NULL);
        if (!strcmp(fmt, "csv"))
            cont_write_csv(sf, r, param);
        else if (!strcmp(fmt, "json"))
            cont_write_json(sf, r, param, ptext);
        else
            write_text(sf, r, param, ptext);
        status = foilx_outfile_commit(so) ? cli_write_error(c, NULL) : 0;
    }
    cont_result_clear(r);
out:
    foilx_params_clear(p);
    fmpq_clear(lo);
    fmpq_clear(hi);
    return status;
}
