/* The public certified U, grad U, Hess U at an exact point, over
   model_arb_eval (src/model). */
#include <stdio.h>
#include <string.h>
#include <foilx/foilx_potential.h>
#include "params.h"
#include "model.h"
#include "api_internal.h"

void foilx_potential_init(foilx_potential_t r)
{
    arb_init(r->U);
    for (int i = 0; i < 2; i++)
        arb_init(r->grad[i]);
    for (int i = 0; i < 3; i++)
        arb_init(r->hess[i]);
    r->prec = 0;
}

void foilx_potential_clear(foilx_potential_t r)
{
    arb_clear(r->U);
    for (int i = 0; i < 2; i++)
        arb_clear(r->grad[i]);
    for (int i = 0; i < 3; i++)
        arb_clear(r->hess[i]);
}

/* Each ball's radius is below 2^-bits times the largest magnitude among the
   values (so exact zeros, e.g. U_y on the axis, count as accurate). */
static int accurate(arb_srcptr const *v, int n, slong bits)
{
    arb_t scale, t;
    int ok = 1;
    arb_init(scale); arb_init(t);
    for (int i = 0; i < n; i++)
    {
        if (!arb_is_finite(v[i]))
            ok = 0;
        arb_get_abs_ubound_arf(arb_midref(t), v[i], 30);
        if (arf_cmp(arb_midref(t), arb_midref(scale)) > 0)
            arf_set(arb_midref(scale), arb_midref(t));
    }
    arf_mul_2exp_si(arb_midref(scale), arb_midref(scale), -bits);
    for (int i = 0; ok && i < n; i++)
    {
        arf_set_mag(arb_midref(t), arb_radref(v[i]));
        if (arf_cmp(arb_midref(t), arb_midref(scale)) > 0)
            ok = 0;
    }
    arb_clear(scale); arb_clear(t);
    return ok;
}

/* (x - c)^2 + y^2 > R^2 exactly */
static int outside(const fmpq_t x, const fmpq_t y, const fmpq_t c, const fmpq_t R)
{
    fmpq_t d, s;
    fmpq_init(d); fmpq_init(s);
    fmpq_sub(d, x, c);
    fmpq_mul(d, d, d);
    fmpq_mul(s, y, y);
    fmpq_add(d, d, s);
    fmpq_mul(s, R, R);
    int r = fmpq_cmp(d, s) > 0;
    fmpq_clear(d); fmpq_clear(s);
    return r;
}

static foilx_status say(char *msg, size_t len, foilx_status st, const char *what)
{
    if (msg != NULL && len > 0)
        snprintf(msg, len, "%s", what);
    return st;
}

foilx_status foilx_potential_eval(foilx_potential_t r, const foilx_params *p, const fmpq_t x,
                                  const fmpq_t y, slong digits, char *msg, size_t msg_len)
{
    char buf[320];
    int code = foilx_params_check(buf, sizeof buf, p);
    if (code != FOILX_PARAMS_OK)
        return say(msg, msg_len, api_params_status(code), buf);
    if (digits < 1 || digits > 1000)
        return say(msg, msg_len, FOILX_EOPTION, "digits must lie between 1 and 1000");
    fmpq_t na;
    fmpq_init(na);
    fmpq_neg(na, p->a);
    int in = outside(x, y, na, p->R) && outside(x, y, p->a, p->R);
    fmpq_clear(na);
    if (!in)
        return say(msg, msg_len, FOILX_EDOMAIN,
                   "the point is not outside both contact discs (x -+ a)^2 + y^2 <= R^2");
    arb_srcptr v[6] = { r->U, r->grad[0], r->grad[1], r->hess[0], r->hess[1], r->hess[2] };
    slong bits = (slong) (digits * 3.33) + 4, prec;
    arb_t bx, by;
    model_arb_t M;
    int ok = 0;
    arb_init(bx); arb_init(by);
    for (int i = 0; i < 6; i++)
        arb_indeterminate((arb_ptr) v[i]);
    for (prec = bits + 32; prec <= 16 * bits + 4096; prec *= 2)
    {
        model_arb_init(M, p, prec);
        arb_set_fmpq(bx, x, prec);
        arb_set_fmpq(by, y, prec);
        r->prec = prec;
        /* outside exactly; at a low precision the box may still touch a disc */
        if (!model_arb_box_in_domain(M, bx, by, prec))
        {
            model_arb_clear(M);
            continue;
        }
        model_arb_eval(r->U, r->grad[0], r->hess[0], M, bx, by, prec);
        model_arb_clear(M);
        if (accurate(v, 6, bits))
        {
            ok = 1;
            break;
        }
    }
    arb_clear(bx); arb_clear(by);
    return say(msg, msg_len, ok ? FOILX_OK : FOILX_UNDECIDED, "");
}
