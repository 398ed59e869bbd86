/* dyn_periodic: the Lyapunov family of the saddle x centre equilibrium of
   (2.1) in the upper half plane. Checks: the small-amplitude period against
   2 pi / omega from the CERTIFIED eigenvalue (poly_equilibria), directly and
   extrapolated to E = U0; every member closes to 1e-10 and conserves H to
   1e-10 (recomputed here by an independent state-only integration); the
   monodromy is symplectic (det 1, the non-trivial pair's product 1) and has
   the trivial pair at 1; the brake points have p = 0 and U = E; the half
   period from a brake point (dyn_periodic_d_brake_on_line) gives T and the
   same point; the mirror family (y -> -y) has the same periods. */
#include <math.h>
#include <gsl/gsl_errno.h>
#include "harness.h"
#include "dyn_periodic.h"
#include "model.h"
#include "poly_equilibria.h"

static double mid(const arb_t x)
{
    return arf_get_d(arb_midref(x), ARF_RND_NEAR);
}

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
    model_d_t M;
    model_d_init(M, p);
    int k = -1, km = -1;
    double others[16];
    int no = 0;
    for (slong i = 0; i < eq->n; i++)
    {
        if (eq->eq[i].phase_type == PHASE_SADDLE_CENTER && mid(eq->eq[i].y) > 0)
            k = (int) i;
        else if (eq->eq[i].phase_type == PHASE_SADDLE_CENTER)
            km = (int) i;
        if (no < 8)
        {
            others[2 * no] = mid(eq->eq[i].x);
            others[2 * no + 1] = mid(eq->eq[i].y);
            no++;
        }
    }
    TEST_CHECK(k >= 0 && km >= 0, "no saddle x centre pair (k %d, km %d)", k, km);
    if (k < 0 || km < 0)
        return foilx_test_finish("t_dyn_periodic");
    /* omega: the certified lambda = +- i omega of the centre direction */
    const acb_struct *lam = eq->eq[k].lambda[1];
    TEST_CHECK(arb_is_zero(acb_realref(lam)) || arb_contains_zero(acb_realref(lam)), "centre eigenvalue not imaginary");
    double omega = mid(acb_imagref(lam)), T0 = 2 * M_PI / omega;
    double ex = mid(eq->eq[k].x), ey = mid(eq->eq[k].y), hess[3];
    model_d_eval(NULL, NULL, hess, M, ex, ey);
    /* the other equilibria for the end test: all but this one */
    double oth[16];
    int nn = 0;
    for (int i = 0; i < no; i++)
        if (hypot(others[2 * i] - ex, others[2 * i + 1] - ey) > 1e-6)
        {
            oth[2 * nn] = others[2 * i];
            oth[2 * nn + 1] = others[2 * i + 1];
            nn++;
        }
    dyn_periodic_family_opts_t fo;
    dyn_periodic_family_opts_init(fo);
    fo->members = 14;
    dyn_periodic_family_t F;
    dyn_periodic_family_init(F);
    TEST_CHECK(dyn_periodic_family_compute(F, M, ex, ey, hess, omega, oth, nn, fo) == 0, "family: %s", F->end_reason);
    TEST_CHECK(F->n == fo->members, "members %d (end %s: %s)", F->n, dyn_periodic_end_name(F->end), F->end_reason);
    if (F->n >= 3)
    {
        const dyn_periodic_orbit_struct *o1 = &F->orb[0], *o2 = &F->orb[1];
        double U0 = model_d_U(M, ex, ey);
        TEST_CHECK(fabs(o1->T - T0) <= 1e-5 * T0, "first period %.15g vs 2 pi/omega %.15g", o1->T, T0);
        /* T is smooth in E at the equilibrium: linear extrapolation to E = U0 */
        double Text = o1->T - (o2->T - o1->T) / (o2->E - o1->E) * (o1->E - U0);
        TEST_CHECK(fabs(Text - T0) <= 1e-7 * T0, "extrapolated period %.15g vs %.15g (diff %.3e)", Text, T0, Text - T0);
        TEST_CHECK(F->orb[F->n - 1].E > o1->E + 1e-4, "the family did not grow in energy (%.10g .. %.10g)", o1->E,
                   F->orb[F->n - 1].E);
    }
    dyn_periodic_opts_t so;
    dyn_periodic_opts_init(so);
    for (int i = 0; i < F->n; i++)
    {
        const dyn_periodic_orbit_struct *o = &F->orb[i];
        double s1[4], dr;
        TEST_CHECK(dyn_periodic_d_flow(s1, NULL, &dr, M, o->s, o->T, so) == 0, "member %d: flow failed", i);
        double cl = 0;
        for (int j = 0; j < 4; j++)
            cl = fmax(cl, fabs(s1[j] - o->s[j]));
        TEST_CHECK(cl <= 1e-10 && o->closure <= 1e-10, "member %d: closure %.3e (stored %.3e)", i, cl, o->closure);
        TEST_CHECK(dr <= 1e-10 * fabs(o->E) && o->drift <= 1e-10 * fabs(o->E), "member %d: energy drift %.3e", i, dr);
        TEST_CHECK(fabs(model_d_hamiltonian(M, o->s) - o->E) <= 1e-14, "member %d: E %.17g vs H(s)", i, o->E);
        TEST_CHECK(fabs(o->det - 1) <= 1e-6, "member %d: det Phi = %.12g", i, o->det);
        double pr = o->mult_re[2] * o->mult_re[3] - o->mult_im[2] * o->mult_im[3];
        TEST_CHECK(fabs(pr - 1) <= 1e-6, "member %d: product of the non-trivial pair %.12g", i, pr);
        for (int j = 0; j < 2; j++)
            TEST_CHECK(hypot(o->mult_re[j] - 1, o->mult_im[j]) <= 1e-3, "member %d: trivial multiplier %d = %.6g%+.6gi",
                       i, j, o->mult_re[j], o->mult_im[j]);
        /* a saddle-type (hyperbolic) orbit: multiplier ~ exp(lambda T) */
        TEST_CHECK(!o->stable && o->trace > 2, "member %d: trace %.6g", i, o->trace);
        TEST_CHECK(o->nrest == 2, "member %d: %d brake points", i, o->nrest);
        for (int j = 0; j < o->nrest; j++)
        {
            TEST_CHECK(o->rest_p[j] <= 1e-7, "member %d: |p| = %.3e at brake point %d", i, o->rest_p[j], j);
            double U = model_d_U(M, o->rest[j][0], o->rest[j][1]);
            TEST_CHECK(fabs(U - o->E) <= 1e-10, "member %d: U - E = %.3e at brake point %d", i, U - o->E, j);
        }
        if (o->nrest == 2)
            TEST_CHECK(fabs(fabs(o->rest_t[1] - o->rest_t[0]) - 0.5 * o->T) <= 1e-6 * o->T,
                       "member %d: brake times %.10g, %.10g, T %.10g", i, o->rest_t[0], o->rest_t[1], o->T);
    }
    /* brake-orbit Newton on the line through a member's brake point */
    if (F->n >= 10)
    {
        const dyn_periodic_orbit_struct *o = &F->orb[9];
        double y = o->rest[0][1], x = o->rest[0][0] + 1e-4, t = 0.5 * o->T * (1 + 1e-4), pres;
        TEST_CHECK(dyn_periodic_d_brake_on_line(&x, &t, &pres, M, y, so) == 0, "brake_on_line failed");
        TEST_CHECK(fabs(x - o->rest[0][0]) <= 1e-9, "brake point %.15g vs %.15g", x, o->rest[0][0]);
        TEST_CHECK(fabs(2 * t - o->T) <= 1e-8 * o->T, "2 t = %.15g vs T = %.15g", 2 * t, o->T);
        double tn, pm;
        TEST_CHECK(dyn_periodic_d_next_rest(&tn, &pm, M, o->rest[0][0], y, 1.0, o->T, so) == 0, "next_rest failed");
        TEST_CHECK(fabs(tn - 0.5 * o->T) <= 1e-6 * o->T && pm <= 1e-6, "next rest at %.12g (T/2 = %.12g), |p| %.3e", tn,
                   0.5 * o->T, pm);
    }
    /* the half-period brake continuation (forced: full-period steps that
       never converge): the same family, T(E) against the members above */
    {
        dyn_periodic_family_opts_t bo;
        dyn_periodic_family_opts_init(bo);
        bo->members = 8;
        bo->ds = bo->ds_min = bo->ds_max = 0.3;
        dyn_periodic_family_t B;
        dyn_periodic_family_init(B);
        TEST_CHECK(dyn_periodic_family_compute(B, M, ex, ey, hess, omega, oth, nn, bo) == 0, "brake family: %s",
                   B->end_reason);
        TEST_CHECK(B->n == 8 && B->brake_from == 1, "brake family: %d members, brake from %d (%s)", B->n, B->brake_from,
                   B->end_reason);
        int compared = 0;
        for (int i = 1; i < B->n; i++)
        {
            const dyn_periodic_orbit_struct *o = &B->orb[i];
            TEST_CHECK(o->E > B->orb[i - 1].E && o->T > B->orb[i - 1].T, "brake member %d: E %.12g T %.12g not increasing",
                       i, o->E, o->T);
            TEST_CHECK(o->closure <= 1e-9 && fabs(o->det - 1) <= 1e-6, "brake member %d: closure %.3e det %.12g", i,
                       o->closure, o->det);
            TEST_CHECK(o->nrest == 2 && hypot(o->s[2], o->s[3]) == 0, "brake member %d: not started at rest", i);
            for (int j = 1; j < F->n; j++)
                if (F->orb[j - 1].E <= o->E && o->E <= F->orb[j].E)
                {
                    const dyn_periodic_orbit_struct *a = &F->orb[j - 1], *b = &F->orb[j];
                    double Ti = a->T + (b->T - a->T) * (o->E - a->E) / (b->E - a->E);
                    TEST_CHECK(fabs(Ti - o->T) <= 1e-5 * o->T, "brake member %d: T %.12g vs full-period family %.12g", i,
                               o->T, Ti);
                    compared++;
                }
        }
        TEST_CHECK(compared >= 2, "only %d brake members inside the full-period family's energies", compared);
        dyn_periodic_family_clear(B);
    }
    /* the mirror family: the same periods */
    double exm = mid(eq->eq[km].x), eym = mid(eq->eq[km].y), hm[3];
    model_d_eval(NULL, NULL, hm, M, exm, eym);
    dyn_periodic_family_t G;
    dyn_periodic_family_init(G);
    fo->members = 3;
    TEST_CHECK(dyn_periodic_family_compute(G, M, exm, eym, hm, omega, oth, 0, fo) == 0, "mirror family: %s", G->end_reason);
    for (int i = 0; i < G->n && i < F->n; i++)
    {
        TEST_CHECK(fabs(G->orb[i].T - F->orb[i].T) <= 1e-8 * F->orb[i].T, "mirror member %d: T %.15g vs %.15g", i,
                   G->orb[i].T, F->orb[i].T);
        TEST_CHECK(fabs(G->orb[i].E - F->orb[i].E) <= 1e-12, "mirror member %d: E", i);
    }
    /* bad options are refused */
    char msg[256];
    fo->members = 0;
    TEST_CHECK(!dyn_periodic_family_opts_validate(fo, msg, sizeof msg), "members 0 accepted");
    dyn_periodic_family_clear(G);
    dyn_periodic_family_clear(F);
    poly_equilibria_clear(eq);
    foilx_params_clear(p);
    return foilx_test_finish("t_dyn_periodic");
}
