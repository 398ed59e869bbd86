/* poly_system: the exact system derived from (1.4).
   - px/den and py/den times rho/(4 pi) equal the jets' gradient (model.h)
     at random rational points: exact rationals put into balls must overlap
     the certified gradient balls;
   - generic degrees 9, 9, 8 and the quintic; py = y g; px, g even in y;
   - den is the product of its factors, generically D1, D2, D1 - R^2,
     D2 - R^2 (each vanishing on the expected set) and one quartic;
   - the invariant line: line/line_den equals px(x,0)/den(x,0);
   - the symbolic system specialised equals the numeric one as rational
     functions (cross-multiplied);
   - the symbolic system embedded at build time (poly_system_data.h) equals
     the one derived here at run time, field by field, and is what
     poly_system_symbolic_shared serves. */
#include <math.h>
#include <flint/flint.h>
#include "harness.h"
#include "harness_params.h"
#include "model.h"
#include "poly_system.h"
#include "poly_system_data.h"

static void describe(char *buf, size_t n, const foilx_params_t p)
{
    char *a = fmpq_get_str(NULL, 10, p->a), *q1 = fmpq_get_str(NULL, 10, p->q1);
    char *q2 = fmpq_get_str(NULL, 10, p->q2), *R = fmpq_get_str(NULL, 10, p->R);
    char *rho = fmpq_get_str(NULL, 10, p->rho);
    snprintf(buf, n, "a=%s q1=%s q2=%s R=%s rho=%s", a, q1, q2, R, rho);
    flint_free(a); flint_free(q1); flint_free(q2); flint_free(R); flint_free(rho);
}

/* is f even in y (only even powers of y)? */
static int even_in_y(const fmpq_mpoly_t f, const poly_system_t S)
{
    slong exp[6];
    for (slong i = 0; i < fmpq_mpoly_length(f, S->ctx); i++)
    {
        fmpq_mpoly_get_term_exp_si(exp, f, i, S->ctx);
        if (exp[1] % 2)
            return 0;
    }
    return 1;
}

int main(void)
{
    flint_rand_t st;
    foilx_params_t p;
    poly_system_t Ssym;
    char desc[256];
    flint_randinit(st);
    foilx_params_init(p);
    poly_system_init_symbolic(Ssym);
    TEST_CHECK(poly_system_degree_xy(Ssym->px, Ssym) == 9 && poly_system_degree_xy(Ssym->g, Ssym) == 8
               && poly_system_degree_xy(Ssym->line, Ssym) == 5,
               "symbolic degrees %ld %ld %ld", poly_system_degree_xy(Ssym->px, Ssym),
               poly_system_degree_xy(Ssym->g, Ssym), poly_system_degree_xy(Ssym->line, Ssym));

    /* the embedded system is the derived one, exactly (they cannot drift) */
    {
        poly_system_t E;
        slong ex[POLY_DATA_MAX_FACTORS], ey[POLY_DATA_MAX_FACTORS], dx[POLY_DATA_MAX_FACTORS], dy[POLY_DATA_MAX_FACTORS];
        int have = poly_system_init_symbolic_embedded(E, ex, ey);
        TEST_CHECK(have, "no symbolic system embedded in the library");
        if (have)
        {
            const poly_system_struct *C = poly_system_symbolic_shared();
            TEST_CHECK(C->den_factors->num <= POLY_DATA_MAX_FACTORS, "%ld factors", C->den_factors->num);
            poly_system_den_exponents(dx, dy, Ssym);
            const fmpq_mpoly_struct *a[10] = { E->px, E->py, E->den, E->g, E->line, E->line_den,
                                               E->ux->num, E->ux->den, E->uy->num, E->uy->den };
            const fmpq_mpoly_struct *b[10] = { Ssym->px, Ssym->py, Ssym->den, Ssym->g, Ssym->line,
                                               Ssym->line_den, Ssym->ux->num, Ssym->ux->den,
                                               Ssym->uy->num, Ssym->uy->den };
            const fmpq_mpoly_struct *c[10] = { C->px, C->py, C->den, C->g, C->line, C->line_den,
                                               C->ux->num, C->ux->den, C->uy->num, C->uy->den };
            for (int i = 0; i < 10; i++)
            {
                TEST_CHECK(fmpq_mpoly_equal(a[i], b[i], Ssym->ctx) && fmpq_mpoly_length(a[i], E->ctx) > 0,
                           "embedded field %d differs from the derived one", i);
                TEST_CHECK(fmpq_mpoly_equal(c[i], b[i], Ssym->ctx), "shared field %d differs from the derived one", i);
            }
            TEST_CHECK(E->den_factors->num == Ssym->den_factors->num
                       && fmpq_equal(E->den_factors->constant, Ssym->den_factors->constant),
                       "embedded factors: %ld, derived %ld", E->den_factors->num, Ssym->den_factors->num);
            for (slong k = 0; k < E->den_factors->num && k < Ssym->den_factors->num; k++)
                TEST_CHECK(fmpq_mpoly_equal(E->den_factors->poly + k, Ssym->den_factors->poly + k, Ssym->ctx)
                           && fmpz_equal(E->den_factors->exp + k, Ssym->den_factors->exp + k)
                           && ex[k] == dx[k] && ey[k] == dy[k],
                           "embedded factor %ld differs (exponents %ld %ld, derived %ld %ld)", k, ex[k], ey[k],
                           dx[k], dy[k]);
            poly_system_clear(E);
        }
    }

    for (long iter = 0; iter < TEST_ITERS(60); iter++)
    {
        poly_system_t S;
        foilx_test_random_params(p, st);
        if (iter == 0)  /* the paper's (2.1) */
            foilx_params_init(p);
        switch (iter % 7)   /* special sets where more cancels */
        {
            case 1: fmpq_set(p->q2, p->q1); break;
            case 2: fmpq_neg(p->q2, p->q1); break;
            case 3: fmpq_zero(p->q1); if (fmpq_is_zero(p->q2)) fmpq_one(p->q2); break;
            case 4: fmpq_set(p->R, p->a); break;
            case 5: fmpq_mul_2exp(p->R, p->a, 1); break;
            default: break;
        }
        describe(desc, sizeof desc, p);
        poly_system_init_params(S, p);
        int generic = !fmpq_is_zero(p->q1) && !fmpq_is_zero(p->q2) && !fmpq_equal(p->q1, p->q2);
        {
            fmpq_t t;
            fmpq_init(t);
            fmpq_neg(t, p->q2);
            generic = generic && !fmpq_equal(p->q1, t);
            fmpq_mul_2exp(t, p->a, 1);   /* R = 2a: each circle passes through the other source */
            generic = generic && !fmpq_equal(p->R, t) && !fmpq_equal(p->R, p->a);  /* a = R: circles touch */
            fmpq_clear(t);
        }

        /* structure */
        fmpq_mpoly_t t, y;
        fmpq_mpoly_init(t, S->ctx); fmpq_mpoly_init(y, S->ctx);
        fmpq_mpoly_gen(y, POLY_VAR_Y, S->ctx);
        fmpq_mpoly_mul(t, S->g, y, S->ctx);
        TEST_CHECK(fmpq_mpoly_equal(t, S->py, S->ctx), "py != y g: %s", desc);
        TEST_CHECK(even_in_y(S->px, S) && even_in_y(S->g, S) && even_in_y(S->den, S),
                   "px, g, den not even in y: %s", desc);
        fmpq_mpoly_set_fmpq(t, S->den_factors->constant, S->ctx);
        for (slong i = 0; i < S->den_factors->num; i++)
            for (slong e = 0; e < fmpz_get_si(S->den_factors->exp + i); e++)
                fmpq_mpoly_mul(t, t, S->den_factors->poly + i, S->ctx);
        TEST_CHECK(fmpq_mpoly_equal(t, S->den, S->ctx), "den != product of its factors: %s", desc);
        if (generic)
        {
            TEST_CHECK(poly_system_degree_xy(S->px, S) == 9 && poly_system_degree_xy(S->py, S) == 9
                       && poly_system_degree_xy(S->g, S) == 8 && poly_system_degree_xy(S->line, S) == 5,
                       "generic degrees %ld %ld %ld %ld: %s", poly_system_degree_xy(S->px, S),
                       poly_system_degree_xy(S->py, S), poly_system_degree_xy(S->g, S),
                       poly_system_degree_xy(S->line, S), desc);
            TEST_CHECK(S->den_factors->num == 5 && poly_system_degree_xy(S->den, S) == 12,
                       "generic den: %ld factors, degree %ld: %s", S->den_factors->num,
                       poly_system_degree_xy(S->den, S), desc);
            /* each quadratic factor vanishes on its expected set: the circles
               (x -+ a)^2 + y^2 = R^2 at (-+a + R, 0) and the sources (-+a, 0) */
            int hits = 0;
            fmpq_t v, pts[2];
            fmpq *vals[2] = { pts[0], pts[1] };
            fmpq_init(v); fmpq_init(pts[0]); fmpq_init(pts[1]);
            for (int k = 0; k < 4; k++)
            {
                int hit = 0;
                fmpq_set(pts[0], p->a);
                if (k & 1) fmpq_neg(pts[0], pts[0]);
                if (k & 2) fmpq_add(pts[0], pts[0], p->R);
                for (slong i = 0; i < S->den_factors->num; i++)
                {
                    fmpq_mpoly_evaluate_all_fmpq(v, S->den_factors->poly + i, vals, S->ctx);
                    hit |= fmpq_is_zero(v) && poly_system_degree_xy(S->den_factors->poly + i, S) == 2;
                }
                hits += hit;
            }
            fmpq_clear(v); fmpq_clear(pts[0]); fmpq_clear(pts[1]);
            TEST_CHECK(hits == 4, "den factors: %d of the 4 points (+-a, 0), (+-a + R, 0) hit: %s", hits, desc);
        }

        /* the fast constructor gives exactly the same system */
        {
            poly_system_t F;
            poly_system_init_params_fast(F, p);
            int same = fmpq_mpoly_equal(F->px, S->px, S->ctx) && fmpq_mpoly_equal(F->py, S->py, S->ctx)
                       && fmpq_mpoly_equal(F->den, S->den, S->ctx) && fmpq_mpoly_equal(F->g, S->g, S->ctx)
                       && fmpq_mpoly_equal(F->line, S->line, S->ctx)
                       && fmpq_mpoly_equal(F->line_den, S->line_den, S->ctx)
                       && poly_ratfunc_equal(F->ux, S->ux, S->ctx) && poly_ratfunc_equal(F->uy, S->uy, S->ctx)
                       && F->den_factors->num == S->den_factors->num
                       && fmpq_equal(F->den_factors->constant, S->den_factors->constant);
            for (slong i = 0; same && i < S->den_factors->num; i++)
                same = fmpq_mpoly_equal(F->den_factors->poly + i, S->den_factors->poly + i, S->ctx)
                       && fmpz_equal(F->den_factors->exp + i, S->den_factors->exp + i);
            TEST_CHECK(same, "poly_system_init_params_fast differs from poly_system_init_params: %s", desc);
            poly_system_clear(F);
        }
        /* the enumeration's constructor: the same gradient fields */
        {
            poly_system_t F;
            poly_system_init_params_gradient(F, p);
            int same = poly_ratfunc_equal(F->ux, S->ux, S->ctx) && poly_ratfunc_equal(F->uy, S->uy, S->ctx)
                       && fmpq_mpoly_equal(F->line, S->line, S->ctx)
                       && fmpq_mpoly_equal(F->line_den, S->line_den, S->ctx);
            TEST_CHECK(same, "poly_system_init_params_gradient differs from poly_system_init_params: %s", desc);
            poly_system_clear(F);
        }

        /* line / line_den = px(x,0) / den(x,0) */
        {
            fmpq_t zero;
            fmpq_mpoly_t a0, b0, l;
            fmpq_init(zero);
            fmpq_mpoly_init(a0, S->ctx); fmpq_mpoly_init(b0, S->ctx); fmpq_mpoly_init(l, S->ctx);
            fmpq_mpoly_evaluate_one_fmpq(a0, S->px, POLY_VAR_Y, zero, S->ctx);
            fmpq_mpoly_evaluate_one_fmpq(b0, S->den, POLY_VAR_Y, zero, S->ctx);
            fmpq_mpoly_mul(a0, a0, S->line_den, S->ctx);
            fmpq_mpoly_mul(l, S->line, b0, S->ctx);
            TEST_CHECK(fmpq_mpoly_equal(a0, l, S->ctx), "line/line_den != px/den at y = 0: %s", desc);
            TEST_CHECK(fmpq_mpoly_degree_si(S->line, POLY_VAR_Y, S->ctx) <= 0, "line depends on y: %s", desc);
            fmpq_clear(zero);
            fmpq_mpoly_clear(a0, S->ctx); fmpq_mpoly_clear(b0, S->ctx); fmpq_mpoly_clear(l, S->ctx);
        }

        /* symbolic specialised == numeric, as rational functions */
        {
            fmpq_mpoly_t sp, sd, l, r;
            fmpq_mpoly_init(sp, S->ctx); fmpq_mpoly_init(sd, S->ctx);
            fmpq_mpoly_init(l, S->ctx); fmpq_mpoly_init(r, S->ctx);
            poly_system_specialise(sd, Ssym->den, Ssym, p, S);
            const fmpq_mpoly_struct *sym[2] = { Ssym->px, Ssym->py }, *num[2] = { S->px, S->py };
            for (int k = 0; k < 2; k++)
            {
                poly_system_specialise(sp, sym[k], Ssym, p, S);
                fmpq_mpoly_mul(l, sp, S->den, S->ctx);
                fmpq_mpoly_mul(r, num[k], sd, S->ctx);
                TEST_CHECK(fmpq_mpoly_equal(l, r, S->ctx) && !fmpq_mpoly_is_zero(sd, S->ctx),
                           "symbolic p%c specialised != numeric: %s", "xy"[k], desc);
            }
            poly_system_specialise(sp, Ssym->line, Ssym, p, S);
            poly_system_specialise(sd, Ssym->line_den, Ssym, p, S);
            fmpq_mpoly_mul(l, sp, S->line_den, S->ctx);
            fmpq_mpoly_mul(r, S->line, sd, S->ctx);
            TEST_CHECK(fmpq_mpoly_equal(l, r, S->ctx), "symbolic line specialised != numeric: %s", desc);
            fmpq_mpoly_clear(sp, S->ctx); fmpq_mpoly_clear(sd, S->ctx);
            fmpq_mpoly_clear(l, S->ctx); fmpq_mpoly_clear(r, S->ctx);
        }

        /* against the jets: rho/(4 pi) px/den at rational points in the domain */
        {
            model_arb_t M;
            model_d_t Md;
            arb_t bx, by, v, c;
            arb_struct grad[2];
            fmpq_t qx, qy, n, d;
            fmpq *vals[2] = { qx, qy };
            slong prec = 128;
            model_arb_init(M, p, prec);
            model_d_init(Md, p);
            arb_init(bx); arb_init(by); arb_init(v); arb_init(c);
            arb_init(grad + 0); arb_init(grad + 1);
            fmpq_init(qx); fmpq_init(qy); fmpq_init(n); fmpq_init(d);
            arb_const_pi(c, prec);
            arb_mul_2exp_si(c, c, 2);
            arb_div(c, M->rho, c, prec);
            for (int k = 0; k < 5; k++)
            {
                double span = 3 * (Md->a + Md->R) + 1;
                do {
                    fmpq_set_si(qx, (slong) n_randint(st, 2001) - 1000, 1000);
                    fmpq_set_si(qy, (slong) n_randint(st, 2001) - 1000, 1000);
                    fmpz_mul_si(fmpq_numref(qx), fmpq_numref(qx), (slong) ceil(span));
                    fmpz_mul_si(fmpq_numref(qy), fmpq_numref(qy), (slong) ceil(span));
                    fmpq_canonicalise(qx); fmpq_canonicalise(qy);
                } while (!model_d_in_domain(Md, fmpq_get_d(qx), fmpq_get_d(qy)));
                arb_set_fmpq(bx, qx, prec);
                arb_set_fmpq(by, qy, prec);
                model_arb_eval(NULL, grad, NULL, M, bx, by, prec);
                fmpq_mpoly_evaluate_all_fmpq(d, S->den, vals, S->ctx);
                const fmpq_mpoly_struct *num[2] = { S->px, S->py };
                for (int j = 0; j < 2; j++)
                {
                    fmpq_mpoly_evaluate_all_fmpq(n, num[j], vals, S->ctx);
                    fmpq_div(n, n, d);
                    arb_set_fmpq(v, n, prec);
                    arb_mul(v, v, c, prec);
                    TEST_CHECK(arb_is_finite(grad + j) && arb_overlaps(v, grad + j)
                               && (arb_rel_accuracy_bits(grad + j) > 60
                                   || mag_cmp_2exp_si(arb_radref(grad + j), -60) < 0),
                               "U_%c from px/den != jets at (%s, %s): %s", "xy"[j],
                               fmpq_get_str(NULL, 10, qx), fmpq_get_str(NULL, 10, qy), desc);
                }
            }
            model_arb_clear(M);
            arb_clear(bx); arb_clear(by); arb_clear(v); arb_clear(c);
            arb_clear(grad + 0); arb_clear(grad + 1);
            fmpq_clear(qx); fmpq_clear(qy); fmpq_clear(n); fmpq_clear(d);
        }
        fmpq_mpoly_clear(t, S->ctx); fmpq_mpoly_clear(y, S->ctx);
        poly_system_clear(S);
    }
    poly_system_clear(Ssym);
    foilx_params_clear(p);
    flint_randclear(st);
    return foilx_test_finish("t_poly_system");
}
