/* The symbolic system (poly_system_init_symbolic) as constant data, written
   at build time by poly/gen/gen_system.c with the library's own derivation
   and compiled into the library (build/generated/poly_system_data.c), so
   that no process has to derive it (issue 13, start-up). Internal, not
   installed. tests/poly/t_poly_system.c checks that the loaded system equals
   the one derived at run time, field by field (exact equality). */
#ifndef FOILX_POLY_SYSTEM_DATA_H
#define FOILX_POLY_SYSTEM_DATA_H

#include <stdint.h>
#include "poly_system.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { POLY_DATA_MAX_FACTORS = 8 };

/* one fmpq_mpoly of the 6-variable context: content times a primitive
   integer polynomial whose terms, in the context's (lex) order, are
   coeff[i] x^exp[6i] y^exp[6i+1] a^... q1^... q2^... R^exp[6i+5] */
typedef struct
{
    slong len;
    const unsigned char *exp;
    const int64_t *coeff;
    const char *content;   /* fmpq in base 10 */
}
poly_system_data_poly;

typedef struct
{
    int have;   /* 0: nothing embedded (the generator itself); derive at run time */
    poly_system_data_poly px, py, den, g, line, line_den, ux_num, ux_den, uy_num, uy_den;
    const char *factor_constant;
    slong nfactors;
    poly_system_data_poly factor[POLY_DATA_MAX_FACTORS];
    slong factor_exp[POLY_DATA_MAX_FACTORS];
    /* exponent of each factor in ux->den and uy->den (poly_system_den_exponents) */
    slong ex[POLY_DATA_MAX_FACTORS], ey[POLY_DATA_MAX_FACTORS];
}
poly_system_data;

extern const poly_system_data poly_system_embedded;

/* The cleared system with R = 1, q1 = 1, q2 = k (a, k symbolic; Y = y^2) and
   its two resultants, for poly_equilibria_res.c. One integer polynomial in
   four variables (u, v, a, k): term i has exponents exp[4i .. 4i+3] and its
   coefficient is read from limbs in turn: a header word (bit 63 the sign,
   the rest the number n of limbs), then n limbs (least significant first). */
typedef struct
{
    slong len;
    const unsigned char *exp;
    const uint64_t *limbs;
}
poly_strip_data_poly;

typedef struct
{
    int have;
    /* P(x, Y, a, k) = num(dU/dx), G(x, Y, a, k) = num(dU/dy)/y (primitive),
       ResY(x, 0, a, k) = Res_Y(P, G), ResX(0, Y, a, k) = Res_x(P, G) */
    poly_strip_data_poly P, G, ResY, ResX;
    slong degx_P, degY_P, degx_G, degY_G;   /* as polynomials in x, Y over Q(a, k) */
}
poly_strip_data;

extern const poly_strip_data poly_strip_embedded;

/* The closed forms of the strip (notes/poly.md, section 8), derived at build
   time by poly/gen/gen_closed.c from the elimination with a and k symbolic
   (poly_atlas.h), every identity checked there exactly: with P, G the strip's
   cleared system (equal, up to sign, to poly_strip_embedded's),
     P(x, 0) = Lcont(a, k) (x + a)(x - a)(x^2 - a^2 - 1) L5(x, a, k),
     Res_Y(P, G) = Scont(a, k) prod_i lin_i(x, a, k)^mult_i Q(x, a, k)
   (lin_i: the factors of degree 1 in x, x itself among them), over
   lin_i = 0 the common zeros of P and G are the roots of fib_i(Y, a, k)
   (gcd, deg_Y fib_i = mult_i), on Q = 0 the common zero is
   Y = (U0 + V0 x)/W, and lcG(a, k) = lc_Y(G) is free of x. Same layout as
   poly_strip_data_poly (variables x, Y, a, k). */
enum { POLY_CLOSED_MAX_LIN = 8 };

typedef struct
{
    int have;
    poly_strip_data_poly L5, Lcont, Q, Scont, U0, V0, W, lcG;
    slong nlin;
    poly_strip_data_poly lin[POLY_CLOSED_MAX_LIN], fib[POLY_CLOSED_MAX_LIN];
    slong mult[POLY_CLOSED_MAX_LIN];
}
poly_closed_data;

extern const poly_closed_data poly_closed_embedded;

/* S = the embedded symbolic system, ex/ey its denominator exponents; returns
   0 (S untouched) if nothing is embedded. */
int poly_system_init_symbolic_embedded(poly_system_t S, slong *ex, slong *ey);

/* the exponents of each factor of S->den_factors in S->ux->den and
   S->uy->den (exact divisions); S symbolic, at most POLY_DATA_MAX_FACTORS */
void poly_system_den_exponents(slong *ex, slong *ey, const poly_system_t S);

/* reads one coefficient of a data table into c (a length word, its sign in
   the top bit, then the limbs); returns the word after it */
const uint64_t *poly_data_read_coeff(fmpz_t c, const uint64_t *w);

/* pw[e] = n^e d^(K-e), e = 0..K: the powers that evaluate a table's
   polynomial at n/d with the denominator cleared */
void poly_data_power_table(fmpz *pw, const fmpz_t n, const fmpz_t d, slong K);

#ifdef __cplusplus
}
#endif

#endif
