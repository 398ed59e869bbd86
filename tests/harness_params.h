/* Random exact parameter sets for the tests (fixed-seed generator given by
   the caller): a in (0, 40], q1, q2 in [-10, 10] with small denominators and
   not both zero, R, rho > 0, m >= 0. */
#ifndef FOILX_TEST_HARNESS_PARAMS_H
#define FOILX_TEST_HARNESS_PARAMS_H

#include <flint/flint.h>
#include "params.h"

static inline void foilx_test_random_params(foilx_params_t p, flint_rand_t st)
{
    fmpq_set_si(p->a, 1 + n_randint(st, 40), 1 + n_randint(st, 10));
    fmpq_set_si(p->q1, (slong) n_randint(st, 21) - 10, 1 + n_randint(st, 4));
    fmpq_set_si(p->q2, (slong) n_randint(st, 21) - 10, 1 + n_randint(st, 4));
    if (fmpq_is_zero(p->q1) && fmpq_is_zero(p->q2))
        fmpq_one(p->q1);
    fmpq_set_si(p->R, 1 + n_randint(st, 8), 1 + n_randint(st, 8));
    fmpq_set_si(p->rho, 1 + n_randint(st, 5), 1 + n_randint(st, 3));
    fmpq_set_si(p->m, n_randint(st, 5), 1);
}

#endif
