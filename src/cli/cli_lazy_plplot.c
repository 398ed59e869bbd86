/* The resolver of the PLplot stubs (cmake/lazy_plplot.sh; compiled when
   FOILX_LAZY_PLPLOT is on): loads PLplot on
   the first call of any of its functions and fills every slot. The command
   line only: on failure it says so in one line and exits with status 1 (a
   figure that cannot be drawn; no partial file is left, the temporary files
   of foilx_outfile are removed by the exit path as on any fatal figure
   error). */
#ifdef FOILX_LAZY_PLPLOT
#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include "output.h"

extern void *foilx_lazy_plplot_slots[];
extern const char *const foilx_lazy_plplot_names[];
extern const char foilx_lazy_plplot_soname[];

void *foilx_lazy_plplot_resolve(long i);

static pthread_once_t once = PTHREAD_ONCE_INIT;

static void fail(const char *what)
{
    fprintf(stderr, "foilx: cannot draw figures: %s\n", what);
    foilx_outfile_remove_all();
    exit(1);
}

static void load(void)
{
    void *h = dlopen(foilx_lazy_plplot_soname, RTLD_NOW | RTLD_GLOBAL);
    if (h == NULL)
        fail(dlerror());
    for (long k = 0; foilx_lazy_plplot_names[k] != NULL; k++)
    {
        void *f = dlsym(h, foilx_lazy_plplot_names[k]);
        if (f == NULL)
            fail(dlerror());
        __atomic_store_n(&foilx_lazy_plplot_slots[k], f, __ATOMIC_RELEASE);
    }
}

void *foilx_lazy_plplot_resolve(long i)
{
    pthread_once(&once, load);
    return __atomic_load_n(&foilx_lazy_plplot_slots[i], __ATOMIC_ACQUIRE);
}
#endif
