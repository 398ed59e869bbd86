/* Build-time generator, the closed forms of the strip (gen_closed.c); shared
   with gen_system.c. */
#ifndef FOILX_GEN_CLOSED_H
#define FOILX_GEN_CLOSED_H

#include <stdio.h>
#include <flint/fmpz_mpoly.h>

/* writes f (variables x, Y, a, k) as poly_strip_data_poly NAME_DATA (gen_system.c) */
void write_strip(FILE *out, const char *name, const fmpz_mpoly_t f, const fmpz_mpoly_ctx_t zc);

/* Derives and checks the closed forms (poly_system_data.h, poly_closed_data)
   and writes poly_closed_embedded; sP, sG: the strip's cleared system as
   written by gen_system.c. Returns 0 (message on stderr) when a check fails. */
int gen_closed_write(FILE *out, const fmpz_mpoly_t sP, const fmpz_mpoly_t sG, const fmpz_mpoly_ctx_t zc);

#endif
