/* Three points of the fibres over irrational critical k (cont_atlas_irr.c,
   cont_atlas_cell1.c) that need more than one simple event each
   (notes/atlas.md, "Three special points"):
   - on the fibres over k = 1 - sqrt 3 (k^2 - 2k - 2) and (-1 + sqrt 3)/2
     (2k^2 + 2k - 1), at a = 1/2 (fold-axis + contact-axis + meets-spurious-
     axis): exactly, L5(x, 1/2, k) vanishes at x = +-1/2 for every k (the
     sources, which at a = 1/2 are also the circle points -+a +-1), and
     dL5/dx reduced mod m vanishes at exactly one of them, d2L5/dx2 not: the
     fold's double root is a source, the centre of its open disc, no
     equilibrium. The count at the point must then be the one on the line
     a = 1/2 next to k_c, which the core's certified enumeration gives at
     (1/2, k_c -+ 2^-40), types included, and the neighbours along the fibre;
   - on the fibre over k_c ~ -0.5224 (degree 16) at a* ~ 0.44708 (a double
     zero of the fold-axis curve): the rational fibres over k_c -+ 2^-60 have
     exactly two fold-axis sections near a* (two branches through the
     point), one with equal neighbours (a fold in a disc) and one whose
     neighbours differ by 2 on the axis; the core at (a* -+ 2^-20, k_c -+
     2^-60) gives the two neighbours' counts, and the fold-axis rule on them
     (written out in atlas_rule.h) the point's count and degenerate number;
   - mutations: a tampered neighbour is refused at all three; at the node, the
     exact two-double-roots proof dropped (axis_dbl2 = 0) is refused. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <flint/fmpq_poly.h>
#include <arb_fmpz_poly.h>
#include <acb.h>
#include "harness.h"
#include "cont_atlas.h"
#include "atlas_rule.h"
#include "atlas_irr_test.h"

/* d^j f/dx^j at x = x0, a = a0 as a polynomial in k (f free of Y), reduced mod m */
static void at_xa_mod(fmpq_poly_t r, const fmpz_mpoly_t f, slong j, const fmpq_t x0, const fmpq_t a0, const fmpz_poly_t m,
                      const fmpz_mpoly_ctx_t ctx)
{
    fmpz_mpoly_t d;
    fmpz_mpoly_init(d, ctx);
    fmpz_mpoly_set(d, f, ctx);
    for (slong i = 0; i < j; i++)
        fmpz_mpoly_derivative(d, d, ATLAS_VAR_X, ctx);
    fmpq_poly_zero(r);
    ulong e[4];
    fmpz_t c;
    fmpq_t t, u;
    fmpz_init(c);
    fmpq_init(t); fmpq_init(u);
    for (slong i = 0; i < fmpz_mpoly_length(d, ctx); i++)
    {
        fmpz_mpoly_get_term_exp_ui(e, d, i, ctx);
        fmpz_mpoly_get_term_coeff_fmpz(c, d, i, ctx);
        fmpq_pow_si(t, x0, (slong) e[ATLAS_VAR_X]);
        fmpq_pow_si(u, a0, (slong) e[ATLAS_VAR_A]);
        fmpq_mul(t, t, u);
        fmpq_mul_fmpz(t, t, c);
        fmpq_poly_get_coeff_fmpq(u, r, (slong) e[ATLAS_VAR_K]);
        fmpq_add(u, u, t);
        fmpq_poly_set_coeff_fmpq(r, (slong) e[ATLAS_VAR_K], u);
    }
    if (m != NULL)
    {
        fmpq_poly_t mq;
        fmpq_poly_init(mq);
        fmpq_poly_set_fmpz_poly(mq, m);
        fmpq_poly_rem(r, r, mq);
        fmpq_poly_clear(mq);
    }
    fmpz_clear(c);
    fmpq_clear(t); fmpq_clear(u);
    fmpz_mpoly_clear(d, ctx);
}

/* the fibre whose polynomial is m (up to sign) and whose k_c lies within 1e-3 of kapprox */
static atlas_irr_fibre_struct *fibre_of(const atlas_cad_struct *C, const char *m, double kapprox)
{
    fmpz_poly_t p;
    fmpz_poly_init(p);
    if (m != NULL)
        fmpz_poly_set_str(p, m);
    atlas_irr_fibre_struct *r = NULL;
    for (slong i = 0; i < C->nirr; i++)
    {
        fmpz_poly_t q;
        fmpz_poly_init(q);
        fmpz_poly_set(q, C->irr[i].m);
        if (fmpz_sgn(fmpz_poly_lead(q)) < 0)
            fmpz_poly_neg(q, q);
        double k = arf_get_d(arb_midref(C->irr[i].kval), ARF_RND_NEAR);
        if ((m == NULL || fmpz_poly_equal(p, q)) && k > kapprox - 1e-3 && k < kapprox + 1e-3)
            r = C->irr + i;
        fmpz_poly_clear(q);
    }
    fmpz_poly_clear(p);
    return r;
}

static slong point_near(const atlas_irr_fibre_struct *F, double a)
{
    for (slong g = 0; F != NULL && g < F->npt; g++)
        if (fabs(arf_get_d(arb_midref(F->pt + g), ARF_RND_NEAR) - a) < 1e-6)
            return g;
    return -1;
}

int main(void)
{
    atlas_t A;
    atlas_init(A);
    TEST_CHECK(A->ok, "atlas: %s", A->reason);
    atlas_cad_t C;
    TEST_CHECK(atlas_cad_compute(C, A) == ATLAS_OK, "decomposition: %s", C->reason);
    atlas_cad_compute_irr(C, A);
    const fmpz_mpoly_ctx_struct *ctx = A->S->ctx;
    fmpq_t km, kk, e, half, x0, aa;
    fmpq_init(km); fmpq_init(kk); fmpq_init(e); fmpq_init(half); fmpq_init(x0); fmpq_init(aa);
    fmpq_set_si(half, 1, 2);
    fmpq_poly_t r;
    fmpq_poly_init(r);
    slong nmut = 0;

    /* 1, 2: a = 1/2 over k = 1 - sqrt 3 and k = (-1 + sqrt 3)/2 (fmpz_poly_set_str: length, then the constant first) */
    const char *ms[2] = { "3  -2 -2 1", "3  -1 2 2" }, *mn[2] = { "k^2-2k-2", "2k^2+2k-1" };
    const double kap[2] = { -0.7320508, 0.3660254 };
    for (int w = 0; w < 2; w++)
    {
        atlas_irr_fibre_struct *F = fibre_of(C, ms[w], kap[w]);
        slong g = point_near(F, 0.5);
        TEST_CHECK(F != NULL && g >= 0, "the fibre %s with its point a = 1/2 not found", mn[w]);
        if (F == NULL || g < 0)
            continue;
        /* exactly: L5(+-1/2, 1/2, k) = 0 for every k; the double root (L5_x = 0 mod m) at exactly one of them */
        slong ndbl = 0;
        int xd = 0;
        for (int s = -1; s <= 1; s += 2)
        {
            fmpq_set_si(x0, s, 2);
            at_xa_mod(r, A->E->L5, 0, x0, half, NULL, ctx);
            TEST_CHECK(fmpq_poly_is_zero(r), "L5(%d/2, 1/2, k) is not zero", s);
            at_xa_mod(r, A->E->L5, 1, x0, half, F->m, ctx);
            if (fmpq_poly_is_zero(r))
            {
                ndbl++;
                xd = s;
                at_xa_mod(r, A->E->L5, 2, x0, half, F->m, ctx);
                TEST_CHECK(!fmpq_poly_is_zero(r), "a triple root of L5 at x = %d/2", s);
            }
        }
        TEST_CHECK(ndbl == 1, "fibre %s: %ld double roots of L5 at x = +-1/2", mn[w], (long) ndbl);
        printf("t_atlas_irr_points: over %s the fold's double root at a = 1/2 is x = %d/2, the centre of the disc around "
               "(%d/2, 0) (on the other disc's circle): no equilibrium\n", mn[w], xd, xd);
        const atlas_section_count_struct *sc = F->pcount + g;
        const atlas_count_struct *L = F->count + g, *R = F->count + g + 1;
        TEST_CHECK(sc->count.status == ATLAS_OK && sc->direct && strstr(sc->kind, "fold-axis") != NULL
                       && strstr(sc->kind, "contact-axis") != NULL,
                   "fibre %s, a = 1/2 (%s): %s", mn[w], sc->kind, sc->count.reason);
        /* the count on the line a = 1/2 next to k_c, both sides, by the core */
        kc_mid(km, F);
        for (int side = -1; side <= 1; side += 2)
        {
            fmpq_set_si(e, side, 1);
            fmpq_div_2exp(e, e, 40);
            fmpq_add(kk, km, e);
            atlas_count_struct c;
            int ok = atlas_core_count(&c, half, kk) == ATLAS_OK;
            TEST_CHECK(ok && same(&c, &sc->count) && sc->count.n_degenerate == 0,
                       "fibre %s: the core at (1/2, %s) gives %ld (%s), the point %ld", mn[w], qs(kk),
                       (long) (c.n_axis + c.n_off), c.reason, (long) (sc->count.n_axis + sc->count.n_off));
        }
        TEST_CHECK(same(L, &sc->count) && same(R, &sc->count), "fibre %s: the neighbours differ from the point", mn[w]);
        printf("t_atlas_irr_points: over %s at a = 1/2: %ld on the axis, %ld off it (the core on a = 1/2 at k_c -+ 2^-40)\n",
               mn[w], (long) sc->count.n_axis, (long) sc->count.n_off);
        /* a neighbour made up with 2 more on the axis (a consistent physical fold) is refused: the
           recomputation sees the double root at the source */
        atlas_count_struct T = *R;
        T.n_axis += 2;
        T.n_saddle += 1;
        T.n_max += 1;
        atlas_section_count_struct cp = *sc;
        TEST_CHECK(atlas_irr_point_count_given(&cp, C, F, A, g, L, &T) != ATLAS_OK,
                   "fibre %s: a made-up physical fold was accepted", mn[w]);
        nmut++;
    }

    /* 3: the double zero of the fold-axis curve over k_c ~ -0.5224 */
    {
        atlas_irr_fibre_struct *F = fibre_of(C, NULL, -0.5223622);
        slong g = point_near(F, 0.4470790);
        TEST_CHECK(F != NULL && g >= 0 && fmpz_poly_degree(F->m) == 16, "the fibre over k_c ~ -0.5224 or its point not found");
        if (F != NULL && g >= 0)
        {
            const atlas_section_count_struct *sc = F->pcount + g;
            const atlas_count_struct *L = F->count + g, *R = F->count + g + 1;
            TEST_CHECK(sc->count.status == ATLAS_OK && sc->direct && sc->axis_dbl2 && strcmp(sc->kind, "fold-axis") == 0
                           && sc->mult_x == 2,
                       "the node (%s, mult %ld): %s", sc->kind, (long) sc->mult_x, sc->count.reason);
            kc_mid(km, F);
            arf_get_fmpq(aa, arb_midref(F->pt + g));
            /* the core on both sides of a*, both sides of k_c: the neighbours */
            slong nlo = -1, nhi = -1;
            int okc = 1;
            for (int sk = -1; sk <= 1; sk += 2)
                for (int sa = -1; sa <= 1; sa += 2)
                {
                    fmpq_set_si(e, sk, 1);
                    fmpq_div_2exp(e, e, 60);
                    fmpq_add(kk, km, e);
                    fmpq_t ap;
                    fmpq_init(ap);
                    fmpq_set_si(e, sa, 1);
                    fmpq_div_2exp(e, e, 20);
                    fmpq_add(ap, aa, e);
                    atlas_count_struct c;
                    int ok = atlas_core_count(&c, ap, kk) == ATLAS_OK && same(&c, sa < 0 ? L : R);
                    TEST_CHECK(ok, "the core at (%s, %s): %ld (%s), the neighbour %ld", qs(ap), qs(kk), (long) (c.n_axis + c.n_off),
                               c.reason, (long) ((sa < 0 ? L : R)->n_axis + (sa < 0 ? L : R)->n_off));
                    okc = okc && ok;
                    if (sa < 0)
                        nlo = c.n_axis + c.n_off;
                    else
                        nhi = c.n_axis + c.n_off;
                    fmpq_clear(ap);
                }
            slong n = -1, ndeg = -1;
            TEST_CHECK(okc && kind_rule(&n, &ndeg, "fold-axis", nlo, nhi) && n == sc->count.n_axis + sc->count.n_off
                           && ndeg == sc->count.n_degenerate && sc->count.n_off == 0 && nlo != nhi,
                       "the node: the core gives %ld | %ld, the fold-axis rule %ld (%ld degenerate), the point %ld (%ld)", (long) nlo,
                       (long) nhi, (long) n, (long) ndeg, (long) (sc->count.n_axis + sc->count.n_off), (long) sc->count.n_degenerate);
            /* two fold-axis branches through the point: the rational fibres over k_c -+ 2^-60 */
            for (int sk = -1; sk <= 1; sk += 2)
            {
                fmpq_set_si(e, sk, 1);
                fmpq_div_2exp(e, e, 60);
                fmpq_add(kk, km, e);
                atlas_fibre_t N;
                int ok = atlas_fibre_init(N, A, kk) == ATLAS_OK;
                TEST_CHECK(ok, "fibre over %s: %s", qs(kk), N->reason);
                if (!ok)
                    continue;
                atlas_fibre_count_sections(N, A);
                slong near = 0, nsame = 0, ntwo = 0;
                arb_t d;
                arb_init(d);
                for (slong j = 0; j < N->nsec; j++)
                {
                    arb_sub(d, N->sec[j].value, F->pt + g, 256);
                    arb_abs(d, d);
                    if (arf_cmpabs_2exp_si(arb_midref(d), -12) >= 0)
                        continue;
                    near++;
                    const atlas_count_struct *l = atlas_fibre_cell_count(N, A, j), *u = atlas_fibre_cell_count(N, A, j + 1);
                    TEST_CHECK(strcmp(N->scount[j].kind, "fold-axis") == 0 && N->scount[j].count.status == ATLAS_OK,
                               "over %s, the section %ld near a*: %s, %s", qs(kk), (long) j, N->scount[j].kind,
                               N->scount[j].count.reason);
                    nsame += same(l, u);
                    ntwo += u->n_off == l->n_off && labs(u->n_axis - l->n_axis) == 2;
                }
                arb_clear(d);
                TEST_CHECK(near == 2 && nsame == 1 && ntwo == 1,
                           "over %s: %ld sections near a* (%ld with equal neighbours, %ld with 2 more on the axis)", qs(kk),
                           (long) near, (long) nsame, (long) ntwo);
                atlas_fibre_clear(N);
            }
            printf("t_atlas_irr_points: the node over k_c ~ -0.5224 at a* ~ 0.44708: %ld | %ld -> %ld (%ld degenerate: %s)\n",
                   (long) nlo, (long) nhi, (long) (sc->count.n_axis + sc->count.n_off), (long) sc->count.n_degenerate,
                   sc->degenerate);
            /* mutations */
            atlas_section_count_struct cp = *sc;
            cp.axis_dbl2 = 0;
            TEST_CHECK(atlas_irr_point_count_given(&cp, C, F, A, g, L, R) != ATLAS_OK,
                       "the node without the exact proof of two double roots was accepted");
            atlas_count_struct T = *R;
            T.n_axis += 2;
            T.n_saddle += 1;
            T.n_min += 1;
            cp = *sc;
            TEST_CHECK(atlas_irr_point_count_given(&cp, C, F, A, g, L, &T) != ATLAS_OK,
                       "the node: a neighbour with 2 more on the axis (both folds physical) was accepted");
            T = *R;
            T.n_off += 2;
            T.n_saddle += 2;
            cp = *sc;
            TEST_CHECK(atlas_irr_point_count_given(&cp, C, F, A, g, L, &T) != ATLAS_OK,
                       "the node: a neighbour with 2 more off the axis was accepted");
            nmut += 3;
        }
    }
    printf("t_atlas_irr_points: %ld mutations refused\n", (long) nmut);
    fmpq_poly_clear(r);
    fmpq_clear(km); fmpq_clear(kk); fmpq_clear(e); fmpq_clear(half); fmpq_clear(x0); fmpq_clear(aa);
    atlas_cad_clear(C);
    atlas_clear(A);
    return foilx_test_finish("t_atlas_irr_points");
}
