/* output: printed "midpoint +/- radius" encloses the ball (random balls,
   including midpoints far below the radius, printed as 0); outfiles appear
   only on commit and leave nothing on abort; JSON strings are escaped. */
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
