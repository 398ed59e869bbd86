/* The figure of foilx orbit: the trajectory over the contours of U (PLplot
   through the figure layer, which the public API does not cover). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "fig.h"
#include "figx_plot.h"
#include "model.h"
#include "orbit_figure.h"

int orbit_draw(const char *path, const foilx_params *p, const double *rows, long n, const char *outcome, double t,
               const char *params, char *msg, size_t len)
{
    model_d_t M;
    model_d_init(M, p);
    double xlo = -M->a - 1.5 * M->R, xhi = M->a + 1.5 * M->R, ylo = -1.5 * M->R, yhi = 1.5 * M->R;
    for (long k = 0; k < n; k++)
    {
        const double *r = rows + 6 * k;
        xlo = fmin(xlo, r[1]); xhi = fmax(xhi, r[1]);
        ylo = fmin(ylo, r[2]); yhi = fmax(yhi, r[2]);
    }
    double pad = 0.06 * fmax(xhi - xlo, yhi - ylo);
    xlo -= pad; xhi += pad; ylo -= pad; yhi += pad;
    yhi += 0.3 * (yhi - ylo);  /* room for the legend */
    /* Equal axes: the page follows the box's aspect (within limits). */
    double aspect = fmin(1.4, fmax(0.45, (yhi - ylo) / (xhi - xlo)));
    int height = (int) (FIG_COLUMN_WIDTH * aspect * 0.92 + 60);
    fig_t f;
    figx_field_t F;
    if (figx_field_init(F, 240, 240, xlo, xhi, ylo, yhi) != 0)
    {
        snprintf(msg, len, "out of memory");
        return -1;
    }
    figx_field_set_U(F, M);
    if (fig_open(f, path, FIG_COLUMN_WIDTH, height, msg, len) != 0)
    {
        figx_field_clear(F);
        return -1;
    }
    PLFLT lev[16];
    int nl = figx_levels_quantile(lev, 16, F, 0.03, 0.97);
    plschr(0, 0.8);
    plenv(xlo, xhi, ylo, yhi, 1, 0);
    pllab("x#dc#u [L]", "y#dc#u [L]", "");
    plmtex("t", 1.2, 0.5, 0.5, params);
    figx_contour(F, lev, nl, 3, 1, 1);
    figx_contact_circles(M, 5, 1, 2, 0);
    PLFLT *x = malloc(n * sizeof(PLFLT)), *y = malloc(n * sizeof(PLFLT));
    if (x != NULL && y != NULL && n > 0)
    {
        for (long k = 0; k < n; k++)
        {
            x[k] = rows[6 * k + 1];
            y[k] = rows[6 * k + 2];
        }
        plcol0(6);
        plwidth(2);
        plline(n, x, y);
        plwidth(1);
        double sx = x[0], sy = y[0], ex = x[n - 1], ey = y[n - 1];
        figx_points(1, &sx, &sy, 1, 1.0);
        figx_points(1, &ex, &ey, 5, 1.0);
    }
    free(x);
    free(y);
    char out[96];
    snprintf(out, sizeof out, "trajectory: %s at t = %.4g", outcome, t);
    const char *text[4] = { out, "start", "contact circles (2.2)", "contours of U" };
    const char kind[4] = { 'l', 's', 'l', 'l' };
    const int col[4] = { 6, 1, 5, 3 };
    figx_legend(4, text, kind, col, NULL, PL_POSITION_TOP | PL_POSITION_RIGHT);
    figx_field_clear(F);
    return figx_close(f, path, msg, len);
}

