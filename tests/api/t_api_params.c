/* The public parameters (foilx_params.h): setters from fmpq, integers and
   text agree; the text form is made from the value (no stale or cut text);
   each kind of error has its own status; foilx_strerror speaks plain words. */
#include <string.h>
#include <foilx/foilx.h>
#include <flint/fmpz.h>
#include "harness.h"

static const char *names[6] = { "a", "q1", "q2", "R", "rho", "m" };

static int get_is(const foilx_params *p, const char *name, const char *want)
{
    char *s = foilx_params_get_string(p, name);
    int ok = s != NULL && !strcmp(s, want);
    if (!ok)
        fprintf(stderr, "  %s = %s, expected %s\n", name, s ? s : "(null)", want);
    free(s);
    return ok;
}

int main(void)
{
    foilx_params *p = foilx_params_new(), *q = foilx_params_new();
    fmpq_t v, w;
    char msg[400];
    flint_rand_t st;
    fmpq_init(v); fmpq_init(w);
    flint_randinit(st);

    /* the defaults are the set (2.1) */
    TEST_CHECK(get_is(p, "a", "2") && get_is(p, "q1", "5") && get_is(p, "q2", "1") && get_is(p, "R", "1")
               && get_is(p, "rho", "1") && get_is(p, "m", "1"), "defaults");
    TEST_CHECK(foilx_params_verify(msg, sizeof msg, p) == FOILX_OK && msg[0] == '\0', "(2.1) valid: %s", msg);

    /* integers: lowest terms, positive denominator */
    TEST_CHECK(foilx_params_set_si(p, "a", 143, 100) == FOILX_OK && get_is(p, "a", "143/100"), "143/100");
    TEST_CHECK(foilx_params_set_si(p, "q2", -3, -6) == FOILX_OK && get_is(p, "q2", "1/2"), "-3/-6");
    TEST_CHECK(foilx_params_set_si(p, "q1", 6, -4) == FOILX_OK && get_is(p, "q1", "-3/2"), "6/-4");
    TEST_CHECK(foilx_params_set_si(p, "q1", 1, 0) == FOILX_EBADVALUE && get_is(p, "q1", "-3/2"),
               "zero denominator refused, value kept");
    /* text read exactly and equal to the integer form */
    TEST_CHECK(foilx_params_set_string(q, "a", "1.43") == FOILX_OK, "1.43");
    foilx_params_get_fmpq(v, p, "a");
    foilx_params_get_fmpq(w, q, "a");
    TEST_CHECK(fmpq_equal(v, w), "1.43 == 143/100");
    TEST_CHECK(foilx_params_set_string(q, "a", "2.5e-3") == FOILX_OK && get_is(q, "a", "1/400"), "2.5e-3");
    TEST_CHECK(foilx_params_set_string(q, "a", "1.4.3") == FOILX_EBADVALUE && get_is(q, "a", "1/400"),
               "malformed text refused, value kept");
    TEST_CHECK(foilx_params_set_string(q, "a", "") == FOILX_EBADVALUE, "empty text");
    TEST_CHECK(foilx_params_set_string(q, "a", NULL) == FOILX_EBADVALUE, "NULL text");
    /* names: exact, and told apart from bad values */
    TEST_CHECK(foilx_params_set_string(q, "A", "2") == FOILX_EBADNAME, "name A");
    TEST_CHECK(foilx_params_set_si(q, "q3", 1, 1) == FOILX_EBADNAME, "name q3");
    TEST_CHECK(foilx_params_set_fmpq(q, NULL, v) == FOILX_EBADNAME, "name NULL");
    TEST_CHECK(foilx_params_get_fmpq(v, q, "rho ") == FOILX_EBADNAME, "name 'rho '");
    TEST_CHECK(foilx_params_get_string(q, "mass") == NULL, "get_string of an unknown name");

    /* no cut: a 150-digit numerator comes back whole, also from fmpq */
    {
        char big[200];
        for (int k = 0; k < 150; k++)
            big[k] = (char) ('1' + k % 9);
        strcpy(big + 150, "/7");
        TEST_CHECK(foilx_params_set_string(q, "R", big) == FOILX_OK && get_is(q, "R", big), "150 digits");
        foilx_params_get_fmpq(v, q, "R");
        TEST_CHECK(foilx_params_set_fmpq(p, "rho", v) == FOILX_OK && get_is(p, "rho", big), "150 digits via fmpq");
        TEST_CHECK(foilx_params_verify(NULL, 0, q) == FOILX_OK, "150 digits are within the limit");
    }
    /* random rationals through fmpq and integers, fixed seed */
    for (long it = 0; it < TEST_ITERS(200); it++)
    {
        const char *n = names[it % 6];
        long num = (long) n_randint(st, 2000001) - 1000000, den = 1 + (long) n_randint(st, 1000000);
        fmpq_randtest(v, st, 100);
        TEST_CHECK(foilx_params_set_fmpq(p, n, v) == FOILX_OK, "set_fmpq");
        foilx_params_get_fmpq(w, p, n);
        TEST_CHECK(fmpq_equal(v, w), "fmpq round trip, iteration %ld", it);
        char *s = foilx_params_get_string(p, n);
        TEST_CHECK(s != NULL && foilx_params_set_string(q, n, s) == FOILX_OK, "text round trip %s", s);
        foilx_params_get_fmpq(w, q, n);
        TEST_CHECK(fmpq_equal(v, w), "text round trip value %s", s);
        free(s);
        foilx_params_set_si(p, n, num, den);
        fmpq_set_si(v, num, (ulong) den);
        foilx_params_get_fmpq(w, p, n);
        TEST_CHECK(fmpq_equal(v, w), "set_si %ld/%ld", num, den);
    }

    /* the checks: domain and size, each with a reason naming the value */
    {
        foilx_params *r = foilx_params_new();
        foilx_params_set_si(r, "a", 0, 1);
        TEST_CHECK(foilx_params_verify(msg, sizeof msg, r) == FOILX_EDOMAIN && !strncmp(msg, "a = 0", 5), "a = 0: %s",
                   msg);
        foilx_params_set_si(r, "a", 2, 1);
        foilx_params_set_si(r, "q1", 0, 1);
        foilx_params_set_si(r, "q2", 0, 1);
        TEST_CHECK(foilx_params_verify(msg, sizeof msg, r) == FOILX_EDOMAIN && strstr(msg, "q1") != NULL,
                   "q1 = q2 = 0: %s", msg);
        foilx_params_set_si(r, "q1", 5, 1);
        foilx_params_set_si(r, "m", -1, 1);
        TEST_CHECK(foilx_params_verify(msg, sizeof msg, r) == FOILX_EDOMAIN && msg[0] == 'm', "m < 0: %s", msg);
        foilx_params_set_si(r, "m", 1, 1);
        char big[260];
        memset(big, '7', 250);
        big[250] = '\0';
        foilx_params_set_string(r, "R", big);
        TEST_CHECK(foilx_params_verify(msg, sizeof msg, r) == FOILX_ELIMIT && msg[0] == 'R', "R too large: %s", msg);
        /* a short buffer is cut, never overrun */
        char tiny[8];
        memset(tiny, 'x', sizeof tiny);
        foilx_params_verify(tiny, 5, r);
        TEST_CHECK(tiny[4] == '\0' && tiny[5] == 'x', "short message buffer");
        foilx_params_copy(r, p);
        fmpq_t x, y;
        fmpq_init(x); fmpq_init(y);
        for (int k = 0; k < 6; k++)
        {
            foilx_params_get_fmpq(x, r, names[k]);
            foilx_params_get_fmpq(y, p, names[k]);
            TEST_CHECK(fmpq_equal(x, y), "copy of %s", names[k]);
        }
        fmpq_clear(x); fmpq_clear(y);
        foilx_params_free(r);
    }
    foilx_params_free(NULL);

    /* strerror: distinct plain-word lines, no command-line syntax */
    for (int a = FOILX_OK; a <= FOILX_ECANCELED; a++)
    {
        const char *s = foilx_strerror((foilx_status) a);
        TEST_CHECK(s != NULL && s[0] != '\0' && strstr(s, "--") == NULL && strchr(s, '\n') == NULL, "strerror %d", a);
        for (int b = FOILX_OK; b < a; b++)
            TEST_CHECK(strcmp(s, foilx_strerror((foilx_status) b)), "strerror %d == %d", a, b);
    }
    TEST_CHECK(!strcmp(foilx_version(), FOILX_VERSION_STRING), "version %s vs header %s", foilx_version(),
               FOILX_VERSION_STRING);

    foilx_params_free(p);
    foilx_params_free(q);
    fmpq_clear(v); fmpq_clear(w);
    flint_randclear(st);
    return foilx_test_finish("t_api_params");
}
