/* Status codes of the public interface: every entry point that can fail
   returns one. 0 is success; FOILX_UNDECIDED says that a certified
   computation ran but could not decide everything within its budget (the
   result says what and why); the others say that nothing was computed. */
#ifndef FOILX_STATUS_H
#define FOILX_STATUS_H

#include "foilx_export.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum foilx_status
{
    FOILX_OK = 0,          /* done */
    FOILX_UNDECIDED = 1,   /* ran, but something was left undecided (see the result's reason) */
    FOILX_EBADNAME = 2,    /* an unknown name: of a parameter or of an integration method */
    FOILX_EBADVALUE = 3,   /* not a number of the kind asked for (malformed text, zero denominator, NaN) */
    FOILX_EDOMAIN = 4,     /* outside the physical domain (a <= 0, R <= 0, rho <= 0, m < 0,
                              q1 = q2 = 0, a starting point inside a contact disc) */
    FOILX_ELIMIT = 5,      /* larger than the library accepts (digits of a number, size of a grid) */
    FOILX_EOPTION = 6,     /* an option out of its range */
    FOILX_ENOMEM = 7,      /* out of memory */
    FOILX_ENUMERIC = 8,    /* a floating-point integration failed (reported by GSL) */
    FOILX_ECANCELED = 9    /* the caller's progress or runs hook asked to stop; no result */
}
foilx_status;

/* One line in plain words for a status, e.g. "a value is outside the
   physical domain". A string constant: never freed, never overwritten. */
FOILX_API const char *foilx_strerror(foilx_status status);

#ifdef __cplusplus
}
#endif

#endif
