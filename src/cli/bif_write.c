/* Text, JSON and LaTeX output of the certified bifurcation table, from the
   public result (foilx_bifurcation.h): the writer of the command line, a
   client of the public API. */
#include <stdlib.h>
#include <string.h>
#include <foilx/foilx.h>
#include "cli_client.h"
#include "bif_write.h"

static char *q_str(const fmpq_t q)
{
    return fmpq_get_str(NULL, 10, q);
}

static const char *status_word(foilx_status s)
{
    return s == FOILX_OK ? "certified" : s == FOILX_UNDECIDED ? "undecided" : "refused";
}

/* a ball's midpoint alone (a value for tables and plots, not an enclosure)
   and its radius for that midpoint (malloc'ed) */
static char *mid_str(const arb_t x, slong digits)
{
    char *m = NULL;
    foilx_ball_get_strs(&m, NULL, x, digits);
    return m;
}

static char *rad_str(const arb_t x, slong digits)
{
    char *r = NULL;
    foilx_ball_get_strs(NULL, &r, x, digits);
    return r;
}

static const char *eq_word(long n)
{
    return n == 1 || n == -1 ? "equilibrium" : "equilibria";
}

static void types_text(char *buf, size_t n, const foilx_cell_struct *c)
{
    snprintf(buf, n, "%ld saddle, %ld maximum, %ld minimum%s", (long) c->n_saddle, (long) c->n_max,
             (long) c->n_min, c->n_type_undecided ? ", some undecided" : "");
}

/* what changes across a critical value, from the certified counts on both sides */
static void event_text(char *buf, size_t n, const foilx_cell_struct *l, const foilx_cell_struct *r)
{
    long da = (long) (r->n_axis - l->n_axis), doff = (long) (r->n_off - l->n_off);
    long ds = (long) (r->n_saddle - l->n_saddle), dm = (long) (r->n_max - l->n_max), dn = (long) (r->n_min - l->n_min);
    size_t u = 0;
    buf[0] = '\0';
    if (da == 0 && doff == 0 && ds == 0 && dm == 0 && dn == 0)
    {
        snprintf(buf, n, "nothing changes (a potential value only)");
        return;
    }
    if (doff)
        u += snprintf(buf + u, n - u, "%ld off-axis %s %s", labs(doff), eq_word(doff), doff > 0 ? "born" : "vanish");
    if (da)
        u += snprintf(buf + u, u < n ? n - u : 0, "%s%ld on-axis %s %s", u ? ", " : "", labs(da), eq_word(da),
                      da > 0 ? "born" : "vanish");
    if (u < n)
        u += snprintf(buf + u, n - u, "%stypes: saddle %+ld, maximum %+ld, minimum %+ld", u ? "; " : "", ds, dm, dn);
    if (da == 0 && doff == 0 && u < n)
        snprintf(buf + u, n - u, " (the count is unchanged: a type change)");
}

static void cell_bounds(char *l, char *u, size_t n, const foilx_bifurcation_t T, slong i,
                        const char *lo, const char *hi)
{
    if (i == 0)
        snprintf(l, n, "%s", lo);
    else
        snprintf(l, n, "c%ld", (long) i);
    if (i == T->ncrit)
        snprintf(u, n, "%s", T->hi_inf ? "inf" : hi);
    else
        snprintf(u, n, "c%ld", (long) i + 1);
}

/* the equilibria at a critical value itself, when counted */
static void at_value_text(char *buf, size_t n, const foilx_critical_value_struct *c)
{
    if (c->at_status != FOILX_OK)
    {
        snprintf(buf, n, "%s", c->at_text);
        return;
    }
    char d[48] = "";
    if (c->at_n_degenerate > 0)
        snprintf(d, sizeof d, ", %ld degenerate", (long) c->at_n_degenerate);
    snprintf(buf, n, "%ld %s (%ld on y = 0, %ld off it): %ld saddle, %ld maximum, %ld minimum%s (certified)%s%s",
             (long) c->at_n, eq_word((long) c->at_n), (long) c->at_n_axis, (long) c->at_n_off, (long) c->at_n_saddle,
             (long) c->at_n_max, (long) c->at_n_min, d, c->at_text[0] ? "; degenerate: " : "", c->at_text);
}

void bif_write(FILE *fp, const foilx_bifurcation_t T, const char *q1, const char *q2, const char *R,
               const char *format, int all)
{
    char *lo_s = q_str(T->lo), *hi_s = T->hi_inf ? NULL : q_str(T->hi);
    if (hi_s == NULL)
    {
        hi_s = flint_malloc(4);
        strcpy(hi_s, "inf");
    }
    char l[32], u[32], ty[128];
    if (!strcmp(format, "json"))
    {
        fprintf(fp, "{\n  \"q1\": \"%s\", \"q2\": \"%s\", \"R\": \"%s\", \"exact\": true,\n", q1, q2, R);
        fprintf(fp, "  \"status\": \"%s\", \"reason\": ", status_word(T->status));
        cli_json_string(fp, T->reason);
        fprintf(fp, ",\n  \"range\": [\"%s\", \"%s\"]", lo_s, hi_s);
        if (T->hi_inf)
        {
            char *b = q_str(T->root_bound);
            fprintf(fp, ",\n  \"to_infinity\": {\"proven\": %s, \"root_bound\": \"%s\", \"certificate\": ",
                    T->tail_proven ? "true" : "false", b);
            cli_json_string(fp, T->tail_text);
            fprintf(fp, "}");
            flint_free(b);
        }
        fprintf(fp, ",\n  \"critical_polynomials\": %ld, \"seconds\": %.3f,\n  \"critical_values\": [\n", (long) T->npolys, T->seconds);
        for (slong i = 0; i < T->ncrit; i++)
        {
            const foilx_critical_value_struct *c = T->crit + i;
            char *pol = fmpz_poly_get_str_pretty(c->poly, "a"), *m = mid_str(c->value, 20);
            char *ql = q_str(c->lo), *qh = q_str(c->hi);
            fprintf(fp, "    {\"name\": \"c%ld\", \"polynomial\": \"%s\", \"interval\": [\"%s\", \"%s\"], \"value\": \"%s\", \"closed_form\": ",
                    (long) i + 1, pol, ql, qh, m);
            cli_json_string(fp, c->closed_form);
            fprintf(fp, ", \"origin\": ");
            cli_json_string(fp, c->origin);
            char ev[256];
            event_text(ev, sizeof ev, &T->cell[i], &T->cell[i + 1]);
            fprintf(fp, ", \"event\": ");
            cli_json_string(fp, ev);
            fprintf(fp, ", \"changes\": %s", T->ncell == T->ncrit + 1 && T->crit[i].changes ? "true" : "false");
            fprintf(fp, ", \"count_left\": %ld, \"count_right\": %ld",
                    (long) (T->cell[i].n_axis + T->cell[i].n_off),
                    (long) (T->cell[i + 1].n_axis + T->cell[i + 1].n_off));
            fprintf(fp, ",\n     \"at_value\": {\"status\": \"%s\", \"count\": %ld, \"on_axis\": %ld, \"off_axis\": %ld, "
                        "\"saddle\": %ld, \"maximum\": %ld, \"minimum\": %ld, \"degenerate\": %ld, \"text\": ",
                    c->at_status == FOILX_OK ? "certified" : "undecided", (long) c->at_n, (long) c->at_n_axis,
                    (long) c->at_n_off, (long) c->at_n_saddle, (long) c->at_n_max, (long) c->at_n_min,
                    (long) c->at_n_degenerate);
            cli_json_string(fp, c->at_text);
            fprintf(fp, "}}%s\n", i + 1 < T->ncrit ? "," : "");
            flint_free(pol); free(m); flint_free(ql); flint_free(qh);
        }
        fprintf(fp, "  ],\n  \"cells\": [\n");
        for (slong i = 0; i < T->ncell; i++)
        {
            const foilx_cell_struct *c = &T->cell[i];
            char *w = q_str(T->cell[i].witness);
            cell_bounds(l, u, sizeof l, T, i, lo_s, hi_s);
            fprintf(fp, "    {\"from\": \"%s\", \"to\": \"%s\", \"witness\": \"%s\", \"status\": \"%s\", \"count\": %ld, "
                        "\"on_axis\": %ld, \"off_axis\": %ld, \"off_axis_on_x0\": %ld, \"saddle\": %ld, \"maximum\": %ld, "
                        "\"minimum\": %ld, \"type_undecided\": %ld, \"count_boxes_certified\": %s, \"count_core\": %ld, "
                        "\"count_core_certified\": %s}%s\n",
                    l, u, w, c->status == FOILX_OK ? "certified" : "undecided", (long) (c->n_axis + c->n_off),
                    (long) c->n_axis, (long) c->n_off, (long) c->n_off_x0, (long) c->n_saddle, (long) c->n_max,
                    (long) c->n_min, (long) c->n_type_undecided, c->own_certified ? "true" : "false", (long) c->n_core,
                    c->core_certified ? "true" : "false", i + 1 < T->ncell ? "," : "");
            flint_free(w);
        }
        fprintf(fp, "  ]");
        if (T->claim_checked)
        {
            fprintf(fp, ",\n  \"claim_only_axes\": {\"proven\": %s, \"certificate\": ", T->claim_proven ? "true" : "false");
            cli_json_string(fp, T->claim_text);
            fprintf(fp, "}");
        }
        fprintf(fp, "\n}\n");
        flint_free(lo_s);
        flint_free(hi_s);
        return;
    }
    if (!strcmp(format, "latex"))
    {
        fprintf(fp, "%% foilx bifurcation: q1=%s, q2=%s, R=%s (exact); status %s\n", q1, q2, R,
                status_word(T->status));
        fprintf(fp, "\\begin{tabular}{llll}\n\\hline\ncell & witness $a$ & equilibria & types (of $U$)\\\\\n\\hline\n");
        for (slong i = 0; i < T->ncell; i++)
        {
            const foilx_cell_struct *c = &T->cell[i];
            char *w = q_str(T->cell[i].witness);
            cell_bounds(l, u, sizeof l, T, i, lo_s, hi_s);
            types_text(ty, sizeof ty, c);
            fprintf(fp, "$(%s, %s)$ & $%s$ & %ld%s & %s\\\\\n", l, u, w, (long) (c->n_axis + c->n_off),
                    c->status == FOILX_OK ? "" : " (undecided)", ty);
            flint_free(w);
        }
        fprintf(fp, "\\hline\n\\end{tabular}\n\n\\begin{tabular}{lll}\n\\hline\nvalue & defining polynomial & closed form\\\\\n\\hline\n");
        for (slong i = 0; i < T->ncrit; i++)
        {
            char *pol = fmpz_poly_get_str_pretty(T->crit[i].poly, "a"), *m = mid_str(T->crit[i].value, 15);
            fprintf(fp, "$c_{%ld} = %s$ & $%s$ & \\texttt{%s}\\\\\n", (long) i + 1, m, pol, T->crit[i].closed_form);
            flint_free(pol); free(m);
        }
        fprintf(fp, "\\hline\n\\end{tabular}\n");
        flint_free(lo_s);
        flint_free(hi_s);
        return;
    }
    int full = T->ncell == T->ncrit + 1;   /* cells computed (not a refused or failed table) */
    slong nchange = 0;
    for (slong i = 0; full && i < T->ncrit; i++)
        nchange += T->crit[i].changes;
    fprintf(fp, "# certified bifurcation table in a: q1=%s q2=%s R=%s (exact rationals; rho, m do not move equilibria)\n",
            q1, q2, R);
    fprintf(fp, "# range of a: (%s, %s)\n", lo_s, T->hi_inf ? "infinity" : hi_s);
    fprintf(fp, "# status: %s%s%s; %ld critical polynomials, %.2f s\n", status_word(T->status),
            T->reason[0] ? ": " : "", T->reason, (long) T->npolys, T->seconds);
    if (all || !full)
        fprintf(fp, "critical values (every a where the number of equilibria can change; certified isolating intervals):\n");
    else
        fprintf(fp, "values of a where the count or the types change (%ld of the %ld critical values; the other %ld are "
                    "potential only: --all lists them):\n", (long) nchange, (long) T->ncrit, (long) (T->ncrit - nchange));
    for (slong i = 0; full && i < T->ncrit; i++)
    {
        if (!all && !T->crit[i].changes)
            continue;
        const foilx_critical_value_struct *c = T->crit + i;
        char *pol = fmpz_poly_get_str_pretty(c->poly, "a"), *m = mid_str(c->value, 17);
        fprintf(fp, "  c%ld = %s", (long) i + 1, m);
        if (c->closed_form[0])
            fprintf(fp, " = %s", c->closed_form);
        char *rad = rad_str(c->value, 17);
        fprintf(fp, "\n      the only root of %s in the ball %s +/- %s (exact rational ends in the JSON)\n", pol, m, rad);
        free(rad);
        long nl = (long) (T->cell[i].n_axis + T->cell[i].n_off);
        long nr = (long) (T->cell[i + 1].n_axis + T->cell[i + 1].n_off);
        char ev[256];
        event_text(ev, sizeof ev, &T->cell[i], &T->cell[i + 1]);
        fprintf(fp, "      as a increases through it: %ld -> %ld %s, %s\n      polynomials vanishing there: %s\n",
                nl, nr, eq_word(nr), ev, c->origin);
        if (c->at_status == FOILX_OK)
        {
            char at[512];
            at_value_text(at, sizeof at, c);
            fprintf(fp, "      at the value itself: %s\n", at);
        }
        flint_free(pol); free(m);
    }
    if (all || !full)
        fprintf(fp, "cells (count certified at the rational witness; constant on the open cell):\n");
    else
    {
        int all_at = 1;
        for (slong i = 0; i < T->ncrit; i++)
            all_at &= T->crit[i].at_status == FOILX_OK;
        fprintf(fp, "cells between them (count certified at the rational witness; constant on the open cells between "
                    "the critical values; %s):\n", all_at ? "at each critical value itself: its line above, --all for the "
                                                          "potential ones"
                                                        : "at a potential value itself it is not claimed");
    }
    for (slong i = 0; full && i < T->ncell; )
    {
        /* the run of cells i..j joined by potential values only */
        slong j = i;
        while (!all && j < T->ncrit && !T->crit[j].changes)
            j++;
        const foilx_cell_struct *c = &T->cell[i];
        char *w = q_str(T->cell[i].witness);
        cell_bounds(l, u, sizeof l, T, i, lo_s, hi_s);
        if (j > i)
        {
            char scratch[32];
            cell_bounds(scratch, u, sizeof u, T, j, lo_s, hi_s);
        }
        types_text(ty, sizeof ty, c);
        long n = (long) (c->n_axis + c->n_off);
        fprintf(fp, "  (%s, %s)  a = %-8s %2ld %s (%ld on y = 0, %ld off it, %ld of those on x = 0): %s; "
                    "core enumeration: %ld%s", l, u, w, n, eq_word(n), (long) c->n_axis, (long) c->n_off,
                (long) c->n_off_x0, ty, (long) c->n_core, c->core_certified ? " (certified)" : " (undecided)");
        if (j > i)
            fprintf(fp, "; %ld potential value%s inside", (long) (j - i), j - i > 1 ? "s" : "");
        fprintf(fp, "%s%s\n", c->status == FOILX_OK ? "" : "  UNDECIDED: ", c->status == FOILX_OK ? "" : c->reason);
        flint_free(w);
        i = j + 1;
    }
    if (T->hi_inf && full)
    {
        const foilx_cell_struct *c = &T->cell[T->ncrit];
        char *w = q_str(T->cell[T->ncrit].witness);
        long n = (long) (c->n_axis + c->n_off);
        cell_bounds(l, u, sizeof l, T, T->ncrit, lo_s, hi_s);
        fprintf(fp, "last cell (%s, inf), witness a = %s: %ld %s (%s); to a -> infinity: %s\n", l, w, n, eq_word(n),
                c->status == FOILX_OK ? "certified" : "undecided", T->tail_text);
        flint_free(w);
    }
    flint_free(lo_s);
    flint_free(hi_s);
    if (T->claim_checked)
        fprintf(fp, "claim (Sec. 2.1) that for q1 = q2 all equilibria lie on the axes: %s\n  %s\n",
                T->claim_proven ? "PROVEN" : "not proven", T->claim_text);
}
