/* The audit's claims about all parameter values: proven in code where a
   short argument exists (exact identities, sign patterns, discriminants,
   Descartes' rule, certified real-root isolation in one variable after the
   scaling R = 1), otherwise certified on a stated set of parameters with
   ball arithmetic (model_arb_*), and said so in the report. */
#include <string.h>
#include <flint/fmpz_poly.h>
#include <flint/fmpz_poly_factor.h>
#include <arb_fmpz_poly.h>
#include "audit_claims.h"
#include "audit_eval.h"
#include "model.h"
#include "params.h"
#include "output.h"
#include "poly_system.h"
#include "poly_equilibria.h"
#include "dipole.h"
#include <arb_poly.h>

#define CTX audit_rf_ctx()
#define V(name) audit_rf_var(name)

/* 1 if text1 - text2 is identically zero under defs; -1 on error. */
static int identity(const char *t1, const char *t2, const char *defs, char *err, size_t len)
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

/* Replaces var^(2j) by g^j in p (p even in var). Returns 0 if p is not even. */
static int even_subs(fmpq_mpoly_t res, const fmpq_mpoly_t p, int var, const fmpq_mpoly_t g)
{
    slong d = fmpq_mpoly_degree_si(p, var, CTX);
    fmpq_mpoly_t c, t;
    fmpq_mpoly_init(c, CTX); fmpq_mpoly_init(t, CTX);
    fmpq_mpoly_zero(res, CTX);
    int ok = 1;
    for (slong k = 0; k <= d; k++)
    {
        slong v = var;
        ulong e = (ulong) k;
        fmpq_mpoly_get_coeff_vars_ui(c, p, &v, &e, 1, CTX);
        if (fmpq_mpoly_is_zero(c, CTX)) continue;
        if (k % 2) { ok = 0; break; }
        fmpq_mpoly_pow_ui(t, g, (ulong) (k / 2), CTX);
        fmpq_mpoly_mul(t, t, c, CTX);
        fmpq_mpoly_add(res, res, t, CTX);
    }
    fmpq_mpoly_clear(c, CTX); fmpq_mpoly_clear(t, CTX);
    return ok;
}

/* --------------------------------------------------------------- claims */

int audit_claim_scaling(audit_result *res, const audit_item *item)
{
    (void) item;
    /* U(x, y; a, q1, q2, R, rho) = rho q2^2 U(x/R, y/R; a/R, q1/q2, 1, 1, 1): an identity with
       logarithms, checked by the generic identity checker (placeholders l, s, c, t keep the
       substitutions apart) */
    audit_item it;
    memset(&it, 0, sizeof it);
    it.id = "scaling";
    it.kind = AUDIT_IDENTITY;
    it.printed = "U";
    it.derived = "at(at(at(at(rho*q2^2*at(at(at(at(at(at(at(U, x, l), y, s), a, c), q1, t), q2, 1), R, 1), rho, 1),"
                 " l, x/R), s, y/R), c, a/R), t, q1/q2)";
    audit_result r;
    memset(&r, 0, sizeof r);
    audit_check_item(&r, &it);
    snprintf(res->how, sizeof res->how,
             "exact identity with logarithms (FLINT; both sides as rational function plus logarithms of rational functions): "
             "U(x, y; a, q1, q2, R, rho) = rho q2^2 U(x/R, y/R; a/R, q1/q2, 1, 1, 1); then mu x'' = -grad U becomes "
             "d^2 x'/d tau^2 = -grad' U(x'; a/R, q1/q2, 1, 1, 1) with x' = x/R and tau = t |q2| sqrt(rho/mu)/R");
    if (r.verdict == AUDIT_AGREES)
    {
        res->verdict = AUDIT_AGREES;
        audit_appendf(res->detail, sizeof res->detail,
                      "The scaling identity holds exactly: the potential depends on a/R and q1/q2 only (times rho q2^2), and the "
                      "time unit also absorbs mu, so the motion depends on a/R and q1/q2 alone. (With the paper's choice R = |q2| = "
                      "rho = 1 the foil's mass still enters mu = m + pi; it is the further rescaling of time by sqrt(mu) that removes it.)");
    }
    else
    {
        res->verdict = AUDIT_UNDECIDED;
        audit_appendf(res->detail, sizeof res->detail, "The scaling identity was not proven: %s", r.detail);
    }
    audit_result_clear(&r);
    return 0;
}

int audit_claim_potential(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256];
    audit_rf_t ux, uy, c;
    audit_rf_init(ux); audit_rf_init(uy); audit_rf_init(c);
    snprintf(res->how, sizeof res->how,
             "the printed (1.4) is the definition of U used everywhere in foilx; checked: its exact gradient (FLINT, from the "
             "printed text) against the certified gradient of the program's own evaluator of (1.4) (src/model.h, jets in Arb) "
             "at 8 seeded random exact states; its relation to the force of (1.1) in items 1.1-w and 1-force");
    int ok = audit_eval_str(ux, "diff(U, x)", NULL, err, sizeof err) && audit_eval_str(uy, "diff(U, y)", NULL, err, sizeof err);
    int agree = ok, tried = 0;
    flint_rand_t st;
    flint_randinit(st);
    flint_randseed(st, 1, 4);
    for (int it = 0; it < 8 && ok; it++)
    {
        foilx_params_t p;
        foilx_params_init(p);
        fmpq_set_si(p->a, 1 + (slong) n_randint(st, 8), 2);
        fmpq_set_si(p->q1, (slong) n_randint(st, 9) - 4, 1);
        fmpq_set_si(p->q2, 1 + (slong) n_randint(st, 4), 1);
        fmpq_set_si(p->R, 1 + (slong) n_randint(st, 3), 2);
        fmpq_set_si(p->rho, 1 + (slong) n_randint(st, 3), 1);
        fmpq_t x, y;
        fmpq_init(x); fmpq_init(y);
        fmpq_set_si(x, (slong) n_randint(st, 81) - 40, 4);
        fmpq_set_si(y, 2 + (slong) n_randint(st, 40), 4);
        const char *names[] = { "a", "q1", "q2", "R", "rho", "x", "y" };
        const fmpq *vals[] = { p->a, p->q1, p->q2, p->R, p->rho, x, y };
        model_arb_t Mo;
        model_arb_init(Mo, p, 128);
        arb_t bx, by, pi, t;
        arb_struct g[2];
        arb_init(bx); arb_init(by); arb_init(pi); arb_init(t); arb_init(g); arb_init(g + 1);
        arb_set_fmpq(bx, x, 128); arb_set_fmpq(by, y, 128);
        arb_const_pi(pi, 128);
        if (model_arb_box_in_domain(Mo, bx, by, 128))
        {
            model_arb_eval(NULL, g, NULL, Mo, bx, by, 128);
            for (int k = 0; k < 2; k++)
            {
                audit_rf_t h;
                audit_rf_init(h);
                audit_rf_set(h, k ? uy : ux);
                for (int v = 0; v < 7; v++)
                {
                    fmpq_mpoly_set_fmpq(c->num, vals[v], CTX);
                    fmpq_mpoly_one(c->den, CTX);
                    audit_rf_subs(h, h, V(names[v]), c);
                }
                /* h = r/pi or 0 */
                fmpq_t r;
                fmpq_init(r);
                fmpq_mpoly_t num;
                fmpq_mpoly_init(num, CTX);
                if (fmpq_mpoly_is_zero(h->num, CTX))
                    arb_zero(t);
                else
                {
                    fmpq_mpoly_gen(num, V("pi"), CTX);
                    if (fmpq_mpoly_is_fmpq(h->num, CTX) && fmpq_mpoly_equal(h->den, num, CTX))
                    {
                        fmpq_mpoly_get_fmpq(r, h->num, CTX);
                        arb_set_fmpq(t, r, 128);
                        arb_div(t, t, pi, 128);
                    }
                    else
                        arb_indeterminate(t);
                }
                if (!arb_is_finite(t) || !arb_is_finite(g + k) || !arb_overlaps(t, g + k)) agree = 0;
                fmpq_mpoly_clear(num, CTX);
                fmpq_clear(r);
                audit_rf_clear(h);
            }
            tried++;
        }
        arb_clear(bx); arb_clear(by); arb_clear(pi); arb_clear(t); arb_clear(g); arb_clear(g + 1);
        model_arb_clear(Mo);
        fmpq_clear(x); fmpq_clear(y);
        foilx_params_clear(p);
    }
    flint_randclear(st);
    res->verdict = ok && agree && tried > 0 ? AUDIT_AGREES : AUDIT_UNDECIDED;
    audit_appendf(res->detail, sizeof res->detail,
                  "At %d states in the domain the exact gradient of the printed U lies in the model's certified balls%s. "
                  "With the reading of (1.1) (item 1.1-w) the force is -grad U - rho pi R^2 du/dt, so (1.4) is the potential of the motion.",
                  tried, agree ? "" : " NOT at every state");
    audit_rf_clear(ux); audit_rf_clear(uy); audit_rf_clear(c);
    return 0;
}

int audit_claim_circles(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256];
    const char *defs = "al1 = R/(-a - zc); al2 = R/(a - zc)";
    int i1 = identity("1 - R^2/((x + a)^2 + y^2)", "((x + a)^2 + y^2 - R^2)/((x + a)^2 + y^2)", NULL, err, sizeof err);
    int i2 = identity("1 - R^2/((x - a)^2 + y^2)", "((x - a)^2 + y^2 - R^2)/((x - a)^2 + y^2)", NULL, err, sizeof err);
    int i3 = identity("al2*conj(al2)", "R^2/((x - a)^2 + y^2)", defs, err, sizeof err);
    snprintf(res->how, sizeof res->how,
             "proven for all parameters: exact identities (FLINT) show that the argument of the q_1^2 logarithm of (1.4) is "
             "((x_c + a)^2 + y_c^2 - R^2)/((x_c + a)^2 + y_c^2), zero exactly on the left circle (2.2) and negative inside, and "
             "likewise for q_2^2 and the right circle; the cross term log|1 - al_1 conj(al_2)|^2 (item 2-negative) stays bounded "
             "near the left circle away from the right disc, since |al_1 conj(al_2)| <= |al_2| = R/|a - z_c| < 1 there");
    int ok = i1 == 1 && i2 == 1 && i3 == 1;
    res->verdict = ok ? AUDIT_AGREES : AUDIT_UNDECIDED;
    audit_appendf(res->detail, sizeof res->detail, ok
                  ? "U -> -infinity at the left circle when q_1 != 0 and at the right circle when q_2 != 0 (q_1^2 log of a "
                    "quantity tending to 0+); with q_1 = 0 (or q_2 = 0) that circle is no singularity of U, a case the paper does not consider."
                  : "An identity failed: %s", err);
    return 0;
}

static int dipole_cubic(fmpq_mpoly_t f, char *err, size_t len);

int audit_claim_negative(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256];
    const char *defs = "al1 = R/(-a - zc); al2 = R/(a - zc)";
    int i1 = identity("1 - R^2/((x + a)^2 + y^2)", "1 - al1*conj(al1)", defs, err, sizeof err);
    int i2 = identity("1 - R^2/((x - a)^2 + y^2)", "1 - al2*conj(al2)", defs, err, sizeof err);
    int i3 = identity("1 + (R^4 - 2*R^2*(x^2 + y^2 - a^2))/(((x + a)^2 + y^2)*((x - a)^2 + y^2))",
                      "(1 - al1*conj(al2))*(1 - al2*conj(al1))", defs, err, sizeof err);
    snprintf(res->how, sizeof res->how,
             "proven for all parameters: exact identities (FLINT) show that the three logarithms of (1.4) are "
             "log|1 - al_i conj(al_j)| with al_1 = R/(-a - z_c), al_2 = R/(a - z_c), |al_i| < 1 in the domain, so "
             "U = (rho/4pi) sum_ij q_i q_j log|1 - al_i conj(al_j)| = -(rho/4pi) sum_{n>=1} |q_1 al_1^n + q_2 al_2^n|^2/n "
             "(expanding log(1 - w) = -sum w^n/n); the n = 1, 2 terms vanish together only for q_1 = q_2 = 0");
    if (i1 == 1 && i2 == 1 && i3 == 1)
    {
        res->verdict = AUDIT_AGREES;
        audit_appendf(res->detail, sizeof res->detail,
                      "The identities hold exactly, so U < 0 at every point of the domain for every a, R, rho > 0 and (q_1, q_2) != (0, 0).");
    }
    else
    {
        res->verdict = AUDIT_UNDECIDED;
        audit_appendf(res->detail, sizeof res->detail, "An identity failed (%d %d %d) %s: the argument does not apply.", i1, i2, i3, err);
    }
    return 0;
}

int audit_claim_infinity(audit_result *res, const audit_item *item)
{
    (void) item;
    /* certified U at far points for the parameters (2.1) */
    foilx_params_t p;
    model_arb_t M;
    arb_t x, y, U;
    foilx_params_init(p);
    model_arb_init(M, p, 128);
    arb_init(x); arb_init(y); arb_init(U);
    int neg = 1;
    char *s = NULL;
    for (int k = 1; k <= 3; k++)
    {
        arb_set_si(x, 1);
        arb_mul_2exp_si(x, x, 10 * k);
        arb_set_si(y, 3);
        model_arb_eval(U, NULL, NULL, M, x, y, 128);
        neg &= arb_is_negative(U);
        if (k == 3) s = foilx_arb_mid_str(U, 6);
    }
    snprintf(res->how, sizeof res->how,
             "proven for all parameters from the series of item 2-negative: 0 > U >= (rho/4pi) (|q_1| + |q_2|)^2 log(1 - al^2) "
             "with al = max |al_i| = R/dist(z_c, sources) -> 0; illustrated by certified values of U (Arb) for (2.1) at x = 2^10, 2^20, 2^30, y = 3");
    res->verdict = neg ? AUDIT_AGREES : AUDIT_UNDECIDED;
    audit_appendf(res->detail, sizeof res->detail,
                  "U tends to 0 from below (U ~ -(rho/4pi) (q_1 + q_2)^2 R^2/|z_c|^2 when q_1 + q_2 != 0). "
                  "Certified: U(2^30, 3) = %s (ball negative: %s).", s, neg ? "yes" : "no");
    flint_free(s);
    arb_clear(x); arb_clear(y); arb_clear(U);
    model_arb_clear(M);
    foilx_params_clear(p);
    return 0;
}

int audit_claim_unstable(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256];
    /* Laplacian of (1.4) against -(rho/pi) Re sum q_i q_j al_i' conj(al_j')/(1 - al_i conj(al_j))^2 */
    const char *defs = "al1 = R/(-a - zc); al2 = R/(a - zc); d1 = R/(-a - zc)^2; d2 = R/(a - zc)^2;"
                       "S = q1^2*d1*conj(d1)/(1 - al1*conj(al1))^2 + q2^2*d2*conj(d2)/(1 - al2*conj(al2))^2"
                       " + q1*q2*(d1*conj(d2)/(1 - al1*conj(al2))^2 + d2*conj(d1)/(1 - al2*conj(al1))^2)";
    int st = identity("diff(diff(U, x), x) + diff(diff(U, y), y)", "-rho/pi*(S + conj(S))/2", defs, err, sizeof err);
    snprintf(res->how, sizeof res->how,
             "proven for all parameters: an exact identity (FLINT) gives the Laplacian of (1.4) as "
             "-(rho/pi) Re sum_ij q_i q_j al_i' conj(al_j')/(1 - al_i conj(al_j))^2 (al_i as in item 2-negative, al_i' = al_i^2/R), "
             "which by 1/(1 - w)^2 = sum n w^(n-1) equals -(rho/pi) sum_n n |q_1 al_1' al_1^(n-1) + q_2 al_2' al_2^(n-1)|^2 < 0; "
             "so trace Hess U < 0 at every critical point, Hess U has an eigenvalue h < 0, and the linearised flow has the real pair +-sqrt(-h/mu)");
    if (st == 1)
    {
        res->verdict = AUDIT_AGREES;
        audit_appendf(res->detail, sizeof res->detail,
                      "U is strictly superharmonic on the domain: it has no local minimum, and every fixed point of (1.5) "
                      "is unstable, for every choice of the parameters (not only q_1 = +-q_2).");
    }
    else
    {
        res->verdict = AUDIT_UNDECIDED;
        audit_appendf(res->detail, sizeof res->detail, "The Laplacian identity did not hold (%d) %s.", st, err);
    }
    return 0;
}

/* Converts a polynomial of the audit's context in x, y, a, q1, q2, R only
   into the context of poly_system (same variable order). */
static int to_poly_ctx(fmpq_mpoly_t res, const fmpq_mpoly_t p, const fmpq_mpoly_ctx_t pctx)
{
    slong n = fmpq_mpoly_length(p, CTX), exps[AUDIT_NVARS];
    ulong e6[6];
    fmpq_t c;
    fmpq_init(c);
    fmpq_mpoly_zero(res, pctx);
    int ok = 1;
    for (slong i = 0; i < n && ok; i++)
    {
        fmpq_mpoly_get_term_coeff_fmpq(c, p, i, CTX);
        fmpq_mpoly_get_term_exp_si(exps, p, i, CTX);
        for (int v = 6; v < AUDIT_NVARS; v++) if (exps[v]) ok = 0;
        for (int v = 0; v < 6; v++) e6[v] = (ulong) exps[v];
        if (ok) fmpq_mpoly_push_term_fmpq_ui(res, c, e6, pctx);
    }
    fmpq_mpoly_sort_terms(res, pctx);
    fmpq_mpoly_combine_like_terms(res, pctx);
    fmpq_clear(c);
    return ok;
}

int audit_crosscheck_poly_system(char *err, size_t len)
{
    poly_system_t S;
    poly_system_init_symbolic(S);
    int equal = 1;
    const char *texts[2] = { "diff(U, x)*4*pi/rho", "diff(U, y)*4*pi/rho" };
    for (int k = 0; k < 2 && equal == 1; k++)
    {
        audit_rf_t f;
        poly_ratfunc_t g;
        audit_rf_init(f);
        poly_ratfunc_init(g, S->ctx);
        if (!audit_eval_str(f, texts[k], NULL, err, len)
            || !to_poly_ctx(g->num, f->num, S->ctx) || !to_poly_ctx(g->den, f->den, S->ctx))
            equal = -1;
        else
        {
            poly_ratfunc_canonicalise(g, S->ctx);
            equal = poly_ratfunc_equal(g, k ? S->uy : S->ux, S->ctx) ? 1 : 0;
        }
        audit_rf_clear(f);
        poly_ratfunc_clear(g, S->ctx);
    }
    poly_system_clear(S);
    return equal;
}

int audit_claim_degrees(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256];
    audit_rf_t fx, fy;
    audit_rf_init(fx); audit_rf_init(fy);
    int ok = audit_eval_str(fx, "diff(U, x)", NULL, err, sizeof err) && audit_eval_str(fy, "diff(U, y)", NULL, err, sizeof err);
    snprintf(res->how, sizeof res->how,
             "exact (FLINT, all parameters symbolic): the reduced numerators of dU/dx_c and dU/dy_c derived from (1.4); "
             "their degrees in (x_c, y_c) after removing the factor y_c of dU/dy_c");
    if (!ok)
    {
        res->verdict = AUDIT_UNDECIDED;
        audit_appendf(res->detail, sizeof res->detail, "%s", err);
    }
    else
    {
        slong vars[2] = { V("x"), V("y") };
        fmpq_mpoly_t q, yy;
        fmpq_mpoly_init(q, CTX); fmpq_mpoly_init(yy, CTX);
        fmpq_mpoly_gen(yy, V("y"), CTX);
        int divy = fmpq_mpoly_divides(q, fy->num, yy, CTX);
        /* total degree in x, y: drop the parameters by content over (x, y) */
        slong dx = 0, dy = 0, n = fmpq_mpoly_length(fx->num, CTX);
        for (slong i = 0; i < n; i++)
        {
            slong e = fmpq_mpoly_get_term_var_exp_si(fx->num, i, vars[0], CTX) + fmpq_mpoly_get_term_var_exp_si(fx->num, i, vars[1], CTX);
            if (e > dx) dx = e;
        }
        n = fmpq_mpoly_length(q, CTX);
        for (slong i = 0; i < n; i++)
        {
            slong e = fmpq_mpoly_get_term_var_exp_si(q, i, vars[0], CTX) + fmpq_mpoly_get_term_var_exp_si(q, i, vars[1], CTX);
            if (e > dy) dy = e;
        }
        audit_appendf(res->detail, sizeof res->detail,
                      "Numerator of dU/dx_c: degree %ld in (x_c, y_c). Numerator of dU/dy_c: y_c times a polynomial of degree %ld "
                      "(degree %ld with the factor y_c).", (long) dx, (long) dy, (long) dy + 1);
        int cross = audit_crosscheck_poly_system(err, sizeof err);
        audit_appendf(res->detail, sizeof res->detail,
                      " Cross-check: these rational functions %s those of the core module's independent derivation (poly/poly_system.c).",
                      cross == 1 ? "are identical to" : cross == 0 ? "DIFFER from" : "could not be compared with");
        res->verdict = (divy && ((dx == 9 && dy == 8) || (dx == 8 && dy == 9))) ? AUDIT_AGREES : AUDIT_DISAGREES;
        if (res->verdict == AUDIT_DISAGREES)
            audit_appendf(res->detail, sizeof res->detail, " The paper's orders 8 and 9 are not these.");
        fmpq_mpoly_clear(q, CTX); fmpq_mpoly_clear(yy, CTX);
    }
    audit_rf_clear(fx); audit_rf_clear(fy);
    return 0;
}

int audit_claim_intervals(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256];
    /* the contact discs meet y = 0 where (x -+ a)^2 - R^2 <= 0: endpoints by exact factorisation */
    int f1 = identity("(x + a)^2 - R^2", "(x - (-a - R))*(x - (-a + R))", NULL, err, sizeof err);
    int f2 = identity("(x - a)^2 - R^2", "(x - (a - R))*(x - (a + R))", NULL, err, sizeof err);
    int gap = identity("(a - R) - (-a + R)", "2*(a - R)", NULL, err, sizeof err);
    snprintf(res->how, sizeof res->how,
             "proven for all parameters: on y_c = 0 the domain of (1.4) is where (x_c + a)^2 > R^2 and (x_c - a)^2 > R^2; "
             "exact factorisations give the endpoints -a -+ R and a -+ R, and (a - R) - (-a + R) = 2(a - R) orders them: "
             "the two excluded intervals [-a-R, -a+R], [a-R, a+R] are disjoint exactly when a > R and overlap (or touch at 0) when a <= R");
    res->verdict = (f1 == 1 && f2 == 1 && gap == 1) ? AUDIT_AGREES : AUDIT_UNDECIDED;
    audit_appendf(res->detail, sizeof res->detail, "Both printed unions are the complement of the excluded intervals.");
    return 0;
}

/* the Hessian of (1.4) at the origin for the given defs, scaled and with R = 1 */
static int origin_hessian(audit_rf_t hxx, audit_rf_t hyy, audit_rf_t hxy, const char *defs, char *err, size_t len)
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
    if (!origin_hessian(hxx, hyy, hxy, "q1 = q; q2 = q", err, sizeof err) || !audit_rf_is_zero(hxy))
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
                    if (arb_gt(x, lo) && (!upper || arb_lt(x, hi)) && nc < 64)
                        arb_set(crit + nc++, x);
                    else
                        ok = 0;   /* a root too close to an end to be placed */
                }
                _acb_vec_clear(r, d);
            }
        }
        fmpq_poly_clear(u); fmpz_poly_clear(z); fmpz_poly_factor_clear(F);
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
    int i1 = identity("(a + 2*R)^2 - (a^2 + 2*R^2)", "4*a*R + 2*R^2", NULL, err, sizeof err);
    int i2 = identity("(a^2 + 2*R^2) - a^2", "2*R^2", NULL, err, sizeof err);
    int i3 = identity("(a + R)^2 - (R^2 + a*c)", "a*((a + 2*R) - c)", NULL, err, sizeof err);
    int i4 = identity("(R^2 + a*c) - (a - R)^2", "a*((c - a) + 2*R)", NULL, err, sizeof err);
    int i5 = identity("((x - a)^2 + y^2 - R^2) - (x^2 + a^2 - R^2 - 2*a*x)", "y^2", NULL, err, sizeof err);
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

int audit_claim_opposite_origin(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256];
    audit_rf_t hxx, hyy, hxy;
    audit_rf_init(hxx); audit_rf_init(hyy); audit_rf_init(hxy);
    /* other solutions of (2.7): x = 0, y^2 = R^2 - a^2 lies on the circles; y = 0, x^2 = R^2 + a^2 inside */
    int i1 = identity("at((x - a)^2 + y^2 - R^2, x, 0)", "a^2 + y^2 - R^2", NULL, err, sizeof err);
    int i2 = identity("at((x - a)^2 + y^2 - R^2, y, 0) - (x^2 - R^2 - a^2)", "2*a*(a - x)", NULL, err, sizeof err);
    snprintf(res->how, sizeof res->how,
             "proven for all parameters: the other solutions of (2.7) are (0, y_c) with y_c^2 = R^2 - a^2, where "
             "(0 -+ a)^2 + y_c^2 - R^2 = 0 exactly (on a contact circle), and (x_c, 0) with x_c^2 = R^2 + a^2 > a^2, where "
             "(x_c - a)^2 - R^2 = 2a(a - x_c) < 0 for x_c > 0 (inside; symmetric for x_c < 0); both brackets at once need "
             "R^2 + a^2 = R^2 - a^2, impossible; the Hessian at (0, 0) exact (FLINT), signs on a > R by certified real-root isolation (Arb) at R = 1");
    if (i1 != 1 || i2 != 1 || !origin_hessian(hxx, hyy, hxy, "q1 = q; q2 = -q", err, sizeof err) || !audit_rf_is_zero(hxy))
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

/* The cubic of the dipole's fixed points in s = r^2 - R^2, derived from
   (3.3): numerator of p_r' (from the polar Hamiltonian) with r^2 = s + R^2. */
static int dipole_cubic(fmpq_mpoly_t f, char *err, size_t len)
{
    audit_rf_t pr;
    audit_rf_init(pr);
    int ok = audit_eval_str(pr, "at(-diff(Hpd, r), pphi, k)*r^3", NULL, err, len);
    if (ok)
    {
        fmpq_mpoly_t g;
        fmpq_mpoly_init(g, CTX);
        fmpq_mpoly_gen(g, V("s"), CTX);
        fmpq_mpoly_t R2;
        fmpq_mpoly_init(R2, CTX);
        fmpq_mpoly_gen(R2, V("R"), CTX);
        fmpq_mpoly_mul(R2, R2, R2, CTX);
        fmpq_mpoly_add(g, g, R2, CTX);
        ok = even_subs(f, pr->num, V("r"), g);
        if (!ok) snprintf(err, len, "the numerator of p_r' r^3 is not even in r");
        /* orient: positive leading coefficient (its sign from the sign pattern) */
        if (ok)
        {
            fmpq_mpoly_t c;
            fmpq_mpoly_init(c, CTX);
            slong v = V("s");
            ulong e = 3;
            fmpq_mpoly_get_coeff_vars_ui(c, f, &v, &e, 1, CTX);
            int sg = audit_sign_pattern(c, "k M");
            ok = fmpq_mpoly_degree_si(f, v, CTX) == 3 && sg != 0;
            if (!ok)
                snprintf(err, len, "the cubic's leading coefficient has no definite sign");
            else if (sg < 0)
                fmpq_mpoly_neg(f, f, CTX);
            fmpq_mpoly_clear(c, CTX);
        }
        fmpq_mpoly_clear(g, CTX);
        fmpq_mpoly_clear(R2, CTX);
    }
    audit_rf_clear(pr);
    return ok;
}

int audit_claim_cubic_one_real(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256] = "";
    fmpq_mpoly_t f, d;
    fmpq_mpoly_init(f, CTX); fmpq_mpoly_init(d, CTX);
    snprintf(res->how, sizeof res->how,
             "proven for all parameters: the cubic derived from (3.3) (numerator of p_r' with r^2 = s + R^2, FLINT), its "
             "discriminant in s computed exactly; every term of the discriminant is negative when R, rho, mu, pi > 0 and "
             "k, M != 0 (even powers), so the discriminant is < 0: one real root and two complex conjugate ones "
             "(the shift s = l - R^2 preserves the discriminant)");
    if (!dipole_cubic(f, err, sizeof err) || !fmpq_mpoly_discriminant(d, f, V("s"), CTX))
    {
        res->verdict = AUDIT_UNDECIDED;
        audit_appendf(res->detail, sizeof res->detail, "%s", err);
    }
    else
    {
        /* the discriminant is a rational function of the parameters: clear the denominators in k, pi */
        int sg = audit_sign_pattern(d, "k M");
        audit_rf_t D;
        audit_rf_init(D);
        fmpq_mpoly_set(D->num, d, CTX);
        char *s = NULL;
        size_t l = 0;
        FILE *fp = open_memstream(&s, &l);
        audit_rf_print(fp, D, -1);
        fclose(fp);
        audit_appendf(res->detail, sizeof res->detail, "Discriminant: %s. ", s);
        free(s);
        audit_rf_clear(D);
        if (sg < 0)
        {
            res->verdict = AUDIT_AGREES;
            audit_appendf(res->detail, sizeof res->detail, "All its terms are negative: exactly one real root for every k != 0, M != 0 (for M = 0 the cubic is l^3 - 3R^2l^2 + 3R^4l - R^6 = (l - R^2)^3, a triple root; the paper assumes M != 0).");
        }
        else
        {
            res->verdict = AUDIT_UNDECIDED;
            audit_appendf(res->detail, sizeof res->detail, "Its sign is not settled by the sign pattern.");
        }
    }
    fmpq_mpoly_clear(f, CTX); fmpq_mpoly_clear(d, CTX);
    return 0;
}

int audit_claim_cubic_positive(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256] = "";
    fmpq_mpoly_t f, c;
    fmpq_mpoly_init(f, CTX); fmpq_mpoly_init(c, CTX);
    snprintf(res->how, sizeof res->how,
             "proven for all parameters: the coefficients of the cubic in s derived from (3.3) (FLINT) have the sign "
             "pattern +, -, -, - for R, rho, mu, pi > 0, k, M != 0 (checked term by term); Vieta: the free term is minus the "
             "product of the roots; Descartes' rule: one sign change, exactly one positive root");
    if (!dipole_cubic(f, err, sizeof err))
    {
        res->verdict = AUDIT_UNDECIDED;
        audit_appendf(res->detail, sizeof res->detail, "%s", err);
    }
    else
    {
        int sg[4];
        for (int e = 0; e < 4; e++)
        {
            slong v = V("s");
            ulong ue = (ulong) e;
            fmpq_mpoly_get_coeff_vars_ui(c, f, &v, &ue, 1, CTX);
            sg[e] = audit_sign_pattern(c, "k M");
        }
        audit_appendf(res->detail, sizeof res->detail, "Signs of the coefficients of s^3, s^2, s, 1: %+d, %+d, %+d, %+d. ",
                      sg[3], sg[2], sg[1], sg[0]);
        if (sg[3] > 0 && sg[2] < 0 && sg[1] < 0 && sg[0] < 0)
        {
            res->verdict = AUDIT_AGREES;
            audit_appendf(res->detail, sizeof res->detail,
                          "The free term is negative, the product of the roots positive; with the complex pair's product |z|^2 > 0 the real root "
                          "is positive (Descartes confirms exactly one positive root), so r^2 = R^2 + s > R^2: one physical fixed point for each k != 0.");
        }
        else
            res->verdict = AUDIT_DISAGREES;
    }
    fmpq_mpoly_clear(f, CTX); fmpq_mpoly_clear(c, CTX);
    return 0;
}

int audit_claim_dipole_k0(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256] = "";
    audit_rf_t f;
    audit_rf_init(f);
    snprintf(res->how, sizeof res->how,
             "exact (FLINT): p_r' of (3.3) derived from the polar Hamiltonian at p_phi = 0; its numerator is a single monomial");
    if (!audit_eval_str(f, "at(-diff(Hpd, r), pphi, 0)", NULL, err, sizeof err))
    {
        res->verdict = AUDIT_UNDECIDED;
        audit_appendf(res->detail, sizeof res->detail, "%s", err);
    }
    else
    {
        int mono = fmpq_mpoly_length(f->num, CTX) == 1 && fmpq_mpoly_degree_si(f->num, V("r"), CTX) == 1;
        char *s = NULL;
        size_t l = 0;
        FILE *fp = open_memstream(&s, &l);
        audit_rf_print(fp, f, -1);
        fclose(fp);
        audit_appendf(res->detail, sizeof res->detail, "p_r' = %s at k = 0: %s", s,
                      mono ? "zero only at r = 0 (M != 0), so no fixed point with r > R." : "not a monomial in r.");
        free(s);
        res->verdict = mono ? AUDIT_AGREES : AUDIT_DISAGREES;
    }
    audit_rf_clear(f);
    return 0;
}

int audit_claim_dipole_unstable(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256] = "";
    /* p_r' = k^2 f(s) / (mu r^3 s^3), f the monic cubic of (3.5), s = r^2 - R^2 */
    int st = identity("at(-diff(Hpd, r), pphi, k)",
                      "k^2*(s^3 - rho*mu*M^2*R^2/(pi*k^2)*(s + R^2)^2)/(mu*r^3*s^3)", "s = r^2 - R^2", err, sizeof err);
    snprintf(res->how, sizeof res->how,
             "proven for all parameters: exact identity (FLINT) p_r' = k^2 f(s)/(mu r^3 s^3) with s = r^2 - R^2 > 0 and "
             "f(s) = s^3 - (rho mu M^2 R^2/(pi k^2))(s + R^2)^2; f(0) < 0, f -> +inf and f has exactly one positive root "
             "(items 3.4-one-real, 3.5-positive), which is simple: p_r' < 0 below it and > 0 above, a saddle of (3.3)");
    res->verdict = st == 1 ? AUDIT_AGREES : AUDIT_UNDECIDED;
    audit_appendf(res->detail, sizeof res->detail, st == 1
                  ? "For every k != 0 (and M != 0) the fixed point of (3.3) is a saddle: unstable. For k = 0 there is none (item 3.4-k0)."
                  : "The identity failed: %s", err);
    if (st == 1)
    {
        /* cross-check with the continuation module's independent dipole model (src/dipole.h) at (3.6) */
        fmpq_t one, kq;
        fmpq_init(one); fmpq_init(kq);
        fmpq_one(one);
        dipole_t D;
        int ok = dipole_init(D, one, one, one, one), saddles = 0, coeffs = 1, tried = 0;
        fmpq_mpoly_t f, c;
        fmpq_mpoly_init(f, CTX); fmpq_mpoly_init(c, CTX);
        ok = ok && dipole_cubic(f, err, sizeof err);
        static const slong kn[3] = { 1, 1, 2 }, kd[3] = { 2, 1, 1 };
        for (int j = 0; j < 3 && ok; j++)
        {
            const slong prec = 128;
            fmpq_set_si(kq, kn[j], (ulong) kd[j]);
            dipole_orbit_t o;
            dipole_orbit_init(o);
            dipole_arb_orbit(o, D, kq, 60, 2048);
            tried++;
            saddles += o->status == DIPOLE_ORBIT_CERTIFIED && o->type == DIPOLE_TYPE_SADDLE;
            dipole_orbit_clear(o);
            /* the s-cubic derived here at M = R = rho = m = 1, mu = 1 + pi, against dipole_arb_scubic */
            arb_poly_t S;
            arb_poly_init(S);
            if (dipole_arb_scubic(S, D, kq, prec))
            {
                arb_t lead, v, pi, t;
                arb_init(lead); arb_init(v); arb_init(pi); arb_init(t);
                arb_const_pi(pi, prec);
                for (int e = 3; e >= 0; e--)
                {
                    slong var = V("s");
                    ulong ue = (ulong) e;
                    fmpq_mpoly_get_coeff_vars_ui(c, f, &var, &ue, 1, CTX);
                    /* evaluate c at M = R = rho = 1, mu = 1 + pi, k = kq; pi as a ball */
                    arb_zero(v);
                    slong nt = fmpq_mpoly_length(c, CTX), exps[AUDIT_NVARS];
                    fmpq_t cf;
                    fmpq_init(cf);
                    for (slong i = 0; i < nt; i++)
                    {
                        fmpq_mpoly_get_term_coeff_fmpq(cf, c, i, CTX);
                        fmpq_mpoly_get_term_exp_si(exps, c, i, CTX);
                        arb_set_fmpq(t, cf, prec);
                        arb_t pw, base;
                        arb_init(pw); arb_init(base);
                        arb_pow_ui(pw, pi, (ulong) exps[V("pi")], prec);
                        arb_mul(t, t, pw, prec);
                        arb_add_ui(base, pi, 1, prec);
                        arb_pow_ui(pw, base, (ulong) exps[V("mu")], prec);
                        arb_mul(t, t, pw, prec);
                        arb_set_fmpq(base, kq, prec);
                        arb_pow_ui(pw, base, (ulong) exps[V("k")], prec);
                        arb_mul(t, t, pw, prec);
                        arb_add(v, v, t, prec);
                        arb_clear(pw); arb_clear(base);
                    }
                    fmpq_clear(cf);
                    if (e == 3) arb_set(lead, v);
                    arb_div(v, v, lead, prec);
                    arb_poly_get_coeff_arb(t, S, e);
                    if (!arb_overlaps(v, t)) coeffs = 0;
                }
                arb_clear(lead); arb_clear(v); arb_clear(pi); arb_clear(t);
            }
            else
                coeffs = 0;
            arb_poly_clear(S);
        }
        audit_appendf(res->detail, sizeof res->detail,
                      " Cross-check with the dipole module (src/dipole.h, an independent derivation) at (3.6), k = 1/2, 1, 2: "
                      "%d of %d certified saddles (dipole_arb_orbit); the cubic (3.5) derived here %s its dipole_arb_scubic.",
                      saddles, tried, coeffs && ok ? "overlaps" : "does NOT overlap");
        fmpq_mpoly_clear(f, CTX); fmpq_mpoly_clear(c, CTX);
        dipole_clear(D);
        fmpq_clear(one); fmpq_clear(kq);
    }
    return 0;
}
