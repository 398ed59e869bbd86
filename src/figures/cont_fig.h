/* The bifurcation diagram: coordinates of the continued equilibria against
   the parameter (PLplot through fig.h), line style by Hessian type, folds and
   pitchforks marked, certified critical values as vertical lines. */
#ifndef FOILX_CONT_FIG_H
#define FOILX_CONT_FIG_H

#include <stddef.h>
#include "cont.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Writes the diagram to path (.png, .svg, .pdf). marks[nmarks] are the
   certified critical values of the parameter (may be 0). Returns 0 on
   success, -1 with a one-line message in msg. */
int cont_fig_diagram(const char *path, const cont_result_t r, cont_param param, const double *marks,
                     slong nmarks, const char *title, char *msg, size_t msg_len);

#ifdef __cplusplus
}
#endif

#endif
