/* Helpers shared by the claim files: exact identities in the notation, and
   the Hessian of (1.4) at the origin (item 2.6-type of §2.1, item 2.7-origin
   of §2.2). */
#include "audit_claims_internal.h"
#include "audit_eval.h"

int audit_identity(const char *t1, const char *t2, const char *defs, char *err, size_t len)
{
    audit_rf_t f, g;
    audit_rf_init(f); audit_rf_init(g);
    int st = -1;
    if (audit_eval_str(f, t1, defs, err, len) && audit_eval_str(g, t2, defs, err, len))
    {
        audit_rf_sub(f, f, g);
        st = audit_rf_is_zero(f);
    }
    audit_rf_clear(f); audit_rf_clear(g);
    return st;
}

int audit_origin_hessian(audit_rf_t hxx, audit_rf_t hyy, audit_rf_t hxy, const char *defs, char *err, size_t len)
{
    int ok = audit_eval_str(hxx, "at(at(diff(diff(U, x), x), x, 0), y, 0)*pi/(rho*q^2)", defs, err, len)
             && audit_eval_str(hyy, "at(at(diff(diff(U, y), y), x, 0), y, 0)*pi/(rho*q^2)", defs, err, len)
             && audit_eval_str(hxy, "at(at(diff(diff(U, x), y), x, 0), y, 0)", defs, err, len);
    if (!ok) return 0;
    audit_rf_t one;
    audit_rf_init(one);
    audit_rf_set_si(one, 1);
    audit_rf_subs(hxx, hxx, V("R"), one);
    audit_rf_subs(hyy, hyy, V("R"), one);
    audit_rf_clear(one);
    return 1;
}
