/* check_fire.c - suite "fire": solver fire (src/core/relax_fire.c), FIRE minimisation for
 * criterion force only, judged by how close it comes to what the paper's scheme computes: the
 * equilibrium of timestep 1 near flow's at its largest stable step in few evaluations, the
 * whole run of golden/small_force with a pinned hash and the paper's break timesteps, and the
 * scenes it refuses. The checks it shares with cg are in util.c. */
#include <stdlib.h>
#include <string.h>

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

/* What a relaxation leaves in last_relax, read against a second run from the same state: one
 * node of a 2 x 1 film on its adhesion spring alone (the horizontal spring broken by hand), 0.05
 * above its rest length, relaxed to ftol 1e-10 in n evaluations; the same relaxation capped at
 * n - 1 evaluations must stop there with the update limit, and its last fmax is the full run's
 * fmax_prev, bit for bit (the runs are the same up to there). And from the film at rest. */
static void test_readings(cft *t)
{
    const int nd = cft_node(2, 0, 1);
    cf_scene s;
    double last[2];
    int64_t n[2];
    cf_status st[2];
    int run;
    cft_film_scene(&s, 2, 1);
    s.solver = CF_SOLVER_FIRE;
    s.criterion = CF_CRIT_FORCE;
    s.ftol = 1e-10;
    s.max_updates = 100000;
    for (run = 0; run < 2; run++) {
        cft_sim w;
        cf_sim *sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != NULL, "init");
        cft_break_by_hand(sim, cft_h_index(2, 0, 1));
        sim->y[nd] = 1.05;
        st[run] = cfi_relax_fire(sim);
        n[run] = sim->last_relax.updates;
        last[run] = run ? sim->last_relax.fmax_last : sim->last_relax.fmax_prev;
        cft_sim_close(&w);
        CFT_REQUIRE(t, st[0] == CF_OK && n[0] > 2, "fire: relaxation %s after %lld evaluations",
                    cf_status_name(st[0]), (long long)n[0]);
        s.max_updates = n[0] - 1;
    }
    CFT_CHECK(t, st[1] == CF_ERR_UPDATE_LIMIT && n[1] == n[0] - 1,
              "fire: capped at %lld: %s after %lld", (long long)(n[0] - 1), cf_status_name(st[1]),
              (long long)n[1]);
    CFT_CHECK(t, cft_same_bits(last[0], last[1]),
              "fire: fmax_prev %.17g, but the evaluation before the last had fmax %.17g", last[0],
              last[1]);
    /* at rest (nothing moved) no update is taken and both readings are the start's fmax, 0 */
    {
        cft_sim w;
        cf_sim *sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != NULL, "init");
        sim->last_relax.fmax_prev = sim->last_relax.fmax_last = -1.0;
        st[0] = cfi_relax_fire(sim);
        CFT_CHECK(t, st[0] == CF_OK && sim->last_relax.updates == 0 &&
                         sim->last_relax.fmax_prev == 0.0 && sim->last_relax.fmax_last == 0.0,
                  "fire at rest: %s after %lld updates, fmax_prev %g, fmax_last %g",
                  cf_status_name(st[0]), (long long)sim->last_relax.updates,
                  sim->last_relax.fmax_prev, sim->last_relax.fmax_last);
        cft_sim_close(&w);
    }
}

/* fire writes nothing outside its workspace: its velocities are the last arrays of the layout,
 * so a write past them lands in the alignment slack, or past the caller's buffer when the start
 * was rounded up by more than the slack left. The node of test_readings (a 2 x 1 film: 4 nodes,
 * so no padding after the arrays) relaxed by fire in a workspace of exactly cf_workspace_bytes()
 * bytes at each of the 16 alignments of its start, between canaries of 64 bytes that must stay
 * as they were. */
static void test_inside_workspace(cft *t)
{
    enum { GUARD = 64 };
    const int nd = cft_node(2, 0, 1);
    cf_scene s;
    size_t need = 0, k;
    int off;
    cft_film_scene(&s, 2, 1);
    s.solver = CF_SOLVER_FIRE;
    s.criterion = CF_CRIT_FORCE;
    s.ftol = 1e-10;
    s.max_updates = 100000;
    CFT_REQUIRE(t, cf_workspace_bytes(&s, &need) == CF_OK, "workspace");
    for (off = 0; off < 16; off++) {
        const size_t total = need + 2 * GUARD + 16;
        unsigned char *buf = (unsigned char *)malloc(total);
        cf_sim *sim = NULL;
        cf_status st;
        int intact = 1;
        CFT_REQUIRE(t, buf != NULL, "malloc");
        memset(buf, 0x5a, total);
        CFT_REQUIRE(t, cf_init(&s, buf + GUARD + off, need, &sim) == CF_OK, "offset %d: init", off);
        cft_break_by_hand(sim, cft_h_index(2, 0, 1));
        sim->y[nd] = 1.05;
        st = cfi_relax_fire(sim);
        for (k = 0; k < total; k++)
            if ((k < (size_t)(GUARD + off) || k >= GUARD + off + need) && buf[k] != 0x5a) intact = 0;
        CFT_CHECK(t, st == CF_OK && sim->last_relax.updates > 0 && intact,
                  "offset %d: %s after %lld evaluations, bytes outside the workspace %s", off,
                  cf_status_name(st), (long long)sim->last_relax.updates,
                  intact ? "intact" : "changed");
        free(buf);
    }
}

void suite_fire(cft *t)
{
    cft_run(t, "fire/rejects", CFT_QUICK, test_rejects);
    cft_run(t, "fire/equilibrium", CFT_QUICK, test_equilibrium);
    cft_run(t, "fire/small_force", CFT_QUICK, test_small_force);
    cft_run(t, "fire/readings", CFT_QUICK, test_readings);
    cft_run(t, "fire/inside_workspace", CFT_QUICK, test_inside_workspace);
}
