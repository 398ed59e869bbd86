/* Certifying continued points with the core's Krawczyk operator. */
#include <math.h>
#include "cont.h"
#include "poly_krawczyk.h"

static void grad_fn(arb_ptr f, arb_ptr jac, const arb_t x, const arb_t y, void *data, slong prec)
{
    arb_struct h[3];
    for (int i = 0; i < 3; i++)
        arb_init(h + i);
    model_arb_eval(NULL, f, jac ? h : NULL, data, x, y, prec);
    if (jac != NULL)
    {
        arb_set(jac + 0, h + 0);
        arb_set(jac + 1, h + 1);
        arb_set(jac + 2, h + 1);
        arb_set(jac + 3, h + 2);
    }
    for (int i = 0; i < 3; i++)
        arb_clear(h + i);
}

slong cont_certify_points(cont_result_t r, const foilx_params_t p, cont_param param)
{
    const slong prec = 128;
    slong n = 0;
    foilx_params_t q;
    arb_t bx, by, kx, ky;
    foilx_params_init(q);
    arb_init(bx); arb_init(by); arb_init(kx); arb_init(ky);
    for (slong i = 0; i < r->nbranch; i++)
        for (slong j = 0; j < r->br[i].n; j++)
        {
            cont_point_struct *pt = r->br[i].pt + j;
            foilx_params_set(q, p);
            fmpq *dst = param == CONT_PARAM_A ? q->a : param == CONT_PARAM_Q1 ? q->q1 : q->q2;
            arf_t t;
            arf_init(t);
            arf_set_d(t, pt->lambda);
            arf_get_fmpq(dst, t);   /* exact: a double is a dyadic rational */
            arf_clear(t);
            pt->certified = -1;
            if (!foilx_params_validate(q, NULL, 0) || !isfinite(pt->x) || !isfinite(pt->y))
                continue;
            model_arb_t M;
            model_arb_init(M, q, prec);
            double rad = 1e-8 * (1 + hypot(pt->x, pt->y));
            arb_set_d(bx, pt->x);
            arb_set_d(by, pt->y);
            arb_add_error_2exp_si(bx, (slong) floor(log2(rad)));
            arb_add_error_2exp_si(by, (slong) floor(log2(rad)));
            if (model_arb_box_in_domain(M, bx, by, prec)
                && poly_krawczyk_step(kx, ky, grad_fn, M, bx, by, prec) == POLY_KRAWCZYK_UNIQUE)
            {
                pt->certified = 1;
                n++;
            }
            model_arb_clear(M);
        }
    arb_clear(bx); arb_clear(by); arb_clear(kx); arb_clear(ky);
    foilx_params_clear(q);
    return n;
}
