/* Certified real roots of a squarefree integer polynomial: Descartes' rule
   of signs with bisection (Collins-Akritas) in exact integer arithmetic to
   isolate, then interval Newton (with exact-sign bisection as fallback) in
   Arb to refine. Written here because FLINT 2.9 / Arb 2.23 only offer the
   complex root finder arb_fmpz_poly_complex_roots, which computes all complex
   roots and is several times slower for the small real-root problems of the
   enumeration; it remains the reference in tests/t_poly_realroot.c. */
#ifndef FOILX_POLY_REALROOT_H
#define FOILX_POLY_REALROOT_H

#include <arb.h>
#include <flint/fmpz_poly.h>

#ifdef __cplusplus
extern "C" {
#endif

/* f must be squarefree and nonzero. Writes the real roots of f, ascending,
   into roots (room for deg f entries), each a ball proven to contain exactly
   one root, the balls pairwise disjoint, with radius at most
   2^-bits max(1, |root|) (rational roots found exactly are exact). Returns
   the number of real roots. Never fails (exact isolation; refinement raises
   its precision as needed). */
slong poly_realroot_isolate(arb_ptr roots, const fmpz_poly_t f, slong bits);

#ifdef __cplusplus
}
#endif

#endif
