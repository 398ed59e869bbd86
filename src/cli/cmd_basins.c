/* foilx basins: basins of the sources on the plane of initial positions
   (Figs. 5, 6): image, CSV and binary label grids with event times. A client
   of the public API (foilx_basins_compute with its progress and runs hooks;
   under mpirun and with --resume the runs go through par_runs). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <foilx/foilx.h>
#include "basins_certify.h"
#include "basins_figure.h"
#include "cli_client.h"
#include "cli_opts.h"
#include "commands.h"
#include "dyn_cli_client.h"
#include "par_run.h"
#include "par_runs.h"

static const char usage_text[] =
    "Usage: foilx basins [--n N | --nx NX --ny NY] [--x LO:HI] [--y LO:HI]\n"
    "                    [--init rest|aimed] [--V V] [--out FIG] [--csv FILE] [--grid FILE]\n"
    "                    [--resume FILE] [parameters] [integrator options]\n\n"
    "Labels every pixel centre of a grid of initial positions by the outcome of its\n"
    "trajectory (HEURISTIC floating-point integration, see foilx orbit): falls-left,\n"
    "falls-right, escapes, undecided, or in-disc (not a physical position).\n"
    "--init rest: p = 0 (Fig. 5); --init aimed: speed V aimed at the origin, (2.5) (Fig. 6).\n"
    "Mirror symmetry y -> -y is used when the y range is symmetric; the grid is\n"
    "refined only near basin boundaries from a coarse lattice (--stride, 1 = brute force).\n"
    "--out draws the image (.png/.svg/.pdf) and writes its CSV (i, j, x, y, label,\n"
    "t, integrated) beside it; --grid writes the binary grid (format in notes/dynamics.md).\n"
    "Under mpirun (build with FOILX_MPI) the trajectories are shared among the ranks, with the\n"
    "same files; --resume FILE keeps completed chunks of trajectories and reuses them.\n"
    "--certify: every pixel CERTIFIED by validated integration or marked undecided (notes/validated.md).";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "n", "N", "grid N x N (default 200)" },
    { "nx", "NX", "pixels along x" },
    { "ny", "NY", "pixels along y" },
    { "x", "LO:HI", "range of x (default -5:5)" },
    { "y", "LO:HI", "range of y (default -4:4)" },
    { "init", "KIND", "rest (p = 0, Fig. 5) or aimed (speed V at the origin, Fig. 6)" },
    { "V", "V", "initial speed for --init aimed (default 1.5)" },
    { "stride", "S", "coarse lattice stride, a power of 2 (default 8; 1 = brute force)" },
    { "halo", "H", "0 or 1: also check the neighbouring coarse cells (default 1)" },
    { "no-symmetry", NULL, "do not use the mirror symmetry y -> -y" },
    { "no-early", NULL, "no early classification by the proven capture annuli" },
    { "resume", "FILE", "checkpoint: append completed chunks of trajectories, reuse those already there" },
    { "no-progress", NULL, "no progress bar (shown only when stderr is a terminal)" },
    DYN_CLI_OPTS,
    BASINS_CERTIFY_OPTS,
    { "out", "FIG", "image (.png, .svg, .pdf); the CSV is written beside it" },
    { "csv", "FILE", "CSV of the labels (- for standard output)" },
    { "grid", "FILE", "binary grid of labels and event times" },
    { NULL, NULL, NULL }
};

static const char *label_name(int l)
{
    return l == FOILX_OUTCOME_FORBIDDEN ? "in-disc" : foilx_outcome_name((foilx_outcome) l);
}

static void write_csv(FILE *fp, const foilx_basins_t B, const foilx_basins_opts_t bo, const char *hdr)
{
    fprintf(fp, "%s", hdr);
    fprintf(fp, "i,j,x,y,label,t,integrated\n");
    for (int j = 0; j < B->ny; j++)
        for (int i = 0; i < B->nx; i++)
        {
            long k = (long) j * B->nx + i;
            fprintf(fp, "%d,%d,%.10g,%.10g,%s,", i, j, foilx_basins_x(bo, i), foilx_basins_y(bo, j),
                    label_name(B->label[k]));
            if (isnan(B->time[k]))
                fprintf(fp, ",%d\n", B->how[k]);
            else
                fprintf(fp, "%.9g,%d\n", B->time[k], B->how[k]);
        }
}

static void write_grid(FILE *fp, const foilx_basins_t B, const foilx_basins_opts_t bo)
{
    fprintf(fp, "FOILX-BASINS 1\n%d %d %.17g %.17g %.17g %.17g\n", B->nx, B->ny, bo->xlo, bo->xhi,
            bo->ylo, bo->yhi);
    long N = (long) B->nx * B->ny;
    fwrite(B->label, 1, N, fp);
    fwrite(B->time, sizeof(float), N, fp);
}

/* dyn_cli_write_group's writers */
typedef struct
{
    const foilx_params *p;
    const foilx_basins_struct *B;
    const foilx_basins_opts_struct *bo;
    const char *hdr, *title;
}
basins_out_struct;

static void basins_write_csv(FILE *fp, void *data)
{
    basins_out_struct *w = data;
    write_csv(fp, w->B, w->bo, w->hdr);
}

static void basins_write_grid(FILE *fp, void *data)
{
    basins_out_struct *w = data;
    write_grid(fp, w->B, w->bo);
}

static int basins_draw(const char *path, void *data, char *msg, size_t len)
{
    basins_out_struct *w = data;
    return basins_figure_draw(path, w->p, w->B, w->bo, w->title, msg, len);
}

/* the progress bar (never cancels) */
static int progress_bar(void *arg, const char *stage, long done, long total)
{
    dyn_cli_progress(arg, stage, done, total);
    return 0;
}

static int basins_main(int argc, char **argv)
{
    cli_t c;
    foilx_params *p = NULL;
    foilx_dyn_opts_t o;
    foilx_basins_opts_t bo;
    long n, nx, ny, stride, halo;
    const char *init;
    int st = cli_parse(c, "basins", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    foilx_basins_opts_init(bo);
    if ((p = cli_params_new(c)) == NULL || !dyn_cli_opts_public(o, c, 200)
        || !cli_long(&n, c, "n", 200, 0, 100000)
        || !cli_long(&nx, c, "nx", n, 0, 100000) || !cli_long(&ny, c, "ny", n, 0, 100000)
        || !cli_long(&stride, c, "stride", 8, 1, 1024) || !cli_long(&halo, c, "halo", 1, 0, 1)
        || !cli_choice(&init, c, "init", "rest", "rest|aimed")
        || !dyn_cli_number(&bo->V, c, "V", "1.5"))
        goto out;
    double w[4];
    if (!dyn_cli_window(w, c, "-5:5", "-4:4"))
        goto out;
    bo->xlo = w[0]; bo->xhi = w[1]; bo->ylo = w[2]; bo->yhi = w[3];
    bo->nx = (int) nx;
    bo->ny = (int) ny;
    bo->stride = (int) stride;
    bo->halo = (int) halo;
    bo->start = !strcmp(init, "aimed") ? FOILX_START_AIMED : FOILX_START_AT_REST;
    if (cli_has(c, "no-symmetry"))
        bo->symmetry = 0;
    dyn_cli_progress_struct prog;
    dyn_cli_progress_init(&prog);
    bo->progress = progress_bar;
    bo->progress_arg = &prog;
    if (cli_has(c, "no-progress"))
        bo->progress = NULL;
    if (cli_has(c, "no-early"))
        bo->early = 0;
    char msg[512];
    if (foilx_basins_opts_verify(msg, sizeof msg, bo) != FOILX_OK)
    {
        cli_error(c, "%s", msg);
        goto out;
    }
    const char *fig, *grid = cli_str(c, "grid", NULL);
    char csvbuf[4096];
    if (!dyn_cli_figure(&fig, c, 0))
        goto out;
    const char *csv = dyn_cli_csv(csvbuf, sizeof csvbuf, c, fig);
    {
        const char *paths[3] = { fig, csv, grid };
        const char *what[3] = { "--out", cli_has(c, "csv") ? "--csv" : "the CSV beside --out", "--grid" };
        if (!cli_outputs(c, 3, paths, what))
            goto out;
    }
    foilx_basins_t B;
    foilx_basins_init(B);
    /* mpirun: the trajectories of each level across the ranks (par_runs.h). */
    par_runs_struct pr;
    par_runs_init(&pr);
    const char *resume = cli_str(c, "resume", NULL);
    if (par_size() > 1 && par_rank() != 0)
    {
        status = par_runs_serve() == 0 ? 0 : 1;
        goto done;
    }
    if (resume != NULL && !par_runs_resume(&pr, resume, msg, sizeof msg))
    {
        cli_error(c, "%s", msg);
        status = 2;
        goto done;
    }
    if (par_size() > 1 || resume != NULL)
    {
        bo->runs = par_runs;
        bo->runs_arg = &pr;
    }
    status = 1;
    foilx_status computed = foilx_basins_compute(B, p, o, bo, msg, sizeof msg);
    dyn_cli_progress_end(&prog);
    if (computed != FOILX_OK)
    {
        if (computed == FOILX_ENOMEM)
            cli_error(c, "the computation failed (out of memory?)");
        else
            cli_error(c, "the computation failed: %s", msg);
        goto done;
    }
    char hdr[2048], title[512];
    if (bo->start == FOILX_START_AT_REST)
        snprintf(title, sizeof title, "a=%s q1=%s q2=%s R=%s rho=%s m=%s; p(0) = 0", cli_param_given(c, p, "a"),
                 cli_param_given(c, p, "q1"), cli_param_given(c, p, "q2"), cli_param_given(c, p, "R"), cli_param_given(c, p, "rho"), cli_param_given(c, p, "m"));
    else
        snprintf(title, sizeof title, "a=%s q1=%s q2=%s R=%s rho=%s m=%s; speed V=%g at the origin (2.5)",
                 cli_param_given(c, p, "a"), cli_param_given(c, p, "q1"), cli_param_given(c, p, "q2"), cli_param_given(c, p, "R"), cli_param_given(c, p, "rho"), cli_param_given(c, p, "m"), bo->V);
    if (cli_has(c, "certify"))
    {
        status = basins_certify_run(c, p, B, bo, o->tmax, fig, csv, grid, title);
        goto done;
    }
    snprintf(hdr, sizeof hdr,
             "# foilx basins (heuristic integration: GSL %s, epsabs %g, epsrel %g, tmax %g, contact gap %g)\n"
             "# %s; grid %d x %d pixel centres over [%g, %g] x [%g, %g]; stride %d, halo %d\n"
             "# t: event time where integrated (integrated = 1: contact at d = R(1+gap), escape, or tmax);\n"
             "# integrated = 2: the fall was decided on entering a proven capture annulus and t is a proven\n"
             "# upper bound of the contact time; empty t where the label was inferred by refinement (integrated = 0)\n",
             o->method, o->epsabs, o->epsrel, o->tmax, o->contact_gap, title, bo->nx, bo->ny,
             bo->xlo, bo->xhi, bo->ylo, bo->yhi, bo->stride, bo->halo);
    /* The figure, the CSV and the grid land together or not at all. */
    basins_out_struct bw = { p, B, bo, hdr, title };
    const dyn_cli_writers wr = { basins_write_csv, basins_write_grid, basins_draw, &bw };
    int ws = dyn_cli_write_group(c, fig, csv, grid, &wr);
    if (ws != 0)
    {
        status = ws;
        goto done;
    }
    FILE *so = (csv != NULL && !strcmp(csv, "-")) ? stderr : stdout;
    fputs(hdr, so);
    fprintf(so, "labels: falls-left %ld, falls-right %ld, escapes %ld, undecided %ld, failed %ld, in-disc %ld\n",
            B->count[0], B->count[1], B->count[2], B->count[3], B->count[4], B->count[5]);
    fprintf(so, "trajectories integrated: %ld of %ld pixels (%.1f%%), %.2f s, %.0f trajectories/s\n",
            B->ntraj, (long) bo->nx * bo->ny, 100.0 * B->ntraj / ((double) bo->nx * bo->ny),
            B->seconds, B->ntraj / fmax(B->seconds, 1e-9));
    fprintf(so, "largest relative energy drift: %.3e (runs decided early: up to the decision)\n", B->max_drift);
    if (bo->early)
    {
        fprintf(so, "capture annuli (proven in ball arithmetic for E <= %.6g): ", B->early_E_max);
        for (int k = 0; k < 2; k++)
            if (B->early_ok[k])
                fprintf(so, "%s source R(1+gap) <= d <= R + %g; ", k ? "right" : "left", B->early_w[k]);
            else
                fprintf(so, "%s source none; ", k ? "right" : "left");
        fprintf(so, "%ld trajectories decided early\n", B->nearly);
    }
    par_traffic_line(so, pr.remote_runs, "trajectory computed by the others");
    par_runs_report(so, &pr, resume);
    if (fig) fprintf(so, "figure: %s\n", fig);
    if (csv && strcmp(csv, "-")) fprintf(so, "csv: %s\n", csv);
    if (grid) fprintf(so, "grid: %s\n", grid);
    status = 0;
done:
    par_runs_clear(&pr);
    foilx_basins_clear(B);
out:
    foilx_params_free(p);
    return status;
}

/* Under mpirun (FOILX_MPI) every rank parses the same arguments; rank 0
   computes and writes, the others integrate the trajectories it sends. */
int cmd_basins(int argc, char **argv)
{
    par_mpi_start(&argc, &argv);
    int st = basins_main(argc, argv);
    par_mpi_end();
    return st;
}

#include "dyn_reproduce.h"

int reproduce_dyn_basins(reproduce_t r)
{
    const char *a5[] = { "basins", "--n", "400", "--x", "-5:5", "--y", "-4:4", "--no-progress",
                         "--out", "@/fig5.png", "--grid", "@/fig5.bin", NULL };
    const char *a6[] = { "basins", "--a", "1.5", "--init", "aimed", "--V", "1.5", "--n", "300",
                         "--x", "-6:6", "--y", "-6:6", "--no-progress", "--out", "@/fig6.png", NULL };
    int st = reproduce_dyn_figure(r, cmd_basins, "fig5.txt", a5, "fig5.png",
                                  "Fig. 5. Dependence of the attraction of the trajectory to the sources on the "
                                  "initial position (parameters (2.1), m = 1, p(0) = 0). Dark grey: falls onto the left "
                                  "source; light grey: onto the right; red: the contact circles (2.2); black: the separating curve.",
                                  "fig5.csv", "labels and event times per pixel");
    if (st == 0)
        reproduce_add_file(r, "fig5.bin", "the same grid in binary (format in notes/dynamics.md)");
    const char *am[] = { "manifold", "--out", "@/fig5_manifold.png", NULL };
    st |= reproduce_dyn_figure(r, cmd_manifold, "fig5_manifold.txt", am, "fig5_manifold.png",
                               "Fig. 5 with the open question of Section 2 answered (numerical): the separating curve "
                               "by bisection on 27 lines (black) coincides with the turning points (p = 0, magenta) of "
                               "periodic brake orbits: the Lyapunov orbits of the two saddle x centre equilibria "
                               "(orange) and, above the energy of the maximum, brake orbits symmetric in y (blue); "
                               "the certified equilibria (green) lie on it (notes/dynamics.md).",
                               "fig5_manifold.csv", "per line: the boundary, the brake point, their distance, E, period");
    int st2 = reproduce_dyn_figure(r, cmd_basins, "fig6.txt", a6, "fig6.png",
                                  "Fig. 6. Dependence of the attraction of the trajectory to the sources on the "
                                  "initial position for a = 1.5: white escapes to infinity, grey falls onto a source; initial "
                                  "velocity of modulus V = 1.5 aimed at the origin (2.5) (the paper gives no V).",
                                  "fig6.csv", "labels and event times per pixel");
    return st || st2;
}
