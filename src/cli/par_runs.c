#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <foilx/foilx.h>
#include "par_run.h"
#include "par_runs.h"

/* A batch cut into chunks of `chunk` runs: item k of the queue is chunk
   todo[k]; the payload and result bytes are the library's
   (foilx_runs_batch_pack, foilx_runs_compute_packed). */
typedef struct
{
    par_runs_struct *P;
    foilx_runs_batch *b;
    long n, chunk;
    long *todo;
}
runs_job;

/* ---- checkpoint ---- */

#define RUNS_MAGIC "FOILX-RUNS-CHECKPOINT 1"

struct par_runs_entry
{
    uint64_t h[2];
    size_t len;
    unsigned char *res;
};

static uint64_t mix64(uint64_t x)
{
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

/* Two 64-bit lanes over the bytes (and the length), differently seeded. */
static void hash128(uint64_t *h, const unsigned char *b, size_t n)
{
    uint64_t a = 0x6a09e667f3bcc908ULL ^ n, c = 0xbb67ae8584caa73bULL ^ (n * 0x9e3779b97f4a7c15ULL);
    for (size_t k = 0; k < n; k += 8)
    {
        uint64_t w = 0;
        memcpy(&w, b + k, n - k < 8 ? n - k : 8);
        a = mix64(a ^ w);
        c = mix64(c + (w ^ 0x3c6ef372fe94f82bULL)) * 0xff51afd7ed558ccdULL;
    }
    h[0] = mix64(a ^ (c >> 7));
    h[1] = mix64(c ^ a * 0xc4ceb9fe1a85ec53ULL);
}

static struct par_runs_entry *table_find(const par_runs_struct *P, const uint64_t *h)
{
    if (P->tsize == 0)
        return NULL;
    for (long i = (long) (h[0] % (uint64_t) P->tsize);; i = (i + 1) % P->tsize)
    {
        struct par_runs_entry *e = P->table + i;
        if (e->res == NULL)
            return NULL;
        if (e->h[0] == h[0] && e->h[1] == h[1])
            return e;
    }
}

static int table_add(par_runs_struct *P, const uint64_t *h, const void *res, size_t len)
{
    if (table_find(P, h) != NULL)
        return 0;
    if (2 * (P->tcount + 1) > P->tsize)
    {
        long ns = P->tsize ? 2 * P->tsize : 1024;
        struct par_runs_entry *nt = calloc(ns, sizeof *nt), *old = P->table;
        if (nt == NULL)
            return -1;
        long os = P->tsize;
        P->table = nt;
        P->tsize = ns;
        for (long i = 0; i < os; i++)
            if (old[i].res != NULL)
            {
                long j = (long) (old[i].h[0] % (uint64_t) ns);
                while (nt[j].res != NULL)
                    j = (j + 1) % ns;
                nt[j] = old[i];
            }
        free(old);
    }
    unsigned char *copy = malloc(len > 0 ? len : 1);
    if (copy == NULL)
        return -1;
    memcpy(copy, res, len);
    long j = (long) (h[0] % (uint64_t) P->tsize);
    while (P->table[j].res != NULL)
        j = (j + 1) % P->tsize;
    P->table[j].h[0] = h[0];
    P->table[j].h[1] = h[1];
    P->table[j].len = len;
    P->table[j].res = copy;
    P->tcount++;
    return 0;
}

void par_runs_init(par_runs_struct *P)
{
    memset(P, 0, sizeof *P);
}

void par_runs_clear(par_runs_struct *P)
{
    for (long i = 0; i < P->tsize; i++)
        free(P->table[i].res);
    free(P->table);
    if (P->ck != NULL)
        fclose(P->ck);
    memset(P, 0, sizeof *P);
}

static int hexval(int ch)
{
    return ch >= '0' && ch <= '9' ? ch - '0' : ch >= 'a' && ch <= 'f' ? ch - 'a' + 10 : -1;
}

/* "c H0 H1 LEN HEX end\n": 1 and the entry added, or 0 (malformed). */
static int line_parse(par_runs_struct *P, const char *line, size_t n)
{
    unsigned long long h0, h1;
    long len;
    int off = 0;
    if (n < 8 || line[n - 1] != '\n' || sscanf(line, "c %16llx %16llx %ld %n", &h0, &h1, &len, &off) != 3
        || off <= 0 || len < 0 || (size_t) off + 2 * (size_t) len + 5 != n || strncmp(line + n - 4, "end\n", 4)
        || line[off + 2 * len] != ' ')
        return 0;
    unsigned char *b = malloc(len > 0 ? len : 1);
    if (b == NULL)
        return 0;
    for (long k = 0; k < len; k++)
    {
        int hi = hexval(line[off + 2 * k]), lo = hexval(line[off + 2 * k + 1]);
        if (hi < 0 || lo < 0)
        {
            free(b);
            return 0;
        }
        b[k] = (unsigned char) (hi * 16 + lo);
    }
    uint64_t h[2] = { h0, h1 };
    int ok = table_add(P, h, b, len) == 0;
    free(b);
    return ok;
}

int par_runs_resume(par_runs_struct *P, const char *path, char *msg, size_t len)
{
    FILE *fp = fopen(path, "rb");
    if (fp == NULL && errno != ENOENT)
    {
        snprintf(msg, len, "--resume %s: cannot be read", path);
        return 0;
    }
    long good = 0;
    if (fp != NULL)
    {
        char *line = NULL;
        size_t cap = 0;
        ssize_t n = getline(&line, &cap, fp);
        if (n != (ssize_t) strlen(RUNS_MAGIC "\n") || strcmp(line, RUNS_MAGIC "\n"))
        {
            free(line);
            fclose(fp);
            snprintf(msg, len, "--resume %s: not a foilx checkpoint of trajectories", path);
            return 0;
        }
        good = ftell(fp);
        while ((n = getline(&line, &cap, fp)) > 0 && line_parse(P, line, (size_t) n))
            good = ftell(fp);
        free(line);
        fclose(fp);
        /* Drop a partial last line of a killed run before appending. */
        if (truncate(path, good) != 0 || (P->ck = fopen(path, "ab")) == NULL)
        {
            snprintf(msg, len, "--resume %s: the checkpoint cannot be written", path);
            return 0;
        }
        return 1;
    }
    if ((P->ck = fopen(path, "wb")) == NULL || fputs(RUNS_MAGIC "\n", P->ck) < 0 || fflush(P->ck) != 0)
    {
        snprintf(msg, len, "--resume %s: the checkpoint cannot be written", path);
        return 0;
    }
    return 1;
}

void par_runs_report(FILE *fp, const par_runs_struct *P, const char *path)
{
    if (path != NULL)
        fprintf(fp, "checkpoint %s: %ld of %ld chunks of trajectories taken from it\n", path, P->chunks_known,
                P->chunks_total);
}

static int ck_append(par_runs_struct *P, const uint64_t *h, const unsigned char *res, size_t len)
{
    if (fprintf(P->ck, "c %016llx %016llx %zu ", (unsigned long long) h[0], (unsigned long long) h[1], len) < 0)
        return -1;
    for (size_t k = 0; k < len; k++)
        if (fprintf(P->ck, "%02x", res[k]) < 0)
            return -1;
    return fputs(" end\n", P->ck) < 0 || fflush(P->ck) != 0 ? -1 : 0;
}

static long chunk_len(const runs_job *J, long c)
{
    long first = c * J->chunk;
    return J->n - first < J->chunk ? J->n - first : J->chunk;
}

static int chunk_payload(runs_job *J, long c, void **buf, size_t *len)
{
    long first = c * J->chunk;
    return foilx_runs_batch_pack(buf, len, J->b, first, first + chunk_len(J, c)) == FOILX_OK ? 0 : -1;
}

static int runs_payload(void *ctx, long k, void **buf, size_t *len)
{
    runs_job *J = ctx;
    return chunk_payload(J, J->todo[k], buf, len);
}

static int runs_compute(void *ctx, const void *in, size_t inlen, void **out, size_t *outlen)
{
    (void) ctx;
    return foilx_runs_compute_packed(out, outlen, in, inlen) == FOILX_OK ? 0 : -1;
}

/* 0, or -1 with msg (a result of the wrong size, or progress cancelled). */
static int chunk_store(runs_job *J, long c, const void *buf, size_t len, char *msg, size_t mlen)
{
    long first = c * J->chunk;
    foilx_status st = foilx_runs_batch_unpack(J->b, first, first + chunk_len(J, c), buf, len);
    if (st == FOILX_OK)
        return 0;
    snprintf(msg, mlen, "%s", st == FOILX_ECANCELED ? "cancelled" : "a chunk of runs came back with the wrong size");
    return -1;
}

static int runs_store(void *ctx, long k, const void *buf, size_t len, int remote, char *msg, size_t mlen)
{
    runs_job *J = ctx;
    long c = J->todo[k];
    if (remote && J->P != NULL)
        J->P->remote_runs += chunk_len(J, c);
    if (chunk_store(J, c, buf, len, msg, mlen) != 0)
        return -1;
    if (J->P != NULL && J->P->ck != NULL)
    {
        void *in = NULL;
        size_t inlen = 0;
        uint64_t h[2];
        if (chunk_payload(J, c, &in, &inlen) != 0)
        {
            snprintf(msg, mlen, "out of memory");
            return -1;
        }
        hash128(h, in, inlen);
        free(in);
        if (ck_append(J->P, h, buf, len) != 0)
        {
            snprintf(msg, mlen, "the checkpoint cannot be written");
            return -1;
        }
    }
    return 0;
}

/* ---- one process: several chunks at once ----

   The work queue would compute the chunks one after the other, each an
   OpenMP region over at most 32 runs that waits for its slowest run (x5.5,
   notes/performance.md). Here each thread takes the next chunk, packs it
   (under the batch's lock: one thread at a time may touch a batch),
   computes it alone (the library's region nested inside this one runs on
   one thread) and appends it to the checkpoint at once, so a kill loses at
   most the chunks in flight. The results are stored into the batch by the
   calling thread only (the first thread of the team, between its own
   chunks, in chunk order, and after the region), since storing reports
   progress and the library calls progress from the calling thread. A
   result depends on its payload only: the grid is the same bit for bit. */
typedef struct
{
    void *res;
    size_t len;
    int ready;                  /* 1: res is set (written last, seq_cst) */
}
runs_slot;

typedef struct
{
    runs_job *J;
    runs_slot *slot;
    long ntodo, next, stored;
    int stop;                   /* 1: take no more chunks (failure or cancel) */
    int failed;                 /* 1: a chunk failed or the checkpoint cannot be written */
    char msg[256];              /* why it failed (the work queue's callers drop it too) */
}
runs_local;

static void local_fail(runs_local *L, const char *why)
{
#pragma omp critical(foilx_par_runs_msg)
    if (!L->failed)
    {
        snprintf(L->msg, sizeof L->msg, "%s", why);
#pragma omp atomic write seq_cst
        L->failed = 1;
    }
#pragma omp atomic write seq_cst
    L->stop = 1;
}

/* Calling thread: stores the ready results in todo order, from L->stored on,
   up to the first chunk not ready yet. */
static void local_drain(runs_local *L)
{
    while (L->stored < L->ntodo)
    {
        runs_slot *s = L->slot + L->stored;
        int ready;
#pragma omp atomic read seq_cst
        ready = s->ready;
        if (!ready)
            return;
        int bad = 0, failed;
        char why[256];
#pragma omp atomic read seq_cst
        failed = L->failed;
        if (!failed)
        {
#pragma omp critical(foilx_par_runs_batch)
            bad = chunk_store(L->J, L->J->todo[L->stored], s->res, s->len, why, sizeof why) != 0;
        }
        free(s->res);
        s->res = NULL;
        L->stored++;
        if (bad)
            local_fail(L, why);
    }
}

/* One chunk k of the todo list on this thread: 0, or -1 (L failed). */
static int local_chunk(runs_local *L, long k)
{
    runs_job *J = L->J;
    void *in = NULL, *out = NULL;
    size_t inlen = 0, outlen = 0;
    int packed;
#pragma omp critical(foilx_par_runs_batch)
    packed = chunk_payload(J, J->todo[k], &in, &inlen) == 0;
    if (!packed)
    {
        free(in);
        local_fail(L, "out of memory");
        return -1;
    }
    foilx_status st = foilx_runs_compute_packed(&out, &outlen, in, inlen);
    if (st != FOILX_OK)
    {
        free(in);
        local_fail(L, "a chunk of runs failed");
        return -1;
    }
    if (J->P != NULL && J->P->ck != NULL)
    {
        uint64_t h[2];
        int werr;
        hash128(h, in, inlen);
#pragma omp critical(foilx_par_runs_ck)
        werr = ck_append(J->P, h, out, outlen) != 0;
        if (werr)
        {
            free(in);
            free(out);
            local_fail(L, "the checkpoint cannot be written");
            return -1;
        }
    }
    free(in);
    L->slot[k].res = out;
    L->slot[k].len = outlen;
#pragma omp atomic write seq_cst
    L->slot[k].ready = 1;
    return 0;
}

static int local_runs(runs_job *J, long ntodo)
{
    if (ntodo <= 0)
        return 0;
    runs_local L = { J, calloc(ntodo, sizeof(runs_slot)), ntodo, 0, 0, 0, 0, "" };
    if (L.slot == NULL)
        return -1;
#pragma omp parallel
    for (;;)
    {
        long k;
        int stop;
#pragma omp atomic read seq_cst
        stop = L.stop;
        if (stop)
            break;
#pragma omp atomic capture seq_cst
        k = L.next++;
        if (k >= ntodo || local_chunk(&L, k) != 0)
            break;
#pragma omp master
        local_drain(&L);
    }
    /* every chunk taken is ready or failed: store the rest in order */
    if (!L.failed)
        local_drain(&L);
    for (long k = 0; k < ntodo; k++)
        free(L.slot[k].res);
    free(L.slot);
    return L.failed || L.stored < ntodo ? -1 : 0;
}

int par_runs(void *arg, foilx_runs_batch *batch)
{
    par_runs_struct *P = arg;
    long n = foilx_runs_batch_size(batch);
    if (n <= 0)
        return 0;
    long chunk = P != NULL && P->chunk > 0 ? P->chunk : 0;
    if (chunk == 0)
    {
        /* At least 64 chunks per batch, 1 to 32 runs each: small enough to
           balance runs of very different cost, large enough that a chunk's
           two messages stay negligible. Independent of the ranks, so that a
           checkpoint serves any number of them. */
        chunk = (n + 63) / 64;
        chunk = chunk < 1 ? 1 : chunk > 32 ? 32 : chunk;
    }
    long nchunks = (n + chunk - 1) / chunk, ntodo = 0;
    runs_job J = { P, batch, n, chunk, malloc(nchunks * sizeof(long)) };
    if (J.todo == NULL)
        return -1;
    char msg[256];
    int st = 0;
    for (long c = 0; c < nchunks && st == 0; c++)
    {
        const struct par_runs_entry *e = NULL;
        if (P != NULL && P->tcount > 0)
        {
            void *in = NULL;
            size_t inlen = 0;
            uint64_t h[2];
            if (chunk_payload(&J, c, &in, &inlen) != 0)
                st = -1;
            else
            {
                hash128(h, in, inlen);
                e = table_find(P, h);
            }
            free(in);
        }
        if (e != NULL)
        {
            st = chunk_store(&J, c, e->res, e->len, msg, sizeof msg);
            P->chunks_known++;
        }
        else
            J.todo[ntodo++] = c;
    }
    if (P != NULL)
        P->chunks_total += nchunks;
    par_job job = { runs_payload, runs_compute, runs_store, &J };
    if (st == 0)
        st = par_size() > 1 ? par_map(ntodo, &job, msg, sizeof msg) : local_runs(&J, ntodo);
    free(J.todo);
    return st;
}

int par_runs_serve(void)
{
    return par_serve(runs_compute, NULL);
}
