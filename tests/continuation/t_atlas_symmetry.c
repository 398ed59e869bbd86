/* What the equilibria depend on (notes/atlas.md, "The parameter space"):
   1. exact identities of the symbolic system of (1.4) (poly_system, x, y, a,
      q1, q2, R): px, py homogeneous of degree 2 in (q1, q2), den free of them
      (U -> m^2 U); px, py, den homogeneous in (x, y, a, R) with
      deg px - deg den = deg py - deg den = -1 (grad U -> grad U / l);
      mirror x -> -x, q1 <-> q2: px/den -> -px/den, py/den -> py/den;
      sign (q1, q2) -> -(q1, q2): px, py, den unchanged; y -> -y: px even,
      py odd, den even;
   2. the Hessian transforms (balls, model_arb at random rational points):
      scaling Hess -> m^2 Hess / l^2, mirror Hess_xy -> -Hess_xy (same
      eigenvalues), sign: unchanged; so the types of U are preserved;
   3. the certified enumeration at random rational parameters (fixed seed):
      the same count and types at (a, q1, q2, R), (l a, m q1, m q2, l R),
      (a, q2, q1, R), (a, -q1, -q2, R) and at the strip point (A, 1, k, 1) of
      atlas_reduce_params, positions mapped as claimed. */
#include "harness.h"
#include "cont_atlas.h"
#include "model.h"
#include "poly_system.h"
#include "poly_equilibria.h"

static void check_homogeneous(const fmpq_mpoly_t f, const poly_system_struct *C, const slong *vars, int nv,
                              slong *deg, const char *what)
{
    ulong e[6];
    slong d0 = -1;
    int ok = 1;
    for (slong i = 0; i < fmpq_mpoly_length(f, C->ctx); i++)
    {
        fmpq_mpoly_get_term_exp_ui(e, f, i, C->ctx);
        slong d = 0;
        for (int v = 0; v < nv; v++)
            d += (slong) e[vars[v]];
        if (d0 < 0)
            d0 = d;
        ok &= d == d0;
    }
    TEST_CHECK(ok && d0 >= 0, "%s is not homogeneous", what);
    *deg = d0;
}

/* f with variables substituted by +-gens: img[v] = sgn[v] * gen(perm[v]) */
static void subst(fmpq_mpoly_t res, const fmpq_mpoly_t f, const poly_system_struct *C, const int *perm, const int *sgn)
{
    fmpq_mpoly_struct img[6], *pimg[6];
    for (int v = 0; v < 6; v++)
    {
        fmpq_mpoly_init(img + v, C->ctx);
        fmpq_mpoly_gen(img + v, perm[v], C->ctx);
        fmpq_mpoly_scalar_mul_si(img + v, img + v, sgn[v], C->ctx);
        pimg[v] = img + v;
    }
    fmpq_mpoly_compose_fmpq_mpoly(res, f, pimg, C->ctx, C->ctx);
    for (int v = 0; v < 6; v++)
        fmpq_mpoly_clear(img + v, C->ctx);
}

/* f(s) * den == sign * f * den(s) */
static int ratio_identity(const fmpq_mpoly_t f, const poly_system_struct *C, const int *perm, const int *sg, int sign)
{
    fmpq_mpoly_t fs, ds, l, r;
    fmpq_mpoly_init(fs, C->ctx); fmpq_mpoly_init(ds, C->ctx); fmpq_mpoly_init(l, C->ctx); fmpq_mpoly_init(r, C->ctx);
    subst(fs, f, C, perm, sg);
    subst(ds, C->den, C, perm, sg);
    fmpq_mpoly_mul(l, fs, C->den, C->ctx);
    fmpq_mpoly_mul(r, f, ds, C->ctx);
    if (sign < 0)
        fmpq_mpoly_neg(r, r, C->ctx);
    int ok = fmpq_mpoly_equal(l, r, C->ctx);
    fmpq_mpoly_clear(fs, C->ctx); fmpq_mpoly_clear(ds, C->ctx); fmpq_mpoly_clear(l, C->ctx); fmpq_mpoly_clear(r, C->ctx);
    return ok;
}

static void check_identities(void)
{
    const poly_system_struct *C = poly_system_symbolic_shared();
    const slong lengths[4] = { POLY_VAR_X, POLY_VAR_Y, POLY_VAR_A, POLY_VAR_R }, qs[2] = { POLY_VAR_Q1, POLY_VAR_Q2 };
    slong dpx, dpy, dden, qpx, qpy;
    check_homogeneous(C->px, C, lengths, 4, &dpx, "px in (x, y, a, R)");
    check_homogeneous(C->py, C, lengths, 4, &dpy, "py in (x, y, a, R)");
    check_homogeneous(C->den, C, lengths, 4, &dden, "den in (x, y, a, R)");
    TEST_CHECK(dpx - dden == -1 && dpy - dden == -1, "degrees px %ld py %ld den %ld: grad U is not of degree -1",
               (long) dpx, (long) dpy, (long) dden);
    check_homogeneous(C->px, C, qs, 2, &qpx, "px in (q1, q2)");
    check_homogeneous(C->py, C, qs, 2, &qpy, "py in (q1, q2)");
    TEST_CHECK(qpx == 2 && qpy == 2, "degrees in q: px %ld, py %ld (expected 2: U -> m^2 U)", (long) qpx, (long) qpy);
    TEST_CHECK(fmpq_mpoly_degree_si(C->den, POLY_VAR_Q1, C->ctx) <= 0 && fmpq_mpoly_degree_si(C->den, POLY_VAR_Q2, C->ctx) <= 0,
               "den depends on q1, q2");
    const int id[6] = { 0, 1, 2, 3, 4, 5 }, one[6] = { 1, 1, 1, 1, 1, 1 };
    const int mperm[6] = { POLY_VAR_X, POLY_VAR_Y, POLY_VAR_A, POLY_VAR_Q2, POLY_VAR_Q1, POLY_VAR_R };
    const int msg[6] = { -1, 1, 1, 1, 1, 1 };
    TEST_CHECK(ratio_identity(C->px, C, mperm, msg, -1), "mirror: px/den does not change sign");
    TEST_CHECK(ratio_identity(C->py, C, mperm, msg, 1), "mirror: py/den is not invariant");
    const int ssg[6] = { 1, 1, 1, -1, -1, 1 };
    fmpq_mpoly_t t;
    fmpq_mpoly_init(t, C->ctx);
    subst(t, C->px, C, id, ssg);
    TEST_CHECK(fmpq_mpoly_equal(t, C->px, C->ctx), "sign: px changes");
    subst(t, C->py, C, id, ssg);
    TEST_CHECK(fmpq_mpoly_equal(t, C->py, C->ctx), "sign: py changes");
    const int ysg[6] = { 1, -1, 1, 1, 1, 1 };
    TEST_CHECK(ratio_identity(C->px, C, id, ysg, 1) && ratio_identity(C->py, C, id, ysg, -1),
               "y -> -y: px/den not even or py/den not odd");
    subst(t, C->den, C, id, ysg);
    TEST_CHECK(fmpq_mpoly_equal(t, C->den, C->ctx), "den not even in y");
    (void) one;
    fmpq_mpoly_clear(t, C->ctx);
}

static void rand_q(fmpq_t q, flint_rand_t st, slong num, slong den, int allow_neg)
{
    fmpz_set_si(fmpq_numref(q), 1 + (slong) n_randint(st, (ulong) num));
    fmpz_set_si(fmpq_denref(q), 1 + (slong) n_randint(st, (ulong) den));
    fmpq_canonicalise(q);
    if (allow_neg && n_randint(st, 2))
        fmpq_neg(q, q);
}

/* Hess at (x, y) for p, balls */
static void hess_at(arb_ptr h, arb_t U, const foilx_params_t p, const arb_t x, const arb_t y)
{
    model_arb_t M;
    model_arb_init(M, p, 128);
    model_arb_eval(U, NULL, h, M, x, y, 128);
    model_arb_clear(M);
}

static void check_hessians(flint_rand_t st)
{
    for (int it = 0; it < TEST_ITERS(40); it++)
    {
        foilx_params_t p, q;
        fmpq_t l, m, xq, yq;
        arb_t x, y, xs, ys, U0, U1, t;
        arb_ptr h0 = _arb_vec_init(3), h1 = _arb_vec_init(3);
        foilx_params_init(p); foilx_params_init(q);
        fmpq_init(l); fmpq_init(m); fmpq_init(xq); fmpq_init(yq);
        arb_init(x); arb_init(y); arb_init(xs); arb_init(ys); arb_init(U0); arb_init(U1); arb_init(t);
        rand_q(p->a, st, 30, 10, 0);
        rand_q(p->q1, st, 9, 4, 1);
        rand_q(p->q2, st, 9, 4, 1);
        rand_q(p->R, st, 10, 10, 0);
        rand_q(l, st, 7, 5, 0);
        rand_q(m, st, 7, 5, 1);
        /* a point far from the sources: |x|, |y| > a + R + 1 */
        fmpq_add(xq, p->a, p->R);
        fmpq_add_si(xq, xq, 1 + (slong) n_randint(st, 4));
        rand_q(yq, st, 20, 3, 1);
        arb_set_fmpq(x, xq, 128);
        arb_set_fmpq(y, yq, 128);
        hess_at(h0, U0, p, x, y);
        /* scaling */
        foilx_params_set(q, p);
        fmpq_mul(q->a, p->a, l); fmpq_mul(q->R, p->R, l);
        fmpq_mul(q->q1, p->q1, m); fmpq_mul(q->q2, p->q2, m);
        arb_set_fmpq(t, l, 128);
        arb_mul(xs, x, t, 128);
        arb_mul(ys, y, t, 128);
        hess_at(h1, U1, q, xs, ys);
        arb_set_fmpq(t, m, 128);
        arb_sqr(t, t, 128);
        arb_div(U1, U1, t, 128);
        int ok = arb_overlaps(U0, U1);
        arb_set_fmpq(xs, l, 128);
        arb_sqr(xs, xs, 128);
        arb_div(t, xs, t, 128);   /* l^2 / m^2 */
        for (int k = 0; k < 3; k++)
        {
            arb_mul(h1 + k, h1 + k, t, 128);
            ok &= arb_overlaps(h0 + k, h1 + k);
        }
        TEST_CHECK(ok, "scaling: U or Hess not as claimed at iteration %d", it);
        /* mirror */
        foilx_params_set(q, p);
        fmpq_set(q->q1, p->q2); fmpq_set(q->q2, p->q1);
        arb_neg(xs, x);
        hess_at(h1, U1, q, xs, y);
        TEST_CHECK(arb_overlaps(U0, U1) && arb_overlaps(h0 + 0, h1 + 0) && arb_overlaps(h0 + 2, h1 + 2)
                       && (arb_neg(h1 + 1, h1 + 1), arb_overlaps(h0 + 1, h1 + 1)),
                   "mirror: U or Hess not as claimed at iteration %d", it);
        /* sign */
        foilx_params_set(q, p);
        fmpq_neg(q->q1, p->q1); fmpq_neg(q->q2, p->q2);
        hess_at(h1, U1, q, x, y);
        TEST_CHECK(arb_overlaps(U0, U1) && arb_overlaps(h0 + 0, h1 + 0) && arb_overlaps(h0 + 1, h1 + 1)
                       && arb_overlaps(h0 + 2, h1 + 2), "sign: U or Hess changed at iteration %d", it);
        /* not a symmetry: (q1, q2) -> (q1, -q2) changes U (the cross term) */
        foilx_params_set(q, p);
        fmpq_neg(q->q2, p->q2);
        hess_at(h1, U1, q, x, y);
        TEST_CHECK(!arb_overlaps(U0, U1), "(q1, -q2) gives the same U at iteration %d", it);
        _arb_vec_clear(h0, 3); _arb_vec_clear(h1, 3);
        foilx_params_clear(p); foilx_params_clear(q);
        fmpq_clear(l); fmpq_clear(m); fmpq_clear(xq); fmpq_clear(yq);
        arb_clear(x); arb_clear(y); arb_clear(xs); arb_clear(ys); arb_clear(U0); arb_clear(U1); arb_clear(t);
    }
}

typedef struct
{
    slong n, nmax, nsad, nmin;
    int ok;
}
summary;

static summary solve(poly_equilibria_t E, const foilx_params_t p)
{
    poly_equilibria_opts_t o;
    poly_equilibria_opts_init(o);
    o->digits = 10;
    poly_equilibria_solve(E, p, o);
    summary s = { E->n, 0, 0, 0, E->status == POLY_CERTIFIED };
    for (slong i = 0; i < E->n; i++)
    {
        s.nmax += E->eq[i].potential_type == POTENTIAL_MAXIMUM;
        s.nmin += E->eq[i].potential_type == POTENTIAL_MINIMUM;
        s.nsad += E->eq[i].potential_type == POTENTIAL_SADDLE;
    }
    return s;
}

static int same(summary a, summary b)
{
    return a.ok && b.ok && a.n == b.n && a.nmax == b.nmax && a.nmin == b.nmin && a.nsad == b.nsad;
}

/* every box of E, mapped by (x, y) -> (sx * l x, l y), meets a box of F */
static int boxes_map(const poly_equilibria_t E, const poly_equilibria_t F, int sx, const fmpq_t l)
{
    arb_t x, y, t;
    arb_init(x); arb_init(y); arb_init(t);
    int ok = E->n == F->n;
    arb_set_fmpq(t, l, 128);
    for (slong i = 0; i < E->n && ok; i++)
    {
        arb_mul(x, E->eq[i].x, t, 128);
        if (sx < 0)
            arb_neg(x, x);
        arb_mul(y, E->eq[i].y, t, 128);
        int hit = 0;
        for (slong j = 0; j < F->n; j++)
            hit |= arb_overlaps(x, F->eq[j].x) && arb_overlaps(y, F->eq[j].y);
        ok &= hit;
    }
    arb_clear(x); arb_clear(y); arb_clear(t);
    return ok;
}

static void check_enumeration(flint_rand_t st)
{
    for (int it = 0; it < TEST_ITERS(15); it++)
    {
        foilx_params_t p, q;
        fmpq_t l, m, A, k;
        int mir;
        poly_equilibria_t E, F;
        foilx_params_init(p); foilx_params_init(q);
        fmpq_init(l); fmpq_init(m); fmpq_init(A); fmpq_init(k);
        poly_equilibria_init(E); poly_equilibria_init(F);
        rand_q(p->a, st, 40, 10, 0);
        rand_q(p->q1, st, 9, 4, 1);
        rand_q(p->q2, st, 9, 4, 1);
        rand_q(p->R, st, 10, 6, 0);
        rand_q(l, st, 7, 5, 0);
        rand_q(m, st, 7, 5, 1);
        char *ps = fmpq_get_str(NULL, 10, p->a), *q1s = fmpq_get_str(NULL, 10, p->q1), *q2s = fmpq_get_str(NULL, 10, p->q2),
             *Rs = fmpq_get_str(NULL, 10, p->R);
        summary s0 = solve(E, p);
        foilx_params_set(q, p);
        fmpq_mul(q->a, p->a, l); fmpq_mul(q->R, p->R, l);
        fmpq_mul(q->q1, p->q1, m); fmpq_mul(q->q2, p->q2, m);
        summary s1 = solve(F, q);
        TEST_CHECK(same(s0, s1) && boxes_map(E, F, 1, l), "scaling at a=%s q1=%s q2=%s R=%s: %ld vs %ld", ps, q1s, q2s, Rs,
                   (long) s0.n, (long) s1.n);
        foilx_params_set(q, p);
        fmpq_set(q->q1, p->q2); fmpq_set(q->q2, p->q1);
        fmpq_one(l);
        s1 = solve(F, q);
        TEST_CHECK(same(s0, s1) && boxes_map(E, F, -1, l), "mirror at a=%s q1=%s q2=%s R=%s: %ld vs %ld", ps, q1s, q2s, Rs,
                   (long) s0.n, (long) s1.n);
        foilx_params_set(q, p);
        fmpq_neg(q->q1, p->q1); fmpq_neg(q->q2, p->q2);
        s1 = solve(F, q);
        TEST_CHECK(same(s0, s1) && boxes_map(E, F, 1, l), "sign at a=%s q1=%s q2=%s R=%s", ps, q1s, q2s, Rs);
        /* the strip point */
        TEST_CHECK(atlas_reduce_params(A, k, &mir, p), "reduce refused");
        TEST_CHECK(fmpq_cmp_si(k, 1) <= 0 && fmpq_cmp_si(k, -1) >= 0, "k out of [-1, 1]");
        foilx_params_init(q);
        fmpq_set(q->a, A);
        fmpq_one(q->q1);
        fmpq_set(q->q2, k);
        fmpq_one(q->R);
        s1 = solve(F, q);
        fmpq_inv(l, p->R);
        TEST_CHECK(same(s0, s1) && boxes_map(E, F, mir ? -1 : 1, l), "strip point (A, k) = (%s, %s) of a=%s q1=%s q2=%s R=%s",
                   fmpq_get_str(NULL, 10, A), fmpq_get_str(NULL, 10, k), ps, q1s, q2s, Rs);
        flint_free(ps); flint_free(q1s); flint_free(q2s); flint_free(Rs);
        poly_equilibria_clear(E); poly_equilibria_clear(F);
        foilx_params_clear(p); foilx_params_clear(q);
        fmpq_clear(l); fmpq_clear(m); fmpq_clear(A); fmpq_clear(k);
    }
}

int main(void)
{
    flint_rand_t st;
    flint_randinit(st);
    check_identities();
    check_hessians(st);
    check_enumeration(st);
    flint_randclear(st);
    return foilx_test_finish("t_atlas_symmetry");
}
