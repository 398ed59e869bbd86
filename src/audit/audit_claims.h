/* The claims of the paper checked by their own functions (the table's
   AUDIT_CLAIM and AUDIT_CONTOUR entries, audit_table.c), one file per
   section: audit_claims_potential.c (§1, §2), audit_claims_equal.c (§2.1),
   audit_claims_opposite.c (§2.2), audit_claims_dipole.c (§3).

   A claim about all parameter values is proven in code where a short
   argument exists (exact identities, sign patterns, discriminants,
   Descartes' rule, certified real-root isolation in one variable after the
   scaling R = 1), otherwise certified on a stated set of parameters with
   ball arithmetic (model_arb_*), and the report says which. */
#ifndef FOILX_AUDIT_CLAIMS_H
#define FOILX_AUDIT_CLAIMS_H

#include "audit.h"

#ifdef __cplusplus
extern "C" {
#endif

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
int audit_claim_fig5_curve(audit_result *res, const audit_item *item);
int audit_claim_degrees(audit_result *res, const audit_item *item);
int audit_claim_explicit(audit_result *res, const audit_item *item);   /* audit_claims_explicit.c */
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
