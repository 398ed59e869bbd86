/* Built against the installed foilx through pkg-config only. */
#include <stdio.h>
#include <math.h>
#include <foilx.h>

int main(void)
{
    foilx_params_t p;
    model_d_t M;
    double U;
    foilx_params_init(p);
    model_d_init(M, p);
    U = model_d_U(M, 0.0, 3.0);
    foilx_params_clear(p);
    flint_cleanup();
    if (!(U < 0) || !isfinite(U))
    {
        printf("consumer: unexpected U = %g\n", U);
        return 1;
    }
    printf("consumer: U(0, 3) = %.15g for (2.1)\n", U);
    return 0;
}
