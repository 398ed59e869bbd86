/* The certified count at an algebraic point a* of the edge k = 1 (q1 = q2;
   notes/atlas.md, "The edge k = 1 at its irrational critical values").

   Exact, in Calcium's qqbar: the claim of Sec. 2.1 is proven for all a > 0
   (bif_claim_axes: every equilibrium lies on y = 0 or on x = 0), so the
   equilibria at a* are the real roots x of L(x, a*) = P(x, 0, a*) and the
   roots Y = y^2 > 0 of G(0, Y, a*), kept when strictly outside both closed
   discs. The irreducible factors of L and of G(0, Y, a) over Q are solved in
   radicals (degree <= 2 in x, or in x^2 when even), so every root is an exact
   algebraic number and every test (real, on a circle, multiple) is decided.
   The Hessian is diagonal there (U_x vanishes on x = 0 as P = x P/x, U_y on
   y = 0); its signs come from Arb balls over the exact points, and a sign
   that stays unproven is zero exactly when its polynomial vanishes there
   (U_xx on y = 0: a multiple root of L; U_yy on y = 0: G(x, 0) = 0; U_yy on
   x = 0: a multiple root in Y; U_xx on x = 0: (P/x)(0, Y) = 0). */
#include <string.h>
#include <flint/fmpq_poly.h>
#include <flint/fmpq_mpoly_factor.h>
#include <calcium/qqbar.h>
#include "cont_atlas.h"
#include "model.h"

#define EDGE_MAXROOT 64
#define EDGE_PREC_MAX 8192

typedef struct
{
    qqbar_struct v[EDGE_MAXROOT];
    slong mult[EDGE_MAXROOT];
    slong n;
}
rootlist;

static void rootlist_init(rootlist *r)
{
    for (slong i = 0; i < EDGE_MAXROOT; i++)
        qqbar_init(r->v + i);
    r->n = 0;
}

static void rootlist_clear(rootlist *r)
{
    for (slong i = 0; i < EDGE_MAXROOT; i++)
        qqbar_clear(r->v + i);
}

static int rootlist_add(rootlist *r, const qqbar_t z, slong m)
{
    for (slong i = 0; i < r->n; i++)
        if (qqbar_equal(r->v + i, z))
        {
            r->mult[i] += m;
            return 1;
        }
    if (r->n == EDGE_MAXROOT)
        return 0;
    qqbar_set(r->v + r->n, z);
    r->mult[r->n++] = m;
    return 1;
}

/* f(a*) for f in Q[a] given as an fmpq_mpoly in which only a occurs */
static void eval_a(qqbar_t res, const fmpq_mpoly_t f, const qqbar_t a, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_poly_t q;
    fmpq_poly_init(q);
    if (fmpq_mpoly_is_zero(f, ctx))
        qqbar_zero(res);
    else
    {
        fmpq_mpoly_get_fmpq_poly(q, f, BIF_VAR_A, ctx);
        qqbar_evaluate_fmpq_poly(res, q, a);
    }
    fmpq_poly_clear(q);
}

/* the coefficients c[0..d] in the variable v of f(v, a*), f in Q[v, a] */
static slong coeffs_at(qqbar_ptr c, slong dmax, const fmpq_mpoly_t f, slong v, const qqbar_t a,
                       const fmpq_mpoly_ctx_t ctx)
{
    slong d = fmpq_mpoly_degree_si(f, v, ctx);
    if (d > dmax)
        return -2;
    fmpq_mpoly_t C;
    fmpq_mpoly_init(C, ctx);
    for (slong j = 0; j <= d; j++)
    {
        ulong e = (ulong) j;
        fmpq_mpoly_get_coeff_vars_ui(C, f, &v, &e, 1, ctx);
        eval_a(c + j, C, a, ctx);
    }
    fmpq_mpoly_clear(C, ctx);
    while (d >= 0 && qqbar_is_zero(c + d))
        d--;
    return d;   /* -1: f(., a*) is zero */
}

/* the roots of c2 t^2 + c1 t + c0 (c2 != 0) or c1 t + c0 */
static int solve_le2(qqbar_ptr t, slong *m, slong *nt, qqbar_srcptr c, slong d)
{
    qqbar_t D, u;
    qqbar_init(D);
    qqbar_init(u);
    *nt = 0;
    if (d == 1)
    {
        qqbar_div(t + 0, c + 0, c + 1);
        qqbar_neg(t + 0, t + 0);
        m[0] = 1;
        *nt = 1;
    }
    else if (d == 2)
    {
        qqbar_mul(D, c + 1, c + 1);
        qqbar_mul(u, c + 0, c + 2);
        qqbar_mul_2exp_si(u, u, 2);
        qqbar_sub(D, D, u);
        qqbar_mul_2exp_si(u, c + 2, 1);
        if (qqbar_is_zero(D))
        {
            qqbar_div(t + 0, c + 1, u);
            qqbar_neg(t + 0, t + 0);
            m[0] = 2;
            *nt = 1;
        }
        else
        {
            qqbar_sqrt(D, D);
            qqbar_sub(t + 0, D, c + 1);
            qqbar_div(t + 0, t + 0, u);
            qqbar_add(t + 1, D, c + 1);
            qqbar_neg(t + 1, t + 1);
            qqbar_div(t + 1, t + 1, u);
            m[0] = m[1] = 1;
            *nt = 2;
        }
    }
    qqbar_clear(D);
    qqbar_clear(u);
    return d == 1 || d == 2;
}

/* every root of f(v, a*) in radicals, added to r with multiplicity e times its
   own; 0 when f(., a*) vanishes identically or its degree in v (in v^2 when f
   is even in v) exceeds 2 */
static int roots_at(rootlist *r, const fmpq_mpoly_t f, slong e, slong v, const qqbar_t a, const fmpq_mpoly_ctx_t ctx)
{
    qqbar_struct c[5], h[3], t[2];
    slong m[2], nt = 0;
    int ok = 0;
    for (int i = 0; i < 5; i++)
        qqbar_init(c + i);
    for (int i = 0; i < 3; i++)
        qqbar_init(h + i);
    qqbar_init(t + 0);
    qqbar_init(t + 1);
    slong d = coeffs_at(c, 4, f, v, a, ctx);
    if (d < 0)
        goto done;   /* identically zero at a*, or of degree > 4 */
    if (d == 0)
    {
        ok = 1;
        goto done;
    }
    int even = 1;
    for (slong j = 1; j <= d; j += 2)
        even &= qqbar_is_zero(c + j);
    if (!even)
    {
        if (d > 2 || !solve_le2(t, m, &nt, c, d))
            goto done;
        ok = 1;
        for (slong i = 0; i < nt && ok; i++)
            ok = rootlist_add(r, t + i, e * m[i]);
        goto done;
    }
    /* f = g(v^2), g of degree d / 2 <= 2 */
    for (slong j = 0; j <= d / 2; j++)
        qqbar_set(h + j, c + 2 * j);
    if (!solve_le2(t, m, &nt, h, d / 2))
        goto done;
    ok = 1;
    for (slong i = 0; i < nt && ok; i++)
    {
        if (qqbar_is_zero(t + i))
        {
            ok = rootlist_add(r, t + i, 2 * e * m[i]);
            continue;
        }
        qqbar_sqrt(h + 0, t + i);
        ok = rootlist_add(r, h + 0, e * m[i]);
        qqbar_neg(h + 0, h + 0);
        ok = ok && rootlist_add(r, h + 0, e * m[i]);
    }
done:
    for (int i = 0; i < 5; i++)
        qqbar_clear(c + i);
    for (int i = 0; i < 3; i++)
        qqbar_clear(h + i);
    qqbar_clear(t + 0);
    qqbar_clear(t + 1);
    return ok;
}

/* the roots of f(v, a*) over the irreducible factors of f in Q[v, a] */
static int all_roots(rootlist *r, char *why, size_t wn, const fmpq_mpoly_t f, slong v, const qqbar_t a,
                     const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_factor_t F;
    fmpq_mpoly_factor_init(F, ctx);
    int ok = fmpq_mpoly_factor(F, f, ctx);
    if (!ok)
        snprintf(why, wn, "the factorisation failed");
    for (slong i = 0; i < F->num && ok; i++)
        if (!(ok = roots_at(r, F->poly + i, fmpz_get_si(F->exp + i), v, a, ctx)))
            snprintf(why, wn, "a factor vanishes identically at a* or is not solvable by one square root "
                              "(degree %ld)", (long) fmpq_mpoly_degree_si(F->poly + i, v, ctx));
    fmpq_mpoly_factor_clear(F, ctx);
    return ok;
}

/* f(x*, Y*, a*) = 0 exactly, f in Q[x, Y, a] */
static int vanishes_at(const fmpq_mpoly_t f, const qqbar_t x, const qqbar_t Y, const qqbar_t a,
                       const fmpq_mpoly_ctx_t ctx)
{
    slong dx = fmpq_mpoly_degree_si(f, BIF_VAR_X, ctx), dy = fmpq_mpoly_degree_si(f, BIF_VAR_Y, ctx);
    fmpq_mpoly_t C;
    qqbar_t s, c, q;
    fmpq_mpoly_init(C, ctx);
    qqbar_init(s); qqbar_init(c); qqbar_init(q);
    /* Horner in x over Horner in Y, the coefficients in a at a* */
    qqbar_zero(s);
    for (slong i = dx; i >= 0; i--)
    {
        qqbar_zero(q);
        for (slong j = dy; j >= 0; j--)
        {
            slong vars[2] = { BIF_VAR_X, BIF_VAR_Y };
            ulong ex[2] = { (ulong) i, (ulong) j };
            fmpq_mpoly_get_coeff_vars_ui(C, f, vars, ex, 2, ctx);
            eval_a(c, C, a, ctx);
            qqbar_mul(q, q, Y);
            qqbar_add(q, q, c);
        }
        qqbar_mul(s, s, x);
        qqbar_add(s, s, q);
    }
    int z = qqbar_is_zero(s);
    fmpq_mpoly_clear(C, ctx);
    qqbar_clear(s); qqbar_clear(c); qqbar_clear(q);
    return z;
}

/* sign of (x* -+ a*)^2 + Y* - R^2 on both sides: 1 outside both closed discs, 0 not */
static int outside_exact(const qqbar_t x, const qqbar_t Y, const qqbar_t a, const fmpq *R)
{
    qqbar_t d, R2;
    qqbar_init(d);
    qqbar_init(R2);
    qqbar_set_fmpq(R2, R);
    qqbar_mul(R2, R2, R2);
    int out = 1;
    for (int s = 0; s < 2 && out; s++)
    {
        if (s)
            qqbar_add(d, x, a);
        else
            qqbar_sub(d, x, a);
        qqbar_mul(d, d, d);
        qqbar_add(d, d, Y);
        qqbar_sub(d, d, R2);
        out = qqbar_sgn_re(d) > 0;
    }
    qqbar_clear(d);
    qqbar_clear(R2);
    return out;
}

static int ball_sign(const arb_t b)
{
    return arb_is_positive(b) ? 1 : arb_is_negative(b) ? -1 : 0;
}

typedef struct
{
    qqbar_t x, Y;              /* the point (y = +-sqrt Y) */
    int on_axis;               /* y = 0 */
    slong mult;                /* its multiplicity as a root of L (on the axis) or of G(0, .) in Y */
    int sxx, syy, decided;     /* signs of U_xx, U_yy (0: proven zero) */
}
edge_eq;

/* the signs of U_xx, U_yy at e: from balls, a ball that contains 0 is 0 only where it is proven */
static int edge_signs(edge_eq *e, const bif_system_t S, const fmpq_mpoly_t Pt, const qqbar_t a, const foilx_params_t p,
                      slong prec0)
{
    const fmpq_mpoly_ctx_struct *ctx = S->ctx;
    int zxx = -1, zyy = -1;    /* exact zero: -1 not tested yet */
    arb_t xb, yb, ab;
    arb_struct h[3];
    qqbar_t y, zero;
    model_arb_t M;
    arb_init(xb); arb_init(yb); arb_init(ab);
    for (int i = 0; i < 3; i++)
        arb_init(h + i);
    qqbar_init(y);
    qqbar_init(zero);
    qqbar_sqrt(y, e->Y);
    e->decided = 0;
    for (slong prec = prec0; prec <= EDGE_PREC_MAX && !e->decided; prec *= 2)
    {
        model_arb_init(M, p, prec);
        qqbar_get_arb(ab, a, prec);
        arb_set(M->a, ab);
        qqbar_get_arb(xb, e->x, prec);
        qqbar_get_arb(yb, y, prec);
        model_arb_eval(NULL, NULL, h, M, xb, yb, prec);
        model_arb_clear(M);
        e->sxx = ball_sign(h + 0);
        e->syy = ball_sign(h + 2);
        if (e->sxx == 0 && zxx < 0)
            zxx = e->on_axis ? e->mult >= 2 : vanishes_at(Pt, zero, e->Y, a, ctx);
        if (e->syy == 0 && zyy < 0)
            zyy = e->on_axis ? vanishes_at(S->G, e->x, zero, a, ctx) : e->mult >= 2;
        e->decided = (e->sxx != 0 || zxx == 1) && (e->syy != 0 || zyy == 1);
    }
    arb_clear(xb); arb_clear(yb); arb_clear(ab);
    for (int i = 0; i < 3; i++)
        arb_clear(h + i);
    qqbar_clear(y);
    qqbar_clear(zero);
    return e->decided;
}

static void deg_append(char *deg, size_t degn, const char *s)
{
    size_t n = strlen(deg);
    if (n + 3 < degn)
        snprintf(deg + n, degn - n, "%s%s", n ? "; " : "", s);
}

static const char *sign_word(int s)
{
    return s > 0 ? "> 0" : s < 0 ? "< 0" : "= 0";
}

int atlas_edge_count(atlas_count_struct *c, char *deg, size_t degn, const bif_system_t S, const fmpz_poly_t apoly,
                     const arb_t aball, slong prec)
{
    memset(c, 0, sizeof *c);
    c->status = ATLAS_ERROR;
    if (degn > 0)
        deg[0] = '\0';
    if (!S->ok || !fmpq_equal(S->q1, S->q2) || fmpq_is_zero(S->q1) || fmpz_poly_degree(apoly) < 1 || !arb_is_finite(aball)
        || prec < 32)
    {
        snprintf(c->reason, sizeof c->reason, "refused: the system of q1 = q2 != 0 and an irreducible polynomial "
                                              "with a finite ball are needed");
        return c->status;
    }
    c->status = ATLAS_UNDECIDED;
    const fmpq_mpoly_ctx_struct *ctx = S->ctx;
    char why[200];
    qqbar_t a, zero;
    rootlist RL, RG;
    fmpq_mpoly_t xv, Pt, G0;
    edge_eq *eq = NULL;
    slong neq = 0;
    foilx_params_t p;
    qqbar_init(a); qqbar_init(zero);
    rootlist_init(&RL);
    rootlist_init(&RG);
    fmpq_mpoly_init(xv, ctx); fmpq_mpoly_init(Pt, ctx); fmpq_mpoly_init(G0, ctx);
    foilx_params_init(p);
    fmpq_set(p->q1, S->q1);
    fmpq_set(p->q2, S->q2);
    fmpq_set(p->R, S->R);
    /* every equilibrium on an axis, for all a > 0 */
    char claim[512];
    if (!bif_claim_axes(claim, sizeof claim, S))
    {
        snprintf(c->reason, sizeof c->reason, "the claim that all equilibria lie on the axes is not proven: %.120s", claim);
        goto done;
    }
    /* a*: the one real root of apoly in aball, positive */
    int got = atlas_root_in_ball_qqbar(a, apoly, aball);
    if (got != 1 || qqbar_sgn_re(a) <= 0)
    {
        snprintf(c->reason, sizeof c->reason, got < 0 ? "refused: the polynomial of a* is not irreducible"
                                              : "refused: the ball does not hold exactly one real root of the polynomial "
                                                "of a*, positive");
        c->status = ATLAS_ERROR;
        goto done;
    }
    /* on y = 0: the roots of L(x, a*); on x = 0: the roots Y of G(0, Y, a*) */
    if (!all_roots(&RL, why, sizeof why, S->L, BIF_VAR_X, a, ctx))
    {
        snprintf(c->reason, sizeof c->reason, "on y = 0: %.170s", why);
        goto done;
    }
    fmpq_mpoly_gen(xv, BIF_VAR_X, ctx);
    if (!fmpq_mpoly_divides(Pt, S->P, xv, ctx))
    {
        snprintf(c->reason, sizeof c->reason, "P is not divisible by x");
        goto done;
    }
    fmpq_t zq;
    fmpq_init(zq);
    fmpq_mpoly_evaluate_one_fmpq(G0, S->G, BIF_VAR_X, zq, ctx);
    fmpq_clear(zq);
    if (!all_roots(&RG, why, sizeof why, G0, BIF_VAR_Y, a, ctx))
    {
        snprintf(c->reason, sizeof c->reason, "on x = 0: %.170s", why);
        goto done;
    }
    eq = flint_calloc(RL.n + RG.n + 1, sizeof(edge_eq));
    for (slong i = 0; i < RL.n; i++)
    {
        if (!qqbar_is_real(RL.v + i) || !outside_exact(RL.v + i, zero, a, S->R))
            continue;
        edge_eq *e = eq + neq++;
        qqbar_init(e->x); qqbar_init(e->Y);
        qqbar_set(e->x, RL.v + i);
        e->on_axis = 1;
        e->mult = RL.mult[i];
    }
    for (slong i = 0; i < RG.n; i++)
    {
        if (!qqbar_is_real(RG.v + i) || qqbar_sgn_re(RG.v + i) <= 0 || !outside_exact(zero, RG.v + i, a, S->R))
            continue;
        edge_eq *e = eq + neq++;
        qqbar_init(e->x); qqbar_init(e->Y);
        qqbar_set(e->Y, RG.v + i);
        e->on_axis = 0;
        e->mult = RG.mult[i];
    }
    /* types: the Hessian is diagonal on the axes */
    for (slong i = 0; i < neq; i++)
    {
        edge_eq *e = eq + i;
        slong w = e->on_axis ? 1 : 2;   /* a pair y -> -y off the axis */
        if (e->on_axis)
            c->n_axis++;
        else
            c->n_off += 2;
        if (!edge_signs(e, S, Pt, a, p, prec))
        {
            c->n_type_undecided += w;
            continue;
        }
        if (e->sxx != 0 && e->syy != 0)
        {
            if (e->sxx > 0 && e->syy > 0)
                c->n_min += w;
            else if (e->sxx < 0 && e->syy < 0)
                c->n_max += w;
            else
                c->n_saddle += w;
            continue;
        }
        char s[160];
        c->n_degenerate += w;
        if (e->on_axis)
        {
            arb_t xb;
            arb_init(xb);
            qqbar_get_arb(xb, e->x, 64);
            char *xs = arb_get_str(xb, 10, ARB_STR_NO_RADIUS);
            snprintf(s, sizeof s, "1 on y = 0 at x ~ %s: %s (U_xx %s, U_yy %s)", xs,
                     e->syy == 0 && e->sxx != 0 ? "pitchfork centre" : e->sxx == 0 && e->syy != 0 ? "fold on y = 0"
                                                                                        : "doubly degenerate",
                     sign_word(e->sxx), sign_word(e->syy));
            flint_free(xs);
            arb_clear(xb);
        }
        else
        {
            arb_t yb;
            qqbar_t y;
            arb_init(yb);
            qqbar_init(y);
            qqbar_sqrt(y, e->Y);
            qqbar_get_arb(yb, y, 64);
            char *ys = arb_get_str(yb, 10, ARB_STR_NO_RADIUS);
            snprintf(s, sizeof s, "2 on x = 0 at y ~ +-%s (a pair y -> -y): %s (U_xx %s, U_yy %s)", ys,
                     e->syy == 0 && e->sxx != 0 ? "fold on x = 0, each a degenerate saddle-node"
                     : e->sxx == 0 && e->syy != 0 ? "pitchfork centre in x" : "doubly degenerate",
                     sign_word(e->sxx), sign_word(e->syy));
            flint_free(ys);
            arb_clear(yb);
            qqbar_clear(y);
        }
        deg_append(deg, degn, s);
    }
    if (c->n_type_undecided == 0)
    {
        c->status = ATLAS_OK;
        snprintf(c->reason, sizeof c->reason, "counted exactly on the axes (q1 = q2: every equilibrium on y = 0 or x = 0, "
                                              "proven; roots in radicals, qqbar)");
    }
    else
        snprintf(c->reason, sizeof c->reason, "the count is exact, %ld types undecided to %d bits",
                 (long) c->n_type_undecided, EDGE_PREC_MAX);
done:
    for (slong i = 0; i < neq; i++)
    {
        qqbar_clear(eq[i].x);
        qqbar_clear(eq[i].Y);
    }
    flint_free(eq);
    qqbar_clear(a); qqbar_clear(zero);
    rootlist_clear(&RL);
    rootlist_clear(&RG);
    fmpq_mpoly_clear(xv, ctx); fmpq_mpoly_clear(Pt, ctx); fmpq_mpoly_clear(G0, ctx);
    foilx_params_clear(p);
    return c->status;
}
