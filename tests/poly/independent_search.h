/* An independent certified search for zeros of grad U, for the tests and the
   fuzz harness: it shares nothing with the enumeration of poly/ but the
   model's ball evaluator and the Krawczyk step. */
#ifndef FOILX_TEST_INDEPENDENT_SEARCH_H
#define FOILX_TEST_INDEPENDENT_SEARCH_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "model.h"
#include "poly_equilibria.h"
#include "poly_krawczyk.h"

/* A certified subdivision search of the box [-L, L] x [0, L] (U is even in
   y): a sub-box inside one of the discs of radius 1.1 R is dropped; any
   other is dropped when grad U provably has no zero on it (ball evaluation,
   or the Krawczyk test proves none), or when the Krawczyk test proves it
   holds exactly one zero and it contains a reported box (so that zero is the
   reported one). Returns the number of boxes left at the depth limit (0
   means: no zero in the searched region other than the reported ones). */
typedef struct
{
    model_arb_struct *M;
    const poly_equilibria_struct *r;
    slong nr;              /* how many of r->eq count as reported */
    arb_t R2d;
    slong boxes;
} search_t;

static void foilx_test_search_gradU(arb_ptr f, arb_ptr J, const arb_t x, const arb_t y, void *data, slong prec)
{
    search_t *S = data;
    arb_struct h[3];
    for (int i = 0; i < 3; i++) arb_init(h + i);
    model_arb_eval(NULL, f, J ? h : NULL, S->M, x, y, prec);
    if (J != NULL)
    {
        arb_set(J + 0, h + 0); arb_set(J + 1, h + 1); arb_set(J + 2, h + 1); arb_set(J + 3, h + 2);
    }
    for (int i = 0; i < 3; i++) arb_clear(h + i);
}

static slong foilx_test_search_box(search_t *S, const arb_t bx, const arb_t by, int depth)
{
    slong prec = depth > 8 ? 64 : 192;   /* far-field zeros need more bits near the end */
    arb_t t, u;
    arb_struct g[2];
    slong left = 0;
    S->boxes++;
    arb_init(t); arb_init(u); arb_init(g + 0); arb_init(g + 1);
    for (int s = -1; s <= 1; s += 2)   /* inside an enlarged disc? */
    {
        arb_mul_si(t, S->M->a, s, prec);
        arb_add(t, bx, t, prec);
        arb_sqr(t, t, prec);
        arb_sqr(u, by, prec);
        arb_add(t, t, u, prec);
        if (arb_lt(t, S->R2d))
            goto done;
    }
    if (model_arb_box_in_domain(S->M, bx, by, prec))
    {
        model_arb_eval(NULL, g, NULL, S->M, bx, by, prec);
        if (arb_is_finite(g + 0) && arb_is_finite(g + 1) && (!arb_contains_zero(g + 0) || !arb_contains_zero(g + 1)))
            goto done;
        int st = poly_krawczyk_step(t, u, foilx_test_search_gradU, S, bx, by, prec);
        if (st == POLY_KRAWCZYK_NONE)
            goto done;
        /* B holds a reported zero E: if Krawczyk proves one zero in a box
           B' centred at E containing B, B holds no other zero */
        for (slong i = 0; i < S->nr; i++)
            if (arb_contains(bx, S->r->eq[i].x) && arb_contains(by, S->r->eq[i].y))
            {
                arb_t cx, cy;
                mag_t m;
                arb_init(cx); arb_init(cy); mag_init(m);
                arb_get_mid_arb(cx, S->r->eq[i].x);
                arb_get_mid_arb(cy, S->r->eq[i].y);
                mag_max(m, arb_radref(bx), arb_radref(by));
                mag_mul_2exp_si(m, m, 2);
                mag_add(arb_radref(cx), arb_radref(cx), m);
                mag_add(arb_radref(cy), arb_radref(cy), m);
                st = arb_contains(cx, bx) && arb_contains(cy, by)
                     && poly_krawczyk_step(t, u, foilx_test_search_gradU, S, cx, cy, prec) == POLY_KRAWCZYK_UNIQUE;
                arb_clear(cx); arb_clear(cy); mag_clear(m);
                if (st)
                    goto done;
            }
    }
    if (depth == 0)
    {
        if (getenv("FOILX_DEBUG"))
        {
            printf("left: "); arb_printd(bx, 8); printf(" x "); arb_printd(by, 8); printf("\n");
        }
        left = 1;
        goto done;
    }
    /* bisect the longer side */
    {
        arb_t a1, a2;
        arf_t lo, hi, mid;
        arb_init(a1); arb_init(a2);
        arf_init(lo); arf_init(hi); arf_init(mid);
        int splitx = mag_cmp(arb_radref(bx), arb_radref(by)) >= 0;
        const arb_struct *b = splitx ? bx : by;
        arb_get_lbound_arf(lo, b, prec);
        arb_get_ubound_arf(hi, b, prec);
        arf_set(mid, arb_midref(b));
        arb_set_interval_arf(a1, lo, mid, prec);
        arb_set_interval_arf(a2, mid, hi, prec);
        if (splitx)
            left = foilx_test_search_box(S, a1, by, depth - 1) + foilx_test_search_box(S, a2, by, depth - 1);
        else
            left = foilx_test_search_box(S, bx, a1, depth - 1) + foilx_test_search_box(S, bx, a2, depth - 1);
        arb_clear(a1); arb_clear(a2);
        arf_clear(lo); arf_clear(hi); arf_clear(mid);
    }
done:
    arb_clear(t); arb_clear(u); arb_clear(g + 0); arb_clear(g + 1);
    return left;
}

/* Searches [-L, L] x [0, L] (L covers both discs and every reported zero);
   returns the boxes left undecided (0: no unreported zero there), *Lout = L. */
static slong foilx_test_independent_search(double *Lout, const poly_equilibria_t r, slong nr, const foilx_params_t p)
{
    search_t S;
    model_arb_t MM;
    arb_t bx, by;
    double a = fmpq_get_d(p->a), R = fmpq_get_d(p->R), L = 2 * (a + R);
    for (slong i = 0; i < r->n; i++)   /* the region holds every reported zero */
    {
        L = FLINT_MAX(L, 1.25 * fabs(arf_get_d(arb_midref(r->eq[i].x), ARF_RND_NEAR)));
        L = FLINT_MAX(L, 1.25 * fabs(arf_get_d(arb_midref(r->eq[i].y), ARF_RND_NEAR)));
    }
    model_arb_init(MM, p, 192);
    S.M = MM;
    S.r = r;
    S.nr = nr;
    S.boxes = 0;
    arb_init(S.R2d); arb_init(bx); arb_init(by);
    arb_set_d(S.R2d, 1.1 * R);
    arb_sqr(S.R2d, S.R2d, 64);
    arb_zero(bx);
    mag_set_d(arb_radref(bx), L);
    arb_set_d(by, L / 2);
    mag_set_d(arb_radref(by), L / 2);
    slong left = foilx_test_search_box(&S, bx, by, 44);
    *Lout = L;
    if (getenv("FOILX_DEBUG"))
        printf("search: %ld boxes\n", S.boxes);
    model_arb_clear(MM);
    arb_clear(S.R2d); arb_clear(bx); arb_clear(by);
    return left;
}


#endif
