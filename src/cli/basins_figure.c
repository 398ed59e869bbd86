/* The figures of foilx basins and basins --certify (moved from cmd_basins.c
   and basins_certify.c when they became clients of the public API: the
   same drawing calls, so the same files). */
#include <stdio.h>
#include "basins_figure.h"
#include "fig.h"
#include "figx_plot.h"
#include "model.h"

int basins_figure_draw(const char *path, const foilx_params *p, const foilx_basins_t B, const foilx_basins_opts_t bo,
                       const char *title, char *msg, size_t len)
{
    fig_t f;
    model_d_t M;
    int nx = B->nx, ny = B->ny;
    model_d_init(M, p);
    if (figx_basins_open(f, path, B->label, nx, ny, bo->xlo, bo->xhi, bo->ylo, bo->yhi, msg, len) != 0)
        return -1;
    /* The curve separating the left and right basins (only without escapes,
       as in Fig. 5): the 1/2-level of 0 (left) / 1 (right), discs taking the
       label of their own source. */
    if (B->count[FOILX_OUTCOME_ESCAPES] == 0 && nx >= 2 && ny >= 2)
    {
        figx_field_t F;
        if (figx_field_init(F, nx, ny, foilx_basins_x(bo, 0), foilx_basins_x(bo, nx - 1),
                            foilx_basins_y(bo, 0), foilx_basins_y(bo, ny - 1)) == 0)
        {
            for (int i = 0; i < nx; i++)
                for (int j = 0; j < ny; j++)
                {
                    int l = B->label[(long) j * nx + i];
                    F->z[i][j] = l == FOILX_OUTCOME_FALLS_LEFT ? 0 : l == FOILX_OUTCOME_FALLS_RIGHT ? 1
                               : l == FOILX_OUTCOME_FORBIDDEN ? (F->xg[i] < 0 ? 0 : 1) : 0.5;
                }
            PLFLT half = 0.5;
            figx_contour(F, &half, 1, 1, 1, 2);
            figx_field_clear(F);
        }
    }
    int cert, nin = figx_basins_overlay(&cert, M, p, bo->xlo, bo->xhi, bo->ylo, bo->yhi, title);
    const char *text[7] = { "falls onto the left source", "falls onto the right source", "escapes to infinity (white)",
                            "undecided (time limit)", "contact circles (2.2)", "left/right boundary",
                            cert ? "equilibria (certified)" : "equilibria (floating point)" };
    const char kind[7] = { 'b', 'b', 'b', 'b', 'l', 'l', 's' };
    const int col[7] = { 2, 4, 0, 8, 5, 1, 7 };
    /* Only the entries that occur. */
    const int show[7] = { B->count[0] != 0, B->count[1] != 0, B->count[2] != 0, B->count[3] != 0, 1,
                          B->count[FOILX_OUTCOME_ESCAPES] == 0, nin != 0 };
    figx_basins_legend(7, text, kind, col, show);
    return figx_close(f, path, msg, len);
}

int basins_figure_draw_certified(const char *path, const foilx_params *p, const foilx_basins_cert_t B,
                                 const foilx_basins_opts_t bo, const char *title, char *msg, size_t len)
{
    fig_t f;
    model_d_t M;
    model_d_init(M, p);
    if (figx_basins_open(f, path, B->label, B->nx, B->ny, bo->xlo, bo->xhi, bo->ylo, bo->yhi, msg, len) != 0)
        return -1;
    int cert, nin = figx_basins_overlay(&cert, M, p, bo->xlo, bo->xhi, bo->ylo, bo->yhi, title);
    char tu[160], tf[96];
    snprintf(tu, sizeof tu, "undecided: %ld (%.2f%% cert.)",
             B->count[FOILX_OUTCOME_UNDECIDED], B->ndomain ? 100.0 * B->ncert / B->ndomain : 100.0);
    snprintf(tf, sizeof tf, "failed: %ld px", B->count[FOILX_OUTCOME_FAILED]);
    const char *text[7] = { "left source (certified)", "right source (certified)",
                            "escapes (certified, white)", tu, tf, "contact circles (2.2)",
                            cert ? "equilibria (certified)" : "equilibria (floating point)" };
    const char kind[7] = { 'b', 'b', 'b', 'b', 'b', 'l', 's' };
    const int col[7] = { 2, 4, 0, 8, 9, 5, 7 };
    const int show[7] = { B->count[0] != 0, B->count[1] != 0, B->count[2] != 0, 1,
                          B->count[FOILX_OUTCOME_FAILED] != 0, 1, nin != 0 };
    figx_basins_legend(7, text, kind, col, show);
    return figx_close(f, path, msg, len);
}
