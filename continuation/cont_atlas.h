/* The certified atlas of the equilibria over the whole parameter space
   (notes/atlas.md).

   The parameter space: the equilibria of (1.4) and their types depend only
   on A = a/R and on k = q2/q1 with |k| <= 1 (atlas_reduce_params), by three
   exact symmetries of U (checked in tests/continuation/t_atlas_symmetry.c):
   scaling U(lx, ly; la, lR, mq1, mq2) = m^2 U(x, y; a, R, q1, q2), the mirror
   U(-x, y; q2, q1) = U(x, y; q1, q2), and the sign (q1, q2) -> (-q1, -q2)
   (U unchanged, a special case of the scaling with m = -1). */
#ifndef FOILX_CONT_ATLAS_H
#define FOILX_CONT_ATLAS_H

#include <flint/fmpq.h>
#include "params.h"
#include <arb.h>
#include <acb_poly.h>
#include <flint/fmpz_poly.h>
#include "poly_atlas.h"
#include "cont_bif.h"
#include <calcium/qqbar.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The point of the strip {A > 0, -1 <= k <= 1} equivalent to p: A = a/R,
   k = q2/q1 when |q2| <= |q1| (mirrored = 0), else k = q1/q2 (mirrored = 1:
   the equilibria of p are those of (A, k) mirrored x -> -x, then scaled by R).
   Returns 0 (and sets nothing) when q1 = q2 = 0 or a, R are not positive. */
int atlas_reduce_params(fmpq_t A, fmpq_t k, int *mirrored, const foilx_params_t p);

/* ---- the count from the closed forms (cont_atlas_count.c) ---- */

enum { ATLAS_OK = 0, ATLAS_UNDECIDED = 1, ATLAS_ERROR = 2 };

typedef struct
{
    int status;                /* ATLAS_OK: complete and certified */
    slong n_axis, n_off;       /* on y = 0; off it (y and -y counted) */
    slong n_saddle, n_max, n_min, n_type_undecided;   /* types of U */
    slong n_degenerate;        /* degenerate equilibria (on a section; in n_axis / n_off, not in the types) */
    char reason[200];
}
atlas_count_struct;

/* The certified number and types of the equilibria at (a, k) = (a0, k0)
   (R = 1, q1 = 1, q2 = k0) from the elimination E: on the axis the real
   roots of the carrier L5(x, a0, k0) outside the discs; off it the two roots
   x of Q(x, a0, k0) with y^2 = (U0 + V0 x)/W (closed form, radicals of
   degree 2), kept when real, y^2 > 0 and outside the discs. Certified
   (ATLAS_OK) when the exact conditions under which the generic
   factorisation specialises hold at the point (notes/atlas.md: k0 not in
   {0, -1, 1}, Q(., a0, k0) square-free and prime to the other factors of
   Res_Y(P, G), the leading coefficients in y^2 of P and G not zero there,
   the fibres over the spurious abscissae as generic); otherwise
   ATLAS_UNDECIDED with the reason (the general enumeration decides there).
   ATLAS_ERROR: a0 <= 0 or E not proven. */
int atlas_count_closed(atlas_count_struct *res, const poly_atlas_system_t S, const poly_atlas_elim_t E,
                       const fmpq_t a0, const fmpq_t k0);

/* 1 if (x, y^2 = Y) is certainly outside both closed discs of radius 1
   around (-+a, 0), 0 if certainly inside or on one, -1 undecided. */
int atlas_outside_arb(const arb_t x, const arb_t Y, const arb_t a, slong prec);

/* ---- the event curves in (a, k) and the fibre over a rational k (cont_atlas_fibre.c) ---- */

#define ATLAS_MAX_CURVES 32

typedef struct
{
    fmpz_mpoly_t f;            /* a polynomial in (a, k) */
    char name[24];             /* "fold", "pitchfork-y", ... */
    char what[160];
}
atlas_curve_struct;

typedef struct
{
    poly_atlas_system_struct *S;   /* allocated (flint_malloc) */
    poly_atlas_elim_struct *E;
    slong ncurves;
    atlas_curve_struct curve[ATLAS_MAX_CURVES];
    int ok;
    char reason[200];
    double seconds;
}
atlas_struct;

typedef atlas_struct atlas_t[1];

/* Derives the system, the elimination and the event curves: every (a, k)
   where the number or the types of the equilibria can change with a at
   fixed k (k not in {0, -1, 1}) lies on one of them (notes/atlas.md). */
void atlas_init(atlas_t A);
void atlas_clear(atlas_t A);

typedef struct
{
    fmpz_poly_t poly;          /* irreducible, in a */
    arb_t value;
    int curve;                 /* index into atlas_struct.curve (the first that vanishes) */
}
atlas_section_struct;

/* The 1-cells of a fibre (cont_atlas_cell1.c): the events on a section,
   by the kinds of the curves whose polynomial vanishes there. */
enum
{
    ATLAS_EV_FOLD = 1,         /* fold: disc_x Q = 0 (two off-axis pairs merge) */
    ATLAS_EV_PITCHFORK_Y = 2,  /* an off-axis pair arrives on y = 0 */
    ATLAS_EV_FOLD_AXIS = 4,    /* disc_x L5 = 0 (two on-axis roots merge) */
    ATLAS_EV_CONTACT_AXIS = 8, /* an on-axis root on a contact circle */
    ATLAS_EV_SPURIOUS = 16,    /* a root of Q over a spurious abscissa of Res_Y(P, G) */
    ATLAS_EV_SPURIOUS_AXIS = 32, /* an on-axis root at a source or a root of N3 (inside a disc) */
    ATLAS_EV_OTHER = 64        /* a curve that has no section for 0 < |k| < 1 (W, infinity, off-axis contact) */
};
#define ATLAS_EV_SPURIOUS_ANY (ATLAS_EV_SPURIOUS | ATLAS_EV_SPURIOUS_AXIS)

typedef struct
{
    atlas_count_struct count;  /* status ATLAS_OK: the count on the section (the whole 1-cell) is certified */
    int events;                /* ATLAS_EV_* of the curves vanishing there */
    slong mult;                /* largest multiplicity of the section's root in those curves */
    slong mult_x;              /* the same over the curves of the kinds other than meets-spurious(-axis) */
    slong nfac_x;              /* irreducible factors of those curves vanishing there (1 on a rational fibre) */
    int sep;                   /* two such factors, each on the curves of one kind only, the kinds different */
    int direct;                /* 1: recomputed at the algebraic point (a*, k) and equal to the rule; 0: rule only */
    int axis_dbl2;             /* 1: proven exactly that L5 has two distinct double roots there, no triple one
                                  (a node of the fold-axis curve on an irrational fibre, cont_atlas_irr.c) */
    char kind[80];             /* the events by name */
    char degenerate[120];      /* the degenerate equilibria and their type, "" if none */
}
atlas_section_count_struct;

typedef struct
{
    fmpq_t k;
    int status;                /* ATLAS_OK: sections isolated (k not special) */
    char reason[200];
    slong nsec;
    atlas_section_struct *sec; /* sorted, pairwise disjoint, all in a > 0 */
    slong ncell;               /* nsec + 1; the last cell reaches a -> infinity */
    fmpq *witness;
    atlas_count_struct *count; /* computed on demand (count_done) */
    int *count_done;
    atlas_section_count_struct *scount;   /* the sections' counts (atlas_fibre_count_sections), or NULL */
}
atlas_fibre_struct;

typedef atlas_fibre_struct atlas_fibre_t[1];

/* The sections of the event curves over k = k0 (their positive real roots
   in a, isolated), the cells between them with rational witnesses. Counts
   are not computed here (atlas_fibre_cell_count). */
int atlas_fibre_init(atlas_fibre_t Fb, const atlas_t A, const fmpq_t k0);
void atlas_fibre_clear(atlas_fibre_t Fb);
/* The certified count of cell i (at its witness; closed forms, else the
   core's enumeration), cached. */
const atlas_count_struct *atlas_fibre_cell_count(atlas_fibre_t Fb, const atlas_t A, slong i);
/* f(a, k0) (f in the atlas context, free of x and Y) as an integer
   polynomial in a: the numerator of the specialisation (content kept). */
/* the simplest rational in the middle half of the gap (l, u); u NULL: to
   infinity (cont_atlas_fibre.c) */
void atlas_gap_witness(fmpq_t w, const fmpq_t l, const fmpq_t u);
void atlas_poly_at_k(fmpz_poly_t r, const fmpz_mpoly_t f, const fmpq_t k0, const fmpz_mpoly_ctx_t ctx);
/* f with the variable fix (ATLAS_VAR_A or ATLAS_VAR_K) set to v, as an integer
   polynomial in the variable var (the numerator) */
void atlas_poly_at(fmpz_poly_t r, const fmpz_mpoly_t f, int fix, const fmpq_t v, int var,
                   const fmpz_mpoly_ctx_t ctx);
/* The core's certified enumeration (poly_equilibria_solve) at the rational
   point (a, k) as an atlas count; the status ATLAS_OK when certified. The
   count of a point cell with a rational witness (the point itself). */
int atlas_core_count(atlas_count_struct *c, const fmpq_t a, const fmpq_t k);
/* Locates a0 in the fibre: the cell index (>= 0), or -1 - j when a0 is the
   section j exactly (a root of its polynomial). */
slong atlas_fibre_locate(const atlas_fibre_t Fb, const fmpq_t a0);

/* The certified count and types on each section of the fibre (the 1-cells
   a = a*(k) over the open k-interval of Fb->k, notes/atlas.md "The
   lower-dimensional cells"): the events there (exact: which curves at k
   the section's irreducible polynomial divides, with multiplicity), the
   kind's rule applied to the certified counts of the two neighbouring
   cells, and, independently, the equilibria recomputed at the algebraic
   point in ball arithmetic (a* refined from its polynomial; the carriers
   L5 and Q evaluated there; roots isolated; the degenerate point identified
   exactly by its event). Undecided with the reason when two kinds of event
   meet on the section, a root is multiple, or the two disagree. Fills
   Fb->scount (nsec entries); returns the number of sections decided. */
slong atlas_fibre_count_sections(atlas_fibre_t Fb, const atlas_t A);
/* The count on section j with the events sc->events, sc->mult given (the
   exact ones, or others for a test that a wrong kind is caught); contact_s[s]
   (s = 0..3): the circle point +-a +-1 (s & 1: -a, s & 2: -1) is on a root,
   or NULL. Returns sc->count.status. */
int atlas_section_count_given(atlas_section_count_struct *sc, atlas_fibre_t Fb, const atlas_t A, slong j,
                              const int *contact_s);

/* The count at a point (a*, k) of one curve, a simple zero along a line
   (a section over a rational k, or a point of a fibre over an irrational
   k): sc->events, sc->mult, sc->mult_x, sc->nfac_x, sc->kind given; the kind's
   rule from the neighbours L and R along the line (one kind X besides the
   meets-spurious ones, which change no count: X's rule, with X's curves
   vanishing to the first order from one factor), and the recomputation at the point
   with the balls of (a*, k) that balls(a, k, data, prec) gives (0 when it
   cannot). Returns sc->count.status. */
typedef int (*atlas_ball_fn)(arb_t a, arb_t k, void *data, slong prec);
/* root i of the n disjoint discs z of a real polynomial: 1 real, 0 not real, -1
   undecided (cont_atlas_cell1.c) */
int atlas_root_real(const acb_struct *z, slong n, slong i);
/* f of degree n >= 2 known to have exactly one double root, real, and no triple
   one: z[0 .. n-3] the isolated discs of the simple roots, z[n-2] the double root
   (imaginary part 0); 1 when proven at prec, else 0 (cont_atlas_cell1.c). */
int atlas_roots_one_double(acb_ptr z, const acb_poly_t f, slong n, slong prec);
int atlas_point_count(atlas_section_count_struct *sc, const atlas_t A, const atlas_count_struct *L,
                      const atlas_count_struct *R, const int *contact_s, atlas_ball_fn balls, void *data);
/* ATLAS_EV_* of a curve by its name; the name of an event bit */
int atlas_curve_event(const char *name);
const char *atlas_event_name(int bit);

/* ---- the cylindrical decomposition of the strip (cont_atlas_cad.c) ---- */

#define ATLAS_MAX_FAC 64

/* The fibre over an irrational critical value k = k_c (cont_atlas_irr.c,
   notes/atlas.md "The fibres over the irrational critical k"): its points
   (the positive real a where an event curve vanishes at k_c, algebraic),
   the open a-intervals between them with rational witnesses counted by the
   segment argument, and the points counted by the kind's rule. */
typedef struct
{
    fmpz_poly_t m;             /* irreducible, k_c one of its real roots */
    arb_t kval;                /* k_c's isolating ball (the decomposition's) */
    arb_t kball;               /* k_c at the precision of the points */
    slong prec;
    int status;                /* ATLAS_OK: the points isolated and every open interval counted */
    char reason[240];
    slong *ord_lc, *ord_disc, *ord_res;   /* orders of m in lc_a, disc_a of each factor, Res_a of each pair (i < j: [i nfac + j]) */
    slong npt;                 /* points of the fibre (0-cells), sorted */
    arb_struct *pt;            /* a* */
    arf_struct *pt_lo, *pt_hi; /* bounds of all the root balls that make the point */
    ulong *pt_fac;             /* bit i: factor i vanishes there */
    ulong *pt_dbl;             /* bit i: a double root of factor i */
    int *pt_group;
    slong ncell;               /* npt + 1 open a-intervals (1-cells); the last one reaches a -> infinity */
    fmpq *witness;             /* a_w */
    fmpq *klo, *khi;           /* the segment ends k' below and above k_c */
    atlas_count_struct *count;
    slong ncell_decided;
    atlas_section_count_struct *pcount;   /* the points' counts, or NULL */
    slong npt_decided;
}
atlas_irr_fibre_struct;

/* ---- the edge k = 1 at its critical values (cont_atlas_edge.c) ---- */

/* The certified number and types of the equilibria at a = a*, the one real
   root of the irreducible apoly in aball (a* > 0), for the system S of
   q1 = q2 (and S's R), counted exactly: every equilibrium lies on y = 0 or
   x = 0 (bif_claim_axes, proven for all a > 0), the irreducible factors of
   L(x, a) and G(0, Y, a) are solved in radicals at a* (Calcium qqbar), the
   disc tests are exact, and the types are the signs of the diagonal Hessian
   (balls from prec up to 8192 bits; a sign is zero only where proven: a
   multiple root, or the other carrier vanishing there). Degenerate
   equilibria are counted in n_degenerate (not in the types) and described in
   deg. ATLAS_OK: complete and certified; ATLAS_UNDECIDED with the reason
   (the claim not proven, a factor not solvable by one square root, a type
   undecided); ATLAS_ERROR: refused input (S not of q1 = q2, apoly reducible,
   aball not holding exactly one real root, a* <= 0). a* may be rational. */
int atlas_edge_count(atlas_count_struct *c, char *deg, size_t degn, const bif_system_t S, const fmpz_poly_t apoly,
                     const arb_t aball, slong prec);

/* The one real root of f in the ball b as an exact algebraic number r: 1, or
   0 when b does not hold exactly one (each real root's enclosure refined to
   8192 bits until it lies in b or misses it), -1 when f is not irreducible
   (cont_atlas_at.c). */
int atlas_root_in_ball_qqbar(qqbar_t r, const fmpz_poly_t f, const arb_t b);

/* The certified count at a = a* (the one real root of the irreducible apoly in
   aball, a* > 0) for q1, q2, R of p (p->a unused), by the atlas
   (cont_atlas_at.c): reduced to the strip (A* = a* / R, k = q2/q1 or its
   inverse), A* located exactly in the fibre over the rational k (balls, then
   qqbar where they meet): on a section its certified count (degenerate ones
   described in deg), else the certified count of its open cell. ATLAS_UNDECIDED
   for k in {0, 1, -1} (the tables' own fibres) or when the fibre is not
   certified there; ATLAS_ERROR for a refused input. */
int atlas_count_at(atlas_count_struct *c, char *deg, size_t degn, const atlas_t A, const foilx_params_t p,
                   const fmpz_poly_t apoly, const arb_t aball);

/* The certified count at the critical value a* (the one real root of the
   irreducible apoly in aball) of the one-parameter table of q1, q2, R of p,
   S its system (cont_atlas_value.c), by every method that applies: q1 = q2
   exactly on the axes (atlas_edge_count); a rational a* by the table's two
   enumerations there (bif_count_at); both must agree when both certify;
   otherwise, when A is given, located in the atlas (atlas_count_at; A is
   derived here on first use, *A_ready then 1, the caller clears it).
   *methods: the ATLAS_BY_* the certified count rests on (0 when undecided).
   Returns c->status (ATLAS_OK or ATLAS_UNDECIDED with the reason). */
enum { ATLAS_BY_AXES = 1, ATLAS_BY_ENUMERATION = 2, ATLAS_BY_ATLAS = 4 };
int atlas_value_count(atlas_count_struct *c, char *deg, size_t degn, int *methods, const bif_system_t S,
                      const foilx_params_t p, const fmpz_poly_t apoly, const arb_t aball, atlas_struct *A,
                      int *A_ready);

/* one critical value a* of the table of an edge k = +-1 (or 0), counted at the point */
typedef struct
{
    fmpq_t k;
    fmpz_poly_t poly;          /* irreducible in a */
    arb_t value;               /* isolating ball (the table's) */
    atlas_count_struct count;  /* ATLAS_OK: certified */
    char degenerate[240];
    int methods;               /* ATLAS_BY_AXES (k = 1) and / or ATLAS_BY_ENUMERATION (a* rational): what
                                  the certified count rests on (equal when both) */
}
atlas_edge_point_struct;

typedef struct
{
    int status;                /* ATLAS_OK: every critical k isolated, every 2-cell counted and certified */
    char reason[200];
    slong nproj;               /* projection polynomials in k formed */
    slong maxdeg;              /* their largest degree */
    slong ncrit;               /* critical k values in (-1, 1), 0 among them */
    fmpz_poly_struct *kpoly;   /* irreducible defining polynomial of each */
    arb_struct *kval;          /* isolating balls, sorted, disjoint */
    slong nint;                /* open k-intervals: ncrit + 1 */
    atlas_fibre_struct *fib;   /* the fibre over the rational witness of each interval */
    slong ncells2;             /* 2-cells (open) */
    slong count_cells[16];     /* number of 2-cells with each count (0..15) */
    slong max_count;
    /* the lower-dimensional cells */
    slong ncells1, ncells1_decided;   /* sections over the open k-intervals (1-cells) */
    slong ncells1_direct;      /* decided ones also recomputed at the algebraic point */
    slong count_cells1[16];    /* decided 1-cells with each count */
    slong ncells1_kind[8];     /* 1-cells by single kind (bit index of ATLAS_EV_*); [7]: several kinds */
    slong ncells1_kind_decided[8];
    slong nfib_crit_decided;   /* fibres over critical k values decided (k = 0: the one-parameter table) */
    slong ncells_crit_decided, ncells_crit_undecided;   /* their cells (1- and 0-cells) */
    slong ncells_edge_decided, ncells_edge_undecided;   /* the edges k = 1, k = -1 (one-parameter tables) */
    char crit_reason[320];     /* why the other fibres over critical k are undecided */
    /* the irreducible factors in (a, k) of the curves that involve a, and the projection kept */
    slong nfac;
    fmpz_poly_struct **fac_cf; /* coefficients in a, polynomials in k */
    slong *fac_deg;            /* deg_a */
    int *fac_even;             /* a polynomial in a^2 */
    char fac_name[ATLAS_MAX_FAC][24];   /* the first curve it divides */
    fmpz_poly_struct *fac_disc;    /* disc_a (zero when deg_a < 2) */
    fmpz_poly_struct *fac_res;     /* Res_a of the pairs i < j at [i nfac + j] */
    slong *curve_fac_exp;      /* ncurves x nfac: exponent of factor j in curve i */
    /* the fibres over the irrational critical k values */
    slong nirr_k, maxdeg_irr;  /* irrational critical values, the largest degree of their polynomials */
    slong nirr;                /* their fibres computed (atlas_cad_compute_irr), 0 before */
    atlas_irr_fibre_struct *irr;
    slong nirr_isolated;       /* fibres with their points isolated */
    slong irr_cells_decided, irr_cells_undecided;   /* open a-intervals (1-cells) */
    slong irr_pts_decided, irr_pts_undecided;       /* points (0-cells) */
    slong irr_pts_two_decided, irr_pts_two_undecided;   /* those where two or more curve factors meet */
    slong irr_pts_two_sep_decided;   /* of those decided: two kinds that change counts (on different equilibria) */
    slong irr_count_cells[16], irr_count_pts[16];
    slong irr_max_count;
    /* the critical values of the tables of k = 0, 1, -1, counted at the point */
    slong nedge_pts;
    atlas_edge_point_struct *edge_pts;
    double seconds_irr;
    double seconds_cells1;
    double seconds;
}
atlas_cad_struct;

typedef atlas_cad_struct atlas_cad_t[1];

/* The projection onto k of the event curves (leading and constant
   coefficients in a, discriminants in a, pairwise resultants in a of their
   irreducible factors), its real roots in (-1, 1) isolated (with k = 0), and
   over a rational witness of each open k-interval the fibre with every
   a-cell counted (certified). Over an interval the sections are delineable,
   so the cell i of the fibre over any rational k in it is the same 2-cell. */
int atlas_cad_compute(atlas_cad_t C, const atlas_t A);
void atlas_cad_clear(atlas_cad_t C);
/* The fibres over the irrational critical k values (cont_atlas_irr.c), after
   atlas_cad_compute (the summary needs them; --query and the figure do not:
   a rational k is never on them). */
void atlas_cad_compute_irr(atlas_cad_t C, const atlas_t A);
/* The fibre over the critical value j (irrational): the points, the open
   a-intervals counted by the segment argument (F->status ATLAS_OK when all
   are). Needs C's factors and projection (atlas_cad_compute). */
int atlas_irr_fibre_compute(atlas_irr_fibre_struct *F, const atlas_cad_struct *C, const atlas_t A, slong j);
void atlas_irr_fibre_clear(atlas_irr_fibre_struct *F);
/* The count at the point g of F with sc->events, sc->mult, sc->kind given
   (the exact ones, or others for a test that a wrong kind is caught) and the
   neighbours L, R along the fibre (F's, or tampered ones); undecided unless
   exactly one curve factor vanishes there, or one besides factors of the
   meets-spurious curves only. Returns sc->count.status. */
int atlas_irr_point_count_given(atlas_section_count_struct *sc, const atlas_cad_struct *C, const atlas_irr_fibre_struct *F,
                                const atlas_t A, slong g, const atlas_count_struct *L, const atlas_count_struct *R);
/* The count at (a_w, k_c) by the segment argument (the curves at a = a_w
   enclosed over a ball around k_c excluding 0; the core at both ends klo, khi,
   equal); exported for the tests. */
int atlas_irr_segment_count(atlas_count_struct *c, fmpq_t klo, fmpq_t khi, const atlas_t A, const fmpq_t aw,
                            const fmpz_poly_t m, const arb_t kval);

/* The open k-interval containing the rational k0 (>= 0), or -1 - j when k0
   is the critical value j, or -1000000 outside (-1, 1). */
slong atlas_cad_locate_k(const atlas_cad_t C, const fmpq_t k0);

#ifdef __cplusplus
}
#endif

#endif
