/* sweep_merge.c - the merge of a sweep's rows (sweep_merge.h). */
#include "sweep_merge.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"
#include "exit_codes.h"
#include "figure_phase.h"
#include "figure_times.h"
#include "output.h"
#include "sweep_rows.h"

/* Outcome of a row as one letter for the phase table. */
static char phase_letter(const char *status, const char *outcome)
{
    if (strcmp(status, "ok")) return 'E';
    if (!strcmp(outcome, "crack")) return 'c';
    if (!strcmp(outcome, "peel")) return 'p';
    if (!strcmp(outcome, "both")) return 'b';
    return 'n';
}

static const char *letter_name(char c)
{
    switch (c) {
    case 'c': return "crack";
    case 'p': return "peel";
    case 'b': return "both";
    case 'n': return "none";
    case '?': return "missing";
    }
    return "error";
}

/* The phase table's shape: the last swept key gives the columns. */
typedef struct phase_shape {
    const sweep *w;
    int last;   /* the last swept key, or -1 */
    long cols;
} phase_shape;

/* "name=value " for every swept key but the last, at the first run of row r. */
static void row_label(const void *ctx, long r, char *buf, size_t n)
{
    const phase_shape *p = (const phase_shape *)ctx;
    size_t used = 0;
    int i;
    buf[0] = '\0';
    for (i = 0; i < p->w->nkeys && used + 1 < n; i++)
        if (sweep_swept(p->w, i) && i != p->last)
            used += (size_t)snprintf(buf + used, n - used, "%s=%s ", p->w->keys[i].name,
                                     sweep_value(p->w, i, r * p->cols));
}

static void col_label(const void *ctx, long c, char *buf, size_t n)
{
    const phase_shape *p = (const phase_shape *)ctx;
    snprintf(buf, n, "%s", p->w->keys[p->last].values[c]);
}

static void write_phase_text(FILE *f, const phase_shape *p, const char *letters)
{
    const sweep *w = p->w;
    char label[4096];
    long run, c;
    int i;
    fprintf(f, "# phase table of %s: c crack, p peel, b both, n none, E error, ? missing\n",
            w->spec);
    fprintf(f, "# columns: %s =", p->last >= 0 ? w->keys[p->last].name : "-");
    for (i = 0; p->last >= 0 && i < p->cols; i++) fprintf(f, " %s", w->keys[p->last].values[i]);
    fprintf(f, "\n");
    for (run = 0; run < w->runs; run += p->cols) {
        int changes = 0;
        row_label(p, run / p->cols, label, sizeof label);
        fprintf(f, "%s| %.*s |", label, (int)p->cols, letters + run);
        for (c = 1; c < p->cols; c++) {
            if (letters[run + c] == letters[run + c - 1]) continue;
            fprintf(f, " %s->%s at %s %s..%s", letter_name(letters[run + c - 1]),
                    letter_name(letters[run + c]), w->keys[p->last].name,
                    w->keys[p->last].values[c - 1], w->keys[p->last].values[c]);
            changes++;
        }
        if (!changes) fprintf(f, " %s for all", letter_name(letters[run]));
        fprintf(f, "\n");
    }
}

int sweep_merge(const sweep *w, const char *dir)
{
    char err[3 * OUT_PATH_MAX], line[CSV_MAX_LINE + 1], header[CSV_MAX_LINE + 1];
    char status[64], outcome[64];
    out_file res, ph, pic;
    long run, missing = 0, errors = 0;
    phase_shape shape;
    phase_table table;
    char *letters;
    shape.w = w;
    shape.last = sweep_last_swept(w);
    shape.cols = shape.last >= 0 ? w->keys[shape.last].count : 1;
    letters = malloc((size_t)w->runs + 1);
    if (!letters) return EXIT_CF_OUTPUT;
    memset(&res, 0, sizeof res);
    memset(&ph, 0, sizeof ph);
    memset(&pic, 0, sizeof pic);
    if (out_open(&res, dir, "results.csv", err, sizeof err)) goto io_error;
    sweep_header(w, header, sizeof header);
    fprintf(res.f, "%s\n", header);
    for (run = 0; run < w->runs; run++) {
        const row_state rs = sweep_row_read(w, dir, run, line, sizeof line, status, outcome,
                                            sizeof status);
        letters[run] = '?';
        if (rs == ROW_MISSING) {
            missing++;
            continue;
        }
        if (rs == ROW_STALE) {
            fprintf(stderr, "clayfilm merge: run %ld: its row was computed from another spec "
                    "(rerun the sweep)\n", run);
            errors++;
            letters[run] = 'E';
            continue;
        }
        fprintf(res.f, "%s\n", line);
        letters[run] = phase_letter(status, outcome);
        if (letters[run] == 'E') errors++;
    }
    if (out_finish(&res, err, sizeof err) || out_open(&ph, dir, "phase.txt", err, sizeof err))
        goto io_error;
    write_phase_text(ph.f, &shape, letters);
    if (out_finish(&ph, err, sizeof err) || out_open(&pic, dir, "phase.svg", err, sizeof err))
        goto io_error;
    table.title = w->spec;
    table.rows = w->runs / shape.cols;
    table.cols = shape.cols;
    table.letters = letters;
    table.col_key = shape.last >= 0 ? w->keys[shape.last].name : NULL;
    table.row_label = row_label;
    table.col_label = col_label;
    table.ctx = &shape;
    figure_phase_write(pic.f, &table);
    if (out_finish(&pic, err, sizeof err) || out_commit(&res, dir, err, sizeof err) ||
        out_commit(&ph, dir, err, sizeof err) || out_commit(&pic, dir, err, sizeof err))
        goto io_error;
    if (times_write(dir, err, sizeof err)) goto io_error; /* times.svg, from results.csv */
    free(letters);
    fprintf(stderr, "clayfilm merge: %ld runs, %ld missing, %ld failed; wrote %s/results.csv and "
            "%s/phase.txt, phase.svg and times.svg\n", w->runs, missing, errors, dir, dir);
    return missing || errors ? EXIT_CF_NUMERIC : EXIT_CF_OK;
io_error:
    fprintf(stderr, "clayfilm merge: %s\n", err);
    out_abort(&res);
    out_abort(&ph);
    out_abort(&pic);
    free(letters);
    return EXIT_CF_OUTPUT;
}
