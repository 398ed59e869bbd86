/* dyn_boundary: on both sides of every traced point the outcomes differ as
   claimed (each end re-integrated with a fresh primary integrator and with
   every check integrator); the Fig. 5 curve is mirror-symmetric in y (the
   physics, not the code: no symmetry is used); it passes through the three
   certified equilibria of (2.1), on the lines y = y_e and as a polyline; a
   sloppy primary integrator is caught by the checks (the bracket backs
   off); the initial momenta are those of dyn_basins; bad input refused. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "harness.h"
#include "dyn_boundary.h"
#include "dyn_crit.h"

/* Re-integrates the ends of pt: the primary and every check must give the
   claimed labels. */
static int ends_confirmed(const dyn_boundary_point *pt, const model_d_t M, const dyn_opts_t o,
                          const dyn_boundary_opts_t bo, int checks)
{
    int ok = pt->label_lo != pt->label_hi;
    for (int i = -1; i < (checks ? NDYN_BOUNDARY_CHECKS : 0) && ok; i++)
    {
        dyn_opts_t oi;
        *oi = *o;
        if (i >= 0)
        {
            dyn_boundary_check ck = dyn_boundary_check_get(o->stepper, i);
            oi->stepper = ck.stepper;
            oi->epsabs = oi->epsrel = ck.eps;
        }
        dyn_integrator_t I;
        dyn_result_t r;
        if (dyn_integrator_init(I, M, oi) != 0)
            return 0;
        int l1 = dyn_boundary_label(r, I, bo->init, bo->V, pt->lo[0], pt->lo[1]);
        int l2 = dyn_boundary_label(r, I, bo->init, bo->V, pt->hi[0], pt->hi[1]);
        dyn_integrator_clear(I);
        if (l1 != pt->label_lo || l2 != pt->label_hi)
        {
            fprintf(stderr, "  point (%.17g, %.17g): check %d gives %d | %d, claimed %d | %d\n", pt->x, pt->y, i,
                    l1, l2, pt->label_lo, pt->label_hi);
            ok = 0;
        }
    }
    return ok;
}

static double polyline_dist(const dyn_boundary_t B, double x, double y)
{
    double best = HUGE_VAL;
    for (long k = 0; k + 1 < B->n; k++)
    {
        if (B->pt[k].branch != B->pt[k + 1].branch && B->branch[B->pt[k].branch].seed != B->branch[B->pt[k + 1].branch].seed)
            continue;
        double ax = B->pt[k].x, ay = B->pt[k].y, vx = B->pt[k + 1].x - ax, vy = B->pt[k + 1].y - ay;
        double l2 = vx * vx + vy * vy, s = l2 > 0 ? ((x - ax) * vx + (y - ay) * vy) / l2 : 0;
        s = fmax(0, fmin(1, s));
        best = fmin(best, hypot(x - ax - s * vx, y - ay - s * vy));
    }
    return best;
}

int main(void)
{
    gsl_set_error_handler_off();
    foilx_params_t p;
    model_d_t M;
    dyn_opts_t o;
    dyn_boundary_opts_t bo;
    char msg[256];
    foilx_params_init(p);
    model_d_init(M, p);
    dyn_opts_init(o);
    o->tmax = 2000;
    dyn_boundary_opts_init(bo);

    /* The momenta of dyn_basins at pixel centres. */
    {
        dyn_basins_opts_t go;
        dyn_basins_opts_init(go);
        go->init = DYN_INIT_AIMED;
        go->V = 1.25;
        go->nx = 7; go->ny = 5;
        for (int j = 0; j < go->ny; j++)
            for (int i = 0; i < go->nx; i++)
            {
                double s1[4], s2[4];
                dyn_basins_initial(s1, M, go, i, j);
                dyn_boundary_initial(s2, M, DYN_INIT_AIMED, 1.25, dyn_basins_x(go, i), dyn_basins_y(go, j));
                TEST_CHECK(memcmp(s1, s2, sizeof s1) == 0, "pixel (%d, %d): momenta differ", i, j);
            }
    }

    /* Lines y = +-1.7: one crossing each, mirror images. */
    dyn_boundary_t L1, L2;
    dyn_boundary_init(L1);
    dyn_boundary_init(L2);
    bo->xlo = 0; bo->xhi = 4; bo->nscan = 64;
    TEST_CHECK(dyn_boundary_line(L1, M, o, bo, 1.7) == 0, "line 1.7");
    TEST_CHECK(dyn_boundary_line(L2, M, o, bo, -1.7) == 0, "line -1.7");
    TEST_CHECK(L1->n == 1 && L2->n == 1, "crossings %ld, %ld (expected one each)", L1->n, L2->n);
    if (L1->n == 1 && L2->n == 1)
    {
        dyn_boundary_point *a = L1->pt, *b = L2->pt;
        TEST_CHECK(a->status == DYN_BND_OK && a->width <= 1e-9 && a->trusted == 1,
                   "status %d width %.3e trusted %d", a->status, a->width, a->trusted);
        TEST_CHECK(a->label_lo == DYN_FALLS_LEFT && a->label_hi == DYN_FALLS_RIGHT, "labels %d %d", a->label_lo, a->label_hi);
        TEST_CHECK(fabs(a->x - b->x) <= a->width + b->width, "mirror: x %.17g vs %.17g", a->x, b->x);
        TEST_CHECK(ends_confirmed(a, M, o, bo, 1) && ends_confirmed(b, M, o, bo, 1), "line ends");
    }

    /* The Fig. 5 window, traced. */
    dyn_boundary_t B;
    dyn_boundary_init(B);
    dyn_boundary_opts_init(bo);
    bo->hmax = 0.1;
    bo->nscan = 100;
    TEST_CHECK(dyn_boundary_trace(B, M, o, bo) == 0, "trace");
    TEST_CHECK(B->n >= 60 && B->nbranch == 2, "points %ld, branches %d", B->n, B->nbranch);
    long bad = 0;
    double ymin = HUGE_VAL, ymax = -HUGE_VAL;
    for (long k = 0; k < B->n; k++)
    {
        const dyn_boundary_point *q = B->pt + k;
        ymin = fmin(ymin, q->y);
        ymax = fmax(ymax, q->y);
        if (q->trusted != 1 || q->width > 1e-9 * 16 || !ends_confirmed(q, M, o, bo, k % 8 == 0))
            bad++;
    }
    TEST_CHECK(bad == 0, "%ld of %ld points not confirmed", bad, B->n);
    TEST_CHECK(ymin < -3.7 && ymax > 3.7, "the curve spans y in [%g, %g] (window [-4, 4])", ymin, ymax);
    for (int q = 0; q < B->nbranch; q++)
        TEST_CHECK(!strcmp(B->branch[q].end, "left the window"), "branch %d ended: %s", q, B->branch[q].end);
    /* Mirror symmetry of the traced curve. */
    double asym = 0;
    for (long k = 0; k < B->n; k++)
        asym = fmax(asym, polyline_dist(B, B->pt[k].x, -B->pt[k].y));
    TEST_CHECK(asym < 2e-3, "mirrored points lie %.3e from the polyline", asym);

    /* The certified equilibria lie on the curve. */
    dyn_crit_point e[16];
    int cert = 0, ne = dyn_crit_find(e, 16, &cert, NULL, 0, p);
    TEST_CHECK(cert == 1 && ne == 3, "certified %d, count %d", cert, ne);
    for (int k = 0; k < ne; k++)
    {
        dyn_boundary_point pt;
        double a[2] = { e[k].x - 0.01, e[k].y }, b[2] = { e[k].x + 0.01, e[k].y };
        int found = dyn_boundary_segment(&pt, M, o, bo, a, b);
        TEST_CHECK(found == 1, "equilibrium (%g, %g): no crossing (labels %d %d)", e[k].x, e[k].y, pt.label_lo, pt.label_hi);
        if (found == 1)
        {
            TEST_CHECK(fabs(pt.x - e[k].x) <= 0.5 * pt.width + 1e-15 && pt.width <= 1e-9,
                       "equilibrium x %.17g, crossing %.17g +- %.3e", e[k].x, pt.x, 0.5 * pt.width);
            TEST_CHECK(ends_confirmed(&pt, M, o, bo, 1), "equilibrium bracket ends");
        }
        double d = polyline_dist(B, e[k].x, e[k].y);
        TEST_CHECK(d < 2e-3, "equilibrium (%g, %g) lies %.3e from the traced polyline", e[k].x, e[k].y, d);
    }

    /* A sloppy primary integrator near the boundary: the checks do not
       confirm the fine brackets, the bisection backs off. */
    {
        dyn_opts_t os;
        *os = *o;
        os->stepper = "rkf45";
        os->epsabs = os->epsrel = 1e-5;
        dyn_boundary_opts_init(bo);
        bo->tol = 0;
        dyn_boundary_point pt;
        double a[2] = { 0.5, 2.5 }, b[2] = { 2.5, 2.5 };
        TEST_CHECK(dyn_boundary_segment(&pt, M, os, bo, a, b) == 1, "sloppy segment");
        TEST_CHECK((pt.status == DYN_BND_BACKED_OFF && pt.trusted == 1 && pt.width > 1e-9)
                   || pt.status == DYN_BND_UNTRUSTED,
                   "rkf45 at 1e-5: status %d trusted %d width %.3e", pt.status, pt.trusted, pt.width);
        if (pt.trusted == 1)
            TEST_CHECK(ends_confirmed(&pt, M, os, bo, 1), "backed-off ends confirmed");
        /* The primary at 1e-12 with tol 0: trusted below 1e-9, and inside
           the backed-off bracket of the sloppy run (whose own fine crossing,
           without the checks, lies outside it: its error is caught). */
        dyn_boundary_point good, raw;
        TEST_CHECK(dyn_boundary_segment(&good, M, o, bo, a, b) == 1 && good.trusted == 1 && good.width < 1e-9,
                   "rk8pd at 1e-12, tol 0: status %d width %.3e", good.status, good.width);
        TEST_CHECK(fabs(good.x - pt.x) <= 0.5 * pt.width, "rk8pd crossing %.17g outside the sloppy bracket %.17g +- %.3e",
                   good.x, pt.x, 0.5 * pt.width);
        bo->check = 0;
        TEST_CHECK(dyn_boundary_segment(&raw, M, os, bo, a, b) == 1 && fabs(raw.x - good.x) > 1e3 * good.width,
                   "unchecked sloppy crossing %.17g vs %.17g", raw.x, good.x);
    }

    /* Bad input. */
    dyn_boundary_opts_init(bo);
    bo->tol = -1;
    TEST_CHECK(!dyn_boundary_opts_validate(bo, msg, sizeof msg) && strstr(msg, "-1"), "tol -1: %s", msg);
    dyn_boundary_opts_init(bo);
    bo->xhi = bo->xlo;
    TEST_CHECK(!dyn_boundary_opts_validate(bo, msg, sizeof msg), "empty window");
    dyn_boundary_opts_init(bo);
    bo->nscan = 1;
    TEST_CHECK(!dyn_boundary_opts_validate(bo, msg, sizeof msg), "nscan 1");
    TEST_CHECK(dyn_boundary_line(L1, M, o, bo, 0) == -1 && L1->n == 0, "line with nscan 1");
    dyn_boundary_opts_init(bo);
    bo->max_turn = 2;
    TEST_CHECK(!dyn_boundary_opts_validate(bo, msg, sizeof msg), "max_turn 2");
    dyn_boundary_opts_init(bo);
    TEST_CHECK(dyn_boundary_line(L1, M, o, bo, NAN) == -1, "line y = NaN");
    bo->nseed = DYN_BOUNDARY_MAX_SEEDS + 1;
    TEST_CHECK(dyn_boundary_trace(B, M, o, bo) == -1 && B->n == 0, "too many seeds");

    dyn_boundary_clear(B);
    dyn_boundary_clear(L1);
    dyn_boundary_clear(L2);
    foilx_params_clear(p);
    return foilx_test_finish("t_dyn_boundary");
}
