/* stress_long.c - long runs with per-timestep statistics: elastic energy, max node force at the
 * end of each relaxation (sim->fmax), largest |strain| of an intact spring, largest |coordinate|.
 * Claims checked (exit 1 if one fails): every statistic is finite at every timestep; nodes stay
 * within a box of twice the lattice's size; the energy stays below a scene-given ceiling,
 * 1/2 x (number of springs), the energy of every spring stretched by one natural length (l0 <= 1);
 * and the run ends normally. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "stress_util.h"

typedef struct stats {
    int steps, bad;
    double e_max, e_last, f_max, f_sum, strain_max, coord_max, box;
    double ceiling;
} stats;

static void hook(cf_sim *sim, void *ctx)
{
    stats *a = (stats *)ctx;
    const double e = stress_energy(sim), f = sim->fmax, st = stress_max_strain(sim),
                 c = stress_max_coord(sim);
    a->steps++;
    if (!(isfinite(e) && isfinite(f) && isfinite(st) && isfinite(c))) {
        if (!a->bad) printf("  FAIL: timestep %d: energy %g fmax %g strain %g coord %g\n", sim->T,
                            e, f, st, c);
        a->bad = 1;
    }
    if (c > a->box || e > a->ceiling) {
        if (!a->bad) printf("  FAIL: timestep %d: energy %g (ceiling %g), coord %g (box %g)\n",
                            sim->T, e, a->ceiling, c, a->box);
        a->bad = 1;
    }
    if (e > a->e_max) a->e_max = e;
    if (f > a->f_max) a->f_max = f;
    if (st > a->strain_max) a->strain_max = st;
    if (c > a->coord_max) a->coord_max = c;
    a->f_sum += f;
    a->e_last = e;
}

static int long_run(const char *label, const cf_scene *s)
{
    stress_sim w;
    stats a = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    cf_status st;
    double t0 = stress_now();
    if (!stress_open(&w, s)) exit(2);
    a.box = 2.0 * (double)(s->L > s->H + 1 ? s->L : s->H + 1);
    a.ceiling = 0.5 * (double)w.sim->springs;
    st = stress_run(w.sim, s->max_steps + 1, hook, &a);
    stress_print_result(label, w.sim, st, stress_now() - t0);
    printf("  %d timesteps: energy max %.4e last %.4e (ceiling %.1f); fmax max %.3e mean %.3e; "
           "|strain| max %.4f; |coord| max %.3f (box %.0f)\n",
           a.steps, a.e_max, a.e_last, a.ceiling, a.f_max, a.steps ? a.f_sum / a.steps : 0.0,
           a.strain_max, a.coord_max, a.box);
    fflush(stdout);
    stress_close(&w);
    if (st != CF_OK) printf("  FAIL: %s ended with %s\n", label, cf_status_name(st));
    return a.bad || st != CF_OK;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "golden";
    char path[512];
    cf_scene s;
    int bad = 0;
    snprintf(path, sizeof path, "%s/l20h8_dried.scene", dir);
    stress_load(path, &s);
    bad |= long_run("l20h8_dried (default film)", &s);
    s.td = 20; /* the front takes 20 timesteps a layer: a run of ~300 timesteps */
    bad |= long_run("l20h8_dried td=20", &s);
    snprintf(path, sizeof path, "%s/small_slip.scene", dir);
    stress_load(path, &s);
    s.td = 200; /* ~750 timesteps with slip */
    bad |= long_run("small_slip td=200", &s);
    printf("\nstress_long: %s\n", bad ? "FAILED" : "ok");
    return bad;
}
