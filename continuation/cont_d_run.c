/* The continuation driver (heuristic, floating point): seeds, branch
   tracing with pseudo-arclength steps, test functions, pitchfork switching. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_linalg.h>
#include "cont.h"

void cont_opts_init(cont_opts_t o)
{
    o->param = CONT_PARAM_A;
    o->lo = 1;
    o->hi = 3;
    o->h0 = 1e-2;
    o->hmin = 1e-11;
    o->hmax = 0;
    o->max_steps = 4000;
    o->max_branches = 64;
    o->newton_tol = 1e-13;
    o->refine_tol = 1e-13;
    o->escape = 0;
    o->seed_samples = 5;
}

void cont_result_init(cont_result_t r)
{
    memset(r, 0, sizeof *r);
}

void cont_result_clear(cont_result_t r)
{
    for (slong i = 0; i < r->nbranch; i++)
        flint_free(r->br[i].pt);
    flint_free(r->br);
    flint_free(r->sp);
    memset(r, 0, sizeof *r);
}

const char *cont_param_name(cont_param p)
{
    return p == CONT_PARAM_A ? "a" : p == CONT_PARAM_Q1 ? "q1" : "q2";
}

const char *cont_pot_type_name(cont_pot_type t)
{
    static const char *n[] = { "maximum", "minimum", "saddle", "degenerate" };
    return n[t];
}

const char *cont_phase_type_name(cont_pot_type t)
{
    static const char *n[] = { "saddle-saddle", "center-center", "saddle-center", "degenerate" };
    return n[t];
}

const char *cont_special_kind_name(cont_special_kind k)
{
    static const char *n[] = { "start", "fold", "pitchfork-y", "pitchfork-x", "branch-point",
                               "type-change", "range-end", "contact", "escape", "stalled" };
    return n[k];
}

/* ---- small linear algebra ---- */

static double det3(const double *A)
{
    return A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6])
         + A[2] * (A[3] * A[7] - A[4] * A[6]);
}

/* Solves A x = b (3 x 3, row-major, A overwritten) with GSL LU. */
static int solve3(double *x, double *A, const double *b)
{
    gsl_matrix_view Am = gsl_matrix_view_array(A, 3, 3);
    gsl_vector_const_view bv = gsl_vector_const_view_array(b, 3);
    gsl_vector_view xv = gsl_vector_view_array(x, 3);
    gsl_permutation *P = gsl_permutation_alloc(3);
    int sg, st = gsl_linalg_LU_decomp(&Am.matrix, P, &sg);
    if (st == 0 && gsl_linalg_LU_det(&Am.matrix, sg) == 0)
        st = 1;
    if (st == 0)
        st = gsl_linalg_LU_solve(&Am.matrix, P, &bv.vector, &xv.vector);
    gsl_permutation_free(P);
    return st == 0 && isfinite(x[0]) && isfinite(x[1]) && isfinite(x[2]);
}

static double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void normalize3(double *t)
{
    double n = sqrt(dot3(t, t));
    t[0] /= n; t[1] /= n; t[2] /= n;
}

/* Tangent at u oriented like tprev: [J; tprev^T] t = e_3. */
static int tangent(double *t, const model_d_t base, cont_param param, const double *u, const double *tprev)
{
    double F[2], A[9], e3[3] = { 0, 0, 1 };
    cont_d_eval(F, A, base, param, u);
    A[6] = tprev[0]; A[7] = tprev[1]; A[8] = tprev[2];
    if (!solve3(t, A, e3))
        return 0;
    normalize3(t);
    return 1;
}

static double bordered_det(const model_d_t base, cont_param param, const double *u, const double *t)
{
    double F[2], A[9];
    cont_d_eval(F, A, base, param, u);
    A[6] = t[0]; A[7] = t[1]; A[8] = t[2];
    return det3(A);
}

/* Corrector: Newton on [F(v); t.(v - u) - h] from v = u + h t. Returns the
   number of iterations, or -1 on failure. */
static int corrector(double *v, const model_d_t base, cont_param param, const double *u,
                     const double *t, double h, double tol)
{
    model_d_t M;
    for (int i = 0; i < 3; i++)
        v[i] = u[i] + h * t[i];
    for (int it = 1; it <= 8; it++)
    {
        double F[2], A[9], b[3], d[3];
        cont_d_eval(F, A, base, param, v);
        A[6] = t[0]; A[7] = t[1]; A[8] = t[2];
        b[0] = -F[0];
        b[1] = -F[1];
        b[2] = -(t[0] * (v[0] - u[0]) + t[1] * (v[1] - u[1]) + t[2] * (v[2] - u[2]) - h);
        if (!isfinite(b[0]) || !isfinite(b[1]) || !solve3(d, A, b))
            return -1;
        for (int i = 0; i < 3; i++)
            v[i] += d[i];
        cont_d_model_at(M, base, param, v[2]);
        if (!model_d_in_domain(M, v[0], v[1]))
            return -1;
        if (fmax(fabs(d[0]), fmax(fabs(d[1]), fabs(d[2]))) <= tol * (1 + sqrt(dot3(v, v))))
            return it;
    }
    return -1;
}

/* ---- bookkeeping ---- */

typedef struct
{
    double u[3], t[3];
    int sp;        /* special point it starts from (-1 for none) */
    int done;
}
task_struct;

typedef struct
{
    task_struct *v;
    slong n, alloc;
}
tasks_struct;

static void tasks_push(tasks_struct *T, const double *u, const double *t, int sp)
{
    if (T->n == T->alloc)
    {
        T->alloc = T->alloc ? 2 * T->alloc : 16;
        T->v = flint_realloc(T->v, T->alloc * sizeof(task_struct));
    }
    memcpy(T->v[T->n].u, u, 3 * sizeof(double));
    memcpy(T->v[T->n].t, t, 3 * sizeof(double));
    T->v[T->n].sp = sp;
    T->v[T->n].done = 0;
    T->n++;
}

static cont_branch_struct *branch_new(cont_result_t r, int from_special)
{
    if (r->nbranch == r->alloc_branch)
    {
        r->alloc_branch = r->alloc_branch ? 2 * r->alloc_branch : 8;
        r->br = flint_realloc(r->br, r->alloc_branch * sizeof(cont_branch_struct));
    }
    cont_branch_struct *b = r->br + r->nbranch++;
    memset(b, 0, sizeof *b);
    b->from_special = from_special;
    b->end = CONT_SP_STALLED;
    return b;
}

static void branch_push(cont_branch_struct *b, const model_d_t base, cont_param param, const double *u)
{
    if (b->n == b->alloc)
    {
        b->alloc = b->alloc ? 2 * b->alloc : 64;
        b->pt = flint_realloc(b->pt, b->alloc * sizeof(cont_point_struct));
    }
    cont_d_point_set(b->pt + b->n, base, param, u);
    b->n++;
}

static int special_add(cont_result_t r, cont_special_kind kind, const double *u, int branch,
                       slong index, int refined, double dlam, double res, const char *note)
{
    if (r->nspecial == r->alloc_special)
    {
        r->alloc_special = r->alloc_special ? 2 * r->alloc_special : 16;
        r->sp = flint_realloc(r->sp, r->alloc_special * sizeof(cont_special_struct));
    }
    cont_special_struct *s = r->sp + r->nspecial;
    memset(s, 0, sizeof *s);
    s->kind = kind;
    s->x = u[0];
    s->y = u[1];
    s->lambda = u[2];
    s->branch = branch;
    s->index = index;
    s->refined = refined;
    s->dlambda = dlam;
    s->residual = res;
    s->lambda_end = NAN;
    s->gap = NAN;
    s->circle = 0;
    snprintf(s->note, sizeof s->note, "%s", note ? note : "");
    return (int) r->nspecial++;
}

static int special_find(const cont_result_t r, cont_special_kind kind, const double *u)
{
    for (slong i = 0; i < r->nspecial; i++)
    {
        const cont_special_struct *s = r->sp + i;
        if (s->kind == kind && fabs(s->lambda - u[2]) <= 1e-8 * (1 + fabs(u[2]))
            && hypot(s->x - u[0], s->y - u[1]) <= 1e-6 * (1 + hypot(u[0], u[1])))
            return (int) i;
    }
    return -1;
}

/* The four half-branches at a symmetry-breaking pitchfork: along the
   symmetric subspace (kernel of the reduced Jacobian) and across it. */
static void pitchfork_dirs(double dirs[4][3], const model_d_t base, cont_param param,
                           const double *u, int ysym)
{
    double F[2], J[6];
    cont_d_eval(F, J, base, param, u);
    if (ysym)
    {
        /* on y = 0: U_xx t_x + U_xlambda t_lambda = 0 */
        double t[3] = { -J[2], 0, J[0] };
        normalize3(t);
        for (int i = 0; i < 3; i++) { dirs[0][i] = t[i]; dirs[1][i] = -t[i]; }
        double s[3] = { 0, 1, 0 };
        for (int i = 0; i < 3; i++) { dirs[2][i] = s[i]; dirs[3][i] = -s[i]; }
    }
    else
    {
        double t[3] = { 0, -J[5], J[4] };
        normalize3(t);
        for (int i = 0; i < 3; i++) { dirs[0][i] = t[i]; dirs[1][i] = -t[i]; }
        double s[3] = { 1, 0, 0 };
        for (int i = 0; i < 3; i++) { dirs[2][i] = s[i]; dirs[3][i] = -s[i]; }
    }
}

static double domain_gap(const model_d_t base, cont_param param, const double *u)
{
    model_d_t M;
    double dl, dr;
    cont_d_model_at(M, base, param, u[2]);
    model_d_source_distances(&dl, &dr, M, u[0], u[1]);
    return fmin(dl, dr) - M->R;
}

/* Gaps g[i] = |(x, y) - c_i| - R to the circles around c_0 = (-a, 0) and
   c_1 = (a, 0) at u, and their derivatives dg[i] along t (for lambda = a the
   centres move too). */
static void circle_gaps(double *g, double *dg, const model_d_t base, cont_param param, const double *u,
                        const double *t)
{
    model_d_t M;
    cont_d_model_at(M, base, param, u[2]);
    for (int i = 0; i < 2; i++)
    {
        double dx = u[0] - (i ? M->a : -M->a), d = hypot(dx, u[1]);
        double dlam = param == CONT_PARAM_A ? (i ? -dx / d : dx / d) : 0;
        g[i] = d - M->R;
        dg[i] = (dx * t[0] + u[1] * t[1]) / d + dlam * t[2];
    }
}

/* Arclength from u along t to the nearest circle it heads into (INFINITY if
   none), and that circle's index in *ic. */
static double contact_distance(int *ic, const model_d_t base, cont_param param, const double *u, const double *t)
{
    double g[2], dg[2], s = INFINITY;
    circle_gaps(g, dg, base, param, u, t);
    *ic = g[1] < g[0];
    for (int i = 0; i < 2; i++)
        if (dg[i] < 0 && g[i] / -dg[i] < s)
        {
            s = g[i] / -dg[i];
            *ic = i;
        }
    return s;
}

/* Ends branch b at the contact circle: the last point u (tangent t) stays the
   branch's end; the event names the circle (both when the equilibrium is
   where they touch, a = R, at the origin), the gap there and the parameter
   where the extrapolated branch meets the circle. how says why it stopped
   (NULL: the gap fell below 1e-9 R). */
static void contact_end(cont_result_t r, cont_branch_struct *b, int bi, const double *u, const double *t,
                        const model_d_t base, cont_param param, const char *how)
{
    model_d_t M;
    double g[2], dg[2], s;
    int ic;
    cont_d_model_at(M, base, param, u[2]);
    circle_gaps(g, dg, base, param, u, t);
    s = contact_distance(&ic, base, param, u, t);
    int in = g[1] < g[0];   /* the nearest circle */
    if (dg[in] < 0)
        s = g[in] / -dg[in];
    int circle = fmax(g[0], g[1]) < 1e-6 * M->R ? 2 : in ? 1 : -1;
    double lend = isfinite(s) ? u[2] + s * t[2] : NAN;
    char note[160];
    snprintf(note, sizeof note, "the equilibrium reaches %s: gap %.1e R at the last point%s%s; contact at %s = %.12g",
             circle == 2 ? "both contact circles (they touch at the origin, a = R)"
                         : circle > 0 ? "the contact circle around (a, 0)" : "the contact circle around (-a, 0)",
             fmin(g[0], g[1]) / M->R, how ? ", " : "", how ? how : "", cont_param_name(param), lend);
    b->end = CONT_SP_CONTACT;
    int k = special_add(r, CONT_SP_CONTACT, u, bi, b->n - 1, 0, 0, 0, note);
    r->sp[k].lambda_end = lend;
    r->sp[k].gap = fmin(g[0], g[1]);
    r->sp[k].circle = circle;
}

static void type_note(char *buf, size_t n, cont_pot_type a, cont_pot_type b)
{
    if (a != b)
        snprintf(buf, n, "type %s -> %s", cont_pot_type_name(a), cont_pot_type_name(b));
    else
        snprintf(buf, n, "type %s on both sides", cont_pot_type_name(a));
}

/* Traces one half-branch from task k. */
static void trace(cont_result_t r, tasks_struct *T, slong k, const model_d_t base, const cont_opts_t o,
                  int sym_x)
{
    cont_param param = o->param;
    double u[3], t[3], hmax = o->hmax > 0 ? o->hmax : (o->hi - o->lo) / 40;
    model_d_t M0;
    memcpy(u, T->v[k].u, sizeof u);
    memcpy(t, T->v[k].t, sizeof t);
    cont_d_model_at(M0, base, param, u[2]);
    int bi = (int) r->nbranch;
    cont_branch_struct *b = branch_new(r, T->v[k].sp);
    branch_push(b, base, param, u);
    double h = fmin(o->h0, hmax), tl = 0, bd = 0;
    int have_tests = 0, creep = 0;
    if (T->v[k].sp < 0)
    {
        tl = t[2];
        bd = bordered_det(base, param, u, t);
        have_tests = 1;
    }
    for (slong step = 0; ; step++)
    {
        double v[3], tn[3];
        /* the size of the configuration at this lambda (for lambda = a it moves) */
        model_d_t Mu;
        cont_d_model_at(Mu, base, param, u[2]);
        double size = fabs(Mu->a) + Mu->R, ru = hypot(u[0], u[1]);
        double escape = o->escape > 0 ? o->escape : 50 * size;
        int ic;
        double sc = contact_distance(&ic, base, param, u, t);
        if (step >= o->max_steps)
        {
            if (domain_gap(base, param, u) < 1e-5 * M0->R && isfinite(sc))
            {
                contact_end(r, b, bi, u, t, base, param, "the step limit met near it");
                return;
            }
            b->end = CONT_SP_STALLED;
            special_add(r, CONT_SP_STALLED, u, bi, b->n, 0, 0, 0, "maximum number of steps");
            return;
        }
        int its = corrector(v, base, param, u, t, h, o->newton_tol);
        int ok = its > 0 && tangent(tn, base, param, v, t) && dot3(t, tn) > 0.95;
        if (!ok)
        {
            h *= 0.5;
            if (h < o->hmin)
            {
                if (domain_gap(base, param, u) < 1e-5 * M0->R)
                    contact_end(r, b, bi, u, t, base, param, "steps below the minimum near it");
                else
                {
                    b->end = CONT_SP_STALLED;
                    special_add(r, b->end, u, bi, b->n, 0, 0, 0, "step size below the minimum");
                }
                return;
            }
            continue;
        }
        /* the parameter range */
        if (v[2] < o->lo || v[2] > o->hi)
        {
            double lam = v[2] < o->lo ? o->lo : o->hi, s = (lam - u[2]) / (v[2] - u[2]);
            double w[3] = { u[0] + s * (v[0] - u[0]), u[1] + s * (v[1] - u[1]), lam };
            if (cont_d_newton_fixed(w, base, param, lam, o->newton_tol))
            {
                branch_push(b, base, param, w);
                special_add(r, CONT_SP_RANGE_END, w, bi, b->n - 1, 1, 0, 0, "end of the parameter range");
            }
            else
                special_add(r, CONT_SP_RANGE_END, u, bi, b->n - 1, 0, 0, 0, "end of the parameter range");
            b->end = CONT_SP_RANGE_END;
            return;
        }
        double rv = hypot(v[0], v[1]);
        if (rv > escape && rv > ru)
        {
            /* 1/|(x, y)| along the tangent, extrapolated to 0 */
            double dr = (v[0] * tn[0] + v[1] * tn[1]) / rv, lend = NAN;
            char enote[160];
            if (dr > 0)
                lend = v[2] + tn[2] * rv / dr;
            snprintf(enote, sizeof enote, "the equilibrium escapes to infinity: |(x, y)| = %.3g (a + R) and growing; "
                     "1/|(x, y)| -> 0 at %s = %.6g (extrapolated)", rv / size, cont_param_name(param), lend);
            branch_push(b, base, param, v);
            b->end = CONT_SP_ESCAPE;
            int ke = special_add(r, CONT_SP_ESCAPE, v, bi, b->n - 1, 0, 0, 0, enote);
            r->sp[ke].lambda_end = lend;
            return;
        }
        /* exact symmetry: keep symmetric branches exactly symmetric */
        if (u[1] == 0 && fabs(v[1]) < 1e-300)
            v[1] = 0;
        double tln = tn[2], bdn = bordered_det(base, param, v, tn);
        cont_point_struct prev = b->pt[b->n - 1];
        branch_push(b, base, param, v);
        cont_pot_type ta = prev.type, tb = b->pt[b->n - 1].type;
        if (have_tests)
        {
            int bpc = (bd > 0) != (bdn > 0);
            int foldc = (tl > 0) != (tln > 0);
            int ycross = (u[1] > 0 && v[1] < 0) || (u[1] < 0 && v[1] > 0);
            int yaxis = u[1] == 0 && v[1] == 0;
            int xcross = sym_x && ((u[0] > 0 && v[0] < 0) || (u[0] < 0 && v[0] > 0));
            int xaxis = sym_x && u[0] == 0 && v[0] == 0;
            double w[3] = { 0.5 * (u[0] + v[0]), 0.5 * (u[1] + v[1]), 0.5 * (u[2] + v[2]) };
            double dlam = 0, res = 0;
            char note[96];
            type_note(note, sizeof note, ta, tb);
            int pk = -1;
            if ((bpc && yaxis) || ycross)
                pk = CONT_SP_PITCHFORK_Y;
            else if ((bpc && xaxis) || xcross)
                pk = CONT_SP_PITCHFORK_X;
            if (pk >= 0)
            {
                int ysym = pk == CONT_SP_PITCHFORK_Y;
                int ref = ysym ? cont_d_refine_pitchfork_y(w, &dlam, &res, base, param, o->refine_tol)
                               : cont_d_refine_pitchfork_x(w, &dlam, &res, base, param, o->refine_tol);
                if (!ref)
                {
                    w[0] = 0.5 * (u[0] + v[0]); w[1] = 0.5 * (u[1] + v[1]); w[2] = 0.5 * (u[2] + v[2]);
                }
                /* end this half-branch at the pitchfork */
                b->n--;
                branch_push(b, base, param, w);
                double back[3] = { -t[0], -t[1], -t[2] };
                int known = special_find(r, pk, w);
                if (known >= 0)
                {
                    for (slong j = 0; j < T->n; j++)
                        if (!T->v[j].done && T->v[j].sp == known && dot3(T->v[j].t, back) > 0.5)
                            T->v[j].done = 1;
                }
                else
                {
                    char pnote[96];
                    snprintf(pnote, sizeof pnote, "symmetry %s broken; met from a %s branch of type %s",
                             ysym ? "y -> -y" : "x -> -x",
                             (ysym ? yaxis : xaxis) ? "symmetric" : "side", cont_pot_type_name(ta));
                    int si = special_add(r, pk, w, bi, b->n - 1, ref, dlam, res, pnote);
                    double dirs[4][3];
                    pitchfork_dirs(dirs, base, param, w, ysym);
                    int skip = 0;
                    for (int d = 1; d < 4; d++)
                        if (dot3(dirs[d], back) > dot3(dirs[skip], back))
                            skip = d;
                    for (int d = 0; d < 4; d++)
                        if (d != skip)
                            tasks_push(T, w, dirs[d], si);
                }
                b->end = pk;
                return;
            }
            if (foldc)
            {
                int ref = cont_d_refine_fold(w, &dlam, &res, base, param, o->refine_tol);
                if (!ref)
                {
                    w[0] = 0.5 * (u[0] + v[0]); w[1] = 0.5 * (u[1] + v[1]); w[2] = 0.5 * (u[2] + v[2]);
                }
                special_add(r, CONT_SP_FOLD, w, bi, b->n - 1, ref, dlam, res, note);
            }
            else if (bpc)
                special_add(r, CONT_SP_BRANCH_POINT, w, bi, b->n - 1, 0, 0, 0,
                            "bordered determinant changed sign (no symmetry recognised)");
            else if (ta != tb && ta != CONT_POT_DEGENERATE && tb != CONT_POT_DEGENERATE)
            {
                int ref = cont_d_refine_fold(w, &dlam, &res, base, param, o->refine_tol);
                special_add(r, CONT_SP_TYPE_CHANGE, w, bi, b->n - 1, ref, dlam, res, note);
            }
        }
        tl = tln;
        bd = bdn;
        have_tests = 1;
        if (domain_gap(base, param, v) < 1e-9 * M0->R)
        {
            contact_end(r, b, bi, v, tn, base, param, NULL);
            return;
        }
        /* heading into a circle with steps far below the arclength left to it:
           the step control is stuck (before issue 9 this crept to the step
           limit); after 25 such steps end at the circle, extrapolated */
        double scn = contact_distance(&ic, base, param, v, tn);
        creep = domain_gap(base, param, v) < 1e-5 * M0->R && h < 1e-3 * scn ? creep + 1 : 0;
        if (creep >= 25)
        {
            contact_end(r, b, bi, v, tn, base, param, "the steps stalled near it");
            return;
        }
        memcpy(u, v, sizeof u);
        memcpy(t, tn, sizeof t);
        /* far out (beyond 5 (a + R)) the configuration looks the same on the
           scale |(x, y)|: the cap grows with it there (2% of |(x, y)|) and
           so does the step after three iterations (the corrector's step test
           needs three there when the steps are a fixed fraction of the
           scale), so that an escape to infinity takes O(log) steps rather
           than |(x, y)| / hmax */
        int far = rv > 5 * size;
        double hcap = far ? fmax(hmax, 0.02 * rv) : hmax;
        if (its <= 2 || (far && its == 3))
            h = fmin(1.5 * h, hcap);
        else if (its >= 5)
            h *= 0.7;
    }
}

/* 1 if (x, y) at lambda lies on one of the traced branches. */
static int covered(const cont_result_t r, const double *u)
{
    for (slong i = 0; i < r->nbranch; i++)
    {
        const cont_branch_struct *b = r->br + i;
        for (slong j = 0; j + 1 < b->n; j++)
        {
            const cont_point_struct *p = b->pt + j, *q = b->pt + j + 1;
            double l0 = fmin(p->lambda, q->lambda), l1 = fmax(p->lambda, q->lambda);
            if (u[2] < l0 - 1e-12 || u[2] > l1 + 1e-12)
                continue;
            double s = l1 > l0 ? (u[2] - p->lambda) / (q->lambda - p->lambda) : 0.5;
            double x = p->x + s * (q->x - p->x), y = p->y + s * (q->y - p->y);
            double seg = hypot(q->x - p->x, q->y - p->y);
            if (hypot(x - u[0], y - u[1]) <= 1e-6 + seg)
                return 1;
        }
    }
    return 0;
}

int cont_d_run(cont_result_t res, const model_d_t base, const double *xy, slong nseed,
               int certified, const cont_opts_t o)
{
    tasks_struct T = { NULL, 0, 0 };
    model_d_t M;
    cont_d_model_at(M, base, o->param, o->lo);
    int sym_x = o->param == CONT_PARAM_A && base->q1 == base->q2;
    int ns = o->seed_samples < 1 ? 1 : o->seed_samples;
    double *buf = flint_malloc(2 * 256 * sizeof(double));
    res->certified_seeds = certified && nseed > 0;
    for (int s = 0; s < ns && res->nbranch < o->max_branches; s++)
    {
        double lam = ns == 1 ? o->lo : o->lo + (o->hi - o->lo) * s / (ns - 1);
        slong n;
        const double *pts;
        if (s == 0 && nseed > 0)
        {
            n = nseed;
            pts = xy;
        }
        else
        {
            n = cont_d_seed_grid(buf, 256, base, o->param, lam);
            pts = buf;
        }
        for (slong i = 0; i < n; i++)
        {
            double u[3] = { pts[2 * i], pts[2 * i + 1], lam }, t[3], e[3] = { 0, 0, 1 };
            if (covered(res, u) || !tangent(t, base, o->param, u, e))
                continue;
            int si = special_add(res, CONT_SP_START, u, -1, 0, certified && s == 0 && nseed > 0, 0, 0,
                                 certified && s == 0 && nseed > 0 ? "certified equilibrium"
                                                                  : "seed from grid Newton (heuristic)");
            res->nseeds++;
            double tm[3] = { -t[0], -t[1], -t[2] };
            tasks_push(&T, u, t, -1);
            tasks_push(&T, u, tm, -1);
            (void) si;
            for (slong k = 0; k < T.n && res->nbranch < o->max_branches; k++)
                if (!T.v[k].done)
                {
                    T.v[k].done = 1;
                    trace(res, &T, k, base, o, sym_x);
                }
        }
    }
    flint_free(buf);
    flint_free(T.v);
    return 0;
}
