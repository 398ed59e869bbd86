/* Helpers shared by the claim files (audit_claims_*.c), and their short
   names for the audit's polynomial context and symbols. */
#ifndef FOILX_AUDIT_CLAIMS_UTIL_H
#define FOILX_AUDIT_CLAIMS_UTIL_H

#include <stddef.h>
#include "audit_rf.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CTX audit_rf_ctx()
#define V(name) audit_rf_var(name)

/* 1 if t1 - t2 is identically zero under the global definitions and defs
   (may be NULL), 0 if not; -1 on error. */
int audit_identity(const char *t1, const char *t2, const char *defs, char *err, size_t len);

/* U_xx, U_yy (times pi/(rho q^2), at R = 1) and U_xy of (1.4) at the origin
   under defs (which set q1, q2 in terms of q). Returns 0 with err on failure. */
int audit_origin_hessian(audit_rf_t hxx, audit_rf_t hyy, audit_rf_t hxy, const char *defs, char *err, size_t len);

#ifdef __cplusplus
}
#endif

#endif
