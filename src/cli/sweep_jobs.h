/* sweep_jobs.h - a sweep's runs as jobs for another scheduler: one command per run not yet
 * done (for GNU parallel), or a SLURM job-array script. Each job runs `clayfilm sweep SPEC
 * --out DIR --only K`, which skips a finished run, so resubmitting resumes. */
#ifndef CF_SWEEP_JOBS_H
#define CF_SWEEP_JOBS_H

#include <stdio.h>

#include "sweep_spec.h"

/* `EXE sweep SPEC --out DIR --only K`, one line for each run of w without a final row. */
void sweep_jobs_list(FILE *f, const sweep *w, const char *exe, const char *dir);

/* A bash script for sbatch: one array task per run. */
void sweep_jobs_slurm(FILE *f, const sweep *w, const char *exe, const char *dir);

#endif
