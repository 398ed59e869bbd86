/* The critical polynomials in a: every a where the number of physical
   equilibria can change is a root of one of them (notes/bifurcation.md). */
#include <string.h>
#include <flint/fmpq_poly.h>
#include <flint/fmpq_mpoly_factor.h>
#include "cont_bif.h"

typedef struct
{
    fmpz_poly_struct *p;
    char **lab;
    slong n, alloc;
    int degenerate;
    char reason[200];
}
plist_struct;

/* Appends A (a polynomial in a only) unless it is a nonzero constant. */
static void push(plist_struct *L, const fmpq_mpoly_t A, const fmpq_mpoly_ctx_t ctx, const char *label)
{
    fmpq_poly_t q;
    if (fmpq_mpoly_is_zero(A, ctx))
    {
        if (!L->degenerate)
            snprintf(L->reason, sizeof L->reason, "%s vanishes identically", label);
        L->degenerate = 1;
        return;
    }
    if (fmpq_mpoly_is_fmpq(A, ctx))
        return;
    fmpq_poly_init(q);
    if (!fmpq_mpoly_get_fmpq_poly(q, A, BIF_VAR_A, ctx))
    {
        if (!L->degenerate)
            snprintf(L->reason, sizeof L->reason, "%s depends on x or Y (elimination failed)", label);
        L->degenerate = 1;
        fmpq_poly_clear(q);
        return;
    }
    if (L->n == L->alloc)
    {
        L->alloc = L->alloc ? 2 * L->alloc : 32;
        L->p = flint_realloc(L->p, L->alloc * sizeof(fmpz_poly_struct));
        L->lab = flint_realloc(L->lab, L->alloc * sizeof(char *));
    }
    fmpz_poly_init(L->p + L->n);
    fmpq_poly_get_numerator(L->p + L->n, q);
    L->lab[L->n] = flint_malloc(strlen(label) + 1);
    strcpy(L->lab[L->n], label);
    L->n++;
    fmpq_poly_clear(q);
}

/* Irreducible factors of A that involve variable v go to F; factors in a
   only are pushed as critical polynomials. */
static void factors(fmpq_mpoly_factor_t F, plist_struct *L, const fmpq_mpoly_t A, slong v,
                    const fmpq_mpoly_ctx_t ctx, const char *what)
{
    fmpq_mpoly_factor_t all;
    char lab[160];
    fmpq_mpoly_factor_init(all, ctx);
    fmpq_mpoly_factor_init(F, ctx);
    if (!fmpq_mpoly_factor(all, A, ctx))
    {
        L->degenerate = 1;
        snprintf(L->reason, sizeof L->reason, "factorisation of %s failed", what);
    }
    for (slong i = 0; i < all->num; i++)
    {
        if (fmpq_mpoly_degree_si(all->poly + i, v, ctx) >= 1)
        {
            fmpq_mpoly_factor_fit_length(F, F->num + 1, ctx);
            fmpq_mpoly_set(F->poly + F->num, all->poly + i, ctx);
            fmpz_set(F->exp + F->num, all->exp + i);
            F->num++;
        }
        else
        {
            snprintf(lab, sizeof lab, "%s degenerates (its content in a vanishes)", what);
            push(L, all->poly + i, ctx, lab);
        }
    }
    fmpq_mpoly_factor_clear(all, ctx);
}

/* discriminants, leading coefficients, pairwise resultants of F in v */
static void projection(plist_struct *L, const fmpq_mpoly_factor_t F, slong v, const fmpq_mpoly_ctx_t ctx,
                       const char *what, const char *merge, const char *infinity)
{
    fmpq_mpoly_t D;
    char lab[200];
    fmpq_mpoly_init(D, ctx);
    for (slong i = 0; i < F->num; i++)
    {
        slong d = fmpq_mpoly_degree_si(F->poly + i, v, ctx);
        ulong e = (ulong) d;
        if (d >= 2)
        {
            fmpq_mpoly_discriminant(D, F->poly + i, v, ctx);
            snprintf(lab, sizeof lab, "%s: %s (discriminant of factor %ld)", what, merge, (long) i + 1);
            push(L, D, ctx, lab);
        }
        fmpq_mpoly_get_coeff_vars_ui(D, F->poly + i, &v, &e, 1, ctx);
        snprintf(lab, sizeof lab, "%s: %s (leading coefficient of factor %ld)", what, infinity, (long) i + 1);
        push(L, D, ctx, lab);
        for (slong j = i + 1; j < F->num; j++)
        {
            fmpq_mpoly_resultant(D, F->poly + i, F->poly + j, v, ctx);
            snprintf(lab, sizeof lab, "%s: branches of factors %ld and %ld meet", what, (long) i + 1, (long) j + 1);
            push(L, D, ctx, lab);
        }
    }
    fmpq_mpoly_clear(D, ctx);
}

/* Res_v(A/h, B/h) with h = gcd(A, B). */
static void res_cofactors(fmpq_mpoly_t res, const fmpq_mpoly_t A, const fmpq_mpoly_t B, slong v,
                          const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t h, a, b;
    fmpq_mpoly_init(h, ctx); fmpq_mpoly_init(a, ctx); fmpq_mpoly_init(b, ctx);
    fmpq_mpoly_gcd(h, A, B, ctx);
    fmpq_mpoly_divides(a, A, h, ctx);
    fmpq_mpoly_divides(b, B, h, ctx);
    fmpq_mpoly_resultant(res, a, b, v, ctx);
    fmpq_mpoly_clear(h, ctx); fmpq_mpoly_clear(a, ctx); fmpq_mpoly_clear(b, ctx);
}

slong bif_critical_polys(fmpz_poly_struct **polys, char ***labels, const bif_system_t S, char *reason,
                         size_t reason_len)
{
    if (!S->ok)
    {
        snprintf(reason, reason_len, "the system was not derived (refused input or a failed check)");
        *polys = NULL;
        *labels = NULL;
        return -1;
    }
    const fmpq_mpoly_ctx_struct *ctx = S->ctx;
    plist_struct L;
    memset(&L, 0, sizeof L);
    fmpq_mpoly_t Sx, Ty, A, B, x, a, img[3];
    fmpq_mpoly_factor_t F;
    fmpq_t R2, zero;
    fmpq_mpoly_init(Sx, ctx); fmpq_mpoly_init(Ty, ctx); fmpq_mpoly_init(A, ctx); fmpq_mpoly_init(B, ctx);
    fmpq_mpoly_init(x, ctx); fmpq_mpoly_init(a, ctx);
    for (int i = 0; i < 3; i++)
        fmpq_mpoly_init(img[i], ctx);
    fmpq_init(R2); fmpq_init(zero);
    fmpq_mul(R2, S->R, S->R);
    fmpq_mpoly_gen(x, BIF_VAR_X, ctx);
    fmpq_mpoly_gen(a, BIF_VAR_A, ctx);

    /* on the axis y = 0: L(x, a) */
    factors(F, &L, S->L, BIF_VAR_X, ctx, "on-axis polynomial L");
    projection(&L, F, BIF_VAR_X, ctx, "on-axis", "equilibria on y = 0 merge", "an on-axis equilibrium escapes to infinity");
    for (int s1 = -1; s1 <= 1; s1 += 2)
        for (int s2 = -1; s2 <= 1; s2 += 2)
        {
            /* x = s1 a + s2 R: the contact abscissae */
            fmpq_mpoly_scalar_mul_si(img[0], a, s1, ctx);
            fmpq_t sR;
            fmpq_init(sR);
            fmpq_mul_si(sR, S->R, s2);
            fmpq_mpoly_add_fmpq(img[0], img[0], sR, ctx);
            fmpq_clear(sR);
            fmpq_mpoly_zero(img[1], ctx);
            fmpq_mpoly_set(img[2], a, ctx);
            for (slong i = 0; i < F->num; i++)
            {
                fmpq_mpoly_struct *im[3] = { img[0], img[1], img[2] };
                fmpq_mpoly_compose_fmpq_mpoly(A, F->poly + i, im, ctx, ctx);
                char lab[160];
                snprintf(lab, sizeof lab, "an on-axis equilibrium meets a contact circle at x = %sa %s R",
                         s1 < 0 ? "-" : "", s2 < 0 ? "-" : "+");
                push(&L, A, ctx, lab);
            }
        }
    fmpq_mpoly_factor_clear(F, ctx);

    /* off the axis: the x- and Y-projections of P = G = 0 */
    fmpq_mpoly_resultant(Sx, S->P, S->G, BIF_VAR_Y, ctx);
    fmpq_mpoly_resultant(Ty, S->P, S->G, BIF_VAR_X, ctx);
    if (fmpq_mpoly_is_zero(Sx, ctx) || fmpq_mpoly_is_zero(Ty, ctx))
    {
        L.degenerate = 1;
        snprintf(L.reason, sizeof L.reason, "P and G have a common factor: the resultants vanish");
    }
    else
    {
        factors(F, &L, Sx, BIF_VAR_X, ctx, "Res_Y(P, G)");
        projection(&L, F, BIF_VAR_X, ctx, "off-axis (x-projection)", "equilibria merge (fold or pitchfork)",
                   "an equilibrium escapes to infinity");
        fmpq_mpoly_factor_clear(F, ctx);
        factors(F, &L, Ty, BIF_VAR_Y, ctx, "Res_x(P, G)");
        projection(&L, F, BIF_VAR_Y, ctx, "off-axis (y^2-projection)", "equilibria merge (fold or pitchfork)",
                   "an equilibrium escapes to infinity");
        fmpq_mpoly_factor_clear(F, ctx);
    }
    /* arrival on / departure from y = 0 */
    fmpq_mpoly_evaluate_one_fmpq(B, S->G, BIF_VAR_Y, zero, ctx);
    res_cofactors(A, S->L, B, BIF_VAR_X, ctx);
    push(&L, A, ctx, "an off-axis pair arrives on / leaves y = 0 (pitchfork of y -> -y)");
    /* each contact circle: Y = R^2 - (x -+ a)^2 */
    for (int s = -1; s <= 1; s += 2)
    {
        fmpq_mpoly_t P1, G1;
        fmpq_mpoly_init(P1, ctx); fmpq_mpoly_init(G1, ctx);
        fmpq_mpoly_set(img[0], x, ctx);
        fmpq_mpoly_scalar_mul_si(img[1], a, s, ctx);
        fmpq_mpoly_add(img[1], img[1], x, ctx);
        fmpq_mpoly_mul(img[1], img[1], img[1], ctx);
        fmpq_mpoly_neg(img[1], img[1], ctx);
        fmpq_mpoly_add_fmpq(img[1], img[1], R2, ctx);
        fmpq_mpoly_set(img[2], a, ctx);
        fmpq_mpoly_struct *im[3] = { img[0], img[1], img[2] };
        fmpq_mpoly_compose_fmpq_mpoly(P1, S->P, im, ctx, ctx);
        fmpq_mpoly_compose_fmpq_mpoly(G1, S->G, im, ctx, ctx);
        res_cofactors(A, P1, G1, BIF_VAR_X, ctx);
        push(&L, A, ctx, s > 0 ? "an off-axis equilibrium meets the left contact circle"
                               : "an off-axis equilibrium meets the right contact circle");
        fmpq_mpoly_clear(P1, ctx); fmpq_mpoly_clear(G1, ctx);
    }

    fmpq_mpoly_clear(Sx, ctx); fmpq_mpoly_clear(Ty, ctx); fmpq_mpoly_clear(A, ctx); fmpq_mpoly_clear(B, ctx);
    fmpq_mpoly_clear(x, ctx); fmpq_mpoly_clear(a, ctx);
    for (int i = 0; i < 3; i++)
        fmpq_mpoly_clear(img[i], ctx);
    fmpq_clear(R2); fmpq_clear(zero);
    *polys = L.p;
    *labels = L.lab;
    if (L.degenerate)
    {
        snprintf(reason, reason_len, "%s", L.reason);
        bif_critical_polys_free(L.p, L.lab, L.n);
        *polys = NULL;
        *labels = NULL;
        return -1;
    }
    return L.n;
}

void bif_critical_polys_free(fmpz_poly_struct *polys, char **labels, slong n)
{
    for (slong i = 0; i < n; i++)
    {
        fmpz_poly_clear(polys + i);
        flint_free(labels[i]);
    }
    flint_free(polys);
    flint_free(labels);
}
