/* The hooks of the public basins, scattering and certified basins
   (foilx_dynamics.h): a runs hook that cuts every batch into random index
   slices (fixed seeds), packs them, computes them in random order (some in a
   second thread) and stores them back gives the grid of the runs done by
   the library itself, bit for bit; results kept from a cancelled run
   (a checkpoint keyed by the payload bytes) and reused give it too; the
   progress callback sees non-decreasing counts ending at the total, and a
   nonzero return cancels with FOILX_ECANCELED and an empty result; refused
   inputs come back with their status and a message. */
#include <math.h>
#include <pthread.h>
#include <string.h>
#include <foilx/foilx.h>
#include "harness.h"

static unsigned long long rng = 0x9e3779b97f4a7c15ULL;
static unsigned long rnd(unsigned long n)
{
    rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
    return (unsigned long) (rng >> 33) % n;
}

/* ---- a checkpoint: payload bytes -> result bytes ---- */
typedef struct { void *in; size_t inlen; void *out; size_t outlen; } entry;
typedef struct { entry e[4096]; int n; } table;

static const entry *table_find(const table *T, const void *in, size_t inlen)
{
    for (int k = 0; k < T->n; k++)
        if (T->e[k].inlen == inlen && !memcmp(T->e[k].in, in, inlen))
            return T->e + k;
    return NULL;
}

static void table_clear(table *T)
{
    for (int k = 0; k < T->n; k++)
    {
        free(T->e[k].in);
        free(T->e[k].out);
    }
    T->n = 0;
}

/* ---- the runs hook under test ---- */
typedef struct
{
    int mode;          /* 0: random slices; 1: slices of `fixed` runs */
    long fixed;
    int thread;        /* compute every other slice in a second thread */
    long cancel_after; /* return nonzero after this many slices stored (-1: never) */
    table *record;     /* store (payload, result) here (may be NULL) */
    const table *reuse;/* take results from here when the payload is there */
    long slices, reused, batches, bad;
}
hook;

typedef struct { const void *in; size_t inlen; void *out; size_t outlen; foilx_status st; } job;

static void *job_run(void *arg)
{
    job *J = arg;
    J->st = foilx_runs_compute_packed(&J->out, &J->outlen, J->in, J->inlen);
    return NULL;
}

static int runs_hook(void *arg, foilx_runs_batch *b)
{
    hook *H = arg;
    long n = foilx_runs_batch_size(b), ns = 0;
    long *cut = malloc((n + 1) * sizeof(long)), *order = malloc(n * sizeof(long));
    H->batches++;
    if (strncmp(foilx_runs_batch_stage(b), "basins, stride ", 15) && strcmp(foilx_runs_batch_stage(b), "scatter"))
        H->bad++;
    /* the slices [cut[k], cut[k+1]) */
    cut[ns++] = 0;
    while (cut[ns - 1] < n)
    {
        long len = H->mode == 1 ? H->fixed : 1 + (long) rnd(rnd(2) ? 3 : (unsigned long) n);
        cut[ns] = cut[ns - 1] + len > n ? n : cut[ns - 1] + len;
        ns++;
    }
    ns--;
    for (long k = 0; k < ns; k++)
        order[k] = k;
    for (long k = ns - 1; k > 0; k--)
    {
        long j = (long) rnd((unsigned long) k + 1), t = order[k];
        order[k] = order[j];
        order[j] = t;
    }
    int st = 0;
    for (long q = 0; q < ns && st == 0; q++)
    {
        long lo = cut[order[q]], hi = cut[order[q] + 1];
        void *in;
        size_t inlen;
        if (foilx_runs_batch_pack(&in, &inlen, b, lo, hi) != FOILX_OK)
        {
            H->bad++;
            st = -1;
            break;
        }
        const entry *e = H->reuse != NULL ? table_find(H->reuse, in, inlen) : NULL;
        job J = { in, inlen, NULL, 0, FOILX_OK };
        if (e != NULL)
        {
            J.out = malloc(e->outlen);
            memcpy(J.out, e->out, e->outlen);
            J.outlen = e->outlen;
            H->reused++;
        }
        else if (H->thread && (q & 1))
        {
            pthread_t t;
            pthread_create(&t, NULL, job_run, &J);
            pthread_join(t, NULL);
        }
        else
            job_run(&J);
        if (J.st != FOILX_OK)
        {
            H->bad++;
            st = -1;
        }
        else
        {
            foilx_status u = foilx_runs_batch_unpack(b, lo, hi, J.out, J.outlen);
            if (u != FOILX_OK)
                st = -1;
            H->slices++;
            if (H->record != NULL && H->record->n < 4096)
            {
                entry *r = H->record->e + H->record->n++;
                r->in = in;
                r->inlen = inlen;
                r->out = J.out;
                r->outlen = J.outlen;
                in = J.out = NULL;
            }
            if (H->cancel_after >= 0 && H->slices >= H->cancel_after)
                st = 1;
        }
        free(in);
        free(J.out);
    }
    free(cut);
    free(order);
    return st;
}

/* stores the first half of each batch only, and says done */
static int lazy_hook(void *arg, foilx_runs_batch *b)
{
    (void) arg;
    long n = foilx_runs_batch_size(b), h = n / 2 > 0 ? n / 2 : 1;
    void *in, *out, *junk = (void *) 1;
    size_t inlen, outlen, junklen;
    if (foilx_runs_batch_pack(&in, &inlen, b, 0, h) != FOILX_OK)
        return -1;
    int st = foilx_runs_compute_packed(&out, &outlen, in, inlen) == FOILX_OK ? 0 : -1;
    if (st == 0)
    {
        /* refused slices and lengths first */
        if (foilx_runs_batch_unpack(b, 0, h + 1 <= n ? h + 1 : h, out, outlen) != (h + 1 <= n ? FOILX_EBADVALUE : FOILX_OK)
            || foilx_runs_batch_unpack(b, -1, h, out, outlen) != FOILX_EOPTION
            || foilx_runs_batch_unpack(b, h, h, out, outlen) != FOILX_EOPTION
            || foilx_runs_batch_pack(&junk, &junklen, b, 0, n + 1) != FOILX_EOPTION || junk != NULL)
            st = -1;
        else
            st = foilx_runs_batch_unpack(b, 0, h, out, outlen) == FOILX_OK ? 0 : -1;
    }
    free(in);
    free(out);
    return st;
}

/* ---- progress ---- */
typedef struct { char stage[64]; long last, total, calls, stages, bad, cancel_at; } prog;

static int progress(void *arg, const char *stage, long done, long total)
{
    prog *P = arg;
    P->calls++;
    if (strcmp(stage, P->stage) != 0)
    {
        if (P->stages > 0 && P->last != P->total)
            P->bad++;   /* the previous stage did not end at its total */
        snprintf(P->stage, sizeof P->stage, "%s", stage);
        P->stages++;
        P->last = -1;
    }
    if (done < P->last || done > total || total <= 0 || (P->last >= 0 && total != P->total))
        P->bad++;
    P->last = done;
    P->total = total;
    return P->cancel_at >= 0 && P->calls >= P->cancel_at;
}

static void prog_init(prog *P, long cancel_at)
{
    memset(P, 0, sizeof *P);
    P->cancel_at = cancel_at;
}

static int same_basins(const foilx_basins_t A, const foilx_basins_t B)
{
    long N = (long) A->nx * A->ny;
    if (A->nx != B->nx || A->ny != B->ny || A->label == NULL || B->label == NULL)
        return 0;
    return !memcmp(A->label, B->label, N) && !memcmp(A->time, B->time, N * sizeof(float))
        && !memcmp(A->how, B->how, N) && !memcmp(A->count, B->count, sizeof A->count) && A->ntraj == B->ntraj
        && A->nsteps == B->nsteps && A->nearly == B->nearly && A->max_drift == B->max_drift
        && A->early_E_max == B->early_E_max && A->early_ok[0] == B->early_ok[0] && A->early_w[1] == B->early_w[1];
}

static int same_d(const double *a, const double *b, long n)
{
    for (long k = 0; k < n; k++)
        if (!(a[k] == b[k] || (isnan(a[k]) && isnan(b[k]))))
            return 0;
    return 1;
}

static int same_scatter(const foilx_scatter_t A, const foilx_scatter_t B)
{
    long n = A->n;
    return A->n == B->n && B->b0 != NULL && same_d(A->b0, B->b0, n) && same_d(A->theta, B->theta, n)
        && same_d(A->b1, B->b1, n) && same_d(A->t, B->t, n) && same_d(A->drift, B->drift, n)
        && !memcmp(A->outcome, B->outcome, n) && A->nsteps == B->nsteps && A->nearly == B->nearly
        && A->max_drift == B->max_drift;
}

static int empty_basins(const foilx_basins_t B)
{
    return B->label == NULL && B->time == NULL && B->how == NULL && B->count[0] == 0 && B->ntraj == 0;
}

int main(void)
{
    foilx_params *p = foilx_params_new();
    char msg[300];
    foilx_status st;
    table T;
    T.n = 0;
    foilx_params_set_si(p, "a", 3, 2);

    /* ---- basins: Fig. 6 kind (escapes, falls, three refinement levels) ---- */
    foilx_basins_opts_t bo;
    foilx_basins_opts_init(bo);
    TEST_CHECK(bo->progress == NULL && bo->runs == NULL, "hooks off by default");
    bo->nx = 36; bo->ny = 28; bo->stride = 4;
    bo->xlo = -6; bo->xhi = 6; bo->ylo = -6; bo->yhi = 6;
    bo->start = FOILX_START_AIMED; bo->V = 1.5;
    foilx_basins_t R, B;
    foilx_basins_init(R);
    foilx_basins_init(B);
    st = foilx_basins_compute(R, p, NULL, bo, msg, sizeof msg);
    TEST_CHECK(st == FOILX_OK && R->ntraj > 100 && R->count[FOILX_OUTCOME_ESCAPES] > 0
               && R->count[FOILX_OUTCOME_FALLS_LEFT] > 0, "reference: %d %s, %ld runs", (int) st, msg, R->ntraj);

    /* any slicing, order and thread gives the same grid */
    for (int trial = 0; trial < 4; trial++)
    {
        hook H = { trial == 3, 1, trial == 1, -1, NULL, NULL, 0, 0, 0, 0 };
        if (trial == 2)
            H.record = &T;
        prog P;
        prog_init(&P, -1);
        bo->runs = runs_hook;
        bo->runs_arg = &H;
        bo->progress = trial == 0 ? NULL : progress;
        bo->progress_arg = &P;
        st = foilx_basins_compute(B, p, NULL, bo, msg, sizeof msg);
        TEST_CHECK(st == FOILX_OK, "sliced %d: %d %s", trial, (int) st, msg);
        TEST_CHECK(same_basins(R, B), "sliced run %d differs from the library's own (%ld slices)", trial, H.slices);
        TEST_CHECK(H.bad == 0 && H.batches >= 2 && H.slices > H.batches, "trial %d: %ld bad, %ld batches, %ld slices",
                   trial, H.bad, H.batches, H.slices);
        if (trial > 0)
            TEST_CHECK(P.bad == 0 && P.stages == H.batches && P.last == P.total, "trial %d progress: %ld bad, %ld stages",
                       trial, P.bad, P.stages);
    }
    /* a run cancelled by the hook after 5 slices: nothing claimed; its 5
       stored slices (a checkpoint keyed by the payload) reused by a run
       slicing the same way, which gives the whole grid */
    {
        table K;
        K.n = 0;
        unsigned long long seed = rng;
        hook H = { 0, 0, 0, 5, &K, NULL, 0, 0, 0, 0 };
        bo->runs_arg = &H;
        bo->progress = NULL;
        st = foilx_basins_compute(B, p, NULL, bo, msg, sizeof msg);
        TEST_CHECK(st == FOILX_ECANCELED && empty_basins(B) && strstr(msg, "cancel") != NULL,
                   "cancelled by the hook: %d %s", (int) st, msg);
        TEST_CHECK(K.n == 5, "5 slices kept, %d", K.n);
        rng = seed;
        hook H2 = { 0, 0, 0, -1, NULL, &K, 0, 0, 0, 0 };
        bo->runs_arg = &H2;
        st = foilx_basins_compute(B, p, NULL, bo, msg, sizeof msg);
        TEST_CHECK(st == FOILX_OK && same_basins(R, B) && H2.reused == 5 && H2.slices > 5,
                   "resumed after the cancel: %d %s, %ld of %ld slices reused", (int) st, msg, H2.reused, H2.slices);
        table_clear(&K);
    }
    /* the hook's slices, fixed at 1 run, all reused from a recorded slicing of
       1-run slices: nothing integrated, the same grid */
    {
        table K;
        K.n = 0;
        hook H = { 1, 1, 0, -1, &K, NULL, 0, 0, 0, 0 };
        bo->runs_arg = &H;
        bo->nx = 12; bo->ny = 10;
        foilx_basins_t R2;
        foilx_basins_init(R2);
        bo->runs = NULL;
        st = foilx_basins_compute(R2, p, NULL, bo, msg, sizeof msg);
        bo->runs = runs_hook;
        TEST_CHECK(st == FOILX_OK && foilx_basins_compute(B, p, NULL, bo, msg, sizeof msg) == FOILX_OK
                   && same_basins(R2, B), "1-run slices");
        hook H2 = { 1, 1, 0, -1, NULL, &K, 0, 0, 0, 0 };
        bo->runs_arg = &H2;
        st = foilx_basins_compute(B, p, NULL, bo, msg, sizeof msg);
        TEST_CHECK(st == FOILX_OK && same_basins(R2, B) && H2.reused == H2.slices && H2.slices == R2->ntraj,
                   "all reused: %ld of %ld, %ld runs", H2.reused, H2.slices, R2->ntraj);
        foilx_basins_clear(R2);
        table_clear(&K);
        bo->nx = 36; bo->ny = 28;
    }
    /* progress without the hook: counts non-decreasing, each stage ending at
       its total; cancelling at the 2nd call gives FOILX_ECANCELED and nothing */
    {
        prog P;
        prog_init(&P, -1);
        bo->runs = NULL;
        bo->progress = progress;
        bo->progress_arg = &P;
        st = foilx_basins_compute(B, p, NULL, bo, msg, sizeof msg);
        TEST_CHECK(st == FOILX_OK && same_basins(R, B), "with progress: %d", (int) st);
        TEST_CHECK(P.bad == 0 && P.stages == 3 && P.last == P.total && !strcmp(P.stage, "basins, stride 1"),
                   "progress: %ld bad, %ld stages, last %s %ld/%ld", P.bad, P.stages, P.stage, P.last, P.total);
        for (int where = 0; where < 2; where++)
        {
            hook H = { 0, 0, 0, -1, NULL, NULL, 0, 0, 0, 0 };
            prog_init(&P, 2);
            bo->runs = where ? runs_hook : NULL;
            bo->runs_arg = &H;
            st = foilx_basins_compute(B, p, NULL, bo, msg, sizeof msg);
            TEST_CHECK(st == FOILX_ECANCELED && empty_basins(B) && P.calls == 2,
                       "progress cancel (%s): %d, %ld calls", where ? "hook" : "here", (int) st, P.calls);
        }
        bo->progress = NULL;
        bo->runs = NULL;
    }
    /* a hook that stores half a batch and says done: refused, nothing claimed */
    bo->runs = lazy_hook;
    st = foilx_basins_compute(B, p, NULL, bo, msg, sizeof msg);
    TEST_CHECK(st == FOILX_EBADVALUE && empty_basins(B) && strstr(msg, "every run"), "lazy hook: %d %s", (int) st, msg);
    bo->runs = NULL;

    /* ---- refused inputs ---- */
    {
        foilx_basins_opts_t b2;
        foilx_basins_opts_init(b2);
        TEST_CHECK(foilx_basins_compute(B, NULL, NULL, b2, msg, sizeof msg) == FOILX_EBADVALUE && msg[0] != '\0',
                   "NULL params: %s", msg);
        b2->nx = 0;
        TEST_CHECK(foilx_basins_opts_verify(msg, sizeof msg, b2) == FOILX_EOPTION && strstr(msg, "0 x 200"), "%s", msg);
        b2->nx = 100000; b2->ny = 2000;
        TEST_CHECK(foilx_basins_compute(B, p, NULL, b2, msg, sizeof msg) == FOILX_ELIMIT && empty_basins(B)
                   && strstr(msg, "10^8"), "too large: %s", msg);
        foilx_basins_opts_init(b2);
        b2->ylo = NAN;
        TEST_CHECK(foilx_basins_compute(B, p, NULL, b2, msg, sizeof msg) == FOILX_EOPTION && strstr(msg, "nan"), "NaN: %s", msg);
        foilx_basins_opts_init(b2);
        b2->start = FOILX_START_AIMED;
        b2->V = NAN;
        TEST_CHECK(foilx_basins_opts_verify(msg, sizeof msg, b2) == FOILX_EOPTION && strstr(msg, "V"), "V NaN: %s", msg);
        b2->V = 1;
        b2->stride = 3;
        TEST_CHECK(foilx_basins_opts_verify(msg, sizeof msg, b2) == FOILX_EOPTION && strstr(msg, "stride 3"), "%s", msg);
        b2->stride = 8;
        TEST_CHECK(foilx_basins_opts_verify(msg, sizeof msg, b2) == FOILX_OK && msg[0] == '\0', "valid: %s", msg);
    }

    /* ---- the payload functions refuse what is not theirs ---- */
    {
        void *out = (void *) 1;
        size_t len = 7;
        unsigned char junk[64];
        memset(junk, 0xff, sizeof junk);
        TEST_CHECK(foilx_runs_compute_packed(&out, &len, NULL, 0) == FOILX_EBADVALUE && out == NULL && len == 0, "NULL");
        TEST_CHECK(foilx_runs_compute_packed(&out, &len, junk, sizeof junk) == FOILX_EBADVALUE, "short junk");
        TEST_CHECK(T.n > 0, "recorded payloads");
        if (T.n > 0)
        {
            entry *e = T.e;
            unsigned char *bad = malloc(e->inlen + 8);
            memcpy(bad, e->in, e->inlen);
            TEST_CHECK(foilx_runs_compute_packed(&out, &len, bad, e->inlen - 1) == FOILX_EBADVALUE, "cut payload");
            TEST_CHECK(foilx_runs_compute_packed(&out, &len, bad, e->inlen + 8) == FOILX_EBADVALUE, "long payload");
            /* a NaN initial state */
            double nan = NAN;
            memcpy(bad + e->inlen - sizeof(double), &nan, sizeof nan);
            TEST_CHECK(foilx_runs_compute_packed(&out, &len, bad, e->inlen) == FOILX_EBADVALUE, "NaN state");
            /* recomputed: the same bytes as recorded */
            st = foilx_runs_compute_packed(&out, &len, e->in, e->inlen);
            TEST_CHECK(st == FOILX_OK && len == e->outlen && !memcmp(out, e->out, len), "recomputed payload");
            free(out);
            free(bad);
        }
    }
    table_clear(&T);

    /* ---- scattering ---- */
    {
        foilx_scatter_opts_t so;
        foilx_scatter_opts_init(so);
        so->n = 150;
        so->E = 1;
        foilx_dyn_opts_t o;
        foilx_dyn_opts_init(o);
        o->r_far = 300;
        foilx_scatter_t SR, S;
        foilx_scatter_init(SR);
        foilx_scatter_init(S);
        st = foilx_scatter_compute(SR, p, o, so, msg, sizeof msg);
        TEST_CHECK(st == FOILX_OK, "scatter reference: %d %s", (int) st, msg);
        long nf = foilx_scatter_fall_ranges(NULL, 0, SR), falls = 0;
        for (long k = 0; k < SR->n; k++)
            falls += SR->outcome[k] <= FOILX_OUTCOME_FALLS_RIGHT;
        TEST_CHECK(nf >= 1 && falls > 0 && falls < SR->n, "%ld fall ranges, %ld falls", nf, falls);
        for (int trial = 0; trial < 3; trial++)
        {
            hook H = { trial == 2, 7, trial == 1, -1, NULL, NULL, 0, 0, 0, 0 };
            prog P;
            prog_init(&P, -1);
            so->runs = runs_hook;
            so->runs_arg = &H;
            so->progress = progress;
            so->progress_arg = &P;
            st = foilx_scatter_compute(S, p, o, so, msg, sizeof msg);
            TEST_CHECK(st == FOILX_OK && same_scatter(SR, S) && H.batches == 1 && P.bad == 0 && P.last == 150,
                       "scatter sliced %d: %d %s, %ld batches, progress %ld bad", trial, (int) st, msg, H.batches, P.bad);
        }
        prog P;
        prog_init(&P, 1);
        so->runs = NULL;
        so->progress_arg = &P;
        so->n = 2000;   /* progress called every 256 runs */
        st = foilx_scatter_compute(S, p, o, so, msg, sizeof msg);
        TEST_CHECK(st == FOILX_ECANCELED && S->b0 == NULL && S->n == 0, "scatter cancelled: %d", (int) st);
        so->progress = NULL;
        so->n = 0;
        TEST_CHECK(foilx_scatter_opts_verify(msg, sizeof msg, so) == FOILX_EOPTION && strstr(msg, "n = 0"), "%s", msg);
        so->n = 200000000;
        TEST_CHECK(foilx_scatter_compute(S, p, o, so, msg, sizeof msg) == FOILX_ELIMIT, "n too large: %s", msg);
        so->n = 10;
        so->E = NAN;
        TEST_CHECK(foilx_scatter_opts_verify(msg, sizeof msg, so) == FOILX_EOPTION, "E NaN: %s", msg);
        double s4[4] = { 9, 9, 9, 9 };
        TEST_CHECK(foilx_scatter_start(s4, p, 1, 0, -30) == FOILX_OK && s4[0] == 0 && s4[1] == -30 && s4[2] == 0
                   && fabs(foilx_hamiltonian_d(p, s4) - 1) < 1e-12, "start: H = %g", foilx_hamiltonian_d(p, s4));
        TEST_CHECK(foilx_scatter_start(s4, p, 1, 1.5, 0) == FOILX_EDOMAIN && s4[0] == 0, "start in a disc");
        TEST_CHECK(foilx_scatter_start(s4, p, -1, 0, -30) == FOILX_EDOMAIN, "E below U");
        TEST_CHECK(foilx_scatter_start(s4, NULL, 1, 0, -30) == FOILX_EDOMAIN, "NULL params");
        foilx_scatter_clear(SR);
        foilx_scatter_clear(S);
    }

    /* ---- certified basins: a small grid, the floating-point grid as hint ---- */
    {
        foilx_basins_opts_t cb;
        foilx_basins_opts_init(cb);
        cb->nx = 8; cb->ny = 6;
        foilx_basins_cert_opts_t co;
        foilx_basins_cert_opts_init(co);
        TEST_CHECK(co->passes == 2 && co->method == FOILX_VALID_DIRECT && co->tmax == 200, "cert defaults");
        const char *m1 = NULL, *m2 = NULL;
        long p1 = 0, o1 = 0, p2 = 0;
        TEST_CHECK(foilx_basins_cert_pass(&m1, &p1, &o1, co, 1) == FOILX_OK && !strcmp(m1, "direct")
                   && foilx_basins_cert_pass(&m2, &p2, NULL, co, 2) == FOILX_OK && !strcmp(m2, "lohner")
                   && foilx_basins_cert_pass(NULL, NULL, NULL, co, 3) == FOILX_EOPTION, "passes");
        foilx_basins_t H;
        foilx_basins_init(H);
        foilx_params *q = foilx_params_new();   /* (2.1) */
        cb->stride = 1;
        TEST_CHECK(foilx_basins_compute(H, q, NULL, cb, msg, sizeof msg) == FOILX_OK, "hint: %s", msg);
        foilx_basins_cert_t C;
        foilx_basins_cert_init(C);
        prog P;
        prog_init(&P, -1);
        co->progress = progress;
        co->progress_arg = &P;
        st = foilx_basins_certify(C, q, cb, co, H->label, msg, sizeof msg);
        TEST_CHECK((st == FOILX_OK) == (C->ncert == C->ndomain) && (st == FOILX_OK || st == FOILX_UNDECIDED),
                   "certify: %d %s", (int) st, msg);
        TEST_CHECK(C->nx == 8 && C->ndomain + C->count[FOILX_OUTCOME_FORBIDDEN] == 48 && C->ncert > 40
                   && C->hint_disagree == 0 && C->hint_agree == C->ncert && P.bad == 0 && P.stages >= 1,
                   "certify: %ld of %ld, disagree %ld, progress bad %ld", C->ncert, C->ndomain, C->hint_disagree, P.bad);
        /* the certified labels are the floating-point outcomes of the centres */
        for (int j = 0; j < 6; j++)
            for (int i = 0; i < 8; i++)
            {
                long k = (long) j * 8 + i;
                if (C->label[k] <= FOILX_OUTCOME_ESCAPES)
                    TEST_CHECK(C->label[k] == H->label[k] && C->t_lo[k] <= C->t_hi[k] && C->reason[k] == NULL,
                               "pixel (%d, %d): certified %d, floating point %d", i, j, C->label[k], H->label[k]);
                else if (C->label[k] != FOILX_OUTCOME_FORBIDDEN)
                    TEST_CHECK(C->reason[k] != NULL, "undecided pixel (%d, %d) without a reason", i, j);
            }
        prog_init(&P, 1);
        st = foilx_basins_certify(C, q, cb, co, NULL, msg, sizeof msg);
        TEST_CHECK(st == FOILX_ECANCELED && C->label == NULL && C->ncert == 0, "certify cancelled: %d", (int) st);
        co->progress = NULL;
        cb->nx = 1000; cb->ny = 1000;
        TEST_CHECK(foilx_basins_certify(C, q, cb, co, NULL, msg, sizeof msg) == FOILX_ELIMIT && strstr(msg, "400000"),
                   "certify too large: %s", msg);
        cb->nx = 4; cb->ny = 4;
        co->passes = 5;
        TEST_CHECK(foilx_basins_certify(C, q, cb, co, NULL, msg, sizeof msg) == FOILX_EOPTION && strstr(msg, "passes"),
                   "passes 5: %s", msg);
        co->passes = 1;
        co->tmax = NAN;
        TEST_CHECK(foilx_basins_certify(C, q, cb, co, NULL, msg, sizeof msg) == FOILX_EOPTION, "tmax NaN: %s", msg);
        co->tmax = 10;
        co->method = (foilx_valid_method) 7;
        TEST_CHECK(foilx_basins_certify(C, q, cb, co, NULL, msg, sizeof msg) == FOILX_EOPTION, "method 7: %s", msg);
        TEST_CHECK(foilx_basins_certify(C, NULL, cb, NULL, NULL, msg, sizeof msg) == FOILX_EBADVALUE, "NULL params");
        foilx_basins_cert_clear(C);
        foilx_basins_clear(H);
        foilx_params_free(q);
    }
    TEST_CHECK(!strcmp(foilx_strerror(FOILX_ECANCELED), "cancelled by the caller"), "strerror");

    foilx_basins_clear(R);
    foilx_basins_clear(B);
    foilx_params_free(p);
    return foilx_test_finish("t_api_basins");
}
