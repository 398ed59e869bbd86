/* The public runs hook: a batch of independent trajectories handed to the
   caller as index slices, each a self-contained payload of bytes (model,
   integrator options, capture annuli, initial states) and a result of bytes
   (one record per run). The bytes are the layout the command line's MPI
   runner and its --resume checkpoints have used (par_runs), so that a
   checkpoint written before stays valid. HEURISTIC floating point, as
   dyn_integrate.h. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "api_runs.h"

/* The payload: this header, then 4 n doubles. */
typedef struct
{
    model_d_struct M;
    double epsabs, epsrel, h0, tmax, contact_gap, r_far;
    int64_t max_steps, n;
    int32_t locate, has_early;
    dyn_early_struct early;
    char stepper[64];
}
runs_hdr;

/* One run's result (what basins and scatter read of dyn_result_struct). */
typedef struct
{
    int32_t outcome, early;
    int64_t nsteps;
    double t, t_contact, drift, H0, s[4];
}
runs_rec;

struct foilx_runs_batch_struct
{
    const model_d_struct *M;
    const dyn_opts_struct *o;
    const double *s;
    dyn_result_struct *res;
    long n, nstored;
    unsigned char *stored;
    api_hooks *H;
};

void api_hooks_init(api_hooks *H, foilx_progress_fn progress, void *progress_arg, foilx_runs_fn runs, void *runs_arg)
{
    memset(H, 0, sizeof *H);
    H->progress = progress;
    H->progress_arg = progress_arg;
    H->runs = runs;
    H->runs_arg = runs_arg;
    snprintf(H->stage, sizeof H->stage, "runs");
}

int api_hooks_progress(void *data, const char *stage, long done, long total)
{
    api_hooks *H = data;
    if (stage != H->stage)
        snprintf(H->stage, sizeof H->stage, "%s", stage);
    if (!H->cancelled && H->progress != NULL && H->progress(H->progress_arg, H->stage, done, total) != 0)
        H->cancelled = 1;
    return H->cancelled;
}

int api_hooks_runs(void *data, dyn_result_struct *res, const model_d_struct *M, const dyn_opts_struct *o,
                   const double *s, long n)
{
    api_hooks *H = data;
    if (H->cancelled)
        return -2;
    struct foilx_runs_batch_struct b = { M, o, s, res, n, 0, calloc(n > 0 ? n : 1, 1), H };
    if (b.stored == NULL)
        return -1;
    int st = H->runs(H->runs_arg, &b);
    free(b.stored);
    if (st != 0 || H->cancelled)
    {
        H->cancelled = 1;
        return -2;
    }
    if (b.nstored != n)
    {
        H->incomplete = 1;
        return -1;
    }
    return 0;
}

long foilx_runs_batch_size(const foilx_runs_batch *b)
{
    return b != NULL ? b->n : 0;
}

const char *foilx_runs_batch_stage(const foilx_runs_batch *b)
{
    return b != NULL ? b->H->stage : "";
}

static int slice_ok(const foilx_runs_batch *b, long lo, long hi)
{
    return b != NULL && lo >= 0 && lo < hi && hi <= b->n;
}

foilx_status foilx_runs_batch_pack(void **payload, size_t *len, const foilx_runs_batch *b, long lo, long hi)
{
    *payload = NULL;
    *len = 0;
    if (!slice_ok(b, lo, hi))
        return FOILX_EOPTION;
    long m = hi - lo;
    runs_hdr h;
    memset(&h, 0, sizeof h);   /* the padding too: the bytes key checkpoints */
    h.M = *b->M;
    h.epsabs = b->o->epsabs;
    h.epsrel = b->o->epsrel;
    h.h0 = b->o->h0;
    h.tmax = b->o->tmax;
    h.contact_gap = b->o->contact_gap;
    h.r_far = b->o->r_far;
    h.max_steps = b->o->max_steps;
    h.locate = b->o->locate;
    h.n = m;
    if (b->o->early != NULL)
    {
        h.has_early = 1;
        h.early = *b->o->early;
    }
    if (strlen(b->o->stepper) >= sizeof h.stepper)
        return FOILX_EOPTION;
    strcpy(h.stepper, b->o->stepper);
    size_t n = sizeof h + 4 * (size_t) m * sizeof(double);
    unsigned char *buf = malloc(n);
    if (buf == NULL)
        return FOILX_ENOMEM;
    memcpy(buf, &h, sizeof h);
    memcpy(buf + sizeof h, b->s + 4 * lo, 4 * (size_t) m * sizeof(double));
    *payload = buf;
    *len = n;
    return FOILX_OK;
}

static int model_ok(const model_d_struct *M)
{
    const double v[8] = { M->a, M->q1, M->q2, M->R, M->rho, M->m, M->mu, M->c };
    for (int k = 0; k < 8; k++)
        if (!isfinite(v[k]))
            return 0;
    return M->a > 0 && M->R > 0 && M->mu > 0;
}

foilx_status foilx_runs_compute_packed(void **result, size_t *len, const void *payload, size_t plen)
{
    runs_hdr h;
    char msg[256];
    *result = NULL;
    *len = 0;
    if (payload == NULL || plen < sizeof h)
        return FOILX_EBADVALUE;
    memcpy(&h, payload, sizeof h);
    if (h.n < 0 || h.n > 100000000 || plen != sizeof h + 4 * (size_t) h.n * sizeof(double)
        || memchr(h.stepper, '\0', sizeof h.stepper) == NULL || !model_ok(&h.M))
        return FOILX_EBADVALUE;
    const dyn_method *meth = dyn_method_find(h.stepper);
    if (meth == NULL)
        return FOILX_EBADVALUE;
    dyn_opts_t o;
    dyn_opts_init(o);
    o->stepper = meth->name;
    o->epsabs = h.epsabs;
    o->epsrel = h.epsrel;
    o->h0 = h.h0;
    o->tmax = h.tmax;
    o->contact_gap = h.contact_gap;
    o->r_far = h.r_far;
    o->max_steps = (long) h.max_steps;
    o->locate = h.locate;
    o->early = h.has_early ? &h.early : NULL;
    if (!dyn_opts_validate(o, msg, sizeof msg))
        return FOILX_EBADVALUE;
    long n = (long) h.n;
    double *s = malloc((n > 0 ? 4 * n : 1) * sizeof(double));
    dyn_result_struct *res = calloc(n > 0 ? n : 1, sizeof *res);
    runs_rec *rec = calloc(n > 0 ? n : 1, sizeof *rec);
    foilx_status st = s == NULL || res == NULL || rec == NULL ? FOILX_ENOMEM : FOILX_OK;
    if (st == FOILX_OK)
    {
        memcpy(s, (const unsigned char *) payload + sizeof h, 4 * n * sizeof(double));
        for (long k = 0; k < 4 * n; k++)
            if (!isfinite(s[k]))
                st = FOILX_EBADVALUE;
        for (long k = 0; k < n && st == FOILX_OK; k++)
            if (!model_d_in_domain(&h.M, s[4 * k], s[4 * k + 1]))
                st = FOILX_EBADVALUE;
    }
    if (st == FOILX_OK && dyn_runs_local(NULL, res, &h.M, o, s, n) != 0)
        st = FOILX_ENOMEM;
    for (long k = 0; k < n && st == FOILX_OK; k++)
    {
        rec[k].outcome = res[k].outcome;
        rec[k].early = res[k].early;
        rec[k].nsteps = res[k].nsteps;
        rec[k].t = res[k].t;
        rec[k].t_contact = res[k].t_contact;
        rec[k].drift = res[k].drift;
        rec[k].H0 = res[k].H0;
        memcpy(rec[k].s, res[k].s, sizeof rec[k].s);
    }
    free(s);
    free(res);
    if (st != FOILX_OK)
    {
        free(rec);
        return st;
    }
    *result = rec;
    *len = n * sizeof *rec;
    return FOILX_OK;
}

foilx_status foilx_runs_batch_unpack(foilx_runs_batch *b, long lo, long hi, const void *result, size_t len)
{
    if (!slice_ok(b, lo, hi) || result == NULL)
        return FOILX_EOPTION;
    long m = hi - lo;
    if (len != (size_t) m * sizeof(runs_rec))
        return FOILX_EBADVALUE;
    for (long q = 0; q < m; q++)
    {
        runs_rec r;
        memcpy(&r, (const unsigned char *) result + q * sizeof r, sizeof r);
        if (r.outcome < 0 || r.outcome > DYN_FAILED)
            return FOILX_EBADVALUE;
    }
    for (long q = 0; q < m; q++)
    {
        runs_rec r;
        memcpy(&r, (const unsigned char *) result + q * sizeof r, sizeof r);
        dyn_result_struct *d = b->res + lo + q;
        memset(d, 0, sizeof *d);
        d->outcome = (dyn_outcome) r.outcome;
        d->early = r.early;
        d->nsteps = r.nsteps;
        d->t = r.t;
        d->t_contact = r.t_contact;
        d->drift = r.drift;
        d->H0 = r.H0;
        memcpy(d->s, r.s, sizeof d->s);
        if (!b->stored[lo + q])
        {
            b->stored[lo + q] = 1;
            b->nstored++;
        }
    }
    return api_hooks_progress(b->H, b->H->stage, b->nstored, b->n) ? FOILX_ECANCELED : FOILX_OK;
}
