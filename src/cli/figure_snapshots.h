/* figure_snapshots.h - `run --snapshots 0,5,20`: copies of the film at chosen timesteps, kept in
 * memory during the run and written as DIR/step_<T>.svg with the run's other files (so a failed
 * run writes none of them). Timestep T means the state after timestep T's relaxation and
 * breaking; T = 0 is the film before the first timestep. */
#ifndef CF_FIGURE_SNAPSHOTS_H
#define CF_FIGURE_SNAPSHOTS_H

#include "clayfilm.h"
#include "film_data.h"

#define SNAP_MAX 64

typedef struct snap_set {
    int count;                  /* timesteps asked for, increasing, no repeats */
    int steps[SNAP_MAX];
    int taken[SNAP_MAX];        /* 1 once film[i] holds the state of steps[i] */
    film_data film[SNAP_MAX];
    int failed;                 /* 1 if a copy ran out of memory */
} snap_set;

/* Parse "T1,T2,..." (integers in [0, 100000000], any order, repeats allowed) into s (if not
 * NULL). Returns 0, or -1 when the list is malformed or longer than SNAP_MAX. */
int snap_parse(snap_set *s, const char *text);

/* Before the first timestep and after each: copy the film if its timestep is asked for. */
void snap_take(snap_set *s, const cf_sim *sim, const char *label);

void snap_free(snap_set *s);

#endif
