/* figure_snapshots.c - the timesteps of --snapshots and the copies taken at them. */
#include "figure_snapshots.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int snap_parse(snap_set *s, const char *text)
{
    int steps[SNAP_MAX], n = 0, i, j;
    const char *p = text;
    for (;;) {
        char *end;
        long v;
        if (*p < '0' || *p > '9') return -1; /* strtol would take signs and spaces */
        errno = 0;
        v = strtol(p, &end, 10);
        if (errno || v > 100000000L) return -1;
        for (i = 0; i < n && steps[i] != (int)v; i++) {}
        if (i == n) {
            if (n == SNAP_MAX) return -1;
            steps[n++] = (int)v;
        }
        if (!*end) break;
        if (*end != ',') return -1;
        p = end + 1;
    }
    for (i = 1; i < n; i++) /* insertion sort: n <= 64 */
        for (j = i; j > 0 && steps[j - 1] > steps[j]; j--) {
            const int t = steps[j];
            steps[j] = steps[j - 1];
            steps[j - 1] = t;
        }
    if (s) {
        memset(s, 0, sizeof *s);
        s->count = n;
        memcpy(s->steps, steps, sizeof steps[0] * (size_t)n);
    }
    return 0;
}

void snap_take(snap_set *s, const cf_sim *sim, const char *label)
{
    cf_result r;
    int i;
    char text[300];
    if (!s || !s->count) return;
    cf_result_get(sim, &r);
    for (i = 0; i < s->count; i++) {
        if (s->steps[i] != r.steps || s->taken[i]) continue;
        snprintf(text, sizeof text, "%.200s at timestep %d", label, r.steps);
        if (film_from_sim(&s->film[i], sim, text)) s->failed = 1;
        else s->taken[i] = 1;
    }
}

void snap_free(snap_set *s)
{
    int i;
    if (!s) return;
    for (i = 0; i < s->count; i++)
        if (s->taken[i]) film_free(&s->film[i]);
    s->count = 0;
}
