/* Certified count of the physical equilibria at a rational a0.

   On the axis: the real roots of the square-free part of L(x, a0)
   (arb_fmpz_poly_complex_roots isolates every root and proves which are
   real). Off the axis: every solution (x, Y) of P = G = 0 has x a root of
   S(x) = Res_Y(P, G) and Y a root of T(Y) = Res_x(P, G); each pair of real
   roots (xi, eta) with eta > 0 gives a box that contains at most one
   solution, and the box is either excluded (P or G has no zero on it) or
   proven to contain exactly one solution (Krawczyk). The list is complete
   because every real solution lies in one of these boxes. */
#include <string.h>
#include <flint/fmpq_poly.h>
#include <arb_fmpz_poly.h>
#include <acb.h>
#include <arb_mat.h>
#include "cont_bif.h"
#include "model.h"
#include "poly_classify.h"
#include "poly_equilibria.h"

/* value of A(x, Y) (a already substituted) on balls */
static void eval2(arb_t res, const fmpq_mpoly_t A, const arb_t x, const arb_t Y, const fmpq_mpoly_ctx_t ctx, slong prec)
{
    arb_t t, u;
    fmpq_t c;
    ulong e[3];
    arb_init(t); arb_init(u);
    fmpq_init(c);
    arb_zero(res);
    for (slong i = 0; i < fmpq_mpoly_length(A, ctx); i++)
    {
        fmpq_mpoly_get_term_coeff_fmpq(c, A, i, ctx);
        fmpq_mpoly_get_term_exp_ui(e, A, i, ctx);
        arb_pow_ui(t, x, e[BIF_VAR_X], prec);
        arb_pow_ui(u, Y, e[BIF_VAR_Y], prec);
        arb_mul(t, t, u, prec);
        arb_set_fmpq(u, c, prec);
        arb_mul(t, t, u, prec);
        arb_add(res, res, t, prec);
    }
    arb_clear(t); arb_clear(u);
    fmpq_clear(c);
}

/* square-free integer polynomial in the variable v from A (depends on v only) */
static int sqf_univar(fmpz_poly_t f, const fmpq_mpoly_t A, slong v, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_poly_t q;
    fmpz_poly_t d, g;
    fmpq_poly_init(q);
    if (fmpq_mpoly_is_zero(A, ctx) || !fmpq_mpoly_get_fmpq_poly(q, A, v, ctx))
    {
        fmpq_poly_clear(q);
        return 0;
    }
    fmpz_poly_init(d); fmpz_poly_init(g);
    fmpq_poly_get_numerator(f, q);
    fmpz_poly_derivative(d, f);
    fmpz_poly_gcd(g, f, d);
    fmpz_poly_div(f, f, g);
    fmpz_poly_clear(d); fmpz_poly_clear(g);
    fmpq_poly_clear(q);
    return 1;
}

/* real roots of the square-free f: balls into *r, returns the count */
static slong real_roots(arb_ptr *r, const fmpz_poly_t f, slong prec)
{
    slong n = fmpz_poly_degree(f), k = 0;
    *r = NULL;
    if (n < 1)
        return 0;
    acb_ptr z = _acb_vec_init(n);
    arb_fmpz_poly_complex_roots(z, f, 0, prec);
    *r = _arb_vec_init(n);
    for (slong i = 0; i < n; i++)
        if (acb_is_real(z + i))
            arb_set(*r + k++, acb_realref(z + i));
    _acb_vec_clear(z, n);
    return k;
}

/* a box radius: 2^(-prec/2) (1 + max |root|), at most a quarter of the
   smallest gap between the isolated roots (balls are disjoint) */
static void root_radius(mag_t r, arb_srcptr z, slong n, slong prec)
{
    arb_t t;
    mag_t g;
    arb_init(t);
    mag_init(g);
    mag_one(r);
    for (slong i = 0; i < n; i++)
    {
        arb_get_mag(g, z + i);
        mag_max(r, r, g);
    }
    mag_mul_2exp_si(r, r, 1 - prec / 2);
    for (slong i = 0; i < n; i++)
        for (slong j = i + 1; j < n; j++)
        {
            arb_sub(t, z + i, z + j, prec);
            arb_get_mag_lower(g, t);
            mag_mul_2exp_si(g, g, -2);
            mag_min(r, r, g);
        }
    arb_clear(t);
    mag_clear(g);
}

/* 1 if (x, y) (y^2 = Y) is certainly outside both closed discs, 0 if
   certainly not, -1 undecided */
static int outside(const arb_t x, const arb_t Y, const fmpq_t a0, const fmpq_t R, slong prec)
{
    arb_t t, u, R2;
    int res = 1;
    arb_init(t); arb_init(u); arb_init(R2);
    arb_set_fmpq(R2, R, prec);
    arb_sqr(R2, R2, prec);
    for (int s = -1; s <= 1; s += 2)
    {
        arb_set_fmpq(t, a0, prec);
        arb_mul_si(t, t, s, prec);
        arb_add(t, t, x, prec);
        arb_sqr(t, t, prec);
        arb_add(t, t, Y, prec);
        arb_sub(t, t, R2, prec);
        if (arb_is_positive(t))
            continue;
        res = arb_is_nonpositive(t) ? 0 : (res == 0 ? 0 : -1);
        if (res == 0)
            break;
    }
    arb_clear(t); arb_clear(u); arb_clear(R2);
    return res;
}

/* Hessian type at the box (x, y) */
static void classify(bif_count_struct *res, const model_arb_t M, const arb_t x, const arb_t y, slong mult, slong prec)
{
    switch (poly_hessian_type(M, x, y, prec))
    {
        case POTENTIAL_SADDLE: res->n_saddle += mult; break;
        case POTENTIAL_MAXIMUM: res->n_max += mult; break;
        case POTENTIAL_MINIMUM: res->n_min += mult; break;
        default: res->n_type_undecided += mult;
    }
}

/* 1: unique solution in the box, 0: none, -1: undecided */
static int box_test(const fmpq_mpoly_t P, const fmpq_mpoly_t G, const fmpq_mpoly_t Px, const fmpq_mpoly_t PY,
                    const fmpq_mpoly_t Gx, const fmpq_mpoly_t GY, const arb_t x, const arb_t Y,
                    const mag_t radx, const mag_t radY, const fmpq_mpoly_ctx_t ctx, slong prec)
{
    arb_t v, bx, bY, mx, mY;
    arb_mat_t J, Jm, C, K, F, D, T;
    int res = -1;
    arb_init(v); arb_init(bx); arb_init(bY); arb_init(mx); arb_init(mY);
    arb_set(bx, x);
    arb_set(bY, Y);
    /* room for Krawczyk's strict inclusion: the box still holds only the
       candidate root of each projection (radius below a quarter of the
       separation of the isolated roots) */
    mag_max(arb_radref(bx), arb_radref(bx), radx);
    mag_max(arb_radref(bY), arb_radref(bY), radY);
    eval2(v, P, bx, bY, ctx, prec);
    if (!arb_contains_zero(v))
        res = 0;
    eval2(v, G, bx, bY, ctx, prec);
    if (res < 0 && !arb_contains_zero(v))
        res = 0;
    if (res == 0)
        goto done;
    arb_mat_init(J, 2, 2); arb_mat_init(Jm, 2, 2); arb_mat_init(C, 2, 2); arb_mat_init(K, 2, 2);
    arb_mat_init(F, 2, 1); arb_mat_init(D, 2, 1); arb_mat_init(T, 2, 1);
    arb_set_arf(mx, arb_midref(bx));
    arb_set_arf(mY, arb_midref(bY));
    eval2(arb_mat_entry(J, 0, 0), Px, bx, bY, ctx, prec);
    eval2(arb_mat_entry(J, 0, 1), PY, bx, bY, ctx, prec);
    eval2(arb_mat_entry(J, 1, 0), Gx, bx, bY, ctx, prec);
    eval2(arb_mat_entry(J, 1, 1), GY, bx, bY, ctx, prec);
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++)
            arb_set_arf(arb_mat_entry(Jm, i, j), arb_midref(arb_mat_entry(J, i, j)));
    if (arb_mat_inv(C, Jm, prec))
    {
        for (int i = 0; i < 2; i++)
            for (int j = 0; j < 2; j++)
                arb_set_arf(arb_mat_entry(C, i, j), arb_midref(arb_mat_entry(C, i, j)));
        eval2(arb_mat_entry(F, 0, 0), P, mx, mY, ctx, prec);
        eval2(arb_mat_entry(F, 1, 0), G, mx, mY, ctx, prec);
        /* K(B) = m - C F(m) + (I - C J(B)) (B - m) */
        arb_mat_mul(T, C, F, prec);
        arb_mat_mul(K, C, J, prec);
        arb_mat_neg(K, K);
        arb_add_ui(arb_mat_entry(K, 0, 0), arb_mat_entry(K, 0, 0), 1, prec);
        arb_add_ui(arb_mat_entry(K, 1, 1), arb_mat_entry(K, 1, 1), 1, prec);
        arb_sub(arb_mat_entry(D, 0, 0), bx, mx, prec);
        arb_sub(arb_mat_entry(D, 1, 0), bY, mY, prec);
        arb_mat_mul(D, K, D, prec);
        arb_t k0, k1;
        arb_init(k0); arb_init(k1);
        arb_sub(k0, mx, arb_mat_entry(T, 0, 0), prec);
        arb_add(k0, k0, arb_mat_entry(D, 0, 0), prec);
        arb_sub(k1, mY, arb_mat_entry(T, 1, 0), prec);
        arb_add(k1, k1, arb_mat_entry(D, 1, 0), prec);
        if (arb_contains_interior(bx, k0) && arb_contains_interior(bY, k1))
            res = 1;
        arb_clear(k0); arb_clear(k1);
    }
    arb_mat_clear(J); arb_mat_clear(Jm); arb_mat_clear(C); arb_mat_clear(K);
    arb_mat_clear(F); arb_mat_clear(D); arb_mat_clear(T);
done:
    arb_clear(v); arb_clear(bx); arb_clear(bY); arb_clear(mx); arb_clear(mY);
    return res;
}

/* 1 if the unique solution in the box (x, Y) lies exactly on a contact
   circle: x is a root of gcd(sqf S, gcd(P, G) restricted to the circle)
   inside the x-box, with R^2 - (x -+ a0)^2 inside the Y-box. */
static int on_circle_exact(const fmpq_mpoly_t P, const fmpq_mpoly_t G, const fmpz_poly_t sqfS, const arb_t x,
                           const arb_t Y, const fmpq_t a0, const fmpq_t R, const fmpq_mpoly_ctx_t ctx, slong prec)
{
    int found = 0;
    fmpq_mpoly_t img[3], Pc, Gc, g;
    fmpz_poly_t gz, h;
    fmpq_t R2, sa;
    for (int i = 0; i < 3; i++)
        fmpq_mpoly_init(img[i], ctx);
    fmpq_mpoly_init(Pc, ctx); fmpq_mpoly_init(Gc, ctx); fmpq_mpoly_init(g, ctx);
    fmpz_poly_init(gz); fmpz_poly_init(h);
    fmpq_init(R2); fmpq_init(sa);
    fmpq_mul(R2, R, R);
    for (int s = -1; s <= 1 && !found; s += 2)
    {
        fmpq_mul_si(sa, a0, s);
        fmpq_mpoly_gen(img[0], BIF_VAR_X, ctx);
        fmpq_mpoly_add_fmpq(img[1], img[0], sa, ctx);
        fmpq_mpoly_mul(img[1], img[1], img[1], ctx);
        fmpq_mpoly_neg(img[1], img[1], ctx);
        fmpq_mpoly_add_fmpq(img[1], img[1], R2, ctx);
        fmpq_mpoly_zero(img[2], ctx);
        fmpq_mpoly_struct *im[3] = { img[0], img[1], img[2] };
        fmpq_mpoly_compose_fmpq_mpoly(Pc, P, im, ctx, ctx);
        fmpq_mpoly_compose_fmpq_mpoly(Gc, G, im, ctx, ctx);
        fmpq_mpoly_gcd(g, Pc, Gc, ctx);
        if (!sqf_univar(gz, g, BIF_VAR_X, ctx) || fmpz_poly_degree(gz) < 1)
            continue;
        fmpz_poly_gcd(h, gz, sqfS);
        arb_ptr r;
        slong n = real_roots(&r, h, prec);
        for (slong i = 0; i < n && !found; i++)
        {
            arb_t t, u;
            arb_init(t); arb_init(u);
            arb_set_fmpq(u, sa, prec);
            arb_add(t, r + i, u, prec);
            arb_sqr(t, t, prec);
            arb_set_fmpq(u, R2, prec);
            arb_sub(t, u, t, prec);
            found = arb_contains(x, r + i) && arb_contains(Y, t);
            arb_clear(t); arb_clear(u);
        }
        _arb_vec_clear(r, fmpz_poly_degree(h) > 0 ? fmpz_poly_degree(h) : 0);
    }
    for (int i = 0; i < 3; i++)
        fmpq_mpoly_clear(img[i], ctx);
    fmpq_mpoly_clear(Pc, ctx); fmpq_mpoly_clear(Gc, ctx); fmpq_mpoly_clear(g, ctx);
    fmpz_poly_clear(gz); fmpz_poly_clear(h);
    fmpq_clear(R2); fmpq_clear(sa);
    return found;
}

static int count_at_prec(bif_count_struct *res, const bif_system_t S, const fmpq_t a0, const foilx_params_t p, slong prec)
{
    const fmpq_mpoly_ctx_struct *ctx = S->ctx;
    fmpq_mpoly_t P, G, L, A, Px, PY, Gx, GY;
    fmpz_poly_t f;
    arb_ptr xr = NULL, Yr = NULL;
    slong nx = 0, nY = 0;
    mag_t radx, radY;
    mag_init(radx);
    mag_init(radY);
    int ok = 1;
    foilx_params_t q;
    model_arb_t M;
    memset(res, 0, sizeof *res);
    res->status = BIF_UNDECIDED;
    fmpq_mpoly_init(P, ctx); fmpq_mpoly_init(G, ctx); fmpq_mpoly_init(L, ctx); fmpq_mpoly_init(A, ctx);
    fmpq_mpoly_init(Px, ctx); fmpq_mpoly_init(PY, ctx); fmpq_mpoly_init(Gx, ctx); fmpq_mpoly_init(GY, ctx);
    fmpz_poly_init(f);
    foilx_params_init(q);
    foilx_params_set(q, p);
    fmpq_set(q->a, a0);
    model_arb_init(M, q, prec);
    fmpq_mpoly_evaluate_one_fmpq(P, S->P, BIF_VAR_A, a0, ctx);
    fmpq_mpoly_evaluate_one_fmpq(G, S->G, BIF_VAR_A, a0, ctx);
    fmpq_mpoly_evaluate_one_fmpq(L, S->L, BIF_VAR_A, a0, ctx);

    /* on the axis */
    if (!sqf_univar(f, L, BIF_VAR_X, ctx))
    {
        snprintf(res->reason, sizeof res->reason, "L(x, a0) vanishes identically");
        ok = 0;
        goto done;
    }
    nx = real_roots(&xr, f, prec);
    arb_t zero;
    arb_init(zero);
    for (slong i = 0; i < nx && ok; i++)
    {
        int o = outside(xr + i, zero, a0, S->R, prec);
        if (o < 0)
        {
            /* a root exactly at a contact abscissa x = +-a0 +-R (rational) */
            fmpq_t c;
            fmpz_t v, num;
            arb_t cb;
            fmpq_init(c); fmpz_init(v); fmpz_init(num); arb_init(cb);
            for (int s1 = -1; s1 <= 1 && o < 0; s1 += 2)
                for (int s2 = -1; s2 <= 1 && o < 0; s2 += 2)
                {
                    fmpq_t t;
                    fmpq_init(t);
                    fmpq_mul_si(c, a0, s1);
                    fmpq_mul_si(t, S->R, s2);
                    fmpq_add(c, c, t);
                    fmpq_clear(t);
                    arb_set_fmpq(cb, c, prec);
                    fmpq_poly_t fq;
                    fmpq_poly_init(fq);
                    fmpq_poly_set_fmpz_poly(fq, f);
                    fmpq_t val;
                    fmpq_init(val);
                    fmpq_poly_evaluate_fmpq(val, fq, c);
                    if (fmpq_is_zero(val) && arb_contains(xr + i, cb))
                        o = 0;
                    fmpq_clear(val);
                    fmpq_poly_clear(fq);
                }
            fmpq_clear(c); fmpz_clear(v); fmpz_clear(num); arb_clear(cb);
        }
        if (o < 0)
        {
            snprintf(res->reason, sizeof res->reason, "an on-axis root is too close to a contact circle");
            ok = 0;
        }
        else if (o == 1)
        {
            res->n_axis++;
            classify(res, M, xr + i, zero, 1, prec);
        }
    }
    _arb_vec_clear(xr, fmpz_poly_degree(f) > 0 ? fmpz_poly_degree(f) : 0);
    xr = NULL;
    if (!ok)
    {
        arb_clear(zero);
        goto done;
    }
    /* off the axis */
    fmpq_mpoly_resultant(A, P, G, BIF_VAR_Y, ctx);
    fmpz_poly_t fx, fY;
    fmpz_poly_init(fx); fmpz_poly_init(fY);
    int okx = sqf_univar(fx, A, BIF_VAR_X, ctx);
    int x0root = okx && fmpz_is_zero(fx->coeffs);
    fmpq_mpoly_resultant(A, P, G, BIF_VAR_X, ctx);
    int okY = sqf_univar(fY, A, BIF_VAR_Y, ctx);
    int Y0root = okY && fmpz_is_zero(fY->coeffs);
    if (!okx || !okY)
    {
        snprintf(res->reason, sizeof res->reason, "P(x, Y, a0) and G(x, Y, a0) have a common factor");
        ok = 0;
    }
    else
    {
        nx = real_roots(&xr, fx, prec);
        nY = real_roots(&Yr, fY, prec);
        root_radius(radx, xr, nx, prec);
        root_radius(radY, Yr, nY, prec);
        fmpq_mpoly_derivative(Px, P, BIF_VAR_X, ctx);
        fmpq_mpoly_derivative(PY, P, BIF_VAR_Y, ctx);
        fmpq_mpoly_derivative(Gx, G, BIF_VAR_X, ctx);
        fmpq_mpoly_derivative(GY, G, BIF_VAR_Y, ctx);
        for (slong j = 0; j < nY && ok; j++)
        {
            if (!arb_is_positive(Yr + j))
            {
                if (arb_is_negative(Yr + j) || (Y0root && arb_contains_zero(Yr + j)))
                    continue;   /* Y < 0 (complex y) or Y = 0 exactly (on the axis) */
                snprintf(res->reason, sizeof res->reason, "sign of y^2 of a solution not decided");
                ok = 0;
                break;
            }
            for (slong i = 0; i < nx && ok; i++)
            {
                int b = box_test(P, G, Px, PY, Gx, GY, xr + i, Yr + j, radx, radY, ctx, prec);
                if (b < 0)
                {
                    snprintf(res->reason, sizeof res->reason, "a candidate box is neither excluded nor verified");
                    ok = 0;
                }
                else if (b == 1)
                {
                    int o = outside(xr + i, Yr + j, a0, S->R, prec);
                    if (o < 0)
                    {
                        arb_t bx, bY;
                        arb_init(bx); arb_init(bY);
                        arb_set(bx, xr + i);
                        arb_set(bY, Yr + j);
                        mag_max(arb_radref(bx), arb_radref(bx), radx);
                        mag_max(arb_radref(bY), arb_radref(bY), radY);
                        if (on_circle_exact(P, G, fx, bx, bY, a0, S->R, ctx, prec))
                            o = 0;   /* exactly on a contact circle: not physical */
                        arb_clear(bx); arb_clear(bY);
                    }
                    if (o < 0)
                    {
                        snprintf(res->reason, sizeof res->reason, "an off-axis solution too close to a contact circle");
                        ok = 0;
                    }
                    else if (o == 1)
                    {
                        arb_t y;
                        arb_init(y);
                        arb_sqrt(y, Yr + j, prec);
                        res->n_off += 2;
                        if (x0root && arb_contains_zero(xr + i))
                            res->n_off_x0 += 2;
                        classify(res, M, xr + i, y, 2, prec);
                        arb_clear(y);
                    }
                }
            }
        }
        _arb_vec_clear(xr, fmpz_poly_degree(fx) > 0 ? fmpz_poly_degree(fx) : 0);
        _arb_vec_clear(Yr, fmpz_poly_degree(fY) > 0 ? fmpz_poly_degree(fY) : 0);
    }
    fmpz_poly_clear(fx); fmpz_poly_clear(fY);
    arb_clear(zero);
done:
    if (ok)
        res->status = BIF_OK;
    fmpq_mpoly_clear(P, ctx); fmpq_mpoly_clear(G, ctx); fmpq_mpoly_clear(L, ctx); fmpq_mpoly_clear(A, ctx);
    fmpq_mpoly_clear(Px, ctx); fmpq_mpoly_clear(PY, ctx); fmpq_mpoly_clear(Gx, ctx); fmpq_mpoly_clear(GY, ctx);
    fmpz_poly_clear(f);
    mag_clear(radx);
    mag_clear(radY);
    model_arb_clear(M);
    foilx_params_clear(q);
    return ok;
}

int bif_count_at(bif_count_struct *res, const bif_system_t S, const fmpq_t a0, const foilx_params_t p)
{
    int own = 0;
    char m[400];
    if (fmpq_sgn(a0) <= 0 || foilx_fmpq_digits(a0) > FOILX_PARAM_MAX_DIGITS || !S->ok
        || bif_params_check(m, sizeof m, p, NULL) != FOILX_PARAMS_OK)
    {
        memset(res, 0, sizeof *res);
        res->status = BIF_ERROR;
        if (fmpq_sgn(a0) <= 0)
            snprintf(res->reason, sizeof res->reason, "a must be positive");
        else if (foilx_fmpq_digits(a0) > FOILX_PARAM_MAX_DIGITS)
            snprintf(res->reason, sizeof res->reason, "a is too large: at most %d digits", FOILX_PARAM_MAX_DIGITS);
        else if (!S->ok)
            snprintf(res->reason, sizeof res->reason, "the system was not derived (refused input or a failed check)");
        else
            snprintf(res->reason, sizeof res->reason, "%.150s", m);
        return res->status;
    }
    for (slong prec = 128; prec <= 2048 && !own; prec *= 2)
        own = count_at_prec(res, S, a0, p, prec);
    res->own_certified = own;
    /* the core's certified enumeration at the same witness */
    poly_equilibria_t E;
    poly_equilibria_opts_t eo;
    foilx_params_t q;
    foilx_params_init(q);
    foilx_params_set(q, p);
    fmpq_set(q->a, a0);
    poly_equilibria_opts_init(eo);
    eo->digits = 10;
    poly_equilibria_init(E);
    poly_equilibria_solve(E, q, eo);
    res->core_certified = E->count_certified || E->status == POLY_CERTIFIED;
    res->n_core = E->n;
    poly_equilibria_clear(E);
    foilx_params_clear(q);
    if (own && res->core_certified && res->n_core != res->n_axis + res->n_off)
    {
        snprintf(res->reason, sizeof res->reason, "certified counts disagree: %ld (boxes) vs %ld (core)",
                 (long) (res->n_axis + res->n_off), (long) res->n_core);
        res->status = BIF_UNDECIDED;
    }
    else if (!own && res->core_certified)
    {
        /* the core's count stands; the split on/off the axis is unknown here */
        res->status = BIF_OK;
        snprintf(res->reason, sizeof res->reason, "count from the core only");
    }
    else
        res->status = own ? BIF_OK : BIF_UNDECIDED;
    return res->status;
}
