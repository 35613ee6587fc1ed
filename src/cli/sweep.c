/* sweep.c - `clayfilm sweep` and `clayfilm merge` (see sweep.h for the spec format and the
 * numbering of runs). Each run is an independent process-free call into the library; local
 * parallelism forks one child per run, at most -j at a time. */
#define _POSIX_C_SOURCE 200809L
#include "sweep.h"

#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "clayfilm.h"
#include "exit_codes.h"
#include "figure_times.h"
#include "output.h"
#include "scene_file.h"
#include "summary.h"
#include "svg.h"

typedef struct sweep_key {
    char name[SWEEP_MAX_VALUE_LEN];
    int line;
    int count;
    char values[SWEEP_MAX_VALUES][SWEEP_MAX_VALUE_LEN];
} sweep_key;

typedef struct sweep {
    const char *spec;
    int nkeys;
    long runs;
    sweep_key keys[SWEEP_MAX_KEYS];
} sweep;

/* A row is done only for the scene it was computed from. */
typedef enum row_state { ROW_MISSING, ROW_STALE, ROW_OK, ROW_FAILED } row_state;

static char *trim(char *s)
{
    char *e;
    while (*s == ' ' || *s == '\t') s++;
    e = s + strlen(s);
    while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r' || e[-1] == '\n')) *--e = 0;
    return s;
}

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

static int scene_of_run(const sweep *w, long run, cf_scene *s, char *err, size_t errlen);

/* One `key = list` line of a spec (scene_file_pairs does the lines, comments and limits). */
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
        if (add_item(k, trim(item), err, errlen, where)) return -1;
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

static int load_spec(sweep *w, const char *path, char *err, size_t errlen)
{
    double runs = 1.0;
    int i;
    w->spec = path;
    w->nkeys = 0;
    if (scene_file_pairs(path, spec_pair, w, err, errlen)) return -1;
    for (i = 0; i < w->nkeys; i++) runs *= w->keys[i].count;
    if (runs > SWEEP_MAX_RUNS) {
        snprintf(err, errlen, "%s: %.0f runs, more than %d", path, runs, SWEEP_MAX_RUNS);
        return -1;
    }
    w->runs = (long)runs;
    for (i = 0; i < w->runs; i++) { /* combinations too (dt with slip_ky, b with r) */
        cf_scene s;
        char problem[1024];
        if (scene_of_run(w, i, &s, problem, sizeof problem)) {
            snprintf(err, errlen, "%s: %s", path, problem);
            return -1;
        }
    }
    return 0;
}

/* Value index of key i in run `run`: mixed radix, last key fastest. */
static int value_index(const sweep *w, int i, long run)
{
    int j;
    for (j = w->nkeys - 1; j > i; j--) run /= w->keys[j].count;
    return (int)(run % w->keys[i].count);
}

static int swept(const sweep *w, int i) { return w->keys[i].count > 1; }

static int scene_of_run(const sweep *w, long run, cf_scene *s, char *err, size_t errlen)
{
    char name[64];
    int i;
    cf_scene_default(s);
    for (i = 0; i < w->nkeys; i++) {
        const char *v = w->keys[i].values[value_index(w, i, run)];
        if (scene_set(s, w->keys[i].name, v, err, errlen)) return -1;
    }
    snprintf(name, sizeof name, "run %ld", run);
    return scene_check(s, name, err, errlen);
}

/* FNV-1a 64 of "key=value\n" for every key of the run: identifies the scene a row came from. */
static uint64_t scene_id(const sweep *w, long run)
{
    uint64_t h = 0xcbf29ce484222325ull;
    int i;
    for (i = 0; i < w->nkeys; i++) {
        const char *p;
        for (p = w->keys[i].name; *p; p++) h = (h ^ (unsigned char)*p) * 0x100000001b3ull;
        h = (h ^ '=') * 0x100000001b3ull;
        for (p = w->keys[i].values[value_index(w, i, run)]; *p; p++)
            h = (h ^ (unsigned char)*p) * 0x100000001b3ull;
        h = (h ^ '\n') * 0x100000001b3ull;
    }
    return h;
}

static void row_path(char *out, size_t n, const char *dir, long run)
{
    snprintf(out, n, "%s/runs/%ld.csv", dir, run);
}

/* The row of `run` into line (if given), and whether it is there for this very scene. */
static row_state row_read(const sweep *w, const char *dir, long run, char *line, size_t n)
{
    char p[OUT_PATH_MAX], buf[4096], want[40], *comma, *last;
    FILE *f;
    long got;
    row_path(p, sizeof p, dir, run);
    if (!(f = fopen(p, "r"))) return ROW_MISSING;
    if (!fgets(buf, sizeof buf, f)) buf[0] = 0;
    fclose(f);
    if (line) snprintf(line, n, "%s", buf);
    snprintf(want, sizeof want, ",0x%016" PRIx64 "\n", scene_id(w, run));
    last = strrchr(buf, ',');
    got = strtol(buf, &comma, 10);
    if (got != run || *comma != ',' || !last || strcmp(last, want)) return ROW_STALE;
    return strstr(buf, ",ok,") ? ROW_OK : ROW_FAILED;
}

static int run_done(const sweep *w, const char *dir, long run)
{
    const row_state r = row_read(w, dir, run, NULL, 0);
    return r == ROW_OK || r == ROW_FAILED;
}

static void write_header(FILE *f, const sweep *w)
{
    int i;
    fprintf(f, "run");
    for (i = 0; i < w->nkeys; i++)
        if (swept(w, i)) fprintf(f, ",%s", w->keys[i].name);
    summary_write_csv_header(f, NULL, NULL);
    fprintf(f, ",scene_id\n");
}

/* Run one grid point and write its row; the row records a numerical failure as its status. */
static int run_one(const sweep *w, const char *dir, long run)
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
    if (scene_of_run(w, run, &s, err, sizeof err)) {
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
        if (swept(w, i)) fprintf(o.f, ",%s", w->keys[i].values[value_index(w, i, run)]);
    if (st == CF_OK) summary_of_sim(&v, w->spec, sim);
    else v.status = cf_status_name(st);
    summary_write_csv_row(o.f, &v);
    fprintf(o.f, ",0x%016" PRIx64 "\n", scene_id(w, run));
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

/* Every run not yet done, at most `jobs` child processes at a time. */
static int run_local(const sweep *w, const char *dir, int jobs)
{
    long run, skipped = 0, ran = 0, failed = 0, failed_before = 0;
    int active = 0, status;
    for (run = 0; run < w->runs || active > 0;) {
        if (run < w->runs && active < jobs) {
            pid_t pid;
            const row_state rs = row_read(w, dir, run, NULL, 0);
            if (rs == ROW_OK || rs == ROW_FAILED) {
                skipped++;
                failed_before += rs == ROW_FAILED;
                run++;
                continue;
            }
            fflush(NULL);
            pid = fork();
            if (pid < 0) {
                perror("clayfilm sweep: fork");
                while (active > 0 && wait(&status) > 0) active--;
                return EXIT_CF_OUTPUT;
            }
            if (pid == 0) _exit(run_one(w, dir, run));
            active++;
            run++;
            continue;
        }
        if (wait(&status) > 0) {
            active--;
            ran++;
            if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) failed++;
        }
    }
    fprintf(stderr, "clayfilm sweep: %ld runs: %ld already done (%ld of them failed), %ld ran, "
            "%ld failed\n", w->runs, skipped, failed_before, ran, failed);
    return failed || failed_before ? EXIT_CF_NUMERIC : EXIT_CF_OK;
}

static void emit_commands(const sweep *w, const char *exe, const char *dir)
{
    long run;
    for (run = 0; run < w->runs; run++)
        if (!run_done(w, dir, run)) printf("%s sweep %s --out %s --only %ld\n", exe, w->spec, dir, run);
}

static void emit_slurm(const sweep *w, const char *exe, const char *dir)
{
    printf("#!/bin/bash\n"
           "#SBATCH --job-name=clayfilm-sweep\n"
           "#SBATCH --array=0-%ld\n"
           "#SBATCH --ntasks=1\n"
           "#SBATCH --cpus-per-task=1\n"
           "# One array task per run; a finished run is skipped, so resubmitting resumes.\n"
           "exec %s sweep %s --out %s --only \"$SLURM_ARRAY_TASK_ID\"\n",
           w->runs - 1, exe, w->spec, dir);
}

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

/* phase.svg: the phase table as coloured cells, one row per combination of the other swept
 * keys, one column per value of the last swept key. */
static void write_phase_svg(FILE *f, const sweep *w, const char *letters, long cols, int last)
{
    const double cw = 14.0, ch = 18.0, left = 170.0, top = 40.0;
    const long rows = w->runs / cols;
    long r, c;
    int i;
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
               "width=\"%.0f\" height=\"%.0f\" font-family=\"sans-serif\" font-size=\"10\">\n",
            left + cw * (double)cols + 20.0 > 520.0 ? left + cw * (double)cols + 20.0 : 520.0,
            top + ch * (double)rows + 60.0); /* at least the legend line's width */
    fprintf(f, "<title>phase table of ");
    svg_escape(f, w->spec);
    fprintf(f, "</title>\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
               "<text x=\"4\" y=\"14\" font-size=\"12\">");
    svg_escape(f, w->spec);
    fprintf(f, "</text>\n");
    for (r = 0; r < rows; r++) {
        double y = top + ch * (double)r;
        fprintf(f, "<text x=\"4\" y=\"%.1f\">", y + 13.0);
        for (i = 0; i < w->nkeys; i++)
            if (swept(w, i) && i != last) {
                fprintf(f, "%s=", w->keys[i].name);
                svg_escape(f, w->keys[i].values[value_index(w, i, r * cols)]);
                fputc(' ', f);
            }
        fprintf(f, "</text>\n");
        for (c = 0; c < cols; c++) {
            const char l = letters[r * cols + c];
            const char *fill = l == 'c' ? "#d62728" : l == 'p' ? "#1f77b4" : l == 'b' ? "#9467bd"
                             : l == 'n' ? "#dddddd" : "#000000";
            fprintf(f, "<rect class=\"cell-%c\" x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" "
                       "height=\"%.1f\" fill=\"%s\" stroke=\"white\"/>\n",
                    l == '?' ? 'q' : l, left + cw * (double)c, y, cw, ch, fill);
        }
    }
    for (c = 0; last >= 0 && c < cols; c++)
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" transform=\"rotate(90 %.1f %.1f)\">%s</text>\n",
                left + cw * (double)c + 4.0, top + ch * (double)rows + 4.0,
                left + cw * (double)c + 4.0, top + ch * (double)rows + 4.0, w->keys[last].values[c]);
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">%s (columns); red crack, blue peel, purple both, "
               "grey none, black error</text>\n</svg>\n",
            left, top + ch * (double)rows + 50.0, last >= 0 ? w->keys[last].name : "-");
}

/* results.csv: every row in run order; phase.txt: rows = the swept keys but the last, columns
 * = the last swept key, cells = outcome letters, and where the outcome changes along a row. */
static int merge(const sweep *w, const char *dir)
{
    char err[3 * OUT_PATH_MAX], line[4096];
    out_file res, ph, pic;
    long run, missing = 0, errors = 0, cols = 1;
    int i, last = -1, nsw = 0;
    char *letters;
    for (i = 0; i < w->nkeys; i++)
        if (swept(w, i)) last = i, nsw++;
    if (last >= 0) cols = w->keys[last].count;
    letters = malloc((size_t)w->runs + 1);
    if (!letters) return EXIT_CF_OUTPUT;
    memset(&res, 0, sizeof res);
    memset(&ph, 0, sizeof ph);
    memset(&pic, 0, sizeof pic);
    if (out_open(&res, dir, "results.csv", err, sizeof err)) goto io_error;
    write_header(res.f, w);
    for (run = 0; run < w->runs; run++) {
        char *field[64], *tok;
        int nf = 0;
        const row_state rs = row_read(w, dir, run, line, sizeof line);
        letters[run] = '?';
        if (rs == ROW_MISSING) { missing++; continue; }
        if (rs == ROW_STALE) {
            fprintf(stderr, "clayfilm merge: run %ld: its row was computed from another spec "
                    "(rerun the sweep)\n", run);
            errors++;
            letters[run] = 'E';
            continue;
        }
        fputs(line, res.f);
        for (tok = strtok(line, ",\n"); tok && nf < 64; tok = strtok(NULL, ",\n")) field[nf++] = tok;
        if (nf < 3 + nsw) { errors++; letters[run] = 'E'; continue; }
        letters[run] = phase_letter(field[1 + nsw], field[2 + nsw]);
        if (letters[run] == 'E') errors++;
    }
    if (out_finish(&res, err, sizeof err) || out_open(&ph, dir, "phase.txt", err, sizeof err))
        goto io_error;
    fprintf(ph.f, "# phase table of %s: c crack, p peel, b both, n none, E error, ? missing\n",
            w->spec);
    fprintf(ph.f, "# columns: %s =", last >= 0 ? w->keys[last].name : "-");
    for (i = 0; last >= 0 && i < cols; i++) fprintf(ph.f, " %s", w->keys[last].values[i]);
    fprintf(ph.f, "\n");
    for (run = 0; run < w->runs; run += cols) {
        long c;
        int changes = 0;
        for (i = 0; i < w->nkeys; i++)
            if (swept(w, i) && i != last)
                fprintf(ph.f, "%s=%s ", w->keys[i].name, w->keys[i].values[value_index(w, i, run)]);
        fprintf(ph.f, "| %.*s |", (int)cols, letters + run);
        for (c = 1; c < cols; c++) {
            if (letters[run + c] == letters[run + c - 1]) continue;
            fprintf(ph.f, " %s->%s at %s %s..%s", letter_name(letters[run + c - 1]),
                    letter_name(letters[run + c]), w->keys[last].name,
                    w->keys[last].values[c - 1], w->keys[last].values[c]);
            changes++;
        }
        if (!changes) fprintf(ph.f, " %s for all", letter_name(letters[run]));
        fprintf(ph.f, "\n");
    }
    if (out_finish(&ph, err, sizeof err) || out_open(&pic, dir, "phase.svg", err, sizeof err))
        goto io_error;
    write_phase_svg(pic.f, w, letters, cols, last);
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

/* A whole decimal number in [0, max]; no sign, no junk. */
static int parse_count(const char *text, long max, long *out)
{
    char *end;
    long v;
    if (text[0] < '0' || text[0] > '9') return -1;
    errno = 0;
    v = strtol(text, &end, 10);
    if (*end || errno || v > max) return -1;
    *out = v;
    return 0;
}

static int usage(const char *msg)
{
    fprintf(stderr,
            "clayfilm: %s\n"
            "usage: clayfilm sweep SPEC --out DIR [-j N | --list | --slurm | --only K]\n"
            "       clayfilm merge SPEC --out DIR\n", msg);
    return EXIT_CF_USAGE;
}

int sweep_main(int argc, char **argv)
{
    const char *spec = NULL, *dir = NULL;
    char err[3 * OUT_PATH_MAX];
    long only = -1, n;
    int i, jobs = 1, list = 0, slurm = 0, code;
    sweep *w;
    for (i = 2; i < argc; i++) {
        const char *o = argv[i];
        int has = i + 1 < argc;
        if (!strcmp(o, "--out") && has) dir = argv[++i];
        else if (!strcmp(o, "-j") && has) {
            if (parse_count(argv[++i], 1024, &n)) return usage("-j takes a whole number 1..1024");
            jobs = (int)n;
        } else if (!strcmp(o, "--only") && has) {
            if (parse_count(argv[++i], SWEEP_MAX_RUNS, &only) || only < 0)
                return usage("--only takes a run number K >= 0");
        } else if (!strcmp(o, "--list")) list = 1;
        else if (!strcmp(o, "--slurm")) slurm = 1;
        else if (o[0] != '-' && !spec) spec = o;
        else return usage("bad or incomplete argument");
    }
    if (!spec || !dir) return usage("a sweep needs SPEC and --out DIR");
    if (list + slurm + (only >= 0) + (jobs != 1) > 1)
        return usage("-j, --list, --slurm and --only exclude each other");
    if (!strcmp(argv[1], "merge") && (list || slurm || only >= 0 || jobs != 1))
        return usage("merge takes only SPEC and --out DIR");
    if (!(w = malloc(sizeof *w))) return EXIT_CF_INPUT;
    if (load_spec(w, spec, err, sizeof err)) {
        fprintf(stderr, "clayfilm: %s\n", err);
        free(w);
        return EXIT_CF_INPUT;
    }
    if (out_mkdir(dir, err, sizeof err)) {
        fprintf(stderr, "clayfilm: %s\n", err);
        free(w);
        return EXIT_CF_OUTPUT;
    }
    if (!strcmp(argv[1], "merge")) code = merge(w, dir);
    else if (only >= 0 && only < w->runs) code = run_done(w, dir, only) ? EXIT_CF_OK : run_one(w, dir, only);
    else if (only >= 0) code = usage("--only K needs 0 <= K < number of runs");
    else if (list) emit_commands(w, argv[0], dir), code = EXIT_CF_OK;
    else if (slurm) emit_slurm(w, argv[0], dir), code = EXIT_CF_OK;
    else code = run_local(w, dir, jobs);
    free(w);
    return code;
}
