#include <math.h>
#include "jet.h"

jet_d jet_d_const(double c) { jet_d r = { c, 0, 0, 0, 0, 0 }; return r; }
jet_d jet_d_var_x(double x) { jet_d r = { x, 1, 0, 0, 0, 0 }; return r; }
jet_d jet_d_var_y(double y) { jet_d r = { y, 0, 1, 0, 0, 0 }; return r; }

jet_d jet_d_add(jet_d a, jet_d b)
{
    jet_d r = { a.v + b.v, a.x + b.x, a.y + b.y, a.xx + b.xx, a.xy + b.xy, a.yy + b.yy };
    return r;
}

jet_d jet_d_sub(jet_d a, jet_d b)
{
    jet_d r = { a.v - b.v, a.x - b.x, a.y - b.y, a.xx - b.xx, a.xy - b.xy, a.yy - b.yy };
    return r;
}

jet_d jet_d_scale(jet_d a, double c)
{
    jet_d r = { c * a.v, c * a.x, c * a.y, c * a.xx, c * a.xy, c * a.yy };
    return r;
}

jet_d jet_d_mul(jet_d a, jet_d b)
{
    jet_d r;
    r.v = a.v * b.v;
    r.x = a.x * b.v + a.v * b.x;
    r.y = a.y * b.v + a.v * b.y;
    r.xx = a.xx * b.v + 2 * a.x * b.x + a.v * b.xx;
    r.xy = a.xy * b.v + a.x * b.y + a.y * b.x + a.v * b.xy;
    r.yy = a.yy * b.v + 2 * a.y * b.y + a.v * b.yy;
    return r;
}

/* f(a) for a scalar f with value f0 and derivatives f1, f2 at a.v. */
static jet_d compose(jet_d a, double f0, double f1, double f2)
{
    jet_d r;
    r.v = f0;
    r.x = f1 * a.x;
    r.y = f1 * a.y;
    r.xx = f2 * a.x * a.x + f1 * a.xx;
    r.xy = f2 * a.x * a.y + f1 * a.xy;
    r.yy = f2 * a.y * a.y + f1 * a.yy;
    return r;
}

jet_d jet_d_div(jet_d a, jet_d b)
{
    double u = 1.0 / b.v;
    return jet_d_mul(a, compose(b, u, -u * u, 2 * u * u * u));
}

jet_d jet_d_log(jet_d a)
{
    double u = 1.0 / a.v;
    return compose(a, log(a.v), u, -u * u);
}
