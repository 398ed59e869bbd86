#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "figx_plot.h"
#include "dyn_crit.h"

int figx_field_init(figx_field_t F, int nx, int ny, double xlo, double xhi, double ylo, double yhi)
{
    memset(F, 0, sizeof *F);
    if (nx < 2 || ny < 2 || !(xhi > xlo) || !(yhi > ylo))
        return -1;
    F->nx = nx;
    F->ny = ny;
    F->xlo = xlo; F->xhi = xhi; F->ylo = ylo; F->yhi = yhi;
    plAlloc2dGrid(&F->z, nx, ny);
    F->xg = malloc(nx * sizeof(PLFLT));
    F->yg = malloc(ny * sizeof(PLFLT));
    if (F->z == NULL || F->xg == NULL || F->yg == NULL)
    {
        figx_field_clear(F);
        return -1;
    }
    for (int i = 0; i < nx; i++)
        F->xg[i] = xlo + (xhi - xlo) * i / (nx - 1);
    for (int j = 0; j < ny; j++)
        F->yg[j] = ylo + (yhi - ylo) * j / (ny - 1);
    return 0;
}

void figx_field_clear(figx_field_t F)
{
    if (F->z != NULL)
        plFree2dGrid(F->z, F->nx, F->ny);
    free(F->xg);
    free(F->yg);
    memset(F, 0, sizeof *F);
}

void figx_field_set_U(figx_field_t F, const model_d_t M)
{
    for (int i = 0; i < F->nx; i++)
        for (int j = 0; j < F->ny; j++)
            F->z[i][j] = model_d_in_domain(M, F->xg[i], F->yg[j])
                         ? model_d_U(M, F->xg[i], F->yg[j]) : NAN;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *) a, y = *(const double *) b;
    return (x > y) - (x < y);
}

int figx_levels_quantile(PLFLT *lev, int n, const figx_field_t F, double qlo, double qhi)
{
    double *v = malloc((size_t) F->nx * F->ny * sizeof(double));
    long m = 0;
    if (v == NULL || n < 1)
    {
        free(v);
        return 0;
    }
    for (int i = 0; i < F->nx; i++)
        for (int j = 0; j < F->ny; j++)
            if (isfinite(F->z[i][j]))
                v[m++] = F->z[i][j];
    if (m == 0)
    {
        free(v);
        return 0;
    }
    qsort(v, m, sizeof(double), cmp_double);
    for (int k = 0; k < n; k++)
    {
        double q = n == 1 ? 0.5 * (qlo + qhi) : qlo + (qhi - qlo) * k / (n - 1);
        lev[k] = v[(long) (q * (m - 1))];
    }
    free(v);
    return n;
}

void figx_contour(const figx_field_t F, const PLFLT *lev, int n, int col0, int lsty, PLFLT width)
{
    PLFLT **z;
    PLcGrid cg;
    double below = INFINITY;
    if (n < 1)
        return;
    for (int k = 0; k < n; k++)
        below = fmin(below, lev[k]);
    below -= 1 + fabs(below);
    plAlloc2dGrid(&z, F->nx, F->ny);
    for (int i = 0; i < F->nx; i++)
        for (int j = 0; j < F->ny; j++)
            z[i][j] = isfinite(F->z[i][j]) ? F->z[i][j] : below;
    cg.xg = F->xg;
    cg.yg = F->yg;
    cg.zg = NULL;
    cg.nx = F->nx;
    cg.ny = F->ny;
    plcol0(col0);
    pllsty(lsty);
    plwidth(width);
    plcont((PLFLT_MATRIX) z, F->nx, F->ny, 1, F->nx, 1, F->ny, lev, n, pltr1, &cg);
    pllsty(1);
    plwidth(1);
    plFree2dGrid(z, F->nx, F->ny);
}

void figx_contact_circles(const model_d_t M, int col0, int lsty, PLFLT width, int fill)
{
    enum { N = 181 };
    PLFLT x[N], y[N];
    for (int s = -1; s <= 1; s += 2)
    {
        for (int k = 0; k < N; k++)
        {
            double t = 2 * M_PI * k / (N - 1);
            x[k] = s * M->a + M->R * cos(t);
            y[k] = M->R * sin(t);
        }
        if (fill)
        {
            plcol0(0);
            plfill(N, x, y);
        }
        plcol0(col0);
        pllsty(lsty);
        plwidth(width);
        plline(N, x, y);
        pllsty(1);
        plwidth(1);
    }
}

void figx_cmap1_grey(double light, double dark)
{
    PLFLT pos[2] = { 0, 1 };
    PLFLT r[2] = { light, dark }, g[2] = { light, dark }, b[2] = { light, dark };
    plscmap1n(256);
    plscmap1l(1, 2, pos, r, g, b, NULL);
}

void figx_colorbar(double lo, double hi, const char *label)
{
    PLFLT cw, ch;
    PLINT nlab = 1, lopt[1] = { PL_COLORBAR_LABEL_RIGHT };
    const char *labs[1] = { label };
    const char *axis[1] = { "bcvtm" };
    PLFLT ticks[1] = { 0 };
    PLINT sub[1] = { 0 };
    /* plcolorbar shades between consecutive values: at least 3 are needed
       (2 give one shade, coloured at 0/0). */
    enum { NV = 65 };
    PLINT nvals[1] = { NV };
    PLFLT vals[NV];
    for (int k = 0; k < NV; k++)
        vals[k] = lo + (hi - lo) * k / (NV - 1);
    const PLFLT *valp[1] = { vals };
    plcol0(1);
    plcolorbar(&cw, &ch, PL_COLORBAR_SHADE, PL_POSITION_RIGHT | PL_POSITION_OUTSIDE,
               0.02, 0.0, 0.03, 0.9, 0, 1, 1, 0, 0, 0, 0,
               nlab, lopt, labs, 1, axis, ticks, sub, nvals, valp);
}

void figx_points(int n, const double *x, const double *y, int col0, PLFLT scale)
{
    PLFLT def, ht;
    plgchr(&def, &ht);
    plcol0(col0);
    plschr(0, scale * ht / def);
    for (int k = 0; k < n; k++)
    {
        PLFLT px = x[k], py = y[k];
        plstring(1, &px, &py, "\xe2\x97\x8f");  /* U+25CF black circle (cairo fonts) */
    }
    plschr(0, ht / def);
}

void figx_data_path(char *buf, size_t len, const char *image_path, const char *suffix)
{
    const char *dot = strrchr(image_path, '.'), *slash = strrchr(image_path, '/');
    size_t stem = (dot != NULL && (slash == NULL || dot > slash)) ? (size_t) (dot - image_path)
                                                                  : strlen(image_path);
    snprintf(buf, len, "%.*s%s.csv", (int) stem, image_path, suffix ? suffix : "");
}

void figx_frame_at(double xlo, double xhi, double ylo, double yhi, double vx0, double vx1,
                   double vy0, double vy1)
{
    plcol0(1);
    plvpor(vx0, vx1, vy0, vy1);
    plwind(xlo, xhi, ylo, yhi);
    plbox("bcnst", 0, 0, "bcnstv", 0, 0);
}

static void legend_impl(int n, const char *const *text, const char *kind, const int *col0,
                        const int *lsty, PLINT position, int ncol, PLFLT x, PLFLT y);

void figx_legend(int n, const char *const *text, const char *kind, const int *col0,
                 const int *lsty, PLINT position)
{
    legend_impl(n, text, kind, col0, lsty, position | PL_POSITION_INSIDE, 1, 0.02, 0.02);
}

void figx_legend_below(int n, const char *const *text, const char *kind, const int *col0,
                       const int *lsty, int ncol)
{
    legend_impl(n, text, kind, col0, lsty, PL_POSITION_BOTTOM | PL_POSITION_OUTSIDE, ncol, 0.0, 0.11);
}

void figx_frame(double xlo, double xhi, double ylo, double yhi, int equal, double bottom)
{
    pladv(0);
    plcol0(1);
    if (equal)
        plvpas(0.11, 0.96, bottom, 0.92, (yhi - ylo) / (xhi - xlo));
    else
        plvpor(0.11, 0.96, bottom, 0.92);
    plwind(xlo, xhi, ylo, yhi);
    plbox("bcnst", 0, 0, "bcnstv", 0, 0);
}

static void legend_impl(int n, const char *const *text, const char *kind, const int *col0,
                        const int *lsty, PLINT position, int ncol, PLFLT px, PLFLT py)
{
    enum { NMAX = 16 };
    PLINT opt[NMAX], tcol[NMAX], bcol[NMAX], bpat[NMAX], lcol[NMAX], ls[NMAX], scol[NMAX], snum[NMAX];
    PLFLT bscale[NMAX], bwidth[NMAX], lw[NMAX], sscale[NMAX], w, h;
    const char *sym[NMAX];
    if (n > NMAX)
        n = NMAX;
    for (int i = 0; i < n; i++)
    {
        opt[i] = kind[i] == 'b' ? PL_LEGEND_COLOR_BOX : kind[i] == 's' ? PL_LEGEND_SYMBOL : PL_LEGEND_LINE;
        tcol[i] = 1;
        bcol[i] = col0[i];
        bpat[i] = 0;
        bscale[i] = 0.8;
        bwidth[i] = 1;
        lcol[i] = col0[i];
        ls[i] = lsty != NULL ? lsty[i] : 1;
        lw[i] = 2;
        scol[i] = col0[i];
        sscale[i] = 1.0;
        snum[i] = 1;
        sym[i] = "\xe2\x97\x8f";
    }
    plcol0(1);
    pllegend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, position,
             px, py, 0.06, 0, 1, 1, ncol > 1 ? (n + ncol - 1) / ncol : 0, ncol > 1 ? ncol : 0, n, opt, 0.8, 0.75, 1.6, 0.0, tcol,
             (PLCHAR_MATRIX) text, bcol, bpat, bscale, bwidth, lcol, ls, lw, scol, sscale, snum,
             (PLCHAR_MATRIX) sym);
}

int figx_close(fig_t f, const char *path, char *msg, size_t len)
{
    (void) path;
    if (fig_close(f) != 0)
    {
        snprintf(msg, len, "%s", fig_error());
        return -1;
    }
    return 0;
}

int figx_basins_open(fig_t f, const char *path, const unsigned char *label, int nx, int ny, double xlo,
                     double xhi, double ylo, double yhi, char *msg, size_t len)
{
    double aspect = (yhi - ylo) / (xhi - xlo);
    int height = (int) fmin(900, fmax(250, 0.85 * FIG_COLUMN_WIDTH * aspect / 0.70));
    PLFLT **img;
    plAlloc2dGrid(&img, nx, ny);
    for (int i = 0; i < nx; i++)
        for (int j = 0; j < ny; j++)
            img[i][j] = label[(long) j * nx + i];
    if (fig_open(f, path, FIG_COLUMN_WIDTH, height, msg, len) != 0)
    {
        plFree2dGrid(img, nx, ny);
        return -1;
    }
    PLINT r[6] = { 90, 190, 255, 230, 200, 255 }, g[6] = { 90, 190, 255, 140, 0, 255 },
          b[6] = { 90, 190, 255, 0, 0, 255 };
    plscmap1n(6);
    plscmap1(r, g, b, 6);
    plschr(0, 0.8);
    figx_frame(xlo, xhi, ylo, yhi, 1, 0.22);
    plimage((PLFLT_MATRIX) img, nx, ny, xlo, xhi, ylo, yhi, 0, 5, xlo, xhi, ylo, yhi);
    plFree2dGrid(img, nx, ny);
    return 0;
}

void figx_basins_legend(int n, const char *const *text, const char *kind, const int *col0, const int *show)
{
    enum { NMAX = 16 };
    const char *t2[NMAX];
    char k2[NMAX];
    int c2[NMAX], n2 = 0;
    for (int e = 0; e < n && n2 < NMAX; e++)
        if (show[e])
        {
            t2[n2] = text[e];
            k2[n2] = kind[e];
            c2[n2] = col0[e];
            n2++;
        }
    plscol0(2, 90, 90, 90);
    plscol0(4, 190, 190, 190);
    plscol0(8, 230, 140, 0);
    plscol0(9, 200, 0, 0);
    figx_legend_below(n2, t2, k2, c2, NULL, 2);
}

int figx_basins_overlay(int *cert, const model_d_t M, const foilx_params_t p, double xlo, double xhi, double ylo,
                        double yhi, const char *title)
{
    plcol0(1);
    plbox("bcnst", 0, 0, "bcnstv", 0, 0);
    figx_contact_circles(M, 5, 1, 2, 0);
    dyn_crit_point pts[64];
    int np = dyn_crit_find(pts, 64, cert, NULL, 0, p), nin = 0;
    double ex[64], ey[64];
    for (int k = 0; k < np; k++)
        if (pts[k].x >= xlo && pts[k].x <= xhi && pts[k].y >= ylo && pts[k].y <= yhi)
        {
            ex[nin] = pts[k].x;
            ey[nin++] = pts[k].y;
        }
    figx_points(nin, ex, ey, 7, 1.0);
    plcol0(1);
    pllab("x#dc#u(0) [L]", "y#dc#u(0) [L]", "");
    plmtex("t", 1.0, 0.5, 0.5, title);
    return nin;
}
