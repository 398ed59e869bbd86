/* The public printed balls over foilx_arb_get_strs (src/output): the same
   strings the command line prints, in malloc'ed memory. */
#include <stdlib.h>
#include <string.h>
#include <foilx/foilx_ball.h>
#include "output.h"

static char *from_flint(char *s)
{
    char *r = NULL;
    if (s != NULL && (r = malloc(strlen(s) + 1)) != NULL)
        strcpy(r, s);
    flint_free(s);
    return r;
}

foilx_status foilx_ball_get_strs(char **mid, char **rad, const arb_t x, slong digits)
{
    char *m = NULL, *r = NULL;
    if (digits < 1 || digits > 100000)
        return FOILX_EOPTION;
    if (rad == NULL)
    {
        /* the midpoint alone: no radius to bound (the same midpoint string) */
        if (mid == NULL)
            return FOILX_OK;
        if ((*mid = from_flint(foilx_arb_mid_str(x, digits))) == NULL)
            return FOILX_ENOMEM;
        return arf_is_finite(arb_midref(x)) && !mag_is_inf(arb_radref(x)) ? FOILX_OK : FOILX_UNDECIDED;
    }
    int finite = foilx_arb_get_strs(mid != NULL ? &m : NULL, &r, x, digits);
    char *mm = mid != NULL ? from_flint(m) : NULL;
    char *rr = rad != NULL ? from_flint(r) : (flint_free(r), NULL);
    if ((mid != NULL && mm == NULL) || (rad != NULL && rr == NULL))
    {
        free(mm);
        free(rr);
        return FOILX_ENOMEM;
    }
    if (mid != NULL)
        *mid = mm;
    if (rad != NULL)
        *rad = rr;
    return finite ? FOILX_OK : FOILX_UNDECIDED;
}
