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

#include "text.h"

/* The type of a key's field: how its text parses and which C type holds it. */
enum kind {
    K_INT,     /* int */
    K_I64,     /* int64_t */
    K_DBL,     /* double, finite */
    K_DBL_INF, /* double, finite or +inf */
    K_BOOL,    /* int, 0 or 1 (also no/yes, false/true) */
    K_ENUM     /* int32_t holding a header enum; spelt by its names */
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
    const char *name;         /* the cf_scene field's name */
    enum kind kind;
    size_t offset;            /* of the field in cf_scene */
    const char *const *names; /* K_ENUM only */
    const char *help;         /* one line, for --help, the man page and messages */
} key_def;

/* The C type each kind keeps its value in; KEY refuses to compile a field of another size. */
#define SIZE_K_INT sizeof(int)
#define SIZE_K_I64 sizeof(int64_t)
#define SIZE_K_DBL sizeof(double)
#define SIZE_K_DBL_INF sizeof(double)
#define SIZE_K_BOOL sizeof(int)
#define SIZE_K_ENUM sizeof(int32_t)
#define FIELD_SIZE(f) sizeof(((cf_scene *)0)->f)
#define KEY(f, kind, names, help)                                                           \
    {#f, kind, offsetof(cf_scene, f) * sizeof(char[FIELD_SIZE(f) == SIZE_##kind ? 1 : -1]),   \
     names, help}

/* Every scene key, in canonical order: the order scene_write prints them. */
static const key_def keys[] = {
    KEY(L, K_INT, NULL, "nodes per row"),
    KEY(H, K_INT, NULL, "sample rows above the substrate (the thickness)"),
    KEY(S1, K_DBL, NULL, "breaking strain of every non-adhesion spring"),
    KEY(S2, K_DBL, NULL, "breaking strain of the adhesion springs"),
    KEY(td, K_INT, NULL, "timesteps a layer's drying lags the layer above"),
    KEY(b, K_DBL, NULL, "drying rate b of d_n = exp(b (r^-n - 1) / ln r)"),
    KEY(r, K_DBL, NULL, "drying ratio r of d_n = exp(b (r^-n - 1) / ln r)"),
    KEY(dry_tol, K_DBL, NULL, "a layer is saturated once d_n - d_min < dry_tol"),
    KEY(dt, K_DBL, NULL, "relaxation step: an update moves a node by F dt^2"),
    KEY(ftol, K_DBL, NULL, "force tolerance of the relaxation criterion"),
    KEY(criterion, K_ENUM, crit_names, "when a relaxation stops"),
    KEY(breaks, K_ENUM, break_names, "one break per timestep, or break and relax until none"),
    KEY(adhesion_dries, K_BOOL, NULL, "1: adhesion springs dry too, td behind row 1"),
    KEY(tension_only, K_BOOL, NULL, "1: springs break stretched only; 0: compressed too"),
    KEY(tie_tol, K_DBL, NULL, "relative strain within which break candidates tie"),
    KEY(vth, K_DBL_INF, NULL, "slip threshold on |Fx|; inf: no slip"),
    KEY(slip_ky, K_DBL, NULL, "vertical stiffness of a sliding node, in units of k"),
    KEY(slip_rule, K_ENUM, slip_names, "a sliding node moves under Fx, or under Fx less vth"),
    KEY(stop, K_ENUM, stop_names, "when a run ends: dried, first completion, or both"),
    KEY(max_steps, K_INT, NULL, "timestep cap; a run needing more fails (exit 3)"),
    KEY(max_updates, K_I64, NULL, "update cap of one relaxation (exit 3 beyond it)"),
    KEY(solver, K_ENUM, solver_names, "relaxation solver"),
    KEY(fixed_updates, K_I64, NULL, "0: relax until the criterion holds; N: N updates"),
    KEY(dry_schedule, K_ENUM, schedule_names,
        "which layers shrink: every started one, or the front"),
    KEY(slip_site, K_ENUM, site_names, "which row slides: the substrate, or row 1 on it"),
    KEY(peel_rule, K_ENUM, peel_names, "peeled: no adhesion spring holds, or one side lifts"),
    KEY(flow_m, K_INT, NULL, "solvers flow, flow2: largest step, in paper updates"),
    KEY(substrate_k, K_DBL, NULL, "springs joining the substrate nodes (0: none)"),
    KEY(k, K_DBL, NULL, "stiffness of every spring: the force scale"),
};

#define KEY_COUNT ((int)(sizeof keys / sizeof keys[0]))

/* A parsed value: integers (ints, bools, enums) in i, doubles in d. */
typedef struct value {
    long long i;
    double d;
} value;

int scene_key_count(void) { return KEY_COUNT; }

const char *scene_key_name(int i) { return i >= 0 && i < KEY_COUNT ? keys[i].name : NULL; }

const char *scene_key_help(int i) { return i >= 0 && i < KEY_COUNT ? keys[i].help : NULL; }

const char *scene_key_spelling(int i, int value_index)
{
    int k;
    if (i < 0 || i >= KEY_COUNT || keys[i].kind != K_ENUM || value_index < 0) return NULL;
    for (k = 0; k < value_index && keys[i].names[k]; k++) continue;
    return keys[i].names[k];
}

static const char *key_name_at(int i, const void *ctx)
{
    (void)ctx;
    return scene_key_name(i);
}

static int find_key(const char *name)
{
    int i;
    for (i = 0; i < KEY_COUNT; i++)
        if (!strcmp(keys[i].name, name)) return i;
    return -1;
}

static void put(cf_scene *s, int id, value v)
{
    unsigned char *field = (unsigned char *)s + keys[id].offset;
    switch (keys[id].kind) {
    case K_INT:
    case K_BOOL: {
        const int x = (int)v.i;
        memcpy(field, &x, sizeof x);
        break;
    }
    case K_I64: {
        const int64_t x = (int64_t)v.i;
        memcpy(field, &x, sizeof x);
        break;
    }
    case K_ENUM: {
        const int32_t x = (int32_t)v.i;
        memcpy(field, &x, sizeof x);
        break;
    }
    default: memcpy(field, &v.d, sizeof v.d); break;
    }
}

static value get(const cf_scene *s, int id)
{
    const unsigned char *field = (const unsigned char *)s + keys[id].offset;
    value v;
    v.i = 0;
    v.d = 0.0;
    switch (keys[id].kind) {
    case K_INT:
    case K_BOOL: {
        int x;
        memcpy(&x, field, sizeof x);
        v.i = x;
        break;
    }
    case K_I64: {
        int64_t x;
        memcpy(&x, field, sizeof x);
        v.i = x;
        break;
    }
    case K_ENUM: {
        int32_t x;
        memcpy(&x, field, sizeof x);
        v.i = x;
        break;
    }
    default: memcpy(&v.d, field, sizeof v.d); break;
    }
    return v;
}

void scene_value_text(const cf_scene *s, int id, char *buf, size_t n)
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
    k = text_trim(kbuf);
    v = text_trim(vbuf);
    id = find_key(k);
    if (id < 0) {
        char near[128];
        if (text_suggest(k, key_name_at, NULL, KEY_COUNT, near, sizeof near))
            msg(err, errlen, "unknown key '%s' (did you mean %s?)", k, near);
        else
            msg(err, errlen, "unknown key '%s' (scenes/default.scene lists every key)", k);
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
    line = text_trim(line);
    if (!*line) return 0;
    eq = strchr(line, '=');
    if (!eq) {
        msg(err, errlen, "%s:%d: '%s': expected 'key = value'", name, lineno, line);
        return -1;
    }
    *eq = '\0';
    key = text_trim(line);
    val = text_trim(eq + 1);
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
    scene_value_text(s, id, val, sizeof val);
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

/* A scene file that sets no key is a mistake (an empty or truncated file, the wrong file):
 * running the defaults from it would hide that. scenes/default.scene holds the defaults. */
static int sets_a_key(const reader *r, const char *name, char *err, size_t errlen)
{
    int i;
    for (i = 0; i < KEY_COUNT; i++)
        if (r->line_of[i]) return 0;
    msg(err, errlen, "scene file '%s' sets no key (scenes/default.scene lists every key with "
        "its default)", name);
    return -1;
}

int scene_load(const char *path, cf_scene *s, char *err, size_t errlen)
{
    reader r;
    memset(&r, 0, sizeof r);
    r.s = s;
    if (scene_file_pairs(path, scene_pair, &r, err, errlen)) return -1;
    if (sets_a_key(&r, path, err, errlen)) return -1;
    return check_scene(s, path, r.line_of, err, errlen);
}

int scene_read(FILE *f, const char *name, cf_scene *s, char *err, size_t errlen)
{
    reader r;
    memset(&r, 0, sizeof r);
    r.s = s;
    if (scene_stream_pairs(f, name, scene_pair, &r, err, errlen)) return -1;
    if (sets_a_key(&r, name, err, errlen)) return -1;
    return check_scene(s, name, r.line_of, err, errlen);
}

/* The shortest %g spelling that reads back to the same double (1e-07, not the %.17g of
 * scene_write), for the eyes of a reader of --help. */
static void brief_value(const cf_scene *s, int id, char *buf, size_t n)
{
    const value v = get(s, id);
    int digits;
    if (keys[id].kind != K_DBL && keys[id].kind != K_DBL_INF) {
        scene_value_text(s, id, buf, n);
        return;
    }
    for (digits = 1; digits < 17; digits++) {
        snprintf(buf, n, "%.*g", digits, v.d);
        if (strtod(buf, NULL) == v.d) return;
    }
    scene_value_text(s, id, buf, n);
}

/* An enum key's spellings, "(a, b, c)". */
static void spellings(int id, char *buf, size_t n)
{
    int k;
    snprintf(buf, n, "(");
    for (k = 0; keys[id].names[k]; k++) {
        const size_t used = strlen(buf);
        snprintf(buf + used, n - used, "%s%s", k ? ", " : "", keys[id].names[k]);
    }
    snprintf(buf + strlen(buf), n - strlen(buf), ")");
}

void scene_key_line(int id, char *buf, size_t n)
{
    char names[128];
    if (keys[id].kind != K_ENUM) {
        snprintf(buf, n, "%s", keys[id].help);
        return;
    }
    spellings(id, names, sizeof names);
    snprintf(buf, n, "%s %s", keys[id].help, names);
}

void scene_write_help(FILE *f)
{
    char val[64], names[128];
    cf_scene d;
    int id;
    cf_scene_default(&d);
    for (id = 0; id < KEY_COUNT; id++) {
        char lhs[96];
        brief_value(&d, id, val, sizeof val);
        snprintf(lhs, sizeof lhs, "%s = %s", keys[id].name, val);
        fprintf(f, "  %-24s %s", lhs, keys[id].help);
        if (keys[id].kind == K_ENUM) { /* on a line of their own when the line would pass 80 */
            spellings(id, names, sizeof names);
            if (27 + strlen(keys[id].help) + 1 + strlen(names) > 80)
                fprintf(f, "\n%27s%s", "", names);
            else
                fprintf(f, " %s", names);
        }
        fputc('\n', f);
    }
}

void scene_write(FILE *f, const cf_scene *s)
{
    char val[64];
    int id;
    for (id = 0; id < KEY_COUNT; id++) {
        scene_value_text(s, id, val, sizeof val);
        fprintf(f, "%s = %s\n", keys[id].name, val);
    }
}
