/* audit notation: parsing, errors, printing, symbolic derivative and exact
   evaluation into complex rational functions; a seeded comparison of the
   symbolic derivative of (1.4) with the certified model's gradient. */
#include <string.h>
#include "harness.h"
#include "audit_expr.h"
#include "audit_rf.h"
#include "audit_claims.h"
#include "audit_eval.h"
#include "model.h"

static int eq_str(const char *t1, const char *t2)
{
    audit_rf_t f, g;
    char err[256];
    audit_rf_init(f); audit_rf_init(g);
    int ok = audit_eval_str(f, t1, NULL, err, sizeof err) && audit_eval_str(g, t2, NULL, err, sizeof err);
    if (ok) { audit_rf_sub(f, f, g); ok = audit_rf_is_zero(f); }
    audit_rf_clear(f); audit_rf_clear(g);
    return ok;
}

int main(void)
{
    audit_arena_t A;
    char err[256];
    audit_arena_init(A);

    /* parse errors name the position */
    TEST_CHECK(audit_expr_parse(A, "a^4 2*R^2", err, sizeof err) == NULL && strstr(err, "position") != NULL, "%s", err);
    TEST_CHECK(audit_expr_parse(A, "sqrt(a^4 2*R^2*a^2)", err, sizeof err) == NULL, "garbled text parsed");
    TEST_CHECK(audit_expr_parse(A, "(x + 1", err, sizeof err) == NULL, "unbalanced parenthesis parsed");
    TEST_CHECK(audit_expr_parse(A, "x^y", err, sizeof err) == NULL, "non-integer exponent parsed");

    /* printing round trip */
    audit_expr e = audit_expr_parse(A, "-rho*q1^2/(4*pi)*log(1 - R^2/((x + a)^2 + y^2)) + x^(-2)", err, sizeof err);
    TEST_CHECK(e != NULL, "%s", err);
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    audit_expr_print(fp, e);
    fclose(fp);
    audit_expr e2 = audit_expr_parse(A, buf, err, sizeof err);
    TEST_CHECK(e2 != NULL, "printed form '%s' does not parse: %s", buf, err);
    free(buf);

    /* exact arithmetic: complex numbers, conjugates, |E|^2, sqrt(E)^2 */
    TEST_CHECK(eq_str("(1 + i)*(1 - i)", "2"), "(1+i)(1-i)");
    TEST_CHECK(eq_str("1/(x + i*y)", "(x - i*y)/(x^2 + y^2)"), "1/z");
    TEST_CHECK(eq_str("|a - zc|^2", "(a - x)^2 + y^2"), "|a - zc|^2");
    TEST_CHECK(eq_str("sqrt(x^2 + 1)^4", "(x^2 + 1)^2"), "sqrt^4");
    TEST_CHECK(!eq_str("conj(zc)", "zc"), "conj(zc) == zc");
    TEST_CHECK(eq_str("diff(x^3*y, x)", "3*x^2*y"), "diff polynomial");
    TEST_CHECK(eq_str("diff(log(x^2 + y^2), x)", "2*x/(x^2 + y^2)"), "diff log");
    TEST_CHECK(!eq_str("diff(log(x^2 + y^2), x)", "2*y/(x^2 + y^2)"), "diff log, wrong variable accepted");
    TEST_CHECK(eq_str("at(x^2 + y, x, a + 1)", "a^2 + 2*a + 1 + y"), "at");
    TEST_CHECK(eq_str("ddt(x^2)", "2*x*vx"), "ddt");
    audit_rf_t f;
    audit_rf_init(f);
    TEST_CHECK(!audit_eval_str(f, "log(x)", NULL, err, sizeof err), "log(x) evaluated as rational");
    TEST_CHECK(!audit_eval_str(f, "1/(x - x)", NULL, err, sizeof err), "1/0 evaluated");

    /* seeded: the symbolic gradient of (1.4) against the certified model at random exact points */
    flint_rand_t st;
    flint_randinit(st);
    audit_rf_t ux, uy, c;
    audit_rf_init(ux); audit_rf_init(uy); audit_rf_init(c);
    TEST_CHECK(audit_eval_str(ux, "diff(U, x)", NULL, err, sizeof err), "%s", err);
    TEST_CHECK(audit_eval_str(uy, "diff(U, y)", NULL, err, sizeof err), "%s", err);
    for (long it = 0; it < TEST_ITERS(20); it++)
    {
        foilx_params_t p;
        foilx_params_init(p);
        fmpq_set_si(p->a, 1 + (slong) n_randint(st, 8), 2);
        fmpq_set_si(p->q1, (slong) n_randint(st, 9) - 4, 1);
        fmpq_set_si(p->q2, (slong) n_randint(st, 9) - 4, 1);
        if (fmpq_is_zero(p->q1)) fmpq_one(p->q1);
        fmpq_t x, y;
        fmpq_init(x); fmpq_init(y);
        fmpq_set_si(x, (slong) n_randint(st, 81) - 40, 4);
        fmpq_set_si(y, 1 + (slong) n_randint(st, 40), 4);
        const char *names[] = { "a", "q1", "q2", "R", "rho", "x", "y" };
        const fmpq *vals[] = { p->a, p->q1, p->q2, p->R, p->rho, x, y };
        audit_rf_t gx, gy;
        audit_rf_init(gx); audit_rf_init(gy);
        audit_rf_set(gx, ux); audit_rf_set(gy, uy);
        for (int k = 0; k < 7; k++)
        {
            fmpq_mpoly_set_fmpq(c->num, vals[k], audit_rf_ctx());
            fmpq_mpoly_one(c->den, audit_rf_ctx());
            audit_rf_subs(gx, gx, audit_rf_var(names[k]), c);
            audit_rf_subs(gy, gy, audit_rf_var(names[k]), c);
        }
        /* what is left: r/pi; compare r with pi * model gradient */
        model_arb_t M;
        model_arb_init(M, p, 128);
        arb_t bx, by, pi, t;
        arb_struct g[2];
        arb_init(bx); arb_init(by); arb_init(pi); arb_init(t); arb_init(g); arb_init(g + 1);
        arb_set_fmpq(bx, x, 128); arb_set_fmpq(by, y, 128);
        if (model_arb_box_in_domain(M, bx, by, 128))
        {
            model_arb_eval(NULL, g, NULL, M, bx, by, 128);
            arb_const_pi(pi, 128);
            for (int k = 0; k < 2; k++)
            {
                audit_rf_struct *h = k ? gy : gx;
                fmpq_mpoly_t pim;
                fmpq_mpoly_init(pim, audit_rf_ctx());
                fmpq_mpoly_gen(pim, audit_rf_var("pi"), audit_rf_ctx());
                fmpq_t num;
                fmpq_init(num);
                int shape = fmpq_mpoly_is_fmpq(h->num, audit_rf_ctx())
                            && (fmpq_mpoly_equal(h->den, pim, audit_rf_ctx()) || fmpq_mpoly_is_zero(h->num, audit_rf_ctx()));
                TEST_CHECK(shape, "gradient not of the form r/pi at it %ld", it);
                if (shape)
                {
                    fmpq_mpoly_get_fmpq(num, h->num, audit_rf_ctx());
                    arb_set_fmpq(t, num, 128);
                    if (!fmpq_mpoly_is_zero(h->num, audit_rf_ctx())) arb_div(t, t, pi, 128);
                    arb_sub(t, t, g + k, 128);
                    TEST_CHECK(arb_contains_zero(t), "component %d differs at it %ld", k, it);
                }
                fmpq_clear(num);
                fmpq_mpoly_clear(pim, audit_rf_ctx());
            }
        }
        arb_clear(bx); arb_clear(by); arb_clear(pi); arb_clear(t); arb_clear(g); arb_clear(g + 1);
        model_arb_clear(M);
        audit_rf_clear(gx); audit_rf_clear(gy);
        fmpq_clear(x); fmpq_clear(y);
        foilx_params_clear(p);
    }
    audit_rf_clear(ux); audit_rf_clear(uy); audit_rf_clear(c); audit_rf_clear(f);
    flint_randclear(st);
    audit_arena_clear(A);
    audit_rf_ctx_clear();
    return foilx_test_finish("t_audit_expr");
}
