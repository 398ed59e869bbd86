/* The public figures (foilx_figures.h, libfoilx-figures): two plots over
   the figure layer of fig.h / figx_plot.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <foilx/foilx_figures.h>
#include "params.h"
#include "model.h"
#include "fig.h"
#include "figx_plot.h"

#define FIG_MAX_CELLS 4000

static foilx_status say(char *msg, size_t len, foilx_status st, const char *what)
{
    if (msg != NULL && len > 0)
        snprintf(msg, len, "%s", what);
    return st;
}

static foilx_status check_window(char *msg, size_t len, const char *path, double xlo, double xhi, double ylo,
                                 double yhi)
{
    if (path == NULL || fig_device_for_path(path) == NULL)
        return say(msg, len, FOILX_EBADNAME, "the file name must end in .png, .svg or .pdf");
    if (!(isfinite(xlo) && isfinite(xhi) && isfinite(ylo) && isfinite(yhi) && xlo < xhi && ylo < yhi))
        return say(msg, len, FOILX_EOPTION, "the window must be finite with xlo < xhi and ylo < yhi");
    return FOILX_OK;
}

static foilx_status finish(fig_t f, const char *path, char *msg, size_t len)
{
    char buf[512];
    if (figx_close(f, path, buf, sizeof buf) != 0)
        return say(msg, len, FOILX_ENUMERIC, buf);
    return say(msg, len, FOILX_OK, "");
}

foilx_status foilx_figure_potential(const char *path, const foilx_params *p, double xlo, double xhi,
                                    double ylo, double yhi, const foilx_equilibria_t eq, char *msg,
                                    size_t msg_len)
{
    char buf[512];
    foilx_status st = check_window(msg, msg_len, path, xlo, xhi, ylo, yhi);
    int code;
    if (st != FOILX_OK)
        return st;
    if ((code = foilx_params_check(buf, sizeof buf, p)) != FOILX_PARAMS_OK)
        return say(msg, msg_len, code == FOILX_PARAMS_TOO_LARGE ? FOILX_ELIMIT : FOILX_EDOMAIN, buf);
    model_d_t M;
    figx_field_t F;
    PLFLT lev[40];
    model_d_init(M, p);
    if (figx_field_init(F, 301, 301, xlo, xhi, ylo, yhi) != 0)
        return say(msg, msg_len, FOILX_ENOMEM, "out of memory");
    figx_field_set_U(F, M);
    int nlev = figx_levels_quantile(lev, 40, F, 0.02, 0.98);
    fig_t f;
    if (fig_open(f, path, FIG_COLUMN_WIDTH, FIG_COLUMN_HEIGHT, buf, sizeof buf) != 0)
    {
        figx_field_clear(F);
        return say(msg, msg_len, FOILX_ENUMERIC, buf);
    }
    fig_palette_print();
    figx_frame(xlo, xhi, ylo, yhi, 1, 0.12);
    figx_contour(F, lev, nlev, 3, 1, 1);
    figx_contact_circles(M, 5, 1, 1.5, 1);
    if (eq != NULL && eq->n > 0)
    {
        double *x = malloc(2 * (size_t) eq->n * sizeof *x);
        if (x != NULL)
        {
            for (slong i = 0; i < eq->n; i++)
            {
                x[i] = arf_get_d(arb_midref(eq->eq[i].x), ARF_RND_NEAR);
                x[eq->n + i] = arf_get_d(arb_midref(eq->eq[i].y), ARF_RND_NEAR);
            }
            figx_points((int) eq->n, x, x + eq->n, 1, 0.8);
            free(x);
        }
    }
    plcol0(1);
    pllab("x", "y", "contours of U; red: contact circles; dots: equilibria");
    figx_field_clear(F);
    return finish(f, path, msg, msg_len);
}

foilx_status foilx_figure_map(const char *path, const int *value, int nx, int ny, double xlo, double xhi,
                              double ylo, double yhi, const char *xlabel, const char *ylabel, const char *title,
                              char *msg, size_t msg_len)
{
    char buf[512];
    foilx_status st = check_window(msg, msg_len, path, xlo, xhi, ylo, yhi);
    if (st != FOILX_OK)
        return st;
    if (value == NULL || nx < 1 || ny < 1 || nx > FIG_MAX_CELLS || ny > FIG_MAX_CELLS)
        return say(msg, msg_len, FOILX_EOPTION, "the map must have 1 to 4000 cells a side");
    int vmax = 0;
    for (long k = 0; k < (long) nx * ny; k++)
    {
        if (value[k] < 0)
            return say(msg, msg_len, FOILX_EOPTION, "map values must be >= 0");
        if (value[k] > vmax)
            vmax = value[k];
    }
    /* plimage draws a cell between consecutive nodes with the colour of the
       first: nx + 1 by ny + 1 nodes (the last column and row repeated)
       give nx by ny cells, each over its own rectangle */
    PLFLT **img;
    plAlloc2dGrid(&img, nx + 1, ny + 1);
    for (int i = 0; i <= nx; i++)
        for (int j = 0; j <= ny; j++)
            img[i][j] = value[(long) (j < ny ? j : ny - 1) * nx + (i < nx ? i : nx - 1)];
    fig_t f;
    if (fig_open(f, path, FIG_COLUMN_WIDTH, FIG_COLUMN_HEIGHT, buf, sizeof buf) != 0)
    {
        plFree2dGrid(img, nx + 1, ny + 1);
        return say(msg, msg_len, FOILX_ENUMERIC, buf);
    }
    fig_palette_print();
    pladv(0);
    plvpor(0.12, 0.82, 0.14, 0.9);
    plwind(xlo, xhi, ylo, yhi);
    figx_cmap1_grey(0.97, 0.05);
    plimage((PLFLT_MATRIX) img, nx + 1, ny + 1, xlo, xhi, ylo, yhi, 0, vmax > 0 ? vmax : 1, xlo, xhi, ylo, yhi);
    plcol0(1);
    plbox("bcnst", 0, 0, "bcnstv", 0, 0);
    pllab(xlabel != NULL ? xlabel : "", ylabel != NULL ? ylabel : "", title != NULL ? title : "");
    figx_colorbar(0, vmax > 0 ? vmax : 1, "");
    plFree2dGrid(img, nx + 1, ny + 1);
    return finish(f, path, msg, msg_len);
}
