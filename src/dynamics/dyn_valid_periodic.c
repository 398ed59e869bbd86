/* Certified brake orbits by a 2-D Krawczyk test on the reversor equations:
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
    {
        arb_init(r->ret + i);
        arb_init(r->dg + i);
    }
    arb_init(r->box + 0); arb_init(r->box + 1);
    r->shift = 0;
    r->r = 0;
    r->tube_rad = 0;
    r->nsteps = 0;
}

void dyn_valid_periodic_result_clear(dyn_valid_periodic_result_t r)
{
    arb_clear(r->y0); arb_clear(r->x0); arb_clear(r->tau); arb_clear(r->T); arb_clear(r->E);
    for (int i = 0; i < 4; i++)
    {
        arb_clear(r->ret + i);
        arb_clear(r->dg + i);
    }
    arb_clear(r->box + 0); arb_clear(r->box + 1);
}

/* the two state components that vanish on the target fixed set */
static void kind_rows(int *i1, int *i2, dyn_valid_periodic_kind kind)
{
    *i1 = kind == DYN_VALID_BRAKE_MIRROR ? 1 : 2;
    *i2 = kind == DYN_VALID_BRAKE_MIRROR ? 2 : 3;
}

/* From the rest starts (x0 in the ball, y0, 0, 0): G and DG at the exact time
   T (dT = NULL) or over [T, T + dT] (then G is over the window too), S the
   state enclosure used (4 balls). */
static int eval_g(arb_ptr G, arb_ptr DG, arb_ptr S, const foilx_params_t p, const arb_t x0, const arb_t y0,
                  const arf_t T, const arf_t dT, dyn_valid_periodic_kind kind, const dyn_valid_opts_t o,
                  dyn_valid_observer obs, void *arg, long *nsteps, double *tube, const char **reason)
{
    const slong prec = o->prec;
    arb_struct s0[4], v0[4], X1[4], V1[4], Nw[4], Vw[4], f[4];
    model_arb_t M;
    int i1, i2, ok;
    kind_rows(&i1, &i2, kind);
    for (int i = 0; i < 4; i++)
    {
        arb_init(s0 + i); arb_init(v0 + i); arb_init(X1 + i); arb_init(V1 + i);
        arb_init(Nw + i); arb_init(Vw + i); arb_init(f + i);
    }
    arb_set(s0 + 0, x0);
    arb_set(s0 + 1, y0);
    arb_one(v0 + 0);
    const int win = dT != NULL && !arf_is_zero(dT);
    ok = dyn_valid_flow_tangent(X1, V1, Nw, Vw, p, s0, v0, T, dT, o, obs, arg, nsteps, tube, reason);
    if (ok)
    {
        arb_srcptr Sx = win ? Nw : X1, Vx = win ? Vw : V1;
        model_arb_init(M, p, prec);
        model_arb_rhs(f, M, Sx, prec);
        model_arb_clear(M);
        if (G != NULL)
        {
            arb_set(G + 0, Sx + i1);
            arb_set(G + 1, Sx + i2);
        }
        if (DG != NULL)
        {
            arb_set(DG + 0, Vx + i1);
            arb_set(DG + 1, f + i1);
            arb_set(DG + 2, Vx + i2);
            arb_set(DG + 3, f + i2);
        }
        if (S != NULL)
            for (int i = 0; i < 4; i++)
                arb_set(S + i, Sx + i);
    }
    for (int i = 0; i < 4; i++)
    {
        arb_clear(s0 + i); arb_clear(v0 + i); arb_clear(X1 + i); arb_clear(V1 + i);
        arb_clear(Nw + i); arb_clear(Vw + i); arb_clear(f + i);
    }
    return ok;
}

int dyn_valid_periodic_eval(arb_ptr G, arb_ptr DG, const foilx_params_t p, const arb_t x0, const arb_t y0,
                            const arf_t t, dyn_valid_periodic_kind kind, const dyn_valid_opts_t o,
                            const char **reason)
{
    return eval_g(G, DG, NULL, p, x0, y0, t, NULL, kind, o, NULL, NULL, NULL, NULL, reason);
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

int dyn_valid_periodic_prove(dyn_valid_periodic_result_t res, const foilx_params_t p, const arb_t y0,
                             double x_guess, double t_guess, dyn_valid_periodic_kind kind,
                             const dyn_valid_periodic_opts_t o, dyn_valid_observer obs, void *arg)
{
    const slong prec = o->v.prec;
    const dyn_valid_opts_struct *vo = &o->v;
    arb_struct G[2], DGm[4], DG[4], d[2], Kb[2], Z[2];
    arb_mat_t A, C, Mm;
    arf_t m[2], T0, dT;
    arb_t xb, t;
    model_arb_t M;
    int ok = 0;
    double g[2] = { x_guess, t_guess };
    res->proven = 0;
    res->reason = NULL;
    res->kind = kind;
    res->shift = 0;
    res->nsteps = 0;
    res->tube_rad = 0;
    arb_set(res->y0, y0);
    for (int i = 0; i < 2; i++)
    {
        arb_init(G + i); arb_init(d + i); arb_init(Kb + i); arb_init(Z + i);
        arf_init(m[i]);
    }
    for (int i = 0; i < 4; i++)
    {
        arb_init(DGm + i); arb_init(DG + i);
    }
    arb_mat_init(A, 2, 2); arb_mat_init(C, 2, 2); arb_mat_init(Mm, 2, 2);
    arf_init(T0); arf_init(dT);
    arb_init(xb); arb_init(t);
    model_arb_init(M, p, prec);
    if (!isfinite(x_guess) || !isfinite(t_guess) || !(t_guess > 0) || !arb_is_finite(y0)
        || (kind != DYN_VALID_BRAKE && kind != DYN_VALID_BRAKE_MIRROR))
    {
        res->reason = "invalid input (the guess must be finite with t > 0)";
        goto done;
    }
    arf_set_d(m[0], x_guess);
    arf_set_d(m[1], t_guess);
    /* Newton from the guess (a refinement, not part of the proof) */
    for (int it = 0;; it++)
    {
        arb_set_arf(xb, m[0]);
        if (!model_arb_box_in_domain(M, xb, y0, prec))
        {
            res->reason = "the start is not proven to lie outside the contact discs";
            goto done;
        }
        if (!eval_g(G, DGm, NULL, p, xb, y0, m[1], NULL, kind, vo, NULL, NULL, &res->nsteps, NULL, &res->reason))
            goto done;
        for (int i = 0; i < 4; i++)
            arb_set_arf(arb_mat_entry(A, i / 2, i % 2), arb_midref(DGm + i));
        if (!arb_mat_inv(C, A, prec))
        {
            res->reason = "singular derivative of the return equations at the guess";
            goto done;
        }
        for (int i = 0; i < 4; i++)
        {
            arb_ptr e = arb_mat_entry(C, i / 2, i % 2);
            mag_zero(arb_radref(e));   /* C is any exact matrix: its midpoint */
        }
        double dn = 0;
        int noise = 1;   /* the correction is below the width of G(m): Newton is done */
        for (int i = 0; i < 2; i++)
        {
            arb_dot(d + i, NULL, 0, arb_mat_entry(C, i, 0), 1, G, 1, 2, prec);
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
        for (int i = 0; i < 2; i++)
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
        if (arf_sgn(m[1]) <= 0)
        {
            res->reason = "Newton reached a non-positive return time";
            goto done;
        }
    }
    /* Krawczyk on boxes m +- r, r a power of two above 4 |C G(m)| */
    double r[2];
    for (int i = 0; i < 2; i++)
    {
        double sc = 1 + fabs(arf_get_d(m[i], ARF_RND_NEAR));
        r[i] = pow2_up(fmax(4 * ubd(d + i), ldexp(sc, -(int) prec + 16)));
    }
    for (;;)
    {
        double rel = fmax(r[0] / (1 + fabs(arf_get_d(m[0], ARF_RND_NEAR))),
                          r[1] / (1 + fabs(arf_get_d(m[1], ARF_RND_NEAR))));
        res->r = rel;
        if (rel > o->r_max)
        {
            res->reason = "Krawczyk inclusion failed for every box radius up to r_max";
            goto done;
        }
        for (int i = 0; i < 2; i++)
        {
            arb_set_arf(res->box + i, m[i]);
            mag_set_d(arb_radref(res->box + i), r[i]);   /* exact: a power of two */
            arb_zero(Z + i);
            mag_set_d(arb_radref(Z + i), r[i]);
        }
        arf_set_d(dT, r[1]);
        arf_sub(T0, m[1], dT, ARF_PREC_EXACT, ARF_RND_DOWN);
        arf_mul_2exp_si(dT, dT, 1);
        if (arf_sgn(T0) <= 0)
        {
            res->reason = "the time box reaches t <= 0";
            goto done;
        }
        if (!model_arb_box_in_domain(M, res->box + 0, y0, prec))
        {
            res->reason = "the start box is not proven to lie outside the contact discs";
            goto done;
        }
        if (!eval_g(NULL, DG, NULL, p, res->box + 0, y0, T0, dT, kind, vo, NULL, NULL, &res->nsteps, NULL,
                    &res->reason))
            goto done;
        if (o->mutate == 1)
        {
            /* TEST HOOK: a wrongly signed derivative */
            arb_neg(DG + 0, DG + 0);
            arb_neg(DG + 2, DG + 2);
        }
        for (int i = 0; i < 4; i++)
            arb_set(res->dg + i, DG + i);
        /* Mm = I - C DG */
        for (int i = 0; i < 2; i++)
            for (int j = 0; j < 2; j++)
            {
                arb_ptr e = arb_mat_entry(Mm, i, j);
                arb_mul(e, arb_mat_entry(C, i, 0), DG + j, prec);
                arb_addmul(e, arb_mat_entry(C, i, 1), DG + 2 + j, prec);
                arb_neg(e, e);
                if (i == j)
                    arb_add_ui(e, e, 1, prec);
            }
        int inside = 1;
        for (int i = 0; i < 2; i++)
        {
            arb_set_arf(Kb + i, m[i]);
            arb_sub(Kb + i, Kb + i, d + i, prec);
            arb_addmul(Kb + i, arb_mat_entry(Mm, i, 0), Z + 0, prec);
            arb_addmul(Kb + i, arb_mat_entry(Mm, i, 1), Z + 1, prec);
            if (!arb_contains_interior(res->box + i, Kb + i))
                inside = 0;
        }
        if (inside)
            break;
        r[0] *= 16;
        r[1] *= 16;
    }
    /* proven: the unique zero of G in the box lies in K */
    arb_intersection(res->x0, Kb + 0, res->box + 0, prec);
    arb_intersection(res->tau, Kb + 1, res->box + 1, prec);
    arb_mul_ui(res->T, res->tau, kind == DYN_VALID_BRAKE_MIRROR ? 4 : 2, prec);
    model_arb_eval(res->E, NULL, NULL, M, res->x0, y0, prec);
    /* the tube run: every start in x0, [0, sup tau], the window over tau */
    arb_get_lbound_arf(T0, res->tau, prec);
    arb_get_ubound_arf(dT, res->tau, prec);
    arf_sub(dT, dT, T0, prec, ARF_RND_UP);
    if (!eval_g(NULL, NULL, res->ret, p, res->x0, y0, T0, dT, kind, vo, obs, arg, &res->nsteps, &res->tube_rad,
                &res->reason))
    {
        res->reason = "the tube run failed after the proof (the proof stands; no tube)";
        goto done;
    }
    {
        int i1, i2;
        kind_rows(&i1, &i2, kind);
        if (!arb_contains_zero(res->ret + i1) || !arb_contains_zero(res->ret + i2))
        {
            res->reason = "internal inconsistency: the return state box misses the fixed set";
            goto done;
        }
    }
    res->proven = 1;
    ok = 1;
done:
    for (int i = 0; i < 2; i++)
    {
        arb_clear(G + i); arb_clear(d + i); arb_clear(Kb + i); arb_clear(Z + i);
        arf_clear(m[i]);
    }
    for (int i = 0; i < 4; i++)
    {
        arb_clear(DGm + i); arb_clear(DG + i);
    }
    arb_mat_clear(A); arb_mat_clear(C); arb_mat_clear(Mm);
    arf_clear(T0); arf_clear(dT);
    arb_clear(xb); arb_clear(t);
    model_arb_clear(M);
    return ok;
}
