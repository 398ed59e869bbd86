/* Real root isolation of squarefree integer polynomials: see poly_realroot.h. */
#include <arb_fmpz_poly.h>
#include <flint/fmpq.h>
#include "poly_realroot.h"

static const fmpz one[1] = { 1 };

/* sign variations of the coefficient sequence (zeros skipped) */
static slong variations(const fmpz_poly_t p)
{
    slong v = 0;
    int last = 0;
    for (slong i = 0; i < fmpz_poly_length(p); i++)
    {
        int s = fmpz_sgn(p->coeffs + i);
        if (s != 0)
        {
            if (last != 0 && s != last)
                v++;
            last = s;
        }
    }
    return v;
}

/* Descartes bound for the roots of p in (0, 1): variations of
   (x + 1)^d p(1 / (x + 1)) */
static slong descartes01(const fmpz_poly_t p, fmpz_poly_t t)
{
    fmpz_poly_reverse(t, p, fmpz_poly_length(p));
    fmpz_poly_taylor_shift(t, t, one);
    return variations(t);
}

typedef struct
{
    fmpz_t c;     /* interval (c / 2^k, (c + 1) / 2^k) in scaled units, or the exact point c / 2^k */
    slong k;
    int exact;
}
piece;

typedef struct
{
    piece *v;
    slong n, alloc;
}
piece_list;

static void push(piece_list *L, const fmpz_t c, slong k, int exact)
{
    if (L->n == L->alloc)
    {
        L->alloc = 2 * L->alloc + 8;
        L->v = flint_realloc(L->v, L->alloc * sizeof(piece));
    }
    fmpz_init(L->v[L->n].c);
    fmpz_set(L->v[L->n].c, c);
    L->v[L->n].k = k;
    L->v[L->n].exact = exact;
    L->n++;
}

/* roots of p in (0, 1) of the current interval (c / 2^k, (c+1)/2^k) */
static void isolate01(piece_list *L, const fmpz_poly_t p, fmpz_t c, slong k, int depth)
{
    fmpz_poly_t t, left, right;
    slong v, d = fmpz_poly_degree(p);
    if (d < 1)
        return;
    fmpz_poly_init(t);
    v = descartes01(p, t);
    if (v == 0 || depth > 4000)
        goto out0;
    if (v == 1)
    {
        push(L, c, k, 0);
        goto out0;
    }
    fmpz_poly_init(left); fmpz_poly_init(right);
    /* left(x) = 2^d p(x / 2), right(x) = left(x + 1) */
    fmpz_poly_set(left, p);
    for (slong i = 0; i <= d; i++)
        fmpz_mul_2exp(left->coeffs + i, left->coeffs + i, d - i);
    fmpz_poly_taylor_shift(right, left, one);
    fmpz_t c2;
    fmpz_init(c2);
    fmpz_mul_2exp(c2, c, 1);   /* left half: 2c / 2^(k+1) */
    if (fmpz_is_zero(right->coeffs + 0))
    {
        /* an exact root at the midpoint (2c + 1) / 2^(k+1) */
        fmpz_t m;
        fmpz_init(m);
        fmpz_add_ui(m, c2, 1);
        push(L, m, k + 1, 1);
        fmpz_clear(m);
        fmpz_poly_shift_right(right, right, 1);
        fmpz_poly_t lin;
        fmpz_poly_init(lin);
        fmpz_poly_set_coeff_si(lin, 0, -1);
        fmpz_poly_set_coeff_si(lin, 1, 1);
        fmpz_poly_div(left, left, lin);   /* left(1) = right(0) = 0 */
        fmpz_poly_clear(lin);
    }
    isolate01(L, left, c2, k + 1, depth + 1);
    fmpz_add_ui(c2, c2, 1);
    isolate01(L, right, c2, k + 1, depth + 1);
    fmpz_clear(c2);
    fmpz_poly_clear(left); fmpz_poly_clear(right);
out0:
    fmpz_poly_clear(t);
}

/* the positive roots of f: pieces in units of 2^e (x = 2^e u, u in (0, 1)) */
static void positive(piece_list *L, const fmpz_poly_t f, slong e)
{
    fmpz_poly_t p;
    fmpz_t c;
    fmpz_poly_init(p);
    fmpz_init(c);
    fmpz_poly_set(p, f);
    /* p(u) = f(2^e u) */
    for (slong i = 0; i < fmpz_poly_length(p); i++)
    {
        if (e >= 0)
            fmpz_mul_2exp(p->coeffs + i, p->coeffs + i, e * i);
    }
    isolate01(L, p, c, 0, 0);
    fmpz_poly_clear(p);
    fmpz_clear(c);
}

/* the sign of f at the exact dyadic point */
static int sign_at(const fmpz_poly_t f, const arb_t m, slong prec)
{
    arb_t v;
    int s;
    arb_init(v);
    arb_fmpz_poly_evaluate_arb(v, f, m, prec);
    if (arb_is_positive(v))
        s = 1;
    else if (arb_is_negative(v))
        s = -1;
    else
    {
        /* exact */
        fmpq_t q, r;
        fmpz_t mn;
        fmpq_init(q); fmpq_init(r); fmpz_init(mn);
        arf_get_fmpq(q, arb_midref(m));
        {
            fmpq_poly_t g;
            fmpq_poly_init(g);
            fmpq_poly_set_fmpz_poly(g, f);
            fmpq_poly_evaluate_fmpq(r, g, q);
            fmpq_poly_clear(g);
        }
        s = fmpq_sgn(r);
        fmpq_clear(q); fmpq_clear(r); fmpz_clear(mn);
    }
    arb_clear(v);
    return s;
}

/* bits so that [l, h] is represented with a relative error of 2^-64 of its width */
static slong interval_prec(const arf_t l, const arf_t h)
{
    arf_t w;
    slong el, eh, ew;
    arf_init(w);
    arf_sub(w, h, l, ARF_PREC_EXACT, ARF_RND_DOWN);
    el = arf_is_zero(l) ? 0 : arf_abs_bound_lt_2exp_si(l);
    eh = arf_is_zero(h) ? 0 : arf_abs_bound_lt_2exp_si(h);
    ew = arf_is_zero(w) ? 0 : arf_abs_bound_lt_2exp_si(w);
    arf_clear(w);
    return FLINT_MAX(el, eh) - ew + 80;
}

/* refine the root in the open interval (lo, hi) (exact endpoints, f(lo) f(hi) < 0) */
static void refine(arb_t res, const fmpz_poly_t f, const fmpz_poly_t df, const arf_t lo, const arf_t hi,
                   slong bits)
{
    arf_t l, h, m;
    arb_t X, M, fm, D, N;
    slong prec = FLINT_MAX(64, 2 * bits);
    arf_init(l); arf_init(h); arf_init(m);
    arb_init(X); arb_init(M); arb_init(fm); arb_init(D); arb_init(N);
    arf_set(l, lo);
    arf_set(h, hi);
    prec = FLINT_MAX(prec, interval_prec(l, h));
    arb_set_interval_arf(X, l, h, prec);
    int sl = 0;
    {
        arb_t t;
        arb_init(t);
        arb_set_arf(t, l);
        sl = sign_at(f, t, prec);
        arb_clear(t);
    }
    for (int iter = 0; iter < 400; iter++)
    {
        /* done? radius <= 2^-bits max(1, |X|) */
        mag_t r;
        mag_init(r);
        arb_get_mag_lower(r, X);
        if (mag_cmp_2exp_si(r, 0) < 0)
            mag_one(r);
        mag_mul_2exp_si(r, r, -bits);
        int done = mag_cmp(arb_radref(X), r) <= 0;
        mag_clear(r);
        if (done)
        {
            /* and strictly inside the isolating interval, so that the balls of
               neighbouring roots are disjoint */
            arf_t t;
            arf_init(t);
            arb_get_lbound_arf(t, X, prec);
            done = arf_cmp(t, lo) > 0;
            arb_get_ubound_arf(t, X, prec);
            done = done && arf_cmp(t, hi) < 0;
            arf_clear(t);
            if (!done)
                bits++;
        }
        if (done)
            break;
        arb_fmpz_poly_evaluate_arb(D, df, X, prec);
        int newton_ok = 0;
        if (!arb_contains_zero(D))
        {
            arb_get_mid_arb(M, X);
            arb_fmpz_poly_evaluate_arb(fm, f, M, prec);
            arb_div(N, fm, D, prec);
            arb_sub(N, M, N, prec);
            mag_t old;
            mag_init(old);
            mag_set(old, arb_radref(X));
            if (arb_intersection(N, N, X, prec))
            {
                if (mag_cmp(arb_radref(N), old) < 0)
                {
                    /* a strict gain: the root is in X and in N (mean value theorem) */
                    mag_t half;
                    mag_init(half);
                    mag_mul_2exp_si(half, old, -1);
                    newton_ok = mag_cmp(arb_radref(N), half) < 0;
                    arb_swap(X, N);
                    mag_clear(half);
                }
            }
            mag_clear(old);
            if (!newton_ok && prec < 16 * bits + 256)
                prec *= 2;
        }
        if (!newton_ok)
        {
            /* bisection by the exact sign at the midpoint of [l, h] ∩ X */
            arb_get_lbound_arf(l, X, prec);
            arb_get_ubound_arf(h, X, prec);
            if (arf_cmp(l, lo) < 0) arf_set(l, lo);
            if (arf_cmp(h, hi) > 0) arf_set(h, hi);
            arf_add(m, l, h, ARF_PREC_EXACT, ARF_RND_DOWN);
            arf_mul_2exp_si(m, m, -1);
            arb_set_arf(M, m);
            int sm = sign_at(f, M, prec);
            if (sm == 0)
            {
                arb_set_arf(X, m);   /* an exact root */
                break;
            }
            /* f has the sign sl of f(lo) on all of (lo, root): no other root there */
            if (sm == sl)
                arf_set(l, m);
            else
                arf_set(h, m);
            /* enough bits to represent [l, h] almost exactly (close roots) */
            prec = FLINT_MAX(prec, interval_prec(l, h));
            arb_set_interval_arf(X, l, h, prec);
        }
    }
    arb_set(res, X);
    arf_clear(l); arf_clear(h); arf_clear(m);
    arb_clear(X); arb_clear(M); arb_clear(fm); arb_clear(D); arb_clear(N);
}

static slong collect(arb_ptr roots, const fmpz_poly_t f, const fmpz_poly_t df, const piece_list *L,
                     slong e, int neg, slong bits)
{
    arf_t lo, hi;
    arf_init(lo); arf_init(hi);
    for (slong i = 0; i < L->n; i++)
    {
        const piece *q = L->v + i;
        arf_set_fmpz(lo, q->c);
        arf_mul_2exp_si(lo, lo, e - q->k);
        if (q->exact)
            arb_set_arf(roots + i, lo);
        else
        {
            arf_set_fmpz(hi, q->c);
            arf_add_ui(hi, hi, 1, ARF_PREC_EXACT, ARF_RND_DOWN);
            arf_mul_2exp_si(hi, hi, e - q->k);
            refine(roots + i, f, df, lo, hi, bits);
        }
        if (neg)
            arb_neg(roots + i, roots + i);
    }
    arf_clear(lo); arf_clear(hi);
    return L->n;
}

static int cmp_mid(const void *a, const void *b)
{
    return arf_cmp(arb_midref((const arb_struct *) a), arb_midref((const arb_struct *) b));
}

slong poly_realroot_isolate(arb_ptr roots, const fmpz_poly_t f0, slong bits)
{
    fmpz_poly_t f, g, dg;
    piece_list L = { NULL, 0, 0 };
    slong n = 0, d, e;
    fmpz_poly_init(f); fmpz_poly_init(g); fmpz_poly_init(dg);
    fmpz_poly_primitive_part(f, f0);
    if (fmpz_poly_degree(f) < 1)
        goto out;
    if (fmpz_is_zero(f->coeffs + 0))
    {
        arb_zero(roots + n++);
        fmpz_poly_shift_right(f, f, 1);
    }
    d = fmpz_poly_degree(f);
    if (d < 1)
        goto sort;
    /* all roots have |x| < 2^e (Cauchy: 1 + max |c_i / c_d|) */
    e = 1;
    for (slong i = 0; i < d; i++)
        e = FLINT_MAX(e, (slong) fmpz_bits(f->coeffs + i) - (slong) fmpz_bits(f->coeffs + d) + 2);
    for (int s = 0; s < 2; s++)
    {
        fmpz_poly_set(g, f);
        if (s == 1)   /* negative roots: g(x) = f(-x) */
            for (slong i = 1; i <= d; i += 2)
                fmpz_neg(g->coeffs + i, g->coeffs + i);
        L.n = 0;
        positive(&L, g, e);
        /* divide out the exact (dyadic) roots found, so that no endpoint of an
           isolating interval is a root of the polynomial refined there */
        for (slong i = 0; i < L.n; i++)
            if (L.v[i].exact)
            {
                fmpz_poly_t lin;
                fmpz_poly_init(lin);
                slong sh = e - L.v[i].k;   /* root = c 2^sh */
                if (sh >= 0)
                {
                    fmpz_poly_set_coeff_si(lin, 1, 1);
                    fmpz_t t;
                    fmpz_init(t);
                    fmpz_mul_2exp(t, L.v[i].c, sh);
                    fmpz_neg(t, t);
                    fmpz_poly_set_coeff_fmpz(lin, 0, t);
                    fmpz_clear(t);
                }
                else
                {
                    fmpz_t t;
                    fmpz_init(t);
                    fmpz_one(t);
                    fmpz_mul_2exp(t, t, -sh);
                    fmpz_poly_set_coeff_fmpz(lin, 1, t);
                    fmpz_neg(t, L.v[i].c);
                    fmpz_poly_set_coeff_fmpz(lin, 0, t);
                    fmpz_clear(t);
                }
                fmpz_poly_div(g, g, lin);
                fmpz_poly_clear(lin);
            }
        fmpz_poly_derivative(dg, g);
        n += collect(roots + n, g, dg, &L, e, s, bits);
        for (slong i = 0; i < L.n; i++)
            fmpz_clear(L.v[i].c);
    }
sort:
    qsort(roots, n, sizeof(arb_struct), cmp_mid);
out:
    flint_free(L.v);
    fmpz_poly_clear(f); fmpz_poly_clear(g); fmpz_poly_clear(dg);
    return n;
}
