/* stress_extremes.c - scenes at the edges of their ranges, each run to its end (or a few
 * timesteps for the largest). Claims checked (exit 1 if one fails):
 *   - every scene in range initialises; a run ends normally or with a status code, never a
 *     crash, and never a result with a NaN/Inf position or energy;
 *   - the largest lattice (L = 4096, H = 4095) sizes, allocates and steps (index arithmetic
 *     does not overflow);
 *   - scenes just outside a range are rejected by cf_scene_validate.
 * Each case: a label, `key=value` settings (scene_set, so the parser's checks apply) over
 * scenes/small.scene, and a timestep cap for this program (0: the scene's own max_steps). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene_file.h"
#include "stress_util.h"

typedef struct xcase {
    const char *label;
    const char *sets; /* "k=v k=v ..." */
    int cap;
} xcase;

static const xcase cases[] = {
    {"S1 tiny (1e-9)", "S1=1e-9", 0},
    {"S1 huge (1e6)", "S1=1e6", 0},
    {"S2 tiny (1e-9)", "S2=1e-9", 0},
    {"S2 huge (1e6)", "S2=1e6", 0},
    {"S1 S2 tiny, until_stable", "S1=1e-9 S2=1e-9 breaks=until_stable", 0},
    {"S1 S2 huge", "S1=1e6 S2=1e6", 0},
    {"S1 min subnormal", "S1=4.9406564584124654e-324", 0},
    {"L=2 H=1", "L=2 H=1", 0},
    {"L=2 H=1 S tiny", "L=2 H=1 S1=1e-9 S2=1e-9", 0},
    {"L=2 H=1 slip", "L=2 H=1 vth=1e-4", 0},
    {"L=4096 H=1 (2 steps)", "L=4096 H=1", 2},
    {"L=2 H=4095 (1 step)", "L=2 H=4095", 1},
    {"L=4096 H=4095 (1 step, 2 updates)", "L=4096 H=4095 fixed_updates=2", 1},
    {"td=100000 > run (stop dried)", "td=100000 max_steps=300000", 0},
    {"td=100000, stop first", "td=100000 stop=first max_steps=300000", 0},
    {"td=100000 adhesion_dries", "td=100000 adhesion_dries=1 max_steps=300000", 0},
    {"b=10 r=100 (fastest drying)", "b=10 r=100", 0},
    {"b=10 r=4.18 (b/ln r ~ 7)", "b=10 r=4.18", 0},
    {"b=1e-6 (almost no shrinkage)", "b=1e-6", 0},
    {"r=1.000001 b=6.5e-6 (slowest drying, 200 steps)", "b=6.5e-6 r=1.000001", 200},
    {"dry_tol=1e-300", "dry_tol=1e-300", 0},
    {"dry_tol=0.999 (saturated at once)", "dry_tol=0.999", 0},
    {"dt just below 0.5", "dt=0.49999999999999994", 0},
    {"dt just below 0.5, force", "dt=0.49999999999999994 criterion=force", 0},
    {"ftol=1e-300 force (never met)", "ftol=1e-300 criterion=force max_updates=100000", 0},
    {"ftol=0.99", "ftol=0.99", 0},
    {"max_updates=1", "max_updates=1", 0},
    {"max_steps=1", "max_steps=1", 0},
    {"tie_tol=0.01 tension_only=0", "tie_tol=0.01 tension_only=0", 0},
    {"vth=0 coulomb", "vth=0 slip_rule=coulomb", 0},
    {"vth=1e300 slip_ky=1e6 dt small", "vth=1e300 slip_ky=1e6 dt=0.001", 0},
};

/* Just outside a range: must be refused. */
static const char *const outside[] = {
    "S1=0", "S2=-1e-300", "L=1", "L=4097", "H=0", "H=4096", "td=0", "td=100001", "b=0",
    "b=10.000000000000002", "r=1", "r=100.00000000000001", "dry_tol=0", "dry_tol=1", "dt=0",
    "dt=0.5", "ftol=0", "ftol=1", "tie_tol=0.010000000000000002", "vth=-1e-300", "slip_ky=0",
    "max_steps=0", "max_updates=0", "b=10 r=4.17",
};

static int apply(cf_scene *s, const char *sets)
{
    char buf[512], err[512], *tok, *save = NULL;
    strncpy(buf, sets, sizeof buf - 1);
    buf[sizeof buf - 1] = '\0';
    for (tok = strtok_r(buf, " ", &save); tok; tok = strtok_r(NULL, " ", &save)) {
        char *eq = strchr(tok, '=');
        if (!eq) return -1;
        *eq = '\0';
        if (scene_set(s, tok, eq + 1, err, sizeof err)) {
            printf("  (%s)\n", err);
            return -1;
        }
    }
    return cf_scene_validate(s, NULL, NULL) == CF_OK ? 0 : -1;
}

static int one(const cf_scene *base, const xcase *c)
{
    cf_scene s = *base;
    stress_sim w;
    cf_status st;
    double t0, e, m;
    size_t bytes = 0;
    char label[160];
    if (apply(&s, c->sets)) {
        printf("  FAIL: %s: rejected (%s)\n", c->label, c->sets);
        return 1;
    }
    cf_workspace_bytes(&s, &bytes);
    t0 = stress_now();
    if (!stress_open(&w, &s)) {
        printf("  FAIL: %s: cannot initialise (%lu bytes)\n", c->label, (unsigned long)bytes);
        return 1;
    }
    st = stress_run(w.sim, c->cap > 0 ? c->cap : s.max_steps + 1, NULL, NULL);
    snprintf(label, sizeof label, "%s [%.0f MB]", c->label, (double)bytes / 1e6);
    stress_print_result(label, w.sim, c->cap > 0 && st == CF_ERR_STEP_LIMIT ? CF_OK : st,
                        stress_now() - t0);
    e = stress_energy(w.sim);
    m = stress_max_coord(w.sim);
    stress_close(&w);
    if (st == CF_OK && !(isfinite(e) && isfinite(m))) {
        printf("  FAIL: %s: a result with energy %g, max |coordinate| %g\n", c->label, e, m);
        return 1;
    }
    return 0;
}

int main(void)
{
    cf_scene base;
    int bad = 0;
    unsigned i;
    stress_load("scenes/small.scene", &base);
    printf("(capped runs print 'ok' when they reached this program's cap without an error)\n");
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) bad |= one(&base, &cases[i]);
    for (i = 0; i < sizeof outside / sizeof outside[0]; i++) {
        cf_scene s = base;
        if (apply(&s, outside[i]) == 0) {
            printf("  FAIL: %s accepted\n", outside[i]);
            bad = 1;
        }
    }
    printf("outside the ranges: %u settings, each refused\n",
           (unsigned)(sizeof outside / sizeof outside[0]));
    printf("\nstress_extremes: %s\n", bad ? "FAILED" : "ok");
    return bad;
}
