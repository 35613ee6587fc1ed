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
#include "forces.h" /* white-box: the kernel */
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
             cfi_spring_kind_of(r.sim, r.sim->history[i].spring) == CF_SPRING_ADHESION;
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
                         !strcmp(field, "criterion") && strstr(why, "solver fire, cg or newton"),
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
                     strstr(err, "criterion") && strstr(err, "solver fire, cg or newton"),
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


/* ---- newton (relax_newton.c): projected-Hessian Newton, criterion force only ---------------- */

/* Timestep 1 of the default scene (L = 20, H = 8): newton reaches ftol, in few evaluations, and
 * ends where flow at its largest stable step ends (the paper scheme's end point to 2e-8,
 * docs/performance.md). At ftol 1e-11: within 1e-9 (measured 1.1e-10; fire 4.2e-10, cg 3.5e-10),
 * at most 40 evaluations (measured 24). At ftol 1e-7, where the soft modes are not converged and
 * the direction of approach shows: within 2e-6 of flow's end point (measured 8.7e-7; fire
 * 2.7e-6, cg 3.5e-6: newton's steps are backward-Euler steps of the paper's flow). A wrong
 * band index fails the distance and evaluation bounds; a Hessian without the projection does
 * not (at T = 1 every spring is stretched, where the clip does nothing): newton_small_force's
 * pinned hash catches that. */
static void test_newton_equilibrium(cft *t)
{
    static const double tols[] = {1e-11, 1e-7}, bounds[] = {1e-9, 2e-6};
    static const int64_t max_evals[] = {40, 30};
    const int nodes = 9 * 20;
    int k;
    for (k = 0; k < 2; k++) {
        double *fx = 0, *fy = 0, *nx = 0, *ny = 0, f_flow = 0.0, f = 1.0, dx;
        const int64_t ef = equilibrium(CF_SOLVER_FLOW, 9999, tols[k], &fx, &fy, &f_flow);
        const int64_t en = equilibrium(CF_SOLVER_NEWTON, 100, tols[k], &nx, &ny, &f);
        if (ef < 0 || en < 0) {
            CFT_CHECK(t, 0, "ftol %.0e: relaxation failed (flow %lld, newton %lld)", tols[k],
                      (long long)ef, (long long)en);
        } else {
            dx = max_diff(nodes, nx, ny, fx, fy);
            if (verbose(t))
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
 * gcc -O0, -O2, -O3 -march=native, clang -O2, aarch64 gcc: docs/performance.md) and at most
 * 2500 evaluations (measured 1767; fire 32992, cg 14197). With the shift floor MU_MIN at 5e-3 instead of 1e-2 the history differs at T = 24
 * (a near-tie: 41 for 36), so this test also guards the floor. */
static void test_newton_small_force(cft *t)
{
    static const int times[] = {9, 10, 11, 12, 13, 17, 24};
    static const int springs[] = {33, 44, 34, 43, 35, 42, 36}; /* the paper scheme's */
    cf_scene s;
    run r;
    cf_result res;
    cf_status st = CF_OK;
    int i, ok, below = 1;
    CFT_REQUIRE(t, load("small_force", &s) == 0, "cannot load small_force");
    s.solver = CF_SOLVER_NEWTON;
    CFT_REQUIRE(t, start(&r, &s) == 0, "init");
    while (st == CF_OK && !cf_done(r.sim)) {
        st = cf_step(r.sim);
        if (st == CF_OK && !(r.sim->fmax < s.ftol)) below = 0;
    }
    CFT_CHECK(t, st == CF_OK, "newton: run failed: %s", cf_status_name(st));
    CFT_CHECK(t, below, "newton: a relaxation returned CF_OK with fmax >= ftol");
    cf_result_get(r.sim, &res);
    if (verbose(t)) printf("    newton: hash %016llx, %lld evaluations, %d breaks\n",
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
    stop(&r);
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
    run r;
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
    CFT_REQUIRE(t, start(&r, &s) == 0, "init");
    st = cf_step(r.sim);
    CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT && r.sim->last_relax.updates == 5,
              "newton: evaluation cap 5 gave %s after %lld", cf_status_name(st),
              (long long)r.sim->last_relax.updates);
    stop(&r);
    s.max_updates = 1000000000;
    CFT_REQUIRE(t, start(&r, &s) == 0, "init");
    r.sim->x[s.L + 3] = strtod("nan", 0); /* white-box: a NaN position in row 1 */
    CFT_CHECK(t, cf_step(r.sim) == CF_ERR_NAN, "newton: NaN position not CF_ERR_NAN");
    stop(&r);
    CFT_REQUIRE(t, start(&r, &s) == 0, "init");
    r.sim->k[r.sim->n_horizontal + 2 * s.L + 5] = -1e13; /* white-box: vertical, row 2 to 3 */
    st = cf_step(r.sim);
    CFT_CHECK(t, st == CF_ERR_DIVERGED && r.sim->last_relax.updates == 0,
              "newton, k = -1e13: %s after %lld evaluations, want diverged after 0",
              cf_status_name(st), (long long)r.sim->last_relax.updates);
    stop(&r);
    s.max_updates = 2000;
    CFT_REQUIRE(t, start(&r, &s) == 0, "init");
    r.sim->k[r.sim->n_horizontal + 2 * s.L + 5] = -1.0;
    st = cf_step(r.sim);
    CFT_CHECK(t, st != CF_OK && st != CF_ERR_DONE, "newton, k = -1: %s, want an error",
              cf_status_name(st));
    stop(&r);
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
    run a, b;
    double dx;
    cf_scene_default(&s);
    s.L = 4;
    s.H = 6;
    s.criterion = CF_CRIT_FORCE;
    s.ftol = 1e-11;
    s.solver = CF_SOLVER_FLOW;
    s.flow_m = 9999;
    CFT_REQUIRE(t, start(&a, &s) == 0, "init");
    s.solver = CF_SOLVER_NEWTON;
    CFT_REQUIRE(t, start(&b, &s) == 0, "init");
    CFT_REQUIRE(t, cf_step(a.sim) == CF_OK && cf_step(b.sim) == CF_OK, "step failed");
    dx = max_dx(a.sim, b.sim);
    if (verbose(t))
        printf("    L4 H6: newton %lld evaluations, flow:9999 %lld, dx %.3e\n",
               (long long)b.sim->last_relax.updates, (long long)a.sim->last_relax.updates, dx);
    CFT_CHECK(t, b.sim->fmax < 1e-11 && dx < 1e-9 && b.sim->last_relax.updates <= 40,
              "L4 H6: fmax %.2e, dx %.3e from flow, %lld evaluations (want < 1e-11, < 1e-9, <= 40)",
              b.sim->fmax, dx, (long long)b.sim->last_relax.updates);
    stop(&a);
    stop(&b);
}

/* An ftol below what rounding lets the forces reach (T = 1 of the default scene stalls at
 * fmax 2.6e-15): every step is rejected, mu grows past MU_MAX and newton must stop at once with
 * CF_ERR_DIVERGED (it ran on to max_updates with mu = inf before), reporting the max force of
 * the positions it restored, not of the rejected trial. */
static void test_newton_stall(cft *t)
{
    cf_scene s;
    run r;
    cf_status st;
    double f_restored;
    cf_scene_default(&s);
    s.solver = CF_SOLVER_NEWTON;
    s.criterion = CF_CRIT_FORCE;
    s.ftol = 1e-15;
    s.max_updates = 100000;
    CFT_REQUIRE(t, start(&r, &s) == 0, "init");
    st = cf_step(r.sim);
    f_restored = sqrt(cfi_forces(r.sim)); /* the forces at the positions it left */
    if (verbose(t))
        printf("    ftol 1e-15: %s after %lld evaluations, fmax %.3e (restored point %.3e)\n",
               cf_status_name(st), (long long)r.sim->last_relax.updates, r.sim->fmax, f_restored);
    CFT_CHECK(t, st == CF_ERR_DIVERGED, "ftol 1e-15: %s, want CF_ERR_DIVERGED", cf_status_name(st));
    CFT_CHECK(t, r.sim->last_relax.updates < 1000, "ftol 1e-15: %lld evaluations before giving up",
              (long long)r.sim->last_relax.updates);
    CFT_CHECK(t, r.sim->fmax == f_restored, "reported fmax %.17g, at the positions %.17g",
              r.sim->fmax, f_restored);
    stop(&r);
}

/* Whole run of the L = 20, H = 8 golden film under criterion force at dt = 0.2 (bench-solvers'
 * L20H8_force): the paper scheme's 14 breaks, spring for spring (taken from a paper-scheme run,
 * 10 s; fire differs from T = 12, CG keeps them; docs/performance.md), in at most 30000
 * evaluations (measured 24754; paper 29647817). */
static void test_newton_l20h8_force(cft *t)
{
    static const int times[] = {11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 25, 32};
    static const int springs[] = {152, 171, 2, 4, 6, 170, 169, 168, 167, 166, 12, 25, 159, 153};
    cf_scene s;
    run r;
    int i, ok;
    CFT_REQUIRE(t, load("l20h8_dried", &s) == 0, "cannot load l20h8_dried");
    s.criterion = CF_CRIT_FORCE;
    s.dt = 0.2;
    s.solver = CF_SOLVER_NEWTON;
    CFT_REQUIRE(t, start(&r, &s) == 0, "init");
    CFT_CHECK(t, cf_run(r.sim) == CF_OK, "newton: run failed");
    if (verbose(t))
        printf("    L20H8 force newton: %lld evaluations, %d breaks, %d timesteps\n",
               (long long)r.sim->updates, r.sim->n_breaks, r.sim->T);
    ok = r.sim->n_breaks == 14 && r.sim->T == 164;
    for (i = 0; ok && i < 14; i++)
        ok = r.sim->history[i].timestep == times[i] && r.sim->history[i].spring == springs[i];
    CFT_CHECK(t, ok, "newton: %d breaks in %d timesteps, not the paper scheme's 14 in 164",
              r.sim->n_breaks, r.sim->T);
    CFT_CHECK(t, r.sim->updates <= 30000, "newton: %lld evaluations, want <= 30000",
              (long long)r.sim->updates);
    stop(&r);
}

/* Energy and max node force (rows 1..H) recomputed here from the positions, spring by spring. */
static double energy_from_positions(const cf_sim *sim)
{
    double e = 0.0;
    int s, a, b;
    for (s = 0; s < sim->springs; s++) {
        double d;
        cfi_spring_nodes(sim, s, &a, &b);
        d = hypot(sim->x[b] - sim->x[a], sim->y[b] - sim->y[a]) - sim->l0[s];
        e += 0.5 * sim->k[s] * d * d;
    }
    return e;
}

static double fmax_from_positions(const cf_sim *sim)
{
    double gx[64] = {0.0}, gy[64] = {0.0}, m = 0.0;
    int s, a, b, n;
    if (sim->nodes > 64) return HUGE_VAL; /* small films only */
    for (s = 0; s < sim->springs; s++) {
        double dx, dy, len, c;
        cfi_spring_nodes(sim, s, &a, &b);
        dx = sim->x[b] - sim->x[a];
        dy = sim->y[b] - sim->y[a];
        len = hypot(dx, dy);
        c = sim->k[s] * (len - sim->l0[s]) / len;
        gx[a] += c * dx;
        gy[a] += c * dy;
        gx[b] -= c * dx;
        gy[b] -= c * dy;
    }
    for (n = sim->L; n < sim->nodes; n++) m = fmax(m, hypot(gx[n], gy[n]));
    return m;
}

/* Largest coordinate difference between two sets of positions over nodes [from, to). One loop
 * with a single accumulator: gcc 12's aarch64 vectoriser crashes (vect_transform_reduction) on
 * a loop that feeds two fmax reductions chosen by a condition. */
static double max_distance(const double *ax, const double *ay, const double *bx, const double *by,
                           int from, int to)
{
    double m = 0.0;
    int i;
    for (i = from; i < to; i++) m = fmax(m, fmax(fabs(ax[i] - bx[i]), fabs(ay[i] - by[i])));
    return m;
}

/* newton's rejected step (rho <= 0: back to the point before the step, mu <- mu nu, nu <- 2 nu).
 * Why a special state: K+ is the exact Hessian for stretched springs and stiffer than it for
 * compressed ones, so over a step of at most DMAX = 0.1 on springs about 1 long the model
 * errs only at third order: no golden or measured run and no film with displaced (up to 5
 * spacings), compressed or stretched nodes rejects a step. A spring much shorter than a step
 * does: near its natural length it has no transverse stiffness in K+, but moved across by h >>
 * its length it costs k h^2 / 2. The state: a film drying at the edge of the range (b = 7.6793,
 * r = 3: b / ln r = 6.99; the top layer dries to 0.0095 at T = 1), L = 12, H = 2, breaks until
 * stable, the sixth relaxation of T = 1 (after top-row springs 13, 19, 15, 16, 17 broke; a
 * cf_step run breaks the same): the top row is in pieces with springs 0.01 long, and newton
 * rejects 2 steps, at evaluations 15 and 17 (counted with an instrumented copy of
 * relax_newton.c: spring 20, 0.0092 long, grew to 0.051, the energy rose by 6.3e-4 where the
 * model predicted a fall of 1.9e-4).
 * Checked from outside: the relaxation from that state is redone with every cap c = 1..N (N the
 * evaluations of the full relaxation), which stops after exactly c evaluations, at the positions
 * the solver holds then (a rejected trial stops with them already restored). A rejected trial
 * and the evaluation that restores the forces leave the positions of evaluation c - 1 bit for
 * bit, so each rejection shows as two caps in a row with the same positions: runs of equal
 * positions of even length, both evaluations counted (the header), at least one run, and the
 * restoring evaluation reproduces the force bits of the point it returned to. Cap N - 1:
 * CF_ERR_UPDATE_LIMIT; cap N: CF_OK below ftol (recomputed from the positions), the full run's
 * end bit for bit. End point: flow:9999 from the same state ends at the same energy (relative
 * 1e-8, measured 2.6e-9), row 1 within 5e-5 of it (measured 1.3e-5) and the top row within
 * 3e-2 (measured 1.5e-2): its pieces hang from row 1 on springs at their natural lengths and
 * swing freely (nodes 29 and 30 on one spring each, 31-32 a four-bar linkage), so where they
 * stop depends on the path (spec section 8). Measured on mutants: a newton that accepts every
 * step (no run), does not count the restoring evaluation, restores one ulp off, or does not
 * raise mu (stuck: CF_ERR_UPDATE_LIMIT) fails here. */
static void test_newton_rejected_step(cft *t)
{
    static const int first_breaks[] = {13, 19, 15, 16, 17};
    cf_scene s;
    run r, w;
    cf_sim *sim;
    double *p = 0, *fl = 0, *sx, *sy, e_newton, e_flow, dx_row1 = 0.0, dx_top = 0.0;
    int i, sat, nodes, stall = 0, rejections = 0, bad_runs = 0, restore_bits = 1, caps_ok = 1;
    int64_t c, n_full;
    cf_status st;
    cf_scene_default(&s);
    s.L = 12;
    s.H = 2;
    s.b = 7.6793;
    s.r = 3.0;
    s.criterion = CF_CRIT_FORCE;
    s.breaks = CF_BREAK_UNTIL_STABLE;
    s.solver = CF_SOLVER_NEWTON;
    s.max_updates = 20000; /* T = 1 needs at most 1023 a relaxation: a stuck solver fails fast */
    CFT_REQUIRE(t, cf_scene_validate(&s, 0, 0) == CF_OK, "scene rejected");
    /* what a real run breaks at T = 1 (the state below is one cf_step passes through) */
    CFT_REQUIRE(t, start(&w, &s) == 0, "init");
    CFT_CHECK(t, cf_step(w.sim) == CF_OK && w.sim->n_breaks > 5, "T = 1: %d breaks",
              w.sim->n_breaks);
    for (i = 0; i < 5 && i < w.sim->n_breaks; i++)
        CFT_CHECK(t, w.sim->history[i].spring == first_breaks[i] && w.sim->history[i].timestep == 1,
                  "cf_step: break %d is spring %d at T = %d, want %d at 1", i,
                  w.sim->history[i].spring, w.sim->history[i].timestep, first_breaks[i]);
    stop(&w);
    /* white-box: T = 1 by hand as cf_step does it (dry, relax, break, relax, ...) up to the
     * sixth relaxation */
    CFT_REQUIRE(t, start(&r, &s) == 0, "init");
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
    CFT_CHECK(t, st == CF_OK && fmax_from_positions(sim) < s.ftol && sim->fmax < s.ftol,
              "newton: %s, fmax %.3e (from positions %.3e), ftol %.0e", cf_status_name(st),
              sim->fmax, fmax_from_positions(sim), s.ftol);
    if (st != CF_OK || n_full < 1 || n_full > 1000) {
        CFT_CHECK(t, 0, "newton: %lld evaluations", (long long)n_full);
        free(sx);
        stop(&r);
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
        stop(&r);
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
    CFT_CHECK(t, sim->fmax < s.ftol && fmax_from_positions(sim) < s.ftol,
              "newton, cap N: fmax %.3e (from positions %.3e)", sim->fmax,
              fmax_from_positions(sim));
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
            if (verbose(t))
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
    e_newton = energy_from_positions(sim);
    memcpy(sim->x, sx, sizeof(double) * (size_t)nodes);
    memcpy(sim->y, sy, sizeof(double) * (size_t)nodes);
    sim->sc.solver = CF_SOLVER_FLOW;
    sim->sc.flow_m = 9999;
    sim->sc.max_updates = 1000000; /* needs 10859 */
    st = cfi_relax(sim);
    CFT_CHECK(t, st == CF_OK, "flow:9999: %s", cf_status_name(st));
    e_flow = energy_from_positions(sim);
    {
        const double *nx = p + 2 * (size_t)nodes * (size_t)n_full, *ny = nx + nodes;
        dx_row1 = max_distance(nx, ny, sim->x, sim->y, sim->L, 2 * sim->L);
        dx_top = max_distance(nx, ny, sim->x, sim->y, 2 * sim->L, nodes);
    }
    if (verbose(t))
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
    stop(&r);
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
    cft_run(t, "solvers/newton_equilibrium", CFT_QUICK, test_newton_equilibrium);
    cft_run(t, "solvers/newton_small_force", CFT_QUICK, test_newton_small_force);
    cft_run(t, "solvers/newton_rejects", CFT_QUICK, test_newton_rejects);
    cft_run(t, "solvers/newton_tall_film", CFT_QUICK, test_newton_tall_film);
    cft_run(t, "solvers/newton_rejected_step", CFT_QUICK, test_newton_rejected_step);
    cft_run(t, "solvers/newton_stall", CFT_QUICK, test_newton_stall);
    cft_run(t, "solvers/newton_l20h8_force_history", CFT_FULL, test_newton_l20h8_force);
}
