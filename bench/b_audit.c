/* Benchmark: the whole paper audit (foilx audit), repeated; prints the total
   and the slowest items. Usage: b_audit [REPEATS] (default 5). */
#include <stdio.h>
#include <stdlib.h>
#include "audit.h"
#include "audit_rf.h"
#include "output.h"

int main(int argc, char **argv)
{
    int reps = argc > 1 ? atoi(argv[1]) : 5;
    double best = 1e300, worst = 0;
    long n = 0;
    double per[128] = { 0 };
    for (int r = 0; r < reps; r++)
    {
        double secs;
        audit_result *res = audit_run_all(&n, &secs);
        if (secs < best) best = secs;
        if (secs > worst) worst = secs;
        for (long k = 0; k < n && k < 128; k++) per[k] += res[k].seconds / reps;
        if (r == reps - 1)
            for (long k = 0; k < n && k < 128; k++)
                if (per[k] > 0.02)
                    printf("  %-18s %.3f s (mean)\n", res[k].item->id, per[k]);
        audit_results_free(res, n);
        audit_rf_ctx_clear();
    }
    printf("b_audit: %ld items, %d runs: best %.3f s, worst %.3f s per full audit\n", n, reps, best, worst);
    flint_cleanup();
    return 0;
}
