/* The audit's reports: text, JSON and Markdown (the Markdown is committed as
   notes/paper-audit.md, so it carries no timings and is deterministic). */
#include <string.h>
#include <stdlib.h>
#include "audit.h"
#include "audit_expr.h"
#include "output.h"

static long count_verdict(const audit_result *res, long n, audit_verdict v)
{
    long c = 0;
    for (long k = 0; k < n; k++)
        c += res[k].verdict == v;
    return c;
}

/* LaTeX of each ';'-part of a formula in the notation; 0 if it does not parse. */
static int latex_of(FILE *fp, const char *text)
{
    audit_arena_t A;
    audit_arena_init(A);
    char buf[2048], err[256];
    snprintf(buf, sizeof buf, "%s", text);
    int ok = 1, first = 1;
    char *b = NULL;
    size_t l = 0;
    FILE *m = open_memstream(&b, &l);
    for (char *part = strtok(buf, ";"); part && ok; part = strtok(NULL, ";"))
    {
        char *eq = strchr(part, '=');
        const char *lhs = NULL;
        if (eq) { *eq = 0; lhs = part; part = eq + 1; }
        audit_expr e = audit_expr_parse(A, part, err, sizeof err);
        if (e == NULL) { ok = 0; break; }
        if (!first) fputs(",\\qquad ", m);
        first = 0;
        if (lhs)
        {
            char name[AUDIT_NAME_LEN];
            if (sscanf(lhs, " %15[A-Za-z0-9_]", name) == 1) fprintf(m, "%s = ", audit_name_latex(name));
        }
        audit_expr_print_latex(m, e);
    }
    fclose(m);
    if (ok) fputs(b, fp);
    free(b);
    audit_arena_clear(A);
    return ok;
}

static void summary_line(FILE *fp, const audit_result *res, long n)
{
    fprintf(fp, "%ld items: %ld agree, %ld agree after correcting an extraction loss, %ld disagree, %ld undecided.",
            n, count_verdict(res, n, AUDIT_AGREES), count_verdict(res, n, AUDIT_AGREES_LOSS),
            count_verdict(res, n, AUDIT_DISAGREES), count_verdict(res, n, AUDIT_UNDECIDED));
}

void audit_report_text(FILE *fp, const audit_result *res, long n, double seconds)
{
    fprintf(fp, "foilx paper audit: Artemova & Lagunov (2025), §§1-3 and Remark 3.1, against (1.4).\n");
    summary_line(fp, res, n);
    fprintf(fp, " Time: %.2f s.\n\n", seconds);
    for (long k = 0; k < n; k++)
    {
        const audit_item *it = res[k].item;
        fprintf(fp, "[%s] %s  (%s)\n", audit_verdict_name(res[k].verdict), it->id, it->where);
        fprintf(fp, "  paper:     %s\n", it->statement);
        if (it->printed && it->kind != AUDIT_CLAIM)
            fprintf(fp, "  printed:   %s\n", it->printed);
        if (res[k].verdict == AUDIT_AGREES_LOSS && it->reading)
            fprintf(fp, "  reading:   %s\n", it->reading);
        fprintf(fp, "  how:       %s\n", res[k].how);
        if (res[k].detail[0])
            fprintf(fp, "  found:     %s\n", res[k].detail);
        if (res[k].corrected)
        {
            fprintf(fp, "  corrected: %s\n", res[k].corrected);
            fprintf(fp, "  LaTeX:     %s\n", res[k].corrected_latex);
        }
        fputc('\n', fp);
    }
}

void audit_report_json(FILE *fp, const audit_result *res, long n, double seconds)
{
    fprintf(fp, "{\n  \"paper\": \"Artemova & Lagunov 2025, doi:10.35634/vm250406\",\n  \"seconds\": %.3f,\n", seconds);
    fprintf(fp, "  \"counts\": {\"agrees\": %ld, \"agrees after correcting an extraction loss\": %ld, \"disagrees\": %ld, \"undecided\": %ld},\n",
            count_verdict(res, n, AUDIT_AGREES), count_verdict(res, n, AUDIT_AGREES_LOSS),
            count_verdict(res, n, AUDIT_DISAGREES), count_verdict(res, n, AUDIT_UNDECIDED));
    fprintf(fp, "  \"items\": [\n");
    for (long k = 0; k < n; k++)
    {
        const audit_item *it = res[k].item;
        fprintf(fp, "    {\"id\": "); foilx_json_string(fp, it->id);
        fprintf(fp, ", \"where\": "); foilx_json_string(fp, it->where);
        fprintf(fp, ", \"paper\": "); foilx_json_string(fp, it->statement);
        fprintf(fp, ", \"printed\": ");
        if (it->printed && it->kind != AUDIT_CLAIM) foilx_json_string(fp, it->printed); else fputs("null", fp);
        fprintf(fp, ", \"reading\": ");
        if (res[k].verdict == AUDIT_AGREES_LOSS && it->reading) foilx_json_string(fp, it->reading); else fputs("null", fp);
        fprintf(fp, ", \"how\": "); foilx_json_string(fp, res[k].how);
        fprintf(fp, ", \"verdict\": "); foilx_json_string(fp, audit_verdict_name(res[k].verdict));
        fprintf(fp, ", \"found\": "); foilx_json_string(fp, res[k].detail);
        fprintf(fp, ", \"corrected\": ");
        if (res[k].corrected) foilx_json_string(fp, res[k].corrected); else fputs("null", fp);
        fprintf(fp, ", \"corrected_latex\": ");
        if (res[k].corrected_latex) foilx_json_string(fp, res[k].corrected_latex); else fputs("null", fp);
        fprintf(fp, ", \"seconds\": %.4f}%s\n", res[k].seconds, k + 1 < n ? "," : "");
    }
    fprintf(fp, "  ]\n}\n");
}

void audit_report_markdown(FILE *fp, const audit_result *res, long n, double seconds)
{
    (void) seconds;   /* deterministic: no timings in the committed file */
    fprintf(fp, "# Paper audit\n\n"
                "Generated by `foilx audit --format markdown`; do not edit (a test fails when this file is stale).\n"
                "How the audit works: [audit.md](audit.md).\n\n"
                "Every numbered and displayed formula of §§1-3 and Remark 3.1 of Artemova & Lagunov (2025), and "
                "the claims stated there, checked against what foilx derives from the potential (1.4). ");
    summary_line(fp, res, n);
    fprintf(fp, "\n\n| item | where | verdict |\n|---|---|---|\n");
    for (long k = 0; k < n; k++)
        fprintf(fp, "| [`%s`](#%s) | %s | %s |\n", res[k].item->id, res[k].item->id, res[k].item->where,
                audit_verdict_name(res[k].verdict));
    fputc('\n', fp);
    for (long k = 0; k < n; k++)
    {
        const audit_item *it = res[k].item;
        fprintf(fp, "<a id=\"%s\"></a>\n### %s: %s\n\n", it->id, it->id, it->where);
        fprintf(fp, "**Verdict: %s.**\n\n", audit_verdict_name(res[k].verdict));
        fprintf(fp, "The paper: %s.\n\n", it->statement);
        if (it->printed && it->kind != AUDIT_CLAIM)
        {
            fprintf(fp, "Printed (as extracted, in the audit notation): `%s`\n\n", it->printed);
            char *b = NULL;
            size_t l = 0;
            FILE *m = open_memstream(&b, &l);
            int ok = latex_of(m, it->printed);
            fclose(m);
            if (ok) fprintf(fp, "$$%s$$\n\n", b);
            else fprintf(fp, "(The extracted text is not a formula: characters were lost.)\n\n");
            free(b);
        }
        if (res[k].verdict == AUDIT_AGREES_LOSS && it->reading)
        {
            fprintf(fp, "Reading checked: `%s`\n\n", it->reading);
            char *b = NULL;
            size_t l = 0;
            FILE *m = open_memstream(&b, &l);
            int ok = latex_of(m, it->reading);
            fclose(m);
            if (ok) fprintf(fp, "$$%s$$\n\n", b);
            free(b);
        }
        fprintf(fp, "How: %s.\n\n", res[k].how);
        if (res[k].detail[0])
            fprintf(fp, "Found: %s\n\n", res[k].detail);
        if (res[k].corrected)
        {
            fprintf(fp, "Corrected formula derived by foilx: `%s`\n\n", res[k].corrected);
            fprintf(fp, "$$%s$$\n\n", res[k].corrected_latex);
        }
    }
}
