#include "jet.h"

enum { V, X, Y, XX, XY, YY };

void jet_arb_init(jet_arb_t j) { for (int i = 0; i < 6; i++) arb_init(j + i); }
void jet_arb_clear(jet_arb_t j) { for (int i = 0; i < 6; i++) arb_clear(j + i); }

void jet_arb_set_const(jet_arb_t j, const arb_t c)
{
    arb_set(j + V, c);
    for (int i = 1; i < 6; i++) arb_zero(j + i);
}

void jet_arb_set_var_x(jet_arb_t j, const arb_t x)
{
    jet_arb_set_const(j, x);
    arb_one(j + X);
}

void jet_arb_set_var_y(jet_arb_t j, const arb_t y)
{
    jet_arb_set_const(j, y);
    arb_one(j + Y);
}

void jet_arb_add(jet_arb_t r, const jet_arb_t a, const jet_arb_t b, slong prec)
{
    for (int i = 0; i < 6; i++) arb_add(r + i, a + i, b + i, prec);
}

void jet_arb_sub(jet_arb_t r, const jet_arb_t a, const jet_arb_t b, slong prec)
{
    for (int i = 0; i < 6; i++) arb_sub(r + i, a + i, b + i, prec);
}

void jet_arb_scale(jet_arb_t r, const jet_arb_t a, const arb_t c, slong prec)
{
    for (int i = 0; i < 6; i++) arb_mul(r + i, a + i, c, prec);
}

void jet_arb_mul(jet_arb_t r, const jet_arb_t a, const jet_arb_t b, slong prec)
{
    jet_arb_t t;
    jet_arb_init(t);
    arb_mul(t + V, a + V, b + V, prec);
    arb_mul(t + X, a + X, b + V, prec); arb_addmul(t + X, a + V, b + X, prec);
    arb_mul(t + Y, a + Y, b + V, prec); arb_addmul(t + Y, a + V, b + Y, prec);
    arb_mul(t + XX, a + XX, b + V, prec); arb_addmul(t + XX, a + V, b + XX, prec);
    arb_mul(t + XY, a + X, b + X, prec); arb_mul_2exp_si(t + XY, t + XY, 1);
    arb_add(t + XX, t + XX, t + XY, prec);
    arb_mul(t + YY, a + YY, b + V, prec); arb_addmul(t + YY, a + V, b + YY, prec);
    arb_mul(t + XY, a + Y, b + Y, prec); arb_mul_2exp_si(t + XY, t + XY, 1);
    arb_add(t + YY, t + YY, t + XY, prec);
    arb_mul(t + XY, a + XY, b + V, prec); arb_addmul(t + XY, a + X, b + Y, prec);
    arb_addmul(t + XY, a + Y, b + X, prec); arb_addmul(t + XY, a + V, b + XY, prec);
    for (int i = 0; i < 6; i++) arb_swap(r + i, t + i);
    jet_arb_clear(t);
}

/* r = f(a) for a scalar f with value f0 and derivatives f1, f2 at a.v. */
static void compose(jet_arb_t r, const jet_arb_t a, const arb_t f0, const arb_t f1,
                    const arb_t f2, slong prec)
{
    jet_arb_t t;
    jet_arb_init(t);
    arb_set(t + V, f0);
    arb_mul(t + X, f1, a + X, prec);
    arb_mul(t + Y, f1, a + Y, prec);
    arb_mul(t + XX, a + X, a + X, prec); arb_mul(t + XX, t + XX, f2, prec);
    arb_addmul(t + XX, f1, a + XX, prec);
    arb_mul(t + XY, a + X, a + Y, prec); arb_mul(t + XY, t + XY, f2, prec);
    arb_addmul(t + XY, f1, a + XY, prec);
    arb_mul(t + YY, a + Y, a + Y, prec); arb_mul(t + YY, t + YY, f2, prec);
    arb_addmul(t + YY, f1, a + YY, prec);
    for (int i = 0; i < 6; i++) arb_swap(r + i, t + i);
    jet_arb_clear(t);
}

void jet_arb_div(jet_arb_t r, const jet_arb_t a, const jet_arb_t b, slong prec)
{
    arb_t u, f1, f2;
    jet_arb_t inv;
    arb_init(u); arb_init(f1); arb_init(f2); jet_arb_init(inv);
    arb_inv(u, b + V, prec);
    arb_mul(f1, u, u, prec); arb_neg(f1, f1);
    arb_mul(f2, f1, u, prec); arb_mul_si(f2, f2, -2, prec);
    compose(inv, b, u, f1, f2, prec);
    jet_arb_mul(r, a, inv, prec);
    arb_clear(u); arb_clear(f1); arb_clear(f2); jet_arb_clear(inv);
}

void jet_arb_log(jet_arb_t r, const jet_arb_t a, slong prec)
{
    arb_t f0, u, f2;
    arb_init(f0); arb_init(u); arb_init(f2);
    arb_log(f0, a + V, prec);
    arb_inv(u, a + V, prec);
    arb_mul(f2, u, u, prec); arb_neg(f2, f2);
    compose(r, a, f0, u, f2, prec);
    arb_clear(f0); arb_clear(u); arb_clear(f2);
}
