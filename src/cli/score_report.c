/* score_report.c - a score_state printed as text (a phase table of the slip table with the
 * misses marked, the cross-overs, the counts, the verdict) or as one JSON object with the same
 * content, for programs (a calibration search reads it). */
#include "score.h"

#include <string.h>

#include "json.h"
#include "summary.h"

/* A row's letters: the paper's (p peel, c crack, x crack or both), ours (p c b n, E a failed
 * run, ? missing) and the marks (^ under a cell that is there and misses). */
typedef struct row_letters {
    char paper[PAPER_TABLE_TDS + 1], ours[PAPER_TABLE_TDS + 1], mark[PAPER_TABLE_TDS + 1];
    int misses;
} row_letters;

static char outcome_letter(const score_seen *s)
{
    static const char letters[] = "pcbnE"; /* score_outcome order */
    return s->present ? letters[s->outcome] : '?';
}

static char accept_letter(unsigned accept)
{
    return accept == PAPER_PEEL ? 'p' : accept == PAPER_CRACK ? 'c'
         : accept == (PAPER_CRACK | PAPER_BOTH) ? 'x' : '?';
}

static double row_vth(int row) { return paper_table_vth[row / PAPER_S2_COUNT]; }
static double row_S2(int row) { return paper_table_S2[row % PAPER_S2_COUNT]; }
static const char *row_vth_label(int row) { return paper_table_vth_label[row / PAPER_S2_COUNT]; }

static void letters_of_row(const score_table *t, int row, row_letters *l)
{
    int c;
    l->misses = 0;
    for (c = 0; c < PAPER_TABLE_TDS; c++) {
        const unsigned accept = paper_table_accepts(row_vth(row), row_S2(row), PAPER_TD_FIRST + c);
        const score_seen *s = &t->cell[row][c];
        const int miss = s->present && !score_agrees(s, accept);
        l->paper[c] = accept_letter(accept);
        l->ours[c] = outcome_letter(s);
        l->mark[c] = miss ? '^' : ' ';
        l->misses += miss;
    }
    l->paper[c] = l->ours[c] = l->mark[c] = '\0';
}

/* What the paper says along a row, its spans joined. */
static void row_says(int row, char *out, size_t n)
{
    int i;
    out[0] = '\0';
    for (i = 0; i < paper_table_span_count; i++) {
        const paper_span *s = &paper_table_spans[i];
        const size_t used = strlen(out);
        if (s->vth == row_vth(row) && s->S2 == row_S2(row))
            snprintf(out + used, n - used, "%s%s", used ? "; " : "", s->says);
    }
}

static const char *count_meaning(const char *field)
{
    const summary_field *d = summary_field_named(field);
    return d ? d->meaning : "?";
}

static void print_table(FILE *f, const score_table *t)
{
    char label[64], says[256];
    int r, c, present, agree, failed = 0;
    score_table_totals(t, &present, &agree);
    fprintf(f, "table: %s (%s%s)\n", t->path, t->spec ? "with spec " : "no spec",
            t->spec ? t->spec : "");
    fprintf(f, "  L = %d, H = %d, S1 = %g, td = %d..%d; cells present: %d of %d (%d missing)\n",
            PAPER_TABLE_L, PAPER_TABLE_H, PAPER_TABLE_S1, PAPER_TD_FIRST, PAPER_TD_LAST, present,
            PAPER_TABLE_CELLS, PAPER_TABLE_CELLS - present);
    fprintf(f, "  agreement: %d of %d (%.1f%%)\n", agree, PAPER_TABLE_CELLS,
            100.0 * agree / PAPER_TABLE_CELLS);
    if (t->outside)
        fprintf(f, "  rows of the film that are not cells of the table (not scored): %ld\n",
                t->outside);
    fprintf(f, "  columns: td = %d..%d; paper: p peel, c crack, x crack or both; ours: p peel, "
               "c crack, b both, n none, E failed run, ? missing; ^ a miss\n",
            PAPER_TD_FIRST, PAPER_TD_LAST);
    for (r = 0; r < PAPER_TABLE_ROWS; r++) {
        row_letters l;
        letters_of_row(t, r, &l);
        row_says(r, says, sizeof says);
        snprintf(label, sizeof label, "vth=%s S2=%g", row_vth_label(r), row_S2(r));
        fprintf(f, "  %-17s paper | %s | %s\n", label, l.paper, says);
        fprintf(f, "  %-17s ours  | %s | %d of %d\n", "", l.ours, score_table_row_agree(t, r),
                PAPER_TABLE_TDS);
        if (l.misses) fprintf(f, "  %-17s       | %s |\n", "", l.mark);
    }
    for (r = 0; r < PAPER_TABLE_ROWS; r++)
        for (c = 0; c < PAPER_TABLE_TDS; c++) {
            const score_seen *s = &t->cell[r][c];
            if (!s->present || s->outcome != SCORE_FAILED) continue;
            if (!failed++) fprintf(f, "  failed runs (misses):\n");
            fprintf(f, "    run %ld (%s:%ld) vth=%s S2=%g td=%d: %s\n", s->run, s->path, s->line,
                    row_vth_label(r), row_S2(r), PAPER_TD_FIRST + c, s->status);
        }
}

static void print_intervals(FILE *f, const char *what, const double *lo, const double *hi, int n)
{
    int i;
    if (!n) return;
    fprintf(f, " %s at S2", what);
    for (i = 0; i < n; i++) fprintf(f, "%s %g..%g", i ? "," : "", lo[i], hi[i]);
    fputc(';', f);
}

static void print_crossover(FILE *f, const score_crossover *x)
{
    static score_transitions tr;
    int k, i;
    fprintf(f, "cross-over in S2: %s (%s%s)\n", x->path, x->spec ? "with spec " : "no spec",
            x->spec ? x->spec : "");
    if (x->outside)
        fprintf(f, "  rows at another td or vth (not scored): %ld\n", x->outside);
    fprintf(f, "  rule: cells that neither peel nor crack are passed over; a peel followed by a "
               "crack is a cross-over, a crack followed by a peel a reversal\n");
    for (k = 0; k < PAPER_CROSSOVER_COUNT; k++) {
        const paper_crossover *p = &paper_crossovers[k];
        score_crossover_rule(x->point[k], x->n[k], p, &tr);
        fprintf(f, "  vth=%s td=%d: S2 =", paper_table_vth_label[k], p->td);
        for (i = 0; i < x->n[k]; i++) fprintf(f, " %g", x->point[k][i].S2);
        fprintf(f, "%s\n    ours | ", x->n[k] ? "" : " (no rows)");
        for (i = 0; i < x->n[k]; i++) fputc(outcome_letter(&x->point[k][i].seen), f);
        fprintf(f, " |");
        print_intervals(f, "peel->crack", tr.cross_low, tr.cross_high, tr.crossings);
        print_intervals(f, "crack->peel", tr.rev_low, tr.rev_high, tr.reversals);
        if (!tr.crossings) fprintf(f, " no peel->crack;");
        fprintf(f, " paper %g..%g: %s\n", p->S2_peel, p->S2_crack,
                tr.inside ? "inside"
                : tr.crossings == 1 && !tr.reversals ? "outside" : "no single cross-over");
        for (i = 0; i < x->n[k]; i++) {
            const score_seen *s = &x->point[k][i].seen;
            if (s->outcome == SCORE_FAILED)
                fprintf(f, "    failed run %ld (%s:%ld) S2=%g: %s\n", s->run, s->path, s->line,
                        x->point[k][i].S2, s->status);
        }
    }
}

static void print_counts(FILE *f, const score_counts *c)
{
    int k, scored, exact;
    long error;
    score_counts_totals(c, &scored, &error, &exact);
    fprintf(f, "counts: %s (%s) of the dried L = %d films\n", c->field, count_meaning(c->field),
            paper_counts[0].L);
    if (c->outside) fprintf(f, "  films at another H (not scored): %ld\n", c->outside);
    for (k = 0; k < PAPER_COUNT_COUNT; k++) {
        const score_seen *s = &c->film[k];
        fprintf(f, "  H = %-2d: ", paper_counts[k].H);
        if (!s->present) fprintf(f, "missing");
        else if (s->outcome == SCORE_FAILED) fprintf(f, "failed (%s)", s->status);
        else fprintf(f, "%ld", s->count);
        fprintf(f, ", paper %d", paper_counts[k].cracks);
        if (s->present) {
            fprintf(f, " (%s", s->path);
            if (s->line) fprintf(f, ":%ld", s->line);
            fputc(')', f);
        }
        fputc('\n', f);
    }
    fprintf(f, "  total absolute error %ld over %d of %d films: %s\n", error, scored,
            PAPER_COUNT_COUNT, exact ? "exact" : "not exact");
}

int score_print_text(FILE *f, const score_state *s)
{
    static score_verdict_t v;
    int i;
    if (s->table.path) print_table(f, &s->table);
    if (s->crossover.path) print_crossover(f, &s->crossover);
    if (s->counts.files) print_counts(f, &s->counts);
    score_verdict(s, &v);
    fprintf(f, "verdict: %s", v.reproduced ? "reproduced" : "not reproduced (");
    for (i = 0; i < v.reasons; i++) fprintf(f, "%s%s", i ? "; " : "", v.reason[i]);
    fprintf(f, "%s\n", v.reproduced ? "" : ")");
    return ferror(f) ? -1 : 0;
}

/* JSON: strings through json_write_string, S2 and percentages with %.15g (they read back as
 * the decimal numbers written in the spec). */

static void json_key(FILE *f, const char *key)
{
    json_write_string(f, key);
    fputs(": ", f);
}

static void json_opt_string(FILE *f, const char *key, const char *value)
{
    json_key(f, key);
    if (value) json_write_string(f, value);
    else fputs("null", f);
}

static void json_seen(FILE *f, const score_seen *s)
{
    fprintf(f, "{\"run\": %ld, ", s->run);
    json_opt_string(f, "file", s->path);
    fprintf(f, ", \"line\": %ld, ", s->line);
    json_opt_string(f, "status", s->status);
    fputc('}', f);
}

static void json_table(FILE *f, const score_table *t)
{
    char says[256];
    int r, c, present, agree, first = 1;
    score_table_totals(t, &present, &agree);
    fputs("{", f);
    json_opt_string(f, "file", t->path);
    fputs(", ", f);
    json_opt_string(f, "spec", t->spec);
    fprintf(f, ", \"cells\": %d, \"present\": %d, \"missing\": %d, \"agree\": %d, "
               "\"percent\": %.15g, \"outside\": %ld, \"rows\": [",
            PAPER_TABLE_CELLS, present, PAPER_TABLE_CELLS - present, agree,
            100.0 * agree / PAPER_TABLE_CELLS, t->outside);
    for (r = 0; r < PAPER_TABLE_ROWS; r++) {
        row_letters l;
        int m = 0;
        letters_of_row(t, r, &l);
        row_says(r, says, sizeof says);
        fprintf(f, "%s\n    {\"vth\": \"%s\", \"slip\": %s, \"S2\": %.15g, \"paper\": \"%s\", "
                   "\"says\": ", r ? "," : "", row_vth_label(r),
                r < PAPER_S2_COUNT ? "true" : "false", row_S2(r), l.paper);
        json_write_string(f, says);
        fprintf(f, ", \"ours\": \"%s\", \"agree\": %d, \"misses\": [", l.ours,
                score_table_row_agree(t, r));
        for (c = 0; c < PAPER_TABLE_TDS; c++)
            if (l.mark[c] == '^') fprintf(f, "%s%d", m++ ? ", " : "", PAPER_TD_FIRST + c);
        fputs("]}", f);
    }
    fputs("],\n  \"failed_runs\": [", f);
    for (r = 0; r < PAPER_TABLE_ROWS; r++)
        for (c = 0; c < PAPER_TABLE_TDS; c++) {
            const score_seen *s = &t->cell[r][c];
            if (!s->present || s->outcome != SCORE_FAILED) continue;
            fprintf(f, "%s{\"vth\": \"%s\", \"S2\": %.15g, \"td\": %d, \"row\": ", first ? "" : ", ",
                    row_vth_label(r), row_S2(r), PAPER_TD_FIRST + c);
            json_seen(f, s);
            fputc('}', f);
            first = 0;
        }
    fputs("]}", f);
}

static void json_pairs(FILE *f, const double *lo, const double *hi, int n)
{
    int i;
    fputc('[', f);
    for (i = 0; i < n; i++) fprintf(f, "%s[%.15g, %.15g]", i ? ", " : "", lo[i], hi[i]);
    fputc(']', f);
}

static void json_crossover(FILE *f, const score_crossover *x)
{
    static score_transitions tr;
    int k, i;
    fputs("{", f);
    json_opt_string(f, "file", x->path);
    fputs(", ", f);
    json_opt_string(f, "spec", x->spec);
    fprintf(f, ", \"outside\": %ld, \"rows\": [", x->outside);
    for (k = 0; k < PAPER_CROSSOVER_COUNT; k++) {
        const paper_crossover *p = &paper_crossovers[k];
        score_crossover_rule(x->point[k], x->n[k], p, &tr);
        fprintf(f, "%s\n    {\"vth\": \"%s\", \"slip\": %s, \"td\": %d, \"S2\": [", k ? "," : "",
                paper_table_vth_label[k], k == 0 ? "true" : "false", p->td);
        for (i = 0; i < x->n[k]; i++) fprintf(f, "%s%.15g", i ? ", " : "", x->point[k][i].S2);
        fputs("], \"ours\": \"", f);
        for (i = 0; i < x->n[k]; i++) fputc(outcome_letter(&x->point[k][i].seen), f);
        fprintf(f, "\", \"paper\": [%.15g, %.15g], \"crossovers\": ", p->S2_peel, p->S2_crack);
        json_pairs(f, tr.cross_low, tr.cross_high, tr.crossings);
        fputs(", \"reversals\": ", f);
        json_pairs(f, tr.rev_low, tr.rev_high, tr.reversals);
        fprintf(f, ", \"inside\": %s}", tr.inside ? "true" : "false");
    }
    fputs("]}", f);
}

static void json_counts(FILE *f, const score_counts *c)
{
    int k, scored, exact;
    long error;
    score_counts_totals(c, &scored, &error, &exact);
    fputs("{", f);
    json_opt_string(f, "field", c->field);
    fputs(", \"files\": [", f);
    for (k = 0; k < c->files; k++) {
        fputs(k ? ", " : "", f);
        json_write_string(f, c->path[k]);
    }
    fprintf(f, "], \"outside\": %ld, \"films\": [", c->outside);
    for (k = 0; k < PAPER_COUNT_COUNT; k++) {
        const score_seen *s = &c->film[k];
        fprintf(f, "%s\n    {\"L\": %d, \"H\": %d, \"paper\": %d, \"ours\": ", k ? "," : "",
                paper_counts[k].L, paper_counts[k].H, paper_counts[k].cracks);
        if (s->present && s->outcome != SCORE_FAILED) fprintf(f, "%ld", s->count);
        else fputs("null", f);
        fputs(", ", f);
        json_opt_string(f, "status", s->present ? s->status : "missing");
        fputs(", ", f);
        json_opt_string(f, "file", s->present ? s->path : NULL);
        fputc('}', f);
    }
    fprintf(f, "], \"scored\": %d, \"total_abs_error\": %ld, \"exact\": %s}", scored, error,
            exact ? "true" : "false");
}

int score_print_json(FILE *f, const score_state *s)
{
    static score_verdict_t v;
    int i;
    score_verdict(s, &v);
    fputs("{\n  \"table\": ", f);
    if (s->table.path) json_table(f, &s->table);
    else fputs("null", f);
    fputs(",\n  \"crossover\": ", f);
    if (s->crossover.path) json_crossover(f, &s->crossover);
    else fputs("null", f);
    fputs(",\n  \"counts\": ", f);
    if (s->counts.files) json_counts(f, &s->counts);
    else fputs("null", f);
    fprintf(f, ",\n  \"reproduced\": %s,\n  \"verdict\": ", v.reproduced ? "true" : "false");
    json_write_string(f, v.reproduced ? "reproduced" : "not reproduced");
    fputs(",\n  \"failures\": [", f);
    for (i = 0; i < v.reasons; i++) {
        fputs(i ? ", " : "", f);
        json_write_string(f, v.reason[i]);
    }
    fputs("]\n}\n", f);
    return ferror(f) ? -1 : 0;
}
