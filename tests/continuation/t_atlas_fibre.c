/* The fibres of the atlas over rational k (sections of the event curves,
   cells, certified counts at witnesses, location of a point):
   - k = 1/5: the values where the fibre's count or types change, and the
     counts between them, equal those of the certified bifurcation table of
     (q1, q2) = (5, 1) (to a -> infinity), and so do the other slices
     k = 7/10, -1/2 (tables of (10, 7) and (2, -1));
   - the decomposition (projection onto k, fibres over the interval witnesses)
     is certified, its open 2-cells have counts 0, 1, 2, 3, 5 (never 4), max 5;
   - at 1500 random rational points (a, k) (fixed seed; k from a pool of 40
     random rationals in (-1, 1), so fibres are shared; a fifth of the points
     exactly on a section where it is rational), the located cell's certified
     count and types equal the core's certified enumeration at the point (off
     the sections), and a point exactly on a section is reported as such. */
#include "harness.h"
#include "cont_atlas.h"
#include "cont_bif.h"
#include "poly_equilibria.h"

/* out of line: GCC 12 warns falsely on fmpq_get_str of a struct member */
static __attribute__((noinline)) char *qs(const fmpq *q)
{
    return fmpq_get_str(NULL, 10, q);
}

static __attribute__((noinline)) slong locate_k(const atlas_cad_t C, const fmpq *k)
{
    return atlas_cad_locate_k(C, k);
}

static slong tot(const atlas_count_struct *c)
{
    return c->n_axis + c->n_off;
}

static void check_slice(const atlas_t A, slong kn, slong kd)
{
    fmpq_t k;
    fmpq_init(k);
    fmpq_set_si(k, kn, kd);
    atlas_fibre_t F;
    TEST_CHECK(atlas_fibre_init(F, A, k) == ATLAS_OK, "fibre k = %ld/%ld: %s", (long) kn, (long) kd, F->reason);
    foilx_params_t p;
    bif_table_t T;
    bif_opts_t o;
    foilx_params_init(p);
    fmpz_set_si(fmpq_numref(p->q1), kd);
    fmpz_set_si(fmpq_numref(p->q2), kn);
    bif_opts_init(o);
    bif_table_init(T);
    TEST_CHECK(bif_table_compute(T, p, o) == BIF_OK, "table (%ld, %ld): %s", (long) kd, (long) kn, T->reason);
    /* the changes of the fibre */
    slong nchf = 0, ncht = 0;
    for (slong i = 0; i + 1 < F->ncell && F->status == ATLAS_OK; i++)
    {
        const atlas_count_struct *l = atlas_fibre_cell_count(F, A, i), *r = atlas_fibre_cell_count(F, A, i + 1);
        TEST_CHECK(l->status == ATLAS_OK && r->status == ATLAS_OK, "k = %ld/%ld: a cell count undecided", (long) kn, (long) kd);
        if (tot(l) == tot(r) && l->n_axis == r->n_axis && l->n_saddle == r->n_saddle && l->n_max == r->n_max)
            continue;
        nchf++;
        /* the same value is a changing value of the table, with the same counts */
        int hit = 0;
        for (slong j = 0; j < T->ncrit; j++)
            if (bif_table_value_changes(T, j) && arb_overlaps(T->crit[j].value, F->sec[i].value))
                hit = tot(l) == T->cell[j].count.n_axis + T->cell[j].count.n_off
                      && tot(r) == T->cell[j + 1].count.n_axis + T->cell[j + 1].count.n_off
                      && r->n_saddle == T->cell[j + 1].count.n_saddle && r->n_max == T->cell[j + 1].count.n_max;
        TEST_CHECK(hit, "k = %ld/%ld: change at section %ld (%s) %ld -> %ld not in the table", (long) kn, (long) kd,
                   (long) i, arb_get_str(F->sec[i].value, 15, 0), (long) tot(l), (long) tot(r));
    }
    for (slong j = 0; j < T->ncrit; j++)
        ncht += bif_table_value_changes(T, j);
    TEST_CHECK(nchf == ncht && ncht > 0, "k = %ld/%ld: %ld changes in the fibre, %ld in the table", (long) kn, (long) kd,
               (long) nchf, (long) ncht);
    /* the last cells agree (to infinity) */
    const atlas_count_struct *last = atlas_fibre_cell_count(F, A, F->ncell - 1);
    TEST_CHECK(tot(last) == T->cell[T->ncrit].count.n_axis + T->cell[T->ncrit].count.n_off, "k = %ld/%ld: last cells differ",
               (long) kn, (long) kd);
    bif_table_clear(T);
    bif_opts_clear(o);
    foilx_params_clear(p);
    atlas_fibre_clear(F);
    fmpq_clear(k);
}

int main(void)
{
    flint_rand_t st;
    flint_randinit(st);
    atlas_t A;
    atlas_init(A);
    TEST_CHECK(A->ok, "atlas: %s", A->reason);
    if (!A->ok)
        return foilx_test_finish("t_atlas_fibre");
    check_slice(A, 1, 5);
    check_slice(A, 7, 10);
    check_slice(A, -1, 2);
    atlas_cad_t C;
    TEST_CHECK(atlas_cad_compute(C, A) == ATLAS_OK, "decomposition: %s", C->reason);
    TEST_CHECK(C->max_count == 5 && C->count_cells[4] == 0 && C->count_cells[5] > 0,
               "decomposition: max count %ld, cells with 4: %ld", (long) C->max_count, (long) C->count_cells[4]);
    int n2 = 0;
    enum { NK = 40 };
    atlas_fibre_struct *F = flint_malloc(NK * sizeof(atlas_fibre_struct));
    for (int i = 0; i < NK; i++)
    {
        fmpq_t k;
        fmpq_init(k);
        do
            fmpq_set_si(k, (slong) n_randint(st, 1999) - 999, 1 + (slong) n_randint(st, 1000));
        while (fmpq_is_zero(k) || fmpq_cmp_si(k, 1) >= 0 || fmpq_cmp_si(k, -1) <= 0);
        TEST_CHECK(atlas_fibre_init(F + i, A, k) == ATLAS_OK, "fibre k = %s: %s", fmpq_get_str(NULL, 10, k), F[i].reason);
        fmpq_clear(k);
    }
    int n = TEST_ITERS(1500), on = 0, off = 0;
    fmpq_t a;
    fmpq_init(a);
    for (int it = 0; it < n; it++)
    {
        atlas_fibre_struct *f = F + n_randint(st, NK);
        if (f->status != ATLAS_OK)
            continue;
        if (it % 5 == 0 && f->nsec > 0)
        {
            /* exactly on a section when it is rational */
            const atlas_section_struct *s = f->sec + n_randint(st, (ulong) f->nsec);
            if (fmpz_poly_degree(s->poly) != 1)
                continue;
            fmpz_neg(fmpq_numref(a), s->poly->coeffs);
            fmpz_set(fmpq_denref(a), s->poly->coeffs + 1);
            fmpq_canonicalise(a);
            slong c = atlas_fibre_locate(f, a);
            TEST_CHECK(c < 0, "a = %s, k = %s: a rational section not located as such (cell %ld)", fmpq_get_str(NULL, 10, a),
                       qs(f->k), (long) c);
            on++;
            continue;
        }
        fmpq_set_si(a, 1 + (slong) n_randint(st, 4000), 1 + (slong) n_randint(st, 1000));
        slong c = atlas_fibre_locate(f, a);
        if (c < 0)
            continue;
        const atlas_count_struct *cc = atlas_fibre_cell_count(f, A, c);
        foilx_params_t p;
        poly_equilibria_t R;
        poly_equilibria_opts_t o;
        foilx_params_init(p);
        fmpq_set(p->a, a);
        fmpq_one(p->q1);
        fmpq_set(p->q2, f->k);
        poly_equilibria_opts_init(o);
        o->digits = 8;
        poly_equilibria_init(R);
        poly_equilibria_solve(R, p, o);
        slong nsad = 0, nmax = 0;
        for (slong i = 0; i < R->n; i++)
        {
            nsad += R->eq[i].potential_type == POTENTIAL_SADDLE;
            nmax += R->eq[i].potential_type == POTENTIAL_MAXIMUM;
        }
        /* the 2-cell of the decomposition: same cell index over the interval's witness */
        slong ki = locate_k(C, f->k);
        if (ki >= 0 && R->status == POLY_CERTIFIED)
        {
            TEST_CHECK(C->fib[ki].ncell == f->ncell, "k = %s: %ld cells, %ld over the interval's witness", qs(f->k),
                       (long) f->ncell, (long) C->fib[ki].ncell);
            if (C->fib[ki].ncell == f->ncell)
            {
                const atlas_count_struct *c2 = C->fib[ki].count + c;
                TEST_CHECK(c2->status == ATLAS_OK && R->n == tot(c2) && nsad == c2->n_saddle && nmax == c2->n_max,
                           "a = %s, k = %s: 2-cell (%ld, %ld) count %ld, core %ld", qs(a), qs(f->k), (long) ki, (long) c,
                           (long) tot(c2), (long) R->n);
                n2++;
            }
        }
        if (R->status == POLY_CERTIFIED && cc->status == ATLAS_OK)
        {
            TEST_CHECK(R->n == tot(cc) && nsad == cc->n_saddle && nmax == cc->n_max,
                       "a = %s, k = %s: located cell %ld (witness %s) count %ld (%ld saddle, %ld max), core %ld (%ld, %ld)",
                       fmpq_get_str(NULL, 10, a), qs(f->k), (long) c,
                       qs(f->witness + c), (long) tot(cc), (long) cc->n_saddle, (long) cc->n_max,
                       (long) R->n, (long) nsad, (long) nmax);
            off++;
        }
        poly_equilibria_clear(R);
        foilx_params_clear(p);
    }
    TEST_CHECK(off >= n / 2, "only %d located points compared", off);
    TEST_CHECK(n2 >= n / 2, "only %d points located in 2-cells", n2);
    printf("t_atlas_fibre: %d points compared (%d through the 2-cells of the decomposition), %d exactly on rational sections\n",
           off, n2, on);
    atlas_cad_clear(C);
    for (int i = 0; i < NK; i++)
        atlas_fibre_clear(F + i);
    flint_free(F);
    fmpq_clear(a);
    atlas_clear(A);
    flint_randclear(st);
    return foilx_test_finish("t_atlas_fibre");
}
