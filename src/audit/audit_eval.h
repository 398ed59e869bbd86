/* Exact evaluation of the audit notation, and sign tools: shared by the
   generic checkers (audit_check.c), the claims (audit_claims_*.c) and the
   contour integrals (audit_contour.c), so that none of them depends on
   another. */
#ifndef FOILX_AUDIT_EVAL_H
#define FOILX_AUDIT_EVAL_H

#include <stddef.h>
#include "audit.h"
#include "audit_expr.h"
#include "audit_rf.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Appends formatted text to a fixed buffer (never overflows). */
void audit_appendf(char *buf, size_t len, const char *fmt, ...);

/* The most ';'-parts of a list (printed systems, definitions). */
#define AUDIT_MAXPARTS 8
/* Splits text at ';' into at most AUDIT_MAXPARTS pieces (copies, each cut
   to 1023 characters). Returns the number of pieces. */
int audit_split(char parts[AUDIT_MAXPARTS][1024], const char *text);

/* Environment with the global definitions, item->defs (if item) and
   P = printed (if printed). Returns 0 with err on a parse error. */
int audit_env_build(audit_arena_t A, audit_env_t env, const audit_item *item, const char *printed,
                    char *err, size_t len);
/* Evaluates each ';'-part of text exactly; returns the count or -1. */
int audit_eval_list(audit_rf_struct *out, audit_arena_t A, const audit_env_t env, const char *text,
                    char *err, size_t len);
/* Evaluates one expression of the notation exactly under the global
   definitions and defs (may be NULL). Returns 1 on success. */
int audit_eval_str(audit_rf_t r, const char *text, const char *defs, char *err, size_t len);

/* The product over the ';'-separated printed roots (each +-E, with E a
   rational function, c*sqrt(S) or sqrt(S), and S = P or P + s*B*sqrt(D)
   with s one of +, -, +-) of their annihilating polynomials in var, over
   the rationals when the list is closed under conjugation of sqrt(D).
   Returns 1; 2 when the list is not closed (prod is then the norm of the
   product); 0 with err when a root is not of that form. */
int audit_roots_product(audit_rf_t prod, audit_arena_t A, const audit_env_t env, const char *roots,
                        int var, char *err, size_t len);

/* Sign of a polynomial from its terms when every symbol is positive except
   the names listed in nonzero (which must then appear to even powers): +1 or
   -1 if every term has that sign (so the polynomial has it wherever all
   symbols are nonzero), 0 when the pattern does not decide. */
int audit_sign_pattern(const fmpq_mpoly_t p, const char *nonzero);

/* Sign of a univariate rational function f(var) on (lo, inf), appended to
   buf as "< 0 on (lo, r1), > 0 on (r1, ...)" with the real roots of the
   numerator and denominator isolated by Arb (arb_fmpz_poly_complex_roots)
   and exact evaluation at a rational point of each gap. Returns a mask
   (1: negative somewhere, 2: positive somewhere), -1 if f is not univariate. */
int audit_sign_profile(char *buf, size_t len, const audit_rf_t f, int var, slong lo, const char *vname);

#ifdef __cplusplus
}
#endif

#endif
