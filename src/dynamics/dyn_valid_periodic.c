/* Certified brake orbits by a Krawczyk test on the reversor equations (2-D on
   a line y = y0, 3-D at a given energy, one routine for both):
   see dyn_valid_periodic.h and notes/validated.md. */
#include <math.h>
#include <string.h>
#include <arb_mat.h>
#include "dyn_valid_periodic.h"
#include "dyn_valid_c1.h"

const char *dyn_valid_periodic_kind_name(dyn_valid_periodic_kind k)
{
    return k == DYN_VALID_BRAKE_MIRROR ? "mirror" : "brake";
}

int dyn_valid_periodic_kind_from_name(dyn_valid_periodic_kind *k, const char *name)
{
    if (name == NULL)
        return -1;
    if (!strcmp(name, "brake"))
        *k = DYN_VALID_BRAKE;
    else if (!strcmp(name, "mirror"))
        *k = DYN_VALID_BRAKE_MIRROR;
    else
        return -1;
    return 0;
}

void dyn_valid_periodic_opts_init(dyn_valid_periodic_opts_t o)
{
    dyn_valid_opts_init(&o->v);
    o->v.method = DYN_VALID_LOHNER;
    o->newton_iters = 6;
    o->shift_tol = 1e-4;
    o->r_max = 1e-6;
    o->mutate = 0;
}

void dyn_valid_periodic_result_init(dyn_valid_periodic_result_t r)
{
    r->proven = 0;
    r->reason = NULL;
    r->kind = DYN_VALID_BRAKE;
    arb_init(r->y0); arb_init(r->x0); arb_init(r->tau); arb_init(r->T); arb_init(r->E);
    for (int i = 0; i < 4; i++)
        arb_init(r->ret + i);
    for (int i = 0; i < 9; i++)
        arb_init(r->dg + i);
    for (int i = 0; i < 3; i++)
        arb_init(r->box + i);
    r->dim = 2;
    r->shift = 0;
    r->r = 0;
    r->tube_rad = 0;
    r->nsteps = 0;
    r->least = 0;
    r->least_reason = NULL;
    r->least_t0 = r->least_t1 = 0;
}

void dyn_valid_periodic_result_clear(dyn_valid_periodic_result_t r)
{
    arb_clear(r->y0); arb_clear(r->x0); arb_clear(r->tau); arb_clear(r->T); arb_clear(r->E);
    for (int i = 0; i < 4; i++)
        arb_clear(r->ret + i);
    for (int i = 0; i < 9; i++)
        arb_clear(r->dg + i);
    for (int i = 0; i < 3; i++)
        arb_clear(r->box + i);
}

/* the two state components that vanish on the target fixed set */
static void kind_rows(int *i1, int *i2, dyn_valid_periodic_kind kind)
{
    *i1 = kind == DYN_VALID_BRAKE_MIRROR ? 1 : 2;
    *i2 = kind == DYN_VALID_BRAKE_MIRROR ? 2 : 3;
}

/* The system of one proof: n = 2, unknowns (x0, t) on the line y0; n = 3,
   unknowns (x0, y0, t) with the energy equation U(x0, y0) - E = 0. */
typedef struct
{
    const foilx_params_struct *p;
    dyn_valid_periodic_kind kind;
    int n;
    arb_srcptr y0;   /* n = 2 */
    arb_srcptr E;    /* n = 3 */
    const dyn_valid_opts_struct *o;
}
sys_struct;

/* From the rest starts (X[0], y0 or X[1], 0, 0) (balls): G (n balls) and DG
   (n x n, row-major) at the exact time T (dT = NULL) or over [T, T + dT]
   (then G is over the window too), S the state enclosure used (4 balls). One
   tangent run per space unknown (v0 = e_x, e_y); obs gets the first run. */
static int eval_sys(arb_ptr G, arb_ptr DG, arb_ptr S, const sys_struct *sy, arb_srcptr X, const arf_t T,
                    const arf_t dT, dyn_valid_observer obs, void *arg, long *nsteps, double *tube,
                    const char **reason)
{
    const slong prec = sy->o->prec;
    const int n = sy->n, ns = DG != NULL ? n - 1 : 1;
    arb_struct s0[4], v0[4], X1[4], V1[4], Nw[4], Vw[4], f[4], gr[2];
    arb_t U;
    model_arb_t M;
    int i1, i2, ok = 1;
    kind_rows(&i1, &i2, sy->kind);
    for (int i = 0; i < 4; i++)
    {
        arb_init(s0 + i); arb_init(v0 + i); arb_init(X1 + i); arb_init(V1 + i);
        arb_init(Nw + i); arb_init(Vw + i); arb_init(f + i);
    }
    arb_init(gr + 0); arb_init(gr + 1); arb_init(U);
    model_arb_init(M, sy->p, prec);
    arb_set(s0 + 0, X + 0);
    arb_set(s0 + 1, n == 3 ? X + 1 : sy->y0);
    const int win = dT != NULL && !arf_is_zero(dT);
    for (int j = 0; j < ns && ok; j++)
    {
        for (int i = 0; i < 4; i++)
            arb_set_ui(v0 + i, i == j);
        ok = dyn_valid_flow_tangent(X1, V1, Nw, Vw, sy->p, s0, v0, T, dT, sy->o, j == 0 ? obs : NULL, arg, nsteps,
                                    j == 0 ? tube : NULL, reason);
        if (!ok)
            break;
        arb_srcptr Sx = win ? Nw : X1, Vx = win ? Vw : V1;
        if (j == 0)
        {
            model_arb_rhs(f, M, Sx, prec);
            if (G != NULL)
            {
                arb_set(G + 0, Sx + i1);
                arb_set(G + 1, Sx + i2);
            }
            if (DG != NULL)
            {
                arb_set(DG + n - 1, f + i1);
                arb_set(DG + 2 * n - 1, f + i2);
            }
            if (S != NULL)
                for (int i = 0; i < 4; i++)
                    arb_set(S + i, Sx + i);
        }
        if (DG != NULL)
        {
            arb_set(DG + j, Vx + i1);
            arb_set(DG + n + j, Vx + i2);
        }
    }
    if (ok && n == 3 && (G != NULL || DG != NULL))
    {
        /* the energy row: U(x0, y0) - E, gradient (U_x, U_y, 0) */
        model_arb_eval(U, gr, NULL, M, X + 0, X + 1, prec);
        if (G != NULL)
            arb_sub(G + 2, U, sy->E, prec);
        if (DG != NULL)
        {
            arb_set(DG + 6, gr + 0);
            arb_set(DG + 7, gr + 1);
            arb_zero(DG + 8);
        }
    }
    for (int i = 0; i < 4; i++)
    {
        arb_clear(s0 + i); arb_clear(v0 + i); arb_clear(X1 + i); arb_clear(V1 + i);
        arb_clear(Nw + i); arb_clear(Vw + i); arb_clear(f + i);
    }
    arb_clear(gr + 0); arb_clear(gr + 1); arb_clear(U);
    model_arb_clear(M);
    return ok;
}

int dyn_valid_periodic_eval(arb_ptr G, arb_ptr DG, const foilx_params_t p, const arb_t x0, const arb_t y0,
                            const arf_t t, dyn_valid_periodic_kind kind, const dyn_valid_opts_t o,
                            const char **reason)
{
    sys_struct sy = { p, kind, 2, y0, NULL, o };
    return eval_sys(G, DG, NULL, &sy, x0, t, NULL, NULL, NULL, NULL, NULL, reason);
}

int dyn_valid_periodic_eval_energy(arb_ptr G, arb_ptr DG, const foilx_params_t p, const arb_t x0, const arb_t y0,
                                   const arb_t E, const arf_t t, dyn_valid_periodic_kind kind,
                                   const dyn_valid_opts_t o, const char **reason)
{
    sys_struct sy = { p, kind, 3, NULL, E, o };
    arb_struct X[2];
    X[0] = *x0;   /* shallow copies, read only */
    X[1] = *y0;
    return eval_sys(G, DG, NULL, &sy, X, t, NULL, NULL, NULL, NULL, NULL, reason);
}

static double ubd(const arb_t x)
{
    arf_t u;
    arf_init(u);
    arb_get_abs_ubound_arf(u, x, 53);
    double d = arf_get_d(u, ARF_RND_UP);
    arf_clear(u);
    return d;
}

/* the smallest power of two >= r */
static double pow2_up(double r)
{
    int e;
    double f = frexp(r, &e);
    return f == 0.5 ? r : ldexp(1.0, e);
}

/* ---- the least period (notes/validated.md, "Least period") ---------------- */

/* The tube's steps in order: the enclosure N (4 balls) of every solution from
   the start box over [t0, t1], and P (2 balls), the momentum over [t0, t1]
   tightened by the mean value form at both ends: for t in [t0, t1],
   p(t) = p(t0) + (t - t0) p'(xi) = p(t1) - (t1 - t) p'(xi'), p' in F(N), so
   P = N_p ∩ (p(t0) + [0, h] F) ∩ (p(t1) - [0, h] F) (p(t0) = 0 at the rest
   start, else the previous step's end state). Forwarded to the caller's
   observer. */
typedef struct
{
    arb_ptr N;        /* 4 * len balls */
    arb_ptr P;        /* 2 * len balls */
    double *t1;       /* the steps' end times (for output only) */
    long len, cap;
    arb_struct p0[2]; /* the momentum at the current step's start */
    const model_arb_struct *M;
    slong prec;
    dyn_valid_observer obs;
    void *arg;
}
tube_rec_struct;

static void tube_rec_init(tube_rec_struct *tr, const model_arb_struct *M, slong prec, dyn_valid_observer obs,
                          void *arg)
{
    tr->N = tr->P = NULL;
    tr->t1 = NULL;
    tr->len = tr->cap = 0;
    arb_init(tr->p0 + 0);   /* 0: the rest start */
    arb_init(tr->p0 + 1);
    tr->M = M;
    tr->prec = prec;
    tr->obs = obs;
    tr->arg = arg;
}

static int tube_rec_obs(void *arg, const arb_t t0, const arb_t t1, arb_srcptr B, arb_srcptr s1)
{
    tube_rec_struct *tr = arg;
    const slong prec = tr->prec;
    if (tr->len == tr->cap)
    {
        long nc = tr->cap ? 2 * tr->cap : 64;
        /* flint_realloc aborts on failure */
        tr->N = flint_realloc(tr->N, 4 * nc * sizeof(arb_struct));
        tr->P = flint_realloc(tr->P, 2 * nc * sizeof(arb_struct));
        tr->t1 = flint_realloc(tr->t1, nc * sizeof(double));
        for (long i = 4 * tr->cap; i < 4 * nc; i++)
            arb_init(tr->N + i);
        for (long i = 2 * tr->cap; i < 2 * nc; i++)
            arb_init(tr->P + i);
        tr->cap = nc;
    }
    arb_ptr N = tr->N + 4 * tr->len, P = tr->P + 2 * tr->len;
    arb_struct f[4];
    arb_t h, a, b;
    for (int i = 0; i < 4; i++)
        arb_init(f + i);
    arb_init(h); arb_init(a); arb_init(b);
    for (int i = 0; i < 4; i++)
        arb_set(N + i, B + i);
    model_arb_rhs(f, tr->M, B, prec);
    arb_sub(h, t1, t0, prec);
    arb_union(h, h, a, prec);   /* [0, h] (a = 0) */
    for (int i = 0; i < 2; i++)
    {
        arb_mul(a, h, f + 2 + i, prec);
        arb_add(b, tr->p0 + i, a, prec);
        arb_sub(a, s1 + 2 + i, a, prec);
        arb_set(P + i, B + 2 + i);
        /* each is an enclosure of p over the step; keep the narrower intersection */
        if (arb_is_finite(a) && arb_overlaps(P + i, a))
            arb_intersection(P + i, P + i, a, prec);
        if (arb_is_finite(b) && arb_overlaps(P + i, b))
            arb_intersection(P + i, P + i, b, prec);
        arb_set(tr->p0 + i, s1 + 2 + i);
    }
    for (int i = 0; i < 4; i++)
        arb_clear(f + i);
    arb_clear(h); arb_clear(a); arb_clear(b);
    tr->t1[tr->len] = arf_get_d(arb_midref(t1), ARF_RND_NEAR);
    tr->len++;
    return tr->obs != NULL ? tr->obs(tr->arg, t0, t1, B, s1) : 0;
}

static void tube_rec_clear(tube_rec_struct *tr)
{
    for (long i = 0; i < 4 * tr->cap; i++)
        arb_clear(tr->N + i);
    for (long i = 0; i < 2 * tr->cap; i++)
        arb_clear(tr->P + i);
    flint_free(tr->N);
    flint_free(tr->P);
    flint_free(tr->t1);
    arb_clear(tr->p0 + 0);
    arb_clear(tr->p0 + 1);
}

/* some of the two balls excludes 0 */
static int some_excludes_zero(arb_srcptr b)
{
    return !arb_contains_zero(b + 0) || !arb_contains_zero(b + 1);
}

/* some component of p' = -grad U over the box excludes 0 (the mean value
   form: p_i(t) - p_i(s) = (t - s) p_i'(xi) with xi between s and t) */
static int dp_excludes_zero(const model_arb_t M, arb_srcptr box, slong prec)
{
    arb_struct f[4];
    for (int i = 0; i < 4; i++)
        arb_init(f + i);
    model_arb_rhs(f, M, box, prec);
    int ok = arb_is_finite(f + 2) && arb_is_finite(f + 3) && some_excludes_zero(f + 2);
    for (int i = 0; i < 4; i++)
        arb_clear(f + i);
    return ok;
}

/* res->least from the recorded tube on [0, sup tau] (steps contiguous from
   t = 0; tau* in res->tau, its window is the tube's last steps). The proof
   obligation: p(t) != 0 for t in (0, tau*) (brake; p(tau*) = 0) or in
   (0, tau*] (mirror), for the solution from every start in the box:
   - prefix steps 0..a: p(0) = 0 and p' over their union excludes 0 in one
     component, so p(t) = t p'(xi) != 0 on (0, t1_a];
   - brake, suffix steps b..last: p(tau*) = 0 and p' over their union
     excludes 0 in one component, so p(t) = (t - tau*) p'(xi) != 0 on
     [t0_b, tau*) (tau* <= t1_last = sup tau);
   - every other step: some component of p's step enclosure P excludes 0.
   Then least is 1 by the reversor argument (and y0 != 0 for mirror). */
static void least_check(dyn_valid_periodic_result_t res, const tube_rec_struct *tr, const model_arb_t M,
                        dyn_valid_periodic_kind kind, int mutate, slong prec)
{
    const long n = tr->len;
    arb_struct U[4];
    long a = -1, b = n;
    res->least = 0;
    res->least_reason = NULL;
    if (n < 1)
    {
        res->least_reason = "the tube has no steps";
        return;
    }
    if (kind == DYN_VALID_BRAKE_MIRROR && arb_contains_zero(res->y0))
    {
        res->least_reason = "y0 is not proven non-zero (the mirror image of the start may be the start)";
        return;
    }
    if (mutate == 2 && n >= 3)
    {
        /* TEST HOOK: a fake extra zero of p in the middle of the tube */
        arb_ptr m = tr->P + 2 * (n / 2);
        for (int i = 0; i < 2; i++)
            arb_add_error_arf(m + i, arb_midref(m + i));   /* radius >= |mid|: contains 0 */
    }
    for (int i = 0; i < 4; i++)
        arb_init(U + i);
    /* the prefix: the longest run of steps from t = 0 whose union passes */
    for (long k = 0; k < n; k++)
    {
        for (int i = 0; i < 4; i++)
            if (k == 0)
                arb_set(U + i, tr->N + i);
            else
                arb_union(U + i, U + i, tr->N + 4 * k + i, prec);
        if (!dp_excludes_zero(M, U, prec))
            break;
        a = k;
    }
    if (a < 0)
    {
        res->least_reason = "p' over the first step's enclosure does not exclude 0 (no mean value bound at t = 0)";
        goto done;
    }
    /* the suffix (brake: p(tau*) = 0), from the last step backwards */
    if (kind == DYN_VALID_BRAKE)
        for (long k = n - 1; k > a; k--)
        {
            for (int i = 0; i < 4; i++)
                if (k == n - 1)
                    arb_set(U + i, tr->N + 4 * k + i);
                else
                    arb_union(U + i, U + i, tr->N + 4 * k + i, prec);
            if (!dp_excludes_zero(M, U, prec))
                break;
            b = k;
        }
    if (kind == DYN_VALID_BRAKE && b == n)
    {
        res->least_reason = "p' over the last step's enclosure does not exclude 0 (no mean value bound at tau)";
        goto done;
    }
    for (long k = a + 1; k < b; k++)
        if (!some_excludes_zero(tr->P + 2 * k))
        {
            res->least_reason = kind == DYN_VALID_BRAKE
                ? "a step enclosure of p contains 0 inside (0, tau): p != 0 not proven (a shorter period not excluded)"
                : "a step enclosure of p contains 0 inside (0, tau]: p != 0 not proven (a shorter period not excluded)";
            goto done;
        }
    res->least = 1;
    res->least_t0 = tr->t1[a];
    res->least_t1 = b < n ? (b > 0 ? tr->t1[b - 1] : 0) : tr->t1[n - 1];
done:
    for (int i = 0; i < 4; i++)
        arb_clear(U + i);
}

/* The n-dimensional proof (n = 2 or 3; the last unknown is the time), from
   the guess g[n]: Newton refinement, then Krawczyk on growing boxes, then
   the tube run. */
static int prove_n(dyn_valid_periodic_result_t res, const sys_struct *sy, const double *g,
                   const dyn_valid_periodic_opts_t o, dyn_valid_observer obs, void *arg)
{
    const slong prec = o->v.prec;
    const int n = sy->n, nt = n - 1;
    arb_struct G[3], DG[9], d[3], Kb[3], Z[3], Xm[3];
    arb_mat_t A, C, Mm;
    arf_t m[3], T0, dT;
    model_arb_t M;
    int ok = 0;
    res->proven = 0;
    res->reason = NULL;
    res->kind = sy->kind;
    res->dim = n;
    res->shift = 0;
    res->nsteps = 0;
    res->tube_rad = 0;
    res->least = 0;
    res->least_reason = "the period is not proven";
    res->least_t0 = res->least_t1 = 0;
    tube_rec_struct tr;
    for (int i = 0; i < 3; i++)
    {
        arb_init(G + i); arb_init(d + i); arb_init(Kb + i); arb_init(Z + i); arb_init(Xm + i);
        arf_init(m[i]);
    }
    for (int i = 0; i < 9; i++)
        arb_init(DG + i);
    arb_mat_init(A, n, n); arb_mat_init(C, n, n); arb_mat_init(Mm, n, n);
    arf_init(T0); arf_init(dT);
    model_arb_init(M, sy->p, prec);
    tube_rec_init(&tr, M, prec, obs, arg);
    for (int i = 0; i < n; i++)
        if (!isfinite(g[i]))
        {
            res->reason = "invalid input (the guess must be finite with t > 0)";
            goto done;
        }
    if (!(g[nt] > 0) || (sy->kind != DYN_VALID_BRAKE && sy->kind != DYN_VALID_BRAKE_MIRROR)
        || (n == 2 ? !arb_is_finite(sy->y0) : !arb_is_finite(sy->E)))
    {
        res->reason = "invalid input (the guess must be finite with t > 0)";
        goto done;
    }
    for (int i = 0; i < n; i++)
        arf_set_d(m[i], g[i]);
    /* Newton from the guess (a refinement, not part of the proof) */
    for (int it = 0;; it++)
    {
        for (int i = 0; i < nt; i++)
            arb_set_arf(Xm + i, m[i]);
        if (!model_arb_box_in_domain(M, Xm + 0, n == 3 ? Xm + 1 : sy->y0, prec))
        {
            res->reason = "the start is not proven to lie outside the contact discs";
            goto done;
        }
        if (!eval_sys(G, DG, NULL, sy, Xm, m[nt], NULL, NULL, NULL, &res->nsteps, NULL, &res->reason))
            goto done;
        for (int i = 0; i < n * n; i++)
            arb_set_arf(arb_mat_entry(A, i / n, i % n), arb_midref(DG + i));
        if (!arb_mat_inv(C, A, prec))
        {
            res->reason = "singular derivative of the return equations at the guess";
            goto done;
        }
        for (int i = 0; i < n * n; i++)
            mag_zero(arb_radref(arb_mat_entry(C, i / n, i % n)));   /* C is any exact matrix: its midpoint */
        double dn = 0;
        int noise = 1;   /* the correction is below the width of G(m): Newton is done */
        for (int i = 0; i < n; i++)
        {
            arb_dot(d + i, NULL, 0, arb_mat_entry(C, i, 0), 1, G, 1, n, prec);
            dn = fmax(dn, ubd(d + i) / (1 + fabs(arf_get_d(m[i], ARF_RND_NEAR))));
            if (arf_cmpabs_mag(arb_midref(d + i), arb_radref(d + i)) > 0)
                noise = 0;
        }
        if (!isfinite(dn))
        {
            res->reason = "Newton correction not finite";
            goto done;
        }
        if (it >= o->newton_iters || noise || dn < ldexp(1.0, -(int) prec + 12))
            break;
        for (int i = 0; i < n; i++)
        {
            arf_sub(m[i], m[i], arb_midref(d + i), prec, ARF_RND_NEAR);
            double sh = fabs(arf_get_d(m[i], ARF_RND_NEAR) - g[i]) / (1 + fabs(g[i]));
            res->shift = fmax(res->shift, sh);
        }
        if (res->shift > o->shift_tol)
        {
            res->reason = "Newton moved the guess by more than shift_tol: no orbit of this kind near the guess";
            goto done;
        }
        if (arf_sgn(m[nt]) <= 0)
        {
            res->reason = "Newton reached a non-positive return time";
            goto done;
        }
    }
    /* Krawczyk on boxes m +- r, r a power of two above 4 |C G(m)| */
    double r[3];
    for (int i = 0; i < n; i++)
    {
        double sc = 1 + fabs(arf_get_d(m[i], ARF_RND_NEAR));
        r[i] = pow2_up(fmax(4 * ubd(d + i), ldexp(sc, -(int) prec + 16)));
    }
    for (;;)
    {
        double rel = 0;
        for (int i = 0; i < n; i++)
            rel = fmax(rel, r[i] / (1 + fabs(arf_get_d(m[i], ARF_RND_NEAR))));
        res->r = rel;
        if (rel > o->r_max)
        {
            res->reason = "Krawczyk inclusion failed for every box radius up to r_max";
            goto done;
        }
        for (int i = 0; i < n; i++)
        {
            arb_set_arf(res->box + i, m[i]);
            mag_set_d(arb_radref(res->box + i), r[i]);   /* exact: a power of two */
            arb_zero(Z + i);
            mag_set_d(arb_radref(Z + i), r[i]);
        }
        arf_set_d(dT, r[nt]);
        arf_sub(T0, m[nt], dT, ARF_PREC_EXACT, ARF_RND_DOWN);
        arf_mul_2exp_si(dT, dT, 1);
        if (arf_sgn(T0) <= 0)
        {
            res->reason = "the time box reaches t <= 0";
            goto done;
        }
        if (!model_arb_box_in_domain(M, res->box + 0, n == 3 ? res->box + 1 : sy->y0, prec))
        {
            res->reason = "the start box is not proven to lie outside the contact discs";
            goto done;
        }
        if (!eval_sys(NULL, DG, NULL, sy, res->box, T0, dT, NULL, NULL, &res->nsteps, NULL, &res->reason))
            goto done;
        if (o->mutate == 1)
        {
            /* TEST HOOK: a wrongly signed derivative */
            arb_neg(DG + 0, DG + 0);
            arb_neg(DG + n, DG + n);
        }
        for (int i = 0; i < n * n; i++)
            arb_set(res->dg + i, DG + i);
        /* Mm = I - C DG */
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
            {
                arb_ptr e = arb_mat_entry(Mm, i, j);
                arb_zero(e);
                for (int k = 0; k < n; k++)
                    arb_addmul(e, arb_mat_entry(C, i, k), DG + k * n + j, prec);
                arb_neg(e, e);
                if (i == j)
                    arb_add_ui(e, e, 1, prec);
            }
        int inside = 1;
        for (int i = 0; i < n; i++)
        {
            arb_set_arf(Kb + i, m[i]);
            arb_sub(Kb + i, Kb + i, d + i, prec);
            for (int j = 0; j < n; j++)
                arb_addmul(Kb + i, arb_mat_entry(Mm, i, j), Z + j, prec);
            if (!arb_contains_interior(res->box + i, Kb + i))
                inside = 0;
        }
        if (inside)
            break;
        for (int i = 0; i < n; i++)
            r[i] *= 16;
    }
    /* proven: the unique zero of G in the box lies in K */
    arb_intersection(res->x0, Kb + 0, res->box + 0, prec);
    if (n == 3)
        arb_intersection(res->y0, Kb + 1, res->box + 1, prec);
    arb_intersection(res->tau, Kb + nt, res->box + nt, prec);
    arb_mul_ui(res->T, res->tau, sy->kind == DYN_VALID_BRAKE_MIRROR ? 4 : 2, prec);
    model_arb_eval(res->E, NULL, NULL, M, res->x0, res->y0, prec);
    if (n == 3)
    {
        /* the energy is the given one; U over the start box must contain it */
        if (!arb_contains(res->E, sy->E))
        {
            res->reason = "internal inconsistency: U over the start box misses the given energy";
            goto done;
        }
        arb_set(res->E, sy->E);
    }
    /* the tube run: every start in the (x0, y0) box, [0, sup tau], the window over tau */
    arb_get_lbound_arf(T0, res->tau, prec);
    arb_get_ubound_arf(dT, res->tau, prec);
    arf_sub(dT, dT, T0, prec, ARF_RND_UP);
    arb_set(Xm + 0, res->x0);
    arb_set(Xm + 1, res->y0);
    if (!eval_sys(NULL, NULL, res->ret, sy, Xm, T0, dT, tube_rec_obs, &tr, &res->nsteps, &res->tube_rad,
                  &res->reason))
    {
        res->reason = "the tube run failed after the proof (the proof stands; no tube)";
        goto done;
    }
    {
        int i1, i2;
        kind_rows(&i1, &i2, sy->kind);
        if (!arb_contains_zero(res->ret + i1) || !arb_contains_zero(res->ret + i2))
        {
            res->reason = "internal inconsistency: the return state box misses the fixed set";
            goto done;
        }
    }
    res->proven = 1;
    ok = 1;
    least_check(res, &tr, M, sy->kind, o->mutate, prec);
done:
    tube_rec_clear(&tr);
    for (int i = 0; i < 3; i++)
    {
        arb_clear(G + i); arb_clear(d + i); arb_clear(Kb + i); arb_clear(Z + i); arb_clear(Xm + i);
        arf_clear(m[i]);
    }
    for (int i = 0; i < 9; i++)
        arb_clear(DG + i);
    arb_mat_clear(A); arb_mat_clear(C); arb_mat_clear(Mm);
    arf_clear(T0); arf_clear(dT);
    model_arb_clear(M);
    return ok;
}

int dyn_valid_periodic_prove(dyn_valid_periodic_result_t res, const foilx_params_t p, const arb_t y0,
                             double x_guess, double t_guess, dyn_valid_periodic_kind kind,
                             const dyn_valid_periodic_opts_t o, dyn_valid_observer obs, void *arg)
{
    sys_struct sy = { p, kind, 2, y0, NULL, &o->v };
    const double g[2] = { x_guess, t_guess };
    arb_set(res->y0, y0);
    return prove_n(res, &sy, g, o, obs, arg);
}

int dyn_valid_periodic_prove_energy(dyn_valid_periodic_result_t res, const foilx_params_t p, const arb_t E,
                                    double x_guess, double y_guess, double t_guess, dyn_valid_periodic_kind kind,
                                    const dyn_valid_periodic_opts_t o, dyn_valid_observer obs, void *arg)
{
    sys_struct sy = { p, kind, 3, NULL, E, &o->v };
    const double g[3] = { x_guess, y_guess, t_guess };
    arb_indeterminate(res->y0);
    return prove_n(res, &sy, g, o, obs, arg);
}
