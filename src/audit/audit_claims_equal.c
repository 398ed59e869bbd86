/* Claims of §2.1, equal charges q1 = q2 = q: the fixed points on the
   lines y_c = 0 and x_c = 0, their types (certified on sampled a, proven on
   the branches by resultants), and the counts of fixed points. */
#include <flint/fmpz_poly.h>
#include <flint/fmpz_poly_factor.h>
#include <arb_fmpz_poly.h>
#include "audit_claims.h"
#include "audit_claims_internal.h"
#include "audit_eval.h"
#include "model.h"
#include "params.h"
#include "poly_equilibria.h"

static void paper_names_note(char *buf, size_t len)
{
    audit_appendf(buf, len,
                  " Names: foilx reports the Hessian of U and the standard type of the 4-D flow (a maximum of U is a "
                  "saddle-saddle, a saddle of U a saddle-center). Items 2.1-y-plus and 2.1-y-minus show which is which: the "
                  "paper's \"saddle\" is a saddle of U (standard: saddle-center) and its \"saddle-center\" a maximum of U "
                  "(standard: saddle-saddle), i.e. the paper's two names are the standard ones swapped.");
}

int audit_claim_origin_type(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256];
    audit_rf_t hxx, hyy, hxy;
    audit_rf_init(hxx); audit_rf_init(hyy); audit_rf_init(hxy);
    snprintf(res->how, sizeof res->how,
             "proven for all parameters: the Hessian of (1.4) at (0, 0) for q_1 = q_2 = q, exact (FLINT); it is rho q^2/pi times a "
             "function of a/R (the potential depends on x/R, y/R, a/R only), so R = 1; the signs on a > R follow from "
             "certified isolation of the real roots (Arb) and exact evaluation between them");
    if (!audit_origin_hessian(hxx, hyy, hxy, "q1 = q; q2 = q", err, sizeof err) || !audit_rf_is_zero(hxy))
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
    if (mx < 0 || my < 0)
    {
        res->verdict = AUDIT_UNDECIDED;
        goto out;
    }
    /* unstable always (trace < 0 by item 2-unstable); type changes if a sign changes */
    int changes = (mx == 3) || (my == 3);
    res->verdict = changes ? AUDIT_AGREES : AUDIT_DISAGREES;
    audit_appendf(res->detail, sizeof res->detail, (mx == 1 && my == 3)
                  ? " So (0, 0) is a saddle of U (the paper's \"saddle\") for R < a < sqrt(1 + sqrt(2)) R and a maximum of U (the paper's \"saddle-center\") above: the type changes where the branch y_- of item 2.1-y-minus merges with (0, 0), and the point is unstable throughout."
                  : changes ? " The type changes on a > R." : " The type never changes.");
    paper_names_note(res->detail, sizeof res->detail);
out:
    audit_rf_clear(hxx); audit_rf_clear(hyy); audit_rf_clear(hxy);
    return 0;
}

/* Certified Hessian signs at (0, y) with y^2 = 1 + s*sqrt(a^4 - 2a^2), q1 = q2 = R = rho = 1,
   over a list of a values. Returns a mask of types seen: 1 max, 2 saddle, 4 min, 8 undecided. */
static int types_on_line_q(char *buf, size_t len, int s, const fmpq *as, int n, int describe)
{
    int mask = 0;
    slong prec = 128;
    for (int k = 0; k < n; k++)
    {
        foilx_params_t p;
        foilx_params_init(p);
        fmpq_set(p->a, as + k);
        fmpq_set_si(p->q1, 1, 1);
        fmpq_set_si(p->q2, 1, 1);
        model_arb_t M;
        model_arb_init(M, p, prec);
        arb_t a, y, x, t;
        arb_struct h[3];
        arb_init(a); arb_init(y); arb_init(x); arb_init(t);
        for (int j = 0; j < 3; j++) arb_init(h + j);
        arb_set_fmpq(a, p->a, prec);
        arb_pow_ui(t, a, 4, prec);
        arb_sqr(y, a, prec);
        arb_mul_2exp_si(y, y, 1);
        arb_sub(t, t, y, prec);          /* a^4 - 2a^2 */
        arb_sqrt(t, t, prec);
        if (s < 0) arb_neg(t, t);
        arb_add_si(t, t, 1, prec);
        arb_sqrt(y, t, prec);
        arb_zero(x);
        model_arb_eval(NULL, NULL, h, M, x, y, prec);
        /* U_xy(0, y) = 0 exactly for q1 = q2 (U is even in x), so the eigenvalues are U_xx, U_yy */
        int t1 = arb_is_negative(h + 0) ? -1 : arb_is_positive(h + 0) ? 1 : 0;
        int t2 = arb_is_negative(h + 2) ? -1 : arb_is_positive(h + 2) ? 1 : 0;
        if (t1 == 0 || t2 == 0) mask |= 8;
        else if (t1 < 0 && t2 < 0) mask |= 1;
        else if (t1 > 0 && t2 > 0) mask |= 4;
        else mask |= 2;
        arb_clear(a); arb_clear(y); arb_clear(x); arb_clear(t);
        for (int j = 0; j < 3; j++) arb_clear(h + j);
        model_arb_clear(M);
        foilx_params_clear(p);
    }
    if (describe)
        audit_appendf(buf, len, "%s%s%s%s", mask & 1 ? " maximum of U (saddle-saddle)" : "", mask & 2 ? " saddle of U (saddle-center)" : "",
                      mask & 4 ? " minimum of U" : "", mask & 8 ? " undecided at some a" : "");
    return mask;
}

static int types_on_line(char *buf, size_t len, int s, const slong *num, const slong *den, int n)
{
    fmpq *as = _fmpq_vec_init(n);
    for (int k = 0; k < n; k++) fmpq_set_si(as + k, num[k], (ulong) den[k]);
    int m = types_on_line_q(buf, len, s, as, n, 1);
    _fmpq_vec_clear(as, n);
    return m;
}

/* Appends to crit (at most 64 in all, *nc of them used) the real roots in
   (lo, inf), or (lo, hi) when upper, of the polynomial res in a, leaving out
   the factors of endp (the end points' polynomial). Returns 0 when res is not
   a polynomial in a alone or a root is too close to an end to be placed. */
static int interior_roots(arb_ptr crit, slong *nc, const fmpq_mpoly_t res, const fmpq_mpoly_t endp,
                          const arb_t lo, const arb_t hi, int upper)
{
    int ok = 1;
    fmpq_poly_t u;
    fmpz_poly_t z;
    fmpz_poly_factor_t F;
    fmpq_poly_init(u); fmpz_poly_init(z); fmpz_poly_factor_init(F);
    if (!fmpq_mpoly_get_fmpq_poly(u, res, V("a"), CTX)) ok = 0;
    else
    {
        fmpq_poly_get_numerator(z, u);
        if (fmpz_poly_degree(z) > 0) fmpz_poly_factor(F, z);
        for (slong f = 0; f < F->num && ok; f++)
        {
            /* factors of the end points' polynomials mark the ends, not interior changes */
            fmpq_mpoly_t fm, qq;
            fmpq_mpoly_init(fm, CTX); fmpq_mpoly_init(qq, CTX);
            fmpq_poly_t fq;
            fmpq_poly_init(fq);
            fmpq_poly_set_fmpz_poly(fq, F->p + f);
            fmpq_mpoly_set_fmpq_poly(fm, fq, V("a"), CTX);
            int is_end = fmpq_mpoly_divides(qq, endp, fm, CTX);
            fmpq_poly_clear(fq);
            fmpq_mpoly_clear(fm, CTX); fmpq_mpoly_clear(qq, CTX);
            if (is_end) continue;
            slong d = fmpz_poly_degree(F->p + f);
            acb_ptr r = _acb_vec_init(d);
            arb_fmpz_poly_complex_roots(r, F->p + f, 0, 128);
            for (slong k = 0; k < d; k++)
            {
                if (!arb_is_zero(acb_imagref(r + k))) continue;
                arb_srcptr x = acb_realref(r + k);
                if (arb_le(x, lo) || (upper && arb_ge(x, hi))) continue;
                if (arb_gt(x, lo) && (!upper || arb_lt(x, hi)) && *nc < 64)
                    arb_set(crit + (*nc)++, x);
                else
                    ok = 0;   /* a root too close to an end to be placed */
            }
            _acb_vec_clear(r, d);
        }
    }
    fmpq_poly_clear(u); fmpz_poly_clear(z); fmpz_poly_factor_clear(F);
    return ok;
}

/* Proof that the type of the branches (0, +-y) with y^2 = 1 + s sqrt(a^4 - 2a^2) (q1 = q2, R = 1)
   is constant for a in (sqrt 2, hi) (hi = inf, or sqrt(1 + sqrt 2) when upper): U_xx(0, y) and
   U_yy(0, y) can vanish on a branch only where the resultant in y of their numerator with
   (y^2 - 1)^2 - (a^4 - 2a^2) vanishes; its real roots in the interval are isolated (Arb), and the
   certified type at one rational a in each gap between them then holds on the whole gap.
   Returns the type mask over the gaps (1 max, 2 saddle, 4 min, 8 undecided) and the number of
   interior critical values in *ncrit; -1 when the computation failed. */
static int branch_type_proof(char *buf, size_t len, int s, int upper, slong *ncrit)
{
    char err[256];
    audit_rf_t h, Q;
    audit_rf_init(h); audit_rf_init(Q);
    fmpq_mpoly_t res, endp;
    fmpq_mpoly_init(res, CTX); fmpq_mpoly_init(endp, CTX);
    arb_struct crit[64];
    slong nc = 0;
    for (int k = 0; k < 64; k++) arb_init(crit + k);
    int ok = audit_eval_str(Q, "(y^2 - 1)^2 - (a^4 - 2*a^2)", NULL, err, sizeof err)
             && audit_eval_str(h, "(a^2 - 2)*(a^4 - 2*a^2 - 1)", NULL, err, sizeof err);
    if (ok) fmpq_mpoly_set(endp, h->num, CTX);
    arb_t lo, hi, t;
    arb_init(lo); arb_init(hi); arb_init(t);
    arb_set_ui(lo, 2);
    arb_sqrt(lo, lo, 128);
    arb_sqrt_ui(hi, 2, 128);
    arb_add_ui(hi, hi, 1, 128);
    arb_sqrt(hi, hi, 128);
    static const char *hess[2] = { "at(diff(diff(U, x), x), x, 0)*pi", "at(diff(diff(U, y), y), x, 0)*pi" };
    for (int j = 0; j < 2 && ok; j++)
    {
        ok = audit_eval_str(h, hess[j], "q1 = 1; q2 = 1; R = 1; rho = 1", err, sizeof err)
             && fmpq_mpoly_resultant(res, h->num, Q->num, V("y"), CTX);
        if (!ok || fmpq_mpoly_is_zero(res, CTX)) { ok = 0; break; }   /* a common factor: no information */
        ok = interior_roots(crit, &nc, res, endp, lo, hi, upper);
    }
    int mask = -1;
    if (ok)
    {
        for (slong i = 1; i < nc; i++)
            for (slong j = i; j > 0 && arb_lt(crit + j, crit + j - 1); j--)
                arb_swap(crit + j, crit + j - 1);
        /* one rational sample in each gap (lo, c1), (c1, c2), ..., (ck, hi or inf) */
        fmpq *as = _fmpq_vec_init(nc + 1);
        for (slong i = 0; i <= nc; i++)
        {
            arb_set(t, i == 0 ? lo : crit + i - 1);
            if (i < nc) arb_add(t, t, crit + i, 128);
            else if (upper) arb_add(t, t, hi, 128);
            else { arb_add(t, t, t, 128); arb_add_ui(t, t, 1, 128); }
            arb_mul_2exp_si(t, t, -1);
            arf_get_fmpq(as + i, arb_midref(t));
        }
        mask = types_on_line_q(buf, len, s, as, (int) nc + 1, 0);
        _fmpq_vec_clear(as, nc + 1);
    }
    *ncrit = nc;
    arb_clear(lo); arb_clear(hi); arb_clear(t);
    for (int k = 0; k < 64; k++) arb_clear(crit + k);
    fmpq_mpoly_clear(res, CTX); fmpq_mpoly_clear(endp, CTX);
    audit_rf_clear(h); audit_rf_clear(Q);
    return mask;
}

int audit_claim_yplus(audit_result *res, const audit_item *item)
{
    (void) item;
    /* existence: y^2 = R^2 + sqrt(D), D = a^4 - 2R^2a^2 = a^2 (a^2 - 2R^2) >= 0; physical: a^2 + y^2 > R^2 */
    slong num[40], den[40];
    int n = 0;
    for (int k = 1; k <= 40; k++) { num[n] = 142 + 25 * k; den[n] = 100; n++; }  /* a = 1.67 ... 11.42 */
    snprintf(res->how, sizeof res->how,
             "existence proven: y_c^2 = R^2 + sqrt(a^4 - 2R^2a^2) is real iff a^2 (a^2 - 2R^2) >= 0, i.e. a >= sqrt(2) R, and then "
             "a^2 + y_c^2 > R^2 (outside both discs); instability proven for all parameters by item 2-unstable; the type certified "
             "(Arb Hessian of (1.4), model_arb_eval) at R = rho = q = 1 for a = 1.67, 1.92, ..., 11.42 (40 values; the type depends on a/R only)");
    audit_appendf(res->detail, sizeof res->detail, "Type found at every a tried:");
    int mask = types_on_line(res->detail, sizeof res->detail, +1, num, den, n);
    slong nc = 0;
    int proof = branch_type_proof(res->detail, sizeof res->detail, +1, 0, &nc);
    if (proof == mask && mask == 2)
    {
        audit_appendf(res->detail, sizeof res->detail,
                      ". Proven for every a > sqrt(2) R: the Hessian entries can vanish on the branch only at real roots of "
                      "their resultants with the branch's quartic (%ld in the interval, isolated by Arb), and the certified type "
                      "in each gap between them is the same", (long) nc);
        audit_appendf(res->how, sizeof res->how,
                      "; and proven for all a > sqrt(2) R by resultants (FLINT) of U_xx(0, y), U_yy(0, y) with the quartic, "
                      "certified isolation of their real roots (Arb) and the certified type in each gap");
    }
    audit_appendf(res->detail, sizeof res->detail,
                  ". At a = sqrt(2) R exactly the two branches y_+ and y_- meet at y_c = +-R (a degenerate critical point), which the paper's open interval a > sqrt(2) R leaves out.");
    res->verdict = mask == 2 ? AUDIT_AGREES : AUDIT_UNDECIDED;
    if (mask == 2)
        audit_appendf(res->detail, sizeof res->detail, " The paper's \"saddle\" is thus a saddle of U (Hessian eigenvalues of both signs), "
                      "which the standard classification of the 4-D flow calls a saddle-center.");
    return 0;
}

int audit_claim_yminus(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256];
    audit_arena_t A;
    audit_env_t env;
    audit_rf_t cond, prod_read, prod_print, q;
    audit_rf_init(cond); audit_rf_init(prod_read); audit_rf_init(prod_print); audit_rf_init(q);
    audit_arena_init(A);
    /* upper end: y_-^2 = R^2 - sqrt(a^4 - 2R^2a^2) = 0  <=>  R^4 = a^4 - 2R^2a^2 */
    int ok = audit_eval_str(cond, "(R^2)^2 - (a^4 - 2*R^2*a^2)", NULL, err, sizeof err)
             && audit_env_build(A, env, NULL, NULL, err, sizeof err);
    int read_ok = ok && audit_roots_product(prod_read, A, env, "+-R*sqrt(1 +- sqrt(2))", V("a"), err, sizeof err);
    int print_ok = ok && audit_roots_product(prod_print, A, env, "+-sqrt(1 +- sqrt(2)*R)", V("a"), err, sizeof err);
    int reading_agrees = read_ok && audit_rf_div(q, cond, prod_read) && !audit_rf_has_var(q, V("a"));
    int printed_agrees = print_ok && audit_rf_div(q, cond, prod_print) && !audit_rf_has_var(q, V("a"));
    slong num[12], den[12];
    int n = 0;
    /* a in (sqrt 2, sqrt(1 + sqrt 2)) = (1.41421..., 1.55377...) */
    for (int k = 1; k <= 12; k++) { num[n] = 14143 + 107 * k; den[n] = 10000; n++; }
    snprintf(res->how, sizeof res->how,
             "existence proven: y_c^2 = R^2 - sqrt(a^4 - 2R^2a^2) needs a >= sqrt(2) R and R^4 > a^4 - 2R^2a^2; the end point "
             "solves a^4 - 2R^2a^2 - R^4 = 0, checked exactly (FLINT) against the annihilating polynomial of the printed end point "
             "and of the reading; instability by item 2-unstable; the type certified (Arb Hessian of (1.4)) at R = rho = q = 1 for "
             "a = 1.4250, 1.4357, ..., 1.5427 (12 values)");
    audit_appendf(res->detail, sizeof res->detail,
                  "Printed end point sqrt(1 + sqrt(2)R) %s; the reading sqrt(1 + sqrt(2)) R (square-root bar misplaced by the extraction) %s. "
                  "At a = sqrt(2) R the branch meets y_+; at a = sqrt(1 + sqrt(2)) R it reaches y_c = 0 and merges with (2.6). Type found:",
                  printed_agrees ? "agrees" : "does not agree (it does only for R = 1)", reading_agrees ? "agrees" : "does not agree");
    int mask = types_on_line(res->detail, sizeof res->detail, -1, num, den, n);
    slong nc = 0;
    int proof = branch_type_proof(res->detail, sizeof res->detail, -1, 1, &nc);
    if (proof == mask && mask == 1)
    {
        audit_appendf(res->detail, sizeof res->detail,
                      ". Proven for every a in (sqrt(2) R, sqrt(1 + sqrt(2)) R): the Hessian entries can vanish on the branch only "
                      "at real roots of their resultants with the branch's quartic (%ld in the interval, isolated by Arb), and the "
                      "certified type in each gap between them is the same", (long) nc);
        audit_appendf(res->how, sizeof res->how,
                      "; and proven on the whole interval by resultants (FLINT) of U_xx(0, y), U_yy(0, y) with the quartic, "
                      "certified isolation of their real roots (Arb) and the certified type in each gap");
    }
    audit_appendf(res->detail, sizeof res->detail, ".");
    if (mask == 1 && reading_agrees)
    {
        res->verdict = printed_agrees ? AUDIT_AGREES : AUDIT_AGREES_LOSS;
        audit_appendf(res->detail, sizeof res->detail,
                      " The paper's \"saddle-center\" is thus a maximum of U (both Hessian eigenvalues negative), which the "
                      "standard classification of the 4-D flow calls a saddle-saddle.");
    }
    else
        res->verdict = AUDIT_UNDECIDED;
    audit_arena_clear(A);
    audit_rf_clear(cond); audit_rf_clear(prod_read); audit_rf_clear(prod_print); audit_rf_clear(q);
    return 0;
}

int audit_claim_only_origin_x(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256];
    /* with x^2 = R^2 + s, s = a sqrt(a^2 + 2R^2): (a+R)^2 - x^2 = a (a + 2R - sqrt(a^2 + 2R^2)) > 0 since
       (a + 2R)^2 - (a^2 + 2R^2) = 4aR + 2R^2 > 0; x^2 - (a-R)^2 = a (sqrt(a^2 + 2R^2) + 2R - a) > 0 since
       (a^2 + 2R^2) - (a - 2R)^2 = 4aR - 2R^2 ... handled by: sqrt(a^2+2R^2) > a. */
    int i1 = audit_identity("(a + 2*R)^2 - (a^2 + 2*R^2)", "4*a*R + 2*R^2", NULL, err, sizeof err);
    int i2 = audit_identity("(a^2 + 2*R^2) - a^2", "2*R^2", NULL, err, sizeof err);
    int i3 = audit_identity("(a + R)^2 - (R^2 + a*c)", "a*((a + 2*R) - c)", NULL, err, sizeof err);
    int i4 = audit_identity("(R^2 + a*c) - (a - R)^2", "a*((c - a) + 2*R)", NULL, err, sizeof err);
    int i5 = audit_identity("((x - a)^2 + y^2 - R^2) - (x^2 + a^2 - R^2 - 2*a*x)", "y^2", NULL, err, sizeof err);
    snprintf(res->how, sizeof res->how,
             "proven for all parameters (exact identities, FLINT, with w = sqrt(a^2 + 2R^2)): for x_c^2 = R^2 + a w, "
             "(a + R)^2 - x_c^2 = a(a + 2R - w) > 0 because (a + 2R)^2 - w^2 = 4aR + 2R^2 > 0, and x_c^2 - (a - R)^2 = a(w - a + 2R) > 0 "
             "because w > a: so | |x_c| - a | < R, inside a contact disc; for x_c^2 = R^2 - a w (real only when small) "
             "(|x_c| - a)^2 <= x_c^2 + a^2 < R^2 since a w > a^2, inside too; (0, 0) is outside both discs iff a^2 > R^2");
    int ok = i1 == 1 && i2 == 1 && i3 == 1 && i4 == 1 && i5 == 1;
    res->verdict = ok ? AUDIT_AGREES : AUDIT_UNDECIDED;
    audit_appendf(res->detail, sizeof res->detail, ok ? "Every nonzero root lies inside a contact disc; x_c = 0 is the only physical root, and (2.6) exists exactly for a > R."
                  : "An identity failed: %s", err);
    return 0;
}

/* The number of fixed points from the closed forms on the lines (q1 = q2,
   R = 1): a <= 1: 0; 1 < a < sqrt 2: 1; sqrt 2 < a < sqrt(1 + sqrt 2): 5;
   a > sqrt(1 + sqrt 2): 3 (the end points, irrational, are not sampled). */
static int closed_form_count(const fmpq_t a)
{
    fmpq_t a2, a4;
    fmpq_init(a2); fmpq_init(a4);
    fmpq_mul(a2, a, a);
    fmpq_mul(a4, a2, a2);
    int n;
    if (fmpq_cmp_ui(a, 1) <= 0) n = 0;
    else if (fmpq_cmp_ui(a2, 2) < 0) n = 1;
    else
    {
        /* a^4 - 2a^2 - 1 < 0  <=>  a < sqrt(1 + sqrt 2) */
        fmpq_t t;
        fmpq_init(t);
        fmpq_sub(t, a4, a2);
        fmpq_sub(t, t, a2);
        fmpq_sub_si(t, t, 1);
        n = fmpq_sgn(t) < 0 ? 5 : 3;
        fmpq_clear(t);
    }
    fmpq_clear(a2); fmpq_clear(a4);
    return n;
}

int audit_claim_counts(audit_result *res, const audit_item *item)
{
    (void) item;
    static const slong num[] = { 1, 1, 3, 1, 11, 6, 13, 7, 143, 3, 31, 8, 2, 3, 5, 10 };
    static const slong den[] = { 4, 2, 4, 1, 10, 5, 10, 5, 100, 2, 20, 5, 1, 1, 1, 1 };
    const int n = (int) (sizeof num / sizeof num[0]);
    snprintf(res->how, sizeof res->how,
             "on the lines x_c = 0 and y_c = 0 from the closed forms (items 2.1-x-physical, 2.1-y-plus, 2.1-y-minus, proven): "
             "a <= R: none; R < a < sqrt(2) R: 1; a = sqrt(2) R: 3; sqrt(2) R < a < sqrt(1 + sqrt(2)) R: 5; a >= sqrt(1 + sqrt(2)) R: 3. "
             "Completeness (no critical point off the lines) certified with the core's poly_equilibria_solve (provably complete "
             "lists) on the stated set q1 = q2 = R = rho = 1, a = 1/4, 1/2, 3/4, 1, 1.1, 1.2, 1.3, 1.4, 1.43, 1.5, 1.55, 1.6, 2, 3, 5, 10 "
             "(the count depends on a/R only and not on q); not proven for all a");
    int all_ok = 1, undecided = 0;
    audit_appendf(res->detail, sizeof res->detail, "Certified counts (a: count):");
    for (int k = 0; k < n; k++)
    {
        foilx_params_t p;
        foilx_params_init(p);
        fmpq_set_si(p->a, num[k], (ulong) den[k]);
        fmpq_one(p->q1);
        fmpq_one(p->q2);
        poly_equilibria_t E;
        poly_equilibria_opts_t opts;
        poly_equilibria_opts_init(opts);
        poly_equilibria_init(E);
        int st = poly_equilibria_solve(E, p, opts);
        int expect = closed_form_count(p->a);
        char *as = fmpq_get_str(NULL, 10, p->a);
        if (st != POLY_CERTIFIED)
        {
            undecided = 1;
            audit_appendf(res->detail, sizeof res->detail, " %s: undecided (%s);", as, E->reason);
        }
        else
        {
            int on_lines = 1;
            for (slong j = 0; j < E->n; j++)
                on_lines &= arb_contains_zero(E->eq[j].x) || arb_contains_zero(E->eq[j].y);
            audit_appendf(res->detail, sizeof res->detail, " %s: %ld%s;", as, (long) E->n,
                          E->n == expect ? "" : " (closed forms: other)");
            if (E->n != expect || !on_lines) all_ok = 0;
            if (!on_lines) audit_appendf(res->detail, sizeof res->detail, " (an equilibrium off the lines)");
        }
        flint_free(as);
        poly_equilibria_clear(E);
        foilx_params_clear(p);
    }
    if (undecided)
        res->verdict = AUDIT_UNDECIDED;
    else if (all_ok)
    {
        res->verdict = AUDIT_AGREES;
        audit_appendf(res->detail, sizeof res->detail,
                      " Every certified (complete) list has exactly as many points as the closed forms give on the lines, and the "
                      "closed-form points are distinct equilibria, so the lists are exactly those points: on this set the counts are "
                      "0 (a <= R), 1, 5 and 3 as the paper states, with no fixed point off the lines (the closed forms also give 3 at "
                      "a = sqrt(2) R and a = sqrt(1 + sqrt(2)) R, not sampled).");
    }
    else
    {
        res->verdict = AUDIT_DISAGREES;
        audit_appendf(res->detail, sizeof res->detail, " The certified counts contradict the statement at some a.");
    }
    return 0;
}
