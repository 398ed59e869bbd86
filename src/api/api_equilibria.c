/* The public certified equilibria: poly_equilibria_solve behind the
   foilx_solver / foilx_equilibria types. The result's balls are moved out
   of the solver's scratch result (arb_swap), not copied. */
#include <stdlib.h>
#include <string.h>
#include <foilx/foilx_equilibria.h>
#include "params.h"
#include "poly_equilibria.h"
#include "poly_opts_check.h"
#include "poly_system.h"
#include "api_internal.h"
#include "api_bridge.h"

/* the public enums are the internal ones, renamed */
_Static_assert((int) FOILX_POTENTIAL_MAXIMUM == (int) POTENTIAL_MAXIMUM
               && (int) FOILX_POTENTIAL_MINIMUM == (int) POTENTIAL_MINIMUM
               && (int) FOILX_POTENTIAL_SADDLE == (int) POTENTIAL_SADDLE
               && (int) FOILX_POTENTIAL_DEGENERATE == (int) POTENTIAL_DEGENERATE
               && (int) FOILX_POTENTIAL_UNDECIDED == (int) POTENTIAL_UNDECIDED, "potential types");
_Static_assert((int) FOILX_PHASE_SADDLE_SADDLE == (int) PHASE_SADDLE_SADDLE
               && (int) FOILX_PHASE_SADDLE_CENTER == (int) PHASE_SADDLE_CENTER
               && (int) FOILX_PHASE_CENTER_CENTER == (int) PHASE_CENTER_CENTER
               && (int) FOILX_PHASE_DEGENERATE == (int) PHASE_DEGENERATE
               && (int) FOILX_PHASE_UNDECIDED == (int) PHASE_UNDECIDED, "phase types");

char api_empty[1] = "";

int api_reason_set(char **dst, const char *src)
{
    api_reason_free(dst);
    if (src == NULL || src[0] == '\0')
        return 0;
    char *s = malloc(strlen(src) + 1);
    if (s == NULL)
        return -1;
    strcpy(s, src);
    *dst = s;
    return 0;
}

void api_reason_free(char **dst)
{
    if (*dst != NULL && *dst != api_empty)
        free(*dst);
    *dst = api_empty;
}

const char *foilx_potential_type_name(foilx_potential_type t)
{
    if ((unsigned) t > (unsigned) FOILX_POTENTIAL_UNDECIDED)
        return "unknown";
    return poly_potential_type_name((poly_potential_type) t);
}

const char *foilx_phase_type_name(foilx_phase_type t)
{
    if ((unsigned) t > (unsigned) FOILX_PHASE_UNDECIDED)
        return "unknown";
    return poly_phase_type_name((poly_phase_type) t);
}

/* The excluded reasons of poly_equilibria_solve (notes/poly.md, section 6),
   in the order of foilx_excluded_reason. */
static const char *const excluded_text[] = {
    "inside the left contact disc",
    "inside the right contact disc",
    "inside both contact discs",
    "on the left contact circle (exact)",
    "on the right contact circle (exact)",
    "on both contact circles (exact)",
    "at the left source (-a, 0): the cleared denominator vanishes (exact)",
    "at the right source (a, 0): the cleared denominator vanishes (exact)",
    "on the left contact circle: the cleared denominator vanishes (exact)",
    "on the right contact circle: the cleared denominator vanishes (exact)",
    "on both contact circles: the cleared denominator vanishes (exact)",
    "where the factor N3 of the cleared denominator vanishes (exact)",
    "another reason",
};

_Static_assert(sizeof excluded_text / sizeof excluded_text[0] == FOILX_EXCLUDED_OTHER + 1, "reasons");

const char *foilx_excluded_reason_text(foilx_excluded_reason r)
{
    if ((unsigned) r > (unsigned) FOILX_EXCLUDED_OTHER)
        r = FOILX_EXCLUDED_OTHER;
    return excluded_text[r];
}

static foilx_excluded_reason excluded_reason_of(const char *text)
{
    for (int k = 0; k < FOILX_EXCLUDED_OTHER; k++)
        if (!strcmp(text, excluded_text[k]))
            return (foilx_excluded_reason) k;
    return FOILX_EXCLUDED_OTHER;
}

void foilx_equilibria_init(foilx_equilibria_t res)
{
    memset(res, 0, sizeof *res);
    res->status = FOILX_OK;
    res->reason = api_empty;
}

static void eq_entry_init(foilx_equilibrium_struct *e)
{
    arb_init(e->x); arb_init(e->y); arb_init(e->U);
    for (int k = 0; k < 3; k++)
        arb_init(e->hess[k]);
    arb_init(e->h[0]); arb_init(e->h[1]);
    acb_init(e->lambda[0]); acb_init(e->lambda[1]);
}

static void eq_entry_clear(foilx_equilibrium_struct *e)
{
    arb_clear(e->x); arb_clear(e->y); arb_clear(e->U);
    for (int k = 0; k < 3; k++)
        arb_clear(e->hess[k]);
    arb_clear(e->h[0]); arb_clear(e->h[1]);
    acb_clear(e->lambda[0]); acb_clear(e->lambda[1]);
}

void foilx_equilibria_clear(foilx_equilibria_t res)
{
    for (slong i = 0; i < res->alloc_eq; i++)
        eq_entry_clear(res->eq + i);
    for (slong i = 0; i < res->alloc_ex; i++)
    {
        arb_clear(res->excluded[i].x);
        arb_clear(res->excluded[i].y);
    }
    free(res->eq);
    free(res->excluded);
    api_reason_free(&res->reason);
    memset(res, 0, sizeof *res);
    res->reason = api_empty;
}

/* room for n equilibria and m excluded roots (entries initialised) */
static int result_reserve(foilx_equilibria_t res, slong n, slong m)
{
    if (n > res->alloc_eq)
    {
        foilx_equilibrium_struct *t = realloc(res->eq, (size_t) n * sizeof *t);
        if (t == NULL)
            return -1;
        res->eq = t;
        for (slong i = res->alloc_eq; i < n; i++)
            eq_entry_init(res->eq + i);
        res->alloc_eq = n;
    }
    if (m > res->alloc_ex)
    {
        foilx_excluded_struct *t = realloc(res->excluded, (size_t) m * sizeof *t);
        if (t == NULL)
            return -1;
        res->excluded = t;
        for (slong i = res->alloc_ex; i < m; i++)
        {
            arb_init(res->excluded[i].x);
            arb_init(res->excluded[i].y);
        }
        res->alloc_ex = m;
    }
    return 0;
}

static foilx_status result_refuse(foilx_equilibria_t res, foilx_status st, const char *why)
{
    res->n = res->nexcluded = 0;
    res->count_certified = 0;
    res->prec = 0;
    res->status = st;
    if (api_reason_set(&res->reason, why) != 0)
        res->status = FOILX_ENOMEM;
    return res->status;
}

foilx_status api_equilibria_take(foilx_equilibria_t res, poly_equilibria_t r)
{
    if (result_reserve(res, r->n, r->nexcluded) != 0)
        return result_refuse(res, FOILX_ENOMEM, "out of memory");
    for (slong i = 0; i < r->n; i++)
    {
        foilx_equilibrium_struct *e = res->eq + i;
        poly_equilibrium_struct *f = r->eq + i;
        arb_swap(e->x, f->x); arb_swap(e->y, f->y); arb_swap(e->U, f->U);
        for (int k = 0; k < 3; k++)
            arb_swap(e->hess[k], f->hess[k]);
        arb_swap(e->h[0], f->h[0]); arb_swap(e->h[1], f->h[1]);
        acb_swap(e->lambda[0], f->lambda[0]); acb_swap(e->lambda[1], f->lambda[1]);
        e->potential_type = (foilx_potential_type) f->potential_type;
        e->phase_type = (foilx_phase_type) f->phase_type;
        e->on_axis = f->on_axis;
    }
    for (slong i = 0; i < r->nexcluded; i++)
    {
        arb_swap(res->excluded[i].x, r->excluded[i].x);
        arb_swap(res->excluded[i].y, r->excluded[i].y);
        res->excluded[i].reason = excluded_reason_of(r->excluded[i].reason);
    }
    res->n = r->n;
    res->nexcluded = r->nexcluded;
    res->prec = r->prec;
    res->count_certified = r->count_certified;
    res->status = r->status == POLY_CERTIFIED ? FOILX_OK
                : r->status == POLY_UNDECIDED ? FOILX_UNDECIDED : FOILX_EOPTION;
    if (api_reason_set(&res->reason, r->status == POLY_CERTIFIED ? "" : r->reason) != 0)
        return result_refuse(res, FOILX_ENOMEM, "out of memory");
    return res->status;
}

typedef struct
{
    poly_equilibria_t work;       /* scratch result, reused */
    poly_equilibria_opts_t o;
    int opts_ok;
    char opts_reason[256];
}
solver_priv;

void foilx_solver_opts_init(foilx_solver_opts_t o)
{
    poly_equilibria_opts_t q;
    poly_equilibria_opts_init(q);
    o->digits = q->digits;
    o->prec_max = q->prec_max;
}

static foilx_status solver_setup(foilx_solver_t s, const foilx_solver_opts_t o, int warm)
{
    solver_priv *w = malloc(sizeof *w);
    s->priv = w;
    if (o != NULL)
        s->opts = *o;
    else
        foilx_solver_opts_init(&s->opts);
    if (w == NULL)
        return FOILX_ENOMEM;
    poly_equilibria_init(w->work);
    poly_equilibria_opts_init(w->o);
    w->o->digits = s->opts.digits;
    w->o->prec_max = s->opts.prec_max;
    w->opts_ok = poly_equilibria_opts_check(w->opts_reason, sizeof w->opts_reason, w->o) == FOILX_PARAMS_OK;
    if (!w->opts_ok)
        return FOILX_EOPTION;
    /* the process-wide symbolic system (loaded once from the data embedded
       at build time, thread-safe): every solve, the first included, only
       specialises it; a solver loads it at once (notes/poly.md). */
    if (warm)
        poly_system_symbolic_shared();
    return FOILX_OK;
}

foilx_status foilx_solver_init(foilx_solver_t s, const foilx_solver_opts_t o)
{
    return solver_setup(s, o, 1);
}

void foilx_solver_clear(foilx_solver_t s)
{
    solver_priv *w = (solver_priv *) s->priv;
    if (w != NULL)
    {
        poly_equilibria_clear(w->work);
        free(w);
    }
    s->priv = NULL;
}

foilx_status foilx_solver_solve(foilx_equilibria_t res, foilx_solver_t s, const foilx_params *p)
{
    solver_priv *w = (solver_priv *) s->priv;
    char msg[320];
    int code;
    if (w == NULL)
        return result_refuse(res, FOILX_ENOMEM, "the solver could not be set up (out of memory)");
    if (!w->opts_ok)
        return result_refuse(res, FOILX_EOPTION, w->opts_reason);
    if ((code = foilx_params_check(msg, sizeof msg, p)) != FOILX_PARAMS_OK)
        return result_refuse(res, api_params_status(code), msg);
    poly_equilibria_solve(w->work, p, w->o);
    return api_equilibria_take(res, w->work);
}

foilx_status foilx_equilibria_solve(foilx_equilibria_t res, const foilx_params *p, const foilx_solver_opts_t o)
{
    foilx_solver_t s;
    foilx_status st = solver_setup(s, o, 0);
    if (st == FOILX_OK)
        st = foilx_solver_solve(res, s, p);
    else
        result_refuse(res, st, st == FOILX_EOPTION ? ((solver_priv *) s->priv)->opts_reason : "out of memory");
    foilx_solver_clear(s);
    return st;
}
