/* util.c - the helpers of util.h, shared by the test files. */
#define _POSIX_C_SOURCE 200809L /* mkdir, WEXITSTATUS */
#include "util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "scene_file.h"

/* ---- files and the CLI -------------------------------------------------------------------- */

long cft_slurp(const char *path, char *buf, size_t cap)
{
    FILE *f = fopen(path, "rb");
    size_t n;
    buf[0] = '\0';
    if (!f) return -1;
    n = fread(buf, 1, cap - 1, f);
    buf[n] = '\0';
    fclose(f);
    return (long)n;
}

int cft_write_bytes(const char *path, const void *bytes, size_t n)
{
    FILE *f = fopen(path, "wb");
    int ok;
    if (!f) return -1;
    ok = fwrite(bytes, 1, n, f) == n;
    return fclose(f) == 0 && ok ? 0 : -1;
}

int cft_write_text(const char *path, const char *text)
{
    return cft_write_bytes(path, text, strlen(text));
}

int cft_count_lines(const char *s)
{
    int n = 0;
    for (; *s; s++) n += *s == '\n';
    return n;
}

int cft_fresh_dir(const char *dir)
{
    char cmd[1200];
    mkdir("build", 0777);
    mkdir(CFT_TMP, 0777);
    /* quoted: the path comes from the build directory's name */
    if (snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s'", dir, dir) >= (int)sizeof cmd)
        return -1;
    return system(cmd) == 0 ? 0 : -1;
}

int cft_exit_status(int rc) { return rc != -1 && WIFEXITED(rc) ? WEXITSTATUS(rc) : -1; }

int cft_cli(const char *dir, const char *args)
{
    char cmd[8192];
    if (snprintf(cmd, sizeof cmd, "%s %s </dev/null >%s/stdout.txt 2>%s/stderr.txt",
                 cft_clayfilm(), args, dir, dir) >= (int)sizeof cmd)
        return -1;
    return cft_exit_status(system(cmd));
}

/* ---- scenes ------------------------------------------------------------------------------- */

void cft_film_scene(cf_scene *s, int L, int H)
{
    cf_scene_default(s);
    s->L = L;
    s->H = H;
}

void cft_small_film(cf_scene *s) { cft_film_scene(s, 12, 3); }

int cft_load_scene(const char *path, cf_scene *s)
{
    char err[512];
    cf_scene_default(s);
    return scene_load(path, s, err, sizeof err);
}

int cft_load_golden(const char *name, cf_scene *s)
{
    char path[256];
    if (snprintf(path, sizeof path, "golden/%s.scene", name) >= (int)sizeof path) return -1;
    return cft_load_scene(path, s);
}

/* ---- the lattice -------------------------------------------------------------------------- */

int cft_node(int L, int i, int j) { return j * L + i; }
int cft_h_index(int L, int i, int j) { return (j - 1) * (L - 1) + i; }
int cft_v_index(int L, int H, int i, int j) { return H * (L - 1) + j * L + i; }

void cft_break_by_hand(cf_sim *sim, int s)
{
    sim->broken[s] = 1;
    sim->k[s] = 0.0;
}

void cft_dry_top_row(cf_sim *sim, double l)
{
    int i;
    for (i = 0; i < sim->L - 1; i++) sim->l0[cft_h_index(sim->L, i, sim->H)] = l;
}

/* ---- runs and their comparison ------------------------------------------------------------ */

int cft_same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* One loop with a single accumulator: gcc 12's aarch64 vectoriser crashes on a loop that feeds
 * two fmax reductions chosen by a condition. */
double cft_max_distance(const double *ax, const double *ay, const double *bx, const double *by,
                        int from, int to)
{
    double m = 0.0;
    int i;
    for (i = from; i < to; i++) m = fmax(m, fmax(fabs(ax[i] - bx[i]), fabs(ay[i] - by[i])));
    return m;
}

double cft_max_dx(const cf_sim *a, const cf_sim *b)
{
    return cft_max_distance(a->x, a->y, b->x, b->y, 0, a->nodes);
}

/* The spans of cft_fixed_arrays_copy, in its order: l0, k, broken, the substrate's x and y. */
static int fixed_spans(const cf_sim *sim, const unsigned char *at[5], size_t len[5])
{
    const size_t springs = (size_t)sim->springs, row = (size_t)sim->L * sizeof(double);
    at[0] = (const unsigned char *)sim->l0, len[0] = springs * sizeof(double);
    at[1] = (const unsigned char *)sim->k, len[1] = springs * sizeof(double);
    at[2] = sim->broken, len[2] = springs;
    at[3] = (const unsigned char *)sim->x, len[3] = row;
    at[4] = (const unsigned char *)sim->y, len[4] = row;
    return 5;
}

unsigned char *cft_fixed_arrays_copy(const cf_sim *sim)
{
    const unsigned char *at[5];
    size_t len[5], total = 0, off = 0;
    int i, n = fixed_spans(sim, at, len);
    unsigned char *copy;
    for (i = 0; i < n; i++) total += len[i];
    copy = (unsigned char *)malloc(total);
    if (!copy) return NULL;
    for (i = 0; i < n; off += len[i], i++) memcpy(copy + off, at[i], len[i]);
    return copy;
}

int cft_fixed_arrays_same(const cf_sim *sim, const unsigned char *copy)
{
    const unsigned char *at[5];
    size_t len[5], off = 0;
    int i, n = fixed_spans(sim, at, len);
    for (i = 0; i < n; off += len[i], i++)
        if (memcmp(copy + off, at[i], len[i])) return 0;
    return 1;
}

int cft_step_to(cf_sim *sim, int T)
{
    while (sim->T < T && !cf_done(sim)) {
        const cf_status st = cf_step(sim);
        if (st != CF_OK) return (int)st;
    }
    return 0;
}

int cft_substrate_at_rest(const cf_sim *sim)
{
    const double *x = cf_positions_x(sim), *y = cf_positions_y(sim);
    int i;
    for (i = 0; i < sim->L; i++)
        if (!cft_same_bits(x[i], (double)i) || !cft_same_bits(y[i], 0.0)) return 0;
    return 1;
}

double cft_energy(const cf_sim *sim)
{
    double e = 0.0;
    int s, a, b;
    for (s = 0; s < sim->springs; s++) {
        double dx, dy, len;
        cfi_spring_nodes(sim, s, &a, &b);
        dx = sim->x[b] - sim->x[a];
        dy = sim->y[b] - sim->y[a];
        len = sqrt(dx * dx + dy * dy);
        e += 0.5 * sim->k[s] * (len - sim->l0[s]) * (len - sim->l0[s]);
    }
    return e;
}

double cft_max_force_from_positions(const cf_sim *sim)
{
    const int nn = sim->nodes;
    double *gx = calloc((size_t)nn, sizeof *gx), *gy = calloc((size_t)nn, sizeof *gy);
    double m = 0.0;
    int s, a, b, n;
    if (!gx || !gy) {
        free(gx);
        free(gy);
        return HUGE_VAL;
    }
    for (s = 0; s < sim->springs; s++) {
        double dx, dy, len, c;
        if (sim->broken[s]) continue;
        cfi_spring_nodes(sim, s, &a, &b);
        dx = sim->x[b] - sim->x[a];
        dy = sim->y[b] - sim->y[a];
        len = hypot(dx, dy);
        c = (sim->k[s] * (len - sim->l0[s])) / len;
        gx[a] += c * dx;
        gy[a] += c * dy;
        gx[b] -= c * dx;
        gy[b] -= c * dy;
    }
    for (n = sim->L; n < nn; n++) m = fmax(m, hypot(gx[n], gy[n]));
    free(gx);
    free(gy);
    return m;
}

uint64_t cft_lcg_next(uint64_t *state)
{
    *state = *state * 6364136223846793005ull + 1442695040888963407ull;
    return *state;
}

double cft_lcg_uniform(uint64_t *state)
{
    return (double)(cft_lcg_next(state) >> 11) * (1.0 / 9007199254740992.0);
}

/* ---- one relaxation by hand --------------------------------------------------------------- */

cf_sim *cft_relax_t1(cft_sim *w, const cf_scene *s, cf_status *st)
{
    cf_sim *sim = cft_sim_open(w, s);
    int saturated;
    *st = CF_ERR_WORKSPACE;
    if (!sim) return NULL;
    sim->T = 1;
    cfi_drying_apply(sim, 1, &saturated);
    *st = cfi_relax(sim);
    return sim;
}

int64_t cft_t1_updates(const cf_scene *s, cf_status *st, cf_relax_record *rec)
{
    cft_sim w;
    cf_sim *sim = cft_relax_t1(&w, s, st);
    int64_t n;
    memset(rec, 0, sizeof *rec);
    if (!sim) return -1;
    *rec = sim->last_relax;
    n = sim->last_relax.updates;
    cft_sim_close(&w);
    return n;
}

int64_t cft_equilibrium(cf_solver solver, int flow_m, double ftol, double **x, double **y,
                        double *fmax)
{
    cf_scene s;
    cft_sim r;
    int64_t evals = -1;
    cf_scene_default(&s);
    s.criterion = CF_CRIT_FORCE;
    s.ftol = ftol;
    s.solver = solver;
    s.flow_m = flow_m;
    *x = *y = NULL;
    if (!cft_sim_open(&r, &s)) return -1;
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
    cft_sim_close(&r);
    return evals;
}

/* ---- solvers of criterion force only ------------------------------------------------------ */

void cft_check_equilibrium(cft *t, cf_solver solver, const char *name, int64_t max_evals)
{
    double *fx, *fy, *sx, *sy, f_flow = 0.0, f = 0.0, dx;
    const int nodes = 9 * 20; /* (H + 1) L of the default scene */
    const int64_t ef = cft_equilibrium(CF_SOLVER_FLOW, 9999, 1e-11, &fx, &fy, &f_flow);
    const int64_t es = cft_equilibrium(solver, 100, 1e-11, &sx, &sy, &f);
    if (ef < 0 || es < 0) {
        CFT_CHECK(t, 0, "%s: relaxation failed (flow %lld, %s %lld)", name, (long long)ef, name,
                  (long long)es);
    } else {
        dx = cft_max_distance(sx, sy, fx, fy, 0, nodes);
        if (t->verbose)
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

void cft_check_small_force(cft *t, cf_solver solver, const char *name, uint64_t hash)
{
    static const int times[] = {9, 10, 11, 12, 13, 17, 24};
    cf_scene s;
    cft_sim r;
    cf_result res;
    int i, ok = 1;
    CFT_REQUIRE(t, cft_load_golden("small_force", &s) == 0, "cannot load small_force");
    s.solver = solver;
    CFT_REQUIRE(t, cft_sim_open(&r, &s), "init");
    CFT_CHECK(t, cf_run(r.sim) == CF_OK, "%s: run failed", name);
    cf_result_get(r.sim, &res);
    if (t->verbose)
        printf("    %s: hash %016llx, %lld evaluations, %d breaks\n", name,
               (unsigned long long)res.hash, (long long)res.updates, res.breaks);
    CFT_CHECK(t, res.hash == hash, "%s: hash %016llx, pinned %016llx", name,
              (unsigned long long)res.hash, (unsigned long long)hash);
    ok = r.sim->n_breaks == 7 && r.sim->T == 159;
    for (i = 0; ok && i < 7; i++)
        ok = r.sim->history[i].timestep == times[i] &&
             cfi_spring_kind_of(r.sim, r.sim->history[i].spring) == CF_SPRING_ADHESION;
    CFT_CHECK(t, ok, "%s: %d breaks, %d timesteps: not the paper's 7 adhesion breaks at T = 9, "
                     "10, 11, 12, 13, 17, 24 in 159 timesteps", name, r.sim->n_breaks, r.sim->T);
    cft_sim_close(&r);
}

void cft_check_force_only(cft *t, cf_solver solver, const char *name, int scratch_arrays)
{
    cf_scene s;
    cft_sim r;
    const char *field, *why;
    size_t paper, bytes;
    cf_scene_default(&s);
    s.solver = solver; /* default criterion: stagnation */
    CFT_CHECK(t, cf_scene_validate(&s, &field, &why) == CF_ERR_RANGE &&
                     !strcmp(field, "criterion") && strstr(why, "solver fire, cg or newton"),
              "%s with stagnation accepted", name);
    s.criterion = CF_CRIT_FORCE;
    CFT_CHECK(t, cf_scene_validate(&s, 0, 0) == CF_OK, "%s, force rejected", name);
    s.vth = 1e-4;
    CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE && !strcmp(field, "vth"),
              "%s with slip accepted", name);
    s.vth = HUGE_VAL; /* no slip */
    s.fixed_updates = 5;
    CFT_CHECK(t, cf_scene_validate(&s, &field, 0) == CF_ERR_RANGE &&
                     !strcmp(field, "fixed_updates"),
              "%s with fixed_updates accepted", name);
    s.fixed_updates = 0;
    s.max_updates = 20; /* far too few for an equilibrium */
    CFT_REQUIRE(t, cft_sim_open(&r, &s), "init");
    CFT_CHECK(t, cf_step(r.sim) == CF_ERR_UPDATE_LIMIT && r.sim->last_relax.updates == 20,
              "%s: evaluation cap 20 not an update-limit error after 20", name);
    cft_sim_close(&r);
    s.max_updates = 1000000000;
    CFT_REQUIRE(t, cft_sim_open(&r, &s), "init");
    r.sim->x[s.L + 3] = strtod("nan", 0); /* white-box: a NaN position in row 1 */
    CFT_CHECK(t, cf_step(r.sim) == CF_ERR_NAN, "%s: NaN position not CF_ERR_NAN", name);
    cft_sim_close(&r);
    cf_scene_default(&s);
    s.criterion = CF_CRIT_FORCE;
    CFT_REQUIRE(t, cf_workspace_bytes(&s, &paper) == CF_OK, "workspace");
    s.solver = solver; /* 9 * 20 nodes: 1440 bytes, a multiple of 16, per array */
    CFT_CHECK(t, cf_workspace_bytes(&s, &bytes) == CF_OK &&
                     bytes == paper + (size_t)scratch_arrays * 1440,
              "%s workspace %zu, want paper's %zu + %d * 1440", name, bytes, paper,
              scratch_arrays);
}

int cft_check_perturbed(cft *t, cf_solver solver, const char *name, int count, double amp,
                        int64_t max_evals)
{
    cf_scene s;
    cft_sim w;
    unsigned char *ck;
    size_t n = 0;
    uint64_t seed = 20261217;
    int k, i, ok = 0, capped = 0, bad = 0;
    int64_t evals = 0;
    cft_film_scene(&s, 8, 2);
    s.S2 = 0.01;
    s.solver = solver;
    s.criterion = CF_CRIT_FORCE;
    s.ftol = 1e-9;
    s.max_updates = 5000;
    if (!cft_sim_open(&w, &s)) {
        CFT_CHECK(t, 0, "%s: init", name);
        return 0;
    }
    for (k = 0; k < 12 && cf_step(w.sim) == CF_OK; k++) continue;
    ck = (k == 12 && cf_checkpoint_bytes(w.sim, &n) == CF_OK) ? malloc(n) : NULL;
    if (!ck || cf_checkpoint_save(w.sim, ck, n, NULL) != CF_OK) {
        CFT_CHECK(t, 0, "%s: set-up (12 timesteps, then a checkpoint) failed at T = %d", name,
                  w.sim->T);
        free(ck);
        cft_sim_close(&w);
        return 0;
    }
    for (k = 0; k < count; k++) {
        cf_status st;
        double f;
        int64_t before;
        if (cf_checkpoint_restore(w.sim, ck, n) != CF_OK) { bad++; continue; }
        for (i = w.sim->L; i < w.sim->nodes; i++) {
            w.sim->x[i] += amp * (2.0 * cft_lcg_uniform(&seed) - 1.0);
            w.sim->y[i] += amp * (2.0 * cft_lcg_uniform(&seed) - 1.0);
        }
        before = w.sim->updates;
        st = cfi_relax(w.sim);
        f = cft_max_force_from_positions(w.sim);
        evals += w.sim->updates - before;
        if (st == CF_OK && f < s.ftol) ok++;
        else if (st == CF_ERR_UPDATE_LIMIT && w.sim->last_relax.updates <= s.max_updates) capped++;
        else {
            if (!bad)
                printf("    %s: perturbed state %d: %s, fmax %.3e after %lld evaluations\n", name,
                       k, cf_status_name(st), f, (long long)(w.sim->updates - before));
            bad++;
        }
    }
    if (t->verbose)
        printf("    %s: %d perturbed states (amplitude %g): %d relaxed, %d at the cap, %d other, "
               "%lld evaluations\n", name, count, amp, ok, capped, bad, (long long)evals);
    CFT_CHECK(t, evals <= max_evals, "%s: %lld evaluations for %d perturbed states, want <= %lld",
              name, (long long)evals, count, (long long)max_evals);
    CFT_CHECK(t, bad == 0, "%s: %d of %d perturbed relaxations ended otherwise than relaxed "
              "below ftol or at the cap", name, bad, count);
    free(ck);
    cft_sim_close(&w);
    return ok;
}

/* ---- one node on its adhesion spring ---------------------------------------------------- */

cf_sim *cft_one_node_open(cft_sim *w, const cf_scene *s, double y)
{
    cf_sim *sim = cft_sim_open(w, s);
    if (!sim) return NULL;
    cft_break_by_hand(sim, cft_h_index(2, 0, 1));
    sim->y[cft_node(2, 0, 1)] = y;
    return sim;
}

void cft_check_readings(cft *t, const char *what, const cf_scene *scene, double y)
{
    cf_scene s = *scene;
    double last[2];
    int64_t n[2];
    cf_status st[2];
    int run;
    for (run = 0; run < 2; run++) {
        cft_sim w;
        cf_sim *sim = cft_one_node_open(&w, &s, y);
        CFT_REQUIRE(t, sim != NULL, "init");
        st[run] = cfi_relax(sim);
        n[run] = sim->last_relax.updates;
        last[run] = run ? sim->last_relax.fmax_last : sim->last_relax.fmax_prev;
        cft_sim_close(&w);
        CFT_REQUIRE(t, st[0] == CF_OK && n[0] > 2, "%s: relaxation %s after %lld evaluations",
                    what, cf_status_name(st[0]), (long long)n[0]);
        s.max_updates = n[0] - 1;
    }
    CFT_CHECK(t, st[1] == CF_ERR_UPDATE_LIMIT && n[1] == n[0] - 1,
              "%s: capped at %lld: %s after %lld", what, (long long)(n[0] - 1),
              cf_status_name(st[1]), (long long)n[1]);
    CFT_CHECK(t, cft_same_bits(last[0], last[1]),
              "%s: fmax_prev %.17g, but the evaluation before the last had fmax %.17g", what,
              last[0], last[1]);
    {
        cft_sim w;
        cf_sim *sim = cft_sim_open(&w, &s);
        CFT_REQUIRE(t, sim != NULL, "init");
        sim->last_relax.fmax_prev = sim->last_relax.fmax_last = -1.0;
        st[0] = cfi_relax(sim);
        CFT_CHECK(t, st[0] == CF_OK && sim->last_relax.updates == 0 &&
                         sim->last_relax.fmax_prev == 0.0 && sim->last_relax.fmax_last == 0.0,
                  "%s at rest: %s after %lld updates, fmax_prev %g, fmax_last %g", what,
                  cf_status_name(st[0]), (long long)sim->last_relax.updates,
                  sim->last_relax.fmax_prev, sim->last_relax.fmax_last);
        cft_sim_close(&w);
    }
}

void cft_check_inside_workspace(cft *t, const char *what, const cf_scene *s, double y,
                                int64_t updates)
{
    enum { GUARD = 64 };
    size_t need = 0, k;
    int off;
    CFT_REQUIRE(t, cf_workspace_bytes(s, &need) == CF_OK, "workspace");
    for (off = 0; off < 16; off++) {
        const size_t total = need + 2 * GUARD + 16;
        unsigned char *buf = (unsigned char *)malloc(total);
        cf_sim *sim = NULL;
        cf_status st;
        int changed = 0;
        CFT_REQUIRE(t, buf != NULL, "malloc");
        memset(buf, 0x5a, total);
        CFT_REQUIRE(t, cf_init(s, buf + GUARD + off, need, &sim) == CF_OK, "offset %d: init", off);
        cft_break_by_hand(sim, cft_h_index(2, 0, 1));
        sim->y[cft_node(2, 0, 1)] = y;
        st = cfi_relax(sim);
        for (k = 0; k < total; k++)
            changed += (k < (size_t)(GUARD + off) || k >= GUARD + off + need) && buf[k] != 0x5a;
        CFT_CHECK(t, st == CF_OK && sim->last_relax.updates > 0 &&
                         (updates == 0 || sim->last_relax.updates == updates) && !changed,
                  "%s, offset %d: %s after %lld evaluations, %d bytes outside the workspace "
                  "changed", what, off, cf_status_name(st),
                  (long long)sim->last_relax.updates, changed);
        free(buf);
    }
}
