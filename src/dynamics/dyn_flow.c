#include <math.h>
#include "dyn_flow.h"

void dyn_flow_init(dyn_flow_t F, const model_d_t M, double xc, double yc)
{
    F->a = M->a;
    F->q1 = M->q1;
    F->q2 = M->q2;
    F->R = M->R;
    F->zc = xc + I * yc;
}

static double complex f(const dyn_flow_t F, double complex z)
{
    return F->q1 / (2 * M_PI) * clog(z + F->a) + F->q2 / (2 * M_PI) * clog(z - F->a);
}

static double complex df(const dyn_flow_t F, double complex z)
{
    return F->q1 / (2 * M_PI) / (z + F->a) + F->q2 / (2 * M_PI) / (z - F->a);
}

double complex dyn_flow_w(const dyn_flow_t F, double complex z)
{
    double complex zeta = F->zc + F->R * F->R / conj(z - F->zc);
    return f(F, z) + conj(f(F, zeta));
}

double complex dyn_flow_dw(const dyn_flow_t F, double complex z)
{
    /* d/dz conj(f(zeta(z))) = conj(f'(zeta)) * (-R^2/(z - zc)^2): the image
       term is holomorphic in z since conj(zeta) = conj(zc) + R^2/(z - zc). */
    double complex d = z - F->zc, zeta = F->zc + F->R * F->R / conj(d);
    return df(F, z) - conj(df(F, zeta)) * F->R * F->R / (d * d);
}

static int unit_velocity(double complex *v, const dyn_flow_t F, double complex z, int dir)
{
    double complex u = conj(dyn_flow_dw(F, z));
    double s = cabs(u);
    if (!(s > 1e-12) || !isfinite(s))
        return -1;
    *v = dir * u / s;
    return 0;
}

int dyn_flow_trace(double *xs, double *ys, int nmax, const dyn_flow_t F, double complex z0,
                   int dir, double h, double xlo, double xhi, double ylo, double yhi, double stop_r)
{
    int n = 0;
    double complex z = z0;
    while (n < nmax)
    {
        xs[n] = creal(z);
        ys[n] = cimag(z);
        n++;
        if (creal(z) < xlo || creal(z) > xhi || cimag(z) < ylo || cimag(z) > yhi)
            break;
        if (cabs(z - F->zc) < F->R * (1 - 1e-9))
            break;
        if (n > 2 && (cabs(z + F->a) < stop_r || cabs(z - F->a) < stop_r))
            break;
        double complex k1, k2, k3, k4;
        if (unit_velocity(&k1, F, z, dir) || unit_velocity(&k2, F, z + 0.5 * h * k1, dir)
            || unit_velocity(&k3, F, z + 0.5 * h * k2, dir) || unit_velocity(&k4, F, z + h * k3, dir))
            break;
        double complex zn = z + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        /* Near a stagnation point the direction flips: stop. */
        if (creal(k1 * conj(k4)) < -0.5)
            break;
        z = zn;
    }
    return n;
}
