/* The Fig. 5 boundary against the brake points of periodic orbits (see dyn_manifold.h). */
#include <math.h>
#include <string.h>
#include "dyn_manifold.h"

static int rest_label(dyn_integrator_t I, const model_d_t M, double x, double y)
{
    if (!model_d_in_domain(M, x, y))
        return DYN_FAILED + 1;
    double s[4] = { x, y, 0, 0 };
    dyn_result_t r;
    dyn_integrator_run(r, I, s, NULL, NULL);
    return r->outcome;
}

int dyn_manifold_fig5_line(dyn_manifold_point_struct *pt, const model_d_t M, double y, double xlo, double xhi,
                           int n, double bracket_tol, const dyn_opts_t io, const dyn_periodic_opts_t po)
{
    dyn_integrator_t I;
    memset(pt, 0, sizeof *pt);
    pt->y = y;
    if (n < 2 || !(xhi > xlo) || dyn_integrator_init(I, M, io) != 0)
        return -1;
    int lp = -1, found = 0;
    double xa = 0, xb = 0;
    for (int i = 0; i <= n; i++)
    {
        double x = xlo + (xhi - xlo) * i / n;
        int l = rest_label(I, M, x, y);
        if (l != DYN_FALLS_LEFT && l != DYN_FALLS_RIGHT)
        {
            lp = -1;
            continue;
        }
        if (lp >= 0 && l != lp)
        {
            pt->nchanges++;
            if (!found)
            {
                found = 1;
                xa = xlo + (xhi - xlo) * (i - 1) / n;
                xb = x;
                pt->left_side = lp;
            }
        }
        lp = l;
    }
    if (!found)
    {
        dyn_integrator_clear(I);
        return -1;
    }
    while (xb - xa > bracket_tol)
    {
        double c = 0.5 * (xa + xb);
        int l = rest_label(I, M, c, y);
        if (l == pt->left_side)
            xa = c;
        else if (l == DYN_FALLS_LEFT || l == DYN_FALLS_RIGHT)
            xb = c;
        else
            break;   /* undecided at the time limit: the bracket stops here */
    }
    dyn_integrator_clear(I);
    pt->x_boundary = 0.5 * (xa + xb);
    pt->bracket = xb - xa;
    double t, pm;
    if (dyn_periodic_d_next_rest(&t, &pm, M, pt->x_boundary, y, 1.0, io->tmax, po) != 0)
        return 0;
    double x = pt->x_boundary, res;
    if (pm < 1e-3)
    {
        if (dyn_periodic_d_brake_on_line(&x, &t, &res, M, y, po) == 0)
        {
            pt->kind = 1;
            pt->T = 2 * t;
        }
    }
    else if (dyn_periodic_d_brake_mirror_on_line(&x, &t, &res, M, y, po) == 0)
    {
        pt->kind = 2;
        pt->T = 4 * t;
    }
    if (pt->kind)
    {
        double s0[4] = { x, y, 0, 0 }, s1[4];
        pt->x_orbit = x;
        pt->t = t;
        pt->residual = res;
        pt->E = model_d_U(M, x, y);
        pt->dist = fabs(x - pt->x_boundary);
        if (dyn_periodic_d_flow(s1, NULL, NULL, M, s0, t, po) == 0)
        {
            pt->other[0] = s1[0];
            pt->other[1] = s1[1];
        }
    }
    return 0;
}
