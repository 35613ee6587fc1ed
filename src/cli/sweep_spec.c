/* sweep_spec.c - a sweep's spec and its grid (sweep_spec.h). The lines, comments and limits are
 * the scene files' (scene_file_pairs), the values are checked by the scene key table
 * (scene_set), so a spec accepts exactly what a scene file would, one value at a time. */
#include "sweep_spec.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output.h"
#include "scene_file.h"
#include "text.h"

static int add_value(sweep_key *k, const char *v, char *err, size_t errlen, const char *where)
{
    if (k->count >= SWEEP_MAX_VALUES) {
        snprintf(err, errlen, "%s: key '%s': more than %d values", where, k->name, SWEEP_MAX_VALUES);
        return -1;
    }
    if (strlen(v) >= SWEEP_MAX_VALUE_LEN || !*v) {
        snprintf(err, errlen, "%s: key '%s': empty or too long value '%s'", where, k->name, v);
        return -1;
    }
    strcpy(k->values[k->count++], v);
    return 0;
}

/* One list item: a value, or an integer range A..B[:STEP] with STEP > 0. */
static int add_item(sweep_key *k, char *item, char *err, size_t errlen, const char *where)
{
    char *dots = strstr(item, ".."), *end;
    long a, b, step = 1, v;
    if (!dots) return add_value(k, item, err, errlen, where);
    *dots = 0;
    errno = 0;
    a = strtol(item, &end, 10);
    if (*end || end == item) goto bad;
    b = strtol(dots + 2, &end, 10);
    if (end == dots + 2 || (*end && *end != ':')) goto bad;
    if (*end == ':') {
        char *s = end + 1;
        step = strtol(s, &end, 10);
        if (*end || end == s || step < 1) goto bad;
    }
    if (errno || b < a) goto bad;
    for (v = a;; v += step) {
        char buf[32];
        snprintf(buf, sizeof buf, "%ld", v);
        if (add_value(k, buf, err, errlen, where)) return -1;
        if (b - v < step) return 0; /* before v += step could overflow */
    }
bad:
    snprintf(err, errlen, "%s: key '%s': bad range (expected A..B or A..B:STEP, A <= B, STEP >= 1)",
             where, k->name);
    return -1;
}

/* One `key = list` line of a spec. */
static int spec_pair(void *ctx, const char *name, int lineno, char *key, char *val, char *err,
                     size_t errlen)
{
    sweep *w = (sweep *)ctx;
    char where[OUT_PATH_MAX + 32], *item;
    sweep_key *k;
    int i;
    snprintf(where, sizeof where, "%s:%d", name, lineno);
    for (i = 0; i < w->nkeys; i++)
        if (!strcmp(w->keys[i].name, key)) {
            snprintf(err, errlen, "%s: key '%s' given twice (first on line %d)", where, key,
                     w->keys[i].line);
            return -1;
        }
    if (w->nkeys >= SWEEP_MAX_KEYS || strlen(key) >= SWEEP_MAX_VALUE_LEN) {
        snprintf(err, errlen, "%s: too many keys or key too long", where);
        return -1;
    }
    k = &w->keys[w->nkeys++];
    strcpy(k->name, key);
    k->line = lineno;
    k->count = 0;
    if (val[0] == ',' || (*val && val[strlen(val) - 1] == ',') || strstr(val, ",,")) {
        snprintf(err, errlen, "%s: key '%s': empty list item", where, key);
        return -1;
    }
    for (item = strtok(val, ","); item; item = strtok(NULL, ","))
        if (add_item(k, text_trim(item), err, errlen, where)) return -1;
    if (k->count == 0) {
        snprintf(err, errlen, "%s: key '%s' has no value", where, key);
        return -1;
    }
    for (i = 0; i < k->count; i++) { /* type and range of every value, with its line */
        char problem[512];
        cf_scene probe;
        cf_scene_default(&probe);
        if (scene_set(&probe, key, k->values[i], problem, sizeof problem)) {
            snprintf(err, errlen, "%s: %s", where, problem);
            return -1;
        }
    }
    return 0;
}

int sweep_load(sweep *w, const char *path, char *err, size_t errlen)
{
    double runs = 1.0;
    int i;
    w->spec = path;
    w->nkeys = 0;
    if (scene_file_pairs(path, spec_pair, w, err, errlen)) return -1;
    if (w->nkeys == 0) {
        snprintf(err, errlen, "spec '%s' sets no key (a sweep of the default scene alone is "
                 "`clayfilm run scenes/default.scene`)", path);
        return -1;
    }
    for (i = 0; i < w->nkeys; i++) runs *= w->keys[i].count;
    if (runs > SWEEP_MAX_RUNS) {
        snprintf(err, errlen, "%s: %.0f runs, more than %d", path, runs, SWEEP_MAX_RUNS);
        return -1;
    }
    w->runs = (long)runs;
    for (i = 0; i < w->runs; i++) { /* combinations too (dt with slip_ky, b with r) */
        cf_scene s;
        char problem[1024];
        if (sweep_scene(w, i, &s, problem, sizeof problem)) {
            snprintf(err, errlen, "%s: %s", path, problem);
            return -1;
        }
    }
    return 0;
}

int sweep_value_index(const sweep *w, int i, long run)
{
    int j;
    for (j = w->nkeys - 1; j > i; j--) run /= w->keys[j].count;
    return (int)(run % w->keys[i].count);
}

const char *sweep_value(const sweep *w, int i, long run)
{
    return w->keys[i].values[sweep_value_index(w, i, run)];
}

int sweep_swept(const sweep *w, int i) { return w->keys[i].count > 1; }

int sweep_last_swept(const sweep *w)
{
    int i, last = -1;
    for (i = 0; i < w->nkeys; i++)
        if (sweep_swept(w, i)) last = i;
    return last;
}

int sweep_scene(const sweep *w, long run, cf_scene *s, char *err, size_t errlen)
{
    char name[64];
    int i;
    cf_scene_default(s);
    for (i = 0; i < w->nkeys; i++)
        if (scene_set(s, w->keys[i].name, sweep_value(w, i, run), err, errlen)) return -1;
    snprintf(name, sizeof name, "run %ld", run);
    return scene_check(s, name, err, errlen);
}

uint64_t sweep_scene_id(const sweep *w, long run)
{
    uint64_t h = CF_FNV1A64_INIT;
    int i;
    for (i = 0; i < w->nkeys; i++) {
        const char *v = sweep_value(w, i, run);
        h = cf_fnv1a64(h, w->keys[i].name, strlen(w->keys[i].name));
        h = cf_fnv1a64(h, "=", 1);
        h = cf_fnv1a64(h, v, strlen(v));
        h = cf_fnv1a64(h, "\n", 1);
    }
    return h;
}
