/* The 1-cells of the atlas (the sections over the open k-intervals,
   cont_atlas_cell1.c):
   - every certified section count lies between its neighbours' and its
     types add up (the degenerate ones apart);
   - at sampled sections (fixed seed) the core's certified enumeration at
     rational a just below and just above the algebraic a* (located in the two
     neighbouring cells), with the kind's rule written out here again
     (counts only), gives the section's count and its number of degenerate
     equilibria;
   - over random rational k in random k-intervals the fibre's sections have
     the same kinds and counts as over the interval's witness (the count is
     constant along each 1-cell: recomputed at other algebraic points), and
     where a section is rational the core's enumeration exactly at (a*, k)
     (no degenerate equilibrium there) gives the same count and types;
   - a wrong kind forced on a section where the count changes is refused, a
     neighbour's count tampered with is refused, and a fold (of Q or on the
     axis) whose neighbours are tampered into a consistent-looking pattern is
     caught by the recomputation at the algebraic point;
   - every section is recomputed at its algebraic point. */
#include <string.h>
#include <arb_fmpz_poly.h>
#include <acb.h>
#include "harness.h"
#include "cont_atlas.h"
#include "poly_equilibria.h"
#include "atlas_rule.h"

static __attribute__((noinline)) char *qs(const fmpq *q)
{
    return fmpq_get_str(NULL, 10, q);
}

static slong tot(const atlas_count_struct *c)
{
    return c->n_axis + c->n_off;
}

/* the core's certified enumeration at (a, k): 1 when certified */
static int core(slong *n, slong *nsad, slong *nmax, slong *nmin, const fmpq *a, const fmpq *k)
{
    atlas_count_struct c;
    int ok = atlas_core_count(&c, a, k) == ATLAS_OK;
    *n = c.n_axis + c.n_off;
    *nsad = c.n_saddle;
    *nmax = c.n_max;
    *nmin = c.n_min;
    return ok;
}

/* a rational a within 2^-e below (side < 0) or above the section's root, outside its ball */
static void beside(fmpq_t r, const atlas_section_struct *s, int side, slong e)
{
    slong d = fmpz_poly_degree(s->poly);
    acb_ptr z = _acb_vec_init(d);
    arb_t b;
    arf_t t;
    fmpq_t lo, hi, eps;
    arb_init(b);
    arf_init(t);
    fmpq_init(lo); fmpq_init(hi); fmpq_init(eps);
    arb_set(b, s->value);
    arb_fmpz_poly_complex_roots(z, s->poly, 0, 256);
    for (slong m = 0; m < d; m++)
        if (acb_is_real(z + m) && arb_overlaps(acb_realref(z + m), s->value))
            arb_set(b, acb_realref(z + m));
    fmpq_one(eps);
    fmpq_div_2exp(eps, eps, (ulong) e);
    if (side < 0)
    {
        arb_get_lbound_arf(t, b, 256);
        arf_get_fmpq(hi, t);
        fmpq_sub(lo, hi, eps);
    }
    else
    {
        arb_get_ubound_arf(t, b, 256);
        arf_get_fmpq(lo, t);
        fmpq_add(hi, lo, eps);
    }
    fmpq_simplest_between(r, lo, hi);
    if (fmpq_equal(r, side < 0 ? hi : lo))
        fmpq_set(r, side < 0 ? lo : hi);
    _acb_vec_clear(z, d);
    arb_clear(b);
    arf_clear(t);
    fmpq_clear(lo); fmpq_clear(hi); fmpq_clear(eps);
}

static int same_neighbours(const atlas_fibre_struct *Fb, slong j)
{
    const atlas_count_struct *L = Fb->count + j, *R = Fb->count + j + 1;
    return L->n_axis == R->n_axis && L->n_off == R->n_off && L->n_saddle == R->n_saddle && L->n_max == R->n_max
           && L->n_min == R->n_min;
}

int main(void)
{
    flint_rand_t st;
    flint_randinit(st);
    atlas_t A;
    atlas_init(A);
    TEST_CHECK(A->ok, "atlas: %s", A->reason);
    atlas_cad_t C;
    TEST_CHECK(atlas_cad_compute(C, A) == ATLAS_OK, "decomposition: %s", C->reason);
    /* 1. the invariants of every section */
    slong nsec = 0, ndec = 0;
    for (slong i = 0; i < C->nint; i++)
    {
        atlas_fibre_struct *Fb = C->fib + i;
        TEST_CHECK(Fb->nsec == 0 || Fb->scount != NULL, "interval %ld: sections not counted", (long) i);
        for (slong j = 0; j < Fb->nsec && Fb->scount != NULL; j++)
        {
            const atlas_section_count_struct *sc = Fb->scount + j;
            const atlas_count_struct *c = &sc->count, *L = Fb->count + j, *R = Fb->count + j + 1;
            nsec++;
            if (c->status != ATLAS_OK)
                continue;
            ndec++;
            slong n = tot(c);
            TEST_CHECK(FLINT_MIN(tot(L), tot(R)) <= n && n <= FLINT_MAX(tot(L), tot(R)),
                       "interval %ld section %ld (%s): %ld not between %ld and %ld", (long) i, (long) j, sc->kind, (long) n,
                       (long) tot(L), (long) tot(R));
            TEST_CHECK(c->n_saddle + c->n_max + c->n_min + c->n_type_undecided + c->n_degenerate == n,
                       "interval %ld section %ld: the types do not add up", (long) i, (long) j);
            TEST_CHECK((c->n_degenerate > 0) == (sc->degenerate[0] != '\0'),
                       "interval %ld section %ld: degenerate %ld but type '%s'", (long) i, (long) j, (long) c->n_degenerate,
                       sc->degenerate);
        }
    }
    TEST_CHECK(nsec == C->ncells1 && ndec == C->ncells1_decided, "1-cells: %ld / %ld, summary %ld / %ld", (long) ndec,
               (long) nsec, (long) C->ncells1_decided, (long) C->ncells1);
    TEST_CHECK(ndec >= nsec * 9 / 10, "only %ld of %ld sections decided", (long) ndec, (long) nsec);
    TEST_CHECK(C->ncells1_direct == ndec, "only %ld of %ld decided sections recomputed at the algebraic point",
               (long) C->ncells1_direct, (long) ndec);
    /* 2. the core just either side, and the kind's rule */
    int n2 = TEST_ITERS(60), cmp2 = 0;
    fmpq_t am, ap;
    fmpq_init(am); fmpq_init(ap);
    for (int it = 0; it < n2; it++)
    {
        atlas_fibre_struct *Fb = C->fib + n_randint(st, (ulong) C->nint);
        if (Fb->nsec == 0)
            continue;
        slong j = (slong) n_randint(st, (ulong) Fb->nsec);
        const atlas_section_count_struct *sc = Fb->scount + j;
        if (sc->count.status != ATLAS_OK)
            continue;
        beside(am, Fb->sec + j, -1, 24);
        beside(ap, Fb->sec + j, 1, 24);
        if (atlas_fibre_locate(Fb, am) != j || atlas_fibre_locate(Fb, ap) != j + 1)
            continue;   /* the neighbouring cell is narrower than 2^-24 */
        slong nl, nr, s1, x1, m1, n = -1, ndeg = -1;
        if (!core(&nl, &s1, &x1, &m1, am, Fb->k) || !core(&nr, &s1, &x1, &m1, ap, Fb->k))
            continue;
        char kb[120];
        TEST_CHECK(kind_rule(&n, &ndeg, kind_x(kb, sizeof kb, sc->kind), nl, nr), "k = %s, a* in (%s, %s): kind %s, core %ld | %ld", qs(Fb->k),
                   qs(am), qs(ap), sc->kind, (long) nl, (long) nr);
        TEST_CHECK(n == tot(&sc->count) && ndeg == sc->count.n_degenerate,
                   "k = %s, a* in (%s, %s), %s: section %ld (%ld degenerate), core either side %ld | %ld and the rule: %ld (%ld)",
                   qs(Fb->k), qs(am), qs(ap), sc->kind, (long) tot(&sc->count), (long) sc->count.n_degenerate, (long) nl,
                   (long) nr, (long) n, (long) ndeg);
        cmp2++;
    }
    TEST_CHECK(cmp2 >= n2 / 3, "only %d sections compared with the core either side", cmp2);
    /* 3. other k in the intervals: the same 1-cells; rational sections against the core at the point */
    int nf = TEST_ITERS(8), cmp3 = 0, exact3 = 0;
    fmpq_t k, lo, hi, a;
    fmpq_init(k); fmpq_init(lo); fmpq_init(hi); fmpq_init(a);
    for (int it = 0; it < nf; it++)
    {
        slong ki = 1 + (slong) n_randint(st, (ulong) C->nint - 2);
        arf_t b;
        arf_init(b);
        arb_get_ubound_arf(b, C->kval + ki - 1, 128);
        arf_get_fmpq(lo, b);
        arb_get_lbound_arf(b, C->kval + ki, 128);
        arf_get_fmpq(hi, b);
        arf_clear(b);
        /* a random rational of the interval's inner part, not its witness */
        fmpq_sub(k, hi, lo);
        fmpq_mul_si(k, k, 1 + (slong) n_randint(st, 98));
        fmpq_div_fmpz(k, k, (fmpz[]) { 100 });
        fmpq_add(k, k, lo);
        fmpq_sub(hi, hi, k);
        fmpq_div_2exp(hi, hi, 7);
        fmpq_add(hi, hi, k);
        fmpq_simplest_between(k, k, hi);
        if (atlas_cad_locate_k(C, k) != ki || fmpq_equal(k, C->fib[ki].k))
            continue;
        atlas_fibre_t F;
        atlas_fibre_struct *W = C->fib + ki;
        if (atlas_fibre_init(F, A, k) == ATLAS_OK && F->ncell == W->ncell)
        {
            atlas_fibre_count_sections(F, A);
            for (slong j = 0; j < F->nsec; j++)
            {
                const atlas_section_count_struct *s = F->scount + j, *w = W->scount + j;
                TEST_CHECK(strcmp(s->kind, w->kind) == 0 && s->count.status == w->count.status
                               && (s->count.status != ATLAS_OK
                                   || (tot(&s->count) == tot(&w->count) && s->count.n_saddle == w->count.n_saddle
                                       && s->count.n_max == w->count.n_max && s->count.n_min == w->count.n_min
                                       && s->count.n_degenerate == w->count.n_degenerate)),
                           "k = %s (interval %ld, witness %s), section %ld: %s %ld / witness %s %ld", qs(k), (long) ki,
                           qs(W->k), (long) j, s->kind, (long) tot(&s->count), w->kind, (long) tot(&w->count));
                cmp3++;
                if (fmpz_poly_degree(F->sec[j].poly) != 1 || s->count.status != ATLAS_OK || s->count.n_degenerate)
                    continue;
                fmpz_neg(fmpq_numref(a), F->sec[j].poly->coeffs);
                fmpz_set(fmpq_denref(a), F->sec[j].poly->coeffs + 1);
                fmpq_canonicalise(a);
                slong n, ns, nx, nm;
                if (!core(&n, &ns, &nx, &nm, a, k))
                    continue;
                TEST_CHECK(n == tot(&s->count) && ns == s->count.n_saddle && nx == s->count.n_max && nm == s->count.n_min,
                           "(a, k) = (%s, %s) on a %s section: count %ld (%ld, %ld, %ld), core %ld (%ld, %ld, %ld)", qs(a),
                           qs(k), s->kind, (long) tot(&s->count), (long) s->count.n_saddle, (long) s->count.n_max,
                           (long) s->count.n_min, (long) n, (long) ns, (long) nx, (long) nm);
                exact3++;
            }
        }
        atlas_fibre_clear(F);
    }
    TEST_CHECK(cmp3 >= nf && exact3 >= nf / 2, "only %d sections over other k, %d exactly at rational points", cmp3, exact3);
    /* 4. wrong kinds, tampered neighbours */
    int wrong = 0, tamper = 0, caught_direct = 0;
    const int kinds[5] = { ATLAS_EV_FOLD, ATLAS_EV_PITCHFORK_Y, ATLAS_EV_FOLD_AXIS, ATLAS_EV_CONTACT_AXIS, ATLAS_EV_SPURIOUS };
    for (slong i = 0; i < C->nint; i += 3)
    {
        atlas_fibre_struct *Fb = C->fib + i;
        for (slong j = 0; j < Fb->nsec; j++)
        {
            const atlas_section_count_struct *sc = Fb->scount + j;
            if (sc->count.status != ATLAS_OK)
                continue;
            int evx = sc->events & ~ATLAS_EV_SPURIOUS_ANY, ev = evx ? evx : ATLAS_EV_SPURIOUS;
            atlas_section_count_struct cp;
            if (!same_neighbours(Fb, j))
                for (int m = 0; m < 5; m++)
                {
                    if (kinds[m] == ev)
                        continue;
                    cp = *sc;
                    cp.events = kinds[m];
                    TEST_CHECK(atlas_section_count_given(&cp, Fb, A, j, NULL) != ATLAS_OK,
                               "k = %s section %ld (%s): the wrong kind %d was accepted (count %ld)", qs(Fb->k), (long) j,
                               sc->kind, kinds[m], (long) tot(&cp.count));
                    wrong++;
                }
            atlas_count_struct save = Fb->count[j + 1];
            if (ev == ATLAS_EV_CONTACT_AXIS)
            {
                Fb->count[j + 1].n_off += 2;
                Fb->count[j + 1].n_saddle += 2;
            }
            else
            {
                Fb->count[j + 1].n_axis += 1;
                Fb->count[j + 1].n_saddle += 1;
            }
            cp = *sc;
            TEST_CHECK(atlas_section_count_given(&cp, Fb, A, j, NULL) != ATLAS_OK,
                       "k = %s section %ld (%s): a tampered neighbour was accepted", qs(Fb->k), (long) j, sc->kind);
            tamper++;
            Fb->count[j + 1] = save;
            if (ev == ATLAS_EV_FOLD && sc->direct && same_neighbours(Fb, j) && Fb->count[j].n_off == 0)
            {
                /* a consistent-looking fold (0 | 4 off the axis) that is not one: the point says no */
                Fb->count[j + 1].n_off += 4;
                Fb->count[j + 1].n_saddle += 2;
                Fb->count[j + 1].n_max += 2;
                cp = *sc;
                TEST_CHECK(atlas_section_count_given(&cp, Fb, A, j, NULL) != ATLAS_OK,
                           "k = %s section %ld: a fake fold was not caught at the algebraic point", qs(Fb->k), (long) j);
                caught_direct++;
                Fb->count[j + 1] = save;
            }
            if (ev == ATLAS_EV_FOLD_AXIS && sc->direct && same_neighbours(Fb, j))
            {
                /* a consistent-looking fold on the axis (2 more on y = 0: a saddle and a maximum) */
                Fb->count[j + 1].n_axis += 2;
                Fb->count[j + 1].n_saddle += 1;
                Fb->count[j + 1].n_max += 1;
                cp = *sc;
                TEST_CHECK(atlas_section_count_given(&cp, Fb, A, j, NULL) != ATLAS_OK,
                           "k = %s section %ld: a fake fold on the axis was not caught at the algebraic point", qs(Fb->k),
                           (long) j);
                caught_direct++;
                Fb->count[j + 1] = save;
            }
        }
    }
    TEST_CHECK(wrong >= 20 && tamper >= 50 && caught_direct >= 1, "only %d wrong kinds, %d tampered, %d fake folds tried",
               wrong, tamper, caught_direct);
    /* 5. the point on the rational critical fibre k = 1/4 where a fold meets a meets-spurious event: certified
       by the fold's rule and recomputed at a*; independently, the core's certified enumeration at rational a
       within 2^-24 (or closer) below and above a* (located in the two neighbouring cells) with the rule written
       out here; a wrong kind, a tampered neighbour, a double zero of the fold's curve are refused */
    int n5 = 0, mut5 = 0;
    {
        fmpq_t kq;
        fmpq_init(kq);
        fmpq_set_si(kq, 1, 4);
        atlas_fibre_t F;
        TEST_CHECK(atlas_fibre_init(F, A, kq) == ATLAS_OK, "the fibre over k = 1/4: %s", F->reason);
        atlas_fibre_count_sections(F, A);
        for (slong j = 0; j < F->nsec; j++)
        {
            const atlas_section_count_struct *sc = F->scount + j;
            int sp = sc->events & ATLAS_EV_SPURIOUS_ANY, evx = sc->events & ~ATLAS_EV_SPURIOUS_ANY;
            if (sp == 0 || evx == 0 || sc->events == (ATLAS_EV_CONTACT_AXIS | ATLAS_EV_SPURIOUS_AXIS))
                continue;
            TEST_CHECK(sc->count.status == ATLAS_OK && sc->direct, "k = 1/4 section %ld (%s): %s", (long) j, sc->kind,
                       sc->count.reason);
            slong e = 24;
            do
            {
                beside(am, F->sec + j, -1, e);
                beside(ap, F->sec + j, 1, e);
                e += 8;
            } while ((atlas_fibre_locate(F, am) != j || atlas_fibre_locate(F, ap) != j + 1) && e <= 64);
            slong nl = -1, nr = -1, s1, x1, m1, n = -1, ndeg = -1;
            char kb[120];
            TEST_CHECK(atlas_fibre_locate(F, am) == j && atlas_fibre_locate(F, ap) == j + 1 && core(&nl, &s1, &x1, &m1, am, kq)
                           && core(&nr, &s1, &x1, &m1, ap, kq),
                       "k = 1/4 section %ld: the core either side (%s, %s)", (long) j, qs(am), qs(ap));
            TEST_CHECK(nl == tot(F->count + j) && nr == tot(F->count + j + 1)
                           && kind_rule(&n, &ndeg, kind_x(kb, sizeof kb, sc->kind), nl, nr) && n == tot(&sc->count)
                           && ndeg == sc->count.n_degenerate,
                       "k = 1/4 section %ld (%s): core %ld | %ld (cells %ld | %ld), the rule %ld (%ld degenerate), section %ld (%ld)",
                       (long) j, sc->kind, (long) nl, (long) nr, (long) tot(F->count + j), (long) tot(F->count + j + 1), (long) n,
                       (long) ndeg, (long) tot(&sc->count), (long) sc->count.n_degenerate);
            char *sm = qs(am), *sp2 = qs(ap);
            printf("t_atlas_cells: k = 1/4, a* in (%s, %s): %s, core either side %ld | %ld, the section %ld (%ld degenerate: %s)\n",
                   sm, sp2, sc->kind, (long) nl, (long) nr, (long) tot(&sc->count), (long) sc->count.n_degenerate,
                   sc->degenerate);
            flint_free(sm);
            flint_free(sp2);
            n5++;
            atlas_section_count_struct cp;
            for (int m = 0; m < 5 && !same_neighbours(F, j); m++)
            {
                if (kinds[m] == evx)
                    continue;
                cp = *sc;
                cp.events = kinds[m] | sp;
                TEST_CHECK(atlas_section_count_given(&cp, F, A, j, NULL) != ATLAS_OK,
                           "k = 1/4 section %ld: the wrong kind %d was accepted", (long) j, kinds[m]);
                mut5++;
            }
            atlas_count_struct save = F->count[j];
            F->count[j].n_axis += 1;
            F->count[j].n_saddle += 1;
            cp = *sc;
            TEST_CHECK(atlas_section_count_given(&cp, F, A, j, NULL) != ATLAS_OK,
                       "k = 1/4 section %ld: a tampered neighbour was accepted", (long) j);
            F->count[j] = save;
            cp = *sc;
            cp.mult_x = 2;
            TEST_CHECK(atlas_section_count_given(&cp, F, A, j, NULL) != ATLAS_OK,
                       "k = 1/4 section %ld: a double zero of the fold's curve was accepted", (long) j);
            mut5 += 2;
        }
        atlas_fibre_clear(F);
        fmpq_clear(kq);
    }
    TEST_CHECK(n5 >= 1 && mut5 >= 2, "k = 1/4: %d two-event sections, %d mutations", n5, mut5);
    printf("t_atlas_cells: %ld of %ld 1-cells decided; %d against the core either side; %d sections over other k (%d at "
           "rational points against the core); %d wrong kinds, %d tampered neighbours, %d fake folds refused\n",
           (long) ndec, (long) nsec, cmp2, cmp3, exact3, wrong, tamper, caught_direct);
    fmpq_clear(am); fmpq_clear(ap);
    fmpq_clear(k); fmpq_clear(lo); fmpq_clear(hi); fmpq_clear(a);
    atlas_cad_clear(C);
    atlas_clear(A);
    flint_randclear(st);
    return foilx_test_finish("t_atlas_cells");
}
