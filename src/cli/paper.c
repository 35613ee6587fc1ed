/* paper.c - the paper's claims (paper.h): the slip table as spans of t_d, the t_d = 1
 * cross-overs and the L = 80 crack counts. A "both" agrees only where the paper says peeling and
 * cracking are about simultaneous (S2 = 0.05 with slip, from t_d = 75); anywhere else the paper
 * names one outcome, and only that one agrees. */
#include "paper.h"

#include <math.h>

#define SLIP 1e-4
#define NO_SLIP HUGE_VAL

const double paper_table_vth[PAPER_VTH_COUNT] = {SLIP, NO_SLIP};
const char *const paper_table_vth_label[PAPER_VTH_COUNT] = {"1e-4", "inf"};
const double paper_table_S2[PAPER_S2_COUNT] = {0.04, 0.05, 0.06, 0.07};

const paper_span paper_table_spans[] = {
    {SLIP, 0.04, 1, 80, PAPER_PEEL, "peels for all t_d"},
    {SLIP, 0.05, 1, 74, PAPER_PEEL, "peels below t_d = 75"},
    {SLIP, 0.05, 75, 80, PAPER_CRACK | PAPER_BOTH, "cracks, or both about simultaneous, from 75"},
    {SLIP, 0.06, 1, 30, PAPER_PEEL, "peels up to t_d = 30"},
    {SLIP, 0.06, 31, 80, PAPER_CRACK, "cracks from t_d = 31"},
    {SLIP, 0.07, 1, 80, PAPER_CRACK, "cracks for all t_d"},
    {NO_SLIP, 0.04, 1, 80, PAPER_PEEL, "peels for all t_d"},
    {NO_SLIP, 0.05, 1, 80, PAPER_PEEL, "peels for all t_d"},
    {NO_SLIP, 0.06, 1, 34, PAPER_PEEL, "peels up to t_d = 34"},
    {NO_SLIP, 0.06, 35, 80, PAPER_CRACK, "cracks from t_d = 35"},
    {NO_SLIP, 0.07, 1, 80, PAPER_CRACK, "cracks for all t_d"},
};

const int paper_table_span_count = (int)(sizeof paper_table_spans / sizeof paper_table_spans[0]);

const paper_crossover paper_crossovers[PAPER_CROSSOVER_COUNT] = {
    {SLIP, 1, 0.06, 0.065},
    {NO_SLIP, 1, 0.065, 0.07},
};

const paper_count paper_counts[PAPER_COUNT_COUNT] = {
    {80, 4, 9},
    {80, 8, 7},
    {80, 12, 6},
};

unsigned paper_table_accepts(double vth, double S2, int td)
{
    int i;
    for (i = 0; i < paper_table_span_count; i++) {
        const paper_span *s = &paper_table_spans[i];
        if (s->vth == vth && s->S2 == S2 && td >= s->td_first && td <= s->td_last)
            return s->accept;
    }
    return 0;
}

int paper_table_row(double vth, double S2)
{
    int v, k;
    for (v = 0; v < PAPER_VTH_COUNT; v++)
        for (k = 0; k < PAPER_S2_COUNT; k++)
            if (paper_table_vth[v] == vth && paper_table_S2[k] == S2) return v * PAPER_S2_COUNT + k;
    return -1;
}

/* ---- The claims and their rules ----
 * Each rule reads only paper_measured and writes what it read; the thresholds are paper.h's
 * PAPER_* constants, named where they are used. */

#include <stdio.h>

const int paper_tp_td[PAPER_TP_TDS] = {1, 80};

const char *paper_verdict_name(paper_verdict v)
{
    return v == PAPER_REPRODUCED ? "reproduced" : v == PAPER_PARTLY ? "partly" : "not reproduced";
}

static paper_verdict no_data(char *out, int n, const char *what)
{
    snprintf(out, (size_t)n, "no data (%s not run or not readable)", what);
    return PAPER_NOT_REPRODUCED;
}

static const char *outcome_word(int o)
{
    return o == PAPER_PEEL ? "peel" : o == PAPER_CRACK ? "crack" : o == PAPER_BOTH ? "both" : "none";
}

/* Reproduced: the film cracks first and the substrate gap under the crack has opened at the
 * crack's completion and is wider still when dried. Partly: it cracks first, the gap does not
 * widen so. */
static paper_verdict rule_stages_crack(const paper_measured *m, char *out, int n)
{
    if (!m->crack_have) return no_data(out, n, "stages_crack");
    snprintf(out, (size_t)n, "first: %s; widest substrate gap %.4f at completion, %.4f dried",
             outcome_word(m->crack_outcome), m->gap_first, m->gap_dried);
    if (m->crack_outcome != PAPER_CRACK) return PAPER_NOT_REPRODUCED;
    return m->gap_first > 0 && m->gap_dried > m->gap_first ? PAPER_REPRODUCED : PAPER_PARTLY;
}

/* Reproduced: peels first, a spring inside the film broke before t_peel, no crack cut through
 * before it, and no substrate node slid more than PAPER_SLIP_STILL. Partly: peels first. */
static paper_verdict rule_stages_peel(const paper_measured *m, char *out, int n)
{
    int started, through, slid;
    if (!m->peel_have) return no_data(out, n, "stages_peel");
    started = m->peel_first_break > 0 && m->peel_first_break < m->peel_t_peel;
    through = m->peel_t_crack > 0 && m->peel_t_crack <= m->peel_t_peel;
    slid = !(m->peel_max_slip <= PAPER_SLIP_STILL);
    snprintf(out, (size_t)n, "first: %s at T = %d; first break in the film at T = %d; crack "
             "through at T = %d (0: none); largest slip %.2g",
             outcome_word(m->peel_outcome), m->peel_t_peel, m->peel_first_break,
             m->peel_t_crack, m->peel_max_slip);
    if (m->peel_outcome != PAPER_PEEL) return PAPER_NOT_REPRODUCED;
    return started && !through && !slid ? PAPER_REPRODUCED : PAPER_PARTLY;
}

/* Reproduced: both phases appear and the boundary is defined in at least
 * PAPER_BOUNDED_SHARE of the t_d columns. Partly: both phases appear. */
static paper_verdict rule_phase_regions(const paper_measured *m, char *out, int n)
{
    if (!m->phase_have) return no_data(out, n, "phase");
    snprintf(out, (size_t)n, "cells: %d peel, %d crack, %d both; boundary defined in %d of %d "
             "t_d columns", m->phase_peel, m->phase_crack, m->phase_both, m->phase_bounded,
             m->phase_columns);
    if (!m->phase_peel || !m->phase_crack) return PAPER_NOT_REPRODUCED;
    return m->phase_bounded >= PAPER_BOUNDED_SHARE * m->phase_columns ? PAPER_REPRODUCED
                                                                      : PAPER_PARTLY;
}

/* Reproduced: at t_d = 1 peel turns into crack once as S2 grows, with slip and without.
 * Partly: in one of the two. */
static paper_verdict rule_transition_s2(const paper_measured *m, char *out, int n)
{
    int k, single = 0;
    if (!m->cross_have[0] && !m->cross_have[1]) return no_data(out, n, "crossover");
    for (k = 0; k < PAPER_CROSSOVER_COUNT; k++) single += m->cross_have[k] && m->cross_single[k];
    snprintf(out, (size_t)n, "t_d = 1, one peel-to-crack step in S2: slip %s, no slip %s",
             m->cross_single[0] ? "yes" : "no", m->cross_single[1] ? "yes" : "no");
    return single == PAPER_CROSSOVER_COUNT ? PAPER_REPRODUCED
         : single ? PAPER_PARTLY : PAPER_NOT_REPRODUCED;
}

/* Reproduced: some row of constant S2 turns from peel to crack once as t_d grows. Partly: a row
 * changes between peel and crack, but not once from peel to crack. */
static paper_verdict rule_transition_td(const paper_measured *m, char *out, int n)
{
    if (!m->phase_have) return no_data(out, n, "phase");
    snprintf(out, (size_t)n, "rows of constant S2 with one peel-to-crack step in t_d: %d; rows "
             "that change between peel and crack at all: %d", m->td_rows_single,
             m->td_rows_changing);
    return m->td_rows_single ? PAPER_REPRODUCED
         : m->td_rows_changing ? PAPER_PARTLY : PAPER_NOT_REPRODUCED;
}

/* Reproduced: every dried film with S2 >= 0.5 ends in the same state (same hash). Partly: the
 * same crack counts, different states. */
static paper_verdict rule_saturation(const paper_measured *m, char *out, int n)
{
    if (!m->sat_have || m->sat_runs < 2) return no_data(out, n, "saturation");
    snprintf(out, (size_t)n, "%d dried films, S2 >= 0.5: same crack counts %s, same final state %s",
             m->sat_runs, m->sat_same_counts ? "yes" : "no", m->sat_same_state ? "yes" : "no");
    return m->sat_same_state ? PAPER_REPRODUCED
         : m->sat_same_counts ? PAPER_PARTLY : PAPER_NOT_REPRODUCED;
}

/* Reproduced: at both t_d, at least 3 peel-first points, t_p never falls from one S2 to the next
 * and the last exceeds the first. Partly: at both, at least two thirds of the steps do not fall
 * and the last exceeds the first. */
static paper_verdict rule_tp_rises(const paper_measured *m, char *out, int n)
{
    int k, good = 0, fair = 0, used = 0;
    for (k = 0; k < PAPER_TP_TDS; k++) {
        const int ok = m->tp_points[k] >= 3 && m->tp_last[k] > m->tp_first[k];
        good += ok && m->tp_rising[k] == m->tp_steps[k];
        fair += ok && 3 * m->tp_rising[k] >= 2 * m->tp_steps[k];
        used += snprintf(out + used, (size_t)(n - used), "%st_d = %d: %d points, %d of %d steps "
                         "not falling, t_p %g -> %g", k ? "; " : "", paper_tp_td[k],
                         m->tp_points[k], m->tp_rising[k], m->tp_steps[k], m->tp_first[k],
                         m->tp_last[k]);
        if (used >= n) break;
    }
    return good == PAPER_TP_TDS ? PAPER_REPRODUCED
         : fair == PAPER_TP_TDS ? PAPER_PARTLY : PAPER_NOT_REPRODUCED;
}

/* Reproduced: the quadratic fits both t_d with R^2 >= PAPER_FIT_R2_GOOD (at least 4 points, so
 * that the residual is measured). Partly: both with R^2 >= PAPER_FIT_R2_FAIR. */
static paper_verdict rule_tp_fit(const paper_measured *m, char *out, int n)
{
    int k, good = 0, fair = 0, used = 0;
    for (k = 0; k < PAPER_TP_TDS; k++) {
        const paper_fit_numbers *f = &m->fit[k];
        const int ok = f->ok && f->n >= 4;
        good += ok && f->r2 >= PAPER_FIT_R2_GOOD;
        fair += ok && f->r2 >= PAPER_FIT_R2_FAIR;
        if (ok)
            used += snprintf(out + used, (size_t)(n - used), "%st_d = %d: R^2 %.3f, RMS %.3g "
                             "(%d points)", k ? "; " : "", paper_tp_td[k], f->r2, f->rms, f->n);
        else
            used += snprintf(out + used, (size_t)(n - used), "%st_d = %d: no fit (%d points)",
                             k ? "; " : "", paper_tp_td[k], f->n);
        if (used >= n) break;
    }
    return good == PAPER_TP_TDS ? PAPER_REPRODUCED
         : fair == PAPER_TP_TDS ? PAPER_PARTLY : PAPER_NOT_REPRODUCED;
}

/* Reproduced: at every S2 where both t_d peel first (at least one), t_p(80) > t_p(1). Partly:
 * at more than half of them. */
static paper_verdict rule_tp_order(const paper_measured *m, char *out, int n)
{
    snprintf(out, (size_t)n, "t_p(t_d = 80) > t_p(t_d = 1) at %d of %d common S2", m->tp_above,
             m->tp_common);
    if (!m->tp_common) return PAPER_NOT_REPRODUCED;
    return m->tp_above == m->tp_common ? PAPER_REPRODUCED
         : 2 * m->tp_above > m->tp_common ? PAPER_PARTLY : PAPER_NOT_REPRODUCED;
}

/* Reproduced: over at least 3 crack-first points at t_d = 1 with S2 <= 0.2, (max - min) / mean
 * of t_c is at most PAPER_FLAT_GOOD. Partly: at most PAPER_FLAT_FAIR. */
static paper_verdict rule_tc_flat(const paper_measured *m, char *out, int n)
{
    double spread;
    if (m->tc_points < 3) {
        snprintf(out, (size_t)n, "%d crack-first points at t_d = 1 (3 needed)", m->tc_points);
        return PAPER_NOT_REPRODUCED;
    }
    spread = (m->tc_max - m->tc_min) / m->tc_mean;
    snprintf(out, (size_t)n, "t_c %g..%g (mean %.3g, spread %.1f%%) over %d points, S2 %g..%g",
             m->tc_min, m->tc_max, m->tc_mean, 100 * spread, m->tc_points, m->tc_S2_low,
             m->tc_S2_high);
    return spread <= PAPER_FLAT_GOOD ? PAPER_REPRODUCED
         : spread <= PAPER_FLAT_FAIR ? PAPER_PARTLY : PAPER_NOT_REPRODUCED;
}

/* Reproduced: 9, 7 and 6 exactly. Partly: all three films, off by at most
 * PAPER_COUNT_PARTLY_ERROR in total. */
static paper_verdict rule_counts(const paper_measured *m, char *out, int n)
{
    long error = 0;
    int k, have = 0;
    for (k = 0; k < PAPER_COUNT_COUNT; k++)
        if (m->counts_have[k]) {
            const long d = m->count[k] - paper_counts[k].cracks;
            error += d < 0 ? -d : d;
            have++;
        }
    if (have < PAPER_COUNT_COUNT) return no_data(out, n, "counts_H*");
    snprintf(out, (size_t)n, "%ld / %ld / %ld (paper 9 / 7 / 6), off by %ld in total", m->count[0],
             m->count[1], m->count[2], error);
    return error == 0 ? PAPER_REPRODUCED
         : error <= PAPER_COUNT_PARTLY_ERROR ? PAPER_PARTLY : PAPER_NOT_REPRODUCED;
}

/* Reproduced: the count falls and the mean opening width grows from H = 4 to 8 to 12. Partly:
 * one of the two. */
static paper_verdict rule_fewer_wider(const paper_measured *m, char *out, int n)
{
    int fewer, wider;
    if (!m->counts_have[0] || !m->counts_have[1] || !m->counts_have[2])
        return no_data(out, n, "counts_H*");
    fewer = m->count[0] > m->count[1] && m->count[1] > m->count[2];
    wider = m->mean_width[0] < m->mean_width[1] && m->mean_width[1] < m->mean_width[2];
    snprintf(out, (size_t)n, "counts %ld / %ld / %ld, mean widths %.2f / %.2f / %.2f", m->count[0],
             m->count[1], m->count[2], m->mean_width[0], m->mean_width[1], m->mean_width[2]);
    return fewer && wider ? PAPER_REPRODUCED : fewer || wider ? PAPER_PARTLY
                                                               : PAPER_NOT_REPRODUCED;
}

/* Reproduced: openings taper both ways among the L = 80 films, and at least PAPER_TAPER_MATCH
 * of them are wider on the side where their first break was. Partly: they taper, but one way
 * only or mostly not as they started. */
static paper_verdict rule_taper(const paper_measured *m, char *out, int n)
{
    if (!m->taper_cracks) return no_data(out, n, "counts_H*");
    snprintf(out, (size_t)n, "%d openings: %d wider at the top, %d wider at the bottom; %d wider "
             "on the side their first break was", m->taper_cracks, m->taper_down, m->taper_up,
             m->taper_matched);
    if (!m->taper_down && !m->taper_up) return PAPER_NOT_REPRODUCED;
    return m->taper_down && m->taper_up &&
                   m->taper_matched >= PAPER_TAPER_MATCH * m->taper_cracks
               ? PAPER_REPRODUCED : PAPER_PARTLY;
}

/* Reproduced: at least PAPER_TABLE_AGREE_PERCENT of the cells present agree (clayfilm score's
 * cell rule). Partly: at least PAPER_TABLE_PARTLY_PERCENT. */
static paper_verdict rule_slip_table(const paper_measured *m, char *out, int n)
{
    if (!m->table_have || !m->table_present) return no_data(out, n, "table");
    snprintf(out, (size_t)n, "%d of %d cells agree (%.1f%%; %d of the paper's %d run)",
             m->table_agree, m->table_present, 100.0 * m->table_agree / m->table_present,
             m->table_present, PAPER_TABLE_CELLS);
    return m->table_agree * 100 >= PAPER_TABLE_AGREE_PERCENT * m->table_present ? PAPER_REPRODUCED
         : m->table_agree * 100 >= PAPER_TABLE_PARTLY_PERCENT * m->table_present
             ? PAPER_PARTLY : PAPER_NOT_REPRODUCED;
}

/* Reproduced: both t_d = 1 cross-overs lie inside the paper's intervals. Partly: both are
 * single steps and slip moves the cross-over down, as in the paper. */
static paper_verdict rule_slip_crossover(const paper_measured *m, char *out, int n)
{
    int k, used = 0;
    if (!m->cross_have[0] || !m->cross_have[1]) return no_data(out, n, "crossover");
    for (k = 0; k < PAPER_CROSSOVER_COUNT; k++) {
        if (m->cross_single[k])
            used += snprintf(out + used, (size_t)(n - used), "%s%s: %g-%g (paper %g-%g)",
                             k ? "; " : "", k ? "no slip" : "slip", m->cross_low[k],
                             m->cross_high[k], paper_crossovers[k].S2_peel,
                             paper_crossovers[k].S2_crack);
        else
            used += snprintf(out + used, (size_t)(n - used), "%s%s: no single step", k ? "; " : "",
                             k ? "no slip" : "slip");
        if (used >= n) break;
    }
    if (m->cross_inside[0] && m->cross_inside[1]) return PAPER_REPRODUCED;
    return m->cross_single[0] && m->cross_single[1] &&
                   m->cross_low[0] + m->cross_high[0] < m->cross_low[1] + m->cross_high[1]
               ? PAPER_PARTLY : PAPER_NOT_REPRODUCED;
}

/* Reproduced: every run of paper/check.list agrees with solver = paper in its whole break
 * history; partly: every run in its outcome, times, breaks and counts (a break a timestep early or
 * late on a knife edge, say); else not. */
static paper_verdict rule_solver(const paper_measured *m, char *out, int n)
{
    snprintf(out, (size_t)n,
             "%d of %d runs compared agree in break history, outcome, times and counts; %d of %d "
             "in outcome, times and counts",
             m->check_agree, m->check_runs, m->check_results, m->check_runs);
    if (!m->check_runs) return PAPER_NOT_REPRODUCED;
    return m->check_agree == m->check_runs     ? PAPER_REPRODUCED
         : m->check_results == m->check_runs ? PAPER_PARTLY
                                             : PAPER_NOT_REPRODUCED;
}

const paper_claim paper_claims[] = {
    {"stages_crack", "Fig. 1",
     "A film that cracks first: with slip, the gap between the substrate nodes widens under the "
     "central crack as it dries.",
     "reproduced: cracks first, the widest substrate gap > 0 at the crack's completion and wider "
     "when dried; partly: cracks first; else not", "stages_crack.scene", rule_stages_crack},
    {"stages_peel", "Fig. 1",
     "A film with smaller S2 peels first, though a crack started earlier, without slipping or "
     "cracking through.",
     "reproduced: peels first, a break inside the film before t_peel, no crack through by "
     "t_peel, slip <= 0.01; partly: peels first; else not", "stages_peel.scene", rule_stages_peel},
    {"phase_regions", "Fig. 2",
     "S2 0.02-0.5 against t_d 1-80: phase I (peeling completes first) and phase II (a vertical "
     "crack bisects the film first), separated by a boundary line.",
     "reproduced: both phases and a boundary (one peel-to-crack step in S2) in >= 75% of the t_d "
     "columns; partly: both phases; else not", "phase.spec, table.spec", rule_phase_regions},
    {"phase_transition_s2", "Fig. 2",
     "Peel turns into crack as S2 grows at small t_d.",
     "reproduced: at t_d = 1 one peel-to-crack step in S2 with slip and without; partly: in one; "
     "else not", "crossover.spec", rule_transition_s2},
    {"phase_transition_td", "Fig. 2",
     "Peel turns into crack as t_d grows at some constant S2.",
     "reproduced: a row of constant S2 with one peel-to-crack step in t_d; partly: a row that "
     "changes between peel and crack otherwise; else not", "phase.spec, table.spec",
     rule_transition_td},
    {"phase_saturation", "Fig. 2",
     "Beyond S2 = 0.5 the crack pattern no longer changes.",
     "reproduced: the dried films at S2 = 0.5..5 end in the same state; partly: with the same "
     "crack counts; else not", "saturation.spec", rule_saturation},
    {"peel_time_rises", "Fig. 4",
     "The time to complete peeling, t_p, rises as S2 grows toward the cross-over (t_d = 1 and 80).",
     "reproduced: at both t_d >= 3 peel-first points, t_p never falls and ends higher; partly: "
     ">= 2/3 of the steps do not fall and it ends higher; else not", "peeltime.spec",
     rule_tp_rises},
    {"peel_time_fit", "Fig. 4",
     "t_p is fit well by A + B S2 + C S2^2, for t_d = 1 and for t_d = 80.",
     "reproduced: R^2 >= 0.95 at both t_d (>= 4 points); partly: R^2 >= 0.8 at both; else not",
     "peeltime.spec", rule_tp_fit},
    {"peel_time_order", "Fig. 4",
     "The t_d = 80 curve lies above the t_d = 1 curve.",
     "reproduced: t_p(80) > t_p(1) at every S2 where both peel first; partly: at more than half; "
     "else not", "peeltime.spec", rule_tp_order},
    {"crack_time_flat", "text",
     "The time for a vertical crack to complete, t_c, stays nearly constant as S2 falls from 0.2 "
     "toward the cross-over.",
     "reproduced: (max - min) / mean of t_c <= 10% over >= 3 crack-first points at t_d = 1, "
     "S2 <= 0.2; partly: <= 25%; else not", "peeltime.spec", rule_tc_flat},
    {"counts", "Fig. 3",
     "L = 80, H = 4, 8, 12: 9, 7 and 6 cracks in the dried film.",
     "reproduced: exactly (openings in the top row); partly: off by <= 3 in total; else not",
     "counts_H4/H8/H12.scene", rule_counts},
    {"counts_fewer_wider", "Fig. 3",
     "Thicker films have fewer, wider cracks.",
     "reproduced: the count falls and the mean top-row opening widens from H = 4 to 8 to 12; "
     "partly: one of the two; else not", "counts_H4/H8/H12.scene", rule_fewer_wider},
    {"crack_taper", "Fig. 3",
     "A crack's profile tapers from top to bottom or the reverse, depending on where it started.",
     "reproduced: openings wider at the top and others wider at the bottom, >= 80% wider on the "
     "side of their first break; partly: they taper otherwise; else not",
     "counts_H4/H8/H12.scene", rule_taper},
    {"slip_table", "table",
     "L = 20, H = 8, t_d 1..80, S2 0.04..0.07, slip vth = 1e-4 against none: the paper's "
     "outcome in each cell (cross-overs at S2 = 0.05 with slip, t_d = 75, and at 0.06, t_d "
     "30-31 with slip, 34-35 without).",
     "reproduced: >= 95% of the cells run agree (clayfilm score's cell rule); partly: >= 75%; "
     "else not", "table.spec", rule_slip_table},
    {"slip_crossover", "text",
     "Slip moves the cross-over: at t_d = 1 it lies at S2 0.06-0.065 with slip, 0.065-0.07 "
     "without.",
     "reproduced: both inside the paper's intervals; partly: both single steps, the slip one "
     "lower; else not", "crossover.spec", rule_slip_crossover},
    {"fast_solver", "ours",
     "(not the paper's: the check behind every row) The fast solver keeps the paper scheme's "
     "break history.",
     "reproduced: every run of paper/check.list agrees with solver = paper in its break history; "
     "partly: in outcome, times, breaks and counts; else not",
     "check.list", rule_solver},
};

const int paper_claim_count = (int)(sizeof paper_claims / sizeof paper_claims[0]);
