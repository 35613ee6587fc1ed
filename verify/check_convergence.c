/* check_convergence.c - suite "convergence": the termination rules of cfi_relax
 * (docs/model.md, Relaxation), instrumented: where a relaxation stops, that it stops at the
 * first update where its rule holds and not before, that the update cap is an error, and that
 * an unstable step is reported as divergence. The paper's two criteria at ftol = 1e-7, and the
 * two readings that change the stop (docs/model.md, open choices 30 and 31): criterion =
 * stagnation_rel (the change of fmax relative to fmax) and fixed_updates = N (exactly N updates,
 * the criterion ignored). White box, through sim.h.
 *
 * Every relaxation of the paper's criteria starts from the state after drying step 1: the top
 * row's horizontal springs at d_1, every other spring at natural length 1, the undeformed unit
 * lattice. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "forces.h" /* white-box: the kernel, and sim.h */
#include "runner.h"
#include "util.h"

#define FTOL 1e-7

/* A sim after drying step 1, set by hand: top-row horizontal springs at d_1. */
static double g_top = 0.0; /* natural length of the top row; 0 means d_1 */

static cf_sim *make_dried1_solver(cft_sim *sb, int L, int H, double dt, cf_criterion crit,
                                  int64_t max_updates, cf_solver solver, int flow_m)
{
    cf_scene s;
    cft_film_scene(&s, L, H);
    s.solver = solver;
    s.flow_m = flow_m;
    s.ftol = FTOL;
    s.criterion = crit;
    s.max_updates = max_updates;
    if (!cft_sim_open(sb, &s)) return 0;
    /* dt in the private copy: the white-box divergence checks use steps that
     * cf_scene_validate refuses (dt^2 * 8 >= 2) */
    sb->sim->sc.dt = dt;
    cft_dry_top_row(sb->sim, g_top > 0.0 ? g_top : cf_dry_length(s.b, s.r, 1));
    return sb->sim;
}

static cf_sim *make_dried1(cft_sim *sb, int L, int H, double dt, cf_criterion crit,
                           int64_t max_updates)
{
    return make_dried1_solver(sb, L, H, dt, crit, max_updates, CF_SOLVER_PAPER, 1);
}

/* Replay of a relaxation from the initial state of `sim` (which must not have moved yet):
 * forces by cfi_forces on a clone, the update x += F dt^2 applied here by hand, and the stopping
 * rule of each criterion evaluated here, the k-th fmax being the max force after k updates.
 * Checks that the rule does not hold for k < n and holds at k = n, and that the replayed
 * positions after n updates are those cfi_relax left in `done` (bit for bit). */
static void replay(cft *t, const char *what, const cf_sim *done, int64_t n)
{
    cft_sim sb;
    cf_sim *c = make_dried1(&sb, done->L, done->H, done->sc.dt, done->sc.criterion,
                            done->sc.max_updates);
    const double dt2 = done->sc.dt * done->sc.dt, tol = done->sc.ftol;
    const int stag = done->sc.criterion == CF_CRIT_STAGNATION;
    double f, prev = 0.0;
    int64_t k;
    int bad = 0, i;
    CFT_REQUIRE(t, c, "cf_init");
    for (k = 0;; k++) {
        int stop;
        f = sqrt(cfi_forces(c));
        stop = f < tol || (stag && k > 0 && fabs(f - prev) < tol);
        if (k < n && stop) {
            if (bad++ < 5)
                cft_fail(t, __FILE__, __LINE__, "%s: the criterion already held after %lld "
                         "updates (fmax %.17g, previous %.17g), cfi_relax went on to %lld", what,
                         (long long)k, f, prev, (long long)n);
        }
        if (k == n) {
            CFT_CHECK(t, stop, "%s: the criterion does not hold where cfi_relax stopped (%lld "
                      "updates): fmax %.17g, previous %.17g", what, (long long)n, f, prev);
            break;
        }
        for (i = c->L; i < c->nodes; i++) {
            c->x[i] += c->fx[i] * dt2;
            c->y[i] += c->fy[i] * dt2;
        }
        prev = f;
    }
    CFT_CHECK(t, cft_same_bits(done->last_relax.fmax_last, f), "%s: fmax_last %.17g, replay %.17g",
              what, done->last_relax.fmax_last, f);
    if (n > 0)
        CFT_CHECK(t, cft_same_bits(done->last_relax.fmax_prev, prev), "%s: fmax_prev %.17g, replay "
                  "%.17g", what, done->last_relax.fmax_prev, prev);
    for (i = 0; i < c->nodes; i++)
        if (!cft_same_bits(c->x[i], done->x[i]) || !cft_same_bits(c->y[i], done->y[i])) {
            cft_fail(t, __FILE__, __LINE__, "%s: replayed node %d at (%.17g, %.17g), cfi_relax "
                     "left (%.17g, %.17g)", what, i, c->x[i], c->y[i], done->x[i], done->y[i]);
            break;
        }
    cft_sim_close(&sb);
}

/* Relax once with the real cap and record n; relax again from the same state with cap n - 1,
 * which must be CF_ERR_UPDATE_LIMIT after exactly n - 1 updates (so the first run did not stop
 * early by some other path), and with cap n, which must be CF_OK; then replay the loop. */
static void check_stop(cft *t, int L, int H, double dt, cf_criterion crit, int64_t *n_out,
                       double *f_out)
{
    cft_sim a, b;
    cf_sim *s1 = make_dried1(&a, L, H, dt, crit, 20000000), *s2; /* 20x the most needed */
    char what[96];
    cf_status st;
    int64_t n;
    double fmax;
    sprintf(what, "L%d H%d dt %g %s", L, H, dt, crit == CF_CRIT_FORCE ? "force" : "stagnation");
    *n_out = 0;
    *f_out = 0.0;
    CFT_REQUIRE(t, s1, "cf_init");
    st = cfi_relax(s1);
    n = s1->last_relax.updates;
    CFT_REQUIRE(t, st == CF_OK, "%s: cfi_relax returned %s", what, cf_status_name(st));
    CFT_REQUIRE(t, n >= 1, "%s: stopped after %lld updates: nothing to instrument", what,
                (long long)n);
    CFT_CHECK(t, s1->updates == n, "%s: sim->updates %lld, last_relax.updates %lld", what,
              (long long)s1->updates, (long long)n);
    CFT_CHECK(t, cft_same_bits(s1->fmax, s1->last_relax.fmax_last), "%s: sim->fmax != fmax_last",
              what);

    /* the max force recomputed from the positions, not from the core's arrays */
    fmax = cft_max_force_from_positions(s1);
    *n_out = n;
    *f_out = fmax;
    if (crit == CF_CRIT_FORCE) {
        CFT_CHECK(t, fmax < FTOL, "%s: max force from positions %.17g >= ftol", what, fmax);
        CFT_CHECK(t, s1->last_relax.fmax_prev >= FTOL, "%s: the force was already below ftol one "
                  "update earlier (%.17g)", what, s1->last_relax.fmax_prev);
    } else {
        CFT_CHECK(t, fabs(s1->last_relax.fmax_last - s1->last_relax.fmax_prev) < FTOL,
                  "%s: |fmax_last - fmax_prev| = %.3g >= ftol", what,
                  fabs(s1->last_relax.fmax_last - s1->last_relax.fmax_prev));
        CFT_CHECK(t, fabs(fmax - s1->last_relax.fmax_last) < 1e-15, "%s: max force from "
                  "positions %.17g, core %.17g", what, fmax, s1->last_relax.fmax_last);
    }

    s2 = make_dried1(&b, L, H, dt, crit, n > 1 ? n - 1 : 1);
    CFT_REQUIRE(t, s2, "cf_init");
    s2->sc.max_updates = n - 1; /* 0 is below the scene's range: set it in the private copy */
    st = cfi_relax(s2);
    CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT, "%s: with cap n - 1 = %lld cfi_relax returned %s", what,
              (long long)(n - 1), cf_status_name(st));
    CFT_CHECK(t, s2->last_relax.updates == n - 1, "%s: with cap n - 1 it applied %lld updates",
              what, (long long)s2->last_relax.updates);
    cft_sim_close(&b);
    s2 = make_dried1(&b, L, H, dt, crit, n);
    CFT_REQUIRE(t, s2, "cf_init");
    st = cfi_relax(s2);
    CFT_CHECK(t, st == CF_OK && s2->last_relax.updates == n, "%s: with cap n = %lld cfi_relax "
              "returned %s after %lld updates", what, (long long)n, cf_status_name(st),
              (long long)s2->last_relax.updates);
    cft_sim_close(&b);

    replay(t, what, s1, n);
    cft_sim_close(&a);
}

static void test_force_criterion_large_step(cft *t)
{
    int64_t n;
    double f;
    check_stop(t, 4, 2, 0.3, CF_CRIT_FORCE, &n, &f);
    if (t->verbose) printf("    force, L4 H2, dt 0.3: %lld updates, max force %.3g\n",
                           (long long)n, f);
    check_stop(t, 6, 3, 0.3, CF_CRIT_FORCE, &n, &f);
    if (t->verbose) printf("    force, L6 H3, dt 0.3: %lld updates, max force %.3g\n",
                           (long long)n, f);
}

static void test_force_criterion_paper_dt(cft *t)
{
    int64_t n;
    double f;
    check_stop(t, 3, 2, 0.005, CF_CRIT_FORCE, &n, &f);
    if (t->verbose) printf("    force, L3 H2, dt 0.005: %lld updates, max force %.3g\n",
                           (long long)n, f);
}

static void test_stagnation_criterion(cft *t)
{
    int64_t n;
    double f;
    check_stop(t, 4, 2, 0.005, CF_CRIT_STAGNATION, &n, &f);
    if (t->verbose) printf("    stagnation, L4 H2, dt 0.005: %lld updates, max force left %.3g\n",
                           (long long)n, f);
}

/* Late in a run the stagnation rule may stop after a single update (docs/model.md, Relaxation):
 * a nearly relaxed state (top row at 1 - 1e-4, fmax 1e-4) changes fmax by ~1e-9 per update at
 * dt = 0.005. The rule must be tested at k = 1 already, and the cap-(n-1) rerun is cap 0. */
static void test_stagnation_one_update(cft *t)
{
    int64_t n;
    double f;
    g_top = 1.0 - 1e-4;
    check_stop(t, 4, 2, 0.005, CF_CRIT_STAGNATION, &n, &f);
    g_top = 0.0;
    CFT_CHECK(t, n == 1, "stagnation from fmax 1e-4 stopped after %lld updates, want 1",
              (long long)n);
}

static void test_stagnation_criterion_wider(cft *t)
{
    int64_t n;
    double f;
    check_stop(t, 8, 4, 0.005, CF_CRIT_STAGNATION, &n, &f);
    if (t->verbose) printf("    stagnation, L8 H4, dt 0.005: %lld updates, max force left %.3g\n",
                           (long long)n, f);
}

/* The cap is an error at every level: cfi_relax, cf_step and cf_run all return
 * CF_ERR_UPDATE_LIMIT, never CF_OK, and the state is not reported as a finished run. */
static void test_update_cap_is_error(cft *t)
{
    static const cf_criterion crits[] = {CF_CRIT_FORCE, CF_CRIT_STAGNATION};
    size_t c;
    for (c = 0; c < 2; c++) {
        cft_sim sb;
        cf_scene s;
        size_t n;
        cf_sim *sim = make_dried1(&sb, 20, 8, 0.005, crits[c], 10);
        cf_status st;
        CFT_REQUIRE(t, sim, "cf_init");
        st = cfi_relax(sim);
        CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT, "cfi_relax with cap 10: %s", cf_status_name(st));
        CFT_CHECK(t, sim->last_relax.updates == 10, "applied %lld updates",
                  (long long)sim->last_relax.updates);
        cft_sim_close(&sb);

        /* through the public API: a whole timestep and a whole run */
        cf_scene_default(&s);
        s.criterion = crits[c];
        s.max_updates = 10;
        CFT_REQUIRE(t, cf_workspace_bytes(&s, &n) == CF_OK, "workspace");
        sb.mem = malloc(n);
        CFT_REQUIRE(t, sb.mem && cf_init(&s, sb.mem, n, &sim) == CF_OK, "cf_init");
        st = cf_step(sim);
        CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT, "cf_step with cap 10 returned %s",
                  cf_status_name(st));
        CFT_CHECK(t, !cf_done(sim), "a capped timestep marked the run done");
        CFT_REQUIRE(t, cf_init(&s, sb.mem, n, &sim) == CF_OK, "cf_init");
        st = cf_run(sim);
        CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT, "cf_run with cap 10 returned %s",
                  cf_status_name(st));
        cft_sim_close(&sb);
    }
}

/* The bound with slip at its edge (scene.c, stiffness_bound): on a sliding substrate node the
 * vertical hold adds 2 + slip_ky, the substrate springs 4 substrate_k more; dt^2 bound < 2 is
 * stable. At slip_ky 10 the bound is 12 (either slip site), with substrate_k 1 it is 16 (both
 * over the plain 8); at slip_ky 6.5 it is 8.5, just over; at slip_ky 3 the hold's 5 is under
 * the plain 8, which stays the bound:
 * dt 1% under sqrt(2 / bound) is accepted, 1% over is refused on dt. */
static void test_slip_bound_edge(cft *t)
{
    static const struct { cf_slip_site site; double slip_ky, substrate_k, bound; } cases[] = {
        {CF_SLIP_BOTTOM, 10.0, 0.0, 12.0}, {CF_SLIP_SUBSTRATE, 10.0, 0.0, 12.0},
        {CF_SLIP_SUBSTRATE, 10.0, 1.0, 16.0}, {CF_SLIP_BOTTOM, 3.0, 0.0, 8.0},
        {CF_SLIP_SUBSTRATE, 3.0, 0.0, 8.0}, {CF_SLIP_BOTTOM, 6.5, 0.0, 8.5}};
    size_t i;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const double edge = sqrt(2.0 / cases[i].bound);
        const char *field = 0, *why = 0;
        cf_scene s;
        cf_scene_default(&s);
        s.vth = 1e-4;
        s.slip_ky = cases[i].slip_ky;
        s.slip_site = cases[i].site;
        s.substrate_k = cases[i].substrate_k;
        s.dt = 0.99 * edge;
        CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_OK,
                  "bound %g: dt %.6g refused on %s", cases[i].bound, s.dt, field ? field : "?");
        s.dt = 1.01 * edge;
        field = 0;
        CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE && field &&
                         !strcmp(field, "dt"),
                  "bound %g: dt %.6g accepted (or not blamed on dt)", cases[i].bound, s.dt);
    }
}

/* The public API refuses a step at or above the stability bound: dt^2 * 8 >= 2, i.e. dt >= 0.5
 * without slip (the Hessian of the energy is at most 8 for unit springs), and
 * dt^2 (2 + slip_ky) >= 2 with slip. That is what keeps the failure below out of any run. */
static void test_unstable_dt_refused(cft *t)
{
    static const double bad[] = {0.5, 0.75, 1.0, 3.0, 10.0};
    static const double good[] = {0.005, 0.3, 0.45, 0.49};
    size_t i;
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        cf_scene s;
        const char *field = 0, *why = 0;
        size_t n;
        cf_scene_default(&s);
        s.dt = bad[i];
        CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE && field &&
                     !strcmp(field, "dt"), "dt = %g accepted (or not blamed on dt)", bad[i]);
        CFT_CHECK(t, cf_workspace_bytes(&s, &n) == CF_ERR_RANGE, "dt = %g: workspace size given",
                  bad[i]);
    }
    for (i = 0; i < sizeof good / sizeof good[0]; i++) {
        cf_scene s;
        cf_scene_default(&s);
        s.dt = good[i];
        CFT_CHECK(t, cf_scene_validate(&s, 0, 0) == CF_OK, "dt = %g refused", good[i]);
    }
    /* with slip the vertical hold adds slip_ky to the bound: at dt = 0.005, ky < 79998 */
    {
        cf_scene s;
        cf_scene_default(&s);
        s.vth = 1e-4;
        s.slip_ky = 7e4;
        CFT_CHECK(t, cf_scene_validate(&s, 0, 0) == CF_OK, "slip_ky 7e4 at dt 0.005 refused");
        s.slip_ky = 1e5;
        CFT_CHECK(t, cf_scene_validate(&s, 0, 0) == CF_ERR_RANGE, "slip_ky 1e5 at dt 0.005 "
                  "(dt^2 (2 + ky) = 2.5) accepted");
    }
}

/* Behind the validation the relaxation must still report an unstable step as divergence:
 * forced into the private copy, dt = 1 and 3 (dt^2 = 1 > 2 / lambda_max, lambda_max about 4
 * here) must end in CF_ERR_DIVERGED at the first update whose max force exceeds
 * CF_FORCE_LIMIT, never in CF_OK. */
static void check_diverges(cft *t, double dt)
{
    cft_sim sb;
    cf_sim *sim = make_dried1(&sb, 20, 8, dt, CF_CRIT_FORCE, 1000000);
    cf_status st;
    CFT_REQUIRE(t, sim, "cf_init");
    st = cfi_relax(sim);
    CFT_CHECK(t, st == CF_ERR_DIVERGED, "dt %g: cfi_relax returned %s after %lld updates (fmax "
              "%.17g, one update earlier %.17g)", dt, cf_status_name(st),
              (long long)sim->last_relax.updates, sim->last_relax.fmax_last,
              sim->last_relax.fmax_prev);
    /* a smooth blow-up crosses the limit before anything overflows: stop at the first update
     * beyond it */
    CFT_CHECK(t, sim->last_relax.fmax_last > CF_FORCE_LIMIT &&
                 sim->last_relax.fmax_prev <= CF_FORCE_LIMIT, "dt %g: stopped at fmax %g (one "
              "update before: %g), not where it first crossed %g", dt, sim->last_relax.fmax_last,
              sim->last_relax.fmax_prev, CF_FORCE_LIMIT);
    if (t->verbose)
        printf("    dt %g: cfi_relax %s after %lld updates (fmax %.3g, before %.3g)\n", dt,
               cf_status_name(st), (long long)sim->last_relax.updates,
               sim->last_relax.fmax_last, sim->last_relax.fmax_prev);
    cft_sim_close(&sb);
}

static void test_divergence(cft *t)
{
    check_diverges(t, 1.0);
    check_diverges(t, 3.0);
}

/* Just past the limit (dt = 0.75, dt^2 = 0.5625 > 2/4, forced into the private copy) the
 * lattice does not blow up: the unstable mode saturates in a bounded, large oscillation (fmax
 * about 1.5). With a cap that must end in an error, never in CF_OK. */
static void test_unstable_capped(cft *t)
{
    cft_sim sb;
    cf_sim *sim = make_dried1(&sb, 20, 8, 0.75, CF_CRIT_FORCE, 20000);
    cf_status st;
    CFT_REQUIRE(t, sim, "cf_init");
    st = cfi_relax(sim);
    CFT_CHECK(t, st != CF_OK, "dt 0.75: cfi_relax returned ok after %lld updates with fmax %g",
              (long long)sim->last_relax.updates, sim->last_relax.fmax_last);
    if (t->verbose) printf("    dt 0.75, force, cap 20000: %s, fmax %.3g\n", cf_status_name(st),
                           sim->last_relax.fmax_last);
    cft_sim_close(&sb);
}

/* A slipping substrate with a vertical hold beyond the bound (ky = 1e5 at dt = 0.005, forced
 * into the private copy) diverges: the bound the validation uses is a real one. */
static void test_slip_stiffness_diverges(cft *t)
{
    cf_scene s;
    size_t n;
    void *mem;
    cf_sim *sim;
    cf_status st;
    cf_scene_default(&s);
    s.vth = 1e-4;
    s.slip_ky = 7e4;
    CFT_REQUIRE(t, cf_workspace_bytes(&s, &n) == CF_OK, "workspace");
    mem = malloc(n);
    CFT_REQUIRE(t, mem && cf_init(&s, mem, n, &sim) == CF_OK, "cf_init");
    sim->sc.slip_ky = 1e5;
    sim->sc.max_updates = 1000000;
    st = cf_step(sim);
    CFT_CHECK(t, st == CF_ERR_DIVERGED || st == CF_ERR_NAN, "slip_ky 1e5, dt 0.005: cf_step "
              "returned %s", cf_status_name(st));
    free(mem);
}

/* Just below the limit the same lattice converges: the divergence above is the step's doing. */
static void test_stable_below_limit(cft *t)
{
    cft_sim sb;
    cf_sim *sim = make_dried1(&sb, 20, 8, 0.49, CF_CRIT_FORCE, 1000000);
    cf_status st;
    CFT_REQUIRE(t, sim, "cf_init");
    st = cfi_relax(sim);
    CFT_CHECK(t, st == CF_OK, "dt 0.49 (dt^2 = 0.2401 < 2/8): cfi_relax returned %s",
              cf_status_name(st));
    CFT_CHECK(t, cft_max_force_from_positions(sim) < FTOL, "dt 0.49: max force %.3g",
              cft_max_force_from_positions(sim));
    if (t->verbose) printf("    dt 0.49, force, L20 H8: %lld updates\n",
                           (long long)sim->last_relax.updates);
    cft_sim_close(&sb);
}

/* ---- criterion = stagnation_rel ----------------------------------------------------------- */

static void test_relative_stagnation(cft *t)
{
    cf_scene s;
    cf_status st;
    cf_relax_record rec, abs_rec;
    int64_t n, n_abs;
    cft_small_film(&s);
    n_abs = cft_t1_updates(&s, &st, &abs_rec);
    CFT_REQUIRE(t, n_abs > 0 && st == CF_OK, "absolute stagnation: %lld updates, %s",
                (long long)n_abs, cf_status_name(st));
    s.criterion = CF_CRIT_STAGNATION_REL;
    s.ftol = 1e-5; /* relative: the stop is |df| < 1e-5 fmax, about 1e-7 at fmax 1e-2 */
    n = cft_t1_updates(&s, &st, &rec);
    CFT_REQUIRE(t, n > 0 && st == CF_OK, "relative: %lld updates, %s", (long long)n,
                cf_status_name(st));
    CFT_CHECK(t, fabs(rec.fmax_last - rec.fmax_prev) < s.ftol * rec.fmax_prev,
              "stopped at |df| = %g, not below ftol fmax(k-1) = %g",
              fabs(rec.fmax_last - rec.fmax_prev), s.ftol * rec.fmax_prev);
    /* the first k: a cap of n - 1 updates must be reached before the criterion holds */
    s.max_updates = n - 1;
    CFT_CHECK(t, cft_t1_updates(&s, &st, &rec) == n - 1 && st == CF_ERR_UPDATE_LIMIT,
              "the relative criterion held before update %lld (%s)", (long long)n,
              cf_status_name(st));
    /* and the reading differs from the absolute one at the same ftol */
    s.max_updates = 1000000000;
    s.criterion = CF_CRIT_STAGNATION;
    CFT_CHECK(t, cft_t1_updates(&s, &st, &rec) != n, "relative and absolute stop at the same k %lld",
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
    cft_small_film(&s);
    s.fixed_updates = 777; /* far fewer than the criterion needs at T = 1 */
    CFT_CHECK(t, cft_t1_updates(&s, &st, &rec) == 777 && st == CF_OK, "%lld updates, %s",
              (long long)rec.updates, cf_status_name(st));
    s.fixed_updates = 300000; /* more than the criterion needs: the criterion must be ignored */
    CFT_CHECK(t, cft_t1_updates(&s, &st, &rec) == 300000 && st == CF_OK, "%lld updates, %s",
              (long long)rec.updates, cf_status_name(st));
    /* a whole run: every relaxation is exactly N updates, also the ones after a break */
    cft_small_film(&s);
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

/* fmax before and after the first update of make_dried1's 12 x 3 film (dt 0.1) under crit:
 * 1 when that relaxation of fixed_updates = 1 ran. */
static int first_update(cf_criterion crit, double *f0, double *f1)
{
    cft_sim sb;
    cf_sim *sim = make_dried1(&sb, 12, 3, 0.1, crit, 100000);
    int ok;
    if (!sim) return 0;
    sim->sc.fixed_updates = 1;
    ok = cfi_relax(sim) == CF_OK && sim->last_relax.updates == 1;
    *f0 = sim->last_relax.fmax_first;
    *f1 = sim->last_relax.fmax_last;
    cft_sim_close(&sb);
    return ok;
}

/* The stagnation tests are strict (docs/model.md, Relaxation; relax_paper.c): the first k >= 1
 * with |fmax(k) - fmax(k-1)| < ftol, or < ftol fmax(k-1) (stagnation_rel). A one-update run
 * gives fmax(0) and fmax(1); with ftol exactly |fmax(1) - fmax(0)| (for stagnation_rel: a
 * tolerance whose product with fmax(0) is exactly that change) the change at k = 1 is not
 * below ftol, so the relaxation goes on past it; one ulp more and it stops at k = 1. fmax(1) is
 * more than twice that ftol (the force is far from relaxed), so the force test stops neither.
 * flow and flow2 (flow_m 10: 10 dt^2 8 = 0.8 <= 1) too: their first step is the paper's update
 * bit for bit and their test after a step of m = 1 the paper's (relax_flow.c). */
static void test_stagnation_is_strict(cft *t)
{
    static const cf_criterion crits[] = {CF_CRIT_STAGNATION, CF_CRIT_STAGNATION_REL};
    static const cf_solver solvers[] = {CF_SOLVER_PAPER, CF_SOLVER_FLOW, CF_SOLVER_FLOW2};
    static const char *const names[] = {"paper", "flow", "flow2"};
    size_t c;
    for (c = 0; c < 2; c++) {
        cft_sim sb;
        cf_sim *sim;
        double f0, f1, d, tol;
        int up;
        CFT_REQUIRE(t, first_update(crits[c], &f0, &f1), "one update");
        d = fabs(f1 - f0);
        tol = d;
        if (crits[c] == CF_CRIT_STAGNATION_REL) {
            tol = d / f0;
            while (tol * f0 < d) tol = nextafter(tol, HUGE_VAL);
            while (tol * f0 > d) tol = nextafter(tol, 0.0);
        }
        CFT_REQUIRE(t, d > 0.0 && f1 > 2.0 * tol && (crits[c] == CF_CRIT_STAGNATION || tol * f0 == d),
                    "criterion %d: fmax %.17g then %.17g: not the state meant", (int)crits[c], f0, f1);
        for (up = 0; up < 2 * 3; up++) {
            cf_status st;
            sim = make_dried1_solver(&sb, 12, 3, 0.1, crits[c], 100000, solvers[up / 2], 10);
            CFT_REQUIRE(t, sim, "cf_init");
            sim->sc.ftol = up % 2 ? nextafter(tol, HUGE_VAL) : tol;
            st = cfi_relax(sim);
            CFT_CHECK(t, st == CF_OK && cft_same_bits(sim->last_relax.fmax_first, f0) &&
                         (up % 2 ? sim->last_relax.updates == 1 : sim->last_relax.updates > 1),
                      "%s, criterion %d, ftol %s the change at k = 1: %s after %lld updates",
                      names[up / 2], (int)crits[c], up % 2 ? "one ulp above" : "equal to",
                      cf_status_name(st),
                      (long long)sim->last_relax.updates);
            cft_sim_close(&sb);
        }
    }
}

/* The force test is strict too (relax_paper.c: stop at the first k with fmax(k) < ftol): with
 * ftol exactly fmax(0) the relaxation takes an update (fmax(0) is not below it), and stops after
 * it when fmax(1) < fmax(0). A relaxation that stops at k = 0 (ftol above fmax(0)) records
 * fmax_prev = fmax_first (sim.h: "= first if 0 updates"). */
static void test_force_criterion_is_strict(cft *t)
{
    cft_sim sb;
    cf_sim *sim;
    double f0, f1;
    cf_status st;
    CFT_REQUIRE(t, first_update(CF_CRIT_FORCE, &f0, &f1), "one update");
    CFT_REQUIRE(t, f0 > 0.0 && f1 < f0, "fmax %.17g then %.17g: not the state meant", f0, f1);
    sim = make_dried1(&sb, 12, 3, 0.1, CF_CRIT_FORCE, 100000);
    CFT_REQUIRE(t, sim, "cf_init");
    sim->sc.ftol = f0;
    st = cfi_relax(sim);
    CFT_CHECK(t, st == CF_OK && sim->last_relax.updates == 1, "ftol = fmax(0): %s after %lld "
              "updates, want 1", cf_status_name(st), (long long)sim->last_relax.updates);
    cft_sim_close(&sb);
    sim = make_dried1(&sb, 12, 3, 0.1, CF_CRIT_FORCE, 100000);
    CFT_REQUIRE(t, sim, "cf_init");
    sim->sc.ftol = nextafter(f0, HUGE_VAL);
    st = cfi_relax(sim);
    CFT_CHECK(t, st == CF_OK && sim->last_relax.updates == 0 &&
                 cft_same_bits(sim->last_relax.fmax_first, f0) &&
                 cft_same_bits(sim->last_relax.fmax_prev, f0) &&
                 cft_same_bits(sim->last_relax.fmax_last, f0),
              "ftol one ulp above fmax(0): %s after %lld updates, record %.17g %.17g %.17g",
              cf_status_name(st), (long long)sim->last_relax.updates, sim->last_relax.fmax_first,
              sim->last_relax.fmax_prev, sim->last_relax.fmax_last);
    cft_sim_close(&sb);
}

/* The force test of every other solver is strict too, as the paper's (docs/model.md,
 * Relaxation: the first k with fmax(k) < ftol; relax_flow.c, relax_fire.c, relax_newton.c: stop at
 * the first evaluation with fmax < ftol). With ftol exactly fmax(0), fmax(0) is not below it, so
 * a relaxation must go on from the start; one ulp above, it stops before any update, CF_OK with
 * fmax(0). flow and flow2 take one paper update as their first step, bit for bit (relax_flow.c:
 * the first step of every relaxation is one), so they stop right after it at the paper's
 * fmax(1) < fmax(0); fire and newton must end CF_OK below fmax(0) after at least one update.
 * flow_m 10: 10 dt^2 8 = 0.8 < 2, a step flow may take. */
static void test_force_criterion_is_strict_solvers(cft *t)
{
    static const cf_solver solvers[] = {CF_SOLVER_FLOW, CF_SOLVER_FLOW2, CF_SOLVER_FIRE,
                                        CF_SOLVER_NEWTON};
    static const char *const names[] = {"flow", "flow2", "fire", "newton"};
    double f0, f1;
    size_t i;
    CFT_REQUIRE(t, first_update(CF_CRIT_FORCE, &f0, &f1), "one update");
    CFT_REQUIRE(t, f0 > 0.0 && f1 < f0, "fmax %.17g then %.17g: not the state meant", f0, f1);
    for (i = 0; i < sizeof solvers / sizeof solvers[0]; i++) {
        const int paper_first = solvers[i] == CF_SOLVER_FLOW || solvers[i] == CF_SOLVER_FLOW2;
        cft_sim sb;
        cf_sim *sim = make_dried1_solver(&sb, 12, 3, 0.1, CF_CRIT_FORCE, 100000, solvers[i], 10);
        cf_status st;
        CFT_REQUIRE(t, sim, "cf_init");
        sim->sc.ftol = f0;
        st = cfi_relax(sim);
        if (paper_first)
            CFT_CHECK(t, st == CF_OK && sim->last_relax.updates == 1 &&
                         cft_same_bits(sim->last_relax.fmax_last, f1),
                      "%s, ftol = fmax(0): %s after %lld updates at fmax %.17g, want 1 update to "
                      "the paper's %.17g", names[i], cf_status_name(st),
                      (long long)sim->last_relax.updates, sim->last_relax.fmax_last, f1);
        else
            CFT_CHECK(t, st == CF_OK && sim->last_relax.updates >= 1 &&
                         sim->last_relax.fmax_last < f0,
                      "%s, ftol = fmax(0): %s after %lld updates at fmax %.17g, want at least one "
                      "update to below %.17g", names[i], cf_status_name(st),
                      (long long)sim->last_relax.updates, sim->last_relax.fmax_last, f0);
        cft_sim_close(&sb);
        sim = make_dried1_solver(&sb, 12, 3, 0.1, CF_CRIT_FORCE, 100000, solvers[i], 10);
        CFT_REQUIRE(t, sim, "cf_init");
        sim->sc.ftol = nextafter(f0, HUGE_VAL);
        st = cfi_relax(sim);
        CFT_CHECK(t, st == CF_OK && sim->last_relax.updates == 0 &&
                     cft_same_bits(sim->last_relax.fmax_last, f0),
                  "%s, ftol one ulp above fmax(0): %s after %lld updates, fmax %.17g", names[i],
                  cf_status_name(st), (long long)sim->last_relax.updates,
                  sim->last_relax.fmax_last);
        cft_sim_close(&sb);
    }
}

/* flow's schedule of steps is documented (relax_flow.c): the first step is one paper update,
 * bit for bit; fixed_updates = N makes the steps add up to exactly N paper updates, so N = 1 is
 * the paper's one update (first_update's fmax(1), and its positions); under force, m doubles up to
 * flow_m, so flow_m 2 and flow_m 3 both take the steps 1 and 2 first, and the runs capped at 2
 * evaluations end at the same positions, bit for bit (flow_m dt^2 8 = 0.24 < 2 at dt 0.1). */
static void test_flow_schedule_start(cft *t)
{
    static const cf_solver solvers[] = {CF_SOLVER_FLOW, CF_SOLVER_FLOW2};
    cft_sim pa, sb, sc;
    cf_sim *p, *a, *b;
    double f0, f1;
    size_t i;
    int n, same;
    CFT_REQUIRE(t, first_update(CF_CRIT_FORCE, &f0, &f1), "one update");
    p = make_dried1(&pa, 12, 3, 0.1, CF_CRIT_FORCE, 100000);
    CFT_REQUIRE(t, p, "cf_init");
    p->sc.fixed_updates = 1;
    CFT_REQUIRE(t, cfi_relax(p) == CF_OK && p->last_relax.updates == 1, "the paper's update");
    for (i = 0; i < 2; i++) {
        const char *name = i ? "flow2" : "flow";
        cf_status st;
        a = make_dried1_solver(&sb, 12, 3, 0.1, CF_CRIT_FORCE, 100000, solvers[i], 10);
        CFT_REQUIRE(t, a, "cf_init");
        a->sc.fixed_updates = 1;
        st = cfi_relax(a);
        for (n = 0, same = 1; n < a->nodes; n++)
            same = same && a->x[n] == p->x[n] && a->y[n] == p->y[n];
        CFT_CHECK(t, st == CF_OK && a->last_relax.updates == 1 &&
                     cft_same_bits(a->last_relax.fmax_last, f1) && same,
                  "%s, fixed_updates 1: %s after %lld updates, fmax %.17g (the paper's %.17g), "
                  "positions %s", name, cf_status_name(st), (long long)a->last_relax.updates,
                  a->last_relax.fmax_last, f1, same ? "the paper's" : "not the paper's");
        cft_sim_close(&sb);
    }
    cft_sim_close(&pa);
    a = make_dried1_solver(&sb, 12, 3, 0.1, CF_CRIT_FORCE, 2, CF_SOLVER_FLOW, 2);
    b = make_dried1_solver(&sc, 12, 3, 0.1, CF_CRIT_FORCE, 2, CF_SOLVER_FLOW, 3);
    CFT_REQUIRE(t, a && b, "cf_init");
    CFT_REQUIRE(t, cfi_relax(a) == CF_ERR_UPDATE_LIMIT && cfi_relax(b) == CF_ERR_UPDATE_LIMIT,
                "capped at 2: not at the cap");
    for (n = 0, same = 1; n < a->nodes; n++)
        same = same && a->x[n] == b->x[n] && a->y[n] == b->y[n];
    CFT_CHECK(t, same && cft_same_bits(a->fmax, b->fmax), "flow_m 2 and 3 part within their first "
              "two steps (fmax %.17g, %.17g)", a->fmax, b->fmax);
    cft_sim_close(&sb);
    cft_sim_close(&sc);
}

/* flow's steps under fixed_updates = N (relax_flow.c): each step doubles the last, up to flow_m,
 * but takes at most half of the paper updates left (rounded down), and a single one once fewer
 * than two are left. Worked by hand, flow_m 10: N = 13 takes steps 1, 2, 4, 3, 1, 1, 1 and
 * N = 30 takes 1, 2, 4, 8, 7, 4, 2, 1, 1 (the 7 where flow_m's 10 is more than half of 15).
 * The 12 x 3 film after drying step 1, relaxed by flow, against those Euler steps x += F m dt^2
 * applied here one by one to the same film (cfi_forces, cfi_update_positions): the same
 * positions bit for bit, one evaluation a step. */
static void test_flow_fixed_schedule(cft *t)
{
    static const int64_t steps13[] = {1, 2, 4, 3, 1, 1, 1, 0}, steps30[] = {1, 2, 4, 8, 7, 4, 2,
                                                                            1, 1, 0};
    const int64_t *const steps[2] = {steps13, steps30};
    const int64_t fixed[2] = {13, 30};
    int c;
    for (c = 0; c < 2; c++) {
        cft_sim sa, sp;
        cf_sim *a = make_dried1_solver(&sa, 12, 3, 0.1, CF_CRIT_FORCE, 100000, CF_SOLVER_FLOW,
                                       10);
        cf_sim *p = make_dried1(&sp, 12, 3, 0.1, CF_CRIT_FORCE, 100000);
        const double dt2 = 0.1 * 0.1;
        int64_t k, total = 0;
        int n, same;
        cf_status st;
        CFT_REQUIRE(t, a && p, "cf_init");
        a->sc.fixed_updates = fixed[c];
        st = cfi_relax(a);
        for (k = 0; steps[c][k]; k++) {
            (void)cfi_forces(p);
            cfi_update_positions(p, (double)steps[c][k] * dt2);
            total += steps[c][k];
        }
        for (n = 0, same = 1; n < a->nodes; n++)
            same = same && cft_same_bits(a->x[n], p->x[n]) && cft_same_bits(a->y[n], p->y[n]);
        CFT_CHECK(t, total == fixed[c] && st == CF_OK && a->last_relax.updates == k && same,
                  "flow, fixed_updates %lld: %s after %lld evaluations (want %lld), positions "
                  "%s the steps worked by hand", (long long)fixed[c], cf_status_name(st),
                  (long long)a->last_relax.updates, (long long)k, same ? "of" : "not of");
        cft_sim_close(&sa);
        cft_sim_close(&sp);
    }
}

/* flow's steps under stagnation, worked here from their description (relax_flow.c): the first
 * step is one paper update, each later one doubles the last up to flow_m unless the trend of
 * the per-update change d = (fmax(k) - fmax(k-1)) / m predicts the stop close: with the change r
 * of d per update between the midpoints of the last two steps ((m_last + m_prev) / 2 updates
 * apart), where |d| shrinks (d r < 0) the stop |d| = ftol lies (|d| - ftol) / |r| updates past
 * the last midpoint, u = that less m_last / 2 from now; the next step is 1 if u < 2, else at
 * most u / 2 (rounded down). The relaxation stops at the first step with |fmax(k) - fmax(k-1)|
 * < ftol m, or fmax < ftol. Replayed on a copy of the film with cfi_forces and
 * cfi_update_positions (x += F m dt^2); returns the evaluations, *steps the number of steps of
 * m > 1 that the prediction shortened (u / 2 < 2 m_last), *last the last step's m. */
static int64_t flow_stagnation_by_hand(cf_sim *p, double tol, int64_t mmax, int64_t cap,
                                       int64_t *shortened, int64_t *last)
{
    const double dt2 = p->sc.dt * p->sc.dt;
    double f = sqrt(cfi_forces(p)), prev = f, d = 0.0, d_prev = 0.0;
    int64_t n = 0, m = 1, m_prev = 1;
    *shortened = 0;
    for (;;) {
        if (f < tol || (n > 0 && fabs(f - prev) < tol * (double)m)) break;
        if (n > 0) {
            const int64_t grow = 2 * m < mmax ? 2 * m : mmax;
            int64_t next = grow;
            if (n > 1) {
                const double r = (d - d_prev) / ((double)(m + m_prev) / 2.0);
                if (d * r < 0.0) {
                    const double u = (fabs(d) - tol) / fabs(r) - (double)m / 2.0;
                    next = u < 2.0 ? 1 : u / 2.0 >= (double)grow ? grow : (int64_t)(u / 2.0);
                    *shortened += next < grow && next > 1;
                }
            }
            d_prev = d;
            m_prev = m;
            m = next;
        }
        if (n >= cap) break;
        cfi_update_positions(p, (double)m * dt2);
        n++;
        prev = f;
        f = sqrt(cfi_forces(p));
        d = (f - prev) / (double)m;
    }
    *last = m;
    return n;
}

/* flow under stagnation follows that schedule: the 12 x 3 film after drying step 1 (ftol 1e-7),
 * relaxed by flow at flow_m 12, dt 0.1 and flow_m 300, dt 0.02, against the schedule worked by hand on the
 * same film: the same evaluations and positions, bit for bit, with steps that the prediction
 * shortened among them (flow_m dt^2 8 = 0.96 and 0.96, within the bound 1 of stagnation). And
 * the stop in a step of m > 1 is |fmax(k) - fmax(k-1)| < ftol m: at dt 0.1 and ftol the change
 * of fmax over the first update, |f1 - f0|, that update does not stop flow (not < ftol), and
 * the second step, of 2 updates (doubling; no trend yet after one step), changes fmax by about
 * twice as much, less than 2 ftol (checked here, and at least ftol / 2): flow must stop there,
 * after 2 evaluations. */
static void test_flow_stagnation_schedule(cft *t)
{
    static const int64_t ms[2] = {12, 300};
    static const double dts[2] = {0.1, 0.02};
    int c;
    for (c = 0; c < 2; c++) {
        cft_sim sa, sp;
        cf_sim *a = make_dried1_solver(&sa, 12, 3, dts[c], CF_CRIT_STAGNATION, 100000,
                                       CF_SOLVER_FLOW, (int)ms[c]);
        cf_sim *p = make_dried1(&sp, 12, 3, dts[c], CF_CRIT_STAGNATION, 100000);
        int64_t k, shortened, last;
        int n, same;
        cf_status st;
        CFT_REQUIRE(t, a && p, "cf_init");
        st = cfi_relax(a);
        k = flow_stagnation_by_hand(p, FTOL, ms[c], 100000, &shortened, &last);
        for (n = 0, same = 1; n < a->nodes; n++)
            same = same && cft_same_bits(a->x[n], p->x[n]) && cft_same_bits(a->y[n], p->y[n]);
        CFT_CHECK(t, st == CF_OK && a->last_relax.updates == k && same && shortened > 0,
                  "flow:%lld, stagnation: %s after %lld evaluations (by hand %lld, %lld steps "
                  "shortened), positions %s the steps worked by hand", (long long)ms[c],
                  cf_status_name(st), (long long)a->last_relax.updates, (long long)k,
                  (long long)shortened, same ? "of" : "not of");
        if (t->verbose)
            printf("    flow:%lld: %lld evaluations, %lld steps shortened\n", (long long)ms[c],
                   (long long)k, (long long)shortened);
        cft_sim_close(&sa);
        cft_sim_close(&sp);
    }
    {
        cft_sim sa, sp;
        cf_sim *a = make_dried1_solver(&sa, 12, 3, 0.1, CF_CRIT_STAGNATION, 100000,
                                       CF_SOLVER_FLOW, 10);
        cf_sim *p = make_dried1(&sp, 12, 3, 0.1, CF_CRIT_STAGNATION, 100000);
        const double dt2 = 0.1 * 0.1;
        double f0, f1, f2, tol;
        int64_t shortened, last;
        cf_status st;
        CFT_REQUIRE(t, a && p, "cf_init");
        f0 = sqrt(cfi_forces(p));
        cfi_update_positions(p, dt2);
        f1 = sqrt(cfi_forces(p));
        cfi_update_positions(p, 2.0 * dt2);
        f2 = sqrt(cfi_forces(p));
        tol = fabs(f1 - f0);
        CFT_REQUIRE(t, fabs(f2 - f1) < 2.0 * tol && fabs(f2 - f1) >= 0.5 * tol && f2 >= tol,
                    "not the film meant: fmax %.17g, %.17g, %.17g", f0, f1, f2);
        cft_sim_close(&sp);
        p = make_dried1(&sp, 12, 3, 0.1, CF_CRIT_STAGNATION, 100000);
        CFT_REQUIRE(t, p, "cf_init");
        CFT_REQUIRE(t, flow_stagnation_by_hand(p, tol, 10, 100000, &shortened, &last) == 2 &&
                           last == 2, "the schedule by hand does not stop in its step of 2");
        a->sc.ftol = tol;
        st = cfi_relax(a);
        CFT_CHECK(t, st == CF_OK && a->last_relax.updates == 2 &&
                         cft_same_bits(a->last_relax.fmax_last, f2),
                  "flow, ftol = |fmax(1) - fmax(0)| = %.17g: %s after %lld evaluations at fmax "
                  "%.17g, want 2 (a stop in the step of 2 updates) at %.17g", tol,
                  cf_status_name(st), (long long)a->last_relax.updates,
                  a->last_relax.fmax_last, f2);
        cft_sim_close(&sa);
        cft_sim_close(&sp);
    }
}

/* The divergence limit is strict (include/clayfilm.h: a max node force "above" CF_FORCE_LIMIT is
 * divergence): a force of exactly 1e6 is a state to go on from. A 2 x 1 film, its horizontal
 * spring broken, node (0, 1) raised to y = 2^20 over its substrate node (0, 0) and its adhesion
 * spring's natural length set to 2^20 - 1e6 = 48576: the spring is vertical, len = 2^20 exactly,
 * c = (2^20 - 48576) / 2^20 = 1e6 / 2^20 (a division by a power of two, exact) and Fy = -c 2^20
 * = -1e6 exactly, Fx = c 0 = 0; node (1, 1) is at rest. So the max force squared is 1e12 =
 * CF_FORCE_LIMIT^2 exactly, and one paper update (fixed_updates 1) must be taken, CF_OK; with
 * the natural length 48575 (a force of 1000001) the same relaxation is CF_ERR_DIVERGED at once. */
static void test_force_limit_is_strict(cft *t)
{
    static const double l0[2] = {48576.0, 48575.0};
    const int a = cft_node(2, 0, 1);
    int c;
    for (c = 0; c < 2; c++) {
        cf_scene s;
        cft_sim w;
        cf_sim *sim;
        cf_status st;
        double f2;
        cft_film_scene(&s, 2, 1);
        s.fixed_updates = 1;
        sim = cft_one_node_open(&w, &s, 1048576.0);
        CFT_REQUIRE(t, sim != NULL && sim->nodes == 4, "init");
        sim->l0[cft_v_index(2, 1, 0, 0)] = l0[c];
        f2 = cfi_forces(sim);
        CFT_REQUIRE(t, f2 == (1e6 + (double)c) * (1e6 + (double)c) && sim->fx[a] == 0.0 &&
                           sim->fy[a] == -(1e6 + (double)c),
                    "not the state meant: max force squared %.17g, node (0, 1) F (%g, %.17g)", f2,
                    sim->fx[a], sim->fy[a]);
        st = cfi_relax(sim);
        if (c == 0)
            CFT_CHECK(t, st == CF_OK && sim->last_relax.updates == 1 &&
                             sim->last_relax.fmax_first == CF_FORCE_LIMIT,
                      "a max force of exactly CF_FORCE_LIMIT: %s after %lld updates (fmax first "
                      "%.17g), want CF_OK after 1", cf_status_name(st),
                      (long long)sim->last_relax.updates, sim->last_relax.fmax_first);
        else
            CFT_CHECK(t, st == CF_ERR_DIVERGED && sim->last_relax.updates == 0,
                      "a max force of 1000001: %s after %lld updates, want %s at once",
                      cf_status_name(st), (long long)sim->last_relax.updates,
                      cf_status_name(CF_ERR_DIVERGED));
        cft_sim_close(&w);
    }
}

/* Every solver keeps to its own scratch: the break history, which cf_step appends to and nothing
 * else writes (include/clayfilm.h, cf_breaks: the events oldest first), must hold after the run
 * every event as it was when it was appended. Films of 4 x 2, 6 x 2 and 8 x 2 under cg, fire,
 * flow2 (flow_m 5000: 5000 dt^2 8 = 1 < 2) and newton, force criterion, with
 * S1 = S2 = 1e-9 (any strain breaks; one spring per timestep), run to their dried end, break most
 * of their springs, one per timestep, each followed by more relaxations: after every timestep
 * the events appended are copied here, and at the end every event must be its copy, bit for
 * bit. */
static void test_solvers_keep_history(cft *t)
{
    static const int sides[][2] = {{4, 2}, {6, 2}, {8, 2}};
    static const cf_solver solvers[] = {CF_SOLVER_CG, CF_SOLVER_FIRE, CF_SOLVER_FLOW2,
                                        CF_SOLVER_NEWTON};
    static const char *const names[] = {"cg", "fire", "flow2", "newton"};
    static cf_break_event copy[64];
    size_t f;
    for (f = 0; f < 3 * sizeof solvers / sizeof solvers[0]; f++) {
        cf_scene s;
        cft_sim w;
        cf_sim *sim;
        cf_status st = CF_OK;
        int n = 0, count = 0, i, steps = 0, changed = 0;
        const cf_break_event *ev;
        cft_film_scene(&s, sides[f % 3][0], sides[f % 3][1]);
        s.solver = solvers[f / 3];
        s.flow_m = 5000;
        s.criterion = CF_CRIT_FORCE;
        s.S1 = s.S2 = 1e-9;
        s.breaks = CF_BREAK_ONE;
        s.stop = CF_STOP_DRIED;
        sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != NULL && sim->springs <= 64, "init");
        while (st == CF_OK && !cf_done(sim) && steps < 5000) {
            st = cf_step(sim);
            steps++;
            ev = cf_breaks(sim, &count);
            CFT_REQUIRE(t, count >= n && count <= sim->springs, "T %d: %d events after %d",
                        sim->T, count, n);
            for (; n < count; n++) copy[n] = ev[n];
        }
        CFT_REQUIRE(t, st == CF_OK && cf_done(sim) && n >= sim->springs / 2, "%s %d x %d: %s "
                    "after %d timesteps, %d breaks: not the run meant", names[f / 3], sim->L,
                    sim->H,
                    cf_status_name(st), steps, n);
        ev = cf_breaks(sim, &count);
        for (i = 0; i < n; i++)
            if (memcmp(&ev[i], &copy[i], sizeof copy[i]) != 0 && changed++ < 3)
                cft_fail(t, __FILE__, __LINE__, "%s %d x %d: event %d changed since it "
                         "was appended: T %d spring %d strain %.17g updates %lld, was T %d spring "
                         "%d strain %.17g updates %lld", names[f / 3], sim->L, sim->H, i,
                         ev[i].timestep,
                         ev[i].spring, ev[i].strain, (long long)ev[i].updates,
                         copy[i].timestep, copy[i].spring, copy[i].strain,
                         (long long)copy[i].updates);
        if (t->verbose) printf("    %s %d x %d: %d of %d springs broken in %d timesteps\n",
                               names[f / 3], sim->L, sim->H, n, sim->springs, steps);
        cft_sim_close(&w);
    }
}

/* A fresh film has had no relaxation: its record (sim.h, cf_relax_record: updates applied by
 * the last relaxation, its first, last-but-one and last max force) says 0 updates, and the forces
 * are those of the undeformed lattice, 0; the run has 0 updates and max force 0 too, and the
 * rest of the run's state is that of a run not begun. cf_init must write each of them, so its
 * workspace is filled with 0xA5 bytes first (a field left as the buffer held it would read as
 * -2.5e-127, a count of -6.5e18 or -1.5e9). A checkpoint carries all of them, so a fresh film's
 * save depends on them. */
static void test_fresh_record(cft *t)
{
    cf_scene s;
    cf_sim *sim = NULL;
    size_t n = 0;
    void *mem;
    cft_small_film(&s);
    CFT_REQUIRE(t, cf_workspace_bytes(&s, &n) == CF_OK && (mem = malloc(n)) != NULL, "workspace");
    memset(mem, 0xA5, n);
    CFT_REQUIRE(t, cf_init(&s, mem, n, &sim) == CF_OK, "cf_init");
    CFT_CHECK(t, sim->last_relax.updates == 0 && sim->updates == 0, "a fresh film's record says "
              "%lld updates, the run %lld", (long long)sim->last_relax.updates,
              (long long)sim->updates);
    CFT_CHECK(t, sim->last_relax.fmax_first == 0.0 && sim->last_relax.fmax_prev == 0.0 &&
                 sim->last_relax.fmax_last == 0.0 && sim->fmax == 0.0,
              "a fresh film's record: max forces %g %g %g, the run's %g",
              sim->last_relax.fmax_first, sim->last_relax.fmax_prev, sim->last_relax.fmax_last,
              sim->fmax);
    /* the run's state: no timestep, no break, nothing completed, no error, nothing changed since
     * a relaxation (the undeformed lattice is at rest); the drying constants of the scene */
    CFT_CHECK(t, sim->T == 0 && sim->n_breaks == 0 && sim->t_crack == 0 && sim->t_peel == 0 &&
                 sim->t_hcrack == 0 && sim->done == 0 && sim->error == CF_OK && sim->dirty == 0,
              "a fresh film: T %d, %d breaks, t_crack %d, t_peel %d, t_hcrack %d, done %d, error "
              "%d, dirty %d", sim->T, sim->n_breaks, sim->t_crack, sim->t_peel, sim->t_hcrack,
              sim->done, (int)sim->error, sim->dirty);
    CFT_CHECK(t, sim->d_min == cf_dry_min(s.b, s.r) &&
                 sim->layer_step_sat == cf_dry_saturation_step(s.b, s.r, s.dry_tol),
              "a fresh film: d_min %.17g, saturation step %d", sim->d_min, sim->layer_step_sat);
    /* a failed cf_init or cf_workspace_bytes sets its output to NULL or 0 first (clayfilm.h,
     * NULL POINTERS: an output it was given is set to 0 first) */
    {
        cf_scene bad = s;
        size_t nb = 99;
        cf_sim *other = sim;
        bad.L = 1;
        CFT_CHECK(t, cf_workspace_bytes(&bad, &nb) != CF_OK && nb == 0, "cf_workspace_bytes of a "
                  "bad scene: %zu bytes", nb);
        CFT_CHECK(t, cf_init(&bad, mem, n, &other) != CF_OK && other == NULL, "cf_init of a bad "
                  "scene left its output set");
        other = sim;
        CFT_CHECK(t, cf_init(&s, mem, n - 1, &other) == CF_ERR_WORKSPACE && other == NULL,
                  "cf_init with a short workspace left its output set");
    }
    free(mem);
}

void suite_convergence(cft *t)
{
    cft_run(t, "convergence/force_criterion_dt0.3", CFT_QUICK, test_force_criterion_large_step);
    cft_run(t, "convergence/stagnation_first_update", CFT_QUICK, test_stagnation_criterion);
    cft_run(t, "convergence/stagnation_after_one_update", CFT_QUICK, test_stagnation_one_update);
    cft_run(t, "convergence/update_cap_is_error", CFT_QUICK, test_update_cap_is_error);
    cft_run(t, "convergence/unstable_dt_refused", CFT_QUICK, test_unstable_dt_refused);
    cft_run(t, "convergence/slip_bound_edge", CFT_QUICK, test_slip_bound_edge);
    cft_run(t, "convergence/divergence_dt1_dt3", CFT_QUICK, test_divergence);
    cft_run(t, "convergence/unstable_dt0.75_never_ok", CFT_QUICK, test_unstable_capped);
    cft_run(t, "convergence/slip_stiffness_diverges", CFT_QUICK, test_slip_stiffness_diverges);
    cft_run(t, "convergence/stable_at_dt0.49", CFT_QUICK, test_stable_below_limit);
    cft_run(t, "convergence/stagnation_rel_first_k", CFT_QUICK, test_relative_stagnation);
    cft_run(t, "convergence/fixed_updates", CFT_QUICK, test_fixed_updates);
    cft_run(t, "convergence/fresh_record", CFT_QUICK, test_fresh_record);
    cft_run(t, "convergence/stagnation_is_strict", CFT_QUICK, test_stagnation_is_strict);
    cft_run(t, "convergence/force_criterion_is_strict", CFT_QUICK, test_force_criterion_is_strict);
    cft_run(t, "convergence/force_criterion_is_strict_solvers", CFT_QUICK,
            test_force_criterion_is_strict_solvers);
    cft_run(t, "convergence/solvers_keep_history", CFT_QUICK, test_solvers_keep_history);
    cft_run(t, "convergence/flow_schedule_start", CFT_QUICK, test_flow_schedule_start);
    cft_run(t, "convergence/flow_fixed_schedule", CFT_QUICK, test_flow_fixed_schedule);
    cft_run(t, "convergence/force_limit_is_strict", CFT_QUICK, test_force_limit_is_strict);
    cft_run(t, "convergence/flow_stagnation_schedule", CFT_QUICK, test_flow_stagnation_schedule);
    cft_run(t, "convergence/force_criterion_paper_dt", CFT_FULL, test_force_criterion_paper_dt);
    cft_run(t, "convergence/stagnation_L8H4", CFT_FULL, test_stagnation_criterion_wider);
}
