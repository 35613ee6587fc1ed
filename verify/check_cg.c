/* check_cg.c - suite "cg": solver cg (src/core/relax_cg.c), nonlinear conjugate gradients for
 * criterion force only, judged by how close it comes to what the paper's scheme computes: the
 * equilibrium of timestep 1 near flow's at its largest stable step in few evaluations, the
 * whole run of golden/small_force with a pinned hash and the paper's break timesteps, and the
 * scenes it refuses. The checks it shares with fire are in util.c. */
#include <string.h>

#include "runner.h"
#include "scene_file.h"
#include "util.h"

/* Bound 320 evaluations (measured 224; flow:9999 needs 4383): a CG that lost its conjugacy
 * (beta = 0, steepest descent with a line search) needs far more. */
static void test_equilibrium(cft *t) { cft_check_equilibrium(t, CF_SOLVER_CG, "cg", 320); }

/* The hash is pinned: the same with gcc -O2, -O3 -march=native and clang (docs/performance.md). */
static void test_small_force(cft *t)
{
    cft_check_small_force(t, CF_SOLVER_CG, "cg", 0xc2d2afcd73eb5fd3ull);
}

/* The scenes of a force-only solver are refused on the key that is wrong; a scene file naming
 * cg with criterion force is read; cg's workspace is the paper's plus 6 node arrays. */
static void test_rejects(cft *t)
{
    cf_scene s;
    char err[512];
    cft_check_force_only(t, CF_SOLVER_CG, "cg", 6);
    cf_scene_default(&s);
    CFT_CHECK(t, scene_parse_text("solver = cg\ncriterion = force\n", "t.scene", &s, err,
                                  sizeof err) == 0 && s.solver == CF_SOLVER_CG,
              "solver = cg, criterion = force: '%s'", err);
}

/* Far from equilibrium the line search meets what timestep relaxations never show it (a
 * secant clamped inside its bracket, the step bound tmax): every relaxation still ends at
 * equilibrium or at the cap. Bound 110000 evaluations in all (measured 102971, 60000 of them 12
 * states at the cap of 5000): without the acceptance at tmax, 116623. */
static void test_perturbed(cft *t)
{
    CFT_CHECK(t, cft_check_perturbed(t, CF_SOLVER_CG, "cg", 100, 0.6, 110000) > 50,
              "cg: fewer than 51 of 100 perturbed states relaxed");
}

void suite_cg(cft *t)
{
    cft_run(t, "cg/rejects", CFT_QUICK, test_rejects);
    cft_run(t, "cg/equilibrium", CFT_QUICK, test_equilibrium);
    cft_run(t, "cg/small_force", CFT_QUICK, test_small_force);
    cft_run(t, "cg/perturbed_states", CFT_QUICK, test_perturbed);
}
