#include <math.h>
#include "dyn_dipole.h"

void dyn_dipole_init(dyn_dipole_t D, const foilx_params_t p, slong shift, slong prec)
{
    foilx_params_t q;
    foilx_params_init(q);
    foilx_params_set(q, p);
    /* a = 2^-shift, q1 = M/(2a) = M 2^(shift-1), q2 = -q1. */
    fmpq_one(q->a);
    fmpz_mul_2exp(fmpq_denref(q->a), fmpq_denref(q->a), shift);
    fmpq_mul_2exp(q->q1, p->q1, shift - 1);
    fmpq_neg(q->q2, q->q1);
    model_arb_init(&D->A, q, prec);
    D->prec = prec;
    D->M = fmpq_get_d(p->q1);
    D->R = fmpq_get_d(p->R);
    D->rho = fmpq_get_d(p->rho);
    D->m = fmpq_get_d(p->m);
    D->mu = D->m + D->rho * M_PI * D->R * D->R;
    foilx_params_clear(q);
}

void dyn_dipole_clear(dyn_dipole_t D)
{
    model_arb_clear(&D->A);
}

void dyn_dipole_U(double *U, double *dU, dyn_dipole_t D, double r, double t)
{
    if (!(r > D->R))
    {
        if (U) *U = NAN;
        if (dU) *dU = NAN;
        return;
    }
    arb_t x, y, u;
    arb_struct g[2];
    arb_init(x); arb_init(y); arb_init(u);
    arb_init(g + 0); arb_init(g + 1);
    arb_set_d(x, r * cos(t));
    arb_set_d(y, r * sin(t));
    model_arb_eval(u, g, NULL, &D->A, x, y, D->prec);
    if (U)
        *U = arf_get_d(arb_midref(u), ARF_RND_NEAR);
    if (dU)
    {
        /* dU/dr = cos t U_x + sin t U_y */
        double gx = arf_get_d(arb_midref(g + 0), ARF_RND_NEAR), gy = arf_get_d(arb_midref(g + 1), ARF_RND_NEAR);
        *dU = cos(t) * gx + sin(t) * gy;
    }
    arb_clear(x); arb_clear(y); arb_clear(u);
    arb_clear(g + 0); arb_clear(g + 1);
}

double dyn_dipole_H(dyn_dipole_t D, double k, double r, double pr)
{
    double U;
    dyn_dipole_U(&U, NULL, D, r, 0);
    return pr * pr / (2 * D->mu) + k * k / (2 * D->mu * r * r) + U;
}

static double dHdr(dyn_dipole_t D, double k, double r)
{
    double dU;
    dyn_dipole_U(NULL, &dU, D, r, 0);
    return -k * k / (D->mu * r * r * r) + dU;
}

int dyn_dipole_fixed_points(double *rs, int max, dyn_dipole_t D, double k, double rmax, int n)
{
    int m = 0;
    double rp = NAN, gp = NAN;
    for (int i = 1; i <= n; i++)
    {
        double r = D->R + (rmax - D->R) * i / n, g = dHdr(D, k, r);
        if (isfinite(gp) && isfinite(g) && (g < 0) != (gp < 0) && m < max)
        {
            double a = rp, b = r, ga = gp;
            for (int it = 0; it < 100 && b - a > 1e-15 * b; it++)
            {
                double c = 0.5 * (a + b), gc = dHdr(D, k, c);
                if ((gc < 0) == (ga < 0)) { a = c; ga = gc; } else b = c;
            }
            rs[m++] = 0.5 * (a + b);
        }
        rp = r;
        gp = g;
    }
    return m;
}

void dyn_dipole_grad(double *U, double *g, dyn_dipole_t D, double x0, double y0)
{
    if (!(hypot(x0, y0) > D->R))
    {
        if (U) *U = NAN;
        g[0] = g[1] = NAN;
        return;
    }
    arb_t x, y, u;
    arb_struct gg[2];
    arb_init(x); arb_init(y); arb_init(u);
    arb_init(gg + 0); arb_init(gg + 1);
    arb_set_d(x, x0);
    arb_set_d(y, y0);
    model_arb_eval(u, gg, NULL, &D->A, x, y, D->prec);
    if (U)
        *U = arf_get_d(arb_midref(u), ARF_RND_NEAR);
    g[0] = arf_get_d(arb_midref(gg + 0), ARF_RND_NEAR);
    g[1] = arf_get_d(arb_midref(gg + 1), ARF_RND_NEAR);
    arb_clear(x); arb_clear(y); arb_clear(u);
    arb_clear(gg + 0); arb_clear(gg + 1);
}
