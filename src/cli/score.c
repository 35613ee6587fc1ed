/* score.c - `clayfilm score`: the command line, and the inputs read into a score_state (a
 * cell, an S2 point or a film each row names; rows of another film are errors, rows off the
 * part's grid are counted and left out). score_rules.c scores, score_report.c prints. */
#define _POSIX_C_SOURCE 200809L
#include "score.h"

#include <stdlib.h>
#include <string.h>

#include "exit_codes.h"

#define ERR_MAX 8192

/* The scene keys each part reads. */
static const char *const table_keys[] = {"L", "H", "S1", "S2", "td", "vth", NULL};
static const char *const count_keys[] = {"L", "H", NULL};

static void seen_from_row(score_seen *seen, const score_row *row)
{
    seen->present = 1;
    seen->outcome = row->outcome;
    snprintf(seen->status, sizeof seen->status, "%s", row->status);
    seen->path = row->path;
    seen->line = row->line;
    seen->run = row->run;
    seen->count = row->count;
}

static int where(char *err, size_t errlen, const score_row *row, const char *fmt, const char *a)
{
    char what[512];
    snprintf(what, sizeof what, fmt, a);
    if (row->line > 0) snprintf(err, errlen, "%s:%ld: %s", row->path, row->line, what);
    else snprintf(err, errlen, "%s: %s", row->path, what);
    return -1;
}

static int twice(char *err, size_t errlen, const score_row *row, const char *what,
                 const score_seen *first)
{
    char msg[512];
    snprintf(msg, sizeof msg, "%s given twice (first at %s:%ld)", what, first->path,
             first->line);
    return where(err, errlen, row, "%s", msg);
}

/* The table and the cross-over score the film of the paper's table; another film is an
 * error, not a miss: it would score something else. */
static int table_film(const score_row *row, char *err, size_t errlen)
{
    char msg[256];
    const cf_scene *s = &row->scene;
    if (s->L == PAPER_TABLE_L && s->H == PAPER_TABLE_H && s->S1 == PAPER_TABLE_S1) return 0;
    snprintf(msg, sizeof msg, "L = %d, H = %d, S1 = %g is not the film of the paper's table "
             "(L = %d, H = %d, S1 = %g)", s->L, s->H, s->S1, PAPER_TABLE_L, PAPER_TABLE_H,
             PAPER_TABLE_S1);
    return where(err, errlen, row, "%s", msg);
}

static int table_row(void *ctx, const score_row *row, char *err, size_t errlen)
{
    score_table *t = (score_table *)ctx;
    const cf_scene *s = &row->scene;
    const int r = paper_table_row(s->vth, s->S2);
    score_seen *cell;
    char what[128];
    if (table_film(row, err, errlen)) return -1;
    if (r < 0 || s->td < PAPER_TD_FIRST || s->td > PAPER_TD_LAST) {
        t->outside++;
        return 0;
    }
    cell = &t->cell[r][s->td - PAPER_TD_FIRST];
    snprintf(what, sizeof what, "the cell vth=%s S2=%g td=%d",
             paper_table_vth_label[r / PAPER_S2_COUNT], s->S2, s->td);
    if (cell->present) return twice(err, errlen, row, what, cell);
    seen_from_row(cell, row);
    return 0;
}

static int crossover_row(void *ctx, const score_row *row, char *err, size_t errlen)
{
    score_crossover *x = (score_crossover *)ctx;
    const cf_scene *s = &row->scene;
    int k, i;
    if (table_film(row, err, errlen)) return -1;
    for (k = 0; k < PAPER_CROSSOVER_COUNT; k++)
        if (paper_crossovers[k].vth == s->vth && paper_crossovers[k].td == s->td) break;
    if (k == PAPER_CROSSOVER_COUNT) {
        x->outside++;
        return 0;
    }
    for (i = 0; i < x->n[k]; i++)
        if (x->point[k][i].S2 == s->S2) {
            char what[128];
            snprintf(what, sizeof what, "the point vth=%s td=%d S2=%g",
                     paper_table_vth_label[k], s->td, s->S2);
            return twice(err, errlen, row, what, &x->point[k][i].seen);
        }
    if (x->n[k] == SCORE_MAX_POINTS)
        return where(err, errlen, row, "more than %s S2 values in one cross-over row", "1024");
    for (i = x->n[k]; i > 0 && x->point[k][i - 1].S2 > s->S2; i--) /* keep S2 increasing */
        x->point[k][i] = x->point[k][i - 1];
    x->point[k][i].S2 = s->S2;
    seen_from_row(&x->point[k][i].seen, row);
    x->n[k]++;
    return 0;
}

static int count_row(void *ctx, const score_row *row, char *err, size_t errlen)
{
    score_counts *c = (score_counts *)ctx;
    char what[64];
    int k;
    if (row->scene.L != paper_counts[0].L) {
        snprintf(what, sizeof what, "%d", row->scene.L);
        return where(err, errlen, row, "L = %s is not the film of the paper's crack counts "
                     "(L = 80)", what);
    }
    for (k = 0; k < PAPER_COUNT_COUNT; k++)
        if (paper_counts[k].H == row->scene.H) break;
    if (k == PAPER_COUNT_COUNT) {
        c->outside++;
        return 0;
    }
    snprintf(what, sizeof what, "the film L=80 H=%d", row->scene.H);
    if (c->film[k].present) return twice(err, errlen, row, what, &c->film[k]);
    seen_from_row(&c->film[k], row);
    return 0;
}

static int usage(const char *msg, const char *what)
{
    fprintf(stderr, "clayfilm score: ");
    fprintf(stderr, msg, what);
    fprintf(stderr, "\nusage: clayfilm score [--table RESULTS.csv [--spec SPEC]]\n"
                    "                      [--crossover RESULTS.csv [--spec SPEC]]\n"
                    "                      [--counts FILE [--spec SPEC]]... [--count-field FIELD]\n"
                    "                      [--json]\n"
                    "(clayfilm --help for more)\n");
    return EXIT_CF_USAGE;
}

static int known_count_field(const char *name)
{
    int i;
    for (i = 0; score_count_fields[i]; i++)
        if (!strcmp(score_count_fields[i], name)) return 1;
    return 0;
}

/* The options into s; -1 means a usage error was reported. */
static int parse_args(int argc, char **argv, score_state *s, int *json)
{
    const char **spec_slot = NULL; /* where a --spec goes: the part just named */
    int i;
    s->counts.field = PAPER_COUNT_FIELD;
    for (i = 2; i < argc; i++) {
        const char *o = argv[i];
        const int has = i + 1 < argc && argv[i + 1][0];
        if (!strcmp(o, "--json")) {
            *json = 1;
            continue;
        }
        if (strcmp(o, "--table") && strcmp(o, "--crossover") && strcmp(o, "--counts") &&
            strcmp(o, "--spec") && strcmp(o, "--count-field"))
            return usage("unknown argument '%s'", o), -1;
        if (!has) return usage("%s needs a file or a name after it", o), -1;
        if (!strcmp(o, "--spec")) {
            if (!spec_slot) return usage("%s", "--spec follows the part it belongs to "
                                         "(--table, --crossover or --counts FILE)"), -1;
            if (*spec_slot) return usage("%s", "one --spec for each part"), -1;
            *spec_slot = argv[++i];
        } else if (!strcmp(o, "--count-field")) {
            if (!known_count_field(argv[++i]))
                return usage("--count-field '%s': one of cracks_top, cracks_through, "
                             "cracks_half, cracks_pieces, pieces", argv[i]), -1;
            s->counts.field = argv[i];
            spec_slot = NULL;
        } else if (!strcmp(o, "--counts")) {
            if (s->counts.files == SCORE_MAX_COUNT_FILES)
                return usage("more than %s --counts files", "16"), -1;
            s->counts.path[s->counts.files] = argv[++i];
            spec_slot = &s->counts.spec[s->counts.files++];
        } else {
            score_table *t = &s->table;
            score_crossover *x = &s->crossover;
            const char **path = o[2] == 't' ? &t->path : &x->path;
            if (*path) return usage("%s given twice", o), -1;
            *path = argv[++i];
            spec_slot = o[2] == 't' ? &t->spec : &x->spec;
        }
    }
    if (!s->table.path && !s->crossover.path && !s->counts.files)
        return usage("%s", "nothing to score: give --table, --crossover or --counts"), -1;
    return 0;
}

/* Every input into s (score.h). */
int score_read_inputs(score_state *s, char *err, size_t errlen)
{
    score_needs table_needs, count_needs;
    int i;
    table_needs.keys = table_keys;
    table_needs.count_field = NULL;
    count_needs.keys = count_keys;
    count_needs.count_field = s->counts.field;
    if (s->table.path && score_read_results(s->table.path, s->table.spec, &table_needs,
                                            table_row, &s->table, err, errlen))
        return -1;
    if (s->crossover.path && score_read_results(s->crossover.path, s->crossover.spec,
                                                &table_needs, crossover_row, &s->crossover,
                                                err, errlen))
        return -1;
    for (i = 0; i < s->counts.files; i++)
        if (score_read_any(s->counts.path[i], s->counts.spec[i], &count_needs, count_row,
                           &s->counts, err, errlen))
            return -1;
    return 0;
}

int score_main(int argc, char **argv)
{
    static char err[ERR_MAX];
    score_state *s = calloc(1, sizeof *s); /* every cell and point: too large for the stack */
    int json = 0, code = EXIT_CF_OK;
    if (!s) {
        fprintf(stderr, "clayfilm score: out of memory\n");
        return EXIT_CF_INPUT;
    }
    if (parse_args(argc, argv, s, &json)) code = EXIT_CF_USAGE;
    else if (score_read_inputs(s, err, sizeof err)) {
        fprintf(stderr, "clayfilm score: %s\n", err);
        code = EXIT_CF_INPUT;
    } else if ((json ? score_print_json(stdout, s) : score_print_text(stdout, s)) ||
               fflush(stdout)) {
        fprintf(stderr, "clayfilm score: cannot write the score to stdout\n");
        code = EXIT_CF_OUTPUT;
    }
    free(s);
    return code;
}
