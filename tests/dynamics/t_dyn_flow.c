/* dyn_flow: the foil's boundary is a streamline (zero normal velocity; Im w
   constant along it), w' is the derivative of w (finite differences of the
   single-valued Re w), the circle-theorem potential equals the one printed
   in section 1 with u = 0 (real parts: the printed form is checked, not
   used), and a traced streamline keeps Re(w) increasing (flow direction). */
#include <complex.h>
#include <math.h>
#include "harness.h"
#include "dyn_flow.h"

static double complex printed(const dyn_flow_t F, double complex z)
{
    double complex zc = F->zc, a = F->a;
    return F->q1 / (2 * M_PI) * clog(z + a) + F->q2 / (2 * M_PI) * clog(z - a)
         + F->q1 / (2 * M_PI) * clog(F->R * F->R / (z - zc) + conj(a + zc))
         + F->q2 / (2 * M_PI) * clog(F->R * F->R / (z - zc) - conj(a - zc));
}

int main(void)
{
    flint_rand_t st;
    foilx_params_t p;
    flint_randinit(st);
    foilx_params_init(p);
    for (long it = 0; it < TEST_ITERS(60); it++)
    {
        char buf[64];
        snprintf(buf, sizeof buf, "%d/4", 5 + (int) n_randint(st, 12));
        foilx_params_set_str(p, "a", buf);
        snprintf(buf, sizeof buf, "%d", (int) n_randint(st, 11) - 5);
        foilx_params_set_str(p, "q1", buf);
        snprintf(buf, sizeof buf, "%d", 1 + (int) n_randint(st, 4));
        foilx_params_set_str(p, "q2", it % 3 == 0 ? "-1" : buf);
        model_d_t M;
        model_d_init(M, p);
        double xc, yc;
        do {
            xc = -3 + 6 * n_randint(st, 1001) / 1000.0;
            yc = -3 + 6 * n_randint(st, 1001) / 1000.0;
        } while (!model_d_in_domain(M, xc, yc) || hypot(fabs(xc) - M->a, yc) < 1.1 * M->R);
        dyn_flow_t F;
        dyn_flow_init(F, M, xc, yc);
        double umax = 0, worst = 0;
        double psi0 = 0, psi_spread = 0, phimax = 0;
        for (int k = 0; k < 360; k++)
        {
            double complex e = cexp(I * 2 * M_PI * (k + 0.5) / 360), z = F->zc + F->R * e;
            double complex dw = dyn_flow_dw(F, z), w = dyn_flow_w(F, z);
            umax = fmax(umax, cabs(dw));
            worst = fmax(worst, fabs(creal(dw * e)));
            if (k == 0)
                psi0 = cimag(w);
            /* Im w on the circle: constant modulo the jumps q/2 of the branch cuts */
            double d = cimag(w) - psi0;
            double best = fabs(d);
            for (int j1 = -4; j1 <= 4; j1++)
                for (int j2 = -4; j2 <= 4; j2++)
                    best = fmin(best, fabs(d - j1 * M->q1 - j2 * M->q2));
            psi_spread = fmax(psi_spread, best);
            phimax = fmax(phimax, fabs(creal(w)));
        }
        TEST_CHECK(worst <= 1e-12 * umax + 1e-300, "normal velocity %.3e (max speed %.3e) a=%g q=%g,%g zc=(%g,%g)",
                   worst, umax, M->a, M->q1, M->q2, xc, yc);
        TEST_CHECK(psi_spread <= 1e-12 * (1 + phimax), "Im w not constant on the boundary: %.3e", psi_spread);
        /* w' against finite differences of Re w, and the printed form. */
        for (int k = 0; k < 5; k++)
        {
            double complex z;
            do {
                z = (-5 + 10 * n_randint(st, 1001) / 1000.0) + I * (-5 + 10 * n_randint(st, 1001) / 1000.0);
            } while (cabs(z - F->zc) < 1.2 * M->R || cabs(z - M->a) < 0.2 || cabs(z + M->a) < 0.2);
            double h = 1e-6;
            double fx = (creal(dyn_flow_w(F, z + h)) - creal(dyn_flow_w(F, z - h))) / (2 * h);
            double fy = (creal(dyn_flow_w(F, z + I * h)) - creal(dyn_flow_w(F, z - I * h))) / (2 * h);
            double complex dw = dyn_flow_dw(F, z);
            /* dw/dz = phi_x - i phi_y */
            TEST_CHECK(cabs(dw - (fx - I * fy)) <= 1e-6 * (1 + cabs(dw)), "w' at (%g, %g): %g%+gi vs FD %g%+gi",
                       creal(z), cimag(z), creal(dw), cimag(dw), fx, -fy);
            double r1 = creal(dyn_flow_w(F, z)), r2 = creal(printed(F, z));
            TEST_CHECK(fabs(r1 - r2) <= 1e-12 * (1 + fabs(r1)), "Re w %.17g vs the printed form %.17g", r1, r2);
        }
    }
    /* Along a streamline traced with the flow, Re w (the velocity potential) increases. */
    {
        foilx_params_set_str(p, "a", "2");
        foilx_params_set_str(p, "q1", "1");
        foilx_params_set_str(p, "q2", "1");
        model_d_t M;
        model_d_init(M, p);
        dyn_flow_t F;
        dyn_flow_init(F, M, 0, 0);
        double xs[4000], ys[4000];
        int n = dyn_flow_trace(xs, ys, 4000, F, -2 + 0.02 * cexp(I * 0.7), 1, 0.01, -5, 5, -5, 5, 0.01);
        int mono = n > 100;
        for (int k = 1; k < n; k++)
            mono &= creal(dyn_flow_w(F, xs[k] + I * ys[k])) > creal(dyn_flow_w(F, xs[k - 1] + I * ys[k - 1]));
        TEST_CHECK(mono, "potential not increasing along a streamline (%d points)", n);
    }
    foilx_params_clear(p);
    flint_randclear(st);
    return foilx_test_finish("t_dyn_flow");
}
