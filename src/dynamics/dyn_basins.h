/* Basins on the plane of initial positions (Figs. 5, 6): every pixel centre
   (x_i, y_j) of a grid is an initial position, with p = 0 (Fig. 5) or with
   the speed V aimed at the origin, p = -V mu (cos phi, sin phi), phi =
   atan2(y, x) (2.5) (Fig. 6), and is labelled by the outcome of its
   trajectory (dyn_integrate.h: HEURISTIC floating-point integration).

   Speed-ups, each documented with its argument:
   - Mirror symmetry y -> -y: U(x, -y) = U(x, y) for all parameters and both
     kinds of initial momenta are mirror-symmetric, so the trajectory from
     (x, -y) is the mirror image of the one from (x, y) and has the same
     outcome. Used when the grid is symmetric (ylo = -yhi). Exact.
     For q1 = q2 also x -> -x (U is even in x and the sources swap): used
     when xlo = -xhi, with the labels left/right swapped.
   - Refinement near basin boundaries (HEURISTIC): the grid is first computed
     on a coarse lattice of stride `stride` (a power of two), then halved
     level by level; a new node whose enclosing coarse cell (and, with halo
     1, the 8 cells around it) has one and the same decided label at every
     lattice node is given that label without integrating. This assumes no
     basin feature is thinner than the coarse cells; the benchmark measures
     the agreement with a brute-force run (stride 1).
   - Early classification (PROVEN, dyn_early.h): capture annuli around the
     sources are certified in ball arithmetic for the largest initial energy
     of the grid; a trajectory entering one while moving towards its source
     is labelled at once (integrated = 2; t is then a proven upper bound of
     the time the contact event is reached).
   Nodes inside a contact disc are labelled DYN_LABEL_FORBIDDEN directly. */
#ifndef FOILX_DYN_BASINS_H
#define FOILX_DYN_BASINS_H

#include "dyn_integrate.h"
#include "dyn_runs.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Labels: the first five are dyn_outcome values. */
enum { DYN_LABEL_FORBIDDEN = 5, DYN_LABEL_UNKNOWN = 255 };

typedef enum { DYN_INIT_REST = 0, DYN_INIT_AIMED = 1 } dyn_init_kind;

/* A progress report from the calling thread (done increasing within a
   stage); a nonzero return stops the computation (dyn_basins_compute then
   returns -2 after the runs in flight, with B cleared). */
typedef int (*dyn_basins_progress_fn)(void *data, const char *stage, long done, long total);

typedef struct
{
    int nx, ny;
    double xlo, xhi, ylo, yhi;
    dyn_init_kind init;
    double V;             /* speed for DYN_INIT_AIMED */
    int stride;           /* coarse lattice stride, a power of 2; 1 = brute force (default 8) */
    int halo;             /* 0 or 1 (default 1), see above */
    int symmetry;         /* use y -> -y when the grid is symmetric (default 1) */
    int early;            /* early classification by capture annuli (default 1) */
    dyn_basins_progress_fn progress;   /* progress report (default NULL: none); nonzero stops */
    void *progress_data;
    dyn_runs_fn runs;     /* where each level's trajectories run (default NULL: here, OpenMP;
                             the labels are the same, dyn_runs.h; progress is then runs' job) */
    void *runs_data;
}
dyn_basins_opts_struct;

typedef dyn_basins_opts_struct dyn_basins_opts_t[1];

typedef struct
{
    int nx, ny;
    unsigned char *label;  /* label[j * nx + i] */
    float *time;           /* event time; NaN where not integrated */
    unsigned char *integrated;  /* 1 integrated to the event, 2 decided early by a capture
                                   annulus, 0 label inferred by refinement (mirrored rows as
                                   their partners) */
    dyn_early_struct early;     /* the annuli used (ok[] = 0 when off) */
    long nearly;           /* trajectories decided early */
    long ntraj;            /* trajectories integrated */
    long nsteps;           /* accepted steps in all */
    double max_drift;      /* largest relative energy drift of the runs */
    long count[6];         /* pixels per label */
    double seconds;        /* wall-clock time */
}
dyn_basins_struct;

typedef dyn_basins_struct dyn_basins_t[1];

void dyn_basins_opts_init(dyn_basins_opts_t bo);
/* 1 if usable; otherwise 0 with a one-line reason in msg. */
int dyn_basins_opts_validate(const dyn_basins_opts_t bo, char *msg, size_t len);

/* The pixel centre of column i / row j. */
double dyn_basins_x(const dyn_basins_opts_t bo, int i);
double dyn_basins_y(const dyn_basins_opts_t bo, int j);
/* The initial state of pixel (i, j). */
void dyn_basins_initial(double *s, const model_d_t M, const dyn_basins_opts_t bo, int i, int j);

void dyn_basins_init(dyn_basins_t B);
void dyn_basins_clear(dyn_basins_t B);

/* Returns 0, -1 for invalid options / allocation failure (or runs failed),
   -2 when progress (or runs, returning -2) stopped it; B is cleared unless 0.
   Parallel over initial conditions with OpenMP. */
int dyn_basins_compute(dyn_basins_t B, const model_d_t M, const dyn_opts_t o,
                       const dyn_basins_opts_t bo);

#ifdef __cplusplus
}
#endif

#endif
