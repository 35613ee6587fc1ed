/* check_engine.c - suite "engine": the public API as a whole (include/clayfilm.h): workspace
 * sizing and alignment, scene validation (every field, its range and its name), status codes
 * (CF_ERR_ARG, CF_ERR_RANGE, CF_ERR_WORKSPACE, CF_ERR_STEP_LIMIT, CF_ERR_UPDATE_LIMIT,
 * CF_ERR_DONE), determinism (two workspaces, different alignments, garbage-filled memory: the
 * same bits), whole runs with each relaxation criterion, the stop rules, and the keys that
 * select the readings of the paper. Mostly black box; sim.h is used to look at forces and the
 * relaxation record.
 *
 * Scenes: "small" is L = 12, H = 3 with the defaults (criterion stagnation, one break per
 * timestep, no slip): a whole run is 159 timesteps and 2.4e6 updates. The force criterion at
 * the paper's dt = 0.005 needs ~7e6 updates per timestep on it (minutes per run), so the whole
 * force-criterion run uses dt = 0.2 (updates scale as 1/dt^2; 2.5e6 updates in all). "tiny"
 * is L = 8, H = 1, which cracks through at T = 7 (7e5 updates): the cheap run for the quick tier. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "forces.h" /* white-box: the kernel, and sim.h */
#include "runner.h"
#include "scene_file.h"
#include "util.h"

/* A workspace of exactly cf_workspace_bytes() bytes starting `offset` bytes into a buffer that
 * is filled with `fill` and has GUARD canary bytes on either side. */
#define GUARD 64
typedef struct ws {
    unsigned char *buf;
    size_t need;
    int offset;
    cf_sim *sim;
} ws;

static cf_status ws_open(ws *w, const cf_scene *s, int offset, int fill)
{
    cf_status st;
    w->sim = 0;
    w->buf = 0;
    w->offset = offset;
    st = cf_workspace_bytes(s, &w->need);
    if (st != CF_OK) return st;
    w->buf = (unsigned char *)malloc(w->need + 2 * GUARD + 16);
    if (!w->buf) return CF_ERR_WORKSPACE;
    memset(w->buf, fill, w->need + 2 * GUARD + 16);
    memset(w->buf, 0x5a, GUARD + offset);
    memset(w->buf + GUARD + offset + w->need, 0x5a, GUARD + 16 - offset);
    return cf_init(s, w->buf + GUARD + offset, w->need, &w->sim);
}

static int ws_guards_intact(const ws *w)
{
    size_t k;
    for (k = 0; k < (size_t)(GUARD + w->offset); k++)
        if (w->buf[k] != 0x5a) return 0;
    for (k = GUARD + w->offset + w->need; k < w->need + 2 * GUARD + 16; k++)
        if (w->buf[k] != 0x5a) return 0;
    return 1;
}

static void ws_close(ws *w)
{
    free(w->buf);
    w->buf = 0;
    w->sim = 0;
}

/* Two sims must be in the same state bit for bit: result, history, positions, broken set. */
static void check_same_state(cft *t, const char *what, const cf_sim *a, const cf_sim *b)
{
    cf_result ra, rb;
    const cf_break_event *ea, *eb;
    int na, nb, k;
    cf_result_get(a, &ra);
    cf_result_get(b, &rb);
    CFT_CHECK(t, ra.hash == rb.hash, "%s: hash %016llx vs %016llx", what,
              (unsigned long long)ra.hash, (unsigned long long)rb.hash);
    CFT_CHECK(t, ra.steps == rb.steps && ra.updates == rb.updates && ra.breaks == rb.breaks &&
                     ra.t_crack == rb.t_crack && ra.t_peel == rb.t_peel &&
                     ra.t_hcrack == rb.t_hcrack && ra.outcome == rb.outcome &&
                     ra.pieces == rb.pieces && ra.cracks_top == rb.cracks_top &&
                     ra.cracks_through == rb.cracks_through && ra.cracks_half == rb.cracks_half &&
                     ra.cracks_pieces == rb.cracks_pieces && cft_same_bits(ra.fmax, rb.fmax),
              "%s: results differ (steps %d/%d updates %lld/%lld breaks %d/%d)", what, ra.steps,
              rb.steps, (long long)ra.updates, (long long)rb.updates, ra.breaks, rb.breaks);
    ea = cf_breaks(a, &na);
    eb = cf_breaks(b, &nb);
    CFT_CHECK(t, na == nb, "%s: %d vs %d breaks", what, na, nb);
    for (k = 0; k < na && k < nb; k++)
        CFT_CHECK(t, ea[k].timestep == eb[k].timestep && ea[k].spring == eb[k].spring &&
                         cft_same_bits(ea[k].strain, eb[k].strain) && ea[k].updates == eb[k].updates,
                  "%s: break %d differs: T %d/%d spring %d/%d", what, k, ea[k].timestep,
                  eb[k].timestep, ea[k].spring, eb[k].spring);
    CFT_CHECK(t, cf_node_count(a) == cf_node_count(b) &&
                     !memcmp(cf_positions_x(a), cf_positions_x(b), sizeof(double) * (size_t)cf_node_count(a)) &&
                     !memcmp(cf_positions_y(a), cf_positions_y(b), sizeof(double) * (size_t)cf_node_count(a)),
              "%s: positions differ", what);
    {
        const double *wa, *wb;
        int ca, cb;
        wa = cf_crack_widths(a, &ca);
        wb = cf_crack_widths(b, &cb);
        CFT_CHECK(t, ca == cb && (ca == 0 || !memcmp(wa, wb, sizeof(double) * (size_t)ca)),
                  "%s: widths differ", what);
    }
}

/* ---- workspace ------------------------------------------------------------------------- */

static void test_workspace_size(cft *t)
{
    cf_scene s;
    size_t need = 0;
    unsigned char *buf;
    cf_sim *sim = (cf_sim *)&need; /* must be overwritten with NULL on failure */
    int off;
    cft_small_film(&s);
    CFT_REQUIRE(t, cf_workspace_bytes(&s, &need) == CF_OK && need > sizeof(cf_sim), "workspace "
                "bytes %lu", (unsigned long)need);
    buf = (unsigned char *)malloc(need + 16);
    CFT_REQUIRE(t, buf, "malloc");
    for (off = 0; off < 16; off++) {
        cf_status st;
        sim = (cf_sim *)&need;
        st = cf_init(&s, buf + off, need - 1, &sim);
        CFT_CHECK(t, st == CF_ERR_WORKSPACE, "offset %d, need - 1 bytes: %s, want CF_ERR_WORKSPACE",
                  off, cf_status_name(st));
        CFT_CHECK(t, sim == 0, "offset %d: *sim not NULL after CF_ERR_WORKSPACE", off);
    }
    sim = (cf_sim *)&need;
    CFT_CHECK(t, cf_init(&s, buf, 0, &sim) == CF_ERR_WORKSPACE && sim == 0, "0 bytes accepted");
    CFT_CHECK(t, cf_init(&s, 0, need, &sim) == CF_ERR_ARG && sim == 0, "NULL memory: not CF_ERR_ARG");
    CFT_CHECK(t, cf_init(&s, buf, need, 0) == CF_ERR_ARG, "NULL out pointer: not CF_ERR_ARG");
    CFT_CHECK(t, cf_workspace_bytes(&s, 0) == CF_ERR_ARG, "NULL bytes pointer: not CF_ERR_ARG");
    free(buf);

    /* exactly `need` bytes is enough at every alignment, and nothing outside them is touched:
     * a tiny film (L=6 H=1 S1=0.03, breaks at T=1) through 1 timestep at every offset, the
     * small film through 4 timesteps (two breaks) at one odd offset */
    for (off = 0; off < 16; off++) {
        ws w;
        cf_scene tiny;
        cf_status st;
        cft_film_scene(&tiny, 6, 1);
        tiny.S1 = 0.03;
        st = ws_open(&w, off == 5 ? &s : &tiny, off, 0xa5);
        CFT_CHECK(t, st == CF_OK, "offset %d, exactly need bytes: %s", off, cf_status_name(st));
        if (st == CF_OK) {
            CFT_CHECK(t, cft_step_to(w.sim, off == 5 ? 4 : 1) == 0, "offset %d: steps failed", off);
            CFT_CHECK(t, w.sim->n_breaks > 0, "offset %d: no break, the history was not written",
                      off);
            CFT_CHECK(t, ws_guards_intact(&w), "offset %d: bytes outside the workspace changed", off);
        }
        ws_close(&w);
    }
}

/* The largest lattice sizes fit (no overflow in the size computation). */
static void test_workspace_large(cft *t)
{
    cf_scene s;
    size_t a = 0, b = 0;
    cft_film_scene(&s, CF_MAX_SIDE, CF_MAX_SIDE - 1);
    CFT_CHECK(t, cf_workspace_bytes(&s, &a) == CF_OK, "L=4096 H=4095: not CF_OK");
    s.H = 1;
    s.L = 2;
    CFT_CHECK(t, cf_workspace_bytes(&s, &b) == CF_OK && b > 0, "L=2 H=1: not CF_OK");
    if (sizeof(size_t) >= 8)
        CFT_CHECK(t, a > (size_t)4096 * 4096 * 8 * 4 && a > b, "L=4096 H=4095: %lu bytes is too "
                  "few for four arrays of doubles per node", (unsigned long)a);
}

/* ---- scene validation ------------------------------------------------------------------ */

static void set_field(cf_scene *s, const char *f, double v)
{
    if (!strcmp(f, "L")) s->L = (int)v;
    else if (!strcmp(f, "H")) s->H = (int)v;
    else if (!strcmp(f, "S1")) s->S1 = v;
    else if (!strcmp(f, "S2")) s->S2 = v;
    else if (!strcmp(f, "td")) s->td = (int)v;
    else if (!strcmp(f, "b")) s->b = v;
    else if (!strcmp(f, "r")) s->r = v;
    else if (!strcmp(f, "dry_tol")) s->dry_tol = v;
    else if (!strcmp(f, "dt")) s->dt = v;
    else if (!strcmp(f, "ftol")) s->ftol = v;
    else if (!strcmp(f, "criterion")) s->criterion = (cf_criterion)(int)v;
    else if (!strcmp(f, "breaks")) s->breaks = (cf_break_mode)(int)v;
    else if (!strcmp(f, "adhesion_dries")) s->adhesion_dries = (int)v;
    else if (!strcmp(f, "tension_only")) s->tension_only = (int)v;
    else if (!strcmp(f, "tie_tol")) s->tie_tol = v;
    else if (!strcmp(f, "vth")) s->vth = v;
    else if (!strcmp(f, "slip_ky")) s->slip_ky = v;
    else if (!strcmp(f, "slip_rule")) s->slip_rule = (cf_slip_rule)(int)v;
    else if (!strcmp(f, "stop")) s->stop = (cf_stop)(int)v;
    else if (!strcmp(f, "max_steps")) s->max_steps = (int)v;
    else if (!strcmp(f, "max_updates")) s->max_updates = (int64_t)v;
    else if (!strcmp(f, "solver")) s->solver = (cf_solver)(int)v;
    else if (!strcmp(f, "k")) s->k = v;
    else if (!strcmp(f, "fixed_updates")) s->fixed_updates = (int64_t)v;
    else if (!strcmp(f, "dry_schedule")) s->dry_schedule = (int32_t)v;
    else if (!strcmp(f, "slip_site")) s->slip_site = (int32_t)v;
    else if (!strcmp(f, "peel_rule")) s->peel_rule = (int32_t)v;
    else if (!strcmp(f, "substrate_k")) s->substrate_k = v;
    else if (!strcmp(f, "flow_m")) s->flow_m = (int)v;
}

#define NV 5
typedef struct range_case {
    const char *field;
    int nbad, ngood;
    double bad[NV], good[NV];
} range_case;

/* field and why are optional each on its own (the NULL rule of clayfilm.h): the verdict and
 * the output still given are those of the call with both. */
static void check_half_null(cft *t, const cf_scene *s, const char *want)
{
    const char *field = 0, *why = 0;
    CFT_CHECK(t, cf_scene_validate(s, 0, &why) == CF_ERR_RANGE && why && why[0],
              "%s: field NULL: not CF_ERR_RANGE with a reason", want);
    CFT_CHECK(t, cf_scene_validate(s, &field, 0) == CF_ERR_RANGE && field && !strcmp(field, want),
              "%s: why NULL: not CF_ERR_RANGE on %s (field '%s')", want, want,
              field ? field : "(null)");
}

/* The rules that join two fields: the defaults with the changes of make(), rejected on the key
 * named (the one a scene file would set last). */
typedef struct pair_case {
    const char *what, *field;
    void (*make)(cf_scene *s);
} pair_case;

static void pair_r_b(cf_scene *s) { s->b = 10.0; } /* b / ln 1.1 = 105 > 7 */
static void pair_r_b_edge(cf_scene *s) { s->b = 0.7; } /* b / ln 1.1 = 7.34 > 7 */
static void pair_fire(cf_scene *s) { s->solver = CF_SOLVER_FIRE; }
static void pair_cg_fixed(cf_scene *s)
{
    s->solver = CF_SOLVER_CG;
    s->criterion = CF_CRIT_FORCE;
    s->fixed_updates = 5;
}
static void pair_newton_vth(cf_scene *s)
{
    s->solver = CF_SOLVER_NEWTON;
    s->criterion = CF_CRIT_FORCE;
    s->vth = 1.0;
}
static void pair_substrate_no_slip(cf_scene *s) { s->substrate_k = 1.0; }
static void pair_substrate_bottom(cf_scene *s)
{
    s->substrate_k = 1.0;
    s->vth = 1.0;
    s->slip_site = CF_SLIP_BOTTOM;
}
static void pair_flow_stagnation(cf_scene *s) /* h = 6000 0.005^2 8 = 1.2 > 1 */
{
    s->solver = CF_SOLVER_FLOW;
    s->flow_m = 6000;
}
static void pair_flow2_force(cf_scene *s) /* h = 2, not < 2 */
{
    s->solver = CF_SOLVER_FLOW2;
    s->criterion = CF_CRIT_FORCE;
    s->flow_m = 10000;
}

static const pair_case pair_cases[] = {
    {"b = 10 at r = 1.1", "r", pair_r_b},
    {"b = 0.7 at r = 1.1", "r", pair_r_b_edge},
    {"solver fire, criterion stagnation", "criterion", pair_fire},
    {"solver cg, fixed_updates 5", "fixed_updates", pair_cg_fixed},
    {"solver newton, vth 1", "vth", pair_newton_vth},
    {"substrate_k 1, vth inf", "vth", pair_substrate_no_slip},
    {"substrate_k 1, slip_site bottom", "slip_site", pair_substrate_bottom},
    {"flow, stagnation, flow_m 6000", "flow_m", pair_flow_stagnation},
    {"flow2, force, flow_m 10000", "flow_m", pair_flow2_force},
};

/* cf_scene_default gives the defaults include/clayfilm.h documents, field by field (the value
 * in parentheses at the end of each field's comment), and the header's magic. scenes/default.scene
 * is checked against cf_scene_default itself (check_scene.c); this ties both to the header. */
static void test_scene_defaults_documented(cft *t)
{
    cf_scene s;
    struct { const char *name; double got, want; } f[29];
    int n = 0, i;
    memset(&s, 0xa5, sizeof s);
    cf_scene_default(&s);
#define DOC(field, value) (f[n].name = #field, f[n].got = (double)s.field, f[n].want = (value), n++)
    DOC(L, 20);
    DOC(H, 8);
    DOC(k, 1);
    DOC(td, 1);
    DOC(adhesion_dries, 0);
    DOC(b, 0.05);
    DOC(r, 1.1);
    DOC(dry_tol, 1e-7);
    DOC(dry_schedule, CF_DRY_LAG);
    DOC(criterion, CF_CRIT_STAGNATION);
    DOC(dt, 0.005);
    DOC(ftol, 1e-7);
    DOC(max_updates, 1e9);
    DOC(fixed_updates, 0);
    DOC(breaks, CF_BREAK_ONE);
    DOC(tension_only, 1);
    DOC(S1, 0.1);
    DOC(S2, 0.05);
    DOC(tie_tol, 1e-9);
    DOC(slip_rule, CF_SLIP_GATE);
    DOC(slip_site, CF_SLIP_SUBSTRATE);
    DOC(vth, HUGE_VAL);
    DOC(slip_ky, 1);
    DOC(substrate_k, 0);
    DOC(stop, CF_STOP_DRIED);
    DOC(peel_rule, CF_PEEL_ALL);
    DOC(max_steps, 100000);
    DOC(solver, CF_SOLVER_PAPER);
    DOC(flow_m, 100);
#undef DOC
    CFT_CHECK(t, s.magic == CF_SCENE_MAGIC, "magic %08x, want %08x", (unsigned)s.magic,
              (unsigned)CF_SCENE_MAGIC);
    for (i = 0; i < n; i++)
        CFT_CHECK(t, f[i].got == f[i].want, "default %s = %.17g, clayfilm.h says %.17g",
                  f[i].name, f[i].got, f[i].want);
}

/* Just above an upper bound of 1e6 (the next doubles above it are 1.2e-10 apart). */
#define ABOVE_1E6 1000000.000001

static void test_validate_ranges(cft *t)
{
    const double nan = strtod("nan", 0), inf = HUGE_VAL;
    const range_case cases[] = {
        {"L", 4, 2, {1, 0, -5, 4097}, {2, 4096}},
        {"H", 3, 2, {0, -1, 4096}, {1, 4095}},
        {"S1", 5, 2, {0, -0.1, nan, 2e6, ABOVE_1E6}, {1e6, 1e-300}},
        {"S2", 5, 2, {0, -0.1, nan, 2e6, ABOVE_1E6}, {1e6, 1e-300}},
        {"td", 3, 2, {0, -1, 100001}, {1, 100000}},
        {"b", 4, 2, {0, -1, 10.000001, nan}, {0.6, 1e-9}}, /* b / ln 1.1 <= 7 */
        {"r", 4, 2, {1.0, 1.005, 100.5, nan}, {1.01, 100}}, /* b / ln 1.005 > 7 */
        {"dry_tol", 4, 1, {0, 1, -1e-9, nan}, {0.5}},
        {"dt", 5, 2, {0, -1, 0.5, 10.5, nan}, {0.49, 1e-6}},
        {"ftol", 4, 1, {0, 1, -1, nan}, {0.999}},
        {"criterion", 2, 3, {3, -1}, {0, 1, 2}},
        {"breaks", 2, 2, {2, -1}, {0, 1}},
        {"adhesion_dries", 2, 2, {2, -1}, {0, 1}},
        {"tension_only", 2, 2, {2, -1}, {0, 1}},
        {"tie_tol", 3, 2, {-1e-12, 0.0100001, nan}, {0, 0.01}},
        {"vth", 3, 3, {-1e-300, nan, -inf}, {0, inf, 1e-4}},
        {"slip_ky", 5, 1, {0, -1, 2e6, nan, ABOVE_1E6}, {1e6}},
        {"slip_rule", 2, 2, {2, -1}, {0, 1}},
        {"stop", 2, 3, {3, -1}, {0, 1, 2}},
        {"max_steps", 3, 2, {0, -1, 100000001}, {1, 100000000}},
        {"max_updates", 3, 2, {0, -1, 10000000001.0}, {1, 1e10}},
        {"solver", 2, 2, {6, -1}, {0, 1}}, /* 2-5: fire, cg, flow2, newton (criterion force / flow_m rules) */
        {"k", 4, 2, {0, -1, 1000.5, nan}, {1000, 1e-3}},
        {"fixed_updates", 2, 2, {-1, 1000000001}, {0, 1000000000}},
        {"dry_schedule", 2, 2, {2, -1}, {0, 1}},
        {"slip_site", 2, 2, {2, -1}, {0, 1}},
        {"peel_rule", 2, 2, {2, -1}, {0, 1}},
        {"substrate_k", 3, 0, {-1, 2e6, nan}, {0}}, /* > 0 needs slip: the rules below */
        {"flow_m", 3, 2, {0, -1, 1000001}, {1, 1000000}},
    };
    int c, k;
    for (c = 0; c < (int)(sizeof cases / sizeof cases[0]); c++) {
        for (k = 0; k < cases[c].nbad; k++) {
            cf_scene s;
            const char *field = 0, *why = 0;
            cf_status st;
            size_t bytes = 123;
            cf_scene_default(&s);
            set_field(&s, cases[c].field, cases[c].bad[k]);
            st = cf_scene_validate(&s, &field, &why);
            CFT_CHECK(t, st == CF_ERR_RANGE, "%s = %g: %s, want CF_ERR_RANGE", cases[c].field,
                      cases[c].bad[k], cf_status_name(st));
            CFT_CHECK(t, field && !strcmp(field, cases[c].field), "%s = %g: field '%s'",
                      cases[c].field, cases[c].bad[k], field ? field : "(null)");
            CFT_CHECK(t, why && why[0], "%s = %g: no range text", cases[c].field, cases[c].bad[k]);
            CFT_CHECK(t, cf_scene_validate(&s, 0, 0) == CF_ERR_RANGE, "NULL field/why pointers");
            check_half_null(t, &s, cases[c].field);
            st = cf_workspace_bytes(&s, &bytes);
            CFT_CHECK(t, st == CF_ERR_RANGE && bytes == 0, "%s = %g: cf_workspace_bytes %s, %lu "
                      "bytes", cases[c].field, cases[c].bad[k], cf_status_name(st),
                      (unsigned long)bytes);
            {
                static double mem[4096];
                cf_sim *sim = (cf_sim *)mem;
                st = cf_init(&s, mem, sizeof mem, &sim);
                CFT_CHECK(t, st == CF_ERR_RANGE && sim == 0, "%s = %g: cf_init %s",
                          cases[c].field, cases[c].bad[k], cf_status_name(st));
            }
        }
        for (k = 0; k < cases[c].ngood; k++) {
            cf_scene s;
            const char *field = 0, *why = 0;
            cf_status st;
            cf_scene_default(&s);
            set_field(&s, cases[c].field, cases[c].good[k]);
            st = cf_scene_validate(&s, &field, &why);
            CFT_CHECK(t, st == CF_OK, "%s = %g (in range): %s, field '%s' (%s)", cases[c].field,
                      cases[c].good[k], cf_status_name(st), field ? field : "", why ? why : "");
        }
    }
    {
        cf_scene s;
        const char *field = 0;
        cf_scene_default(&s);
        CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_OK && field && !field[0],
                  "defaults do not validate, or field is not \"\"");
        /* with slip the stability bound is dt^2 (2 + slip_ky) < 2: a stiff vertical hold makes
         * the default dt too large (the field reported is dt) */
        s.vth = 1e-4;
        s.slip_ky = 1e6;
        CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE && !strcmp(field, "dt"),
                  "vth 1e-4, slip_ky 1e6, dt 0.005: want CF_ERR_RANGE on dt, got field '%s'", field);
        s.slip_ky = 7e4; /* 2.5e-5 * 70002 = 1.75 < 2 */
        CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_OK, "vth 1e-4, slip_ky 7e4, dt 0.005: "
                  "not CF_OK (field '%s')", field);
        /* substrate_k's range [0, 1e6] (clayfilm.h) up to its end, where it needs slip on the
         * substrate and a dt the bound 2 + slip_ky + 4 substrate_k = 4000003 allows:
         * dt 5e-4 gives 2.5e-7 * 4000003 = 1.0 < 2; one double above 1e6 is refused on
         * substrate_k (the dt bound still holds there) */
        s.slip_ky = 1.0;
        s.dt = 5e-4;
        s.substrate_k = 1e6;
        CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_OK, "substrate_k 1e6 (vth 1e-4, dt "
                  "5e-4): not CF_OK (field '%s')", field);
        /* vth = DBL_MAX is finite, so slip is on: refused with solver newton (which has none),
         * and enough for substrate_k > 0 */
        s.substrate_k = 0.0;
        s.dt = 0.005;
        s.vth = DBL_MAX;
        s.solver = CF_SOLVER_NEWTON;
        s.criterion = CF_CRIT_FORCE;
        CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE && !strcmp(field, "vth"),
                  "solver newton, vth DBL_MAX: want CF_ERR_RANGE on vth, got field '%s'", field);
        s.solver = CF_SOLVER_PAPER;
        s.criterion = CF_CRIT_STAGNATION;
        s.substrate_k = 1.0;
        CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_OK, "substrate_k 1, vth DBL_MAX: not "
                  "CF_OK (field '%s')", field);
        s.substrate_k = 0.0;
        s.slip_ky = 1e6; /* the slip bound 2 + 1e6: dt 0.005 is too large, as with vth 1e-4 */
        CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE && !strcmp(field, "dt"),
                  "vth DBL_MAX, slip_ky 1e6, dt 0.005: want CF_ERR_RANGE on dt, got field '%s'",
                  field);
        s.slip_ky = 1.0;
        s.vth = 1e-4;
        s.dt = 5e-4;
        s.substrate_k = nextafter(1e6, HUGE_VAL);
        CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE &&
                         !strcmp(field, "substrate_k"),
                  "substrate_k 1e6 + 1 ulp: want CF_ERR_RANGE on substrate_k, got field '%s'",
                  field);
    }
    {
        /* solver flow's bound on h = flow_m dt^2 8 (no slip): < 2 for criterion force alone,
         * <= 1 with fixed_updates > 0 (clayfilm.h, flow_m); flow_m 7000 gives h = 1.4 */
        cf_scene s;
        const char *field = 0, *why = 0;
        cf_scene_default(&s);
        s.solver = CF_SOLVER_FLOW;
        s.criterion = CF_CRIT_FORCE;
        s.flow_m = 7000;
        CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_OK, "flow, force, flow_m 7000 (h 1.4): "
                  "not CF_OK (field '%s')", field);
        s.fixed_updates = 5;
        CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE && !strcmp(field, "flow_m"),
                  "flow, force, fixed_updates 5, flow_m 7000 (h 1.4 > 1): want CF_ERR_RANGE on "
                  "flow_m, got field '%s'", field);
        /* the dt bound carries k (dt^2 k 8 < 2): k = 0.25 allows dt 0.7 (0.98), k = 1 not */
        cf_scene_default(&s);
        s.k = 0.25;
        s.dt = 0.7;
        CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_OK, "k 0.25, dt 0.7: not CF_OK "
                  "(field '%s')", field);
        s.k = 1.0;
        CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE && !strcmp(field, "dt"),
                  "k 1, dt 0.7: want CF_ERR_RANGE on dt, got field '%s'", field);
        /* r <= 1 is out of r's own range, (1, 100]: the message is that range, not the
         * b / ln r rule (which needs ln r > 0 to mean anything) */
        cf_scene_default(&s);
        s.r = 1.0;
        CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE && !strcmp(field, "r") &&
                         !strcmp(why, "a number in (1, 100]"),
                  "r = 1: field '%s', range '%s', want r and \"a number in (1, 100]\"", field,
                  why ? why : "");
        /* the rule is b <= 7 ln r: b exactly 7 cf_log(1.1), the bound itself, is accepted */
        cf_scene_default(&s);
        s.r = 1.1;
        s.b = 7.0 * cf_log(1.1);
        CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_OK, "b = 7 ln r exactly: refused on "
                  "'%s'", field);
    }
    for (c = 0; c < (int)(sizeof pair_cases / sizeof pair_cases[0]); c++) {
        cf_scene s;
        const char *field = 0, *why = 0;
        cf_status st;
        cf_scene_default(&s);
        pair_cases[c].make(&s);
        st = cf_scene_validate(&s, &field, &why);
        CFT_CHECK(t, st == CF_ERR_RANGE && field && !strcmp(field, pair_cases[c].field) && why &&
                         why[0],
                  "%s: %s on '%s', want CF_ERR_RANGE on %s", pair_cases[c].what,
                  cf_status_name(st), field ? field : "(null)", pair_cases[c].field);
        CFT_CHECK(t, cf_scene_validate(&s, 0, 0) == CF_ERR_RANGE, "%s: NULL field/why pointers",
                  pair_cases[c].what);
        check_half_null(t, &s, pair_cases[c].field);
    }
}

static void test_no_magic(cft *t)
{
    cf_scene s;
    const char *field = 0, *why = 0;
    size_t bytes = 1;
    static double mem[4096];
    cf_sim *sim = (cf_sim *)mem;
    cf_scene_default(&s);
    CFT_CHECK(t, s.magic == CF_SCENE_MAGIC, "cf_scene_default sets no magic");
    s.magic = 0;
    CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_ARG, "no magic: not CF_ERR_ARG");
    CFT_CHECK(t, field && !strcmp(field, "magic"), "no magic: field '%s'", field ? field : "");
    CFT_CHECK(t, cf_workspace_bytes(&s, &bytes) == CF_ERR_ARG && bytes == 0, "no magic: "
              "cf_workspace_bytes not CF_ERR_ARG");
    CFT_CHECK(t, cf_init(&s, mem, sizeof mem, &sim) == CF_ERR_ARG && sim == 0, "no magic: cf_init");
    s.magic = CF_SCENE_MAGIC ^ 1u;
    CFT_CHECK(t, cf_scene_validate(&s, 0, 0) == CF_ERR_ARG, "wrong magic: not CF_ERR_ARG");
    /* a scene with no magic and a bad field is an ARG error (magic first) */
    s.L = 0;
    CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_ARG && !strcmp(field, "magic"),
              "no magic and L=0: want CF_ERR_ARG on magic");
    CFT_CHECK(t, cf_scene_validate(0, &field, &why) == CF_ERR_ARG, "NULL scene: not CF_ERR_ARG");
    CFT_CHECK(t, cf_step(0) == CF_ERR_ARG && cf_run(0) == CF_ERR_ARG, "NULL sim: not CF_ERR_ARG");
}

/* A program compiled against another clayfilm.h passes its own CF_SCENE_MAGIC through the
 * cf_scene_default macro: one of a smaller struct, one of the same size but another layout
 * version, and the magic of the header before the magic carried either. Its scene must be
 * rejected with CF_ERR_ARG everywhere, and nothing but the magic may be written into it. */
static void test_other_header(cft *t)
{
    const uint32_t tag = 0x43000000u, version = CF_SCENE_LAYOUT << 16;
    const uint32_t other[3] = {tag | version | (uint32_t)(sizeof(cf_scene) - 8),
                               tag | ((CF_SCENE_LAYOUT - 1u) << 16) | (uint32_t)sizeof(cf_scene),
                               0x43465343u};
    union { cf_scene s; unsigned char b[sizeof(cf_scene) + 16]; } u;
    static double mem[8192];
    int i;
    CFT_REQUIRE(t, CF_SCENE_MAGIC == (tag | version | (uint32_t)sizeof(cf_scene)),
                "CF_SCENE_MAGIC = %#x does not carry the layout version and size",
                (unsigned)CF_SCENE_MAGIC);
    for (i = 0; i < 3; i++) {
        const char *field = 0, *why = 0;
        size_t bytes = 1, k, written = 0;
        cf_sim *sim = (cf_sim *)mem;
        memset(u.b, 0xa5, sizeof u.b);
        cf_scene_default_for(&u.s, other[i]);
        for (k = sizeof(uint32_t); k < sizeof u.b; k++) written += u.b[k] != 0xa5;
        CFT_CHECK(t, u.s.magic == other[i] && written == 0,
                  "magic %#x: cf_scene_default_for wrote %lu bytes past the magic (magic %#x)",
                  (unsigned)other[i], (unsigned long)written, (unsigned)u.s.magic);
        CFT_CHECK(t, cf_scene_validate(&u.s, &field, &why) == CF_ERR_ARG && !strcmp(field, "magic"),
                  "magic %#x: cf_scene_validate not CF_ERR_ARG on magic", (unsigned)other[i]);
        CFT_CHECK(t, why && strstr(why, "another clayfilm.h"),
                  "magic %#x: why '%s'", (unsigned)other[i], why ? why : "");
        CFT_CHECK(t, cf_workspace_bytes(&u.s, &bytes) == CF_ERR_ARG && bytes == 0,
                  "magic %#x: cf_workspace_bytes not CF_ERR_ARG", (unsigned)other[i]);
        CFT_CHECK(t, cf_init(&u.s, mem, sizeof mem, &sim) == CF_ERR_ARG && sim == 0,
                  "magic %#x: cf_init not CF_ERR_ARG", (unsigned)other[i]);
    }
}

/* ---- status codes of a run ------------------------------------------------------------- */

/* The tiny film L = 8, H = 1 cracks through at T = 7 (about 7e5 updates in all). */
static void tiny_scene(cf_scene *s)
{
    cft_film_scene(s, 8, 1);
}

static void stop_first_then_done(cft *t, cf_scene *s)
{
    ws w, ref;
    cf_result r;
    uint64_t h;
    int T;
    cf_status st;
    s->stop = CF_STOP_FIRST;
    CFT_REQUIRE(t, ws_open(&w, s, 0, 0) == CF_OK, "cf_init");
    st = cf_run(w.sim);
    CFT_CHECK(t, st == CF_OK, "stop=first run: %s", cf_status_name(st));
    cf_result_get(w.sim, &r);
    CFT_CHECK(t, cf_done(w.sim) == 1, "cf_done %d after cf_run, want 1 (clayfilm.h)",
              cf_done(w.sim));
    CFT_CHECK(t, r.t_crack > 0 || r.t_peel > 0, "stop=first ended with nothing completed");
    T = r.t_crack && r.t_peel ? (r.t_crack < r.t_peel ? r.t_crack : r.t_peel)
                              : (r.t_crack ? r.t_crack : r.t_peel);
    CFT_CHECK(t, r.steps == T, "stop=first: ran %d timesteps, first completion at %d", r.steps, T);
    /* after the end: CF_ERR_DONE, state untouched; cf_run is a no-op */
    h = r.hash;
    st = cf_step(w.sim);
    CFT_CHECK(t, st == CF_ERR_DONE, "cf_step after the end: %s, want CF_ERR_DONE",
              cf_status_name(st));
    CFT_CHECK(t, cf_step(w.sim) == CF_ERR_DONE, "second cf_step after the end");
    CFT_CHECK(t, cf_run(w.sim) == CF_OK, "cf_run after the end is not CF_OK");
    cf_result_get(w.sim, &r);
    CFT_CHECK(t, r.hash == h && r.steps == T, "cf_step after the end changed the state");

    /* the same scene with stop=dried, stepped to the same timestep, is in the same state:
     * stop=first changes when the run ends, nothing else */
    s->stop = CF_STOP_DRIED;
    CFT_REQUIRE(t, ws_open(&ref, s, 0, 0) == CF_OK, "cf_init");
    CFT_CHECK(t, cft_step_to(ref.sim, T) == 0, "stepping stop=dried");
    CFT_CHECK(t, !cf_done(ref.sim), "stop=dried done at T=%d", T);
    check_same_state(t, "stop=first vs stop=dried at the first completion", w.sim, ref.sim);
    if (t->verbose)
        printf("    stop=first: L=%d H=%d ended at T=%d (t_crack %d, t_peel %d)\n", s->L, s->H, T,
               r.t_crack, r.t_peel);
    ws_close(&w);
    ws_close(&ref);
}

static void test_done_and_stop_first(cft *t)
{
    cf_scene s;
    tiny_scene(&s);
    stop_first_then_done(t, &s);
}

static void test_done_and_stop_first_small(cft *t)
{
    cf_scene s;
    cft_small_film(&s);
    stop_first_then_done(t, &s);
}

/* The run needs exactly T_end timesteps: max_steps = T_end is enough, T_end - 1 is
 * CF_ERR_STEP_LIMIT after T_end - 1 timesteps, and the run does not go on past it. */
static void test_step_limit(cft *t)
{
    cf_scene s;
    ws w;
    cf_status st;
    cf_result r;
    int T_end;
    tiny_scene(&s);
    s.stop = CF_STOP_FIRST;
    CFT_REQUIRE(t, ws_open(&w, &s, 0, 0) == CF_OK, "cf_init");
    CFT_REQUIRE(t, cf_run(w.sim) == CF_OK, "reference run");
    T_end = w.sim->T;
    ws_close(&w);
    CFT_REQUIRE(t, T_end > 1, "reference run ended at T=%d", T_end);
    s.max_steps = T_end - 1;
    CFT_REQUIRE(t, ws_open(&w, &s, 0, 0) == CF_OK, "cf_init");
    st = cf_run(w.sim);
    cf_result_get(w.sim, &r);
    CFT_CHECK(t, st == CF_ERR_STEP_LIMIT, "max_steps=%d for a %d-step run: %s, want "
              "CF_ERR_STEP_LIMIT", s.max_steps, T_end, cf_status_name(st));
    CFT_CHECK(t, r.steps == T_end - 1 && !cf_done(w.sim), "steps %d, done %d", r.steps,
              cf_done(w.sim));
    st = cf_step(w.sim);
    CFT_CHECK(t, st == CF_ERR_STEP_LIMIT && w.sim->T == T_end - 1, "cf_step past the limit: %s, "
              "T %d", cf_status_name(st), w.sim->T);
    ws_close(&w);
    s.max_steps = T_end;
    CFT_REQUIRE(t, ws_open(&w, &s, 0, 0) == CF_OK, "cf_init");
    st = cf_run(w.sim);
    cf_result_get(w.sim, &r);
    CFT_CHECK(t, st == CF_OK && r.steps == T_end, "max_steps=%d for a %d-step run: %s, steps %d",
              T_end, T_end, cf_status_name(st), r.steps);
    ws_close(&w);
}

static void test_update_limit(cft *t)
{
    cf_scene s;
    ws w;
    cf_status st;
    cft_small_film(&s);
    s.max_updates = 10;
    CFT_REQUIRE(t, ws_open(&w, &s, 0, 0) == CF_OK, "cf_init");
    st = cf_step(w.sim);
    CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT, "max_updates=10: %s, want CF_ERR_UPDATE_LIMIT",
              cf_status_name(st));
    CFT_CHECK(t, w.sim->updates == 10, "max_updates=10: %lld updates done",
              (long long)w.sim->updates);
    /* the error sticks: the state is unrelaxed, so no later step may treat it as relaxed */
    st = cf_step(w.sim);
    CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT, "the step after a fault returned %s",
              cf_status_name(st));
    CFT_CHECK(t, w.sim->updates == 10 && w.sim->T == 1, "the step after a fault did work");
    CFT_CHECK(t, cf_run(w.sim) == CF_ERR_UPDATE_LIMIT, "cf_run after a fault did not fail");
    ws_close(&w);
}

/* ---- determinism ----------------------------------------------------------------------- */

static void test_determinism_quick(cft *t)
{
    cf_scene s;
    ws a, b;
    cf_result r1, r2;
    cft_small_film(&s);
    CFT_REQUIRE(t, ws_open(&a, &s, 0, 0x00) == CF_OK, "cf_init a");
    CFT_REQUIRE(t, ws_open(&b, &s, 3, 0xff) == CF_OK, "cf_init b");
    CFT_CHECK(t, cft_step_to(a.sim, 5) == 0 && cft_step_to(b.sim, 5) == 0, "stepping failed");
    CFT_CHECK(t, a.sim->n_breaks >= 2, "only %d breaks by T=5: the check would be weak",
              a.sim->n_breaks);
    check_same_state(t, "offset 0 zeroed vs offset 3 0xff-filled, T=5", a.sim, b.sim);
    /* the hash sees one more timestep */
    cf_result_get(a.sim, &r1);
    CFT_CHECK(t, cft_step_to(a.sim, 6) == 0, "step 6");
    cf_result_get(a.sim, &r2);
    CFT_CHECK(t, r1.hash != r2.hash, "hash unchanged by a timestep");
    CFT_CHECK(t, r2.hash == cf_state_hash(a.sim), "cf_result_get hash != cf_state_hash");
    ws_close(&a);
    ws_close(&b);
}

/* ---- whole runs, each criterion -------------------------------------------------------- */

/* A whole run to the dried state; with `twice`, a second run of the same scene in another
 * workspace (offset 5, filled with 0xa5) must end in the same state bit for bit. */
static void whole_run(cft *t, const char *what, cf_scene *s, int twice)
{
    ws w;
    cf_status st;
    cf_result r;
    const cf_break_event *ev;
    int n, sat;
    CFT_REQUIRE(t, ws_open(&w, s, 0, 0) == CF_OK, "%s: cf_init", what);
    st = cf_run(w.sim);
    CFT_REQUIRE(t, st == CF_OK, "%s: cf_run %s at T=%d", what, cf_status_name(st), w.sim->T);
    if (twice) {
        ws b;
        CFT_REQUIRE(t, ws_open(&b, s, 5, 0xa5) == CF_OK, "%s: cf_init (second workspace)", what);
        st = cf_run(b.sim);
        CFT_CHECK(t, st == CF_OK, "%s: second run %s", what, cf_status_name(st));
        check_same_state(t, "whole run, offset 0 zeroed vs offset 5 0xa5-filled", w.sim, b.sim);
        CFT_CHECK(t, ws_guards_intact(&w) && ws_guards_intact(&b), "%s: bytes outside a "
                  "workspace changed", what);
        ws_close(&b);
    }
    cf_result_get(w.sim, &r);
    ev = cf_breaks(w.sim, &n);
    CFT_CHECK(t, cf_done(w.sim), "%s: not done", what);
    CFT_CHECK(t, r.breaks > 0 && n == r.breaks, "%s: %d breaks (history %d)", what, r.breaks, n);
    CFT_CHECK(t, r.steps > 100, "%s: only %d timesteps", what, r.steps);
    /* stop=dried: drying saturated (the bottom layer lags (H-1) td) and the last timestep broke
     * nothing */
    sat = cf_dry_saturation_step(s->b, s->r, s->dry_tol) + (s->H - 1) * s->td;
    CFT_CHECK(t, r.steps >= sat, "%s: ended at T=%d before the bottom layer saturates at %d", what,
              r.steps, sat);
    CFT_CHECK(t, n == 0 || ev[n - 1].timestep < r.steps, "%s: the last timestep %d broke a spring",
              what, r.steps);
    /* (with full equilibrium at every timestep the small film only loses adhesion springs) */
    if (s->criterion == CF_CRIT_STAGNATION)
        CFT_CHECK(t, r.t_crack > 0 || r.t_peel > 0, "%s: neither crack nor peel", what);
    if (!w.sim->slip)
        CFT_CHECK(t, cft_substrate_at_rest(w.sim), "%s: no slip, but the substrate is not exactly at "
                  "(i, 0) after the run", what);
    if (s->criterion == CF_CRIT_FORCE)
        CFT_CHECK(t, w.sim->last_relax.fmax_last < s->ftol, "%s: force criterion ended with "
                  "fmax %.3e", what, w.sim->last_relax.fmax_last);
    else
        CFT_CHECK(t, w.sim->last_relax.fmax_last < s->ftol ||
                         fabs(w.sim->last_relax.fmax_last - w.sim->last_relax.fmax_prev) < s->ftol,
                  "%s: stagnation criterion does not hold at the end", what);
    if (t->verbose)
        printf("    %s: %d steps, %lld updates, %d breaks, outcome %s, t_crack %d t_peel %d, "
               "fmax %.3e, hash %016llx\n", what, r.steps, (long long)r.updates, r.breaks,
               cf_outcome_name(r.outcome), r.t_crack, r.t_peel, r.fmax,
               (unsigned long long)r.hash);
    ws_close(&w);
}

static void test_run_stagnation(cft *t)
{
    cf_scene s;
    cft_small_film(&s);
    whole_run(t, "L12 H3 stagnation", &s, 1);
}

static void test_run_force(cft *t)
{
    cf_scene s;
    cft_small_film(&s);
    s.criterion = CF_CRIT_FORCE;
    s.dt = 0.2;
    whole_run(t, "L12 H3 force dt=0.2", &s, 0);
}

/* stop=dried ends at the first timestep that is saturated AND breaks nothing. Make saturation
 * fall on a timestep that breaks a spring: the last break T_b of the run of s (found by a
 * first run), and a dry_tol that saturates the bottom layer exactly at T_b (dry_tol only moves
 * the end of the run, nothing before it). The run must go on to T_b + 1. */
static void dried_needs_quiet_step(cft *t, cf_scene s)
{
    ws w;
    int Tb, n, k;
    double dmin, lo, hi;
    CFT_REQUIRE(t, ws_open(&w, &s, 0, 0) == CF_OK, "cf_init");
    CFT_REQUIRE(t, cft_step_to(w.sim, 45) == 0, "first run");
    CFT_REQUIRE(t, w.sim->n_breaks > 0, "no breaks");
    Tb = w.sim->history[w.sim->n_breaks - 1].timestep;
    ws_close(&w);
    n = Tb - (s.H - 1) * s.td; /* the bottom layer's drying step at T_b */
    CFT_REQUIRE(t, Tb < 40 && n > 1, "set-up: last break at T=%d", Tb);
    dmin = cf_dry_min(s.b, s.r);
    lo = cf_dry_length(s.b, s.r, n) - dmin;
    hi = cf_dry_length(s.b, s.r, n - 1) - dmin;
    s.dry_tol = 0.5 * (lo + hi);
    CFT_REQUIRE(t, cf_dry_saturation_step(s.b, s.r, s.dry_tol) == n, "set-up: saturation step %d, "
                "want %d", cf_dry_saturation_step(s.b, s.r, s.dry_tol), n);
    CFT_REQUIRE(t, ws_open(&w, &s, 0, 0) == CF_OK, "cf_init");
    CFT_REQUIRE(t, cf_run(w.sim) == CF_OK, "second run");
    k = w.sim->n_breaks;
    CFT_CHECK(t, k > 0 && w.sim->history[k - 1].timestep == Tb, "second run: last break at T=%d, "
              "first run's at %d", k ? w.sim->history[k - 1].timestep : 0, Tb);
    CFT_CHECK(t, w.sim->T == Tb + 1, "saturated at T=%d, which broke a spring: the run must end "
              "at T=%d (the next quiet timestep), ended at %d", Tb, Tb + 1, w.sim->T);
    ws_close(&w);
}

static void test_dried_needs_quiet_step(cft *t)
{
    cf_scene s;
    cft_small_film(&s);
    dried_needs_quiet_step(t, s);
}

/* A film of 6 x 2 whose every relaxation is 400 updates (fixed_updates): it cracks at T = 8
 * and peels at T = 24 in a few milliseconds, so the stop rules can be checked in the quick
 * tier (the runs above check them on relaxed films). */
static void quick_film(cf_scene *s)
{
    cft_film_scene(s, 6, 2);
    s->S2 = 0.01;
    s->fixed_updates = 400;
}

static void test_dried_needs_quiet_step_quick(cft *t)
{
    cf_scene s;
    quick_film(&s);
    dried_needs_quiet_step(t, s);
}

/* A timestep in which no natural length changes does not relax (docs/model.md, open choices
 * 14 and 31: skipped even with fixed_updates). L = 4, H = 1, adhesion_dries, td = 600: layer 1
 * (the top row and nothing else) is at drying step T, the adhesion layer at step T - 600, and
 * nothing breaks (S1 = S2 = 1e6). Layer 1's d_n - d_min ~ 0.3 r^-n falls below an ulp of d_min
 * near n = 370, well before 600: from about n = 350 on, d_n stands still on some steps (it rounds
 * to the same double) and then for good, so until T = 600 many timesteps change nothing. With
 * fixed_updates = 1 every relaxation is exactly one update, so each cf_step must add one update
 * when the law (cf_dry_length at the two layers' steps) says a length changed and none when it
 * says none did; the run ends, dried, at T = 600 + 157 (the saturation step of 1e-7). */
static void test_quiet_timestep_skips_relaxation(cft *t)
{
    cf_scene s;
    ws w;
    int T, quiet = 0, wrong = 0;
    cft_film_scene(&s, 4, 1);
    s.adhesion_dries = 1;
    s.td = 600;
    s.S1 = s.S2 = 1e6;
    s.fixed_updates = 1;
    CFT_REQUIRE(t, ws_open(&w, &s, 0, 0) == CF_OK, "cf_init");
    for (T = 1; !cf_done(w.sim); T++) {
        const int64_t before = w.sim->updates;
        const int changed =
            cf_dry_length(s.b, s.r, T) != cf_dry_length(s.b, s.r, T - 1) ||
            cf_dry_length(s.b, s.r, T - s.td) != cf_dry_length(s.b, s.r, T - s.td - 1);
        CFT_REQUIRE(t, cf_step(w.sim) == CF_OK && w.sim->T == T, "cf_step at T = %d", T);
        if (!changed) quiet++;
        if (w.sim->updates - before != (changed ? 1 : 0) && wrong++ < 3)
            CFT_CHECK(t, 0, "T = %d: %lld updates, want %d (a length changed: %d)", T,
                      (long long)(w.sim->updates - before), changed ? 1 : 0, changed);
    }
    CFT_CHECK(t, wrong == 0, "%d timesteps with the wrong number of updates", wrong);
    CFT_CHECK(t, w.sim->T == 600 + 157 && w.sim->n_breaks == 0, "ended at T = %d with %d breaks, "
              "want T = 757 and none", w.sim->T, w.sim->n_breaks);
    CFT_CHECK(t, quiet > 100, "set-up: only %d quiet timesteps", quiet);
    ws_close(&w);
}

/* Under breaks = until_stable a timestep ends relaxed: each break is followed by a relaxation,
 * so after the last one nothing has changed since a relaxation (dirty 0, white box) and the next
 * timestep relaxes only if drying changes a length. A 6 x 2 film with S1 = S2 = 1e-9 breaks
 * more than one spring in its first timestep. */
static void test_until_stable_ends_relaxed(cft *t)
{
    cf_scene s;
    ws w;
    cft_film_scene(&s, 6, 2);
    s.S1 = s.S2 = 1e-9;
    s.breaks = CF_BREAK_UNTIL_STABLE;
    CFT_REQUIRE(t, ws_open(&w, &s, 0, 0) == CF_OK, "cf_init");
    CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "cf_step");
    CFT_REQUIRE(t, w.sim->n_breaks > 1, "set-up: %d breaks in timestep 1", w.sim->n_breaks);
    CFT_CHECK(t, w.sim->dirty == 0, "timestep 1 broke %d springs and relaxed after each, but "
              "left the state marked as changed since", w.sim->n_breaks);
    ws_close(&w);
}

/* t_crack, t_peel and t_hcrack are the first timesteps at which each condition holds (clayfilm.h
 * cf_result; docs/model.md, Outcomes), looked at when a spring breaks. A 6 x 2 film with
 * S1 = S2 = 1e-9 breaks one spring at T = 1: one broken spring neither splits the film, nor
 * lifts it, nor cuts a piece off row 1, so all three stay 0. The same film with the six
 * vertical springs between rows 1 and 2 broken by hand before T = 1: its break at T = 1 finds
 * the top row cut off (a horizontal crack), so t_hcrack = 1 and the others 0. */
static void test_completion_times_first_break(cft *t)
{
    int c, i;
    for (c = 0; c < 2; c++) {
        cf_scene s;
        ws w;
        cf_result r;
        cft_film_scene(&s, 6, 2);
        s.S1 = s.S2 = 1e-9;
        CFT_REQUIRE(t, ws_open(&w, &s, 0, 0) == CF_OK, "cf_init");
        if (c)
            for (i = 0; i < 6; i++) cft_break_by_hand(w.sim, cft_v_index(6, 2, i, 1));
        CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "cf_step");
        cf_result_get(w.sim, &r);
        CFT_REQUIRE(t, r.breaks == 1, "set-up: %d breaks at T = 1, want 1", r.breaks);
        CFT_CHECK(t, r.t_crack == 0 && r.t_peel == 0 && r.t_hcrack == (c ? 1 : 0),
                  "%s: t_crack %d, t_peel %d, t_hcrack %d, want 0, 0, %d",
                  c ? "top row cut off by hand" : "intact film", r.t_crack, r.t_peel,
                  r.t_hcrack, c ? 1 : 0);
        ws_close(&w);
    }
}

/* stop = both ends at the later of t_crack and t_peel, not at the first; stop = dried goes on. */
static void test_stop_both_quick(cft *t)
{
    cf_scene s;
    ws w;
    cf_result r;
    quick_film(&s);
    s.stop = CF_STOP_BOTH;
    CFT_REQUIRE(t, ws_open(&w, &s, 0, 0) == CF_OK, "cf_init");
    CFT_REQUIRE(t, cf_run(w.sim) == CF_OK, "cf_run");
    cf_result_get(w.sim, &r);
    /* clayfilm.h: cf_done is 1 when the run has ended by its stop rule */
    CFT_CHECK(t, cf_done(w.sim) == 1, "stop=both: cf_done %d, want 1", cf_done(w.sim));
    ws_close(&w);
    CFT_REQUIRE(t, r.t_crack > 0 && r.t_peel > 0 && r.t_crack != r.t_peel,
                "set-up: t_crack %d, t_peel %d (want both, apart)", r.t_crack, r.t_peel);
    CFT_CHECK(t, r.steps == (r.t_crack > r.t_peel ? r.t_crack : r.t_peel),
              "stop=both: %d steps, t_crack %d, t_peel %d", r.steps, r.t_crack, r.t_peel);
    s.stop = CF_STOP_DRIED;
    CFT_REQUIRE(t, ws_open(&w, &s, 0, 0) == CF_OK, "cf_init");
    CFT_REQUIRE(t, cf_run(w.sim) == CF_OK, "cf_run");
    CFT_CHECK(t, w.sim->T > r.steps, "stop=dried ended at T=%d, as stop=both", w.sim->T);
    CFT_CHECK(t, cf_done(w.sim) == 1, "stop=dried: cf_done %d, want 1", cf_done(w.sim));
    ws_close(&w);
}

/* A relaxation that fails after a break (breaks = until_stable) fails the timestep, and the
 * error sticks. White box: the drying and its relaxation of timestep T_b (the first with a
 * break) are done by hand before cf_step with max_updates 1, so that the step finds nothing
 * to dry or relax (the state is clean) and only the relaxation after the break hits the cap. */
static void test_break_relax_fails(cft *t)
{
    cf_scene s;
    ws w;
    int Tb = 0, sat;
    quick_film(&s);
    s.fixed_updates = 0; /* relax to the criterion: the cap of 1 then cuts a relaxation short */
    s.criterion = CF_CRIT_FORCE;
    s.dt = 0.2;
    s.breaks = CF_BREAK_UNTIL_STABLE;
    CFT_REQUIRE(t, ws_open(&w, &s, 0, 0) == CF_OK, "cf_init");
    while (w.sim->n_breaks == 0 && w.sim->T < 40) CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "step");
    Tb = w.sim->T;
    ws_close(&w);
    CFT_REQUIRE(t, Tb > 1 && Tb < 40, "set-up: first break at T=%d", Tb);
    CFT_REQUIRE(t, ws_open(&w, &s, 0, 0) == CF_OK, "cf_init");
    CFT_REQUIRE(t, cft_step_to(w.sim, Tb - 1) == 0, "steps to T=%d", Tb - 1);
    (void)cfi_drying_apply(w.sim, Tb, &sat);
    CFT_REQUIRE(t, cfi_relax(w.sim) == CF_OK, "the relaxation of T=%d by hand", Tb);
    w.sim->dirty = 0;
    w.sim->sc.max_updates = 1;
    {
        const int64_t before = w.sim->updates;
        const cf_status st = cf_step(w.sim);
        CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT, "T=%d with max_updates 1: %s, want %s", Tb,
                  cf_status_name(st), cf_status_name(CF_ERR_UPDATE_LIMIT));
        CFT_CHECK(t, w.sim->n_breaks > 0 && w.sim->updates - before <= 1,
                  "the step broke %d springs in %lld updates: want a break, then the one update "
                  "the cap allows", w.sim->n_breaks, (long long)(w.sim->updates - before));
        CFT_CHECK(t, cf_step(w.sim) == st && w.sim->error == st, "the error does not stick");
    }
    ws_close(&w);
}

static void test_stop_both(cft *t)
{
    cf_scene s;
    ws w;
    cf_result r;
    cft_small_film(&s);
    s.S2 = 0.01; /* cracks at T=5, peels at T=17 */
    s.stop = CF_STOP_BOTH;
    CFT_REQUIRE(t, ws_open(&w, &s, 0, 0) == CF_OK, "cf_init");
    CFT_REQUIRE(t, cf_run(w.sim) == CF_OK, "cf_run");
    cf_result_get(w.sim, &r);
    CFT_CHECK(t, r.t_crack > 0 && r.t_peel > 0, "stop=both ended without both: %d %d", r.t_crack,
              r.t_peel);
    CFT_CHECK(t, r.t_crack != r.t_peel, "the scene was meant to complete them apart");
    CFT_CHECK(t, r.steps == (r.t_crack > r.t_peel ? r.t_crack : r.t_peel), "stop=both: %d steps, "
              "t_crack %d, t_peel %d", r.steps, r.t_crack, r.t_peel);
    CFT_CHECK(t, r.outcome == (r.t_crack < r.t_peel ? CF_OUTCOME_CRACK : CF_OUTCOME_PEEL),
              "outcome %s", cf_outcome_name(r.outcome));
    ws_close(&w);
    /* stop=first on the peel-first scene ends at t_peel */
    cft_small_film(&s);
    s.S1 = 1.0;
    s.S2 = 0.02;
    s.stop = CF_STOP_FIRST;
    CFT_REQUIRE(t, ws_open(&w, &s, 0, 0) == CF_OK, "cf_init");
    CFT_REQUIRE(t, cf_run(w.sim) == CF_OK, "cf_run");
    cf_result_get(w.sim, &r);
    CFT_CHECK(t, r.t_peel > 0 && r.t_crack == 0 && r.steps == r.t_peel &&
                     r.outcome == CF_OUTCOME_PEEL,
              "stop=first, peel scene: steps %d t_peel %d t_crack %d outcome %s", r.steps,
              r.t_peel, r.t_crack, cf_outcome_name(r.outcome));
    ws_close(&w);
}

/* ---- the keys of the readings (docs/model.md, open choices 30-35) ------------------------ */

/* The keys that select a reading of the paper: their defaults are the behaviour without them, a
 * scene file sets each, and a bad value is refused naming the key (file:line and the allowed
 * range from the reader, the field from cf_scene_validate). */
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

/* The kernel's max node force squared is the largest f2 = Fx^2 + Fy^2 of a free node whenever
 * every f2 is finite, however large (forces.c, fmax_of: it reproduces the scalar formulation),
 * and a finite force beyond the limit is divergence, never NaN (forces.h, cfi_check_force).
 * A 10 x 1 film (L >= NARROW: the chunked path; its top row is row 1, one row_chunk over
 * columns 1..8) with node (0, 1) moved to x = X = 1.34e154 (X^2 = 1.7956e308, below DBL_MAX)
 * and its horizontal spring broken: its adhesion spring, of length fl(sqrt(X^2 + 1)) = X, has
 * c = (X - 1) / X = 1 and pulls it by (-X, -1), so f2 = X^2 (+ 1, lost). Node (9, 1) moved by
 * -1e152 in x pulls on its left and adhesion springs with about 1e152 each: f2 about 1e304 and
 * 4e304, the sum of all f2 still finite. So the answer is X^2 and the status CF_ERR_DIVERGED.
 * The spring forces sit so that a ninth lane of the top-row chunk (node (9, 1) read with the
 * first adhesion spring as its right spring) would find a force of X + 2e152, beyond
 * sqrt(DBL_MAX) = 1.3408e154: an infinite f2 in a lane that is no node. */
static void test_kernel_fmax_near_overflow(cft *t)
{
    const int L = 10;
    const double X = 1.34e154;
    cf_scene s;
    cft_sim w;
    cf_sim *sim;
    double f2, f, want = 0.0;
    cf_status st;
    int n;
    cft_film_scene(&s, L, 1);
    sim = cft_sim_open(&w, &s);
    CFT_REQUIRE(t, sim != NULL, "init");
    cft_break_by_hand(sim, cft_h_index(L, 0, 1));
    sim->x[cft_node(L, 0, 1)] = X;
    sim->x[cft_node(L, L - 1, 1)] = (double)(L - 1) - 1e152;
    st = cfi_evaluate(sim, &f2, &f);
    for (n = L; n < sim->nodes; n++) {
        const double g2 = sim->fx[n] * sim->fx[n] + sim->fy[n] * sim->fy[n];
        want = g2 > want ? g2 : want;
    }
    CFT_REQUIRE(t, sim->fx[cft_node(L, 0, 1)] == -X && sim->fy[cft_node(L, 0, 1)] == -1.0 &&
                       want == X * X && X * X <= DBL_MAX,
                "not the state meant: node (0, 1) force (%g, %g), max f2 %g",
                sim->fx[cft_node(L, 0, 1)], sim->fy[cft_node(L, 0, 1)], want);
    CFT_CHECK(t, f2 == want && st == CF_ERR_DIVERGED,
              "max node force squared %g (want %g, the largest f2), status %s (want diverged)",
              f2, want, cf_status_name(st));
    cft_sim_close(&w);
}

void suite_engine(cft *t)
{
    cft_run(t, "engine/workspace_exact_size", CFT_QUICK, test_workspace_size);
    cft_run(t, "engine/kernel_fmax_near_overflow", CFT_QUICK, test_kernel_fmax_near_overflow);
    cft_run(t, "engine/workspace_largest_lattice", CFT_QUICK, test_workspace_large);
    cft_run(t, "engine/validate_every_field", CFT_QUICK, test_validate_ranges);
    cft_run(t, "engine/scene_defaults_documented", CFT_QUICK, test_scene_defaults_documented);
    cft_run(t, "engine/no_magic_is_arg_error", CFT_QUICK, test_no_magic);
    cft_run(t, "engine/other_header_is_arg_error", CFT_QUICK, test_other_header);
    cft_run(t, "engine/stop_first_then_done", CFT_QUICK, test_done_and_stop_first);
    cft_run(t, "engine/max_steps_limit", CFT_QUICK, test_step_limit);
    cft_run(t, "engine/max_updates_limit", CFT_QUICK, test_update_limit);
    cft_run(t, "engine/determinism_5_steps", CFT_QUICK, test_determinism_quick);
    cft_run(t, "engine/reading_keys", CFT_QUICK, test_keys);
    cft_run(t, "engine/stop_both_L6H2_fixed_updates", CFT_QUICK, test_stop_both_quick);
    cft_run(t, "engine/dried_needs_a_quiet_timestep_L6H2", CFT_QUICK,
            test_dried_needs_quiet_step_quick);
    cft_run(t, "engine/break_relax_failure_sticks", CFT_QUICK, test_break_relax_fails);
    cft_run(t, "engine/quiet_timestep_skips_relaxation", CFT_QUICK,
            test_quiet_timestep_skips_relaxation);
    cft_run(t, "engine/until_stable_ends_relaxed", CFT_QUICK, test_until_stable_ends_relaxed);
    cft_run(t, "engine/completion_times_first_break", CFT_QUICK,
            test_completion_times_first_break);
    cft_run(t, "engine/stop_first_L12H3_then_done", CFT_FULL, test_done_and_stop_first_small);
    cft_run(t, "engine/run_L12H3_stagnation_twice", CFT_FULL, test_run_stagnation);
    cft_run(t, "engine/run_L12H3_force_dt0.2", CFT_FULL, test_run_force);
    cft_run(t, "engine/stop_both_and_peel_first", CFT_FULL, test_stop_both);
    cft_run(t, "engine/dried_needs_a_quiet_timestep", CFT_FULL, test_dried_needs_quiet_step);
}
