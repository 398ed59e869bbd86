/* The audit's expression notation: parser, constructors, expansion,
   symbolic derivative and printers. A hand-written recursive-descent parser:
   the notation is tiny and no library offers one for FLINT trees. */
#include <ctype.h>
#include <stdlib.h>
#include <string.h>
#include "audit_expr.h"

void audit_arena_init(audit_arena_t A)
{
    A->nodes = NULL;
    A->n = A->alloc = 0;
}

void audit_arena_clear(audit_arena_t A)
{
    for (long i = 0; i < A->n; i++)
    {
        fmpq_clear(A->nodes[i]->num);
        free(A->nodes[i]);
    }
    flint_free(A->nodes);
    A->nodes = NULL;
    A->n = A->alloc = 0;
}

static audit_expr_struct *node_new(audit_arena_t A, audit_expr_kind k)
{
    if (A->n == A->alloc)
    {
        A->alloc = A->alloc ? 2 * A->alloc : 256;
        A->nodes = flint_realloc(A->nodes, A->alloc * sizeof(audit_expr_struct *));
    }
    audit_expr_struct *e = calloc(1, sizeof(audit_expr_struct));
    fmpq_init(e->num);
    e->kind = k;
    A->nodes[A->n++] = e;
    return e;
}

static int is_num(audit_expr e, long p, long q)
{
    return e->kind == AX_NUM && fmpz_equal_si(fmpq_numref(e->num), p)
           && fmpz_equal_si(fmpq_denref(e->num), q);
}

audit_expr audit_expr_num_si(audit_arena_t A, long p, long q)
{
    audit_expr_struct *e = node_new(A, AX_NUM);
    fmpq_set_si(e->num, p, (ulong) q);
    return e;
}

static audit_expr num_fmpq(audit_arena_t A, const fmpq_t c)
{
    audit_expr_struct *e = node_new(A, AX_NUM);
    fmpq_set(e->num, c);
    return e;
}

audit_expr audit_expr_sym(audit_arena_t A, const char *name)
{
    if (!strcmp(name, "i"))
        return node_new(A, AX_I);
    audit_expr_struct *e = node_new(A, AX_SYM);
    snprintf(e->name, AUDIT_NAME_LEN, "%s", name);
    return e;
}

static void fold(fmpq_t c, audit_expr_kind k, audit_expr x, audit_expr y)
{
    fmpq_t u, v;
    fmpq_init(u); fmpq_init(v);
    fmpz_set(fmpq_numref(u), fmpq_numref(x->num)); fmpz_set(fmpq_denref(u), fmpq_denref(x->num));
    fmpz_set(fmpq_numref(v), fmpq_numref(y->num)); fmpz_set(fmpq_denref(v), fmpq_denref(y->num));
    if (k == AX_ADD) fmpq_add(c, u, v);
    else if (k == AX_SUB) fmpq_sub(c, u, v);
    else if (k == AX_MUL) fmpq_mul(c, u, v);
    else fmpq_div(c, u, v);
    fmpq_clear(u); fmpq_clear(v);
}

audit_expr audit_expr_bin(audit_arena_t A, audit_expr_kind k, audit_expr x, audit_expr y)
{
    /* fold constants and the neutral elements */
    if (x->kind == AX_NUM && y->kind == AX_NUM && k != AX_PM && !(k == AX_DIV && fmpq_is_zero(y->num)))
    {
        fmpq_t c;
        fmpq_init(c);
        fold(c, k, x, y);
        audit_expr r = num_fmpq(A, c);
        fmpq_clear(c);
        return r;
    }
    if (k == AX_ADD && is_num(x, 0, 1)) return y;
    if ((k == AX_ADD || k == AX_SUB) && is_num(y, 0, 1)) return x;
    if (k == AX_SUB && is_num(x, 0, 1)) return audit_expr_un(A, AX_NEG, y);
    if (k == AX_MUL && (is_num(x, 0, 1) || is_num(y, 0, 1))) return audit_expr_num_si(A, 0, 1);
    if (k == AX_MUL && is_num(x, 1, 1)) return y;
    if ((k == AX_MUL || k == AX_DIV) && is_num(y, 1, 1)) return x;
    if (k == AX_DIV && is_num(x, 0, 1)) return x;
    audit_expr_struct *e = node_new(A, k);
    e->a = x;
    e->b = y;
    return e;
}

audit_expr audit_expr_un(audit_arena_t A, audit_expr_kind k, audit_expr x)
{
    if (k == AX_NEG && x->kind == AX_NUM)
    {
        fmpq_t c;
        fmpq_init(c);
        fmpq_neg(c, x->num);
        audit_expr r = num_fmpq(A, c);
        fmpq_clear(c);
        return r;
    }
    if (k == AX_NEG && x->kind == AX_NEG)
        return x->a;
    if (k == AX_CONJ && x->kind == AX_NUM)
        return x;
    audit_expr_struct *e = node_new(A, k);
    e->a = x;
    return e;
}

audit_expr audit_expr_pow(audit_arena_t A, audit_expr x, long n)
{
    if (n == 1) return x;
    if (n == 0) return audit_expr_num_si(A, 1, 1);
    if (is_num(x, 0, 1) && n > 0) return x;
    if (is_num(x, 1, 1)) return x;
    audit_expr_struct *e = node_new(A, AX_POW);
    e->a = x;
    e->exp = n;
    return e;
}

/* ---------------------------------------------------------------- parser */

typedef struct
{
    audit_arena_struct *A;
    const char *s, *p;
    char *err;
    size_t err_len;
    int failed;
}
parser;

static void fail(parser *P, const char *what)
{
    if (!P->failed)
        snprintf(P->err, P->err_len, "%s at position %ld of '%s'", what, (long) (P->p - P->s), P->s);
    P->failed = 1;
}

static void skip(parser *P)
{
    while (isspace((unsigned char) *P->p)) P->p++;
}

static int accept(parser *P, const char *tok)
{
    skip(P);
    size_t n = strlen(tok);
    if (!strncmp(P->p, tok, n))
    {
        P->p += n;
        return 1;
    }
    return 0;
}

static audit_expr parse_expr(parser *P);
static audit_expr parse_unary(parser *P);
static audit_expr parse_term(parser *P);

static int parse_name(parser *P, char *buf)
{
    skip(P);
    size_t n = 0;
    if (!isalpha((unsigned char) *P->p))
        return 0;
    while (isalnum((unsigned char) *P->p) || *P->p == '_')
    {
        if (n + 1 < AUDIT_NAME_LEN) buf[n++] = *P->p;
        P->p++;
    }
    buf[n] = 0;
    return 1;
}

static audit_expr parse_primary(parser *P)
{
    skip(P);
    if (P->failed) return NULL;
    if (isdigit((unsigned char) *P->p) || *P->p == '.')
    {
        const char *q = P->p;
        while (isdigit((unsigned char) *q) || *q == '.') q++;
        char buf[64];
        size_t n = (size_t) (q - P->p);
        if (n >= sizeof buf) { fail(P, "number too long"); return NULL; }
        memcpy(buf, P->p, n);
        buf[n] = 0;
        /* decimal: digits before and after the point */
        char *dot = strchr(buf, '.');
        fmpz_t num, den;
        fmpz_init(num); fmpz_init(den);
        fmpz_one(den);
        if (dot) { memmove(dot, dot + 1, strlen(dot)); for (size_t k = (size_t) (q - P->p) - (size_t) (dot - buf) - 1; k > 0; k--) fmpz_mul_ui(den, den, 10); }
        if (fmpz_set_str(num, buf, 10) != 0) { fmpz_clear(num); fmpz_clear(den); fail(P, "bad number"); return NULL; }
        audit_expr_struct *e = node_new(P->A, AX_NUM);
        fmpq_set_fmpz_frac(e->num, num, den);
        fmpz_clear(num); fmpz_clear(den);
        P->p = q;
        return e;
    }
    if (accept(P, "("))
    {
        audit_expr e = parse_expr(P);
        if (!accept(P, ")")) fail(P, "expected ')'");
        return e;
    }
    if (accept(P, "|"))
    {
        audit_expr e = parse_expr(P);
        if (!accept(P, "|")) fail(P, "expected '|'");
        return P->failed ? NULL : audit_expr_un(P->A, AX_ABS, e);
    }
    char name[AUDIT_NAME_LEN];
    if (!parse_name(P, name))
    {
        fail(P, "expected a number, a name or '('");
        return NULL;
    }
    static const struct { const char *n; audit_expr_kind k; } funs[] = {
        { "log", AX_LOG }, { "ln", AX_LOG }, { "sqrt", AX_SQRT }, { "conj", AX_CONJ }, { "abs", AX_ABS },
        { "ddt", AX_DDT }
    };
    for (size_t f = 0; f < sizeof funs / sizeof funs[0]; f++)
        if (!strcmp(name, funs[f].n))
        {
            if (!accept(P, "(")) { fail(P, "expected '(' after a function name"); return NULL; }
            audit_expr e = parse_expr(P);
            if (!accept(P, ")")) fail(P, "expected ')'");
            return P->failed ? NULL : audit_expr_un(P->A, funs[f].k, e);
        }
    if (!strcmp(name, "diff") || !strcmp(name, "at"))
    {
        int at = !strcmp(name, "at");
        if (!accept(P, "(")) { fail(P, "expected '('"); return NULL; }
        audit_expr e = parse_expr(P), v = NULL;
        char var[AUDIT_NAME_LEN];
        if (!accept(P, ",") || !parse_name(P, var)) fail(P, "expected ', variable'");
        if (at && !accept(P, ",")) fail(P, "expected ', value'");
        if (at) v = parse_expr(P);
        if (!accept(P, ")")) fail(P, "expected ')'");
        if (P->failed) return NULL;
        audit_expr_struct *d = node_new(P->A, at ? AX_AT : AX_DIFF);
        strcpy(d->name, var);
        d->a = e;
        d->b = v;
        return d;
    }
    return audit_expr_sym(P->A, name);
}

static audit_expr parse_power(parser *P)
{
    audit_expr base = parse_primary(P);
    if (P->failed) return NULL;
    if (accept(P, "^"))
    {
        skip(P);
        int paren = accept(P, "("), sign = 1;
        if (accept(P, "-")) sign = -1;
        skip(P);
        if (!isdigit((unsigned char) *P->p)) { fail(P, "expected an integer exponent"); return NULL; }
        long n = strtol(P->p, (char **) &P->p, 10);
        if (paren && !accept(P, ")")) { fail(P, "expected ')'"); return NULL; }
        return audit_expr_pow(P->A, base, sign * n);
    }
    return base;
}

static audit_expr parse_unary(parser *P)
{
    if (accept(P, "+-"))
    {
        /* +- scopes over the whole term: +-R*sqrt(2) is +-(R*sqrt(2)) */
        audit_expr e = parse_term(P);
        return P->failed ? NULL : audit_expr_bin(P->A, AX_PM, audit_expr_num_si(P->A, 0, 1), e);
    }
    if (accept(P, "-"))
    {
        audit_expr e = parse_unary(P);
        return P->failed ? NULL : audit_expr_un(P->A, AX_NEG, e);
    }
    return parse_power(P);
}

static audit_expr parse_term(parser *P)
{
    audit_expr e = parse_unary(P);
    while (!P->failed)
    {
        int mul = 0;
        if (accept(P, "*")) mul = 1;
        else if (!accept(P, "/")) break;
        audit_expr d = parse_unary(P);
        if (P->failed || d == NULL) { P->failed = 1; return NULL; }
        if (mul)
            e = audit_expr_bin(P->A, AX_MUL, e, d);
        else
        {
            audit_expr_struct *q = node_new(P->A, AX_DIV);  /* no folding: keep 1/0 visible */
            q->a = e;
            q->b = d;
            e = q;
        }
    }
    return P->failed ? NULL : e;
}

static audit_expr parse_expr(parser *P)
{
    audit_expr e = parse_term(P);
    while (!P->failed)
    {
        audit_expr_kind k;
        if (accept(P, "+-")) k = AX_PM;
        else if (accept(P, "+")) k = AX_ADD;
        else if (accept(P, "-")) k = AX_SUB;
        else break;
        audit_expr t = parse_term(P);
        if (P->failed || t == NULL) { P->failed = 1; return NULL; }
        e = audit_expr_bin(P->A, k, e, t);
    }
    return P->failed ? NULL : e;
}

audit_expr audit_expr_parse(audit_arena_t A, const char *text, char *err, size_t err_len)
{
    parser P = { A, text, text, err, err_len, 0 };
    audit_expr e = parse_expr(&P);
    skip(&P);
    if (!P.failed && *P.p)
        fail(&P, "unexpected character");
    return P.failed ? NULL : e;
}

/* ------------------------------------------------------------ expansion */

void audit_env_init(audit_env_t env)
{
    env->n = 0;
}

int audit_env_set(audit_env_t env, const char *name, audit_expr value)
{
    for (int k = 0; k < env->n; k++)
        if (!strcmp(env->name[k], name))
        {
            env->value[k] = value;
            return 1;
        }
    if (env->n == AUDIT_ENV_MAX)
        return 0;
    snprintf(env->name[env->n], AUDIT_NAME_LEN, "%s", name);
    env->value[env->n++] = value;
    return 1;
}

int audit_expr_has_sym(audit_expr e, const char *v)
{
    if (e == NULL) return 0;
    if (e->kind == AX_SYM) return !strcmp(e->name, v);
    return audit_expr_has_sym(e->a, v) || audit_expr_has_sym(e->b, v);
}

audit_expr audit_expr_subs(audit_arena_t A, audit_expr e, const char *v, audit_expr value)
{
    if (!audit_expr_has_sym(e, v))
        return e;
    switch (e->kind)
    {
    case AX_SYM: return value;
    case AX_POW: return audit_expr_pow(A, audit_expr_subs(A, e->a, v, value), e->exp);
    case AX_NEG: case AX_LOG: case AX_SQRT: case AX_CONJ: case AX_ABS: case AX_DDT:
        return audit_expr_un(A, e->kind, audit_expr_subs(A, e->a, v, value));
    case AX_DIV:
    {
        audit_expr n = audit_expr_subs(A, e->a, v, value);
        if (is_num(n, 0, 1))
            return n;   /* 0/d: the factor drops out (a vanishing d is caught where d is used alone) */
        audit_expr_struct *q = node_new(A, AX_DIV);
        q->a = n;
        q->b = audit_expr_subs(A, e->b, v, value);
        return q;
    }
    default:
        return audit_expr_bin(A, e->kind, audit_expr_subs(A, e->a, v, value),
                              audit_expr_subs(A, e->b, v, value));
    }
}

static audit_expr expand_rec(audit_arena_t A, audit_expr e, const audit_env_t env, int depth,
                             char *err, size_t err_len)
{
    if (e == NULL) return NULL;
    if (depth > 64)
    {
        snprintf(err, err_len, "definitions nest too deeply (a cycle?)");
        return NULL;
    }
    audit_expr x, y;
    switch (e->kind)
    {
    case AX_NUM: case AX_I: return e;
    case AX_SYM:
        for (int k = env->n - 1; k >= 0; k--)
            if (!strcmp(env->name[k], e->name))
                return expand_rec(A, env->value[k], env, depth + 1, err, err_len);
        return e;
    case AX_DIFF:
        x = expand_rec(A, e->a, env, depth + 1, err, err_len);
        return x ? audit_expr_diff(A, x, e->name) : NULL;
    case AX_AT:
        x = expand_rec(A, e->a, env, depth + 1, err, err_len);
        y = expand_rec(A, e->b, env, depth + 1, err, err_len);
        return (x && y) ? audit_expr_subs(A, x, e->name, y) : NULL;
    case AX_POW:
        x = expand_rec(A, e->a, env, depth + 1, err, err_len);
        if (x == NULL) return NULL;
        if (x->kind == AX_ABS && e->exp % 2 == 0)
            return audit_expr_pow(A, audit_expr_bin(A, AX_MUL, x->a, audit_expr_un(A, AX_CONJ, x->a)),
                                  e->exp / 2);
        return audit_expr_pow(A, x, e->exp);
    case AX_NEG: case AX_LOG: case AX_SQRT: case AX_CONJ: case AX_ABS:
        x = expand_rec(A, e->a, env, depth + 1, err, err_len);
        return x ? audit_expr_un(A, e->kind, x) : NULL;
    case AX_DDT:
    {
        static const char *q[4] = { "x", "y", "vx", "vy" }, *dq[4] = { "vx", "vy", "ax", "ay" };
        x = expand_rec(A, e->a, env, depth + 1, err, err_len);
        if (x == NULL) return NULL;
        audit_expr sum = audit_expr_num_si(A, 0, 1);
        for (int k = 0; k < 4; k++)
            sum = audit_expr_bin(A, AX_ADD, sum, audit_expr_bin(A, AX_MUL, audit_expr_diff(A, x, q[k]),
                                                                audit_expr_sym(A, dq[k])));
        return sum;
    }
    case AX_DIV:
    {
        x = expand_rec(A, e->a, env, depth + 1, err, err_len);
        y = expand_rec(A, e->b, env, depth + 1, err, err_len);
        if (!x || !y) return NULL;
        audit_expr_struct *q = node_new(A, AX_DIV);
        q->a = x;
        q->b = y;
        return q;
    }
    default:
        x = expand_rec(A, e->a, env, depth + 1, err, err_len);
        y = expand_rec(A, e->b, env, depth + 1, err, err_len);
        return (x && y) ? audit_expr_bin(A, e->kind, x, y) : NULL;
    }
}

audit_expr audit_expr_expand(audit_arena_t A, audit_expr e, const audit_env_t env,
                             char *err, size_t err_len)
{
    err[0] = 0;
    audit_expr r = expand_rec(A, e, env, 0, err, err_len);
    if (r == NULL && !err[0])
        snprintf(err, err_len, "cannot expand the expression");
    return r;
}

audit_expr audit_expr_diff(audit_arena_t A, audit_expr e, const char *v)
{
    if (!audit_expr_has_sym(e, v))
        return audit_expr_num_si(A, 0, 1);
    audit_expr da, db;
    switch (e->kind)
    {
    case AX_SYM: return audit_expr_num_si(A, 1, 1);
    case AX_ADD: case AX_SUB: case AX_PM:
        return audit_expr_bin(A, e->kind, audit_expr_diff(A, e->a, v), audit_expr_diff(A, e->b, v));
    case AX_NEG: case AX_CONJ:  /* every variable is real */
        return audit_expr_un(A, e->kind, audit_expr_diff(A, e->a, v));
    case AX_MUL:
        da = audit_expr_diff(A, e->a, v);
        db = audit_expr_diff(A, e->b, v);
        return audit_expr_bin(A, AX_ADD, audit_expr_bin(A, AX_MUL, da, e->b),
                              audit_expr_bin(A, AX_MUL, e->a, db));
    case AX_DIV:
        /* (a/b)' = a'/b - a b'/b^2 */
        da = audit_expr_diff(A, e->a, v);
        db = audit_expr_diff(A, e->b, v);
        return audit_expr_bin(A, AX_SUB, audit_expr_bin(A, AX_DIV, da, e->b),
                              audit_expr_bin(A, AX_DIV, audit_expr_bin(A, AX_MUL, e->a, db),
                                             audit_expr_pow(A, e->b, 2)));
    case AX_POW:
        return audit_expr_bin(A, AX_MUL,
                              audit_expr_bin(A, AX_MUL, audit_expr_num_si(A, e->exp, 1),
                                             audit_expr_pow(A, e->a, e->exp - 1)),
                              audit_expr_diff(A, e->a, v));
    case AX_LOG:
        return audit_expr_bin(A, AX_DIV, audit_expr_diff(A, e->a, v), e->a);
    case AX_SQRT:
        return audit_expr_bin(A, AX_DIV, audit_expr_diff(A, e->a, v),
                              audit_expr_bin(A, AX_MUL, audit_expr_num_si(A, 2, 1), e));
    case AX_ABS:
        /* |f|' = Re(conj(f) f')/|f|, kept in the notation as (f' conj f + f conj f')/(2|f|) */
        da = audit_expr_diff(A, e->a, v);
        return audit_expr_bin(A, AX_DIV,
                              audit_expr_bin(A, AX_ADD, audit_expr_bin(A, AX_MUL, da, audit_expr_un(A, AX_CONJ, e->a)),
                                             audit_expr_bin(A, AX_MUL, e->a, audit_expr_un(A, AX_CONJ, da))),
                              audit_expr_bin(A, AX_MUL, audit_expr_num_si(A, 2, 1), e));
    default:
        return audit_expr_num_si(A, 0, 1);
    }
}

/* ------------------------------------------------------------- printers */

static int prec_of(audit_expr e)
{
    switch (e->kind)
    {
    case AX_ADD: case AX_SUB: case AX_PM: return 1;
    case AX_MUL: case AX_DIV: return 2;
    case AX_NEG: return 3;
    case AX_POW: return 4;
    case AX_NUM: return fmpz_is_one(fmpq_denref(e->num)) ? (fmpz_sgn(fmpq_numref(e->num)) < 0 ? 3 : 5) : 2;
    default: return 5;
    }
}

static void print_rec(FILE *fp, audit_expr e, int latex, int ctx);

static void print_sub(FILE *fp, audit_expr e, int latex, int need)
{
    if (prec_of(e) < need)
    {
        fputs(latex ? "\\left(" : "(", fp);
        print_rec(fp, e, latex, 0);
        fputs(latex ? "\\right)" : ")", fp);
    }
    else
        print_rec(fp, e, latex, need);
}

const char *audit_name_latex(const char *n)
{
    static const char *map[][2] = {
        { "rho", "\\rho" }, { "pi", "\\pi" }, { "mu", "\\mu" }, { "q1", "q_1" }, { "q2", "q_2" },
        { "phi", "\\varphi" }, { "pphi", "p_\\varphi" }, { "pr", "p_r" }, { "px", "p_x" },
        { "py", "p_y" }, { "vx", "\\dot x_c" }, { "vy", "\\dot y_c" }, { "ax", "\\ddot x_c" },
        { "ay", "\\ddot y_c" }, { "x", "x_c" }, { "y", "y_c" }, { "zc", "z_c" }, { "rp", "r_+" },
        { "rm", "r_-" }, { "udot", "\\dot u" }, { "zd", "z_d^*" }, { "theta", "\\theta" }
    };
    for (size_t k = 0; k < sizeof map / sizeof map[0]; k++)
        if (!strcmp(n, map[k][0]))
            return map[k][1];
    return n;
}

static void print_rec(FILE *fp, audit_expr e, int latex, int ctx)
{
    (void) ctx;
    switch (e->kind)
    {
    case AX_NUM:
        if (latex && !fmpz_is_one(fmpq_denref(e->num)))
        {
            if (fmpz_sgn(fmpq_numref(e->num)) < 0) fputc('-', fp);
            fputs("\\frac{", fp);
            fmpz_t t; fmpz_init(t); fmpz_abs(t, fmpq_numref(e->num));
            fmpz_fprint(fp, t);
            fmpz_clear(t);
            fputs("}{", fp); fmpz_fprint(fp, fmpq_denref(e->num)); fputs("}", fp);
        }
        else
            fmpq_fprint(fp, e->num);
        break;
    case AX_SYM: fputs(latex ? audit_name_latex(e->name) : e->name, fp); break;
    case AX_I: fputs("i", fp); break;
    case AX_ADD: case AX_SUB: case AX_PM:
        print_sub(fp, e->a, latex, 1);
        fputs(e->kind == AX_ADD ? " + " : e->kind == AX_SUB ? " - " : (latex ? " \\pm " : " +- "), fp);
        print_sub(fp, e->b, latex, 2);
        break;
    case AX_MUL:
        print_sub(fp, e->a, latex, 2);
        fputs(latex ? " " : "*", fp);
        print_sub(fp, e->b, latex, 3);
        break;
    case AX_DIV:
        if (latex)
        {
            fputs("\\frac{", fp); print_rec(fp, e->a, 1, 0);
            fputs("}{", fp); print_rec(fp, e->b, 1, 0); fputs("}", fp);
        }
        else
        {
            print_sub(fp, e->a, 0, 2);
            fputs("/", fp);
            print_sub(fp, e->b, 0, 3);
        }
        break;
    case AX_NEG: fputs("-", fp); print_sub(fp, e->a, latex, 3); break;
    case AX_POW:
        print_sub(fp, e->a, latex, 5);
        if (latex) fprintf(fp, "^{%ld}", e->exp);
        else if (e->exp < 0) fprintf(fp, "^(%ld)", e->exp);
        else fprintf(fp, "^%ld", e->exp);
        break;
    case AX_LOG:
        fputs(latex ? "\\ln\\left(" : "log(", fp); print_rec(fp, e->a, latex, 0);
        fputs(latex ? "\\right)" : ")", fp);
        break;
    case AX_SQRT:
        fputs(latex ? "\\sqrt{" : "sqrt(", fp); print_rec(fp, e->a, latex, 0); fputs(latex ? "}" : ")", fp);
        break;
    case AX_CONJ:
        fputs(latex ? "\\overline{" : "conj(", fp); print_rec(fp, e->a, latex, 0); fputs(latex ? "}" : ")", fp);
        break;
    case AX_ABS:
        fputs(latex ? "\\left|" : "|", fp); print_rec(fp, e->a, latex, 0); fputs(latex ? "\\right|" : "|", fp);
        break;
    case AX_DIFF:
        if (latex) { fprintf(fp, "\\frac{\\partial}{\\partial %s}\\left(", audit_name_latex(e->name)); print_rec(fp, e->a, 1, 0); fputs("\\right)", fp); }
        else { fputs("diff(", fp); print_rec(fp, e->a, 0, 0); fprintf(fp, ", %s)", e->name); }
        break;
    case AX_DDT:
        fputs(latex ? "\\frac{d}{dt}\\left(" : "ddt(", fp); print_rec(fp, e->a, latex, 0); fputs(latex ? "\\right)" : ")", fp);
        break;
    case AX_AT:
        if (latex) { fputs("\\left.", fp); print_sub(fp, e->a, 1, 5); fprintf(fp, "\\right|_{%s = ", audit_name_latex(e->name)); print_rec(fp, e->b, 1, 0); fputs("}", fp); }
        else { fputs("at(", fp); print_rec(fp, e->a, 0, 0); fprintf(fp, ", %s, ", e->name); print_rec(fp, e->b, 0, 0); fputs(")", fp); }
        break;
    }
}

void audit_expr_print(FILE *fp, audit_expr e)
{
    print_rec(fp, e, 0, 0);
}

void audit_expr_print_latex(FILE *fp, audit_expr e)
{
    print_rec(fp, e, 1, 0);
}
