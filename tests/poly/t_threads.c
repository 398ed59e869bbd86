/* Threads (issue 9, item 1): any thread may solve concurrently with others
   and call flint_cleanup() when it exits, as FLINT asks of threads.

   The process-wide data of the library (the symbolic system that
   poly_system_init_params_fast and bif_system_init specialise) must survive
   any thread's cleanup. Each round starts NWORK worker threads with
   staggered workloads (so that some exit, calling flint_cleanup(), while
   others are still solving) and, meanwhile, short-lived threads that make
   one solve each, their first and last, and exit the same way. Every solve
   must be certified with the known count. The very first solve of the
   process is made in a thread (round 0). bif_system_init (continuation)
   reads the same shared symbolic system (poly_system_symbolic_shared).

   Before the fix (a per-thread FLINT cleanup freeing the shared cache of
   whichever thread built it) this test failed in most runs: certified
   results with 1 or 5 equilibria instead of 3, or a crash. */
#include <pthread.h>
#include <stdio.h>
#include <string.h>
#include <flint/flint.h>
#include "harness.h"
#include "params.h"
#include "poly_equilibria.h"
#include "poly_system.h"

typedef struct { const char *a, *q1, *q2, *R; slong count; } job;

/* a = 3.01 .. 3.11 (step 0.01), q1 = 5, q2 = 1: three equilibria (issue 9);
   and a few others with their certified counts. */
static const job jobs[] = {
    { "3.01", "5", "1", "1", 3 }, { "3.02", "5", "1", "1", 3 }, { "3.03", "5", "1", "1", 3 },
    { "3.04", "5", "1", "1", 3 }, { "3.05", "5", "1", "1", 3 }, { "3.06", "5", "1", "1", 3 },
    { "3.07", "5", "1", "1", 3 }, { "3.08", "5", "1", "1", 3 }, { "3.09", "5", "1", "1", 3 },
    { "3.10", "5", "1", "1", 3 }, { "3.11", "5", "1", "1", 3 },
    { "2", "5", "1", "1", 3 }, { "3", "1", "1", "1", 3 }, { "5/2", "3", "2", "1", 3 },
    { "3/2", "1", "-1", "1", 1 }, { "2", "5", "1", "1/2", 3 },
};
#define NJOBS ((slong) (sizeof jobs / sizeof jobs[0]))
#define NWORK 4
#define NSHORT 4

typedef struct
{
    slong first, nsolve;     /* jobs first, first+1, ... (mod NJOBS) */
    int cmp;                 /* also compare the fast and direct systems once */
    slong bad;               /* solves not certified or with a wrong count */
    char msg[256];           /* the first of them */
}
work;

static void set_job(foilx_params_t p, const job *j)
{
    foilx_params_set_str(p, "a", j->a);
    foilx_params_set_str(p, "q1", j->q1);
    foilx_params_set_str(p, "q2", j->q2);
    foilx_params_set_str(p, "R", j->R);
}

static void *run(void *arg)
{
    work *w = arg;
    foilx_params_t p;
    poly_equilibria_t r;
    poly_equilibria_opts_t o;
    foilx_params_init(p);
    poly_equilibria_init(r);
    poly_equilibria_opts_init(o);
    for (slong i = 0; i < w->nsolve; i++)
    {
        const job *j = jobs + (w->first + i) % NJOBS;
        set_job(p, j);
        /* the first solve of each thread by the resultant core (it reads the
           shared symbolic system), then the core and the closed path in turn */
        o->method = i == 0 || (w->first + i) % 2 ? POLY_EQUILIBRIA_METHOD_RESULTANT : POLY_EQUILIBRIA_METHOD_AUTO;
        poly_equilibria_solve(r, p, o);
        if (r->status != POLY_CERTIFIED || r->n != j->count)
        {
            if (w->bad++ == 0)
                snprintf(w->msg, sizeof w->msg, "a=%s q1=%s q2=%s R=%s: status %d, %ld equilibria (expected %ld)",
                         j->a, j->q1, j->q2, j->R, r->status, (long) r->n, (long) j->count);
        }
        if (w->cmp && i == 0)
        {
            /* the fast constructor against the direct derivation */
            poly_system_t F, D;
            poly_system_init_params_fast(F, p);
            poly_system_init_params(D, p);
            if ((!fmpq_mpoly_equal(F->px, D->px, D->ctx) || !fmpq_mpoly_equal(F->py, D->py, D->ctx)
                 || !fmpq_mpoly_equal(F->den, D->den, D->ctx)) && w->bad++ == 0)
                snprintf(w->msg, sizeof w->msg, "fast system differs from the direct one: a=%s", j->a);
            poly_system_clear(F);
            poly_system_clear(D);
        }
    }
    poly_equilibria_clear(r);
    foilx_params_clear(p);
    flint_cleanup();   /* what FLINT asks of a thread before it exits */
    return NULL;
}

int main(void)
{
    slong rounds = TEST_ITERS(6), bad = 0, solves = 0;
    for (slong round = 0; round < rounds; round++)
    {
        pthread_t th[NWORK + NSHORT];
        work w[NWORK + NSHORT];
        memset(w, 0, sizeof w);
        for (int k = 0; k < NWORK; k++)
        {
            w[k].first = 3 * k + round;
            w[k].nsolve = 2 + 5 * k;    /* staggered: the workers exit one after another */
            w[k].cmp = (k == 1);
            if (pthread_create(th + k, NULL, run, w + k) != 0)
                flint_abort();
        }
        /* one solve each (the first and last of its thread), while the workers run */
        for (int k = NWORK; k < NWORK + NSHORT; k++)
        {
            w[k].first = 5 * k + round;
            w[k].nsolve = 1;
            if (pthread_create(th + k, NULL, run, w + k) != 0)
                flint_abort();
            if (k % 2)
                pthread_join(th[k], NULL);
        }
        for (int k = 0; k < NWORK + NSHORT; k++)
            if (k < NWORK || k % 2 == 0)
                pthread_join(th[k], NULL);
        for (int k = 0; k < NWORK + NSHORT; k++)
        {
            solves += w[k].nsolve;
            bad += w[k].bad;
            TEST_CHECK(w[k].bad == 0, "round %ld thread %d: %ld bad of %ld; first: %s", (long) round, k,
                       (long) w[k].bad, (long) w[k].nsolve, w[k].msg);
        }
    }
    printf("t_threads: %ld rounds, %ld solves in threads, %ld wrong\n", (long) rounds, (long) solves, (long) bad);

    /* the main thread after all that: still right */
    {
        foilx_params_t p;
        poly_equilibria_t r;
        poly_equilibria_opts_t o;
        foilx_params_init(p);
        poly_equilibria_init(r);
        poly_equilibria_opts_init(o);
        for (slong i = 0; i < NJOBS; i++)
        {
            set_job(p, jobs + i);
            poly_equilibria_solve(r, p, o);
            TEST_CHECK(r->status == POLY_CERTIFIED && r->n == jobs[i].count, "main thread, a=%s: %ld",
                       jobs[i].a, (long) r->n);
        }
        poly_equilibria_clear(r);
        foilx_params_clear(p);
    }
    return foilx_test_finish("t_threads");
}
