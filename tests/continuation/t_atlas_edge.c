/* The exact count on the edge k = 1 (atlas_edge_count):
   - at 150 random rational a (fixed seed) it equals the core's certified
     enumeration at (a, k = 1) in count and types; with R = 2 (and q1 = q2 =
     3/7) at a it equals the core at a/2 (the scaling);
   - at every critical value a* of the table of q1 = q2 (the 7 irrational ones
     and a = 1/2, 1) it is certified and equals the count from the paper's
     closed forms (Sec. 2.1, R = 1), written out here again in qqbar: the
     origin when a > 1; x^2 = 1 +- sqrt(a^4 + 2a^2) on y = 0; y^2 = 1 +-
     sqrt(a^4 - 2a^2) on x = 0; double roots and y^2 = 0 make degenerate
     equilibria; the other types by the Hessian over balls of those points;
   - refused inputs: q1 != q2, a reducible polynomial, a ball without the
     root or with two, a* <= 0. */
#include <string.h>
#include <calcium/qqbar.h>
#include "harness.h"
#include "cont_atlas.h"
#include "cont_bif.h"
#include "model.h"
#include "poly_classify.h"

static void sys_init(bif_system_t S, slong q, slong qd, slong R)
{
    foilx_params_t p;
    foilx_params_init(p);
    fmpq_set_si(p->q1, q, qd);
    fmpq_set_si(p->q2, q, qd);
    fmpq_set_si(p->R, R, 1);
    bif_system_init(S, p);
    foilx_params_clear(p);
}

/* a = n/d as a polynomial and an exact ball */
static int count_rational(atlas_count_struct *c, const bif_system_t S, const fmpq_t a)
{
    fmpz_poly_t f;
    arb_t b;
    char deg[240];
    fmpz_poly_init(f);
    arb_init(b);
    fmpz_t m;
    fmpz_init(m);
    fmpz_neg(m, fmpq_numref(a));
    fmpz_poly_set_coeff_fmpz(f, 1, fmpq_denref(a));
    fmpz_poly_set_coeff_fmpz(f, 0, m);
    fmpz_clear(m);
    arb_set_fmpq(b, a, 128);
    int st = atlas_edge_count(c, deg, sizeof deg, S, f, b, 128);
    fmpz_poly_clear(f);
    arb_clear(b);
    return st;
}

static int same(const atlas_count_struct *x, const atlas_count_struct *y)
{
    return x->n_axis == y->n_axis && x->n_off == y->n_off && x->n_saddle == y->n_saddle && x->n_max == y->n_max
           && x->n_min == y->n_min && x->n_degenerate == y->n_degenerate;
}

static void check_random(flint_rand_t st)
{
    bif_system_t S1, S2;
    sys_init(S1, 1, 1, 1);
    sys_init(S2, 3, 7, 2);
    fmpq_t a, a2, k;
    fmpq_init(a); fmpq_init(a2); fmpq_init(k);
    fmpq_one(k);
    slong n = TEST_ITERS(150), compared = 0, nz = 0;
    for (slong it = 0; it < n; it++)
    {
        slong d = 1 + n_randint(st, 400);
        fmpq_set_si(a, 1 + n_randint(st, 3 * d), d);   /* a in (0, 3] */
        atlas_count_struct ce, cc;
        int se = count_rational(&ce, S1, a);
        int sc = atlas_core_count(&cc, a, k);
        char *as = fmpq_get_str(NULL, 10, a);
        TEST_CHECK(se == ATLAS_OK, "a = %s: %s", as, ce.reason);
        if (se == ATLAS_OK && sc == ATLAS_OK)
        {
            TEST_CHECK(same(&ce, &cc), "a = %s: edge %ld+%ld (%ld s %ld M %ld m), core %ld+%ld (%ld s %ld M %ld m)", as,
                       (long) ce.n_axis, (long) ce.n_off, (long) ce.n_saddle, (long) ce.n_max, (long) ce.n_min,
                       (long) cc.n_axis, (long) cc.n_off, (long) cc.n_saddle, (long) cc.n_max, (long) cc.n_min);
            compared++;
            nz += ce.n_axis + ce.n_off > 0;
        }
        if (it % 5 == 0)
        {
            /* R = 2, q1 = q2 = 3/7 at 2a: the count of R = 1 at a */
            fmpq_mul_si(a2, a, 2);
            atlas_count_struct c2;
            int s2 = count_rational(&c2, S2, a2);
            TEST_CHECK(s2 == ATLAS_OK && se == ATLAS_OK && same(&c2, &ce), "a = %s, R = 2 at 2a: %s", as, c2.reason);
        }
        flint_free(as);
    }
    TEST_CHECK(compared >= n * 9 / 10 && nz >= n / 4, "compared %ld of %ld, %ld with equilibria", (long) compared, (long) n,
               (long) nz);
    printf("  random rational a on k = 1: %ld compared with the core, %ld with equilibria\n", (long) compared, (long) nz);
    fmpq_clear(a); fmpq_clear(a2); fmpq_clear(k);
    bif_system_clear(S1);
    bif_system_clear(S2);
}

/* the type of the nondegenerate point (x, y) by the Hessian over its balls */
static void add_type(atlas_count_struct *c, const qqbar_t x, const qqbar_t y, const qqbar_t a, slong w)
{
    foilx_params_t p;
    model_arb_t M;
    arb_t xb, yb;
    foilx_params_init(p);
    fmpq_one(p->q1);
    fmpq_one(p->q2);
    model_arb_init(M, p, 256);
    arb_init(xb); arb_init(yb);
    qqbar_get_arb(M->a, a, 256);
    qqbar_get_arb(xb, x, 256);
    qqbar_get_arb(yb, y, 256);
    int t = poly_hessian_type(M, xb, yb, 256);
    if (t == POTENTIAL_SADDLE)
        c->n_saddle += w;
    else if (t == POTENTIAL_MAXIMUM)
        c->n_max += w;
    else if (t == POTENTIAL_MINIMUM)
        c->n_min += w;
    else
        c->n_type_undecided += w;
    arb_clear(xb); arb_clear(yb);
    model_arb_clear(M);
    foilx_params_clear(p);
}

/* the paper's closed forms at a* (R = 1) */
static void paper_count(atlas_count_struct *c, const qqbar_t a)
{
    qqbar_t a2, s, t, x, y, zero, d;
    qqbar_init(a2); qqbar_init(s); qqbar_init(t); qqbar_init(x); qqbar_init(y); qqbar_init(zero); qqbar_init(d);
    memset(c, 0, sizeof *c);
    qqbar_mul(a2, a, a);
    int origin_pitchfork = 0;
    /* x = 0: y^2 = 1 +- sqrt(a^4 - 2a^2), real for a^4 >= 2a^2 */
    qqbar_mul(s, a2, a2);
    qqbar_mul_2exp_si(t, a2, 1);
    qqbar_sub(s, s, t);
    if (qqbar_sgn_re(s) >= 0)
    {
        int dbl = qqbar_is_zero(s);
        qqbar_sqrt(s, s);
        for (int sg = 0; sg < (dbl ? 1 : 2); sg++)
        {
            qqbar_one(t);
            if (sg)
                qqbar_sub(t, t, s);
            else
                qqbar_add(t, t, s);
            if (qqbar_is_zero(t))
            {
                origin_pitchfork = 1;   /* y^2 = 0: the pair is at the origin */
                continue;
            }
            if (qqbar_sgn_re(t) <= 0)
                continue;
            qqbar_add(d, t, a2);
            qqbar_sub_ui(d, d, 1);
            if (qqbar_sgn_re(d) <= 0)
                continue;   /* inside the discs */
            c->n_off += 2;
            if (dbl)
                c->n_degenerate += 2;
            else
            {
                qqbar_sqrt(y, t);
                add_type(c, zero, y, a, 2);
            }
        }
    }
    /* y = 0: the origin when a > 1; x^2 = 1 +- sqrt(a^4 + 2a^2) when outside both discs */
    qqbar_sub_ui(d, a, 1);
    if (qqbar_sgn_re(d) > 0)
    {
        c->n_axis++;
        if (origin_pitchfork)
            c->n_degenerate++;
        else
            add_type(c, zero, zero, a, 1);
    }
    qqbar_mul(s, a2, a2);
    qqbar_mul_2exp_si(t, a2, 1);
    qqbar_add(s, s, t);
    qqbar_sqrt(s, s);
    for (int sg = 0; sg < 2; sg++)
    {
        qqbar_one(t);
        if (sg)
            qqbar_sub(t, t, s);
        else
            qqbar_add(t, t, s);
        if (qqbar_sgn_re(t) <= 0)
            continue;
        qqbar_sqrt(x, t);
        for (int pm = 0; pm < 2; pm++)
        {
            if (pm)
                qqbar_neg(x, x);
            int out = 1;
            for (int side = 0; side < 2; side++)
            {
                if (side)
                    qqbar_add(d, x, a);
                else
                    qqbar_sub(d, x, a);
                qqbar_mul(d, d, d);
                qqbar_sub_ui(d, d, 1);
                out &= qqbar_sgn_re(d) > 0;
            }
            if (out)
            {
                c->n_axis++;
                add_type(c, x, zero, a, 1);
            }
        }
    }
    qqbar_clear(a2); qqbar_clear(s); qqbar_clear(t); qqbar_clear(x); qqbar_clear(y); qqbar_clear(zero); qqbar_clear(d);
}

static void check_critical(void)
{
    foilx_params_t p;
    bif_opts_t o;
    bif_table_t T;
    bif_system_t S;
    foilx_params_init(p);
    fmpq_one(p->q1);
    fmpq_one(p->q2);
    bif_opts_init(o);
    bif_table_init(T);
    sys_init(S, 1, 1, 1);
    TEST_CHECK(bif_table_compute(T, p, o) == BIF_OK, "the table of q1 = q2 is certified");
    slong nirr = 0, ndeg = 0;
    for (slong i = 0; i < T->ncrit; i++)
    {
        const fmpz_poly_struct *f = T->crit[i].poly;
        atlas_count_struct c, e;
        char deg[240];
        int st = atlas_edge_count(&c, deg, sizeof deg, S, f, T->crit[i].value, 128);
        char *fs = fmpz_poly_get_str_pretty(f, "a");
        TEST_CHECK(st == ATLAS_OK, "a* a root of %s: %s", fs, c.reason);
        nirr += fmpz_poly_degree(f) > 1;
        /* the same a* as an exact algebraic number */
        slong n = fmpz_poly_degree(f), hit = 0;
        qqbar_ptr r = _qqbar_vec_init(n);
        qqbar_t a;
        qqbar_init(a);
        qqbar_roots_fmpz_poly(r, f, QQBAR_ROOTS_IRREDUCIBLE);
        arb_t t;
        arb_init(t);
        for (slong j = 0; j < n; j++)
        {
            qqbar_get_arb(t, r + j, 128);
            if (qqbar_is_real(r + j) && arb_overlaps(t, T->crit[i].value))
            {
                qqbar_set(a, r + j);
                hit++;
            }
        }
        TEST_CHECK(hit == 1, "%s: %ld roots in the ball", fs, (long) hit);
        paper_count(&e, a);
        TEST_CHECK(e.n_type_undecided == 0 && same(&c, &e),
                   "a* root of %s: edge %ld+%ld (%ld s %ld M %ld m, %ld deg), paper %ld+%ld (%ld s %ld M %ld m, %ld deg)", fs,
                   (long) c.n_axis, (long) c.n_off, (long) c.n_saddle, (long) c.n_max, (long) c.n_min, (long) c.n_degenerate,
                   (long) e.n_axis, (long) e.n_off, (long) e.n_saddle, (long) e.n_max, (long) e.n_min, (long) e.n_degenerate);
        TEST_CHECK((c.n_degenerate > 0) == (deg[0] != '\0'), "%s: degenerate text '%s'", fs, deg);
        /* atlas_value_count: the same count, resting on the axes (and the enumerations when a* is rational) */
        {
            atlas_count_struct v;
            char vdeg[240];
            int methods;
            atlas_value_count(&v, vdeg, sizeof vdeg, &methods, S, p, f, T->crit[i].value, NULL, NULL);
            int want = ATLAS_BY_AXES | (fmpz_poly_degree(f) == 1 ? ATLAS_BY_ENUMERATION : 0);
            TEST_CHECK(v.status == ATLAS_OK && same(&v, &c) && methods == want && !strcmp(vdeg, deg),
                       "%s: atlas_value_count %ld+%ld methods %d (%s)", fs, (long) v.n_axis, (long) v.n_off, methods,
                       v.reason);
        }
        ndeg += c.n_degenerate;
        /* refused: the conjugate -a* (not positive), a ball with no root */
        arb_neg(t, T->crit[i].value);
        atlas_count_struct z;
        TEST_CHECK(atlas_edge_count(&z, deg, sizeof deg, S, f, t, 128) == ATLAS_ERROR, "%s: -a* refused", fs);
        arb_add_ui(t, T->crit[i].value, 10, 128);
        TEST_CHECK(atlas_edge_count(&z, deg, sizeof deg, S, f, t, 128) == ATLAS_ERROR, "%s: a* + 10 refused", fs);
        arb_clear(t);
        qqbar_clear(a);
        _qqbar_vec_clear(r, n);
        flint_free(fs);
    }
    TEST_CHECK(T->ncrit == 9 && nirr == 7 && ndeg == 3, "%ld critical values, %ld irrational, %ld degenerate equilibria",
               (long) T->ncrit, (long) nirr, (long) ndeg);
    printf("  critical values of q1 = q2: %ld (%ld irrational), all equal to the paper's closed forms; %ld degenerate\n",
           (long) T->ncrit, (long) nirr, (long) ndeg);
    bif_table_clear(T);
    bif_opts_clear(o);
    bif_system_clear(S);
    foilx_params_clear(p);
}

static void check_refused(void)
{
    bif_system_t S, S5;
    foilx_params_t p;
    foilx_params_init(p);
    fmpq_set_si(p->q1, 5, 1);
    fmpq_one(p->q2);
    bif_system_init(S5, p);
    sys_init(S, 1, 1, 1);
    fmpz_poly_t f;
    arb_t b;
    atlas_count_struct c;
    char deg[64];
    fmpz_poly_init(f);
    arb_init(b);
    /* a^2 - 2 at sqrt 2 */
    fmpz_poly_set_coeff_si(f, 2, 1);
    fmpz_poly_set_coeff_si(f, 0, -2);
    arb_set_d(b, 1.41421356);
    mag_set_d(arb_radref(b), 1e-6);
    TEST_CHECK(atlas_edge_count(&c, deg, sizeof deg, S, f, b, 128) == ATLAS_OK, "sqrt 2: %s", c.reason);
    TEST_CHECK(atlas_edge_count(&c, deg, sizeof deg, S5, f, b, 128) == ATLAS_ERROR, "q1 = 5, q2 = 1 refused");
    /* a ball holding both roots */
    arb_zero(b);
    mag_set_d(arb_radref(b), 2.0);
    TEST_CHECK(atlas_edge_count(&c, deg, sizeof deg, S, f, b, 128) == ATLAS_ERROR, "both roots in the ball refused");
    /* (a^2 - 2)(a - 1) is reducible */
    fmpz_poly_t g;
    fmpz_poly_init(g);
    fmpz_poly_set_coeff_si(g, 1, 1);
    fmpz_poly_set_coeff_si(g, 0, -1);
    fmpz_poly_mul(g, g, f);
    arb_set_d(b, 1.41421356);
    mag_set_d(arb_radref(b), 1e-6);
    TEST_CHECK(atlas_edge_count(&c, deg, sizeof deg, S, g, b, 128) == ATLAS_ERROR, "reducible refused");
    TEST_CHECK(atlas_edge_count(&c, deg, sizeof deg, S, f, b, 8) == ATLAS_ERROR, "prec 8 refused");
    fmpz_poly_clear(f);
    fmpz_poly_clear(g);
    arb_clear(b);
    bif_system_clear(S);
    bif_system_clear(S5);
    foilx_params_clear(p);
}

int main(void)
{
    flint_rand_t st;
    flint_randinit(st);
    check_refused();
    check_critical();
    check_random(st);
    flint_randclear(st);
    return foilx_test_finish("t_atlas_edge");
}
