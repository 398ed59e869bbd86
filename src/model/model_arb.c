#include "model.h"
#include "jet.h"

void model_arb_init(model_arb_t M, const foilx_params_t p, slong prec)
{
    arb_init(M->a); arb_init(M->q1); arb_init(M->q2); arb_init(M->R);
    arb_init(M->rho); arb_init(M->m); arb_init(M->mu); arb_init(M->c);
    arb_set_fmpq(M->a, p->a, prec);
    arb_set_fmpq(M->q1, p->q1, prec);
    arb_set_fmpq(M->q2, p->q2, prec);
    arb_set_fmpq(M->R, p->R, prec);
    arb_set_fmpq(M->rho, p->rho, prec);
    arb_set_fmpq(M->m, p->m, prec);
    arb_const_pi(M->c, prec);
    arb_mul(M->mu, M->R, M->R, prec);
    arb_mul(M->mu, M->mu, M->c, prec);
    arb_mul(M->mu, M->mu, M->rho, prec);
    arb_add(M->mu, M->mu, M->m, prec);
    arb_mul_2exp_si(M->c, M->c, 2);
    arb_div(M->c, M->rho, M->c, prec);
}

void model_arb_clear(model_arb_t M)
{
    arb_clear(M->a); arb_clear(M->q1); arb_clear(M->q2); arb_clear(M->R);
    arb_clear(M->rho); arb_clear(M->m); arb_clear(M->mu); arb_clear(M->c);
}

/* (1.4), term by term as printed, in ball jets. */
static void potential_jet(jet_arb_t U, const model_arb_t M, const arb_t x0, const arb_t y0, slong prec)
{
    jet_arb_t x, y, R2, one, t, D1, D2, num3, L;
    arb_t s;
    jet_arb_init(x); jet_arb_init(y); jet_arb_init(R2); jet_arb_init(one); jet_arb_init(t);
    jet_arb_init(D1); jet_arb_init(D2); jet_arb_init(num3); jet_arb_init(L);
    arb_init(s);

    jet_arb_set_var_x(x, x0);
    jet_arb_set_var_y(y, y0);
    arb_mul(s, M->R, M->R, prec);
    jet_arb_set_const(R2, s);
    arb_one(s);
    jet_arb_set_const(one, s);

    /* D1 = (x + a)^2 + y^2, D2 = (x - a)^2 + y^2 */
    jet_arb_set_const(t, M->a);
    jet_arb_add(D1, x, t, prec);
    jet_arb_mul(D1, D1, D1, prec);
    jet_arb_sub(D2, x, t, prec);
    jet_arb_mul(D2, D2, D2, prec);
    jet_arb_mul(t, y, y, prec);
    jet_arb_add(D1, D1, t, prec);
    jet_arb_add(D2, D2, t, prec);

    /* num3 = R^4 - 2 R^2 (x^2 + y^2 - a^2) */
    jet_arb_mul(num3, x, x, prec);
    jet_arb_add(num3, num3, t, prec);
    arb_mul(s, M->a, M->a, prec);
    jet_arb_set_const(t, s);
    jet_arb_sub(num3, num3, t, prec);
    jet_arb_mul(num3, num3, R2, prec);
    arb_set_si(s, -2);
    jet_arb_scale(num3, num3, s, prec);
    jet_arb_mul(t, R2, R2, prec);
    jet_arb_add(num3, num3, t, prec);

    /* q1^2 ln(1 - R^2/D1) */
    jet_arb_div(L, R2, D1, prec);
    jet_arb_sub(L, one, L, prec);
    jet_arb_log(L, L, prec);
    arb_mul(s, M->q1, M->q1, prec);
    jet_arb_scale(U, L, s, prec);
    /* q2^2 ln(1 - R^2/D2) */
    jet_arb_div(L, R2, D2, prec);
    jet_arb_sub(L, one, L, prec);
    jet_arb_log(L, L, prec);
    arb_mul(s, M->q2, M->q2, prec);
    jet_arb_scale(L, L, s, prec);
    jet_arb_add(U, U, L, prec);
    /* q1 q2 ln(1 + num3 / (D1 D2)) */
    jet_arb_mul(t, D1, D2, prec);
    jet_arb_div(L, num3, t, prec);
    jet_arb_add(L, one, L, prec);
    jet_arb_log(L, L, prec);
    arb_mul(s, M->q1, M->q2, prec);
    jet_arb_scale(L, L, s, prec);
    jet_arb_add(U, U, L, prec);

    jet_arb_scale(U, U, M->c, prec);

    jet_arb_clear(x); jet_arb_clear(y); jet_arb_clear(R2); jet_arb_clear(one); jet_arb_clear(t);
    jet_arb_clear(D1); jet_arb_clear(D2); jet_arb_clear(num3); jet_arb_clear(L);
    arb_clear(s);
}

void model_arb_eval(arb_t U, arb_ptr grad, arb_ptr hess, const model_arb_t M,
                    const arb_t x, const arb_t y, slong prec)
{
    jet_arb_t j;
    jet_arb_init(j);
    potential_jet(j, M, x, y, prec);
    if (U != NULL)
        arb_set(U, j + 0);
    if (grad != NULL)
    {
        arb_set(grad + 0, j + 1);
        arb_set(grad + 1, j + 2);
    }
    if (hess != NULL)
    {
        arb_set(hess + 0, j + 3);
        arb_set(hess + 1, j + 4);
        arb_set(hess + 2, j + 5);
    }
    jet_arb_clear(j);
}

int model_arb_box_in_domain(const model_arb_t M, const arb_t x, const arb_t y, slong prec)
{
    arb_t d, t, R2;
    int ok;
    arb_init(d); arb_init(t); arb_init(R2);
    arb_mul(R2, M->R, M->R, prec);
    arb_mul(t, y, y, prec);
    arb_add(d, x, M->a, prec);
    arb_mul(d, d, d, prec);
    arb_add(d, d, t, prec);
    ok = arb_gt(d, R2);
    if (ok)
    {
        arb_sub(d, x, M->a, prec);
        arb_mul(d, d, d, prec);
        arb_add(d, d, t, prec);
        ok = arb_gt(d, R2);
    }
    arb_clear(d); arb_clear(t); arb_clear(R2);
    return ok;
}

void model_arb_hamiltonian(arb_t H, const model_arb_t M, arb_srcptr s, slong prec)
{
    arb_t k;
    arb_init(k);
    model_arb_eval(H, NULL, NULL, M, s + 0, s + 1, prec);
    arb_mul(k, s + 2, s + 2, prec);
    arb_addmul(k, s + 3, s + 3, prec);
    arb_div(k, k, M->mu, prec);
    arb_mul_2exp_si(k, k, -1);
    arb_add(H, H, k, prec);
    arb_clear(k);
}

void model_arb_rhs(arb_ptr ds, const model_arb_t M, arb_srcptr s, slong prec)
{
    arb_struct g[2];
    arb_init(g + 0); arb_init(g + 1);
    model_arb_eval(NULL, g, NULL, M, s + 0, s + 1, prec);
    arb_div(ds + 0, s + 2, M->mu, prec);
    arb_div(ds + 1, s + 3, M->mu, prec);
    arb_neg(ds + 2, g + 0);
    arb_neg(ds + 3, g + 1);
    arb_clear(g + 0); arb_clear(g + 1);
}
