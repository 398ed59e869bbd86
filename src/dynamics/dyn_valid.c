/* Validated integration of (1.5): see dyn_valid.h and notes/validated.md. */
#include <math.h>
#include <string.h>
#include <arb_mat.h>
#include "dyn_valid.h"
#include "dyn_valid_c1.h"

const char *dyn_valid_status_name(dyn_valid_status s)
{
    switch (s)
    {
        case DYN_VALID_FALLS_LEFT: return "falls-left";
        case DYN_VALID_FALLS_RIGHT: return "falls-right";
        case DYN_VALID_ESCAPES: return "escapes";
        case DYN_VALID_UNDECIDED: return "undecided";
        default: return "failed";
    }
}

static const char *const method_names[DYN_VALID_METHODS] = { "direct", "lohner" };

const char *dyn_valid_method_name(dyn_valid_method m)
{
    return m >= 0 && m < DYN_VALID_METHODS ? method_names[m] : "unknown";
}

int dyn_valid_method_from_name(dyn_valid_method *m, const char *name)
{
    for (int k = 0; k < DYN_VALID_METHODS; k++)
        if (!strcmp(name, method_names[k]))
        {
            *m = (dyn_valid_method) k;
            return 0;
        }
    return -1;
}

void dyn_valid_opts_init(dyn_valid_opts_t o)
{
    o->method = DYN_VALID_DIRECT;
    o->prec = 64;
    o->order = 20;
    o->step_tol = 1e-15;
    o->tmax = 200;
    o->max_rad = 1e-4;
    o->max_steps = 100000;
    o->contact_gap = 0.1;
    o->t_tol = 1e-6;
    o->refine_steps = 400;
    o->remainder_scale = 1.0;
    o->energy_tighten = 1;
}

void dyn_valid_result_init(dyn_valid_result_t r)
{
    memset(r, 0, sizeof(*r));
    arb_init(r->t);
    arb_init(r->t_state);
    for (int i = 0; i < 4; i++)
        arb_init(r->s + i);
    arb_init(r->H0);
    r->status = DYN_VALID_UNDECIDED;
}

void dyn_valid_result_clear(dyn_valid_result_t r)
{
    arb_clear(r->t);
    arb_clear(r->t_state);
    for (int i = 0; i < 4; i++)
        arb_clear(r->s + i);
    arb_clear(r->H0);
}

/* ---------------------------------------------------------------------------
   Series of the vector field. Intermediates, coefficient k computed from the
   coefficients 0..k of x and y (and of the earlier intermediates):
     u1 = x + a, u2 = x - a, D1 = u1^2 + y^2, D2 = u2^2 + y^2,
     S = x^2 + y^2 = (D1 + D2)/2 - a^2, W = D1 D2 + R^4 + 2 R^2 a^2 - 2 R^2 S,
     E1 = D1 - R^2, E2 = D2 - R^2 and the reciprocals of D1, D2, E1, E2, W.
   (1.4) is U = c [q1^2 ln(E1/D1) + q2^2 ln(E2/D2) + q1 q2 ln(W/(D1 D2))], so
     grad U = c [B1 grad D1 + B2 grad D2 - 4 R^2 q1 q2 (x, y)/W],
     B1 = q1^2/E1 - q1 (q1 + q2)/D1 + q1 q2 D2/W,
     B2 = q2^2/E2 - q2 (q1 + q2)/D2 + q1 q2 D1/W,
   grad D1 = 2 (u1, y), grad D2 = 2 (u2, y):
     U_x = 2c [B1 u1 + B2 u2 - G x/W] with G = 2 R^2 q1 q2,
     U_y = 2c [(B1 + B2 - G/W) y].
   --------------------------------------------------------------------------- */

enum { V_U1, V_U2, V_YY, V_D1, V_D2, V_W, V_E1, V_E2, V_ID1, V_ID2, V_IE1, V_IE2, V_IW,
       V_B1, V_B2, V_SG, V_NUM };

typedef struct
{
    const model_arb_struct *M;
    arb_t a2, R2, W0, mR2x2, q1s, q1sum, q2s, q2sum, q1q2, G, c2;
    slong Kmax;
    arb_ptr v;   /* V_NUM * (Kmax + 2) */
    arb_t t1, t2;
}
vctx_struct;

#define VV(C, j) ((C)->v + (j) * ((C)->Kmax + 2))

static void vctx_init(vctx_struct *C, const model_arb_struct *M, slong Kmax, slong prec)
{
    C->M = M;
    arb_init(C->a2); arb_init(C->R2); arb_init(C->W0); arb_init(C->mR2x2);
    arb_init(C->q1s); arb_init(C->q1sum); arb_init(C->q2s); arb_init(C->q2sum);
    arb_init(C->q1q2); arb_init(C->G); arb_init(C->c2); arb_init(C->t1); arb_init(C->t2);
    arb_mul(C->a2, M->a, M->a, prec);
    arb_mul(C->R2, M->R, M->R, prec);
    arb_mul(C->W0, C->R2, C->a2, prec);
    arb_mul_2exp_si(C->W0, C->W0, 1);
    arb_addmul(C->W0, C->R2, C->R2, prec);        /* R^4 + 2 R^2 a^2 */
    arb_mul_si(C->mR2x2, C->R2, -2, prec);        /* -2 R^2 */
    arb_mul(C->q1s, M->q1, M->q1, prec);
    arb_add(C->q1sum, M->q1, M->q2, prec);
    arb_mul(C->q2sum, C->q1sum, M->q2, prec);     /* q2 (q1 + q2) */
    arb_mul(C->q1sum, C->q1sum, M->q1, prec);     /* q1 (q1 + q2) */
    arb_mul(C->q2s, M->q2, M->q2, prec);
    arb_mul(C->q1q2, M->q1, M->q2, prec);
    arb_mul(C->G, C->q1q2, C->R2, prec);
    arb_mul_2exp_si(C->G, C->G, 1);               /* 2 R^2 q1 q2 */
    arb_mul_2exp_si(C->c2, M->c, 1);              /* 2c */
    C->Kmax = Kmax;
    C->v = _arb_vec_init(V_NUM * (Kmax + 2));
}

static void vctx_clear(vctx_struct *C)
{
    arb_clear(C->a2); arb_clear(C->R2); arb_clear(C->W0); arb_clear(C->mR2x2);
    arb_clear(C->q1s); arb_clear(C->q1sum); arb_clear(C->q2s); arb_clear(C->q2sum);
    arb_clear(C->q1q2); arb_clear(C->G); arb_clear(C->c2); arb_clear(C->t1); arb_clear(C->t2);
    _arb_vec_clear(C->v, V_NUM * (C->Kmax + 2));
}

/* sum_{j=0..k} A[j] B[k-j] */
static inline void conv(arb_t res, const arb_t init, int sub, arb_srcptr A, arb_srcptr B, slong k, slong prec)
{
    arb_dot(res, init, sub, A, 1, B + k, -1, k + 1, prec);
}

static void recip_k(arb_ptr iZ, arb_srcptr Z, slong k, arb_t t, slong prec)
{
    if (k == 0)
        arb_inv(iZ, Z, prec);
    else
    {
        arb_dot(t, NULL, 0, Z + 1, 1, iZ + k - 1, -1, k, prec);
        arb_mul(t, t, iZ, prec);
        arb_neg(iZ + k, t);
    }
}

/* Coefficients 0..K of the solution through s into c[i*st + k]. Returns 0 if
   the positivity of E1, E2, W at order 0 is not proven. */
static int taylor_core(arb_ptr c, slong st, vctx_struct *C, arb_srcptr s, slong K, slong prec)
{
    const model_arb_struct *M = C->M;
    arb_ptr x = c, y = c + st, px = c + 2 * st, py = c + 3 * st;
    arb_ptr u1 = VV(C, V_U1), u2 = VV(C, V_U2), yy = VV(C, V_YY), D1 = VV(C, V_D1),
            D2 = VV(C, V_D2), W = VV(C, V_W), E1 = VV(C, V_E1), E2 = VV(C, V_E2),
            iD1 = VV(C, V_ID1), iD2 = VV(C, V_ID2), iE1 = VV(C, V_IE1), iE2 = VV(C, V_IE2),
            iW = VV(C, V_IW), B1 = VV(C, V_B1), B2 = VV(C, V_B2), SG = VV(C, V_SG);
    arb_ptr t = C->t1, g = C->t2;
    for (int i = 0; i < 4; i++)
        arb_set(c + i * st, s + i);
    for (slong k = 0; k < K; k++)
    {
        if (k == 0)
        {
            arb_add(u1, x, M->a, prec);
            arb_sub(u2, x, M->a, prec);
        }
        else
        {
            arb_set(u1 + k, x + k);
            arb_set(u2 + k, x + k);
        }
        conv(yy + k, NULL, 0, y, y, k, prec);
        conv(D1 + k, yy + k, 0, u1, u1, k, prec);
        conv(D2 + k, yy + k, 0, u2, u2, k, prec);
        /* W_k = (D1 D2)_k - 2 R^2 S_k (+ R^4 + 2 R^2 a^2 at k = 0), S = (D1 + D2)/2 - a^2 */
        arb_add(t, D1 + k, D2 + k, prec);
        arb_mul_2exp_si(t, t, -1);
        if (k == 0)
            arb_sub(t, t, C->a2, prec);
        arb_mul(t, t, C->mR2x2, prec);
        if (k == 0)
            arb_add(t, t, C->W0, prec);
        conv(W + k, t, 0, D1, D2, k, prec);
        if (k == 0)
        {
            arb_sub(E1, D1, C->R2, prec);
            arb_sub(E2, D2, C->R2, prec);
            if (!arb_is_positive(E1) || !arb_is_positive(E2) || !arb_is_positive(W))
                return 0;
        }
        else
        {
            arb_set(E1 + k, D1 + k);
            arb_set(E2 + k, D2 + k);
        }
        recip_k(iD1, D1, k, t, prec);
        recip_k(iD2, D2, k, t, prec);
        recip_k(iE1, E1, k, t, prec);
        recip_k(iE2, E2, k, t, prec);
        recip_k(iW, W, k, t, prec);
        /* B1 = q1^2/E1 - q1(q1+q2)/D1 + q1 q2 D2/W */
        conv(t, NULL, 0, iW, D2, k, prec);
        arb_mul(B1 + k, t, C->q1q2, prec);
        arb_addmul(B1 + k, iE1 + k, C->q1s, prec);
        arb_submul(B1 + k, iD1 + k, C->q1sum, prec);
        conv(t, NULL, 0, iW, D1, k, prec);
        arb_mul(B2 + k, t, C->q1q2, prec);
        arb_addmul(B2 + k, iE2 + k, C->q2s, prec);
        arb_submul(B2 + k, iD2 + k, C->q2sum, prec);
        arb_add(SG + k, B1 + k, B2 + k, prec);
        arb_submul(SG + k, iW + k, C->G, prec);
        /* U_x / (2c) = (B1 u1)_k + (B2 u2)_k - G (iW x)_k */
        conv(t, NULL, 0, iW, x, k, prec);
        arb_mul(t, t, C->G, prec);
        arb_neg(t, t);
        conv(t, t, 0, B1, u1, k, prec);
        conv(g, t, 0, B2, u2, k, prec);
        arb_mul(g, g, C->c2, prec);
        arb_div_si(px + k + 1, g, -(k + 1), prec);
        conv(g, NULL, 0, SG, y, k, prec);
        arb_mul(g, g, C->c2, prec);
        arb_div_si(py + k + 1, g, -(k + 1), prec);
        arb_mul_si(t, M->mu, k + 1, prec);
        arb_div(x + k + 1, px + k, t, prec);
        arb_div(y + k + 1, py + k, t, prec);
    }
    if (K == 0)
        return model_arb_box_in_domain(M, s + 0, s + 1, prec);
    return 1;
}

int dyn_valid_taylor(arb_ptr coef, const model_arb_t M, arb_srcptr s, slong K, slong prec)
{
    vctx_struct C;
    int ok;
    vctx_init(&C, M, K + 1, prec);
    ok = taylor_core(coef, K + 1, &C, s, K, prec);
    vctx_clear(&C);
    return ok;
}

/* ---------------------------------------------------------------------------
   The capture lemma (notes/validated.md). With d = d_k, u = R^2/(d^2 - R^2),
   U = -c q_k^2 ln(1 + u) + V (V smooth near circle k) and E = H:
     (d/2) mu d'' <= E - U - (d/2) dU/dd
                  = E - c q_k^2 (u - ln(1 + u)) - V - (w.grad V)/2,   w = z - s_k.
   u - ln(1 + u) increases with u and u >= u0 = 1/((1 + g)^2 - 1) on the annulus,
   so d'' < 0 there for every E <= E_max once
     c q_k^2 (u0 - ln(1 + u0)) + V + (w.grad V)/2 - E_max > 0
   on boxes covering the annulus (polar sectors).
   --------------------------------------------------------------------------- */

#define LEMMA_SECTORS 128

static int lemma_sector(const model_arb_t M, int k, const arb_t d, const arb_t th,
                        const arb_t cterm, const arb_t E_max, arf_t vmin, slong prec)
{
    arb_t cs, sn, wx, wy, x, y, D1, D2, E1, E2, W, t, u, V, P1, P2, zw, g;
    int ok;
    arb_init(cs); arb_init(sn); arb_init(wx); arb_init(wy); arb_init(x); arb_init(y);
    arb_init(D1); arb_init(D2); arb_init(E1); arb_init(E2); arb_init(W); arb_init(t);
    arb_init(u); arb_init(V); arb_init(P1); arb_init(P2); arb_init(zw); arb_init(g);

    arb_sin_cos(sn, cs, th, prec);
    arb_mul(wx, d, cs, prec);
    arb_mul(wy, d, sn, prec);
    if (k == 0)
        arb_sub(x, wx, M->a, prec);
    else
        arb_add(x, wx, M->a, prec);
    arb_set(y, wy);
    /* D1, D2 (the one of source k is d^2 exactly) */
    arb_mul(t, y, y, prec);
    arb_add(D1, x, M->a, prec);
    arb_mul(D1, D1, D1, prec);
    arb_add(D1, D1, t, prec);
    arb_sub(D2, x, M->a, prec);
    arb_mul(D2, D2, D2, prec);
    arb_add(D2, D2, t, prec);
    arb_mul(u, d, d, prec);
    arb_set(k == 0 ? D1 : D2, u);
    arb_mul(u, M->R, M->R, prec);
    arb_sub(E1, D1, u, prec);
    arb_sub(E2, D2, u, prec);
    /* W = D1 D2 + R^4 - 2 R^2 (x^2 + y^2 - a^2) */
    arb_mul(t, x, x, prec);
    arb_addmul(t, y, y, prec);
    arb_submul(t, M->a, M->a, prec);
    arb_mul(t, t, u, prec);
    arb_mul_2exp_si(t, t, 1);
    arb_mul(W, u, u, prec);
    arb_sub(W, W, t, prec);
    arb_addmul(W, D1, D2, prec);
    ok = arb_is_positive(D1) && arb_is_positive(D2) && arb_is_positive(W)
         && arb_is_positive(k == 0 ? E2 : E1);
    if (ok)
    {
        arb_srcptr Ej = k == 0 ? E2 : E1, Dj = k == 0 ? D2 : D1;
        arb_srcptr qj = k == 0 ? M->q2 : M->q1;
        arb_t qj2, q1q2;
        arb_init(qj2); arb_init(q1q2);
        arb_mul(qj2, qj, qj, prec);
        arb_mul(q1q2, M->q1, M->q2, prec);
        /* V / c */
        arb_log(t, Ej, prec);
        arb_log(g, Dj, prec);
        arb_sub(t, t, g, prec);
        arb_mul(V, t, qj2, prec);
        arb_log(t, W, prec);
        arb_log(g, D1, prec);
        arb_sub(t, t, g, prec);
        arb_log(g, D2, prec);
        arb_sub(t, t, g, prec);
        arb_addmul(V, t, q1q2, prec);
        /* vmin: lower bound of c V over all boxes so far */
        {
            arf_t lb;
            arf_init(lb);
            arb_mul(t, V, M->c, prec);
            arb_get_lbound_arf(lb, t, prec);
            if (arf_cmp(lb, vmin) < 0)
                arf_set(vmin, lb);
            arf_clear(lb);
        }
        /* P_m = w.(z - s_m); z - s_1 = (x + a, y), z - s_2 = (x - a, y) */
        arb_add(t, x, M->a, prec);
        arb_mul(P1, wx, t, prec);
        arb_addmul(P1, wy, y, prec);
        arb_sub(t, x, M->a, prec);
        arb_mul(P2, wx, t, prec);
        arb_addmul(P2, wy, y, prec);
        arb_mul(zw, x, wx, prec);
        arb_addmul(zw, y, wy, prec);
        /* w.grad V / c = q_j^2 (1/E_j - 1/D_j) 2 P_j
             + q1 q2 [(2 D2 P1 + 2 D1 P2 - 4 R^2 zw)/W - 2 P1/D1 - 2 P2/D2] */
        arb_srcptr Pj = k == 0 ? P2 : P1;
        arb_inv(t, Ej, prec);
        arb_inv(g, Dj, prec);
        arb_sub(t, t, g, prec);
        arb_mul(t, t, Pj, prec);
        arb_mul_2exp_si(t, t, 1);
        arb_mul(sn, t, qj2, prec);            /* sn: w.grad V / c, accumulating */
        arb_mul(t, D2, P1, prec);
        arb_addmul(t, D1, P2, prec);
        arb_mul_2exp_si(t, t, 1);
        arb_mul(g, u, zw, prec);
        arb_mul_2exp_si(g, g, 2);
        arb_sub(t, t, g, prec);
        arb_div(t, t, W, prec);
        arb_div(g, P1, D1, prec);
        arb_mul_2exp_si(g, g, 1);
        arb_sub(t, t, g, prec);
        arb_div(g, P2, D2, prec);
        arb_mul_2exp_si(g, g, 1);
        arb_sub(t, t, g, prec);
        arb_addmul(sn, t, q1q2, prec);
        /* V + w.grad V / 2, times c */
        arb_mul_2exp_si(sn, sn, -1);
        arb_add(V, V, sn, prec);
        arb_mul(V, V, M->c, prec);
        arb_add(V, V, cterm, prec);
        arb_sub(V, V, E_max, prec);
        ok = arb_is_positive(V);
        arb_clear(qj2); arb_clear(q1q2);
    }
    arb_clear(cs); arb_clear(sn); arb_clear(wx); arb_clear(wy); arb_clear(x); arb_clear(y);
    arb_clear(D1); arb_clear(D2); arb_clear(E1); arb_clear(E2); arb_clear(W); arb_clear(t);
    arb_clear(u); arb_clear(V); arb_clear(P1); arb_clear(P2); arb_clear(zw); arb_clear(g);
    return ok;
}

/* The lemma; vmin receives a lower bound of V (times c) over the annulus. */
static int capture_lemma(const model_arb_t M, int k, double gap, const arb_t E_max, arf_t vmin, slong prec)
{
    arb_t g, u0, cterm, t, d, th, pi;
    arf_t lo, hi;
    int ok = 1;
    if (!(gap > 0) || !arb_is_finite(E_max))
        return 0;
    arf_pos_inf(vmin);
    arb_init(g); arb_init(u0); arb_init(cterm); arb_init(t); arb_init(d); arb_init(th);
    arb_init(pi); arf_init(lo); arf_init(hi);
    /* u0 = 1/((1 + g)^2 - 1) = 1/(g (2 + g)); cterm = c q_k^2 (u0 - ln(1 + u0)) */
    arb_set_d(g, gap);
    arb_add_ui(t, g, 2, prec);
    arb_mul(t, t, g, prec);
    arb_inv(u0, t, prec);
    arb_add_ui(t, u0, 1, prec);
    arb_log(t, t, prec);
    arb_sub(cterm, u0, t, prec);
    arb_srcptr qk = k == 0 ? M->q1 : M->q2;
    arb_mul(cterm, cterm, qk, prec);
    arb_mul(cterm, cterm, qk, prec);
    arb_mul(cterm, cterm, M->c, prec);
    /* d in [R, R (1 + g)] */
    arb_get_lbound_arf(lo, M->R, prec);
    arb_add_ui(t, g, 1, prec);
    arb_mul(t, t, M->R, prec);
    arb_get_ubound_arf(hi, t, prec);
    arb_set_interval_arf(d, lo, hi, prec);
    arb_const_pi(pi, prec);
    for (int i = 0; i < LEMMA_SECTORS && ok; i++)
    {
        /* theta in [2 pi i/N, 2 pi (i+1)/N] */
        arb_mul_ui(th, pi, 2 * i + 1, prec);
        arb_div_ui(th, th, LEMMA_SECTORS, prec);
        arb_div_ui(t, pi, LEMMA_SECTORS, prec);
        arb_get_ubound_arf(hi, t, prec);
        arb_add_error_arf(th, hi);
        ok = lemma_sector(M, k, d, th, cterm, E_max, vmin, prec);
    }
    arb_clear(g); arb_clear(u0); arb_clear(cterm); arb_clear(t); arb_clear(d); arb_clear(th);
    arb_clear(pi); arf_clear(lo); arf_clear(hi);
    return ok;
}

int dyn_valid_capture_lemma(const model_arb_t M, int k, double gap, const arb_t E_max, slong prec)
{
    arf_t v;
    int ok;
    arf_init(v);
    ok = capture_lemma(M, k, gap, E_max, v, prec);
    arf_clear(v);
    return ok;
}

/* Lower bound of the time from distance d1 = R + eps (eps >= eps_lo > 0) to the
   contact, for a motion in the annulus with d' < 0, energy <= E_max and
   V >= vmin there: mu d'^2/2 <= E - U <= E_max - vmin - c q_k^2 ln(1 - R^2/d^2)
   =: mu w(d)^2/2, so the time is at least int_R^{d1} dd / w(d) >= the lower sum
   over the pieces [R + eps 2^-(j+1), R + eps 2^-j] (1/w increases with d).
   Returns the bound as an arf (rounded down), 0 if nothing could be proven. */
static void fall_time_lower(arf_t res, const model_arb_t M, int k, const arf_t eps_lo,
                            const arb_t E_max, const arf_t vmin, slong prec)
{
    arb_t d, t, u, sum, e, base, ck;
    arf_zero(res);
    if (arf_sgn(eps_lo) <= 0 || !arf_is_finite(vmin))
        return;
    arb_init(d); arb_init(t); arb_init(u); arb_init(sum); arb_init(e); arb_init(base); arb_init(ck);
    arb_srcptr qk = k == 0 ? M->q1 : M->q2;
    arb_mul(ck, qk, qk, prec);
    arb_mul(ck, ck, M->c, prec);
    arb_set_arf(base, vmin);
    arb_sub(base, E_max, base, prec);       /* E_max - vmin */
    arb_set_arf(e, eps_lo);
    arb_zero(sum);
    for (int j = 0; j < 48; j++)
    {
        /* piece [R + e/2, R + e]: length e/2, 1/w at its left end R + e/2 */
        arb_mul_2exp_si(e, e, -1);
        arb_add(d, M->R, e, prec);
        arb_mul(t, d, d, prec);
        arb_mul(u, M->R, M->R, prec);
        arb_div(u, u, t, prec);
        arb_sub_ui(u, u, 1, prec);
        arb_neg(u, u);
        arb_log(u, u, prec);                 /* ln(1 - R^2/d^2) < 0 */
        arb_mul(u, u, ck, prec);
        arb_sub(u, base, u, prec);           /* mu w^2 / 2 */
        if (!arb_is_positive(u))
            break;
        arb_mul_2exp_si(u, u, 1);
        arb_div(u, u, M->mu, prec);
        arb_rsqrt(u, u, prec);               /* 1/w */
        arb_mul(u, u, e, prec);
        arb_add(sum, sum, u, prec);
        /* the omitted pieces only add: stop once the terms are negligible */
        if (j >= 3 && arf_cmpabs_2exp_si(arb_midref(u), -12) < 0 && arb_is_positive(sum)
            && mag_cmp(arb_radref(u), arb_radref(sum)) <= 0)
        {
            arb_t r;
            arb_init(r);
            arb_mul_2exp_si(r, sum, -12);
            int small = arb_lt(u, r);
            arb_clear(r);
            if (small)
                break;
        }
    }
    if (arb_is_finite(sum))
        arb_get_lbound_arf(res, sum, prec);
    if (arf_sgn(res) < 0)
        arf_zero(res);
    arb_clear(d); arb_clear(t); arb_clear(u); arb_clear(sum); arb_clear(e); arb_clear(base); arb_clear(ck);
}

/* ---------------------------------------------------------------------------
   Escape radius. For |z| = r >= r0 > a + R, rho = r - a >= rho0 = r0 - a:
     D_k >= rho^2, e = R^2/rho^2 >= R^2/D_k,
     |N3|/(D1 D2) <= Del = R^4/rho^4 + 2 R^2/rho^2 + 4 a R^2/rho^3,
     |U| <= c [(q1^2 + q2^2) e/(1 - e) + |q1 q2| Del/(1 - Del)]
     |z.grad U| <= c [(q1^2 + q2^2) 2 (1 + a/rho)(1 + 2a/rho) e/(1 - e)
                  + |q1 q2| (4 R^2 (1 + a/rho)^2/rho^2 + 4 Del (1 + a/rho)(1 + 2a/rho))/(1 - Del)],
   all decreasing in rho: the bounds at rho0 hold on |z| >= r0.
   --------------------------------------------------------------------------- */

static int escape_ok(const model_arb_t M, const arb_t E_lo, double r0, slong prec)
{
    arb_t rho, e, Del, t, A1, A2, Ub, Gb, qs, qq, R2;
    int ok = 0;
    arb_init(rho); arb_init(e); arb_init(Del); arb_init(t); arb_init(A1); arb_init(A2);
    arb_init(Ub); arb_init(Gb); arb_init(qs); arb_init(qq); arb_init(R2);
    arb_set_d(rho, r0);
    arb_sub(rho, rho, M->a, prec);
    arb_mul(R2, M->R, M->R, prec);
    arb_sub(t, rho, M->R, prec);
    if (arb_is_positive(t))
    {
        arb_div(e, R2, rho, prec);
        arb_div(e, e, rho, prec);                    /* R^2/rho^2 */
        arb_mul(Del, e, e, prec);                    /* R^4/rho^4 */
        arb_addmul_ui(Del, e, 2, prec);
        arb_mul(t, e, M->a, prec);
        arb_div(t, t, rho, prec);
        arb_addmul_ui(Del, t, 4, prec);
        arb_div(A1, M->a, rho, prec);
        arb_add_ui(A1, A1, 1, prec);                 /* 1 + a/rho */
        arb_mul_2exp_si(A2, M->a, 1);
        arb_div(A2, A2, rho, prec);
        arb_add_ui(A2, A2, 1, prec);                 /* 1 + 2a/rho */
        arb_mul(qs, M->q1, M->q1, prec);
        arb_addmul(qs, M->q2, M->q2, prec);
        arb_mul(qq, M->q1, M->q2, prec);
        arb_abs(qq, qq);
        arb_sub_ui(t, e, 1, prec);
        arb_neg(t, t);                               /* 1 - e */
        arb_t De;
        arb_init(De);
        arb_sub_ui(De, Del, 1, prec);
        arb_neg(De, De);                             /* 1 - Del */
        if (arb_is_positive(t) && arb_is_positive(De))
        {
            arb_t fe, fD;
            arb_init(fe); arb_init(fD);
            arb_div(fe, e, t, prec);                 /* e/(1 - e) */
            arb_div(fD, Del, De, prec);              /* Del/(1 - Del) */
            arb_mul(Ub, qs, fe, prec);
            arb_addmul(Ub, qq, fD, prec);
            arb_mul(Ub, Ub, M->c, prec);
            /* Gb */
            arb_mul(Gb, A1, A2, prec);
            arb_mul(Gb, Gb, fe, prec);
            arb_mul(Gb, Gb, qs, prec);
            arb_mul_2exp_si(Gb, Gb, 1);
            arb_mul(t, A1, A1, prec);
            arb_mul(t, t, e, prec);
            arb_mul_2exp_si(t, t, 2);                /* 4 R^2 (1 + a/rho)^2/rho^2 */
            arb_mul(fe, A1, A2, prec);
            arb_mul(fe, fe, Del, prec);
            arb_addmul_ui(t, fe, 4, prec);
            arb_div(t, t, De, prec);
            arb_addmul(Gb, t, qq, prec);
            arb_mul(Gb, Gb, M->c, prec);
            /* 2 E_lo - 2 Ub - Gb > 0 */
            arb_sub(t, E_lo, Ub, prec);
            arb_mul_2exp_si(t, t, 1);
            arb_sub(t, t, Gb, prec);
            ok = arb_is_positive(t);
            arb_clear(fe); arb_clear(fD);
        }
        arb_clear(De);
    }
    arb_clear(rho); arb_clear(e); arb_clear(Del); arb_clear(t); arb_clear(A1); arb_clear(A2);
    arb_clear(Ub); arb_clear(Gb); arb_clear(qs); arb_clear(qq); arb_clear(R2);
    return ok;
}

double dyn_valid_escape_radius(const model_arb_t M, const arb_t E_lo, slong prec)
{
    if (!arb_is_positive(E_lo))
        return 0;
    double aR = arf_get_d(arb_midref(M->a), ARF_RND_UP) + arf_get_d(arb_midref(M->R), ARF_RND_UP);
    int e;
    frexp(aR, &e);
    double r0 = ldexp(1.0, e + 1);  /* > 2 (a + R) > a + R, a power of 2 */
    for (int j = 0; j < 60; j++, r0 *= 2)
        if (escape_ok(M, E_lo, r0, prec))
            return r0;
    return 0;
}

/* ---------------------------------------------------------------------------
   One validated step.
   --------------------------------------------------------------------------- */

typedef struct
{
    vctx_struct C;
    slong K, prec;
    arb_ptr c0;   /* 4 (K + 1): coefficients at X0 */
    arb_ptr cB;   /* 4 (K + 2): coefficients over B */
    arb_ptr f;    /* 4 x 2: order 0, 1 of the field over a box */
    arb_struct Bc[4], N[4], rem[4];
    arb_t T, hb, tmp;
}
stepper_struct;

static void stepper_init(stepper_struct *S, const model_arb_struct *M, slong K, slong prec)
{
    vctx_init(&S->C, M, K + 1, prec);
    S->K = K;
    S->prec = prec;
    S->c0 = _arb_vec_init(4 * (K + 1));
    S->cB = _arb_vec_init(4 * (K + 2));
    S->f = _arb_vec_init(8);
    for (int i = 0; i < 4; i++)
    {
        arb_init(S->Bc + i); arb_init(S->N + i); arb_init(S->rem + i);
    }
    arb_init(S->T); arb_init(S->hb); arb_init(S->tmp);
}

static void stepper_clear(stepper_struct *S)
{
    vctx_clear(&S->C);
    _arb_vec_clear(S->c0, 4 * (S->K + 1));
    _arb_vec_clear(S->cB, 4 * (S->K + 2));
    _arb_vec_clear(S->f, 8);
    for (int i = 0; i < 4; i++)
    {
        arb_clear(S->Bc + i); arb_clear(S->N + i); arb_clear(S->rem + i);
    }
    arb_clear(S->T); arb_clear(S->hb); arb_clear(S->tmp);
}

static double ub_abs(const arb_t x)
{
    arf_t u;
    double d;
    arf_init(u);
    arb_get_abs_ubound_arf(u, x, 30);
    d = arf_get_d(u, ARF_RND_UP);
    arf_clear(u);
    return d;
}

/* Radius growth for a failed inclusion: r -> 1.25 r + 2^-(prec-8) (|m| + tiny). */
static void inflate(arb_t b, slong prec)
{
    mag_t m;
    mag_init(m);
    mag_mul_2exp_si(m, arb_radref(b), -2);
    mag_add(arb_radref(b), arb_radref(b), m);
    arf_get_mag(m, arb_midref(b));
    mag_mul_2exp_si(m, m, -(prec - 8));
    mag_add(arb_radref(b), arb_radref(b), m);
    mag_set_ui_2exp_si(m, 1, -(prec + 40));
    mag_add(arb_radref(b), arb_radref(b), m);
    mag_clear(m);
}

/* From X0 with the proposed step h (exact, modified in place), computes B
   (enclosure over [0, h]) and X1 (at h). Returns 1, or 0 if no enclosure was
   found with at least hmin. */
static int valid_step(stepper_struct *S, arb_ptr X1, arb_ptr B, arf_t h, arb_srcptr X0,
                      double tol, double rscale, int have_c0)
{
    const slong K = S->K, prec = S->prec;
    arb_t zero;
    int success = 0;
    arb_init(zero);
    if (!have_c0 && !taylor_core(S->c0, K + 1, &S->C, X0, K, prec))
        goto done;
    for (int attempt = 0; attempt < 60 && !success; attempt++)
    {
        if (attempt > 0)
            arf_mul_2exp_si(h, h, -1);
        arb_set_arf(S->hb, h);
        arb_union(S->T, S->hb, zero, prec);  /* [0, h] */
        /* first guess: X0 + [0,h] f(X0) */
        for (int i = 0; i < 4; i++)
        {
            arb_mul(S->Bc + i, S->T, S->c0 + i * (K + 1) + 1, prec);
            arb_add(S->Bc + i, S->Bc + i, X0 + i, prec);
            inflate(S->Bc + i, prec);
        }
        int inside = 0;
        for (int it = 0; it < 8 && !inside; it++)
        {
            if (!taylor_core(S->f, 2, &S->C, S->Bc, 1, prec))
                break;
            inside = 1;
            for (int i = 0; i < 4; i++)
            {
                arb_mul(S->N + i, S->T, S->f + 2 * i + 1, prec);
                arb_add(S->N + i, S->N + i, X0 + i, prec);
                if (!arb_contains(S->Bc + i, S->N + i))
                    inside = 0;
            }
            if (!inside)
                for (int i = 0; i < 4; i++)
                {
                    arb_union(S->Bc + i, S->Bc + i, S->N + i, prec);
                    inflate(S->Bc + i, prec);
                    inflate(S->Bc + i, prec);
                }
        }
        if (!inside)
            continue;
        /* Picard proven: every solution from X0 stays in Bc on [0, h], hence
           in N = X0 + [0,h] f(Bc). Remainder over N. */
        if (!taylor_core(S->cB, K + 2, &S->C, S->N, K + 1, prec))
            continue;
        arb_pow_ui(S->tmp, S->hb, K + 1, prec);
        double rmax = 0;
        for (int i = 0; i < 4; i++)
        {
            arb_mul(S->rem + i, S->cB + i * (K + 2) + K + 1, S->tmp, prec);
            if (rscale != 1.0)
            {
                /* TEST HOOK: deliberately wrong remainder */
                arb_t sc;
                arb_init(sc);
                arb_set_d(sc, rscale);
                arb_mul(S->rem + i, S->rem + i, sc, prec);
                arb_clear(sc);
            }
            rmax = fmax(rmax, ub_abs(S->rem + i));
        }
        if (rmax > 1e3 * tol)
            continue;
        for (int i = 0; i < 4; i++)
        {
            arb_srcptr c = S->c0 + i * (K + 1);
            arb_set(X1 + i, c + K);
            for (slong k = K - 1; k >= 0; k--)
            {
                arb_mul(X1 + i, X1 + i, S->hb, prec);
                arb_add(X1 + i, X1 + i, c + k, prec);
            }
            arb_add(X1 + i, X1 + i, S->rem + i, prec);
            arb_set(B + i, S->N + i);
        }
        success = 1;
    }
done:
    arb_clear(zero);
    return success;
}

/* The step proposed from the coefficients c0: (tol/|c_k|)^(1/k) for k = K-1, K,
   rounded down to 16 bits. */
static void propose_h(arf_t h, const stepper_struct *S, double tol, double hmax)
{
    const slong K = S->K;
    double hh = hmax;
    for (slong k = K - 1; k <= K; k++)
    {
        double m = 0;
        for (int i = 0; i < 4; i++)
            m = fmax(m, ub_abs(S->c0 + i * (K + 1) + k));
        if (m > 0 && isfinite(m))
            hh = fmin(hh, pow(tol / m, 1.0 / (double) k));
    }
    if (!(hh > 0))
        hh = 1e-300;
    arf_set_d(h, hh);
    arf_set_round(h, h, 16, ARF_RND_DOWN);
}

static double state_scale(arb_srcptr X)
{
    double s = 0;
    for (int i = 0; i < 4; i++)
        s = fmax(s, ub_abs(X + i));
    return 1 + s;
}

/* largest radius relative to 1 + |x_i| */
static double state_relrad(arb_srcptr X)
{
    double r = 0;
    for (int i = 0; i < 4; i++)
        r = fmax(r, mag_get_d(arb_radref(X + i)) / (1 + ub_abs(X + i)));
    return r;
}

static double state_rad(arb_srcptr X)
{
    double r = 0;
    for (int i = 0; i < 4; i++)
        r = fmax(r, mag_get_d(arb_radref(X + i)));
    return r;
}

/* ---------------------------------------------------------------------------
   Lohner wrapping control (QR version, as CAPD's C0/C1 Lohner algorithm):
   the set of states is kept as {xbar + Bm r : r in R} (xbar an exact point,
   Bm an exact 4x4 matrix, R a box). One step of size h, after the direct
   step from the hull X0 = xbar + Bm R has proven the a priori enclosure N
   and the remainder F_{K+1}(N) h^(K+1):
     y  = Phi(xbar, h) enclosed: Taylor at the point + the same remainder;
     A  = DPhi(X0, h) enclosed: sum_{k<=K1} DF_k(X0) h^k + DF_{K1+1}(N) VB h^(K1+1),
          VB an enclosure of DPhi(x0, tau), x0 in X0, tau in [0, h], proven by
          the Picard test VB >= I + [0,h] J(N) VB (J the Jacobian of (1.5)),
          and DF_{K1+1}(Phi(x0,tau)) DPhi(x0,tau) is the (K1+1)-th time
          coefficient of DPhi(x0, .) at tau (the flow property);
     by the mean value theorem Phi(xbar + Bm r, h) in y + (A Bm) r;
     xbar' = mid y, Q = QR factor of mid(A Bm) (columns sorted by
     |column| rad(R_j)), R' = (Q^-1 A Bm) R + Q^-1 (y - xbar') with Q^-1 the
     ball inverse of the exact Q; the new hull xbar' + Q R' is intersected
     with the direct step's box (both are enclosures).
   --------------------------------------------------------------------------- */

typedef struct
{
    dyn_valid_c1_ptr C1;
    slong K1, prec;
    arb_ptr pc, dc0, dcB;
    arb_mat_t A, VB, W, J, T, Bm, Q, Qi, AB;
    arb_struct xbar[4], R[4], y[4], v[4];
    int active;
    int gronwall;  /* dyn_valid_flow_tangent: entrywise Gronwall bound when the Picard test fails */
}
lohner_struct;

static void lohner_init(lohner_struct *L, const model_arb_struct *M, slong K, slong prec)
{
    L->K1 = K < 6 ? K : 6;
    L->prec = prec;
    L->C1 = dyn_valid_c1_new(M, L->K1 + 1, prec);
    L->pc = _arb_vec_init(4 * (K + 1));
    L->dc0 = _arb_vec_init(16 * (L->K1 + 1));
    L->dcB = _arb_vec_init(16 * (L->K1 + 2));
    arb_mat_init(L->A, 4, 4); arb_mat_init(L->VB, 4, 4); arb_mat_init(L->W, 4, 4);
    arb_mat_init(L->J, 4, 4); arb_mat_init(L->T, 4, 4); arb_mat_init(L->Bm, 4, 4);
    arb_mat_init(L->Q, 4, 4); arb_mat_init(L->Qi, 4, 4); arb_mat_init(L->AB, 4, 4);
    for (int i = 0; i < 4; i++)
    {
        arb_init(L->xbar + i); arb_init(L->R + i); arb_init(L->y + i); arb_init(L->v + i);
    }
    L->active = 0;
    L->gronwall = 0;
}

static void lohner_clear(lohner_struct *L, slong K)
{
    dyn_valid_c1_free(L->C1);
    _arb_vec_clear(L->pc, 4 * (K + 1));
    _arb_vec_clear(L->dc0, 16 * (L->K1 + 1));
    _arb_vec_clear(L->dcB, 16 * (L->K1 + 2));
    arb_mat_clear(L->A); arb_mat_clear(L->VB); arb_mat_clear(L->W);
    arb_mat_clear(L->J); arb_mat_clear(L->T); arb_mat_clear(L->Bm);
    arb_mat_clear(L->Q); arb_mat_clear(L->Qi); arb_mat_clear(L->AB);
    for (int i = 0; i < 4; i++)
    {
        arb_clear(L->xbar + i); arb_clear(L->R + i); arb_clear(L->y + i); arb_clear(L->v + i);
    }
}

/* xbar = mid X, Bm = I, R = X - xbar */
static void lohner_start(lohner_struct *L, arb_srcptr X)
{
    arb_mat_one(L->Bm);
    for (int i = 0; i < 4; i++)
    {
        arb_set_arf(L->xbar + i, arb_midref(X + i));
        arb_sub(L->R + i, X + i, L->xbar + i, L->prec);
    }
    L->active = 1;
}

/* The hull xbar + Bm R, intersected into X (X must already enclose the set). */
static void lohner_hull(arb_ptr X, lohner_struct *L)
{
    for (int i = 0; i < 4; i++)
    {
        arb_dot(L->v + i, L->xbar + i, 0, arb_mat_entry(L->Bm, i, 0), 1, L->R, 1, 4, L->prec);
        if (!arb_intersection(X + i, X + i, L->v + i, L->prec))
            arb_set(X + i, L->v + i);  /* cannot happen for correct enclosures */
    }
}

/* The matrix enclosure VB of DPhi over the step (Picard test), J over N. */
static int lohner_vb(lohner_struct *L, const model_arb_struct *M, arb_srcptr N, const arb_t T)
{
    const slong prec = L->prec;
    arb_t U;
    arb_struct g[2], H[3];
    arb_init(U);
    arb_init(g + 0); arb_init(g + 1);
    for (int i = 0; i < 3; i++)
        arb_init(H + i);
    model_arb_eval(U, g, H, M, N + 0, N + 1, prec);
    arb_mat_zero(L->J);
    arb_inv(arb_mat_entry(L->J, 0, 2), M->mu, prec);
    arb_set(arb_mat_entry(L->J, 1, 3), arb_mat_entry(L->J, 0, 2));
    arb_neg(arb_mat_entry(L->J, 2, 0), H + 0);
    arb_neg(arb_mat_entry(L->J, 2, 1), H + 1);
    arb_neg(arb_mat_entry(L->J, 3, 0), H + 1);
    arb_neg(arb_mat_entry(L->J, 3, 1), H + 2);
    arb_mat_scalar_mul_arb(L->J, L->J, T, prec);   /* [0, h] J */
    int ok = 0;
    arb_mat_one(L->W);
    for (int it = 0; it < 12 && !ok; it++)
    {
        arb_mat_mul(L->T, L->J, L->W, prec);
        for (int i = 0; i < 4; i++)
            arb_add_ui(arb_mat_entry(L->T, i, i), arb_mat_entry(L->T, i, i), 1, prec);
        ok = 1;
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
                if (!arb_contains(arb_mat_entry(L->W, i, j), arb_mat_entry(L->T, i, j)))
                    ok = 0;
        if (ok)
            arb_mat_set(L->VB, L->T);
        else
            for (int i = 0; i < 4; i++)
                for (int j = 0; j < 4; j++)
                {
                    arb_ptr w = arb_mat_entry(L->W, i, j);
                    arb_union(w, w, arb_mat_entry(L->T, i, j), prec);
                    inflate(w, prec);
                    inflate(w, prec);
                }
    }
    if (!ok && L->gronwall)
    {
        /* DPhi' = J DPhi, DPhi(0) = I: entrywise |DPhi(tau) - I| <= exp(|[0,h] J|) - I
           (majorant of the Picard series), |.| the entrywise upper bounds */
        arf_t u;
        arf_init(u);
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
            {
                arb_get_abs_ubound_arf(u, arb_mat_entry(L->J, i, j), prec);
                arb_set_arf(arb_mat_entry(L->W, i, j), u);
            }
        arb_mat_exp(L->T, L->W, prec);
        ok = 1;
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
            {
                arb_ptr t = arb_mat_entry(L->T, i, j), v = arb_mat_entry(L->VB, i, j);
                if (i == j)
                    arb_sub_ui(t, t, 1, prec);
                arb_get_abs_ubound_arf(u, t, prec);
                arb_zero(v);
                arb_add_error_arf(v, u);
                if (i == j)
                    arb_add_ui(v, v, 1, prec);
                if (!arb_is_finite(v))
                    ok = 0;
            }
        arf_clear(u);
    }
    arb_clear(U);
    arb_clear(g + 0); arb_clear(g + 1);
    for (int i = 0; i < 3; i++)
        arb_clear(H + i);
    return ok;
}

/* Q of the QR factorisation of mid(AB) (double Gram-Schmidt, columns sorted by
   |column| rad(R_j)); Q is exact, its inverse a ball matrix. 0 if degenerate. */
static int lohner_qr(lohner_struct *L)
{
    double a[4][4], q[4][4], wgt[4];
    int perm[4] = { 0, 1, 2, 3 };
    for (int j = 0; j < 4; j++)
    {
        double nn = 0;
        for (int i = 0; i < 4; i++)
        {
            a[i][j] = arf_get_d(arb_midref(arb_mat_entry(L->AB, i, j)), ARF_RND_NEAR);
            nn += a[i][j] * a[i][j];
        }
        wgt[j] = sqrt(nn) * (mag_get_d(arb_radref(L->R + j)) + 1e-300);
    }
    for (int i = 0; i < 4; i++)
        for (int j = i + 1; j < 4; j++)
            if (wgt[perm[j]] > wgt[perm[i]])
            {
                int t = perm[i];
                perm[i] = perm[j];
                perm[j] = t;
            }
    for (int c = 0; c < 4; c++)
    {
        double v[4];
        for (int i = 0; i < 4; i++)
            v[i] = a[i][perm[c]];
        for (int pass = 0; pass < 2; pass++)
            for (int b = 0; b < c; b++)
            {
                double d = 0;
                for (int i = 0; i < 4; i++)
                    d += q[i][b] * v[i];
                for (int i = 0; i < 4; i++)
                    v[i] -= d * q[i][b];
            }
        double nn = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
        if (!(nn > 1e-200) || !isfinite(nn))
            return 0;
        for (int i = 0; i < 4; i++)
            q[i][c] = v[i] / nn;
    }
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            arb_set_d(arb_mat_entry(L->Q, i, j), q[i][j]);
    return arb_mat_inv(L->Qi, L->Q, L->prec);
}

/* After valid_step from the hull X0 (S->rem, S->N, h set): the Lohner update;
   X1 (the direct step's box) is intersected with the new hull. 1 on success;
   0 leaves the set as the box X1 (restart). */
static int lohner_step(lohner_struct *L, stepper_struct *S, const model_arb_struct *M, arb_ptr X1,
                       arb_srcptr X0, double rscale)
{
    const slong K = S->K, K1 = L->K1, prec = L->prec;
    /* y = Phi(xbar, h) */
    if (!taylor_core(L->pc, K + 1, &S->C, L->xbar, K, prec))
        return 0;
    for (int i = 0; i < 4; i++)
    {
        arb_srcptr c = L->pc + i * (K + 1);
        arb_set(L->y + i, c + K);
        for (slong k = K - 1; k >= 0; k--)
        {
            arb_mul(L->y + i, L->y + i, S->hb, prec);
            arb_add(L->y + i, L->y + i, c + k, prec);
        }
        arb_add(L->y + i, L->y + i, S->rem + i, prec);
    }
    /* A = DPhi(X0, h) */
    if (!lohner_vb(L, M, S->N, S->T))
        return 0;
    if (!dyn_valid_c1_taylor(NULL, L->dc0, L->C1, X0, K1)
        || !dyn_valid_c1_taylor(NULL, L->dcB, L->C1, S->N, K1 + 1))
        return 0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
        {
            arb_srcptr c = L->dc0 + (4 * i + j) * (K1 + 1);
            arb_ptr a = arb_mat_entry(L->A, i, j);
            arb_set(a, c + K1);
            for (slong k = K1 - 1; k >= 0; k--)
            {
                arb_mul(a, a, S->hb, prec);
                arb_add(a, a, c + k, prec);
            }
            arb_set(arb_mat_entry(L->T, i, j), L->dcB + (4 * i + j) * (K1 + 2) + K1 + 1);
        }
    arb_mat_mul(L->W, L->T, L->VB, prec);
    arb_pow_ui(S->tmp, S->hb, K1 + 1, prec);
    if (rscale != 1.0)
    {
        /* TEST HOOK: the same deliberately wrong remainder */
        arb_t sc;
        arb_init(sc);
        arb_set_d(sc, rscale);
        arb_mul(S->tmp, S->tmp, sc, prec);
        arb_clear(sc);
    }
    arb_mat_scalar_mul_arb(L->W, L->W, S->tmp, prec);
    arb_mat_add(L->A, L->A, L->W, prec);
    arb_mat_mul(L->AB, L->A, L->Bm, prec);
    /* new representation */
    if (!lohner_qr(L))
        return 0;
    for (int i = 0; i < 4; i++)
    {
        arb_set_arf(L->xbar + i, arb_midref(L->y + i));
        arb_sub(L->v + i, L->y + i, L->xbar + i, prec);   /* y - xbar' */
    }
    arb_mat_mul(L->T, L->Qi, L->AB, prec);
    for (int i = 0; i < 4; i++)
    {
        arb_dot(L->y + i, NULL, 0, arb_mat_entry(L->T, i, 0), 1, L->R, 1, 4, prec);
        arb_dot(L->y + i, L->y + i, 0, arb_mat_entry(L->Qi, i, 0), 1, L->v, 1, 4, prec);
    }
    for (int i = 0; i < 4; i++)
        arb_swap(L->R + i, L->y + i);
    arb_mat_set(L->Bm, L->Q);
    lohner_hull(X1, L);
    return 1;
}

/* Energy tightening (never replacing): every exact state in X has H = H0 for
   some H0 in the ball, so p_i^2 = 2 mu (H0 - U(x, y)) - p_j^2 with U over the
   position box; for the momentum component i of larger magnitude with a
   proven sign, p_i is intersected with sign * sqrt(that). */
static void energy_tighten(arb_ptr X, const model_arb_t M, const arb_t H0, slong prec)
{
    int i = ub_abs(X + 2) >= ub_abs(X + 3) ? 2 : 3, j = 5 - i;
    int sg = arb_is_positive(X + i) ? 1 : (arb_is_negative(X + i) ? -1 : 0);
    arb_t U, v;
    if (sg == 0)
        return;
    arb_init(U);
    arb_init(v);
    model_arb_eval(U, NULL, NULL, M, X + 0, X + 1, prec);
    arb_sub(v, H0, U, prec);
    arb_mul(v, v, M->mu, prec);
    arb_mul_2exp_si(v, v, 1);
    arb_submul(v, X + j, X + j, prec);
    if (arb_is_positive(v))
    {
        arb_sqrt(v, v, prec);
        if (sg < 0)
            arb_neg(v, v);
        /* intersect only if it narrows (an empty intersection cannot happen for
           correct enclosures; then X is left unchanged and the energy check of
           the next step reports it) */
        if (mag_cmp(arb_radref(v), arb_radref(X + i)) < 0)
        {
            arb_t w;
            arb_init(w);
            if (arb_intersection(w, X + i, v, prec))
                arb_swap(w, X + i);
            arb_clear(w);
        }
    }
    arb_clear(U);
    arb_clear(v);
}

void dyn_valid_events_init(dyn_valid_events_t ev)
{
    memset(ev, 0, sizeof(*ev));
    arb_init(ev->E_max);
    arb_init(ev->E_lo);
    arf_init(ev->vmin + 0);
    arf_init(ev->vmin + 1);
}

void dyn_valid_events_clear(dyn_valid_events_t ev)
{
    arb_clear(ev->E_max);
    arb_clear(ev->E_lo);
    arf_clear(ev->vmin + 0);
    arf_clear(ev->vmin + 1);
}

void dyn_valid_events_prepare(dyn_valid_events_t ev, const foilx_params_t p, const arb_t E_lo,
                              const arb_t E_max, const dyn_valid_opts_t o)
{
    model_arb_t M;
    model_arb_init(M, p, o->prec);
    arb_set(ev->E_max, E_max);
    arb_set(ev->E_lo, E_lo);
    for (int k = 0; k < 2; k++)
    {
        ev->lemma[k] = 0;
        ev->gap[k] = 0;
        for (double g = o->contact_gap; g >= 1e-8 * o->contact_gap && !ev->lemma[k]; g *= 0.25)
            if (capture_lemma(M, k, g, E_max, ev->vmin + k, o->prec))
            {
                ev->lemma[k] = 1;
                ev->gap[k] = g;
            }
    }
    ev->r_esc = arb_is_positive(E_lo) ? dyn_valid_escape_radius(M, E_lo, o->prec) : 0;
    model_arb_clear(M);
}

int dyn_valid_outcome(dyn_valid_result_t res, const foilx_params_t p, arb_srcptr state0,
                      const dyn_valid_opts_t o)
{
    return dyn_valid_outcome_ev(res, p, state0, o, NULL, NULL, NULL);
}

int dyn_valid_outcome_obs(dyn_valid_result_t res, const foilx_params_t p, arb_srcptr state0,
                          const dyn_valid_opts_t o, dyn_valid_observer obs, void *arg)
{
    return dyn_valid_outcome_ev(res, p, state0, o, NULL, obs, arg);
}

int dyn_valid_outcome_ev(dyn_valid_result_t res, const foilx_params_t p, arb_srcptr state0,
                         const dyn_valid_opts_t o, const dyn_valid_events_t ev,
                         dyn_valid_observer obs, void *arg)
{
    const slong prec = o->prec, K = o->order < 2 ? 2 : (o->order > 60 ? 60 : o->order);
    model_arb_t M;
    stepper_struct S;
    arb_struct X[4], X1[4], B[4];
    arb_t H, Emax, Elo, t0b, t1b, D, vr, hi, tmp, R2g;
    arf_t t, h, tmax, lo_c, hi_c, hu;
    int lemma[2] = { 0, 0 };
    arf_struct vmin[2];
    double gapk[2] = { 0, 0 };
    int contact = -1;
    long refine = 0;
    double hlast = 0;

    model_arb_init(M, p, prec);
    stepper_init(&S, M, K, prec);
    lohner_struct L;
    const int lohner = o->method == DYN_VALID_LOHNER;
    if (lohner)
        lohner_init(&L, M, K, prec);
    for (int i = 0; i < 4; i++)
    {
        arb_init(X + i); arb_init(X1 + i); arb_init(B + i);
        arb_set(X + i, state0 + i);
    }
    arb_init(H); arb_init(Emax); arb_init(Elo); arb_init(t0b); arb_init(t1b); arb_init(D);
    arb_init(vr); arb_init(hi); arb_init(tmp); arb_init(R2g);
    arf_init(t); arf_init(h); arf_init(tmax); arf_init(lo_c); arf_init(hi_c); arf_init(hu);
    arf_init(vmin + 0); arf_init(vmin + 1);

    res->status = DYN_VALID_UNDECIDED;
    res->reason = NULL;
    res->nsteps = 0;
    res->gap = 0;
    res->r_esc = 0;
    res->max_rad = state_rad(X);
    arb_zero(res->t);
    arb_zero(res->t_state);
    for (int i = 0; i < 4; i++)
        arb_set(res->s + i, X + i);

    if (!taylor_core(S.c0, K + 1, &S.C, X, K, prec))
    {
        res->status = DYN_VALID_FAILED;
        res->reason = "the initial box is not proven to lie in the physical domain";
        goto done;
    }
    model_arb_hamiltonian(res->H0, M, X, prec);
    {
        arf_t u;
        arf_init(u);
        arb_get_ubound_arf(u, res->H0, prec);
        arb_set_arf(Emax, u);
        arb_get_lbound_arf(u, res->H0, prec);
        arb_set_arf(Elo, u);
        arf_clear(u);
    }
    /* Shared event data (the lemma for E <= ev->E_max holds for this box when
       its energy is below; the escape radius for E >= ev->E_lo likewise). */
    if (ev != NULL && arb_le(Emax, ev->E_max))
        for (int k = 0; k < 2; k++)
        {
            lemma[k] = ev->lemma[k];
            gapk[k] = ev->gap[k];
            arf_set(vmin + k, ev->vmin + k);
        }
    else
        for (int k = 0; k < 2; k++)
            for (double g = o->contact_gap; g >= 1e-8 * o->contact_gap && !lemma[k]; g *= 0.25)
                if (capture_lemma(M, k, g, Emax, vmin + k, prec))
                {
                    lemma[k] = 1;
                    gapk[k] = g;
                }
    if (ev != NULL && arb_is_positive(ev->E_lo) && arb_ge(Elo, ev->E_lo))
        res->r_esc = ev->r_esc;
    else
        res->r_esc = dyn_valid_escape_radius(M, Elo, prec);
    arf_set_d(tmax, o->tmax);
    arf_zero(t);

    for (;;)
    {
        double tol = o->step_tol * state_scale(X);
        if (res->nsteps >= o->max_steps)
        {
            res->reason = "step budget exhausted";
            break;
        }
        if (arf_cmp(t, tmax) >= 0)
        {
            res->reason = "time limit reached";
            break;
        }
        /* proposed step, capped at tmax - t */
        arf_sub(hu, tmax, t, 53, ARF_RND_DOWN);
        /* the Taylor estimate, but at most 1.5 times the last accepted step
           (the Picard test, not the remainder, usually limits the step) */
        propose_h(h, &S, tol, fmin(arf_get_d(hu, ARF_RND_DOWN), hlast > 0 ? 1.5 * hlast : 1e300));
        if (arf_cmp(h, hu) > 0)
            arf_set(h, hu);
        if (arf_is_zero(h) || !valid_step(&S, X1, B, h, X, tol, o->remainder_scale, 1))
        {
            res->reason = "no a priori enclosure (step size underflow)";
            break;
        }
        if (lohner)
        {
            /* the set is the Lohner parallelepiped; on a failed update it
               restarts from the direct step's box */
            if (!L.active)
                lohner_start(&L, X);
            if (!lohner_step(&L, &S, M, X1, X, o->remainder_scale))
                L.active = 0;
        }
        arb_set_arf(t0b, t);
        hlast = arf_get_d(h, ARF_RND_DOWN);
        arf_add(t, t, h, ARF_PREC_EXACT, ARF_RND_DOWN);
        arb_set_arf(t1b, t);
        res->nsteps++;
        for (int i = 0; i < 4; i++)
            arb_set(X + i, X1 + i);
        res->max_rad = fmax(res->max_rad, state_rad(X));
        /* the energy is conserved: disjoint balls would be a bug (the observer
           still sees the step, so that a test can compare it) */
        model_arb_hamiltonian(H, M, X, prec);
        int energy_ok = arb_overlaps(H, res->H0);
        if (energy_ok && o->energy_tighten)
            energy_tighten(X, M, res->H0, prec);
        if (obs != NULL && obs(arg, t0b, t1b, B, X))
        {
            res->reason = "stopped";
            break;
        }
        if (!energy_ok)
        {
            res->status = DYN_VALID_FAILED;
            res->reason = "energy check failed (internal error)";
            break;
        }
        if (contact < 0)
        {
            arb_set(res->t_state, t1b);
            for (int i = 0; i < 4; i++)
                arb_set(res->s + i, X + i);
        }
        if (state_relrad(X) > o->max_rad)
        {
            res->reason = "enclosure radius exceeds max_rad";
            break;
        }
        /* next coefficients (also proves X in the domain) */
        if (!taylor_core(S.c0, K + 1, &S.C, X, K, prec))
        {
            res->reason = "state enclosure meets a contact disc";
            break;
        }
        /* contact with source k */
        for (int k = 0; k < 2; k++)
        {
            if (!lemma[k] || (contact >= 0 && contact != k))
                continue;
            /* D = d_k^2, vr = (z - s_k).p, inside: D < R^2 (1 + g)^2 */
            if (k == 0)
                arb_add(tmp, X + 0, M->a, prec);
            else
                arb_sub(tmp, X + 0, M->a, prec);
            arb_mul(vr, tmp, X + 2, prec);
            arb_addmul(vr, X + 1, X + 3, prec);
            arb_mul(D, tmp, tmp, prec);
            arb_addmul(D, X + 1, X + 1, prec);
            arb_set_d(R2g, gapk[k]);
            arb_add_ui(R2g, R2g, 1, prec);
            arb_mul(R2g, R2g, M->R, prec);
            arb_mul(R2g, R2g, R2g, prec);
            if (!(arb_lt(D, R2g) && arb_is_negative(vr)))
                continue;
            /* T* <= t + (d - R)/|d'|, d' = vr/(mu d) */
            arb_sqrt(tmp, D, prec);
            arb_sub(hi, tmp, M->R, prec);
            arb_mul(hi, hi, tmp, prec);
            arb_mul(hi, hi, M->mu, prec);
            arb_div(hi, hi, vr, prec);
            arb_neg(hi, hi);
            arb_add(hi, hi, t1b, prec);
            arb_get_ubound_arf(hu, hi, prec);
            if (!arb_is_finite(hi))
                continue;
            if (contact < 0 || arf_cmp(hu, hi_c) < 0)
                arf_set(hi_c, hu);
            /* T* >= t + (lower bound of the fall time from d, energy argument) */
            {
                arf_t eps, L;
                arf_init(eps);
                arf_init(L);
                arb_sub(tmp, tmp, M->R, prec);
                arb_get_lbound_arf(eps, tmp, prec);
                fall_time_lower(L, M, k, eps, Emax, vmin + k, prec);
                arf_add(L, L, t, prec, ARF_RND_DOWN);
                if (contact < 0 || arf_cmp(L, lo_c) > 0)
                    arf_set(lo_c, L);
                arf_clear(eps);
                arf_clear(L);
            }
            if (contact < 0)
                res->gap = gapk[k];
            contact = k;
            arb_set(res->t_state, t1b);
            for (int i = 0; i < 4; i++)
                arb_set(res->s + i, X + i);
        }
        if (contact >= 0)
        {
            if (arf_cmp(lo_c, t) < 0)
                arf_set(lo_c, t);  /* the solution exists with d > R up to t */
            if (arf_cmp(lo_c, hi_c) > 0)
            {
                res->status = DYN_VALID_FAILED;
                res->reason = "contact-time bounds crossed (internal error)";
                break;
            }
            arf_sub(hu, hi_c, lo_c, 53, ARF_RND_UP);
            if (arf_get_d(hu, ARF_RND_UP) < 2 * o->t_tol)
                break;
            if (++refine > o->refine_steps)
            {
                res->reason = "refine_steps reached";
                break;
            }
            continue;
        }
        /* escape */
        if (res->r_esc > 0)
        {
            arb_mul(D, X + 0, X + 0, prec);
            arb_addmul(D, X + 1, X + 1, prec);
            arb_mul(vr, X + 0, X + 2, prec);
            arb_addmul(vr, X + 1, X + 3, prec);
            arb_set_d(tmp, res->r_esc);
            arb_mul(tmp, tmp, tmp, prec);
            if (arb_gt(D, tmp) && arb_is_positive(vr))
            {
                res->status = DYN_VALID_ESCAPES;
                arb_set(res->t, t1b);
                break;
            }
        }
    }
    if (contact >= 0 && res->status != DYN_VALID_FAILED)
    {
        /* whatever stopped the refinement, the interval found is proven */
        res->status = contact == 0 ? DYN_VALID_FALLS_LEFT : DYN_VALID_FALLS_RIGHT;
        /* reason: why the refinement of the contact-time ball stopped (NULL: t_tol reached) */
        arb_set_interval_arf(res->t, lo_c, hi_c, prec);
    }
    else if (res->status == DYN_VALID_UNDECIDED)
        arb_set_arf(res->t, t);
    if (res->status == DYN_VALID_UNDECIDED && res->reason == NULL)
        res->reason = "undecided";
done:
    model_arb_clear(M);
    stepper_clear(&S);
    if (lohner)
        lohner_clear(&L, K);
    for (int i = 0; i < 4; i++)
    {
        arb_clear(X + i); arb_clear(X1 + i); arb_clear(B + i);
    }
    arb_clear(H); arb_clear(Emax); arb_clear(Elo); arb_clear(t0b); arb_clear(t1b); arb_clear(D);
    arb_clear(vr); arb_clear(hi); arb_clear(tmp); arb_clear(R2g);
    arf_clear(t); arf_clear(h); arf_clear(tmax); arf_clear(lo_c); arf_clear(hi_c); arf_clear(hu);
    arf_clear(vmin + 0); arf_clear(vmin + 1);
    return res->status;
}

/* ---------------------------------------------------------------------------
   The flow of a box with one tangent vector (dyn_valid_c1.h), for the
   periodic-orbit proofs. Lohner steps for the state; the tangent
   v_k ⊇ DPhi(x0, t_k) v0 (every x0 in X0) is kept in the same coordinates,
   v_k = c_k + Bm_k r_k (c_k an exact point): with A_k ⊇ DPhi(hull_k, h_k)
   (Phi(x0, t_k) lies in hull_k, chain rule), c' = mid(A c),
   r' = (Qi A Bm) r + Qi (A c - c'), so the interval product is never formed
   (it wraps: the first attempt multiplied the 4 x 4 matrices and failed).
   Over the window [T, T + dT]: Phi(x0, t) in the steps' a priori boxes N and
   DPhi(x0, t) v0 = DPhi(Phi(x0, t_k), s) DPhi(x0, t_k) v0 in VB_k v_k.
   --------------------------------------------------------------------------- */

static void lohner_set_k1(lohner_struct *L, const model_arb_struct *M, slong K1)
{
    dyn_valid_c1_free(L->C1);
    _arb_vec_clear(L->dc0, 16 * (L->K1 + 1));
    _arb_vec_clear(L->dcB, 16 * (L->K1 + 2));
    L->K1 = K1;
    L->C1 = dyn_valid_c1_new(M, K1 + 1, L->prec);
    L->dc0 = _arb_vec_init(16 * (K1 + 1));
    L->dcB = _arb_vec_init(16 * (K1 + 2));
}

int dyn_valid_flow_tangent(arb_ptr X1, arb_ptr V1, arb_ptr Nw, arb_ptr Vw, const foilx_params_t p,
                           arb_srcptr X0, arb_srcptr v0, const arf_t T, const arf_t dT,
                           const dyn_valid_opts_t o, dyn_valid_observer obs, void *arg,
                           long *nsteps, double *max_rad, const char **reason)
{
    const slong prec = o->prec, K = o->order < 2 ? 2 : (o->order > 60 ? 60 : o->order);
    model_arb_t M;
    stepper_struct S;
    lohner_struct L;
    arb_struct X[4], Y[4], B[4], c[4], r[4], w[4], vh[4], t4[4];
    arf_t t, h, left;
    arb_t t0b, t1b;
    int ok = 0, phase = 0, first = 1;
    long steps = 0;
    double hlast = 0;
    *reason = NULL;
    model_arb_init(M, p, prec);
    stepper_init(&S, M, K, prec);
    lohner_init(&L, M, K, prec);
    L.gronwall = 1;
    /* the tangent is an output: its series to order min(K, 12) (K1 = 6 is enough
       for the state, where A only multiplies the small box R) */
    lohner_set_k1(&L, M, K < 12 ? K : 12);
    arf_init(t); arf_init(h); arf_init(left);
    arb_init(t0b); arb_init(t1b);
    for (int i = 0; i < 4; i++)
    {
        arb_init(X + i); arb_init(Y + i); arb_init(B + i); arb_init(c + i); arb_init(r + i);
        arb_init(w + i); arb_init(vh + i); arb_init(t4 + i);
        arb_set(X + i, X0 + i);
        arb_set_arf(c + i, arb_midref(v0 + i));
        arb_sub(r + i, v0 + i, c + i, prec);   /* Bm = I at the start */
    }
    if (arf_sgn(T) < 0 || (dT != NULL && arf_sgn(dT) < 0))
    {
        *reason = "negative time";
        goto done;
    }
    arf_zero(t);
    lohner_start(&L, X);
    for (;;)
    {
        /* phase 0: [0, T]; phase 1: [T, T + dT] (t counts from T) */
        arf_sub(left, phase == 0 ? T : dT, t, ARF_PREC_EXACT, ARF_RND_DOWN);
        if (arf_sgn(left) <= 0)
        {
            if (phase == 0)
            {
                for (int i = 0; i < 4; i++)
                {
                    arb_set(X1 + i, X + i);
                    arb_dot(V1 + i, c + i, 0, arb_mat_entry(L.Bm, i, 0), 1, r, 1, 4, prec);
                }
                if (dT == NULL || arf_is_zero(dT))
                {
                    ok = 1;
                    break;
                }
                phase = 1;
                arf_zero(t);
                continue;
            }
            ok = 1;
            break;
        }
        if (++steps > o->max_steps)
        {
            *reason = "step budget exhausted";
            break;
        }
        if (!taylor_core(S.c0, K + 1, &S.C, X, K, prec))
        {
            *reason = "state enclosure meets a contact disc";
            break;
        }
        double tol = o->step_tol * state_scale(X);
        propose_h(h, &S, tol, hlast > 0 ? 1.5 * hlast : 1e300);
        if (arf_cmp(h, left) > 0)
            arf_set(h, left);
        if (arf_is_zero(h) || !valid_step(&S, Y, B, h, X, tol, o->remainder_scale, 1))
        {
            *reason = "no a priori enclosure (step size underflow)";
            break;
        }
        /* the tangent hull before the step (Bm is replaced by the step) */
        for (int i = 0; i < 4; i++)
            arb_dot(vh + i, c + i, 0, arb_mat_entry(L.Bm, i, 0), 1, r, 1, 4, prec);
        if (!lohner_step(&L, &S, M, Y, X, o->remainder_scale))
        {
            *reason = "Lohner step failed (degenerate QR or no matrix enclosure)";
            break;
        }
        /* L.A ⊇ DPhi(X, h), L.T = Qi A Bm_old, L.Qi, L.Bm = Q new */
        for (int i = 0; i < 4; i++)
            arb_dot(w + i, NULL, 0, arb_mat_entry(L.A, i, 0), 1, c, 1, 4, prec);
        for (int i = 0; i < 4; i++)
        {
            arb_set_arf(c + i, arb_midref(w + i));
            arb_sub(w + i, w + i, c + i, prec);
        }
        for (int i = 0; i < 4; i++)
        {
            arb_dot(t4 + i, NULL, 0, arb_mat_entry(L.T, i, 0), 1, r, 1, 4, prec);
            arb_dot(t4 + i, t4 + i, 0, arb_mat_entry(L.Qi, i, 0), 1, w, 1, 4, prec);
        }
        for (int i = 0; i < 4; i++)
            arb_swap(r + i, t4 + i);
        if (phase == 1)
        {
            for (int i = 0; i < 4; i++)
            {
                arb_dot(w + i, NULL, 0, arb_mat_entry(L.VB, i, 0), 1, vh, 1, 4, prec);
                if (first)
                {
                    arb_set(Nw + i, S.N + i);
                    arb_set(Vw + i, w + i);
                }
                else
                {
                    arb_union(Nw + i, Nw + i, S.N + i, prec);
                    arb_union(Vw + i, Vw + i, w + i, prec);
                }
            }
            first = 0;
        }
        hlast = arf_get_d(h, ARF_RND_DOWN);
        if (obs != NULL)
        {
            arb_set_arf(t0b, t);
            if (phase == 1)
                arb_add_arf(t0b, t0b, T, ARF_PREC_EXACT);
            arb_add_arf(t1b, t0b, h, ARF_PREC_EXACT);
        }
        arf_add(t, t, h, ARF_PREC_EXACT, ARF_RND_DOWN);
        for (int i = 0; i < 4; i++)
            arb_set(X + i, Y + i);
        if (obs != NULL && obs(arg, t0b, t1b, S.N, X))
        {
            *reason = "stopped by the observer";
            break;
        }
        if (max_rad != NULL)
            *max_rad = fmax(*max_rad, fmax(state_rad(X), state_rad(S.N)));
        if (state_relrad(X) > o->max_rad)
        {
            *reason = "enclosure radius exceeds max_rad";
            break;
        }
    }
done:
    if (nsteps != NULL)
        *nsteps += steps;
    model_arb_clear(M);
    stepper_clear(&S);
    lohner_clear(&L, K);
    arf_clear(t); arf_clear(h); arf_clear(left);
    arb_clear(t0b); arb_clear(t1b);
    for (int i = 0; i < 4; i++)
    {
        arb_clear(X + i); arb_clear(Y + i); arb_clear(B + i); arb_clear(c + i); arb_clear(r + i);
        arb_clear(w + i); arb_clear(vh + i); arb_clear(t4 + i);
    }
    return ok;
}
