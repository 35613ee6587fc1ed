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

/* ---- Every claim of the paper, for `clayfilm ledger` (make paper) ----
 *
 * The paper's claims as one table (paper_claims[]): each row holds the paper's statement, the
 * rule that turns our measured numbers into a verdict (in words, and as the function beside it
 * in paper.c), and the figure file of paper/ that makes the numbers. The numbers come in one
 * paper_measured, filled by ledger_measure.c from the runs of make paper; a part that was not
 * run or could not be read has its `have` flag 0, and every rule then says not reproduced. */

typedef enum paper_verdict {
    PAPER_NOT_REPRODUCED = 0,
    PAPER_PARTLY = 1,
    PAPER_REPRODUCED = 2
} paper_verdict;

/* "reproduced", "partly" or "not reproduced". */
const char *paper_verdict_name(paper_verdict v);

/* One quadratic fit t_p(S2) (paper_fit.h holds the fit itself; copied here as numbers). */
typedef struct paper_fit_numbers {
    int n, ok;
    double coef[3], se[3], rms, r2;
} paper_fit_numbers;

#define PAPER_TP_TDS 2 /* the t_d of Fig. 4: 1 and 80 */
extern const int paper_tp_td[PAPER_TP_TDS];

typedef struct paper_measured {
    /* Fig. 1, the film that cracks first: outcome at the first completion (PAPER_PEEL, PAPER_CRACK,
     * PAPER_BOTH, or 0 for none or a failed run) and
     * the widest gap between neighbouring substrate nodes (beyond their rest spacing 1) there
     * and in the dried film. */
    int crack_have, crack_outcome;
    double gap_first, gap_dried;
    /* Fig. 1, the film that peels first: outcome, the timestep of the first break inside the
     * film, t_peel, t_crack (0: no crack cut through) and the largest substrate slip |x - i|. */
    int peel_have, peel_outcome, peel_first_break, peel_t_peel, peel_t_crack;
    double peel_max_slip;
    /* Fig. 2: cells of each outcome, t_d columns, columns whose boundary is defined (one peel
     * to crack step in S2, no reversal), and the rows (vth, S2) with one peel to crack step
     * in t_d and no reversal, of those rows with any peel-crack change. */
    int phase_have, phase_peel, phase_crack, phase_both, phase_columns, phase_bounded;
    int td_rows_single, td_rows_changing;
    /* The t_d = 1 rows of crossover.spec (index 0 slip, 1 no slip): one step peel to crack
     * and no reversal, its interval, inside the paper's. */
    int cross_have[PAPER_CROSSOVER_COUNT], cross_single[PAPER_CROSSOVER_COUNT];
    int cross_inside[PAPER_CROSSOVER_COUNT];
    double cross_low[PAPER_CROSSOVER_COUNT], cross_high[PAPER_CROSSOVER_COUNT];
    /* Beyond S2 = 0.5: runs, whether all have the same crack counts, the same final state. */
    int sat_have, sat_runs, sat_same_counts, sat_same_state;
    /* Fig. 4: per t_d of paper_tp_td, the peel-first points, how many steps between successive
     * S2 do not fall, of how many, and the fit; at the S2 both share, how many have t_p(80) >
     * t_p(1). */
    int tp_points[PAPER_TP_TDS], tp_rising[PAPER_TP_TDS], tp_steps[PAPER_TP_TDS];
    double tp_first[PAPER_TP_TDS], tp_last[PAPER_TP_TDS];
    paper_fit_numbers fit[PAPER_TP_TDS];
    int tp_common, tp_above;
    /* Crack time at t_d = 1 over the crack-first points with S2 <= 0.2. */
    int tc_points;
    double tc_min, tc_max, tc_mean, tc_S2_low, tc_S2_high;
    /* Fig. 3: the counts (PAPER_COUNT_FIELD) and mean top-row opening widths at H = 4, 8, 12,
     * and the tapering of each top-row opening: wider at the top or at the bottom row, and
     * whether that matches where its first break was (upper half: wider at the top). */
    int counts_have[PAPER_COUNT_COUNT];
    long count[PAPER_COUNT_COUNT];
    double mean_width[PAPER_COUNT_COUNT];
    int taper_cracks, taper_down, taper_up, taper_matched;
    /* The slip table: cells present and agreeing (the rule of clayfilm score). */
    int table_have, table_present, table_agree;
    /* The fast solver against solver = paper: runs compared, runs agreeing in everything, runs
     * agreeing in the summary (outcome, times, breaks, counts) whatever their break history. */
    int check_runs, check_agree, check_results;
} paper_measured;

/* A rule: the verdict from the measured numbers, and what was measured as one line of text. */
typedef paper_verdict (*paper_rule_fn)(const paper_measured *m, char *measured, int n);

typedef struct paper_claim {
    const char *id;     /* short name: the ledger's row key */
    const char *figure; /* where the paper shows it */
    const char *says;   /* the paper's statement (our paraphrase) */
    const char *rule;   /* the rule, in words: what gives reproduced, partly, not */
    const char *files;  /* the figure files of paper/ whose runs it reads */
    paper_rule_fn verdict;
} paper_claim;

extern const paper_claim paper_claims[];
extern const int paper_claim_count;

/* Thresholds of the rules (paper.c states each beside the claim that uses it). */
#define PAPER_FIT_R2_GOOD 0.95
#define PAPER_FIT_R2_FAIR 0.8
#define PAPER_FLAT_GOOD 0.10
#define PAPER_FLAT_FAIR 0.25
#define PAPER_BOUNDED_SHARE 0.75
#define PAPER_TABLE_PARTLY_PERCENT 75
#define PAPER_SLIP_STILL 0.01
#define PAPER_TAPER_MATCH 0.8
#define PAPER_COUNT_PARTLY_ERROR 3

#endif
