/* The paper audit: every numbered and displayed formula of §§1-3 and
   Remark 3.1 of the paper, and its stated claims, checked against what foilx
   derives from the potential (1.4).

   The printed formulas are data (audit_table.c), in the notation of
   audit_expr.h. Each item names a kind of check:
   - AUDIT_IDENTITY: printed and derived sides are equal as exact rational
     functions (all parameters symbolic), a ';'-separated list side by side;
   - AUDIT_EQUATION: the printed equation P = 0 and the derived one D = 0
     agree: numerator(D)/P is free of the item's state variables;
   - AUDIT_ROOTS: the printed roots (nested square roots) are exactly the
     roots of the derived polynomial: the product of their annihilating
     polynomials is proportional to numerator(D);
   - AUDIT_LIMIT: the derived side, after the item's substitutions, tends to
     the printed one as the item's limit variable tends to 0 (leading term of
     the exact series in that variable);
   - AUDIT_CONTOUR: Sedov's formula (1.1) evaluated by certified contour
     integration (audit_contour.c) against the force derived from (1.4);
   - AUDIT_CLAIM: a claim checked by its own function (audit_claims_*.c).
   Verdicts: agrees, disagrees (with the corrected formula derived by foilx),
   agrees after correcting an extraction loss (with the reading checked), and
   undecided (with the reason). */
#ifndef FOILX_AUDIT_H
#define FOILX_AUDIT_H

#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum
{
    AUDIT_IDENTITY, AUDIT_EQUATION, AUDIT_ROOTS, AUDIT_LIMIT, AUDIT_CONTOUR, AUDIT_CLAIM
}
audit_kind;

typedef enum
{
    AUDIT_AGREES, AUDIT_DISAGREES, AUDIT_AGREES_LOSS, AUDIT_UNDECIDED
}
audit_verdict;

struct audit_result_struct;

typedef struct audit_item_struct
{
    const char *id;         /* short key, e.g. "1.5-px" */
    const char *where;      /* section and equation, e.g. "§1, (1.5)" */
    const char *statement;  /* what the paper states, in words */
    const char *printed;    /* the printed formula in the notation, as extracted (may not parse) */
    const char *reading;    /* the reading after correcting an extraction loss, or NULL */
    const char *loss;       /* what the extraction lost, or NULL */
    const char *intended;   /* a likely intended version of a misprint (reported only), or NULL */
    const char *lhs;        /* what is compared, in terms of P (the printed formula); NULL: P */
    const char *derived;    /* the derivation from (1.4) in the notation */
    const char *defs;       /* "name = expr; ..." used on both sides */
    const char *vars;       /* state variables (EQUATION, ROOTS: the main one first); limit variable (LIMIT) */
    audit_kind kind;
    int (*claim)(struct audit_result_struct *res, const struct audit_item_struct *item);
}
audit_item;

typedef struct audit_result_struct
{
    const audit_item *item;
    audit_verdict verdict;
    char how[2048];          /* how it was checked */
    char detail[4096];       /* findings */
    char *corrected;         /* corrected formula derived by foilx (readable), or NULL */
    char *corrected_latex;
    double seconds;
}
audit_result;

/* The table (audit_table.c) and its length. */
extern const audit_item audit_items[];
long audit_items_count(void);

/* Global definitions: U = (1.4) as printed, L, H, the explicit force, ... */
typedef struct
{
    const char *name, *text;
}
audit_def;
extern const audit_def audit_defs[];

/* Runs one item's check. Returns 0 (the verdict is in res; undecided is a
   verdict too), or -1 on an internal error (a malformed table entry). */
int audit_check_item(audit_result *res, const audit_item *item);
void audit_result_clear(audit_result *res);

const char *audit_verdict_name(audit_verdict v);

/* Writes all results as text, JSON or Markdown. */
void audit_report_text(FILE *fp, const audit_result *res, long n, double seconds);
void audit_report_json(FILE *fp, const audit_result *res, long n, double seconds);
void audit_report_markdown(FILE *fp, const audit_result *res, long n, double seconds);

/* Runs every item; returns the array (free with audit_results_free). */
audit_result *audit_run_all(long *n, double *seconds);
void audit_results_free(audit_result *res, long n);

#ifdef __cplusplus
}
#endif

#endif
