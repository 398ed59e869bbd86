/* Polynomials in (x, Y) with integer coefficients stored by powers of Y:
   P = sum_j c[j](x) Y^j. The critical-point system is even in y, so with
   Y = y^2 its numerators become such polynomials of low degree in Y; this
   form gives cheap ball evaluation with derivatives and substitution
   Y = T(x). */
#ifndef FOILX_POLY_BIVAR_H
#define FOILX_POLY_BIVAR_H

#include <arb.h>
#include <flint/fmpz_poly.h>
#include <flint/fmpq_poly.h>
#include <flint/fmpz_mpoly.h>
#include <flint/fmpq_mpoly.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    slong len;              /* number of Y powers (0 for the zero polynomial) */
    fmpz_poly_struct *c;    /* c[j]: coefficient of Y^j */
    fmpz_poly_struct *dc;   /* dc[j] = c[j]' */
}
poly_bivar_struct;

typedef poly_bivar_struct poly_bivar_t[1];

void poly_bivar_init(poly_bivar_t B);
void poly_bivar_clear(poly_bivar_t B);
/* From f in a context with variables (x, y, ...), f depending on x, y only
   and even in y. The rational content of f is dropped (a positive scalar
   multiple: same zero set, same signs). Returns 0 if f is not of that form. */
int poly_bivar_set_fmpq_mpoly_even(poly_bivar_t B, const fmpq_mpoly_t f, const fmpq_mpoly_ctx_t ctx);
/* The same as a 2-variable fmpz_mpoly in (x, Y) for resultants. */
void poly_bivar_get_fmpz_mpoly(fmpz_mpoly_t res, const poly_bivar_t B, const fmpz_mpoly_ctx_t zctx);
/* Certified enclosures of P, dP/dx and dP/dY over the box x times Y (any
   output may be NULL). */
void poly_bivar_evaluate_arb(arb_t v, arb_t vx, arb_t vY, const poly_bivar_t B,
                             const arb_t x, const arb_t Y, slong prec);
/* res(x) = P(x, T(x)), exact. */
void poly_bivar_compose_fmpq_poly(fmpq_poly_t res, const poly_bivar_t B, const fmpq_poly_t T);

#ifdef __cplusplus
}
#endif

#endif
