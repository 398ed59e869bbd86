/* The figure of foilx orbit (orbit_figure.c, over the internal figure layer;
   public types here). */
#ifndef FOILX_ORBIT_FIGURE_H
#define FOILX_ORBIT_FIGURE_H

#include <stddef.h>
#include <foilx/foilx.h>

/* Draws the n rows (t, x, y, px, py, H) into path (.png, .svg, .pdf) over
   the contours of U with the contact circles; the legend names outcome at
   time t, the title is params. 0, or -1 with msg. */
int orbit_draw(const char *path, const foilx_params *p, const double *rows, long n, const char *outcome, double t,
               const char *params, char *msg, size_t len);

#endif
