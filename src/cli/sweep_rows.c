/* sweep_rows.c - the row files of a sweep (sweep_rows.h). */
#define _POSIX_C_SOURCE 200809L
#include "sweep_rows.h"

#include <inttypes.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"
#include "exit_codes.h"
#include "output.h"
#include "summary.h"

static void row_path(char *out, size_t n, const char *dir, long run)
{
    snprintf(out, n, "%s/runs/%ld.csv", dir, run);
}

/* 1 when `name` is a swept key of w (ctx): a summary field of that name is renamed. */
static int swept_key_named(const char *name, const void *ctx)
{
    const sweep *w = (const sweep *)ctx;
    int i;
    for (i = 0; i < w->nkeys; i++)
        if (sweep_swept(w, i) && !strcmp(w->keys[i].name, name)) return 1;
    return 0;
}

void sweep_header(const sweep *w, char *buf, size_t n)
{
    char *text = NULL;
    size_t len = 0;
    FILE *m = open_memstream(&text, &len);
    int i;
    buf[0] = '\0';
    if (!m) return;
    fprintf(m, "run");
    for (i = 0; i < w->nkeys; i++)
        if (sweep_swept(w, i)) fprintf(m, ",%s", w->keys[i].name);
    summary_write_csv_header(m, swept_key_named, w);
    fprintf(m, ",scene_id");
    if (fclose(m) == 0 && text) snprintf(buf, n, "%s", text);
    free(text);
}

int sweep_run_row(const sweep *w, const char *dir, long run)
{
    char err[3 * OUT_PATH_MAX], name[32], runs_dir[OUT_PATH_MAX];
    cf_scene s;
    cf_sim *sim;
    summary_values v;
    cf_status st;
    size_t bytes;
    void *mem;
    out_file o;
    int i, code = EXIT_CF_OK;
    if (sweep_scene(w, run, &s, err, sizeof err)) {
        fprintf(stderr, "clayfilm sweep: %s: %s\n", w->spec, err);
        return EXIT_CF_INPUT;
    }
    if (cf_workspace_bytes(&s, &bytes) != CF_OK || !(mem = malloc(bytes))) {
        fprintf(stderr, "clayfilm sweep: run %ld: cannot allocate the workspace\n", run);
        return EXIT_CF_INPUT;
    }
    st = cf_init(&s, mem, bytes, &sim);
    if (st == CF_OK) st = cf_run(sim);
    if (st != CF_OK) code = EXIT_CF_NUMERIC;
    snprintf(runs_dir, sizeof runs_dir, "%s/runs", dir);
    snprintf(name, sizeof name, "%ld.csv", run);
    memset(&o, 0, sizeof o);
    if (out_mkdir(runs_dir, err, sizeof err) || out_open(&o, runs_dir, name, err, sizeof err)) {
        fprintf(stderr, "clayfilm sweep: %s\n", err);
        free(mem);
        return EXIT_CF_OUTPUT;
    }
    fprintf(o.f, "%ld", run);
    for (i = 0; i < w->nkeys; i++)
        if (sweep_swept(w, i)) fprintf(o.f, ",%s", sweep_value(w, i, run));
    if (st == CF_OK) summary_of_sim(&v, w->spec, sim);
    else v.status = cf_status_name(st); /* a failed run leaves the result cells empty */
    summary_write_csv_row(o.f, &v);
    fprintf(o.f, ",0x%016" PRIx64 "\n", sweep_scene_id(w, run));
    free(mem);
    if (out_finish(&o, err, sizeof err) || out_commit(&o, runs_dir, err, sizeof err)) {
        fprintf(stderr, "clayfilm sweep: %s\n", err);
        out_abort(&o);
        return EXIT_CF_OUTPUT;
    }
    if (code != EXIT_CF_OK)
        fprintf(stderr, "clayfilm sweep: run %ld failed: %s\n", run, cf_status_name(st));
    return code;
}

row_state sweep_row_read(const sweep *w, const char *dir, long run, char *line, size_t n,
                         char *status, char *outcome, size_t field_len)
{
    static csv_reader r; /* static: its line buffers are too large for a deep stack */
    char path[OUT_PATH_MAX], header[CSV_MAX_LINE + 1], want[24], err[256];
    long got;
    int col_status, col_outcome, ok;
    row_state state = ROW_STALE;
    row_path(path, sizeof path, dir, run);
    if (line && n) line[0] = '\0';
    sweep_header(w, header, sizeof header);
    if (csv_open(&r, path, header, err, sizeof err)) {
        FILE *f = fopen(path, "rb");
        if (!f) return ROW_MISSING;
        fclose(f);
        return ROW_STALE;
    }
    col_status = csv_column(&r, "status", 1);
    col_outcome = csv_column(&r, "outcome", col_status + 1);
    snprintf(want, sizeof want, "0x%016" PRIx64, sweep_scene_id(w, run));
    if (csv_next(&r, err, sizeof err) == 1 && csv_long(&r, 0, 0, SWEEP_MAX_RUNS, &got, err,
                                                       sizeof err) == 0 &&
        got == run && !strcmp(csv_text(&r, r.columns - 1), want)) {
        ok = !strcmp(csv_text(&r, col_status), "ok");
        state = ok ? ROW_OK : ROW_FAILED;
        if (line) snprintf(line, n, "%s", csv_raw(&r));
        if (status) snprintf(status, field_len, "%s", csv_text(&r, col_status));
        if (outcome) snprintf(outcome, field_len, "%s", csv_text(&r, col_outcome));
    }
    csv_close(&r);
    return state;
}

int sweep_run_done(const sweep *w, const char *dir, long run)
{
    const row_state r = sweep_row_read(w, dir, run, NULL, 0, NULL, NULL, 0);
    return r == ROW_OK || r == ROW_FAILED;
}
