/* The critical-point system with both parameters of the strip symbolic
   (notes/atlas.md): R = 1, q1 = 1, q2 = k, a and k variables. Derived from
   the core's symbolic system (poly_system.h) by the substitution
   q1 -> 1, R -> 1, q2 -> k (a ring homomorphism), then as in cont_bif_system:
   the common factor of the two numerators removed (checked to divide a power
   of the specialised denominator, apart from a content in (a, k)), the
   y-numerator divided by y, both rewritten in Y = y^2:

     dU/dx ∝ P(x, Y, a, k) / prod f,   dU/dy ∝ y G(x, Y, a, k) / prod f,

   valid for every a > 0 and every k (for a given k the specialisation of
   P, G may still have a content, found by the caller). L = P(x, 0, a, k)
   is the on-axis polynomial. */
#ifndef FOILX_POLY_ATLAS_H
#define FOILX_POLY_ATLAS_H

#include <flint/fmpq_mpoly.h>
#include <flint/fmpz_mpoly_factor.h>

#ifdef __cplusplus
extern "C" {
#endif

enum { ATLAS_VAR_X = 0, ATLAS_VAR_Y = 1, ATLAS_VAR_A = 2, ATLAS_VAR_K = 3 };   /* Y = y^2 */

typedef struct
{
    fmpz_mpoly_ctx_t ctx;      /* x, Y, a, k (lex) */
    fmpz_mpoly_t P, G, L;      /* primitive integer polynomials */
    fmpz_mpoly_t prodf;        /* the denominator prod f in x, Y, a (R = 1) */
    int ok;                    /* the exact checks of the derivation held */
}
poly_atlas_system_struct;

typedef poly_atlas_system_struct poly_atlas_system_t[1];

void poly_atlas_system_init(poly_atlas_system_t S);
void poly_atlas_system_clear(poly_atlas_system_t S);

/* Names "x", "Y", "a", "k" for printing. */
const char **poly_atlas_var_names(void);

/* ---- the elimination with a and k symbolic (poly_atlas_elim.c) ---- */

/* What a factor of L, of S = Res_Y(P, G) or of T = Res_x(P, G) stands for,
   each proven by an exact identity (notes/atlas.md): */
enum
{
    ATLAS_ROLE_CARRIER = 0,    /* carries the equilibria (L5 on the axis, Q / T2 off it) */
    ATLAS_ROLE_SOURCE,         /* at a source: D1 = 0 or D2 = 0 there */
    ATLAS_ROLE_CONTACT,        /* on a contact circle: D1 = R^2 or D2 = R^2 there */
    ATLAS_ROLE_N3,             /* where the factor N3 of the denominator vanishes */
    ATLAS_ROLE_NONREAL,        /* y^2 <= 0 there for every a > 0: no off-axis point */
    ATLAS_ROLE_CONTENT,        /* a polynomial in (a, k) only: a special line, a = 0 */
    ATLAS_ROLE_UNKNOWN
};

typedef struct
{
    fmpz_mpoly_t f;
    slong mult;
    int role;
    slong nfibre;              /* factors of S linear in x: the distinct y^2 over it (generic fibre) */
    char why[200];
}
poly_atlas_factor_struct;

typedef struct
{
    int ok;                    /* every factor classified, the closed form proven */
    char reason[200];
    slong nL, nS, nT;
    poly_atlas_factor_struct *fL, *fS, *fT;   /* factors of L, S = Res_Y(P, G), T = Res_x(P, G) */
    fmpz_mpoly_t L5;           /* on-axis carrier (degree 5 in x, 2 in k) */
    fmpz_mpoly_t Q;            /* off-axis carrier in x (degree 2 in x) */
    fmpz_mpoly_t T2;           /* off-axis carrier in Y (degree 2 in Y) */
    fmpz_mpoly_t U0, V0, W;    /* on Q = 0 the off-axis solution is Y = (U0 + V0 x) / W (U0, V0, W in a, k) */
    slong lenS, lenT, degS[4], degT[4];
    double sec_resultant_y, sec_resultant_x, sec_factor, sec_closed, sec_total;
}
poly_atlas_elim_struct;

typedef poly_atlas_elim_struct poly_atlas_elim_t[1];

/* Eliminates, factors, classifies and derives the closed form. E->ok = 0
   with a reason when a step fails (e.g. a factor that no identity explains). */
void poly_atlas_elim_init(poly_atlas_elim_t E, const poly_atlas_system_t S);
void poly_atlas_elim_clear(poly_atlas_elim_t E, const poly_atlas_system_t S);
const char *poly_atlas_role_name(int role);

/* The substitution Y = (U0 + V0 x)/W into A, cleared: W^deg_Y(A) A(x, (U0 + V0 x)/W). */
void poly_atlas_subst_Y(fmpz_mpoly_t res, const fmpz_mpoly_t A, const fmpz_mpoly_t U0, const fmpz_mpoly_t V0,
                        const fmpz_mpoly_t W, const fmpz_mpoly_ctx_t ctx);

#ifdef __cplusplus
}
#endif

#endif
