/* Certified circular orbits of the dipole model: the cubics (3.4), (3.5),
   the proof that (3.5) has one real root and that it is positive, the
   enclosure of the root and the type of the fixed point of (3.3). */
#include <string.h>
#include "dipole.h"

const char *dipole_orbit_type_name(dipole_orbit_type t)
{
    return t == DIPOLE_TYPE_SADDLE ? "saddle (unstable)" : t == DIPOLE_TYPE_CENTER ? "center" : "undecided";
}

void dipole_orbit_init(dipole_orbit_t o)
{
    memset(o, 0, sizeof *o);
    arb_init(o->s); arb_init(o->l); arb_init(o->r); arb_init(o->disc); arb_init(o->prod);
    arb_init(o->W2); arb_init(o->lambda); arb_init(o->omega);
    o->status = DIPOLE_ORBIT_UNDECIDED;
    o->type = DIPOLE_TYPE_UNDECIDED;
}

void dipole_orbit_clear(dipole_orbit_t o)
{
    arb_clear(o->s); arb_clear(o->l); arb_clear(o->r); arb_clear(o->disc); arb_clear(o->prod);
    arb_clear(o->W2); arb_clear(o->lambda); arb_clear(o->omega);
}

static void arb_mul_q(arb_t res, const arb_t x, const fmpq_t q, slong prec)
{
    arb_t t;
    arb_init(t);
    arb_set_fmpq(t, q, prec);
    arb_mul(res, x, t, prec);
    arb_clear(t);
}

static void arb_add_q(arb_t res, const arb_t x, const fmpq_t q, slong prec)
{
    arb_t t;
    arb_init(t);
    arb_set_fmpq(t, q, prec);
    arb_add(res, x, t, prec);
    arb_clear(t);
}

/* mu = m + rho pi R^2 and c = rho/(4 pi) as balls */
static void mu_c(arb_t mu, arb_t c, const dipole_t D, slong prec)
{
    arb_t t;
    arb_init(t);
    arb_const_pi(t, prec);
    arb_mul_q(mu, t, D->rho, prec);
    arb_mul_q(mu, mu, D->R, prec);
    arb_mul_q(mu, mu, D->R, prec);
    arb_add_q(mu, mu, D->m, prec);
    arb_mul_ui(t, t, 4, prec);
    arb_set_fmpq(c, D->rho, prec);
    arb_div(c, c, t, prec);
    arb_clear(t);
}

int dipole_arb_lcubic(arb_poly_t L, const dipole_t D, const fmpq_t k, slong prec)
{
    if (fmpq_is_zero(k) || !D->derived)
        return 0;
    arb_t mu, c, gamma, k2, lead;
    arb_poly_t A, B;
    arb_init(mu); arb_init(c); arb_init(gamma); arb_init(k2); arb_init(lead);
    arb_poly_init(A); arb_poly_init(B);
    mu_c(mu, c, D, prec);
    /* gamma = 2 c kappa mu */
    arb_mul(gamma, c, mu, prec);
    arb_mul_q(gamma, gamma, D->kappa, prec);
    arb_mul_2exp_si(gamma, gamma, 1);
    arb_set_fmpq(k2, k, prec);
    arb_sqr(k2, k2, prec);
    arb_poly_set_fmpq_poly(A, D->A3, prec);
    arb_poly_set_fmpq_poly(B, D->B3, prec);
    arb_poly_scalar_mul(A, A, k2, prec);
    arb_poly_scalar_mul(B, B, gamma, prec);
    arb_poly_add(L, A, B, prec);
    arb_set(lead, L->coeffs + arb_poly_degree(L));
    int ok = arb_poly_degree(L) == 3 && !arb_contains_zero(lead);
    if (ok)
    {
        arb_inv(lead, lead, prec);
        arb_poly_scalar_mul(L, L, lead, prec);
        arb_one(L->coeffs + 3);   /* exactly monic */
    }
    arb_clear(mu); arb_clear(c); arb_clear(gamma); arb_clear(k2); arb_clear(lead);
    arb_poly_clear(A); arb_poly_clear(B);
    return ok;
}

int dipole_arb_scubic(arb_poly_t S, const dipole_t D, const fmpq_t k, slong prec)
{
    arb_t R2;
    if (!dipole_arb_lcubic(S, D, k, prec))
        return 0;
    arb_init(R2);
    arb_set_fmpq(R2, D->R, prec);
    arb_sqr(R2, R2, prec);
    arb_poly_taylor_shift(S, S, R2, prec);   /* l = s + R^2 */
    arb_clear(R2);
    return 1;
}

/* Discriminant of the monic cubic s^3 + b s^2 + c s + d. */
static void cubic_disc(arb_t res, const arb_poly_t S, slong prec)
{
    const arb_struct *d = S->coeffs, *c = S->coeffs + 1, *b = S->coeffs + 2;
    arb_t t, u;
    arb_init(t); arb_init(u);
    /* 18 b c d - 4 b^3 d + b^2 c^2 - 4 c^3 - 27 d^2 */
    arb_mul(t, b, c, prec); arb_mul(t, t, d, prec); arb_mul_ui(res, t, 18, prec);
    arb_pow_ui(t, b, 3, prec); arb_mul(t, t, d, prec); arb_mul_ui(t, t, 4, prec); arb_sub(res, res, t, prec);
    arb_mul(t, b, c, prec); arb_sqr(t, t, prec); arb_add(res, res, t, prec);
    arb_pow_ui(t, c, 3, prec); arb_mul_ui(t, t, 4, prec); arb_sub(res, res, t, prec);
    arb_sqr(t, d, prec); arb_mul_ui(t, t, 27, prec); arb_sub(res, res, t, prec);
    arb_clear(t); arb_clear(u);
}

/* Number of sign changes of the exact coefficients, -1 if there is a zero
   polynomial. */
static slong sign_changes(const fmpq_poly_t f)
{
    slong n = 0;
    int last = 0;
    if (fmpq_poly_is_zero(f))
        return -1;
    for (slong i = 0; i < fmpq_poly_length(f); i++)
    {
        int s = fmpz_sgn(fmpq_poly_numref(f) + i);
        if (s != 0)
        {
            if (last != 0 && s != last)
                n++;
            last = s;
        }
    }
    return n;
}

/* W(r) = k^2/(2 mu r^2) + c kappa / p(r^2) as a Taylor series in r + e to
   length 3; returns W'(r) and W''(r). */
static void effective_derivs(arb_t W1, arb_t W2, const dipole_t D, const fmpq_t k, const arb_t r, slong prec)
{
    arb_t mu, c, t;
    arb_poly_t re, l, p, q, w;
    arb_init(mu); arb_init(c); arb_init(t);
    arb_poly_init(re); arb_poly_init(l); arb_poly_init(p); arb_poly_init(q); arb_poly_init(w);
    mu_c(mu, c, D, prec);
    arb_poly_set_coeff_arb(re, 0, r);
    arb_poly_set_coeff_si(re, 1, 1);
    arb_poly_mullow(l, re, re, 3, prec);              /* l = (r + e)^2 */
    arb_poly_set_fmpq_poly(p, D->p, prec);
    arb_poly_taylor_shift(p, p, l->coeffs, prec);     /* p(r^2 + h) */
    arb_poly_set(q, l);
    arb_zero(q->coeffs);                              /* h = l - r^2 */
    arb_poly_compose_series(q, p, q, 3, prec);        /* p(l) */
    arb_poly_inv_series(q, q, 3, prec);
    arb_mul_q(t, c, D->kappa, prec);
    arb_poly_scalar_mul(q, q, t, prec);               /* c kappa / p(l) */
    arb_poly_inv_series(w, l, 3, prec);               /* 1/(r + e)^2 */
    arb_set_fmpq(t, k, prec);
    arb_sqr(t, t, prec);
    arb_div(t, t, mu, prec);
    arb_mul_2exp_si(t, t, -1);
    arb_poly_scalar_mul(w, w, t, prec);
    arb_poly_add(w, w, q, prec);
    arb_poly_get_coeff_arb(W1, w, 1);
    arb_poly_get_coeff_arb(W2, w, 2);
    arb_mul_2exp_si(W2, W2, 1);
    arb_clear(mu); arb_clear(c); arb_clear(t);
    arb_poly_clear(re); arb_poly_clear(l); arb_poly_clear(p); arb_poly_clear(q); arb_poly_clear(w);
}

static int orbit_at_prec(dipole_orbit_t o, const dipole_t D, const fmpq_t k, slong bits, slong prec)
{
    arb_poly_t S;
    arb_t lo, hi, mid, v, t;
    int ok = 0;
    arb_poly_init(S);
    arb_init(lo); arb_init(hi); arb_init(mid); arb_init(v); arb_init(t);
    if (!dipole_arb_scubic(S, D, k, prec))
    {
        snprintf(o->reason, sizeof o->reason, "leading coefficient of (3.4) not certified nonzero");
        goto done;
    }
    cubic_disc(o->disc, S, prec);
    arb_neg(o->prod, S->coeffs);
    if (!arb_is_negative(o->disc))
    {
        snprintf(o->reason, sizeof o->reason, "sign of the discriminant of (3.5) not decided");
        goto done;
    }
    if (!arb_is_positive(o->prod))
    {
        snprintf(o->reason, sizeof o->reason, "sign of the product of the roots of (3.5) not decided");
        goto done;
    }
    /* S(0) = -prod < 0; S(hi) > 0 at the Cauchy bound 1 + max |coefficient| */
    arb_zero(lo);
    arb_one(hi);
    for (int i = 0; i < 3; i++)
    {
        arb_abs(t, S->coeffs + i);
        arb_max(v, hi, t, prec);
        arb_swap(v, hi);
    }
    arb_add_ui(hi, hi, 1, prec);
    arb_set_arf(t, arb_midref(hi));
    arb_add_ui(hi, t, 1, prec);
    arb_set_arf(hi, arb_midref(hi));
    arb_poly_evaluate(v, S, hi, prec);
    if (!arb_is_positive(v))
    {
        snprintf(o->reason, sizeof o->reason, "sign of (3.5) at the root bound not decided");
        goto done;
    }
    /* bisection with exact dyadic end points and certified signs */
    for (slong it = 0; it < bits + 64; it++)
    {
        arb_add(mid, lo, hi, prec);
        arb_mul_2exp_si(mid, mid, -1);
        arb_set_arf(mid, arb_midref(mid));
        arb_poly_evaluate(v, S, mid, prec);
        if (arb_is_positive(v))
            arb_swap(hi, mid);
        else if (arb_is_negative(v))
            arb_swap(lo, mid);
        else
            break;   /* mid is within rounding of the root: [lo, hi] still encloses it */
        arb_sub(t, hi, lo, prec);
        arb_div(t, t, hi, prec);
        if (arf_cmpabs_2exp_si(arb_midref(t), -bits) < 0)
            break;
    }
    arb_union(o->s, lo, hi, prec);
    arb_set_fmpq(t, D->R, prec);
    arb_sqr(t, t, prec);
    arb_add(o->l, o->s, t, prec);
    arb_sqrt(o->r, o->l, prec);
    /* the fixed point of (3.3): W'(r) = 0, its type from the sign of W''(r) */
    effective_derivs(v, o->W2, D, k, o->r, prec);
    if (!arb_contains_zero(v))
    {
        snprintf(o->reason, sizeof o->reason, "W'(r) at the root of (3.5) does not contain 0 (derivation error)");
        goto done;
    }
    arb_t mu, c;
    arb_init(mu); arb_init(c);
    mu_c(mu, c, D, prec);
    arb_div(t, o->W2, mu, prec);
    arb_neg(t, t);
    if (arb_is_positive(t))
    {
        o->type = DIPOLE_TYPE_SADDLE;
        arb_sqrt(o->lambda, t, prec);
    }
    else if (arb_is_negative(t))
    {
        o->type = DIPOLE_TYPE_CENTER;
        arb_neg(t, t);
        arb_sqrt(o->lambda, t, prec);   /* eigenvalues +-i lambda */
    }
    arb_set_fmpq(o->omega, k, prec);
    arb_div(o->omega, o->omega, mu, prec);
    arb_div(o->omega, o->omega, o->l, prec);
    arb_clear(mu); arb_clear(c);
    if (o->type == DIPOLE_TYPE_UNDECIDED)
    {
        snprintf(o->reason, sizeof o->reason, "sign of W''(r) not decided");
        goto done;
    }
    ok = arb_rel_accuracy_bits(o->r) >= bits - 4 || prec >= 8 * bits + 512;
    if (!ok)
        snprintf(o->reason, sizeof o->reason, "enclosure of r wider than requested");
done:
    arb_poly_clear(S);
    arb_clear(lo); arb_clear(hi); arb_clear(mid); arb_clear(v); arb_clear(t);
    return ok;
}

int dipole_arb_orbit(dipole_orbit_t o, const dipole_t D, const fmpq_t k, slong bits, slong prec_max)
{
    o->reason[0] = '\0';
    if (!D->derived)
    {
        o->status = DIPOLE_ORBIT_UNDECIDED;
        snprintf(o->reason, sizeof o->reason, "the dipole model could not be derived");
        return o->status;
    }
    if (fmpq_is_zero(k))
    {
        /* k^2 A3 vanishes: the fixed points solve gamma B3(l) = 0 (gamma != 0
           for M != 0), or g(l) = 0 (the contact circle, r = R). B3(s + R^2)
           with all coefficients of one sign has no root s >= 0 (Descartes),
           so no fixed point has r > R. */
        fmpq_poly_t sh, lin;
        fmpq_t R2;
        fmpq_poly_init(sh); fmpq_poly_init(lin); fmpq_init(R2);
        fmpq_mul(R2, D->R, D->R);
        fmpq_poly_set_coeff_fmpq(lin, 0, R2);
        fmpq_poly_set_coeff_si(lin, 1, 1);
        fmpq_poly_compose(sh, D->B3, lin);
        int nochange = sign_changes(sh) == 0 && !fmpz_is_zero(fmpq_poly_numref(sh));
        o->status = nochange && !fmpq_is_zero(D->M) ? DIPOLE_ORBIT_NONE : DIPOLE_ORBIT_UNDECIDED;
        snprintf(o->reason, sizeof o->reason, "%s",
                 o->status == DIPOLE_ORBIT_NONE
                     ? "k = 0: the fixed-point equation reduces to l^2 p'(l)/g(l) = 0, no root with r > R (Descartes)"
                     : "k = 0: could not exclude roots with r > R");
        fmpq_poly_clear(sh); fmpq_poly_clear(lin); fmpq_clear(R2);
        return o->status;
    }
    for (slong prec = bits + 64; ; prec *= 2)
    {
        o->type = DIPOLE_TYPE_UNDECIDED;
        o->prec = prec;
        if (orbit_at_prec(o, D, k, bits, prec))
        {
            o->status = DIPOLE_ORBIT_CERTIFIED;
            o->reason[0] = '\0';
            return o->status;
        }
        if (2 * prec > prec_max)
            break;
    }
    o->status = DIPOLE_ORBIT_UNDECIDED;
    return o->status;
}
