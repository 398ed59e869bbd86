/* Internal interface of the audit: helpers shared by the generic checkers
   (audit_check.c), the claim checkers (audit_claims.c) and the certified
   contour integrals of Sedov's formula (audit_contour.c). */
#ifndef FOILX_AUDIT_CLAIMS_H
#define FOILX_AUDIT_CLAIMS_H

#include "audit.h"
#include "audit_expr.h"
#include "audit_rf.h"

#ifdef __cplusplus
extern "C" {
#endif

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
   Returns 0 with err when a root is not of that form. */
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

/* Compares (4 pi/rho) grad U derived here with poly_system's independent
   derivation (symbolic parameters). Returns 1 equal, 0 different, -1 error. */
int audit_crosscheck_poly_system(char *err, size_t len);

/* Claims (table entries of kind AUDIT_CLAIM). */
int audit_claim_scaling(audit_result *res, const audit_item *item);
int audit_claim_potential(audit_result *res, const audit_item *item);
int audit_claim_circles(audit_result *res, const audit_item *item);
int audit_claim_negative(audit_result *res, const audit_item *item);
int audit_claim_infinity(audit_result *res, const audit_item *item);
int audit_claim_unstable(audit_result *res, const audit_item *item);
int audit_claim_degrees(audit_result *res, const audit_item *item);
int audit_claim_intervals(audit_result *res, const audit_item *item);
int audit_claim_only_origin_x(audit_result *res, const audit_item *item);
int audit_claim_origin_type(audit_result *res, const audit_item *item);
int audit_claim_yplus(audit_result *res, const audit_item *item);
int audit_claim_yminus(audit_result *res, const audit_item *item);
int audit_claim_counts(audit_result *res, const audit_item *item);
int audit_claim_opposite_origin(audit_result *res, const audit_item *item);
int audit_claim_cubic_one_real(audit_result *res, const audit_item *item);
int audit_claim_cubic_positive(audit_result *res, const audit_item *item);
int audit_claim_dipole_k0(audit_result *res, const audit_item *item);
int audit_claim_dipole_unstable(audit_result *res, const audit_item *item);

/* Sedov's formula (1.1) by certified contour integration (audit_contour.c). */
int audit_contour_sources(audit_result *res, const audit_item *item);
int audit_contour_dipole(audit_result *res, const audit_item *item);

#ifdef __cplusplus
}
#endif

#endif
