/* dyn_manifold: on lines of the Fig. 5 window (parameters (2.1), p = 0) the
   left/right basin boundary found by bisection on the outcome agrees with
   the brake point of a periodic orbit found by Newton, to 1e-9 (the stated
   tolerance of notes/dynamics.md, "The separating curve of Fig. 5"): a
   Lyapunov orbit of the saddle x centre equilibrium (half-period brake
   orbit) for energies between the saddle and the saddle x saddle
   equilibrium, a mirror-symmetric brake orbit above. Each line has one
   left/right change. The energies are placed against the CERTIFIED
   equilibrium values. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "harness.h"
#include "dyn_manifold.h"
#include "poly_equilibria.h"

int main(void)
{
    gsl_set_error_handler_off();
    foilx_params_t p;
    foilx_params_init(p);
    poly_equilibria_t eq;
    poly_equilibria_opts_t eo;
    poly_equilibria_init(eq);
    poly_equilibria_opts_init(eo);
    TEST_CHECK(poly_equilibria_solve(eq, p, eo) == POLY_CERTIFIED, "equilibria: %s", eq->reason);
    double Us = NAN, Umax = NAN;
    for (slong i = 0; i < eq->n; i++)
    {
        double U = arf_get_d(arb_midref(eq->eq[i].U), ARF_RND_NEAR);
        if (eq->eq[i].phase_type == PHASE_SADDLE_CENTER)
            Us = U;
        if (eq->eq[i].phase_type == PHASE_SADDLE_SADDLE)
            Umax = U;
    }
    TEST_CHECK(isfinite(Us) && isfinite(Umax) && Us < Umax, "U_s %g, U_max %g", Us, Umax);
    model_d_t M;
    model_d_init(M, p);
    dyn_opts_t io;
    dyn_opts_init(io);
    io->tmax = 400;
    dyn_periodic_opts_t po;
    dyn_periodic_opts_init(po);
    const double ys[3] = { 1.3, -1.8, 3.0 };
    const int kinds[3] = { 1, 1, 2 };
    for (int i = 0; i < 3; i++)
    {
        dyn_manifold_point_struct pt;
        int r = dyn_manifold_fig5_line(&pt, M, ys[i], -1, 4, 50, 1e-10, io, po);
        TEST_CHECK(r == 0 && pt.nchanges == 1, "y = %g: status %d, %d label changes", ys[i], r, pt.nchanges);
        TEST_CHECK(pt.left_side == DYN_FALLS_LEFT, "y = %g: low-x side falls %d", ys[i], pt.left_side);
        TEST_CHECK(pt.kind == kinds[i], "y = %g: orbit kind %d, expected %d", ys[i], pt.kind, kinds[i]);
        TEST_CHECK(pt.dist <= 1e-9, "y = %g: boundary %.15g, brake point %.15g, distance %.3e", ys[i], pt.x_boundary,
                   pt.x_orbit, pt.dist);
        TEST_CHECK(pt.residual <= 1e-10, "y = %g: residual %.3e", ys[i], pt.residual);
        if (kinds[i] == 1 && pt.kind == 1)
        {
            /* the stable manifold of this Lyapunov orbit, both branches, from
               d and d/2: no brake point (p = 0) away from the orbit, and the
               |p| minima it passes scale with d (they are the passages near
               the orbit's own turning points: the linear approximation) */
            dyn_periodic_orbit_struct orb;
            memset(&orb, 0, sizeof orb);
            orb.s[0] = pt.x_orbit;
            orb.s[1] = pt.y;
            orb.T = pt.T;
            TEST_CHECK(dyn_periodic_d_measure(&orb, M, NULL, 0, po) == 0 && orb.closure <= 1e-9, "y = %g: orbit closure %.3e",
                       ys[i], orb.closure);
            dyn_manifold_opts_t mo;
            dyn_manifold_opts_init(mo);
            mo->nu = 100;
            mo->tmax = 300;
            for (int br = -1; br <= 1; br += 2)
            {
                double pm[2];
                dyn_manifold_brake_struct b[16];
                mo->branch = br;
                for (int h = 0; h < 2; h++)
                {
                    mo->d = h ? 5e-7 : 1e-6;
                    int nb = dyn_manifold_orbit_brake(b, 16, pm + h, M, &orb, mo);
                    TEST_CHECK(nb == 0, "y = %g branch %d d %g: %d brake points on W^s", ys[i], br, mo->d, nb);
                }
                TEST_CHECK(pm[0] / pm[1] > 1.8 && pm[0] / pm[1] < 2.2, "y = %g branch %d: min |p| %.3e (d) vs %.3e (d/2)",
                           ys[i], br, pm[0], pm[1]);
            }
            TEST_CHECK(pt.E > Us && pt.E < Umax, "y = %g: E %.10g outside (U_s, U_max)", ys[i], pt.E);
            /* the other brake point lies on the same energy level */
            TEST_CHECK(fabs(model_d_U(M, pt.other[0], pt.other[1]) - pt.E) <= 1e-9, "y = %g: other brake point", ys[i]);
        }
        else
        {
            TEST_CHECK(pt.E > Umax, "y = %g: E %.10g below U_max", ys[i], pt.E);
            TEST_CHECK(fabs(pt.other[1]) <= 1e-9, "y = %g: axis crossing at y = %.3e", ys[i], pt.other[1]);
        }
    }
    poly_equilibria_clear(eq);
    foilx_params_clear(p);
    return foilx_test_finish("t_dyn_manifold");
}
