#include <math.h>
#include "dyn_early.h"

/* (1.4) in polar coordinates (d, phi) around source k, with its radial
   derivative by the chain rule, in balls: with c = cos(phi),
     k = 0 (left,  z = -a + d e^{i phi}): D1 = d^2, D2 = d^2 - 4ad c + 4a^2, r^2 - a^2 = d^2 - 2ad c;
     k = 1 (right, z =  a + d e^{i phi}): D2 = d^2, D1 = d^2 + 4ad c + 4a^2, r^2 - a^2 = d^2 + 2ad c;
   U = (rho/4pi) (q1^2 log(1 - R^2/D1) + q2^2 log(1 - R^2/D2) + q1 q2 log(1 + N/(D1 D2))),
   N = R^4 - 2R^2 (r^2 - a^2);  d/dd log(1 - R^2/D) = R^2 D' / (D (D - R^2)),
   d/dd log(1 + N/Q) = (N' Q - N Q') / (Q (Q + N)). Written in terms of d and
   c, no x-y box is formed, so the balls stay tight near the contact circle. */
static void polar_U(arb_t U, arb_t dU, const model_arb_t A, int k, const arb_t d, const arb_t c, slong prec)
{
    arb_t R2, D1, D2, D1p, D2p, w, wp, N, Np, Q, Qp, t, u, L;
    arb_init(R2); arb_init(D1); arb_init(D2); arb_init(D1p); arb_init(D2p); arb_init(w);
    arb_init(wp); arb_init(N); arb_init(Np); arb_init(Q); arb_init(Qp); arb_init(t); arb_init(u); arb_init(L);
    arb_sqr(R2, A->R, prec);
    /* the squared distance to the other source and r^2 - a^2 (= w) */
    arb_t *Dk = k == 0 ? &D1 : &D2, *Do = k == 0 ? &D2 : &D1, *Dkp = k == 0 ? &D1p : &D2p, *Dop = k == 0 ? &D2p : &D1p;
    double sg = k == 0 ? -1 : 1;
    arb_sqr(*Dk, d, prec);
    arb_mul_2exp_si(*Dkp, d, 1);
    arb_mul(t, A->a, d, prec);
    arb_mul(t, t, c, prec);                   /* a d c */
    arb_sqr(u, A->a, prec);                   /* a^2 */
    arb_mul_2exp_si(*Do, t, 2);
    if (sg < 0) arb_neg(*Do, *Do);
    arb_add(*Do, *Do, *Dk, prec);
    arb_addmul_si(*Do, u, 4, prec);           /* d^2 -+ 4adc + 4a^2 */
    arb_mul(*Dop, A->a, c, prec);
    arb_mul_2exp_si(*Dop, *Dop, 2);
    if (sg < 0) arb_neg(*Dop, *Dop);
    arb_add(*Dop, *Dop, *Dkp, prec);          /* 2d -+ 4ac */
    arb_mul_2exp_si(w, t, 1);
    if (sg < 0) arb_neg(w, w);
    arb_add(w, w, *Dk, prec);                 /* d^2 -+ 2adc */
    arb_mul(wp, A->a, c, prec);
    arb_mul_2exp_si(wp, wp, 1);
    if (sg < 0) arb_neg(wp, wp);
    arb_add(wp, wp, *Dkp, prec);              /* 2d -+ 2ac */
    /* N = R^4 - 2R^2 w, N' = -2R^2 w'; Q = D1 D2, Q' = D1' D2 + D1 D2' */
    arb_sqr(N, R2, prec);
    arb_mul(t, R2, w, prec);
    arb_submul_si(N, t, 2, prec);
    arb_mul(Np, R2, wp, prec);
    arb_mul_si(Np, Np, -2, prec);
    arb_mul(Q, D1, D2, prec);
    arb_mul(Qp, D1p, D2, prec);
    arb_addmul(Qp, D1, D2p, prec);
    arb_zero(U);
    arb_zero(dU);
    const arb_srcptr qq[2] = { A->q1, A->q2 };
    arb_t *DD[2] = { &D1, &D2 }, *DP[2] = { &D1p, &D2p };
    for (int j = 0; j < 2; j++)
    {
        arb_t q2;
        arb_init(q2);
        arb_sqr(q2, qq[j], prec);
        arb_div(t, R2, *DD[j], prec);
        arb_sub_si(t, t, 1, prec);
        arb_neg(t, t);                        /* 1 - R^2/D */
        arb_log(L, t, prec);
        arb_addmul(U, q2, L, prec);
        arb_sub(t, *DD[j], R2, prec);
        arb_mul(t, t, *DD[j], prec);
        arb_mul(u, R2, *DP[j], prec);
        arb_div(u, u, t, prec);
        arb_addmul(dU, q2, u, prec);
        arb_clear(q2);
    }
    arb_mul(t, A->q1, A->q2, prec);
    arb_div(u, N, Q, prec);
    arb_add_si(u, u, 1, prec);
    arb_log(L, u, prec);
    arb_addmul(U, t, L, prec);
    arb_mul(u, Np, Q, prec);
    arb_submul(u, N, Qp, prec);
    arb_add(L, Q, N, prec);
    arb_mul(L, L, Q, prec);
    arb_div(u, u, L, prec);
    arb_addmul(dU, t, u, prec);
    arb_mul(U, U, A->c, prec);
    arb_mul(dU, dU, A->c, prec);
    arb_clear(R2); arb_clear(D1); arb_clear(D2); arb_clear(D1p); arb_clear(D2p); arb_clear(w);
    arb_clear(wp); arb_clear(N); arb_clear(Np); arb_clear(Q); arb_clear(Qp); arb_clear(t); arb_clear(u); arb_clear(L);
}

/* F > 0 on the polar box d in [d0, d1], phi in [f0, f1] around source k? */
static int box_ok(const model_arb_t A, int k, double d0, double d1, double f0, double f1,
                  const arb_t Emax, slong prec, int depth, long *count)
{
    arb_t d, f, c, U, dU, F, t;
    int ok;
    arb_init(d); arb_init(f); arb_init(c); arb_init(U); arb_init(dU); arb_init(F); arb_init(t);
    /* balls containing [d0, d1] and [f0, f1] exactly */
    arb_set_d(d, d0); arb_set_d(t, d1); arb_union(d, d, t, prec);
    arb_set_d(f, f0); arb_set_d(t, f1); arb_union(f, f, t, prec);
    arb_cos(c, f, prec);
    (*count)++;
    polar_U(U, dU, A, k, d, c, prec);
    /* F = d dU/dd - 2 (Emax - U) */
    arb_mul(F, d, dU, prec);
    arb_sub(t, Emax, U, prec);
    arb_mul_2exp_si(t, t, 1);
    arb_sub(F, F, t, prec);
    ok = arb_is_positive(F);
    arb_clear(d); arb_clear(f); arb_clear(c); arb_clear(U); arb_clear(dU); arb_clear(F); arb_clear(t);
    if (ok)
        return 1;
    if (depth == 0)
        return 0;
    double dm = 0.5 * (d0 + d1), fm = 0.5 * (f0 + f1);
    return box_ok(A, k, d0, dm, f0, fm, Emax, prec, depth - 1, count)
        && box_ok(A, k, dm, d1, f0, fm, Emax, prec, depth - 1, count)
        && box_ok(A, k, d0, dm, fm, f1, Emax, prec, depth - 1, count)
        && box_ok(A, k, dm, d1, fm, f1, Emax, prec, depth - 1, count);
}

/* Exported for the tests: U and dU/dd at the point (d, phi) around k, midpoints. */
void dyn_early_polar_d(double *U, double *dU, const foilx_params_t p, int k, double d, double phi)
{
    model_arb_t A;
    arb_t db, cb, u, du;
    model_arb_init(A, p, 128);
    arb_init(db); arb_init(cb); arb_init(u); arb_init(du);
    arb_set_d(db, d);
    arb_set_d(cb, phi);
    arb_cos(cb, cb, 128);
    polar_U(u, du, A, k, db, cb, 128);
    *U = arf_get_d(arb_midref(u), ARF_RND_NEAR);
    *dU = arf_get_d(arb_midref(du), ARF_RND_NEAR);
    arb_clear(db); arb_clear(cb); arb_clear(u); arb_clear(du);
    model_arb_clear(A);
}

int dyn_early_certify(dyn_early_t e, const foilx_params_t p, double E_max, double gap, slong prec)
{
    model_arb_t A;
    model_d_t M;
    arb_t Emax;
    int n = 0;
    model_arb_init(A, p, prec);
    model_d_init(M, p);
    arb_init(Emax);
    arb_set_d(Emax, E_max);
    e->E_max = E_max;
    e->gap = gap;
    e->boxes = 0;
    double R = M->R;
    /* inner radius: R (1 + gap) rounded up, so the annulus starts outside */
    double din = nextafter(R * (1 + gap), INFINITY);
    for (int k = 0; k < 2; k++)
    {
        e->ok[k] = 0;
        e->w[k] = 0;
        /* y -> -y symmetry of U: the upper half (phi in [0, pi]) suffices. */
        for (double w = 0.5 * R; w >= R / 32 && !e->ok[k]; w *= 0.5)
        {
            int all = 1;
            /* radial pieces geometric in d - R */
            double lo = din;
            while (all && lo < R + w)
            {
                double hi = fmin(R + w, R + 2 * (lo - R));
                for (int j = 0; j < 64 && all; j++)
                    all = box_ok(A, k, lo, hi, M_PI * j / 64, M_PI * (j + 1) / 64, Emax, prec, 4, &e->boxes);
                lo = hi;
            }
            if (all)
            {
                e->ok[k] = 1;
                e->w[k] = w;
            }
        }
        n += e->ok[k];
    }
    arb_clear(Emax);
    model_arb_clear(A);
    return n;
}

int dyn_early_decided(double *t_bound, const dyn_early_t e, const model_d_t M, double E,
                      double t, const double *s)
{
    if (!(E <= e->E_max))
        return -1;
    for (int k = 0; k < 2; k++)
    {
        if (!e->ok[k])
            continue;
        double sx = s[0] + (k == 0 ? M->a : -M->a), sy = s[1];
        double d = hypot(sx, sy);
        /* strictly inside the proven annulus, with a margin for rounding */
        if (!(d > M->R * (1 + e->gap) && d < M->R + e->w[k] * (1 - 1e-12)))
            continue;
        double dd = (sx * s[2] + sy * s[3]) / (d * M->mu);
        if (dd < 0)
        {
            *t_bound = t + (d - M->R * (1 + e->gap)) / -dd;
            return k;
        }
    }
    return -1;
}

void dyn_early_params(foilx_params_t p, const model_d_t M)
{
    const double v[6] = { M->a, M->q1, M->q2, M->R, M->rho, M->m };
    fmpq *dst[6];
    arf_t t;
    foilx_params_init(p);
    dst[0] = p->a; dst[1] = p->q1; dst[2] = p->q2; dst[3] = p->R; dst[4] = p->rho; dst[5] = p->m;
    arf_init(t);
    for (int k = 0; k < 6; k++)
    {
        arf_set_d(t, v[k]);
        arf_get_fmpq(dst[k], t);
    }
    arf_clear(t);
}
