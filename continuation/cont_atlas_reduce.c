/* The reduction of (a, q1, q2, R) to the strip {A = a/R > 0, |k| <= 1}. */
#include "cont_atlas.h"

/* copies through fmpz (avoids a GCC 12 -O3 false -Wstringop-overread on
   the const array parameters) */
static void q_copy(fmpq_t dst, const fmpq_t src)
{
    fmpz_set(fmpq_numref(dst), fmpq_numref(src));
    fmpz_set(fmpq_denref(dst), fmpq_denref(src));
}

int atlas_reduce_params(fmpq_t A, fmpq_t k, int *mirrored, const foilx_params_t p)
{
    if (fmpq_sgn(p->a) <= 0 || fmpq_sgn(p->R) <= 0 || (fmpq_is_zero(p->q1) && fmpq_is_zero(p->q2)))
        return 0;
    fmpq_t q1, q2, a, R, t, u;
    fmpq_init(q1); fmpq_init(q2); fmpq_init(a); fmpq_init(R); fmpq_init(t); fmpq_init(u);
    q_copy(q1, p->q1); q_copy(q2, p->q2); q_copy(a, p->a); q_copy(R, p->R);
    fmpq_abs(t, q1);
    fmpq_abs(u, q2);
    *mirrored = fmpq_cmp(u, t) > 0;
    if (*mirrored)
        fmpq_div(k, q1, q2);
    else
        fmpq_div(k, q2, q1);
    fmpq_div(A, a, R);
    fmpq_clear(q1); fmpq_clear(q2); fmpq_clear(a); fmpq_clear(R); fmpq_clear(t); fmpq_clear(u);
    return 1;
}
