/* The certified table: critical values of a (isolated real roots of the
   irreducible factors of the critical polynomials), cells between them, a
   certified count at a rational witness of each cell; and, for q1 = q2, the
   proof that every equilibrium lies on an axis. */
#include <string.h>
#include <flint/fmpz_poly_factor.h>
#include <flint/fmpq_poly.h>
#include <flint/fmpq_mpoly_factor.h>
#include <arb_fmpz_poly.h>
#include <acb.h>
#include <calcium/qqbar.h>
#include <calcium/fexpr.h>
#include "cont_bif.h"
#include "output.h"

void bif_opts_init(bif_opts_t o)
{
    fmpq_init(o->lo);
    fmpq_init(o->hi);
    fmpq_set_si(o->hi, 5, 1);
    o->hi_inf = 1;
    o->prec = 128;
}

void bif_opts_clear(bif_opts_t o)
{
    fmpq_clear(o->lo);
    fmpq_clear(o->hi);
}

void bif_table_init(bif_table_t T)
{
    memset(T, 0, sizeof *T);
    fmpq_init(T->lo);
    fmpq_init(T->hi);
    fmpq_init(T->root_bound);
}

void bif_table_clear(bif_table_t T)
{
    for (slong i = 0; i < T->ncrit; i++)
    {
        fmpz_poly_clear(T->crit[i].poly);
        arb_clear(T->crit[i].value);
        fmpq_clear(T->crit[i].lo);
        fmpq_clear(T->crit[i].hi);
    }
    for (slong i = 0; i < T->ncell; i++)
        fmpq_clear(T->cell[i].witness);
    flint_free(T->crit);
    flint_free(T->cell);
    fmpq_clear(T->lo);
    fmpq_clear(T->hi);
    fmpq_clear(T->root_bound);
    memset(T, 0, sizeof *T);
    fmpq_init(T->lo);
    fmpq_init(T->hi);
    fmpq_init(T->root_bound);
}

void bif_root_bound(fmpq_t B, const fmpz_poly_t f)
{
    slong n = fmpz_poly_degree(f);
    arb_t t, u, m;
    arf_t ub;
    arb_init(t); arb_init(u); arb_init(m);
    arf_init(ub);
    arb_zero(m);
    for (slong k = 1; k <= n; k++)
    {
        if (fmpz_is_zero(f->coeffs + n - k))
            continue;
        arb_set_fmpz(t, f->coeffs + n - k);
        arb_abs(t, t);
        arb_set_fmpz(u, f->coeffs + n);
        arb_abs(u, u);
        if (k == n)
            arb_mul_2exp_si(u, u, 1);
        arb_div(t, t, u, 64);
        arb_root_ui(t, t, (ulong) k, 64);
        arb_max(m, m, t, 64);
    }
    arb_mul_2exp_si(m, m, 1);
    arb_get_ubound_arf(ub, m, 64);
    arf_get_fmpq(B, ub);
    /* a short rational above it: the simplest in [B, 17 B / 16] */
    fmpq_t u2;
    fmpq_init(u2);
    fmpq_mul_si(u2, B, 17);
    fmpq_div_2exp(u2, u2, 4);
    if (fmpq_sgn(B) > 0)
        fmpq_simplest_between(B, B, u2);
    fmpq_clear(u2);
    arb_clear(t); arb_clear(u); arb_clear(m);
    arf_clear(ub);
}

int bif_table_value_changes(const bif_table_t T, slong i)
{
    const bif_count_struct *l = &T->cell[i].count, *r = &T->cell[i + 1].count;
    return l->status != BIF_OK || r->status != BIF_OK || l->n_axis != r->n_axis || l->n_off != r->n_off
           || l->n_saddle != r->n_saddle || l->n_max != r->n_max || l->n_min != r->n_min
           || l->n_type_undecided != r->n_type_undecided;
}

slong bif_table_critical_doubles(double *v, slong nmax, const bif_table_t T)
{
    slong n = 0;
    for (slong i = 0; i < T->ncrit && n < nmax; i++)
        v[n++] = arf_get_d(arb_midref(T->crit[i].value), ARF_RND_NEAR);
    return n;
}

/* ---- the sign of a univariate polynomial on a > 0 ---- */

/* 1: c(a) >= 0 for all a > 0 (strict: > 0), -1: <= 0 (< 0), 0: undecided.
   Irreducible factors without positive real roots have constant sign
   there; factors with positive roots must occur to an even power. */
static int sign_on_positive(const fmpz_poly_t c, int *strict)
{
    fmpz_poly_factor_t F;
    fmpz_t v;
    int sgn = 1;
    *strict = 1;
    if (fmpz_poly_is_zero(c))
        return 0;
    fmpz_poly_factor_init(F);
    fmpz_init(v);
    fmpz_poly_factor(F, c);
    sgn = fmpz_sgn(&F->c);
    for (slong i = 0; i < F->num && sgn != 0; i++)
    {
        const fmpz_poly_struct *f = F->p + i;
        slong n = fmpz_poly_degree(f), npos = 0;
        acb_ptr z = _acb_vec_init(n);
        arb_fmpz_poly_complex_roots(z, f, 0, 64);
        for (slong k = 0; k < n; k++)
            if (acb_is_real(z + k) && !arb_is_negative(acb_realref(z + k)))
            {
                if (fmpz_poly_degree(f) == 1 && fmpz_is_zero(f->coeffs))
                    continue;   /* the factor a itself: its root 0 is not in a > 0 */
                npos++;
            }
        _acb_vec_clear(z, n);
        if (npos > 0)
        {
            if (F->exp[i] % 2)
                sgn = 0;
            *strict = 0;
            continue;
        }
        fmpz_one(v);
        fmpz_poly_evaluate_fmpz(v, f, v);
        if (F->exp[i] % 2)
            sgn *= fmpz_sgn(v);
    }
    fmpz_poly_factor_clear(F);
    fmpz_clear(v);
    return sgn;
}

int bif_claim_axes(char *text, size_t len, const bif_system_t S)
{
    if (!S->ok)
    {
        snprintf(text, len, "not checked: the system was not derived (refused input or a failed check)");
        return 0;
    }
    const fmpq_mpoly_ctx_struct *ctx = S->ctx;
    fmpq_mpoly_t x, Pt, Gt, Rs, C;
    fmpq_mpoly_factor_t F;
    int proven = 0;
    size_t used = 0;
    fmpq_mpoly_init(x, ctx); fmpq_mpoly_init(Pt, ctx); fmpq_mpoly_init(Gt, ctx);
    fmpq_mpoly_init(Rs, ctx); fmpq_mpoly_init(C, ctx);
    fmpq_mpoly_factor_init(F, ctx);
    fmpq_mpoly_gen(x, BIF_VAR_X, ctx);
    text[0] = '\0';
    if (!fmpq_equal(S->q1, S->q2))
    {
        snprintf(text, len, "not applicable (q1 != q2)");
        goto done;
    }
    /* P = x Pt: an equilibrium with x != 0 solves Pt = G = 0 */
    if (!fmpq_mpoly_divides(Pt, S->P, x, ctx))
    {
        snprintf(text, len, "undecided: P is not divisible by x");
        goto done;
    }
    /* eliminate x: Y = y^2 of such an equilibrium is a root of Res_x(Pt, G) */
    fmpq_mpoly_resultant(Rs, Pt, S->G, BIF_VAR_X, ctx);
    if (fmpq_mpoly_is_zero(Rs, ctx) || !fmpq_mpoly_factor(F, Rs, ctx))
    {
        snprintf(text, len, "undecided: Res_x(P/x, G) vanishes identically");
        goto done;
    }
    used += snprintf(text + used, len - used,
                     "proven for all a > 0: an equilibrium with x != 0 solves P/x = G = 0, so y^2 is a root of "
                     "Res_x(P/x, G) =");
    proven = 1;
    for (slong i = 0; i < F->num && proven; i++)
    {
        const fmpq_mpoly_struct *f = F->poly + i;
        char *s = fmpq_mpoly_get_str_pretty(f, (const char *[]) { "x", "Y", "a" }, ctx);
        if (used < len)
            used += snprintf(text + used, len - used, " (%s)^%ld", s, (long) fmpz_get_si(F->exp + i));
        flint_free(s);
        slong d = fmpq_mpoly_degree_si(f, BIF_VAR_Y, ctx);
        /* every coefficient in Y of one sign on a > 0, one of them strictly:
           then f(Y, a) != 0 for Y > 0, a > 0 */
        int sg = 0, any_strict = 0;
        for (slong k = 0; k <= d && proven; k++)
        {
            ulong e = (ulong) k;
            slong v = BIF_VAR_Y;
            fmpq_mpoly_get_coeff_vars_ui(C, f, &v, &e, 1, ctx);
            if (fmpq_mpoly_is_zero(C, ctx))
                continue;
            fmpq_poly_t q;
            fmpz_poly_t c;
            fmpq_poly_init(q); fmpz_poly_init(c);
            fmpq_mpoly_get_fmpq_poly(q, C, BIF_VAR_A, ctx);
            fmpq_poly_get_numerator(c, q);
            int strict, s1 = sign_on_positive(c, &strict);
            if (s1 == 0 || (sg != 0 && s1 != sg))
                proven = 0;
            sg = s1;
            any_strict |= strict;
            fmpq_poly_clear(q); fmpz_poly_clear(c);
        }
        if (!any_strict)
            proven = 0;
    }
    if (used < len)
        snprintf(text + used, len - used, proven ? "; each factor has coefficients in Y of one sign on a > 0 "
                                                   "(one strictly), so no root Y = y^2 > 0: every equilibrium "
                                                   "lies on x = 0 or y = 0."
                                                 : "; a factor may have a root y^2 > 0: undecided.");
done:
    fmpq_mpoly_factor_clear(F, ctx);
    fmpq_mpoly_clear(x, ctx); fmpq_mpoly_clear(Pt, ctx); fmpq_mpoly_clear(Gt, ctx);
    fmpq_mpoly_clear(Rs, ctx); fmpq_mpoly_clear(C, ctx);
    return proven;
}

/* ---- the table ---- */

typedef struct
{
    fmpz_poly_t f;
    char origin[BIF_ORIGIN_LEN];
}
ifactor_struct;

static void origin_add(char *dst, const char *label)
{
    if (strstr(dst, label) != NULL)
        return;
    size_t n = strlen(dst);
    if (n + strlen(label) + 3 < BIF_ORIGIN_LEN)
        snprintf(dst + n, BIF_ORIGIN_LEN - n, "%s%s", n ? "; " : "", label);
}

static void closed_form(char *buf, size_t len, const fmpz_poly_t f, const arb_t v)
{
    buf[0] = '\0';
    slong d = fmpz_poly_degree(f);
    if (d > 4)
        return;
    qqbar_ptr r = _qqbar_vec_init(d);
    qqbar_roots_fmpz_poly(r, f, 0);
    arb_t t;
    arb_init(t);
    for (slong i = 0; i < d; i++)
    {
        qqbar_get_arb(t, r + i, 128);
        if (arb_overlaps(t, v) && arb_is_finite(t))
        {
            fexpr_t e;
            fexpr_init(e);
            if (qqbar_get_fexpr_formula(e, r + i, QQBAR_FORMULA_ALL))
            {
                char *s = fexpr_get_str(e);
                snprintf(buf, len, "%s", s);
                flint_free(s);
            }
            fexpr_clear(e);
            break;
        }
    }
    arb_clear(t);
    _qqbar_vec_clear(r, d);
}

/* sign of x - y through fmpz (avoids a GCC 12 -O3 false -Wstringop-overread) */
static int q_cmp(const fmpq_t x, const fmpq_t y)
{
    fmpz_t s, t;
    fmpz_init(s); fmpz_init(t);
    fmpz_mul(s, fmpq_numref(x), fmpq_denref(y));
    fmpz_mul(t, fmpq_numref(y), fmpq_denref(x));
    int c = fmpz_cmp(s, t);
    fmpz_clear(s); fmpz_clear(t);
    return c;
}

static int cmp_crit(const void *a, const void *b)
{
    const bif_critical_struct *x = a, *y = b;
    return arf_cmp(arb_midref(x->value), arb_midref(y->value));
}

int bif_table_compute(bif_table_t T, const foilx_params_t p, const bif_opts_t o)
{
    double t0 = foilx_wall_seconds();
    bif_system_t S;
    fmpz_poly_struct *polys = NULL;
    char **labels = NULL;
    T->status = BIF_UNDECIDED;
    fmpq_set(T->lo, o->lo);
    fmpq_set(T->hi, o->hi);
    T->hi_inf = o->hi_inf;
    if (bif_params_check(T->reason, sizeof T->reason, p, o) != FOILX_PARAMS_OK)
    {
        T->status = BIF_ERROR;
        T->seconds = foilx_wall_seconds() - t0;
        return T->status;
    }
    bif_system_init(S, p);
    if (!S->ok)
    {
        snprintf(T->reason, sizeof T->reason, "an exact check of the derivation failed");
        bif_system_clear(S);
        return T->status;
    }
    slong np = bif_critical_polys(&polys, &labels, S, T->reason, sizeof T->reason);
    if (np < 0)
    {
        bif_system_clear(S);
        return T->status;
    }
    T->npolys = np;
    /* distinct irreducible factors with their origins */
    ifactor_struct *I = NULL;
    slong nI = 0;
    for (slong i = 0; i < np; i++)
    {
        fmpz_poly_factor_t F;
        fmpz_poly_factor_init(F);
        fmpz_poly_factor(F, polys + i);
        for (slong j = 0; j < F->num; j++)
        {
            fmpz_poly_struct *f = F->p + j;
            if (fmpz_sgn(fmpz_poly_lead(f)) < 0)
                fmpz_poly_neg(f, f);
            slong k;
            for (k = 0; k < nI; k++)
                if (fmpz_poly_equal(I[k].f, f))
                    break;
            if (k == nI)
            {
                I = flint_realloc(I, (nI + 1) * sizeof(ifactor_struct));
                fmpz_poly_init(I[nI].f);
                fmpz_poly_set(I[nI].f, f);
                I[nI].origin[0] = '\0';
                nI++;
            }
            origin_add(I[k].origin, labels[i]);
        }
        fmpz_poly_factor_clear(F);
    }
    bif_critical_polys_free(polys, labels, np);

    /* real roots in (lo, hi), pairwise disjoint balls */
    for (slong prec = o->prec; ; prec *= 2)
    {
        for (slong i = 0; i < T->ncrit; i++)
        {
            fmpz_poly_clear(T->crit[i].poly);
            arb_clear(T->crit[i].value);
            fmpq_clear(T->crit[i].lo);
            fmpq_clear(T->crit[i].hi);
        }
        T->ncrit = 0;
        int undecided = 0;
        arb_t lo, hi;
        arb_init(lo); arb_init(hi);
        arb_set_fmpq(lo, o->lo, prec);
        arb_set_fmpq(hi, o->hi, prec);
        for (slong k = 0; k < nI; k++)
        {
            slong d = fmpz_poly_degree(I[k].f);
            acb_ptr z = _acb_vec_init(d);
            arb_fmpz_poly_complex_roots(z, I[k].f, 0, prec);
            for (slong j = 0; j < d; j++)
            {
                if (!acb_is_real(z + j))
                    continue;
                arb_srcptr r = acb_realref(z + j);
                /* a rational root equal to an end of the range is not inside it */
                if (d == 1)
                {
                    fmpq_t q;
                    fmpq_init(q);
                    fmpz_neg(fmpq_numref(q), I[k].f->coeffs);
                    fmpz_set(fmpq_denref(q), I[k].f->coeffs + 1);
                    fmpq_canonicalise(q);
                    int inside = fmpq_sgn(q) > 0 && q_cmp(q, o->lo) > 0 && (o->hi_inf || q_cmp(q, o->hi) < 0);
                    fmpq_clear(q);
                    if (!inside)
                        continue;
                }
                else
                {
                    if (arb_is_nonpositive(r) || arb_le(r, lo) || (!o->hi_inf && arb_ge(r, hi)))
                        continue;
                    if (!(arb_is_positive(r) && arb_gt(r, lo) && (o->hi_inf || arb_lt(r, hi))))
                    {
                        undecided = 1;
                        continue;
                    }
                }
                T->crit = flint_realloc(T->crit, (T->ncrit + 1) * sizeof(bif_critical_struct));
                bif_critical_struct *c = T->crit + T->ncrit++;
                fmpz_poly_init(c->poly);
                fmpz_poly_set(c->poly, I[k].f);
                arb_init(c->value);
                arb_set(c->value, r);
                fmpq_init(c->lo);
                fmpq_init(c->hi);
                snprintf(c->origin, sizeof c->origin, "%s", I[k].origin);
                c->closed[0] = '\0';
            }
            _acb_vec_clear(z, d);
        }
        arb_clear(lo); arb_clear(hi);
        if (T->ncrit > 1)   /* qsort(NULL, 0) is undefined */
            qsort(T->crit, T->ncrit, sizeof(bif_critical_struct), cmp_crit);
        for (slong i = 0; i + 1 < T->ncrit; i++)
            if (arb_overlaps(T->crit[i].value, T->crit[i + 1].value))
                undecided = 1;
        if (!undecided)
            break;
        if (prec >= 8192)
        {
            snprintf(T->reason, sizeof T->reason, "critical values not separated at %ld bits", (long) prec);
            goto out;
        }
    }
    for (slong i = 0; i < T->ncrit; i++)
    {
        arf_t l, u;
        arf_init(l); arf_init(u);
        arb_get_lbound_arf(l, T->crit[i].value, 128);
        arb_get_ubound_arf(u, T->crit[i].value, 128);
        arf_get_fmpq(T->crit[i].lo, l);
        arf_get_fmpq(T->crit[i].hi, u);
        arf_clear(l); arf_clear(u);
        closed_form(T->crit[i].closed, sizeof T->crit[i].closed, T->crit[i].poly, T->crit[i].value);
    }
    if (o->hi_inf)
    {
        /* The last cell reaches infinity: arb_fmpz_poly_complex_roots isolated
           all deg f roots of every irreducible factor f, so no real root lies
           beyond the last one kept; independently, the Fujiwara bound B
           bounds every root, and every isolated ball must lie below it. */
        fmpq_t b;
        fmpq_init(b);
        fmpq_zero(T->root_bound);
        for (slong k = 0; k < nI; k++)
        {
            bif_root_bound(b, I[k].f);
            if (q_cmp(b, T->root_bound) > 0)
                fmpq_set(T->root_bound, b);
        }
        fmpq_clear(b);
        T->tail_proven = 1;
        for (slong i = 0; i < T->ncrit; i++)
            if (q_cmp(T->crit[i].hi, T->root_bound) > 0)
                T->tail_proven = 0;
        char *bs = fmpq_get_str(NULL, 10, T->root_bound);
        char bsh[48];
        if (strlen(bs) <= 40)
            snprintf(bsh, sizeof bsh, "%s", bs);
        else
            snprintf(bsh, sizeof bsh, "%.6g (exact in the JSON)", fmpq_get_d(T->root_bound));
        if (T->tail_proven)
            snprintf(T->tail_text, sizeof T->tail_text,
                     "proven: all complex roots of the %ld distinct irreducible factors of the critical polynomials are "
                     "isolated (none is missed), every root has modulus <= %s (Fujiwara bound), and no real root "
                     "lies beyond %s; so the last cell extends to a -> infinity and its certified count holds there",
                     (long) nI, bsh, T->ncrit ? "the last critical value" : "the lower end");
        else
            snprintf(T->tail_text, sizeof T->tail_text, "not proven: an isolated root exceeds the root bound");
        flint_free(bs);
    }
    /* cells and their witnesses */
    T->ncell = T->ncrit + 1;
    T->cell = flint_malloc(T->ncell * sizeof(bif_cell_struct));
    int all = 1;
    for (slong i = 0; i < T->ncell; i++)
    {
        fmpq_init(T->cell[i].witness);
        const fmpq *l = i == 0 ? o->lo : T->crit[i - 1].hi;
        const fmpq *u = i == T->ncrit ? o->hi : T->crit[i].lo;
        /* the simplest rational in the middle half of the gap; in the
           unbounded last cell, of (l, l + max(1, l)) */
        fmpq_t d, l2, u2;
        fmpq_init(d); fmpq_init(l2); fmpq_init(u2);
        if (i == T->ncrit && o->hi_inf)
        {
            fmpq_set(d, l);
            if (fmpq_cmp_si(d, 1) < 0)
                fmpq_one(d);
        }
        else
            fmpq_sub(d, u, l);
        fmpq_div_2exp(d, d, 2);
        fmpq_add(l2, l, d);
        fmpq_sub(u2, u, d);
        fmpq_simplest_between(T->cell[i].witness, l2, u2);
        fmpq_clear(d); fmpq_clear(l2); fmpq_clear(u2);
        if (bif_count_at(&T->cell[i].count, S, T->cell[i].witness, p) != BIF_OK)
            all = 0;
    }
    if (fmpq_equal(p->q1, p->q2))
    {
        T->claim_checked = 1;
        T->claim_proven = bif_claim_axes(T->claim_text, sizeof T->claim_text, S);
    }
    T->status = all && (!o->hi_inf || T->tail_proven) ? BIF_OK : BIF_UNDECIDED;
    if (!all)
        snprintf(T->reason, sizeof T->reason, "some cell counts are undecided");
    else if (T->status != BIF_OK)
        snprintf(T->reason, sizeof T->reason, "the last cell is not proven to reach infinity");
out:
    for (slong k = 0; k < nI; k++)
        fmpz_poly_clear(I[k].f);
    flint_free(I);
    bif_system_clear(S);
    T->seconds = foilx_wall_seconds() - t0;
    return T->status;
}
