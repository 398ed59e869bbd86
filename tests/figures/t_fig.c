/* fig: the device follows the extension, the file appears whole (magic bytes),
   no temporary file is left, and unsupported formats are refused. */
#include <string.h>
#include <unistd.h>
#include <plplot/plplot.h>
#include "harness.h"
#include "fig.h"

static int starts_with(const char *path, const char *magic, size_t n)
{
    char buf[16] = { 0 };
    FILE *fp = fopen(path, "rb");
    if (fp == NULL)
        return 0;
    size_t got = fread(buf, 1, n, fp);
    fclose(fp);
    return got == n && memcmp(buf, magic, n) == 0;
}

int main(void)
{
    const char *ext[3] = { "png", "svg", "pdf" };
    const char *magic[3] = { "\x89PNG", "<?xml", "%PDF" };
    char dir[] = "/tmp/foilx_t_fig_XXXXXX", path[128], msg[256];
    TEST_CHECK(mkdtemp(dir) != NULL, "mkdtemp");
    for (int i = 0; i < 3; i++)
    {
        fig_t f;
        PLFLT x[3] = { 0, 1, 2 }, y[3] = { 0, 1, 0 };
        snprintf(path, sizeof path, "%s/plot.%s", dir, ext[i]);
        TEST_CHECK(fig_open(f, path, FIG_COLUMN_WIDTH, FIG_COLUMN_HEIGHT, msg, sizeof msg) == 0, "%s", msg);
        TEST_CHECK(access(path, F_OK) != 0, "%s exists before close", path);
        plenv(0, 2, 0, 1, 0, 0);
        pllab("x", "y", "test");
        plline(3, x, y);
        TEST_CHECK(fig_close(f) == 0, "close %s", path);
        TEST_CHECK(starts_with(path, magic[i], strlen(magic[i])), "%s is not a %s file", path, ext[i]);
        unlink(path);
    }
    {
        fig_t f;
        snprintf(path, sizeof path, "%s/plot.bmp", dir);
        TEST_CHECK(fig_open(f, path, 100, 100, msg, sizeof msg) == -1 && strstr(msg, "unsupported"), "bmp refused");
    }
    TEST_CHECK(rmdir(dir) == 0, "directory %s not empty: a temporary file was left", dir);
    return foilx_test_finish("t_fig");
}
