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
    if (!eval_sys(NULL, NULL, res->ret, sy, Xm, T0, dT, obs, arg, &res->nsteps, &res->tube_rad, &res->reason))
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
done:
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
