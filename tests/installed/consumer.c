/* Built against the installed foilx through pkg-config only. */
#include <stdio.h>
#include <foilx/foilx.h>

int main(void)
{
    foilx_params *p = foilx_params_new();
    foilx_equilibria_t r;
    foilx_status st;
    foilx_equilibria_init(r);
    st = foilx_equilibria_solve(r, p, NULL);
    if (st != FOILX_OK || r->n != 3)
    {
        printf("consumer: (2.1) gave status %d (%s), %ld equilibria\n", (int) st, foilx_strerror(st), (long) r->n);
        return 1;
    }
    printf("consumer: (2.1) has %ld equilibria, certified (foilx %s)\n", (long) r->n, foilx_version());
    foilx_equilibria_clear(r);
    foilx_params_free(p);
    flint_cleanup();
    return 0;
}
