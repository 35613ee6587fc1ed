/* check_fire.c - suite "fire": solver fire (src/core/relax_fire.c), FIRE minimisation for
 * criterion force only, judged by how close it comes to what the paper's scheme computes: the
 * equilibrium of timestep 1 near flow's at its largest stable step in few evaluations, the
 * whole run of golden/small_force with a pinned hash and the paper's break timesteps, and the
 * scenes it refuses. The checks it shares with cg are in util.c. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "forces.h" /* white-box: sim.h */
#include "runner.h"
#include "scene_file.h"
#include "util.h"

/* Bound 450 evaluations (measured 323; flow:9999 needs 4383): a FIRE without its velocity
 * mixing or its adaptive time step needs far more. */
static void test_equilibrium(cft *t) { cft_check_equilibrium(t, CF_SOLVER_FIRE, "fire", 450); }

/* The hash is pinned: the same with gcc -O2, -O3 -march=native and clang (docs/performance.md). */
static void test_small_force(cft *t)
{
    cft_check_small_force(t, CF_SOLVER_FIRE, "fire", 0x8ff482fd10d50162ull);
}

/* The scenes of a force-only solver are refused on the key that is wrong, also from a scene file
 * that names the solver first; fire's workspace is the paper's plus 2 node arrays. */
static void test_rejects(cft *t)
{
    cf_scene s;
    char err[512];
    cft_check_force_only(t, CF_SOLVER_FIRE, "fire", 2);
    cf_scene_default(&s);
    CFT_CHECK(t, scene_parse_text("solver = fire\n", "t.scene", &s, err, sizeof err) != 0 &&
                     strstr(err, "criterion") && strstr(err, "solver fire, cg or newton"),
              "scene file with solver = fire, stagnation: '%s'", err);
}

/* One node on its adhesion spring, to ftol 1e-10. */
static void one_node_scene(cf_scene *s)
{
    cft_film_scene(s, 2, 1);
    s->solver = CF_SOLVER_FIRE;
    s->criterion = CF_CRIT_FORCE;
    s->ftol = 1e-10;
    s->max_updates = 100000;
}

/* What a relaxation leaves in last_relax, read against a second run from the same state: one
 * node of a 2 x 1 film on its adhesion spring alone (the horizontal spring broken by hand), 0.05
 * above its rest length, relaxed to ftol 1e-10 in n evaluations; the same relaxation capped at
 * n - 1 evaluations must stop there with the update limit, and its last fmax is the full run's
 * fmax_prev, bit for bit (the runs are the same up to there). And from the film at rest. */
static void test_readings(cft *t)
{
    cf_scene s;
    one_node_scene(&s);
    cft_check_readings(t, "fire", &s, 1.05);
}

/* fire writes nothing outside its workspace: its velocities are the last arrays of the layout,
 * so a write past them lands in the alignment slack, or past the caller's buffer when the start
 * was rounded up by more than the slack left. The node of test_readings (a 2 x 1 film: 4 nodes,
 * so no padding after the arrays) relaxed by fire in a workspace of exactly cf_workspace_bytes()
 * bytes at each of the 16 alignments of its start, between canaries of 64 bytes that must stay
 * as they were. */
static void test_inside_workspace(cft *t)
{
    cf_scene s;
    one_node_scene(&s);
    cft_check_inside_workspace(t, "fire", &s, 1.05, 0);
}

/* fire's step has a floor, DT_MIN = 0.001 / sqrt(k) (relax_fire.c: each uphill step halves dt,
 * down to dt_min), shown on a spring stiffer than the scene's (white box): node (0, 1) of a
 * 2 x 1 film alone on its adhesion spring (its horizontal spring broken), natural length 2^-100
 * (so that positions near rest resolve 2^-152), raised 2^-133 above rest, ftol 1e-300. The node
 * moves along y only, F = -K (y - rest). From rest a step of dt lands at y + F dt^2, past the rest
 * point when K dt^2 > 1: from dt_start = 0.05 every step goes uphill, and dt halves six times to
 * the floor. With K = 2e6, K dt_min^2 = 2, every step at the floor is uphill too (half a step back,
 * a kick by the force of the point left, x_{k+1} = x_{k-1} - x_k: growth by the golden ratio,
 * alternating in sign), so the relaxation must end CF_ERR_DIVERGED once the force passes
 * CF_FORCE_LIMIT (within the cap of 400: 1.6^n from 2e6 2^-133 passes 1e6 near n = 190 at worst).
 * A step allowed below the floor would shrink to K dt^2 = 0.5 and settle. With K = 5e5,
 * K dt_min^2 = 0.5: the floor itself settles, and fire must not diverge there (it ends CF_OK or at
 * the cap). */
static void test_step_floor(cft *t)
{
    static const double stiff[2] = {2e6, 5e5};
    const int nd = cft_node(2, 0, 1), spring = cft_v_index(2, 1, 0, 0);
    const double rest = ldexp(1.0, -100);
    int c;
    for (c = 0; c < 2; c++) {
        cf_scene s;
        cft_sim w;
        cf_sim *sim;
        cf_status st;
        cft_film_scene(&s, 2, 1);
        s.solver = CF_SOLVER_FIRE;
        s.criterion = CF_CRIT_FORCE;
        s.ftol = 1e-300;
        s.max_updates = 400;
        sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != NULL, "init");
        cft_break_by_hand(sim, cft_h_index(2, 0, 1));
        sim->l0[spring] = rest;
        sim->k[spring] = stiff[c];
        sim->y[nd] = rest + ldexp(1.0, -133);
        st = cfi_relax(sim);
        if (c == 0)
            CFT_CHECK(t, st == CF_ERR_DIVERGED && sim->last_relax.updates < 400,
                      "K %g: %s after %lld evaluations (fmax %g), want %s: the floor step "
                      "overshoots", stiff[c], cf_status_name(st),
                      (long long)sim->last_relax.updates, sim->fmax,
                      cf_status_name(CF_ERR_DIVERGED));
        else
            CFT_CHECK(t, st == CF_OK || st == CF_ERR_UPDATE_LIMIT,
                      "K %g: %s after %lld evaluations (fmax %g): the floor step settles",
                      stiff[c], cf_status_name(st), (long long)sim->last_relax.updates, sim->fmax);
        if (t->verbose)
            printf("    K %g: %s after %lld evaluations\n", stiff[c], cf_status_name(st),
                   (long long)sim->last_relax.updates);
        cft_sim_close(&w);
    }
}

/* A 2 x 2 film of two separate oscillators: every horizontal spring and the vertical spring
 * (1, 1)-(1, 2) broken by hand, so that column 0 is a chain of two nodes on the substrate and
 * node (1, 1) hangs on its adhesion spring alone ((1, 2) has no spring); (0, 1) raised by da,
 * (1, 1) by db; fire capped at `cap` evaluations. */
static cf_sim *two_oscillators(cft_sim *w, double da, double db, int64_t cap)
{
    cf_scene s;
    cf_sim *sim;
    int i;
    cft_film_scene(&s, 2, 2);
    s.solver = CF_SOLVER_FIRE;
    s.criterion = CF_CRIT_FORCE;
    s.ftol = 1e-12;
    s.max_updates = cap;
    sim = cft_sim_open(w, &s);
    if (!sim) return NULL;
    for (i = 0; i < sim->n_horizontal; i++) cft_break_by_hand(sim, i);
    cft_break_by_hand(sim, cft_v_index(2, 2, 1, 1));
    sim->y[cft_node(2, 0, 1)] += da;
    sim->y[cft_node(2, 1, 1)] += db;
    return sim;
}

/* The power P = F.v at the start of an update, over the moving nodes in canonical order (as
 * relax_fire.c sums it): the forces and velocities a run capped there left. */
static double fire_power(cf_sim *sim)
{
    const double *vx = cfi_solver_scratch(sim, 0), *vy = cfi_solver_scratch(sim, 1);
    double p = 0.0;
    int n;
    for (n = sim->L; n < sim->nodes; n++) p += sim->fx[n] * vx[n] + sim->fy[n] * vy[n];
    return p;
}

/* FIRE's uphill test is P <= 0 (relax_fire.c: the velocity is "reset to zero whenever it points
 * uphill (power P = F.v <= 0)"), so a power of exactly 0 resets it. The two oscillators of
 * two_oscillators, at different frequencies (the chain's modes and the single spring's), with
 * da and db such that the power at the start of update 16 is exactly 0 in floating point, one
 * oscillator going uphill as much as the other goes down: the two are found by a search over
 * da near 0.1 and db near 0.136 (by bisection on db for a sign change of P at 16, then the
 * doubles around it), and the tie is checked here on the run capped at 16. The reset takes half
 * a step back and sets v = 0, then the kick and the mixing make v = (1 - alpha) F dt + alpha |v|
 * F / |F|: after evaluation 17, v is the force at 16 times one positive factor, at every node
 * (within rounding). Going on downhill instead, v would keep its part along the old velocity. */
static void test_uphill_at_zero_power(cft *t)
{
    const double da = 0x1.a31a4bdba0a12p-4, db = 0x1.1c9490c5e360cp-3;
    double fx[6], fy[6], p, ratio = 0.0, worst = 0.0;
    cft_sim w;
    cf_sim *sim;
    int n, count = 0;
    sim = two_oscillators(&w, da, db, 16);
    CFT_REQUIRE(t, sim != NULL && sim->nodes == 6, "init");
    CFT_REQUIRE(t, cfi_relax(sim) == CF_ERR_UPDATE_LIMIT && sim->last_relax.updates == 16,
                "cap 16: not at the cap");
    p = fire_power(sim);
    for (n = 0; n < 6; n++) {
        fx[n] = sim->fx[n];
        fy[n] = sim->fy[n];
    }
    cft_sim_close(&w);
    CFT_REQUIRE(t, p == 0.0, "not the state meant: P at update 16 is %g", p);
    sim = two_oscillators(&w, da, db, 17);
    CFT_REQUIRE(t, sim != NULL, "init");
    CFT_REQUIRE(t, cfi_relax(sim) == CF_ERR_UPDATE_LIMIT && sim->last_relax.updates == 17,
                "cap 17: not at the cap");
    {
        const double *vx = cfi_solver_scratch(sim, 0), *vy = cfi_solver_scratch(sim, 1);
        for (n = 2; n < 6; n++) {
            const double f[2] = {fx[n], fy[n]}, v[2] = {vx[n], vy[n]};
            int c;
            for (c = 0; c < 2; c++) {
                if (f[c] == 0.0) {
                    if (v[c] != 0.0) worst = 1.0;
                    continue;
                }
                if (count++ == 0)
                    ratio = v[c] / f[c];
                else
                    worst = fmax(worst, fabs(v[c] / f[c] - ratio) / fabs(ratio));
            }
        }
    }
    CFT_CHECK(t, count >= 2 && ratio > 0.0 && worst < 1e-12, "P = 0 at update 16: the velocity "
              "after it is not the force there times one positive factor (v / F %g, off by %g "
              "relative): not reset", ratio, worst);
    cft_sim_close(&w);
}

void suite_fire(cft *t)
{
    cft_run(t, "fire/rejects", CFT_QUICK, test_rejects);
    cft_run(t, "fire/equilibrium", CFT_QUICK, test_equilibrium);
    cft_run(t, "fire/small_force", CFT_QUICK, test_small_force);
    cft_run(t, "fire/readings", CFT_QUICK, test_readings);
    cft_run(t, "fire/inside_workspace", CFT_QUICK, test_inside_workspace);
    cft_run(t, "fire/step_floor", CFT_QUICK, test_step_floor);
    cft_run(t, "fire/uphill_at_zero_power", CFT_QUICK, test_uphill_at_zero_power);
}
