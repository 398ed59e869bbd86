#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "dyn_boundary.h"
#include "output.h"

void dyn_boundary_opts_init(dyn_boundary_opts_t bo)
{
    bo->init = DYN_INIT_REST;
    bo->V = 1;
    bo->xlo = -5; bo->xhi = 5; bo->ylo = -4; bo->yhi = 4;
    bo->tol = 1e-9;
    bo->check = 1;
    bo->h0 = bo->hmin = bo->hmax = 0;
    bo->max_turn = 0.3;
    bo->max_points = 4000;
    bo->nscan = 400;
    bo->nseed = 0;
    bo->early = 1;
    bo->progress = NULL;
    bo->progress_data = NULL;
}

static void report(const dyn_boundary_opts_struct *bo, const char *stage, long done, long total)
{
    int tid = 0;
#ifdef _OPENMP
    tid = omp_get_thread_num();
#endif
    if (bo->progress && tid == 0)
        bo->progress(bo->progress_data, stage, done, total);
}

int dyn_boundary_opts_validate(const dyn_boundary_opts_t bo, char *msg, size_t len)
{
    if (!(bo->xhi > bo->xlo) || !(bo->yhi > bo->ylo) || !isfinite(bo->xlo) || !isfinite(bo->xhi)
        || !isfinite(bo->ylo) || !isfinite(bo->yhi))
        snprintf(msg, len, "empty window [%g, %g] x [%g, %g]", bo->xlo, bo->xhi, bo->ylo, bo->yhi);
    else if (!(bo->tol >= 0) || !isfinite(bo->tol))
        snprintf(msg, len, "tolerance %g must be finite and >= 0", bo->tol);
    else if (bo->init == DYN_INIT_AIMED && !(bo->V >= 0 && isfinite(bo->V)))
        snprintf(msg, len, "speed V %g must be finite and >= 0", bo->V);
    else if (bo->nscan < 2 || bo->nscan > 100000)
        snprintf(msg, len, "line samples %d must lie in [2, 10^5]", bo->nscan);
    else if (bo->max_points < 1 || bo->max_points > 100000)
        snprintf(msg, len, "points per branch %ld must lie in [1, 10^5]", bo->max_points);
    else if (!(bo->max_turn > 0 && bo->max_turn < 1.5))
        snprintf(msg, len, "largest turn %g must lie in (0, 1.5) radians", bo->max_turn);
    else if (!(bo->h0 >= 0 && bo->hmin >= 0 && bo->hmax >= 0) || !isfinite(bo->h0 + bo->hmin + bo->hmax))
        snprintf(msg, len, "steps must be finite and >= 0 (0: automatic)");
    else if (bo->nseed < 0 || bo->nseed > DYN_BOUNDARY_MAX_SEEDS)
        snprintf(msg, len, "%d seed lines (at most %d)", bo->nseed, DYN_BOUNDARY_MAX_SEEDS);
    else
        return 1;
    return 0;
}

const char *dyn_bnd_status_name(dyn_bnd_status s)
{
    switch (s)
    {
    case DYN_BND_OK: return "ok";
    case DYN_BND_BACKED_OFF: return "backed-off";
    case DYN_BND_UNTRUSTED: return "untrusted";
    case DYN_BND_THIRD: return "third-label";
    case DYN_BND_RESOLUTION: return "resolution";
    }
    return "?";
}

void dyn_boundary_initial(double *s, const model_d_t M, dyn_init_kind init, double V, double x, double y)
{
    s[0] = x;
    s[1] = y;
    s[2] = s[3] = 0;
    if (init == DYN_INIT_AIMED)
    {
        double phi = atan2(y, x);
        s[2] = -V * M->mu * cos(phi);
        s[3] = -V * M->mu * sin(phi);
    }
}

int dyn_boundary_label(dyn_result_t r, dyn_integrator_t integ, dyn_init_kind init, double V,
                       double x, double y)
{
    double s[4];
    memset(r, 0, sizeof *r);
    if (!model_d_in_domain(&integ->M, x, y))
    {
        r->outcome = DYN_FAILED;
        return DYN_LABEL_FORBIDDEN;
    }
    dyn_boundary_initial(s, &integ->M, init, V, x, y);
    dyn_integrator_run(r, integ, s, NULL, NULL);
    return (int) r->outcome;
}

dyn_boundary_check dyn_boundary_check_get(const char *primary, int i)
{
    dyn_boundary_check c;
    c.stepper = primary;
    c.eps = i == 0 ? 1e-10 : 1e-13;
    if (i >= 2)
    {
        c.stepper = strcmp(primary, "rkck") ? "rkck" : "rk8pd";
        c.eps = 1e-12;
    }
    return c;
}

static int decided(int l) { return l == DYN_FALLS_LEFT || l == DYN_FALLS_RIGHT || l == DYN_ESCAPES; }

/* Per-call bookkeeping of the bisection. */
typedef struct
{
    long nevals;
    double max_drift, max_time;
}
tally;

static int label_at(tally *T, double *t, dyn_integrator_struct *I, const dyn_boundary_opts_struct *bo,
                    const double *P)
{
    dyn_result_t r;
    int l = dyn_boundary_label(r, I, bo->init, bo->V, P[0], P[1]);
    if (l != DYN_LABEL_FORBIDDEN)
        T->nevals++;
    if (r->drift > T->max_drift)
        T->max_drift = r->drift;
    if (t)
        *t = dyn_result_time(r);
    return l;
}

#define HIST 160

/* Is the label of P confirmed by every check integrator? */
static int confirmed(tally *T, dyn_integrator_struct *integ, const dyn_boundary_opts_struct *bo,
                     const double *P, int lab)
{
    for (int i = 1; i <= NDYN_BOUNDARY_CHECKS; i++)
        if (label_at(T, NULL, integ + i, bo, P) != lab)
            return 0;
    return 1;
}

static void point_at(double *P, const double *a, const double *b, double u)
{
    P[0] = a[0] + u * (b[0] - a[0]);
    P[1] = a[1] + u * (b[1] - a[1]);
}

static void bisect(dyn_boundary_point *pt, tally *T, dyn_integrator_struct *integ,
                   const dyn_boundary_opts_struct *bo, const double *a, int la, const double *b,
                   int lb, double tol, int check)
{
    double ua[HIST], ub[HIST], ta[HIST], tb[HIST];
    int n = 0, status = DYN_BND_OK, third = -1;
    double L = hypot(b[0] - a[0], b[1] - a[1]);
    long ev0 = T->nevals;
    ua[0] = 0; ub[0] = 1; ta[0] = tb[0] = NAN;
    while ((ub[n] - ua[n]) * L > tol && n < HIST - 1)
    {
        double um = 0.5 * (ua[n] + ub[n]), P[2], Pa[2], Pb[2], t;
        point_at(P, a, b, um);
        point_at(Pa, a, b, ua[n]);
        point_at(Pb, a, b, ub[n]);
        if ((P[0] == Pa[0] && P[1] == Pa[1]) || (P[0] == Pb[0] && P[1] == Pb[1]))
        {
            status = DYN_BND_RESOLUTION;
            break;
        }
        int l = label_at(T, &t, integ, bo, P);
        if (l != la && l != lb)
        {
            status = DYN_BND_THIRD;
            third = l;
            break;
        }
        ua[n + 1] = ua[n]; ub[n + 1] = ub[n]; ta[n + 1] = ta[n]; tb[n + 1] = tb[n];
        n++;
        if (l == la)
        {
            ua[n] = um;
            ta[n] = t;
        }
        else
        {
            ub[n] = um;
            tb[n] = t;
        }
    }
    int k = n, trusted = -1;
    if (check)
    {
        /* The smallest bracket of the history whose ends the checks confirm
           (each end is checked once: cache the last verdict per end). */
        double cu[2] = { -1, -1 };
        int cv[2] = { 0, 0 };
        trusted = 0;
        for (k = n; k >= 0; k--)
        {
            double P[2];
            if (ua[k] != cu[0])
            {
                point_at(P, a, b, ua[k]);
                cu[0] = ua[k];
                cv[0] = confirmed(T, integ, bo, P, la);
            }
            if (!cv[0])
                continue;
            if (ub[k] != cu[1])
            {
                point_at(P, a, b, ub[k]);
                cu[1] = ub[k];
                cv[1] = confirmed(T, integ, bo, P, lb);
            }
            if (cv[1])
            {
                trusted = 1;
                break;
            }
        }
        if (!trusted)
        {
            k = n;
            status = DYN_BND_UNTRUSTED;
        }
        else if (k < n)
            status = DYN_BND_BACKED_OFF;
    }
    point_at(pt->lo, a, b, ua[k]);
    point_at(pt->hi, a, b, ub[k]);
    pt->x = 0.5 * (pt->lo[0] + pt->hi[0]);
    pt->y = 0.5 * (pt->lo[1] + pt->hi[1]);
    pt->width = hypot(pt->hi[0] - pt->lo[0], pt->hi[1] - pt->lo[1]);
    pt->label_lo = la;
    pt->label_hi = lb;
    pt->trusted = trusted;
    pt->t_lo = ta[k];
    pt->t_hi = tb[k];
    pt->branch = 0;
    pt->status = status;
    pt->label_third = third;
    pt->nevals = T->nevals - ev0;
    if (isfinite(pt->t_lo) && pt->t_lo > T->max_time)
        T->max_time = pt->t_lo;
    if (isfinite(pt->t_hi) && pt->t_hi > T->max_time)
        T->max_time = pt->t_hi;
}

void dyn_boundary_bisect(dyn_boundary_point *pt, dyn_integrator_struct *integ,
                         const dyn_boundary_opts_t bo, const double *a, int la, const double *b,
                         int lb, double tol)
{
    tally T = { 0, 0, 0 };
    bisect(pt, &T, integ, bo, a, la, b, lb, tol, bo->check);
    /* The times of the original ends are not known to the bracket history. */
    double t;
    if (isnan(pt->t_lo) && pt->lo[0] == a[0] && pt->lo[1] == a[1])
        pt->t_lo = (label_at(&T, &t, integ, bo, a), t);
    if (isnan(pt->t_hi) && pt->hi[0] == b[0] && pt->hi[1] == b[1])
        pt->t_hi = (label_at(&T, &t, integ, bo, b), t);
}

int dyn_boundary_early(dyn_early_t e, const model_d_t M, const dyn_opts_t o, const dyn_boundary_opts_t bo)
{
    double Emax = -HUGE_VAL, s[4];
    memset(e, 0, sizeof *e);
    for (int j = 0; j <= 200; j++)
        for (int i = 0; i <= 200; i++)
        {
            double x = bo->xlo + i * (bo->xhi - bo->xlo) / 200, y = bo->ylo + j * (bo->yhi - bo->ylo) / 200;
            if (!model_d_in_domain(M, x, y))
                continue;
            dyn_boundary_initial(s, M, bo->init, bo->V, x, y);
            Emax = fmax(Emax, model_d_hamiltonian(M, s));
        }
    if (!isfinite(Emax))
        return 0;
    foilx_params_t pp;
    Emax += 1e-3 * fabs(Emax);
    dyn_early_params(pp, M);
    int n = dyn_early_certify(e, pp, Emax, o->contact_gap, 64);
    foilx_params_clear(pp);
    return n;
}

/* ---- the shared set-up: capture annuli, integrators per thread ---- */

typedef struct
{
    int nthreads;
    dyn_integrator_struct *I;   /* nthreads x (1 + NDYN_BOUNDARY_CHECKS) */
    dyn_early_struct early;
}
ctx_struct;

static int ctx_init(ctx_struct *C, const model_d_t M, const dyn_opts_t o, const dyn_boundary_opts_struct *bo)
{
    memset(C, 0, sizeof *C);
    dyn_opts_struct ow = *o;
    ow.early = NULL;
    if (bo->early && dyn_boundary_early(&C->early, M, o, bo) > 0)
        ow.early = &C->early;
    C->nthreads = 1;
#ifdef _OPENMP
    C->nthreads = omp_get_max_threads();
#endif
    int per = 1 + NDYN_BOUNDARY_CHECKS;
    C->I = calloc((size_t) C->nthreads * per, sizeof(dyn_integrator_struct));
    if (C->I == NULL)
        return -1;
    int bad = 0;
    for (int t = 0; t < C->nthreads; t++)
        for (int i = 0; i < per; i++)
        {
            dyn_opts_struct oi = ow;
            if (i > 0)
            {
                dyn_boundary_check ck = dyn_boundary_check_get(o->stepper, i - 1);
                oi.stepper = ck.stepper;
                oi.epsabs = oi.epsrel = ck.eps;
            }
            if (dyn_integrator_init(C->I + t * per + i, M, &oi) != 0)
                bad = 1;
        }
    return bad ? -1 : 0;
}

static void ctx_clear(ctx_struct *C)
{
    if (C->I)
        for (int t = 0; t < C->nthreads * (1 + NDYN_BOUNDARY_CHECKS); t++)
            dyn_integrator_clear(C->I + t);
    free(C->I);
    C->I = NULL;
}

static dyn_integrator_struct *ctx_integ(ctx_struct *C)
{
    int tid = 0;
#ifdef _OPENMP
    tid = omp_get_thread_num();
#endif
    return C->I + tid * (1 + NDYN_BOUNDARY_CHECKS);
}

void dyn_boundary_init(dyn_boundary_t B)
{
    memset(B, 0, sizeof *B);
}

void dyn_boundary_clear(dyn_boundary_t B)
{
    free(B->pt);
    free(B->branch);
    memset(B, 0, sizeof *B);
}

static void finish_stats(dyn_boundary_t B)
{
    B->ntrusted = 0;
    B->max_width = 0;
    for (long k = 0; k < B->n; k++)
    {
        B->ntrusted += B->pt[k].trusted == 1;
        B->max_width = fmax(B->max_width, B->pt[k].width);
    }
}

/* Labels of nscan + 1 samples of y = Y in [xlo, xhi] and the brackets of
   the label changes (pairs of decided labels). Returns the crossing count,
   or -1 on allocation failure; *ks (malloc) holds the left sample of each. */
static long scan_line(long **ks, int **lab, double **xs, ctx_struct *C, tally *T, const dyn_boundary_opts_struct *bo,
                      double Y, long *nund)
{
    long n = bo->nscan + 1, nc = 0;
    *xs = malloc(n * sizeof(double));
    *lab = malloc(n * sizeof(int));
    *ks = malloc(n * sizeof(long));
    if (*xs == NULL || *lab == NULL || *ks == NULL)
        return -1;
    long nev = 0;
    double drift = 0;
#pragma omp parallel for schedule(dynamic, 4) reduction(+:nev) reduction(max:drift)
    for (long k = 0; k < n; k++)
    {
        tally t = { 0, 0, 0 };
        double P[2] = { bo->xlo + k * (bo->xhi - bo->xlo) / (n - 1), Y };
        if (k == n - 1)
            P[0] = bo->xhi;
        (*xs)[k] = P[0];
        (*lab)[k] = label_at(&t, NULL, ctx_integ(C), bo, P);
        if ((k & 15) == 0)
            report(bo, "boundary: line samples", k, n);
        nev += t.nevals;
        drift = fmax(drift, t.max_drift);
    }
    T->nevals += nev;
    T->max_drift = fmax(T->max_drift, drift);
    *nund = 0;
    for (long k = 0; k < n; k++)
        *nund += (*lab)[k] == DYN_UNDECIDED || (*lab)[k] == DYN_FAILED;
    for (long k = 0; k + 1 < n; k++)
        if (decided((*lab)[k]) && decided((*lab)[k + 1]) && (*lab)[k] != (*lab)[k + 1])
            (*ks)[nc++] = k;
    return nc;
}

int dyn_boundary_line(dyn_boundary_t B, const model_d_t M, const dyn_opts_t o,
                      const dyn_boundary_opts_t bo, double Y)
{
    char msg[256];
    double t0 = foilx_wall_seconds();
    dyn_boundary_clear(B);
    if (!dyn_boundary_opts_validate(bo, msg, sizeof msg) || !dyn_opts_validate(o, msg, sizeof msg)
        || !isfinite(Y))
        return -1;
    ctx_struct C;
    if (ctx_init(&C, M, o, bo) != 0)
    {
        ctx_clear(&C);
        return -1;
    }
    B->early = C.early;
    tally T = { 0, 0, 0 };
    long *ks = NULL, nund = 0;
    int *lab = NULL;
    double *xs = NULL;
    long nc = scan_line(&ks, &lab, &xs, &C, &T, bo, Y, &nund);
    int status = nc < 0 ? -1 : 0;
    if (status == 0 && nc > 0)
    {
        B->pt = calloc(nc, sizeof(dyn_boundary_point));
        if (B->pt == NULL)
            status = -1;
    }
    if (status == 0)
    {
        long nev = 0;
        double drift = 0, tm = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+:nev) reduction(max:drift, tm)
        for (long c = 0; c < nc; c++)
        {
            tally t = { 0, 0, 0 };
            long k = ks[c];
            double a[2] = { xs[k], Y }, b[2] = { xs[k + 1], Y };
            bisect(B->pt + c, &t, ctx_integ(&C), bo, a, lab[k], b, lab[k + 1], bo->tol, bo->check);
            report(bo, "boundary: crossings", c, nc);
            nev += t.nevals;
            drift = fmax(drift, t.max_drift);
            tm = fmax(tm, t.max_time);
        }
        T.nevals += nev;
        T.max_drift = fmax(T.max_drift, drift);
        T.max_time = fmax(T.max_time, tm);
        B->n = nc;
        B->nbranch = 0;
        B->nsamples = bo->nscan + 1;
        B->nundecided = nund;
    }
    free(ks);
    free(lab);
    free(xs);
    ctx_clear(&C);
    if (status != 0)
    {
        dyn_boundary_clear(B);
        return -1;
    }
    B->nevals = T.nevals;
    B->max_drift = T.max_drift;
    B->max_time = T.max_time;
    finish_stats(B);
    B->seconds = foilx_wall_seconds() - t0;
    return 0;
}

/* ---- continuation ---- */

typedef struct
{
    dyn_boundary_point *pt;
    long n, alloc;
    const char *end;
    int oom;
}
branch_pts;

static void branch_push(branch_pts *b, const dyn_boundary_point *p)
{
    if (b->n == b->alloc)
    {
        long na = b->alloc ? 2 * b->alloc : 64;
        dyn_boundary_point *np = realloc(b->pt, na * sizeof *np);
        if (np == NULL)
        {
            b->oom = 1;
            return;
        }
        b->pt = np;
        b->alloc = na;
    }
    b->pt[b->n++] = *p;
}

/* The largest s in (0, h] with P + s T inside the window (0 if none). */
static double to_edge(const dyn_boundary_opts_struct *bo, const double *P, const double *T, double h)
{
    double s = h;
    if (T[0] > 0) s = fmin(s, (bo->xhi - P[0]) / T[0]);
    if (T[0] < 0) s = fmin(s, (bo->xlo - P[0]) / T[0]);
    if (T[1] > 0) s = fmin(s, (bo->yhi - P[1]) / T[1]);
    if (T[1] < 0) s = fmin(s, (bo->ylo - P[1]) / T[1]);
    return s > 0 ? s : 0;
}

/* Traces one branch from the seed point S (a coarse bracket) along +-T0. */
static void trace_branch(branch_pts *out, tally *T, dyn_integrator_struct *integ,
                         const dyn_boundary_opts_struct *bo, const dyn_boundary_point *S, int dir,
                         double h0, double hmin, double hmax)
{
    double P[2] = { S->x, S->y }, Tg[2] = { 0, dir };
    /* Seed brackets lie on horizontal lines, lo at the smaller x; the normal
       N = (-T_y, T_x) points to -x for T = (0, 1). */
    int lplus = dir > 0 ? S->label_lo : S->label_hi, lminus = dir > 0 ? S->label_hi : S->label_lo;
    double h = h0;
    if (dir > 0)
        branch_push(out, S);
    out->end = "the largest number of points";
    int last = 0;
    while (out->n < bo->max_points && !out->oom)
    {
        report(bo, "boundary: tracing", out->n, bo->max_points);
        double hs = to_edge(bo, P, Tg, h);
        if (hs < h)
        {
            if (hs < hmin)
            {
                out->end = "left the window";
                return;
            }
            h = hs;
            last = 1;
        }
        double Q[2] = { P[0] + h * Tg[0], P[1] + h * Tg[1] }, N[2] = { -Tg[1], Tg[0] };
        double w = h;
        double Ep[2] = { Q[0] + w * N[0], Q[1] + w * N[1] }, Em[2] = { Q[0] - w * N[0], Q[1] - w * N[1] };
        int lp = label_at(T, NULL, integ, bo, Ep), lm = label_at(T, NULL, integ, bo, Em);
        const char *why = NULL;
        if (lp == lplus && lm == lminus)
        {
            dyn_boundary_point R;
            /* Coarse: 1% of the step keeps the secant within 0.01 rad. */
            bisect(&R, T, integ, bo, Ep, lp, Em, lm, fmax(bo->tol, 0.01 * h), 0);
            if (R.status == DYN_BND_THIRD)
                why = "a third label on the transversal (another basin or an undecided run)";
            else
            {
                double S2[2] = { R.x - P[0], R.y - P[1] }, len = hypot(S2[0], S2[1]);
                double c = (S2[0] * Tg[0] + S2[1] * Tg[1]) / len, ang = acos(fmax(-1, fmin(1, c)));
                if (ang > bo->max_turn && h > hmin && out->n > 0)
                    why = "turned too sharply";
                else
                {
                    R.nevals += 2;
                    branch_push(out, &R);
                    Tg[0] = S2[0] / len;
                    Tg[1] = S2[1] / len;
                    P[0] = R.x;
                    P[1] = R.y;
                    if (last)
                    {
                        out->end = "left the window";
                        return;
                    }
                    if (ang < bo->max_turn / 4)
                        h = fmin(hmax, 1.5 * h);
                    /* Closed curve: back at the seed. */
                    if (dir > 0 && out->n > 3 && hypot(P[0] - S->x, P[1] - S->y) < 0.5 * h)
                    {
                        out->end = "closed (back at the seed)";
                        return;
                    }
                    continue;
                }
            }
        }
        else if (lp == DYN_LABEL_FORBIDDEN || lm == DYN_LABEL_FORBIDDEN)
            why = "reached a contact disc";
        else if ((lp != lplus && lp != lminus) || (lm != lplus && lm != lminus))
            why = "a third label at a transversal end (another basin or an undecided run)";
        else
            why = "lost the curve (both ends on one side)";
        last = 0;
        h *= 0.5;
        if (h < hmin)
        {
            out->end = why;
            return;
        }
    }
}

/* Distance from P to the segment [A, B]. */
static double seg_dist(const double *P, const double *A, const double *B)
{
    double vx = B[0] - A[0], vy = B[1] - A[1], wx = P[0] - A[0], wy = P[1] - A[1];
    double l2 = vx * vx + vy * vy, s = l2 > 0 ? (wx * vx + wy * vy) / l2 : 0;
    s = fmax(0, fmin(1, s));
    return hypot(wx - s * vx, wy - s * vy);
}

/* Does P lie on one of the branches br[0 .. nb-1]: within frac times a
   segment's length (at least h) of it? */
static int on_branches(const double *P, const branch_pts *br, long nb, double h, double frac)
{
    for (long r = 0; r < nb; r++)
        for (long m = 0; m + 1 < br[r].n; m++)
        {
            double A[2] = { br[r].pt[m].x, br[r].pt[m].y }, Bq[2] = { br[r].pt[m + 1].x, br[r].pt[m + 1].y };
            double len = hypot(Bq[0] - A[0], Bq[1] - A[1]);
            if (seg_dist(P, A, Bq) < frac * fmax(len, h))
                return 1;
        }
    return 0;
}

int dyn_boundary_trace(dyn_boundary_t B, const model_d_t M, const dyn_opts_t o,
                       const dyn_boundary_opts_t bo)
{
    char msg[256];
    double t0 = foilx_wall_seconds();
    dyn_boundary_clear(B);
    if (!dyn_boundary_opts_validate(bo, msg, sizeof msg) || !dyn_opts_validate(o, msg, sizeof msg))
        return -1;
    double diag = hypot(bo->xhi - bo->xlo, bo->yhi - bo->ylo);
    double h0 = bo->h0 > 0 ? bo->h0 : 0.005 * diag, hmin = bo->hmin > 0 ? bo->hmin : 1e-5 * diag;
    double hmax = bo->hmax > 0 ? bo->hmax : 0.02 * diag;
    h0 = fmin(fmax(h0, hmin), hmax);
    double tolc = fmax(bo->tol, 0.01 * h0);
    ctx_struct C;
    if (ctx_init(&C, M, o, bo) != 0)
    {
        ctx_clear(&C);
        return -1;
    }
    B->early = C.early;
    tally T = { 0, 0, 0 };
    int status = 0, nlines = bo->nseed > 0 ? bo->nseed : 5;
    static const double frac[5] = { 0.5, 0.25, 0.75, 0.125, 0.875 };
    branch_pts *br = NULL;
    long nb = 0, nbal = 0, nund = 0, nsamp = 0;
    /* Seed lines in order; the crossings of each in order of x; a crossing
       on a curve already traced is skipped; each seed's two branches are
       traced in parallel. */
    for (int L = 0; L < nlines && status == 0; L++)
    {
        double Y = bo->nseed > 0 ? bo->seed_y[L] : bo->ylo + frac[L] * (bo->yhi - bo->ylo);
        long *ks = NULL, nu = 0;
        int *lab = NULL;
        double *xs = NULL;
        long nc = scan_line(&ks, &lab, &xs, &C, &T, bo, Y, &nu);
        nund += nu;
        nsamp += bo->nscan + 1;
        if (nc < 0)
            status = -1;
        for (long c = 0; c < nc && status == 0; c++)
        {
            dyn_boundary_point S;
            long k = ks[c];
            double a[2] = { xs[k], Y }, b[2] = { xs[k + 1], Y };
            bisect(&S, &T, C.I, bo, a, lab[k], b, lab[k + 1], tolc, 0);
            double P[2] = { S.x, S.y };
            if (S.status == DYN_BND_THIRD || on_branches(P, br, nb, h0, 0.1))
                continue;
            if (nb + 2 > nbal)
            {
                long na = nbal ? 2 * nbal : 16;
                branch_pts *nbr = realloc(br, na * sizeof *nbr);
                if (nbr == NULL)
                {
                    status = -1;
                    break;
                }
                br = nbr;
                nbal = na;
            }
            memset(br + nb, 0, 2 * sizeof *br);
            long nev = 0;
            double drift = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+:nev) reduction(max:drift)
            for (int q = 0; q < 2; q++)
            {
                tally t = { 0, 0, 0 };
                trace_branch(br + nb + q, &t, ctx_integ(&C), bo, &S, q ? -1 : 1, h0, hmin, hmax);
                nev += t.nevals;
                drift = fmax(drift, t.max_drift);
            }
            T.nevals += nev;
            T.max_drift = fmax(T.max_drift, drift);
            for (int q = 0; q < 2; q++)
            {
                if (br[nb + q].oom)
                    status = -1;
                /* Cut a branch where it runs onto an earlier curve (the -1
                   branch also onto its own +1 branch: a closed curve). */
                branch_pts *bq = br + nb + q;
                for (long m = 0; m < bq->n; m++)
                {
                    double Pm[2] = { bq->pt[m].x, bq->pt[m].y };
                    double step = m > 0 ? hypot(Pm[0] - bq->pt[m - 1].x, Pm[1] - bq->pt[m - 1].y) : h0;
                    if ((m > 0 || q == 1) && on_branches(Pm, br, nb + q, step, 0.05))
                    {
                        bq->n = m;
                        bq->end = "joined an earlier branch";
                        break;
                    }
                }
            }
            nb += 2;
        }
        free(ks);
        free(lab);
        free(xs);
    }
    long total = 0;
    for (long q = 0; q < nb; q++)
        total += br[q].n;
    if (status == 0)
    {
        B->branch = calloc(nb + 1, sizeof *B->branch);
        B->pt = calloc(total + 1, sizeof *B->pt);
        if (B->branch == NULL || B->pt == NULL)
            status = -1;
    }
    if (status == 0)
    {
        /* Each seed's curve in order along it: the -1 branch reversed,
           then the +1 branch (which begins with the seed). */
        long n = 0;
        for (long c = 0; c < nb / 2; c++)
            for (int side = 0; side < 2; side++)
            {
                long q = 2 * c + (side == 0);
                B->branch[q].seed = (int) c;
                B->branch[q].dir = q % 2 ? -1 : 1;
                B->branch[q].first = n;
                B->branch[q].n = br[q].n;
                B->branch[q].end = br[q].end;
                for (long k = 0; k < br[q].n; k++)
                {
                    B->pt[n] = br[q].pt[side == 0 ? br[q].n - 1 - k : k];
                    B->pt[n].branch = (int) q;
                    n++;
                }
            }
        B->n = n;
        B->nbranch = (int) nb;
    }
    if (status == 0 && B->n > 0)
    {
        /* Refine every point on its own transversal to tol, with the checks. */
        long nev = 0;
        double drift = 0, tm = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+:nev) reduction(max:drift, tm)
        for (long k = 0; k < B->n; k++)
        {
            tally t = { 0, 0, 0 };
            dyn_boundary_point R, *p = B->pt + k;
            double a[2] = { p->lo[0], p->lo[1] }, b[2] = { p->hi[0], p->hi[1] };
            bisect(&R, &t, ctx_integ(&C), bo, a, p->label_lo, b, p->label_hi, bo->tol, bo->check);
            report(bo, "boundary: refining", k, B->n);
            R.branch = p->branch;
            R.nevals += p->nevals;
            if (isnan(R.t_lo)) R.t_lo = p->t_lo;
            if (isnan(R.t_hi)) R.t_hi = p->t_hi;
            *p = R;
            nev += t.nevals;
            drift = fmax(drift, t.max_drift);
            tm = fmax(tm, t.max_time);
        }
        T.nevals += nev;
        T.max_drift = fmax(T.max_drift, drift);
        T.max_time = fmax(T.max_time, tm);
    }
    B->nsamples = nsamp;
    B->nundecided = nund;
    for (long q = 0; q < nb; q++)
        free(br[q].pt);
    free(br);
    ctx_clear(&C);
    (void) tolc;
    if (status != 0)
    {
        dyn_boundary_clear(B);
        return -1;
    }
    B->nevals = T.nevals;
    B->max_drift = T.max_drift;
    B->max_time = T.max_time;
    finish_stats(B);
    B->seconds = foilx_wall_seconds() - t0;
    return 0;
}

int dyn_boundary_segment(dyn_boundary_point *pt, const model_d_t M, const dyn_opts_t o,
                         const dyn_boundary_opts_t bo, const double *a, const double *b)
{
    char msg[256];
    memset(pt, 0, sizeof *pt);
    if (!dyn_boundary_opts_validate(bo, msg, sizeof msg) || !dyn_opts_validate(o, msg, sizeof msg))
        return -1;
    ctx_struct C;
    if (ctx_init(&C, M, o, bo) != 0)
    {
        ctx_clear(&C);
        return -1;
    }
    tally T = { 0, 0, 0 };
    double ta, tb;
    dyn_integrator_struct *I = C.I;
    int la = label_at(&T, &ta, I, bo, a), lb = label_at(&T, &tb, I, bo, b), found = 0;
    if (decided(la) && decided(lb) && la != lb)
    {
        bisect(pt, &T, I, bo, a, la, b, lb, bo->tol, bo->check);
        if (isnan(pt->t_lo)) pt->t_lo = ta;
        if (isnan(pt->t_hi)) pt->t_hi = tb;
        found = 1;
    }
    else
    {
        pt->label_lo = la;
        pt->label_hi = lb;
        pt->label_third = -1;
        pt->width = -1;
        pt->t_lo = ta;
        pt->t_hi = tb;
    }
    pt->nevals = T.nevals;
    ctx_clear(&C);
    return found;
}
