/* INTERNAL to poly/: not part of the public API and not installed
   (CMakeLists.txt excludes *_internal.h from the public headers); callers use
   poly_equilibria.h. The shared types and steps of poly_equilibria_solve
   (see notes/poly.md, section 3), one job per file:

     poly_equilibria.c        the public API: options, init/clear, type names,
                              the result lists, and poly_equilibria_solve (the
                              precision loop, refinement and classification of
                              each box, the disjointness check);
     poly_equilibria_exact.c  the exact step (poly_eq_prep_init: the on-axis
                              pieces, the resultants, the exact on-circle roots);
     poly_equilibria_closed.c the closed-form path (method AUTO / CLOSED:
                              the closed forms of the strip, the conditions
                              of their proof, balls, classification);
     poly_equilibria_grid.c   the geometric step at one precision
                              (poly_eq_attempt: on-axis roots, the resultant
                              grid, each cell decided), with the certified real
                              roots and the functions given to Krawczyk.

   Every non-static function here is named poly_eq_... */
#ifndef FOILX_POLY_EQUILIBRIA_INTERNAL_H
#define FOILX_POLY_EQUILIBRIA_INTERNAL_H

#include <stddef.h>
#include <arb.h>
#include <flint/fmpz_poly.h>
#include <flint/fmpq_poly.h>
#include "params.h"
#include "model.h"
#include "poly_equilibria.h"
#include "poly_system.h"
#include "poly_bivar.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------ */
/* growing lists inside the result (poly_equilibria.c)                  */

/* internal per-equilibrium data kept beside res->eq */
typedef struct
{
    int kind;          /* 0: Krawczyk-verified; 1: on-axis, U_xx = 0 exactly; 2: on-axis, U_yy = 0 exactly; 3: both */
    slong piece;       /* on-axis: index of the squarefree piece of L */
    slong root;        /* and of the real root in it (ascending) */
}
eq_info;

typedef struct
{
    poly_equilibria_struct *res;
    eq_info *info;
    slong alloc_eq, alloc_ex;
}
lists;

poly_equilibrium_struct *poly_eq_push_eq(lists *L, const eq_info *inf);
void poly_eq_push_ex(lists *L, const arb_t x, const arb_t y, const char *reason);
/* (x, y) with Y = y^2 against the discs (x -+ a)^2 + y^2 <= R^2: 1 outside both, -1
   inside the left, -2 inside the right, -3 inside both, 0 undecided at prec
   (poly_equilibria_locate.c); the excluded-root reason of an inside location */
int poly_eq_locate(const arb_t x, const arb_t Y, const arb_t a, const arb_t R, slong prec);
const char *poly_eq_inside_reason(int loc);
void poly_eq_lists_reset(lists *L);

/* "what near (x, y) = (..., ...)" into buf, for a reason */
void poly_eq_describe_point(char *buf, size_t n, const char *what, const arb_t x, const arb_t y);

/* ------------------------------------------------------------------ */
/* the literal potential at a working precision (poly_equilibria.c)     */

typedef struct
{
    const foilx_params_struct *p;
    model_arb_t M;
    slong prec;
    int have;
}
gradU_data;

/* makes d->M valid at prec bits at least (kept when already so) */
void poly_eq_gradU_data_prec(gradU_data *d, slong prec);

/* ------------------------------------------------------------------ */
/* certified real roots of squarefree integer polynomials               */
/* (poly_equilibria_grid.c)                                             */

typedef struct
{
    slong n, alloc;
    arb_ptr x;
    slong *piece;   /* which input polynomial */
    slong *index;   /* index among that polynomial's real roots (ascending) */
}
rootlist;

void poly_eq_rootlist_init(rootlist *R);
void poly_eq_rootlist_clear(rootlist *R);
/* the real roots of the squarefree f[0..nf-1] to about prec bits; with
   sorted, one ascending list and 0 unless the balls are disjoint */
int poly_eq_real_roots(rootlist *R, const fmpz_poly_struct *f, slong nf, int sorted, slong prec);

/* ------------------------------------------------------------------ */
/* the functions for Krawczyk (poly_equilibria_grid.c)                  */

typedef struct
{
    const poly_bivar_struct *P, *G;
}
PG_data;

/* F = (P(x, y^2), y G(x, y^2)), the cleared numerators of grad U in (x, y)
   (a poly_krawczyk_fn; data: a PG_data) */
void poly_eq_numer_fn(arb_ptr f, arb_ptr J, const arb_t x, const arb_t y, void *data, slong prec);

/* ------------------------------------------------------------------ */
/* the exact step (poly_equilibria_exact.c)                             */

/* a squarefree piece of the line polynomial: its roots have multiplicity
   mult in L; yy_zero: U_yy vanishes exactly there (G(x, 0) = 0) */
typedef struct
{
    fmpz_poly_t f;
    slong mult;
    int yy_zero;
}
line_piece;

/* a spurious on-axis root family: factor of gcd(px(x,0), den_x(x,0)) */
typedef struct
{
    fmpz_poly_t f;
    char reason[120];
}
spurious_piece;

typedef struct
{
    poly_system_t S;
    poly_bivar_t P, G;
    line_piece *lp;
    slong nlp;
    spurious_piece *sp;
    slong nsp;
    fmpz_poly_struct *rx, *ry;   /* squarefree factors of Res_Y (in x), Res_x (in Y, Y-free) */
    slong nrx, nry;
    fmpz_poly_t hcirc[2];        /* left, right: x of exact on-circle roots (squarefree, Y0 != 0) */
    fmpq_poly_t T[2];            /* Y = T_c(x) on circle c */
    arb_t a, R;                  /* exact parameters put in balls at the current precision */
    int offaxis_none;            /* G is a nonzero constant: no off-axis solution */
    char undecided[256];         /* an exact obstruction (common factor) */
}
prep_struct;

/* Everything exact: returns 1, or 0 with W->undecided set; W must be
   cleared by poly_eq_prep_clear in both cases. */
int poly_eq_prep_init(prep_struct *W, const foilx_params_t p);
void poly_eq_prep_clear(prep_struct *W);

/* ------------------------------------------------------------------ */
/* the geometric step at one precision (poly_equilibria_grid.c)         */

/* Fills Ls (reset first) with the equilibria and excluded roots found at
   prec bits. Returns 1 when every candidate was decided at this precision,
   0 with reason set otherwise. */
int poly_eq_attempt(lists *Ls, prep_struct *W, gradU_data *gd, const foilx_params_t p, slong prec,
                    char *reason, size_t rlen);

/* Res_Y(P, G) (rx, in x) and Res_x(P, G) (ry, in Y), each primitive with a
   positive leading coefficient, from the resultants embedded at build time
   (poly_equilibria_res.c); returns 0 (rx, ry unspecified) when the exact
   checks that make this valid fail or a resultant vanishes: the caller then
   computes them per set. p: the parameters with (q1, q2) as given. */
int poly_eq_resultants_embedded(fmpz_poly_t rx, fmpz_poly_t ry, const poly_bivar_t P, const poly_bivar_t G,
                                const foilx_params_t p);

/* ------------------------------------------------------------------ */
/* the closed-form path (poly_equilibria_closed.c)                      */

/* test hooks: conditions the closed path can be told to drop, to show that
   the comparison with the core catches a wrong enumeration (tests only) */
enum { POLY_EQ_CLOSED_DROP_DOMAIN = 1, POLY_EQ_CLOSED_DROP_FIBRES = 2 };

/* Fills Ls (reset first) with the equilibria, classified, and the excluded
   roots from the closed forms of the strip (notes/poly.md, section 8), and
   sets Ls->res->prec. Returns 1 when every condition of the proof holds and
   every sign is decided, else 0 with why set (Ls empty). Not sorted. drop: 0
   except in tests. */
int poly_eq_closed_attempt(lists *Ls, const foilx_params_t p, const poly_equilibria_opts_t opts, unsigned drop,
                           char *why, size_t wlen);

/* poly_equilibria_solve with the closed path's conditions given by drop
   (method CLOSED; tests only) */
int poly_equilibria_solve_closed_drop(poly_equilibria_t res, const foilx_params_t p,
                                      const poly_equilibria_opts_t opts, unsigned drop);

#ifdef __cplusplus
}
#endif

#endif
