/* The certified Sedov check: the printed complex potentials give the force
   derived from (1.4) once the first term of (1.1) is conjugated (the reading
   the audit reports), and deliberately altered potentials (a changed sign,
   exponent or index) are caught with a difference ball excluding 0. */
#include <stdlib.h>
#include <string.h>
#include "harness.h"
#include "audit.h"
#include "audit_claims.h"
#include "audit_eval.h"

static audit_verdict run(const audit_item *base, const char *printed)
{
    audit_item it = *base;
    it.printed = printed;
    audit_result r;
    memset(&r, 0, sizeof r);
    audit_check_item(&r, &it);
    audit_verdict v = r.verdict;
    if (getenv("VERBOSE")) printf("%s -> %s: %s\n", printed, audit_verdict_name(v), r.detail);
    audit_result_clear(&r);
    return v;
}

static const audit_item *find(const char *id)
{
    for (long k = 0; k < audit_items_count(); k++)
        if (!strcmp(audit_items[k].id, id))
            return audit_items + k;
    return NULL;
}

int main(void)
{
    const audit_item *src = find("1.1-w"), *dip = find("3-remark-w");
    TEST_CHECK(src != NULL && dip != NULL, "items not found");
    if (src == NULL || dip == NULL)
        return foilx_test_finish("t_audit_contour");
    TEST_CHECK(run(src, src->printed) == AUDIT_AGREES_LOSS, "the printed w of §1 is not accepted with the reading");
    TEST_CHECK(run(dip, dip->printed) == AUDIT_AGREES_LOSS, "the printed w of Remark 3.1 is not accepted with the reading");
    static const char *alt_src[] = {
        /* changed sign of the q1 image term */
        "w = -u*R^2/(z - zc) + q1/(2*pi)*log(z + a) + q2/(2*pi)*log(z - a) - q1/(2*pi)*log(R^2/(z - zc) + conj(a + zc)) + q2/(2*pi)*log(R^2/(z - zc) - conj(a - zc))",
        /* changed exponent in the moving-cylinder term */
        "w = -u*R^3/(z - zc) + q1/(2*pi)*log(z + a) + q2/(2*pi)*log(z - a) + q1/(2*pi)*log(R^2/(z - zc) + conj(a + zc)) + q2/(2*pi)*log(R^2/(z - zc) - conj(a - zc))",
        /* changed index: q2 in place of q1 in the image of the left source */
        "w = -u*R^2/(z - zc) + q1/(2*pi)*log(z + a) + q2/(2*pi)*log(z - a) + q2/(2*pi)*log(R^2/(z - zc) + conj(a + zc)) + q2/(2*pi)*log(R^2/(z - zc) - conj(a - zc))",
    };
    for (int k = 0; k < 3; k++)
        TEST_CHECK(run(src, alt_src[k]) == AUDIT_DISAGREES, "altered potential %d not caught", k);
    static const char *alt_dip[] = {
        "w = -u*R^2/(z - zc) - M/(2*pi*z) + M*(z - zc)/(2*pi*conj(zc)*(z - zd)); zd = zc - R^2/conj(zc)",
        "w = -u*R^2/(z - zc) - M/(2*pi*z^2) - M*(z - zc)/(2*pi*conj(zc)*(z - zd)); zd = zc - R^2/conj(zc)",
    };
    for (int k = 0; k < 2; k++)
        TEST_CHECK(run(dip, alt_dip[k]) == AUDIT_DISAGREES, "altered dipole potential %d not caught", k);
    audit_rf_ctx_clear();
    return foilx_test_finish("t_audit_contour");
}
