/* Benchmark: the elimination with a and k symbolic (poly_atlas_elim_init:
   two resultants, three factorisations, classification, closed form), and
   the certified count at a point from the closed forms (atlas_count_closed)
   against the core's certified enumeration (poly_equilibria_solve) at the
   case (2.1) (a = 2, k = 1/5) and at 200 random rational (a, k) (fixed seed).
   Single thread; wall-clock medians. */
#include <stdio.h>
#include <stdlib.h>
#include "cont_atlas.h"
#include "poly_equilibria.h"
#include "output.h"

static int cmp(const void *a, const void *b)
{
    double x = *(const double *) a, y = *(const double *) b;
    return (x > y) - (x < y);
}

static double median(double *t, int n)
{
    qsort(t, n, sizeof(double), cmp);
    return t[n / 2];
}

static double core_once(const fmpq_t a, const fmpq_t k)
{
    foilx_params_t p;
    poly_equilibria_t R;
    poly_equilibria_opts_t o;
    foilx_params_init(p);
    fmpq_set(p->a, a);
    fmpq_one(p->q1);
    fmpq_set(p->q2, k);
    poly_equilibria_opts_init(o);
    poly_equilibria_init(R);
    double t0 = foilx_wall_seconds();
    poly_equilibria_solve(R, p, o);
    double t = foilx_wall_seconds() - t0;
    poly_equilibria_clear(R);
    foilx_params_clear(p);
    return t;
}

int main(int argc, char **argv)
{
    int n = argc > 1 ? atoi(argv[1]) : 200;
    if (n < 5 || n > 100000)
        n = 200;
    double *t1 = malloc(n * sizeof(double)), *t2 = malloc(n * sizeof(double));
    poly_atlas_system_t S;
    poly_atlas_elim_t E;
    double t0 = foilx_wall_seconds();
    poly_atlas_system_init(S);
    double tsys = foilx_wall_seconds() - t0;
    poly_atlas_elim_init(E, S);
    printf("b_atlas elimination (a, k symbolic): system %.3f s, Res_Y %.3f s, Res_x %.3f s, factor %.3f s, "
           "classify + closed form %.3f s, total %.3f s; Res_Y: %ld terms (deg x %ld, a %ld, k %ld), "
           "Res_x: %ld terms (deg Y %ld, a %ld, k %ld); proven %s\n",
           tsys, E->sec_resultant_y, E->sec_resultant_x, E->sec_factor, E->sec_closed, E->sec_total, (long) E->lenS,
           (long) E->degS[0], (long) E->degS[2], (long) E->degS[3], (long) E->lenT, (long) E->degT[1], (long) E->degT[2],
           (long) E->degT[3], E->ok ? "yes" : "NO");
    fmpq_t a, k;
    fmpq_init(a); fmpq_init(k);
    fmpq_set_si(a, 2, 1);
    fmpq_set_si(k, 1, 5);
    atlas_count_struct c;
    for (int i = 0; i < n; i++)
    {
        double s = foilx_wall_seconds();
        atlas_count_closed(&c, S, E, a, k);
        t1[i] = foilx_wall_seconds() - s;
        t2[i] = core_once(a, k);
    }
    printf("b_atlas (2.1) a = 2, k = 1/5: closed forms %ld equilibria (%s), median %.3f ms; core enumeration median %.3f ms "
           "(%d runs)\n", (long) (c.n_axis + c.n_off), c.status == ATLAS_OK ? "certified" : "undecided",
           1e3 * median(t1, n), 1e3 * median(t2, n), n);
    flint_rand_t st;
    flint_randinit(st);
    int und = 0;
    for (int i = 0; i < n; i++)
    {
        fmpq_set_si(a, 1 + (slong) n_randint(st, 600), 1 + (slong) n_randint(st, 100));
        fmpq_set_si(k, (slong) n_randint(st, 1999) - 999, 1000);
        if (fmpq_is_zero(k))
            fmpq_set_si(k, 1, 7);
        double s = foilx_wall_seconds();
        und += atlas_count_closed(&c, S, E, a, k) != ATLAS_OK;
        t1[i] = foilx_wall_seconds() - s;
        t2[i] = core_once(a, k);
    }
    printf("b_atlas random rational (a, k), %d points: closed forms median %.3f ms (%d undecided), core enumeration "
           "median %.3f ms\n", n, 1e3 * median(t1, n), und, 1e3 * median(t2, n));
    flint_randclear(st);
    fmpq_clear(a); fmpq_clear(k);
    {
        double s = foilx_wall_seconds();
        atlas_t At;
        atlas_cad_t C;
        atlas_init(At);
        atlas_cad_compute(C, At);
        double s1 = foilx_wall_seconds();
        atlas_cad_compute_irr(C, At);
        double s2 = foilx_wall_seconds();
        printf("b_atlas whole atlas (elimination, 20 curves, projection onto k: %ld polynomials of degree <= %ld, %ld critical k, "
               "%ld k-intervals, %ld open 2-cells counted): %s, %.2f s wall (budget 60 s)\n", (long) C->nproj, (long) C->maxdeg,
               (long) C->ncrit, (long) C->nint, (long) C->ncells2, C->status == ATLAS_OK ? "certified" : "UNDECIDED",
               s2 - s);
        printf("b_atlas lower-dimensional cells: %ld of %ld 1-cells certified, fibres over the critical k (rational ones) "
               "included: %.2f s wall of the above\n", (long) C->ncells1_decided, (long) C->ncells1, C->seconds_cells1);
        printf("b_atlas fibres over the %ld irrational critical k: %ld with their points isolated, %ld of %ld open a-intervals "
               "and %ld of %ld points certified: %.2f s wall of the above (without them %.2f s)\n", (long) C->nirr,
               (long) C->nirr_isolated, (long) C->irr_cells_decided, (long) (C->irr_cells_decided + C->irr_cells_undecided),
               (long) C->irr_pts_decided, (long) (C->irr_pts_decided + C->irr_pts_undecided), s2 - s1, s1 - s);
        atlas_cad_clear(C);
        atlas_clear(At);
    }
    poly_atlas_elim_clear(E, S);
    poly_atlas_system_clear(S);
    free(t1); free(t2);
    return 0;
}
