/* paper.h - the paper's claims as data (Sadhukhan et al., "Desiccation of a clay film: Cracking
 * versus peeling"), the one place the CLI holds them: `clayfilm score` scores a sweep against
 * these tables, and anything else that compares with the paper should read them here.
 *
 *   - the slip cross-over table: the outcome of the L = 20, H = 8, S1 = 0.1 film for t_d = 1..80,
 *     S2 = 0.04, 0.05, 0.06, 0.07, with slip (V_th = 1e-4) and without (V_th = inf): 640 cells,
 *     given as spans of t_d with the outcomes that agree with the paper there;
 *   - the t_d = 1 cross-over in S2 of the same film: peel at or below one S2, crack at or above
 *     the next, with slip and without;
 *   - the crack counts of the dried L = 80 films at H = 4, 8, 12 (9, 7, 6 cracks seen in the
 *     paper's pictures, which we count as openings in the top row, `cracks_top`). */
#ifndef CF_PAPER_H
#define CF_PAPER_H

/* Outcomes, as bits, so that a cell can accept more than one. */
enum {
    PAPER_PEEL = 1,
    PAPER_CRACK = 2,
    PAPER_BOTH = 4 /* crack and peel completed in the same timestep */
};

/* The film of the slip table and of the t_d = 1 cross-over. */
#define PAPER_TABLE_L 20
#define PAPER_TABLE_H 8
#define PAPER_TABLE_S1 0.1
#define PAPER_TD_FIRST 1
#define PAPER_TD_LAST 80
#define PAPER_TABLE_TDS (PAPER_TD_LAST - PAPER_TD_FIRST + 1)

/* The rows of the slip table, in the order a phase table shows them: slip then no slip, S2
 * increasing. No slip is vth = +inf. */
#define PAPER_VTH_COUNT 2
#define PAPER_S2_COUNT 4
extern const double paper_table_vth[PAPER_VTH_COUNT];
extern const double paper_table_S2[PAPER_S2_COUNT];
extern const char *const paper_table_vth_label[PAPER_VTH_COUNT]; /* "1e-4", "inf" */
#define PAPER_TABLE_ROWS (PAPER_VTH_COUNT * PAPER_S2_COUNT)
#define PAPER_TABLE_CELLS (PAPER_TABLE_ROWS * PAPER_TABLE_TDS)

/* One span of a row: for td_first <= t_d <= td_last, the outcomes in `accept` agree. The spans
 * of a row cover t_d = 1..80 once. */
typedef struct paper_span {
    double vth, S2;
    int td_first, td_last;
    unsigned accept;
    const char *says; /* what the paper says there, for the reader of a score */
} paper_span;

extern const paper_span paper_table_spans[];
extern const int paper_table_span_count;

/* The outcomes that agree with the paper in the cell (vth, S2, td), or 0 if that is not one of
 * the 640 cells. */
unsigned paper_table_accepts(double vth, double S2, int td);

/* Row index 0..PAPER_TABLE_ROWS-1 of (vth, S2) in the order above, or -1. */
int paper_table_row(double vth, double S2);

/* The t_d = 1 cross-overs: the film peels at S2 <= S2_peel and cracks at S2 >= S2_crack. */
typedef struct paper_crossover {
    double vth;
    int td;
    double S2_peel, S2_crack;
} paper_crossover;

#define PAPER_CROSSOVER_COUNT 2
extern const paper_crossover paper_crossovers[PAPER_CROSSOVER_COUNT];

/* The crack counts of the dried L = 80 films. */
typedef struct paper_count {
    int L, H, cracks;
} paper_count;

#define PAPER_COUNT_COUNT 3
extern const paper_count paper_counts[PAPER_COUNT_COUNT];

/* The summary field that counts the cracks the paper counts: openings in the top row (the
 * paper counts the cracks seen in its pictures of the film's surface). */
#define PAPER_COUNT_FIELD "cracks_top"

/* The share of the 640 cells that must agree for the table to count as reproduced. */
#define PAPER_TABLE_AGREE_PERCENT 95

#endif
