/* progress.c - the progress line of progress.h. */
#define _POSIX_C_SOURCE 200809L
#include "progress.h"

#include <inttypes.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static double now(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_MONOTONIC, &ts)) return 0.0;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

#define RING (PROGRESS_WINDOW * 2 + 1)

void progress_begin(progress *p, int force, double every, const cf_scene *s, const cf_sim *sim)
{
    cf_result r;
    int i;
    cf_result_get(sim, &r);
    memset(p->updates, 0, sizeof p->updates);
    p->updates[r.steps % RING] = r.updates;
    p->first_updates = r.updates;
    p->on = force || every >= 0.0 || isatty(fileno(stderr));
    p->shown = 0;
    p->delay = every >= 0.0 ? every : 1.0;
    p->every = every >= 0.0 ? every : 0.2;
    p->first_step = r.steps;
    p->total = cf_dry_saturated_timestep(s);
    p->stop = s->stop;
    p->fixed = s->fixed_updates > 0;
    for (i = 0; i < PROGRESS_WINDOW; i++) /* (1 / r)^(i + 1): the fall over a window of i + 1 */
        p->dry_fall[i] = (i ? p->dry_fall[i - 1] : 1.0) / s->r;
    p->start = p->last = p->on ? now() : 0.0;
}

/* "about 9 s left", "about 12 min left", "about 3.5 h left", "under a second left". */
static void time_left(double seconds, char *buf, size_t n)
{
    if (seconds < 1.0) snprintf(buf, n, "under a second left");
    else if (seconds < 100.0) snprintf(buf, n, "about %.0f s left", seconds);
    else if (seconds < 6000.0) snprintf(buf, n, "about %.0f min left", seconds / 60.0);
    else snprintf(buf, n, "about %.1f h left", seconds / 3600.0);
}

/* The updates still to come before timestep `total`: the last window's updates, times q for
 * each window left, q the ratio of the last window to the one before or the fall drying alone
 * gives, 1 / r a timestep, if that is faster (early windows grow while springs break); 1 with
 * fixed_updates, where every timestep costs the same. */
static double updates_left(const progress *p, const cf_result *r)
{
    const int64_t steps = (int64_t)r->steps - p->first_step;
    int64_t w = steps / 2 < PROGRESS_WINDOW ? steps / 2 : PROGRESS_WINDOW, windows, k;
    double last, before, q, each, sum = 0.0;
    if (w < 1) w = 1;
    if (steps < 1) return -1.0;
    last = (double)(r->updates - p->updates[(r->steps - w) % RING]);
    before = steps >= 2 * w ? (double)(p->updates[(r->steps - w) % RING] -
                                       p->updates[(r->steps - 2 * w) % RING])
                            : last;
    q = before > 0.0 && last < before ? last / before : 1.0;
    if (p->fixed) q = 1.0;
    else if (q > p->dry_fall[w - 1]) q = p->dry_fall[w - 1];
    windows = (p->total - r->steps) / w;
    for (k = 0, each = last; k < windows && k < 100000 && each >= 0.5; k++) {
        each *= q;
        sum += each;
    }
    return sum + each * (double)((p->total - r->steps) % w) / (double)w;
}

void progress_line(const progress *p, const cf_result *r, double elapsed, char *buf, size_t n)
{
    static const char *const sooner[] = {"", " (sooner at the first crack or peel)",
                                         " (sooner once it has cracked and peeled)"};
    char of[96] = "", pace[96] = "";
    const int64_t done = r->updates - p->first_updates;
    if (p->total > 0) {
        snprintf(of, sizeof of, " of >= %" PRId64 "%s", p->total,
                 p->stop >= 0 && p->stop <= 2 ? sooner[p->stop] : "");
        if (r->steps >= p->total)
            snprintf(pace, sizeof pace, " (dried: it ends at a timestep that breaks nothing)");
        else {
            char left[48] = "estimating the time left";
            const double todo = updates_left(p, r);
            if (done > 0 && todo >= 0.0 && r->steps > p->first_step)
                time_left(elapsed / (double)done * todo, left, sizeof left);
            snprintf(pace, sizeof pace, " (%d%%, %s)", (int)(100 * (int64_t)r->steps / p->total),
                     left);
        }
    }
    snprintf(buf, n, "timestep %d%s%s, %" PRId64 " updates, %d breaks, %.1f s", r->steps, of,
             pace, r->updates, r->breaks, elapsed);
}

static void show(progress *p, const cf_sim *sim, double t)
{
    char line[320];
    cf_result r;
    cf_result_get(sim, &r);
    progress_line(p, &r, t - p->start, line, sizeof line);
    /* the trailing spaces wipe what a longer previous line left */
    fprintf(stderr, "\r%s   ", line);
    fflush(stderr);
    p->shown = 1;
    p->last = t;
}

void progress_step(progress *p, const cf_sim *sim)
{
    cf_result r;
    double t;
    if (!p->on) return;
    cf_result_get(sim, &r);
    p->updates[r.steps % RING] = r.updates;
    t = now();
    if (t - p->start >= p->delay && (!p->shown || t - p->last >= p->every)) show(p, sim, t);
}

void progress_end(progress *p, const cf_sim *sim)
{
    if (!p->on || !p->shown) return;
    show(p, sim, now());
    fputc('\n', stderr);
    fflush(stderr);
}
