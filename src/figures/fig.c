#include <stdio.h>
#include <string.h>
#include <plplot/plplot.h>
#include "fig.h"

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

int fig_open(fig_t f, const char *path, int width, int height, char *msg, size_t msg_len)
{
    const char *dev = fig_device_for_path(path);
    char geom[64];
    f->open = 0;
    if (dev == NULL)
    {
        snprintf(msg, msg_len, "%s: unsupported figure format (use .png, .svg or .pdf)", path);
        return -1;
    }
    FILE *fp = foilx_outfile_open(&f->out, path);
    if (fp == NULL)
    {
        snprintf(msg, msg_len, "%s: cannot be written", path);
        return -1;
    }
    /* PLplot opens the file itself, by name. */
    fclose(fp);
    f->out.fp = NULL;
    plsdev(dev);
    plsfnam(f->out.tmp);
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

int fig_close(fig_t f)
{
    int status;
    if (!f->open)
        return -1;
    plend1();
    f->open = 0;
    /* Reopen our handle so commit renames the finished file. */
    f->out.fp = fopen(f->out.tmp, "a");
    if (f->out.fp == NULL)
    {
        foilx_outfile_abort(&f->out);
        return -1;
    }
    status = foilx_outfile_commit(&f->out);
    return status;
}

void fig_abort(fig_t f)
{
    if (f->open)
        plend1();
    f->open = 0;
    foilx_outfile_abort(&f->out);
}
