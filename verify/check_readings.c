/* check_readings.c - suite "readings": the readings of the paper that spec section 8 listed as
 * untried, each a scene option whose default is the behaviour before it existed
 * (docs/model.md, docs/calibration.md "Untried readings"):
 *   criterion = stagnation_rel  criterion (b) as a relative change      (relax_paper.c)
 *   fixed_updates = N           exactly N updates per relaxation        (relax_paper.c)
 *   dry_schedule = front        only the front layer shrinks            (drying.c)
 *   slip_site = bottom          slip on the sample's bottom row         (relax_paper.c)
 *   peel_rule = side            peeling judged per side of a crack      (topology.c)
 *   substrate_k = k             springs within the substrate row        (relax_paper.c)
 * Each test fails when its option does nothing or does something else than documented: the
 * stopping update of a relaxation is checked to be the first one that satisfies the rule (a cap
 * of one update less must be hit), the drying steps of every layer are compared with the
 * schedule written out by hand, slip is checked on which nodes move, and peeling on hand-built
 * broken sets. White box through sim.h, plus the scene parser for the new keys. */
#include "runner.h"
#include "scene_file.h"
#include "sim.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* L = 12, H = 3: the engine suite's small scene; its first relaxation is about 1e5 updates. */
static void small(cf_scene *s)
{
    cf_scene_default(s);
    s->L = 12;
    s->H = 3;
}

/* Updates of the first relaxation (T = 1) of scene s, and its status; -1 if no workspace. */
static int64_t first_relax(const cf_scene *s, cf_status *st, cf_relax_record *rec)
{
    cft_sim w;
    cf_sim *sim = cft_sim_open(&w, s);
    int saturated;
    int64_t n;
    *st = CF_ERR_WORKSPACE; /* (gcc -O3 cannot see that the callers test the -1 first) */
    memset(rec, 0, sizeof *rec);
    if (!sim) return -1;
    sim->T = 1;
    cf_drying_apply(sim, 1, &saturated);
    *st = cf_relax(sim);
    *rec = sim->last_relax;
    n = sim->last_relax.updates;
    cft_sim_close(&w);
    return n;
}

/* ---- criterion = stagnation_rel ----------------------------------------------------------- */

static void test_relative_stagnation(cft *t)
{
    cf_scene s;
    cf_status st;
    cf_relax_record rec, abs_rec;
    int64_t n, n_abs;
    small(&s);
    n_abs = first_relax(&s, &st, &abs_rec);
    CFT_REQUIRE(t, n_abs > 0 && st == CF_OK, "absolute stagnation: %lld updates, %s",
                (long long)n_abs, cf_status_name(st));
    s.criterion = CF_CRIT_STAGNATION_REL;
    s.ftol = 1e-5; /* relative: the stop is |df| < 1e-5 fmax, about 1e-7 at fmax 1e-2 */
    n = first_relax(&s, &st, &rec);
    CFT_REQUIRE(t, n > 0 && st == CF_OK, "relative: %lld updates, %s", (long long)n,
                cf_status_name(st));
    CFT_CHECK(t, fabs(rec.fmax_last - rec.fmax_prev) < s.ftol * rec.fmax_prev,
              "stopped at |df| = %g, not below ftol fmax(k-1) = %g",
              fabs(rec.fmax_last - rec.fmax_prev), s.ftol * rec.fmax_prev);
    /* the first k: a cap of n - 1 updates must be reached before the criterion holds */
    s.max_updates = n - 1;
    CFT_CHECK(t, first_relax(&s, &st, &rec) == n - 1 && st == CF_ERR_UPDATE_LIMIT,
              "the relative criterion held before update %lld (%s)", (long long)n,
              cf_status_name(st));
    /* and the reading differs from the absolute one at the same ftol */
    s.max_updates = 1000000000;
    s.criterion = CF_CRIT_STAGNATION;
    CFT_CHECK(t, first_relax(&s, &st, &rec) != n, "relative and absolute stop at the same k %lld",
              (long long)n);
}

/* ---- fixed_updates ------------------------------------------------------------------------ */

static void test_fixed_updates(cft *t)
{
    cf_scene s;
    cf_status st;
    cf_relax_record rec;
    cft_sim w;
    cf_sim *sim;
    int i;
    small(&s);
    s.fixed_updates = 777; /* far fewer than the criterion needs at T = 1 */
    CFT_CHECK(t, first_relax(&s, &st, &rec) == 777 && st == CF_OK, "%lld updates, %s",
              (long long)rec.updates, cf_status_name(st));
    s.fixed_updates = 300000; /* more than the criterion needs: the criterion must be ignored */
    CFT_CHECK(t, first_relax(&s, &st, &rec) == 300000 && st == CF_OK, "%lld updates, %s",
              (long long)rec.updates, cf_status_name(st));
    /* a whole run: every relaxation is exactly N updates, also the ones after a break */
    small(&s);
    s.fixed_updates = 2000;
    s.breaks = CF_BREAK_UNTIL_STABLE;
    s.max_steps = 12;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    for (i = 0; i < 12; i++) {
        const int64_t before = sim->updates;
        const int nb = sim->n_breaks;
        st = cf_step(sim);
        CFT_REQUIRE(t, st == CF_OK, "T=%d: %s", sim->T, cf_status_name(st));
        CFT_CHECK(t, sim->updates - before == 2000 * (int64_t)(1 + sim->n_breaks - nb),
                  "T=%d: %lld updates for %d breaks", sim->T, (long long)(sim->updates - before),
                  sim->n_breaks - nb);
        if (cf_done(sim)) break;
    }
    cft_sim_close(&w);
}

/* ---- dry_schedule = front ----------------------------------------------------------------- */

/* The drying step of each layer p = lowest..H read back from the natural lengths. */
static int step_of_length(const cf_scene *s, double l)
{
    int n;
    for (n = 0; n < 2000; n++)
        if (cf_dry_length(s->b, s->r, n) == l) return n;
    return -1;
}

static int layer_length_step(const cf_sim *sim, int p)
{
    const int L = sim->L;
    const double l = p >= 1 ? sim->l0[(p - 1) * (L - 1)] : sim->l0[sim->n_horizontal];
    return step_of_length(&sim->sc, l);
}

static void test_front_schedule(cft *t)
{
    /* H = 3, td = 2: the front spends 2 timesteps at each of layers 3, 2, 1, then starts again */
    static const int want[12][3] = { /* steps of layers 3, 2, 1 after T = 1..12 */
        {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {2, 2, 0}, {2, 2, 1}, {2, 2, 2},
        {3, 2, 2}, {4, 2, 2}, {4, 3, 2}, {4, 4, 2}, {4, 4, 3}, {4, 4, 4}};
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int T, p, sat;
    small(&s);
    s.td = 2;
    s.dry_schedule = CF_DRY_FRONT;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    for (T = 1; T <= 12; T++) {
        int changed = cf_drying_apply(sim, T, &sat), i, ok = 1;
        for (p = 3; p >= 1; p--) {
            const int got = layer_length_step(sim, p);
            CFT_CHECK(t, got == want[T - 1][3 - p], "T=%d layer %d at step %d, want %d", T, p,
                      got, want[T - 1][3 - p]);
        }
        /* every spring of a layer has the layer's length (vertical ones of p < H included) */
        for (i = 0; i < sim->springs; i++) {
            cf_spring_kind k = cf_spring_kind_of(sim, i);
            int a, b, row;
            cf_spring_nodes(sim, i, &a, &b);
            row = a / sim->L;
            if (k == CF_SPRING_ADHESION) { ok &= sim->l0[i] == 1.0; continue; }
            ok &= step_of_length(&s, sim->l0[i]) == want[T - 1][3 - row];
        }
        CFT_CHECK(t, ok, "T=%d: a spring's length is not its layer's", T);
        CFT_CHECK(t, changed && !sat, "T=%d: changed %d saturated %d", T, changed, sat);
    }
    /* saturation is reported at the first T at which the lowest layer (the last of a sweep)
     * reaches the saturation step, and every layer has then reached it */
    for (T = 13; T < 2000; T++) {
        const int before = layer_length_step(sim, 1) >= sim->layer_step_sat;
        cf_drying_apply(sim, T, &sat);
        CFT_REQUIRE(t, !before, "T=%d: layer 1 saturated earlier but not reported", T);
        if (layer_length_step(sim, 1) >= sim->layer_step_sat) break;
        CFT_REQUIRE(t, !sat, "T=%d: saturated before layer 1 is", T);
    }
    CFT_CHECK(t, sat && layer_length_step(sim, 3) >= sim->layer_step_sat &&
                     layer_length_step(sim, 2) >= sim->layer_step_sat,
              "T=%d: saturated %d with layers at %d %d %d", T, sat, layer_length_step(sim, 3),
              layer_length_step(sim, 2), layer_length_step(sim, 1));
    /* the lag schedule (default) at the same T differs: every started layer shrinks */
    cft_sim_close(&w);
    small(&s);
    s.td = 2;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    cf_drying_apply(sim, 8, &sat);
    CFT_CHECK(t, layer_length_step(sim, 3) == 8 && layer_length_step(sim, 2) == 6 &&
                     layer_length_step(sim, 1) == 4,
              "lag schedule at T=8: %d %d %d", layer_length_step(sim, 3),
              layer_length_step(sim, 2), layer_length_step(sim, 1));
    cft_sim_close(&w);
}

/* With adhesion_dries the adhesion springs are one more layer at the end of the sweep. */
static void test_front_with_adhesion(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int sat, nh;
    small(&s);
    s.dry_schedule = CF_DRY_FRONT;
    s.adhesion_dries = 1;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    nh = sim->n_horizontal;
    cf_drying_apply(sim, 3, &sat); /* td = 1: layers 3, 2, 1 have one step, adhesion none */
    CFT_CHECK(t, layer_length_step(sim, 1) == 1 && sim->l0[nh] == 1.0, "T=3: %d, adhesion %g",
              layer_length_step(sim, 1), sim->l0[nh]);
    cf_drying_apply(sim, 4, &sat);
    CFT_CHECK(t, step_of_length(&s, sim->l0[nh]) == 1 && layer_length_step(sim, 3) == 1,
              "T=4: adhesion at %d, top at %d", step_of_length(&s, sim->l0[nh]),
              layer_length_step(sim, 3));
    cf_drying_apply(sim, 5, &sat);
    CFT_CHECK(t, layer_length_step(sim, 3) == 2, "T=5: top at %d", layer_length_step(sim, 3));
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
    small(&s);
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
    f2 = cf_forces(sim);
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

/* ---- peel_rule = side --------------------------------------------------------------------- */

static void brk(cf_sim *sim, int s)
{
    sim->broken[s] = 1;
    sim->k[s] = 0.0;
}

static void test_peel_side(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    int c, p, h, i, j, rule;
    for (rule = 0; rule < 2; rule++) {
        const int side = rule == 1;
        small(&s);
        s.peel_rule = side ? CF_PEEL_SIDE : CF_PEEL_ALL;
        sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != 0, "no workspace");
        /* no crack, every adhesion spring but the rightmost broken: not peeled by either rule */
        for (i = 0; i < sim->L - 1; i++) brk(sim, sim->n_horizontal + i);
        cf_topology_update(sim, &c, &p, &h);
        CFT_CHECK(t, !c && !p, "%s: one spring holds: cracked %d peeled %d", side ? "side" : "all",
                  c, p);
        /* a straight cut between columns 3 and 4: the left side (columns 0..3) is held by
         * nothing, the right side by the last adhesion spring */
        for (j = 1; j <= sim->H; j++) brk(sim, (j - 1) * (sim->L - 1) + 3);
        cf_topology_update(sim, &c, &p, &h);
        CFT_CHECK(t, c && p == side, "%s: left side lifted: cracked %d peeled %d, want %d",
                  side ? "side" : "all", c, p, side);
        /* the last adhesion spring too: peeled by both rules */
        brk(sim, sim->n_horizontal + sim->L - 1);
        cf_topology_update(sim, &c, &p, &h);
        CFT_CHECK(t, p == 1, "%s: all adhesion broken, peeled %d", side ? "side" : "all", p);
        cft_sim_close(&w);
    }
    /* a piece above a horizontal crack has no node in row 1: it is not a lifted side */
    small(&s);
    s.peel_rule = CF_PEEL_SIDE;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    for (i = 0; i < sim->L; i++) brk(sim, sim->n_horizontal + 2 * sim->L + i); /* rows 2-3 */
    cf_topology_update(sim, &c, &p, &h);
    CFT_CHECK(t, h && !p && !c, "horizontal crack: hcracked %d peeled %d cracked %d", h, p, c);
    cft_sim_close(&w);
}

/* ---- substrate_k ------------------------------------------------------------------------ */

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
    small(&s);
    s.vth = 0.0;
    a = cft_sim_open(&w0, &s);
    s.substrate_k = 2.0;
    b = cft_sim_open(&w2, &s);
    CFT_REQUIRE(t, a && b, "no workspace");
    a->x[5] += 0.1;
    b->x[5] += 0.1;
    cf_forces(a);
    cf_forces(b);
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
    small(&s);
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
    small(&s);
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

/* ---- scene keys --------------------------------------------------------------------------- */

static void test_keys(cft *t)
{
    cf_scene s, d;
    char err[512];
    const char *field = 0, *why = 0;
    cf_scene_default(&d);
    CFT_CHECK(t, d.fixed_updates == 0 && d.dry_schedule == CF_DRY_LAG &&
                     d.slip_site == CF_SLIP_SUBSTRATE && d.peel_rule == CF_PEEL_ALL &&
                     d.criterion == CF_CRIT_STAGNATION,
              "defaults are not the behaviour before the readings");
    cf_scene_default(&s);
    CFT_REQUIRE(t, scene_parse_text("criterion = stagnation_rel\nfixed_updates = 5000\n"
                                    "dry_schedule = front\nslip_site = bottom\npeel_rule = side\n",
                                    "r.scene", &s, err, sizeof err) == 0,
                "parse: %s", err);
    CFT_CHECK(t, s.criterion == CF_CRIT_STAGNATION_REL && s.fixed_updates == 5000 &&
                     s.dry_schedule == CF_DRY_FRONT && s.slip_site == CF_SLIP_BOTTOM &&
                     s.peel_rule == CF_PEEL_SIDE,
              "parsed values wrong");
    cf_scene_default(&s);
    CFT_CHECK(t, scene_parse_text("dry_schedule = wave\n", "r.scene", &s, err, sizeof err) != 0 &&
                     strstr(err, "r.scene:1") && strstr(err, "dry_schedule") && strstr(err, "front"),
              "bad enum: '%s'", err);
    CFT_CHECK(t, scene_parse_text("fixed_updates = -1\n", "r.scene", &s, err, sizeof err) != 0 &&
                     strstr(err, "fixed_updates") && strstr(err, "[0, 1000000000]"),
              "bad fixed_updates: '%s'", err);
    cf_scene_default(&s);
    s.peel_rule = (cf_peel_rule)7;
    CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE && !strcmp(field, "peel_rule"),
              "peel_rule 7: field '%s'", field);
    cf_scene_default(&s);
    s.slip_site = (cf_slip_site)-1;
    CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE && !strcmp(field, "slip_site"),
              "slip_site -1: field '%s'", field);
    cf_scene_default(&s);
    s.criterion = (cf_criterion)3;
    CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE && !strcmp(field, "criterion"),
              "criterion 3: field '%s'", field);
    cf_scene_default(&s);
    s.fixed_updates = 1000000001;
    CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE &&
                     !strcmp(field, "fixed_updates"),
              "fixed_updates 1e9+1: field '%s'", field);
}

void suite_readings(cft *t)
{
    cft_run(t, "readings/keys", CFT_QUICK, test_keys);
    cft_run(t, "readings/stagnation_rel_first_k", CFT_QUICK, test_relative_stagnation);
    cft_run(t, "readings/fixed_updates", CFT_QUICK, test_fixed_updates);
    cft_run(t, "readings/front_schedule", CFT_QUICK, test_front_schedule);
    cft_run(t, "readings/front_with_adhesion", CFT_QUICK, test_front_with_adhesion);
    cft_run(t, "readings/bottom_slip", CFT_QUICK, test_bottom_slip);
    cft_run(t, "readings/peel_side", CFT_QUICK, test_peel_side);
    cft_run(t, "readings/substrate_springs", CFT_QUICK, test_substrate_springs);
}
