/* foilx orbit --certify: the validated integrator (dyn_valid.h, CERTIFIED).
   Not a client of the public API: the validated integration is internal
   (notes/api.md). */
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "dyn_valid.h"
#include "orbit_certify.h"
#include "output.h"

static void print_ball(FILE *fp, const char *name, const arb_t x, int json)
{
    char *m = foilx_arb_mid_str(x, 17), *r = foilx_arb_rad_str(x, 17);
    if (json)
        fprintf(fp, "\"%s\": \"%s\", \"%s_radius\": \"%s\"", name, m, name, r);
    else
        fprintf(fp, "%s = %s +/- %s", name, m, r);
    flint_free(m);
    flint_free(r);
}

/* foilx orbit --certify: returns the exit status (0 decided, 1 undecided/failed, 2 usage). */
int orbit_certify_run(cli_t c, const foilx_params *p, double tmax)
{
    static const char *names[4] = { "x0", "y0", "px0", "py0" };
    static const char *sn[4] = { "x", "y", "px", "py" };
    arb_struct s[4];
    fmpq_t q;
    dyn_valid_opts_t o;
    dyn_valid_result_t res;
    int json = cli_has(c, "json"), status = 2;
    fmpq_init(q);
    for (int i = 0; i < 4; i++)
        arb_init(s + i);
    for (int i = 0; i < 4; i++)
    {
        if (!foilx_rational_parse(q, cli_str(c, names[i], "0")))
        {
            cli_error(c, "--%s %s: not a number", names[i], cli_str(c, names[i], "0"));
            goto out;
        }
        arb_set_fmpq(s + i, q, 128);
    }
    const char *meth;
    if (!cli_choice(&meth, c, "valid-method", "auto", "auto|direct|lohner"))
        goto out;
    dyn_valid_opts_init(o);
    o->tmax = tmax;
    if (strcmp(meth, "auto"))
        dyn_valid_method_from_name(&o->method, meth);
    dyn_valid_result_init(res);
    double t0 = foilx_wall_seconds();
    int st = dyn_valid_outcome(res, p, s, o);
    /* auto: the Lohner method where the direct enclosure outgrew (long runs) */
    if (!strcmp(meth, "auto") && st == DYN_VALID_UNDECIDED && res->reason != NULL
        && (strstr(res->reason, "max_rad") || strstr(res->reason, "underflow")))
    {
        o->method = DYN_VALID_LOHNER;
        st = dyn_valid_outcome(res, p, s, o);
    }
    double secs = foilx_wall_seconds() - t0;
    int decided = st <= DYN_VALID_ESCAPES;
    FILE *fp = stdout;
    if (json)
    {
        fprintf(fp, "{\"command\": \"orbit --certify\", \"certified\": %s, \"outcome\": \"%s\", \"reason\": ",
                decided ? "true" : "false", dyn_valid_status_name(st));
        if (res->reason)
            foilx_json_string(fp, res->reason);
        else
            fprintf(fp, "null");
        fprintf(fp, ",\n  \"parameters\": {\"a\": \"%s\", \"q1\": \"%s\", \"q2\": \"%s\", \"R\": \"%s\", "
                    "\"rho\": \"%s\", \"m\": \"%s\"},\n  ", p->a_text, p->q1_text, p->q2_text, p->R_text,
                p->rho_text, p->m_text);
        print_ball(fp, st == DYN_VALID_FALLS_LEFT || st == DYN_VALID_FALLS_RIGHT ? "contact_time" : "time",
                   res->t, 1);
        fprintf(fp, ",\n  ");
        print_ball(fp, "H", res->H0, 1);
        fprintf(fp, ",\n  \"state_time\": ");
        {
            /* t_state is an exact dyadic number: its decimal (rounded) and its exact value */
            char *m = foilx_arb_mid_str(res->t_state, 30);
            fmpz_t man, ex;
            fmpz_init(man);
            fmpz_init(ex);
            arf_get_fmpz_2exp(man, ex, arb_midref(res->t_state));
            char *ms = fmpz_get_str(NULL, 10, man), *es = fmpz_get_str(NULL, 10, ex);
            fprintf(fp, "\"%s\", \"state_time_exact\": \"%s*2^%s\", \"state\": {", m, ms, es);
            flint_free(ms);
            flint_free(es);
            fmpz_clear(man);
            fmpz_clear(ex);
            flint_free(m);
        }
        for (int i = 0; i < 4; i++)
        {
            print_ball(fp, sn[i], res->s + i, 1);
            fprintf(fp, i < 3 ? ", " : "},\n  ");
        }
        fprintf(fp, "\"annulus_gap\": %.17g, \"escape_radius\": %.17g, \"steps\": %ld, \"order\": %ld, "
                    "\"prec\": %ld, \"method\": \"%s\", \"seconds\": %.6f}\n", res->gap, res->r_esc, res->nsteps,
                (long) o->order, (long) o->prec, dyn_valid_method_name(o->method), secs);
    }
    else
    {
        fprintf(fp, "# foilx orbit --certify: validated Taylor integration in Arb balls (%s method, order %ld, %ld bits), "
                    "CERTIFIED unless undecided\n", dyn_valid_method_name(o->method), (long) o->order, (long) o->prec);
        fprintf(fp, "# parameters (exact rationals) a=%s q1=%s q2=%s R=%s rho=%s m=%s; initial state exact decimals\n",
                p->a_text, p->q1_text, p->q2_text, p->R_text, p->rho_text, p->m_text);
        fprintf(fp, "energy: ");
        print_ball(fp, "H", res->H0, 0);
        fprintf(fp, "\noutcome: %s%s%s%s\n", dyn_valid_status_name(st), decided ? " (certified)" : "",
                res->reason ? " - " : "", res->reason ? res->reason : "");
        if (st == DYN_VALID_FALLS_LEFT || st == DYN_VALID_FALLS_RIGHT)
        {
            fprintf(fp, "contact time (the foil touches the circle): ");
            print_ball(fp, "t", res->t, 0);
            fprintf(fp, "\n  the momentum is unbounded at the contact; state enclosure at the last validated time,\n"
                        "  inside the annulus d <= R (1 + %g) moving inwards:\n", res->gap);
        }
        else if (st == DYN_VALID_ESCAPES)
            fprintf(fp, "escape proven: |z| >= %g with z.p > 0 and H > 0 (never returns); state there:\n", res->r_esc);
        else
            fprintf(fp, "last validated state:\n");
        {
            char *m = foilx_arb_mid_str(res->t_state, 30);
            fprintf(fp, "  t = %s (an exact dyadic number, shown to 30 digits)\n", m);
            flint_free(m);
        }
        for (int i = 0; i < 4; i++)
        {
            fprintf(fp, "  ");
            print_ball(fp, sn[i], res->s + i, 0);
            fprintf(fp, "\n");
        }
        fprintf(fp, "steps: %ld validated, %.3f s\n", res->nsteps, secs);
    }
    status = decided ? 0 : 1;
    dyn_valid_result_clear(res);
out:
    fmpq_clear(q);
    for (int i = 0; i < 4; i++)
        arb_clear(s + i);
    return status;
}

