/* Second-order jets in two variables: a value with its first and second
   partial derivatives, propagated exactly by the chain rule. jet_d_* is
   floating point; jet_arb_* is ball arithmetic. */
#ifndef FOILX_JET_H
#define FOILX_JET_H

#include <arb.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct { double v, x, y, xx, xy, yy; } jet_d;

jet_d jet_d_const(double c);
jet_d jet_d_var_x(double x);
jet_d jet_d_var_y(double y);
jet_d jet_d_add(jet_d a, jet_d b);
jet_d jet_d_sub(jet_d a, jet_d b);
jet_d jet_d_mul(jet_d a, jet_d b);
jet_d jet_d_scale(jet_d a, double c);
jet_d jet_d_div(jet_d a, jet_d b);
jet_d jet_d_log(jet_d a);

/* Jets in balls: arb_struct[6] in the order v, x, y, xx, xy, yy. */
typedef arb_struct jet_arb_struct;
typedef arb_struct jet_arb_t[6];

void jet_arb_init(jet_arb_t j);
void jet_arb_clear(jet_arb_t j);
void jet_arb_set_const(jet_arb_t j, const arb_t c);
void jet_arb_set_var_x(jet_arb_t j, const arb_t x);
void jet_arb_set_var_y(jet_arb_t j, const arb_t y);
/* Outputs may alias inputs. */
void jet_arb_add(jet_arb_t r, const jet_arb_t a, const jet_arb_t b, slong prec);
void jet_arb_sub(jet_arb_t r, const jet_arb_t a, const jet_arb_t b, slong prec);
void jet_arb_mul(jet_arb_t r, const jet_arb_t a, const jet_arb_t b, slong prec);
void jet_arb_scale(jet_arb_t r, const jet_arb_t a, const arb_t c, slong prec);
void jet_arb_div(jet_arb_t r, const jet_arb_t a, const jet_arb_t b, slong prec);
void jet_arb_log(jet_arb_t r, const jet_arb_t a, slong prec);

#ifdef __cplusplus
}
#endif

#endif
