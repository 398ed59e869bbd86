/* Shared by the tests of the fibres over irrational critical k (t_atlas_irr,
   t_atlas_irr_points): printing a rational, k_c as a rational near its ball,
   and equal counts and types. */
#ifndef FOILX_TEST_ATLAS_IRR_TEST_H
#define FOILX_TEST_ATLAS_IRR_TEST_H
#include <arb_fmpz_poly.h>
#include <acb.h>
#include "cont_atlas.h"

/* out of line: GCC 12 warns falsely on fmpq_get_str of a struct member */
static __attribute__((noinline)) char *qs(const fmpq *q)
{
    return fmpq_get_str(NULL, 10, q);
}

/* k_c at 256 bits: the real root of m overlapping kval */
static void kc_mid(fmpq_t km, const atlas_irr_fibre_struct *F)
{
    slong d = fmpz_poly_degree(F->m);
    acb_ptr z = _acb_vec_init(d);
    arb_fmpz_poly_complex_roots(z, F->m, 0, 256);
    for (slong i = 0; i < d; i++)
        if (acb_is_real(z + i) && arb_overlaps(acb_realref(z + i), F->kval))
            arf_get_fmpq(km, arb_midref(acb_realref(z + i)));
    _acb_vec_clear(z, d);
}

/* the same count, types and undecided types */
static int same(const atlas_count_struct *a, const atlas_count_struct *b)
{
    return a->n_axis == b->n_axis && a->n_off == b->n_off && a->n_saddle == b->n_saddle && a->n_max == b->n_max
           && a->n_min == b->n_min && a->n_type_undecided == b->n_type_undecided;
}

#endif
