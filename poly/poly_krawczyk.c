/* Krawczyk's operator in two dimensions: see poly_krawczyk.h. */
#include "poly_krawczyk.h"

/* 1 if box a lies in the interior of box b */
static int inside(const arb_t ax, const arb_t ay, const arb_t bx, const arb_t by)
{
    return arb_contains_interior(bx, ax) && arb_contains_interior(by, ay);
}

int poly_krawczyk_step(arb_t kx, arb_t ky, poly_krawczyk_fn F, void *data,
                       const arb_t bx, const arb_t by, slong prec)
{
    arb_t mx, my, t, u, det, dx, dy;
    arb_struct f[2], J[4], C[4], A[4];
    int res = POLY_KRAWCZYK_UNKNOWN;
    arb_init(mx); arb_init(my); arb_init(t); arb_init(u); arb_init(det);
    arb_init(dx); arb_init(dy);
    for (int i = 0; i < 4; i++) { arb_init(J + i); arb_init(C + i); arb_init(A + i); }
    arb_init(f + 0); arb_init(f + 1);

    if (!arb_is_finite(bx) || !arb_is_finite(by))
        goto out;
    arb_get_mid_arb(mx, bx);
    arb_get_mid_arb(my, by);
    F(f, NULL, mx, my, data, prec);
    F(NULL, J, bx, by, data, prec);
    for (int i = 0; i < 4; i++)
        if (!arb_is_finite(J + i))
            goto out;
    if (!arb_is_finite(f + 0) || !arb_is_finite(f + 1))
        goto out;

    /* C = approximate inverse of mid J(B): exact midpoints, any error is harmless */
    arb_mul(det, J + 0, J + 3, prec);
    arb_submul(det, J + 1, J + 2, prec);
    arb_get_mid_arb(det, det);
    if (arb_is_zero(det))
        goto out;
    arb_div(C + 0, J + 3, det, prec);
    arb_div(C + 1, J + 1, det, prec); arb_neg(C + 1, C + 1);
    arb_div(C + 2, J + 2, det, prec); arb_neg(C + 2, C + 2);
    arb_div(C + 3, J + 0, det, prec);
    for (int i = 0; i < 4; i++)
        arb_get_mid_arb(C + i, C + i);

    /* A = I - C J(B) */
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++)
        {
            arb_mul(t, C + 2 * i, J + j, prec);
            arb_addmul(t, C + 2 * i + 1, J + 2 + j, prec);
            arb_neg(t, t);
            if (i == j)
                arb_add_ui(t, t, 1, prec);
            arb_swap(A + 2 * i + j, t);
        }
    arb_sub(dx, bx, mx, prec);
    arb_sub(dy, by, my, prec);
    /* K = m - C f(m) + A (B - m) */
    arb_mul(t, C + 0, f + 0, prec); arb_addmul(t, C + 1, f + 1, prec);
    arb_sub(t, mx, t, prec);
    arb_addmul(t, A + 0, dx, prec); arb_addmul(t, A + 1, dy, prec);
    arb_mul(u, C + 2, f + 0, prec); arb_addmul(u, C + 3, f + 1, prec);
    arb_sub(u, my, u, prec);
    arb_addmul(u, A + 2, dx, prec); arb_addmul(u, A + 3, dy, prec);

    if (inside(t, u, bx, by))
        res = POLY_KRAWCZYK_UNIQUE;
    else if (!arb_overlaps(t, bx) || !arb_overlaps(u, by))
        res = POLY_KRAWCZYK_NONE;
    arb_swap(kx, t);
    arb_swap(ky, u);
out:
    arb_clear(mx); arb_clear(my); arb_clear(t); arb_clear(u); arb_clear(det);
    arb_clear(dx); arb_clear(dy);
    for (int i = 0; i < 4; i++) { arb_clear(J + i); arb_clear(C + i); arb_clear(A + i); }
    arb_clear(f + 0); arb_clear(f + 1);
    return res;
}

/* radius of v at most 2^-bits max(|v|, scale)? */
static int accurate(const arb_t v, const arb_t scale, slong bits)
{
    mag_t m, r;
    int ok;
    mag_init(m); mag_init(r);
    arb_get_mag_lower(m, v);
    arb_get_mag_lower(r, scale);
    if (mag_cmp(m, r) < 0)
        mag_swap(m, r);
    mag_mul_2exp_si(m, m, -bits);
    ok = arb_is_finite(v) && mag_cmp(arb_radref(v), m) <= 0;
    mag_clear(m); mag_clear(r);
    return ok;
}

int poly_krawczyk_refine(arb_t x, arb_t y, poly_krawczyk_fn F, void *data, slong bits,
                         const arb_t scale, slong prec, slong prec_max)
{
    arb_t kx, ky;
    int ok = 0;
    arb_init(kx); arb_init(ky);
    if (prec < bits + 32)
        prec = bits + 32;
    for (int iter = 0; iter < 200 && prec <= prec_max; iter++)
    {
        if (accurate(x, scale, bits) && accurate(y, scale, bits))
        {
            ok = 1;
            break;
        }
        mag_t rx, ry;
        mag_init(rx); mag_init(ry);
        mag_set(rx, arb_radref(x)); mag_set(ry, arb_radref(y));
        int st = poly_krawczyk_step(kx, ky, F, data, x, y, prec);
        /* the zero lies in B, hence in K(B) whenever K was computed: intersect */
        int progress = 0;
        if (arb_is_finite(kx) && arb_is_finite(ky) && (st == POLY_KRAWCZYK_UNIQUE
                                                      || (arb_overlaps(kx, x) && arb_overlaps(ky, y))))
        {
            arb_intersection(kx, kx, x, prec);
            arb_intersection(ky, ky, y, prec);
            progress = mag_cmp(arb_radref(kx), rx) < 0 || mag_cmp(arb_radref(ky), ry) < 0;
            /* only keep a strict improvement; for a single zero in B, K(B) contains it */
            if (progress)
            {
                arb_swap(x, kx);
                arb_swap(y, ky);
            }
        }
        /* contraction stalls at the working precision: raise it */
        if (!progress)
            prec *= 2;
        mag_clear(rx); mag_clear(ry);
    }
    arb_clear(kx); arb_clear(ky);
    return ok;
}
