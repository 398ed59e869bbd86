/* The exact step of poly_equilibria_solve (poly_eq_prep_init): everything
   computed once, exactly, before any ball. See poly_equilibria_internal.h
   and notes/poly.md (section 3).

   On the axis, the squarefree pieces of the line polynomial L, split by their
   gcd with G(x, 0) (prep_line_pieces), and the spurious on-axis roots (a
   cleared denominator vanishes) split by the geometric factors
   (prep_spurious_pieces). Off the axis, the squarefree factors of the two
   resultants of the cleared system (P, G) (prep_resultants) and the exact
   roots of the cleared system on the contact circles (prep_circle_roots). */
#include <stdio.h>
#include <flint/fmpz_mpoly.h>
#include <flint/fmpz_poly_factor.h>
#include "poly_equilibria_internal.h"

static void fmpz_poly_from_fmpq_poly(fmpz_poly_t r, const fmpq_poly_t f)
{
    fmpq_poly_get_numerator(r, f);
    fmpz_poly_primitive_part(r, r);
}

/* squarefree factors (exponents dropped) of f into a new array */
static slong sqfree_parts(fmpz_poly_struct **out, const fmpz_poly_t f)
{
    fmpz_poly_factor_t fac;
    slong n = 0;
    fmpz_poly_factor_init(fac);
    if (fmpz_poly_degree(f) >= 1)
        fmpz_poly_factor_squarefree(fac, f);
    *out = flint_malloc(FLINT_MAX(fac->num, 1) * sizeof(fmpz_poly_struct));
    for (slong i = 0; i < fac->num; i++)
        if (fmpz_poly_degree(fac->p + i) >= 1)
        {
            fmpz_poly_init((*out) + n);
            fmpz_poly_set((*out) + n, fac->p + i);
            n++;
        }
    fmpz_poly_factor_clear(fac);
    return n;
}

/* (x + s a)^2 - R^2 or x + s a as fmpz_poly (primitive) */
static void geometric_poly(fmpz_poly_t r, const foilx_params_t p, int s, int circle)
{
    fmpq_poly_t t, u;
    fmpq_poly_init(t); fmpq_poly_init(u);
    fmpq_poly_set_coeff_si(t, 1, 1);
    fmpq_poly_set_coeff_fmpq(u, 0, p->a);
    if (s > 0)
        fmpq_poly_add(t, t, u);
    else
        fmpq_poly_sub(t, t, u);
    if (circle)
    {
        fmpq_t R2;
        fmpq_init(R2);
        fmpq_mul(R2, p->R, p->R);
        fmpq_poly_mul(t, t, t);
        fmpq_poly_zero(u);
        fmpq_poly_set_coeff_fmpq(u, 0, R2);
        fmpq_poly_sub(t, t, u);
        fmpq_clear(R2);
    }
    fmpz_poly_from_fmpq_poly(r, t);
    fmpq_poly_clear(t); fmpq_poly_clear(u);
}

void poly_eq_prep_clear(prep_struct *W)
{
    poly_system_clear(W->S);
    poly_bivar_clear(W->P);
    poly_bivar_clear(W->G);
    for (slong i = 0; i < W->nlp; i++) fmpz_poly_clear(W->lp[i].f);
    flint_free(W->lp);
    for (slong i = 0; i < W->nsp; i++) fmpz_poly_clear(W->sp[i].f);
    flint_free(W->sp);
    for (slong i = 0; i < W->nrx; i++) fmpz_poly_clear(W->rx + i);
    flint_free(W->rx);
    for (slong i = 0; i < W->nry; i++) fmpz_poly_clear(W->ry + i);
    flint_free(W->ry);
    for (int c = 0; c < 2; c++)
    {
        fmpz_poly_clear(W->hcirc[c]);
        fmpq_poly_clear(W->T[c]);
    }
    arb_clear(W->a); arb_clear(W->R);
}

/* The system S (exact), the cleared system in (x, Y): P = num(dU/dx),
   G = num(dU/dy)/y, each reduced; every other field of W empty. */
static void prep_system(prep_struct *W, const foilx_params_t p)
{
    fmpq_mpoly_t gy, y;

    /* Every call specialises the symbolic system, which is embedded at build
       time (poly_system_data.h), so the first call of a process costs what
       the others do; only the gradient's fields are made. poly_system_init_params,
       the direct derivation, stays the reference (tests/t_poly_system.c: same
       canonical fields). */
    poly_system_init_params_gradient(W->S, p);
    poly_bivar_init(W->P);
    poly_bivar_init(W->G);
    W->lp = NULL; W->nlp = 0;
    W->sp = NULL; W->nsp = 0;
    W->rx = W->ry = NULL; W->nrx = W->nry = 0;
    for (int c = 0; c < 2; c++)
    {
        fmpz_poly_init(W->hcirc[c]);
        fmpq_poly_init(W->T[c]);
    }
    arb_init(W->a); arb_init(W->R);
    W->offaxis_none = 0;
    W->undecided[0] = '\0';

    const fmpq_mpoly_ctx_struct *ctx = W->S->ctx;
    fmpq_mpoly_init(gy, ctx); fmpq_mpoly_init(y, ctx);
    fmpq_mpoly_gen(y, POLY_VAR_Y, ctx);
    if (!fmpq_mpoly_divides(gy, W->S->uy->num, y, ctx))
        flint_abort();  /* dU/dy is odd in y */
    poly_bivar_set_fmpq_mpoly_even(W->P, W->S->ux->num, ctx);
    poly_bivar_set_fmpq_mpoly_even(W->G, gy, ctx);
    fmpq_mpoly_clear(gy, ctx); fmpq_mpoly_clear(y, ctx);
}

/* On the axis: the squarefree pieces of the line polynomial L, each split by
   its gcd with G(x, 0), into W->lp. Lz (initialised by the caller) is set to
   L made primitive. */
static void prep_line_pieces(prep_struct *W, fmpz_poly_t Lz)
{
    fmpq_poly_t L;
    fmpz_poly_t G0, t, u;
    fmpz_poly_factor_t fac;
    fmpq_poly_init(L);
    fmpz_poly_init(G0); fmpz_poly_init(t); fmpz_poly_init(u);

    poly_system_get_fmpq_poly_x(L, W->S->line, W->S);
    fmpz_poly_from_fmpq_poly(Lz, L);
    if (W->G->len > 0)
        fmpz_poly_set(G0, W->G->c + 0);
    fmpz_poly_factor_init(fac);
    if (fmpz_poly_degree(Lz) >= 1)
        fmpz_poly_factor_squarefree(fac, Lz);
    W->lp = flint_malloc(2 * FLINT_MAX(fac->num, 1) * sizeof(line_piece));
    for (slong i = 0; i < fac->num; i++)
    {
        if (fmpz_poly_degree(fac->p + i) < 1)
            continue;
        /* split off the roots where U_yy = G(x,0)/den = 0 exactly */
        fmpz_poly_gcd(t, fac->p + i, G0);
        if (fmpz_poly_degree(t) >= 1)
        {
            fmpz_poly_init(W->lp[W->nlp].f);
            fmpz_poly_set(W->lp[W->nlp].f, t);
            W->lp[W->nlp].mult = fac->exp[i];
            W->lp[W->nlp].yy_zero = 1;
            W->nlp++;
            fmpz_poly_divides(u, fac->p + i, t);
        }
        else
            fmpz_poly_set(u, fac->p + i);
        if (fmpz_poly_degree(u) >= 1)
        {
            fmpz_poly_init(W->lp[W->nlp].f);
            fmpz_poly_set(W->lp[W->nlp].f, u);
            W->lp[W->nlp].mult = fac->exp[i];
            W->lp[W->nlp].yy_zero = 0;
            W->nlp++;
        }
    }
    fmpz_poly_factor_clear(fac);

    fmpq_poly_clear(L);
    fmpz_poly_clear(G0); fmpz_poly_clear(t); fmpz_poly_clear(u);
}

/* Splits gz (the spurious on-axis roots, nonconstant) by the geometric
   factors it shares (exact gcds), into W->sp: the sources x = -+a, the
   circles (x +- a)^2 = R^2 (both at once when they meet on the axis), and
   the rest (the factor N3). */
static void prep_split_spurious(prep_struct *W, const foilx_params_t p, const fmpz_poly_t gz)
{
    static const char *names[5] = {
        "on both contact circles: the cleared denominator vanishes (exact)",
        "on the left contact circle: the cleared denominator vanishes (exact)",
        "on the right contact circle: the cleared denominator vanishes (exact)",
        "at the left source (-a, 0): the cleared denominator vanishes (exact)",
        "at the right source (a, 0): the cleared denominator vanishes (exact)" };
    fmpz_poly_t geo[5], sq, t, u;
    fmpz_poly_init(sq); fmpz_poly_init(t); fmpz_poly_init(u);
    for (int k = 0; k < 5; k++)
        fmpz_poly_init(geo[k]);
    geometric_poly(geo[1], p, 1, 1);
    geometric_poly(geo[2], p, -1, 1);
    fmpz_poly_gcd(geo[0], geo[1], geo[2]);
    geometric_poly(geo[3], p, 1, 0);
    geometric_poly(geo[4], p, -1, 0);
    /* squarefree part of gz */
    fmpz_poly_derivative(t, gz);
    fmpz_poly_gcd(t, gz, t);
    fmpz_poly_divides(sq, gz, t);
    W->sp = flint_malloc(6 * sizeof(spurious_piece));
    for (int k = 0; k < 6; k++)
    {
        if (k < 5)
        {
            if (fmpz_poly_degree(geo[k]) < 1)
                continue;
            fmpz_poly_gcd(u, sq, geo[k]);
            if (fmpz_poly_degree(u) < 1)
                continue;
            fmpz_poly_divides(sq, sq, u);
        }
        else
        {
            if (fmpz_poly_degree(sq) < 1)
                continue;
            fmpz_poly_set(u, sq);
        }
        fmpz_poly_init(W->sp[W->nsp].f);
        fmpz_poly_set(W->sp[W->nsp].f, u);
        snprintf(W->sp[W->nsp].reason, sizeof W->sp[W->nsp].reason, "%s",
                 k < 5 ? names[k] : "where the factor N3 of the cleared denominator vanishes (exact)");
        W->nsp++;
    }
    for (int k = 0; k < 5; k++)
        fmpz_poly_clear(geo[k]);
    fmpz_poly_clear(sq); fmpz_poly_clear(t); fmpz_poly_clear(u);
}

/* Spurious on-axis roots: px(x,0) = 0 where den_x(x,0) = 0, those of L
   (Lz) removed, split by prep_split_spurious. */
static void prep_spurious_pieces(prep_struct *W, const foilx_params_t p, const fmpz_poly_t Lz)
{
    const fmpq_mpoly_ctx_struct *ctx = W->S->ctx;
    fmpq_poly_t q, nx0, dx0;
    fmpz_poly_t t, gz;
    fmpq_mpoly_t e;
    fmpq_t zero;
    fmpq_poly_init(q); fmpq_poly_init(nx0); fmpq_poly_init(dx0);
    fmpz_poly_init(t); fmpz_poly_init(gz);
    fmpq_init(zero);

    fmpq_mpoly_init(e, ctx);
    fmpq_mpoly_evaluate_one_fmpq(e, W->S->ux->num, POLY_VAR_Y, zero, ctx);
    poly_system_get_fmpq_poly_x(nx0, e, W->S);
    fmpq_mpoly_evaluate_one_fmpq(e, W->S->ux->den, POLY_VAR_Y, zero, ctx);
    poly_system_get_fmpq_poly_x(dx0, e, W->S);
    fmpq_mpoly_clear(e, ctx);
    fmpq_poly_gcd(q, nx0, dx0);
    fmpz_poly_from_fmpq_poly(gz, q);
    /* roots already of L are reported from there: remove them */
    for (;;)
    {
        fmpz_poly_gcd(t, gz, Lz);
        if (fmpz_poly_degree(t) < 1)
            break;
        fmpz_poly_divides(gz, gz, t);
    }
    if (fmpz_poly_degree(gz) >= 1)
        prep_split_spurious(W, p, gz);

    fmpq_poly_clear(q); fmpq_poly_clear(nx0); fmpq_poly_clear(dx0);
    fmpz_poly_clear(t); fmpz_poly_clear(gz);
    fmpq_clear(zero);
}

/* Off the axis: the squarefree factors of Res_Y(P, G) (W->rx, in x) and of
   Res_x(P, G) with the factor Y removed (W->ry, in Y). Returns 1, or 0 with
   W->undecided set when a resultant vanishes identically. */
static int prep_resultants(prep_struct *W, const foilx_params_t p)
{
    fmpz_mpoly_ctx_t z;
    fmpz_mpoly_t Pz, Gz, r;
    fmpz_poly_t rp;
    int ok = 1;
    fmpz_poly_init(rp);
    {
        /* the structure: the resultants embedded with a/R and k symbolic */
        fmpz_poly_t rq;
        fmpz_poly_init(rq);
        if (poly_eq_resultants_embedded(rp, rq, W->P, W->G, p))
        {
            W->nrx = sqfree_parts(&W->rx, rp);
            while (fmpz_poly_length(rq) > 0 && fmpz_is_zero(rq->coeffs + 0))
                fmpz_poly_shift_right(rq, rq, 1);
            W->nry = sqfree_parts(&W->ry, rq);
            fmpz_poly_clear(rq);
            fmpz_poly_clear(rp);
            return 1;
        }
        fmpz_poly_clear(rq);
    }
    fmpz_mpoly_ctx_init(z, 2, ORD_LEX);
    fmpz_mpoly_init(Pz, z); fmpz_mpoly_init(Gz, z); fmpz_mpoly_init(r, z);
    poly_bivar_get_fmpz_mpoly(Pz, W->P, z);
    poly_bivar_get_fmpz_mpoly(Gz, W->G, z);
    /* P and G have a nonconstant common factor iff one of the two
       resultants vanishes identically (a factor of positive degree in Y
       kills Res_Y, one free of Y has positive degree in x and kills Res_x) */
    if (!fmpz_mpoly_resultant(r, Pz, Gz, 1, z) || fmpz_mpoly_is_zero(r, z)
        || !fmpz_mpoly_get_fmpz_poly(rp, r, 0, z))
    {
        snprintf(W->undecided, sizeof W->undecided, "the cleared numerators of dU/dx and dU/dy share a "
                 "factor (Res_Y vanishes identically; the solution set contains a curve): not handled");
        ok = 0;
    }
    else
        W->nrx = sqfree_parts(&W->rx, rp);
    if (ok && (!fmpz_mpoly_resultant(r, Pz, Gz, 0, z) || fmpz_mpoly_is_zero(r, z)
               || !fmpz_mpoly_get_fmpz_poly(rp, r, 1, z)))
    {
        snprintf(W->undecided, sizeof W->undecided, "the cleared numerators of dU/dx and dU/dy share a "
                 "factor (Res_x vanishes identically; the solution set contains a curve): not handled");
        ok = 0;
    }
    else if (ok)
    {
        /* Y = 0 is not off the axis: remove the factor Y exactly */
        while (fmpz_poly_length(rp) > 0 && fmpz_is_zero(rp->coeffs + 0))
            fmpz_poly_shift_right(rp, rp, 1);
        W->nry = sqfree_parts(&W->ry, rp);
    }
    fmpz_mpoly_clear(Pz, z); fmpz_mpoly_clear(Gz, z); fmpz_mpoly_clear(r, z);
    fmpz_mpoly_ctx_clear(z);
    fmpz_poly_clear(rp);
    return ok;
}

/* Exact roots of the cleared system on the contact circles, Y = R^2 - (x +- a)^2:
   W->T[c] and the x of those off the axis, W->hcirc[c] (squarefree). Returns
   1, or 0 with W->undecided set when the system vanishes on a whole circle. */
static int prep_circle_roots(prep_struct *W, const foilx_params_t p)
{
    for (int c = 0; c < 2; c++)
    {
        fmpq_poly_t pc, gc, h, tc;
        fmpq_t R2;
        int ok = 1;
        fmpq_poly_init(pc); fmpq_poly_init(gc); fmpq_poly_init(h); fmpq_poly_init(tc);
        fmpq_init(R2);
        fmpq_mul(R2, p->R, p->R);
        fmpq_poly_set_coeff_fmpq(tc, 0, p->a);    /* x + a (left), x - a (right) */
        if (c == 1)
            fmpq_poly_neg(tc, tc);
        fmpq_poly_set_coeff_si(tc, 1, 1);
        fmpq_poly_mul(tc, tc, tc);
        fmpq_poly_neg(tc, tc);
        fmpq_poly_zero(h);
        fmpq_poly_set_coeff_fmpq(h, 0, R2);
        fmpq_poly_add(W->T[c], tc, h);       /* T_c = R^2 - (x -+ a)^2 */
        poly_bivar_compose_fmpq_poly(pc, W->P, W->T[c]);
        poly_bivar_compose_fmpq_poly(gc, W->G, W->T[c]);
        fmpq_poly_gcd(h, pc, gc);
        if (fmpq_poly_is_zero(h))
        {
            snprintf(W->undecided, sizeof W->undecided,
                     "the cleared system vanishes on a whole contact circle: not handled");
            ok = 0;
        }
        else
        {
            /* drop the on-axis points of the circle (Y = 0), then keep the squarefree part */
            fmpq_poly_t g2;
            fmpq_poly_init(g2);
            for (;;)
            {
                fmpq_poly_gcd(g2, h, W->T[c]);
                if (fmpq_poly_degree(g2) < 1)
                    break;
                fmpq_poly_div(h, h, g2);
            }
            fmpq_poly_derivative(g2, h);
            fmpq_poly_gcd(g2, h, g2);
            if (fmpq_poly_degree(g2) >= 1)
                fmpq_poly_div(h, h, g2);
            fmpz_poly_from_fmpq_poly(W->hcirc[c], h);
            fmpq_poly_clear(g2);
        }
        fmpq_poly_clear(pc); fmpq_poly_clear(gc); fmpq_poly_clear(h); fmpq_poly_clear(tc);
        fmpq_clear(R2);
        if (!ok)
            return 0;
    }
    return 1;
}

/* Everything exact: returns 1, or 0 with W->undecided set. */
int poly_eq_prep_init(prep_struct *W, const foilx_params_t p)
{
    fmpz_poly_t Lz;

    prep_system(W, p);

    /* ---- on the axis ---- */
    fmpz_poly_init(Lz);
    prep_line_pieces(W, Lz);
    prep_spurious_pieces(W, p, Lz);
    fmpz_poly_clear(Lz);

    /* ---- off the axis ---- */
    if (W->G->len == 0 || W->P->len == 0)
    {
        snprintf(W->undecided, sizeof W->undecided,
                 "a cleared numerator is identically zero (dU/dx or dU/dy vanishes identically)");
        return 0;
    }
    if (W->G->len == 1 && fmpz_poly_degree(W->G->c + 0) == 0)
    {
        W->offaxis_none = 1;   /* G is a nonzero constant */
        return 1;
    }
    return prep_resultants(W, p) && prep_circle_roots(W, p);
}
