/* Loading the symbolic system embedded at build time (poly_system_data.h). */
#include <flint/fmpq.h>
#include "poly_system_data.h"

static void load_poly(fmpq_mpoly_t f, const poly_system_data_poly *d, const fmpq_mpoly_ctx_t ctx)
{
    const fmpz_mpoly_ctx_struct *z = ctx->zctx;
    ulong e[6];
    fmpq_mpoly_init(f, ctx);
    fmpz_mpoly_fit_length(f->zpoly, d->len, z);
    for (slong i = 0; i < d->len; i++)
    {
        for (int v = 0; v < 6; v++)
            e[v] = d->exp[6 * i + v];
        fmpz_mpoly_push_term_si_ui(f->zpoly, (slong) d->coeff[i], e, z);
    }
    fmpq_t c;
    fmpq_init(c);
    if (fmpq_set_str(c, d->content, 10) != 0)
        flint_abort();   /* written by the generator: cannot happen */
    fmpq_swap(f->content, c);
    fmpq_clear(c);
}

int poly_system_init_symbolic_embedded(poly_system_t S, slong *ex, slong *ey)
{
    const poly_system_data *d = &poly_system_embedded;
    if (!d->have)
        return 0;
    fmpq_mpoly_ctx_init(S->ctx, 6, ORD_LEX);
    S->symbolic = 1;
    load_poly(S->px, &d->px, S->ctx);
    load_poly(S->py, &d->py, S->ctx);
    load_poly(S->den, &d->den, S->ctx);
    load_poly(S->g, &d->g, S->ctx);
    load_poly(S->line, &d->line, S->ctx);
    load_poly(S->line_den, &d->line_den, S->ctx);
    poly_ratfunc_init(S->ux, S->ctx);
    poly_ratfunc_init(S->uy, S->ctx);
    fmpq_mpoly_clear(S->ux->num, S->ctx); load_poly(S->ux->num, &d->ux_num, S->ctx);
    fmpq_mpoly_clear(S->ux->den, S->ctx); load_poly(S->ux->den, &d->ux_den, S->ctx);
    fmpq_mpoly_clear(S->uy->num, S->ctx); load_poly(S->uy->num, &d->uy_num, S->ctx);
    fmpq_mpoly_clear(S->uy->den, S->ctx); load_poly(S->uy->den, &d->uy_den, S->ctx);
    fmpq_mpoly_factor_init(S->den_factors, S->ctx);
    fmpq_mpoly_factor_fit_length(S->den_factors, d->nfactors, S->ctx);
    if (fmpq_set_str(S->den_factors->constant, d->factor_constant, 10) != 0)
        flint_abort();
    for (slong k = 0; k < d->nfactors; k++)
    {
        fmpq_mpoly_clear(S->den_factors->poly + k, S->ctx);
        load_poly(S->den_factors->poly + k, d->factor + k, S->ctx);
        fmpz_set_si(S->den_factors->exp + k, d->factor_exp[k]);
        ex[k] = d->ex[k];
        ey[k] = d->ey[k];
    }
    S->den_factors->num = d->nfactors;
    return 1;
}
