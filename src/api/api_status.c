/* foilx_strerror: the status codes in plain words. */
#include <foilx/foilx.h>

const char *foilx_strerror(foilx_status status)
{
    switch (status)
    {
        case FOILX_OK: return "done";
        case FOILX_UNDECIDED: return "something could not be decided within the budget";
        case FOILX_EBADNAME: return "unknown name";
        case FOILX_EBADVALUE: return "not a valid number";
        case FOILX_EDOMAIN: return "a value is outside the physical domain";
        case FOILX_ELIMIT: return "a value is larger than the library accepts";
        case FOILX_EOPTION: return "an option is out of its range";
        case FOILX_ENOMEM: return "out of memory";
        case FOILX_ENUMERIC: return "the floating-point integration failed";
        case FOILX_ECANCELED: return "cancelled by the caller";
    }
    return "unknown status";
}

const char *foilx_version(void)
{
    return FOILX_VERSION;
}
