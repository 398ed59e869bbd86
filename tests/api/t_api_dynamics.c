/* The public dynamics (foilx_dynamics.h): energy conservation and the
   mirror symmetry y -> -y of recorded trajectories, every method without
   GSL's error handler being called (the test installs a counting handler:
   the library itself never sets one), the statuses of refused input, and
   basins whose integrated pixels agree with single trajectories. */
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <foilx/foilx.h>
#include "harness.h"

static int gsl_calls = 0;

static void count_gsl(const char *reason, const char *file, int line, int err)
{
    gsl_calls++;
    fprintf(stderr, "  GSL error handler called: %s (%s:%d, %d)\n", reason, file, line, err);
}

int main(void)
{
    foilx_params *p = foilx_params_new();
    foilx_orbit_t orb, mir;
    foilx_dyn_opts_t o;
    char msg[300];
    foilx_status st;
    gsl_set_error_handler(count_gsl);
    foilx_orbit_init(orb);
    foilx_orbit_init(mir);
    foilx_dyn_opts_init(o);
    TEST_CHECK(!strcmp(o->method, "rk8pd") && o->contact_gap == 1e-4 && o->tmax == 200, "defaults");

    /* from rest at (0, 3) for (2.1): recorded, energy kept, mirror image */
    double s0[4] = { 0, 3, 0, 0 }, m0[4] = { 0, -3, 0, 0 };
    st = foilx_orbit_compute(orb, p, s0, o, 1, msg, sizeof msg);
    TEST_CHECK(st == FOILX_OK && msg[0] == '\0', "run: %d %s", (int) st, msg);
    TEST_CHECK(orb->outcome == FOILX_OUTCOME_FALLS_LEFT || orb->outcome == FOILX_OUTCOME_FALLS_RIGHT,
               "a fall from rest, got %s", foilx_outcome_name(orb->outcome));
    TEST_CHECK(orb->n == orb->nsteps + 1 && orb->n > 10, "n %ld, steps %ld", orb->n, orb->nsteps);
    if (orb->n > 1)
    {
        double H0 = foilx_hamiltonian_d(p, s0), worst = 0;
        TEST_CHECK(fabs(H0 - orb->H0) <= 1e-15 * fabs(H0), "H0 %.17g vs %.17g", H0, orb->H0);
        TEST_CHECK(orb->times[0] == 0 && !memcmp(orb->states, s0, sizeof s0), "first state");
        TEST_CHECK(!memcmp(orb->states + 4 * (orb->n - 1), orb->s, sizeof orb->s) && orb->times[orb->n - 1] == orb->t,
                   "last state is the event state");
        for (long k = 1; k < orb->n; k++)
        {
            double H = foilx_hamiltonian_d(p, orb->states + 4 * k);
            worst = fmax(worst, fabs(H - H0) / fabs(H0));
            if (!(orb->times[k] > orb->times[k - 1]))
            {
                TEST_CHECK(0, "times not increasing at %ld", k);
                break;
            }
        }
        TEST_CHECK(worst < 1e-8 && orb->drift < 1e-8, "energy drift %g (reported %g)", worst, orb->drift);
    }
    st = foilx_orbit_compute(mir, p, m0, o, 0, NULL, 0);
    TEST_CHECK(st == FOILX_OK && mir->n == 0 && mir->outcome == orb->outcome && fabs(mir->t - orb->t) <= 1e-9 * orb->t
               && fabs(mir->s[1] + orb->s[1]) <= 1e-8 && fabs(mir->s[0] - orb->s[0]) <= 1e-8,
               "mirror: %s t %.17g vs %.17g", foilx_outcome_name(mir->outcome), mir->t, orb->t);

    /* every method, a fall and an escape, at default and extreme tolerances */
    int nm = foilx_dyn_method_count();
    TEST_CHECK(nm == 8 && foilx_dyn_method_name(nm) == NULL && foilx_dyn_method_name(-1) == NULL, "methods %d", nm);
    for (int i = 0; i < nm; i++)
        for (int tol = 0; tol < 2; tol++)
        {
            foilx_dyn_opts_t q;
            double esc[4] = { 0, 8, 0, 3 };   /* fast, outwards: escapes */
            foilx_dyn_opts_init(q);
            q->method = foilx_dyn_method_name(i);
            TEST_CHECK(foilx_dyn_method_description(i) != NULL, "description %d", i);
            if (tol)
                q->epsabs = q->epsrel = 1e-16;
            q->max_steps = 200000;
            st = foilx_orbit_compute(orb, p, s0, q, 0, msg, sizeof msg);
            TEST_CHECK(st == FOILX_OK && (orb->outcome != FOILX_OUTCOME_FAILED || orb->reason[0] != '\0'),
                       "%s tol %d: %d %s", q->method, tol, (int) st, msg);
            st = foilx_orbit_compute(orb, p, esc, q, 0, msg, sizeof msg);
            TEST_CHECK(st == FOILX_OK, "%s tol %d escape: %d %s", q->method, tol, (int) st, msg);
            if (!tol && st == FOILX_OK)
                TEST_CHECK(orb->outcome == FOILX_OUTCOME_ESCAPES, "%s: escape, got %s (%s)", q->method,
                           foilx_outcome_name(orb->outcome), orb->reason);
        }
    TEST_CHECK(gsl_calls == 0, "GSL's error handler was called %d times", gsl_calls);

    /* refused input, each with its status and a line */
    {
        foilx_dyn_opts_t q;
        double in[4] = { -2, 0.5, 0, 0 }, bad[4] = { 0, NAN, 0, 0 };
        foilx_dyn_opts_init(q);
        q->method = "euler";
        TEST_CHECK(foilx_orbit_compute(orb, p, s0, q, 0, msg, sizeof msg) == FOILX_EBADNAME && msg[0], "method");
        foilx_dyn_opts_init(q);
        q->tmax = -1;
        TEST_CHECK(foilx_orbit_compute(orb, p, s0, q, 0, msg, sizeof msg) == FOILX_EOPTION && strstr(msg, "tmax"),
                   "tmax: %s", msg);
        foilx_dyn_opts_init(q);
        q->max_steps = 20000000;
        TEST_CHECK(foilx_orbit_compute(orb, p, s0, q, 1, msg, sizeof msg) == FOILX_ELIMIT, "record limit");
        TEST_CHECK(foilx_orbit_compute(orb, p, in, NULL, 0, msg, sizeof msg) == FOILX_EDOMAIN, "inside a disc");
        TEST_CHECK(foilx_orbit_compute(orb, p, bad, NULL, 0, msg, sizeof msg) == FOILX_EDOMAIN, "NaN");
        TEST_CHECK(isnan(foilx_hamiltonian_d(p, in)), "H inside a disc");
        foilx_params *z = foilx_params_new();
        foilx_params_set_si(z, "R", 0, 1);
        TEST_CHECK(foilx_orbit_compute(orb, z, s0, NULL, 0, msg, sizeof msg) == FOILX_EDOMAIN && msg[0] == 'R',
                   "R = 0: %s", msg);
        foilx_params_free(z);
        TEST_CHECK(!strcmp(foilx_outcome_name(FOILX_OUTCOME_FORBIDDEN), "forbidden")
                   && !strcmp(foilx_outcome_name(FOILX_OUTCOME_ESCAPES), "escapes"), "outcome names");
    }

    /* basins, every pixel integrated: mirror rows equal, pixels = orbits */
    {
        foilx_basins_t B;
        foilx_basins_opts_t bo;
        foilx_basins_init(B);
        foilx_basins_opts_init(bo);
        bo->nx = 12; bo->ny = 10;
        bo->stride = 1;
        bo->early = 0;
        st = foilx_basins_compute(B, p, NULL, bo, msg, sizeof msg);
        TEST_CHECK(st == FOILX_OK && B->nx == 12 && B->ny == 10, "basins: %d %s", (int) st, msg);
        long sum = 0;
        for (int k = 0; k < 6; k++)
            sum += B->count[k];
        TEST_CHECK(sum == 120, "counts sum to %ld", sum);
        for (int j = 0; j < 10 && st == FOILX_OK; j++)
            for (int i = 0; i < 12; i++)
            {
                unsigned char l = B->label[j * 12 + i];
                TEST_CHECK(l == B->label[(9 - j) * 12 + i], "mirror at (%d, %d)", i, j);
                if (B->how[j * 12 + i] != 1 || l == FOILX_OUTCOME_FORBIDDEN)
                    continue;
                double x = bo->xlo + (i + 0.5) * (bo->xhi - bo->xlo) / 12;
                double y = bo->ylo + (j + 0.5) * (bo->yhi - bo->ylo) / 10, s[4] = { x, y, 0, 0 };
                foilx_orbit_compute(orb, p, s, NULL, 0, NULL, 0);
                TEST_CHECK((unsigned char) orb->outcome == l, "pixel (%d, %d): basins %d, orbit %d", i, j, l,
                           (int) orb->outcome);
            }
        bo->stride = 3;
        TEST_CHECK(foilx_basins_compute(B, p, NULL, bo, msg, sizeof msg) == FOILX_EOPTION && B->label == NULL,
                   "stride 3: %s", msg);
        foilx_basins_clear(B);
    }

    /* scattering: escaping runs have finite angles, b0 as asked */
    {
        foilx_scatter_t S;
        foilx_scatter_opts_t so;
        foilx_scatter_init(S);
        foilx_scatter_opts_init(so);
        so->n = 5;
        so->blo = 20;
        so->bhi = 24;
        st = foilx_scatter_compute(S, p, NULL, so, msg, sizeof msg);
        TEST_CHECK(st == FOILX_OK && S->n == 5, "scatter: %d %s", (int) st, msg);
        for (long k = 0; k < S->n; k++)
        {
            TEST_CHECK(S->b0[k] == 20 + k, "b0[%ld] = %g", k, S->b0[k]);
            if (S->outcome[k] == FOILX_OUTCOME_ESCAPES)
                TEST_CHECK(isfinite(S->theta[k]) && fabs(S->theta[k]) < 0.5, "theta[%ld] = %g", k, S->theta[k]);
        }
        so->E = -1;
        TEST_CHECK(foilx_scatter_compute(S, p, NULL, so, msg, sizeof msg) == FOILX_EOPTION, "E < 0: %s", msg);
        foilx_scatter_clear(S);
    }
    TEST_CHECK(gsl_calls == 0, "GSL's error handler was called %d times", gsl_calls);

    foilx_orbit_clear(orb);
    foilx_orbit_clear(mir);
    foilx_params_free(p);
    return foilx_test_finish("t_api_dynamics");
}
