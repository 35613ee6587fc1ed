/* paper_phase.h - the phase diagram of the paper's Fig. 2 as data: the outcome of each cell
 * (vth, S2, t_d) of one or more sweeps, and the boundary between peeling first (phase I) and
 * cracking first (phase II).
 *
 * The boundary at one t_d: walk the column in increasing S2, passing over the cells that neither
 * peel nor crack (both, none, failed, missing); the boundary is defined when the column has
 * exactly one step from a peel to a crack and no step back (the cross-over rule of `clayfilm
 * score`), and lies midway between the two S2 of that step. The same walk along a row (constant
 * S2, increasing t_d) finds the transition with t_d. */
#ifndef CF_PAPER_PHASE_H
#define CF_PAPER_PHASE_H

#define PHASE_MAX_S2 64
#define PHASE_MAX_TD 128
#define PHASE_SLIPS 2 /* vth = 1e-4 (index 0) and inf (1), as paper.h orders them */

/* Cell outcomes: the PAPER_PEEL, PAPER_CRACK, PAPER_BOTH bits of paper.h, PHASE_NONE (neither
 * completed, or a failed run) or PHASE_MISSING (not run). */
#define PHASE_NONE 8
#define PHASE_MISSING 0

typedef struct phase_grid {
    int nS2, ntd;
    double S2[PHASE_MAX_S2];      /* increasing */
    int td[PHASE_MAX_TD];         /* increasing */
    unsigned char cell[PHASE_SLIPS][PHASE_MAX_S2][PHASE_MAX_TD];
} phase_grid;

/* One step found by a walk: the peel at `low` and the crack at `high`. */
typedef struct phase_walk {
    int steps, reversals;         /* peel -> crack steps, crack -> peel steps */
    double low, high;             /* the first peel -> crack step */
} phase_walk;

/* Empty grid with the given t_d columns (increasing, at most PHASE_MAX_TD). */
void phase_init(phase_grid *g, const int *td, int ntd);

/* Record one run; a t_d that is not a column is ignored (returns 0), a new S2 is inserted in
 * order. -1 when the grid has no room for another S2. A cell recorded twice keeps the first. */
int phase_add(phase_grid *g, int slip, double S2, int td, unsigned outcome);

/* The walk of column c (increasing S2) or of row r (increasing t_d). */
void phase_walk_column(const phase_grid *g, int slip, int c, phase_walk *w);
void phase_walk_row(const phase_grid *g, int slip, int r, phase_walk *w);

/* 1 and the boundary S2 of column c when it is defined, else 0. */
int phase_boundary(const phase_grid *g, int slip, int c, double *S2);

/* The walk over n outcomes at positions pos[] (increasing): the rule the three above share. */
void phase_walk_points(const unsigned *outcome, const double *pos, int n, phase_walk *w);

#endif
