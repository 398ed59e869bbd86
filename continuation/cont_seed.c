#include "cont_seed.h"

int cont_seed_run(cont_result_t r, const foilx_params_t p, const model_d_t M, const cont_opts_t o)
{
    (void) p;
    return cont_d_run(r, M, NULL, 0, 0, o);
}
