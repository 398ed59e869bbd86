/* The public exact system over poly_system (poly/poly_system.h): the
   internal system lives behind priv and the public fields point into it. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <foilx/foilx_system.h>
#include "params.h"
#include "poly_system.h"
#include "api_internal.h"

void foilx_system_init(foilx_system_t S)
{
    memset(S, 0, sizeof *S);
}

void foilx_system_clear(foilx_system_t S)
{
    if (S->priv != NULL)
    {
        poly_system_clear(S->priv);
        free(S->priv);
    }
    memset(S, 0, sizeof *S);
}

foilx_status foilx_system_derive(foilx_system_t S, const foilx_params *p, char *msg, size_t msg_len)
{
    char buf[320] = "";
    foilx_system_clear(S);
    if (p != NULL)
    {
        int code = foilx_params_check(buf, sizeof buf, p);
        if (code != FOILX_PARAMS_OK)
        {
            if (msg != NULL && msg_len > 0)
                snprintf(msg, msg_len, "%s", buf);
            return api_params_status(code);
        }
    }
    poly_system_struct *I = malloc(sizeof *I);
    if (I == NULL)
    {
        if (msg != NULL && msg_len > 0)
            snprintf(msg, msg_len, "out of memory");
        return FOILX_ENOMEM;
    }
    if (p != NULL)
        poly_system_init_params(I, p);
    else
        poly_system_init_symbolic(I);
    S->priv = I;
    S->symbolic = I->symbolic;
    S->nvars = poly_system_nvars(I);
    S->ctx = I->ctx;
    S->px = I->px;
    S->py = I->py;
    S->g = I->g;
    S->den = I->den;
    S->line = I->line;
    S->line_den = I->line_den;
    S->den_factors = I->den_factors;
    if (msg != NULL && msg_len > 0)
        msg[0] = '\0';
    return FOILX_OK;
}

const char **foilx_system_var_names(void)
{
    return poly_system_var_names();
}

slong foilx_system_degree_xy(const fmpq_mpoly_t f, const foilx_system_t S)
{
    return S->priv != NULL ? poly_system_degree_xy(f, S->priv) : -1;
}
