/* The primitives behind the audit's claims: sign patterns (seeded random
   polynomials), certified sign profiles in one variable, annihilating
   polynomials of printed roots, and the exact identities of the proofs,
   each shown to reject a deliberately altered input; and the claims on the
   paper's own statements give the expected verdicts. */
#include <string.h>
#include "harness.h"
#include "audit.h"
#include "audit_claims.h"
#include "audit_eval.h"

#define CTX audit_rf_ctx()

static int ident(const char *a, const char *b, const char *defs)
{
    audit_rf_t f, g;
    char err[256];
    audit_rf_init(f); audit_rf_init(g);
    int ok = audit_eval_str(f, a, defs, err, sizeof err) && audit_eval_str(g, b, defs, err, sizeof err);
    if (ok) { audit_rf_sub(f, f, g); ok = audit_rf_is_zero(f); }
    audit_rf_clear(f); audit_rf_clear(g);
    return ok;
}

int main(void)
{
    char err[256], buf[1024];
    flint_rand_t st;
    flint_randinit(st);
    flint_randseed(st, 31, 41);

    /* sign patterns: random polynomials in R, rho, k (k even powers or not) */
    for (long it = 0; it < TEST_ITERS(200); it++)
    {
        fmpq_mpoly_t p, t;
        fmpq_mpoly_init(p, CTX); fmpq_mpoly_init(t, CTX);
        int n = 1 + (int) n_randint(st, 5), all_pos = 1, all_neg = 1, odd_k = 0;
        for (int j = 0; j < n; j++)
        {
            ulong e[AUDIT_NVARS] = { 0 };
            e[audit_rf_var("R")] = n_randint(st, 4);
            e[audit_rf_var("rho")] = n_randint(st, 3);
            e[audit_rf_var("k")] = n_randint(st, 4);
            e[audit_rf_var("x")] = (ulong) j;   /* distinct monomials */
            slong c = (slong) n_randint(st, 7) - 3;
            if (c == 0) c = 1;
            fmpq_t q;
            fmpq_init(q);
            fmpq_set_si(q, c, 1);
            fmpq_mpoly_zero(t, CTX);
            fmpq_mpoly_push_term_fmpq_ui(t, q, e, CTX);
            fmpq_mpoly_add(p, p, t, CTX);
            fmpq_clear(q);
            all_pos &= c > 0; all_neg &= c < 0; odd_k |= (int) (e[audit_rf_var("k")] % 2);
        }
        int expect = odd_k ? 0 : all_pos ? 1 : all_neg ? -1 : 0;
        int got = audit_sign_pattern(p, "k M");
        TEST_CHECK(got == expect, "sign pattern %d, expected %d (it %ld)", got, expect, it);
        fmpq_mpoly_clear(p, CTX); fmpq_mpoly_clear(t, CTX);
    }

    /* sign profile: (a - 2)(a - 3)/(a + 1) on (1, inf) changes sign twice; a^2 + 1 never */
    audit_rf_t f;
    audit_rf_init(f);
    TEST_CHECK(audit_eval_str(f, "(a - 2)*(a - 3)/(a + 1)", NULL, err, sizeof err), "%s", err);
    buf[0] = 0;
    int m = audit_sign_profile(buf, sizeof buf, f, audit_rf_var("a"), 1, "R");
    TEST_CHECK(m == 3 && strstr(buf, "> 0 on (R, 2") && strstr(buf, "< 0 on (2") && strstr(buf, "> 0 on (3"), "profile: %s", buf);
    TEST_CHECK(audit_eval_str(f, "a^2 + 1", NULL, err, sizeof err), "%s", err);
    buf[0] = 0;
    TEST_CHECK(audit_sign_profile(buf, sizeof buf, f, audit_rf_var("a"), 1, "R") == 2, "profile: %s", buf);
    /* a root just above 1 is not lost */
    TEST_CHECK(audit_eval_str(f, "1000*a - 1001", NULL, err, sizeof err), "%s", err);
    buf[0] = 0;
    TEST_CHECK(audit_sign_profile(buf, sizeof buf, f, audit_rf_var("a"), 1, "R") == 3, "profile: %s", buf);
    audit_rf_clear(f);

    /* annihilating polynomials: the reading's end point agrees, the printed (garbled) one does not */
    audit_arena_t A;
    audit_env_t env;
    audit_rf_t p1, p2, c, q;
    audit_rf_init(p1); audit_rf_init(p2); audit_rf_init(c); audit_rf_init(q);
    audit_arena_init(A);
    TEST_CHECK(audit_env_build(A, env, NULL, NULL, err, sizeof err), "%s", err);
    TEST_CHECK(audit_eval_str(c, "a^4 - 2*a^2*R^2 - R^4", NULL, err, sizeof err), "%s", err);
    TEST_CHECK(audit_roots_product(p1, A, env, "+-R*sqrt(1 +- sqrt(2))", audit_rf_var("a"), err, sizeof err) == 1, "%s", err);
    TEST_CHECK(audit_rf_div(q, c, p1) && !audit_rf_has_var(q, audit_rf_var("a")), "reading's end point rejected");
    TEST_CHECK(audit_roots_product(p2, A, env, "+-sqrt(1 +- sqrt(2)*R)", audit_rf_var("a"), err, sizeof err) == 1, "%s", err);
    TEST_CHECK(audit_rf_div(q, c, p2) && audit_rf_has_var(q, audit_rf_var("a")), "printed end point accepted");
    /* an incomplete list (one branch only) is flagged as not closed under conjugation */
    TEST_CHECK(audit_roots_product(p1, A, env, "+-sqrt(R^2 + sqrt(a^4 - 2*R^2*a^2))", audit_rf_var("y"), err, sizeof err) == 2,
               "an incomplete root list was not flagged");
    audit_arena_clear(A);
    audit_rf_clear(p1); audit_rf_clear(p2); audit_rf_clear(c); audit_rf_clear(q);

    /* the identities of the negativity and superharmonicity proofs, and altered versions */
    const char *defs = "al1 = R/(-a - zc); al2 = R/(a - zc)";
    TEST_CHECK(ident("1 + (R^4 - 2*R^2*(x^2 + y^2 - a^2))/(((x + a)^2 + y^2)*((x - a)^2 + y^2))",
                     "(1 - al1*conj(al2))*(1 - al2*conj(al1))", defs), "cross-term identity");
    TEST_CHECK(!ident("1 + (R^4 + 2*R^2*(x^2 + y^2 - a^2))/(((x + a)^2 + y^2)*((x - a)^2 + y^2))",
                      "(1 - al1*conj(al2))*(1 - al2*conj(al1))", defs), "altered cross-term accepted");

    /* identities with logarithms (the scaling of Remark 2.1): correct and altered */
    {
        static const char *derived[3] = {
            "at(at(at(at(rho*q2^2*at(at(at(at(at(at(at(U, x, l), y, s), a, c), q1, t), q2, 1), R, 1), rho, 1), l, x/R), s, y/R), c, a/R), t, q1/q2)",
            "at(at(at(at(rho*q2*at(at(at(at(at(at(at(U, x, l), y, s), a, c), q1, t), q2, 1), R, 1), rho, 1), l, x/R), s, y/R), c, a/R), t, q1/q2)",
            "at(at(at(at(rho*q2^2*at(at(at(at(at(at(at(U, x, l), y, s), a, c), q1, t), q2, 1), R, 1), rho, 1), l, x/R), s, y/R), c, a), t, q1/q2)",
        };
        for (int k = 0; k < 3; k++)
        {
            audit_item it;
            memset(&it, 0, sizeof it);
            it.id = "scaling";
            it.kind = AUDIT_IDENTITY;
            it.printed = "U";
            it.derived = derived[k];
            audit_result r;
            memset(&r, 0, sizeof r);
            audit_check_item(&r, &it);
            TEST_CHECK(k == 0 ? r.verdict == AUDIT_AGREES : r.verdict != AUDIT_AGREES,
                       "scaling identity %d: %s (%s)", k, audit_verdict_name(r.verdict), r.detail);
            audit_result_clear(&r);
        }
    }

    /* the claims on the paper's statements */
    static const struct { const char *id; audit_verdict v; } expect[] = {
        { "2-negative", AUDIT_AGREES }, { "2-infinity", AUDIT_AGREES }, { "2-unstable", AUDIT_AGREES },
        { "2-degrees", AUDIT_AGREES }, { "2-explicit", AUDIT_DISAGREES }, { "2.4-domain", AUDIT_AGREES }, { "2.1-x-physical", AUDIT_AGREES },
        { "2.6-type", AUDIT_AGREES }, { "2.1-y-plus", AUDIT_AGREES }, { "2.1-y-minus", AUDIT_AGREES_LOSS },
        { "2.7-origin", AUDIT_AGREES }, { "3.4-k0", AUDIT_AGREES }, { "3.4-one-real", AUDIT_AGREES },
        { "3.5-positive", AUDIT_AGREES }, { "3-unstable", AUDIT_AGREES }, { "2.2", AUDIT_AGREES },
        { "2.1-counts", AUDIT_AGREES }, { "2-remark-2.1", AUDIT_AGREES }, { "1.4", AUDIT_AGREES },
    };
    for (size_t k = 0; k < sizeof expect / sizeof expect[0]; k++)
        for (long i = 0; i < audit_items_count(); i++)
            if (!strcmp(audit_items[i].id, expect[k].id))
            {
                audit_result r;
                memset(&r, 0, sizeof r);
                audit_check_item(&r, audit_items + i);
                TEST_CHECK(r.verdict == expect[k].v, "claim %s: %s (%s)", expect[k].id, audit_verdict_name(r.verdict), r.detail);
                audit_result_clear(&r);
            }
    flint_randclear(st);
    audit_rf_ctx_clear();
    return foilx_test_finish("t_audit_claims");
}
