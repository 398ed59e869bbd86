/* Build-time generator (CMake, add_custom_command): derives the symbolic
   system with the library's own code (poly_system_init_symbolic) and writes
   it as C data (poly_system_data.h) to the file named by argv[1]. Linked with
   no_embedded.c, so the library code it runs derives everything. */
#include <stdio.h>
#include <stdlib.h>
#include <stdint.h>
#include <flint/fmpq.h>
#include "poly_system_data.h"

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
