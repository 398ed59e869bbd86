/* The potential U of (1.4), its gradient and its Hessian at an exact point,
   certified: each value is a ball proven to contain the true value. */
#ifndef FOILX_POTENTIAL_PUBLIC_H
#define FOILX_POTENTIAL_PUBLIC_H

#include <flint/fmpq.h>
#include <arb.h>
#include "foilx_export.h"
#include "foilx_status.h"
#include "foilx_params.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    arb_t U;               /* U(x, y) */
    arb_t grad[2];         /* U_x, U_y */
    arb_t hess[3];         /* U_xx, U_xy, U_yy */
    slong prec;            /* the working precision of the last evaluation (bits) */
}
foilx_potential_struct;

typedef foilx_potential_struct foilx_potential_t[1];

FOILX_API void foilx_potential_init(foilx_potential_t r);
FOILX_API void foilx_potential_clear(foilx_potential_t r);

/* Evaluates at the exact point (x, y), doubling the working precision until
   every radius is below 2^-(3.33 digits + 4) times the largest magnitude
   among the six values (so an exact zero, e.g. U_y on the axis, counts as
   accurate). Returns FOILX_OK (accurate), FOILX_UNDECIDED (the accuracy was
   not reached within 16 times the bits asked for plus 4096; the balls are
   still enclosures), FOILX_EDOMAIN (p refused, or the point is not strictly
   outside both contact discs: decided exactly), FOILX_ELIMIT (p too large)
   or FOILX_EOPTION (digits outside 1 .. 1000). msg (may be NULL) gets one
   line for errors, "" otherwise. */
FOILX_API foilx_status foilx_potential_eval(foilx_potential_t r, const foilx_params *p, const fmpq_t x,
                                            const fmpq_t y, slong digits, char *msg, size_t msg_len);

#ifdef __cplusplus
}
#endif

#endif
