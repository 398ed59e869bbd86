/* The separating curve of Fig. 5 as the brake points of periodic orbits
   (FLOATING POINT, heuristic): on a horizontal line y = y0 of the plane of
   initial positions at rest, the left/right basin boundary found by
   bisection on the outcome of rest starts (dyn_integrate.h), and,
   independently, the point of the line where a periodic brake orbit has a
   turning point (p = 0), found by Newton (dyn_periodic.h):
   - kind 1: a brake orbit of half period t (p = 0 again at t): for (2.1)
     the Lyapunov orbits of the saddle x centre equilibria off the axis
     (energies between the saddle and the saddle x saddle equilibrium);
   - kind 2: a brake orbit symmetric under y -> -y, of quarter period t
     (crossing y = 0 with p_x = 0 at t): for (2.1) above the saddle x
     saddle energy; for a = 1.5 the Lyapunov orbits of the saddle x centre
     equilibrium on the axis (symmetric, tried when the half-period
     Newton does not converge).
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
   orbit from the boundary point (kind 1 when |p| returns below 1e-2 at the
   first minimum of |p| and that Newton converges, else kind 2). Returns 0, or -1 when the line has no
   left/right change (pt->nchanges = 0) or the integrator cannot be set up;
   pt->kind = 0 when Newton did not converge. */
int dyn_manifold_fig5_line(dyn_manifold_point_struct *pt, const model_d_t M, double y, double xlo, double xhi,
                           int n, double bracket_tol, const dyn_opts_t io, const dyn_periodic_opts_t po);

/* Stable and unstable manifolds grown from the linear approximation, and
   their brake points (intersection with {p = 0}). A loop of initial points
   u -> s0(u), u in [0, 1), a displacement d off the invariant set along the
   stable (dir = -1) or unstable (dir = +1) directions, is integrated
   backwards (stable) or forwards (unstable) for |t| <= tmax or until a
   contact. Along each run the local minima of |p| are events; at the k-th
   event the signed tangential momentum p_t = p.(-U_y, U_x)/|grad U| equals
   +-|p| (there p is orthogonal to grad U), so its zeros in u are the brake
   points of the manifold; sign changes between neighbouring samples (with
   the event at nearby times) are refined by bisection in u.
   The linear approximation: for the equilibrium s0(u) = e + d (cos 2 pi u w1
   + sin 2 pi u w2) with w_i = (v_i, dir mu lambda_i v_i) (v_i, -mu lambda_i^2
   the eigenpairs of Hess U): H(s0) - H(e) = O(d^3) (the quadratic part
   vanishes on the eigenplane); for a periodic orbit s0(u) = phi_uT(s) +
   d Phi(uT) w / |w| with w the eigenvector of the monodromy of the
   multiplier of modulus < 1 (stable) or > 1 (unstable): distance O(d^2)
   from the manifold. The caller checks the error by halving d. */
typedef struct
{
    double x, y;        /* the brake point (p = 0) */
    double u;           /* loop parameter */
    double t;           /* time of the event (negative for stable manifolds) */
    double pres;        /* |p| there */
    double E;           /* U(x, y) */
    int event;          /* index of the |p| minimum along the run (0 the first) */
}
dyn_manifold_brake_struct;

typedef struct
{
    int dir;            /* -1 stable, +1 unstable */
    double d;           /* displacement (default 1e-6) */
    int nu;             /* samples of the loop (default 400) */
    double tmax;        /* integration time bound (default 200) */
    int max_events;     /* events per run considered (default 8) */
    int branch;         /* periodic orbits: the branch +w (1, default) or -w (-1) */
    double t_skip;      /* pmin: the events with |t| > t_skip only (default 0) */
    dyn_periodic_opts_struct shoot;
}
dyn_manifold_opts_struct;

typedef dyn_manifold_opts_struct dyn_manifold_opts_t[1];

void dyn_manifold_opts_init(dyn_manifold_opts_t o);

/* Brake points of W^s / W^u of the equilibrium (ex, ey) of flow type
   saddle x saddle (both eigenvalues of Hess U negative); at most max
   written, the count returned; *pmin (may be NULL) the smallest |p| at the
   events with |t| > o->t_skip over the whole loop, the distance of the
   manifold from {p = 0} away from its start (-1: not saddle x saddle, or bad options). */
int dyn_manifold_equilibrium_brake(dyn_manifold_brake_struct *out, int max, double *pmin, const model_d_t M,
                                   double ex, double ey, const dyn_manifold_opts_t o);

/* The same for a periodic orbit (dyn_periodic.h; its monodromy and
   multipliers filled by dyn_periodic_d_measure). Returns the count, -1 if
   the orbit is not hyperbolic or the options are bad. */
int dyn_manifold_orbit_brake(dyn_manifold_brake_struct *out, int max, double *pmin, const model_d_t M,
                             const dyn_periodic_orbit_struct *orb, const dyn_manifold_opts_t o);

#ifdef __cplusplus
}
#endif

#endif
