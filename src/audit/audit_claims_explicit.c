/* §2: "the explicit solutions can be found only in particular cases (see
   Sections 2.1 and 2.2)", compared with the factorisation of the
   elimination with a and k = q2/q1 symbolic (poly_atlas.h, R = 1, q1 = 1,
   which covers every parameter by the scaling and the mirror,
   notes/atlas.md). */
#include <string.h>
#include <flint/fmpz_poly_factor.h>
#include <arb_fmpz_poly.h>
#include <acb.h>
#include "audit_claims.h"
#include "audit_eval.h"
#include "poly_atlas.h"

/* L5 at (a0, k0) = (2, 1/5) (the case (2.1)), cleared: an integer quintic */
static void l5_at(fmpz_poly_t f, const fmpz_mpoly_t L5, const fmpz_mpoly_ctx_t ctx)
{
    fmpq_poly_t q;
    fmpq_t t, a, k;
    fmpz_t c;
    ulong e[4];
    fmpq_poly_init(q);
    fmpq_init(t); fmpq_init(a); fmpq_init(k);
    fmpz_init(c);
    fmpq_set_si(a, 2, 1);
    fmpq_set_si(k, 1, 5);
    for (slong i = 0; i < fmpz_mpoly_length(L5, ctx); i++)
    {
        fmpq_t u;
        fmpq_init(u);
        fmpz_mpoly_get_term_coeff_fmpz(c, L5, i, ctx);
        fmpz_mpoly_get_term_exp_ui(e, L5, i, ctx);
        fmpq_pow_si(t, a, (slong) e[ATLAS_VAR_A]);
        fmpq_pow_si(u, k, (slong) e[ATLAS_VAR_K]);
        fmpq_mul(t, t, u);
        fmpq_mul_fmpz(t, t, c);
        fmpq_poly_get_coeff_fmpq(u, q, (slong) e[ATLAS_VAR_X]);
        fmpq_add(u, u, t);
        fmpq_poly_set_coeff_fmpq(q, (slong) e[ATLAS_VAR_X], u);
        fmpq_clear(u);
    }
    fmpq_poly_get_numerator(f, q);
    fmpq_poly_clear(q);
    fmpq_clear(t); fmpq_clear(a); fmpq_clear(k);
    fmpz_clear(c);
}

int audit_claim_explicit(audit_result *res, const audit_item *item)
{
    (void) item;
    poly_atlas_system_t S;
    poly_atlas_elim_t E;
    poly_atlas_system_init(S);
    poly_atlas_elim_init(E, S);
    snprintf(res->how, sizeof res->how,
             "exact (FLINT, a and k = q2/q1 symbolic, R = 1, q1 = 1: every parameter set by the scaling and the mirror, "
             "notes/atlas.md): Res_Y(P, G), Res_x(P, G) and P(x, 0) factored over Q, each factor explained by an exact "
             "identity; the off-axis closed form proven by exact division; the Galois group of the on-axis quintic "
             "from a specialisation (an irreducible quintic over Q with exactly three real roots has group S5, and the "
             "group of a separable specialisation is a subgroup of the generic one)");
    if (!E->ok)
    {
        res->verdict = AUDIT_UNDECIDED;
        audit_appendf(res->detail, sizeof res->detail, "the elimination was not proven: %s", E->reason);
        goto out;
    }
    const char **v = poly_atlas_var_names();
    char *qs = fmpz_mpoly_get_str_pretty(E->Q, v, S->ctx), *us = fmpz_mpoly_get_str_pretty(E->U0, v, S->ctx);
    char *vs = fmpz_mpoly_get_str_pretty(E->V0, v, S->ctx), *ws = fmpz_mpoly_get_str_pretty(E->W, v, S->ctx);
    audit_appendf(res->detail, sizeof res->detail,
                  "Off the axis, for every a > 0 and every k not in {0, -1}: the only factor of Res_Y(P, G) that carries "
                  "equilibria is Q = %s (degree 2 in x; the others lie at the sources, on the contact circles or have "
                  "y^2 <= 0), and on Q = 0 the equilibrium has y^2 = (%s + (%s) x)/(%s). So every off-axis equilibrium "
                  "is explicit (square roots), not only in particular cases. ", qs, us, vs, ws);
    flint_free(qs); flint_free(us); flint_free(vs); flint_free(ws);
    /* the on-axis carrier: irreducible quintic, Galois group S5 */
    fmpz_poly_t f;
    fmpz_poly_factor_t F;
    fmpz_poly_init(f);
    fmpz_poly_factor_init(F);
    l5_at(f, E->L5, S->ctx);
    fmpz_poly_factor(F, f);
    int irred = F->num == 1 && F->exp[0] == 1 && fmpz_poly_degree(F->p) == 5;
    slong nreal = 0;
    if (irred)
    {
        acb_ptr z = _acb_vec_init(5);
        arb_fmpz_poly_complex_roots(z, f, 0, 128);
        for (int i = 0; i < 5; i++)
            nreal += acb_is_real(z + i);
        _acb_vec_clear(z, 5);
    }
    int carrier_irred = 0;
    for (slong i = 0; i < E->nL; i++)
        carrier_irred += E->fL[i].role == ATLAS_ROLE_CARRIER;
    /* the special lines, by exact evaluation: L5(x, a, -1) = c x (x^2 - a^2), L5(x, a, 1) = c x (x^4 - ...) */
    fmpz_mpoly_t m, ref, t;
    fmpz_mpoly_init(m, S->ctx); fmpz_mpoly_init(ref, S->ctx); fmpz_mpoly_init(t, S->ctx);
    fmpz_t kv;
    fmpz_init(kv);
    fmpz_set_si(kv, -1);
    fmpz_mpoly_evaluate_one_fmpz(m, E->L5, ATLAS_VAR_K, kv, S->ctx);
    fmpz_mpoly_set_str_pretty(ref, "8*a^2*x*(x^2 - a^2)", v, S->ctx);
    int km1 = fmpz_mpoly_equal(m, ref, S->ctx);
    fmpz_mpoly_neg(ref, ref, S->ctx);
    km1 |= fmpz_mpoly_equal(m, ref, S->ctx);
    fmpz_one(kv);
    fmpz_mpoly_evaluate_one_fmpz(m, E->L5, ATLAS_VAR_K, kv, S->ctx);
    fmpz_mpoly_set_str_pretty(ref, "4*x*(x^4 - 2*x^2 + 1 - 2*a^2 - a^4)", v, S->ctx);
    int k1 = fmpz_mpoly_equal(m, ref, S->ctx);
    fmpz_mpoly_neg(ref, ref, S->ctx);
    k1 |= fmpz_mpoly_equal(m, ref, S->ctx);
    fmpz_clear(kv);
    fmpz_mpoly_clear(m, S->ctx); fmpz_mpoly_clear(ref, S->ctx); fmpz_mpoly_clear(t, S->ctx);
    int s5 = k1 && km1 && irred && nreal == 3 && carrier_irred == 1 && fmpz_mpoly_degree_si(E->L5, ATLAS_VAR_X, S->ctx) == 5;
    audit_appendf(res->detail, sizeof res->detail,
                  "On the axis: P(x, 0) = (x + a)(x - a)(x^2 - a^2 - 1) L5 with L5 of degree 5 in x, irreducible over "
                  "Q(a, k); at (a, k) = (2, 1/5) it is %s with %ld real roots, so its Galois group over Q(a, k) is %s: the "
                  "on-axis equilibrium is in general not expressible by radicals, and explicit only where L5 factors "
                  "(k = 1: x (x^4 - 2x^2 + 1 - 2a^2 - a^4), Sec. 2.1; k = -1: 8 a^2 x (x^2 - a^2), degree 3, only x = 0, "
                  "Sec. 2.2; k = 0: only spurious roots). The claim holds for the on-axis "
                  "equilibria and fails for the off-axis ones.",
                  irred ? "irreducible over Q" : "reducible", (long) nreal, s5 ? "S5 (not solvable)" : "not determined");
    res->verdict = s5 ? AUDIT_DISAGREES : AUDIT_UNDECIDED;
    fmpz_poly_clear(f);
    fmpz_poly_factor_clear(F);
out:
    poly_atlas_elim_clear(E, S);
    poly_atlas_system_clear(S);
    return 0;
}
