/* Build-time generator, part two: the closed forms of the strip (R = 1,
   q1 = 1, q2 = k) for the fast enumeration poly_equilibria_closed.c, taken
   from the elimination with a and k symbolic (poly_atlas_elim_init: the
   library's own derivation, nothing typed in) and checked here by exact
   identities before they are written (poly_system_data.h, poly_closed_data;
   notes/poly.md, section 8):
   - the atlas system's P, G equal (up to sign) the strip system sP, sG
     that gen_system.c derives from the core's symbolic system;
   - P(x, 0) = Lcont (factors of L free of the carrier) L5, Lcont free of x;
   - Res_Y(P, G) = Scont prod(factors of degree >= 1 in x)^mult, Scont free
     of x, Q among the factors with multiplicity 1;
   - over each factor lin of degree 1 in x: fib = gcd(P, G) at the root of
     lin (made free of its content in (a, k)) has degree mult(lin) in Y;
   - lc_Y(G) is free of x. */
#include <stdio.h>
#include <stdlib.h>
#include "gen_closed.h"
#include "poly_atlas.h"
#include "poly_system_data.h"

static int fail(const char *what)
{
    fprintf(stderr, "gen_closed: %s\n", what);
    return 0;
}

/* dst (context zc) = src (context c), both x, Y, a, k lex */
static void convert(fmpz_mpoly_t dst, const fmpz_mpoly_ctx_t zc, const fmpz_mpoly_t src, const fmpz_mpoly_ctx_t c)
{
    ulong e[4];
    fmpz_t k;
    fmpz_init(k);
    fmpz_mpoly_zero(dst, zc);
    for (slong i = 0; i < fmpz_mpoly_length(src, c); i++)
    {
        fmpz_mpoly_get_term_coeff_fmpz(k, src, i, c);
        fmpz_mpoly_get_term_exp_ui(e, src, i, c);
        fmpz_mpoly_push_term_fmpz_ui(dst, k, e, zc);
    }
    fmpz_mpoly_sort_terms(dst, zc);
    fmpz_mpoly_combine_like_terms(dst, zc);
    fmpz_clear(k);
}

static int equal_up_to_sign(const fmpz_mpoly_t A, const fmpz_mpoly_t B, const fmpz_mpoly_ctx_t ctx)
{
    fmpz_mpoly_t t;
    fmpz_mpoly_init(t, ctx);
    fmpz_mpoly_neg(t, B, ctx);
    int r = fmpz_mpoly_equal(A, B, ctx) || fmpz_mpoly_equal(A, t, ctx);
    fmpz_mpoly_clear(t, ctx);
    return r;
}

/* res = f1^d A(-f0/f1, ...): A at the root of f = f1 x + f0, cleared (d = deg_x A) */
static void at_root(fmpz_mpoly_t res, const fmpz_mpoly_t A, const fmpz_mpoly_t f, const fmpz_mpoly_ctx_t ctx)
{
    slong vx = ATLAS_VAR_X, d = fmpz_mpoly_degree_si(A, ATLAS_VAR_X, ctx);
    ulong one = 1, zero = 0;
    fmpz_mpoly_t f0, f1, c, t, u;
    fmpz_mpoly_init(f0, ctx); fmpz_mpoly_init(f1, ctx); fmpz_mpoly_init(c, ctx);
    fmpz_mpoly_init(t, ctx); fmpz_mpoly_init(u, ctx);
    fmpz_mpoly_get_coeff_vars_ui(f1, f, &vx, &one, 1, ctx);
    fmpz_mpoly_get_coeff_vars_ui(f0, f, &vx, &zero, 1, ctx);
    fmpz_mpoly_neg(f0, f0, ctx);
    fmpz_mpoly_zero(res, ctx);
    for (slong j = 0; j <= d; j++)
    {
        ulong ej = (ulong) j;
        fmpz_mpoly_get_coeff_vars_ui(c, A, &vx, &ej, 1, ctx);
        fmpz_mpoly_pow_ui(t, f0, (ulong) j, ctx);
        fmpz_mpoly_pow_ui(u, f1, (ulong) (d - j), ctx);
        fmpz_mpoly_mul(t, t, u, ctx);
        fmpz_mpoly_mul(t, t, c, ctx);
        fmpz_mpoly_add(res, res, t, ctx);
    }
    fmpz_mpoly_clear(f0, ctx); fmpz_mpoly_clear(f1, ctx); fmpz_mpoly_clear(c, ctx);
    fmpz_mpoly_clear(t, ctx); fmpz_mpoly_clear(u, ctx);
}

static void put(FILE *out, const char *name, const fmpz_mpoly_t f, const fmpz_mpoly_ctx_t ac, const fmpz_mpoly_ctx_t zc)
{
    fmpz_mpoly_t g;
    fmpz_mpoly_init(g, zc);
    convert(g, zc, f, ac);
    write_strip(out, name, g, zc);
    fmpz_mpoly_clear(g, zc);
}

int gen_closed_write(FILE *out, const fmpz_mpoly_t sP, const fmpz_mpoly_t sG, const fmpz_mpoly_ctx_t zc)
{
    poly_atlas_system_t S;
    poly_atlas_elim_t E;
    int ok = 1;
    poly_atlas_system_init(S);
    poly_atlas_elim_init(E, S);
    const fmpz_mpoly_ctx_struct *ac = S->ctx;
    fmpz_mpoly_t t, u, prod, Lc, Sc, RY, lcG, fib[POLY_CLOSED_MAX_LIN];
    slong nlin = 0, mult[POLY_CLOSED_MAX_LIN], lin[POLY_CLOSED_MAX_LIN];
    fmpz_mpoly_init(t, ac); fmpz_mpoly_init(u, ac); fmpz_mpoly_init(prod, ac);
    fmpz_mpoly_init(Lc, ac); fmpz_mpoly_init(Sc, ac); fmpz_mpoly_init(RY, ac); fmpz_mpoly_init(lcG, ac);
    for (int i = 0; i < POLY_CLOSED_MAX_LIN; i++)
        fmpz_mpoly_init(fib[i], ac);
    if (!S->ok || !E->ok)
    {
        ok = fail("the elimination with a and k symbolic was not proven");
        goto done;
    }
    /* the same cleared system as the strip's */
    {
        fmpz_mpoly_t zP, zG;
        fmpz_mpoly_init(zP, zc); fmpz_mpoly_init(zG, zc);
        convert(zP, zc, S->P, ac);
        convert(zG, zc, S->G, ac);
        ok = equal_up_to_sign(zP, sP, zc) && equal_up_to_sign(zG, sG, zc);
        fmpz_mpoly_clear(zP, zc); fmpz_mpoly_clear(zG, zc);
        if (!ok)
        {
            fail("the atlas system is not the strip system");
            goto done;
        }
    }
    /* L = Lcont (x + a)(x - a)(x^2 - a^2 - 1) L5 */
    fmpz_mpoly_one(prod, ac);
    for (slong i = 0; i < E->nL; i++)
    {
        fmpz_mpoly_pow_ui(t, E->fL[i].f, (ulong) E->fL[i].mult, ac);
        fmpz_mpoly_mul(prod, prod, t, ac);
    }
    if (!fmpz_mpoly_divides(Lc, S->L, prod, ac) || fmpz_mpoly_degree_si(Lc, ATLAS_VAR_X, ac) > 0
        || fmpz_mpoly_degree_si(Lc, ATLAS_VAR_Y, ac) > 0)
    {
        ok = fail("L is not its content times its factors");
        goto done;
    }
    /* Res_Y(P, G) = Scont prod(f^mult) with Q among the factors, multiplicity 1 */
    if (!fmpz_mpoly_resultant(RY, S->P, S->G, ATLAS_VAR_Y, ac))
    {
        ok = fail("Res_Y(P, G) failed");
        goto done;
    }
    fmpz_mpoly_one(prod, ac);
    int haveQ = 0;
    for (slong i = 0; i < E->nS; i++)
    {
        slong dx = fmpz_mpoly_degree_si(E->fS[i].f, ATLAS_VAR_X, ac);
        if (dx < 1)
            continue;
        if (fmpz_mpoly_degree_si(E->fS[i].f, ATLAS_VAR_Y, ac) > 0)
        {
            ok = fail("a factor of Res_Y depends on Y");
            goto done;
        }
        fmpz_mpoly_pow_ui(t, E->fS[i].f, (ulong) E->fS[i].mult, ac);
        fmpz_mpoly_mul(prod, prod, t, ac);
        if (fmpz_mpoly_equal(E->fS[i].f, E->Q, ac))
            haveQ = E->fS[i].mult == 1;
        else if (dx == 1)
        {
            if (nlin == POLY_CLOSED_MAX_LIN)
            {
                ok = fail("too many linear factors");
                goto done;
            }
            lin[nlin] = i;
            mult[nlin] = E->fS[i].mult;
            nlin++;
        }
        else
        {
            ok = fail("a factor of Res_Y of degree >= 2 in x other than Q");
            goto done;
        }
    }
    if (!haveQ || !fmpz_mpoly_divides(Sc, RY, prod, ac) || fmpz_mpoly_degree_si(Sc, ATLAS_VAR_X, ac) > 0)
    {
        ok = fail("Res_Y(P, G) is not its content times its factors, Q simple");
        goto done;
    }
    /* the fibres over the linear factors */
    for (slong i = 0; i < nlin; i++)
    {
        const fmpz_mpoly_struct *f = E->fS[lin[i]].f;
        slong vy = ATLAS_VAR_Y;
        at_root(t, S->P, f, ac);
        at_root(u, S->G, f, ac);
        if (fmpz_mpoly_is_zero(t, ac) || fmpz_mpoly_is_zero(u, ac) || !fmpz_mpoly_gcd(fib[i], t, u, ac)
            || !fmpz_mpoly_content_vars(prod, fib[i], &vy, 1, ac) || !fmpz_mpoly_divides(fib[i], fib[i], prod, ac)
            || fmpz_mpoly_degree_si(fib[i], ATLAS_VAR_Y, ac) != mult[i])
        {
            ok = fail("a fibre over a linear factor of Res_Y does not have the generic number of points");
            goto done;
        }
    }
    /* lc_Y(G) is free of x */
    {
        slong vy = ATLAS_VAR_Y;
        ulong ey = (ulong) fmpz_mpoly_degree_si(S->G, ATLAS_VAR_Y, ac);
        fmpz_mpoly_get_coeff_vars_ui(lcG, S->G, &vy, &ey, 1, ac);
        if (fmpz_mpoly_degree_si(lcG, ATLAS_VAR_X, ac) > 0)
        {
            ok = fail("lc_Y(G) depends on x");
            goto done;
        }
    }
    put(out, "cL5", E->L5, ac, zc);
    put(out, "cLc", Lc, ac, zc);
    put(out, "cQ", E->Q, ac, zc);
    put(out, "cSc", Sc, ac, zc);
    put(out, "cU0", E->U0, ac, zc);
    put(out, "cV0", E->V0, ac, zc);
    put(out, "cW", E->W, ac, zc);
    put(out, "clcG", lcG, ac, zc);
    for (slong i = 0; i < nlin; i++)
    {
        char name[32];
        snprintf(name, sizeof name, "clin%ld", i);
        put(out, name, E->fS[lin[i]].f, ac, zc);
        snprintf(name, sizeof name, "cfib%ld", i);
        put(out, name, fib[i], ac, zc);
    }
    fprintf(out, "\nconst poly_closed_data poly_closed_embedded = {\n    1, cL5_DATA, cLc_DATA, cQ_DATA, cSc_DATA,"
                 " cU0_DATA, cV0_DATA, cW_DATA, clcG_DATA,\n    %ld,\n    {", nlin);
    for (slong i = 0; i < nlin; i++)
        fprintf(out, " clin%ld_DATA,", i);
    fprintf(out, " },\n    {");
    for (slong i = 0; i < nlin; i++)
        fprintf(out, " cfib%ld_DATA,", i);
    fprintf(out, " },\n    {");
    for (slong i = 0; i < nlin; i++)
        fprintf(out, " %ld,", mult[i]);
    fprintf(out, " }\n};\n");
done:
    fmpz_mpoly_clear(t, ac); fmpz_mpoly_clear(u, ac); fmpz_mpoly_clear(prod, ac);
    fmpz_mpoly_clear(Lc, ac); fmpz_mpoly_clear(Sc, ac); fmpz_mpoly_clear(RY, ac); fmpz_mpoly_clear(lcG, ac);
    for (int i = 0; i < POLY_CLOSED_MAX_LIN; i++)
        fmpz_mpoly_clear(fib[i], ac);
    poly_atlas_elim_clear(E, S);
    poly_atlas_system_clear(S);
    return ok;
}
