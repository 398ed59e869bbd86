/* foilx dipole: the dipole limit (Sec. 3), its certified circular orbits,
   and r(k) over a range. */
#include <math.h>
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <plplot/plplot.h>
#include "cli.h"
#include "commands.h"
#include "dipole.h"
#include "fig.h"
#include "output.h"

static const char usage_text[] =
    "Usage: foilx dipole --M M --k K [--R R --rho RHO --m MASS] [--digits N] [--format text|json]\n"
    "       foilx dipole --M M --k LO:HI [--points N] [--out FILE.svg|.png|.pdf|.csv]\n\n"
    "The limit q1 = -q2 = M/(2a), a -> 0 of (1.4), derived in code: U, the equations\n"
    "(3.1), the integral K (3.2) and the reduced system (3.3) at K = k. For k != 0 it\n"
    "proves that the fixed-point cubic (3.5) in s = r^2 - R^2 has exactly one real root\n"
    "(discriminant < 0) and that it is positive (product of the roots > 0), encloses it\n"
    "in a ball, and gives r = sqrt(R^2 + s) and the type of the fixed point of (3.3);\n"
    "for k = 0 it proves that no fixed point exists. With a range LO:HI (not containing\n"
    "0) it certifies r(k) at N points and draws r(k) (or writes CSV).";

static const cli_opt opts[] = {
    { "M", "M", "dipole strength (exact rational, nonzero; default 1)" },
    { "k", "K", "value of the integral K, or a range LO:HI (default 1)" },
    { "R", "R", "radius of the foil (default 1)" },
    { "rho", "RHO", "fluid density (default 1)" },
    { "m", "MASS", "mass of the foil (default 1)" },
    { "digits", "N", "significant digits (default 15)" },
    { "format", "FMT", "text or json (default text)" },
    { "points", "N", "points of r(k) for a range (default 120)" },
    { "out", "FILE", "figure (.svg, .png, .pdf) or table (.csv) of r(k)" },
    { NULL, NULL, NULL }
};

static void print_poly(FILE *fp, const arb_poly_t P, const char *var, slong digits)
{
    for (slong i = arb_poly_degree(P); i >= 0; i--)
    {
        char *m, *r;
        foilx_arb_get_strs(&m, &r, P->coeffs + i, digits);
        fprintf(fp, "%s(%s +/- %s)*%s^%ld", i == arb_poly_degree(P) ? "" : " + ", m, r, var, (long) i);
        flint_free(m);
        flint_free(r);
    }
}

static void ball(FILE *fp, const char *name, const arb_t x, slong digits)
{
    char *m, *r;
    foilx_arb_get_strs(&m, &r, x, digits);
    fprintf(fp, "%s = %s +/- %s\n", name, m, r);
    flint_free(m);
    flint_free(r);
}

static void jball(FILE *fp, const char *name, const arb_t x, slong digits, int last)
{
    char *m, *r;
    foilx_arb_get_strs(&m, &r, x, digits);
    fprintf(fp, "\"%s\": \"%s\", \"%s_radius\": \"%s\"%s", name, m, name, r, last ? "" : ", ");
    flint_free(m);
    flint_free(r);
}

static int single(cli_t c, const dipole_t D, const fmpq_t k, slong digits, const char *fmt)
{
    dipole_orbit_t o;
    arb_poly_t L, S;
    slong bits = (slong) (digits * 3.33) + 8;
    dipole_orbit_init(o);
    arb_poly_init(L);
    arb_poly_init(S);
    int st = dipole_arb_orbit(o, D, k, bits, 16384);
    int have_cubics = dipole_arb_lcubic(L, D, k, bits + 32) && dipole_arb_scubic(S, D, k, bits + 32);
    foilx_outfile_t out;
    FILE *fp = foilx_outfile_open(out, NULL);
    char *ks = fmpq_get_str(NULL, 10, k);
    if (!strcmp(fmt, "json"))
    {
        fprintf(fp, "{\"M\": \"%s\", \"k\": \"%s\", \"R\": \"%s\", \"rho\": \"%s\", \"m\": \"%s\", ",
                cli_str(c, "M", "1"), ks, cli_str(c, "R", "1"), cli_str(c, "rho", "1"), cli_str(c, "m", "1"));
        fprintf(fp, "\"status\": \"%s\"", st == DIPOLE_ORBIT_CERTIFIED ? "certified" : st == DIPOLE_ORBIT_NONE ? "no fixed point" : "undecided");
        if (st == DIPOLE_ORBIT_CERTIFIED)
        {
            fprintf(fp, ", ");
            jball(fp, "s", o->s, digits, 0);
            jball(fp, "r", o->r, digits, 0);
            jball(fp, "discriminant", o->disc, 6, 0);
            jball(fp, "W2", o->W2, digits, 0);
            jball(fp, "lambda", o->lambda, digits, 0);
            jball(fp, "omega", o->omega, digits, 0);
            fprintf(fp, "\"type\": \"%s\"", dipole_orbit_type_name(o->type));
        }
        fprintf(fp, ", \"reason\": ");
        foilx_json_string(fp, o->reason);
        fprintf(fp, "}\n");
    }
    else
    {
        char *kap = fmpq_get_str(NULL, 10, D->kappa), *p = fmpq_poly_get_str_pretty(D->p, "l");
        fprintf(fp, "# dipole limit q1 = -q2 = M/(2a), a -> 0 of (1.4); parameters (exact rationals): "
                    "M=%s R=%s rho=%s m=%s, k=%s\n",
                cli_str(c, "M", "1"), cli_str(c, "R", "1"), cli_str(c, "rho", "1"), cli_str(c, "m", "1"), ks);
        fprintf(fp, "U(x, y) = (rho/(4 pi)) * (%s) / p(x^2 + y^2),  p(l) = %s   (derived from (1.4))\n", kap, p);
        fprintf(fp, "(3.1): mu x'' = -dU/dx, mu y'' = -dU/dy, mu = m + rho pi R^2;  K = x p_y - y p_x (3.2)\n");
        fprintf(fp, "(3.3): r' = p_r/mu, p_r' = k^2/(mu r^3) - dU/dr\n");
        flint_free(kap);
        flint_free(p);
        if (have_cubics)
        {
            fprintf(fp, "(3.4) in l = r^2:      ");
            print_poly(fp, L, "l", 12);
            fprintf(fp, "\n(3.5) in s = l - R^2:  ");
            print_poly(fp, S, "s", 12);
            fprintf(fp, "\n");
        }
        if (st == DIPOLE_ORBIT_CERTIFIED)
        {
            fprintf(fp, "proof: discriminant of (3.5) < 0, so exactly one real root; product of the roots > 0 and\n"
                        "       the complex pair contributes |z|^2 > 0, so the real root is positive:\n");
            ball(fp, "  discriminant", o->disc, 8);
            ball(fp, "  product of roots", o->prod, 8);
            fprintf(fp, "circular orbit (certified balls):\n");
            ball(fp, "  s", o->s, digits);
            ball(fp, "  l = r^2", o->l, digits);
            ball(fp, "  r", o->r, digits);
            ball(fp, "  angular velocity k/(mu r^2)", o->omega, digits);
            ball(fp, "  W''(r)", o->W2, digits);
            fprintf(fp, "  type of the fixed point of (3.3): %s; eigenvalues %s", dipole_orbit_type_name(o->type),
                    o->type == DIPOLE_TYPE_SADDLE ? "+-lambda, " : "+-i lambda, ");
            ball(fp, "lambda", o->lambda, digits);
        }
        else
            fprintf(fp, "%s: %s\n", st == DIPOLE_ORBIT_NONE ? "no fixed point (proven)" : "undecided", o->reason);
    }
    flint_free(ks);
    int status = foilx_outfile_commit(out) ? cli_write_error(c, NULL) : (st == DIPOLE_ORBIT_UNDECIDED ? 1 : 0);
    dipole_orbit_clear(o);
    arb_poly_clear(L);
    arb_poly_clear(S);
    return status;
}

static int range(cli_t c, const dipole_t D, const fmpq_t lo, const fmpq_t hi, long npts)
{
    const char *path = cli_str(c, "out", NULL);
    double *kk = flint_malloc(npts * sizeof(double)), *rr = flint_malloc(npts * sizeof(double));
    dipole_orbit_t o;
    fmpq_t k, t;
    int status = 1, nundec = 0;
    dipole_orbit_init(o);
    fmpq_init(k);
    fmpq_init(t);
    double dlo = fmpq_get_d(lo), dhi = fmpq_get_d(hi);
    int logk = dlo > 0 && dhi / dlo >= 20;
    for (long i = 0; i < npts; i++)
    {
        if (logk && i > 0 && i < npts - 1)
        {
            /* log-spaced: k is the double lo (hi/lo)^(i/(n-1)), taken exactly as a dyadic rational */
            arf_t t2;
            arf_init(t2);
            arf_set_d(t2, dlo * pow(dhi / dlo, (double) i / (npts - 1)));
            arf_get_fmpq(k, t2);
            arf_clear(t2);
            dipole_arb_orbit(o, D, k, 60, 4096);
            kk[i] = fmpq_get_d(k);
            rr[i] = o->status == DIPOLE_ORBIT_CERTIFIED ? arf_get_d(arb_midref(o->r), ARF_RND_NEAR) : NAN;
            nundec += o->status != DIPOLE_ORBIT_CERTIFIED;
            continue;
        }
        /* k = lo + (hi - lo) i/(npts - 1), exact */
        fmpq_sub(t, hi, lo);
        fmpq_mul_si(t, t, i);
        fmpz_t den;
        fmpz_init_set_si(den, npts - 1);
        fmpq_div_fmpz(t, t, den);
        fmpz_clear(den);
        fmpq_add(k, lo, t);
        dipole_arb_orbit(o, D, k, 60, 4096);
        kk[i] = fmpq_get_d(k);
        rr[i] = o->status == DIPOLE_ORBIT_CERTIFIED ? arf_get_d(arb_midref(o->r), ARF_RND_NEAR) : NAN;
        nundec += o->status != DIPOLE_ORBIT_CERTIFIED;
    }
    const char *dot = path ? strrchr(path, '.') : NULL;
    if (path == NULL || (dot && !strcmp(dot, ".csv")))
    {
        foilx_outfile_t out;
        FILE *fp = foilx_outfile_open(out, path);
        if (fp == NULL)
        {
            cli_error(c, "--out '%s': cannot be written (%s)", cli_show(path), strerror(errno));
            status = 2;
            goto done;
        }
        fprintf(fp, "# r(k) of the dipole's circular orbit; each r certified (ball midpoint, |error| < 2^-56 r)\nk,r\n");
        for (long i = 0; i < npts; i++)
            fprintf(fp, "%.17g,%.17g\n", kk[i], rr[i]);
        status = foilx_outfile_commit(out) ? cli_write_error(c, path) : 0;
    }
    else
    {
        fig_t f;
        char msg[256];
        if (fig_open(f, path, FIG_COLUMN_WIDTH, FIG_COLUMN_HEIGHT, msg, sizeof msg) != 0)
        {
            cli_error(c, "%s", msg);
            status = 2;
            goto done;
        }
        double ymax = 0, R = D->dR;
        for (long i = 0; i < npts; i++)
            if (rr[i] > ymax)
                ymax = rr[i];
        /* a logarithmic k-axis for wide positive ranges */
        int logx = logk;
        PLFLT *xk = flint_malloc(npts * sizeof(PLFLT));
        for (long i = 0; i < npts; i++)
            xk[i] = logx ? log10(kk[i]) : kk[i];
        plenv(xk[0], xk[npts - 1], 0, 1.08 * ymax, 0, logx ? 10 : 0);
        pllab("k (value of the integral K)", "r of the circular orbit", "");
        char title[160];
        snprintf(title, sizeof title, "Dipole: circular orbit radius, M=%s R=%s", cli_str(c, "M", "1"), cli_str(c, "R", "1"));
        plmtex("t", 1.5, 0.5, 0.5, title);
        pllsty(2);
        plcol0(5);
        PLFLT xs[2] = { xk[0], xk[npts - 1] }, ys[2] = { R, R };
        plline(2, xs, ys);
        pllsty(1);
        plcol0(1);
        plwidth(2);
        plline((PLINT) npts, xk, rr);
        plwidth(1);
        double x0 = xk[0] + 0.45 * (xk[npts - 1] - xk[0]);
        plcol0(5);
        plptex(x0, R + 0.03 * ymax, 1, 0, 0, "contact r = R");
        plcol0(1);
        plptex(x0, 0.6 * ymax, 1, 0, 0, "certified r(k), unstable (saddle)");
        flint_free(xk);
        status = fig_close(f) ? (cli_error(c, "%s", fig_error()), 1) : 0;
        if (status == 0)
            printf("wrote %s (%ld certified points%s)\n", path, npts - nundec, nundec ? ", some undecided" : "");
    }
    if (nundec && status == 0)
        status = 1;
done:
    flint_free(kk);
    flint_free(rr);
    dipole_orbit_clear(o);
    fmpq_clear(k);
    fmpq_clear(t);
    return status;
}

int cmd_dipole(int argc, char **argv)
{
    cli_t c;
    fmpq_t M, R, rho, m, k, lo, hi;
    long digits, npts;
    const char *fmt;
    int st = cli_parse(c, "dipole", usage_text, opts, argc, argv), status = 2;
    if (st)
        return st == 1 ? 0 : st;
    fmpq_init(M); fmpq_init(R); fmpq_init(rho); fmpq_init(m); fmpq_init(k); fmpq_init(lo); fmpq_init(hi);
    if (!cli_rational(M, c, "M", "1") || !cli_rational(R, c, "R", "1") || !cli_rational(rho, c, "rho", "1")
        || !cli_rational(m, c, "m", "1") || !cli_long(&digits, c, "digits", 15, 1, 1000)
        || !cli_choice(&fmt, c, "format", "text", "text|json") || !cli_long(&npts, c, "points", 120, 2, 100000))
        goto out;
    if (fmpq_is_zero(M))
    {
        cli_error(c, "--M %s: the dipole strength must be nonzero", cli_show(cli_str(c, "M", "")));
        goto out;
    }
    if (fmpq_sgn(R) <= 0 || fmpq_sgn(rho) <= 0 || fmpq_sgn(m) < 0)
    {
        cli_error(c, "%s", fmpq_sgn(R) <= 0 ? "--R must be > 0" : fmpq_sgn(rho) <= 0 ? "--rho must be > 0" : "--m must be >= 0");
        goto out;
    }
    const char *ks = cli_str(c, "k", "1");
    int is_range = strchr(ks, ':') != NULL;
    if (is_range)
    {
        if (!cli_range(lo, hi, c, "k", "1"))
            goto out;
        if (fmpq_sgn(lo) <= 0 && fmpq_sgn(hi) >= 0)
        {
            cli_error(c, "--k %s: the range contains k = 0, where there is no circular orbit (k != 0 needed)", cli_show(ks));
            goto out;
        }
    }
    else
    {
        if (!cli_rational(k, c, "k", "1"))
            goto out;
        if (cli_has(c, "out"))
        {
            cli_error(c, "--out needs a range --k LO:HI");
            goto out;
        }
    }
    const char *path = cli_str(c, "out", NULL);
    if (path != NULL)
    {
        const char *dot = strrchr(path, '.');
        if (dot == NULL || (strcmp(dot, ".csv") && fig_device_for_path(path) == NULL))
        {
            cli_error(c, "--out '%s': unsupported format (use .svg, .png, .pdf or .csv)", cli_show(path));
            goto out;
        }
        const char *what = "--out";
        if (!cli_outputs(c, 1, &path, &what))
            goto out;
    }
    dipole_t D;
    if (!dipole_init(D, M, R, rho, m))
    {
        fprintf(stderr, "foilx dipole: the derivation of the dipole limit failed an exact check\n");
        dipole_clear(D);
        status = 1;
        goto out;
    }
    status = is_range ? range(c, D, lo, hi, npts) : single(c, D, k, digits, fmt);
    dipole_clear(D);
out:
    fmpq_clear(M); fmpq_clear(R); fmpq_clear(rho); fmpq_clear(m); fmpq_clear(k); fmpq_clear(lo); fmpq_clear(hi);
    return status;
}

/* reproduce: the circular orbit for (3.6) with k = 1 and r(k) for k in [0.1, 10] */
#include "cmd_reproduce.h"

int reproduce_dipole(reproduce_t r)
{
    fmpq_t one, k, lo, hi;
    dipole_t D;
    dipole_orbit_t o;
    int status = 1;
    fmpq_init(one); fmpq_init(k); fmpq_init(lo); fmpq_init(hi);
    fmpq_one(one);
    fmpq_one(k);
    fmpq_set_si(lo, 1, 10);
    fmpq_set_si(hi, 10, 1);
    dipole_orbit_init(o);
    if (dipole_init(D, one, one, one, one) && dipole_arb_orbit(o, D, k, 60, 4096) == DIPOLE_ORBIT_CERTIFIED)
    {
        char *rs, *rr, *ss = foilx_arb_mid_str(o->s, 16);
        foilx_arb_get_strs(&rs, &rr, o->r, 16);
        reproduce_add_text(r, "(3.6) M = R = m = rho = 1, k = 1: (3.5) has exactly one real root (discriminant < 0), "
                              "positive (product of roots > 0): s = %s, r = %s +/- %s; the fixed point of (3.3) is a %s "
                              "(the paper's red dot, Fig. 13 b). For k = 0 there is no fixed point (proven).",
                           ss, rs, rr, dipole_orbit_type_name(o->type));
        flint_free(rs); flint_free(rr); flint_free(ss);
        /* r(k) figure through the command's range plotter */
        char path[4096];
        reproduce_path(path, sizeof path, r, "dipole_r_of_k.png");
        char *argv[] = { "dipole", "--k", "1/10:10", "--points", "200", "--out", path, NULL };
        if (cmd_dipole(7, argv) == 0)
        {
            reproduce_add_figure(r, "dipole_r_of_k.png",
                                 "Radius r(k) of the dipole's circular orbit (certified at each of 200 points; "
                                 "M = R = m = rho = 1); dashed: contact r = R.");
            status = 0;
        }
    }
    dipole_orbit_clear(o);
    dipole_clear(D);
    fmpq_clear(one); fmpq_clear(k); fmpq_clear(lo); fmpq_clear(hi);
    return status;
}
