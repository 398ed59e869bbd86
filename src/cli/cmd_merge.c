/* foilx merge: the files of a sweep from the partial files of its shards
   (foilx sweep --shard I/N --part FILE): the same files as the run without
   shards. The sweep's options are read from the parts (their spec line);
   the bisection steps, which need every grid value, are computed here. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "sweep_cmd.h"
#include "sweep_run.h"

static const char usage_text[] =
    "Usage: foilx merge [--csv FILE] [--json FILE] [--out FIG] [--no-progress] PART...\n\n"
    "Completes a sweep from the partial files of all its shards (foilx sweep --shard I/N\n"
    "--part FILE, the same options otherwise): checks that they come from the same options\n"
    "and that every shard is there once, computes the bisection steps (which need every\n"
    "grid value; under mpirun across the ranks) and writes the files of foilx sweep,\n"
    "identical to those of the run without shards.\n";

static int merr_line(const char *fmt, const char *a, int usage)
{
    fprintf(stderr, "foilx merge: ");
    fprintf(stderr, fmt, cli_show(a));
    fputs(usage ? "; try 'foilx merge --help'\n" : "\n", stderr);
    return 2;
}
#define merr(fmt, a) merr_line(fmt, a, 0)
#define merr_usage(fmt, a) merr_line(fmt, a, 1)

int cmd_merge(int argc, char **argv)
{
    const char *outs[3] = { NULL, NULL, NULL }, *names[3] = { "--csv", "--json", "--out" };
    int noprog = 0, nparts = 0, rank, size, status;
    char **parts = calloc(argc > 0 ? argc : 1, sizeof(char *));
    if (parts == NULL)
        return 1;
    sweep_mpi_start(&argc, &argv, &rank, &size);
    for (int i = 1; i < argc; i++)
    {
        int k;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h"))
        {
            fputs(usage_text, stdout);
            status = 0;
            goto done;
        }
        for (k = 0; k < 3; k++)
            if (!strcmp(argv[i], names[k]))
                break;
        if (k < 3)
        {
            if (i + 1 >= argc)
            {
                status = merr_usage("%s needs a value", names[k]);
                goto done;
            }
            outs[k] = argv[++i];
        }
        else if (!strcmp(argv[i], "--no-progress"))
            noprog = 1;
        else if (!strncmp(argv[i], "--", 2))
        {
            status = merr_usage("unknown option '%s'", argv[i]);
            goto done;
        }
        else
            parts[nparts++] = argv[i];
    }
    if (nparts == 0)
    {
        status = merr_usage("no partial files given (%s PART...)", "foilx merge");
        goto done;
    }
    /* The spec of the first part: the sweep's options, tab-separated. */
    FILE *fp = fopen(parts[0], "rb");
    if (fp == NULL)
    {
        status = merr("%s: cannot be read", parts[0]);
        goto done;
    }
    static char line[65536];
    char *spec = NULL;
    if (fgets(line, sizeof line, fp) != NULL && !strcmp(line, "FOILX-SWEEP-UNITS 1\n")
        && fgets(line, sizeof line, fp) != NULL && !strncmp(line, "spec\t", 5)
        && line[strlen(line) - 1] == '\n')
    {
        line[strlen(line) - 1] = '\0';
        spec = line + 5;
    }
    fclose(fp);
    if (spec == NULL)
    {
        status = merr("%s: not a partial file of foilx sweep --shard", parts[0]);
        goto done;
    }
    /* argv: "sweep", the spec's tokens, the output options. */
    int ntok = 1;
    for (const char *s = spec; *s; s++)
        ntok += *s == '\t';
    char **av = calloc(ntok + 9, sizeof(char *));
    if (av == NULL)
    {
        status = 1;
        goto done;
    }
    int ac = 0;
    av[ac++] = "sweep";
    for (char *tok = strtok(spec, "\t"); tok != NULL; tok = strtok(NULL, "\t"))
        av[ac++] = tok;
    for (int k = 0; k < 3; k++)
        if (outs[k] != NULL)
        {
            av[ac++] = (char *) names[k] + 0;
            av[ac++] = (char *) outs[k];
        }
    if (noprog)
        av[ac++] = "--no-progress";
    av[ac] = NULL;
    status = sweep_core(ac, av, parts, nparts, rank, size);
    free(av);
done:
    sweep_mpi_end();
    free(parts);
    return status;
}
