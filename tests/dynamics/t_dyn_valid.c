/* dyn_valid: the validated integrator and its certified outcomes.
   0. the series of the field against model_arb (independent jets): order 1
      is the right-hand side, order 2 of p involves the Hessian;
   a. the invariant line y = p_y = 0: the contact-time ball overlaps the
      quadrature t = int dx / sqrt(2 (E - U(x, 0))/mu), computed independently
      with acb_calc_integrate (starts with nonzero velocity; the last piece
      [x_c, x_c + delta] next to the circle is bounded by delta times an upper
      bound of the integrand there);
   b. the state enclosures at every step end contain a non-rigorous reference
      (and are within 1e-10 of GSL rk8pd at 1e-13, an independent field)
      (fixed-order-30 Taylor steps at 256 bits on midpoints, steps with a
      truncation estimate below 1e-45), random starts, two configurations:
      the default (64 bits, K = 20) and a remainder-dominated one (128 bits,
      K = 6, where the truncation error is far above the rounding);
   c. mutation: with the remainder multiplied by 1e-6 (test hook) the
      remainder-dominated configuration of (b) must miss the reference;
   d. certified labels agree with dyn_integrate's wherever both decide, on
      fixed-seed rest starts of Fig. 5 (2.1, [-5, 5] x [-4, 4]), and a proven
      escape. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <acb_calc.h>
#include "harness.h"
#include "dyn_valid.h"
#include "dyn_integrate.h"

/* ---- (a) quadrature along y = 0 ---- */

typedef struct
{
    arb_t a, q1, q2, R, c, mu, E;
}
line_param;

/* U(z, 0) of (1.4), written out again for complex z (principal logarithms;
   holomorphic where their arguments have positive real part). */
static int line_integrand(acb_ptr res, const acb_t z, void *param, slong order, slong prec)
{
    line_param *P = param;
    acb_t D1, D2, t, u, U;
    int analytic = order != 0;
    if (order > 1)
        flint_abort();
    acb_init(D1); acb_init(D2); acb_init(t); acb_init(u); acb_init(U);
    acb_add_arb(D1, z, P->a, prec);
    acb_sqr(D1, D1, prec);
    acb_sub_arb(D2, z, P->a, prec);
    acb_sqr(D2, D2, prec);
    /* q1^2 ln(1 - R^2/D1) + q2^2 ln(1 - R^2/D2) */
    acb_set_arb(t, P->R);
    acb_sqr(t, t, prec);
    acb_div(u, t, D1, prec);
    acb_sub_ui(u, u, 1, prec);
    acb_neg(u, u);
    acb_log_analytic(u, u, analytic, prec);
    acb_mul_arb(u, u, P->q1, prec);
    acb_mul_arb(U, u, P->q1, prec);
    acb_div(u, t, D2, prec);
    acb_sub_ui(u, u, 1, prec);
    acb_neg(u, u);
    acb_log_analytic(u, u, analytic, prec);
    acb_mul_arb(u, u, P->q2, prec);
    acb_addmul_arb(U, u, P->q2, prec);
    /* q1 q2 ln(1 + (R^4 - 2 R^2 (z^2 - a^2))/(D1 D2)) */
    acb_sqr(u, z, prec);
    arb_t a2;
    arb_init(a2);
    arb_sqr(a2, P->a, prec);
    acb_sub_arb(u, u, a2, prec);
    acb_mul(u, u, t, prec);
    acb_mul_2exp_si(u, u, 1);
    acb_sqr(t, t, prec);
    acb_sub(u, t, u, prec);
    acb_mul(t, D1, D2, prec);
    acb_div(u, u, t, prec);
    acb_add_ui(u, u, 1, prec);
    acb_log_analytic(u, u, analytic, prec);
    acb_mul_arb(u, u, P->q1, prec);
    acb_addmul_arb(U, u, P->q2, prec);
    acb_mul_arb(U, U, P->c, prec);
    /* sqrt(mu / (2 (E - U))) */
    acb_sub_arb(U, U, P->E, prec);
    acb_neg(U, U);
    acb_mul_2exp_si(U, U, 1);
    acb_set_arb(t, P->mu);
    acb_div(U, t, U, prec);
    acb_sqrt_analytic(res, U, analytic, prec);
    arb_clear(a2);
    acb_clear(D1); acb_clear(D2); acb_clear(t); acb_clear(u); acb_clear(U);
    return 0;
}

/* U(x, 0) - c q_k^2 ln(1 - R^2/(x - s_k)^2) over a real ball x: smooth near circle k. */
static void line_V(arb_t V, const line_param *P, int k, const arb_t x, slong prec)
{
    arb_t D1, D2, t, u, R2;
    arb_init(D1); arb_init(D2); arb_init(t); arb_init(u); arb_init(R2);
    arb_add(D1, x, P->a, prec);
    arb_sqr(D1, D1, prec);
    arb_sub(D2, x, P->a, prec);
    arb_sqr(D2, D2, prec);
    arb_sqr(R2, P->R, prec);
    arb_div(u, R2, k == 0 ? D2 : D1, prec);
    arb_sub_ui(u, u, 1, prec);
    arb_neg(u, u);
    arb_log(u, u, prec);
    arb_srcptr qj = k == 0 ? P->q2 : P->q1;
    arb_mul(u, u, qj, prec);
    arb_mul(V, u, qj, prec);
    arb_sqr(u, x, prec);
    arb_submul(u, P->a, P->a, prec);
    arb_mul(u, u, R2, prec);
    arb_mul_2exp_si(u, u, 1);
    arb_sqr(t, R2, prec);
    arb_sub(u, t, u, prec);
    arb_mul(t, D1, D2, prec);
    arb_div(u, u, t, prec);
    arb_add_ui(u, u, 1, prec);
    arb_log(u, u, prec);
    arb_mul(u, u, P->q1, prec);
    arb_addmul(V, u, P->q2, prec);
    arb_mul(V, V, P->c, prec);
    arb_clear(D1); arb_clear(D2); arb_clear(t); arb_clear(u); arb_clear(R2);
}

/* Ball containing the time from x0 (velocity towards x_c, energy E) to the
   contact point x_c of source k; 0 if the quadrature failed. */
static int line_time(arb_t T, const foilx_params_t p, int k, double x0, double v_sign,
                     const arb_t E, slong prec)
{
    line_param P;
    model_arb_t M;
    acb_t r, lo, hi;
    arb_t xc, delta, x, V, t, u;
    acb_calc_integrate_opt_t opt;
    int ok;
    model_arb_init(M, p, prec);
    arb_init(P.a); arb_init(P.q1); arb_init(P.q2); arb_init(P.R); arb_init(P.c);
    arb_init(P.mu); arb_init(P.E);
    arb_set(P.a, M->a); arb_set(P.q1, M->q1); arb_set(P.q2, M->q2); arb_set(P.R, M->R);
    arb_set(P.c, M->c); arb_set(P.mu, M->mu); arb_set(P.E, E);
    acb_init(r); acb_init(lo); acb_init(hi);
    arb_init(xc); arb_init(delta); arb_init(x); arb_init(V); arb_init(t); arb_init(u);
    /* x_c = s_k + v_sign... : the contact point on the side the foil comes from */
    arb_set(xc, M->a);
    if (k == 0)
        arb_neg(xc, xc);
    if (v_sign < 0)
        arb_add(xc, xc, M->R, prec);  /* coming from the right */
    else
        arb_sub(xc, xc, M->R, prec);
    arb_set_d(delta, 1e-10);
    /* integral over [xc + delta, x0] (or [x0, xc - delta]) */
    acb_calc_integrate_opt_init(opt);
    if (v_sign < 0)
    {
        arb_add(acb_realref(lo), xc, delta, prec);
        arb_set_d(acb_realref(hi), x0);
    }
    else
    {
        arb_set_d(acb_realref(lo), x0);
        arb_sub(acb_realref(hi), xc, delta, prec);
    }
    mag_t tol;
    mag_init(tol);
    mag_set_ui_2exp_si(tol, 1, -80);
    opt->depth_limit = 4000;
    opt->eval_limit = 1000000;
    acb_calc_integrate(r, line_integrand, &P, lo, hi, 90, tol, opt, prec);
    mag_clear(tol);
    ok = acb_is_finite(r) && arb_contains_zero(acb_imagref(r));
    if (ok)
    {
        /* tail: for x within delta of the circle, U <= c q_k^2 ln(1 - R^2/(R + delta)^2)
           + sup V, so the integrand is at most sqrt(mu / (2 (E - that))) */
        if (v_sign < 0)
            arb_union(x, xc, acb_realref(lo), prec);
        else
            arb_union(x, xc, acb_realref(hi), prec);
        line_V(V, &P, k, x, prec);
        arb_add(t, M->R, delta, prec);
        arb_sqr(t, t, prec);
        arb_sqr(u, M->R, prec);
        arb_div(u, u, t, prec);
        arb_sub_ui(u, u, 1, prec);
        arb_neg(u, u);
        arb_log(u, u, prec);
        arb_srcptr qk = k == 0 ? M->q1 : M->q2;
        arb_mul(u, u, qk, prec);
        arb_mul(u, u, qk, prec);
        arb_mul(u, u, M->c, prec);
        arb_add(u, u, V, prec);
        arb_sub(u, E, u, prec);
        ok = arb_is_positive(u);
        arb_mul_2exp_si(u, u, 1);
        arb_div(u, M->mu, u, prec);
        arb_sqrt(u, u, prec);
        arb_mul(u, u, delta, prec);  /* tail in [0, u] */
        arf_t z, up;
        arf_init(z); arf_init(up);
        arb_get_ubound_arf(up, u, prec);
        arb_set_interval_arf(t, z, up, prec);
        arb_add(T, acb_realref(r), t, prec);
        arf_clear(z); arf_clear(up);
    }
    arb_clear(P.a); arb_clear(P.q1); arb_clear(P.q2); arb_clear(P.R); arb_clear(P.c);
    arb_clear(P.mu); arb_clear(P.E);
    acb_clear(r); acb_clear(lo); acb_clear(hi);
    arb_clear(xc); arb_clear(delta); arb_clear(x); arb_clear(V); arb_clear(t); arb_clear(u);
    model_arb_clear(M);
    return ok;
}

/* ---- (b) reference integration ---- */

#define REF_K 30
#define REF_PREC 256

/* Advances s (points, 256 bits) by the exact time dt with Taylor steps of
   order REF_K whose last term is below 1e-45. */
static void ref_advance(arb_ptr s, const model_arb_t M, const arf_t dt)
{
    arb_ptr c = _arb_vec_init(4 * (REF_K + 1));
    arf_t left, h;
    arb_t hb, v;
    arf_init(left); arf_init(h); arb_init(hb); arb_init(v);
    arf_set(left, dt);
    while (arf_sgn(left) > 0)
    {
        dyn_valid_taylor(c, M, s, REF_K, REF_PREC);
        double m = 0;
        for (int i = 0; i < 4; i++)
        {
            double a = fabs(arf_get_d(arb_midref(c + i * (REF_K + 1) + REF_K), ARF_RND_NEAR));
            m = fmax(m, a);
        }
        double hh = m > 0 ? pow(1e-45 / m, 1.0 / REF_K) : 1.0;
        arf_set_d(h, hh);
        if (arf_cmp(h, left) > 0)
            arf_set(h, left);
        arb_set_arf(hb, h);
        for (int i = 0; i < 4; i++)
        {
            arb_srcptr ci = c + i * (REF_K + 1);
            arb_set(v, ci + REF_K);
            for (slong k = REF_K - 1; k >= 0; k--)
            {
                arb_mul(v, v, hb, REF_PREC);
                arb_add(v, v, ci + k, REF_PREC);
            }
            arb_set_arf(s + i, arb_midref(v));  /* midpoints only: not rigorous */
        }
        arf_sub(left, left, h, ARF_PREC_EXACT, ARF_RND_DOWN);
    }
    _arb_vec_clear(c, 4 * (REF_K + 1));
    arf_clear(left); arf_clear(h); arb_clear(hb); arb_clear(v);
}

static int gsl_rhs(double t, const double *y, double *dy, void *param)
{
    (void) t;
    if (!model_d_in_domain(param, y[0], y[1]))
        return GSL_EBADFUNC;
    model_d_rhs(dy, param, y);
    return GSL_SUCCESS;
}

typedef struct
{
    model_arb_struct *M;
    gsl_odeiv2_driver *drv;  /* independent floating-point reference (rk8pd) */
    double yf[4], tf, fworst;
    long fchecked, fmissed;
    arb_struct ref[4];
    arf_t tref;
    long checked, missed, steps;
    double worst;  /* largest |ref - mid| / rad seen */
}
ref_obs;

static int ref_observe(void *arg, const arb_t t0, const arb_t t1, arb_srcptr B, arb_srcptr s1)
{
    ref_obs *R = arg;
    arf_t dt;
    (void) t0; (void) B;
    arf_init(dt);
    arf_sub(dt, arb_midref(t1), R->tref, ARF_PREC_EXACT, ARF_RND_DOWN);
    ref_advance(R->ref, R->M, dt);
    arf_set(R->tref, arb_midref(t1));
    for (int i = 0; i < 4; i++)
    {
        R->checked++;
        if (!arb_contains_arf(s1 + i, arb_midref(R->ref + i)))
            R->missed++;
    }
    /* GSL rk8pd at 1e-13 (its own gradient, model_d): within 1e-10 (1 + |x|) of the ball */
    if (R->drv != NULL)
    {
        double t1d = arf_get_d(arb_midref(t1), ARF_RND_NEAR);
        if (gsl_odeiv2_driver_apply(R->drv, &R->tf, t1d, R->yf) == GSL_SUCCESS)
            for (int i = 0; i < 4; i++)
            {
                double m = arf_get_d(arb_midref(s1 + i), ARF_RND_NEAR);
                double r = mag_get_d(arb_radref(s1 + i));
                double ex = fabs(R->yf[i] - m) - r;
                R->fchecked++;
                R->fworst = fmax(R->fworst, ex / (1 + fabs(m)));
                if (ex > 1e-10 * (1 + fabs(m)))
                    R->fmissed++;
            }
        else
            R->drv = NULL;  /* stop comparing this start */
    }
    arf_clear(dt);
    return ++R->steps >= 60;  /* enough times per start */
}

/* Runs start s0 under options o against the reference; returns misses. */
static long gsl_checked = 0, gsl_missed = 0;
static double gsl_worst = 0;

static long ref_run(long *checked, long *failed, const foilx_params_t p, const double *s0,
                    const dyn_valid_opts_t o)
{
    ref_obs R;
    model_arb_t M;
    model_d_t Md;
    model_d_init(Md, p);
    gsl_odeiv2_system sys = { gsl_rhs, NULL, 4, Md };
    gsl_odeiv2_driver *drv = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-3, 1e-13, 1e-13);
    R.drv = drv;
    R.tf = 0;
    R.fworst = 0;
    R.fchecked = R.fmissed = 0;
    memcpy(R.yf, s0, sizeof(R.yf));
    arb_struct st[4];
    dyn_valid_result_t res;
    model_arb_init(M, p, REF_PREC);
    R.M = M;
    arf_init(R.tref);
    for (int i = 0; i < 4; i++)
    {
        arb_init(R.ref + i);
        arb_init(st + i);
        arb_set_d(st + i, s0[i]);
        arb_set_d(R.ref + i, s0[i]);
    }
    R.checked = R.missed = R.steps = 0;
    dyn_valid_result_init(res);
    if (dyn_valid_outcome_obs(res, p, st, o, ref_observe, &R) == DYN_VALID_FAILED)
        (*failed)++;
    *checked += R.checked;
    if (o->remainder_scale == 1.0)
    {
        gsl_checked += R.fchecked;
        gsl_missed += R.fmissed;
        gsl_worst = fmax(gsl_worst, R.fworst);
    }
    gsl_odeiv2_driver_free(drv);
    dyn_valid_result_clear(res);
    for (int i = 0; i < 4; i++)
    {
        arb_clear(R.ref + i);
        arb_clear(st + i);
    }
    arf_clear(R.tref);
    model_arb_clear(M);
    return R.missed;
}

/* (e) several reference points of a wide box, all inside every step's box */
typedef struct
{
    model_arb_struct *M;
    arb_struct ref[4];
    arf_t tref;
    long checked, missed, steps;
    double rad;
}
box_obs;

static int box_observe(void *arg, const arb_t t0, const arb_t t1, arb_srcptr B, arb_srcptr s1)
{
    box_obs *W = arg;
    arf_t dt;
    (void) t0; (void) B;
    arf_init(dt);
    arf_sub(dt, arb_midref(t1), W->tref, ARF_PREC_EXACT, ARF_RND_DOWN);
    ref_advance(W->ref, W->M, dt);
    arf_set(W->tref, arb_midref(t1));
    W->rad = 0;
    for (int i = 0; i < 4; i++)
    {
        W->checked++;
        if (!arb_contains_arf(s1 + i, arb_midref(W->ref + i)))
            W->missed++;
        W->rad = fmax(W->rad, mag_get_d(arb_radref(s1 + i)));
    }
    arf_clear(dt);
    return ++W->steps >= 60;
}

static double rnd(flint_rand_t st, double lo, double hi)
{
    return lo + (hi - lo) * (double) n_randint(st, 1u << 30) / (double) (1u << 30);
}

static void set_state(arb_ptr s, const double *d)
{
    for (int i = 0; i < 4; i++)
        arb_set_d(s + i, d[i]);
}

int main(void)
{
    gsl_set_error_handler_off();
    flint_rand_t st;
    foilx_params_t p;
    model_arb_t M;
    model_d_t Md;
    dyn_valid_opts_t o;
    dyn_valid_result_t res;
    arb_struct s[4];
    flint_randinit(st);
    foilx_params_init(p);
    model_arb_init(M, p, 128);
    model_d_init(Md, p);
    dyn_valid_opts_init(o);
    dyn_valid_result_init(res);
    for (int i = 0; i < 4; i++)
        arb_init(s + i);

    /* 0. the series against model_arb */
    {
        const slong K = 3;
        arb_ptr c = _arb_vec_init(4 * (K + 1));
        arb_struct ds[4], g[2], H[3];
        arb_t v;
        arb_init(v);
        for (int i = 0; i < 4; i++)
            arb_init(ds + i);
        for (int i = 0; i < 3; i++)
            arb_init(H + i);
        arb_init(g + 0); arb_init(g + 1);
        for (long it = 0; it < TEST_ITERS(100); it++)
        {
            double d[4] = { rnd(st, -6, 6), rnd(st, -5, 5), rnd(st, -2, 2), rnd(st, -2, 2) };
            if (!model_d_in_domain(Md, d[0], d[1]))
                continue;
            set_state(s, d);
            TEST_CHECK(dyn_valid_taylor(c, M, s, K, 128), "taylor at (%g, %g)", d[0], d[1]);
            model_arb_rhs(ds, M, s, 128);
            for (int i = 0; i < 4; i++)
                TEST_CHECK(arb_overlaps(c + i * (K + 1) + 1, ds + i), "order 1, component %d at (%g, %g)",
                           i, d[0], d[1]);
            /* p_x'' = -(U_xx x' + U_xy y'), coefficient 2 is half of it */
            model_arb_eval(NULL, g, H, M, s + 0, s + 1, 128);
            arb_mul(v, H + 0, ds + 0, 128);
            arb_addmul(v, H + 1, ds + 1, 128);
            arb_mul_2exp_si(v, v, -1);
            arb_neg(v, v);
            TEST_CHECK(arb_overlaps(c + 2 * (K + 1) + 2, v), "order 2 of p_x at (%g, %g)", d[0], d[1]);
            arb_mul(v, H + 1, ds + 0, 128);
            arb_addmul(v, H + 2, ds + 1, 128);
            arb_mul_2exp_si(v, v, -1);
            arb_neg(v, v);
            TEST_CHECK(arb_overlaps(c + 3 * (K + 1) + 2, v), "order 2 of p_y at (%g, %g)", d[0], d[1]);
        }
        /* a box meeting a disc is refused */
        double din[4] = { -2.2, 0.1, 0, 0 };
        set_state(s, din);
        TEST_CHECK(!dyn_valid_taylor(c, M, s, K, 128), "box inside the left disc accepted");
        TEST_CHECK(dyn_valid_outcome(res, p, s, o) == DYN_VALID_FAILED, "start in a disc not failed");
        _arb_vec_clear(c, 4 * (K + 1));
        for (int i = 0; i < 4; i++)
            arb_clear(ds + i);
        for (int i = 0; i < 3; i++)
            arb_clear(H + i);
        arb_clear(g + 0); arb_clear(g + 1); arb_clear(v);
    }

    /* a. the invariant line: contact time against the quadrature */
    {
        /* x0, p0, expected source */
        const double starts[][3] = {
            { -0.5, -1.0, 0 }, { 0.0, -2.0, 0 }, { 0.3, -3.0, 0 }, { -0.8, -0.2, 0 },
            { 4.0, -1.0, 1 }, { 5.0, -0.5, 1 }, { -4.0, 1.0, 0 }, { 0.8, 1.5, 1 },
        };
        dyn_valid_opts_t oa;
        arb_t T, E;
        arb_init(T); arb_init(E);
        dyn_valid_opts_init(oa);
        oa->t_tol = 1e-9;
        long n_ok = 0;
        for (size_t j = 0; j < sizeof(starts) / sizeof(starts[0]); j++)
        {
            double d[4] = { starts[j][0], 0, starts[j][1], 0 };
            int k = (int) starts[j][2];
            set_state(s, d);
            int stt = dyn_valid_outcome(res, p, s, oa);
            TEST_CHECK(stt == (k == 0 ? DYN_VALID_FALLS_LEFT : DYN_VALID_FALLS_RIGHT),
                       "line start x0 = %g p0 = %g: %s (%s)", d[0], d[2], dyn_valid_status_name(stt),
                       res->reason ? res->reason : "-");
            if (stt != DYN_VALID_FALLS_LEFT && stt != DYN_VALID_FALLS_RIGHT)
                continue;
            /* the motion stays on the line: y and p_y are zero in the enclosure */
            TEST_CHECK(arb_contains_zero(res->s + 1) && arb_contains_zero(res->s + 3), "left the line");
            if (!line_time(T, p, k, d[0], d[2], res->H0, 128))
            {
                TEST_CHECK(0, "quadrature failed for x0 = %g p0 = %g", d[0], d[2]);
                continue;
            }
            TEST_CHECK(arb_overlaps(T, res->t), "x0 = %g p0 = %g: quadrature %s, certified %s", d[0], d[2],
                       arb_get_str(T, 20, 0), arb_get_str(res->t, 20, 0));
            TEST_CHECK(mag_cmp_2exp_si(arb_radref(res->t), -20) < 0, "contact ball too wide: %s",
                       arb_get_str(res->t, 20, 0));
            n_ok++;
        }
        printf("line: %ld starts, contact-time balls overlap the quadrature\n", n_ok);
        arb_clear(T); arb_clear(E);
    }

    /* b, c. the reference at every step end; the mutation is caught; both methods */
    for (int meth = 0; meth < DYN_VALID_METHODS; meth++)
    {
        dyn_valid_opts_t ob, om;
        dyn_valid_opts_init(ob);
        dyn_valid_opts_init(om);
        ob->method = om->method = (dyn_valid_method) meth;
        printf("method %s:\n", dyn_valid_method_name(ob->method));
        om->prec = 128;
        om->order = 6;
        om->step_tol = 1e-13;
        long checked[3] = { 0, 0, 0 }, missed[3] = { 0, 0, 0 }, failed[3] = { 0, 0, 0 };
        for (long it = 0; it < TEST_ITERS(6); it++)
        {
            double d[4];
            do
            {
                d[0] = rnd(st, -5, 5);
                d[1] = rnd(st, -4, 4);
            } while (!model_d_in_domain(Md, d[0], d[1])
                     || fmin(hypot(d[0] + 2, d[1]), hypot(d[0] - 2, d[1])) < 1.3);
            d[2] = it % 2 ? rnd(st, -1, 1) : 0;
            d[3] = it % 2 ? rnd(st, -1, 1) : 0;
            long m0 = ref_run(checked + 0, failed + 0, p, d, ob);
            long m1 = ref_run(checked + 1, failed + 1, p, d, om);
            TEST_CHECK(m0 == 0 && m1 == 0, "start (%g, %g, %g, %g): %ld, %ld components miss the reference",
                       d[0], d[1], d[2], d[3], m0, m1);
            missed[0] += m0;
            missed[1] += m1;
            om->remainder_scale = 1e-6;
            missed[2] += ref_run(checked + 2, failed + 2, p, d, om);
            om->remainder_scale = 1.0;
        }
        printf("reference: %ld + %ld components checked, %ld + %ld missed; mutated remainder: %ld of %ld "
               "missed (and %ld runs stopped by the energy check)\n",
               checked[0], checked[1], missed[0], missed[1], missed[2], checked[2], failed[2]);
        TEST_CHECK(failed[0] == 0 && failed[1] == 0, "runs failed: %ld, %ld", failed[0], failed[1]);
        printf("GSL rk8pd (1e-13): %ld components compared, %ld farther than 1e-10 (1 + |x|) from the ball "
               "(largest excess %.2g)\n", gsl_checked, gsl_missed, gsl_worst);
        TEST_CHECK(gsl_checked > 100 && gsl_missed == 0, "GSL comparison: %ld of %ld", gsl_missed, gsl_checked);
        TEST_CHECK(checked[0] > 100 && checked[1] > 100, "too few checks");
        TEST_CHECK(missed[2] > 0, "the mutation (remainder x 1e-6) was not caught");
    }

    /* e. a wide initial box (radius 1e-7 in position, 1e-6 in momentum): the
       reference from the centre and 6 random points of the box stays inside
       every step's enclosure (the claim is for every point), for both methods;
       and the Lohner enclosure grows less than the direct one */
    {
        double wid[DYN_VALID_METHODS] = { 0 };
        const double d0[4] = { 0.5, 1.0, 0.3, -0.2 };
        long misses = 0, checks = 0;
        for (int meth = 0; meth < DYN_VALID_METHODS; meth++)
        {
            dyn_valid_opts_t ow;
            dyn_valid_opts_init(ow);
            ow->method = (dyn_valid_method) meth;
            ow->max_rad = 1;
            ow->energy_tighten = 0;
            for (int q = 0; q < 7; q++)
            {
                double d[4];
                for (int i = 0; i < 4; i++)
                    d[i] = d0[i] + (q == 0 ? 0 : (i < 2 ? 1e-7 : 1e-6) * rnd(st, -1, 1));
                box_obs W;
                model_arb_t Mr;
                model_arb_init(Mr, p, REF_PREC);
                W.M = Mr;
                W.steps = 0;
                W.checked = W.missed = 0;
                W.rad = 0;
                arf_init(W.tref);
                for (int i = 0; i < 4; i++)
                {
                    arb_init(W.ref + i);
                    arb_set_d(W.ref + i, d[i]);
                    arb_set_d(s + i, d0[i]);
                    mag_set_d(arb_radref(s + i), i < 2 ? 1e-7 : 1e-6);
                }
                dyn_valid_outcome_obs(res, p, s, ow, box_observe, &W);
                checks += W.checked;
                misses += W.missed;
                TEST_CHECK(W.missed == 0, "method %s, box point %d: %ld components outside", dyn_valid_method_name(ow->method),
                           q, W.missed);
                TEST_CHECK(W.steps >= 60, "method %s: only %ld steps (%s)", dyn_valid_method_name(ow->method), W.steps,
                           res->reason ? res->reason : "");
                wid[meth] = W.rad;
                for (int i = 0; i < 4; i++)
                    arb_clear(W.ref + i);
                arf_clear(W.tref);
                model_arb_clear(Mr);
            }
        }
        printf("wide box: %ld components of 7 reference points checked, %ld outside; largest radius after 60 steps: "
               "direct %.3g, lohner %.3g\n", checks, misses, wid[0], wid[1]);
        TEST_CHECK(checks > 1000, "too few checks");
        TEST_CHECK(wid[1] < 0.5 * wid[0], "the Lohner enclosure (%g) is not narrower than the direct one (%g)", wid[1], wid[0]);
    }

    /* d. labels against dyn_integrate on Fig. 5 starts; an escape */
    {
        dyn_opts_t od;
        dyn_integrator_t I;
        dyn_result_t dr;
        dyn_opts_init(od);
        TEST_CHECK(dyn_integrator_init(I, Md, od) == 0, "dyn init");
        long n = 0, both = 0, cert = 0;
        for (long it = 0; it < TEST_ITERS(40); it++)
        {
            double d[4] = { rnd(st, -5, 5), rnd(st, -4, 4), 0, 0 };
            if (!model_d_in_domain(Md, d[0], d[1]))
                continue;
            n++;
            set_state(s, d);
            int c = dyn_valid_outcome(res, p, s, o);
            dyn_integrator_run(dr, I, d, NULL, NULL);
            if (c <= DYN_VALID_ESCAPES)
                cert++;
            else
                printf("  undecided (%.6g, %.6g): %s at t = %.10g, float %s t = %g\n", d[0], d[1], res->reason,
                       arf_get_d(arb_midref(res->t), ARF_RND_NEAR), dyn_outcome_name(dr->outcome), dr->t);
            if (c <= DYN_VALID_ESCAPES && (int) dr->outcome <= DYN_ESCAPES)
            {
                both++;
                TEST_CHECK(c == (int) dr->outcome, "(%g, %g): certified %s, floating point %s", d[0], d[1],
                           dyn_valid_status_name(c), dyn_outcome_name(dr->outcome));
                /* the floating-point event (at d = R (1 + 1e-4)) precedes the certified upper end */
                arf_t u;
                arf_init(u);
                arb_get_ubound_arf(u, res->t, 64);
                TEST_CHECK(dr->t <= arf_get_d(u, ARF_RND_UP) + 1e-9, "(%g, %g): float t %.17g after %s",
                           d[0], d[1], dr->t, arb_get_str(res->t, 20, 0));
                arf_clear(u);
            }
        }
        printf("fig5 sample: %ld starts, %ld certified, %ld decided by both, labels agree\n", n, cert, both);
        TEST_CHECK(cert >= (9 * n) / 10, "only %ld of %ld certified", cert, n);
        /* escape: moving out fast from (6, 1) */
        double de[4] = { 6, 1, 3, 0.5 };
        set_state(s, de);
        int c = dyn_valid_outcome(res, p, s, o);
        dyn_integrator_run(dr, I, de, NULL, NULL);
        TEST_CHECK(c == DYN_VALID_ESCAPES && dr->outcome == DYN_ESCAPES, "escape: %s / %s (%s)",
                   dyn_valid_status_name(c), dyn_outcome_name(dr->outcome), res->reason ? res->reason : "-");
        TEST_CHECK(res->r_esc > 0, "no escape radius");
        /* time limit: undecided with a reason */
        dyn_valid_opts_t ot;
        dyn_valid_opts_init(ot);
        ot->tmax = 0.5;
        double dt[4] = { 0.5, 1.0, 0, 0 };
        set_state(s, dt);
        c = dyn_valid_outcome(res, p, s, ot);
        TEST_CHECK(c == DYN_VALID_UNDECIDED && res->reason != NULL, "tmax: %s", dyn_valid_status_name(c));
        dyn_integrator_clear(I);
    }

    for (int i = 0; i < 4; i++)
        arb_clear(s + i);
    dyn_valid_result_clear(res);
    model_arb_clear(M);
    foilx_params_clear(p);
    flint_randclear(st);
    return foilx_test_finish("t_dyn_valid");
}
