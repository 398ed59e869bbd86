#include <errno.h>
#include <math.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include "output.h"

#define MAX_OPEN 64

/* Temporary files currently open or pending in a group, for the signal
   handler. */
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

void foilx_outfile_remove_all(void)
{
    for (int i = 0; i < MAX_OPEN; i++)
        if (open_tmp[i] != NULL)
            unlink(open_tmp[i]);
}

static void on_signal(int sig)
{
    foilx_outfile_remove_all();
    _exit(128 + sig);
}

void foilx_signals_install(void)
{
    static const int sigs[] = { SIGINT, SIGTERM, SIGHUP, SIGPIPE };
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
        sigaddset(&sa.sa_mask, sigs[i]);
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
        sigaction(sigs[i], &sa, NULL);
}

/* Files of an open group, complete and waiting for group_end. */
static struct
{
    char *tmp, *path, *buf;
    size_t len;
}
pending[MAX_OPEN];
static int npending, group_open;

static char *dup_str(const char *s)
{
    char *d = malloc(strlen(s) + 1);
    if (d != NULL)
        strcpy(d, s);
    return d;
}

/* The directory part of path ("." if none), malloc'ed. */
static char *dir_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    if (slash == NULL)
        return dup_str(".");
    if (slash == path)
        return dup_str("/");
    char *d = malloc((size_t) (slash - path) + 1);
    if (d != NULL)
    {
        memcpy(d, path, (size_t) (slash - path));
        d[slash - path] = '\0';
    }
    return d;
}

static void outfile_free(foilx_outfile_t o)
{
    if (o->tmp != NULL)
        unregister_tmp(o->tmp);
    free(o->tmp);
    free(o->path);
    free(o->buf);
    o->tmp = o->path = o->buf = NULL;
    o->fp = NULL;
}

/* Sets o->path (resolved), o->tmp (created, open as fd) or o->direct.
   Returns the open file descriptor, or -1 with errno set. */
static int outfile_prepare(foilx_outfile_t o, const char *path, int probe)
{
    struct stat st;
    int exists = 0, fd;
    if (*path == '\0')
    {
        errno = ENOENT;
        return -1;
    }
    if (lstat(path, &st) == 0)
    {
        exists = 1;
        if (S_ISLNK(st.st_mode))
        {
            /* Write the symlink's target, never replace the link. */
            o->path = realpath(path, NULL);
            if (o->path == NULL)
                return -1;   /* dangling or looping: refused */
            if (stat(o->path, &st) != 0)
                exists = 0;
        }
    }
    else if (errno != ENOENT)
        return -1;
    if (o->path == NULL && (o->path = dup_str(path)) == NULL)
    {
        errno = ENOMEM;
        return -1;
    }
    if (exists && S_ISDIR(st.st_mode))
    {
        errno = EISDIR;
        return -1;
    }
    if (exists && !S_ISREG(st.st_mode))
    {
        /* A device, FIFO or socket: write through, never replace it. */
        o->direct = 1;
        if (probe)
            return access(o->path, W_OK) == 0 ? 0 : -1;
        return open(o->path, O_WRONLY | O_TRUNC | O_CLOEXEC);
    }
    char *dir = dir_of(o->path);
    if (dir == NULL || (o->tmp = malloc(strlen(dir) + 16)) == NULL)
    {
        free(dir);
        errno = ENOMEM;
        return -1;
    }
    strcpy(o->tmp, dir);
    strcat(o->tmp, "/.foilx.XXXXXX");
    free(dir);
    register_tmp(o->tmp);   /* before it exists: a signal then unlinks nothing */
    fd = mkstemp(o->tmp);
    if (fd < 0)
    {
        int e = errno;
        unregister_tmp(o->tmp);
        free(o->tmp);
        o->tmp = NULL;
        errno = e;
        return -1;
    }
    /* The permissions a new file would get (or the old file's). */
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, exists ? (st.st_mode & 07777) : (0666 & ~mask));
    return fd;
}

FILE *foilx_outfile_open(foilx_outfile_t o, const char *path)
{
    memset(o, 0, sizeof *o);
    if (path == NULL || !strcmp(path, "-"))
    {
        o->fp = open_memstream(&o->buf, &o->len);
        return o->fp;
    }
    int fd = outfile_prepare(o, path, 0);
    if (fd >= 0)
        o->fp = fdopen(fd, "w");
    if (o->fp == NULL)
    {
        int e = errno;
        if (fd >= 0)
            close(fd);
        if (o->tmp != NULL)
            unlink(o->tmp);
        outfile_free(o);
        errno = e;
        return NULL;
    }
    return o->fp;
}

int foilx_outfile_probe(const char *path)
{
    foilx_outfile_t o;
    memset(o, 0, sizeof *o);
    if (path == NULL || !strcmp(path, "-"))
        return 0;
    int fd = outfile_prepare(o, path, 1), e = errno;
    if (fd >= 0 && !o->direct)
        close(fd);
    if (o->tmp != NULL)
        unlink(o->tmp);
    outfile_free(o);
    errno = e;
    return fd >= 0 ? 0 : -1;
}

int foilx_outfile_open_named(foilx_outfile_t o, const char *path)
{
    memset(o, 0, sizeof *o);
    if (path == NULL || !strcmp(path, "-"))
    {
        errno = EINVAL;
        return -1;
    }
    int fd = outfile_prepare(o, path, 0);
    if (fd < 0 || close(fd) != 0)
    {
        int e = errno;
        if (o->tmp != NULL)
            unlink(o->tmp);
        outfile_free(o);
        errno = e;
        return -1;
    }
    return 0;
}

/* fflush + ferror + fclose, every one checked. */
static int close_checked(FILE *fp)
{
    int bad = fflush(fp) != 0, e = errno;
    if (ferror(fp))
    {
        bad = 1;
        if (e == 0)
            e = EIO;
    }
    if (fclose(fp) != 0 && !bad)
    {
        bad = 1;
        e = errno;
    }
    if (bad)
        errno = e ? e : EIO;
    return bad ? -1 : 0;
}

int foilx_stdout_check(void)
{
    int bad = fflush(stdout) != 0, e = errno;
    if (ferror(stdout))
    {
        bad = 1;
        if (e == 0)
            e = EIO;
    }
    if (bad)
        errno = e ? e : EIO;
    return bad ? -1 : 0;
}

static int print_buffer(const char *buf, size_t len)
{
    if (len > 0 && fwrite(buf, 1, len, stdout) != len)
        return -1;
    return foilx_stdout_check();
}

int foilx_outfile_commit(foilx_outfile_t o)
{
    int status = 0, e = 0;
    if (o->fp == NULL && o->tmp == NULL && o->path == NULL)
    {
        errno = EINVAL;   /* nothing open */
        return -1;
    }
    if (o->fp != NULL && close_checked(o->fp) != 0)
    {
        status = -1;
        e = errno;
    }
    o->fp = NULL;
    if (status == 0 && group_open && npending < MAX_OPEN && (o->tmp != NULL || o->path == NULL))
    {
        /* complete and checked: land with the rest of the group */
        pending[npending].tmp = o->tmp;
        pending[npending].path = o->path;
        pending[npending].buf = o->buf;
        pending[npending].len = o->len;
        npending++;
        o->tmp = o->path = o->buf = NULL;
        return 0;
    }
    if (status == 0)
    {
        if (o->path == NULL)
            status = print_buffer(o->buf, o->len);
        else if (o->tmp != NULL)
            status = rename(o->tmp, o->path);
        if (status != 0)
            e = errno;
    }
    if (status != 0 && o->tmp != NULL)
        unlink(o->tmp);
    outfile_free(o);
    if (status != 0)
        errno = e ? e : EIO;
    return status;
}

void foilx_outfile_abort(foilx_outfile_t o)
{
    if (o->fp != NULL)
        fclose(o->fp);
    o->fp = NULL;
    if (o->tmp != NULL)
        unlink(o->tmp);
    outfile_free(o);
}

void foilx_outfile_group_begin(void)
{
    group_open = 1;
    npending = 0;
}

int foilx_outfile_group_end(int commit)
{
    int status = 0, e = 0;
    group_open = 0;
    for (int i = 0; i < npending; i++)
    {
        if (commit && status == 0)
        {
            if (pending[i].path == NULL)
                status = print_buffer(pending[i].buf, pending[i].len);
            else
                status = rename(pending[i].tmp, pending[i].path);
            if (status != 0)
                e = errno;
        }
        if (pending[i].tmp != NULL)
        {
            if (!commit || status != 0)
                unlink(pending[i].tmp);
            unregister_tmp(pending[i].tmp);
        }
        free(pending[i].tmp);
        free(pending[i].path);
        free(pending[i].buf);
    }
    npending = 0;
    if (status != 0)
        errno = e ? e : EIO;
    return status;
}

/* The canonical name of path: realpath if it exists, else its directory's
   realpath and its last component. malloc'ed, or NULL. */
static char *canonical(const char *path)
{
    char *r = realpath(path, NULL);
    if (r != NULL)
        return r;
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    char *dir = dir_of(path), *rd = dir ? realpath(dir, NULL) : NULL;
    free(dir);
    if (rd == NULL)
        return dup_str(path);
    r = malloc(strlen(rd) + strlen(base) + 2);
    if (r != NULL)
        sprintf(r, "%s/%s", rd, base);
    free(rd);
    return r;
}

int foilx_path_same(const char *a, const char *b)
{
    struct stat sa, sb;
    int same;
    if (a == NULL || b == NULL)
        return 0;
    if (!strcmp(a, "-") || !strcmp(b, "-"))
        return !strcmp(a, b);
    if (stat(a, &sa) == 0 && stat(b, &sb) == 0)
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    char *ca = canonical(a), *cb = canonical(b);
    same = ca != NULL && cb != NULL && !strcmp(ca, cb);
    free(ca);
    free(cb);
    return same;
}

int foilx_mkdir_p(const char *path)
{
    char buf[4096];
    size_t n = strlen(path);
    if (n == 0 || n >= sizeof buf)
    {
        errno = n ? ENAMETOOLONG : ENOENT;
        return -1;
    }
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
    if (stat(path, &st) != 0)
        return -1;
    if (!S_ISDIR(st.st_mode))
    {
        errno = ENOTDIR;
        return -1;
    }
    return 0;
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
