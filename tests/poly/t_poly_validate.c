/* Validation of the inputs of the exact entry points and the normalisation
   of (q1, q2) (issue 9, items 2 and 3):
   - poly_equilibria_opts_check: digits in [1, POLY_DIGITS_MAX], prec_max in
     [POLY_PREC_MIN, POLY_PREC_LIMIT] (digits = -5 and prec_max = -1 refused);
   - poly_equilibria_input_check: the parameters first (a = 0 refused, in
     plain words), then the options;
   - the systems of (q1, q2) = s (n1, n2) are those of (n1, n2) with the
     numerators times s^2 (both constructors), and the certified equilibria
     of q1 = 10^50, q2 = 5 10^50 are those of (1, 5): the same boxes, types
     and count, with U times 10^100;
   - a too-large input is refused at once (well under a second). */
#include <string.h>
#include <time.h>
#include "harness.h"
#include "params.h"
#include "poly_equilibria.h"
#include "poly_opts_check.h"
#include "poly_system.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static void check_opts(void)
{
    poly_equilibria_opts_t o;
    char msg[300];
    struct { slong digits, prec_max; int ok; } cases[] = {
        { 15, 4096, 1 }, { 1, 64, 1 }, { POLY_DIGITS_MAX, POLY_PREC_LIMIT, 1 },
        { 0, 4096, 0 }, { -5, 4096, 0 }, { POLY_DIGITS_MAX + 1, 4096, 0 },
        { 15, -1, 0 }, { 15, 0, 0 }, { 15, POLY_PREC_MIN - 1, 0 }, { 15, POLY_PREC_LIMIT + 1, 0 },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
    {
        poly_equilibria_opts_init(o);
        o->digits = cases[i].digits;
        o->prec_max = cases[i].prec_max;
        int e = poly_equilibria_opts_check(msg, sizeof msg, o);
        TEST_CHECK((e == FOILX_PARAMS_OK) == cases[i].ok && (cases[i].ok || strstr(msg, "must lie between")),
                   "digits %ld, prec_max %ld: code %d '%s'", (long) cases[i].digits, (long) cases[i].prec_max, e, msg);
        TEST_CHECK(poly_equilibria_opts_check(NULL, 0, o) == e, "NULL msg");
    }
    poly_equilibria_opts_init(o);
    TEST_CHECK(poly_equilibria_opts_check(msg, sizeof msg, o) == FOILX_PARAMS_OK, "defaults: %s", msg);
}

static void check_input(void)
{
    foilx_params_t p;
    poly_equilibria_opts_t o;
    char msg[300];
    foilx_params_init(p);
    poly_equilibria_opts_init(o);
    TEST_CHECK(poly_equilibria_input_check(msg, sizeof msg, p, o) == FOILX_PARAMS_OK, "defaults: %s", msg);
    foilx_params_set_str(p, "a", "0");
    o->digits = -5;
    int e = poly_equilibria_input_check(msg, sizeof msg, p, o);
    TEST_CHECK(e == FOILX_PARAMS_OUT_OF_DOMAIN && strstr(msg, "a = 0") && !strstr(msg, "--"), "a = 0: %d '%s'", e, msg);
    foilx_params_set_str(p, "a", "2");
    e = poly_equilibria_input_check(msg, sizeof msg, p, o);
    TEST_CHECK(e == FOILX_PARAMS_OUT_OF_DOMAIN && strstr(msg, "digits"), "digits = -5: %d '%s'", e, msg);
    o->digits = 15;
    /* too large: refused at once */
    double t0 = now();
    foilx_params_set_str(p, "R", "1e10000");
    e = poly_equilibria_input_check(msg, sizeof msg, p, o);
    TEST_CHECK(e == FOILX_PARAMS_TOO_LARGE && strstr(msg, "too large"), "R = 1e10000: %d '%s'", e, msg);
    foilx_params_set_str(p, "R", "1");
    foilx_params_set_str(p, "q2", "1e-400");
    e = poly_equilibria_input_check(msg, sizeof msg, p, o);
    TEST_CHECK(e == FOILX_PARAMS_TOO_LARGE && strstr(msg, "q1, q2 are too large"), "q2 = 1e-400: %d '%s'", e, msg);
    double dt = now() - t0;
    TEST_CHECK(dt < 1.0, "the refusals took %.3f s", dt);
    foilx_params_clear(p);
}

/* the system of (q1, q2) = s (n1, n2) against that of (n1, n2) */
static void check_system_scaling(const char *q1, const char *q2, const char *n1, const char *n2, const char *s2)
{
    foilx_params_t p, pn;
    fmpq_t c;
    fmpq_mpoly_t t;
    foilx_params_init(p); foilx_params_init(pn);
    fmpq_init(c);
    foilx_params_set_str(p, "a", "3/2"); foilx_params_set_str(pn, "a", "3/2");
    foilx_params_set_str(p, "q1", q1); foilx_params_set_str(p, "q2", q2);
    foilx_params_set_str(pn, "q1", n1); foilx_params_set_str(pn, "q2", n2);
    foilx_rational_parse(c, s2);
    for (int fast = 0; fast < 2; fast++)
    {
        poly_system_t S, N;
        (fast ? poly_system_init_params_fast : poly_system_init_params)(S, p);
        (fast ? poly_system_init_params_fast : poly_system_init_params)(N, pn);
        fmpq_mpoly_init(t, N->ctx);
        const fmpq_mpoly_struct *big[6] = { S->px, S->py, S->g, S->line, S->ux->num, S->uy->num };
        const fmpq_mpoly_struct *small[6] = { N->px, N->py, N->g, N->line, N->ux->num, N->uy->num };
        for (int i = 0; i < 6; i++)
        {
            fmpq_mpoly_scalar_mul_fmpq(t, small[i], c, N->ctx);
            TEST_CHECK(fmpq_mpoly_equal(t, big[i], N->ctx), "(%s, %s), numerator %d != s^2 (%s, %s)'s (fast %d)",
                       q1, q2, i, n1, n2, fast);
        }
        TEST_CHECK(fmpq_mpoly_equal(S->den, N->den, N->ctx) && fmpq_mpoly_equal(S->line_den, N->line_den, N->ctx)
                   && fmpq_mpoly_equal(S->ux->den, N->ux->den, N->ctx) && fmpq_mpoly_equal(S->uy->den, N->uy->den, N->ctx),
                   "(%s, %s): denominators differ (fast %d)", q1, q2, fast);
        fmpq_mpoly_clear(t, N->ctx);
        poly_system_clear(S);
        poly_system_clear(N);
    }
    fmpq_clear(c);
    foilx_params_clear(p); foilx_params_clear(pn);
}

static void check_equilibria_scaling(void)
{
    foilx_params_t p, pn;
    poly_equilibria_t r, rn;
    poly_equilibria_opts_t o;
    foilx_params_init(p); foilx_params_init(pn);
    poly_equilibria_init(r); poly_equilibria_init(rn);
    poly_equilibria_opts_init(o);
    const char *as[3] = { "2", "3.05", "5/4" };
    for (int k = 0; k < 3; k++)
    {
        foilx_params_set_str(p, "a", as[k]); foilx_params_set_str(pn, "a", as[k]);
        foilx_params_set_str(p, "q1", "1e50"); foilx_params_set_str(p, "q2", "5e50");
        foilx_params_set_str(pn, "q1", "1"); foilx_params_set_str(pn, "q2", "5");
        double t0 = now();
        poly_equilibria_solve(rn, pn, o);
        double t1 = now();
        poly_equilibria_solve(r, p, o);
        double t2 = now();
        TEST_CHECK(r->status == POLY_CERTIFIED && rn->status == POLY_CERTIFIED && r->n == rn->n,
                   "a = %s: status %d/%d, count %ld/%ld", as[k], r->status, rn->status, (long) r->n, (long) rn->n);
        for (slong i = 0; i < FLINT_MIN(r->n, rn->n); i++)
        {
            const poly_equilibrium_struct *e = r->eq + i, *f = rn->eq + i;
            TEST_CHECK(arb_equal(e->x, f->x) && arb_equal(e->y, f->y) && e->potential_type == f->potential_type
                       && e->phase_type == f->phase_type && e->on_axis == f->on_axis,
                       "a = %s: equilibrium %ld differs between (1e50, 5e50) and (1, 5)", as[k], (long) i);
            /* U scales by 10^100 */
            arb_t u;
            arb_init(u);
            arb_set_ui(u, 10);
            arb_pow_ui(u, u, 100, 256);
            arb_mul(u, u, f->U, 256);
            TEST_CHECK(arb_overlaps(u, e->U), "a = %s: U of equilibrium %ld is not 10^100 times", as[k], (long) i);
            arb_clear(u);
        }
        printf("a = %s: (1, 5) %.3f s, (1e50, 5e50) %.3f s\n", as[k], t1 - t0, t2 - t1);
    }
    poly_equilibria_clear(r); poly_equilibria_clear(rn);
    foilx_params_clear(p); foilx_params_clear(pn);
}

/* the solve itself refuses what the checks refuse: never a certificate */
static void check_solve_refuses(void)
{
    foilx_params_t p;
    poly_equilibria_opts_t o;
    poly_equilibria_t r;
    foilx_params_init(p);
    poly_equilibria_init(r);
    poly_equilibria_opts_init(o);
    foilx_params_set_str(p, "a", "0");
    TEST_CHECK(poly_equilibria_solve(r, p, o) == POLY_ERROR && r->n == 0 && !r->count_certified
               && strstr(r->reason, "a") != NULL, "a = 0: status %d, n %ld, reason '%s'", r->status, (long) r->n, r->reason);
    foilx_params_set_str(p, "a", "2");
    o->digits = -5;
    TEST_CHECK(poly_equilibria_solve(r, p, o) == POLY_ERROR, "digits = -5: status %d", r->status);
    poly_equilibria_opts_init(o);
    o->prec_max = -1;
    TEST_CHECK(poly_equilibria_solve(r, p, o) == POLY_ERROR, "prec_max = -1: status %d", r->status);
    poly_equilibria_opts_init(o);
    TEST_CHECK(poly_equilibria_solve(r, p, o) == POLY_CERTIFIED && r->n == 3, "(2.1) after refusals: status %d n %ld",
               r->status, (long) r->n);
    poly_equilibria_clear(r);
    foilx_params_clear(p);
}

int main(void)
{
    check_solve_refuses();
    check_opts();
    check_input();
    check_system_scaling("1e50", "5e50", "1", "5", "1e100");
    check_system_scaling("1/3", "1/7", "7", "3", "1/441");
    check_system_scaling("-2/3", "4/9", "-3", "2", "4/81");
    check_system_scaling("0", "7/2", "0", "1", "49/4");
    check_system_scaling("1", "-1", "1", "-1", "1");
    check_equilibria_scaling();
    return foilx_test_finish("t_poly_validate");
}
