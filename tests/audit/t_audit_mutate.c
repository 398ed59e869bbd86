/* The generic checkers catch altered formulas: for every table item of kind
   identity, equation, roots and limit, seeded mutations of the printed
   formula (a changed sign, exponent or index) that change its value must be
   reported as disagreeing, and the unaltered formula (or its reading) must
   agree. A mutation that leaves the value unchanged (e.g. swapping q1 and
   q2 in a symmetric term) is recognised by comparing the two printed
   versions exactly and skipped. */
#include <string.h>
#include "harness.h"
#include "audit.h"
#include "audit_claims.h"
#include "audit_eval.h"

/* Applies mutation kind k at the n-th candidate position; returns 0 if there is none. */
static int mutate(char *out, size_t len, const char *in, int kind, ulong pick)
{
    size_t cand[256], nc = 0, L = strlen(in);
    for (size_t i = 0; i < L && nc < 256; i++)
    {
        if (kind == 0 && (in[i] == '+' || in[i] == '-') && i > 0 && in[i - 1] == ' ' && !(in[i] == '+' && in[i + 1] == '-')
            && !(in[i] == '-' && i > 0 && in[i - 1] == '+'))
            cand[nc++] = i;                                   /* binary sign */
        if (kind == 1 && in[i] == '^' && in[i + 1] >= '2' && in[i + 1] <= '8')
            cand[nc++] = i + 1;                               /* exponent */
        if (kind == 2 && in[i] == 'q' && (in[i + 1] == '1' || in[i + 1] == '2'))
            cand[nc++] = i + 1;                               /* index */
    }
    if (nc == 0 || L + 1 > len) return 0;
    size_t at = cand[pick % nc];
    memcpy(out, in, L + 1);
    if (kind == 0) out[at] = in[at] == '+' ? '-' : '+';
    if (kind == 1) out[at] = (char) (in[at] + 1);
    if (kind == 2) out[at] = in[at] == '1' ? '2' : '1';
    return 1;
}

/* 1 if the two versions have the same value (so the mutation is benign),
   0 if they differ, -1 if the altered one cannot be evaluated exactly. */
static int same_value(const audit_item *it, const char *p1, const char *p2)
{
    audit_rf_struct f[8], g[8];
    audit_arena_t A;
    audit_env_t env;
    char err[256];
    int same = -1;
    for (int k = 0; k < 8; k++) { audit_rf_init(f + k); audit_rf_init(g + k); }
    audit_arena_init(A);
    if (it->kind == AUDIT_ROOTS)
    {
        if (audit_env_build(A, env, it, NULL, err, sizeof err)
            && audit_roots_product(f, A, env, p1, audit_rf_var(it->vars), err, sizeof err) == 1
            && audit_roots_product(g, A, env, p2, audit_rf_var(it->vars), err, sizeof err) == 1)
        {
            audit_rf_div(f, f, g);
            same = !audit_rf_has_var(f, audit_rf_var(it->vars));
        }
    }
    else if (audit_env_build(A, env, it, NULL, err, sizeof err))
    {
        int n1 = audit_eval_list(f, A, env, p1, err, sizeof err), n2 = audit_eval_list(g, A, env, p2, err, sizeof err);
        if (n1 > 0 && n1 == n2)
        {
            same = 1;
            for (int k = 0; k < n1; k++)
            {
                if (it->kind == AUDIT_EQUATION)
                {
                    /* equations: the same up to a factor free of the state variables */
                    if (audit_rf_is_zero(g + k)) { same = 0; continue; }
                    audit_rf_div(f + k, f + k, g + k);
                    if (audit_rf_has_var(f + k, audit_rf_var("x")) || audit_rf_has_var(f + k, audit_rf_var("y"))
                        || audit_rf_has_var(f + k, audit_rf_var("l")) || audit_rf_has_var(f + k, audit_rf_var("s")))
                        same = 0;
                }
                else
                {
                    audit_rf_sub(f + k, f + k, g + k);
                    if (!audit_rf_is_zero(f + k)) same = 0;
                }
            }
        }
    }
    audit_arena_clear(A);
    for (int k = 0; k < 8; k++) { audit_rf_clear(f + k); audit_rf_clear(g + k); }
    return same;
}

int main(void)
{
    flint_rand_t st;
    flint_randinit(st);
    flint_randseed(st, 5, 55);
    long caught[4] = { 0 }, tried[4] = { 0 };
    for (long i = 0; i < audit_items_count(); i++)
    {
        const audit_item *it = audit_items + i;
        if (it->kind != AUDIT_IDENTITY && it->kind != AUDIT_EQUATION && it->kind != AUDIT_ROOTS && it->kind != AUDIT_LIMIT)
            continue;
        /* the base: the reading if there is one, else the printed text; skip items that disagree as printed */
        audit_item base = *it;
        if (it->reading) { base.printed = it->reading; base.reading = NULL; }
        if (it->intended) { base.printed = it->intended; base.intended = NULL; }
        audit_result r;
        memset(&r, 0, sizeof r);
        audit_check_item(&r, &base);
        TEST_CHECK(r.verdict == AUDIT_AGREES, "item %s (corrected base) does not agree: %s", it->id, r.detail);
        audit_result_clear(&r);
        if (!strcmp(base.printed, "0") || !strcmp(base.printed, "0; 0"))
            continue;   /* nothing to alter */
        for (long m = 0; m < TEST_ITERS(2); m++)
            for (int kind = 0; kind < 3; kind++)
            {
                char buf[2048];
                if (!mutate(buf, sizeof buf, base.printed, kind, n_randlimb(st)))
                    continue;
                int sv = same_value(&base, base.printed, buf);
                if (sv == 1)
                    continue;
                audit_item alt = base;
                alt.printed = buf;
                memset(&r, 0, sizeof r);
                audit_check_item(&r, &alt);
                tried[alt.kind == AUDIT_IDENTITY ? 0 : alt.kind == AUDIT_EQUATION ? 1 : alt.kind == AUDIT_ROOTS ? 2 : 3]++;
                /* an alteration the exact evaluator cannot handle (an odd power of a square root, ...)
                   must never be accepted; an exactly evaluable one must be reported as disagreeing */
                int ok = sv == 0 ? r.verdict == AUDIT_DISAGREES : r.verdict != AUDIT_AGREES;
                caught[alt.kind == AUDIT_IDENTITY ? 0 : alt.kind == AUDIT_EQUATION ? 1 : alt.kind == AUDIT_ROOTS ? 2 : 3] += ok;
                TEST_CHECK(ok, "item %s: altered formula (mutation %d) not caught: '%s' -> %s",
                           it->id, kind, buf, audit_verdict_name(r.verdict));
                audit_result_clear(&r);
            }
    }
    printf("mutations caught: identity %ld/%ld, equation %ld/%ld, roots %ld/%ld, limit %ld/%ld\n",
           caught[0], tried[0], caught[1], tried[1], caught[2], tried[2], caught[3], tried[3]);
    for (int k = 0; k < 4; k++)
        TEST_CHECK(tried[k] > 0, "no mutation of kind %d was tried", k);
    flint_randclear(st);
    audit_rf_ctx_clear();
    return foilx_test_finish("t_audit_mutate");
}
