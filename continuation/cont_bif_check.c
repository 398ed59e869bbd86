/* Validation of the inputs of the cont_bif entry points (issue 9): the
   parameters (a is not used by the tables: it is not checked there), the
   size limit BIF_MAX_DIGITS of the exact inputs, and the options. */
#include <string.h>
#include "cont_bif.h"

static int fail(char *msg, size_t len, int code, const char *text)
{
    if (msg != NULL && len > 0)
        snprintf(msg, len, "%s", text);
    return code;
}

static int opts_check(char *msg, size_t len, const fmpq_t lo, const fmpq_t hi, int hi_inf, slong prec);

int bif_params_check(char *msg, size_t len, const foilx_params_t p, const bif_opts_struct *o)
{
    char m[320];
    int e;
    foilx_params_t q;
    if (msg != NULL && len > 0)
        msg[0] = '\0';
    /* a is the variable: check the rest with a = 1 */
    foilx_params_init(q);
    foilx_params_set(q, p);
    fmpq_one(q->a);
    e = foilx_params_check(m, sizeof m, q);
    if (e == FOILX_PARAMS_OK)
        e = foilx_params_size_check(m, sizeof m, q, BIF_MAX_DIGITS);
    foilx_params_clear(q);
    if (e != FOILX_PARAMS_OK)
    {
        return fail(msg, len, e, m);
    }
    return o == NULL ? FOILX_PARAMS_OK : opts_check(msg, len, o->lo, o->hi, o->hi_inf, o->prec);
}

static int opts_check(char *msg, size_t len, const fmpq_t lo, const fmpq_t hi, int hi_inf, slong prec)
{
    char m[320];
    if (fmpq_sgn(lo) < 0)
        return fail(msg, len, FOILX_PARAMS_OUT_OF_DOMAIN, "the range of a must lie in a >= 0 (lower end negative)");
    if (!hi_inf && fmpq_cmp(lo, hi) >= 0)
        return fail(msg, len, FOILX_PARAMS_OUT_OF_DOMAIN, "the range of a is empty: its lower end must be below its upper end");
    if (foilx_fmpq_digits(lo) > BIF_MAX_DIGITS || (!hi_inf && foilx_fmpq_digits(hi) > BIF_MAX_DIGITS))
    {
        snprintf(m, sizeof m, "the range of a is too large: its ends have numerator and denominator of "
                 "at most %d digits each", BIF_MAX_DIGITS);
        return fail(msg, len, FOILX_PARAMS_TOO_LARGE, m);
    }
    if (prec < BIF_PREC_MIN || prec > BIF_PREC_MAX)
    {
        snprintf(m, sizeof m, "the isolation precision is %ld bits; it must lie between %d and %d bits",
                 (long) prec, BIF_PREC_MIN, BIF_PREC_MAX);
        return fail(msg, len, FOILX_PARAMS_OUT_OF_DOMAIN, m);
    }
    return FOILX_PARAMS_OK;
}
