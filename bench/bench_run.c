/* bench_run.c - end-to-end check of the core: cf_run on the default scene with a few fields
 * overridden on the command line (key=value), printing cf_result.hash, a hash of what that leaves
 * out (forces, spring forces, the last relaxation's record: white-box), the update count and the
 * CPU time. `make bench-hashes` (mk/bench.mk) compares the hashes with the original code's.
 * Usage: bench_run [L=20] [H=8] [vth=1e-4] [breaks=until_stable] [td=1] ... */
#define _POSIX_C_SOURCE 199309L
#include "sim.h" /* white-box: the force arrays and relaxation record are hashed too */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts); /* CPU time: the machine is shared */
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int is(const char *v, const char *word) { return strcmp(v, word) == 0; }

static int set(cf_scene *s, const char *kv)
{
    const char *v = strchr(kv, '=');
    size_t n;
    if (!v) return 0;
    n = (size_t)(v - kv);
    v++;
#define KEY(name) (n == strlen(name) && strncmp(kv, name, n) == 0)
    if (KEY("L")) s->L = atoi(v);
    else if (KEY("H")) s->H = atoi(v);
    else if (KEY("td")) s->td = atoi(v);
    else if (KEY("S1")) s->S1 = strtod(v, 0);
    else if (KEY("S2")) s->S2 = strtod(v, 0);
    else if (KEY("vth")) s->vth = is(v, "inf") ? HUGE_VAL : strtod(v, 0);
    else if (KEY("slip_rule")) s->slip_rule = is(v, "coulomb") ? CF_SLIP_COULOMB : CF_SLIP_GATE;
    else if (KEY("breaks"))
        s->breaks = is(v, "until_stable") ? CF_BREAK_UNTIL_STABLE : CF_BREAK_ONE;
    else if (KEY("criterion"))
        s->criterion = is(v, "force") ? CF_CRIT_FORCE : CF_CRIT_STAGNATION;
    else if (KEY("dt")) s->dt = strtod(v, 0);
    else if (KEY("ftol")) s->ftol = strtod(v, 0);
    else if (KEY("slip_ky")) s->slip_ky = strtod(v, 0);
    else if (KEY("max_steps")) s->max_steps = atoi(v);
    else if (KEY("max_updates")) s->max_updates = strtoll(v, 0, 10);
    else if (KEY("stop"))
        s->stop = is(v, "first") ? CF_STOP_FIRST : is(v, "both") ? CF_STOP_BOTH : CF_STOP_DRIED;
    else return 0;
#undef KEY
    return 1;
}

/* Hash of what cf_state_hash leaves out: forces, spring forces, the last relaxation's record. */
static uint64_t aux_hash(const cf_sim *sim)
{
    uint64_t h = CF_FNV1A64_INIT;
    h = cf_fnv1a64(h, sim->fx, (size_t)sim->nodes * sizeof(double));
    h = cf_fnv1a64(h, sim->fy, (size_t)sim->nodes * sizeof(double));
    h = cf_fnv1a64(h, sim->sfx, (size_t)sim->springs * sizeof(double));
    h = cf_fnv1a64(h, sim->sfy, (size_t)sim->springs * sizeof(double));
    h = cf_fnv1a64(h, &sim->last_relax.updates, sizeof(int64_t));
    h = cf_fnv1a64(h, &sim->last_relax.fmax_first, sizeof(double));
    h = cf_fnv1a64(h, &sim->last_relax.fmax_prev, sizeof(double));
    h = cf_fnv1a64(h, &sim->last_relax.fmax_last, sizeof(double));
    h = cf_fnv1a64(h, &sim->fmax, sizeof(double));
    return h;
}

int main(int argc, char **argv)
{
    cf_scene s;
    cf_sim *sim;
    cf_result r;
    cf_status st;
    size_t bytes;
    void *mem;
    double t0, t1;
    int i;
    cf_scene_default(&s);
    for (i = 1; i < argc; i++) {
        if (!set(&s, argv[i])) {
            fprintf(stderr, "bench_run: bad argument %s\n", argv[i]);
            return 2;
        }
    }
    if (cf_workspace_bytes(&s, &bytes) != CF_OK) {
        fprintf(stderr, "bench_run: bad scene\n");
        return 2;
    }
    mem = malloc(bytes);
    if (!mem || cf_init(&s, mem, bytes, &sim) != CF_OK) {
        fprintf(stderr, "bench_run: init failed\n");
        return 2;
    }
    t0 = now();
    st = cf_run(sim);
    t1 = now();
    cf_result_get(sim, &r);
    printf("hash %016llx aux %016llx updates %lld steps %d breaks %d status %s",
           (unsigned long long)r.hash, (unsigned long long)aux_hash(sim), (long long)r.updates,
           r.steps, r.breaks, cf_status_name(st));
    printf(" time %.3f s ns/node-update %.3f\n", t1 - t0,
           1e9 * (t1 - t0) / ((double)r.updates * (double)s.L * (double)s.H));
    free(mem);
    return st == CF_OK ? 0 : 1;
}
