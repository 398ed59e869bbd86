/* The public parameter set: the library's foilx_params_struct behind an
   opaque pointer, so that its text form cannot go stale for a user. */
#include <stdlib.h>
#include <string.h>
#include <foilx/foilx_params.h>
#include "params.h"
#include "api_internal.h"

/* The longest text foilx_params_set_string reads (foilx_rational_parse's own
   bound on exponents keeps the value small enough for the size checks). */
#define API_MAX_TEXT 4000

foilx_params *foilx_params_new(void)
{
    foilx_params *p = malloc(sizeof *p);
    if (p != NULL)
        foilx_params_init(p);
    return p;
}

void foilx_params_free(foilx_params *p)
{
    if (p == NULL)
        return;
    foilx_params_clear(p);
    free(p);
}

void foilx_params_copy(foilx_params *dst, const foilx_params *src)
{
    foilx_params_set(dst, src);
}

fmpq *api_params_field(const foilx_params *p, const char *name, char **text)
{
    foilx_params *q = (foilx_params *) p;
    if (name == NULL)
        return NULL;
    if (!strcmp(name, "a")) { *text = q->a_text; return q->a; }
    if (!strcmp(name, "q1")) { *text = q->q1_text; return q->q1; }
    if (!strcmp(name, "q2")) { *text = q->q2_text; return q->q2; }
    if (!strcmp(name, "R")) { *text = q->R_text; return q->R; }
    if (!strcmp(name, "rho")) { *text = q->rho_text; return q->rho; }
    if (!strcmp(name, "m")) { *text = q->m_text; return q->m; }
    return NULL;
}

/* The library's own text field (used only in the command line's reports)
   follows the value: its canonical form, or "" when longer than the field. */
static void text_follow(char *text, const fmpq_t v)
{
    char *s = fmpq_get_str(NULL, 10, v);
    size_t n = strlen(s);
    if (n < FOILX_PARAM_TEXT)
        memcpy(text, s, n + 1);
    else
        text[0] = '\0';
    flint_free(s);
}

foilx_status foilx_params_set_fmpq(foilx_params *p, const char *name, const fmpq_t value)
{
    char *text;
    fmpq *f = api_params_field(p, name, &text);
    if (f == NULL)
        return FOILX_EBADNAME;
    fmpq_set(f, value);
    text_follow(text, f);
    return FOILX_OK;
}

foilx_status foilx_params_set_si(foilx_params *p, const char *name, long num, long den)
{
    char *text;
    fmpq *f = api_params_field(p, name, &text);
    if (f == NULL)
        return FOILX_EBADNAME;
    if (den == 0)
        return FOILX_EBADVALUE;
    fmpz_t n, d;
    fmpz_init_set_si(n, num);
    fmpz_init_set_si(d, den);
    fmpq_set_fmpz_frac(f, n, d);   /* canonical: gcd removed, denominator > 0 */
    fmpz_clear(n);
    fmpz_clear(d);
    text_follow(text, f);
    return FOILX_OK;
}

foilx_status foilx_params_set_string(foilx_params *p, const char *name, const char *text)
{
    char *t;
    if (api_params_field(p, name, &t) == NULL)
        return FOILX_EBADNAME;
    if (text == NULL || strlen(text) > API_MAX_TEXT)
        return FOILX_EBADVALUE;
    return foilx_params_set_str(p, name, text) ? FOILX_OK : FOILX_EBADVALUE;
}

foilx_status foilx_rational_set_string(fmpq_t value, const char *text)
{
    fmpq_t q;
    if (text == NULL || strlen(text) > API_MAX_TEXT)
        return FOILX_EBADVALUE;
    fmpq_init(q);
    int ok = foilx_rational_parse(q, text);
    if (ok)
        fmpq_swap(value, q);
    fmpq_clear(q);
    return ok ? FOILX_OK : FOILX_EBADVALUE;
}

foilx_status foilx_params_get_fmpq(fmpq_t value, const foilx_params *p, const char *name)
{
    char *t;
    fmpq *f = api_params_field(p, name, &t);
    if (f == NULL)
        return FOILX_EBADNAME;
    fmpq_set(value, f);
    return FOILX_OK;
}

char *foilx_params_get_string(const foilx_params *p, const char *name)
{
    char *t, *s, *r;
    fmpq *f = api_params_field(p, name, &t);
    if (f == NULL)
        return NULL;
    s = fmpq_get_str(NULL, 10, f);
    r = malloc(strlen(s) + 1);
    if (r != NULL)
        strcpy(r, s);
    flint_free(s);
    return r;
}

foilx_status api_params_status(int code)
{
    switch (code)
    {
        case FOILX_PARAMS_OK: return FOILX_OK;
        case FOILX_PARAMS_TOO_LARGE: return FOILX_ELIMIT;
        default: return FOILX_EDOMAIN;
    }
}

foilx_status foilx_params_verify(char *msg, size_t msg_len, const foilx_params *p)
{
    char buf[320];
    int code = foilx_params_check(buf, sizeof buf, p);
    if (code == FOILX_PARAMS_OK)
        buf[0] = '\0';
    if (msg != NULL && msg_len > 0)
    {
        strncpy(msg, buf, msg_len - 1);
        msg[msg_len - 1] = '\0';
    }
    return api_params_status(code);
}
