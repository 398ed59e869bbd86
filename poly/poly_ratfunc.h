/* Exact rational functions num/den over Q in several variables (FLINT
   fmpq_mpoly), kept canonical: gcd(num, den) = 1 and den monic (leading
   coefficient 1 in the context's ordering). Written here because FLINT 2.9
   has no multivariate rational-function type; it is the small tool needed to
   derive the critical-point system from the logarithms of (1.4). */
#ifndef FOILX_POLY_RATFUNC_H
#define FOILX_POLY_RATFUNC_H

#include <flint/fmpq_mpoly.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    fmpq_mpoly_struct num[1];
    fmpq_mpoly_struct den[1];
}
poly_ratfunc_struct;

typedef poly_ratfunc_struct poly_ratfunc_t[1];

void poly_ratfunc_init(poly_ratfunc_t f, const fmpq_mpoly_ctx_t ctx);   /* f = 0 */
void poly_ratfunc_clear(poly_ratfunc_t f, const fmpq_mpoly_ctx_t ctx);
void poly_ratfunc_set(poly_ratfunc_t f, const poly_ratfunc_t g, const fmpq_mpoly_ctx_t ctx);
void poly_ratfunc_set_mpoly(poly_ratfunc_t f, const fmpq_mpoly_t p, const fmpq_mpoly_ctx_t ctx);
/* Makes gcd(num, den) = 1 and den monic. Every operation below calls it. */
void poly_ratfunc_canonicalise(poly_ratfunc_t f, const fmpq_mpoly_ctx_t ctx);
/* Outputs may alias inputs. */
void poly_ratfunc_add(poly_ratfunc_t r, const poly_ratfunc_t f, const poly_ratfunc_t g,
                      const fmpq_mpoly_ctx_t ctx);
void poly_ratfunc_sub(poly_ratfunc_t r, const poly_ratfunc_t f, const poly_ratfunc_t g,
                      const fmpq_mpoly_ctx_t ctx);
void poly_ratfunc_mul(poly_ratfunc_t r, const poly_ratfunc_t f, const poly_ratfunc_t g,
                      const fmpq_mpoly_ctx_t ctx);
/* Returns 0 (r unchanged) if g is zero. */
int poly_ratfunc_div(poly_ratfunc_t r, const poly_ratfunc_t f, const poly_ratfunc_t g,
                     const fmpq_mpoly_ctx_t ctx);
void poly_ratfunc_scalar_mul_mpoly(poly_ratfunc_t r, const poly_ratfunc_t f, const fmpq_mpoly_t c,
                                   const fmpq_mpoly_ctx_t ctx);
/* r = d f / d(variable var), by the quotient rule. */
void poly_ratfunc_derivative(poly_ratfunc_t r, const poly_ratfunc_t f, slong var,
                             const fmpq_mpoly_ctx_t ctx);
/* r = (d f / d var) / f, the derivative of ln f. Returns 0 if f is zero. */
int poly_ratfunc_log_derivative(poly_ratfunc_t r, const poly_ratfunc_t f, slong var,
                                const fmpq_mpoly_ctx_t ctx);
int poly_ratfunc_equal(const poly_ratfunc_t f, const poly_ratfunc_t g, const fmpq_mpoly_ctx_t ctx);

#ifdef __cplusplus
}
#endif

#endif
