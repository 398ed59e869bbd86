/* atlas_count_at: the count at an algebraic a* located in the atlas fibre.
   Over 6 random rational k (fixed seed): at every section a* of the fibre it
   equals the fibre's certified section count, also for the parameters
   mirrored (q1, q2) = (k, 1), scaled (R = 3/2, a* times 3/2) and with the
   sign (-1, -k); at the root of a^2 - (w^2 + 1/1000003) next to the witness w
   of each open cell it is that cell's certified count, which equals the core's
   certified enumeration at w; refused: a ball with no root, k = 1 (the table's
   own fibre). */
#include <string.h>
#include "harness.h"
#include "cont_atlas.h"

static int same(const atlas_count_struct *x, const atlas_count_struct *y)
{
    return x->status == y->status && x->n_axis == y->n_axis && x->n_off == y->n_off && x->n_saddle == y->n_saddle
           && x->n_max == y->n_max && x->n_min == y->n_min && x->n_degenerate == y->n_degenerate;
}

/* the polynomial of 3/2 times a root of f: 3^d f(2a/3) */
static void scale_poly(fmpz_poly_t r, const fmpz_poly_t f)
{
    slong d = fmpz_poly_degree(f);
    fmpz_t t;
    fmpz_init(t);
    fmpz_poly_zero(r);
    for (slong i = 0; i <= d; i++)
    {
        fmpz_ui_pow_ui(t, 3, (ulong) (d - i));
        fmpz_mul(t, t, f->coeffs + i);
        fmpz_mul_2exp(t, t, (ulong) i);
        fmpz_poly_set_coeff_fmpz(r, i, t);
    }
    fmpz_clear(t);
}

int main(void)
{
    flint_rand_t st;
    flint_randinit(st);
    atlas_t A;
    atlas_init(A);
    TEST_CHECK(A->ok, "atlas derived: %s", A->reason);
    slong nk = TEST_ITERS(6), nsec = 0, ncell = 0;
    for (slong it = 0; it < nk; it++)
    {
        fmpq_t k, r;
        fmpq_init(k);
        fmpq_init(r);
        slong den = 5 + n_randint(st, 40);
        do
            fmpq_set_si(k, (slong) n_randint(st, 2 * den + 1) - den, den);
        while (fmpq_is_zero(k) || fmpz_cmpabs(fmpq_numref(k), fmpq_denref(k)) >= 0);
        char *ks = fmpq_get_str(NULL, 10, k);
        atlas_fibre_t F;
        if (atlas_fibre_init(F, A, k) != ATLAS_OK)
        {
            /* a critical k: its fibre may still be fine; skip when not */
            atlas_fibre_clear(F);
            flint_free(ks);
            fmpq_clear(k);
            fmpq_clear(r);
            continue;
        }
        atlas_fibre_count_sections(F, A);
        foilx_params_t p[4];
        for (int v = 0; v < 4; v++)
        {
            foilx_params_init(p[v]);
            fmpq_one(p[v]->a);
        }
        fmpq_one(p[0]->q1);
        fmpq_set(p[0]->q2, k);                       /* (1, k) */
        fmpq_set(p[1]->q1, k);
        fmpq_one(p[1]->q2);                          /* mirrored */
        fmpq_one(p[2]->q1);
        fmpq_set(p[2]->q2, k);
        fmpq_set_si(p[2]->R, 3, 2);                  /* scaled */
        fmpq_set_si(p[3]->q1, -1, 1);
        fmpq_neg(p[3]->q2, k);                       /* sign */
        for (slong j = 0; j < F->nsec; j++)
        {
            const atlas_section_count_struct *sc = F->scount + j;
            fmpz_poly_t f;
            arb_t b, t;
            fmpz_poly_init(f);
            arb_init(b);
            arb_init(t);
            for (int v = 0; v < 4; v++)
            {
                atlas_count_struct c;
                char deg[160];
                if (v == 2)
                {
                    scale_poly(f, F->sec[j].poly);
                    arb_set_si(t, 3);
                    arb_mul(b, F->sec[j].value, t, 256);
                    arb_mul_2exp_si(b, b, -1);
                }
                else
                {
                    fmpz_poly_set(f, F->sec[j].poly);
                    arb_set(b, F->sec[j].value);
                }
                atlas_count_at(&c, deg, sizeof deg, A, p[v], f, b);
                TEST_CHECK(same(&c, &sc->count) && (sc->count.status != ATLAS_OK || !strcmp(deg, sc->degenerate)),
                           "k = %s, section %ld, variant %d: %ld+%ld (%s) vs the fibre's %ld+%ld (%s)", ks, (long) j, v,
                           (long) c.n_axis, (long) c.n_off, c.reason, (long) sc->count.n_axis, (long) sc->count.n_off,
                           sc->count.reason);
            }
            nsec++;
            fmpz_poly_clear(f);
            arb_clear(b);
            arb_clear(t);
        }
        /* an irrational point inside each cell: a root of a^2 - r, r a rational near the witness squared */
        for (slong i = 0; i < F->ncell; i++)
        {
            fmpq_mul(r, F->witness + i, F->witness + i);
            fmpz_poly_t f;
            fmpz_poly_init(f);
            fmpz_t sq;
            fmpz_init(sq);
            /* r not a square: r + 1/(big square-free denominator) until irrational */
            for (slong e = 1; ; e++)
            {
                fmpq_t d;
                fmpq_init(d);
                fmpq_set_si(d, 1, 1000003 * e);
                fmpq_add(d, d, r);
                int sqr = fmpz_is_square(fmpq_numref(d)) && fmpz_is_square(fmpq_denref(d));
                if (!sqr)
                {
                    fmpq_set(r, d);
                    fmpq_clear(d);
                    break;
                }
                fmpq_clear(d);
            }
            fmpz_poly_set_coeff_fmpz(f, 2, fmpq_denref(r));
            fmpz_neg(sq, fmpq_numref(r));
            fmpz_poly_set_coeff_fmpz(f, 0, sq);
            arb_t b;
            arb_init(b);
            arb_set_fmpq(b, r, 256);
            arb_sqrt(b, b, 256);
            const atlas_count_struct *cc = atlas_fibre_cell_count(F, A, i);
            atlas_count_struct c, core;
            char deg[160];
            atlas_count_at(&c, deg, sizeof deg, A, p[0], f, b);
            /* w^2 + eps: still in cell i unless a section lies within about eps / w of w */
            char want[64];
            snprintf(want, sizeof want, "inside the open cell %ld of", (long) i);
            TEST_CHECK(c.status == ATLAS_OK && strstr(c.reason, want) != NULL && same(&c, cc),
                       "k = %s, cell %ld: %ld+%ld (%s), the cell's %ld+%ld", ks, (long) i, (long) c.n_axis, (long) c.n_off,
                       c.reason, (long) cc->n_axis, (long) cc->n_off);
            if (atlas_core_count(&core, F->witness + i, k) == ATLAS_OK)
                TEST_CHECK(same(cc, &core), "k = %s, cell %ld: the cell's count and the core's at its witness", ks, (long) i);
            ncell++;
            arb_clear(b);
            fmpz_clear(sq);
            fmpz_poly_clear(f);
        }
        /* refused: a ball with no root */
        {
            fmpz_poly_t f;
            arb_t b;
            atlas_count_struct c;
            char deg[8];
            fmpz_poly_init(f);
            arb_init(b);
            fmpz_poly_set_coeff_si(f, 2, 1);
            fmpz_poly_set_coeff_si(f, 0, -2);
            arb_set_si(b, 5);
            TEST_CHECK(atlas_count_at(&c, deg, sizeof deg, A, p[0], f, b) == ATLAS_ERROR, "k = %s: no root refused", ks);
            fmpz_poly_clear(f);
            arb_clear(b);
        }
        for (int v = 0; v < 4; v++)
            foilx_params_clear(p[v]);
        atlas_fibre_clear(F);
        flint_free(ks);
        fmpq_clear(k);
        fmpq_clear(r);
    }
    /* k = 1: not this function's (the edge counter) */
    {
        foilx_params_t p;
        foilx_params_init(p);
        fmpq_one(p->q1);
        fmpq_one(p->q2);
        fmpz_poly_t f;
        arb_t b;
        atlas_count_struct c;
        char deg[8];
        fmpz_poly_init(f);
        arb_init(b);
        fmpz_poly_set_coeff_si(f, 2, 1);
        fmpz_poly_set_coeff_si(f, 0, -2);
        arb_set_d(b, 1.41421356);
        mag_set_d(arb_radref(b), 1e-6);
        TEST_CHECK(atlas_count_at(&c, deg, sizeof deg, A, p, f, b) == ATLAS_UNDECIDED, "k = 1 left to the edge counter");
        fmpz_poly_clear(f);
        arb_clear(b);
        foilx_params_clear(p);
    }
    TEST_CHECK(nsec >= 10 && ncell >= 10, "%ld sections, %ld cells compared", (long) nsec, (long) ncell);
    printf("  %ld sections (4 variants each) and %ld cells compared\n", (long) nsec, (long) ncell);
    atlas_clear(A);
    flint_randclear(st);
    return foilx_test_finish("t_atlas_at");
}
