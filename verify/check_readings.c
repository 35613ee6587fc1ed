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
#include "forces.h" /* white-box: the kernel, and sim.h */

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
    cfi_drying_apply(sim, 1, &saturated);
    *st = cfi_relax(sim);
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
        int changed = cfi_drying_apply(sim, T, &sat), i, ok = 1;
        for (p = 3; p >= 1; p--) {
            const int got = layer_length_step(sim, p);
            CFT_CHECK(t, got == want[T - 1][3 - p], "T=%d layer %d at step %d, want %d", T, p,
                      got, want[T - 1][3 - p]);
        }
        /* every spring of a layer has the layer's length (vertical ones of p < H included) */
        for (i = 0; i < sim->springs; i++) {
            cf_spring_kind k = cfi_spring_kind_of(sim, i);
            int a, b, row;
            cfi_spring_nodes(sim, i, &a, &b);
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
        cfi_drying_apply(sim, T, &sat);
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
    cfi_drying_apply(sim, 8, &sat);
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
    cfi_drying_apply(sim, 3, &sat); /* td = 1: layers 3, 2, 1 have one step, adhesion none */
    CFT_CHECK(t, layer_length_step(sim, 1) == 1 && sim->l0[nh] == 1.0, "T=3: %d, adhesion %g",
              layer_length_step(sim, 1), sim->l0[nh]);
    cfi_drying_apply(sim, 4, &sat);
    CFT_CHECK(t, step_of_length(&s, sim->l0[nh]) == 1 && layer_length_step(sim, 3) == 1,
              "T=4: adhesion at %d, top at %d", step_of_length(&s, sim->l0[nh]),
              layer_length_step(sim, 3));
    cfi_drying_apply(sim, 5, &sat);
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
        cfi_topology_update(sim, &c, &p, &h);
        CFT_CHECK(t, !c && !p, "%s: one spring holds: cracked %d peeled %d", side ? "side" : "all",
                  c, p);
        /* a straight cut between columns 3 and 4: the left side (columns 0..3) is held by
         * nothing, the right side by the last adhesion spring */
        for (j = 1; j <= sim->H; j++) brk(sim, (j - 1) * (sim->L - 1) + 3);
        cfi_topology_update(sim, &c, &p, &h);
        CFT_CHECK(t, c && p == side, "%s: left side lifted: cracked %d peeled %d, want %d",
                  side ? "side" : "all", c, p, side);
        /* the last adhesion spring too: peeled by both rules */
        brk(sim, sim->n_horizontal + sim->L - 1);
        cfi_topology_update(sim, &c, &p, &h);
        CFT_CHECK(t, p == 1, "%s: all adhesion broken, peeled %d", side ? "side" : "all", p);
        cft_sim_close(&w);
    }
    /* a piece above a horizontal crack has no node in row 1: it is not a lifted side */
    small(&s);
    s.peel_rule = CF_PEEL_SIDE;
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != 0, "no workspace");
    for (i = 0; i < sim->L; i++) brk(sim, sim->n_horizontal + 2 * sim->L + i); /* rows 2-3 */
    cfi_topology_update(sim, &c, &p, &h);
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

/* ---- solvers flow and flow2 with the readings ----------------------------------------------- */

/* The three readings that change the relaxation, on the small film: each is the small scene with
 * one key changed (vth = 1e-4 for slip on the bottom row; fixed_updates = 3000 with
 * break-and-relax, so that relaxations after a break are fixed too). */
enum { RD_REL, RD_FIXED, RD_BOTTOM, RD_N };
static const char *const rd_name[RD_N] = {"stagnation_rel", "fixed_updates", "slip_site=bottom"};

static void reading_scene(cf_scene *s, int r)
{
    small(s);
    if (r == RD_REL) {
        s->criterion = CF_CRIT_STAGNATION_REL;
        s->ftol = 1e-5; /* the calibration's (docs/calibration.md) */
    } else if (r == RD_FIXED) {
        s->fixed_updates = 3000;
        s->breaks = CF_BREAK_UNTIL_STABLE;
    } else {
        s->vth = 1e-4;
        s->slip_site = CF_SLIP_BOTTOM;
    }
}

typedef struct run_out {
    cf_status st;
    uint64_t hash;
    cf_outcome outcome;
    int steps, n_breaks;
    int64_t updates;
    cf_break_event history[64]; /* the first 64 breaks (the small film has 40-50) */
} run_out;

/* A whole run of scene s (cf_run); 0 if no workspace. */
static int whole_run(const cf_scene *s, run_out *o)
{
    cft_sim w;
    cf_sim *sim = cft_sim_open(&w, s);
    cf_result r;
    int i;
    if (!sim) return 0;
    o->st = cf_run(sim);
    cf_result_get(sim, &r);
    o->hash = cf_state_hash(sim);
    o->outcome = r.outcome;
    o->steps = sim->T;
    o->n_breaks = sim->n_breaks;
    o->updates = sim->updates;
    for (i = 0; i < sim->n_breaks && i < 64; i++) o->history[i] = sim->history[i];
    cft_sim_close(&w);
    return 1;
}

/* Same breaks (timestep and spring, in order) and as many timesteps. */
static int same_breaks(const run_out *a, const run_out *b)
{
    int i;
    if (a->n_breaks != b->n_breaks || a->steps != b->steps) return 0;
    for (i = 0; i < a->n_breaks && i < 64; i++)
        if (a->history[i].timestep != b->history[i].timestep ||
            a->history[i].spring != b->history[i].spring)
            return 0;
    return 1;
}

/* flow and flow2 with flow_m = 1 take only single paper updates: every reading's whole run must
 * be the paper scheme's bit for bit (same hash, same update count). flow_m = 10 and 100 (flow)
 * and 200 (flow2): the paper's break history and outcome on these scenes (measured to hold,
 * docs/performance.md "flow with the other readings"), with at least 5x fewer evaluations. */
static void flow_readings(cft *t, cf_stop stop)
{
    static const struct { cf_solver solver; int m; } cfg[] = {
        {CF_SOLVER_FLOW, 1}, {CF_SOLVER_FLOW2, 1}, {CF_SOLVER_FLOW, 10},
        {CF_SOLVER_FLOW, 100}, {CF_SOLVER_FLOW2, 200}};
    int r, c;
    for (r = 0; r < RD_N; r++) {
        cf_scene s, f;
        run_out paper, flow;
        reading_scene(&s, r);
        s.stop = stop;
        CFT_REQUIRE(t, whole_run(&s, &paper) && paper.st == CF_OK && paper.n_breaks > 0,
                    "%s: paper run %s, %d breaks", rd_name[r], cf_status_name(paper.st),
                    paper.n_breaks);
        for (c = 0; c < (int)(sizeof cfg / sizeof cfg[0]); c++) {
            const char *sv = cfg[c].solver == CF_SOLVER_FLOW ? "flow" : "flow2";
            f = s;
            f.solver = cfg[c].solver;
            f.flow_m = cfg[c].m;
            CFT_REQUIRE(t, whole_run(&f, &flow), "%s: %s:%d refused", rd_name[r], sv, cfg[c].m);
            CFT_CHECK(t, flow.st == CF_OK, "%s %s:%d: %s", rd_name[r], sv, cfg[c].m,
                      cf_status_name(flow.st));
            if (cfg[c].m == 1) {
                CFT_CHECK(t, flow.hash == paper.hash && flow.updates == paper.updates,
                          "%s %s:1: hash %016llx updates %lld, the paper's %016llx %lld",
                          rd_name[r], sv, (unsigned long long)flow.hash, (long long)flow.updates,
                          (unsigned long long)paper.hash, (long long)paper.updates);
                continue;
            }
            CFT_CHECK(t, flow.outcome == paper.outcome && same_breaks(&flow, &paper),
                      "%s %s:%d: outcome %s, %d breaks in %d steps; the paper's %s, %d in %d",
                      rd_name[r], sv, cfg[c].m, cf_outcome_name(flow.outcome), flow.n_breaks,
                      flow.steps, cf_outcome_name(paper.outcome), paper.n_breaks, paper.steps);
            CFT_CHECK(t, 5 * flow.updates < paper.updates, "%s %s:%d: %lld evaluations, paper %lld",
                      rd_name[r], sv, cfg[c].m, (long long)flow.updates, (long long)paper.updates);
            if (getenv("CFT_VERBOSE"))
                printf("    %s %s:%d: %lld evaluations (paper %lld), same breaks\n", rd_name[r],
                       sv, cfg[c].m, (long long)flow.updates, (long long)paper.updates);
        }
    }
}

/* Quick: to the first completion (the small film cracks at T = 5-9); full: to the dried state
 * (about 160 timesteps, 40-50 breaks). */
static void test_flow_readings(cft *t) { flow_readings(t, CF_STOP_FIRST); }
static void test_flow_readings_dried(cft *t) { flow_readings(t, CF_STOP_DRIED); }

/* One relaxation, T = 1 of scene s, into *sim kept open in w (for the positions). */
static cf_sim *relax_t1(cft_sim *w, const cf_scene *s, cf_status *st)
{
    cf_sim *sim = cft_sim_open(w, s);
    int saturated;
    if (!sim) return 0;
    sim->T = 1;
    cfi_drying_apply(sim, 1, &saturated);
    *st = cfi_relax(sim);
    return sim;
}

static double max_dx(const cf_sim *a, const cf_sim *b)
{
    double m = 0.0;
    int n;
    for (n = 0; n < a->nodes; n++) {
        const double d = fmax(fabs(a->x[n] - b->x[n]), fabs(a->y[n] - b->y[n]));
        m = d > m ? d : m;
    }
    return m;
}

/* Where one relaxation ends. fixed_updates = 777: flow's steps must add up to exactly 777 paper
 * updates: at flow_m = 100 the end point is within 2e-6 of the paper's (the Euler error; measured
 * 8.7e-7), far closer than the paper's own after 770 or 784 updates (7 updates move it by about
 * 2e-5), and the last step is a single update (fmax_prev is the paper's one update before the
 * end, within 1e-6 relative). stagnation_rel: the stop is predicted, not overshot: at flow_m = 100
 * the end point is within 1e-4 of the paper's (measured 4.95e-5, bit-reproducible; the absolute
 * reading's stop with the same ftol would be 1e-2 away: the bound keeps a factor 2 of margin
 * and still separates the two by 100x). */
static void test_flow_relaxation_end(cft *t)
{
    cf_scene s, f;
    cft_sim wp, wf, wq;
    cf_sim *p, *q, *fl;
    cf_status sp = CF_OK, sf = CF_OK, sq = CF_OK;
    double dx, dq;
    small(&s);
    s.fixed_updates = 777;
    f = s;
    f.solver = CF_SOLVER_FLOW;
    f.flow_m = 100;
    p = relax_t1(&wp, &s, &sp);
    fl = relax_t1(&wf, &f, &sf);
    s.fixed_updates = 770;
    q = relax_t1(&wq, &s, &sq);
    CFT_REQUIRE(t, p && fl && q && sp == CF_OK && sf == CF_OK && sq == CF_OK, "fixed: runs");
    dx = max_dx(p, fl);
    dq = max_dx(p, q);
    CFT_CHECK(t, dx < 2e-6 && 5.0 * dx < dq, "fixed 777 at flow_m 100: dx %g (770 updates: %g)",
              dx, dq);
    CFT_CHECK(t, fl->last_relax.updates < 40 && fl->last_relax.updates > 7,
              "fixed 777 at flow_m 100: %lld steps", (long long)fl->last_relax.updates);
    { /* the last step is one update: its change of fmax is the paper's last one */
        const double dp = p->last_relax.fmax_last - p->last_relax.fmax_prev;
        const double df = fl->last_relax.fmax_last - fl->last_relax.fmax_prev;
        CFT_CHECK(t, fabs(df - dp) < 0.1 * fabs(dp),
                  "fixed 777: the last step changed fmax by %g, the paper's last update by %g",
                  df, dp);
    }
    if (getenv("CFT_VERBOSE"))
        printf("    fixed 777 flow:100: %lld steps, dx %.3g (paper 770 against 777: %.3g)\n",
               (long long)fl->last_relax.updates, dx, dq);
    cft_sim_close(&wp);
    cft_sim_close(&wf);
    cft_sim_close(&wq);

    small(&s);
    s.criterion = CF_CRIT_STAGNATION_REL;
    s.ftol = 1e-5;
    f = s;
    f.solver = CF_SOLVER_FLOW;
    f.flow_m = 100;
    p = relax_t1(&wp, &s, &sp);
    fl = relax_t1(&wf, &f, &sf);
    CFT_REQUIRE(t, p && fl && sp == CF_OK && sf == CF_OK, "rel: runs");
    dx = max_dx(p, fl);
    CFT_CHECK(t, dx < 1e-4, "stagnation_rel at flow_m 100: dx %g", dx);
    if (getenv("CFT_VERBOSE"))
        printf("    rel flow:100: %lld steps (paper %lld updates), dx %.3g\n",
               (long long)fl->last_relax.updates, (long long)p->last_relax.updates, dx);
    cft_sim_close(&wp);
    cft_sim_close(&wf);
}

/* flow2 and the gate with slip_site = bottom. A row-1 node that holds the max force while pinned
 * (Fx zeroed, a large Fy from its adhesion spring) makes fmax jump by about vth^2 / (2 fmax) in
 * the one update at which it starts to slide (often to be pinned again at the next), and the
 * paper's stagnation test can stop there (relax_flow.c, gate_switch). The scene: the L = 20 slip
 * table's S2 = 0.04, t_d = 5 run with slip on the bottom row, brought to T = 25 by flow2 itself;
 * then T = 26 (a cascade of five adhesion breaks) by hand from the same state in two copies,
 * paper and flow2:200, breaking the paper's candidate in both. The paper stops its relaxations
 * at such jumps (after the second break, 38564 updates, at a node that slides for one update):
 * each flow2 relaxation must end within 1e-4 of the paper's (measured 3.8e-5 max; without the
 * switch check flow2 steps past the stop and ends 4e-2 away), in at least 20x fewer
 * evaluations (measured 86x: long steps resume after each switch). */
static void test_flow2_gate_stop(cft *t)
{
    cf_scene s;
    cft_sim wa, wb;
    cf_sim *a, *b;
    int T, k, sat;
    int64_t ea = 0, eb = 0;
    double worst = 0.0;
    cf_scene_default(&s);
    s.S1 = 0.1;
    s.S2 = 0.04;
    s.td = 5;
    s.breaks = CF_BREAK_UNTIL_STABLE;
    s.vth = 1e-4;
    s.slip_site = CF_SLIP_BOTTOM;
    s.solver = CF_SOLVER_FLOW2;
    s.flow_m = 200;
    a = cft_sim_open(&wa, &s);
    b = cft_sim_open(&wb, &s);
    CFT_REQUIRE(t, a && b, "no workspace");
    for (T = 1; T < 26; T++)
        CFT_REQUIRE(t, cf_step(a) == CF_OK && cf_step(b) == CF_OK, "step %d", T);
    a->sc.solver = CF_SOLVER_PAPER; /* flow2's workspace serves the paper scheme too */
    a->T = b->T = 26;
    cfi_drying_apply(a, 26, &sat);
    cfi_drying_apply(b, 26, &sat);
    for (k = 0; k < 10; k++) {
        int c;
        CFT_REQUIRE(t, cfi_relax(a) == CF_OK && cfi_relax(b) == CF_OK, "relaxation %d", k);
        worst = fmax(worst, max_dx(a, b));
        ea += a->last_relax.updates;
        eb += b->last_relax.updates;
        c = cfi_break_candidate(a);
        if (c < 0) break;
        cfi_break_spring(a, c);
        cfi_break_spring(b, c);
    }
    CFT_CHECK(t, k >= 3, "only %d relaxations at T = 26 (the scene changed?)", k + 1);
    CFT_CHECK(t, worst < 1e-4, "flow2:200 ended a relaxation %g from the paper's", worst);
    /* and long steps resume after each switch: at least 20x fewer evaluations */
    CFT_CHECK(t, 20 * eb < ea, "flow2:200: %lld evaluations, the paper %lld", (long long)eb,
              (long long)ea);
    if (getenv("CFT_VERBOSE"))
        printf("    T = 26: %d relaxations, max dx %.3g, evaluations %lld (paper %lld)\n", k + 1,
               worst, (long long)eb, (long long)ea);
    cft_sim_close(&wa);
    cft_sim_close(&wb);
    /* The other slip settings flow2 treats apart: the gate on the substrate (the same switch
     * check) and Coulomb on the bottom row (no jump, no check); the small film to its first
     * completion: the paper's breaks and outcome at flow2:200 (measured). */
    {
        static const int rule[2] = {CF_SLIP_GATE, CF_SLIP_COULOMB};
        static const int site[2] = {CF_SLIP_SUBSTRATE, CF_SLIP_BOTTOM};
        for (k = 0; k < 2; k++) {
            cf_scene f;
            run_out p, q;
            small(&s);
            s.stop = CF_STOP_FIRST;
            s.vth = 1e-4;
            s.slip_rule = (cf_slip_rule)rule[k];
            s.slip_site = (cf_slip_site)site[k];
            f = s;
            f.solver = CF_SOLVER_FLOW2;
            f.flow_m = 200;
            CFT_REQUIRE(t, whole_run(&s, &p) && whole_run(&f, &q), "slip case %d: no run", k);
            CFT_CHECK(t, p.st == CF_OK && q.st == CF_OK && p.outcome == q.outcome &&
                             same_breaks(&p, &q) && 5 * q.updates < p.updates,
                      "slip case %d: flow2:200 %s, %d breaks, %lld evaluations; the paper's %s, "
                      "%d, %lld", k, cf_outcome_name(q.outcome), q.n_breaks,
                      (long long)q.updates, cf_outcome_name(p.outcome), p.n_breaks,
                      (long long)p.updates);
        }
    }
}

/* The step bound with the readings: monotone decay (flow_m dt^2 8 <= 1: 5000 at dt = 0.005) for
 * stagnation_rel and for fixed_updates, also under criterion force (only force alone may go to
 * stability, < 2), and for slip on the bottom row (stagnation). Refusals name flow_m and the
 * bound; the readings themselves are accepted by flow and flow2 (no reading is refused). */
static void test_flow_readings_bounds(cft *t)
{
    cf_scene s;
    const char *field = 0, *why = 0;
    int sv;
    for (sv = 0; sv < 2; sv++) {
        const cf_solver solver = sv ? CF_SOLVER_FLOW2 : CF_SOLVER_FLOW;
        int r;
        for (r = 0; r < RD_N; r++) {
            reading_scene(&s, r);
            s.solver = solver;
            s.flow_m = 5000;
            CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_OK, "%s %d: %s", rd_name[r],
                      sv, why);
            s.flow_m = 5001;
            CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE &&
                             !strcmp(field, "flow_m") && strstr(why, "<= 1") &&
                             strstr(why, "stagnation_rel") && strstr(why, "fixed_updates"),
                      "%s %d at 5001: field '%s', '%s'", rd_name[r], sv, field, why);
        }
        small(&s);
        s.solver = solver;
        s.criterion = CF_CRIT_FORCE;
        s.flow_m = 5001; /* stable: force alone may go there */
        CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_OK, "force 5001: %s", why);
        s.fixed_updates = 100; /* but not with a fixed count */
        CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE &&
                         !strcmp(field, "flow_m"),
                  "force + fixed_updates at 5001 accepted (field '%s')", field);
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
    s.slip_site = -1;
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

/* max_updates is a hard cap for flow and flow2 too: a relaxation never takes more evaluations
 * than it allows (flow2's long step costs two, its going back one), and ends CF_OK only with
 * its criterion met. Caps 1..40 (long steps start within the first few evaluations) and the
 * last few up to past the uncapped count, for each reading. */
static void test_flow_update_cap(cft *t)
{
    static const struct { cf_solver solver; int m; cf_criterion crit; int64_t fixed; } cases[] = {
        {CF_SOLVER_FLOW2, 200, CF_CRIT_STAGNATION, 0},
        {CF_SOLVER_FLOW2, 200, CF_CRIT_STAGNATION_REL, 0},
        {CF_SOLVER_FLOW2, 200, CF_CRIT_FORCE, 0},
        {CF_SOLVER_FLOW2, 100, CF_CRIT_STAGNATION, 3000},
        {CF_SOLVER_FLOW, 100, CF_CRIT_STAGNATION, 0},
    };
    size_t i;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        cf_scene s;
        cf_status st;
        cf_relax_record rec;
        int64_t full, cap, over = 0, early = 0;
        small(&s);
        s.solver = cases[i].solver;
        s.flow_m = cases[i].m;
        s.criterion = cases[i].crit;
        s.fixed_updates = cases[i].fixed;
        if (s.criterion == CF_CRIT_FORCE) s.ftol = 1e-6;
        if (s.criterion == CF_CRIT_STAGNATION_REL) s.ftol = 1e-5;
        full = first_relax(&s, &st, &rec);
        CFT_REQUIRE(t, full > 0 && st == CF_OK, "case %d uncapped: %lld, %s", (int)i,
                    (long long)full, cf_status_name(st));
        for (cap = 1; cap <= full + 2; cap = cap == 40 && full > 48 ? full - 6 : cap + 1) {
            int64_t n;
            s.max_updates = cap;
            n = first_relax(&s, &st, &rec);
            if (n > cap) over++;
            if (st == CF_OK && n != full) early++;
            if (st != CF_OK && st != CF_ERR_UPDATE_LIMIT) early++;
        }
        if (getenv("CFT_VERBOSE")) printf("    case %d: %lld evaluations uncapped\n", (int)i,
                                          (long long)full);
        CFT_CHECK(t, over == 0, "case %d: %lld caps exceeded", (int)i, (long long)over);
        CFT_CHECK(t, early == 0, "case %d: %lld caps gave another end than the uncapped run's or "
                  "the limit", (int)i, (long long)early);
    }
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
    cft_run(t, "readings/flow_readings", CFT_QUICK, test_flow_readings);
    cft_run(t, "readings/flow_readings_dried", CFT_FULL, test_flow_readings_dried);
    cft_run(t, "readings/flow_relaxation_end", CFT_QUICK, test_flow_relaxation_end);
    cft_run(t, "readings/flow_readings_bounds", CFT_QUICK, test_flow_readings_bounds);
    cft_run(t, "readings/flow2_gate_stop", CFT_QUICK, test_flow2_gate_stop);
    cft_run(t, "readings/flow_update_cap", CFT_QUICK, test_flow_update_cap);
}
