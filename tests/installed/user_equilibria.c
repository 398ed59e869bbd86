/* A user's program (issue 13): the certified equilibria of (2.1), a = 2,
   q1 = 5, q2 = 1, against <foilx/foilx.h> only, no string formatting of
   parameters. Valid C11 and C++. Prints one line per equilibrium; exit 0
   when the list is certified. */
#include <stdio.h>
#include <foilx/foilx.h>

int main(void)
{
    foilx_params *p = foilx_params_new();
    foilx_equilibria_t res;
    foilx_status st;
    if (p == NULL)
        return 1;
    foilx_params_set_si(p, "a", 2, 1);
    foilx_params_set_si(p, "q1", 5, 1);
    foilx_params_set_si(p, "q2", 1, 1);
    foilx_equilibria_init(res);
    st = foilx_equilibria_solve(res, p, NULL);
    printf("status: %s; %ld equilibria%s\n", foilx_strerror(st), (long) res->n,
           st == FOILX_OK ? ", the list proven complete" : "");
    for (slong i = 0; i < res->n; i++)
    {
        const foilx_equilibrium_struct *e = res->eq + i;
        /* the box: midpoint +/- radius (doubles, for show; the balls are exact enclosures) */
        printf("(%.12f +/- %.1e, %.12f +/- %.1e) U = %.12f  %s / %s\n",
               arf_get_d(arb_midref(e->x), ARF_RND_NEAR), mag_get_d(arb_radref(e->x)),
               arf_get_d(arb_midref(e->y), ARF_RND_NEAR), mag_get_d(arb_radref(e->y)),
               arf_get_d(arb_midref(e->U), ARF_RND_NEAR), foilx_potential_type_name(e->potential_type),
               foilx_phase_type_name(e->phase_type));
    }
    foilx_equilibria_clear(res);
    foilx_params_free(p);
    flint_cleanup();
    return st == FOILX_OK ? 0 : 1;
}
