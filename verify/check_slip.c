/* check_slip.c - suite "slip": the substrate's slip (docs/model.md, Slip; src/core/forces.c).
 * With a finite threshold vth a substrate node is held in x while its adhesion spring pulls it
 * by at most vth and otherwise feels the full pull (gate) or the pull less vth (Coulomb), and a
 * harmonic hold slip_ky in y; the site may instead be the sample's bottom row (slip_site =
 * bottom), and springs within the substrate row (substrate_k) may join the sliding nodes. Each
 * test fails when its rule does nothing or something else than documented: which nodes move,
 * the forces at the final state against the rule written out here, the forces of the substrate
 * springs by hand, and the scenes refused. The bit-exact forces of every slipping node are
 * verlet/slip_substrate_forces_bits. White box through sim.h. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "forces.h" /* white-box: the kernel */
#include "runner.h"
#include "util.h"

static double max_substrate_dx(const cf_sim *sim)
{
    const double *x = cf_positions_x(sim);
    double m = 0.0;
    int i;
    for (i = 0; i < sim->L; i++)
        if (fabs(x[i] - (double)i) > m) m = fabs(x[i] - (double)i);
    return m;
}


/* The gate at the current state: a substrate node's horizontal force is zero while the
 * adhesion spring pulls it by at most vth, the full pull (gate) or pull - sign vth (Coulomb)
 * otherwise. Returns how many nodes are above the threshold. */
static int check_gate(cft *t, cf_sim *sim)
{
    const int nh = sim->n_horizontal;
    const double vth = sim->sc.vth;
    int i, above = 0;
    cfi_forces(sim);
    for (i = 0; i < sim->L; i++) {
        const double pull = sim->sfx[nh + i];
        double want;
        if (fabs(pull) <= vth) want = 0.0;
        else if (sim->sc.slip_rule == CF_SLIP_COULOMB) want = pull > 0.0 ? pull - vth : pull + vth;
        else want = pull;
        if (fabs(pull) > vth) above++;
        CFT_CHECK(t, cft_same_bits(sim->fx[i], want), "substrate node %d: pull %.6e, vth %g: fx "
                  "%.17g, want %.17g", i, pull, vth, sim->fx[i], want);
    }
    return above;
}

static void slip_run(cft *t, cf_slip_rule rule, int L, int H, int steps)
{
    cf_scene s;
    cft_sim w, ref;
    int above;
    cft_film_scene(&s, L, H);
    s.vth = 1e-4;
    s.slip_rule = rule;
    CFT_REQUIRE(t, cft_sim_open(&w, &s), "cf_init");
    CFT_REQUIRE(t, w.sim->slip == 1, "vth = 1e-4 does not switch slip on");
    CFT_CHECK(t, cft_step_to(w.sim, steps) == 0, "stepping failed");
    above = check_gate(t, w.sim);
    CFT_CHECK(t, max_substrate_dx(w.sim) > 1e-6, "%s, vth 1e-4: substrate nodes moved at most "
              "%.3e horizontally in %d timesteps", rule == CF_SLIP_GATE ? "gate" : "coulomb",
              max_substrate_dx(w.sim), w.sim->T);
    if (t->verbose)
        printf("    %s: T=%d max |x_i - i| = %.3e, %d of %d nodes above vth now\n",
               rule == CF_SLIP_GATE ? "gate" : "coulomb", w.sim->T, max_substrate_dx(w.sim), above,
               w.sim->L);
    /* no slip: the same scene with vth = inf differs and keeps the substrate exactly in place */
    s.vth = HUGE_VAL;
    CFT_REQUIRE(t, cft_sim_open(&ref, &s), "cf_init");
    CFT_REQUIRE(t, ref.sim->slip == 0, "vth = inf leaves slip on");
    CFT_CHECK(t, cft_step_to(ref.sim, steps) == 0, "stepping failed");
    CFT_CHECK(t, cft_substrate_at_rest(ref.sim),
              "vth = inf: a substrate node is not at exactly (i, 0)");
    CFT_CHECK(t, cf_state_hash(ref.sim) != cf_state_hash(w.sim), "slip made no difference");
    cft_sim_close(&w);
    cft_sim_close(&ref);
}

/* L = 8, H = 1: the substrate starts to slide at T = 2 (L = 12, H = 3: at T = 3). */
static void test_slip_gate(cft *t) { slip_run(t, CF_SLIP_GATE, 8, 1, 3); }
static void test_slip_coulomb(cft *t) { slip_run(t, CF_SLIP_COULOMB, 8, 1, 3); }

/* Slip on, but vth above every force: the substrate may move vertically (harmonic hold) but
 * never horizontally, and x stays bit for bit i. */
static void test_slip_never_exceeded(cft *t)
{
    cf_scene s;
    cft_sim w;
    int i, moved_y = 0;
    cft_film_scene(&s, 8, 1);
    s.vth = 1e300;
    CFT_REQUIRE(t, cft_sim_open(&w, &s), "cf_init");
    CFT_REQUIRE(t, w.sim->slip == 1, "finite vth does not switch slip on");
    CFT_CHECK(t, cft_step_to(w.sim, 3) == 0, "stepping failed");
    for (i = 0; i < w.sim->L; i++) {
        CFT_CHECK(t, cft_same_bits(w.sim->x[i], (double)i), "vth 1e300: substrate node %d moved to "
                  "x = %.17g", i, w.sim->x[i]);
        if (w.sim->y[i] != 0.0) moved_y = 1;
    }
    CFT_CHECK(t, moved_y, "slip on but no substrate node moved vertically (harmonic hold unused?)");
    CFT_CHECK(t, check_gate(t, w.sim) == 0, "a force above 1e300");
    cft_sim_close(&w);
}

/* A whole run with slip: the substrate ends displaced and the gate holds at the end (the
 * no-slip whole runs check the substrate stays exactly in place). */
static void test_slip_whole_run(cft *t)
{
    cf_scene s;
    cft_sim w;
    cft_small_film(&s);
    s.vth = 1e-4;
    CFT_REQUIRE(t, cft_sim_open(&w, &s), "cf_init");
    CFT_REQUIRE(t, cf_run(w.sim) == CF_OK, "slip run failed");
    CFT_CHECK(t, max_substrate_dx(w.sim) > 1e-6, "slip run: substrate moved at most %.3e",
              max_substrate_dx(w.sim));
    check_gate(t, w.sim);
    cft_sim_close(&w);
}

/* ---- slip_site = bottom ------------------------------------------------------------------- */

static void test_bottom_slip(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int i, T, fixed_sub = 1, pinned = 1, moved = 0, gated = 1;
    double f2;
    cft_small_film(&s);
    s.vth = 1e3; /* finite, but no force reaches it: row 1 must never move horizontally */
    s.slip_site = CF_SLIP_BOTTOM;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    CFT_CHECK(t, sim->slip == 0 && sim->slip_bottom == 1, "slip %d slip_bottom %d", sim->slip,
              sim->slip_bottom);
    for (T = 0; T < 4; T++) CFT_REQUIRE(t, cf_step(sim) == CF_OK, "step %d", T + 1);
    for (i = 0; i < sim->L; i++) {
        fixed_sub &= sim->x[i] == (double)i && sim->y[i] == 0.0;
        pinned &= sim->x[sim->L + i] == (double)i;
        moved |= sim->y[sim->L + i] != 1.0;
    }
    CFT_CHECK(t, fixed_sub, "a substrate node moved");
    CFT_CHECK(t, pinned, "a bottom-row node moved horizontally under |Fx| <= vth");
    CFT_CHECK(t, moved, "no bottom-row node moved vertically");
    cft_sim_close(&w);

    /* vth = 1e-4: row 1 slides where |Fx| > vth; forces of pinned nodes are zeroed, and the
     * returned fmax is that of the gated forces */
    s.vth = 1e-4;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    for (T = 0; T < 4; T++) CFT_REQUIRE(t, cf_step(sim) == CF_OK, "step %d", T + 1);
    moved = 0;
    for (i = 0; i < sim->L; i++) moved |= sim->x[sim->L + i] != (double)i;
    CFT_CHECK(t, moved, "vth = 1e-4: no bottom-row node slid");
    f2 = cfi_forces(sim);
    {
        double m = 0.0;
        for (i = sim->L; i < sim->nodes; i++) {
            const double g = sim->fx[i] * sim->fx[i] + sim->fy[i] * sim->fy[i];
            m = g > m ? g : m;
        }
        for (i = sim->L; i < 2 * sim->L; i++)
            gated &= sim->fx[i] == 0.0 || fabs(sim->fx[i]) > 1e-4;
        CFT_CHECK(t, f2 == m, "fmax2 %g is not that of the gated forces %g", f2, m);
        CFT_CHECK(t, gated, "a bottom-row force within vth was not zeroed");
    }
    cft_sim_close(&w);

    /* substrate slip (the default site) differs: the substrate moves */
    s.slip_site = CF_SLIP_SUBSTRATE;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    for (T = 0; T < 4; T++) CFT_REQUIRE(t, cf_step(sim) == CF_OK, "step %d", T + 1);
    moved = 0;
    for (i = 0; i < sim->L; i++) moved |= sim->x[i] != (double)i;
    CFT_CHECK(t, moved, "substrate slip: no substrate node moved");
    cft_sim_close(&w);
}

/* A NaN position with slip_site = bottom is CF_ERR_NAN, as without slip: the gated row's force
 * maximum is taken NaN-blind, so the sum of the squares must carry the NaN out (forces.c,
 * bottom_slip). White-box: the NaN is written into row 2. */
static void test_bottom_slip_nan(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    cf_status st;
    cft_small_film(&s);
    s.vth = 1e-4;
    s.slip_site = CF_SLIP_BOTTOM;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    CFT_REQUIRE(t, cf_step(sim) == CF_OK, "step 1");
    sim->x[2 * s.L + 3] = strtod("nan", 0);
    sim->sc.max_updates = 2000; /* a NaN missed would run on to the cap, not to CF_ERR_NAN */
    st = cf_step(sim);
    CFT_CHECK(t, st == CF_ERR_NAN, "NaN position, slip_site bottom: %s, want %s",
              cf_status_name(st), cf_status_name(CF_ERR_NAN));
    cft_sim_close(&w);
}

/* ---- substrate_k ------------------------------------------------------------------------ */

/* The substrate springs' pull off the line: substrate node 5 moved by (0.1, 0.02), its
 * neighbours 4 and 6 by (0, -0.03) and (0, 0.05); with substrate_k 2 node 5 feels, beyond its
 * force without the springs, c d for each spring d to a neighbour, c = (2 (|d| - 1)) / |d|, in
 * x and in y (the order of the sums as forces.c adds them: right - left); the end nodes of the
 * row feel their one spring only. */
static void test_substrate_springs_off_line(cft *t)
{
    cf_scene s;
    cft_sim w0, w2;
    cf_sim *sim[2];
    int c;
    cft_small_film(&s);
    s.vth = 0.0;
    for (c = 0; c < 2; c++) {
        s.substrate_k = c ? 2.0 : 0.0;
        sim[c] = cft_sim_open(c ? &w2 : &w0, &s);
        CFT_REQUIRE(t, sim[c] != NULL, "no workspace");
        sim[c]->x[5] += 0.1;
        sim[c]->y[5] += 0.02;
        sim[c]->y[4] -= 0.03;
        sim[c]->y[6] += 0.05;
        sim[c]->y[0] += 0.01;
        sim[c]->x[sim[c]->L - 1] -= 0.05;
        cfi_forces(sim[c]);
    }
    {
        const cf_sim *b = sim[1];
        const double rx = b->x[6] - b->x[5], ry = b->y[6] - b->y[5];
        const double lx = b->x[5] - b->x[4], ly = b->y[5] - b->y[4];
        const double lr = sqrt(rx * rx + ry * ry), ll = sqrt(lx * lx + ly * ly);
        const double cr = (2.0 * (lr - 1.0)) / lr, cl = (2.0 * (ll - 1.0)) / ll;
        const double want_x = sim[0]->fx[5] + (cr * rx - cl * lx);
        const double want_y = sim[0]->fy[5] + (cr * ry - cl * ly);
        CFT_CHECK(t, b->fx[5] == want_x, "node 5: fx %.17g, want %.17g", b->fx[5], want_x);
        CFT_CHECK(t, b->fy[5] == want_y, "node 5: fy %.17g, want %.17g", b->fy[5], want_y);
    }
    /* the row's ends have one substrate spring each: node 0 its right one, node L - 1 its left */
    for (c = 0; c < 2; c++) {
        const cf_sim *b = sim[1];
        const int n = c ? b->L - 1 : 0; /* its spring: to n - 1 (left) or to n + 1 (right) */
        const double dx = c ? b->x[n] - b->x[n - 1] : b->x[n + 1] - b->x[n];
        const double dy = c ? b->y[n] - b->y[n - 1] : b->y[n + 1] - b->y[n];
        const double len = sqrt(dx * dx + dy * dy), k = (2.0 * (len - 1.0)) / len;
        const double want = sim[0]->fx[n] + (c ? 0.0 - k * dx : k * dx - 0.0);
        CFT_CHECK(t, b->fx[n] == want, "end node %d: fx %.17g, want %.17g (one spring)", n,
                  b->fx[n], want);
    }
    cft_sim_close(&w0);
    cft_sim_close(&w2);
}

/* Every finite threshold switches slip on, the largest too: vth = DBL_MAX slides nothing (no
 * pull exceeds it) but holds the substrate by slip_ky instead of fixing it, on either slip site;
 * vth = inf is no slip. */
static void test_largest_finite_threshold(cft *t)
{
    static const double vths[] = {DBL_MAX, 1e300, HUGE_VAL};
    size_t i;
    int site;
    for (site = 0; site < 2; site++)
        for (i = 0; i < sizeof vths / sizeof vths[0]; i++) {
            cf_scene s;
            cft_sim w;
            cf_sim *sim;
            const int want = i < 2;
            cft_small_film(&s);
            s.vth = vths[i];
            s.slip_site = site ? CF_SLIP_BOTTOM : CF_SLIP_SUBSTRATE;
            sim = cft_sim_open(&w, &s);
            CFT_REQUIRE(t, sim != NULL, "vth %g: init", vths[i]);
            CFT_CHECK(t, (site ? sim->slip_bottom : sim->slip) == want,
                      "vth %g, slip site %s: slip %d, slip_bottom %d, want %s on", vths[i],
                      site ? "bottom" : "substrate", sim->slip, sim->slip_bottom,
                      want ? "that one" : "none");
            CFT_CHECK(t, (site ? sim->slip : sim->slip_bottom) == 0, "vth %g: the other site on",
                      vths[i]);
            cft_sim_close(&w);
        }
}

/* Undried lattice at rest, slip on with vth = 0 (every substrate node free in x): move substrate
 * node 5 right by 0.1. Without substrate springs only its adhesion spring pulls it back; with
 * substrate_k = 2 its two substrate springs (lengths 1.1 and 0.9) add exactly -0.4 in x, and
 * they push both neighbours right (one stretched, one compressed spring). Then a whole run
 * differs from the one without. */
static void test_substrate_springs(cft *t)
{
    cf_scene s;
    cft_sim w0, w2;
    cf_sim *a, *b;
    int T, differ = 0, i;
    cft_small_film(&s);
    s.vth = 0.0;
    a = cft_sim_open(&w0, &s);
    s.substrate_k = 2.0;
    b = cft_sim_open(&w2, &s);
    CFT_REQUIRE(t, a && b, "no workspace");
    a->x[5] += 0.1;
    b->x[5] += 0.1;
    cfi_forces(a);
    cfi_forces(b);
    {
        const double x5 = b->x[5], dr = 6.0 - x5, dl = x5 - 4.0;
        const double lr = sqrt(dr * dr + 0.0 * 0.0), ll = sqrt(dl * dl + 0.0 * 0.0);
        const double right = ((2.0 * (lr - 1.0)) / lr) * dr, left = ((2.0 * (ll - 1.0)) / ll) * dl;
        CFT_CHECK(t, b->fx[5] == a->fx[5] + (right - left), "node 5: fx %.17g, want %.17g",
                  b->fx[5], a->fx[5] + (right - left));
        CFT_CHECK(t, fabs((b->fx[5] - a->fx[5]) + 0.4) < 1e-12, "node 5: springs add %g, not -0.4",
                  b->fx[5] - a->fx[5]);
        CFT_CHECK(t, a->fx[4] == 0.0 && a->fx[6] == 0.0 && b->fx[4] > 0.0 && b->fx[6] > 0.0,
                  "neighbours: without %g %g, with %g %g", a->fx[4], a->fx[6], b->fx[4], b->fx[6]);
    }
    cft_sim_close(&w0);
    cft_sim_close(&w2);
    cft_small_film(&s);
    s.vth = 1e-4;
    a = cft_sim_open(&w0, &s);
    s.substrate_k = 1.0;
    b = cft_sim_open(&w2, &s);
    CFT_REQUIRE(t, a && b, "no workspace");
    for (T = 0; T < 3; T++)
        CFT_REQUIRE(t, cf_step(a) == CF_OK && cf_step(b) == CF_OK, "step %d", T + 1);
    for (i = 0; i < a->L; i++) differ |= a->x[i] != b->x[i];
    CFT_CHECK(t, differ, "substrate_k = 1 changed no substrate position");
    cft_sim_close(&w0);
    cft_sim_close(&w2);
    /* the stability bound grows with the springs */
    cft_small_film(&s);
    s.vth = 1e-4;
    s.dt = 0.45; /* 0.2025 max(8, 2 + 1 + 4 substrate_k): 1.62 < 2 at 0, 2.23 >= 2 at 2 */
    {
        const char *field = 0, *why = 0;
        CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_OK, "dt 0.45 without: %s", why);
        s.substrate_k = 2.0;
        CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE && !strcmp(field, "dt"),
                  "dt 0.45 with substrate_k 2: field '%s'", field ? field : "");
        /* the springs act only on a sliding substrate: anywhere else they are refused, on the
         * key that makes them idle (so that a scene file may name substrate_k first) */
        s.dt = 0.005;
        s.substrate_k = 1.0;
        s.slip_site = CF_SLIP_BOTTOM;
        CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE &&
                         !strcmp(field, "slip_site"),
                  "substrate_k 1 with slip_site bottom: field '%s'", field ? field : "");
        s.slip_site = CF_SLIP_SUBSTRATE;
        s.vth = HUGE_VAL;
        CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE && !strcmp(field, "vth"),
                  "substrate_k 1 without slip: field '%s'", field ? field : "");
        s.vth = 1e-4;
        s.substrate_k = -1.0;
        CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE &&
                         !strcmp(field, "substrate_k"),
                  "substrate_k -1: field '%s'", field ? field : "");
    }
}

/* With substrate_k = 0 there are no substrate springs (docs/model.md, Slip): a substrate node
 * feels its adhesion spring and the vertical hold only, whatever its neighbours do, even one
 * sitting on it (a zero-length substrate spring would give 0 / 0). So with node 5 moved onto
 * node 4 every substrate node's force is its adhesion spring's, sfx, and sfy - slip_ky k y
 * (vth = 0: the gate passes every nonzero Fx unchanged, as Coulomb's Fx - 0 does), and finite. */
static void test_no_substrate_springs_at_zero_k(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int i;
    cft_small_film(&s);
    s.vth = 0.0;
    s.substrate_k = 0.0;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != NULL, "no workspace");
    sim->x[5] = sim->x[4];
    sim->y[5] = sim->y[4];
    CFT_CHECK(t, isfinite(cfi_forces(sim)), "max f^2 not finite");
    for (i = 0; i < sim->L; i++) {
        const int a = sim->n_horizontal + i; /* node i's adhesion spring */
        const double want_x = sim->sfx[a] == 0.0 ? 0.0 : sim->sfx[a];
        const double want_y = sim->sfy[a] - (s.slip_ky * s.k) * sim->y[i];
        CFT_CHECK(t, sim->fx[i] == want_x && sim->fy[i] == want_y, "substrate node %d: force "
                  "(%.17g, %.17g), want (%.17g, %.17g)", i, sim->fx[i], sim->fy[i], want_x,
                  want_y);
    }
    cft_sim_close(&w);
}

void suite_slip(cft *t)
{
    cft_run(t, "slip/gate_moves_substrate", CFT_QUICK, test_slip_gate);
    cft_run(t, "slip/never_exceeded", CFT_QUICK, test_slip_never_exceeded);
    cft_run(t, "slip/coulomb_moves_substrate", CFT_QUICK, test_slip_coulomb);
    cft_run(t, "slip/bottom_row", CFT_QUICK, test_bottom_slip);
    cft_run(t, "slip/bottom_row_nan", CFT_QUICK, test_bottom_slip_nan);
    cft_run(t, "slip/substrate_springs", CFT_QUICK, test_substrate_springs);
    cft_run(t, "slip/largest_finite_threshold", CFT_QUICK, test_largest_finite_threshold);
    cft_run(t, "slip/substrate_springs_off_line", CFT_QUICK, test_substrate_springs_off_line);
    cft_run(t, "slip/no_substrate_springs_at_zero_k", CFT_QUICK,
            test_no_substrate_springs_at_zero_k);
    cft_run(t, "slip/whole_run", CFT_FULL, test_slip_whole_run);
}
