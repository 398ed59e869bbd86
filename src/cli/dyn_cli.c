#include <errno.h>
#include <string.h>
#include <stdio.h>
#include <unistd.h>
#include <flint/fmpq.h>
#include "output.h"
#include "fig.h"
#include "figx_plot.h"
#include "dyn_cli.h"
#include "api_bridge.h"

int dyn_cli_number(double *res, const cli_t c, const char *name, const char *def)
{
    fmpq_t q;
    int ok;
    const char *s = cli_str(c, name, def);
    fmpq_init(q);
    ok = cli_value_rational(q, c, name, s) && cli_q_double(res, c, name, s, q);
    fmpq_clear(q);
    return ok;
}

int dyn_cli_window(double *w, const cli_t c, const char *xdef, const char *ydef)
{
    fmpq_t lo, hi;
    int ok;
    fmpq_init(lo); fmpq_init(hi);
    const char *xs = cli_str(c, "x", xdef), *ys = cli_str(c, "y", ydef);
    ok = cli_range(lo, hi, c, "x", xdef) && cli_q_double(w + 0, c, "x", xs, lo) && cli_q_double(w + 1, c, "x", xs, hi)
         && cli_range(lo, hi, c, "y", ydef) && cli_q_double(w + 2, c, "y", ys, lo)
         && cli_q_double(w + 3, c, "y", ys, hi);
    fmpq_clear(lo); fmpq_clear(hi);
    return ok;
}

int dyn_cli_figure(const char **fig, const cli_t c, int required)
{
    const char *f = cli_str(c, "out", NULL);
    *fig = f;
    if (f == NULL && required)
    {
        cli_error(c, "--out FIG is required");
        return 0;
    }
    if (f != NULL && fig_device_for_path(f) == NULL)
    {
        cli_error(c, "--out '%s': unsupported figure format (use .png, .svg or .pdf)", cli_show(f));
        return 0;
    }
    return 1;
}

const char *dyn_cli_csv(char *buf, size_t len, const cli_t c, const char *fig)
{
    const char *csv = cli_str(c, "csv", NULL);
    if (fig != NULL && csv == NULL)
    {
        figx_data_path(buf, len, fig, "");
        csv = buf;
    }
    return csv;
}

int dyn_cli_commit_figure(fig_t f, foilx_outfile_t oc, const cli_t c, const char *fig, const char *csv)
{
    int ok = 1;
    (void) fig;
    /* Both complete and checked first; then both renamed into place. */
    foilx_outfile_group_begin();
    if (fig_close(f) != 0)
    {
        foilx_outfile_abort(oc);
        cli_error(c, "%s", fig_error());
        ok = 0;
    }
    else if (foilx_outfile_commit(oc) != 0)
    {
        cli_write_error(c, csv);
        ok = 0;
    }
    if (foilx_outfile_group_end(ok) != 0 && ok)
    {
        cli_write_error(c, fig);
        ok = 0;
    }
    return ok;
}

int dyn_cli_write_group(const cli_t c, const char *fig, const char *csv, const char *grid, const dyn_cli_writers *w)
{
    foilx_outfile_t oc, og;
    FILE *fc = NULL, *fg = NULL;
    char msg[600];
    foilx_outfile_group_begin();
    if (csv != NULL && (fc = foilx_outfile_open(oc, csv)) == NULL)
    {
        cli_error(c, "%s: cannot be written (%s)", cli_show(csv), strerror(errno));
        foilx_outfile_group_end(0);
        return 2;
    }
    if (grid != NULL && (fg = foilx_outfile_open(og, grid)) == NULL)
    {
        if (fc) foilx_outfile_abort(oc);
        cli_error(c, "%s: cannot be written (%s)", cli_show(grid), strerror(errno));
        foilx_outfile_group_end(0);
        return 2;
    }
    if (fc) w->write_csv(fc, w->data);
    if (fg) w->write_grid(fg, w->data);
    if (fig != NULL && w->draw(fig, w->data, msg, sizeof msg) != 0)
    {
        if (fc) foilx_outfile_abort(oc);
        if (fg) foilx_outfile_abort(og);
        foilx_outfile_group_end(0);
        cli_error(c, "%s", msg);
        return 1;
    }
    if (fc && foilx_outfile_commit(oc) != 0)
    {
        if (fg) foilx_outfile_abort(og);
        foilx_outfile_group_end(0);
        cli_write_error(c, csv);
        return 1;
    }
    if (fg && foilx_outfile_commit(og) != 0)
    {
        foilx_outfile_group_end(0);
        cli_write_error(c, grid);
        return 1;
    }
    if (foilx_outfile_group_end(1) != 0)
    {
        cli_write_error(c, fig ? fig : csv ? csv : grid);
        return 1;
    }
    return 0;
}

int dyn_cli_outputs(const cli_t c, const char *fig, const char *csv, const char *csv_what)
{
    const char *paths[2] = { fig, csv }, *what[2] = { "--out", csv_what };
    return cli_outputs(c, 2, paths, what);
}

int dyn_cli_opts(dyn_opts_t o, const cli_t c, double tmax_def)
{
    char msg[256];
    double v;
    o->tmax = tmax_def;
    o->stepper = cli_str(c, "stepper", o->stepper);
    if (!cli_double(&o->epsabs, c, "epsabs", o->epsabs) || !cli_double(&o->epsrel, c, "epsrel", o->epsrel)
        || !cli_double(&o->tmax, c, "tmax", o->tmax)
        || !cli_double(&o->contact_gap, c, "contact-gap", o->contact_gap)
        || !cli_double(&v, c, "r-far", o->r_far))
        return 0;
    o->r_far = v;
    if (!dyn_opts_validate(o, msg, sizeof msg))
    {
        cli_error(c, "%s", msg);
        return 0;
    }
    return 1;
}

int dyn_cli_opts_public(foilx_dyn_opts_t o, const cli_t c, double tmax_def)
{
    dyn_opts_t d;
    dyn_opts_init(d);
    if (!dyn_cli_opts(d, c, tmax_def))
        return 0;
    api_dyn_opts_public(o, d);
    return 1;
}

int dyn_cli_run_logged(int (*cmd)(int, char **), int argc, char **argv, const char *logpath)
{
    foilx_outfile_t o;
    FILE *fp = foilx_outfile_open(o, logpath);
    if (fp == NULL)
        return 1;
    fflush(stdout);
    int saved = dup(1);
    if (saved < 0)
    {
        foilx_outfile_abort(o);
        return 1;
    }
    fflush(fp);
    dup2(fileno(fp), 1);
    int st = cmd(argc, argv);
    fflush(stdout);
    dup2(saved, 1);
    close(saved);
    if (st != 0)
    {
        foilx_outfile_abort(o);
        return st;
    }
    /* The command wrote through fd 1 into the file; move to its end so the
       stream's own (empty) buffer is consistent before commit. */
    fseek(fp, 0, SEEK_END);
    return foilx_outfile_commit(o) == 0 ? 0 : 1;
}

void dyn_cli_progress_init(dyn_cli_progress_struct *P)
{
    P->t0 = P->last = foilx_wall_seconds();
    P->tty = isatty(2);
    P->open = 0;
}

void dyn_cli_progress(void *data, const char *stage, long done, long total)
{
    dyn_cli_progress_struct *P = data;
    double now = foilx_wall_seconds(), el = now - P->t0;
    double frac = total > 0 ? (double) done / total : 1.0;
    if (P->tty)
    {
        if (now - P->last < 0.1 && done < total)
            return;
        int w = 30, k = (int) (w * frac);
        fprintf(stderr, "\r  %-18.18s [", stage);
        for (int i = 0; i < w; i++)
            fputc(i < k ? '#' : ' ', stderr);
        fprintf(stderr, "] %5.1f%% %6.1f s", 100.0 * frac, el);
        P->open = 1;
    }
    else
    {
        if (el < 10 || now - P->last < 10 || done >= total)
            return;
        if (frac > 0.001)
            fprintf(stderr, "foilx: %s: %.1f%% after %.0f s, about %.0f s left\n", stage, 100.0 * frac, el,
                    el * (1 - frac) / frac);
        else
            fprintf(stderr, "foilx: %s: %.1f%% after %.0f s\n", stage, 100.0 * frac, el);
    }
    fflush(stderr);
    P->last = now;
}

void dyn_cli_progress_end(dyn_cli_progress_struct *P)
{
    if (P->open)
        fputc('\n', stderr);
    P->open = 0;
}

int dyn_cli_figure_with_csv(const char **fig, const cli_t c)
{
    char beside[4096];
    if (!dyn_cli_figure(fig, c, 1))
        return 0;
    figx_data_path(beside, sizeof beside, *fig, "");
    return dyn_cli_outputs(c, *fig, beside, "the CSV beside --out");
}
