/* check_solvers.c - suite "solvers": solver flow (src/core/relax_flow.c) against the paper's
 * scheme. The paper scheme is the reference: flow with flow_m = 1 must be it bit for bit, flow
 * with larger steps must end each relaxation near where it ends (bounds measured with
 * `make bench-solvers`, docs/performance.md) and break the same springs at the same timesteps on
 * the golden scenes; a relaxation the paper stops after one update must be the paper's exactly;
 * scenes the solver cannot handle must be rejected with the field and the allowed range. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "runner.h"
#include "scene_file.h"
#include "sim.h" /* white-box: positions, break history, the relaxation record */

typedef cft_sim run;

static int start(run *r, const cf_scene *s) { return cft_sim_open(r, s) ? 0 : -1; }

static void stop(run *r) { cft_sim_close(r); }

static int verbose(const cft *t) { return t->verbose || getenv("CFT_VERBOSE") != 0; }

static int load(const char *name, cf_scene *s)
{
    char path[256], err[512];
    snprintf(path, sizeof path, "golden/%s.scene", name);
    cf_scene_default(s);
    return scene_load(path, s, err, sizeof err);
}

static int same_history(const cf_sim *a, const cf_sim *b)
{
    int i;
    if (a->n_breaks != b->n_breaks) return 0;
    for (i = 0; i < a->n_breaks; i++)
        if (a->history[i].timestep != b->history[i].timestep ||
            a->history[i].spring != b->history[i].spring)
            return 0;
    return 1;
}

static double max_dx(const cf_sim *a, const cf_sim *b)
{
    double m = 0.0;
    int n;
    for (n = 0; n < a->nodes; n++) {
        const double d = fmax(fabs(a->x[n] - b->x[n]), fabs(a->y[n] - b->y[n]));
        if (d > m) m = d;
    }
    return m;
}

/* The paper scheme and `solver` (flow or flow2, flow_m = m) on golden scene `name`, timestep by
 * timestep. *dx gets the max position difference after any timestep while the histories
 * agreed; returns 1 when the whole break history (and the number of timesteps) is the paper's.
 * evals: the flow run's. */
static int compare_runs_solver(cft *t, const char *name, cf_solver solver, int m, double *dx,
                               int64_t *evals_paper, int64_t *evals_flow)
{
    cf_scene s, f;
    run a, b;
    cf_status sa = CF_OK, sb = CF_OK;
    int same = 1;
    *dx = 0.0;
    if (load(name, &s)) {
        CFT_CHECK(t, 0, "%s: cannot load", name);
        return 0;
    }
    f = s;
    f.solver = solver;
    f.flow_m = m;
    if (start(&a, &s) || start(&b, &f)) {
        CFT_CHECK(t, 0, "%s: init failed", name);
        stop(&a);
        return 0;
    }
    while (sa == CF_OK && !cf_done(a.sim)) {
        sa = cf_step(a.sim);
        if (sb == CF_OK && !cf_done(b.sim))
            sb = cf_step(b.sim);
        else
            same = 0;
        same = same && sa == CF_OK && sb == CF_OK && same_history(a.sim, b.sim);
        if (same) {
            const double d = max_dx(a.sim, b.sim);
            if (d > *dx) *dx = d;
        }
    }
    same = same && sa == CF_OK && sb == CF_OK && cf_done(b.sim) && a.sim->T == b.sim->T;
    *evals_paper = a.sim->updates;
    *evals_flow = b.sim->updates;
    stop(&a);
    stop(&b);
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
    run r;
    cf_result res;
    CFT_REQUIRE(t, load("small_stagnation", &s) == 0, "cannot load small_stagnation");
    s.solver = CF_SOLVER_FLOW;
    s.flow_m = 1;
    CFT_REQUIRE(t, start(&r, &s) == 0, "init");
    CFT_CHECK(t, cf_run(r.sim) == CF_OK, "run failed");
    cf_result_get(r.sim, &res);
    CFT_CHECK(t, res.hash == 0x64ea3be28abc2626ull && res.updates == 2409132,
              "flow_m = 1: hash %016llx, %lld updates; the paper's: 64ea3be28abc2626, 2409132",
              (unsigned long long)res.hash, (long long)res.updates);
    stop(&r);
}

/* The first relaxation (T = 1) of the small film: flow with flow_m = 10 must end within the
 * measured bound of the paper's end (1.1e-5 over the whole run; dx is linear in m, the Euler
 * error of the longer step) and use about a tenth of its force evaluations. A step of m^2 dt^2
 * or of dt^2, or a stop threshold not scaled with the step, misses one of the two. */
static void test_step_scaling(cft *t)
{
    cf_scene s, f;
    run a, b;
    double dx, ratio;
    cf_scene_default(&s);
    s.L = 12;
    s.H = 3;
    f = s;
    f.solver = CF_SOLVER_FLOW;
    f.flow_m = 10;
    CFT_REQUIRE(t, start(&a, &s) == 0 && start(&b, &f) == 0, "init");
    CFT_REQUIRE(t, cf_step(a.sim) == CF_OK && cf_step(b.sim) == CF_OK, "step failed");
    dx = max_dx(a.sim, b.sim);
    ratio = (double)a.sim->last_relax.updates / (double)b.sim->last_relax.updates;
    if (verbose(t))
        printf("    T=1: paper %lld updates, flow:10 %lld steps (ratio %.2f), dx %.3e\n",
               (long long)a.sim->last_relax.updates, (long long)b.sim->last_relax.updates, ratio,
               dx);
    CFT_CHECK(t, dx > 0.0 && dx < 2e-5, "T=1 endpoint dx %.3e, want (0, 2e-5)", dx);
    CFT_CHECK(t, ratio > 8.0 && ratio < 11.0, "paper/flow evaluations %.2f, want about 10", ratio);
    stop(&a);
    stop(&b);
}

/* Late in a run the paper's stagnation test stops after a single update; flow's first step is
 * one paper update, so such relaxations must stay bit-identical: from the same state at T = 135
 * (both solvers the paper's until then; from T = 136 to the end at T = 159 the paper relaxes
 * with one update per timestep), every such timestep. */
static void test_single_update_exact(cft *t)
{
    cf_scene s;
    run a, b;
    int steps = 0, single = 0;
    cf_scene_default(&s);
    s.L = 12;
    s.H = 3;
    CFT_REQUIRE(t, start(&a, &s) == 0 && start(&b, &s) == 0, "init");
    while (a.sim->T < 135 && cf_step(a.sim) == CF_OK && cf_step(b.sim) == CF_OK) {}
    CFT_REQUIRE(t, a.sim->T == 135 && b.sim->T == 135, "did not reach T = 135");
    b.sim->sc.solver = CF_SOLVER_FLOW; /* white-box: switch solver mid-run */
    b.sim->sc.flow_m = 1000;
    while (!cf_done(a.sim) && cf_step(a.sim) == CF_OK && cf_step(b.sim) == CF_OK) {
        steps++;
        if (a.sim->last_relax.updates != 1) break;
        single++;
        CFT_CHECK(t, b.sim->last_relax.updates == 1 && max_dx(a.sim, b.sim) == 0.0,
                  "T=%d: paper 1 update, flow %lld steps, dx %.3e", a.sim->T,
                  (long long)b.sim->last_relax.updates, max_dx(a.sim, b.sim));
    }
    CFT_CHECK(t, single >= 20, "only %d single-update relaxations after T = 135 (of %d)", single,
              steps);
    stop(&a);
    stop(&b);
}

/* The break history on golden scenes at the default flow_m, and the endpoint error within the
 * measured bound (docs/performance.md: max dx over every timestep <= 2.3e-4 at flow_m = 100 on
 * the small and L = 20 scenes). */
static void check_golden(cft *t, const char *name, int m, double bound, int speedup)
{
    double dx;
    int64_t ep, ef;
    const int same = compare_runs(t, name, m, &dx, &ep, &ef);
    if (verbose(t))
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
        run a;
        FILE *f;
        size_t len;
        int n, ok = 1;
        snprintf(path, sizeof path, "golden/%s.expected", names[i]);
        f = fopen(path, "r");
        CFT_REQUIRE(t, f != NULL, "cannot read %s", path);
        len = fread(text, 1, sizeof text - 1, f);
        fclose(f);
        text[len] = '\0';
        CFT_REQUIRE(t, load(names[i], &s) == 0, "cannot load %s", names[i]);
        s.solver = CF_SOLVER_FLOW;
        s.flow_m = 100;
        CFT_REQUIRE(t, start(&a, &s) == 0, "init");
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
        if (verbose(t) && ok)
            printf("    %s flow:100: %d top openings, %d breaks: the paper scheme's\n", names[i],
                   r.cracks_top, r.breaks);
        stop(&a);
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
 * paper's end point (measured 5.6e-9; flow at the same flow_m: 3.8e-5), with about twice flow's
 * evaluations (two per step: measured 1672 against 831). Euler steps (c = 0), a wrong c, or a
 * predictor not from the step's start miss the bound; flow_m = 1 is the paper's run bit for
 * bit. The workspace grows by 4 node arrays for flow2 only. */
static void test_flow2_second_order(cft *t)
{
    cf_scene s, f, g;
    run a, b, c;
    double dx2, dx1;
    size_t wp, w2;
    cf_result res;
    cf_scene_default(&s);
    s.L = 12;
    s.H = 3;
    f = s;
    f.solver = CF_SOLVER_FLOW2;
    f.flow_m = 100;
    g = f;
    g.solver = CF_SOLVER_FLOW;
    CFT_REQUIRE(t, start(&a, &s) == 0 && start(&b, &f) == 0 && start(&c, &g) == 0, "init");
    CFT_REQUIRE(t, cf_step(a.sim) == CF_OK && cf_step(b.sim) == CF_OK && cf_step(c.sim) == CF_OK,
                "step failed");
    dx2 = max_dx(a.sim, b.sim);
    dx1 = max_dx(a.sim, c.sim);
    if (verbose(t))
        printf("    T=1: paper %lld updates; flow2:100 %lld evaluations, dx %.3e; flow:100 %lld, "
               "dx %.3e\n",
               (long long)a.sim->last_relax.updates, (long long)b.sim->last_relax.updates, dx2,
               (long long)c.sim->last_relax.updates, dx1);
    CFT_CHECK(t, dx2 > 0.0 && dx2 < 1e-7, "flow2:100 T=1 dx %.3e, want (0, 1e-7)", dx2);
    CFT_CHECK(t, b.sim->last_relax.updates < 3 * c.sim->last_relax.updates,
              "flow2:100 %lld evaluations, flow:100 %lld: want < 3x",
              (long long)b.sim->last_relax.updates, (long long)c.sim->last_relax.updates);
    stop(&a);
    stop(&b);
    stop(&c);
    CFT_REQUIRE(t, load("small_stagnation", &s) == 0, "cannot load small_stagnation");
    CFT_REQUIRE(t, cf_workspace_bytes(&s, &wp) == CF_OK, "workspace");
    s.solver = CF_SOLVER_FLOW2;
    s.flow_m = 1;
    CFT_REQUIRE(t, cf_workspace_bytes(&s, &w2) == CF_OK, "workspace");
    CFT_CHECK(t, w2 == wp + 4 * 384, "flow2 workspace %zu, want paper's %zu + 4 * 384 (48 nodes)",
              w2, wp);
    CFT_REQUIRE(t, start(&a, &s) == 0, "init");
    CFT_CHECK(t, cf_run(a.sim) == CF_OK, "run failed");
    cf_result_get(a.sim, &res);
    CFT_CHECK(t, res.hash == 0x64ea3be28abc2626ull, "flow2, flow_m = 1: hash %016llx, paper's "
                                                     "64ea3be28abc2626",
              (unsigned long long)res.hash);
    stop(&a);
}

/* Whole small film: flow2:200 (about the evaluations of flow:100) breaks the paper's springs
 * at the paper's timesteps with max dx below 3e-5 (measured 9.6e-6; flow:100: 1.25e-4). */
static void test_flow2_golden_small(cft *t)
{
    cf_scene s;
    double dx;
    int64_t ep, ef;
    int same;
    CFT_REQUIRE(t, load("small_stagnation", &s) == 0, "cannot load");
    same = compare_runs_solver(t, "small_stagnation", CF_SOLVER_FLOW2, 200, &dx, &ep, &ef);
    if (verbose(t))
        printf("    small_stagnation flow2:200: history %s, dx %.3e, evaluations %lld vs %lld\n",
               same ? "same" : "DIFFERS", dx, (long long)ef, (long long)ep);
    CFT_CHECK(t, same, "flow2:200: break history differs from the paper scheme's");
    CFT_CHECK(t, dx < 3e-5, "flow2:200: endpoint dx %.3e above 3e-5", dx);
    CFT_CHECK(t, ef * 50 < ep, "flow2:200: %lld evaluations, paper %lld: not 50x fewer",
              (long long)ef, (long long)ep);
}

/* ---- fire and cg (relax_fire.c, relax_cg.c): criterion force only ---------------------- */

/* Timestep 1 of the default scene under criterion force (the setup of the LAMMPS references):
 * relaxed with `solver`, into *x, *y (caller frees); returns the evaluations, -1 on failure. */
static int64_t equilibrium(cf_solver solver, int flow_m, double ftol, double **x, double **y,
                           double *fmax)
{
    cf_scene s;
    run r;
    int64_t evals = -1;
    cf_scene_default(&s);
    s.criterion = CF_CRIT_FORCE;
    s.ftol = ftol;
    s.solver = solver;
    s.flow_m = flow_m;
    *x = *y = 0;
    if (start(&r, &s)) {
        stop(&r);
        return -1;
    }
    if (cf_step(r.sim) == CF_OK) {
        const size_t n = sizeof(double) * (size_t)r.sim->nodes;
        *x = malloc(n);
        *y = malloc(n);
        if (*x && *y) {
            memcpy(*x, r.sim->x, n);
            memcpy(*y, r.sim->y, n);
            evals = r.sim->last_relax.updates;
            *fmax = r.sim->fmax;
        }
    }
    stop(&r);
    return evals;
}

static double max_diff(int n, const double *x, const double *y, const double *u, const double *v)
{
    double m = 0.0;
    int i;
    for (i = 0; i < n; i++) {
        const double d = fmax(fabs(x[i] - u[i]), fabs(y[i] - v[i]));
        if (d > m) m = d;
    }
    return m;
}

/* fire and cg must reach the equilibrium that flow at its largest stable step reaches (which is
 * the paper scheme's: docs/performance.md), to 1e-9 at ftol 1e-11 (measured: 4.2e-10 and
 * 3.5e-10), in few evaluations (measured: 323 and 224; flow 4383). A FIRE without the velocity
 * mixing or the adaptive step, or a CG that lost its conjugacy (beta = 0: steepest descent with
 * a line search), needs far more, so the evaluation bounds catch those. */
static void check_equilibrium(cft *t, cf_solver solver, const char *name, int64_t max_evals)
{
    double *fx = 0, *fy = 0, *sx = 0, *sy = 0, f_flow = 0.0, f = 0.0, dx;
    const int nodes = 9 * 20; /* (H + 1) L of the default scene */
    const int64_t ef = equilibrium(CF_SOLVER_FLOW, 9999, 1e-11, &fx, &fy, &f_flow);
    const int64_t es = equilibrium(solver, 100, 1e-11, &sx, &sy, &f);
    if (ef < 0 || es < 0) {
        CFT_CHECK(t, 0, "%s: relaxation failed (flow %lld, %s %lld)", name, (long long)ef, name,
                  (long long)es);
    } else {
        dx = max_diff(nodes, sx, sy, fx, fy);
        if (verbose(t))
            printf("    %s: %lld evaluations (flow:9999 %lld), fmax %.2e, dx from flow %.3e\n",
                   name, (long long)es, (long long)ef, f, dx);
        CFT_CHECK(t, f < 1e-11, "%s: fmax %.3e not below ftol 1e-11", name, f);
        CFT_CHECK(t, dx < 1e-9, "%s: end point %.3e from flow's (want < 1e-9)", name, dx);
        CFT_CHECK(t, es <= max_evals, "%s: %lld evaluations, want <= %lld", name, (long long)es,
                  (long long)max_evals);
    }
    free(fx);
    free(fy);
    free(sx);
    free(sy);
}

static void test_fire_equilibrium(cft *t) { check_equilibrium(t, CF_SOLVER_FIRE, "fire", 450); }
static void test_cg_equilibrium(cft *t) { check_equilibrium(t, CF_SOLVER_CG, "cg", 320); }

/* Whole runs of golden/small_force: the same bits every time (pinned hashes, measured with gcc
 * -O2 and -O3 -march=native, clang: docs/performance.md), and breaks at the paper scheme's
 * timesteps, all adhesion springs. Which spring of a mirror pair breaks is not pinned to the
 * paper's: at T = 10 the two candidates' strains agree to ~1e-10 at equilibrium, and which one
 * leads at ftol 1e-7 depends on the path (docs/performance.md). */
static void check_small_force(cft *t, cf_solver solver, const char *name, uint64_t hash)
{
    static const int times[] = {9, 10, 11, 12, 13, 17, 24};
    cf_scene s;
    run r;
    cf_result res;
    int i, ok = 1;
    CFT_REQUIRE(t, load("small_force", &s) == 0, "cannot load small_force");
    s.solver = solver;
    CFT_REQUIRE(t, start(&r, &s) == 0, "init");
    CFT_CHECK(t, cf_run(r.sim) == CF_OK, "%s: run failed", name);
    cf_result_get(r.sim, &res);
    if (verbose(t)) printf("    %s: hash %016llx, %lld evaluations, %d breaks\n", name,
                           (unsigned long long)res.hash, (long long)res.updates, res.breaks);
    CFT_CHECK(t, res.hash == hash, "%s: hash %016llx, pinned %016llx", name,
              (unsigned long long)res.hash, (unsigned long long)hash);
    ok = r.sim->n_breaks == 7 && r.sim->T == 159;
    for (i = 0; ok && i < 7; i++)
        ok = r.sim->history[i].timestep == times[i] &&
             cf_spring_kind_of(r.sim, r.sim->history[i].spring) == CF_SPRING_ADHESION;
    CFT_CHECK(t, ok, "%s: %d breaks, %d timesteps: not the paper's 7 adhesion breaks at T = 9, "
                     "10, 11, 12, 13, 17, 24 in 159 timesteps", name, r.sim->n_breaks, r.sim->T);
    stop(&r);
}

static void test_fire_small_force(cft *t)
{
    check_small_force(t, CF_SOLVER_FIRE, "fire", 0x8ff482fd10d50162ull);
}

static void test_cg_small_force(cft *t)
{
    check_small_force(t, CF_SOLVER_CG, "cg", 0xc2d2afcd73eb5fd3ull);
}

/* What fire and cg cannot take is a range error on the other key (criterion, vth,
 * fixed_updates), so that a scene file may name the solver first; an evaluation cap and a NaN
 * are errors;
 * the workspace of paper and flow does not grow, fire's by 2 and cg's by 6 node arrays. */
static void test_fire_cg_rejects(cft *t)
{
    static const cf_solver solvers[] = {CF_SOLVER_FIRE, CF_SOLVER_CG};
    cf_scene s;
    const char *field, *why;
    char err[512];
    size_t paper, flow, bytes;
    int i;
    for (i = 0; i < 2; i++) {
        run r;
        cf_scene_default(&s);
        s.solver = solvers[i]; /* default criterion: stagnation */
        CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE &&
                         !strcmp(field, "criterion") && strstr(why, "solver fire or cg"),
                  "solver %d with stagnation accepted", (int)solvers[i]);
        s.criterion = CF_CRIT_FORCE;
        CFT_CHECK(t, cf_scene_validate(&s, 0, 0) == CF_OK, "solver %d, force rejected",
                  (int)solvers[i]);
        s.vth = 1e-4;
        CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE && !strcmp(field, "vth"),
                  "solver %d with slip accepted", (int)solvers[i]);
        s.vth = HUGE_VAL; /* no slip */
        s.fixed_updates = 5;
        CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE &&
                         !strcmp(field, "fixed_updates"),
                  "solver %d with fixed_updates accepted", (int)solvers[i]);
        s.fixed_updates = 0;
        s.max_updates = 20; /* far too few for an equilibrium */
        CFT_REQUIRE(t, start(&r, &s) == 0, "init");
        CFT_CHECK(t, cf_step(r.sim) == CF_ERR_UPDATE_LIMIT && r.sim->last_relax.updates == 20,
                  "solver %d: evaluation cap 20 not an update-limit error after 20",
                  (int)solvers[i]);
        stop(&r);
        s.max_updates = 1000000000;
        CFT_REQUIRE(t, start(&r, &s) == 0, "init");
        r.sim->x[s.L + 3] = strtod("nan", 0); /* white-box: a NaN position in row 1 */
        CFT_CHECK(t, cf_step(r.sim) == CF_ERR_NAN, "solver %d: NaN position not CF_ERR_NAN",
                  (int)solvers[i]);
        stop(&r);
    }
    cf_scene_default(&s);
    CFT_CHECK(t, scene_parse_text("solver = fire\n", "t.scene", &s, err, sizeof err) != 0 &&
                     strstr(err, "criterion") && strstr(err, "solver fire or cg"),
              "scene file with solver = fire, stagnation: '%s'", err);
    cf_scene_default(&s);
    CFT_CHECK(t, scene_parse_text("solver = cg\ncriterion = force\n", "t.scene", &s, err,
                                  sizeof err) == 0 && s.solver == CF_SOLVER_CG,
              "solver = cg, criterion = force: '%s'", err);
    cf_scene_default(&s);
    s.criterion = CF_CRIT_FORCE;
    CFT_REQUIRE(t, cf_workspace_bytes(&s, &paper) == CF_OK, "workspace");
    s.solver = CF_SOLVER_FLOW;
    CFT_REQUIRE(t, cf_workspace_bytes(&s, &flow) == CF_OK, "workspace");
    CFT_CHECK(t, flow == paper, "flow workspace %zu, paper %zu", flow, paper);
    s.solver = CF_SOLVER_FIRE; /* 9 * 20 nodes: 1440 bytes, a multiple of 16, per array */
    CFT_CHECK(t, cf_workspace_bytes(&s, &bytes) == CF_OK && bytes == paper + 2 * 1440,
              "fire workspace %zu, want paper's %zu + 2 * 1440", bytes, paper);
    s.solver = CF_SOLVER_CG;
    CFT_CHECK(t, cf_workspace_bytes(&s, &bytes) == CF_OK && bytes == paper + 6 * 1440,
              "cg workspace %zu, want paper's %zu + 6 * 1440", bytes, paper);
}

void suite_solvers(cft *t)
{
    cft_run(t, "solvers/flow_m1_is_paper_bit_for_bit", CFT_QUICK, test_m1_is_paper);
    cft_run(t, "solvers/flow_step_scaling", CFT_QUICK, test_step_scaling);
    cft_run(t, "solvers/flow_single_update_exact", CFT_FULL, test_single_update_exact);
    cft_run(t, "solvers/flow_rejects", CFT_QUICK, test_rejects);
    cft_run(t, "solvers/flow_golden_small_history", CFT_FULL, test_golden_small);
    cft_run(t, "solvers/flow_golden_quick_set_history", CFT_FULL, test_golden_quick_set);
    cft_run(t, "solvers/flow_force_criterion", CFT_FULL, test_force_criterion);
    cft_run(t, "solvers/flow_paper_L80_counts", CFT_FULL, test_paper_l80);
    cft_run(t, "solvers/flow2_second_order", CFT_QUICK, test_flow2_second_order);
    cft_run(t, "solvers/flow2_golden_small_history", CFT_FULL, test_flow2_golden_small);
    cft_run(t, "solvers/fire_cg_rejects", CFT_QUICK, test_fire_cg_rejects);
    cft_run(t, "solvers/fire_equilibrium", CFT_QUICK, test_fire_equilibrium);
    cft_run(t, "solvers/cg_equilibrium", CFT_QUICK, test_cg_equilibrium);
    cft_run(t, "solvers/fire_small_force", CFT_QUICK, test_fire_small_force);
    cft_run(t, "solvers/cg_small_force", CFT_QUICK, test_cg_small_force);
}
