/* The geometric step of poly_equilibria_solve at one working precision
   (poly_eq_attempt): see poly_equilibria_internal.h and notes/poly.md
   (section 3).

   The on-axis roots of L, located and verified (attempt_axis); the spurious
   on-axis roots, excluded (attempt_spurious); the grid of the real roots of
   the resultants with the positive Y roots (attempt_grid_setup); the exact
   on-circle roots matched to cells (attempt_match_circle_roots); each cell
   decided by exclusion or by Krawczyk on enlarged boxes, then located and
   verified (attempt_decide_cell). Also the certified real roots and the
   functions given to Krawczyk, shared with poly_equilibria.c. */
#include <stdio.h>
#include <arb_fmpz_poly.h>
#include "poly_equilibria_internal.h"
#include "poly_krawczyk.h"
#include "poly_realroot.h"

/* ------------------------------------------------------------------ */
/* certified real roots of squarefree integer polynomials               */

void poly_eq_rootlist_init(rootlist *R)
{
    R->n = R->alloc = 0;
    R->x = NULL;
    R->piece = R->index = NULL;
}

void poly_eq_rootlist_clear(rootlist *R)
{
    if (R->x != NULL)
        _arb_vec_clear(R->x, R->alloc);
    flint_free(R->piece);
    flint_free(R->index);
    poly_eq_rootlist_init(R);
}

/* The real roots of the squarefree polynomials f[0..nf-1] (pairwise coprime
   when sorted is set), computed to about prec bits (poly_realroot_isolate:
   exact Descartes isolation, then interval Newton). With sorted: one ascending list, and 0
   is returned unless consecutive balls are disjoint. */
int poly_eq_real_roots(rootlist *R, const fmpz_poly_struct *f, slong nf, int sorted, slong prec)
{
    slong total = 0, k = 0;
    poly_eq_rootlist_clear(R);
    for (slong i = 0; i < nf; i++)
        total += FLINT_MAX(0, fmpz_poly_degree(f + i));
    R->alloc = FLINT_MAX(total, 1);
    R->x = _arb_vec_init(R->alloc);
    R->piece = flint_malloc(R->alloc * sizeof(slong));
    R->index = flint_malloc(R->alloc * sizeof(slong));
    for (slong i = 0; i < nf; i++)
    {
        slong d = fmpz_poly_degree(f + i);
        if (d < 1)
            continue;
        /* isolating balls of the real roots, ascending and disjoint (poly_realroot.h) */
        arb_ptr r = _arb_vec_init(d);
        slong nr = poly_realroot_isolate(r, f + i, prec);
        for (slong j = 0; j < nr; j++)
        {
            arb_swap(R->x + k, r + j);
            R->piece[k] = i;
            R->index[k] = j;
            k++;
        }
        _arb_vec_clear(r, d);
    }
    R->n = k;
    if (!sorted)
        return 1;
    /* insertion sort by midpoint */
    for (slong i = 1; i < R->n; i++)
        for (slong j = i; j > 0 && arf_cmp(arb_midref(R->x + j - 1), arb_midref(R->x + j)) > 0; j--)
        {
            arb_swap(R->x + j - 1, R->x + j);
            slong t = R->piece[j - 1]; R->piece[j - 1] = R->piece[j]; R->piece[j] = t;
            t = R->index[j - 1]; R->index[j - 1] = R->index[j]; R->index[j] = t;
        }
    for (slong i = 1; i < R->n; i++)
        if (arb_overlaps(R->x + i - 1, R->x + i))
            return 0;
    return 1;
}

/* ------------------------------------------------------------------ */
/* the functions for Krawczyk                                           */

/* the cleared system (P, G) in (x, Y) */
static void PG_fn(arb_ptr f, arb_ptr J, const arb_t x, const arb_t Y, void *data, slong prec)
{
    PG_data *d = data;
    poly_bivar_evaluate_arb(f ? f + 0 : NULL, J ? J + 0 : NULL, J ? J + 1 : NULL, d->P, x, Y, prec);
    poly_bivar_evaluate_arb(f ? f + 1 : NULL, J ? J + 2 : NULL, J ? J + 3 : NULL, d->G, x, Y, prec);
}

/* The cleared numerators of grad U in (x, y): F = (P(x, y^2), y G(x, y^2)).
   In the physical domain the denominators do not vanish, so on a box inside
   the domain the zeros of F are exactly the zeros of grad U; a Krawczyk
   proof for F there is one for grad U (and polynomials are much cheaper to
   evaluate than the logarithms). */
void poly_eq_numer_fn(arb_ptr f, arb_ptr J, const arb_t x, const arb_t y, void *data, slong prec)
{
    PG_data *d = data;
    arb_t Y, p, px, pY, g, gx, gY;
    arb_init(Y); arb_init(p); arb_init(px); arb_init(pY); arb_init(g); arb_init(gx); arb_init(gY);
    arb_sqr(Y, y, prec);
    /* P's value only for f; G's value also for J (the y-derivative of y G) */
    poly_bivar_evaluate_arb(f ? p : NULL, J ? px : NULL, J ? pY : NULL, d->P, x, Y, prec);
    poly_bivar_evaluate_arb(g, J ? gx : NULL, J ? gY : NULL, d->G, x, Y, prec);
    if (f != NULL)
    {
        arb_set(f + 0, p);
        arb_mul(f + 1, y, g, prec);
    }
    if (J != NULL)
    {
        arb_set(J + 0, px);
        arb_mul(J + 1, y, pY, prec);
        arb_mul_2exp_si(J + 1, J + 1, 1);
        arb_mul(J + 2, y, gx, prec);
        arb_mul(J + 3, Y, gY, prec);
        arb_mul_2exp_si(J + 3, J + 3, 1);
        arb_add(J + 3, J + 3, g, prec);
    }
    arb_clear(Y); arb_clear(p); arb_clear(px); arb_clear(pY); arb_clear(g); arb_clear(gx); arb_clear(gY);
}

/* ------------------------------------------------------------------ */
/* one attempt at a fixed precision                                     */

/* sets b to the ball m +- r */
static void ball_around(arb_t b, const arb_t m, const mag_t r)
{
    arb_set(b, m);
    mag_add(arb_radref(b), arb_radref(b), r);
}

/* Krawczyk on grad U near (x, y): boxes tried from a little above the given
   radius; on success (bx, by) is the box proven to hold exactly one zero. */
static int verify_gradU(arb_t bx, arb_t by, PG_data *pg, const prep_struct *W, const arb_t x,
                        const arb_t y, slong prec)
{
    arb_t kx, ky;
    mag_t r, s;
    int ok = 0;
    arb_init(kx); arb_init(ky); mag_init(r); mag_init(s);
    /* start from the larger radius, at least 2^(-prec/2) relative to the size of the point */
    mag_max(r, arb_radref(x), arb_radref(y));
    arb_get_mag(s, x);
    mag_max(s, s, arb_radref(y));
    {
        mag_t t;
        mag_init(t);
        arb_get_mag(t, y);
        mag_max(s, s, t);
        mag_one(t);
        mag_max(s, s, t);
        mag_mul_2exp_si(s, s, -prec / 2);
        mag_max(r, r, s);
        mag_clear(t);
    }
    for (int k = 0; k < 6 && !ok; k++)
    {
        arb_get_mid_arb(bx, x);
        arb_get_mid_arb(by, y);
        ball_around(bx, bx, r);
        ball_around(by, by, r);
        mag_add(arb_radref(bx), arb_radref(bx), arb_radref(x));
        mag_add(arb_radref(by), arb_radref(by), arb_radref(y));
        arb_sqr(kx, by, prec);
        if (poly_eq_locate(bx, kx, W->a, W->R, prec) == 1   /* inside the domain: zeros of F = zeros of grad U */
            && poly_krawczyk_step(kx, ky, poly_eq_numer_fn, pg, bx, by, prec) == POLY_KRAWCZYK_UNIQUE)
            ok = 1;
        else
            mag_mul_2exp_si(r, r, 4);
    }
    arb_clear(kx); arb_clear(ky); mag_clear(r); mag_clear(s);
    return ok;
}

/* On the axis: the real roots of each piece of L, located; a physical one is
   an equilibrium, verified by Krawczyk unless exactly degenerate. Returns 1,
   or 0 with reason set. */
static int attempt_axis(lists *Ls, const prep_struct *W, PG_data *pg, slong prec, slong rootprec,
                        char *reason, size_t rlen)
{
    arb_t zero, bx, by;
    int ok = 1;
    arb_init(zero); arb_init(bx); arb_init(by);
    for (slong i = 0; i < W->nlp && ok; i++)
    {
        rootlist rl;
        poly_eq_rootlist_init(&rl);
        poly_eq_real_roots(&rl, W->lp[i].f, 1, 0, rootprec);
        for (slong j = 0; j < rl.n && ok; j++)
        {
            int loc = poly_eq_locate(rl.x + j, zero, W->a, W->R, prec);
            if (loc == 0)
            {
                poly_eq_describe_point(reason, rlen,
                                       "could not decide whether the on-axis root lies outside the contact discs",
                                       rl.x + j, zero);
                ok = 0;
            }
            else if (loc < 0)
                poly_eq_push_ex(Ls, rl.x + j, zero, poly_eq_inside_reason(loc));
            else
            {
                eq_info inf = { 0, i, j };
                int degenerate = W->lp[i].mult > 1 || W->lp[i].yy_zero;
                if (degenerate)
                {
                    inf.kind = (W->lp[i].mult > 1 ? 1 : 0) + (W->lp[i].yy_zero ? 2 : 0);
                    poly_equilibrium_struct *e = poly_eq_push_eq(Ls, &inf);
                    arb_set(e->x, rl.x + j);
                    arb_zero(e->y);
                    e->on_axis = 1;
                }
                else if (verify_gradU(bx, by, pg, W, rl.x + j, zero, prec))
                {
                    poly_equilibrium_struct *e = poly_eq_push_eq(Ls, &inf);
                    arb_set(e->x, bx);
                    arb_set(e->y, by);
                    e->on_axis = 1;
                }
                else
                {
                    poly_eq_describe_point(reason, rlen, "Krawczyk could not verify the on-axis equilibrium",
                                           rl.x + j, zero);
                    ok = 0;
                }
            }
        }
        poly_eq_rootlist_clear(&rl);
    }
    arb_clear(zero); arb_clear(bx); arb_clear(by);
    return ok;
}

/* spurious on-axis roots (a cleared denominator vanishes): all excluded */
static void attempt_spurious(lists *Ls, const prep_struct *W, slong rootprec)
{
    arb_t zero;
    arb_init(zero);
    for (slong i = 0; i < W->nsp; i++)
    {
        rootlist rl;
        poly_eq_rootlist_init(&rl);
        poly_eq_real_roots(&rl, W->sp[i].f, 1, 0, rootprec);
        for (slong j = 0; j < rl.n; j++)
            poly_eq_push_ex(Ls, rl.x + j, zero, W->sp[i].reason);
        poly_eq_rootlist_clear(&rl);
    }
    arb_clear(zero);
}

/* Off the axis, the grid: xr, the real roots of the resultant in x; yr, the
   positive real roots of the one in Y; each sorted and disjoint. Returns 1,
   or 0 with reason set. */
static int attempt_grid_setup(rootlist *xr, rootlist *yr, const prep_struct *W, slong prec,
                              slong rootprec, char *reason, size_t rlen)
{
    if (!poly_eq_real_roots(xr, W->rx, W->nrx, 1, rootprec) || !poly_eq_real_roots(yr, W->ry, W->nry, 1, rootprec))
    {
        snprintf(reason, rlen, "the real roots of the resultants are not separated at %ld bits", prec);
        return 0;
    }
    /* keep the positive Y roots (0 is not a root: removed exactly); the list
       stays sorted and disjoint */
    slong k = 0;
    for (slong j = 0; j < yr->n; j++)
    {
        if (arb_is_positive(yr->x + j))
            arb_swap(yr->x + k++, yr->x + j);
        else if (!arb_is_negative(yr->x + j))
        {
            snprintf(reason, rlen, "the sign of a root Y = y^2 of the x-resultant is not decided at %ld bits", prec);
            return 0;
        }
    }
    yr->n = k;   /* the allocation (yr->alloc) is unchanged */
    return 1;
}

/* Exact on-circle roots: locates each in exactly one cell of the grid
   (xr, yr), marking oncirc[i * yr->n + j] (bit 1: left, bit 2: right).
   Returns 1, or 0 with reason set. */
static int attempt_match_circle_roots(int *oncirc, const rootlist *xr, const rootlist *yr,
                                      const prep_struct *W, slong prec, slong rootprec,
                                      char *reason, size_t rlen)
{
    rootlist cr[2];
    arb_t Y0;
    int ok = 1;
    arb_init(Y0);
    poly_eq_rootlist_init(cr + 0); poly_eq_rootlist_init(cr + 1);
    for (int c = 0; c < 2 && ok; c++)
    {
        poly_eq_real_roots(cr + c, W->hcirc[c], 1, 0, rootprec);
        for (slong k = 0; k < cr[c].n && ok; k++)
        {
            /* Y0 = T_c(x0) */
            {
                fmpz_poly_t Tn;
                fmpz_t den;
                fmpz_poly_init(Tn); fmpz_init(den);
                fmpq_poly_get_numerator(Tn, W->T[c]);
                fmpz_set(den, fmpq_poly_denref(W->T[c]));
                arb_fmpz_poly_evaluate_arb(Y0, Tn, cr[c].x + k, prec);
                arb_div_fmpz(Y0, Y0, den, prec);
                fmpz_poly_clear(Tn); fmpz_clear(den);
            }
            if (arb_is_negative(Y0))
                continue;   /* not a real point of the plane */
            if (!arb_is_positive(Y0))
            {
                snprintf(reason, rlen, "the sign of y^2 at an exact on-circle root is not decided at %ld bits", prec);
                ok = 0;
                break;
            }
            slong hit = -1, nhit = 0;
            for (slong i = 0; i < xr->n; i++)
                if (arb_overlaps(xr->x + i, cr[c].x + k))
                    for (slong j = 0; j < yr->n; j++)
                        if (arb_overlaps(yr->x + j, Y0))
                        {
                            hit = i * yr->n + j;
                            nhit++;
                        }
            if (nhit != 1)
            {
                snprintf(reason, rlen, "an exact on-circle root could not be matched to one cell at %ld bits", prec);
                ok = 0;
                break;
            }
            oncirc[hit] |= 1 << c;
        }
    }
    poly_eq_rootlist_clear(cr + 0); poly_eq_rootlist_clear(cr + 1);
    arb_clear(Y0);
    return ok;
}

/* Krawczyk on the cell (i, j) of the grid (given a positive radius: exact
   roots come as points), then on enlarged boxes; a box that is not inside the
   cell must meet no other cell, so that a solution found in it is the cell's
   candidate. Returns the status of the last step; (bx, by) = K when UNIQUE. */
static int attempt_cell_krawczyk(arb_t bx, arb_t by, PG_data *pg, const rootlist *xr,
                                 const rootlist *yr, slong i, slong j, slong prec, slong rootprec)
{
    arb_srcptr X = xr->x + i, Yc = yr->x + j;
    int st = POLY_KRAWCZYK_UNKNOWN;
    arb_t ex, ey;
    mag_t ux, uy;
    arb_init(ex); arb_init(ey); mag_init(ux); mag_init(uy);
    arb_get_mag(ux, X);
    arb_get_mag(uy, Yc);
    {
        mag_t one;
        mag_init(one);
        mag_one(one);
        arb_get_mag(uy, Yc);
        mag_max(ux, ux, one);
        mag_max(uy, uy, one);
        mag_clear(one);
    }
    mag_mul_2exp_si(ux, ux, -rootprec);
    mag_mul_2exp_si(uy, uy, -rootprec);
    for (int k = 0; k < 5 && st != POLY_KRAWCZYK_UNIQUE; k++)
    {
        arb_set(ex, X);
        arb_set(ey, Yc);
        mag_max(arb_radref(ex), arb_radref(ex), ux);
        mag_max(arb_radref(ey), arb_radref(ey), uy);
        mag_mul_2exp_si(arb_radref(ex), arb_radref(ex), 4 * k);
        mag_mul_2exp_si(arb_radref(ey), arb_radref(ey), 4 * k);
        if (!arb_contains(X, ex) || !arb_contains(Yc, ey))
        {
            /* a solution found in the enlarged box must be a grid
               candidate: Y > 0 there, and no other cell met */
            int alone = arb_is_positive(ey);
            for (slong i2 = 0; i2 < xr->n; i2++)
                alone &= i2 == i || !arb_overlaps(ex, xr->x + i2);
            for (slong j2 = 0; j2 < yr->n; j2++)
                alone &= j2 == j || !arb_overlaps(ey, yr->x + j2);
            if (!alone)
                break;
        }
        st = poly_krawczyk_step(bx, by, PG_fn, pg, ex, ey, prec);
        if (st == POLY_KRAWCZYK_NONE)
            break;   /* no solution in a box containing the cell */
    }
    arb_clear(ex); arb_clear(ey); mag_clear(ux); mag_clear(uy);
    return st;
}

/* A solution (x*, Y*) proven unique in (bx, by): located (tightening the box
   if needed); inside a disc, the pair (x*, +-sqrt(Y*)) is excluded, outside it
   is verified on grad U and pushed with its mirror. t and u are the caller's
   scratch balls. Returns 1, or 0 with reason set. */
static int attempt_cell_solution(lists *Ls, const prep_struct *W, PG_data *pg, arb_t bx, arb_t by,
                                 arb_t t, arb_t u, slong prec, char *reason, size_t rlen)
{
    int ok = 1;
    int loc = poly_eq_locate(bx, by, W->a, W->R, prec);
    for (int k = 0; k < 8 && loc == 0; k++)
    {
        poly_krawczyk_step(t, u, PG_fn, pg, bx, by, prec);
        arb_intersection(bx, bx, t, prec);
        arb_intersection(by, by, u, prec);
        loc = poly_eq_locate(bx, by, W->a, W->R, prec);
    }
    arb_sqrtpos(u, by, prec);
    if (loc == 0)
    {
        poly_eq_describe_point(reason, rlen,
                               "could not decide whether an off-axis solution lies outside the contact discs",
                               bx, u);
        return 0;
    }
    if (loc < 0)
    {
        poly_eq_push_ex(Ls, bx, u, poly_eq_inside_reason(loc));
        arb_neg(t, u);
        poly_eq_push_ex(Ls, bx, t, poly_eq_inside_reason(loc));
        return 1;
    }
    /* a physical pair (x*, +-sqrt(Y*)): verify on grad U */
    arb_t gx, gy;
    arb_init(gx); arb_init(gy);
    if (!verify_gradU(gx, gy, pg, W, bx, u, prec))
    {
        poly_eq_describe_point(reason, rlen, "Krawczyk could not verify an off-axis equilibrium", bx, u);
        ok = 0;
    }
    else
    {
        eq_info inf = { 0, -1, -1 };
        poly_equilibrium_struct *e = poly_eq_push_eq(Ls, &inf);
        arb_set(e->x, gx);
        arb_set(e->y, gy);
        e = poly_eq_push_eq(Ls, &inf);   /* U is even in y: the mirror box */
        arb_set(e->x, gx);
        arb_neg(e->y, gy);
    }
    arb_clear(gx); arb_clear(gy);
    return ok;
}

/* Decides the cell (i, j) of the grid (oncirc: its mark from
   attempt_match_circle_roots): on a circle, by exclusion, or by Krawczyk
   and then located and verified. Returns 1, or 0 with reason set. */
static int attempt_decide_cell(lists *Ls, const prep_struct *W, PG_data *pg, const rootlist *xr,
                               const rootlist *yr, slong i, slong j, int oncirc, slong prec,
                               slong rootprec, char *reason, size_t rlen)
{
    arb_srcptr X = xr->x + i, Yc = yr->x + j;
    arb_t t, u, bx, by;
    int ok = 1, st;
    arb_init(t); arb_init(u); arb_init(bx); arb_init(by);
    arb_sqrtpos(u, Yc, prec);
    if (oncirc)
    {
        const char *why = oncirc == 3 ? "on both contact circles (exact)"
                        : oncirc == 1 ? "on the left contact circle (exact)"
                                      : "on the right contact circle (exact)";
        poly_eq_push_ex(Ls, X, u, why);
        arb_neg(t, u);
        poly_eq_push_ex(Ls, X, t, why);
        goto out;
    }
    /* cheap exclusion */
    poly_bivar_evaluate_arb(t, NULL, NULL, W->P, X, Yc, prec);
    if (!arb_contains_zero(t))
        goto out;
    poly_bivar_evaluate_arb(t, NULL, NULL, W->G, X, Yc, prec);
    if (!arb_contains_zero(t))
        goto out;
    st = attempt_cell_krawczyk(bx, by, pg, xr, yr, i, j, prec, rootprec);
    if (st == POLY_KRAWCZYK_NONE)
        goto out;
    if (st != POLY_KRAWCZYK_UNIQUE)
    {
        poly_eq_describe_point(reason, rlen,
                               "a cell of the resultant grid is undecided (possibly a multiple solution)",
                               X, u);
        ok = 0;
        goto out;
    }
    /* a solution (x*, Y*) in (bx, by): where is it? */
    ok = attempt_cell_solution(Ls, W, pg, bx, by, t, u, prec, reason, rlen);
out:
    arb_clear(t); arb_clear(u); arb_clear(bx); arb_clear(by);
    return ok;
}

/* Returns 1 when every candidate was decided at this precision. */
int poly_eq_attempt(lists *Ls, prep_struct *W, gradU_data *gd, const foilx_params_t p, slong prec,
                    char *reason, size_t rlen)
{
    rootlist xr, yr;
    int ok;
    slong rootprec = FLINT_MAX(32, prec / 2);
    poly_eq_rootlist_init(&xr); poly_eq_rootlist_init(&yr);
    PG_data pg = { W->P, W->G };
    poly_eq_lists_reset(Ls);
    arb_set_fmpq(W->a, p->a, prec);
    arb_set_fmpq(W->R, p->R, prec);
    poly_eq_gradU_data_prec(gd, prec);

    /* ---- on the axis: roots of L, then the spurious roots ---- */
    ok = attempt_axis(Ls, W, &pg, prec, rootprec, reason, rlen);
    if (ok)
        attempt_spurious(Ls, W, rootprec);

    /* ---- off the axis: the grid, its exact on-circle roots, each cell ---- */
    if (ok && !W->offaxis_none)
        ok = attempt_grid_setup(&xr, &yr, W, prec, rootprec, reason, rlen);
    if (ok && !W->offaxis_none)
    {
        slong ncell = xr.n * yr.n;
        int *oncirc = flint_calloc(FLINT_MAX(ncell, 1), sizeof(int));
        ok = attempt_match_circle_roots(oncirc, &xr, &yr, W, prec, rootprec, reason, rlen);
        for (slong i = 0; i < xr.n && ok; i++)
            for (slong j = 0; j < yr.n && ok; j++)
                ok = attempt_decide_cell(Ls, W, &pg, &xr, &yr, i, j, oncirc[i * yr.n + j], prec,
                                         rootprec, reason, rlen);
        flint_free(oncirc);
    }
    poly_eq_rootlist_clear(&xr);
    poly_eq_rootlist_clear(&yr);
    return ok;
}
