/* Claim of §2.2, opposite charges q1 = -q2: (0, 0) is the only physical
   fixed point of (2.7), and a saddle of U. */
#include "audit_claims.h"
#include "audit_claims_internal.h"
#include "audit_eval.h"

int audit_claim_opposite_origin(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256];
    audit_rf_t hxx, hyy, hxy;
    audit_rf_init(hxx); audit_rf_init(hyy); audit_rf_init(hxy);
    /* other solutions of (2.7): x = 0, y^2 = R^2 - a^2 lies on the circles; y = 0, x^2 = R^2 + a^2 inside */
    int i1 = audit_identity("at((x - a)^2 + y^2 - R^2, x, 0)", "a^2 + y^2 - R^2", NULL, err, sizeof err);
    int i2 = audit_identity("at((x - a)^2 + y^2 - R^2, y, 0) - (x^2 - R^2 - a^2)", "2*a*(a - x)", NULL, err, sizeof err);
    snprintf(res->how, sizeof res->how,
             "proven for all parameters: the other solutions of (2.7) are (0, y_c) with y_c^2 = R^2 - a^2, where "
             "(0 -+ a)^2 + y_c^2 - R^2 = 0 exactly (on a contact circle), and (x_c, 0) with x_c^2 = R^2 + a^2 > a^2, where "
             "(x_c - a)^2 - R^2 = 2a(a - x_c) < 0 for x_c > 0 (inside; symmetric for x_c < 0); both brackets at once need "
             "R^2 + a^2 = R^2 - a^2, impossible; the Hessian at (0, 0) exact (FLINT), signs on a > R by certified real-root isolation (Arb) at R = 1");
    if (i1 != 1 || i2 != 1 || !audit_origin_hessian(hxx, hyy, hxy, "q1 = q; q2 = -q", err, sizeof err) || !audit_rf_is_zero(hxy))
    {
        res->verdict = AUDIT_UNDECIDED;
        audit_appendf(res->detail, sizeof res->detail, "%s", err);
        goto out;
    }
    audit_appendf(res->detail, sizeof res->detail, "U_xy(0, 0) = 0; U_xx(0, 0): ");
    int mx = audit_sign_profile(res->detail, sizeof res->detail, hxx, V("a"), 1, "R");
    audit_appendf(res->detail, sizeof res->detail, "; U_yy(0, 0): ");
    int my = audit_sign_profile(res->detail, sizeof res->detail, hyy, V("a"), 1, "R");
    audit_appendf(res->detail, sizeof res->detail, ".");
    if ((mx == 1 && my == 2) || (mx == 2 && my == 1))
    {
        res->verdict = AUDIT_AGREES;
        audit_appendf(res->detail, sizeof res->detail, " (0, 0) is a saddle of U for every a > R: unstable, the paper's \"saddle\" "
                      "(standard: a saddle-center of the 4-D flow).");
    }
    else if (mx > 0 && my > 0)
    {
        res->verdict = AUDIT_DISAGREES;
        audit_appendf(res->detail, sizeof res->detail, " (0, 0) is unstable (item 2-unstable) but not a saddle of U for all a > R.");
    }
    else
        res->verdict = AUDIT_UNDECIDED;
out:
    audit_rf_clear(hxx); audit_rf_clear(hyy); audit_rf_clear(hxy);
    return 0;
}
