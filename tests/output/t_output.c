/* output: the printed pair "mid +/- rad" of foilx_arb_get_strs encloses the
   whole ball, checked exactly (both decimals read as rationals) on random
   balls at 1..60 digits: tiny and zero radii, midpoints far below the radius
   (printed as 0), near powers of 10, zero, exact points; outfiles appear only
   on commit and leave nothing on abort; JSON strings are escaped. */
#include <string.h>
#include <unistd.h>
#include <errno.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include "harness.h"
#include "output.h"

static void t_outfile_special(void);
static void t_outfile_group(void);
#include <flint/fmpq.h>
#include "harness.h"
#include "output.h"

/* s = n 10^e as an exact rational; 0 if s is not a decimal. */
static int decimal_to_fmpq(fmpq_t q, const char *s)
{
    char *digits = flint_malloc(strlen(s) + 1);
    const char *p = s;
    size_t k = 0;
    long frac = 0, e = 0;
    int neg = 0, dot = 0, ok = 1;
    fmpz_t t;
    if (*p == '-')
    {
        neg = 1;
        p++;
    }
    for (; *p && *p != 'e'; p++)
        if (*p == '.' && !dot)
            dot = 1;
        else if (*p >= '0' && *p <= '9')
        {
            digits[k++] = *p;
            frac += dot;
        }
        else
            ok = 0;
    digits[k] = '\0';
    if (*p == 'e')
    {
        char *end;
        e = strtol(p + 1, &end, 10);
        if (end == p + 1 || *end)
            ok = 0;
    }
    fmpz_init(t);
    if (!ok || k == 0 || fmpz_set_str(fmpq_numref(q), digits, 10))
        ok = 0;
    else
    {
        e -= frac;
        fmpz_one(fmpq_denref(q));
        fmpz_ui_pow_ui(t, 10, (ulong) (e < 0 ? -e : e));
        if (e >= 0)
            fmpz_mul(fmpq_numref(q), fmpq_numref(q), t);
        else
            fmpz_set(fmpq_denref(q), t);
        fmpq_canonicalise(q);
        if (neg)
            fmpq_neg(q, q);
    }
    fmpz_clear(t);
    flint_free(digits);
    return ok;
}

/* [m - r, m + r] (exact) contains the ball x: m - r <= mid - rad and mid + rad <= m + r. */
static int pair_encloses(const fmpq_t m, const fmpq_t r, const arb_t x)
{
    fmpq_t a, b, lo, hi;
    int ok;
    fmpq_init(a); fmpq_init(b); fmpq_init(lo); fmpq_init(hi);
    arf_get_fmpq(a, arb_midref(x));
    arf_t t;
    arf_init(t);
    arf_set_mag(t, arb_radref(x));
    arf_get_fmpq(b, t);
    arf_clear(t);
    fmpq_sub(lo, m, r);
    fmpq_add(hi, m, r);
    fmpq_sub(a, a, b);           /* lower end of x */
    ok = fmpq_cmp(lo, a) <= 0;
    fmpq_add(a, a, b);
    fmpq_add(a, a, b);           /* upper end of x */
    ok = ok && fmpq_cmp(a, hi) <= 0;
    fmpq_clear(a); fmpq_clear(b); fmpq_clear(lo); fmpq_clear(hi);
    return ok;
}

/* One random ball of the kinds that matter. */
static void random_ball(arb_t x, flint_rand_t st, slong digits)
{
    switch (n_randint(st, 8))
    {
        case 0:  /* anything */
            arb_randtest(x, st, 200, 10);
            break;
        case 1:  /* tiny midpoint, wide radius (printed as 0) */
            arb_randtest(x, st, 200, 10);
            arf_mul_2exp_si(arb_midref(x), arb_midref(x), -(slong) n_randint(st, 100));
            break;
        case 2:  /* radius far below the digits (the case of issue 9) */
            arb_randtest(x, st, 300, 6);
            mag_mul_2exp_si(arb_radref(x), arb_radref(x), -(slong) (digits * 3.33) - 30 - (slong) n_randint(st, 200));
            break;
        case 3:  /* exact point */
            arb_randtest_exact(x, st, 1 + n_randint(st, 300), 8);
            break;
        case 4:  /* zero midpoint */
            arf_zero(arb_midref(x));
            mag_randtest(arb_radref(x), st, 10);
            break;
        case 5:  /* near a power of 10: 10^k (1 +- eps), eps tiny */
        {
            arb_t t;
            arb_init(t);
            arb_ui_pow_ui(x, 10, n_randint(st, 40), 400);
            if (n_randint(st, 2))
                arb_inv(x, x, 400);
            arb_randtest(t, st, 100, 4);
            arb_mul_2exp_si(t, t, -(slong) n_randint(st, 250));
            arb_add_ui(t, t, 1, 400);
            arb_mul(x, x, t, 400);
            if (n_randint(st, 2))
                arb_neg(x, x);
            if (n_randint(st, 2))
                mag_zero(arb_radref(x));
            else
                mag_mul_2exp_si(arb_radref(x), arb_radref(x), -(slong) n_randint(st, 200));
            arb_clear(t);
            break;
        }
        case 6:  /* exact decimal with few digits (printed exactly: radius 0) */
        {
            fmpz_t n;
            fmpz_init(n);
            fmpz_randtest(n, st, 20);
            arb_set_fmpz(x, n);
            arb_mul_2exp_si(x, x, -(slong) n_randint(st, 10));
            fmpz_clear(n);
            break;
        }
        default:  /* a value of the size foilx prints, radius near the digits */
            arb_randtest(x, st, 200, 3);
            mag_set_ui_2exp_si(arb_radref(x), 1 + n_randint(st, 1000),
                               -(slong) (digits * 3.33) - (slong) n_randint(st, 20) + 5);
            break;
    }
}

int main(void)
{
    flint_rand_t st;
    flint_randinit(st);
    fmpq_t qm, qr;
    fmpq_init(qm); fmpq_init(qr);
    for (long iter = 0; iter < TEST_ITERS(20000); iter++)
    {
        arb_t x;
        slong digits = iter % 5 == 0 ? 1 + n_randint(st, 60) : 1 + n_randint(st, 20);
        arb_init(x);
        random_ball(x, st, digits);
        char *m, *r;
        int finite = foilx_arb_get_strs(&m, &r, x, digits);
        if (!arb_is_finite(x))
            TEST_CHECK(!finite && !strcmp(r, "inf"), "'%s +/- %s' for a non-finite ball", m, r);
        else if (!strcmp(r, "inf"))
            TEST_CHECK(0, "finite ball printed with radius inf: %s (digits %ld)", m, (long) digits);
        else
        {
            int okm = decimal_to_fmpq(qm, m), okr = decimal_to_fmpq(qr, r);
            TEST_CHECK(okm && okr, "unparsable '%s +/- %s'", m, r);
            if (okm && okr && !pair_encloses(qm, qr, x))
            {
                char *xs = arb_get_str(x, 80, 0);
                TEST_CHECK(0, "'%s +/- %s' (digits %ld) does not enclose the ball %s (mid ", m, r, (long) digits, xs);
                arf_fprint(stderr, arb_midref(x));
                fprintf(stderr, ", rad ");
                arf_t rr;
                arf_init(rr);
                arf_set_mag(rr, arb_radref(x));
                arf_fprint(stderr, rr);
                arf_clear(rr);
                fprintf(stderr, ")\n");
                flint_free(xs);
            }
            /* the radius is the short d.dd e+-XX of %.2e */
            TEST_CHECK(strlen(r) >= 8 && r[1] == '.' && r[4] == 'e', "radius '%s' not in d.dd e+-XX form", r);
            /* not wasteful: below 1.02 (rad + 6 |mid| 10^-digits), the midpoint's
               rounding being at most 5 |mid| 10^-digits */
            if (okm && okr && strcmp(m, "0"))
            {
                fmpq_t qb, t;
                fmpz_t p10;
                arf_t rr;
                fmpq_init(qb); fmpq_init(t);
                fmpz_init(p10);
                arf_init(rr);
                arf_get_fmpq(t, arb_midref(x));
                fmpq_abs(t, t);
                fmpq_mul_ui(t, t, 6);
                fmpz_ui_pow_ui(p10, 10, digits);
                fmpq_div_fmpz(t, t, p10);
                arf_set_mag(rr, arb_radref(x));
                arf_get_fmpq(qb, rr);
                fmpq_add(qb, qb, t);
                fmpq_mul_ui(qb, qb, 51);
                fmpz_set_ui(p10, 50);
                fmpq_div_fmpz(qb, qb, p10);
                TEST_CHECK(fmpq_cmp(qr, qb) <= 0, "radius '%s' for '%s' (digits %ld) is wasteful", r, m, (long) digits);
                fmpq_clear(qb); fmpq_clear(t);
                fmpz_clear(p10);
                arf_clear(rr);
            }
            /* exact and printed exactly: radius 0 */
            if (arb_is_exact(x) && okm && strcmp(m, "0"))
            {
                fmpq_t a;
                fmpq_init(a);
                arf_get_fmpq(a, arb_midref(x));
                if (fmpq_equal(a, qm))
                    TEST_CHECK(!strcmp(r, "0.00e+00"), "exact '%s' printed with radius %s", m, r);
                fmpq_clear(a);
            }
        }
        /* the single strings are the pair's */
        char *m1 = foilx_arb_mid_str(x, digits), *r1 = foilx_arb_rad_str(x, digits);
        TEST_CHECK(!strcmp(m1, m) && !strcmp(r1, r), "'%s +/- %s' vs '%s +/- %s'", m1, r1, m, r);
        flint_free(m1); flint_free(r1);
        flint_free(m);
        flint_free(r);
        arb_clear(x);
    }
    {
        /* the two reproductions of issue 9, in miniature: 40 digits of a ball of radius 2e-50 */
        arb_t x;
        char *m, *r;
        arb_init(x);
        arb_set_str(x, "0.79648596367058896863573925606730381076430832213762867266544242222474412748686520 +/- 2e-60", 300);
        foilx_arb_get_strs(&m, &r, x, 40);
        TEST_CHECK(!strcmp(m, "0.7964859636705889686357392560673038107643"), "midpoint %s", m);
        TEST_CHECK(decimal_to_fmpq(qm, m) && decimal_to_fmpq(qr, r) && pair_encloses(qm, qr, x), "%s +/- %s", m, r);
        flint_free(m); flint_free(r);
        arb_set_str(x, "-0.18738384934051704 +/- 1.3e-25", 300);
        foilx_arb_get_strs(&m, &r, x, 15);
        TEST_CHECK(!strcmp(m, "-0.187383849340517"), "midpoint %s", m);
        TEST_CHECK(decimal_to_fmpq(qm, m) && decimal_to_fmpq(qr, r) && pair_encloses(qm, qr, x), "%s +/- %s", m, r);
        flint_free(m); flint_free(r);
        /* exact zero and exact short decimals */
        arb_zero(x);
        foilx_arb_get_strs(&m, &r, x, 15);
        TEST_CHECK(!strcmp(m, "0") && !strcmp(r, "0.00e+00"), "%s +/- %s", m, r);
        flint_free(m); flint_free(r);
        arb_set_d(x, -2.5);
        foilx_arb_get_strs(&m, &r, x, 12);
        TEST_CHECK(!strcmp(r, "0.00e+00"), "-2.5 printed %s +/- %s", m, r);
        flint_free(m); flint_free(r);
        arb_indeterminate(x);
        TEST_CHECK(foilx_arb_get_strs(NULL, &r, x, 15) == 0 && !strcmp(r, "inf"), "nan radius %s", r);
        flint_free(r);
        arb_clear(x);
    }
    fmpq_clear(qm); fmpq_clear(qr);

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
    t_outfile_special();
    t_outfile_group();
    flint_randclear(st);
    return foilx_test_finish("t_output");
}

/* Outfiles onto what is not a new or regular file: a symlink's target is
   written and the link kept, a FIFO is written in place, a directory and a
   dangling symlink are refused; a 250-character name works (short temporary
   names); a write that fails (a full device) fails the commit. */
static void t_outfile_special(void)
{
    char dir[] = "/tmp/foilx_t_output_XXXXXX", a[512], b[512];
    struct stat sb;
    TEST_CHECK(mkdtemp(dir) != NULL, "mkdtemp");
    snprintf(a, sizeof a, "%s/target.txt", dir);
    snprintf(b, sizeof b, "%s/link.txt", dir);
    TEST_CHECK(symlink("target.txt", b) == 0, "symlink");
    {
        foilx_outfile_t o;
        FILE *fp = foilx_outfile_open(o, b);
        TEST_CHECK(fp == NULL, "a dangling symlink accepted (it would be replaced)");
        if (fp != NULL)
            foilx_outfile_abort(o);
    }
    FILE *t = fopen(a, "w");
    fputs("old\n", t);
    fclose(t);
    {
        foilx_outfile_t o;
        FILE *fp = foilx_outfile_open(o, b);
        TEST_CHECK(fp != NULL, "open through a symlink");
        if (fp != NULL)
        {
            fputs("new\n", fp);
            TEST_CHECK(foilx_outfile_commit(o) == 0, "commit through a symlink");
        }
        TEST_CHECK(lstat(b, &sb) == 0 && S_ISLNK(sb.st_mode), "the symlink was replaced");
        char line[16] = "";
        t = fopen(a, "r");
        TEST_CHECK(t != NULL && fgets(line, sizeof line, t) != NULL && !strcmp(line, "new\n"), "target not written");
        if (t) fclose(t);
        TEST_CHECK(foilx_path_same(a, b), "a symlink and its target are the same file");
    }
    unlink(b);
    unlink(a);
    {
        foilx_outfile_t o;
        TEST_CHECK(foilx_outfile_open(o, dir) == NULL && errno == EISDIR, "a directory accepted");
        TEST_CHECK(foilx_outfile_open(o, "") == NULL, "an empty path accepted");
        TEST_CHECK(foilx_outfile_probe("") != 0 && foilx_outfile_probe(dir) != 0, "probe accepts bad paths");
    }
    {
        char name[300];
        foilx_outfile_t o;
        memset(name, 'n', 246);
        strcpy(name + 246, ".txt");
        snprintf(a, sizeof a, "%s/%s", dir, name);
        FILE *fp = foilx_outfile_open(o, a);
        TEST_CHECK(fp != NULL, "a 250-character name refused");
        if (fp != NULL)
            TEST_CHECK(foilx_outfile_commit(o) == 0 && access(a, F_OK) == 0, "long name commit");
        unlink(a);
    }
    {
        /* A private /dev/full: every write fails with ENOSPC. */
        snprintf(a, sizeof a, "%s/full", dir);
        if (mknod(a, S_IFCHR | 0600, makedev(1, 7)) == 0)
        {
            foilx_outfile_t o;
            FILE *fp = foilx_outfile_open(o, a);
            TEST_CHECK(fp != NULL, "open a device");
            if (fp != NULL)
            {
                fputs("x\n", fp);
                TEST_CHECK(foilx_outfile_commit(o) != 0, "a failed write committed as a success");
            }
            TEST_CHECK(stat(a, &sb) == 0 && S_ISCHR(sb.st_mode), "the device was replaced");
            unlink(a);
        }
    }
    {
        /* A FIFO with a reader (a child): written in place. */
        snprintf(a, sizeof a, "%s/fifo", dir);
        TEST_CHECK(mkfifo(a, 0600) == 0, "mkfifo");
        pid_t pid = fork();
        if (pid == 0)
        {
            char buf[64];
            int fd = open(a, O_RDONLY);
            ssize_t n = fd >= 0 ? read(fd, buf, sizeof buf) : -1;
            _exit(n == 6 && !memcmp(buf, "hello\n", 6) ? 0 : 1);
        }
        foilx_outfile_t o;
        FILE *fp = foilx_outfile_open(o, a);
        TEST_CHECK(fp != NULL, "open a FIFO");
        if (fp != NULL)
        {
            fputs("hello\n", fp);
            TEST_CHECK(foilx_outfile_commit(o) == 0, "commit to a FIFO");
        }
        int status = 1;
        waitpid(pid, &status, 0);
        TEST_CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0, "the FIFO's reader did not get the data");
        TEST_CHECK(stat(a, &sb) == 0 && S_ISFIFO(sb.st_mode), "the FIFO was replaced");
        unlink(a);
    }
    TEST_CHECK(rmdir(dir) == 0, "files left in %s", dir);
}

/* A group lands whole or not at all. */
static void t_outfile_group(void)
{
    char dir[] = "/tmp/foilx_t_output_XXXXXX", a[128], b[128];
    TEST_CHECK(mkdtemp(dir) != NULL, "mkdtemp");
    snprintf(a, sizeof a, "%s/a.png", dir);
    snprintf(b, sizeof b, "%s/a.csv", dir);
    for (int commit = 0; commit <= 1; commit++)
    {
        foilx_outfile_t oa, ob;
        FILE *fa = foilx_outfile_open(oa, a), *fb = foilx_outfile_open(ob, b);
        TEST_CHECK(fa != NULL && fb != NULL, "open");
        fputs("a", fa);
        fputs("b", fb);
        foilx_outfile_group_begin();
        TEST_CHECK(foilx_outfile_commit(oa) == 0 && foilx_outfile_commit(ob) == 0, "commit in a group");
        TEST_CHECK(access(a, F_OK) != 0 && access(b, F_OK) != 0, "a file landed before the group ended");
        TEST_CHECK(foilx_outfile_group_end(commit) == 0, "group end");
        TEST_CHECK((access(a, F_OK) == 0) == commit && (access(b, F_OK) == 0) == commit,
                   "group end(%d): files present %d %d", commit, access(a, F_OK) == 0, access(b, F_OK) == 0);
    }
    unlink(a);
    unlink(b);
    TEST_CHECK(rmdir(dir) == 0, "files left in %s", dir);
}
