/* The public certified basins (basins --certify) over dyn_valid_basins:
   CERTIFIED labels from validated Taylor integration in Arb balls. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <foilx/foilx_dynamics.h>
#include "params.h"
#include "dyn_valid_basins.h"
#include "api_internal.h"
#include "api_runs.h"

_Static_assert((int) FOILX_OUTCOME_FALLS_LEFT == (int) DYN_VALID_FALLS_LEFT
               && (int) FOILX_OUTCOME_ESCAPES == (int) DYN_VALID_ESCAPES
               && (int) FOILX_OUTCOME_FAILED == (int) DYN_VALID_FAILED
               && (int) FOILX_VALID_DIRECT == (int) DYN_VALID_DIRECT
               && (int) FOILX_VALID_LOHNER == (int) DYN_VALID_LOHNER, "certified labels");

#define CERT_MAX_PIXELS 400000.0

static foilx_status say(char *msg, size_t len, foilx_status st, const char *what)
{
    if (msg != NULL && len > 0)
        snprintf(msg, len, "%s", what);
    return st;
}

void foilx_basins_cert_opts_init(foilx_basins_cert_opts_t co)
{
    dyn_valid_basins_opts_t vo;
    dyn_valid_basins_opts_init(vo);
    co->passes = vo->passes;
    co->method = (foilx_valid_method) vo->v.method;
    co->tmax = vo->v.tmax;
    co->progress = NULL;
    co->progress_arg = NULL;
}

/* The internal options of co (NULL: the defaults), checked. */
static foilx_status cert_opts_from(dyn_valid_basins_opts_t vo, const foilx_basins_cert_opts_struct *co, char *msg,
                                   size_t len)
{
    char buf[256];
    dyn_valid_basins_opts_init(vo);
    if (co != NULL)
    {
        if (co->passes < 1 || co->passes > 4)
        {
            snprintf(buf, sizeof buf, "passes = %d: must be 1 .. 4", co->passes);
            return say(msg, len, FOILX_EOPTION, buf);
        }
        if (co->method != FOILX_VALID_DIRECT && co->method != FOILX_VALID_LOHNER)
            return say(msg, len, FOILX_EOPTION, "method must be FOILX_VALID_DIRECT or FOILX_VALID_LOHNER");
        if (!(co->tmax > 0 && isfinite(co->tmax)))
        {
            snprintf(buf, sizeof buf, "time limit tmax = %g: must be finite and > 0", co->tmax);
            return say(msg, len, FOILX_EOPTION, buf);
        }
        vo->passes = co->passes;
        vo->v.tmax = co->tmax;
        vo->v.method = (dyn_valid_method) co->method;
        /* from pass 2 on: Lohner (then doubling the precision from pass 2
           when pass 1 is Lohner already, dyn_valid_basins.h) */
        if (vo->v.method == DYN_VALID_LOHNER)
            vo->escalate = DYN_VALID_LOHNER;
    }
    if (!dyn_valid_basins_opts_validate(vo, buf, sizeof buf))
        return say(msg, len, FOILX_EOPTION, buf);
    return FOILX_OK;
}

foilx_status foilx_basins_cert_pass(const char **method, long *prec, long *order, const foilx_basins_cert_opts_t co,
                                    int pass)
{
    dyn_valid_basins_opts_t vo;
    if (cert_opts_from(vo, co, NULL, 0) != FOILX_OK || pass < 1 || pass > vo->passes)
        return FOILX_EOPTION;
    dyn_valid_opts_struct o;
    dyn_valid_basins_pass_opts(&o, vo, pass);
    if (method != NULL)
        *method = dyn_valid_method_name(o.method);
    if (prec != NULL)
        *prec = (long) o.prec;
    if (order != NULL)
        *order = (long) o.order;
    return FOILX_OK;
}

void foilx_basins_cert_init(foilx_basins_cert_t C)
{
    memset(C, 0, sizeof *C);
}

void foilx_basins_cert_clear(foilx_basins_cert_t C)
{
    free(C->label); free(C->pass); free(C->t_lo); free(C->t_hi); free(C->gap); free(C->r_esc);
    free(C->nsteps); free(C->reason);
    memset(C, 0, sizeof *C);
}

foilx_status foilx_basins_certify(foilx_basins_cert_t C, const foilx_params *p, const foilx_basins_opts_t bo,
                                  const foilx_basins_cert_opts_t co, const unsigned char *hint, char *msg,
                                  size_t msg_len)
{
    char buf[320];
    dyn_basins_opts_t b;
    dyn_valid_basins_opts_t vo;
    foilx_status st;
    foilx_basins_cert_clear(C);
    if (p == NULL)
        return say(msg, msg_len, FOILX_EBADVALUE, "no parameter set (NULL)");
    int code = foilx_params_check(buf, sizeof buf, p);
    if (code != FOILX_PARAMS_OK)
        return say(msg, msg_len, api_params_status(code), buf);
    if ((st = api_basins_opts_from(b, bo, msg, msg_len)) != FOILX_OK
        || (st = cert_opts_from(vo, co, msg, msg_len)) != FOILX_OK)
        return st;
    if ((double) b->nx * b->ny > CERT_MAX_PIXELS)
    {
        snprintf(buf, sizeof buf, "certified basins on %d x %d pixels: at most 400000 pixels (about 5 ms each per core)",
                 b->nx, b->ny);
        return say(msg, msg_len, FOILX_ELIMIT, buf);
    }
    api_hooks H;
    api_hooks_init(&H, co != NULL ? co->progress : NULL, co != NULL ? co->progress_arg : NULL, NULL, NULL);
    if (H.progress != NULL)
    {
        b->progress = api_hooks_progress;
        b->progress_data = &H;
    }
    dyn_valid_basins_t R;
    dyn_valid_basins_init(R);
    code = dyn_valid_basins_compute(R, p, b, vo, hint);
    if (code != 0)
    {
        dyn_valid_basins_clear(R);
        if (code == -2)
            return say(msg, msg_len, FOILX_ECANCELED, "cancelled by the caller (progress hook)");
        return say(msg, msg_len, FOILX_ENOMEM, "out of memory");
    }
    C->nx = R->nx;
    C->ny = R->ny;
    C->label = R->label; R->label = NULL;
    C->pass = R->pass; R->pass = NULL;
    C->t_lo = R->t_lo; R->t_lo = NULL;
    C->t_hi = R->t_hi; R->t_hi = NULL;
    C->gap = R->gap; R->gap = NULL;
    C->r_esc = R->r_esc; R->r_esc = NULL;
    C->nsteps = R->nsteps; R->nsteps = NULL;
    C->reason = R->reason; R->reason = NULL;
    memcpy(C->count, R->count, sizeof C->count);
    C->ndomain = R->ndomain;
    C->ncert = R->ncert;
    memcpy(C->nrun, R->nrun, sizeof C->nrun);
    C->hint_agree = R->hint_agree;
    C->hint_disagree = R->hint_disagree;
    C->hint_undecided = R->hint_undecided;
    C->seconds = R->seconds;
    C->cpu_seconds = R->cpu_seconds;
    C->threads = R->threads;
    dyn_valid_basins_clear(R);
    say(msg, msg_len, FOILX_OK, "");
    return C->ncert == C->ndomain ? FOILX_OK : FOILX_UNDECIDED;
}
