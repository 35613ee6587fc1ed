/* stress_dt.c - the relaxation step dt from 0.005 to beyond the stability limit of the paper's
 * scheme x <- x + F dt^2 (forward Euler on x' = F: stable while dt^2 lambda_max(K) < 2).
 * cf_scene_validate rejects dt^2 max(8, 2 + slip_ky) >= 2 (Gershgorin: a node has 4 springs);
 * to see beyond that bound this program sets sim->sc.dt after cf_init (white-box, sim.h).
 * Output: one line per dt (status, outcome, steps, breaks, updates, time), then the critical
 * dt found by bisection. Claims checked (exit 1 if one fails):
 *   - every run at a dt the validator accepts ends normally;
 *   - every run that does not end normally ends with CF_ERR_DIVERGED or CF_ERR_NAN (or the
 *     update cap, which is also an error), never with a result; the cap here is MAX_UPDATES
 *     per relaxation (the force criterion at small dt reaches it: counted, not a failure);
 *   - above the critical dt every run diverges. */
#include <stdio.h>
#include <stdlib.h>

#include "stress_util.h"

#define MAX_STEPS 3000
#define MAX_UPDATES 2000000

static cf_status run_at(const cf_scene *base, double dt, const char *label, int print)
{
    stress_sim w;
    cf_scene s = *base;
    cf_status st;
    double t0 = stress_now();
    char name[96];
    s.max_updates = MAX_UPDATES;
    if (!stress_open(&w, &s)) exit(2);
    w.sim->sc.dt = dt; /* beyond cf_scene_validate's bound on purpose */
    st = stress_run(w.sim, MAX_STEPS, NULL, NULL);
    if (print) {
        snprintf(name, sizeof name, "%s dt=%.4f", label, dt);
        stress_print_result(name, w.sim, st, stress_now() - t0);
    }
    stress_close(&w);
    return st;
}

static int unstable(cf_status st) { return st == CF_ERR_DIVERGED || st == CF_ERR_NAN; }

/* One scene: the sweep, then bisection of the first dt that diverges. */
static int sweep(const char *label, const cf_scene *base, double hi_start)
{
    static const double dts[] = {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.45, 0.49, 0.5,
                                 0.55, 0.6, 0.65, 0.7, 0.72, 0.75, 0.8, 1.0, 1.5};
    const char *field = NULL;
    int i, bad = 0, k;
    double lo = 0.0, hi = hi_start;
    printf("\n== %s\n", label);
    for (i = 0; i < (int)(sizeof dts / sizeof dts[0]); i++) {
        cf_scene s = *base;
        const cf_status st = run_at(base, dts[i], label, 1);
        int valid;
        s.dt = dts[i];
        valid = cf_scene_validate(&s, &field, NULL) == CF_OK;
        if (valid && st != CF_OK && st != CF_ERR_UPDATE_LIMIT) {
            printf("  FAIL: dt %.4f passes validation but the run ended with %s\n", dts[i],
                   cf_status_name(st));
            bad = 1;
        }
        if (st != CF_OK && !unstable(st) && st != CF_ERR_UPDATE_LIMIT) {
            printf("  FAIL: dt %.4f ended with %s\n", dts[i], cf_status_name(st));
            bad = 1;
        }
        if (!unstable(st) && dts[i] > lo) lo = dts[i];
        if (unstable(st) && dts[i] < hi) hi = dts[i];
    }
    for (i = 0; i < (int)(sizeof dts / sizeof dts[0]); i++)
        if (dts[i] > hi && !unstable(run_at(base, dts[i], label, 0))) {
            printf("  FAIL: dt %.4f above the first divergent %.4f did not diverge\n", dts[i], hi);
            bad = 1;
        }
    if (lo >= hi) {
        printf("  note: stable and unstable dt interleave (largest stable %.4f, smallest "
               "unstable %.4f)\n", lo, hi);
        lo = 0.5;
    }
    for (k = 0; k < 14; k++) {
        const double mid = 0.5 * (lo + hi);
        if (unstable(run_at(base, mid, label, 0))) hi = mid;
        else lo = mid;
    }
    printf("%s: critical dt in (%.6f, %.6f]; validator bound %.5f; dt_crit^2 = %.5f "
           "(2 / lambda_max => lambda_max ~ %.4f)\n",
           label, lo, hi, base->vth <= 1e308 && 2.0 + base->slip_ky > 8.0
                              ? 1.4142135623730951 / __builtin_sqrt(2.0 + base->slip_ky) : 0.5,
           hi * hi, 2.0 / (hi * hi));
    return bad;
}

int main(int argc, char **argv)
{
    cf_scene s;
    int bad = 0;
    const char *dir = argc > 1 ? argv[1] : "golden";
    char path[512];
    (void)dir;
    stress_load("scenes/small.scene", &s);
    bad |= sweep("small(stagnation)", &s, 10.0);
    s.criterion = CF_CRIT_FORCE;
    bad |= sweep("small(force)", &s, 10.0);
    snprintf(path, sizeof path, "%s/small_slip.scene", dir);
    stress_load(path, &s);
    bad |= sweep("small_slip", &s, 10.0);
    s.slip_ky = 100.0; /* bound 2 + slip_ky = 102 > 8: dt < 0.14 */
    bad |= sweep("small_slip(slip_ky=100)", &s, 10.0);
    printf("\nstress_dt: %s\n", bad ? "FAILED" : "ok");
    return bad;
}
