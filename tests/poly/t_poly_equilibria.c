/* poly_equilibria: the certified enumeration against closed forms,
   symmetries, invariances and an independent certified search.
   - Section 2.1 (q1 = q2): the origin for a > R, (0, +-sqrt(R^2 + s)) for
     a > sqrt(2) R and (0, +-sqrt(R^2 - s)) for sqrt(2) R < a < R sqrt(1+sqrt(2)),
     s = sqrt(a^4 - 2R^2a^2), computed here in Arb from the closed forms, with
     the exact count; nothing for a <= R; the exact on-circle roots
     (0, +-sqrt(R^2 - a^2)) (a < R) and (0, 0) (a = R) excluded;
   - Section 2.2 (q1 = -q2): only (0, 0) for a > R, a saddle of U;
   - the mirror x -> -x with q1 <-> q2; invariance of the list and the types
     under q -> lambda q, rho and m;
   - random parameters: grad U in balls contains 0 on every box, the types
     agree with the double-precision Hessian, and a certified subdivision
     search (ball exclusion / Krawczyk) of a bounded region finds no zero
     outside neighbourhoods proven to hold only the reported ones;
   - digits, and the undecided status past a tiny precision budget. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <flint/flint.h>
#include "harness.h"
#include "model.h"
#include "poly_equilibria.h"
#include "poly_krawczyk.h"
#include "independent_search.h"

static char desc_buf[300];

static const char *describe(const foilx_params_t p)
{
    char *s[6];
    const fmpq *v[6] = { p->a, p->q1, p->q2, p->R, p->rho, p->m };
    for (int i = 0; i < 6; i++)
        s[i] = fmpq_get_str(NULL, 10, v[i]);
    snprintf(desc_buf, sizeof desc_buf, "a=%s q1=%s q2=%s R=%s rho=%s m=%s", s[0], s[1], s[2], s[3], s[4], s[5]);
    for (int i = 0; i < 6; i++)
        flint_free(s[i]);
    return desc_buf;
}

static slong solve(poly_equilibria_t r, const foilx_params_t p, slong digits)
{
    poly_equilibria_opts_t o;
    poly_equilibria_opts_init(o);
    o->digits = digits;
    poly_equilibria_solve(r, p, o);
    TEST_CHECK(r->status == POLY_CERTIFIED, "status undecided (%s): %s", r->reason, describe(p));
    return r->n;
}

/* grad U contains 0 on every box */
static void check_boxes(const poly_equilibria_t r, const foilx_params_t p)
{
    model_arb_t M;
    arb_struct g[2];
    arb_init(g + 0); arb_init(g + 1);
    model_arb_init(M, p, 256);
    for (slong i = 0; i < r->n; i++)
    {
        model_arb_eval(NULL, g, NULL, M, r->eq[i].x, r->eq[i].y, 256);
        TEST_CHECK(arb_contains_zero(g + 0) && arb_contains_zero(g + 1),
                   "grad U does not contain 0 on box %ld: %s", i, describe(p));
        TEST_CHECK(model_arb_box_in_domain(M, r->eq[i].x, r->eq[i].y, 256),
                   "box %ld not in the domain: %s", i, describe(p));
    }
    model_arb_clear(M);
    arb_clear(g + 0); arb_clear(g + 1);
}

/* the closed forms of Section 2.1, evaluated here; returns the count and
   fills ys[] with the expected y (all with x = 0) */
static slong expected_equal(arb_ptr ys, const foilx_params_t p, slong prec)
{
    arb_t a, R, s, t, u;
    slong n = 0;
    arb_init(a); arb_init(R); arb_init(s); arb_init(t); arb_init(u);
    arb_set_fmpq(a, p->a, prec);
    arb_set_fmpq(R, p->R, prec);
    if (fmpq_cmp(p->a, p->R) > 0)
        arb_zero(ys + n++);                     /* the origin: outside both discs iff a > R */
    /* s^2 = a^4 - 2 R^2 a^2 */
    arb_mul(t, a, a, prec);
    arb_mul(u, R, R, prec);
    arb_mul_2exp_si(u, u, 1);
    arb_sub(u, t, u, prec);
    arb_mul(t, t, u, prec);                     /* a^2 (a^2 - 2R^2) */
    if (arb_is_positive(t))
    {
        arb_sqrt(s, t, prec);
        arb_mul(u, R, R, prec);
        arb_add(t, u, s, prec);                 /* R^2 + s > 0 */
        arb_sqrt(t, t, prec);
        arb_set(ys + n++, t);
        arb_neg(ys + n++, t);
        arb_sub(t, u, s, prec);                 /* R^2 - s */
        if (arb_is_positive(t))
        {
            arb_sqrt(t, t, prec);
            arb_set(ys + n++, t);
            arb_neg(ys + n++, t);
        }
        else
            TEST_CHECK(arb_is_negative(t), "closed form undecided: %s", describe(p));
    }
    else
        TEST_CHECK(arb_is_negative(t), "closed form undecided: %s", describe(p));
    arb_clear(a); arb_clear(R); arb_clear(s); arb_clear(t); arb_clear(u);
    return n;
}

static void test_equal_intensities(flint_rand_t st)
{
    foilx_params_t p;
    poly_equilibria_t r;
    arb_ptr ys = _arb_vec_init(5);
    foilx_params_init(p);
    poly_equilibria_init(r);
    /* a near R, sqrt(2) R = 1.41421356.., sqrt(1 + sqrt(2)) R = 1.55377397.., and spread */
    static const char *as[] = { "1/2", "1", "1001/1000", "999/1000", "1.2", "1.414", "1.4143", "1.4142136",
                                "1.4242", "1.5", "1.5537", "1.5538", "1.55377", "1.55378", "1.6", "2",
                                "3", "10", "7/5", "3/2", "1.01", "1.0000001" };
    slong nfixed = sizeof as / sizeof as[0];
    for (slong iter = 0; iter < nfixed + TEST_ITERS(30); iter++)
    {
        foilx_params_init(p);
        if (iter < nfixed)
        {
            foilx_params_set_str(p, "a", as[iter]);
            fmpq_one(p->q1);
            fmpq_one(p->q2);
        }
        else
        {
            fmpq_set_si(p->a, 1 + n_randint(st, 400), 1 + n_randint(st, 150));
            fmpq_set_si(p->q1, 1 + n_randint(st, 9), 1 + n_randint(st, 3));
            if (n_randint(st, 2)) fmpq_neg(p->q1, p->q1);
            fmpq_set(p->q2, p->q1);
            fmpq_set_si(p->R, 1 + n_randint(st, 5), 1 + n_randint(st, 5));
            fmpq_set_si(p->rho, 1 + n_randint(st, 3), 1 + n_randint(st, 3));
        }
        slong n = solve(r, p, 15);
        slong ne = expected_equal(ys, p, 256);
        TEST_CHECK(n == ne, "q1 = q2: %ld equilibria, expected %ld: %s", n, ne, describe(p));
        for (slong i = 0; i < n && n == ne; i++)
        {
            int hits = 0;
            for (slong j = 0; j < ne; j++)
                hits += arb_overlaps(r->eq[i].y, ys + j);
            TEST_CHECK(hits == 1 && arb_contains_zero(r->eq[i].x),
                       "q1 = q2: box %ld (x=%s, y=%s) matches %d closed forms: %s", i,
                       arb_get_str(r->eq[i].x, 10, 0), arb_get_str(r->eq[i].y, 10, 0), hits, describe(p));
            TEST_CHECK(arb_rel_accuracy_bits(r->eq[i].y) >= 45 || arb_is_zero(r->eq[i].y),
                       "q1 = q2: y not refined: %s", describe(p));
        }
        for (slong j = 0; j < ne && n == ne; j++)
        {
            int hits = 0;
            for (slong i = 0; i < n; i++)
                hits += arb_overlaps(r->eq[i].y, ys + j);
            TEST_CHECK(hits == 1, "q1 = q2: closed form %ld matched %d times: %s", j, hits, describe(p));
        }
        check_boxes(r, p);
        /* a < R: the circles meet at (0, +-sqrt(R^2 - a^2)), exact roots of the cleared system */
        int cmp = fmpq_cmp(p->a, p->R);
        if (cmp <= 0)
        {
            int found = 0;
            arb_t e;
            arb_init(e);
            fmpq_t t;
            fmpq_init(t);
            fmpq_mul(t, p->R, p->R);
            fmpq_submul(t, p->a, p->a);
            arb_set_fmpq(e, t, 256);
            arb_sqrtpos(e, e, 256);
            for (slong i = 0; i < r->nexcluded; i++)
                if (strstr(r->excluded[i].reason, "on both contact circles") != NULL
                    && strstr(r->excluded[i].reason, "(exact)") != NULL
                    && arb_contains_zero(r->excluded[i].x))
                {
                    arb_abs(e, e);
                    arb_t ay;
                    arb_init(ay);
                    arb_abs(ay, r->excluded[i].y);
                    found += arb_overlaps(ay, e);
                    arb_clear(ay);
                }
            TEST_CHECK(found == (cmp < 0 ? 2 : 1), "a <= R: %d exact on-circle roots listed, expected %d: %s",
                       found, cmp < 0 ? 2 : 1, describe(p));
            fmpq_clear(t);
            arb_clear(e);
        }
    }
    _arb_vec_clear(ys, 5);
    poly_equilibria_clear(r);
    foilx_params_clear(p);
}

static void test_opposite_intensities(flint_rand_t st)
{
    foilx_params_t p;
    poly_equilibria_t r;
    foilx_params_init(p);
    poly_equilibria_init(r);
    for (slong iter = 0; iter < TEST_ITERS(25); iter++)
    {
        fmpq_set_si(p->a, 1 + n_randint(st, 300), 1 + n_randint(st, 100));
        fmpq_set_si(p->q1, 1 + n_randint(st, 9), 1 + n_randint(st, 3));
        fmpq_neg(p->q2, p->q1);
        if (n_randint(st, 2)) fmpq_swap(p->q1, p->q2);
        fmpq_set_si(p->R, 1 + n_randint(st, 5), 1 + n_randint(st, 5));
        slong n = solve(r, p, 15);
        slong ne = fmpq_cmp(p->a, p->R) > 0 ? 1 : 0;
        TEST_CHECK(n == ne, "q1 = -q2: %ld equilibria, expected %ld: %s", n, ne, describe(p));
        if (n == 1)
        {
            TEST_CHECK(arb_contains_zero(r->eq[0].x) && arb_is_zero(r->eq[0].y) && r->eq[0].on_axis,
                       "q1 = -q2: not the origin: %s", describe(p));
            TEST_CHECK(r->eq[0].potential_type == POTENTIAL_SADDLE && r->eq[0].phase_type == PHASE_SADDLE_CENTER,
                       "q1 = -q2: origin is %s / %s, expected saddle / saddle-center: %s",
                       poly_potential_type_name(r->eq[0].potential_type),
                       poly_phase_type_name(r->eq[0].phase_type), describe(p));
        }
        check_boxes(r, p);
    }
    poly_equilibria_clear(r);
    foilx_params_clear(p);
}

static void random_params(foilx_params_t p, flint_rand_t st)
{
    fmpq_set_si(p->a, 1 + n_randint(st, 60), 1 + n_randint(st, 12));
    do {
        fmpq_set_si(p->q1, (slong) n_randint(st, 21) - 10, 1 + n_randint(st, 4));
        fmpq_set_si(p->q2, (slong) n_randint(st, 21) - 10, 1 + n_randint(st, 4));
    } while (fmpq_is_zero(p->q1) && fmpq_is_zero(p->q2));
    /* the edges of the parameter strip, often: q1 = -q2 and q2 = 0 */
    switch (n_randint(st, 6))
    {
        case 0:
            if (fmpq_is_zero(p->q1)) fmpq_set_si(p->q1, 3, 2);
            fmpq_neg(p->q2, p->q1);
            break;
        case 1:
            if (fmpq_is_zero(p->q1)) fmpq_set_si(p->q1, -2, 3);
            fmpq_zero(p->q2);
            break;
    }
    fmpq_set_si(p->R, 1 + n_randint(st, 6), 1 + n_randint(st, 6));
    fmpq_set_si(p->rho, 1 + n_randint(st, 5), 1 + n_randint(st, 3));
    fmpq_set_si(p->m, n_randint(st, 5), 1);
}

/* same list (boxes overlapping after the map x -> sx x) and same types */
static void check_same(const poly_equilibria_t A, const poly_equilibria_t B, int sx, const char *what,
                       const foilx_params_t p)
{
    TEST_CHECK(A->n == B->n, "%s: counts %ld and %ld: %s", what, A->n, B->n, describe(p));
    for (slong i = 0; i < A->n && A->n == B->n; i++)
    {
        int hits = 0;
        arb_t mx;
        arb_init(mx);
        for (slong j = 0; j < B->n; j++)
        {
            arb_mul_si(mx, B->eq[j].x, sx, 64);
            if (arb_overlaps(A->eq[i].x, mx) && arb_overlaps(A->eq[i].y, B->eq[j].y))
            {
                hits++;
                TEST_CHECK(A->eq[i].potential_type == B->eq[j].potential_type
                           && A->eq[i].phase_type == B->eq[j].phase_type,
                           "%s: types differ at box %ld: %s", what, i, describe(p));
            }
        }
        TEST_CHECK(hits == 1, "%s: box %ld matched %d times: %s", what, i, hits, describe(p));
        arb_clear(mx);
    }
}

static slong independent_search(const poly_equilibria_t r, slong nr, const foilx_params_t p)
{
    double L;
    slong left = foilx_test_independent_search(&L, r, nr, p);
    TEST_CHECK(left == 0 || nr < r->n, "search: %ld boxes of [-%g, %g] x [0, %g] undecided (a zero not reported?): %s",
               left, L, L, L, describe(p));
    return left;
}

/* the types against the double-precision Hessian at the midpoint */
static void check_types_double(const poly_equilibria_t r, const foilx_params_t p)
{
    model_d_t M;
    model_d_init(M, p);
    for (slong i = 0; i < r->n; i++)
    {
        double h[3], x = arf_get_d(arb_midref(r->eq[i].x), ARF_RND_NEAR), y = arf_get_d(arb_midref(r->eq[i].y), ARF_RND_NEAR);
        model_d_eval(NULL, NULL, h, M, x, y);
        double det = h[0] * h[2] - h[1] * h[1], tr = h[0] + h[2], sc = h[0] * h[0] + h[2] * h[2] + h[1] * h[1];
        if (fabs(det) < 1e-8 * sc)
            continue;
        poly_potential_type t = det < 0 ? POTENTIAL_SADDLE : tr < 0 ? POTENTIAL_MAXIMUM : POTENTIAL_MINIMUM;
        TEST_CHECK(t == r->eq[i].potential_type, "type %s, double Hessian says %s at box %ld: %s",
                   poly_potential_type_name(r->eq[i].potential_type), poly_potential_type_name(t), i, describe(p));
        poly_phase_type ph = t == POTENTIAL_SADDLE ? PHASE_SADDLE_CENTER : t == POTENTIAL_MAXIMUM
                             ? PHASE_SADDLE_SADDLE : PHASE_CENTER_CENTER;
        TEST_CHECK(ph == r->eq[i].phase_type, "phase type mismatch at box %ld: %s", i, describe(p));
        /* lambda^2 = -h/mu */
        for (int k = 0; k < 2; k++)
        {
            acb_t l2;
            arb_t v;
            acb_init(l2); arb_init(v);
            acb_sqr(l2, r->eq[i].lambda[k], 64);
            arb_set_d(v, M->mu);
            arb_mul(v, v, acb_realref(l2), 64);
            arb_add(v, v, r->eq[i].h[k], 64);
            TEST_CHECK(arb_contains_zero(v) || fabs(arf_get_d(arb_midref(v), ARF_RND_NEAR)) < 1e-12 * sqrt(sc),
                       "lambda^2 != -h/mu at box %ld: %s", i, describe(p));
            acb_clear(l2); arb_clear(v);
        }
    }
}

static void test_random(flint_rand_t st)
{
    foilx_params_t p, q;
    poly_equilibria_t r, s;
    foilx_params_init(p);
    foilx_params_init(q);
    poly_equilibria_init(r);
    poly_equilibria_init(s);
    for (slong iter = 0; iter < TEST_ITERS(16); iter++)
    {
        if (iter == 0)
            foilx_params_init(p);   /* the paper's (2.1) */
        else
            random_params(p, st);
        solve(r, p, 15);
        check_boxes(r, p);
        check_types_double(r, p);
        independent_search(r, r->n, p);
        /* the search is not vacuous: hiding the last reported zero with
           y >= 0 leaves boxes undecided */
        for (slong k = r->n - 1; k >= 0 && iter < 3; k--)
            if (!arb_is_negative(r->eq[k].y))
            {
                poly_equilibrium_struct t = r->eq[k];
                r->eq[k] = r->eq[r->n - 1];
                r->eq[r->n - 1] = t;
                TEST_CHECK(independent_search(r, r->n - 1, p) > 0,
                           "search: a hidden equilibrium was not detected: %s", describe(p));
                break;
            }
        /* mirror: (a, q2, q1) has the list mirrored in x */
        foilx_params_set(q, p);
        fmpq_swap(q->q1, q->q2);
        solve(s, q, 15);
        check_same(r, s, -1, "mirror x -> -x, q1 <-> q2", p);
        /* q -> lambda q, rho and m changed */
        foilx_params_set(q, p);
        fmpq_t lam;
        fmpq_init(lam);
        fmpq_set_si(lam, (slong) n_randint(st, 7) - 3, 1 + n_randint(st, 4));
        if (fmpq_is_zero(lam))
            fmpq_set_si(lam, 7, 3);
        fmpq_mul(q->q1, q->q1, lam);
        fmpq_mul(q->q2, q->q2, lam);
        fmpq_set_si(q->rho, 1 + n_randint(st, 9), 1 + n_randint(st, 9));
        fmpq_set_si(q->m, n_randint(st, 9), 1 + n_randint(st, 2));
        solve(s, q, 15);
        check_same(r, s, 1, "scaling q1, q2 together, rho, m", p);
        fmpq_clear(lam);
    }
    poly_equilibria_clear(r);
    poly_equilibria_clear(s);
    foilx_params_clear(p);
    foilx_params_clear(q);
}

/* is the excluded point certainly outside the closed discs? (it must not be) */
static int model_d_in_domain_check(const foilx_params_t p, const poly_excluded_struct *e)
{
    model_arb_t M;
    int r;
    model_arb_init(M, p, 128);
    r = model_arb_box_in_domain(M, e->x, e->y, 128);
    model_arb_clear(M);
    return r;
}

static void test_digits_and_budget(void)
{
    foilx_params_t p;
    poly_equilibria_t r;
    poly_equilibria_opts_t o;
    foilx_params_init(p);
    poly_equilibria_init(r);
    solve(r, p, 40);
    for (slong i = 0; i < r->n; i++)
    {
        TEST_CHECK(arb_rel_accuracy_bits(r->eq[i].x) >= 130 && (r->eq[i].on_axis || arb_rel_accuracy_bits(r->eq[i].y) >= 130),
                   "digits=40 not reached at box %ld (x=%s)", i, arb_get_str(r->eq[i].x, 50, 0));
    }
    TEST_CHECK(r->n == 3, "(2.1): %ld equilibria", r->n);
    /* the roots of the cleared system at the sources (-+a, 0) are recognised exactly */
    {
        int left = 0, right = 0;
        for (slong i = 0; i < r->nexcluded; i++)
        {
            const poly_excluded_struct *e = r->excluded + i;
            if (arb_is_exact(e->x) && arb_is_zero(e->y) && strstr(e->reason, "(exact)") != NULL)
            {
                left += arf_equal_si(arb_midref(e->x), -2) && strstr(e->reason, "left source") != NULL;
                right += arf_equal_si(arb_midref(e->x), 2) && strstr(e->reason, "right source") != NULL;
            }
        }
        TEST_CHECK(left == 1 && right == 1, "(2.1): sources excluded exactly %d, %d times", left, right);
        for (slong i = 0; i < r->nexcluded; i++)
            TEST_CHECK(!model_d_in_domain_check(p, r->excluded + i), "(2.1): excluded root %ld is in the domain", i);
    }
    /* a budget below the first precision level: never a certificate, always a reason
       (undecided; or refused once poly_equilibria_solve checks its options first:
       poly_equilibria_opts_check refuses prec_max < POLY_PREC_MIN = 64) */
    poly_equilibria_opts_init(o);
    o->prec_max = 32;
    int stt = poly_equilibria_solve(r, p, o);
    TEST_CHECK(stt != POLY_CERTIFIED && r->status == stt && strlen(r->reason) > 0 && !r->count_certified,
               "prec_max = 32: status %d reason '%s'", stt, r->reason);
    poly_equilibria_clear(r);
    foilx_params_clear(p);
}

int main(void)
{
    flint_rand_t st;
    flint_randinit(st);
    test_equal_intensities(st);
    test_opposite_intensities(st);
    test_random(st);
    test_digits_and_budget();
    flint_randclear(st);
    return foilx_test_finish("t_poly_equilibria");
}
