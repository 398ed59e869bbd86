/* Figures of foilx results: PNG, SVG or PDF (by the file's extension)
   through PLplot's cairo driver. A separate library, libfoilx-figures
   (pkg-config foilx-figures): libfoilx itself never loads PLplot.

   Each function writes the whole file or nothing (a temporary file beside
   it, renamed into place when complete) and returns FOILX_OK, FOILX_EOPTION
   (bad window or size; msg says why), FOILX_EBADNAME (an extension other
   than .png, .svg, .pdf), or FOILX_ENUMERIC (PLplot failed or the file could
   not be written; msg names the file). msg may be NULL. Figures are drawn
   one at a time: PLplot is not thread-safe, so the caller serialises calls
   of these functions (they may run beside any libfoilx computation). A fatal
   PLplot error ends the process (PLplot's design: plexit). */
#ifndef FOILX_FIGURES_PUBLIC_H
#define FOILX_FIGURES_PUBLIC_H

#include <stddef.h>
#include "foilx_export.h"
#include "foilx_status.h"
#include "foilx_params.h"
#include "foilx_equilibria.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Contours of U over [xlo, xhi] x [ylo, yhi] (40 levels at quantiles), the
   contact circles in red and, when eq is not NULL, its equilibria as dots
   (the box midpoints). */
FOILX_API foilx_status foilx_figure_potential(const char *path, const foilx_params *p, double xlo, double xhi,
                                              double ylo, double yhi, const foilx_equilibria_t eq,
                                              char *msg, size_t msg_len);

/* A map of small integers (counts, outcome labels): value[j * nx + i] at
   the cell centre (xlo + (i + 1/2)(xhi - xlo)/nx, ylo + (j + 1/2)(yhi - ylo)/ny),
   drawn in grey levels from 0 (white) to the largest value (black), with a
   colour bar; xlabel, ylabel, title (may be NULL) in PLplot's text syntax. */
FOILX_API foilx_status foilx_figure_map(const char *path, const int *value, int nx, int ny, double xlo,
                                        double xhi, double ylo, double yhi, const char *xlabel,
                                        const char *ylabel, const char *title, char *msg, size_t msg_len);

#ifdef __cplusplus
}
#endif

#endif
