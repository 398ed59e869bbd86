/* The public certified bifurcation tables over bif_table_compute
   (continuation/cont_bif.h): the table is computed into the library's own
   type and copied into the public one. */
#include <stdlib.h>
#include <string.h>
#include <foilx/foilx_bifurcation.h>
#include "params.h"
#include "cont_bif.h"
#include "cont_atlas.h"
#include "api_internal.h"

static char *dup_text(const char *s)
{
    if (s == NULL || s[0] == '\0')
        return api_empty;
    char *r = malloc(strlen(s) + 1);
    if (r != NULL)
        strcpy(r, s);
    return r;
}

static void free_text(char *s)
{
    if (s != NULL && s != api_empty)
        free(s);
}

void foilx_bifurcation_init(foilx_bifurcation_t T)
{
    memset(T, 0, sizeof *T);
    fmpq_init(T->lo);
    fmpq_init(T->hi);
    fmpq_init(T->root_bound);
    T->reason = api_empty;
    T->claim_text = api_empty;
    T->tail_text = api_empty;
}

static void table_empty(foilx_bifurcation_t T)
{
    for (slong i = 0; i < T->ncrit; i++)
    {
        fmpz_poly_clear(T->crit[i].poly);
        arb_clear(T->crit[i].value);
        fmpq_clear(T->crit[i].lo);
        fmpq_clear(T->crit[i].hi);
        free_text(T->crit[i].closed_form);
        free_text(T->crit[i].origin);
        free_text(T->crit[i].at_text);
    }
    for (slong i = 0; i < T->ncell; i++)
    {
        fmpq_clear(T->cell[i].witness);
        free_text(T->cell[i].reason);
    }
    free(T->crit);
    free(T->cell);
    free_text(T->reason);
    free_text(T->claim_text);
    free_text(T->tail_text);
    T->crit = NULL;
    T->cell = NULL;
    T->ncrit = T->ncell = 0;
    T->reason = T->claim_text = T->tail_text = api_empty;
    T->claim_checked = T->claim_proven = 0;
    T->npolys = 0;
    T->tail_proven = 0;
    fmpq_zero(T->root_bound);
}

void foilx_bifurcation_clear(foilx_bifurcation_t T)
{
    table_empty(T);
    fmpq_clear(T->lo);
    fmpq_clear(T->hi);
    fmpq_clear(T->root_bound);
    memset(T, 0, sizeof *T);
}

void foilx_bifurcation_opts_init(foilx_bifurcation_opts_t o)
{
    bif_opts_t b;
    bif_opts_init(b);
    fmpq_init(o->lo);
    fmpq_init(o->hi);
    fmpq_set(o->lo, b->lo);
    fmpq_set(o->hi, b->hi);
    o->prec = b->prec;
    o->hi_inf = b->hi_inf;
    o->at_values = 1;
    bif_opts_clear(b);
}

void foilx_bifurcation_opts_clear(foilx_bifurcation_opts_t o)
{
    fmpq_clear(o->lo);
    fmpq_clear(o->hi);
}

static foilx_status refuse(foilx_bifurcation_t T, foilx_status st, const char *why)
{
    T->status = st;
    T->reason = dup_text(why);
    if (T->reason == NULL)
    {
        T->reason = api_empty;
        T->status = FOILX_ENOMEM;
    }
    return T->status;
}

/* the count at the critical value c itself (see foilx_critical_value_struct) */
/* the count at the critical value c itself (see foilx_critical_value_struct); 0: out of memory */
static int count_at_value(foilx_critical_value_struct *c, const bif_system_t S, const foilx_params *p, atlas_struct *A,
                          int *A_ready)
{
    atlas_count_struct r;
    char deg[240], why[240];
    int methods;
    atlas_value_count(&r, deg, sizeof deg, &methods, S, p, c->poly, c->value, A, A_ready);
    c->at_status = r.status == ATLAS_OK ? FOILX_OK : FOILX_UNDECIDED;
    if (r.status == ATLAS_OK)
    {
        c->at_n_axis = r.n_axis;
        c->at_n_off = r.n_off;
        c->at_n_saddle = r.n_saddle;
        c->at_n_max = r.n_max;
        c->at_n_min = r.n_min;
        c->at_n_degenerate = r.n_degenerate;
        snprintf(why, sizeof why, "%s", deg);
    }
    else
        snprintf(why, sizeof why, "not counted: %.200s", r.reason);
    c->at_n = c->at_n_axis + c->at_n_off;
    c->at_text = dup_text(why);
    if (c->at_text == NULL)
    {
        c->at_text = api_empty;
        return 0;
    }
    return 1;
}

foilx_status foilx_bifurcation_compute(foilx_bifurcation_t T, const foilx_params *p,
                                       const foilx_bifurcation_opts_t o)
{
    bif_opts_t b;
    bif_table_t R;
    char msg[320];
    int code;
    table_empty(T);
    bif_opts_init(b);
    if (o != NULL)
    {
        fmpq_set(b->lo, o->lo);
        fmpq_set(b->hi, o->hi);
        b->prec = o->prec;
        b->hi_inf = o->hi_inf != 0;
    }
    int at_values = o == NULL || o->at_values != 0;
    fmpq_set(T->lo, b->lo);
    fmpq_set(T->hi, b->hi);
    T->hi_inf = b->hi_inf;
    if (b->prec < BIF_PREC_MIN || b->prec > BIF_PREC_MAX)
    {
        bif_opts_clear(b);
        return refuse(T, FOILX_EOPTION, "the isolation precision must lie between 32 and 8192 bits");
    }
    if ((code = bif_params_check(msg, sizeof msg, p, b)) != FOILX_PARAMS_OK)
    {
        bif_opts_clear(b);
        return refuse(T, api_params_status(code), msg);
    }
    bif_table_init(R);
    bif_table_compute(R, p, b);
    bif_opts_clear(b);
    T->status = R->status == BIF_OK ? FOILX_OK : R->status == BIF_UNDECIDED ? FOILX_UNDECIDED : FOILX_EDOMAIN;
    T->seconds = R->seconds;
    T->crit = R->ncrit ? calloc((size_t) R->ncrit, sizeof *T->crit) : NULL;
    T->cell = R->ncell ? calloc((size_t) R->ncell, sizeof *T->cell) : NULL;
    if ((R->ncrit && T->crit == NULL) || (R->ncell && T->cell == NULL))
    {
        free(T->crit);
        free(T->cell);
        T->crit = NULL;
        T->cell = NULL;
        bif_table_clear(R);
        return refuse(T, FOILX_ENOMEM, "out of memory");
    }
    int nomem = 0;
    for (slong i = 0; i < R->ncrit; i++)
    {
        foilx_critical_value_struct *c = T->crit + i;
        fmpz_poly_init(c->poly);
        fmpz_poly_set(c->poly, R->crit[i].poly);
        arb_init(c->value);
        arb_set(c->value, R->crit[i].value);
        fmpq_init(c->lo);
        fmpq_init(c->hi);
        fmpq_set(c->lo, R->crit[i].lo);
        fmpq_set(c->hi, R->crit[i].hi);
        c->closed_form = dup_text(R->crit[i].closed);
        c->origin = dup_text(R->crit[i].origin);
        c->changes = R->ncell == R->ncrit + 1 && bif_table_value_changes(R, i);
        if (c->closed_form == NULL || c->origin == NULL)
        {
            nomem = 1;
            if (c->closed_form == NULL)
                c->closed_form = api_empty;
            if (c->origin == NULL)
                c->origin = api_empty;
        }
    }
    T->ncrit = R->ncrit;
    /* the counts at the values themselves (S derived again: the table does not keep its system) */
    if (R->ncrit > 0 && R->status != BIF_ERROR && at_values)
    {
        bif_system_t S;
        bif_system_init(S, p);
        atlas_t A;
        int A_ready = 0;
        for (slong i = 0; i < R->ncrit; i++)
            if (!count_at_value(T->crit + i, S, p, A, &A_ready))
                nomem = 1;
        if (A_ready)
            atlas_clear(A);
        bif_system_clear(S);
    }
    else
        for (slong i = 0; i < R->ncrit; i++)
        {
            T->crit[i].at_status = FOILX_UNDECIDED;
            T->crit[i].at_text = dup_text(at_values ? "not counted: the table failed" : "not counted (at_values = 0)");
            if (T->crit[i].at_text == NULL)
            {
                T->crit[i].at_text = api_empty;
                nomem = 1;
            }
        }
    for (slong i = 0; i < R->ncell; i++)
    {
        foilx_cell_struct *c = T->cell + i;
        const bif_count_struct *k = &R->cell[i].count;
        fmpq_init(c->witness);
        fmpq_set(c->witness, R->cell[i].witness);
        c->status = k->status == BIF_OK ? FOILX_OK : FOILX_UNDECIDED;
        c->n_axis = k->n_axis;
        c->n_off = k->n_off;
        c->n = k->n_axis + k->n_off;
        c->n_max = k->n_max;
        c->n_min = k->n_min;
        c->n_saddle = k->n_saddle;
        c->n_type_undecided = k->n_type_undecided;
        c->n_off_x0 = k->n_off_x0;
        c->own_certified = k->own_certified;
        c->core_certified = k->core_certified;
        c->n_core = k->n_core;
        c->reason = dup_text(k->reason);
        if (c->reason == NULL)
        {
            nomem = 1;
            c->reason = api_empty;
        }
    }
    T->ncell = R->ncell;
    T->claim_checked = R->claim_checked;
    T->claim_proven = R->claim_proven;
    T->claim_text = dup_text(R->claim_text);
    T->reason = dup_text(R->status == BIF_OK ? "" : R->reason);
    T->npolys = R->npolys;
    T->tail_proven = R->tail_proven;
    fmpq_set(T->root_bound, R->root_bound);
    T->tail_text = dup_text(R->tail_text);
    if (T->claim_text == NULL || T->reason == NULL || T->tail_text == NULL)
    {
        nomem = 1;
        if (T->claim_text == NULL)
            T->claim_text = api_empty;
        if (T->reason == NULL)
            T->reason = api_empty;
        if (T->tail_text == NULL)
            T->tail_text = api_empty;
    }
    bif_table_clear(R);
    if (nomem)
        T->status = FOILX_ENOMEM;
    return T->status;
}
