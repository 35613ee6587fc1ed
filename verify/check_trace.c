/* check_trace.c - suite "trace": where two runs part (include/clayfilm.h, TRACING; `clayfilm run
 * --trace`, `--dump-at`, `clayfilm diff`). The core's records and capture against what the run
 * itself shows at the ends of timesteps, every solver's records, the full buffer reported; the
 * CLI's trace of a run against the trace of the same run resumed from a checkpoint; diff on
 * identical traces, on a trace with one hash changed, on dumps one ulp apart, on bad input.
 * Scratch space: CFT_TMP/trace (runner.h). */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "runner.h"
#include "util.h"

#define WORK CFT_TMP "/trace"
#define SCENE "golden/small_coarse.scene" /* L = 12, H = 3, 159 timesteps, 0.1 s */
#define MAX_RECORDS 100000

static cf_trace_record records[MAX_RECORDS];

/* The scene of golden/small_coarse.scene, made here (the core tests read no file). */
static void coarse(cf_scene *s)
{
    cft_film_scene(s, 12, 3);
    s->dt = 0.02;
    s->ftol = 1e-5;
}

static uint64_t final_hash(const cf_scene *s, int steps)
{
    cft_sim w;
    uint64_t h = 0;
    if (!cft_sim_open(&w, s)) return 0;
    if (cft_step_to(w.sim, steps) == 0) h = cf_state_hash(w.sim);
    cft_sim_close(&w);
    return h;
}

/* A capture of timestep T at update u (0: T's end) into the caller's arrays, not yet taken. */
static cf_capture capture_of(int T, int64_t u, double *x, double *y, double *natural,
                             unsigned char *broken)
{
    cf_capture c;
    memset(&c, 0, sizeof c);
    c.timestep = T;
    c.update = u;
    c.x = x;
    c.y = y;
    c.natural = natural;
    c.broken = broken;
    return c;
}

/* Paper scheme, a record at every update: timestep T's records are exactly its updates 1..K,
 * where K is what cf_result says T took; in a timestep that broke nothing, the last record is
 * the state cf_step leaves (same hash); and the trace changes no bit of the run. */
static void test_records_every_update(cft *t)
{
    cf_scene s;
    cft_sim w;
    int64_t before = 0;
    int breaks_before = 0, checked_ends = 0, T;
    coarse(&s);
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "cf_init");
    CFT_REQUIRE(t, cf_trace_set(w.sim, records, MAX_RECORDS, 1) == CF_OK, "cf_trace_set");
    for (T = 1; !cf_done(w.sim); T++) {
        cf_result r;
        size_t n = 0, i;
        uint64_t lost = 1;
        const cf_trace_record *rec;
        CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "cf_step %d", T);
        rec = cf_trace_take(w.sim, &n, &lost);
        cf_result_get(w.sim, &r);
        CFT_CHECK(t, lost == 0, "timestep %d: %lu records lost", T, (unsigned long)lost);
        CFT_CHECK(t, (int64_t)n == r.updates - before, "timestep %d: %lu records for %ld updates",
                  T, (unsigned long)n, (long)(r.updates - before));
        for (i = 0; i < n; i++)
            CFT_CHECK(t, rec[i].timestep == T && rec[i].update == (int64_t)i + 1,
                      "timestep %d: record %lu is (%d, %ld)", T, (unsigned long)i,
                      rec[i].timestep, (long)rec[i].update);
        if (n > 0 && r.breaks == breaks_before) {
            CFT_CHECK(t, rec[n - 1].hash == r.hash, "timestep %d broke nothing: its last record "
                      "%016llx is not the state it ends in, %016llx", T,
                      (unsigned long long)rec[n - 1].hash, (unsigned long long)r.hash);
            checked_ends++;
        }
        before = r.updates;
        breaks_before = r.breaks;
    }
    CFT_CHECK(t, checked_ends > 10, "only %d timesteps without a break were checked", checked_ends);
    CFT_CHECK(t, cf_state_hash(w.sim) == final_hash(&s, 1000000), "tracing changed the run");
    cft_sim_close(&w);
}

/* Every solver makes records (once per multiple of `every`, in order, within the timestep's
 * count) and keeps its run bit for bit. */
static void test_every_solver(cft *t)
{
    static const struct { cf_solver solver; int force; const char *name; } solvers[] = {
        {CF_SOLVER_PAPER, 0, "paper"}, {CF_SOLVER_FLOW, 0, "flow"},
        {CF_SOLVER_FLOW2, 0, "flow2"}, {CF_SOLVER_FIRE, 1, "fire"},
        {CF_SOLVER_CG, 1, "cg"},       {CF_SOLVER_NEWTON, 1, "newton"}};
    const int64_t every = 3;
    size_t k;
    for (k = 0; k < sizeof solvers / sizeof solvers[0]; k++) {
        cf_scene s;
        cft_sim w;
        int64_t before = 0;
        long total = 0;
        int T;
        coarse(&s);
        s.solver = solvers[k].solver;
        if (solvers[k].force) s.criterion = CF_CRIT_FORCE;
        CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "%s: cf_init", solvers[k].name);
        CFT_REQUIRE(t, cf_trace_set(w.sim, records, MAX_RECORDS, every) == CF_OK, "trace_set");
        for (T = 1; T <= 12 && !cf_done(w.sim); T++) {
            cf_result r;
            size_t n = 0, i;
            uint64_t lost = 1;
            const cf_trace_record *rec;
            CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "%s: cf_step %d", solvers[k].name, T);
            rec = cf_trace_take(w.sim, &n, &lost);
            cf_result_get(w.sim, &r);
            CFT_CHECK(t, lost == 0, "%s: lost records", solvers[k].name);
            /* one record per multiple of `every` the count passed: the k-th at or past k every */
            CFT_CHECK(t, (int64_t)n == (r.updates - before) / every, "%s: timestep %d: %lu records "
                      "for %ld updates", solvers[k].name, T, (unsigned long)n,
                      (long)(r.updates - before));
            for (i = 0; i < n; i++)
                CFT_CHECK(t, rec[i].timestep == T && rec[i].update >= every * ((int64_t)i + 1) &&
                                 rec[i].update < every * ((int64_t)i + 2) &&
                                 rec[i].update <= r.updates - before,
                          "%s: timestep %d: record %lu at update %ld", solvers[k].name, T,
                          (unsigned long)i, (long)rec[i].update);
            total += (long)n;
            before = r.updates;
        }
        CFT_CHECK(t, total > 0, "%s: no record in %d timesteps", solvers[k].name, T - 1);
        CFT_CHECK(t, cf_state_hash(w.sim) == final_hash(&s, T - 1), "%s: tracing changed the run",
                  solvers[k].name);
        cft_sim_close(&w);
    }
}

/* A buffer the timestep fills: the rest is counted as lost, and the records kept are its
 * first. */
static void test_full_buffer(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_trace_record small[3];
    cf_result r;
    size_t n = 0;
    uint64_t lost = 0;
    const cf_trace_record *rec;
    coarse(&s);
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "cf_init");
    CFT_REQUIRE(t, cf_trace_set(w.sim, small, 3, 1) == CF_OK, "cf_trace_set");
    CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "cf_step");
    rec = cf_trace_take(w.sim, &n, &lost);
    cf_result_get(w.sim, &r);
    CFT_REQUIRE(t, r.updates > 3, "timestep 1 took %ld updates", (long)r.updates);
    CFT_CHECK(t, n == 3 && lost == (uint64_t)r.updates - 3, "%lu records and %lu lost for %ld "
              "updates", (unsigned long)n, (unsigned long)lost, (long)r.updates);
    CFT_CHECK(t, rec == small && rec[2].update == 3, "not the first three records");
    rec = cf_trace_take(w.sim, &n, &lost);
    CFT_CHECK(t, n == 0 && lost == 0, "a take empties the buffer and the count of the lost");
    CFT_CHECK(t, cf_trace_set(w.sim, small, 0, 1) == CF_ERR_RANGE, "capacity 0 accepted");
    CFT_CHECK(t, cf_trace_set(w.sim, small, 3, -1) == CF_ERR_RANGE, "every -1 accepted");
    cft_sim_close(&w);
}

/* The capture: at the end of a timestep, the state cf_step leaves (positions, natural lengths,
 * broken flags, counters, hash); inside one, the state whose hash the record of that point
 * holds; and at the last point of a timestep that broke nothing, the state it ends in. */
static void test_capture(cft *t)
{
    enum { NODES = 4 * 12, SPRINGS = 3 * 11 + 3 * 12 }; /* (H + 1) L, H (L - 1) + H L */
    static double x[NODES], y[NODES], nat[SPRINGS];
    static unsigned char broken[SPRINGS];
    const int T_mid = 9;
    cf_scene s;
    cft_sim w;
    cf_capture end, mid;
    cf_result r;
    uint64_t mid_hash = 0;
    int64_t before = 0;
    size_t n = 0, i;
    int T, k;
    coarse(&s);
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL && cf_node_count(w.sim) == NODES &&
                       cf_spring_count(w.sim) == SPRINGS, "cf_init");
    end = capture_of(T_mid, 0, x, y, nat, broken); /* the end of timestep T_mid */
    CFT_REQUIRE(t, cf_capture_set(w.sim, &end) == CF_OK && !end.taken, "cf_capture_set");
    for (T = 1; T <= T_mid; T++) {
        CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "cf_step");
        CFT_CHECK(t, end.taken == (T == T_mid), "taken = %d after timestep %d", end.taken, T);
        if (T < T_mid) {
            cf_result_get(w.sim, &r);
            before = r.updates;
        }
    }
    cf_result_get(w.sim, &r);
    CFT_CHECK(t, !memcmp(x, cf_positions_x(w.sim), sizeof x) &&
                     !memcmp(y, cf_positions_y(w.sim), sizeof y),
              "end of timestep %d: positions", T_mid);
    for (k = 0; k < SPRINGS; k++) {
        cf_spring_state sp;
        cf_spring_info(w.sim, k, &sp);
        CFT_CHECK(t, nat[k] == sp.natural && broken[k] == sp.broken, "spring %d", k);
    }
    CFT_CHECK(t, end.hash == r.hash && end.updates == r.updates && end.breaks == r.breaks &&
                     end.t_crack == r.t_crack && end.at_update == r.updates - before,
              "end of timestep %d: counters", T_mid);
    cft_sim_close(&w);

    /* inside timestep T_mid, at its update 40: the record of that point */
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "cf_init");
    CFT_REQUIRE(t, cf_trace_set(w.sim, records, MAX_RECORDS, 1) == CF_OK, "cf_trace_set");
    mid = end;
    mid.update = 40;
    CFT_REQUIRE(t, cf_capture_set(w.sim, &mid) == CF_OK, "cf_capture_set");
    for (T = 1; T <= T_mid; T++) {
        const cf_trace_record *rec;
        CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "cf_step");
        rec = cf_trace_take(w.sim, &n, NULL);
        for (i = 0; i < n; i++)
            if (rec[i].timestep == T_mid && rec[i].update == 40) mid_hash = rec[i].hash;
    }
    CFT_CHECK(t, mid.taken && mid.at_update == 40 && mid_hash != 0 && mid.hash == mid_hash,
              "inside timestep %d: taken %d at %ld, hash %016llx, its record's %016llx", T_mid,
              mid.taken, (long)mid.at_update, (unsigned long long)mid.hash,
              (unsigned long long)mid_hash);
    CFT_CHECK(t, mid.updates == before + 40, "the run's updates there: %ld", (long)mid.updates);
    CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "cf_step");
    CFT_CHECK(t, mid.taken && mid.hash == mid_hash, "a capture taken was taken again");
    cft_sim_close(&w);

    /* at the last point of a timestep that breaks nothing (timestep 1): where it ends */
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "cf_init");
    CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "cf_step");
    cf_result_get(w.sim, &r);
    cft_sim_close(&w);
    CFT_REQUIRE(t, r.breaks == 0 && r.updates > 1, "timestep 1 broke a spring");
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "cf_init");
    mid.timestep = 1;
    mid.update = r.updates;
    CFT_REQUIRE(t, cf_capture_set(w.sim, &mid) == CF_OK, "cf_capture_set");
    CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "cf_step");
    CFT_CHECK(t, mid.taken && mid.hash == r.hash &&
                     !memcmp(x, cf_positions_x(w.sim), sizeof x) &&
                     !memcmp(y, cf_positions_y(w.sim), sizeof y),
              "the last point of timestep 1 is not the state it ends in");
    CFT_CHECK(t, cf_capture_set(w.sim, NULL) == CF_OK, "capture off");
    mid.timestep = 0;
    CFT_CHECK(t, cf_capture_set(w.sim, &mid) == CF_ERR_RANGE, "timestep 0 accepted");
    mid.timestep = 1;
    mid.update = -1;
    CFT_CHECK(t, cf_capture_set(w.sim, &mid) == CF_ERR_RANGE, "update -1 accepted");
    mid.update = 0;
    for (k = 0; k < 4; k++) { /* each array the capture writes is required */
        cf_capture bad = mid;
        if (k == 0) bad.x = NULL;
        if (k == 1) bad.y = NULL;
        if (k == 2) bad.natural = NULL;
        if (k == 3) bad.broken = NULL;
        CFT_CHECK(t, cf_capture_set(w.sim, &bad) == CF_ERR_ARG, "array %d NULL accepted", k);
    }
    cft_sim_close(&w);
}

/* Positions at point (T, u) of a fresh run of scene s (cf_capture), into x, y; 1 if taken
 * exactly there. */
static int positions_at(const cf_scene *s, int T, int64_t u, double *x, double *y, size_t nodes)
{
    static double nat[1024];
    static unsigned char broken[1024];
    cft_sim w;
    cf_capture c;
    int k, ok;
    c = capture_of(T, u, x, y, nat, broken);
    if (!cft_sim_open(&w, s)) return 0;
    ok = (size_t)cf_node_count(w.sim) == nodes && cf_spring_count(w.sim) <= 1024 &&
         cf_capture_set(w.sim, &c) == CF_OK;
    for (k = 1; ok && k <= T; k++) ok = cf_step(w.sim) == CF_OK;
    cft_sim_close(&w);
    return ok && c.taken && c.at_update == u;
}

/* flow2 takes a long step back when the paper's stop lies inside it (relax_flow.c): it restores
 * the step's start and evaluates the forces there, which is a point of the count like any
 * other. Records every update: a step of m > 1 (two evaluations, s -> s + 2) followed by that
 * return (s + 3) leaves records s, s + 2, s + 3, and the state at s + 3 is the state at s,
 * taken there exactly. The returns of the first 20 timesteps (there is none in the first 10) must
 * be found so. */
static void test_flow2_return_recorded(cft *t)
{
    enum { NODES = 4 * 12 };
    static double xs[NODES], ys[NODES], xr[NODES], yr[NODES];
    const int steps = 20;
    cf_scene s;
    cft_sim w;
    int T, returns = 0, tried = 0;
    coarse(&s);
    s.solver = CF_SOLVER_FLOW2;
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "cf_init");
    CFT_REQUIRE(t, cf_trace_set(w.sim, records, MAX_RECORDS, 1) == CF_OK, "cf_trace_set");
    for (T = 1; T <= steps; T++) {
        size_t n = 0, i;
        const cf_trace_record *rec;
        CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "cf_step %d", T);
        rec = cf_trace_take(w.sim, &n, NULL);
        for (i = 2; i < n; i++) {
            const int64_t u = rec[i].update;
            if (rec[i - 1].update != u - 1 || rec[i - 2].update != u - 3) continue;
            tried++;
            CFT_REQUIRE(t, positions_at(&s, T, u - 3, xs, ys, NODES) &&
                               positions_at(&s, T, u, xr, yr, NODES),
                        "timestep %d: no capture at update %ld or %ld", T, (long)(u - 3), (long)u);
            if (!memcmp(xs, xr, sizeof xs) && !memcmp(ys, yr, sizeof ys)) returns++;
        }
    }
    cft_sim_close(&w);
    CFT_CHECK(t, returns > 0, "no return of flow2 found in the records of %d timesteps (%d "
              "candidates)", steps, tried);
}

/* ---- the CLI ---------------------------------------------------------------------------- */

/* clayfilm ARGS (printf format), its output in WORK/stdout.txt and WORK/stderr.txt: its exit
 * status. */
static int cli(const char *fmt, ...)
{
    char args[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(args, sizeof args, fmt, ap);
    va_end(ap);
    return cft_cli(WORK, args);
}

/* WORK/NAME into b: its length, or -1. */
static long slurp(const char *name, char *b, size_t cap)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", WORK, name);
    return cft_slurp(path, b, cap);
}

static int spit(const char *name, const char *b)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", WORK, name);
    return cft_write_text(path, b);
}

/* The line that starts with `key` in text (copied into out), or "". */
static const char *line_of(const char *text, const char *key, char *out, size_t n)
{
    const char *p = text;
    out[0] = '\0';
    while (p && *p) {
        if (!strncmp(p, key, strlen(key))) {
            size_t len = strcspn(p, "\n");
            snprintf(out, n, "%.*s", (int)(len < n ? len : n - 1), p);
            return out;
        }
        p = strchr(p, '\n');
        if (p) p++;
    }
    return out;
}

static char text_a[1 << 20], text_b[1 << 20], out[1 << 16];

/* A run's trace against the same run resumed from its checkpoint at timestep 40: the resumed
 * trace starts where the checkpoint was taken, from the state the full run had there (its end
 * of timestep 40), and from then on is the full trace's tail line for line; diff calls them
 * identical. */
static void test_resume(cft *t)
{
    char start[128], want[128];
    const char *tail_a, *tail_b;
    CFT_REQUIRE(t, cft_fresh_dir(WORK) == 0, "cannot make %s", WORK);
    CFT_REQUIRE(t, cli("run %s --trace %s/full.trace --trace-every 500", SCENE, WORK) == 0,
                "traced run failed");
    CFT_REQUIRE(t, cli("run %s --checkpoint %s/ck --checkpoint-every 40 --dump-at 41 %s/d41",
                       SCENE, WORK, WORK) == 0, "run to timestep 41 failed");
    CFT_REQUIRE(t, cli("run --resume %s/ck --trace %s/resumed.trace --trace-every 500", WORK, WORK)
                       == 0, "resumed run failed");
    CFT_REQUIRE(t, slurp("full.trace", text_a, sizeof text_a) > 0 &&
                       slurp("resumed.trace", text_b, sizeof text_b) > 0, "no traces");
    line_of(text_b, "40,0,start,", start, sizeof start);
    CFT_REQUIRE(t, start[0], "the resumed trace does not start at timestep 40");
    /* the full run's end of timestep 40: "40,U,step,HASH" with the same HASH */
    snprintf(want, sizeof want, ",step,%s\n", start + strlen("40,0,start,"));
    tail_a = strstr(text_a, want);
    while (tail_a && tail_a > text_a && tail_a[-1] != '\n') tail_a--;
    CFT_CHECK(t, tail_a && !strncmp(tail_a, "40,", 3),
              "the resumed start %s is not the full run's end of timestep 40", start);
    tail_a = strstr(text_a, "\n41,");
    tail_b = strstr(text_b, "\n41,");
    CFT_REQUIRE(t, tail_a && tail_b, "no timestep 41");
    CFT_CHECK(t, !strcmp(tail_a, tail_b), "the traces part after timestep 40");
    CFT_CHECK(t, cli("diff %s/full.trace %s/resumed.trace", WORK, WORK) == 0,
              "diff full resumed: exit not 0");
    slurp("stdout.txt", out, sizeof out);
    CFT_CHECK(t, !strncmp(out, "identical:", 10), "diff full resumed says: %s", out);
}

/* Two traces of the same run: identical (exit 0); the same with one hash changed: the first
 * difference is that record (its timestep and update, its line), exit 1. */
static void test_diff_traces(cft *t)
{
    char line[128], want[160], got[256], *p;
    int k;
    CFT_REQUIRE(t, cft_fresh_dir(WORK) == 0, "cannot make %s", WORK);
    CFT_REQUIRE(t, cli("run %s --trace %s/a.trace --trace-every 200", SCENE, WORK) == 0 &&
                       cli("run %s --trace %s/b.trace --trace-every 200", SCENE, WORK) == 0,
                "traced runs failed");
    CFT_CHECK(t, cli("diff %s/a.trace %s/b.trace", WORK, WORK) == 0, "identical traces: exit not 0");
    slurp("stdout.txt", out, sizeof out);
    CFT_CHECK(t, !strncmp(out, "identical:", 10), "identical traces: %s", out);
    /* change the hash of the record on line 200 */
    CFT_REQUIRE(t, slurp("a.trace", text_a, sizeof text_a) > 0, "no trace");
    for (p = text_a, k = 1; k < 200 && p; k++) p = strchr(p, '\n') + 1;
    CFT_REQUIRE(t, p && *p >= '0' && *p <= '9', "line 200 is not a record");
    snprintf(line, sizeof line, "%.*s", (int)strcspn(p, "\n"), p);
    p += strcspn(p, "\n") - 1; /* the last hex digit */
    *p = *p == '0' ? '1' : '0';
    CFT_REQUIRE(t, spit("c.trace", text_a) == 0, "cannot write c.trace");
    CFT_CHECK(t, cli("diff %s/b.trace %s/c.trace", WORK, WORK) == 1, "one hash changed: exit not 1");
    slurp("stdout.txt", out, sizeof out);
    {
        long T = 0, U = 0;
        sscanf(line, "%ld,%ld", &T, &U);
        snprintf(want, sizeof want, "first difference: timestep %ld, update %ld", T, U);
    }
    CFT_CHECK(t, !strcmp(line_of(out, "first difference:", got, sizeof got), want),
              "one hash changed (line 200, %s): says '%s', want '%s'", line, got, want);
    snprintf(want, sizeof want, "c.trace:200)");
    CFT_CHECK(t, strstr(line_of(out, "b: ", got, sizeof got), want) != NULL,
              "the changed record is not named with its line: '%s'", got);
}

/* Dumps of two states one ulp apart in one coordinate: that node, that field, "1 ulp". */
static void test_diff_dumps(cft *t)
{
    const int node = 30; /* column 6, row 2 of L = 12 */
    char key[16], got[256], want[160], *p;
    int spring;
    unsigned long long bits;
    CFT_REQUIRE(t, cft_fresh_dir(WORK) == 0, "cannot make %s", WORK);
    CFT_REQUIRE(t, cli("run %s --dump-at 20:50 %s/a.dump", SCENE, WORK) == 0, "dump run failed");
    CFT_CHECK(t, cli("diff %s/a.dump %s/a.dump", WORK, WORK) == 0, "a dump against itself");
    CFT_REQUIRE(t, slurp("a.dump", text_a, sizeof text_a) > 0, "no dump");
    snprintf(key, sizeof key, "\n%d,", node);
    p = strstr(text_a, key);
    CFT_REQUIRE(t, p != NULL, "no node %d", node);
    /* node,column,row,x_bits,x,y_bits,y: y_bits is the sixth field */
    p = strchr(p + 1, ',') + 1;
    p = strchr(p, ',') + 1;
    p = strchr(p, ',') + 1;
    p = strchr(p, ',') + 1;
    p = strchr(p, ',') + 1;
    CFT_REQUIRE(t, sscanf(p, "%16llx", &bits) == 1, "no y bits");
    {
        char hex[17];
        snprintf(hex, sizeof hex, "%016llx", bits + 1);
        memcpy(p, hex, 16);
    }
    CFT_REQUIRE(t, spit("b.dump", text_a) == 0, "cannot write b.dump");
    CFT_CHECK(t, cli("diff %s/a.dump %s/b.dump", WORK, WORK) == 1, "one ulp: exit not 1");
    slurp("stdout.txt", out, sizeof out);
    CFT_CHECK(t, !strcmp(line_of(out, "first difference:", got, sizeof got),
                         "first difference: node 30 (column 6, row 2), y, 1 ulp"),
              "one ulp in node 30's y: says '%s'", got);
    CFT_CHECK(t, !strcmp(line_of(out, "first break difference:", got, sizeof got),
                         "first break difference: none"), "breaks: '%s'", got);

    /* the same dump with one intact spring, the first from 40 on, marked broken in b */
    CFT_REQUIRE(t, slurp("a.dump", text_a, sizeof text_a) > 0, "no dump");
    p = strstr(text_a, "\nspring,a,b,natural_bits,natural,broken\n");
    CFT_REQUIRE(t, p != NULL, "no spring rows");
    for (p = strchr(p + 1, '\n') + 1; *p >= '0' && *p <= '9'; p = strchr(p, '\n') + 1) {
        const char *eol = strchr(p, '\n');
        if (atoi(p) >= 40 && eol[-1] == '0' && eol[-2] == ',') break;
    }
    CFT_REQUIRE(t, *p >= '0' && *p <= '9', "no intact spring from 40 on");
    spring = atoi(p);
    strchr(p, '\n')[-1] = '1';
    CFT_REQUIRE(t, spit("b.dump", text_a) == 0, "cannot write b.dump");
    CFT_CHECK(t, cli("diff %s/a.dump %s/b.dump", WORK, WORK) == 1, "one break: exit not 1");
    slurp("stdout.txt", out, sizeof out);
    snprintf(want, sizeof want, "first break difference: spring %d (broken in b, intact in a; "
             "springs differing: 1)", spring);
    CFT_CHECK(t, !strcmp(line_of(out, "first break difference:", got, sizeof got), want),
              "one break, spring %d: says '%s'", spring, got);
    snprintf(want, sizeof want, "first difference: spring %d, broken in b only", spring);
    CFT_CHECK(t, !strcmp(line_of(out, "first difference:", got, sizeof got), want),
              "one break, spring %d: says '%s'", spring, got);
}

/* golden/traces/NAME.trace (what golden-check diffs a mismatching run against) is the trace of
 * the run golden/NAME.expected records: one record per timestep after the start, the last with
 * the expected hash, and a clean end. */
static void test_golden_traces(cft *t)
{
    static char trace[1 << 16], expected[1 << 12];
    char path[600], want[64], got[64];
    int traces = 0;
    DIR *d = opendir("golden/traces");
    struct dirent *e;
    CFT_REQUIRE(t, d != NULL, "no golden/traces/");
    while ((e = readdir(d)) != NULL) {
        const size_t len = strlen(e->d_name);
        const char *last, *end;
        long steps = -1;
        if (len < 7 || strcmp(e->d_name + len - 6, ".trace")) continue;
        traces++;
        snprintf(path, sizeof path, "golden/traces/%s", e->d_name);
        if (cft_slurp(path, trace, sizeof trace) <= 0) {
            CFT_CHECK(t, 0, "cannot read %s", path);
            continue;
        }
        snprintf(path, sizeof path, "golden/%.*s.expected", (int)(len - 6), e->d_name);
        if (cft_slurp(path, expected, sizeof expected) <= 0) {
            CFT_CHECK(t, 0, "%s: no %s", e->d_name, path);
            continue;
        }
        line_of(expected, "hash: 0x", want, sizeof want);
        if (strstr(expected, "\nsteps: ")) steps = atol(strstr(expected, "\nsteps: ") + 8);
        end = strstr(trace, "\nend: ok\n");
        for (last = end; last && last > trace && last[-1] != '\n'; last--) continue;
        snprintf(got, sizeof got, "%.*s", last ? (int)strcspn(last, "\n") : 0, last ? last : "");
        CFT_CHECK(t, end && strstr(got, ",step,") && !strcmp(strrchr(got, ',') + 1,
                                                             want + strlen("hash: 0x")),
                  "%s ends '%s', %s says '%s'", e->d_name, got, path, want);
        CFT_CHECK(t, strstr(trace, "\nevery: 0\nfrom: 0\n") != NULL,
                  "%s: not the timesteps' ends from the start", e->d_name);
        CFT_CHECK(t, steps > 0 && cft_count_lines(trace) == 5 + 1 + (int)steps + 1,
                  "%s: %d lines for %ld timesteps (5 header lines, the start, the end)",
                  e->d_name, cft_count_lines(trace), steps);
    }
    closedir(d);
    CFT_CHECK(t, traces >= 9, "%d golden traces (the quick set has 9)", traces);
}

/* Bad input: exit 2, and the file and line named. */
static void test_bad_input(cft *t)
{
    static const struct { const char *name, *text, *where; } cases[] = {
        {"bad_hash.trace", "clayfilm trace 1\nscene: x\nevery: 0\nfrom: 0\n"
         "timestep,update,at,hash\n0,0,start,0123456789abcdef\n1,5,step,0123456789abcdeg\n"
         "end: ok\n", "bad_hash.trace:7: hash"},
        {"no_end.trace", "clayfilm trace 1\nscene: x\nevery: 0\nfrom: 0\n"
         "timestep,update,at,hash\n0,0,start,0123456789abcdef\n", "no_end.trace:6: truncated"},
        {"bad_every.trace", "clayfilm trace 1\nscene: x\nevery: -1\n", "bad_every.trace:3:"},
        {"bad_at.trace", "clayfilm trace 1\nscene: x\nevery: 0\nfrom: 0\n"
         "timestep,update,at,hash\n0,0,start,0123456789abcdef\n1,5,stop,0123456789abcdef\n"
         "end: ok\n", "bad_at.trace:7: at"},
        {"short.dump", "clayfilm dump 1\nscene: x\nL: 2\nH: 1\ntimestep: 1\nupdate: 0\n"
         "at_update: 0\nupdates: 0\nbreaks: 0\nt_crack: 0\nt_peel: 0\nt_hcrack: 0\n"
         "hash: 0123456789abcdef\nnode,column,row,x_bits,x,y_bits,y\n"
         "0,0,0,0000000000000000,0,0000000000000000,0\n1,1,0,3ff00000000000,1,0,0\n",
         "short.dump:16: x_bits"},
        {"neither.txt", "hello\n", "neither.txt:1:"}};
    size_t k;
    char err[1024];
    CFT_REQUIRE(t, cft_fresh_dir(WORK) == 0, "cannot make %s", WORK);
    for (k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        CFT_REQUIRE(t, spit(cases[k].name, cases[k].text) == 0, "cannot write");
        CFT_CHECK(t, cli("diff %s/%s %s/%s", WORK, cases[k].name, WORK, cases[k].name) == 2,
                  "%s: exit not 2", cases[k].name);
        slurp("stderr.txt", err, sizeof err);
        CFT_CHECK(t, strstr(err, cases[k].where) != NULL, "%s: stderr '%s' does not name '%s'",
                  cases[k].name, err, cases[k].where);
    }
    CFT_CHECK(t, cli("diff %s/missing.trace %s/missing.trace", WORK, WORK) == 2, "missing file");
    CFT_CHECK(t, cli("diff %s/neither.txt", WORK) == 2, "one file");
    CFT_REQUIRE(t, cli("run %s --trace %s/a.trace", SCENE, WORK) == 0, "traced run");
    CFT_REQUIRE(t, cli("run %s --dump-at 3 %s/a.dump", SCENE, WORK) == 0, "dump run");
    CFT_CHECK(t, cli("diff %s/a.trace %s/a.dump", WORK, WORK) == 2, "a trace against a dump");
    /* the run's own: a point it never reaches, and the options' checks */
    CFT_CHECK(t, cli("run %s --dump-at 3:999999 %s/a.dump", SCENE, WORK) == 2,
                     "a dump point past its timestep's updates: exit not 2");
    CFT_CHECK(t, slurp("a.dump", text_a, sizeof text_a) > 0 && strstr(text_a, "\ntimestep: 3\n"),
              "the failed --dump-at replaced the earlier dump");
    CFT_CHECK(t, cli("run %s --dump-at 9999 %s/x.dump", SCENE, WORK) == 2,
              "a dump after the run's end: exit not 2");
    CFT_CHECK(t, cli("run %s --dump-at 0 %s/x.dump", SCENE, WORK) == 1, "--dump-at 0: not usage");
    CFT_CHECK(t, cli("run %s --trace-every 5", SCENE) == 1, "--trace-every without --trace");
    CFT_CHECK(t, cli("run %s --dump-at 3 %s/x.dump --out %s/o", SCENE, WORK, WORK) == 1,
              "--dump-at with --out");
}

/* A capture at update 1 of a timestep (clayfilm.h: update U >= 1 is the first point of T at
 * which T's count reaches U) is taken there: at_update 1, the run's updates one past the
 * previous timestep's, and the hash of the record made at the same point (records every
 * update). Timestep 1 of the coarse film, whose relaxation takes more than one update. The
 * arrays are filled with a sentinel and have one element more: the capture writes every
 * element it is given and none past them; the substrate row is at its lattice place (no
 * slip: x = i, y = 0), the natural lengths are those the timestep keeps to its end (drying is
 * at its start) and nothing is broken (timestep 1 breaks nothing), so breaks, t_crack, t_peel
 * and t_hcrack are 0 (set to -1 before). */
static void test_capture_first_update(cft *t)
{
    enum { L = 12, NODES = 4 * L, SPRINGS = 3 * 11 + 3 * 12 };
    static double x[NODES + 1], y[NODES + 1], nat[SPRINGS + 1];
    static unsigned char broken[SPRINGS + 1];
    const double sentinel = -7.0;
    cf_scene s;
    cft_sim w;
    cf_capture c;
    cf_result r;
    const cf_trace_record *rec;
    size_t n = 0;
    int k, bad = 0;
    coarse(&s);
    for (k = 0; k <= NODES; k++) x[k] = y[k] = sentinel;
    for (k = 0; k <= SPRINGS; k++) nat[k] = sentinel, broken[k] = 0xee;
    c = capture_of(1, 1, x, y, nat, broken);
    c.breaks = c.t_crack = c.t_peel = c.t_hcrack = -1; /* the core's to write */
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL && cf_node_count(w.sim) == NODES &&
                       cf_spring_count(w.sim) == SPRINGS, "cf_init");
    CFT_REQUIRE(t, cf_trace_set(w.sim, records, MAX_RECORDS, 1) == CF_OK &&
                       cf_capture_set(w.sim, &c) == CF_OK, "cf_trace_set, cf_capture_set");
    CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "cf_step");
    rec = cf_trace_take(w.sim, &n, NULL);
    cf_result_get(w.sim, &r);
    CFT_CHECK(t, c.breaks == 0 && c.t_crack == 0 && c.t_peel == 0 && c.t_hcrack == 0,
              "capture at (1, 1): breaks %d, t_crack %d, t_peel %d, t_hcrack %d, want 0 (as "
              "cf_result there: nothing broken yet)", c.breaks, c.t_crack, c.t_peel, c.t_hcrack);
    CFT_REQUIRE(t, n > 1 && rec[0].timestep == 1 && rec[0].update == 1 && r.breaks == 0,
                "set-up: %lu records in timestep 1, %d breaks", (unsigned long)n, r.breaks);
    CFT_CHECK(t, c.taken && c.at_update == 1 && c.updates == 1 && c.hash == rec[0].hash,
              "capture at (1, 1): taken %d at %ld, run's updates %ld, hash %016llx, the "
              "record's %016llx", c.taken, (long)c.at_update, (long)c.updates,
              (unsigned long long)c.hash, (unsigned long long)rec[0].hash);
    for (k = 0; k < NODES; k++) {
        if (x[k] == sentinel || y[k] == sentinel) bad++;
        if (k < L && (x[k] != (double)k || y[k] != 0.0)) bad++;
    }
    for (k = 0; k < SPRINGS; k++) {
        cf_spring_state sp;
        cf_spring_info(w.sim, k, &sp);
        if (nat[k] != sp.natural || broken[k] != 0) bad++;
    }
    CFT_CHECK(t, bad == 0, "capture at (1, 1): %d elements not written or wrong", bad);
    CFT_CHECK(t, x[NODES] == sentinel && y[NODES] == sentinel && nat[SPRINGS] == sentinel &&
                     broken[SPRINGS] == 0xee, "capture at (1, 1) wrote past the arrays");
    cft_sim_close(&w);
}

/* Records and capture are off after cf_init whatever the workspace held (clayfilm.h: the
 * workspace is the caller's, and cf_trace_take gives NULL, count 0, lost 0 with records off):
 * a workspace filled with 0xa5 bytes, and one filled with the 8-byte little-endian 1 (so
 * that every 8-byte field left unset reads 1: a pointer 0x1, a record every update), then
 * cf_trace_take before and after a timestep. */
static void test_off_after_init(cft *t)
{
    cf_scene s;
    size_t need = 0, n, i;
    uint64_t lost;
    unsigned char *mem;
    cf_sim *sim = NULL;
    const cf_trace_record *rec;
    int fill;
    coarse(&s);
    CFT_REQUIRE(t, cf_workspace_bytes(&s, &need) == CF_OK && (mem = malloc(need)) != NULL,
                "workspace");
    for (fill = 0; fill < 2; fill++) {
        for (i = 0; i < need; i++) mem[i] = fill ? (i % 8 == 0) : 0xa5;
        CFT_REQUIRE(t, cf_init(&s, mem, need, &sim) == CF_OK, "cf_init");
        n = 1;
        lost = 1;
        rec = cf_trace_take(sim, &n, &lost);
        CFT_CHECK(t, rec == NULL && n == 0 && lost == 0, "fill %d, after cf_init: records %p, "
                  "count %lu, lost %lu", fill, (const void *)rec, (unsigned long)n,
                  (unsigned long)lost);
        CFT_CHECK(t, cf_step(sim) == CF_OK, "fill %d: cf_step", fill);
        n = 1;
        lost = 1;
        rec = cf_trace_take(sim, &n, &lost);
        CFT_CHECK(t, rec == NULL && n == 0 && lost == 0, "fill %d, after a timestep: records "
                  "%p, count %lu, lost %lu", fill, (const void *)rec, (unsigned long)n,
                  (unsigned long)lost);
    }
    free(mem);
}

/* cf_trace_set's contract (clayfilm.h, TRACING): CF_ERR_ARG for a NULL buffer with every >= 1,
 * CF_ERR_RANGE for every < 0 or capacity 0 with every >= 1, and then nothing is changed (the
 * records made stay to be taken); a new set drops the records not yet taken; every = 0 turns
 * the records off even with a buffer (cf_trace_take: NULL, count 0, lost 0), and accepts a NULL
 * one. A buffer of 4 records every update on the coarse film: timestep 1 fills it and loses the
 * rest (it takes more than 4 updates). */
static void test_set_arguments(cft *t)
{
    static cf_trace_record buf[4];
    cf_scene s;
    cft_sim w;
    size_t n = 0;
    uint64_t lost = 0;
    const cf_trace_record *rec;
    coarse(&s);
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "cf_init");
    CFT_REQUIRE(t, cf_trace_set(w.sim, buf, 4, 1) == CF_OK && cf_step(w.sim) == CF_OK, "set-up");
    CFT_CHECK(t, cf_trace_set(w.sim, buf, 0, 1) == CF_ERR_RANGE, "capacity 0, every 1: not RANGE");
    CFT_CHECK(t, cf_trace_set(w.sim, buf, 4, -1) == CF_ERR_RANGE, "every -1: not RANGE");
    CFT_CHECK(t, cf_trace_set(w.sim, NULL, 4, 1) == CF_ERR_ARG, "NULL buffer, every 1: not ARG");
    rec = cf_trace_take(w.sim, &n, &lost);
    CFT_CHECK(t, rec == buf && n == 4 && lost > 0, "after the refused sets: records %p (buffer "
              "%p), count %lu, lost %lu: changed", (const void *)rec, (const void *)buf,
              (unsigned long)n, (unsigned long)lost);
    CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "cf_step 2");
    CFT_CHECK(t, cf_trace_set(w.sim, buf, 4, 1) == CF_OK, "set again");
    rec = cf_trace_take(w.sim, &n, &lost);
    CFT_CHECK(t, rec == buf && n == 0 && lost == 0, "a new set keeps %lu records, %lu lost",
              (unsigned long)n, (unsigned long)lost);
    CFT_CHECK(t, cf_trace_set(w.sim, buf, 4, 0) == CF_OK && cf_step(w.sim) == CF_OK, "off");
    rec = cf_trace_take(w.sim, &n, &lost);
    CFT_CHECK(t, rec == NULL && n == 0 && lost == 0, "every 0 with a buffer: records %p, count "
              "%lu, lost %lu", (const void *)rec, (unsigned long)n, (unsigned long)lost);
    CFT_CHECK(t, cf_trace_set(w.sim, NULL, 0, 0) == CF_OK, "NULL buffer, every 0: not OK");
    cft_sim_close(&w);
}

/* Points beyond any count (clayfilm.h: a point T never reaches is never taken): records every
 * INT64_MAX updates and a capture at update INT64_MAX of timestep 3, on the coarse film from
 * timestep 1 to 3 (each timestep's count starts past 0 from timestep 2 on, where the point's
 * sum would pass the int64_t limit). No record, none lost, no capture; the run as without. */
static void test_points_beyond_reach(cft *t)
{
    enum { NODES = 4 * 12, SPRINGS = 3 * 11 + 3 * 12 };
    static double x[NODES], y[NODES], nat[SPRINGS];
    static unsigned char broken[SPRINGS];
    cf_scene s;
    cft_sim w;
    cf_capture c;
    size_t n, made = 0;
    uint64_t lost, lost_all = 0;
    int T;
    coarse(&s);
    c = capture_of(3, INT64_MAX, x, y, nat, broken);
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "cf_init");
    CFT_REQUIRE(t, cf_trace_set(w.sim, records, MAX_RECORDS, INT64_MAX) == CF_OK &&
                       cf_capture_set(w.sim, &c) == CF_OK, "cf_trace_set, cf_capture_set");
    for (T = 1; T <= 3; T++) {
        CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "cf_step %d", T);
        (void)cf_trace_take(w.sim, &n, &lost);
        made += n;
        lost_all += lost;
    }
    CFT_CHECK(t, made == 0 && lost_all == 0 && !c.taken, "points at INT64_MAX: %lu records, %lu "
              "lost, capture taken %d", (unsigned long)made, (unsigned long)lost_all, c.taken);
    CFT_CHECK(t, cf_state_hash(w.sim) == final_hash(&s, 3), "the far points changed the run");
    cft_sim_close(&w);
}

void suite_trace(cft *t)
{
    cft_run(t, "trace/records_every_update", CFT_QUICK, test_records_every_update);
    cft_run(t, "trace/every_solver", CFT_QUICK, test_every_solver);
    cft_run(t, "trace/full_buffer", CFT_QUICK, test_full_buffer);
    cft_run(t, "trace/capture", CFT_QUICK, test_capture);
    cft_run(t, "trace/capture_first_update", CFT_QUICK, test_capture_first_update);
    cft_run(t, "trace/flow2_return_recorded", CFT_QUICK, test_flow2_return_recorded);
    cft_run(t, "trace/off_after_init", CFT_QUICK, test_off_after_init);
    cft_run(t, "trace/set_arguments", CFT_QUICK, test_set_arguments);
    cft_run(t, "trace/points_beyond_reach", CFT_QUICK, test_points_beyond_reach);
    cft_run(t, "trace/resume", CFT_QUICK, test_resume);
    cft_run(t, "trace/diff_traces", CFT_QUICK, test_diff_traces);
    cft_run(t, "trace/diff_dumps", CFT_QUICK, test_diff_dumps);
    cft_run(t, "trace/golden_traces", CFT_QUICK, test_golden_traces);
    cft_run(t, "trace/bad_input", CFT_QUICK, test_bad_input);
}
