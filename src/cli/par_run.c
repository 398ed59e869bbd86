#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <pthread.h>
#include <flint/flint.h>
#ifdef FOILX_MPI
#include <mpi.h>
#endif
#include "par_run.h"

static struct
{
    int rank, size;
    int started_here;
    int *waiting;        /* ranks waiting for work, none outstanding (rank 0) */
    int nwaiting;
    int *outstanding;    /* items sent to each rank and not yet returned */
    int stopped;
    long messages;
    double bytes;
    long remote;
}
Q = { 0, 1, 0, NULL, 0, NULL, 0, 0, 0, 0 };

/* Items a rank holds at once: the next one is already queued when it
   returns a result, so that it does not wait for rank 0's answer (on a
   loaded node a round trip costs a scheduler time slice). */
#define PAR_AHEAD 2

int par_mpi_built(void)
{
#ifdef FOILX_MPI
    return 1;
#else
    return 0;
#endif
}

int par_rank(void) { return Q.rank; }
int par_size(void) { return Q.size; }

void par_traffic(long *messages, double *bytes, long *remote_items)
{
    *messages = Q.messages;
    *bytes = Q.bytes;
    *remote_items = Q.remote;
}

void par_traffic_line(FILE *fp, long n, const char *what)
{
    if (Q.size <= 1)
        return;
    fprintf(fp, "ranks %d: %ld messages, %.0f bytes between rank 0 and the others, %.1f bytes per %s "
            "(%ld), %ld work items computed by the others\n", Q.size, Q.messages, Q.bytes,
            n > 0 ? Q.bytes / n : 0.0, what, n, Q.remote);
}

void par_mpi_start(int *argc, char ***argv)
{
#ifdef FOILX_MPI
    int flag = 0, fin = 0, provided;
    MPI_Initialized(&flag);
    MPI_Finalized(&fin);
    if (fin)
        return;
    /* Started by a launcher (mpirun, mpiexec, srun with PMI/PMIx)? A plain
       foilx does not initialise MPI: Open MPI's singleton start costs about
       0.5 s and the run is the local one anyway. */
    if (!flag && getenv("OMPI_COMM_WORLD_SIZE") == NULL && getenv("PMIX_RANK") == NULL
        && getenv("PMI_RANK") == NULL && getenv("PMI_SIZE") == NULL)
        return;
    if (!flag)
    {
        MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
        Q.started_here = 1;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &Q.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &Q.size);
    Q.stopped = 0;
    if (Q.rank != 0)
    {
        /* Only rank 0 reports and writes. */
        if (freopen("/dev/null", "w", stdout) == NULL || freopen("/dev/null", "w", stderr) == NULL)
            return;
    }
#else
    (void) argc;
    (void) argv;
#endif
}

void par_mpi_end(void)
{
    if (Q.rank == 0)
        par_stop();
#ifdef FOILX_MPI
    int flag = 0;
    MPI_Finalized(&flag);
    if (Q.started_here && !flag)
        MPI_Finalize();
    Q.started_here = 0;
#endif
    free(Q.waiting);
    free(Q.outstanding);
    Q.waiting = NULL;
    Q.outstanding = NULL;
    Q.nwaiting = 0;
    Q.rank = 0;
    Q.size = 1;
}

static int local_map(long n, const par_job *job, char *msg, size_t len)
{
    for (long k = 0; k < n; k++)
    {
        void *in = NULL, *out = NULL;
        size_t inlen = 0, outlen = 0;
        int st = job->payload(job->ctx, k, &in, &inlen);
        if (st == 0)
            st = job->compute(job->ctx, in, inlen, &out, &outlen);
        free(in);
        if (st != 0)
        {
            free(out);
            snprintf(msg, len, "an item failed (out of memory?)");
            return -1;
        }
        st = job->store(job->ctx, k, out, outlen, 0, msg, len);
        free(out);
        if (st != 0)
            return -1;
    }
    return 0;
}

#ifdef FOILX_MPI
enum { TAG_RESULT = 1, TAG_WORK = 2, TAG_STOP = 3 };

/* Messages: work = int64 id, then the payload; result = int64 id, int64
   status, then the result. A rank's first request has id -1. */
typedef struct
{
    const par_job *job;
    long k;
    void *in, *out;
    size_t inlen, outlen;
    int status, done;
    pthread_mutex_t lock;
}
local_item;

static void *local_main(void *arg)
{
    local_item *j = arg;
    void *out = NULL;
    size_t outlen = 0;
    int st = j->job->compute(j->job->ctx, j->in, j->inlen, &out, &outlen);
    pthread_mutex_lock(&j->lock);
    j->out = out;
    j->outlen = outlen;
    j->status = st;
    j->done = 1;
    pthread_mutex_unlock(&j->lock);
    flint_cleanup();  /* this thread's FLINT caches (batch items use FLINT) */
    return NULL;
}

static int send_work(int dest, long k, const par_job *job)
{
    void *in = NULL;
    size_t inlen = 0;
    if (job->payload(job->ctx, k, &in, &inlen) != 0)
        return -1;
    unsigned char *buf = malloc(8 + inlen);
    if (buf == NULL)
    {
        free(in);
        return -1;
    }
    int64_t id = k;
    memcpy(buf, &id, 8);
    if (inlen)
        memcpy(buf + 8, in, inlen);
    free(in);
    MPI_Send(buf, (int) (8 + inlen), MPI_BYTE, dest, TAG_WORK, MPI_COMM_WORLD);
    Q.bytes += 8 + inlen;
    Q.messages++;
    free(buf);
    return 0;
}

/* Idle polling: sleeps from 50 us doubling to 2 ms while nothing happens
   (polling costs CPU time that the node's computing threads need; with
   PAR_AHEAD items queued a rank rarely waits for an answer anyway). */
static void idle_sleep(long *ns)
{
    struct timespec ts = { 0, *ns };
    nanosleep(&ts, NULL);
    *ns = *ns * 2 > 2000000 ? 2000000 : *ns * 2;
}

static int mpi_map(long n, const par_job *job, char *msg, size_t len)
{
    long next = 0, got = 0, nap = 50000;
    int status = 0;
    if (Q.waiting == NULL && (Q.waiting = malloc(Q.size * sizeof(int))) == NULL)
        return -1;
    if (Q.outstanding == NULL && (Q.outstanding = calloc(Q.size, sizeof(int))) == NULL)
        return -1;
    /* Ranks already waiting get work first. */
    while (Q.nwaiting > 0 && next < n && status == 0)
    {
        int dest = Q.waiting[--Q.nwaiting];
        for (int a = 0; a < PAR_AHEAD && next < n && status == 0; a++)
        {
            if (send_work(dest, next, job) != 0)
            {
                snprintf(msg, len, "out of memory");
                status = -1;
            }
            else
            {
                next++;
                Q.outstanding[dest]++;
            }
        }
        if (Q.outstanding[dest] == 0)
        {
            Q.waiting[Q.nwaiting++] = dest;
            break;
        }
    }
    local_item it;
    pthread_t th;
    int local_busy = 0;
    pthread_mutex_init(&it.lock, NULL);
    it.job = job;
    while (got < next || (next < n && status == 0) || local_busy)
    {
        int acted = 0;
        if (!local_busy && next < n && status == 0)
        {
            it.k = next++;
            it.in = it.out = NULL;
            it.inlen = it.outlen = 0;
            it.done = 0;
            it.status = -1;
            if (job->payload(job->ctx, it.k, &it.in, &it.inlen) != 0
                || pthread_create(&th, NULL, local_main, &it) != 0)
            {
                free(it.in);
                snprintf(msg, len, "cannot start the local compute thread");
                status = -1;
                got++;
            }
            else
                local_busy = 1;
            acted = 1;
        }
        if (local_busy)
        {
            int d;
            pthread_mutex_lock(&it.lock);
            d = it.done;
            pthread_mutex_unlock(&it.lock);
            if (d)
            {
                pthread_join(th, NULL);
                local_busy = 0;
                if (it.status != 0)
                {
                    snprintf(msg, len, "an item failed (out of memory?)");
                    status = -1;
                }
                else if (status == 0 && job->store(job->ctx, it.k, it.out, it.outlen, 0, msg, len) != 0)
                    status = -1;
                free(it.in);
                free(it.out);
                got++;
                acted = 1;
            }
        }
        int flag = 0;
        MPI_Status ms;
        MPI_Iprobe(MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &flag, &ms);
        if (flag)
        {
            int cnt;
            MPI_Get_count(&ms, MPI_BYTE, &cnt);
            unsigned char *buf = malloc(cnt > 0 ? cnt : 1);
            if (buf == NULL)
                abort();
            MPI_Recv(buf, cnt, MPI_BYTE, ms.MPI_SOURCE, TAG_RESULT, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            Q.bytes += cnt;
            Q.messages++;
            int64_t id = -1, st = -1;
            if (cnt >= 16)
            {
                memcpy(&id, buf, 8);
                memcpy(&st, buf + 8, 8);
            }
            int src = ms.MPI_SOURCE;
            if (id >= 0)
            {
                Q.outstanding[src]--;
                Q.remote++;
                if (st != 0 || id >= n)
                {
                    snprintf(msg, len, "an item failed on rank %d", ms.MPI_SOURCE);
                    status = -1;
                }
                else if (status == 0
                         && job->store(job->ctx, (long) id, buf + 16, cnt - 16, 1, msg, len) != 0)
                    status = -1;
                got++;
            }
            free(buf);
            while (Q.outstanding[src] < PAR_AHEAD && next < n && status == 0)
            {
                if (send_work(src, next, job) != 0)
                {
                    snprintf(msg, len, "out of memory");
                    status = -1;
                }
                else
                {
                    next++;
                    Q.outstanding[src]++;
                }
            }
            if (Q.outstanding[src] == 0)
                Q.waiting[Q.nwaiting++] = src;
            acted = 1;
        }
        if (!acted)
            idle_sleep(&nap);
        else
            nap = 50000;
    }
    pthread_mutex_destroy(&it.lock);
    return status;
}
#endif

int par_map(long n, const par_job *job, char *msg, size_t len)
{
#ifdef FOILX_MPI
    if (Q.size > 1 && !Q.stopped)
        return mpi_map(n, job, msg, len);
#endif
    return local_map(n, job, msg, len);
}

void par_stop(void)
{
    if (Q.stopped)
        return;
    Q.stopped = 1;
#ifdef FOILX_MPI
    if (Q.size <= 1 || Q.rank != 0)
        return;
    if (Q.waiting == NULL && (Q.waiting = malloc(Q.size * sizeof(int))) == NULL)
        abort();
    /* Collect every rank's pending request, then stop them all. */
    while (Q.nwaiting < Q.size - 1)
    {
        MPI_Status ms;
        int cnt;
        MPI_Probe(MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &ms);
        MPI_Get_count(&ms, MPI_BYTE, &cnt);
        unsigned char *buf = malloc(cnt > 0 ? cnt : 1);
        if (buf == NULL)
            abort();
        MPI_Recv(buf, cnt, MPI_BYTE, ms.MPI_SOURCE, TAG_RESULT, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        free(buf);
        Q.bytes += cnt;
        Q.messages++;
        Q.waiting[Q.nwaiting++] = ms.MPI_SOURCE;
    }
    for (int k = 0; k < Q.nwaiting; k++)
        MPI_Send(NULL, 0, MPI_BYTE, Q.waiting[k], TAG_STOP, MPI_COMM_WORLD);
    Q.nwaiting = 0;
#endif
}

int par_serve(par_compute_fn compute, void *ctx)
{
#ifdef FOILX_MPI
    int status = 0;
    unsigned char hdr[16];
    int64_t id = -1, st = 0;
    memcpy(hdr, &id, 8);
    memcpy(hdr + 8, &st, 8);
    MPI_Send(hdr, 16, MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD);
    for (;;)
    {
        MPI_Status ms;
        /* Poll with short sleeps: a blocking probe spins a core in Open MPI,
           which rank 0 and the other ranks of the node need while this one
           waits (at the end of a phase). */
        long nap = 50000;
        for (int flag = 0;;)
        {
            MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &ms);
            if (flag)
                break;
            idle_sleep(&nap);
        }
        if (ms.MPI_TAG == TAG_STOP)
        {
            MPI_Recv(NULL, 0, MPI_BYTE, 0, TAG_STOP, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            return status;
        }
        int cnt;
        MPI_Get_count(&ms, MPI_BYTE, &cnt);
        unsigned char *buf = malloc(cnt > 0 ? cnt : 1);
        if (buf == NULL)
            abort();
        MPI_Recv(buf, cnt, MPI_BYTE, 0, TAG_WORK, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        void *out = NULL;
        size_t outlen = 0;
        st = -1;
        id = -1;
        if (cnt >= 8)
        {
            memcpy(&id, buf, 8);
            st = compute(ctx, buf + 8, cnt - 8, &out, &outlen);
        }
        free(buf);
        if (st != 0)
        {
            status = -1;
            outlen = 0;
        }
        unsigned char *res = malloc(16 + outlen);
        if (res == NULL)
            abort();
        memcpy(res, &id, 8);
        memcpy(res + 8, &st, 8);
        if (outlen)
            memcpy(res + 16, out, outlen);
        free(out);
        MPI_Send(res, (int) (16 + outlen), MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD);
        free(res);
    }
#else
    (void) compute;
    (void) ctx;
    return 0;
#endif
}
