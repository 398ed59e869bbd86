/* The audit's expression notation: a small, readable infix language in which
   the paper's printed formulas are transcribed (audit_table.c), parsed into
   trees that the checkers turn into exact rational functions (audit_rf.h) or
   evaluate in ball arithmetic (audit_contour.c).

   Notation: numbers (integers, decimals), names ([A-Za-z][A-Za-z0-9_]*), the
   imaginary unit `i`, + - * / ^ (integer exponents, also negative: x^(-2)),
   parentheses, `+-` (plus-or-minus, for printed roots), and the functions
   log(E), sqrt(E), conj(E), abs(E) or |E|, diff(E, v) (derivative in the
   variable v), at(E, v, V) (substitute V for v after expanding E), ddt(E)
   (time derivative along a motion of the foil's centre: the chain rule with
   x' = vx, y' = vy, vx' = ax, vy' = ay).

   Trees are immutable and shared; every node lives in an arena that is freed
   as a whole (audit_arena_clear). */
#ifndef FOILX_AUDIT_EXPR_H
#define FOILX_AUDIT_EXPR_H

#include <stdio.h>
#include <flint/fmpq.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum
{
    AX_NUM, AX_SYM, AX_I, AX_ADD, AX_SUB, AX_MUL, AX_DIV, AX_NEG, AX_POW, AX_PM,
    AX_LOG, AX_SQRT, AX_CONJ, AX_ABS, AX_DIFF, AX_AT, AX_DDT
}
audit_expr_kind;

#define AUDIT_NAME_LEN 16

typedef struct audit_expr_struct
{
    audit_expr_kind kind;
    fmpq_t num;                     /* AX_NUM */
    char name[AUDIT_NAME_LEN];      /* AX_SYM; the variable of AX_DIFF, AX_AT */
    long exp;                       /* AX_POW */
    const struct audit_expr_struct *a, *b;  /* operands (b: the value of AX_AT) */
}
audit_expr_struct;

typedef const audit_expr_struct *audit_expr;

typedef struct
{
    audit_expr_struct **nodes;
    long n, alloc;
}
audit_arena_struct;

typedef audit_arena_struct audit_arena_t[1];

void audit_arena_init(audit_arena_t A);
void audit_arena_clear(audit_arena_t A);

/* Parses text. Returns the tree, or NULL with a one-line message in err
   (naming the position) when the text is not in the notation. */
audit_expr audit_expr_parse(audit_arena_t A, const char *text, char *err, size_t err_len);

/* Constructors (folding 0 and 1 so derivatives stay small). */
audit_expr audit_expr_num_si(audit_arena_t A, long p, long q);
audit_expr audit_expr_sym(audit_arena_t A, const char *name);
audit_expr audit_expr_bin(audit_arena_t A, audit_expr_kind k, audit_expr x, audit_expr y);
audit_expr audit_expr_un(audit_arena_t A, audit_expr_kind k, audit_expr x);
audit_expr audit_expr_pow(audit_arena_t A, audit_expr x, long n);

/* Definitions used when expanding: name = tree (e.g. U = the printed (1.4),
   zc = x + i*y, rp = sqrt((a + x)^2 + y^2)). */
#define AUDIT_ENV_MAX 32
typedef struct
{
    int n;
    char name[AUDIT_ENV_MAX][AUDIT_NAME_LEN];
    audit_expr value[AUDIT_ENV_MAX];
}
audit_env_struct;

typedef audit_env_struct audit_env_t[1];

void audit_env_init(audit_env_t env);
/* Adds or replaces a definition; returns 0 when the table is full. */
int audit_env_set(audit_env_t env, const char *name, audit_expr value);

/* Substitutes the definitions of env (recursively: a definition may use
   earlier ones), performs diff and at, and rewrites |E|^(2k) as
   (E*conj(E))^k. The result contains no AX_DIFF, AX_AT or defined names.
   Returns NULL (with err) for a definition cycle or an unknown construct. */
audit_expr audit_expr_expand(audit_arena_t A, audit_expr e, const audit_env_t env,
                             char *err, size_t err_len);

/* Symbolic derivative of an expanded tree in the real variable v. */
audit_expr audit_expr_diff(audit_arena_t A, audit_expr e, const char *v);

/* Replaces the variable v by the tree value. */
audit_expr audit_expr_subs(audit_arena_t A, audit_expr e, const char *v, audit_expr value);

/* 1 if the tree contains the name v. */
int audit_expr_has_sym(audit_expr e, const char *v);

/* Writes the tree readably (the notation itself) or in LaTeX. */
void audit_expr_print(FILE *fp, audit_expr e);
void audit_expr_print_latex(FILE *fp, audit_expr e);
/* LaTeX spelling of a variable name (rho -> \rho, q1 -> q_1, ...). */
const char *audit_name_latex(const char *name);

#ifdef __cplusplus
}
#endif

#endif
