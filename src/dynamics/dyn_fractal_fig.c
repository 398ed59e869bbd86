#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <gsl/gsl_rng.h>
#include "dyn_fractal_fig.h"
#include "dyn_scatter.h"

typedef struct
{
    const dyn_fractal_fig_struct *fg;
    dyn_integrator_struct *I;    /* one per thread */
}
fig_ctx;

static int label_fig(void *arg, int tid, int line, double t)
{
    fig_ctx *C = arg;
    const dyn_fractal_fig_struct *fg = C->fg;
    dyn_result_t r;
    if (fg->fig == 7)
    {
        double s[4], b0 = fg->Y[line] + t * fg->len;
        if (dyn_scatter_initial(s, &C->I[tid].M, fg->E, b0, fg->y0) != 0)
            return DYN_LABEL_FORBIDDEN;
        dyn_integrator_run(r, C->I + tid, s, NULL, NULL);
        return (int) r->outcome;
    }
    double x = fg->xlo + t * fg->len, y = fg->Y[line];
    int l = dyn_boundary_label(r, C->I + tid, fg->init, fg->V, x, y);
    /* A start inside a contact disc counts as fallen onto that source: the
       contact circles are not part of the basin boundary. */
    if (l == DYN_LABEL_FORBIDDEN)
        l = x < 0 ? DYN_FALLS_LEFT : DYN_FALLS_RIGHT;
    return l;
}

int dyn_fractal_fig_compute(dyn_fractal_t F, dyn_fractal_fig_struct *fg, const model_d_t M, const dyn_opts_t o,
                            const dyn_fractal_opts_t fo)
{
    char msg[256];
    if ((fg->fig != 5 && fg->fig != 6 && fg->fig != 7) || !(fg->xhi > fg->xlo) || !(fg->yhi >= fg->ylo)
        || !dyn_fractal_opts_validate(fo, msg, sizeof msg) || !dyn_opts_validate(o, msg, sizeof msg))
        return -1;
    const int Mn = fo->nlines;
    dyn_opts_struct ow = *o;
    dyn_early_struct early;
    memset(&early, 0, sizeof early);
    ow.early = NULL;
    if (fg->fig == 7)
    {
        fg->len = (fg->xhi - fg->xlo) / Mn;
        for (int i = 0; i < Mn; i++)
        {
            double s[4];
            fg->Y[i] = fg->xlo + i * fg->len;
            if (dyn_scatter_initial(s, M, fg->E, fg->Y[i], fg->y0) != 0
                || dyn_scatter_initial(s, M, fg->E, fg->Y[i] + fg->len, fg->y0) != 0)
                return -1;
        }
        if (fg->early)
        {
            foilx_params_t pp;
            dyn_early_params(pp, M);
            if (dyn_early_certify(&early, pp, fg->E, o->contact_gap, 64) > 0)
                ow.early = &early;
            foilx_params_clear(pp);
        }
    }
    else
    {
        fg->len = fg->xhi - fg->xlo;
        gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
        if (rng == NULL)
            return -1;
        gsl_rng_set(rng, fo->seed * 97ul + 5);
        for (int i = 0; i < Mn; i++)
            fg->Y[i] = fg->ylo + (fg->yhi - fg->ylo) * gsl_rng_uniform(rng);
        gsl_rng_free(rng);
        if (fg->early)
        {
            dyn_boundary_opts_t bo;
            dyn_boundary_opts_init(bo);
            bo->xlo = fg->xlo; bo->xhi = fg->xhi; bo->ylo = fg->ylo; bo->yhi = fg->yhi;
            if (!(bo->yhi > bo->ylo))
                bo->yhi = bo->ylo + 1e-9;
            bo->init = fg->init;
            bo->V = fg->V;
            if (dyn_boundary_early(&early, M, o, bo) > 0)
                ow.early = &early;
        }
    }
    int nt = 1;
#ifdef _OPENMP
    nt = omp_get_max_threads();
#endif
    fig_ctx C = { fg, calloc(nt, sizeof(dyn_integrator_struct)) };
    if (C.I == NULL)
        return -1;
    int bad = 0;
    for (int t = 0; t < nt; t++)
        if (dyn_integrator_init(C.I + t, M, &ow) != 0)
            bad = 1;
    int st = bad ? -1 : dyn_fractal_compute(F, label_fig, &C, fo);
    for (int t = 0; t < nt; t++)
        dyn_integrator_clear(C.I + t);
    free(C.I);
    return st;
}
