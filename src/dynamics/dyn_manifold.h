/* The separating curve of Fig. 5 as the brake points of periodic orbits
   (FLOATING POINT, heuristic): on a horizontal line y = y0 of the plane of
   initial positions at rest, the left/right basin boundary found by
   bisection on the outcome of rest starts (dyn_integrate.h), and,
   independently, the point of the line where a periodic brake orbit has a
   turning point (p = 0), found by Newton (dyn_periodic.h):
   - kind 1: a brake orbit of half period t (p = 0 again at t), the Lyapunov
     orbits of the saddle x centre equilibria (energies between the saddle
     and the saddle x saddle equilibrium);
   - kind 2: a brake orbit symmetric under y -> -y, of quarter period t
     (crossing y = 0 with p_x = 0 at t), above the saddle x saddle energy.
   The union of these orbits over the energy is a two-dimensional invariant
   surface of the flow (continuing the centre manifold of the saddle x centre
   equilibria); its intersection with {p = 0} is a curve, and the motion
   from a point of it is the periodic orbit (not asymptotic). The distance
   between the two computations is what notes/dynamics.md reports. */
#ifndef FOILX_DYN_MANIFOLD_H
#define FOILX_DYN_MANIFOLD_H

#include "dyn_integrate.h"
#include "dyn_periodic.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    double y;           /* the line */
    int nchanges;       /* left/right label changes seen on the scan of the line */
    double x_boundary;  /* midpoint of the final bisection bracket */
    double bracket;     /* its width */
    int left_side;      /* the label (DYN_FALLS_LEFT/RIGHT) on the low-x side */
    int kind;           /* 1 half-period brake orbit, 2 mirror-symmetric (quarter period), 0 none found */
    double x_orbit;     /* the brake point of the periodic orbit on the line */
    double t;           /* half (kind 1) or quarter (kind 2) period */
    double T;           /* period: 2 t or 4 t */
    double E;           /* energy U(x_orbit, y) */
    double residual;    /* Newton's final residual */
    double dist;        /* |x_orbit - x_boundary| */
    double other[2];    /* the orbit's position at t (the other brake point, or the axis crossing) */
}
dyn_manifold_point_struct;

/* Scans n rest starts on [xlo, xhi] x {y}, takes the first left/right
   label change, bisects it to width bracket_tol, then solves for the brake
   orbit from the boundary point (kind 1 when |p| returns below 1e-3 at the
   first minimum of |p|, else kind 2). Returns 0, or -1 when the line has no
   left/right change (pt->nchanges = 0) or the integrator cannot be set up;
   pt->kind = 0 when Newton did not converge. */
int dyn_manifold_fig5_line(dyn_manifold_point_struct *pt, const model_d_t M, double y, double xlo, double xhi,
                           int n, double bracket_tol, const dyn_opts_t io, const dyn_periodic_opts_t po);

#ifdef __cplusplus
}
#endif

#endif
