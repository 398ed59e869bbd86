/* The fibres over the irrational critical k values (cont_atlas_irr.c):
   - every such fibre has its points isolated and every open a-interval
     counted (the segment argument), and its counts lie in the range of
     the 2-cells;
   - at sampled fibres (fixed seed), at each open interval's witness a_w,
     the core's certified enumeration at rational (a_w, k'') with k'' within
     2^-30 of k_c below and above (not the segment's own k') gives the
     cell's count and types;
   - the number of points of a sampled fibre equals the number of clusters
     of the sections of the rational fibres over k_c -+ 2^-60 (an
     independent route: exact factorisation at rational k; the sections
     converge to the points as k -> k_c, a double root from one side at
     least), each cluster near one point and each point near a cluster;
   - the segment argument refuses a witness on a curve (a point of a
     rational fibre used as the critical value);
   - every certified point's count follows from its neighbours along the
     fibre by the kind's rule written out here again (totals and the number
     of degenerate equilibria); at sampled points a wrong kind (where the
     neighbours differ) and a tampered neighbour are refused, and a fold
     whose neighbours are made up into a consistent 0 | 4 (or 2 more on the
     axis) is caught by the recomputation at (a*, k_c). */
#include <string.h>
#include <arb_fmpz_poly.h>
#include <acb.h>
#include "harness.h"
#include "cont_atlas.h"
#include "atlas_rule.h"
#include "atlas_irr_test.h"

/* two kinds on different equilibria, their rules in turn (a table, independent of cont_atlas_cell1.c's):
   the jumps (on the axis, off it) from the left to the right neighbour and the change at the point from
   the left one; 1 with the total at the point when every split of the jumps gives the same total */
static int two_rules(slong *n, const char *kind, const atlas_count_struct *L, const atlas_count_struct *R)
{
    static const char *names[4] = { "fold", "pitchfork-y", "fold-axis", "contact-axis" };
    static const int tab[4][3][4] = {
        { { 0, 0, 0, 0 }, { 0, 4, 0, 2 }, { 0, -4, 0, -2 } },    /* fold: a pair of pairs, at the point 2 */
        { { 0, 0, 0, 0 }, { 0, 2, 0, 0 }, { 0, -2, 0, -2 } },    /* pitchfork-y: the lower side */
        { { 0, 0, 0, 0 }, { 2, 0, 1, 0 }, { -2, 0, -1, 0 } },    /* fold-axis: at the point 1 */
        { { 0, 0, 0, 0 }, { 1, 0, 0, 0 }, { -1, 0, -1, 0 } } };  /* contact-axis: the side inside */
    int k[2], nk = 0;
    char buf[120];
    snprintf(buf, sizeof buf, "%s", kind);
    for (char *t = strtok(buf, "+"); t != NULL; t = strtok(NULL, "+"))
        for (int i = 0; i < 4; i++)
            if (strcmp(t, names[i]) == 0 && nk < 2)
                k[nk++] = i;
    if (nk != 2)
        return 0;
    int found = 0;
    for (int u = 0; u < 3; u++)
        for (int v = 0; v < 3; v++)
        {
            const int *a = tab[k[0]][u], *b = tab[k[1]][v];
            if (a[0] + b[0] != R->n_axis - L->n_axis || a[1] + b[1] != R->n_off - L->n_off)
                continue;
            slong t = L->n_axis + L->n_off + a[2] + a[3] + b[2] + b[3];
            if (found && t != *n)
                return 0;
            *n = t;
            found = 1;
        }
    return found;
}

int main(void)
{
    atlas_t A;
    atlas_init(A);
    TEST_CHECK(A->ok, "atlas: %s", A->reason);
    atlas_cad_t C;
    TEST_CHECK(atlas_cad_compute(C, A) == ATLAS_OK, "decomposition: %s", C->reason);
    atlas_cad_compute_irr(C, A);
    slong nirr = 0;
    for (slong j = 0; j < C->ncrit; j++)
        nirr += fmpz_poly_degree(C->kpoly + j) >= 2;
    TEST_CHECK(C->nirr == nirr && nirr > 0, "%ld irrational critical values, %ld fibres", (long) nirr, (long) C->nirr);
    for (slong i = 0; i < C->nirr; i++)
    {
        const atlas_irr_fibre_struct *F = C->irr + i;
        TEST_CHECK(F->status == ATLAS_OK && F->ncell == F->npt + 1, "fibre %ld: %s", (long) i, F->reason);
        for (slong c = 0; c < F->ncell && F->status == ATLAS_OK; c++)
        {
            slong n = F->count[c].n_axis + F->count[c].n_off;
            TEST_CHECK(F->count[c].status == ATLAS_OK && C->count_cells[FLINT_MIN(15, n)] > 0,
                       "fibre %ld cell %ld: count %ld not among the 2-cells' (%s)", (long) i, (long) c, (long) n,
                       F->count[c].reason);
        }
    }
    flint_rand_t st;
    flint_randinit(st);
    /* the witnesses against the core within 2^-30 of k_c */
    slong ncmp = 0, nfail = 0;
    slong nsamp = FLINT_MIN(C->nirr, TEST_ITERS(10));
    fmpq_t km, kk, e;
    fmpq_init(km); fmpq_init(kk); fmpq_init(e);
    for (slong s = 0; s < nsamp; s++)
    {
        const atlas_irr_fibre_struct *F = C->irr + (nsamp == C->nirr ? s : (slong) n_randint(st, (ulong) C->nirr));
        if (F->status != ATLAS_OK)
            continue;
        kc_mid(km, F);
        for (slong c = 0; c < F->ncell; c++)
            for (int side = -1; side <= 1; side += 2)
            {
                fmpq_set_si(e, side, 1);
                fmpq_div_2exp(e, e, 31);
                fmpq_add(kk, km, e);
                atlas_count_struct r;
                int ok = atlas_core_count(&r, F->witness + c, kk) == ATLAS_OK;
                TEST_CHECK(ok && same(&r, F->count + c), "a_w = %s, k'' = %s: core %ld (%s), fibre cell %ld", qs(F->witness + c),
                           qs(kk), (long) (r.n_axis + r.n_off), r.reason, (long) (F->count[c].n_axis + F->count[c].n_off));
                ncmp++;
                nfail += !(ok && same(&r, F->count + c));
            }
    }
    printf("t_atlas_irr: %ld witnesses compared with the core at k_c -+ 2^-31 (%ld failed)\n", (long) ncmp, (long) nfail);
    /* the points against the sections of the rational fibres over k_c -+ 2^-60 */
    slong npts = 0, nclus = 0;
    for (slong s = 0; s < FLINT_MIN(C->nirr, TEST_ITERS(6)); s++)
    {
        const atlas_irr_fibre_struct *F = C->irr + n_randint(st, (ulong) C->nirr);
        if (F->status != ATLAS_OK)
            continue;
        kc_mid(km, F);
        int *seen = flint_calloc(F->npt + 1, sizeof(int));
        int okall = 1;
        arb_t d, eps;
        arb_init(d); arb_init(eps);
        arb_set_si(eps, 1);
        arb_mul_2exp_si(eps, eps, -12);
        for (int side = -1; side <= 1; side += 2)
        {
            fmpq_set_si(e, side, 1);
            fmpq_div_2exp(e, e, 60);
            fmpq_add(kk, km, e);
            atlas_fibre_t N;
            int ok = atlas_fibre_init(N, A, kk) == ATLAS_OK;
            TEST_CHECK(ok, "fibre over %s: %s", qs(kk), N->reason);
            for (slong j = 0; ok && j < N->nsec; j++)
            {
                /* the nearest point of the fibre: within 2^-12, and the only one */
                slong near = -1, nn = 0;
                for (slong p = 0; p < F->npt; p++)
                {
                    arb_sub(d, N->sec[j].value, F->pt + p, 256);
                    arb_abs(d, d);
                    if (arb_lt(d, eps))
                    {
                        near = p;
                        nn++;
                    }
                }
                if (nn == 1)
                    seen[near] = 1;
                else
                    okall = 0;
                TEST_CHECK(nn == 1, "section %ld over %s (a = %s): near %ld points of the fibre", (long) j, qs(kk),
                           arb_get_str(N->sec[j].value, 12, 0), (long) nn);
            }
            atlas_fibre_clear(N);
        }
        slong ns = 0;
        for (slong p = 0; p < F->npt; p++)
            ns += seen[p];
        TEST_CHECK(okall && ns == F->npt, "fibre %s: %ld points, %ld of them limits of sections", arb_get_str(F->kval, 12, 0),
                   (long) F->npt, (long) ns);
        npts += F->npt;
        nclus += ns;
        flint_free(seen);
        arb_clear(d); arb_clear(eps);
    }
    printf("t_atlas_irr: %ld points of sampled fibres, %ld found as limits of the neighbouring sections\n", (long) npts,
           (long) nclus);
    /* the segment argument refuses a witness on a curve: k = 1/2 (a rational critical value, m = 2k - 1) at a
       rational point of its fibre (a = 1/2, the contact at a source) */
    {
        fmpz_poly_t m;
        arb_t kv;
        fmpq_t a, lo, hi;
        atlas_count_struct c;
        fmpz_poly_init(m);
        arb_init(kv);
        fmpq_init(a); fmpq_init(lo); fmpq_init(hi);
        fmpz_poly_set_coeff_si(m, 0, -1);
        fmpz_poly_set_coeff_si(m, 1, 2);
        arb_set_d(kv, 0.5);
        mag_set_d(arb_radref(kv), 1e-3);
        fmpq_set_si(a, 1, 2);
        TEST_CHECK(atlas_irr_segment_count(&c, lo, hi, A, a, m, kv) != ATLAS_OK, "a witness on a curve was accepted");
        fmpq_set_si(a, 3, 1);
        int r = atlas_irr_segment_count(&c, lo, hi, A, a, m, kv);
        atlas_count_struct d;
        TEST_CHECK(r == ATLAS_OK && atlas_core_count(&d, a, lo) == ATLAS_OK && same(&c, &d)
                   && fmpq_cmp(lo, hi) < 0, "the segment at a = 3 over k = 1/2: %s", c.reason);
        fmpz_poly_clear(m);
        arb_clear(kv);
        fmpq_clear(a); fmpq_clear(lo); fmpq_clear(hi);
    }
    /* the points */
    slong nrule = 0, wrong = 0, tamper = 0, fake = 0, ntworule = 0, ntwomut = 0;
    const int kinds[5] = { ATLAS_EV_FOLD, ATLAS_EV_PITCHFORK_Y, ATLAS_EV_FOLD_AXIS, ATLAS_EV_CONTACT_AXIS, ATLAS_EV_SPURIOUS };
    for (slong i = 0; i < C->nirr; i++)
    {
        atlas_irr_fibre_struct *F = C->irr + i;
        for (slong g = 0; g < F->npt && F->pcount != NULL; g++)
        {
            const atlas_section_count_struct *sc = F->pcount + g;
            if (sc->count.status != ATLAS_OK)
                continue;
            const atlas_count_struct *L = F->count + g, *R = F->count + g + 1;
            slong n, ndeg;
            char kb[120];
            if (strchr(kind_x(kb, sizeof kb, sc->kind), '+') != NULL)
            {
                /* two kinds that change counts: the recomputation's count, checked by the two rules in turn */
                TEST_CHECK(sc->direct && sc->sep && two_rules(&n, kb, L, R) && n == sc->count.n_axis + sc->count.n_off,
                           "fibre %ld point %ld (%s): %ld | %ld -> %ld, not the two rules in turn", (long) i, (long) g,
                           sc->kind, (long) (L->n_axis + L->n_off), (long) (R->n_axis + R->n_off),
                           (long) (sc->count.n_axis + sc->count.n_off));
                ntworule++;
                atlas_section_count_struct cp = *sc;
                cp.sep = 0;
                TEST_CHECK(atlas_irr_point_count_given(&cp, C, F, A, g, L, R) != ATLAS_OK,
                           "fibre %ld point %ld (%s): two kinds not on separate factors were accepted", (long) i, (long) g, sc->kind);
                cp = *sc;
                cp.mult_x = 2;
                TEST_CHECK(atlas_irr_point_count_given(&cp, C, F, A, g, L, R) != ATLAS_OK,
                           "fibre %ld point %ld (%s): a double zero was accepted", (long) i, (long) g, sc->kind);
                atlas_count_struct T = *R;
                T.n_off += 2;
                T.n_saddle += 1;
                T.n_max += 1;
                cp = *sc;
                int acc = atlas_irr_point_count_given(&cp, C, F, A, g, L, &T) == ATLAS_OK;
                /* accepted only where the made-up neighbour fits the two rules in turn with the same count */
                TEST_CHECK(!acc || (two_rules(&n, kb, L, &T) && n == cp.count.n_axis + cp.count.n_off),
                           "fibre %ld point %ld (%s): a tampered neighbour (2 more off the axis) was accepted", (long) i,
                           (long) g, sc->kind);
                ntwomut += 2 + !acc;
                continue;
            }
            int ap = kind_rule(&n, &ndeg, kind_x(kb, sizeof kb, sc->kind), L->n_axis + L->n_off, R->n_axis + R->n_off);
            TEST_CHECK(ap && n == sc->count.n_axis + sc->count.n_off && ndeg == sc->count.n_degenerate
                           && sc->count.n_saddle + sc->count.n_max + sc->count.n_min + sc->count.n_type_undecided + ndeg == n,
                       "fibre %ld point %ld (%s): %ld | %ld -> %ld (%ld degenerate)", (long) i, (long) g, sc->kind,
                       (long) (L->n_axis + L->n_off), (long) (R->n_axis + R->n_off), (long) (sc->count.n_axis + sc->count.n_off),
                       (long) sc->count.n_degenerate);
            nrule++;
            if (i % 4 != 0)
                continue;
            int evx = sc->events & ~ATLAS_EV_SPURIOUS_ANY, ev = evx ? evx : ATLAS_EV_SPURIOUS;
            atlas_section_count_struct cp;
            if (!same(L, R))
                for (int m = 0; m < 5; m++)
                {
                    if (kinds[m] == ev)
                        continue;
                    cp = *sc;
                    cp.events = kinds[m];
                    TEST_CHECK(atlas_irr_point_count_given(&cp, C, F, A, g, L, R) != ATLAS_OK,
                               "fibre %ld point %ld (%s): the wrong kind %d was accepted", (long) i, (long) g, sc->kind, kinds[m]);
                    wrong++;
                }
            atlas_count_struct T = *R;
            if (ev == ATLAS_EV_CONTACT_AXIS)
            {
                T.n_off += 2;
                T.n_saddle += 2;
            }
            else
            {
                T.n_axis += 1;
                T.n_saddle += 1;
            }
            cp = *sc;
            TEST_CHECK(atlas_irr_point_count_given(&cp, C, F, A, g, L, &T) != ATLAS_OK,
                       "fibre %ld point %ld (%s): a tampered neighbour was accepted", (long) i, (long) g, sc->kind);
            tamper++;
            if ((ev == ATLAS_EV_FOLD && same(L, R) && L->n_off == 0) || (ev == ATLAS_EV_FOLD_AXIS && same(L, R)))
            {
                T = *R;
                if (ev == ATLAS_EV_FOLD)
                {
                    T.n_off += 4;
                    T.n_saddle += 2;
                    T.n_max += 2;
                }
                else
                {
                    T.n_axis += 2;
                    T.n_saddle += 1;
                    T.n_max += 1;
                }
                cp = *sc;
                TEST_CHECK(atlas_irr_point_count_given(&cp, C, F, A, g, L, &T) != ATLAS_OK,
                           "fibre %ld point %ld (%s): a fake fold was not caught at (a*, k_c)", (long) i, (long) g, sc->kind);
                fake++;
            }
        }
    }
    printf("t_atlas_irr: %ld certified points checked by the kind's rule; %ld wrong kinds, %ld tampered neighbours, "
           "%ld fake folds refused\n", (long) nrule, (long) wrong, (long) tamper, (long) fake);
    /* the points where a meets-spurious event meets another kind X (notes/atlas.md, "Two events at one
       point"): certified by X's rule (checked above on every certified point) and recomputed at (a*, k_c)
       (which proves there that the closed-form point is the only one over its abscissa); a wrong X, a
       tampered neighbour, X's curve claimed to vanish twice or from two factors are refused */
    slong ntwo = 0, ntwo_mut = 0;
    for (slong i = 0; i < C->nirr; i++)
    {
        atlas_irr_fibre_struct *F = C->irr + i;
        for (slong g = 0; g < F->npt && F->pcount != NULL; g++)
        {
            const atlas_section_count_struct *sc = F->pcount + g;
            int sp = sc->events & ATLAS_EV_SPURIOUS_ANY, evx = sc->events & ~ATLAS_EV_SPURIOUS_ANY;
            slong nf = 0;
            for (slong j = 0; j < C->nfac; j++)
                nf += (F->pt_fac[g] >> j) & 1;
            if (sc->count.status != ATLAS_OK || nf < 2 || sc->sep)
                continue;
            TEST_CHECK(sp != 0 && sc->direct && sc->nfac_x <= 1 && (evx == 0 || sc->mult_x == 1),
                       "fibre %ld point %ld (%s): certified with %ld factors but not as X + meets-spurious, recomputed", (long) i,
                       (long) g, sc->kind, (long) nf);
            ntwo++;
            const atlas_count_struct *L = F->count + g, *R = F->count + g + 1;
            atlas_section_count_struct cp;
            for (int m = 0; m < 5 && !same(L, R); m++)
            {
                if (kinds[m] == (evx ? evx : ATLAS_EV_SPURIOUS))
                    continue;
                cp = *sc;
                cp.events = kinds[m] | sp;
                TEST_CHECK(atlas_irr_point_count_given(&cp, C, F, A, g, L, R) != ATLAS_OK,
                           "fibre %ld point %ld (%s): the wrong kind %d (+ meets-spurious) was accepted", (long) i, (long) g,
                           sc->kind, kinds[m]);
                ntwo_mut++;
            }
            atlas_count_struct T = *L;
            if (evx == ATLAS_EV_CONTACT_AXIS)
                T.n_off += 2;   /* one more on the axis would be a consistent contact */
            else
                T.n_axis += 1;
            T.n_saddle += evx == ATLAS_EV_CONTACT_AXIS ? 2 : 1;
            cp = *sc;
            TEST_CHECK(atlas_irr_point_count_given(&cp, C, F, A, g, &T, R) != ATLAS_OK,
                       "fibre %ld point %ld (%s): a tampered neighbour was accepted", (long) i, (long) g, sc->kind);
            ntwo_mut++;
            if (evx != 0)
            {
                cp = *sc;
                cp.mult_x = 2;
                TEST_CHECK(atlas_irr_point_count_given(&cp, C, F, A, g, L, R) != ATLAS_OK,
                           "fibre %ld point %ld (%s): a double zero of X's curve was accepted", (long) i, (long) g, sc->kind);
                cp = *sc;
                cp.nfac_x = 2;
                TEST_CHECK(atlas_irr_point_count_given(&cp, C, F, A, g, L, R) != ATLAS_OK,
                           "fibre %ld point %ld (%s): two factors of kind X were accepted", (long) i, (long) g, sc->kind);
                ntwo_mut += 2;
            }
        }
    }
    printf("t_atlas_irr: %ld points where two curve factors meet certified (X + meets-spurious), %ld mutations refused\n",
           (long) ntwo, (long) ntwo_mut);
    TEST_CHECK(ntwo >= 20 && ntwo_mut >= 3 * ntwo, "only %ld two-event points, %ld mutations", (long) ntwo, (long) ntwo_mut);
    TEST_CHECK(nrule > 0 && wrong > 0 && tamper > 0 && fake > 0, "nothing checked");
    printf("t_atlas_irr: %ld points with two kinds that change counts (on different equilibria) checked by the two rules "
           "in turn, %ld mutations refused\n", (long) ntworule, (long) ntwomut);
    TEST_CHECK(ntworule >= 5, "only %ld points with two kinds checked", (long) ntworule);
    fmpq_clear(km); fmpq_clear(kk); fmpq_clear(e);
    flint_randclear(st);
    atlas_cad_clear(C);
    atlas_clear(A);
    return foilx_test_finish("t_atlas_irr");
}
