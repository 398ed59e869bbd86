/* A user's program (issue 13): one trajectory of (2.1) from rest at
   (0, 3), recorded, against <foilx/foilx.h> only. Prints the outcome, the
   event time, the energy drift, and checks H along the recorded states.
   Valid C11 and C++. Exit 0 when the run ended in an event. */
#include <math.h>
#include <stdio.h>
#include <foilx/foilx.h>

int main(void)
{
    foilx_params *p = foilx_params_new();
    foilx_orbit_t orb;
    foilx_dyn_opts_t o;
    char msg[256];
    double s0[4] = { 0.0, 3.0, 0.0, 0.0 }, worst = 0;
    foilx_orbit_init(orb);
    foilx_dyn_opts_init(o);
    foilx_status st = foilx_orbit_compute(orb, p, s0, o, 1, msg, sizeof msg);
    if (st != FOILX_OK)
    {
        printf("refused: %s: %s\n", foilx_strerror(st), msg);
        return 1;
    }
    for (long k = 0; k < orb->n; k++)
        worst = fmax(worst, fabs(foilx_hamiltonian_d(p, orb->states + 4 * k) - orb->H0) / fabs(orb->H0));
    printf("outcome %s at t = %.10f (%ld steps, %ld states recorded), drift %.2e, recomputed %.2e\n",
           foilx_outcome_name(orb->outcome), orb->t, orb->nsteps, orb->n, orb->drift, worst);
    int ok = (orb->outcome == FOILX_OUTCOME_FALLS_LEFT || orb->outcome == FOILX_OUTCOME_FALLS_RIGHT
              || orb->outcome == FOILX_OUTCOME_ESCAPES) && worst < 1e-8 && orb->n == orb->nsteps + 1;
    foilx_orbit_clear(orb);
    foilx_params_free(p);
    flint_cleanup();
    return ok ? 0 : 1;
}
