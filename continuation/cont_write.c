/* CSV and JSON output of a continuation run. */
#include <math.h>
#include "cont.h"
#include "output.h"

void cont_write_csv(FILE *fp, const cont_result_t r, cont_param param)
{
    fprintf(fp, "branch,index,%s,x,y,U,hess_eig0,hess_eig1,potential_type,phase_type,certified\n",
            cont_param_name(param));
    for (slong i = 0; i < r->nbranch; i++)
        for (slong j = 0; j < r->br[i].n; j++)
        {
            const cont_point_struct *p = r->br[i].pt + j;
            fprintf(fp, "%ld,%ld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s,%s,%s\n", (long) i, (long) j,
                    p->lambda, p->x, p->y, p->U, p->h[0], p->h[1], cont_pot_type_name(p->type),
                    cont_phase_type_name(p->type), p->certified > 0 ? "yes" : p->certified < 0 ? "no" : "");
        }
}

static void json_num(FILE *fp, double v)
{
    if (isfinite(v))
        fprintf(fp, "%.17g", v);
    else
        fprintf(fp, "null");
}

void cont_write_json(FILE *fp, const cont_result_t r, cont_param param, const char *params_text)
{
    fprintf(fp, "{\n  \"method\": \"pseudo-arclength continuation in double precision (heuristic, not certified)\",\n");
    fprintf(fp, "  \"parameter\": \"%s\",\n  \"parameters\": ", cont_param_name(param));
    foilx_json_string(fp, params_text);
    fprintf(fp, ",\n  \"seeds\": %ld,\n  \"seeds_certified\": %s,\n  \"branches\": [\n", (long) r->nseeds,
            r->certified_seeds ? "true" : "false");
    for (slong i = 0; i < r->nbranch; i++)
    {
        const cont_branch_struct *b = r->br + i;
        fprintf(fp, "    {\"id\": %ld, \"from_special\": %d, \"end\": \"%s\", \"points\": [", (long) i,
                b->from_special, cont_special_kind_name(b->end));
        for (slong j = 0; j < b->n; j++)
        {
            const cont_point_struct *p = b->pt + j;
            fprintf(fp, "%s\n      {\"%s\": ", j ? "," : "", cont_param_name(param));
            json_num(fp, p->lambda);
            fprintf(fp, ", \"x\": ");
            json_num(fp, p->x);
            fprintf(fp, ", \"y\": ");
            json_num(fp, p->y);
            fprintf(fp, ", \"U\": ");
            json_num(fp, p->U);
            fprintf(fp, ", \"potential_type\": \"%s\", \"phase_type\": \"%s\"", cont_pot_type_name(p->type),
                    cont_phase_type_name(p->type));
            if (p->certified)
                fprintf(fp, ", \"krawczyk\": %s", p->certified > 0 ? "true" : "false");
            fprintf(fp, "}");
        }
        fprintf(fp, "]}%s\n", i + 1 < r->nbranch ? "," : "");
    }
    fprintf(fp, "  ],\n  \"special_points\": [\n");
    for (slong i = 0; i < r->nspecial; i++)
    {
        const cont_special_struct *s = r->sp + i;
        fprintf(fp, "    {\"kind\": \"%s\", \"%s\": ", cont_special_kind_name(s->kind), cont_param_name(param));
        json_num(fp, s->lambda);
        fprintf(fp, ", \"x\": ");
        json_num(fp, s->x);
        fprintf(fp, ", \"y\": ");
        json_num(fp, s->y);
        fprintf(fp, ", \"branch\": %d, \"refined\": %s, \"last_dlambda\": ", s->branch, s->refined ? "true" : "false");
        json_num(fp, s->dlambda);
        fprintf(fp, ", \"residual\": ");
        json_num(fp, s->residual);
        if (s->kind == CONT_SP_CONTACT)
        {
            fprintf(fp, ", \"circle\": \"%s\", \"gap\": ",
                    s->circle == 2 ? "both" : s->circle > 0 ? "right" : s->circle < 0 ? "left" : "none");
            json_num(fp, s->gap);
        }
        if (s->kind == CONT_SP_CONTACT || s->kind == CONT_SP_ESCAPE)
        {
            fprintf(fp, ", \"%s_end\": ", cont_param_name(param));
            json_num(fp, s->lambda_end);
        }
        fprintf(fp, ", \"note\": ");
        foilx_json_string(fp, s->note);
        fprintf(fp, "}%s\n", i + 1 < r->nspecial ? "," : "");
    }
    fprintf(fp, "  ]\n}\n");
}
