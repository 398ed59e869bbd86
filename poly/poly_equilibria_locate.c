/* Where a point lies relative to the two contact discs, decided in balls;
   shared by the resultant core (poly_equilibria_grid.c) and the closed-form
   path (poly_equilibria_closed.c). */
#include "poly_equilibria_internal.h"

/* d = (x + s a)^2 + Y - R^2 */
static void disc_value(arb_t d, const arb_t x, const arb_t Y, const arb_t a, const arb_t R, int s, slong prec)
{
    arb_t t;
    arb_init(t);
    if (s > 0)
        arb_add(t, x, a, prec);
    else
        arb_sub(t, x, a, prec);
    arb_mul(d, t, t, prec);
    arb_add(d, d, Y, prec);
    arb_mul(t, R, R, prec);
    arb_sub(d, d, t, prec);
    arb_clear(t);
}

int poly_eq_locate(const arb_t x, const arb_t Y, const arb_t a, const arb_t R, slong prec)
{
    arb_t d1, d2;
    int r;
    arb_init(d1); arb_init(d2);
    disc_value(d1, x, Y, a, R, 1, prec);
    disc_value(d2, x, Y, a, R, -1, prec);
    if (arb_is_positive(d1) && arb_is_positive(d2))
        r = 1;
    else if (arb_is_negative(d1) && arb_is_negative(d2))
        r = -3;
    else if (arb_is_negative(d1))
        r = -1;
    else if (arb_is_negative(d2))
        r = -2;
    else
        r = 0;
    arb_clear(d1); arb_clear(d2);
    return r;
}

const char *poly_eq_inside_reason(int loc)
{
    return loc == -1 ? "inside the left contact disc"
         : loc == -2 ? "inside the right contact disc" : "inside both contact discs";
}
