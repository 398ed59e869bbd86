/* Printing a certified ball honestly: decimal strings mid and rad such that
   the closed interval [mid - rad, mid + rad], the decimals read exactly,
   contains the whole ball (so the true value it encloses). The printed
   radius covers the rounding of the printed midpoint. */
#ifndef FOILX_BALL_PUBLIC_H
#define FOILX_BALL_PUBLIC_H

#include <arb.h>
#include "foilx_export.h"
#include "foilx_status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* mid: the midpoint of x rounded to digits significant digits ("0" when
   |midpoint| < radius/256: noise, e.g. a coordinate on an axis); rad: a
   decimal d.dde+-XX (the style of printf's %.2e), rounded up, at least
   |mid - midpoint(x)| + radius(x): "0.00e+00" only when x is exact and mid
   is its midpoint exactly. Print a mid and a rad only from the same digits.
   Either pointer may be NULL (that string is not made); the strings are
   malloc'ed (free() them). Returns FOILX_OK, FOILX_UNDECIDED when x is not
   finite (rad is then "inf"), FOILX_EOPTION (digits outside 1 .. 100000;
   nothing made) or FOILX_ENOMEM (nothing made). */
FOILX_API foilx_status foilx_ball_get_strs(char **mid, char **rad, const arb_t x, slong digits);

#ifdef __cplusplus
}
#endif

#endif
