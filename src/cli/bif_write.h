/* The command line's writer of the certified bifurcation tables (public
   types only: a client of foilx_bifurcation.h). */
#ifndef FOILX_BIF_WRITE_H
#define FOILX_BIF_WRITE_H

#include <stdio.h>
#include <foilx/foilx.h>

/* Text, json or latex. The text lists every critical value when all is
   set, else only those where the count or the types change (the cells
   between them merged); json and latex always give the whole table. q1,
   q2, R: the parameters' text as given. */
void bif_write(FILE *fp, const foilx_bifurcation_t T, const char *q1, const char *q2, const char *R,
               const char *format, int all);

#endif
