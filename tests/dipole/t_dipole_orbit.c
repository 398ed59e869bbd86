/* The dipole model: the derivation agrees with (1.4) at small a, the
   certified root of (3.5) satisfies (3.4) with l = r^2, the fixed point of
   (3.3) found numerically (GSL Brent) lies in the certified ball, K (3.2) and
   H are conserved along orbits of (3.1) integrated with GSL odeiv2, and
   k = 0 has no fixed point. */
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>
#include "harness.h"
#include "dipole.h"
#include "model.h"

static void setq(fmpq_t q, const char *s)
{
    TEST_CHECK(fmpq_set_str(q, s, 10) == 0, "fmpq_set_str %s", s);
    fmpq_canonicalise(q);
}

typedef struct { const dipole_struct *D; double k; } rp_struct;

static double pr_dot(double r, void *arg)
{
    rp_struct *a = arg;
    double z[2] = { r, 0 }, dz[2];
    dipole_d_reduced_rhs(dz, a->D, a->k, z);
    return dz[1];
}

static int ode(double t, const double *s, double *ds, void *arg)
{
    (void) t;
    dipole_d_rhs(ds, arg, s);
    return GSL_SUCCESS;
}

static void check(const char *Ms, const char *Rs, const char *rhos, const char *ms)
{
    fmpq_t M, R, rho, m, k;
    fmpq_init(M); fmpq_init(R); fmpq_init(rho); fmpq_init(m); fmpq_init(k);
    setq(M, Ms); setq(R, Rs); setq(rho, rhos); setq(m, ms);
    dipole_t D;
    TEST_CHECK(dipole_init(D, M, R, rho, m), "derivation failed for M=%s R=%s", Ms, Rs);

    /* against (1.4) with q1 = -q2 = M/(2a) at a = 1e-3 */
    {
        foilx_params_t p;
        foilx_params_init(p);
        foilx_params_set_str(p, "R", Rs);
        foilx_params_set_str(p, "rho", rhos);
        foilx_params_set_str(p, "m", ms);
        model_d_t Mo;
        model_d_init(Mo, p);
        double a = 1e-3;
        Mo->a = a;
        Mo->q1 = D->dM / (2 * a);
        Mo->q2 = -D->dM / (2 * a);
        double pts[3][2] = { { 2.0 * D->dR, 0.3 }, { -1.1 * D->dR, 1.7 * D->dR }, { 0.2, 3.0 * D->dR } };
        for (int i = 0; i < 3; i++)
        {
            double u0 = model_d_U(Mo, pts[i][0], pts[i][1]), u1 = dipole_d_U(D, pts[i][0], pts[i][1]);
            TEST_CHECK(fabs(u0 - u1) <= 1e-4 * fabs(u1), "U (1.4) at small a %.12g vs dipole %.12g", u0, u1);
            double g[2], h = 1e-6;
            dipole_d_grad(g, D, pts[i][0], pts[i][1]);
            double gx = (dipole_d_U(D, pts[i][0] + h, pts[i][1]) - dipole_d_U(D, pts[i][0] - h, pts[i][1])) / (2 * h);
            TEST_CHECK(fabs(g[0] - gx) <= 1e-6 * (fabs(gx) + 1e-12), "grad %g vs difference %g", g[0], gx);
        }
        foilx_params_clear(p);
    }

    const char *ks[4] = { "1", "3/10", "5", "-2" };
    for (int j = 0; j < 4; j++)
    {
        setq(k, ks[j]);
        dipole_orbit_t o;
        dipole_orbit_init(o);
        int st = dipole_arb_orbit(o, D, k, 80, 4096);
        TEST_CHECK(st == DIPOLE_ORBIT_CERTIFIED, "M=%s R=%s k=%s: %s", Ms, Rs, ks[j], o->reason);
        TEST_CHECK(arb_is_positive(o->s) && o->type == DIPOLE_TYPE_SADDLE, "k=%s: s>0 and saddle", ks[j]);
        /* (3.4) at l = r^2 */
        arb_poly_t L;
        arb_t l, v;
        arb_poly_init(L); arb_init(l); arb_init(v);
        TEST_CHECK(dipole_arb_lcubic(L, D, k, 200), "lcubic");
        arb_sqr(l, o->r, 200);
        arb_poly_evaluate(v, L, l, 200);
        TEST_CHECK(arb_contains_zero(v), "k=%s: (3.4) at l=r^2 does not contain 0", ks[j]);
        TEST_CHECK(arb_rel_accuracy_bits(o->r) >= 70, "k=%s: r not accurate", ks[j]);
        /* numerical fixed point of (3.3) */
        rp_struct arg = { D, fmpq_get_d(k) };
        gsl_function F = { pr_dot, &arg };
        gsl_root_fsolver *S = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
        double lo = D->dR * (1 + 1e-9), hi = 1e3 * D->dR;
        int bst = gsl_root_fsolver_set(S, &F, lo, hi);
        TEST_CHECK(bst == 0, "bracket: status %d, f(lo)=%g f(hi)=%g", bst, pr_dot(lo, &arg), pr_dot(hi, &arg));
        for (int it = 0; it < 200; it++)
        {
            gsl_root_fsolver_iterate(S);
            lo = gsl_root_fsolver_x_lower(S);
            hi = gsl_root_fsolver_x_upper(S);
            if (gsl_root_test_interval(lo, hi, 0, 1e-15) == GSL_SUCCESS)
                break;
        }
        double rn = gsl_root_fsolver_root(S);
        gsl_root_fsolver_free(S);
        double rc = arf_get_d(arb_midref(o->r), ARF_RND_NEAR);
        TEST_CHECK(fabs(rn - rc) <= 1e-12 * rc, "k=%s: numerical r=%.17g, certified %.17g", ks[j], rn, rc);
        arb_poly_clear(L); arb_clear(l); arb_clear(v);
        dipole_orbit_clear(o);
    }
    fmpq_zero(k);
    {
        dipole_orbit_t o;
        dipole_orbit_init(o);
        TEST_CHECK(dipole_arb_orbit(o, D, k, 60, 1024) == DIPOLE_ORBIT_NONE, "k=0: %s", o->reason);
        dipole_orbit_clear(o);
    }

    /* conservation of K and H along orbits of (3.1) */
    double starts[3][4] = { { 2 * D->dR, 0, 0.3, 1.1 }, { 0, 3 * D->dR, -2.0, 0.4 }, { 1.5 * D->dR, 1.5 * D->dR, 0.7, -0.9 } };
    for (int i = 0; i < 3; i++)
    {
        gsl_odeiv2_system sys = { ode, NULL, 4, (void *) D };
        gsl_odeiv2_driver *drv = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-3, 1e-12, 1e-12);
        double s[4] = { starts[i][0], starts[i][1], starts[i][2], starts[i][3] }, t = 0;
        double K0 = dipole_d_K(s), H0 = dipole_d_hamiltonian(D, s), worst = 0, worstH = 0;
        for (int n = 1; n <= 50; n++)
        {
            if (gsl_odeiv2_driver_apply(drv, &t, 0.2 * n, s) != GSL_SUCCESS)
                break;
            if (s[0] * s[0] + s[1] * s[1] < D->dR * D->dR * 1.0001)
                break;   /* falls onto the dipole */
            worst = fmax(worst, fabs(dipole_d_K(s) - K0));
            worstH = fmax(worstH, fabs(dipole_d_hamiltonian(D, s) - H0));
        }
        gsl_odeiv2_driver_free(drv);
        TEST_CHECK(worst <= 1e-8 * (1 + fabs(K0)), "start %d: K drift %g (K0=%g)", i, worst, K0);
        TEST_CHECK(worstH <= 1e-8 * (1 + fabs(H0)), "start %d: H drift %g", i, worstH);
        TEST_CHECK(t > 1.0, "start %d: integration stopped at t=%g", i, t);
    }
    dipole_clear(D);
    fmpq_clear(M); fmpq_clear(R); fmpq_clear(rho); fmpq_clear(m); fmpq_clear(k);
}

int main(void)
{
    gsl_set_error_handler_off();
    check("1", "1", "1", "1");
    check("2", "3/2", "2", "0");
    check("-1/3", "1/2", "1", "5");
    return foilx_test_finish("t_dipole_orbit");
}
