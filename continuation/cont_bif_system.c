/* The exact critical-point system in x, Y = y^2 and a, taken from the one
   derivation of the system in the code base: the core's symbolic system
   (poly_system.h, derived from the logarithms of (1.4) in the variables
   x, y, a, q1, q2, R; its numerators are
     (4 pi / rho) dU/dx = px / den,  (4 pi / rho) dU/dy = py / den = y g / den,
   den = D1 D2 (D1 - R^2)(D2 - R^2) N3 generically).

   Here q1, q2, R are specialised to the given exact rationals and a is kept
   symbolic. Specialisation is a ring homomorphism, so the specialised px, py
   equal prod f * dV/dx, prod f * dV/dy as polynomials in x, y, a for these
   parameters (prod f = the specialised den). Their common factor is then
   removed (it must divide a power of prod f, apart from a content in a alone,
   e.g. a^2 for q1 = -q2: checked), the y-numerator is divided by y, both are
   checked to be even in y term by term and rewritten in Y = y^2, and both are
   made monic. */
#include <flint/fmpq_vec.h>
#include <flint/fmpz_mpoly.h>
#include "cont_bif.h"
#include "poly_system.h"

/* res(x, y, a) = f(x, y, a, q1, q2, R) at par = (q1, q2, R), term by term
   (poly_system_specialise substitutes a too, which is kept here). */
static void specialise_keep_a(fmpq_mpoly_t res, const fmpq_mpoly_t f, const poly_system_struct *Ssym,
                              const fmpq *par, const fmpq_mpoly_ctx_t ctx)
{
    slong n = fmpq_mpoly_length(f, Ssym->ctx), deg[3];
    fmpq *pw[3];
    fmpq_t c;
    ulong e[6], ex[3];
    fmpq_init(c);
    for (int v = 0; v < 3; v++)
    {
        deg[v] = FLINT_MAX(0, fmpq_mpoly_degree_si(f, POLY_VAR_Q1 + v, Ssym->ctx));
        pw[v] = _fmpq_vec_init(deg[v] + 1);
        fmpq_one(pw[v] + 0);
        for (slong k = 1; k <= deg[v]; k++)
            fmpq_mul(pw[v] + k, pw[v] + k - 1, par + v);
    }
    fmpq_mpoly_zero(res, ctx);
    for (slong i = 0; i < n; i++)
    {
        fmpq_mpoly_get_term_exp_ui(e, f, i, Ssym->ctx);
        fmpq_mpoly_get_term_coeff_fmpq(c, f, i, Ssym->ctx);
        for (int v = 0; v < 3; v++)
            if (e[POLY_VAR_Q1 + v] > 0)
                fmpq_mul(c, c, pw[v] + e[POLY_VAR_Q1 + v]);
        if (fmpq_is_zero(c))
            continue;
        ex[BIF_VAR_X] = e[POLY_VAR_X];
        ex[BIF_VAR_Y] = e[POLY_VAR_Y];
        ex[BIF_VAR_A] = e[POLY_VAR_A];
        fmpq_mpoly_push_term_fmpq_ui(res, c, ex, ctx);
    }
    fmpq_mpoly_sort_terms(res, ctx);
    fmpq_mpoly_combine_like_terms(res, ctx);
    for (int v = 0; v < 3; v++)
        _fmpq_vec_clear(pw[v], deg[v] + 1);
    fmpq_clear(c);
}

static void derive(bif_system_t S, const foilx_params_t p);

void bif_system_init(bif_system_t S, const foilx_params_t p)
{
    fmpq_mpoly_ctx_struct *ctx = S->ctx;
    fmpq_mpoly_ctx_init(ctx, 3, ORD_LEX);
    fmpq_mpoly_init(S->P, ctx);
    fmpq_mpoly_init(S->G, ctx);
    fmpq_mpoly_init(S->L, ctx);
    fmpq_init(S->q1); fmpq_init(S->q2); fmpq_init(S->R);
    fmpq_set(S->q1, p->q1); fmpq_set(S->q2, p->q2); fmpq_set(S->R, p->R);
    S->ok = 1;
    /* refused input (bif_params_check), among them no sources: U = 0, no
       system to speak of (the gcd below would be 0) */
    if (bif_params_check(NULL, 0, p, NULL) != FOILX_PARAMS_OK || (fmpq_is_zero(p->q1) && fmpq_is_zero(p->q2)))
        S->ok = 0;
    else
        derive(S, p);
}

/* the derivation proper (S initialised, p accepted) */
static void derive(bif_system_t S, const foilx_params_t p)
{
    const poly_system_struct *C = poly_system_symbolic_shared();   /* process-wide, read-only */
    fmpq_mpoly_ctx_struct *ctx = S->ctx;
    fmpq_mpoly_t y, t, u, num, prodf, grad[2];
    fmpq_t c;
    fmpq par[3];
    fmpq_mpoly_init(y, ctx); fmpq_mpoly_init(t, ctx); fmpq_mpoly_init(u, ctx);
    fmpq_mpoly_init(num, ctx); fmpq_mpoly_init(prodf, ctx);
    fmpq_mpoly_init(grad[0], ctx); fmpq_mpoly_init(grad[1], ctx);
    fmpq_init(c);
    /* in this block variable 1 is y itself; it becomes Y = y^2 below */
    fmpq_mpoly_gen(y, BIF_VAR_Y, ctx);
    /* (q1, q2) = s (n1, n2), n1, n2 coprime integers: P and G are made monic
       below, so the system of (n1, n2) is the system of (q1, q2), derived at
       the cost of the small pair (foilx_params_normalise_q) */
    for (int v = 0; v < 3; v++)
        fmpq_init(par + v);
    foilx_params_normalise_q(par + 0, par + 1, c, p);
    fmpz_set(fmpq_numref(par + 2), fmpq_numref(p->R));   /* through fmpz: avoids a GCC 12 -O3 */
    fmpz_set(fmpq_denref(par + 2), fmpq_denref(p->R));   /* false -Wstringop-overread */
    /* prod f * dV/dx and prod f * dV/dy for these q1, q2, R; prod f = den */
    specialise_keep_a(grad[0], C->px, C, par, ctx);
    specialise_keep_a(grad[1], C->py, C, par, ctx);
    specialise_keep_a(prodf, C->den, C, par, ctx);
    /* remove common factors (they divide prod f: checked) */
    fmpq_mpoly_gcd(t, grad[0], grad[1], ctx);
    if (!fmpq_mpoly_is_fmpq(t, ctx))
    {
        fmpq_mpoly_pow_ui(u, prodf, 8, ctx);
        /* the content in a (e.g. a^2 for q1 = -q2) is a nonzero factor for
           a > 0; the rest must divide a power of prod f */
        slong xyv[2] = { BIF_VAR_X, BIF_VAR_Y };
        fmpq_mpoly_t cont, tq;
        fmpq_mpoly_init(cont, ctx);
        fmpq_mpoly_init(tq, ctx);
        fmpq_mpoly_content_vars(cont, t, xyv, 2, ctx);
        fmpq_mpoly_divides(tq, t, cont, ctx);
        if (!fmpq_mpoly_divides(num, u, tq, ctx))
            S->ok = 0;
        fmpq_mpoly_clear(cont, ctx);
        fmpq_mpoly_clear(tq, ctx);
        fmpq_mpoly_divides(num, grad[0], t, ctx); fmpq_mpoly_swap(num, grad[0], ctx);
        fmpq_mpoly_divides(num, grad[1], t, ctx); fmpq_mpoly_swap(num, grad[1], ctx);
    }
    /* dV/dy = y G: divide by y */
    if (!fmpq_mpoly_divides(num, grad[1], y, ctx))
        S->ok = 0;
    fmpq_mpoly_swap(num, grad[1], ctx);
    /* P and G are even in y (checked term by term): deflate y^2 -> Y */
    fmpz shift[3] = { 0, 0, 0 }, stride[3] = { 1, 2, 1 };
    for (int v = 0; v < 2; v++)
    {
        fmpq_mpoly_struct *dst = v == 0 ? S->P : S->G;
        fmpq_mpoly_set(dst, grad[v], ctx);
        fmpz_mpoly_deflate(dst->zpoly, grad[v]->zpoly, shift, stride, ctx->zctx);
        for (slong i = 0; i < fmpq_mpoly_length(grad[v], ctx); i++)
        {
            ulong e[3];
            fmpq_mpoly_get_term_exp_ui(e, grad[v], i, ctx);
            if (e[BIF_VAR_Y] % 2)
                S->ok = 0;   /* not even in y */
        }
        fmpq_mpoly_make_monic(dst, dst, ctx);
    }
    fmpq_zero(c);
    fmpq_mpoly_evaluate_one_fmpq(S->L, S->P, BIF_VAR_Y, c, ctx);

    fmpq_mpoly_clear(y, ctx); fmpq_mpoly_clear(t, ctx); fmpq_mpoly_clear(u, ctx);
    fmpq_mpoly_clear(num, ctx); fmpq_mpoly_clear(prodf, ctx);
    fmpq_mpoly_clear(grad[0], ctx); fmpq_mpoly_clear(grad[1], ctx);
    fmpq_clear(c);
    for (int v = 0; v < 3; v++)
        fmpq_clear(par + v);
}

void bif_system_clear(bif_system_t S)
{
    fmpq_mpoly_clear(S->P, S->ctx);
    fmpq_mpoly_clear(S->G, S->ctx);
    fmpq_mpoly_clear(S->L, S->ctx);
    fmpq_clear(S->q1); fmpq_clear(S->q2); fmpq_clear(S->R);
    fmpq_mpoly_ctx_clear(S->ctx);
}
