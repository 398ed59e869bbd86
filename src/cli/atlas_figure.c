/* foilx atlas --figure: the strip (a, k) coloured by the certified count of
   the cell of each pixel centre, located in the fibre over the row's k (as
   --query does), with the sections of the event curves drawn as dots
   coloured by kind and the paper's slices k = 1, 1/5, -1 marked. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>
#include "atlas_figure.h"
#include "fig.h"
#include "figx_plot.h"

#define LABEL_UNDECIDED 7     /* colour index of an uncertified pixel */

typedef struct
{
    double a, k;
    int curve;
}
section_point;

/* Pixel (i, j) centre: a = amax (2i + 1) / (2 na), k = -1 + (2j + 1) / nk
   (nk even, so no row is k = 0; the rows never reach k = +-1). */
static void pixel_a(fmpq_t a, const fmpq_t amax, int i, int na)
{
    fmpz_t d;
    fmpz_init_set_si(d, 2 * (slong) na);
    fmpq_mul_si(a, amax, 2 * i + 1);
    fmpq_div_fmpz(a, a, d);
    fmpz_clear(d);
}

static int draw(const char *path, int na, int nk, double amax, const int *label, const section_point *pt,
                long npt, const atlas_t A, char *msg, size_t len)
{
    fig_t f;
    PLFLT **img;
    plAlloc2dGrid(&img, na, nk);
    for (int i = 0; i < na; i++)
        for (int j = 0; j < nk; j++)
            img[i][j] = label[(long) j * na + i];
    if (fig_open(f, path, FIG_COLUMN_WIDTH, 420, msg, len) != 0)
    {
        plFree2dGrid(img, na, nk);
        return -1;
    }
    /* counts 0..6 from white to dark grey (4 and 6 never occur on an open
       2-cell: red and blue would show it), uncertified orange */
    PLINT r[8] = { 255, 215, 175, 135, 200, 70, 40, 230 }, g[8] = { 255, 215, 175, 135, 0, 70, 40, 140 },
          b[8] = { 255, 215, 175, 135, 0, 70, 200, 0 };
    plscmap0n(32);   /* room for the legend colours 20..27 */
    /* plimage spreads cmap1 over the labels present (min..max): give it
       exactly those entries so that label v gets colour v */
    int vmin = 7, vmax = 0;
    for (long q = 0; q < (long) na * nk; q++)
    {
        vmin = label[q] < vmin ? label[q] : vmin;
        vmax = label[q] > vmax ? label[q] : vmax;
    }
    if (vmax == vmin)
        vmax = vmin < 7 ? vmin + 1 : vmin, vmin = vmax - 1;
    plscmap1n(vmax - vmin + 1);
    plscmap1(r + vmin, g + vmin, b + vmin, vmax - vmin + 1);
    plschr(0, 0.8);
    figx_frame(0, amax, -1, 1, 0, 0.24);
    plimage((PLFLT_MATRIX) img, na, nk, 0, amax, -1, 1, vmin, vmax, 0, amax, -1, 1);
    /* the sections: one colour per kind of curve */
    int ncol = 0, kind_col[ATLAS_MAX_CURVES];
    const char *kind_name[ATLAS_MAX_CURVES];
    for (int c = 0; c < ATLAS_MAX_CURVES; c++)
        kind_col[c] = -1;
    static const int palette[6] = { 1, 9, 10, 11, 12, 13 };
    plscol0(9, 200, 0, 0);
    plscol0(10, 0, 0, 200);
    plscol0(11, 0, 140, 0);
    plscol0(12, 160, 0, 160);
    plscol0(13, 120, 90, 0);
    for (long q = 0; q < npt; q++)
    {
        int cv = pt[q].curve;
        if (cv < 0 || cv >= A->ncurves)
            continue;
        if (kind_col[cv] < 0)
        {
            /* curves of the same name share a colour */
            for (int c = 0; c < A->ncurves && kind_col[cv] < 0; c++)
                if (c != cv && kind_col[c] >= 0 && !strcmp(A->curve[c].name, A->curve[cv].name))
                    kind_col[cv] = kind_col[c];
            if (kind_col[cv] < 0)
            {
                kind_col[cv] = palette[ncol % 6];
                kind_name[ncol] = A->curve[cv].name;
                ncol++;
            }
        }
        double x = pt[q].a, y = pt[q].k;
        plcol0(kind_col[cv]);
        plssym(0, 0.35);
        plpoin(1, &x, &y, 17);
    }
    /* the paper's slices */
    plcol0(1);
    plwidth(1.5);
    pllsty(2);
    double sx[2] = { 0, amax }, sy[2] = { 0.2, 0.2 };
    plline(2, sx, sy);
    pllsty(1);
    plptex(0.97 * amax, 0.2 + 0.04, 1, 0, 1, "k = 1/5 (2.1)");
    plptex(0.97 * amax, 1 - 0.08, 1, 0, 1, "k = 1 (Fig. 10)");
    plptex(0.97 * amax, -1 + 0.04, 1, 0, 1, "k = -1");
    plwidth(1);
    plbox("bcnst", 0, 0, "bcnstv", 0, 0);
    pllab("a/R", "k = q#d2#u/q#d1#u", "");
    plmtex("t", 1.0, 0.5, 0.5, "certified number of equilibria on the strip (cells of the decomposition)");
    /* legend: the counts that occur, then the curve kinds */
    int seen[8] = { 0 };
    for (long q = 0; q < (long) na * nk; q++)
        seen[label[q]] = 1;
    static const char *count_text[8] = { "0 equilibria", "1 equilibrium", "2 equilibria", "3 equilibria",
                                         "4 equilibria", "5 equilibria", "6 or more", "uncertified pixel" };
    const char *t[8 + ATLAS_MAX_CURVES];
    char k[8 + ATLAS_MAX_CURVES];
    int col[8 + ATLAS_MAX_CURVES], n = 0;
    for (int e = 0; e < 8; e++)
        if (seen[e])
        {
            plscol0(20 + e, r[e], g[e], b[e]);
            t[n] = count_text[e];
            k[n] = 'b';
            col[n++] = 20 + e;
        }
    for (int c = 0; c < ncol; c++)
    {
        t[n] = kind_name[c];
        k[n] = 's';
        col[n++] = palette[c % 6];
    }
    figx_legend_below(n, t, k, col, NULL, 3);
    plFree2dGrid(img, na, nk);
    return figx_close(f, path, msg, len);
}

int atlas_figure_write(const char *path, const atlas_t A, int nk, int na, const fmpq_t amax, char *msg, size_t len)
{
    int *label = calloc((size_t) na * nk, sizeof *label);
    long cap = 1024, npt = 0;
    section_point *pt = malloc((size_t) cap * sizeof *pt);
    int status = -1;
    if (label == NULL || pt == NULL)
    {
        snprintf(msg, len, "out of memory");
        goto out;
    }
    double amax_d = fmpq_get_d(amax);
    char csvpath[4096], curvepath[4096];
    figx_data_path(csvpath, sizeof csvpath, path, "");
    figx_data_path(curvepath, sizeof curvepath, path, "_curves");
    foilx_outfile_t oc, os;
    foilx_outfile_group_begin();
    FILE *fc = foilx_outfile_open(oc, csvpath), *fs = fc ? foilx_outfile_open(os, curvepath) : NULL;
    if (fc == NULL || fs == NULL)
    {
        snprintf(msg, len, "%s: cannot be written (%s)", fc ? curvepath : csvpath, strerror(errno));
        if (fc) foilx_outfile_abort(oc);
        foilx_outfile_group_end(0);
        goto out;
    }
    fprintf(fc, "# foilx atlas --figure: pixel centres (a, k) exact as a = amax (2i+1)/(2 na), k = -1 + (2j+1)/nk;\n"
                "# cell: index in the fibre over k (-1: on a section, not claimed); count certified when certified = 1\n"
                "j,i,k,a,cell,count,certified\n");
    fprintf(fs, "# foilx atlas --figure: the sections of the event curves over each row k (a: midpoint of the "
                "certified ball)\nk,a,curve\n");
    fmpq_t k, a;
    fmpq_init(k);
    fmpq_init(a);
    for (int j = 0; j < nk; j++)
    {
        atlas_fibre_t F;
        fmpq_set_si(k, 2 * j + 1 - nk, nk);
        int ok = atlas_fibre_init(F, A, k) == ATLAS_OK && F->status == ATLAS_OK;
        double kd = fmpq_get_d(k);
        for (slong s = 0; ok && s < F->nsec; s++)
        {
            double av = arf_get_d(arb_midref(F->sec[s].value), ARF_RND_NEAR);
            if (av > amax_d)
                continue;
            if (npt == cap)
            {
                section_point *p2 = realloc(pt, (size_t) (cap *= 2) * sizeof *pt);
                if (p2 == NULL)
                {
                    snprintf(msg, len, "out of memory");
                    break;
                }
                pt = p2;
            }
            pt[npt].a = av;
            pt[npt].k = kd;
            pt[npt++].curve = F->sec[s].curve;
            fprintf(fs, "%.17g,%.17g,%s\n", kd, av, F->sec[s].curve >= 0 ? A->curve[F->sec[s].curve].name : "");
        }
        for (int i = 0; i < na; i++)
        {
            slong cell = -1;
            int lab = LABEL_UNDECIDED, cert = 0;
            long cnt = -1;
            pixel_a(a, amax, i, na);
            if (ok && (cell = atlas_fibre_locate(F, a)) >= 0)
            {
                const atlas_count_struct *c = atlas_fibre_cell_count(F, A, cell);
                if (c != NULL && c->status == ATLAS_OK)
                {
                    cnt = (long) (c->n_axis + c->n_off);
                    cert = 1;
                    lab = cnt < 6 ? (int) cnt : 6;
                }
            }
            label[(long) j * na + i] = lab;
            fprintf(fc, "%d,%d,%.17g,%.17g,%ld,%ld,%d\n", j, i, kd, fmpq_get_d(a), (long) cell, cnt, cert);
        }
        atlas_fibre_clear(F);
    }
    fmpq_clear(k);
    fmpq_clear(a);
    if (draw(path, na, nk, amax_d, label, pt, npt, A, msg, len) != 0)
    {
        foilx_outfile_abort(oc);
        foilx_outfile_abort(os);
        foilx_outfile_group_end(0);
        goto out;
    }
    if (foilx_outfile_commit(oc) != 0 || foilx_outfile_commit(os) != 0)
    {
        snprintf(msg, len, "%s: write error", csvpath);
        foilx_outfile_group_end(0);
        goto out;
    }
    if (foilx_outfile_group_end(1) != 0)
    {
        snprintf(msg, len, "%s: the files could not be moved into place", path);
        goto out;
    }
    status = 0;
    for (long q = 0; q < (long) na * nk; q++)
        if (label[q] == LABEL_UNDECIDED)
            status = 1;
out:
    free(label);
    free(pt);
    return status;
}
