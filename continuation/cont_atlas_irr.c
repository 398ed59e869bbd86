/* The fibres of the decomposition over the irrational critical k values
   (notes/atlas.md, "The fibres over the irrational critical k"): k = k_c, a
   real root of an irreducible m(k) in Z[k] isolated by a ball.

   The points of the fibre are the positive real roots in a of the
   irreducible factors f(a, k) of the event curves at k = k_c: ball
   polynomials in a (k_c as a ball, the coefficients that m divides set to
   zero exactly), in b = a^2 for the factors even in a. Where the roots do
   not separate, exact facts decide: m divides the discriminant (a multiple
   root exists) and, at some precision, all roots but two are isolated and
   exactly one root disc of the derivative can carry a zero of the factor:
   that is one double root (notes/atlas.md); m divides the resultant of two
   factors (a common root exists) and exactly one pair of their root balls
   overlaps: that pair is the common root.
   Between consecutive points a rational witness a_w; its count by the
   segment argument: on the closed segment from (a_w, k') to (a_w, k_c) no
   curve vanishes (each curve at a = a_w, a polynomial in k with rational
   coefficients, enclosed over a ball containing the segment excludes 0),
   so the count there is the core's certified count at the rational point
   (a_w, k'); k' on both sides of k_c, which must agree.
   A double zero of the fold-axis curve from a double root of its factor is
   decided when L5 there has two distinct double roots, proven exactly in
   Q(k_c, a*) (two_double_axis: a node, two folds on the axis at once). */
#include <string.h>
#include <flint/fmpq_poly.h>
#include <flint/nmod_poly.h>
#include <arb_fmpz_poly.h>
#include <acb_poly.h>
#include "cont_atlas.h"
#include "output.h"

/* the order of the irreducible (primitive) m in p; -1 when p is zero. A
   nonzero remainder modulo a prime not dividing lc(m) proves m does not
   divide p (the fast path); otherwise exact divisions in Z[k]. */
static slong order_in(const fmpz_poly_t p, const fmpz_poly_t m)
{
    if (fmpz_poly_is_zero(p))
        return -1;
    if (fmpz_poly_degree(p) < fmpz_poly_degree(m))
        return 0;
    mp_limb_t pr = UWORD(4611686018427387847);   /* a prime < 2^62 */
    if (fmpz_fdiv_ui(fmpz_poly_lead(m), pr) != 0)
    {
        nmod_poly_t a, b, q, r;
        nmod_poly_init(a, pr); nmod_poly_init(b, pr); nmod_poly_init(q, pr); nmod_poly_init(r, pr);
        fmpz_poly_get_nmod_poly(a, p);
        fmpz_poly_get_nmod_poly(b, m);
        nmod_poly_divrem(q, r, a, b);
        int nz = !nmod_poly_is_zero(r);
        nmod_poly_clear(a); nmod_poly_clear(b); nmod_poly_clear(q); nmod_poly_clear(r);
        if (nz)
            return 0;
    }
    fmpz_poly_t q, r;
    fmpz_poly_init(q); fmpz_poly_init(r);
    fmpz_poly_set(q, p);
    slong e = 0;
    while (fmpz_poly_degree(q) >= fmpz_poly_degree(m) && fmpz_poly_divides(r, q, m))
    {
        e++;
        fmpz_poly_swap(q, r);
    }
    fmpz_poly_clear(q); fmpz_poly_clear(r);
    return e;
}

/* k_c at precision prec: the real root of m overlapping the isolating ball */
static int kc_ball(arb_t kb, const fmpz_poly_t m, const arb_t k0, slong prec)
{
    slong d = fmpz_poly_degree(m);
    acb_ptr z = _acb_vec_init(d);
    arb_fmpz_poly_complex_roots(z, m, 0, prec);
    int n = 0;
    for (slong i = 0; i < d; i++)
        if (acb_is_real(z + i) && arb_overlaps(acb_realref(z + i), k0))
        {
            arb_set(kb, acb_realref(z + i));
            n++;
        }
    _acb_vec_clear(z, d);
    return n == 1;
}

/* the coefficients in a of f, as polynomials in k: cf[e], e = 0..deg_a f */
static slong coeffs_in_a(fmpz_poly_struct **cf, const fmpz_mpoly_t f, const fmpz_mpoly_ctx_t ctx)
{
    slong n = fmpz_mpoly_degree_si(f, ATLAS_VAR_A, ctx);
    *cf = flint_malloc((n + 1) * sizeof(fmpz_poly_struct));
    fmpz_t c, v;
    fmpz_init(c); fmpz_init(v);
    ulong e[4];
    for (slong i = 0; i <= n; i++)
        fmpz_poly_init(*cf + i);
    for (slong i = 0; i < fmpz_mpoly_length(f, ctx); i++)
    {
        fmpz_mpoly_get_term_coeff_fmpz(c, f, i, ctx);
        fmpz_mpoly_get_term_exp_ui(e, f, i, ctx);
        fmpz_poly_get_coeff_fmpz(v, *cf + e[ATLAS_VAR_A], (slong) e[ATLAS_VAR_K]);
        fmpz_add(v, v, c);
        fmpz_poly_set_coeff_fmpz(*cf + e[ATLAS_VAR_A], (slong) e[ATLAS_VAR_K], v);
    }
    fmpz_clear(c); fmpz_clear(v);
    return n;
}

typedef struct
{
    acb_ptr z;       /* the roots of the factor at k_c (a = 0 roots stripped) */
    slong n;
    slong dbl;       /* index of the double root (one entry), or -1 */
    int sqfree;      /* proven square-free at k_c (isolated, or by the discriminant) */
    slong alloc;
}
froots;

/* the roots of factor i at (k_c ball kb): isolated, or with exactly one double root (m divides the discriminant) */
static int factor_roots(froots *R, const fmpz_poly_struct *cf, slong n, const fmpz_poly_t m, slong ordlc, slong orddisc,
                        const arb_t kb, slong prec)
{
    /* exact degree and exact zero coefficients */
    slong top = n, low = 0;
    int *zero = flint_calloc(n + 1, sizeof(int));
    for (slong e = 0; e <= n; e++)
        zero[e] = fmpz_poly_is_zero(cf + e) || order_in(cf + e, m) > 0;
    while (top >= 0 && zero[top])
        top--;
    while (low <= top && zero[low])
        low++;
    R->n = 0;
    R->dbl = -1;
    R->sqfree = 0;
    R->z = NULL;
    int ok = 0;
    if (top < 0)
    {
        flint_free(zero);
        return 0;
    }
    slong d = top - low;
    acb_poly_t h;
    acb_poly_init(h);
    arb_t v;
    arb_init(v);
    for (slong e = low; e <= top; e++)
    {
        if (zero[e])
            continue;
        arb_fmpz_poly_evaluate_arb(v, cf + e, kb, prec);
        acb_poly_set_coeff_si(h, e - low, 1);
        arb_set(acb_realref(h->coeffs + e - low), v);
        arb_zero(acb_imagref(h->coeffs + e - low));
    }
    flint_free(zero);
    R->alloc = FLINT_MAX(1, d);
    R->z = _acb_vec_init(R->alloc);
    R->n = d;
    if (d == 0)
    {
        R->sqfree = 1;
        ok = 1;
        goto out;
    }
    if (acb_poly_find_roots(R->z, h, NULL, 0, prec) == d)
    {
        ok = 1;
        for (slong i = 0; i < d && ok; i++)
            for (slong j = i + 1; j < d && ok; j++)
                ok = !acb_overlaps(R->z + i, R->z + j);
        R->sqfree = ok;
    }
    if (!ok && ordlc == 0 && orddisc >= 1 && low == 0 && d >= 2)
    {
        /* exactly one double root x0, real, the others simple */
        if (atlas_roots_one_double(R->z, h, d, prec))
        {
            R->dbl = d - 2;
            R->n = d - 1;   /* distinct roots */
            ok = 1;
        }
    }
out:
    acb_poly_clear(h);
    arb_clear(v);
    return ok;
}

typedef struct
{
    arb_struct v;
    int group;
    slong fac, idx;   /* the factor, the root's index among its roots */
    int dbl;
}
rpt;

static int cmp_rpt(const void *x, const void *y)
{
    return arf_cmp(arb_midref(&((const rpt *) x)->v), arb_midref(&((const rpt *) y)->v));
}

static int find(int *par, int i)
{
    while (par[i] != i)
        i = par[i] = par[par[i]];
    return i;
}

static void clear_points(atlas_irr_fibre_struct *F)
{
    for (slong i = 0; i < F->npt; i++)
    {
        arb_clear(F->pt + i);
        arf_clear(F->pt_lo + i);
        arf_clear(F->pt_hi + i);
    }
    flint_free(F->pt);
    flint_free(F->pt_lo);
    flint_free(F->pt_hi);
    flint_free(F->pt_fac);
    flint_free(F->pt_dbl);
    flint_free(F->pt_group);
    F->npt = 0;
    F->pt = NULL;
    F->pt_lo = F->pt_hi = NULL;
    F->pt_fac = F->pt_dbl = NULL;
    F->pt_group = NULL;
}

/* the roots of factor i in the plane where the pair test is made: b = a^2 for an even factor (its
   b-roots), else the a-roots, squared when the other factor of the pair is even */
static void pair_plane(acb_ptr w, const froots *R, int even, int square, slong prec)
{
    for (slong u = 0; u < R->n; u++)
    {
        if (square && !even)
            acb_mul(w + u, R->z + u, R->z + u, prec);
        else
            acb_set(w + u, R->z + u);
    }
}

/* the roots of factor i at the ball kb: in b = a^2 for an even factor f(a) = g(a^2)
   (disc_a f = c g(0) (disc_b g)^2 gives the order of m in disc_b g) */
static int factor_roots_i(froots *R, const atlas_cad_struct *C, const atlas_irr_fibre_struct *F, slong i, const arb_t kb,
                          slong prec, char *why, size_t whyn)
{
    fmpz_poly_struct *cf = C->fac_cf[i];
    slong n = C->fac_deg[i], od = F->ord_disc[i];
    fmpz_poly_struct *g = NULL;
    if (C->fac_even[i])
    {
        n /= 2;
        g = flint_malloc((n + 1) * sizeof(fmpz_poly_struct));
        for (slong e = 0; e <= n; e++)
            g[e] = cf[2 * e];   /* shallow: read only */
        cf = g;
        slong o0 = order_in(cf + 0, F->m);
        od = o0 >= 0 && od >= o0 && (od - o0) % 2 == 0 ? (od - o0) / 2 : -1;
    }
    int ok = factor_roots(R, cf, n, F->m, F->ord_lc[i], od, kb, prec);
    flint_free(g);
    if (!ok && why != NULL)
        snprintf(why, whyn, "the roots in %s of factor %ld (%s) at k_c are not isolated (orders of m: lc %ld, disc %ld)",
                 C->fac_even[i] ? "b = a^2" : "a", (long) i, C->fac_name[i], (long) F->ord_lc[i], (long) od);
    return ok;
}

/* the points of the fibre at precision prec; 1 when isolated */
static int fibre_points(atlas_irr_fibre_struct *F, const atlas_cad_struct *C, slong prec, char *why, size_t whyn)
{
    slong nf = C->nfac;
    arb_t kb;
    arb_init(kb);
    froots *R = flint_calloc(nf, sizeof(froots));
    rpt *P = NULL;
    slong np = 0;
    int ok = kc_ball(kb, F->m, F->kval, prec);
    if (!ok)
        snprintf(why, whyn, "k_c not refined");
    for (slong i = 0; i < nf && ok; i++)
        ok = factor_roots_i(R + i, C, F, i, kb, prec, why, whyn);
    /* positive real roots a */
    for (slong i = 0; i < nf && ok; i++)
        for (slong j = 0; j < R[i].n && ok; j++)
        {
            int re = atlas_root_real(R[i].z, R[i].n, j);
            if (re < 0)
            {
                ok = 0;
                snprintf(why, whyn, "a root of factor %ld not decided real", (long) i);
                break;
            }
            if (!re)
                continue;
            arb_srcptr r = acb_realref(R[i].z + j);
            if (arb_is_negative(r))
                continue;
            if (!arb_is_positive(r))
            {
                ok = 0;
                snprintf(why, whyn, "a root of factor %ld not separated from a = 0", (long) i);
                break;
            }
            P = flint_realloc(P, (np + 1) * sizeof(rpt));
            arb_init(&P[np].v);
            if (C->fac_even[i])
                arb_sqrt(&P[np].v, r, prec);
            else
                arb_set(&P[np].v, r);
            P[np].fac = i;
            P[np].idx = j;
            P[np].dbl = j == R[i].dbl;
            P[np].group = (int) np;
            np++;
        }
    /* common roots of two factors: Res_a(f_i, f_j)(k_c) = 0 (the exact order of m, their leading
       coefficients not zero there) says a common root c exists; if exactly one pair of their root
       balls overlaps (in b = a^2 when one is even: c^2 is then a common root there), it is c */
    int *par = flint_malloc(FLINT_MAX(1, np) * sizeof(int));
    for (slong i = 0; i < np; i++)
        par[i] = (int) i;
    for (slong i = 0; i < np && ok; i++)
        for (slong j = i + 1; j < np && ok; j++)
        {
            if (!arb_overlaps(&P[i].v, &P[j].v))
                continue;
            slong fi = P[i].fac, fj = P[j].fac;
            if (fi == fj)
            {
                ok = 0;
                snprintf(why, whyn, "two roots of factor %ld overlap", (long) fi);
                break;
            }
            slong a = FLINT_MIN(fi, fj), b = FLINT_MAX(fi, fj);
            slong ord = F->ord_res[a * nf + b];
            int one = ord >= 1 && F->ord_lc[a] == 0 && F->ord_lc[b] == 0;
            slong nov = 0;
            if (one)
            {
                int sq = C->fac_even[a] || C->fac_even[b];
                acb_ptr wa = _acb_vec_init(FLINT_MAX(1, R[a].n)), wb = _acb_vec_init(FLINT_MAX(1, R[b].n));
                pair_plane(wa, R + a, C->fac_even[a], sq, prec);
                pair_plane(wb, R + b, C->fac_even[b], sq, prec);
                /* the one overlapping pair must be these two roots */
                slong ia = fi == a ? P[i].idx : P[j].idx, ib = fi == a ? P[j].idx : P[i].idx;
                for (slong u = 0; u < R[a].n; u++)
                    for (slong w = 0; w < R[b].n; w++)
                        if (acb_overlaps(wa + u, wb + w))
                            nov += (u == ia && w == ib) ? 1 : 2;
                _acb_vec_clear(wa, FLINT_MAX(1, R[a].n));
                _acb_vec_clear(wb, FLINT_MAX(1, R[b].n));
            }
            if (one && nov == 1)
                par[find(par, (int) i)] = find(par, (int) j);
            else
            {
                ok = 0;
                snprintf(why, whyn, "roots of factors %ld (%s) and %ld (%s) not separated (order of m in their resultant %ld, "
                         "%ld pairs of root balls overlap)", (long) a, C->fac_name[a], (long) b, C->fac_name[b], (long) ord,
                         (long) nov);
            }
        }
    if (ok)
    {
        /* the points: one per group, sorted */
        for (slong i = 0; i < np; i++)
            P[i].group = find(par, (int) i);
        qsort(P, np, sizeof(rpt), cmp_rpt);
        clear_points(F);
        for (slong i = 0; i < np; i++)
        {
            slong g;
            for (g = 0; g < F->npt; g++)
                if (F->pt_group[g] == P[i].group)
                    break;
            if (g == F->npt)
            {
                F->pt = flint_realloc(F->pt, (g + 1) * sizeof(arb_struct));
                F->pt_fac = flint_realloc(F->pt_fac, (g + 1) * sizeof(ulong));
                F->pt_dbl = flint_realloc(F->pt_dbl, (g + 1) * sizeof(ulong));
                F->pt_group = flint_realloc(F->pt_group, (g + 1) * sizeof(int));
                F->pt_lo = flint_realloc(F->pt_lo, (g + 1) * sizeof(arf_struct));
                F->pt_hi = flint_realloc(F->pt_hi, (g + 1) * sizeof(arf_struct));
                arb_init(F->pt + g);
                arb_set(F->pt + g, &P[i].v);
                arf_init(F->pt_lo + g);
                arf_init(F->pt_hi + g);
                arb_get_lbound_arf(F->pt_lo + g, &P[i].v, prec);
                arb_get_ubound_arf(F->pt_hi + g, &P[i].v, prec);
                F->pt_fac[g] = 0;
                F->pt_dbl[g] = 0;
                F->pt_group[g] = P[i].group;
                F->npt++;
            }
            arf_t b;
            arf_init(b);
            arb_get_lbound_arf(b, &P[i].v, prec);
            if (arf_cmp(b, F->pt_lo + g) < 0)
                arf_set(F->pt_lo + g, b);
            arb_get_ubound_arf(b, &P[i].v, prec);
            if (arf_cmp(b, F->pt_hi + g) > 0)
                arf_set(F->pt_hi + g, b);
            arf_clear(b);
            if (arb_rel_accuracy_bits(&P[i].v) > arb_rel_accuracy_bits(F->pt + g))
                arb_set(F->pt + g, &P[i].v);
            F->pt_fac[g] |= UWORD(1) << P[i].fac;
            if (P[i].dbl)
                F->pt_dbl[g] |= UWORD(1) << P[i].fac;
        }
        /* groups are sorted (their balls are pairwise disjoint across groups) */
        for (slong g = 0; g + 1 < F->npt && ok; g++)
            ok = arf_cmp(F->pt_hi + g, F->pt_lo + g + 1) < 0;
        if (!ok)
            snprintf(why, whyn, "the points of the fibre are not ordered");
        F->prec = prec;
        arb_set(F->kball, kb);
    }
    flint_free(par);
    for (slong i = 0; i < np; i++)
        arb_clear(&P[i].v);
    flint_free(P);
    for (slong i = 0; i < nf; i++)
        if (R[i].z != NULL)
            _acb_vec_clear(R[i].z, R[i].alloc);
    flint_free(R);
    arb_clear(kb);
    return ok;
}

/* r: a simple rational in the middle half of [lo, hi] (away from the rounded
   bounds), the midpoint if that is the end at the side of k_c (hi when kc_hi, else
   lo); 1 when r is strictly inside the middle half on that side */
static int segment_end(fmpq_t r, const arf_t lo, const arf_t hi, int kc_hi)
{
    fmpq_t l, u, q;
    fmpq_init(l); fmpq_init(u); fmpq_init(q);
    arf_get_fmpq(l, lo);
    arf_get_fmpq(u, hi);
    fmpq_sub(q, u, l);
    fmpq_div_2exp(q, q, 2);
    fmpq_add(l, l, q);
    fmpq_sub(u, u, q);
    fmpq_simplest_between(r, l, u);
    if (fmpq_equal(r, kc_hi ? u : l))
    {
        fmpq_add(r, l, u);
        fmpq_div_2exp(r, r, 1);
    }
    int ok = kc_hi ? fmpq_cmp(r, u) < 0 : fmpq_cmp(r, l) > 0;
    fmpq_clear(l); fmpq_clear(u); fmpq_clear(q);
    return ok;
}

/* the count at (a_w, k_c) by the segment argument: on the closed segments from (a_w, k_c) to
   (a_w, klo) and to (a_w, khi) no curve vanishes (each curve at a = a_w, enclosed over a ball
   containing both, excludes 0), so the count at (a_w, k_c) is the core's at either end */
static int segment_count(atlas_count_struct *c, fmpq_t klo, fmpq_t khi, const atlas_t A, const fmpq_t aw,
                         const fmpz_poly_t m, const arb_t kval, char *why, size_t whyn)
{
    const fmpz_mpoly_ctx_struct *ctx = A->S->ctx;
    slong nc = A->ncurves;
    fmpz_poly_struct *p = flint_malloc(nc * sizeof(fmpz_poly_struct));
    int ok = 1, found = 0;
    memset(c, 0, sizeof *c);
    c->status = ATLAS_UNDECIDED;
    for (slong i = 0; i < nc; i++)
    {
        fmpz_poly_init(p + i);
        atlas_poly_at(p + i, A->curve[i].f, ATLAS_VAR_A, aw, ATLAS_VAR_K, ctx);   /* f(a_w, k) */
        if (ok && fmpz_poly_is_zero(p + i))
        {
            ok = 0;
            snprintf(why, whyn, "curve %s vanishes on the line a = a_w", A->curve[i].name);
        }
        else if (ok && order_in(p + i, m) != 0)
        {
            ok = 0;
            snprintf(why, whyn, "the witness lies on curve %s", A->curve[i].name);
        }
    }
    arb_t kb, B, v;
    arf_t lo, hi;
    mag_t r;
    arb_init(kb); arb_init(B); arb_init(v);
    arf_init(lo); arf_init(hi);
    mag_init(r);
    for (slong prec = 128; ok && !found && prec <= 8192; prec *= 2)
    {
        if (!kc_ball(kb, m, kval, prec))
            break;
        for (slong s = 8; s <= prec - 16 && !found; s *= 2)
        {
            /* B = k_c's ball widened by 2^-s */
            arb_set(B, kb);
            mag_set_ui_2exp_si(r, 1, -s);
            mag_add(arb_radref(B), arb_radref(B), r);
            int clear = 1;
            for (slong i = 0; i < nc && clear; i++)
            {
                arb_fmpz_poly_evaluate_arb(v, p + i, B, prec);
                clear = !arb_contains_zero(v);
            }
            if (!clear)
                continue;
            /* klo in [lower(B), lower(kb)), khi in (upper(kb), upper(B)] */
            arb_get_lbound_arf(lo, B, prec);
            arb_get_lbound_arf(hi, kb, prec);
            int okl = segment_end(klo, lo, hi, 1);
            arb_get_ubound_arf(lo, kb, prec);
            arb_get_ubound_arf(hi, B, prec);
            int okh = segment_end(khi, lo, hi, 0);
            okl = okl && okh;
            /* both ends in B (the bounds above are rounded outwards) */
            arb_t t;
            arb_init(t);
            arb_set_fmpq(t, klo, prec);
            okl = okl && arb_contains(B, t);
            arb_set_fmpq(t, khi, prec);
            okl = okl && arb_contains(B, t);
            arb_clear(t);
            found = okl;
        }
    }
    if (ok && !found)
    {
        ok = 0;
        snprintf(why, whyn, "no curve-free segment found at a_w");
    }
    if (ok)
    {
        atlas_count_struct c1, c2;
        int s1 = atlas_core_count(&c1, aw, klo), s2 = atlas_core_count(&c2, aw, khi);
        if (s1 != ATLAS_OK || s2 != ATLAS_OK)
            snprintf(why, whyn, "the core's enumeration is undecided at an end of the segment: %.120s",
                     s1 != ATLAS_OK ? c1.reason : c2.reason);
        else if (c1.n_axis != c2.n_axis || c1.n_off != c2.n_off || c1.n_saddle != c2.n_saddle || c1.n_max != c2.n_max
                 || c1.n_min != c2.n_min || c1.n_type_undecided != c2.n_type_undecided)
            snprintf(why, whyn, "the two sides of k_c disagree (%ld, %ld)", (long) (c1.n_axis + c1.n_off),
                     (long) (c2.n_axis + c2.n_off));
        else
        {
            *c = c1;
            c->status = ATLAS_OK;
            snprintf(c->reason, sizeof c->reason, "the segment argument: the core's count at (a_w, k') on both sides of k_c");
        }
    }
    if (c->status != ATLAS_OK)
        snprintf(c->reason, sizeof c->reason, "%.190s", why);
    for (slong i = 0; i < nc; i++)
        fmpz_poly_clear(p + i);
    flint_free(p);
    arb_clear(kb); arb_clear(B); arb_clear(v);
    arf_clear(lo); arf_clear(hi);
    mag_clear(r);
    return c->status;
}

/* the point (a*, k_c) at precision prec: k_c refined from m, a* the one root of its factor
   overlapping the point's ball */
typedef struct
{
    const atlas_cad_struct *C;
    const atlas_irr_fibre_struct *F;
    slong g, fac;
}
pt_data;

static int pt_balls(arb_t a, arb_t k, void *data, slong prec)
{
    const pt_data *D = data;
    const atlas_irr_fibre_struct *F = D->F;
    if (!kc_ball(k, F->m, F->kval, prec))
        return 0;
    froots R;
    if (!factor_roots_i(&R, D->C, F, D->fac, k, prec, NULL, 0))
    {
        if (R.z != NULL)
            _acb_vec_clear(R.z, R.alloc);
        return 0;
    }
    int n = 0;
    arb_t v;
    arb_init(v);
    for (slong j = 0; j < R.n; j++)
    {
        if (atlas_root_real(R.z, R.n, j) != 1 || !arb_is_positive(acb_realref(R.z + j)))
            continue;
        if (D->C->fac_even[D->fac])
            arb_sqrt(v, acb_realref(R.z + j), prec);
        else
            arb_set(v, acb_realref(R.z + j));
        if (arb_overlaps(v, F->pt + D->g))
        {
            arb_set(a, v);
            n++;
        }
    }
    arb_clear(v);
    _acb_vec_clear(R.z, R.alloc);
    return n == 1;
}

/* ---- two double roots of L5 at a point, exactly (a node of the fold-axis curve) ----
   K0 = Q[k]/(m) (a field: m irreducible), elements fmpq_poly reduced mod m; K = K0[s]/(s^2 - beta)
   for a* = s, a*^2 = beta in K0 (an even factor), else a* in K0 itself; elements u + v s. Every
   zero test is exact. */
typedef struct
{
    fmpq_poly_t u, v;
}
kel;

typedef struct
{
    const fmpz_poly_struct *m;
    fmpq_poly_t mq, beta;
    int quad;   /* K = K0(s), s^2 = beta */
}
kfield;

static void kel_init(kel *x)
{
    fmpq_poly_init(x->u);
    fmpq_poly_init(x->v);
}

static void kel_clear(kel *x)
{
    fmpq_poly_clear(x->u);
    fmpq_poly_clear(x->v);
}

static int kel_is_zero(const kel *x)
{
    return fmpq_poly_is_zero(x->u) && fmpq_poly_is_zero(x->v);
}

static void k0_mul(fmpq_poly_t r, const fmpq_poly_t x, const fmpq_poly_t y, const kfield *K)
{
    fmpq_poly_mul(r, x, y);
    fmpq_poly_rem(r, r, K->mq);
}

/* 1/x in K0; 0 when x = 0 */
static int k0_inv(fmpq_poly_t r, const fmpq_poly_t x, const kfield *K)
{
    fmpq_poly_t g, t;
    fmpq_poly_init(g); fmpq_poly_init(t);
    int ok = !fmpq_poly_is_zero(x);
    if (ok)
    {
        fmpq_poly_xgcd(g, r, t, x, K->mq);
        ok = fmpq_poly_is_one(g);
    }
    fmpq_poly_clear(g); fmpq_poly_clear(t);
    return ok;
}

static void kel_mul(kel *r, const kel *x, const kel *y, const kfield *K)
{
    fmpq_poly_t a, b;
    fmpq_poly_init(a); fmpq_poly_init(b);
    k0_mul(a, x->u, y->u, K);
    k0_mul(b, x->v, y->v, K);
    k0_mul(b, b, K->beta, K);
    fmpq_poly_add(a, a, b);
    k0_mul(b, x->u, y->v, K);
    k0_mul(r->v, x->v, y->u, K);
    fmpq_poly_add(r->v, r->v, b);
    fmpq_poly_swap(r->u, a);
    fmpq_poly_clear(a); fmpq_poly_clear(b);
}

/* 1/x = (u - v s) / (u^2 - beta v^2); 0 when x = 0 or its norm is 0 (then K is no field: undecided) */
static int kel_inv(kel *r, const kel *x, const kfield *K)
{
    fmpq_poly_t n, t;
    fmpq_poly_init(n); fmpq_poly_init(t);
    k0_mul(n, x->u, x->u, K);
    k0_mul(t, x->v, x->v, K);
    k0_mul(t, t, K->beta, K);
    fmpq_poly_sub(n, n, t);
    int ok = k0_inv(t, n, K);
    if (ok)
    {
        k0_mul(r->u, x->u, t, K);
        k0_mul(r->v, x->v, t, K);
        fmpq_poly_neg(r->v, r->v);
    }
    fmpq_poly_clear(n); fmpq_poly_clear(t);
    return ok;
}

/* the degree of a polynomial over K (exact; -1 for zero) */
static slong kp_deg(const kel *p, slong n)
{
    while (n >= 0 && kel_is_zero(p + n))
        n--;
    return n;
}

static kel *kp_new(slong len)
{
    kel *p = flint_malloc(FLINT_MAX(1, len) * sizeof(kel));
    for (slong i = 0; i < len; i++)
        kel_init(p + i);
    return p;
}

static void kp_free(kel *p, slong len)
{
    for (slong i = 0; i < len; i++)
        kel_clear(p + i);
    flint_free(p);
}

/* G = gcd(A, B) over K, monic (A, B, G arrays of length len); its degree, -1 when A = B = 0, or -2 when
   an inversion fails (K no field) */
static slong kp_gcd(kel *G, const kel *A, const kel *B, slong len, const kfield *K)
{
    kel *w[2] = { kp_new(len), kp_new(len) };
    for (slong i = 0; i < len; i++)
    {
        fmpq_poly_set(w[0][i].u, A[i].u);
        fmpq_poly_set(w[0][i].v, A[i].v);
        fmpq_poly_set(w[1][i].u, B[i].u);
        fmpq_poly_set(w[1][i].v, B[i].v);
    }
    kel q, t, il;
    kel_init(&q); kel_init(&t); kel_init(&il);
    int ia = 0;
    slong d[2] = { kp_deg(w[0], len - 1), kp_deg(w[1], len - 1) }, res = -2;
    if (d[0] < d[1])
        ia = 1;
    while (d[1 - ia] >= 0)
    {
        /* w[ia] <- w[ia] mod w[ib] */
        kel *a = w[ia], *b = w[1 - ia];
        slong db = d[1 - ia];
        if (!kel_inv(&il, b + db, K))
            goto out;
        while (d[ia] >= db)
        {
            slong da = d[ia];
            kel_mul(&q, a + da, &il, K);
            for (slong i = 0; i <= db; i++)
            {
                kel_mul(&t, &q, b + i, K);
                fmpq_poly_sub(a[da - db + i].u, a[da - db + i].u, t.u);
                fmpq_poly_sub(a[da - db + i].v, a[da - db + i].v, t.v);
            }
            d[ia] = kp_deg(a, da - 1);
        }
        /* the remainder made monic: keeps the heights of its coefficients those of the subresultants' ratios */
        if (d[ia] >= 0)
        {
            if (!kel_inv(&il, a + d[ia], K))
                goto out;
            for (slong i = 0; i <= d[ia]; i++)
                kel_mul(a + i, a + i, &il, K);
        }
        ia = 1 - ia;
    }
    res = d[ia];
    if (res >= 0)
    {
        if (!kel_inv(&il, w[ia] + res, K))
            res = -2;
        else
            for (slong i = 0; i < len; i++)
            {
                if (i <= res)
                    kel_mul(G + i, w[ia] + i, &il, K);
                else
                {
                    fmpq_poly_zero(G[i].u);
                    fmpq_poly_zero(G[i].v);
                }
            }
    }
out:
    kel_clear(&q); kel_clear(&t); kel_clear(&il);
    kp_free(w[0], len);
    kp_free(w[1], len);
    return res;
}

/* the derivative of p (length len) */
static void kp_derivative(kel *r, const kel *p, slong len)
{
    for (slong i = 0; i + 1 < len; i++)
    {
        fmpq_poly_scalar_mul_si(r[i].u, p[i + 1].u, i + 1);
        fmpq_poly_scalar_mul_si(r[i].v, p[i + 1].v, i + 1);
    }
    fmpq_poly_zero(r[len - 1].u);
    fmpq_poly_zero(r[len - 1].v);
}

/* an element of K0 as a ball at k = kb */
static void k0_eval(arb_t r, const fmpq_poly_t x, const arb_t kb, slong prec)
{
    fmpz_poly_t n;
    fmpz_poly_init(n);
    fmpq_poly_get_numerator(n, x);
    arb_fmpz_poly_evaluate_arb(r, n, kb, prec);
    arb_div_fmpz(r, r, fmpq_poly_denref(x), prec);
    fmpz_poly_clear(n);
}

/* Whether L5(x, a*, k_c) has exactly two distinct double roots and no other multiple root, proven
   exactly: fac is a factor with a double root at the point (even: in b = a^2); over K0, gcd(f, f') is
   linear (one multiple root, the point's: its ball must overlap a*, resp. a*^2), so a* (resp. a*^2) is
   in K0; then over K = Q(k_c, a*) gcd(L5, L5_x) has degree 2 and is square-free. */
static int two_double_axis(const atlas_cad_struct *C, const atlas_irr_fibre_struct *F, const atlas_t A, slong g,
                           slong fac)
{
    const fmpz_mpoly_ctx_struct *ctx = A->S->ctx;
    kfield K;
    K.m = F->m;
    fmpq_poly_init(K.mq);
    fmpq_poly_init(K.beta);
    fmpq_poly_set_fmpz_poly(K.mq, F->m);
    K.quad = C->fac_even[fac];
    int ok = 0;
    /* f at k_c over K0, in b for an even factor */
    slong n = C->fac_deg[fac], step = K.quad ? 2 : 1, nb = n / step;
    kel *f = kp_new(nb + 1), *df = kp_new(nb + 1), *gg = kp_new(nb + 1);
    for (slong e = 0; e <= nb; e++)
    {
        fmpq_poly_set_fmpz_poly(f[e].u, C->fac_cf[fac] + step * e);
        fmpq_poly_rem(f[e].u, f[e].u, K.mq);
    }
    kp_derivative(df, f, nb + 1);
    slong dg = kp_gcd(gg, f, df, nb + 1, &K);
    kel a1, t;
    kel_init(&a1); kel_init(&t);
    slong nl = 0;
    kel *L = NULL, *dL = NULL, *G = NULL, *dG = NULL, *G2 = NULL;
    arb_t kb, v;
    arb_init(kb); arb_init(v);
    if (dg != 1 || !kc_ball(kb, F->m, F->kval, 256))
        goto out;
    /* the root -g0 (g monic, linear): a* or a*^2, checked against the point's ball */
    fmpq_poly_neg(t.u, gg[0].u);
    k0_eval(v, t.u, kb, 256);
    if (K.quad)
    {
        if (!arb_is_positive(v))
            goto out;
        arb_sqrt(v, v, 256);
        fmpq_poly_swap(K.beta, t.u);
        fmpq_poly_one(a1.v);   /* a* = s */
    }
    else
        fmpq_poly_swap(a1.u, t.u);
    if (!arb_overlaps(v, F->pt + g))
        goto out;
    /* L5(x, a*, k_c) over K */
    nl = fmpz_mpoly_degree_si(A->E->L5, ATLAS_VAR_X, ctx) + 1;
    L = kp_new(nl);
    dL = kp_new(nl);
    G = kp_new(nl);
    dG = kp_new(nl);
    G2 = kp_new(nl);
    {
        ulong e[4];
        fmpz_t c;
        fmpz_init(c);
        for (slong i = 0; i < fmpz_mpoly_length(A->E->L5, ctx); i++)
        {
            fmpz_mpoly_get_term_exp_ui(e, A->E->L5, i, ctx);
            fmpz_mpoly_get_term_coeff_fmpz(c, A->E->L5, i, ctx);
            /* c a*^ea k^ek */
            fmpq_poly_one(t.u);
            fmpq_poly_zero(t.v);
            for (ulong j = 0; j < e[ATLAS_VAR_A]; j++)
                kel_mul(&t, &t, &a1, &K);
            fmpq_poly_t kk;
            fmpq_poly_init(kk);
            fmpq_poly_set_coeff_fmpz(kk, (slong) e[ATLAS_VAR_K], c);
            fmpq_poly_rem(kk, kk, K.mq);
            k0_mul(t.u, t.u, kk, &K);
            k0_mul(t.v, t.v, kk, &K);
            fmpq_poly_clear(kk);
            fmpq_poly_add(L[e[ATLAS_VAR_X]].u, L[e[ATLAS_VAR_X]].u, t.u);
            fmpq_poly_add(L[e[ATLAS_VAR_X]].v, L[e[ATLAS_VAR_X]].v, t.v);
        }
        fmpz_clear(c);
    }
    if (kp_deg(L, nl - 1) != nl - 1)
        goto out;
    kp_derivative(dL, L, nl);
    ok = kp_gcd(G, L, dL, nl, &K) == 2;
    if (ok)
    {
        kp_derivative(dG, G, nl);
        ok = kp_gcd(G2, G, dG, nl, &K) == 0;
    }
out:
    kel_clear(&a1); kel_clear(&t);
    kp_free(f, nb + 1);
    kp_free(df, nb + 1);
    kp_free(gg, nb + 1);
    if (L != NULL)
    {
        kp_free(L, nl);
        kp_free(dL, nl);
        kp_free(G, nl);
        kp_free(dG, nl);
        kp_free(G2, nl);
    }
    arb_clear(kb); arb_clear(v);
    fmpq_poly_clear(K.mq);
    fmpq_poly_clear(K.beta);
    return ok;
}

/* the kinds (other than meets-spurious(-axis)) of the curves that factor j lies on */
static int factor_kinds(const atlas_cad_struct *C, const atlas_t A, slong j)
{
    int k = 0;
    for (slong i = 0; i < A->ncurves; i++)
    {
        int ev = atlas_curve_event(A->curve[i].name);
        if (!(ev & ATLAS_EV_SPURIOUS_ANY) && C->curve_fac_exp[i * ATLAS_MAX_FAC + j] > 0)
            k |= ev;
    }
    return k;
}

/* whether factor j lies on a curve of a kind other than meets-spurious(-axis) */
static int factor_x(const atlas_cad_struct *C, const atlas_t A, slong j)
{
    for (slong i = 0; i < A->ncurves; i++)
        if (!(atlas_curve_event(A->curve[i].name) & ATLAS_EV_SPURIOUS_ANY) && C->curve_fac_exp[i * ATLAS_MAX_FAC + j] > 0)
            return 1;
    return 0;
}

int atlas_irr_point_count_given(atlas_section_count_struct *sc, const atlas_cad_struct *C, const atlas_irr_fibre_struct *F,
                                const atlas_t A, slong g, const atlas_count_struct *L, const atlas_count_struct *R)
{
    int contact_s[4] = { 0, 0, 0, 0 };
    int first_contact = -1;
    slong fac = -1, nfac = 0, nfx = 0;
    for (slong j = 0; j < C->nfac; j++)
        if (F->pt_fac[g] & (UWORD(1) << j))
        {
            nfac++;
            if (fac < 0 || (factor_x(C, A, j) && nfx == 0))
                fac = j;   /* a* from the factor of the kind X when there is one */
            nfx += factor_x(C, A, j);
        }
    for (slong i = 0; i < A->ncurves; i++)
        if (atlas_curve_event(A->curve[i].name) == ATLAS_EV_CONTACT_AXIS)
        {
            if (first_contact < 0)
                first_contact = (int) i;
            for (slong j = 0; j < C->nfac; j++)
                if (i - first_contact < 4 && (F->pt_fac[g] & (UWORD(1) << j)) && C->curve_fac_exp[i * ATLAS_MAX_FAC + j] > 0)
                    contact_s[i - first_contact] = 1;
        }
    /* one factor, or one of a kind X besides factors of the meets-spurious curves only (atlas_point_count
       checks nfac_x and the multiplicities) */
    if (nfac != 1 && !(nfx <= 1 && (sc->events & ATLAS_EV_SPURIOUS_ANY)) && !(nfx == 2 && sc->sep))
    {
        memset(&sc->count, 0, sizeof sc->count);
        sc->count.status = ATLAS_UNDECIDED;
        snprintf(sc->count.reason, sizeof sc->count.reason, "%ld curve factors meet at the point", (long) nfac);
        return sc->count.status;
    }
    pt_data D = { C, F, g, fac };
    return atlas_point_count(sc, A, L, R, contact_s, pt_balls, &D);
}

/* the points of the fibre: the events there (the curves whose factors vanish, with multiplicity),
   the kind's rule from the neighbouring open intervals along the fibre, the recomputation at
   (a*, k_c) */
static void count_points(atlas_irr_fibre_struct *F, const atlas_cad_struct *C, const atlas_t A)
{
    F->pcount = flint_calloc(FLINT_MAX(1, F->npt), sizeof(atlas_section_count_struct));
    slong nf = C->nfac;
    for (slong g = 0; g < F->npt; g++)
    {
        atlas_section_count_struct *sc = F->pcount + g;
        sc->events = 0;
        sc->mult = 0;
        sc->mult_x = 0;
        sc->nfac_x = 0;
        sc->sep = 0;
        char curves[160] = "";
        for (slong i = 0; i < A->ncurves; i++)
        {
            slong m = 0;
            for (slong j = 0; j < nf; j++)
                if (F->pt_fac[g] & (UWORD(1) << j))
                    m += C->curve_fac_exp[i * ATLAS_MAX_FAC + j] * ((F->pt_dbl[g] & (UWORD(1) << j)) ? 2 : 1);
            if (m == 0)
                continue;
            int ev = atlas_curve_event(A->curve[i].name);
            sc->events |= ev;
            sc->mult = FLINT_MAX(sc->mult, m);
            if (!(ev & ATLAS_EV_SPURIOUS_ANY))
                sc->mult_x = FLINT_MAX(sc->mult_x, m);
            size_t u = strlen(curves);
            snprintf(curves + u, sizeof curves - u, "%s%s", u ? ", " : "", A->curve[i].name);
        }
        sc->kind[0] = '\0';
        for (int b = 1; b <= ATLAS_EV_OTHER; b <<= 1)
            if (sc->events & b)
                snprintf(sc->kind + strlen(sc->kind), sizeof sc->kind - strlen(sc->kind), "%s%s", sc->kind[0] ? "+" : "",
                         atlas_event_name(b));
        slong nfac = 0;
        int ks[2] = { 0, 0 };
        for (slong j = 0; j < nf; j++)
            if (F->pt_fac[g] & (UWORD(1) << j))
            {
                nfac++;
                if (factor_x(C, A, j))
                {
                    if (sc->nfac_x < 2)
                        ks[sc->nfac_x] = factor_kinds(C, A, j);
                    sc->nfac_x++;
                }
            }
        /* two factors of kinds that change counts, each on the curves of one kind only, different kinds */
        sc->sep = sc->nfac_x == 2 && ks[0] != ks[1] && ks[0] != 0 && ks[1] != 0 && (ks[0] & (ks[0] - 1)) == 0
                  && (ks[1] & (ks[1] - 1)) == 0;
        /* a double zero of the fold-axis curve from a double root of its one factor there (exponent 1):
           whether L5 has two double roots at the point, exactly (a node: two folds on the axis at once) */
        sc->axis_dbl2 = 0;
        if (sc->events == ATLAS_EV_FOLD_AXIS && sc->nfac_x == 1 && sc->mult_x == 2)
            for (slong j = 0; j < nf; j++)
                if ((F->pt_fac[g] & (UWORD(1) << j)) && (F->pt_dbl[g] & (UWORD(1) << j))
                    && factor_kinds(C, A, j) == ATLAS_EV_FOLD_AXIS)
                {
                    int simple = 1;
                    for (slong i = 0; i < A->ncurves; i++)
                        simple = simple && C->curve_fac_exp[i * ATLAS_MAX_FAC + j] <= 1;
                    sc->axis_dbl2 = simple && two_double_axis(C, F, A, g, j);
                }
        atlas_irr_point_count_given(sc, C, F, A, g, F->count + g, F->count + g + 1);
        if (sc->count.status != ATLAS_OK && nfac != 1)
        {
            char r[200];
            snprintf(r, sizeof r, "%s", sc->count.reason);
            snprintf(sc->count.reason, sizeof sc->count.reason, "%ld curve factors meet (%.40s): %.100s",
                     (long) nfac, curves, r);
        }
        else if (sc->count.status != ATLAS_OK && sc->mult != 1)
            snprintf(sc->count.reason, sizeof sc->count.reason, "a multiple zero (multiplicity %ld) in a of the curves %.120s",
                     (long) sc->mult, curves);
        F->npt_decided += sc->count.status == ATLAS_OK;
    }
}

void atlas_irr_fibre_clear(atlas_irr_fibre_struct *F)
{
    clear_points(F);
    fmpz_poly_clear(F->m);
    arb_clear(F->kval);
    arb_clear(F->kball);
    flint_free(F->ord_lc);
    flint_free(F->ord_disc);
    flint_free(F->ord_res);
    if (F->witness != NULL)
    {
        _fmpq_vec_clear(F->witness, F->ncell);
        _fmpq_vec_clear(F->klo, F->ncell);
        _fmpq_vec_clear(F->khi, F->ncell);
    }
    flint_free(F->count);
    flint_free(F->pcount);
}

int atlas_irr_fibre_compute(atlas_irr_fibre_struct *F, const atlas_cad_struct *C, const atlas_t A, slong j)
{
    const fmpz_mpoly_ctx_struct *ctx = A->S->ctx;
    memset(F, 0, sizeof *F);
    fmpz_poly_init(F->m);
    arb_init(F->kval);
    arb_init(F->kball);
    fmpz_poly_set(F->m, C->kpoly + j);
    arb_set(F->kval, C->kval + j);
    F->status = ATLAS_UNDECIDED;
    slong nf = C->nfac;
    if (fmpz_poly_degree(F->m) < 2 || nf > FLINT_BITS)
    {
        snprintf(F->reason, sizeof F->reason, "not an irrational critical value (or too many factors)");
        return F->status;
    }
    /* no curve contains the line k = k_c: m does not divide all its coefficients in a */
    for (slong i = 0; i < A->ncurves; i++)
    {
        fmpz_poly_struct *cf;
        slong n = coeffs_in_a(&cf, A->curve[i].f, ctx);
        int all = 1;
        for (slong e = 0; e <= n; e++)
        {
            all = all && order_in(cf + e, F->m) != 0;
            fmpz_poly_clear(cf + e);
        }
        flint_free(cf);
        if (all)
        {
            snprintf(F->reason, sizeof F->reason, "curve %s contains the line k = k_c", A->curve[i].name);
            return F->status;
        }
    }
    /* the exact orders of m in the projection */
    F->ord_lc = flint_calloc(nf, sizeof(slong));
    F->ord_disc = flint_calloc(nf, sizeof(slong));
    F->ord_res = flint_calloc(nf * nf, sizeof(slong));
    for (slong i = 0; i < nf; i++)
    {
        F->ord_lc[i] = order_in(C->fac_cf[i] + C->fac_deg[i], F->m);
        F->ord_disc[i] = C->fac_deg[i] >= 2 ? order_in(C->fac_disc + i, F->m) : 0;
        for (slong l = i + 1; l < nf; l++)
            F->ord_res[i * nf + l] = order_in(C->fac_res + i * nf + l, F->m);
    }
    char why[200] = "";
    int ok = 0;
    for (slong prec = 128; prec <= 2048 && !ok; prec *= 2)
        ok = fibre_points(F, C, prec, why, sizeof why);
    if (!ok)
    {
        snprintf(F->reason, sizeof F->reason, "the points of the fibre: %.170s", why);
        return F->status;
    }
    /* the open a-intervals: witnesses, counts by the segment argument */
    F->ncell = F->npt + 1;
    F->witness = _fmpq_vec_init(F->ncell);
    F->klo = _fmpq_vec_init(F->ncell);
    F->khi = _fmpq_vec_init(F->ncell);
    F->count = flint_calloc(F->ncell, sizeof(atlas_count_struct));
    for (slong i = 0; i < F->ncell; i++)
    {
        fmpq_t l, u;
        fmpq_init(l); fmpq_init(u);
        if (i > 0)
            arf_get_fmpq(l, F->pt_hi + i - 1);
        if (i < F->npt)
            arf_get_fmpq(u, F->pt_lo + i);
        atlas_gap_witness(F->witness + i, l, i < F->npt ? u : NULL);
        fmpq_clear(l); fmpq_clear(u);
        char w2[200];
        segment_count(F->count + i, F->klo + i, F->khi + i, A, F->witness + i, F->m, F->kval, w2, sizeof w2);
        F->ncell_decided += F->count[i].status == ATLAS_OK;
    }
    count_points(F, C, A);
    F->status = F->ncell_decided == F->ncell ? ATLAS_OK : ATLAS_UNDECIDED;
    if (F->status != ATLAS_OK)
        snprintf(F->reason, sizeof F->reason, "%ld of %ld open a-intervals undecided", (long) (F->ncell - F->ncell_decided),
                 (long) F->ncell);
    return F->status;
}

int atlas_irr_segment_count(atlas_count_struct *c, fmpq_t klo, fmpq_t khi, const atlas_t A, const fmpq_t aw,
                            const fmpz_poly_t m, const arb_t kval)
{
    char why[200];
    return segment_count(c, klo, khi, A, aw, m, kval, why, sizeof why);
}
