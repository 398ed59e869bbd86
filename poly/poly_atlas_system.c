/* The system of the equilibria with a and k = q2/q1 symbolic (R = 1, q1 = 1),
   specialised from the core's symbolic system (poly_system.h). */
#include <flint/fmpq_mpoly_factor.h>
#include "poly_atlas.h"
#include "poly_system.h"

static const char *names[4] = { "x", "Y", "a", "k" };

const char **poly_atlas_var_names(void)
{
    return names;
}

/* f(x, y, a, q1, q2, R) -> f(x, y, a, 1, k, 1) in the context (x, y, a, k) */
static void specialise(fmpq_mpoly_t res, const fmpq_mpoly_t f, const poly_system_struct *C, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_t c;
    ulong e[6], ex[4];
    fmpq_init(c);
    fmpq_mpoly_zero(res, ctx);
    for (slong i = 0; i < fmpq_mpoly_length(f, C->ctx); i++)
    {
        fmpq_mpoly_get_term_exp_ui(e, f, i, C->ctx);
        fmpq_mpoly_get_term_coeff_fmpq(c, f, i, C->ctx);
        ex[0] = e[POLY_VAR_X];
        ex[1] = e[POLY_VAR_Y];
        ex[2] = e[POLY_VAR_A];
        ex[3] = e[POLY_VAR_Q2];
        fmpq_mpoly_push_term_fmpq_ui(res, c, ex, ctx);
    }
    fmpq_mpoly_sort_terms(res, ctx);
    fmpq_mpoly_combine_like_terms(res, ctx);
    fmpq_clear(c);
}

static void to_fmpz(fmpz_mpoly_t dst, const fmpq_mpoly_t src, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t t;
    fmpq_mpoly_init(t, ctx);
    fmpq_mpoly_make_monic(t, src, ctx);
    fmpz_mpoly_set(dst, t->zpoly, ctx->zctx);   /* primitive, positive leading coefficient */
    fmpq_mpoly_clear(t, ctx);
}

void poly_atlas_system_init(poly_atlas_system_t S)
{
    const poly_system_struct *C = poly_system_symbolic_shared();
    fmpq_mpoly_ctx_t ctx;
    fmpq_mpoly_ctx_init(ctx, 4, ORD_LEX);
    fmpz_mpoly_ctx_init(S->ctx, 4, ORD_LEX);
    fmpz_mpoly_init(S->P, S->ctx);
    fmpz_mpoly_init(S->G, S->ctx);
    fmpz_mpoly_init(S->L, S->ctx);
    fmpz_mpoly_init(S->prodf, S->ctx);
    S->ok = 1;
    fmpq_mpoly_t gx, gy, den, t, u, y, num, cont, tq;
    fmpq_mpoly_init(gx, ctx); fmpq_mpoly_init(gy, ctx); fmpq_mpoly_init(den, ctx);
    fmpq_mpoly_init(t, ctx); fmpq_mpoly_init(u, ctx); fmpq_mpoly_init(y, ctx); fmpq_mpoly_init(num, ctx);
    fmpq_mpoly_init(cont, ctx); fmpq_mpoly_init(tq, ctx);
    specialise(gx, C->px, C, ctx);
    specialise(gy, C->py, C, ctx);
    specialise(den, C->den, C, ctx);
    /* common factor: apart from its content in (a, k) it divides a power of den */
    fmpq_mpoly_gcd(t, gx, gy, ctx);
    if (!fmpq_mpoly_is_fmpq(t, ctx))
    {
        slong xyv[2] = { ATLAS_VAR_X, ATLAS_VAR_Y };
        fmpq_mpoly_content_vars(cont, t, xyv, 2, ctx);
        fmpq_mpoly_divides(tq, t, cont, ctx);
        fmpq_mpoly_pow_ui(u, den, 8, ctx);
        if (!fmpq_mpoly_divides(num, u, tq, ctx))
            S->ok = 0;
        fmpq_mpoly_divides(num, gx, t, ctx); fmpq_mpoly_swap(num, gx, ctx);
        fmpq_mpoly_divides(num, gy, t, ctx); fmpq_mpoly_swap(num, gy, ctx);
    }
    fmpq_mpoly_gen(y, ATLAS_VAR_Y, ctx);
    if (!fmpq_mpoly_divides(num, gy, y, ctx))
        S->ok = 0;
    fmpq_mpoly_swap(num, gy, ctx);
    /* even in y (checked term by term): y^2 -> Y */
    fmpz shift[4] = { 0, 0, 0, 0 }, stride[4] = { 1, 2, 1, 1 };
    fmpq_mpoly_struct *src[3] = { gx, gy, den };
    fmpz_mpoly_struct *dst[3] = { S->P, S->G, S->prodf };
    for (int v = 0; v < 3; v++)
    {
        for (slong i = 0; i < fmpq_mpoly_length(src[v], ctx); i++)
        {
            ulong e[4];
            fmpq_mpoly_get_term_exp_ui(e, src[v], i, ctx);
            if (e[ATLAS_VAR_Y] % 2)
                S->ok = 0;
        }
        to_fmpz(dst[v], src[v], ctx);
        fmpz_mpoly_deflate(dst[v], dst[v], shift, stride, S->ctx);
    }
    fmpz_mpoly_evaluate_one_fmpz(S->L, S->P, ATLAS_VAR_Y, shift, S->ctx);
    fmpq_mpoly_clear(gx, ctx); fmpq_mpoly_clear(gy, ctx); fmpq_mpoly_clear(den, ctx);
    fmpq_mpoly_clear(t, ctx); fmpq_mpoly_clear(u, ctx); fmpq_mpoly_clear(y, ctx); fmpq_mpoly_clear(num, ctx);
    fmpq_mpoly_clear(cont, ctx); fmpq_mpoly_clear(tq, ctx);
    fmpq_mpoly_ctx_clear(ctx);
}

void poly_atlas_system_clear(poly_atlas_system_t S)
{
    fmpz_mpoly_clear(S->P, S->ctx);
    fmpz_mpoly_clear(S->G, S->ctx);
    fmpz_mpoly_clear(S->L, S->ctx);
    fmpz_mpoly_clear(S->prodf, S->ctx);
    fmpz_mpoly_ctx_clear(S->ctx);
}
