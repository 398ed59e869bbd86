/* Exact evaluation of the audit notation (the global definitions, an
   item's definitions and printed parts), the annihilating polynomial of
   printed roots, and the sign tools (sign patterns, certified sign profiles
   in one variable). */
#include <stdarg.h>
#include <string.h>
#include <flint/fmpz_poly.h>
#include <flint/fmpz_poly_factor.h>
#include <arb_fmpz_poly.h>
#include "audit_eval.h"
#include "output.h"

#define CTX audit_rf_ctx()

void audit_appendf(char *buf, size_t len, const char *fmt, ...)
{
    size_t used = strlen(buf);
    if (used + 1 >= len) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf + used, len - used, fmt, ap);
    va_end(ap);
}

int audit_split(char parts[AUDIT_MAXPARTS][1024], const char *text)
{
    int n = 0;
    const char *p = text;
    while (p && *p && n < AUDIT_MAXPARTS)
    {
        const char *q = strchr(p, ';');
        size_t len = q ? (size_t) (q - p) : strlen(p);
        if (len >= 1024) len = 1023;
        memcpy(parts[n], p, len);
        parts[n][len] = 0;
        n++;
        p = q ? q + 1 : NULL;
    }
    return n;
}

int audit_env_build(audit_arena_t A, audit_env_t env, const audit_item *item, const char *printed,
                    char *err, size_t len)
{
    audit_env_init(env);
    for (const audit_def *d = audit_defs; d->name != NULL; d++)
    {
        audit_expr e = audit_expr_parse(A, d->text, err, len);
        if (e == NULL || !audit_env_set(env, d->name, e))
            return 0;
    }
    if (item != NULL && item->defs != NULL)
    {
        char parts[AUDIT_MAXPARTS][1024];
        int n = audit_split(parts, item->defs);
        for (int k = 0; k < n; k++)
        {
            char *eq = strchr(parts[k], '=');
            if (eq == NULL) { snprintf(err, len, "definition without '=': %s", parts[k]); return 0; }
            *eq = 0;
            char name[AUDIT_NAME_LEN];
            if (sscanf(parts[k], " %15[A-Za-z0-9_]", name) != 1) { snprintf(err, len, "bad name"); return 0; }
            audit_expr e = audit_expr_parse(A, eq + 1, err, len);
            if (e == NULL || !audit_env_set(env, name, e))
                return 0;
        }
    }
    if (printed != NULL)
    {
        /* P1, P2, ... for the parts of a printed system; P is the first */
        char parts[AUDIT_MAXPARTS][1024];
        int n = audit_split(parts, printed);
        for (int k = 0; k < n; k++)
        {
            char name[16];
            snprintf(name, sizeof name, "P%d", k + 1);
            audit_expr e = audit_expr_parse(A, parts[k], err, len);
            if (e == NULL || !audit_env_set(env, name, e) || (k == 0 && !audit_env_set(env, "P", e)))
                return 0;
        }
    }
    return 1;
}

/* Parses, expands and evaluates each ';'-part of text. Returns the number of
   parts, or -1 with err. */
int audit_eval_list(audit_rf_struct *out, audit_arena_t A, const audit_env_t env, const char *text,
                    char *err, size_t len)
{
    char parts[AUDIT_MAXPARTS][1024];
    int n = audit_split(parts, text);
    for (int k = 0; k < n; k++)
    {
        audit_expr e = audit_expr_parse(A, parts[k], err, len);
        if (e == NULL) return -1;
        e = audit_expr_expand(A, e, env, err, len);
        if (e == NULL || !audit_rf_eval(out + k, e, err, len)) return -1;
    }
    return n;
}

int audit_eval_str(audit_rf_t r, const char *text, const char *defs, char *err, size_t len)
{
    audit_arena_t A;
    audit_env_t env;
    audit_item it;
    memset(&it, 0, sizeof it);
    it.defs = defs;
    audit_arena_init(A);
    int ok = audit_env_build(A, env, &it, NULL, err, len);
    if (ok)
    {
        audit_expr e = audit_expr_parse(A, text, err, len);
        e = e ? audit_expr_expand(A, e, env, err, len) : NULL;
        ok = e != NULL && audit_rf_eval(r, e, err, len);
    }
    audit_arena_clear(A);
    return ok;
}

/* ----------------------------------------------------------------- roots */

/* e rational under env? */
static int rational(audit_rf_t r, audit_expr e)
{
    char err[128];
    return audit_rf_eval(r, e, err, sizeof err);
}

/* Parses S = P, P + B*sqrt(D), P - B*sqrt(D), P +- B*sqrt(D) (B optional, on
   either side). Returns 1 and sets P, B, D and *pm (B = 0 when no root). */
static int parse_inner(audit_rf_t P, audit_rf_t B, audit_rf_t D, int *pm, audit_expr S)
{
    *pm = 0;
    audit_rf_set_si(B, 0);
    audit_rf_set_si(D, 0);
    if (rational(P, S)) return 1;
    if (S->kind != AX_ADD && S->kind != AX_SUB && S->kind != AX_PM) return 0;
    if (!rational(P, S->a)) return 0;
    audit_expr t = S->b;
    audit_rf_set_si(B, 1);
    if (t->kind == AX_MUL)
    {
        if (t->a->kind == AX_SQRT && rational(B, t->b)) t = t->a;
        else if (t->b->kind == AX_SQRT && rational(B, t->a)) t = t->b;
        else return 0;
    }
    if (t->kind != AX_SQRT || !rational(D, t->a)) return 0;
    if (S->kind == AX_SUB) audit_rf_neg(B, B);
    *pm = S->kind == AX_PM;
    return 1;
}

int audit_roots_product(audit_rf_t prod, audit_arena_t Ar, const audit_env_t env, const char *roots,
                        int var, char *err, size_t len)
{
    /* prod = PA + PB*sqrt(D) while building; D common to all roots */
    audit_rf_t PA, PB, D, P, B, Dk, c, X, t1, t2, t3;
    audit_rf_struct *all[] = { PA, PB, D, P, B, Dk, c, X, t1, t2, t3 };
    for (size_t k = 0; k < sizeof all / sizeof all[0]; k++) audit_rf_init(all[k]);
    audit_rf_set_si(PA, 1);
    audit_rf_set_si(PB, 0);
    audit_rf_set_si(D, 0);
    audit_rf_set_var(X, var);
    int ok = 1, closed = 1;
    char buf[2048];
    snprintf(buf, sizeof buf, "%s", roots);
    for (char *part = strtok(buf, ";"); part && ok; part = strtok(NULL, ";"))
    {
        audit_expr e = audit_expr_parse(Ar, part, err, len);
        e = e ? audit_expr_expand(Ar, e, env, err, len) : NULL;
        if (e == NULL) { ok = 0; break; }
        int outer_pm = 0, pm = 0;
        if (e->kind == AX_PM && e->a->kind == AX_NUM && fmpq_is_zero(e->a->num))
        {
            outer_pm = 1;
            e = e->b;
        }
        /* factor for this root: fA + fB*sqrt(D) */
        audit_rf_set_si(c, 1);
        if (rational(t1, e))
        {
            /* v - r, or v^2 - r^2 under +- */
            if (outer_pm) { audit_rf_mul(t1, t1, t1); audit_rf_mul(t2, X, X); audit_rf_sub(t1, t2, t1); }
            else audit_rf_sub(t1, X, t1);
            audit_rf_mul(PA, PA, t1);
            audit_rf_mul(PB, PB, t1);
            continue;
        }
        if (!outer_pm)
        {
            snprintf(err, len, "a square-root root without +- in '%s'", part);
            ok = 0;
            break;
        }
        if (e->kind == AX_MUL)
        {
            if (e->a->kind == AX_SQRT && rational(c, e->b)) e = e->a;
            else if (e->b->kind == AX_SQRT && rational(c, e->a)) e = e->b;
        }
        if (e->kind != AX_SQRT || !parse_inner(P, B, Dk, &pm, e->a))
        {
            snprintf(err, len, "root '%s' is not of the form +-c*sqrt(P + s*B*sqrt(D))", part);
            ok = 0;
            break;
        }
        /* X^2 = c^2 (P + s B sqrt(D)): factor v^2 - c^2 P - s c^2 B sqrt(D) */
        audit_rf_mul(c, c, c);
        audit_rf_mul(t1, X, X);
        audit_rf_mul(t2, c, P);
        audit_rf_sub(t1, t1, t2);        /* fA */
        audit_rf_mul(t2, c, B);
        audit_rf_neg(t2, t2);            /* fB */
        int own_norm = 0;
        if (!audit_rf_is_zero(B))
        {
            if (audit_rf_is_zero(D)) audit_rf_set(D, Dk);
            else
            {
                audit_rf_sub(t3, D, Dk);
                if (!audit_rf_is_zero(t3)) own_norm = 1;   /* another radicand: this root's own norm */
            }
        }
        if (own_norm && !pm) closed = 0;
        if (pm || own_norm)
        {
            /* both signs: fA^2 - fB^2 D, rational */
            audit_rf_mul(t1, t1, t1);
            audit_rf_mul(t2, t2, t2);
            audit_rf_mul(t2, t2, Dk);
            audit_rf_sub(t1, t1, t2);
            audit_rf_mul(PA, PA, t1);
            audit_rf_mul(PB, PB, t1);
        }
        else
        {
            /* (PA + PB s)(fA + fB s) with s^2 = D */
            audit_rf_mul(t3, PB, t2);
            audit_rf_mul(t3, t3, D);
            audit_rf_mul(P, PA, t1);
            audit_rf_add(P, P, t3);
            audit_rf_mul(t3, PA, t2);
            audit_rf_mul(B, PB, t1);
            audit_rf_add(PB, B, t3);
            audit_rf_set(PA, P);
        }
    }
    if (ok && !audit_rf_is_zero(PB))
    {
        /* not closed under conjugation: take the norm */
        closed = 0;
        audit_rf_mul(PA, PA, PA);
        audit_rf_mul(PB, PB, PB);
        audit_rf_mul(PB, PB, D);
        audit_rf_sub(PA, PA, PB);
    }
    if (ok) audit_rf_set(prod, PA);
    for (size_t k = 0; k < sizeof all / sizeof all[0]; k++) audit_rf_clear(all[k]);
    return ok ? (closed ? 1 : 2) : 0;
}

/* ----------------------------------------------------------------- signs */

/* Sign of a polynomial from its terms when every symbol is positive except
   those in `nonzero` (which must then appear to even powers): +1 or -1 if
   all terms have that sign, 0 otherwise. */
int audit_sign_pattern(const fmpq_mpoly_t p, const char *nonzero)
{
    slong n = fmpq_mpoly_length(p, CTX);
    int sign = 0;
    slong exps[AUDIT_NVARS];
    fmpq_t c;
    fmpq_init(c);
    for (slong i = 0; i < n; i++)
    {
        fmpq_mpoly_get_term_coeff_fmpq(c, p, i, CTX);
        fmpq_mpoly_get_term_exp_si(exps, p, i, CTX);
        int s = fmpq_sgn(c);
        for (int v = 0; v < AUDIT_NVARS; v++)
            if (exps[v] % 2 && strstr(nonzero, audit_rf_var_names[v]) != NULL)
                s = 0;
        if (exps[AUDIT_VAR_I]) s = 0;
        if (s == 0 || (sign != 0 && s != sign)) { sign = 0; break; }
        sign = s;
    }
    fmpq_clear(c);
    return sign;
}

/* Writes the real roots in (lo, inf) of a univariate polynomial in var
   (other symbols absent) as certified balls into buf; returns their number
   or -1 when p is not univariate. Roots are isolated with Arb's
   arb_fmpz_poly_complex_roots on each irreducible factor. */
static slong real_roots_above(arb_ptr roots, slong maxr, const fmpq_mpoly_t p, int var, slong lo)
{
    fmpq_poly_t u;
    fmpz_poly_t z;
    fmpz_poly_factor_t F;
    fmpq_poly_init(u);
    fmpz_poly_init(z);
    fmpz_poly_factor_init(F);
    slong count = 0;
    if (!fmpq_mpoly_get_fmpq_poly(u, p, var, CTX))
        count = -1;
    else
    {
        fmpq_poly_get_numerator(z, u);
        if (fmpz_poly_degree(z) > 0)
        {
            fmpz_poly_factor(F, z);
            for (slong f = 0; f < F->num; f++)
            {
                slong d = fmpz_poly_degree(F->p + f);
                acb_ptr r = _acb_vec_init(d);
                arb_fmpz_poly_complex_roots(r, F->p + f, 0, 64);
                arb_t lob;
                arb_init(lob);
                arb_set_si(lob, lo);
                for (slong k = 0; k < d; k++)
                    if (arb_is_zero(acb_imagref(r + k)) && arb_gt(acb_realref(r + k), lob) && count < maxr)
                        arb_set(roots + count++, acb_realref(r + k));
                arb_clear(lob);
                _acb_vec_clear(r, d);
            }
        }
    }
    /* sort (balls are disjoint) */
    for (slong i = 1; i < count; i++)
        for (slong j = i; j > 0 && arb_lt(roots + j, roots + j - 1); j--)
            arb_swap(roots + j, roots + j - 1);
    fmpq_poly_clear(u);
    fmpz_poly_clear(z);
    fmpz_poly_factor_clear(F);
    return count;
}

/* Sign of a univariate rational function in var at an exact rational point. */
static int sign_at(const audit_rf_t f, int var, const fmpq_t x)
{
    fmpq_t n, d;
    fmpq_init(n); fmpq_init(d);
    fmpq_mpoly_t t;
    fmpq_mpoly_init(t, CTX);
    fmpq_mpoly_evaluate_one_fmpq(t, f->num, var, x, CTX);
    fmpq_mpoly_get_fmpq(n, t, CTX);
    fmpq_mpoly_evaluate_one_fmpq(t, f->den, var, x, CTX);
    fmpq_mpoly_get_fmpq(d, t, CTX);
    int s = fmpq_sgn(n) * fmpq_sgn(d);
    fmpq_clear(n); fmpq_clear(d);
    fmpq_mpoly_clear(t, CTX);
    return s;
}

/* Describes the sign of the univariate f(var) on (lo, inf): appends to buf
   "<0 on (lo, r1), >0 on (r1, r2), ..." with certified roots r_i of the
   numerator and denominator; returns a bit mask (1: negative somewhere,
   2: positive somewhere), or -1 when f is not univariate. */
int audit_sign_profile(char *buf, size_t len, const audit_rf_t f, int var, slong lo, const char *vname)
{
    arb_struct roots[64];
    for (int k = 0; k < 64; k++) arb_init(roots + k);
    slong n1 = real_roots_above(roots, 32, f->num, var, lo);
    slong n2 = n1 < 0 ? -1 : real_roots_above(roots + n1, 32, f->den, var, lo);
    int mask = -1;
    if (n1 >= 0 && n2 >= 0)
    {
        slong n = n1 + n2;
        for (slong i = 1; i < n; i++)
            for (slong j = i; j > 0 && arb_lt(roots + j, roots + j - 1); j--)
                arb_swap(roots + j, roots + j - 1);
        mask = 0;
        fmpq_t s, u;
        fmpq_init(s); fmpq_init(u);
        for (slong i = 0; i <= n; i++)
        {
            /* a rational sample strictly between consecutive roots */
            arb_t lo_b, hi_b;
            arb_init(lo_b); arb_init(hi_b);
            if (i == 0) arb_set_si(lo_b, lo); else arb_set(lo_b, roots + i - 1);
            if (i == n) { arb_set(hi_b, lo_b); arb_mul_2exp_si(hi_b, hi_b, 1); arb_add_si(hi_b, hi_b, 2, 64); }
            else arb_set(hi_b, roots + i);
            arb_add(lo_b, lo_b, hi_b, 128);
            arb_mul_2exp_si(lo_b, lo_b, -1);
            arf_get_fmpq(s, arb_midref(lo_b));  /* midpoint of the gap between disjoint balls */
            int sg = sign_at(f, var, s);
            mask |= sg < 0 ? 1 : sg > 0 ? 2 : 0;
            char *l = i == 0 ? NULL : foilx_arb_mid_str(roots + i - 1, 8);
            char *h = i == n ? NULL : foilx_arb_mid_str(roots + i, 8);
            audit_appendf(buf, len, "%s%s on (%s, %s)", i ? ", " : "", sg < 0 ? "< 0" : sg > 0 ? "> 0" : "= 0",
                          l ? l : (lo == 1 ? "R" : "0"), h ? h : "inf");
            if (h) audit_appendf(buf, len, "*%s", vname);
            flint_free(l); flint_free(h);
            arb_clear(lo_b); arb_clear(hi_b);
        }
        fmpq_clear(s); fmpq_clear(u);
    }
    for (int k = 0; k < 64; k++) arb_clear(roots + k);
    return mask;
}
