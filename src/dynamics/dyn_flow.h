/* The flow of the fluid around the foil at rest (u = 0), from the complex
   potential of section 1. It is built in code by the Milne-Thomson circle
   theorem from the free sources f(z) = sum_k q_k/(2 pi) log(z - z_k),
   z_1 = -a (q1), z_2 = a (q2):
       w(z) = f(z) + conj(f(z_c + R^2 / conj(z - z_c))),
   which is the potential printed in section 1 with u = 0 (the image terms
   conj(log(z_c + R^2/conj(z - z_c) -+ a)) = log(R^2/(z - z_c) + conj(z_c) -+ a));
   the tests check the boundary |z - z_c| = R is a streamline (zero normal
   velocity) and compare w' with the printed form. The velocity is
   u_x + i u_y = conj(w'(z)). Streamlines are traced in floating point
   (classical RK4 in arc length, HEURISTIC) from seeds on small circles
   around the sources, equally spaced in angle (equal flux near a point
   source), their number proportional to |q_k|. */
#ifndef FOILX_DYN_FLOW_H
#define FOILX_DYN_FLOW_H

#include <complex.h>
#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    double a, q1, q2, R;
    double complex zc;
}
dyn_flow_struct;

typedef dyn_flow_struct dyn_flow_t[1];

void dyn_flow_init(dyn_flow_t F, const model_d_t M, double xc, double yc);

/* w(z) (principal logarithms: Im w jumps by q_k across branch cuts) and w'(z). */
double complex dyn_flow_w(const dyn_flow_t F, double complex z);
double complex dyn_flow_dw(const dyn_flow_t F, double complex z);

/* One streamline from z0, direction +1 (with the flow) or -1, arc-length
   step h, at most nmax points into xs, ys; stops outside the box, inside the
   foil, within stop_r of a source, or at a stagnation point. Returns the
   number of points. */
int dyn_flow_trace(double *xs, double *ys, int nmax, const dyn_flow_t F, double complex z0,
                   int dir, double h, double xlo, double xhi, double ylo, double yhi, double stop_r);

#ifdef __cplusplus
}
#endif

#endif
