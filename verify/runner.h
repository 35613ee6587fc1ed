/* runner.h - the in-house test runner: one binary, tiers, a name filter, time per test, and the
 * closing line "N passed, N failed". Small on purpose: the same suite must run on small targets.
 * Helpers that several test files share are in util.h. */
#ifndef CF_RUNNER_H
#define CF_RUNNER_H

#include <stddef.h>
#include <stdio.h>

#include "clayfilm.h"

typedef enum cft_tier { CFT_QUICK = 0, CFT_FULL = 1 } cft_tier;

typedef struct cft {
    const char *filter; /* run only tests whose name contains this (NULL = all) */
    const char *exact;  /* --test: run only the test of this name (NULL = all) */
    cft_tier tier;      /* the tier being run: quick runs only quick tests, full runs both */
    int passed, failed;
    int current_failed; /* assertions failed in the running test */
    int verbose;        /* CFT_VERBOSE is set: tests print the figures they check */
    int list;           /* --list: print "TIER NAME" for each test instead of running it */
    int fail_fast;      /* --fail-fast: exit at the first failed test (mutation testing) */
    const char *suite;  /* the suite whose tests are being registered */
} cft;

/* Run fn as test `name` if it belongs to the tier and matches the filter. The name must follow
 * the file: a test registered in verify/check_X.c is "X/something" (so --filter X/ runs exactly
 * that file's tests); one that does not is counted as failed, with the reason, and not run, in
 * every run whatever its tier and filter (so the quick tier catches a misnamed full test). */
#define cft_run(t, name, tier, fn) cft_run_in((t), __FILE__, (name), (tier), (fn))
void cft_run_in(cft *t, const char *file, const char *name, cft_tier tier, void (*fn)(cft *));

/* 0 when test `name`, registered in source `file` while suite `suite` runs (NULL: not known),
 * follows the naming rule above; otherwise 1 with the reason in why[n]. */
int cft_misnamed(const char *file, const char *suite, const char *name, char *why, size_t n);

/* Record a failed assertion (used by the macros). */
void cft_fail(cft *t, const char *file, int line, const char *fmt, ...);

/* CFT_CHECK(t, cond, "fmt", ...): fail the current test with a message when cond is false. */
#define CFT_CHECK(t, cond, ...) \
    do { if (!(cond)) cft_fail((t), __FILE__, __LINE__, __VA_ARGS__); } while (0)

/* CFT_REQUIRE: like CFT_CHECK but returns from the test function on failure. */
#define CFT_REQUIRE(t, cond, ...) \
    do { if (!(cond)) { cft_fail((t), __FILE__, __LINE__, __VA_ARGS__); return; } } while (0)

/* Seconds on a monotonic clock. */
double cft_now(void);

/* A simulation in a heap workspace of exactly the size cf_workspace_bytes reports, for tests
 * that need a cf_sim: open returns w->sim, or NULL (w left empty) when the scene is rejected or
 * cannot be set up; close frees it (and is safe on an empty one). */
typedef struct cft_sim {
    void *mem;
    cf_sim *sim;
} cft_sim;
cf_sim *cft_sim_open(cft_sim *w, const cf_scene *s);
void cft_sim_close(cft_sim *w);

/* The CLI under test: $CFT_CLAYFILM, else the clayfilm beside the running cftest (so the
 * coverage and sanitizer builds test their own CLI), else build/clayfilm. */
const char *cft_clayfilm(void);

/* The repository's test data (verify/data/README.md), relative to the working directory (the
 * repository root). */
#define CFT_DATA_DIR "verify/data"

/* Scratch directory of the tests that write files. The Makefile sets it to $(B)/test-tmp, so
 * that builds in different directories (coverage, sanitizers) can run their tests side by side
 * without writing the same files. */
#ifndef CFT_TMP
#define CFT_TMP "build/test-tmp"
#endif

/* The suites, in the order they run: suite X is suite_X() of verify/check_X.c, and its tests are
 * named X/... (one list: the declarations below and the runner's table are made from it). */
#define CFT_SUITES(X) \
    X(drying)         \
    X(verlet)         \
    X(convergence)    \
    X(reference)      \
    X(fracture)       \
    X(topology)       \
    X(engine)         \
    X(slip)           \
    X(api)            \
    X(scene)          \
    X(cli)            \
    X(golden)         \
    X(sweep)          \
    X(flow)           \
    X(fire)           \
    X(cg)             \
    X(newton)         \
    X(scale)          \
    X(checkpoint)     \
    X(figures)        \
    X(score)          \
    X(paper)          \
    X(trace)          \
    X(runner)

#define CFT_DECLARE_SUITE(name) void suite_##name(cft *t);
CFT_SUITES(CFT_DECLARE_SUITE)
#undef CFT_DECLARE_SUITE

typedef struct cft_suite {
    const char *name;
    void (*run)(cft *t);
} cft_suite;

/* The table made from CFT_SUITES, and its length. */
extern const cft_suite cft_suites[];
extern const int cft_suite_count;

#endif
