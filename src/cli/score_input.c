/* score_input.c - the rows `clayfilm score` scores, from results.csv or a run summary
 * (score_input.h). */
#define _POSIX_C_SOURCE 200809L
#include "score_input.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"
#include "scene_file.h"

#define SPEC_MAX_KEYS 64
#define SUMMARY_MAX_LINE 8192
#define SUMMARY_MAX_BYTES (256 * 1024) /* a summary is a few KB: widths of every crack */
#define COUNT_MAX 1000000000L

const char *const score_count_fields[] = {"cracks_top", "cracks_through", "cracks_half",
                                          "cracks_pieces", "pieces", NULL};

const char *score_outcome_name(score_outcome o)
{
    static const char *const names[] = {"peel", "crack", "both", "none", "failed"};
    return (unsigned)o < sizeof names / sizeof names[0] ? names[o] : "?";
}

/* The outcome names are the library's (cf_outcome_name), so the two cannot drift apart. */
static int parse_outcome(const char *text, score_outcome *out)
{
    static const struct { cf_outcome lib; score_outcome ours; } map[] = {
        {CF_OUTCOME_PEEL, SCORE_PEEL}, {CF_OUTCOME_CRACK, SCORE_CRACK},
        {CF_OUTCOME_BOTH, SCORE_BOTH}, {CF_OUTCOME_NONE, SCORE_NONE}};
    size_t i;
    for (i = 0; i < sizeof map / sizeof map[0]; i++)
        if (!strcmp(text, cf_outcome_name(map[i].lib))) {
            *out = map[i].ours;
            return 0;
        }
    return -1;
}

/* The spec's keys and value texts, with their lines. */
typedef struct spec_keys {
    int count;
    struct {
        char key[64];
        char value[SCENE_MAX_LINE + 1];
        int line;
    } k[SPEC_MAX_KEYS];
} spec_keys;

static int spec_pair(void *ctx, const char *name, int lineno, char *key, char *val, char *err,
                     size_t errlen)
{
    spec_keys *s = (spec_keys *)ctx;
    if (s->count == SPEC_MAX_KEYS || strlen(key) >= sizeof s->k[0].key) {
        snprintf(err, errlen, "%s:%d: too many keys, or key too long", name, lineno);
        return -1;
    }
    snprintf(s->k[s->count].key, sizeof s->k[0].key, "%s", key);
    snprintf(s->k[s->count].value, sizeof s->k[0].value, "%s", val);
    s->k[s->count].line = lineno;
    s->count++;
    return 0;
}

static int is_scene_key(const char *name)
{
    int i;
    for (i = 0; i < scene_key_count(); i++)
        if (!strcmp(scene_key_name(i), name)) return 1;
    return 0;
}

/* A spec value the sweep expands to several runs: a list or a range. */
static int is_list(const char *value) { return strchr(value, ',') || strstr(value, ".."); }

/* The scene every row of results.csv starts from: the defaults, then the spec's single values
 * of the keys that are not columns. A list in the spec must be a column: else the file is not
 * that sweep's results. */
static int base_scene(const csv_reader *r, int first_key, int end_key, const char *spec,
                      cf_scene *base, char *err, size_t errlen)
{
    static spec_keys s; /* static: too large for the stack; score is single-threaded */
    char problem[1024];
    int i;
    cf_scene_default(base);
    if (!spec) return 0;
    s.count = 0;
    if (scene_file_pairs(spec, spec_pair, &s, err, errlen)) return -1;
    for (i = 0; i < s.count; i++) {
        const int col = csv_column(r, s.k[i].key, first_key);
        if (col >= 0 && col < end_key) continue;
        if (is_list(s.k[i].value)) {
            snprintf(err, errlen, "%s:%d: key '%s' takes several values, but %s has no column "
                     "'%s' (is it this sweep's spec?)", spec, s.k[i].line, s.k[i].key, r->path,
                     s.k[i].key);
            return -1;
        }
        if (scene_set(base, s.k[i].key, s.k[i].value, problem, sizeof problem)) {
            snprintf(err, errlen, "%s:%d: %s", spec, s.k[i].line, problem);
            return -1;
        }
    }
    return 0;
}

int score_read_results(const char *path, const char *spec, const score_needs *needs,
                       score_row_fn fn, void *ctx, char *err, size_t errlen)
{
    static csv_reader r; /* static: its line buffers are too large for a deep stack */
    char problem[1024];
    score_row row;
    cf_scene base;
    int status, outcome, count = -1, i, got, rc = -1;
    if (csv_open(&r, path, NULL, err, errlen)) return -1;
    if (strcmp(r.name[0], "run")) {
        snprintf(err, errlen, "%s:1: not a sweep's results.csv (the first column is '%s', not "
                 "'run')", path, r.name[0]);
        goto done;
    }
    if (csv_column_need(&r, "status", 1, &status, err, errlen) ||
        csv_column_need(&r, "outcome", status + 1, &outcome, err, errlen) ||
        (needs->count_field &&
         csv_column_need(&r, needs->count_field, status + 1, &count, err, errlen)))
        goto done;
    for (i = 1; i < status; i++)
        if (!is_scene_key(r.name[i])) {
            snprintf(err, errlen, "%s:1: column '%s' (before 'status') is not a scene key", path,
                     r.name[i]);
            goto done;
        }
    for (i = 0; needs->keys && needs->keys[i]; i++) {
        const int col = csv_column(&r, needs->keys[i], 1);
        if (!spec && (col < 0 || col >= status)) {
            snprintf(err, errlen, "%s:1: no column '%s', and no --spec to take its value from "
                     "(give the sweep's spec)", path, needs->keys[i]);
            goto done;
        }
    }
    if (base_scene(&r, 1, status, spec, &base, err, errlen)) goto done;
    while ((got = csv_next(&r, err, errlen)) > 0) {
        const char *st = csv_text(&r, status);
        memset(&row, 0, sizeof row);
        row.path = path;
        row.line = r.line;
        row.scene = base;
        row.count = -1;
        if (csv_long(&r, 0, 0, 2147483647L, &row.run, err, errlen)) goto done;
        for (i = 1; i < status; i++)
            if (scene_set(&row.scene, r.name[i], csv_text(&r, i), problem, sizeof problem)) {
                csv_error(&r, err, errlen, "%s", problem);
                goto done;
            }
        if (!st[0] || strlen(st) >= sizeof row.status) {
            csv_error(&r, err, errlen, "column 'status': empty or too long ('%s')", st);
            goto done;
        }
        strcpy(row.status, st);
        if (strcmp(st, "ok")) {
            row.outcome = SCORE_FAILED;
        } else {
            if (parse_outcome(csv_text(&r, outcome), &row.outcome)) {
                csv_error(&r, err, errlen, "column 'outcome': unknown outcome '%s' (crack, peel, "
                          "both or none)", csv_text(&r, outcome));
                goto done;
            }
            if (count >= 0 && csv_long(&r, count, 0, COUNT_MAX, &row.count, err, errlen))
                goto done;
        }
        if (fn(ctx, &row, err, errlen)) goto done;
    }
    if (got == 0) rc = 0;
done:
    csv_close(&r);
    return rc;
}

/* The `key: value` fields of a summary that score reads, and the summary's scene lines. */
typedef struct summary_fields {
    char status[32], outcome[32], count[32];
    int has_status, has_outcome, has_count;
    int scene_lines;
    size_t used;                       /* bytes in scene[] */
    char scene[SUMMARY_MAX_BYTES + 1]; /* the file with every line but the scene's blanked */
} summary_fields;

/* One line of a summary, without its newline: `key: value` as report.c writes it (a result),
 * or else a line of the scene (`key = value`, a comment or blank, as summary.txt holds it),
 * which is kept in sf->scene at its line so that the scene reader's messages name the line. */
static int summary_line(const char *path, long lineno, const char *line, const score_needs *needs,
                        summary_fields *sf, char *err, size_t errlen)
{
    const size_t klen = strspn(line, "abcdefghijklmnopqrstuvwxyz_");
    const char *val = line + klen + 1;
    char *dst = NULL;
    int *has = NULL;
    if (klen == 0 || line[klen] != ':') { /* not a result: a scene line */
        const size_t n = strlen(line);
        if (sf->used + n + 1 > SUMMARY_MAX_BYTES) {
            snprintf(err, errlen, "%s:%ld: larger than %d bytes: not a run summary", path,
                     lineno, SUMMARY_MAX_BYTES);
            return -1;
        }
        memcpy(sf->scene + sf->used, line, n);
        sf->used += n;
        sf->scene[sf->used++] = '\n';
        sf->scene_lines += line[strspn(line, " \t")] != '\0' && line[0] != '#';
        return 0;
    }
    if (*val == ' ') val++;
    if (sf->used + 1 > SUMMARY_MAX_BYTES) {
        snprintf(err, errlen, "%s:%ld: larger than %d bytes: not a run summary", path, lineno,
                 SUMMARY_MAX_BYTES);
        return -1;
    }
    sf->scene[sf->used++] = '\n';
    if (!strncmp(line, "status:", 7)) has = &sf->has_status, dst = sf->status;
    else if (!strncmp(line, "outcome:", 8)) has = &sf->has_outcome, dst = sf->outcome;
    else if (needs->count_field && klen == strlen(needs->count_field) &&
             !strncmp(line, needs->count_field, klen))
        has = &sf->has_count, dst = sf->count;
    if (!has) return 0;
    if (*has || strlen(val) >= sizeof sf->status) {
        snprintf(err, errlen, "%s:%ld: '%.*s' %s", path, lineno, (int)klen, line,
                 *has ? "given twice" : "value too long");
        return -1;
    }
    strcpy(dst, val);
    *has = 1;
    return 0;
}

int score_read_summary(const char *path, const char *scene, const score_needs *needs,
                       score_row_fn fn, void *ctx, char *err, size_t errlen)
{
    static char line[SUMMARY_MAX_LINE + 2];
    static summary_fields sf; /* static: the scene text, up to SUMMARY_MAX_BYTES */
    score_row row;
    long lineno = 0;
    FILE *f;
    memset(&sf, 0, sizeof sf);
    memset(&row, 0, sizeof row);
    row.path = path;
    row.run = -1;
    row.count = -1;
    cf_scene_default(&row.scene);
    if (scene && scene_load(scene, &row.scene, err, errlen)) return -1;
    if (!(f = fopen(path, "rb"))) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    while (fgets(line, sizeof line, f)) {
        size_t n = strlen(line);
        lineno++;
        if (n > SUMMARY_MAX_LINE && line[n - 1] != '\n') {
            snprintf(err, errlen, "%s:%ld: line longer than %d characters", path, lineno,
                     SUMMARY_MAX_LINE);
            fclose(f);
            return -1;
        }
        while (n > 0 && (line[n - 1] == '\n' || line[n - 1] == '\r')) line[--n] = '\0';
        if (summary_line(path, lineno, line, needs, &sf, err, errlen)) {
            fclose(f);
            return -1;
        }
    }
    fclose(f);
    if (!sf.has_status) {
        snprintf(err, errlen, "%s: no 'status:' line: not a run summary", path);
        return -1;
    }
    sf.scene[sf.used] = '\0';
    if (sf.scene_lines && scene_parse_text(sf.scene, path, &row.scene, err, errlen)) return -1;
    if (!scene && !sf.scene_lines && needs->keys && needs->keys[0]) {
        snprintf(err, errlen, "%s: the summary does not hold its scene (a golden .expected "
                 "file): give the scene file with --spec", path);
        return -1;
    }
    strcpy(row.status, sf.status);
    if (strcmp(sf.status, "ok")) {
        row.outcome = SCORE_FAILED;
        return fn(ctx, &row, err, errlen);
    }
    if (!sf.has_outcome || parse_outcome(sf.outcome, &row.outcome)) {
        snprintf(err, errlen, "%s: %s outcome '%s' (crack, peel, both or none)", path,
                 sf.has_outcome ? "unknown" : "no", sf.outcome);
        return -1;
    }
    if (needs->count_field) {
        char *end;
        errno = 0;
        row.count = sf.has_count ? strtol(sf.count, &end, 10) : -1;
        if (!sf.has_count || sf.count[0] < '0' || sf.count[0] > '9' || *end || errno ||
            row.count > COUNT_MAX) {
            snprintf(err, errlen, "%s: no whole number in a '%s:' line", path, needs->count_field);
            return -1;
        }
    }
    return fn(ctx, &row, err, errlen);
}

int score_read_any(const char *path, const char *spec, const score_needs *needs,
                   score_row_fn fn, void *ctx, char *err, size_t errlen)
{
    char head[5] = "";
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    if (!fgets(head, sizeof head, f)) head[0] = '\0';
    fclose(f);
    if (!strcmp(head, "run,")) return score_read_results(path, spec, needs, fn, ctx, err, errlen);
    return score_read_summary(path, spec, needs, fn, ctx, err, errlen);
}
