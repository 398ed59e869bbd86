/* Validation of the inputs of poly_equilibria_solve: see poly_opts_check.h. */
#include <stdio.h>
#include "poly_opts_check.h"

int poly_equilibria_opts_check(char *msg, size_t len, const poly_equilibria_opts_struct *opts)
{
    const char *what = NULL;
    slong v = 0, lo = 0, hi = 0;
    if (msg != NULL && len > 0)
        msg[0] = '\0';
    if (opts->digits < 1 || opts->digits > POLY_DIGITS_MAX)
    {
        what = "the number of digits of each box";
        v = opts->digits; lo = 1; hi = POLY_DIGITS_MAX;
    }
    else if (opts->prec_max < POLY_PREC_MIN || opts->prec_max > POLY_PREC_LIMIT)
    {
        what = "the precision budget (bits)";
        v = opts->prec_max; lo = POLY_PREC_MIN; hi = POLY_PREC_LIMIT;
    }
    else if (opts->method < POLY_EQUILIBRIA_METHOD_AUTO || opts->method > POLY_EQUILIBRIA_METHOD_CLOSED)
    {
        what = "the enumeration method";
        v = opts->method; lo = POLY_EQUILIBRIA_METHOD_AUTO; hi = POLY_EQUILIBRIA_METHOD_CLOSED;
    }
    if (what == NULL)
        return FOILX_PARAMS_OK;
    if (msg != NULL && len > 0)
        snprintf(msg, len, "%s is %ld; it must lie between %ld and %ld", what, (long) v, (long) lo, (long) hi);
    return FOILX_PARAMS_OUT_OF_DOMAIN;
}

int poly_equilibria_input_check(char *msg, size_t len, const foilx_params_t p,
                                const poly_equilibria_opts_struct *opts)
{
    int e = foilx_params_check(msg, len, p);
    if (e != FOILX_PARAMS_OK)
        return e;
    return poly_equilibria_opts_check(msg, len, opts);
}
