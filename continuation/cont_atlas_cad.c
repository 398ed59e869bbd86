/* The cylindrical decomposition of the strip {a > 0, -1 < k < 1}: the
   projection of the event curves onto k, its real roots isolated, and the
   fibres over rational witnesses of the open k-intervals with certified
   counts (notes/atlas.md, "The decomposition"). */
#include <string.h>
#include <flint/fmpz_poly_factor.h>
#include <flint/fmpz_mpoly_factor.h>
#include <arb_fmpz_poly.h>
#include <acb.h>
#include "cont_atlas.h"
#include "output.h"
#include "cont_bif.h"

typedef struct
{
    fmpz_poly_struct *p;
    slong n;
}
plist;

/* the irreducible factors of f (a polynomial in k alone) into L, once each */
static void push_k(plist *L, const fmpz_mpoly_t f, const fmpz_mpoly_ctx_t ctx, slong *maxdeg)
{
    fmpz_poly_t u;
    fmpz_poly_factor_t F;
    fmpz_poly_init(u);
    fmpz_poly_factor_init(F);
    if (!fmpz_mpoly_is_zero(f, ctx) && fmpz_mpoly_get_fmpz_poly(u, f, ATLAS_VAR_K, ctx) && fmpz_poly_degree(u) >= 1)
    {
        *maxdeg = FLINT_MAX(*maxdeg, fmpz_poly_degree(u));
        fmpz_poly_factor(F, u);
        for (slong j = 0; j < F->num; j++)
        {
            fmpz_poly_struct *g = F->p + j;
            if (fmpz_sgn(fmpz_poly_lead(g)) < 0)
                fmpz_poly_neg(g, g);
            slong m;
            for (m = 0; m < L->n; m++)
                if (fmpz_poly_equal(L->p + m, g))
                    break;
            if (m < L->n)
                continue;
            L->p = flint_realloc(L->p, (L->n + 1) * sizeof(fmpz_poly_struct));
            fmpz_poly_init(L->p + L->n);
            fmpz_poly_set(L->p + L->n, g);
            L->n++;
        }
    }
    fmpz_poly_clear(u);
    fmpz_poly_factor_clear(F);
}

static int cmp_arb(const void *x, const void *y)
{
    return arf_cmp(arb_midref((const arb_struct *) x), arb_midref((const arb_struct *) y));
}

typedef struct
{
    arb_struct v;
    fmpz_poly_struct *p;
}
kroot;

static int cmp_kroot(const void *x, const void *y)
{
    return cmp_arb(&((const kroot *) x)->v, &((const kroot *) y)->v);
}

/* the fibre over a special line k = kc (0, 1, -1) from the certified
   one-parameter table: its open a-intervals, and its critical values where
   they are rational (the point is its own witness: the core's enumeration
   there), the irrational ones undecided */
/* The cells of the one-parameter table at k = kc (0 or +-1) and its critical
   values as points, each counted at the point by atlas_value_count (on k = 1
   exactly on the axes, a rational one also by the table's enumerations
   there; certified only when they agree). The points are kept in
   C->edge_pts. */
static void table_cells(atlas_cad_struct *C, slong *dec, slong *und, const fmpq_t kc)
{
    foilx_params_t p;
    bif_opts_t o;
    bif_table_t T;
    bif_system_t S;
    *dec = *und = 0;
    foilx_params_init(p);
    fmpq_one(p->q1);
    fmpq_set(p->q2, kc);
    bif_opts_init(o);
    bif_table_init(T);
    int ok = bif_table_compute(T, p, o) == BIF_OK;
    bif_system_init(S, p);
    for (slong i = 0; i < T->ncell; i++)
    {
        if (ok && T->cell[i].count.status == BIF_OK)
            (*dec)++;
        else
            (*und)++;
    }
    C->edge_pts = flint_realloc(C->edge_pts, (C->nedge_pts + FLINT_MAX(1, T->ncrit)) * sizeof(atlas_edge_point_struct));
    for (slong i = 0; i < T->ncrit; i++)
    {
        atlas_edge_point_struct *e = C->edge_pts + C->nedge_pts++;
        memset(e, 0, sizeof *e);
        fmpq_init(e->k);
        fmpq_set(e->k, kc);
        fmpz_poly_init(e->poly);
        fmpz_poly_set(e->poly, T->crit[i].poly);
        arb_init(e->value);
        arb_set(e->value, T->crit[i].value);
        e->count.status = ATLAS_UNDECIDED;
        snprintf(e->count.reason, sizeof e->count.reason, "the table is not certified");
        /* (the atlas is not passed: on k = 0, +-1 it does not apply) */
        if (ok)
            atlas_value_count(&e->count, e->degenerate, sizeof e->degenerate, &e->methods, S, p, e->poly, e->value, NULL,
                              NULL);
        if (e->count.status == ATLAS_OK)
            (*dec)++;
        else
            (*und)++;
    }
    bif_system_clear(S);
    bif_table_clear(T);
    bif_opts_clear(o);
    foilx_params_clear(p);
}

/* the sections over the interval witnesses: the 1-cells over the open k-intervals */
static void cad_cells1(atlas_cad_t C, const atlas_t A)
{
    double t0 = foilx_wall_seconds();
    for (slong i = 0; i < C->nint; i++)
    {
        atlas_fibre_struct *Fb = C->fib + i;
        C->ncells1_decided += atlas_fibre_count_sections(Fb, A);
        C->ncells1 += Fb->nsec;
        for (slong j = 0; j < Fb->nsec; j++)
        {
            const atlas_section_count_struct *sc = Fb->scount + j;
            int b = 7;
            if (sc->events != 0 && (sc->events & (sc->events - 1)) == 0)
                for (b = 0; (1 << b) != sc->events; b++)
                    ;
            b = FLINT_MIN(b, 7);
            C->ncells1_kind[b]++;
            if (sc->count.status == ATLAS_OK)
            {
                C->ncells1_kind_decided[b]++;
                C->ncells1_direct += sc->direct;
                C->count_cells1[FLINT_MIN(15, sc->count.n_axis + sc->count.n_off)]++;
            }
        }
    }
    /* the fibres over the critical k values: rational ones are computed like
       any fibre (k = 0: the one-parameter table); the irrational ones in atlas_cad_compute_irr */
    slong nirr = 0, maxk = 0;
    for (slong j = 0; j < C->ncrit; j++)
    {
        const fmpz_poly_struct *kp = C->kpoly + j;
        if (fmpz_poly_degree(kp) != 1)
        {
            nirr++;
            maxk = FLINT_MAX(maxk, fmpz_poly_degree(kp));
            continue;
        }
        fmpq_t kc;
        fmpq_init(kc);
        fmpz_neg(fmpq_numref(kc), kp->coeffs);
        fmpz_set(fmpq_denref(kc), kp->coeffs + 1);
        fmpq_canonicalise(kc);
        if (fmpq_is_zero(kc))
        {
            slong dec, und;
            table_cells(C, &dec, &und, kc);
            C->nfib_crit_decided += und == 0;
            C->ncells_crit_decided += dec;
            C->ncells_crit_undecided += und;
        }
        else
        {
            atlas_fibre_t F;
            if (atlas_fibre_init(F, A, kc) == ATLAS_OK)
            {
                slong dec = 0;
                for (slong i = 0; i < F->ncell; i++)
                    dec += atlas_fibre_cell_count(F, A, i)->status == ATLAS_OK;
                dec += atlas_fibre_count_sections(F, A);
                C->ncells_crit_decided += dec;
                C->ncells_crit_undecided += F->ncell + F->nsec - dec;
                C->nfib_crit_decided += dec == F->ncell + F->nsec;
            }
            atlas_fibre_clear(F);
        }
        fmpq_clear(kc);
    }
    /* the edges of the strip */
    for (int e = -1; e <= 1; e += 2)
    {
        fmpq_t ke;
        fmpq_init(ke);
        fmpq_set_si(ke, e, 1);
        slong dec, und;
        table_cells(C, &dec, &und, ke);
        C->ncells_edge_decided += dec;
        C->ncells_edge_undecided += und;
        fmpq_clear(ke);
    }
    C->nirr_k = nirr;
    C->maxdeg_irr = maxk;
    snprintf(C->crit_reason, sizeof C->crit_reason,
             "%ld of the critical k values are irrational (degree 2 to %ld): their fibres are computed separately "
             "(atlas_cad_compute_irr)", (long) nirr, (long) maxk);
    C->seconds_cells1 = foilx_wall_seconds() - t0;
}

void atlas_cad_compute_irr(atlas_cad_t C, const atlas_t A)
{
    if (C->status != ATLAS_OK || C->irr != NULL)
        return;
    /* the fibres over the irrational critical k values */
    double t1 = foilx_wall_seconds();
    C->irr = flint_calloc(FLINT_MAX(1, C->nirr_k), sizeof(atlas_irr_fibre_struct));
    for (slong j = 0; j < C->ncrit; j++)
    {
        if (fmpz_poly_degree(C->kpoly + j) == 1)
            continue;
        atlas_irr_fibre_struct *F = C->irr + C->nirr++;
        atlas_irr_fibre_compute(F, C, A, j);
        if (F->ncell == 0)
        {
            C->irr_cells_undecided++;   /* the fibre as a whole: its points not isolated */
            continue;
        }
        C->nirr_isolated++;
        for (slong i = 0; i < F->ncell; i++)
            if (F->count[i].status == ATLAS_OK)
            {
                slong n = F->count[i].n_axis + F->count[i].n_off;
                C->irr_cells_decided++;
                C->irr_count_cells[FLINT_MIN(15, n)]++;
                C->irr_max_count = FLINT_MAX(C->irr_max_count, n);
            }
            else
                C->irr_cells_undecided++;
        for (slong i = 0; i < F->npt; i++)
        {
            int two = (F->pt_fac[i] & (F->pt_fac[i] - 1)) != 0;   /* two factors or more */
            int dec = F->pcount != NULL && F->pcount[i].count.status == ATLAS_OK;
            C->irr_pts_two_decided += two && dec;
            C->irr_pts_two_undecided += two && !dec;
            C->irr_pts_two_sep_decided += two && dec && F->pcount[i].sep;
        }
        for (slong i = 0; i < F->npt; i++)
            if (F->pcount != NULL && F->pcount[i].count.status == ATLAS_OK)
            {
                slong n = F->pcount[i].count.n_axis + F->pcount[i].count.n_off;
                C->irr_pts_decided++;
                C->irr_count_pts[FLINT_MIN(15, n)]++;
                C->irr_max_count = FLINT_MAX(C->irr_max_count, n);
            }
            else
                C->irr_pts_undecided++;
    }
    C->seconds_irr = foilx_wall_seconds() - t1;
    C->seconds += C->seconds_irr;
    snprintf(C->crit_reason, sizeof C->crit_reason,
             "%ld of the critical k values are irrational (degree 2 to %ld): their fibres are computed over the ball k_c "
             "(cont_atlas_irr.c), %ld with their points isolated", (long) C->nirr_k, (long) C->maxdeg_irr, (long) C->nirr_isolated);
}

int atlas_cad_compute(atlas_cad_t C, const atlas_t A)
{
    double t0 = foilx_wall_seconds();
    memset(C, 0, sizeof *C);
    C->status = ATLAS_UNDECIDED;
    if (!A->ok)
    {
        snprintf(C->reason, sizeof C->reason, "the atlas was not derived");
        return C->status;
    }
    const fmpz_mpoly_ctx_struct *ctx = A->S->ctx;
    /* irreducible factors in (a, k) of the curves that involve a */
    fmpz_mpoly_struct *fac = NULL;
    slong nf = 0;
    plist L = { NULL, 0 };
    fmpz_mpoly_factor_t F;
    fmpz_mpoly_t t;
    fmpz_mpoly_factor_init(F, ctx);
    fmpz_mpoly_init(t, ctx);
    C->curve_fac_exp = flint_calloc(FLINT_MAX(1, A->ncurves) * ATLAS_MAX_FAC, sizeof(slong));
    for (slong i = 0; i < A->ncurves; i++)
    {
        fmpz_mpoly_factor(F, A->curve[i].f, ctx);
        for (slong j = 0; j < F->num; j++)
        {
            if (fmpz_mpoly_degree_si(F->poly + j, ATLAS_VAR_A, ctx) < 1)
            {
                push_k(&L, F->poly + j, ctx, &C->maxdeg);   /* a curve k = const */
                continue;
            }
            if (fmpz_sgn(F->poly[j].coeffs) < 0)
                fmpz_mpoly_neg(F->poly + j, F->poly + j, ctx);
            slong m;
            for (m = 0; m < nf; m++)
                if (fmpz_mpoly_equal(fac + m, F->poly + j, ctx))
                    break;
            if (m == nf && nf < ATLAS_MAX_FAC)
            {
                fac = flint_realloc(fac, (nf + 1) * sizeof(fmpz_mpoly_struct));
                fmpz_mpoly_init(fac + nf, ctx);
                fmpz_mpoly_set(fac + nf, F->poly + j, ctx);
                snprintf(C->fac_name[nf], sizeof C->fac_name[nf], "%s", A->curve[i].name);
                nf++;
            }
            if (m < ATLAS_MAX_FAC)
                C->curve_fac_exp[i * ATLAS_MAX_FAC + m] += fmpz_get_si(F->exp + j);
        }
    }
    C->nfac = nf;
    C->fac_deg = flint_calloc(FLINT_MAX(1, nf), sizeof(slong));
    C->fac_cf = flint_calloc(FLINT_MAX(1, nf), sizeof(fmpz_poly_struct *));
    C->fac_even = flint_calloc(FLINT_MAX(1, nf), sizeof(int));
    C->fac_disc = flint_malloc(FLINT_MAX(1, nf) * sizeof(fmpz_poly_struct));
    C->fac_res = flint_malloc(FLINT_MAX(1, nf * nf) * sizeof(fmpz_poly_struct));
    for (slong m = 0; m < nf; m++)
        fmpz_poly_init(C->fac_disc + m);
    for (slong m = 0; m < nf * nf; m++)
        fmpz_poly_init(C->fac_res + m);
    for (slong m = 0; m < nf; m++)
    {
        /* the coefficients in a as polynomials in k */
        slong n = fmpz_mpoly_degree_si(fac + m, ATLAS_VAR_A, ctx);
        C->fac_deg[m] = n;
        C->fac_cf[m] = flint_malloc((n + 1) * sizeof(fmpz_poly_struct));
        for (slong e = 0; e <= n; e++)
        {
            ulong ee = (ulong) e;
            slong vv = ATLAS_VAR_A;
            fmpz_poly_init(C->fac_cf[m] + e);
            fmpz_mpoly_get_coeff_vars_ui(t, fac + m, &vv, &ee, 1, ctx);
            fmpz_mpoly_get_fmpz_poly(C->fac_cf[m] + e, t, ATLAS_VAR_K, ctx);
        }
        C->fac_even[m] = 1;
        for (slong e = 1; e <= n; e += 2)
            C->fac_even[m] = C->fac_even[m] && fmpz_poly_is_zero(C->fac_cf[m] + e);
    }
    /* the projection: lc_a, f(0, k), disc_a, pairwise Res_a */
    slong va = ATLAS_VAR_A;
    for (slong m = 0; m < nf; m++)
    {
        ulong d = (ulong) fmpz_mpoly_degree_si(fac + m, ATLAS_VAR_A, ctx), z = 0;
        fmpz_mpoly_get_coeff_vars_ui(t, fac + m, &va, &d, 1, ctx);
        push_k(&L, t, ctx, &C->maxdeg);
        fmpz_mpoly_get_coeff_vars_ui(t, fac + m, &va, &z, 1, ctx);
        push_k(&L, t, ctx, &C->maxdeg);
        C->nproj += 2;
        if (d >= 2)
        {
            fmpz_mpoly_discriminant(t, fac + m, ATLAS_VAR_A, ctx);
            fmpz_mpoly_get_fmpz_poly(C->fac_disc + m, t, ATLAS_VAR_K, ctx);
            push_k(&L, t, ctx, &C->maxdeg);
            C->nproj++;
        }
        for (slong j = m + 1; j < nf; j++)
        {
            fmpz_mpoly_resultant(t, fac + m, fac + j, ATLAS_VAR_A, ctx);
            fmpz_mpoly_get_fmpz_poly(C->fac_res + m * nf + j, t, ATLAS_VAR_K, ctx);
            push_k(&L, t, ctx, &C->maxdeg);
            C->nproj++;
        }
    }
    /* k = 0 is a boundary of the decomposition (a special line) */
    fmpz_mpoly_gen(t, ATLAS_VAR_K, ctx);
    push_k(&L, t, ctx, &C->maxdeg);
    for (slong m = 0; m < nf; m++)
        fmpz_mpoly_clear(fac + m, ctx);
    flint_free(fac);
    fmpz_mpoly_factor_clear(F, ctx);
    fmpz_mpoly_clear(t, ctx);
    /* real roots in (-1, 1), disjoint */
    kroot *R = NULL;
    slong nr = 0;
    int und = 0;
    for (slong prec = 128; prec <= 4096; prec *= 2)
    {
        for (slong i = 0; i < nr; i++)
            arb_clear(&R[i].v);
        nr = 0;
        und = 0;
        for (slong m = 0; m < L.n; m++)
        {
            slong d = fmpz_poly_degree(L.p + m);
            acb_ptr z = _acb_vec_init(d);
            arb_fmpz_poly_complex_roots(z, L.p + m, 0, prec);
            for (slong j = 0; j < d; j++)
            {
                if (!acb_is_real(z + j))
                    continue;
                arb_t r;
                arb_init(r);
                arb_set(r, acb_realref(z + j));
                arb_t one;
                arb_init(one);
                arb_one(one);
                /* a root at +-1 exactly (k -+ 1) is a strip edge, not inside */
                if (d == 1 && fmpz_cmpabs(L.p[m].coeffs + 1, L.p[m].coeffs) == 0)
                    ;
                else if (arb_lt(r, one) && (arb_neg(one, one), arb_gt(r, one)))
                {
                    R = flint_realloc(R, (nr + 1) * sizeof(kroot));
                    arb_init(&R[nr].v);
                    arb_set(&R[nr].v, r);
                    R[nr].p = L.p + m;
                    nr++;
                }
                else
                {
                    arb_one(one);
                    arb_abs(r, r);
                    if (!(arb_gt(r, one)))
                        und = 1;   /* not separated from +-1 */
                }
                arb_clear(r);
                arb_clear(one);
            }
            _acb_vec_clear(z, d);
        }
        if (nr > 1)
            qsort(R, nr, sizeof(kroot), cmp_kroot);
        for (slong i = 0; i + 1 < nr; i++)
            if (arb_overlaps(&R[i].v, &R[i + 1].v))
                und = 1;
        if (!und)
            break;
    }
    if (und)
    {
        snprintf(C->reason, sizeof C->reason, "critical k values not separated");
        goto out;
    }
    C->ncrit = nr;
    C->kpoly = flint_malloc(FLINT_MAX(1, nr) * sizeof(fmpz_poly_struct));
    C->kval = _arb_vec_init(FLINT_MAX(1, nr));
    for (slong i = 0; i < nr; i++)
    {
        fmpz_poly_init(C->kpoly + i);
        fmpz_poly_set(C->kpoly + i, R[i].p);
        arb_set(C->kval + i, &R[i].v);
    }
    /* the fibres over the witnesses of the open intervals */
    C->nint = nr + 1;
    C->fib = flint_calloc(C->nint, sizeof(atlas_fibre_struct));
    int all = 1;
    for (slong i = 0; i < C->nint; i++)
    {
        fmpq_t lo, hi, d, w;
        arf_t b;
        fmpq_init(lo); fmpq_init(hi); fmpq_init(d); fmpq_init(w);
        arf_init(b);
        if (i == 0)
            fmpq_set_si(lo, -1, 1);
        else
        {
            arb_get_ubound_arf(b, C->kval + i - 1, 128);
            arf_get_fmpq(lo, b);
        }
        if (i == nr)
            fmpq_one(hi);
        else
        {
            arb_get_lbound_arf(b, C->kval + i, 128);
            arf_get_fmpq(hi, b);
        }
        fmpq_sub(d, hi, lo);
        fmpq_div_2exp(d, d, 2);
        fmpq_add(lo, lo, d);
        fmpq_sub(hi, hi, d);
        fmpq_simplest_between(w, lo, hi);
        if (atlas_fibre_init(C->fib + i, A, w) != ATLAS_OK)
            all = 0;
        else
            for (slong j = 0; j < C->fib[i].ncell; j++)
            {
                const atlas_count_struct *c = atlas_fibre_cell_count(C->fib + i, A, j);
                slong n = c->n_axis + c->n_off;
                if (c->status != ATLAS_OK || n > 15)
                    all = 0;
                else
                {
                    C->count_cells[n]++;
                    C->max_count = FLINT_MAX(C->max_count, n);
                }
                C->ncells2++;
            }
        fmpq_clear(lo); fmpq_clear(hi); fmpq_clear(d); fmpq_clear(w);
        arf_clear(b);
    }
    C->status = all ? ATLAS_OK : ATLAS_UNDECIDED;
    if (!all)
        snprintf(C->reason, sizeof C->reason, "a fibre or a 2-cell count is undecided");
    else
        cad_cells1(C, A);
out:
    for (slong i = 0; i < nr; i++)
        arb_clear(&R[i].v);
    flint_free(R);
    for (slong m = 0; m < L.n; m++)
        fmpz_poly_clear(L.p + m);
    flint_free(L.p);
    C->seconds = foilx_wall_seconds() - t0;
    return C->status;
}

void atlas_cad_clear(atlas_cad_t C)
{
    for (slong i = 0; i < C->ncrit; i++)
        fmpz_poly_clear(C->kpoly + i);
    flint_free(C->kpoly);
    if (C->kval != NULL)
        _arb_vec_clear(C->kval, FLINT_MAX(1, C->ncrit));
    for (slong i = 0; i < C->nint && C->fib != NULL; i++)
        atlas_fibre_clear(C->fib + i);   /* every one was initialised */
    flint_free(C->fib);
    for (slong i = 0; i < C->nirr; i++)
        atlas_irr_fibre_clear(C->irr + i);
    flint_free(C->irr);
    for (slong m = 0; m < C->nfac; m++)
    {
        for (slong e = 0; e <= C->fac_deg[m]; e++)
            fmpz_poly_clear(C->fac_cf[m] + e);
        flint_free(C->fac_cf[m]);
        fmpz_poly_clear(C->fac_disc + m);
    }
    for (slong i = 0; i < C->nedge_pts; i++)
    {
        fmpq_clear(C->edge_pts[i].k);
        fmpz_poly_clear(C->edge_pts[i].poly);
        arb_clear(C->edge_pts[i].value);
    }
    flint_free(C->edge_pts);
    for (slong m = 0; m < C->nfac * C->nfac; m++)
        fmpz_poly_clear(C->fac_res + m);
    flint_free(C->fac_cf);
    flint_free(C->fac_deg);
    flint_free(C->fac_even);
    flint_free(C->fac_disc);
    flint_free(C->fac_res);
    flint_free(C->curve_fac_exp);
}

slong atlas_cad_locate_k(const atlas_cad_t C, const fmpq_t k0)
{
    if (fmpq_cmp_si(k0, 1) >= 0 || fmpq_cmp_si(k0, -1) <= 0)
        return -1000000;
    slong idx = 0;
    fmpq_poly_t q;
    fmpq_t v;
    fmpq_poly_init(q);
    fmpq_init(v);
    for (slong j = 0; j < C->ncrit; j++)
    {
        arb_t kb, b;
        arb_init(kb); arb_init(b);
        fmpq_poly_set_fmpz_poly(q, C->kpoly + j);
        fmpq_poly_evaluate_fmpq(v, q, k0);
        arb_set(b, C->kval + j);
        slong d = fmpz_poly_degree(C->kpoly + j);
        for (slong prec = 256; prec <= 65536; prec *= 2)
        {
            arb_set_fmpq(kb, k0, prec);
            if (!arb_contains(b, kb) || fmpq_is_zero(v))
                break;
            acb_ptr z = _acb_vec_init(d);
            arb_fmpz_poly_complex_roots(z, C->kpoly + j, 0, prec);
            for (slong m = 0; m < d; m++)
                if (acb_is_real(z + m) && arb_overlaps(acb_realref(z + m), C->kval + j))
                    arb_set(b, acb_realref(z + m));
            _acb_vec_clear(z, d);
        }
        arb_set_fmpq(kb, k0, 256);
        int on = fmpq_is_zero(v) && arb_contains(b, kb);
        int above = arb_lt(b, kb);
        arb_clear(kb); arb_clear(b);
        if (on)
        {
            idx = -1 - j;
            break;
        }
        if (above)
            idx = j + 1;
        else
            break;
    }
    fmpq_poly_clear(q);
    fmpq_clear(v);
    return idx;
}
