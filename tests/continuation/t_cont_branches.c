/* Continuation (heuristic) checked against closed forms and invariants:
   every continued point is an equilibrium (grad U = 0 relative to the size
   of the terms), for q1 = q2 the fold lies at a = sqrt(2) R and the
   pitchfork at a = sqrt(1 + sqrt(2)) R (computed here independently), the
   points on x = 0 satisfy the quartic y^4 - 2R^2y^2 + R^4 + 2R^2a^2 - a^4 = 0
   of Sec. 2.1, and all five equilibria are followed; a side branch meeting
   the pitchfork first still yields every branch through it. */
#include <math.h>
#include <string.h>
#include "harness.h"
#include "cont.h"
#include "poly_equilibria.h"
#include "cont_bif.h"

static void run(cont_result_t r, const char *q1, const char *q2, const char *R, double lo, double hi, int seeds,
                model_d_t M)
{
    foilx_params_t p;
    foilx_params_init(p);
    foilx_params_set_str(p, "q1", q1);
    foilx_params_set_str(p, "q2", q2);
    foilx_params_set_str(p, "R", R);
    model_d_init(M, p);
    cont_opts_t o;
    cont_opts_init(o);
    o->lo = lo;
    o->hi = hi;
    o->seed_samples = seeds;
    cont_result_init(r);
    cont_d_run(r, M, NULL, 0, 0, o);
    foilx_params_clear(p);
}

/* max |grad U| / scale over all points, scale = |q1|^2 + |q2|^2 times rho/(4 pi R) */
static double worst_residual(const cont_result_t r, const model_d_t M)
{
    double w = 0;
    for (slong i = 0; i < r->nbranch; i++)
        for (slong j = 0; j < r->br[i].n; j++)
        {
            const cont_point_struct *p = r->br[i].pt + j;
            model_d_t N;
            double g[2], u[3] = { p->x, p->y, p->lambda };
            cont_d_model_at(N, M, CONT_PARAM_A, p->lambda);
            model_d_eval(NULL, g, NULL, N, u[0], u[1]);
            double scale = N->c * (N->q1 * N->q1 + N->q2 * N->q2 + fabs(N->q1 * N->q2)) / N->R;
            w = fmax(w, fmax(fabs(g[0]), fabs(g[1])) / scale);
        }
    return w;
}

static void check_equal_sources(const char *Rs, double R, double lo, double hi, int seeds)
{
    cont_result_t r;
    model_d_t M;
    run(r, "1", "1", Rs, lo, hi, seeds, M);
    double afold = sqrt(2.0) * R, apitch = sqrt(1 + sqrt(2.0)) * R;
    int nfold = 0, npitch = 0, nother = 0;
    for (slong i = 0; i < r->nspecial; i++)
    {
        const cont_special_struct *s = r->sp + i;
        if (s->kind == CONT_SP_FOLD)
        {
            nfold++;
            TEST_CHECK(s->refined && fabs(s->lambda - afold) <= 1e-12 && fabs(s->dlambda) <= 1e-12,
                       "R=%s fold at a=%.17g, expected sqrt(2)R=%.17g", Rs, s->lambda, afold);
            TEST_CHECK(fabs(s->x) < 1e-12 && fabs(fabs(s->y) - R) < 1e-9, "fold at (%g,%g), expected (0,+-R)", s->x, s->y);
        }
        else if (s->kind == CONT_SP_PITCHFORK_Y)
        {
            npitch++;
            TEST_CHECK(s->refined && fabs(s->lambda - apitch) <= 1e-12 && fabs(s->dlambda) <= 1e-12,
                       "R=%s pitchfork at a=%.17g, expected sqrt(1+sqrt2)R=%.17g", Rs, s->lambda, apitch);
            TEST_CHECK(s->x == 0 && s->y == 0, "pitchfork at (%g,%g)", s->x, s->y);
        }
        else if (s->kind == CONT_SP_BRANCH_POINT || s->kind == CONT_SP_PITCHFORK_X || s->kind == CONT_SP_STALLED)
            nother++;
    }
    TEST_CHECK(nfold == 2, "R=%s: %d folds (expected the pair at (0,+-R))", Rs, nfold);
    TEST_CHECK(npitch == 1, "R=%s: %d pitchforks", Rs, npitch);
    TEST_CHECK(nother == 0, "R=%s: %d unexpected special points", Rs, nother);
    TEST_CHECK(r->nbranch == 5, "R=%s: %ld half-branches, expected 5", Rs, (long) r->nbranch);
    double w = worst_residual(r, M);
    TEST_CHECK(w < 1e-10, "R=%s: relative |grad U| up to %g", Rs, w);
    /* points off the x-axis lie on x = 0 and solve the quartic */
    double worst_q = 0;
    for (slong i = 0; i < r->nbranch; i++)
        for (slong j = 0; j < r->br[i].n; j++)
        {
            const cont_point_struct *p = r->br[i].pt + j;
            if (p->y == 0)
            {
                TEST_CHECK(fabs(p->x) < 1e-12, "axis point off x=0: (%g, 0) at a=%g", p->x, p->lambda);
                continue;
            }
            double a2 = p->lambda * p->lambda, y2 = p->y * p->y, R2 = R * R;
            double q = y2 * y2 - 2 * R2 * y2 + R2 * R2 + 2 * R2 * a2 - a2 * a2;
            worst_q = fmax(worst_q, fabs(q) / (a2 * a2 + y2 * y2 + R2 * R2));
            TEST_CHECK(fabs(p->x) < 1e-12, "off-axis point with x=%g at a=%g", p->x, p->lambda);
        }
    TEST_CHECK(worst_q < 1e-9, "R=%s: quartic residual %g", Rs, worst_q);
    /* count at a witness in each regime: 1, 5, 3 */
    double wit[3] = { 0.5 * (R + afold), 0.5 * (afold + apitch), 0.5 * (apitch + hi) };
    int expect[3] = { 1, 5, 3 };
    for (int k = 0; k < 3; k++)
    {
        if (wit[k] < lo)
            continue;
        int n = 0;
        for (slong i = 0; i < r->nbranch; i++)
            for (slong j = 0; j + 1 < r->br[i].n; j++)
            {
                double l0 = r->br[i].pt[j].lambda, l1 = r->br[i].pt[j + 1].lambda;
                n += (l0 - wit[k]) * (l1 - wit[k]) < 0;
            }
        TEST_CHECK(n == expect[k], "R=%s: %d branch crossings at a=%g, expected %d", Rs, n, wit[k], expect[k]);
    }
    cont_result_clear(r);
}

/* the continuation's points at lambda = hi match the core's certified
   equilibria at a = hi one to one; Krawczyk certifies the regular points */
static void check_against_core(const char *q1, const char *q2, const char *his, double hi)
{
    foilx_params_t p;
    model_d_t M;
    foilx_params_init(p);
    foilx_params_set_str(p, "q1", q1);
    foilx_params_set_str(p, "q2", q2);
    foilx_params_set_str(p, "a", his);
    model_d_init(M, p);
    cont_opts_t o;
    cont_opts_init(o);
    o->lo = 1.01;
    o->hi = hi;
    cont_result_t r;
    cont_result_init(r);
    cont_d_run(r, M, NULL, 0, 0, o);
    poly_equilibria_t E;
    poly_equilibria_opts_t eo;
    poly_equilibria_opts_init(eo);
    poly_equilibria_init(E);
    poly_equilibria_solve(E, p, eo);
    TEST_CHECK(E->count_certified || E->status == POLY_CERTIFIED, "core undecided: %s", E->reason);
    int nend = 0;
    for (slong b = 0; b < r->nbranch; b++)
    {
        const cont_point_struct *q = r->br[b].pt + r->br[b].n - 1;
        if (q->lambda != hi)
            continue;
        nend++;
        int match = 0;
        for (slong i = 0; i < E->n; i++)
        {
            double ex = arf_get_d(arb_midref(E->eq[i].x), ARF_RND_NEAR), ey = arf_get_d(arb_midref(E->eq[i].y), ARF_RND_NEAR);
            match += hypot(ex - q->x, ey - q->y) < 1e-9;
        }
        TEST_CHECK(match == 1, "(%s,%s) continuation point (%.17g, %.17g) at a=%g matches %d certified equilibria", q1, q2,
                   q->x, q->y, hi, match);
    }
    TEST_CHECK(nend == E->n, "(%s,%s): %d branches reach a=%g, %ld certified equilibria", q1, q2, nend, hi, (long) E->n);
    slong nc = cont_certify_points(r, p, CONT_PARAM_A), np = 0;
    for (slong b = 0; b < r->nbranch; b++)
        np += r->br[b].n;
    /* only the refined fold/pitchfork end points (degenerate) may fail */
    TEST_CHECK(nc >= np - 2 * (slong) r->nspecial, "(%s,%s): %ld of %ld points certified", q1, q2, (long) nc, (long) np);
    poly_equilibria_clear(E);
    cont_result_clear(r);
    foilx_params_clear(p);
}

/* Physical ends (issue 9): for lambda = a over lo:hi crossing a = R every
   branch ends with a named reason well under the step limit, and the branch
   that runs into the contact circles ends with one "contact" event where the
   two circles touch (the origin, a = R: the closed form) and where the
   certified table has a critical value from the contact polynomials. Before
   the fix (5, 1), (1, 5), (-3, 1), (2, -1) crept to the step limit at
   a = 1.00005 and ended "stalled". */
static void check_boundary_ends(const char *q1, const char *q2, const char *Rs, double R, double lo, double hi)
{
    cont_result_t r;
    model_d_t M;
    cont_opts_t o;
    cont_opts_init(o);
    run(r, q1, q2, Rs, lo, hi, 5, M);
    slong total = 0;
    int ncontact = 0;
    for (slong i = 0; i < r->nbranch; i++)
    {
        const cont_branch_struct *b = r->br + i;
        total += b->n;
        TEST_CHECK(b->end == CONT_SP_RANGE_END || b->end == CONT_SP_CONTACT || b->end == CONT_SP_ESCAPE
                   || b->end == CONT_SP_PITCHFORK_Y || b->end == CONT_SP_PITCHFORK_X,
                   "(%s,%s,R=%s) branch %ld ends '%s' at a=%.10g", q1, q2, Rs, (long) i,
                   cont_special_kind_name(b->end), b->pt[b->n - 1].lambda);
        TEST_CHECK(b->n < o->max_steps / 4, "(%s,%s,R=%s) branch %ld: %ld points (step limit %ld)", q1, q2, Rs,
                   (long) i, (long) b->n, (long) o->max_steps);
    }
    TEST_CHECK(total < 2000, "(%s,%s,R=%s): %ld points in all", q1, q2, Rs, (long) total);
    /* the certified contact value: a critical value whose origin names a contact circle, near R */
    foilx_params_t p;
    foilx_params_init(p);
    foilx_params_set_str(p, "q1", q1);
    foilx_params_set_str(p, "q2", q2);
    foilx_params_set_str(p, "R", Rs);
    bif_table_t T;
    bif_opts_t bo;
    bif_opts_init(bo);
    fmpq_set_si(bo->lo, 1, 10);
    fmpq_set_si(bo->hi, 4, 1);
    bo->hi_inf = 0;
    bif_table_init(T);
    TEST_CHECK(bif_table_compute(T, p, bo) == BIF_OK, "(%s,%s,R=%s) table: %s", q1, q2, Rs, T->reason);
    double acert = NAN;
    for (slong i = 0; i < T->ncrit; i++)
    {
        double c = arf_get_d(arb_midref(T->crit[i].value), ARF_RND_NEAR);
        if (strstr(T->crit[i].origin, "contact circle") && fabs(c - R) < 1e-6 * R)
            acert = c;
    }
    TEST_CHECK(fabs(acert - R) < 1e-15 * R, "(%s,%s,R=%s): certified contact value %.17g, expected R", q1, q2, Rs, acert);
    for (slong i = 0; i < r->nspecial; i++)
    {
        const cont_special_struct *s = r->sp + i;
        TEST_CHECK(s->kind != CONT_SP_STALLED, "(%s,%s,R=%s) stalled at a=%.10g: %s", q1, q2, Rs, s->lambda, s->note);
        if (s->kind != CONT_SP_CONTACT)
            continue;
        ncontact++;
        TEST_CHECK(s->circle == 2, "(%s,%s,R=%s) contact with circle %d, expected both (the origin)", q1, q2, Rs,
                   s->circle);
        TEST_CHECK(s->gap >= 0 && s->gap < 1e-9 * R, "(%s,%s,R=%s) contact gap %g", q1, q2, Rs, s->gap);
        TEST_CHECK(fabs(s->lambda - acert) < 1e-7 * R && fabs(s->lambda_end - acert) < 1e-8 * R,
                   "(%s,%s,R=%s) contact at a=%.17g (extrapolated %.17g), certified %.17g", q1, q2, Rs, s->lambda,
                   s->lambda_end, acert);
        TEST_CHECK(hypot(s->x, s->y) < 1e-6 * R, "(%s,%s,R=%s) contact at (%g, %g), expected the origin", q1, q2, Rs,
                   s->x, s->y);
    }
    TEST_CHECK(ncontact == 1, "(%s,%s,R=%s): %d contact events, expected 1", q1, q2, Rs, ncontact);
    bif_table_clear(T);
    bif_opts_clear(bo);
    foilx_params_clear(p);
    cont_result_clear(r);
}

/* Escape (lambda = q2, q1 = 2, a = 2, q2 in [-3, -1]): the two far equilibria
   on each side run to infinity as q2 -> -q1 (for q1 = -q2 there are none
   off x = 0): four "escape" events, 1/|z| extrapolating to q2 = -2, and no
   branch near the step limit. */
static void check_escape(void)
{
    foilx_params_t p;
    model_d_t M;
    foilx_params_init(p);
    foilx_params_set_str(p, "q1", "2");
    foilx_params_set_str(p, "q2", "-1");
    foilx_params_set_str(p, "a", "2");
    model_d_init(M, p);
    cont_opts_t o;
    cont_opts_init(o);
    o->param = CONT_PARAM_Q2;
    o->lo = -3;
    o->hi = -1;
    cont_result_t r;
    cont_result_init(r);
    cont_d_run(r, M, NULL, 0, 0, o);
    int nesc = 0;
    for (slong i = 0; i < r->nbranch; i++)
        TEST_CHECK(r->br[i].end != CONT_SP_STALLED && r->br[i].n < o->max_steps / 4,
                   "escape run: branch %ld ends '%s' after %ld points", (long) i,
                   cont_special_kind_name(r->br[i].end), (long) r->br[i].n);
    for (slong i = 0; i < r->nspecial; i++)
        if (r->sp[i].kind == CONT_SP_ESCAPE)
        {
            nesc++;
            TEST_CHECK(fabs(r->sp[i].lambda_end + 2) < 5e-3, "escape extrapolated to q2=%.10g, expected -2",
                       r->sp[i].lambda_end);
        }
    TEST_CHECK(nesc == 4, "%d escape events, expected 4", nesc);
    cont_result_clear(r);
    foilx_params_clear(p);
}

int main(void)
{
    check_against_core("1", "1", "3", 3.0);
    check_against_core("5", "1", "5/2", 2.5);
    check_equal_sources("1", 1.0, 1.01, 3, 5);
    check_equal_sources("3/2", 1.5, 1.6, 4, 5);
    /* a pitchfork met from a side branch: the only seed is (0, y2) at a = 1.45
       on the branch that dies in the pitchfork; the three other half-branches
       at the pitchfork must be followed from there */
    {
        foilx_params_t p;
        model_d_t M;
        foilx_params_init(p);
        foilx_params_set_str(p, "q1", "1");
        foilx_params_set_str(p, "q2", "1");
        model_d_init(M, p);
        cont_opts_t o;
        cont_opts_init(o);
        o->lo = 1.45;
        o->hi = 3;
        o->seed_samples = 1;
        double a = 1.45, y2 = sqrt(1 - sqrt(a * a * a * a - 2 * a * a)), seed[2] = { 0, y2 };
        TEST_CHECK(cont_d_newton_fixed(seed, M, CONT_PARAM_A, a, 1e-14), "seed Newton");
        cont_result_t r;
        cont_result_init(r);
        cont_d_run(r, M, seed, 1, 0, o);
        int npitch = 0, side = 0, axis_up = 0;
        for (slong i = 0; i < r->nspecial; i++)
            if (r->sp[i].kind == CONT_SP_PITCHFORK_Y)
            {
                npitch++;
                side = strstr(r->sp[i].note, "side") != NULL;
                TEST_CHECK(fabs(r->sp[i].lambda - sqrt(1 + sqrt(2.0))) <= 1e-12, "pitchfork at %.17g", r->sp[i].lambda);
            }
        for (slong i = 0; i < r->nbranch; i++)
        {
            const cont_point_struct *q = r->br[i].pt + r->br[i].n - 1;
            axis_up += q->y == 0 && q->lambda == 3;
        }
        TEST_CHECK(npitch == 1 && side, "pitchfork from the side branch: %d found, side=%d", npitch, side);
        TEST_CHECK(r->nbranch == 5, "%ld half-branches, expected 5", (long) r->nbranch);
        TEST_CHECK(axis_up == 1, "the axis branch beyond the pitchfork was not followed");
        cont_result_clear(r);
        foilx_params_clear(p);
    }
    /* q1 != q2: still equilibria everywhere, pitchfork on the axis */
    {
        cont_result_t r;
        model_d_t M;
        run(r, "5", "1", "1", 1.01, 5, 5, M);
        double w = worst_residual(r, M);
        TEST_CHECK(w < 1e-10, "(5,1): relative |grad U| up to %g", w);
        int npitch = 0;
        for (slong i = 0; i < r->nspecial; i++)
            if (r->sp[i].kind == CONT_SP_PITCHFORK_Y)
            {
                npitch++;
                TEST_CHECK(r->sp[i].refined && r->sp[i].dlambda <= 1e-12, "(5,1) pitchfork not refined");
                /* at the pitchfork U_yy = 0 on the axis */
                model_d_t N;
                double hess[3];
                cont_d_model_at(N, M, CONT_PARAM_A, r->sp[i].lambda);
                model_d_eval(NULL, NULL, hess, N, r->sp[i].x, 0);
                TEST_CHECK(fabs(hess[2]) < 1e-12 * (fabs(hess[0]) + 1), "U_yy = %g at the pitchfork", hess[2]);
            }
        TEST_CHECK(npitch == 1, "(5,1): %d pitchforks", npitch);
        cont_result_clear(r);
    }
    check_boundary_ends("1", "1", "1", 1.0, 0.2, 4);
    check_boundary_ends("1", "-1", "1", 1.0, 0.2, 4);
    check_boundary_ends("5", "1", "1", 1.0, 0.2, 4);
    check_boundary_ends("1", "5", "1", 1.0, 0.2, 4);
    check_boundary_ends("-3", "1", "1", 1.0, 0.2, 4);
    check_boundary_ends("2", "-1", "1", 1.0, 0.2, 4);
    check_boundary_ends("5", "1", "3/2", 1.5, 0.3, 4);
    check_escape();
    /* q2 = 0: U = c q1^2 ln(1 - R^2/D1) is monotone in D1, no equilibrium, no branch */
    {
        cont_result_t r;
        model_d_t M;
        run(r, "1", "0", "1", 0.2, 4, 5, M);
        TEST_CHECK(r->nbranch == 0, "q2 = 0: %ld branches", (long) r->nbranch);
        cont_result_clear(r);
    }
    /* lambda = q2 -> 0 (q1 = 2, a = 2, q2 in [-0.2, 1]): from both sides the
       axis equilibrium runs into the weak source's circle alone, at q2 = 0
       (closed form: the q2 terms vanish; the gap goes like q2^2) */
    {
        foilx_params_t p;
        model_d_t M;
        foilx_params_init(p);
        foilx_params_set_str(p, "q1", "2");
        foilx_params_set_str(p, "q2", "1");
        foilx_params_set_str(p, "a", "2");
        model_d_init(M, p);
        cont_opts_t o;
        cont_opts_init(o);
        o->param = CONT_PARAM_Q2;
        o->lo = -0.2;
        o->hi = 1;
        cont_result_t r;
        cont_result_init(r);
        cont_d_run(r, M, NULL, 0, 0, o);
        int nc = 0;
        for (slong i = 0; i < r->nbranch; i++)
            TEST_CHECK(r->br[i].end != CONT_SP_STALLED && r->br[i].n < o->max_steps / 4, "q2 run: branch %ld '%s', %ld points",
                       (long) i, cont_special_kind_name(r->br[i].end), (long) r->br[i].n);
        for (slong i = 0; i < r->nspecial; i++)
            if (r->sp[i].kind == CONT_SP_CONTACT)
            {
                nc++;
                TEST_CHECK(r->sp[i].circle == 1 && fabs(r->sp[i].lambda) < 1e-4 && fabs(r->sp[i].lambda_end) < 1e-4,
                           "q2 contact: circle %d at q2=%g (extrapolated %g)", r->sp[i].circle, r->sp[i].lambda,
                           r->sp[i].lambda_end);
            }
        TEST_CHECK(nc == 2, "q2 -> 0: %d contact events, expected 2", nc);
        cont_result_clear(r);
        foilx_params_clear(p);
    }
    return foilx_test_finish("t_cont_branches");
}
