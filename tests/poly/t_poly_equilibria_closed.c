/* The closed-form path of the enumeration (poly_equilibria_closed.c, method
   CLOSED) against the resultant core (method RESULTANT), an independent
   route (resultants, grid, Krawczyk): at random rational sets (fixed seed;
   generic, near k = 0, near k = +-1, near the fold F = 0, small a, near
   contact a = R and R = 2a, with R, rho, m random, signs and the mirror
   q1 <-> q2 exercised) whenever the closed path certifies, the core must
   give the same count, types, on-axis flags, overlapping boxes, U, Hessian,
   eigenvalues and flow eigenvalues, and the same excluded list (reasons
   equal, balls overlapping); when it does not, AUTO must equal the core.
   Exact fold points (F = 0 at rational (a, k), from Pythagorean triples)
   and the special configurations a = R, R = 2a, q1 q2 = 0, |q1| = |q2|
   must make the closed path refuse with its reason, AUTO then equal to the
   core. Mutations (a condition of the proof dropped through the test hook)
   must be caught by the same comparison on some set. Failing inputs are
   printed. */
#include <math.h>
#include <string.h>
#include "harness.h"
#include "poly_equilibria_internal.h"

static void describe(char *buf, size_t n, const foilx_params_t p)
{
    char *s[6];
    const fmpq *v[6] = { p->a, p->q1, p->q2, p->R, p->rho, p->m };
    for (int i = 0; i < 6; i++)
        s[i] = fmpq_get_str(NULL, 10, v[i]);
    snprintf(buf, n, "a=%s q1=%s q2=%s R=%s rho=%s m=%s", s[0], s[1], s[2], s[3], s[4], s[5]);
    for (int i = 0; i < 6; i++)
        flint_free(s[i]);
}

/* number of differences between a certified closed result C and the core's K
   (printed when verbose) */
static int compare(const poly_equilibria_t C, const poly_equilibria_t K, const char *desc, int verbose)
{
    int bad = 0;
#define DIFF(cond, ...) do { if (!(cond)) { bad++; if (verbose) { fprintf(stderr, "  %s: ", desc); \
    fprintf(stderr, __VA_ARGS__); fputc('\n', stderr); } } } while (0)
    DIFF(K->status == POLY_CERTIFIED, "core status %d (%s)", K->status, K->reason);
    if (K->status != POLY_CERTIFIED)
        return bad;
    DIFF(C->n == K->n, "count closed %ld, core %ld", C->n, K->n);
    for (slong i = 0; i < C->n && i < K->n; i++)
    {
        const poly_equilibrium_struct *c = C->eq + i, *k = K->eq + i;
        DIFF(c->potential_type == k->potential_type && c->phase_type == k->phase_type, "types of %ld", i);
        DIFF(c->on_axis == k->on_axis, "on_axis of %ld", i);
        DIFF(arb_overlaps(c->x, k->x) && arb_overlaps(c->y, k->y), "box %ld", i);
        DIFF(arb_overlaps(c->U, k->U), "U of %ld", i);
        for (int j = 0; j < 3; j++)
            DIFF(arb_overlaps(c->hess[j], k->hess[j]), "hess[%d] of %ld", j, i);
        for (int j = 0; j < 2; j++)
        {
            DIFF(arb_overlaps(c->h[j], k->h[j]), "h[%d] of %ld", j, i);
            DIFF(acb_overlaps(c->lambda[j], k->lambda[j]), "lambda[%d] of %ld", j, i);
        }
    }
    DIFF(C->nexcluded == K->nexcluded, "excluded closed %ld, core %ld", C->nexcluded, K->nexcluded);
    for (slong i = 0; i < C->nexcluded && i < K->nexcluded; i++)
    {
        const poly_excluded_struct *c = C->excluded + i, *k = K->excluded + i;
        DIFF(strcmp(c->reason, k->reason) == 0, "excluded %ld: '%s' / '%s'", i, c->reason, k->reason);
        DIFF(arb_overlaps(c->x, k->x) && arb_overlaps(c->y, k->y), "excluded %ld ball", i);
    }
#undef DIFF
    return bad;
}

/* k0 (0 < |k0| < 1) and a0 by category */
static void draw_strip(fmpq_t A, fmpq_t k, int cat, flint_rand_t st)
{
    slong den = 1 + n_randint(st, 40);
    switch (cat)
    {
        case 1:   /* near k = 0 */
            fmpq_set_si(k, n_randint(st, 2) ? 1 : -1, 50 + n_randint(st, 5000));
            fmpq_set_si(A, 1 + n_randint(st, 200), 1 + n_randint(st, 50));
            break;
        case 2:   /* near k = +-1 */
        {
            slong d = 20 + n_randint(st, 2000);
            fmpq_set_si(k, n_randint(st, 2) ? d - 1 : 1 - d, d);
            fmpq_set_si(A, 1 + n_randint(st, 200), 1 + n_randint(st, 50));
            break;
        }
        case 3:   /* near the fold F = 0 (k > 0): a^2 = (k+1)(1 +- sqrt k)^2/(4k), a perturbed rational near it */
        {
            slong d = 2 + n_randint(st, 30);
            fmpq_set_si(k, 1 + n_randint(st, d - 1), d);
            double kd = fmpq_get_d(k), s = n_randint(st, 2) ? 1 : -1;
            double af = sqrt((kd + 1) * (1 + s * sqrt(kd)) * (1 + s * sqrt(kd)) / (4 * kd));
            slong q = 10000 + n_randint(st, 100000);
            slong num = (slong) floor(af * q) + (slong) n_randint(st, 5) - 2;
            fmpq_set_si(A, num > 0 ? num : 1, q);
            break;
        }
        case 4:   /* small a */
            fmpq_set_si(k, (slong) n_randint(st, 2 * den - 1) - den + 1, den);
            if (fmpq_is_zero(k))
                fmpq_set_si(k, 1, 3);
            fmpq_set_si(A, 1, 2 + n_randint(st, 300));
            break;
        case 5:   /* near contact: a near R or near R/2 */
        {
            slong d = 50 + n_randint(st, 2000);
            fmpq_set_si(k, (slong) n_randint(st, 2 * den - 1) - den + 1, den);
            if (fmpq_is_zero(k))
                fmpq_set_si(k, -1, 7);
            fmpq_set_si(A, d + (n_randint(st, 2) ? 1 : -1), d);
            if (n_randint(st, 2))
                fmpq_div_2exp(A, A, 1);
            break;
        }
        default:  /* generic */
            fmpq_set_si(k, (slong) n_randint(st, 2 * den - 1) - den + 1, den);
            if (fmpq_is_zero(k))
                fmpq_set_si(k, 2, 5);
            fmpq_set_si(A, 1 + n_randint(st, 120), 1 + n_randint(st, 24));
    }
}

/* the set (a, q1, q2, R, rho, m) of the strip point (A, k): R, rho, m and
   the scale of q random, the mirror and the sign at random */
static void strip_to_set(foilx_params_t p, const fmpq_t A, const fmpq_t k, flint_rand_t st)
{
    fmpq_t s;
    fmpq_init(s);
    fmpq_set_si(p->R, 1 + n_randint(st, 9), 1 + n_randint(st, 9));
    fmpq_mul(p->a, A, p->R);
    fmpq_set_si(s, 1 + n_randint(st, 9), 1 + n_randint(st, 5));
    if (n_randint(st, 2))
        fmpq_neg(s, s);
    fmpq_set(p->q1, s);
    fmpq_mul(p->q2, s, k);
    if (n_randint(st, 2))
        fmpq_swap(p->q1, p->q2);   /* |q2| > |q1|: the mirror */
    fmpq_set_si(p->rho, 1 + n_randint(st, 5), 1 + n_randint(st, 3));
    fmpq_set_si(p->m, n_randint(st, 5), 1 + n_randint(st, 2));
    fmpq_clear(s);
}

static int solve(poly_equilibria_t r, const foilx_params_t p, int method)
{
    poly_equilibria_opts_t o;
    poly_equilibria_opts_init(o);
    o->method = method;
    return poly_equilibria_solve(r, p, o);
}

/* A set the closed path must refuse (reason containing what): CLOSED
   undecided with that reason, AUTO equal to the core. */
static void check_refused(const foilx_params_t p, const char *what)
{
    char desc[400];
    poly_equilibria_t C, K, U;
    poly_equilibria_init(C); poly_equilibria_init(K); poly_equilibria_init(U);
    describe(desc, sizeof desc, p);
    solve(C, p, POLY_EQUILIBRIA_METHOD_CLOSED);
    solve(K, p, POLY_EQUILIBRIA_METHOD_RESULTANT);
    solve(U, p, POLY_EQUILIBRIA_METHOD_AUTO);
    TEST_CHECK(C->status == POLY_UNDECIDED && C->count_certified == 0 && strstr(C->reason, what) != NULL,
               "%s: the closed path must refuse (%s); status %d, reason '%s'", desc, what, C->status, C->reason);
    TEST_CHECK(U->status == K->status && U->n == K->n && U->nexcluded == K->nexcluded
               && strcmp(U->reason, K->reason) == 0,
               "%s: AUTO (status %d, n %ld) differs from the core (status %d, n %ld, '%s')", desc, U->status, U->n,
               K->status, K->n, K->reason);
    for (slong i = 0; i < U->n && i < K->n; i++)
        TEST_CHECK(arb_equal(U->eq[i].x, K->eq[i].x) && arb_equal(U->eq[i].y, K->eq[i].y)
                   && U->eq[i].potential_type == K->eq[i].potential_type,
                   "%s: AUTO's equilibrium %ld is not the core's", desc, i);
    poly_equilibria_clear(C); poly_equilibria_clear(K); poly_equilibria_clear(U);
}

int main(void)
{
    flint_rand_t st;
    foilx_params_t p;
    fmpq_t A, k;
    poly_equilibria_t C, K, U;
    char desc[400];
    flint_randinit(st);
    foilx_params_init(p);
    fmpq_init(A); fmpq_init(k);
    poly_equilibria_init(C); poly_equilibria_init(K); poly_equilibria_init(U);

    /* 1. random sets: closed vs core */
    long nsets = TEST_ITERS(1200), taken[6] = { 0 }, drawn[6] = { 0 }, core_only = 0, neq = 0, nex = 0;
    long nmirror = 0, nneg = 0, noff = 0, ninside = 0;
    fmpq *keepA = _fmpq_vec_init(nsets), *keepk = _fmpq_vec_init(nsets);
    foilx_params_struct *keep = flint_malloc(nsets * sizeof(foilx_params_struct));
    for (long i = 0; i < nsets; i++)
    {
        int cat = (int) (i % 6);
        draw_strip(A, k, cat, st);
        strip_to_set(p, A, k, st);
        foilx_params_init(keep + i);
        foilx_params_set(keep + i, p);
        fmpq_set(keepA + i, A);
        fmpq_set(keepk + i, k);
        describe(desc, sizeof desc, p);
        drawn[cat]++;
        solve(C, p, POLY_EQUILIBRIA_METHOD_CLOSED);
        solve(K, p, POLY_EQUILIBRIA_METHOD_RESULTANT);
        if (C->status == POLY_CERTIFIED)
        {
            taken[cat]++;
            int bad = compare(C, K, desc, 1);
            TEST_CHECK(bad == 0, "%s: %d differences between the closed path and the core", desc, bad);
            neq += C->n;
            nex += C->nexcluded;
            {
                fmpq_t u, v;
                fmpq_init(u); fmpq_init(v);
                fmpq_abs(u, p->q1);
                fmpq_abs(v, p->q2);
                nmirror += fmpq_cmp(v, u) > 0;
                fmpq_clear(u); fmpq_clear(v);
            }
            nneg += fmpq_sgn(p->q1) < 0 || fmpq_sgn(p->q2) < 0;
            for (slong j = 0; j < C->n; j++)
                noff += !C->eq[j].on_axis;
            for (slong j = 0; j < C->nexcluded; j++)
                ninside += !arb_is_zero(C->excluded[j].y) && strstr(C->excluded[j].reason, "inside") != NULL;
        }
        else
        {
            TEST_CHECK(C->status == POLY_UNDECIDED && C->reason[0] != '\0', "%s: closed status %d without a reason",
                       desc, C->status);
            solve(U, p, POLY_EQUILIBRIA_METHOD_AUTO);
            TEST_CHECK(U->status == K->status && U->n == K->n && strcmp(U->reason, K->reason) == 0,
                       "%s: AUTO differs from the core after the closed path refused", desc);
            if (K->status == POLY_CERTIFIED)
                core_only++;
            if (getenv("FOILX_TEST_VERBOSE") != NULL)
                printf("refused (category %d): %s: %s\n", cat, desc, C->reason);
        }
        /* AUTO takes the closed path when it applies: the same result */
        if (C->status == POLY_CERTIFIED && i % 10 == 0)
        {
            solve(U, p, POLY_EQUILIBRIA_METHOD_AUTO);
            TEST_CHECK(U->status == POLY_CERTIFIED && U->n == C->n && U->prec == C->prec,
                       "%s: AUTO did not take the closed path", desc);
        }
    }
    printf("closed path certified, by category (generic, k~0, k~+-1, fold, small a, contact): "
           "%ld/%ld %ld/%ld %ld/%ld %ld/%ld %ld/%ld %ld/%ld; refused and the core certified: %ld\n",
           taken[0], drawn[0], taken[1], drawn[1], taken[2], drawn[2], taken[3], drawn[3], taken[4], drawn[4],
           taken[5], drawn[5], core_only);
    printf("compared: %ld equilibria (%ld off the axis), %ld excluded roots (%ld off-axis inside a disc); "
           "%ld sets mirrored, %ld with a negative q\n", neq, noff, nex, ninside, nmirror, nneg);
    /* the fast path must be the common case, and every map exercised */
    for (int c = 0; c < 6; c++)
        TEST_CHECK(taken[c] >= drawn[c] * 8 / 10, "category %d: the closed path certified only %ld of %ld", c,
                   taken[c], drawn[c]);
    TEST_CHECK(nmirror > 0 && nneg > 0 && noff > 0 && ninside > 0, "a map or a kind of root was not exercised");

    /* 2. exact fold points F = 0: k = j^2/m^2 with j^2 + m^2 = n^2,
       a = (1 +- sqrt k) sqrt(k + 1) / (2 sqrt k) = (m +- j) n / (2 j m) */
    {
        const int trip[4][3] = { { 3, 4, 5 }, { 5, 12, 13 }, { 8, 15, 17 }, { 7, 24, 25 } };
        for (int t = 0; t < 4; t++)
            for (int s = -1; s <= 1; s += 2)
            {
                int j = trip[t][0], m = trip[t][1], n = trip[t][2];
                foilx_params_clear(p);
                foilx_params_init(p);
                fmpq_set_si(p->a, (slong) (m + s * j) * n, 2 * j * m);
                fmpq_set_si(p->q1, (slong) m * m, 1);
                fmpq_set_si(p->q2, (slong) j * j, 1);
                check_refused(p, "fold");
                fmpq_swap(p->q1, p->q2);   /* the mirror */
                check_refused(p, "fold");
            }
    }
    /* special configurations */
    {
        const char *cases[][4] = { { "1", "5", "1", "a = R" }, { "1/2", "5", "1", "R = 2a" },
                                   { "3", "2", "2", "|q1| = |q2|" }, { "3", "2", "-2", "|q1| = |q2|" },
                                   { "3", "0", "2", "q1 q2 = 0" }, { "3", "2", "0", "q1 q2 = 0" } };
        for (int c = 0; c < 6; c++)
        {
            foilx_params_clear(p);
            foilx_params_init(p);
            fmpq_set_str(p->a, cases[c][0], 10);
            fmpq_set_str(p->q1, cases[c][1], 10);
            fmpq_set_str(p->q2, cases[c][2], 10);
            check_refused(p, c < 2 ? "special configuration" : c < 4 ? "k = +-1" : "one source");
        }
    }

    /* huge parameters (U tiny against the terms of (1.4)): the closed path
       raises its precision until U is not lost to cancellation */
    {
        const char *big[3][3] = { { "123456789012345678901234567890/7", "3", "-2" },
                                  { "1/1000000", "3", "-2" }, { "10000000000000000000001/3", "-7", "5" } };
        for (int c = 0; c < 3; c++)
        {
            foilx_params_clear(p);
            foilx_params_init(p);
            fmpq_set_str(p->a, big[c][0], 10);
            fmpq_set_str(p->q1, big[c][1], 10);
            fmpq_set_str(p->q2, big[c][2], 10);
            describe(desc, sizeof desc, p);
            solve(C, p, POLY_EQUILIBRIA_METHOD_CLOSED);
            solve(K, p, POLY_EQUILIBRIA_METHOD_RESULTANT);
            TEST_CHECK(C->status == POLY_CERTIFIED, "%s: closed status %d (%s)", desc, C->status, C->reason);
            if (C->status == POLY_CERTIFIED)
                TEST_CHECK(compare(C, K, desc, 1) == 0, "%s: the closed path differs from the core", desc);
            for (slong i = 0; i < C->n; i++)
                TEST_CHECK(arb_rel_accuracy_bits(C->eq[i].U) >= 26, "%s: U of %ld lost (%ld bits)", desc, i,
                           arb_rel_accuracy_bits(C->eq[i].U));
        }
    }

    /* 3. mutations: each dropped condition is caught on some set */
    {
        const unsigned drops[2] = { POLY_EQ_CLOSED_DROP_DOMAIN, POLY_EQ_CLOSED_DROP_FIBRES };
        const char *names[2] = { "the disc test off the axis", "the fibres over the linear factors" };
        poly_equilibria_opts_t o;
        poly_equilibria_opts_init(o);
        for (int d = 0; d < 2; d++)
        {
            long caught = 0;
            for (long i = 0; i < nsets && caught == 0; i++)
            {
                describe(desc, sizeof desc, keep + i);
                poly_equilibria_solve_closed_drop(C, keep + i, o, drops[d]);
                if (C->status != POLY_CERTIFIED)
                    continue;
                solve(K, keep + i, POLY_EQUILIBRIA_METHOD_RESULTANT);
                caught += compare(C, K, desc, 0) > 0;
            }
            printf("mutation (dropping %s): %s\n", names[d], caught ? "caught" : "NOT caught");
            TEST_CHECK(caught > 0, "dropping %s was not caught by the comparison", names[d]);
        }
        /* and without a drop the hook is the closed path itself */
        poly_equilibria_solve_closed_drop(C, keep + 0, o, 0);
        solve(K, keep + 0, POLY_EQUILIBRIA_METHOD_CLOSED);
        TEST_CHECK(C->status == K->status && C->n == K->n, "the hook without a drop is not the closed path");
    }

    for (long i = 0; i < nsets; i++)
        foilx_params_clear(keep + i);
    flint_free(keep);
    _fmpq_vec_clear(keepA, nsets); _fmpq_vec_clear(keepk, nsets);
    poly_equilibria_clear(C); poly_equilibria_clear(K); poly_equilibria_clear(U);
    fmpq_clear(A); fmpq_clear(k);
    foilx_params_clear(p);
    flint_randclear(st);
    return foilx_test_finish("t_poly_equilibria_closed");
}
