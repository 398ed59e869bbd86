/* Periodic orbits by shooting and pseudo-arclength continuation (floating
   point, see dyn_periodic.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_odeiv2.h>
#include "dyn_integrate.h"
#include "dyn_periodic.h"

void dyn_periodic_opts_init(dyn_periodic_opts_t o)
{
    o->epsabs = 1e-13;
    o->epsrel = 1e-13;
    o->tol = 1e-10;
    o->newton_max = 12;
    o->max_steps = 1000000;
}

const char *dyn_periodic_end_name(dyn_periodic_end e)
{
    static const char *n[] = { "members", "contact", "equilibrium", "infinity", "bifurcation", "period", "newton" };
    return (unsigned) e < sizeof n / sizeof n[0] ? n[e] : "unknown";
}

void dyn_periodic_d_field(double *f, const model_d_t M, const double *s)
{
    double g[2];
    dyn_d_grad(NULL, g, M, s[0], s[1]);
    f[0] = s[2] / M->mu;
    f[1] = s[3] / M->mu;
    f[2] = -g[0];
    f[3] = -g[1];
}

static double hamiltonian(const model_d_struct *M, const double *s)
{
    double U, g[2];
    dyn_d_grad(&U, g, M, s[0], s[1]);
    return (s[2] * s[2] + s[3] * s[3]) / (2 * M->mu) + U;
}

/* The 20-dimensional system: state, then the 4x4 fundamental matrix. */
static int rhs20(double t, const double *y, double *dy, void *params)
{
    const model_d_struct *M = params;
    double h[3];
    (void) t;
    if (!model_d_in_domain(M, y[0], y[1]))
        return GSL_FAILURE;
    double g[2];
    dyn_d_grad(NULL, g, M, y[0], y[1]);
    model_d_eval(NULL, NULL, h, M, y[0], y[1]);
    if (!isfinite(g[0]) || !isfinite(g[1]) || !isfinite(h[0]) || !isfinite(h[1]) || !isfinite(h[2]))
        return GSL_FAILURE;
    dy[0] = y[2] / M->mu;
    dy[1] = y[3] / M->mu;
    dy[2] = -g[0];
    dy[3] = -g[1];
    const double *P = y + 4;
    double *dP = dy + 4;
    /* A = [[0, I/mu], [-Hess, 0]]; dPhi = A Phi, row by row. */
    for (int j = 0; j < 4; j++)
    {
        dP[0 * 4 + j] = P[2 * 4 + j] / M->mu;
        dP[1 * 4 + j] = P[3 * 4 + j] / M->mu;
        dP[2 * 4 + j] = -h[0] * P[0 * 4 + j] - h[1] * P[1 * 4 + j];
        dP[3 * 4 + j] = -h[1] * P[0 * 4 + j] - h[2] * P[1 * 4 + j];
    }
    return GSL_SUCCESS;
}

static int rhs4(double t, const double *y, double *dy, void *params)
{
    const model_d_struct *M = params;
    (void) t;
    if (!model_d_in_domain(M, y[0], y[1]))
        return GSL_FAILURE;
    dyn_periodic_d_field(dy, M, y);
    return isfinite(dy[2]) && isfinite(dy[3]) ? GSL_SUCCESS : GSL_FAILURE;
}

/* Accepted steps, for the measurements along an orbit. */
typedef struct
{
    double *v;   /* rows of 5: t x y px py */
    long n, alloc;
}
track_struct;

static int track_push(track_struct *tr, double t, const double *y)
{
    if (tr->n == tr->alloc)
    {
        long na = tr->alloc ? 2 * tr->alloc : 512;
        double *nv = realloc(tr->v, (size_t) na * 5 * sizeof(double));
        if (nv == NULL)
            return -1;
        tr->v = nv;
        tr->alloc = na;
    }
    double *r = tr->v + 5 * tr->n++;
    r[0] = t;
    memcpy(r + 1, y, 4 * sizeof(double));
    return 0;
}

/* Integrates over [0, T] (dim 4 or 20), optionally recording the steps. */
static int flow_run(double *y, int dim, double *drift, const model_d_struct *M, double T,
                    const dyn_periodic_opts_struct *o, track_struct *tr)
{
    gsl_odeiv2_system sys = { dim == 20 ? rhs20 : rhs4, NULL, (size_t) dim, (void *) M };
    gsl_odeiv2_step *st = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, dim);
    gsl_odeiv2_control *c = gsl_odeiv2_control_y_new(o->epsabs, o->epsrel);
    gsl_odeiv2_evolve *e = gsl_odeiv2_evolve_alloc(dim);
    int ret = -1;
    if (st == NULL || c == NULL || e == NULL)
        goto out;
    double t = 0, h = T >= 0 ? 1e-3 : -1e-3, H0 = hamiltonian(M, y), dr = 0;
    if (tr != NULL && track_push(tr, 0, y) != 0)
        goto out;
    long n = 0;
    while (T >= 0 ? t < T : t > T)
    {
        if (++n > o->max_steps)
            goto out;
        if (gsl_odeiv2_evolve_apply(e, c, st, &sys, &t, T, &h, y) != GSL_SUCCESS)
            goto out;
        double d = fabs(hamiltonian(M, y) - H0);
        if (!(d <= dr))
            dr = isfinite(d) ? d : HUGE_VAL;
        if (tr != NULL && track_push(tr, t, y) != 0)
            goto out;
        /* A contact (d_k <= R (1 + 1e-4), dyn_integrate.h's gap): the run
           ends; near the circle the steps collapse. */
        if (dyn_d_contact_gap(M, 0, 1e-4, y[0], y[1]) <= 0 || dyn_d_contact_gap(M, 1, 1e-4, y[0], y[1]) <= 0)
            goto out;
    }
    if (drift != NULL)
        *drift = dr;
    ret = 0;
out:
    if (e) gsl_odeiv2_evolve_free(e);
    if (c) gsl_odeiv2_control_free(c);
    if (st) gsl_odeiv2_step_free(st);
    return ret;
}

int dyn_periodic_d_flow(double *s1, double *Phi, double *drift, const model_d_t M, const double *s0,
                        double T, const dyn_periodic_opts_t o)
{
    double y[20];
    memcpy(y, s0, 4 * sizeof(double));
    int dim = Phi != NULL ? 20 : 4;
    if (Phi != NULL)
        for (int i = 0; i < 16; i++)
            y[4 + i] = (i % 5 == 0);
    if (!model_d_in_domain(M, s0[0], s0[1]) || !isfinite(T))
        return -1;
    if (flow_run(y, dim, drift, M, T, o, NULL) != 0)
        return -1;
    memcpy(s1, y, 4 * sizeof(double));
    if (Phi != NULL)
        memcpy(Phi, y + 4, 16 * sizeof(double));
    return 0;
}

/* One rk8pd step of length tau from (y0) into y (4-dim); 0 on success. */
static int step4(double *y, const model_d_struct *M, const double *y0, double tau)
{
    gsl_odeiv2_system sys = { rhs4, NULL, 4, (void *) M };
    gsl_odeiv2_step *st = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 4);
    double err[4];
    memcpy(y, y0, 4 * sizeof(double));
    int r = gsl_odeiv2_step_apply(st, 0, tau, y, err, NULL, NULL, &sys);
    gsl_odeiv2_step_free(st);
    return r == GSL_SUCCESS ? 0 : -1;
}

/* d|p|^2/dt = -2 p.grad U: g = p.grad U > 0 while |p| decreases. */
static double pgrad(const model_d_struct *M, const double *y)
{
    double g[2];
    dyn_d_grad(NULL, g, M, y[0], y[1]);
    return y[2] * g[0] + y[3] * g[1];
}

/* The zero of g in (0, h] from y0 (g(0) = ga > 0 > g(h) = gb), Illinois. */
static void locate_min(double *tau, double *ymin, const model_d_struct *M, const double *y0, double h,
                       double ga, double gb)
{
    double a = 0, b = h, y[4];
    int side = 0;
    for (int it = 0; it < 100; it++)
    {
        double c = b - gb * (b - a) / (gb - ga);
        if (!(c > a && c < b))
            c = 0.5 * (a + b);
        if (step4(y, M, y0, c) != 0)
            break;
        double gc = pgrad(M, y);
        if (gc > 0)
        {
            a = c; ga = gc;
            if (side == -1) gb *= 0.5;
            side = -1;
        }
        else
        {
            b = c; gb = gc;
            if (side == 1) ga *= 0.5;
            side = 1;
        }
        if (gc == 0 || fabs(b - a) <= 1e-15 * (fabs(h) + 1))
            break;
    }
    *tau = 0.5 * (a + b);
    if (step4(ymin, M, y0, *tau) != 0)
        memcpy(ymin, y0, 4 * sizeof(double));
}

static void multipliers(dyn_periodic_orbit_struct *orb)
{
    double A[16];
    memcpy(A, orb->Phi, sizeof A);
    gsl_matrix_view m = gsl_matrix_view_array(A, 4, 4);
    gsl_vector_complex *ev = gsl_vector_complex_alloc(4);
    gsl_eigen_nonsymm_workspace *w = gsl_eigen_nonsymm_alloc(4);
    double re[4] = { NAN, NAN, NAN, NAN }, im[4] = { 0, 0, 0, 0 };
    if (ev && w && gsl_eigen_nonsymm(&m.matrix, ev, w) == GSL_SUCCESS)
        for (int i = 0; i < 4; i++)
        {
            re[i] = GSL_REAL(gsl_vector_complex_get(ev, i));
            im[i] = GSL_IMAG(gsl_vector_complex_get(ev, i));
        }
    if (ev) gsl_vector_complex_free(ev);
    if (w) gsl_eigen_nonsymm_free(w);
    /* The trivial pair: the two closest to 1. */
    int idx[4] = { 0, 1, 2, 3 };
    for (int i = 0; i < 4; i++)
        for (int j = i + 1; j < 4; j++)
            if (hypot(re[idx[j]] - 1, im[idx[j]]) < hypot(re[idx[i]] - 1, im[idx[i]]))
            {
                int t = idx[i]; idx[i] = idx[j]; idx[j] = t;
            }
    for (int i = 0; i < 4; i++)
    {
        orb->mult_re[i] = re[idx[i]];
        orb->mult_im[i] = im[idx[i]];
    }
    /* Non-trivial pair: larger modulus first. */
    if (hypot(orb->mult_re[3], orb->mult_im[3]) > hypot(orb->mult_re[2], orb->mult_im[2]))
    {
        double t = orb->mult_re[2]; orb->mult_re[2] = orb->mult_re[3]; orb->mult_re[3] = t;
        t = orb->mult_im[2]; orb->mult_im[2] = orb->mult_im[3]; orb->mult_im[3] = t;
    }
    const double *P = orb->Phi;
    orb->trace = P[0] + P[5] + P[10] + P[15] - 2;
    gsl_matrix_view m2 = gsl_matrix_view_array(A, 4, 4);
    memcpy(A, orb->Phi, sizeof A);
    gsl_permutation *perm = gsl_permutation_alloc(4);
    int sg;
    orb->det = NAN;
    if (perm && gsl_linalg_LU_decomp(&m2.matrix, perm, &sg) == GSL_SUCCESS)
        orb->det = gsl_linalg_LU_det(&m2.matrix, sg);
    if (perm) gsl_permutation_free(perm);
    orb->stable = fabs(orb->trace) < 2;
}

int dyn_periodic_d_measure(dyn_periodic_orbit_t orb, const model_d_t M, const double *eq, int neq,
                           const dyn_periodic_opts_t o)
{
    double y[20];
    track_struct tr = { NULL, 0, 0 };
    memcpy(y, orb->s, 4 * sizeof(double));
    for (int i = 0; i < 16; i++)
        y[4 + i] = (i % 5 == 0);
    orb->E = hamiltonian(M, orb->s);
    if (flow_run(y, 20, &orb->drift, M, orb->T, o, NULL) != 0)
        return -1;
    memcpy(orb->Phi, y + 4, sizeof orb->Phi);
    orb->closure = 0;
    for (int i = 0; i < 4; i++)
        orb->closure = fmax(orb->closure, fabs(y[i] - orb->s[i]));
    multipliers(orb);
    /* The state alone over 1.25 periods, recorded, for the brake points
       (local minima of |p|, found modulo T) and the distances. */
    memcpy(y, orb->s, 4 * sizeof(double));
    double dr;
    if (flow_run(y, 4, &dr, M, 1.25 * orb->T, o, &tr) != 0)
    {
        free(tr.v);
        return -1;
    }
    orb->gap_min = HUGE_VAL;
    orb->eq_min = HUGE_VAL;
    orb->box[0] = orb->box[2] = HUGE_VAL;
    orb->box[1] = orb->box[3] = -HUGE_VAL;
    orb->nrest = 0;
    double cand_t[8], cand_p[8], cand_x[8][2];
    int nc = 0;
    for (long k = 0; k < tr.n; k++)
    {
        const double *r = tr.v + 5 * k;
        if (r[0] > orb->T * (1 + 1e-12))
            continue;
        double dl = dyn_d_contact_gap(M, 0, 0, r[1], r[2]), drr = dyn_d_contact_gap(M, 1, 0, r[1], r[2]);
        orb->gap_min = fmin(orb->gap_min, fmin(dl, drr));
        for (int q = 0; q < neq; q++)
            orb->eq_min = fmin(orb->eq_min, hypot(r[1] - eq[2 * q], r[2] - eq[2 * q + 1]));
        orb->box[0] = fmin(orb->box[0], r[1]);
        orb->box[1] = fmax(orb->box[1], r[1]);
        orb->box[2] = fmin(orb->box[2], r[2]);
        orb->box[3] = fmax(orb->box[3], r[2]);
    }
    for (long k = 0; k + 1 < tr.n && nc < 8; k++)
    {
        const double *r0 = tr.v + 5 * k, *r1 = tr.v + 5 * (k + 1);
        double g0 = pgrad(M, r0 + 1), g1 = pgrad(M, r1 + 1);
        if (!(g0 > 0 && g1 <= 0))
            continue;
        double tau, ym[4];
        if (g1 == 0)
        {
            tau = r1[0] - r0[0];
            memcpy(ym, r1 + 1, sizeof ym);
        }
        else
            locate_min(&tau, ym, M, r0 + 1, r1[0] - r0[0], g0, g1);
        double tm = fmod(r0[0] + tau, orb->T);
        int dup = 0;
        for (int q = 0; q < nc; q++)
            if (fabs(cand_t[q] - tm) < 1e-6 * orb->T || fabs(fabs(cand_t[q] - tm) - orb->T) < 1e-6 * orb->T)
                dup = 1;
        if (dup)
            continue;
        cand_t[nc] = tm;
        cand_p[nc] = hypot(ym[2], ym[3]);
        cand_x[nc][0] = ym[0];
        cand_x[nc][1] = ym[1];
        nc++;
    }
    /* The points at t ~ 0 and t ~ T are the same brake point: a start at
       rest (p = 0 exactly) shows up as a minimum at T only. Keep the two
       smallest |p|, in order of time. */
    for (int i = 0; i < nc; i++)
        for (int j = i + 1; j < nc; j++)
            if (cand_p[j] < cand_p[i])
            {
                double t = cand_t[i]; cand_t[i] = cand_t[j]; cand_t[j] = t;
                t = cand_p[i]; cand_p[i] = cand_p[j]; cand_p[j] = t;
                double a0 = cand_x[i][0], a1 = cand_x[i][1];
                cand_x[i][0] = cand_x[j][0]; cand_x[i][1] = cand_x[j][1];
                cand_x[j][0] = a0; cand_x[j][1] = a1;
            }
    orb->nrest = nc < 2 ? nc : 2;
    int order[2] = { 0, 1 };
    if (orb->nrest == 2 && cand_t[1] < cand_t[0])
    {
        order[0] = 1;
        order[1] = 0;
    }
    for (int i = 0; i < orb->nrest; i++)
    {
        orb->rest_t[i] = cand_t[order[i]];
        orb->rest_p[i] = cand_p[order[i]];
        orb->rest[i][0] = cand_x[order[i]][0];
        orb->rest[i][1] = cand_x[order[i]][1];
    }
    free(tr.v);
    return 0;
}

/* Least squares by SVD: x (n) minimising |A x - b| (A m x n, m >= n, row-major, destroyed). */
static int lsq(double *x, double *A, const double *b, int m, int n)
{
    gsl_matrix_view Am = gsl_matrix_view_array(A, m, n);
    gsl_matrix *V = gsl_matrix_alloc(n, n);
    gsl_vector *S = gsl_vector_alloc(n), *w = gsl_vector_alloc(n), *xv = gsl_vector_alloc(n);
    gsl_vector_const_view bv = gsl_vector_const_view_array(b, m);
    int r = -1;
    if (V && S && w && xv && gsl_linalg_SV_decomp(&Am.matrix, V, S, w) == GSL_SUCCESS)
    {
        /* Drop singular values at the rounding level (a rank-deficient step). */
        double smax = gsl_vector_get(S, 0);
        for (int i = 0; i < n; i++)
            if (gsl_vector_get(S, i) < 1e-13 * smax)
                gsl_vector_set(S, i, 0);
        if (gsl_linalg_SV_solve(&Am.matrix, V, S, &bv.vector, xv) == GSL_SUCCESS)
        {
            for (int i = 0; i < n; i++)
                x[i] = gsl_vector_get(xv, i);
            r = 0;
        }
    }
    if (V) gsl_matrix_free(V);
    if (S) gsl_vector_free(S);
    if (w) gsl_vector_free(w);
    if (xv) gsl_vector_free(xv);
    return r;
}

/* The null vector of the n x n matrix A (right singular vector of the smallest singular value). */
static int nullvec(double *t, double *A, int n)
{
    gsl_matrix_view Am = gsl_matrix_view_array(A, n, n);
    gsl_matrix *V = gsl_matrix_alloc(n, n);
    gsl_vector *S = gsl_vector_alloc(n), *w = gsl_vector_alloc(n);
    int r = -1;
    if (V && S && w && gsl_linalg_SV_decomp(&Am.matrix, V, S, w) == GSL_SUCCESS)
    {
        for (int i = 0; i < n; i++)
            t[i] = gsl_matrix_get(V, i, n - 1);
        r = 0;
    }
    if (V) gsl_matrix_free(V);
    if (S) gsl_vector_free(S);
    if (w) gsl_vector_free(w);
    return r;
}

/* Scales of the unknowns (x, y, px, py, T, E) and of the equations. */
typedef struct
{
    double c[6];   /* u = c .* ut (ut the scaled unknowns) */
}
scales_struct;

static void scales_set(scales_struct *S, const model_d_struct *M, double omega, double T0)
{
    double L = M->R;
    S->c[0] = S->c[1] = L;
    S->c[2] = S->c[3] = M->mu * omega * L;
    S->c[4] = T0;
    S->c[5] = M->mu * omega * omega * L * L;
}

/* The Jacobian of G = (phi_T(s) - s, phase, H(s) - E) in scaled unknowns,
   6 x 6 (E column included), rows scaled likewise; and the residual. */
static void shoot_system(double *J, double *G, const model_d_struct *M, const scales_struct *S,
                         const double *s, double T, double E, const double *s_ref, const double *s1,
                         const double *Phi)
{
    double f1[4], fr[4], g[2], U;
    (void) T;
    dyn_periodic_d_field(f1, M, s1);
    dyn_periodic_d_field(fr, M, s_ref);
    dyn_d_grad(&U, g, M, s[0], s[1]);
    double dH[4] = { g[0], g[1], s[2] / M->mu, s[3] / M->mu };
    memset(J, 0, 36 * sizeof(double));
    for (int i = 0; i < 4; i++)
    {
        double ri = 1 / S->c[i];   /* closure row i in the units of component i */
        for (int j = 0; j < 4; j++)
            J[i * 6 + j] = ri * (Phi[i * 4 + j] - (i == j)) * S->c[j];
        J[i * 6 + 4] = ri * f1[i] * S->c[4];
        G[i] = ri * (s1[i] - s[i]);
    }
    double nf = 0;
    for (int j = 0; j < 4; j++)
        nf += (fr[j] / S->c[j]) * (fr[j] / S->c[j]);
    nf = sqrt(nf) > 0 ? sqrt(nf) : 1;
    G[4] = 0;
    for (int j = 0; j < 4; j++)
    {
        /* phase: <(s - s_ref)/c, (f_ref/c)> / |f_ref/c| */
        J[4 * 6 + j] = (fr[j] / S->c[j]) / nf;
        G[4] += ((s[j] - s_ref[j]) / S->c[j]) * (fr[j] / S->c[j]) / nf;
    }
    double rE = 1 / S->c[5];
    for (int j = 0; j < 4; j++)
        J[5 * 6 + j] = rE * dH[j] * S->c[j];
    J[5 * 6 + 5] = -1;
    G[5] = rE * ((s[2] * s[2] + s[3] * s[3]) / (2 * M->mu) + U - E);
}

/* Newton on u = (s, T, E). With tan == NULL: E fixed (5 unknowns, 6
   equations); else the pseudo-arclength row <ut - ut_pred, tan> = 0 (6
   unknowns, 7 equations). Returns the iterations used, or -1. */
static int newton(double *s, double *T, double *E, int *iters, const model_d_struct *M, const scales_struct *S,
                  const double *s_ref, const double *ut_pred, const double *tan, const dyn_periodic_opts_struct *o)
{
    double J[36], G[6], A[42], b[7], dx[6], s1[4], Phi[16];
    int n = tan ? 6 : 5, m = tan ? 7 : 6;
    double last_step = HUGE_VAL;
    for (int it = 0; it < o->newton_max; it++)
    {
        if (dyn_periodic_d_flow(s1, Phi, NULL, M, s, *T, o) != 0)
            return -1;
        shoot_system(J, G, M, S, s, *T, *E, s_ref, s1, Phi);
        double closure = 0;
        for (int i = 0; i < 4; i++)
            closure = fmax(closure, fabs(s1[i] - s[i]));
        double arc = 0;
        if (tan)
        {
            double ut[6] = { s[0] / S->c[0], s[1] / S->c[1], s[2] / S->c[2], s[3] / S->c[3], *T / S->c[4], *E / S->c[5] };
            for (int j = 0; j < 6; j++)
                arc += (ut[j] - ut_pred[j]) * tan[j];
        }
        for (int i = 0; i < 6; i++)
        {
            for (int j = 0; j < n; j++)
                A[i * n + j] = J[i * 6 + j];
            b[i] = -G[i];
        }
        if (tan)
        {
            for (int j = 0; j < 6; j++)
                A[6 * n + j] = tan[j];
            b[6] = -arc;
        }
        /* Converged: closed to tol after a step at the noise level of the
           integration (the closure cannot be driven below the global
           integration error, ~1e-11 for multipliers ~1e5). */
        if (closure <= o->tol && fabs(G[4]) <= 1e-9 && fabs(G[5]) * S->c[5] <= o->tol && fabs(arc) <= 1e-9
            && it > 0 && last_step <= 1e-8)
        {
            *iters = it;
            return 0;
        }
        if (lsq(dx, A, b, m, n) != 0)
            return -1;
        double step = 0;
        for (int j = 0; j < n; j++)
            step = fmax(step, fabs(dx[j]));
        /* Damp very long steps (a bad predictor). */
        double lam = step > 0.2 ? 0.2 / step : 1;
        last_step = lam * step;
        for (int j = 0; j < 4; j++)
            s[j] += lam * dx[j] * S->c[j];
        *T += lam * dx[4] * S->c[4];
        if (tan)
            *E += lam * dx[5] * S->c[5];
        if (!(*T > 0) || !isfinite(*T))
            return -1;
    }
    return -1;
}

int dyn_periodic_d_correct(dyn_periodic_orbit_t orb, const model_d_t M, const double *s, double T, double E,
                           const double *s_ref, const dyn_periodic_opts_t o)
{
    scales_struct S;
    double sc[4], Tc = T, Ec = E, ref[4];
    int it;
    memcpy(sc, s, sizeof sc);
    memcpy(ref, s_ref ? s_ref : s, sizeof ref);
    /* Scales from the guess: frequency 2 pi / T. */
    scales_set(&S, M, 2 * M_PI / T, T);
    if (newton(sc, &Tc, &Ec, &it, M, &S, ref, NULL, NULL, o) < 0)
        return -1;
    memset(orb, 0, sizeof *orb);
    memcpy(orb->s, sc, sizeof sc);
    orb->T = Tc;
    return dyn_periodic_d_measure(orb, M, NULL, 0, o);
}

int dyn_periodic_d_linear(double *s, double *T, double *v, const model_d_t M, double ex, double ey,
                          const double *hess, double omega, double amplitude)
{
    /* Eigen-decomposition of the symmetric 2x2 Hess U. */
    double a = hess[0], b = hess[1], c = hess[2];
    double tr = a + c, d = sqrt(0.25 * (a - c) * (a - c) + b * b);
    double h = 0.5 * tr + d;   /* the larger eigenvalue */
    if (!(h > 0))
        return -1;
    double vx, vy;
    if (fabs(b) > 1e-300)
    {
        vx = b;
        vy = h - a;
        if (fabs(h - c) > fabs(vy))
        {
            vx = h - c;
            vy = b;
        }
    }
    else
    {
        vx = a >= c ? 1 : 0;
        vy = a >= c ? 0 : 1;
    }
    double n = hypot(vx, vy);
    vx /= n;
    vy /= n;
    /* A fixed orientation: pointing away from the origin's side of the equilibrium (v.e >= 0). */
    if (vx * ex + vy * ey < 0)
    {
        vx = -vx;
        vy = -vy;
    }
    if (!(omega > 0))
        omega = sqrt(h / M->mu);
    v[0] = vx;
    v[1] = vy;
    s[0] = ex + amplitude * vx;
    s[1] = ey + amplitude * vy;
    s[2] = s[3] = 0;
    *T = 2 * M_PI / omega;
    return 0;
}

void dyn_periodic_family_opts_init(dyn_periodic_family_opts_t o)
{
    o->members = 200;
    o->amplitude = 1e-3;
    o->ds = 0.02;
    o->ds_min = 1e-6;
    o->ds_max = 0.2;
    o->gap_stop = 1e-4;
    o->eq_stop = 1e-4;
    o->r_stop = 0;
    o->T_max = 0;
    o->stop_at_bifurcation = 0;
    o->brake = 1;
    dyn_periodic_opts_init(&o->shoot);
}

int dyn_periodic_family_opts_validate(const dyn_periodic_family_opts_t o, char *msg, size_t len)
{
    if (o->members < 1 || o->members > 100000)
        snprintf(msg, len, "members %d must lie in 1..100000", o->members);
    else if (!(o->amplitude > 0 && o->amplitude < 1))
        snprintf(msg, len, "amplitude %g must lie in (0, 1) (units of R)", o->amplitude);
    else if (!(o->ds_min > 0 && o->ds >= o->ds_min && o->ds_max >= o->ds && o->ds_max <= 1))
        snprintf(msg, len, "steps must satisfy 0 < ds_min <= ds <= ds_max <= 1 (got %g, %g, %g)",
                 o->ds_min, o->ds, o->ds_max);
    else if (!(o->shoot.epsabs > 0 && o->shoot.epsrel > 0 && o->shoot.epsabs < 1e-3 && o->shoot.epsrel < 1e-3))
        snprintf(msg, len, "tolerances must lie in (0, 1e-3) (got epsabs %g, epsrel %g)", o->shoot.epsabs,
                 o->shoot.epsrel);
    else if (!(o->shoot.tol > 0 && o->shoot.tol < 1e-3))
        snprintf(msg, len, "Newton tolerance %g must lie in (0, 1e-3)", o->shoot.tol);
    else
        return 1;
    return 0;
}

void dyn_periodic_family_init(dyn_periodic_family_t F)
{
    memset(F, 0, sizeof *F);
}

void dyn_periodic_family_clear(dyn_periodic_family_t F)
{
    free(F->orb);
    memset(F, 0, sizeof *F);
}

static int family_push(dyn_periodic_family_struct *F, const dyn_periodic_orbit_struct *orb)
{
    if (F->n == F->alloc)
    {
        int na = F->alloc ? 2 * F->alloc : 64;
        dyn_periodic_orbit_struct *nv = realloc(F->orb, (size_t) na * sizeof *nv);
        if (nv == NULL)
            return -1;
        F->orb = nv;
        F->alloc = na;
    }
    F->orb[F->n++] = *orb;
    return 0;
}

/* The tangent of the family at a member, in scaled unknowns, unit length. */
static int tangent(double *t, const model_d_struct *M, const scales_struct *S, const dyn_periodic_orbit_struct *orb)
{
    double J[36], G[6], s1[4];
    for (int i = 0; i < 4; i++)
        s1[i] = orb->s[i];   /* closed orbit: phi_T(s) = s */
    shoot_system(J, G, M, S, orb->s, orb->T, orb->E, orb->s, s1, orb->Phi);
    if (nullvec(t, J, 6) != 0)
        return -1;
    double n = 0;
    for (int j = 0; j < 6; j++)
        n += t[j] * t[j];
    n = sqrt(n);
    for (int j = 0; j < 6; j++)
        t[j] /= n;
    return 0;
}

static double wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* After a member was appended: bifurcations, folds, and the ends of the
   family. Returns 1 if the family ends here (F->end, F->end_reason set). */
static int family_step_ends(dyn_periodic_family_struct *F, int *prev_dE_sign, const dyn_periodic_family_opts_struct *o,
                            double R, double r_stop, double T_max)
{
    const dyn_periodic_orbit_struct *cur = &F->orb[F->n - 1];
    const dyn_periodic_orbit_struct *prv = &F->orb[F->n - 2];
    /* Bifurcations: trace - 2 or trace + 2 changed sign. */
    for (int sgn = 1; sgn >= -1; sgn -= 2)
    {
        double a = prv->trace - 2 * sgn, b = cur->trace - 2 * sgn;
        if (a * b < 0 && F->nbif < 16)
        {
            dyn_periodic_bif *bf = &F->bif[F->nbif++];
            bf->member = F->n - 1;
            bf->multiplier = sgn;
            bf->E = prv->E + (cur->E - prv->E) * a / (a - b);
        }
    }
    int dE_sign = cur->E > prv->E ? 1 : -1;
    if (dE_sign != *prev_dE_sign)
        F->nfolds++;
    *prev_dE_sign = dE_sign;
    /* Ends. */
    if (cur->gap_min < o->gap_stop)
    {
        F->end = DYN_PERIODIC_END_CONTACT;
        snprintf(F->end_reason, sizeof F->end_reason,
                 "the orbit at E = %.10g comes within d/R - 1 = %.3g of a contact circle (2.2)", cur->E, cur->gap_min);
        return 1;
    }
    if (cur->eq_min < o->eq_stop * R)
    {
        F->end = DYN_PERIODIC_END_EQUILIBRIUM;
        snprintf(F->end_reason, sizeof F->end_reason,
                 "the orbit at E = %.10g passes within %.3g of another equilibrium (T = %.6g = %.3g T0)",
                 cur->E, cur->eq_min, cur->T, cur->T / F->T0);
        return 1;
    }
    if (cur->E >= 0 || fmax(fmax(fabs(cur->box[0]), fabs(cur->box[1])), fmax(fabs(cur->box[2]), fabs(cur->box[3]))) > r_stop)
    {
        F->end = DYN_PERIODIC_END_INFINITY;
        snprintf(F->end_reason, sizeof F->end_reason, "the orbit at E = %.10g reaches |z| > %g or E >= 0", cur->E, r_stop);
        return 1;
    }
    if (cur->T > T_max)
    {
        F->end = DYN_PERIODIC_END_PERIOD;
        snprintf(F->end_reason, sizeof F->end_reason, "the period %.6g exceeds %.6g (= %.3g T0)", cur->T, T_max,
                 T_max / F->T0);
        return 1;
    }
    if (o->stop_at_bifurcation && F->nbif > 0)
    {
        F->end = DYN_PERIODIC_END_BIFURCATION;
        snprintf(F->end_reason, sizeof F->end_reason, "a Floquet multiplier crosses %+d near E = %.10g",
                 F->bif[0].multiplier, F->bif[0].E);
        return 1;
    }
    return 0;
}

/* Continuation of a family of brake orbits by half-period shooting, where
   full-period shooting fails (multiplier Lambda: the half period has
   condition ~sqrt(Lambda)). Unknowns v = (x0, y0, t) of the rest start
   (x0, y0, 0, 0) with p(t) = 0 (2 equations) plus pseudo-arclength; the
   tangent is the cross product of the two Jacobian rows. */
static int brake_newton(double *v, int *iters, const model_d_struct *M, const double *vpred, const double *tan,
                        const double *sc, const dyn_periodic_opts_struct *so)
{
    for (int it = 0; it < so->newton_max; it++)
    {
        double s0[4] = { v[0], v[1], 0, 0 }, s1[4], Phi[16], f[4];
        if (!(v[2] > 0) || !model_d_in_domain(M, v[0], v[1]) || dyn_periodic_d_flow(s1, Phi, NULL, M, s0, v[2], so) != 0)
            return -1;
        dyn_periodic_d_field(f, M, s1);
        double J[9] = { Phi[8] * sc[0], Phi[9] * sc[1], f[2] * sc[2],
                        Phi[12] * sc[0], Phi[13] * sc[1], f[3] * sc[2],
                        tan[0], tan[1], tan[2] };
        double arc = 0;
        for (int j = 0; j < 3; j++)
            arc += (v[j] / sc[j] - vpred[j]) * tan[j];
        double b[3] = { -s1[2], -s1[3], -arc }, dx[3];
        if (hypot(s1[2], s1[3]) <= so->tol * 1e-1 && fabs(arc) <= 1e-9 && it > 0)
        {
            *iters = it;
            return 0;
        }
        gsl_matrix_view Jm = gsl_matrix_view_array(J, 3, 3);
        gsl_vector_view bv = gsl_vector_view_array(b, 3), xv = gsl_vector_view_array(dx, 3);
        gsl_permutation *perm = gsl_permutation_alloc(3);
        int sg, ok = perm && gsl_linalg_LU_decomp(&Jm.matrix, perm, &sg) == GSL_SUCCESS
                     && gsl_linalg_LU_solve(&Jm.matrix, perm, &bv.vector, &xv.vector) == GSL_SUCCESS;
        if (perm) gsl_permutation_free(perm);
        if (!ok)
            return -1;
        double step = fmax(fabs(dx[0]), fmax(fabs(dx[1]), fabs(dx[2])));
        double lam = step > 0.1 ? 0.1 / step : 1;
        for (int j = 0; j < 3; j++)
            v[j] += lam * dx[j] * sc[j];
    }
    return -1;
}

static int brake_tangent(double *tan, const model_d_struct *M, const double *v, const double *sc,
                         const dyn_periodic_opts_struct *so)
{
    double s0[4] = { v[0], v[1], 0, 0 }, s1[4], Phi[16], f[4];
    if (dyn_periodic_d_flow(s1, Phi, NULL, M, s0, v[2], so) != 0)
        return -1;
    dyn_periodic_d_field(f, M, s1);
    double r1[3] = { Phi[8] * sc[0], Phi[9] * sc[1], f[2] * sc[2] }, r2[3] = { Phi[12] * sc[0], Phi[13] * sc[1], f[3] * sc[2] };
    tan[0] = r1[1] * r2[2] - r1[2] * r2[1];
    tan[1] = r1[2] * r2[0] - r1[0] * r2[2];
    tan[2] = r1[0] * r2[1] - r1[1] * r2[0];
    double n = sqrt(tan[0] * tan[0] + tan[1] * tan[1] + tan[2] * tan[2]);
    if (!(n > 0))
        return -1;
    for (int j = 0; j < 3; j++)
        tan[j] /= n;
    return 0;
}

static void brake_continue(dyn_periodic_family_struct *F, const model_d_struct *M, const double *others, int nothers,
                           const dyn_periodic_family_opts_struct *o, double r_stop, double T_max, int *prev_dE_sign)
{
    const dyn_periodic_opts_struct *so = &o->shoot;
    const dyn_periodic_orbit_struct *b = &F->orb[F->n - 1];
    double sc[3] = { M->R, M->R, F->T0 };
    /* the previous member's brake points and half period: the member before,
       or the equilibrium itself (half period T0/2) after a single member */
    double ar[2][2], at;
    if (F->n >= 2)
    {
        const dyn_periodic_orbit_struct *a = &F->orb[F->n - 2];
        memcpy(ar, a->rest, sizeof ar);
        at = 0.5 * a->T;
    }
    else
    {
        ar[0][0] = ar[1][0] = F->eq[0];
        ar[0][1] = ar[1][1] = F->eq[1];
        at = 0.5 * F->T0;
    }
    /* continue the brake point of b that moved least from the previous one */
    int ib = hypot(b->rest[1][0] - ar[1][0], b->rest[1][1] - ar[1][1]) < hypot(b->rest[0][0] - ar[0][0], b->rest[0][1] - ar[0][1]);
    double v[3] = { b->rest[ib][0], b->rest[ib][1], 0.5 * b->T }, tan[3], tprev[3];
    int ia = hypot(ar[0][0] - v[0], ar[0][1] - v[1]) <= hypot(ar[1][0] - v[0], ar[1][1] - v[1]) ? 0 : 1;
    double dprev[3] = { (v[0] - ar[ia][0]) / sc[0], (v[1] - ar[ia][1]) / sc[1], (v[2] - at) / sc[2] };
    int it;
    /* the tangent, oriented along the direction from the previous member */
    if (brake_tangent(tan, M, v, sc, so) != 0)
        return;
    double dot = tan[0] * dprev[0] + tan[1] * dprev[1] + tan[2] * dprev[2];
    if (dot < 0)
        for (int j = 0; j < 3; j++)
            tan[j] = -tan[j];
    /* its own steps (scaled by R and T0): from 0.01 down to 1e-6, up to ds_max */
    double ds = 0.01, ds_min = 1e-6;
    char reason[512];
    snprintf(reason, sizeof reason, "%s", F->end_reason);
    F->end = DYN_PERIODIC_END_MEMBERS;
    F->brake_from = F->n;
    while (F->n < o->members)
    {
        double vn[3], vpred[3];
        int ok = 0;
        while (ds >= ds_min)
        {
            for (int j = 0; j < 3; j++)
            {
                vpred[j] = v[j] / sc[j] + ds * tan[j];
                vn[j] = vpred[j] * sc[j];
            }
            if (brake_newton(vn, &it, M, vpred, tan, sc, so) == 0)
            {
                ok = 1;
                break;
            }
            ds *= 0.5;
        }
        if (!ok)
        {
            F->end = DYN_PERIODIC_END_NEWTON;
            snprintf(F->end_reason, sizeof F->end_reason,
                     "full-period shooting stopped (%.200s); half-period brake shooting then failed at the smallest step "
                     "after E = %.10g, T = %.10g", reason, F->orb[F->n - 1].E, F->orb[F->n - 1].T);
            return;
        }
        dyn_periodic_orbit_struct orb;
        memset(&orb, 0, sizeof orb);
        orb.s[0] = vn[0];
        orb.s[1] = vn[1];
        orb.T = 2 * vn[2];
        if (dyn_periodic_d_measure(&orb, M, others, nothers, so) != 0 || family_push(F, &orb) != 0)
        {
            F->end = DYN_PERIODIC_END_NEWTON;
            snprintf(F->end_reason, sizeof F->end_reason, "a half-period member after E = %.10g could not be measured",
                     F->orb[F->n - 1].E);
            return;
        }
        if (family_step_ends(F, prev_dE_sign, o, M->R, r_stop, T_max))
            return;
        memcpy(v, vn, sizeof v);
        memcpy(tprev, tan, sizeof tan);
        if (brake_tangent(tan, M, v, sc, so) != 0)
        {
            F->end = DYN_PERIODIC_END_NEWTON;
            snprintf(F->end_reason, sizeof F->end_reason, "no half-period tangent at E = %.10g", F->orb[F->n - 1].E);
            return;
        }
        if (tan[0] * tprev[0] + tan[1] * tprev[1] + tan[2] * tprev[2] < 0)
            for (int j = 0; j < 3; j++)
                tan[j] = -tan[j];
        if (it <= 3)
            ds = fmin(o->ds_max, 1.5 * ds);
        else if (it >= 6)
            ds *= 0.7;
    }
}

int dyn_periodic_family_compute(dyn_periodic_family_t F, const model_d_t M, double ex, double ey,
                                const double *hess, double omega, const double *others, int nothers,
                                const dyn_periodic_family_opts_t o)
{
    char msg[256];
    double t0 = wall();
    dyn_periodic_family_clear(F);
    if (!dyn_periodic_family_opts_validate(o, msg, sizeof msg))
    {
        snprintf(F->end_reason, sizeof F->end_reason, "%s", msg);
        return -1;
    }
    double s[4], T;
    F->eq[0] = ex;
    F->eq[1] = ey;
    F->U0 = model_d_U(M, ex, ey);
    if (dyn_periodic_d_linear(s, &T, F->v, M, ex, ey, hess, omega, o->amplitude * M->R) != 0)
    {
        snprintf(F->end_reason, sizeof F->end_reason, "Hess U has no positive eigenvalue: no centre direction");
        return -1;
    }
    F->T0 = T;
    F->omega = 2 * M_PI / T;
    scales_struct S;
    scales_set(&S, M, F->omega, F->T0);
    const dyn_periodic_opts_struct *so = &o->shoot;
    double r_stop = o->r_stop > 0 ? o->r_stop : 10 * (M->a + M->R);
    double T_max = o->T_max > 0 ? o->T_max : 50 * F->T0;
    /* First member: Newton at the energy of the linear start. */
    dyn_periodic_orbit_struct orb;
    memset(&orb, 0, sizeof orb);
    double E = model_d_U(M, s[0], s[1]), ref[4];
    memcpy(ref, s, sizeof ref);
    int it;
    if (newton(s, &T, &E, &it, M, &S, ref, NULL, NULL, so) < 0)
    {
        snprintf(F->end_reason, sizeof F->end_reason,
                 "the first member (amplitude %g R) did not converge", o->amplitude);
        return -1;
    }
    memcpy(orb.s, s, sizeof s);
    orb.T = T;
    if (dyn_periodic_d_measure(&orb, M, others, nothers, so) != 0 || family_push(F, &orb) != 0)
    {
        snprintf(F->end_reason, sizeof F->end_reason, "the first member could not be measured");
        return -1;
    }
    double tan[6], tprev[6];
    if (tangent(tan, M, &S, &orb) != 0)
    {
        snprintf(F->end_reason, sizeof F->end_reason, "no tangent at the first member");
        F->seconds = wall() - t0;
        F->end = DYN_PERIODIC_END_NEWTON;
        return 0;
    }
    if (tan[5] < 0)   /* start with increasing energy (growing amplitude) */
        for (int j = 0; j < 6; j++)
            tan[j] = -tan[j];
    double ds = o->ds;
    int prev_dE_sign = 1;
    F->end = DYN_PERIODIC_END_MEMBERS;
    while (F->n < o->members)
    {
        const dyn_periodic_orbit_struct *cur = &F->orb[F->n - 1];
        double ut[6] = { cur->s[0] / S.c[0], cur->s[1] / S.c[1], cur->s[2] / S.c[2], cur->s[3] / S.c[3],
                         cur->T / S.c[4], cur->E / S.c[5] };
        double upred[6], sn[4], Tn, En;
        int ok = 0;
        while (ds >= o->ds_min)
        {
            for (int j = 0; j < 6; j++)
                upred[j] = ut[j] + ds * tan[j];
            for (int j = 0; j < 4; j++)
                sn[j] = upred[j] * S.c[j];
            Tn = upred[4] * S.c[4];
            En = upred[5] * S.c[5];
            if (Tn > 0 && model_d_in_domain(M, sn[0], sn[1])
                && newton(sn, &Tn, &En, &it, M, &S, cur->s, upred, tan, so) >= 0)
            {
                ok = 1;
                break;
            }
            ds *= 0.5;
        }
        if (!ok)
        {
            F->end = DYN_PERIODIC_END_NEWTON;
            snprintf(F->end_reason, sizeof F->end_reason,
                     "the corrector failed at the smallest step ds = %g after E = %.10g, T = %.10g",
                     o->ds_min, cur->E, cur->T);
            break;
        }
        memset(&orb, 0, sizeof orb);
        memcpy(orb.s, sn, sizeof sn);
        orb.T = Tn;
        if (dyn_periodic_d_measure(&orb, M, others, nothers, so) != 0)
        {
            F->end = DYN_PERIODIC_END_NEWTON;
            snprintf(F->end_reason, sizeof F->end_reason, "the member after E = %.10g could not be measured", cur->E);
            break;
        }
        if (family_push(F, &orb) != 0)
        {
            F->end = DYN_PERIODIC_END_NEWTON;
            snprintf(F->end_reason, sizeof F->end_reason, "out of memory");
            break;
        }
        if (family_step_ends(F, &prev_dE_sign, o, M->R, r_stop, T_max))
            break;
        cur = &F->orb[F->n - 1];
        memcpy(tprev, tan, sizeof tan);
        if (tangent(tan, M, &S, cur) != 0)
        {
            F->end = DYN_PERIODIC_END_NEWTON;
            snprintf(F->end_reason, sizeof F->end_reason, "no tangent at E = %.10g", cur->E);
            break;
        }
        double dot = 0;
        for (int j = 0; j < 6; j++)
            dot += tan[j] * tprev[j];
        if (dot < 0)
            for (int j = 0; j < 6; j++)
                tan[j] = -tan[j];
        if (it <= 3)
            ds = fmin(o->ds_max, 1.5 * ds);
        else if (it >= 6)
            ds *= 0.7;
    }
    F->brake_from = -1;
    if (F->end == DYN_PERIODIC_END_NEWTON && o->brake && F->n >= 1 && F->orb[F->n - 1].nrest == 2)
        brake_continue(F, M, others, nothers, o, r_stop, T_max, &prev_dE_sign);
    if (F->brake_from < 0)
        F->brake_from = F->n;
    if (F->end == DYN_PERIODIC_END_MEMBERS)
        snprintf(F->end_reason, sizeof F->end_reason, "%d members computed (the family goes on)", F->n);
    F->seconds = wall() - t0;
    return 0;
}

int dyn_periodic_d_next_rest(double *t, double *pmin, const model_d_t M, double x, double y, double t_skip,
                             double tmax, const dyn_periodic_opts_t o)
{
    track_struct tr = { NULL, 0, 0 };
    double s[4] = { x, y, 0, 0 }, dr;
    if (!model_d_in_domain(M, x, y))
        return -1;
    int r = flow_run(s, 4, &dr, M, tmax, o, &tr);
    /* A failed run (a fall) may still have passed a minimum before. */
    (void) r;
    int found = -1;
    for (long k = 0; k + 1 < tr.n; k++)
    {
        const double *r0 = tr.v + 5 * k, *r1 = tr.v + 5 * (k + 1);
        if (r0[0] < t_skip)
            continue;
        double g0 = pgrad(M, r0 + 1), g1 = pgrad(M, r1 + 1);
        if (g0 > 0 && g1 <= 0)
        {
            double tau, ym[4];
            locate_min(&tau, ym, M, r0 + 1, r1[0] - r0[0], g0, g1);
            *t = r0[0] + tau;
            *pmin = hypot(ym[2], ym[3]);
            found = 0;
            break;
        }
    }
    free(tr.v);
    return found;
}

/* Newton in (x, t) on s(t; (x, y0, 0, 0))[i0] = s[i1] = 0 from the rest start
   on the line y = y0 (the two brake problems differ only in i0, i1). */
static int line_brake_newton(double *x, double *t, double *pres, const model_d_t M, double y0,
                             const dyn_periodic_opts_t o, int i0, int i1)
{
    double xx = *x, tt = *t;
    for (int it = 0; it < 30; it++)
    {
        double s0[4] = { xx, y0, 0, 0 }, s1[4], Phi[16], f[4];
        if (!(tt > 0) || dyn_periodic_d_flow(s1, Phi, NULL, M, s0, tt, o) != 0)
            return -1;
        dyn_periodic_d_field(f, M, s1);
        /* columns d/dx (Phi[i][0]) and d/dt (f[i]) */
        double a = Phi[i0 * 4 + 0], b = f[i0], c = Phi[i1 * 4 + 0], d = f[i1];
        double det = a * d - b * c;
        *pres = hypot(s1[i0], s1[i1]);
        if (*pres <= o->tol)
        {
            *x = xx;
            *t = tt;
            return 0;
        }
        if (!isfinite(det) || det == 0)
            return -1;
        double dx = -(d * s1[i0] - b * s1[i1]) / det, dt = -(-c * s1[i0] + a * s1[i1]) / det;
        double lam = fabs(dx) > 0.1 * M->R ? 0.1 * M->R / fabs(dx) : 1;
        xx += lam * dx;
        tt += lam * dt;
    }
    return -1;
}

/* p(t; x) = 0 */
int dyn_periodic_d_brake_on_line(double *x, double *t, double *pres, const model_d_t M, double y0,
                                 const dyn_periodic_opts_t o)
{
    return line_brake_newton(x, t, pres, M, y0, o, 2, 3);
}

/* (y, p_x)(t; x) = 0 */
int dyn_periodic_d_brake_mirror_on_line(double *x, double *t, double *pres, const model_d_t M, double y0,
                                        const dyn_periodic_opts_t o)
{
    return line_brake_newton(x, t, pres, M, y0, o, 1, 2);
}

int dyn_periodic_d_track(double **rows, long *n, const model_d_t M, const double *s0, double T,
                         const dyn_periodic_opts_t o)
{
    track_struct tr = { NULL, 0, 0 };
    double y[4], dr;
    memcpy(y, s0, sizeof y);
    int r = model_d_in_domain(M, y[0], y[1]) ? flow_run(y, 4, &dr, M, T, o, &tr) : -1;
    *rows = tr.v;
    *n = tr.n;
    return r;
}

int dyn_periodic_d_step(double *s1, const model_d_t M, const double *s0, double tau)
{
    return step4(s1, M, s0, tau);
}
