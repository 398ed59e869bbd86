/* Parameters of the foil problem, read and kept as exact rationals.

   Threads: any thread may call any function of the library concurrently on
   its own objects; an object (here a foilx_params_t) is not shared between
   threads without the caller's locking (reading one from several threads at
   once is fine); any thread may call flint_cleanup() when it exits. The
   library keeps no per-thread FLINT state of its own (notes/poly.md,
   "Threads"). */
#ifndef FOILX_PARAMS_H
#define FOILX_PARAMS_H

#include <flint/fmpq.h>

#ifdef __cplusplus
extern "C" {
#endif

#define FOILX_PARAM_TEXT 64

/* The size limit of exact inputs (issue 9; measurements in notes/model.md):
   a, R, rho, m have numerator and denominator of at most this many decimal
   digits each, and so have n1, n2 in (q1, q2) = s (n1, n2), n1 and n2 coprime
   integers (only q2/q1 moves the equilibria; U scales by s^2). Chosen so that
   the slowest exact computation on accepted input (poly_equilibria_solve,
   poly_system_init_params) ends within a minute on one core.
   The bifurcation tables (cont_bif.h) have a lower limit of their own. */
#define FOILX_PARAM_MAX_DIGITS 200

/* Error codes of foilx_params_check. */
enum
{
    FOILX_PARAMS_OK = 0,
    FOILX_PARAMS_OUT_OF_DOMAIN = 1,   /* a <= 0, R <= 0, rho <= 0 or m < 0 */
    FOILX_PARAMS_NO_SOURCE = 2,       /* q1 = q2 = 0 */
    FOILX_PARAMS_TOO_LARGE = 3        /* more digits than FOILX_PARAM_MAX_DIGITS */
};

/* The six parameters of (1.4)-(1.6): sources at (-a,0) (intensity q1) and
   (a,0) (intensity q2), foil radius R, fluid density rho, foil mass m.
   The tag is the opaque foilx_params of the public interface. */
typedef struct foilx_params_struct
{
    fmpq_t a, q1, q2, R, rho, m;
    /* The text each value was given as (for reports), e.g. "1.43". */
    char a_text[FOILX_PARAM_TEXT], q1_text[FOILX_PARAM_TEXT], q2_text[FOILX_PARAM_TEXT];
    char R_text[FOILX_PARAM_TEXT], rho_text[FOILX_PARAM_TEXT], m_text[FOILX_PARAM_TEXT];
}
foilx_params_struct;

typedef foilx_params_struct foilx_params_t[1];

/* Defaults: a = 2, q1 = 5, q2 = 1, R = rho = m = 1, the paper's (2.1). */
void foilx_params_init(foilx_params_t p);
void foilx_params_clear(foilx_params_t p);
void foilx_params_set(foilx_params_t res, const foilx_params_t p);

/* Parses an exact rational: an integer ("-3"), a decimal ("1.43", "-.5",
   "2.5e-3") or a fraction ("143/100"). Returns 1 on success, 0 if text is not
   such a number (res is then unchanged). */
int foilx_rational_parse(fmpq_t res, const char *text);

/* Sets one parameter by name ("a", "q1", "q2", "R", "rho", "m") from text.
   Returns 1 on success, 0 for an unknown name or a malformed number. */
int foilx_params_set_str(foilx_params_t p, const char *name, const char *text);

/* Checks the physical constraints a > 0, R > 0, rho > 0, m >= 0,
   (q1, q2) != (0, 0), and the size limit FOILX_PARAM_MAX_DIGITS. Returns
   FOILX_PARAMS_OK (0), or an error code and, if msg is not NULL, a one-line
   reason in plain words naming the bad value, e.g. "a = 0: the sources are
   at (-a, 0) and (a, 0): a must be positive", or "a is too large: ...
   at most 200 digits each". Every exact entry point of the library calls it. */
int foilx_params_check(char *msg, size_t len, const foilx_params_t p);

/* The size part of foilx_params_check with another limit (cont_bif.h uses a
   lower one): FOILX_PARAMS_OK or FOILX_PARAMS_TOO_LARGE with a message. */
int foilx_params_size_check(char *msg, size_t len, const foilx_params_t p, slong max_digits);

/* The command line's form of foilx_params_check: 1 when valid; otherwise 0
   and the reason prefixed by the option as given ("--a 0: a = 0: ..."). */
int foilx_params_validate(const foilx_params_t p, char *msg, size_t msg_len);

/* (q1, q2) = s (n1, n2) with n1, n2 coprime integers (returned as fmpq) and
   s > 0 rational; (0, 0, 1) when q1 = q2 = 0. The equilibria depend on
   q2/q1 only and U scales by s^2: the exact systems are derived from (n1, n2). */
void foilx_params_normalise_q(fmpq_t n1, fmpq_t n2, fmpq_t s, const foilx_params_t p);

/* Decimal digits of |x| (0 for x = 0), and of a rational (the larger of
   its numerator's and denominator's). */
slong foilx_fmpz_digits(const fmpz_t x);
slong foilx_fmpq_digits(const fmpq_t x);

/* mu = m + rho*pi*R^2 is not rational; see model.h for it in double and Arb. */

#ifdef __cplusplus
}
#endif

#endif
