#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "par_run.h"
#include "par_runs.h"

/* The payload: this header, then 4 n doubles. The same executable runs on
   every rank, so the structs travel as bytes. */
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

typedef struct
{
    par_runs_struct *P;
    const model_d_struct *M;
    const dyn_opts_struct *o;
    const double *s;
    dyn_result_struct *res;
    long n, chunk, done;
}
runs_job;

static int runs_payload(void *ctx, long k, void **buf, size_t *len)
{
    runs_job *J = ctx;
    long first = k * J->chunk, m = J->n - first < J->chunk ? J->n - first : J->chunk;
    runs_hdr h;
    memset(&h, 0, sizeof h);
    h.M = *J->M;
    h.epsabs = J->o->epsabs;
    h.epsrel = J->o->epsrel;
    h.h0 = J->o->h0;
    h.tmax = J->o->tmax;
    h.contact_gap = J->o->contact_gap;
    h.r_far = J->o->r_far;
    h.max_steps = J->o->max_steps;
    h.locate = J->o->locate;
    h.n = m;
    if (J->o->early != NULL)
    {
        h.has_early = 1;
        h.early = *J->o->early;
    }
    if (strlen(J->o->stepper) >= sizeof h.stepper)
        return -1;
    strcpy(h.stepper, J->o->stepper);
    unsigned char *b = malloc(sizeof h + 4 * m * sizeof(double));
    if (b == NULL)
        return -1;
    memcpy(b, &h, sizeof h);
    memcpy(b + sizeof h, J->s + 4 * first, 4 * m * sizeof(double));
    *buf = b;
    *len = sizeof h + 4 * m * sizeof(double);
    return 0;
}

static int runs_compute(void *ctx, const void *in, size_t inlen, void **out, size_t *outlen)
{
    (void) ctx;
    runs_hdr h;
    if (inlen < sizeof h)
        return -1;
    memcpy(&h, in, sizeof h);
    if (h.n < 0 || inlen != sizeof h + 4 * (size_t) h.n * sizeof(double)
        || memchr(h.stepper, '\0', sizeof h.stepper) == NULL)
        return -1;
    const dyn_method *meth = dyn_method_find(h.stepper);
    if (meth == NULL)
        return -1;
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
    long n = (long) h.n;
    double *s = malloc((n > 0 ? 4 * n : 1) * sizeof(double));
    dyn_result_struct *res = calloc(n > 0 ? n : 1, sizeof *res);
    runs_rec *rec = calloc(n > 0 ? n : 1, sizeof *rec);
    int st = s == NULL || res == NULL || rec == NULL ? -1 : 0;
    if (st == 0)
    {
        memcpy(s, (const unsigned char *) in + sizeof h, 4 * n * sizeof(double));
        st = dyn_runs_local(NULL, res, &h.M, o, s, n);
    }
    for (long k = 0; k < n && st == 0; k++)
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
    if (st != 0)
    {
        free(rec);
        return -1;
    }
    *out = rec;
    *outlen = n * sizeof *rec;
    return 0;
}

static int runs_store(void *ctx, long k, const void *buf, size_t len, int remote, char *msg, size_t mlen)
{
    runs_job *J = ctx;
    (void) remote;
    long first = k * J->chunk, m = J->n - first < J->chunk ? J->n - first : J->chunk;
    if (len != m * sizeof(runs_rec))
    {
        snprintf(msg, mlen, "a chunk of runs came back with the wrong size");
        return -1;
    }
    for (long q = 0; q < m; q++)
    {
        runs_rec r;
        memcpy(&r, (const unsigned char *) buf + q * sizeof r, sizeof r);
        dyn_result_struct *d = J->res + first + q;
        memset(d, 0, sizeof *d);
        d->outcome = (dyn_outcome) r.outcome;
        d->early = r.early;
        d->nsteps = r.nsteps;
        d->t = r.t;
        d->t_contact = r.t_contact;
        d->drift = r.drift;
        d->H0 = r.H0;
        memcpy(d->s, r.s, sizeof d->s);
    }
    J->done += m;
    if (J->P != NULL && J->P->progress != NULL)
        J->P->progress(J->P->progress_data, J->P->stage ? J->P->stage : "runs", J->done, J->n);
    return 0;
}

int par_runs(void *data, dyn_result_struct *res, const model_d_struct *M, const dyn_opts_struct *o,
             const double *s, long n)
{
    par_runs_struct *P = data;
    if (n <= 0)
        return 0;
    long chunk = P != NULL && P->chunk > 0 ? P->chunk : 0;
    if (chunk == 0)
    {
        /* About 16 chunks per rank, 1 to 32 runs each: small enough to
           balance runs of very different cost, large enough that a chunk's
           two messages stay negligible. */
        chunk = (n + 16L * par_size() - 1) / (16L * par_size());
        chunk = chunk < 1 ? 1 : chunk > 32 ? 32 : chunk;
    }
    runs_job J = { P, M, o, s, res, n, chunk, 0 };
    par_job job = { runs_payload, runs_compute, runs_store, &J };
    char msg[256];
    return par_map((n + chunk - 1) / chunk, &job, msg, sizeof msg);
}

int par_runs_serve(void)
{
    return par_serve(runs_compute, NULL);
}
