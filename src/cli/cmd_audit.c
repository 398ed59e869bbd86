/* foilx audit: the paper audit (see src/audit.h and notes/audit.md). */
#include <stdio.h>
#include <string.h>
#include "audit.h"
#include "audit_rf.h"
#include "cli.h"
#include "cmd_reproduce.h"
#include "commands.h"
#include "output.h"

static const char usage_text[] =
    "Usage: foilx audit [--format text|json|markdown] [--out FILE]\n\n"
    "Checks every numbered and displayed formula of §§1-3 and Remark 3.1 of the paper, and its\n"
    "stated claims, against what foilx derives from the potential (1.4): exact rational-function\n"
    "identities with all parameters symbolic (FLINT), certified contour integrals of Sedov's\n"
    "formula (1.1) (Arb), exact series in a for the dipole limit, and proofs of the claims where a\n"
    "short argument exists (otherwise certification on a stated parameter set). Each item gets a\n"
    "verdict: agrees, disagrees (with the corrected formula derived by foilx, readable and LaTeX),\n"
    "agrees after correcting an extraction loss (with the reading checked), or undecided.\n"
    "The Markdown output is notes/paper-audit.md. Parameters are symbolic; no options needed.";

static const cli_opt opts[] = {
    { "format", "FMT", "text, json or markdown (default text)" },
    { "out", "FILE", "write to FILE instead of standard output" },
    { NULL, NULL, NULL }
};

static int write_results(const char *path, const char *fmt, const audit_result *res, long n, double seconds)
{
    foilx_outfile_t o;
    FILE *fp = foilx_outfile_open(o, path);
    if (fp == NULL)
        return 1;
    if (!strcmp(fmt, "json")) audit_report_json(fp, res, n, seconds);
    else if (!strcmp(fmt, "markdown")) audit_report_markdown(fp, res, n, seconds);
    else audit_report_text(fp, res, n, seconds);
    return foilx_outfile_commit(o) == 0 ? 0 : 1;
}

/* The reproduce job: the audit as Markdown and JSON in r->outdir. */
int reproduce_audit(reproduce_t r)
{
    long n;
    double seconds;
    char path[4096];
    audit_result *res = audit_run_all(&n, &seconds);
    reproduce_path(path, sizeof path, r, "paper-audit.md");
    int st = write_results(path, "markdown", res, n, seconds);
    if (st == 0)
    {
        reproduce_add_file(r, "paper-audit.md", "the paper audit (as notes/paper-audit.md)");
        reproduce_path(path, sizeof path, r, "paper-audit.json");
        st = write_results(path, "json", res, n, seconds);
    }
    if (st == 0)
    {
        reproduce_add_file(r, "paper-audit.json", "the paper audit as JSON (with timings)");
        long c[4] = { 0 };
        for (long k = 0; k < n; k++) c[res[k].verdict]++;
        reproduce_add_text(r, "%ld items checked against (1.4) in %.2f s: %ld agree, %ld agree after correcting an "
                           "extraction loss, %ld disagree, %ld undecided.", n, seconds, c[AUDIT_AGREES],
                           c[AUDIT_AGREES_LOSS], c[AUDIT_DISAGREES], c[AUDIT_UNDECIDED]);
    }
    audit_results_free(res, n);
    audit_rf_ctx_clear();
    return st;
}

int cmd_audit(int argc, char **argv)
{
    cli_t c;
    const char *fmt;
    int st = cli_parse(c, "audit", usage_text, opts, argc, argv);
    if (st)
        return st == 1 ? 0 : st;
    if (!cli_choice(&fmt, c, "format", "text", "text|json|markdown"))
        return FOILX_EXIT_USAGE;
    const char *out = cli_str(c, "out", "-"), *what = "--out";
    long n;
    if (!cli_outputs(c, 1, &out, &what))
        return FOILX_EXIT_USAGE;
    double seconds;
    audit_result *res = audit_run_all(&n, &seconds);
    st = write_results(out, fmt, res, n, seconds);
    audit_results_free(res, n);
    audit_rf_ctx_clear();
    if (st != 0)
        return cli_write_error(c, out);
    return st;
}
