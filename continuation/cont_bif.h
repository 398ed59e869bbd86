/* Certified bifurcation values in the parameter a and certified counts of
   the physical equilibria on every interval between them, for exact
   rational q1, q2, R (rho and m do not move equilibria).

   The exact system (bif_system_*): the core's symbolic system (poly_system.h,
   derived from (1.4)) specialised at q1, q2, R with a kept symbolic:
   V = sum w_i ln f_i with f = D1 - R^2, D1, D2 - R^2, D2, N3 and
   grad V = (P, y G)/prod f_i (up to common factors and constants), where
   P(x, Y, a) and G(x, Y, a) are polynomials in x, Y = y^2 and a (U is even
   in y). On-axis equilibria: roots of L(x, a) = P(x, 0, a); off-axis: common
   zeros of P and G with Y > 0. In the open physical domain prod f_i != 0,
   so these are exactly the equilibria.

   The critical polynomials in a (bif_critical_*, see notes/bifurcation.md
   for why the list is complete): for the irreducible factors of L, of
   S = Res_Y(P, G) (x-projection) and of T = Res_x(P, G) (Y-projection):
   discriminants, leading coefficients and pairwise resultants; L at the
   contact abscissae x = +-a +-R; Res_x(L, G(x, 0)) (arrival on y = 0); the
   resultant of P, G restricted to each contact circle. Their real roots in
   a > 0 are isolated with arb_fmpz_poly_complex_roots (certified), and the
   count at a rational witness of each cell is certified (bif_count_*). */
#ifndef FOILX_CONT_BIF_H
#define FOILX_CONT_BIF_H

#include <stdio.h>
#include <flint/fmpq.h>
#include <flint/fmpz_poly.h>
#include <flint/fmpq_mpoly.h>
#include <arb.h>
#include "params.h"

#ifdef __cplusplus
extern "C" {
#endif

/* BIF_ERROR: the input was refused (bif_params_check); reason says why. */
enum { BIF_OK = 0, BIF_UNDECIDED = 1, BIF_ERROR = 2 };

/* The size limit of the exact inputs of the bifurcation tables: n1, n2 in
   (q1, q2) = s (n1, n2) (coprime integers), R and the ends of the range of a
   have numerator and denominator of at most this many decimal digits (the
   eliminations grow fast with the size of the coefficients; measurements in
   notes/poly.md: the slowest accepted inputs take well under a minute). */
#define BIF_MAX_DIGITS 40
#define BIF_PREC_MIN 32
#define BIF_PREC_MAX 8192
enum { BIF_VAR_X = 0, BIF_VAR_Y = 1, BIF_VAR_A = 2 };   /* Y = y^2 */

typedef struct
{
    fmpq_mpoly_ctx_t ctx;      /* x, Y, a */
    fmpq_mpoly_t P, G, L;      /* L = P(x, 0, a) */
    fmpq_t q1, q2, R;
    int ok;                    /* the exact checks of the derivation held */
}
bif_system_struct;

typedef bif_system_struct bif_system_t[1];

/* Derives the system for q1, q2, R of p (a is the variable). When p is
   refused by bif_params_check (o = NULL), S is initialised with S->ok = 0
   (bif_system_clear it as usual) and nothing is derived. */
void bif_system_init(bif_system_t S, const foilx_params_t p);
void bif_system_clear(bif_system_t S);

/* ---- certified count at a rational a ---- */

typedef struct
{
    int status;                /* BIF_OK: complete and certified */
    slong n_axis, n_off;       /* on y = 0; off it (counting y and -y) */
    slong n_max, n_min, n_saddle, n_type_undecided;   /* Hessian types of U */
    slong n_off_x0;            /* off-axis equilibria with x = 0 exactly (factor x of S) */
    int own_certified;         /* the count above (this module's boxes) is certified */
    int core_certified;        /* poly_equilibria_solve certified its count n_core */
    slong n_core;
    char reason[160];
}
bif_count_struct;

/* Certified number of physical equilibria at a = a0 (not a critical value;
   otherwise the result may be undecided; BIF_ERROR with a reason when p is
   refused by bif_params_check, or a0 <= 0, or a0 has more digits than
   FOILX_PARAM_MAX_DIGITS: the witnesses of the table are the simplest
   rationals of their cells, as long as the cells are narrow), computed twice: by this module
   (boxes from the two projections) and by the core's poly_equilibria_solve.
   BIF_OK when at least one is certified and no two certified counts differ. */
int bif_count_at(bif_count_struct *res, const bif_system_t S, const fmpq_t a0, const foilx_params_t p);

/* ---- critical values and the table ---- */

#define BIF_ORIGIN_LEN 320

typedef struct
{
    fmpz_poly_t poly;          /* irreducible defining polynomial in a */
    arb_t value;               /* certified isolating ball (real) */
    fmpq_t lo, hi;             /* isolating interval [lo, hi] with rational ends */
    char closed[128];          /* closed form (Calcium qqbar) or "" */
    char origin[BIF_ORIGIN_LEN];  /* which critical polynomials vanish there */
}
bif_critical_struct;

typedef struct
{
    fmpq_t witness;            /* rational a in the open cell */
    bif_count_struct count;
}
bif_cell_struct;

typedef struct
{
    int status;
    char reason[256];
    slong ncrit;
    bif_critical_struct *crit; /* sorted */
    slong ncell;               /* ncrit + 1 */
    bif_cell_struct *cell;
    slong npolys;              /* critical polynomials formed */
    /* q1 = q2 only: the paper's open claim (equilibria only on the axes) */
    int claim_checked, claim_proven;
    char claim_text[512];
    double seconds;
    fmpq_t lo, hi;             /* the range used (hi unused when hi_inf) */
    int hi_inf;                /* the range is (lo, infinity) */
    /* hi_inf: the proof that the last cell reaches a -> infinity */
    int tail_proven;
    fmpq_t root_bound;         /* every complex root of every critical polynomial has modulus <= root_bound */
    char tail_text[400];
}
bif_table_struct;

typedef bif_table_struct bif_table_t[1];

typedef struct
{
    fmpq_t lo, hi;             /* range of a (default 0:infinity, hi = 5 unused) */
    int hi_inf;                /* 1 (default): the range is (lo, infinity), hi is not used */
    slong prec;                /* isolation precision (default 128) */
}
bif_opts_struct;

typedef bif_opts_struct bif_opts_t[1];

/* Checks the inputs of the bifurcation entry points: q1, q2, R, rho, m of p
   as foilx_params_check does (a is not used: not checked), the size limit
   BIF_MAX_DIGITS, and, when o is not NULL, the range (0 <= lo < hi, ends of
   at most BIF_MAX_DIGITS digits) and the precision (BIF_PREC_MIN ..
   BIF_PREC_MAX bits); hi is not checked when o->hi_inf. Returns FOILX_PARAMS_OK (0) or an error code of
   params.h with a one-line reason in msg (if not NULL). */
int bif_params_check(char *msg, size_t len, const foilx_params_t p, const bif_opts_struct *o);

void bif_opts_init(bif_opts_t o);
void bif_opts_clear(bif_opts_t o);
void bif_table_init(bif_table_t T);
void bif_table_clear(bif_table_t T);

/* The whole table for the parameters p (a ignored). BIF_OK when every
   critical value is isolated and every cell count certified. */
int bif_table_compute(bif_table_t T, const foilx_params_t p, const bif_opts_t o);

/* Midpoints of the critical values, for plots. Returns how many. */
slong bif_table_critical_doubles(double *v, slong nmax, const bif_table_t T);

/* 1 if the count or the types differ across the critical value i (or a
   count next to it is not certified): a value that is not only potential. */
int bif_table_value_changes(const bif_table_t T, slong i);

/* Rational upper bound on the absolute values of the complex roots of f
   (degree >= 1): the Fujiwara bound 2 max |a_{n-k}/a_n|^(1/k) (k < n) and
   |a_0/(2 a_n)|^(1/n), rounded up to a rational by ball arithmetic. */
void bif_root_bound(fmpq_t B, const fmpz_poly_t f);

/* The list of critical polynomials (univariate in a, integer coefficients)
   with a label each; bif_critical_polys allocates *polys and *labels
   (free with bif_critical_polys_free). Returns the count, or -1 if an
   elimination degenerated (then the table is undecided). */
slong bif_critical_polys(fmpz_poly_struct **polys, char ***labels, const bif_system_t S, char *reason,
                         size_t reason_len);
void bif_critical_polys_free(fmpz_poly_struct *polys, char **labels, slong n);

/* q1 = q2: proves (1) or fails to prove (0) that no equilibrium has both
   x != 0 and y != 0, for every a > 0; text explains the certificate. */
int bif_claim_axes(char *text, size_t len, const bif_system_t S);

#ifdef __cplusplus
}
#endif

#endif
