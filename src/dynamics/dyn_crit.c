#include <math.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>
#include "dyn_crit.h"
#include "poly_equilibria.h"

static int cmp_pt(const void *a, const void *b)
{
    const dyn_crit_point *p = a, *q = b;
    if (p->x != q->x)
        return (p->x > q->x) - (p->x < q->x);
    return (p->y > q->y) - (p->y < q->y);
}

int dyn_crit_d_find(dyn_crit_point *pts, int max, const model_d_t M, double xlo, double xhi,
                    double ylo, double yhi, int n)
{
    int m = 0;
    double scale = M->a + M->R;
    /* Seeds: the n x n grid, then 4n on each of the lines y = 0 and x = 0
       (the invariant line, and the symmetry line when q1 = q2, where
       equilibria cluster). */
    long total = (long) n * n + 8L * n;
    for (long sidx = 0; sidx < total; sidx++)
        {
            double x, y;
            if (sidx < (long) n * n)
            {
                int i = (int) (sidx / n), j = (int) (sidx % n);
                x = xlo + (xhi - xlo) * (i + 0.5) / n;
                y = ylo + (yhi - ylo) * (j + 0.5) / n;
            }
            else
            {
                long t = sidx - (long) n * n;
                int line = (int) (t / (4L * n));
                double u = ((t % (4L * n)) + 0.5) / (4.0 * n);
                x = line == 0 ? xlo + (xhi - xlo) * u : 0;
                y = line == 0 ? 0 : ylo + (yhi - ylo) * u;
            }
            if (!model_d_in_domain(M, x, y))
                continue;
            int ok = 0;
            for (int it = 0; it < 60; it++)
            {
                double g[2], h[3];
                model_d_eval(NULL, g, h, M, x, y);
                double det = h[0] * h[2] - h[1] * h[1];
                if (!isfinite(det) || det == 0)
                    break;
                double dx = (h[2] * g[0] - h[1] * g[1]) / det, dy = (h[0] * g[1] - h[1] * g[0]) / det;
                /* damp long jumps */
                double len = hypot(dx, dy), cap = 0.25 * scale;
                if (len > cap)
                {
                    dx *= cap / len;
                    dy *= cap / len;
                }
                x -= dx;
                y -= dy;
                if (!model_d_in_domain(M, x, y) || hypot(x, y) > 20 * scale)
                    break;
                if (hypot(dx, dy) < 1e-14 * (1 + hypot(x, y)))
                {
                    ok = 1;
                    break;
                }
            }
            if (!ok)
                continue;
            double g[2];
            model_d_eval(NULL, g, NULL, M, x, y);
            if (!(hypot(g[0], g[1]) < 1e-9))
                continue;
            /* Snap to the symmetry lines (exact zeros of one component there). */
            if (fabs(y) < 1e-12)
                y = 0;
            if (fabs(x) < 1e-12)
                x = 0;
            int dup = 0;
            for (int k = 0; k < m && !dup; k++)
                dup = hypot(pts[k].x - x, pts[k].y - y) < 1e-8 * scale;
            if (dup || m >= max)
                continue;
            dyn_crit_point *p = pts + m++;
            p->certified = 0;
            p->xrad = p->yrad = 0;
            p->x = x;
            p->y = y;
            model_d_eval(&p->U, NULL, p->hess, M, x, y);
            double tr = p->hess[0] + p->hess[2], det = p->hess[0] * p->hess[2] - p->hess[1] * p->hess[1];
            p->index = det < 0 ? 1 : det > 0 ? (tr > 0 ? 0 : 2) : -1;
        }
    qsort(pts, m, sizeof *pts, cmp_pt);
    return m;
}

int dyn_crit_d_line(double *xs, int max, const model_d_t M, double lo, double hi, int n)
{
    int m = 0;
    double xp = NAN, gp = NAN;
    for (int k = 0; k <= n; k++)
    {
        double x = lo + (hi - lo) * k / n, g[2];
        if (!model_d_in_domain(M, x, 0))
        {
            xp = gp = NAN;
            continue;
        }
        model_d_eval(NULL, g, NULL, M, x, 0);
        if (isfinite(gp) && isfinite(g[0]) && (gp < 0) != (g[0] < 0) && m < max)
        {
            double a = xp, b = x, ga = gp;
            for (int it = 0; it < 200 && b - a > 4e-16 * fabs(a + b); it++)
            {
                double c = 0.5 * (a + b), gc[2];
                model_d_eval(NULL, gc, NULL, M, c, 0);
                if ((gc[0] < 0) == (ga < 0))
                {
                    a = c;
                    ga = gc[0];
                }
                else
                    b = c;
            }
            xs[m++] = 0.5 * (a + b);
        }
        xp = x;
        gp = g[0];
    }
    return m;
}

const char *dyn_crit_label(int certified)
{
    return certified ? "certified (complete list, poly_equilibria)" : "floating point, not certified";
}

int dyn_crit_find(dyn_crit_point *pts, int max, int *certified, char *reason, size_t len,
                  const foilx_params_t p)
{
    poly_equilibria_t res;
    poly_equilibria_opts_t opts;
    int m = 0;
    poly_equilibria_opts_init(opts);
    poly_equilibria_init(res);
    *certified = 0;
    if (reason != NULL && len > 0)
        reason[0] = '\0';
    if (poly_equilibria_solve(res, p, opts) == POLY_CERTIFIED)
    {
        *certified = 1;
        for (slong k = 0; k < res->n && m < max; k++)
        {
            poly_equilibrium_struct *e = res->eq + k;
            dyn_crit_point *q = pts + m++;
            q->x = arf_get_d(arb_midref(e->x), ARF_RND_NEAR);
            q->y = arf_get_d(arb_midref(e->y), ARF_RND_NEAR);
            q->xrad = mag_get_d(arb_radref(e->x));
            q->yrad = mag_get_d(arb_radref(e->y));
            q->U = arf_get_d(arb_midref(e->U), ARF_RND_NEAR);
            for (int i = 0; i < 3; i++)
                q->hess[i] = arf_get_d(arb_midref(e->hess[i]), ARF_RND_NEAR);
            q->index = e->potential_type == POTENTIAL_MINIMUM ? 0 : e->potential_type == POTENTIAL_SADDLE ? 1
                     : e->potential_type == POTENTIAL_MAXIMUM ? 2 : -1;
            q->certified = 1;
        }
        if (res->n > max && reason != NULL)
            snprintf(reason, len, "only the first %d of %ld equilibria kept", max, (long) res->n);
    }
    else
    {
        if (reason != NULL)
            snprintf(reason, len, "certified list undecided (%s): floating-point search instead", res->reason);
        model_d_t M;
        model_d_init(M, p);
        double span = M->a + M->R;
        m = dyn_crit_d_find(pts, max, M, -4 * span, 4 * span, -4 * span, 4 * span, 60);
    }
    poly_equilibria_clear(res);
    return m;
}
