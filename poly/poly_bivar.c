/* Polynomials in (x, Y = y^2): see poly_bivar.h. */
#include <arb_fmpz_poly.h>
#include "poly_bivar.h"

void poly_bivar_init(poly_bivar_t B)
{
    B->len = 0;
    B->c = NULL;
    B->dc = NULL;
}

void poly_bivar_clear(poly_bivar_t B)
{
    for (slong j = 0; j < B->len; j++)
    {
        fmpz_poly_clear(B->c + j);
        fmpz_poly_clear(B->dc + j);
    }
    flint_free(B->c);
    flint_free(B->dc);
    B->len = 0;
    B->c = B->dc = NULL;
}

int poly_bivar_set_fmpq_mpoly_even(poly_bivar_t B, const fmpq_mpoly_t f, const fmpq_mpoly_ctx_t ctx)
{
    slong n = fmpz_mpoly_length(f->zpoly, ctx->zctx), nv = fmpq_mpoly_ctx_nvars(ctx);
    slong dy = fmpq_mpoly_degree_si(f, 1, ctx);
    ulong *e = flint_malloc(nv * sizeof(ulong));
    int ok = 1;
    poly_bivar_clear(B);
    B->len = dy < 0 ? 0 : dy / 2 + 1;
    B->c = flint_malloc((B->len + 1) * sizeof(fmpz_poly_struct));
    B->dc = flint_malloc((B->len + 1) * sizeof(fmpz_poly_struct));
    for (slong j = 0; j < B->len; j++)
    {
        fmpz_poly_init(B->c + j);
        fmpz_poly_init(B->dc + j);
    }
    for (slong i = 0; i < n; i++)
    {
        fmpz_mpoly_get_term_exp_ui(e, f->zpoly, i, ctx->zctx);
        for (slong v = 2; v < nv; v++)
            ok &= e[v] == 0;
        ok &= e[1] % 2 == 0;
        if (ok)
            fmpz_poly_set_coeff_fmpz(B->c + e[1] / 2, e[0], f->zpoly->coeffs + i);
    }
    /* the content's sign: keep the true sign so that signs are meaningful */
    if (fmpq_sgn(f->content) < 0)
        for (slong j = 0; j < B->len; j++)
            fmpz_poly_neg(B->c + j, B->c + j);
    for (slong j = 0; j < B->len; j++)
        fmpz_poly_derivative(B->dc + j, B->c + j);
    flint_free(e);
    return ok;
}

void poly_bivar_get_fmpz_mpoly(fmpz_mpoly_t res, const poly_bivar_t B, const fmpz_mpoly_ctx_t zctx)
{
    ulong e[2];
    fmpz_mpoly_zero(res, zctx);
    for (slong j = 0; j < B->len; j++)
        for (slong k = 0; k <= fmpz_poly_degree(B->c + j); k++)
            if (!fmpz_is_zero(B->c[j].coeffs + k))
            {
                e[0] = k;
                e[1] = j;
                fmpz_mpoly_push_term_fmpz_ui(res, B->c[j].coeffs + k, e, zctx);
            }
    fmpz_mpoly_sort_terms(res, zctx);
    fmpz_mpoly_combine_like_terms(res, zctx);
}

void poly_bivar_evaluate_arb(arb_t v, arb_t vx, arb_t vY, const poly_bivar_t B,
                             const arb_t x, const arb_t Y, slong prec)
{
    /* Horner in Y over the values c[j](x) (and dc[j](x)). Each c[j](x) is
       evaluated once and shared by v and vY: the same operations in the same
       order as evaluating it separately for each, so the balls are the same. */
    arb_t s, sY;
    arb_struct cv[8];
    arb_ptr c = B->len <= 8 ? cv : _arb_vec_init(B->len);
    if (B->len <= 8)
        for (slong j = 0; j < B->len; j++)
            arb_init(c + j);
    arb_init(s); arb_init(sY);
    if (v != NULL || vY != NULL)
        for (slong j = 0; j < B->len; j++)
            if (v != NULL || j >= 1)
                arb_fmpz_poly_evaluate_arb(c + j, B->c + j, x, prec);
    if (v != NULL)
    {
        arb_zero(s);
        for (slong j = B->len - 1; j >= 0; j--)
        {
            arb_mul(s, s, Y, prec);
            arb_add(s, s, c + j, prec);
        }
        arb_swap(v, s);
    }
    if (vY != NULL)
    {
        arb_zero(sY);
        for (slong j = B->len - 1; j >= 1; j--)
        {
            arb_mul_si(c + j, c + j, j, prec);
            arb_mul(sY, sY, Y, prec);
            arb_add(sY, sY, c + j, prec);
        }
    }
    if (vx != NULL)
    {
        arb_zero(s);
        for (slong j = B->len - 1; j >= 0; j--)
        {
            arb_fmpz_poly_evaluate_arb(c + 0, B->dc + j, x, prec);
            arb_mul(s, s, Y, prec);
            arb_add(s, s, c + 0, prec);
        }
        arb_swap(vx, s);
    }
    if (vY != NULL)
        arb_swap(vY, sY);
    arb_clear(s); arb_clear(sY);
    if (B->len <= 8)
        for (slong j = 0; j < B->len; j++)
            arb_clear(c + j);
    else
        _arb_vec_clear(c, B->len);
}

void poly_bivar_compose_fmpq_poly(fmpq_poly_t res, const poly_bivar_t B, const fmpq_poly_t T)
{
    fmpq_poly_t s, t;
    fmpq_poly_init(s); fmpq_poly_init(t);
    for (slong j = B->len - 1; j >= 0; j--)
    {
        fmpq_poly_mul(s, s, T);
        fmpq_poly_set_fmpz_poly(t, B->c + j);
        fmpq_poly_add(s, s, t);
    }
    fmpq_poly_swap(res, s);
    fmpq_poly_clear(s); fmpq_poly_clear(t);
}
