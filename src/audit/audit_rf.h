/* Exact complex rational functions for the audit: num/den in FLINT
   fmpq_mpoly over a fixed list of real symbols plus the imaginary unit I,
   kept reduced modulo I^2 + 1, with a real, monic denominator and
   gcd(num, den) = 1. The form is canonical, so f = g exactly when f - g has
   the zero numerator (cross-multiplication followed by cancellation).

   Every symbol is a real indeterminate; pi is one as well, which is sound
   because pi is transcendental: a polynomial identity that holds at pi for
   all values of the other symbols holds identically in pi. */
#ifndef FOILX_AUDIT_RF_H
#define FOILX_AUDIT_RF_H

#include <stdio.h>
#include <flint/fmpq_mpoly.h>
#include "audit_expr.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The symbols, in this order (I last). */
#define AUDIT_NVARS 28
extern const char *audit_rf_var_names[AUDIT_NVARS];
enum { AUDIT_VAR_I = AUDIT_NVARS - 1 };

/* The shared context (created on first use, freed by audit_rf_ctx_clear;
   one per process, so the audit is single-threaded). */
const fmpq_mpoly_ctx_struct *audit_rf_ctx(void);
void audit_rf_ctx_clear(void);
/* Index of a symbol, or -1. */
int audit_rf_var(const char *name);

typedef struct
{
    fmpq_mpoly_t num, den;
}
audit_rf_struct;

typedef audit_rf_struct audit_rf_t[1];

void audit_rf_init(audit_rf_t f);
void audit_rf_clear(audit_rf_t f);
void audit_rf_set(audit_rf_t f, const audit_rf_t g);
void audit_rf_set_si(audit_rf_t f, long c);
void audit_rf_set_var(audit_rf_t f, int var);
int audit_rf_is_zero(const audit_rf_t f);
/* 1 if f has no imaginary part. */
int audit_rf_is_real(const audit_rf_t f);

void audit_rf_add(audit_rf_t r, const audit_rf_t f, const audit_rf_t g);
void audit_rf_sub(audit_rf_t r, const audit_rf_t f, const audit_rf_t g);
void audit_rf_mul(audit_rf_t r, const audit_rf_t f, const audit_rf_t g);
/* Returns 0 (r unchanged) when g is the zero function. */
int audit_rf_div(audit_rf_t r, const audit_rf_t f, const audit_rf_t g);
int audit_rf_pow_si(audit_rf_t r, const audit_rf_t f, long n);
void audit_rf_neg(audit_rf_t r, const audit_rf_t f);
void audit_rf_conj(audit_rf_t r, const audit_rf_t f);
/* Real and imaginary parts. */
void audit_rf_re(audit_rf_t r, const audit_rf_t f);
void audit_rf_im(audit_rf_t r, const audit_rf_t f);

/* Substitutes the rational function g for the symbol var. Returns 0 if the
   substituted denominator vanishes identically. */
int audit_rf_subs(audit_rf_t r, const audit_rf_t f, int var, const audit_rf_t g);
/* Derivative in the real symbol var. */
void audit_rf_derivative(audit_rf_t r, const audit_rf_t f, int var);
/* 1 if f involves the symbol var. */
int audit_rf_has_var(const audit_rf_t f, int var);

/* Leading coefficient in var of the numerator of f, over the denominator. */
void audit_rf_lead(audit_rf_t r, const audit_rf_t f, int var);

/* Leading term of f as var -> 0: sets r to the coefficient c and *order to
   the exponent n with f = c var^n + O(var^(n+1)). */
void audit_rf_leading(audit_rf_t r, slong *order, const audit_rf_t f, int var);

/* Evaluates an expanded tree exactly. Returns 1 on success; 0 with a
   message in err when the tree is not a rational function (log, a square
   root not raised to an even power, ...) or divides by zero. */
int audit_rf_eval(audit_rf_t r, audit_expr e, char *err, size_t err_len);

/* Prints f readably (numerator and denominator factored over Q) or in LaTeX;
   main > = 0 collects a polynomial numerator by powers of that symbol. */
void audit_rf_print(FILE *fp, const audit_rf_t f, int main_var);
void audit_rf_print_latex(FILE *fp, const audit_rf_t f, int main_var);
/* The same for one polynomial. */
void audit_poly_print(FILE *fp, const fmpq_mpoly_t p, int main_var, int latex);

#ifdef __cplusplus
}
#endif

#endif
