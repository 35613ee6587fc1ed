/* check_fire.c - suite "fire": solver fire (src/core/relax_fire.c), FIRE minimisation for
 * criterion force only, judged by how close it comes to what the paper's scheme computes: the
 * equilibrium of timestep 1 near flow's at its largest stable step in few evaluations, the
 * whole run of golden/small_force with a pinned hash and the paper's break timesteps, and the
 * scenes it refuses. The checks it shares with cg are in util.c. */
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

void suite_fire(cft *t)
{
    cft_run(t, "fire/rejects", CFT_QUICK, test_rejects);
    cft_run(t, "fire/equilibrium", CFT_QUICK, test_equilibrium);
    cft_run(t, "fire/small_force", CFT_QUICK, test_small_force);
}
