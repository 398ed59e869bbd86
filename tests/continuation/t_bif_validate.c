/* Validation of the inputs of the bifurcation entry points and the
   normalisation of (q1, q2) there (issue 9, items 2 and 3):
   - bif_params_check / bif_table_compute refuse (BIF_ERROR, a reason in
     plain words, at once) a ratio q2/q1 or an R beyond BIF_MAX_DIGITS digits
     (q2 = 1e-400 used to run for more than 5 minutes), R <= 0, q1 = q2 = 0,
     an empty or negative range of a, a precision out of range;
   - bif_count_at refuses a0 <= 0; bif_system_init leaves ok = 0;
   - the system of (10^50, 5 10^50) is that of (1, 5). */
#include <string.h>
#include <time.h>
#include <flint/fmpq_mpoly.h>
#include "harness.h"
#include "params.h"
#include "cont_bif.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static void refused(const char *name, const char *value, const char *lo, const char *hi, slong prec,
                    const char *want)
{
    foilx_params_t p;
    bif_opts_t o;
    bif_table_t T;
    char msg[400];
    foilx_params_init(p);
    bif_opts_init(o);
    bif_table_init(T);
    foilx_params_set_str(p, "q1", "1");
    if (name != NULL && !strcmp(name, "q1q2"))
    {
        foilx_params_set_str(p, "q1", "0");
        foilx_params_set_str(p, "q2", "0");
    }
    else if (name != NULL)
        TEST_CHECK(foilx_params_set_str(p, name, value), "parse %s", value);
    foilx_rational_parse(o->lo, lo);
    o->hi_inf = !strcmp(hi, "inf");
    if (!o->hi_inf)
        foilx_rational_parse(o->hi, hi);
    o->prec = prec;
    int e = bif_params_check(msg, sizeof msg, p, o);
    TEST_CHECK(e != FOILX_PARAMS_OK && strstr(msg, want), "%s = %s, range %s:%s, prec %ld: code %d '%s'",
               name ? name : "-", value ? value : "-", lo, hi, (long) prec, e, msg);
    double t0 = now();
    int st = bif_table_compute(T, p, o);
    double dt = now() - t0;
    TEST_CHECK(st == BIF_ERROR && T->status == BIF_ERROR && strstr(T->reason, want) && dt < 1.0,
               "bif_table_compute: status %d in %.2f s, '%s'", st, dt, T->reason);
    bif_table_clear(T);
    bif_opts_clear(o);
    foilx_params_clear(p);
}

static void accepted(const char *q2, const char *R)
{
    foilx_params_t p;
    bif_opts_t o;
    char msg[400];
    foilx_params_init(p);
    bif_opts_init(o);
    foilx_params_set_str(p, "q1", "1");
    foilx_params_set_str(p, "q2", q2);
    foilx_params_set_str(p, "R", R);
    foilx_params_set_str(p, "a", "0");   /* a is not used by the tables */
    TEST_CHECK(bif_params_check(msg, sizeof msg, p, o) == FOILX_PARAMS_OK, "q2 = %s, R = %s refused: %s", q2, R, msg);
    bif_opts_clear(o);
    foilx_params_clear(p);
}

int main(void)
{
    char big[BIF_MAX_DIGITS + 8], ok[BIF_MAX_DIGITS + 8];
    /* 1/10^BIF_MAX_DIGITS: a denominator of BIF_MAX_DIGITS + 1 digits; 1/10^(BIF_MAX_DIGITS-1) passes */
    snprintf(big, sizeof big, "1e-%d", BIF_MAX_DIGITS);
    snprintf(ok, sizeof ok, "1e-%d", BIF_MAX_DIGITS - 1);
    refused("q2", "1e-400", "1", "3", 128, "too large");
    refused("q2", big, "1", "3", 128, "too large");
    refused("R", big, "1", "3", 128, "R is too large");
    refused("R", "0", "1", "3", 128, "R = 0");
    refused("q1q2", "0", "1", "3", 128, "q1 = q2 = 0");
    refused(NULL, NULL, "-1", "3", 128, "a >= 0");
    refused(NULL, NULL, "3", "3", 128, "empty");
    refused(NULL, NULL, "1", "3", 0, "precision");
    refused(NULL, NULL, "1", "3", -1, "precision");
    refused(NULL, NULL, big, "3", 128, "range of a is too large");
    accepted(ok, "1");
    accepted("1", ok);

    /* the system of (10^50, 5 10^50) is that of (1, 5); refused input gives ok = 0 */
    {
        foilx_params_t p, pn;
        bif_system_t S, N;
        bif_count_struct c;
        fmpq_t a0;
        foilx_params_init(p); foilx_params_init(pn);
        fmpq_init(a0);
        foilx_params_set_str(p, "q1", "1e50"); foilx_params_set_str(p, "q2", "5e50");
        foilx_params_set_str(pn, "q1", "1"); foilx_params_set_str(pn, "q2", "5");
        double t0 = now();
        bif_system_init(S, p);
        double dt = now() - t0;
        bif_system_init(N, pn);
        TEST_CHECK(S->ok && N->ok && fmpq_mpoly_equal(S->P, N->P, N->ctx) && fmpq_mpoly_equal(S->G, N->G, N->ctx)
                   && fmpq_mpoly_equal(S->L, N->L, N->ctx), "(1e50, 5e50) and (1, 5): systems differ");
        TEST_CHECK(fmpq_equal(S->q1, p->q1) && fmpq_equal(S->q2, p->q2), "S keeps the given q1, q2");
        printf("bif_system_init (1e50, 5e50): %.3f s\n", dt);
        fmpq_zero(a0);
        TEST_CHECK(bif_count_at(&c, N, a0, pn) == BIF_ERROR && strstr(c.reason, "positive"), "a0 = 0: %s", c.reason);
        fmpq_set_si(a0, 5, 2);
        TEST_CHECK(bif_count_at(&c, N, a0, pn) == BIF_OK && c.n_core == 3, "a0 = 5/2: %d %ld", c.status, (long) c.n_core);
        bif_system_clear(S);
        foilx_params_set_str(p, "R", "-1");
        bif_system_init(S, p);
        TEST_CHECK(!S->ok, "R = -1: ok = 0");
        TEST_CHECK(bif_count_at(&c, S, a0, p) == BIF_ERROR, "R = -1: bif_count_at refused");
        bif_system_clear(S);
        bif_system_clear(N);
        fmpq_clear(a0);
        foilx_params_clear(p); foilx_params_clear(pn);
    }
    return foilx_test_finish("t_bif_validate");
}
