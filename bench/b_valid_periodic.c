/* Benchmark of the certified periodic orbits (dyn_valid_periodic.h), (2.1):
   the Lyapunov orbit through the Fig. 5 line y = 1.8 (brake, T = 50.6), the
   one through y = 0.6 (T ~ 70, closer to the maximum) and the mirror-symmetric
   orbit through y = 3 (T = 116.1), each at 64 and 128 bits. The float guess
   (dyn_periodic, Newton) is computed once and not timed. CPU time of one
   thread (clock()), the median over the repetitions. Rows "E": the same
   orbit proven at the given energy (the midpoint of the 64-bit line proof's
   energy ball; 3-D Krawczyk; the rad column is then the y0 ball's).
   Usage: b_valid_periodic [REPS] (default 3). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <flint/flint.h>
#include "dyn_periodic.h"
#include "dyn_valid_periodic.h"
#include "model.h"

static int cmp(const void *a, const void *b)
{
    double x = *(const double *) a, y = *(const double *) b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    int reps = argc > 1 ? atoi(argv[1]) : 3;
    if (reps < 1 || reps > 1000)
        reps = 3;
    foilx_params_t p;
    foilx_params_init(p);
    model_d_t M;
    model_d_init(M, p);
    dyn_periodic_opts_t so;
    dyn_periodic_opts_init(so);
    struct { double y, x; int mirror; } cases[3] = { { 1.8, 1.44219846155, 0 }, { 0.6, 0.9066449, 0 }, { 3, 2.27258337083, 1 } };
    printf("%-5s %-6s %4s %10s %24s %10s %10s %7s\n", "y0", "kind", "bits", "CPU s", "period", "rad T", "rad x0", "steps");
    for (int c = 0; c < 3; c++)
    {
        double x = cases[c].x, t, pm, pres;
        if (dyn_periodic_d_next_rest(&t, &pm, M, x, cases[c].y, 1.0, 400, so) != 0)
            continue;
        int rc = cases[c].mirror ? dyn_periodic_d_brake_mirror_on_line(&x, &t, &pres, M, cases[c].y, so)
                                 : dyn_periodic_d_brake_on_line(&x, &t, &pres, M, cases[c].y, so);
        if (rc != 0)
        {
            printf("%-5g no float guess\n", cases[c].y);
            continue;
        }
        for (int b = 0; b < 2; b++)
        {
            dyn_valid_periodic_opts_t o;
            dyn_valid_periodic_opts_init(o);
            if (b)
            {
                o->v.prec = 128;
                o->v.order = 30;
                o->v.step_tol = 1e-28;
            }
            dyn_valid_periodic_result_t r;
            dyn_valid_periodic_result_init(r);
            arb_t y0;
            arb_init(y0);
            arb_set_d(y0, cases[c].y);
            double *ts = malloc(reps * sizeof *ts);
            int ok = 1;
            for (int k = 0; k < reps; k++)
            {
                clock_t c0 = clock();
                ok &= dyn_valid_periodic_prove(r, p, y0, x, t, cases[c].mirror ? DYN_VALID_BRAKE_MIRROR : DYN_VALID_BRAKE,
                                               o, NULL, NULL);
                ts[k] = (double) (clock() - c0) / CLOCKS_PER_SEC;
            }
            qsort(ts, reps, sizeof *ts, cmp);
            printf("%-5g %-6s %4ld %10.3f %24.17g %10.2e %10.2e %7ld%s\n", cases[c].y, cases[c].mirror ? "mirror" : "brake",
                   (long) o->v.prec, ts[reps / 2], arf_get_d(arb_midref(r->T), ARF_RND_NEAR), mag_get_d(arb_radref(r->T)),
                   mag_get_d(arb_radref(r->x0)), r->nsteps, ok ? "" : "  NOT PROVEN");
            if (b == 0 && ok)
            {
                /* the same orbit at the given energy E = the midpoint of its energy ball (3-D Krawczyk) */
                arb_t E;
                arb_init(E);
                arb_set_arf(E, arb_midref(r->E));
                int oke = 1;
                for (int k = 0; k < reps; k++)
                {
                    clock_t c0 = clock();
                    oke &= dyn_valid_periodic_prove_energy(r, p, E, x, cases[c].y, t,
                                                           cases[c].mirror ? DYN_VALID_BRAKE_MIRROR : DYN_VALID_BRAKE, o,
                                                           NULL, NULL);
                    ts[k] = (double) (clock() - c0) / CLOCKS_PER_SEC;
                }
                qsort(ts, reps, sizeof *ts, cmp);
                printf("%-5s %-6s %4ld %10.3f %24.17g %10.2e %10.2e %7ld%s\n", "E", cases[c].mirror ? "mirror" : "brake",
                       (long) o->v.prec, ts[reps / 2], arf_get_d(arb_midref(r->T), ARF_RND_NEAR),
                       mag_get_d(arb_radref(r->T)), mag_get_d(arb_radref(r->y0)), r->nsteps, oke ? "" : "  NOT PROVEN");
                arb_clear(E);
            }
            free(ts);
            arb_clear(y0);
            dyn_valid_periodic_result_clear(r);
        }
    }
    foilx_params_clear(p);
    flint_cleanup();
    return 0;
}
