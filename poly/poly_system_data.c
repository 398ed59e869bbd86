/* The readers of the build-time data tables (poly_system_data.h), shared by
   the specialisation of the embedded resultants and the closed-form path. */
#include "poly_system_data.h"

const uint64_t *poly_data_read_coeff(fmpz_t c, const uint64_t *w)
{
    slong n = (slong) (w[0] & ~(UINT64_C(1) << 63));
    if (n == 1)
        fmpz_set_ui(c, (ulong) w[1]);
    else
        fmpz_set_ui_array(c, (const ulong *) (w + 1), n);
    if (w[0] >> 63)
        fmpz_neg(c, c);
    return w + 1 + n;
}

/* pw[e] = n^e d^(K-e), e = 0..K */
void poly_data_power_table(fmpz *pw, const fmpz_t n, const fmpz_t d, slong K)
{
    fmpz_t c;
    fmpz_init(c);
    fmpz_one(pw + 0);
    for (slong e = 1; e <= K; e++)
        fmpz_mul(pw + e, pw + e - 1, n);
    fmpz_one(c);
    for (slong e = K; e >= 0; e--)
    {
        fmpz_mul(pw + e, pw + e, c);
        fmpz_mul(c, c, d);
    }
    fmpz_clear(c);
}
