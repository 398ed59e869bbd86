/* Benchmark: median wall time per certified enumeration (poly_equilibria_solve,
   default options: 15 digits), in-process, one thread, for the paper's case
   (2.1) and for random rational parameter sets (fixed seed). Not a test.
   Usage: b_equilibria [repetitions for (2.1)] [number of random sets] [auto|resultant|closed]
   (the method, poly_equilibria_opts_struct.method; default auto). With
   closed, the random sets outside its reach count as undecided. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "output.h"
#include "poly_equilibria.h"

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *) a, y = *(const double *) b;
    return (x > y) - (x < y);
}

/* this thread's CPU time: less sensitive than wall time to a loaded machine */
static double cpu_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static double last_cpu;

static double time_one(const foilx_params_t p, const poly_equilibria_opts_t o, poly_equilibria_t r)
{
    double t = foilx_wall_seconds(), c = cpu_seconds();
    poly_equilibria_solve(r, p, o);
    last_cpu = cpu_seconds() - c;
    return foilx_wall_seconds() - t;
}

int main(int argc, char **argv)
{
    long reps = argc > 1 ? atol(argv[1]) : 200, nrand = argc > 2 ? atol(argv[2]) : 200;
    foilx_params_t p;
    poly_equilibria_t r;
    poly_equilibria_opts_t o;
    flint_rand_t st;
    double *t = malloc(sizeof(double) * (reps > nrand ? reps : nrand));
    double *c = malloc(sizeof(double) * (reps > nrand ? reps : nrand));
    foilx_params_init(p);
    poly_equilibria_init(r);
    poly_equilibria_opts_init(o);
    flint_randinit(st);
    if (argc > 3)
    {
        int m;
        for (m = 0; m < 3 && strcmp(argv[3], poly_equilibria_method_name(m)) != 0; m++)
            ;
        if (m == 3)
        {
            fprintf(stderr, "b_equilibria: unknown method '%s' (auto, resultant or closed)\n", argv[3]);
            return 2;
        }
        o->method = m;
    }
    printf("method %s\n", poly_equilibria_method_name(o->method));

    time_one(p, o, r);  /* warm-up: the first call derives the system directly, */
    time_one(p, o, r);  /* the second derives the symbolic system once */
    for (long i = 0; i < reps; i++)
    {
        t[i] = time_one(p, o, r);
        c[i] = last_cpu;
    }
    qsort(t, reps, sizeof(double), cmp_d);
    qsort(c, reps, sizeof(double), cmp_d);
    printf("(2.1) a=2 q1=5 q2=1 R=rho=m=1: %ld equilibria, status %s; wall median %.3f ms (min %.3f, "
           "max %.3f); thread CPU median %.3f ms (min %.3f) over %ld runs\n", r->n,
           r->status == POLY_CERTIFIED ? "certified" : "undecided",
           1e3 * t[reps / 2], 1e3 * t[0], 1e3 * t[reps - 1], 1e3 * c[reps / 2], 1e3 * c[0], reps);

    long und = 0, total = 0;
    for (long i = 0; i < nrand; i++)
    {
        fmpq_set_si(p->a, 1 + n_randint(st, 60), 1 + n_randint(st, 12));
        do {
            fmpq_set_si(p->q1, (slong) n_randint(st, 21) - 10, 1 + n_randint(st, 4));
            fmpq_set_si(p->q2, (slong) n_randint(st, 21) - 10, 1 + n_randint(st, 4));
        } while (fmpq_is_zero(p->q1) && fmpq_is_zero(p->q2));
        fmpq_set_si(p->R, 1 + n_randint(st, 6), 1 + n_randint(st, 6));
        fmpq_set_si(p->rho, 1 + n_randint(st, 5), 1 + n_randint(st, 3));
        fmpq_set_si(p->m, n_randint(st, 5), 1);
        t[i] = time_one(p, o, r);
        c[i] = last_cpu;
        und += r->status != POLY_CERTIFIED;
        total += r->n;
    }
    qsort(t, nrand, sizeof(double), cmp_d);
    qsort(c, nrand, sizeof(double), cmp_d);
    if (nrand > 0)   /* no figures to report otherwise */
        printf("random rational sets (seed fixed): %ld sets, %ld equilibria, %ld undecided; wall median %.3f ms "
               "(90%% %.3f, max %.3f); thread CPU median %.3f ms (90%% %.3f)\n", nrand, total, und,
               1e3 * t[nrand / 2], 1e3 * t[(9 * nrand) / 10], 1e3 * t[nrand - 1], 1e3 * c[nrand / 2],
               1e3 * c[(9 * nrand) / 10]);
    free(t);
    free(c);
    poly_equilibria_clear(r);
    foilx_params_clear(p);
    flint_randclear(st);
    flint_cleanup();
    return 0;
}
