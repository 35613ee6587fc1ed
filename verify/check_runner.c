/* check_runner.c - suite "runner": the runner's own rules. A test registered in
 * verify/check_X.c must be named X/... (cft_run refuses one that is not, runner.h): the rule is
 * checked here on planted names, and every verify/check_*.c must be a suite of CFT_SUITES (a file
 * left out of the table would never run) and every suite a file. */
#define _POSIX_C_SOURCE 200809L /* opendir */
#include <dirent.h>
#include <string.h>

#include "runner.h"

static void test_names_follow_files(cft *t)
{
    static const struct {
        const char *file, *suite, *name;
        int misnamed;
    } cases[] = {
        {"verify/check_flow.c", "flow", "flow/rejects", 0},
        {"check_flow.c", NULL, "flow/rejects", 0},
        {"/abs/path/verify/check_cg.c", "cg", "cg/a", 0},
        {"verify/check_flow.c", "flow", "fire/rejects", 1}, /* another suite's name */
        {"verify/check_flow.c", "flow", "solvers/flow_rejects", 1},
        {"verify/check_flow.c", "flow", "flowx/rejects", 1}, /* the suite's name, no slash */
        {"verify/check_flow.c", "flow", "flow", 1},
        {"verify/check_flow.c", "flow", "flow/", 1}, /* no name after the suite */
        {"verify/check_flow.c", "fire", "fire/rejects", 1}, /* suite_fire in check_flow.c */
        {"verify/check_flow.c", "flo", "flo/rejects", 1},
        {"verify/util.c", NULL, "util/x", 1}, /* not a check file */
        {"verify/check_.c", NULL, "/x", 1},
        {"verify/check_sweep.c", "sweep", "svg/final_state", 0}, /* the one exception */
        {"verify/check_score.c", "score", "svg/final_state", 1},
    };
    char why[512];
    size_t i;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const int got = cft_misnamed(cases[i].file, cases[i].suite, cases[i].name, why, sizeof why);
        CFT_CHECK(t, got == cases[i].misnamed, "%s in %s (suite %s): misnamed %d, want %d (%s)",
                  cases[i].name, cases[i].file, cases[i].suite ? cases[i].suite : "-", got,
                  cases[i].misnamed, got ? why : "");
    }
    CFT_CHECK(t, cft_misnamed("verify/check_flow.c", "flow", "fire/x", why, sizeof why) &&
                     strstr(why, "flow/NAME"),
              "the reason does not name the rule: '%s'", why);
}

static void test_every_file_a_suite(cft *t)
{
    char seen[64];
    DIR *d = opendir("verify");
    struct dirent *e;
    int i, files = 0;
    CFT_REQUIRE(t, d != NULL, "cannot list verify/ (run from the repository root)");
    CFT_REQUIRE(t, cft_suite_count <= (int)sizeof seen, "%d suites", cft_suite_count);
    memset(seen, 0, sizeof seen);
    while ((e = readdir(d)) != NULL) {
        const size_t n = strlen(e->d_name);
        if (n < 9 || strncmp(e->d_name, "check_", 6) || strcmp(e->d_name + n - 2, ".c")) continue;
        files++;
        for (i = 0; i < cft_suite_count; i++)
            if (strlen(cft_suites[i].name) == n - 8 &&
                !strncmp(cft_suites[i].name, e->d_name + 6, n - 8))
                break;
        CFT_CHECK(t, i < cft_suite_count, "verify/%s has no suite in CFT_SUITES (runner.h): its "
                  "tests never run", e->d_name);
        if (i < cft_suite_count) seen[i] = 1;
    }
    closedir(d);
    for (i = 0; i < cft_suite_count; i++)
        CFT_CHECK(t, seen[i], "suite %s has no verify/check_%s.c", cft_suites[i].name,
                  cft_suites[i].name);
    CFT_CHECK(t, files == cft_suite_count, "%d check files, %d suites", files, cft_suite_count);
}

void suite_runner(cft *t)
{
    cft_run(t, "runner/names_follow_files", CFT_QUICK, test_names_follow_files);
    cft_run(t, "runner/every_file_a_suite", CFT_QUICK, test_every_file_a_suite);
}
