/* Fuzz harness of the exact rational parser foilx_rational_parse, checked
   against an independent reference parser (the grammar of notes/cli.md
   written as a scanner over the whole string, values built by
   fmpz_set_str and powers of ten rather than digit by digit).
   Built two ways: with clang -fsanitize=fuzzer (FOILX_FUZZ=ON, coverage
   guided, `sh tools/foilx-dev fuzz`) and, without libFuzzer, as the test
   fuzz_rational, which feeds the seed corpus and seeded random mutations of
   it (FOILX_TEST_MULTIPLIER scales the count). Any disagreement aborts after
   printing the input escaped. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <flint/fmpq.h>
#include "params.h"
#include "fuzz_common.h"

/* Reference: 1 and the value if text is [+-](D+/D+ | (D+[.D*] | .D+)([eE][+-]D+)?),
   Q != 0, |exponent| <= 10000, length <= 4000. */
static int reference_parse(fmpq_t res, const char *text)
{
    size_t n = strlen(text), i = 0;
    if (n > 4000)
        return 0;
    int neg = 0;
    if (i < n && (text[i] == '+' || text[i] == '-'))
        neg = text[i++] == '-';
    size_t p0 = i;
    while (i < n && text[i] >= '0' && text[i] <= '9') i++;
    size_t p1 = i;   /* integer digits [p0, p1) */
    char *digits = malloc(n + 2);
    fmpz_t num, den, ten;
    fmpz_init(num); fmpz_init(den); fmpz_init_set_ui(ten, 10);
    int ok = 0;
    if (i < n && text[i] == '/')
    {
        size_t q0 = ++i;
        while (i < n && text[i] >= '0' && text[i] <= '9') i++;
        if (p1 == p0 || i == q0 || i != n)
            goto done;
        memcpy(digits, text + p0, p1 - p0); digits[p1 - p0] = '\0';
        fmpz_set_str(num, digits, 10);
        memcpy(digits, text + q0, i - q0); digits[i - q0] = '\0';
        fmpz_set_str(den, digits, 10);
        if (fmpz_is_zero(den))
            goto done;
    }
    else
    {
        size_t f0 = i, f1 = i;
        if (i < n && text[i] == '.')
        {
            f0 = ++i;
            while (i < n && text[i] >= '0' && text[i] <= '9') i++;
            f1 = i;
        }
        if (p1 - p0 + f1 - f0 == 0)
            goto done;
        long ex = 0;
        if (i < n && (text[i] == 'e' || text[i] == 'E'))
        {
            i++;
            int eneg = 0;
            if (i < n && (text[i] == '+' || text[i] == '-'))
                eneg = text[i++] == '-';
            size_t e0 = i;
            while (i < n && text[i] >= '0' && text[i] <= '9') i++;
            if (i == e0)
                goto done;
            size_t k = e0;
            while (k < i - 1 && text[k] == '0') k++;   /* leading zeros */
            if (i - k > 5)
                goto done;
            ex = strtol(text + k, NULL, 10);
            if (ex > 10000)
                goto done;
            if (eneg) ex = -ex;
        }
        if (i != n)
            goto done;
        size_t m = 0;
        memcpy(digits + m, text + p0, p1 - p0); m += p1 - p0;
        memcpy(digits + m, text + f0, f1 - f0); m += f1 - f0;
        digits[m] = '\0';
        fmpz_set_str(num, digits, 10);
        long e10 = ex - (long) (f1 - f0);
        fmpz_one(den);
        if (e10 >= 0)
        {
            fmpz_pow_ui(ten, ten, (ulong) e10);
            fmpz_mul(num, num, ten);
        }
        else
            fmpz_pow_ui(den, ten, (ulong) -e10);
    }
    if (neg)
        fmpz_neg(num, num);
    fmpq_set_fmpz_frac(res, num, den);
    ok = 1;
done:
    free(digits);
    fmpz_clear(num); fmpz_clear(den); fmpz_clear(ten);
    return ok;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 4100)
        return 0;
    char *s = malloc(size + 1);
    memcpy(s, data, size);
    s[size] = '\0';
    if (strlen(s) != size)   /* embedded NUL: the C API sees a shorter string */
        size = strlen(s);
    fmpq_t a, b;
    fmpq_init(a); fmpq_init(b);
    fmpq_set_si(a, 12345, 7);   /* a refused text must leave the value unchanged */
    int ra = foilx_rational_parse(a, s), rb = reference_parse(b, s);
    if (ra != rb || (ra && !fmpq_equal(a, b)) || (!ra && !(fmpz_equal_si(fmpq_numref(a), 12345)
                                                          && fmpz_equal_si(fmpq_denref(a), 7))))
    {
        fprintf(stderr, "fuzz_rational: parser %d, reference %d on ", ra, rb);
        foilx_fuzz_print_escaped(stderr, s);
        fputc('\n', stderr);
        abort();
    }
    fmpq_clear(a); fmpq_clear(b);
    free(s);
    return 0;
}

#ifndef FOILX_LIBFUZZER
int main(int argc, char **argv)
{
    return foilx_fuzz_replay_main("fuzz_rational", argc, argv, 20000);
}
#endif
