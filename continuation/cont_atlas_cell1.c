/* The 1-cells of a fibre: the certified count and types on each section
   a = a* (an algebraic number, a root of an irreducible integer polynomial
   p) of the event curves over a rational k (notes/atlas.md, "The
   lower-dimensional cells"). Two independent decisions, which must agree:

   - the kind's rule: the events at a* are read off exactly (the curves at k
     that p divides, and to which power); with one kind of event and a
     simple root, what the event does to the equilibria is known (a fold
     merges one pair, a pitchfork takes a pair onto y = 0, a contact moves
     one root across a circle, ...), and every other equilibrium is
     nondegenerate at a* and persists on both sides; so the count on the
     section follows from the certified counts of its two neighbour cells;
   - the recomputation at the algebraic point: a* as a ball (refined from p),
     the carriers L5 (on the axis) and Q (off it) evaluated there, their roots
     isolated in ball arithmetic (a double root only where an event says so
     exactly, and then in closed form), each equilibrium tested against the
     discs and classified by the Hessian of U over its ball. */
#include <string.h>
#include <flint/fmpq_poly.h>
#include <arb_fmpz_poly.h>
#include <arb_poly.h>
#include <acb_poly.h>
#include "cont_atlas.h"
#include "model.h"
#include "poly_classify.h"

static int rule(atlas_count_struct *c, char *deg, size_t degn, int *types, int ev, const atlas_count_struct *L,
                const atlas_count_struct *R);

int atlas_curve_event(const char *name)
{
    if (strcmp(name, "fold") == 0)
        return ATLAS_EV_FOLD;
    if (strcmp(name, "pitchfork-y") == 0)
        return ATLAS_EV_PITCHFORK_Y;
    if (strcmp(name, "fold-axis") == 0)
        return ATLAS_EV_FOLD_AXIS;
    if (strcmp(name, "contact-axis") == 0)
        return ATLAS_EV_CONTACT_AXIS;
    if (strcmp(name, "meets-spurious") == 0)
        return ATLAS_EV_SPURIOUS;
    if (strcmp(name, "meets-spurious-axis") == 0)
        return ATLAS_EV_SPURIOUS_AXIS;
    return ATLAS_EV_OTHER;
}

const char *atlas_event_name(int bit)
{
    switch (bit)
    {
        case ATLAS_EV_FOLD: return "fold";
        case ATLAS_EV_PITCHFORK_Y: return "pitchfork-y";
        case ATLAS_EV_FOLD_AXIS: return "fold-axis";
        case ATLAS_EV_CONTACT_AXIS: return "contact-axis";
        case ATLAS_EV_SPURIOUS: return "meets-spurious";
        case ATLAS_EV_SPURIOUS_AXIS: return "meets-spurious-axis";
        default: return "other";
    }
}

/* f(x, Y = 0, a, k) at the balls a, k as a polynomial in x (balls) */
static void eval_x(arb_poly_t r, const fmpz_mpoly_t f, const arb_t a, const arb_t k, const fmpz_mpoly_ctx_struct *ctx,
                   slong prec)
{
    ulong e[4];
    fmpz_t c;
    arb_t t, u;
    fmpz_init(c);
    arb_init(t); arb_init(u);
    arb_poly_zero(r);
    for (slong i = 0; i < fmpz_mpoly_length(f, ctx); i++)
    {
        fmpz_mpoly_get_term_exp_ui(e, f, i, ctx);
        if (e[ATLAS_VAR_Y] > 0)
            continue;
        fmpz_mpoly_get_term_coeff_fmpz(c, f, i, ctx);
        arb_pow_ui(t, k, e[ATLAS_VAR_K], prec);
        arb_mul_fmpz(t, t, c, prec);
        arb_pow_ui(u, a, e[ATLAS_VAR_A], prec);
        arb_mul(t, t, u, prec);
        arb_poly_get_coeff_arb(u, r, (slong) e[ATLAS_VAR_X]);
        arb_add(u, u, t, prec);
        arb_poly_set_coeff_arb(r, (slong) e[ATLAS_VAR_X], u);
    }
    fmpz_clear(c);
    arb_clear(t); arb_clear(u);
}

/* f(x, Y, a, k) at the balls x, a, k as a polynomial in Y (balls) */
static void eval_Y(acb_poly_t r, const fmpz_mpoly_t f, const arb_t x, const arb_t a, const arb_t k,
                   const fmpz_mpoly_ctx_struct *ctx, slong prec)
{
    ulong e[4];
    fmpz_t c;
    arb_t t, u;
    acb_t v;
    fmpz_init(c);
    arb_init(t); arb_init(u);
    acb_init(v);
    acb_poly_zero(r);
    for (slong i = 0; i < fmpz_mpoly_length(f, ctx); i++)
    {
        fmpz_mpoly_get_term_exp_ui(e, f, i, ctx);
        fmpz_mpoly_get_term_coeff_fmpz(c, f, i, ctx);
        arb_pow_ui(t, k, e[ATLAS_VAR_K], prec);
        arb_mul_fmpz(t, t, c, prec);
        arb_pow_ui(u, a, e[ATLAS_VAR_A], prec);
        arb_mul(t, t, u, prec);
        arb_pow_ui(u, x, e[ATLAS_VAR_X], prec);
        arb_mul(t, t, u, prec);
        acb_poly_get_coeff_acb(v, r, (slong) e[ATLAS_VAR_Y]);
        arb_add(acb_realref(v), acb_realref(v), t, prec);
        acb_poly_set_coeff_acb(r, (slong) e[ATLAS_VAR_Y], v);
    }
    fmpz_clear(c);
    arb_clear(t); arb_clear(u);
    acb_clear(v);
}

/* Over the root x0 (a ball) of Q, the closed-form point (x0, Y0) is the only solution of P = G = 0 with Y
   real and > 0 (the structure theorem at a meets-spurious point, where x0 is also a spurious abscissa of
   Res_Y(P, G) and the fibre over it holds the spurious y^2 <= 0 as well): the roots of F(x0, .) (F = P,
   else G) isolated in discs, each holding one root; exactly one disc meets Y0 (Y0 is a root of both
   exactly: Q divides the cleared P(x, Y(x)) and G(x, Y(x))), so it is Y0; at every other one the other
   polynomial H(x0, .) excludes 0 (no common root), or the root is not real (the disc off the real line),
   or it is real and negative (the disc in Re Y < 0), or in a closed disc (not in the domain; at a = 1/2
   the spurious point over x = -+1/(4a) is the source itself, y^2 = 0). 1 when proven. */
static int only_closed_form(const atlas_t A, const arb_t x0, const arb_t Y0, const arb_t a, const arb_t k, slong prec)
{
    const fmpz_mpoly_ctx_struct *ctx = A->S->ctx;
    acb_poly_t F, H;
    acb_t v, y0;
    acb_poly_init(F); acb_poly_init(H);
    acb_init(v); acb_init(y0);
    acb_set_arb(y0, Y0);
    int ok = 0;
    for (int sw = 0; sw < 2 && !ok; sw++)
    {
        eval_Y(F, sw ? A->S->G : A->S->P, x0, a, k, ctx, prec);
        eval_Y(H, sw ? A->S->P : A->S->G, x0, a, k, ctx, prec);
        slong d = acb_poly_degree(F);
        if (d < 1 || acb_contains_zero(F->coeffs + d))
            continue;
        acb_ptr z = _acb_vec_init(d);
        int good = acb_poly_find_roots(z, F, NULL, 0, prec) == d;
        slong nY0 = 0;
        for (slong i = 0; i < d && good; i++)
            for (slong j = i + 1; j < d && good; j++)
                good = !acb_overlaps(z + i, z + j);
        for (slong i = 0; i < d && good; i++)
        {
            if (acb_overlaps(z + i, y0))
            {
                nY0++;
                continue;
            }
            acb_poly_evaluate(v, H, z + i, prec);
            good = !acb_contains_zero(v) || !arb_contains_zero(acb_imagref(z + i)) || arb_is_negative(acb_realref(z + i))
                   || atlas_outside_arb(x0, acb_realref(z + i), a, prec) == 0;   /* or in a closed disc */
        }
        ok = good && nY0 == 1;
        _acb_vec_clear(z, d);
    }
    acb_poly_clear(F); acb_poly_clear(H);
    acb_clear(v); acb_clear(y0);
    return ok;
}

/* whether x0 may be a root of a spurious factor of S = Res_Y(P, G) (x, or one linear in x): there the
   root of Q is a multiple root of the specialised S and needs only_closed_form; elsewhere it is a simple
   root of S (Q square-free: no fold), which carries exactly one solution, the closed form */
static int at_spurious(const atlas_t A, const arb_t x0, const arb_t a, const arb_t k, slong prec)
{
    const poly_atlas_elim_struct *E = A->E;
    acb_poly_t r;
    acb_poly_init(r);
    int hit = 0;
    for (slong i = 0; i < E->nS && !hit; i++)
    {
        if (E->fS[i].role == ATLAS_ROLE_CARRIER || E->fS[i].role == ATLAS_ROLE_CONTENT)
            continue;
        eval_Y(r, E->fS[i].f, x0, a, k, A->S->ctx, prec);
        hit = acb_poly_length(r) != 1 || acb_contains_zero(r->coeffs);
    }
    acb_poly_clear(r);
    return hit;
}

/* root i of the n disjoint discs z of a real polynomial: 1 real (its conjugate
   disc meets its own only), 0 not real, -1 undecided */
int atlas_root_real(const acb_struct *z, slong n, slong i)
{
    acb_t cj;
    acb_init(cj);
    acb_conj(cj, z + i);
    int self = acb_overlaps(cj, z + i), other = 0;
    for (slong l = 0; l < n; l++)
        if (l != i && acb_overlaps(cj, z + l))
            other = 1;
    acb_clear(cj);
    if (self && !other)
        return 1;
    if (!self && !arb_contains_zero(acb_imagref(z + i)))
        return 0;
    return -1;
}

/* f of degree n >= 2 (ball coefficients) known to have exactly one double root,
   real, and no triple one: z[0 .. n-3] the isolated discs of the n - 2 simple roots,
   z[n-2] the double root (the one root disc of f' over which f may vanish, disjoint
   from them; imaginary part set to 0). 1 when proven at prec, else 0. */
int atlas_roots_one_double(acb_ptr z, const acb_poly_t f, slong n, slong prec)
{
    acb_poly_t D;
    acb_ptr w = _acb_vec_init(n - 1);
    acb_t v;
    acb_poly_init(D);
    acb_init(v);
    acb_poly_derivative(D, f, prec);
    slong iso = acb_poly_find_roots(z, f, NULL, 0, prec);
    int ok = iso == n - 2 && acb_poly_find_roots(w, D, NULL, 0, prec) == n - 1;
    slong hit = -1, nh = 0;
    for (slong m = 0; m < n - 1 && ok; m++)
    {
        for (slong l = m + 1; l < n - 1; l++)
            ok = ok && !acb_overlaps(w + m, w + l);
        acb_poly_evaluate(v, f, w + m, prec);
        if (acb_contains_zero(v))
        {
            hit = m;
            nh++;
        }
    }
    ok = ok && nh == 1 && arb_contains_zero(acb_imagref(w + hit));
    if (ok)
    {
        acb_set(z + n - 2, w + hit);
        arb_zero(acb_imagref(z + n - 2));
        for (slong m = 0; m < n - 1 && ok; m++)
            for (slong l = m + 1; l < n - 1 && ok; l++)
                ok = !acb_overlaps(z + m, z + l);
    }
    acb_poly_clear(D);
    acb_clear(v);
    _acb_vec_clear(w, n - 1);
    return ok;
}

/* f of degree n >= 4 known exactly to have two distinct double roots, no triple one, the others simple
   (two_double_axis in cont_atlas_irr.c): z[0 .. n-5] the isolated discs of the simple roots, z[n-4], z[n-3]
   the double roots (the two root discs of f' over which f may vanish: each double root is a root of f',
   each disc of f' holds one root of f'). Reality is left to atlas_root_real over the n - 2 discs, which
   hold every distinct root once. 1 when proven at prec, else 0. */
static int roots_two_double(acb_ptr z, const acb_poly_t f, slong n, slong prec)
{
    acb_poly_t D;
    acb_ptr w = _acb_vec_init(n - 1);
    acb_t v;
    acb_poly_init(D);
    acb_init(v);
    acb_poly_derivative(D, f, prec);
    slong iso = acb_poly_find_roots(z, f, NULL, 0, prec);
    int ok = iso == n - 4 && acb_poly_find_roots(w, D, NULL, 0, prec) == n - 1;
    slong hit[2] = { -1, -1 }, nh = 0;
    for (slong m = 0; m < n - 1 && ok; m++)
    {
        for (slong l = m + 1; l < n - 1; l++)
            ok = ok && !acb_overlaps(w + m, w + l);
        acb_poly_evaluate(v, f, w + m, prec);
        if (acb_contains_zero(v))
        {
            if (nh < 2)
                hit[nh] = m;
            nh++;
        }
    }
    ok = ok && nh == 2;
    if (ok)
    {
        acb_set(z + n - 4, w + hit[0]);
        acb_set(z + n - 3, w + hit[1]);
        for (slong m = 0; m < n - 2 && ok; m++)
            for (slong l = m + 1; l < n - 2 && ok; l++)
                ok = !acb_overlaps(z + m, z + l);
    }
    acb_poly_clear(D);
    acb_clear(v);
    _acb_vec_clear(w, n - 1);
    return ok;
}

static int add_type(atlas_count_struct *c, const model_arb_t M, const arb_t x, const arb_t y, slong mult, slong prec)
{
    switch (poly_hessian_type(M, x, y, prec))
    {
        case POTENTIAL_SADDLE: c->n_saddle += mult; return 1;
        case POTENTIAL_MAXIMUM: c->n_max += mult; return 1;
        case POTENTIAL_MINIMUM: c->n_min += mult; return 1;
        default: return 0;
    }
}

/* the equilibria at (a*, k0) recomputed in ball arithmetic; 1 when decided */
static int direct_prec(atlas_count_struct *c, char *deg, size_t degn, const atlas_t A, atlas_ball_fn balls, void *data,
                       int ev, int ndbl, const int *contact_s, slong prec)
{
    const fmpz_mpoly_ctx_struct *ctx = A->S->ctx;
    const poly_atlas_elim_struct *E = A->E;
    int ok = 0;
    memset(c, 0, sizeof *c);
    deg[0] = '\0';
    arb_t kb;
    arb_init(kb);
    arb_t a, t, u, Y, y, x0;
    arb_poly_t L, Qp, U0, V0, W;
    acb_poly_t Lc;
    acb_ptr r = NULL;
    foilx_params_t p;
    model_arb_t M;
    arb_init(a); arb_init(t); arb_init(u); arb_init(Y); arb_init(y); arb_init(x0);
    arb_poly_init(L); arb_poly_init(Qp); arb_poly_init(U0); arb_poly_init(V0); arb_poly_init(W);
    acb_poly_init(Lc);
    foilx_params_init(p);
    fmpq_one(p->q1);
    fmpq_one(p->R);
    model_arb_init(M, p, prec);
    /* (a*, k) as balls at this precision */
    if (!balls(a, kb, data, prec) || !arb_is_positive(a))
        goto done;
    arb_set(M->a, a);
    arb_set(M->q2, kb);
    /* off the axis: Q(x, a*, k0), y^2 = (U0 + V0 x)/W */
    eval_x(Qp, E->Q, a, kb, ctx, prec);
    eval_x(U0, E->U0, a, kb, ctx, prec);
    eval_x(V0, E->V0, a, kb, ctx, prec);
    eval_x(W, E->W, a, kb, ctx, prec);
    arb_srcptr q0 = Qp->coeffs, q1 = Qp->coeffs + 1, q2 = Qp->coeffs + 2;
    if (arb_poly_length(Qp) != 3 || arb_contains_zero(q2) || arb_contains_zero(W->coeffs))
        goto done;
    arb_t xr[2];
    int nxr = 0, dbl = 0;
    arb_init(xr[0]); arb_init(xr[1]);
    if (ev & ATLAS_EV_FOLD)
    {
        /* disc_x Q = 0 exactly: the double root -q1 / (2 q2) */
        arb_mul_2exp_si(t, q2, 1);
        arb_div(xr[0], q1, t, prec);
        arb_neg(xr[0], xr[0]);
        nxr = 1;
        dbl = 1;
    }
    else
    {
        arb_mul(t, q1, q1, prec);
        arb_mul(u, q0, q2, prec);
        arb_mul_2exp_si(u, u, 2);
        arb_sub(t, t, u, prec);
        if (arb_contains_zero(t))
            goto done_x;
        if (arb_is_positive(t))
        {
            arb_sqrt(t, t, prec);
            arb_mul_2exp_si(u, q2, 1);
            for (int sg = 0; sg < 2; sg++)
            {
                if (sg)
                    arb_sub(xr[sg], t, q1, prec);
                else
                {
                    arb_add(xr[sg], t, q1, prec);
                    arb_neg(xr[sg], xr[sg]);
                }
                arb_div(xr[sg], xr[sg], u, prec);
            }
            nxr = 2;
        }
    }
    /* the pair arriving on y = 0 (pitchfork): exactly one root with y^2 = 0 */
    int centre = -1;
    for (int m = 0; m < nxr; m++)
    {
        arb_mul(Y, V0->coeffs, xr[m], prec);
        arb_add(Y, Y, U0->coeffs, prec);
        arb_div(Y, Y, W->coeffs, prec);
        if ((ev & ATLAS_EV_SPURIOUS) && at_spurious(A, xr[m], a, kb, prec) && !only_closed_form(A, xr[m], Y, a, kb, prec))
            goto done_x;
        if ((ev & ATLAS_EV_PITCHFORK_Y) && arb_contains_zero(Y))
        {
            if (centre >= 0)
                goto done_x;
            centre = m;
            continue;
        }
        if (arb_contains_zero(Y))
            goto done_x;
        if (arb_is_negative(Y))
            continue;
        int o = atlas_outside_arb(xr[m], Y, a, prec);
        if (o < 0)
            goto done_x;
        if (o == 0)
            continue;
        arb_sqrt(y, Y, prec);
        c->n_off += 2;
        if (dbl)
        {
            /* a degenerate pair: det Hess U = 0 exactly there (a double root of the system) */
            c->n_degenerate += 2;
            snprintf(deg, degn, "2 off y = 0 (a pair y -> -y): fold of Q, each a degenerate saddle-node");
        }
        else if (!add_type(c, M, xr[m], y, 2, prec))
            goto done_x;
    }
    if ((ev & ATLAS_EV_PITCHFORK_Y) && centre < 0)
        goto done_x;
    /* on the axis: L5(x, a*, k0), simple roots but at a fold-axis event */
    eval_x(L, E->L5, a, kb, ctx, prec);
    slong n = arb_poly_degree(L), nr = n, dbl_axis = -1, dbl_axis2 = -1;
    if (n < 2 || arb_contains_zero(L->coeffs + n))
        goto done_x;
    acb_poly_set_arb_poly(Lc, L);
    r = _acb_vec_init(n);
    if ((ev & ATLAS_EV_FOLD_AXIS) && ndbl == 2)
    {
        /* two double roots, proven exactly at the point (a node of the fold-axis curve): the n - 4 isolated
           discs of L5 and the two root discs of L5' where L5 may vanish */
        if (n < 4 || !roots_two_double(r, Lc, n, prec))
            goto done_x;
        nr = n - 2;
        dbl_axis = n - 4;
        dbl_axis2 = n - 3;
    }
    else if (ev & ATLAS_EV_FOLD_AXIS)
    {
        /* exactly one double root x0, real (a simple zero of disc_x L5, notes/atlas.md), and not
           triple: a simple root of L5'. The n - 2 isolated discs of L5 (moved to the front) and
           the one root disc of L5' where L5 may vanish, disjoint from them, hold every root. */
        if (!atlas_roots_one_double(r, Lc, n, prec))
            goto done_x;
        nr = n - 1;
        dbl_axis = n - 2;
    }
    else if (acb_poly_find_roots(r, Lc, NULL, 0, prec) != n)
        goto done_x;
    for (slong m = 0; m < nr; m++)
        for (slong l = m + 1; l < nr; l++)
            if (acb_overlaps(r + m, r + l))
                goto done_x;
    /* real roots: those whose conjugate ball meets their own ball only */
    int isreal[8];
    for (slong m = 0; m < nr; m++)
        if ((isreal[m] = atlas_root_real(r, nr, m)) < 0)
            goto done_x;
    /* the exact circle points c_s = +-a* +-1 that the events put on a root */
    int oncircle[8] = { 0 }, in_disc = 0;
    for (int sidx = 0; sidx < 4; sidx++)
    {
        if (contact_s == NULL || !contact_s[sidx])
            continue;
        arb_set(t, a);
        if (sidx & 1)
            arb_neg(t, t);
        if (sidx & 2)
            arb_sub_ui(t, t, 1, prec);
        else
            arb_add_ui(t, t, 1, prec);
        int hit = -1, nhit = 0, nin = 0;
        for (slong m = 0; m < nr; m++)
            if (isreal[m] && arb_overlaps(acb_realref(r + m), t))
            {
                hit = (int) m;
                nhit++;
                arb_zero(Y);
                nin += atlas_outside_arb(acb_realref(r + m), Y, a, prec) == 0;
            }
        /* every root that may be c_s lies in a closed disc (at a = 1/2 the circle point a - 1 is the
           centre of the other disc): whichever it is, it is no equilibrium, the double root included */
        if (nhit >= 1 && nin == nhit)
        {
            in_disc = 1;
            continue;
        }
        if (nhit != 1 || hit == dbl_axis || hit == dbl_axis2)
            goto done_x;   /* (the double root on the circle: one equilibrium with two events, not decided) */
        oncircle[hit] = 1;   /* that root is c_s: on the circle, not in the domain */
    }
    /* the pitchfork's centre is a root of P(x, 0) = c (x + a)(x - a)(x^2 - a^2 - 1) L5: one root of L5
       at most may overlap it (else more precision) */
    if (centre >= 0)
    {
        int nov = 0;
        for (slong m = 0; m < nr; m++)
        {
            int o = isreal[m] && arb_overlaps(acb_realref(r + m), xr[centre]);
            nov += o;
            if (o && (m == dbl_axis || m == dbl_axis2 || oncircle[m]))
                goto done_x;   /* the centre is also the fold's or the contact's root: not decided */
        }
        if (nov > 1)
            goto done_x;
    }
    arb_zero(Y);
    arb_zero(y);
    for (slong m = 0; m < nr; m++)
    {
        if (!isreal[m] || oncircle[m])
            continue;
        arb_srcptr xm = acb_realref(r + m);
        int o = atlas_outside_arb(xm, Y, a, prec);
        if (o < 0)
            goto done_x;
        if (o == 0)
            continue;
        c->n_axis++;
        if (m == dbl_axis || m == dbl_axis2)
        {
            /* the fold on the axis: U_xx = 0 exactly there */
            c->n_degenerate++;
            if (c->n_degenerate == 2)
                snprintf(deg, degn, "2 on y = 0: folds of L5 (U_xx = 0), degenerate saddle-nodes");
            else
                snprintf(deg, degn, "1 on y = 0: fold of L5 (U_xx = 0), a degenerate saddle-node");
            continue;
        }
        if (centre >= 0 && arb_overlaps(xm, xr[centre]))
        {
            /* the pitchfork's centre: U_yy = 0 exactly, U_xx decides the kind */
            arb_struct h[3];
            for (int i = 0; i < 3; i++)
                arb_init(h + i);
            model_arb_eval(NULL, NULL, h, M, xm, y, prec);
            int sx = arb_is_positive(h + 0) ? 1 : arb_is_negative(h + 0) ? -1 : 0;
            for (int i = 0; i < 3; i++)
                arb_clear(h + i);
            if (sx == 0)
                goto done_x;
            c->n_degenerate++;
            snprintf(deg, degn, "1 on y = 0: pitchfork centre (U_yy = 0, U_xx %s 0)", sx > 0 ? ">" : "<");
            continue;
        }
        if (!add_type(c, M, xm, y, 1, prec))
            goto done_x;
    }
    c->status = ATLAS_OK;
    snprintf(c->reason, sizeof c->reason, "recomputed at the algebraic point%s",
             in_disc ? " (an event's root in a closed disc)" : "");
    ok = 1;
done_x:
    arb_clear(xr[0]); arb_clear(xr[1]);
done:
    if (r != NULL)
        _acb_vec_clear(r, arb_poly_degree(L));
    arb_clear(kb);
    arb_clear(a); arb_clear(t); arb_clear(u); arb_clear(Y); arb_clear(y); arb_clear(x0);
    arb_poly_clear(L); arb_poly_clear(Qp); arb_poly_clear(U0); arb_poly_clear(V0); arb_poly_clear(W);
    acb_poly_clear(Lc);
    model_arb_clear(M);
    foilx_params_clear(p);
    return ok;
}

static int same_count(const atlas_count_struct *a, const atlas_count_struct *b, int types)
{
    if (a->n_axis != b->n_axis || a->n_off != b->n_off || a->n_degenerate != b->n_degenerate)
        return 0;
    return !types || (a->n_saddle == b->n_saddle && a->n_max == b->n_max && a->n_min == b->n_min
                      && a->n_type_undecided == b->n_type_undecided);
}

/* hi - lo in types is m saddles and m maxima, or m saddles and m minima */
static int pair_diff(const atlas_count_struct *hi, const atlas_count_struct *lo, slong m)
{
    slong ds = hi->n_saddle - lo->n_saddle, dx = hi->n_max - lo->n_max, dn = hi->n_min - lo->n_min;
    return hi->n_type_undecided == lo->n_type_undecided && ds == m && ((dx == m && dn == 0) || (dn == m && dx == 0));
}

/* the kind's rule from the neighbours L, R; *types: whether the rule fixes the types */
static int rule(atlas_count_struct *c, char *deg, size_t degn, int *types, int ev, const atlas_count_struct *L,
                const atlas_count_struct *R)
{
    memset(c, 0, sizeof *c);
    deg[0] = '\0';
    *types = 1;
    c->status = ATLAS_UNDECIDED;
    if (L->status != ATLAS_OK || R->status != ATLAS_OK)
    {
        snprintf(c->reason, sizeof c->reason, "a neighbouring 2-cell is undecided");
        return 0;
    }
    const atlas_count_struct *lo = L->n_axis + L->n_off <= R->n_axis + R->n_off ? L : R;
    const atlas_count_struct *hi = lo == L ? R : L;
    int eq = same_count(L, R, 1);
    const char *bad = NULL;
    switch (ev)
    {
        case ATLAS_EV_FOLD:
            /* Q quadratic: its two roots merge; the pair is physical on both sides or on neither */
            if (eq)
                *c = *L;
            else if (hi->n_axis == lo->n_axis && hi->n_off == lo->n_off + 4 && pair_diff(hi, lo, 2))
            {
                *c = *lo;
                c->n_off += 2;
                c->n_degenerate += 2;
                snprintf(deg, degn, "2 off y = 0 (a pair y -> -y): fold of Q, each a degenerate saddle-node (saddle with a %s)",
                         hi->n_max > lo->n_max ? "maximum" : "minimum");
            }
            else
                bad = "the neighbours do not differ by one fold of Q";
            break;
        case ATLAS_EV_FOLD_AXIS:
            if (eq)
                *c = *L;   /* the double root lies in a disc */
            else if (hi->n_off == lo->n_off && hi->n_axis == lo->n_axis + 2 && pair_diff(hi, lo, 1))
            {
                *c = *lo;
                c->n_axis += 1;
                c->n_degenerate += 1;
                snprintf(deg, degn, "1 on y = 0: fold of L5, a degenerate saddle-node (saddle with a %s)",
                         hi->n_max > lo->n_max ? "maximum" : "minimum");
            }
            else
                bad = "the neighbours do not differ by one fold on the axis";
            break;
        case ATLAS_EV_PITCHFORK_Y:
            if (eq)
                *c = *L;   /* the centre lies in a disc */
            else if (hi->n_axis == lo->n_axis && hi->n_off == lo->n_off + 2 && pair_diff(hi, lo, 1))
            {
                /* the centre is degenerate; which type it had is not in the neighbours' totals */
                *c = *lo;
                c->n_degenerate = 1;
                *types = 0;
                snprintf(deg, degn, "1 on y = 0: pitchfork centre (U_yy = 0)");
            }
            else
                bad = "the neighbours do not differ by one pitchfork on y = 0";
            break;
        case ATLAS_EV_CONTACT_AXIS:
            /* the root on the circle is not in the domain: the count of the side where it is inside */
            if (eq)
                *c = *L;
            else if (hi->n_off == lo->n_off && hi->n_axis == lo->n_axis + 1
                     && hi->n_saddle + hi->n_max + hi->n_min == lo->n_saddle + lo->n_max + lo->n_min + 1)
                *c = *lo;
            else
                bad = "the neighbours do not differ by one root crossing a circle";
            break;
        case ATLAS_EV_SPURIOUS:
        case ATLAS_EV_SPURIOUS_AXIS:
            if (eq)
                *c = *L;
            else
                bad = "the count changes across a spurious event";
            break;
        default:
            bad = "no event of a known kind on the section";
    }
    if (bad != NULL)
    {
        snprintf(c->reason, sizeof c->reason, "%s", bad);
        c->status = ATLAS_UNDECIDED;
        return 0;
    }
    c->status = ATLAS_OK;
    snprintf(c->reason, sizeof c->reason, "the %s rule from the neighbouring 2-cells", atlas_event_name(ev));
    return 1;
}

/* Two kinds X1, X2 acting on different equilibria (each a simple event through its own factor): their
   rules applied in turn, on the totals on and off the axis. Every split of the neighbours' differences
   into the two events' own patterns is tried; 1 with the count at the point when all splits give the
   same totals (*ndeg: the degenerate ones, -1 when the splits differ there). */
static int rules_in_turn_k(slong *n_axis, slong *n_off, slong *ndeg, const int *kinds, const atlas_count_struct *L,
                           const atlas_count_struct *R);

/* the two kinds of ev in kinds[0..1]; 0 unless exactly two, and not a fold with a pitchfork-y */
static int two_kinds_of(int *kinds, int ev)
{
    int nk = 0;
    for (int b = 1; b <= ATLAS_EV_OTHER; b <<= 1)
        if (ev & b)
        {
            if (nk < 2)
                kinds[nk] = b;
            nk++;
        }
    return nk == 2 && ev != (ATLAS_EV_FOLD | ATLAS_EV_PITCHFORK_Y);
}

/* the same for the two kinds kinds[0], kinds[1] (possibly equal: two folds on the axis at a node) */
static int rules_in_turn_k(slong *n_axis, slong *n_off, slong *ndeg, const int *kinds, const atlas_count_struct *L,
                           const atlas_count_struct *R)
{
    /* per kind: on the axis or off it, its possible jumps L -> R, the change at the point relative to L */
    slong dA = R->n_axis - L->n_axis, dO = R->n_off - L->n_off;
    int found = 0;
    slong rA = 0, rO = 0, rD = 0;
    for (slong j0 = -1; j0 <= 1; j0++)
        for (slong j1 = -1; j1 <= 1; j1++)
        {
            slong jA = 0, jO = 0, pA = 0, pO = 0, dg = 0;
            slong jj[2] = { j0, j1 };
            for (int i = 0; i < 2; i++)
            {
                slong j = jj[i];
                switch (kinds[i])
                {
                    case ATLAS_EV_FOLD: jO += 4 * j; pO += 2 * j; dg += j ? 2 : 0; break;
                    case ATLAS_EV_PITCHFORK_Y: jO += 2 * j; pO += j < 0 ? 2 * j : 0; dg += j ? 1 : 0; break;
                    case ATLAS_EV_FOLD_AXIS: jA += 2 * j; pA += j; dg += j ? 1 : 0; break;
                    case ATLAS_EV_CONTACT_AXIS: jA += j; pA += j < 0 ? j : 0; break;
                }
            }
            if (jA != dA || jO != dO)
                continue;
            if (!found)
            {
                rA = pA; rO = pO; rD = dg;
                found = 1;
            }
            else if (rA != pA || rO != pO)
                return 0;
            else if (rD != dg)
                rD = -1;
        }
    if (!found)
        return 0;
    *n_axis = L->n_axis + rA;
    *n_off = L->n_off + rO;
    *ndeg = rD < 0 ? -1 : L->n_degenerate + rD;
    return 1;
}

/* the events on section j (exact: the curves at k that its polynomial divides) */
static void section_events(atlas_section_count_struct *sc, int *contact_s, const atlas_fibre_struct *Fb, const atlas_t A,
                           const fmpz_poly_struct *ck, slong j)
{
    const fmpz_poly_struct *p = Fb->sec[j].poly;
    fmpz_poly_t qq, rr;
    fmpz_poly_init(qq); fmpz_poly_init(rr);
    int first_contact = -1;
    for (slong i = 0; i < A->ncurves; i++)
        if (first_contact < 0 && atlas_curve_event(A->curve[i].name) == ATLAS_EV_CONTACT_AXIS)
            first_contact = (int) i;
    sc->events = 0;
    sc->mult = 0;
    sc->mult_x = 0;
    sc->nfac_x = 0;
    sc->sep = 0;   /* one irreducible p: never two factors */
    sc->axis_dbl2 = 0;   /* p square-free: never a double root */
    for (int s = 0; s < 4; s++)
        contact_s[s] = 0;
    for (slong i = 0; i < A->ncurves; i++)
    {
        slong m = 0;
        fmpz_poly_set(qq, ck + i);
        while (!fmpz_poly_is_zero(qq) && fmpz_poly_divides(rr, qq, p))
        {
            m++;
            fmpz_poly_swap(qq, rr);
        }
        if (m == 0)
            continue;
        int ev = atlas_curve_event(A->curve[i].name);
        sc->events |= ev;
        sc->mult = FLINT_MAX(sc->mult, m);
        if (!(ev & ATLAS_EV_SPURIOUS_ANY))
        {
            sc->mult_x = FLINT_MAX(sc->mult_x, m);
            sc->nfac_x = 1;   /* one irreducible p */
        }
        if (ev == ATLAS_EV_CONTACT_AXIS && first_contact >= 0 && i - first_contact < 4)
            contact_s[i - first_contact] = 1;
    }
    sc->kind[0] = '\0';
    for (int b = 1; b <= ATLAS_EV_OTHER; b <<= 1)
        if (sc->events & b)
            snprintf(sc->kind + strlen(sc->kind), sizeof sc->kind - strlen(sc->kind), "%s%s", sc->kind[0] ? "+" : "",
                     atlas_event_name(b));
    fmpz_poly_clear(qq); fmpz_poly_clear(rr);
}

/* the section's a* refined from its polynomial (the one root overlapping its ball), k exact */
typedef struct
{
    const atlas_fibre_struct *Fb;
    slong j;
}
sec_data;

static int sec_balls(arb_t a, arb_t k, void *data, slong prec)
{
    const sec_data *D = data;
    const atlas_section_struct *s = D->Fb->sec + D->j;
    slong d = fmpz_poly_degree(s->poly);
    acb_ptr z = _acb_vec_init(d);
    arb_fmpz_poly_complex_roots(z, s->poly, 0, prec);
    int nover = 0;
    for (slong m = 0; m < d; m++)
        if (acb_is_real(z + m) && arb_overlaps(acb_realref(z + m), s->value))
        {
            arb_set(a, acb_realref(z + m));
            nover++;
        }
    _acb_vec_clear(z, d);
    arb_set_fmpq(k, D->Fb->k, prec);
    return nover == 1;
}

int atlas_section_count_given(atlas_section_count_struct *sc, atlas_fibre_t Fb, const atlas_t A, slong j,
                              const int *contact_s)
{
    const atlas_count_struct *L = atlas_fibre_cell_count(Fb, A, j), *R = atlas_fibre_cell_count(Fb, A, j + 1);
    sec_data D = { Fb, j };
    return atlas_point_count(sc, A, L, R, contact_s, sec_balls, &D);
}

/* The shared steps of two events at one point: the neighbours certified, the two kinds' rules in turn
   (kinds[0], kinds[1]; NULL: they do not fit), the recomputation at a* with ndbl double roots, equal to
   the rules. Returns 0 when done (*dc, ddeg the point's count), else which step failed (1 a neighbour
   undecided, 2 no fit, 3 not recomputed, 4 they disagree: *n_rule, dc->n_axis + dc->n_off). */
static int rules_then_recompute(atlas_count_struct *dc, char *ddeg, size_t ddegn, slong *n_rule, const atlas_t A,
                                const atlas_count_struct *L, const atlas_count_struct *R, const int *kinds, int events,
                                slong ndbl, const int *contact_s, atlas_ball_fn balls, void *data)
{
    slong na, no, nd;
    if (L->status != ATLAS_OK || R->status != ATLAS_OK)
        return 1;
    if (kinds == NULL || !rules_in_turn_k(&na, &no, &nd, kinds, L, R))
        return 2;
    int got = 0;
    memset(dc, 0, sizeof *dc);
    for (slong prec = 128; prec <= 2048 && !got; prec *= 2)
        got = direct_prec(dc, ddeg, ddegn, A, balls, data, events, ndbl, contact_s, prec);
    if (!got)
        return 3;
    *n_rule = na + no;
    if (dc->n_axis != na || dc->n_off != no || (nd >= 0 && dc->n_degenerate != nd))
        return 4;
    return 0;
}

/* two kinds of event on different equilibria, each through its own factor to the first order: the
   count at the point is the recomputation's (each boundary equilibrium identified by its own event, the
   two distinct), which must equal the two rules applied in turn from the neighbours (notes/atlas.md,
   "Two events at one point") */
static int two_kinds(atlas_section_count_struct *sc, const atlas_t A, const atlas_count_struct *L,
                     const atlas_count_struct *R, int evx, const int *contact_s, atlas_ball_fn balls, void *data)
{
    atlas_count_struct *c = &sc->count, dc;
    char ddeg[120];
    int kinds[2];
    slong nr = 0;
    int r = rules_then_recompute(&dc, ddeg, sizeof ddeg, &nr, A, L, R, two_kinds_of(kinds, evx) ? kinds : NULL,
                                 sc->events, 1, contact_s, balls, data);
    if (r == 1)
        snprintf(c->reason, sizeof c->reason, "a neighbour is undecided");
    else if (r == 2)
        snprintf(c->reason, sizeof c->reason, "%s: the neighbours do not fit the two rules in turn, or not in one way",
                 sc->kind);
    else if (r == 3)
        snprintf(c->reason, sizeof c->reason, "%s: the recomputation at a* did not decide (two events: needed)", sc->kind);
    else if (r == 4)
        snprintf(c->reason, sizeof c->reason, "%s: the two rules in turn (%ld) and the recomputation at a* (%ld) disagree",
                 sc->kind, (long) nr, (long) (dc.n_axis + dc.n_off));
    if (r != 0)
        return c->status;
    *c = dc;
    snprintf(sc->degenerate, sizeof sc->degenerate, "%s", ddeg);
    sc->direct = 1;
    c->status = ATLAS_OK;
    if (strstr(dc.reason, "closed disc") != NULL)
        snprintf(c->reason, sizeof c->reason, "%.60s: recomputed at a* (each event's root identified, distinct, or in a "
                 "closed disc: no equilibrium), and the two rules in turn agree", sc->kind);
    else
        snprintf(c->reason, sizeof c->reason, "%s: recomputed at a* (each event's equilibrium identified, distinct), and "
                 "the two rules in turn agree", sc->kind);
    return c->status;
}

/* two folds on the axis at once (a node of the fold-axis curve, proven exactly: L5 has two distinct double
   roots and no triple one, sc->axis_dbl2). Along the line disc_x L5 = c d1 d2 near the point (d1, d2 the
   discriminants of the two clusters of two roots), of order 2 = ord d1 + ord d2 with both >= 1: each a
   simple zero, one fold on the axis each, on different roots. The count is the recomputation's (both
   double roots identified exactly), which must equal the fold-axis rule applied twice in turn. */
static int two_folds_axis(atlas_section_count_struct *sc, const atlas_t A, const atlas_count_struct *L,
                          const atlas_count_struct *R, const int *contact_s, atlas_ball_fn balls, void *data)
{
    atlas_count_struct *c = &sc->count, dc;
    char ddeg[120];
    const int kinds[2] = { ATLAS_EV_FOLD_AXIS, ATLAS_EV_FOLD_AXIS };
    slong nr = 0;
    int r = rules_then_recompute(&dc, ddeg, sizeof ddeg, &nr, A, L, R, kinds, sc->events, 2, contact_s, balls, data);
    if (r == 1)
        snprintf(c->reason, sizeof c->reason, "a neighbour is undecided");
    else if (r == 2)
        snprintf(c->reason, sizeof c->reason, "%s twice (a node): the neighbours do not fit two folds on the axis", sc->kind);
    else if (r == 3)
        snprintf(c->reason, sizeof c->reason, "%s twice (a node): the recomputation at a* did not decide", sc->kind);
    else if (r == 4)
        snprintf(c->reason, sizeof c->reason, "%s twice (a node): the two rules in turn (%ld) and the recomputation at a* "
                 "(%ld) disagree", sc->kind, (long) nr, (long) (dc.n_axis + dc.n_off));
    if (r != 0)
        return c->status;
    *c = dc;
    snprintf(sc->degenerate, sizeof sc->degenerate, "%s", ddeg);
    sc->direct = 1;
    c->status = ATLAS_OK;
    snprintf(c->reason, sizeof c->reason, "%.60s twice (a node: two double roots of L5, exactly): recomputed at a*, and the "
             "fold-axis rule twice in turn agrees", sc->kind);
    return c->status;
}

int atlas_point_count(atlas_section_count_struct *sc, const atlas_t A, const atlas_count_struct *L,
                      const atlas_count_struct *R, const int *contact_s, atlas_ball_fn balls, void *data)
{
    atlas_count_struct *c = &sc->count;
    memset(c, 0, sizeof *c);
    sc->direct = 0;
    sc->degenerate[0] = '\0';
    c->status = ATLAS_UNDECIDED;
    /* the meets-spurious events change no count (notes/atlas.md, "Two events at one point"): an on-axis
       root at a source or N3 is inside a disc; a root of Q over a spurious abscissa keeps its closed-form
       point, distinct from the spurious one (checked at the point by the recomputation). So the rule is
       that of the one other kind X, which must vanish to the first order from one factor. */
    int evx = sc->events & ~ATLAS_EV_SPURIOUS_ANY;
    int ev = evx != 0 ? evx : (sc->events & ATLAS_EV_SPURIOUS ? ATLAS_EV_SPURIOUS : sc->events);
    int single = ev != 0 && (ev & (ev - 1)) == 0;
    if (!single && sc->sep && sc->nfac_x == 2 && sc->mult_x == 1 && (evx & ATLAS_EV_OTHER) == 0)
        return two_kinds(sc, A, L, R, evx, contact_s, balls, data);
    if (!single)
    {
        snprintf(c->reason, sizeof c->reason, "%s at one point: several kinds of event at once", sc->kind);
        return c->status;
    }
    if (evx != 0 && sc->nfac_x != 1)
    {
        snprintf(c->reason, sizeof c->reason, "%ld curve factors of the %s curve meet at the point", (long) sc->nfac_x,
                 atlas_event_name(evx));
        return c->status;
    }
    if (sc->axis_dbl2 && sc->events == ATLAS_EV_FOLD_AXIS && sc->nfac_x == 1 && sc->mult_x == 2)
        return two_folds_axis(sc, A, L, R, contact_s, balls, data);
    if (evx != 0 ? sc->mult_x != 1 : sc->mult != 1 && sc->events != ATLAS_EV_SPURIOUS)
    {
        snprintf(c->reason, sizeof c->reason, "a multiple root (multiplicity %ld) of the %s curve",
                 (long) (evx != 0 ? sc->mult_x : sc->mult), sc->kind);
        return c->status;
    }
    int types;
    if (!rule(c, sc->degenerate, sizeof sc->degenerate, &types, ev, L, R))
        return c->status;
    /* the recomputation at the algebraic point */
    atlas_count_struct dc;
    char ddeg[120];
    int got = 0;
    memset(&dc, 0, sizeof dc);
    for (slong prec = 128; prec <= 2048 && !got; prec *= 2)
        got = direct_prec(&dc, ddeg, sizeof ddeg, A, balls, data, sc->events, 1, contact_s, prec);
    if (got)
    {
        if (!same_count(&dc, c, types))
        {
            snprintf(c->reason, sizeof c->reason, "the %s rule (%ld) and the recomputation at a* (%ld) disagree",
                     sc->kind, (long) (c->n_axis + c->n_off), (long) (dc.n_axis + dc.n_off));
            c->status = ATLAS_UNDECIDED;
            return c->status;
        }
        if (!types)
            snprintf(sc->degenerate, sizeof sc->degenerate, "%s", ddeg);
        c->n_saddle = dc.n_saddle;
        c->n_max = dc.n_max;
        c->n_min = dc.n_min;
        c->n_type_undecided = dc.n_type_undecided;
        sc->direct = 1;
        snprintf(c->reason, sizeof c->reason, "the %s rule, and recomputed at a*", sc->kind);
    }
    else if (sc->events != ev)
    {
        /* two events at the point: the rule of X rests on the meets-spurious ones changing nothing, which
           the recomputation proves (only_closed_form); without it, undecided */
        snprintf(c->reason, sizeof c->reason, "%s: the recomputation at a* did not decide (needed with two events)",
                 sc->kind);
        c->status = ATLAS_UNDECIDED;
    }
    else if (!types)
    {
        /* the count is the rule's; the others' types are not separated from the centre's */
        c->n_type_undecided = c->n_axis + c->n_off - c->n_degenerate;
        c->n_saddle = c->n_max = c->n_min = 0;
    }
    return c->status;
}

slong atlas_fibre_count_sections(atlas_fibre_t Fb, const atlas_t A)
{
    if (Fb->status != ATLAS_OK)
        return 0;
    slong ndec = 0;
    if (Fb->scount == NULL)
    {
        const fmpz_mpoly_ctx_struct *ctx = A->S->ctx;
        Fb->scount = flint_calloc(FLINT_MAX(1, Fb->nsec), sizeof(atlas_section_count_struct));
        fmpz_poly_struct *ck = flint_malloc(FLINT_MAX(1, A->ncurves) * sizeof(fmpz_poly_struct));
        for (slong i = 0; i < A->ncurves; i++)
        {
            fmpz_poly_init(ck + i);
            atlas_poly_at_k(ck + i, A->curve[i].f, Fb->k, ctx);
        }
        for (slong j = 0; j < Fb->nsec; j++)
        {
            int contact_s[4];
            section_events(Fb->scount + j, contact_s, Fb, A, ck, j);
            atlas_section_count_given(Fb->scount + j, Fb, A, j, contact_s);
        }
        for (slong i = 0; i < A->ncurves; i++)
            fmpz_poly_clear(ck + i);
        flint_free(ck);
    }
    for (slong j = 0; j < Fb->nsec; j++)
        ndec += Fb->scount[j].count.status == ATLAS_OK;
    return ndec;
}
