#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "output.h"
#include "par_run.h"
#include "sweep_run.h"

#define UNITS_MAGIC "FOILX-SWEEP-UNITS 1"

/* ---- MPI start and end (par_run.h) ---- */

int sweep_mpi_built(void)
{
    return par_mpi_built();
}

void sweep_mpi_start(int *argc, char ***argv, int *rank, int *size)
{
    par_mpi_start(argc, argv);
    *rank = par_rank();
    *size = par_size();
}

void sweep_mpi_end(void)
{
    par_mpi_end();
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
    r->param2 = -1;
    r->t0 = r->last_progress = foilx_wall_seconds();
}

void sweep_run_clear(sweep_run_t r)
{
    for (long k = 0; k < r->nknown; k++)
        free(r->known[k].value);
    free(r->known);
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
    fmpq_t q1, q2;
    fmpq_init(q1);
    fmpq_init(q2);
    int ok = sweep_key_parse(q1, q2, v) >= 1;
    fmpq_clear(q1);
    fmpq_clear(q2);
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

int sweep_key_parse(fmpq_t v1, fmpq_t v2, const char *key)
{
    const char *comma = strchr(key, ',');
    size_t n = comma ? (size_t) (comma - key) : strlen(key);
    char *a = malloc(n + 1);
    if (a == NULL)
        return 0;
    memcpy(a, key, n);
    a[n] = '\0';
    int k = 0;
    if (n > 0 && fmpq_set_str(v1, a, 10) == 0)
        k = 1;
    free(a);
    if (k && comma != NULL)
        k = comma[1] != '\0' && strchr(comma + 1, ',') == NULL && fmpq_set_str(v2, comma + 1, 10) == 0 ? 2 : 0;
    return k;
}

void sweep_apply2(dyn_sweep_spec_t sp2, foilx_params_t p2, const dyn_sweep_spec_t sp,
                  const foilx_params_t p, int param2, const fmpq_t v2)
{
    *sp2 = *sp;
    foilx_params_set(p2, p);
    if (param2 < 0)
        return;
    dyn_sweep_spec_t s;
    *s = *sp;
    s->param = (dyn_sweep_param) param2;
    dyn_sweep_apply(p2, &sp2->V, &sp2->E, s, v2);
}

static int compute_unit(dyn_sweep_count *c, sweep_run_t r, const char *value, int block)
{
    fmpq_t q, q2;
    fmpq_init(q);
    fmpq_init(q2);
    int k = sweep_key_parse(q, q2, value), st = -1;
    if (k == 1 && r->param2 < 0)
        st = dyn_sweep_unit(c, r->sp, r->p, r->o, q, block);
    else if (k == 2 && r->param2 >= 0)
    {
        dyn_sweep_spec_t sp2;
        foilx_params_t p2;
        foilx_params_init(p2);
        sweep_apply2(sp2, p2, r->sp, r->p, r->param2, q2);
        st = dyn_sweep_unit(c, sp2, p2, r->o, q, block);
        foilx_params_clear(p2);
    }
    fmpq_clear(q);
    fmpq_clear(q2);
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

/* The queue's items (par_run.h): the payload of a unit is "BLOCK VALUE"
   as text, its result a fixed record of int64 counts and the drift as a
   double (exact). */
typedef struct
{
    int64_t status;
    int64_t count[6], ntraj, nsteps, nearly;
    double drift;
}
wire_result;

typedef struct
{
    sweep_run_struct *r;
    char **values;
    const int *blocks;
    const long *pend;
    dyn_sweep_count *out;
    const char *phase;
}
units_job;

static int unit_payload(void *ctx, long k, void **buf, size_t *len)
{
    units_job *J = ctx;
    long i = J->pend[k];
    size_t n = strlen(J->values[i]) + 32;
    char *b = malloc(n);
    if (b == NULL)
        return -1;
    *len = (size_t) snprintf(b, n, "%d %s", J->blocks[i], J->values[i]);
    *buf = b;
    return 0;
}

static int unit_compute(void *ctx, const void *in, size_t inlen, void **out, size_t *outlen)
{
    sweep_run_struct *r = ((units_job *) ctx)->r;
    char *text = malloc(inlen + 1);
    wire_result *w = calloc(1, sizeof *w);
    int block, off = 0, st = -1;
    if (text == NULL || w == NULL)
    {
        free(text);
        free(w);
        return -1;
    }
    memcpy(text, in, inlen);
    text[inlen] = '\0';
    dyn_sweep_count c;
    if (sscanf(text, "%d %n", &block, &off) == 1 && off > 0)
        st = compute_unit(&c, r, text + off, block);
    free(text);
    if (st != 0)
    {
        free(w);
        return -1;
    }
    for (int k = 0; k < 6; k++)
        w->count[k] = c.count[k];
    w->ntraj = c.ntraj;
    w->nsteps = c.nsteps;
    w->nearly = c.nearly;
    w->drift = c.max_drift;
    *out = w;
    *outlen = sizeof *w;
    return 0;
}

static int unit_store(void *ctx, long k, const void *res, size_t len, int remote, char *msg, size_t mlen)
{
    units_job *J = ctx;
    wire_result w;
    if (len != sizeof w)
    {
        snprintf(msg, mlen, "a unit result of the wrong size");
        return -1;
    }
    memcpy(&w, res, sizeof w);
    dyn_sweep_count c;
    for (int j = 0; j < 6; j++)
        c.count[j] = w.count[j];
    c.ntraj = w.ntraj;
    c.nsteps = w.nsteps;
    c.nearly = w.nearly;
    c.max_drift = w.drift;
    if (remote)
        J->r->remote_traj += c.ntraj;
    return record(J->r, J->pend[k], &c, J->values, J->blocks, J->out, J->phase, msg, mlen);
}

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
    units_job J = { r, values, blocks, pend, out, phase };
    par_job job = { unit_payload, unit_compute, unit_store, &J };
    int status = par_map(npend, &job, msg, len);
    free(pend);
    return status;
}

void sweep_run_stop(sweep_run_t r)
{
    if (r->stopped)
        return;
    r->stopped = 1;
    progress_line(r, "done", 1);
    par_stop();
    par_traffic(&r->messages, &r->bytes, &r->remote_units);
}

int sweep_run_worker(sweep_run_t r)
{
    units_job J = { r, NULL, NULL, NULL, NULL, NULL };
    return par_serve(unit_compute, &J);
}
