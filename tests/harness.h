/* Shared test scaffolding: a fixed-seed generator, the iteration multiplier
   FOILX_TEST_MULTIPLIER (default 1), and failure reporting that prints the
   inputs. Tests are programs: exit 0 on pass, 1 on failure. */
#ifndef FOILX_TEST_HARNESS_H
#define FOILX_TEST_HARNESS_H

#include <stdio.h>
#include <stdlib.h>
#include <flint/flint.h>

static inline long foilx_test_multiplier(void)
{
    const char *s = getenv("FOILX_TEST_MULTIPLIER");
    long m = s ? atol(s) : 1;
    return m > 0 ? m : 1;
}

#define TEST_ITERS(n) ((n) * foilx_test_multiplier())

static int foilx_test_failures = 0;

#define TEST_CHECK(cond, ...)                                                   \
    do {                                                                        \
        if (!(cond)) {                                                          \
            foilx_test_failures++;                                              \
            fprintf(stderr, "FAIL %s:%d: %s\n  ", __FILE__, __LINE__, #cond);    \
            fprintf(stderr, __VA_ARGS__);                                       \
            fputc('\n', stderr);                                                \
        }                                                                       \
    } while (0)

static inline int foilx_test_finish(const char *name)
{
    flint_cleanup();
    if (foilx_test_failures)
    {
        printf("%s: FAIL (%d checks failed)\n", name, foilx_test_failures);
        return 1;
    }
    printf("%s: PASS\n", name);
    return 0;
}

#endif
