/* Benchmark of the validated integrator (dyn_valid.h): the certified outcome
   of a typical start of Fig. 5, parameters (2.1), rest at (0.5, 1.0), which
   falls onto the left source at t = 7.11 (contact-time ball radius below
   t_tol), then a fixed-seed sample of rest starts of Fig. 5's window.
   CPU time of one thread (clock()), the median over the repetitions.
   Usage: b_valid [REPS [SAMPLE [T_TOL [METHOD]]]] (default 50 200 1e-6 direct). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <flint/flint.h>
#include "dyn_valid.h"
#include "model.h"

static int cmp(const void *a, const void *b)
{
    double x = *(const double *) a, y = *(const double *) b;
    return (x > y) - (x < y);
}

typedef struct { double r[3]; int next; } wrap_obs;

static int wrap_observe(void *arg, const arb_t t0, const arb_t t1, arb_srcptr B, arb_srcptr s1)
{
    wrap_obs *W = arg;
    (void) t0; (void) B;
    double t = arf_get_d(arb_midref(t1), ARF_RND_NEAR);
    while (W->next < 3 && t >= 10.0 * (W->next + 1))
    {
        double r = 0;
        for (int i = 0; i < 4; i++)
            r = fmax(r, mag_get_d(arb_radref(s1 + i)));
        W->r[W->next++] = r;
    }
    return 0;
}

int main(int argc, char **argv)
{
    long reps = argc > 1 ? atol(argv[1]) : 50;
    long sample = argc > 2 ? atol(argv[2]) : 200;
    double t_tol = argc > 3 ? atof(argv[3]) : 1e-6;
    const char *method = argc > 4 ? argv[4] : "direct";
    if (reps < 1)
        reps = 1;
    foilx_params_t p;
    model_d_t Md;
    dyn_valid_opts_t o;
    dyn_valid_result_t res;
    arb_struct s[4];
    foilx_params_init(p);
    model_d_init(Md, p);
    dyn_valid_opts_init(o);
    o->t_tol = t_tol;
    if (dyn_valid_method_from_name(&o->method, method) != 0)
    {
        fprintf(stderr, "unknown method %s\n", method);
        return 2;
    }
    dyn_valid_result_init(res);
    for (int i = 0; i < 4; i++)
        arb_init(s + i);

    double *ms = malloc(reps * sizeof(double));
    arb_set_d(s + 0, 0.5);
    arb_set_d(s + 1, 1.0);
    for (long r = 0; r < reps; r++)
    {
        clock_t c0 = clock();
        dyn_valid_outcome(res, p, s, o);
        ms[r] = 1e3 * (double) (clock() - c0) / CLOCKS_PER_SEC;
    }
    qsort(ms, reps, sizeof(double), cmp);
    char *t = arb_get_str(res->t, 15, ARB_STR_NO_RADIUS);
    printf("start (0.5, 1.0) at rest: %s, contact time %s +/- %.3g, %ld steps, order %ld, %ld bits, t_tol %g, method %s\n",
           dyn_valid_status_name(res->status), t, mag_get_d(arb_radref(res->t)), res->nsteps, (long) o->order, (long) o->prec, t_tol,
           dyn_valid_method_name(o->method));
    printf("  CPU time per certified outcome: median %.2f ms, min %.2f ms, max %.2f ms (%ld runs)\n",
           ms[reps / 2], ms[0], ms[reps - 1], reps);
    flint_free(t);
    free(ms);

    /* sample of Fig. 5 starts */
    flint_rand_t st;
    flint_randinit(st);
    long n = 0, cert = 0, steps = 0;
    double total = 0, tmax_cert = 0;
    while (n < sample)
    {
        double x = -5 + 10 * (double) n_randint(st, 1u << 30) / (double) (1u << 30);
        double y = -4 + 8 * (double) n_randint(st, 1u << 30) / (double) (1u << 30);
        if (!model_d_in_domain(Md, x, y))
            continue;
        arb_set_d(s + 0, x);
        arb_set_d(s + 1, y);
        clock_t c0 = clock();
        int stt = dyn_valid_outcome(res, p, s, o);
        total += (double) (clock() - c0) / CLOCKS_PER_SEC;
        steps += res->nsteps;
        if (stt <= DYN_VALID_ESCAPES)
        {
            cert++;
            double tm = arf_get_d(arb_midref(res->t), ARF_RND_NEAR);
            if (tm > tmax_cert)
                tmax_cert = tm;
        }
        n++;
    }
    if (n > 0)
        printf("Fig. 5 sample: %ld rest starts in [-5,5] x [-4,4], %ld certified (%.1f %%), "
           "mean %.2f ms and %.0f steps per start, longest certified contact t = %.1f\n",
           n, cert, 100.0 * cert / n, 1e3 * total / n, (double) steps / n, tmax_cert);
    flint_randclear(st);

    /* wrapping: long runs (contact near t = 30-35, near the separating curve),
       the largest state radius at t = 10, 20, 30 and the outcome, both methods */
    static const double longs[3][2] = { { 2.1666666666666667, -3.8666666666666667 },
                                        { 2.5, -3.8666666666666667 }, { 3.1666666666666667, -3.8666666666666667 } };
    for (int q = 0; q < 3; q++)
        for (int m = 0; m < DYN_VALID_METHODS; m++)
        {
            wrap_obs W = { { 0, 0, 0 }, 0 };
            dyn_valid_opts_t ow;
            dyn_valid_opts_init(ow);
            ow->method = (dyn_valid_method) m;
            ow->t_tol = 1;
            arb_set_d(s + 0, longs[q][0]);
            arb_set_d(s + 1, longs[q][1]);
            arb_zero(s + 2);
            arb_zero(s + 3);
            clock_t c0 = clock();
            int stt = dyn_valid_outcome_obs(res, p, s, ow, wrap_observe, &W);
            double ms = 1e3 * (double) (clock() - c0) / CLOCKS_PER_SEC;
            printf("long run (%.4f, %.4f) %-6s: radius at t = 10, 20, 30: %.2e %.2e %.2e; %s at t = %.2f, %ld steps, %.1f ms%s%s\n",
                   longs[q][0], longs[q][1], dyn_valid_method_name(ow->method), W.r[0], W.r[1], W.r[2],
                   dyn_valid_status_name(stt), arf_get_d(arb_midref(res->t), ARF_RND_NEAR), res->nsteps, ms,
                   res->reason ? ": " : "", res->reason ? res->reason : "");
        }
    for (int i = 0; i < 4; i++)
        arb_clear(s + i);
    dyn_valid_result_clear(res);
    foilx_params_clear(p);
    flint_cleanup();
    return 0;
}
