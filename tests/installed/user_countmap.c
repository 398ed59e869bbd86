/* A user's program (issue 13): an N x N map of the certified number of
   equilibria over (a, q2/q1), a = 4 (i + 1)/N in (0, 4], q2/q1 = (2j - N)/N
   in [-1, 1), on T threads with a reusable solver each. Parameters from
   integers only. Prints the histogram of counts and a checksum, which must
   not depend on T; checks the mirror invariant count(q1, q2) = count(q2, q1)
   on the diagonal. Usage: user_countmap [N [T]] (default 200 2). Valid C11
   and C++. Exit 0 when every cell is certified. */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <foilx/foilx.h>

typedef struct
{
    int N, T, id;
    int *count;          /* count[i * N + j], -1 when not certified */
    int mirror_bad;
}
work;

static void *rows(void *arg)
{
    work *w = (work *) arg;
    foilx_solver_t s;
    foilx_equilibria_t res;
    foilx_params *p = foilx_params_new();
    foilx_equilibria_init(res);
    if (p == NULL || foilx_solver_init(s, NULL) != FOILX_OK)
    {
        for (int i = w->id; i < w->N; i += w->T)
            for (int j = 0; j < w->N; j++)
                w->count[i * w->N + j] = -1;
        foilx_params_free(p);
        return NULL;
    }
    for (int i = w->id; i < w->N; i += w->T)
    {
        foilx_params_set_si(p, "a", 4L * (i + 1), w->N);
        for (int j = 0; j < w->N; j++)
        {
            foilx_params_set_si(p, "q1", w->N, 1);
            foilx_params_set_si(p, "q2", 2L * j - w->N, 1);
            w->count[i * w->N + j] = foilx_solver_solve(res, s, p) == FOILX_OK ? (int) res->n : -1;
        }
        /* swapping the sources mirrors x -> -x: the same count */
        int j = (i * 7) % w->N;
        if (2 * j - w->N != 0)
        {
            foilx_params_set_si(p, "q1", 2L * j - w->N, 1);
            foilx_params_set_si(p, "q2", w->N, 1);
            if (foilx_solver_solve(res, s, p) != FOILX_OK || (int) res->n != w->count[i * w->N + j])
                w->mirror_bad++;
        }
    }
    foilx_equilibria_clear(res);
    foilx_solver_clear(s);
    foilx_params_free(p);
    flint_cleanup();   /* this thread's FLINT caches */
    return NULL;
}

int main(int argc, char **argv)
{
    int N = argc > 1 ? atoi(argv[1]) : 200, T = argc > 2 ? atoi(argv[2]) : 2;
    if (N < 1 || N > 2000 || T < 1 || T > 64)
    {
        fprintf(stderr, "usage: user_countmap [N (1..2000) [T (1..64)]]\n");
        return 2;
    }
    int *count = (int *) malloc((size_t) N * N * sizeof *count);
    work *w = (work *) calloc((size_t) T, sizeof *w);
    pthread_t *th = (pthread_t *) malloc((size_t) T * sizeof *th);
    if (count == NULL || w == NULL || th == NULL)
        return 1;
    for (int t = 0; t < T; t++)
    {
        w[t].N = N; w[t].T = T; w[t].id = t; w[t].count = count;
        pthread_create(th + t, NULL, rows, w + t);
    }
    long hist[32] = { 0 }, undecided = 0, mirror_bad = 0;
    unsigned long sum = 0;
    for (int t = 0; t < T; t++)
    {
        pthread_join(th[t], NULL);
        mirror_bad += w[t].mirror_bad;
    }
    for (long k = 0; k < (long) N * N; k++)
    {
        if (count[k] < 0)
            undecided++;
        else
            hist[count[k] < 31 ? count[k] : 31]++;
        sum = sum * 31 + (unsigned long) (count[k] + 1);
    }
    printf("%d x %d map: %ld cells not certified, mirror check failures: %ld\n", N, N, undecided, mirror_bad);
    for (int c = 0; c < 32; c++)
        if (hist[c])
            printf("  %2d equilibria: %ld cells\n", c, hist[c]);
    printf("checksum %lx\n", sum);
    free(count); free(w); free(th);
    flint_cleanup();
    return undecided == 0 && mirror_bad == 0 ? 0 : 1;
}
