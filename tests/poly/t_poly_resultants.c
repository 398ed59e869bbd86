/* The resultants from the embedded ones with a/R and k = q2/q1 symbolic
   (poly_eq_resultants_embedded) against FLINT's resultants computed per set
   from the directly derived system (poly_system_init_params, the reference
   path): whenever the embedded route is taken, both resultants must be the
   same primitive polynomials and have the same squarefree factorisation (so
   the enumeration sees the same polynomials); the route must be taken for
   (2.1) and for most random sets, and refused for q1 = 0. Random sets (fixed
   seed) include q1 = q2, q1 = -q2, a = R and R = 2a. */
#include <flint/fmpz_poly_factor.h>
#include "harness.h"
#include "harness_params.h"
#include "poly_equilibria_internal.h"

static void describe(char *buf, size_t n, const foilx_params_t p)
{
    char *a = fmpq_get_str(NULL, 10, p->a), *q1 = fmpq_get_str(NULL, 10, p->q1);
    char *q2 = fmpq_get_str(NULL, 10, p->q2), *R = fmpq_get_str(NULL, 10, p->R);
    snprintf(buf, n, "a=%s q1=%s q2=%s R=%s", a, q1, q2, R);
    flint_free(a); flint_free(q1); flint_free(q2); flint_free(R);
}

static int same_sqfree(const fmpz_poly_t f, const fmpz_poly_t g)
{
    fmpz_poly_factor_t a, b;
    int same;
    fmpz_poly_factor_init(a); fmpz_poly_factor_init(b);
    fmpz_poly_factor_squarefree(a, f);
    fmpz_poly_factor_squarefree(b, g);
    same = a->num == b->num;
    for (slong i = 0; same && i < a->num; i++)
        same = fmpz_poly_equal(a->p + i, b->p + i) && a->exp[i] == b->exp[i];
    fmpz_poly_factor_clear(a); fmpz_poly_factor_clear(b);
    return same;
}

/* 1: embedded route taken (and checked), 0: refused */
static int check(const foilx_params_t p)
{
    char desc[256];
    poly_system_t S;
    poly_bivar_t P, G;
    fmpq_mpoly_t gy, y;
    fmpz_mpoly_ctx_t z;
    fmpz_mpoly_t Pz, Gz, r;
    fmpz_poly_t fx, fy, ex, ey;
    int used;
    describe(desc, sizeof desc, p);
    poly_system_init_params(S, p);
    poly_bivar_init(P); poly_bivar_init(G);
    fmpq_mpoly_init(gy, S->ctx); fmpq_mpoly_init(y, S->ctx);
    fmpq_mpoly_gen(y, POLY_VAR_Y, S->ctx);
    TEST_CHECK(fmpq_mpoly_divides(gy, S->uy->num, y, S->ctx), "dU/dy not odd: %s", desc);
    poly_bivar_set_fmpq_mpoly_even(P, S->ux->num, S->ctx);
    poly_bivar_set_fmpq_mpoly_even(G, gy, S->ctx);
    fmpz_poly_init(fx); fmpz_poly_init(fy); fmpz_poly_init(ex); fmpz_poly_init(ey);
    used = P->len > 0 && G->len > 0 && poly_eq_resultants_embedded(ex, ey, P, G, p);
    if (used)
    {
        fmpz_mpoly_ctx_init(z, 2, ORD_LEX);
        fmpz_mpoly_init(Pz, z); fmpz_mpoly_init(Gz, z); fmpz_mpoly_init(r, z);
        poly_bivar_get_fmpz_mpoly(Pz, P, z);
        poly_bivar_get_fmpz_mpoly(Gz, G, z);
        int ok = fmpz_mpoly_resultant(r, Pz, Gz, 1, z) && fmpz_mpoly_get_fmpz_poly(fx, r, 0, z)
                 && fmpz_mpoly_resultant(r, Pz, Gz, 0, z) && fmpz_mpoly_get_fmpz_poly(fy, r, 1, z);
        TEST_CHECK(ok, "FLINT's resultants failed: %s", desc);
        TEST_CHECK(same_sqfree(fx, ex) && same_sqfree(fy, ey),
                   "squarefree factorisations differ (Res_Y %d, Res_x %d): %s", same_sqfree(fx, ex),
                   same_sqfree(fy, ey), desc);
        fmpz_poly_primitive_part(fx, fx);
        fmpz_poly_primitive_part(fy, fy);
        TEST_CHECK(fmpz_poly_equal(fx, ex), "Res_Y differs (degrees %ld, %ld): %s", fmpz_poly_degree(fx),
                   fmpz_poly_degree(ex), desc);
        TEST_CHECK(fmpz_poly_equal(fy, ey), "Res_x differs (degrees %ld, %ld): %s", fmpz_poly_degree(fy),
                   fmpz_poly_degree(ey), desc);
        fmpz_mpoly_clear(Pz, z); fmpz_mpoly_clear(Gz, z); fmpz_mpoly_clear(r, z);
        fmpz_mpoly_ctx_clear(z);
    }
    fmpz_poly_clear(fx); fmpz_poly_clear(fy); fmpz_poly_clear(ex); fmpz_poly_clear(ey);
    fmpq_mpoly_clear(gy, S->ctx); fmpq_mpoly_clear(y, S->ctx);
    poly_bivar_clear(P); poly_bivar_clear(G);
    poly_system_clear(S);
    return used;
}

int main(void)
{
    flint_rand_t st;
    foilx_params_t p;
    long n = TEST_ITERS(150), used = 0, generic = 0, generic_used = 0;
    flint_randinit(st);
    foilx_params_init(p);
    TEST_CHECK(check(p), "the embedded route is not taken for (2.1)");
    fmpq_zero(p->q1);
    TEST_CHECK(!check(p), "the embedded route is taken for q1 = 0");
    for (long it = 0; it < n; it++)
    {
        foilx_test_random_params(p, st);
        int special = 1;
        switch (it % 6)
        {
            case 0: fmpq_set(p->q2, p->q1); break;
            case 1: fmpq_neg(p->q2, p->q1); break;
            case 2: fmpq_set(p->R, p->a); break;
            case 3: fmpq_mul_2exp(p->R, p->a, 1); break;
            default: special = 0;
        }
        if (fmpq_is_zero(p->q1) && fmpq_is_zero(p->q2))
            fmpq_one(p->q1);
        int u = check(p);
        used += u;
        if (!special && !fmpq_is_zero(p->q1) && !fmpq_is_zero(p->q2) && !fmpq_equal(p->q1, p->q2))
        {
            fmpq_t t;
            fmpq_init(t);
            fmpq_neg(t, p->q2);
            if (!fmpq_equal(t, p->q1))
            {
                generic++;
                generic_used += u;
            }
            fmpq_clear(t);
        }
    }
    printf("embedded route: %ld of %ld sets, %ld of %ld generic ones\n", used, n, generic_used, generic);
    TEST_CHECK(generic_used == generic, "the embedded route refused %ld generic sets", generic - generic_used);
    foilx_params_clear(p);
    flint_randclear(st);
    return foilx_test_finish("t_poly_resultants");
}
