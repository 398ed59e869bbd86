#include <ctype.h>
#include <stdio.h>
#include <string.h>
#include <flint/fmpz.h>
#include <flint/fmpq.h>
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

/* Decimal digits of |x| (0 for 0), exactly. */
slong foilx_fmpz_digits(const fmpz_t x)
{
    if (fmpz_is_zero(x))
        return 0;
    slong d = (slong) fmpz_sizeinbase(x, 10);   /* d or d + 1 */
    fmpz_t t;
    fmpz_init(t);
    fmpz_set_ui(t, 10);
    fmpz_pow_ui(t, t, (ulong) (d - 1));
    if (fmpz_cmpabs(x, t) < 0)
        d--;
    fmpz_clear(t);
    return d;
}

slong foilx_fmpq_digits(const fmpq_t x)
{
    return FLINT_MAX(foilx_fmpz_digits(fmpq_numref(x)), foilx_fmpz_digits(fmpq_denref(x)));
}

void foilx_params_normalise_q(fmpq_t n1, fmpq_t n2, fmpq_t s, const foilx_params_t p)
{
    fmpz_t L, g;
    fmpq_t t1, t2;
    fmpz_init(L); fmpz_init(g);
    fmpq_init(t1); fmpq_init(t2);
    if (fmpq_is_zero(p->q1) && fmpq_is_zero(p->q2))
    {
        fmpq_zero(n1); fmpq_zero(n2); fmpq_one(s);
        goto done;
    }
    /* (q1, q2) L = (N1, N2) integers, g = gcd(N1, N2) > 0, s = g / L */
    fmpz_lcm(L, fmpq_denref(p->q1), fmpq_denref(p->q2));
    fmpq_mul_fmpz(t1, p->q1, L);
    fmpq_mul_fmpz(t2, p->q2, L);
    fmpz_gcd(g, fmpq_numref(t1), fmpq_numref(t2));
    fmpq_div_fmpz(n1, t1, g);
    fmpq_div_fmpz(n2, t2, g);
    fmpq_set_fmpz_frac(s, g, L);
done:
    fmpz_clear(L); fmpz_clear(g);
    fmpq_clear(t1); fmpq_clear(t2);
}

int foilx_params_size_check(char *msg, size_t len, const foilx_params_t p, slong max_digits)
{
    const fmpq *v[4] = { p->a, p->R, p->rho, p->m };
    const char *names[4] = { "a", "R", "rho", "m" };
    for (int i = 0; i < 4; i++)
    {
        slong dn = foilx_fmpz_digits(fmpq_numref(v[i])), dd = foilx_fmpz_digits(fmpq_denref(v[i]));
        if (dn > max_digits || dd > max_digits)
        {
            if (msg != NULL && len > 0)
                snprintf(msg, len, "%s is too large: its %s has %ld digits; the numerator and the "
                         "denominator of an exact parameter have at most %ld digits each",
                         names[i], dn > max_digits ? "numerator" : "denominator",
                         (long) FLINT_MAX(dn, dd), (long) max_digits);
            return FOILX_PARAMS_TOO_LARGE;
        }
    }
    fmpq_t n1, n2, s;
    fmpq_init(n1); fmpq_init(n2); fmpq_init(s);
    foilx_params_normalise_q(n1, n2, s, p);
    slong d1 = foilx_fmpz_digits(fmpq_numref(n1)), d2 = foilx_fmpz_digits(fmpq_numref(n2));
    fmpq_clear(n1); fmpq_clear(n2); fmpq_clear(s);
    if (d1 > max_digits || d2 > max_digits)
    {
        if (msg != NULL && len > 0)
            snprintf(msg, len, "q1, q2 are too large: only their ratio q2/q1 moves the equilibria, and "
                     "written as coprime integers (q1, q2) = s (n1, n2), n%d has %ld digits; "
                     "n1 and n2 have at most %ld digits each", d1 >= d2 ? 1 : 2,
                     (long) FLINT_MAX(d1, d2), (long) max_digits);
        return FOILX_PARAMS_TOO_LARGE;
    }
    return FOILX_PARAMS_OK;
}

int foilx_params_check(char *msg, size_t len, const foilx_params_t p)
{
    const char *bad = NULL, *why = NULL;
    if (msg != NULL && len > 0)
        msg[0] = '\0';
    if (fmpq_sgn(p->a) <= 0) { bad = "a"; why = "the sources are at (-a, 0) and (a, 0): a must be positive"; }
    else if (fmpq_sgn(p->R) <= 0) { bad = "R"; why = "the foil radius R must be positive"; }
    else if (fmpq_sgn(p->rho) <= 0) { bad = "rho"; why = "the fluid density rho must be positive"; }
    else if (fmpq_sgn(p->m) < 0) { bad = "m"; why = "the foil mass m must be zero or positive"; }
    if (bad != NULL)
    {
        if (msg != NULL && len > 0)
        {
            const fmpq *v = !strcmp(bad, "a") ? p->a : !strcmp(bad, "R") ? p->R : !strcmp(bad, "rho") ? p->rho : p->m;
            char *t = fmpq_get_str(NULL, 10, v);
            snprintf(msg, len, "%s = %s: %s", bad, t, why);
            flint_free(t);
        }
        return FOILX_PARAMS_OUT_OF_DOMAIN;
    }
    if (fmpq_is_zero(p->q1) && fmpq_is_zero(p->q2))
    {
        if (msg != NULL && len > 0)
            snprintf(msg, len, "q1 = q2 = 0: at least one source must have a nonzero intensity");
        return FOILX_PARAMS_NO_SOURCE;
    }
    return foilx_params_size_check(msg, len, p, FOILX_PARAM_MAX_DIGITS);
}

int foilx_params_validate(const foilx_params_t p, char *msg, size_t msg_len)
{
    char m[320];
    int e = foilx_params_check(m, sizeof m, p);
    if (e == FOILX_PARAMS_OK)
        return 1;
    if (msg != NULL && msg_len > 0)
    {
        /* the command line's form: the option as given, then the reason */
        const char *name = NULL, *val = NULL;
        if (e == FOILX_PARAMS_OUT_OF_DOMAIN || (e == FOILX_PARAMS_TOO_LARGE && m[0] != 'q'))
        {
            const char *names[4] = { "a", "R", "rho", "m" };
            const char *texts[4] = { p->a_text, p->R_text, p->rho_text, p->m_text };
            for (int i = 0; i < 4; i++)
                if (!strncmp(m, names[i], strlen(names[i])) && m[strlen(names[i])] == ' ')
                {
                    name = names[i];
                    val = texts[i];
                }
        }
        if (name != NULL)
            snprintf(msg, msg_len, "--%s %.40s%s: %s", name, val, strlen(val) > 40 ? "..." : "", m);
        else
            snprintf(msg, msg_len, "%s", m);
    }
    return 0;
}
