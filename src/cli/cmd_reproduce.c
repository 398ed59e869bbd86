/* foilx reproduce: the main job. Runs every module's part, times it, and
   writes index.md listing what was written, last, once all parts are done. */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "cli.h"
#include "commands.h"
#include "cmd_reproduce.h"
#include "output.h"

typedef struct
{
    const char *name;
    const char *title;
    int (*run)(reproduce_t r);
}
job;

static const job jobs[] = {
    /* exact systems and certified equilibria */
    { "equilibria", "Certified equilibria of the paper's cases", reproduce_equilibria },

    /* continuation, bifurcations, dipole */
    { "fig10", "Fig. 10: bifurcation diagram of the q1 = q2 equilibria", reproduce_fig10 },
    { "bifurcation", "Certified bifurcation tables for q1 = q2 and (q1, q2) = (5, 1)", reproduce_bifurcation },
    { "atlas", "The atlas of the equilibria over the strip (a, k = q2/q1)", reproduce_atlas },
    { "dipole", "The dipole limit (Sec. 3): certified circular orbit and r(k)", reproduce_dipole },

    /* dynamics and figures */
    { "dyn-surfaces", "Surfaces of U (Figs. 2, 11)", reproduce_dyn_surfaces },
    { "dyn-portraits", "Phase portraits (Figs. 3, 13)", reproduce_dyn_portraits },
    { "dyn-hill", "Hill regions (Fig. 4)", reproduce_dyn_hill },
    { "dyn-basins", "Basins of the sources (Figs. 5, 6)", reproduce_dyn_basins },
    { "dyn-scatter", "Scattering (Figs. 7, 8)", reproduce_dyn_scatter },
    { "dyn-streamlines", "Equilibria with streamlines (Figs. 9, 12)", reproduce_dyn_streamlines },

    /* paper audit */
    { "audit", "Paper audit: the printed formulas and claims against (1.4)", reproduce_audit },

    { NULL, NULL, NULL }
};

void reproduce_path(char *buf, size_t len, const reproduce_t r, const char *name)
{
    snprintf(buf, len, "%s/%s", r->outdir, name);
}

void reproduce_add_file(reproduce_t r, const char *name, const char *description)
{
    fprintf(r->index, "- [`%s`](%s): %s\n", name, name, description);
    r->nfiles++;
}

void reproduce_add_text(reproduce_t r, const char *fmt, ...)
{
    va_list ap;
    fputc('\n', r->index);
    va_start(ap, fmt);
    vfprintf(r->index, fmt, ap);
    va_end(ap);
    fputs("\n\n", r->index);
}

void reproduce_add_figure(reproduce_t r, const char *name, const char *caption)
{
    fprintf(r->index, "\n![%s](%s)\n\n*%s*\n\n", name, name, caption);
    r->nfiles++;
}

static const char usage_text[] =
    "Usage: foilx reproduce [--out DIR] [--only NAME[,NAME...]]\n\n"
    "The main job: recomputes the paper's results (certified tables, figures, audit)\n"
    "into DIR (default ./out) and writes DIR/index.md listing every file and how long\n"
    "each part took. Each file is written whole or not at all.";

static const cli_opt opts[] = {
    { "out", "DIR", "output directory (default ./out)" },
    { "only", "NAMES", "run only these parts (comma-separated; see the index)" },
    { NULL, NULL, NULL }
};

static int selected(const char *only, const char *name)
{
    size_t n = strlen(name);
    for (const char *p = only; p != NULL && *p; )
    {
        const char *comma = strchr(p, ',');
        size_t len = comma ? (size_t) (comma - p) : strlen(p);
        if (len == n && !strncmp(p, name, n))
            return 1;
        p = comma ? comma + 1 : NULL;
    }
    return only == NULL;
}

int cmd_reproduce(int argc, char **argv)
{
    cli_t c;
    int st = cli_parse(c, "reproduce", usage_text, opts, argc, argv), failed = 0;
    if (st)
        return st == 1 ? 0 : st;
    const char *outdir = cli_str(c, "out", "out"), *only = cli_str(c, "only", NULL);
    if (only != NULL)
        for (const char *p = only; *p; )
        {
            const char *comma = strchr(p, ',');
            size_t len = comma ? (size_t) (comma - p) : strlen(p);
            int known = 0;
            for (const job *j = jobs; j->name != NULL; j++)
                known |= (strlen(j->name) == len && !strncmp(j->name, p, len));
            if (!known)
            {
                char *part = strndup(p, len);
                cli_error(c, "--only: unknown part '%s'", cli_show(part ? part : ""));
                free(part);
                return FOILX_EXIT_USAGE;
            }
            p = comma ? comma + 1 : p + len;
        }
    if (foilx_mkdir_p(outdir) != 0)
        return cli_error(c, "--out '%s': cannot create the directory (%s)", cli_show(outdir), strerror(errno));

    char *body = NULL;
    size_t body_len = 0;
    reproduce_t r;
    r->outdir = outdir;
    r->nfiles = 0;
    r->index = open_memstream(&body, &body_len);
    char timing[4096] = "";
    double total = foilx_wall_seconds();
    for (const job *j = jobs; j->name != NULL; j++)
    {
        if (!selected(only, j->name))
            continue;
        fprintf(r->index, "## %s (`%s`)\n\n", j->title, j->name);
        fprintf(stderr, "foilx reproduce: %s ...\n", j->name);
        double t0 = foilx_wall_seconds();
        int js = j->run(r);
        double dt = foilx_wall_seconds() - t0;
        fprintf(r->index, "\n");
        size_t used = strlen(timing);
        snprintf(timing + used, sizeof timing - used, "| `%s` | %.3f s | %s |\n", j->name, dt,
                 js == 0 ? "ok" : "FAILED");
        if (js != 0)
        {
            fprintf(stderr, "foilx reproduce: part '%s' failed\n", j->name);
            failed = 1;
        }
    }
    fclose(r->index);

    char path[4096];
    foilx_outfile_t o;
    snprintf(path, sizeof path, "%s/index.md", outdir);
    FILE *fp = foilx_outfile_open(o, path);
    if (fp == NULL)
    {
        free(body);
        cli_error(c, "%s: cannot be written (%s)", cli_show(path), strerror(errno));
        return 1;
    }
    fprintf(fp, "# foilx reproduce\n\n"
                "foilx %s. Parameters are exact rationals; every number marked certified is a "
                "ball proven to contain the true value.\n\n"
                "| part | time | status |\n|---|---|---|\n%s\nTotal: %.3f s.\n\n%s",
            FOILX_VERSION, timing, foilx_wall_seconds() - total, body ? body : "");
    free(body);
    if (foilx_outfile_commit(o) != 0)
        return cli_write_error(c, path);
    fprintf(stderr, "foilx reproduce: wrote %s (%d files)\n", path, r->nfiles);
    return failed ? 1 : 0;
}
