#include <errno.h>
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

char *foilx_arb_mid_str(const arb_t x, slong digits)
{
    arb_t m;
    char *s;
    arb_init(m);
    /* A midpoint far below the radius is noise (e.g. 3e-40 +/- 1e-18 for a
       point on x = 0): print it as 0. |mid| < rad/256 keeps "0 +/- radius"
       an enclosure, since foilx_arb_rad_str rounds the radius up by > 0.4%. */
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

char *foilx_arb_rad_str(const arb_t x)
{
    /* mag_get_d is an upper bound; the factor 1.01 keeps the 3-digit
       rounding of %.2e above it. */
    char *s = flint_malloc(32);
    double d = mag_get_d(arb_radref(x));
    if (mag_is_inf(arb_radref(x)))
        snprintf(s, 32, "inf");
    else
        snprintf(s, 32, "%.2e", d * 1.01);
    return s;
}

double foilx_wall_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
