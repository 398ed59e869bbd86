#include <math.h>
#include "model.h"
#include "jet.h"

void model_d_init(model_d_t M, const foilx_params_t p)
{
    M->a = fmpq_get_d(p->a);
    M->q1 = fmpq_get_d(p->q1);
    M->q2 = fmpq_get_d(p->q2);
    M->R = fmpq_get_d(p->R);
    M->rho = fmpq_get_d(p->rho);
    M->m = fmpq_get_d(p->m);
    M->mu = M->m + M->rho * M_PI * M->R * M->R;
    M->c = M->rho / (4 * M_PI);
}

/* (1.4), term by term as printed: the arguments of the three logarithms. */
static jet_d potential_jet(const model_d_t M, double x0, double y0)
{
    jet_d x = jet_d_var_x(x0), y = jet_d_var_y(y0);
    jet_d R2 = jet_d_const(M->R * M->R), one = jet_d_const(1.0);
    jet_d xp = jet_d_add(x, jet_d_const(M->a)), xm = jet_d_sub(x, jet_d_const(M->a));
    jet_d y2 = jet_d_mul(y, y);
    jet_d D1 = jet_d_add(jet_d_mul(xp, xp), y2);
    jet_d D2 = jet_d_add(jet_d_mul(xm, xm), y2);
    jet_d r2ma2 = jet_d_sub(jet_d_add(jet_d_mul(x, x), y2), jet_d_const(M->a * M->a));
    jet_d num3 = jet_d_sub(jet_d_mul(R2, R2), jet_d_scale(jet_d_mul(R2, r2ma2), 2.0));
    jet_d L1 = jet_d_log(jet_d_sub(one, jet_d_div(R2, D1)));
    jet_d L2 = jet_d_log(jet_d_sub(one, jet_d_div(R2, D2)));
    jet_d L3 = jet_d_log(jet_d_add(one, jet_d_div(num3, jet_d_mul(D1, D2))));
    jet_d U = jet_d_add(jet_d_add(jet_d_scale(L1, M->q1 * M->q1), jet_d_scale(L2, M->q2 * M->q2)),
                        jet_d_scale(L3, M->q1 * M->q2));
    return jet_d_scale(U, M->c);
}

void model_d_eval(double *U, double *grad, double *hess, const model_d_t M, double x, double y)
{
    jet_d j = potential_jet(M, x, y);
    if (U != NULL)
        *U = j.v;
    if (grad != NULL)
    {
        grad[0] = j.x;
        grad[1] = j.y;
    }
    if (hess != NULL)
    {
        hess[0] = j.xx;
        hess[1] = j.xy;
        hess[2] = j.yy;
    }
}

double model_d_U(const model_d_t M, double x, double y)
{
    double U;
    model_d_eval(&U, NULL, NULL, M, x, y);
    return U;
}

void model_d_source_distances(double *d_left, double *d_right, const model_d_t M, double x, double y)
{
    *d_left = hypot(x + M->a, y);
    *d_right = hypot(x - M->a, y);
}

int model_d_in_domain(const model_d_t M, double x, double y)
{
    double R2 = M->R * M->R;
    return (x + M->a) * (x + M->a) + y * y > R2 && (x - M->a) * (x - M->a) + y * y > R2;
}

double model_d_hamiltonian(const model_d_t M, const double *s)
{
    return (s[2] * s[2] + s[3] * s[3]) / (2 * M->mu) + model_d_U(M, s[0], s[1]);
}

void model_d_rhs(double *ds, const model_d_t M, const double *s)
{
    double g[2];
    model_d_eval(NULL, g, NULL, M, s[0], s[1]);
    ds[0] = s[2] / M->mu;
    ds[1] = s[3] / M->mu;
    ds[2] = -g[0];
    ds[3] = -g[1];
}
