/* Benchmark of foilx periodic (notes/performance.md, "Periodic orbits"):
   one Lyapunov family of the saddle x centre equilibrium of (2.1) in the
   upper half plane, N members (default 200) with Floquet multipliers,
   continued by pseudo-arclength (dyn_periodic.h, floating point). Prints
   the wall time, the members, and the largest closure / energy drift.
   Usage: b_periodic [N [a [ds_max]]]. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <gsl/gsl_errno.h>
#include "dyn_periodic.h"
#include "model.h"
#include "params.h"
#include "poly_equilibria.h"

static double wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv)
{
    int N = argc > 1 ? atoi(argv[1]) : 200;
    const char *a = argc > 2 ? argv[2] : "2";
    gsl_set_error_handler_off();
    foilx_params_t p;
    foilx_params_init(p);
    if (!foilx_params_set_str(p, "a", a))
        return 2;
    poly_equilibria_t eq;
    poly_equilibria_opts_t eo;
    poly_equilibria_init(eq);
    poly_equilibria_opts_init(eo);
    double t0 = wall();
    if (poly_equilibria_solve(eq, p, eo) != POLY_CERTIFIED)
    {
        fprintf(stderr, "equilibria not certified: %s\n", eq->reason);
        return 1;
    }
    double teq = wall() - t0;
    model_d_t M;
    model_d_init(M, p);
    double others[32];
    int k = -1, no = 0;
    for (slong i = 0; i < eq->n; i++)
    {
        double x = arf_get_d(arb_midref(eq->eq[i].x), ARF_RND_NEAR), y = arf_get_d(arb_midref(eq->eq[i].y), ARF_RND_NEAR);
        if (eq->eq[i].phase_type == PHASE_SADDLE_CENTER && y > 0 && k < 0)
            k = (int) i;
        else if (no < 16)
        {
            others[2 * no] = x;
            others[2 * no + 1] = y;
            no++;
        }
    }
    if (k < 0)
    {
        fprintf(stderr, "no saddle x centre equilibrium with y > 0\n");
        return 1;
    }
    double ex = arf_get_d(arb_midref(eq->eq[k].x), ARF_RND_NEAR), ey = arf_get_d(arb_midref(eq->eq[k].y), ARF_RND_NEAR);
    double hess[3], omega = arf_get_d(arb_midref(acb_imagref(eq->eq[k].lambda[1])), ARF_RND_NEAR);
    model_d_eval(NULL, NULL, hess, M, ex, ey);
    dyn_periodic_family_opts_t fo;
    dyn_periodic_family_opts_init(fo);
    fo->members = N;
    if (argc > 3)
        fo->ds_max = atof(argv[3]);
    dyn_periodic_family_t F;
    dyn_periodic_family_init(F);
    t0 = wall();
    int st = dyn_periodic_family_compute(F, M, ex, ey, hess, omega, others, no, fo);
    double tf = wall() - t0;
    double cl = 0, dr = 0;
    for (int i = 0; i < F->n; i++)
    {
        cl = fmax(cl, F->orb[i].closure);
        dr = fmax(dr, F->orb[i].drift);
    }
    printf("b_periodic: a = %s, equilibrium (%.6f, %.6f), omega %.12g, T0 %.12g (equilibria %.2f s)\n", a, ex, ey,
           omega, F->T0, teq);
    printf("status %d, members %d, end: %s (%s)\n", st, F->n, dyn_periodic_end_name(F->end), F->end_reason);
    if (F->n > 0)
        printf("E from %.10g to %.10g, T from %.10g to %.10g, bifurcations %d, folds %d\n", F->orb[0].E,
               F->orb[F->n - 1].E, F->orb[0].T, F->orb[F->n - 1].T, F->nbif, F->nfolds);
    printf("largest closure %.3e, largest energy drift %.3e\n", cl, dr);
    printf("wall time %.3f s (%.1f ms per member)\n", tf, 1e3 * tf / (F->n > 0 ? F->n : 1));
    if (getenv("B_PERIODIC_LIST"))
        for (int i = 0; i < F->n; i++)
            printf("%d E %.12g T %.12g trace %.6g |mult| %.4g det %.3g closure %.2e drift %.2e rest (%.6f %.6f) (%.6f %.6f) gap %.3g eqmin %.3g\n",
                   i, F->orb[i].E, F->orb[i].T, F->orb[i].trace, hypot(F->orb[i].mult_re[2], F->orb[i].mult_im[2]),
                   F->orb[i].det, F->orb[i].closure, F->orb[i].drift, F->orb[i].rest[0][0], F->orb[i].rest[0][1],
                   F->orb[i].rest[1][0], F->orb[i].rest[1][1], F->orb[i].gap_min, F->orb[i].eq_min);
    dyn_periodic_family_clear(F);
    poly_equilibria_clear(eq);
    foilx_params_clear(p);
    flint_cleanup();
    return st == 0 ? 0 : 1;
}
