/* The figures of foilx scatter (moved from cmd_scatter.c when it became a
   client of the public API: the same drawing calls, so the same files). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "scatter_figure.h"
#include "fig.h"
#include "figx_plot.h"

int scatter_figure_format_ok(const char *path)
{
    return fig_device_for_path(path) != NULL;
}

static const int line_col[SCATTER_MAX_E] = { 1, 6, 5, 7, 8, 2, 3, 1 };
static const int line_sty[SCATTER_MAX_E] = { 1, 2, 3, 4, 5, 6, 7, 8 };

int scatter_figure_draw(const char *path, int which, int nE, const double *E, const foilx_scatter_struct *S,
                        double blo, double bhi, const char *title, char *msg, size_t len)
{
    fig_t f;
    double lo = INFINITY, hi = -INFINITY;
    for (int e = 0; e < nE; e++)
        for (long k = 0; k < S[e].n; k++)
        {
            double v = which == 0 ? S[e].theta[k] : S[e].b1[k];
            if (isfinite(v))
            {
                lo = fmin(lo, v);
                hi = fmax(hi, v);
            }
        }
    if (!(hi > lo))
    {
        lo = -1;
        hi = 1;
    }
    double pad = 0.05 * (hi - lo);
    lo -= pad;
    hi += pad;
    if (fig_open(f, path, FIG_COLUMN_WIDTH, FIG_COLUMN_HEIGHT, msg, len) != 0)
        return -1;
    plschr(0, 0.8);
    figx_frame(blo, bhi, lo, hi, 0, 0.30);  /* the legend below: no curve hidden */
    pllab("impact parameter b#d0#u [L]", which == 0 ? "scattering angle #gh [rad]" : "deviation b#d1#u [L]", "");
    plmtex("t", 1.0, 0.5, 0.5, title);
    char lab[SCATTER_MAX_E][64];
    const char *text[SCATTER_MAX_E + 1];
    char kind[SCATTER_MAX_E + 1];
    int col[SCATTER_MAX_E + 1], sty[SCATTER_MAX_E + 1];
    PLFLT *x = malloc(S[0].n * sizeof(PLFLT)), *y = malloc(S[0].n * sizeof(PLFLT));
    for (int e = 0; e < nE && x && y; e++)
    {
        /* Draw each run of escaping b0 as one polyline: the curve breaks
           where the trajectories fall. */
        plcol0(line_col[e]);
        pllsty(line_sty[e] > 8 ? 1 : line_sty[e]);
        plwidth(1.5);
        long m = 0;
        for (long k = 0; k <= S[e].n; k++)
        {
            double v = k < S[e].n ? (which == 0 ? S[e].theta[k] : S[e].b1[k]) : NAN;
            /* theta jumps by 2 pi through back-scattering: break there too. */
            if (isfinite(v) && m > 0 && which == 0 && fabs(v - y[m - 1]) > M_PI)
            {
                plline(m, x, y);
                m = 0;
            }
            if (isfinite(v))
            {
                x[m] = S[e].b0[k];
                y[m] = v;
                m++;
            }
            else
            {
                if (m > 1)
                    plline(m, x, y);
                m = 0;
            }
        }
        pllsty(1);
        /* Dotted lines bounding the b0 ranges that fall onto a singularity. */
        long rg[256];
        long nr = foilx_scatter_fall_ranges(rg, 128, S + e);
        pllsty(3);
        plwidth(0.8);
        for (long r = 0; r < nr && r < 128; r++)
            for (int side = 0; side < 2; side++)
            {
                long k = rg[2 * r + side];
                long kn = side == 0 ? k - 1 : k + 1;
                double b = (kn >= 0 && kn < S[e].n) ? 0.5 * (S[e].b0[k] + S[e].b0[kn]) : S[e].b0[k];
                PLFLT bx[2] = { b, b }, by[2] = { lo, hi };
                plline(2, bx, by);
            }
        pllsty(1);
        plwidth(1);
        snprintf(lab[e], sizeof lab[e], "E = %g", E[e]);
        text[e] = lab[e];
        kind[e] = 'l';
        col[e] = line_col[e];
        sty[e] = line_sty[e];
    }
    free(x);
    free(y);
    text[nE] = "bounds of falling b#d0#u ranges (colour of E)";
    kind[nE] = 'l';
    col[nE] = 3;
    sty[nE] = 3;
    /* Below the axis label: placed from a viewport reaching lower. */
    plvpor(0.11, 0.96, 0.24, 0.92);
    figx_legend_below(nE + 1, text, kind, col, sty, 2);
    return figx_close(f, path, msg, len);
}

