/* paper_phase.c - the phase grid and its boundary (paper_phase.h). */
#include "paper_phase.h"

#include <string.h>

#include "paper.h"

void phase_init(phase_grid *g, const int *td, int ntd)
{
    memset(g, 0, sizeof *g);
    g->ntd = ntd < PHASE_MAX_TD ? ntd : PHASE_MAX_TD;
    if (g->ntd > 0) memcpy(g->td, td, (size_t)g->ntd * sizeof td[0]);
}

int phase_add(phase_grid *g, int slip, double S2, int td, unsigned outcome)
{
    int c, r, s, t;
    for (c = 0; c < g->ntd && g->td[c] != td; c++) {}
    if (c == g->ntd || slip < 0 || slip >= PHASE_SLIPS) return 0;
    for (r = 0; r < g->nS2 && g->S2[r] < S2; r++) {}
    if (r == g->nS2 || g->S2[r] != S2) {
        if (g->nS2 == PHASE_MAX_S2) return -1;
        for (s = 0; s < PHASE_SLIPS; s++)
            for (t = g->nS2; t > r; t--) memcpy(g->cell[s][t], g->cell[s][t - 1], sizeof g->cell[s][t]);
        for (s = 0; s < PHASE_SLIPS; s++) memset(g->cell[s][r], PHASE_MISSING, sizeof g->cell[s][r]);
        for (t = g->nS2; t > r; t--) g->S2[t] = g->S2[t - 1];
        g->S2[r] = S2;
        g->nS2++;
    }
    if (g->cell[slip][r][c] == PHASE_MISSING) g->cell[slip][r][c] = (unsigned char)outcome;
    return 0;
}

void phase_walk_points(const unsigned *outcome, const double *pos, int n, phase_walk *w)
{
    int i, last = -1; /* the last peel or crack */
    memset(w, 0, sizeof *w);
    for (i = 0; i < n; i++) {
        if (outcome[i] != PAPER_PEEL && outcome[i] != PAPER_CRACK) continue;
        if (last >= 0 && outcome[last] != outcome[i]) {
            if (outcome[i] == PAPER_CRACK) {
                if (!w->steps) w->low = pos[last], w->high = pos[i];
                w->steps++;
            } else {
                w->reversals++;
            }
        }
        last = i;
    }
}

void phase_walk_column(const phase_grid *g, int slip, int c, phase_walk *w)
{
    unsigned o[PHASE_MAX_S2];
    int r;
    for (r = 0; r < g->nS2; r++) o[r] = g->cell[slip][r][c];
    phase_walk_points(o, g->S2, g->nS2, w);
}

void phase_walk_row(const phase_grid *g, int slip, int r, phase_walk *w)
{
    unsigned o[PHASE_MAX_TD];
    double pos[PHASE_MAX_TD];
    int c;
    for (c = 0; c < g->ntd; c++) o[c] = g->cell[slip][r][c], pos[c] = g->td[c];
    phase_walk_points(o, pos, g->ntd, w);
}

int phase_boundary(const phase_grid *g, int slip, int c, double *S2)
{
    phase_walk w;
    phase_walk_column(g, slip, c, &w);
    if (w.steps != 1 || w.reversals) return 0;
    *S2 = (w.low + w.high) / 2;
    return 1;
}
