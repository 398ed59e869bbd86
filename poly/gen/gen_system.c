/* Build-time generator (CMake, add_custom_command): derives the symbolic
   system with the library's own code (poly_system_init_symbolic) and writes
   it as C data (poly_system_data.h) to the file named by argv[1]. Linked with
   no_embedded.c, so the library code it runs derives everything. */
#include <stdio.h>
#include <stdlib.h>
#include <stdint.h>
#include <flint/fmpq.h>
#include <flint/fmpz_mpoly.h>
#include <flint/fmpz_vec.h>
#include "poly_system_data.h"
#include "gen_closed.h"

/* f(x, y, a, q1, q2, R) -> f(x, y, a, 1, k, 1) in (x, y, a, k), then y^2 -> Y,
   made primitive with a positive leading coefficient */
static int strip_poly(fmpz_mpoly_t res, const fmpq_mpoly_t f, const poly_system_t S, const fmpz_mpoly_ctx_t zc)
{
    fmpq_mpoly_ctx_t qc;
    fmpq_mpoly_t t;
    fmpq_t c;
    ulong e[6], ex[4];
    int ok = 1;
    fmpq_mpoly_ctx_init(qc, 4, ORD_LEX);
    fmpq_mpoly_init(t, qc);
    fmpq_init(c);
    for (slong i = 0; i < fmpq_mpoly_length(f, S->ctx); i++)
    {
        fmpq_mpoly_get_term_exp_ui(e, f, i, S->ctx);
        fmpq_mpoly_get_term_coeff_fmpq(c, f, i, S->ctx);
        ok &= e[POLY_VAR_Y] % 2 == 0;
        ex[0] = e[POLY_VAR_X]; ex[1] = e[POLY_VAR_Y] / 2; ex[2] = e[POLY_VAR_A]; ex[3] = e[POLY_VAR_Q2];
        fmpq_mpoly_push_term_fmpq_ui(t, c, ex, qc);
    }
    fmpq_mpoly_sort_terms(t, qc);
    fmpq_mpoly_combine_like_terms(t, qc);
    fmpq_mpoly_make_monic(t, t, qc);
    fmpz_mpoly_set(res, t->zpoly, zc);
    fmpq_mpoly_clear(t, qc);
    fmpq_clear(c);
    fmpq_mpoly_ctx_clear(qc);
    return ok;
}

void write_strip(FILE *out, const char *name, const fmpz_mpoly_t f, const fmpz_mpoly_ctx_t zc)
{
    slong n = fmpz_mpoly_length(f, zc);
    ulong e[4];
    fprintf(out, "static const unsigned char %s_exp[] = {", name);
    for (slong i = 0; i < n; i++)
    {
        fmpz_mpoly_get_term_exp_ui(e, f, i, zc);
        for (int v = 0; v < 4; v++)
        {
            if (e[v] > 255)
                abort();
            fprintf(out, "%s%lu", (i || v) ? "," : "", e[v]);
        }
    }
    fprintf(out, "};\nstatic const uint64_t %s_limbs[] = {", name);
    for (slong i = 0; i < n; i++)
    {
        const fmpz *c = f->coeffs + i;
        fmpz_t a;
        fmpz_init(a);
        fmpz_abs(a, c);
        slong nl = fmpz_size(a);
        fprintf(out, "%s0x%llxu", i ? "," : "", (unsigned long long) nl | (fmpz_sgn(c) < 0 ? 1ULL << 63 : 0));
        for (slong l = 0; l < nl; l++)
        {
            fmpz_t q;
            fmpz_init(q);
            fmpz_fdiv_q_2exp(q, a, 64 * l);
            fmpz_fdiv_r_2exp(q, q, 64);
            fprintf(out, ",0x%llxu", (unsigned long long) fmpz_get_ui(q));
            fmpz_clear(q);
        }
        fmpz_clear(a);
    }
    fprintf(out, "};\n#define %s_DATA { %ld, %s_exp, %s_limbs }\n", name, n, name, name);
}

static void make_primitive(fmpz_mpoly_t f, const fmpz_mpoly_ctx_t zc)
{
    fmpz_t c;
    fmpz_init(c);
    _fmpz_vec_content(c, f->coeffs, fmpz_mpoly_length(f, zc));
    if (fmpz_mpoly_length(f, zc) > 0 && fmpz_sgn(f->coeffs + 0) < 0)
        fmpz_neg(c, c);
    if (!fmpz_is_zero(c))
        fmpz_mpoly_scalar_divexact_fmpz(f, f, c, zc);
    fmpz_clear(c);
}

static slong degree_in(const fmpz_mpoly_t f, int v, const fmpz_mpoly_ctx_t zc)
{
    return fmpz_mpoly_degree_si(f, v, zc);
}

static void write_strip_all(FILE *out, const poly_system_t S)
{
    fmpz_mpoly_ctx_t zc;
    fmpz_mpoly_t P, G, RY, RX, t;
    fmpq_mpoly_t gy, y;
    fmpz_mpoly_ctx_init(zc, 4, ORD_LEX);
    fmpz_mpoly_init(P, zc); fmpz_mpoly_init(G, zc); fmpz_mpoly_init(RY, zc); fmpz_mpoly_init(RX, zc);
    fmpz_mpoly_init(t, zc);
    fmpq_mpoly_init(gy, S->ctx); fmpq_mpoly_init(y, S->ctx);
    fmpq_mpoly_gen(y, POLY_VAR_Y, S->ctx);
    if (!fmpq_mpoly_divides(gy, S->uy->num, y, S->ctx) || !strip_poly(P, S->ux->num, S, zc)
        || !strip_poly(G, gy, S, zc) || !fmpz_mpoly_resultant(RY, P, G, 1, zc)
        || !fmpz_mpoly_resultant(RX, P, G, 0, zc))
        abort();
    /* primitive, positive leading coefficient */
    make_primitive(RY, zc);
    make_primitive(RX, zc);
    write_strip(out, "sP", P, zc);
    write_strip(out, "sG", G, zc);
    write_strip(out, "sResY", RY, zc);
    write_strip(out, "sResX", RX, zc);
    if (!gen_closed_write(out, P, G, zc))
        abort();
    fprintf(out, "\nconst poly_strip_data poly_strip_embedded = {\n    1, sP_DATA, sG_DATA, sResY_DATA, sResX_DATA,\n"
                 "    %ld, %ld, %ld, %ld\n};\n", degree_in(P, 0, zc), degree_in(P, 1, zc), degree_in(G, 0, zc),
            degree_in(G, 1, zc));
    fmpz_mpoly_clear(P, zc); fmpz_mpoly_clear(G, zc); fmpz_mpoly_clear(RY, zc); fmpz_mpoly_clear(RX, zc);
    fmpz_mpoly_clear(t, zc);
    fmpq_mpoly_clear(gy, S->ctx); fmpq_mpoly_clear(y, S->ctx);
    fmpz_mpoly_ctx_clear(zc);
}

static int write_poly(FILE *out, const char *name, const fmpq_mpoly_t f, const fmpq_mpoly_ctx_t ctx)
{
    const fmpz_mpoly_ctx_struct *z = ctx->zctx;
    slong n = fmpz_mpoly_length(f->zpoly, z);
    ulong e[6];
    fprintf(out, "static const unsigned char %s_exp[] = {", name);
    for (slong i = 0; i < n; i++)
    {
        fmpz_mpoly_get_term_exp_ui(e, f->zpoly, i, z);
        for (int v = 0; v < 6; v++)
        {
            if (e[v] > 255)
                return 0;
            fprintf(out, "%s%lu", (i || v) ? "," : "", e[v]);
        }
    }
    fprintf(out, "%s};\nstatic const int64_t %s_coeff[] = {", n ? "" : "0", name);
    for (slong i = 0; i < n; i++)
    {
        const fmpz *c = f->zpoly->coeffs + i;
        if (!fmpz_fits_si(c))
            return 0;
        fprintf(out, "%s%ld", i ? "," : "", fmpz_get_si(c));
    }
    char *content = fmpq_get_str(NULL, 10, f->content);
    fprintf(out, "%s};\n#define %s_DATA { %ld, %s_exp, %s_coeff, \"%s\" }\n", n ? "" : "0", name, n, name,
            name, content);
    flint_free(content);
    return 1;
}

int main(int argc, char **argv)
{
    poly_system_t S;
    slong ex[POLY_DATA_MAX_FACTORS], ey[POLY_DATA_MAX_FACTORS];
    char name[32];
    int ok = 1;
    if (argc != 2)
    {
        fprintf(stderr, "usage: gen_system OUTPUT.c\n");
        return 2;
    }
    FILE *out = fopen(argv[1], "w");
    if (out == NULL)
    {
        perror(argv[1]);
        return 1;
    }
    poly_system_init_symbolic(S);
    slong nf = S->den_factors->num;
    if (nf > POLY_DATA_MAX_FACTORS)
        ok = 0;
    else
        poly_system_den_exponents(ex, ey, S);
    fprintf(out, "/* Generated at build time by poly/gen/gen_system.c from the library's own\n"
                 "   derivation (poly_system_init_symbolic). Do not edit. */\n"
                 "#include \"poly_system_data.h\"\n\n");
    const fmpq_mpoly_struct *f[10] = { S->px, S->py, S->den, S->g, S->line, S->line_den,
                                       S->ux->num, S->ux->den, S->uy->num, S->uy->den };
    const char *names[10] = { "px", "py", "den", "g", "line", "line_den", "ux_num", "ux_den",
                              "uy_num", "uy_den" };
    for (int i = 0; ok && i < 10; i++)
        ok = write_poly(out, names[i], f[i], S->ctx);
    for (slong k = 0; ok && k < nf; k++)
    {
        snprintf(name, sizeof name, "factor%ld", k);
        ok = write_poly(out, name, S->den_factors->poly + k, S->ctx);
    }
    if (ok)
    {
        char *c = fmpq_get_str(NULL, 10, S->den_factors->constant);
        fprintf(out, "\nconst poly_system_data poly_system_embedded = {\n    1,\n   ");
        for (int i = 0; i < 10; i++)
            fprintf(out, " %s_DATA,", names[i]);
        fprintf(out, "\n    \"%s\", %ld,\n    {", c, nf);
        for (slong k = 0; k < nf; k++)
            fprintf(out, " factor%ld_DATA,", k);
        fprintf(out, " },\n    {");
        for (slong k = 0; k < nf; k++)
            fprintf(out, " %ld,", fmpz_get_si(S->den_factors->exp + k));
        fprintf(out, " },\n    {");
        for (slong k = 0; k < nf; k++)
            fprintf(out, " %ld,", ex[k]);
        fprintf(out, " },\n    {");
        for (slong k = 0; k < nf; k++)
            fprintf(out, " %ld,", ey[k]);
        fprintf(out, " },\n};\n");
        flint_free(c);
        write_strip_all(out, S);
    }
    poly_system_clear(S);
    flint_cleanup();
    if (fclose(out) != 0 || !ok)
    {
        fprintf(stderr, "gen_system: %s\n", ok ? "cannot write the output"
                : "a coefficient, exponent or factor count does not fit the data format");
        remove(argv[1]);
        return 1;
    }
    return 0;
}
