/* dyn_early: the polar form of (1.4) used by the proof agrees with
   model_d_eval (U and the radial derivative), the paper's case gets proven
   capture annuli, the inequality holds at sampled points (double), and
   trajectories decided early agree with full integration. */
#include <math.h>
#include <gsl/gsl_errno.h>
#include "harness.h"
#include "dyn_early.h"
#include "dyn_integrate.h"

int main(void)
{
    gsl_set_error_handler_off();
    flint_rand_t st;
    foilx_params_t p;
    model_d_t M;
    flint_randinit(st);
    foilx_params_init(p);
    for (int pc = 0; pc < 3; pc++)
    {
        if (pc == 1) { foilx_params_set_str(p, "q1", "-2"); foilx_params_set_str(p, "a", "3/2"); }
        if (pc == 2) { foilx_params_set_str(p, "q1", "1"); foilx_params_set_str(p, "q2", "1"); foilx_params_set_str(p, "R", "3/4"); }
        model_d_init(M, p);
        for (int it = 0; it < TEST_ITERS(100); it++)
        {
            int k = it % 2;
            double d = M->R * (1.001 + 3 * n_randint(st, 10001) / 10000.0), phi = 2 * M_PI * n_randint(st, 10001) / 10000.0;
            double x = (k == 0 ? -M->a : M->a) + d * cos(phi), y = d * sin(phi);
            if (!model_d_in_domain(M, x, y))
                continue;
            double U, dU, U2, g[2];
            dyn_early_polar_d(&U, &dU, p, k, d, phi);
            model_d_eval(&U2, g, NULL, M, x, y);
            double dU2 = cos(phi) * g[0] + sin(phi) * g[1];
            TEST_CHECK(fabs(U - U2) <= 1e-12 * fabs(U2) && fabs(dU - dU2) <= 1e-10 * (fabs(dU2) + hypot(g[0], g[1])),
                       "case %d source %d at d = %g, phi = %g: U %.15g vs %.15g, dU/dd %.15g vs %.15g",
                       pc, k, d, phi, U, U2, dU, dU2);
        }
    }
    foilx_params_clear(p);
    foilx_params_init(p);
    model_d_init(M, p);
    dyn_early_t e;
    int n = dyn_early_certify(e, p, 0.0, 1e-4, 64);
    TEST_CHECK(n == 2 && e->w[0] >= 0.25 && e->w[1] > 0, "paper's case: %d annuli, widths %g, %g", n, e->w[0], e->w[1]);
    for (int it = 0; it < TEST_ITERS(400); it++)
    {
        int k = it % 2;
        if (!e->ok[k])
            continue;
        double d = M->R * (1 + 1e-4) + e->w[k] * n_randint(st, 10001) / 10000.0, phi = M_PI * n_randint(st, 10001) / 5000.0;
        double x = (k == 0 ? -M->a : M->a) + d * cos(phi), y = d * sin(phi), U, g[2];
        model_d_eval(&U, g, NULL, M, x, y);
        double F = d * (cos(phi) * g[0] + sin(phi) * g[1]) + 2 * U;
        TEST_CHECK(F > 0, "F = %g <= 0 at d = %g, phi = %g (source %d)", F, d, phi, k);
    }
    /* Early decisions agree with full integration. */
    dyn_opts_t o1, o2;
    dyn_integrator_t I1, I2;
    dyn_opts_init(o1);
    dyn_opts_init(o2);
    o2->early = e;
    dyn_integrator_init(I1, M, o1);
    dyn_integrator_init(I2, M, o2);
    int nearly = 0;
    for (int it = 0; it < TEST_ITERS(60); it++)
    {
        double s[4] = { -5 + 10 * n_randint(st, 1001) / 1000.0, -4 + 8 * n_randint(st, 1001) / 1000.0, 0, 0 };
        if (!model_d_in_domain(M, s[0], s[1]))
            continue;
        dyn_result_t r1, r2;
        dyn_integrator_run(r1, I1, s, NULL, NULL);
        dyn_integrator_run(r2, I2, s, NULL, NULL);
        nearly += r2->early;
        TEST_CHECK(r1->outcome == r2->outcome, "(%g, %g): full %s, early %s", s[0], s[1],
                   dyn_outcome_name(r1->outcome), dyn_outcome_name(r2->outcome));
        if (r2->early)
            TEST_CHECK(r2->t <= r1->t && r1->t <= r2->t_contact * (1 + 1e-9),
                       "(%g, %g): contact at %.12g outside [%.12g, %.12g]", s[0], s[1], r1->t, r2->t, r2->t_contact);
        TEST_CHECK(r2->nsteps <= r1->nsteps, "early run took more steps");
    }
    TEST_CHECK(nearly > 10, "only %d runs decided early", nearly);
    dyn_integrator_clear(I1);
    dyn_integrator_clear(I2);
    foilx_params_clear(p);
    flint_randclear(st);
    return foilx_test_finish("t_dyn_early");
}
