/* The certified count at a point (a0, k0) of the strip from the closed forms
   of the elimination (poly_atlas.h): the on-axis carrier L5 (degree 5 in x),
   the off-axis carrier Q (degree 2 in x) with y^2 = (U0 + V0 x)/W on it.

   Why it is complete (notes/atlas.md): specialisation at (a0, k0) is a ring
   homomorphism, and when the leading coefficients in Y of P and G do not
   vanish identically in x there, Res_Y(P0, G0) is the specialised
   Res_Y(P, G) = c x^2 (linear factors) Q. Every off-axis solution has its x
   among the roots of this product. Over a simple root of Q(., a0, k0) that is
   no root of the other factors, the resultant vanishes to order one, so
   there is exactly one solution, the closed form. Over the rational roots of
   the linear factors, the exact gcd of P0 and G0 in Y is checked to be the
   generic fibre (all spurious: sources, contact circles, y^2 <= 0). */
#include <string.h>
#include <flint/fmpq_poly.h>
#include <arb_fmpz_poly.h>
#include <acb.h>
#include "cont_atlas.h"
#include "model.h"
#include "poly_classify.h"

/* A(x, Y, a, k) at Y = Y0 (NULL: 0), a = a0, k = k0 as a polynomial in x; or
   with x = x0 given (x0 != NULL) as a polynomial in Y */
static void spec(fmpq_poly_t r, const fmpz_mpoly_t A, const fmpq_t x0, const fmpq_t Y0, const fmpq_t a0,
                 const fmpq_t k0, const fmpz_mpoly_ctx_t ctx)
{
    ulong e[4];
    fmpz_t c;
    fmpq_t t, u;
    fmpz_init(c);
    fmpq_init(t); fmpq_init(u);
    fmpq_poly_zero(r);
    for (slong i = 0; i < fmpz_mpoly_length(A, ctx); i++)
    {
        fmpz_mpoly_get_term_coeff_fmpz(c, A, i, ctx);
        fmpz_mpoly_get_term_exp_ui(e, A, i, ctx);
        fmpq_set_fmpz_frac(t, c, (fmpz[]) { 1 });
        fmpq_pow_si(u, a0, (slong) e[ATLAS_VAR_A]);
        fmpq_mul(t, t, u);
        fmpq_pow_si(u, k0, (slong) e[ATLAS_VAR_K]);
        fmpq_mul(t, t, u);
        slong deg;
        if (x0 != NULL)
        {
            fmpq_pow_si(u, x0, (slong) e[ATLAS_VAR_X]);
            fmpq_mul(t, t, u);
            deg = (slong) e[ATLAS_VAR_Y];
        }
        else
        {
            if (e[ATLAS_VAR_Y] > 0)
            {
                if (Y0 == NULL)
                    continue;
                fmpq_pow_si(u, Y0, (slong) e[ATLAS_VAR_Y]);
                fmpq_mul(t, t, u);
            }
            deg = (slong) e[ATLAS_VAR_X];
        }
        fmpq_poly_get_coeff_fmpq(u, r, deg);
        fmpq_add(u, u, t);
        fmpq_poly_set_coeff_fmpq(r, deg, u);
    }
    fmpz_clear(c);
    fmpq_clear(t); fmpq_clear(u);
}

/* value of a polynomial in (a, k) only */
static void spec_ak(fmpq_t v, const fmpz_mpoly_t A, const fmpq_t a0, const fmpq_t k0, const fmpz_mpoly_ctx_t ctx)
{
    fmpq_poly_t r;
    fmpq_poly_init(r);
    spec(r, A, NULL, NULL, a0, k0, ctx);
    fmpq_poly_get_coeff_fmpq(v, r, 0);
    fmpq_poly_clear(r);
}

int atlas_outside_arb(const arb_t x, const arb_t Y, const arb_t a, slong prec)
{
    arb_t t;
    int res = 1;
    arb_init(t);
    for (int s = -1; s <= 1; s += 2)
    {
        if (s < 0)
            arb_sub(t, x, a, prec);
        else
            arb_add(t, x, a, prec);
        arb_sqr(t, t, prec);
        arb_add(t, t, Y, prec);
        arb_sub_ui(t, t, 1, prec);
        if (arb_is_nonpositive(t))
            res = 0;
        else if (!arb_is_positive(t) && res == 1)
            res = -1;
    }
    arb_clear(t);
    return res;
}

/* atlas_outside_arb at the rational a0 */
static int outside(const arb_t x, const arb_t Y, const fmpq_t a0, slong prec)
{
    arb_t a;
    arb_init(a);
    arb_set_fmpq(a, a0, prec);
    int res = atlas_outside_arb(x, Y, a, prec);
    arb_clear(a);
    return res;
}

static void classify(atlas_count_struct *res, const model_arb_t M, const arb_t x, const arb_t y, slong mult, slong prec)
{
    switch (poly_hessian_type(M, x, y, prec))
    {
        case POTENTIAL_SADDLE: res->n_saddle += mult; break;
        case POTENTIAL_MAXIMUM: res->n_max += mult; break;
        case POTENTIAL_MINIMUM: res->n_min += mult; break;
        default: res->n_type_undecided += mult;
    }
}

static int fail(atlas_count_struct *res, int st, const char *why)
{
    res->status = st;
    snprintf(res->reason, sizeof res->reason, "%s", why);
    return st;
}

/* the on-axis part; returns 1 when decided */
static int on_axis(atlas_count_struct *res, const poly_atlas_elim_t E, const fmpq_t a0, const fmpq_t k0,
                   const model_arb_t M, const fmpz_mpoly_ctx_t ctx, slong prec)
{
    fmpq_poly_t l, d, g;
    fmpz_poly_t f;
    int ok = 1;
    fmpq_poly_init(l); fmpq_poly_init(d); fmpq_poly_init(g);
    fmpz_poly_init(f);
    spec(l, E->L5, NULL, NULL, a0, k0, ctx);
    if (fmpq_poly_degree(l) < 1)
    {
        ok = fmpq_poly_is_zero(l) ? 0 : 1;   /* a nonzero constant: no on-axis root */
        if (!ok)
            snprintf(res->reason, sizeof res->reason, "the on-axis carrier vanishes identically at the point");
        goto done;
    }
    fmpq_poly_derivative(d, l);
    fmpq_poly_gcd(g, l, d);
    fmpq_poly_div(l, l, g);
    fmpq_poly_get_numerator(f, l);
    slong n = fmpz_poly_degree(f);
    acb_ptr z = _acb_vec_init(n);
    arb_t Y0, y0;
    arb_init(Y0); arb_init(y0);
    arb_fmpz_poly_complex_roots(z, f, 0, prec);
    for (slong i = 0; i < n && ok; i++)
    {
        if (!acb_is_real(z + i))
            continue;
        int o = outside(acb_realref(z + i), Y0, a0, prec);
        if (o < 0)
        {
            /* exactly at a contact abscissa +-a0 +-1 (rational): on a circle */
            for (int s1 = -1; s1 <= 1 && o < 0; s1 += 2)
                for (int s2 = -1; s2 <= 1 && o < 0; s2 += 2)
                {
                    fmpq_t c, v;
                    arb_t cb;
                    fmpq_init(c); fmpq_init(v); arb_init(cb);
                    fmpq_mul_si(c, a0, s1);
                    fmpq_add_si(c, c, s2);
                    fmpq_poly_evaluate_fmpq(v, l, c);
                    arb_set_fmpq(cb, c, prec);
                    if (fmpq_is_zero(v) && arb_contains(acb_realref(z + i), cb))
                        o = 0;
                    fmpq_clear(c); fmpq_clear(v); arb_clear(cb);
                }
        }
        if (o < 0)
        {
            snprintf(res->reason, sizeof res->reason, "an on-axis root too close to a contact circle");
            ok = 0;
        }
        else if (o == 1)
        {
            res->n_axis++;
            classify(res, M, acb_realref(z + i), y0, 1, prec);
        }
    }
    arb_clear(Y0); arb_clear(y0);
    _acb_vec_clear(z, n);
done:
    fmpq_poly_clear(l); fmpq_poly_clear(d); fmpq_poly_clear(g);
    fmpz_poly_clear(f);
    return ok;
}

/* the fibre over x = r: the exact gcd of P0(r, Y) and G0(r, Y) has exactly
   ngen distinct roots (those of the generic fibre, all spurious) */
static int fibre_generic(const poly_atlas_system_t S, const fmpq_t r, const fmpq_t a0, const fmpq_t k0, slong ngen)
{
    fmpq_poly_t p, g, d, h;
    fmpq_poly_init(p); fmpq_poly_init(g); fmpq_poly_init(d); fmpq_poly_init(h);
    spec(p, S->P, r, NULL, a0, k0, S->ctx);
    spec(g, S->G, r, NULL, a0, k0, S->ctx);
    fmpq_poly_gcd(h, p, g);
    fmpq_poly_derivative(d, h);
    fmpq_poly_gcd(d, h, d);
    int ok = !fmpq_poly_is_zero(h) && fmpq_poly_degree(h) - fmpq_poly_degree(d) == ngen;
    fmpq_poly_clear(p); fmpq_poly_clear(g); fmpq_poly_clear(d); fmpq_poly_clear(h);
    return ok;
}

static int count_prec(atlas_count_struct *res, const poly_atlas_system_t S, const poly_atlas_elim_t E, const fmpq_t a0,
                      const fmpq_t k0, slong prec)
{
    const fmpz_mpoly_ctx_struct *ctx = S->ctx;
    foilx_params_t p;
    model_arb_t M;
    fmpq_poly_t q, t;
    fmpq_t w, u0, v0, c, disc, r;
    int ok = 1;
    memset(res, 0, sizeof *res);
    res->status = ATLAS_UNDECIDED;
    foilx_params_init(p);
    fmpq_set(p->a, a0);
    fmpq_one(p->q1);
    fmpq_set(p->q2, k0);
    fmpq_one(p->R);
    model_arb_init(M, p, prec);
    fmpq_poly_init(q); fmpq_poly_init(t);
    fmpq_init(w); fmpq_init(u0); fmpq_init(v0); fmpq_init(c); fmpq_init(disc); fmpq_init(r);
    if (!on_axis(res, E, a0, k0, M, ctx, prec))
    {
        ok = 0;
        goto done;
    }
    /* the conditions under which the generic factorisation specialises */
    spec_ak(w, E->W, a0, k0, ctx);
    spec(q, E->Q, NULL, NULL, a0, k0, ctx);
    if (fmpq_is_zero(w) || fmpq_poly_degree(q) != 2)
    {
        snprintf(res->reason, sizeof res->reason, "on a special line (W = 0 or deg Q < 2: k in {0, -1, 1})");
        ok = 0;
        goto done;
    }
    fmpq_t q0, q1, q2;
    fmpq_init(q0); fmpq_init(q1); fmpq_init(q2);
    fmpq_poly_get_coeff_fmpq(q0, q, 0);
    fmpq_poly_get_coeff_fmpq(q1, q, 1);
    fmpq_poly_get_coeff_fmpq(q2, q, 2);
    fmpq_mul(disc, q1, q1);
    fmpq_mul(c, q0, q2);
    fmpq_mul_si(c, c, 4);
    fmpq_sub(disc, disc, c);
    if (fmpq_is_zero(disc))
    {
        snprintf(res->reason, sizeof res->reason, "Q has a double root: on the fold curve");
        ok = 0;
    }
    /* the linear factors of Res_Y(P, G): their roots are no roots of Q, and
       their fibres are the generic ones */
    for (slong i = 0; i < E->nS && ok; i++)
    {
        const poly_atlas_factor_struct *fs = E->fS + i;
        if (fmpz_mpoly_degree_si(fs->f, ATLAS_VAR_X, ctx) != 1)
            continue;
        spec(t, fs->f, NULL, NULL, a0, k0, ctx);
        if (fmpq_poly_degree(t) != 1)
        {
            snprintf(res->reason, sizeof res->reason, "a linear factor of Res_Y(P, G) degenerates at the point");
            ok = 0;
            break;
        }
        fmpq_poly_get_coeff_fmpq(r, t, 0);
        fmpq_poly_get_coeff_fmpq(c, t, 1);
        fmpq_div(r, r, c);
        fmpq_neg(r, r);
        fmpq_poly_evaluate_fmpq(c, q, r);
        if (fmpq_is_zero(c) || !fibre_generic(S, r, a0, k0, fs->nfibre))
        {
            snprintf(res->reason, sizeof res->reason, "the fibre over a spurious abscissa is not generic at the point");
            ok = 0;
        }
    }
    if (!ok || fmpq_sgn(disc) < 0)
    {
        fmpq_clear(q0); fmpq_clear(q1); fmpq_clear(q2);
        goto done;   /* disc < 0: no real off-axis solution */
    }
    /* the two real roots x = (-q1 +- sqrt(disc)) / (2 q2) and y^2 = (U0 + V0 x)/W */
    spec_ak(u0, E->U0, a0, k0, ctx);
    spec_ak(v0, E->V0, a0, k0, ctx);
    {
        arb_t sq, x, Y, y, b, lc;
        fmpq_poly_t lp, lg;
        arb_init(sq); arb_init(x); arb_init(Y); arb_init(y); arb_init(b); arb_init(lc);
        fmpq_poly_init(lp); fmpq_poly_init(lg);
        /* leading coefficients in Y of P and G, as polynomials in x at the point */
        fmpz_mpoly_t C;
        fmpz_mpoly_init(C, ctx);
        slong vy = ATLAS_VAR_Y;
        ulong ey = (ulong) fmpz_mpoly_degree_si(S->P, ATLAS_VAR_Y, ctx);
        fmpz_mpoly_get_coeff_vars_ui(C, S->P, &vy, &ey, 1, ctx);
        spec(lp, C, NULL, NULL, a0, k0, ctx);
        ey = (ulong) fmpz_mpoly_degree_si(S->G, ATLAS_VAR_Y, ctx);
        fmpz_mpoly_get_coeff_vars_ui(C, S->G, &vy, &ey, 1, ctx);
        spec(lg, C, NULL, NULL, a0, k0, ctx);
        fmpz_mpoly_clear(C, ctx);
        if (fmpq_poly_is_zero(lp) || fmpq_poly_is_zero(lg))
        {
            snprintf(res->reason, sizeof res->reason, "a leading coefficient in y^2 vanishes identically at the point");
            ok = 0;
        }
        arb_set_fmpq(sq, disc, prec);
        arb_sqrt(sq, sq, prec);
        for (int s = -1; s <= 1 && ok; s += 2)
        {
            arb_set_fmpq(b, q1, prec);
            arb_neg(b, b);
            if (s < 0)
                arb_sub(x, b, sq, prec);
            else
                arb_add(x, b, sq, prec);
            arb_set_fmpq(b, q2, prec);
            arb_mul_2exp_si(b, b, 1);
            arb_div(x, x, b, prec);
            /* no solution at infinity in Y over x: lc_Y(P) or lc_Y(G) nonzero */
            fmpz_poly_t fz;
            fmpz_poly_init(fz);
            fmpq_poly_get_numerator(fz, lp);
            arb_fmpz_poly_evaluate_arb(lc, fz, x, prec);
            int lpz = arb_contains_zero(lc);
            fmpq_poly_get_numerator(fz, lg);
            arb_fmpz_poly_evaluate_arb(lc, fz, x, prec);
            fmpz_poly_clear(fz);
            if (lpz && arb_contains_zero(lc))
            {
                snprintf(res->reason, sizeof res->reason, "the leading coefficients in y^2 may vanish over a root of Q");
                ok = 0;
                break;
            }
            arb_set_fmpq(b, v0, prec);
            arb_mul(Y, b, x, prec);
            arb_set_fmpq(b, u0, prec);
            arb_add(Y, Y, b, prec);
            arb_set_fmpq(b, w, prec);
            arb_div(Y, Y, b, prec);
            if (arb_is_nonpositive(Y))
                continue;   /* y^2 <= 0 (y^2 = 0 exactly is decided below) */
            if (!arb_is_positive(Y))
            {
                /* y^2 = 0 exactly: Res_x(Q, U0 + V0 x) = 0 at the point (a pitchfork on y = 0) */
                fmpq_t yv;
                fmpq_init(yv);
                /* U0 + V0 x = 0 at x = -u0/v0, a root of Q? */
                int zero = 0;
                if (!fmpq_is_zero(v0))
                {
                    fmpq_div(yv, u0, v0);
                    fmpq_neg(yv, yv);
                    fmpq_poly_evaluate_fmpq(c, q, yv);
                    arb_set_fmpq(b, yv, prec);
                    zero = fmpq_is_zero(c) && arb_contains(x, b);
                }
                fmpq_clear(yv);
                if (zero)
                    continue;
                snprintf(res->reason, sizeof res->reason, "the sign of y^2 of an off-axis solution is not decided");
                ok = 0;
                break;
            }
            int o = outside(x, Y, a0, prec);
            if (o < 0)
            {
                snprintf(res->reason, sizeof res->reason, "an off-axis solution too close to a contact circle");
                ok = 0;
                break;
            }
            if (o == 0)
                continue;
            arb_sqrt(y, Y, prec);
            res->n_off += 2;
            classify(res, M, x, y, 2, prec);
        }
        arb_clear(sq); arb_clear(x); arb_clear(Y); arb_clear(y); arb_clear(b); arb_clear(lc);
        fmpq_poly_clear(lp); fmpq_poly_clear(lg);
    }
    fmpq_clear(q0); fmpq_clear(q1); fmpq_clear(q2);
done:
    if (ok)
        res->status = ATLAS_OK;
    model_arb_clear(M);
    foilx_params_clear(p);
    fmpq_poly_clear(q); fmpq_poly_clear(t);
    fmpq_clear(w); fmpq_clear(u0); fmpq_clear(v0); fmpq_clear(c); fmpq_clear(disc); fmpq_clear(r);
    return ok;
}

int atlas_count_closed(atlas_count_struct *res, const poly_atlas_system_t S, const poly_atlas_elim_t E,
                       const fmpq_t a0, const fmpq_t k0)
{
    if (fmpq_sgn(a0) <= 0 || !E->ok || !S->ok)
    {
        memset(res, 0, sizeof *res);
        return fail(res, ATLAS_ERROR, fmpq_sgn(a0) <= 0 ? "a must be positive" : "the elimination was not proven");
    }
    if (fmpq_is_zero(k0) || fmpq_is_one(k0) || fmpq_cmp_si(k0, -1) == 0)
    {
        memset(res, 0, sizeof *res);
        return fail(res, ATLAS_UNDECIDED, "k in {0, -1, 1}: a special line (the closed form degenerates)");
    }
    for (slong prec = 64; prec <= 1024; prec *= 2)
        if (count_prec(res, S, E, a0, k0, prec) || strstr(res->reason, "special") || strstr(res->reason, "fold")
            || strstr(res->reason, "fibre") || strstr(res->reason, "identically"))
            break;
    return res->status;
}
