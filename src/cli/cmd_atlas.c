/* foilx atlas: the equilibria over the strip {a > 0, -1 <= k <= 1} (R = 1,
   q1 = 1, q2 = k): the elimination with a and k symbolic, the closed forms,
   the event curves, the fibres over the paper's slices, and --query FILE
   (lines "a k") answered by locating the point in the fibre over its k. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "cont_atlas.h"
#include "cont_bif.h"
#include "output.h"
#include "atlas_figure.h"
#include "fig.h"

static const char usage_text[] =
    "Usage: foilx atlas [--query FILE] [--format text|json] [--out FILE]\n"
    "                   [--figure FILE.png|svg|pdf [--a-max A] [--rows N]]\n\n"
    "The equilibria over the whole parameter space, reduced by the scaling, the mirror and the\n"
    "sign to the strip a = a/R > 0, k = q2/q1 in [-1, 1] (notes/atlas.md): the elimination\n"
    "with a and k symbolic (factors and their roles, the closed forms of the off-axis\n"
    "equilibria), the event curves in (a, k), and the fibres over k = 1/5, 1 and -1.\n"
    "--query FILE reads lines \"a k\" (exact rationals; # comments) and answers each by\n"
    "locating a among the isolated sections of the curves over that k, with the certified\n"
    "count of its cell (k = 0, 1, -1: the certified one-parameter table).\n"
    "--figure draws the strip 0 < a < A (default 4), -1 < k < 1 coloured by the certified\n"
    "count of the cell of each pixel centre (located, as --query), the sections of the event\n"
    "curves as dots by kind, and the slices k = 1, 1/5, -1; its CSVs beside it.";

static const cli_opt opts[] = {
    { "query", "FILE", "lines \"a k\" to locate (at most 100000 lines)" },
    { "format", "FMT", "text or json (default text)" },
    { "out", "FILE", "write to FILE instead of standard output" },
    { "figure", "FILE", "the (a, k) figure (.png, .svg or .pdf) and its CSVs" },
    { "a-max", "A", "the figure's range of a (exact rational, 0 < A <= 20; default 4)" },
    { "rows", "N", "the figure's rows of k (even, 8 to 400; default 160; 2N columns of a)" },
    { NULL, NULL, NULL }
};

#define MAX_QUERY 100000
#define MAX_QUERY_K 2000

typedef struct
{
    fmpq_t k;
    int special;               /* k in {0, 1, -1}: a table */
    atlas_fibre_t F;
    bif_table_t T;
}
slice_struct;

static void count_text(char *buf, size_t n, const atlas_count_struct *c)
{
    long t = (long) (c->n_axis + c->n_off);
    char extra[64] = "";
    if (c->n_degenerate > 0 || c->n_type_undecided > 0)
        snprintf(extra, sizeof extra, ", %ld degenerate, %ld type undecided", (long) c->n_degenerate,
                 (long) c->n_type_undecided);
    snprintf(buf, n, "%ld equilibri%s (%ld on y = 0, %ld off it; %ld saddle, %ld maximum, %ld minimum%s)%s", t,
             t == 1 ? "um" : "a", (long) c->n_axis, (long) c->n_off, (long) c->n_saddle, (long) c->n_max,
             (long) c->n_min, extra, c->status == ATLAS_OK ? " certified" : " UNDECIDED");
}

/* the count on a section (a 1-cell): the count, its degenerate equilibria, or why undecided */
static void section_text(char *buf, size_t n, const atlas_section_count_struct *sc)
{
    if (sc->count.status != ATLAS_OK)
    {
        snprintf(buf, n, "undecided: %.180s", sc->count.reason);
        return;
    }
    char t[200];
    count_text(t, sizeof t, &sc->count);
    snprintf(buf, n, "%.200s; %.110s%s%.120s", t, sc->count.reason, sc->degenerate[0] ? "; degenerate: " : "", sc->degenerate);
}

static void bif_count_text(char *buf, size_t n, const bif_count_struct *c)
{
    long t = (long) (c->n_axis + c->n_off);
    snprintf(buf, n, "%ld equilibri%s (%ld on y = 0, %ld off it; %ld saddle, %ld maximum, %ld minimum)%s", t,
             t == 1 ? "um" : "a", (long) c->n_axis, (long) c->n_off, (long) c->n_saddle, (long) c->n_max,
             (long) c->n_min, c->status == BIF_OK ? " certified" : " UNDECIDED");
}

static slice_struct *slice_get(slice_struct **S, slong *n, const atlas_t A, const fmpq_t k)
{
    for (slong i = 0; i < *n; i++)
        if (fmpq_equal((*S)[i].k, k))
            return *S + i;
    *S = realloc(*S, (*n + 1) * sizeof(slice_struct));
    slice_struct *s = *S + (*n)++;
    fmpq_init(s->k);
    fmpq_set(s->k, k);
    s->special = fmpq_is_zero(k) || fmpq_is_one(k) || fmpq_cmp_si(k, -1) == 0;
    bif_table_init(s->T);
    memset(s->F, 0, sizeof s->F);
    if (s->special)
    {
        foilx_params_t p;
        bif_opts_t o;
        foilx_params_init(p);
        fmpq_one(p->q1);
        fmpq_set(p->q2, k);
        bif_opts_init(o);
        bif_table_compute(s->T, p, o);
        bif_opts_clear(o);
        foilx_params_clear(p);
    }
    else
        atlas_fibre_init(s->F, A, k);
    return s;
}

static void slice_clear(slice_struct *s)
{
    fmpq_clear(s->k);
    bif_table_clear(s->T);
    if (!s->special)
        atlas_fibre_clear(s->F);
}

/* one answer line: returns 1 if certified */
static int answer(FILE *fp, const char *as, const char *ks, const fmpq_t a, slice_struct *s, const atlas_t A,
                  const atlas_cad_t C, int json, int last)
{
    char cell[200], cnt[512];
    slong ki;
    int ok = 0;
    cell[0] = cnt[0] = '\0';
    if (s->special)
    {
        const bif_table_struct *T = s->T;
        if (T->status != BIF_OK)
            snprintf(cell, sizeof cell, "undecided: the table at k = %s is not certified", ks);
        else
        {
            slong i = 0;
            int on = 0, amb = 0;
            for (slong j = 0; j < T->ncrit; j++)
            {
                if (fmpq_cmp(a, T->crit[j].lo) < 0)
                    break;
                if (fmpq_cmp(a, T->crit[j].hi) <= 0)
                {
                    fmpq_poly_t q;
                    fmpq_t v;
                    fmpq_poly_init(q);
                    fmpq_init(v);
                    fmpq_poly_set_fmpz_poly(q, T->crit[j].poly);
                    fmpq_poly_evaluate_fmpq(v, q, a);
                    on = fmpq_is_zero(v);
                    amb = !on;
                    fmpq_poly_clear(q);
                    fmpq_clear(v);
                    i = j;
                    break;
                }
                i = j + 1;
            }
            if (on && fmpz_poly_degree(T->crit[i].poly) == 1)
            {
                /* a rational critical value: a point cell, its own witness (counted as in the summary when
                   the decomposition has it: on k = 1 also exactly on the axes) */
                atlas_count_struct pc;
                const atlas_edge_point_struct *ep = NULL;
                for (slong j = 0; j < C->nedge_pts && ep == NULL; j++)
                    if (fmpq_equal(C->edge_pts[j].k, s->k) && fmpz_poly_equal(C->edge_pts[j].poly, T->crit[i].poly))
                        ep = C->edge_pts + j;
                if (ep != NULL)
                    pc = ep->count;
                else
                    atlas_core_count(&pc, a, s->k);
                snprintf(cell, sizeof cell, "the critical value c%ld of the table at k = %s (a point cell, its own witness: %s)",
                         (long) i + 1, ks, ep != NULL && (ep->methods & ATLAS_BY_AXES)
                                               ? "exactly on the axes and the enumerations there"
                                               : ep != NULL ? "the enumerations there" : "the core's enumeration there");
                if (pc.status == ATLAS_OK)
                    count_text(cnt, sizeof cnt, &pc);
                else
                    snprintf(cnt, sizeof cnt, "undecided: %.180s", pc.reason);
                ok = pc.status == ATLAS_OK;
            }
            /* (a rational a is never a root of an irreducible polynomial of degree > 1: on implies degree 1) */
            else if (amb)
                snprintf(cell, sizeof cell, "undecided: inside the isolating interval of c%ld", (long) i + 1);
            else
            {
                char *w = fmpq_get_str(NULL, 10, T->cell[i].witness);
                snprintf(cell, sizeof cell, "cell %ld of the certified table at k = %s, witness a = %s", (long) i, ks, w);
                flint_free(w);
                bif_count_text(cnt, sizeof cnt, &T->cell[i].count);
                ok = T->cell[i].count.status == BIF_OK;
            }
        }
    }
    else if (s->F->status != ATLAS_OK)
        snprintf(cell, sizeof cell, "undecided: %.180s", s->F->reason);
    else if (C->status == ATLAS_OK && (ki = atlas_cad_locate_k(C, s->k)) >= 0)
    {
        /* in the open k-interval ki: the sections over k are those over its witness, in order */
        atlas_fibre_struct *W = C->fib + ki;
        slong c = atlas_fibre_locate(s->F, a);
        if (s->F->ncell != W->ncell)
            snprintf(cell, sizeof cell, "undecided: %ld cells over k = %s, %ld over the interval's witness", (long) s->F->ncell,
                     ks, (long) W->ncell);
        else if (c < 0)
        {
            /* the 1-cell: the section j over the interval, counted over the interval's witness */
            slong j = -1 - c;
            atlas_fibre_count_sections(W, A);
            const atlas_section_count_struct *sc = W->scount + j;
            char *kw = fmpq_get_str(NULL, 10, W->k);
            snprintf(cell, sizeof cell, "1-cell (%ld, section %ld) of the decomposition (%s), counted over k = %s", (long) ki,
                     (long) j, sc->kind, kw);
            flint_free(kw);
            section_text(cnt, sizeof cnt, sc);
            ok = sc->count.status == ATLAS_OK;
        }
        else
        {
            char *kw = fmpq_get_str(NULL, 10, W->k), *aw = fmpq_get_str(NULL, 10, W->witness + c);
            snprintf(cell, sizeof cell, "2-cell (%ld, %ld) of the decomposition, witness (a, k) = (%s, %s)", (long) ki, (long) c,
                     aw, kw);
            flint_free(kw); flint_free(aw);
            count_text(cnt, sizeof cnt, W->count + c);
            ok = W->count[c].status == ATLAS_OK;
        }
    }
    else
    {
        slong c = atlas_fibre_locate(s->F, a);
        if (c < 0)
        {
            slong j = -1 - c;
            atlas_fibre_count_sections(s->F, A);
            const atlas_section_count_struct *sc = s->F->scount + j;
            snprintf(cell, sizeof cell, "on the section %ld over k = %s (%s; a critical k: a point of the decomposition)",
                     (long) j, ks, sc->kind);
            section_text(cnt, sizeof cnt, sc);
            ok = sc->count.status == ATLAS_OK;
        }
        else
        {
            char *w = fmpq_get_str(NULL, 10, s->F->witness + c);
            snprintf(cell, sizeof cell, "cell %ld of the fibre over k = %s (of %ld), witness a = %s", (long) c, ks,
                     (long) s->F->ncell, w);
            flint_free(w);
            const atlas_count_struct *cc = atlas_fibre_cell_count(s->F, A, c);
            count_text(cnt, sizeof cnt, cc);
            ok = cc->status == ATLAS_OK;
        }
    }
    if (json)
    {
        fprintf(fp, "    {\"a\": \"%s\", \"k\": \"%s\", \"certified\": %s, \"cell\": ", as, ks, ok ? "true" : "false");
        foilx_json_string(fp, cell);
        fprintf(fp, ", \"count\": ");
        foilx_json_string(fp, cnt);
        fprintf(fp, "}%s\n", last ? "" : ",");
    }
    else
        fprintf(fp, "a = %s, k = %s: %s%s%s\n", as, ks, cell, cnt[0] ? ": " : "", cnt);
    return ok;
}

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '\n' || s[n - 1] == '\r'))
        s[--n] = '\0';
    return s;
}


/* one irrational critical fibre in the JSON: its points and open a-intervals */
static void irr_json(FILE *fp, const atlas_irr_fibre_struct *F, int comma)
{
    char *km = foilx_arb_mid_str(F->kval, 15), *pl = fmpz_poly_get_str_pretty(F->m, "k");
    fprintf(fp, "        {\"k_approx\": \"%s\", \"polynomial\": \"%s\", \"status\": \"%s\", \"reason\": ", km, pl,
            F->status == ATLAS_OK ? "certified" : "undecided");
    foilx_json_string(fp, F->reason);
    flint_free(km); flint_free(pl);
    fprintf(fp, ",\n         \"cells\": [");
    for (slong j = 0; j < F->ncell; j++)
    {
        const atlas_count_struct *c = F->count + j;
        char *aw = fmpq_get_str(NULL, 10, F->witness + j), *kl = fmpq_get_str(NULL, 10, F->klo + j),
             *kh = fmpq_get_str(NULL, 10, F->khi + j);
        fprintf(fp, "%s{\"a_witness\": \"%s\", \"k_below\": \"%s\", \"k_above\": \"%s\", \"certified\": %s, \"count\": %ld, "
                    "\"on_axis\": %ld, \"saddle\": %ld, \"maximum\": %ld, \"minimum\": %ld}",
                j ? ", " : "", aw, kl, kh, c->status == ATLAS_OK ? "true" : "false", (long) (c->n_axis + c->n_off),
                (long) c->n_axis, (long) c->n_saddle, (long) c->n_max, (long) c->n_min);
        flint_free(aw); flint_free(kl); flint_free(kh);
    }
    fprintf(fp, "],\n         \"points\": [");
    for (slong j = 0; j < F->npt; j++)
    {
        char *m = foilx_arb_mid_str(F->pt + j, 15);
        fprintf(fp, "%s{\"a_approx\": \"%s\"", j ? ", " : "", m);
        flint_free(m);
        if (F->pcount != NULL)
        {
            const atlas_section_count_struct *sc = F->pcount + j;
            const atlas_count_struct *c = &sc->count;
            fprintf(fp, ", \"kind\": \"%s\", \"certified\": %s, \"count\": %ld, \"on_axis\": %ld, \"saddle\": %ld, "
                        "\"maximum\": %ld, \"minimum\": %ld, \"degenerate\": %ld, \"type_undecided\": %ld, "
                        "\"recomputed_at_point\": %s, \"degenerate_type\": ",
                    sc->kind, c->status == ATLAS_OK ? "true" : "false", (long) (c->n_axis + c->n_off), (long) c->n_axis,
                    (long) c->n_saddle, (long) c->n_max, (long) c->n_min, (long) c->n_degenerate, (long) c->n_type_undecided,
                    sc->direct ? "true" : "false");
            foilx_json_string(fp, sc->degenerate);
            fprintf(fp, ", \"reason\": ");
            foilx_json_string(fp, c->reason);
        }
        fprintf(fp, "}");
    }
    fprintf(fp, "]}%s\n", comma ? "," : "");
}

/* the critical values of the tables of k = 0, 1, -1 counted at the point */
static void edge_points(FILE *fp, const atlas_cad_struct *C, int json)
{
    for (slong i = 0; i < C->nedge_pts; i++)
    {
        const atlas_edge_point_struct *e = C->edge_pts + i;
        const atlas_count_struct *c = &e->count;
        char *m = foilx_arb_mid_str(e->value, 15), *pl = fmpz_poly_get_str_pretty(e->poly, "a");
        char *ks = fmpq_get_str(NULL, 10, e->k);
        const char *how = e->methods == (ATLAS_BY_AXES | ATLAS_BY_ENUMERATION) ? "exact on the axes and the enumerations at the point"
                          : e->methods == ATLAS_BY_AXES                          ? "exact on the axes"
                          : e->methods == ATLAS_BY_ENUMERATION                   ? "the enumerations at the point"
                                                                                 : "not counted";
        if (json)
        {
            fprintf(fp, "%s{\"k\": \"%s\", \"a_approx\": \"%s\", \"polynomial\": \"%s\", \"method\": \"%s\", "
                        "\"certified\": %s, \"count\": %ld, \"on_axis\": %ld, \"saddle\": %ld, \"maximum\": %ld, "
                        "\"minimum\": %ld, \"degenerate\": %ld, \"type_undecided\": %ld, \"degenerate_type\": ",
                    i ? ",\n        " : "", ks, m, pl, how, c->status == ATLAS_OK ? "true" : "false",
                    (long) (c->n_axis + c->n_off), (long) c->n_axis, (long) c->n_saddle, (long) c->n_max, (long) c->n_min,
                    (long) c->n_degenerate, (long) c->n_type_undecided);
            foilx_json_string(fp, e->degenerate);
            fprintf(fp, ", \"reason\": ");
            foilx_json_string(fp, c->reason);
            fprintf(fp, "}");
        }
        else
        {
            char t[256];
            if (c->status == ATLAS_OK)
                count_text(t, sizeof t, c);
            else
                snprintf(t, sizeof t, "undecided: %.200s", c->reason);
            fprintf(fp, "    k = %s, a = %s (root of %s; %s): %s%s%s\n", ks, m, pl, how, t,
                    e->degenerate[0] ? "; degenerate: " : "", e->degenerate);
        }
        flint_free(m); flint_free(pl); flint_free(ks);
    }
}

static void summary(FILE *fp, const atlas_t A, const atlas_cad_t C, slice_struct **S, slong *ns, int json)
{
    const fmpz_mpoly_ctx_struct *ctx = A->S->ctx;
    const char **v = poly_atlas_var_names();
    const poly_atlas_elim_struct *E = A->E;
    const char *ksl[3] = { "1/5", "1", "-1" };
    if (json)
    {
        fprintf(fp, "{\n  \"strip\": \"a > 0, -1 <= k <= 1 (R = 1, q1 = 1, q2 = k)\", \"status\": \"%s\", \"seconds\": %.3f,\n",
                A->ok ? "proven" : "undecided", A->seconds);
        fprintf(fp, "  \"factors\": [\n");
        const poly_atlas_factor_struct *L[3] = { E->fL, E->fS, E->fT };
        slong n[3] = { E->nL, E->nS, E->nT };
        const char *of[3] = { "L", "Res_Y(P, G)", "Res_x(P, G)" };
        int first = 1;
        for (int j = 0; j < 3; j++)
            for (slong i = 0; i < n[j]; i++)
            {
                char *s = fmpz_mpoly_get_str_pretty(L[j][i].f, v, ctx);
                fprintf(fp, "%s    {\"of\": \"%s\", \"factor\": \"%s\", \"multiplicity\": %ld, \"role\": \"%s\", \"why\": ",
                        first ? "" : ",\n", of[j], s, (long) L[j][i].mult, poly_atlas_role_name(L[j][i].role));
                foilx_json_string(fp, L[j][i].why);
                fprintf(fp, "}");
                first = 0;
                flint_free(s);
            }
        char *q = fmpz_mpoly_get_str_pretty(E->Q, v, ctx), *u = fmpz_mpoly_get_str_pretty(E->U0, v, ctx);
        char *w = fmpz_mpoly_get_str_pretty(E->V0, v, ctx), *d = fmpz_mpoly_get_str_pretty(E->W, v, ctx);
        char *l = fmpz_mpoly_get_str_pretty(E->L5, v, ctx);
        fprintf(fp, "\n  ],\n  \"closed_form\": {\"Q\": \"%s\", \"U0\": \"%s\", \"V0\": \"%s\", \"W\": \"%s\", \"L5\": \"%s\"},\n",
                q, u, w, d, l);
        flint_free(q); flint_free(u); flint_free(w); flint_free(d); flint_free(l);
        fprintf(fp, "  \"curves\": [\n");
        for (slong i = 0; i < A->ncurves; i++)
        {
            char *s = fmpz_mpoly_get_str_pretty(A->curve[i].f, v, ctx);
            fprintf(fp, "    {\"name\": \"%s\", \"what\": ", A->curve[i].name);
            foilx_json_string(fp, A->curve[i].what);
            fprintf(fp, ", \"polynomial\": \"%s\"}%s\n", s, i + 1 < A->ncurves ? "," : "");
            flint_free(s);
        }
        fprintf(fp, "  ],\n  \"slices\": [\n");
    }
    else
    {
        fprintf(fp, "# foilx atlas: the strip a > 0, -1 <= k = q2/q1 <= 1 (R = 1, q1 = 1; every parameter set by scaling, "
                    "mirror, sign: notes/atlas.md)\n");
        fprintf(fp, "# elimination with a and k symbolic: %s, %.2f s (curves included)\n", A->ok ? "proven" : "UNDECIDED",
                A->seconds);
        fprintf(fp, "factors (role: exact identity):\n");
        const poly_atlas_factor_struct *L[3] = { E->fL, E->fS, E->fT };
        slong n[3] = { E->nL, E->nS, E->nT };
        const char *of[3] = { "L = P(x, 0)", "Res_Y(P, G)", "Res_x(P, G)" };
        for (int j = 0; j < 3; j++)
            for (slong i = 0; i < n[j]; i++)
            {
                char *s = fmpz_mpoly_get_str_pretty(L[j][i].f, v, ctx);
                fprintf(fp, "  %-11s (%.70s%s)^%ld  %s: %s\n", of[j], s, strlen(s) > 70 ? "..." : "", (long) L[j][i].mult,
                        poly_atlas_role_name(L[j][i].role), L[j][i].why);
                flint_free(s);
            }
        char *q = fmpz_mpoly_get_str_pretty(E->Q, v, ctx), *u = fmpz_mpoly_get_str_pretty(E->U0, v, ctx);
        char *w = fmpz_mpoly_get_str_pretty(E->V0, v, ctx), *d = fmpz_mpoly_get_str_pretty(E->W, v, ctx);
        fprintf(fp, "off-axis equilibria in closed form: x a root of\n  Q = %s\nand y^2 = (U0 + V0 x)/W with\n  U0 = %s\n  "
                    "V0 = %s\n  W = %s\n", q, u, w, d);
        flint_free(q); flint_free(u); flint_free(w); flint_free(d);
        fprintf(fp, "event curves in (a, k) (the count or types can change with a at fixed k only on them):\n");
        for (slong i = 0; i < A->ncurves; i++)
        {
            char *s = fmpz_mpoly_get_str_pretty(A->curve[i].f, v, ctx);
            fprintf(fp, "  %-20s %s: %.100s%s\n", A->curve[i].name, A->curve[i].what, s, strlen(s) > 100 ? "... (JSON)" : "");
            flint_free(s);
        }
        fprintf(fp, "slices (the paper's k = 1/5, 1, -1; counts certified on each cell, to a -> infinity):\n");
    }
    for (int j = 0; j < 3; j++)
    {
        fmpq_t k;
        fmpq_init(k);
        foilx_rational_parse(k, ksl[j]);
        slice_struct *s = slice_get(S, ns, A, k);
        if (json)
            fprintf(fp, "    {\"k\": \"%s\", \"cells\": [", ksl[j]);
        else
            fprintf(fp, "  k = %s:", ksl[j]);
        slong nc = s->special ? s->T->ncell : s->F->ncell;
        long prev = -1;
        int firstc = 1;
        for (slong i = 0; i < nc; i++)
        {
            long cnt, st;
            char lo[64];
            if (s->special)
            {
                cnt = (long) (s->T->cell[i].count.n_axis + s->T->cell[i].count.n_off);
                st = s->T->cell[i].count.status == BIF_OK;
                if (i == 0)
                    snprintf(lo, sizeof lo, "0");
                else
                {
                    char *m = foilx_arb_mid_str(s->T->crit[i - 1].value, 10);
                    snprintf(lo, sizeof lo, "%s", m);
                    flint_free(m);
                }
            }
            else
            {
                const atlas_count_struct *c = atlas_fibre_cell_count(s->F, A, i);
                cnt = (long) (c->n_axis + c->n_off);
                st = c->status == ATLAS_OK;
                if (i == 0)
                    snprintf(lo, sizeof lo, "0");
                else
                {
                    char *m = foilx_arb_mid_str(s->F->sec[i - 1].value, 10);
                    snprintf(lo, sizeof lo, "%s", m);
                    flint_free(m);
                }
            }
            if (cnt == prev)
                continue;
            prev = cnt;
            if (json)
                fprintf(fp, "%s{\"from\": \"%s\", \"count\": %ld, \"certified\": %s}", firstc ? "" : ", ", lo, cnt,
                        st ? "true" : "false");
            else
                fprintf(fp, " from a = %s: %ld%s;", lo, cnt, st ? "" : " (undecided)");
            firstc = 0;
        }
        if (json)
            fprintf(fp, "]}%s\n", j < 2 ? "," : "");
        else
            fprintf(fp, " to infinity\n");
        fmpq_clear(k);
    }
    char counts[256];
    size_t u = 0;
    counts[0] = '\0';
    for (int n = 0; n < 16; n++)
        if (C->count_cells[n] && u < sizeof counts)
            u += snprintf(counts + u, sizeof counts - u, "%s%d: %ld", u ? ", " : "", n, (long) C->count_cells[n]);
    char counts1[256];
    long max1 = -1;
    u = 0;
    counts1[0] = '\0';
    for (int n = 0; n < 16; n++)
        if (C->count_cells1[n] && u < sizeof counts1)
        {
            u += snprintf(counts1 + u, sizeof counts1 - u, "%s%d: %ld", u ? ", " : "", n, (long) C->count_cells1[n]);
            max1 = n;
        }
    long tot_dec = (long) (C->ncells2 + C->ncells1_decided + C->ncells_crit_decided + C->irr_cells_decided + C->irr_pts_decided
                           + C->ncells_edge_decided);
    long tot_und = (long) ((C->ncells1 - C->ncells1_decided) + C->ncells_crit_undecided + C->irr_cells_undecided
                           + C->irr_pts_undecided + C->ncells_edge_undecided);
    char countsi[256], countsp[256];
    u = 0;
    countsi[0] = '\0';
    for (int n = 0; n < 16; n++)
        if (C->irr_count_cells[n] && u < sizeof countsi)
            u += snprintf(countsi + u, sizeof countsi - u, "%s%d: %ld", u ? ", " : "", n, (long) C->irr_count_cells[n]);
    u = 0;
    countsp[0] = '\0';
    for (int n = 0; n < 16; n++)
        if (C->irr_count_pts[n] && u < sizeof countsp)
            u += snprintf(countsp + u, sizeof countsp - u, "%s%d: %ld", u ? ", " : "", n, (long) C->irr_count_pts[n]);
    if (json)
    {
        fprintf(fp, "  ],\n  \"decomposition\": {\"status\": \"%s\", \"projection_polynomials\": %ld, \"max_degree\": %ld, "
                    "\"critical_k\": [", C->status == ATLAS_OK ? "certified" : "undecided", (long) C->nproj, (long) C->maxdeg);
        for (slong i = 0; i < C->ncrit; i++)
        {
            char *m = foilx_arb_mid_str(C->kval + i, 15), *pl = fmpz_poly_get_str_pretty(C->kpoly + i, "k");
            fprintf(fp, "%s{\"value\": \"%s\", \"polynomial\": \"%s\"}", i ? ", " : "", m, pl);
            flint_free(m); flint_free(pl);
        }
        fprintf(fp, "],\n    \"intervals\": [\n");
        for (slong i = 0; i < C->nint; i++)
        {
            const atlas_fibre_struct *Fb = C->fib + i;
            char *kw = fmpq_get_str(NULL, 10, Fb->k);
            fprintf(fp, "      {\"k_witness\": \"%s\", \"cells\": [", kw);
            flint_free(kw);
            for (slong j = 0; j < Fb->ncell; j++)
            {
                char *aw = fmpq_get_str(NULL, 10, Fb->witness + j);
                const atlas_count_struct *c = Fb->count + j;
                fprintf(fp, "%s{\"a_witness\": \"%s\", \"upper\": %s%s%s, \"count\": %ld, \"on_axis\": %ld, \"saddle\": %ld, "
                            "\"maximum\": %ld, \"certified\": %s}", j ? ", " : "", aw, j < Fb->nsec ? "\"" : "",
                        j < Fb->nsec ? A->curve[Fb->sec[j].curve].name : "\"infinity\"", j < Fb->nsec ? "\"" : "",
                        (long) (c->n_axis + c->n_off), (long) c->n_axis, (long) c->n_saddle, (long) c->n_max,
                        c->status == ATLAS_OK ? "true" : "false");
                flint_free(aw);
            }
            fprintf(fp, "],\n        \"sections\": [");
            for (slong j = 0; j < Fb->nsec && Fb->scount != NULL; j++)
            {
                const atlas_section_count_struct *sc = Fb->scount + j;
                const atlas_count_struct *c = &sc->count;
                char *m = foilx_arb_mid_str(Fb->sec[j].value, 15), *pl = fmpz_poly_get_str_pretty(Fb->sec[j].poly, "a");
                fprintf(fp, "%s{\"a_approx\": \"%s\", \"polynomial\": \"%s\", \"kind\": \"%s\", \"certified\": %s, \"count\": %ld, "
                            "\"on_axis\": %ld, \"saddle\": %ld, \"maximum\": %ld, \"minimum\": %ld, \"degenerate\": %ld, "
                            "\"type_undecided\": %ld, \"recomputed_at_point\": %s, \"degenerate_type\": ",
                        j ? ", " : "", m, pl, sc->kind, c->status == ATLAS_OK ? "true" : "false", (long) (c->n_axis + c->n_off),
                        (long) c->n_axis, (long) c->n_saddle, (long) c->n_max, (long) c->n_min, (long) c->n_degenerate,
                        (long) c->n_type_undecided, sc->direct ? "true" : "false");
                foilx_json_string(fp, sc->degenerate);
                fprintf(fp, ", \"reason\": ");
                foilx_json_string(fp, c->reason);
                fprintf(fp, "}");
                flint_free(m); flint_free(pl);
            }
            fprintf(fp, "]}%s\n", i + 1 < C->nint ? "," : "");
        }
        fprintf(fp, "    ],\n    \"two_cells\": %ld, \"counts\": \"%s\", \"max_count_open_cells\": %ld,\n", (long) C->ncells2,
                counts, (long) C->max_count);
        fprintf(fp, "    \"one_cells\": %ld, \"one_cells_certified\": %ld, \"one_cells_recomputed_at_point\": %ld, "
                    "\"one_cell_counts\": \"%s\", \"max_count_one_cells\": %ld,\n",
                (long) C->ncells1, (long) C->ncells1_decided, (long) C->ncells1_direct, counts1, max1);
        fprintf(fp, "    \"critical_fibres\": {\"total\": %ld, \"rational_decided\": %ld, \"cells_certified\": %ld, "
                    "\"cells_undecided\": %ld, \"undecided\": ", (long) C->ncrit, (long) C->nfib_crit_decided,
                (long) C->ncells_crit_decided, (long) C->ncells_crit_undecided);
        foilx_json_string(fp, C->crit_reason);
        fprintf(fp, "},\n    \"irrational_fibres\": {\"total\": %ld, \"points_isolated\": %ld, \"one_cells_certified\": %ld, "
                    "\"one_cells_undecided\": %ld, \"one_cell_counts\": \"%s\", \"points_certified\": %ld, \"points_undecided\": %ld, "
                    "\"point_counts\": \"%s\", \"max_count\": %ld, \"seconds\": %.2f, \"points_two_factors_certified\": %ld, "
                    "\"points_two_factors_undecided\": %ld, \"points_two_kinds_certified\": %ld,\n      \"fibres\": [\n",
                (long) C->nirr, (long) C->nirr_isolated, (long) C->irr_cells_decided, (long) C->irr_cells_undecided, countsi,
                (long) C->irr_pts_decided, (long) C->irr_pts_undecided, countsp, (long) C->irr_max_count, C->seconds_irr,
                (long) C->irr_pts_two_decided, (long) C->irr_pts_two_undecided, (long) C->irr_pts_two_sep_decided);
        for (slong i = 0; i < C->nirr; i++)
            irr_json(fp, C->irr + i, i + 1 < C->nirr);
        fprintf(fp, "      ]},\n");
        fprintf(fp, "    \"edges\": {\"cells_certified\": %ld, \"cells_undecided\": %ld},\n", (long) C->ncells_edge_decided,
                (long) C->ncells_edge_undecided);
        fprintf(fp, "    \"table_points\": [");
        edge_points(fp, C, 1);
        fprintf(fp, "],\n");
        fprintf(fp, "    \"all_cells\": {\"certified\": %ld, \"undecided\": %ld},\n", tot_dec, tot_und);
        fprintf(fp, "    \"seconds\": %.2f, \"seconds_one_cells\": %.2f}\n}\n", C->seconds, C->seconds_cells1);
    }
    else
    {
        fprintf(fp, "cylindrical decomposition of the open strip 0 < a, -1 < k < 1: %s, %.1f s\n",
                C->status == ATLAS_OK ? "certified" : "UNDECIDED", C->seconds);
        fprintf(fp, "  projection onto k: %ld polynomials (degree <= %ld), %ld critical k values in (-1, 1) (k = 0 among them), "
                    "%ld open k-intervals\n", (long) C->nproj, (long) C->maxdeg, (long) C->ncrit, (long) C->nint);
        fprintf(fp, "  %ld open 2-cells, each with a rational witness and a certified count; 2-cells by count: %s\n",
                (long) C->ncells2, counts);
        fprintf(fp, "  proven: on the open 2-cells the count is one of the above; the maximum there is %ld\n", (long) C->max_count);
        fprintf(fp, "  %ld 1-cells over the open k-intervals (the sections): %ld certified by the kind's rule from the "
                    "neighbouring 2-cells, %ld of them also recomputed at the algebraic point, "
                    "%ld undecided; by count: %s; maximum %ld; %.2f s\n", (long) C->ncells1, (long) C->ncells1_decided,
                (long) C->ncells1_direct, (long) (C->ncells1 - C->ncells1_decided), counts1, max1, C->seconds_cells1);
        fprintf(fp, "  fibres over the %ld critical k values: %ld rational ones certified in full; on the rational ones (k = 0: "
                    "the one-parameter table, its rational critical values by the core's enumeration at the point) %ld cells and points certified, "
                    "%ld undecided; %s\n", (long) C->ncrit,
                (long) C->nfib_crit_decided, (long) C->ncells_crit_decided, (long) C->ncells_crit_undecided, C->crit_reason);
        fprintf(fp, "  fibres over the %ld irrational critical k values (k_c a ball, the points where a curve vanishes isolated "
                    "exactly): %ld with their points isolated; %ld open a-intervals (1-cells) certified by the segment argument "
                    "(the core's count at (a_w, k') on both sides of k_c, no curve on the segment), %ld undecided; by count: %s; "
                    "%ld points (0-cells) certified, %ld undecided; by count: %s; maximum %ld; %.2f s; where two curve factors "
                    "meet: %ld certified (meets-spurious and one other kind: that kind's rule, and recomputed at the point; "
                    "%ld of them two kinds on different equilibria: recomputed at the point, the two rules in turn agree), "
                    "%ld undecided\n",
                (long) C->nirr, (long) C->nirr_isolated, (long) C->irr_cells_decided, (long) C->irr_cells_undecided, countsi,
                (long) C->irr_pts_decided, (long) C->irr_pts_undecided, countsp, (long) C->irr_max_count, C->seconds_irr,
                (long) C->irr_pts_two_decided, (long) C->irr_pts_two_sep_decided, (long) C->irr_pts_two_undecided);
        fprintf(fp, "  the edges k = 1 and k = -1 (one-parameter tables; their critical values counted at the point: on k = 1 "
                    "exactly on the axes, the rational ones also by the enumerations there): %ld cells and points certified, "
                    "%ld undecided\n", (long) C->ncells_edge_decided, (long) C->ncells_edge_undecided);
        fprintf(fp, "  the critical values of the tables of k = 0, 1, -1 (points of the decomposition):\n");
        edge_points(fp, C, 0);
        fprintf(fp, "  all cells of the decomposition of the strip (2-cells, 1-cells, points; the edges included): %ld certified, "
                    "%ld undecided\n", tot_dec, tot_und);
    }
}

int cmd_atlas(int argc, char **argv)
{
    cli_t c;
    const char *fmt;
    int st = cli_parse(c, "atlas", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    if (!cli_choice(&fmt, c, "format", "text", "text|json"))
        return 2;
    const char *path = cli_str(c, "out", NULL), *what = "--out", *qpath = cli_str(c, "query", NULL);
    const char *figpath = cli_str(c, "figure", NULL);
    const char *outs[2] = { path, figpath }, *whats[2] = { what, "--figure" };
    if (!cli_outputs(c, figpath ? 2 : 1, outs, whats))
        return 2;
    if (figpath != NULL && fig_device_for_path(figpath) == NULL)
    {
        cli_error(c, "--figure '%s': the name must end in .png, .svg or .pdf", cli_show(figpath));
        return 2;
    }
    long rows = 160;
    const char *amax_s = cli_str(c, "a-max", "4");
    fmpq_t amax;
    fmpq_init(amax);
    if (!foilx_rational_parse(amax, amax_s) || fmpq_sgn(amax) <= 0 || fmpq_cmp_si(amax, 20) > 0
        || foilx_fmpq_digits(amax) > 30)
    {
        cli_error(c, "--a-max '%s': not an exact rational in (0, 20] (at most 30 digits)", cli_show(amax_s));
        fmpq_clear(amax);
        return 2;
    }
    if (!cli_long(&rows, c, "rows", rows, 8, 400))
    {
        fmpq_clear(amax);
        return 2;
    }
    if (rows % 2 != 0)
    {
        cli_error(c, "--rows '%ld': must be even (no row on the special line k = 0)", rows);
        fmpq_clear(amax);
        return 2;
    }
    /* read and check the whole query first: bad input leaves no output */
    char **as = NULL, **ks = NULL;
    fmpq *aq = NULL, *kq = NULL;
    slong nq = 0;
    if (qpath != NULL)
    {
        FILE *in = fopen(qpath, "r");
        if (in == NULL)
        {
            cli_error(c, "--query '%s': cannot be read (%s)", cli_show(qpath), strerror(errno));
            return 2;
        }
        char line[512];
        long lineno = 0;
        int bad = 0;
        while (!bad && fgets(line, sizeof line, in) != NULL)
        {
            lineno++;
            char *s = trim(line);
            if (*s == '\0' || *s == '#')
                continue;
            char *sp = strpbrk(s, " \t");
            if (sp == NULL)
            {
                cli_error(c, "--query '%s' line %ld: '%s' is not \"a k\"", cli_show(qpath), lineno, cli_show(s));
                bad = 1;
                break;
            }
            *sp = '\0';
            char *k = trim(sp + 1);
            fmpq_t a0, k0;
            fmpq_init(a0); fmpq_init(k0);
            if (!foilx_rational_parse(a0, s) || !foilx_rational_parse(k0, k) || fmpq_sgn(a0) <= 0
                || fmpq_cmp_si(k0, 1) > 0 || fmpq_cmp_si(k0, -1) < 0 || foilx_fmpq_digits(a0) > 30
                || foilx_fmpq_digits(k0) > 30)
            {
                cli_error(c, "--query '%s' line %ld: '%s %s' is not a point of the strip (exact rationals a > 0, "
                          "-1 <= k <= 1, at most 30 digits)", cli_show(qpath), lineno, cli_show(s), cli_show(k));
                bad = 1;
            }
            else if (nq >= MAX_QUERY)
            {
                cli_error(c, "--query '%s': more than %d points", cli_show(qpath), MAX_QUERY);
                bad = 1;
            }
            else
            {
                as = realloc(as, (nq + 1) * sizeof(char *));
                ks = realloc(ks, (nq + 1) * sizeof(char *));
                aq = realloc(aq, (nq + 1) * sizeof(fmpq));
                kq = realloc(kq, (nq + 1) * sizeof(fmpq));
                as[nq] = strdup(s);
                ks[nq] = strdup(k);
                fmpq_init(aq + nq); fmpq_init(kq + nq);
                fmpq_set(aq + nq, a0); fmpq_set(kq + nq, k0);
                nq++;
            }
            fmpq_clear(a0); fmpq_clear(k0);
        }
        fclose(in);
        /* distinct k bounded */
        slong nk = 0;
        for (slong i = 0; i < nq && !bad; i++)
        {
            int seen = 0;
            for (slong j = 0; j < i && !seen; j++)
                seen = fmpq_equal(kq + i, kq + j);
            nk += !seen;
            if (nk > MAX_QUERY_K)
            {
                cli_error(c, "--query '%s': more than %d distinct values of k", cli_show(qpath), MAX_QUERY_K);
                bad = 1;
            }
        }
        if (bad)
            goto free_query;
    }
    atlas_t A;
    atlas_cad_t C;
    atlas_init(A);
    atlas_cad_compute(C, A);
    slice_struct *S = NULL;
    slong ns = 0;
    foilx_outfile_t f;
    FILE *fp = NULL;
    int figst = 0;
    if (figpath != NULL)
    {
        char msg[600];
        figst = atlas_figure_write(figpath, A, (int) rows, 2 * (int) rows, amax, msg, sizeof msg);
        if (figst < 0)
        {
            cli_error(c, "%s", msg);
            status = 1;
            goto done;
        }
    }
    fp = foilx_outfile_open(f, path);
    if (fp == NULL)
    {
        cli_error(c, "--out '%s': cannot be written (%s)", cli_show(path), strerror(errno));
        status = 2;
    }
    else
    {
        int json = !strcmp(fmt, "json"), all = A->ok && C->status == ATLAS_OK;
        if (qpath == NULL)
        {
            atlas_cad_compute_irr(C, A);
            summary(fp, A, C, &S, &ns, json);
        }
        else
        {
            if (json)
                fprintf(fp, "{\n  \"answers\": [\n");
            for (slong i = 0; i < nq; i++)
                all &= answer(fp, as[i], ks[i], aq + i, slice_get(&S, &ns, A, kq + i), A, C, json, i + 1 == nq);
            if (json)
                fprintf(fp, "  ]\n}\n");
        }
        status = foilx_outfile_commit(f) ? cli_write_error(c, path) : (all && figst == 0 ? 0 : 1);
    }
done:
    for (slong i = 0; i < ns; i++)
        slice_clear(S + i);
    free(S);
    atlas_cad_clear(C);
    atlas_clear(A);
free_query:
    fmpq_clear(amax);
    for (slong i = 0; i < nq; i++)
    {
        free(as[i]); free(ks[i]);
        fmpq_clear(aq + i); fmpq_clear(kq + i);
    }
    free(as); free(ks); free(aq); free(kq);
    return status;
}

/* reproduce: the atlas summary (text and JSON) */
#include "cmd_reproduce.h"

int reproduce_atlas(reproduce_t r)
{
    const char *ext[2] = { "txt", "json" };
    int status = 0;
    for (int e = 0; e < 2; e++)
    {
        char name[64], path[4096];
        snprintf(name, sizeof name, "atlas.%s", ext[e]);
        reproduce_path(path, sizeof path, r, name);
        char fig[4096];
        reproduce_path(fig, sizeof fig, r, "atlas.png");
        char *args[] = { "atlas", "--format", e ? "json" : "text", "--out", path, "--figure", fig, NULL };
        int st = cmd_atlas(e ? 5 : 7, args);
        if (st == 0)
            reproduce_add_file(r, name, e ? "the atlas (JSON, notes/json-format.md)"
                                          : "the atlas of the equilibria over the strip (a, k = q2/q1): factors, closed "
                                            "forms, event curves, slices k = 1/5, 1, -1");
        if (st == 0 && !e)
        {
            reproduce_add_file(r, "atlas.png", "the strip (a, k) coloured by the certified count of the cell of each "
                                               "pixel centre, the event curves' sections by kind, the slices k = 1, 1/5, -1");
            reproduce_add_file(r, "atlas.csv", "the pixels of atlas.png: exact centre, cell, certified count");
            reproduce_add_file(r, "atlas_curves.csv", "the sections of the event curves over each row of atlas.png");
        }
        status |= st != 0;
    }
    reproduce_add_text(r, "Atlas over the strip a > 0, -1 <= k <= 1: elimination with a and k symbolic proven; "
                          "off-axis equilibria in closed form; the cylindrical decomposition of the open strip with a "
                          "certified count on every open 2-cell (atlas.txt, notes/atlas.md).");
    return status;
}
