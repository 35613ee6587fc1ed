/* check_cg.c - suite "cg": solver cg (src/core/relax_cg.c), nonlinear conjugate gradients for
 * criterion force only, judged by how close it comes to what the paper's scheme computes: the
 * equilibrium of timestep 1 near flow's at its largest stable step in few evaluations, the
 * whole run of golden/small_force with a pinned hash and the paper's break timesteps, and the
 * scenes it refuses. The checks it shares with fire are in util.c. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "runner.h"
#include "scene_file.h"
#include "forces.h"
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

/* A 3 x 1 film built by hand as two compressed chains meeting at the middle node: the left and
 * right sample nodes sit halfway along the lines from the substrate nodes (0, 0) and (2, 0) to
 * the middle node at (1, 1), every spring of a chain with natural length 0.8 against its length
 * sqrt(0.5), and the middle node's adhesion spring stretched to balance both (length 1, natural
 * 1 - sqrt 2 (0.8 - sqrt 0.5)). A compressed chain buckles: the left node moved by eps across its
 * chain feels a small force across it that grows as it moves (negative curvature along F). */
static cf_sim *buckling_chains(cft_sim *w, double eps, int64_t cap, double ftol)
{
    const double l0 = 0.8;
    cf_scene s;
    cf_sim *sim;
    cft_film_scene(&s, 3, 1);
    s.solver = CF_SOLVER_CG;
    s.criterion = CF_CRIT_FORCE;
    s.ftol = ftol;
    s.max_updates = cap > 0 ? cap : 1000;
    sim = cft_sim_open(w, &s);
    if (!sim) return NULL;
    sim->x[cft_node(3, 0, 1)] = 0.5 - eps;
    sim->y[cft_node(3, 0, 1)] = 0.5 + eps;
    sim->x[cft_node(3, 2, 1)] = 1.5;
    sim->y[cft_node(3, 2, 1)] = 0.5;
    sim->l0[cft_h_index(3, 0, 1)] = sim->l0[cft_h_index(3, 1, 1)] = l0;
    sim->l0[cft_v_index(3, 1, 0, 0)] = sim->l0[cft_v_index(3, 1, 2, 0)] = l0;
    sim->l0[cft_v_index(3, 1, 1, 0)] = 1.0 - sqrt(2.0) * (l0 - sqrt(0.5));
    return sim;
}

/* The sample positions after the first `cap` evaluations of cg from buckling_chains(eps) into
 * x, y (3 nodes each), the forces there into fx, fy; the status. ftol 1e-10, or 1e-15 for an
 * eps below 1e-9 (the forces are about 0.26 eps). */
static cf_status chains_after(double eps, int64_t cap, double *x, double *y, double *fx,
                              double *fy)
{
    cft_sim w;
    cf_sim *sim = buckling_chains(&w, eps, cap, eps < 1e-9 ? 1e-15 : 1e-10);
    cf_status st;
    int i;
    if (!sim) return CF_ERR_WORKSPACE;
    st = cap > 0 ? cfi_relax_cg(sim) : (cfi_forces(sim), CF_OK);
    for (i = 0; i < 3; i++) {
        x[i] = sim->x[3 + i];
        y[i] = sim->y[3 + i];
        fx[i] = sim->fx[3 + i];
        fy[i] = sim->fy[3 + i];
    }
    cft_sim_close(&w);
    return st;
}

/* The extrapolation of the line search (relax_cg.c, next_step) where the slope along d did not
 * fall from 0 to the first trial step (negative curvature: the chains buckle, eps = 0.0046):
 * the second trial is 4 times the first, x0 + 4 F0 (the first is 1: max |F0| < 0.1 / 4, so the
 * step cap is not reached). In the third line search of the same relaxation (evaluations 12 to
 * 16) the slope falls from 0.98 s0 to 0.104 s0 between the trials at 4 t and 16 t: the secant
 * through them puts the minimum at about 1.09 times the last trial, and the next trial is 1.1
 * times it, the least step forward. Evaluation counts: this state's, measured; a change to
 * another part of cg moves them and the test says so. */
static void test_line_search_steps(cft *t)
{
    const double eps = 0.0046;
    double x0[3], y0[3], f0x[3], f0y[3], x1[3], y1[3], f1x[3], f1y[3], x2[3], y2[3], gx[3],
        gy[3];
    double s0 = 0.0, s1 = 0.0, fbig = 0.0, worst = 0.0;
    int i;
    CFT_REQUIRE(t, chains_after(eps, 0, x0, y0, f0x, f0y) == CF_OK &&
                       chains_after(eps, 1, x1, y1, f1x, f1y) == CF_ERR_UPDATE_LIMIT &&
                       chains_after(eps, 2, x2, y2, gx, gy) == CF_ERR_UPDATE_LIMIT,
                "chains: runs capped at 1 and 2 evaluations");
    for (i = 0; i < 3; i++) {
        s0 += f0x[i] * f0x[i] + f0y[i] * f0y[i];
        s1 += f1x[i] * f0x[i] + f1y[i] * f0y[i];
        fbig = fmax(fbig, fmax(fabs(f0x[i]), fabs(f0y[i])));
        worst = fmax(worst, fmax(fabs(x1[i] - (x0[i] + f0x[i])), fabs(y1[i] - (y0[i] + f0y[i]))));
        worst = fmax(worst, fmax(fabs(x2[i] - (x0[i] + 4.0 * f0x[i])),
                                 fabs(y2[i] - (y0[i] + 4.0 * f0y[i]))));
    }
    CFT_REQUIRE(t, fbig > 0.0 && fbig < 0.1 / 4.0 && s1 > s0,
                "chains: max |F0| %g (want below 0.025), slope at t = 1 %g of s0 (want > 1)", fbig,
                s1 / s0);
    CFT_CHECK(t, worst < 1e-15, "chains: trials not at t = 1 and t = 4 (off by %g)", worst);
    { /* the third search starts at evaluation 11's point; its trials 14 and 15 */
        double xs[3], ys[3], xa[3], ya[3], xb[3], yb[3], ratio_min = 2.0, ratio_max = 0.0;
        CFT_REQUIRE(t, chains_after(eps, 11, xs, ys, gx, gy) == CF_ERR_UPDATE_LIMIT &&
                           chains_after(eps, 14, xa, ya, gx, gy) == CF_ERR_UPDATE_LIMIT &&
                           chains_after(eps, 15, xb, yb, gx, gy) == CF_ERR_UPDATE_LIMIT,
                    "chains: runs capped at 11, 14, 15 evaluations");
        for (i = 0; i < 3; i++) {
            const double u[2] = {xa[i] - xs[i], ya[i] - ys[i]}, v[2] = {xb[i] - xs[i],
                                                                         yb[i] - ys[i]};
            int c;
            for (c = 0; c < 2; c++)
                if (fabs(u[c]) > 1e-6) {
                    ratio_min = fmin(ratio_min, v[c] / u[c]);
                    ratio_max = fmax(ratio_max, v[c] / u[c]);
                }
        }
        CFT_CHECK(t, fabs(ratio_min - 1.1) < 1e-9 && fabs(ratio_max - 1.1) < 1e-9,
                  "chains: evaluation 15 at %.12g .. %.12g times evaluation 14's step, want 1.1",
                  ratio_min, ratio_max);
    }
}

/* A direction that is not downhill (relax_cg.c: F.d <= 0, restart along F). A 2 x 1 film with
 * k = 2, its horizontal spring broken and node (0, 1) raised by 0.095: one node on one spring,
 * an exact quadratic along y of curvature k. The first search's only trial is its step cap
 * t = 0.1 / |F0| = 1 / (20 * 0.095), where the spring's force is -(k t - 1) = -0.0526 times F0:
 * past the minimum by less than ETA s0, accepted. Then PR+ gives beta = c^2 + c (c = 0.0526)
 * and d = F + beta F0 = c^2 F0, uphill: the restart takes d = F, and the second search's first
 * trial, at the last step, lands at y1 + t F1 (the uphill d would land at y1 + t c^2 F0). */
static void test_restart_uphill(cft *t)
{
    cf_scene s;
    cft_sim w;
    double y[3], f[3];
    int64_t cap;
    cf_status st[3];
    const int nd = cft_node(2, 0, 1);
    cft_film_scene(&s, 2, 1);
    s.k = 2.0;
    s.solver = CF_SOLVER_CG;
    s.criterion = CF_CRIT_FORCE;
    s.ftol = 1e-12;
    for (cap = 0; cap <= 3; cap++) {
        cf_sim *sim;
        s.max_updates = cap == 1 || cap == 2 ? cap : 1000;
        sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != NULL, "init");
        cft_break_by_hand(sim, cft_h_index(2, 0, 1));
        sim->y[nd] = 1.095;
        if (cap < 3) {
            st[cap] = cap ? cfi_relax_cg(sim) : (cfi_forces(sim), CF_OK);
            y[cap] = sim->y[nd];
            f[cap] = sim->fy[nd];
        } else {
            const cf_status end = cfi_relax_cg(sim);
            CFT_CHECK(t, end == CF_OK && fabs(sim->y[nd] - 1.0) < 1e-12,
                      "restart: relaxation ends %s at y = %.17g", cf_status_name(end),
                      sim->y[nd]);
        }
        cft_sim_close(&w);
    }
    CFT_REQUIRE(t, st[1] == CF_ERR_UPDATE_LIMIT && st[2] == CF_ERR_UPDATE_LIMIT,
                "restart: capped runs %s, %s", cf_status_name(st[1]), cf_status_name(st[2]));
    CFT_REQUIRE(t, f[1] * f[0] < 0.0 && fabs(f[1]) <= 0.1 * fabs(f[0]),
                "restart: the first search is not an overshoot within ETA (F0 %g, F1 %g)", f[0],
                f[1]);
    {
        const double step = 0.1 / fabs(f[0]), want = y[1] + step * f[1];
        CFT_CHECK(t, fabs(y[2] - want) < 1e-15,
                  "restart: second search's trial at y = %.17g, want %.17g (along F1)", y[2], want);
    }
}

/* A line search that ends without an acceptance (relax_cg.c: LS_MAX trials) takes its last point
 * and restarts along F there (beta = 0). The buckling chains with eps = 1e-13: max |F0| =
 * 2.6e-14, so the step cap is 3.8e12, and along F0 the slope rises (the chain buckles) all the
 * way: the trials are 1, 4, 16, ..., 4^19 = 2.7e11, and at the 20th, the last, the slope is
 * still 8e9 times s0. The 21st evaluation is the next search's first trial: from the 20th point
 * along its own force F20, at the step cap 0.1 / max |F20|, below the last step. (PR+ there
 * would go on mostly along F0: the slope along it is still positive, so d is downhill and no
 * restart would correct it.) */
static void test_line_search_fails(cft *t)
{
    const double eps = 1e-13, last = 274877906944.0; /* 4^19 */
    double x0[3], y0[3], f0x[3], f0y[3], x20[3], y20[3], f20x[3], f20y[3], x21[3], y21[3],
        gx[3], gy[3];
    double fbig = 0.0, worst20 = 0.0, worst21 = 0.0, tmax;
    int i;
    CFT_REQUIRE(t, chains_after(eps, 0, x0, y0, f0x, f0y) == CF_OK &&
                       chains_after(eps, 20, x20, y20, f20x, f20y) == CF_ERR_UPDATE_LIMIT &&
                       chains_after(eps, 21, x21, y21, gx, gy) == CF_ERR_UPDATE_LIMIT,
                "chains 1e-13: runs capped at 20 and 21 evaluations");
    for (i = 0; i < 3; i++) {
        fbig = fmax(fbig, fmax(fabs(f0x[i]), fabs(f0y[i])));
        worst20 = fmax(worst20, fmax(fabs(x20[i] - (x0[i] + last * f0x[i])),
                                     fabs(y20[i] - (y0[i] + last * f0y[i]))));
    }
    CFT_REQUIRE(t, 0.1 / fbig > last, "chains 1e-13: step cap %g below 4^19", 0.1 / fbig);
    CFT_CHECK(t, worst20 < 1e-15, "chains 1e-13: evaluation 20 not at 4^19 F0 (off by %g)",
              worst20);
    fbig = 0.0;
    for (i = 0; i < 3; i++) fbig = fmax(fbig, fmax(fabs(f20x[i]), fabs(f20y[i])));
    tmax = 0.1 / fbig;
    for (i = 0; i < 3; i++)
        worst21 = fmax(worst21, fmax(fabs(x21[i] - (x20[i] + tmax * f20x[i])),
                                     fabs(y21[i] - (y20[i] + tmax * f20y[i]))));
    CFT_CHECK(t, tmax < last && worst21 < 1e-15,
              "chains 1e-13: evaluation 21 not at x20 + %g F20 (off by %g)", tmax, worst21);
}

/* The step cap: no node moves by more than DMAX = 0.1 in one line search. A 4 x 2 film at rest
 * with node (i, j) pulled by (ux, uy): the first trial step from t = 1 is cut to 0.1 over the
 * largest component of the force, which must be the pulled node's along the pull, so that node
 * moves by exactly 0.1 along it and every other coordinate by less. One evaluation
 * (max_updates = 1) is that trial point. */
static void check_step_cap(cft *t, const char *what, int i, int j, double ux, double uy)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    cf_status st;
    double x0[15], y0[15], dmax = 0.0, dpull, dacross;
    int n, pulled;
    cft_film_scene(&s, 4, 2);
    s.solver = CF_SOLVER_CG;
    s.criterion = CF_CRIT_FORCE;
    s.ftol = 1e-9;
    s.max_updates = 1;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != NULL && sim->nodes <= 15, "init");
    pulled = cft_node(4, i, j);
    sim->x[pulled] += ux;
    sim->y[pulled] += uy;
    for (n = 0; n < sim->nodes; n++) {
        x0[n] = sim->x[n];
        y0[n] = sim->y[n];
    }
    st = cfi_relax(sim);
    CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT, "%s: one evaluation: %s", what, cf_status_name(st));
    for (n = 0; n < sim->nodes; n++) {
        const double u = fabs(sim->x[n] - x0[n]), v = fabs(sim->y[n] - y0[n]);
        if (n != pulled) dmax = u > dmax ? u : v > dmax ? v : dmax;
    }
    dpull = ux != 0.0 ? fabs(sim->x[pulled] - x0[pulled]) : fabs(sim->y[pulled] - y0[pulled]);
    dacross = ux != 0.0 ? fabs(sim->y[pulled] - y0[pulled]) : fabs(sim->x[pulled] - x0[pulled]);
    CFT_CHECK(t, fabs(dpull - 0.1) < 1e-12, "%s: the pulled node moved %.17g along the pull, not "
              "0.1", what, dpull);
    CFT_CHECK(t, dmax < dpull && dacross < dpull,
              "%s: another coordinate moved %.17g, the pulled node %.17g across the pull (along "
              "it %.17g)", what, dmax, dacross, dpull);
    cft_sim_close(&w);
}

/* The top-right node pulled 0.5 to the right: the force there is about (-0.55, -0.11), the
 * largest component of the film's (its left neighbour's is +0.5). */
static void test_step_cap(cft *t) { check_step_cap(t, "pulled right", 3, 2, 0.5, 0.0); }

/* The same from other pulls of 0.5, for max_abs's choice between a node's |dx| and |dy| (a pulled
 * spring of the film at rest has tension 0.5; one of length sqrt(1.25), 0.118, along (1, 0.5) /
 * sqrt(1.25): components 0.1056 and 0.0528):
 * - the top-left node up, to (0, 2.5): the force there is (0.1056, -0.5528), at node (1, 2)
 *   (-0.1056, 0.0528), at node (0, 1) (0, 0.5), none elsewhere. The largest component is a y
 *   whose node's x is larger than the next node's y.
 * - the top-left node to the left, to (-0.5, 2): the mirror of that in x and y, (0.5528,
 *   -0.1056) there, (-0.5, 0) at (1, 2), (-0.0528, 0.1056) at (0, 1): the largest is an x whose
 *   node's y is larger than the previous node's x (0, at the right end of row 1).
 * - node (1, 2) up, to (1, 2.5): (0, -0.6056) there (the two slanted springs' x cancel),
 *   (+-0.1056, 0.0528) at its neighbours in the row, (0, 0.5) at (1, 1): the largest is the y of
 *   a node after one whose x is larger than its y.
 * A cap from any other component than the largest would be 0.1 / 0.5 or less and move the
 * pulled node by 0.11 or more. */
static void test_step_cap_pulls(cft *t)
{
    check_step_cap(t, "top-left node pulled up", 0, 2, 0.0, 0.5);
    check_step_cap(t, "top-left node pulled left", 0, 2, -0.5, 0.0);
    check_step_cap(t, "node (1, 2) pulled up", 1, 2, 0.0, 0.5);
}

/* The one node of cg/line_search_extrapolates (k = 0.1), to ftol 1e-12. */
static void one_node_scene(cf_scene *s)
{
    cft_film_scene(s, 2, 1);
    s->k = 0.1;
    s->solver = CF_SOLVER_CG;
    s->criterion = CF_CRIT_FORCE;
    s->ftol = 1e-12;
    s->max_updates = 1000;
}

/* What a relaxation leaves in last_relax, read against a second run from the same state: the
 * one node of cg/line_search_extrapolates (k = 0.1, 0.01 above rest, the root at the third
 * evaluation), relaxed in n evaluations; the same relaxation capped at n - 1 evaluations must
 * stop there with the update limit, and its last fmax is the full run's fmax_prev, bit for bit
 * (the runs are the same up to there). And from the film at rest (no force): no evaluation, and
 * both readings are the start's fmax, 0. */
static void test_readings(cft *t)
{
    cf_scene s;
    one_node_scene(&s);
    cft_check_readings(t, "cg", &s, 1.01);
}

/* fmax equal to ftol is not below it (relax_cg.c: cg stops at the first evaluation with fmax <
 * ftol, and only that ends a line search early), in two setups of one node on its adhesion spring
 * (a 2 x 1 film, the horizontal spring broken), each with ftol set to the fmax of its first trial
 * exactly (read from a run capped at that one evaluation):
 * - cg/line_search_extrapolates' (k = 0.1, 0.01 above rest, F0 = -0.001; fmax 0.0009 at t = 1):
 *   that trial is neither a stop nor an accepted step (its slope, 0.9 s0, is far from 0), so the
 *   search goes on to its second trial, t = 4, as with any smaller ftol, where fmax is 0.0006 <
 *   ftol: the end, at y0 + 4 F0 after 2 evaluations.
 * - cg/restart_uphill's (k = 2, 0.095 above rest; fmax 0.01 at the step cap t = 0.1 / 0.19):
 *   that trial is an accepted step (an overshoot by 0.0526 s0 < ETA s0) but not the end, so a
 *   second search follows, along F1 from the last step (cg/restart_uphill): y1 + t F1, where
 *   fmax is 0.0526 * 0.01 < ftol, the end after 2 evaluations. */
static void test_ftol_is_strict(cft *t)
{
    static const struct { double k, y0, fmax1; const char *what; } cases[2] = {
        {0.1, 1.01, 0.0009, "extrapolating search"}, {2.0, 1.095, 0.01, "accepted step"}};
    const int nd = cft_node(2, 0, 1);
    int c, run;
    for (c = 0; c < 2; c++) {
        const double y0 = cases[c].y0, f0 = -cases[c].k * (y0 - 1.0);
        cf_scene s;
        double first = 0.0, y1 = 0.0, f1 = 0.0, want = 0.0;
        cft_film_scene(&s, 2, 1);
        s.k = cases[c].k;
        s.solver = CF_SOLVER_CG;
        s.criterion = CF_CRIT_FORCE;
        s.ftol = 1e-12;
        for (run = 0; run < 2; run++) {
            cft_sim w;
            cf_sim *sim;
            cf_status st;
            s.max_updates = run ? 1000 : 1;
            if (run) s.ftol = first;
            sim = cft_sim_open(&w, &s);
            CFT_REQUIRE(t, sim != NULL, "init");
            cft_break_by_hand(sim, cft_h_index(2, 0, 1));
            sim->y[nd] = y0;
            st = cfi_relax_cg(sim);
            if (!run) {
                first = sim->last_relax.fmax_last;
                y1 = sim->y[nd];
                f1 = sim->fy[nd];
                CFT_REQUIRE(t, st == CF_ERR_UPDATE_LIMIT && fabs(first - cases[c].fmax1) < 1e-12,
                            "%s: the first trial: %s, fmax %.17g (want %g)", cases[c].what,
                            cf_status_name(st), first, cases[c].fmax1);
                want = c ? y1 + 0.1 / fabs(f0) * f1 : y0 + 4.0 * f0;
            } else {
                const double e = sim->y[nd] - want;
                CFT_CHECK(t, st == CF_OK && sim->last_relax.updates == 2 && e * e < 1e-28,
                          "%s, ftol = the first trial's fmax: %s after %lld evaluations at y = "
                          "%.17g, want ok after 2 at %.17g", cases[c].what, cf_status_name(st),
                          (long long)sim->last_relax.updates, sim->y[nd], want);
            }
            cft_sim_close(&w);
        }
    }
}

/* cg writes nothing outside its workspace: its old force is the last array of the layout, so a
 * write past it lands in the alignment slack, or past the caller's buffer when the start was
 * rounded up by more than the slack left (as fire/inside_workspace, for cg's arrays). The node of
 * test_readings (a 2 x 1 film: 4 nodes, no padding after the arrays) relaxed by cg in a workspace
 * of exactly cf_workspace_bytes() bytes at each of the 16 alignments of its start, between
 * canaries of 64 bytes that must stay as they were. */
static void test_inside_workspace(cft *t)
{
    cf_scene s;
    one_node_scene(&s);
    cft_check_inside_workspace(t, "cg", &s, 1.01, 3);
}

/* A direction whose slope is exactly 0 is not downhill (relax_cg.c: restart along F where
 * F.d <= 0). One node on one spring, as in cg/restart_uphill (a 2 x 1 film, its horizontal
 * spring broken, node (0, 1) on its adhesion spring alone), but that spring given a natural
 * length of 2^-30 (white box), so that positions near its rest point have a resolution of
 * 2^-82, and the node raised 0.1 above it, with k = 1.4921875: F0 = -0.149, the first trial is
 * the step cap t = 0.1 / |F0| = 1 / k, the rest point but for rounding: F1 = 2.07e-17 = -c F0,
 * c = 1.39e-16, an overshoot within ETA, accepted. PR+ gives beta = c + c^2 and d = F1 + beta F0
 * = c^2 F0, below half an ulp of F1, and at this k (the first of k = 1.25 + i / 1024 with it)
 * relax_cg.c's arithmetic, beta = (F.F - F.g) / g.g and d = F + beta d, done here in the same
 * order from F0 and F1 (read from a run capped at 1), cancels d to exactly 0: F.d = 0. The
 * restart then takes d = F1, and the second search's first trial, at the last step 0.1 / |F0|
 * (its cap 0.1 / |F1| is far above), lands at y1 + F1 0.1 / |F0|, at rest (fmax 0: the end);
 * a d of 0 taken for a search would leave the node at y1. ftol 1e-30, below F1. */
static void test_restart_flat(cft *t)
{
    const int nd = cft_node(2, 0, 1), spring = cft_v_index(2, 1, 0, 0);
    const double rest = 1.0 / 1073741824.0, y0 = rest + 0.1;
    double f0 = 0.0, f1 = 0.0, y1 = 0.0, beta, d;
    cf_status st[3] = {CF_OK, CF_OK, CF_OK};
    int cap;
    cf_scene s;
    cft_film_scene(&s, 2, 1);
    s.solver = CF_SOLVER_CG;
    s.criterion = CF_CRIT_FORCE;
    s.k = 1.4921875;
    s.ftol = 1e-30;
    for (cap = 1; cap <= 2; cap++) {
        cft_sim w;
        cf_sim *sim;
        s.max_updates = cap;
        sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != NULL, "init");
        cft_break_by_hand(sim, cft_h_index(2, 0, 1));
        sim->l0[spring] = rest;
        sim->y[nd] = y0;
        if (cap == 1) {
            cfi_forces(sim);
            f0 = sim->fy[nd];
        }
        st[cap] = cfi_relax_cg(sim);
        if (cap == 1) {
            y1 = sim->y[nd];
            f1 = sim->fy[nd];
        } else {
            const double want = y1 + (0.1 / fabs(f0)) * f1;
            CFT_CHECK(t, st[2] == CF_OK && sim->y[nd] == want && sim->last_relax.updates == 2,
                      "slope 0: %s after %lld evaluations at y %.17g, want the restart's trial "
                      "y1 + F1 0.1 / |F0| = %.17g (y1 %.17g)", cf_status_name(st[2]),
                      (long long)sim->last_relax.updates, sim->y[nd], want, y1);
        }
        cft_sim_close(&w);
        if (cap == 1) {
            beta = (f1 * f1 - f1 * f0) / (f0 * f0);
            d = f1 + beta * f0;
            CFT_REQUIRE(t, st[1] == CF_ERR_UPDATE_LIMIT && f0 < -0.1 && f1 > 0.0 &&
                               f1 < 1e-16 && beta > 0.0 && d == 0.0,
                        "not the state meant: %s, F0 %.17g, F1 %.17g, beta %.17g, d %.17g",
                        cf_status_name(st[1]), f0, f1, beta, d);
        }
    }
}

/* The line search's acceptance |s(t)| <= ETA s0 holds at equality (relax_cg.c: "accepted when
 * |s(t)| <= ETA s0"). Node (0, 1) of a 2 x 1 film on its adhesion spring alone (horizontal
 * spring broken), k = 0.9, at y0 a little above 1.05: F0 = -0.9 (y0 - 1) (Fx = 0: the spring
 * is vertical), the first trial t = 1 (the step cap 0.1 / |F0| is beyond it) lands at y1 = y0
 * + F0, where F1 = -0.9 (y1 - 1) = 0.1 F0, so s(1) = F1 F0 = 0.1 s0 in exact arithmetic. The
 * y0 used is the first double from 1.05 up at which the tie is exact in floating point too,
 * s = F1 F0 == 0.1 (F0 F0), the very sums cg forms (node (1, 1) at rest adds 0), F0 and F1
 * from cfi_forces. Accepted there, the next evaluation starts a new search from y1: PR+ beta =
 * (F1 F1 - F1 F0) / (F0 F0) = 0.01 - 0.1 < 0 is 0, so d = F1, and its first trial is t = 1 again
 * (the last step; 0.1 / |F1| is beyond it): y2 = y1 + F1. Not accepted, cg would extrapolate
 * along F0 from t = 1 instead. */
static void test_accept_at_eta(cft *t)
{
    const int nd = cft_node(2, 0, 1);
    double y0 = 1.05, f0 = 0.0, f1 = 0.0, y1, want;
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    cf_status st;
    int j, found = 0;
    cft_film_scene(&s, 2, 1);
    s.k = 0.9;
    s.solver = CF_SOLVER_CG;
    s.criterion = CF_CRIT_FORCE;
    s.ftol = 1e-12;
    sim = cft_one_node_open(&w, &s, y0);
    CFT_REQUIRE(t, sim != NULL && sim->nodes == 4, "init");
    for (j = 0; j < 1000 && !found; j++, y0 = nextafter(y0, 2.0)) {
        sim->y[nd] = y0;
        (void)cfi_forces(sim);
        f0 = sim->fy[nd];
        CFT_REQUIRE(t, sim->fx[nd] == 0.0 && sim->fx[3] == 0.0 && sim->fy[3] == 0.0 &&
                           fabs(f0) < 0.1, "not the state meant at y0 %.17g", y0);
        sim->y[nd] = y0 + 1.0 * f0;
        (void)cfi_forces(sim);
        f1 = sim->fy[nd];
        found = fabs(f1 * f0) == 0.1 * (f0 * f0);
        if (found) break;
    }
    cft_sim_close(&w);
    CFT_REQUIRE(t, found, "no y0 within 1000 ulps of 1.05 with |s(1)| == ETA s0");
    s.max_updates = 1;
    sim = cft_one_node_open(&w, &s, y0);
    CFT_REQUIRE(t, sim != NULL, "init");
    st = cfi_relax(sim);
    y1 = sim->y[nd];
    CFT_REQUIRE(t, st == CF_ERR_UPDATE_LIMIT && y1 == y0 + f0 && sim->fy[nd] == f1,
                "cap 1: %s at y %.17g, want the trial t = 1 at %.17g", cf_status_name(st), y1,
                y0 + f0);
    cft_sim_close(&w);
    want = y1 + f1;
    s.max_updates = 2;
    sim = cft_one_node_open(&w, &s, y0);
    CFT_REQUIRE(t, sim != NULL, "init");
    st = cfi_relax(sim);
    CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT && sim->y[nd] == want,
              "y0 %.17g, |s(1)| = ETA s0: after 2 evaluations %s at y %.17g, want the new "
              "search's first trial y1 + F1 = %.17g", y0, cf_status_name(st), sim->y[nd], want);
    cft_sim_close(&w);
}

/* cg writes only its own arrays: the positions and forces of the free nodes, the spring forces
 * (the kernel), and its 6 scratch arrays over the free nodes (relax.c; relax_cg.c: direction,
 * line-search origin, old force, each indexed from node L). The workspace layout (lattice.c)
 * puts, in this order, the break history, the widths, the topology's parent and scratch ints,
 * broken, and then the solver's arrays, each a stride of (H + 1) L doubles rounded up to 16
 * bytes. So these bytes are no part of a relaxation and must come out as they went in:
 * - from the history's first unused event (n_breaks) to broken: the unused history, the
 *   widths, parent and scratch (the topology's, written before they are read) and padding;
 * - from the end of broken to the first scratch array (padding);
 * - in each scratch array, row 0 (the substrate: no unknowns) and the stride padding;
 * and l0, k, broken and the substrate's positions must be unchanged. Filled with a canary
 * pattern, then one relaxation: cg/restart_uphill's node (k = 2, 0.095 above rest, the
 * springs to its neighbours broken, every other node at rest), whose second search restarts
 * along F. On a 2 x 1 film (4 nodes: no stride padding, a write one past an array lands in the
 * next one's row 0) and a 3 x 2 film (9 nodes: 8 bytes of padding after each array). */
#define CANARY 0xa5

typedef struct byte_span {
    unsigned char *at;
    size_t len;
} byte_span;

/* The spans above of sim's workspace, into span[]: their count. */
static int no_ones_bytes(const cf_sim *sim, byte_span span[16])
{
    unsigned char *history_free = (unsigned char *)(sim->history + sim->n_breaks);
    unsigned char *broken_end = sim->broken + sim->springs;
    unsigned char *aux = (unsigned char *)sim->solver_scratch;
    const size_t stride = (size_t)sim->solver_stride * sizeof(double);
    const size_t row0 = (size_t)sim->L * sizeof(double);
    const size_t used = (size_t)sim->nodes * sizeof(double);
    int a, count = 0;
    span[count].at = history_free;
    span[count++].len = (size_t)(sim->broken - history_free);
    span[count].at = broken_end;
    span[count++].len = (size_t)(aux - broken_end);
    for (a = 0; a < 6; a++) {
        span[count].at = aux + a * stride;
        span[count++].len = row0;
        span[count].at = aux + a * stride + used;
        span[count++].len = stride - used;
    }
    return count;
}

static void test_writes_own_arrays(cft *t)
{
    static const int films[2][2] = {{2, 1}, {3, 2}};
    int film;
    for (film = 0; film < 2; film++) {
        const int L = films[film][0], H = films[film][1], nd = cft_node(L, 0, 1);
        byte_span span[16];
        unsigned char *kept;
        size_t off, changed = 0;
        int count, i, second_search;
        cf_scene s;
        cft_sim w;
        cf_sim *sim;
        cf_status st;
        cft_film_scene(&s, L, H);
        s.k = 2.0;
        s.solver = CF_SOLVER_CG;
        s.criterion = CF_CRIT_FORCE;
        s.ftol = 1e-12;
        sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != NULL && sim->nodes % 2 == film, "%d x %d: init", L, H);
        cft_break_by_hand(sim, cft_h_index(L, 0, 1));
        if (H > 1) cft_break_by_hand(sim, cft_v_index(L, H, 0, 1));
        sim->y[nd] = 1.095;
        count = no_ones_bytes(sim, span);
        for (i = 0; i < count; i++) memset(span[i].at, CANARY, span[i].len);
        kept = cft_fixed_arrays_copy(sim);
        CFT_REQUIRE(t, kept != NULL, "malloc");
        st = cfi_relax_cg(sim);
        second_search = sim->last_relax.updates >= 2;
        for (i = 0; i < count; i++)
            for (off = 0; off < span[i].len; off++) changed += span[i].at[off] != CANARY;
        CFT_CHECK(t, st == CF_OK && second_search && changed == 0,
                  "%d x %d film: cg %s after %lld evaluations, %lu bytes of canary (no array "
                  "of cg's) changed", L, H, cf_status_name(st),
                  (long long)sim->last_relax.updates, (unsigned long)changed);
        CFT_CHECK(t, cft_fixed_arrays_same(sim, kept),
                  "%d x %d film: cg changed l0, k, broken or the substrate's positions", L, H);
        free(kept);
        cft_sim_close(&w);
    }
}

/* The state of cg/restart_keeps_zero_sign on a 2 x 2 film: node C = (0, 1) at x = -0 with its
 * three springs broken and compressed (natural length 2, length 1); node A = (1, 1) at
 * (1, y0) on its adhesion spring alone (k 32, natural length 1); node B = (1, 2) moved to
 * (2, 1), joined to A by the spring (1, 1)-(1, 2) of stiffness kt and natural length 0.5; every
 * other spring broken. */
static void zero_sign_state(cf_sim *sim, double y0, double kt)
{
    const int L = 2, H = 2, C = cft_node(L, 0, 1), A = cft_node(L, 1, 1), B = cft_node(L, 1, 2);
    const int ab = cft_v_index(L, H, 1, 1);
    const int gone[] = {cft_h_index(L, 0, 1), cft_h_index(L, 0, 2), cft_v_index(L, H, 0, 0),
                        cft_v_index(L, H, 0, 1)};
    int i;
    for (i = 0; i < sim->nodes; i++) {
        sim->x[i] = (double)(i % L);
        sim->y[i] = (double)(i / L);
    }
    for (i = 0; i < 4; i++) {
        cft_break_by_hand(sim, gone[i]);
        sim->l0[gone[i]] = 2.0;
    }
    sim->x[C] = -0.0;
    sim->y[A] = y0;
    sim->x[B] = 2.0;
    sim->y[B] = 1.0;
    sim->k[cft_v_index(L, H, 1, 0)] = 32.0;
    sim->k[ab] = kt;
    sim->l0[ab] = 0.5;
}

/* cg's dot product, over the free nodes in its order. */
static double cg_dot(const cf_sim *sim, const double *ax, const double *ay, const double *bx,
                     const double *by)
{
    double s = 0.0;
    int n;
    for (n = sim->L; n < sim->nodes; n++) s += ax[n] * bx[n] + ay[n] * by[n];
    return s;
}

/* PR+'s restart is steepest descent, d = F bit for bit (relax_cg.c: "beta = 0 is a
 * steepest-descent restart"), also where F.(F - g) / g.g rounds to -0: the direction's +0 and -0
 * are the force's own, and a position of -0 (a checkpoint may carry one) reaches the state hash
 * by its bits. On zero_sign_state's film C's force is -0 in x at every position met: its springs
 * are broken and compressed, c = (0 (len - 2)) / len = -0, so c dx is -0 on the right (dx = 1)
 * and up (dx = +0 - (-0) = +0) and +0 down (dx = -0 - 0 = -0), and F_Cx = ((-0 - 0) + -0) - +0
 * = -0. So the first search (d = F) leaves x_C = -0 + t (-0) = -0. A's first step is
 * the step cap, t = 0.1 / |F_Ay| with F_Ay = -32 (y0 - 1) = -3.2, onto y = 1, where its
 * adhesion spring is slack; y0 is the first double from 1.1 up at which it lands on 1.0 exactly
 * (checked). There the only force left is the kt spring's, now horizontal: +-phi1 in x on A and
 * B, phi1 = kt (1 - 0.5) with kt chosen so that phi1^2 = 150 x 2^-1074, while before the step it
 * was phi0 = phi1 (1.005 - 0.5) / (0.5 x 1.005) (length sqrt(1 + 0.01)), so F.g = 2 fl(phi1
 * phi0) = 302 x 2^-1074 and F.F = 300 x 2^-1074 (both checked, in cg's order): the search is
 * accepted (|s| = F.g far below ETA s0 = 1.024), f = phi1 is above ftol 1e-300, and beta =
 * -2 x 2^-1074 / 10.24 rounds to -0 (checked). The restart's direction is then F, -0 for C,
 * and its first trial (the second evaluation) leaves x_C = -0 + t (-0) = -0. */
static void test_restart_keeps_zero_sign(cft *t)
{
    const int L = 2, C = cft_node(L, 0, 1), A = cft_node(L, 1, 1);
    const double u = 4.9406564584124654e-324, kt = 2.0 * sqrt(150.0 * u);
    double y0 = 1.1, g[2][6], ff = 0.0, fg = 0.0, gg = 0.0, beta = 1.0;
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    cf_status st;
    int j, n, found = 0;
    cft_film_scene(&s, L, 2);
    s.solver = CF_SOLVER_CG;
    s.criterion = CF_CRIT_FORCE;
    s.ftol = 1e-300;
    s.max_updates = 1;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != NULL && sim->nodes == 6, "init");
    for (j = 0; j < 1000 && !found; j++, y0 = nextafter(y0, 2.0)) {
        zero_sign_state(sim, y0, kt);
        (void)cfi_forces(sim);
        for (n = 0; n < 6; n++) g[0][n] = sim->fx[n], g[1][n] = sim->fy[n];
        st = cfi_relax(sim);
        found = st == CF_ERR_UPDATE_LIMIT && sim->y[A] == 1.0;
        if (found) break;
    }
    if (found) {
        ff = cg_dot(sim, sim->fx, sim->fy, sim->fx, sim->fy);
        fg = cg_dot(sim, sim->fx, sim->fy, g[0], g[1]);
        gg = cg_dot(sim, g[0], g[1], g[0], g[1]);
        beta = (ff - fg) / gg;
    }
    cft_sim_close(&w);
    CFT_REQUIRE(t, found, "no y0 within 1000 ulps of 1.1 from which A's first step lands on 1");
    CFT_REQUIRE(t, ff == 300.0 * u && fg == 302.0 * u && gg > 10.0 && beta == 0.0 &&
                       signbit(beta) && cft_same_bits(g[0][C], -0.0),
                "not the state meant: F.F %g u, F.g %g u, g.g %g, beta %g, g_Cx %g", ff / u,
                fg / u, gg, beta, g[0][C]);
    s.max_updates = 2;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != NULL, "init");
    zero_sign_state(sim, y0, kt);
    st = cfi_relax(sim);
    CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT && sim->last_relax.updates == 2 &&
                     cft_same_bits(sim->x[C], -0.0),
              "after the restart's first trial: %s after %lld evaluations, x_C %g (sign bit "
              "%d), want -0: d = F", cf_status_name(st), (long long)sim->last_relax.updates,
              sim->x[C], signbit(sim->x[C]) != 0);
    cft_sim_close(&w);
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
    cft_run(t, "cg/line_search_steps", CFT_QUICK, test_line_search_steps);
    cft_run(t, "cg/restart_uphill", CFT_QUICK, test_restart_uphill);
    cft_run(t, "cg/line_search_fails", CFT_QUICK, test_line_search_fails);
    cft_run(t, "cg/step_cap", CFT_QUICK, test_step_cap);
    cft_run(t, "cg/step_cap_pulls", CFT_QUICK, test_step_cap_pulls);
    cft_run(t, "cg/readings", CFT_QUICK, test_readings);
    cft_run(t, "cg/ftol_is_strict", CFT_QUICK, test_ftol_is_strict);
    cft_run(t, "cg/inside_workspace", CFT_QUICK, test_inside_workspace);
    cft_run(t, "cg/restart_flat", CFT_QUICK, test_restart_flat);
    cft_run(t, "cg/accept_at_eta", CFT_QUICK, test_accept_at_eta);
    cft_run(t, "cg/writes_own_arrays", CFT_QUICK, test_writes_own_arrays);
    cft_run(t, "cg/restart_keeps_zero_sign", CFT_QUICK, test_restart_keeps_zero_sign);
}
