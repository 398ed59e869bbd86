/* The public certified values at a point (foilx_potential.h), the printed
   balls (foilx_ball.h), the exact rational reader and the exact system
   (foilx_system.h), checked against independent computations:
   - U_x from the ball jets changes sign across the certified box of the
     on-axis equilibrium of (2.1) (two independent certified computations);
   - grad U = rho/(4 pi) (px, py)/den with the exact system evaluated at a
     rational point lies in the jets' balls, and so does line/line_den at
     (x, 0); U_y, U_xy contain 0 on the axis; q1 = q2 gives U even in x;
   - two precisions overlap; a point exactly on a circle is refused and one
     just outside is evaluated (decided exactly);
   - a printed ball, its decimals read exactly, contains the ball, and the
     strings equal those of the command line's printer;
   - H along an array equals H state by state. */
#include <math.h>
#include <string.h>
#include <foilx/foilx.h>
#include <foilx/foilx_system.h>
#include "output.h"
#include "harness.h"

/* [mid - rad, mid + rad] read exactly contains the ball x */
static int printed_contains(const arb_t x, slong digits)
{
    char *m, *r;
    fmpq_t qm, qr;
    arb_t lo, hi;
    int ok;
    if (foilx_ball_get_strs(&m, &r, x, digits) != FOILX_OK)
        return 0;
    fmpq_init(qm); fmpq_init(qr); arb_init(lo); arb_init(hi);
    ok = foilx_rational_set_string(qm, m) == FOILX_OK && foilx_rational_set_string(qr, r) == FOILX_OK;
    fmpq_sub(qm, qm, qr);
    arb_set_fmpq(lo, qm, 256);
    fmpq_add(qm, qm, qr);
    fmpq_add(qm, qm, qr);
    arb_set_fmpq(hi, qm, 256);
    /* exact ends: the ball lies between them */
    arb_sub(lo, x, lo, 256);
    arb_sub(hi, hi, x, 256);
    ok = ok && arb_is_nonnegative(lo) && arb_is_nonnegative(hi);
    char *m2, *r2;
    foilx_arb_get_strs(&m2, &r2, x, digits);
    ok = ok && !strcmp(m, m2) && !strcmp(r, r2);
    flint_free(m2); flint_free(r2);
    free(m); free(r);
    fmpq_clear(qm); fmpq_clear(qr); arb_clear(lo); arb_clear(hi);
    return ok;
}

static void set_q(fmpq_t q, const char *s)
{
    if (foilx_rational_set_string(q, s) != FOILX_OK)
        abort();
}

int main(void)
{
    foilx_params *p = foilx_params_new();
    foilx_potential_t V, W;
    fmpq_t x, y, t;
    char msg[320];
    foilx_status st;
    foilx_potential_init(V);
    foilx_potential_init(W);
    fmpq_init(x); fmpq_init(y); fmpq_init(t);

    /* the exact reader */
    TEST_CHECK(foilx_rational_set_string(t, "1.43") == FOILX_OK && fmpz_equal_si(fmpq_numref(t), 143)
               && fmpz_equal_si(fmpq_denref(t), 100), "1.43");
    TEST_CHECK(foilx_rational_set_string(t, "1.4.3") == FOILX_EBADVALUE && fmpz_equal_si(fmpq_numref(t), 143),
               "1.4.3 refused, value unchanged");
    {
        char *big = malloc(4002);
        memset(big, '1', 4001);
        big[4001] = '\0';
        TEST_CHECK(foilx_rational_set_string(t, big) == FOILX_EBADVALUE, "4001 digits refused");
        free(big);
    }

    /* U_x changes sign across the certified box of the on-axis equilibrium */
    foilx_equilibria_t E;
    foilx_equilibria_init(E);
    TEST_CHECK(foilx_equilibria_solve(E, p, NULL) == FOILX_OK && E->n == 3, "(2.1): 3 equilibria");
    for (slong i = 0; i < E->n; i++)
    {
        if (!E->eq[i].on_axis)
            continue;
        arb_t lo;
        arb_init(lo);
        int sgn[2];
        for (int side = 0; side < 2; side++)
        {
            arf_t e;
            arf_init(e);
            if (side == 0)
                arb_get_lbound_arf(e, E->eq[i].x, 128);
            else
                arb_get_ubound_arf(e, E->eq[i].x, 128);
            arf_get_fmpq(x, e);
            fmpq_zero(y);
            st = foilx_potential_eval(V, p, x, y, 15, msg, sizeof msg);
            sgn[side] = arb_is_positive(V->grad[0]) ? 1 : arb_is_negative(V->grad[0]) ? -1 : 0;
            TEST_CHECK(st == FOILX_OK && arb_contains_zero(V->grad[1]) && arb_contains_zero(V->hess[1]),
                       "on the axis: U_y, U_xy contain 0 (%d %s)", (int) st, msg);
            arf_clear(e);
        }
        TEST_CHECK(sgn[0] * sgn[1] == -1, "U_x changes sign across the box: %d %d", sgn[0], sgn[1]);
        /* U at the box ends against U over the box */
        TEST_CHECK(arb_overlaps(V->U, E->eq[i].U), "U at the box end overlaps U of the box");
        arb_clear(lo);
    }
    foilx_equilibria_clear(E);

    /* the exact system at a rational point against the jets */
    set_q(x, "1/3");
    set_q(y, "5/2");
    TEST_CHECK(foilx_potential_eval(V, p, x, y, 30, msg, sizeof msg) == FOILX_OK, "eval: %s", msg);
    TEST_CHECK(foilx_potential_eval(W, p, x, y, 12, msg, sizeof msg) == FOILX_OK
               && arb_overlaps(V->U, W->U) && arb_overlaps(V->hess[2], W->hess[2]), "two precisions overlap");
    TEST_CHECK(printed_contains(V->U, 30) && printed_contains(V->grad[0], 15) && printed_contains(V->hess[1], 5),
               "printed balls contain the balls");
    foilx_system_t S;
    foilx_system_init(S);
    TEST_CHECK(foilx_system_derive(S, p, msg, sizeof msg) == FOILX_OK && !S->symbolic && S->nvars == 2, "derive");
    {
        fmpq *vals = _fmpq_vec_init(2);
        fmpq *vp[2] = { vals, vals + 1 };
        fmpq_t px, py, den;
        arb_t g, c;
        fmpq_init(px); fmpq_init(py); fmpq_init(den);
        arb_init(g); arb_init(c);
        fmpq_set(vals + 0, x);
        fmpq_set(vals + 1, y);
        fmpq_mpoly_evaluate_all_fmpq(px, S->px, vp, S->ctx);
        fmpq_mpoly_evaluate_all_fmpq(py, S->py, vp, S->ctx);
        fmpq_mpoly_evaluate_all_fmpq(den, S->den, vp, S->ctx);
        arb_const_pi(c, 256);
        arb_mul_ui(c, c, 4, 256);                 /* rho = 1: rho/(4 pi) */
        fmpq_div(px, px, den);
        arb_set_fmpq(g, px, 256);
        arb_div(g, g, c, 256);
        TEST_CHECK(arb_overlaps(g, V->grad[0]), "U_x: the exact system and the jets");
        fmpq_div(py, py, den);
        arb_set_fmpq(g, py, 256);
        arb_div(g, g, c, 256);
        TEST_CHECK(arb_overlaps(g, V->grad[1]), "U_y: the exact system and the jets");
        /* the line polynomial at (x, 0) */
        fmpq_zero(vals + 1);
        fmpq_mpoly_evaluate_all_fmpq(px, S->line, vp, S->ctx);
        fmpq_mpoly_evaluate_all_fmpq(den, S->line_den, vp, S->ctx);
        fmpq_div(px, px, den);
        arb_set_fmpq(g, px, 256);
        arb_div(g, g, c, 256);
        fmpq_zero(t);
        TEST_CHECK(foilx_potential_eval(W, p, x, t, 30, msg, sizeof msg) == FOILX_OK && arb_overlaps(g, W->grad[0]),
                   "line/line_den at (x, 0) and U_x");
        TEST_CHECK(foilx_system_degree_xy(S->px, S) > 0 && S->den_factors->num > 0, "degrees and factors");
        _fmpq_vec_clear(vals, 2);
        fmpq_clear(px); fmpq_clear(py); fmpq_clear(den);
        arb_clear(g); arb_clear(c);
    }
    TEST_CHECK(foilx_system_derive(S, NULL, NULL, 0) == FOILX_OK && S->symbolic && S->nvars == 6
               && !strcmp(foilx_system_var_names()[5], "R"), "symbolic");
    foilx_params *z = foilx_params_new();
    foilx_params_set_si(z, "a", 0, 1);
    TEST_CHECK(foilx_system_derive(S, z, msg, sizeof msg) == FOILX_EDOMAIN && msg[0] == 'a' && S->priv == NULL,
               "a = 0 refused: %s", msg);
    TEST_CHECK(foilx_potential_eval(V, z, x, y, 15, msg, sizeof msg) == FOILX_EDOMAIN && msg[0] == 'a',
               "eval, a = 0: %s", msg);
    foilx_params_free(z);
    foilx_system_clear(S);

    /* q1 = q2: U even in x, U_x odd */
    foilx_params *s = foilx_params_new();
    foilx_params_set_si(s, "q1", 1, 1);
    foilx_params_set_si(s, "q2", 1, 1);
    fmpq_neg(t, x);
    TEST_CHECK(foilx_potential_eval(V, s, x, y, 20, NULL, 0) == FOILX_OK
               && foilx_potential_eval(W, s, t, y, 20, NULL, 0) == FOILX_OK, "symmetric pair");
    arb_neg(W->grad[0], W->grad[0]);
    TEST_CHECK(arb_overlaps(V->U, W->U) && arb_overlaps(V->grad[0], W->grad[0]), "U even, U_x odd in x");
    foilx_params_free(s);

    /* the domain, decided exactly */
    set_q(x, "3");
    fmpq_zero(y);
    TEST_CHECK(foilx_potential_eval(V, p, x, y, 15, msg, sizeof msg) == FOILX_EDOMAIN, "(3, 0) on the circle");
    set_q(y, "1e-30");
    TEST_CHECK(foilx_potential_eval(V, p, x, y, 5, msg, sizeof msg) == FOILX_OK && arb_is_finite(V->U),
               "(3, 1e-30) just outside: %s", msg);
    set_q(x, "5/2");
    TEST_CHECK(foilx_potential_eval(V, p, x, y, 15, msg, sizeof msg) == FOILX_EDOMAIN, "inside the right disc");
    TEST_CHECK(foilx_potential_eval(V, p, x, y, 0, msg, sizeof msg) == FOILX_EOPTION, "digits 0");

    /* printed balls: special cases */
    {
        arb_t b;
        char *m = NULL, *r = NULL;
        arb_init(b);
        arb_indeterminate(b);
        TEST_CHECK(foilx_ball_get_strs(NULL, &r, b, 15) == FOILX_UNDECIDED && !strcmp(r, "inf"), "not finite");
        free(r);
        arb_set_si(b, 3);
        TEST_CHECK(foilx_ball_get_strs(&m, &r, b, 15) == FOILX_OK && !strcmp(m, "3.00000000000000")
                   && !strcmp(r, "0.00e+00"), "exact 3: %s +/- %s", m, r);
        free(m);
        free(r);
        TEST_CHECK(foilx_ball_get_strs(&m, &r, b, 0) == FOILX_EOPTION, "digits 0");
        arb_clear(b);
    }

    /* H along an array */
    {
        double st4[12] = { 0.5, 2, 0.1, -0.2, -4, 1, 0, 0.3, 3, 0, 0, 0 }, H[3];
        foilx_hamiltonian_d_array(H, p, st4, 3);
        int same = 1;
        for (int k = 0; k < 3; k++)
            same &= H[k] == foilx_hamiltonian_d(p, st4 + 4 * k) || (isnan(H[k]) && isnan(foilx_hamiltonian_d(p, st4 + 4 * k)));
        TEST_CHECK(same && isfinite(H[0]) && isnan(H[2]), "H array: %g %g %g", H[0], H[1], H[2]);
    }

    foilx_potential_clear(V);
    foilx_potential_clear(W);
    fmpq_clear(x); fmpq_clear(y); fmpq_clear(t);
    foilx_params_free(p);
    return foilx_test_finish("t_api_potential");
}
