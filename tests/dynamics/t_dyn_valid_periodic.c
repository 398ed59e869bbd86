/* dyn_valid_periodic: certified brake orbits of (2.1) (notes/validated.md).
   Checks: (a) members of the floating-point Lyapunov family (dyn_periodic):
   the certified period is within the float period's accuracy of it, and for the
   small-amplitude member near 2 pi/omega with the CERTIFIED omega; (b) a Fig. 5
   line (y = 1.8): the float brake point inside the certified x0 ball, 64 and 128
   bits overlap (x0, period, energy, the other turning point), and the
   derivative enclosure DG(X) contains the difference quotients of G (mean-value
   check, independent evaluations at two points/times); (c) the mirror-symmetric
   orbit on y = 3 (period 4 tau, the axis crossing box with y, p_x containing 0);
   (d) starts far from any orbit are not certified; (e) mutations: a wrongly
   signed dG/dx0 fails the mean-value check, and a remainder made 1e-6 times too
   small makes the tangent flow's step enclosures miss a 256-bit reference
   that they contain otherwise; (f) at a given energy (3-D Krawczyk): at the
   midpoint of the y = 9/5 energy ball the same orbit (x0, T overlap, the y0
   ball contains 9/5), the 3-D mean-value check of DG, the sign mutation
   caught, refusals; member 0 at its energy: T near 2 pi/omega. */
#include <math.h>
#include <gsl/gsl_errno.h>
#include "harness.h"
#include "dyn_periodic.h"
#include "dyn_valid_c1.h"
#include "dyn_valid_periodic.h"
#include "model.h"
#include "poly_equilibria.h"

static double mid(const arb_t x)
{
    return arf_get_d(arb_midref(x), ARF_RND_NEAR);
}

static double rad(const arb_t x)
{
    return mag_get_d(arb_radref(x));
}

/* |x - v| <= tol + rad(x) */
static int near(const arb_t x, double v, double tol)
{
    return fabs(mid(x) - v) <= tol + rad(x);
}

static void opts128(dyn_valid_periodic_opts_t o)
{
    dyn_valid_periodic_opts_init(o);
    o->v.prec = 128;
    o->v.order = 30;
    o->v.step_tol = 1e-28;
}

/* (G(b) - G(a))/(b - a) along x0 (at the exact time t) and along t (at x0 = m)
   must lie in the columns of DG over the box (mean value theorem) */
static int mvt_check(const dyn_valid_periodic_result_t r, const foilx_params_t p, const dyn_valid_opts_t vo,
                     int *fail_x, int *fail_t)
{
    arb_struct Ga[2], Gb[2], q[2];
    arb_t xa, xb;
    arf_t t, ta, tb, hx, ht;
    const char *why = NULL;
    int ok = 1;
    for (int i = 0; i < 2; i++)
    {
        arb_init(Ga + i); arb_init(Gb + i); arb_init(q + i);
    }
    arb_init(xa); arb_init(xb);
    arf_init(t); arf_init(ta); arf_init(tb); arf_init(hx); arf_init(ht);
    arf_set_mag(hx, arb_radref(r->box + 0));
    arf_set_mag(ht, arb_radref(r->box + 1));
    arf_set(t, arb_midref(r->box + 1));
    arb_set_arf(xa, arb_midref(r->box + 0));
    arb_sub_arf(xa, xa, hx, ARF_PREC_EXACT);
    arb_set_arf(xb, arb_midref(r->box + 0));
    arb_add_arf(xb, xb, hx, ARF_PREC_EXACT);
    *fail_x = *fail_t = 0;
    ok &= dyn_valid_periodic_eval(Ga, NULL, p, xa, r->y0, t, r->kind, vo, &why);
    ok &= dyn_valid_periodic_eval(Gb, NULL, p, xb, r->y0, t, r->kind, vo, &why);
    for (int i = 0; i < 2 && ok; i++)
    {
        arb_sub(q + i, Gb + i, Ga + i, vo->prec);
        arb_div_arf(q + i, q + i, hx, vo->prec);
        arb_mul_2exp_si(q + i, q + i, -1);
        if (!arb_overlaps(q + i, r->dg + 2 * i))
            (*fail_x)++;
    }
    arf_sub(ta, t, ht, ARF_PREC_EXACT, ARF_RND_DOWN);
    arf_add(tb, t, ht, ARF_PREC_EXACT, ARF_RND_DOWN);
    arb_set_arf(xa, arb_midref(r->box + 0));
    ok &= dyn_valid_periodic_eval(Ga, NULL, p, xa, r->y0, ta, r->kind, vo, &why);
    ok &= dyn_valid_periodic_eval(Gb, NULL, p, xa, r->y0, tb, r->kind, vo, &why);
    for (int i = 0; i < 2 && ok; i++)
    {
        arb_sub(q + i, Gb + i, Ga + i, vo->prec);
        arb_div_arf(q + i, q + i, ht, vo->prec);
        arb_mul_2exp_si(q + i, q + i, -1);
        if (!arb_overlaps(q + i, r->dg + 2 * i + 1))
            (*fail_t)++;
    }
    for (int i = 0; i < 2; i++)
    {
        arb_clear(Ga + i); arb_clear(Gb + i); arb_clear(q + i);
    }
    arb_clear(xa); arb_clear(xb);
    arf_clear(t); arf_clear(ta); arf_clear(tb); arf_clear(hx); arf_clear(ht);
    return ok;
}

/* the 3-D (energy) system: the difference quotients of G along x0, y0 (at the
   box's time midpoint) and t must lie in the columns of DG over the box */
static int mvt_check3(const dyn_valid_periodic_result_t r, const foilx_params_t p, const dyn_valid_opts_t vo,
                      int *fail)
{
    arb_struct Ga[3], Gb[3], q[3], Xa[3], Xb[3];
    arf_t h;
    const char *why = NULL;
    int ok = 1;
    for (int i = 0; i < 3; i++)
    {
        arb_init(Ga + i); arb_init(Gb + i); arb_init(q + i); arb_init(Xa + i); arb_init(Xb + i);
    }
    arf_init(h);
    *fail = 0;
    for (int j = 0; j < 3 && ok; j++)
    {
        for (int i = 0; i < 3; i++)
        {
            arb_set_arf(Xa + i, arb_midref(r->box + i));
            arb_set_arf(Xb + i, arb_midref(r->box + i));
        }
        arf_set_mag(h, arb_radref(r->box + j));
        arb_sub_arf(Xa + j, Xa + j, h, ARF_PREC_EXACT);
        arb_add_arf(Xb + j, Xb + j, h, ARF_PREC_EXACT);
        ok &= dyn_valid_periodic_eval_energy(Ga, NULL, p, Xa + 0, Xa + 1, r->E, arb_midref(Xa + 2), r->kind, vo, &why);
        ok &= dyn_valid_periodic_eval_energy(Gb, NULL, p, Xb + 0, Xb + 1, r->E, arb_midref(Xb + 2), r->kind, vo, &why);
        for (int i = 0; i < 3 && ok; i++)
        {
            arb_sub(q + i, Gb + i, Ga + i, vo->prec);
            arb_div_arf(q + i, q + i, h, vo->prec);
            arb_mul_2exp_si(q + i, q + i, -1);
            if (!arb_overlaps(q + i, r->dg + 3 * i + j))
                (*fail)++;
        }
    }
    for (int i = 0; i < 3; i++)
    {
        arb_clear(Ga + i); arb_clear(Gb + i); arb_clear(q + i); arb_clear(Xa + i); arb_clear(Xb + i);
    }
    arf_clear(h);
    return ok;
}

/* reference flow: order-30 Taylor at 256 bits on midpoints, steps <= 1/32 */
static void ref_flow(arb_ptr s, const model_arb_t M, const arb_t t0, const arb_t t1)
{
    enum { K = 30 };
    const slong prec = 256;
    arb_ptr c = _arb_vec_init(4 * (K + 1));
    arb_t dt, h;
    arb_init(dt); arb_init(h);
    arb_sub(dt, t1, t0, prec);
    long n = (long) ceil(mid(dt) * 32) + 1;
    arb_div_si(h, dt, n, prec);
    for (long j = 0; j < n; j++)
    {
        for (int i = 0; i < 4; i++)
            mag_zero(arb_radref(s + i));
        dyn_valid_taylor(c, M, s, K, prec);
        for (int i = 0; i < 4; i++)
        {
            arb_set(s + i, c + i * (K + 1) + K);
            for (int k = K - 1; k >= 0; k--)
            {
                arb_mul(s + i, s + i, h, prec);
                arb_add(s + i, s + i, c + i * (K + 1) + k, prec);
            }
        }
    }
    for (int i = 0; i < 4; i++)
        mag_zero(arb_radref(s + i));
    _arb_vec_clear(c, 4 * (K + 1));
    arb_clear(dt); arb_clear(h);
}

typedef struct
{
    model_arb_struct *M;
    arb_struct s[4], tp[1];
    long steps, comps, missed;
}
refobs_struct;

static int refobs(void *arg, const arb_t t0, const arb_t t1, arb_srcptr B, arb_srcptr s1)
{
    refobs_struct *R = arg;
    (void) t0; (void) B;
    ref_flow(R->s, R->M, R->tp, t1);
    arb_set(R->tp, t1);
    R->steps++;
    for (int i = 0; i < 4; i++)
    {
        R->comps++;
        if (!arb_contains(s1 + i, R->s + i))
            R->missed++;
    }
    return 0;
}

/* The tangent flow from (x0, y0, 0, 0) to t = 4 against the reference:
   returns the missed components; *vmiss the tangent components missed at t. */
static long ref_check(const foilx_params_t p, double x0, double y0, const dyn_valid_opts_t vo, long *steps, int *vmiss)
{
    model_arb_t M;
    refobs_struct R;
    arb_struct s0[4], v0[4], X1[4], V1[4], sa[4], sb[4];
    arf_t T;
    arb_t z, tt;
    const char *why = NULL;
    model_arb_init(M, p, 256);
    R.M = M;
    arb_init(R.tp);
    arb_init(z); arb_init(tt);
    arf_init(T);
    arf_set_ui(T, 4);
    for (int i = 0; i < 4; i++)
    {
        arb_init(R.s + i); arb_init(s0 + i); arb_init(v0 + i); arb_init(X1 + i); arb_init(V1 + i);
        arb_init(sa + i); arb_init(sb + i);
    }
    arb_set_d(s0 + 0, x0);
    arb_set_d(s0 + 1, y0);
    arb_one(v0 + 0);
    for (int i = 0; i < 4; i++)
        arb_set(R.s + i, s0 + i);
    R.steps = R.comps = R.missed = 0;
    int ok = dyn_valid_flow_tangent(X1, V1, NULL, NULL, p, s0, v0, T, NULL, vo, refobs, &R, NULL, NULL, &why);
    TEST_CHECK(ok, "tangent flow failed: %s", why ? why : "?");
    /* tangent reference: central difference at 256 bits, delta 2^-90 */
    arb_set(sa + 0, s0 + 0);
    arb_set(sb + 0, s0 + 0);
    arb_set(sa + 1, s0 + 1);
    arb_set(sb + 1, s0 + 1);
    arb_one(z);
    arb_mul_2exp_si(z, z, -90);
    arb_sub(sa + 0, sa + 0, z, 256);
    arb_add(sb + 0, sb + 0, z, 256);
    arb_set_ui(tt, 4);
    arb_zero(R.tp);
    ref_flow(sa, M, R.tp, tt);
    ref_flow(sb, M, R.tp, tt);
    *vmiss = 0;
    for (int i = 0; i < 4; i++)
    {
        arb_sub(z, sb + i, sa + i, 256);
        arb_mul_2exp_si(z, z, 89);
        if (!arb_contains(V1 + i, z))
            (*vmiss)++;
    }
    *steps = R.steps;
    for (int i = 0; i < 4; i++)
    {
        arb_clear(R.s + i); arb_clear(s0 + i); arb_clear(v0 + i); arb_clear(X1 + i); arb_clear(V1 + i);
        arb_clear(sa + i); arb_clear(sb + i);
    }
    arb_clear(R.tp);
    arb_clear(z); arb_clear(tt);
    arf_clear(T);
    model_arb_clear(M);
    return ok ? R.missed : -1;
}

int main(void)
{
    gsl_set_error_handler_off();
    foilx_params_t p;
    foilx_params_init(p);
    model_d_t Md;
    model_d_init(Md, p);
    dyn_periodic_opts_t so;
    dyn_periodic_opts_init(so);
    dyn_valid_periodic_opts_t o, o2;
    dyn_valid_periodic_opts_init(o);
    opts128(o2);
    dyn_valid_periodic_result_t r, r2;
    dyn_valid_periodic_result_init(r);
    dyn_valid_periodic_result_init(r2);
    arb_t y0, w;
    arb_init(y0); arb_init(w);

    /* (a) the floating-point family of the upper saddle x centre equilibrium */
    poly_equilibria_t eq;
    poly_equilibria_opts_t eo;
    poly_equilibria_init(eq);
    poly_equilibria_opts_init(eo);
    TEST_CHECK(poly_equilibria_solve(eq, p, eo) == POLY_CERTIFIED, "equilibria: %s", eq->reason);
    int k = -1;
    for (slong i = 0; i < eq->n && k < 0; i++)
        if (eq->eq[i].phase_type == PHASE_SADDLE_CENTER && mid(eq->eq[i].y) > 0)
            k = (int) i;
    TEST_CHECK(k >= 0, "no saddle x centre equilibrium with y > 0");
    if (k >= 0)
    {
        const int li = arb_is_zero(acb_realref(eq->eq[k].lambda[1])) ? 1 : 0;
        const acb_struct *lam = eq->eq[k].lambda[li];
        double ex = mid(eq->eq[k].x), ey = mid(eq->eq[k].y), hess[3];
        model_d_eval(NULL, NULL, hess, Md, ex, ey);
        dyn_periodic_family_opts_t fo;
        dyn_periodic_family_opts_init(fo);
        fo->members = 3;
        dyn_periodic_family_t F;
        dyn_periodic_family_init(F);
        TEST_CHECK(dyn_periodic_family_compute(F, Md, ex, ey, hess, mid(acb_imagref(lam)), NULL, 0, fo) == 0,
                   "family: %s", F->end_reason);
        arb_t T0, om;
        arb_init(T0);
        arb_init(om);
        if (li)
            arb_set(om, acb_imagref(eq->eq[k].lambda[1]));
        else
            arb_set(om, acb_imagref(eq->eq[k].lambda[0]));
        arb_const_pi(T0, 128);
        arb_mul_2exp_si(T0, T0, 1);
        arb_div(T0, T0, om, 128);   /* 2 pi/omega, certified */
        arb_clear(om);
        for (int j = 0; j < F->n; j += 2)
        {
            const dyn_periodic_orbit_struct *ob = &F->orb[j];
            TEST_CHECK(ob->nrest >= 1, "member %d: no brake point", j);
            if (ob->nrest < 1)
                continue;
            arb_set_d(y0, ob->rest[0][1]);
            int pr = dyn_valid_periodic_prove(r, p, y0, ob->rest[0][0], 0.5 * ob->T, DYN_VALID_BRAKE, o, NULL, NULL);
            TEST_CHECK(pr == 1, "member %d (y0 %.17g, x %.17g, T %.17g): not proven: %s", j, ob->rest[0][1],
                       ob->rest[0][0], ob->T, r->reason ? r->reason : "?");
            if (pr != 1)
                continue;
            printf("member %d: T = %.17g +/- %.3e (float %.17g), x0 +/- %.3e\n", j, mid(r->T), rad(r->T), ob->T, rad(r->x0));
            /* the float period is accurate to its closure/Newton tolerance (~1e-9 relative) */
            TEST_CHECK(near(r->T, ob->T, 1e-8 * ob->T), "member %d: certified T %.17g +/- %.3e, float %.17g", j,
                       mid(r->T), rad(r->T), ob->T);
            TEST_CHECK(near(r->x0, ob->rest[0][0], 1e-8), "member %d: x0 %.17g, float brake point %.17g", j, mid(r->x0),
                       ob->rest[0][0]);
            TEST_CHECK(near(r->E, ob->E, 1e-9), "member %d: E %.17g, float %.17g", j, mid(r->E), ob->E);
            TEST_CHECK(rad(r->T) < 1e-6 && rad(r->x0) < 1e-10, "member %d: wide balls (T %.3e, x0 %.3e)", j, rad(r->T),
                       rad(r->x0));
            if (j == 0)
            {
                /* small amplitude (1e-3 R): T = 2 pi/omega (1 + O(A^2)); measured 4e-7 relative */
                arb_sub(w, r->T, T0, 128);
                TEST_CHECK(fabs(mid(w)) + rad(w) <= 1e-5 * mid(T0) && fabs(mid(w)) > 1e-9 * mid(T0),
                           "small amplitude: T %.17g vs 2 pi/omega %.17g", mid(r->T), mid(T0));
                /* the same at the given energy E = 1/2^40-rounded member energy (exact dyadic) */
                arb_t Eg;
                arb_init(Eg);
                arb_set_d(Eg, ldexp(round(ldexp(ob->E, 40)), -40));
                dyn_valid_periodic_result_t re;
                dyn_valid_periodic_result_init(re);
                int pe = dyn_valid_periodic_prove_energy(re, p, Eg, ob->rest[0][0], ob->rest[0][1], 0.5 * ob->T,
                                                         DYN_VALID_BRAKE, o, NULL, NULL);
                TEST_CHECK(pe == 1, "small amplitude at E %.17g: %s", mid(Eg), re->reason ? re->reason : "?");
                if (pe)
                {
                    arb_sub(w, re->T, T0, 128);
                    TEST_CHECK(fabs(mid(w)) + rad(w) <= 1e-5 * mid(T0),
                               "small amplitude at E: T %.17g vs 2 pi/omega %.17g", mid(re->T), mid(T0));
                    TEST_CHECK(near(re->T, ob->T, 1e-6 * ob->T), "small amplitude at E: T %.17g, float member %.17g",
                               mid(re->T), ob->T);
                    printf("small amplitude at E = %.17g: T = %.17g +/- %.3e (2 pi/omega %.17g)\n", mid(Eg), mid(re->T),
                           rad(re->T), mid(T0));
                }
                dyn_valid_periodic_result_clear(re);
                arb_clear(Eg);
            }
        }
        arb_clear(T0);
        dyn_periodic_family_clear(F);
    }
    poly_equilibria_clear(eq);

    /* (b) the Fig. 5 line y = 1.8 (exact rational 9/5: a ball) */
    {
        fmpq_t q;
        fmpq_init(q);
        fmpq_set_si(q, 9, 5);
        arb_set_fmpq(y0, q, 256);
        fmpq_clear(q);
        double x = 1.4421984615525, t = 25.3244827, pres;
        TEST_CHECK(dyn_periodic_d_brake_on_line(&x, &t, &pres, Md, 1.8, so) == 0, "float brake orbit on y = 1.8");
        TEST_CHECK(dyn_valid_periodic_prove(r, p, y0, x, t, DYN_VALID_BRAKE, o, NULL, NULL) == 1, "y = 1.8, 64 bits: %s",
                   r->reason ? r->reason : "?");
        TEST_CHECK(dyn_valid_periodic_prove(r2, p, y0, x, t, DYN_VALID_BRAKE, o2, NULL, NULL) == 1,
                   "y = 1.8, 128 bits: %s", r2->reason ? r2->reason : "?");
        if (r->proven && r2->proven)
        {
            TEST_CHECK(near(r->x0, x, 1e-10) && near(r->T, 2 * t, 1e-8 * t), "float (%.17g, %.17g) vs x0 %.17g, T %.17g",
                       x, 2 * t, mid(r->x0), mid(r->T));
            TEST_CHECK(arb_overlaps(r->x0, r2->x0) && arb_overlaps(r->T, r2->T) && arb_overlaps(r->E, r2->E),
                       "64/128 bits disjoint: x0 %.17g/%.17g, T %.17g/%.17g", mid(r->x0), mid(r2->x0), mid(r->T), mid(r2->T));
            for (int i = 0; i < 4; i++)
                TEST_CHECK(arb_overlaps(r->ret + i, r2->ret + i), "the other turning point, component %d", i);
            TEST_CHECK(rad(r2->T) < 1e-15 && rad(r2->x0) < 1e-18, "128 bits: T +/- %.3e, x0 +/- %.3e", rad(r2->T),
                       rad(r2->x0));
            /* the other turning point of notes/dynamics.md: (1.073051, 0.985016), p = 0 */
            TEST_CHECK(near(r->ret + 0, 1.073051, 1e-6) && near(r->ret + 1, 0.985016, 1e-6), "other turning point %.10g %.10g",
                       mid(r->ret + 0), mid(r->ret + 1));
            /* energy: H at the turning point is U there (p = 0) and equals E */
            int fx, ft;
            TEST_CHECK(mvt_check(r2, p, &o2->v, &fx, &ft) && fx == 0 && ft == 0,
                       "mean-value check of DG: %d, %d columns missed", fx, ft);
            printf("y = 1.8: x0 = %.17g +/- %.3e, T = %.17g +/- %.3e (64 bits); T +/- %.3e (128 bits); steps %ld, %ld\n",
                   mid(r->x0), rad(r->x0), mid(r->T), rad(r->T), rad(r2->T), r->nsteps, r2->nsteps);

            /* (g) the least period: 2 tau* at both precisions; the double cover (the same equations
               p = 0 hold at 2 tau*) is proven as an orbit, but not least (p(tau*) = 0 inside); a fake
               zero of p (a widened enclosure) is not least either */
            TEST_CHECK(r->least == 1 && r2->least == 1, "y = 1.8: least period not proven: %s / %s",
                       r->least_reason ? r->least_reason : "-", r2->least_reason ? r2->least_reason : "-");
            TEST_CHECK(r->least_t0 > 0 && r->least_t0 <= r->least_t1 && r->least_t1 < mid(r->tau),
                       "least regions: (0, %.6g] mean value, to %.6g enclosures, tau %.6g", r->least_t0, r->least_t1,
                       mid(r->tau));
            printf("y = 1.8 least: mean value on (0, %.6g], enclosures to %.6g, mean value to tau = %.6g\n", r->least_t0,
                   r->least_t1, mid(r->tau));
            {
                dyn_valid_periodic_result_t rd;
                dyn_valid_periodic_result_init(rd);
                int pd = dyn_valid_periodic_prove(rd, p, y0, x, 2 * t, DYN_VALID_BRAKE, o, NULL, NULL);
                TEST_CHECK(pd == 1, "double cover (tau = 2 tau*) not proven: %s", rd->reason ? rd->reason : "?");
                if (pd)
                {
                    arb_t T2;
                    arb_init(T2);
                    arb_mul_2exp_si(T2, r->T, 1);
                    TEST_CHECK(arb_overlaps(rd->T, T2) && arb_overlaps(rd->x0, r->x0), "double cover: T %.17g vs 2 T %.17g",
                               mid(rd->T), mid(T2));
                    arb_clear(T2);
                    TEST_CHECK(rd->least == 0 && rd->least_reason, "double cover T = %.17g claimed least", mid(rd->T));
                    printf("double cover: T = %.17g, least %d (%s)\n", mid(rd->T), rd->least,
                           rd->least_reason ? rd->least_reason : "-");
                }
                dyn_valid_periodic_opts_t of;
                dyn_valid_periodic_opts_init(of);
                of->mutate = 2;
                int pf = dyn_valid_periodic_prove(rd, p, y0, x, t, DYN_VALID_BRAKE, of, NULL, NULL);
                TEST_CHECK(pf == 1 && rd->least == 0 && rd->least_reason, "fake zero of p: proven %d, least %d", pf,
                           rd->least);
                printf("fake zero of p: least %d (%s)\n", rd->least, rd->least_reason ? rd->least_reason : "-");
                dyn_valid_periodic_result_clear(rd);
            }

            /* (e1) mutation: wrongly signed dG/dx0 */
            dyn_valid_periodic_opts_t om;
            opts128(om);
            om->mutate = 1;
            dyn_valid_periodic_result_t rm;
            dyn_valid_periodic_result_init(rm);
            int pm = dyn_valid_periodic_prove(rm, p, y0, x, t, DYN_VALID_BRAKE, om, NULL, NULL);
            TEST_CHECK(mvt_check(rm, p, &o2->v, &fx, &ft) && fx == 2, "mutated derivative not caught (%d of 2 missed)", fx);
            printf("mutation (sign of dG/dx0): Krawczyk %s, mean-value check missed %d of 2\n",
                   pm ? "accepted" : "refused", fx);
            dyn_valid_periodic_result_clear(rm);

            /* (f) at a given energy: E an exact dyadic inside the 128-bit line energy ball, 3-D Krawczyk from
               the line's float guess; the same orbit (x0 balls overlap, y0 ball contains 9/5, periods overlap) */
            arb_t Eg;
            arb_init(Eg);
            arb_set_arf(Eg, arb_midref(r2->E));
            dyn_valid_periodic_result_t re;
            dyn_valid_periodic_result_init(re);
            TEST_CHECK(dyn_valid_periodic_prove_energy(re, p, Eg, x, 1.8, t, DYN_VALID_BRAKE, o, NULL, NULL) == 1,
                       "energy %.17g, 64 bits: %s", mid(Eg), re->reason ? re->reason : "?");
            if (re->proven)
            {
                TEST_CHECK(re->dim == 3 && arb_overlaps(re->x0, r->x0) && arb_overlaps(re->x0, r2->x0)
                           && arb_contains(re->y0, y0) && arb_overlaps(re->T, r->T) && arb_overlaps(re->T, r2->T),
                           "energy mode: x0 %.17g +/- %.3e, y0 %.17g +/- %.3e, T %.17g +/- %.3e against the line proof",
                           mid(re->x0), rad(re->x0), mid(re->y0), rad(re->y0), mid(re->T), rad(re->T));
                TEST_CHECK(arb_equal(re->E, Eg), "the energy is not the given one");
                TEST_CHECK(rad(re->y0) < 1e-9 && rad(re->T) < 1e-6, "wide: y0 +/- %.3e, T +/- %.3e", rad(re->y0),
                           rad(re->T));
                /* U over the start box contains E; the other turning point has p = 0 */
                arb_t U;
                arb_init(U);
                model_arb_t Ma;
                model_arb_init(Ma, p, 128);
                model_arb_eval(U, NULL, NULL, Ma, re->x0, re->y0, 128);
                TEST_CHECK(arb_contains(U, Eg), "U(x0, y0) misses E");
                model_arb_clear(Ma);
                arb_clear(U);
                for (int i = 0; i < 4; i++)
                    TEST_CHECK(arb_overlaps(re->ret + i, r->ret + i), "energy mode: other turning point %d", i);
                TEST_CHECK(re->least == 1, "energy mode: least period not proven: %s",
                           re->least_reason ? re->least_reason : "-");
                int f3;
                TEST_CHECK(mvt_check3(re, p, &o->v, &f3) && f3 == 0, "3-D mean-value check: %d entries missed", f3);
                printf("energy %.17g: x0 = %.17g +/- %.3e, y0 = %.17g +/- %.3e, T = %.17g +/- %.3e, steps %ld\n",
                       mid(Eg), mid(re->x0), rad(re->x0), mid(re->y0), rad(re->y0), mid(re->T), rad(re->T), re->nsteps);
                /* mutation in 3-D: the wrongly signed dG/dx0 column is caught by the mean-value check */
                dyn_valid_periodic_opts_t om3;
                dyn_valid_periodic_opts_init(om3);
                om3->mutate = 1;
                int pm3 = dyn_valid_periodic_prove_energy(re, p, Eg, x, 1.8, t, DYN_VALID_BRAKE, om3, NULL, NULL);
                TEST_CHECK(mvt_check3(re, p, &o->v, &f3) && f3 >= 2, "3-D mutation not caught (%d missed)", f3);
                printf("3-D mutation: Krawczyk %s, mean-value check missed %d of 9\n", pm3 ? "accepted" : "refused", f3);
            }
            /* a far guess and a guess at the wrong time are refused */
            TEST_CHECK(dyn_valid_periodic_prove_energy(re, p, Eg, 1.7, 1.8, t, DYN_VALID_BRAKE, o, NULL, NULL) == 0
                       && re->reason, "energy mode: a far start certified");
            TEST_CHECK(dyn_valid_periodic_prove_energy(re, p, Eg, x, 1.8, 18, DYN_VALID_BRAKE, o, NULL, NULL) == 0,
                       "energy mode: a wrong time certified");
            TEST_CHECK(dyn_valid_periodic_prove_energy(re, p, Eg, x, NAN, t, DYN_VALID_BRAKE, o, NULL, NULL) == 0,
                       "energy mode: NaN accepted");
            dyn_valid_periodic_result_clear(re);
            arb_clear(Eg);
        }
    }

    /* (c) the mirror-symmetric orbit through y = 3 */
    {
        arb_set_ui(y0, 3);
        double x = 2.2725833708326, t = 29.0284, pres;
        TEST_CHECK(dyn_periodic_d_brake_mirror_on_line(&x, &t, &pres, Md, 3, so) == 0, "float mirror orbit on y = 3");
        TEST_CHECK(dyn_valid_periodic_prove(r, p, y0, x, t, DYN_VALID_BRAKE_MIRROR, o, NULL, NULL) == 1, "y = 3: %s",
                   r->reason ? r->reason : "?");
        if (r->proven)
        {
            TEST_CHECK(near(r->T, 4 * t, 4e-8 * t) && near(r->x0, x, 1e-10), "mirror: T %.17g vs %.17g", mid(r->T), 4 * t);
            TEST_CHECK(arb_contains_zero(r->ret + 1) && arb_contains_zero(r->ret + 2) && mid(r->ret + 0) > 0.79
                       && mid(r->ret + 0) < 0.85, "axis crossing at %.10g", mid(r->ret + 0));
            TEST_CHECK(r->least == 1, "y = 3: least period not proven: %s", r->least_reason ? r->least_reason : "-");
            printf("y = 3 (mirror): x0 = %.17g +/- %.3e, T = %.17g +/- %.3e, axis crossing x = %.12g\n", mid(r->x0),
                   rad(r->x0), mid(r->T), rad(r->T), mid(r->ret + 0));
        }
    }

    /* (d) not certified: far from the curve, a wrong time, the wrong kind, bad input */
    {
        arb_set_d(y0, 1.8);
        TEST_CHECK(dyn_valid_periodic_prove(r, p, y0, 1.7, 25.32, DYN_VALID_BRAKE, o, NULL, NULL) == 0 && r->reason,
                   "a start far from the curve was certified");
        printf("far start: %s\n", r->reason ? r->reason : "?");
        TEST_CHECK(dyn_valid_periodic_prove(r, p, y0, 1.4421984615525, 18, DYN_VALID_BRAKE, o, NULL, NULL) == 0,
                   "a wrong return time was certified");
        TEST_CHECK(dyn_valid_periodic_prove(r, p, y0, 1.4421984615525, 12.66, DYN_VALID_BRAKE_MIRROR, o, NULL, NULL) == 0,
                   "the Lyapunov orbit was certified as mirror-symmetric");
        TEST_CHECK(dyn_valid_periodic_prove(r, p, y0, 1.44, -1, DYN_VALID_BRAKE, o, NULL, NULL) == 0 && r->reason,
                   "negative time accepted");
        TEST_CHECK(dyn_valid_periodic_prove(r, p, y0, NAN, 1, DYN_VALID_BRAKE, o, NULL, NULL) == 0, "NaN accepted");
        arb_zero(y0);
        TEST_CHECK(dyn_valid_periodic_prove(r, p, y0, -2, 1, DYN_VALID_BRAKE, o, NULL, NULL) == 0 && r->reason,
                   "a start on a source accepted");
    }

    /* (e2) mutation of the remainder in a remainder-dominated configuration */
    {
        dyn_valid_opts_t vo;
        dyn_valid_opts_init(vo);
        vo->prec = 128;
        vo->order = 6;
        vo->step_tol = 1e-13;
        long st, miss;
        int vm;
        miss = ref_check(p, 1.4421984615525, 1.8, vo, &st, &vm);
        TEST_CHECK(miss == 0 && vm == 0, "correct remainder: %ld of %ld state components, %d tangent components missed",
                   miss, 4 * st, vm);
        printf("reference: %ld steps, %ld state components missed, %d tangent\n", st, miss, vm);
        vo->remainder_scale = 1e-6;
        miss = ref_check(p, 1.4421984615525, 1.8, vo, &st, &vm);
        TEST_CHECK(miss > 0, "mutated remainder not caught (%ld steps, tangent missed %d)", st, vm);
        printf("mutated remainder: %ld of %ld state components missed, %d of 4 tangent\n", miss, 4 * st, vm);
    }

    arb_clear(y0); arb_clear(w);
    dyn_valid_periodic_result_clear(r);
    dyn_valid_periodic_result_clear(r2);
    foilx_params_clear(p);
    return foilx_test_finish("t_dyn_valid_periodic");
}
