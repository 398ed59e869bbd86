/* The figures of foilx scatter (scatter_figure.c, over the internal figure
   layer; public types here, so that cmd_scatter is a client of the public
   API). */
#ifndef FOILX_SCATTER_FIGURE_H
#define FOILX_SCATTER_FIGURE_H

#include <stddef.h>
#include <foilx/foilx.h>

#define SCATTER_MAX_E 8

/* 1 if path's extension names a figure format (.png, .svg, .pdf). */
int scatter_figure_format_ok(const char *path);
/* theta(b0) (which 0, Fig. 7) or b1(b0) (which 1, Fig. 8) of the nE <=
   SCATTER_MAX_E runs S[e] at the energies E[e] over [blo, bhi], with the
   dotted bounds of the falling ranges. 0, or -1 with msg. */
int scatter_figure_draw(const char *path, int which, int nE, const double *E, const foilx_scatter_struct *S,
                        double blo, double bhi, const char *title, char *msg, size_t len);

#endif
