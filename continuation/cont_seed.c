#include <math.h>
#include "cont_seed.h"
#include "poly_equilibria.h"

int cont_seed_run(cont_result_t r, const foilx_params_t p, const model_d_t M, const cont_opts_t o)
{
    poly_equilibria_t E;
    poly_equilibria_opts_t eo;
    double *xy = NULL;
    slong n = 0;
    int certified = 0;
    poly_equilibria_opts_init(eo);
    eo->digits = 16;
    poly_equilibria_init(E);
    poly_equilibria_solve(E, p, eo);
    if (E->count_certified || E->status == POLY_CERTIFIED)
    {
        certified = 1;
        n = E->n;
        xy = flint_malloc((2 * n + 1) * sizeof(double));
        for (slong i = 0; i < n; i++)
        {
            xy[2 * i] = arf_get_d(arb_midref(E->eq[i].x), ARF_RND_NEAR);
            xy[2 * i + 1] = E->eq[i].on_axis ? 0.0 : arf_get_d(arb_midref(E->eq[i].y), ARF_RND_NEAR);
            /* the x -> -x symmetry axis is exact too */
            if (M->q1 == M->q2 && o->param == CONT_PARAM_A && arb_contains_zero(E->eq[i].x)
                && fabs(xy[2 * i]) < 1e-15)
                xy[2 * i] = 0.0;
        }
    }
    poly_equilibria_clear(E);
    /* with no certified equilibrium at the start (or none found), grid seeds are used */
    int st = cont_d_run(r, M, xy, n, certified, o);
    if (certified && n == 0)
        r->certified_seeds = 1;   /* certified: there is no equilibrium at the start value */
    flint_free(xy);
    return st;
}
