/* Shared pieces of the fuzz harnesses: escaped printing of an input, and
   the replay driver used when libFuzzer is not linked: the seed corpus
   (files named on the command line) and then seeded random mutations of it
   (byte flips, insertions, deletions, splices; fixed seed, count scaled by
   FOILX_TEST_MULTIPLIER). */
#ifndef FOILX_FUZZ_COMMON_H
#define FOILX_FUZZ_COMMON_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <flint/flint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static inline void foilx_fuzz_print_escaped(FILE *fp, const char *s)
{
    fputc('"', fp);
    for (const unsigned char *p = (const unsigned char *) s; *p; p++)
        if (*p == '"' || *p == '\\') fprintf(fp, "\\%c", *p);
        else if (*p < 32 || *p > 126) fprintf(fp, "\\x%02x", *p);
        else fputc(*p, fp);
    fputc('"', fp);
}

#ifndef FOILX_LIBFUZZER
typedef struct { unsigned char *d; size_t n; } foilx_fuzz_input;

static uint64_t foilx_fuzz_rng = 0x9E3779B97F4A7C15ull;
static inline uint64_t foilx_fuzz_next(void)
{
    foilx_fuzz_rng ^= foilx_fuzz_rng << 13;
    foilx_fuzz_rng ^= foilx_fuzz_rng >> 7;
    foilx_fuzz_rng ^= foilx_fuzz_rng << 17;
    return foilx_fuzz_rng;
}

static inline int foilx_fuzz_replay_main(const char *name, int argc, char **argv, long mutations)
{
    const char *m = getenv("FOILX_TEST_MULTIPLIER");
    long mult = m ? atol(m) : 1;
    if (mult < 1) mult = 1;
    foilx_fuzz_input *corpus = calloc((size_t) argc + 1, sizeof *corpus);
    int nc = 0;
    for (int i = 1; i < argc; i++)
    {
        FILE *fp = fopen(argv[i], "rb");
        if (fp == NULL) { fprintf(stderr, "%s: cannot read %s\n", name, argv[i]); return 1; }
        unsigned char buf[8192];
        size_t n = fread(buf, 1, sizeof buf, fp);
        fclose(fp);
        corpus[nc].d = malloc(n + 1);
        memcpy(corpus[nc].d, buf, n);
        corpus[nc].n = n;
        LLVMFuzzerTestOneInput(corpus[nc].d, n);
        nc++;
    }
    if (nc == 0)
    {
        corpus[0].d = calloc(1, 1);
        nc = 1;
    }
    unsigned char *buf = malloc(8192);
    long total = mutations * mult;
    for (long it = 0; it < total; it++)
    {
        const foilx_fuzz_input *in = corpus + foilx_fuzz_next() % (uint64_t) nc;
        size_t n = in->n;
        memcpy(buf, in->d, n);
        int edits = 1 + (int) (foilx_fuzz_next() % 4);
        for (int e = 0; e < edits; e++)
        {
            uint64_t r = foilx_fuzz_next();
            size_t pos = n ? (size_t) (r >> 8) % n : 0;
            static const char alphabet[] = "0123456789+-./eE 0x\n\t9e9999/0inf";
            unsigned char c = (r & 1) ? (unsigned char) alphabet[(r >> 40) % (sizeof alphabet - 1)]
                                      : (unsigned char) (r >> 32);
            switch (r % 5)
            {
                case 0: if (n) buf[pos] = c; break;                                   /* replace */
                case 1: if (n < 8000) { memmove(buf + pos + 1, buf + pos, n - pos); buf[pos] = c; n++; } break;
                case 2: if (n) { memmove(buf + pos, buf + pos + 1, n - pos - 1); n--; } break;
                case 3: if (n && n < 4000) { size_t k = FLINT_MIN(n - pos, 4000 - n);    /* duplicate */
                            memmove(buf + pos + k, buf + pos, n - pos); n += k; } break;
                default: { const foilx_fuzz_input *o = corpus + (r >> 16) % (uint64_t) nc;   /* splice */
                            size_t k = FLINT_MIN(o->n, 8000 - pos); memcpy(buf + pos, o->d, k);
                            n = pos + k; } break;
            }
        }
        LLVMFuzzerTestOneInput(buf, n);
    }
    printf("%s: PASS (%d corpus inputs, %ld mutations)\n", name, argc - 1, total);
    for (int i = 0; i < nc; i++) free(corpus[i].d);
    free(corpus); free(buf);
    flint_cleanup();
    return 0;
}
#endif

#endif
