/* Benchmark of the public hooks of basins and scattering (notes/api.md):
   the same grid through foilx_basins_compute (1) with no hook, (2) with a
   progress callback, (3) with a runs hook that packs slices of 32 runs,
   computes them with foilx_runs_compute_packed and stores them back (what
   the command line does under mpirun, without the messages), (4) with the
   same slices computed several at once (one per thread, what --resume
   does in one process);
   the same for a scattering set. Each case REPS times, alternating; the
   medians and the ratios to (1). Results are checked equal (a wrong hook
   would show as a mismatch, not as speed).
   Usage: b_hooks [N [REPS]] (default 200, 5: an N x N Fig. 5 grid, stride 8,
   and 10 N scattering runs). Threads: OMP_NUM_THREADS. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <foilx/foilx.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int quiet(void *arg, const char *stage, long done, long total)
{
    (void) stage;
    *(long *) arg += done <= total;
    return 0;
}

static int slices32(void *arg, foilx_runs_batch *b)
{
    long n = foilx_runs_batch_size(b);
    (void) arg;
    for (long lo = 0; lo < n; lo += 32)
    {
        long hi = lo + 32 < n ? lo + 32 : n;
        void *in, *out;
        size_t inlen, outlen;
        if (foilx_runs_batch_pack(&in, &inlen, b, lo, hi) != FOILX_OK)
            return -1;
        foilx_status st = foilx_runs_compute_packed(&out, &outlen, in, inlen);
        free(in);
        if (st == FOILX_OK)
            st = foilx_runs_batch_unpack(b, lo, hi, out, outlen);
        free(out);
        if (st != FOILX_OK)
            return -1;
    }
    return 0;
}

/* The same slices, several at once (one per OpenMP thread, what the
   command line's --resume does in one process, src/cli/par_runs.c): the
   batch is packed from and stored into under a lock (one thread at a time
   may touch a batch); the library's region nested in each compute runs on
   one thread. (No progress callback here: with one, the stores belong on
   the calling thread, as par_runs.c does.) */
static int slices32_par(void *arg, foilx_runs_batch *b)
{
    long n = foilx_runs_batch_size(b), ns = (n + 31) / 32;
    int bad = 0;
    (void) arg;
#pragma omp parallel for schedule(dynamic, 1)
    for (long k = 0; k < ns; k++)
    {
        long lo = 32 * k, hi = lo + 32 < n ? lo + 32 : n;
        void *in = NULL, *out = NULL;
        size_t inlen = 0, outlen = 0;
        foilx_status st;
#pragma omp critical(b_hooks_batch)
        st = foilx_runs_batch_pack(&in, &inlen, b, lo, hi);
        if (st == FOILX_OK)
            st = foilx_runs_compute_packed(&out, &outlen, in, inlen);
        free(in);
        if (st == FOILX_OK)
        {
#pragma omp critical(b_hooks_batch)
            st = foilx_runs_batch_unpack(b, lo, hi, out, outlen);
        }
        free(out);
        if (st != FOILX_OK)
        {
#pragma omp atomic write
            bad = 1;
        }
    }
    return bad ? -1 : 0;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *) a, y = *(const double *) b;
    return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
    int N = argc > 1 ? atoi(argv[1]) : 200, reps = argc > 2 ? atoi(argv[2]) : 5;
    if (N < 8 || N > 2000 || reps < 1 || reps > 50)
    {
        fprintf(stderr, "b_hooks: N in 8..2000, REPS in 1..50\n");
        return 2;
    }
    foilx_params *p = foilx_params_new();
    char msg[256];
    double tb[4][50], ts[4][50];
    long calls = 0, ntraj = 0;
    foilx_basins_t ref;
    foilx_scatter_t sref;
    foilx_basins_init(ref);
    foilx_scatter_init(sref);
    foilx_dyn_opts_t o;
    foilx_dyn_opts_init(o);
    o->r_far = 300;
    o->tmax = 2000;
    int bad = 0;
    for (int r = 0; r < reps; r++)
        for (int c = 0; c < 4; c++)
        {
            foilx_basins_opts_t bo;
            foilx_basins_opts_init(bo);
            bo->nx = bo->ny = N;
            bo->progress = c == 1 ? quiet : NULL;
            bo->progress_arg = &calls;
            bo->runs = c == 2 ? slices32 : c == 3 ? slices32_par : NULL;
            foilx_basins_t B;
            foilx_basins_init(B);
            double t0 = now();
            if (foilx_basins_compute(B, p, NULL, bo, msg, sizeof msg) != FOILX_OK)
                bad = 1;
            tb[c][r] = now() - t0;
            if (ref->label == NULL)
            {
                foilx_basins_clear(ref);
                memcpy(ref, B, sizeof ref);
                ntraj = B->ntraj;
            }
            else
            {
                bad |= memcmp(ref->label, B->label, (size_t) N * N) != 0 || ref->nsteps != B->nsteps;
                foilx_basins_clear(B);
            }
            foilx_scatter_opts_t so;
            foilx_scatter_opts_init(so);
            so->n = 10L * N;
            so->progress = bo->progress;
            so->progress_arg = &calls;
            so->runs = bo->runs;
            foilx_scatter_t S;
            foilx_scatter_init(S);
            t0 = now();
            if (foilx_scatter_compute(S, p, o, so, msg, sizeof msg) != FOILX_OK)
                bad = 1;
            ts[c][r] = now() - t0;
            if (sref->b0 == NULL)
                memcpy(sref, S, sizeof sref);
            else
            {
                bad |= memcmp(sref->outcome, S->outcome, (size_t) S->n) != 0 || sref->nsteps != S->nsteps;
                foilx_scatter_clear(S);
            }
        }
    const char *name[4] = { "no hook", "progress", "runs hook, slices of 32", "slices of 32, one per thread" };
    printf("b_hooks: basins %d x %d (stride 8, %ld trajectories), scatter %ld runs, %d repetitions (median)\n", N, N,
           ntraj, 10L * N, reps);
    double mb0 = 0, ms0 = 0;
    for (int c = 0; c < 4; c++)
    {
        qsort(tb[c], reps, sizeof(double), cmp_d);
        qsort(ts[c], reps, sizeof(double), cmp_d);
        double mb = tb[c][reps / 2], ms = ts[c][reps / 2];
        if (c == 0)
        {
            mb0 = mb;
            ms0 = ms;
        }
        printf("  %-30s basins %.3f s (x%.3f)   scatter %.3f s (x%.3f)\n", name[c], mb, mb / mb0, ms, ms / ms0);
    }
    printf("  results equal in every case: %s (%ld progress calls)\n", bad ? "NO" : "yes", calls);
    foilx_basins_clear(ref);
    foilx_scatter_clear(sref);
    foilx_params_free(p);
    return bad;
}
