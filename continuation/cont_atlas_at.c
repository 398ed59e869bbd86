/* The certified count at an algebraic value of a for any rational q1, q2, R
   (notes/bifurcation.md, "At the critical values themselves"): the point is
   reduced to the strip (A* = a* / R, k = q2/q1 or q1/q2: scaling, mirror and
   sign move equilibria but keep their number and types), and A* is located
   exactly in the atlas fibre over the rational k: on a section, that
   section's certified count (the kind's rule and the recomputation, which
   must agree); between two, the certified count of the open cell (constant
   on it). The order of A* and a section is decided on balls, and where the
   balls meet, exactly in Calcium's qqbar. */
#include <string.h>
#include <calcium/qqbar.h>
#include "cont_atlas.h"

int atlas_root_in_ball_qqbar(qqbar_t r, const fmpz_poly_t f, const arb_t b)
{
    slong n = fmpz_poly_degree(f), hit = 0;
    if (n < 1 || !arb_is_finite(b))
        return 0;
    fmpz_poly_factor_t F;
    fmpz_poly_factor_init(F);
    fmpz_poly_factor(F, f);
    int irred = F->num == 1 && F->exp[0] == 1;
    fmpz_poly_factor_clear(F);
    if (!irred)
        return -1;
    int ok = 1;
    qqbar_ptr z = _qqbar_vec_init(n);
    arb_t t;
    arb_init(t);
    qqbar_roots_fmpz_poly(z, f, QQBAR_ROOTS_IRREDUCIBLE);
    for (slong i = 0; i < n && ok; i++)
    {
        if (!qqbar_is_real(z + i))
            continue;
        int in = -1;
        for (slong prec = 128; prec <= 8192 && in < 0; prec *= 2)
        {
            qqbar_get_arb(t, z + i, prec);
            if (arb_contains(b, t))
                in = 1;
            else if (!arb_overlaps(b, t))
                in = 0;
        }
        if (in < 0)
            ok = 0;
        else if (in)
        {
            qqbar_set(r, z + i);
            hit++;
        }
    }
    arb_clear(t);
    _qqbar_vec_clear(z, n);
    return ok && hit == 1;
}

int atlas_count_at(atlas_count_struct *c, char *deg, size_t degn, const atlas_t A, const foilx_params_t p,
                   const fmpz_poly_t apoly, const arb_t aball)
{
    memset(c, 0, sizeof *c);
    if (degn > 0)
        deg[0] = '\0';
    c->status = ATLAS_ERROR;
    fmpq_t k, A1, Rr;
    int mirrored;
    foilx_params_t p1;
    fmpq_init(k); fmpq_init(A1); fmpq_init(Rr);
    foilx_params_init(p1);
    fmpq_set(p1->q1, p->q1);
    fmpq_set(p1->q2, p->q2);
    fmpq_set(p1->R, p->R);
    fmpq_one(p1->a);
    fmpz_poly_t P;
    fmpz_poly_init(P);
    arb_t V;
    arb_init(V);
    qqbar_t as, s;
    qqbar_init(as);
    qqbar_init(s);
    atlas_fibre_t F;
    memset(F, 0, sizeof F);
    int have_F = 0;
    if (!A->ok || !atlas_reduce_params(A1, k, &mirrored, p1) || fmpz_poly_degree(apoly) < 1 || !arb_is_finite(aball))
    {
        snprintf(c->reason, sizeof c->reason, "refused: the atlas, q1, q2, R > 0 and a polynomial with a ball are needed");
        goto done;
    }
    c->status = ATLAS_UNDECIDED;
    if (fmpq_is_zero(k) || fmpq_is_one(k) || fmpq_cmp_si(k, -1) == 0)
    {
        snprintf(c->reason, sizeof c->reason, "k = q2/q1 is 0 or +-1: the fibres there are the one-parameter tables");
        goto done;
    }
    /* A* = a* / R: P(A) = numerator of apoly(R A), V = aball / R */
    fmpq_set(Rr, p->R);
    {
        fmpz_t pw;
        fmpz_init(pw);
        slong d = fmpz_poly_degree(apoly);
        fmpz_poly_fit_length(P, d + 1);
        for (slong i = 0; i <= d; i++)
        {
            /* c_i R^i = c_i r^i / s^i: times s^d */
            fmpz_pow_ui(pw, fmpq_numref(Rr), (ulong) i);
            fmpz_mul(P->coeffs + i, apoly->coeffs + i, pw);
            fmpz_pow_ui(pw, fmpq_denref(Rr), (ulong) (d - i));
            fmpz_mul(P->coeffs + i, P->coeffs + i, pw);
        }
        _fmpz_poly_set_length(P, d + 1);
        _fmpz_poly_normalise(P);
        fmpz_poly_primitive_part(P, P);
        fmpz_clear(pw);
        arb_t rb;
        arb_init(rb);
        arb_set_fmpq(rb, Rr, 256);
        arb_div(V, aball, rb, 256);
        arb_clear(rb);
    }
    if (atlas_root_in_ball_qqbar(as, P, V) != 1 || qqbar_sgn_re(as) <= 0)
    {
        c->status = ATLAS_ERROR;
        snprintf(c->reason, sizeof c->reason, "refused: the polynomial is not irreducible, or its ball does not hold exactly one positive root");
        goto done;
    }
    if (atlas_fibre_init(F, A, k) != ATLAS_OK)
    {
        have_F = 1;
        snprintf(c->reason, sizeof c->reason, "the fibre over k was not isolated: %.150s", F->reason);
        goto done;
    }
    have_F = 1;
    /* the number of sections below A*, or the section it is */
    slong below = 0, on = -1;
    arb_t t;
    arb_init(t);
    for (slong j = 0; j < F->nsec && on < 0; j++)
    {
        const atlas_section_struct *sc = F->sec + j;
        int cmp = 0, decided = 0;
        for (slong prec = 128; prec <= 1024 && !decided; prec *= 2)
        {
            qqbar_get_arb(t, as, prec);
            if (!arb_overlaps(t, sc->value))
            {
                cmp = arb_gt(t, sc->value) ? 1 : -1;
                decided = 1;
            }
        }
        if (!decided)
        {
            if (atlas_root_in_ball_qqbar(s, sc->poly, sc->value) != 1)
            {
                arb_clear(t);
                snprintf(c->reason, sizeof c->reason, "section %ld: its root not identified", (long) j);
                goto done;
            }
            cmp = qqbar_cmp_re(as, s);
        }
        if (cmp == 0)
            on = j;
        else if (cmp > 0)
            below++;
    }
    arb_clear(t);
    if (on >= 0)
    {
        if (F->scount == NULL)
            atlas_fibre_count_sections(F, A);
        const atlas_section_count_struct *sc = F->scount + on;
        *c = sc->count;
        if (degn > 0)
            snprintf(deg, degn, "%s", sc->degenerate);
        if (c->status == ATLAS_OK)
            snprintf(c->reason, sizeof c->reason, "on the section %ld of the atlas fibre over k (%.80s)", (long) on,
                     sc->kind);
    }
    else
    {
        *c = *atlas_fibre_cell_count(F, A, below);
        if (c->status == ATLAS_OK)
            snprintf(c->reason, sizeof c->reason, "inside the open cell %ld of the atlas fibre over k (no event there)",
                     (long) below);
    }
done:
    if (have_F)
        atlas_fibre_clear(F);
    qqbar_clear(as);
    qqbar_clear(s);
    arb_clear(V);
    fmpz_poly_clear(P);
    foilx_params_clear(p1);
    fmpq_clear(k); fmpq_clear(A1); fmpq_clear(Rr);
    return c->status;
}
