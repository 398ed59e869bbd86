/* params: exact parsing of integers, decimals, fractions; rejection of
   malformed text and of unphysical values; foilx_params_check (plain-word
   reasons, error codes, the size limit FOILX_PARAM_MAX_DIGITS) and the
   normalisation (q1, q2) = s (n1, n2) (issue 9). */
#include <string.h>
#include "harness.h"
#include "params.h"

static void check_parse(const char *text, slong num, ulong den)
{
    fmpq_t q, r;
    fmpq_init(q); fmpq_init(r);
    fmpq_set_si(r, num, den);
    TEST_CHECK(foilx_rational_parse(q, text) && fmpq_equal(q, r), "parse '%s' != %ld/%lu", text, num, den);
    fmpq_clear(q); fmpq_clear(r);
}

static void check_reject(const char *text)
{
    fmpq_t q;
    fmpq_init(q);
    TEST_CHECK(!foilx_rational_parse(q, text), "'%s' should be rejected", text);
    fmpq_clear(q);
}

/* "1" followed by d - 1 zeros: d digits */
static void set_pow10(foilx_params_t p, const char *name, slong d, int as_den)
{
    char *t = flint_malloc(d + 4);
    slong k = 0;
    if (as_den) { t[k++] = '1'; t[k++] = '/'; }
    t[k++] = '1';
    for (slong i = 1; i < d; i++)
        t[k++] = '0';
    t[k] = '\0';
    TEST_CHECK(foilx_params_set_str(p, name, t), "parse 10^%ld", (long) (d - 1));
    flint_free(t);
}

static void check_normalise(const char *q1, const char *q2, slong n1, slong n2, const char *s)
{
    foilx_params_t p;
    fmpq_t a, b, c, e;
    foilx_params_init(p);
    fmpq_init(a); fmpq_init(b); fmpq_init(c); fmpq_init(e);
    foilx_params_set_str(p, "q1", q1);
    foilx_params_set_str(p, "q2", q2);
    foilx_params_normalise_q(a, b, c, p);
    foilx_rational_parse(e, s);
    TEST_CHECK(fmpq_cmp_si(a, n1) == 0 && fmpq_cmp_si(b, n2) == 0 && fmpq_equal(c, e),
               "normalise (%s, %s): expected %ld, %ld, s = %s", q1, q2, (long) n1, (long) n2, s);
    /* q = s n exactly */
    fmpq_mul(a, a, c);
    fmpq_mul(b, b, c);
    TEST_CHECK(fmpq_equal(a, p->q1) && fmpq_equal(b, p->q2), "normalise (%s, %s): s n != q", q1, q2);
    fmpq_clear(a); fmpq_clear(b); fmpq_clear(c); fmpq_clear(e);
    foilx_params_clear(p);
}

static void check_checks(void)
{
    foilx_params_t p;
    char msg[400];
    int e;
    foilx_params_init(p);
    TEST_CHECK(foilx_params_check(msg, sizeof msg, p) == FOILX_PARAMS_OK && msg[0] == '\0', "defaults: %s", msg);
    TEST_CHECK(foilx_params_check(NULL, 0, p) == FOILX_PARAMS_OK, "NULL msg");

    /* the domain, in plain words (no option syntax) */
    const char *bad[][3] = {
        { "a", "0", "a = 0:" }, { "a", "-3/2", "a = -3/2:" }, { "R", "0", "R = 0:" },
        { "R", "-1", "R = -1:" }, { "rho", "0", "rho = 0:" }, { "m", "-1/2", "m = -1/2:" },
    };
    for (int i = 0; i < 6; i++)
    {
        foilx_params_init(p);
        foilx_params_set_str(p, bad[i][0], bad[i][1]);
        e = foilx_params_check(msg, sizeof msg, p);
        TEST_CHECK(e == FOILX_PARAMS_OUT_OF_DOMAIN && strstr(msg, bad[i][2]) && !strstr(msg, "--"),
                   "%s = %s: code %d, '%s'", bad[i][0], bad[i][1], e, msg);
        TEST_CHECK(foilx_params_check(NULL, 0, p) == FOILX_PARAMS_OUT_OF_DOMAIN, "NULL msg, %s", bad[i][0]);
        foilx_params_clear(p);
    }
    foilx_params_init(p);
    foilx_params_set_str(p, "m", "0");
    TEST_CHECK(foilx_params_check(msg, sizeof msg, p) == FOILX_PARAMS_OK, "m = 0 allowed: %s", msg);
    foilx_params_set_str(p, "q1", "0");
    TEST_CHECK(foilx_params_check(msg, sizeof msg, p) == FOILX_PARAMS_OK, "q1 = 0 alone allowed: %s", msg);
    foilx_params_set_str(p, "q2", "0");
    e = foilx_params_check(msg, sizeof msg, p);
    TEST_CHECK(e == FOILX_PARAMS_NO_SOURCE && strstr(msg, "q1 = q2 = 0"), "no source: %d '%s'", e, msg);
    foilx_params_clear(p);

    /* the size limit: exactly FOILX_PARAM_MAX_DIGITS digits pass, one more is refused */
    const char *names[4] = { "a", "R", "rho", "m" };
    for (int i = 0; i < 4; i++)
        for (int den = 0; den < 2; den++)
        {
            foilx_params_init(p);
            set_pow10(p, names[i], FOILX_PARAM_MAX_DIGITS, den);
            e = foilx_params_check(msg, sizeof msg, p);
            TEST_CHECK(e == FOILX_PARAMS_OK, "%s with %d digits (den %d): %d '%s'", names[i], FOILX_PARAM_MAX_DIGITS,
                       den, e, msg);
            set_pow10(p, names[i], FOILX_PARAM_MAX_DIGITS + 1, den);
            e = foilx_params_check(msg, sizeof msg, p);
            char want[64];
            snprintf(want, sizeof want, "at most %d digits", FOILX_PARAM_MAX_DIGITS);
            TEST_CHECK(e == FOILX_PARAMS_TOO_LARGE && strstr(msg, "too large") && strstr(msg, want)
                       && !strncmp(msg, names[i], strlen(names[i])) && !strstr(msg, "not a rational"),
                       "%s with %d digits (den %d): %d '%s'", names[i], FOILX_PARAM_MAX_DIGITS + 1, den, e, msg);
            /* the command line's form keeps the option first */
            TEST_CHECK(!foilx_params_validate(p, msg, sizeof msg) && !strncmp(msg, "--", 2) && strstr(msg, "too large"),
                       "validate: '%s'", msg);
            foilx_params_clear(p);
        }
    /* q1, q2: their common factor does not count */
    foilx_params_init(p);
    set_pow10(p, "q1", 4 * FOILX_PARAM_MAX_DIGITS, 0);
    foilx_params_set_str(p, "q2", "5");
    set_pow10(p, "q2", 4 * FOILX_PARAM_MAX_DIGITS, 0);
    fmpq_mul_si(p->q2, p->q2, 5);
    TEST_CHECK(foilx_params_check(msg, sizeof msg, p) == FOILX_PARAMS_OK, "(10^k, 5 10^k) accepted: '%s'", msg);
    fmpq_add_si(p->q2, p->q2, 1);
    e = foilx_params_check(msg, sizeof msg, p);
    TEST_CHECK(e == FOILX_PARAMS_TOO_LARGE && strstr(msg, "q1, q2 are too large"), "(10^k, 5 10^k + 1): %d '%s'", e, msg);
    foilx_params_set_str(p, "q1", "1");
    set_pow10(p, "q2", FOILX_PARAM_MAX_DIGITS + 1, 1);
    e = foilx_params_check(msg, sizeof msg, p);
    TEST_CHECK(e == FOILX_PARAMS_TOO_LARGE && strstr(msg, "too large"), "(1, 10^-k): %d '%s'", e, msg);
    foilx_params_clear(p);

    /* 1e10000 is parsed (a number) and refused by the check, quickly */
    foilx_params_init(p);
    TEST_CHECK(foilx_params_set_str(p, "R", "1e10000"), "1e10000 parses");
    e = foilx_params_check(msg, sizeof msg, p);
    TEST_CHECK(e == FOILX_PARAMS_TOO_LARGE && strstr(msg, "R is too large") && strstr(msg, "10001 digits"), "R = 1e10000: '%s'", msg);
    foilx_params_clear(p);
}

static void check_digits(void)
{
    fmpz_t x;
    fmpz_init(x);
    TEST_CHECK(foilx_fmpz_digits(x) == 0, "digits(0)");
    for (slong d = 1; d < 60; d++)
    {
        fmpz_set_ui(x, 10);
        fmpz_pow_ui(x, x, d - 1);            /* 10^(d-1): d digits */
        TEST_CHECK(foilx_fmpz_digits(x) == d, "digits(10^%ld)", (long) (d - 1));
        fmpz_sub_ui(x, x, 1);                 /* d - 1 digits */
        TEST_CHECK(foilx_fmpz_digits(x) == d - 1, "digits(10^%ld - 1)", (long) (d - 1));
        fmpz_neg(x, x);
        TEST_CHECK(foilx_fmpz_digits(x) == d - 1, "digits(-(10^%ld - 1))", (long) (d - 1));
    }
    fmpz_clear(x);
}

int main(void)
{
    check_digits();
    check_checks();
    check_normalise("5", "1", 5, 1, "1");
    check_normalise("1e50", "5e50", 1, 5, "1e50");
    check_normalise("1/3", "1/7", 7, 3, "1/21");
    check_normalise("-2/3", "4/9", -3, 2, "2/9");
    check_normalise("0", "-5/2", 0, -1, "5/2");
    check_normalise("3", "0", 1, 0, "3");
    check_normalise("0", "0", 0, 0, "1");

    check_parse("2", 2, 1);
    check_parse("-1.5", -3, 2);
    check_parse("143/100", 143, 100);
    check_parse("1.43", 143, 100);
    check_parse("+.25", 1, 4);
    check_parse("2.5e-3", 1, 400);
    check_parse("1E2", 100, 1);
    check_parse("-6/4", -3, 2);
    check_parse("1.4242", 7121, 5000);
    check_reject("");
    check_reject("abc");
    check_reject("1/0");
    check_reject("1/");
    check_reject("/2");
    check_reject("1.2.3");
    check_reject("2x");
    check_reject("1e");
    check_reject("1/-2");
    check_reject("nan");
    check_reject(" 1");

    foilx_params_t p;
    char msg[256];
    foilx_params_init(p);
    TEST_CHECK(foilx_params_validate(p, msg, sizeof msg), "defaults valid");
    TEST_CHECK(fmpq_cmp_si(p->q1, 5) == 0 && fmpq_cmp_si(p->a, 2) == 0, "defaults are (2.1)");
    foilx_params_set_str(p, "a", "0");
    TEST_CHECK(!foilx_params_validate(p, msg, sizeof msg) && strstr(msg, "--a 0"), "a = 0 rejected: %s", msg);
    foilx_params_set_str(p, "a", "2");
    foilx_params_set_str(p, "R", "-1");
    TEST_CHECK(!foilx_params_validate(p, msg, sizeof msg) && strstr(msg, "--R -1"), "R < 0 rejected: %s", msg);
    foilx_params_set_str(p, "R", "1");
    foilx_params_set_str(p, "m", "-1/2");
    TEST_CHECK(!foilx_params_validate(p, msg, sizeof msg) && strstr(msg, "--m -1/2"), "m < 0 rejected");
    foilx_params_set_str(p, "m", "0");
    TEST_CHECK(foilx_params_validate(p, msg, sizeof msg), "m = 0 allowed");
    foilx_params_set_str(p, "rho", "0");
    TEST_CHECK(!foilx_params_validate(p, msg, sizeof msg), "rho = 0 rejected");
    foilx_params_set_str(p, "rho", "1");
    foilx_params_set_str(p, "q1", "0");
    foilx_params_set_str(p, "q2", "0.0");
    TEST_CHECK(!foilx_params_validate(p, msg, sizeof msg) && strstr(msg, "q1 = q2 = 0"), "q1 = q2 = 0 rejected");
    TEST_CHECK(!foilx_params_set_str(p, "q3", "1") && !foilx_params_set_str(p, "a", "x"), "bad names/values");
    foilx_params_clear(p);
    return foilx_test_finish("t_params");
}
