/* The figures of foilx basins and basins --certify (basins_figure.c, over
   the internal figure layer, which the public API does not cover; public
   types here, so that the commands are clients of the public API). */
#ifndef FOILX_BASINS_FIGURE_H
#define FOILX_BASINS_FIGURE_H

#include <stddef.h>
#include <foilx/foilx.h>

/* The floating-point basins B of the grid bo: labels, the left/right
   separating curve (when nothing escapes), contact circles, equilibria,
   legend and title. 0, or -1 with msg. */
int basins_figure_draw(const char *path, const foilx_params *p, const foilx_basins_t B, const foilx_basins_opts_t bo,
                       const char *title, char *msg, size_t len);
/* The certified basins C (undecided and failed pixels in their own colours). */
int basins_figure_draw_certified(const char *path, const foilx_params *p, const foilx_basins_cert_t C,
                                 const foilx_basins_opts_t bo, const char *title, char *msg, size_t len);

#endif
