#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <plplot/plplot.h>
#include "fig.h"

static char last_error[1024];
static fig_struct *current;   /* the figure PLplot draws, for the exit handler */

const char *fig_error(void)
{
    return last_error;
}

const char *fig_device_for_path(const char *path)
{
    const char *dot = strrchr(path, '.');
    if (dot == NULL)
        return NULL;
    if (!strcmp(dot, ".png"))
        return "pngcairo";
    if (!strcmp(dot, ".svg"))
        return "svgcairo";
    if (!strcmp(dot, ".pdf"))
        return "pdfcairo";
    return NULL;
}

void fig_palette_print(void)
{
    plscol0(0, 255, 255, 255);   /* background */
    plscol0(1, 0, 0, 0);
    plscol0(2, 80, 80, 80);
    plscol0(3, 150, 150, 150);
    plscol0(4, 210, 210, 210);
    plscol0(5, 200, 0, 0);
    plscol0(6, 0, 70, 200);
    plscol0(7, 0, 140, 60);
    plscol0(8, 230, 140, 0);
}

/* Standard error back from the capture file; returns the captured stream
   (rewound), or NULL. */
static FILE *release_stderr(fig_struct *f)
{
    FILE *cap = f->captured;
    if (f->saved_stderr >= 0)
    {
        fflush(stderr);
        dup2(f->saved_stderr, 2);
        close(f->saved_stderr);
        f->saved_stderr = -1;
    }
    f->captured = NULL;
    if (cap != NULL)
        rewind(cap);
    return cap;
}

/* Reads what PLplot printed: returns 1 if it reported an error or a warning
   (its message, one line, into msg); other lines go on to standard error. */
static int plplot_complained(FILE *cap, char *msg, size_t len)
{
    char line[1024];
    int bad = 0, want = 0;
    msg[0] = '\0';
    if (cap == NULL)
        return 0;
    while (fgets(line, sizeof line, cap) != NULL)
    {
        line[strcspn(line, "\n")] = '\0';
        if (!strncmp(line, "*** PLPLOT", 10))
        {
            bad = 1;
            want = msg[0] == '\0';
            continue;
        }
        if (line[0] == '\0')
            continue;
        if (want)
        {
            snprintf(msg, len, "%.400s", line);
            want = 0;
        }
        else if (!bad)
            fprintf(stderr, "%s\n", line);
    }
    fclose(cap);
    return bad;
}

static int on_plexit(const char *message)
{
    fig_struct *f = current;
    if (f != NULL)
    {
        FILE *cap = release_stderr(f);
        if (cap != NULL)
            fclose(cap);
    }
    foilx_outfile_remove_all();
    fprintf(stderr, "foilx: PLplot failed: %s\n", message);
    fflush(stderr);
    _exit(1);
}

static void on_plabort(const char *message)
{
    (void) message;   /* PLplot prints it too: read back from the capture */
}

int fig_open(fig_t f, const char *path, int width, int height, char *msg, size_t msg_len)
{
    const char *dev = fig_device_for_path(path);
    char geom[64];
    f->open = 0;
    f->saved_stderr = -1;
    f->captured = NULL;
    f->device = dev;
    memset(&f->out, 0, sizeof f->out);
    if (dev == NULL)
    {
        snprintf(last_error, sizeof last_error, "%s: unsupported figure format (use .png, .svg or .pdf)", path);
        snprintf(msg, msg_len, "%s", last_error);
        return -1;
    }
    /* PLplot opens the file itself, by name. */
    if (foilx_outfile_open_named(&f->out, path) != 0)
    {
        snprintf(last_error, sizeof last_error, "%s: cannot be written (%s)", path, strerror(errno));
        snprintf(msg, msg_len, "%s", last_error);
        return -1;
    }
    fflush(stderr);
    f->captured = tmpfile();
    if (f->captured != NULL && (f->saved_stderr = dup(2)) >= 0)
        dup2(fileno(f->captured), 2);
    current = f;
    plsexit(on_plexit);
    plsabort(on_plabort);
    plsdev(dev);
    plsfnam(f->out.tmp != NULL ? f->out.tmp : f->out.path);
    snprintf(geom, sizeof geom, "%dx%d", width, height);
    plsetopt("geometry", geom);
    plscolbg(255, 255, 255);
    plinit();
    fig_palette_print();
    plcol0(1);
    plfont(1);
    f->open = 1;
    return 0;
}

/* 1 if the file ends as a complete file of its format should. */
static int file_complete(const char *path, const char *dev)
{
    FILE *fp = fopen(path, "rb");
    char tail[2048];
    long size;
    size_t n;
    int ok = 0;
    if (fp == NULL)
        return 0;
    if (fseek(fp, 0, SEEK_END) != 0 || (size = ftell(fp)) <= 0)
    {
        fclose(fp);
        return 0;
    }
    n = size < (long) sizeof tail ? (size_t) size : sizeof tail;
    if (fseek(fp, size - (long) n, SEEK_SET) == 0 && fread(tail, 1, n, fp) == n)
    {
        if (!strcmp(dev, "pngcairo"))
            ok = n >= 12 && !memcmp(tail + n - 12, "\0\0\0\0IEND\xae\x42\x60\x82", 12);
        else
        {
            /* the marker, then only white space */
            const char *mark = !strcmp(dev, "svgcairo") ? "</svg>" : "%%EOF";
            size_t m = strlen(mark), e = n;
            while (e > 0 && (tail[e - 1] == '\n' || tail[e - 1] == '\r' || tail[e - 1] == ' '))
                e--;
            ok = e >= m && !memcmp(tail + e - m, mark, m);
        }
    }
    fclose(fp);
    return ok;
}

int fig_close(fig_t f)
{
    char why[512];
    const char *path;
    if (!f->open)
    {
        snprintf(last_error, sizeof last_error, "the figure is not open");
        return -1;
    }
    path = f->out.path;
    plend1();
    f->open = 0;
    current = NULL;
    if (plplot_complained(release_stderr(f), why, sizeof why))
    {
        snprintf(last_error, sizeof last_error, "%s: PLplot could not draw it: %s", path,
                 why[0] ? why : "(no message)");
        foilx_outfile_abort(&f->out);
        return -1;
    }
    if (f->out.tmp != NULL && !file_complete(f->out.tmp, f->device))
    {
        snprintf(last_error, sizeof last_error, "%s: write failed (the file is incomplete; disk full?)", path);
        foilx_outfile_abort(&f->out);
        return -1;
    }
    char *target = malloc(strlen(path) + 1);
    if (target != NULL)
        strcpy(target, path);
    if (foilx_outfile_commit(&f->out) != 0)
    {
        snprintf(last_error, sizeof last_error, "%s: write failed (%s)", target ? target : "figure",
                 strerror(errno));
        free(target);
        return -1;
    }
    free(target);
    return 0;
}

void fig_abort(fig_t f)
{
    if (f->open)
        plend1();
    f->open = 0;
    current = NULL;
    FILE *cap = release_stderr(f);
    if (cap != NULL)
    {
        char why[512];
        plplot_complained(cap, why, sizeof why);
    }
    foilx_outfile_abort(&f->out);
}
