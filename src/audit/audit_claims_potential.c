/* Claims of §1 and of §2 before §2.1: (1.4) is the potential of the motion,
   the scaling of Remark 2.1, the contact circles, U < 0 and U -> 0 at
   infinity, the degrees of the fixed-point equations (with the cross-check
   against poly_system), the intervals on y_c = 0, and the instability of
   every fixed point (stated in §2.1, §2.2 and the conclusion; proven for
   all parameters, so it belongs with the general properties). */
#include <string.h>
#include "audit_claims.h"
#include "audit_claims_internal.h"
#include "audit_eval.h"
#include "model.h"
#include "params.h"
#include "output.h"
#include "poly_system.h"
#include "poly_equilibria.h"
#include "dyn_manifold.h"
#include <math.h>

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

/* A component f of the exact grad U at the state names[v] = vals[v], as a
   ball: there it is r/pi or 0 (anything else gives an indeterminate ball). */
static void gradient_at_state(arb_t t, const audit_rf_t f, const char *const *names, const fmpq *const *vals, int n,
                              const arb_t pi)
{
    audit_rf_t h, c;
    audit_rf_init(h); audit_rf_init(c);
    audit_rf_set(h, f);
    for (int v = 0; v < n; v++)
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
    fmpq_mpoly_clear(num, CTX);
    fmpq_clear(r);
    audit_rf_clear(h); audit_rf_clear(c);
}

int audit_claim_potential(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256];
    audit_rf_t ux, uy;
    audit_rf_init(ux); audit_rf_init(uy);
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
                gradient_at_state(t, k ? uy : ux, names, vals, 7, pi);
                if (!arb_is_finite(t) || !arb_is_finite(g + k) || !arb_overlaps(t, g + k)) agree = 0;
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
    audit_rf_clear(ux); audit_rf_clear(uy);
    return 0;
}

int audit_claim_circles(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256];
    const char *defs = "al1 = R/(-a - zc); al2 = R/(a - zc)";
    int i1 = audit_identity("1 - R^2/((x + a)^2 + y^2)", "((x + a)^2 + y^2 - R^2)/((x + a)^2 + y^2)", NULL, err, sizeof err);
    int i2 = audit_identity("1 - R^2/((x - a)^2 + y^2)", "((x - a)^2 + y^2 - R^2)/((x - a)^2 + y^2)", NULL, err, sizeof err);
    int i3 = audit_identity("al2*conj(al2)", "R^2/((x - a)^2 + y^2)", defs, err, sizeof err);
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

int audit_claim_negative(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256];
    const char *defs = "al1 = R/(-a - zc); al2 = R/(a - zc)";
    int i1 = audit_identity("1 - R^2/((x + a)^2 + y^2)", "1 - al1*conj(al1)", defs, err, sizeof err);
    int i2 = audit_identity("1 - R^2/((x - a)^2 + y^2)", "1 - al2*conj(al2)", defs, err, sizeof err);
    int i3 = audit_identity("1 + (R^4 - 2*R^2*(x^2 + y^2 - a^2))/(((x + a)^2 + y^2)*((x - a)^2 + y^2))",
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
    int st = audit_identity("diff(diff(U, x), x) + diff(diff(U, y), y)", "-rho/pi*(S + conj(S))/2", defs, err, sizeof err);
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
    int f1 = audit_identity("(x + a)^2 - R^2", "(x - (-a - R))*(x - (-a + R))", NULL, err, sizeof err);
    int f2 = audit_identity("(x - a)^2 - R^2", "(x - (a - R))*(x - (a + R))", NULL, err, sizeof err);
    int gap = audit_identity("(a - R) - (-a + R)", "2*(a - R)", NULL, err, sizeof err);
    snprintf(res->how, sizeof res->how,
             "proven for all parameters: on y_c = 0 the domain of (1.4) is where (x_c + a)^2 > R^2 and (x_c - a)^2 > R^2; "
             "exact factorisations give the endpoints -a -+ R and a -+ R, and (a - R) - (-a + R) = 2(a - R) orders them: "
             "the two excluded intervals [-a-R, -a+R], [a-R, a+R] are disjoint exactly when a > R and overlap (or touch at 0) when a <= R");
    res->verdict = (f1 == 1 && f2 == 1 && gap == 1) ? AUDIT_AGREES : AUDIT_UNDECIDED;
    audit_appendf(res->detail, sizeof res->detail, "Both printed unions are the complement of the excluded intervals.");
    return 0;
}

/* Fig. 5 (§2): the separating curve, identified numerically (dyn_manifold.h,
   notes/dynamics.md "The separating curve of Fig. 5"): on three lines of the
   window the left/right boundary of the rest starts (bisection on the
   outcome) and the turning point of a periodic brake orbit (Newton) agree;
   the energies are placed against the certified equilibria. */
int audit_claim_fig5_curve(audit_result *res, const audit_item *item)
{
    (void) item;
    foilx_params_t p;
    foilx_params_init(p);
    poly_equilibria_t eq;
    poly_equilibria_opts_t eo;
    poly_equilibria_init(eq);
    poly_equilibria_opts_init(eo);
    double Us = NAN, Umax = NAN, xmax = NAN;
    if (poly_equilibria_solve(eq, p, eo) == POLY_CERTIFIED)
        for (slong i = 0; i < eq->n; i++)
        {
            if (eq->eq[i].phase_type == PHASE_SADDLE_CENTER)
                Us = arf_get_d(arb_midref(eq->eq[i].U), ARF_RND_NEAR);
            if (eq->eq[i].phase_type == PHASE_SADDLE_SADDLE)
            {
                Umax = arf_get_d(arb_midref(eq->eq[i].U), ARF_RND_NEAR);
                xmax = arf_get_d(arb_midref(eq->eq[i].x), ARF_RND_NEAR);
            }
        }
    model_d_t M;
    model_d_init(M, p);
    dyn_opts_t io;
    dyn_opts_init(io);
    io->tmax = 400;
    dyn_periodic_opts_t po;
    dyn_periodic_opts_init(po);
    const double ys[3] = { 1.2, 3.0, 0.0 };
    dyn_manifold_point_struct pt[3];
    int ok = isfinite(Us) && isfinite(Umax);
    double dmax = 0;
    for (int i = 0; i < 3; i++)
    {
        int r = dyn_manifold_fig5_line(&pt[i], M, ys[i], -1, 4, 50, 1e-10, io, po);
        ok &= r == 0 && pt[i].nchanges == 1;
        if (i < 2)
        {
            ok &= pt[i].kind == (i == 0 ? 1 : 2) && pt[i].dist <= 1e-9;
            ok &= i == 0 ? (pt[i].E > Us && pt[i].E < Umax) : pt[i].E > Umax;
            dmax = fmax(dmax, pt[i].dist);
        }
    }
    ok &= fabs(pt[2].x_boundary - xmax) <= 1e-9;
    snprintf(res->how, sizeof res->how,
             "NUMERICAL (floating point, not a proof), on a stated sample of (2.1): on the lines y = 1.2, 3, 0 of Fig. 5 the "
             "left/right boundary of the rest starts by bisection on the outcome (GSL rk8pd, 1e-12; bracket 1e-10), against "
             "the turning point of a periodic brake orbit found independently by Newton on the flow and its variational "
             "equation (dyn_manifold.h); energies against the certified equilibria. The full study: foilx manifold, "
             "notes/dynamics.md (\"The separating curve of Fig. 5\")");
    if (ok)
    {
        res->verdict = AUDIT_AGREES;
        audit_appendf(res->detail, sizeof res->detail,
                      "The curve exists and is what the paper guessed, identified: it is the set of turning points (p = 0) of "
                      "periodic brake orbits, the Lyapunov orbits of the saddle x centre equilibria for U_s = %.9g < E < U_max = "
                      "%.9g and brake orbits symmetric under y -> -y above U_max; their union is a two-dimensional invariant "
                      "surface and the curve its trace on p = 0. Boundary and turning point agree to %.2g on y = 1.2 (Lyapunov "
                      "orbit, E = %.9g, T = %.6g) and y = 3 (symmetric orbit, E = %.9g, T = %.6g); on y = 0 the boundary is at "
                      "x = %.12g, the saddle x saddle equilibrium at %.12g. The motion on the curve is periodic (not "
                      "asymptotic) except at the equilibria on it (the maximum and both saddles) and at the two points with "
                      "E = U_max, which tend to the maximum. Measured over the window of Fig. 5 by foilx manifold: largest "
                      "distance 4.6e-11 on 24 of 27 lines.",
                      Us, Umax, dmax, pt[0].E, pt[0].T, pt[1].E, pt[1].T, pt[2].x_boundary, xmax);
    }
    else
    {
        res->verdict = AUDIT_UNDECIDED;
        audit_appendf(res->detail, sizeof res->detail,
                      "The numerical identification did not reproduce on the sample (kinds %d, %d; distances %.3g, %.3g; y = 0 "
                      "boundary %.12g vs %.12g).", pt[0].kind, pt[1].kind, pt[0].dist, pt[1].dist, pt[2].x_boundary, xmax);
    }
    poly_equilibria_clear(eq);
    foilx_params_clear(p);
    return 0;
}
