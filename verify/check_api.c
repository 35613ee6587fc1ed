/* check_api.c - the NULL rule of include/clayfilm.h ("NULL POINTERS"), function by function:
 * every public function is called with NULL in each pointer argument, and its answer is the one
 * the header documents (CF_ERR_ARG with its outputs zeroed, 0, NULL, the empty result, or an
 * optional output left alone). A function that dereferences NULL crashes cftest, which fails
 * the suite. The table below has one row per function of the header; api/table_covers_header
 * reads the header and fails on a declared function without a row (or a row for none). Also
 * the arguments that are not pointers: a spring index out of range, and a name for every
 * cf_status and cf_outcome. */
#include <stdlib.h>
#include <string.h>

#include "runner.h"

/* What a row's check gets: a sim of the default scene at T = 1, and that scene. */
typedef struct api_env {
    cf_sim *sim;
    const cf_scene *scene;
} api_env;

typedef struct api_row {
    const char *name;
    void (*check)(cft *t, const api_env *e);
} api_row;

static void scene_default_for(cft *t, const api_env *e)
{
    (void)t;
    (void)e;
    cf_scene_default_for(NULL, CF_SCENE_MAGIC); /* documented to do nothing: no crash */
    cf_scene_default(NULL);
}

static void scene_validate(cft *t, const api_env *e)
{
    const char *field = "x", *why = "x";
    CFT_CHECK(t, cf_scene_validate(NULL, NULL, NULL) == CF_ERR_ARG, "validate(NULL, NULL, NULL)");
    CFT_CHECK(t, cf_scene_validate(NULL, &field, &why) == CF_ERR_ARG && why && *why,
              "validate(NULL): not CF_ERR_ARG with a reason");
    CFT_CHECK(t, cf_scene_validate(e->scene, NULL, NULL) == CF_OK,
              "validate(scene, NULL, NULL): field and why are optional");
    field = "x";
    why = "x";
    CFT_CHECK(t, cf_scene_validate(e->scene, &field, &why) == CF_OK && field && !*field && why &&
                     !*why,
              "validate(scene) accepted it but left field '%s', why '%s' (want both \"\")",
              field ? field : "(null)", why ? why : "(null)");
}

static void workspace_bytes(cft *t, const api_env *e)
{
    size_t n = 7;
    CFT_CHECK(t, cf_workspace_bytes(NULL, &n) == CF_ERR_ARG && n == 0,
              "workspace_bytes(NULL, &n): want CF_ERR_ARG, n = 0 (n = %lu)", (unsigned long)n);
    CFT_CHECK(t, cf_workspace_bytes(e->scene, NULL) == CF_ERR_ARG,
              "workspace_bytes(scene, NULL): bytes is required");
}

static void init(cft *t, const api_env *e)
{
    static double mem[1 << 15];
    cf_sim *sim = (cf_sim *)mem;
    CFT_CHECK(t, cf_init(NULL, mem, sizeof mem, &sim) == CF_ERR_ARG && sim == NULL,
              "init(NULL scene): want CF_ERR_ARG, *sim = NULL");
    sim = (cf_sim *)mem;
    CFT_CHECK(t, cf_init(e->scene, NULL, sizeof mem, &sim) == CF_ERR_ARG && sim == NULL,
              "init(NULL mem): want CF_ERR_ARG, *sim = NULL");
    CFT_CHECK(t, cf_init(e->scene, mem, sizeof mem, NULL) == CF_ERR_ARG,
              "init(NULL out): want CF_ERR_ARG");
}

static void step(cft *t, const api_env *e)
{
    (void)e;
    CFT_CHECK(t, cf_step(NULL) == CF_ERR_ARG, "step(NULL)");
}

static void run(cft *t, const api_env *e)
{
    (void)e;
    CFT_CHECK(t, cf_run(NULL) == CF_ERR_ARG, "run(NULL)");
}

static void done(cft *t, const api_env *e)
{
    (void)e;
    CFT_CHECK(t, cf_done(NULL) == 0, "done(NULL) = %d, want 0", cf_done(NULL));
}

static void result_get(cft *t, const api_env *e)
{
    cf_result r;
    memset(&r, 0xa5, sizeof r);
    cf_result_get(NULL, &r);
    CFT_CHECK(t, r.outcome == CF_OUTCOME_NONE && r.t_crack == 0 && r.t_peel == 0 &&
                     r.t_hcrack == 0 && r.steps == 0 && r.updates == 0 && r.breaks == 0 &&
                     r.pieces == 0 && r.cracks_top == 0 && r.cracks_through == 0 &&
                     r.cracks_half == 0 && r.cracks_pieces == 0 && r.fmax == 0.0 && r.hash == 0,
              "result_get(NULL, &r): not the empty result");
    cf_result_get(e->sim, NULL);
    cf_result_get(NULL, NULL);
}

static void breaks(cft *t, const api_env *e)
{
    int count = 7;
    CFT_CHECK(t, cf_breaks(NULL, &count) == NULL && count == 0, "breaks(NULL, &count)");
    CFT_CHECK(t, cf_breaks(NULL, NULL) == NULL, "breaks(NULL, NULL)");
    CFT_CHECK(t, cf_breaks(e->sim, NULL) != NULL, "breaks(sim, NULL): count is optional");
}

static void crack_widths(cft *t, const api_env *e)
{
    int count = 7;
    CFT_CHECK(t, cf_crack_widths(NULL, &count) == NULL && count == 0, "crack_widths(NULL, &count)");
    CFT_CHECK(t, cf_crack_widths(NULL, NULL) == NULL, "crack_widths(NULL, NULL)");
    CFT_CHECK(t, cf_crack_widths(e->sim, NULL) != NULL, "crack_widths(sim, NULL): count optional");
}

static void node_count(cft *t, const api_env *e)
{
    (void)e;
    CFT_CHECK(t, cf_node_count(NULL) == 0, "node_count(NULL)");
}

static void spring_count(cft *t, const api_env *e)
{
    (void)e;
    CFT_CHECK(t, cf_spring_count(NULL) == 0, "spring_count(NULL)");
}

static void positions_x(cft *t, const api_env *e)
{
    (void)e;
    CFT_CHECK(t, cf_positions_x(NULL) == NULL, "positions_x(NULL)");
}

static void positions_y(cft *t, const api_env *e)
{
    (void)e;
    CFT_CHECK(t, cf_positions_y(NULL) == NULL, "positions_y(NULL)");
}

static void spring_info(cft *t, const api_env *e)
{
    cf_spring_state st;
    CFT_CHECK(t, cf_spring_info(NULL, 0, &st) == CF_ERR_ARG, "spring_info(NULL, 0, &st)");
    CFT_CHECK(t, cf_spring_info(e->sim, 0, NULL) == CF_ERR_ARG, "spring_info(sim, 0, NULL)");
}

static void state_hash(cft *t, const api_env *e)
{
    (void)e;
    CFT_CHECK(t, cf_state_hash(NULL) == 0, "state_hash(NULL)");
}

/* The tracing switches take NULL for "off" (the header's one exception); each row leaves the
 * shared sim with tracing off again. */
static void trace_set(cft *t, const api_env *e)
{
    cf_trace_record rec[1];
    CFT_CHECK(t, cf_trace_set(NULL, rec, 1, 1) == CF_ERR_ARG, "trace_set(NULL sim)");
    CFT_CHECK(t, cf_trace_set(e->sim, NULL, 1, 1) == CF_ERR_ARG, "trace_set(sim, NULL, 1, 1)");
    CFT_CHECK(t, cf_trace_set(e->sim, NULL, 0, 0) == CF_OK, "trace_set(sim, NULL, 0, 0): off");
}

static void trace_take(cft *t, const api_env *e)
{
    size_t count = 7;
    uint64_t lost = 7;
    CFT_CHECK(t, cf_trace_take(NULL, &count, &lost) == NULL && count == 0 && lost == 0,
              "trace_take(NULL, &count, &lost)");
    CFT_CHECK(t, cf_trace_take(NULL, NULL, NULL) == NULL, "trace_take(NULL, NULL, NULL)");
    (void)cf_trace_take(e->sim, NULL, NULL); /* both outputs optional: no crash */
}

static void capture_set(cft *t, const api_env *e)
{
    double v[1];
    unsigned char b[1];
    cf_capture c;
    memset(&c, 0, sizeof c);
    c.timestep = 1;
    c.x = c.y = c.natural = v;
    c.broken = b;
    CFT_CHECK(t, cf_capture_set(NULL, &c) == CF_ERR_ARG, "capture_set(NULL, &c)");
    c.natural = NULL;
    CFT_CHECK(t, cf_capture_set(e->sim, &c) == CF_ERR_ARG, "capture_set: a NULL array in *c");
    CFT_CHECK(t, cf_capture_set(e->sim, NULL) == CF_OK, "capture_set(sim, NULL): off");
}

static void dry_saturated_timestep(cft *t, const api_env *e)
{
    (void)e;
    CFT_CHECK(t, cf_dry_saturated_timestep(NULL) == 0, "dry_saturated_timestep(NULL)");
}

static void fnv1a64(cft *t, const api_env *e)
{
    (void)e;
    CFT_CHECK(t, cf_fnv1a64(42, NULL, 8) == 42, "fnv1a64(42, NULL, 8): want 42 unchanged");
}

/* No pointer argument: the row records that the function was looked at. */
static void no_pointer(cft *t, const api_env *e)
{
    (void)t;
    (void)e;
}

/* A name for a value outside the enum is a static string, never NULL. */
static void status_name(cft *t, const api_env *e)
{
    (void)e;
    CFT_CHECK(t, cf_status_name((cf_status)99) != NULL, "status_name(99) is NULL");
}

static void outcome_name(cft *t, const api_env *e)
{
    (void)e;
    CFT_CHECK(t, cf_outcome_name((cf_outcome)99) != NULL, "outcome_name(99) is NULL");
}

static void checkpoint_bytes(cft *t, const api_env *e)
{
    size_t n = 7;
    CFT_CHECK(t, cf_checkpoint_bytes(NULL, &n) == CF_ERR_ARG && n == 0,
              "checkpoint_bytes(NULL, &n): want CF_ERR_ARG, n = 0 (n = %lu)", (unsigned long)n);
    CFT_CHECK(t, cf_checkpoint_bytes(e->sim, NULL) == CF_ERR_ARG, "checkpoint_bytes(sim, NULL)");
}

static void checkpoint_save(cft *t, const api_env *e)
{
    size_t need = 0, written = 7;
    void *buf;
    CFT_REQUIRE(t, cf_checkpoint_bytes(e->sim, &need) == CF_OK, "checkpoint_bytes");
    buf = malloc(need);
    CFT_REQUIRE(t, buf != NULL, "malloc");
    CFT_CHECK(t, cf_checkpoint_save(NULL, buf, need, &written) == CF_ERR_ARG && written == 0,
              "checkpoint_save(NULL sim): want CF_ERR_ARG, written = 0");
    written = 7;
    CFT_CHECK(t, cf_checkpoint_save(e->sim, NULL, need, &written) == CF_ERR_ARG && written == 0,
              "checkpoint_save(NULL buf): want CF_ERR_ARG, written = 0");
    CFT_CHECK(t, cf_checkpoint_save(e->sim, buf, need, NULL) == CF_OK,
              "checkpoint_save(sim, buf, need, NULL): written is optional");
    free(buf);
}

static void checkpoint_restore(cft *t, const api_env *e)
{
    unsigned char buf[64] = {0};
    CFT_CHECK(t, cf_checkpoint_restore(NULL, buf, sizeof buf) == CF_ERR_ARG, "restore(NULL sim)");
    CFT_CHECK(t, cf_checkpoint_restore(e->sim, NULL, 64) == CF_ERR_ARG, "restore(NULL buf)");
}

static const api_row rows[] = {
    {"cf_scene_default_for", scene_default_for},
    {"cf_scene_validate", scene_validate},
    {"cf_workspace_bytes", workspace_bytes},
    {"cf_init", init},
    {"cf_step", step},
    {"cf_run", run},
    {"cf_done", done},
    {"cf_result_get", result_get},
    {"cf_breaks", breaks},
    {"cf_crack_widths", crack_widths},
    {"cf_node_count", node_count},
    {"cf_spring_count", spring_count},
    {"cf_positions_x", positions_x},
    {"cf_positions_y", positions_y},
    {"cf_spring_info", spring_info},
    {"cf_state_hash", state_hash},
    {"cf_fnv1a64", fnv1a64},
    {"cf_exp", no_pointer},
    {"cf_log", no_pointer},
    {"cf_dry_length", no_pointer},
    {"cf_dry_min", no_pointer},
    {"cf_dry_saturation_step", no_pointer},
    {"cf_dry_saturated_timestep", dry_saturated_timestep},
    {"cf_checkpoint_bytes", checkpoint_bytes},
    {"cf_checkpoint_save", checkpoint_save},
    {"cf_checkpoint_restore", checkpoint_restore},
    {"cf_trace_set", trace_set},
    {"cf_trace_take", trace_take},
    {"cf_capture_set", capture_set},
    {"cf_status_name", status_name},
    {"cf_outcome_name", outcome_name},
};
#define N_ROWS ((int)(sizeof rows / sizeof rows[0]))

static void test_null_rule(cft *t)
{
    cf_scene s;
    cft_sim w;
    api_env e;
    int i, failed_before;
    cf_scene_default(&s);
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "cf_init of the default scene");
    CFT_REQUIRE(t, cf_step(w.sim) == CF_OK, "cf_step");
    e.sim = w.sim;
    e.scene = &s;
    for (i = 0; i < N_ROWS; i++) {
        failed_before = t->current_failed;
        rows[i].check(t, &e);
        CFT_CHECK(t, t->current_failed == failed_before, "%s breaks the NULL rule", rows[i].name);
    }
    CFT_CHECK(t, cf_state_hash(w.sim) != 0, "the sim was disturbed");
    cft_sim_close(&w);
}

static int ident_char(char c)
{
    return c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

/* The functions include/clayfilm.h declares: every cf_ name a parenthesis follows, outside
 * comments and preprocessor lines (the rule verify/check_symbols.sh applies). */
static int header_functions(const char *path, char names[][48], int max)
{
    static char text[1 << 16];
    FILE *f = fopen(path, "rb");
    size_t len, i = 0, j, k;
    int n = 0, line_start = 1;
    if (!f) return -1;
    len = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[len] = 0;
    while (i < len) {
        if (text[i] == '/' && text[i + 1] == '*') {
            const char *end = strstr(text + i + 2, "*/");
            i = end ? (size_t)(end - text) + 2 : len;
            continue;
        }
        if (line_start && text[i] == '#') { /* a preprocessor line, with its continuations */
            while (i < len && !(text[i] == '\n' && text[i - 1] != '\\')) i++;
            continue;
        }
        if (text[i] == '\n') line_start = 1;
        else if (text[i] != ' ' && text[i] != '\t') line_start = 0;
        if (strncmp(text + i, "cf_", 3) || (i > 0 && ident_char(text[i - 1]))) {
            i++;
            continue;
        }
        for (j = i; j < len && ident_char(text[j]); j++) continue;
        for (k = j; k < len && (text[k] == ' ' || text[k] == '\t'); k++) continue;
        if (text[k] == '(' && j - i < 48 && n < max) {
            memcpy(names[n], text + i, j - i);
            names[n][j - i] = 0;
            n++;
        }
        i = j;
    }
    return n;
}

static void test_table_covers_header(cft *t)
{
    static char names[128][48];
    const int n = header_functions("include/clayfilm.h", names, 128);
    int i, j;
    CFT_REQUIRE(t, n > 0, "include/clayfilm.h: no function found (run from the repository root)");
    for (i = 0; i < n; i++) {
        for (j = 0; j < N_ROWS && strcmp(rows[j].name, names[i]); j++) continue;
        CFT_CHECK(t, j < N_ROWS, "%s (include/clayfilm.h) has no row in verify/check_api.c",
                  names[i]);
    }
    for (j = 0; j < N_ROWS; j++) {
        for (i = 0; i < n && strcmp(rows[j].name, names[i]); i++) continue;
        CFT_CHECK(t, i < n, "verify/check_api.c has a row for %s, which the header does not "
                  "declare", rows[j].name);
    }
}

/* Every status and outcome the header declares has its own name, none of them the name given
 * to a value outside the enum (a missing case would fall through to it). */
static void test_names(cft *t)
{
    static const cf_status st[] = {CF_OK, CF_ERR_ARG, CF_ERR_RANGE, CF_ERR_WORKSPACE, CF_ERR_NAN,
                                   CF_ERR_DIVERGED, CF_ERR_UPDATE_LIMIT, CF_ERR_STEP_LIMIT,
                                   CF_ERR_DONE, CF_ERR_CKPT_FORMAT, CF_ERR_CKPT_CORRUPT,
                                   CF_ERR_CKPT_SCENE};
    static const cf_outcome oc[] = {CF_OUTCOME_NONE, CF_OUTCOME_CRACK, CF_OUTCOME_PEEL,
                                    CF_OUTCOME_BOTH};
    const int ns = (int)(sizeof st / sizeof st[0]), no = (int)(sizeof oc / sizeof oc[0]);
    const char *unknown_st = cf_status_name((cf_status)99);
    const char *unknown_oc = cf_outcome_name((cf_outcome)99);
    int i, j;
    for (i = 0; i < ns; i++) {
        const char *a = cf_status_name(st[i]);
        CFT_CHECK(t, a && *a && strcmp(a, unknown_st), "status %d named '%s', as an unknown one",
                  (int)st[i], a ? a : "(null)");
        for (j = 0; j < i; j++)
            CFT_CHECK(t, strcmp(a, cf_status_name(st[j])), "statuses %d and %d both named '%s'",
                      (int)st[j], (int)st[i], a);
    }
    for (i = 0; i < no; i++) {
        const char *a = cf_outcome_name(oc[i]);
        CFT_CHECK(t, a && *a && strcmp(a, unknown_oc), "outcome %d named '%s', as an unknown one",
                  (int)oc[i], a ? a : "(null)");
        for (j = 0; j < i; j++)
            CFT_CHECK(t, strcmp(a, cf_outcome_name(oc[j])), "outcomes %d and %d both named '%s'",
                      (int)oc[j], (int)oc[i], a);
    }
}

/* cf_spring_info takes the indices 0 .. cf_spring_count - 1 and refuses the ones around them. */
static void test_spring_index(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_spring_state out;
    int n;
    cf_scene_default(&s);
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "init of the default scene");
    n = cf_spring_count(w.sim);
    CFT_CHECK(t, n > 0 && cf_spring_info(w.sim, 0, &out) == CF_OK, "spring 0 refused");
    CFT_CHECK(t, cf_spring_info(w.sim, n - 1, &out) == CF_OK, "spring %d (the last) refused",
              n - 1);
    CFT_CHECK(t, cf_spring_info(w.sim, -1, &out) == CF_ERR_ARG, "spring -1 accepted");
    CFT_CHECK(t, cf_spring_info(w.sim, n, &out) == CF_ERR_ARG, "spring %d (= count) accepted", n);
    cft_sim_close(&w);
}

/* cf_spring_info of one spring of each kind in a row above the first: its canonical index
 * (clayfilm.h) gives its end nodes, and row is the row of end a. */
static void test_spring_row(cft *t)
{
    cf_scene s;
    cft_sim w;
    cf_spring_state out;
    int L, H, k;
    cf_scene_default(&s);
    CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "init of the default scene");
    L = s.L;
    H = s.H;
    CFT_REQUIRE(t, H >= 3, "the default scene has H = %d, want 3 or more", H);
    /* horizontal, row 3: (2, 3) -> (3, 3) */
    k = (3 - 1) * (L - 1) + 2;
    CFT_CHECK(t, cf_spring_info(w.sim, k, &out) == CF_OK && out.a == 3 * L + 2 &&
                     out.b == 3 * L + 3 && out.row == 3,
              "horizontal spring %d: a %d, b %d, row %d (want %d, %d, 3)", k, out.a, out.b,
              out.row, 3 * L + 2, 3 * L + 3);
    /* vertical, from row 2 to row 3 in column 5 */
    k = H * (L - 1) + 2 * L + 5;
    CFT_CHECK(t, cf_spring_info(w.sim, k, &out) == CF_OK && out.a == 2 * L + 5 &&
                     out.b == 3 * L + 5 && out.row == 2,
              "vertical spring %d: a %d, b %d, row %d (want %d, %d, 2)", k, out.a, out.b, out.row,
              2 * L + 5, 3 * L + 5);
    cft_sim_close(&w);
}

void suite_api(cft *t)
{
    cft_run(t, "api/null_rule", CFT_QUICK, test_null_rule);
    cft_run(t, "api/table_covers_header", CFT_QUICK, test_table_covers_header);
    cft_run(t, "api/status_and_outcome_names", CFT_QUICK, test_names);
    cft_run(t, "api/spring_index_range", CFT_QUICK, test_spring_index);
    cft_run(t, "api/spring_row", CFT_QUICK, test_spring_row);
}
