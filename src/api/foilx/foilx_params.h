/* The six parameters of the problem, as exact rationals: sources at (-a, 0)
   (intensity q1) and (a, 0) (intensity q2), foil radius R, fluid density
   rho, foil mass m. New parameters are the paper's set (2.1): a = 2, q1 = 5,
   q2 = 1, R = rho = m = 1.

   foilx_params is opaque: it is set and read only through these functions,
   so no text form can go stale; text is made from the exact value when
   asked for (foilx_params_get_string), at any length.

   Names: "a", "q1", "q2", "R", "rho", "m" (exactly; FOILX_EBADNAME
   otherwise). Size limit: numerator and denominator of at most 200 decimal
   digits each (for q1, q2: of the coprime integers n1, n2 with
   (q1, q2) = s (n1, n2)); larger values are accepted by the setters and
   refused with FOILX_ELIMIT by foilx_params_verify and by every
   computation. */
#ifndef FOILX_PARAMS_PUBLIC_H
#define FOILX_PARAMS_PUBLIC_H

#include <stddef.h>
#include <flint/fmpq.h>
#include "foilx_export.h"
#include "foilx_status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct foilx_params_struct foilx_params;

/* A new parameter set (the set (2.1)), or NULL when out of memory. Free
   it with foilx_params_free (NULL is allowed). */
FOILX_API foilx_params *foilx_params_new(void);
FOILX_API void foilx_params_free(foilx_params *p);
/* dst = src (both made by foilx_params_new). */
FOILX_API void foilx_params_copy(foilx_params *dst, const foilx_params *src);

/* Setters. Each returns FOILX_OK, FOILX_EBADNAME for an unknown name or
   FOILX_EBADVALUE for a bad number; on error p is unchanged. */
FOILX_API foilx_status foilx_params_set_fmpq(foilx_params *p, const char *name, const fmpq_t value);
/* value = num / den; den must not be 0 (FOILX_EBADVALUE). */
FOILX_API foilx_status foilx_params_set_si(foilx_params *p, const char *name, long num, long den);
/* An integer ("-3"), a decimal ("1.43", "-.5", "2.5e-3") or a fraction
   ("143/100"), read exactly; at most 4000 characters. */
FOILX_API foilx_status foilx_params_set_string(foilx_params *p, const char *name, const char *text);

/* Getters: value = the parameter (FOILX_OK or FOILX_EBADNAME). */
FOILX_API foilx_status foilx_params_get_fmpq(fmpq_t value, const foilx_params *p, const char *name);
/* The exact value as text, "n" or "n/d" in lowest terms, in memory of
   malloc (free() it); NULL for an unknown name or out of memory. */
FOILX_API char *foilx_params_get_string(const foilx_params *p, const char *name);

/* Checks the physical constraints (a > 0, R > 0, rho > 0, m >= 0,
   (q1, q2) != (0, 0)) and the size limit. Returns FOILX_OK, FOILX_EDOMAIN
   or FOILX_ELIMIT; msg (if not NULL) receives one line in plain words
   naming the bad value, e.g. "a = 0: the sources are at (-a, 0) and (a, 0):
   a must be positive". */
FOILX_API foilx_status foilx_params_verify(char *msg, size_t msg_len, const foilx_params *p);

/* Reads an exact rational as foilx_params_set_string does (an integer, a
   decimal, a fraction; at most 4000 characters) into value: FOILX_OK, or
   FOILX_EBADVALUE with value unchanged. For the ends of ranges and other
   exact inputs that are not parameters. */
FOILX_API foilx_status foilx_rational_set_string(fmpq_t value, const char *text);

#ifdef __cplusplus
}
#endif

#endif
