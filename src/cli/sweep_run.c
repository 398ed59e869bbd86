#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <pthread.h>
#ifdef FOILX_MPI
#include <mpi.h>
#endif
#include "output.h"
#include "sweep_run.h"

#define UNITS_MAGIC "FOILX-SWEEP-UNITS 1"

/* ---- MPI start and end ---- */

#ifdef FOILX_MPI
static int mpi_started_here = 0;
#endif

int sweep_mpi_built(void)
{
#ifdef FOILX_MPI
    return 1;
#else
    return 0;
#endif
}

void sweep_mpi_start(int *argc, char ***argv, int *rank, int *size)
{
    *rank = 0;
    *size = 1;
#ifdef FOILX_MPI
    int flag = 0, provided;
    MPI_Initialized(&flag);
    /* Started by a launcher (mpirun, mpiexec, srun with PMI/PMIx)? A plain
       foilx does not initialise MPI: Open MPI's singleton start costs about
       0.5 s and the run is the local one anyway. */
    if (!flag && getenv("OMPI_COMM_WORLD_SIZE") == NULL && getenv("PMIX_RANK") == NULL
        && getenv("PMI_RANK") == NULL && getenv("PMI_SIZE") == NULL)
        return;
    if (!flag)
    {
        MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
        mpi_started_here = 1;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
    MPI_Comm_size(MPI_COMM_WORLD, size);
    if (*rank != 0)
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

void sweep_mpi_end(void)
{
#ifdef FOILX_MPI
    int flag = 0;
    MPI_Finalized(&flag);
    if (mpi_started_here && !flag)
        MPI_Finalize();
    mpi_started_here = 0;
#endif
}

/* ---- the run ---- */

void sweep_run_init(sweep_run_t r, const dyn_sweep_spec_t sp, const foilx_params_t p,
                    const dyn_opts_t o, int rank, int size)
{
    memset(r, 0, sizeof *r);
    r->sp = sp;
    r->p = p;
    r->o = o;
    r->rank = rank;
    r->size = size;
    r->t0 = r->last_progress = foilx_wall_seconds();
}

void sweep_run_clear(sweep_run_t r)
{
    for (long k = 0; k < r->nknown; k++)
        free(r->known[k].value);
    free(r->known);
    free(r->waiting);
    if (r->ck != NULL)
        fclose(r->ck);
    memset(r, 0, sizeof *r);
}

static const sweep_unit_rec *find_known(const sweep_run_t r, const char *value, int block)
{
    for (long k = r->nknown - 1; k >= 0; k--)
        if (r->known[k].block == block && !strcmp(r->known[k].value, value))
            return r->known + k;
    return NULL;
}

int sweep_run_add_known(sweep_run_t r, const char *value, int block, const dyn_sweep_count *c)
{
    if (find_known(r, value, block) != NULL)
        return 0;
    if (r->nknown == r->aknown)
    {
        long na = r->aknown ? 2 * r->aknown : 256;
        sweep_unit_rec *nk = realloc(r->known, na * sizeof *nk);
        if (nk == NULL)
            return -1;
        r->known = nk;
        r->aknown = na;
    }
    char *v = malloc(strlen(value) + 1);
    if (v == NULL)
        return -1;
    strcpy(v, value);
    r->known[r->nknown].value = v;
    r->known[r->nknown].block = block;
    r->known[r->nknown].c = *c;
    r->nknown++;
    return 0;
}

/* One unit line: "u VALUE BLOCK c0 .. c5 NTRAJ NSTEPS NEARLY DRIFT end\n",
   DRIFT in C99 hexadecimal (exact). */
static int unit_line_print(FILE *fp, const char *value, int block, const dyn_sweep_count *c)
{
    return fprintf(fp, "u %s %d %ld %ld %ld %ld %ld %ld %ld %ld %ld %a end\n", value, block,
                   c->count[0], c->count[1], c->count[2], c->count[3], c->count[4], c->count[5],
                   c->ntraj, c->nsteps, c->nearly, c->max_drift);
}

static int unit_line_parse(const char *line, char *value, size_t vlen, int *block, dyn_sweep_count *c)
{
    char v[4096], drift[128], end[8];
    int nread = 0;
    if (strlen(line) >= sizeof v || vlen < sizeof v)
        return 0;
    dyn_sweep_count_zero(c);
    if (sscanf(line, "u %4095s %d %ld %ld %ld %ld %ld %ld %ld %ld %ld %127s %7s%n", v, block,
               c->count + 0, c->count + 1, c->count + 2, c->count + 3, c->count + 4, c->count + 5,
               &c->ntraj, &c->nsteps, &c->nearly, drift, end, &nread) != 13
        || strcmp(end, "end") != 0 || line[nread] != '\n')
        return 0;
    char *e;
    errno = 0;
    c->max_drift = strtod(drift, &e);
    if (*e != '\0' || errno != 0)
        return 0;
    fmpq_t q;
    fmpq_init(q);
    int ok = fmpq_set_str(q, v, 10) == 0;
    fmpq_clear(q);
    if (!ok || *block < 0)
        return 0;
    strcpy(value, v);
    return 1;
}

static int read_line(char **buf, size_t *cap, FILE *fp)
{
    size_t n = 0;
    int ch;
    while ((ch = fgetc(fp)) != EOF)
    {
        if (n + 2 > *cap)
        {
            size_t nc = *cap ? 2 * *cap : 256;
            char *nb = realloc(*buf, nc);
            if (nb == NULL)
                return -1;
            *buf = nb;
            *cap = nc;
        }
        (*buf)[n++] = (char) ch;
        if (ch == '\n')
            break;
    }
    if (n == 0)
        return 0;
    (*buf)[n] = '\0';
    return (int) (n > 0);
}

int sweep_run_load(sweep_run_t r, const char *path, const char *spec, long *good_end,
                   int *missing, long *shard_i, long *shard_n, char *spec_out, size_t spec_len,
                   char *msg, size_t len)
{
    *missing = 0;
    *good_end = 0;
    *shard_i = *shard_n = -1;
    FILE *fp = fopen(path, "rb");
    if (fp == NULL)
    {
        *missing = errno == ENOENT;
        snprintf(msg, len, "%s: cannot be read", path);
        return 0;
    }
    char *line = NULL;
    size_t cap = 0;
    int ok = 1;
    if (read_line(&line, &cap, fp) <= 0 || strcmp(line, UNITS_MAGIC "\n") != 0)
    {
        snprintf(msg, len, "%s: not a foilx sweep unit file", path);
        ok = 0;
    }
    else if (read_line(&line, &cap, fp) <= 0 || strncmp(line, "spec\t", 5) != 0
             || line[strlen(line) - 1] != '\n')
    {
        snprintf(msg, len, "%s: no spec line", path);
        ok = 0;
    }
    else
    {
        line[strlen(line) - 1] = '\0';
        if (spec_out != NULL)
        {
            if (strlen(line + 5) >= spec_len)
            {
                snprintf(msg, len, "%s: spec line too long", path);
                ok = 0;
            }
            else
                strcpy(spec_out, line + 5);
        }
        if (ok && spec != NULL && strcmp(line + 5, spec) != 0)
        {
            snprintf(msg, len, "%s was written for other arguments (the computation's options must "
                     "be the same)", path);
            ok = 0;
        }
    }
    if (ok)
    {
        *good_end = ftell(fp);
        char value[4096];
        int block;
        dyn_sweep_count c;
        int st;
        while ((st = read_line(&line, &cap, fp)) > 0)
        {
            if (!strncmp(line, "shard ", 6))
            {
                if (sscanf(line, "shard %ld %ld", shard_i, shard_n) != 2)
                    break;
            }
            else if (!unit_line_parse(line, value, sizeof value, &block, &c))
                break;
            else if (block >= r->sp->blocks || sweep_run_add_known(r, value, block, &c) != 0)
                break;
            *good_end = ftell(fp);
        }
        if (st < 0)
        {
            snprintf(msg, len, "out of memory reading %s", path);
            ok = 0;
        }
    }
    free(line);
    fclose(fp);
    return ok;
}

int sweep_run_checkpoint(sweep_run_t r, const char *path, const char *spec, char *msg, size_t len)
{
    long end, si, sn;
    int missing;
    if (sweep_run_load(r, path, spec, &end, &missing, &si, &sn, NULL, 0, msg, len))
    {
        /* Drop a partial last line of a killed run before appending. */
        if (truncate(path, end) != 0 || (r->ck = fopen(path, "ab")) == NULL)
        {
            snprintf(msg, len, "%s: the checkpoint cannot be written", path);
            return 0;
        }
        return 1;
    }
    if (!missing)
        return 0;
    if ((r->ck = fopen(path, "wb")) == NULL
        || fprintf(r->ck, UNITS_MAGIC "\nspec\t%s\n", spec) < 0 || fflush(r->ck) != 0)
    {
        snprintf(msg, len, "%s: the checkpoint cannot be written", path);
        return 0;
    }
    return 1;
}

void sweep_run_write_units(FILE *fp, const char *spec, long shard_i, long shard_n, long n,
                           char **values, const int *blocks, const dyn_sweep_count *c)
{
    fprintf(fp, UNITS_MAGIC "\nspec\t%s\n", spec);
    if (shard_n > 0)
        fprintf(fp, "shard %ld %ld\n", shard_i, shard_n);
    for (long k = 0; k < n; k++)
        unit_line_print(fp, values[k], blocks[k], c + k);
}

/* ---- progress ---- */

static void progress_line(sweep_run_t r, const char *phase, int last)
{
    if (!r->progress)
        return;
    double now = foilx_wall_seconds(), el = now - r->t0;
    int tty = isatty(2);
    if (!last && (now - r->last_progress < 1.0 || (!tty && el < 2.0)))
        return;
    if (last && r->last_progress == r->t0)
        return;  /* nothing was shown */
    r->last_progress = now;
    double rate = r->traj_done / fmax(el, 1e-9);
    double left = r->units_done > 0 ? el / r->units_done * (r->units_total - r->units_done) : 0;
    fprintf(stderr, "%sfoilx sweep: %s %ld/%ld units, %.0f trajectories/s, about %.0f s left%s",
            tty ? "\r" : "", phase, r->units_done, r->units_total, rate, left,
            tty && !last ? "   " : "\n");
    fflush(stderr);
}

/* ---- computing a unit ---- */

static int compute_unit(dyn_sweep_count *c, sweep_run_t r, const char *value, int block)
{
    fmpq_t q;
    fmpq_init(q);
    int st = fmpq_set_str(q, value, 10) == 0 ? dyn_sweep_unit(c, r->sp, r->p, r->o, q, block) : -1;
    fmpq_clear(q);
    return st;
}

static int record(sweep_run_t r, long i, const dyn_sweep_count *c, char **values, const int *blocks,
                  dyn_sweep_count *out, const char *phase, char *msg, size_t len)
{
    out[i] = *c;
    r->units_done++;
    r->traj_done += c->ntraj;
    if (r->ck != NULL)
    {
        if (unit_line_print(r->ck, values[i], blocks[i], c) < 0 || fflush(r->ck) != 0
            || ferror(r->ck))
        {
            snprintf(msg, len, "the checkpoint cannot be written");
            return -1;
        }
    }
    progress_line(r, phase, 0);
    return 0;
}

#ifdef FOILX_MPI
enum { TAG_RESULT = 1, TAG_WORK = 2, TAG_STOP = 3 };

typedef struct
{
    int64_t id, status;
    int64_t count[6], ntraj, nsteps, nearly;
    double drift;
}
wire_result;

typedef struct
{
    sweep_run_struct *r;
    long i;
    const char *value;
    int block;
    dyn_sweep_count c;
    int status;
    int done;
    pthread_mutex_t lock;
}
local_job;

static void *local_main(void *arg)
{
    local_job *j = arg;
    dyn_sweep_count c;
    int st = compute_unit(&c, j->r, j->value, j->block);
    pthread_mutex_lock(&j->lock);
    j->c = c;
    j->status = st;
    j->done = 1;
    pthread_mutex_unlock(&j->lock);
    return NULL;
}

static void send_work(sweep_run_t r, int dest, long id, const char *value, int block)
{
    size_t n = strlen(value) + 64;
    char *buf = malloc(n);
    if (buf == NULL)
        abort();
    int m = snprintf(buf, n, "%ld %d %s", id, block, value);
    MPI_Send(buf, m + 1, MPI_CHAR, dest, TAG_WORK, MPI_COMM_WORLD);
    r->bytes += m + 1;
    r->messages++;
    free(buf);
}

static int mpi_units(sweep_run_t r, long n, char **values, const int *blocks, dyn_sweep_count *out,
                     const long *pend, long npend, const char *phase, char *msg, size_t len)
{
    long next = 0, got = 0;
    int status = 0;
    if (r->waiting == NULL && (r->waiting = malloc(r->size * sizeof(int))) == NULL)
        return -1;
    /* Ranks already waiting get work first. */
    while (r->nwaiting > 0 && next < npend)
    {
        int dest = r->waiting[--r->nwaiting];
        send_work(r, dest, pend[next], values[pend[next]], blocks[pend[next]]);
        next++;
    }
    local_job job;
    pthread_t th;
    int local_busy = 0;
    pthread_mutex_init(&job.lock, NULL);
    job.r = r;
    while (got < npend)
    {
        int acted = 0;
        if (!local_busy && next < npend && status == 0)
        {
            long i = pend[next++];
            job.i = i;
            job.value = values[i];
            job.block = blocks[i];
            job.done = 0;
            job.status = -1;
            if (pthread_create(&th, NULL, local_main, &job) != 0)
            {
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
            pthread_mutex_lock(&job.lock);
            d = job.done;
            pthread_mutex_unlock(&job.lock);
            if (d)
            {
                pthread_join(th, NULL);
                local_busy = 0;
                if (job.status != 0)
                {
                    snprintf(msg, len, "a unit failed (out of memory?)");
                    status = -1;
                }
                else if (record(r, job.i, &job.c, values, blocks, out, phase, msg, len) != 0)
                    status = -1;
                got++;
                acted = 1;
            }
        }
        int flag = 0;
        MPI_Status ms;
        MPI_Iprobe(MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &flag, &ms);
        if (flag)
        {
            wire_result w;
            MPI_Recv(&w, (int) sizeof w, MPI_BYTE, ms.MPI_SOURCE, TAG_RESULT, MPI_COMM_WORLD,
                     MPI_STATUS_IGNORE);
            r->bytes += sizeof w;
            r->messages++;
            if (w.id >= 0)
            {
                dyn_sweep_count c;
                for (int k = 0; k < 6; k++)
                    c.count[k] = w.count[k];
                c.ntraj = w.ntraj;
                c.nsteps = w.nsteps;
                c.nearly = w.nearly;
                c.max_drift = w.drift;
                r->remote_traj += c.ntraj;
                if (w.status != 0 || w.id >= n)
                {
                    snprintf(msg, len, "a unit failed on rank %d", ms.MPI_SOURCE);
                    status = -1;
                }
                else if (record(r, w.id, &c, values, blocks, out, phase, msg, len) != 0)
                    status = -1;
                got++;
            }
            if (next < npend && status == 0)
            {
                send_work(r, ms.MPI_SOURCE, pend[next], values[pend[next]], blocks[pend[next]]);
                next++;
            }
            else
                r->waiting[r->nwaiting++] = ms.MPI_SOURCE;
            acted = 1;
        }
        if (status != 0 && next < npend)
        {
            /* Do not hand out more: count the undistributed units as got. */
            got += npend - next;
            next = npend;
        }
        if (!acted)
        {
            struct timespec ts = { 0, 200000 };
            nanosleep(&ts, NULL);
        }
    }
    pthread_mutex_destroy(&job.lock);
    return status;
}
#endif

int sweep_run_units(sweep_run_t r, long n, char **values, const int *blocks,
                    dyn_sweep_count *out, const char *phase, char *msg, size_t len)
{
    long *pend = malloc((n > 0 ? n : 1) * sizeof(long)), npend = 0;
    if (pend == NULL)
    {
        snprintf(msg, len, "out of memory");
        return -1;
    }
    for (long i = 0; i < n; i++)
    {
        const sweep_unit_rec *k = find_known(r, values[i], blocks[i]);
        if (k != NULL)
            out[i] = k->c;
        else
            pend[npend++] = i;
    }
    r->units_total += npend;
    int status = 0;
#ifdef FOILX_MPI
    if (r->size > 1)
        status = mpi_units(r, n, values, blocks, out, pend, npend, phase, msg, len);
    else
#endif
        for (long k = 0; k < npend && status == 0; k++)
        {
            dyn_sweep_count c;
            long i = pend[k];
            if (compute_unit(&c, r, values[i], blocks[i]) != 0)
            {
                snprintf(msg, len, "a unit failed (out of memory?)");
                status = -1;
            }
            else
                status = record(r, i, &c, values, blocks, out, phase, msg, len);
        }
    free(pend);
    return status;
}

void sweep_run_stop(sweep_run_t r)
{
    if (r->stopped)
        return;
    r->stopped = 1;
    progress_line(r, "done", 1);
#ifdef FOILX_MPI
    if (r->size <= 1)
        return;
    if (r->waiting == NULL && (r->waiting = malloc(r->size * sizeof(int))) == NULL)
        abort();
    /* Collect every rank's pending request, then stop them all. */
    while (r->nwaiting < r->size - 1)
    {
        wire_result w;
        MPI_Status ms;
        MPI_Recv(&w, (int) sizeof w, MPI_BYTE, MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &ms);
        r->bytes += sizeof w;
        r->messages++;
        r->waiting[r->nwaiting++] = ms.MPI_SOURCE;
    }
    for (int k = 0; k < r->nwaiting; k++)
        MPI_Send(NULL, 0, MPI_CHAR, r->waiting[k], TAG_STOP, MPI_COMM_WORLD);
    r->nwaiting = 0;
#endif
}

int sweep_run_worker(sweep_run_t r)
{
#ifdef FOILX_MPI
    wire_result w;
    memset(&w, 0, sizeof w);
    w.id = -1;
    MPI_Send(&w, (int) sizeof w, MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD);
    for (;;)
    {
        MPI_Status ms;
        /* Poll with short sleeps: a blocking probe spins a core in Open MPI,
           which rank 0 and the other ranks of the node need while this one
           waits (at the end of a phase). */
        for (int flag = 0;;)
        {
            MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &ms);
            if (flag)
                break;
            struct timespec ts = { 0, 200000 };
            nanosleep(&ts, NULL);
        }
        if (ms.MPI_TAG == TAG_STOP)
        {
            MPI_Recv(NULL, 0, MPI_CHAR, 0, TAG_STOP, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            return 0;
        }
        int cnt;
        MPI_Get_count(&ms, MPI_CHAR, &cnt);
        char *buf = malloc(cnt + 1);
        if (buf == NULL)
            abort();
        MPI_Recv(buf, cnt, MPI_CHAR, 0, TAG_WORK, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        buf[cnt] = '\0';
        long id;
        int block, off = 0;
        dyn_sweep_count c;
        memset(&w, 0, sizeof w);
        if (sscanf(buf, "%ld %d %n", &id, &block, &off) < 2)
        {
            w.id = -1;
            w.status = -1;
        }
        else
        {
            w.id = id;
            w.status = compute_unit(&c, r, buf + off, block);
            for (int k = 0; k < 6; k++)
                w.count[k] = c.count[k];
            w.ntraj = c.ntraj;
            w.nsteps = c.nsteps;
            w.nearly = c.nearly;
            w.drift = c.max_drift;
        }
        free(buf);
        MPI_Send(&w, (int) sizeof w, MPI_BYTE, 0, TAG_RESULT, MPI_COMM_WORLD);
    }
#else
    (void) r;
    return 0;
#endif
}
