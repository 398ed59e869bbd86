/* Fuzz harness of the certified enumeration poly_equilibria_solve on small
   random rationals (both signs of q, q2 = 0, q1 = -q2, R != 1 all reachable
   from the bytes), checked against an independent route: every certified box
   holds a zero of grad U (the model's ball evaluator, not the exact system),
   lies in the domain, and the subdivision search of tests/poly/
   independent_search.h finds no zero outside the reported boxes; the mirror
   (q1 <-> q2) gives the mirrored count. An undecided result is allowed (it
   is honest), a wrong certificate aborts with the parameters printed.
   Built with libFuzzer (FOILX_FUZZ=ON) or as the test fuzz_solve (seeded
   replay; FOILX_TEST_MULTIPLIER scales it). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <flint/fmpq.h>
#include "params.h"
#include "model.h"
#include "poly_equilibria.h"
#include "independent_search.h"
#include "fuzz_common.h"

static void fail(const foilx_params_t p, const char *what)
{
    char *s[4];
    const fmpq *v[4] = { p->a, p->q1, p->q2, p->R };
    for (int i = 0; i < 4; i++) s[i] = fmpq_get_str(NULL, 10, v[i]);
    fprintf(stderr, "fuzz_solve: %s at a=%s q1=%s q2=%s R=%s\n", what, s[0], s[1], s[2], s[3]);
    abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    uint8_t b[9] = { 0 };
    memcpy(b, data, size < 9 ? size : 9);
    foilx_params_t p, q;
    foilx_params_init(p);
    foilx_params_init(q);
    fmpq_set_si(p->a, 1 + b[0] % 48, 1 + b[1] % 8);
    fmpq_set_si(p->q1, (slong) (b[2] % 21) - 10, 1 + b[3] % 4);
    fmpq_set_si(p->q2, (slong) (b[4] % 21) - 10, 1 + b[5] % 4);
    if (b[8] % 5 == 0) fmpq_neg(p->q2, p->q1);   /* q1 = -q2 */
    if (b[8] % 5 == 1) fmpq_zero(p->q2);         /* one source */
    if (fmpq_is_zero(p->q1) && fmpq_is_zero(p->q2)) fmpq_one(p->q1);
    fmpq_set_si(p->R, 1 + b[6] % 6, 1 + b[7] % 6);

    poly_equilibria_opts_t o;
    poly_equilibria_t r, s;
    poly_equilibria_opts_init(o);
    o->digits = 15;
    poly_equilibria_init(r);
    poly_equilibria_init(s);
    poly_equilibria_solve(r, p, o);
    if (r->status == POLY_CERTIFIED)
    {
        model_arb_t M;
        arb_struct g[2];
        arb_init(g + 0); arb_init(g + 1);
        model_arb_init(M, p, 256);
        for (slong i = 0; i < r->n; i++)
        {
            model_arb_eval(NULL, g, NULL, M, r->eq[i].x, r->eq[i].y, 256);
            if (!arb_contains_zero(g + 0) || !arb_contains_zero(g + 1))
                fail(p, "a certified box where grad U has no zero");
            if (!model_arb_box_in_domain(M, r->eq[i].x, r->eq[i].y, 256))
                fail(p, "a certified box outside the domain");
        }
        model_arb_clear(M);
        arb_clear(g + 0); arb_clear(g + 1);
        double L;
        if (foilx_test_independent_search(&L, r, r->n, p) != 0)
            fail(p, "the independent search finds a zero the certified list misses (or cannot decide a box)");
        foilx_params_set(q, p);
        fmpq_swap(q->q1, q->q2);
        poly_equilibria_solve(s, q, o);
        if (s->status == POLY_CERTIFIED && s->n != r->n)
            fail(p, "the mirror q1 <-> q2 gives another certified count");
    }
    poly_equilibria_clear(r);
    poly_equilibria_clear(s);
    foilx_params_clear(p);
    foilx_params_clear(q);
    return 0;
}

#ifndef FOILX_LIBFUZZER
int main(int argc, char **argv)
{
    return foilx_fuzz_replay_main("fuzz_solve", argc, argv, 40);
}
#endif
