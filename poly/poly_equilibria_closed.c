/* The closed-form enumeration (poly_eq_closed_attempt; issues 10 and 13):
   the equilibria of a parameter set from the closed forms of the strip
   (poly_system_data.h, poly_closed_data, derived and checked at build time by
   poly/gen/gen_closed.c), without the per-set exact step of the core.
   Proof of completeness and the conditions checked here: notes/poly.md,
   section 8. In short, at the strip point (A, k) = (a/R, q2/q1 or q1/q2):
   on the axis the equilibria are the real roots of L5 outside the discs; off
   the axis every common zero of the cleared system has its x among the roots
   of Res_Y(P, G) = Scont prod lin_i^mult_i Q, and when the exact conditions
   below hold the multiplicity of each root is used up by the known points
   over it (the fibres fib_i, and one closed-form point Y = (U0 + V0 x)/W
   over each root of Q). Any failed condition or undecided sign returns 0
   with the reason, and the caller falls back to the core (or reports
   undecided): nothing is guessed, no float decides. */
#include <stdio.h>
#include <string.h>
#include <flint/fmpq_poly.h>
#include "poly_equilibria_internal.h"
#include "poly_system_data.h"
#include "poly_realroot.h"
#include "poly_classify.h"

/* ------------------------------------------------------------------ */
/* the data at the strip point                                          */

/* the degrees of D in a and in k */
static void degs_ak(slong *La, slong *Lk, const poly_strip_data_poly *D)
{
    for (slong i = 0; i < D->len; i++)
    {
        *La = FLINT_MAX(*La, D->exp[4 * i + 2]);
        *Lk = FLINT_MAX(*Lk, D->exp[4 * i + 3]);
    }
}

/* D(x, Y, A, k) times the positive constant A_d^La k_d^Lk, as a polynomial
   in the variable v (0: x, 1: Y; the other one must not occur). La, Lk:
   at least the degrees of D in a and k (La < 0: D's own, the smallest
   scale, so that the integers stay small: no GMP integer for the usual
   parameters). Returns 0 when the data do not fit. */
static int spec(fmpz_poly_t out, const poly_strip_data_poly *D, int v, const fmpq_t A, const fmpq_t k, slong La,
                slong Lk)
{
    if (La < 0)
    {
        La = Lk = 0;
        degs_ak(&La, &Lk, D);
    }
    fmpz *pa = _fmpz_vec_init(La + 1), *pk = _fmpz_vec_init(Lk + 1);
    fmpz_t c, t;
    fmpz_init(c); fmpz_init(t);
    poly_data_power_table(pa, fmpq_numref(A), fmpq_denref(A), La);
    poly_data_power_table(pk, fmpq_numref(k), fmpq_denref(k), Lk);
    fmpz_poly_zero(out);
    const uint64_t *w = D->limbs;
    int ok = 1;
    for (slong i = 0; i < D->len && ok; i++)
    {
        const unsigned char *e = D->exp + 4 * i;
        w = poly_data_read_coeff(c, w);
        if (e[2] > La || e[3] > Lk || e[1 - v] != 0)
        {
            ok = 0;
            break;
        }
        fmpz_mul(t, pa + e[2], pk + e[3]);
        fmpz_mul(t, t, c);
        fmpz_poly_get_coeff_fmpz(c, out, e[v]);
        fmpz_add(c, c, t);
        fmpz_poly_set_coeff_fmpz(out, e[v], c);
    }
    fmpz_clear(c); fmpz_clear(t);
    _fmpz_vec_clear(pa, La + 1); _fmpz_vec_clear(pk, Lk + 1);
    return ok;
}

/* a polynomial in (a, k) alone: its scaled value */
static int spec_scalar(fmpz_t v, const poly_strip_data_poly *D, const fmpq_t A, const fmpq_t k, slong La, slong Lk)
{
    fmpz_poly_t f;
    fmpz_poly_init(f);
    int ok = spec(f, D, 0, A, k, La, Lk) && fmpz_poly_degree(f) <= 0;
    fmpz_poly_get_coeff_fmpz(v, f, 0);
    fmpz_poly_clear(f);
    return ok;
}

static int squarefree(const fmpz_poly_t f)
{
    fmpz_poly_t d, g;
    fmpz_poly_init(d); fmpz_poly_init(g);
    fmpz_poly_derivative(d, f);
    fmpz_poly_gcd(g, f, d);
    int r = fmpz_poly_degree(g) == 0;
    fmpz_poly_clear(d); fmpz_poly_clear(g);
    return r;
}

/* ------------------------------------------------------------------ */
/* balls in the set's coordinates                                       */

typedef struct
{
    const foilx_params_struct *p;
    int s;              /* +1, or -1 under the mirror x -> -x */
    slong wp;           /* working precision */
    slong bits;         /* target: radius <= 2^-bits max(|mid|, R) */
    arb_t a, R;         /* the set's a and R at wp */
    unsigned drop;      /* test hook: conditions dropped (POLY_EQ_CLOSED_DROP_*) */
}
closed_ctx;

/* x = s R x' */
static void to_set(arb_t x, const arb_t xs, const closed_ctx *C)
{
    arb_mul(x, xs, C->R, C->wp);
    if (C->s < 0)
        arb_neg(x, x);
}

/* the radius of v is at most 2^-bits max(|v|, R) (as the core's boxes) */
static int radius_ok(const arb_t v, const closed_ctx *C)
{
    mag_t m, t;
    mag_init(m); mag_init(t);
    arb_get_mag_lower(m, v);
    arb_get_mag_lower(t, C->R);
    mag_max(m, m, t);
    mag_mul_2exp_si(m, m, -C->bits);
    int r = mag_cmp(arb_radref(v), m) <= 0;
    mag_clear(m); mag_clear(t);
    return r;
}

/* ------------------------------------------------------------------ */
/* the parts of the enumeration                                          */

#define WHY(...) do { snprintf(why, wlen, __VA_ARGS__); goto out; } while (0)

typedef struct
{
    fmpq_t A, k;
    fmpz_poly_t L5, Q, lin[POLY_CLOSED_MAX_LIN], fib[POLY_CLOSED_MAX_LIN];
    fmpz_t Lc, Sc, U0, V0, W, lcG, disc;
    fmpq_t r[POLY_CLOSED_MAX_LIN];   /* the roots of the linear factors */
}
closed_data;

static void data_init(closed_data *d)
{
    fmpq_init(d->A); fmpq_init(d->k);
    fmpz_poly_init(d->L5); fmpz_poly_init(d->Q);
    for (int i = 0; i < POLY_CLOSED_MAX_LIN; i++)
    {
        fmpz_poly_init(d->lin[i]); fmpz_poly_init(d->fib[i]);
        fmpq_init(d->r[i]);
    }
    fmpz_init(d->Lc); fmpz_init(d->Sc); fmpz_init(d->U0); fmpz_init(d->V0); fmpz_init(d->W);
    fmpz_init(d->lcG); fmpz_init(d->disc);
}

static void data_clear(closed_data *d)
{
    fmpq_clear(d->A); fmpq_clear(d->k);
    fmpz_poly_clear(d->L5); fmpz_poly_clear(d->Q);
    for (int i = 0; i < POLY_CLOSED_MAX_LIN; i++)
    {
        fmpz_poly_clear(d->lin[i]); fmpz_poly_clear(d->fib[i]);
        fmpq_clear(d->r[i]);
    }
    fmpz_clear(d->Lc); fmpz_clear(d->Sc); fmpz_clear(d->U0); fmpz_clear(d->V0); fmpz_clear(d->W);
    fmpz_clear(d->lcG); fmpz_clear(d->disc);
}

/* The strip point and the exact conditions (notes/poly.md, section 8, C1-C6).
   Returns 1, or 0 with why set. */
static int closed_exact(closed_data *d, closed_ctx *C, const foilx_params_t p, char *why, size_t wlen)
{
    const poly_closed_data *D = &poly_closed_embedded;
    int ok = 0;
    fmpq_t t, u;
    fmpz_poly_t g, m;
    fmpq_init(t); fmpq_init(u);
    fmpz_poly_init(g); fmpz_poly_init(m);
    if (!D->have)
        WHY("no closed forms embedded");
    /* the strip point: (q1, q2) -> k = q2/q1 (|q2| < |q1|) or q1/q2 under the mirror */
    if (fmpq_is_zero(p->q1) || fmpq_is_zero(p->q2))
        WHY("q1 q2 = 0 (one source: the closed form degenerates)");
    fmpq_abs(t, p->q1);
    fmpq_abs(u, p->q2);
    int c = fmpq_cmp(u, t);
    if (c == 0)
        WHY("|q1| = |q2| (k = +-1: the closed form degenerates)");
    C->s = c < 0 ? 1 : -1;
    fmpq_set(t, p->q1);
    fmpq_set(u, p->q2);
    if (c < 0)
        fmpq_swap(t, u);
    fmpq_div(d->k, t, u);   /* the smaller over the larger */
    fmpq_div(d->A, p->a, p->R);
    /* a = R (the circles touch) and R = 2a (each circle through the other
       source): the core's exact step names these roots differently */
    fmpq_set_si(t, 1, 2);
    if (fmpq_is_one(d->A) || fmpq_equal(d->A, t))
        WHY("a = R or R = 2a (a special configuration of the discs)");
    /* U0, V0, W with one scale (their ratio matters); the others alone (only their roots or signs) */
    slong La = 0, Lk = 0;
    degs_ak(&La, &Lk, &D->U0);
    degs_ak(&La, &Lk, &D->V0);
    degs_ak(&La, &Lk, &D->W);
    if (!spec(d->L5, &D->L5, 0, d->A, d->k, -1, -1) || !spec(d->Q, &D->Q, 0, d->A, d->k, -1, -1)
        || !spec_scalar(d->Lc, &D->Lcont, d->A, d->k, -1, -1) || !spec_scalar(d->Sc, &D->Scont, d->A, d->k, -1, -1)
        || !spec_scalar(d->U0, &D->U0, d->A, d->k, La, Lk) || !spec_scalar(d->V0, &D->V0, d->A, d->k, La, Lk)
        || !spec_scalar(d->W, &D->W, d->A, d->k, La, Lk) || !spec_scalar(d->lcG, &D->lcG, d->A, d->k, -1, -1)
        || D->nlin > POLY_CLOSED_MAX_LIN)
        WHY("the embedded closed forms do not fit the evaluator");
    /* C1: the contents, W and lc_Y(G) do not vanish */
    if (fmpz_is_zero(d->Lc) || fmpz_is_zero(d->Sc) || fmpz_is_zero(d->W) || fmpz_is_zero(d->lcG))
        WHY("a content, W or lc_Y(G) vanishes at the point");
    /* C2: L5 of degree 5, square-free, no root at the sources or where N3 = 0 */
    if (fmpz_poly_degree(d->L5) != 5 || !squarefree(d->L5))
        WHY("the on-axis carrier L5 is not square-free of degree 5 (a degenerate on-axis point)");
    {
        /* (A_d^2 x^2 - A_n^2)(A_d^2 x^2 - A_n^2 - A_d^2) */
        fmpz_poly_t m2;
        fmpz_t s2, n2;
        fmpz_poly_init(m2); fmpz_init(s2); fmpz_init(n2);
        fmpz_mul(s2, fmpq_denref(d->A), fmpq_denref(d->A));
        fmpz_mul(n2, fmpq_numref(d->A), fmpq_numref(d->A));
        fmpz_poly_set_coeff_fmpz(m, 2, s2);
        fmpz_neg(n2, n2);
        fmpz_poly_set_coeff_fmpz(m, 0, n2);
        fmpz_sub(n2, n2, s2);
        fmpz_poly_set_coeff_fmpz(m2, 2, s2);
        fmpz_poly_set_coeff_fmpz(m2, 0, n2);
        fmpz_poly_mul(m, m, m2);
        fmpz_poly_gcd(g, d->L5, m);
        fmpz_poly_clear(m2); fmpz_clear(s2); fmpz_clear(n2);
        if (fmpz_poly_degree(g) > 0)
            WHY("L5 vanishes at a source or where N3 = 0");
    }
    /* C3: Q of degree 2 with a nonzero discriminant */
    if (fmpz_poly_degree(d->Q) != 2)
        WHY("Q is not of degree 2 at the point");
    fmpz_mul(d->disc, d->Q->coeffs + 1, d->Q->coeffs + 1);
    {
        fmpz_t f4;
        fmpz_init(f4);
        fmpz_mul(f4, d->Q->coeffs + 0, d->Q->coeffs + 2);
        fmpz_submul_ui(d->disc, f4, 4);
        fmpz_clear(f4);
    }
    if (fmpz_is_zero(d->disc))
        WHY("Q has a double root (on the fold curve)");
    /* C4: the linear factors: of degree 1, distinct roots, none a root of Q;
       C5: each fibre polynomial of its generic degree and square-free */
    for (slong i = 0; i < D->nlin; i++)
    {
        if (!spec(d->lin[i], D->lin + i, 0, d->A, d->k, -1, -1) || !spec(d->fib[i], D->fib + i, 1, d->A, d->k, -1, -1))
            WHY("the embedded closed forms do not fit the evaluator");
        if (fmpz_poly_degree(d->lin[i]) != 1)
            WHY("a linear factor of Res_Y degenerates at the point");
        fmpq_set_fmpz_frac(d->r[i], d->lin[i]->coeffs + 0, d->lin[i]->coeffs + 1);
        fmpq_neg(d->r[i], d->r[i]);
        for (slong j = 0; j < i; j++)
            if (fmpq_equal(d->r[i], d->r[j]))
                WHY("two linear factors of Res_Y share a root at the point");
        fmpz_poly_evaluate_fmpq(t, d->Q, d->r[i]);
        if (fmpq_is_zero(t))
            WHY("a root of Q is a root of a linear factor of Res_Y");
        if (fmpz_poly_degree(d->fib[i]) != D->mult[i] || !squarefree(d->fib[i]))
            WHY("a fibre over a linear factor of Res_Y is not generic at the point");
    }
    ok = 1;
out:
    fmpq_clear(t); fmpq_clear(u);
    fmpz_poly_clear(g); fmpz_poly_clear(m);
    return ok;
}

/* On the axis: the real roots of L5 outside the discs are the equilibria,
   those inside are excluded; then the spurious roots of the core (sources,
   N3). Returns 1, or 0 with why set. */
static int closed_axis(lists *Ls, const closed_data *d, const closed_ctx *C, char *why, size_t wlen)
{
    arb_ptr r = _arb_vec_init(5);
    arb_t x, zero, t;
    int ok = 0;
    arb_init(x); arb_init(zero); arb_init(t);
    slong n = poly_realroot_isolate(r, d->L5, FLINT_MAX(C->bits + 8, C->wp - 24));   /* tighter when retried */
    for (slong j = 0; j < n; j++)
    {
        to_set(x, r + j, C);
        int loc = poly_eq_locate(x, zero, C->a, C->R, C->wp);
        if (loc == 0)
            WHY("could not decide whether an on-axis root lies outside the contact discs");
        if (loc < 0)
        {
            poly_eq_push_ex(Ls, x, zero, poly_eq_inside_reason(loc));
            continue;
        }
        if (!radius_ok(x, C))
            WHY("an on-axis box is not within the requested digits");
        eq_info inf = { 0, -1, -1 };
        poly_equilibrium_struct *e = poly_eq_push_eq(Ls, &inf);
        arb_set(e->x, x);
        arb_zero(e->y);
        e->on_axis = 1;
    }
    /* the core's spurious on-axis roots: x = -+a (sources), x^2 = a^2 + R^2 (N3) */
    arb_neg(x, C->a);
    poly_eq_push_ex(Ls, x, zero, "at the left source (-a, 0): the cleared denominator vanishes (exact)");
    poly_eq_push_ex(Ls, C->a, zero, "at the right source (a, 0): the cleared denominator vanishes (exact)");
    arb_sqr(x, C->a, C->wp);
    arb_sqr(t, C->R, C->wp);
    arb_add(x, x, t, C->wp);
    arb_sqrt(x, x, C->wp);
    poly_eq_push_ex(Ls, x, zero, "where the factor N3 of the cleared denominator vanishes (exact)");
    arb_neg(x, x);
    poly_eq_push_ex(Ls, x, zero, "where the factor N3 of the cleared denominator vanishes (exact)");
    ok = 1;
out:
    _arb_vec_clear(r, 5);
    arb_clear(x); arb_clear(zero); arb_clear(t);
    return ok;
}

/* Over the roots r_i of the linear factors: the points of the fibres. A
   point with y^2 > 0 must lie exactly on a contact circle (excluded, as the
   core's exact on-circle roots); y^2 <= 0 is no point of the plane (y^2 = 0:
   not handled). Returns 1, or 0 with why set. */
static int closed_fibres(lists *Ls, const closed_data *d, const closed_ctx *C, char *why, size_t wlen)
{
    const poly_closed_data *D = &poly_closed_embedded;
    arb_ptr yb = _arb_vec_init(8);
    arb_t x, y, tb;
    fmpq_t T, v;
    int ok = 0;
    arb_init(x); arb_init(y); arb_init(tb);
    fmpq_init(T); fmpq_init(v);
    for (slong i = 0; i < D->nlin; i++)
    {
        slong deg = fmpz_poly_degree(d->fib[i]);
        if (deg > 8)
            WHY("a fibre polynomial of unexpected degree");
        slong n = deg >= 1 ? poly_realroot_isolate(yb, d->fib[i], C->wp) : 0;
        for (slong j = 0; j < n; j++)
        {
            if (arb_is_negative(yb + j))
                continue;
            if (!arb_is_positive(yb + j))
                WHY("a point with y^2 = 0 over a linear factor of Res_Y (not handled)");
            /* exactly on circle c: Y = T_c = 1 - (r +- A)^2 is this root */
            int on = 0;
            for (int cc = 0; cc < 2; cc++)
            {
                if (cc == 0)
                    fmpq_add(T, d->r[i], d->A);
                else
                    fmpq_sub(T, d->r[i], d->A);
                fmpq_mul(T, T, T);
                fmpq_sub_si(T, T, 1);
                fmpq_neg(T, T);
                fmpz_poly_evaluate_fmpq(v, d->fib[i], T);
                if (fmpq_is_zero(v) && arb_contains_fmpq(yb + j, T))   /* the isolating balls are disjoint */
                    on |= 1 << cc;   /* strip's left (1) / right (2) */
            }
            if (on == 0)
            {
                if (C->drop & POLY_EQ_CLOSED_DROP_FIBRES)
                    continue;
                WHY("an off-axis common zero over a linear factor of Res_Y off the contact circles (not handled)");
            }
            if (C->drop & POLY_EQ_CLOSED_DROP_FIBRES)
                continue;
            if (C->s < 0 && on != 3)
                on = 3 - on;    /* the mirror exchanges the circles */
            const char *reason = on == 3 ? "on both contact circles (exact)"
                               : on == 1 ? "on the left contact circle (exact)" : "on the right contact circle (exact)";
            /* (x, y) = (s R r, R sqrt(T)) with T the circle's exact y^2 */
            if (on & 1)
                fmpq_add(T, d->r[i], d->A);
            else
                fmpq_sub(T, d->r[i], d->A);
            fmpq_mul(T, T, T);
            fmpq_sub_si(T, T, 1);
            fmpq_neg(T, T);
            arb_set_fmpq(tb, T, C->wp);
            arb_sqrtpos(y, tb, C->wp);
            arb_mul(y, y, C->R, C->wp);
            arb_set_fmpq(tb, d->r[i], C->wp);
            to_set(x, tb, C);
            poly_eq_push_ex(Ls, x, y, reason);
            arb_neg(y, y);
            poly_eq_push_ex(Ls, x, y, reason);
        }
    }
    ok = 1;
out:
    _arb_vec_clear(yb, 8);
    arb_clear(x); arb_clear(y); arb_clear(tb);
    fmpq_clear(T); fmpq_clear(v);
    return ok;
}

/* The two roots of Q and y^2 = (U0 + V0 x)/W on them, at C->wp. Returns 1
   (done), 0 (undecided at this precision: retry higher) with why set. */
static int closed_offaxis(lists *Ls, const closed_data *d, const closed_ctx *C, char *why, size_t wlen)
{
    arb_t sq, xs, Ys, b, x, Y, y;
    int ok = 0;
    arb_init(sq); arb_init(xs); arb_init(Ys); arb_init(b); arb_init(x); arb_init(Y); arb_init(y);
    if (fmpz_sgn(d->disc) < 0)
    {
        ok = 1;   /* no real root */
        goto out;
    }
    arb_set_fmpz(sq, d->disc);
    arb_sqrt(sq, sq, C->wp);
    for (int sgn = -1; sgn <= 1; sgn += 2)
    {
        /* x' = (-q1 -+ sqrt(disc)) / (2 q2), or 2 q0 / (-q1 +- sqrt(disc)) when
           that avoids the cancellation */
        arb_set_fmpz(b, d->Q->coeffs + 1);
        arb_neg(b, b);
        int cancel = (fmpz_sgn(d->Q->coeffs + 1) > 0) == (sgn > 0);
        if (cancel)
        {
            if (sgn < 0) arb_add(xs, b, sq, C->wp); else arb_sub(xs, b, sq, C->wp);
            arb_set_fmpz(b, d->Q->coeffs + 0);
            arb_mul_2exp_si(b, b, 1);
            arb_div(xs, b, xs, C->wp);
        }
        else
        {
            if (sgn < 0) arb_sub(xs, b, sq, C->wp); else arb_add(xs, b, sq, C->wp);
            arb_set_fmpz(b, d->Q->coeffs + 2);
            arb_mul_2exp_si(b, b, 1);
            arb_div(xs, xs, b, C->wp);
        }
        arb_mul_fmpz(Ys, xs, d->V0, C->wp);
        arb_add_fmpz(Ys, Ys, d->U0, C->wp);
        arb_div_fmpz(Ys, Ys, d->W, C->wp);
        if (arb_is_negative(Ys))
            continue;
        if (!arb_is_positive(Ys))
            WHY("the sign of y^2 of an off-axis solution is not decided");
        to_set(x, xs, C);
        arb_sqr(b, C->R, C->wp);
        arb_mul(Y, Ys, b, C->wp);
        arb_sqrtpos(y, Y, C->wp);
        int loc = (C->drop & POLY_EQ_CLOSED_DROP_DOMAIN) ? 1 : poly_eq_locate(x, Y, C->a, C->R, C->wp);
        if (loc == 0)
            WHY("could not decide whether an off-axis solution lies outside the contact discs");
        if (loc < 0)
        {
            poly_eq_push_ex(Ls, x, y, poly_eq_inside_reason(loc));
            arb_neg(y, y);
            poly_eq_push_ex(Ls, x, y, poly_eq_inside_reason(loc));
            continue;
        }
        if (!radius_ok(x, C) || !radius_ok(y, C))
            WHY("an off-axis box is not within the requested digits");
        eq_info inf = { 0, -1, -1 };
        poly_equilibrium_struct *e = poly_eq_push_eq(Ls, &inf);
        arb_set(e->x, x);
        arb_set(e->y, y);
        e = poly_eq_push_eq(Ls, &inf);   /* U is even in y: the mirror box */
        arb_set(e->x, x);
        arb_neg(e->y, y);
    }
    ok = 1;
out:
    arb_clear(sq); arb_clear(xs); arb_clear(Ys); arb_clear(b); arb_clear(x); arb_clear(Y); arb_clear(y);
    return ok;
}

int poly_eq_closed_attempt(lists *Ls, const foilx_params_t p, const poly_equilibria_opts_t opts, unsigned drop,
                           char *why, size_t wlen)
{
    closed_data d;
    closed_ctx C;
    int ok = 0;
    data_init(&d);
    C.p = p;
    C.drop = drop;
    C.bits = (slong) (opts->digits * 3.3219280948873623) + 4;
    arb_init(C.a); arb_init(C.R);
    poly_eq_lists_reset(Ls);
    if (!closed_exact(&d, &C, p, why, wlen))
        goto done;
    /* The geometric part and the types (classified as the core does,
       poly_classify.c, from the core's first classification precision), at
       rising precision until every sign is decided and U is not lost to
       cancellation (huge parameters: U is then tiny against the terms of
       (1.4); the box, not the precision, limits U otherwise). A result kept
       at the last precision is certified all the same. */
    slong wmax = FLINT_MAX(opts->prec_max, 4 * (C.bits + 32));
    for (C.wp = C.bits + 32; C.wp <= wmax; C.wp *= 2)
    {
        poly_eq_lists_reset(Ls);
        arb_set_fmpq(C.a, p->a, C.wp);
        arb_set_fmpq(C.R, p->R, C.wp);
        ok = closed_axis(Ls, &d, &C, why, wlen) && closed_fibres(Ls, &d, &C, why, wlen)
             && closed_offaxis(Ls, &d, &C, why, wlen);
        if (!ok && strstr(why, "not handled") != NULL)
            break;
        if (!ok)
            continue;
        poly_equilibria_struct *res = Ls->res;
        slong cp = FLINT_MAX(FLINT_MAX(64, C.bits + 32), C.wp);
        int tight = 1;
        model_arb_t M;
        model_arb_init(M, p, cp);
        for (slong i = 0; i < res->n && ok; i++)
        {
            if (!poly_equilibrium_classify(res->eq + i, 0, M, cp))
            {
                ok = 0;
                poly_eq_describe_point(why, wlen, "the sign of det Hess U is not decided", res->eq[i].x,
                                       res->eq[i].y);
            }
            tight &= arb_rel_accuracy_bits(res->eq[i].U) >= C.bits / 2;
        }
        model_arb_clear(M);
        res->prec = C.wp;
        if (ok && (tight || 2 * C.wp > wmax))
            break;
        if (!ok && 2 * C.wp > wmax)
            break;
        ok = 0;
        snprintf(why, wlen, "U is not within the requested digits");
    }
done:
    if (!ok)
        poly_eq_lists_reset(Ls);
    arb_clear(C.a); arb_clear(C.R);
    data_clear(&d);
    return ok;
}
