/* The Fig. 5 boundary against the brake points of periodic orbits (see dyn_manifold.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_linalg.h>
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
    /* p returns to ~0 at t: a brake orbit of half period t (try that, then
       the mirror-symmetric one of quarter period t/2: the Lyapunov orbits
       of an equilibrium on the axis are both, and the quarter-period
       problem is the better conditioned); otherwise the first minimum of
       |p| is the perpendicular crossing of the axis at a quarter period. */
    double x = pt->x_boundary, res, tt = t;
    if (pm < 1e-2 && dyn_periodic_d_brake_on_line(&x, &tt, &res, M, y, po) == 0)
    {
        pt->kind = 1;
        pt->T = 2 * tt;
    }
    else
    {
        x = pt->x_boundary;
        tt = pm < 1e-2 ? 0.5 * t : t;
        if (dyn_periodic_d_brake_mirror_on_line(&x, &tt, &res, M, y, po) == 0)
        {
            pt->kind = 2;
            pt->T = 4 * tt;
        }
    }
    t = tt;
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

void dyn_manifold_opts_init(dyn_manifold_opts_t o)
{
    o->dir = -1;
    o->d = 1e-6;
    o->nu = 400;
    o->tmax = 200;
    o->max_events = 8;
    o->branch = 1;
    o->t_skip = 0;
    dyn_periodic_opts_init(&o->shoot);
}

static int opts_ok(const dyn_manifold_opts_t o)
{
    return (o->dir == 1 || o->dir == -1) && o->d > 0 && o->d < 0.1 && o->nu >= 8 && o->nu <= 1000000 && o->tmax > 0
           && o->tmax <= 1e5 && o->max_events >= 1 && o->max_events <= 64 && (o->branch == 1 || o->branch == -1);
}

typedef struct { double t, pt, x, y, p; } event_struct;

static double pgrad(const model_d_struct *M, const double *y)
{
    double g[2];
    dyn_d_grad(NULL, g, M, y[0], y[1]);
    return y[2] * g[0] + y[3] * g[1];
}

/* The local minima of |p| along the run from s0 over time T (signed). */
static int run_events(event_struct *ev, int max, const model_d_struct *M, const double *s0, double T,
                      const dyn_periodic_opts_struct *so)
{
    double *rows = NULL;
    long n = 0;
    dyn_periodic_d_track(&rows, &n, M, s0, T, so);
    double sg = T < 0 ? -1 : 1;
    int m = 0;
    for (long k = 0; k + 1 < n && m < max; k++)
    {
        const double *r0 = rows + 5 * k, *r1 = rows + 5 * (k + 1);
        double ga = sg * pgrad(M, r0 + 1), gb = sg * pgrad(M, r1 + 1);
        if (!(ga > 0 && gb <= 0))
            continue;
        /* Illinois on the step from r0 */
        double a = 0, b = r1[0] - r0[0], y[4];
        int side = 0;
        memcpy(y, r1 + 1, sizeof y);
        for (int it = 0; it < 100 && gb != 0; it++)
        {
            double c = b - gb * (b - a) / (gb - ga);
            if (!(fabs(c) > fmin(fabs(a), fabs(b)) && fabs(c) < fmax(fabs(a), fabs(b))))
                c = 0.5 * (a + b);
            if (dyn_periodic_d_step(y, M, r0 + 1, c) != 0)
                break;
            double gc = sg * pgrad(M, y);
            if (gc > 0) { a = c; ga = gc; if (side == -1) gb *= 0.5; side = -1; }
            else { b = c; gb = gc; if (side == 1) ga *= 0.5; side = 1; }
            if (gc == 0 || fabs(b - a) <= 1e-15 * (fabs(r1[0] - r0[0]) + 1))
                break;
        }
        double tau = 0.5 * (a + b);
        if (dyn_periodic_d_step(y, M, r0 + 1, tau) != 0)
            continue;
        double g[2];
        dyn_d_grad(NULL, g, M, y[0], y[1]);
        double ng = hypot(g[0], g[1]);
        ev[m].t = r0[0] + tau;
        ev[m].x = y[0];
        ev[m].y = y[1];
        ev[m].p = hypot(y[2], y[3]);
        ev[m].pt = ng > 0 ? (-y[2] * g[1] + y[3] * g[0]) / ng : 0;
        m++;
    }
    free(rows);
    return m;
}

/* The loop of initial points. */
typedef struct
{
    int orbit;                 /* 0 equilibrium, 1 periodic orbit */
    double e[2], w1[4], w2[4]; /* equilibrium: point and the two eigenvectors */
    const dyn_periodic_orbit_struct *orb;
    double w[4];               /* orbit: monodromy eigenvector at s */
    double d;
    int branch;
    double shift;              /* change of an event's time per sample: -T/nu for orbits */
}
loop_struct;

static int loop_point(double *s0, const loop_struct *L, const model_d_struct *M, double u,
                      const dyn_periodic_opts_struct *so)
{
    if (!L->orbit)
    {
        double c = cos(2 * M_PI * u), s = sin(2 * M_PI * u);
        for (int i = 0; i < 4; i++)
            s0[i] = (i < 2 ? L->e[i] : 0) + L->d * (c * L->w1[i] + s * L->w2[i]);
        return 0;
    }
    double y[4], Phi[16], v[4];
    double th = u * L->orb->T;
    if (th > 0)
    {
        if (dyn_periodic_d_flow(y, Phi, NULL, M, L->orb->s, th, so) != 0)
            return -1;
    }
    else
    {
        memcpy(y, L->orb->s, sizeof y);
        for (int i = 0; i < 16; i++)
            Phi[i] = (i % 5 == 0);
    }
    double nv = 0;
    for (int i = 0; i < 4; i++)
    {
        v[i] = 0;
        for (int j = 0; j < 4; j++)
            v[i] += Phi[i * 4 + j] * L->w[j];
        nv += v[i] * v[i];
    }
    nv = sqrt(nv);
    for (int i = 0; i < 4; i++)
        s0[i] = y[i] + L->branch * L->d * v[i] / nv;
    return 0;
}

static int loop_brake(dyn_manifold_brake_struct *out, int max, double *pmin, const model_d_struct *M,
                      const loop_struct *L, const dyn_manifold_opts_t o)
{
    const dyn_periodic_opts_struct *so = &o->shoot;
    int nu = o->nu, ne = o->max_events, nout = 0;
    double T = o->dir < 0 ? -o->tmax : o->tmax;
    event_struct *ev = malloc((size_t) nu * ne * sizeof *ev);
    int *nev = malloc((size_t) nu * sizeof *nev);
    if (ev == NULL || nev == NULL)
    {
        free(ev);
        free(nev);
        return -1;
    }
    for (int j = 0; j < nu; j++)
    {
        double s0[4];
        nev[j] = loop_point(s0, L, M, (double) j / nu, so) == 0 ? run_events(ev + (size_t) j * ne, ne, M, s0, T, so) : 0;
    }
    /* The smallest |p| over the events after t_skip (away from the start). */
    if (pmin != NULL)
    {
        *pmin = HUGE_VAL;
        for (int j = 0; j < nu; j++)
            for (int k = 0; k < nev[j]; k++)
                if (fabs(ev[(size_t) j * ne + k].t) > o->t_skip)
                    *pmin = fmin(*pmin, ev[(size_t) j * ne + k].p);
    }
    for (int j = 0; j < nu && nout < max; j++)
    {
        int j1 = (j + 1) % nu;
        for (int k = 0; k < nev[j] && nout < max; k++)
        {
            /* the same event at the next sample: matched by time, which moves
               by -shift per sample (the start moves along the orbit) */
            event_struct a = ev[(size_t) j * ne + k], b;
            int kb = -1;
            double best = HUGE_VAL;
            for (int q = 0; q < nev[j1]; q++)
            {
                double dt = fabs(ev[(size_t) j1 * ne + q].t - (a.t - L->shift * (j1 == 0 ? 1 - nu : 1)));
                if (dt < best)
                {
                    best = dt;
                    kb = q;
                }
            }
            if (kb < 0 || best > 0.5 * fabs(L->shift) + 0.05 * (fabs(a.t) + 1))
                continue;
            b = ev[(size_t) j1 * ne + kb];
            if (!(a.pt * b.pt < 0))
                continue;
            double ua = (double) j / nu, ub = (double) (j + 1) / nu, ua0 = ua;
            event_struct m = a;
            int ok = 1;
            for (int it = 0; it < 60; it++)
            {
                double um = 0.5 * (ua + ub), s0[4];
                event_struct tmp[64];
                if (loop_point(s0, L, M, um - floor(um), so) != 0)
                {
                    ok = 0;
                    break;
                }
                int n = run_events(tmp, ne < 64 ? ne : 64, M, s0, T, so), q = -1;
                double expect = a.t - L->shift * nu * (um - ua0), best = HUGE_VAL;
                for (int i = 0; i < n; i++)
                    if (fabs(tmp[i].t - expect) < best)
                    {
                        best = fabs(tmp[i].t - expect);
                        q = i;
                    }
                if (q < 0 || best > 0.5 * fabs(L->shift) + 0.05 * (fabs(a.t) + 1))
                {
                    ok = 0;
                    break;
                }
                m = tmp[q];
                if ((m.pt > 0) == (a.pt > 0))
                    ua = um;
                else
                    ub = um;
                if (m.p < 1e-11 || ub - ua < 1e-15)
                    break;
            }
            if (!ok || !(m.p < 1e-7))
                continue;
            dyn_manifold_brake_struct *r = out + nout++;
            r->x = m.x;
            r->y = m.y;
            r->u = 0.5 * (ua + ub);
            r->u -= floor(r->u);
            r->t = m.t;
            r->pres = m.p;
            r->E = model_d_U(M, m.x, m.y);
            r->event = k;
        }
    }
    free(ev);
    free(nev);
    return nout;
}

int dyn_manifold_equilibrium_brake(dyn_manifold_brake_struct *out, int max, double *pmin, const model_d_t M,
                                   double ex, double ey, const dyn_manifold_opts_t o)
{
    if (!opts_ok(o))
        return -1;
    double h[3];
    model_d_eval(NULL, NULL, h, M, ex, ey);
    double tr = h[0] + h[2], dd = sqrt(0.25 * (h[0] - h[2]) * (h[0] - h[2]) + h[1] * h[1]);
    double ev[2] = { 0.5 * tr - dd, 0.5 * tr + dd };
    if (!(ev[1] < 0))
        return -1;
    loop_struct L;
    memset(&L, 0, sizeof L);
    L.e[0] = ex;
    L.e[1] = ey;
    L.d = o->d;
    for (int i = 0; i < 2; i++)
    {
        double vx, vy;
        if (fabs(h[1]) > 1e-300)
        {
            vx = h[1];
            vy = ev[i] - h[0];
            if (hypot(ev[i] - h[2], h[1]) > hypot(vx, vy))
            {
                vx = ev[i] - h[2];
                vy = h[1];
            }
        }
        else
        {
            int xfirst = (i == 0) == (h[0] <= h[2]);
            vx = xfirst ? 1 : 0;
            vy = xfirst ? 0 : 1;
        }
        double n = hypot(vx, vy), lam = sqrt(-ev[i] / M->mu);
        double *w = i == 0 ? L.w1 : L.w2;
        w[0] = vx / n;
        w[1] = vy / n;
        w[2] = o->dir * M->mu * lam * w[0];
        w[3] = o->dir * M->mu * lam * w[1];
        double nw = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
        for (int j = 0; j < 4; j++)
            w[j] /= nw;
    }
    return loop_brake(out, max, pmin, M, &L, o);
}

int dyn_manifold_orbit_brake(dyn_manifold_brake_struct *out, int max, double *pmin, const model_d_t M,
                             const dyn_periodic_orbit_struct *orb, const dyn_manifold_opts_t o)
{
    if (!opts_ok(o) || orb->stable || !(orb->T > 0))
        return -1;
    /* the multiplier: modulus < 1 (stable) or > 1 (unstable), real */
    int idx = hypot(orb->mult_re[2], orb->mult_im[2]) > hypot(orb->mult_re[3], orb->mult_im[3]) ? 2 : 3;
    if (o->dir < 0)
        idx = 5 - idx;
    double mu = orb->mult_re[idx];
    double A[16];
    for (int i = 0; i < 16; i++)
        A[i] = orb->Phi[i] - (i % 5 == 0 ? mu : 0);
    gsl_matrix_view Am = gsl_matrix_view_array(A, 4, 4);
    gsl_matrix *V = gsl_matrix_alloc(4, 4);
    gsl_vector *S = gsl_vector_alloc(4), *w = gsl_vector_alloc(4);
    loop_struct L;
    memset(&L, 0, sizeof L);
    int r = -1;
    if (V && S && w && gsl_linalg_SV_decomp(&Am.matrix, V, S, w) == GSL_SUCCESS)
    {
        for (int i = 0; i < 4; i++)
            L.w[i] = gsl_matrix_get(V, i, 3);
        r = 0;
    }
    if (V) gsl_matrix_free(V);
    if (S) gsl_vector_free(S);
    if (w) gsl_vector_free(w);
    if (r != 0)
        return -1;
    L.orbit = 1;
    L.orb = orb;
    L.d = o->d;
    L.branch = o->branch;
    L.shift = -orb->T / o->nu;
    return loop_brake(out, max, pmin, M, &L, o);
}
