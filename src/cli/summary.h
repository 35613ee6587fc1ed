/* summary.h - the fields of a run's summary as one table (summary.c), from which every form of
 * it is made: the `key: value` lines `run` prints and summary.txt holds, the JSON object of
 * --json and summary.json, a sweep's CSV row and its header, and the explanations of --help
 * (the man page's list is checked against it).
 *
 *   text:  `outcome: crack`, ..., `widths: 2.809898 1.5` (`widths: -` for none), `fmax: 1.130e-02`
 *   JSON:  {"scene": "PATH", ..., "widths": [2.8098983...], "fmax": 0.0113..., "hash": "0x..."}:
 *          integers as integers, reals with %.17g (they read back to the same double), the
 *          64-bit hash as a hex string (a JSON number would lose bits in most readers)
 *   CSV:   the fields marked in_csv, from `status` to `hash`; a failed run's row holds its
 *          status and leaves the others empty (no partial state as a result) */
#ifndef CF_SUMMARY_H
#define CF_SUMMARY_H

#include <stddef.h>
#include <stdio.h>

#include "clayfilm.h"

/* How a field's value is kept and printed. */
typedef enum summary_type {
    SUM_TEXT,  /* a string made by the field's text function */
    SUM_INT,   /* an int of cf_result */
    SUM_I64,   /* an int64_t of cf_result */
    SUM_REAL,  /* a double of cf_result: %.3e as text, %.17g in JSON */
    SUM_HASH,  /* a uint64_t of cf_result: 0x and 16 hex digits, a string in JSON */
    SUM_WIDTHS /* the crack widths, cf_crack_widths: %.6f each as text, %.17g in JSON */
} summary_type;

/* What a summary is made from. */
typedef struct summary_values {
    const char *scene;    /* the scene file's path */
    const char *status;   /* "ok", or the status of a failed run (CSV rows only) */
    cf_result result;     /* the run's (ok runs only) */
    const double *widths; /* cf_crack_widths */
    int nwidths;
} summary_values;

typedef struct summary_field {
    const char *name;
    summary_type type;
    size_t offset;                                  /* in cf_result: INT, I64, REAL, HASH */
    const char *(*text)(const summary_values *v);   /* SUM_TEXT */
    int in_csv;                                     /* 1: a column of a sweep's CSV row */
    const char *meaning;                            /* one line, for --help and the man page */
} summary_field;

extern const summary_field summary_fields[];
extern const int summary_field_count;

/* The field called name, or NULL. */
const summary_field *summary_field_named(const char *name);

/* The values of a finished run (status "ok"). */
void summary_of_sim(summary_values *v, const char *scene_path, const cf_sim *sim);

/* Every field as `name: value` lines / as one JSON object. 0, or -1 on a stream error. */
int summary_write_text(FILE *f, const summary_values *v);
int summary_write_json(FILE *f, const summary_values *v);

/* The CSV columns, comma first: ",status,outcome,...,hash". A field whose name is also a
 * column before it (`taken` returns 1, ctx passed on; a swept scene key called `breaks`) is
 * written `result_NAME`, so that no two columns share a name. taken may be NULL. */
void summary_write_csv_header(FILE *f, int (*taken)(const char *name, const void *ctx),
                              const void *ctx);

/* The CSV cells of v, comma first; status not "ok": the status and empty cells. */
void summary_write_csv_row(FILE *f, const summary_values *v);

/* --help's list: each field's name and meaning, one line each, indented. */
void summary_write_help(FILE *f);

#endif
