/* Force-included (-include) into the command line's sources when MPI is
   loaded lazily (FOILX_LAZY_MPI, Open MPI only): Open MPI's predefined
   handles are addresses of data in libmpi, which function stubs cannot
   defer; OMPI_PREDEFINED_GLOBAL, which every one of them expands through at
   its point of use, becomes a lookup in the library once it is loaded. */
#ifndef FOILX_LAZY_MPI_H
#define FOILX_LAZY_MPI_H
#include <mpi.h>
#ifndef OMPI_PREDEFINED_GLOBAL
#error "FOILX_LAZY_MPI needs Open MPI's mpi.h (OMPI_PREDEFINED_GLOBAL)"
#endif
#undef OMPI_PREDEFINED_GLOBAL
void *foilx_lazy_mpi_global(const char *name);
#define OMPI_PREDEFINED_GLOBAL(type, global) ((type) foilx_lazy_mpi_global(#global))
#endif
