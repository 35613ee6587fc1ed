/* stress_util.c - helpers of the stress programs (see stress_util.h). */
#define _POSIX_C_SOURCE 200809L
#include "stress_util.h"

#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "scene_file.h"

cf_sim *stress_open(stress_sim *w, const cf_scene *s)
{
    size_t n = 0;
    cf_status st = cf_workspace_bytes(s, &n);
    w->sim = NULL;
    w->mem = NULL;
    if (st != CF_OK) {
        fprintf(stderr, "stress: cf_workspace_bytes: %s\n", cf_status_name(st));
        return NULL;
    }
    w->mem = malloc(n);
    if (!w->mem) {
        fprintf(stderr, "stress: cannot allocate %lu bytes\n", (unsigned long)n);
        return NULL;
    }
    st = cf_init(s, w->mem, n, &w->sim);
    if (st != CF_OK) {
        fprintf(stderr, "stress: cf_init: %s\n", cf_status_name(st));
        stress_close(w);
    }
    return w->sim;
}

void stress_close(stress_sim *w)
{
    free(w->mem);
    w->mem = NULL;
    w->sim = NULL;
}

void stress_load(const char *path, cf_scene *s)
{
    char err[1024];
    cf_scene_default(s);
    if (scene_load(path, s, err, sizeof err)) {
        fprintf(stderr, "stress: %s\n", err);
        exit(2);
    }
}

double stress_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

cf_status stress_run(cf_sim *sim, int max_steps, void (*hook)(cf_sim *, void *), void *ctx)
{
    int T;
    for (T = 0; T < max_steps && !cf_done(sim); T++) {
        const cf_status st = cf_step(sim);
        if (st != CF_OK) return st;
        if (hook) hook(sim, ctx);
    }
    return cf_done(sim) ? CF_OK : CF_ERR_STEP_LIMIT;
}

double stress_energy(const cf_sim *sim)
{
    double e = 0.0;
    int s;
    for (s = 0; s < sim->springs; s++) {
        double d;
        if (sim->broken[s]) continue;
        d = cfi_spring_length(sim, s) - sim->l0[s];
        e += 0.5 * d * d;
    }
    return e;
}

double stress_max_strain(const cf_sim *sim)
{
    double m = 0.0;
    int s;
    for (s = 0; s < sim->springs; s++) {
        double e;
        if (sim->broken[s]) continue;
        e = fabs(cfi_spring_strain(sim, s));
        if (!(e <= m)) m = e; /* NaN propagates */
    }
    return m;
}

double stress_max_coord(const cf_sim *sim)
{
    double m = 0.0;
    int n;
    for (n = 0; n < sim->nodes; n++) {
        if (!(fabs(sim->x[n]) <= m)) m = fabs(sim->x[n]);
        if (!(fabs(sim->y[n]) <= m)) m = fabs(sim->y[n]);
    }
    return m;
}

void stress_print_result(const char *label, const cf_sim *sim, cf_status st, double seconds)
{
    cf_result r;
    cf_result_get(sim, &r);
    printf("%-34s %-34s %-5s steps %6d breaks %5d t_crack %5d t_peel %5d updates %11" PRId64
           " fmax %.2e %7.2f s\n",
           label, cf_status_name(st), st == CF_OK ? cf_outcome_name(r.outcome) : "-", r.steps,
           r.breaks, r.t_crack, r.t_peel, r.updates, r.fmax, seconds);
    fflush(stdout);
}
