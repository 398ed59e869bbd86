/* The elimination with a and k symbolic and its closed forms:
   - the elimination is proven (every factor of L, Res_Y(P, G), Res_x(P, G)
     explained by an identity, the closed form y^2 = (U0 + V0 x)/W on Q = 0
     proven by exact division), and checked here again in ball arithmetic at
     random rational (a, k): P and G vanish (tight balls containing 0) at
     (x, (U0 + V0 x)/W) for both real roots x of Q, and not at a shifted y^2;
   - the paper's closed forms on k = 1 (Sec. 2.1): L5(x, a, 1) is proportional
     to x (x^4 - 2x^2 + 1 - 2a^2 - a^4), x = 0 is invariant (P(0, Y) = 0) and
     Y^2 - 2Y + 1 + 2a^2 - a^4 divides G(0, Y) (the paper's y-equation);
   - the certified count from the closed forms equals the core's certified
     enumeration (count and types) at 1000 random rational (a, k) (fixed seed),
     among them points near k = 0, +-1 and near the fold curve disc Q = 0,
     and at points exactly on the special lines the closed count refuses. */
#include "harness.h"
#include "cont_atlas.h"
#include "poly_equilibria.h"
#include <math.h>
#include <flint/fmpq_poly.h>

static void evalb(arb_t v, const fmpz_mpoly_t A, const arb_t x, const arb_t Y, const fmpq_t a, const fmpq_t k,
                  const fmpz_mpoly_ctx_t ctx, slong prec)
{
    ulong e[4];
    fmpz_t c;
    arb_t t, u;
    fmpz_init(c);
    arb_init(t); arb_init(u);
    arb_zero(v);
    for (slong i = 0; i < fmpz_mpoly_length(A, ctx); i++)
    {
        fmpz_mpoly_get_term_coeff_fmpz(c, A, i, ctx);
        fmpz_mpoly_get_term_exp_ui(e, A, i, ctx);
        arb_set_fmpz(t, c);
        arb_pow_ui(u, x, e[0], prec); arb_mul(t, t, u, prec);
        arb_pow_ui(u, Y, e[1], prec); arb_mul(t, t, u, prec);
        arb_set_fmpq(u, a, prec); arb_pow_ui(u, u, e[2], prec); arb_mul(t, t, u, prec);
        arb_set_fmpq(u, k, prec); arb_pow_ui(u, u, e[3], prec); arb_mul(t, t, u, prec);
        arb_add(v, v, t, prec);
    }
    fmpz_clear(c);
    arb_clear(t); arb_clear(u);
}

static void check_closed_form_balls(const poly_atlas_system_t S, const poly_atlas_elim_t E, flint_rand_t st)
{
    const fmpz_mpoly_ctx_struct *ctx = S->ctx;
    arb_t x, Y, v, zero, b[3];
    fmpq_t a, k;
    arb_init(x); arb_init(Y); arb_init(v); arb_init(zero);
    for (int i = 0; i < 3; i++)
        arb_init(b[i]);
    fmpq_init(a); fmpq_init(k);
    int checked = 0;
    for (int it = 0; it < TEST_ITERS(50); it++)
    {
        fmpq_set_si(a, 1 + (slong) n_randint(st, 40), 1 + (slong) n_randint(st, 10));
        fmpq_set_si(k, (slong) n_randint(st, 199) - 99, 100);
        if (fmpq_is_zero(k))
            continue;
        /* the roots of Q at (a, k): x = (-b +- sqrt(b^2 - 4 c2 c0)) / (2 c2), as complex balls */
        acb_t r, s, d, w;
        acb_init(r); acb_init(s); acb_init(d); acb_init(w);
        for (int j = 0; j <= 2; j++)
        {
            fmpz_mpoly_t C;
            fmpz_mpoly_init(C, ctx);
            slong vx = ATLAS_VAR_X;
            ulong ej = (ulong) j;
            fmpz_mpoly_get_coeff_vars_ui(C, E->Q, &vx, &ej, 1, ctx);
            evalb(b[j], C, zero, zero, a, k, ctx, 256);
            fmpz_mpoly_clear(C, ctx);
        }
        arb_sqr(v, b[1], 256);
        arb_mul(x, b[0], b[2], 256);
        arb_mul_2exp_si(x, x, 2);
        arb_sub(v, v, x, 256);
        if (!arb_is_positive(v))
        {
            acb_clear(r); acb_clear(s); acb_clear(d); acb_clear(w);
            continue;   /* complex roots: checked on real ones only */
        }
        arb_sqrt(v, v, 256);
        for (int sg = -1; sg <= 1; sg += 2)
        {
            arb_neg(x, b[1]);
            if (sg < 0)
                arb_sub(x, x, v, 256);
            else
                arb_add(x, x, v, 256);
            arb_div(x, x, b[2], 256);
            arb_mul_2exp_si(x, x, -1);
            arb_t U0, V0, W;
            arb_init(U0); arb_init(V0); arb_init(W);
            evalb(U0, E->U0, zero, zero, a, k, ctx, 256);
            evalb(V0, E->V0, zero, zero, a, k, ctx, 256);
            evalb(W, E->W, zero, zero, a, k, ctx, 256);
            arb_mul(Y, V0, x, 256);
            arb_add(Y, Y, U0, 256);
            arb_div(Y, Y, W, 256);
            arb_t p, g;
            arb_init(p); arb_init(g);
            evalb(p, S->P, x, Y, a, k, ctx, 256);
            evalb(g, S->G, x, Y, a, k, ctx, 256);
            TEST_CHECK(arb_contains_zero(p) && arb_contains_zero(g) && mag_cmp_2exp_si(arb_radref(p), -100) < 0,
                       "closed form: P or G nonzero at a root of Q, a = %s, k = %s", fmpq_get_str(NULL, 10, a),
                       fmpq_get_str(NULL, 10, k));
            /* a shifted y^2 is not a solution */
            arb_add_si(Y, Y, 1, 256);
            evalb(p, S->P, x, Y, a, k, ctx, 256);
            evalb(g, S->G, x, Y, a, k, ctx, 256);
            TEST_CHECK(!arb_contains_zero(p) || !arb_contains_zero(g), "closed form: a shifted y^2 also solves");
            arb_clear(p); arb_clear(g);
            arb_clear(U0); arb_clear(V0); arb_clear(W);
            checked++;
        }
        acb_clear(r); acb_clear(s); acb_clear(d); acb_clear(w);
    }
    TEST_CHECK(checked >= 20, "only %d closed-form checks", checked);
    arb_clear(x); arb_clear(Y); arb_clear(v); arb_clear(zero);
    for (int i = 0; i < 3; i++)
        arb_clear(b[i]);
    fmpq_clear(a); fmpq_clear(k);
}

/* the paper's forms on k = 1 */
static void check_paper_k1(const poly_atlas_system_t S, const poly_atlas_elim_t E)
{
    fmpq_t k, a, c0, c1, x0;
    fmpq_poly_t l, ref, p, g, h;
    fmpq_init(k); fmpq_init(a); fmpq_init(c0); fmpq_init(c1); fmpq_init(x0);
    fmpq_poly_init(l); fmpq_poly_init(ref); fmpq_poly_init(p); fmpq_poly_init(g); fmpq_poly_init(h);
    fmpq_one(k);
    for (int it = 0; it < 10; it++)
    {
        fmpq_set_si(a, 3 + 7 * it, 4 + it);
        /* L5(x, a, 1) at this a as a polynomial in x */
        fmpz_mpoly_t L;
        fmpz_mpoly_init(L, S->ctx);
        fmpz_mpoly_set(L, E->L5, S->ctx);
        fmpz_mpoly_evaluate_one_fmpz(L, L, ATLAS_VAR_K, (fmpz[]) { 1 }, S->ctx);
        fmpq_poly_zero(l);
        for (slong i = 0; i < fmpz_mpoly_length(L, S->ctx); i++)
        {
            ulong e[4];
            fmpz_t c;
            fmpq_t t, u;
            fmpz_init(c); fmpq_init(t); fmpq_init(u);
            fmpz_mpoly_get_term_coeff_fmpz(c, L, i, S->ctx);
            fmpz_mpoly_get_term_exp_ui(e, L, i, S->ctx);
            fmpq_pow_si(t, a, (slong) e[ATLAS_VAR_A]);
            fmpq_mul_fmpz(t, t, c);
            fmpq_poly_get_coeff_fmpq(u, l, (slong) e[ATLAS_VAR_X]);
            fmpq_add(u, u, t);
            fmpq_poly_set_coeff_fmpq(l, (slong) e[ATLAS_VAR_X], u);
            fmpz_clear(c); fmpq_clear(t); fmpq_clear(u);
        }
        fmpz_mpoly_clear(L, S->ctx);
        /* x (x^4 - 2 x^2 + 1 - 2a^2 - a^4) */
        fmpq_poly_zero(ref);
        fmpq_poly_set_coeff_si(ref, 5, 1);
        fmpq_poly_set_coeff_si(ref, 3, -2);
        fmpq_mul(c0, a, a);
        fmpq_mul(c1, c0, c0);
        fmpq_mul_si(c0, c0, -2);
        fmpq_sub(c0, c0, c1);
        fmpq_add_si(c0, c0, 1);
        fmpq_poly_set_coeff_fmpq(ref, 1, c0);
        fmpq_poly_make_monic(l, l);
        TEST_CHECK(fmpq_poly_equal(l, ref), "k = 1: the on-axis carrier is not the paper's quintic at a = %s",
                   fmpq_get_str(NULL, 10, a));
        /* over x = 0: gcd(P(0, Y), G(0, Y)) contains Y^2 - 2Y + 1 + 2a^2 - a^4 */
        fmpq_zero(x0);
        fmpq_poly_zero(ref);
        fmpq_poly_set_coeff_si(ref, 2, 1);
        fmpq_poly_set_coeff_si(ref, 1, -2);
        fmpq_mul(c0, a, a);
        fmpq_mul(c1, c0, c0);
        fmpq_mul_si(c0, c0, 2);
        fmpq_sub(c0, c0, c1);
        fmpq_add_si(c0, c0, 1);
        fmpq_poly_set_coeff_fmpq(ref, 0, c0);
        /* P(0, Y, a, 1), G(0, Y, a, 1) */
        const fmpz_mpoly_struct *src[2] = { S->P, S->G };
        fmpq_poly_struct *dst[2] = { p, g };
        for (int w = 0; w < 2; w++)
        {
            fmpq_poly_zero(dst[w]);
            for (slong i = 0; i < fmpz_mpoly_length(src[w], S->ctx); i++)
            {
                ulong e[4];
                fmpz_t c;
                fmpq_t t, u;
                fmpz_mpoly_get_term_exp_ui(e, src[w], i, S->ctx);
                if (e[ATLAS_VAR_X] > 0)
                    continue;
                fmpz_init(c); fmpq_init(t); fmpq_init(u);
                fmpz_mpoly_get_term_coeff_fmpz(c, src[w], i, S->ctx);
                fmpq_pow_si(t, a, (slong) e[ATLAS_VAR_A]);
                fmpq_mul_fmpz(t, t, c);
                fmpq_poly_get_coeff_fmpq(u, dst[w], (slong) e[ATLAS_VAR_Y]);
                fmpq_add(u, u, t);
                fmpq_poly_set_coeff_fmpq(dst[w], (slong) e[ATLAS_VAR_Y], u);
                fmpz_clear(c); fmpq_clear(t); fmpq_clear(u);
            }
        }
        /* x = 0 is invariant for k = 1 (P(0, Y) = 0), and G(0, Y) holds the paper's factor */
        fmpq_poly_rem(h, g, ref);
        TEST_CHECK(fmpq_poly_is_zero(p) && fmpq_poly_is_zero(h) && !fmpq_poly_is_zero(g),
                   "k = 1: P(0, Y) != 0 or the paper's y-equation does not divide G(0, Y) at a = %s",
                   fmpq_get_str(NULL, 10, a));
    }
    fmpq_clear(k); fmpq_clear(a); fmpq_clear(c0); fmpq_clear(c1); fmpq_clear(x0);
    fmpq_poly_clear(l); fmpq_poly_clear(ref); fmpq_poly_clear(p); fmpq_poly_clear(g); fmpq_poly_clear(h);
}

static void random_point(fmpq_t a, fmpq_t k, flint_rand_t st, int it)
{
    int kind = it % 5;
    fmpq_set_si(a, 1 + (slong) n_randint(st, 600), 1 + (slong) n_randint(st, 100));
    if (kind == 0)
        fmpq_set_si(k, (slong) n_randint(st, 1999) - 999, 1000);
    else if (kind == 1)   /* near k = 0 */
        fmpq_set_si(k, n_randint(st, 2) ? 1 : -1, 100 + (slong) n_randint(st, 100000));
    else if (kind == 2)   /* near k = +-1 */
    {
        slong n = 50 + (slong) n_randint(st, 100000);
        fmpq_set_si(k, n_randint(st, 2) ? n - 1 : -(n - 1), n);
    }
    else if (kind == 3)   /* near the fold: k = 1/m^2, a^2 = (k+1)(1 + 1/m)^2/(4k) (+- tiny) */
    {
        slong m = 2 + (slong) n_randint(st, 9);
        fmpq_set_si(k, 1, m * m);
        double af = sqrt((1.0 + 1.0 / (m * m)) * (1 + 1.0 / m) * (1 + 1.0 / m) * m * m / 4);
        double eps = (n_randint(st, 2) ? 1 : -1) * pow(10, -(double) (2 + n_randint(st, 8)));
        fmpq_set_si(a, (slong) floor((af + eps) * 1e10), 10000000000L);
        fmpq_canonicalise(a);
    }
    else   /* small a */
        fmpq_set_si(a, 1 + (slong) n_randint(st, 300), 100);
}

int main(void)
{
    flint_rand_t st;
    flint_randinit(st);
    poly_atlas_system_t S;
    poly_atlas_elim_t E;
    poly_atlas_system_init(S);
    poly_atlas_elim_init(E, S);
    TEST_CHECK(S->ok && E->ok, "elimination not proven: %s", E->reason);
    if (!E->ok)
        return foilx_test_finish("t_atlas_closed");
    TEST_CHECK(fmpz_mpoly_degree_si(E->Q, ATLAS_VAR_X, S->ctx) == 2 && fmpz_mpoly_degree_si(E->L5, ATLAS_VAR_X, S->ctx) == 5
                   && fmpz_mpoly_degree_si(E->L5, ATLAS_VAR_K, S->ctx) == 2,
               "carriers: deg_x Q %ld, deg_x L5 %ld", (long) fmpz_mpoly_degree_si(E->Q, ATLAS_VAR_X, S->ctx),
               (long) fmpz_mpoly_degree_si(E->L5, ATLAS_VAR_X, S->ctx));
    check_closed_form_balls(S, E, st);
    check_paper_k1(S, E);
    fmpq_t a, k;
    fmpq_init(a); fmpq_init(k);
    int n = TEST_ITERS(1000), undecided = 0;
    slong maxn = 0;
    for (int it = 0; it < n; it++)
    {
        random_point(a, k, st, it);
        atlas_count_struct c;
        atlas_count_closed(&c, S, E, a, k);
        foilx_params_t p;
        foilx_params_init(p);
        fmpq_set(p->a, a);
        fmpq_one(p->q1);
        fmpq_set(p->q2, k);
        poly_equilibria_t R;
        poly_equilibria_opts_t o;
        poly_equilibria_opts_init(o);
        o->digits = 8;
        poly_equilibria_init(R);
        poly_equilibria_solve(R, p, o);
        if (c.status != ATLAS_OK)
        {
            undecided++;
            poly_equilibria_clear(R);
            foilx_params_clear(p);
            continue;
        }
        slong nmax = 0, nsad = 0, nmin = 0;
        for (slong i = 0; i < R->n; i++)
        {
            nmax += R->eq[i].potential_type == POTENTIAL_MAXIMUM;
            nsad += R->eq[i].potential_type == POTENTIAL_SADDLE;
            nmin += R->eq[i].potential_type == POTENTIAL_MINIMUM;
        }
        if (R->status == POLY_CERTIFIED)
            TEST_CHECK(R->n == c.n_axis + c.n_off && nmax == c.n_max && nsad == c.n_saddle && nmin == c.n_min,
                       "a = %s, k = %s: closed forms %ld (%ld on the axis; %ld max, %ld saddle), core %ld (%ld max, %ld saddle)",
                       fmpq_get_str(NULL, 10, a), fmpq_get_str(NULL, 10, k), (long) (c.n_axis + c.n_off), (long) c.n_axis,
                       (long) c.n_max, (long) c.n_saddle, (long) R->n, (long) nmax, (long) nsad);
        maxn = FLINT_MAX(maxn, c.n_axis + c.n_off);
        poly_equilibria_clear(R);
        foilx_params_clear(p);
    }
    TEST_CHECK(undecided * 50 < n, "%d of %d closed counts undecided", undecided, n);
    TEST_CHECK(maxn == 5, "largest count met %ld", (long) maxn);
    /* the special lines: refused (undecided), not guessed */
    const char *ks[3] = { "0", "1", "-1" };
    for (int i = 0; i < 3; i++)
    {
        atlas_count_struct c;
        fmpq_set_si(a, 2, 1);
        foilx_rational_parse(k, ks[i]);
        TEST_CHECK(atlas_count_closed(&c, S, E, a, k) == ATLAS_UNDECIDED, "k = %s not refused", ks[i]);
    }
    fmpq_clear(a); fmpq_clear(k);
    poly_atlas_elim_clear(E, S);
    poly_atlas_system_clear(S);
    flint_randclear(st);
    return foilx_test_finish("t_atlas_closed");
}
