/* progress.h - a progress line on stderr for long runs, rewritten in place with \r:
 *
 *     timestep 42 of >= 159 (26%, about 9 s left), 610345 updates, 3 breaks, 3.1 s
 *
 * N (159) is the timestep at which drying saturates the film (cf_dry_saturated_timestep): no
 * run ends by drying before it, and one with stop = dried ends at the first timestep from it on
 * that breaks nothing, hence ">= N"; with stop = first or both the line adds that the run may
 * end sooner. The percentage is of N. The time left is the work left to N at the pace so far:
 * a timestep's work is its relaxation updates, which fall as drying slows, by 1 / r a timestep
 * or faster, so the updates of the last window of timesteps are carried forward to N falling
 * at that rate (or at the faster one the last windows show). It is an estimate: layers that
 * start drying late (a large td) add work it does not foresee. Past N the line says the film
 * has dried instead.
 *
 * The line is shown when stderr is a terminal or when forced (--progress): after the run has
 * taken a second, at most five times a second (short runs print nothing), or with
 * --progress-every S after S seconds and then every S seconds (S = 0: after every timestep).
 * Otherwise nothing is printed, so scripts and tests see clean stderr. The line never reaches a
 * result file: elapsed time is the one non-deterministic thing the CLI prints. */
#ifndef CF_PROGRESS_H
#define CF_PROGRESS_H

#include <stdint.h>

#include "clayfilm.h"

#define PROGRESS_WINDOW 10 /* timesteps whose updates set the pace */

typedef struct progress {
    int on;            /* 1 when the line may be shown */
    int shown;         /* 1 once a line was printed (progress_end then ends it with \n) */
    double start;      /* monotonic seconds at progress_begin */
    double last;       /* time of the last line */
    double delay;      /* seconds before the first line */
    double every;      /* seconds between lines */
    int first_step;    /* timestep at progress_begin (a resumed run starts past 0) */
    int64_t first_updates; /* and the updates then */
    int64_t total;     /* the timestep drying saturates at; 0 if unknown */
    int32_t stop;      /* the scene's cf_stop */
    int fixed;         /* fixed_updates > 0: every timestep costs the same */
    double dry_fall[PROGRESS_WINDOW]; /* (1 / r)^k, k = 1..PROGRESS_WINDOW */
    int64_t updates[PROGRESS_WINDOW * 2 + 1]; /* updates after each of the last timesteps,
                                                 timestep T at T % the length */
} progress;

/* force: --progress given; every: --progress-every's seconds, or < 0 for the default pace.
 * s is the run's scene, sim the run about to step. */
void progress_begin(progress *p, int force, double every, const cf_scene *s, const cf_sim *sim);

/* After each timestep. */
void progress_step(progress *p, const cf_sim *sim);

/* After the run (success or failure): the last line, ended with a newline. */
void progress_end(progress *p, const cf_sim *sim);

/* The line for a run at r, `elapsed` seconds after progress_begin, into buf (without the \r
 * and the padding): what progress_step prints. */
void progress_line(const progress *p, const cf_result *r, double elapsed, char *buf, size_t n);

#endif
