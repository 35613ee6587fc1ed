/* runner.c - main() of build/cftest: parses --tier/--filter/--test/--list, runs every suite of
 * CFT_SUITES, prints a line per test with its time, and closes with "N passed, N failed". Exit 0
 * only when nothing failed. It also holds the naming rule of tests (runner.h, cft_run). */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include "runner.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define CFT_SUITE_ROW(name) {#name, suite_##name},
const cft_suite cft_suites[] = {CFT_SUITES(CFT_SUITE_ROW)};
#undef CFT_SUITE_ROW
const int cft_suite_count = (int)(sizeof cft_suites / sizeof cft_suites[0]);

/* Tests the naming rule lets through although they break it: each is a rename that the owner of
 * its file still has to make (docs/verification.md, "The runner"). Empty this table; never add
 * to it. */
static const struct {
    const char *file, *name;
} misnamed_for_now[] = {
    {"check_sweep.c", "svg/final_state"},
};

double cft_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void cft_fail(cft *t, const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    t->current_failed++;
    if (t->current_failed > 20) return; /* one broken invariant can fire thousands of times */
    fprintf(stdout, "    %s:%d: ", file, line);
    va_start(ap, fmt);
    vfprintf(stdout, fmt, ap);
    va_end(ap);
    fputc('\n', stdout);
}

int cft_misnamed(const char *file, const char *suite, const char *name, char *why, size_t n)
{
    const char *base = strrchr(file, '/');
    size_t len, i;
    base = base ? base + 1 : file;
    for (i = 0; i < sizeof misnamed_for_now / sizeof misnamed_for_now[0]; i++)
        if (!strcmp(base, misnamed_for_now[i].file) && !strcmp(name, misnamed_for_now[i].name))
            return 0;
    len = strlen(base);
    if (strncmp(base, "check_", 6) || len < 9 || strcmp(base + len - 2, ".c")) {
        snprintf(why, n, "registered in %s, not in a verify/check_SUITE.c", file);
        return 1;
    }
    len -= 8; /* the suite's name: base without "check_" and ".c" */
    if (suite && (strlen(suite) != len || strncmp(suite, base + 6, len))) {
        snprintf(why, n, "suite_%s registers tests in %s: a suite lives in check_%s.c", suite,
                 file, suite);
        return 1;
    }
    if (strncmp(name, base + 6, len) || name[len] != '/' || name[len + 1] == '\0') {
        snprintf(why, n, "registered in %s, so its name must be %.*s/NAME", file, (int)len,
                 base + 6);
        return 1;
    }
    return 0;
}

void cft_run_in(cft *t, const char *file, const char *name, cft_tier tier, void (*fn)(cft *))
{
    char why[512];
    double t0;
    if (cft_misnamed(file, t->suite, name, why, sizeof why)) { /* whatever the tier and filter */
        t->failed++;
        printf("FAIL %-48s misnamed: %s\n", name, why);
        return;
    }
    if (tier > t->tier) return;
    if (t->filter && !strstr(name, t->filter)) return;
    if (t->exact && strcmp(name, t->exact)) return;
    if (t->list) {
        printf("%-5s %s\n", tier == CFT_QUICK ? "quick" : "full", name);
        return;
    }
    t->current_failed = 0;
    t0 = cft_now();
    fn(t);
    if (t->current_failed == 0) {
        t->passed++;
        printf("ok   %-48s %8.3f s\n", name, cft_now() - t0);
    } else {
        t->failed++;
        printf("FAIL %-48s %8.3f s (%d failed checks)\n", name, cft_now() - t0,
               t->current_failed);
        if (t->fail_fast) {
            printf("%d passed, %d failed (stopped at the first failure)\n", t->passed, t->failed);
            exit(1);
        }
    }
    fflush(stdout);
}

const char *cft_clayfilm(void)
{
    const char *env = getenv("CFT_CLAYFILM");
    static char cli_path[4096];
    char self[4096];
    ssize_t n;
    if (env && env[0]) return env;
    if (cli_path[0]) return cli_path;
    n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n > 0) {
        char *slash;
        self[n] = '\0';
        slash = strrchr(self, '/');
        if (slash && (size_t)(slash - self) + sizeof "/clayfilm" < sizeof cli_path) {
            *slash = '\0';
            if (snprintf(cli_path, sizeof cli_path, "%s/clayfilm", self) < (int)sizeof cli_path &&
                access(cli_path, X_OK) == 0)
                return cli_path;
        }
    }
    snprintf(cli_path, sizeof cli_path, "build/clayfilm");
    return cli_path;
}

static void usage(void)
{
    puts("usage: cftest [--tier quick|full] [--filter SUBSTRING] [--test NAME] [--list] [--fail-fast]\n"
         "Runs the clayfilm test suites from the repository root; ends with 'N passed, N failed'.\n"
         "--test runs only the test of exactly that name (a name can be a part of another).\n"
         "--list prints TIER NAME for each test (of every tier unless --tier is given) and runs\n"
         "none. --fail-fast stops at the first failed test.\n"
         "CFT_VERBOSE=1 in the environment makes tests print the figures they check.");
}

int main(int argc, char **argv)
{
    cft t;
    const char *verbose = getenv("CFT_VERBOSE");
    int i, tier_given = 0;
    memset(&t, 0, sizeof t);
    t.tier = CFT_QUICK;
    t.verbose = verbose && verbose[0];
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--tier") && i + 1 < argc) {
            const char *v = argv[++i];
            tier_given = 1;
            if (!strcmp(v, "quick")) t.tier = CFT_QUICK;
            else if (!strcmp(v, "full")) t.tier = CFT_FULL;
            else { fprintf(stderr, "cftest: --tier takes quick or full, not '%s'\n", v); return 2; }
        } else if (!strcmp(argv[i], "--filter") && i + 1 < argc) {
            t.filter = argv[++i];
        } else if (!strcmp(argv[i], "--test") && i + 1 < argc) {
            t.exact = argv[++i];
        } else if (!strcmp(argv[i], "--fail-fast")) {
            t.fail_fast = 1;
        } else if (!strcmp(argv[i], "--list")) {
            t.list = 1;
        } else if (!strcmp(argv[i], "--help")) {
            usage();
            return 0;
        } else {
            fprintf(stderr, "cftest: unknown argument '%s'\n", argv[i]);
            usage();
            return 2;
        }
    }
    if (t.list && !tier_given) t.tier = CFT_FULL; /* --list alone lists every tier */
    for (i = 0; i < cft_suite_count; i++) {
        t.suite = cft_suites[i].name;
        cft_suites[i].run(&t);
    }
    t.suite = NULL;
    if (t.list) return t.failed == 0 ? 0 : 1;
    printf("%d passed, %d failed\n", t.passed, t.failed);
    return t.failed == 0 && t.passed > 0 ? 0 : 1;
}

cf_sim *cft_sim_open(cft_sim *w, const cf_scene *s)
{
    size_t n = 0;
    w->sim = NULL;
    w->mem = NULL;
    if (cf_workspace_bytes(s, &n) != CF_OK) return NULL;
    w->mem = malloc(n);
    if (!w->mem) return NULL;
    if (cf_init(s, w->mem, n, &w->sim) != CF_OK) cft_sim_close(w);
    return w->sim;
}

void cft_sim_close(cft_sim *w)
{
    free(w->mem);
    w->mem = NULL;
    w->sim = NULL;
}
