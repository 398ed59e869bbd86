/* Lazy loading of PLplot, MPI, Calcium and the OpenMP runtime by the
   command line (cmake/lazy_stubs.sh, notes/api.md "Start-up"): what the
   generated resolvers need from the command line. Compiled when
   FOILX_LAZY is on. */
#ifdef FOILX_LAZY
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include "output.h"

void foilx_lazy_fail(const char *lib, const char *what);

/* A library the command needs cannot be loaded: one line, the temporary
   files removed (no partial output), exit 1 (could not finish). */
void foilx_lazy_fail(const char *lib, const char *what)
{
    fprintf(stderr, "foilx: cannot load %s: %s\n", lib, what != NULL ? what : "unknown error");
    foilx_outfile_remove_all();
    exit(1);
}

#ifdef FOILX_LAZY_MPI
void *foilx_lazy_mpi_handle(void);
void *foilx_lazy_mpi_global(const char *name);

/* Open MPI's predefined handles (MPI_COMM_WORLD, MPI_BYTE, ...) are the
   addresses of data in libmpi (cmake/lazy_mpi.h): looked up once loaded. */
void *foilx_lazy_mpi_global(const char *name)
{
    void *p = dlsym(foilx_lazy_mpi_handle(), name);
    if (p == NULL)
        foilx_lazy_fail("libmpi", dlerror());
    return p;
}
#endif
#endif
