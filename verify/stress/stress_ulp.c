/* stress_ulp.c - sensitivity: move one node of the undeformed lattice by one ulp (x or y, via
 * sim.h after cf_init) and compare the run with the unperturbed one: outcome, t_crack, t_peel,
 * t_hcrack, breaks, the final hash, and the first break event that differs. Reports how robust
 * each output is; the claim checked (exit 1 if it fails) is only that every perturbed run ends
 * normally (a one-ulp change must not turn a run into a numerical failure). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "stress_util.h"

typedef struct outcome_rec {
    cf_status st;
    cf_result r;
    int n;
    cf_break_event ev[4096];
} outcome_rec;

static outcome_rec base_rec, pert_rec;

static void run_one(const cf_scene *s, int node, int axis, outcome_rec *o)
{
    stress_sim w;
    const cf_break_event *ev;
    int k;
    if (!stress_open(&w, s)) exit(2);
    if (node >= 0) {
        double *c = axis ? &w.sim->y[node] : &w.sim->x[node];
        *c = nextafter(*c, INFINITY);
    }
    o->st = stress_run(w.sim, s->max_steps + 1, NULL, NULL);
    cf_result_get(w.sim, &o->r);
    ev = cf_breaks(w.sim, &o->n);
    if (o->n > 4096) o->n = 4096;
    for (k = 0; k < o->n; k++) o->ev[k] = ev[k];
    stress_close(&w);
}

/* Index of the first break event (spring or timestep) that differs; n if none. */
static int first_diff(const outcome_rec *a, const outcome_rec *b)
{
    int k, n = a->n < b->n ? a->n : b->n;
    for (k = 0; k < n; k++)
        if (a->ev[k].spring != b->ev[k].spring || a->ev[k].timestep != b->ev[k].timestep) return k;
    return a->n == b->n ? -1 : n;
}

static int scene_study(const char *path)
{
    cf_scene s;
    int nodes[6], k, axis, bad = 0, same_outcome = 0, same_tc = 0, same_hist = 0, same_hash = 0,
                             total = 0;
    stress_load(path, &s);
    /* top-left corner, top middle, bottom-row middle, centre, one off-centre, substrate-adjacent */
    nodes[0] = s.H * s.L;
    nodes[1] = s.H * s.L + s.L / 2;
    nodes[2] = s.L + s.L / 2;
    nodes[3] = (s.H / 2 + 1) * s.L + s.L / 2;
    nodes[4] = (s.H / 2 + 1) * s.L + s.L / 3;
    nodes[5] = s.L + 1;
    run_one(&s, -1, 0, &base_rec);
    printf("\n== %s: unperturbed: %s outcome %s t_crack %d t_peel %d t_hcrack %d breaks %d\n",
           path, cf_status_name(base_rec.st), cf_outcome_name(base_rec.r.outcome),
           base_rec.r.t_crack, base_rec.r.t_peel, base_rec.r.t_hcrack, base_rec.r.breaks);
    for (k = 0; k < 6; k++)
        for (axis = 0; axis < 2; axis++) {
            int d;
            run_one(&s, nodes[k], axis, &pert_rec);
            d = first_diff(&base_rec, &pert_rec);
            total++;
            same_outcome += pert_rec.r.outcome == base_rec.r.outcome;
            same_tc += pert_rec.r.t_crack == base_rec.r.t_crack &&
                       pert_rec.r.t_peel == base_rec.r.t_peel;
            same_hist += d < 0;
            same_hash += pert_rec.r.hash == base_rec.r.hash;
            printf("  node %4d (%2d,%2d) %c+1ulp: %-8s outcome %-5s t_crack %4d t_peel %4d "
                   "t_hcrack %4d breaks %4d history %s",
                   nodes[k], nodes[k] % s.L, nodes[k] / s.L, axis ? 'y' : 'x',
                   cf_status_name(pert_rec.st), cf_outcome_name(pert_rec.r.outcome),
                   pert_rec.r.t_crack, pert_rec.r.t_peel, pert_rec.r.t_hcrack, pert_rec.r.breaks,
                   d < 0 ? "identical" : "differs from break");
            if (d >= 0) printf(" %d (T %d)", d, d < pert_rec.n ? pert_rec.ev[d].timestep : -1);
            printf("\n");
            if (pert_rec.st != CF_OK) {
                printf("  FAIL: a one-ulp perturbation ended with %s\n", cf_status_name(pert_rec.st));
                bad = 1;
            }
        }
    printf("%s: of %d one-ulp perturbations: same outcome %d, same t_crack and t_peel %d, same "
           "break history %d, same final hash %d\n",
           path, total, same_outcome, same_tc, same_hist, same_hash);
    fflush(stdout);
    return bad;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "golden";
    static const char *const names[] = {"small_force", "l10h5_hcrack", "l20h8_first"};
    char path[512];
    int i, bad = 0;
    for (i = 0; i < 3; i++) {
        snprintf(path, sizeof path, "%s/%s.scene", dir, names[i]);
        bad |= scene_study(path);
    }
    printf("\nstress_ulp: %s\n", bad ? "FAILED" : "ok");
    return bad;
}
