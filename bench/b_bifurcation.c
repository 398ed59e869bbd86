/* Benchmark: the certified bifurcation table (critical polynomials, isolation,
   certified counts at every witness incl. the core's enumeration) for
   q1 = q2 = 1 and (q1, q2) = (5, 1), R = 1, a in (0, 5). Prints the median
   and the maximum of N runs (default 5; argv[1]). Budgets: 10 s and 60 s. */
#include <stdio.h>
#include <stdlib.h>
#include "cont_bif.h"
#include "output.h"

static int cmp(const void *a, const void *b)
{
    double x = *(const double *) a, y = *(const double *) b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    int n = argc > 1 ? atoi(argv[1]) : 5;
    const char *cases[2][2] = { { "1", "1" }, { "5", "1" } };
    const double budget[2] = { 10, 60 };
    int fail = 0;
    if (n < 1 || n > 1000)
        n = 5;
    for (int c = 0; c < 2; c++)
    {
        double *t = malloc(n * sizeof(double));
        slong ncrit = 0, ncell = 0;
        int status = 0;
        for (int i = 0; i < n; i++)
        {
            foilx_params_t p;
            bif_table_t T;
            bif_opts_t o;
            foilx_params_init(p);
            foilx_params_set_str(p, "q1", cases[c][0]);
            foilx_params_set_str(p, "q2", cases[c][1]);
            bif_opts_init(o);
            o->hi_inf = 0;   /* the range (0, 5) of the figures below */
            bif_table_init(T);
            double t0 = foilx_wall_seconds();
            status |= bif_table_compute(T, p, o);
            t[i] = foilx_wall_seconds() - t0;
            ncrit = T->ncrit;
            ncell = T->ncell;
            bif_table_clear(T);
            bif_opts_clear(o);
            foilx_params_clear(p);
        }
        qsort(t, n, sizeof(double), cmp);
        printf("b_bifurcation q1=%s q2=%s R=1 a in (0,5): %ld critical values, %ld cells, %s; "
               "median %.3f s, max %.3f s over %d runs (budget %.0f s)\n",
               cases[c][0], cases[c][1], (long) ncrit, (long) ncell, status ? "UNDECIDED" : "certified",
               t[n / 2], t[n - 1], n, budget[c]);
        fail |= status != 0 || t[n / 2] > budget[c];
        free(t);
    }
    flint_cleanup();
    return fail;
}
