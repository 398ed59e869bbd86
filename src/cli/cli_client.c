/* The helpers of cli_client.h over the command line's internal ones: the
   public parameter set is the library's struct behind a pointer
   (notes/api.md, "Parameters"), so the option reader serves both. */
#include <errno.h>
#include <stdlib.h>
#include "cli.h"
#include "cli_client.h"
#include "output.h"

foilx_params *cli_params_new(const cli_t c)
{
    foilx_params *p = foilx_params_new();
    if (p == NULL)
    {
        cli_error(c, "out of memory");
        return NULL;
    }
    if (!cli_params(p, c))
    {
        foilx_params_free(p);
        return NULL;
    }
    return p;
}

const char *cli_param_given(const cli_t c, const foilx_params *p, const char *name)
{
    return cli_param_text(c, p, name);
}

struct cli_out_struct { foilx_outfile_t f; };

FILE *cli_out_open(cli_out **o, const char *path)
{
    *o = malloc(sizeof **o);
    if (*o == NULL)
        return NULL;
    FILE *fp = foilx_outfile_open((*o)->f, path);
    if (fp == NULL)
    {
        free(*o);
        *o = NULL;
    }
    return fp;
}

int cli_out_commit(cli_out *o)
{
    int r = foilx_outfile_commit(o->f), e = errno;
    free(o);
    errno = e;
    return r;
}

void cli_out_abort(cli_out *o)
{
    foilx_outfile_abort(o->f);
    free(o);
}

void cli_out_group_begin(void)
{
    foilx_outfile_group_begin();
}

int cli_out_group_end(int commit)
{
    return foilx_outfile_group_end(commit);
}

void cli_json_string(FILE *fp, const char *s)
{
    foilx_json_string(fp, s);
}

void cli_print_ball(FILE *fp, const char *fmt, const arb_t x, long digits)
{
    char *m = NULL, *r = NULL;
    foilx_ball_get_strs(&m, &r, x, digits);
    fprintf(fp, fmt, m != NULL ? m : "nan", r != NULL ? r : "inf");
    free(m);
    free(r);
}
