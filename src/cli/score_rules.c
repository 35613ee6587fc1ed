/* score_rules.c - how a score_state is scored against the paper (the rules are stated in
 * score.h and docs/reproduction.md, "How the score is computed"). */
#include "score.h"

#include <stdio.h>
#include <string.h>

int score_agrees(const score_seen *seen, unsigned accept)
{
    if (!seen->present) return 0;
    switch (seen->outcome) {
    case SCORE_PEEL: return (accept & PAPER_PEEL) != 0;
    case SCORE_CRACK: return (accept & PAPER_CRACK) != 0;
    case SCORE_BOTH: return (accept & PAPER_BOTH) != 0;
    default: return 0; /* none, or a failed run: the paper always names an outcome */
    }
}

int score_table_row_agree(const score_table *t, int row)
{
    const double vth = paper_table_vth[row / PAPER_S2_COUNT], S2 = paper_table_S2[row % PAPER_S2_COUNT];
    int c, agree = 0;
    for (c = 0; c < PAPER_TABLE_TDS; c++)
        agree += score_agrees(&t->cell[row][c], paper_table_accepts(vth, S2, PAPER_TD_FIRST + c));
    return agree;
}

void score_table_totals(const score_table *t, int *present, int *agree)
{
    int r, c;
    *present = *agree = 0;
    for (r = 0; r < PAPER_TABLE_ROWS; r++) {
        for (c = 0; c < PAPER_TABLE_TDS; c++) *present += t->cell[r][c].present;
        *agree += score_table_row_agree(t, r);
    }
}

void score_crossover_rule(const score_point *p, int n, const paper_crossover *paper,
                          score_transitions *out)
{
    int i, last = -1; /* index of the last peel or crack seen */
    memset(out, 0, sizeof *out);
    for (i = 0; i < n; i++) {
        const score_outcome o = p[i].seen.outcome;
        if (o != SCORE_PEEL && o != SCORE_CRACK) continue;
        if (last >= 0 && p[last].seen.outcome != o) {
            if (o == SCORE_CRACK) {
                out->cross_low[out->crossings] = p[last].S2;
                out->cross_high[out->crossings++] = p[i].S2;
            } else {
                out->rev_low[out->reversals] = p[last].S2;
                out->rev_high[out->reversals++] = p[i].S2;
            }
        }
        last = i;
    }
    out->inside = out->crossings == 1 && out->reversals == 0 &&
                  out->cross_low[0] >= paper->S2_peel && out->cross_high[0] <= paper->S2_crack;
}

void score_counts_totals(const score_counts *c, int *scored, long *abs_error, int *exact)
{
    int k;
    *scored = 0;
    *abs_error = 0;
    *exact = 1;
    for (k = 0; k < PAPER_COUNT_COUNT; k++) {
        const score_seen *f = &c->film[k];
        long d;
        if (!f->present || f->outcome == SCORE_FAILED) {
            *exact = 0;
            continue;
        }
        d = f->count - paper_counts[k].cracks;
        *abs_error += d < 0 ? -d : d;
        *exact &= d == 0;
        (*scored)++;
    }
}

static void add(score_verdict_t *v, const char *text)
{
    if (v->reasons < SCORE_MAX_REASONS)
        snprintf(v->reason[v->reasons++], sizeof v->reason[0], "%s", text);
}

void score_verdict(const score_state *s, score_verdict_t *v)
{
    char text[256];
    int k;
    v->reasons = 0;
    if (!s->table.path) add(v, "no table scored");
    else {
        int present, agree;
        score_table_totals(&s->table, &present, &agree);
        if (agree * 100 < PAPER_TABLE_AGREE_PERCENT * PAPER_TABLE_CELLS) {
            snprintf(text, sizeof text, "table %d of %d cells (%.1f%%, below %d%%)", agree,
                     PAPER_TABLE_CELLS, 100.0 * agree / PAPER_TABLE_CELLS,
                     PAPER_TABLE_AGREE_PERCENT);
            add(v, text);
        }
    }
    if (!s->crossover.path) add(v, "no cross-over scored");
    else
        for (k = 0; k < PAPER_CROSSOVER_COUNT; k++) {
            static score_transitions tr; /* static: the intervals are too large for the stack */
            score_crossover_rule(s->crossover.point[k], s->crossover.n[k], &paper_crossovers[k],
                                 &tr);
            if (tr.inside) continue;
            if (!s->crossover.n[k])
                snprintf(text, sizeof text, "cross-over vth=%s: no rows", paper_table_vth_label[k]);
            else if (tr.crossings == 1 && tr.reversals == 0)
                snprintf(text, sizeof text, "cross-over vth=%s at %g..%g, outside the paper's "
                         "%g..%g", paper_table_vth_label[k], tr.cross_low[0], tr.cross_high[0],
                         paper_crossovers[k].S2_peel, paper_crossovers[k].S2_crack);
            else
                snprintf(text, sizeof text, "cross-over vth=%s: %s (paper %g..%g)",
                         paper_table_vth_label[k], tr.crossings ? "not monotone" : "none found",
                         paper_crossovers[k].S2_peel, paper_crossovers[k].S2_crack);
            add(v, text);
        }
    if (!s->counts.files) add(v, "no counts scored");
    else {
        int scored, exact;
        long error;
        score_counts_totals(&s->counts, &scored, &error, &exact);
        if (!exact) {
            snprintf(text, sizeof text, "counts %s (%d of %d films, off by %ld in total)",
                     scored < PAPER_COUNT_COUNT ? "incomplete" : "not exact", scored,
                     PAPER_COUNT_COUNT, error);
            add(v, text);
        }
    }
    v->reproduced = v->reasons == 0;
}
