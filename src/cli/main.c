#include <stdio.h>
#include <errno.h>
#include <string.h>
#include <flint/flint.h>
#include <gsl/gsl_errno.h>
#include "commands.h"
#include "output.h"
#include "cli.h"

typedef struct
{
    const char *name;
    int (*run)(int argc, char **argv);
    const char *summary;
}
command;

static const command commands[] = {
    /* model */
    { "eval", cmd_eval, "certified U, grad U and Hess U at a point" },

    /* exact systems and certified equilibria */
    { "system", cmd_system, "the exact polynomial system of the equilibria, from (1.4)" },
    { "equilibria", cmd_equilibria, "every equilibrium, certified and classified, count proven" },

    /* continuation, bifurcations, dipole */
    { "continue", cmd_continue, "numerical continuation of the equilibria in a, q1 or q2 (heuristic)" },
    { "dipole", cmd_dipole, "the dipole limit: certified circular orbits, r(k)" },
    { "bifurcation", cmd_bifurcation, "certified critical values of a and counts on every interval" },
    { "diagram", cmd_diagram, "bifurcation diagram of the equilibria against a (figure)" },
    { "atlas", cmd_atlas, "equilibria over the whole parameter strip (a, k = q2/q1): curves, fibres, --query" },

    /* dynamics and figures */
    { "orbit", cmd_orbit, "one trajectory: outcome, event time, energy drift, CSV, figure" },
    { "portrait", cmd_portrait, "phase portraits: invariant line (Fig. 3), dipole (Fig. 13)" },
    { "hill", cmd_hill, "Hill regions U < E (Fig. 4)" },
    { "surface", cmd_surface, "the potential U as surface and shaded map (Figs. 2, 11)" },
    { "streamlines", cmd_streamlines, "streamlines around the foil at rest (Figs. 9, 12)" },
    { "basins", cmd_basins, "basins of the sources on the plane of initial positions (Figs. 5, 6)" },
    { "boundary", cmd_boundary, "basin boundaries as curves: bisection and continuation (heuristic)" },
    { "dimension", cmd_dimension, "box-counting dimension and uncertainty exponent of Figs. 5-7 boundaries" },
    { "periodic", cmd_periodic, "periodic orbits: Lyapunov families, Floquet multipliers (numerical)" },
    { "manifold", cmd_manifold, "the Fig. 5 separating curve as brake points of periodic orbits (numerical)" },
    { "scatter", cmd_scatter, "scattering angle and deviation against b0 (Figs. 7, 8)" },
    { "sweep", cmd_sweep, "outcome fractions across a parameter (MPI, resume, shards)" }, { "merge", cmd_merge, "the files of a sweep from its shards" },

    /* paper audit */
    { "audit", cmd_audit, "check the paper's formulas and claims against (1.4)" },

    /* main job */
    { "reproduce", cmd_reproduce, "the main job: the paper's results into ./out" },

    { NULL, NULL, NULL }
};

static void usage(FILE *fp)
{
    fprintf(fp,
            "Usage: foilx COMMAND [OPTIONS]\n\n"
            "foilx: certified equilibria, bifurcations and dynamics of a balanced circular\n"
            "foil between two fixed point sources in an ideal fluid (Artemova & Lagunov, 2025).\n\n"
            "Commands:\n");
    for (const command *c = commands; c->name != NULL; c++)
        fprintf(fp, "  %-12s %s\n", c->name, c->summary);
    fprintf(fp, "\n'foilx COMMAND --help' describes a command; 'foilx --version' prints the version.\n");
}

/* Standard output is checked like any file: a command that could not write
   it did not finish (exit 1), e.g. "foilx equilibria > /dev/full". */
static int finish(const char *name, int status)
{
    if (status != 0 && status != 1)
        return status;   /* bad input or a signal: nothing more to say */
    if (foilx_stdout_check() != 0)
    {
        fprintf(stderr, "foilx %s: standard output: write failed (%s)\n", name, strerror(errno));
        return status == 0 ? 1 : status;
    }
    return status;
}

int main(int argc, char **argv)
{
    int status = 2;
    gsl_set_error_handler_off();
    foilx_signals_install();
    if (argc < 2)
    {
        fprintf(stderr, "foilx: no command given; try 'foilx --help'\n");
        return 2;
    }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help"))
    {
        usage(stdout);
        return finish("help", 0);
    }
    if (!strcmp(argv[1], "--version"))
    {
        printf("foilx %s (FLINT %s, Arb %s)\n", FOILX_VERSION, FLINT_VERSION, arb_version);
        return finish("version", 0);
    }
    for (const command *c = commands; c->name != NULL; c++)
        if (!strcmp(argv[1], c->name))
        {
            status = c->run(argc - 1, argv + 1);
            flint_cleanup();
            return finish(c->name, status);
        }
    fprintf(stderr, "foilx: unknown command '%s'; try 'foilx --help'\n", cli_show(argv[1]));
    return 2;
}
