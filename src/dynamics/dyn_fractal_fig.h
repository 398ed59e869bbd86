/* The fractal measures of dyn_fractal.h for the paper's figures
   (HEURISTIC: the labels are floating-point integration outcomes):
   - Figs. 5, 6: the basin boundaries in the plane of initial positions
     (dyn_boundary_label: p = 0 or speed V aimed at the origin), sliced by
     M horizontal lines y = Y_i drawn uniformly in [ylo, yhi] (seeded), each
     line the segment [xlo, xhi]; plane dimension = 1 + d_line, uncertainty
     dimension 2 - alpha. A start inside a contact disc is labelled as fallen
     onto that source, so the contact circles do not count as boundary.
   - Fig. 7: the singular set of the scattering function theta(b0): the b0
     where the outcome (falls-left, falls-right, escapes) changes, for the
     scattering runs of dyn_scatter.h at energy E from the line y = y0; the
     range [xlo, xhi] of b0 cut into M equal pieces (the lines); dimension
     d_line, uncertainty dimension 1 - alpha. Inside an escaping range theta
     is continuous in these runs (foilx scatter draws it); its singular
     points are the ends of the fall ranges, so this set is the one measured. */
#ifndef FOILX_DYN_FRACTAL_FIG_H
#define FOILX_DYN_FRACTAL_FIG_H

#include "dyn_boundary.h"
#include "dyn_fractal.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    int fig;                     /* 5, 6 (plane) or 7 (scattering line) */
    double xlo, xhi, ylo, yhi;   /* window (fig 7: b0 range in [xlo, xhi]) */
    dyn_init_kind init;          /* figs 5, 6 */
    double V;
    double E, y0;                /* fig 7 */
    int early;                   /* proven capture annuli (default 1) */
    double Y[4096];              /* out: the lines y = Y_i (figs 5, 6) or the pieces' left ends (fig 7) */
    double len;                  /* out: the length of a line (eps = len 2^-level) */
}
dyn_fractal_fig_struct;

/* Returns 0, or -1 (invalid setup, e.g. E <= U on the start line). */
int dyn_fractal_fig_compute(dyn_fractal_t F, dyn_fractal_fig_struct *fg, const model_d_t M, const dyn_opts_t o,
                            const dyn_fractal_opts_t fo);

#ifdef __cplusplus
}
#endif

#endif
