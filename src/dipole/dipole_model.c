/* The dipole model derived from (1.4) with exact multivariate polynomials
   (FLINT fmpq_mpoly in x, y, a), and its floating-point evaluators. */
#include <math.h>
#include <string.h>
#include <flint/fmpq_mpoly.h>
#include "dipole.h"

/* The derivation; see dipole.h. Every identity used is checked exactly. */
static int derive(dipole_t D)
{
    fmpq_mpoly_ctx_t ctx;
    fmpq_mpoly_t x, y, a, D1, D2, r2, R2, A, B, E, a2, Q, P, t, Pl;
    fmpq_t R2q, zero;
    int ok = 1;
    fmpq_mpoly_ctx_init(ctx, 3, ORD_LEX);
    fmpq_mpoly_init(x, ctx); fmpq_mpoly_init(y, ctx); fmpq_mpoly_init(a, ctx);
    fmpq_mpoly_init(D1, ctx); fmpq_mpoly_init(D2, ctx); fmpq_mpoly_init(r2, ctx);
    fmpq_mpoly_init(R2, ctx); fmpq_mpoly_init(A, ctx); fmpq_mpoly_init(B, ctx);
    fmpq_mpoly_init(E, ctx); fmpq_mpoly_init(a2, ctx); fmpq_mpoly_init(Q, ctx);
    fmpq_mpoly_init(P, ctx); fmpq_mpoly_init(t, ctx); fmpq_mpoly_init(Pl, ctx);
    fmpq_init(R2q); fmpq_init(zero);
    fmpq_mpoly_gen(x, 0, ctx);
    fmpq_mpoly_gen(y, 1, ctx);
    fmpq_mpoly_gen(a, 2, ctx);
    fmpq_mul(R2q, D->R, D->R);
    fmpq_mpoly_set_fmpq(R2, R2q, ctx);

    /* D1 = (x + a)^2 + y^2, D2 = (x - a)^2 + y^2, r2 = x^2 + y^2: the
       squared distances in (1.4) */
    fmpq_mpoly_add(t, x, a, ctx); fmpq_mpoly_mul(D1, t, t, ctx);
    fmpq_mpoly_mul(E, y, y, ctx); fmpq_mpoly_add(D1, D1, E, ctx);
    fmpq_mpoly_sub(t, x, a, ctx); fmpq_mpoly_mul(D2, t, t, ctx); fmpq_mpoly_add(D2, D2, E, ctx);
    fmpq_mpoly_mul(r2, x, x, ctx); fmpq_mpoly_add(r2, r2, E, ctx);
    fmpq_mpoly_mul(a2, a, a, ctx);

    /* log(1 - R^2/D1) + log(1 - R^2/D2) - log(1 + (R^4 - 2R^2(r2 - a^2))/(D1 D2))
       = log(A/B) with A = (D1 - R^2)(D2 - R^2), B = D1 D2 + R^4 - 2R^2(r2 - a^2):
       the q1^2, q2^2 and q1 q2 = -q1^2 terms of (1.4) at q1 = -q2. */
    fmpq_mpoly_sub(t, D1, R2, ctx);
    fmpq_mpoly_sub(E, D2, R2, ctx);
    fmpq_mpoly_mul(A, t, E, ctx);
    fmpq_mpoly_mul(B, D1, D2, ctx);
    fmpq_mpoly_mul(t, R2, R2, ctx);
    fmpq_mpoly_add(B, B, t, ctx);
    fmpq_mpoly_sub(t, r2, a2, ctx);
    fmpq_mpoly_mul(t, t, R2, ctx);
    fmpq_mpoly_scalar_mul_si(t, t, 2, ctx);
    fmpq_mpoly_sub(B, B, t, ctx);

    /* A - B = kappa0 a^2 with kappa0 constant: then log(A/B) = log(1 + kappa0 a^2/B)
       and (M^2/4a^2) log(1 + kappa0 a^2 / B) -> (M^2/4) kappa0 / B(a = 0). */
    fmpq_mpoly_sub(E, A, B, ctx);
    if (!fmpq_mpoly_divides(Q, E, a2, ctx) || !fmpq_mpoly_is_fmpq(Q, ctx))
        ok = 0;
    else
    {
        fmpq_t k0;
        fmpq_init(k0);
        fmpq_mpoly_get_fmpq(k0, Q, ctx);
        fmpq_mul(D->kappa, D->M, D->M);
        fmpq_mul(D->kappa, D->kappa, k0);
        fmpq_div_2exp(D->kappa, D->kappa, 2);
        ok = !fmpq_is_zero(k0);
        fmpq_clear(k0);
    }
    /* P = B(a = 0), radial: P(x, y) = p(x^2 + y^2) */
    fmpq_mpoly_evaluate_one_fmpq(P, B, 2, zero, ctx);
    fmpq_mpoly_evaluate_one_fmpq(t, P, 1, zero, ctx);
    fmpq_poly_t px;
    fmpq_poly_init(px);
    if (ok && fmpq_mpoly_get_fmpq_poly(px, t, 0, ctx))
    {
        fmpq_poly_zero(D->p);
        for (slong i = 0; i < fmpq_poly_length(px); i++)
        {
            fmpq_t c;
            fmpq_init(c);
            fmpq_poly_get_coeff_fmpq(c, px, i);
            if (i % 2 == 1 && !fmpq_is_zero(c))
                ok = 0;
            if (i % 2 == 0)
                fmpq_poly_set_coeff_fmpq(D->p, i / 2, c);
            fmpq_clear(c);
        }
        /* check P == p(r2) */
        fmpq_mpoly_zero(Pl, ctx);
        for (slong i = fmpq_poly_degree(D->p); i >= 0; i--)
        {
            fmpq_t c;
            fmpq_init(c);
            fmpq_poly_get_coeff_fmpq(c, D->p, i);
            fmpq_mpoly_mul(Pl, Pl, r2, ctx);
            fmpq_mpoly_add_fmpq(Pl, Pl, c, ctx);
            fmpq_clear(c);
        }
        ok = ok && fmpq_mpoly_equal(Pl, P, ctx);
    }
    else
        ok = 0;
    fmpq_poly_clear(px);

    /* Fixed points of (3.3): p_r' = k^2/(mu r^3) - dU/dr = 0 with
       U = c kappa / p(l), l = r^2, dU/dr = -2 c kappa r p'(l)/p(l)^2; times
       mu r^3 p^2: k^2 p^2 + 2 c kappa mu l^2 p' = 0. Remove g = gcd(p^2, p'). */
    if (ok)
    {
        fmpq_poly_t p2, dp, l2dp, rem;
        fmpq_poly_init(p2); fmpq_poly_init(dp); fmpq_poly_init(l2dp); fmpq_poly_init(rem);
        fmpq_poly_mul(p2, D->p, D->p);
        fmpq_poly_derivative(dp, D->p);
        fmpq_poly_gcd(D->g, p2, dp);
        fmpq_poly_shift_left(l2dp, dp, 2);
        fmpq_poly_divrem(D->A3, rem, p2, D->g);
        ok = fmpq_poly_is_zero(rem);
        fmpq_poly_divrem(D->B3, rem, l2dp, D->g);
        ok = ok && fmpq_poly_is_zero(rem);
        fmpq_poly_clear(p2); fmpq_poly_clear(dp); fmpq_poly_clear(l2dp); fmpq_poly_clear(rem);
    }

    fmpq_mpoly_clear(x, ctx); fmpq_mpoly_clear(y, ctx); fmpq_mpoly_clear(a, ctx);
    fmpq_mpoly_clear(D1, ctx); fmpq_mpoly_clear(D2, ctx); fmpq_mpoly_clear(r2, ctx);
    fmpq_mpoly_clear(R2, ctx); fmpq_mpoly_clear(A, ctx); fmpq_mpoly_clear(B, ctx);
    fmpq_mpoly_clear(E, ctx); fmpq_mpoly_clear(a2, ctx); fmpq_mpoly_clear(Q, ctx);
    fmpq_mpoly_clear(P, ctx); fmpq_mpoly_clear(t, ctx); fmpq_mpoly_clear(Pl, ctx);
    fmpq_clear(R2q); fmpq_clear(zero);
    fmpq_mpoly_ctx_clear(ctx);
    return ok;
}

int dipole_init(dipole_t D, const fmpq_t M, const fmpq_t R, const fmpq_t rho, const fmpq_t m)
{
    fmpq_init(D->M); fmpq_init(D->R); fmpq_init(D->rho); fmpq_init(D->m); fmpq_init(D->kappa);
    fmpq_poly_init(D->p); fmpq_poly_init(D->A3); fmpq_poly_init(D->B3); fmpq_poly_init(D->g);
    fmpq_set(D->M, M); fmpq_set(D->R, R); fmpq_set(D->rho, rho); fmpq_set(D->m, m);
    D->derived = derive(D) && fmpq_poly_length(D->p) <= 8;
    D->dM = fmpq_get_d(M);
    D->dR = fmpq_get_d(R);
    D->drho = fmpq_get_d(rho);
    D->dm = fmpq_get_d(m);
    D->dmu = D->dm + D->drho * M_PI * D->dR * D->dR;
    D->dc = D->drho / (4 * M_PI);
    D->dkappa = fmpq_get_d(D->kappa);
    D->plen = D->derived ? fmpq_poly_length(D->p) : 0;
    /* store p in powers of (l - R^2): accurate near the contact circle */
    fmpq_poly_t sh, lin;
    fmpq_t R2;
    fmpq_poly_init(sh); fmpq_poly_init(lin); fmpq_init(R2);
    fmpq_mul(R2, R, R);
    fmpq_poly_set_coeff_fmpq(lin, 0, R2);
    fmpq_poly_set_coeff_si(lin, 1, 1);
    fmpq_poly_compose(sh, D->p, lin);
    D->dR2 = fmpq_get_d(R2);
    for (slong i = 0; i < 8; i++)
    {
        fmpq_t c;
        fmpq_init(c);
        if (i < D->plen)
            fmpq_poly_get_coeff_fmpq(c, sh, i);
        D->dp[i] = fmpq_get_d(c);
        fmpq_clear(c);
    }
    fmpq_poly_clear(sh); fmpq_poly_clear(lin); fmpq_clear(R2);
    return D->derived;
}

void dipole_clear(dipole_t D)
{
    fmpq_clear(D->M); fmpq_clear(D->R); fmpq_clear(D->rho); fmpq_clear(D->m); fmpq_clear(D->kappa);
    fmpq_poly_clear(D->p); fmpq_poly_clear(D->A3); fmpq_poly_clear(D->B3); fmpq_poly_clear(D->g);
}

/* p(l) and p'(l) by Horner in t = l - R^2 */
static void p_eval(double *v, double *dv, const dipole_t D, double x, double y)
{
    double s = 0, ds = 0, l = (x - D->dR) * (x + D->dR) + y * y;
    for (slong i = D->plen - 1; i >= 0; i--)
    {
        ds = ds * l + s;
        s = s * l + D->dp[i];
    }
    *v = s;
    *dv = ds;
}

double dipole_d_U(const dipole_t D, double x, double y)
{
    double v, dv;
    p_eval(&v, &dv, D, x, y);
    return D->dc * D->dkappa / v;
}

void dipole_d_grad(double *g, const dipole_t D, double x, double y)
{
    double v, dv;
    p_eval(&v, &dv, D, x, y);
    /* U = c kappa / p(l): dU/dx = -c kappa p'(l) 2x / p(l)^2 */
    double f = -D->dc * D->dkappa * dv / (v * v);
    g[0] = 2 * x * f;
    g[1] = 2 * y * f;
}

void dipole_d_rhs(double *ds, const dipole_t D, const double *s)
{
    double g[2];
    dipole_d_grad(g, D, s[0], s[1]);
    ds[0] = s[2] / D->dmu;
    ds[1] = s[3] / D->dmu;
    ds[2] = -g[0];
    ds[3] = -g[1];
}

double dipole_d_hamiltonian(const dipole_t D, const double *s)
{
    return (s[2] * s[2] + s[3] * s[3]) / (2 * D->dmu) + dipole_d_U(D, s[0], s[1]);
}

double dipole_d_K(const double *s)
{
    return s[0] * s[3] - s[1] * s[2];
}

void dipole_d_reduced_rhs(double *dz, const dipole_t D, double k, const double *z)
{
    double r = z[0], g[2];
    dipole_d_grad(g, D, r, 0.0);   /* dU/dr = dU/dx on the ray y = 0 */
    dz[0] = z[1] / D->dmu;
    dz[1] = k * k / (D->dmu * r * r * r) - g[0];
}
