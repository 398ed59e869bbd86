#include <math.h>
#include <string.h>
#include <plplot/plplot.h>
#include "cont_fig.h"
#include "fig.h"

/* colour, line style and width per Hessian type */
static const PLINT type_col[4] = { 6, 7, 1, 3 };
static const PLINT type_sty[4] = { 2, 3, 1, 1 };
static const PLFLT type_wid[4] = { 2.0, 2.0, 2.0, 1.0 };

static void draw_runs(const cont_result_t r, int coord)
{
    for (slong i = 0; i < r->nbranch; i++)
    {
        const cont_branch_struct *b = r->br + i;
        slong j0 = 0;
        while (j0 + 1 < b->n)
        {
            cont_pot_type t = b->pt[j0 + 1].type;
            slong j1 = j0 + 1;
            while (j1 + 1 < b->n && b->pt[j1 + 1].type == t)
                j1++;
            slong n = j1 - j0 + 1;
            PLFLT *x = flint_malloc(n * sizeof(PLFLT)), *y = flint_malloc(n * sizeof(PLFLT));
            for (slong k = 0; k < n; k++)
            {
                x[k] = b->pt[j0 + k].lambda;
                y[k] = coord ? b->pt[j0 + k].y : b->pt[j0 + k].x;
            }
            plcol0(type_col[t]);
            pllsty(type_sty[t]);
            plwidth(type_wid[t]);
            plline((PLINT) n, x, y);
            flint_free(x);
            flint_free(y);
            j0 = j1;
        }
    }
    pllsty(1);
    plwidth(1);
}

static void panel(const cont_result_t r, cont_param param, const double *marks, slong nmarks,
                  int coord, double lo, double hi, int last, const char *title)
{
    double vmin = INFINITY, vmax = -INFINITY;
    for (slong i = 0; i < r->nbranch; i++)
        for (slong j = 0; j < r->br[i].n; j++)
        {
            double v = coord ? r->br[i].pt[j].y : r->br[i].pt[j].x;
            vmin = fmin(vmin, v);
            vmax = fmax(vmax, v);
        }
    if (!(vmax > vmin))
    {
        vmin = (isfinite(vmin) ? vmin : 0) - 1;
        vmax = vmin + 2;
    }
    double pad = 0.08 * (vmax - vmin);
    plvpor(0.12, 0.95, last ? 0.30 : 0.64, last ? 0.60 : 0.94);
    plwind(lo, hi, vmin - pad, vmax + pad);
    plcol0(1);
    plbox(last ? "bcnst" : "bcst", 0, 0, "bcnstv", 0, 0);
    char lab[64];
    snprintf(lab, sizeof lab, "%s of the equilibrium", coord ? "y#dc#u" : "x#dc#u");
    plmtex("l", 5.0, 0.5, 0.5, lab);
    if (last)
        plmtex("b", 3.0, 0.5, 0.5, cont_param_name(param));
    else
        plmtex("t", 1.0, 0.5, 0.5, title);
    /* certified critical values */
    plcol0(5);
    pllsty(3);
    for (slong i = 0; i < nmarks; i++)
        if (marks[i] >= lo && marks[i] <= hi)
        {
            PLFLT xs[2] = { marks[i], marks[i] }, ys[2] = { vmin - pad, vmax + pad };
            plline(2, xs, ys);
        }
    pllsty(1);
    draw_runs(r, coord);
    /* folds (triangles) and pitchforks (circles) */
    for (slong i = 0; i < r->nspecial; i++)
    {
        const cont_special_struct *s = r->sp + i;
        PLFLT x = s->lambda, y = coord ? s->y : s->x;
        if (s->kind == CONT_SP_FOLD || s->kind == CONT_SP_PITCHFORK_Y || s->kind == CONT_SP_PITCHFORK_X
            || s->kind == CONT_SP_BRANCH_POINT)
        {
            plcol0(5);
            plstring(1, &x, &y, s->kind == CONT_SP_FOLD ? "\u25B2" : "\u25CF");
        }
    }
}

int cont_fig_diagram(const char *path, const cont_result_t r, cont_param param, const double *marks,
                     slong nmarks, const char *title, char *msg, size_t msg_len)
{
    fig_t f;
    double lo = INFINITY, hi = -INFINITY;
    for (slong i = 0; i < r->nbranch; i++)
        for (slong j = 0; j < r->br[i].n; j++)
        {
            lo = fmin(lo, r->br[i].pt[j].lambda);
            hi = fmax(hi, r->br[i].pt[j].lambda);
        }
    if (!(hi > lo))
    {
        snprintf(msg, msg_len, "%s: nothing to draw (no branch in the range)", path);
        return -1;
    }
    if (fig_open(f, path, FIG_COLUMN_WIDTH, (int) (1.5 * FIG_COLUMN_HEIGHT), msg, msg_len) != 0)
        return -1;
    pladv(0);
    plschr(0, 0.8);
    panel(r, param, marks, nmarks, 1, lo, hi, 0, title);
    panel(r, param, marks, nmarks, 0, lo, hi, 1, title);

    /* legend: the types present, the markers */
    int present[4] = { 0, 0, 0, 0 }, nfold = 0, npitch = 0;
    for (slong i = 0; i < r->nbranch; i++)
        for (slong j = 1; j < r->br[i].n; j++)
            present[r->br[i].pt[j].type] = 1;
    for (slong i = 0; i < r->nspecial; i++)
    {
        nfold += r->sp[i].kind == CONT_SP_FOLD;
        npitch += r->sp[i].kind == CONT_SP_PITCHFORK_X || r->sp[i].kind == CONT_SP_PITCHFORK_Y;
    }
    static const char *names[4] = { "maximum of U (flow: saddle-saddle)", "minimum of U (center-center)",
                                     "saddle of U (flow: saddle-center)", "degenerate" };
    PLINT opt[8], tcol[8], lcol[8], lsty[8], scol[8], snum[8];
    PLFLT lwid[8], ssc[8];
    const char *text[8], *sym[8];
    int n = 0;
    for (int t = 2; t >= 0; t--)
    {
        int tt = t == 2 ? 2 : t == 1 ? 0 : 1;
        if (!present[tt])
            continue;
        opt[n] = PL_LEGEND_LINE; tcol[n] = 1; text[n] = names[tt];
        lcol[n] = type_col[tt]; lsty[n] = type_sty[tt]; lwid[n] = type_wid[tt];
        scol[n] = 1; ssc[n] = 1; snum[n] = 1; sym[n] = "";
        n++;
    }
    if (nfold)
    {
        opt[n] = PL_LEGEND_SYMBOL; tcol[n] = 1; text[n] = "fold (refined)";
        lcol[n] = 1; lsty[n] = 1; lwid[n] = 1; scol[n] = 5; ssc[n] = 1; snum[n] = 1; sym[n] = "\u25B2";
        n++;
    }
    if (npitch)
    {
        opt[n] = PL_LEGEND_SYMBOL; tcol[n] = 1; text[n] = "pitchfork (refined)";
        lcol[n] = 1; lsty[n] = 1; lwid[n] = 1; scol[n] = 5; ssc[n] = 1; snum[n] = 1; sym[n] = "\u25CF";
        n++;
    }
    if (nmarks)
    {
        opt[n] = PL_LEGEND_LINE; tcol[n] = 1; text[n] = "certified critical value";
        lcol[n] = 5; lsty[n] = 3; lwid[n] = 1; scol[n] = 1; ssc[n] = 1; snum[n] = 1; sym[n] = "";
        n++;
    }
    PLFLT lw, lh;
    plvpor(0.12, 0.95, 0.30, 0.60);
    plwind(0, 1, 0, 1);
    pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_OUTSIDE | PL_POSITION_BOTTOM,
             0.0, 0.30, 0.08, 0, 1, 1, (n + 1) / 2, 2, n, opt, 0.8, 0.7, 1.8, 0.0, tcol, text,
             NULL, NULL, NULL, NULL, lcol, lsty, lwid, scol, ssc, snum, sym);
    if (fig_close(f) != 0)
    {
        snprintf(msg, msg_len, "%s", fig_error());
        return -1;
    }
    return 0;
}
