/* scene_file.c - scene files to and from a cf_scene. Types are checked here (the whole value must
 * parse, no NaN, integers within range of their field); ranges are cf_scene_validate's job, so
 * the parser and the library can never disagree about what a valid scene is. */
#include "scene_file.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

enum kind { K_INT, K_I64, K_DBL, K_DBL_INF, K_BOOL, K_ENUM };

/* Key ids in canonical (struct) order; keys[] below follows the same order. */
enum key_id {
    KEY_L, KEY_H, KEY_S1, KEY_S2, KEY_TD, KEY_B, KEY_R, KEY_DRY_TOL, KEY_DT, KEY_FTOL,
    KEY_CRITERION, KEY_BREAKS, KEY_ADHESION_DRIES, KEY_TENSION_ONLY, KEY_TIE_TOL, KEY_VTH,
    KEY_SLIP_KY, KEY_SLIP_RULE, KEY_STOP, KEY_MAX_STEPS, KEY_MAX_UPDATES, KEY_SOLVER,
    KEY_FIXED_UPDATES, KEY_DRY_SCHEDULE, KEY_SLIP_SITE, KEY_PEEL_RULE, KEY_FLOW_M,
    KEY_SUBSTRATE_K, KEY_K, KEY_COUNT
};

/* Enum spellings, indexed by the enum value (the header's enums count from 0). */
static const char *const crit_names[] = {"force", "stagnation", "stagnation_rel", NULL};
static const char *const break_names[] = {"one", "until_stable", NULL};
static const char *const slip_names[] = {"gate", "coulomb", NULL};
static const char *const stop_names[] = {"dried", "first", "both", NULL};
static const char *const solver_names[] = {"paper", "flow", "fire", "cg",
                                            "flow2", "newton", NULL};
static const char *const schedule_names[] = {"lag", "front", NULL};
static const char *const site_names[] = {"substrate", "bottom", NULL};
static const char *const peel_names[] = {"all", "side", NULL};

typedef struct key_def {
    const char *name;
    enum kind kind;
    const char *const *names; /* K_ENUM only */
} key_def;

static const key_def keys[KEY_COUNT] = {
    {"L", K_INT, NULL}, {"H", K_INT, NULL}, {"S1", K_DBL, NULL}, {"S2", K_DBL, NULL},
    {"td", K_INT, NULL}, {"b", K_DBL, NULL}, {"r", K_DBL, NULL}, {"dry_tol", K_DBL, NULL},
    {"dt", K_DBL, NULL}, {"ftol", K_DBL, NULL}, {"criterion", K_ENUM, crit_names},
    {"breaks", K_ENUM, break_names}, {"adhesion_dries", K_BOOL, NULL},
    {"tension_only", K_BOOL, NULL}, {"tie_tol", K_DBL, NULL}, {"vth", K_DBL_INF, NULL},
    {"slip_ky", K_DBL, NULL}, {"slip_rule", K_ENUM, slip_names}, {"stop", K_ENUM, stop_names},
    {"max_steps", K_INT, NULL}, {"max_updates", K_I64, NULL}, {"solver", K_ENUM, solver_names},
    {"fixed_updates", K_I64, NULL}, {"dry_schedule", K_ENUM, schedule_names},
    {"slip_site", K_ENUM, site_names}, {"peel_rule", K_ENUM, peel_names},
    {"flow_m", K_INT, NULL}, {"substrate_k", K_DBL, NULL}, {"k", K_DBL, NULL},
};

/* A parsed value: integers (ints, bools, enums) in i, doubles in d. */
typedef struct value {
    long long i;
    double d;
} value;

int scene_key_count(void) { return KEY_COUNT; }

const char *scene_key_name(int i) { return i >= 0 && i < KEY_COUNT ? keys[i].name : NULL; }

static int find_key(const char *name)
{
    int i;
    for (i = 0; i < KEY_COUNT; i++)
        if (!strcmp(keys[i].name, name)) return i;
    return -1;
}

static void put(cf_scene *s, int id, value v)
{
    switch (id) {
    case KEY_L: s->L = (int)v.i; break;
    case KEY_H: s->H = (int)v.i; break;
    case KEY_S1: s->S1 = v.d; break;
    case KEY_S2: s->S2 = v.d; break;
    case KEY_TD: s->td = (int)v.i; break;
    case KEY_B: s->b = v.d; break;
    case KEY_R: s->r = v.d; break;
    case KEY_DRY_TOL: s->dry_tol = v.d; break;
    case KEY_DT: s->dt = v.d; break;
    case KEY_FTOL: s->ftol = v.d; break;
    case KEY_CRITERION: s->criterion = (cf_criterion)v.i; break;
    case KEY_BREAKS: s->breaks = (cf_break_mode)v.i; break;
    case KEY_ADHESION_DRIES: s->adhesion_dries = (int)v.i; break;
    case KEY_TENSION_ONLY: s->tension_only = (int)v.i; break;
    case KEY_TIE_TOL: s->tie_tol = v.d; break;
    case KEY_VTH: s->vth = v.d; break;
    case KEY_SLIP_KY: s->slip_ky = v.d; break;
    case KEY_SLIP_RULE: s->slip_rule = (cf_slip_rule)v.i; break;
    case KEY_STOP: s->stop = (cf_stop)v.i; break;
    case KEY_MAX_STEPS: s->max_steps = (int)v.i; break;
    case KEY_MAX_UPDATES: s->max_updates = (int64_t)v.i; break;
    case KEY_FIXED_UPDATES: s->fixed_updates = (int64_t)v.i; break;
    case KEY_DRY_SCHEDULE: s->dry_schedule = (cf_dry_schedule)v.i; break;
    case KEY_SLIP_SITE: s->slip_site = (cf_slip_site)v.i; break;
    case KEY_PEEL_RULE: s->peel_rule = (cf_peel_rule)v.i; break;
    case KEY_FLOW_M: s->flow_m = (int)v.i; break;
    case KEY_SUBSTRATE_K: s->substrate_k = v.d; break;
    case KEY_K: s->k = v.d; break;
    default: s->solver = (cf_solver)v.i; break;
    }
}

static value get(const cf_scene *s, int id)
{
    value v;
    v.i = 0;
    v.d = 0.0;
    switch (id) {
    case KEY_L: v.i = s->L; break;
    case KEY_H: v.i = s->H; break;
    case KEY_S1: v.d = s->S1; break;
    case KEY_S2: v.d = s->S2; break;
    case KEY_TD: v.i = s->td; break;
    case KEY_B: v.d = s->b; break;
    case KEY_R: v.d = s->r; break;
    case KEY_DRY_TOL: v.d = s->dry_tol; break;
    case KEY_DT: v.d = s->dt; break;
    case KEY_FTOL: v.d = s->ftol; break;
    case KEY_CRITERION: v.i = s->criterion; break;
    case KEY_BREAKS: v.i = s->breaks; break;
    case KEY_ADHESION_DRIES: v.i = s->adhesion_dries; break;
    case KEY_TENSION_ONLY: v.i = s->tension_only; break;
    case KEY_TIE_TOL: v.d = s->tie_tol; break;
    case KEY_VTH: v.d = s->vth; break;
    case KEY_SLIP_KY: v.d = s->slip_ky; break;
    case KEY_SLIP_RULE: v.i = s->slip_rule; break;
    case KEY_STOP: v.i = s->stop; break;
    case KEY_MAX_STEPS: v.i = s->max_steps; break;
    case KEY_MAX_UPDATES: v.i = s->max_updates; break;
    case KEY_FIXED_UPDATES: v.i = s->fixed_updates; break;
    case KEY_DRY_SCHEDULE: v.i = s->dry_schedule; break;
    case KEY_SLIP_SITE: v.i = s->slip_site; break;
    case KEY_PEEL_RULE: v.i = s->peel_rule; break;
    case KEY_FLOW_M: v.i = s->flow_m; break;
    case KEY_SUBSTRATE_K: v.d = s->substrate_k; break;
    case KEY_K: v.d = s->k; break;
    default: v.i = s->solver; break;
    }
    return v;
}

/* The canonical spelling of a field's value, as scene_write prints it. */
static void format_value(const cf_scene *s, int id, char *buf, size_t n)
{
    value v = get(s, id);
    switch (keys[id].kind) {
    case K_DBL:
    case K_DBL_INF:
        if (isinf(v.d) && v.d > 0) snprintf(buf, n, "inf");
        else snprintf(buf, n, "%.17g", v.d);
        break;
    case K_ENUM: {
        const char *const *nm = keys[id].names;
        long long k;
        for (k = 0; nm[k] && k < v.i; k++) {}
        if (v.i >= 0 && nm[k]) snprintf(buf, n, "%s", nm[k]);
        else snprintf(buf, n, "%lld", v.i);
        break;
    }
    default: snprintf(buf, n, "%lld", v.i); break;
    }
}

static void msg(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    if (!err || errlen == 0) return;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

/* Type check of one value; on failure err gets the problem without the key. */
static int parse_value(int id, const char *text, value *v, char *err, size_t errlen)
{
    const key_def *k = &keys[id];
    char *end;
    v->i = 0;
    v->d = 0.0;
    if (!*text) { msg(err, errlen, "missing value"); return -1; }
    if (k->kind == K_DBL || k->kind == K_DBL_INF) {
        errno = 0;
        v->d = strtod(text, &end);
        if (end == text || *end || isnan(v->d)) {
            msg(err, errlen, "'%s' is not a number", text);
            return -1;
        }
        if (isinf(v->d) && errno == ERANGE) {
            msg(err, errlen, "'%s' overflows a double", text);
            return -1;
        }
        if (isinf(v->d) && k->kind != K_DBL_INF) {
            msg(err, errlen, "'%s' is not finite (only vth may be inf)", text);
            return -1;
        }
        return 0;
    }
    if (k->kind == K_INT || k->kind == K_I64) {
        long long lo = k->kind == K_INT ? INT_MIN : INT64_MIN;
        long long hi = k->kind == K_INT ? INT_MAX : INT64_MAX;
        errno = 0;
        v->i = strtoll(text, &end, 10);
        if (end == text || *end) {
            msg(err, errlen, "'%s' is not an integer", text);
            return -1;
        }
        if (errno == ERANGE || v->i < lo || v->i > hi) {
            msg(err, errlen, "'%s' is outside the range of %s", text,
                k->kind == K_INT ? "int" : "int64");
            return -1;
        }
        return 0;
    }
    if (k->kind == K_BOOL) {
        if (!strcmp(text, "1") || !strcmp(text, "yes") || !strcmp(text, "true")) v->i = 1;
        else if (!strcmp(text, "0") || !strcmp(text, "no") || !strcmp(text, "false")) v->i = 0;
        else {
            msg(err, errlen, "'%s' is not a boolean (0, 1, yes, no, true, false)", text);
            return -1;
        }
        return 0;
    }
    for (v->i = 0; k->names[v->i]; v->i++)
        if (!strcmp(k->names[v->i], text)) return 0;
    {
        char list[128] = "";
        int j;
        for (j = 0; k->names[j]; j++) {
            if (j) strncat(list, "|", sizeof list - strlen(list) - 1);
            strncat(list, k->names[j], sizeof list - strlen(list) - 1);
        }
        msg(err, errlen, "'%s' is not one of %s", text, list);
    }
    return -1;
}

/* Strip leading and trailing white space (CR included, for files written on Windows). */
static char *trim(char *p)
{
    char *e;
    while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\f' || *p == '\v') p++;
    e = p + strlen(p);
    while (e > p && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r' || e[-1] == '\f' ||
                     e[-1] == '\v'))
        *--e = '\0';
    return p;
}

/* Type check, then range check on a copy: a rejected value leaves *s as it was. The range check
 * only reports this key; a failure elsewhere (a cross-field rule) is left to the final check. */
static int set_by_id(cf_scene *s, int id, const char *text, char *err, size_t errlen)
{
    cf_scene copy = *s;
    const char *field = NULL, *why = NULL;
    char problem[SCENE_MAX_LINE + 64];
    value v;
    if (parse_value(id, text, &v, problem, sizeof problem)) {
        msg(err, errlen, "key '%s': %s", keys[id].name, problem);
        return -1;
    }
    put(&copy, id, v);
    if (cf_scene_validate(&copy, &field, &why) != CF_OK && field && !strcmp(field, keys[id].name)) {
        msg(err, errlen, "key '%s': value %s out of range (must be %s)", keys[id].name, text,
            why ? why : "?");
        return -1;
    }
    *s = copy;
    return 0;
}

int scene_set(cf_scene *s, const char *key, const char *value_text, char *err, size_t errlen)
{
    char kbuf[SCENE_MAX_LINE + 1], vbuf[SCENE_MAX_LINE + 1];
    char *k, *v;
    int id;
    if (strlen(key) > SCENE_MAX_LINE || strlen(value_text) > SCENE_MAX_LINE) {
        msg(err, errlen, "key or value longer than %d characters", SCENE_MAX_LINE);
        return -1;
    }
    strcpy(kbuf, key);
    strcpy(vbuf, value_text);
    k = trim(kbuf);
    v = trim(vbuf);
    id = find_key(k);
    if (id < 0) {
        msg(err, errlen, "key '%s': unknown key (the keys are listed in scenes/default.scene)", k);
        return -1;
    }
    return set_by_id(s, id, v, err, errlen);
}

int scene_set_pair(cf_scene *s, const char *kv, char *err, size_t errlen)
{
    char key[SCENE_MAX_LINE + 1];
    const char *eq = strchr(kv, '=');
    size_t klen;
    if (!eq || eq == kv) {
        msg(err, errlen, "'%s': expected KEY=VALUE", kv);
        return -1;
    }
    klen = (size_t)(eq - kv);
    if (klen > SCENE_MAX_LINE) klen = SCENE_MAX_LINE; /* too long for any key: scene_set says so */
    memcpy(key, kv, klen);
    key[klen] = '\0';
    return scene_set(s, key, eq + 1, err, errlen);
}

/* One line of a `key = value` file (no newline, NUL-terminated, modifiable): a comment or blank
 * line is skipped, anything else must split into a key and a value, which go to fn. */
static int pair_of_line(const char *name, int lineno, char *line, scene_pair_fn fn, void *ctx,
                        char *err, size_t errlen)
{
    char *hash = strchr(line, '#'), *eq, *key, *val;
    if (hash) *hash = '\0';
    line = trim(line);
    if (!*line) return 0;
    eq = strchr(line, '=');
    if (!eq) {
        msg(err, errlen, "%s:%d: '%s': expected 'key = value'", name, lineno, line);
        return -1;
    }
    *eq = '\0';
    key = trim(line);
    val = trim(eq + 1);
    if (!*key) {
        msg(err, errlen, "%s:%d: no key before '= %s'", name, lineno, val);
        return -1;
    }
    return fn(ctx, name, lineno, key, val, err, errlen);
}

int scene_text_pairs(const char *text, const char *name, scene_pair_fn fn, void *ctx, char *err,
                     size_t errlen)
{
    char line[SCENE_MAX_LINE + 1];
    int lineno = 0;
    while (*text) {
        const char *eol = strchr(text, '\n');
        size_t len = eol ? (size_t)(eol - text) : strlen(text);
        lineno++;
        if (len > SCENE_MAX_LINE) {
            msg(err, errlen, "%s:%d: line longer than %d characters", name, lineno,
                SCENE_MAX_LINE);
            return -1;
        }
        memcpy(line, text, len);
        line[len] = '\0';
        if (pair_of_line(name, lineno, line, fn, ctx, err, errlen)) return -1;
        text += len;
        if (*text) text++;
    }
    return 0;
}

int scene_file_pairs(const char *path, scene_pair_fn fn, void *ctx, char *err, size_t errlen)
{
    int rc;
    FILE *f = fopen(path, "rb");
    if (!f) {
        msg(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    rc = scene_stream_pairs(f, path, fn, ctx, err, errlen);
    fclose(f);
    return rc;
}

int scene_stream_pairs(FILE *f, const char *path, scene_pair_fn fn, void *ctx, char *err,
                       size_t errlen)
{
    char line[SCENE_MAX_LINE + 1];
    size_t len = 0;
    long total = 0;
    int c, rc = 0, lineno = 1;
    /* Byte by byte, so a NUL byte or an over-long line is an error rather than a silent cut. */
    while (rc == 0) {
        c = getc(f);
        if (c == EOF) {
            if (ferror(f)) {
                msg(err, errlen, "%s: read error: %s", path, strerror(errno));
                rc = -1;
            } else if (len > 0) {
                line[len] = '\0';
                rc = pair_of_line(path, lineno, line, fn, ctx, err, errlen);
            }
            break;
        }
        if (++total > SCENE_MAX_FILE_BYTES) {
            msg(err, errlen, "%s: larger than %ld bytes: not a scene file", path,
                (long)SCENE_MAX_FILE_BYTES);
            rc = -1;
        } else if (c == '\0') {
            msg(err, errlen, "%s:%d: NUL byte: not a text file", path, lineno);
            rc = -1;
        } else if (c == '\n') {
            line[len] = '\0';
            rc = pair_of_line(path, lineno, line, fn, ctx, err, errlen);
            len = 0;
            lineno++;
        } else if (len == SCENE_MAX_LINE) {
            msg(err, errlen, "%s:%d: line longer than %d characters", path, lineno,
                SCENE_MAX_LINE);
            rc = -1;
        } else {
            line[len++] = (char)c;
        }
    }
    return rc;
}

/* A scene being read: the scene, and the line that set each key (duplicates, range messages). */
typedef struct reader {
    cf_scene *s;
    int line_of[KEY_COUNT]; /* 0 = not set */
} reader;

static int scene_pair(void *ctx, const char *name, int lineno, char *key, char *val, char *err,
                      size_t errlen)
{
    char problem[SCENE_MAX_LINE + 128];
    reader *r = (reader *)ctx;
    const int id = find_key(key);
    if (id >= 0 && r->line_of[id]) {
        msg(err, errlen, "%s:%d: key '%s': duplicate key (first set on line %d)", name, lineno,
            key, r->line_of[id]);
        return -1;
    }
    if (scene_set(r->s, key, val, problem, sizeof problem)) {
        msg(err, errlen, "%s:%d: %s", name, lineno, problem);
        return -1;
    }
    r->line_of[id] = lineno;
    return 0;
}

static int check_scene(const cf_scene *s, const char *name, const int *line_of, char *err,
                       size_t errlen)
{
    const char *field = NULL, *why = NULL;
    cf_status st = cf_scene_validate(s, &field, &why);
    char val[64], where[32] = "";
    int id;
    if (st == CF_OK) return 0;
    id = field ? find_key(field) : -1;
    if (id < 0) {
        msg(err, errlen, "%s: invalid scene (%s%s%s)", name, cf_status_name(st),
            field ? ", field " : "", field ? field : "");
        return -1;
    }
    format_value(s, id, val, sizeof val);
    if (line_of && line_of[id]) snprintf(where, sizeof where, ":%d", line_of[id]);
    msg(err, errlen, "%s%s: key '%s': value %s out of range (must be %s)", name, where, field, val,
        why ? why : "?");
    return -1;
}

int scene_check(const cf_scene *s, const char *name, char *err, size_t errlen)
{
    return check_scene(s, name ? name : "<scene>", NULL, err, errlen);
}

int scene_parse_text(const char *text, const char *name, cf_scene *s, char *err, size_t errlen)
{
    reader r;
    memset(&r, 0, sizeof r);
    r.s = s;
    if (!name) name = "<scene>";
    if (scene_text_pairs(text, name, scene_pair, &r, err, errlen)) return -1;
    return check_scene(s, name, r.line_of, err, errlen);
}

int scene_load(const char *path, cf_scene *s, char *err, size_t errlen)
{
    reader r;
    memset(&r, 0, sizeof r);
    r.s = s;
    if (scene_file_pairs(path, scene_pair, &r, err, errlen)) return -1;
    return check_scene(s, path, r.line_of, err, errlen);
}

int scene_read(FILE *f, const char *name, cf_scene *s, char *err, size_t errlen)
{
    reader r;
    memset(&r, 0, sizeof r);
    r.s = s;
    if (scene_stream_pairs(f, name, scene_pair, &r, err, errlen)) return -1;
    return check_scene(s, name, r.line_of, err, errlen);
}

void scene_write(FILE *f, const cf_scene *s)
{
    char val[64];
    int id;
    for (id = 0; id < KEY_COUNT; id++) {
        format_value(s, id, val, sizeof val);
        fprintf(f, "%s = %s\n", keys[id].name, val);
    }
}
