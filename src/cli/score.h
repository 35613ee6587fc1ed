/* score.h - `clayfilm score`: a sweep's results against the paper's claims (paper.h), in three
 * optional parts: the 640-cell slip table, the t_d = 1 cross-overs in S2, the L = 80 crack
 * counts; then one verdict. score.c reads the inputs into a score_state, score_rules.c scores
 * it, score_report.c prints the score as text or as one JSON object. */
#ifndef CF_SCORE_H
#define CF_SCORE_H

#include <stdio.h>

#include "paper.h"
#include "score_input.h"

#define SCORE_MAX_COUNT_FILES 16
#define SCORE_MAX_POINTS 1024 /* S2 values of one cross-over row */

/* One cell, one S2 point or one film as read. */
typedef struct score_seen {
    int present;
    score_outcome outcome;
    char status[32];
    const char *path;
    long line, run;
    long count;
} score_seen;

typedef struct score_table {
    const char *path, *spec;          /* path NULL: part not asked for */
    score_seen cell[PAPER_TABLE_ROWS][PAPER_TABLE_TDS];
    long outside;                     /* rows of the table's film but not one of its cells */
} score_table;

typedef struct score_point {
    double S2;
    score_seen seen;
} score_point;

typedef struct score_crossover {
    const char *path, *spec;
    int n[PAPER_CROSSOVER_COUNT];     /* points of each row, S2 increasing */
    score_point point[PAPER_CROSSOVER_COUNT][SCORE_MAX_POINTS];
    long outside;                     /* rows not at t_d = 1 or at another vth */
} score_crossover;

typedef struct score_counts {
    int files;
    const char *path[SCORE_MAX_COUNT_FILES], *spec[SCORE_MAX_COUNT_FILES];
    const char *field;                /* the summary field compared with the paper's counts */
    score_seen film[PAPER_COUNT_COUNT];
    long outside;                     /* L = 80 films at another H */
} score_counts;

typedef struct score_state {
    score_table table;
    score_crossover crossover;
    score_counts counts;
} score_state;

/* Scores (score_rules.c). */

/* 1 when what was seen in a cell agrees with the outcomes the paper accepts there. */
int score_agrees(const score_seen *seen, unsigned accept);

/* The table: cells present and cells that agree, of the 640. */
void score_table_totals(const score_table *t, int *present, int *agree);
int score_table_row_agree(const score_table *t, int row);

/* The cross-over rule on one row of points (S2 increasing). Cells that neither peeled nor
 * cracked (both, none, failed runs) are passed over. In the sequence of the others, each peel
 * followed by a crack is a cross-over, the interval [S2 of that peel, S2 of that crack]; each
 * crack followed by a peel is a reversal. The row agrees with the paper when it has exactly
 * one cross-over, no reversal, and the interval lies within the paper's
 * (paper S2_peel <= low and high <= paper S2_crack). */
typedef struct score_transitions {
    int crossings, reversals;
    double cross_low[SCORE_MAX_POINTS], cross_high[SCORE_MAX_POINTS];
    double rev_low[SCORE_MAX_POINTS], rev_high[SCORE_MAX_POINTS];
    int inside;
} score_transitions;
void score_crossover_rule(const score_point *p, int n, const paper_crossover *paper,
                          score_transitions *out);

/* Counts: films present and ok, the sum of |ours - paper| over them, and whether all three
 * are present and exact. */
void score_counts_totals(const score_counts *c, int *scored, long *abs_error, int *exact);

/* The verdict: reproduced when every reason is absent; else one line for each part that
 * fails (a part not given fails too: nothing was shown for it). */
#define SCORE_MAX_REASONS 8
typedef struct score_verdict_t {
    int reproduced;
    int reasons;
    char reason[SCORE_MAX_REASONS][256];
} score_verdict_t;
void score_verdict(const score_state *s, score_verdict_t *v);

/* Output (score_report.c); 0, or -1 on a stream error. */
int score_print_text(FILE *f, const score_state *s);
int score_print_json(FILE *f, const score_state *s);

/* Read every part s names (table.path, crossover.path, counts.path[], with their specs;
 * counts.field set, e.g. to PAPER_COUNT_FIELD) into s, which starts zeroed. 0, or -1 with
 * "file:line: ..." in err. */
int score_read_inputs(score_state *s, char *err, size_t errlen);

/* `clayfilm score ...`: argv[1] is "score". An exit code of exit_codes.h. */
int score_main(int argc, char **argv);

#endif
