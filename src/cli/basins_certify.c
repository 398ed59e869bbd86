/* foilx basins --certify: the certified basins (foilx_basins_certify), their
   figure (undecided pixels in their own colour), CSV, grid and report. A
   client of the public API. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <foilx/foilx.h>
#include "basins_certify.h"
#include "basins_figure.h"
#include "cli_client.h"
#include "dyn_cli_client.h"

static const char *label_name(int l)
{
    return l == FOILX_OUTCOME_FORBIDDEN ? "in-disc" : foilx_outcome_name((foilx_outcome) l);
}

/* The printed decimals enclose the doubles' interval (17 digits of the next
   double outwards). */
static void print_lo(FILE *fp, double x)
{
    if (isnan(x))
        return;
    fprintf(fp, "%.17g", nextafter(x, -INFINITY));
}

static void print_hi(FILE *fp, double x)
{
    if (isnan(x))
        return;
    fprintf(fp, "%.17g", nextafter(x, INFINITY));
}

static void write_csv(FILE *fp, const foilx_basins_cert_t B, const foilx_basins_opts_t bo, const foilx_basins_t H,
                      const char *hdr)
{
    fprintf(fp, "%s", hdr);
    fprintf(fp, "i,j,x,y,label,certified,t_lo,t_hi,gap,r_esc,pass,steps,fp_label,reason\n");
    for (int j = 0; j < B->ny; j++)
        for (int i = 0; i < B->nx; i++)
        {
            long k = (long) j * B->nx + i;
            int l = B->label[k], cert = l <= FOILX_OUTCOME_ESCAPES;
            fprintf(fp, "%d,%d,%.10g,%.10g,%s,%d,", i, j, foilx_basins_x(bo, i), foilx_basins_y(bo, j),
                    label_name(l), cert);
            if (l == FOILX_OUTCOME_FALLS_LEFT || l == FOILX_OUTCOME_FALLS_RIGHT)
            {
                print_lo(fp, B->t_lo[k]);
                fputc(',', fp);
                print_hi(fp, B->t_hi[k]);
                fprintf(fp, ",%.6g,,", B->gap[k]);
            }
            else if (l == FOILX_OUTCOME_ESCAPES)
                fprintf(fp, "%.17g,%.17g,,%.6g,", B->t_lo[k], B->t_hi[k], B->r_esc[k]);
            else if (l == FOILX_OUTCOME_FORBIDDEN)
                fprintf(fp, ",,,,");
            else
            {
                fputc(',', fp);
                print_lo(fp, B->t_hi[k]);
                fprintf(fp, ",,,");
            }
            fprintf(fp, "%d,%d,%s,", B->pass[k], B->nsteps[k],
                    H->label[k] == FOILX_OUTCOME_FORBIDDEN ? "in-disc" : foilx_outcome_name((foilx_outcome) H->label[k]));
            if (B->reason[k] != NULL)
                fprintf(fp, "\"%s\"", B->reason[k]);
            fputc('\n', fp);
        }
}

static void write_grid(FILE *fp, const foilx_basins_cert_t B, const foilx_basins_opts_t bo)
{
    fprintf(fp, "FOILX-BASINS 1\n%d %d %.17g %.17g %.17g %.17g\n", B->nx, B->ny, bo->xlo, bo->xhi,
            bo->ylo, bo->yhi);
    long N = (long) B->nx * B->ny;
    fwrite(B->label, 1, N, fp);
    for (long k = 0; k < N; k++)
    {
        float t = B->label[k] <= FOILX_OUTCOME_ESCAPES ? (float) B->t_hi[k] : NAN;
        fwrite(&t, sizeof t, 1, fp);
    }
}

/* distinct reasons of the undecided/failed pixels */
typedef struct { const char *s[16]; long n[16]; int k; long other; } reasons_struct;

static void reasons_count(reasons_struct *R, const foilx_basins_cert_t B)
{
    memset(R, 0, sizeof *R);
    for (long q = 0; q < (long) B->nx * B->ny; q++)
    {
        const char *r = B->reason[q];
        if (r == NULL)
            continue;
        int f = 0;
        while (f < R->k && strcmp(R->s[f], r) != 0)
            f++;
        if (f == R->k)
        {
            if (R->k == 16)
            {
                R->other++;
                continue;
            }
            R->s[R->k++] = r;
        }
        R->n[f]++;
    }
}

static void report_text(FILE *so, const foilx_basins_cert_t B, const foilx_basins_cert_opts_t vo,
                        const reasons_struct *R, const char *hdr)
{
    fputs(hdr, so);
    fprintf(so, "certified: %ld of %ld pixels in the domain (%.2f%%); undecided %ld, failed %ld\n", B->ncert,
            B->ndomain, B->ndomain ? 100.0 * B->ncert / B->ndomain : 100.0, B->count[FOILX_OUTCOME_UNDECIDED],
            B->count[FOILX_OUTCOME_FAILED]);
    fprintf(so, "labels: falls-left %ld, falls-right %ld, escapes %ld, undecided %ld, failed %ld, in-disc %ld (proven)\n",
            B->count[0], B->count[1], B->count[2], B->count[3], B->count[4], B->count[5]);
    fprintf(so, "validated runs per pass:");
    for (int q = 1; q <= vo->passes; q++)
    {
        const char *meth = "";
        long prec = 0, order = 0;
        foilx_basins_cert_pass(&meth, &prec, &order, vo, q);
        fprintf(so, "%s %ld (%s, %ld bits, order %ld)", q > 1 ? "," : "", B->nrun[q - 1], meth, prec, order);
    }
    fputc('\n', so);
    for (int f = 0; f < R->k; f++)
        fprintf(so, "  not certified: %ld pixels, %s\n", R->n[f], R->s[f]);
    fprintf(so, "floating-point labels (heuristic) where both decide: %ld agree, %ld disagree; "
                "%ld pixels certified where floating point is undecided\n",
            B->hint_agree, B->hint_disagree, B->hint_undecided);
    fprintf(so, "time: %.1f s wall, %.1f s CPU, %d threads\n", B->seconds, B->cpu_seconds, B->threads);
}

static void report_json(FILE *so, const cli_t c, const foilx_params *p, const foilx_basins_cert_t B,
                        const foilx_basins_cert_opts_t vo, const foilx_basins_opts_t bo, const reasons_struct *R,
                        const char *fig, const char *csv, const char *grid)
{
    fprintf(so, "{\"command\": \"basins --certify\", \"certified\": %s,\n", B->ncert == B->ndomain ? "true" : "false");
    fprintf(so, "  \"parameters\": {\"a\": \"%s\", \"q1\": \"%s\", \"q2\": \"%s\", \"R\": \"%s\", \"rho\": \"%s\", "
                "\"m\": \"%s\"},\n", cli_param_given(c, p, "a"), cli_param_given(c, p, "q1"), cli_param_given(c, p, "q2"),
            cli_param_given(c, p, "R"), cli_param_given(c, p, "rho"), cli_param_given(c, p, "m"));
    fprintf(so, "  \"grid\": {\"nx\": %d, \"ny\": %d, \"x\": [%.17g, %.17g], \"y\": [%.17g, %.17g], \"init\": \"%s\", "
                "\"V\": %.17g},\n", bo->nx, bo->ny, bo->xlo, bo->xhi, bo->ylo, bo->yhi,
            bo->start == FOILX_START_AIMED ? "aimed" : "rest", bo->V);
    fprintf(so, "  \"passes\": [");
    for (int q = 1; q <= vo->passes; q++)
    {
        const char *meth = "";
        long prec = 0, order = 0;
        foilx_basins_cert_pass(&meth, &prec, &order, vo, q);
        fprintf(so, "%s{\"method\": \"%s\", \"prec\": %ld, \"order\": %ld, \"runs\": %ld}", q > 1 ? ", " : "",
                meth, prec, order, B->nrun[q - 1]);
    }
    fprintf(so, "],\n  \"pixels_in_domain\": %ld, \"certified_pixels\": %ld, \"certified_fraction\": %.6f,\n",
            B->ndomain, B->ncert, B->ndomain ? (double) B->ncert / B->ndomain : 1.0);
    fprintf(so, "  \"counts\": {\"falls-left\": %ld, \"falls-right\": %ld, \"escapes\": %ld, \"undecided\": %ld, "
                "\"failed\": %ld, \"in-disc\": %ld},\n", B->count[0], B->count[1], B->count[2], B->count[3],
            B->count[4], B->count[5]);
    fprintf(so, "  \"not_certified\": [");
    for (int f = 0; f < R->k; f++)
    {
        fprintf(so, f ? ", {\"reason\": " : "{\"reason\": ");
        cli_json_string(so, R->s[f]);
        fprintf(so, ", \"pixels\": %ld}", R->n[f]);
    }
    fprintf(so, "],\n  \"floating_point\": {\"agree\": %ld, \"disagree\": %ld, \"certified_where_undecided\": %ld},\n",
            B->hint_agree, B->hint_disagree, B->hint_undecided);
    fprintf(so, "  \"seconds\": %.3f, \"cpu_seconds\": %.3f, \"threads\": %d,\n  \"figure\": ", B->seconds,
            B->cpu_seconds, B->threads);
    const char *paths[3] = { fig, csv, grid };
    for (int q = 0; q < 3; q++)
    {
        if (paths[q] && (q != 1 || strcmp(paths[q], "-")))
            cli_json_string(so, paths[q]);
        else
            fprintf(so, "null");
        fprintf(so, q == 0 ? ", \"csv\": " : q == 1 ? ", \"grid\": " : "}\n");
    }
}

/* dyn_cli_write_group's writers */
typedef struct
{
    const foilx_params *p;
    const foilx_basins_cert_struct *B;
    const foilx_basins_opts_struct *bo;
    const foilx_basins_struct *H;
    const char *hdr, *title;
}
certify_out_struct;

static void certify_write_csv(FILE *fp, void *data)
{
    certify_out_struct *w = data;
    write_csv(fp, w->B, w->bo, w->H, w->hdr);
}

static void certify_write_grid(FILE *fp, void *data)
{
    certify_out_struct *w = data;
    write_grid(fp, w->B, w->bo);
}

static int certify_draw(const char *path, void *data, char *msg, size_t len)
{
    certify_out_struct *w = data;
    return basins_figure_draw_certified(path, w->p, w->B, w->bo, w->title, msg, len);
}

/* the progress bar (never cancels) */
static int progress_bar(void *arg, const char *stage, long done, long total)
{
    dyn_cli_progress(arg, stage, done, total);
    return 0;
}

int basins_certify_run(const cli_t c, const foilx_params *p, const foilx_basins_t H,
                       const foilx_basins_opts_t bo, double tmax, const char *fig, const char *csv, const char *grid,
                       const char *title)
{
    foilx_basins_cert_opts_t vo;
    long passes;
    const char *meth, *meth_def = "";
    char msg[512];
    foilx_basins_cert_opts_init(vo);
    foilx_basins_cert_pass(&meth_def, NULL, NULL, vo, 1);
    if (!cli_long(&passes, c, "passes", vo->passes, 1, 4)
        || !cli_choice(&meth, c, "valid-method", meth_def, "direct|lohner"))
        return 2;
    vo->passes = (int) passes;
    vo->tmax = tmax;
    vo->method = !strcmp(meth, "lohner") ? FOILX_VALID_LOHNER : FOILX_VALID_DIRECT;  /* one of the choices */
    if ((double) bo->nx * bo->ny > 4e5)
    {
        cli_error(c, "--certify on %d x %d pixels is too large (at most 400000 pixels: about 5 ms each per core)",
                  bo->nx, bo->ny);
        return 2;
    }
    dyn_cli_progress_struct prog;
    dyn_cli_progress_init(&prog);
    vo->progress = cli_has(c, "no-progress") ? NULL : progress_bar;
    vo->progress_arg = &prog;
    foilx_basins_cert_t B;
    foilx_basins_cert_init(B);
    foilx_status computed = foilx_basins_certify(B, p, bo, vo, H->label, msg, sizeof msg);
    dyn_cli_progress_end(&prog);
    if (computed != FOILX_OK && computed != FOILX_UNDECIDED)
    {
        if (computed == FOILX_ENOMEM)
            cli_error(c, "the certified computation failed (out of memory?)");
        else
            cli_error(c, "the certified computation failed: %s", msg);
        return computed == FOILX_EOPTION ? 2 : 1;
    }
    reasons_struct R;
    reasons_count(&R, B);
    char hdr[2048], ftitle[700];
    const char *meth1 = "";
    long prec1 = 0, order1 = 0;
    foilx_basins_cert_pass(&meth1, &prec1, &order1, vo, 1);
    snprintf(hdr, sizeof hdr,
             "# foilx basins --certify: validated Taylor integration in Arb balls (pass 1: method %s, order %ld, %ld bits; "
             "%d passes); CERTIFIED labels unless undecided/failed\n"
             "# %s; grid %d x %d pixel centres over [%g, %g] x [%g, %g] (each the exact rational centre)\n"
             "# falls: contact time in [t_lo, t_hi]; escapes: t_lo = t_hi = time of the proven escape criterion "
             "(radius r_esc); undecided: t_hi = time reached; fp_label: floating-point (heuristic) label\n",
             meth1, order1, prec1, vo->passes, title,
             bo->nx, bo->ny, bo->xlo, bo->xhi, bo->ylo, bo->yhi);
    snprintf(ftitle, sizeof ftitle, "%s", title);
    int status = 1;
    certify_out_struct bw = { p, B, bo, H, hdr, ftitle };
    const dyn_cli_writers w = { certify_write_csv, certify_write_grid, certify_draw, &bw };
    int ws = dyn_cli_write_group(c, fig, csv, grid, &w);
    if (ws != 0)
    {
        status = ws;
        goto done;
    }
    FILE *so = (csv != NULL && !strcmp(csv, "-")) ? stderr : stdout;
    if (cli_has(c, "json"))
        report_json(so, c, p, B, vo, bo, &R, fig, csv, grid);
    else
    {
        report_text(so, B, vo, &R, hdr);
        if (fig) fprintf(so, "figure: %s\n", fig);
        if (csv && strcmp(csv, "-")) fprintf(so, "csv: %s\n", csv);
        if (grid) fprintf(so, "grid: %s\n", grid);
    }
    status = B->ncert == B->ndomain ? 0 : 1;
done:
    foilx_basins_cert_clear(B);
    return status;
}
