/* The public certified equilibria (foilx_equilibria.h): the known results of
   (2.1) and their invariants (mirror pairs, lambda^2 = -h/mu, types from the
   signs of h), the solver context equal to the one-shot solve and to the
   library's own poly_equilibria_solve on a scan, statuses of refused input,
   the excluded reasons as enums, and two threads with a solver each. */
#include <pthread.h>
#include <string.h>
#include <foilx/foilx.h>
#include "harness.h"
#include "params.h"
#include "poly_equilibria.h"

/* lambda^2 mu + h contains 0 (mu = m + rho pi R^2) */
static int lambda_ok(const foilx_equilibrium_struct *e, const foilx_params *p, int k)
{
    arb_t mu, t;
    acb_t l2;
    fmpq_t v;
    int ok;
    arb_init(mu); arb_init(t); acb_init(l2); fmpq_init(v);
    foilx_params_get_fmpq(v, p, "R");
    arb_set_fmpq(t, v, 128);
    arb_sqr(t, t, 128);
    arb_const_pi(mu, 128);
    arb_mul(t, t, mu, 128);
    foilx_params_get_fmpq(v, p, "rho");
    arb_mul_fmpz(t, t, fmpq_numref(v), 128);
    arb_div_fmpz(t, t, fmpq_denref(v), 128);
    foilx_params_get_fmpq(v, p, "m");
    arb_set_fmpq(mu, v, 128);
    arb_add(mu, mu, t, 128);
    acb_sqr(l2, e->lambda[k], 128);
    acb_mul_arb(l2, l2, mu, 128);
    arb_add(acb_realref(l2), acb_realref(l2), e->h[k], 128);
    ok = acb_contains_zero(l2);
    arb_clear(mu); arb_clear(t); acb_clear(l2); fmpq_clear(v);
    return ok;
}

static int same_result(const foilx_equilibria_t a, const poly_equilibria_t b)
{
    if (a->n != b->n || a->nexcluded != b->nexcluded)
        return 0;
    for (slong i = 0; i < a->n; i++)
        if (!arb_equal(a->eq[i].x, b->eq[i].x) || !arb_equal(a->eq[i].y, b->eq[i].y)
            || !arb_equal(a->eq[i].U, b->eq[i].U) || (int) a->eq[i].potential_type != (int) b->eq[i].potential_type
            || (int) a->eq[i].phase_type != (int) b->eq[i].phase_type)
            return 0;
    for (slong i = 0; i < a->nexcluded; i++)
        if (strcmp(foilx_excluded_reason_text(a->excluded[i].reason), b->excluded[i].reason)
            || !arb_equal(a->excluded[i].x, b->excluded[i].x))
            return 0;
    return 1;
}

typedef struct
{
    int k0;
    long counts[12];
    int status_ok;
}
job;

/* a small count map over (a, q2/q1): a = 1 + k/4, q2/q1 = (j - 5)/5 */
static void *run_row(void *arg)
{
    job *J = (job *) arg;
    foilx_solver_t s;
    foilx_equilibria_t r;
    foilx_params *p = foilx_params_new();
    J->status_ok = foilx_solver_init(s, NULL) == FOILX_OK;
    foilx_equilibria_init(r);
    for (int j = 0; j < 12; j++)
    {
        foilx_params_set_si(p, "a", 4 + J->k0, 4);
        foilx_params_set_si(p, "q1", 5, 1);
        foilx_params_set_si(p, "q2", j - 5, 1);   /* j = 5: q2 = 0, a single source */
        J->counts[j] = foilx_solver_solve(r, s, p) == FOILX_OK ? (long) r->n : -1;
    }
    foilx_equilibria_clear(r);
    foilx_solver_clear(s);
    foilx_params_free(p);
    flint_cleanup();
    return NULL;
}

int main(void)
{
    foilx_params *p = foilx_params_new();
    foilx_equilibria_t r, r2;
    foilx_solver_t s;
    foilx_solver_opts_t o;
    foilx_status st;
    foilx_equilibria_init(r);
    foilx_equilibria_init(r2);

    /* (2.1): three equilibria, the on-axis maximum of U at x = 0.796485963671
       and a mirror pair of saddles (notes/poly.md) */
    st = foilx_equilibria_solve(r, p, NULL);
    TEST_CHECK(st == FOILX_OK && r->status == FOILX_OK && r->count_certified && r->n == 3 && r->reason[0] == '\0',
               "status %d n %ld reason %s", (int) st, (long) r->n, r->reason);
    if (r->n == 3)
    {
        arb_t t;
        arb_init(t);
        arb_set_str(t, "0.796485963671 +/- 1e-12", 64);
        TEST_CHECK(arb_overlaps(r->eq[0].x, t) && arb_is_zero(r->eq[0].y) && r->eq[0].on_axis, "on-axis point");
        TEST_CHECK(r->eq[0].potential_type == FOILX_POTENTIAL_MAXIMUM
                   && r->eq[0].phase_type == FOILX_PHASE_SADDLE_SADDLE, "maximum");
        for (int i = 1; i < 3; i++)
            TEST_CHECK(r->eq[i].potential_type == FOILX_POTENTIAL_SADDLE
                       && r->eq[i].phase_type == FOILX_PHASE_SADDLE_CENTER && !r->eq[i].on_axis, "saddle %d", i);
        arb_neg(t, r->eq[2].y);
        TEST_CHECK(arb_overlaps(r->eq[1].x, r->eq[2].x) && arb_overlaps(r->eq[1].y, t)
                   && arb_overlaps(r->eq[1].U, r->eq[2].U), "mirror pair");
        for (int i = 0; i < 3; i++)
        {
            const foilx_equilibrium_struct *e = r->eq + i;
            TEST_CHECK(lambda_ok(e, p, 0) && lambda_ok(e, p, 1), "lambda^2 = -h/mu at %d", i);
            /* the types follow from the proven signs of h */
            int neg = arb_is_negative(e->h[0]) + arb_is_negative(e->h[1]);
            int pos = arb_is_positive(e->h[0]) + arb_is_positive(e->h[1]);
            TEST_CHECK(neg + pos == 2 && (neg == 2) == (e->potential_type == FOILX_POTENTIAL_MAXIMUM)
                       && (neg == 1) == (e->potential_type == FOILX_POTENTIAL_SADDLE), "signs of h at %d", i);
            TEST_CHECK(arb_rel_accuracy_bits(e->x) > 45, "15 digits at %d", i);
        }
        arb_clear(t);
        TEST_CHECK(!strcmp(foilx_potential_type_name(r->eq[0].potential_type), "maximum")
                   && !strcmp(foilx_phase_type_name(r->eq[1].phase_type), "saddle-center"), "type names");
    }

    /* the solver on a scan equals one-shot solves and the library's own */
    TEST_CHECK(foilx_solver_init(s, NULL) == FOILX_OK, "solver");
    {
        poly_equilibria_t ref;
        poly_equilibria_opts_t po;
        poly_equilibria_init(ref);
        poly_equilibria_opts_init(po);
        for (int k = 0; k < (int) TEST_ITERS(12); k++)
        {
            foilx_params_set_si(p, "a", 301 + k, 100);
            foilx_params_set_si(p, "q1", 5, 1);
            foilx_params_set_si(p, "q2", 1 + k % 3 - (k % 4 == 3 ? 4 : 0), 1);
            foilx_params_set_si(p, "R", 1 + (k % 2), 1 + (k % 5));
            st = foilx_solver_solve(r, s, p);
            TEST_CHECK(st == r->status && (st == FOILX_OK || st == FOILX_UNDECIDED), "scan %d status %d", k, (int) st);
            foilx_equilibria_solve(r2, p, NULL);
            poly_equilibria_solve(ref, p, po);
            TEST_CHECK(same_result(r, ref) && r2->n == r->n, "scan %d: solver %ld, one-shot %ld, library %ld", k,
                       (long) r->n, (long) r2->n, (long) ref->n);
            for (slong i = 0; i < r->n && i < r2->n; i++)
                TEST_CHECK(arb_equal(r->eq[i].x, r2->eq[i].x), "scan %d point %ld", k, (long) i);
            for (slong i = 0; i < r->nexcluded; i++)
                TEST_CHECK(r->excluded[i].reason != FOILX_EXCLUDED_OTHER, "scan %d: an unknown excluded reason", k);
        }
        poly_equilibria_clear(ref);
    }

    /* a < R: the circles cross at (0, +-sqrt(R^2 - a^2)), roots of the
       cleared system exactly on both circles (notes/poly.md, section 3) */
    foilx_params_set_si(p, "a", 1, 2);
    foilx_params_set_si(p, "q1", 1, 1);
    foilx_params_set_si(p, "q2", 1, 1);
    foilx_params_set_si(p, "R", 1, 1);
    st = foilx_solver_solve(r, s, p);
    {
        int on_both = 0;
        for (slong i = 0; i < r->nexcluded; i++)
            on_both += r->excluded[i].reason == FOILX_EXCLUDED_ON_BOTH_CIRCLES;
        TEST_CHECK(st == FOILX_OK && on_both == 2, "a < R: status %d, %d roots on both circles", (int) st, on_both);
    }
    TEST_CHECK(!strcmp(foilx_excluded_reason_text(FOILX_EXCLUDED_INSIDE_LEFT_DISC), "inside the left contact disc")
               && !strcmp(foilx_excluded_reason_text((foilx_excluded_reason) 99), "another reason"), "reason texts");

    /* refused input: a status each, no list, a reason in plain words */
    foilx_params_set_si(p, "a", 0, 1);
    st = foilx_solver_solve(r, s, p);
    TEST_CHECK(st == FOILX_EDOMAIN && r->n == 0 && r->nexcluded == 0 && !strncmp(r->reason, "a = 0", 5)
               && strstr(r->reason, "--") == NULL, "a = 0: %d %s", (int) st, r->reason);
    foilx_params_set_si(p, "a", 2, 1);
    {
        char big[260];
        memset(big, '3', 250);
        big[250] = '\0';
        foilx_params_set_string(p, "q2", big);
        st = foilx_equilibria_solve(r, p, NULL);
        TEST_CHECK(st == FOILX_ELIMIT && r->n == 0, "q2 with 250 digits: %d %s", (int) st, r->reason);
        foilx_params_set_si(p, "q2", 1, 1);
    }
    foilx_solver_clear(s);
    foilx_solver_opts_init(o);
    o->digits = 0;
    TEST_CHECK(foilx_solver_init(s, o) == FOILX_EOPTION, "digits 0 refused");
    st = foilx_solver_solve(r, s, p);
    TEST_CHECK(st == FOILX_EOPTION && r->n == 0 && r->reason[0] != '\0', "solve with refused options: %s", r->reason);
    foilx_solver_clear(s);
    st = foilx_equilibria_solve(r, p, o);
    TEST_CHECK(st == FOILX_EOPTION && r->reason[0] != '\0', "one-shot with refused options");
    o->digits = 30;
    st = foilx_equilibria_solve(r, p, o);
    TEST_CHECK(st == FOILX_OK && r->n == 3 && arb_rel_accuracy_bits(r->eq[0].x) > 95, "30 digits");

    /* two threads, a solver each: the same counts as one thread */
    {
        job J[2][2];
        pthread_t th[2];
        for (int k = 0; k < 2; k++)
        {
            J[0][k].k0 = k;
            run_row(&J[0][k]);
        }
        for (int k = 0; k < 2; k++)
        {
            J[1][k].k0 = k;
            pthread_create(th + k, NULL, run_row, &J[1][k]);
        }
        for (int k = 0; k < 2; k++)
            pthread_join(th[k], NULL);
        for (int k = 0; k < 2; k++)
        {
            TEST_CHECK(J[0][k].status_ok && J[1][k].status_ok, "solvers");
            for (int j = 0; j < 12; j++)
                TEST_CHECK(J[0][k].counts[j] == J[1][k].counts[j] && J[0][k].counts[j] >= 0,
                           "row %d col %d: %ld vs %ld", k, j, J[0][k].counts[j], J[1][k].counts[j]);
        }
    }

    foilx_equilibria_clear(r);
    foilx_equilibria_clear(r2);
    foilx_params_free(p);
    return foilx_test_finish("t_api_equilibria");
}
