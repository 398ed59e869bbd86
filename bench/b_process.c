#define _DEFAULT_SOURCE
/* Wall time of whole foilx processes (start-up, dynamic loading, work, exit):
   median over repeated runs of `foilx equilibria` for (2.1) and of
   `foilx --version` (start-up alone). Usage: b_process [PATH_TO_FOILX] [RUNS]. */
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include "output.h"

extern char **environ;

static int cmp(const void *a, const void *b)
{
    double x = *(const double *) a, y = *(const double *) b;
    return (x > y) - (x < y);
}

/* CPU time (user + system) of the last child: less sensitive to load than wall time. */
static double last_cpu;

static double run_once(char *const argv[])
{
    struct rusage ru;
    posix_spawn_file_actions_t fa;
    pid_t pid;
    int st;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    double t0 = foilx_wall_seconds();
    if (posix_spawn(&pid, argv[0], &fa, NULL, argv, environ) != 0)
    {
        posix_spawn_file_actions_destroy(&fa);
        return -1;
    }
    wait4(pid, &st, 0, &ru);
    double dt = foilx_wall_seconds() - t0;
    last_cpu = ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec + ru.ru_stime.tv_sec + 1e-6 * ru.ru_stime.tv_usec;
    posix_spawn_file_actions_destroy(&fa);
    return (WIFEXITED(st) && WEXITSTATUS(st) == 0) ? dt : -1;
}

static void report(const char *label, char *const argv[], int runs)
{
    double *t = malloc(sizeof(double) * runs), *c = malloc(sizeof(double) * runs);
    for (int i = 0; i < runs; i++)
    {
        if ((t[i] = run_once(argv)) < 0)
        {
            printf("%s: the process failed\n", label);
            free(t);
            free(c);
            return;
        }
        c[i] = last_cpu;
    }
    qsort(t, runs, sizeof(double), cmp);
    qsort(c, runs, sizeof(double), cmp);
    printf("%-50s wall median %.2f ms (min %.2f, 90%% %.2f); CPU median %.2f ms; %d runs\n", label,
           1e3 * t[runs / 2], 1e3 * t[0], 1e3 * t[(9 * runs) / 10], 1e3 * c[runs / 2], runs);
    free(t);
    free(c);
}

int main(int argc, char **argv)
{
    char *foilx = argc > 1 ? argv[1] : "./foilx";
    int runs = argc > 2 ? atoi(argv[2]) : 100;
    if (runs < 1)
        runs = 1;
    char *version[] = { foilx, "--version", NULL };
    char *eq[] = { foilx, "equilibria", NULL };
    char *eqj[] = { foilx, "equilibria", "--format", "json", "--q1", "1", "--q2", "1", "--a", "1.4242", NULL };
    report("foilx --version (start-up only)", version, runs);
    report("foilx equilibria  ((2.1))", eq, runs);
    report("foilx equilibria --format json (q1=q2, a=1.4242)", eqj, runs);
    return 0;
}
