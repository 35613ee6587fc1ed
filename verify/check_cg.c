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

/* One node of a 2 x 1 film on its adhesion spring alone (the horizontal spring broken by hand),
 * stiffness k, at height y0: along the spring F(y) = -k (y - 1) exactly, so a line search's
 * slope s(t) is linear in t. cg capped at 1, 2 and 3 evaluations must stop with the update limit
 * at want[0], want[1] and, the third evaluation reaching the root, end (CF_OK) at want[2]. */
static void check_linear_search(cft *t, const char *what, double k, double y0,
                                const double want[3])
{
    const int nd = cft_node(2, 0, 1);
    cf_scene s;
    int64_t cap;
    cft_film_scene(&s, 2, 1);
    s.k = k;
    s.solver = CF_SOLVER_CG;
    s.criterion = CF_CRIT_FORCE;
    s.ftol = 1e-12;
    for (cap = 1; cap <= 3; cap++) {
        cft_sim w;
        cf_sim *sim;
        cf_status st, st_want = cap < 3 ? CF_ERR_UPDATE_LIMIT : CF_OK;
        double e;
        s.max_updates = cap;
        sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != NULL, "init");
        cft_break_by_hand(sim, cft_h_index(2, 0, 1));
        sim->y[nd] = y0;
        st = cfi_relax_cg(sim);
        e = sim->y[nd] - want[cap - 1];
        CFT_CHECK(t, st == st_want && e * e < 1e-28,
                  "%s: after %d evaluations %s at y = %.17g, want %s at %.17g", what, (int)cap,
                  cf_status_name(st), sim->y[nd], cf_status_name(st_want), want[cap - 1]);
        cft_sim_close(&w);
    }
}

/* A line search that extrapolates twice: k = 0.1, 0.01 above rest, s(t) = s0 (1 - 0.1 t), zero
 * at t = 10. The first trial is t = 1; the secant from 0 and 1 reaches 10 but is capped at 4
 * times the last trial; the secant from the last two points, 1 and 4, is exact on a linear
 * slope: the root at the third evaluation. */
static void test_line_search_extrapolates(cft *t)
{
    const double y0 = 1.01, f0 = -0.1 * (y0 - 1.0), want[3] = {y0 + f0, y0 + 4.0 * f0, 1.0};
    check_linear_search(t, "extrapolation", 0.1, y0, want);
}

/* A bracketed secant kept a tenth of the bracket from its low end: k = 20, 0.004 above rest,
 * s(t) = s0 (1 - 20 t), zero at t = 0.05. The first trial, t = 1, overshoots (s = -19 s0); the
 * secant between 0 and 1 is the root, 0.05, but is kept at 0.1 (s = -s0, not accepted); the
 * secant between 0 and 0.1 is 0.05 again, inside [0.01, 0.09]: the root at the third
 * evaluation. */
static void test_line_search_bracket(cft *t)
{
    const double y0 = 1.004, f0 = -20.0 * (y0 - 1.0), want[3] = {y0 + f0, y0 + 0.1 * f0, 1.0};
    check_linear_search(t, "bracket", 20.0, y0, want);
}

/* After a restart the line search measures its slopes against the new direction, in x as in
 * y. Two setups of a 2 x 1 film with one stretch u along a spring: node (0, 1) on its adhesion
 * spring alone, k = 2, u = y - 1 = 0.095 (F = -2 u); or the two sample nodes on their horizontal
 * spring alone (both adhesion springs broken), k = 1, u = x1 - x0 - 1 = 0.19 (F = -u on the
 * right node, +u on the left: u moves at rate 2 along F). Either way u' = -2 u along F with
 * max |F| = 0.19. The first search is capped by the step bound, t0 = 0.1 / 0.19 (u becomes
 * u0 (1 - 2 t0): an overshoot by less than ETA s0, accepted); PR+ then points uphill, so cg
 * restarts along F1 and tries t0 again, which overshoots by less than ETA s0 of the new
 * direction: accepted, and so again along F2. So after 2 and 3 evaluations (the force at the
 * start is not counted) u is u0 (1 - 2 t0)^2 and u0 (1 - 2 t0)^3. */
static void test_restart_slope(cft *t)
{
    const double t0 = 0.1 / 0.19, g = 1.0 - 2.0 * t0;
    int pair, c;
    for (pair = 0; pair < 2; pair++) {
        const double u0 = pair ? 0.19 : 0.095;
        for (c = 0; c < 2; c++) {
            const double want = u0 * g * g * (c ? g : 1.0);
            cf_scene s;
            cft_sim w;
            cf_sim *sim;
            cf_status st;
            double u, e;
            cft_film_scene(&s, 2, 1);
            s.k = pair ? 1.0 : 2.0;
            s.solver = CF_SOLVER_CG;
            s.criterion = CF_CRIT_FORCE;
            s.ftol = 1e-12;
            s.max_updates = 2 + c;
            sim = cft_sim_open(&w, &s);
            CFT_REQUIRE(t, sim != NULL, "init");
            if (pair) {
                cft_break_by_hand(sim, cft_v_index(2, 1, 0, 0));
                cft_break_by_hand(sim, cft_v_index(2, 1, 1, 0));
                sim->x[cft_node(2, 1, 1)] = 1.0 + u0;
            } else {
                cft_break_by_hand(sim, cft_h_index(2, 0, 1));
                sim->y[cft_node(2, 0, 1)] = 1.0 + u0;
            }
            st = cfi_relax_cg(sim);
            u = pair ? sim->x[cft_node(2, 1, 1)] - sim->x[cft_node(2, 0, 1)] - 1.0
                     : sim->y[cft_node(2, 0, 1)] - 1.0;
            e = u - want;
            CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT && e * e < 1e-26,
                      "restart %s: after %d evaluations %s at u = %.17g, want the cap at %.17g",
                      pair ? "in x" : "in y", 2 + c, cf_status_name(st), u, want);
            cft_sim_close(&w);
        }
    }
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
    cft_run(t, "cg/line_search_extrapolates", CFT_QUICK, test_line_search_extrapolates);
    cft_run(t, "cg/restart_slope", CFT_QUICK, test_restart_slope);
    cft_run(t, "cg/line_search_bracket", CFT_QUICK, test_line_search_bracket);
    cft_run(t, "cg/perturbed_states", CFT_QUICK, test_perturbed);
}
