#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "dyn_basins.h"
#include "output.h"

void dyn_basins_opts_init(dyn_basins_opts_t bo)
{
    bo->nx = bo->ny = 200;
    bo->xlo = -5; bo->xhi = 5; bo->ylo = -4; bo->yhi = 4;
    bo->init = DYN_INIT_REST;
    bo->V = 1;
    bo->stride = 8;
    bo->halo = 1;
    bo->symmetry = 1;
    bo->early = 1;
    bo->progress = NULL;
    bo->progress_data = NULL;
    bo->runs = NULL;
    bo->runs_data = NULL;
}

int dyn_basins_opts_validate(const dyn_basins_opts_t bo, char *msg, size_t len)
{
    if (bo->nx < 1 || bo->ny < 1)
        snprintf(msg, len, "empty grid %d x %d (need at least 1 x 1)", bo->nx, bo->ny);
    else if ((double) bo->nx * bo->ny > 1e8)
        snprintf(msg, len, "grid %d x %d is too large (at most 10^8 pixels)", bo->nx, bo->ny);
    else if (!(bo->xhi > bo->xlo) || !(bo->yhi > bo->ylo))
        snprintf(msg, len, "empty region [%g, %g] x [%g, %g]", bo->xlo, bo->xhi, bo->ylo, bo->yhi);
    else if (bo->stride < 1 || (bo->stride & (bo->stride - 1)) != 0 || bo->stride > 1024)
        snprintf(msg, len, "coarse stride %d must be a power of 2 in [1, 1024]", bo->stride);
    else if (bo->init == DYN_INIT_AIMED && !(bo->V >= 0 && isfinite(bo->V)))
        snprintf(msg, len, "speed V %g must be finite and >= 0", bo->V);
    else
        return 1;
    return 0;
}

double dyn_basins_x(const dyn_basins_opts_t bo, int i)
{
    return bo->xlo + (i + 0.5) * (bo->xhi - bo->xlo) / bo->nx;
}

double dyn_basins_y(const dyn_basins_opts_t bo, int j)
{
    return bo->ylo + (j + 0.5) * (bo->yhi - bo->ylo) / bo->ny;
}

void dyn_basins_initial(double *s, const model_d_t M, const dyn_basins_opts_t bo, int i, int j)
{
    s[0] = dyn_basins_x(bo, i);
    s[1] = dyn_basins_y(bo, j);
    s[2] = s[3] = 0;
    if (bo->init == DYN_INIT_AIMED)
    {
        double phi = atan2(s[1], s[0]);
        s[2] = -bo->V * M->mu * cos(phi);
        s[3] = -bo->V * M->mu * sin(phi);
    }
}

void dyn_basins_init(dyn_basins_t B)
{
    memset(B, 0, sizeof *B);
}

void dyn_basins_clear(dyn_basins_t B)
{
    free(B->label);
    free(B->time);
    free(B->integrated);
    memset(B, 0, sizeof *B);
}

/* Largest lattice index <= i at stride s (lattice: 0, s, 2s, ..., and n-1). */
static int lat_lo(int i, int s) { return (i / s) * s; }
static int lat_hi(int i, int s, int n) { int h = ((i + s - 1) / s) * s; return h > n - 1 ? n - 1 : h; }
static int on_lattice(int i, int s, int n) { return i % s == 0 || i == n - 1; }

typedef struct
{
    int *i, *j;
    long n, alloc;
}
nodelist;

static int nodelist_push(nodelist *L, int i, int j)
{
    if (L->n == L->alloc)
    {
        long na = L->alloc ? 2 * L->alloc : 4096;
        int *ni = realloc(L->i, na * sizeof(int)), *nj;
        if (ni == NULL)
            return -1;
        L->i = ni;
        nj = realloc(L->j, na * sizeof(int));
        if (nj == NULL)
            return -1;
        L->j = nj;
        L->alloc = na;
    }
    L->i[L->n] = i;
    L->j[L->n] = j;
    L->n++;
    return 0;
}

/* nonzero: stop */
static int progress(const dyn_basins_opts_struct *bo, long done, long total, int level)
{
    char stage[40];
    snprintf(stage, sizeof stage, "basins, stride %d", level);
    return bo->progress(bo->progress_data, stage, done, total);
}

/* The nodes of one level through bo->runs: the same labels, times and sums
   as the loop of dyn_basins_compute (each from dyn_integrator_run alone). */
static int runs_level(dyn_basins_t B, const nodelist *L, int level, const model_d_t M, const dyn_opts_struct *ow,
                      const dyn_basins_opts_struct *bo, long *ntraj, long *nsteps, long *nearly,
                      double *max_drift)
{
    long n = L->n;
    if (n == 0)
        return 0;
    double *s = malloc(4 * n * sizeof(double));
    dyn_result_struct *res = calloc(n, sizeof *res);
    int st = s == NULL || res == NULL ? -1 : 0;
    for (long q = 0; q < n && st == 0; q++)
        dyn_basins_initial(s + 4 * q, M, bo, L->i[q], L->j[q]);
    /* the level starts (progress gets its stage; then it is runs' job) */
    if (st == 0 && bo->progress && progress(bo, 0, n, level) != 0)
        st = -2;
    if (st == 0)
        st = bo->runs(bo->runs_data, res, M, ow, s, n);
    if (st != 0 && st != -2)
        st = -1;
    for (long q = 0; q < n && st == 0; q++)
    {
        long k = (long) L->j[q] * bo->nx + L->i[q];
        const dyn_result_struct *r = res + q;
        B->label[k] = (unsigned char) r->outcome;
        B->time[k] = (float) dyn_result_time(r);
        B->integrated[k] = r->early ? 2 : 1;
        *nearly += r->early;
        (*ntraj)++;
        *nsteps += r->nsteps;
        if (r->drift > *max_drift)
            *max_drift = r->drift;
    }
    free(s);
    free(res);
    return st;
}

int dyn_basins_compute(dyn_basins_t B, const model_d_t M, const dyn_opts_t o,
                       const dyn_basins_opts_t bo)
{
    char msg[256];
    double t0 = foilx_wall_seconds();
    dyn_basins_clear(B);
    if (!dyn_basins_opts_validate(bo, msg, sizeof msg) || !dyn_opts_validate(o, msg, sizeof msg))
        return -1;
    const int nx = bo->nx, ny = bo->ny;
    const long N = (long) nx * ny;
    B->nx = nx;
    B->ny = ny;
    B->label = malloc(N);
    B->time = malloc(N * sizeof(float));
    B->integrated = calloc(N, 1);
    if (B->label == NULL || B->time == NULL || B->integrated == NULL)
    {
        dyn_basins_clear(B);
        return -1;
    }
    memset(B->label, DYN_LABEL_UNKNOWN, N);
    for (long k = 0; k < N; k++)
        B->time[k] = NAN;

    /* Mirror symmetry: rows j and ny-1-j are mirror images when ylo = -yhi. */
    int sym = bo->symmetry && fabs(bo->ylo + bo->yhi) <= 1e-12 * (bo->yhi - bo->ylo);
    int j0 = sym ? ny / 2 : 0;  /* first row computed */
    int nr = ny - j0;           /* rows in the computed band */
    /* For q1 = q2, x -> -x maps U to itself and swaps the sources: columns i
       and nx-1-i carry swapped labels when xlo = -xhi. */
    int xsym = bo->symmetry && M->q1 == M->q2 && fabs(bo->xlo + bo->xhi) <= 1e-12 * (bo->xhi - bo->xlo);
    int i0 = xsym ? nx / 2 : 0; /* first column computed */
    int nc = nx - i0;           /* columns in the computed band */

    /* Capture annuli for the largest initial energy of the grid. */
    dyn_opts_struct ow = *o;
    memset(&B->early, 0, sizeof B->early);
    if (bo->early)
    {
        double Emax = -HUGE_VAL, s0[4];
        for (int j = j0; j < ny; j++)
            for (int i = 0; i < nx; i++)
            {
                dyn_basins_initial(s0, M, bo, i, j);
                if (model_d_in_domain(M, s0[0], s0[1]))
                    Emax = fmax(Emax, model_d_hamiltonian(M, s0));
            }
        if (isfinite(Emax))
        {
            foilx_params_t pp;
            dyn_early_params(pp, M);
            dyn_early_certify(&B->early, pp, Emax, o->contact_gap, 64);
            foilx_params_clear(pp);
            if (B->early.ok[0] || B->early.ok[1])
                ow.early = &B->early;
        }
    }

    int nthreads = 1;
#ifdef _OPENMP
    nthreads = omp_get_max_threads();
#endif
    dyn_integrator_struct *I = calloc(nthreads, sizeof(dyn_integrator_struct));
    if (I == NULL)
    {
        dyn_basins_clear(B);
        return -1;
    }
    int bad = 0;
    for (int t = 0; t < nthreads; t++)
        if (dyn_integrator_init(I + t, M, &ow) != 0)
            bad = 1;
    nodelist L = { NULL, 0, 0, 0 };
    long ntraj = 0, nsteps = 0, done = 0, nearly = 0;
    double max_drift = 0;
    int status = bad ? -1 : 0;

    for (int s = bo->stride; s >= 1 && status == 0; s /= 2)
    {
        L.n = 0;
        /* Nodes new at this level (on lattice s, not on lattice 2s). */
        for (int jr = 0; jr < nr && status == 0; jr++)
        {
            if (!on_lattice(jr, s, nr))
                continue;
            for (int ic = 0; ic < nc; ic++)
            {
                if (!on_lattice(ic, s, nc))
                    continue;
                int i = i0 + ic;
                int j = j0 + jr;
                long k = (long) j * nx + i;
                if (B->label[k] != DYN_LABEL_UNKNOWN)
                    continue;
                double x = dyn_basins_x(bo, i), y = dyn_basins_y(bo, j);
                if (!model_d_in_domain(M, x, y))
                {
                    B->label[k] = DYN_LABEL_FORBIDDEN;
                    continue;
                }
                if (s < bo->stride)
                {
                    /* The enclosing cell of lattice 2s (widened by the halo). */
                    int S = 2 * s, h = bo->halo ? S : 0;
                    int ia = lat_lo(ic, S) - h, ib = lat_hi(ic, S, nc) + h;
                    int ja = lat_lo(jr, S) - h, jb = lat_hi(jr, S, nr) + h;
                    if (ia < 0) ia = 0;
                    if (ja < 0) ja = 0;
                    if (ib > nc - 1) ib = nc - 1;
                    if (jb > nr - 1) jb = nr - 1;
                    int lab = -1, same = 1;
                    for (int jj = ja; jj <= jb && same; jj++)
                    {
                        if (!on_lattice(jj, S, nr))
                            continue;
                        for (int ii = ia; ii <= ib; ii++)
                        {
                            if (!on_lattice(ii, S, nc))
                                continue;
                            int l = B->label[(long) (j0 + jj) * nx + i0 + ii];
                            if (l > DYN_ESCAPES || (lab >= 0 && l != lab))
                            {
                                same = 0;
                                break;
                            }
                            lab = l;
                        }
                    }
                    if (same && lab >= 0)
                    {
                        B->label[k] = (unsigned char) lab;
                        continue;
                    }
                }
                if (nodelist_push(&L, i, j) != 0)
                    status = -1;
            }
        }
        if (status != 0)
            break;
        long n = L.n;
        if (bo->runs != NULL)
        {
            status = runs_level(B, &L, s, M, &ow, bo, &ntraj, &nsteps, &nearly, &max_drift);
            continue;
        }
        int stop = 0;
        done = 0;   /* progress counts the runs of this level */
#pragma omp parallel for schedule(dynamic, 8) reduction(+:ntraj, nsteps, nearly) reduction(max:max_drift)
        for (long q = 0; q < n; q++)
        {
            int tid = 0;
#ifdef _OPENMP
            tid = omp_get_thread_num();
#endif
            double s0[4];
            dyn_result_t r;
            int stopped;
#pragma omp atomic read
            stopped = stop;
            if (stopped)
                continue;
            int i = L.i[q], j = L.j[q];
            long k = (long) j * nx + i;
            dyn_basins_initial(s0, M, bo, i, j);
            dyn_integrator_run(r, I + tid, s0, NULL, NULL);
            B->label[k] = (unsigned char) r->outcome;
            B->time[k] = (float) dyn_result_time(r);
            B->integrated[k] = r->early ? 2 : 1;
            nearly += r->early;
            ntraj++;
            nsteps += r->nsteps;
            if (r->drift > max_drift)
                max_drift = r->drift;
            if (bo->progress)
            {
                long d;
#pragma omp atomic capture
                d = ++done;
                if (tid == 0 && (d & 63) == 0 && progress(bo, d, n, s) != 0)
                {
#pragma omp atomic write
                    stop = 1;
                }
            }
        }
        if (stop || (bo->progress && progress(bo, n, n, s) != 0))
            status = -2;
    }
    for (int t = 0; t < nthreads; t++)
        dyn_integrator_clear(I + t);
    free(I);
    free(L.i);
    free(L.j);
    if (status != 0)
    {
        dyn_basins_clear(B);
        return status == -2 ? -2 : -1;
    }
    /* Mirror the computed columns (x -> -x, left <-> right), then the rows. */
    if (xsym)
        for (int j = j0; j < ny; j++)
            for (int i = 0; i < i0; i++)
            {
                long k = (long) j * nx + i, km = (long) j * nx + (nx - 1 - i);
                int l = B->label[km];
                B->label[k] = l == DYN_FALLS_LEFT ? DYN_FALLS_RIGHT : l == DYN_FALLS_RIGHT ? DYN_FALLS_LEFT : l;
                B->time[k] = B->time[km];
                B->integrated[k] = B->integrated[km];
            }
    /* Mirror the computed band into the other half. */
    if (sym)
        for (int j = 0; j < j0; j++)
        {
            int jm = ny - 1 - j;
            memcpy(B->label + (long) j * nx, B->label + (long) jm * nx, nx);
            memcpy(B->time + (long) j * nx, B->time + (long) jm * nx, nx * sizeof(float));
            memcpy(B->integrated + (long) j * nx, B->integrated + (long) jm * nx, nx);
        }
    for (long k = 0; k < N; k++)
        if (B->label[k] < 6)
            B->count[B->label[k]]++;
    B->ntraj = ntraj;
    B->nearly = nearly;
    B->nsteps = nsteps;
    B->max_drift = max_drift;
    B->seconds = foilx_wall_seconds() - t0;
    return 0;
}
