/* Shared plotting helpers for the dynamics figures (on top of fig.h and the
   PLplot C API). All draw into the current PLplot viewport/window; none
   changes the page. Colours are cmap0 indices of fig_palette_print. */
#ifndef FOILX_FIGX_PLOT_H
#define FOILX_FIGX_PLOT_H

#include <stdio.h>
#include <plplot/plplot.h>
#include "model.h"
#include "fig.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A sampled scalar field on the nodes x_i = xlo + i (xhi - xlo)/(nx - 1),
   likewise y_j; z[i][j] (PLplot layout), NaN where undefined. */
typedef struct
{
    int nx, ny;
    double xlo, xhi, ylo, yhi;
    PLFLT **z;
    PLFLT *xg, *yg;
}
figx_field_struct;

typedef figx_field_struct figx_field_t[1];

/* Returns 0 or -1 (allocation failed / empty grid). */
int figx_field_init(figx_field_t F, int nx, int ny, double xlo, double xhi, double ylo, double yhi);
void figx_field_clear(figx_field_t F);
/* z = U(x, y) (NaN inside the contact discs). */
void figx_field_set_U(figx_field_t F, const model_d_t M);

/* n levels at equally spaced quantiles (between qlo and qhi in (0,1)) of
   the finite values of F: contours that are evenly spread over the picture
   even though U -> -inf at the contact circles. Returns the count written. */
int figx_levels_quantile(PLFLT *lev, int n, const figx_field_t F, double qlo, double qhi);

/* Contours of F at the given levels in colour col0, line style lsty (1
   solid, 2 dashed...). Undefined values are treated as below every level. */
void figx_contour(const figx_field_t F, const PLFLT *lev, int n, int col0, int lsty, PLFLT width);

/* The contact circles (x -+ a)^2 + y^2 = R^2 (2.2), colour col0, style lsty;
   filled with the background colour first when fill is set. */
void figx_contact_circles(const model_d_t M, int col0, int lsty, PLFLT width, int fill);

/* Sets cmap1 to a grey ramp from light (t = 0) to dark (t = 1): readable in
   grey print by construction (luminance is monotone). */
void figx_cmap1_grey(double light, double dark);

/* A vertical colour bar for cmap1 with values lo..hi and label. */
void figx_colorbar(double lo, double hi, const char *label);

/* Points (x_i, y_i) as filled dots of colour col0 (PLplot symbol size scale). */
void figx_points(int n, const double *x, const double *y, int col0, PLFLT scale);

/* A legend of n entries in a corner of the viewport (position: PLplot
   PL_POSITION_* flags, inside). kind[i]: 'l' line (colour, style), 'b' filled
   box (colour), 's' dot symbol (colour). */
void figx_legend(int n, const char *const *text, const char *kind, const int *col0,
                 const int *lsty, PLINT position);

/* Advances to the next (sub)page (pladv(0)), sets up the viewport and window for [xlo, xhi] x [ylo, yhi] inside the
   page fraction [0.11, 0.96] x [bottom, 0.92] (equal scales when equal is
   set) and draws the box with ticks and numeric labels in black. */
void figx_frame(double xlo, double xhi, double ylo, double yhi, int equal, double bottom);

/* As figx_frame, without advancing the page, in the viewport
   [vx0, vx1] x [vy0, vy1] (normalised page coordinates): for panels. */
void figx_frame_at(double xlo, double xhi, double ylo, double yhi, double vx0, double vx1,
                   double vy0, double vy1);

/* As figx_legend, but below the viewport (room left by figx_frame's bottom),
   in ncol columns. */
void figx_legend_below(int n, const char *const *text, const char *kind, const int *col0,
                       const int *lsty, int ncol);

/* A basins figure (foilx basins, basins --certify, boundary): opens path at
   the column width with a height from the aspect of the box, draws the frame
   (equal scales, room for a legend below) and the label image label[j * nx + i]
   in the basins colours (labels 0..5: left dark grey, right light grey,
   escapes white, undecided orange, failed red, in-disc white). Returns 0, or
   -1 with the reason in msg (then nothing is open). */
int figx_basins_open(fig_t f, const char *path, const unsigned char *label, int nx, int ny, double xlo,
                     double xhi, double ylo, double yhi, char *msg, size_t len);

/* Over a basins image: the frame's box, the contact circles, the equilibria
   inside the window (dyn_crit_find: the certified list, floating point if
   undecided; *cert says which), the axis labels of the rest starts and the
   title. Returns the number of equilibria drawn. */
int figx_basins_overlay(int *cert, const model_d_t M, const foilx_params_t p, double xlo, double xhi, double ylo,
                        double yhi, const char *title);

/* The legend below a basins figure: the entries e with show[e] != 0, the
   label colours in cmap0 2 (left), 4 (right), 8 (undecided), 9 (failed). */
void figx_basins_legend(int n, const char *const *text, const char *kind, const int *col0, const int *show);

/* Closes the figure (fig_close: the file appears whole); returns 0, or -1
   with fig_error() ("PATH: reason") in msg. For the drawing functions of the
   commands, which report through (msg, len). */
int figx_close(fig_t f, const char *path, char *msg, size_t len);

/* The data file beside an image: "dir/name.png" -> "dir/name<suffix>.csv". */
void figx_data_path(char *buf, size_t len, const char *image_path, const char *suffix);

#ifdef __cplusplus
}
#endif

#endif
