#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "dyn_sweep.h"
#include "dyn_scatter.h"

const char *dyn_sweep_param_name(dyn_sweep_param p)
{
    static const char *n[] = { "a", "q2", "E", "V" };
    return (unsigned) p < 4 ? n[p] : "?";
}

const char *dyn_sweep_starts_name(dyn_sweep_starts s)
{
    static const char *n[] = { "rest", "aimed", "scatter" };
    return (unsigned) s < 3 ? n[s] : "?";
}

void dyn_sweep_spec_init(dyn_sweep_spec_t sp)
{
    memset(sp, 0, sizeof *sp);
    sp->param = DYN_SWEEP_PARAM_A;
    sp->starts = DYN_SWEEP_REST;
    sp->nx = sp->ny = 40;
    sp->xlo = -5; sp->xhi = 5; sp->ylo = -4; sp->yhi = 4;
    sp->V = 1.5;
    sp->E = 1;
    sp->y0 = -30;
    sp->blo = -6; sp->bhi = 6;
    sp->samples = 0;
    sp->seed = 1;
    sp->blocks = 4;
    sp->stride = 1;
    sp->symmetry = 1;
    sp->early = 1;
}

int dyn_sweep_spec_validate(const dyn_sweep_spec_t sp, char *msg, size_t len)
{
    if ((unsigned) sp->param > 3 || (unsigned) sp->starts > 2)
        snprintf(msg, len, "unknown parameter or kind of starts");
    else if (sp->param == DYN_SWEEP_PARAM_V && sp->starts != DYN_SWEEP_AIMED)
        snprintf(msg, len, "parameter V needs the aimed starts (--init aimed)");
    else if (sp->param == DYN_SWEEP_PARAM_E && sp->starts != DYN_SWEEP_SCATTER)
        snprintf(msg, len, "parameter E needs the scattering starts (--init scatter)");
    else if (sp->samples < 0 || sp->samples > 1000000000L)
        snprintf(msg, len, "samples %ld must be in [1, 10^9]", sp->samples);
    else if (sp->samples == 0 && (sp->nx < 1 || (sp->starts != DYN_SWEEP_SCATTER && sp->ny < 1)))
        snprintf(msg, len, "empty grid of starts");
    else if (sp->samples == 0 && (double) sp->nx * (sp->starts == DYN_SWEEP_SCATTER ? 1 : sp->ny) > 1e8)
        snprintf(msg, len, "grid of starts too large (at most 10^8)");
    else if (sp->starts != DYN_SWEEP_SCATTER && (!(sp->xhi > sp->xlo) || !(sp->yhi > sp->ylo)))
        snprintf(msg, len, "empty window [%g, %g] x [%g, %g]", sp->xlo, sp->xhi, sp->ylo, sp->yhi);
    else if (sp->starts == DYN_SWEEP_SCATTER && !(sp->bhi > sp->blo))
        snprintf(msg, len, "empty range of b0 [%g, %g]", sp->blo, sp->bhi);
    else if (sp->blocks < 1 || sp->blocks > 100000)
        snprintf(msg, len, "blocks %d must be in [1, 100000]", sp->blocks);
    else if (sp->stride < 1 || (sp->stride & (sp->stride - 1)) != 0 || sp->stride > 1024)
        snprintf(msg, len, "coarse stride %d must be a power of 2 in [1, 1024]", sp->stride);
    else if (sp->starts == DYN_SWEEP_AIMED && sp->param != DYN_SWEEP_PARAM_V && !(sp->V >= 0 && isfinite(sp->V)))
        snprintf(msg, len, "speed V %g must be finite and >= 0", sp->V);
    else
        return 1;
    return 0;
}

void dyn_sweep_count_zero(dyn_sweep_count *c)
{
    memset(c, 0, sizeof *c);
}

void dyn_sweep_count_add(dyn_sweep_count *acc, const dyn_sweep_count *u)
{
    for (int k = 0; k < 6; k++)
        acc->count[k] += u->count[k];
    acc->ntraj += u->ntraj;
    acc->nsteps += u->nsteps;
    acc->nearly += u->nearly;
    if (u->max_drift > acc->max_drift)
        acc->max_drift = u->max_drift;
}

long dyn_sweep_count_physical(const dyn_sweep_count *c)
{
    return c->count[0] + c->count[1] + c->count[2] + c->count[3] + c->count[4];
}

void dyn_sweep_fractions(double *f, const dyn_sweep_count *c)
{
    long n = dyn_sweep_count_physical(c);
    long x[4] = { c->count[0], c->count[1], c->count[2], c->count[3] + c->count[4] };
    for (int k = 0; k < 4; k++)
        f[k] = n > 0 ? (double) x[k] / n : 0;
}

void dyn_sweep_wilson(double *lo, double *hi, long x, long n, double z)
{
    if (n <= 0)
    {
        *lo = 0;
        *hi = 1;
        return;
    }
    double p = (double) x / n, z2 = z * z, d = 1 + z2 / n;
    double c = (p + z2 / (2.0 * n)) / d;
    double h = z / d * sqrt(p * (1 - p) / n + z2 / (4.0 * n * (double) n));
    *lo = fmax(0, c - h);
    *hi = fmin(1, c + h);
    /* Exact ends at x = 0 and x = n (the formula gives them up to rounding). */
    if (x == 0)
        *lo = 0;
    if (x == n)
        *hi = 1;
}

static uint64_t splitmix64(uint64_t x)
{
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

void dyn_sweep_uniform2(double *u, uint64_t seed, long k)
{
    uint64_t s = splitmix64(seed ^ 0x5eed5eed5eed5eedULL);
    u[0] = (splitmix64(s + 2 * (uint64_t) k) >> 11) * 0x1.0p-53;
    u[1] = (splitmix64(s + 2 * (uint64_t) k + 1) >> 11) * 0x1.0p-53;
}

void dyn_sweep_apply(foilx_params_t p, double *V, double *E, const dyn_sweep_spec_t sp,
                     const fmpq_t value)
{
    *V = sp->V;
    *E = sp->E;
    switch (sp->param)
    {
    case DYN_SWEEP_PARAM_A: fmpq_set(p->a, value); break;
    case DYN_SWEEP_PARAM_Q2: fmpq_set(p->q2, value); break;
    case DYN_SWEEP_PARAM_E: *E = fmpq_get_d(value); break;
    case DYN_SWEEP_PARAM_V: *V = fmpq_get_d(value); break;
    }
}

static double b0_of(const dyn_sweep_spec_t sp, long k)
{
    return sp->nx > 1 ? sp->blo + k * (sp->bhi - sp->blo) / (sp->nx - 1) : sp->blo;
}

int dyn_sweep_value_check(const dyn_sweep_spec_t sp, const foilx_params_t p0, const fmpq_t value,
                          char *msg, size_t len)
{
    foilx_params_t p;
    double V, E;
    int ok = 1;
    foilx_params_init(p);
    foilx_params_set(p, p0);
    dyn_sweep_apply(p, &V, &E, sp, value);
    char *vs = fmpq_get_str(NULL, 10, value);
    char pm[400];
    if (!foilx_params_validate(p, pm, sizeof pm))
    {
        snprintf(msg, len, "at %s = %s: %s", dyn_sweep_param_name(sp->param), vs, pm);
        ok = 0;
    }
    else if (sp->starts == DYN_SWEEP_AIMED && !(V >= 0 && isfinite(V)))
    {
        snprintf(msg, len, "speed V = %s must be finite and >= 0", vs);
        ok = 0;
    }
    else if (sp->starts == DYN_SWEEP_SCATTER)
    {
        model_d_t M;
        model_d_init(M, p);
        long n = sp->samples > 0 ? 1001 : sp->nx;
        double s0[4];
        if (!(E > 0 && isfinite(E)))
        {
            snprintf(msg, len, "energy E = %s must be > 0", vs);
            ok = 0;
        }
        for (long k = 0; k < n && ok; k++)
        {
            double b = sp->samples > 0 ? sp->blo + k * (sp->bhi - sp->blo) / 1000 : b0_of(sp, k);
            if (dyn_scatter_initial(s0, M, E, b, sp->y0) != 0)
            {
                snprintf(msg, len, "at %s = %s the start (b0, y0) = (%g, %g) is inside a contact disc "
                         "or has U >= E", dyn_sweep_param_name(sp->param), vs, b, sp->y0);
                ok = 0;
            }
        }
    }
    flint_free(vs);
    foilx_params_clear(p);
    return ok;
}

/* Grid (rest, aimed): with the mirror symmetry y -> -y (window symmetric in
   y) only rows j >= ny/2 are computed and every row but the middle one of
   an odd ny counts twice. */
static int grid_ysym(const dyn_sweep_spec_t sp)
{
    return sp->symmetry && fabs(sp->ylo + sp->yhi) <= 1e-12 * (sp->yhi - sp->ylo);
}

long dyn_sweep_nstarts(const dyn_sweep_spec_t sp)
{
    if (sp->samples > 0)
        return sp->samples;
    if (sp->starts == DYN_SWEEP_SCATTER)
        return sp->nx;
    return (long) (grid_ysym(sp) ? sp->ny - sp->ny / 2 : sp->ny);  /* rows */
}

void dyn_sweep_block_range(long *first, long *last, const dyn_sweep_spec_t sp, int b)
{
    long n = dyn_sweep_nstarts(sp), off = 0;
    if (sp->samples == 0 && sp->starts != DYN_SWEEP_SCATTER && grid_ysym(sp))
        off = sp->ny / 2;
    *first = off + (n * (long) b) / sp->blocks;
    *last = off + (n * (long) (b + 1)) / sp->blocks;
}

static int unit_grid(dyn_sweep_count *res, const dyn_sweep_spec_t sp, const model_d_t M,
                     const dyn_opts_t o, double V, long j0, long j1)
{
    if (j1 <= j0)
        return 0;
    dyn_basins_opts_t bo;
    dyn_basins_opts_init(bo);
    double dy = (sp->yhi - sp->ylo) / sp->ny;
    bo->nx = sp->nx;
    bo->ny = (int) (j1 - j0);
    bo->xlo = sp->xlo;
    bo->xhi = sp->xhi;
    bo->ylo = j0 == 0 ? sp->ylo : sp->ylo + j0 * dy;
    bo->yhi = j1 == sp->ny ? sp->yhi : sp->ylo + j1 * dy;
    bo->init = sp->starts == DYN_SWEEP_AIMED ? DYN_INIT_AIMED : DYN_INIT_REST;
    bo->V = V;
    bo->stride = sp->stride;
    bo->symmetry = sp->symmetry;
    bo->early = sp->early;
    bo->progress = 0;
    dyn_basins_t B;
    dyn_basins_init(B);
    if (dyn_basins_compute(B, M, o, bo) != 0)
    {
        dyn_basins_clear(B);
        return -1;
    }
    int ysym = grid_ysym(sp);
    for (long j = j0; j < j1; j++)
    {
        long w = (ysym && sp->ny - 1 - j != j) ? 2 : 1;
        for (int i = 0; i < sp->nx; i++)
        {
            int l = B->label[(j - j0) * sp->nx + i];
            res->count[l <= 5 ? l : DYN_FAILED] += w;
        }
    }
    res->ntraj = B->ntraj;
    res->nsteps = B->nsteps;
    res->nearly = B->nearly;
    res->max_drift = B->max_drift;
    dyn_basins_clear(B);
    return 0;
}

/* The initial state of start k (Monte Carlo or scatter grid); 0, or -1 if
   it is not a physical start (inside a disc; scatter: U >= E). */
static int start_state(double *s, const dyn_sweep_spec_t sp, const model_d_t M, double V, double E, long k)
{
    double u[2];
    if (sp->starts == DYN_SWEEP_SCATTER)
    {
        double b;
        if (sp->samples > 0)
        {
            dyn_sweep_uniform2(u, sp->seed, k);
            b = sp->blo + u[0] * (sp->bhi - sp->blo);
        }
        else
            b = b0_of(sp, k);
        return dyn_scatter_initial(s, M, E, b, sp->y0);
    }
    dyn_sweep_uniform2(u, sp->seed, k);
    s[0] = sp->xlo + u[0] * (sp->xhi - sp->xlo);
    s[1] = sp->ylo + u[1] * (sp->yhi - sp->ylo);
    s[2] = s[3] = 0;
    if (!model_d_in_domain(M, s[0], s[1]))
        return -1;
    if (sp->starts == DYN_SWEEP_AIMED)
    {
        double phi = atan2(s[1], s[0]);
        s[2] = -V * M->mu * cos(phi);
        s[3] = -V * M->mu * sin(phi);
    }
    return 0;
}

static int unit_starts(dyn_sweep_count *res, const dyn_sweep_spec_t sp, const foilx_params_t p,
                       const model_d_t M, const dyn_opts_t o, double V, double E, long k0, long k1)
{
    if (k1 <= k0)
        return 0;
    long n = k1 - k0;
    unsigned char *lab = malloc(n);
    if (lab == NULL)
        return -1;
    /* Capture annuli for the largest initial energy of the unit. */
    dyn_opts_struct ow = *o;
    dyn_early_struct early;
    memset(&early, 0, sizeof early);
    double s0[4];
    if (sp->early)
    {
        double Emax = -HUGE_VAL;
        for (long k = k0; k < k1; k++)
            if (start_state(s0, sp, M, V, E, k) == 0)
                Emax = fmax(Emax, model_d_hamiltonian(M, s0));
        if (isfinite(Emax))
        {
            foilx_params_t pp;
            dyn_early_params(pp, M);
            if (dyn_early_certify(&early, pp, Emax, o->contact_gap, 64) > 0)
                ow.early = &early;
            foilx_params_clear(pp);
        }
    }
    (void) p;
    int nthreads = 1;
#ifdef _OPENMP
    nthreads = omp_get_max_threads();
#endif
    /* One integrator per thread, each on its own cache lines: the right-hand
       side counts its calls in the integrator (nrhs) and reads the model at
       the start of the struct, so integrators packed side by side share a
       line between threads (false sharing: measured 2.8x the CPU time on 2
       threads, 2026-12-16). */
    size_t stride = (sizeof(dyn_integrator_struct) + 127) / 128 * 128 + 128;
    char *Ibuf = aligned_alloc(128, stride * nthreads);
#define INTEG(t) ((dyn_integrator_struct *) (Ibuf + (size_t) (t) * stride))
    int bad = Ibuf == NULL;
    if (!bad)
        memset(Ibuf, 0, stride * nthreads);
    for (int t = 0; t < nthreads && !bad; t++)
        if (dyn_integrator_init(INTEG(t), M, &ow) != 0)
            bad = 1;
    long ntraj = 0, nsteps = 0, nearly = 0;
    double max_drift = 0;
    if (!bad)
    {
#pragma omp parallel for schedule(dynamic, 4) reduction(+:ntraj, nsteps, nearly) reduction(max:max_drift)
        for (long q = 0; q < n; q++)
        {
            int tid = 0;
#ifdef _OPENMP
            tid = omp_get_thread_num();
#endif
            double s[4];
            if (start_state(s, sp, M, V, E, k0 + q) != 0)
            {
                lab[q] = DYN_LABEL_FORBIDDEN;
                continue;
            }
            dyn_result_t r;
            dyn_integrator_run(r, INTEG(tid), s, NULL, NULL);
            lab[q] = (unsigned char) r->outcome;
            ntraj++;
            nsteps += r->nsteps;
            nearly += r->early;
            if (r->drift > max_drift)
                max_drift = r->drift;
        }
        for (long q = 0; q < n; q++)
            res->count[lab[q] <= 5 ? lab[q] : DYN_FAILED]++;
        res->ntraj = ntraj;
        res->nsteps = nsteps;
        res->nearly = nearly;
        res->max_drift = max_drift;
    }
    if (Ibuf != NULL)
        for (int t = 0; t < nthreads; t++)
            dyn_integrator_clear(INTEG(t));
    free(Ibuf);
#undef INTEG
    free(lab);
    return bad ? -1 : 0;
}

int dyn_sweep_unit(dyn_sweep_count *res, const dyn_sweep_spec_t sp, const foilx_params_t p0,
                   const dyn_opts_t o, const fmpq_t value, int b)
{
    char msg[256];
    dyn_sweep_count_zero(res);
    if (!dyn_sweep_spec_validate(sp, msg, sizeof msg) || b < 0 || b >= sp->blocks)
        return -1;
    foilx_params_t p;
    double V, E;
    foilx_params_init(p);
    foilx_params_set(p, p0);
    dyn_sweep_apply(p, &V, &E, sp, value);
    int st = -1;
    if (foilx_params_validate(p, NULL, 0))
    {
        model_d_t M;
        model_d_init(M, p);
        long first, last;
        dyn_sweep_block_range(&first, &last, sp, b);
        if (sp->samples == 0 && sp->starts != DYN_SWEEP_SCATTER)
            st = unit_grid(res, sp, M, o, V, first, last);
        else
            st = unit_starts(res, sp, p, M, o, V, E, first, last);
    }
    foilx_params_clear(p);
    return st;
}
