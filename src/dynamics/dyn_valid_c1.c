/* Dual-number (value + 4 partials) version of the series recurrence of
   dyn_valid.c (taylor_core): the same intermediates, every product
   differentiated by Leibniz' rule, every reciprocal through Z iZ = 1, so
   Z (iZ)_d = -Z_d iZ. See dyn_valid_c1.h. */
#include <stdlib.h>
#include "dyn_valid_c1.h"

enum { Q_U1, Q_U2, Q_YY, Q_D1, Q_D2, Q_W, Q_E1, Q_E2, Q_ID1, Q_ID2, Q_IE1, Q_IE2, Q_IW,
       Q_B1, Q_B2, Q_SG, Q_X, Q_Y, Q_PX, Q_PY, Q_NUM };

#define ND 5  /* value and 4 partials */

struct dyn_valid_c1_struct
{
    const model_arb_struct *M;
    arb_t a2, R2, W0, mR2x2, q1s, q1sum, q2s, q2sum, q1q2, G, c2, t, g;
    slong Kmax, L, prec;
    arb_ptr v;  /* Q_NUM * ND * L */
};

#define SS(C, q, d) ((C)->v + ((q) * ND + (d)) * (C)->L)

dyn_valid_c1_ptr dyn_valid_c1_new(const model_arb_t M, slong Kmax, slong prec)
{
    dyn_valid_c1_ptr C = malloc(sizeof *C);
    if (C == NULL)
        return NULL;
    C->M = M;
    C->Kmax = Kmax;
    C->L = Kmax + 2;
    C->prec = prec;
    arb_init(C->a2); arb_init(C->R2); arb_init(C->W0); arb_init(C->mR2x2);
    arb_init(C->q1s); arb_init(C->q1sum); arb_init(C->q2s); arb_init(C->q2sum);
    arb_init(C->q1q2); arb_init(C->G); arb_init(C->c2); arb_init(C->t); arb_init(C->g);
    arb_mul(C->a2, M->a, M->a, prec);
    arb_mul(C->R2, M->R, M->R, prec);
    arb_mul(C->W0, C->R2, C->a2, prec);
    arb_mul_2exp_si(C->W0, C->W0, 1);
    arb_addmul(C->W0, C->R2, C->R2, prec);
    arb_mul_si(C->mR2x2, C->R2, -2, prec);
    arb_mul(C->q1s, M->q1, M->q1, prec);
    arb_add(C->q1sum, M->q1, M->q2, prec);
    arb_mul(C->q2sum, C->q1sum, M->q2, prec);
    arb_mul(C->q1sum, C->q1sum, M->q1, prec);
    arb_mul(C->q2s, M->q2, M->q2, prec);
    arb_mul(C->q1q2, M->q1, M->q2, prec);
    arb_mul(C->G, C->q1q2, C->R2, prec);
    arb_mul_2exp_si(C->G, C->G, 1);
    arb_mul_2exp_si(C->c2, M->c, 1);
    C->v = _arb_vec_init(Q_NUM * ND * C->L);
    return C;
}

void dyn_valid_c1_free(dyn_valid_c1_ptr C)
{
    if (C == NULL)
        return;
    arb_clear(C->a2); arb_clear(C->R2); arb_clear(C->W0); arb_clear(C->mR2x2);
    arb_clear(C->q1s); arb_clear(C->q1sum); arb_clear(C->q2s); arb_clear(C->q2sum);
    arb_clear(C->q1q2); arb_clear(C->G); arb_clear(C->c2); arb_clear(C->t); arb_clear(C->g);
    _arb_vec_clear(C->v, Q_NUM * ND * C->L);
    free(C);
}

/* sum_{j=0..k} A[j] B[k-j] (+ init) */
static inline void cv(arb_t res, const arb_t init, arb_srcptr A, arb_srcptr B, slong k, slong prec)
{
    arb_dot(res, init, 0, A, 1, B + k, -1, k + 1, prec);
}

/* out_d[k] = (A B)_d[k] (+ init_d[k] when qi >= 0) */
static void dprod(dyn_valid_c1_struct *C, int qo, int qa, int qb, int qi, slong k)
{
    const slong prec = C->prec;
    cv(SS(C, qo, 0) + k, qi >= 0 ? SS(C, qi, 0) + k : NULL, SS(C, qa, 0), SS(C, qb, 0), k, prec);
    for (int d = 1; d < ND; d++)
    {
        arb_ptr o = SS(C, qo, d) + k;
        cv(o, qi >= 0 ? SS(C, qi, d) + k : NULL, SS(C, qa, 0), SS(C, qb, d), k, prec);
        cv(o, o, SS(C, qa, d), SS(C, qb, 0), k, prec);
    }
}

/* into a scalar set: t_d = (A B)_d[k] */
static void dprod_to(arb_ptr t, dyn_valid_c1_struct *C, int qa, int qb, slong k)
{
    const slong prec = C->prec;
    cv(t + 0, NULL, SS(C, qa, 0), SS(C, qb, 0), k, prec);
    for (int d = 1; d < ND; d++)
    {
        cv(t + d, NULL, SS(C, qa, 0), SS(C, qb, d), k, prec);
        cv(t + d, t + d, SS(C, qa, d), SS(C, qb, 0), k, prec);
    }
}

static void drecip(dyn_valid_c1_struct *C, int qi, int qz, slong k)
{
    const slong prec = C->prec;
    arb_ptr iz = SS(C, qi, 0), z = SS(C, qz, 0);
    if (k == 0)
        arb_inv(iz, z, prec);
    else
    {
        arb_dot(C->t, NULL, 0, z + 1, 1, iz + k - 1, -1, k, prec);
        arb_mul(C->t, C->t, iz, prec);
        arb_neg(iz + k, C->t);
    }
    for (int d = 1; d < ND; d++)
    {
        arb_ptr izd = SS(C, qi, d), zd = SS(C, qz, d);
        cv(C->t, NULL, zd, iz, k, prec);
        if (k > 0)
            arb_dot(C->t, C->t, 0, z + 1, 1, izd + k - 1, -1, k, prec);
        arb_mul(C->t, C->t, iz, prec);
        arb_neg(izd + k, C->t);
    }
}

int dyn_valid_c1_taylor(arb_ptr coef, arb_ptr dcoef, dyn_valid_c1_ptr C, arb_srcptr s, slong K)
{
    const model_arb_struct *M = C->M;
    const slong prec = C->prec;
    arb_struct tt[ND];
    int ok = 1;
    if (K > C->Kmax)
        return 0;
    for (int d = 0; d < ND; d++)
        arb_init(tt + d);
    for (int i = 0; i < 4; i++)
        for (int d = 0; d < ND; d++)
        {
            if (d == 0)
                arb_set(SS(C, Q_X + i, 0), s + i);
            else
                arb_set_si(SS(C, Q_X + i, d), d - 1 == i);
        }
    for (slong k = 0; k < K && ok; k++)
    {
        for (int d = 0; d < ND; d++)
        {
            arb_srcptr x = SS(C, Q_X, d) + k;
            if (d == 0 && k == 0)
            {
                arb_add(SS(C, Q_U1, 0), x, M->a, prec);
                arb_sub(SS(C, Q_U2, 0), x, M->a, prec);
            }
            else
            {
                arb_set(SS(C, Q_U1, d) + k, x);
                arb_set(SS(C, Q_U2, d) + k, x);
            }
        }
        dprod(C, Q_YY, Q_Y, Q_Y, -1, k);
        dprod(C, Q_D1, Q_U1, Q_U1, Q_YY, k);
        dprod(C, Q_D2, Q_U2, Q_U2, Q_YY, k);
        /* W = D1 D2 - 2 R^2 ((D1 + D2)/2 - a^2) + R^4: W_d = (D1 D2)_d - R^2 (D1_d + D2_d) */
        dprod_to(tt, C, Q_D1, Q_D2, k);
        for (int d = 0; d < ND; d++)
        {
            arb_add(C->t, SS(C, Q_D1, d) + k, SS(C, Q_D2, d) + k, prec);
            arb_mul_2exp_si(C->t, C->t, -1);
            if (d == 0 && k == 0)
                arb_sub(C->t, C->t, C->a2, prec);
            arb_mul(C->t, C->t, C->mR2x2, prec);
            if (d == 0 && k == 0)
                arb_add(C->t, C->t, C->W0, prec);
            arb_add(SS(C, Q_W, d) + k, tt + d, C->t, prec);
            if (d == 0 && k == 0)
            {
                arb_sub(SS(C, Q_E1, 0), SS(C, Q_D1, 0), C->R2, prec);
                arb_sub(SS(C, Q_E2, 0), SS(C, Q_D2, 0), C->R2, prec);
            }
            else
            {
                arb_set(SS(C, Q_E1, d) + k, SS(C, Q_D1, d) + k);
                arb_set(SS(C, Q_E2, d) + k, SS(C, Q_D2, d) + k);
            }
        }
        if (k == 0 && (!arb_is_positive(SS(C, Q_E1, 0)) || !arb_is_positive(SS(C, Q_E2, 0))
                       || !arb_is_positive(SS(C, Q_W, 0))))
        {
            ok = 0;
            break;
        }
        drecip(C, Q_ID1, Q_D1, k);
        drecip(C, Q_ID2, Q_D2, k);
        drecip(C, Q_IE1, Q_E1, k);
        drecip(C, Q_IE2, Q_E2, k);
        drecip(C, Q_IW, Q_W, k);
        /* B1 = q1 q2 (iW D2) + q1^2 iE1 - q1 (q1 + q2) iD1; B2 likewise */
        for (int b = 0; b < 2; b++)
        {
            int qB = b ? Q_B2 : Q_B1, qD = b ? Q_D1 : Q_D2, qiE = b ? Q_IE2 : Q_IE1, qiD = b ? Q_ID2 : Q_ID1;
            arb_srcptr qs = b ? C->q2s : C->q1s, qsum = b ? C->q2sum : C->q1sum;
            dprod_to(tt, C, Q_IW, qD, k);
            for (int d = 0; d < ND; d++)
            {
                arb_ptr o = SS(C, qB, d) + k;
                arb_mul(o, tt + d, C->q1q2, prec);
                arb_addmul(o, SS(C, qiE, d) + k, qs, prec);
                arb_submul(o, SS(C, qiD, d) + k, qsum, prec);
            }
        }
        for (int d = 0; d < ND; d++)
        {
            arb_add(SS(C, Q_SG, d) + k, SS(C, Q_B1, d) + k, SS(C, Q_B2, d) + k, prec);
            arb_submul(SS(C, Q_SG, d) + k, SS(C, Q_IW, d) + k, C->G, prec);
        }
        /* U_x/(2c) = (B1 u1) + (B2 u2) - G (iW x);  U_y/(2c) = (SG y) */
        arb_struct ux[ND], uy[ND], w2[ND];
        for (int d = 0; d < ND; d++)
        {
            arb_init(ux + d); arb_init(uy + d); arb_init(w2 + d);
        }
        dprod_to(ux, C, Q_IW, Q_X, k);
        dprod_to(w2, C, Q_B1, Q_U1, k);
        dprod_to(uy, C, Q_B2, Q_U2, k);
        for (int d = 0; d < ND; d++)
        {
            arb_mul(ux + d, ux + d, C->G, prec);
            arb_sub(ux + d, w2 + d, ux + d, prec);
            arb_add(ux + d, ux + d, uy + d, prec);
        }
        dprod_to(uy, C, Q_SG, Q_Y, k);
        arb_mul_si(C->g, M->mu, k + 1, prec);
        for (int d = 0; d < ND; d++)
        {
            arb_mul(ux + d, ux + d, C->c2, prec);
            arb_div_si(SS(C, Q_PX, d) + k + 1, ux + d, -(k + 1), prec);
            arb_mul(uy + d, uy + d, C->c2, prec);
            arb_div_si(SS(C, Q_PY, d) + k + 1, uy + d, -(k + 1), prec);
            arb_div(SS(C, Q_X, d) + k + 1, SS(C, Q_PX, d) + k, C->g, prec);
            arb_div(SS(C, Q_Y, d) + k + 1, SS(C, Q_PY, d) + k, C->g, prec);
        }
        for (int d = 0; d < ND; d++)
        {
            arb_clear(ux + d); arb_clear(uy + d); arb_clear(w2 + d);
        }
    }
    if (ok && K == 0)
        ok = model_arb_box_in_domain(M, s + 0, s + 1, prec);
    if (ok)
        for (int i = 0; i < 4; i++)
            for (slong k = 0; k <= K; k++)
            {
                if (coef != NULL)
                    arb_set(coef + i * (K + 1) + k, SS(C, Q_X + i, 0) + k);
                for (int j = 0; j < 4; j++)
                    arb_set(dcoef + (4 * i + j) * (K + 1) + k, SS(C, Q_X + i, j + 1) + k);
            }
    for (int d = 0; d < ND; d++)
        arb_clear(tt + d);
    return ok;
}
