/* Elimination with a and k symbolic: S = Res_Y(P, G), T = Res_x(P, G) and
   L = P(x, 0), factored over Q (fmpz_mpoly_factor); every factor classified
   by an exact identity; the closed form of the off-axis branch derived:
   on Q(x, a, k) = 0 the common zero is Y = (U0 + V0 x)/W, proven by exact
   division (Q divides the cleared P(x, Y(x)) and G(x, Y(x))). */
#include <string.h>
#include <flint/fmpz_poly_factor.h>
#include <arb_fmpz_poly.h>
#include <acb.h>
#include "poly_atlas.h"
#include "output.h"

const char *poly_atlas_role_name(int role)
{
    static const char *n[] = { "carrier", "source", "contact circle", "N3", "non-real (y^2 <= 0)", "content",
                               "unknown" };
    return role >= 0 && role <= ATLAS_ROLE_UNKNOWN ? n[role] : "unknown";
}

/* coefficient of v^e of A */
static void coeff(fmpz_mpoly_t c, const fmpz_mpoly_t A, slong v, ulong e, const fmpz_mpoly_ctx_t ctx)
{
    fmpz_mpoly_get_coeff_vars_ui(c, A, &v, &e, 1, ctx);
}

/* res = sum_j A_j num^j den^(d - j): A(v = num/den) cleared, d = deg_v A */
static void subst_frac(fmpz_mpoly_t res, const fmpz_mpoly_t A, slong v, const fmpz_mpoly_t num, const fmpz_mpoly_t den,
                       const fmpz_mpoly_ctx_t ctx)
{
    slong d = fmpz_mpoly_degree_si(A, v, ctx);
    fmpz_mpoly_t c, t, pn, pd;
    fmpz_mpoly_init(c, ctx); fmpz_mpoly_init(t, ctx); fmpz_mpoly_init(pn, ctx); fmpz_mpoly_init(pd, ctx);
    fmpz_mpoly_zero(res, ctx);
    fmpz_mpoly_one(pn, ctx);
    for (slong j = 0; j <= d; j++)
    {
        coeff(c, A, v, (ulong) j, ctx);
        fmpz_mpoly_pow_ui(pd, den, (ulong) (d - j), ctx);
        fmpz_mpoly_mul(t, c, pn, ctx);
        fmpz_mpoly_mul(t, t, pd, ctx);
        fmpz_mpoly_add(res, res, t, ctx);
        fmpz_mpoly_mul(pn, pn, num, ctx);
    }
    fmpz_mpoly_clear(c, ctx); fmpz_mpoly_clear(t, ctx); fmpz_mpoly_clear(pn, ctx); fmpz_mpoly_clear(pd, ctx);
}

void poly_atlas_subst_Y(fmpz_mpoly_t res, const fmpz_mpoly_t A, const fmpz_mpoly_t U0, const fmpz_mpoly_t V0,
                        const fmpz_mpoly_t W, const fmpz_mpoly_ctx_t ctx)
{
    fmpz_mpoly_t num, x;
    fmpz_mpoly_init(num, ctx); fmpz_mpoly_init(x, ctx);
    fmpz_mpoly_gen(x, ATLAS_VAR_X, ctx);
    fmpz_mpoly_mul(num, V0, x, ctx);
    fmpz_mpoly_add(num, num, U0, ctx);
    subst_frac(res, A, ATLAS_VAR_Y, num, W, ctx);
    fmpz_mpoly_clear(num, ctx); fmpz_mpoly_clear(x, ctx);
}

/* f(a) <= 0 for every a > 0 (f univariate in a, integer coefficients, nonzero):
   the odd-power irreducible factors have no positive root and their signs
   multiply to <= 0. */
static int nonpositive_on_positive(const fmpz_poly_t f)
{
    if (fmpz_poly_is_zero(f))
        return 1;
    fmpz_poly_factor_t F;
    fmpz_t v;
    fmpz_poly_factor_init(F);
    fmpz_init(v);
    fmpz_poly_factor(F, f);
    int sgn = fmpz_sgn(&F->c), ok = 1;
    for (slong i = 0; i < F->num && ok; i++)
    {
        const fmpz_poly_struct *g = F->p + i;
        slong n = fmpz_poly_degree(g), npos = 0;
        if (n == 1 && fmpz_is_zero(g->coeffs))
        {
            /* the factor a: positive on a > 0 */
            continue;
        }
        acb_ptr z = _acb_vec_init(n);
        arb_fmpz_poly_complex_roots(z, g, 0, 64);
        for (slong k = 0; k < n; k++)
            if (acb_is_real(z + k) && !arb_is_negative(acb_realref(z + k)))
                npos++;
        _acb_vec_clear(z, n);
        if (npos > 0)
        {
            if (F->exp[i] % 2)
                ok = 0;
            continue;
        }
        fmpz_one(v);
        fmpz_poly_evaluate_fmpz(v, g, v);
        if (F->exp[i] % 2)
            sgn *= fmpz_sgn(v);
    }
    fmpz_poly_factor_clear(F);
    fmpz_clear(v);
    return ok && sgn <= 0;
}

/* role of the point x = X/Xd, Y = Yn/Yd (all in a, k): exact identities */
static int point_role(char *why, size_t len, const fmpz_mpoly_t X, const fmpz_mpoly_t Xd, const fmpz_mpoly_t Yn,
                      const fmpz_mpoly_t Yd, const fmpz_mpoly_ctx_t ctx)
{
    fmpz_mpoly_t a, t, u, D;
    fmpz_poly_t f;
    int role = ATLAS_ROLE_UNKNOWN;
    fmpz_mpoly_init(a, ctx); fmpz_mpoly_init(t, ctx); fmpz_mpoly_init(u, ctx); fmpz_mpoly_init(D, ctx);
    fmpz_poly_init(f);
    fmpz_mpoly_gen(a, ATLAS_VAR_A, ctx);
    for (int s = -1; s <= 1 && role == ATLAS_ROLE_UNKNOWN; s += 2)
    {
        /* D_s Xd^2 Yd = (X + s a Xd)^2 Yd + Yn Xd^2 */
        fmpz_mpoly_mul(t, a, Xd, ctx);
        fmpz_mpoly_scalar_mul_si(t, t, s, ctx);
        fmpz_mpoly_add(t, t, X, ctx);
        fmpz_mpoly_mul(t, t, t, ctx);
        fmpz_mpoly_mul(t, t, Yd, ctx);
        fmpz_mpoly_mul(u, Xd, Xd, ctx);
        fmpz_mpoly_mul(u, u, Yn, ctx);
        fmpz_mpoly_add(D, t, u, ctx);
        if (fmpz_mpoly_is_zero(D, ctx))
        {
            role = ATLAS_ROLE_SOURCE;
            snprintf(why, len, "D%d = 0 identically there (the source (%sa, 0), complex y)", s < 0 ? 2 : 1, s < 0 ? "" : "-");
            break;
        }
        fmpz_mpoly_mul(u, Xd, Xd, ctx);
        fmpz_mpoly_mul(u, u, Yd, ctx);
        fmpz_mpoly_sub(D, D, u, ctx);
        if (fmpz_mpoly_is_zero(D, ctx))
        {
            role = ATLAS_ROLE_CONTACT;
            snprintf(why, len, "D%d = R^2 identically there: on the %s contact circle", s < 0 ? 2 : 1, s < 0 ? "right" : "left");
        }
    }
    if (role == ATLAS_ROLE_UNKNOWN)
    {
        /* y^2 = Yn / Yd <= 0 for every a > 0 (Yn Yd a polynomial in a alone) */
        fmpz_mpoly_mul(t, Yn, Yd, ctx);
        if (fmpz_mpoly_degree_si(t, ATLAS_VAR_K, ctx) <= 0 && fmpz_mpoly_degree_si(t, ATLAS_VAR_X, ctx) <= 0
            && fmpz_mpoly_degree_si(t, ATLAS_VAR_Y, ctx) <= 0 && fmpz_mpoly_get_fmpz_poly(f, t, ATLAS_VAR_A, ctx)
            && nonpositive_on_positive(f))
        {
            role = ATLAS_ROLE_NONREAL;
            snprintf(why, len, "y^2 = Yn/Yd with Yn Yd <= 0 for every a > 0 (certified sign): no real off-axis point");
        }
    }
    fmpz_mpoly_clear(a, ctx); fmpz_mpoly_clear(t, ctx); fmpz_mpoly_clear(u, ctx); fmpz_mpoly_clear(D, ctx);
    fmpz_poly_clear(f);
    return role;
}

static poly_atlas_factor_struct *take_factors(slong *n, const fmpz_mpoly_factor_t F, const fmpz_mpoly_ctx_t ctx)
{
    poly_atlas_factor_struct *r = flint_malloc(FLINT_MAX(1, F->num) * sizeof(poly_atlas_factor_struct));
    for (slong i = 0; i < F->num; i++)
    {
        fmpz_mpoly_init(r[i].f, ctx);
        fmpz_mpoly_set(r[i].f, F->poly + i, ctx);
        r[i].mult = fmpz_get_si(F->exp + i);
        r[i].role = ATLAS_ROLE_UNKNOWN;
        r[i].nfibre = 0;
        r[i].why[0] = '\0';
    }
    *n = F->num;
    return r;
}

static int only_ak(const fmpz_mpoly_t f, const fmpz_mpoly_ctx_t ctx)
{
    return fmpz_mpoly_degree_si(f, ATLAS_VAR_X, ctx) <= 0 && fmpz_mpoly_degree_si(f, ATLAS_VAR_Y, ctx) <= 0;
}

static void content_role(poly_atlas_factor_struct *r, const fmpz_mpoly_ctx_t ctx)
{
    char *s = fmpz_mpoly_get_str_pretty(r->f, poly_atlas_var_names(), ctx);
    r->role = ATLAS_ROLE_CONTENT;
    snprintf(r->why, sizeof r->why, "a polynomial in (a, k) alone: the elimination degenerates only where %s = 0", s);
    flint_free(s);
}

/* on-axis factors: divisors of the denominator at y = 0, or the carrier */
static void classify_L(poly_atlas_factor_struct *r, slong n, fmpz_mpoly_t L5, const poly_atlas_system_t S)
{
    const fmpz_mpoly_struct *ctxp = NULL;
    (void) ctxp;
    const fmpz_mpoly_ctx_struct *ctx = S->ctx;
    fmpz_mpoly_t x, a, one, t, u, q;
    fmpz_mpoly_init(x, ctx); fmpz_mpoly_init(a, ctx); fmpz_mpoly_init(one, ctx);
    fmpz_mpoly_init(t, ctx); fmpz_mpoly_init(u, ctx); fmpz_mpoly_init(q, ctx);
    fmpz_mpoly_gen(x, ATLAS_VAR_X, ctx);
    fmpz_mpoly_gen(a, ATLAS_VAR_A, ctx);
    fmpz_mpoly_one(one, ctx);
    for (slong i = 0; i < n; i++)
    {
        if (only_ak(r[i].f, ctx))
        {
            content_role(r + i, ctx);
            continue;
        }
        /* (x + a)(x - a): the sources */
        fmpz_mpoly_mul(t, x, x, ctx);
        fmpz_mpoly_mul(u, a, a, ctx);
        fmpz_mpoly_sub(t, t, u, ctx);
        if (fmpz_mpoly_divides(q, t, r[i].f, ctx))
        {
            r[i].role = ATLAS_ROLE_SOURCE;
            snprintf(r[i].why, sizeof r[i].why, "divides x^2 - a^2: a source (D1 D2 = 0 at y = 0)");
            continue;
        }
        /* ((x+a)^2 - 1)((x-a)^2 - 1): the contact abscissae */
        fmpz_mpoly_add(t, x, a, ctx);
        fmpz_mpoly_mul(t, t, t, ctx);
        fmpz_mpoly_sub(t, t, one, ctx);
        fmpz_mpoly_sub(u, x, a, ctx);
        fmpz_mpoly_mul(u, u, u, ctx);
        fmpz_mpoly_sub(u, u, one, ctx);
        fmpz_mpoly_mul(t, t, u, ctx);
        if (fmpz_mpoly_divides(q, t, r[i].f, ctx))
        {
            r[i].role = ATLAS_ROLE_CONTACT;
            snprintf(r[i].why, sizeof r[i].why, "divides (D1 - 1)(D2 - 1) at y = 0: a contact abscissa");
            continue;
        }
        /* N3(x, 0) = (a^2 + 1 - x^2)^2 */
        fmpz_mpoly_mul(t, a, a, ctx);
        fmpz_mpoly_add(t, t, one, ctx);
        fmpz_mpoly_mul(u, x, x, ctx);
        fmpz_mpoly_sub(t, t, u, ctx);
        if (fmpz_mpoly_divides(q, t, r[i].f, ctx))
        {
            r[i].role = ATLAS_ROLE_N3;
            snprintf(r[i].why, sizeof r[i].why, "divides a^2 + 1 - x^2: N3(x, 0) = 0 there, x^2 = a^2 + 1 lies inside a "
                                                "disc ((a - 1)^2 < a^2 + 1 < (a + 1)^2 for a > 0)");
            continue;
        }
        r[i].role = ATLAS_ROLE_CARRIER;
        snprintf(r[i].why, sizeof r[i].why, "no factor of the denominator: carries the on-axis equilibria");
        fmpz_mpoly_mul(L5, L5, r[i].f, ctx);
    }
    fmpz_mpoly_clear(x, ctx); fmpz_mpoly_clear(a, ctx); fmpz_mpoly_clear(one, ctx);
    fmpz_mpoly_clear(t, ctx); fmpz_mpoly_clear(u, ctx); fmpz_mpoly_clear(q, ctx);
}

/* The closed form on Q = 0: Y = (U0 + V0 x)/W with Y linear in x modulo Q
   (the pairing of the two roots of Q with those of T2 is Galois invariant).
   v^2 = disc(T2) lc(Q)^2 / (disc(Q) lc(T2)^2) must be a square; the sign of
   v is the one for which Q divides the cleared P(x, Y(x)) and G(x, Y(x)). */
static int closed_form(poly_atlas_elim_t E, const poly_atlas_system_t S)
{
    const fmpz_mpoly_ctx_struct *ctx = S->ctx;
    fmpz_mpoly_t lq, bq, cq, lt, bt, ct, dq, dt, num, den, g, sn, sd, t, u;
    fmpz_mpoly_struct *all[15] = { lq, bq, cq, lt, bt, ct, dq, dt, num, den, g, sn, sd, t, u };
    int ok = 0;
    for (int i = 0; i < 15; i++)
        fmpz_mpoly_init(all[i], ctx);
    coeff(lq, E->Q, ATLAS_VAR_X, 2, ctx); coeff(bq, E->Q, ATLAS_VAR_X, 1, ctx); coeff(cq, E->Q, ATLAS_VAR_X, 0, ctx);
    coeff(lt, E->T2, ATLAS_VAR_Y, 2, ctx); coeff(bt, E->T2, ATLAS_VAR_Y, 1, ctx); coeff(ct, E->T2, ATLAS_VAR_Y, 0, ctx);
    /* discriminants */
    fmpz_mpoly_mul(dq, bq, bq, ctx); fmpz_mpoly_mul(t, lq, cq, ctx); fmpz_mpoly_scalar_mul_si(t, t, 4, ctx);
    fmpz_mpoly_sub(dq, dq, t, ctx);
    fmpz_mpoly_mul(dt, bt, bt, ctx); fmpz_mpoly_mul(t, lt, ct, ctx); fmpz_mpoly_scalar_mul_si(t, t, 4, ctx);
    fmpz_mpoly_sub(dt, dt, t, ctx);
    fmpz_mpoly_mul(num, lq, lq, ctx); fmpz_mpoly_mul(num, num, dt, ctx);
    fmpz_mpoly_mul(den, lt, lt, ctx); fmpz_mpoly_mul(den, den, dq, ctx);
    fmpz_mpoly_gcd(g, num, den, ctx);
    fmpz_mpoly_divides(num, num, g, ctx);
    fmpz_mpoly_divides(den, den, g, ctx);
    if (fmpz_sgn(fmpz_mpoly_leadcoeff(den)) < 0)
    {
        fmpz_mpoly_neg(num, num, ctx);
        fmpz_mpoly_neg(den, den, ctx);
    }
    if (!fmpz_mpoly_sqrt(sn, num, ctx) || !fmpz_mpoly_sqrt(sd, den, ctx))
    {
        snprintf(E->reason, sizeof E->reason, "v^2 is not a square of a rational function in (a, k)");
        goto done;
    }
    for (int s = 1; s >= -1 && !ok; s -= 2)
    {
        /* Y = -bt/(2 lt) + v (bq/(2 lq) + x), v = s sn/sd:
           W = 2 lt lq sd, U0 = -bt lq sd + s sn bq lt, V0 = 2 s sn lt lq */
        fmpz_mpoly_mul(E->W, lt, lq, ctx); fmpz_mpoly_mul(E->W, E->W, sd, ctx); fmpz_mpoly_scalar_mul_si(E->W, E->W, 2, ctx);
        fmpz_mpoly_mul(E->U0, bt, lq, ctx); fmpz_mpoly_mul(E->U0, E->U0, sd, ctx); fmpz_mpoly_neg(E->U0, E->U0, ctx);
        fmpz_mpoly_mul(t, sn, bq, ctx); fmpz_mpoly_mul(t, t, lt, ctx); fmpz_mpoly_scalar_mul_si(t, t, s, ctx);
        fmpz_mpoly_add(E->U0, E->U0, t, ctx);
        fmpz_mpoly_mul(E->V0, sn, lt, ctx); fmpz_mpoly_mul(E->V0, E->V0, lq, ctx); fmpz_mpoly_scalar_mul_si(E->V0, E->V0, 2 * s, ctx);
        /* lowest terms */
        fmpz_mpoly_gcd(g, E->U0, E->V0, ctx);
        fmpz_mpoly_gcd(g, g, E->W, ctx);
        fmpz_mpoly_divides(E->U0, E->U0, g, ctx);
        fmpz_mpoly_divides(E->V0, E->V0, g, ctx);
        fmpz_mpoly_divides(E->W, E->W, g, ctx);
        if (fmpz_sgn(fmpz_mpoly_leadcoeff(E->W)) < 0)
        {
            fmpz_mpoly_neg(E->U0, E->U0, ctx); fmpz_mpoly_neg(E->V0, E->V0, ctx); fmpz_mpoly_neg(E->W, E->W, ctx);
        }
        poly_atlas_subst_Y(t, S->P, E->U0, E->V0, E->W, ctx);
        poly_atlas_subst_Y(u, S->G, E->U0, E->V0, E->W, ctx);
        ok = fmpz_mpoly_divides(g, t, E->Q, ctx) && fmpz_mpoly_divides(g, u, E->Q, ctx);
    }
    if (!ok)
        snprintf(E->reason, sizeof E->reason, "Q does not divide P(x, Y(x)) or G(x, Y(x)) for either sign of v");
done:
    for (int i = 0; i < 15; i++)
        fmpz_mpoly_clear(all[i], ctx);
    return ok;
}

void poly_atlas_elim_init(poly_atlas_elim_t E, const poly_atlas_system_t S)
{
    const fmpz_mpoly_ctx_struct *ctx = S->ctx;
    double t0 = foilx_wall_seconds(), t1;
    memset(E, 0, sizeof *E);
    fmpz_mpoly_init(E->L5, ctx); fmpz_mpoly_init(E->Q, ctx); fmpz_mpoly_init(E->T2, ctx);
    fmpz_mpoly_init(E->U0, ctx); fmpz_mpoly_init(E->V0, ctx); fmpz_mpoly_init(E->W, ctx);
    fmpz_mpoly_one(E->L5, ctx);
    E->ok = 0;
    if (!S->ok)
    {
        snprintf(E->reason, sizeof E->reason, "the system was not derived");
        E->fL = E->fS = E->fT = NULL;
        return;
    }
    fmpz_mpoly_t Sx, Ty;
    fmpz_mpoly_factor_t F;
    fmpz_mpoly_init(Sx, ctx); fmpz_mpoly_init(Ty, ctx);
    t1 = foilx_wall_seconds();
    fmpz_mpoly_resultant(Sx, S->P, S->G, ATLAS_VAR_Y, ctx);
    E->sec_resultant_y = foilx_wall_seconds() - t1;
    t1 = foilx_wall_seconds();
    fmpz_mpoly_resultant(Ty, S->P, S->G, ATLAS_VAR_X, ctx);
    E->sec_resultant_x = foilx_wall_seconds() - t1;
    E->lenS = fmpz_mpoly_length(Sx, ctx);
    E->lenT = fmpz_mpoly_length(Ty, ctx);
    for (int v = 0; v < 4; v++)
    {
        E->degS[v] = fmpz_mpoly_degree_si(Sx, v, ctx);
        E->degT[v] = fmpz_mpoly_degree_si(Ty, v, ctx);
    }
    t1 = foilx_wall_seconds();
    fmpz_mpoly_factor_init(F, ctx);
    int fok = fmpz_mpoly_factor(F, S->L, ctx);
    E->fL = take_factors(&E->nL, F, ctx);
    fok &= fmpz_mpoly_factor(F, Sx, ctx);
    E->fS = take_factors(&E->nS, F, ctx);
    fok &= fmpz_mpoly_factor(F, Ty, ctx);
    E->fT = take_factors(&E->nT, F, ctx);
    fmpz_mpoly_factor_clear(F, ctx);
    E->sec_factor = foilx_wall_seconds() - t1;
    fmpz_mpoly_clear(Sx, ctx); fmpz_mpoly_clear(Ty, ctx);
    if (!fok)
    {
        snprintf(E->reason, sizeof E->reason, "a factorisation failed");
        goto out;
    }
    t1 = foilx_wall_seconds();
    classify_L(E->fL, E->nL, E->L5, S);

    /* S: factors in (a, k) alone, linear factors x = X/Xd (their fibres: the
       gcd of P and G there, each factor a point Y = Yn/Yd to classify), and
       the carrier Q (degree >= 2 in x) */
    fmpz_mpoly_t X, Xd, Pf, Gf, g, Yn, Yd;
    fmpz_mpoly_init(X, ctx); fmpz_mpoly_init(Xd, ctx); fmpz_mpoly_init(Pf, ctx); fmpz_mpoly_init(Gf, ctx);
    fmpz_mpoly_init(g, ctx); fmpz_mpoly_init(Yn, ctx); fmpz_mpoly_init(Yd, ctx);
    int nQ = 0, nT2 = 0, bad = 0;
    fmpz_mpoly_struct *fib = NULL;   /* fibre factors (in Y, a, k) with their roles */
    int *fibrole = NULL;
    slong nfib = 0;
    for (slong i = 0; i < E->nS; i++)
    {
        poly_atlas_factor_struct *r = E->fS + i;
        slong d = fmpz_mpoly_degree_si(r->f, ATLAS_VAR_X, ctx);
        if (d <= 0)
        {
            content_role(r, ctx);
            continue;
        }
        if (d >= 2)
        {
            r->role = ATLAS_ROLE_CARRIER;
            snprintf(r->why, sizeof r->why, "the x of the off-axis branch (Y = (U0 + V0 x)/W on it)");
            fmpz_mpoly_set(E->Q, r->f, ctx);
            nQ++;
            continue;
        }
        coeff(Xd, r->f, ATLAS_VAR_X, 1, ctx);
        coeff(X, r->f, ATLAS_VAR_X, 0, ctx);
        fmpz_mpoly_neg(X, X, ctx);
        subst_frac(Pf, S->P, ATLAS_VAR_X, X, Xd, ctx);
        subst_frac(Gf, S->G, ATLAS_VAR_X, X, Xd, ctx);
        fmpz_mpoly_gcd(g, Pf, Gf, ctx);
        fmpz_mpoly_factor_t H;
        fmpz_mpoly_factor_init(H, ctx);
        fmpz_mpoly_factor(H, g, ctx);
        int role = -1;
        size_t used = 0;
        char *xs = fmpz_mpoly_get_str_pretty(r->f, poly_atlas_var_names(), ctx);
        used += snprintf(r->why + used, sizeof r->why - used, "over %s = 0:", xs);
        flint_free(xs);
        for (slong j = 0; j < H->num; j++)
        {
            if (fmpz_mpoly_degree_si(H->poly + j, ATLAS_VAR_Y, ctx) != 1)
            {
                if (only_ak(H->poly + j, ctx))
                    continue;
                bad = 1;
                continue;
            }
            coeff(Yd, H->poly + j, ATLAS_VAR_Y, 1, ctx);
            coeff(Yn, H->poly + j, ATLAS_VAR_Y, 0, ctx);
            fmpz_mpoly_neg(Yn, Yn, ctx);
            char why[200];
            int pr = point_role(why, sizeof why, X, Xd, Yn, Yd, ctx);
            if (pr == ATLAS_ROLE_UNKNOWN)
                bad = 1;
            /* a fibre with several kinds of spurious point keeps the first kind; its why lists all */
            if (role < 0 || pr == ATLAS_ROLE_UNKNOWN)
                role = pr;
            char *ys = fmpz_mpoly_get_str_pretty(H->poly + j, poly_atlas_var_names(), ctx);
            if (used < sizeof r->why)
                used += snprintf(r->why + used, sizeof r->why - used, " %s = 0 (%s)", ys, poly_atlas_role_name(pr));
            flint_free(ys);
            fib = flint_realloc(fib, (nfib + 1) * sizeof(fmpz_mpoly_struct));
            fibrole = flint_realloc(fibrole, (nfib + 1) * sizeof(int));
            fmpz_mpoly_init(fib + nfib, ctx);
            fmpz_mpoly_set(fib + nfib, H->poly + j, ctx);
            fibrole[nfib++] = pr;
            r->nfibre++;
        }
        r->role = role < 0 ? ATLAS_ROLE_UNKNOWN : role;
        fmpz_mpoly_factor_clear(H, ctx);
    }
    /* T: factors in (a, k) alone, the fibre factors found above, the carrier T2 */
    for (slong i = 0; i < E->nT; i++)
    {
        poly_atlas_factor_struct *r = E->fT + i;
        slong d = fmpz_mpoly_degree_si(r->f, ATLAS_VAR_Y, ctx);
        if (d <= 0)
        {
            content_role(r, ctx);
            continue;
        }
        if (d >= 2)
        {
            r->role = ATLAS_ROLE_CARRIER;
            snprintf(r->why, sizeof r->why, "the y^2 of the off-axis branch");
            fmpz_mpoly_set(E->T2, r->f, ctx);
            nT2++;
            continue;
        }
        for (slong j = 0; j < nfib; j++)
        {
            fmpz_mpoly_neg(g, fib + j, ctx);
            if (fmpz_mpoly_equal(r->f, fib + j, ctx) || fmpz_mpoly_equal(r->f, g, ctx))
            {
                r->role = fibrole[j];
                snprintf(r->why, sizeof r->why, "the y^2 of a fibre of a linear factor of Res_Y(P, G) (%s)",
                         poly_atlas_role_name(fibrole[j]));
            }
        }
        if (r->role == ATLAS_ROLE_UNKNOWN)
            bad = 1;
    }
    for (slong j = 0; j < nfib; j++)
        fmpz_mpoly_clear(fib + j, ctx);
    flint_free(fib);
    flint_free(fibrole);
    fmpz_mpoly_clear(X, ctx); fmpz_mpoly_clear(Xd, ctx); fmpz_mpoly_clear(Pf, ctx); fmpz_mpoly_clear(Gf, ctx);
    fmpz_mpoly_clear(g, ctx); fmpz_mpoly_clear(Yn, ctx); fmpz_mpoly_clear(Yd, ctx);
    for (slong i = 0; i < E->nS; i++)
        bad |= E->fS[i].role == ATLAS_ROLE_UNKNOWN;
    for (slong i = 0; i < E->nL; i++)
        bad |= E->fL[i].role == ATLAS_ROLE_UNKNOWN;
    if (nQ != 1 || nT2 != 1 || fmpz_mpoly_degree_si(E->Q, ATLAS_VAR_X, ctx) != 2
        || fmpz_mpoly_degree_si(E->T2, ATLAS_VAR_Y, ctx) != 2)
        snprintf(E->reason, sizeof E->reason, "the off-axis carriers are not one quadratic in x and one in y^2");
    else if (bad)
        snprintf(E->reason, sizeof E->reason, "a factor is not explained by an identity");
    else if (closed_form(E, S))
        E->ok = 1;
    E->sec_closed = foilx_wall_seconds() - t1;
out:
    E->sec_total = foilx_wall_seconds() - t0;
}

void poly_atlas_elim_clear(poly_atlas_elim_t E, const poly_atlas_system_t S)
{
    const fmpz_mpoly_ctx_struct *ctx = S->ctx;
    poly_atlas_factor_struct *lists[3] = { E->fL, E->fS, E->fT };
    slong ns[3] = { E->nL, E->nS, E->nT };
    for (int l = 0; l < 3; l++)
    {
        for (slong i = 0; i < ns[l]; i++)
            fmpz_mpoly_clear(lists[l][i].f, ctx);
        flint_free(lists[l]);
    }
    fmpz_mpoly_clear(E->L5, ctx); fmpz_mpoly_clear(E->Q, ctx); fmpz_mpoly_clear(E->T2, ctx);
    fmpz_mpoly_clear(E->U0, ctx); fmpz_mpoly_clear(E->V0, ctx); fmpz_mpoly_clear(E->W, ctx);
}
