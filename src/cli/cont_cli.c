#include <errno.h>
#include <string.h>
#include "cont_cli.h"

static int opt_index(const cli_t c, const char *name)
{
    for (int i = 0; i < c->nopts; i++)
        if (!strcmp(c->opts[i].name, name))
            return i;
    return -1;
}

int cont_cli_params_range(foilx_params_t p, fmpq_t lo, fmpq_t hi, cont_param *param, cli_t c,
                          const char *def_range)
{
    const char *pname;
    char buf[128], msg[256];
    if (!cli_choice(&pname, c, "param", "a", "a|q1|q2"))
        return 0;
    *param = !strcmp(pname, "a") ? CONT_PARAM_A : !strcmp(pname, "q1") ? CONT_PARAM_Q1 : CONT_PARAM_Q2;
    double d;
    if (!cli_range(lo, hi, c, pname, def_range)
        || !cli_q_double(&d, c, pname, cli_str(c, pname, def_range), lo)
        || !cli_q_double(&d, c, pname, cli_str(c, pname, def_range), hi))
        return 0;
    int k = opt_index(c, pname);
    if (k < 0)
        return 0;
    const char *saved = c->value[k];
    int saved_given = c->given[k];
    c->given[k] = 1;
    /* validate both ends as ordinary parameter values */
    for (int end = 1; end >= 0; end--)
    {
        char *s = fmpq_get_str(NULL, 10, end ? hi : lo);
        snprintf(buf, sizeof buf, "%s", s);
        flint_free(s);
        c->value[k] = buf;
        int ok = cli_params(p, c);
        if (!ok)
        {
            c->value[k] = saved;
            c->given[k] = saved_given;
            return 0;
        }
    }
    c->value[k] = saved;
    c->given[k] = saved_given;
    if (*param != CONT_PARAM_A)
    {
        const fmpq *other = *param == CONT_PARAM_Q1 ? p->q2 : p->q1;
        if (fmpq_is_zero(other) && fmpq_sgn(lo) <= 0 && fmpq_sgn(hi) >= 0)
        {
            snprintf(msg, sizeof msg, "--%s %s: the range meets q1 = q2 = 0", pname, cli_show(cli_str(c, pname, def_range)));
            cli_error(c, "%s", msg);
            return 0;
        }
    }
    return 1;
}

void cont_cli_params_text(char *buf, size_t n, const foilx_params_t p, cont_param param,
                          const cli_t c)
{
    const char *names[6] = { "a", "q1", "q2", "R", "rho", "m" };
    const char *vals[6];
    for (int i = 0; i < 6; i++)
        vals[i] = cli_param_text(c, p, names[i]);
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; i < 6; i++)
    {
        const char *v = vals[i];
        if (i == (int) param)
            v = cli_str(c, names[i], v);
        used += snprintf(buf + used, used < n ? n - used : 0, "%s%s=%s", i ? " " : "", names[i], v);
    }
    if (used < n)
        snprintf(buf + used, n - used, " (exact rationals)");
}

void cont_cli_opts(cont_opts_t o, const cli_t c, cont_param param, const fmpq_t lo, const fmpq_t hi)
{
    cont_opts_init(o);
    o->param = param;
    cli_q_double(&o->lo, c, "range", "", lo);
    cli_q_double(&o->hi, c, "range", "", hi);
}
