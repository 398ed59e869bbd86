/* foilx atlas --figure (src/cli/atlas_figure.c). */
#ifndef FOILX_ATLAS_FIGURE_H
#define FOILX_ATLAS_FIGURE_H

#include "cont_atlas.h"

/* Draws the strip 0 < a < amax, -1 < k < 1 on nk rows (even) of na pixels:
   each pixel centre (exact rational) located in the fibre over its row's k
   and coloured by the certified count of its cell; the sections as dots by
   kind of curve; writes PATH and, beside it, PATH's .csv (pixels) and
   _curves.csv (sections), all or none. Returns 0, 1 when some pixel is not
   certified (files written), -1 with a one-line reason in msg. */
int atlas_figure_write(const char *path, const atlas_t A, int nk, int na, const fmpq_t amax, char *msg, size_t len);

#endif
