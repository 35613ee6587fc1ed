/* ledger_combine.c - make paper's top-level ledger: the ledgers of several presets
 * (OUT/NAME/ledger.csv, as ledger_write.c writes them) side by side, so that each claim's
 * verdict can be read across the presets in one row (OUT/ledger.md), and all their rows in one
 * CSV (OUT/ledger.csv). The rows are matched by claim id, in the order of the first preset's
 * ledger; the per-preset ledgers keep the rules and the commands, which are the same for every
 * preset. Both files are written through a temporary file, then renamed. */
#define _POSIX_C_SOURCE 200809L
#include "ledger.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#define COMBINE_LINE 8192
#define COMBINE_FIELD 2048

enum { F_PRESET, F_CLAIM, F_WHERE, F_VERDICT, F_MEASURED, F_SAYS, F_RULE, F_COMMAND, F_COUNT };


typedef struct combine_row {
    char field[F_COUNT][COMBINE_FIELD];
} combine_row;

typedef struct combine_ledger {
    char name[256];
    int rows;
    combine_row row[LEDGER_COMBINE_MAX_CLAIMS];
} combine_ledger;

/* One line of ledger.csv: every field quoted, a quote inside doubled. 0, or -1. */
static int split_quoted(const char *line, combine_row *r)
{
    const char *p = line;
    int k;
    for (k = 0; k < F_COUNT; k++) {
        size_t n = 0;
        if (*p++ != '"') return -1;
        for (;;) {
            if (!*p) return -1;
            if (*p == '"') {
                if (p[1] != '"') break;
                p++;
            }
            if (n + 1 >= COMBINE_FIELD) return -1;
            r->field[k][n++] = *p++;
        }
        r->field[k][n] = '\0';
        p++;
        if (k + 1 < F_COUNT && *p++ != ',') return -1;
    }
    return *p == '\0' ? 0 : -1;
}

static int read_ledger(const char *out, const char *name, combine_ledger *l, char *err,
                       size_t errlen)
{
    char path[LEDGER_PATH + 300], line[COMBINE_LINE];
    long lineno = 0;
    FILE *f;
    snprintf(l->name, sizeof l->name, "%s", name);
    snprintf(path, sizeof path, "%s/%s/ledger.csv", out, name);
    if (!(f = fopen(path, "r"))) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    l->rows = 0;
    while (fgets(line, sizeof line, f)) {
        size_t n = strlen(line);
        lineno++;
        if (n && line[n - 1] == '\n') line[--n] = '\0';
        else if (!feof(f)) {
            snprintf(err, errlen, "%s:%ld: line longer than %d characters", path, lineno,
                     COMBINE_LINE - 2);
            break;
        }
        if (lineno == 1) {
            if (strcmp(line, LEDGER_CSV_HEADER)) {
                snprintf(err, errlen, "%s:1: expected the header %s", path, LEDGER_CSV_HEADER);
                break;
            }
            continue;
        }
        if (l->rows == LEDGER_COMBINE_MAX_CLAIMS) {
            snprintf(err, errlen, "%s:%ld: more than %d claims", path, lineno,
                     LEDGER_COMBINE_MAX_CLAIMS);
            break;
        }
        if (split_quoted(line, &l->row[l->rows])) {
            snprintf(err, errlen, "%s:%ld: not a ledger row (%d quoted fields, each at most %d "
                     "characters)", path, lineno, F_COUNT, COMBINE_FIELD - 1);
            break;
        }
        l->rows++;
    }
    fclose(f);
    if (lineno == 0) snprintf(err, errlen, "%s: empty", path);
    else if (!err[0] && l->rows == 0) snprintf(err, errlen, "%s: no claims", path);
    return err[0] ? -1 : 0;
}

static const combine_row *find_claim(const combine_ledger *l, const char *id)
{
    int i;
    for (i = 0; i < l->rows; i++)
        if (!strcmp(l->row[i].field[F_CLAIM], id)) return &l->row[i];
    return NULL;
}

static int write_md(FILE *f, const combine_ledger *l, int n)
{
    static const char *const verdicts[] = {"reproduced", "partly", "not reproduced"};
    int i, k, v;
    fprintf(f, "### Ledger: the presets side by side\n\n"
            "%d claims, each verdict computed by the claim's rule (src/cli/paper.c) from the "
            "figure measured with that preset; the rules and the commands are in each preset's "
            "own ledger (NAME/ledger.md).\n\n", l[0].rows);
    for (k = 0; k < n; k++) {
        int tally[3] = {0, 0, 0};
        for (i = 0; i < l[k].rows; i++)
            for (v = 0; v < 3; v++)
                if (!strcmp(l[k].row[i].field[F_VERDICT], verdicts[v])) tally[v]++;
        fprintf(f, "- `%s` (%s/ledger.md): %d reproduced, %d partly, %d not reproduced\n",
                l[k].row[0].field[F_PRESET], l[k].name, tally[0], tally[1], tally[2]);
    }
    fputs("\n| claim | where | the paper says |", f);
    for (k = 0; k < n; k++) fprintf(f, " `%s` |", l[k].row[0].field[F_PRESET]);
    fputs("\n|---|---|---|", f);
    for (k = 0; k < n; k++) fputs("---|", f);
    fputc('\n', f);
    for (i = 0; i < l[0].rows; i++) {
        const combine_row *r = &l[0].row[i];
        fprintf(f, "| `%s` | %s | ", r->field[F_CLAIM], r->field[F_WHERE]);
        ledger_md_cell(f, r->field[F_SAYS]);
        fputs(" |", f);
        for (k = 0; k < n; k++) {
            const combine_row *o = find_claim(&l[k], r->field[F_CLAIM]);
            if (!o) {
                fputs(" (not in this ledger) |", f);
                continue;
            }
            fprintf(f, " **%s**: ", o->field[F_VERDICT]);
            ledger_md_cell(f, o->field[F_MEASURED]);
            fputs(" |", f);
        }
        fputc('\n', f);
    }
    return ferror(f) ? -1 : 0;
}

static int write_csv(FILE *f, const combine_ledger *l, int n)
{
    int i, j, k;
    fprintf(f, "%s\n", LEDGER_CSV_HEADER);
    for (k = 0; k < n; k++)
        for (i = 0; i < l[k].rows; i++)
            for (j = 0; j < F_COUNT; j++)
                ledger_csv_field(f, l[k].row[i].field[j], j == F_COUNT - 1);
    return ferror(f) ? -1 : 0;
}

static int write_file(const char *out, const char *name,
                      int (*fn)(FILE *, const combine_ledger *, int), const combine_ledger *l,
                      int n, char *err, size_t errlen)
{
    char path[LEDGER_PATH + 64], tmp[LEDGER_PATH + 80];
    FILE *f;
    int bad;
    snprintf(path, sizeof path, "%s/%s", out, name);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    if (!(f = fopen(tmp, "w"))) {
        snprintf(err, errlen, "cannot write %s: %s", tmp, strerror(errno));
        return -1;
    }
    bad = fn(f, l, n);
    bad |= fclose(f) != 0;
    if (bad || rename(tmp, path)) {
        remove(tmp);
        snprintf(err, errlen, "cannot write %s", path);
        return -1;
    }
    return 0;
}

int ledger_combine(const char *out, char *const *names, int n, char *err, size_t errlen)
{
    combine_ledger *l;
    int k, bad = 0;
    err[0] = '\0';
    if (n < 1 || n > LEDGER_COMBINE_MAX_PRESETS) {
        snprintf(err, errlen, "give 1 to %d preset names (got %d)", LEDGER_COMBINE_MAX_PRESETS, n);
        return -1;
    }
    if (!(l = calloc((size_t)n, sizeof *l))) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (k = 0; k < n && !bad; k++) bad = read_ledger(out, names[k], &l[k], err, errlen);
    /* Nothing is written unless every ledger reads. */
    if (!bad) bad = write_file(out, "ledger.md", write_md, l, n, err, errlen) ||
                    write_file(out, "ledger.csv", write_csv, l, n, err, errlen);
    free(l);
    return bad ? -1 : 0;
}
