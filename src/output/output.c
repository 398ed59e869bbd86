#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include "output.h"

#define MAX_OPEN 64

/* Temporary files currently open, for the signal handler. */
static char *volatile open_tmp[MAX_OPEN];

static void register_tmp(char *tmp)
{
    for (int i = 0; i < MAX_OPEN; i++)
        if (open_tmp[i] == NULL)
        {
            open_tmp[i] = tmp;
            return;
        }
}

static void unregister_tmp(const char *tmp)
{
    for (int i = 0; i < MAX_OPEN; i++)
        if (open_tmp[i] == tmp)
            open_tmp[i] = NULL;
}

static void on_signal(int sig)
{
    (void) sig;
    for (int i = 0; i < MAX_OPEN; i++)
        if (open_tmp[i] != NULL)
            unlink(open_tmp[i]);
    _exit(130);
}

void foilx_signals_install(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

FILE *foilx_outfile_open(foilx_outfile_t o, const char *path)
{
    memset(o, 0, sizeof *o);
    if (path == NULL || !strcmp(path, "-"))
    {
        o->fp = open_memstream(&o->buf, &o->len);
        return o->fp;
    }
    size_t n = strlen(path) + 32;
    o->path = malloc(strlen(path) + 1);
    o->tmp = malloc(n);
    if (o->path == NULL || o->tmp == NULL)
    {
        free(o->path);
        free(o->tmp);
        o->path = o->tmp = NULL;
        errno = ENOMEM;
        return NULL;
    }
    strcpy(o->path, path);
    snprintf(o->tmp, n, "%s.tmp.%ld", path, (long) getpid());
    o->fp = fopen(o->tmp, "w");
    if (o->fp == NULL)
    {
        int e = errno;
        free(o->path);
        free(o->tmp);
        o->path = o->tmp = NULL;
        errno = e;
        return NULL;
    }
    register_tmp(o->tmp);
    return o->fp;
}

int foilx_outfile_commit(foilx_outfile_t o)
{
    int status = 0;
    if (o->fp == NULL)
        return -1;
    if (o->path == NULL)
    {
        if (fclose(o->fp) != 0)
            status = -1;
        o->fp = NULL;
        if (status == 0 && o->len > 0 && fwrite(o->buf, 1, o->len, stdout) != o->len)
            status = -1;
        fflush(stdout);
        free(o->buf);
        o->buf = NULL;
        return status;
    }
    if (ferror(o->fp))
        status = -1;
    if (fclose(o->fp) != 0)
        status = -1;
    o->fp = NULL;
    if (status == 0 && rename(o->tmp, o->path) != 0)
        status = -1;
    if (status != 0)
        unlink(o->tmp);
    unregister_tmp(o->tmp);
    free(o->tmp);
    free(o->path);
    o->tmp = o->path = NULL;
    return status;
}

void foilx_outfile_abort(foilx_outfile_t o)
{
    if (o->fp != NULL)
        fclose(o->fp);
    o->fp = NULL;
    if (o->tmp != NULL)
    {
        unlink(o->tmp);
        unregister_tmp(o->tmp);
    }
    free(o->tmp);
    free(o->path);
    free(o->buf);
    o->tmp = o->path = o->buf = NULL;
}

int foilx_mkdir_p(const char *path)
{
    char buf[4096];
    size_t n = strlen(path);
    if (n == 0 || n >= sizeof buf)
        return -1;
    strcpy(buf, path);
    for (size_t i = 1; i <= n; i++)
    {
        if (buf[i] == '/' || buf[i] == '\0')
        {
            char c = buf[i];
            buf[i] = '\0';
            if (mkdir(buf, 0777) != 0 && errno != EEXIST)
                return -1;
            buf[i] = c;
        }
    }
    struct stat st;
    return (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) ? 0 : -1;
}

void foilx_json_string(FILE *fp, const char *s)
{
    fputc('"', fp);
    for (; *s; s++)
    {
        unsigned char ch = (unsigned char) *s;
        if (ch == '"' || ch == '\\')
            fprintf(fp, "\\%c", ch);
        else if (ch == '\n')
            fputs("\\n", fp);
        else if (ch < 0x20)
            fprintf(fp, "\\u%04x", ch);
        else
            fputc(ch, fp);
    }
    fputc('"', fp);
}

/* The midpoint string of foilx_arb_get_strs. */
static char *mid_str(const arb_t x, slong digits)
{
    arb_t m;
    char *s;
    arb_init(m);
    /* A midpoint far below the radius is noise (e.g. 3e-40 +/- 1e-18 for a
       point on x = 0): print it as 0 (the radius then covers |mid| + rad). */
    arf_mul_2exp_si(arb_midref(m), arb_midref(x), 8);
    if (arf_is_zero(arb_midref(x)) || arf_cmpabs_mag(arb_midref(m), arb_radref(x)) < 0)
    {
        arb_clear(m);
        s = flint_malloc(2);
        strcpy(s, "0");
        return s;
    }
    arf_set(arb_midref(m), arb_midref(x));
    s = arb_get_str(m, digits, ARB_STR_NO_RADIUS);
    arb_clear(m);
    return s;
}

/* Reads the decimal s ("-1.25e-7", "0.00125", "125", "0") exactly as
   n 10^e. Returns 0 if s is not such a decimal (e.g. "nan", "inf"). */
static int decimal_parse(fmpz_t n, slong *e, const char *s)
{
    size_t len = strlen(s);
    char *digs = flint_malloc(len + 2);
    size_t k = 0;
    slong frac = 0, ex = 0;
    int neg = 0, dot = 0, ok = 1;
    const char *p = s;
    if (*p == '-' || *p == '+')
        neg = *p++ == '-';
    for (; *p && *p != 'e' && *p != 'E'; p++)
    {
        if (*p == '.' && !dot)
            dot = 1;
        else if (*p >= '0' && *p <= '9')
        {
            digs[k++] = *p;
            frac += dot;
        }
        else
            ok = 0;
    }
    digs[k] = '\0';
    if (k == 0)
        ok = 0;
    if (ok && *p)
    {
        char *end;
        p++;
        errno = 0;
        ex = strtol(p, &end, 10);
        if (end == p || *end != '\0' || errno != 0)
            ok = 0;
    }
    if (ok && fmpz_set_str(n, digs, 10) != 0)
        ok = 0;
    flint_free(digs);
    if (!ok)
        return 0;
    if (neg)
        fmpz_neg(n, n);
    *e = ex - frac;
    return 1;
}

/* A ball containing n 10^e: exact when n 10^e is a dyadic number (the
   precision holds n 5^|e|), unless |e| is absurdly large. */
static void decimal_arb(arb_t P, const fmpz_t n, slong e)
{
    ulong k = e < 0 ? -(ulong) e : (ulong) e;
    slong prec = fmpz_bits(n) + 64 + (k < (UWORD(1) << 20) ? 3 * (slong) k : 64);
    arb_t t;
    arb_init(t);
    arb_set_fmpz(P, n);
    arb_ui_pow_ui(t, 10, k, prec);
    if (e >= 0)
        arb_mul(P, P, t, prec);
    else
        arb_div(P, P, t, prec);
    arb_clear(t);
}

/* The decimal d.dd e+-XX (the style of %.2e) of an upper bound of r: the
   3-digit mantissa is rounded up, so the printed number is >= r. */
static char *mag_str_up(const mag_t r)
{
    char *s;
    if (mag_is_inf(r))
    {
        s = flint_malloc(4);
        strcpy(s, "inf");
        return s;
    }
    if (mag_is_zero(r))
    {
        s = flint_malloc(9);
        strcpy(s, "0.00e+00");
        return s;
    }
    arb_t t, p10;
    arf_t u;
    fmpz_t M;
    arb_init(t); arb_init(p10);
    arf_init(u);
    fmpz_init(M);
    /* a first guess of E = floor(log10 r) from the binary exponent; corrected below */
    double l2 = fmpz_get_d(MAG_EXPREF(r)) + log2((double) MAG_MAN(r) / (double) (UWORD(1) << MAG_BITS));
    slong E = (slong) floor(l2 * 0.30102999566398120);
    for (int iter = 0; iter < 8; iter++)
    {
        /* M = ceil of an upper bound of r 10^(2 - E) */
        slong k = 2 - E;
        arf_set_mag(arb_midref(t), r);
        mag_zero(arb_radref(t));
        arb_ui_pow_ui(p10, 10, k < 0 ? -(ulong) k : (ulong) k, 128);
        if (k >= 0)
            arb_mul(t, t, p10, 128);
        else
            arb_div(t, t, p10, 128);
        arb_get_ubound_arf(u, t, 128);
        arf_get_fmpz(M, u, ARF_RND_CEIL);
        if (fmpz_cmp_ui(M, 100) < 0)
            E--;
        else if (fmpz_cmp_ui(M, 1000) > 0)
            E++;
        else
            break;
    }
    if (fmpz_cmp_ui(M, 1000) == 0)
    {
        /* r <= 1000 10^(E - 2) = 1.00 10^(E + 1) */
        fmpz_set_ui(M, 100);
        E++;
    }
    if (fmpz_cmp_ui(M, 100) < 0 || fmpz_cmp_ui(M, 1000) > 0)
    {
        /* not reached for a finite nonzero r; stay on the safe side */
        s = flint_malloc(4);
        strcpy(s, "inf");
    }
    else
    {
        ulong m = fmpz_get_ui(M);
        s = flint_malloc(48);
        snprintf(s, 48, "%lu.%02lue%c%02ld", m / 100, m % 100, E < 0 ? '-' : '+', E < 0 ? -(long) E : (long) E);
    }
    arb_clear(t); arb_clear(p10);
    arf_clear(u);
    fmpz_clear(M);
    return s;
}

int foilx_arb_get_strs(char **mid, char **rad, const arb_t x, slong digits)
{
    char *m = mid_str(x, digits);
    fmpz_t n;
    slong e;
    mag_t b;
    fmpz_init(n);
    mag_init(b);
    if (!arf_is_finite(arb_midref(x)) || mag_is_inf(arb_radref(x)) || !decimal_parse(n, &e, m))
        mag_inf(b);
    else
    {
        /* b >= |printed midpoint - mid(x)| + rad(x), rounded up */
        arb_t P, c;
        arb_init(P); arb_init(c);
        decimal_arb(P, n, e);
        arf_set(arb_midref(c), arb_midref(x));
        arb_sub(P, P, c, FLINT_MAX(arb_bits(P), arf_bits(arb_midref(x))) + 64);
        arb_get_mag(b, P);
        mag_add(b, b, arb_radref(x));
        arb_clear(P); arb_clear(c);
    }
    int finite = !mag_is_inf(b);
    if (rad != NULL)
        *rad = mag_str_up(b);
    if (mid != NULL)
        *mid = m;
    else
        flint_free(m);
    fmpz_clear(n);
    mag_clear(b);
    return finite;
}

char *foilx_arb_mid_str(const arb_t x, slong digits)
{
    return mid_str(x, digits);
}

char *foilx_arb_rad_str(const arb_t x, slong digits)
{
    char *r;
    foilx_arb_get_strs(NULL, &r, x, digits);
    return r;
}

double foilx_wall_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
