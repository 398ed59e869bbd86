#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <gsl/gsl_rng.h>
#include "dyn_fractal.h"
#include "output.h"

void dyn_fractal_opts_init(dyn_fractal_opts_t fo)
{
    fo->nlines = 16;
    fo->k0 = 6;
    fo->kmax = 30;
    fo->fit_from = -1;
    fo->halo = 1;
    fo->probe_depth = 2;
    fo->max_boxes = 100000;
    fo->n_in = 24;
    fo->n_out = 8;
    fo->unc_every = 2;
    fo->nboot = 2000;
    fo->seed = 1;
    fo->progress = NULL;
    fo->progress_data = NULL;
}

static int fit_from(const dyn_fractal_opts_struct *fo)
{
    return fo->fit_from >= 0 ? fo->fit_from : fo->k0 + 2;
}

int dyn_fractal_opts_validate(const dyn_fractal_opts_t fo, char *msg, size_t len)
{
    if (fo->nlines < 2 || fo->nlines > 4096)
        snprintf(msg, len, "lines %d must lie in [2, 4096]", fo->nlines);
    else if (fo->k0 < 1 || fo->k0 > 20)
        snprintf(msg, len, "first level %d must lie in [1, 20]", fo->k0);
    else if (fo->probe_depth < 0 || fo->probe_depth > 4)
        snprintf(msg, len, "probe depth %d must lie in [0, 4]", fo->probe_depth);
    else if (fo->kmax < fo->k0 + 3 || fo->kmax + fo->probe_depth > 52 || fo->kmax >= DYN_FRACTAL_MAX_LEVELS)
        snprintf(msg, len, "last level %d must lie in [first level + 3, 52 - probe depth]", fo->kmax);
    else if (fit_from(fo) < fo->k0 || fit_from(fo) > fo->kmax - 2)
        snprintf(msg, len, "first fitted level %d must lie in [%d, %d]", fit_from(fo), fo->k0, fo->kmax - 2);
    else if (fo->max_boxes < 16 || fo->max_boxes > 100000000)
        snprintf(msg, len, "box budget %ld must lie in [16, 10^8]", fo->max_boxes);
    else if (fo->n_in < 1 || fo->n_out < 0 || fo->n_in > 1000000 || fo->n_out > 1000000)
        snprintf(msg, len, "samples %d inside, %d outside: need >= 1 and >= 0, at most 10^6", fo->n_in, fo->n_out);
    else if (fo->unc_every < 1 || fo->unc_every > 52)
        snprintf(msg, len, "uncertainty level step %d must lie in [1, 52]", fo->unc_every);
    else if (fo->nboot < 10 || fo->nboot > 1000000)
        snprintf(msg, len, "bootstrap resamples %d must lie in [10, 10^6]", fo->nboot);
    else
        return 1;
    return 0;
}

void dyn_fractal_init(dyn_fractal_t F)
{
    memset(F, 0, sizeof *F);
}

void dyn_fractal_clear(dyn_fractal_t F)
{
    free(F->Nline);
    free(F->fline);
    memset(F, 0, sizeof *F);
}

void dyn_fractal_ols(double *slope, double *se, const double *x, const double *y, int n)
{
    double mx = 0, my = 0, sxx = 0, sxy = 0, r = 0;
    for (int i = 0; i < n; i++)
    {
        mx += x[i];
        my += y[i];
    }
    mx /= n;
    my /= n;
    for (int i = 0; i < n; i++)
    {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
    }
    *slope = sxx > 0 ? sxy / sxx : NAN;
    for (int i = 0; i < n; i++)
    {
        double e = y[i] - my - *slope * (x[i] - mx);
        r += e * e;
    }
    *se = n > 2 && sxx > 0 ? sqrt(r / (n - 2) / sxx) : NAN;
}

/* ---- per line: node labels in a hash map keyed by the node's index at
   level 52 (every level's nodes are integers there) ---- */

typedef struct
{
    uint64_t *key;
    int *val;
    size_t cap, n;
}
nodemap;

static int map_init(nodemap *m, size_t cap)
{
    m->cap = cap;
    m->n = 0;
    m->key = malloc(cap * sizeof(uint64_t));
    m->val = malloc(cap * sizeof(int));
    if (m->key == NULL || m->val == NULL)
        return -1;
    memset(m->key, 0xff, cap * sizeof(uint64_t));
    return 0;
}

static void map_clear(nodemap *m)
{
    free(m->key);
    free(m->val);
}

static size_t map_slot(const nodemap *m, uint64_t k)
{
    /* The murmur3 finaliser: keys are multiples of large powers of 2. */
    uint64_t z = k;
    z ^= z >> 33;
    z *= 0xff51afd7ed558ccdull;
    z ^= z >> 33;
    z *= 0xc4ceb9fe1a85ec53ull;
    z ^= z >> 33;
    size_t h = (size_t) z & (m->cap - 1);
    while (m->key[h] != UINT64_MAX && m->key[h] != k)
        h = (h + 1) & (m->cap - 1);
    return h;
}

static int map_grow(nodemap *m)
{
    nodemap g;
    if (map_init(&g, 2 * m->cap) != 0)
    {
        map_clear(&g);
        return -1;
    }
    for (size_t i = 0; i < m->cap; i++)
        if (m->key[i] != UINT64_MAX)
        {
            size_t s = map_slot(&g, m->key[i]);
            g.key[s] = m->key[i];
            g.val[s] = m->val[i];
            g.n++;
        }
    map_clear(m);
    *m = g;
    return 0;
}

typedef struct
{
    dyn_fractal_label_fn label;
    void *arg;
    int tid, line;
    long nevals;
    int oom;
}
line_ctx;

static int node_label(line_ctx *L, nodemap *m, int level, uint64_t i)
{
    uint64_t k = i << (52 - level);
    size_t s = map_slot(m, k);
    if (m->key[s] == k)
        return m->val[s];
    int v = L->label(L->arg, L->tid, L->line, ldexp((double) i, -level));
    L->nevals++;
    if (2 * (m->n + 1) > m->cap)
    {
        if (map_grow(m) != 0)
        {
            L->oom = 1;
            return v;
        }
        s = map_slot(m, k);
    }
    m->key[s] = k;
    m->val[s] = v;
    m->n++;
    return v;
}

static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *) a, y = *(const uint64_t *) b;
    return x < y ? -1 : x > y;
}

/* Sorted unique. */
static size_t uniq(uint64_t *v, size_t n)
{
    if (n == 0)
        return 0;
    qsort(v, n, sizeof *v, cmp_u64);
    size_t m = 1;
    for (size_t i = 1; i < n; i++)
        if (v[i] != v[m - 1])
            v[m++] = v[i];
    return m;
}

static int in_sorted(const uint64_t *v, size_t n, uint64_t x)
{
    size_t lo = 0, hi = n;
    while (lo < hi)
    {
        size_t mid = (lo + hi) / 2;
        if (v[mid] < x) lo = mid + 1;
        else hi = mid;
    }
    return lo < n && v[lo] == x;
}

/* One line: box counts per level into Nl[], examined into Ex[], the
   uncertainty fractions into fl[] (levels ulev[0..nunc-1]), hits into
   hit[], hit_out[], samples into ns[]. Returns the deepest level reached. */
static int run_line(line_ctx *L, const dyn_fractal_opts_struct *fo, long *Nl, long *Ex, const int *ulev, int nunc,
                    double *fl, long *hit, long *hit_out, long *ns)
{
    nodemap m;
    int top = fo->k0 - 1;
    uint64_t *E = NULL, *Fg = NULL, *S = NULL;
    size_t nE = (size_t) 1 << fo->k0, cap = nE;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (rng == NULL || map_init(&m, 1 << 12) != 0)
    {
        L->oom = 1;
        if (rng) gsl_rng_free(rng);
        return top;
    }
    gsl_rng_set(rng, fo->seed * 1000003ul + (unsigned long) L->line * 7919ul + 1);
    E = malloc(cap * sizeof *E);
    if (E == NULL)
        L->oom = 1;
    for (size_t i = 0; E && i < nE; i++)
        E[i] = i;
    int u = 0;
    for (int lev = fo->k0; lev <= fo->kmax && !L->oom; lev++)
    {
        /* Flagged boxes of this level. */
        free(Fg);
        Fg = malloc((nE + 1) * sizeof *Fg);
        if (Fg == NULL)
        {
            L->oom = 1;
            break;
        }
        size_t nF = 0;
        int pd = fo->probe_depth, np = 1 << pd;
        for (size_t q = 0; q < nE; q++)
        {
            /* Flagged when the labels at the box's 2^pd + 1 equally spaced
               points (nodes of level lev + pd, reused below) are not all equal. */
            int l0 = node_label(L, &m, lev + pd, E[q] << pd), diff = 0;
            for (int k = 1; k <= np && !diff; k++)
                diff = node_label(L, &m, lev + pd, (E[q] << pd) + k) != l0;
            if (diff)
                Fg[nF++] = E[q];
        }
        Nl[lev] = (long) nF;
        Ex[lev] = (long) nE;
        top = lev;
        /* Uncertainty at this level. */
        if (u < nunc && ulev[u] == lev)
        {
            double eps = ldexp(1, -lev), dom = 1 - eps;
            uint64_t nbox = ((uint64_t) 1 << lev);
            free(S);
            S = malloc((2 * nF + 1) * sizeof *S);
            if (S == NULL)
            {
                L->oom = 1;
                break;
            }
            size_t nS = 0;
            for (size_t q = 0; q < nF; q++)
            {
                if (Fg[q] >= 1) S[nS++] = Fg[q] - 1;
                if (Fg[q] + 1 < nbox) S[nS++] = Fg[q];
            }
            nS = uniq(S, nS);
            /* |S| relative to the domain [0, 1 - eps] (the last box is the excluded part). */
            double wS = fmin(1, (double) nS * eps / dom);
            long hin = 0, hout = 0, sin_ = 0, sout = 0;
            for (int s = 0; s < fo->n_in && nS > 0; s++)
            {
                uint64_t j = S[gsl_rng_uniform_int(rng, nS)];
                double x = (j + gsl_rng_uniform(rng)) * eps;  /* j < 2^lev - 1: x < 1 - eps */
                int a = L->label(L->arg, L->tid, L->line, x), b = L->label(L->arg, L->tid, L->line, x + eps);
                L->nevals += 2;
                hin += a != b;
                sin_++;
            }
            for (int s = 0; s < fo->n_out && wS < 1; s++)
            {
                double x = 0;
                int ok = 0;
                for (int tries = 0; tries < 1000 && !ok; tries++)
                {
                    x = gsl_rng_uniform(rng) * dom;
                    uint64_t j = (uint64_t) (x / eps);
                    ok = !in_sorted(S, nS, j);
                }
                if (!ok)
                    break;
                int a = L->label(L->arg, L->tid, L->line, x), b = L->label(L->arg, L->tid, L->line, x + eps);
                L->nevals += 2;
                hout += a != b;
                sout++;
            }
            double fin = sin_ ? (double) hin / sin_ : 0, fout = sout ? (double) hout / sout : 0;
            fl[u] = wS * fin + (1 - wS) * fout;
            hit[u] = hin + hout;
            hit_out[u] = hout;
            ns[u] = sin_ + sout;
            u++;
        }
        if (lev == fo->kmax)
            break;
        /* Children of the flagged boxes and (halo) of their neighbours. */
        size_t need = 2 * (fo->halo ? 3 : 1) * nF;
        if ((long) need > 2 * fo->max_boxes)
            break;
        uint64_t *NE = malloc((need + 1) * sizeof *NE);
        if (NE == NULL)
        {
            L->oom = 1;
            break;
        }
        size_t nn = 0;
        uint64_t nbox = ((uint64_t) 1 << lev);
        for (size_t q = 0; q < nF; q++)
            for (int d = fo->halo ? -1 : 0; d <= (fo->halo ? 1 : 0); d++)
            {
                if ((d < 0 && Fg[q] == 0) || Fg[q] + d >= nbox)
                    continue;
                uint64_t b = Fg[q] + d;
                NE[nn++] = 2 * b;
                NE[nn++] = 2 * b + 1;
            }
        nn = uniq(NE, nn);
        free(E);
        E = NE;
        nE = nn;
        if ((long) nE > fo->max_boxes)
            break;
    }
    free(E);
    free(Fg);
    free(S);
    map_clear(&m);
    gsl_rng_free(rng);
    return top;
}

static void fit_points(dyn_fractal_fit *fit, const double *x, const double *y, int n, int lfrom, int lto)
{
    double se;
    fit->lfrom = lfrom;
    fit->lto = lto;
    fit->npoints = n;
    fit->half1 = fit->half2 = NAN;
    if (n >= 2)
        dyn_fractal_ols(&fit->value, &fit->se, x, y, n);
    else
        fit->value = fit->se = NAN;
    /* The two halves overlap in the middle point when n is odd. */
    if (n >= 4)
    {
        int h = (n + 1) / 2;
        dyn_fractal_ols(&fit->half1, &se, x, y, h);
        dyn_fractal_ols(&fit->half2, &se, x + n - h, y + n - h, h);
    }
}

static void widen(dyn_fractal_fit *fit)
{
    fit->lo = fit->boot_lo;
    fit->hi = fit->boot_hi;
    if (isfinite(fit->half1))
    {
        fit->lo = fmin(fit->lo, fmin(fit->half1, fit->half2));
        fit->hi = fmax(fit->hi, fmax(fit->half1, fit->half2));
    }
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *) a, y = *(const double *) b;
    return x < y ? -1 : x > y;
}

int dyn_fractal_compute(dyn_fractal_t F, dyn_fractal_label_fn label, void *arg,
                        const dyn_fractal_opts_t fo)
{
    char msg[256];
    double t0 = foilx_wall_seconds();
    dyn_fractal_clear(F);
    if (!dyn_fractal_opts_validate(fo, msg, sizeof msg) || label == NULL)
        return -1;
    const int M = fo->nlines, K = fo->kmax + 1, lf = fit_from(fo);
    F->nlines = M;
    F->k0 = fo->k0;
    F->kmax = fo->kmax;
    int ulev[DYN_FRACTAL_MAX_LEVELS], nunc = 0;
    for (int l = lf; l <= fo->kmax; l += fo->unc_every)
        ulev[nunc++] = l;
    F->nunc = nunc;
    memcpy(F->ulevel, ulev, sizeof ulev);
    F->Nline = malloc((size_t) M * K * sizeof(long));
    F->fline = calloc((size_t) M * (nunc + 1), sizeof(double));
    long *hit = calloc((size_t) M * (nunc + 1), sizeof(long)), *hout = calloc((size_t) M * (nunc + 1), sizeof(long));
    long *ns = calloc((size_t) M * (nunc + 1), sizeof(long)), *ex = malloc((size_t) M * K * sizeof(long));
    int *top = malloc(M * sizeof(int));
    if (F->Nline == NULL || F->fline == NULL || hit == NULL || hout == NULL || ns == NULL || ex == NULL || top == NULL)
    {
        free(hit); free(hout); free(ns); free(ex); free(top);
        dyn_fractal_clear(F);
        return -1;
    }
    for (long k = 0; k < (long) M * K; k++)
        F->Nline[k] = ex[k] = -1;
    long nev = 0;
    int oom = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+:nev) reduction(|:oom)
    for (int i = 0; i < M; i++)
    {
        line_ctx L = { label, arg, 0, i, 0, 0 };
#ifdef _OPENMP
        L.tid = omp_get_thread_num();
#endif
        top[i] = run_line(&L, fo, F->Nline + (long) i * K, ex + (long) i * K, ulev, nunc,
                          F->fline + (long) i * (nunc + 1), hit + (long) i * (nunc + 1),
                          hout + (long) i * (nunc + 1), ns + (long) i * (nunc + 1));
        nev += L.nevals;
        oom |= L.oom;
        if (fo->progress && L.tid == 0)
            fo->progress(fo->progress_data, "dimension: lines", i + 1, M);
    }
    int status = oom ? -1 : 0;
    int ltop = fo->kmax;
    for (int i = 0; i < M; i++)
        ltop = top[i] < ltop ? top[i] : ltop;
    F->ltop = ltop;
    for (int l = 0; l < K; l++)
    {
        F->N[l] = F->examined[l] = 0;
        for (int i = 0; i < M; i++)
        {
            if (F->Nline[(long) i * K + l] > 0) F->N[l] += F->Nline[(long) i * K + l];
            if (ex[(long) i * K + l] > 0) F->examined[l] += ex[(long) i * K + l];
        }
    }
    for (int u = 0; u < nunc; u++)
    {
        double s = 0;
        F->nsamp[u] = F->nhit[u] = F->nhit_out[u] = 0;
        for (int i = 0; i < M; i++)
        {
            s += F->fline[(long) i * (nunc + 1) + u];
            F->nsamp[u] += ns[(long) i * (nunc + 1) + u];
            F->nhit[u] += hit[(long) i * (nunc + 1) + u];
            F->nhit_out[u] += hout[(long) i * (nunc + 1) + u];
        }
        F->f[u] = s / M;
    }
    /* The fits and the bootstrap over lines. */
    double x[DYN_FRACTAL_MAX_LEVELS], y[DYN_FRACTAL_MAX_LEVELS];
    int n = 0;
    for (int l = lf; l <= ltop; l++)
        if (F->N[l] > 0)
        {
            x[n] = l * M_LN2;            /* log(1/eps) */
            y[n++] = log((double) F->N[l]);
        }
    fit_points(&F->dbox, x, y, n, lf, ltop);
    int nu = 0;
    for (int u = 0; u < nunc; u++)
        if (ulev[u] <= ltop && F->f[u] > 0)
        {
            x[nu] = -ulev[u] * M_LN2;    /* log eps */
            y[nu++] = log(F->f[u]);
        }
    fit_points(&F->alpha, x, y, nu, lf, ltop);
    double *bd = malloc(fo->nboot * sizeof(double)), *ba = malloc(fo->nboot * sizeof(double));
    int *pick = malloc(M * sizeof(int));
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (bd == NULL || ba == NULL || pick == NULL || rng == NULL)
        status = -1;
    else
    {
        gsl_rng_set(rng, fo->seed * 2654435761ul + 17);
        int nbd = 0, nba = 0;
        for (int b = 0; b < fo->nboot; b++)
        {
            for (int i = 0; i < M; i++)
                pick[i] = (int) gsl_rng_uniform_int(rng, M);
            double se;
            int m = 0;
            for (int l = lf; l <= ltop; l++)
            {
                long s = 0;
                for (int i = 0; i < M; i++)
                {
                    long v = F->Nline[(long) pick[i] * K + l];
                    s += v > 0 ? v : 0;
                }
                if (s > 0)
                {
                    x[m] = l * M_LN2;
                    y[m++] = log((double) s);
                }
            }
            if (m >= 2)
                dyn_fractal_ols(bd + nbd++, &se, x, y, m);
            m = 0;
            for (int u = 0; u < nunc; u++)
            {
                if (ulev[u] > ltop)
                    continue;
                double s = 0;
                for (int i = 0; i < M; i++)
                    s += F->fline[(long) pick[i] * (nunc + 1) + u];
                if (s > 0)
                {
                    x[m] = -ulev[u] * M_LN2;
                    y[m++] = log(s / M);
                }
            }
            if (m >= 2)
                dyn_fractal_ols(ba + nba++, &se, x, y, m);
        }
        qsort(bd, nbd, sizeof(double), cmp_d);
        qsort(ba, nba, sizeof(double), cmp_d);
        F->dbox.boot_lo = nbd ? bd[(int) floor(0.025 * (nbd - 1))] : NAN;
        F->dbox.boot_hi = nbd ? bd[(int) ceil(0.975 * (nbd - 1))] : NAN;
        F->alpha.boot_lo = nba ? ba[(int) floor(0.025 * (nba - 1))] : NAN;
        F->alpha.boot_hi = nba ? ba[(int) ceil(0.975 * (nba - 1))] : NAN;
        widen(&F->dbox);
        widen(&F->alpha);
    }
    free(bd); free(ba); free(pick);
    if (rng) gsl_rng_free(rng);
    free(hit); free(hout); free(ns); free(ex); free(top);
    if (status != 0)
    {
        dyn_fractal_clear(F);
        return -1;
    }
    F->nevals = nev;
    F->seconds = foilx_wall_seconds() - t0;
    return 0;
}
