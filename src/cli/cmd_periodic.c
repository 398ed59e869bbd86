/* foilx periodic: the Lyapunov family of periodic orbits born at an
   equilibrium of flow type saddle x centre (floating point, dyn_periodic.h):
   members with period, energy, shooting point (%.17g, for a later
   certification), Floquet multipliers and stability; text, JSON, CSV, and
   figures of the orbits in the plane and of the period against the energy. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "commands.h"
#include "dyn_cli.h"
#include "dyn_manifold.h"
#include "dyn_periodic.h"
#include "dyn_valid_periodic.h"
#include "fig.h"
#include "figx_plot.h"
#include "output.h"
#include "poly_equilibria.h"

static const char usage_text[] =
    "Usage: foilx periodic [--eq K] [--members N] [--amplitude A] [--ds S] [--ds-max S]\n"
    "                      [--json] [--csv FILE] [--out FIG] [--out-period FIG] [parameters]\n\n"
    "NUMERICAL (floating point, heuristic): the Lyapunov family of periodic orbits born at\n"
    "the equilibrium K (numbered as by foilx equilibria; default the first of flow type\n"
    "saddle x centre with y >= 0), continued in energy from the linear limit (period\n"
    "2 pi/omega, omega from the certified eigenvalue) by single shooting on the flow and its\n"
    "variational equations with pseudo-arclength continuation. Each member: energy, period,\n"
    "shooting point (17 digits), Floquet multipliers, stability, brake points (p = 0).\n"
    "The family ends at a contact circle, another equilibrium, infinity, a period bound,\n"
    "or where the corrector fails; multiplier crossings of +1/-1 are reported. Where\n"
    "full-period shooting fails the brake orbits are continued by half-period shooting.\n"
    "--out draws the orbits over the contours of U (CSV of the members beside it);\n"
    "--out-period draws the period against the energy.\n\n"
    "--certify --y0 Y [--x0 X] [--kind auto|brake|mirror] [--prec P] [--json] [--csv FILE]:\n"
    "CERTIFIED: a periodic brake orbit through the rest start (x0, Y) of Fig. 5 (Y an exact\n"
    "rational), proven by a Krawczyk test on the reversor equations (dyn_valid_periodic.h):\n"
    "brake, p(tau) = 0, period 2 tau (the Lyapunov orbits); mirror, y(tau) = p_x(tau) = 0,\n"
    "period 4 tau (the orbits symmetric under y -> -y). The guess is floating point: without\n"
    "--x0 the left/right boundary of Fig. 5 on the line (bisected, as foilx manifold, on the\n"
    "--x window) and the brake orbit found by Newton from it; the printed boundary point is\n"
    "compared with the certified turning point. Prints the x0 ball, the period ball, whether\n"
    "it is proven the LEAST period (p != 0 between the turning points; else not decided, with\n"
    "the reason, exit still 0), the energy, the turning points' boxes; --csv writes the tube\n"
    "(every validated step's enclosure). Exit 0 proven, 1 not proven (the reason is printed),\n"
    "2 bad input.\n\n"
    "--certify --E E [--eq K] [--members N] [--x0 X --y0 Y] [--kind ...]: CERTIFIED at the GIVEN\n"
    "energy E (an exact rational): unknowns (x0, y0, tau), the two equations of the kind and\n"
    "U(x0, y0) = E, a 3-D Krawczyk test (two tangent vectors). The guess is floating point\n"
    "(heuristic): the member of the Lyapunov family of equilibrium K (as above, N members) nearest\n"
    "in energy, corrected by Newton at the fixed energy E, at its turning point with the larger\n"
    "y; or --x0 X --y0 Y (then --kind auto decides as on a line). Prints the x0 and y0 balls,\n"
    "the period ball and E exactly. E not above the equilibrium's energy: exit 2; above the\n"
    "energies the family reaches: exit 1 (not proven, with the reason).";

static const cli_opt opts[] = {
    CLI_PARAM_OPTS,
    { "eq", "K", "the equilibrium (1-based, as listed by foilx equilibria)" },
    { "members", "N", "members to compute (default 200, at most 5000)" },
    { "amplitude", "A", "amplitude of the first member in units of R (default 1e-3)" },
    { "ds", "S", "first continuation step (weighted arclength, default 0.02)" },
    { "ds-max", "S", "largest continuation step (default 0.2)" },
    { "epsabs", "TOL", "integrator absolute tolerance (default 1e-13)" },
    { "epsrel", "TOL", "integrator relative tolerance (default 1e-13)" },
    { "stop-at-bifurcation", NULL, "end the family at the first multiplier crossing +1 or -1" },
    { "json", NULL, "print JSON instead of text" },
    { "csv", "FILE", "CSV of the members (- for standard output)" },
    { "out", "FIG", "figure of the orbits in the plane (.png/.svg/.pdf); CSV beside it" },
    { "out-period", "FIG", "figure of the period against the energy" },
    { "certify", NULL, "certified brake orbit through the line --y0 or at the energy --E (see above)" },
    { "y0", "Y", "with --certify: the line y = Y of rest starts (exact rational); with --E: guess of y0" },
    { "E", "E", "with --certify: the energy of the orbit (exact rational; instead of the line --y0)" },
    { "x0", "X", "with --certify: guess of the turning point on the line (default: the Fig. 5 boundary); with --E: guess of x0" },
    { "x", "LO:HI", "with --certify and no --x0: the window scanned for the boundary (default -5:5)" },
    { "kind", "K", "with --certify: auto (default), brake (period 2 tau) or mirror (4 tau)" },
    { "prec", "P", "with --certify: working precision in bits, 64..256 (default 64)" },
    { NULL, NULL, NULL }
};

static double mid(const arb_t x)
{
    return arf_get_d(arb_midref(x), ARF_RND_NEAR);
}

static void write_csv(FILE *fp, const dyn_periodic_family_t F, const char *hdr)
{
    fputs(hdr, fp);
    fprintf(fp, "k,E,T,x,y,px,py,stable,trace,mult_re,mult_im,mult2_re,mult2_im,triv1_re,triv1_im,triv2_re,triv2_im,"
                "det,closure,drift,rest1_x,rest1_y,rest2_x,rest2_y,gap_min,shooting\n");
    for (int k = 0; k < F->n; k++)
    {
        const dyn_periodic_orbit_struct *o = &F->orb[k];
        fprintf(fp, "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                    "%.12g,%.3e,%.3e,%.15g,%.15g,%.15g,%.15g,%.6g,%s\n",
                k, o->E, o->T, o->s[0], o->s[1], o->s[2], o->s[3], o->stable, o->trace, o->mult_re[2], o->mult_im[2],
                o->mult_re[3], o->mult_im[3], o->mult_re[0], o->mult_im[0], o->mult_re[1], o->mult_im[1], o->det,
                o->closure, o->drift, o->rest[0][0], o->rest[0][1], o->rest[1][0], o->rest[1][1], o->gap_min,
                k >= F->brake_from ? "half-period-brake" : "full-period");
    }
}

/* The orbits in the plane: about 12 members, integrated again for drawing. */
static int draw_orbits(const char *path, const model_d_t M, const dyn_periodic_family_t F, const char *title,
                       char *msg, size_t len)
{
    double xlo = F->eq[0], xhi = F->eq[0], ylo = F->eq[1], yhi = F->eq[1];
    for (int k = 0; k < F->n; k++)
    {
        xlo = fmin(xlo, F->orb[k].box[0]); xhi = fmax(xhi, F->orb[k].box[1]);
        ylo = fmin(ylo, F->orb[k].box[2]); yhi = fmax(yhi, F->orb[k].box[3]);
    }
    double w = fmax(xhi - xlo, yhi - ylo), cx = 0.5 * (xlo + xhi), cy = 0.5 * (ylo + yhi);
    w = fmax(w * 1.5, 1.0 * M->R);
    xlo = cx - 0.5 * w; xhi = cx + 0.5 * w; ylo = cy - 0.5 * w; yhi = cy + 0.5 * w;
    fig_t f;
    figx_field_t G;
    if (figx_field_init(G, 200, 200, xlo, xhi, ylo, yhi) != 0)
    {
        snprintf(msg, len, "out of memory");
        return -1;
    }
    figx_field_set_U(G, M);
    if (fig_open(f, path, FIG_COLUMN_WIDTH, FIG_COLUMN_WIDTH + 80, msg, len) != 0)
    {
        figx_field_clear(G);
        return -1;
    }
    PLFLT lev[16];
    int nl = figx_levels_quantile(lev, 16, G, 0.03, 0.97);
    plschr(0, 0.8);
    figx_frame(xlo, xhi, ylo, yhi, 1, 0.2);
    plbox("bcnst", 0, 0, "bcnstv", 0, 0);
    figx_contour(G, lev, nl, 3, 1, 1);
    figx_contact_circles(M, 5, 1, 2, 0);
    dyn_periodic_opts_t so;
    dyn_periodic_opts_init(so);
    int step = F->n > 12 ? F->n / 12 : 1;
    for (int k = 0; k < F->n; k += step)
    {
        enum { NP = 400 };
        PLFLT x[NP + 1], y[NP + 1];
        double s[4];
        memcpy(s, F->orb[k].s, sizeof s);
        x[0] = s[0]; y[0] = s[1];
        int ok = 1;
        for (int i = 1; i <= NP && ok; i++)
        {
            ok = dyn_periodic_d_flow(s, NULL, NULL, M, s, F->orb[k].T / NP, so) == 0;
            x[i] = s[0]; y[i] = s[1];
        }
        if (ok)
        {
            plcol0(6);
            plline(NP + 1, x, y);
        }
    }
    figx_points(1, &F->eq[0], &F->eq[1], 7, 1.0);
    plcol0(1);
    pllab("x#dc#u [L]", "y#dc#u [L]", "");
    plmtex("t", 1.0, 0.5, 0.5, title);
    const char *text[4] = { "periodic orbits (numerical, every few members)", "equilibrium (saddle x centre)",
                            "contact circles (2.2)", "contours of U" };
    const char kind[4] = { 'l', 's', 'l', 'l' };
    const int col[4] = { 6, 7, 5, 3 };
    figx_legend_below(4, text, kind, col, NULL, 1);
    figx_field_clear(G);
    return figx_close(f, path, msg, len);
}

static int draw_period(const char *path, const dyn_periodic_family_t F, const char *title, char *msg, size_t len)
{
    fig_t f;
    double elo = F->U0, ehi = F->U0, tlo = F->T0, thi = F->T0;
    for (int k = 0; k < F->n; k++)
    {
        elo = fmin(elo, F->orb[k].E); ehi = fmax(ehi, F->orb[k].E);
        tlo = fmin(tlo, F->orb[k].T); thi = fmax(thi, F->orb[k].T);
    }
    double pe = 0.05 * (ehi - elo) + 1e-12, pt = 0.08 * (thi - tlo) + 1e-9;
    if (fig_open(f, path, FIG_COLUMN_WIDTH, (int) (0.75 * FIG_COLUMN_WIDTH), msg, len) != 0)
        return -1;
    plschr(0, 0.8);
    plenv(elo - pe, ehi + pe, tlo - pt, thi + pt, 0, 0);
    pllab("energy E", "period T", "");
    plmtex("t", 1.0, 0.5, 0.5, title);
    PLFLT *e = malloc((F->n + 1) * sizeof(PLFLT)), *t = malloc((F->n + 1) * sizeof(PLFLT));
    if (e != NULL && t != NULL)
    {
        e[0] = F->U0; t[0] = F->T0;
        for (int k = 0; k < F->n; k++)
        {
            e[k + 1] = F->orb[k].E;
            t[k + 1] = F->orb[k].T;
        }
        plcol0(6);
        plline(F->n + 1, e, t);
    }
    free(e);
    free(t);
    double e0 = F->U0, t0 = F->T0;
    figx_points(1, &e0, &t0, 7, 1.0);
    const char *text[2] = { "members (numerical)", "2 pi/omega at the equilibrium (certified omega)" };
    const char kind[2] = { 'l', 's' };
    const int col[2] = { 6, 7 };
    figx_legend(2, text, kind, col, NULL, PL_POSITION_TOP | PL_POSITION_LEFT);
    return figx_close(f, path, msg, len);
}

static void print_json(FILE *fp, const cli_t c, const foilx_params_t p, const dyn_periodic_family_t F, int K,
                       const char *omega_ball)
{
    fprintf(fp, "{\"command\": \"periodic\", \"numerical\": true, \"certified\": false,\n  \"parameters\": {\"a\": ");
    foilx_json_string(fp, cli_param_text(c, p, "a"));
    fprintf(fp, ", \"q1\": ");
    foilx_json_string(fp, cli_param_text(c, p, "q1"));
    fprintf(fp, ", \"q2\": ");
    foilx_json_string(fp, cli_param_text(c, p, "q2"));
    fprintf(fp, ", \"R\": ");
    foilx_json_string(fp, cli_param_text(c, p, "R"));
    fprintf(fp, ", \"rho\": ");
    foilx_json_string(fp, cli_param_text(c, p, "rho"));
    fprintf(fp, ", \"m\": ");
    foilx_json_string(fp, cli_param_text(c, p, "m"));
    fprintf(fp, "},\n  \"equilibrium\": {\"index\": %d, \"x\": %.17g, \"y\": %.17g, \"U\": %.17g, \"omega\": \"%s\", "
                "\"T0\": %.17g},\n", K, F->eq[0], F->eq[1], F->U0, omega_ball, F->T0);
    fprintf(fp, "  \"end\": \"%s\", \"end_reason\": ", dyn_periodic_end_name(F->end));
    foilx_json_string(fp, F->end_reason);
    fprintf(fp, ", \"folds\": %d, \"seconds\": %.3f,\n  \"bifurcations\": [", F->nfolds, F->seconds);
    for (int i = 0; i < F->nbif; i++)
        fprintf(fp, "%s{\"member\": %d, \"multiplier\": %d, \"E\": %.12g}", i ? ", " : "", F->bif[i].member,
                F->bif[i].multiplier, F->bif[i].E);
    fprintf(fp, "],\n  \"members\": [\n");
    for (int k = 0; k < F->n; k++)
    {
        const dyn_periodic_orbit_struct *o = &F->orb[k];
        fprintf(fp, "    {\"k\": %d, \"E\": %.17g, \"T\": %.17g, \"point\": [%.17g, %.17g, %.17g, %.17g], "
                    "\"stable\": %s, \"trace\": %.12g, \"multipliers\": [[%.12g, %.12g], [%.12g, %.12g], [%.12g, %.12g], "
                    "[%.12g, %.12g]], \"det\": %.12g, \"closure\": %.3e, \"drift\": %.3e, \"shooting\": \"%s\", \"brake_points\": [",
                k, o->E, o->T, o->s[0], o->s[1], o->s[2], o->s[3], o->stable ? "true" : "false", o->trace,
                o->mult_re[0], o->mult_im[0], o->mult_re[1], o->mult_im[1], o->mult_re[2], o->mult_im[2],
                o->mult_re[3], o->mult_im[3], o->det, o->closure, o->drift,
                k >= F->brake_from ? "half-period-brake" : "full-period");
        for (int j = 0; j < o->nrest; j++)
            fprintf(fp, "%s[%.15g, %.15g]", j ? ", " : "", o->rest[j][0], o->rest[j][1]);
        fprintf(fp, "]}%s\n", k + 1 < F->n ? "," : "");
    }
    fprintf(fp, "  ]}\n");
}

/* The equilibrium K (1-based; 0: the first saddle x centre with y >= 0):
   its index, or -1 with the message printed and *status set (2 bad --eq,
   1 none). */
static int pick_equilibrium(cli_t c, const poly_equilibria_t eq, long K, int *status)
{
    int k = -1;
    if (K > 0)
    {
        if (K > eq->n)
        {
            cli_error(c, "--eq %ld: there are %ld equilibria", K, (long) eq->n);
            *status = 2;
            return -1;
        }
        k = (int) K - 1;
        if (eq->eq[k].phase_type != PHASE_SADDLE_CENTER)
        {
            cli_error(c, "--eq %ld: equilibrium %ld is of flow type %s, not saddle-center (no centre direction)", K, K,
                      poly_phase_type_name(eq->eq[k].phase_type));
            *status = 2;
            return -1;
        }
    }
    else
        for (slong i = 0; i < eq->n && k < 0; i++)
            if (eq->eq[i].phase_type == PHASE_SADDLE_CENTER && mid(eq->eq[i].y) >= 0)
                k = (int) i;
    if (k < 0)
    {
        cli_error(c, "no equilibrium of flow type saddle-center%s for these parameters", K > 0 ? "" : " with y >= 0");
        *status = 1;
    }
    return k;
}

/* dyn_periodic_family_compute's inputs for equilibrium k: its position, Hess U,
   omega (the certified midpoint) and the other equilibria (returns their number). */
static int family_inputs(double *ex, double *ey, double *hess, double *omega, double *others, const model_d_t M,
                         const poly_equilibria_t eq, int k)
{
    int no = 0;
    *ex = mid(eq->eq[k].x);
    *ey = mid(eq->eq[k].y);
    for (slong i = 0; i < eq->n && no < 32; i++)
        if (i != k)
        {
            others[2 * no] = mid(eq->eq[i].x);
            others[2 * no + 1] = mid(eq->eq[i].y);
            no++;
        }
    model_d_eval(NULL, NULL, hess, M, *ex, *ey);
    /* the centre direction: the lambda that is imaginary */
    int li = arb_is_zero(acb_realref(eq->eq[k].lambda[1])) ? 1 : 0;
    *omega = mid(acb_imagref(eq->eq[k].lambda[li]));
    return no;
}

/* dyn_cli_write_group's writers: the CSV, the orbits and the period figures */
typedef struct
{
    const model_d_struct *M;
    const dyn_periodic_family_struct *F;
    const char *hdr, *title, *fig, *figT;
}
periodic_out_struct;

static void periodic_write_csv(FILE *fp, void *data)
{
    periodic_out_struct *w = data;
    write_csv(fp, w->F, w->hdr);
}

static int periodic_draw(const char *path, void *data, char *msg, size_t len)
{
    periodic_out_struct *w = data;
    (void) path;
    if (w->fig != NULL && draw_orbits(w->fig, w->M, w->F, w->title, msg, len) != 0)
        return -1;
    return w->figT != NULL ? draw_period(w->figT, w->F, w->title, msg, len) : 0;
}


/* ---- foilx periodic --certify ------------------------------------------ */

/* the tube: every validated step's times and enclosure (6 balls a step) */
typedef struct
{
    arb_ptr v;
    long n, cap;
    double rad_end, rad_step;   /* largest radius of the state boxes at the step ends / of the step enclosures */
}
tube_struct;

static int tube_obs(void *arg, const arb_t t0, const arb_t t1, arb_srcptr B, arb_srcptr s1)
{
    tube_struct *T = arg;
    for (int i = 0; i < 4; i++)
    {
        T->rad_end = fmax(T->rad_end, mag_get_d(arb_radref(s1 + i)));
        T->rad_step = fmax(T->rad_step, mag_get_d(arb_radref(B + i)));
    }
    if (T->n == T->cap)
    {
        long nc = T->cap ? 2 * T->cap : 1024;
        arb_ptr nv = _arb_vec_init(6 * nc);
        for (long i = 0; i < 6 * T->n; i++)
            arb_swap(nv + i, T->v + i);
        if (T->v)
            _arb_vec_clear(T->v, 6 * T->cap);
        T->v = nv;
        T->cap = nc;
    }
    arb_ptr r = T->v + 6 * T->n++;
    arb_set(r + 0, t0);
    arb_set(r + 1, t1);
    for (int i = 0; i < 4; i++)
        arb_set(r + 2 + i, B + i);
    return 0;
}

static slong ball_digits = 17;   /* digits of printed midpoints (more at higher --prec) */

/* "mid +/- rad" (text), "\"name\": \"mid\", \"name_radius\": \"rad\"" (json), or "mid,rad" (csv) */
static void put_ball(FILE *fp, const char *name, const arb_t x, int style)
{
    char *m = NULL, *r = NULL;
    foilx_arb_get_strs(&m, &r, x, ball_digits);
    if (style == 1)
        fprintf(fp, "\"%s\": \"%s\", \"%s_radius\": \"%s\"", name, m, name, r);
    else if (style == 2)
        fprintf(fp, "%s,%s", m, r);
    else
        fprintf(fp, "%s = %s +/- %s", name, m, r);
    flint_free(m);
    flint_free(r);
}

typedef struct
{
    const tube_struct *T;
    const char *hdr;
}
tube_out_struct;

static void tube_write_csv(FILE *fp, void *data)
{
    const tube_out_struct *w = data;
    fputs(w->hdr, fp);
    fprintf(fp, "# the solutions from every start of the x0 ball (times the y0 ball at a given energy) over [t0, t1] lie in the box (x, y, px, py);\n"
                "# the union covers the first half (brake) or quarter (mirror) of the orbit, the rest is its mirror image\n");
    fprintf(fp, "step,t0,t1,x,x_rad,y,y_rad,px,px_rad,py,py_rad\n");
    for (long k = 0; k < w->T->n; k++)
    {
        arb_srcptr r = w->T->v + 6 * k;
        char *a = foilx_arb_mid_str(r + 0, 30), *b = foilx_arb_mid_str(r + 1, 30);
        fprintf(fp, "%ld,%s,%s", k, a, b);   /* exact dyadic times, shown rounded */
        flint_free(a);
        flint_free(b);
        for (int i = 0; i < 4; i++)
        {
            fputc(',', fp);
            put_ball(fp, "", r + 2 + i, 2);
        }
        fputc('\n', fp);
    }
}

static int certify_run(cli_t c, const foilx_params_t p)
{
    fmpq_t qy, qE;
    arb_t y0, Eb;
    double yd = 0, xg = 0, tg = 0, w[2] = { -5, 5 }, Ed = 0;
    long prec, K = 0, members = 200;
    const int emode = cli_has(c, "E");
    int fam = 0, fam_k = -1, fam_member = -1;   /* the guess from the Lyapunov family (E mode) */
    double fam_E = 0;   /* the nearest member's energy (floating point) */
    const char *kind_s;
    int status = 2, json = cli_has(c, "json");
    tube_struct tube = { NULL, 0, 0, 0, 0 };
    dyn_valid_periodic_result_t res;
    dyn_manifold_point_struct pt;
    memset(&pt, 0, sizeof pt);
    fmpq_init(qy);
    fmpq_init(qE);
    arb_init(y0);
    arb_init(Eb);
    dyn_valid_periodic_result_init(res);
    poly_equilibria_t eq;
    poly_equilibria_init(eq);
    dyn_periodic_family_t F;
    dyn_periodic_family_init(F);
    if (cli_has(c, "out") || cli_has(c, "out-period"))
    {
        cli_error(c, "--out and --out-period are not available with --certify (use --csv for the tube)");
        goto out;
    }
    if (!emode && !cli_has(c, "y0"))
    {
        cli_error(c, "--certify needs --y0 (the line of rest starts) or --E (the energy)");
        goto out;
    }
    if (emode && cli_has(c, "x0") != cli_has(c, "y0"))
    {
        cli_error(c, "--certify --E: the guess needs both --x0 and --y0 (or neither: the Lyapunov family)");
        goto out;
    }
    if (emode ? (!cli_rational(qE, c, "E", NULL) || !cli_q_double(&Ed, c, "E", cli_str(c, "E", ""), qE)
                 || (cli_has(c, "y0") && !dyn_cli_number(&yd, c, "y0", NULL)) || !cli_long(&K, c, "eq", 0, 0, 1000)
                 || !cli_long(&members, c, "members", 200, 1, 5000))
              : (!cli_rational(qy, c, "y0", NULL) || !cli_q_double(&yd, c, "y0", cli_str(c, "y0", ""), qy)))
        goto out;
    if ((cli_has(c, "x0") && !dyn_cli_number(&xg, c, "x0", NULL)) || !cli_range_d(w, w + 1, c, "x", "-5:5")
        || !cli_choice(&kind_s, c, "kind", "auto", "auto|brake|mirror") || !cli_long(&prec, c, "prec", 64, 64, 256))
        goto out;
    fam = emode && !cli_has(c, "x0");
    if (fam && !strcmp(kind_s, "mirror"))
    {
        cli_error(c, "--kind mirror with --E needs a guess --x0 --y0 (the Lyapunov family gives brake orbits)");
        goto out;
    }
    const char *csv = cli_has(c, "csv") ? cli_str(c, "csv", NULL) : NULL;
    if (csv != NULL && strcmp(csv, "-"))
    {
        const char *paths[1] = { csv };
        const char *what[1] = { "--csv" };
        if (!cli_outputs(c, 1, paths, what))
            goto out;
    }
    arb_set_fmpq(y0, qy, 2 * prec + 64);
    arb_set_fmpq(Eb, qE, 2 * prec + 64);
    model_d_t M;
    model_d_init(M, p);
    dyn_periodic_opts_t po;
    dyn_periodic_opts_init(po);
    double t0 = foilx_wall_seconds();
    const char *guess_fail = NULL;
    double res_f = 0, x = xg, t = 0;
    int kind = !strcmp(kind_s, "brake") ? 1 : (!strcmp(kind_s, "mirror") ? 2 : 0), have_bd = 0;
    if (fam)
    {
        /* the guess (heuristic): the member of the floating-point Lyapunov family nearest in energy, then
           Newton at the fixed energy E; its turning point with the larger y */
        poly_equilibria_opts_t eo;
        poly_equilibria_opts_init(eo);
        poly_equilibria_solve(eq, p, eo);
        status = 1;
        if (!eq->count_certified)
        {
            cli_error(c, "the equilibria are not certified (%s): no family for the guess", eq->reason);
            goto out;
        }
        status = 2;
        fam_k = pick_equilibrium(c, eq, K, &status);
        if (fam_k < 0)
            goto out;
        model_arb_t Ma;
        arb_t U0;
        model_arb_init(Ma, p, 128);
        arb_init(U0);
        model_arb_eval(U0, NULL, NULL, Ma, eq->eq[fam_k].x, eq->eq[fam_k].y, 128);
        int above = arb_gt(Eb, U0);
        char *um = NULL, *ur = NULL;
        foilx_arb_get_strs(&um, &ur, U0, 17);
        if (!above)
            cli_error(c, "--E %s: not above the energy U = %s +/- %s of equilibrium %d (its Lyapunov family has E > U)",
                      cli_str(c, "E", ""), um, ur, fam_k + 1);
        flint_free(um);
        flint_free(ur);
        arb_clear(U0);
        model_arb_clear(Ma);
        if (!above)
            goto out;
        status = 1;
        double ex, ey, hess[3], others[64], omega;
        int no = family_inputs(&ex, &ey, hess, &omega, others, M, eq, fam_k);
        dyn_periodic_family_opts_t fo;
        dyn_periodic_family_opts_init(fo);
        fo->members = (int) members;
        kind = 1;
        if (dyn_periodic_family_compute(F, M, ex, ey, hess, omega, others, no, fo) != 0)
            guess_fail = "the floating-point Lyapunov family did not start: no guess";
        else
        {
            double emax = -INFINITY, best = INFINITY;
            for (int j = 0; j < F->n; j++)
            {
                emax = fmax(emax, F->orb[j].E);
                if (fabs(F->orb[j].E - Ed) < best)
                {
                    best = fabs(F->orb[j].E - Ed);
                    fam_member = j;
                }
            }
            fam_E = F->orb[fam_member].E;
            dyn_periodic_orbit_t ob;
            if (Ed > emax && F->end == DYN_PERIODIC_END_MEMBERS)
                guess_fail = "--E is above the energies of the computed members of the Lyapunov family (raise --members)";
            else if (Ed > emax + 1e-3 * fabs(emax))
                guess_fail = "--E is above the energies where the floating-point Lyapunov family is known (it ends there)";
            else if (dyn_periodic_d_correct(ob, M, F->orb[fam_member].s, F->orb[fam_member].T, Ed, NULL, po) != 0
                     || ob->nrest < 1)
                guess_fail = "the floating-point Newton at fixed energy did not converge from the nearest member: no guess";
            else
            {
                int j = ob->nrest > 1 && ob->rest[1][1] > ob->rest[0][1] ? 1 : 0;
                x = ob->rest[j][0];
                yd = ob->rest[j][1];
                t = 0.5 * ob->T;
                res_f = ob->closure;
            }
        }
    }
    ball_digits = prec > 64 ? (slong) (prec * 0.30103) - 2 : 17;
    status = 1;
    /* the floating-point guess (heuristic; the proof does not depend on it) */
    if (!fam && !cli_has(c, "x0"))
    {
        dyn_opts_t io;
        dyn_opts_init(io);
        io->tmax = 400;
        if (dyn_manifold_fig5_line(&pt, M, yd, w[0], w[1], 200, 1e-10, io, po) != 0)
            guess_fail = "no left/right boundary found on the line in the --x window: no guess";
        else
        {
            have_bd = 1;
            xg = pt.x_boundary;
        }
    }
    double tn = 0, pm = 1;
    if (!fam && guess_fail == NULL && dyn_periodic_d_next_rest(&tn, &pm, M, xg, yd, 1.0, 400, po) != 0)
        guess_fail = "the rest start has no minimum of |p| before t = 400 (no return to rest, e.g. an equilibrium or a fall): no guess";
    /* the manifold's rule: p returns to ~0 -> brake, else the first minimum is the axis crossing */
    int found = 0;
    if (fam || guess_fail != NULL)
        found = 1;   /* nothing to refine */
    else if (kind != 2 && (kind == 1 || pm < 1e-2))
    {
        t = tn;
        found = dyn_periodic_d_brake_on_line(&x, &t, &res_f, M, yd, po) == 0;
        if (found)
            kind = 1;
    }
    if (!found && kind != 1)
    {
        x = xg;
        t = pm < 1e-2 ? 0.5 * tn : tn;
        found = dyn_periodic_d_brake_mirror_on_line(&x, &t, &res_f, M, yd, po) == 0;
        if (found)
            kind = 2;
    }
    if (!found)
    {
        x = xg;
        t = kind == 2 ? (pm < 1e-2 ? 0.5 * tn : tn) : tn;   /* Newton failed: try the raw guess */
        if (kind == 0)
            kind = pm < 1e-2 ? 1 : 2;
    }
    tg = t;
    dyn_valid_periodic_opts_t o;
    dyn_valid_periodic_opts_init(o);
    o->v.prec = prec;
    if (prec > 64)
    {
        o->v.order = 20 + (prec - 64) / 6;
        o->v.step_tol = ldexp(1.0, -(int) (0.73 * prec));
    }
    dyn_valid_periodic_kind vk = kind == 2 ? DYN_VALID_BRAKE_MIRROR : DYN_VALID_BRAKE;
    int proven = 0;
    if (guess_fail != NULL)
        res->reason = guess_fail;
    else if (emode)
        proven = dyn_valid_periodic_prove_energy(res, p, Eb, x, yd, tg, vk, o, tube_obs, &tube);
    else
        proven = dyn_valid_periodic_prove(res, p, y0, x, tg, vk, o, tube_obs, &tube);
    double secs = foilx_wall_seconds() - t0;
    char hdr[1024];
    snprintf(hdr, sizeof hdr,
             "# foilx periodic --certify: %s; %s Krawczyk on the reversor equations%s, validated Lohner integration of the\n"
             "# state and %s (order %ld, %ld bits); a=%s q1=%s q2=%s R=%s rho=%s m=%s, %s = %s (exact)\n",
             proven ? "CERTIFIED" : "NOT PROVEN", emode ? "3-D" : "2-D", emode ? " and U(x0, y0) = E" : "",
             emode ? "two tangent vectors" : "one tangent vector", (long) o->v.order, prec, p->a_text, p->q1_text,
             p->q2_text, p->R_text, p->rho_text, p->m_text, emode ? "energy E" : "line y0",
             cli_str(c, emode ? "E" : "y0", ""));
    char gsrc[256];
    if (fam && fam_member >= 0)
        snprintf(gsrc, sizeof gsrc, "Lyapunov family of equilibrium %d, member %d (E = %.17g), Newton at fixed E", fam_k + 1,
                 fam_member, fam_E);
    else
        snprintf(gsrc, sizeof gsrc, "%s", cli_has(c, "x0") ? "--x0/--y0, Newton on the line" : "Fig. 5 boundary, Newton on the line");
    if (proven && csv != NULL)
    {
        tube_out_struct tw = { &tube, hdr };
        const dyn_cli_writers wr = { tube_write_csv, NULL, NULL, &tw };
        int ws = dyn_cli_write_group(c, NULL, csv, NULL, &wr);
        if (ws != 0)
        {
            status = ws;
            goto out;
        }
    }
    FILE *fp = (csv != NULL && !strcmp(csv, "-")) ? stderr : stdout;
    const char *kn = dyn_valid_periodic_kind_name(vk);
    /* the boundary point (floating point bisection) against the certified turning point */
    arb_t bd, dist;
    arb_init(bd);
    arb_init(dist);
    int bd_in = 0;
    if (have_bd && proven)
    {
        arb_set_d(bd, pt.x_boundary);
        mag_set_d(arb_radref(bd), 0.5 * pt.bracket);
        bd_in = arb_overlaps(bd, res->x0);
        arb_sub(dist, bd, res->x0, 128);
        arb_abs(dist, dist);
    }
    if (json)
    {
        fprintf(fp, "{\"command\": \"periodic --certify\", \"certified\": %s, \"kind\": \"%s\", \"reason\": ",
                proven ? "true" : "false", kn);
        if (res->reason)
            foilx_json_string(fp, res->reason);
        else
            fprintf(fp, "null");
        fprintf(fp, ",\n  \"parameters\": {\"a\": \"%s\", \"q1\": \"%s\", \"q2\": \"%s\", \"R\": \"%s\", "
                    "\"rho\": \"%s\", \"m\": \"%s\"}, \"y0\": ", p->a_text, p->q1_text, p->q2_text, p->R_text,
                p->rho_text, p->m_text);
        if (emode)
        {
            fprintf(fp, "null, \"mode\": \"energy\", \"E\": ");
            foilx_json_string(fp, cli_str(c, "E", ""));
        }
        else
        {
            foilx_json_string(fp, cli_str(c, "y0", ""));
            fprintf(fp, ", \"mode\": \"line\"");
        }
        fprintf(fp, ", \"guess\": {\"heuristic\": true, \"source\": ");
        foilx_json_string(fp, gsrc);
        fprintf(fp, ", \"x0\": %.17g, \"y0\": %.17g, \"tau\": %.17g, \"float_residual\": %.3e},\n  ", x, yd, tg, res_f);
        if (proven)
        {
            put_ball(fp, "x0", res->x0, 1);
            fprintf(fp, ", ");
            put_ball(fp, "tau", res->tau, 1);
            fprintf(fp, ", ");
            put_ball(fp, "period", res->T, 1);
            fprintf(fp, ", \"least_period\": %s, \"least_reason\": ", res->least ? "true" : "false");
            if (res->least_reason)
                foilx_json_string(fp, res->least_reason);
            else
                fprintf(fp, "null");
            fprintf(fp, ", ");
            if (emode)
            {
                put_ball(fp, "y0_ball", res->y0, 1);
                fprintf(fp, ", \"energy\": ");
                foilx_json_string(fp, cli_str(c, "E", ""));
                fprintf(fp, ", \"energy_radius\": \"0\"");
            }
            else
                put_ball(fp, "energy", res->E, 1);
            fprintf(fp, ",\n  \"start_box\": {");
            put_ball(fp, "x", res->x0, 1);
            fprintf(fp, ", ");
            put_ball(fp, "y", res->y0, 1);
            fprintf(fp, ", \"px\": \"0\", \"py\": \"0\"},\n  \"%s\": {", vk == DYN_VALID_BRAKE ? "turning_point_2" : "axis_crossing");
            static const char *sn[4] = { "x", "y", "px", "py" };
            for (int i = 0; i < 4; i++)
            {
                put_ball(fp, sn[i], res->ret + i, 1);
                fprintf(fp, i < 3 ? ", " : "},\n  ");
            }
            if (have_bd)
            {
                fprintf(fp, "\"boundary\": {\"x\": %.17g, \"bracket\": %.3e, \"contains_turning_point\": %s, ", pt.x_boundary,
                        pt.bracket, bd_in ? "true" : "false");
                put_ball(fp, "distance", dist, 1);
                fprintf(fp, "},\n  ");
            }
            fprintf(fp, "\"krawczyk_radius\": %.3e, \"tube_steps\": %ld, \"tube_step_radius\": %.3e, "
                        "\"tube_end_radius\": %.3e, ", res->r, tube.n, tube.rad_step, tube.rad_end);
        }
        fprintf(fp, "\"steps\": %ld, \"prec\": %ld, \"order\": %ld, \"seconds\": %.3f}\n", res->nsteps, prec,
                (long) o->v.order, secs);
    }
    else
    {
        fputs(hdr, fp);
        if (emode)
            fprintf(fp, "guess (floating point, heuristic: %s): x0 = %.17g, y0 = %.17g, %s = %.17g (residual %.3e)\n",
                    gsrc, x, yd, vk == DYN_VALID_BRAKE ? "half period" : "quarter period", tg, res_f);
        else
            fprintf(fp, "guess (floating point): x0 = %.17g, %s = %.17g (Newton residual %.3e)\n", x,
                    vk == DYN_VALID_BRAKE ? "half period" : "quarter period", tg, res_f);
        if (!proven)
            fprintf(fp, "NOT PROVEN: %s\n", res->reason ? res->reason : "?");
        else
        {
            fprintf(fp, "proven: a unique %s orbit with the rest start (x0, y0) for %s in the box below, period %s\n",
                    kn, emode ? "(x0, y0, tau) of energy E" : "x0", vk == DYN_VALID_BRAKE ? "2 tau (p = 0 at t = 0 and tau)"
                                                                    : "4 tau (y = p_x = 0 at tau, symmetric under y -> -y)");
            fprintf(fp, "  ");
            put_ball(fp, "x0", res->x0, 0);
            fprintf(fp, "\n  ");
            if (emode)
            {
                put_ball(fp, "y0", res->y0, 0);
                fprintf(fp, "\n  ");
            }
            put_ball(fp, "tau", res->tau, 0);
            fprintf(fp, "\n  ");
            put_ball(fp, "period", res->T, 0);
            if (res->least)
                fprintf(fp, "\nleast period: proven (p != 0 on (0, tau%s: mean value form on (0, %.6g], step enclosures to %.6g%s)\n  ",
                        vk == DYN_VALID_BRAKE ? ")" : "]", res->least_t0, res->least_t1,
                        vk == DYN_VALID_BRAKE ? ", mean value form to tau" : "");
            else
                fprintf(fp, "\nleast period: NOT DECIDED (%s)\n  ", res->least_reason ? res->least_reason : "?");
            if (emode)
                fprintf(fp, "energy = %s (exact, given)", cli_str(c, "E", ""));
            else
                put_ball(fp, "energy", res->E, 0);
            fprintf(fp, "\n%s\n", vk == DYN_VALID_BRAKE ? "turning points: (x0, y0) and, at tau, the state box"
                                                      : "turning points: (x0, +-y0); at tau, the axis crossing, state box");
            static const char *sn[4] = { "x", "y", "px", "py" };
            for (int i = 0; i < 4; i++)
            {
                fprintf(fp, "  ");
                put_ball(fp, sn[i], res->ret + i, 0);
                fprintf(fp, "\n");
            }
            if (have_bd)
            {
                fprintf(fp, "Fig. 5 boundary on the line (floating point bisection): x = %.17g, bracket %.3e; ", pt.x_boundary,
                        pt.bracket);
                char *m = NULL, *r = NULL;
                foilx_arb_get_strs(&m, &r, dist, 3);
                fprintf(fp, "%s the certified x0 (distance %s +/- %s)\n", bd_in ? "the bracket contains" : "the bracket misses",
                        m, r);
                flint_free(m);
                flint_free(r);
            }
            fprintf(fp, "Krawczyk box radius (relative) %.3e; tube: %ld step enclosures (largest radius %.3e: the motion\n"
                        "  within a step), state boxes at the step ends of radius <= %.3e\n", res->r, tube.n, tube.rad_step,
                    tube.rad_end);
        }
        fprintf(fp, "steps: %ld validated, %.3f s\n", res->nsteps, secs);
        if (proven && csv && strcmp(csv, "-"))
            fprintf(fp, "csv: %s\n", csv);
    }
    arb_clear(bd);
    arb_clear(dist);
    status = proven ? 0 : 1;
out:
    if (tube.v)
        _arb_vec_clear(tube.v, 6 * tube.cap);
    dyn_valid_periodic_result_clear(res);
    dyn_periodic_family_clear(F);
    poly_equilibria_clear(eq);
    arb_clear(y0);
    arb_clear(Eb);
    fmpq_clear(qy);
    fmpq_clear(qE);
    return status;
}

int cmd_periodic(int argc, char **argv)
{
    cli_t c;
    foilx_params_t p;
    long K, members;
    int st = cli_parse(c, "periodic", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    foilx_params_init(p);
    if (cli_has(c, "certify"))
    {
        status = cli_params(p, c) ? certify_run(c, p) : 2;
        foilx_params_clear(p);
        return status;
    }
    dyn_periodic_family_opts_t fo;
    dyn_periodic_family_opts_init(fo);
    poly_equilibria_t eq;
    poly_equilibria_init(eq);
    dyn_periodic_family_t F;
    dyn_periodic_family_init(F);
    if (!cli_params(p, c) || !cli_long(&K, c, "eq", 0, 0, 1000) || !cli_long(&members, c, "members", 200, 1, 5000)
        || !dyn_cli_number(&fo->amplitude, c, "amplitude", "1e-3") || !dyn_cli_number(&fo->ds, c, "ds", "0.02")
        || !dyn_cli_number(&fo->ds_max, c, "ds-max", "0.2") || !dyn_cli_number(&fo->shoot.epsabs, c, "epsabs", "1e-13")
        || !dyn_cli_number(&fo->shoot.epsrel, c, "epsrel", "1e-13"))
        goto out;
    fo->members = (int) members;
    fo->stop_at_bifurcation = cli_has(c, "stop-at-bifurcation");
    if (fo->ds > fo->ds_max)
        fo->ds = fo->ds_max;
    char msg[512];
    if (!dyn_periodic_family_opts_validate(fo, msg, sizeof msg))
    {
        cli_error(c, "%s", msg);
        goto out;
    }
    const char *fig, *figT = cli_str(c, "out-period", NULL);
    char csvbuf[4096];
    if (!dyn_cli_figure(&fig, c, 0))
        goto out;
    if (figT != NULL && fig_device_for_path(figT) == NULL)
    {
        cli_error(c, "--out-period %s: the extension must be .png, .svg or .pdf", cli_show(figT));
        goto out;
    }
    const char *csv = dyn_cli_csv(csvbuf, sizeof csvbuf, c, fig);
    {
        const char *paths[3] = { fig, csv, figT };
        const char *what[3] = { "--out", cli_has(c, "csv") ? "--csv" : "the CSV beside --out", "--out-period" };
        if (!cli_outputs(c, 3, paths, what))
            goto out;
    }
    poly_equilibria_opts_t eo;
    poly_equilibria_opts_init(eo);
    status = 1;
    poly_equilibria_solve(eq, p, eo);
    if (!eq->count_certified)
    {
        cli_error(c, "the equilibria are not certified (%s): no family started", eq->reason);
        goto out;
    }
    int k = pick_equilibrium(c, eq, K, &status);
    if (k < 0)
        goto out;
    model_d_t M;
    model_d_init(M, p);
    double ex, ey, hess[3], others[64], omega;
    int no = family_inputs(&ex, &ey, hess, &omega, others, M, eq, k);
    char omega_ball[128];
    {
        char *m = NULL, *r = NULL;
        arb_t om;
        arb_init(om);
        arb_set(om, acb_imagref(eq->eq[k].lambda[arb_is_zero(acb_realref(eq->eq[k].lambda[1])) ? 1 : 0]));
        foilx_arb_get_strs(&m, &r, om, 17);
        arb_clear(om);
        snprintf(omega_ball, sizeof omega_ball, "%s +/- %s", m ? m : "?", r ? r : "?");
        flint_free(m);
        flint_free(r);
    }
    if (dyn_periodic_family_compute(F, M, ex, ey, hess, omega, others, no, fo) != 0)
    {
        cli_error(c, "%s", F->end_reason);
        goto out;
    }
    char title[512], hdr[2048];
    snprintf(title, sizeof title, "a=%s q1=%s q2=%s R=%s rho=%s m=%s; Lyapunov family of equilibrium %d (numerical)",
             cli_param_text(c, p, "a"), cli_param_text(c, p, "q1"), cli_param_text(c, p, "q2"), cli_param_text(c, p, "R"),
             cli_param_text(c, p, "rho"), cli_param_text(c, p, "m"), k + 1);
    snprintf(hdr, sizeof hdr,
             "# foilx periodic: NUMERICAL (floating point, not certified): single shooting, GSL rk8pd epsabs %g epsrel %g,\n"
             "# pseudo-arclength continuation; %s\n"
             "# born at equilibrium %d (%.17g, %.17g), saddle x centre, omega = %s (certified), T0 = 2 pi/omega = %.17g\n",
             fo->shoot.epsabs, fo->shoot.epsrel, title, k + 1, ex, ey, omega_ball, F->T0);
    periodic_out_struct pw = { M, F, hdr, title, fig, figT };
    const dyn_cli_writers wr = { periodic_write_csv, NULL, periodic_draw, &pw };
    int ws = dyn_cli_write_group(c, fig ? fig : figT, csv, NULL, &wr);
    if (ws != 0)
    {
        status = ws;
        goto out;
    }
    FILE *so = (csv != NULL && !strcmp(csv, "-")) ? stderr : stdout;
    if (cli_has(c, "json"))
        print_json(so, c, p, F, k + 1, omega_ball);
    else
    {
        fputs(hdr, so);
        fprintf(so, "%5s %22s %22s %6s %14s %s\n", "k", "E", "T", "stable", "|multiplier|", "shooting point (x, y, px, py)");
        for (int i = 0; i < F->n; i++)
        {
            const dyn_periodic_orbit_struct *o = &F->orb[i];
            fprintf(so, "%5d %22.17g %22.17g %6s %14.6e %.17g %.17g %.17g %.17g\n", i, o->E, o->T, o->stable ? "yes" : "no",
                    hypot(o->mult_re[2], o->mult_im[2]), o->s[0], o->s[1], o->s[2], o->s[3]);
        }
        double cl = 0, dr = 0, dd = 0;
        for (int i = 0; i < F->n; i++)
        {
            cl = fmax(cl, F->orb[i].closure);
            dr = fmax(dr, F->orb[i].drift);
            dd = fmax(dd, fabs(F->orb[i].det - 1));
        }
        fprintf(so, "members: %d, E from %.12g to %.12g, T from %.12g to %.12g\n", F->n, F->orb[0].E, F->orb[F->n - 1].E,
                F->orb[0].T, F->orb[F->n - 1].T);
        fprintf(so, "end: %s (%s)\n", dyn_periodic_end_name(F->end), F->end_reason);
        if (F->brake_from < F->n)
            fprintf(so, "members %d..%d: half-period brake shooting after full-period shooting stopped (their full-period\n"
                        "closure and multipliers are limited by double precision once |multiplier| > ~1e8)\n",
                    F->brake_from, F->n - 1);
        fprintf(so, "folds in E: %d; multiplier crossings of +1/-1: %d", F->nfolds, F->nbif);
        for (int i = 0; i < F->nbif; i++)
            fprintf(so, "%s%+d at member %d, E ~ %.10g", i ? "; " : " (", F->bif[i].multiplier, F->bif[i].member, F->bif[i].E);
        fprintf(so, "%s\n", F->nbif ? ")" : "");
        fprintf(so, "largest closure |phi_T(s) - s|: %.3e; largest energy drift: %.3e; largest |det Phi - 1|: %.3e\n", cl, dr, dd);
        fprintf(so, "time: %.2f s\n", F->seconds);
        if (fig) fprintf(so, "figure: %s\n", fig);
        if (figT) fprintf(so, "figure: %s\n", figT);
        if (csv && strcmp(csv, "-")) fprintf(so, "csv: %s\n", csv);
    }
    status = 0;
out:
    dyn_periodic_family_clear(F);
    poly_equilibria_clear(eq);
    foilx_params_clear(p);
    return status;
}
