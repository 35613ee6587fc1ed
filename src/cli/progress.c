/* progress.c - the progress line of progress.h. */
#define _POSIX_C_SOURCE 200809L
#include "progress.h"

#include <inttypes.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>

static double now(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_MONOTONIC, &ts)) return 0.0;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void progress_begin(progress *p, int force)
{
    p->on = force || isatty(fileno(stderr));
    p->shown = 0;
    p->start = p->last = p->on ? now() : 0.0;
}

static void show(progress *p, const cf_sim *sim, double t)
{
    cf_result r;
    cf_result_get(sim, &r);
    /* the trailing spaces wipe what a longer previous line left */
    fprintf(stderr, "\rtimestep %d, %" PRId64 " updates, %d breaks, %.1f s   ", r.steps, r.updates,
            r.breaks, t - p->start);
    fflush(stderr);
    p->shown = 1;
    p->last = t;
}

void progress_step(progress *p, const cf_sim *sim)
{
    double t;
    if (!p->on) return;
    t = now();
    if (t - p->start >= 1.0 && (!p->shown || t - p->last >= 0.2)) show(p, sim, t);
}

void progress_end(progress *p, const cf_sim *sim)
{
    if (!p->on || !p->shown) return;
    show(p, sim, now());
    fputc('\n', stderr);
    fflush(stderr);
}
