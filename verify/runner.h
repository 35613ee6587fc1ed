/* runner.h - the in-house test runner: one binary, tiers, a name filter, time per test, and the
 * closing line "N passed, N failed". Small on purpose: the same suite must run on small targets. */
#ifndef CF_RUNNER_H
#define CF_RUNNER_H

#include <stdio.h>

#include "clayfilm.h"

typedef enum cft_tier { CFT_QUICK = 0, CFT_FULL = 1 } cft_tier;

typedef struct cft {
    const char *filter; /* run only tests whose name contains this (NULL = all) */
    cft_tier tier;      /* the tier being run: quick runs only quick tests, full runs both */
    int passed, failed;
    int current_failed; /* assertions failed in the running test */
    int verbose;
    int fail_fast;      /* --fail-fast: exit at the first failed test (mutation testing) */
} cft;

/* Run fn as test `name` if it belongs to the tier and matches the filter. */
void cft_run(cft *t, const char *name, cft_tier tier, void (*fn)(cft *));

/* Record a failed assertion (used by the macros). */
void cft_fail(cft *t, const char *file, int line, const char *fmt, ...);

/* CFT_CHECK(t, cond, "fmt", ...): fail the current test with a message when cond is false. */
#define CFT_CHECK(t, cond, ...) \
    do { if (!(cond)) cft_fail((t), __FILE__, __LINE__, __VA_ARGS__); } while (0)

/* CFT_REQUIRE: like CFT_CHECK but returns from the test function on failure. */
#define CFT_REQUIRE(t, cond, ...) \
    do { if (!(cond)) { cft_fail((t), __FILE__, __LINE__, __VA_ARGS__); return; } } while (0)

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

/* The suites; each registers its tests with cft_run(). One file per suite in verify/. */
void suite_drying(cft *t);
void suite_verlet(cft *t);
void suite_convergence(cft *t);
void suite_reference(cft *t);
void suite_fracture(cft *t);
void suite_topology(cft *t);
void suite_engine(cft *t);
void suite_api(cft *t);
void suite_scene(cft *t);
void suite_cli(cft *t);
void suite_golden(cft *t);
void suite_sweep(cft *t);
void suite_solvers(cft *t);
void suite_readings(cft *t);
void suite_scale(cft *t);
void suite_checkpoint(cft *t);
void suite_figures(cft *t);
void suite_score(cft *t);

#endif
