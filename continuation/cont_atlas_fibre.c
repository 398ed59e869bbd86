/* The event curves in (a, k) from the elimination, and the fibre of the
   decomposition over a rational k: the sections (positive real roots in a of
   the curves at that k, isolated), the cells between them, certified counts
   at rational witnesses, and the location of a rational a among them. */
#include <string.h>
#include <flint/fmpz_poly_factor.h>
#include <flint/fmpq_poly.h>
#include <arb_fmpz_poly.h>
#include <acb.h>
#include "cont_atlas.h"
#include "poly_equilibria.h"
#include "output.h"

static void add_curve(atlas_t A, const fmpz_mpoly_t f, const char *name, const char *what)
{
    if (A->ncurves >= ATLAS_MAX_CURVES || fmpz_mpoly_is_zero(f, A->S->ctx))
    {
        A->ok = 0;
        snprintf(A->reason, sizeof A->reason, "curve %s vanishes identically or too many curves", name);
        return;
    }
    atlas_curve_struct *c = A->curve + A->ncurves++;
    fmpz_mpoly_init(c->f, A->S->ctx);
    fmpz_mpoly_set(c->f, f, A->S->ctx);
    snprintf(c->name, sizeof c->name, "%s", name);
    snprintf(c->what, sizeof c->what, "%s", what);
}

void atlas_init(atlas_t A)
{
    double t0 = foilx_wall_seconds();
    memset(A, 0, sizeof *A);
    A->S = flint_malloc(sizeof(poly_atlas_system_struct));
    A->E = flint_malloc(sizeof(poly_atlas_elim_struct));
    poly_atlas_system_init(A->S);
    poly_atlas_elim_init(A->E, A->S);
    A->ok = A->E->ok;
    if (!A->ok)
    {
        snprintf(A->reason, sizeof A->reason, "elimination: %.180s", A->E->reason);
        A->seconds = foilx_wall_seconds() - t0;
        return;
    }
    const fmpz_mpoly_ctx_struct *ctx = A->S->ctx;
    const poly_atlas_elim_struct *E = A->E;
    fmpz_mpoly_t x, a, one, t, u, Ycl;
    fmpz_mpoly_init(x, ctx); fmpz_mpoly_init(a, ctx); fmpz_mpoly_init(one, ctx);
    fmpz_mpoly_init(t, ctx); fmpz_mpoly_init(u, ctx); fmpz_mpoly_init(Ycl, ctx);
    fmpz_mpoly_gen(x, ATLAS_VAR_X, ctx);
    fmpz_mpoly_gen(a, ATLAS_VAR_A, ctx);
    fmpz_mpoly_one(one, ctx);
    /* off the axis */
    fmpz_mpoly_discriminant(t, E->Q, ATLAS_VAR_X, ctx);
    add_curve(A, t, "fold", "two off-axis pairs merge (disc_x Q = 0)");
    fmpz_mpoly_mul(Ycl, E->V0, x, ctx);
    fmpz_mpoly_add(Ycl, Ycl, E->U0, ctx);
    fmpz_mpoly_resultant(t, E->Q, Ycl, ATLAS_VAR_X, ctx);
    add_curve(A, t, "pitchfork-y", "an off-axis pair arrives on y = 0 (y^2 = 0 on Q = 0)");
    for (int s = -1; s <= 1; s += 2)
    {
        /* (x - s a)^2 W + (U0 + V0 x) - W = 0 on Q = 0: on a contact circle */
        fmpz_mpoly_scalar_mul_si(u, a, s, ctx);
        fmpz_mpoly_sub(u, x, u, ctx);
        fmpz_mpoly_mul(u, u, u, ctx);
        fmpz_mpoly_mul(u, u, E->W, ctx);
        fmpz_mpoly_add(u, u, Ycl, ctx);
        fmpz_mpoly_sub(u, u, E->W, ctx);
        fmpz_mpoly_resultant(t, E->Q, u, ATLAS_VAR_X, ctx);
        add_curve(A, t, s > 0 ? "contact-right" : "contact-left",
                  s > 0 ? "an off-axis pair meets the right contact circle" : "an off-axis pair meets the left contact circle");
    }
    for (slong i = 0; i < E->nS; i++)
        if (fmpz_mpoly_degree_si(E->fS[i].f, ATLAS_VAR_X, ctx) == 1)
        {
            fmpz_mpoly_resultant(t, E->Q, E->fS[i].f, ATLAS_VAR_X, ctx);
            add_curve(A, t, "meets-spurious", "a root of Q meets a spurious abscissa of Res_Y(P, G)");
        }
    fmpz_mpoly_set(t, E->W, ctx);
    add_curve(A, t, "W", "the closed form's denominator (k = 0, +-1 only)");
    /* on the axis */
    fmpz_mpoly_discriminant(t, E->L5, ATLAS_VAR_X, ctx);
    add_curve(A, t, "fold-axis", "two on-axis equilibria merge (disc_x L5 = 0)");
    for (int s = 0; s < 4; s++)
    {
        fmpz_mpoly_t img[4];
        fmpz_mpoly_struct *pi[4];
        for (int j = 0; j < 4; j++)
        {
            fmpz_mpoly_init(img[j], ctx);
            fmpz_mpoly_gen(img[j], j, ctx);
            pi[j] = img[j];
        }
        fmpz_mpoly_scalar_mul_si(img[0], a, s & 1 ? -1 : 1, ctx);
        if (s & 2)
            fmpz_mpoly_sub(img[0], img[0], one, ctx);
        else
            fmpz_mpoly_add(img[0], img[0], one, ctx);
        fmpz_mpoly_compose_fmpz_mpoly(t, E->L5, pi, ctx, ctx);
        for (int j = 0; j < 4; j++)
            fmpz_mpoly_clear(img[j], ctx);
        add_curve(A, t, "contact-axis", "an on-axis equilibrium meets a contact circle (L5(+-a +-1) = 0)");
    }
    for (slong i = 0; i < E->nL; i++)
        if (E->fL[i].role != ATLAS_ROLE_CARRIER && fmpz_mpoly_degree_si(E->fL[i].f, ATLAS_VAR_X, ctx) >= 1)
        {
            fmpz_mpoly_resultant(t, E->L5, E->fL[i].f, ATLAS_VAR_X, ctx);
            add_curve(A, t, "meets-spurious-axis", "an on-axis root meets a source or a root of N3");
        }
    /* leading coefficients: escape to infinity (in x) */
    slong vx = ATLAS_VAR_X;
    ulong e2 = 2, e5 = 5;
    fmpz_mpoly_get_coeff_vars_ui(t, E->Q, &vx, &e2, 1, ctx);
    add_curve(A, t, "infinity", "an off-axis equilibrium escapes to infinity (lc_x Q = 0)");
    fmpz_mpoly_get_coeff_vars_ui(t, E->L5, &vx, &e5, 1, ctx);
    add_curve(A, t, "infinity-axis", "an on-axis equilibrium escapes to infinity (lc_x L5 = 0)");
    fmpz_mpoly_clear(x, ctx); fmpz_mpoly_clear(a, ctx); fmpz_mpoly_clear(one, ctx);
    fmpz_mpoly_clear(t, ctx); fmpz_mpoly_clear(u, ctx); fmpz_mpoly_clear(Ycl, ctx);
    A->seconds = foilx_wall_seconds() - t0;
}

void atlas_clear(atlas_t A)
{
    for (slong i = 0; i < A->ncurves; i++)
        fmpz_mpoly_clear(A->curve[i].f, A->S->ctx);
    poly_atlas_elim_clear(A->E, A->S);
    poly_atlas_system_clear(A->S);
    flint_free(A->E);
    flint_free(A->S);
}

/* f with the variable fix set to v, as an integer polynomial (numerator) in
   the variable var */
void atlas_poly_at(fmpz_poly_t r, const fmpz_mpoly_t f, int fix, const fmpq_t v, int var,
                   const fmpz_mpoly_ctx_t ctx)
{
    fmpq_poly_t q;
    fmpq_t t, u;
    fmpz_t c;
    ulong e[4];
    fmpq_poly_init(q);
    fmpq_init(t); fmpq_init(u);
    fmpz_init(c);
    for (slong i = 0; i < fmpz_mpoly_length(f, ctx); i++)
    {
        fmpz_mpoly_get_term_coeff_fmpz(c, f, i, ctx);
        fmpz_mpoly_get_term_exp_ui(e, f, i, ctx);
        fmpq_pow_si(t, v, (slong) e[fix]);
        fmpq_mul_fmpz(t, t, c);
        fmpq_poly_get_coeff_fmpq(u, q, (slong) e[var]);
        fmpq_add(u, u, t);
        fmpq_poly_set_coeff_fmpq(q, (slong) e[var], u);
    }
    fmpq_poly_get_numerator(r, q);
    fmpq_poly_clear(q);
    fmpq_clear(t); fmpq_clear(u);
    fmpz_clear(c);
}

/* f(a, k0) as an integer polynomial in a */
void atlas_poly_at_k(fmpz_poly_t r, const fmpz_mpoly_t f, const fmpq_t k0, const fmpz_mpoly_ctx_t ctx)
{
    atlas_poly_at(r, f, ATLAS_VAR_K, k0, ATLAS_VAR_A, ctx);
}

static int cmp_sec(const void *x, const void *y)
{
    const atlas_section_struct *s = x, *t = y;
    return arf_cmp(arb_midref(s->value), arb_midref(t->value));
}

/* the simplest rational in the middle half of the gap (l, u); u NULL: the gap
   (l, infinity), whose "middle half" is taken as (l + d/4, l + 3d/4), d = max(l, 1) */
void atlas_gap_witness(fmpq_t w, const fmpq_t l, const fmpq_t u)
{
    fmpq_t lo, hi, d;
    fmpq_init(lo); fmpq_init(hi); fmpq_init(d);
    if (u != NULL)
        fmpq_sub(d, u, l);
    else
    {
        fmpq_set(d, l);
        if (fmpq_cmp_si(d, 1) < 0)
            fmpq_one(d);
    }
    fmpq_div_2exp(d, d, 2);
    fmpq_add(lo, l, d);
    fmpq_mul_2exp(d, d, 1);
    fmpq_add(hi, lo, d);
    fmpq_simplest_between(w, lo, hi);
    fmpq_clear(lo); fmpq_clear(hi); fmpq_clear(d);
}

int atlas_fibre_init(atlas_fibre_t Fb, const atlas_t A, const fmpq_t k0)
{
    const fmpz_mpoly_ctx_struct *ctx = A->S->ctx;
    memset(Fb, 0, sizeof *Fb);
    fmpq_init(Fb->k);
    fmpq_set(Fb->k, k0);
    Fb->status = ATLAS_UNDECIDED;
    if (!A->ok)
    {
        snprintf(Fb->reason, sizeof Fb->reason, "the atlas was not derived: %.160s", A->reason);
        return Fb->status;
    }
    if (fmpq_is_zero(k0) || fmpq_is_one(k0) || fmpq_cmp_si(k0, -1) == 0)
    {
        snprintf(Fb->reason, sizeof Fb->reason, "k in {0, -1, 1}: a special line (use the one-parameter table)");
        return Fb->status;
    }
    /* distinct irreducible factors of the curves at k0 */
    fmpz_poly_struct *fac = NULL;
    int *cur = NULL;
    slong nf = 0;
    fmpz_poly_t f;
    fmpz_poly_factor_t F;
    fmpz_poly_init(f);
    fmpz_poly_factor_init(F);
    for (slong i = 0; i < A->ncurves; i++)
    {
        atlas_poly_at_k(f, A->curve[i].f, k0, ctx);
        if (fmpz_poly_is_zero(f))
        {
            snprintf(Fb->reason, sizeof Fb->reason, "curve %s contains the line k = k0", A->curve[i].name);
            goto fail;
        }
        if (fmpz_poly_degree(f) < 1)
            continue;
        fmpz_poly_factor(F, f);
        for (slong j = 0; j < F->num; j++)
        {
            fmpz_poly_struct *g = F->p + j;
            if (fmpz_sgn(fmpz_poly_lead(g)) < 0)
                fmpz_poly_neg(g, g);
            slong m;
            for (m = 0; m < nf; m++)
                if (fmpz_poly_equal(fac + m, g))
                    break;
            if (m < nf)
                continue;
            fac = flint_realloc(fac, (nf + 1) * sizeof(fmpz_poly_struct));
            cur = flint_realloc(cur, (nf + 1) * sizeof(int));
            fmpz_poly_init(fac + nf);
            fmpz_poly_set(fac + nf, g);
            cur[nf++] = (int) i;
        }
    }
    /* positive real roots, pairwise disjoint */
    for (slong prec = 128; ; prec *= 2)
    {
        for (slong i = 0; i < Fb->nsec; i++)
        {
            fmpz_poly_clear(Fb->sec[i].poly);
            arb_clear(Fb->sec[i].value);
        }
        Fb->nsec = 0;
        int und = 0;
        for (slong m = 0; m < nf; m++)
        {
            slong d = fmpz_poly_degree(fac + m);
            acb_ptr z = _acb_vec_init(d);
            arb_fmpz_poly_complex_roots(z, fac + m, 0, prec);
            for (slong j = 0; j < d; j++)
            {
                if (!acb_is_real(z + j))
                    continue;
                arb_srcptr r = acb_realref(z + j);
                if (d == 1 && fmpz_is_zero(fac[m].coeffs))
                    continue;   /* a = 0 */
                if (arb_is_negative(r))
                    continue;
                if (!arb_is_positive(r))
                {
                    und = 1;
                    continue;
                }
                Fb->sec = flint_realloc(Fb->sec, (Fb->nsec + 1) * sizeof(atlas_section_struct));
                atlas_section_struct *s = Fb->sec + Fb->nsec++;
                fmpz_poly_init(s->poly);
                fmpz_poly_set(s->poly, fac + m);
                arb_init(s->value);
                arb_set(s->value, r);
                s->curve = cur[m];
            }
            _acb_vec_clear(z, d);
        }
        if (Fb->nsec > 1)
            qsort(Fb->sec, Fb->nsec, sizeof(atlas_section_struct), cmp_sec);
        for (slong i = 0; i + 1 < Fb->nsec; i++)
            if (arb_overlaps(Fb->sec[i].value, Fb->sec[i + 1].value))
                und = 1;
        if (!und)
            break;
        if (prec >= 8192)
        {
            snprintf(Fb->reason, sizeof Fb->reason, "sections not separated at %ld bits", (long) prec);
            goto fail;
        }
    }
    /* cells and witnesses: the simplest rational in the middle half of each gap */
    Fb->ncell = Fb->nsec + 1;
    Fb->witness = _fmpq_vec_init(Fb->ncell);
    Fb->count = flint_calloc(Fb->ncell, sizeof(atlas_count_struct));
    Fb->count_done = flint_calloc(Fb->ncell, sizeof(int));
    for (slong i = 0; i < Fb->ncell; i++)
    {
        fmpq_t l, u;
        arf_t b;
        fmpq_init(l); fmpq_init(u);
        arf_init(b);
        if (i > 0)
        {
            arb_get_ubound_arf(b, Fb->sec[i - 1].value, 128);
            arf_get_fmpq(l, b);
        }
        if (i < Fb->nsec)
        {
            arb_get_lbound_arf(b, Fb->sec[i].value, 128);
            arf_get_fmpq(u, b);
        }
        atlas_gap_witness(Fb->witness + i, l, i < Fb->nsec ? u : NULL);
        fmpq_clear(l); fmpq_clear(u);
        arf_clear(b);
    }
    Fb->status = ATLAS_OK;
fail:
    for (slong m = 0; m < nf; m++)
        fmpz_poly_clear(fac + m);
    flint_free(fac);
    flint_free(cur);
    fmpz_poly_clear(f);
    fmpz_poly_factor_clear(F);
    return Fb->status;
}

void atlas_fibre_clear(atlas_fibre_t Fb)
{
    for (slong i = 0; i < Fb->nsec; i++)
    {
        fmpz_poly_clear(Fb->sec[i].poly);
        arb_clear(Fb->sec[i].value);
    }
    flint_free(Fb->sec);
    if (Fb->witness != NULL)
        _fmpq_vec_clear(Fb->witness, Fb->ncell);
    flint_free(Fb->count);
    flint_free(Fb->count_done);
    flint_free(Fb->scount);
    fmpq_clear(Fb->k);
}

/* the core's certified enumeration at (a, k) as an atlas count */
int atlas_core_count(atlas_count_struct *c, const fmpq_t a, const fmpq_t k)
{
    foilx_params_t p;
    poly_equilibria_t R;
    poly_equilibria_opts_t o;
    foilx_params_init(p);
    fmpq_set(p->a, a);
    fmpq_one(p->q1);
    fmpq_set(p->q2, k);
    poly_equilibria_opts_init(o);
    o->digits = 8;
    poly_equilibria_init(R);
    poly_equilibria_solve(R, p, o);
    memset(c, 0, sizeof *c);
    for (slong i = 0; i < R->n; i++)
    {
        if (R->eq[i].on_axis)
            c->n_axis++;
        else
            c->n_off++;
        poly_potential_type t = R->eq[i].potential_type;
        c->n_max += t == POTENTIAL_MAXIMUM;
        c->n_min += t == POTENTIAL_MINIMUM;
        c->n_saddle += t == POTENTIAL_SADDLE;
        c->n_type_undecided += t != POTENTIAL_MAXIMUM && t != POTENTIAL_MINIMUM && t != POTENTIAL_SADDLE;
    }
    c->status = R->status == POLY_CERTIFIED ? ATLAS_OK : ATLAS_UNDECIDED;
    snprintf(c->reason, sizeof c->reason, "%.190s", R->status == POLY_CERTIFIED ? "core enumeration" : R->reason);
    poly_equilibria_clear(R);
    foilx_params_clear(p);
    return c->status;
}

const atlas_count_struct *atlas_fibre_cell_count(atlas_fibre_t Fb, const atlas_t A, slong i)
{
    if (!Fb->count_done[i])
    {
        if (atlas_count_closed(Fb->count + i, A->S, A->E, Fb->witness + i, Fb->k) != ATLAS_OK)
            atlas_core_count(Fb->count + i, Fb->witness + i, Fb->k);
        Fb->count_done[i] = 1;
    }
    return Fb->count + i;
}

slong atlas_fibre_locate(const atlas_fibre_t Fb, const fmpq_t a0)
{
    arb_t b;
    fmpz_t num;
    fmpq_poly_t q;
    arb_init(b);
    fmpz_init(num);
    fmpq_poly_init(q);
    slong cell = 0;
    for (slong j = 0; j < Fb->nsec; j++)
    {
        const atlas_section_struct *s = Fb->sec + j;
        fmpq_t v;
        fmpq_init(v);
        fmpq_poly_set_fmpz_poly(q, s->poly);
        fmpq_poly_evaluate_fmpq(v, q, a0);
        int zero = fmpq_is_zero(v);
        fmpq_clear(v);
        /* compare a0 with the root: refine its ball until it excludes a0 */
        slong d = fmpz_poly_degree(s->poly);
        arb_set(b, s->value);
        arb_t aa;
        arb_init(aa);
        arb_set_fmpq(aa, a0, 256);
        for (slong prec = 256; arb_contains(b, aa) && prec <= 65536; prec *= 2)
        {
            if (zero)
                break;
            acb_ptr z = _acb_vec_init(d);
            arb_fmpz_poly_complex_roots(z, s->poly, 0, prec);
            arb_set_fmpq(aa, a0, prec);
            for (slong m = 0; m < d; m++)
                if (acb_is_real(z + m) && arb_overlaps(acb_realref(z + m), s->value))
                    arb_set(b, acb_realref(z + m));
            _acb_vec_clear(z, d);
        }
        int on = zero && arb_contains(b, aa);
        int above = !on && arb_lt(b, aa);
        arb_clear(aa);
        if (on)
        {
            cell = -1 - j;
            break;
        }
        if (above)
            cell = j + 1;
        else
            break;
    }
    arb_clear(b);
    fmpz_clear(num);
    fmpq_poly_clear(q);
    return cell;
}
