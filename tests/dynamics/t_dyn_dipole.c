/* dyn_dipole: the limit a -> 0 of (1.4) with q1 = -q2 = M/(2a) is radial,
   agrees with the closed form of section 3 (checked, not used), its
   derivative matches finite differences, it agrees with the exact
   derivation of src/dipole.h, the angular momentum K = x p_y -
   y p_x of the planar dipole system is conserved along a GSL rk8pd
   trajectory, and the reduced system (3.3) has no fixed point for k = 0 and
   one with dH_k/dr = 0 for k = 1. */
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include "harness.h"
#include "dyn_dipole.h"
#include "dipole.h"

static int rhs(double t, const double *s, double *ds, void *par)
{
    dyn_dipole_struct *D = par;
    double g[2];
    (void) t;
    dyn_dipole_grad(NULL, g, D, s[0], s[1]);
    if (!isfinite(g[0]) || !isfinite(g[1]))
        return GSL_FAILURE;
    ds[0] = s[2] / D->mu;
    ds[1] = s[3] / D->mu;
    ds[2] = -g[0];
    ds[3] = -g[1];
    return GSL_SUCCESS;
}

int main(void)
{
    foilx_params_t p;
    dyn_dipole_t D;
    gsl_set_error_handler_off();
    foilx_params_init(p);
    const char *Ms[2] = { "1", "3/2" };
    for (int mi = 0; mi < 2; mi++)
    {
        foilx_params_set_str(p, "q1", Ms[mi]);
        foilx_params_set_str(p, "rho", mi ? "2" : "1");
        dyn_dipole_init(D, p, 40, 256);
        /* The exact derivation of the continuation module (src/dipole.h) agrees. */
        dipole_t DX;
        TEST_CHECK(dipole_init(DX, p->q1, p->R, p->rho, p->m) == 1, "dipole_init");
        for (int k = 0; k < 12; k++)
        {
            double r = 1.05 + 0.3 * k, U0, Ux = dipole_d_U(DX, r * cos(0.3 * k), r * sin(0.3 * k));
            dyn_dipole_U(&U0, NULL, D, r, 0);
            TEST_CHECK(fabs(U0 - Ux) <= 1e-13 * fabs(U0), "r = %g: limit %.17g vs dipole.h %.17g", r, U0, Ux);
        }
        dipole_clear(DX);
        for (int k = 0; k < 12; k++)
        {
            double r = 1.05 + 0.3 * k, U0, dU, U1, Up, Um;
            dyn_dipole_U(&U0, &dU, D, r, 0);
            dyn_dipole_U(&U1, NULL, D, r, 0.1 + 0.5 * k);
            double closed = -D->rho * D->M * D->M * D->R * D->R / (4 * M_PI * pow(D->R * D->R - r * r, 2));
            TEST_CHECK(fabs(U0 - U1) <= 1e-13 * fabs(U0), "not radial at r = %g: %.17g vs %.17g", r, U0, U1);
            TEST_CHECK(fabs(U0 - closed) <= 1e-13 * fabs(closed), "M = %s, r = %g: limit %.17g vs section 3 %.17g",
                       Ms[mi], r, U0, closed);
            double e = 1e-6 * r;
            dyn_dipole_U(&Up, NULL, D, r + e, 0);
            dyn_dipole_U(&Um, NULL, D, r - e, 0);
            TEST_CHECK(fabs((Up - Um) / (2 * e) - dU) <= 1e-6 * fabs(dU), "dU/dr at r = %g", r);
        }
        double rs[4];
        TEST_CHECK(dyn_dipole_fixed_points(rs, 4, D, 0, 10, 500) == 0, "k = 0 has a fixed point");
        int n1 = dyn_dipole_fixed_points(rs, 4, D, 1, 10, 500);
        TEST_CHECK(n1 == 1, "k = 1: %d fixed points", n1);
        if (n1 == 1)
        {
            double e = 1e-6, hp = dyn_dipole_H(D, 1, rs[0] + e, 0), hm = dyn_dipole_H(D, 1, rs[0] - e, 0);
            TEST_CHECK(fabs(hp - hm) / (2 * e) < 1e-6, "dH/dr at r* = %g is %g", rs[0], (hp - hm) / (2 * e));
        }
        /* K along a planar trajectory. */
        gsl_odeiv2_system sys = { rhs, NULL, 4, D };
        gsl_odeiv2_driver *drv = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-3, 1e-12, 1e-12);
        double s[4] = { 2.0, 0.5, -0.3, 0.9 }, t = 0, K0 = s[0] * s[3] - s[1] * s[2], worst = 0;
        for (int k = 1; k <= 40; k++)
        {
            if (gsl_odeiv2_driver_apply(drv, &t, 0.1 * k, s) != GSL_SUCCESS)
                break;
            worst = fmax(worst, fabs(s[0] * s[3] - s[1] * s[2] - K0));
        }
        TEST_CHECK(t > 1 && worst < 1e-9 * fabs(K0), "K drift %.3e (K0 = %g) up to t = %g", worst, K0, t);
        gsl_odeiv2_driver_free(drv);
        dyn_dipole_clear(D);
    }
    foilx_params_clear(p);
    return foilx_test_finish("t_dyn_dipole");
}
