/* The generator's own copy of the data: nothing embedded, so the library code
   it runs derives the symbolic system (poly_system_symbolic_shared). */
#include "poly_system_data.h"

const poly_system_data poly_system_embedded = { 0 };
const poly_strip_data poly_strip_embedded = { 0 };
const poly_closed_data poly_closed_embedded = { 0 };
