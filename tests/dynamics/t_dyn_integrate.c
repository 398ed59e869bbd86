/* dyn_integrate: energy conservation, the invariant line y = p_y = 0, mirror
   images (y -> -y always; x -> -x with left <-> right for q1 = q2), the
   approach to a saddle-type equilibrium along its stable direction, the
   located contact event, the fast gradient against model_d_eval, steppers
   agreeing, and the validation of bad options. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "harness.h"
#include "dyn_integrate.h"
#include "dyn_crit.h"

typedef struct { double maxy; long n; } line_obs;

static int watch_y(void *arg, double t, const double *s)
{
    line_obs *o = arg;
    (void) t;
    o->maxy = fmax(o->maxy, fmax(fabs(s[1]), fabs(s[3])));
    o->n++;
    return 0;
}

typedef struct { double x, y, dmin; } eq_obs;

static int watch_eq(void *arg, double t, const double *s)
{
    eq_obs *o = arg;
    (void) t;
    o->dmin = fmin(o->dmin, hypot(s[0] - o->x, s[1] - o->y));
    return 0;
}

static void set_params(foilx_params_t p, const char *a, const char *q1, const char *q2)
{
    foilx_params_set_str(p, "a", a);
    foilx_params_set_str(p, "q1", q1);
    foilx_params_set_str(p, "q2", q2);
}

int main(void)
{
    gsl_set_error_handler_off();
    flint_rand_t st;
    foilx_params_t p;
    model_d_t M;
    dyn_opts_t o;
    dyn_integrator_t I;
    char msg[256];
    flint_randinit(st);
    foilx_params_init(p);
    model_d_init(M, p);
    dyn_opts_init(o);
    TEST_CHECK(dyn_integrator_init(I, M, o) == 0, "init");

    /* Energy: random rest and moving starts, paper's case (2.1). */
    long n_undecided = 0;
    for (long it = 0; it < TEST_ITERS(40); it++)
    {
        double s[4];
        do {
            s[0] = -5 + 10 * n_randint(st, 10001) / 10000.0;
            s[1] = -4 + 8 * n_randint(st, 10001) / 10000.0;
        } while (!model_d_in_domain(M, s[0], s[1]) || hypot(fabs(s[0]) - M->a, s[1]) < 1.05);
        s[2] = (it % 2) ? 0 : -2 + 4 * n_randint(st, 1001) / 1000.0;
        s[3] = (it % 2) ? 0 : -2 + 4 * n_randint(st, 1001) / 1000.0;
        dyn_result_t r;
        dyn_integrator_run(r, I, s, NULL, NULL);
        double H1 = model_d_hamiltonian(M, r->s), T0 = (s[2] * s[2] + s[3] * s[3]) / (2 * M->mu);
        double scale = T0 + fabs(model_d_U(M, s[0], s[1]));
        /* A random start may legitimately reach tmax (a slow escape, a long
           excursion): that is "undecided", never a failure; such runs still
           have their energy checked, and they must stay rare. */
        TEST_CHECK(r->outcome != DYN_FAILED, "outcome %s at (%g, %g, %g, %g)", dyn_outcome_name(r->outcome), s[0], s[1], s[2], s[3]);
        n_undecided += (r->outcome == DYN_UNDECIDED);
        TEST_CHECK(r->drift < 1e-9, "drift %.3e at (%g, %g, %g, %g)", r->drift, s[0], s[1], s[2], s[3]);
        TEST_CHECK(fabs(H1 - r->H0) / scale <= r->drift * 1.0000001 + 1e-15,
                   "final energy error %.3e above the reported drift %.3e", fabs(H1 - r->H0) / scale, r->drift);
        /* At a located contact the gap is the event's. */
        if (r->outcome <= DYN_FALLS_RIGHT)
        {
            double g = dyn_d_contact_gap(M, r->outcome == DYN_FALLS_LEFT ? 0 : 1, o->contact_gap, r->s[0], r->s[1]);
            TEST_CHECK(fabs(g) < 1e-9 && r->t_contact >= r->t, "event not located: gap %.3e at (%g, %g)", g, s[0], s[1]);
        }
    }
    TEST_CHECK(10 * n_undecided <= TEST_ITERS(40), "%ld of %ld random starts undecided at tmax %g",
               n_undecided, (long) TEST_ITERS(40), o->tmax);

    /* The fast gradient is model_d_eval's. */
    for (long it = 0; it < TEST_ITERS(200); it++)
    {
        double x = -6 + 12 * n_randint(st, 100001) / 100000.0, y = -6 + 12 * n_randint(st, 100001) / 100000.0;
        if (!model_d_in_domain(M, x, y))
            continue;
        double U1, g1[2], U2, g2[2];
        dyn_d_grad(&U1, g1, M, x, y);
        model_d_eval(&U2, g2, NULL, M, x, y);
        double sc = fabs(g2[0]) + fabs(g2[1]) + 1e-300;
        TEST_CHECK(fabs(U1 - U2) <= 1e-13 * fabs(U2) && fabs(g1[0] - g2[0]) + fabs(g1[1] - g2[1]) <= 1e-12 * sc,
                   "gradient at (%g, %g): %g %g vs %g %g", x, y, g1[0], g1[1], g2[0], g2[1]);
    }

    /* Invariant line: y = p_y = 0 stays exactly so. */
    {
        double xs[3] = { 0.3, -4.5, 3.7 }, ps[3] = { 0.5, 1.0, -0.7 };
        for (int k = 0; k < 3; k++)
        {
            double s[4] = { xs[k], 0, ps[k], 0 };
            line_obs ob = { 0, 0 };
            dyn_result_t r;
            dyn_integrator_run(r, I, s, watch_y, &ob);
            TEST_CHECK(ob.maxy == 0 && ob.n > 10, "left the line y = 0: max |y|, |p_y| = %g from x = %g", ob.maxy, xs[k]);
        }
    }

    /* Mirror y -> -y (any parameters). */
    for (int k = 0; k < TEST_ITERS(6); k++)
    {
        double s[4] = { -3 + k * 1.1, 0.7 + 0.3 * k, 0.2 * k - 0.5, 0.3 }, m[4] = { s[0], -s[1], s[2], -s[3] };
        if (!model_d_in_domain(M, s[0], s[1]))
            continue;
        dyn_result_t r1, r2;
        dyn_integrator_run(r1, I, s, NULL, NULL);
        dyn_integrator_run(r2, I, m, NULL, NULL);
        TEST_CHECK(r1->outcome == r2->outcome && fabs(r1->t - r2->t) <= 1e-9 * (1 + r1->t)
                   && fabs(r1->s[1] + r2->s[1]) <= 1e-9 * (1 + fabs(r1->s[1])),
                   "y-mirror differs from (%g, %g): %s t=%.12g vs %s t=%.12g", s[0], s[1],
                   dyn_outcome_name(r1->outcome), r1->t, dyn_outcome_name(r2->outcome), r2->t);
    }

    /* Mirror x -> -x for q1 = q2, left <-> right. */
    dyn_integrator_clear(I);
    set_params(p, "2", "1", "1");
    model_d_init(M, p);
    TEST_CHECK(dyn_integrator_init(I, M, o) == 0, "init");
    for (int k = 0; k < TEST_ITERS(8); k++)
    {
        double s[4] = { 0.4 + 0.45 * k, 0.9 - 0.2 * k, 0.1 * k, -0.2 }, m[4] = { -s[0], s[1], -s[2], s[3] };
        if (!model_d_in_domain(M, s[0], s[1]))
            continue;
        dyn_result_t r1, r2;
        dyn_integrator_run(r1, I, s, NULL, NULL);
        dyn_integrator_run(r2, I, m, NULL, NULL);
        int swapped = (r1->outcome == DYN_FALLS_LEFT && r2->outcome == DYN_FALLS_RIGHT)
                   || (r1->outcome == DYN_FALLS_RIGHT && r2->outcome == DYN_FALLS_LEFT)
                   || (r1->outcome == r2->outcome && r1->outcome >= DYN_ESCAPES);
        TEST_CHECK(swapped && fabs(r1->t - r2->t) <= 1e-8 * (1 + r1->t) && fabs(r1->s[0] + r2->s[0]) <= 1e-8,
                   "x-mirror for q1 = q2 from (%g, %g): %s t=%.12g x=%.12g vs %s t=%.12g x=%.12g", s[0], s[1],
                   dyn_outcome_name(r1->outcome), r1->t, r1->s[0], dyn_outcome_name(r2->outcome), r2->t, r2->s[0]);
    }

    /* A saddle of U (saddle x center of the flow) of the paper's case (from
       the certified list of poly_equilibria; its hyperbolic pair of eigenvalues is
       +-lambda, lambda = sqrt(-h/mu), h < 0 the negative Hessian eigenvalue).
       Start at eq + eps v with p = -mu lambda eps v (the stable direction)
       and check the trajectory comes much closer than eps. */
    dyn_integrator_clear(I);
    foilx_params_clear(p);
    foilx_params_init(p);
    model_d_init(M, p);
    TEST_CHECK(dyn_integrator_init(I, M, o) == 0, "init");
    {
        dyn_crit_point pts[16];
        int cert, found = 0;
        int np = dyn_crit_find(pts, 16, &cert, NULL, 0, p);
        TEST_CHECK(cert, "the equilibria of the paper's case are certified");
        for (int k = 0; k < np; k++)
        {
            if (pts[k].index != 1)
                continue;
            found++;
            double hxx = pts[k].hess[0], hxy = pts[k].hess[1], hyy = pts[k].hess[2];
            double tr = hxx + hyy, det = hxx * hyy - hxy * hxy;
            double h = 0.5 * (tr - sqrt(tr * tr - 4 * det));  /* the negative eigenvalue */
            double vx = hxy, vy = h - hxx, nv = hypot(vx, vy);
            if (nv < 1e-14) { vx = h - hyy; vy = hxy; nv = hypot(vx, vy); }
            vx /= nv; vy /= nv;
            double lam = sqrt(-h / M->mu), eps = 1e-5;
            double s[4] = { pts[k].x + eps * vx, pts[k].y + eps * vy, -M->mu * lam * eps * vx, -M->mu * lam * eps * vy };
            eq_obs ob = { pts[k].x, pts[k].y, 1 };
            dyn_opts_t o2;
            dyn_integrator_t I2;
            dyn_opts_init(o2);
            o2->tmax = 6 / lam;
            dyn_integrator_init(I2, M, o2);
            dyn_result_t r;
            dyn_integrator_run(r, I2, s, watch_eq, &ob);
            dyn_integrator_clear(I2);
            TEST_CHECK(ob.dmin < 0.05 * eps, "no approach to the saddle (%g, %g): min distance %.3e from %.1e",
                       pts[k].x, pts[k].y, ob.dmin, eps);
            /* and the unstable direction leaves it */
            double u[4] = { pts[k].x + eps * vx, pts[k].y + eps * vy, M->mu * lam * eps * vx, M->mu * lam * eps * vy };
            ob.dmin = 1;
            dyn_integrator_run(r, I, u, watch_eq, &ob);
            TEST_CHECK(ob.dmin >= 0.9 * eps, "unstable start came closer: %.3e", ob.dmin);
        }
        TEST_CHECK(found == 2, "the paper's case has two saddles of U (found %d)", found);
        /* the floating-point search finds the same points */
        dyn_crit_point fp[16];
        int nf = dyn_crit_d_find(fp, 16, M, -8, 8, -8, 8, 60);
        TEST_CHECK(nf == np, "floating-point search: %d points, certified: %d", nf, np);
        for (int k = 0; k < nf && k < np; k++)
            TEST_CHECK(hypot(fp[k].x - pts[k].x, fp[k].y - pts[k].y) < 1e-10, "point %d differs", k);
    }

    /* Steppers agree on the outcome and event time of one orbit. */
    {
        double s[4] = { 0, 0.5, 0, 0 }, t_ref = 0;
        const char *names[4] = { "rk8pd", "rkck", "rkf45", "bsimp" };
        for (int k = 0; k < 4; k++)
        {
            dyn_opts_t o2;
            dyn_integrator_t I2;
            dyn_opts_init(o2);
            o2->stepper = names[k];
            o2->epsabs = o2->epsrel = 1e-11;
            TEST_CHECK(dyn_integrator_init(I2, M, o2) == 0, "init %s", names[k]);
            dyn_result_t r;
            dyn_integrator_run(r, I2, s, NULL, NULL);
            if (k == 0)
                t_ref = r->t;
            TEST_CHECK(r->outcome == DYN_FALLS_LEFT && fabs(r->t - t_ref) < 1e-6, "%s: %s at t = %.12g (rk8pd %.12g)",
                       names[k], dyn_outcome_name(r->outcome), r->t, t_ref);
            dyn_integrator_clear(I2);
        }
    }

    /* Escape: a fast start far out, moving away. */
    {
        double s[4] = { 0, -30, 0, -5 };
        dyn_result_t r;
        dyn_integrator_run(r, I, s, NULL, NULL);
        TEST_CHECK(r->outcome == DYN_ESCAPES, "outgoing start: %s", dyn_outcome_name(r->outcome));
    }

    /* Bad input. */
    {
        double s[4] = { -2, 0.1, 0, 0 };
        dyn_result_t r;
        dyn_integrator_run(r, I, s, NULL, NULL);
        TEST_CHECK(r->outcome == DYN_FAILED, "start inside the left disc: %s", dyn_outcome_name(r->outcome));
        dyn_opts_t b;
        dyn_opts_init(b); b->epsabs = -1;
        TEST_CHECK(!dyn_opts_validate(b, msg, sizeof msg) && strstr(msg, "tolerance"), "negative tolerance: %s", msg);
        dyn_opts_init(b); b->stepper = "euler";
        TEST_CHECK(!dyn_opts_validate(b, msg, sizeof msg) && strstr(msg, "euler"), "unknown stepper: %s", msg);
        dyn_opts_init(b); b->tmax = 0;
        TEST_CHECK(!dyn_opts_validate(b, msg, sizeof msg), "tmax 0 accepted");
        dyn_integrator_t I3;
        dyn_opts_init(b); b->epsrel = NAN;
        TEST_CHECK(dyn_integrator_init(I3, M, b) == -1, "NaN tolerance accepted");
    }

    dyn_integrator_clear(I);
    foilx_params_clear(p);
    flint_randclear(st);
    return foilx_test_finish("t_dyn_integrate");
}
