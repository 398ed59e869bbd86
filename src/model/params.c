#include <ctype.h>
#include <stdio.h>
#include <string.h>
#include <flint/fmpz.h>
#include "params.h"

static void text_set(char *dst, const char *src)
{
    snprintf(dst, FOILX_PARAM_TEXT, "%s", src);
}

void foilx_params_init(foilx_params_t p)
{
    fmpq_init(p->a); fmpq_init(p->q1); fmpq_init(p->q2);
    fmpq_init(p->R); fmpq_init(p->rho); fmpq_init(p->m);
    foilx_params_set_str(p, "a", "2");
    foilx_params_set_str(p, "q1", "5");
    foilx_params_set_str(p, "q2", "1");
    foilx_params_set_str(p, "R", "1");
    foilx_params_set_str(p, "rho", "1");
    foilx_params_set_str(p, "m", "1");
}

void foilx_params_clear(foilx_params_t p)
{
    fmpq_clear(p->a); fmpq_clear(p->q1); fmpq_clear(p->q2);
    fmpq_clear(p->R); fmpq_clear(p->rho); fmpq_clear(p->m);
}

void foilx_params_set(foilx_params_t res, const foilx_params_t p)
{
    if (res == p)
        return;
    fmpq_set(res->a, p->a); fmpq_set(res->q1, p->q1); fmpq_set(res->q2, p->q2);
    fmpq_set(res->R, p->R); fmpq_set(res->rho, p->rho); fmpq_set(res->m, p->m);
    text_set(res->a_text, p->a_text); text_set(res->q1_text, p->q1_text);
    text_set(res->q2_text, p->q2_text); text_set(res->R_text, p->R_text);
    text_set(res->rho_text, p->rho_text); text_set(res->m_text, p->m_text);
}

/* Reads [+-]digits into num, returning the count of digits read. */
static int read_digits(fmpz_t num, const char **s)
{
    int n = 0;
    while (isdigit((unsigned char) **s))
    {
        fmpz_mul_ui(num, num, 10);
        fmpz_add_ui(num, num, (ulong) (**s - '0'));
        (*s)++;
        n++;
    }
    return n;
}

int foilx_rational_parse(fmpq_t res, const char *text)
{
    fmpz_t num, den, t;
    const char *s = text;
    int neg = 0, ok = 0, nd = 0;
    long ex = 0;

    if (s == NULL || strlen(s) > 4000)
        return 0;
    fmpz_init(num); fmpz_init_set_ui(den, 1); fmpz_init(t);

    if (*s == '+' || *s == '-')
        neg = (*s++ == '-');
    nd = read_digits(num, &s);
    if (*s == '/')
    {
        s++;
        if (nd == 0 || *s == '+' || *s == '-')
            goto done;
        fmpz_zero(den);
        if (read_digits(den, &s) == 0 || *s != '\0' || fmpz_is_zero(den))
            goto done;
    }
    else
    {
        if (*s == '.')
        {
            s++;
            while (isdigit((unsigned char) *s))
            {
                fmpz_mul_ui(num, num, 10);
                fmpz_add_ui(num, num, (ulong) (*s - '0'));
                fmpz_mul_ui(den, den, 10);
                s++;
                nd++;
            }
        }
        if (nd == 0)
            goto done;
        if (*s == 'e' || *s == 'E')
        {
            int eneg = 0, ed = 0;
            s++;
            if (*s == '+' || *s == '-')
                eneg = (*s++ == '-');
            while (isdigit((unsigned char) *s))
            {
                ex = 10 * ex + (*s - '0');
                ed++;
                s++;
                if (ex > 10000)
                    goto done;
            }
            if (ed == 0)
                goto done;
            if (eneg)
                ex = -ex;
        }
        if (*s != '\0')
            goto done;
        fmpz_set_ui(t, 10);
        fmpz_pow_ui(t, t, (ulong) (ex < 0 ? -ex : ex));
        if (ex < 0)
            fmpz_mul(den, den, t);
        else
            fmpz_mul(num, num, t);
    }
    if (neg)
        fmpz_neg(num, num);
    fmpq_set_fmpz_frac(res, num, den);
    ok = 1;
done:
    fmpz_clear(num); fmpz_clear(den); fmpz_clear(t);
    return ok;
}

int foilx_params_set_str(foilx_params_t p, const char *name, const char *text)
{
    fmpq *dst;
    char *tdst;
    if (!strcmp(name, "a")) { dst = p->a; tdst = p->a_text; }
    else if (!strcmp(name, "q1")) { dst = p->q1; tdst = p->q1_text; }
    else if (!strcmp(name, "q2")) { dst = p->q2; tdst = p->q2_text; }
    else if (!strcmp(name, "R")) { dst = p->R; tdst = p->R_text; }
    else if (!strcmp(name, "rho")) { dst = p->rho; tdst = p->rho_text; }
    else if (!strcmp(name, "m")) { dst = p->m; tdst = p->m_text; }
    else return 0;
    if (!foilx_rational_parse(dst, text))
        return 0;
    text_set(tdst, text);
    return 1;
}

int foilx_params_validate(const foilx_params_t p, char *msg, size_t msg_len)
{
    const char *bad = NULL, *why = NULL, *val = NULL;
    if (fmpq_sgn(p->a) <= 0) { bad = "a"; why = "must be > 0"; val = p->a_text; }
    else if (fmpq_sgn(p->R) <= 0) { bad = "R"; why = "must be > 0"; val = p->R_text; }
    else if (fmpq_sgn(p->rho) <= 0) { bad = "rho"; why = "must be > 0"; val = p->rho_text; }
    else if (fmpq_sgn(p->m) < 0) { bad = "m"; why = "must be >= 0"; val = p->m_text; }
    else if (fmpq_is_zero(p->q1) && fmpq_is_zero(p->q2))
    {
        if (msg != NULL)
            snprintf(msg, msg_len, "q1 = q2 = 0: at least one source must have a nonzero intensity");
        return 0;
    }
    if (bad == NULL)
        return 1;
    if (msg != NULL)
        snprintf(msg, msg_len, "--%s %s: %s %s", bad, val, bad, why);
    return 0;
}
