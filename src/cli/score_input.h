/* score_input.h - the runs `clayfilm score` scores, read from a sweep's results.csv or from a
 * run's summary, each as a scene (what was run) and a result (what came out).
 *
 * results.csv (written by `clayfilm merge`): the header is `run`, then the keys the spec varies,
 * then `status,outcome,t_crack,...`; the key columns are those between `run` and the first
 * `status` (a result column that shares a swept key's name is written result_NAME, so a key
 * column keeps its name).
 * Each row's scene is the library's defaults, then the spec's single values (the keys it does
 * not vary), then the row's key columns. Without a spec, every key a part needs must be a
 * column: a value nobody wrote down is not guessed.
 *
 * A summary is what `clayfilm run` prints (`key: value` lines; golden/NAME.expected) or its
 * summary.txt, which adds the scene as `key = value` lines; the spec, if given, is the run's
 * scene file. */
#ifndef CF_SCORE_INPUT_H
#define CF_SCORE_INPUT_H

#include <stddef.h>

#include "clayfilm.h"

/* The outcome of a row. */
typedef enum score_outcome {
    SCORE_PEEL,
    SCORE_CRACK,
    SCORE_BOTH,
    SCORE_NONE,
    SCORE_FAILED /* status not ok: the run did not finish, there is no outcome */
} score_outcome;

typedef struct score_row {
    const char *path;
    long line;          /* line of the row in path (a summary: 0) */
    long run;           /* results.csv: the run number; a summary: -1 */
    cf_scene scene;
    score_outcome outcome;
    char status[32];    /* "ok", or the failed run's status */
    long count;         /* the count field asked for (ok rows only), else -1 */
} score_row;

/* Called with each row in file order; returns 0, or -1 with a message in err (which stops the
 * read). */
typedef int (*score_row_fn)(void *ctx, const score_row *row, char *err, size_t errlen);

/* What a part needs of each row: the scene keys it reads (NULL-terminated) and the result
 * field to read as a count (NULL: none). */
typedef struct score_needs {
    const char *const *keys;
    const char *count_field;
} score_needs;

/* Read results.csv at `path` (spec: the sweep's spec file, or NULL) and call fn on each row.
 * 0, or -1 with "file:line: what is wrong" in err. */
int score_read_results(const char *path, const char *spec, const score_needs *needs,
                       score_row_fn fn, void *ctx, char *err, size_t errlen);

/* Read one run's summary at `path` (scene: its scene file, or NULL) and call fn once. */
int score_read_summary(const char *path, const char *scene, const score_needs *needs,
                       score_row_fn fn, void *ctx, char *err, size_t errlen);

/* score_read_results when the first line of path starts with "run,", else
 * score_read_summary. */
int score_read_any(const char *path, const char *spec, const score_needs *needs,
                   score_row_fn fn, void *ctx, char *err, size_t errlen);

/* "peel", "crack", "both", "none" or "failed". */
const char *score_outcome_name(score_outcome o);

/* The summary fields (summary.h, which says what each counts) that --count-field accepts;
 * ends with NULL. */
extern const char *const score_count_fields[];

#endif
