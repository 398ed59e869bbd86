#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "dyn_scatter.h"
#include "output.h"

void dyn_scatter_opts_init(dyn_scatter_opts_t so)
{
    so->E = 1;
    so->y0 = -30;
    so->blo = -6;
    so->bhi = 6;
    so->n = 1201;
    so->progress = NULL;
    so->progress_data = NULL;
    so->early = 1;
    so->runs = NULL;
    so->runs_data = NULL;
}

int dyn_scatter_opts_validate(const dyn_scatter_opts_t so, char *msg, size_t len)
{
    if (so->n < 1)
        snprintf(msg, len, "empty set of impact parameters (n = %ld)", so->n);
    else if (so->n > 100000000)
        snprintf(msg, len, "too many impact parameters (%ld > 10^8)", so->n);
    else if (!(so->bhi >= so->blo) || !isfinite(so->blo) || !isfinite(so->bhi))
        snprintf(msg, len, "empty range of b0 [%g, %g]", so->blo, so->bhi);
    else if (!isfinite(so->E) || !(so->E > 0))
        snprintf(msg, len, "energy E %g must be > 0 for the foil to come from infinity", so->E);
    else if (!isfinite(so->y0))
        snprintf(msg, len, "start line y0 %g is not finite", so->y0);
    else
        return 1;
    return 0;
}

void dyn_scatter_init(dyn_scatter_t S)
{
    memset(S, 0, sizeof *S);
}

void dyn_scatter_clear(dyn_scatter_t S)
{
    free(S->b0); free(S->theta); free(S->b1); free(S->t); free(S->drift); free(S->outcome);
    memset(S, 0, sizeof *S);
}

int dyn_scatter_initial(double *s, const model_d_t M, double E, double b0, double y0)
{
    if (!model_d_in_domain(M, b0, y0))
        return -1;
    double U = model_d_U(M, b0, y0);
    if (!(E > U))
        return -1;
    s[0] = b0;
    s[1] = y0;
    s[2] = 0;
    s[3] = M->mu * sqrt(2 * (E - U) / M->mu);
    return 0;
}

/* One run's outputs from its result (the loop of dyn_scatter_compute). */
static void store_run(dyn_scatter_t S, long k, const dyn_result_struct *r)
{
    S->outcome[k] = (unsigned char) r->outcome;
    S->t[k] = dyn_result_time(r);
    S->drift[k] = r->drift;
    if (r->outcome == DYN_ESCAPES)
    {
        double vx = r->s[2], vy = r->s[3], v = hypot(vx, vy);
        S->theta[k] = atan2(-vx, vy);
        S->b1[k] = (r->s[0] * vy - r->s[1] * vx) / v;
    }
    else
        S->theta[k] = S->b1[k] = NAN;
}

/* The runs through so->runs: the same outputs and sums. */
static int runs_elsewhere(dyn_scatter_t S, const model_d_t M, const dyn_opts_struct *ow,
                          const dyn_scatter_opts_struct *so)
{
    long n = S->n, nsteps = 0, nearly = 0;
    double max_drift = 0;
    double *s = malloc(4 * n * sizeof(double));
    dyn_result_struct *res = calloc(n, sizeof *res);
    int st = s == NULL || res == NULL ? -1 : 0;
    for (long k = 0; k < n && st == 0; k++)
        dyn_scatter_initial(s + 4 * k, M, so->E, S->b0[k], so->y0);
    if (st == 0 && so->progress && so->progress(so->progress_data, "scatter", 0, n) != 0)
        st = -2;
    if (st == 0)
        st = so->runs(so->runs_data, res, M, ow, s, n);
    if (st != 0 && st != -2)
        st = -1;
    for (long k = 0; k < n && st == 0; k++)
    {
        store_run(S, k, res + k);
        nearly += res[k].early;
        nsteps += res[k].nsteps;
        if (res[k].drift > max_drift)
            max_drift = res[k].drift;
    }
    S->nsteps = nsteps;
    S->nearly = nearly;
    S->max_drift = max_drift;
    free(s);
    free(res);
    return st;
}

int dyn_scatter_compute(dyn_scatter_t S, const model_d_t M, const dyn_opts_t o,
                        const dyn_scatter_opts_t so)
{
    char msg[256];
    double t0 = foilx_wall_seconds();
    dyn_scatter_clear(S);
    if (!dyn_scatter_opts_validate(so, msg, sizeof msg) || !dyn_opts_validate(o, msg, sizeof msg))
        return -1;
    long n = so->n;
    S->n = n;
    S->b0 = malloc(n * sizeof(double));
    S->theta = malloc(n * sizeof(double));
    S->b1 = malloc(n * sizeof(double));
    S->t = malloc(n * sizeof(double));
    S->drift = malloc(n * sizeof(double));
    S->outcome = malloc(n);
    if (!S->b0 || !S->theta || !S->b1 || !S->t || !S->drift || !S->outcome)
    {
        dyn_scatter_clear(S);
        return -1;
    }
    for (long k = 0; k < n; k++)
    {
        double s[4];
        S->b0[k] = n == 1 ? so->blo : so->blo + (so->bhi - so->blo) * k / (n - 1);
        if (dyn_scatter_initial(s, M, so->E, S->b0[k], so->y0) != 0)
        {
            dyn_scatter_clear(S);
            return -1;
        }
    }
    /* Capture annuli for this energy (dyn_early.h): falls decided early. */
    dyn_opts_struct ow = *o;
    memset(&S->early, 0, sizeof S->early);
    if (so->early)
    {
        foilx_params_t pp;
        dyn_early_params(pp, M);
        if (dyn_early_certify(&S->early, pp, so->E, o->contact_gap, 64) > 0)
            ow.early = &S->early;
        foilx_params_clear(pp);
    }
    long nsteps = 0, done = 0, nearly = 0;
    double max_drift = 0;
    int bad = 0, stop = 0;
    if (so->runs != NULL)
    {
        int st = runs_elsewhere(S, M, &ow, so);
        if (st != 0)
        {
            dyn_scatter_clear(S);
            return st;
        }
        S->seconds = foilx_wall_seconds() - t0;
        return 0;
    }
#pragma omp parallel reduction(+:nsteps, nearly) reduction(max:max_drift) reduction(|:bad)
    {
        dyn_integrator_t I;
        int tid = 0;
#ifdef _OPENMP
        tid = omp_get_thread_num();
#endif
        if (dyn_integrator_init(I, M, &ow) != 0)
            bad = 1;
#pragma omp for schedule(dynamic, 16)
        for (long k = 0; k < n; k++)
        {
            double s[4];
            dyn_result_t r;
            int stopped;
#pragma omp atomic read
            stopped = stop;
            if (bad || stopped)
                continue;
            dyn_scatter_initial(s, M, so->E, S->b0[k], so->y0);
            dyn_integrator_run(r, I, s, NULL, NULL);
            S->outcome[k] = (unsigned char) r->outcome;
            S->t[k] = dyn_result_time(r);
            nearly += r->early;
            S->drift[k] = r->drift;
            if (r->outcome == DYN_ESCAPES)
            {
                double vx = r->s[2], vy = r->s[3], v = hypot(vx, vy);
                S->theta[k] = atan2(-vx, vy);
                S->b1[k] = (r->s[0] * vy - r->s[1] * vx) / v;
            }
            else
                S->theta[k] = S->b1[k] = NAN;
            nsteps += r->nsteps;
            if (r->drift > max_drift)
                max_drift = r->drift;
            if (so->progress)
            {
                long d;
#pragma omp atomic capture
                d = ++done;
                if (tid == 0 && (d & 255) == 0 && so->progress(so->progress_data, "scatter", d, n) != 0)
                {
#pragma omp atomic write
                    stop = 1;
                }
            }
        }
        if (I->drv != NULL)
            dyn_integrator_clear(I);
    }
    if (!bad && !stop && so->progress && so->progress(so->progress_data, "scatter", n, n) != 0)
        stop = 1;
    if (bad || stop)
    {
        dyn_scatter_clear(S);
        return bad ? -1 : -2;
    }
    S->nsteps = nsteps;
    S->nearly = nearly;
    S->max_drift = max_drift;
    S->seconds = foilx_wall_seconds() - t0;
    return 0;
}

long dyn_scatter_fall_ranges(long *ranges, long max, const dyn_scatter_t S)
{
    long m = 0;
    for (long k = 0; k < S->n; )
    {
        if (S->outcome[k] != DYN_FALLS_LEFT && S->outcome[k] != DYN_FALLS_RIGHT)
        {
            k++;
            continue;
        }
        long first = k;
        while (k + 1 < S->n && (S->outcome[k + 1] == DYN_FALLS_LEFT || S->outcome[k + 1] == DYN_FALLS_RIGHT))
            k++;
        if (m < max)
        {
            ranges[2 * m] = first;
            ranges[2 * m + 1] = k;
        }
        m++;
        k++;
    }
    return m;
}
