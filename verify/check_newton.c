/* check_newton.c - suite "newton": solver newton (src/core/relax_newton.c), projected-Hessian
 * Newton with a banded Cholesky factorization, for criterion force only, judged by how close it
 * comes to what the paper's scheme computes: equilibria of timestep 1 near flow's at its
 * largest stable step in few evaluations (also for a film taller than wide), whole runs under
 * criterion force with the paper scheme's break history spring for spring, its rejected steps
 * and its stop when the forces can fall no further, and the scenes and states it refuses. White
 * box through sim.h. */
#define _DEFAULT_SOURCE /* mmap's MAP_ANONYMOUS, for newton/workspace_end */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "forces.h" /* white-box: the kernel */
#include "runner.h"
#include "scene_file.h"
#include "util.h"

/* Timestep 1 of the default scene (L = 20, H = 8): newton reaches ftol in few evaluations and
 * ends where flow at its largest stable step ends (the paper scheme's end point,
 * docs/performance.md): at ftol 1e-11 within 1e-9 in at most 40 evaluations; at ftol 1e-7, where
 * the soft modes are not converged and the direction of approach shows, within 2e-6 (measured
 * 8.7e-7, closer than fire and cg: newton's steps are backward-Euler steps of the paper's flow).
 * A Hessian without the projection passes here (at T = 1 every spring is stretched, where the
 * clip does nothing): newton/small_force's pinned hash catches it. */
static void test_newton_equilibrium(cft *t)
{
    static const double tols[] = {1e-11, 1e-7}, bounds[] = {1e-9, 2e-6};
    static const int64_t max_evals[] = {40, 30};
    const int nodes = 9 * 20;
    int k;
    for (k = 0; k < 2; k++) {
        double *fx = 0, *fy = 0, *nx = 0, *ny = 0, f_flow = 0.0, f = 1.0, dx;
        const int64_t ef = cft_equilibrium(CF_SOLVER_FLOW, 9999, tols[k], &fx, &fy, &f_flow);
        const int64_t en = cft_equilibrium(CF_SOLVER_NEWTON, 100, tols[k], &nx, &ny, &f);
        if (ef < 0 || en < 0) {
            CFT_CHECK(t, 0, "ftol %.0e: relaxation failed (flow %lld, newton %lld)", tols[k],
                      (long long)ef, (long long)en);
        } else {
            dx = cft_max_distance(nx, ny, fx, fy, 0, nodes);
            if (t->verbose)
                printf("    newton ftol %.0e: %lld evaluations (flow:9999 %lld), fmax %.2e, dx "
                       "from flow %.3e\n",
                       tols[k], (long long)en, (long long)ef, f, dx);
            CFT_CHECK(t, f < tols[k], "newton: fmax %.3e not below ftol %.0e", f, tols[k]);
            CFT_CHECK(t, dx < bounds[k], "newton, ftol %.0e: end point %.3e from flow's (want < "
                                         "%.0e)", tols[k], dx, bounds[k]);
            CFT_CHECK(t, en <= max_evals[k], "newton, ftol %.0e: %lld evaluations, want <= %lld",
                      tols[k], (long long)en, (long long)max_evals[k]);
        }
        free(fx);
        free(fy);
        free(nx);
        free(ny);
    }
}

/* Whole run of golden/small_force: the paper scheme's break history spring for spring (fire and
 * cg differ at T = 10 and 11), every relaxation ending below ftol, a pinned hash (the same with
 * gcc -O0, -O2, -O3 -march=native, clang -O2 and aarch64 gcc: docs/performance.md) and at most
 * 2500 evaluations (measured 1767). The history also guards the shift floor MU_MIN: a lower
 * floor breaks another spring of a near-tie at T = 24. */
static void test_newton_small_force(cft *t)
{
    static const int times[] = {9, 10, 11, 12, 13, 17, 24};
    static const int springs[] = {33, 44, 34, 43, 35, 42, 36}; /* the paper scheme's */
    cf_scene s;
    cft_sim r;
    cf_result res;
    cf_status st = CF_OK;
    int i, ok, below = 1;
    CFT_REQUIRE(t, cft_load_golden("small_force", &s) == 0, "cannot load small_force");
    s.solver = CF_SOLVER_NEWTON;
    CFT_REQUIRE(t, cft_sim_open(&r, &s), "init");
    while (st == CF_OK && !cf_done(r.sim)) {
        st = cf_step(r.sim);
        if (st == CF_OK && !(r.sim->fmax < s.ftol)) below = 0;
    }
    CFT_CHECK(t, st == CF_OK, "newton: run failed: %s", cf_status_name(st));
    CFT_CHECK(t, below, "newton: a relaxation returned CF_OK with fmax >= ftol");
    cf_result_get(r.sim, &res);
    if (t->verbose) printf("    newton: hash %016llx, %lld evaluations, %d breaks\n",
                           (unsigned long long)res.hash, (long long)res.updates, res.breaks);
    CFT_CHECK(t, res.hash == 0x8ed479d482be0d2bull, "newton: hash %016llx, pinned %016llx",
              (unsigned long long)res.hash, 0x8ed479d482be0d2bull);
    CFT_CHECK(t, res.updates <= 2500, "newton: %lld evaluations, want <= 2500",
              (long long)res.updates);
    ok = r.sim->n_breaks == 7 && r.sim->T == 159;
    for (i = 0; ok && i < 7; i++)
        ok = r.sim->history[i].timestep == times[i] && r.sim->history[i].spring == springs[i];
    CFT_CHECK(t, ok, "newton: %d breaks, %d timesteps: not the paper's springs 33, 44, 34, 43, "
                     "35, 42, 36 at T = 9, 10, 11, 12, 13, 17, 24 in 159 timesteps",
              r.sim->n_breaks, r.sim->T);
    cft_sim_close(&r);
}

/* What newton cannot take (stagnation, slip, fixed_updates: on those keys, also from a scene
 * file), an evaluation cap (CF_ERR_UPDATE_LIMIT after exactly the cap), a NaN, the workspace (the
 * band: 4 + ceil(2 H L (2 min(L, H) + 2) / nodes) node arrays, 36 at L = 20 H = 8), and a Hessian
 * no shift makes positive (white-box: a spring of stiffness -1e13, whose force is still zero at
 * T = 1, so only the factorization sees it: CF_ERR_DIVERGED after 0 evaluations), and one that a
 * moderate shift does (k = -1: the factorization fails at mu = 1, newton raises mu and goes on,
 * and the energy, unbounded below, ends the relaxation with an error, never CF_OK). */
static void test_newton_rejects(cft *t)
{
    cf_scene s;
    const char *field, *why;
    char err[512];
    size_t paper, bytes;
    cft_sim r;
    cf_status st;
    cf_scene_default(&s);
    s.solver = CF_SOLVER_NEWTON; /* default criterion: stagnation */
    CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE &&
                     !strcmp(field, "criterion") && strstr(why, "solver fire, cg or newton"),
              "newton with stagnation accepted");
    s.criterion = CF_CRIT_STAGNATION_REL;
    CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE && !strcmp(field, "criterion"),
              "newton with stagnation_rel accepted");
    s.criterion = CF_CRIT_FORCE;
    CFT_CHECK(t, cf_scene_validate(&s, 0, 0) == CF_OK, "newton, force rejected");
    s.vth = 1e-4;
    CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE && !strcmp(field, "vth") &&
                     strstr(why, "no slip"),
              "newton with slip accepted");
    s.slip_site = CF_SLIP_BOTTOM;
    CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE && !strcmp(field, "vth"),
              "newton with slip on the bottom row accepted");
    s.vth = HUGE_VAL;
    s.slip_site = CF_SLIP_SUBSTRATE;
    s.fixed_updates = 5;
    CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE &&
                     !strcmp(field, "fixed_updates"),
              "newton with fixed_updates accepted");
    s.fixed_updates = 0;
    s.max_updates = 5; /* T = 1 needs 15 */
    CFT_REQUIRE(t, cft_sim_open(&r, &s), "init");
    st = cf_step(r.sim);
    CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT && r.sim->last_relax.updates == 5,
              "newton: evaluation cap 5 gave %s after %lld", cf_status_name(st),
              (long long)r.sim->last_relax.updates);
    cft_sim_close(&r);
    s.max_updates = 1000000000;
    CFT_REQUIRE(t, cft_sim_open(&r, &s), "init");
    r.sim->x[s.L + 3] = strtod("nan", 0); /* white-box: a NaN position in row 1 */
    CFT_CHECK(t, cf_step(r.sim) == CF_ERR_NAN, "newton: NaN position not CF_ERR_NAN");
    cft_sim_close(&r);
    CFT_REQUIRE(t, cft_sim_open(&r, &s), "init");
    r.sim->k[r.sim->n_horizontal + 2 * s.L + 5] = -1e13; /* white-box: vertical, row 2 to 3 */
    st = cf_step(r.sim);
    CFT_CHECK(t, st == CF_ERR_DIVERGED && r.sim->last_relax.updates == 0,
              "newton, k = -1e13: %s after %lld evaluations, want diverged after 0",
              cf_status_name(st), (long long)r.sim->last_relax.updates);
    cft_sim_close(&r);
    s.max_updates = 2000;
    CFT_REQUIRE(t, cft_sim_open(&r, &s), "init");
    r.sim->k[r.sim->n_horizontal + 2 * s.L + 5] = -1.0;
    st = cf_step(r.sim);
    CFT_CHECK(t, st != CF_OK && st != CF_ERR_DONE, "newton, k = -1: %s, want an error",
              cf_status_name(st));
    cft_sim_close(&r);
    cf_scene_default(&s);
    CFT_CHECK(t, scene_parse_text("solver = newton\n", "t.scene", &s, err, sizeof err) != 0 &&
                     strstr(err, "criterion") && strstr(err, "solver fire, cg or newton"),
              "scene file with solver = newton, stagnation: '%s'", err);
    cf_scene_default(&s);
    CFT_CHECK(t, scene_parse_text("solver = newton\ncriterion = force\nvth = 1e-4\n", "t.scene", &s,
                                  err, sizeof err) != 0 && strstr(err, "vth") &&
                     strstr(err, "newton"),
              "scene file with solver = newton and slip: '%s'", err);
    cf_scene_default(&s);
    CFT_CHECK(t, scene_parse_text("solver = newton\ncriterion = force\n", "t.scene", &s, err,
                                  sizeof err) == 0 && s.solver == CF_SOLVER_NEWTON,
              "solver = newton, criterion = force: '%s'", err);
    s.solver = CF_SOLVER_PAPER;
    CFT_REQUIRE(t, cf_workspace_bytes(&s, &paper) == CF_OK, "workspace");
    s.solver = CF_SOLVER_NEWTON;
    CFT_CHECK(t, cfi_newton_scratch_arrays(20, 8) == 36 && cfi_newton_scratch_arrays(80, 12) == 4 + 48 &&
                     cfi_newton_scratch_arrays(8, 20) == 39,
              "newton arrays %d (L20 H8), %d (L80 H12), %d (L8 H20): want 36, 52, 39",
              cfi_newton_scratch_arrays(20, 8), cfi_newton_scratch_arrays(80, 12),
              cfi_newton_scratch_arrays(8, 20));
    CFT_CHECK(t, cf_workspace_bytes(&s, &bytes) == CF_OK && bytes == paper + 36 * 1440,
              "newton workspace %zu, want paper's %zu + 36 * 1440", bytes, paper);
}


/* A film taller than wide (L = 4, H = 6) numbers its unknowns row by row (the band is then
 * 2 L + 1 wide, not 2 H + 1): T = 1 at ftol 1e-11 within 1e-9 of flow:9999's end point. */
static void test_newton_tall_film(cft *t)
{
    cf_scene s;
    cft_sim a, b;
    double dx;
    cft_film_scene(&s, 4, 6);
    s.criterion = CF_CRIT_FORCE;
    s.ftol = 1e-11;
    s.solver = CF_SOLVER_FLOW;
    s.flow_m = 9999;
    CFT_REQUIRE(t, cft_sim_open(&a, &s), "init");
    s.solver = CF_SOLVER_NEWTON;
    CFT_REQUIRE(t, cft_sim_open(&b, &s), "init");
    CFT_REQUIRE(t, cf_step(a.sim) == CF_OK && cf_step(b.sim) == CF_OK, "step failed");
    dx = cft_max_dx(a.sim, b.sim);
    if (t->verbose)
        printf("    L4 H6: newton %lld evaluations, flow:9999 %lld, dx %.3e\n",
               (long long)b.sim->last_relax.updates, (long long)a.sim->last_relax.updates, dx);
    CFT_CHECK(t, b.sim->fmax < 1e-11 && dx < 1e-9 && b.sim->last_relax.updates <= 40,
              "L4 H6: fmax %.2e, dx %.3e from flow, %lld evaluations (want < 1e-11, < 1e-9, <= 40)",
              b.sim->fmax, dx, (long long)b.sim->last_relax.updates);
    cft_sim_close(&a);
    cft_sim_close(&b);
}

/* An ftol below what rounding lets the forces reach (T = 1 of the default scene stalls at
 * fmax 2.6e-15): every step is rejected, mu grows past MU_MAX and newton must stop at once with
 * CF_ERR_DIVERGED, not run on to max_updates, reporting the max force of the positions it
 * restored, not of the rejected trial. */
static void test_newton_stall(cft *t)
{
    cf_scene s;
    cft_sim r;
    cf_status st;
    double f_restored;
    cf_scene_default(&s);
    s.solver = CF_SOLVER_NEWTON;
    s.criterion = CF_CRIT_FORCE;
    s.ftol = 1e-15;
    s.max_updates = 100000;
    CFT_REQUIRE(t, cft_sim_open(&r, &s), "init");
    st = cf_step(r.sim);
    f_restored = sqrt(cfi_forces(r.sim)); /* the forces at the positions it left */
    if (t->verbose)
        printf("    ftol 1e-15: %s after %lld evaluations, fmax %.3e (restored point %.3e)\n",
               cf_status_name(st), (long long)r.sim->last_relax.updates, r.sim->fmax, f_restored);
    CFT_CHECK(t, st == CF_ERR_DIVERGED, "ftol 1e-15: %s, want CF_ERR_DIVERGED", cf_status_name(st));
    CFT_CHECK(t, r.sim->last_relax.updates < 1000, "ftol 1e-15: %lld evaluations before giving up",
              (long long)r.sim->last_relax.updates);
    CFT_CHECK(t, r.sim->fmax == f_restored, "reported fmax %.17g, at the positions %.17g",
              r.sim->fmax, f_restored);
    cft_sim_close(&r);
}

/* Whole run of the L = 20, H = 8 golden film under criterion force at dt = 0.2 (bench-solvers'
 * L20H8_force): the paper scheme's 14 breaks, spring for spring (from a paper-scheme run;
 * docs/performance.md), in at most 30000 evaluations (measured 24754, the paper's 29647817). */
static void test_newton_l20h8_force(cft *t)
{
    static const int times[] = {11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 25, 32};
    static const int springs[] = {152, 171, 2, 4, 6, 170, 169, 168, 167, 166, 12, 25, 159, 153};
    cf_scene s;
    cft_sim r;
    int i, ok;
    CFT_REQUIRE(t, cft_load_golden("l20h8_dried", &s) == 0, "cannot load l20h8_dried");
    s.criterion = CF_CRIT_FORCE;
    s.dt = 0.2;
    s.solver = CF_SOLVER_NEWTON;
    CFT_REQUIRE(t, cft_sim_open(&r, &s), "init");
    CFT_CHECK(t, cf_run(r.sim) == CF_OK, "newton: run failed");
    if (t->verbose)
        printf("    L20H8 force newton: %lld evaluations, %d breaks, %d timesteps\n",
               (long long)r.sim->updates, r.sim->n_breaks, r.sim->T);
    ok = r.sim->n_breaks == 14 && r.sim->T == 164;
    for (i = 0; ok && i < 14; i++)
        ok = r.sim->history[i].timestep == times[i] && r.sim->history[i].spring == springs[i];
    CFT_CHECK(t, ok, "newton: %d breaks in %d timesteps, not the paper scheme's 14 in 164",
              r.sim->n_breaks, r.sim->T);
    CFT_CHECK(t, r.sim->updates <= 30000, "newton: %lld evaluations, want <= 30000",
              (long long)r.sim->updates);
    cft_sim_close(&r);
}

/* newton's rejected step (rho <= 0: back to the point before the step, mu <- mu nu, nu <- 2 nu).
 * It needs a special state: K+ is the exact Hessian for stretched springs and stiffer than it
 * for compressed ones, so over a step of at most DMAX = 0.1 on springs about 1 long the model
 * errs only at third order, and ordinary films never reject a step. A spring much shorter than
 * a step does: near its natural length it has no transverse stiffness in K+, but moved across
 * by h >> its length it costs k h^2 / 2. The state: a film drying at the edge of the range
 * (b = 7.6793, r = 3: the top layer dries to 0.0095 at T = 1), L = 12, H = 2, breaks until
 * stable, the sixth relaxation of T = 1 (after top-row springs 13, 19, 15, 16, 17 broke, as in
 * a cf_step run): the top row is in pieces with springs 0.01 long, where newton rejects steps.
 * Checked from outside: the relaxation from that state is redone with every cap c = 1..N (N the
 * evaluations of the full relaxation), which stops after exactly c evaluations at the positions
 * the solver holds then (a rejected trial stops with them already restored). A rejected trial
 * and the evaluation that restores the forces leave the positions of evaluation c - 1 bit for
 * bit, so each rejection shows as two caps in a row with the same positions: runs of equal
 * positions of even length (both evaluations counted), at least one run, and the restoring
 * evaluation reproduces the force bits of the point it returned to. Cap N - 1:
 * CF_ERR_UPDATE_LIMIT; cap N: CF_OK below ftol (recomputed from the positions), the full run's
 * end bit for bit. End point: flow:9999 from the same state ends at the same energy (relative
 * 1e-8), row 1 within 5e-5 of it and the top row within 3e-2: the top row's pieces hang from
 * row 1 on springs at their natural lengths and swing freely, so where they stop depends on the
 * path (docs/model.md, Springs and the force scale: the lattice is floppy). */
static void test_newton_rejected_step(cft *t)
{
    static const int first_breaks[] = {13, 19, 15, 16, 17};
    cf_scene s;
    cft_sim r, w;
    cf_sim *sim;
    double *p = 0, *fl = 0, *sx, *sy, e_newton, e_flow, dx_row1 = 0.0, dx_top = 0.0;
    int i, sat, nodes, stall = 0, rejections = 0, bad_runs = 0, restore_bits = 1, caps_ok = 1;
    int64_t c, n_full;
    cf_status st;
    cft_film_scene(&s, 12, 2);
    s.b = 7.6793;
    s.r = 3.0;
    s.criterion = CF_CRIT_FORCE;
    s.breaks = CF_BREAK_UNTIL_STABLE;
    s.solver = CF_SOLVER_NEWTON;
    s.max_updates = 20000; /* T = 1 needs at most 1023 a relaxation: a stuck solver fails fast */
    CFT_REQUIRE(t, cf_scene_validate(&s, 0, 0) == CF_OK, "scene rejected");
    /* what a real run breaks at T = 1 (the state below is one cf_step passes through) */
    CFT_REQUIRE(t, cft_sim_open(&w, &s), "init");
    CFT_CHECK(t, cf_step(w.sim) == CF_OK && w.sim->n_breaks > 5, "T = 1: %d breaks",
              w.sim->n_breaks);
    for (i = 0; i < 5 && i < w.sim->n_breaks; i++)
        CFT_CHECK(t, w.sim->history[i].spring == first_breaks[i] && w.sim->history[i].timestep == 1,
                  "cf_step: break %d is spring %d at T = %d, want %d at 1", i,
                  w.sim->history[i].spring, w.sim->history[i].timestep, first_breaks[i]);
    cft_sim_close(&w);
    /* white-box: T = 1 by hand as cf_step does it (dry, relax, break, relax, ...) up to the
     * sixth relaxation */
    CFT_REQUIRE(t, cft_sim_open(&r, &s), "init");
    sim = r.sim;
    nodes = sim->nodes;
    sim->T = 1;
    cfi_drying_apply(sim, 1, &sat);
    for (i = 0; i < 5; i++) {
        int b;
        CFT_REQUIRE(t, cfi_relax(sim) == CF_OK, "relaxation %d failed", i);
        b = cfi_break_candidate(sim);
        CFT_REQUIRE(t, b == first_breaks[i], "break %d: spring %d, want %d", i, b,
                    first_breaks[i]);
        cfi_break_spring(sim, b);
    }
    sx = malloc(2 * sizeof(double) * (size_t)nodes);
    CFT_REQUIRE(t, sx, "out of memory");
    sy = sx + nodes;
    memcpy(sx, sim->x, sizeof(double) * (size_t)nodes);
    memcpy(sy, sim->y, sizeof(double) * (size_t)nodes);
    st = cfi_relax(sim);
    n_full = sim->last_relax.updates;
    CFT_CHECK(t, st == CF_OK && cft_max_force_from_positions(sim) < s.ftol && sim->fmax < s.ftol,
              "newton: %s, fmax %.3e (from positions %.3e), ftol %.0e", cf_status_name(st),
              sim->fmax, cft_max_force_from_positions(sim), s.ftol);
    if (st != CF_OK || n_full < 1 || n_full > 1000) {
        CFT_CHECK(t, 0, "newton: %lld evaluations", (long long)n_full);
        free(sx);
        cft_sim_close(&r);
        return;
    }
    /* positions (x then y) and fmax_last after c evaluations, c = 0..n_full */
    p = malloc(sizeof(double) * 2 * (size_t)nodes * (size_t)(n_full + 1));
    fl = malloc(sizeof(double) * (size_t)(n_full + 1));
    if (!p || !fl) {
        CFT_CHECK(t, 0, "out of memory");
        free(p);
        free(fl);
        free(sx);
        cft_sim_close(&r);
        return;
    }
    for (c = 0; c <= n_full; c++) {
        double *q = p + 2 * (size_t)nodes * (size_t)c;
        memcpy(sim->x, sx, sizeof(double) * (size_t)nodes);
        memcpy(sim->y, sy, sizeof(double) * (size_t)nodes);
        sim->sc.max_updates = c; /* 0 is below the scene's range: set in the private copy */
        st = cfi_relax(sim);
        if (st != (c < n_full ? CF_ERR_UPDATE_LIMIT : CF_OK) || sim->last_relax.updates != c) {
            if (caps_ok) CFT_CHECK(t, 0, "newton, cap %lld: %s after %lld evaluations",
                                   (long long)c, cf_status_name(st),
                                   (long long)sim->last_relax.updates);
            caps_ok = 0;
        }
        memcpy(q, sim->x, sizeof(double) * (size_t)nodes);
        memcpy(q + nodes, sim->y, sizeof(double) * (size_t)nodes);
        fl[c] = sim->last_relax.fmax_last;
    }
    CFT_CHECK(t, sim->fmax < s.ftol && cft_max_force_from_positions(sim) < s.ftol,
              "newton, cap N: fmax %.3e (from positions %.3e)", sim->fmax,
              cft_max_force_from_positions(sim));
    /* runs of caps whose positions are those of the cap before, bit for bit */
    for (c = 1; c <= n_full + 1; c++) {
        const int same = c <= n_full && !memcmp(p + 2 * (size_t)nodes * (size_t)c,
                                                p + 2 * (size_t)nodes * (size_t)(c - 1),
                                                sizeof(double) * 2 * (size_t)nodes);
        if (same) {
            stall++;
            continue;
        }
        if (stall) {
            const int64_t back = c - 1 - stall; /* the point the trials returned to */
            if (stall % 2) bad_runs++;
            rejections += stall / 2;
            if (memcmp(&fl[c - 1], &fl[back], sizeof(double))) restore_bits = 0;
            if (t->verbose)
                printf("    rejected: evaluations %lld..%lld leave the positions of %lld "
                       "(fmax there %.6e, after the restore %.6e)\n",
                       (long long)(back + 1), (long long)(c - 1), (long long)back, fl[back],
                       fl[c - 1]);
        }
        stall = 0;
    }
    CFT_CHECK(t, rejections >= 1, "newton: no rejected step (no cap stops where the cap before "
                                  "it stopped): the state no longer exercises the branch, or "
                                  "every step is accepted");
    CFT_CHECK(t, bad_runs == 0, "newton: %d runs of equal positions of odd length (a rejected "
                                "trial or its restoring evaluation not counted)", bad_runs);
    CFT_CHECK(t, restore_bits, "newton: the evaluation after a rejection does not give the force "
                               "bits of the point it returned to");
    CFT_CHECK(t, !memcmp(sim->x, p + 2 * (size_t)nodes * (size_t)n_full,
                         sizeof(double) * (size_t)nodes) &&
                     !memcmp(sim->y, p + 2 * (size_t)nodes * (size_t)n_full + nodes,
                             sizeof(double) * (size_t)nodes),
              "newton: cap N does not end where the full relaxation ended");
    /* the same state relaxed by flow at its largest stable step */
    e_newton = cft_energy(sim);
    memcpy(sim->x, sx, sizeof(double) * (size_t)nodes);
    memcpy(sim->y, sy, sizeof(double) * (size_t)nodes);
    sim->sc.solver = CF_SOLVER_FLOW;
    sim->sc.flow_m = 9999;
    sim->sc.max_updates = 1000000; /* needs 10859 */
    st = cfi_relax(sim);
    CFT_CHECK(t, st == CF_OK, "flow:9999: %s", cf_status_name(st));
    e_flow = cft_energy(sim);
    {
        const double *nx = p + 2 * (size_t)nodes * (size_t)n_full, *ny = nx + nodes;
        dx_row1 = cft_max_distance(nx, ny, sim->x, sim->y, sim->L, 2 * sim->L);
        dx_top = cft_max_distance(nx, ny, sim->x, sim->y, 2 * sim->L, nodes);
    }
    if (t->verbose)
        printf("    newton %lld evaluations, %d rejections; flow:9999 %lld: energy %.10e vs "
               "%.10e, dx row 1 %.3e, top row %.3e\n",
               (long long)n_full, rejections, (long long)sim->last_relax.updates, e_newton,
               e_flow, dx_row1, dx_top);
    CFT_CHECK(t, fabs(e_newton - e_flow) < 1e-8 * e_flow, "newton: energy %.12e, flow %.12e",
              e_newton, e_flow);
    CFT_CHECK(t, dx_row1 < 5e-5 && dx_top < 3e-2, "newton: end point %.3e (row 1), %.3e (top "
              "row) from flow's (want < 5e-5, < 3e-2)", dx_row1, dx_top);
    free(p);
    free(fl);
    free(sx);
    cft_sim_close(&r);
}

/* An L x H film with every natural length l0, relaxed by newton (criterion force) to ftol: the
 * prestressed state the noise-floor tests move a node of. NULL (the failure reported) when it
 * cannot be built or relaxed; r is closed then. */
static cf_sim *prestressed_film(cft *t, cft_sim *r, int L, int H, double l0, double ftol)
{
    cf_scene s;
    cf_sim *sim;
    int i;
    cft_film_scene(&s, L, H);
    s.solver = CF_SOLVER_NEWTON;
    s.criterion = CF_CRIT_FORCE;
    s.ftol = ftol;
    s.max_updates = 1000;
    if (!(sim = cft_sim_open(r, &s))) return NULL;
    for (i = 0; i < sim->springs; i++) sim->l0[i] = l0;
    if (cfi_relax(sim) != CF_OK) {
        cft_fail(t, __FILE__, __LINE__, "relaxation to %g", ftol);
        cft_sim_close(r);
        return NULL;
    }
    return sim;
}

/* Steps below the rounding of the energy (relax_newton.c: pred <= NOISE E, judged on the sum of
 * squared forces instead). An 8 x 2 film with every natural length 0.8, relaxed to ftol 1e-12,
 * holds E = 3.1e-4 (NOISE E = 3e-17); its last node moved by 1e-9, the forces are about 1e-9
 * and a step moves the nodes by about as much, so it can change E by about 1e-18, which the
 * sum does not resolve (measured: 10 of the 11 steps to ftol 1e-14 are decided on the forces).
 * Newton must converge as it does above the floor: CF_OK below 1e-14 in at most 20
 * evaluations (measured 11). Judged on the energy's noise, steps are rejected at random and mu
 * grows. */
static void test_newton_noise_floor(cft *t)
{
    cft_sim r;
    cf_sim *sim;
    cf_status st;
    double e;
    CFT_REQUIRE(t, (sim = prestressed_film(t, &r, 8, 2, 0.8, 1e-12)) != NULL, "8 x 2 film");
    e = cft_energy(sim);
    CFT_REQUIRE(t, e > 1e-4, "energy %g: too small for the test", e);
    sim->sc.ftol = 1e-14;
    sim->x[sim->nodes - 1] += 1e-9;
    st = cfi_relax(sim);
    if (t->verbose)
        printf("    noise floor: E %.3g, %s after %lld evaluations, fmax %.3g\n", e,
               cf_status_name(st), (long long)sim->last_relax.updates, sim->last_relax.fmax_last);
    CFT_CHECK(t, st == CF_OK && sim->last_relax.fmax_last < 1e-14 &&
                     sim->last_relax.updates <= 20,
              "noise floor: %s after %lld evaluations, fmax %g", cf_status_name(st),
              (long long)sim->last_relax.updates, sim->last_relax.fmax_last);
    cft_sim_close(&r);
}

/* The noise floor of a film whose energy is well above 1: the 40 x 8 film with every natural
 * length 0.3 (E 47 once relaxed to ftol 1e-8), one node moved by D = 1e-8 .. 1e-6 and relaxed
 * again. Where the predicted decrease is below the rounding of the energy sum (1e-13 E), the
 * energy change is noise and newton judges a step by the forces instead: back under ftol within
 * 8 evaluations (measured at most 4). */
static void test_newton_noise_floor_high_energy(cft *t)
{
    static const double moves[] = {1e-8, 3e-8, 1e-7, 3e-7, 1e-6};
    size_t c;
    for (c = 0; c < sizeof moves / sizeof moves[0]; c++) {
        cft_sim r;
        cf_sim *sim;
        cf_status st;
        double e;
        CFT_REQUIRE(t, (sim = prestressed_film(t, &r, 40, 8, 0.3, 1e-8)) != NULL, "40 x 8 film");
        e = cft_energy(sim);
        sim->x[sim->nodes - 1] += moves[c];
        st = cfi_relax(sim);
        if (t->verbose)
            printf("    D %g: E %.3g, %s after %lld evaluations\n", moves[c], e,
                   cf_status_name(st), (long long)sim->last_relax.updates);
        CFT_CHECK(t, e > 10.0 && st == CF_OK && sim->last_relax.updates <= 8,
                  "D %g: E %.3g, %s after %lld evaluations, want ok within 8", moves[c], e,
                  cf_status_name(st), (long long)sim->last_relax.updates);
        cft_sim_close(&r);
    }
}

/* The scene of the films these tests set by hand: L x H, newton under criterion force, ftol
 * 1e-10. */
static void newton_scene(cf_scene *s, int L, int H)
{
    cft_film_scene(s, L, H);
    s->solver = CF_SOLVER_NEWTON;
    s->criterion = CF_CRIT_FORCE;
    s->ftol = 1e-10;
}

/* The 2 x 1 film of the hand-made Levenberg-Marquardt steps below: free nodes A (node 2) and B
 * (node 3) at (0, ya) and (1, ya) over the substrate nodes P (0, 0) and Q (1, 0), the adhesion
 * springs P-A and Q-B of natural length la (at rest when ya = la), the spring A-B of lh, every
 * k = 1. */
static cf_sim *mirror_film(cft_sim *r, double la, double lh, double ya)
{
    cf_scene s;
    cf_sim *sim;
    newton_scene(&s, 2, 1);
    if (!(sim = cft_sim_open(r, &s))) return NULL;
    sim->x[2] = 0.0;
    sim->y[2] = ya;
    sim->x[3] = 1.0;
    sim->y[3] = ya;
    sim->l0[cft_h_index(2, 0, 1)] = lh;
    sim->l0[cft_v_index(2, 1, 0, 0)] = la;
    sim->l0[cft_v_index(2, 1, 1, 0)] = la;
    return sim;
}

/* Energy of a mirror_film state with A at (xa, ya) and B at (1 - xa, ya): the two adhesion
 * springs and A-B, 1 - 2 xa long. */
static double mirror_energy(double la, double lh, double xa, double ya)
{
    const double da = sqrt(xa * xa + ya * ya) - la, dab = 1.0 - 2.0 * xa - lh;
    return da * da + 0.5 * dab * dab;
}

/* One step of newton as relax_newton.c's header states it (MU_MIN = 0.01, DMAX = 0.1), computed
 * independently for a mirror_film state, which each step keeps (A's step s, B's its mirror
 * image): the force on A is F = -(|A| - la) u + (1 - 2 xa - lh) (1, 0), u = A / |A|; A's rows
 * of (K+ + mu I) s = F are (Bp + mu I) s + Bab (s - s_B) = F with Bp the projected block of
 * P-A and Bab = diag(1, 1 - lh / len) that of the horizontal A-B, and s - s_B = (2 sx, 0): the
 * 2 x 2 system (Bp + diag(2 + mu, mu)) s = F, solved by Cramer's rule. s.K+.s spring by
 * spring: 2 s.Bp.s (both adhesion springs) + 4 sx^2 (A-B, stretched by 2 sx along its axis).
 * Returns rho (the step taken when rho > 0, as newton accepts it), *mu updated. */
static double mirror_lm_step(double la, double lh, double *xa, double *ya, double *mu)
{
    const double len = sqrt(*xa * *xa + *ya * *ya), ux = *xa / len, uy = *ya / len;
    const double tr = 1.0 - la / len, tp = tr > 0.0 ? tr : 0.0;
    const double bxx = ux * ux + tp * (1.0 - ux * ux), byy = uy * uy + tp * (1.0 - uy * uy);
    const double bxy = (1.0 - tp) * ux * uy;
    const double m11 = bxx + 2.0 + *mu, m22 = byy + *mu, det = m11 * m22 - bxy * bxy;
    const double fx = -(len - la) * ux + (1.0 - 2.0 * *xa - lh), fy = -(len - la) * uy;
    const double sx = (fx * m22 - bxy * fy) / det, sy = (m11 * fy - bxy * fx) / det;
    const double d = sqrt(sx * sx + sy * sy), t = d > 0.1 ? 0.1 / d : 1.0;
    const double fs = 2.0 * (fx * sx + fy * sy);
    const double sks = 2.0 * (bxx * sx * sx + 2.0 * bxy * sx * sy + byy * sy * sy) + 4.0 * sx * sx;
    const double pred = t * fs - 0.5 * t * t * sks;
    const double nx = *xa + t * sx, ny = *ya + t * sy;
    const double rho = (mirror_energy(la, lh, *xa, *ya) - mirror_energy(la, lh, nx, ny)) / pred;
    if (rho > 0.0) {
        const double c = 2.0 * rho - 1.0, shrink = 1.0 - c * c * c;
        *mu *= shrink > 1.0 / 3.0 ? shrink : 1.0 / 3.0;
        if (*mu < 0.01) *mu = 0.01;
        *xa = nx;
        *ya = ny;
    }
    return rho;
}

/* newton's Levenberg-Marquardt steps and mu updates against a computation by hand. A
 * mirror_film state with A at (0, ya): A-B is 1 long, stretched by d = 1 - lh; each adhesion
 * spring, along y, is stretched by e = ya - la. F_A = (d, -e), F_B = (-d, -e), and in K+ the
 * adhesion block is Bp = diag(tp, 1), tp = 1 - la / ya (0 at rest). The mirror steps solve
 * (Bp + diag(2 + mu, mu)) s_A = F_A (mirror_lm_step's comment): at mu = MU_START = 1,
 * s_A = (d / (3 + tp), -e / 2), below DMAX (t = 1). pred = F.s - s.K+.s / 2 with
 * s.K+.s = 2 s_A.Bp.s_A + 4 sx^2; act = E - E' with E = (|A| - la)^2 + (1 - 2 xa - lh)^2 / 2.
 * Each state puts A after the step on a Pythagorean triple, so |A| is exact there:
 *   la 0.018, ya 0.018, lh 0.76 (d 0.24): s_A = (0.08, 0), A' = (0.08, 0.018), |A'| = 0.082
 *     (9, 40, 41); pred = 0.0384 - 0.0256 / 2 = 0.0256, E = 0.0288 -> 0.08^2 / 2 + 0.064^2 =
 *     0.007296, act = 0.021504, rho = 0.84, mu <- 1 - (2 rho - 1)^3 = 0.685568, above 2/3;
 *   la 0.025, ya 0.025, lh 0.82 (d 0.18): s_A = (0.06, 0), A' = (0.06, 0.025), |A'| = 0.065
 *     (5, 12, 13); pred = 0.0216 - 0.0144 / 2 = 0.0144, E = 0.0162 -> 0.0018 + 0.0016,
 *     act = 0.0128, rho = 8/9, mu <- 386/729 = 0.529, between the 1/3 clip and 2/3;
 *   la 0.018, ya 0.024, lh 0.766 (d 0.234, e 0.006, tp 1/4): s_A = (0.072, -0.003),
 *     A' = (0.072, 0.021), |A'| = 0.075 (24, 7, 25); F.s = 2 (0.234 0.072 + 0.006 0.003) =
 *     0.033732, s.K+.s = 2 (0.072^2 / 4 + 0.003^2) + 4 0.072^2 = 0.023346, pred = 0.022059;
 *     E = 0.006^2 + 0.234^2 / 2 = 0.027414 -> 0.057^2 + 0.09^2 / 2 = 0.007299, act = 0.020115,
 *     rho = 0.9119, mu <- 0.441: the y-force enters F.s here;
 *   la 0.0225, ya 0.0225, lh 0.625 (d 0.375): s_A = (0.125, 0), beyond DMAX: t = 0.8, A' =
 *     (0.1, 0.0225), |A'| = 0.1025 (9, 40, 41); pred = t F.s - t^2 s.K+.s / 2 = 0.8 0.09375 -
 *     0.64 0.0625 / 2 = 0.055, E = 0.0703125 -> 0.175^2 / 2 + 0.08^2 = 0.0217125,
 *     act = 0.0486, rho = 0.8836, mu <- 0.548;
 *   the first state shrunk by lambda = 2^-22 / 0.24 (d = 2^-22, la = 0.075 2^-22): lengths
 *     scale by lambda, energies by lambda^2, so rho = 0.84 and mu <- 0.685568 again, but E is
 *     2.8e-14 and pred 2.3e-14, far above NOISE E and below NOISE times anything near 0.5;
 *   la 0.084, ya 0.084, lh 0.76 (d 0.24): s_A = (0.08, 0), A' = (0.08, 0.084), |A'| = 0.116
 *     (20, 21, 29); pred 0.0256, act = 0.0256 - 0.032^2 = 0.024576, rho = 0.96, c = 0.92,
 *     1 - c^3 = 0.2213: mu <- 1/3, the clip;
 *   la 0.065, ya 0.065, lh 0.784 (d 0.216): s_A = (0.072, 0), |A'| = 0.097 (65, 72, 97);
 *     pred 0.020736, act = 0.020736 - 0.032^2 = 0.019712, rho = 0.9506, 1 - c^3 = 0.268:
 *     mu <- 1/3, the clip, from just above 1/4.
 * In the first two the swing of the short adhesion springs, which K+ (no transverse stiffness at
 * their natural length) does not see, is what makes rho < 1. mirror_lm_step, the same steps
 * computed independently (a 2 x 2 system by symmetry, s.K+.s spring by spring), must give
 * these numbers from the start, and the solver's positions after caps 1, 2 and 3 must be its
 * iterates (within 1e-12; steps 2 and 3 are accepted there, rho 0.99) and mirror images
 * (B = (1 - xa, ya)). The second step shows the mu after the first: mu 1/3 instead moves A by
 * 3e-3 more in y. Fails on Nielsen's shrink as 1 - c (mu 1/3 after step 1 in every state), on
 * the energy as 1.5 sum for 0.5 sum (rho 2.52, 2.67, 2.74: mu 1/3), on F.s dropped from pred
 * (pred 0.5 mu s.s: rho 3.36, 3.56, 3.87: mu 1/3), on the clip compared with 2/3 (the second and
 * third states), on F.s taking fy times the x step (the third: rho 0.931, mu 0.360), on
 * pred's t^2 as t (the fourth: pred 0.04375, rho 1.11, mu 1/3) and on the energy sum starting
 * at 1 (the fifth: E + 0.5 puts pred below NOISE E, the step is judged on the forces with rho 1:
 * mu 1/3) and on the clip compared with 1/6 or 1/4 (the sixth: mu 0.2213; the seventh: 0.268). */
static void test_newton_lm_steps_by_hand(cft *t)
{
    static const struct {
        double la, ya, lh, ax, ay, act, pred; /* the state; A after step 1, act, pred by hand */
        double tol; /* of rho and mu by hand: the fifth's energies round at 1e-16 / 1e-7 */
    } cases[] = {{0.018, 0.018, 0.76, 0.08, 0.018, 0.021504, 0.0256, 1e-13},
                 {0.025, 0.025, 0.82, 0.06, 0.025, 0.0128, 0.0144, 1e-13},
                 {0.018, 0.024, 0.766, 0.072, 0.021, 0.020115, 0.022059, 1e-13},
                 {0.0225, 0.0225, 0.625, 0.1, 0.0225, 0.0486, 0.055, 1e-13},
                 {0.075 * 0x1p-22, 0.075 * 0x1p-22, 1.0 - 0x1p-22, 0x1p-22 / 3.0, 0.075 * 0x1p-22,
                  0.021504 / (0.24 * 0.24) * 0x1p-44, 0.0256 / (0.24 * 0.24) * 0x1p-44, 1e-8},
                 {0.084, 0.084, 0.76, 0.08, 0.084, 0.024576, 0.0256, 1e-13},
                 {0.065, 0.065, 0.784, 0.072, 0.065, 0.019712, 0.020736, 1e-13}};
    size_t k;
    for (k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        const double la = cases[k].la, lh = cases[k].lh, rho_hand = cases[k].act / cases[k].pred;
        const double c_hand = 2.0 * rho_hand - 1.0, shrink = 1.0 - c_hand * c_hand * c_hand;
        const double mu_hand = shrink > 1.0 / 3.0 ? shrink : 1.0 / 3.0;
        double xa = 0.0, ya = cases[k].ya, mu = 1.0, rho;
        int c;
        rho = mirror_lm_step(la, lh, &xa, &ya, &mu);
        CFT_CHECK(t, fabs(rho - rho_hand) < cases[k].tol && fabs(mu - mu_hand) < cases[k].tol &&
                         fabs(xa - cases[k].ax) < 1e-15 && fabs(ya - cases[k].ay) < 1e-15,
                  "state %d, reference step 1: rho %.17g, mu %.17g, A (%.17g, %.17g), want "
                  "%.17g, %.17g, (%g, %g)", (int)k, rho, mu, xa, ya, rho_hand, mu_hand,
                  cases[k].ax, cases[k].ay);
        xa = 0.0;
        ya = cases[k].ya;
        mu = 1.0;
        for (c = 1; c <= 3; c++) {
            cft_sim r;
            cf_sim *sim;
            cf_status st;
            double ex;
            CFT_REQUIRE(t, (sim = mirror_film(&r, la, lh, cases[k].ya)) != NULL, "2 x 1 film");
            rho = mirror_lm_step(la, lh, &xa, &ya, &mu);
            CFT_CHECK(t, rho > 0.5, "state %d, reference step %d: rho %g, not an accepted step",
                      (int)k, c, rho);
            sim->sc.max_updates = c;
            st = cfi_relax(sim);
            ex = fabs(sim->x[2] - xa) + fabs(sim->y[2] - ya) + fabs(sim->x[3] - (1.0 - xa)) +
                 fabs(sim->y[3] - ya);
            if (t->verbose)
                printf("    state %d, cap %d: A (%.15f, %.15f), reference (%.15f, %.15f), rho "
                       "%.6f, mu after %.6f\n", (int)k, c, sim->x[2], sim->y[2], xa, ya, rho,
                       mu);
            CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT && sim->last_relax.updates == c,
                      "state %d, cap %d: %s after %lld evaluations", (int)k, c,
                      cf_status_name(st), (long long)sim->last_relax.updates);
            CFT_CHECK(t, ex < 1e-12, "state %d, cap %d: A (%.17g, %.17g), B (%.17g, %.17g): want "
                                     "A (%.17g, %.17g) and B its mirror image (differences %.3g)",
                      (int)k, c, sim->x[2], sim->y[2], sim->x[3], sim->y[3], xa, ya, ex);
            cft_sim_close(&r);
        }
    }
}

/* "Stops at the first force evaluation with fmax < ftol" (relax_newton.c), strictly: with ftol
 * equal to the max force after the first step of mirror_film(0.018, 0.76, 0.018) (taken from a
 * cap-1 run, the same bits a second run computes; by hand F_A = -0.064 (0.08, 0.018) / 0.082 +
 * (0.08, 0) = (1.44 / 82) (1, -0.8), |F_A| = 0.0224890), newton must not stop there but go on to
 * CF_OK with fmax below it, after more than one evaluation. Fails on `f <= tol` after a step
 * (CF_OK at fmax = ftol). */
static void test_newton_stops_strictly_below_ftol(cft *t)
{
    cft_sim r;
    cf_sim *sim;
    cf_status st;
    double f1;
    CFT_REQUIRE(t, (sim = mirror_film(&r, 0.018, 0.76, 0.018)) != NULL, "2 x 1 film");
    sim->sc.max_updates = 1;
    st = cfi_relax(sim);
    f1 = sim->last_relax.fmax_last;
    cft_sim_close(&r);
    CFT_REQUIRE(t, st == CF_ERR_UPDATE_LIMIT && fabs(f1 - 1.44 / 82.0 * sqrt(1.64)) < 1e-15,
                "cap 1: %s, fmax %.17g (by hand 0.0224890)", cf_status_name(st), f1);
    CFT_REQUIRE(t, (sim = mirror_film(&r, 0.018, 0.76, 0.018)) != NULL, "2 x 1 film");
    sim->sc.ftol = f1;
    sim->sc.max_updates = 1000;
    st = cfi_relax(sim);
    if (t->verbose)
        printf("    ftol %.17g: %s after %lld evaluations, fmax %.17g\n", f1, cf_status_name(st),
               (long long)sim->last_relax.updates, sim->last_relax.fmax_last);
    CFT_CHECK(t, st == CF_OK && sim->last_relax.updates > 1 && sim->last_relax.fmax_last < f1 &&
                     sim->fmax < f1,
              "ftol = the first step's fmax %.17g: %s after %lld evaluations, fmax %.17g", f1,
              cf_status_name(st), (long long)sim->last_relax.updates, sim->last_relax.fmax_last);
    cft_sim_close(&r);
}

/* A relaxation that takes no step still leaves its readings (sim.h: fmax_prev "= first if 0
 * updates"): a film at rest (the 2 x 1 lattice as built, every force 0, below ftol at once) and
 * mirror_film(0.018, 0.76, 0.018) with a cap of 0 (CF_ERR_UPDATE_LIMIT before any step; fmax 0.24
 * by hand) must record 0 updates and fmax_first = fmax_prev = fmax_last, whatever the record held
 * before (set to -1). Fails on newton not setting prev before its loop. */
static void test_newton_readings_without_steps(cft *t)
{
    int c;
    for (c = 0; c < 2; c++) {
        cft_sim r;
        cf_sim *sim;
        cf_status st;
        const double want = c ? 0.24 : 0.0;
        if (c) {
            CFT_REQUIRE(t, (sim = mirror_film(&r, 0.018, 0.76, 0.018)) != NULL, "2 x 1 film");
            sim->sc.max_updates = 0; /* below the scene's range: the private copy */
        } else {
            cf_scene s;
            cft_film_scene(&s, 2, 1);
            s.solver = CF_SOLVER_NEWTON;
            s.criterion = CF_CRIT_FORCE;
            CFT_REQUIRE(t, (sim = cft_sim_open(&r, &s)) != NULL, "2 x 1 film");
        }
        sim->last_relax.fmax_first = sim->last_relax.fmax_prev = sim->last_relax.fmax_last = -1.0;
        st = cfi_relax(sim);
        CFT_CHECK(t, st == (c ? CF_ERR_UPDATE_LIMIT : CF_OK) && sim->last_relax.updates == 0 &&
                         fabs(sim->last_relax.fmax_first - want) < 1e-15 &&
                         sim->last_relax.fmax_prev == sim->last_relax.fmax_first &&
                         sim->last_relax.fmax_last == sim->last_relax.fmax_first,
                  "%s: %s after %lld, fmax first %.17g, prev %.17g, last %.17g (want %g)",
                  c ? "cap 0" : "at rest", cf_status_name(st),
                  (long long)sim->last_relax.updates, sim->last_relax.fmax_first,
                  sim->last_relax.fmax_prev, sim->last_relax.fmax_last, want);
        cft_sim_close(&r);
    }
}

/* After a relaxation capped at one evaluation (st its status): the update limit after exactly
 * 1, with A = (want[0], want[1]) and B = (want[2], want[3]) to 1e-15 (a sum of the four
 * differences). */
static void check_one_step(cft *t, const char *what, const cf_sim *sim, cf_status st,
                           const double want[4])
{
    const double ex = fabs(sim->x[2] - want[0]) + fabs(sim->y[2] - want[1]) +
                      fabs(sim->x[3] - want[2]) + fabs(sim->y[3] - want[3]);
    if (t->verbose)
        printf("    %s: %s after %lld, A (%.17g, %.17g), B (%.17g, %.17g), off by %.3g\n", what,
               cf_status_name(st), (long long)sim->last_relax.updates, sim->x[2], sim->y[2],
               sim->x[3], sim->y[3], ex);
    CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT && sim->last_relax.updates == 1 && ex < 1e-15,
              "%s, cap 1: %s after %lld, A (%.17g, %.17g), B (%.17g, %.17g): want A (%.17g, "
              "%.17g), B (%.17g, %.17g)", what, cf_status_name(st),
              (long long)sim->last_relax.updates, sim->x[2], sim->y[2], sim->x[3], sim->y[3],
              want[0], want[1], want[2], want[3]);
}

/* A factorization that fails is retried with mu * MU_RAISE = 10 mu (relax_newton.c): the step
 * after it is that of the raised shift. mirror_film(0.018, 0.76, 0.018) with A-B's stiffness -1
 * (white-box): its x block in K+ is -1 [[1, -1], [-1, 1]] (u = (1, 0)), the adhesion springs at
 * rest add nothing in x, so at mu = 1 the first pivot (A's x) is 1 - 1 = 0 < mu / 2 and the
 * factorization fails; at mu = 10 the x rows are [[9, 1], [1, 9]] s = F = (-0.24, 0.24) (the
 * spring pushes A and B apart: k (len - l0) = -0.24), s_A = (-0.24 / 8, 0) = (-0.03, 0), below
 * DMAX, and the step is accepted (the energy, unbounded below, falls: act = 0.0159 > 0). After a
 * cap of 1: CF_ERR_UPDATE_LIMIT after 1 evaluation (the failed factorization evaluates nothing),
 * A = (-0.03, 0.018), B = (1.03, 0.018). Fails on MU_RAISE 5 (mu 5 factors: s_A = -0.24 / 3 =
 * -0.08). */
static void test_newton_factorization_retry(cft *t)
{
    cft_sim r;
    cf_sim *sim;
    cf_status st;
    CFT_REQUIRE(t, (sim = mirror_film(&r, 0.018, 0.76, 0.018)) != NULL, "2 x 1 film");
    sim->k[cft_h_index(2, 0, 1)] = -1.0;
    sim->sc.max_updates = 1;
    st = cfi_relax(sim);
    {
        static const double want[4] = {-0.03, 0.018, 1.03, 0.018};
        check_one_step(t, "k -1", sim, st, want);
    }
    cft_sim_close(&r);
}

/* Every evaluation newton counts is a point of the trace (include/clayfilm.h, TRACING): with
 * every = 1 the records of a timestep are at updates 1, 2, ..., its count, one each, none lost,
 * the evaluations of rejected steps and the ones that restore the forces after them included.
 * The timestep: T = 1 of newton/rejected_step's film (L = 12, H = 2, b = 7.6793, r = 3, breaks
 * until stable), whose relaxations reject steps (that test shows it). Fails on the restoring
 * evaluation not passing its point (the record of its count then made one later). */
static void test_newton_trace_every_evaluation(cft *t)
{
    enum { CAP = 50000 };
    cf_scene s;
    cft_sim r;
    cf_trace_record *rec_buf = malloc(sizeof(cf_trace_record) * CAP);
    const cf_trace_record *rec;
    size_t n = 0, i, bad = 0;
    uint64_t lost = 1;
    cf_status st;
    CFT_REQUIRE(t, rec_buf != NULL, "out of memory");
    cft_film_scene(&s, 12, 2);
    s.b = 7.6793;
    s.r = 3.0;
    s.criterion = CF_CRIT_FORCE;
    s.breaks = CF_BREAK_UNTIL_STABLE;
    s.solver = CF_SOLVER_NEWTON;
    s.max_updates = 20000;
    if (!cft_sim_open(&r, &s)) {
        free(rec_buf);
        CFT_REQUIRE(t, 0, "init");
    }
    CFT_CHECK(t, cf_trace_set(r.sim, rec_buf, CAP, 1) == CF_OK, "trace_set");
    st = cf_step(r.sim);
    rec = cf_trace_take(r.sim, &n, &lost);
    CFT_CHECK(t, st == CF_OK && lost == 0 && (int64_t)n == r.sim->updates && n > 0,
              "T = 1: %s, %lu records for %lld evaluations, %llu lost", cf_status_name(st),
              (unsigned long)n, (long long)r.sim->updates, (unsigned long long)lost);
    for (i = 0; i < n; i++)
        if (rec[i].timestep != 1 || rec[i].update != (int64_t)i + 1) {
            if (!bad)
                CFT_CHECK(t, 0, "record %lu: timestep %d, update %lld, want 1, %lu",
                          (unsigned long)i, rec[i].timestep, (long long)rec[i].update,
                          (unsigned long)i + 1);
            bad++;
        }
    if (t->verbose)
        printf("    T = 1: %lu records, %lld evaluations, %lu out of place\n", (unsigned long)n,
               (long long)r.sim->updates, (unsigned long)bad);
    cft_sim_close(&r);
    free(rec_buf);
}

/* Rejected steps in a row raise mu by nu = 2, 4, 8, ... (relax_newton.c: mu <- mu nu,
 * nu <- 2 nu): after k of them mu has grown by 2^(k (k + 1) / 2). Where the forces can fall no
 * further (mirror_film(0.018, 0.76, 0.018) with ftol 1e-30, below any force rounding leaves)
 * every step is rejected from some point on until mu passes MU_MAX = 1e12, and the relaxation
 * ends with CF_ERR_DIVERGED. From mu >= MU_MIN = 0.01, k = 10 rejections reach
 * 0.01 2^55 = 3.6e14 > 1e12, so the final run of rejections is at most 10 (a constant nu = 2
 * would need k >= 40 from any mu below 1e0). Found from outside, as newton/rejected_step does:
 * the relaxation redone with every cap c = 1..N (N its evaluations) stops at the positions the
 * solver holds after c evaluations; the last accepted step is the last c whose positions differ
 * from those of c - 1, and the N - c evaluations after it are the final run: k trials and the
 * k - 1 evaluations that restore the forces between them (the last trial ends the relaxation),
 * 2 k - 1. Fails on nu not doubling. */
static void test_newton_rejections_double_nu(cft *t)
{
    cft_sim r;
    cf_sim *sim;
    cf_status st;
    double xa, ya, xb, yb;
    int64_t n_full, c, last_change = 0;
    CFT_REQUIRE(t, (sim = mirror_film(&r, 0.018, 0.76, 0.018)) != NULL, "2 x 1 film");
    sim->sc.ftol = 1e-30; /* below the scene's range: the private copy */
    sim->sc.max_updates = 100000;
    st = cfi_relax(sim);
    n_full = sim->last_relax.updates;
    cft_sim_close(&r);
    CFT_REQUIRE(t, st == CF_ERR_DIVERGED && n_full > 1 && n_full < 1000,
                "ftol 1e-30: %s after %lld evaluations, want CF_ERR_DIVERGED", cf_status_name(st),
                (long long)n_full);
    xa = 0.0, ya = 0.018, xb = 1.0, yb = 0.018;
    for (c = 1; c <= n_full; c++) {
        CFT_REQUIRE(t, (sim = mirror_film(&r, 0.018, 0.76, 0.018)) != NULL, "2 x 1 film");
        sim->sc.ftol = 1e-30;
        sim->sc.max_updates = c;
        st = cfi_relax(sim);
        if (sim->x[2] != xa || sim->y[2] != ya || sim->x[3] != xb || sim->y[3] != yb)
            last_change = c;
        xa = sim->x[2], ya = sim->y[2], xb = sim->x[3], yb = sim->y[3];
        cft_sim_close(&r);
        if (c < n_full && st != CF_ERR_UPDATE_LIMIT) {
            CFT_CHECK(t, 0, "cap %lld: %s", (long long)c, cf_status_name(st));
            return;
        }
    }
    if (t->verbose)
        printf("    ftol 1e-30: %lld evaluations, the last accepted step at %lld: a final run "
               "of %lld evaluations\n", (long long)n_full, (long long)last_change,
               (long long)(n_full - last_change));
    CFT_CHECK(t, (n_full - last_change) % 2 == 1 && n_full - last_change <= 2 * 10 - 1,
              "ftol 1e-30: %lld evaluations after the last accepted step (want 2 k - 1, k <= "
              "10 rejections)", (long long)(n_full - last_change));
}

/* "A factorization that meets a pivot below mu/2 ... is retried" (relax_newton.c): a pivot of
 * exactly mu / 2 is not below it, and the step is taken at that mu. The state, every number a
 * power of 2 or a sum of few (exact in binary): mirror_film(0.0625, 0.96875, 0.0625) with A-B's
 * stiffness -1/2 and Q-B's natural length 1/64 (white-box); every spring lies along an axis, so
 * K+ has no xy terms and x and y solve apart. A-B (u = (1, 0), t = 1 - 31/32 = 1/32): x block
 * -1/2, y block -1/64; P-A at rest (t = 0): y 1; Q-B stretched (t = 1 - 1/4 = 3/4): x 3/4, y 1.
 * At mu = 1 the x rows are [[1/2, 1/2], [1/2, 5/4]]: the first pivot, A's x, is 1 - 1/2 =
 * 1/2 = mu / 2 exactly; the next, B's x, 5/4 - 1/2 = 3/4. Forces: A-B pushes, k (len - l0) =
 * -1/64: F_A = (-1/64, 0), F_B = (1/64, -3/64) (Q-B pulls B down by 1/16 - 1/64). x: det 3/8,
 * s_Ax = (-5/256 - 1/128) / (3/8) = -7/96, s_Bx = (1/128 + 1/128) / (3/8) = 1/24; y: the rows
 * [[127/64, 1/64], [1/64, 127/64]], det 63/16, s_Ay = (3/4096) / (63/16) = 1/5376,
 * s_By = -(381/4096) / (63/16) = -127/5376. Every node moves less than DMAX (t = 1) and the
 * energy falls (the pushing spring lengthens by 0.115), so after a cap of 1 A = (-7/96,
 * 1/16 + 1/5376), B = (1 + 1/24, 1/16 - 127/5376). Fails on a pivot of mu / 2 taken as a
 * failure (`s > mu / 2`: the step at mu = 10). */
static void test_newton_pivot_at_half_mu(cft *t)
{
    cft_sim r;
    cf_sim *sim;
    cf_status st;
    CFT_REQUIRE(t, (sim = mirror_film(&r, 0.0625, 0.96875, 0.0625)) != NULL, "2 x 1 film");
    sim->k[cft_h_index(2, 0, 1)] = -0.5;
    sim->l0[cft_v_index(2, 1, 1, 0)] = 0.015625;
    sim->sc.max_updates = 1;
    st = cfi_relax(sim);
    {
        const double want[4] = {-7.0 / 96.0, 0.0625 + 1.0 / 5376.0, 1.0 + 1.0 / 24.0,
                                0.0625 - 127.0 / 5376.0};
        check_one_step(t, "pivot mu / 2", sim, st, want);
    }
    cft_sim_close(&r);
}

/* A 2 x 1 film computed densely: nodes P (0, 0), Q (1, 0) fixed, A, B free; springs A-B, P-A,
 * Q-B (the canonical order of a 2 x 1 film: horizontal, then the adhesion springs). */
typedef struct dense_film {
    double p[4];        /* xa, ya, xb, yb */
    double l0[3], k[3]; /* A-B, P-A, Q-B */
} dense_film;

/* Spring s's ends: (*ia, *ib) the unknown indices of its nodes' x (-1: fixed), d = b - a. */
static void dense_spring(const dense_film *f, const double *p, int s, int *ia, int *ib, double *dx,
                         double *dy)
{
    static const double fixed_x[3] = {0.0, 0.0, 1.0};
    (void)f;
    if (s == 0) {
        *ia = 0;
        *ib = 2;
        *dx = p[2] - p[0];
        *dy = p[3] - p[1];
    } else {
        *ia = -1;
        *ib = s == 1 ? 0 : 2;
        *dx = p[*ib] - fixed_x[s];
        *dy = p[*ib + 1];
    }
}

static double dense_energy(const dense_film *f, const double *p)
{
    double e = 0.0, dx, dy, d;
    int s, ia, ib;
    for (s = 0; s < 3; s++) {
        dense_spring(f, p, s, &ia, &ib, &dx, &dy);
        d = sqrt(dx * dx + dy * dy) - f->l0[s];
        e += 0.5 * f->k[s] * d * d;
    }
    return e;
}

/* Forces F (= -grad E) and K+ (docs: relax_newton.c's header) at p. */
static void dense_model(const dense_film *f, const double *p, double F[4], double K[4][4])
{
    int s, i, j, ia, ib;
    for (i = 0; i < 4; i++) {
        F[i] = 0.0;
        for (j = 0; j < 4; j++) K[i][j] = 0.0;
    }
    for (s = 0; s < 3; s++) {
        double dx, dy, len, u[2], tr, blk[2][2];
        dense_spring(f, p, s, &ia, &ib, &dx, &dy);
        len = sqrt(dx * dx + dy * dy);
        u[0] = dx / len;
        u[1] = dy / len;
        tr = 1.0 - f->l0[s] / len;
        if (tr < 0.0) tr = 0.0;
        for (i = 0; i < 2; i++)
            for (j = 0; j < 2; j++)
                blk[i][j] = f->k[s] * (u[i] * u[j] + tr * ((i == j) - u[i] * u[j]));
        for (i = 0; i < 2; i++) {
            const double fi = f->k[s] * (len - f->l0[s]) * u[i]; /* pulls b towards a */
            F[ib + i] -= fi;
            if (ia >= 0) F[ia + i] += fi;
            for (j = 0; j < 2; j++) {
                K[ib + i][ib + j] += blk[i][j];
                if (ia >= 0) {
                    K[ia + i][ia + j] += blk[i][j];
                    K[ia + i][ib + j] -= blk[i][j];
                    K[ib + i][ia + j] -= blk[i][j];
                }
            }
        }
    }
}

/* x <- A^-1 b, Gaussian elimination with partial pivoting (A is destroyed). */
static void dense_solve(double A[4][4], double b[4])
{
    int i, j, k;
    for (k = 0; k < 4; k++) {
        int piv = k;
        for (i = k + 1; i < 4; i++)
            if (fabs(A[i][k]) > fabs(A[piv][k])) piv = i;
        for (j = 0; j < 4; j++) {
            const double tmp = A[k][j];
            A[k][j] = A[piv][j];
            A[piv][j] = tmp;
        }
        {
            const double tmp = b[k];
            b[k] = b[piv];
            b[piv] = tmp;
        }
        for (i = k + 1; i < 4; i++) {
            const double m = A[i][k] / A[k][k];
            for (j = k; j < 4; j++) A[i][j] -= m * A[k][j];
            b[i] -= m * b[k];
        }
    }
    for (i = 3; i >= 0; i--) {
        double s = b[i];
        for (j = i + 1; j < 4; j++) s -= A[i][j] * b[j];
        b[i] = s / A[i][i];
    }
}

/* 1 when every pivot of the Cholesky factorization of K + mu I (the unknowns in the order xa, ya,
 * xb, yb, the solver's for a 2 x 1 film) is at least mu / 2. */
static int dense_pivots_ok(double K[4][4], double mu)
{
    double g[4][4];
    int r, c, k;
    for (r = 0; r < 4; r++)
        for (c = 0; c <= r; c++) {
            double s = K[r][c] + (r == c ? mu : 0.0);
            for (k = 0; k < c; k++) s -= g[r][k] * g[c][k];
            if (c < r) {
                g[r][c] = s / g[c][c];
            } else {
                if (!(s >= 0.5 * mu)) return 0;
                g[r][r] = sqrt(s);
            }
        }
    return 1;
}

/* One trial of newton (relax_newton.c's header: MU_MIN 0.01, DMAX 0.1, NOISE 1e-13, MU_RAISE
 * 10) from f->p with shift *mu and factor *nu: mu raised tenfold while a pivot is below mu / 2,
 * then accepted (f->p moves, mu shrinks, nu = 2) or rejected (mu *= nu, nu *= 2). Returns 1 when
 * accepted; *rho and *energy_regime for the record, q the trial's positions (may be NULL). */
static int dense_trial_at(dense_film *f, double *mu, double *nu, double *rho_out,
                          int *energy_regime, double *q_out)
{
    double F[4], K[4][4], A[4][4], s[4], q[4], Fq[4], Kq[4][4], fs = 0.0, sks = 0.0, d2 = 0.0;
    double t = 1.0, pred, e = dense_energy(f, f->p), ff = 0.0, ffq = 0.0, act, rho;
    int i, j, accept;
    dense_model(f, f->p, F, K);
    while (!dense_pivots_ok(K, *mu)) *mu *= 10.0;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) A[i][j] = K[i][j] + (i == j ? *mu : 0.0);
    for (i = 0; i < 4; i++) s[i] = F[i];
    dense_solve(A, s);
    for (i = 0; i < 4; i += 2) {
        const double m = s[i] * s[i] + s[i + 1] * s[i + 1];
        if (m > d2) d2 = m;
    }
    if (d2 > 0.01) t = 0.1 / sqrt(d2);
    for (i = 0; i < 4; i++) {
        fs += F[i] * s[i];
        for (j = 0; j < 4; j++) sks += s[i] * K[i][j] * s[j];
    }
    pred = t * fs - 0.5 * t * t * sks;
    for (i = 0; i < 4; i++) q[i] = f->p[i] + t * s[i];
    dense_model(f, q, Fq, Kq);
    for (i = 0; i < 4; i++) {
        ff += F[i] * F[i];
        ffq += Fq[i] * Fq[i];
    }
    if (q_out) memcpy(q_out, q, sizeof q);
    act = e - dense_energy(f, q);
    *energy_regime = pred > 1e-13 * e;
    accept = *energy_regime ? act > 0.0 : ffq < ff;
    rho = *energy_regime ? act / pred : 1.0;
    *rho_out = rho;
    if (accept) {
        const double c = 2.0 * rho - 1.0, shrink = 1.0 - c * c * c;
        *mu *= shrink > 1.0 / 3.0 ? shrink : 1.0 / 3.0;
        if (*mu < 0.01) *mu = 0.01;
        *nu = 2.0;
        for (i = 0; i < 4; i++) f->p[i] = q[i];
    } else {
        *mu *= *nu;
        *nu *= 2.0;
    }
    return accept;
}

/* The max node force of dense_film f at positions p. */
static double dense_fmax(const dense_film *f, const double *p)
{
    double F[4], K[4][4], m = 0.0;
    int i;
    dense_model(f, p, F, K);
    for (i = 0; i < 4; i += 2) {
        const double v = sqrt(F[i] * F[i] + F[i + 1] * F[i + 1]);
        if (v > m) m = v;
    }
    return m;
}

/* A newton sim of dense_film f's state (white-box: positions, natural lengths, stiffnesses). */
static cf_sim *dense_film_open(cft_sim *r, const dense_film *f)
{
    cf_sim *sim = mirror_film(r, f->l0[1], f->l0[0], f->p[1]);
    if (!sim) return NULL;
    sim->x[2] = f->p[0];
    sim->y[2] = f->p[1];
    sim->x[3] = f->p[2];
    sim->y[3] = f->p[3];
    sim->l0[cft_v_index(2, 1, 1, 0)] = f->l0[2];
    sim->k[cft_h_index(2, 0, 1)] = f->k[0];
    sim->k[cft_v_index(2, 1, 0, 0)] = f->k[1];
    sim->k[cft_v_index(2, 1, 1, 0)] = f->k[2];
    return sim;
}

/* newton's rejected steps against an independent dense computation of the same rules: a 2 x 1
 * film (white-box: A = (0.18, 0.01), B = (1.02, 0.02); natural lengths A-B 0.88, P-A 0.42, Q-B
 * 0.44; stiffnesses 1, -1/8, -1/4: the adhesion springs, compressed and of negative stiffness,
 * have a transverse stiffness K+ clips away, so K+'s model of the energy is poor and steps get
 * rejected). dense_trial_at computes each trial from the rules of relax_newton.c's header with a
 * dense 4 x 4 K+ and Gaussian elimination; its sequence from mu = 1, nu = 2 is rejected (rho
 * -0.13), accepted at mu = 2 (rho 0.34), rejected at mu 2.06 (rho -0.07), accepted at mu 4.13
 * (rho 0.59), every pred above NOISE E (so decided on the energy). The solver's positions after
 * caps 1..6 must follow it within 1e-12: a rejected trial's evaluation and the one that
 * restores the forces leave the positions where they were; the max force reported is that of
 * the positions left (recomputed from them, within 1e-14), a cap on a rejected trial included,
 * and fmax_prev that of the evaluation before the last (sim.h), a rejected trial's included.
 * The second trial shows the nu a relaxation starts with, the fourth the nu an accepted step
 * resets. A second state (A = (0.05, 0.25), B = (0.06, 0.23); natural lengths 0.93, 0.24, 1;
 * stiffnesses -1/8, 1, 1) is rejected twice, then accepted at mu = 1 2 4 = 8: its third trial
 * shows nu doubling. Fails on nu starting at -2 (mu -2 at the second trial, which newton_step's
 * retry then multiplies by 10 without end: a hang, a timeout), on the reset to 3 or 1 (mu 6.19
 * or 2.06 at the fourth), on nu tripling (mu 12 at the second state's third trial), on a
 * capped rejected trial reporting the trial's fmax, and on a restoring evaluation leaving
 * fmax_prev at the point before the trial. */
static void test_newton_rejections_dense(cft *t)
{
    static const struct {
        dense_film start;
        const char *pattern;
    } cases[] = {{{{0.18, 0.01, 1.02, 0.02}, {0.88, 0.42, 0.44}, {1.0, -0.125, -0.25}}, "RARA"},
                 {{{0.05, 0.25, 0.06, 0.23}, {0.93, 0.24, 1.0}, {-0.125, 1.0, 1.0}}, "RRA"}};
    size_t m;
    for (m = 0; m < sizeof cases / sizeof cases[0]; m++) {
        const dense_film *start = &cases[m].start;
        const char *pattern = cases[m].pattern;
        dense_film f = *start;
        double want[7][4], f_eval[7], mu = 1.0, nu = 2.0;
        int c = 0, i, k;
        f_eval[0] = dense_fmax(&f, f.p);
        for (k = 0; pattern[k]; k++) {
            double rho, q[4];
            int regime, accepted = dense_trial_at(&f, &mu, &nu, &rho, &regime, q);
            CFT_CHECK(t, accepted == (pattern[k] == 'A') && regime,
                      "state %d, reference trial %d: %s (rho %g, energy regime %d), want %c",
                      (int)m, k + 1, accepted ? "accepted" : "rejected", rho, regime,
                      pattern[k]);
            memcpy(want[++c], f.p, sizeof f.p);
            f_eval[c] = dense_fmax(&f, q); /* the trial's evaluation */
            if (!accepted) {
                memcpy(want[++c], f.p, sizeof f.p);
                f_eval[c] = dense_fmax(&f, f.p); /* the restoring one */
            }
        }
        for (k = 1; k <= c; k++) {
            cft_sim r;
            cf_sim *sim;
            cf_status st;
            double ex = 0.0, fp;
            CFT_REQUIRE(t, (sim = dense_film_open(&r, start)) != NULL, "2 x 1 film");
            sim->sc.max_updates = k;
            st = cfi_relax(sim);
            for (i = 0; i < 2; i++)
                ex += fabs(sim->x[2 + i] - want[k][2 * i]) +
                      fabs(sim->y[2 + i] - want[k][2 * i + 1]);
            if (t->verbose)
                printf("    state %d, cap %d: A (%.15f, %.15f), B (%.15f, %.15f), off by %.3g\n",
                       (int)m, k, sim->x[2], sim->y[2], sim->x[3], sim->y[3], ex);
            fp = cft_max_force_from_positions(sim);
            CFT_CHECK(t, fabs(sim->last_relax.fmax_last - fp) < 1e-14 &&
                             sim->fmax == sim->last_relax.fmax_last,
                      "state %d, cap %d: fmax %.17g, at the positions %.17g", (int)m, k,
                      sim->last_relax.fmax_last, fp);
            CFT_CHECK(t, fabs(sim->last_relax.fmax_prev - f_eval[k - 1]) < 1e-14,
                      "state %d, cap %d: fmax_prev %.17g, the evaluation before's %.17g", (int)m,
                      k, sim->last_relax.fmax_prev, f_eval[k - 1]);
            CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT && sim->last_relax.updates == k && ex < 1e-12,
                      "state %d, cap %d: %s after %lld, A (%.17g, %.17g), B (%.17g, %.17g), want "
                      "A (%.17g, %.17g), B (%.17g, %.17g)", (int)m, k, cf_status_name(st),
                      (long long)sim->last_relax.updates, sim->x[2], sim->y[2], sim->x[3],
                      sim->y[3], want[k][0], want[k][1], want[k][2], want[k][3]);
            cft_sim_close(&r);
        }
    }
}

#if defined(MAP_ANONYMOUS) || defined(MAP_ANON)
/* The first byte of the workspace ws (bytes long) that differs from its copy `before` outside
 * what a relaxation may write (the sim struct, positions, forces, spring forces, newton's solver
 * scratch arrays; not the alignment slack after them), or -1. */
static long stray_write(const cf_sim *sim, const unsigned char *ws, const unsigned char *before,
                        size_t bytes)
{
    const unsigned char *own[8];
    size_t len[8], i;
    int k;
    own[0] = (const unsigned char *)sim;
    len[0] = sizeof *sim;
    own[1] = (const unsigned char *)sim->x;
    own[2] = (const unsigned char *)sim->y;
    own[3] = (const unsigned char *)sim->fx;
    own[4] = (const unsigned char *)sim->fy;
    for (k = 1; k <= 4; k++) len[k] = sizeof(double) * (size_t)sim->nodes;
    own[5] = (const unsigned char *)sim->sfx;
    own[6] = (const unsigned char *)sim->sfy;
    len[5] = len[6] = sizeof(double) * (size_t)sim->springs;
    own[7] = (const unsigned char *)sim->solver_scratch;
    len[7] = sizeof(double) * (size_t)sim->solver_stride *
             (size_t)cfi_newton_scratch_arrays(sim->L, sim->H);
    for (i = 0; i < bytes; i++) {
        int mine = 0;
        for (k = 0; k < 8; k++)
            if (ws + i >= own[k] && ws + i < own[k] + len[k]) mine = 1;
        if (!mine && ws[i] != before[i]) return (long)i;
    }
    return -1;
}
#endif

/* "All state lives in one caller-provided workspace" (include/clayfilm.h) and "every result is
 * a function of the scene alone": newton reads nothing past the workspace's end, nor anything
 * in it it has not written. The band is the last thing in the workspace (the solver scratch
 * comes last, and a 2 x 1 film's band, 4 rows of bw + 1 = 4 doubles, fills its 4 arrays of
 * 4 doubles exactly), so a read one row past it falls beyond the buffer. The workspace is put
 * so that it ends where an unmapped page begins (mmap, mprotect), and filled with 0xff bytes
 * (every double a NaN) before cf_init: the three relaxations of newton/lm_steps_by_hand's first
 * state (caps 1, 2, 3) and the six of newton/rejections_dense's first (caps 1..6, two rejected
 * steps) must run there as in a malloc'd workspace, bit for bit. Fails (a crash)
 * on the forward or the back substitution taking a row past the last, and (NaN positions, an
 * error) on the forward substitution starting its rows at column r - bw < 0, which reads the
 * bytes below the right-hand side (times zeros of the band: 0 NaN is NaN). Nor does it write
 * outside its own: every byte of the workspace but the sim struct, the positions, the forces
 * and the solver scratch arrays (the alignment slack after them included) is as before the
 * relaxation. Fails on x0 two arrays below the solver scratch (`cfi_solver_scratch(sim, -2)`:
 * the positions saved over the topology's scratch) and on the band's zeroing one double on
 * (`b->a[e + 1]`: a 0 written into the slack past the band), and on the restore after a
 * rejected step running one node too far (`i <= count`: substrate node 0's y set from a
 * scratch double newton never wrote). */
static void test_newton_workspace_end(cft *t)
{
#if defined(MAP_ANONYMOUS) || defined(MAP_ANON)
    const long page = sysconf(_SC_PAGESIZE);
    cf_scene s;
    size_t bytes = 0, span;
    unsigned char *map, *before;
    long stray;
    int c;
    newton_scene(&s, 2, 1);
    CFT_REQUIRE(t, page > 0 && cf_workspace_bytes(&s, &bytes) == CF_OK, "workspace size");
    span = (bytes + (size_t)page - 1) / (size_t)page * (size_t)page;
#ifndef MAP_ANONYMOUS
#define MAP_ANONYMOUS MAP_ANON
#endif
    map = mmap(NULL, span + (size_t)page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
               -1, 0);
    CFT_REQUIRE(t, map != MAP_FAILED, "mmap");
    if (!(before = malloc(bytes))) {
        munmap(map, span + (size_t)page);
        CFT_REQUIRE(t, 0, "out of memory");
    }
    if (mprotect(map + span, (size_t)page, PROT_NONE) != 0) {
        munmap(map, span + (size_t)page);
        CFT_REQUIRE(t, 0, "mprotect");
    }
    for (c = 1; c <= 3 + 6; c++) {
        static const dense_film rejecting = {{0.18, 0.01, 1.02, 0.02}, {0.88, 0.42, 0.44},
                                             {1.0, -0.125, -0.25}};
        cft_sim r;
        cf_sim *ref, *sim = NULL;
        cf_status st_ref, st;
        if (c <= 3)
            ref = mirror_film(&r, 0.018, 0.76, 0.018);
        else
            ref = dense_film_open(&r, &rejecting);
        CFT_REQUIRE(t, ref != NULL, "2 x 1 film");
        memset(map, 0xff, span); /* every double a NaN until the core writes it */
        CFT_CHECK(t, cf_init(&s, map + span - bytes, bytes, &sim) == CF_OK, "cf_init at the end");
        if (sim) {
            sim->x[2] = ref->x[2];
            sim->y[2] = ref->y[2];
            sim->x[3] = ref->x[3];
            sim->y[3] = ref->y[3];
            memcpy(sim->l0, ref->l0, sizeof(double) * (size_t)ref->springs);
            memcpy(sim->k, ref->k, sizeof(double) * (size_t)ref->springs);
            sim->sc.max_updates = ref->sc.max_updates = c <= 3 ? c : c - 3;
            memcpy(before, map + span - bytes, bytes);
            st_ref = cfi_relax(ref);
            st = cfi_relax(sim);
            CFT_CHECK(t, (stray = stray_write(sim, map + span - bytes, before, bytes)) < 0,
                      "cap %d: the relaxation changed byte %ld of the workspace, outside the sim, "
                      "positions, forces and solver scratch", c, stray);
            CFT_CHECK(t, st == st_ref && !memcmp(sim->x, ref->x, sizeof(double) * 4) &&
                             !memcmp(sim->y, ref->y, sizeof(double) * 4),
                      "cap %d: at the workspace's end %s, A (%.17g, %.17g); in malloc'd memory "
                      "%s, A (%.17g, %.17g)", c, cf_status_name(st), sim->x[2], sim->y[2],
                      cf_status_name(st_ref), ref->x[2], ref->y[2]);
        }
        cft_sim_close(&r);
    }
    munmap(map, span + (size_t)page);
    free(before);
#else
    CFT_CHECK(t, 0, "no anonymous mmap on this host: the workspace end cannot be checked");
#endif
}

/* "Stops at the first force evaluation with fmax < ftol, whether its step is then accepted or
 * not" (relax_newton.c): a 2 x 1 state (white-box: A = (0, 0.03), B = (0.71, 0.14); natural
 * lengths A-B 1.01, P-A 0.82, Q-B 0.32; stiffnesses 1/2, -3/8, 1) whose first trial the rules
 * reject (dense_trial_at: rho -0.17, the energy rises) though it lowers the max force from 0.350
 * to 0.253. With ftol 0.3 newton must stop there: CF_OK after 1 evaluation at the trial's
 * positions (the reference's within 1e-12; their max force, recomputed, below 0.3), not go
 * back and on. Fails on the stop after a step taken only with an evaluation error
 * (`st != CF_OK && f < tol`). */
static void test_newton_stops_on_a_rejected_trial(cft *t)
{
    static const dense_film start = {{0.0, 0.03, 0.71, 0.14}, {1.01, 0.82, 0.32},
                                     {0.5, -0.375, 1.0}};
    dense_film f = start;
    double mu = 1.0, nu = 2.0, rho, fp, q[4], ex;
    int regime, accepted = dense_trial_at(&f, &mu, &nu, &rho, &regime, q);
    cft_sim r;
    cf_sim *sim;
    cf_status st;
    CFT_CHECK(t, !accepted && regime && mu == 2.0,
              "reference: the first trial %s (rho %g, energy regime %d, mu after %g), want "
              "rejected at mu 1", accepted ? "accepted" : "rejected", rho, regime, mu);
    CFT_REQUIRE(t, (sim = dense_film_open(&r, &start)) != NULL, "2 x 1 film");
    sim->sc.ftol = 0.3;
    st = cfi_relax(sim);
    fp = cft_max_force_from_positions(sim);
    ex = fabs(sim->x[2] - q[0]) + fabs(sim->y[2] - q[1]) + fabs(sim->x[3] - q[2]) +
         fabs(sim->y[3] - q[3]);
    if (t->verbose)
        printf("    ftol 0.3: %s after %lld, fmax first %.4f, last %.4f (at the positions %.4f), "
               "%.3g from the trial\n", cf_status_name(st), (long long)sim->last_relax.updates,
               sim->last_relax.fmax_first, sim->last_relax.fmax_last, fp, ex);
    CFT_CHECK(t, st == CF_OK && sim->last_relax.updates == 1 && sim->last_relax.fmax_first > 0.3 &&
                     sim->last_relax.fmax_last < 0.3 && fp < 0.3 && ex < 1e-12,
              "ftol 0.3: %s after %lld evaluations, fmax first %g, last %g, at the positions %g, "
              "%.3g from the trial: want CF_OK after 1 at the trial", cf_status_name(st),
              (long long)sim->last_relax.updates, sim->last_relax.fmax_first,
              sim->last_relax.fmax_last, fp, ex);
    cft_sim_close(&r);
}

/* "beyond MU_MAX ... the relaxation stops with CF_ERR_DIVERGED" (relax_newton.c): a shift of
 * exactly MU_MAX = 1e12 is not beyond it. mirror_film(0.25, 1, 0.5) with A-B's stiffness -2e11
 * (white-box; A-B at its natural length 1, so no force and no transverse term): A's x pivot is
 * mu + 1/2 - 2e11 (the adhesion spring, stretched from 0.25 to 0.5, gives x stiffness 1/2), below
 * mu / 2 for every mu = 1, 10, ..., 1e11, so the factorization is retried up to mu = 10^12
 * exactly (each product exact); there every pivot is at least 7.5e11 >= mu / 2. The step: the
 * y rows are (1 + mu) s = F_y = -1/4 (the adhesion springs pull A and B down), x has no force:
 * A and B move down by 0.25 / (1e12 + 1) and the energy falls (accepted). After a cap of 1:
 * CF_ERR_UPDATE_LIMIT after 1 evaluation at those positions. Fails on giving up at mu = MU_MAX
 * (`*mu >= MU_MAX`: CF_ERR_DIVERGED after 0). */
static void test_newton_shift_at_mu_max(cft *t)
{
    cft_sim r;
    cf_sim *sim;
    cf_status st;
    const double y_want = 0.5 - 0.25 / (1e12 + 1.0);
    CFT_REQUIRE(t, (sim = mirror_film(&r, 0.25, 1.0, 0.5)) != NULL, "2 x 1 film");
    sim->k[cft_h_index(2, 0, 1)] = -2e11;
    sim->sc.max_updates = 1;
    st = cfi_relax(sim);
    if (t->verbose)
        printf("    k -2e11: %s after %lld, A (%.17g, %.17g), want y %.17g\n", cf_status_name(st),
               (long long)sim->last_relax.updates, sim->x[2], sim->y[2], y_want);
    CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT && sim->last_relax.updates == 1 &&
                     sim->x[2] == 0.0 && sim->x[3] == 1.0 && fabs(sim->y[2] - y_want) < 1e-16 &&
                     fabs(sim->y[3] - y_want) < 1e-16,
              "k -2e11, cap 1: %s after %lld, A (%.17g, %.17g), B (%.17g, %.17g): want the step "
              "at mu 1e12, y %.17g", cf_status_name(st), (long long)sim->last_relax.updates,
              sim->x[2], sim->y[2], sim->x[3], sim->y[3], y_want);
    cft_sim_close(&r);
}

/* A pivot below mu / 2 but not far below it is still a failure: the state of
 * newton/pivot_at_half_mu with A-B's stiffness -5/8 and Q-B's natural length 1/256 (t = 15/16).
 * At mu = 1 the first pivot is 1 - 5/8 = 3/8, between mu / 4 and mu / 2, and the next, B's x,
 * (1 - 5/8 + 15/16) - (5/8)^2 / (3/8) = 0.27, above mu / 4: a threshold of mu / 4 (or any
 * below 3/8) would step at mu = 1. newton retries at mu = 10: x rows [[75/8, 5/8], [5/8, 165/16]]
 * s = (-5/256, 5/256) (A-B, 1/32 longer than its natural length, pushes: -5/8 1/32), y rows
 * [[1 + 10 - 5/256, 5/256], [5/256, 1 + 10 - 5/256]] s = (0, -15/256) (Q-B pulls B down by
 * 1/16 - 1/256). Cramer's rule gives the step; after a cap of 1 A and B are there. Fails on the
 * threshold mu / 4 or -mu / 2 (the step at mu = 1). */
static void test_newton_pivot_below_half_mu(cft *t)
{
    const double kab = -0.625, tb = 0.9375, mu = 10.0, fx = kab * (1.0 - 0.96875);
    const double fby = -(0.0625 - 0.00390625), yab = kab * (1.0 - 0.96875);
    const double a11 = mu + kab, a22 = mu + kab + tb, a12 = -kab, det = a11 * a22 - a12 * a12;
    const double sax = (fx * a22 - a12 * -fx) / det, sbx = (a11 * -fx - a12 * fx) / det;
    const double b11 = mu + 1.0 + yab, b12 = -yab, dety = b11 * b11 - b12 * b12;
    const double say = (0.0 - b12 * fby) / dety, sby = (b11 * fby) / dety;
    cft_sim r;
    cf_sim *sim;
    cf_status st;
    CFT_REQUIRE(t, (sim = mirror_film(&r, 0.0625, 0.96875, 0.0625)) != NULL, "2 x 1 film");
    sim->k[cft_h_index(2, 0, 1)] = kab;
    sim->l0[cft_v_index(2, 1, 1, 0)] = 0.00390625;
    sim->sc.max_updates = 1;
    st = cfi_relax(sim);
    {
        const double want[4] = {sax, 0.0625 + say, 1.0 + sbx, 0.0625 + sby};
        check_one_step(t, "pivot 3/8 (the step at mu = 10)", sim, st, want);
    }
    cft_sim_close(&r);
}

/* The unknowns' numbering (relax_newton.c, "Band": column by column when H <= L, node (i, j) at
 * i H + j - 1, x then y; row by row otherwise), seen in the step newton leaves in scratch
 * arrays 0-1 (the right-hand side, solved in place): in a square film the numbering is by
 * columns. The 3 x 3 film with its top row's natural lengths 0.9, node (1, 1) raised by 0.02
 * and node (0, 2) moved right by 0.01, relaxed by newton capped at 1 evaluation: the first step (mu 1) moves no node by more than DMAX (t = 1), is accepted (it
 * lowers E), and so every node of rows 1..3 is at x0 + v[q], y0 + v[q + 1] exactly (t v = v),
 * q = 2 (i 3 + j - 1); checked against the 4 x 3 film too, whose numbering is by columns as
 * well, and the 3 x 4 film, by rows (q = 2 ((j - 1) 3 + i)). The step's start is where the
 * layout puts it too (relax_newton.c, "Scratch": arrays 2-3 the positions before a trial step,
 * node n at entry n), not in the band's arrays. */
static void test_newton_numbering(cft *t)
{
    static const int sides[3][2] = {{3, 3}, {4, 3}, {3, 4}};
    int c;
    for (c = 0; c < 3; c++) {
        const int L = sides[c][0], H = sides[c][1];
        double x0[32], y0[32];
        cf_scene s;
        cft_sim w;
        cf_sim *sim;
        cf_status st;
        const double *v, *kx, *ky;
        int n, bad = 0, moved = 0, kept = 0;
        cft_film_scene(&s, L, H);
        s.solver = CF_SOLVER_NEWTON;
        s.criterion = CF_CRIT_FORCE;
        s.max_updates = 1;
        sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != NULL && sim->nodes <= 32, "init");
        cft_dry_top_row(sim, 0.9);
        sim->y[cft_node(L, 1, 1)] += 0.02;
        sim->x[cft_node(L, 0, 2)] += 0.01;
        for (n = 0; n < sim->nodes; n++) {
            x0[n] = sim->x[n];
            y0[n] = sim->y[n];
        }
        st = cfi_relax(sim);
        v = cfi_solver_scratch(sim, 0);
        kx = cfi_solver_scratch(sim, 2);
        ky = cfi_solver_scratch(sim, 3);
        for (n = L; n < sim->nodes; n++) {
            const int i = n % L, j = n / L;
            const int q = H <= L ? 2 * (i * H + j - 1) : 2 * ((j - 1) * L + i);
            moved += sim->x[n] != x0[n] || sim->y[n] != y0[n];
            bad += !(sim->x[n] == x0[n] + v[q] && sim->y[n] == y0[n] + v[q + 1]);
            kept += cft_same_bits(kx[n], x0[n]) && cft_same_bits(ky[n], y0[n]);
        }
        CFT_CHECK(t, kept == H * L, "%d x %d film: %d of %d nodes' start kept in scratch arrays "
                  "2-3", L, H, kept, H * L);
        CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT && moved >= H * L / 2 && bad == 0,
                  "%d x %d film: %s, %d nodes moved, %d not by the step of their unknowns "
                  "numbered by %s", L, H, cf_status_name(st), moved, bad,
                  H <= L ? "columns" : "rows");
        cft_sim_close(&w);
    }
}

/* Sum of squared node forces over rows 1..H, in canonical order (as relax_newton.c sums them). */
static double forces_squared(const cf_sim *sim)
{
    double s = 0.0;
    int n;
    for (n = sim->L; n < sim->nodes; n++) s += sim->fx[n] * sim->fx[n] + sim->fy[n] * sim->fy[n];
    return s;
}

/* The 16 x 2 film with every natural length 0.8, relaxed to ftol 1e-12, its last two nodes
 * moved by D and -0.7 D, to be relaxed to ftol 1e-14 within `cap` evaluations. */
static cf_sim *moved_prestressed(cft *t, cft_sim *r, double D, int64_t cap)
{
    cf_sim *sim = prestressed_film(t, r, 16, 2, 0.8, 1e-12);
    if (!sim) return NULL;
    sim->sc.ftol = 1e-14;
    sim->sc.max_updates = cap;
    sim->x[sim->nodes - 1] += D;
    sim->y[sim->nodes - 2] -= 0.7 * D;
    return sim;
}

/* Each step newton takes or rejects follows one of its two rules (relax_newton.c: accepted when
 * act = E(x) - E(x + t s) > 0; where pred <= NOISE E, when it lowers the sum of squared node
 * forces instead): a step accepted though it raised both, or rejected though it lowered both,
 * follows neither. The 16 x 2 film with every natural length 0.8 (prestressed, E about 5),
 * relaxed to ftol 1e-12, its last two nodes moved by D and -0.7 D (D = 1e-9 .. 1e-5) and relaxed
 * to 1e-14: near the noise floor, where most steps are judged on the forces. The steps are
 * followed with caps (a cap stops a relaxation before an evaluation that would pass it): the
 * run capped at k + 1 from a step's start at k ends with the trial's forces, at the trial's
 * positions when the step is accepted and at the start's when it is rejected (the restoring
 * evaluation is k + 2). The trial's positions are the start's plus the step newton leaves in
 * its scratch, t = 1 (numbered by columns, newton/numbering; the steps here are far below DMAX:
 * checked on every accepted one). E is cft_energy (relax_newton.c's sum, in its order), the
 * squared forces summed in canonical order as there. Some accepted steps must leave E as it was
 * or higher (judged on the forces: the noise floor is reached). */
#define DECISION_CAPS 40
static void test_newton_step_rules(cft *t)
{
    static const double moves[] = {1e-9, 1e-8, 1e-7, 1e-6, 1e-5};
    size_t m;
    int steps = 0, rejected = 0, off_step = 0, on_forces = 0;
    for (m = 0; m < sizeof moves / sizeof moves[0]; m++) {
        static double sx[64], sy[64];
        double e_start, f_start;
        int64_t start = 0, k;
        int n, nodes;
        cft_sim r;
        cf_sim *sim = moved_prestressed(t, &r, moves[m], 1000);
        CFT_REQUIRE(t, sim != NULL && sim->nodes <= 64 && sim->H <= sim->L, "16 x 2 film");
        nodes = sim->nodes;
        (void)cfi_forces(sim);
        e_start = cft_energy(sim);
        f_start = forces_squared(sim);
        for (n = 0; n < nodes; n++) {
            sx[n] = sim->x[n];
            sy[n] = sim->y[n];
        }
        cft_sim_close(&r);
        for (k = 1; k <= DECISION_CAPS; k++) {
            const double *v;
            cf_status st;
            int same = 1, trial = 1;
            double e, f;
            if (k != start + 1) continue; /* a restoring evaluation */
            sim = moved_prestressed(t, &r, moves[m], k);
            CFT_REQUIRE(t, sim != NULL, "16 x 2 film");
            st = cfi_relax(sim);
            v = cfi_solver_scratch(sim, 0);
            f = forces_squared(sim); /* the trial's forces, accepted or not */
            for (n = 0; n < nodes; n++) same = same && sim->x[n] == sx[n] && sim->y[n] == sy[n];
            for (n = sim->L; n < nodes; n++) {
                const int q = 2 * ((n % sim->L) * sim->H + n / sim->L - 1);
                const double tx = sx[n] + v[q], ty = sy[n] + v[q + 1];
                if (!same) trial = trial && sim->x[n] == tx && sim->y[n] == ty;
                sim->x[n] = tx;
                sim->y[n] = ty;
            }
            e = cft_energy(sim);
            steps++;
            if (!same && !trial) off_step++;
            if (same) {
                rejected++;
                CFT_CHECK(t, !(e < e_start && f < f_start), "D %g, the step from evaluation %lld: "
                          "rejected, but E %.17g -> %.17g and the squared forces %.17g -> %.17g",
                          moves[m], (long long)(k - 1), e_start, e, f_start, f);
                start = k + 1;
            } else {
                CFT_CHECK(t, e < e_start || f < f_start, "D %g, the step from evaluation %lld: "
                          "accepted, but E %.17g -> %.17g and the squared forces %.17g -> %.17g",
                          moves[m], (long long)(k - 1), e_start, e, f_start, f);
                on_forces += !(e < e_start);
                start = k;
                e_start = e;
                f_start = f;
                for (n = 0; n < nodes; n++) {
                    sx[n] = sim->x[n];
                    sy[n] = sim->y[n];
                }
            }
            cft_sim_close(&r);
            if (st == CF_OK) break;
        }
    }
    if (t->verbose)
        printf("    %d steps, %d rejected, %d accepted without a lower E\n", steps, rejected,
               on_forces);
    CFT_CHECK(t, off_step == 0 && on_forces > 0, "%d accepted steps not at start + v (t < 1?), %d "
              "of %d accepted without a lower E: not the noise floor (the film changed?)",
              off_step, on_forces, steps);
}

/* newton writes only its own arrays: the positions and forces of the free nodes, the spring
 * forces (the kernel), and of its scratch (relax_newton.c, "Scratch") the n = 2 H L unknowns of
 * the right-hand side from the start of array 0, the positions before a trial step in arrays 2
 * and 3 (from node L), and the band of n (bw + 1) doubles, bw = 2 min(L, H) + 1, from the start
 * of array 4. The workspace layout (lattice.c) puts the break history, the widths, the
 * topology's parent and scratch ints and broken before the scratch, whose arrays are (H + 1) L
 * doubles rounded up to 16 bytes apart. So these bytes are no part of a relaxation and must come
 * out as they went in: the unused history (from n_breaks) to broken, with the widths, parent and
 * scratch (the topology's, written before they are read); the padding after broken; arrays 0-1
 * past the n unknowns; row 0 and the stride padding of arrays 2 and 3; the scratch past the
 * band. Filled with a canary pattern, then one relaxation of node (0, 1) raised by 0.05 (every
 * other node at rest) on a 2 x 1 film (bw 3: the double 3 below the band is row 0 of array 3)
 * and a 3 x 2 film (9 nodes: 8 bytes of padding after each array); l0, k, broken and the
 * substrate's positions must be unchanged too. */
static void test_newton_writes_own_arrays(cft *t)
{
    static const int films[2][2] = {{2, 1}, {3, 2}};
    const unsigned char canary = 0xa5;
    int film;
    for (film = 0; film < 2; film++) {
        const int L = films[film][0], H = films[film][1];
        const size_t d = sizeof(double), n = 2 * (size_t)H * (size_t)L;
        const size_t bw = 2 * (size_t)(L < H ? L : H) + 1;
        unsigned char *from[8], *to[8], *aux, *kept;
        size_t stride, arrays, changed = 0;
        int spans = 0, i, a;
        cf_scene s;
        cft_sim w;
        cf_sim *sim;
        cf_status st;
        unsigned char *p;
        newton_scene(&s, L, H);
        sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != NULL && sim->nodes % 2 == film, "%d x %d: init", L, H);
        aux = (unsigned char *)sim->solver_scratch;
        stride = (size_t)sim->solver_stride * d;
        arrays = (size_t)cfi_solver_scratch_arrays(&sim->sc);
        from[spans] = (unsigned char *)(sim->history + sim->n_breaks);
        to[spans++] = sim->broken;
        from[spans] = sim->broken + sim->springs;
        to[spans++] = aux;
        from[spans] = aux + n * d;
        to[spans++] = aux + 2 * stride;
        for (a = 2; a <= 3; a++) {
            from[spans] = aux + a * stride;
            to[spans++] = aux + a * stride + (size_t)L * d;
            from[spans] = aux + a * stride + (size_t)sim->nodes * d;
            to[spans++] = aux + (a + 1) * stride;
        }
        from[spans] = aux + 4 * stride + n * (bw + 1) * d;
        to[spans++] = aux + arrays * stride;
        for (i = 0; i < spans; i++) memset(from[i], canary, (size_t)(to[i] - from[i]));
        sim->y[cft_node(L, 0, 1)] += 0.05;
        kept = cft_fixed_arrays_copy(sim);
        CFT_REQUIRE(t, kept != NULL, "malloc");
        st = cfi_relax_newton(sim);
        for (i = 0; i < spans; i++)
            for (p = from[i]; p < to[i]; p++) changed += *p != canary;
        CFT_CHECK(t, st == CF_OK && sim->last_relax.updates > 0 && changed == 0,
                  "%d x %d film: newton %s after %lld evaluations, %lu bytes of canary (no array "
                  "of newton's) changed", L, H, cf_status_name(st),
                  (long long)sim->last_relax.updates, (unsigned long)changed);
        CFT_CHECK(t, cft_fixed_arrays_same(sim, kept),
                  "%d x %d film: newton changed l0, k, broken or the substrate's positions", L,
                  H);
        free(kept);
        cft_sim_close(&w);
    }
}

/* A step that moves no node leaves E as it was, bit for bit, and act = E(x) - E(x + t s) = 0 is
 * no decrease: rejected (relax_newton.c: accepted when act > 0). mirror_film(1, 0.76, 1) moved
 * right by 2^52 (white-box: every node at x0 + i, x0 = 2^52, where the doubles are the integers):
 * the adhesion springs stand vertical at their natural length 1, A-B is 1 long and pulls A by
 * 0.24 in x (F_A = (0.24, 0), F_B = (-0.24, 0)). The x rows of (K+ + mu I) s = F are
 * [[mu + 1, -1], [-1, mu + 1]] (A-B along x, k 1; the adhesion springs at rest add nothing in
 * x), s_A = 0.24 / (mu + 2), below 0.12 for every mu >= 1; y has no force: s_y = 0. A
 * displacement below half an ulp (1/2 here) leaves x0 + s_A = x0, so every trial is the start
 * itself: E unchanged, though pred = 0.0256 at mu = 1 (lm_steps_by_hand's first state: far
 * above NOISE E = 2.9e-15, the energy rule), and the same forces (the forces rule rejects it too).
 * So every step is rejected and mu grows by nu = 2, 4, 8, ...: after k rejections it is
 * 2^(k (k + 1) / 2), 2^36 = 6.9e10 after 8, 2^45 = 3.5e13 > MU_MAX after 9: CF_ERR_DIVERGED
 * after 9 trials and the 8 evaluations that restore the forces between them, 17, at the start's
 * positions with its max force 0.24. Fails on `act >= 0.0` (every step accepted with rho = 0,
 * mu doubling, until pred falls below NOISE E at mu 2^46: diverged after 47). */
static void test_newton_unmoved_step(cft *t)
{
    const double x0 = 0x1p52;
    cft_sim r;
    cf_sim *sim;
    cf_status st;
    int n, moved = 0;
    CFT_REQUIRE(t, (sim = mirror_film(&r, 1.0, 0.76, 1.0)) != NULL, "2 x 1 film");
    for (n = 0; n < sim->nodes; n++) sim->x[n] += x0;
    CFT_REQUIRE(t, sim->x[3] - sim->x[2] == 1.0 && sim->x[1] - sim->x[0] == 1.0, "x0 + i exact");
    sim->sc.max_updates = 1000;
    st = cfi_relax(sim);
    for (n = 0; n < sim->nodes; n++)
        moved += sim->x[n] != x0 + (double)(n % 2) || sim->y[n] != (n < 2 ? 0.0 : 1.0);
    if (t->verbose)
        printf("    x0 2^52: %s after %lld evaluations, fmax %.17g, %d nodes moved\n",
               cf_status_name(st), (long long)sim->last_relax.updates, sim->last_relax.fmax_last,
               moved);
    CFT_CHECK(t, st == CF_ERR_DIVERGED && sim->last_relax.updates == 17 && moved == 0 &&
                     fabs(sim->last_relax.fmax_last - 0.24) < 1e-15,
              "steps that move nothing: %s after %lld evaluations, fmax %.17g, %d nodes moved: "
              "want CF_ERR_DIVERGED after 17 (9 rejections), fmax 0.24, none moved",
              cf_status_name(st), (long long)sim->last_relax.updates, sim->last_relax.fmax_last,
              moved);
    cft_sim_close(&r);
}

/* newton/stops_on_a_rejected_trial's 2 x 1 state as nodes A, B of a 3 x 1 film with a weight on
 * its third node C (white-box): C at (2, 1), cut from B (B-C broken), hangs from the substrate
 * node R = (2, -2^101) by its adhesion spring of natural length 0 and stiffness kc, 2^101 long
 * (1 + 2^101 rounds to 2^101). It adds kc 2^202 / 2 to E, exactly (a power of two), and nothing
 * else: its force kc 2^101 (below 1e-18 for every kc used) moves C by less than half an ulp of
 * its y, and its terms in F.s, s.s and the squared forces are below their rounding. So kc sets
 * E, and with it NOISE E, while the step and pred stay those of A and B. */
static cf_sim *weighted_film(cft_sim *r, const dense_film *f, double kc)
{
    cf_scene s;
    cf_sim *sim;
    int i;
    newton_scene(&s, 3, 1);
    if (!(sim = cft_sim_open(r, &s))) return NULL;
    for (i = 0; i < 2; i++) {
        sim->x[3 + i] = f->p[2 * i];
        sim->y[3 + i] = f->p[2 * i + 1];
        sim->l0[cft_v_index(3, 1, i, 0)] = f->l0[1 + i];
        sim->k[cft_v_index(3, 1, i, 0)] = f->k[1 + i];
    }
    sim->l0[cft_h_index(3, 0, 1)] = f->l0[0];
    sim->k[cft_h_index(3, 0, 1)] = f->k[0];
    cft_break_by_hand(sim, cft_h_index(3, 1, 1));
    sim->y[2] = -0x1p101;
    sim->l0[cft_v_index(3, 1, 2, 0)] = 0.0;
    sim->k[cft_v_index(3, 1, 2, 0)] = kc;
    return sim;
}

/* pred of newton's step v (unknowns by columns, as a film with H <= L numbers them) from the
 * forces of `start` at shift mu, computed as relax_newton.c computes it (the same sums in the
 * same order, t from the largest node displacement and DMAX = 0.1); *t_out its t. */
static double rebuilt_pred(const cf_sim *start, const double *v, double mu, double *t_out)
{
    double fs = 0.0, ss = 0.0, dmax2 = 0.0, t = 1.0;
    int n;
    for (n = start->L; n < start->nodes; n++) {
        const int q = 2 * ((n % start->L) * start->H + n / start->L - 1);
        const double d2 = v[q] * v[q] + v[q + 1] * v[q + 1];
        fs += start->fx[n] * v[q] + start->fy[n] * v[q + 1];
        ss += d2;
        dmax2 = d2 > dmax2 ? d2 : dmax2;
    }
    if (dmax2 > 0.1 * 0.1) t = 0.1 / sqrt(dmax2);
    *t_out = t;
    return t * fs - 0.5 * t * t * (fs - mu * ss);
}

/* rebuilt_pred of step v at mu 1 from weighted_film(f, kc)'s start, with its forces. */
static double weighted_pred(const dense_film *f, double kc, const double *v, double *t_out)
{
    cft_sim r;
    cf_sim *sim = weighted_film(&r, f, kc);
    double pred;
    if (!sim) return -1.0;
    (void)cfi_forces(sim);
    pred = rebuilt_pred(sim, v, 1.0, t_out);
    cft_sim_close(&r);
    return pred;
}

/* Where the predicted decrease is not above the energy sum's rounding (pred <= NOISE E, NOISE
 * = 1e-13) a step is judged on the sum of squared forces, and with rho = 1 (relax_newton.c);
 * above it, on the energy. The state of newton/stops_on_a_rejected_trial, whose first step
 * (mu 1, t = DMAX / 0.49) raises E (act = -0.0060, pred 0.036: rho -0.17) and lowers the
 * squared forces (0.144 to 0.079), carried by weighted_film with kc such that pred / E is
 * 1.5e-13, 0.7e-13, and exactly NOISE: 1e-13 E == pred to the bit (E ~ 3.6e11; checked first,
 * with pred rebuilt from the step newton leaves in scratch). After a cap of 1 the first is
 * rejected (back at the start) and the other two accepted (at start + t v): a pred equal to
 * NOISE E is not above it. The accepted step at the tie takes rho = 1, c = 1, Nielsen's factor
 * 1 - c^3 = 0 clipped to 1/3: mu <- 1/3, raised tenfold while a pivot is below mu / 2
 * (newton_step; here once, to 10/3), and the second step (cap 2) must solve (K+ + mu I) s = F
 * at the first's end point with that mu: computed densely (dense_model, dense_pivots_ok,
 * dense_solve), within 1e-12. Fails on `pred >= NOISE * e` in accept (the tie judged on the
 * energy: rejected), on NOISE 5e-14 (the tie and 0.7e-13 judged on the energy: rejected) and
 * on `pred >= NOISE * e` in rho (rho -0.17, 1 - c^3 = 3.37: mu 3.37, the second step 0.7%
 * off). */
static void test_newton_noise_rule_boundary(cft *t)
{
    static const dense_film start = {{0.0, 0.03, 0.71, 0.14}, {1.01, 0.82, 0.32},
                                     {0.5, -0.375, 1.0}};
    static const double ratios[3] = {1.5e-13, 0.0, 0.7e-13}; /* 0: the tie */
    double sx[6], sy[6], v1[6], pred = 0.0, t1 = 1.0, small, kc;
    int c, n;
    cft_sim r;
    cf_sim *sim;
    /* the step at the start (kc 0: no weight) and the energy of A and B */
    CFT_REQUIRE(t, (sim = weighted_film(&r, &start, 0.0)) != NULL, "3 x 1 film");
    small = cft_energy(sim);
    for (n = 0; n < 6; n++) {
        sx[n] = sim->x[n];
        sy[n] = sim->y[n];
    }
    sim->sc.max_updates = 1;
    (void)cfi_relax(sim);
    memcpy(v1, cfi_solver_scratch(sim, 0), sizeof v1);
    cft_sim_close(&r);
    pred = weighted_pred(&start, 0.0, v1, &t1);
    CFT_REQUIRE(t, pred > 0.0, "3 x 1 film: pred %g", pred);
    for (c = 0; c < 3; c++) {
        double e, p, tc;
        const double *v;
        cf_status st;
        int at_start = 1, at_trial = 1;
        if (ratios[c] > 0.0) {
            kc = ldexp(2.0 * (pred / ratios[c] - small), -202);
        } else {
            /* an E within 3 ulps of pred / 1e-13 with 1e-13 E == pred; the weight's share of
             * the sum is 2 E - 2 small (the tie is checked below on E as newton sums it) */
            static const int ulps[7] = {0, 1, -1, 2, -2, 3, -3};
            double want = 0.0;
            int k, u;
            for (k = 0; k < 7; k++) {
                want = pred / 1e-13;
                for (u = 0; u < abs(ulps[k]); u++)
                    want = nextafter(want, ulps[k] > 0 ? HUGE_VAL : 0.0);
                if (1e-13 * want == pred) break;
            }
            kc = ldexp(2.0 * want - 2.0 * small, -202);
        }
        CFT_REQUIRE(t, (sim = weighted_film(&r, &start, kc)) != NULL, "3 x 1 film");
        (void)cfi_forces(sim);
        e = cft_energy(sim);
        sim->sc.max_updates = 1;
        st = cfi_relax(sim);
        v = cfi_solver_scratch(sim, 0);
        p = weighted_pred(&start, kc, v, &tc);
        for (n = 3; n < 6; n++) {
            const int q = 2 * (n - 3);
            at_start = at_start && sim->x[n] == sx[n] && sim->y[n] == sy[n];
            at_trial = at_trial && sim->x[n] == sx[n] + tc * v[q] &&
                       sim->y[n] == sy[n] + tc * v[q + 1];
        }
        if (t->verbose)
            printf("    kc %a: E %.17g, pred %.17g (t %.6f), pred / E %.6g, tie %d; %s after %lld, "
                   "at the start %d, at the trial %d, C (%g, %.17g)\n", kc, e, p, tc, p / e,
                   1e-13 * e == p, cf_status_name(st), (long long)sim->last_relax.updates,
                   at_start, at_trial, sim->x[5], sim->y[5]);
        CFT_CHECK(t, p == pred && tc == t1 && (ratios[c] > 0.0 || 1e-13 * e == pred) &&
                  (ratios[c] == 0.0 || fabs(p / e / ratios[c] - 1.0) < 1e-6),
                  "weight kc %a: pred %.17g (without it %.17g), E %.17g, pred / E %.17g, want %g",
                  kc, p, pred, e, p / e, ratios[c] > 0.0 ? ratios[c] : 1e-13);
        CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT && sim->last_relax.updates == 1 &&
                         (ratios[c] > 1e-13 ? at_start : at_trial) && sim->x[5] == 2.0 &&
                         sim->y[5] == 1.0,
                  "pred / E %.6g: %s after %lld, at the start %d, at start + t v %d, C (%.17g, "
                  "%.17g): want %s", p / e, cf_status_name(st), (long long)sim->last_relax.updates,
                  at_start, at_trial, sim->x[5], sim->y[5],
                  ratios[c] > 1e-13 ? "rejected (the energy rises)" : "accepted (the forces fall)");
        if (ratios[c] == 0.0) {
            /* the second step, from the first's end point q, at the mu the first left */
            dense_film f = start;
            double F[4], K[4][4], A[4][4], s2[4], mu = 1.0 / 3.0, ex = 0.0, size = 0.0;
            int i, j;
            for (i = 0; i < 2; i++) {
                f.p[2 * i] = sim->x[3 + i];
                f.p[2 * i + 1] = sim->y[3 + i];
            }
            cft_sim_close(&r);
            dense_model(&f, f.p, F, K);
            while (!dense_pivots_ok(K, mu)) mu *= 10.0;
            for (i = 0; i < 4; i++) {
                for (j = 0; j < 4; j++) A[i][j] = K[i][j] + (i == j ? mu : 0.0);
                s2[i] = F[i];
            }
            dense_solve(A, s2);
            CFT_REQUIRE(t, (sim = weighted_film(&r, &start, kc)) != NULL, "3 x 1 film");
            sim->sc.max_updates = 2;
            st = cfi_relax(sim);
            v = cfi_solver_scratch(sim, 0);
            for (i = 0; i < 4; i++) {
                ex = fmax(ex, fabs(v[i] - s2[i]));
                size = fmax(size, fabs(s2[i]));
            }
            if (t->verbose)
                printf("    the tie, step 2: mu %.17g, s (%.6f, %.6f, %.6f, %.6f), newton's off by "
                       "%.3g\n", mu, s2[0], s2[1], s2[2], s2[3], ex);
            CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT && ex < 1e-12 * size,
                      "the tie, cap 2: %s, step (%.17g, %.17g, %.17g, %.17g), want the step at mu "
                      "%.17g (1/3 after rho = 1): (%.17g, %.17g, %.17g, %.17g)", cf_status_name(st),
                      v[0], v[1], v[2], v[3], mu, s2[0], s2[1], s2[2], s2[3]);
        }
        cft_sim_close(&r);
    }
}

/* A 2 x 1 film on a coarse grid (white-box): A hangs from P = (0, 2^48) by a spring of
 * stiffness ka and natural length la near 0.968, 1 long (the doubles in [2^48, 2^49) are the
 * multiples of 1/16, so A's y moves only by multiples of 1/16). B, cut from A (A-B broken),
 * stands at its natural length 1 on a spring of stiffness -2: no force, so it never moves, but
 * its y pivot mu - 2 is below mu / 2 at mu = 1 and not at mu = 10. */
static cf_sim *coarse_film(cft_sim *r, double ka, double la)
{
    cf_scene s;
    cf_sim *sim;
    newton_scene(&s, 2, 1);
    s.max_updates = 1000;
    if (!(sim = cft_sim_open(r, &s))) return NULL;
    cft_break_by_hand(sim, cft_h_index(2, 0, 1));
    sim->y[0] = 0x1p48;
    sim->y[2] = 0x1p48 + 1.0;
    sim->k[cft_v_index(2, 1, 0, 0)] = ka;
    sim->l0[cft_v_index(2, 1, 0, 0)] = la;
    sim->k[cft_v_index(2, 1, 1, 0)] = -2.0;
    return sim;
}

/* "when rejected steps raise mu beyond [MU_MAX = 1e12] ... CF_ERR_DIVERGED" (relax_newton.c):
 * a shift of exactly 1e12 is not beyond it, one of 1e12 (1 + 5e-16) is. coarse_film(ka, la),
 * A stretched by d = 1 - la = 0.0322: the first factorization fails (B's pivot), the one at
 * mu = 10 does not, and A's step is s = -ka d / (ka + 10) = -0.0319 in y (x has no force),
 * checked in the scratch. That is more than half of 1/16: A lands 1/16 lower, compressed by
 * 1/16 - d = 0.0303, past the spring's rest, and the energy falls by much less than pred:
 * rho = act / pred = 0.115 (E by cft_energy before and after, pred rebuilt from the step),
 * accepted, mu <- 10 (1 - c^3), c = 2 rho - 1, nu = 2 (relax_newton.c's header). Every step
 * from there, at mu >= 14.5, is ka 0.0303 / (ka + mu) < 0.0299 < 1/32 long: it rounds to
 * nothing, so each trial is rejected (E unchanged: newton/unmoved_step) and multiplies mu by
 * nu = 2, 4, ..., 256: by 2^36 after 8. ka and la were found by a search so that mu after the
 * first step is exactly 1e12 / 2^36 (the first state: 1e12 = MU_MAX after the 8th rejection,
 * so a 9th trial, rejected too, ends the relaxation: CF_ERR_DIVERGED after 1 + 9 trials + 8
 * restoring evaluations = 18) or in (1e12, 1e12 + 1] / 2^36 (the second: beyond MU_MAX after
 * the 8th, diverged after 1 + 8 + 7 = 16); the test first checks that mu, from rho, is there.
 * Fails on `mu >= MU_MAX` after a rejection (the first state diverged after 16) and on MU_MAX
 * 1e12 + 1 (the second after 18). */
static void test_newton_shift_limit_after_rejections(cft *t)
{
    static const struct {
        double ka, la;
        int64_t evaluations;
    } cases[2] = {{0x1.f4000003fa917p+9, 0x1.ef82841029af8p-1, 18},
                  {0x1.f4000003fa96fp+9, 0x1.ef82841029af8p-1, 16}};
    int c;
    for (c = 0; c < 2; c++) {
        const double ka = cases[c].ka, la = cases[c].la, y0 = 0x1p48 + 1.0;
        double e0, e1, pred, tt, rho, cc, shrink, mu, mu8, fy;
        cft_sim r, r0;
        cf_sim *sim, *start;
        cf_status st;
        CFT_REQUIRE(t, (start = coarse_film(&r0, ka, la)) != NULL, "2 x 1 film");
        (void)cfi_forces(start);
        e0 = cft_energy(start);
        fy = start->fy[2];
        CFT_REQUIRE(t, (sim = coarse_film(&r, ka, la)) != NULL, "2 x 1 film");
        sim->sc.max_updates = 1;
        st = cfi_relax(sim);
        pred = rebuilt_pred(start, cfi_solver_scratch(sim, 0), 10.0, &tt);
        e1 = cft_energy(sim);
        rho = (e0 - e1) / pred;
        cc = 2.0 * rho - 1.0;
        shrink = 1.0 - cc * cc * cc;
        mu = 10.0 * (shrink > 1.0 / 3.0 ? shrink : 1.0 / 3.0);
        mu8 = mu * 0x1p36;
        if (t->verbose)
            printf("    state %d: step %.6f (by hand %.6f), y %.17g, rho %.17g, mu %.17g, "
                   "times 2^36 %.17g\n", c, cfi_solver_scratch(sim, 0)[1], fy / (ka + 10.0),
                   sim->y[2] - y0, rho, mu, mu8);
        CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT && sim->y[2] == y0 - 0.0625 && sim->x[2] == 0.0 &&
                         sim->x[3] == 1.0 && sim->y[3] == 1.0 &&
                         fabs(cfi_solver_scratch(sim, 0)[1] - fy / (ka + 10.0)) < 1e-15 &&
                         tt == 1.0 && rho > 0.1 && rho < 0.12 &&
                         (c == 0 ? mu8 == 1e12 : mu8 > 1e12 && mu8 <= 1e12 + 1.0),
                  "state %d, cap 1: %s, A moved by %.17g (want -1/16), step %.17g (at mu 10: "
                  "%.17g), rho %.17g, mu %.17g: mu 2^36 %.17g, want %s", c, cf_status_name(st),
                  sim->y[2] - y0, cfi_solver_scratch(sim, 0)[1], fy / (ka + 10.0), rho, mu, mu8,
                  c == 0 ? "1e12 exactly" : "in (1e12, 1e12 + 1]");
        cft_sim_close(&r);
        cft_sim_close(&r0);
        CFT_REQUIRE(t, (sim = coarse_film(&r, ka, la)) != NULL, "2 x 1 film");
        st = cfi_relax(sim);
        if (t->verbose)
            printf("    state %d: %s after %lld evaluations, A moved by %g\n", c,
                   cf_status_name(st), (long long)sim->last_relax.updates, sim->y[2] - y0);
        CFT_CHECK(t, st == CF_ERR_DIVERGED && sim->last_relax.updates == cases[c].evaluations &&
                         sim->y[2] == y0 - 0.0625,
                  "state %d (mu 2^36 %s 1e12): %s after %lld evaluations, A moved by %.17g: want "
                  "CF_ERR_DIVERGED after %lld, at the first step's end", c, c ? ">" : "==",
                  cf_status_name(st), (long long)sim->last_relax.updates, sim->y[2] - y0,
                  (long long)cases[c].evaluations);
        cft_sim_close(&r);
    }
}

void suite_newton(cft *t)
{
    cft_run(t, "newton/equilibrium", CFT_QUICK, test_newton_equilibrium);
    cft_run(t, "newton/small_force", CFT_QUICK, test_newton_small_force);
    cft_run(t, "newton/rejects", CFT_QUICK, test_newton_rejects);
    cft_run(t, "newton/tall_film", CFT_QUICK, test_newton_tall_film);
    cft_run(t, "newton/rejected_step", CFT_QUICK, test_newton_rejected_step);
    cft_run(t, "newton/stall", CFT_QUICK, test_newton_stall);
    cft_run(t, "newton/noise_floor", CFT_QUICK, test_newton_noise_floor);
    cft_run(t, "newton/numbering", CFT_QUICK, test_newton_numbering);
    cft_run(t, "newton/step_rules", CFT_QUICK, test_newton_step_rules);
    cft_run(t, "newton/noise_floor_high_energy", CFT_QUICK, test_newton_noise_floor_high_energy);
    cft_run(t, "newton/lm_steps_by_hand", CFT_QUICK, test_newton_lm_steps_by_hand);
    cft_run(t, "newton/stops_strictly_below_ftol", CFT_QUICK,
            test_newton_stops_strictly_below_ftol);
    cft_run(t, "newton/readings_without_steps", CFT_QUICK, test_newton_readings_without_steps);
    cft_run(t, "newton/factorization_retry", CFT_QUICK, test_newton_factorization_retry);
    cft_run(t, "newton/trace_every_evaluation", CFT_QUICK, test_newton_trace_every_evaluation);
    cft_run(t, "newton/rejections_double_nu", CFT_QUICK, test_newton_rejections_double_nu);
    cft_run(t, "newton/pivot_at_half_mu", CFT_QUICK, test_newton_pivot_at_half_mu);
    cft_run(t, "newton/pivot_below_half_mu", CFT_QUICK, test_newton_pivot_below_half_mu);
    cft_run(t, "newton/rejections_dense", CFT_QUICK, test_newton_rejections_dense);
    cft_run(t, "newton/workspace_end", CFT_QUICK, test_newton_workspace_end);
    cft_run(t, "newton/stops_on_a_rejected_trial", CFT_QUICK,
            test_newton_stops_on_a_rejected_trial);
    cft_run(t, "newton/shift_at_mu_max", CFT_QUICK, test_newton_shift_at_mu_max);
    cft_run(t, "newton/writes_own_arrays", CFT_QUICK, test_newton_writes_own_arrays);
    cft_run(t, "newton/unmoved_step", CFT_QUICK, test_newton_unmoved_step);
    cft_run(t, "newton/noise_rule_boundary", CFT_QUICK, test_newton_noise_rule_boundary);
    cft_run(t, "newton/shift_limit_after_rejections", CFT_QUICK,
            test_newton_shift_limit_after_rejections);
    cft_run(t, "newton/l20h8_force_history", CFT_FULL, test_newton_l20h8_force);
}
