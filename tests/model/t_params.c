/* params: exact parsing of integers, decimals, fractions; rejection of
   malformed text and of unphysical values. */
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

int main(void)
{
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
