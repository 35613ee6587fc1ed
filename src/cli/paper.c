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
