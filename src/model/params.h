/* Parameters of the foil problem, read and kept as exact rationals. */
#ifndef FOILX_PARAMS_H
#define FOILX_PARAMS_H

#include <flint/fmpq.h>

#ifdef __cplusplus
extern "C" {
#endif

#define FOILX_PARAM_TEXT 64

/* The six parameters of (1.4)-(1.6): sources at (-a,0) (intensity q1) and
   (a,0) (intensity q2), foil radius R, fluid density rho, foil mass m. */
typedef struct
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

/* Checks the physical constraints a > 0, R > 0, rho > 0, m >= 0 and
   (q1, q2) != (0, 0). Returns 1 when valid; otherwise 0 and, if msg is not
   NULL, writes a one-line reason naming the bad value into msg. */
int foilx_params_validate(const foilx_params_t p, char *msg, size_t msg_len);

/* mu = m + rho*pi*R^2 is not rational; see model.h for it in double and Arb. */

#ifdef __cplusplus
}
#endif

#endif
