/* Certified bifurcation values in the parameter a, for exact q1, q2, R
   (rho and m do not move equilibria), and the certified number of
   equilibria on every open interval between them.

   With status FOILX_OK: crit[0..ncrit-1] (ascending) are all the values of
   a in (lo, hi) where the number of equilibria can change, each the only
   root of its irreducible integer polynomial in its isolating interval
   [lo, hi] (exact rationals) and in the ball value; between consecutive
   values (and the ends of the range) the count is constant and cell[k]
   gives it at a rational witness, certified twice (two independent
   enumerations that agree). FOILX_UNDECIDED: reason says what was not
   decided (some cells may still be certified: see cell[k].status). */
#ifndef FOILX_BIFURCATION_PUBLIC_H
#define FOILX_BIFURCATION_PUBLIC_H

#include <flint/fmpq.h>
#include <flint/fmpz_poly.h>
#include <arb.h>
#include "foilx_export.h"
#include "foilx_status.h"
#include "foilx_params.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    fmpz_poly_t poly;      /* irreducible defining polynomial in a */
    arb_t value;           /* certified ball */
    fmpq_t lo, hi;         /* isolating interval with rational ends */
    char *closed_form;     /* e.g. "Div(Sqrt(2), 4)" (Calcium's notation), or "" */
    char *origin;          /* which critical polynomials vanish there, in words */
    int changes;           /* 1: the count or the types differ across it (or a count next to
                              it is not certified); 0: a potential value only */
    /* the equilibria at the value itself: for q1 = q2 counted exactly on the axes (every
       equilibrium lies on one, proven; roots in radicals; notes/atlas.md, "The edge k = 1"),
       for a rational value also by the two enumerations of the cells there (certified only
       where no equilibrium is degenerate; both must agree), otherwise by the atlas (the value
       located exactly in its fibre over k = q2/q1 reduced to [-1, 1], on a section or inside a
       cell; notes/bifurcation.md). at_status FOILX_OK: certified,
       degenerate equilibria counted in at_n and at_n_degenerate, not in the types;
       FOILX_UNDECIDED: not counted (at_text says why) */
    foilx_status at_status;
    slong at_n, at_n_axis, at_n_off;
    slong at_n_saddle, at_n_max, at_n_min, at_n_degenerate;
    char *at_text;         /* the degenerate equilibria in words, or why not counted; "" when none */
}
foilx_critical_value_struct;

typedef struct
{
    fmpq_t witness;        /* a rational a inside the cell */
    foilx_status status;   /* FOILX_OK: the count below is certified */
    slong n;               /* equilibria at the witness (and on the whole cell) */
    slong n_axis, n_off;   /* on y = 0, off it (counting y and -y) */
    slong n_max, n_min, n_saddle, n_type_undecided;   /* critical points of U by type */
    slong n_off_x0;        /* off-axis equilibria with x = 0 exactly */
    /* the two independent enumerations at the witness: the table's own boxes
       (own_certified: n above) and the certified equilibria of
       foilx_equilibria_solve (core_certified: n_core) */
    int own_certified, core_certified;
    slong n_core;
    char *reason;          /* why a count is undecided, or a note on one of the two enumerations; "" when none */
}
foilx_cell_struct;

typedef struct
{
    foilx_status status;
    char *reason;          /* "" when FOILX_OK */
    slong ncrit;
    foilx_critical_value_struct *crit;
    slong ncell;           /* ncrit + 1 (0 when refused) */
    foilx_cell_struct *cell;
    fmpq_t lo, hi;         /* the range of a used (hi unused when hi_inf) */
    int hi_inf;            /* the range was (lo, infinity) */
    int claim_checked;     /* q1 = q2 only: the paper's claim that every equilibrium */
    int claim_proven;      /* lies on an axis, for every a > 0, was checked / proven */
    char *claim_text;      /* the certificate in words, or "" */
    double seconds;
    slong npolys;          /* critical polynomials formed */
    int tail_proven;       /* hi_inf: the last cell is proven to reach a -> infinity */
    fmpq_t root_bound;     /* hi_inf: every complex root of every critical polynomial has modulus <= it */
    char *tail_text;       /* hi_inf: that proof in words, or "" */
}
foilx_bifurcation_struct;

typedef foilx_bifurcation_struct foilx_bifurcation_t[1];

FOILX_API void foilx_bifurcation_init(foilx_bifurcation_t T);
FOILX_API void foilx_bifurcation_clear(foilx_bifurcation_t T);

typedef struct
{
    fmpq_t lo, hi;         /* the range of a; 0 <= lo < hi, at most 40 digits */
    slong prec;            /* isolation precision in bits (default 128; 32 .. 8192) */
    int hi_inf;            /* 1 (default): the range is (lo, infinity) and hi is not used; the
                              last cell is then proven to reach a -> infinity (notes/bifurcation.md) */
    int at_values;         /* 1 (default): count the equilibria at each critical value itself
                              (crit[i].at_*; for q1 != q2 by the atlas, about 0.1-0.5 s more); 0: not */
}
foilx_bifurcation_opts_struct;

typedef foilx_bifurcation_opts_struct foilx_bifurcation_opts_t[1];

FOILX_API void foilx_bifurcation_opts_init(foilx_bifurcation_opts_t o);
FOILX_API void foilx_bifurcation_opts_clear(foilx_bifurcation_opts_t o);

/* The table for q1, q2, R of p (a is not used); o NULL: the defaults.
   Returns T->status: FOILX_OK, FOILX_UNDECIDED, FOILX_EDOMAIN or
   FOILX_ELIMIT (q1, q2, R or the range refused: numbers of at most 40
   digits here; T->reason says why), FOILX_EOPTION (the precision) or
   FOILX_ENOMEM. T is overwritten. Seconds for the paper's cases; the
   eliminations grow fast with the size of the numbers. */
FOILX_API foilx_status foilx_bifurcation_compute(foilx_bifurcation_t T, const foilx_params *p,
                                                 const foilx_bifurcation_opts_t o);

#ifdef __cplusplus
}
#endif

#endif
