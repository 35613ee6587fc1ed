/* check_scale.c - suite "scale": the force scale k (docs/model.md, Springs and the force
 * scale). A run with stiffness k is the unit-k run with step dt sqrt(k), tolerance ftol / k and
 * threshold vth / k.
 * For k a power of 4 every force is the unit run's times k exactly, dt sqrt(k) is exact and
 * dt^2 k equals (dt sqrt(k))^2 bit for bit, so the two runs must give the same positions, break
 * history and hash, for every solver that honours k. A k that reaches only some springs, or the
 * lattice but not the slip hold or the substrate springs, or FIRE's forces but not its time
 * steps, breaks that identity. */
#include <math.h>
#include <string.h>

#include "runner.h"
#include "scene_file.h"
#include "util.h"

/* The run's result, break history (first 64 events) and final status. */
typedef struct outcome {
    cf_status st;
    cf_result r;
    int n;
    cf_break_event ev[64];
} outcome;

static void run_scene(const cf_scene *s, outcome *o)
{
    cft_sim w;
    cf_sim *sim = cft_sim_open(&w, s);
    const cf_break_event *ev;
    memset(o, 0, sizeof *o);
    o->st = CF_ERR_WORKSPACE;
    if (!sim) return;
    o->st = cf_run(sim);
    cf_result_get(sim, &o->r);
    ev = cf_breaks(sim, &o->n);
    memcpy(o->ev, ev, sizeof(cf_break_event) * (size_t)(o->n < 64 ? o->n : 64));
    cft_sim_close(&w);
}

/* The unit-k scene equivalent to s (whose k is a power of 4). */
static void unit_equivalent(const cf_scene *s, cf_scene *u)
{
    *u = *s;
    u->k = 1.0;
    u->dt = s->dt * sqrt(s->k);
    u->ftol = s->ftol / s->k;
    if (s->vth <= 1e300) u->vth = s->vth / s->k;
}

static void check_same(cft *t, const char *what, const cf_scene *s)
{
    cf_scene u;
    outcome a, b;
    int i, same_history = 1;
    unit_equivalent(s, &u);
    CFT_REQUIRE(t, cf_scene_validate(s, 0, 0) == CF_OK && cf_scene_validate(&u, 0, 0) == CF_OK,
                "%s: scene rejected", what);
    run_scene(s, &a);
    run_scene(&u, &b);
    CFT_REQUIRE(t, a.st == CF_OK && b.st == CF_OK, "%s: %s (k = %g) / %s (unit)", what,
                cf_status_name(a.st), s->k, cf_status_name(b.st));
    for (i = 0; i < a.n && i < 64; i++)
        if (a.ev[i].spring != b.ev[i].spring || a.ev[i].timestep != b.ev[i].timestep ||
            memcmp(&a.ev[i].strain, &b.ev[i].strain, sizeof(double)))
            same_history = 0;
    CFT_CHECK(t, a.r.breaks > 0, "%s: nothing broke, the scene tests nothing", what);
    CFT_CHECK(t, a.n == b.n && same_history, "%s: break histories differ (%d and %d events)",
              what, a.n, b.n);
    CFT_CHECK(t, a.r.hash == b.r.hash && a.r.updates == b.r.updates,
              "%s: k = %g hash %016llx after %lld updates, unit equivalent %016llx after %lld",
              what, s->k, (unsigned long long)a.r.hash, (long long)a.r.updates,
              (unsigned long long)b.r.hash, (long long)b.r.updates);
    if (s->k != 1.0)
        CFT_CHECK(t, a.r.fmax == b.r.fmax * s->k, "%s: final fmax %.17g, unit run's times k %.17g",
                  what, a.r.fmax, b.r.fmax * s->k);
}

/* The small film up to its first completion: the identity holds at every update, and the breaks
 * that test it come early. */
static void small(cf_scene *s, double k)
{
    cft_small_film(s);
    s->k = k;
    s->stop = CF_STOP_FIRST;
}

static void test_paper(cft *t)
{
    cf_scene s;
    small(&s, 0.25);
    check_same(t, "paper k = 1/4", &s);
    small(&s, 4.0);
    s.S1 = 0.02;  /* a weaker film cracks within a few timesteps at k = 4 ... */
    s.ftol = 4e-7; /* ... and its unit equivalent keeps the paper's ftol, 1e-7 */
    check_same(t, "paper k = 4", &s);
    small(&s, 0.25);
    s.breaks = CF_BREAK_UNTIL_STABLE;
    s.criterion = CF_CRIT_STAGNATION_REL;
    s.ftol = 1e-4; /* relative: not rescaled by k, so undo unit_equivalent's division */
    {
        cf_scene u;
        outcome a, b;
        unit_equivalent(&s, &u);
        u.ftol = s.ftol;
        run_scene(&s, &a);
        run_scene(&u, &b);
        CFT_CHECK(t, a.st == CF_OK && a.r.breaks > 0 && a.r.hash == b.r.hash,
                  "stagnation_rel k = 1/4: hash %016llx, unit equivalent %016llx",
                  (unsigned long long)a.r.hash, (unsigned long long)b.r.hash);
    }
}

/* Slip: the vertical hold slip_ky and the substrate springs substrate_k are in units of k. */
static void test_slip(cft *t)
{
    cf_scene s;
    small(&s, 0.25);
    s.vth = 1e-4;
    s.breaks = CF_BREAK_UNTIL_STABLE;
    s.ftol = 4e-7; /* shorter relaxations: the unit equivalent's ftol is 1.6e-6 */
    check_same(t, "gate slip k = 1/4", &s);
    s.slip_rule = CF_SLIP_COULOMB;
    s.slip_ky = 2.0;
    s.substrate_k = 0.5;
    check_same(t, "coulomb slip, substrate springs, k = 1/4", &s);
    small(&s, 1.0 / 16.0);
    s.vth = 1e-4;
    s.slip_site = CF_SLIP_BOTTOM;
    check_same(t, "bottom slip k = 1/16", &s);
}

static void test_solvers(cft *t)
{
    cf_scene s;
    small(&s, 0.25);
    s.solver = CF_SOLVER_FLOW;
    s.vth = 1e-4;
    check_same(t, "flow k = 1/4", &s);
    s.solver = CF_SOLVER_FLOW2;
    s.flow_m = 200;
    check_same(t, "flow2 k = 1/4", &s);
    small(&s, 0.25);
    s.solver = CF_SOLVER_FIRE;
    s.criterion = CF_CRIT_FORCE;
    s.dt = 0.2;
    check_same(t, "fire k = 1/4", &s);
}

/* FIRE on a stiff film, k = 256: its time steps (dt_start, dt_max, the floor dt_min) are all in
 * units of 1 / sqrt(k), so the run is still the unit run's (dt 0.1, ftol 1e-7). A floor taken
 * in plain units would sit at 256 times its scaled place, above half of dt_max, and the first
 * uphill step would stop at it. */
static void test_fire_stiff(cft *t)
{
    cf_scene s;
    small(&s, 256.0);
    s.solver = CF_SOLVER_FIRE;
    s.criterion = CF_CRIT_FORCE;
    s.dt = 0.00625;
    s.ftol = 2.56e-5;
    check_same(t, "fire k = 256", &s);
}

/* The key: its range, its place in the stability bounds, the scene file. */
static void test_key(cft *t)
{
    cf_scene s;
    const char *field = 0, *why = 0;
    char err[256];
    small(&s, 0.0);
    CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE && !strcmp(field, "k"),
              "k = 0 accepted (or blamed on '%s')", field ? field : "");
    s.k = 1000.5;
    CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE && !strcmp(field, "k"),
              "k = 1000.5 accepted");
    s.k = 4.0;
    s.dt = 0.26; /* dt^2 8 k = 2.16 */
    CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE && !strcmp(field, "dt"),
              "dt = 0.26 with k = 4 accepted (unstable)");
    s.dt = 0.24;
    CFT_CHECK(t, cf_scene_validate(&s, 0, 0) == CF_OK, "dt = 0.24 with k = 4 rejected");
    small(&s, 1.0);
    CFT_REQUIRE(t, scene_set_pair(&s, "k=0.35", err, sizeof err) == 0, "%s", err);
    CFT_CHECK(t, s.k == 0.35, "k = 0.35 read as %.17g", s.k);
    CFT_CHECK(t, scene_set_pair(&s, "k=-1", err, sizeof err) != 0, "k = -1 accepted");
}

void suite_scale(cft *t)
{
    cft_run(t, "scale/paper", CFT_QUICK, test_paper);
    cft_run(t, "scale/slip", CFT_QUICK, test_slip);
    cft_run(t, "scale/solvers", CFT_QUICK, test_solvers);
    cft_run(t, "scale/fire_stiff", CFT_QUICK, test_fire_stiff);
    cft_run(t, "scale/key", CFT_QUICK, test_key);
}
