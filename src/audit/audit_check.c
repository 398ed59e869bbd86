/* The generic checkers of the audit: exact identities, equations, roots and
   limits (see audit.h), and the verdict logic around a printed formula, its
   reading after an extraction loss, and a likely intended misprint. */
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "audit.h"
#include "audit_expr.h"
#include "audit_rf.h"
#include "audit_eval.h"
#include "output.h"

const char *audit_verdict_name(audit_verdict v)
{
    switch (v)
    {
    case AUDIT_AGREES: return "agrees";
    case AUDIT_DISAGREES: return "disagrees";
    case AUDIT_AGREES_LOSS: return "agrees after correcting an extraction loss";
    default: return "undecided";
    }
}

void audit_result_clear(audit_result *res)
{
    free(res->corrected);
    free(res->corrected_latex);
    res->corrected = res->corrected_latex = NULL;
}

static int var_list(int *vars, const char *text)
{
    int n = 0;
    char buf[256];
    snprintf(buf, sizeof buf, "%s", text ? text : "");
    for (char *tok = strtok(buf, ", "); tok && n < 8; tok = strtok(NULL, ", "))
    {
        int v = audit_rf_var(tok);
        if (v >= 0) vars[n++] = v;
    }
    return n;
}

static void set_corrected(audit_result *res, const audit_rf_struct *f, int n, int main_var)
{
    char *b1 = NULL, *b2 = NULL;
    size_t l1 = 0, l2 = 0;
    FILE *f1 = open_memstream(&b1, &l1), *f2 = open_memstream(&b2, &l2);
    for (int k = 0; k < n; k++)
    {
        if (k) { fputs(";  ", f1); fputs(",\\quad ", f2); }
        audit_rf_print(f1, f + k, main_var);
        audit_rf_print_latex(f2, f + k, main_var);
    }
    fclose(f1);
    fclose(f2);
    audit_result_clear(res);
    res->corrected = b1;
    res->corrected_latex = b2;
}

/* Values of the form r + sum c_k log(f_k) with r, c_k, f_k rational
   functions: enough for identities between expressions built from (1.4). */
#define LOGLIN_MAX 24
typedef struct
{
    audit_rf_t r;
    int n;
    audit_rf_struct c[LOGLIN_MAX], f[LOGLIN_MAX];
}
loglin;

static void loglin_init(loglin *v)
{
    audit_rf_init(v->r);
    v->n = 0;
    for (int k = 0; k < LOGLIN_MAX; k++) { audit_rf_init(v->c + k); audit_rf_init(v->f + k); }
}

static void loglin_clear(loglin *v)
{
    audit_rf_clear(v->r);
    for (int k = 0; k < LOGLIN_MAX; k++) { audit_rf_clear(v->c + k); audit_rf_clear(v->f + k); }
}

static int has_log(audit_expr e)
{
    return e != NULL && (e->kind == AX_LOG || has_log(e->a) || has_log(e->b));
}

/* v += s * w (s = +-1) */
static int loglin_addto(loglin *v, const loglin *w, int s)
{
    if (s > 0) audit_rf_add(v->r, v->r, w->r); else audit_rf_sub(v->r, v->r, w->r);
    for (int k = 0; k < w->n; k++)
    {
        int j;
        audit_rf_t t;
        audit_rf_init(t);
        for (j = 0; j < v->n; j++)
        {
            audit_rf_sub(t, v->f + j, w->f + k);
            if (audit_rf_is_zero(t)) break;
        }
        audit_rf_clear(t);
        if (j == v->n)
        {
            if (v->n == LOGLIN_MAX) return 0;
            audit_rf_set_si(v->c + j, 0);
            audit_rf_set(v->f + j, w->f + k);
            v->n++;
        }
        if (s > 0) audit_rf_add(v->c + j, v->c + j, w->c + k); else audit_rf_sub(v->c + j, v->c + j, w->c + k);
    }
    return 1;
}

static void loglin_scale(loglin *v, const audit_rf_t s, int divide)
{
    if (divide) audit_rf_div(v->r, v->r, s); else audit_rf_mul(v->r, v->r, s);
    for (int k = 0; k < v->n; k++)
        if (divide) audit_rf_div(v->c + k, v->c + k, s); else audit_rf_mul(v->c + k, v->c + k, s);
}

static int loglin_eval(loglin *v, audit_expr e, char *err, size_t len)
{
    if (!has_log(e))
        return audit_rf_eval(v->r, e, err, len);
    loglin a, b;
    int ok = 1;
    loglin_init(&a);
    loglin_init(&b);
    switch (e->kind)
    {
    case AX_ADD: case AX_SUB:
        ok = loglin_eval(&a, e->a, err, len) && loglin_eval(&b, e->b, err, len)
             && loglin_addto(v, &a, 1) && loglin_addto(v, &b, e->kind == AX_ADD ? 1 : -1);
        break;
    case AX_NEG:
        ok = loglin_eval(&a, e->a, err, len) && loglin_addto(v, &a, -1);
        break;
    case AX_MUL:
        ok = loglin_eval(&a, e->a, err, len) && loglin_eval(&b, e->b, err, len);
        if (ok && a.n == 0) { loglin_scale(&b, a.r, 0); ok = loglin_addto(v, &b, 1); }
        else if (ok && b.n == 0) { loglin_scale(&a, b.r, 0); ok = loglin_addto(v, &a, 1); }
        else if (ok) { ok = 0; snprintf(err, len, "a product of logarithms"); }
        break;
    case AX_DIV:
        ok = !has_log(e->b) && loglin_eval(&a, e->a, err, len) && audit_rf_eval(b.r, e->b, err, len)
             && !audit_rf_is_zero(b.r);
        if (ok) { loglin_scale(&a, b.r, 1); ok = loglin_addto(v, &a, 1); }
        break;
    case AX_LOG:
        ok = !has_log(e->a) && audit_rf_eval(a.f, e->a, err, len);
        if (ok) { audit_rf_set_si(a.c, 1); a.n = 1; ok = loglin_addto(v, &a, 1); }
        break;
    default:
        ok = 0;
        snprintf(err, len, "a logarithm inside a construct the identity checker does not expand");
        break;
    }
    loglin_clear(&a);
    loglin_clear(&b);
    return ok;
}

/* An identity between expressions with logarithms: both sides as
   r + sum c_k log(f_k) (exact), terms with equal arguments merged; the
   difference vanishing term by term proves the identity. Returns 1 proven,
   0 when the logarithms cancel and a nonzero rational function is left,
   -1 not decided (logarithmic terms left over need not mean a disagreement). */
static int identity_with_logs(audit_arena_t A, const audit_env_t env, const char *lhs, const char *rhs,
                              char *err, size_t len)
{
    char pl[AUDIT_MAXPARTS][1024], pr[AUDIT_MAXPARTS][1024];
    int nl = audit_split(pl, lhs), nr = audit_split(pr, rhs), status = 1;
    if (nl != nr) { snprintf(err, len, "different numbers of parts"); return -1; }
    for (int k = 0; k < nl && status == 1; k++)
    {
        audit_expr a = audit_expr_parse(A, pl[k], err, len), b = audit_expr_parse(A, pr[k], err, len);
        a = a ? audit_expr_expand(A, a, env, err, len) : NULL;
        b = b ? audit_expr_expand(A, b, env, err, len) : NULL;
        if (!a || !b) { status = -1; break; }
        loglin d;
        loglin_init(&d);
        if (!loglin_eval(&d, audit_expr_bin(A, AX_SUB, a, b), err, len))
            status = -1;
        else
        {
            int logs_cancel = 1;
            for (int j = 0; j < d.n; j++) logs_cancel &= audit_rf_is_zero(d.c + j);
            if (!logs_cancel)
            {
                status = -1;
                snprintf(err, len, "the logarithmic terms do not cancel term by term (not decided)");
            }
            else if (!audit_rf_is_zero(d.r))
                status = 0;   /* the logarithms cancel and a nonzero rational function is left */
        }
        loglin_clear(&d);
    }
    return status;
}

/* A roots item: the product of the annihilating polynomials of the printed
   roots against the numerator of the derived side D[0]; D[1] receives that
   numerator (the corrected formula). Returns as check_version. */
static int check_roots(audit_result *res, audit_arena_t A, const audit_env_t env, const char *printed,
                       audit_rf_struct *D, int var, int want_fix, char *err, size_t len)
{
    int status = -1;
    audit_rf_t prod;
    audit_rf_init(prod);
    int ok = audit_roots_product(prod, A, env, printed, var, err, len);
    if (ok == 2)
    {
        snprintf(err, len, "the printed roots are not closed under conjugation of their inner square roots, "
                 "so they are not the complete root set of a polynomial with rational coefficients");
        status = 0;
        if (want_fix)
        {
            fmpq_mpoly_set(D[1].num, D[0].num, audit_rf_ctx());
            set_corrected(res, D + 1, 1, var);
        }
    }
    else if (ok)
    {
        audit_rf_t q;
        audit_rf_init(q);
        fmpq_mpoly_set(D[1].num, D[0].num, audit_rf_ctx());   /* numerator of the derived side */
        audit_rf_div(q, D + 1, prod);
        status = !audit_rf_has_var(q, var);
        if (!status && want_fix)
            set_corrected(res, D + 1, 1, var);
        audit_rf_clear(q);
    }
    audit_rf_clear(prod);
    return status;
}

/* One part of an identity: 1 when L - D is zero. */
static int identity_part(const audit_rf_t L, const audit_rf_t D)
{
    audit_rf_t t;
    audit_rf_init(t);
    audit_rf_sub(t, L, D);
    int agrees = audit_rf_is_zero(t);
    audit_rf_clear(t);
    return agrees;
}

/* One part of an equation: 1 when the numerator of D divided by L is free of
   the state variables. With want_fix D becomes the corrected equation. */
static int equation_part(const audit_rf_t L, audit_rf_t D, const int *vars, int nv, int want_fix)
{
    int agrees = 1;
    audit_rf_t t, num;
    audit_rf_init(t);
    audit_rf_init(num);
    fmpq_mpoly_set(num->num, D->num, audit_rf_ctx());
    if (audit_rf_is_zero(L) || !audit_rf_div(t, num, L))
        agrees = 0;
    else
        for (int v = 0; v < nv; v++)
            if (audit_rf_has_var(t, vars[v])) agrees = 0;
    /* the corrected equation: the derived numerator scaled like the printed one */
    if (want_fix)
    {
        audit_rf_t lp, ld, sc;
        audit_rf_init(lp); audit_rf_init(ld); audit_rf_init(sc);
        audit_rf_lead(lp, L, vars[0]);
        audit_rf_lead(ld, num, vars[0]);
        if (!audit_rf_is_zero(ld) && audit_rf_div(sc, lp, ld))
        {
            audit_rf_mul(sc, sc, num);
            if (fmpq_mpoly_is_one(sc->den, audit_rf_ctx()))
                audit_rf_set(num, sc);
        }
        audit_rf_set(D, num);
        audit_rf_clear(lp); audit_rf_clear(ld); audit_rf_clear(sc);
    }
    audit_rf_clear(num);
    audit_rf_clear(t);
    return agrees;
}

/* Part k of a limit: D becomes the leading term of the derived side as
   var -> 0 (zero when it vanishes there); 1 when it equals L. */
static int limit_part(const audit_rf_t L, audit_rf_t D, int k, int var, char *err, size_t len)
{
    int agrees = 1;
    slong order;
    audit_rf_t t;
    audit_rf_init(t);
    audit_rf_leading(t, &order, D, var);
    if (order < 0)
    {
        snprintf(err, len, "part %d of the derived side diverges as %s -> 0 (order %ld)", k + 1,
                 audit_rf_var_names[var], (long) order);
        agrees = 0;
    }
    else if (order > 0)
        audit_rf_set_si(t, 0);
    audit_rf_set(D, t);
    audit_rf_sub(t, L, D);
    if (!audit_rf_is_zero(t)) agrees = 0;
    audit_rf_clear(t);
    return agrees;
}

/* Checks one version (printed, reading or intended) of a formula. Returns 1
   agrees, 0 disagrees (corrected formula set when want_fix), -1 could not
   be checked (reason in err). */
static int check_version(audit_result *res, const audit_item *item, const char *printed, int want_fix,
                         char *err, size_t len)
{
    audit_arena_t A;
    audit_env_t env;
    audit_rf_struct L[AUDIT_MAXPARTS], D[AUDIT_MAXPARTS];
    int vars[8], nv = var_list(vars, item->vars), status = -1, nl = 0, nd = 0;
    audit_arena_init(A);
    for (int k = 0; k < AUDIT_MAXPARTS; k++) { audit_rf_init(L + k); audit_rf_init(D + k); }
    if (!audit_env_build(A, env, item, item->kind == AUDIT_ROOTS ? NULL : printed, err, len))
        goto out;
    nd = audit_eval_list(D, A, env, item->derived, err, len);
    if (nd < 0 && item->kind != AUDIT_IDENTITY) goto out;
    if (item->kind == AUDIT_ROOTS)
    {
        status = check_roots(res, A, env, printed, D, vars[0], want_fix, err, len);
        goto out;
    }
    char deflhs[128] = "";
    {
        char parts[AUDIT_MAXPARTS][1024];
        int n = audit_split(parts, printed);
        for (int k = 0; k < n; k++)
            audit_appendf(deflhs, sizeof deflhs, "%sP%d", k ? "; " : "", k + 1);
    }
    if (nd >= 0)
        nl = audit_eval_list(L, A, env, item->lhs ? item->lhs : deflhs, err, len);
    if ((nd < 0 || nl < 0) && item->kind == AUDIT_IDENTITY && strstr(err, "logarithm") != NULL)
    {
        status = identity_with_logs(A, env, item->lhs ? item->lhs : deflhs, item->derived, err, len);
        if (strstr(res->how, "logarithms") == NULL)
            audit_appendf(res->how, sizeof res->how, "; with logarithms: both sides as a rational function plus a "
                          "combination of logarithms of rational functions, the difference vanishing term by term");
        if (status == 0 && want_fix)
            snprintf(err, len, "not an identity");
        goto out;
    }
    if (nl < 0 || nd < 0) goto out;
    if (nl != nd)
    {
        snprintf(err, len, "the printed side has %d parts, the derived side %d", nl, nd);
        goto out;
    }
    status = 1;
    for (int k = 0; k < nl; k++)
    {
        int agrees = 1;
        if (item->kind == AUDIT_IDENTITY)
            agrees = identity_part(L + k, D + k);
        else if (item->kind == AUDIT_EQUATION)
            agrees = equation_part(L + k, D + k, vars, nv, want_fix);
        else if (item->kind == AUDIT_LIMIT)
            agrees = limit_part(L + k, D + k, k, vars[0], err, len);
        if (!agrees) status = 0;
    }
    if (status == 0 && want_fix)
        set_corrected(res, D, nd, nv > 0 && item->kind == AUDIT_EQUATION ? vars[0] : -1);
out:
    for (int k = 0; k < AUDIT_MAXPARTS; k++) { audit_rf_clear(L + k); audit_rf_clear(D + k); }
    audit_arena_clear(A);
    return status;
}

static const char *kind_how(audit_kind k)
{
    switch (k)
    {
    case AUDIT_IDENTITY:
        return "exact rational-function identity (FLINT fmpq_mpoly, all parameters symbolic): the printed side minus the side derived from (1.4) reduces to the zero numerator";
    case AUDIT_EQUATION:
        return "exact equation check (FLINT, all parameters symbolic): the numerator of the derived expression divided by the printed polynomial is free of the state variables";
    case AUDIT_ROOTS:
        return "exact roots check (FLINT): the product of the annihilating polynomials of the printed roots (nested square roots squared away) is proportional to the numerator derived from (1.4)";
    case AUDIT_LIMIT:
        return "exact series check (FLINT): the leading term, in the limit variable, of the expression derived from (1.4) equals the printed formula";
    default:
        return "";
    }
}

int audit_check_item(audit_result *res, const audit_item *item)
{
    char err[512] = "", err2[512] = "";
    double t0 = foilx_wall_seconds();
    res->item = item;
    res->verdict = AUDIT_UNDECIDED;
    res->how[0] = res->detail[0] = 0;
    res->corrected = res->corrected_latex = NULL;
    if (item->kind == AUDIT_CLAIM || item->kind == AUDIT_CONTOUR)
    {
        int st = item->claim ? item->claim(res, item) : -1;
        res->seconds = foilx_wall_seconds() - t0;
        return st;
    }
    snprintf(res->how, sizeof res->how, "%s", kind_how(item->kind));
    if (item->derived)
        audit_appendf(res->how, sizeof res->how, "; derived side: `%s`", item->derived);
    if (item->defs)
        audit_appendf(res->how, sizeof res->how, "; with `%s`", item->defs);
    int st = check_version(res, item, item->printed, item->reading == NULL, err, sizeof err);
    if (st == 1)
        res->verdict = AUDIT_AGREES;
    else
    {
        if (st < 0)
            audit_appendf(res->detail, sizeof res->detail, "The printed text as extracted could not be checked: %s. ", err);
        else
            audit_appendf(res->detail, sizeof res->detail, "The printed formula as extracted does not agree. ");
        if (item->reading != NULL)
        {
            int sr = check_version(res, item, item->reading, 1, err2, sizeof err2);
            if (sr == 1)
            {
                res->verdict = AUDIT_AGREES_LOSS;
                audit_result_clear(res);
                audit_appendf(res->detail, sizeof res->detail, "Extraction loss: %s. Reading checked: `%s`. ",
                              item->loss ? item->loss : "characters lost", item->reading);
            }
            else if (sr == 0)
            {
                res->verdict = AUDIT_DISAGREES;
                audit_appendf(res->detail, sizeof res->detail, "The reading `%s` (after correcting: %s) does not agree either. ",
                              item->reading, item->loss ? item->loss : "the extraction loss");
            }
            else
                audit_appendf(res->detail, sizeof res->detail, "The reading could not be checked: %s. ", err2);
        }
        else if (st == 0)
            res->verdict = AUDIT_DISAGREES;
        if (res->verdict == AUDIT_DISAGREES && item->intended != NULL)
        {
            audit_result tmp = *res;
            tmp.corrected = tmp.corrected_latex = NULL;
            int si = check_version(&tmp, item, item->intended, 0, err2, sizeof err2);
            audit_appendf(res->detail, sizeof res->detail, "With the likely intended `%s` the formula %s. ",
                          item->intended, si == 1 ? "agrees" : si == 0 ? "still disagrees" : "could not be checked");
        }
    }
    res->seconds = foilx_wall_seconds() - t0;
    return 0;
}

audit_result *audit_run_all(long *n, double *seconds)
{
    long count = audit_items_count();
    audit_result *res = flint_calloc(count, sizeof(audit_result));
    double t0 = foilx_wall_seconds();
    for (long k = 0; k < count; k++)
        if (audit_check_item(res + k, audit_items + k) != 0 && res[k].detail[0] == 0)
            snprintf(res[k].detail, sizeof res[k].detail, "internal error: the table entry is malformed");
    *seconds = foilx_wall_seconds() - t0;
    *n = count;
    return res;
}

void audit_results_free(audit_result *res, long n)
{
    for (long k = 0; k < n; k++)
        audit_result_clear(res + k);
    flint_free(res);
}
