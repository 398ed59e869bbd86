/* The continuation's view of the model: F(u) = grad U at u = (x, y, lambda),
   its Jacobian, the Hessian type, seeds and Newton at fixed lambda.
   Floating point, heuristic. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_linalg.h>
#include "cont.h"

void cont_d_model_at(model_d_t M, const model_d_t base, cont_param param, double lambda)
{
    *M = *base;
    if (param == CONT_PARAM_A)
        M->a = lambda;
    else if (param == CONT_PARAM_Q1)
        M->q1 = lambda;
    else
        M->q2 = lambda;
}

void cont_d_eval(double *F, double *J, const model_d_t base, cont_param param, const double *u)
{
    model_d_t M;
    double hess[3];
    cont_d_model_at(M, base, param, u[2]);
    model_d_eval(NULL, F, J ? hess : NULL, M, u[0], u[1]);
    if (J == NULL)
        return;
    /* U depends smoothly on lambda; a central difference is accurate to
       ~1e-10 relative, enough for the Newton matrix and the tangent. For
       lambda = a the step moves the contact circles by h: near a circle the
       gradient varies on the scale of the gap g (it blows up like 1/g), so
       the step is kept below g / 1000 (relative truncation error ~1e-6);
       otherwise dF/da is wrong there, the corrector converges slowly and the
       steps stop growing (issue 9). U is quadratic in q1, q2: no limit. */
    double h = 1e-6 * (1.0 + fabs(u[2])), Fp[2], Fm[2];
    if (param == CONT_PARAM_A)
    {
        double dl, dr;
        model_d_source_distances(&dl, &dr, M, u[0], u[1]);
        h = fmin(h, 1e-3 * (fmin(dl, dr) - M->R));
    }
    cont_d_model_at(M, base, param, u[2] + h);
    model_d_eval(NULL, Fp, NULL, M, u[0], u[1]);
    cont_d_model_at(M, base, param, u[2] - h);
    model_d_eval(NULL, Fm, NULL, M, u[0], u[1]);
    J[0] = hess[0]; J[1] = hess[1]; J[2] = (Fp[0] - Fm[0]) / (2 * h);
    J[3] = hess[1]; J[4] = hess[2]; J[5] = (Fp[1] - Fm[1]) / (2 * h);
}

cont_pot_type cont_d_classify(double *h, const double *hess)
{
    double tr = 0.5 * (hess[0] + hess[2]), d = 0.5 * (hess[0] - hess[2]);
    double s = sqrt(d * d + hess[1] * hess[1]);
    double scale = fabs(hess[0]) + fabs(hess[1]) + fabs(hess[2]);
    h[0] = tr - s;
    h[1] = tr + s;
    if (!(scale > 0) || !isfinite(scale))
        return CONT_POT_DEGENERATE;
    if (fabs(h[0]) <= 1e-13 * scale || fabs(h[1]) <= 1e-13 * scale)
        return CONT_POT_DEGENERATE;
    if (h[1] < 0)
        return CONT_POT_MAXIMUM;
    if (h[0] > 0)
        return CONT_POT_MINIMUM;
    return CONT_POT_SADDLE;
}

void cont_d_point_set(cont_point_struct *p, const model_d_t base, cont_param param, const double *u)
{
    model_d_t M;
    double hess[3], U;
    cont_d_model_at(M, base, param, u[2]);
    model_d_eval(&U, NULL, hess, M, u[0], u[1]);
    p->lambda = u[2];
    p->x = u[0];
    p->y = u[1];
    p->U = U;
    p->type = cont_d_classify(p->h, hess);
    p->certified = 0;
}

int cont_d_newton_fixed(double *xy, const model_d_t base, cont_param param, double lambda, double tol)
{
    model_d_t M;
    cont_d_model_at(M, base, param, lambda);
    double x = xy[0], y = xy[1];
    for (int it = 0; it < 40; it++)
    {
        double g[2], H[3];
        model_d_eval(NULL, g, H, M, x, y);
        double det = H[0] * H[2] - H[1] * H[1];
        if (!isfinite(det) || det == 0)
            return 0;
        double dx = (H[2] * g[0] - H[1] * g[1]) / det;
        double dy = (H[0] * g[1] - H[1] * g[0]) / det;
        /* damp huge steps: they jump across the contact discs */
        double n = fmax(fabs(dx), fabs(dy)), lim = 0.25 * (1 + hypot(x, y));
        if (n > lim)
        {
            dx *= lim / n;
            dy *= lim / n;
        }
        x -= dx;
        y -= dy;
        if (!model_d_in_domain(M, x, y))
            return 0;
        if (fmax(fabs(dx), fabs(dy)) <= tol * (1 + hypot(x, y)))
        {
            xy[0] = x;
            xy[1] = y;
            return 1;
        }
    }
    return 0;
}

slong cont_d_seed_grid(double *xy, slong nmax, const model_d_t base, cont_param param, double lambda)
{
    model_d_t M;
    cont_d_model_at(M, base, param, lambda);
    double L = 3 * (fabs(M->a) + M->R) + 2;
    const int n = 41;
    slong k = 0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
        {
            double p[2] = { -L + 2 * L * i / (n - 1), -L + 2 * L * j / (n - 1) };
            if (!model_d_in_domain(M, p[0], p[1]))
                continue;
            if (!cont_d_newton_fixed(p, base, param, lambda, 1e-14))
                continue;
            /* the symmetry axes are exact: snap the rounding residue */
            if (fabs(p[1]) < 1e-12 * (1 + fabs(p[0])))
                p[1] = 0;
            if (M->q1 == M->q2 && fabs(p[0]) < 1e-12 * (1 + fabs(p[1])))
                p[0] = 0;
            int dup = 0;
            for (slong t = 0; t < k && !dup; t++)
                dup = hypot(xy[2 * t] - p[0], xy[2 * t + 1] - p[1]) < 1e-7 * (1 + hypot(p[0], p[1]));
            if (!dup && k < nmax)
            {
                xy[2 * k] = p[0];
                xy[2 * k + 1] = p[1];
                k++;
            }
        }
    return k;
}

/* Newton for a square system G(v) = 0 of dimension n <= 3 with a
   finite-difference Jacobian; ilam is the index of lambda in v (for the
   reported |Delta lambda|). */
typedef void (*cont_sys_fn)(double *G, const double *v, const model_d_t base, cont_param param);

static int newton_fd(double *v, int n, int ilam, double *dlam, double *res, cont_sys_fn f,
                     const model_d_t base, cont_param param, double tol)
{
    double G[3], Gp[3], Gm[3], A[9], b[3];
    *dlam = INFINITY;
    for (int it = 0; it < 30; it++)
    {
        f(G, v, base, param);
        for (int j = 0; j < n; j++)
        {
            double w[3], h = 1e-6 * (1 + fabs(v[j]));
            memcpy(w, v, sizeof w);
            w[j] = v[j] + h;
            f(Gp, w, base, param);
            w[j] = v[j] - h;
            f(Gm, w, base, param);
            for (int i = 0; i < n; i++)
                A[i * n + j] = (Gp[i] - Gm[i]) / (2 * h);
        }
        for (int i = 0; i < n; i++)
            b[i] = -G[i];
        gsl_matrix_view Am = gsl_matrix_view_array(A, n, n);
        gsl_vector_view bv = gsl_vector_view_array(b, n);
        gsl_permutation *P = gsl_permutation_alloc(n);
        int sg;
        double dx[3];
        gsl_vector_view xv = gsl_vector_view_array(dx, n);
        int st = gsl_linalg_LU_decomp(&Am.matrix, P, &sg);
        if (st == 0)
            st = gsl_linalg_LU_solve(&Am.matrix, P, &bv.vector, &xv.vector);
        gsl_permutation_free(P);
        if (st != 0)
            return 0;
        double nrm = 0;
        for (int i = 0; i < n; i++)
        {
            if (!isfinite(dx[i]))
                return 0;
            v[i] += dx[i];
            nrm = fmax(nrm, fabs(dx[i]));
        }
        *dlam = fabs(dx[ilam]);
        if (nrm <= tol * (1 + fabs(v[ilam])) && it > 0)
        {
            f(G, v, base, param);
            *res = 0;
            for (int i = 0; i < n; i++)
                *res = fmax(*res, fabs(G[i]));
            return 1;
        }
    }
    return 0;
}

static void sys_fold(double *G, const double *v, const model_d_t base, cont_param param)
{
    model_d_t M;
    double hess[3];
    cont_d_model_at(M, base, param, v[2]);
    model_d_eval(NULL, G, hess, M, v[0], v[1]);
    G[2] = hess[0] * hess[2] - hess[1] * hess[1];
}

/* v = (x, lambda): on the axis y = 0, U_x = 0 and U_yy = 0. */
static void sys_pitch_y(double *G, const double *v, const model_d_t base, cont_param param)
{
    model_d_t M;
    double g[2], hess[3];
    cont_d_model_at(M, base, param, v[1]);
    model_d_eval(NULL, g, hess, M, v[0], 0.0);
    G[0] = g[0];
    G[1] = hess[2];
}

/* v = (y, lambda): on the axis x = 0 (q1 = q2), U_y = 0 and U_xx = 0. */
static void sys_pitch_x(double *G, const double *v, const model_d_t base, cont_param param)
{
    model_d_t M;
    double g[2], hess[3];
    cont_d_model_at(M, base, param, v[1]);
    model_d_eval(NULL, g, hess, M, 0.0, v[0]);
    G[0] = g[1];
    G[1] = hess[0];
}

int cont_d_refine_fold(double *u, double *dlam, double *res, const model_d_t base, cont_param param, double tol)
{
    double v[3] = { u[0], u[1], u[2] };
    if (!newton_fd(v, 3, 2, dlam, res, sys_fold, base, param, tol))
        return 0;
    memcpy(u, v, sizeof v);
    return 1;
}

int cont_d_refine_pitchfork_y(double *u, double *dlam, double *res, const model_d_t base, cont_param param, double tol)
{
    double v[3] = { u[0], u[2], 0 };
    if (!newton_fd(v, 2, 1, dlam, res, sys_pitch_y, base, param, tol))
        return 0;
    u[0] = v[0];
    u[1] = 0;
    u[2] = v[1];
    return 1;
}

int cont_d_refine_pitchfork_x(double *u, double *dlam, double *res, const model_d_t base, cont_param param, double tol)
{
    double v[3] = { u[1], u[2], 0 };
    if (!newton_fd(v, 2, 1, dlam, res, sys_pitch_x, base, param, tol))
        return 0;
    u[0] = 0;
    u[1] = v[0];
    u[2] = v[1];
    return 1;
}
