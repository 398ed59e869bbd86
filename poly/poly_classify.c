/* Classification of an equilibrium from its certified box: see poly_classify.h. */
#include "poly_classify.h"

static int cmp_ball(const arb_t a, const arb_t b)
{
    return arf_cmp(arb_midref(a), arb_midref(b));
}

static void set_lambda(acb_t lam, const arb_t h, int sign, const arb_t mu, slong prec)
{
    arb_t t;
    arb_init(t);
    arb_div(t, h, mu, prec);
    if (sign < 0)      /* h < 0: lambda = sqrt(-h/mu) real */
    {
        arb_neg(t, t);
        arb_sqrtpos(acb_realref(lam), t, prec);
        arb_zero(acb_imagref(lam));
    }
    else if (sign > 0) /* h > 0: lambda = i sqrt(h/mu) */
    {
        arb_sqrtpos(acb_imagref(lam), t, prec);
        arb_zero(acb_realref(lam));
    }
    else
    {
        acb_set_arb(lam, t);
        acb_neg(lam, lam);
        acb_sqrt(lam, lam, prec);
    }
    arb_clear(t);
}

/* Hessian, eigenvalues, types of e from its box. Returns 1 if the types are
   decided (or exactly degenerate). */
int poly_equilibrium_classify(poly_equilibrium_struct *e, int exact_zero, const model_arb_t M, slong prec)
{
    arb_t tr, det, disc, s, t;
    arb_struct g[2];
    int decided = 1;
    arb_init(tr); arb_init(det); arb_init(disc); arb_init(s); arb_init(t);
    arb_init(g + 0); arb_init(g + 1);
    model_arb_eval(e->U, g, e->hess[0], M, e->x, e->y, prec);
    if (e->on_axis)
        arb_zero(e->hess[1]);   /* U_xy = 0 on y = 0 exactly (U even in y) */
    if (exact_zero != 0)
    {
        /* on the axis, Hess U = diag(U_xx, U_yy), with an exact zero */
        if (exact_zero & 1) arb_zero(e->hess[0]);
        if (exact_zero & 2) arb_zero(e->hess[2]);
        int sg[2], k0 = 0, k1 = 2;
        for (int k = 0; k < 2; k++)
        {
            const arb_struct *v = e->hess[2 * k];
            sg[k] = arb_is_zero(v) ? 0 : arb_is_positive(v) ? 1 : arb_is_negative(v) ? -1 : 2;
        }
        /* order h[0] <= h[1] when provable, else by midpoints */
        if (arb_gt(e->hess[0], e->hess[2])
            || (!arb_le(e->hess[0], e->hess[2]) && cmp_ball(e->hess[0], e->hess[2]) > 0))
        {
            k0 = 2;
            k1 = 0;
        }
        arb_set(e->h[0], e->hess[k0]);
        arb_set(e->h[1], e->hess[k1]);
        set_lambda(e->lambda[0], e->h[0], sg[k0 / 2] == 2 ? 0 : sg[k0 / 2], M->mu, prec);
        set_lambda(e->lambda[1], e->h[1], sg[k1 / 2] == 2 ? 0 : sg[k1 / 2], M->mu, prec);
        e->potential_type = POTENTIAL_DEGENERATE;
        e->phase_type = PHASE_DEGENERATE;
        goto out;
    }
    arb_add(tr, e->hess[0], e->hess[2], prec);
    arb_mul(det, e->hess[0], e->hess[2], prec);
    arb_submul(det, e->hess[1], e->hess[1], prec);
    arb_sub(disc, e->hess[0], e->hess[2], prec);
    arb_mul(disc, disc, disc, prec);
    arb_mul(t, e->hess[1], e->hess[1], prec);
    arb_mul_2exp_si(t, t, 2);
    arb_add(disc, disc, t, prec);
    arb_sqrtpos(s, disc, prec);
    arb_sub(e->h[0], tr, s, prec);
    arb_mul_2exp_si(e->h[0], e->h[0], -1);
    arb_add(e->h[1], tr, s, prec);
    arb_mul_2exp_si(e->h[1], e->h[1], -1);
    int s0 = 0, s1 = 0;
    if (arb_is_positive(det) && arb_is_negative(tr))
    {
        e->potential_type = POTENTIAL_MAXIMUM;
        e->phase_type = PHASE_SADDLE_SADDLE;
        s0 = s1 = -1;
    }
    else if (arb_is_positive(det) && arb_is_positive(tr))
    {
        e->potential_type = POTENTIAL_MINIMUM;
        e->phase_type = PHASE_CENTER_CENTER;
        s0 = s1 = 1;
    }
    else if (arb_is_negative(det))
    {
        e->potential_type = POTENTIAL_SADDLE;
        e->phase_type = PHASE_SADDLE_CENTER;
        s0 = -1;
        s1 = 1;
    }
    else
    {
        e->potential_type = POTENTIAL_UNDECIDED;
        e->phase_type = PHASE_UNDECIDED;
        decided = 0;
    }
    /* h0 <= h1 with the proven signs: make the enclosures respect them */
    set_lambda(e->lambda[0], e->h[0], s0, M->mu, prec);
    set_lambda(e->lambda[1], e->h[1], s1, M->mu, prec);
out:
    arb_clear(tr); arb_clear(det); arb_clear(disc); arb_clear(s); arb_clear(t);
    arb_clear(g + 0); arb_clear(g + 1);
    return decided;
}


int poly_hessian_type(const model_arb_t M, const arb_t x, const arb_t y, slong prec)
{
    arb_struct h[3];
    arb_t det, tr;
    int type;
    for (int i = 0; i < 3; i++)
        arb_init(h + i);
    arb_init(det); arb_init(tr);
    model_arb_eval(NULL, NULL, h, M, x, y, prec);
    arb_mul(det, h + 0, h + 2, prec);
    arb_submul(det, h + 1, h + 1, prec);
    arb_add(tr, h + 0, h + 2, prec);
    if (arb_is_negative(det))
        type = POTENTIAL_SADDLE;
    else if (arb_is_positive(det) && arb_is_negative(tr))
        type = POTENTIAL_MAXIMUM;
    else if (arb_is_positive(det) && arb_is_positive(tr))
        type = POTENTIAL_MINIMUM;
    else
        type = POTENTIAL_UNDECIDED;
    for (int i = 0; i < 3; i++)
        arb_clear(h + i);
    arb_clear(det); arb_clear(tr);
    return type;
}
