/* Certified basins: see dyn_valid_basins.h and notes/validated.md. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "dyn_valid_basins.h"
#include "output.h"

void dyn_valid_basins_opts_init(dyn_valid_basins_opts_t vo)
{
    dyn_valid_opts_init(&vo->v);
    vo->v.t_tol = 1;
    vo->passes = 2;
    vo->escalate = DYN_VALID_LOHNER;
    vo->min_certified = 0.99;
}

int dyn_valid_basins_opts_validate(const dyn_valid_basins_opts_t vo, char *msg, size_t len)
{
    if (vo->escalate < 0 || vo->escalate >= DYN_VALID_METHODS || vo->v.method < 0 || vo->v.method >= DYN_VALID_METHODS)
        snprintf(msg, len, "unknown method");
    else if (vo->passes < 1 || vo->passes > 4)
        snprintf(msg, len, "passes %d must be in 1..4", vo->passes);
    else if (vo->v.prec < 32 || vo->v.prec > 1024)
        snprintf(msg, len, "precision %ld bits must be in 32..1024", (long) vo->v.prec);
    else if (vo->v.order < 2 || vo->v.order > 60)
        snprintf(msg, len, "order %ld must be in 2..60", (long) vo->v.order);
    else if (!(vo->v.tmax > 0 && vo->v.tmax <= 1e4))
        snprintf(msg, len, "tmax %g must be in (0, 10000]", vo->v.tmax);
    else if (!(vo->v.t_tol > 0))
        snprintf(msg, len, "t_tol %g must be positive", vo->v.t_tol);
    else
        return 1;
    return 0;
}

void dyn_valid_basins_init(dyn_valid_basins_t B)
{
    memset(B, 0, sizeof *B);
}

void dyn_valid_basins_clear(dyn_valid_basins_t B)
{
    free(B->label);
    free(B->pass);
    free(B->t_lo);
    free(B->t_hi);
    free(B->gap);
    free(B->r_esc);
    free(B->nsteps);
    free(B->reason);
    memset(B, 0, sizeof *B);
}

/* lo + (2i + 1)(hi - lo)/(2n), enclosed */
static void centre(arb_t c, double lo, double hi, int i, int n, slong prec)
{
    arb_t t, l;
    arb_init(t);
    arb_init(l);
    arb_set_d(t, hi);
    arb_set_d(l, lo);
    arb_sub(t, t, l, prec);
    arb_mul_ui(t, t, 2 * (ulong) i + 1, prec);
    arb_div_ui(t, t, 2 * (ulong) n, prec);
    arb_add(c, t, l, prec);
    arb_clear(t);
    arb_clear(l);
}

static void initial(arb_ptr s, const model_arb_t M, const dyn_basins_opts_struct *bo, int i, int j,
                    slong prec)
{
    centre(s + 0, bo->xlo, bo->xhi, i, bo->nx, prec);
    centre(s + 1, bo->ylo, bo->yhi, j, bo->ny, prec);
    arb_zero(s + 2);
    arb_zero(s + 3);
    if (bo->init == DYN_INIT_AIMED)
    {
        arb_t r, f;
        arb_init(r);
        arb_init(f);
        arb_set_d(f, bo->V);
        arb_mul(f, f, M->mu, prec);
        arb_neg(f, f);                       /* -V mu */
        if (arb_is_zero(s + 0) && arb_is_zero(s + 1))
            arb_set(s + 2, f);               /* phi = atan2(0, 0) = 0 */
        else
        {
            arb_mul(r, s + 0, s + 0, prec);
            arb_addmul(r, s + 1, s + 1, prec);
            arb_rsqrt(r, r, prec);           /* 1/|z| (infinite ball if 0 is not excluded) */
            arb_mul(f, f, r, prec);
            arb_mul(s + 2, f, s + 0, prec);
            arb_mul(s + 3, f, s + 1, prec);
        }
        arb_clear(r);
        arb_clear(f);
    }
}

void dyn_valid_basins_initial(arb_ptr s, const foilx_params_t p, const dyn_basins_opts_t bo,
                              int i, int j, slong prec)
{
    model_arb_t M;
    model_arb_init(M, p, prec);
    initial(s, M, bo, i, j, prec);
    model_arb_clear(M);
}

/* 1 if the position box is proven inside a closed contact disc */
static int in_disc(const model_arb_t M, arb_srcptr s, slong prec)
{
    arb_t u, D, R2;
    int in = 0;
    arb_init(u);
    arb_init(D);
    arb_init(R2);
    arb_mul(R2, M->R, M->R, prec);
    for (int k = 0; k < 2 && !in; k++)
    {
        if (k == 0)
            arb_add(u, s + 0, M->a, prec);
        else
            arb_sub(u, s + 0, M->a, prec);
        arb_mul(D, u, u, prec);
        arb_addmul(D, s + 1, s + 1, prec);
        in = arb_le(D, R2);
    }
    arb_clear(u);
    arb_clear(D);
    arb_clear(R2);
    return in;
}

/* Pass q >= 2: method vo->escalate; the precision doubles with every pass
   after the method change (or from pass 2 on if it is the same method). */
void dyn_valid_basins_pass_opts(dyn_valid_opts_struct *o, const dyn_valid_basins_opts_t vo, int pass)
{
    *o = vo->v;
    if (pass < 2)
        return;
    int same = vo->escalate == vo->v.method;
    o->method = vo->escalate;
    for (int k = same ? 1 : 2; k < pass; k++)
    {
        o->prec *= 2;
        o->order = o->order + 10 > 60 ? 60 : o->order + 10;
        o->step_tol *= 1e-15;
    }
}

/* The energy range of the computed band, for the shared event data. */
static void energy_range(arb_t Elo, arb_t Ehi, const model_arb_t M, const dyn_basins_opts_struct *bo,
                         int i0, int j0, slong prec)
{
    arb_struct s[4];
    arb_t H;
    int first = 1;
    arb_init(H);
    for (int q = 0; q < 4; q++)
        arb_init(s + q);
    for (int j = j0; j < bo->ny; j++)
        for (int i = i0; i < bo->nx; i++)
        {
            initial(s, M, bo, i, j, prec);
            if (in_disc(M, s, prec))
                continue;
            model_arb_hamiltonian(H, M, s, prec);
            if (!arb_is_finite(H))
                continue;
            if (first)
            {
                arb_set(Elo, H);
                arb_set(Ehi, H);
                first = 0;
            }
            else
            {
                arb_min(Elo, Elo, H, prec);
                arb_max(Ehi, Ehi, H, prec);
            }
        }
    if (first)
    {
        arb_zero(Elo);
        arb_zero(Ehi);
    }
    for (int q = 0; q < 4; q++)
        arb_clear(s + q);
    arb_clear(H);
}

int dyn_valid_basins_compute(dyn_valid_basins_t B, const foilx_params_t p, const dyn_basins_opts_t bo,
                             const dyn_valid_basins_opts_t vo, const unsigned char *hint)
{
    char msg[256];
    double w0 = foilx_wall_seconds();
    clock_t c0 = clock();
    dyn_valid_basins_clear(B);
    if (!dyn_basins_opts_validate(bo, msg, sizeof msg) || !dyn_valid_basins_opts_validate(vo, msg, sizeof msg))
        return -1;
    const int nx = bo->nx, ny = bo->ny;
    const long N = (long) nx * ny;
    const slong prec = vo->v.prec;
    B->nx = nx;
    B->ny = ny;
    B->label = malloc(N);
    B->pass = calloc(N, 1);
    B->t_lo = malloc(N * sizeof(double));
    B->t_hi = malloc(N * sizeof(double));
    B->gap = calloc(N, sizeof(float));
    B->r_esc = calloc(N, sizeof(float));
    B->nsteps = calloc(N, sizeof(int));
    B->reason = calloc(N, sizeof(const char *));
    long *todo = malloc(N * sizeof(long));
    if (!B->label || !B->pass || !B->t_lo || !B->t_hi || !B->gap || !B->r_esc || !B->nsteps
        || !B->reason || !todo)
    {
        free(todo);
        dyn_valid_basins_clear(B);
        return -1;
    }
    memset(B->label, DYN_LABEL_UNKNOWN, N);
    for (long k = 0; k < N; k++)
        B->t_lo[k] = B->t_hi[k] = NAN;

    /* exact symmetries (see the header) */
    int sym = bo->symmetry && bo->ylo == -bo->yhi;
    int xsym = bo->symmetry && fmpq_equal(p->q1, p->q2) && bo->xlo == -bo->xhi;
    int j0 = sym ? ny / 2 : 0, i0 = xsym ? nx / 2 : 0;

    model_arb_t M;
    model_arb_init(M, p, prec);
    dyn_valid_events_t ev;
    dyn_valid_events_init(ev);
    {
        arb_t Elo, Ehi;
        arb_init(Elo);
        arb_init(Ehi);
        energy_range(Elo, Ehi, M, bo, i0, j0, prec);
        arf_t u;
        arf_init(u);
        arb_get_ubound_arf(u, Ehi, prec);
        arb_set_arf(Ehi, u);
        arb_get_lbound_arf(u, Elo, prec);
        arb_set_arf(Elo, u);
        arf_clear(u);
        dyn_valid_events_prepare(ev, p, Elo, Ehi, &vo->v);
        arb_clear(Elo);
        arb_clear(Ehi);
    }
    int nthreads = 1;
#ifdef _OPENMP
    nthreads = omp_get_max_threads();
#endif
    B->threads = nthreads;

    long ntodo = 0;
    for (int j = j0; j < ny; j++)
        for (int i = i0; i < nx; i++)
            todo[ntodo++] = (long) j * nx + i;
    long done = 0;
    int stop = 0;   /* progress returned nonzero: -2, B cleared */
    for (int pass = 1; pass <= vo->passes && ntodo > 0 && !stop; pass++)
    {
        dyn_valid_opts_struct o;
        dyn_valid_basins_pass_opts(&o, vo, pass);
        char stage[64];
        snprintf(stage, sizeof stage, "certify, pass %d (%s %ld)", pass, dyn_valid_method_name(o.method), (long) o.prec);
        done = 0;
        clock_t cp = clock();
#pragma omp parallel for schedule(dynamic, 2)
        for (long q = 0; q < ntodo; q++)
        {
            int stopped;
#pragma omp atomic read
            stopped = stop;
            if (stopped)
                continue;
            long k = todo[q];
            int i = (int) (k % nx), j = (int) (k / nx);
            arb_struct s[4];
            model_arb_t Mt;
            dyn_valid_result_t r;
            for (int c = 0; c < 4; c++)
                arb_init(s + c);
            model_arb_init(Mt, p, o.prec);
            initial(s, Mt, bo, i, j, o.prec);
            if (pass == 1 && in_disc(Mt, s, o.prec))
            {
                B->label[k] = DYN_LABEL_FORBIDDEN;
                B->reason[k] = NULL;
            }
            else
            {
                dyn_valid_result_init(r);
                int st = dyn_valid_outcome_ev(r, p, s, &o, ev, NULL, NULL);
                B->label[k] = (unsigned char) st;
                B->pass[k] = (unsigned char) pass;
                B->nsteps[k] += (int) r->nsteps;
                B->reason[k] = st <= DYN_VALID_ESCAPES ? NULL : r->reason;
                arf_t e;
                arf_init(e);
                arb_get_lbound_arf(e, r->t, o.prec);
                B->t_lo[k] = arf_get_d(e, ARF_RND_DOWN);
                arb_get_ubound_arf(e, r->t, o.prec);
                B->t_hi[k] = arf_get_d(e, ARF_RND_UP);
                arf_clear(e);
                B->gap[k] = (float) r->gap;
                B->r_esc[k] = st == DYN_VALID_ESCAPES ? (float) r->r_esc : 0;
                dyn_valid_result_clear(r);
            }
            model_arb_clear(Mt);
            for (int c = 0; c < 4; c++)
                arb_clear(s + c);
            if (bo->progress)
            {
                long d;
#pragma omp atomic capture
                d = ++done;
                int tid = 0;
#ifdef _OPENMP
                tid = omp_get_thread_num();
#endif
                if (tid == 0 && (d & 15) == 0 && bo->progress(bo->progress_data, stage, d, ntodo) != 0)
                {
#pragma omp atomic write
                    stop = 1;
                }
            }
        }
        if (!stop && bo->progress && bo->progress(bo->progress_data, stage, ntodo, ntodo) != 0)
            stop = 1;
        B->pass_cpu[pass - 1] = (double) (clock() - cp) / CLOCKS_PER_SEC;
        /* count the runs of this pass, keep the undecided for the next */
        long nn = 0;
        for (long q = 0; q < ntodo; q++)
        {
            long k = todo[q];
            if (B->pass[k] == pass)
                B->nrun[pass - 1]++;
            /* undecided by the enclosures only: a failed start (domain, energy
               check) or one stopped by the time limit / step budget is not retried */
            const char *r = B->reason[k];
            if (B->label[k] == DYN_VALID_UNDECIDED && r != NULL && !strstr(r, "time limit") && !strstr(r, "budget"))
                todo[nn++] = k;
        }
        ntodo = nn;
    }
    free(todo);
    dyn_valid_events_clear(ev);
    model_arb_clear(M);
    if (stop)
    {
        dyn_valid_basins_clear(B);
        return -2;
    }

    /* mirror the computed columns (x -> -x, left <-> right), then the rows */
    for (int pass = 0; pass < 2; pass++)
    {
        if ((pass == 0 && !xsym) || (pass == 1 && !sym))
            continue;
        for (int j = pass == 0 ? j0 : 0; j < (pass == 0 ? ny : j0); j++)
            for (int i = 0; i < (pass == 0 ? i0 : nx); i++)
            {
                long k = (long) j * nx + i;
                long km = pass == 0 ? (long) j * nx + (nx - 1 - i) : (long) (ny - 1 - j) * nx + i;
                int l = B->label[km];
                if (pass == 0)
                    l = l == DYN_VALID_FALLS_LEFT ? DYN_VALID_FALLS_RIGHT
                      : l == DYN_VALID_FALLS_RIGHT ? DYN_VALID_FALLS_LEFT : l;
                B->label[k] = (unsigned char) l;
                B->pass[k] = B->pass[km];
                B->t_lo[k] = B->t_lo[km];
                B->t_hi[k] = B->t_hi[km];
                B->gap[k] = B->gap[km];
                B->r_esc[k] = B->r_esc[km];
                B->nsteps[k] = 0;
                B->reason[k] = B->reason[km];
            }
    }
    for (long k = 0; k < N; k++)
    {
        int l = B->label[k];
        if (l < 6)
            B->count[l]++;
        if (l != DYN_LABEL_FORBIDDEN)
            B->ndomain++;
        if (l <= DYN_VALID_ESCAPES)
            B->ncert++;
        if (hint != NULL && l <= DYN_VALID_ESCAPES)
        {
            if (hint[k] <= DYN_ESCAPES)
            {
                if (hint[k] == l)
                    B->hint_agree++;
                else
                    B->hint_disagree++;
            }
            else if (hint[k] != DYN_LABEL_FORBIDDEN)
                B->hint_undecided++;
        }
    }
    B->seconds = foilx_wall_seconds() - w0;
    B->cpu_seconds = (double) (clock() - c0) / CLOCKS_PER_SEC;
    return 0;
}
