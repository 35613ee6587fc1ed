/* progress.h - a progress line on stderr for long runs: `timestep T, U updates, B breaks, S s`,
 * rewritten in place with \r, at most 5 times a second and only after the run has taken a second
 * (short runs print nothing). It is shown when stderr is a terminal or when forced (--progress);
 * otherwise nothing is printed, so scripts and tests see clean stderr. The line never reaches a
 * result file: elapsed time is the one non-deterministic thing the CLI prints. */
#ifndef CF_PROGRESS_H
#define CF_PROGRESS_H

#include "clayfilm.h"

typedef struct progress {
    int on;            /* 1 when the line may be shown */
    int shown;         /* 1 once a line was printed (progress_end then ends it with \n) */
    double start;      /* monotonic seconds at progress_begin */
    double last;       /* time of the last line */
} progress;

/* force: --progress given. */
void progress_begin(progress *p, int force);

/* After each timestep. */
void progress_step(progress *p, const cf_sim *sim);

/* After the run (success or failure): the last line, ended with a newline. */
void progress_end(progress *p, const cf_sim *sim);

#endif
