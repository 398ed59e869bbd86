/* Claims of §3, the dipole limit: the cubic of the fixed points derived
   from (3.3), its one real and positive root, no fixed point at k = 0, and
   the instability (cross-checked against the dipole module). */
#include <stdio.h>
#include <stdlib.h>
#include <arb_poly.h>
#include "audit_claims.h"
#include "audit_claims_internal.h"
#include "audit_eval.h"
#include "dipole.h"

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

/* Whether the s-cubic f derived here, made monic at M = R = rho = m = 1,
   mu = 1 + pi and k = kq (pi as a ball), overlaps the dipole module's
   dipole_arb_scubic coefficient by coefficient. */
static int scubic_overlaps(const fmpq_mpoly_t f, const dipole_t D, const fmpq_t kq, slong prec)
{
    int coeffs = 1;
    fmpq_mpoly_t c;
    fmpq_mpoly_init(c, CTX);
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
    fmpq_mpoly_clear(c, CTX);
    return coeffs;
}

int audit_claim_dipole_unstable(audit_result *res, const audit_item *item)
{
    (void) item;
    char err[256] = "";
    /* p_r' = k^2 f(s) / (mu r^3 s^3), f the monic cubic of (3.5), s = r^2 - R^2 */
    int st = audit_identity("at(-diff(Hpd, r), pphi, k)",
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
        fmpq_mpoly_t f;
        fmpq_mpoly_init(f, CTX);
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
            if (!scubic_overlaps(f, D, kq, prec)) coeffs = 0;
        }
        audit_appendf(res->detail, sizeof res->detail,
                      " Cross-check with the dipole module (src/dipole.h, an independent derivation) at (3.6), k = 1/2, 1, 2: "
                      "%d of %d certified saddles (dipole_arb_orbit); the cubic (3.5) derived here %s its dipole_arb_scubic.",
                      saddles, tried, coeffs && ok ? "overlaps" : "does NOT overlap");
        fmpq_mpoly_clear(f, CTX);
        dipole_clear(D);
        fmpq_clear(one); fmpq_clear(kq);
    }
    return 0;
}
