/* The public bifurcation tables (foilx_bifurcation.h) for q1 = q2 = 1, R = 1:
   each critical value is a root of its polynomial inside its ball and its
   rational interval, the values ascend, sqrt(2)/4 and 1/2 are among them
   with their closed forms, every certified cell count equals a separate
   certified enumeration at its witness, the paper's axis claim is checked;
   every value is counted at the value itself (between its neighbours, the
   nondegenerate ones no more than the smaller side, equal to it at a
   potential value), also for (5, 1), (1, 5) with R = 3/2 (the same counts:
   mirror and scaling), (-5, 1) and (2, -1); at (5, 1) the fold c19 has its
   pair of degenerate saddle-nodes and the pitchfork c20 its centre;
   at_values = 0 counts nothing; refused input gets its status. */
#include <string.h>
#include <foilx/foilx.h>
#include <arb_poly.h>
#include "harness.h"

/* every value counted at itself, consistent with its neighbours; returns the number of values */
static slong check_at_values(const foilx_bifurcation_t T, const char *tag)
{
    for (slong i = 0; i < T->ncrit; i++)
    {
        const foilx_critical_value_struct *c = T->crit + i;
        const foilx_cell_struct *l = T->cell + i, *u = T->cell + i + 1;
        slong lo = FLINT_MIN(l->n, u->n), hi = FLINT_MAX(l->n, u->n);
        TEST_CHECK(c->at_status == FOILX_OK && c->at_n == c->at_n_axis + c->at_n_off
                   && c->at_n == c->at_n_saddle + c->at_n_max + c->at_n_min + c->at_n_degenerate
                   && lo <= c->at_n && c->at_n <= hi && c->at_n - c->at_n_degenerate <= lo
                   && (c->at_n_degenerate > 0) == (c->at_text[0] != '\0'),
                   "%s value %ld: at it %ld (%ld degenerate: %s), neighbours %ld | %ld", tag, (long) i, (long) c->at_n,
                   (long) c->at_n_degenerate, c->at_text, (long) l->n, (long) u->n);
        if (!c->changes && c->at_n_degenerate == 0)
            TEST_CHECK(c->at_n == l->n && c->at_n_saddle == l->n_saddle && c->at_n_max == l->n_max,
                       "%s potential value %ld: %ld at it, %ld beside", tag, (long) i, (long) c->at_n, (long) l->n);
    }
    return T->ncrit;
}

int main(void)
{
    foilx_params *p = foilx_params_new();
    foilx_bifurcation_t T;
    foilx_bifurcation_opts_t o;
    foilx_equilibria_t r;
    foilx_status st;
    foilx_bifurcation_init(T);
    foilx_bifurcation_opts_init(o);
    foilx_equilibria_init(r);
    foilx_params_set_si(p, "q1", 1, 1);
    foilx_params_set_si(p, "q2", 1, 1);
    st = foilx_bifurcation_compute(T, p, NULL);
    TEST_CHECK(st == FOILX_OK && T->status == FOILX_OK && T->reason[0] == '\0' && T->ncrit >= 3
               && T->ncell == T->ncrit + 1, "status %d (%s), %ld values", (int) st, T->reason, (long) T->ncrit);
    int have_s2 = 0, have_half = 0;
    arb_t s2, y, half;
    arb_poly_t P;
    arb_init(s2); arb_init(y); arb_init(half); arb_poly_init(P);
    arb_set_ui(s2, 2);
    arb_sqrt(s2, s2, 128);
    arb_mul_2exp_si(s2, s2, -2);
    arb_set_d(half, 0.5);
    for (slong i = 0; i < T->ncrit; i++)
    {
        const foilx_critical_value_struct *c = T->crit + i;
        arb_poly_set_fmpz_poly(P, c->poly, 128);
        arb_poly_evaluate(y, P, c->value, 128);
        TEST_CHECK(arb_contains_zero(y), "value %ld is a root of its polynomial", (long) i);
        TEST_CHECK(fmpq_cmp(c->lo, c->hi) <= 0 && fmpq_cmp(c->lo, T->lo) >= 0 && fmpq_cmp(c->hi, T->hi) <= 0,
                   "interval %ld", (long) i);
        if (i > 0)
            TEST_CHECK(fmpq_cmp(T->crit[i - 1].hi, c->lo) <= 0, "ascending at %ld", (long) i);
        TEST_CHECK(c->origin[0] != '\0', "origin %ld", (long) i);
        if (arb_overlaps(c->value, s2))
            have_s2 += !strcmp(c->closed_form, "Div(Sqrt(2), 4)");
        if (arb_equal(c->value, half))
            have_half += !strcmp(c->closed_form, "Div(1, 2)");
    }
    TEST_CHECK(have_s2 == 1 && have_half == 1, "sqrt(2)/4 %d, 1/2 %d", have_s2, have_half);
    for (slong k = 0; k < T->ncell; k++)
    {
        const foilx_cell_struct *c = T->cell + k;
        TEST_CHECK(c->n == c->n_axis + c->n_off && c->n_max + c->n_min + c->n_saddle + c->n_type_undecided == c->n,
                   "cell %ld counts", (long) k);
        if (k > 0)
            TEST_CHECK(fmpq_cmp(T->crit[k - 1].hi, c->witness) < 0, "witness %ld after its value", (long) k);
        if (k < T->ncrit)
            TEST_CHECK(fmpq_cmp(c->witness, T->crit[k].lo) < 0, "witness %ld before the next value", (long) k);
        if (c->status != FOILX_OK || fmpq_sgn(c->witness) <= 0)
            continue;
        fmpq_t w;
        fmpq_init(w);
        fmpq_set(w, T->cell[k].witness);
        foilx_params_set_fmpq(p, "a", w);
        fmpq_clear(w);
        st = foilx_equilibria_solve(r, p, NULL);
        TEST_CHECK(st == FOILX_OK && r->n == c->n, "cell %ld: table %ld, enumeration %ld", (long) k, (long) c->n,
                   (long) r->n);
    }
    TEST_CHECK(T->claim_checked && T->claim_text[0] != '\0', "the axis claim checked for q1 = q2");
    /* the fields the command line prints: the two enumerations agree on
       certified cells, a value "changes" exactly when the counts or types
       differ across it, the tail proof bounds every critical value */
    TEST_CHECK(T->npolys >= T->ncrit && T->hi_inf && T->tail_proven && T->tail_text[0] != '\0',
               "npolys %ld, tail %d", (long) T->npolys, T->tail_proven);
    for (slong k = 0; k < T->ncell; k++)
    {
        const foilx_cell_struct *c = T->cell + k;
        if (c->status == FOILX_OK)
            TEST_CHECK((!c->own_certified || !c->core_certified || c->n_core == c->n)
                       && (c->own_certified || c->core_certified) && c->n_off_x0 <= c->n_off,
                       "cell %ld: own %d core %d (%ld vs %ld), x0 %ld", (long) k, c->own_certified,
                       c->core_certified, (long) c->n_core, (long) c->n, (long) c->n_off_x0);
    }
    for (slong i = 0; i < T->ncrit; i++)
    {
        const foilx_cell_struct *l = T->cell + i, *u = T->cell + i + 1;
        int differ = l->n_axis != u->n_axis || l->n_off != u->n_off || l->n_saddle != u->n_saddle
                     || l->n_max != u->n_max || l->n_min != u->n_min || l->n_type_undecided != u->n_type_undecided
                     || l->status != FOILX_OK || u->status != FOILX_OK;
        TEST_CHECK(T->crit[i].changes == differ, "value %ld: changes %d, counts differ %d", (long) i,
                   T->crit[i].changes, differ);
        TEST_CHECK(fmpq_cmp(T->crit[i].hi, T->root_bound) <= 0, "value %ld beyond the root bound", (long) i);
        /* q1 = q2: the count at the value itself, between its neighbours; the nondegenerate
           equilibria there persist on both sides */
        const foilx_critical_value_struct *c = T->crit + i;
        slong lo = FLINT_MIN(l->n, u->n), hi = FLINT_MAX(l->n, u->n);
        TEST_CHECK(c->at_status == FOILX_OK && c->at_n == c->at_n_axis + c->at_n_off
                   && c->at_n == c->at_n_saddle + c->at_n_max + c->at_n_min + c->at_n_degenerate
                   && lo <= c->at_n && c->at_n <= hi && c->at_n - c->at_n_degenerate <= lo
                   && (c->at_n_degenerate > 0) == (c->at_text[0] != '\0'),
                   "value %ld: at it %ld (%ld degenerate: %s), neighbours %ld | %ld", (long) i, (long) c->at_n,
                   (long) c->at_n_degenerate, c->at_text, (long) l->n, (long) u->n);
    }
    arb_clear(s2); arb_clear(y); arb_clear(half); arb_poly_clear(P);

    /* the counts at the values for q1 != q2 (by the atlas), and their invariance */
    {
        foilx_bifurcation_t T2;
        foilx_bifurcation_init(T2);
        foilx_params_set_si(p, "q1", 5, 1);
        foilx_params_set_si(p, "q2", 1, 1);
        TEST_CHECK(foilx_bifurcation_compute(T, p, NULL) == FOILX_OK, "(5, 1): %s", T->reason);
        slong n51 = check_at_values(T, "(5, 1)");
        int fold = 0, pitch = 0;
        for (slong i = 0; i < T->ncrit; i++)
        {
            const foilx_critical_value_struct *c = T->crit + i;
            fold += !strcmp(c->closed_form, "Sqrt(Div(Add(9, Mul(3, Sqrt(5))), 5))") && c->at_n == 3
                    && c->at_n_degenerate == 2 && c->at_n_off == 2 && strstr(c->at_text, "fold") != NULL;
            pitch += fmpz_poly_degree(c->poly) == 8 && c->at_n == 3 && c->at_n_degenerate == 1 && c->at_n_axis == 1
                     && strstr(c->at_text, "pitchfork") != NULL;
        }
        TEST_CHECK(fold == 1 && pitch == 1, "(5, 1): the fold %d and the pitchfork %d at the values", fold, pitch);
        foilx_params_set_si(p, "q1", 1, 1);
        foilx_params_set_si(p, "q2", 5, 1);
        foilx_params_set_si(p, "R", 3, 2);
        TEST_CHECK(foilx_bifurcation_compute(T2, p, NULL) == FOILX_OK && T2->ncrit == n51, "(1, 5), R = 3/2: %s",
                   T2->reason);
        for (slong i = 0; i < T2->ncrit && T2->ncrit == n51; i++)
        {
            const foilx_critical_value_struct *a = T->crit + i, *b = T2->crit + i;
            TEST_CHECK(a->at_status == b->at_status && a->at_n == b->at_n && a->at_n_axis == b->at_n_axis
                       && a->at_n_saddle == b->at_n_saddle && a->at_n_max == b->at_n_max
                       && a->at_n_degenerate == b->at_n_degenerate,
                       "value %ld: (5, 1) %ld, (1, 5) R = 3/2 %ld", (long) i, (long) a->at_n, (long) b->at_n);
        }
        foilx_params_set_si(p, "R", 1, 1);
        long qs[2][2] = { { -5, 1 }, { 2, -1 } };
        for (int j = 0; j < 2; j++)
        {
            foilx_params_set_si(p, "q1", qs[j][0], 1);
            foilx_params_set_si(p, "q2", qs[j][1], 1);
            TEST_CHECK(foilx_bifurcation_compute(T2, p, NULL) == FOILX_OK, "(%ld, %ld): %s", qs[j][0], qs[j][1], T2->reason);
            check_at_values(T2, j ? "(2, -1)" : "(-5, 1)");
        }
        /* at_values = 0: nothing counted */
        foilx_params_set_si(p, "q1", 5, 1);
        foilx_params_set_si(p, "q2", 1, 1);
        o->at_values = 0;
        TEST_CHECK(foilx_bifurcation_compute(T2, p, o) == FOILX_OK, "at_values 0");
        int none = 1;
        for (slong i = 0; i < T2->ncrit; i++)
            none &= T2->crit[i].at_status == FOILX_UNDECIDED && strstr(T2->crit[i].at_text, "at_values") != NULL;
        TEST_CHECK(none, "at_values = 0 counts nothing");
        o->at_values = 1;
        foilx_bifurcation_clear(T2);
        foilx_params_set_si(p, "q2", 1, 1);
        foilx_params_set_si(p, "q1", 1, 1);
    }

    /* refused input */
    o->prec = 16;
    TEST_CHECK(foilx_bifurcation_compute(T, p, o) == FOILX_EOPTION && T->ncrit == 0 && T->reason[0], "prec 16");
    o->prec = 128;
    fmpq_set_si(o->lo, 3, 1);
    fmpq_set_si(o->hi, 2, 1);
    o->hi_inf = 0;
    TEST_CHECK(foilx_bifurcation_compute(T, p, o) == FOILX_EDOMAIN, "empty range: %s", T->reason);
    {
        char big[60];
        memset(big, '9', 50);
        big[50] = '\0';
        foilx_params_set_string(p, "R", big);
        TEST_CHECK(foilx_bifurcation_compute(T, p, NULL) == FOILX_ELIMIT && T->reason[0] == 'R', "R: %s", T->reason);
        foilx_params_set_si(p, "R", 1, 1);
        foilx_params_set_si(p, "q1", 0, 1);
        foilx_params_set_si(p, "q2", 0, 1);
        TEST_CHECK(foilx_bifurcation_compute(T, p, NULL) == FOILX_EDOMAIN, "q = 0: %s", T->reason);
    }
    foilx_bifurcation_clear(T);
    foilx_bifurcation_opts_clear(o);
    foilx_equilibria_clear(r);
    foilx_params_free(p);
    return foilx_test_finish("t_api_bifurcation");
}
