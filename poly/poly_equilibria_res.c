/* The two resultants of the cleared system from the ones computed at build
   time with a and k = q2/q1 symbolic (R = 1, q1 = 1; poly_system_data.h),
   instead of a resultant per parameter set (notes/poly.md, section 3).

   Why it is exact. U depends on the parameters only through a/R and k up to
   scaling (the numerators are homogeneous in (x, y, a, R) and in (q1, q2)):
   with P', G' the embedded cleared numerators, the set's P, G should be
   constants times P'(x/R, Y/R^2, a/R, k), G'(...). That is checked here
   exactly (the specialised P', G' made primitive equal the set's P, G up to
   sign) together with the degrees in x and in Y (equal to those over
   Q(a, k)). Then the Sylvester matrices specialise, so Res_Y(P, G)(x) is a
   nonzero constant times ResY'(x/R, a/R, k) and Res_x(P, G)(Y) one times
   ResX'(Y/R^2, a/R, k). The caller makes both primitive, so it gets the
   same polynomials as from FLINT's resultant per set. When a check fails
   (q1 = 0, special parameters that cancel more) the caller computes the
   resultants per set as before. */
#include <flint/fmpz_vec.h>
#include "poly_equilibria_internal.h"
#include "poly_system_data.h"

/* out[j], j = 0..dv: the coefficient of v^j of
   D(u/R, v/R^2, a', k) times a common nonzero constant, made primitive with
   a positive leading coefficient (in v, then u). */
static void specialise(fmpz_poly_struct *out, slong dv, const poly_strip_data_poly *D, const fmpq_t ap,
                       const fmpq_t k, const fmpq_t R)
{
    slong La = 0, Lk = 0, Lw = 0;
    for (slong i = 0; i < D->len; i++)
    {
        const unsigned char *e = D->exp + 4 * i;
        La = FLINT_MAX(La, e[2]);
        Lk = FLINT_MAX(Lk, e[3]);
        Lw = FLINT_MAX(Lw, e[0] + 2 * e[1]);
    }
    fmpz *A = _fmpz_vec_init(La + 1), *K = _fmpz_vec_init(Lk + 1), *S = _fmpz_vec_init(Lw + 1);
    poly_data_power_table(A, fmpq_numref(ap), fmpq_denref(ap), La);
    poly_data_power_table(K, fmpq_numref(k), fmpq_denref(k), Lk);
    poly_data_power_table(S, fmpq_denref(R), fmpq_numref(R), Lw);   /* (1/R)^w times R_n^Lw */
    fmpz_t c, t, acc, acc2;
    fmpz_init(c); fmpz_init(t); fmpz_init(acc); fmpz_init(acc2);
    for (slong j = 0; j <= dv; j++)
        fmpz_poly_zero(out + j);
    /* the terms come in lex order (u, v, a, k): sum over k first, times
       a'^e2 per (u, v, a) run, times the scaling per (u, v) run */
    const uint64_t *w = D->limbs;
    for (slong i = 0; i < D->len; i++)
    {
        const unsigned char *e = D->exp + 4 * i, *f = e + 4;
        int last = i + 1 == D->len;
        w = poly_data_read_coeff(c, w);
        fmpz_addmul(acc, K + e[3], c);
        if (last || f[0] != e[0] || f[1] != e[1] || f[2] != e[2])
        {
            fmpz_addmul(acc2, acc, A + e[2]);
            fmpz_zero(acc);
        }
        if (last || f[0] != e[0] || f[1] != e[1])
        {
            if (e[1] > dv)
                flint_abort();   /* the caller's degree bound: cannot happen */
            fmpz_mul(t, acc2, S + e[0] + 2 * e[1]);
            fmpz_poly_set_coeff_fmpz(out + e[1], e[0], t);   /* each (u, v) once */
            fmpz_zero(acc2);
        }
    }
    /* primitive over all coefficients, positive leading coefficient */
    fmpz_zero(c);
    for (slong j = 0; j <= dv; j++)
        if (!fmpz_poly_is_zero(out + j))
        {
            _fmpz_vec_content(t, out[j].coeffs, out[j].length);
            fmpz_gcd(c, c, t);
        }
    slong top = dv;
    while (top >= 0 && fmpz_poly_is_zero(out + top))
        top--;
    if (top >= 0)
    {
        if (fmpz_sgn(fmpz_poly_lead(out + top)) < 0)
            fmpz_neg(c, c);
        for (slong j = 0; j <= top; j++)
            fmpz_poly_scalar_divexact_fmpz(out + j, out + j, c);
    }
    fmpz_clear(c); fmpz_clear(t); fmpz_clear(acc); fmpz_clear(acc2);
    _fmpz_vec_clear(A, La + 1); _fmpz_vec_clear(K, Lk + 1); _fmpz_vec_clear(S, Lw + 1);
}

/* B equals the specialised D up to sign, with D's generic degrees */
static int matches(const poly_bivar_t B, const poly_strip_data_poly *D, slong degx, slong degY,
                   const fmpq_t ap, const fmpq_t k, const fmpq_t R)
{
    if (B->len != degY + 1)
        return 0;
    slong dx = -1;
    for (slong j = 0; j < B->len; j++)
        dx = FLINT_MAX(dx, fmpz_poly_degree(B->c + j));
    if (dx != degx)
        return 0;
    fmpz_poly_struct *s = flint_malloc((degY + 1) * sizeof(fmpz_poly_struct));
    for (slong j = 0; j <= degY; j++)
        fmpz_poly_init(s + j);
    specialise(s, degY, D, ap, k, R);
    int same = 1, neg = 1;
    for (slong j = 0; j <= degY && (same || neg); j++)
    {
        same = same && fmpz_poly_equal(s + j, B->c + j);
        if (neg)
        {
            fmpz_poly_neg(s + j, s + j);
            neg = fmpz_poly_equal(s + j, B->c + j);
        }
    }
    for (slong j = 0; j <= degY; j++)
        fmpz_poly_clear(s + j);
    flint_free(s);
    return same || neg;
}

int poly_eq_resultants_embedded(fmpz_poly_t rx, fmpz_poly_t ry, const poly_bivar_t P, const poly_bivar_t G,
                                const foilx_params_t p)
{
    const poly_strip_data *d = &poly_strip_embedded;
    fmpq_t ap, k, R;
    if (!d->have || fmpq_is_zero(p->q1) || fmpq_sgn(p->R) <= 0)
        return 0;
    fmpq_init(ap); fmpq_init(k); fmpq_init(R);
    fmpq_set(R, p->R);
    fmpq_div(ap, p->a, R);
    fmpq_div(k, p->q2, p->q1);
    int ok = matches(P, &d->P, d->degx_P, d->degY_P, ap, k, R)
             && matches(G, &d->G, d->degx_G, d->degY_G, ap, k, R);
    if (ok)
    {
        /* ResY: a polynomial in x (u), no v */
        specialise(rx, 0, &d->ResY, ap, k, R);
        /* ResX: a polynomial in Y (v), no u: its coefficients are constants */
        slong dv = 0;
        for (slong i = 0; i < d->ResX.len; i++)
            dv = FLINT_MAX(dv, d->ResX.exp[4 * i + 1]);
        fmpz_poly_struct *s = flint_malloc((dv + 1) * sizeof(fmpz_poly_struct));
        for (slong j = 0; j <= dv; j++)
            fmpz_poly_init(s + j);
        specialise(s, dv, &d->ResX, ap, k, R);
        fmpz_poly_zero(ry);
        for (slong j = 0; j <= dv; j++)
        {
            if (fmpz_poly_degree(s + j) > 0)
                flint_abort();   /* ResX is free of x */
            if (!fmpz_poly_is_zero(s + j))
                fmpz_poly_set_coeff_fmpz(ry, j, s[j].coeffs + 0);
            fmpz_poly_clear(s + j);
        }
        flint_free(s);
        ok = !fmpz_poly_is_zero(rx) && !fmpz_poly_is_zero(ry);
    }
    fmpq_clear(ap); fmpq_clear(k); fmpq_clear(R);
    return ok;
}
