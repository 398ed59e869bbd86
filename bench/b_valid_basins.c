/* Benchmark of the certified basins (dyn_valid_basins.h): Fig. 5 (parameters
   (2.1), rest, [-5, 5] x [-4, 4]) or Fig. 6 (a = 1.5, aimed V = 1.5,
   [-6, 6]^2) at N x N, wall and CPU time, certified fraction, per-pass runs,
   the undecided reasons, and the agreement with the floating-point basins.
   Usage: b_valid_basins [N [FIG [PASSES [METHOD [ESCALATE]]]]] (default 200 5 2 direct lohner). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <flint/flint.h>
#include "dyn_basins.h"
#include "dyn_valid_basins.h"
#include "model.h"

int main(int argc, char **argv)
{
    int n = argc > 1 ? atoi(argv[1]) : 200, fig = argc > 2 ? atoi(argv[2]) : 5;
    int passes = argc > 3 ? atoi(argv[3]) : 2;
    foilx_params_t p;
    foilx_params_init(p);
    dyn_basins_opts_t bo;
    dyn_basins_opts_init(bo);
    bo->nx = bo->ny = n;
    if (fig == 6)
    {
        foilx_params_set_str(p, "a", "1.5");
        bo->init = DYN_INIT_AIMED;
        bo->V = 1.5;
        bo->xlo = bo->ylo = -6;
        bo->xhi = bo->yhi = 6;
    }
    dyn_valid_basins_opts_t vo;
    dyn_valid_basins_opts_init(vo);
    vo->passes = passes;
    if (argc > 4 && dyn_valid_method_from_name(&vo->v.method, argv[4]) != 0)
    {
        fprintf(stderr, "unknown method %s\n", argv[4]);
        return 2;
    }
    if (argc > 5 && dyn_valid_method_from_name(&vo->escalate, argv[5]) != 0)
    {
        fprintf(stderr, "unknown method %s\n", argv[5]);
        return 2;
    }
    model_d_t M;
    model_d_init(M, p);
    dyn_opts_t o;
    dyn_opts_init(o);
    dyn_basins_t H;
    dyn_basins_init(H);
    dyn_basins_compute(H, M, o, bo);
    printf("Fig. %d, %d x %d: floating-point basins %.2f s wall\n", fig, n, n, H->seconds);
    dyn_valid_basins_t B;
    dyn_valid_basins_init(B);
    if (dyn_valid_basins_compute(B, p, bo, vo, H->label) != 0)
        return 1;
    printf("certified: %ld of %ld pixels in the domain (%.2f %%), wall %.1f s, CPU %.1f s, %d threads, method %s\n",
           B->ncert, B->ndomain, 100.0 * B->ncert / B->ndomain, B->seconds, B->cpu_seconds, B->threads,
           dyn_valid_method_name(vo->v.method));
    printf("labels: left %ld right %ld escapes %ld undecided %ld failed %ld in-disc %ld; runs per pass %ld %ld %ld %ld\n",
           B->count[0], B->count[1], B->count[2], B->count[3], B->count[4], B->count[5],
           B->nrun[0], B->nrun[1], B->nrun[2], B->nrun[3]);
    for (int q = 0; q < passes; q++)
        printf("  pass %d: %ld runs, %.2f s CPU, %.2f ms per run\n", q + 1, B->nrun[q], B->pass_cpu[q],
               B->nrun[q] ? 1e3 * B->pass_cpu[q] / B->nrun[q] : 0.0);
    printf("floating point vs certified: agree %ld, disagree %ld, certified where fp undecided %ld\n",
           B->hint_agree, B->hint_disagree, B->hint_undecided);
    /* reasons */
    const char *rs[16];
    long rc[16];
    int nr = 0;
    for (long k = 0; k < (long) n * n; k++)
        if (B->reason[k] != NULL)
        {
            int f = 0;
            while (f < nr && strcmp(rs[f], B->reason[k]) != 0)
                f++;
            if (f == nr && nr < 16)
            {
                rs[nr] = B->reason[k];
                rc[nr++] = 0;
            }
            if (f < 16)
                rc[f]++;
        }
    for (int f = 0; f < nr; f++)
        printf("  undecided/failed: %ld x %s\n", rc[f], rs[f]);
    dyn_valid_basins_clear(B);
    dyn_basins_clear(H);
    foilx_params_clear(p);
    flint_cleanup();
    return 0;
}
