/* runner.c - main() of build/cftest: parses --tier/--filter, runs every suite, prints a line per
 * test with its time, and closes with "N passed, N failed". Exit 0 only when nothing failed. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include "runner.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static double now_seconds(void)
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

void cft_run(cft *t, const char *name, cft_tier tier, void (*fn)(cft *))
{
    double t0;
    if (tier > t->tier) return;
    if (t->filter && !strstr(name, t->filter)) return;
    t->current_failed = 0;
    t0 = now_seconds();
    fn(t);
    if (t->current_failed == 0) {
        t->passed++;
        printf("ok   %-48s %8.3f s\n", name, now_seconds() - t0);
    } else {
        t->failed++;
        printf("FAIL %-48s %8.3f s (%d failed checks)\n", name, now_seconds() - t0,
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
    puts("usage: cftest [--tier quick|full] [--filter SUBSTRING] [--list] [--fail-fast]\n"
         "Runs the clayfilm test suites from the repository root; ends with 'N passed, N failed'.");
}

int main(int argc, char **argv)
{
    cft t;
    int i;
    memset(&t, 0, sizeof t);
    t.tier = CFT_QUICK;
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--tier") && i + 1 < argc) {
            const char *v = argv[++i];
            if (!strcmp(v, "quick")) t.tier = CFT_QUICK;
            else if (!strcmp(v, "full")) t.tier = CFT_FULL;
            else { fprintf(stderr, "cftest: --tier takes quick or full, not '%s'\n", v); return 2; }
        } else if (!strcmp(argv[i], "--filter") && i + 1 < argc) {
            t.filter = argv[++i];
        } else if (!strcmp(argv[i], "--fail-fast")) {
            t.fail_fast = 1;
        } else if (!strcmp(argv[i], "--help")) {
            usage();
            return 0;
        } else {
            fprintf(stderr, "cftest: unknown argument '%s'\n", argv[i]);
            usage();
            return 2;
        }
    }
    suite_drying(&t);
    suite_verlet(&t);
    suite_convergence(&t);
    suite_reference(&t);
    suite_fracture(&t);
    suite_topology(&t);
    suite_engine(&t);
    suite_api(&t);
    suite_scene(&t);
    suite_cli(&t);
    suite_golden(&t);
    suite_sweep(&t);
    suite_solvers(&t);
    suite_readings(&t);
    suite_scale(&t);
    suite_checkpoint(&t);
    suite_figures(&t);
    suite_score(&t);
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
