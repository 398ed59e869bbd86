/* output: printed "midpoint +/- radius" encloses the ball (random balls,
   including midpoints far below the radius, printed as 0); outfiles appear
   only on commit and leave nothing on abort; JSON strings are escaped. */
#include <string.h>
#include <unistd.h>
#include <sys/stat.h>
#include "harness.h"
#include "output.h"

int main(void)
{
    flint_rand_t st;
    flint_randinit(st);
    for (long iter = 0; iter < TEST_ITERS(2000); iter++)
    {
        arb_t x, y;
        char buf[256];
        slong digits = 1 + n_randint(st, 30);
        arb_init(x); arb_init(y);
        arb_randtest(x, st, 200, 12);
        if (n_randint(st, 3) == 0)   /* tiny midpoint, wide radius */
            arb_mul_2exp_si(x, x, -(slong) n_randint(st, 100));
        if (arb_is_finite(x))
        {
            char *m = foilx_arb_mid_str(x, digits), *r = foilx_arb_rad_str(x);
            snprintf(buf, sizeof buf, "%s +/- %s", m, r);
            /* The midpoint string is rounded to digits: allow that rounding. */
            TEST_CHECK(arb_set_str(y, buf, 256) == 0, "unparsable '%s'", buf);
            if (!arf_is_zero(arb_midref(x)))
                arb_add_error_2exp_si(y, arf_abs_bound_lt_2exp_si(arb_midref(x)) - (slong) (digits * 3.32) + 4);
            TEST_CHECK(arb_contains(y, x), "'%s' (digits %ld) does not enclose the ball", buf, (long) digits);
            if (!strcmp(m, "0"))
            {
                /* printed as 0: 0 +/- r must enclose the ball without any allowance */
                snprintf(buf, sizeof buf, "0 +/- %s", r);
                arb_set_str(y, buf, 256);
                TEST_CHECK(arb_contains(y, x), "'%s' does not enclose the ball", buf);
            }
            flint_free(m);
            flint_free(r);
        }
        arb_clear(x); arb_clear(y);
    }

    char dir[] = "/tmp/foilx_t_output_XXXXXX", path[128];
    TEST_CHECK(mkdtemp(dir) != NULL, "mkdtemp");
    snprintf(path, sizeof path, "%s/a.txt", dir);
    {
        foilx_outfile_t o;
        FILE *fp = foilx_outfile_open(o, path);
        TEST_CHECK(fp != NULL, "open");
        fputs("hello\n", fp);
        TEST_CHECK(access(path, F_OK) != 0, "target exists before commit");
        TEST_CHECK(foilx_outfile_commit(o) == 0 && access(path, F_OK) == 0, "commit");
        unlink(path);
    }
    {
        foilx_outfile_t o;
        FILE *fp = foilx_outfile_open(o, path);
        fputs("half", fp);
        foilx_outfile_abort(o);
        TEST_CHECK(access(path, F_OK) != 0, "abort left the target");
    }
    TEST_CHECK(rmdir(dir) == 0, "abort left a temporary file in %s", dir);
    {
        foilx_outfile_t o;
        snprintf(path, sizeof path, "/nonexistent-dir-foilx/x.txt");
        TEST_CHECK(foilx_outfile_open(o, path) == NULL, "unwritable path accepted");
    }
    {
        char *b = NULL;
        size_t n = 0;
        FILE *fp = open_memstream(&b, &n);
        foilx_json_string(fp, "a\"b\\c\nd\x01");
        fclose(fp);
        TEST_CHECK(!strcmp(b, "\"a\\\"b\\\\c\\nd\\u0001\""), "json escaping: %s", b);
        free(b);
    }
    {
        char p2[] = "/tmp/foilx_t_output_XXXXXX", sub[160];
        TEST_CHECK(mkdtemp(p2) != NULL, "mkdtemp");
        snprintf(sub, sizeof sub, "%s/x/y/z", p2);
        TEST_CHECK(foilx_mkdir_p(sub) == 0, "mkdir -p %s", sub);
        snprintf(sub, sizeof sub, "rm -rf %s", p2);
        TEST_CHECK(system(sub) == 0, "cleanup");
    }
    flint_randclear(st);
    return foilx_test_finish("t_output");
}
