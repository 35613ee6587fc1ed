/* check_checkpoint.c - suite_checkpoint: a run saved at any timestep and restored elsewhere has
 * the same future bit for bit; every damaged or foreign checkpoint is rejected before anything
 * is loaded; --resume refuses --snapshots before the checkpoint; and (full tier) a CLI run
 * killed with SIGKILL at chosen timesteps and at random moments and resumed writes the same
 * --out files, byte for byte, as a run never stopped, while the checkpoint on disk is at every
 * moment a complete, valid one (seed: CFT_SEED, else a fixed one). Scratch: CFT_TMP/ckpt-*. */
#define _POSIX_C_SOURCE 200809L
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "checkpoint.h"
#include "exit_codes.h"
#include "runner.h"
#include "sim.h"
#include "util.h"

#define TMP CFT_TMP
#define BIG (1 << 20)

static unsigned char ua[BIG], ub[BIG]; /* core bytes */
static char buf_a[BIG], buf_b[BIG];    /* CLI files */

static int run_to_end(cf_sim *sim)
{
    while (!cf_done(sim))
        if (cf_step(sim) != CF_OK) return -1;
    return 0;
}

/* Same break history, field by field (the events.csv of both runs would be the same bytes). */
static int identical_history(const cf_sim *a, const cf_sim *b)
{
    int na, nb, i;
    const cf_break_event *ea = cf_breaks(a, &na), *eb = cf_breaks(b, &nb);
    if (na != nb) return 0;
    for (i = 0; i < na; i++)
        if (ea[i].timestep != eb[i].timestep || ea[i].spring != eb[i].spring ||
            memcmp(&ea[i].strain, &eb[i].strain, sizeof(double)) ||
            ea[i].updates != eb[i].updates)
            return 0;
    return 1;
}

static size_t save(cft *t, const cf_sim *sim, unsigned char *out)
{
    size_t n = 0, w = 0;
    CFT_CHECK(t, cf_checkpoint_bytes(sim, &n) == CF_OK && n <= BIG, "checkpoint size %lu",
              (unsigned long)n);
    if (n > BIG) return 0;
    CFT_CHECK(t, cf_checkpoint_save(sim, out, n, &w) == CF_OK && w == n, "save failed");
    return w;
}

/* One run, saved at each timestep of stops[]; each save restored into another workspace and
 * finished there: the same result and history as the straight run, and restore-then-save gives
 * the same bytes. */
static void roundtrip_of(cft *t, const char *path, const cf_scene *scene, const int *stops,
                         int nstops)
{
    cf_scene s = *scene;
    cft_sim w0, w1, w2;
    cf_result r0, r2;
    int k, T = 0;
    CFT_REQUIRE(t, cft_sim_open(&w0, &s) != NULL, "init");
    CFT_REQUIRE(t, run_to_end(w0.sim) == 0, "%s: straight run failed", path);
    cf_result_get(w0.sim, &r0);
    CFT_REQUIRE(t, cft_sim_open(&w1, &s) != NULL, "init");
    for (k = 0; k < nstops; k++) {
        size_t n, n2;
        while (T < stops[k] && !cf_done(w1.sim) && cf_step(w1.sim) == CF_OK) T++;
        n = save(t, w1.sim, ua);
        CFT_REQUIRE(t, cft_sim_open(&w2, &s) != NULL, "init");
        CFT_CHECK(t, cf_checkpoint_restore(w2.sim, ua, n) == CF_OK, "%s: restore at %d", path, T);
        n2 = save(t, w2.sim, ub);
        CFT_CHECK(t, n2 == n && !memcmp(ua, ub, n), "%s: re-save at %d differs", path, T);
        CFT_CHECK(t, run_to_end(w2.sim) == 0, "%s: resumed run failed", path);
        cf_result_get(w2.sim, &r2);
        CFT_CHECK(t, r2.hash == r0.hash && r2.steps == r0.steps && r2.updates == r0.updates &&
                         r2.outcome == r0.outcome && r2.t_crack == r0.t_crack &&
                         r2.t_peel == r0.t_peel && r2.t_hcrack == r0.t_hcrack &&
                         r2.pieces == r0.pieces && r2.cracks_top == r0.cracks_top &&
                         !memcmp(&r2.fmax, &r0.fmax, sizeof(double)),
                  "%s: stopped at %d: hash %016llx, straight %016llx", path, T,
                  (unsigned long long)r2.hash, (unsigned long long)r0.hash);
        CFT_CHECK(t, identical_history(w0.sim, w2.sim), "%s: stopped at %d: break history differs",
                  path, T);
        cft_sim_close(&w2);
    }
    cft_sim_close(&w1);
    cft_sim_close(&w0);
}

static void roundtrip_scene(cft *t, const char *path, const int *stops, int nstops)
{
    cf_scene s;
    CFT_REQUIRE(t, cft_load_scene(path, &s) == 0, "cannot load %s", path);
    roundtrip_of(t, path, &s, stops, nstops);
}

static void test_roundtrip(cft *t)
{
    static const int stops[] = {0, 1, 7, 21, 1000000};
    roundtrip_scene(t, "golden/small_peel_first.scene", stops, 5);
}

/* More readings (force, slip, until_stable, stagnation, options) and stops late in 159-timestep
 * runs. Each stop resumes and runs to the end, so two stops a scene keep the coverage build's
 * full tier in bounds (the early stops are test_roundtrip's). */
static void test_roundtrip_more(cft *t)
{
    static const int stops[] = {40, 158};
    roundtrip_scene(t, "golden/small_force.scene", stops, 2);
    roundtrip_scene(t, "golden/small_slip.scene", stops, 2);
    roundtrip_scene(t, "golden/small_until_stable.scene", stops, 2);
    roundtrip_scene(t, "golden/small_stagnation.scene", stops, 2);
    roundtrip_scene(t, "golden/small_options.scene", stops + 1, 1);
}

/* Saved between a break and the relaxation after it: with r = 100 the natural lengths stop
 * changing (in floating point) after about 10 timesteps, yet springs go on breaking one per
 * timestep, so the next timestep relaxes only because the saved `dirty` flag says so. */
static void test_roundtrip_dirty(cft *t)
{
    static const int stops[] = {14, 18};
    cf_scene s;
    CFT_REQUIRE(t, cft_load_scene("scenes/small.scene", &s) == 0, "load");
    s.b = 10.0;
    s.r = 100.0;
    s.dry_tol = 1e-300;
    roundtrip_of(t, "small b=10 r=100", &s, stops, 2);
}

static uint64_t fnv(const unsigned char *p, size_t n)
{
    uint64_t h = 0xcbf29ce484222325ull;
    size_t i;
    for (i = 0; i < n; i++) h = (h ^ p[i]) * 0x100000001b3ull;
    return h;
}

/* Put a valid trailer back after an edit, to reach the checks behind the checksum. */
static void reseal(unsigned char *b, size_t n)
{
    uint64_t h = fnv(b, n - 8);
    int i;
    for (i = 0; i < 8; i++) b[n - 8 + i] = (unsigned char)(h >> (8 * i));
}

static cf_status restore_into(const cf_scene *s, const unsigned char *b, size_t n)
{
    cft_sim w;
    cf_status st;
    if (!cft_sim_open(&w, s)) return CF_ERR_ARG;
    st = cf_checkpoint_restore(w.sim, b, n);
    cft_sim_close(&w);
    return st;
}

/* Every flipped byte, every truncation, another version, another scene, and checksum-valid
 * nonsense counts: each rejected with its code, never a crash (ASan builds check the last). */
static void test_rejects(cft *t)
{
    cf_scene s, other;
    cft_sim w;
    size_t n, i;
    int flips_bad = 0, cuts_bad = 0, T;
    CFT_REQUIRE(t, cft_load_scene("golden/small_force.scene", &s) == 0, "load");
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "init");
    for (T = 0; T < 40; T++) cf_step(w.sim);
    n = save(t, w.sim, ua);
    CFT_REQUIRE(t, n > 0 && w.sim->n_breaks > 0, "no breaks by timestep 40");
    cft_sim_close(&w);
    CFT_REQUIRE(t, restore_into(&s, ua, n) == CF_OK, "the intact checkpoint is rejected");
    for (i = 0; i < n; i++) {
        cf_status st;
        memcpy(ub, ua, n);
        ub[i] ^= 0x10;
        st = restore_into(&s, ub, n);
        if (st != (i < 8 ? CF_ERR_CKPT_FORMAT : CF_ERR_CKPT_CORRUPT)) flips_bad++;
    }
    CFT_CHECK(t, flips_bad == 0, "%d of %lu flipped bytes not rejected as they should be",
              flips_bad, (unsigned long)n);
    for (i = 0; i < n; i++)
        if (restore_into(&s, ua, i) != CF_ERR_CKPT_CORRUPT) cuts_bad++;
    CFT_CHECK(t, cuts_bad == 0, "%d truncations not rejected as corrupt", cuts_bad);
    memcpy(ub, ua, n);
    ub[4] = CF_CHECKPOINT_VERSION + 1;
    reseal(ub, n);
    CFT_CHECK(t, restore_into(&s, ub, n) == CF_ERR_CKPT_FORMAT, "another version accepted");
    other = s;
    other.S1 = s.S1 * (1.0 + 1e-15);
    CFT_CHECK(t, restore_into(&other, ua, n) == CF_ERR_CKPT_SCENE, "another S1 accepted");
    other = s;
    other.stop = s.stop == CF_STOP_DRIED ? CF_STOP_FIRST : CF_STOP_DRIED;
    CFT_CHECK(t, restore_into(&other, ua, n) == CF_ERR_CKPT_SCENE, "another stop accepted");
    other = s;
    other.L = s.L + 1;
    CFT_CHECK(t, restore_into(&other, ua, n) == CF_ERR_CKPT_SCENE, "another L accepted");
    /* Checksum-valid nonsense: 0x7fffffff written over every 4 bytes must never crash (ASan
     * builds check that); over n_breaks (found after L, H, T) it must be refused. */
    {
        unsigned char key[12];
        const uint32_t v[3] = {(uint32_t)s.L, (uint32_t)s.H, 40u};
        size_t at, nb = 0;
        for (i = 0; i < 12; i++) key[i] = (unsigned char)(v[i / 4] >> (8 * (i % 4)));
        for (at = 16; at + 4 <= n - 8; at++) {
            memcpy(ub, ua, n);
            ub[at] = 0xff, ub[at + 1] = 0xff, ub[at + 2] = 0xff, ub[at + 3] = 0x7f;
            reseal(ub, n);
            (void)restore_into(&s, ub, n);
            if (!nb && at + 12 <= n && !memcmp(ua + at, key, 12)) nb = at + 12 + 8;
        }
        CFT_REQUIRE(t, nb > 0, "L, H, T not found in the checkpoint");
        memcpy(ub, ua, n);
        ub[nb] = 0xff, ub[nb + 1] = 0xff, ub[nb + 2] = 0xff, ub[nb + 3] = 0x7f;
        reseal(ub, n);
        CFT_CHECK(t, restore_into(&s, ub, n) == CF_ERR_CKPT_CORRUPT,
                  "n_breaks = 2^31-1 accepted");
    }
}

/* u32 v little-endian at b + at. */
static void put_u32(unsigned char *b, size_t at, uint32_t v)
{
    int i;
    for (i = 0; i < 4; i++) b[at + i] = (unsigned char)(v >> (8 * i));
}

/* Where the run's scalars begin in a save of scene s at timestep T (L, H and T, 4 bytes each,
 * then updates, 8 bytes, and n_breaks at 20): the first place after the header where L, H
 * and T appear in a row, or 0. */
static size_t scalars_at(const unsigned char *a, size_t n, const cf_scene *s, int T)
{
    unsigned char key[12];
    const uint32_t v[3] = {(uint32_t)s->L, (uint32_t)s->H, (uint32_t)T};
    size_t i, m;
    for (i = 0; i < 12; i++) key[i] = (unsigned char)(v[i / 4] >> (8 * (i % 4)));
    for (m = 16; m + 12 <= n; m++)
        if (!memcmp(a + m, key, 12)) return m;
    return 0;
}

/* The first `keep` bytes of checkpoint a into b, its length field set for a trailer after
 * them (reseal writes the trailer). */
static void cut_after(unsigned char *b, const unsigned char *a, size_t keep)
{
    int i;
    memcpy(b, a, keep);
    for (i = 0; i < 8; i++) b[8 + i] = (unsigned char)((uint64_t)(keep + 8) >> (8 * i));
}

/* Scene s from cf_init through `steps` timesteps, in w: its sim, or NULL (w closed) when cf_init
 * or a timestep fails. */
static cf_sim *open_after(cft_sim *w, const cf_scene *s, int steps)
{
    int T;
    if (!cft_sim_open(w, s)) return NULL;
    for (T = 0; T < steps; T++)
        if (cf_step(w->sim) != CF_OK) {
            cft_sim_close(w);
            return NULL;
        }
    return w->sim;
}

/* The run the rejection tests edit: a 6 x 2 film (S2 0.01, fixed_updates 400) into *s, after 20
 * timesteps, saved into ua. The save's length (0 if the run failed), and its numbers of springs,
 * break events and crack widths. */
static size_t save_broken_6x2(cft *t, cf_scene *s, int *springs, int *breaks, int *widths)
{
    cft_sim w;
    size_t n;
    cft_film_scene(s, 6, 2);
    s->S2 = 0.01;
    s->fixed_updates = 400;
    if (!open_after(&w, s, 20)) return 0;
    *springs = w.sim->springs;
    *breaks = w.sim->n_breaks;
    *widths = w.sim->n_widths;
    n = save(t, w.sim, ua);
    cft_sim_close(&w);
    return n;
}

/* Checkpoints that pass the header, length and checksum checks yet are wrong inside: every
 * truncation with its length field and trailer rewritten to match (so the cut is found by the
 * walk over the fields, in the scene, the scalars, the arrays or the history), and run scalars
 * out of range (done, dirty, error, T, n_widths; also with the bytes cut right after the
 * scalars, and another L or H cut right after them), bytes left over, a header alone. Each is
 * CF_ERR_CKPT_CORRUPT (and the scalars leave a sim that refuses to step); the same edits to
 * values in range are accepted. Also: 5 bytes of text are another format, and a save into a
 * buffer one byte short is CF_ERR_WORKSPACE before it writes anything. A 6 x 2 film relaxed by
 * 400 updates a timestep, saved at T = 20 (after its crack at T = 8), keeps the checkpoint
 * small enough to cut at every byte. */
static void test_rejects_resealed(cft *t)
{
    cf_scene s;
    cft_sim w;
    size_t n, m, base = 0, i;
    int cuts_bad = 0, springs = 0, breaks = 0, widths = 0;
    n = save_broken_6x2(t, &s, &springs, &breaks, &widths);
    CFT_REQUIRE(t, breaks > 0, "no breaks by T = 20");
    CFT_REQUIRE(t, n > 0 && restore_into(&s, ua, n) == CF_OK, "the intact checkpoint is rejected");
    for (m = 24; m < n; m++) {
        cf_status st;
        memcpy(ub, ua, m - 8);
        for (i = 0; i < 8; i++) ub[8 + i] = (unsigned char)((uint64_t)m >> (8 * i));
        reseal(ub, m);
        st = restore_into(&s, ub, m);
        if (st != CF_ERR_CKPT_CORRUPT) {
            if (!cuts_bad) printf("    cut at %lu of %lu bytes: %s\n", (unsigned long)m,
                                  (unsigned long)n, cf_status_name(st));
            cuts_bad++;
        }
    }
    CFT_CHECK(t, cuts_bad == 0, "%d resealed truncations not rejected as corrupt", cuts_bad);
    /* 8 bytes more before the trailer: every field read, bytes left over */
    memcpy(ub, ua, n - 8);
    memset(ub + n - 8, 0, 8);
    for (i = 0; i < 8; i++) ub[8 + i] = (unsigned char)((uint64_t)(n + 8) >> (8 * i));
    reseal(ub, n + 8);
    CFT_CHECK(t, restore_into(&s, ub, n + 8) == CF_ERR_CKPT_CORRUPT, "8 bytes padded accepted");
    /* a header alone, its length field saying so: shorter than a header and a trailer */
    for (m = 16; m < 24; m++) {
        memcpy(ub, ua, 8);
        for (i = 0; i < 8; i++) ub[8 + i] = (unsigned char)((uint64_t)m >> (8 * i));
        CFT_CHECK(t, restore_into(&s, ub, m) == CF_ERR_CKPT_CORRUPT,
                  "%lu bytes, a header of that length: not corrupt", (unsigned long)m);
    }
    /* 5 bytes that are not a checkpoint: another format, not a cut one */
    memcpy(ub, "ABCDE", 5);
    CFT_CHECK(t, restore_into(&s, ub, 5) == CF_ERR_CKPT_FORMAT, "5 bytes of text: not format");
    /* a buffer one byte short is refused before anything is written */
    {
        size_t written = 7, need = 0;
        CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "init");
        CFT_REQUIRE(t, cf_checkpoint_bytes(w.sim, &need) == CF_OK && need > 24, "bytes");
        memset(ub, 0xa5, need);
        CFT_CHECK(t, cf_checkpoint_save(w.sim, ub, need - 1, &written) == CF_ERR_WORKSPACE &&
                         written == 0 && ub[0] == 0xa5,
                  "save into %lu bytes of %lu: not CF_ERR_WORKSPACE, or bytes written",
                  (unsigned long)(need - 1), (unsigned long)need);
        cft_sim_close(&w);
    }
    /* the run scalars: L, H, T, updates (8 bytes), n_breaks, t_crack, t_peel, t_hcrack, done,
     * error, dirty, ... found after the scene by their values */
    {
        unsigned char key[12];
        const uint32_t v[3] = {(uint32_t)s.L, (uint32_t)s.H, 20u};
        for (i = 0; i < 12; i++) key[i] = (unsigned char)(v[i / 4] >> (8 * (i % 4)));
        for (m = 16; m + 12 <= n && !base; m++)
            if (!memcmp(ua + m, key, 12)) base = m;
    }
    CFT_REQUIRE(t, base > 0, "L, H, T not found in the checkpoint");
    {
        static const struct { const char *what; size_t off; int32_t v; cf_status want; } e[] = {
            {"L = 0 (the state's own L)", 0, 0, CF_ERR_CKPT_CORRUPT},
            {"H = 0 (the state's own H)", 4, 0, CF_ERR_CKPT_CORRUPT},
            {"T = -1", 8, -1, CF_ERR_CKPT_CORRUPT},
            {"T = max_steps + 1", 8, 100001, CF_ERR_CKPT_CORRUPT},
            {"done = 2", 36, 2, CF_ERR_CKPT_CORRUPT},
            {"done = 1", 36, 1, CF_OK},
            {"error = -1", 40, -1, CF_ERR_CKPT_CORRUPT},
            {"error = CF_ERR_DONE + 1", 40, CF_ERR_DONE + 1, CF_ERR_CKPT_CORRUPT},
            {"error = CF_ERR_DONE", 40, CF_ERR_DONE, CF_OK},
            {"dirty = 2", 44, 2, CF_ERR_CKPT_CORRUPT},
            {"dirty = -1", 44, -1, CF_ERR_CKPT_CORRUPT},
            {"dirty = 1", 44, 1, CF_OK},
            {"n_widths = L + 1", 120, 7, CF_ERR_CKPT_CORRUPT},
        };
        for (i = 0; i < sizeof e / sizeof e[0]; i++) {
            cf_status st, again;
            memcpy(ub, ua, n);
            put_u32(ub, base + e[i].off, (uint32_t)e[i].v);
            reseal(ub, n);
            CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "init");
            st = cf_checkpoint_restore(w.sim, ub, n);
            again = cf_step(w.sim);
            cft_sim_close(&w);
            CFT_CHECK(t, st == e[i].want, "%s: %s, want %s", e[i].what, cf_status_name(st),
                      cf_status_name(e[i].want));
            CFT_CHECK(t, st == CF_OK || again == CF_ERR_CKPT_CORRUPT,
                      "%s: a sim the restore refused steps (%s)", e[i].what,
                      cf_status_name(again));
            /* the same value with the bytes cut right after the scalars (n_widths, the last,
             * ends at 124), length and trailer rewritten: found out of range before the cut */
            if (e[i].want != CF_OK) {
                cut_after(ub, ua, base + 124);
                put_u32(ub, base + e[i].off, (uint32_t)e[i].v);
                reseal(ub, base + 132);
                st = restore_into(&s, ub, base + 132);
                CFT_CHECK(t, st == CF_ERR_CKPT_CORRUPT, "%s, cut after the scalars: %s",
                          e[i].what, cf_status_name(st));
            }
        }
    }
    /* another L or H, the bytes cut right after them: the scene's size is checked first */
    for (i = 0; i < 2; i++) {
        cf_status st;
        cut_after(ub, ua, base + 8);
        put_u32(ub, base + 4 * i, (uint32_t)(i ? s.H + 1 : s.L + 1));
        reseal(ub, base + 16);
        st = restore_into(&s, ub, base + 16);
        CFT_CHECK(t, st == CF_ERR_CKPT_CORRUPT, "%s + 1, cut after it: %s", i ? "H" : "L",
                  cf_status_name(st));
    }
}

/* The run-state fields of two sims that differ, each named on stdout (doubles by their bits). */
static int state_differences(const cf_sim *x, const cf_sim *y)
{
    int bad = 0;
#define SAME(f) (memcmp(&x->f, &y->f, sizeof x->f) ? (printf("    %s differs\n", #f), bad++) : 0)
#define SAME_ARRAY(p, count) \
    (memcmp(x->p, y->p, (size_t)(count) * sizeof *x->p) ? (printf("    %s differs\n", #p), bad++) : 0)
    SAME(T);
    SAME(updates);
    SAME(n_breaks);
    SAME(t_crack);
    SAME(t_peel);
    SAME(t_hcrack);
    SAME(done);
    SAME(error);
    SAME(dirty);
    SAME(d_min);
    SAME(layer_step_sat);
    SAME(last_relax.updates);
    SAME(last_relax.fmax_first);
    SAME(last_relax.fmax_prev);
    SAME(last_relax.fmax_last);
    SAME(fmax);
    SAME(pieces);
    SAME(cracks_top);
    SAME(cracks_through);
    SAME(cracks_half);
    SAME(cracks_pieces);
    SAME(n_widths);
    SAME_ARRAY(x, x->nodes);
    SAME_ARRAY(y, x->nodes);
    SAME_ARRAY(fx, x->nodes);
    SAME_ARRAY(fy, x->nodes);
    SAME_ARRAY(sfx, x->springs);
    SAME_ARRAY(sfy, x->springs);
    SAME_ARRAY(l0, x->springs);
    SAME_ARRAY(k, x->springs);
    SAME_ARRAY(broken, x->springs);
    SAME_ARRAY(history, x->n_breaks);
    SAME_ARRAY(widths, x->n_widths);
#undef SAME
#undef SAME_ARRAY
    return bad;
}

/* A restore gives back every field of the run state, not only what decides its future (the
 * file's header: "everything that affects the future of a run is saved"; docs/stability.md
 * lists the run scalars; the relaxation record is what cf_step leaves for a caller to read).
 * White box: a 6 x 2 film saved at T = 20 (after its first breaks) and at its end (done, peeled,
 * cracked), each restored into a fresh sim; every run scalar and array compared with the saved
 * sim's, doubles by their bits. */
static void test_restores_every_field(cft *t)
{
    cf_scene s;
    cft_sim a, b;
    size_t n;
    int T, at;
    cft_film_scene(&s, 6, 2);
    s.S2 = 0.01;
    s.fixed_updates = 400;
    CFT_REQUIRE(t, cft_sim_open(&a, &s) != NULL, "init");
    for (at = 0; at < 2; at++) {
        if (at == 0)
            for (T = 0; T < 20; T++) CFT_REQUIRE(t, cf_step(a.sim) == CF_OK, "step %d", T + 1);
        else
            CFT_REQUIRE(t, run_to_end(a.sim) == 0, "run to the end");
        n = save(t, a.sim, ua);
        CFT_REQUIRE(t, n > 0 && a.sim->n_breaks > 0 && cft_sim_open(&b, &s) != NULL &&
                           cf_checkpoint_restore(b.sim, ua, n) == CF_OK,
                    "save at T = %d with breaks, restore", a.sim->T);
        CFT_REQUIRE(t, at == 0 || (a.sim->done && a.sim->t_peel && a.sim->t_crack),
                    "set-up: the run ended (%d) at T = %d with t_crack %d, t_peel %d",
                    a.sim->done, a.sim->T, a.sim->t_crack, a.sim->t_peel);
        CFT_CHECK(t, state_differences(a.sim, b.sim) == 0, "T = %d: fields of the run state "
                  "differ after the restore", a.sim->T);
        cft_sim_close(&b);
    }
    cft_sim_close(&a);
}

/* The save of a 6 x 2 film (fixed_updates 50) after 3 timesteps into ua: its length, and the
 * state's hash into *hash; 0 on failure (reported). */
static size_t save_6x2(cft *t, uint64_t *hash)
{
    cf_scene s;
    cft_sim w;
    size_t n;
    cft_film_scene(&s, 6, 2);
    s.fixed_updates = 50;
    if (!open_after(&w, &s, 3)) return 0;
    n = save(t, w.sim, ua);
    *hash = cf_state_hash(w.sim);
    cft_sim_close(&w);
    return n;
}

/* A restore reads what it restores and nothing beside it: a 6 x 2 film's save after 3
 * timesteps restores into a workspace filled with 0xa5 before cf_init (its padding, and the
 * bytes after the 22 broken flags among it, left as they were), to the saved state's hash. */
static void test_restore_over_filled_workspace(cft *t)
{
    cf_scene s;
    size_t n, need = 0;
    uint64_t hash = 0;
    void *mem;
    cf_sim *sim = NULL;
    cf_status st;
    n = save_6x2(t, &hash);
    cft_film_scene(&s, 6, 2);
    s.fixed_updates = 50;
    CFT_REQUIRE(t, n > 0 && cf_workspace_bytes(&s, &need) == CF_OK && (mem = malloc(need)) != NULL,
                "save, workspace");
    memset(mem, 0xa5, need);
    CFT_REQUIRE(t, cf_init(&s, mem, need, &sim) == CF_OK, "cf_init");
    st = cf_checkpoint_restore(sim, ua, n);
    CFT_CHECK(t, st == CF_OK && cf_state_hash(sim) == hash, "restore over a 0xa5 workspace: %s",
              cf_status_name(st));
    free(mem);
}

/* The frame of the bytes as src/core/checkpoint.c and docs/stability.md lay it out: "CFCK",
 * CF_CHECKPOINT_VERSION as a u32, the total length as a u64 (all little-endian), the scene from
 * its keys L and H (u32 each), and last the FNV-1a 64 of every byte before it (cf_fnv1a64, the
 * public hash), little-endian. Read from a save of a 6 x 2 film after 3 timesteps, byte by
 * byte. A length field one off (or off in its top byte) is corrupt. */
static void test_frame(cft *t)
{
    cf_scene s;
    size_t n, i;
    uint64_t len = 0, sum = 0, version = 0, hash = 0;
    n = save_6x2(t, &hash);
    cft_film_scene(&s, 6, 2);
    s.fixed_updates = 50;
    CFT_REQUIRE(t, n > 24, "save");
    for (i = 0; i < 4; i++) version |= (uint64_t)ua[4 + i] << (8 * i);
    for (i = 0; i < 8; i++) len |= (uint64_t)ua[8 + i] << (8 * i);
    for (i = 0; i < 8; i++) sum |= (uint64_t)ua[n - 8 + i] << (8 * i);
    CFT_CHECK(t, !memcmp(ua, "CFCK", 4), "magic %02x %02x %02x %02x, want \"CFCK\"", ua[0], ua[1],
              ua[2], ua[3]);
    CFT_CHECK(t, version == CF_CHECKPOINT_VERSION, "version %llu, want %d",
              (unsigned long long)version, CF_CHECKPOINT_VERSION);
    CFT_CHECK(t, len == (uint64_t)n, "length field %llu, %lu bytes written",
              (unsigned long long)len, (unsigned long)n);
    CFT_CHECK(t, sum == cf_fnv1a64(CF_FNV1A64_INIT, ua, n - 8), "trailer %016llx is not the "
              "FNV-1a 64 of the %lu bytes before it", (unsigned long long)sum,
              (unsigned long)(n - 8));
    /* the scene follows the header, from its first two keys, L and H, each a u32 */
    {
        uint64_t L = 0, H = 0;
        for (i = 0; i < 4; i++) L |= (uint64_t)ua[16 + i] << (8 * i);
        for (i = 0; i < 4; i++) H |= (uint64_t)ua[20 + i] << (8 * i);
        CFT_CHECK(t, L == 6 && H == 2, "the scene's first keys read L %llu, H %llu, want 6, 2",
                  (unsigned long long)L, (unsigned long long)H);
    }
    /* the length field must say the length: one more, one less, or 2^56 more (all 8 bytes
     * count), resealed, is corrupt though every field still reads */
    for (i = 0; i < 3; i++) {
        const uint64_t wrong = (uint64_t)n + (i == 2 ? (uint64_t)1 << 56 : i ? 1u : (uint64_t)-1);
        size_t b;
        memcpy(ub, ua, n);
        for (b = 0; b < 8; b++) ub[8 + b] = (unsigned char)(wrong >> (8 * b));
        reseal(ub, n);
        CFT_CHECK(t, restore_into(&s, ub, n) == CF_ERR_CKPT_CORRUPT, "length field %llu for %lu "
                  "bytes: %s", (unsigned long long)wrong, (unsigned long)n,
                  cf_status_name(restore_into(&s, ub, n)));
    }
}

/* ub = ua (n bytes) with `extra` bytes of zeros inserted at `at` (extra records of a list),
 * the u32 at `count_at` set to `count`, the length field and the trailer rewritten; returns
 * the new length. A zero break event is timestep 0, spring 0, strain 0, updates 0. */
static size_t grow_list(size_t n, size_t count_at, uint32_t count, size_t at, size_t extra)
{
    size_t i, m = n + extra;
    memcpy(ub, ua, at);
    memset(ub + at, 0, extra);
    memcpy(ub + at + extra, ua + at, n - 8 - at);
    for (i = 0; i < 8; i++) ub[8 + i] = (unsigned char)((uint64_t)m >> (8 * i));
    put_u32(ub, count_at, count);
    reseal(ub, m);
    return m;
}

/* The two lists of a checkpoint are bounded each on its own, however well the bytes hold
 * together: n_breaks at most the number of springs (each breaks once), n_widths at most L (the
 * top row's openings; clayfilm.h, cf_crack_widths). The run of rejects_resealed (6 x 2, 22
 * springs, broken by T = 20) saved, then one list made one record longer than its bound, with
 * the records themselves added so that every field reads (zero events, zero widths), length
 * and trailer rewritten: corrupt. The same edit to exactly the bound is accepted (the edit is
 * refused, not the way it was made). And a bad event (spring -1) is corrupt also when it is the
 * last field read (no widths). */
static void test_rejects_long_lists(cft *t)
{
    cf_scene s;
    size_t n, m, base, widths_at;
    int springs = 0, widths = 0, breaks = 0, L, c;
    n = save_broken_6x2(t, &s, &springs, &breaks, &widths);
    L = s.L;
    CFT_REQUIRE(t, n > 0 && breaks > 0 && breaks < springs && widths < L, "set-up: %d breaks, "
                "%d widths", breaks, widths);
    base = scalars_at(ua, n, &s, 20);
    CFT_REQUIRE(t, base > 0, "L, H, T not found in the checkpoint");
    /* the scalars: L, H, T, updates (8 bytes), n_breaks at 20; n_widths at 120 (rejects_resealed);
     * the events (24 bytes each) end where the widths (8 bytes each) begin, before the trailer */
    widths_at = n - 8 - 8 * (size_t)widths;
    for (c = 0; c < 2; c++) {
        const uint32_t nb = (uint32_t)springs + (uint32_t)(1 - c);
        m = grow_list(n, base + 20, nb, widths_at, 24 * (nb - (uint32_t)breaks));
        CFT_CHECK(t, restore_into(&s, ub, m) == (c ? CF_OK : CF_ERR_CKPT_CORRUPT),
                  "n_breaks = %u of %d springs, with its events: %s", nb, springs,
                  cf_status_name(restore_into(&s, ub, m)));
    }
    /* the widths dropped (n_widths 0) and the last event's spring set to -1: the bad event is
     * then the last field read, and still corrupt */
    {
        size_t i;
        m = n - 8 * (size_t)widths;
        memcpy(ub, ua, widths_at);
        for (i = 0; i < 8; i++) ub[8 + i] = (unsigned char)((uint64_t)m >> (8 * i));
        put_u32(ub, base + 120, 0);
        put_u32(ub, widths_at - 24 + 4, 0xffffffffu);
        reseal(ub, m);
        CFT_CHECK(t, restore_into(&s, ub, m) == CF_ERR_CKPT_CORRUPT, "no widths, last event's "
                  "spring -1: %s", cf_status_name(restore_into(&s, ub, m)));
    }
    for (c = 0; c < 2; c++) {
        const uint32_t nw = (uint32_t)L + (uint32_t)(1 - c);
        m = grow_list(n, base + 120, nw, n - 8, 8 * (nw - (uint32_t)widths));
        CFT_CHECK(t, restore_into(&s, ub, m) == (c ? CF_OK : CF_ERR_CKPT_CORRUPT),
                  "n_widths = %u with L = %d, with its widths: %s", nw, L,
                  cf_status_name(restore_into(&s, ub, m)));
    }
}

/* The run's update count is no more than its relaxations can make: one per timestep and one
 * per break, max_updates updates each (checkpoint.c). The broken 6 x 2 film's save with the
 * count resealed as -1, one past (T + n_breaks) x max_updates, or INT64_MAX - 1 (where the next
 * timestep's sum would overflow) is corrupt. The bound itself is accepted, and the next
 * timestep adds to it what it adds to the intact count. */
static void test_rejects_impossible_updates(cft *t)
{
    cf_scene s;
    cft_sim w;
    size_t n, base, i;
    int springs = 0, breaks = 0, widths = 0, c;
    int64_t bound, intact = 0, added[2] = {-1, -2};
    n = save_broken_6x2(t, &s, &springs, &breaks, &widths);
    CFT_REQUIRE(t, n > 0 && breaks > 0, "no breaks by T = 20, or no save");
    base = scalars_at(ua, n, &s, 20);
    CFT_REQUIRE(t, base > 0, "L, H, T not found in the checkpoint");
    for (i = 8; i-- > 0;) intact = (int64_t)((uint64_t)intact << 8 | ua[base + 12 + i]);
    bound = (20 + (int64_t)breaks) * s.max_updates;
    for (c = 0; c < 5; c++) {
        const int64_t v[5] = {-1, bound + 1, INT64_MAX - 1, bound, intact};
        cf_status st;
        memcpy(ub, ua, n);
        for (i = 0; i < 8; i++) ub[base + 12 + i] = (unsigned char)((uint64_t)v[c] >> (8 * i));
        reseal(ub, n);
        CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "init");
        st = cf_checkpoint_restore(w.sim, ub, n);
        CFT_CHECK(t, st == (c >= 3 ? CF_OK : CF_ERR_CKPT_CORRUPT), "updates %lld (bound %lld): "
                  "%s", (long long)v[c], (long long)bound, cf_status_name(st));
        if (c >= 3 && st == CF_OK) {
            cf_result r;
            st = cf_step(w.sim);
            cf_result_get(w.sim, &r);
            CFT_CHECK(t, st == CF_OK, "the step after the restore: %s", cf_status_name(st));
            added[c - 3] = r.updates - v[c];
        }
        cft_sim_close(&w);
    }
    CFT_CHECK(t, added[0] == added[1] && added[1] > 0, "the step added %lld to the bound, %lld "
              "to the intact count", (long long)added[0], (long long)added[1]);
}

/* A field added to cf_scene or struct cf_sim must reach src/core/checkpoint.c: trip when the
 * sizes recorded with the current field lists change (LP64 x86-64/aarch64 only). */
static void test_tripwire(cft *t)
{
#if defined(__LP64__) && (defined(__x86_64__) || defined(__aarch64__))
    CFT_CHECK(t, sizeof(cf_scene) == 184, "sizeof(cf_scene) = %lu, was 184: add the new field "
              "to src/core/checkpoint.c (scene_fields), raise CF_CHECKPOINT_VERSION if the bytes "
              "change and CF_SCENE_LAYOUT (clayfilm.h), then update this number",
              (unsigned long)sizeof(cf_scene));
    /* the trace settings are the caller's, not run state: no checkpoint holds them (sim.h) */
    CFT_CHECK(t, sizeof(struct cf_sim) - sizeof(cfi_trace_state) == 456, "sizeof(struct cf_sim) "
              "= %lu (trace settings excluded), was 456: a run-state field must go into "
              "src/core/checkpoint.c (run_fields), then update this number",
              (unsigned long)(sizeof(struct cf_sim) - sizeof(cfi_trace_state)));
#else
    (void)t;
#endif
}

/* ---- the CLI ---------------------------------------------------------------------------- */

/* A shell command made from fmt with the CLI under test and a, b: its exit status. */
static int sh(const char *fmt, const char *a, const char *b)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, fmt, cft_clayfilm(), a, b);
    return cft_exit_status(system(cmd));
}

/* An empty scratch directory CFT_TMP/name into dir ("" when it cannot be made). */
static void dir_for(const char *name, char *dir, size_t n)
{
    snprintf(dir, n, "%s/%s", TMP, name);
    if (cft_fresh_dir(dir)) dir[0] = '\0';
}

/* `run --resume BAD` exits 2 with the message; nothing on stdout, no --out files. */
static void expect_rejected(cft *t, const char *dir, const char *file, const char *extra,
                            const char *needle)
{
    char args[1024], path[600];
    int rc;
    snprintf(args, sizeof args, "--resume %s %s --out %s/out-bad", file, extra, dir);
    rc = sh("%s run %s >%s/so.txt 2>&1", args, dir);
    snprintf(path, sizeof path, "%s/so.txt", dir);
    cft_slurp(path, buf_b, sizeof buf_b);
    CFT_CHECK(t, rc == EXIT_CF_INPUT, "resume %s %s: exit %d, want %d", file, extra, rc,
              EXIT_CF_INPUT);
    CFT_CHECK(t, strstr(buf_b, needle) != NULL, "resume %s: output lacks \"%s\": %s", file, needle,
              buf_b);
    snprintf(path, sizeof path, "%s/out-bad", dir);
    CFT_CHECK(t, access(path, F_OK) != 0, "resume %s: --out was created", file);
}

static void test_cli_rejects(cft *t)
{
    char dir[256], ck[300], bad[320];
    long n;
    char *p;
    dir_for("ckpt-cli", dir, sizeof dir);
    CFT_REQUIRE(t, dir[0], "scratch dir");
    snprintf(ck, sizeof ck, "%s/run.ckpt", dir);
    snprintf(bad, sizeof bad, "%s/bad.ckpt", dir);
    CFT_REQUIRE(t, sh("%s run scenes/small.scene --checkpoint %s --checkpoint-every 1 "
                      ">%s/so.txt 2>&1", ck, dir) == 0, "checkpointed run failed");
    n = cft_slurp(ck, buf_a, sizeof buf_a);
    CFT_REQUIRE(t, n > 100 && !strncmp(buf_a, "clayfilm checkpoint 1\n", 22), "checkpoint file");
    CFT_CHECK(t, sh("%s run --resume %s >%s/so.txt 2>&1", ck, dir) == 0, "resume of a good one");
    /* a flipped byte in the scene text, one in the state, the last one */
    memcpy(buf_b, buf_a, (size_t)n);
    p = strstr(buf_b, "S1 = ");
    CFT_REQUIRE(t, p != NULL, "no S1 in the checkpoint");
    p[5] ^= 1;
    cft_write_bytes(bad, buf_b, (size_t)n);
    expect_rejected(t, dir, bad, "", "corrupted checkpoint (checksum mismatch)");
    memcpy(buf_b, buf_a, (size_t)n);
    buf_b[n - 200] ^= 0x40;
    cft_write_bytes(bad, buf_b, (size_t)n);
    expect_rejected(t, dir, bad, "", "checksum mismatch");
    cft_write_bytes(bad, buf_a, (size_t)n - 300);
    expect_rejected(t, dir, bad, "", "truncated");
    cft_write_bytes(bad, buf_a, 10);
    expect_rejected(t, dir, bad, "", "not a clayfilm checkpoint");
    memcpy(buf_b, buf_a, (size_t)n);
    buf_b[20] = '7'; /* "clayfilm checkpoint 7" */
    cft_write_bytes(bad, buf_b, (size_t)n);
    expect_rejected(t, dir, bad, "", "format version 7");
    expect_rejected(t, dir, ck, "golden/small_force.scene", "another scene");
    expect_rejected(t, dir, ck, "scenes/small.scene --set S2=0.051", "another scene");
    snprintf(bad, sizeof bad, "%s/none.ckpt", dir);
    expect_rejected(t, dir, bad, "", "cannot open checkpoint");
    /* the same scene given explicitly is fine */
    CFT_CHECK(t, sh("%s run --resume %s scenes/small.scene >%s/so.txt 2>&1", ck, dir) == 0,
              "resume with its own scene");
    /* a checkpoint that cannot be written stops the run with EXIT_CF_OUTPUT at the first
     * checkpoint timestep, says so, and writes no --out (a run without its protection would
     * go on for hours) */
    {
        char args[1024], path[600];
        int rc;
        snprintf(args, sizeof args, "scenes/small.scene --checkpoint %s/no/such/run.ckpt "
                 "--checkpoint-every 3 --out %s/out-nock", dir, dir);
        rc = sh("%s run %s >%s/so.txt 2>&1", args, dir);
        CFT_CHECK(t, rc == EXIT_CF_OUTPUT, "unwritable checkpoint: exit %d, want %d", rc,
                  EXIT_CF_OUTPUT);
        snprintf(path, sizeof path, "%s/so.txt", dir);
        cft_slurp(path, buf_b, sizeof buf_b);
        CFT_CHECK(t, strstr(buf_b, "checkpoint at timestep 3: cannot create") != NULL,
                  "unwritable checkpoint: message: %s", buf_b);
        CFT_CHECK(t, strstr(buf_b, "hash:") == NULL, "unwritable checkpoint: a summary: %s", buf_b);
        snprintf(path, sizeof path, "%s/out-nock", dir);
        CFT_CHECK(t, access(path, F_OK) != 0, "unwritable checkpoint: --out was created");
    }
}

static int checkpoint_step(const char *ck);

/* Every regular file of directory a (the names are put in names[], count returned, at most
 * max): the files a run wrote into --out. -1 if a cannot be read. */
static int dir_files(const char *a, char names[][64], int max)
{
    DIR *d = opendir(a);
    struct dirent *e;
    int n = 0;
    if (!d) return -1;
    while ((e = readdir(d)) != NULL)
        if (e->d_name[0] != '.' && n < max && strlen(e->d_name) < 64) strcpy(names[n++], e->d_name);
    closedir(d);
    return n;
}

/* Directories a and b hold the same files with the same bytes; which differs in why[]. */
static int same_dir(const char *a, const char *b, char *why, size_t n)
{
    char names[32][64], other[32][64], pa[600], pb[600];
    const int na = dir_files(a, names, 32), nb = dir_files(b, other, 32);
    int i;
    long la, lb;
    if (na <= 0 || na != nb) {
        snprintf(why, n, "%d files in %s, %d in %s", na, a, nb, b);
        return 0;
    }
    for (i = 0; i < na; i++) {
        snprintf(pa, sizeof pa, "%.300s/%.63s", a, names[i]);
        snprintf(pb, sizeof pb, "%.300s/%.63s", b, names[i]);
        la = cft_slurp(pa, buf_a, sizeof buf_a);
        lb = cft_slurp(pb, buf_b, sizeof buf_b);
        if (la < 0 || la != lb || memcmp(buf_a, buf_b, (size_t)la)) {
            snprintf(why, n, "%.63s differs (%ld bytes, %ld in %.300s)", names[i], lb, la, a);
            return 0;
        }
    }
    return 1;
}

/* --resume with --snapshots: a timestep before the checkpoint's is refused (exit 2, before the
 * run: nothing written), later ones are drawn as in a run never stopped, and a timestep past
 * the end is reported as such. The checkpoint is saved in-process at timestep 20. */
static void test_resume_snapshots(cft *t)
{
    char dir[256], ck[300], cmd[1200], path[600], err[1024], why[800];
    cf_scene s;
    cft_sim w;
    int k, rc;
    dir_for("ckpt-snap", dir, sizeof dir);
    CFT_REQUIRE(t, dir[0], "scratch dir");
    snprintf(ck, sizeof ck, "%s/t20.ckpt", dir);
    CFT_REQUIRE(t, cft_load_scene("scenes/small.scene", &s) == 0, "scene");
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "init");
    for (k = 0; k < 20 && !cf_done(w.sim); k++) CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "step");
    CFT_REQUIRE(t, k == 20 && ckpt_write(ck, "scenes/small.scene", 100, &s, w.sim, err, sizeof err) == 0,
                "checkpoint at 20: %s", err);
    cft_sim_close(&w);
    expect_rejected(t, dir, ck, "--snapshots 0,2,5", "timesteps 0, 2, 5 are before timestep 20");
    expect_rejected(t, dir, ck, "--snapshots 19,20,30", "timestep 19 is before timestep 20");
    CFT_CHECK(t, checkpoint_step(ck) == 20, "a refused resume changed the checkpoint");
    rc = sh("%s run scenes/small.scene --out %s/straight --snapshots 20,30,5000 >/dev/null "
            "2>%s/straight.err", dir, dir);
    CFT_REQUIRE(t, rc == 0, "straight run with snapshots: exit %d", rc);
    snprintf(cmd, sizeof cmd, "%s/resumed --snapshots 20,30,5000 >/dev/null 2>%s/resumed.err", dir,
             dir);
    rc = sh("%s run --resume %s --out %s", ck, cmd);
    CFT_REQUIRE(t, rc == 0, "resume with --snapshots 20,30,5000: exit %d", rc);
    snprintf(path, sizeof path, "%s/straight", dir);
    snprintf(cmd, sizeof cmd, "%s/resumed", dir);
    CFT_CHECK(t, same_dir(path, cmd, why, sizeof why), "resumed --out vs straight: %s", why);
    snprintf(path, sizeof path, "%s/resumed/step_20.svg", dir);
    CFT_CHECK(t, access(path, F_OK) == 0, "no step_20.svg (the checkpoint's own timestep)");
    snprintf(path, sizeof path, "%s/resumed.err", dir);
    cft_slurp(path, buf_b, sizeof buf_b);
    CFT_CHECK(t, strstr(buf_b, "the run ended at timestep 159, before reaching timestep 5000: "
                               "no step_5000.svg") != NULL, "past-the-end message: %s", buf_b);
    /* the checkpoint at the end (timestep 159): any earlier snapshot is refused */
    CFT_REQUIRE(t, sh("%s run --resume %s >/dev/null 2>%s/end.err", ck, dir) == 0, "resume to end");
    expect_rejected(t, dir, ck, "--snapshots 0,2,5", "before timestep 159, where the checkpoint");
}

/* ---- SIGKILL (full tier) ---------------------------------------------------------------- */

/* The timestep a checkpoint holds (-1: unreadable or invalid), through the CLI's reader. */
static int checkpoint_step(const char *ck)
{
    char err[1024];
    ckpt_file f;
    cft_sim w;
    int T = -1;
    if (ckpt_read(ck, &f, err, sizeof err)) return -1;
    if (cft_sim_open(&w, &f.scene)) {
        if (cf_checkpoint_restore(w.sim, f.state, f.state_bytes) == CF_OK) T = w.sim->T;
        cft_sim_close(&w);
    }
    ckpt_free(&f);
    return T;
}

static void pause_s(double s)
{
    struct timespec ts;
    ts.tv_sec = (time_t)s;
    ts.tv_nsec = (long)((s - (double)ts.tv_sec) * 1e9);
    nanosleep(&ts, NULL);
}

/* Start `clayfilm run SCENE --checkpoint CK --checkpoint-every 1 --out OUT` and SIGKILL it:
 * after `delay` seconds, or (target > 0) as soon as the checkpoint on disk holds timestep
 * target or later. 1 if it was killed, 0 if it had finished first, -1 on a system error. */
static int run_and_kill(const char *scene, const char *ck, const char *out, double delay,
                        int target)
{
    int status, waited = 0;
    pid_t pid;
    fflush(stdout); /* else the child's stdout buffer repeats what the parent printed */
    pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        if (!freopen("/dev/null", "wb", stdout) || !freopen("/dev/null", "wb", stderr)) _exit(126);
        execl(cft_clayfilm(), cft_clayfilm(), "run", scene, "--checkpoint", ck,
              "--checkpoint-every", "1", "--out", out, (char *)NULL);
        _exit(127);
    }
    if (target <= 0) pause_s(delay);
    else
        while (waitpid(pid, &status, WNOHANG) == 0) {
            if (checkpoint_step(ck) >= target) break;
            pause_s(0.001);
        }
    if (kill(pid, SIGKILL) != 0) waited = 1; /* already reaped by the WNOHANG poll */
    if (!waited && waitpid(pid, &status, 0) != pid) return -1;
    return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

static int file_equals(const char *path, const char *want)
{
    cft_slurp(path, buf_b, sizeof buf_b);
    return !strcmp(buf_b, want);
}

/* 3 kills as soon as the checkpoint reaches a timestep drawn in the first third of the run (these
 * must all land: two thirds of the run are still to go), and 3 after a random delay (extra cases: many
 * land while a checkpoint is being written, some after the run ended; not counted). After each:
 * the checkpoint is absent or valid, every --out file is the old one or the complete new one,
 * and the resumed run writes the very files of the straight run, byte for byte. The draws come
 * from CFT_SEED when set (to replay a failure), else from a fixed seed. */
static void test_sigkill(cft *t)
{
    static const char *const scene = "golden/small_force.scene";
    char dir[256], ck[300], out[400], a[600], list[200] = "", sa[700], sb[700], why[800];
    char files[32][64];
    double t0, full;
    const char *env = getenv("CFT_SEED");
    const unsigned seed = env && *env ? (unsigned)strtoul(env, NULL, 10) : 20261213u;
    int k, f, nfiles, killed = 0, killed_by_step = 0, steps_total;
    dir_for("ckpt-kill", dir, sizeof dir);
    CFT_REQUIRE(t, dir[0], "scratch dir");
    t0 = cft_now();
    CFT_REQUIRE(t, sh("%s run %s --out %s/straight >/dev/null 2>&1", scene, dir) == 0,
                "straight run failed");
    full = cft_now() - t0;
    snprintf(sa, sizeof sa, "%s/straight/summary.txt", dir);
    cft_slurp(sa, buf_a, sizeof buf_a);
    CFT_REQUIRE(t, strstr(buf_a, "steps: ") != NULL, "straight summary");
    steps_total = atoi(strstr(buf_a, "steps: ") + 7);
    CFT_REQUIRE(t, steps_total >= 4, "straight run of %d timesteps", steps_total);
    snprintf(sa, sizeof sa, "%s/straight", dir);
    nfiles = dir_files(sa, files, 32);
    CFT_REQUIRE(t, nfiles >= 7, "the straight run wrote %d files", nfiles);
    srand(seed);
    printf("  sigkill: seed %u (CFT_SEED), straight run %.2f s, %d timesteps, %d files\n", seed,
           full, steps_total, nfiles);
    snprintf(ck, sizeof ck, "%s/run.ckpt", dir);
    snprintf(out, sizeof out, "%s/out", dir);
    mkdir(out, 0777);
    for (k = 0; k < 6; k++) {
        const int target = k < 3 ? 1 + rand() % (steps_total / 3) : 0;
        const double delay = 0.05 + 1.5 * full * (double)rand() / (double)RAND_MAX;
        char one[32];
        int r, T;
        remove(ck);
        for (f = 0; f < nfiles; f++) { /* an earlier good run's files, which a kill must not touch */
            snprintf(sb, sizeof sb, "%.400s/%.63s", out, files[f]);
            cft_write_bytes(sb, "OLD\n", 4);
        }
        r = run_and_kill(scene, ck, out, delay, target);
        CFT_REQUIRE(t, r >= 0, "fork/wait failed");
        killed += r;
        if (target) {
            killed_by_step += r;
            CFT_CHECK(t, r == 1, "seed %u: kill %d: the run ended before its checkpoint reached "
                      "timestep %d of %d", seed, k, target, steps_total);
        }
        T = access(ck, F_OK) == 0 ? checkpoint_step(ck) : 0;
        CFT_CHECK(t, T >= 0, "seed %u: kill %d: the checkpoint left is not valid", seed, k);
        CFT_CHECK(t, T >= target, "seed %u: kill %d: checkpoint at %d, killed at %d", seed, k, T,
                  target);
        for (f = 0; f < nfiles; f++) {
            snprintf(sa, sizeof sa, "%.256s/straight/%.63s", dir, files[f]);
            snprintf(sb, sizeof sb, "%.400s/%.63s", out, files[f]);
            cft_slurp(sa, buf_a, sizeof buf_a);
            CFT_CHECK(t, file_equals(sb, "OLD\n") || file_equals(sb, buf_a),
                      "seed %u: kill %d: --out/%s is neither the old file nor the complete new one",
                      seed, k, files[f]);
        }
        snprintf(a, sizeof a, "%s/resumed%d", dir, k);
        if (T > 0) CFT_CHECK(t, sh("%s run --resume %s --out %s >/dev/null 2>&1", ck, a) == 0,
                             "seed %u: resume after kill %d failed", seed, k);
        else CFT_CHECK(t, sh("%s run %s --out %s >/dev/null 2>&1", scene, a) == 0, "rerun");
        snprintf(sa, sizeof sa, "%s/straight", dir);
        CFT_CHECK(t, same_dir(sa, a, why, sizeof why),
                  "seed %u: kill %d (%s), checkpoint at timestep %d, resumed: %s", seed, k,
                  target ? "by timestep" : "by time", T, why);
        if (target) snprintf(one, sizeof one, " %d(at %d)%s", T, target, r ? "" : "(finished)");
        else snprintf(one, sizeof one, " %d%s", T, r ? "" : "(finished)");
        strncat(list, one, sizeof list - strlen(list) - 1);
    }
    printf("  sigkill: %d of 3 runs killed at their timestep, %d of 3 by time; resumed from "
           "timesteps%s\n", killed_by_step, killed - killed_by_step, list);
    CFT_CHECK(t, killed_by_step == 3, "seed %u: only %d of the 3 runs were killed at their timestep",
              seed, killed_by_step);
}

/* Scene s with key k (0..24, the scene's keys in the order a checkpoint holds them after L, H
 * and S1) changed to another value, that key alone (k halved: a smaller k keeps dt within
 * its bound); returns the key's name, NULL past the last. */
static const char *other_key(cf_scene *s, int k)
{
    switch (k) {
    case 0: s->S2 *= 1.0 + 1e-12; return "S2";
    case 1: s->td += 1; return "td";
    case 2: s->b *= 1.0 + 1e-12; return "b";
    case 3: s->r *= 1.0 + 1e-12; return "r";
    case 4: s->dry_tol *= 2.0; return "dry_tol";
    case 5: s->dt *= 0.999; return "dt";
    case 6: s->ftol *= 2.0; return "ftol";
    case 7: s->criterion = CF_CRIT_STAGNATION_REL; return "criterion";
    case 8: s->breaks = CF_BREAK_UNTIL_STABLE; return "breaks";
    case 9: s->adhesion_dries = !s->adhesion_dries; return "adhesion_dries";
    case 10: s->tension_only = !s->tension_only; return "tension_only";
    case 11: s->tie_tol *= 2.0; return "tie_tol";
    case 12: s->vth = 1e-4; return "vth";
    case 13: s->slip_ky *= 2.0; return "slip_ky";
    case 14: s->slip_rule = CF_SLIP_COULOMB; return "slip_rule";
    case 15: s->stop = CF_STOP_FIRST; return "stop";
    case 16: s->max_steps += 1; return "max_steps";
    case 17: s->max_updates += 1; return "max_updates";
    case 18: s->solver = CF_SOLVER_FLOW; return "solver";
    case 19: s->fixed_updates = 400; return "fixed_updates";
    case 20: s->dry_schedule = CF_DRY_FRONT; return "dry_schedule";
    case 21: s->slip_site = CF_SLIP_BOTTOM; return "slip_site";
    case 22: s->peel_rule = CF_PEEL_SIDE; return "peel_rule";
    case 23: s->flow_m += 1; return "flow_m";
    case 24: s->k *= 0.5; return "k";
    default: return NULL;
    }
}

/* A checkpoint restores only into the scene it was saved from: the small film's checkpoint at
 * T = 3 against the same scene with each key changed in turn (each change a valid scene) is
 * CF_ERR_CKPT_SCENE, and against the scene itself CF_OK; substrate_k on a sliding film. */
static void test_rejects_other_scene_keys(cft *t)
{
    cf_scene s, other;
    cft_sim w;
    size_t n;
    int k, T;
    const char *key;
    cft_small_film(&s);
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "init");
    for (T = 0; T < 3; T++) CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "step %d", T + 1);
    n = save(t, w.sim, ua);
    cft_sim_close(&w);
    CFT_REQUIRE(t, n > 0 && restore_into(&s, ua, n) == CF_OK, "the intact checkpoint is rejected");
    for (k = 0; (other = s, key = other_key(&other, k)) != NULL; k++) {
        const char *field = 0, *why = 0;
        cf_status st;
        CFT_CHECK(t, cf_scene_validate(&other, &field, &why) == CF_OK,
                  "%s changed: the scene is rejected on %s", key, field ? field : "?");
        st = restore_into(&other, ua, n);
        CFT_CHECK(t, st == CF_ERR_CKPT_SCENE, "another %s: %s", key, cf_status_name(st));
    }
    /* substrate_k, the last key, needs slip on the substrate to be anything but 0: a film
     * with vth 1e-4 and substrate_k 1, saved at T = 1, against substrate_k 2 */
    cft_small_film(&s);
    s.vth = 1e-4;
    s.substrate_k = 1.0;
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL && cf_step(w.sim) == CF_OK, "slip film");
    n = save(t, w.sim, ua);
    cft_sim_close(&w);
    other = s;
    other.substrate_k = 2.0;
    CFT_CHECK(t, n > 0 && restore_into(&s, ua, n) == CF_OK &&
                     cf_scene_validate(&other, 0, 0) == CF_OK &&
                     restore_into(&other, ua, n) == CF_ERR_CKPT_SCENE,
              "another substrate_k: %s", cf_status_name(restore_into(&other, ua, n)));
}

/* A break event naming a spring that does not exist is corrupt, however well sealed: the run
 * of rejects_resealed (a 6 x 2 film broken by T = 20) saved, its first event's spring set to -1
 * and to the number of springs, resealed; so is a broken flag of 2 (spring 0's, and the last spring's, one byte each). The events are the 24 bytes each (timestep, spring,
 * strain, updates) before the crack widths (8 bytes each) and the trailer. */
static void test_rejects_bad_break_spring(cft *t)
{
    cf_scene s;
    size_t n, at, i;
    int springs = 0, widths = 0, breaks = 0, c;
    n = save_broken_6x2(t, &s, &springs, &breaks, &widths);
    CFT_REQUIRE(t, breaks > 0 && n > 0, "no breaks by T = 20, or no save");
    at = n - 8 - 8 * (size_t)widths - 24 * (size_t)breaks + 4; /* event 0's spring */
    for (c = 0; c < 2; c++) {
        const uint32_t bad = c ? (uint32_t)springs : 0xffffffffu;
        memcpy(ub, ua, n);
        for (i = 0; i < 4; i++) ub[at + i] = (unsigned char)(bad >> (8 * i));
        reseal(ub, n);
        CFT_CHECK(t, restore_into(&s, ub, n) == CF_ERR_CKPT_CORRUPT,
                  "break event with spring %d of %d: not corrupt", c ? springs : -1, springs);
    }
    /* a broken flag that is neither 0 nor 1 (spring 0's, the first of the springs bytes before
     * the events) is corrupt too */
    memcpy(ub, ua, n);
    ub[n - 8 - 8 * (size_t)widths - 24 * (size_t)breaks - (size_t)springs] = 2;
    reseal(ub, n);
    CFT_CHECK(t, restore_into(&s, ub, n) == CF_ERR_CKPT_CORRUPT, "broken flag 2: not corrupt");
    /* and the last spring's flag, the byte just before the events */
    memcpy(ub, ua, n);
    ub[n - 8 - 8 * (size_t)widths - 24 * (size_t)breaks - 1] = 2;
    reseal(ub, n);
    CFT_CHECK(t, restore_into(&s, ub, n) == CF_ERR_CKPT_CORRUPT, "the last spring's broken flag "
              "2: not corrupt");
    /* the intact bytes resealed are accepted: the edit is refused, not the sealing */
    memcpy(ub, ua, n);
    reseal(ub, n);
    CFT_CHECK(t, restore_into(&s, ub, n) == CF_OK, "the resealed intact checkpoint is rejected");
}

/* Four bytes are enough to tell: a buffer of 4 (or 5) bytes that are not the magic is no
 * checkpoint, CF_ERR_CKPT_FORMAT (clayfilm.h: not a clayfilm checkpoint), whereas the first 4
 * (or 5) bytes of a real save, the magic then nothing, are a cut checkpoint,
 * CF_ERR_CKPT_CORRUPT. The junk is the save's own first bytes with the first one flipped. */
static void test_short_buffers(cft *t)
{
    cf_scene s;
    cft_sim w;
    size_t n, len;
    cft_film_scene(&s, 6, 2);
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "init");
    n = save(t, w.sim, ua);
    cft_sim_close(&w);
    CFT_REQUIRE(t, n > 5, "no save");
    memcpy(ub, ua, n);
    ub[0] ^= 0xff;
    for (len = 4; len <= 5; len++) {
        CFT_CHECK(t, restore_into(&s, ub, len) == CF_ERR_CKPT_FORMAT, "%lu bytes, not the "
                  "magic: %s", (unsigned long)len, cf_status_name(restore_into(&s, ub, len)));
        CFT_CHECK(t, restore_into(&s, ua, len) == CF_ERR_CKPT_CORRUPT, "the first %lu bytes of "
                  "a save: %s", (unsigned long)len, cf_status_name(restore_into(&s, ua, len)));
    }
}

/* Save the state of scene s after `steps` timesteps from a workspace first filled with byte
 * `fill`, into a new buffer (*len bytes; NULL when a call fails). */
static unsigned char *save_after(const cf_scene *s, int steps, int fill, size_t *len)
{
    size_t n = 0;
    unsigned char *mem, *buf = NULL;
    cf_sim *sim = NULL;
    int k, ok;
    *len = 0;
    if (cf_workspace_bytes(s, &n) != CF_OK || !(mem = malloc(n))) return NULL;
    memset(mem, fill, n);
    ok = cf_init(s, mem, n, &sim) == CF_OK;
    for (k = 0; ok && k < steps; k++) ok = cf_step(sim) == CF_OK;
    if (ok && cf_checkpoint_bytes(sim, len) == CF_OK && (buf = malloc(*len)) != NULL &&
        cf_checkpoint_save(sim, buf, *len, NULL) != CF_OK) {
        free(buf);
        buf = NULL;
    }
    free(mem);
    return buf;
}

/* What the workspace held before cf_init shows in nothing after it: the same saves from a
 * workspace of zero bytes and from one of 0xa5 bytes, for the small film right after cf_init
 * and after 3 timesteps on a sliding substrate with substrate springs (vth 1e-4, substrate_k
 * 1). */
static void test_init_independent_of_workspace(cft *t)
{
    int c;
    for (c = 0; c < 2; c++) {
        cf_scene s;
        size_t len[2], i;
        unsigned char *buf[2];
        cft_small_film(&s);
        if (c) {
            s.vth = 1e-4;
            s.substrate_k = 1.0;
        }
        buf[0] = save_after(&s, c ? 3 : 0, 0x00, &len[0]);
        buf[1] = save_after(&s, c ? 3 : 0, 0xa5, &len[1]);
        CFT_CHECK(t, buf[0] && buf[1] && len[0] == len[1],
                  "%s: saves of %zu and %zu bytes", c ? "slip" : "init", len[0], len[1]);
        if (buf[0] && buf[1] && len[0] == len[1]) {
            for (i = 0; i < len[0] && buf[0][i] == buf[1][i]; i++) {}
            CFT_CHECK(t, i == len[0], "%s: the saves differ first at byte %zu of %zu",
                      c ? "slip" : "init", i, len[0]);
        }
        free(buf[0]);
        free(buf[1]);
    }
}

/* An error is final, and so it is after a restore: the small film capped at 6/10 of its first
 * timestep's updates fails there with CF_ERR_UPDATE_LIMIT; its save, restored elsewhere, must
 * save to the same bytes (the error is one of the saved fields) and step to that error again. */
static void test_error_restored(cft *t)
{
    cf_scene s;
    cft_sim a, b;
    cf_status st;
    size_t n, m;
    int64_t full;
    cft_small_film(&s);
    CFT_REQUIRE(t, cft_sim_open(&a, &s) && cf_step(a.sim) == CF_OK, "uncapped first timestep");
    full = a.sim->updates;
    cft_sim_close(&a);
    s.max_updates = full * 6 / 10;
    CFT_REQUIRE(t, cft_sim_open(&a, &s), "init");
    st = cf_step(a.sim);
    CFT_REQUIRE(t, st == CF_ERR_UPDATE_LIMIT, "capped at %lld of %lld updates: %s",
                (long long)s.max_updates, (long long)full, cf_status_name(st));
    n = save(t, a.sim, ua);
    cft_sim_close(&a);
    CFT_REQUIRE(t, n > 0 && cft_sim_open(&b, &s), "save and init");
    CFT_REQUIRE(t, cf_checkpoint_restore(b.sim, ua, n) == CF_OK, "restore");
    m = save(t, b.sim, ub);
    CFT_CHECK(t, m == n && memcmp(ua, ub, n) == 0, "the restored failed run saves to other bytes");
    st = cf_step(b.sim);
    CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT, "the restored failed run steps to %s",
              cf_status_name(st));
    cft_sim_close(&b);
}

void suite_checkpoint(cft *t)
{
    cft_run(t, "checkpoint/roundtrip", CFT_QUICK, test_roundtrip);
    cft_run(t, "checkpoint/restore_over_filled_workspace", CFT_QUICK,
            test_restore_over_filled_workspace);
    cft_run(t, "checkpoint/roundtrip_dirty", CFT_FULL, test_roundtrip_dirty);
    cft_run(t, "checkpoint/roundtrip_more", CFT_FULL, test_roundtrip_more);
    cft_run(t, "checkpoint/rejects", CFT_QUICK, test_rejects);
    cft_run(t, "checkpoint/rejects_resealed", CFT_QUICK, test_rejects_resealed);
    cft_run(t, "checkpoint/rejects_bad_break_spring", CFT_QUICK, test_rejects_bad_break_spring);
    cft_run(t, "checkpoint/short_buffers", CFT_QUICK, test_short_buffers);
    cft_run(t, "checkpoint/rejects_long_lists", CFT_QUICK, test_rejects_long_lists);
    cft_run(t, "checkpoint/rejects_impossible_updates", CFT_QUICK,
            test_rejects_impossible_updates);
    cft_run(t, "checkpoint/frame", CFT_QUICK, test_frame);
    cft_run(t, "checkpoint/restores_every_field", CFT_QUICK, test_restores_every_field);
    cft_run(t, "checkpoint/rejects_other_scene_keys", CFT_QUICK, test_rejects_other_scene_keys);
    cft_run(t, "checkpoint/tripwire", CFT_QUICK, test_tripwire);
    cft_run(t, "checkpoint/error_restored", CFT_QUICK, test_error_restored);
    cft_run(t, "checkpoint/init_independent_of_workspace", CFT_QUICK,
            test_init_independent_of_workspace);
    cft_run(t, "checkpoint/cli_rejects", CFT_QUICK, test_cli_rejects);
    cft_run(t, "checkpoint/resume_snapshots", CFT_QUICK, test_resume_snapshots);
    cft_run(t, "checkpoint/sigkill", CFT_FULL, test_sigkill);
}
