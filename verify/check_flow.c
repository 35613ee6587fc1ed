/* check_flow.c - suite "flow": solvers flow and flow2 (src/core/relax_flow.c) against the
 * paper's scheme, which is their reference. flow_m = 1 must be the paper's run bit for bit;
 * longer steps must end each relaxation near where the paper's ends (bounds from
 * `make bench-solvers`, docs/performance.md) and break the same springs at the same timesteps on
 * the golden scenes, also with the other readings of the relaxation (stagnation_rel,
 * fixed_updates, slip on the bottom row); a relaxation the paper stops after one update must be
 * the paper's exactly; max_updates caps evaluations; a step the solver cannot take is refused on
 * flow_m with the bound. White box through sim.h (positions, break history, relaxation record). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "runner.h"
#include "scene_file.h"
#include "forces.h" /* white-box: the kernel, and sim.h */
#include "util.h"

/* The same springs broke at the same timesteps, in the same order (strains and update counts
 * are not compared: another solver reaches them along another path). */
static int same_events(const cf_break_event *a, int na, const cf_break_event *b, int nb)
{
    int i;
    if (na != nb) return 0;
    for (i = 0; i < na; i++)
        if (a[i].timestep != b[i].timestep || a[i].spring != b[i].spring) return 0;
    return 1;
}

static int same_breaks(const cf_sim *a, const cf_sim *b)
{
    int na, nb;
    const cf_break_event *ea = cf_breaks(a, &na), *eb = cf_breaks(b, &nb);
    return same_events(ea, na, eb, nb);
}

/* The paper scheme and `solver` (flow or flow2, flow_m = m) on golden scene `name`, timestep by
 * timestep. *dx gets the max position difference after any timestep while the histories
 * agreed; returns 1 when the whole break history (and the number of timesteps) is the paper's.
 * evals: the flow run's. */
static int compare_runs_solver(cft *t, const char *name, cf_solver solver, int m, double *dx,
                               int64_t *evals_paper, int64_t *evals_flow)
{
    cf_scene s, f;
    cft_sim a, b;
    cf_status sa = CF_OK, sb = CF_OK;
    int same = 1;
    *dx = 0.0;
    if (cft_load_golden(name, &s)) {
        CFT_CHECK(t, 0, "%s: cannot load", name);
        return 0;
    }
    f = s;
    f.solver = solver;
    f.flow_m = m;
    if (!cft_sim_open(&a, &s) || !cft_sim_open(&b, &f)) {
        CFT_CHECK(t, 0, "%s: init failed", name);
        cft_sim_close(&a);
        return 0;
    }
    while (sa == CF_OK && !cf_done(a.sim)) {
        sa = cf_step(a.sim);
        if (sb == CF_OK && !cf_done(b.sim))
            sb = cf_step(b.sim);
        else
            same = 0;
        same = same && sa == CF_OK && sb == CF_OK && same_breaks(a.sim, b.sim);
        if (same) {
            const double d = cft_max_dx(a.sim, b.sim);
            if (d > *dx) *dx = d;
        }
    }
    same = same && sa == CF_OK && sb == CF_OK && cf_done(b.sim) && a.sim->T == b.sim->T;
    *evals_paper = a.sim->updates;
    *evals_flow = b.sim->updates;
    cft_sim_close(&a);
    cft_sim_close(&b);
    return same;
}

static int compare_runs(cft *t, const char *name, int m, double *dx, int64_t *evals_paper,
                        int64_t *evals_flow)
{
    return compare_runs_solver(t, name, CF_SOLVER_FLOW, m, dx, evals_paper, evals_flow);
}

/* flow_m = 1: every step is a paper update and the stop test is the paper's, so the run is the
 * paper scheme's bit for bit (hash of golden/small_stagnation.expected). */
static void test_m1_is_paper(cft *t)
{
    cf_scene s;
    cft_sim r;
    cf_result res;
    CFT_REQUIRE(t, cft_load_golden("small_stagnation", &s) == 0, "cannot load small_stagnation");
    s.solver = CF_SOLVER_FLOW;
    s.flow_m = 1;
    CFT_REQUIRE(t, cft_sim_open(&r, &s), "init");
    CFT_CHECK(t, cf_run(r.sim) == CF_OK, "run failed");
    cf_result_get(r.sim, &res);
    CFT_CHECK(t, res.hash == 0x64ea3be28abc2626ull && res.updates == 2409132,
              "flow_m = 1: hash %016llx, %lld updates; the paper's: 64ea3be28abc2626, 2409132",
              (unsigned long long)res.hash, (long long)res.updates);
    cft_sim_close(&r);
}

/* The first relaxation (T = 1) of the small film: flow with flow_m = 10 must end within 2e-5 of
 * the paper's end (dx is linear in m, the Euler error of the longer step) and use about a tenth
 * of its force evaluations. A step of m^2 dt^2 or of dt^2, or a stop threshold not scaled with
 * the step, misses one of the two. */
static void test_step_scaling(cft *t)
{
    cf_scene s, f;
    cft_sim a, b;
    double dx, ratio;
    cft_small_film(&s);
    f = s;
    f.solver = CF_SOLVER_FLOW;
    f.flow_m = 10;
    CFT_REQUIRE(t, cft_sim_open(&a, &s) && cft_sim_open(&b, &f), "init");
    CFT_REQUIRE(t, cf_step(a.sim) == CF_OK && cf_step(b.sim) == CF_OK, "step failed");
    dx = cft_max_dx(a.sim, b.sim);
    ratio = (double)a.sim->last_relax.updates / (double)b.sim->last_relax.updates;
    if (t->verbose)
        printf("    T=1: paper %lld updates, flow:10 %lld steps (ratio %.2f), dx %.3e\n",
               (long long)a.sim->last_relax.updates, (long long)b.sim->last_relax.updates, ratio,
               dx);
    CFT_CHECK(t, dx > 0.0 && dx < 2e-5, "T=1 endpoint dx %.3e, want (0, 2e-5)", dx);
    CFT_CHECK(t, ratio > 8.0 && ratio < 11.0, "paper/flow evaluations %.2f, want about 10", ratio);
    cft_sim_close(&a);
    cft_sim_close(&b);
}

/* Late in a run the paper's stagnation test stops after a single update; flow's first step is
 * one paper update, so such relaxations must stay bit-identical: from the same state at T = 135
 * (both solvers the paper's until then; from T = 136 to the end at T = 159 the paper relaxes
 * with one update per timestep), every such timestep. */
static void test_single_update_exact(cft *t)
{
    cf_scene s;
    cft_sim a, b;
    int steps = 0, single = 0;
    cft_small_film(&s);
    CFT_REQUIRE(t, cft_sim_open(&a, &s) && cft_sim_open(&b, &s), "init");
    while (a.sim->T < 135 && cf_step(a.sim) == CF_OK && cf_step(b.sim) == CF_OK) {}
    CFT_REQUIRE(t, a.sim->T == 135 && b.sim->T == 135, "did not reach T = 135");
    b.sim->sc.solver = CF_SOLVER_FLOW; /* white-box: switch solver mid-run */
    b.sim->sc.flow_m = 1000;
    while (!cf_done(a.sim) && cf_step(a.sim) == CF_OK && cf_step(b.sim) == CF_OK) {
        steps++;
        if (a.sim->last_relax.updates != 1) break;
        single++;
        CFT_CHECK(t, b.sim->last_relax.updates == 1 && cft_max_dx(a.sim, b.sim) == 0.0,
                  "T=%d: paper 1 update, flow %lld steps, dx %.3e", a.sim->T,
                  (long long)b.sim->last_relax.updates, cft_max_dx(a.sim, b.sim));
    }
    CFT_CHECK(t, single >= 20, "only %d single-update relaxations after T = 135 (of %d)", single,
              steps);
    cft_sim_close(&a);
    cft_sim_close(&b);
}

/* The break history on golden scenes at the default flow_m, and the endpoint error within a
 * bound above the measured one (docs/performance.md: max dx over every timestep 2.3e-4 at
 * flow_m = 100 on the small and L = 20 scenes). */
static void check_golden(cft *t, const char *name, int m, double bound, int speedup)
{
    double dx;
    int64_t ep, ef;
    const int same = compare_runs(t, name, m, &dx, &ep, &ef);
    if (t->verbose)
        printf("    %s flow:%d: history %s, dx %.3e, evaluations %lld vs %lld\n", name, m,
               same ? "same" : "DIFFERS", dx, (long long)ef, (long long)ep);
    CFT_CHECK(t, same, "%s, flow_m = %d: break history differs from the paper scheme's", name, m);
    CFT_CHECK(t, dx < bound, "%s, flow_m = %d: endpoint dx %.3e above the bound %.1e", name, m, dx,
              bound);
    CFT_CHECK(t, ef * speedup < ep, "%s: flow %lld evaluations, paper %lld: not %dx fewer", name,
              (long long)ef, (long long)ep, speedup);
}

static void test_golden_small(cft *t) { check_golden(t, "small_stagnation", 100, 3e-4, 50); }

static void test_golden_quick_set(cft *t)
{
    static const char *const names[] = {"small_slip",    "small_until_stable", "small_peel_first",
                                        "small_options", "l10h5_hcrack",       "l20h8_first"};
    int i;
    for (i = 0; i < (int)(sizeof names / sizeof names[0]); i++)
        check_golden(t, names[i], 100, 1e-3, 50);
}

/* The paper's crack-count films (golden/paper_L80_H*.scene, hours of paper-scheme CPU in CI)
 * through flow_m = 100: every count, time and the break total must equal the paper scheme's
 * golden output (golden/paper_L80_H*.expected, made by `make golden-update`), and the crack
 * widths agree within 2e-3 spacings (flow's positions are within ~4e-4 of the paper's). */
static const char *expected_value(const char *text, const char *key, char *buf, size_t n)
{
    const size_t klen = strlen(key);
    const char *p = text;
    while (p && *p) {
        if (!strncmp(p, key, klen) && p[klen] == ':' && p[klen + 1] == ' ') {
            size_t i = 0;
            p += klen + 2;
            while (p[i] && p[i] != '\n' && i + 1 < n) {
                buf[i] = p[i];
                i++;
            }
            buf[i] = '\0';
            return buf;
        }
        p = strchr(p, '\n');
        if (p) p++;
    }
    return NULL;
}

static void test_paper_l80(cft *t)
{
    static const char *const names[] = {"paper_L80_H4", "paper_L80_H8", "paper_L80_H12"};
    static const char *const keys[] = {"outcome", "t_crack", "t_peel", "t_hcrack", "breaks",
                                       "pieces", "cracks_top", "cracks_through", "cracks_half",
                                       "cracks_pieces"};
    int i, k;
    for (i = 0; i < 3; i++) {
        char path[256], text[4096], want[1024], got[64];
        const double *w;
        cf_scene s;
        cf_result r;
        cft_sim a;
        FILE *f;
        size_t len;
        int n, ok = 1;
        snprintf(path, sizeof path, "golden/%s.expected", names[i]);
        f = fopen(path, "r");
        CFT_REQUIRE(t, f != NULL, "cannot read %s", path);
        len = fread(text, 1, sizeof text - 1, f);
        fclose(f);
        text[len] = '\0';
        CFT_REQUIRE(t, cft_load_golden(names[i], &s) == 0, "cannot load %s", names[i]);
        s.solver = CF_SOLVER_FLOW;
        s.flow_m = 100;
        CFT_REQUIRE(t, cft_sim_open(&a, &s), "init");
        CFT_REQUIRE(t, cf_run(a.sim) == CF_OK, "%s: flow run failed", names[i]);
        cf_result_get(a.sim, &r);
        for (k = 0; k < (int)(sizeof keys / sizeof keys[0]); k++) {
            const int v[] = {0, r.t_crack, r.t_peel, r.t_hcrack, r.breaks, r.pieces,
                             r.cracks_top, r.cracks_through, r.cracks_half, r.cracks_pieces};
            if (k == 0) snprintf(got, sizeof got, "%s", cf_outcome_name(r.outcome));
            else snprintf(got, sizeof got, "%d", v[k]);
            if (!expected_value(text, keys[k], want, sizeof want) || strcmp(want, got)) {
                cft_fail(t, __FILE__, __LINE__, "%s flow:100: %s %s, the paper scheme's %s",
                         names[i], keys[k], got, expected_value(text, keys[k], want, sizeof want)
                                                     ? want : "(missing)");
                ok = 0;
            }
        }
        w = cf_crack_widths(a.sim, &n);
        if (expected_value(text, "widths", want, sizeof want)) {
            char *p = want, *end;
            int j;
            for (j = 0; j < n; j++, p = end) {
                const double e = strtod(p, &end);
                if (end == p || fabs(e - w[j]) > 2e-3) {
                    cft_fail(t, __FILE__, __LINE__, "%s flow:100: width %d is %.6f, paper %s",
                             names[i], j, w[j], end == p ? "(missing)" : "differs by > 2e-3");
                    ok = 0;
                    break;
                }
            }
            if (j == n) {
                strtod(p, &end);
                CFT_CHECK(t, end == p, "%s: the paper has more widths than flow's %d", names[i], n);
            }
        } else {
            CFT_CHECK(t, n == 0, "%s: flow has %d widths, the paper none", names[i], n);
        }
        if (t->verbose && ok)
            printf("    %s flow:100: %d top openings, %d breaks: the paper scheme's\n", names[i],
                   r.cracks_top, r.breaks);
        cft_sim_close(&a);
    }
}

/* What flow cannot take is a range error naming the field: a step beyond the monotone-decay
 * bound for stagnation (8 dt^2 flow_m <= 1: 5000 at dt = 0.005), beyond stability for force,
 * the relative stagnation reading, fixed updates, slip on the bottom row. */
static void test_rejects(cft *t)
{
    cf_scene s;
    const char *field, *why;
    char err[512];
    cf_scene_default(&s);
    s.solver = CF_SOLVER_FLOW;
    s.flow_m = 5000;
    CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_OK, "flow_m = 5000 rejected: %s", why);
    s.flow_m = 5001;
    CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE && !strcmp(field, "flow_m"),
              "flow_m = 5001 (8 dt^2 m > 1) accepted");
    s.criterion = CF_CRIT_FORCE; /* stable up to 8 dt^2 m < 2 */
    CFT_CHECK(t, cf_scene_validate(&s, 0, 0) == CF_OK, "force, flow_m = 5001 rejected");
    s.flow_m = 10000;
    CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE && !strcmp(field, "flow_m"),
              "force, flow_m = 10000 (8 dt^2 m = 2) accepted");
    cf_scene_default(&s);
    s.solver = CF_SOLVER_FLOW;
    s.vth = 1e-4;
    s.slip_ky = 10.0; /* bound 12: 3333 */
    s.flow_m = 3334;
    CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE && !strcmp(field, "flow_m"),
              "slip_ky = 10, flow_m = 3334 accepted");
    s.flow_m = 0;
    CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE && !strcmp(field, "flow_m"),
              "flow_m = 0 accepted");
    /* the other readings are flow's too (scene.c), with the monotone-decay bound on flow_m
     * for stagnation_rel and fixed_updates, as for stagnation */
    cf_scene_default(&s);
    s.solver = CF_SOLVER_FLOW;
    s.criterion = CF_CRIT_STAGNATION_REL;
    CFT_CHECK(t, cf_scene_validate(&s, 0, 0) == CF_OK, "flow with stagnation_rel rejected");
    s.flow_m = 5001;
    CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE && !strcmp(field, "flow_m"),
              "stagnation_rel, flow_m = 5001 accepted");
    s.flow_m = 100;
    s.criterion = CF_CRIT_FORCE;
    s.fixed_updates = 10;
    CFT_CHECK(t, cf_scene_validate(&s, 0, 0) == CF_OK, "flow with fixed_updates rejected");
    s.flow_m = 5001;
    CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE && !strcmp(field, "flow_m"),
              "fixed_updates, flow_m = 5001 accepted");
    s.flow_m = 100;
    s.criterion = CF_CRIT_STAGNATION;
    s.fixed_updates = 0;
    s.slip_site = CF_SLIP_BOTTOM;
    CFT_CHECK(t, cf_scene_validate(&s, 0, 0) == CF_OK, "flow with slip_site = bottom rejected");
    /* through the scene file: line and key in the message */
    cf_scene_default(&s);
    CFT_CHECK(t,
              scene_parse_text("solver = flow\nflow_m = 6000\n", "t.scene", &s, err, sizeof err) !=
                      0 &&
                  strstr(err, "flow_m") && strstr(err, "<= 1"),
              "scene file with flow_m = 6000: '%s'", err);
    cf_scene_default(&s);
    CFT_CHECK(t,
              scene_parse_text("solver = flow\nflow_m = 50\n", "t.scene", &s, err, sizeof err) ==
                      0 &&
                  s.solver == CF_SOLVER_FLOW && s.flow_m == 50,
              "solver = flow, flow_m = 50: '%s'", err);
}

/* Criterion force (equilibrium each timestep) with flow: Euler at a fixed step up to the
 * stability bound. golden/small_force (dt = 0.2, so 8 dt^2 flow_m < 2 allows flow_m <= 6) must
 * break the same springs as the paper scheme, with 5x fewer evaluations (6x at best). */
static void test_force_criterion(cft *t) { check_golden(t, "small_force", 6, 1e-3, 5); }

/* ---- flow2: flow with second-order steps (relax_flow.c) ---------------------------------- */

/* T = 1 of the small film (stagnation): flow2 with flow_m = 100 must end within 1e-7 of the
 * paper's end point (measured 5.6e-9; flow's at the same flow_m ends 3.8e-5 away) with fewer than
 * 3x flow's evaluations (two per step). Euler steps (c = 0), a wrong c, or a predictor not from
 * the step's start miss the bound; flow_m = 1 is the paper's run bit for bit. The workspace
 * grows by 4 node arrays for flow2 only. */
static void test_flow2_second_order(cft *t)
{
    cf_scene s, f, g;
    cft_sim a, b, c;
    double dx2, dx1;
    size_t wp, w2, wf;
    cf_result res;
    cft_small_film(&s);
    f = s;
    f.solver = CF_SOLVER_FLOW2;
    f.flow_m = 100;
    g = f;
    g.solver = CF_SOLVER_FLOW;
    CFT_REQUIRE(t, cft_sim_open(&a, &s) && cft_sim_open(&b, &f) && cft_sim_open(&c, &g), "init");
    CFT_REQUIRE(t, cf_step(a.sim) == CF_OK && cf_step(b.sim) == CF_OK && cf_step(c.sim) == CF_OK,
                "step failed");
    dx2 = cft_max_dx(a.sim, b.sim);
    dx1 = cft_max_dx(a.sim, c.sim);
    if (t->verbose)
        printf("    T=1: paper %lld updates; flow2:100 %lld evaluations, dx %.3e; flow:100 %lld, "
               "dx %.3e\n",
               (long long)a.sim->last_relax.updates, (long long)b.sim->last_relax.updates, dx2,
               (long long)c.sim->last_relax.updates, dx1);
    CFT_CHECK(t, dx2 > 0.0 && dx2 < 1e-7, "flow2:100 T=1 dx %.3e, want (0, 1e-7)", dx2);
    CFT_CHECK(t, b.sim->last_relax.updates < 3 * c.sim->last_relax.updates,
              "flow2:100 %lld evaluations, flow:100 %lld: want < 3x",
              (long long)b.sim->last_relax.updates, (long long)c.sim->last_relax.updates);
    cft_sim_close(&a);
    cft_sim_close(&b);
    cft_sim_close(&c);
    CFT_REQUIRE(t, cft_load_golden("small_stagnation", &s) == 0, "cannot load small_stagnation");
    CFT_REQUIRE(t, cf_workspace_bytes(&s, &wp) == CF_OK, "workspace");
    s.solver = CF_SOLVER_FLOW2;
    s.flow_m = 1;
    CFT_REQUIRE(t, cf_workspace_bytes(&s, &w2) == CF_OK, "workspace");
    CFT_CHECK(t, w2 == wp + 4 * 384, "flow2 workspace %zu, want paper's %zu + 4 * 384 (48 nodes)",
              w2, wp);
    cf_scene_default(&g); /* flow's workspace is the paper's: criterion force, 180 nodes */
    g.criterion = CF_CRIT_FORCE;
    CFT_REQUIRE(t, cf_workspace_bytes(&g, &wp) == CF_OK, "workspace");
    g.solver = CF_SOLVER_FLOW;
    CFT_REQUIRE(t, cf_workspace_bytes(&g, &wf) == CF_OK, "workspace");
    CFT_CHECK(t, wf == wp, "flow workspace %zu, paper %zu", wf, wp);
    CFT_REQUIRE(t, cft_sim_open(&a, &s), "init");
    CFT_CHECK(t, cf_run(a.sim) == CF_OK, "run failed");
    cf_result_get(a.sim, &res);
    CFT_CHECK(t, res.hash == 0x64ea3be28abc2626ull, "flow2, flow_m = 1: hash %016llx, paper's "
                                                     "64ea3be28abc2626",
              (unsigned long long)res.hash);
    cft_sim_close(&a);
}

/* Whole small film: flow2:200 (about the evaluations of flow:100) breaks the paper's springs
 * at the paper's timesteps with max dx below 3e-5 (measured 9.6e-6). */
static void test_flow2_golden_small(cft *t)
{
    cf_scene s;
    double dx;
    int64_t ep, ef;
    int same;
    CFT_REQUIRE(t, cft_load_golden("small_stagnation", &s) == 0, "cannot load");
    same = compare_runs_solver(t, "small_stagnation", CF_SOLVER_FLOW2, 200, &dx, &ep, &ef);
    if (t->verbose)
        printf("    small_stagnation flow2:200: history %s, dx %.3e, evaluations %lld vs %lld\n",
               same ? "same" : "DIFFERS", dx, (long long)ef, (long long)ep);
    CFT_CHECK(t, same, "flow2:200: break history differs from the paper scheme's");
    CFT_CHECK(t, dx < 3e-5, "flow2:200: endpoint dx %.3e above 3e-5", dx);
    CFT_CHECK(t, ef * 50 < ep, "flow2:200: %lld evaluations, paper %lld: not 50x fewer",
              (long long)ef, (long long)ep);
}

/* ---- solvers flow and flow2 with the readings ----------------------------------------------- */

/* The three readings that change the relaxation, on the small film: each is the small scene with
 * one key changed (vth = 1e-4 for slip on the bottom row; fixed_updates = 3000 with
 * break-and-relax, so that relaxations after a break are fixed too). */
enum { RD_REL, RD_FIXED, RD_BOTTOM, RD_N };
static const char *const rd_name[RD_N] = {"stagnation_rel", "fixed_updates", "slip_site=bottom"};

static void reading_scene(cf_scene *s, int r)
{
    cft_small_film(s);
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
static int same_run_breaks(const run_out *a, const run_out *b)
{
    const int n = a->n_breaks < 64 ? a->n_breaks : 64;
    return a->n_breaks == b->n_breaks && a->steps == b->steps &&
           same_events(a->history, n, b->history, n);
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
            CFT_CHECK(t, flow.outcome == paper.outcome && same_run_breaks(&flow, &paper),
                      "%s %s:%d: outcome %s, %d breaks in %d steps; the paper's %s, %d in %d",
                      rd_name[r], sv, cfg[c].m, cf_outcome_name(flow.outcome), flow.n_breaks,
                      flow.steps, cf_outcome_name(paper.outcome), paper.n_breaks, paper.steps);
            CFT_CHECK(t, 5 * flow.updates < paper.updates, "%s %s:%d: %lld evaluations, paper %lld",
                      rd_name[r], sv, cfg[c].m, (long long)flow.updates, (long long)paper.updates);
            if (t->verbose)
                printf("    %s %s:%d: %lld evaluations (paper %lld), same breaks\n", rd_name[r],
                       sv, cfg[c].m, (long long)flow.updates, (long long)paper.updates);
        }
    }
}

/* Quick: to the first completion (the small film cracks at T = 5-9); full: to the dried state
 * (about 160 timesteps, 40-50 breaks). */
static void test_flow_readings(cft *t) { flow_readings(t, CF_STOP_FIRST); }
static void test_flow_readings_dried(cft *t) { flow_readings(t, CF_STOP_DRIED); }

/* Where one relaxation ends. fixed_updates = 777: flow's steps must add up to exactly 777 paper
 * updates: at flow_m = 100 the end point is within 2e-6 of the paper's (the Euler error), far
 * closer than the paper's own after 770 updates (7 updates move it by about 2e-5), and the last
 * step is a single update (its change of fmax is the paper's last one). stagnation_rel: the
 * stop is predicted, not overshot: at flow_m = 100 the end point is within 1e-4 of the paper's
 * (measured 4.95e-5; the absolute reading's stop at the same ftol is 1e-2 away). */
static void test_flow_relaxation_end(cft *t)
{
    cf_scene s, f;
    cft_sim wp, wf, wq;
    cf_sim *p, *q, *fl;
    cf_status sp = CF_OK, sf = CF_OK, sq = CF_OK;
    double dx, dq;
    cft_small_film(&s);
    s.fixed_updates = 777;
    f = s;
    f.solver = CF_SOLVER_FLOW;
    f.flow_m = 100;
    p = cft_relax_t1(&wp, &s, &sp);
    fl = cft_relax_t1(&wf, &f, &sf);
    s.fixed_updates = 770;
    q = cft_relax_t1(&wq, &s, &sq);
    CFT_REQUIRE(t, p && fl && q && sp == CF_OK && sf == CF_OK && sq == CF_OK, "fixed: runs");
    dx = cft_max_dx(p, fl);
    dq = cft_max_dx(p, q);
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
    if (t->verbose)
        printf("    fixed 777 flow:100: %lld steps, dx %.3g (paper 770 against 777: %.3g)\n",
               (long long)fl->last_relax.updates, dx, dq);
    cft_sim_close(&wp);
    cft_sim_close(&wf);
    cft_sim_close(&wq);

    cft_small_film(&s);
    s.criterion = CF_CRIT_STAGNATION_REL;
    s.ftol = 1e-5;
    f = s;
    f.solver = CF_SOLVER_FLOW;
    f.flow_m = 100;
    p = cft_relax_t1(&wp, &s, &sp);
    fl = cft_relax_t1(&wf, &f, &sf);
    CFT_REQUIRE(t, p && fl && sp == CF_OK && sf == CF_OK, "rel: runs");
    dx = cft_max_dx(p, fl);
    CFT_CHECK(t, dx < 1e-4, "stagnation_rel at flow_m 100: dx %g", dx);
    if (t->verbose)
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
 * at such jumps: each flow2 relaxation must end within 1e-4 of the paper's (measured 3.8e-5; a
 * flow2 that steps past the switch ends 4e-2 away), in at least 20x fewer evaluations (long
 * steps resume after each switch). */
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
        worst = fmax(worst, cft_max_dx(a, b));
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
    if (t->verbose)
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
            cft_small_film(&s);
            s.stop = CF_STOP_FIRST;
            s.vth = 1e-4;
            s.slip_rule = (cf_slip_rule)rule[k];
            s.slip_site = (cf_slip_site)site[k];
            f = s;
            f.solver = CF_SOLVER_FLOW2;
            f.flow_m = 200;
            CFT_REQUIRE(t, whole_run(&s, &p) && whole_run(&f, &q), "slip case %d: no run", k);
            CFT_CHECK(t, p.st == CF_OK && q.st == CF_OK && p.outcome == q.outcome &&
                             same_run_breaks(&p, &q) && 5 * q.updates < p.updates,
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
        cft_small_film(&s);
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

/* max_updates is a hard cap for flow and flow2 too: a relaxation never takes more evaluations
 * than it allows (flow2's long step costs two, its going back and a single update one), and ends
 * CF_OK only with its criterion met; and CF_ERR_UPDATE_LIMIT is for a relaxation that needs more
 * than max_updates (include/clayfilm.h), so a cap of the uncapped count or more must let it end
 * as uncapped. Caps 1..40 (long steps start within the first few evaluations) and the last few
 * up to past the uncapped count, for each reading. */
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
        int64_t full, cap, over = 0, early = 0, cut = 0;
        cft_small_film(&s);
        s.solver = cases[i].solver;
        s.flow_m = cases[i].m;
        s.criterion = cases[i].crit;
        s.fixed_updates = cases[i].fixed;
        if (s.criterion == CF_CRIT_FORCE) s.ftol = 1e-6;
        if (s.criterion == CF_CRIT_STAGNATION_REL) s.ftol = 1e-5;
        full = cft_t1_updates(&s, &st, &rec);
        CFT_REQUIRE(t, full > 0 && st == CF_OK, "case %d uncapped: %lld, %s", (int)i,
                    (long long)full, cf_status_name(st));
        for (cap = 1; cap <= full + 2; cap = cap == 40 && full > 48 ? full - 6 : cap + 1) {
            int64_t n;
            s.max_updates = cap;
            n = cft_t1_updates(&s, &st, &rec);
            if (n > cap) over++;
            if (st == CF_OK && n != full) early++;
            if (st != CF_OK && st != CF_ERR_UPDATE_LIMIT) early++;
            if (cap >= full && !(st == CF_OK && n == full)) cut++;
        }
        if (t->verbose) printf("    case %d: %lld evaluations uncapped\n", (int)i,
                                          (long long)full);
        CFT_CHECK(t, over == 0, "case %d: %lld caps exceeded", (int)i, (long long)over);
        CFT_CHECK(t, early == 0, "case %d: %lld caps gave another end than the uncapped run's or "
                  "the limit", (int)i, (long long)early);
        CFT_CHECK(t, cut == 0, "case %d: %lld caps of at least the %lld evaluations needed did "
                  "not let the relaxation end", (int)i, (long long)cut, (long long)full);
    }
}

/* A NaN position is CF_ERR_NAN under flow and flow2, as under the paper's scheme: found at the
 * relaxation's first evaluation, before any step (white box: the NaN is written into row 2). */
static void test_flow_nan(cft *t)
{
    static const cf_solver solvers[] = {CF_SOLVER_FLOW, CF_SOLVER_FLOW2};
    size_t i;
    for (i = 0; i < sizeof solvers / sizeof solvers[0]; i++) {
        cf_scene s;
        cft_sim w;
        cf_status st;
        cft_small_film(&s);
        s.solver = solvers[i];
        CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "init");
        CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "step 1");
        w.sim->x[2 * s.L + 3] = strtod("nan", 0);
        w.sim->dirty = 1;
        st = cf_step(w.sim);
        CFT_CHECK(t, st == CF_ERR_NAN && w.sim->last_relax.updates == 0,
                  "%s: NaN position: %s after %lld updates, want %s after 0",
                  i ? "flow2" : "flow", cf_status_name(st), (long long)w.sim->last_relax.updates,
                  cf_status_name(CF_ERR_NAN));
        cft_sim_close(&w);
    }
}

/* Every evaluation is checked (forces.h, cfi_evaluate: no solver goes on from a diverged
 * state), flow2's predictor too: a 2 x 1 film, force criterion, both sample nodes raised by
 * D = 2^-20 (force D down on each, from its adhesion spring; the horizontal spring stays at
 * length 1, the two nodes move alike), and a step the scene would refuse, dt = 1024 (white box:
 * h = dt^2 = 2^20). The first step, one paper update, takes each node to 1 + D - D h = 2^-20,
 * just above its substrate node: the spring, 2^-20 long, pushes it up by about 1 (< 10^6). The
 * second step has m = 2 (force: m doubles), and its predictor x + 2 h F moves the node up by
 * about 2^21: the spring's force, about 2^21, is beyond CF_FORCE_LIMIT = 10^6, so the run ends
 * there, CF_ERR_DIVERGED after 2 evaluations at the predictor's positions, y1 + F1 (2 h) (its
 * formula in relax_flow.c, move2), from y1 and F1 of a one-update paper relaxation of the same
 * state. flow, whose second step is an Euler step of 2 h from the same point, ends at the same
 * positions after the same count. */
static void test_flow2_predictor_checked(cft *t)
{
    static const cf_solver solvers[] = {CF_SOLVER_PAPER, CF_SOLVER_FLOW, CF_SOLVER_FLOW2};
    const int a = cft_node(2, 0, 1), b = cft_node(2, 1, 1);
    const double dt = 1024.0, D = 1.0 / 1048576.0;
    double y1 = 0.0, f1 = 0.0;
    size_t i;
    for (i = 0; i < 3; i++) {
        cf_scene s;
        cft_sim w;
        cf_sim *sim;
        cf_status st;
        cft_film_scene(&s, 2, 1);
        s.solver = solvers[i];
        s.criterion = CF_CRIT_FORCE;
        s.fixed_updates = i == 0;
        sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != NULL && sim->nodes == 4, "init");
        sim->sc.dt = dt;
        sim->y[a] = sim->y[b] = 1.0 + D;
        st = cfi_relax(sim);
        if (i == 0) {
            y1 = sim->y[a];
            f1 = sim->fy[a];
            CFT_REQUIRE(t, st == CF_OK && sim->last_relax.updates == 1 && y1 > 0.0 &&
                               y1 < 2.0 * D && f1 > 0.5 && f1 < 1.0 &&
                               sim->y[b] == y1 && sim->fy[b] == f1 &&
                               sim->x[a] == 0.0 && sim->x[b] == 1.0,
                        "one update: %s, y %.17g, Fy %.17g: not the state meant",
                        cf_status_name(st), y1, f1);
        } else {
            const double want = y1 + f1 * (2.0 * (dt * dt));
            CFT_CHECK(t, st == CF_ERR_DIVERGED && sim->last_relax.updates == 2 &&
                             sim->y[a] == want && sim->y[b] == want,
                      "%s: %s after %lld evaluations at y %.17g, %.17g; want %s after 2 at the "
                      "predictor's %.17g", i == 1 ? "flow" : "flow2", cf_status_name(st),
                      (long long)sim->last_relax.updates, sim->y[a], sim->y[b],
                      cf_status_name(CF_ERR_DIVERGED), want);
        }
        cft_sim_close(&w);
    }
}

/* A 3 x 1 film with slip on the bottom row (gate, vth 0.05) and its middle node moved by hand
 * to (1.06, 1.3): it slides at first (|Fx| = 0.12 > vth, with the max force, Fy = -0.3 from its
 * adhesion spring), and its Fx falls below vth at about evaluation 297 of flow2:100, when it is
 * still the node with the max force: a gate switch (relax_flow.c, gate_switch). */
static cf_sim *gate_switch_film(cft_sim *w, cf_scene *s, cf_slip_rule rule)
{
    cf_sim *sim;
    cft_film_scene(s, 3, 1);
    s->vth = 0.05;
    s->slip_site = CF_SLIP_BOTTOM;
    s->slip_rule = rule;
    s->solver = CF_SOLVER_FLOW2;
    s->flow_m = 100;
    sim = cft_sim_open(w, s);
    if (!sim) return NULL;
    sim->x[cft_node(3, 1, 1)] = 1.06;
    sim->y[cft_node(3, 1, 1)] = 1.3;
    return sim;
}

/* Under fixed_updates the gate switch does not send flow2 back (stagnation only: the steps must
 * add up to exactly N paper updates, and going back would lose the m updates of the step it
 * undoes). With N = 200000 the schedule of steps depends on N and flow_m alone: the gate film,
 * whose middle node switches (sliding at the start, pinned at the end), takes as many
 * evaluations as the same film under Coulomb, which has no switch check, and ends within 1e-4
 * of the paper's 200000 updates (measured 1.3e-5). */
static void test_flow2_gate_fixed_updates(cft *t)
{
    cf_scene s, p;
    cft_sim wg, wc, wp;
    cf_sim *g, *c, *q;
    const int mid = cft_node(3, 1, 1);
    double dx;
    g = gate_switch_film(&wg, &s, CF_SLIP_GATE);
    s.fixed_updates = 200000;
    g->sc.fixed_updates = 200000;
    p = s;
    p.solver = CF_SOLVER_PAPER;
    c = gate_switch_film(&wc, &s, CF_SLIP_COULOMB);
    c->sc.fixed_updates = 200000;
    q = cft_sim_open(&wp, &p);
    CFT_REQUIRE(t, g && c && q, "init");
    q->x[mid] = g->x[mid];
    q->y[mid] = g->y[mid];
    CFT_REQUIRE(t, cfi_forces(g) > 0.0 && fabs(g->fx[mid]) > s.vth,
                "the middle node does not slide at the start");
    CFT_REQUIRE(t, cfi_relax(g) == CF_OK && cfi_relax(c) == CF_OK && cfi_relax(q) == CF_OK,
                "relaxations");
    CFT_CHECK(t, g->fx[mid] == 0.0, "the middle node still slides at the end (Fx %g)", g->fx[mid]);
    CFT_CHECK(t, g->last_relax.updates == c->last_relax.updates,
              "gate: %lld evaluations, Coulomb %lld (the schedule of 200000 updates)",
              (long long)g->last_relax.updates, (long long)c->last_relax.updates);
    dx = cft_max_dx(g, q);
    CFT_CHECK(t, dx < 1e-4, "gate: %g from the paper's 200000 updates", dx);
    if (t->verbose)
        printf("    fixed 200000: %lld evaluations, %g from the paper's\n",
               (long long)g->last_relax.updates, dx);
    cft_sim_close(&wg);
    cft_sim_close(&wc);
    cft_sim_close(&wp);
}

/* max_updates when flow2 must go back: the gate film under stagnation (ftol 1e-7) goes back
 * once, after the long step that ends at evaluation 299 (measured). Every cap from 1 to 400
 * must be kept, with the uncapped end or CF_ERR_UPDATE_LIMIT; at 299 there is no evaluation
 * left to go back with, and the relaxation must end there. */
static void test_flow2_cap_at_going_back(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    cf_status st;
    int64_t full, cap, over = 0, other = 0;
    sim = gate_switch_film(&w, &s, CF_SLIP_GATE);
    CFT_REQUIRE(t, sim != NULL, "init");
    sim->sc.ftol = 1e-7;
    CFT_REQUIRE(t, cfi_relax(sim) == CF_OK, "uncapped");
    full = sim->last_relax.updates;
    cft_sim_close(&w);
    CFT_REQUIRE(t, full > 400, "uncapped: %lld evaluations (the film changed?)", (long long)full);
    for (cap = 1; cap <= 400; cap++) {
        sim = gate_switch_film(&w, &s, CF_SLIP_GATE);
        CFT_REQUIRE(t, sim != NULL, "init");
        sim->sc.ftol = 1e-7;
        sim->sc.max_updates = cap;
        st = cfi_relax(sim);
        if (sim->last_relax.updates > cap) over++;
        if (st != CF_ERR_UPDATE_LIMIT) other++;
        cft_sim_close(&w);
    }
    CFT_CHECK(t, over == 0, "%lld caps exceeded", (long long)over);
    CFT_CHECK(t, other == 0, "%lld caps below the uncapped %lld ended otherwise than at the limit",
              (long long)other, (long long)full);
}

/* What flow2's count of updates counts: force evaluations, two for a second-order step (its
 * predictor and its end) and one for a single update or for going back to a step's start.
 * fixed_updates = 10 at flow_m = 100 is the schedule 1, 2, 3, 2, 1, 1 paper updates (doubling,
 * then never past half of what is left): one single update, three second-order steps, two
 * single updates, 9 evaluations. Going back: on the gate film (ftol 1e-7) the long step from
 * evaluation 297 ends at 299, where flow2 goes back (test_flow2_cap_at_going_back); going back is
 * evaluation 300, and the state there is the state at 297, the step's start. A cap stops a
 * relaxation before an evaluation that would pass it, so a cap of 297 and one of 300 must end
 * in the same positions, a cap of 299 in others (the long step's end). */
static void test_flow2_counts_evaluations(cft *t)
{
    static const int64_t caps[3] = {297, 299, 300};
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    cf_status st;
    double px[9], py[9];
    int i, n, same[3];
    cft_small_film(&s);
    s.solver = CF_SOLVER_FLOW2;
    s.flow_m = 100;
    s.fixed_updates = 10;
    CFT_CHECK(t, cft_t1_updates(&s, &st, &(cf_relax_record){0}) == 9 && st == CF_OK,
              "fixed_updates 10 at flow_m 100: not 9 evaluations (%s)", cf_status_name(st));
    for (i = 0; i < 3; i++) {
        sim = gate_switch_film(&w, &s, CF_SLIP_GATE);
        CFT_REQUIRE(t, sim != NULL && sim->nodes <= 9, "init");
        sim->sc.ftol = 1e-7;
        sim->sc.max_updates = caps[i];
        st = cfi_relax(sim);
        CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT && sim->last_relax.updates <= caps[i],
                  "cap %lld: %s after %lld evaluations", (long long)caps[i], cf_status_name(st),
                  (long long)sim->last_relax.updates);
        same[i] = 1;
        for (n = 0; n < sim->nodes; n++) {
            if (i == 0) {
                px[n] = sim->x[n];
                py[n] = sim->y[n];
            } else if (sim->x[n] != px[n] || sim->y[n] != py[n])
                same[i] = 0;
        }
        cft_sim_close(&w);
    }
    CFT_CHECK(t, !same[1], "cap 299 ends where cap 297 does: the long step did not end at 299");
    CFT_CHECK(t, same[2], "cap 300 does not end at the long step's start (going back is not "
                          "evaluation 300)");
}

/* A seeded state relaxed by flow2 and by the paper's scheme (every sample node moved by up to
 * 0.3 in x and y, every natural length drawn from [0.8, 1.2]; slip on the bottom row when vth >
 * 0): flow2 must end within bound of the paper's end. */
typedef struct perturbed_case {
    const char *what;
    cf_solver solver; /* flow or flow2, against the paper's scheme */
    int L, H, m;
    double vth;
    uint64_t seed;
    double bound;
} perturbed_case;

static void check_perturbed_against_paper(cft *t, const perturbed_case *pc)
{
    cft_sim w[2];
    cf_status st[2];
    int64_t n[2];
    int k, i;
    for (k = 0; k < 2; k++) {
        cf_scene s;
        cf_sim *sim;
        uint64_t seed = pc->seed;
        cft_film_scene(&s, pc->L, pc->H);
        s.solver = k ? CF_SOLVER_PAPER : pc->solver;
        s.flow_m = pc->m;
        s.ftol = 1e-7;
        s.max_updates = 5000000;
        if (pc->vth > 0.0) {
            s.vth = pc->vth;
            s.slip_site = CF_SLIP_BOTTOM;
        }
        sim = cft_sim_open(&w[k], &s);
        CFT_REQUIRE(t, sim != NULL, "%s: init", pc->what);
        for (i = sim->L; i < sim->nodes; i++) {
            sim->x[i] += 0.3 * (2.0 * cft_lcg_uniform(&seed) - 1.0);
            sim->y[i] += 0.3 * (2.0 * cft_lcg_uniform(&seed) - 1.0);
        }
        for (i = 0; i < sim->springs; i++) sim->l0[i] = 0.8 + 0.4 * cft_lcg_uniform(&seed);
        st[k] = cfi_relax(sim);
        n[k] = sim->last_relax.updates;
    }
    {
        const double dx = cft_max_dx(w[0].sim, w[1].sim);
        CFT_CHECK(t, st[0] == CF_OK && st[1] == CF_OK && dx < pc->bound,
                  "%s: %s %s after %lld evaluations, %g from the paper's end (%s, %lld "
                  "updates), want < %g", pc->what, pc->solver == CF_SOLVER_FLOW ? "flow" : "flow2",
                  cf_status_name(st[0]), (long long)n[0], dx,
                  cf_status_name(st[1]), (long long)n[1], pc->bound);
        if (t->verbose)
            printf("    %s: %s %lld evaluations, paper %lld updates, dx %.3g\n", pc->what,
                   pc->solver == CF_SOLVER_FLOW ? "flow" : "flow2", (long long)n[0], (long long)n[1], dx);
    }
    cft_sim_close(&w[0]);
    cft_sim_close(&w[1]);
}


/* Where the paper's stagnation stop may lie inside a long step of flow2, three cases from
 * seeded states (every sample node moved by up to 0.3 in x and y, every natural length drawn
 * from [0.8, 1.2]; relax_flow.c): fmax changing direction between two steps, so that the paper's
 * |fmax(k) - fmax(k-1)| passes through 0 (d d_prev < 0), and gate switches (slip on the bottom
 * row, vth 0.01) that only the forces at a step's end show: of a node that holds the max force
 * there but not at the start, and one that gate_switch sees at the end and not at the step's
 * predictor. flow2 must go back and end where the paper's scheme ends, within about 4 times the
 * distance measured; a flow2 that steps past the stop ends 19, 33 and 700 times farther away
 * than measured (4.4e-5, 7.0e-3, 7.8e-3). The seeds are those of 3000 and 800 tried whose stop
 * matters most. */
static void test_flow2_stops_inside_a_step(cft *t)
{
    /* bounds against the measured 2.3e-6, 2.1e-4, 1.1e-5 */
    static const perturbed_case cases[] = {
        {"fmax changes direction", CF_SOLVER_FLOW2, 4, 2, 200, 0.0, 2901, 1e-5},
        {"switch with the max force at the end only", CF_SOLVER_FLOW2, 6, 2, 2000, 0.01, 442,
         1e-3},
        {"switch seen at the end only", CF_SOLVER_FLOW2, 6, 2, 2000, 0.01, 691, 1e-4},
    };
    size_t c;
    for (c = 0; c < sizeof cases / sizeof cases[0]; c++) check_perturbed_against_paper(t, &cases[c]);
}

/* flow, unlike flow2, does not look for gate switches (relax_flow.c: `gate` needs flow2): it
 * goes on through them in its long steps and stops by the stagnation rule alone. Perturbed
 * 6 x 2 films with the gate on the bottom row (vth 0.01; seeds of flow2_stops_inside_a_step)
 * at flow_m 2000 and 200 end within 2e-2 and 1e-3 of the paper's end (measured 7.3e-3 and
 * 3.7e-4, after 157 and 1371 evaluations). A flow that stopped at a switch would end after its
 * second evaluation, 0.52 and 0.49 away. */
static void test_flow_through_gate_switches(cft *t)
{
    static const perturbed_case cases[] = {
        {"flow through switches, flow_m 2000", CF_SOLVER_FLOW, 6, 2, 2000, 0.01, 442, 2e-2},
        {"flow through switches, flow_m 200", CF_SOLVER_FLOW, 6, 2, 200, 0.01, 691, 1e-3},
    };
    size_t c;
    for (c = 0; c < sizeof cases / sizeof cases[0]; c++) check_perturbed_against_paper(t, &cases[c]);
}

/* A relaxation that has nothing to do still leaves its readings: the small film as built (every
 * spring at rest, no force) relaxed by flow and flow2, with the force criterion and with
 * stagnation, takes no update, and fmax_prev and fmax_last are both the starting fmax, 0. */
static void test_flow_readings_at_rest(cft *t)
{
    static const cf_solver solvers[] = {CF_SOLVER_FLOW, CF_SOLVER_FLOW2};
    static const cf_criterion crits[] = {CF_CRIT_FORCE, CF_CRIT_STAGNATION};
    int a, c;
    for (a = 0; a < 2; a++)
        for (c = 0; c < 2; c++) {
            cf_scene s;
            cft_sim w;
            cf_sim *sim;
            cf_status st;
            cft_small_film(&s);
            s.solver = solvers[a];
            s.criterion = crits[c];
            sim = cft_sim_open(&w, &s);
            CFT_REQUIRE(t, sim != NULL, "init");
            sim->last_relax.fmax_prev = sim->last_relax.fmax_last = -1.0;
            st = cfi_relax(sim);
            CFT_CHECK(t, st == CF_OK && sim->last_relax.updates == 0 &&
                             sim->last_relax.fmax_prev == 0.0 && sim->last_relax.fmax_last == 0.0,
                      "%s, %s: %s after %lld updates, fmax_prev %g, fmax_last %g",
                      a ? "flow2" : "flow", c ? "stagnation" : "force", cf_status_name(st),
                      (long long)sim->last_relax.updates, sim->last_relax.fmax_prev,
                      sim->last_relax.fmax_last);
            cft_sim_close(&w);
        }
}

/* flow2 with the gate on the bottom row (vth 0.01), from a perturbed 6 x 2 film (each sample
 * node moved by up to 0.3, natural lengths 0.8-1.2, seed 2618), ends where the paper's scheme
 * ends, within 2e-4 (measured 7e-5). In this state the node holding the max force at the start
 * of a step switches between pinned and sliding and no longer holds it at the step's end: only
 * the start check of gate_switch sees that switch (a flow2 that misses it ends 4.1e-4 away). */
static void test_flow2_switch_at_start(cft *t)
{
    static const perturbed_case at_start = {"switch seen at the start only", CF_SOLVER_FLOW2,
                                            6, 2, 2000, 0.01, 2618, 2e-4};
    check_perturbed_against_paper(t, &at_start);
}

/* The going-back film: 2 x 1 on a sliding substrate (vth 0.02, gate rule), flow2 at flow_m
 * steps of dt, ftol 1e-7, capped at `cap` evaluations, substrate node 0 moved to (0.05, 0.3). */
static cf_sim *open_going_back_film(cft_sim *w, int64_t flow_m, double dt, int64_t cap)
{
    cf_scene s;
    cf_sim *sim;
    cft_film_scene(&s, 2, 1);
    s.vth = 0.02;
    s.slip_site = CF_SLIP_SUBSTRATE;
    s.slip_rule = CF_SLIP_GATE;
    s.solver = CF_SOLVER_FLOW2;
    s.flow_m = flow_m;
    s.dt = dt;
    s.ftol = 1e-7;
    s.max_updates = cap;
    sim = cft_sim_open(w, &s);
    if (sim && (sim->nodes != 4 || !sim->slip)) {
        cft_sim_close(w);
        return NULL;
    }
    if (sim) {
        sim->x[cft_node(2, 0, 0)] = 0.05;
        sim->y[cft_node(2, 0, 0)] = 0.3;
    }
    return sim;
}

/* Going back restores every node that moves, the substrate's too when it slides (relax_flow.c,
 * restore: rows 0..H with slip on the substrate). A 2 x 1 film with slip on the substrate (gate,
 * vth 0.02) and substrate node (0, 0) moved by hand to (0.05, 0.3): its adhesion spring, 0.70
 * long, pushes it by 0.298 away from node (0, 1), and its hold pulls it by 0.3 down, so it has
 * the max force, 0.598, and Fx = 0.298 * 0.05 / 0.70 = 0.0212 > vth: it slides. As it relaxes
 * its Fx falls to vth: a gate switch of the node with the max force, and flow2:100 goes back to
 * the long step's start (measured: the step from evaluation 23, its predictor and end 24 and 25,
 * going back 26). A cap stops a relaxation before an evaluation that would pass it, so the
 * relaxation capped at c + 3 ends where the one capped at c does exactly when it went back
 * after a long step from c. Such a c is found from the sample positions alone (rows 1..H, which
 * any going back restores); the substrate row must then be where it was at c too, bit for bit,
 * though it moved during the step, and going back being an evaluation there, the forces and
 * fmax must be the step start's too, not its end's. And every long step moves it. Caps 1..40. */
#define GOING_BACK_CAPS 40
static void test_flow2_going_back_substrate(cft *t)
{
    double px[GOING_BACK_CAPS + 1][4], py[GOING_BACK_CAPS + 1][4], pfx[GOING_BACK_CAPS + 1][4],
        pfy[GOING_BACK_CAPS + 1][4], fmax[GOING_BACK_CAPS + 1];
    int64_t evals[GOING_BACK_CAPS + 1];
    int ended[GOING_BACK_CAPS + 1];
    int c, n, found = 0, long_steps = 0, still = 0;
    for (c = 1; c <= GOING_BACK_CAPS; c++) {
        cft_sim w;
        cf_sim *sim;
        sim = open_going_back_film(&w, 100, 0.005, c); /* the default dt */
        CFT_REQUIRE(t, sim != NULL, "init");
        ended[c] = cfi_relax(sim) != CF_ERR_UPDATE_LIMIT;
        for (n = 0; n < 4; n++) {
            px[c][n] = sim->x[n];
            py[c][n] = sim->y[n];
            pfx[c][n] = sim->fx[n];
            pfy[c][n] = sim->fy[n];
        }
        fmax[c] = sim->fmax;
        evals[c] = sim->last_relax.updates;
        cft_sim_close(&w);
    }
    /* every long step (from c: nothing fits under a cap of c + 1) moves (0, 0), whose force is
     * never 0 here, as any node that can move */
    for (c = 1; c + 2 <= GOING_BACK_CAPS; c++)
        if (evals[c] == c && evals[c + 1] == c && evals[c + 2] == c + 2) {
            long_steps++;
            still += px[c + 2][0] == px[c][0] && py[c + 2][0] == py[c][0];
        }
    CFT_CHECK(t, long_steps > 0 && still == 0, "%d of %d long steps leave the substrate node "
              "(0, 0) where it was", still, long_steps);
    for (c = 1; c <= GOING_BACK_CAPS; c++)
        CFT_REQUIRE(t, !ended[c], "cap %d: the relaxation ended", c);
    for (c = 1; c + 3 <= GOING_BACK_CAPS; c++) {
        int back = 1, sample_moved = 0, substrate_moved = 0, substrate_back = 1, forces_back = 1;
        for (n = 0; n < 4; n++) {
            const int same_end = px[c + 3][n] == px[c][n] && py[c + 3][n] == py[c][n];
            const int same_step = px[c + 2][n] == px[c][n] && py[c + 2][n] == py[c][n];
            forces_back = forces_back && cft_same_bits(pfx[c + 3][n], pfx[c][n]) &&
                          cft_same_bits(pfy[c + 3][n], pfy[c][n]);
            if (n >= 2) {
                back = back && same_end;
                sample_moved = sample_moved || !same_step;
            } else {
                substrate_back = substrate_back && same_end;
                substrate_moved = substrate_moved || !same_step;
            }
        }
        if (!back || !sample_moved) continue;
        found++;
        CFT_CHECK(t, substrate_moved, "going back after evaluation %d: the substrate did not move "
                                      "in the step", c);
        CFT_CHECK(t, substrate_back, "going back after evaluation %d: the substrate node (0, 0) "
                  "at (%.17g, %.17g), not at the step's start (%.17g, %.17g)", c, px[c + 3][0],
                  py[c + 3][0], px[c][0], py[c][0]);
        CFT_CHECK(t, forces_back && cft_same_bits(fmax[c + 3], fmax[c]),
                  "going back after evaluation %d: the forces are not the step start's (fmax "
                  "%.17g, at the start %.17g, at the step's end %.17g)", c, fmax[c + 3], fmax[c],
                  fmax[c + 2]);
    }
    CFT_CHECK(t, found > 0, "flow2 did not go back in the first %d evaluations (the film changed?)",
              GOING_BACK_CAPS);
}

/* A gate switch sends flow2 back from the shortest long step too, m = 2 (relax_flow.c: any step
 * of m > 1 updates may hide the paper's stop; a step of m = 1 is the paper's update). The film
 * of flow2_going_back_substrate (2 x 1, substrate slip, gate, vth 0.02, substrate node (0, 0)
 * at (0.05, 0.3) with the max force, sliding, its Fx falling to vth) under flow_m = 2, dt 0.02
 * (its Fx reaches vth within a hundred evaluations; measured: in the step from evaluation 43):
 * every step after the first is of 2 updates. A long step from evaluation c (nothing fits under
 * a cap of c + 1, both evaluations under c + 2) in which (0, 0) switches between pinned and
 * sliding (its Fx exactly 0 at one end only: forces.c zeroes a pinned node's) while it holds the
 * max force at the step's end (gate_switch's test, the same sum of squares) must be taken back:
 * the relaxation capped at c + 3 ends where the one capped at c does, every node (a cap stops a
 * relaxation before an evaluation that would pass it). Caps 1..SHORT_STEP_CAPS. */
#define SHORT_STEP_CAPS 100
static void test_flow2_switch_in_short_step(cft *t)
{
    static double px[SHORT_STEP_CAPS + 1][4], py[SHORT_STEP_CAPS + 1][4],
        pfx[SHORT_STEP_CAPS + 1][4], pf2[SHORT_STEP_CAPS + 1][4];
    static int64_t evals[SHORT_STEP_CAPS + 1];
    int c, n, found = 0;
    for (c = 1; c <= SHORT_STEP_CAPS; c++) {
        cft_sim w;
        cf_sim *sim;
        sim = open_going_back_film(&w, 2, 0.02, c);
        CFT_REQUIRE(t, sim != NULL, "init");
        CFT_REQUIRE(t, cfi_relax(sim) == CF_ERR_UPDATE_LIMIT, "cap %d: the relaxation ended", c);
        for (n = 0; n < 4; n++) {
            px[c][n] = sim->x[n];
            py[c][n] = sim->y[n];
            pfx[c][n] = sim->fx[n];
            pf2[c][n] = sim->fx[n] * sim->fx[n] + sim->fy[n] * sim->fy[n];
        }
        evals[c] = sim->last_relax.updates;
        cft_sim_close(&w);
    }
    for (c = 1; c + 3 <= SHORT_STEP_CAPS; c++) {
        int back = 1, k, holds = 1;
        if (!(evals[c] == c && evals[c + 1] == c && evals[c + 2] == c + 2)) continue;
        if ((pfx[c][0] == 0.0) == (pfx[c + 2][0] == 0.0)) continue;
        for (k = 1; k < 4; k++) holds = holds && pf2[c + 2][k] <= pf2[c + 2][0];
        if (!holds) continue;
        found++;
        for (n = 0; n < 4; n++)
            if (px[c + 3][n] != px[c][n] || py[c + 3][n] != py[c][n]) back = 0;
        CFT_CHECK(t, back, "the step of 2 updates from evaluation %d, in which (0, 0) switches "
                           "(Fx %g -> %g) with the max force at its end, was not taken back",
                  c, pfx[c][0], pfx[c + 2][0]);
        if (t->verbose) printf("    (0, 0) switches in the step from evaluation %d\n", c);
    }
    CFT_CHECK(t, found > 0, "no step of 2 updates in the first %d evaluations in which (0, 0) "
                            "switches with the max force (the film changed?)", SHORT_STEP_CAPS);
}

/* A switch of a node that the sliding rule does not govern does not send flow2 back
 * (relax_flow.c, gate_switch: the nodes under the rule, here the substrate row, only). A 2 x 1
 * film with slip on the substrate (gate, vth 0.01) and substrate springs (substrate_k 1): node
 * (0, 1) raised to (0, 1.5) with its horizontal spring broken, so that its one spring is its
 * adhesion spring, vertical, with tension 0.5; node (1, 1) moved to (1.5, 1), so that its slanted
 * adhesion spring pulls (1, 0) to the right and, through the substrate spring, (0, 0) after it.
 * While (0, 0) is pinned its x stays 0, and so node (0, 1)'s Fx is exactly 0 (its spring is
 * vertical); the long step in which (0, 0) starts to slide (measured: the step from evaluation
 * 181 of flow2:100) makes that Fx non-zero while (0, 1) holds the max force at both ends (it
 * relaxes from 0.5 down; (0, 0), 0.26 there against 0.33, has less). That is the pattern of a
 * gate switch of the node with the max force, but of a sample node, so flow2 must not go back
 * there: the relaxation capped at c + 3 does not end where the one capped at c does (c the
 * step's start; a cap stops a relaxation before an evaluation that would pass it). Checked too,
 * so that nothing else may send it back there: (0, 0), which does switch, has not the max force
 * at either end; fmax falls at every evaluation up to the step's end (no change of direction)
 * and by more than ftol flow_m in the step (no stagnation inside it). Caps 1..200. */
#define NOT_RULE_CAPS 200
static void test_flow2_switch_off_the_rule(cft *t)
{
    static double px[NOT_RULE_CAPS + 1][4], py[NOT_RULE_CAPS + 1][4], pfx[NOT_RULE_CAPS + 1][4],
        pf2[NOT_RULE_CAPS + 1][4], fmax[NOT_RULE_CAPS + 1];
    static int64_t evals[NOT_RULE_CAPS + 1];
    const int sub = cft_node(2, 0, 0), above = cft_node(2, 0, 1);
    int c, n, found = 0;
    for (c = 1; c <= NOT_RULE_CAPS; c++) {
        cf_scene s;
        cft_sim w;
        cf_sim *sim;
        cft_film_scene(&s, 2, 1);
        s.vth = 0.01;
        s.slip_site = CF_SLIP_SUBSTRATE;
        s.slip_rule = CF_SLIP_GATE;
        s.substrate_k = 1.0;
        s.solver = CF_SOLVER_FLOW2;
        s.flow_m = 100;
        s.ftol = 1e-7;
        s.max_updates = c;
        sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != NULL && sim->nodes == 4, "init");
        cft_break_by_hand(sim, cft_h_index(2, 0, 1));
        sim->y[above] = 1.5;
        sim->x[cft_node(2, 1, 1)] = 1.5;
        CFT_REQUIRE(t, cfi_relax(sim) == CF_ERR_UPDATE_LIMIT, "cap %d: the relaxation ended", c);
        for (n = 0; n < 4; n++) {
            px[c][n] = sim->x[n];
            py[c][n] = sim->y[n];
            pfx[c][n] = sim->fx[n];
            pf2[c][n] = sim->fx[n] * sim->fx[n] + sim->fy[n] * sim->fy[n];
        }
        fmax[c] = sim->fmax;
        evals[c] = sim->last_relax.updates;
        cft_sim_close(&w);
    }
    for (c = 1; c + 3 <= NOT_RULE_CAPS; c++) {
        int back = 1, k;
        double worst_rise = -1.0;
        /* a long step from c: nothing fits under a cap of c + 1, both evaluations under c + 2 */
        if (!(evals[c] == c && evals[c + 1] == c && evals[c + 2] == c + 2)) continue;
        if (!(pfx[c][sub] == 0.0 && pfx[c + 2][sub] != 0.0)) continue;
        found++;
        for (k = 0; k < 4; k++)
            if (k != above && (pf2[c][k] >= pf2[c][above] || pf2[c + 2][k] >= pf2[c + 2][above]))
                break;
        CFT_REQUIRE(t, pfx[c][above] == 0.0 && pfx[c + 2][above] != 0.0 && k == 4,
                    "the step from %d: node (0, 1) Fx %g -> %g, not the only max force at both "
                    "ends (node %d has as much)", c, pfx[c][above], pfx[c + 2][above], k);
        for (k = 2; k <= c + 2; k++)
            if (fmax[k] - fmax[k - 1] > worst_rise) worst_rise = fmax[k] - fmax[k - 1];
        CFT_REQUIRE(t, worst_rise <= 0.0 && fmax[c] - fmax[c + 2] > 1e-7 * 100,
                    "the step from %d: fmax rises by %g up to it, falls by %g in it", c,
                    worst_rise, fmax[c] - fmax[c + 2]);
        for (n = 0; n < 4; n++)
            if (px[c + 3][n] != px[c][n] || py[c + 3][n] != py[c][n]) back = 0;
        CFT_CHECK(t, !back, "flow2 went back after the step from evaluation %d (node (0, 1)'s "
                            "switch taken for the sliding rule's)", c);
        if (t->verbose) printf("    (0, 0) starts to slide in the step from evaluation %d\n", c);
        break;
    }
    CFT_CHECK(t, found == 1, "no long step in the first %d evaluations in which (0, 0) starts to "
                             "slide (the film changed?)", NOT_RULE_CAPS);
}

/* A node under the sliding rule that starts to slide from rest in a long step does not send
 * flow2 back unless it holds the max force at one end of the step (relax_flow.c, gate_switch:
 * the start's max force squared is compared with the node's at the start). A 6 x 1 film with
 * slip on the substrate (gate, vth 0: a node slides as soon as its Fx is not 0), dt 0.1,
 * flow_m 12 (flow_m dt^2 8 = 0.96 <= 1), and node (0, 1) raised by 0.3: at evaluation 0 only
 * the springs of (0, 1) are strained, and a force moves one spring further at each evaluation
 * (x <- x + F h), so substrate node (2, 0), three springs from (0, 1), still has no force at
 * all at evaluation 1, the start of the first long step (steps of 1, then 2 updates), and a
 * force from its adhesion spring, slanted by then, at the step's end, evaluation 3: it starts
 * to slide, while (0, 1), not under the rule, holds the max force at both ends. Checked here on
 * the runs capped at 1 and 3 evaluations. Such a step is not taken back, so the relaxation
 * capped at 4 ends where the one capped at 3 does (the next long step would need 2 evaluations
 * more; going back would spend one and end at evaluation 1's positions; a cap stops a
 * relaxation before an evaluation that would pass it). */
static void test_flow2_slide_from_rest(cft *t)
{
    static const int64_t caps[3] = {1, 3, 4};
    const int s2 = cft_node(6, 2, 0), top = cft_node(6, 0, 1);
    double px[3][14], py[3][14], fx[3], fy[3], f2top[3], fmax2[3];
    int c, n, same4 = 1, same1 = 1;
    for (c = 0; c < 3; c++) {
        cf_scene s;
        cft_sim w;
        cf_sim *sim;
        cft_film_scene(&s, 6, 1);
        s.vth = 0.0;
        s.slip_site = CF_SLIP_SUBSTRATE;
        s.slip_rule = CF_SLIP_GATE;
        s.solver = CF_SOLVER_FLOW2;
        s.dt = 0.1;
        s.flow_m = 12;
        s.max_updates = caps[c];
        sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != NULL && sim->nodes == 12 && sim->slip, "init");
        sim->y[top] += 0.3;
        CFT_REQUIRE(t, cfi_relax(sim) == CF_ERR_UPDATE_LIMIT && sim->last_relax.updates <= caps[c],
                    "cap %lld: not at the cap", (long long)caps[c]);
        for (n = 0; n < 12; n++) {
            px[c][n] = sim->x[n];
            py[c][n] = sim->y[n];
        }
        fx[c] = sim->fx[s2];
        fy[c] = sim->fy[s2];
        f2top[c] = sim->fx[top] * sim->fx[top] + sim->fy[top] * sim->fy[top];
        fmax2[c] = sim->fmax * sim->fmax;
        cft_sim_close(&w);
    }
    CFT_REQUIRE(t, fx[0] == 0.0 && fy[0] == 0.0 && fx[1] != 0.0,
                "not the state meant: (2, 0) F (%g, %g) at evaluation 1, Fx %g at 3", fx[0], fy[0],
                fx[1]);
    CFT_REQUIRE(t, fx[1] * fx[1] + fy[1] * fy[1] < 0.5 * fmax2[1] && f2top[0] > 0.99 * fmax2[0] &&
                       f2top[1] > 0.99 * fmax2[1],
                "not the state meant: (0, 1) does not hold the max force at both ends");
    for (n = 0; n < 12; n++) {
        same4 = same4 && px[2][n] == px[1][n] && py[2][n] == py[1][n];
        same1 = same1 && px[2][n] == px[0][n] && py[2][n] == py[0][n];
    }
    CFT_CHECK(t, same4 && !same1, "flow2 went back after the step in which (2, 0) starts to slide "
                                  "from rest without the max force (cap 4 ends %s)",
              same1 ? "at evaluation 1's positions" : "elsewhere");
}

/* flow2 goes back on a change of direction of fmax (relax_flow.c: "d changing sign between two
 * steps"), and a step over which fmax does not change at all (d = 0) is no change of sign, before
 * or after. A film of one row with its natural lengths 0.9, flow2:12 (dt 0.1: flow_m dt^2 8 =
 * 0.96), stagnation_rel with ftol 1e-320: ftol fmax underflows to 0 once fmax is below about
 * 1e-4, so the relative stagnation test |fmax(k) - fmax(k-1)| < ftol fmax(k-1) m cannot hold and
 * flow2 relaxes down to the rounding floor (fmax near 1e-14), where the moves F h are at the last
 * bits of the positions and a long step can leave fmax exactly as it was. Found from the runs
 * capped at 1..1200 evaluations: a long step from evaluation a (nothing fits under a cap of
 * a + 1, both evaluations under a + 2) that leaves fmax as it was, followed by one from a + 2 to
 * a + 4 over which fmax falls (4 x 1 film) or rises (3 x 1). Neither may be taken back, and the
 * second is a long step too: d = 0 gives r = d, and d r = 0, no shrinking trend, so next_m does
 * not shorten it (relax_flow.c: the prediction needs d and r of opposite signs). So the runs
 * capped at a + 3 and a + 5 end after a + 2 and a + 4 evaluations (going back, or a single
 * update, would be evaluation a + 3 or a + 5; a cap stops a relaxation before an evaluation that
 * would pass it, and a long step needs two). */
#define FLOOR_CAPS 1200
static void floor_runs(cft *t, int L, int64_t *evals, double *fmax)
{
    int c;
    for (c = 1; c <= FLOOR_CAPS; c++) {
        cf_scene s;
        cft_sim w;
        cf_sim *sim;
        cft_film_scene(&s, L, 1);
        s.solver = CF_SOLVER_FLOW2;
        s.criterion = CF_CRIT_STAGNATION_REL;
        s.ftol = 1e-320;
        s.flow_m = 12;
        s.dt = 0.1;
        s.max_updates = c;
        sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != NULL, "init");
        cft_dry_top_row(sim, 0.9);
        CFT_REQUIRE(t, cfi_relax(sim) == CF_ERR_UPDATE_LIMIT, "cap %d: the relaxation ended", c);
        evals[c] = sim->last_relax.updates;
        fmax[c] = sim->fmax;
        cft_sim_close(&w);
    }
}

static void check_after_unchanged(cft *t, int L, int rising)
{
    static int64_t evals[FLOOR_CAPS + 1];
    static double fmax[FLOOR_CAPS + 1];
    int c, a = 0;
    floor_runs(t, L, evals, fmax);
    for (c = 1; c + 5 <= FLOOR_CAPS && !a; c++)
        if (evals[c] == c && evals[c + 1] == c && evals[c + 2] == c + 2 &&
            fmax[c + 2] == fmax[c] && fmax[c] < 1e-13 &&
            (rising ? fmax[c + 4] > fmax[c + 2] : fmax[c + 4] < fmax[c + 2]))
            a = c;
    CFT_REQUIRE(t, a > 0, "%d x 1: no long step at the rounding floor that leaves fmax as it was, "
                "then fmax %s, in %d evaluations (the film changed?)", L,
                rising ? "higher" : "lower", FLOOR_CAPS);
    if (t->verbose)
        printf("    %d x 1: fmax %.17g over the step from %d, %.17g at %d\n", L, fmax[a], a,
               fmax[a + 4], a + 4);
    CFT_CHECK(t, evals[a + 3] == a + 2, "%d x 1: the step from %d, fmax unchanged (%.17g), was "
              "taken back or followed by a single update (cap %d: %lld evaluations)", L, a,
              fmax[a], a + 3, (long long)evals[a + 3]);
    CFT_CHECK(t, evals[a + 4] == a + 4, "%d x 1: after the step from %d, not a long step (cap %d: "
              "%lld evaluations)", L, a, a + 4, (long long)evals[a + 4]);
    CFT_CHECK(t, evals[a + 5] == a + 4, "%d x 1: the step from %d, fmax %s after a step that left "
              "it unchanged, was taken back (cap %d: %lld evaluations)", L, a + 2,
              rising ? "rising" : "falling", a + 5, (long long)evals[a + 5]);
}

static void test_flow2_unchanged_fmax(cft *t)
{
    check_after_unchanged(t, 4, 0);
    check_after_unchanged(t, 3, 1);
}

/* Flow's decisions are differences, ratios and sign tests of fmax, so they do not depend on the
 * force scale: the small film's first relaxation with k and ftol scaled by 2^-2q and dt by 2^q
 * (dt^2 k, and so every step dt^2 F, unchanged; power-of-two factors, exact while the squared
 * forces stay normal) must move every node to the same bits in the same evaluations, with fmax
 * scaled by 2^-2q, for flow and flow2 under stagnation. At q = 249 the squares are still normal
 * but the product d r of next_m's trend test is below the smallest subnormal: the test must
 * compare the signs of d and r, not the sign of their product (which would read as 0). */
#define SCALE_Q 249
static void test_force_scale_free(cft *t)
{
    static const cf_solver solvers[2] = {CF_SOLVER_FLOW, CF_SOLVER_FLOW2};
    static const char *const names[2] = {"flow", "flow2"};
    int v;
    for (v = 0; v < 2; v++) {
        cf_scene s, u;
        cft_sim a, b;
        cf_sim *sa, *sb;
        cf_status sta, stb;
        cft_small_film(&s);
        s.solver = solvers[v];
        s.criterion = CF_CRIT_STAGNATION;
        s.ftol = 1e-9;
        s.flow_m = 64;
        u = s;
        u.k = ldexp(s.k, -2 * SCALE_Q);
        u.dt = ldexp(s.dt, SCALE_Q);
        u.ftol = ldexp(s.ftol, -2 * SCALE_Q);
        sa = cft_relax_t1(&a, &s, &sta);
        sb = cft_relax_t1(&b, &u, &stb);
        CFT_REQUIRE(t, sa && sb, "init");
        CFT_CHECK(t, sta == CF_OK && stb == CF_OK, "%s: status %d and %d at scale 2^-%d",
                  names[v], (int)sta, (int)stb, 2 * SCALE_Q);
        if (t->verbose)
            printf("    %s: %lld and %lld evaluations, dx %.3e, fmax %.17g and %.17g\n",
                   names[v], (long long)sa->last_relax.updates,
                   (long long)sb->last_relax.updates, cft_max_dx(sa, sb), sa->fmax,
                   ldexp(sb->fmax, 2 * SCALE_Q));
        CFT_CHECK(t, sa->last_relax.updates == sb->last_relax.updates,
                  "%s: %lld evaluations at k = 1, %lld at k = 2^-%d", names[v],
                  (long long)sa->last_relax.updates, (long long)sb->last_relax.updates,
                  2 * SCALE_Q);
        CFT_CHECK(t, memcmp(sa->x, sb->x, (size_t)sa->nodes * sizeof(double)) == 0 &&
                         memcmp(sa->y, sb->y, (size_t)sa->nodes * sizeof(double)) == 0,
                  "%s: positions differ by up to %.3e at scale 2^-%d", names[v],
                  cft_max_dx(sa, sb), 2 * SCALE_Q);
        CFT_CHECK(t, cft_same_bits(ldexp(sb->fmax, 2 * SCALE_Q), sa->fmax),
                  "%s: fmax %.17g, scaled back %.17g", names[v], sa->fmax,
                  ldexp(sb->fmax, 2 * SCALE_Q));
        cft_sim_close(&a);
        cft_sim_close(&b);
    }
}

void suite_flow(cft *t)
{
    cft_run(t, "flow/m1_is_paper_bit_for_bit", CFT_QUICK, test_m1_is_paper);
    cft_run(t, "flow/step_scaling", CFT_QUICK, test_step_scaling);
    cft_run(t, "flow/force_scale_free", CFT_QUICK, test_force_scale_free);
    cft_run(t, "flow/single_update_exact", CFT_FULL, test_single_update_exact);
    cft_run(t, "flow/rejects", CFT_QUICK, test_rejects);
    cft_run(t, "flow/golden_small_history", CFT_FULL, test_golden_small);
    cft_run(t, "flow/golden_quick_set_history", CFT_FULL, test_golden_quick_set);
    cft_run(t, "flow/force_criterion", CFT_FULL, test_force_criterion);
    cft_run(t, "flow/paper_L80_counts", CFT_FULL, test_paper_l80);
    cft_run(t, "flow/flow2_second_order", CFT_QUICK, test_flow2_second_order);
    cft_run(t, "flow/flow2_golden_small_history", CFT_FULL, test_flow2_golden_small);
    cft_run(t, "flow/readings", CFT_QUICK, test_flow_readings);
    cft_run(t, "flow/readings_at_rest", CFT_QUICK, test_flow_readings_at_rest);
    cft_run(t, "flow/readings_dried", CFT_FULL, test_flow_readings_dried);
    cft_run(t, "flow/relaxation_end", CFT_QUICK, test_flow_relaxation_end);
    cft_run(t, "flow/readings_bounds", CFT_QUICK, test_flow_readings_bounds);
    cft_run(t, "flow/flow2_gate_stop", CFT_QUICK, test_flow2_gate_stop);
    cft_run(t, "flow/flow2_switch_at_start", CFT_QUICK, test_flow2_switch_at_start);
    cft_run(t, "flow/update_cap", CFT_QUICK, test_flow_update_cap);
    cft_run(t, "flow/flow2_gate_fixed_updates", CFT_QUICK, test_flow2_gate_fixed_updates);
    cft_run(t, "flow/flow2_cap_at_going_back", CFT_QUICK, test_flow2_cap_at_going_back);
    cft_run(t, "flow/flow2_counts_evaluations", CFT_QUICK, test_flow2_counts_evaluations);
    cft_run(t, "flow/flow2_stops_inside_a_step", CFT_QUICK, test_flow2_stops_inside_a_step);
    cft_run(t, "flow/flow_through_gate_switches", CFT_QUICK, test_flow_through_gate_switches);
    cft_run(t, "flow/nan_is_an_error", CFT_QUICK, test_flow_nan);
    cft_run(t, "flow/flow2_going_back_substrate", CFT_QUICK, test_flow2_going_back_substrate);
    cft_run(t, "flow/flow2_switch_off_the_rule", CFT_QUICK, test_flow2_switch_off_the_rule);
    cft_run(t, "flow/flow2_predictor_checked", CFT_QUICK, test_flow2_predictor_checked);
    cft_run(t, "flow/flow2_switch_in_short_step", CFT_QUICK, test_flow2_switch_in_short_step);
    cft_run(t, "flow/flow2_slide_from_rest", CFT_QUICK, test_flow2_slide_from_rest);
    cft_run(t, "flow/flow2_unchanged_fmax", CFT_QUICK, test_flow2_unchanged_fmax);
}
