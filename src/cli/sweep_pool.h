/* sweep_pool.h - a sweep's runs on this machine: each run not yet done in a child process of
 * its own (sweep_run_row), at most N at a time. */
#ifndef CF_SWEEP_POOL_H
#define CF_SWEEP_POOL_H

#include "sweep_spec.h"

/* Every run of w without a final row in dir, `jobs` at a time; then one line on stderr with
 * the runs done before, run now and failed. EXIT_CF_NUMERIC when any run failed (now or
 * before), EXIT_CF_OUTPUT when a process could not be started, else EXIT_CF_OK. */
int sweep_pool_run(const sweep *w, const char *dir, int jobs);

#endif
