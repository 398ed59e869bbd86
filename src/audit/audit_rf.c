/* Exact complex rational functions over FLINT fmpq_mpoly (see audit_rf.h).
   Kept canonical after every operation (real monic denominator, gcd 1), so
   that identity checks are a comparison with zero. */
#include <stdlib.h>
#include <string.h>
#include <flint/fmpq_mpoly_factor.h>
#include "audit_rf.h"

const char *audit_rf_var_names[AUDIT_NVARS] = {
    "x", "y", "a", "q1", "q2", "R", "rho", "pi", "m", "mu", "M", "k", "r", "t", "pr", "pphi",
    "px", "py", "vx", "vy", "ax", "ay", "l", "s", "q", "c", "V", "I"
};

static fmpq_mpoly_ctx_struct *ctx_ptr = NULL;
static fmpq_mpoly_ctx_struct ctx_store;

const fmpq_mpoly_ctx_struct *audit_rf_ctx(void)
{
    if (ctx_ptr == NULL)
    {
        fmpq_mpoly_ctx_init(&ctx_store, AUDIT_NVARS, ORD_DEGREVLEX);
        ctx_ptr = &ctx_store;
    }
    return ctx_ptr;
}

#define CTX audit_rf_ctx()

void audit_rf_ctx_clear(void)
{
    if (ctx_ptr != NULL)
        fmpq_mpoly_ctx_clear(ctx_ptr);
    ctx_ptr = NULL;
}

int audit_rf_var(const char *name)
{
    for (int k = 0; k < AUDIT_NVARS; k++)
        if (!strcmp(name, audit_rf_var_names[k]))
            return k;
    return -1;
}

void audit_rf_init(audit_rf_t f)
{
    fmpq_mpoly_init(f->num, CTX);
    fmpq_mpoly_init(f->den, CTX);
    fmpq_mpoly_one(f->den, CTX);
}

void audit_rf_clear(audit_rf_t f)
{
    fmpq_mpoly_clear(f->num, CTX);
    fmpq_mpoly_clear(f->den, CTX);
}

void audit_rf_set(audit_rf_t f, const audit_rf_t g)
{
    fmpq_mpoly_set(f->num, g->num, CTX);
    fmpq_mpoly_set(f->den, g->den, CTX);
}

void audit_rf_set_si(audit_rf_t f, long c)
{
    fmpq_mpoly_set_si(f->num, c, CTX);
    fmpq_mpoly_one(f->den, CTX);
}

void audit_rf_set_var(audit_rf_t f, int var)
{
    fmpq_mpoly_gen(f->num, var, CTX);
    fmpq_mpoly_one(f->den, CTX);
}

int audit_rf_is_zero(const audit_rf_t f)
{
    return fmpq_mpoly_is_zero(f->num, CTX);
}

/* Coefficient of I^e (e = 0, 1) of a reduced polynomial. */
static void coeff_I(fmpq_mpoly_t c, const fmpq_mpoly_t p, ulong e)
{
    slong var = AUDIT_VAR_I;
    fmpq_mpoly_get_coeff_vars_ui(c, p, &var, &e, 1, CTX);
}

/* Reduces modulo I^2 + 1. */
static void reduce_I(fmpq_mpoly_t p)
{
    if (fmpq_mpoly_degree_si(p, AUDIT_VAR_I, CTX) < 2)
        return;
    fmpq_mpoly_t r, c, Ik;
    fmpq_mpoly_init(r, CTX); fmpq_mpoly_init(c, CTX); fmpq_mpoly_init(Ik, CTX);
    slong d = fmpq_mpoly_degree_si(p, AUDIT_VAR_I, CTX);
    for (slong e = 0; e <= d; e++)
    {
        slong var = AUDIT_VAR_I;
        ulong ue = (ulong) e;
        fmpq_mpoly_get_coeff_vars_ui(c, p, &var, &ue, 1, CTX);
        if (fmpq_mpoly_is_zero(c, CTX)) continue;
        if ((e / 2) % 2) fmpq_mpoly_neg(c, c, CTX);
        if (e % 2)
        {
            fmpq_mpoly_gen(Ik, AUDIT_VAR_I, CTX);
            fmpq_mpoly_mul(c, c, Ik, CTX);
        }
        fmpq_mpoly_add(r, r, c, CTX);
    }
    fmpq_mpoly_swap(p, r, CTX);
    fmpq_mpoly_clear(r, CTX); fmpq_mpoly_clear(c, CTX); fmpq_mpoly_clear(Ik, CTX);
}

static void poly_conj(fmpq_mpoly_t r, const fmpq_mpoly_t p)
{
    fmpq_mpoly_t c0, c1, Ig;
    fmpq_mpoly_init(c0, CTX); fmpq_mpoly_init(c1, CTX); fmpq_mpoly_init(Ig, CTX);
    coeff_I(c0, p, 0);
    coeff_I(c1, p, 1);
    fmpq_mpoly_gen(Ig, AUDIT_VAR_I, CTX);
    fmpq_mpoly_mul(c1, c1, Ig, CTX);
    fmpq_mpoly_sub(r, c0, c1, CTX);
    fmpq_mpoly_clear(c0, CTX); fmpq_mpoly_clear(c1, CTX); fmpq_mpoly_clear(Ig, CTX);
}

/* Makes the form canonical. */
static void canon(audit_rf_t f)
{
    reduce_I(f->num);
    reduce_I(f->den);
    if (fmpq_mpoly_degree_si(f->den, AUDIT_VAR_I, CTX) > 0)
    {
        fmpq_mpoly_t cd;
        fmpq_mpoly_init(cd, CTX);
        poly_conj(cd, f->den);
        fmpq_mpoly_mul(f->num, f->num, cd, CTX);
        fmpq_mpoly_mul(f->den, f->den, cd, CTX);
        reduce_I(f->num);
        reduce_I(f->den);
        fmpq_mpoly_clear(cd, CTX);
    }
    if (fmpq_mpoly_is_zero(f->num, CTX))
    {
        fmpq_mpoly_one(f->den, CTX);
        return;
    }
    if (!fmpq_mpoly_is_fmpq(f->den, CTX))
    {
        fmpq_mpoly_t g;
        fmpq_mpoly_init(g, CTX);
        if (fmpq_mpoly_gcd(g, f->num, f->den, CTX) && !fmpq_mpoly_is_one(g, CTX))
        {
            fmpq_mpoly_divides(f->num, f->num, g, CTX);
            fmpq_mpoly_divides(f->den, f->den, g, CTX);
        }
        fmpq_mpoly_clear(g, CTX);
    }
    fmpq_t lc;
    fmpq_init(lc);
    fmpq_mpoly_get_term_coeff_fmpq(lc, f->den, 0, CTX);
    if (!fmpq_is_one(lc))
    {
        fmpq_mpoly_scalar_div_fmpq(f->num, f->num, lc, CTX);
        fmpq_mpoly_scalar_div_fmpq(f->den, f->den, lc, CTX);
    }
    fmpq_clear(lc);
}

int audit_rf_is_real(const audit_rf_t f)
{
    return fmpq_mpoly_degree_si(f->num, AUDIT_VAR_I, CTX) <= 0;
}

void audit_rf_add(audit_rf_t r, const audit_rf_t f, const audit_rf_t g)
{
    audit_rf_t t;
    audit_rf_init(t);
    if (fmpq_mpoly_equal(f->den, g->den, CTX))
    {
        fmpq_mpoly_add(t->num, f->num, g->num, CTX);
        fmpq_mpoly_set(t->den, f->den, CTX);
    }
    else
    {
        fmpq_mpoly_t u;
        fmpq_mpoly_init(u, CTX);
        fmpq_mpoly_mul(t->num, f->num, g->den, CTX);
        fmpq_mpoly_mul(u, g->num, f->den, CTX);
        fmpq_mpoly_add(t->num, t->num, u, CTX);
        fmpq_mpoly_mul(t->den, f->den, g->den, CTX);
        fmpq_mpoly_clear(u, CTX);
    }
    canon(t);
    audit_rf_set(r, t);
    audit_rf_clear(t);
}

void audit_rf_neg(audit_rf_t r, const audit_rf_t f)
{
    fmpq_mpoly_neg(r->num, f->num, CTX);
    fmpq_mpoly_set(r->den, f->den, CTX);
}

void audit_rf_sub(audit_rf_t r, const audit_rf_t f, const audit_rf_t g)
{
    audit_rf_t t;
    audit_rf_init(t);
    audit_rf_neg(t, g);
    audit_rf_add(r, f, t);
    audit_rf_clear(t);
}

void audit_rf_mul(audit_rf_t r, const audit_rf_t f, const audit_rf_t g)
{
    audit_rf_t t;
    audit_rf_init(t);
    fmpq_mpoly_mul(t->num, f->num, g->num, CTX);
    fmpq_mpoly_mul(t->den, f->den, g->den, CTX);
    canon(t);
    audit_rf_set(r, t);
    audit_rf_clear(t);
}

int audit_rf_div(audit_rf_t r, const audit_rf_t f, const audit_rf_t g)
{
    if (audit_rf_is_zero(g))
        return 0;
    audit_rf_t t;
    audit_rf_init(t);
    fmpq_mpoly_mul(t->num, f->num, g->den, CTX);
    fmpq_mpoly_mul(t->den, f->den, g->num, CTX);
    canon(t);
    audit_rf_set(r, t);
    audit_rf_clear(t);
    return 1;
}

int audit_rf_pow_si(audit_rf_t r, const audit_rf_t f, long n)
{
    audit_rf_t t;
    audit_rf_init(t);
    if (n < 0)
    {
        if (audit_rf_is_zero(f)) { audit_rf_clear(t); return 0; }
        fmpq_mpoly_pow_ui(t->num, f->den, (ulong) -n, CTX);
        fmpq_mpoly_pow_ui(t->den, f->num, (ulong) -n, CTX);
    }
    else
    {
        fmpq_mpoly_pow_ui(t->num, f->num, (ulong) n, CTX);
        fmpq_mpoly_pow_ui(t->den, f->den, (ulong) n, CTX);
    }
    canon(t);
    audit_rf_set(r, t);
    audit_rf_clear(t);
    return 1;
}

void audit_rf_conj(audit_rf_t r, const audit_rf_t f)
{
    poly_conj(r->num, f->num);
    fmpq_mpoly_set(r->den, f->den, CTX);   /* real */
}

/* r = the real (k = 0) or imaginary (k = 1) part of f; the denominator is real. */
static void audit_rf_part(audit_rf_t r, const audit_rf_t f, int k)
{
    audit_rf_t t;
    audit_rf_init(t);
    coeff_I(t->num, f->num, k);
    fmpq_mpoly_set(t->den, f->den, CTX);
    canon(t);
    audit_rf_set(r, t);
    audit_rf_clear(t);
}

void audit_rf_re(audit_rf_t r, const audit_rf_t f)
{
    audit_rf_part(r, f, 0);
}

void audit_rf_im(audit_rf_t r, const audit_rf_t f)
{
    audit_rf_part(r, f, 1);
}

int audit_rf_has_var(const audit_rf_t f, int var)
{
    return fmpq_mpoly_degree_si(f->num, var, CTX) > 0 || fmpq_mpoly_degree_si(f->den, var, CTX) > 0;
}

/* p(var = gn/gd) * gd^d with d = deg_var p. */
static slong subs_poly(fmpq_mpoly_t res, const fmpq_mpoly_t p, int var, const fmpq_mpoly_t gn,
                       const fmpq_mpoly_t gd)
{
    slong d = fmpq_mpoly_degree_si(p, var, CTX);
    if (d < 0) d = 0;
    fmpq_mpoly_t c, t, u;
    fmpq_mpoly_init(c, CTX); fmpq_mpoly_init(t, CTX); fmpq_mpoly_init(u, CTX);
    fmpq_mpoly_zero(res, CTX);
    for (slong k = 0; k <= d; k++)
    {
        slong v = var;
        ulong e = (ulong) k;
        fmpq_mpoly_get_coeff_vars_ui(c, p, &v, &e, 1, CTX);
        if (fmpq_mpoly_is_zero(c, CTX)) continue;
        fmpq_mpoly_pow_ui(t, gn, (ulong) k, CTX);
        fmpq_mpoly_pow_ui(u, gd, (ulong) (d - k), CTX);
        fmpq_mpoly_mul(t, t, u, CTX);
        fmpq_mpoly_mul(t, t, c, CTX);
        fmpq_mpoly_add(res, res, t, CTX);
    }
    fmpq_mpoly_clear(c, CTX); fmpq_mpoly_clear(t, CTX); fmpq_mpoly_clear(u, CTX);
    return d;
}

int audit_rf_subs(audit_rf_t r, const audit_rf_t f, int var, const audit_rf_t g)
{
    audit_rf_t t;
    fmpq_mpoly_t gd;
    audit_rf_init(t);
    fmpq_mpoly_init(gd, CTX);
    slong dn = subs_poly(t->num, f->num, var, g->num, g->den);
    slong dd = subs_poly(t->den, f->den, var, g->num, g->den);
    if (dd > dn)
    {
        fmpq_mpoly_pow_ui(gd, g->den, (ulong) (dd - dn), CTX);
        fmpq_mpoly_mul(t->num, t->num, gd, CTX);
    }
    else if (dn > dd)
    {
        fmpq_mpoly_pow_ui(gd, g->den, (ulong) (dn - dd), CTX);
        fmpq_mpoly_mul(t->den, t->den, gd, CTX);
    }
    fmpq_mpoly_clear(gd, CTX);
    reduce_I(t->den);
    int ok = !fmpq_mpoly_is_zero(t->den, CTX);
    if (ok)
    {
        canon(t);
        audit_rf_set(r, t);
    }
    audit_rf_clear(t);
    return ok;
}

void audit_rf_derivative(audit_rf_t r, const audit_rf_t f, int var)
{
    audit_rf_t t;
    fmpq_mpoly_t u;
    audit_rf_init(t);
    fmpq_mpoly_init(u, CTX);
    fmpq_mpoly_derivative(t->num, f->num, var, CTX);
    fmpq_mpoly_mul(t->num, t->num, f->den, CTX);
    fmpq_mpoly_derivative(u, f->den, var, CTX);
    fmpq_mpoly_mul(u, u, f->num, CTX);
    fmpq_mpoly_sub(t->num, t->num, u, CTX);
    fmpq_mpoly_mul(t->den, f->den, f->den, CTX);
    canon(t);
    audit_rf_set(r, t);
    audit_rf_clear(t);
    fmpq_mpoly_clear(u, CTX);
}

void audit_rf_lead(audit_rf_t r, const audit_rf_t f, int var)
{
    audit_rf_t t;
    audit_rf_init(t);
    slong d = fmpq_mpoly_degree_si(f->num, var, CTX), v = var;
    ulong e = d < 0 ? 0 : (ulong) d;
    fmpq_mpoly_get_coeff_vars_ui(t->num, f->num, &v, &e, 1, CTX);
    fmpq_mpoly_set(t->den, f->den, CTX);
    canon(t);
    audit_rf_set(r, t);
    audit_rf_clear(t);
}

static slong valuation(const fmpq_mpoly_t p, int var)
{
    slong v = -1, n = fmpq_mpoly_length(p, CTX);
    for (slong i = 0; i < n; i++)
    {
        slong e = fmpq_mpoly_get_term_var_exp_si(p, i, var, CTX);
        if (v < 0 || e < v) v = e;
    }
    return v < 0 ? 0 : v;
}

void audit_rf_leading(audit_rf_t r, slong *order, const audit_rf_t f, int var)
{
    audit_rf_t t;
    audit_rf_init(t);
    if (audit_rf_is_zero(f))
    {
        audit_rf_set_si(r, 0);
        *order = 0;
        audit_rf_clear(t);
        return;
    }
    slong vn = valuation(f->num, var), vd = valuation(f->den, var), v = var;
    ulong en = (ulong) vn, ed = (ulong) vd;
    fmpq_mpoly_get_coeff_vars_ui(t->num, f->num, &v, &en, 1, CTX);
    fmpq_mpoly_get_coeff_vars_ui(t->den, f->den, &v, &ed, 1, CTX);
    canon(t);
    audit_rf_set(r, t);
    *order = vn - vd;
    audit_rf_clear(t);
}

/* -------------------------------------------------------------- evaluation */

static int eval_rec(audit_rf_t r, audit_expr e, char *err, size_t len)
{
    audit_rf_t f, g;
    int ok = 1, var;
    switch (e->kind)
    {
    case AX_NUM:
        fmpq_mpoly_set_fmpq(r->num, e->num, CTX);
        fmpq_mpoly_one(r->den, CTX);
        return 1;
    case AX_I:
        audit_rf_set_var(r, AUDIT_VAR_I);
        return 1;
    case AX_SYM:
        var = audit_rf_var(e->name);
        if (var < 0 || var == AUDIT_VAR_I)
        {
            snprintf(err, len, "unknown symbol '%s'", e->name);
            return 0;
        }
        audit_rf_set_var(r, var);
        return 1;
    case AX_LOG:
        snprintf(err, len, "a logarithm is not a rational function");
        return 0;
    case AX_SQRT:
        snprintf(err, len, "a square root is not a rational function");
        return 0;
    case AX_ABS:
        snprintf(err, len, "|E| is not a rational function (only |E|^(2k) is)");
        return 0;
    case AX_PM:
        snprintf(err, len, "+- is not a function");
        return 0;
    case AX_DIFF: case AX_AT:
        snprintf(err, len, "unexpanded diff/at");
        return 0;
    default:
        break;
    }
    audit_rf_init(f);
    audit_rf_init(g);
    if (e->kind == AX_POW && e->a->kind == AX_SQRT && e->exp % 2 == 0)
    {
        ok = eval_rec(f, e->a->a, err, len) && audit_rf_pow_si(r, f, e->exp / 2);
        goto done;
    }
    ok = eval_rec(f, e->a, err, len);
    if (ok && e->b != NULL)
        ok = eval_rec(g, e->b, err, len);
    if (!ok) goto done;
    switch (e->kind)
    {
    case AX_ADD: audit_rf_add(r, f, g); break;
    case AX_SUB: audit_rf_sub(r, f, g); break;
    case AX_MUL: audit_rf_mul(r, f, g); break;
    case AX_DIV:
        ok = audit_rf_div(r, f, g);
        if (!ok) snprintf(err, len, "division by a function that is identically zero");
        break;
    case AX_NEG: audit_rf_neg(r, f); break;
    case AX_CONJ: audit_rf_conj(r, f); break;
    case AX_POW:
        ok = audit_rf_pow_si(r, f, e->exp);
        if (!ok) snprintf(err, len, "a negative power of zero");
        break;
    default: ok = 0; snprintf(err, len, "unexpected node"); break;
    }
done:
    audit_rf_clear(f);
    audit_rf_clear(g);
    return ok;
}

int audit_rf_eval(audit_rf_t r, audit_expr e, char *err, size_t err_len)
{
    err[0] = 0;
    return eval_rec(r, e, err, err_len);
}

/* --------------------------------------------------------------- printing */

static char *latexify(const char *s)
{
    /* "*" -> " ", "^12" -> "^{12}" */
    size_t n = strlen(s);
    char *out = flint_malloc(3 * n + 1), *o = out;
    for (const char *p = s; *p; p++)
    {
        if (*p == '*') { *o++ = ' '; continue; }
        if (*p == '^')
        {
            *o++ = '^'; *o++ = '{';
            p++;
            while (*p >= '0' && *p <= '9') *o++ = *p++;
            *o++ = '}';
            p--;
            continue;
        }
        *o++ = *p;
    }
    *o = 0;
    return out;
}

static void poly_str(FILE *fp, const fmpq_mpoly_t p, int latex)
{
    const char *names[AUDIT_NVARS];
    for (int k = 0; k < AUDIT_NVARS; k++)
        names[k] = latex ? audit_name_latex(audit_rf_var_names[k]) : audit_rf_var_names[k];
    names[AUDIT_VAR_I] = "i";
    char *s = fmpq_mpoly_get_str_pretty(p, names, CTX);
    if (latex)
    {
        char *t = latexify(s);
        fputs(t, fp);
        flint_free(t);
    }
    else
        fputs(s, fp);
    flint_free(s);
}

static int is_monomial(const fmpq_mpoly_t p)
{
    return fmpq_mpoly_length(p, CTX) <= 1;
}

/* Factored form: c * f1^e1 * f2^e2 ... */
static void poly_print_factored(FILE *fp, const fmpq_mpoly_t p, int latex)
{
    fmpq_mpoly_factor_t F;
    fmpq_mpoly_factor_init(F, CTX);
    if (fmpq_mpoly_is_zero(p, CTX) || !fmpq_mpoly_factor(F, p, CTX))
    {
        poly_str(fp, p, latex);
        fmpq_mpoly_factor_clear(F, CTX);
        return;
    }
    int first = 1;
    if (!fmpq_is_one(F->constant) || F->num == 0)
    {
        fmpq_t mone;
        fmpq_init(mone);
        fmpq_set_si(mone, -1, 1);
        if (fmpq_equal(F->constant, mone) && F->num > 0)
            fputs("-", fp);
        else
        {
            if (latex && !fmpz_is_one(fmpq_denref(F->constant)))
            {
                fmpz_t t; fmpz_init(t); fmpz_abs(t, fmpq_numref(F->constant));
                if (fmpq_sgn(F->constant) < 0) fputs("-", fp);
                fputs("\\frac{", fp); fmpz_fprint(fp, t); fputs("}{", fp);
                fmpz_fprint(fp, fmpq_denref(F->constant)); fputs("}", fp);
                fmpz_clear(t);
            }
            else
                fmpq_fprint(fp, F->constant);
            first = 0;
        }
        fmpq_clear(mone);
    }
    for (slong k = 0; k < F->num; k++)
    {
        if (!first) fputs(latex ? " " : "*", fp);
        first = 0;
        int paren = !is_monomial(F->poly + k) || (!latex && fmpz_cmp_ui(F->exp + k, 1) > 0
                                                    && fmpq_mpoly_total_degree_si(F->poly + k, CTX) > 1);
        if (paren) fputs(latex ? "\\left(" : "(", fp);
        poly_str(fp, F->poly + k, latex);
        if (paren) fputs(latex ? "\\right)" : ")", fp);
        if (!fmpz_is_one(F->exp + k))
        {
            fputs(latex ? "^{" : "^", fp);
            fmpz_fprint(fp, F->exp + k);
            if (latex) fputs("}", fp);
        }
    }
    fmpq_mpoly_factor_clear(F, CTX);
}

void audit_poly_print(FILE *fp, const fmpq_mpoly_t p, int main_var, int latex)
{
    slong d = main_var >= 0 ? fmpq_mpoly_degree_si(p, main_var, CTX) : 0;
    if (main_var < 0 || d <= 0)
    {
        poly_print_factored(fp, p, latex);
        return;
    }
    fmpq_mpoly_t c;
    fmpq_mpoly_init(c, CTX);
    int first = 1;
    for (slong k = d; k >= 0; k--)
    {
        slong v = main_var;
        ulong e = (ulong) k;
        fmpq_mpoly_get_coeff_vars_ui(c, p, &v, &e, 1, CTX);
        if (fmpq_mpoly_is_zero(c, CTX)) continue;
        if (!first) fputs(" + ", fp);
        first = 0;
        fputs(latex ? "\\left(" : "(", fp);
        poly_print_factored(fp, c, latex);
        fputs(latex ? "\\right)" : ")", fp);
        const char *name = latex ? audit_name_latex(audit_rf_var_names[main_var]) : audit_rf_var_names[main_var];
        if (k >= 1) fprintf(fp, latex ? " %s" : "*%s", name);
        if (k > 1) fprintf(fp, latex ? "^{%ld}" : "^%ld", (long) k);
    }
    fmpq_mpoly_clear(c, CTX);
}

static void rf_print(FILE *fp, const audit_rf_t f, int main_var, int latex)
{
    int has_den = !fmpq_mpoly_is_one(f->den, CTX);
    if (latex && has_den)
    {
        fputs("\\frac{", fp);
        audit_poly_print(fp, f->num, main_var, 1);
        fputs("}{", fp);
        audit_poly_print(fp, f->den, -1, 1);
        fputs("}", fp);
        return;
    }
    int pn = has_den && fmpq_mpoly_length(f->num, CTX) > 1, pd = fmpq_mpoly_length(f->den, CTX) > 1
             || fmpq_mpoly_total_degree_si(f->den, CTX) > 1;
    if (pn) fputs("(", fp);
    audit_poly_print(fp, f->num, main_var, latex);
    if (pn) fputs(")", fp);
    if (has_den)
    {
        fputs(pd ? "/(" : "/", fp);
        audit_poly_print(fp, f->den, -1, latex);
        if (pd) fputs(")", fp);
    }
}

void audit_rf_print(FILE *fp, const audit_rf_t f, int main_var)
{
    rf_print(fp, f, main_var, 0);
}

void audit_rf_print_latex(FILE *fp, const audit_rf_t f, int main_var)
{
    rf_print(fp, f, main_var, 1);
}
