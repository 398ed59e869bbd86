/* The certified count at a critical value of a one-parameter table, by every
   method that applies (notes/bifurcation.md, "At the critical values
   themselves"): q1 = q2 exactly on the axes (atlas_edge_count); a rational
   value by the table's two enumerations there (bif_count_at); otherwise by
   the atlas (atlas_count_at). One place for the summary of `foilx atlas` (the
   points of the edge tables) and for the public tables. */
#include <string.h>
#include "cont_atlas.h"

/* the root of a linear integer polynomial */
static void linear_root(fmpq_t a, const fmpz_poly_t f)
{
    fmpz_neg(fmpq_numref(a), f->coeffs);
    fmpz_set(fmpq_denref(a), f->coeffs + 1);
    fmpq_canonicalise(a);
}

static void from_bif(atlas_count_struct *c, const bif_count_struct *b)
{
    memset(c, 0, sizeof *c);
    c->status = ATLAS_OK;
    c->n_axis = b->n_axis;
    c->n_off = b->n_off;
    c->n_saddle = b->n_saddle;
    c->n_max = b->n_max;
    c->n_min = b->n_min;
    c->n_type_undecided = b->n_type_undecided;
}

static int same_count(const atlas_count_struct *x, const atlas_count_struct *y)
{
    return x->n_axis == y->n_axis && x->n_off == y->n_off && x->n_saddle == y->n_saddle && x->n_max == y->n_max
           && x->n_min == y->n_min && x->n_degenerate == y->n_degenerate;
}

int atlas_value_count(atlas_count_struct *c, char *deg, size_t degn, int *methods, const bif_system_t S,
                      const foilx_params_t p, const fmpz_poly_t apoly, const arb_t aball, atlas_struct *A,
                      int *A_ready)
{
    atlas_count_struct e, b, g;
    char edeg[240] = "", gdeg[240] = "";
    int have_e = 0, have_b = 0, have_g = 0;
    int edge = S->ok && fmpq_equal(p->q1, p->q2);
    *methods = 0;
    if (degn > 0)
        deg[0] = '\0';
    memset(c, 0, sizeof *c);
    c->status = ATLAS_UNDECIDED;
    if (edge)
        have_e = atlas_edge_count(&e, edeg, sizeof edeg, S, apoly, aball, 128) == ATLAS_OK;
    if (fmpz_poly_degree(apoly) == 1)
    {
        fmpq_t a;
        bif_count_struct bc;
        fmpq_init(a);
        linear_root(a, apoly);
        have_b = S->ok && fmpq_sgn(a) > 0 && bif_count_at(&bc, S, a, p) == BIF_OK;
        if (have_b)
            from_bif(&b, &bc);
        fmpq_clear(a);
    }
    if (!edge && !have_b && A != NULL)
    {
        if (!*A_ready)
        {
            atlas_init(A);
            *A_ready = 1;
        }
        have_g = atlas_count_at(&g, gdeg, sizeof gdeg, A, p, apoly, aball) == ATLAS_OK;
    }
    if (have_e && have_b)
    {
        /* two proofs: they must agree in count and types */
        if (!same_count(&e, &b))
        {
            snprintf(c->reason, sizeof c->reason, "the exact count on the axes and the enumerations at the point differ");
            return c->status;
        }
        *c = e;
        *methods = ATLAS_BY_AXES | ATLAS_BY_ENUMERATION;
        snprintf(c->reason, sizeof c->reason, "counted exactly on the axes and by the enumerations at the point, equal");
    }
    else if (have_e)
    {
        *c = e;
        *methods = ATLAS_BY_AXES;
    }
    else if (have_b)
    {
        *c = b;
        *methods = ATLAS_BY_ENUMERATION;
        snprintf(c->reason, sizeof c->reason, "counted by the enumerations at the point");
    }
    else if (have_g)
    {
        *c = g;
        *methods = ATLAS_BY_ATLAS;
    }
    else
    {
        const char *why = edge ? e.reason : A != NULL ? g.reason
                          : fmpz_poly_degree(apoly) == 1 ? "the enumerations at the point did not certify"
                                                         : "an irrational value off q1 = q2 and no atlas given";
        snprintf(c->reason, sizeof c->reason, "%.190s", why);
        return c->status;
    }
    if (degn > 0)
        snprintf(deg, degn, "%s", (*methods & ATLAS_BY_ATLAS) ? gdeg : edeg);
    return c->status;
}
