/* figure_strip.h - `clayfilm strip OUT.svg RUNDIR...`: the final films of several finished runs
 * (each RUNDIR written by `clayfilm run --out RUNDIR`; its nodes.csv and springs.csv are read)
 * stacked in one SVG picture with one legend, e.g. H = 4, 8, 12 side by side in time. */
#ifndef CF_FIGURE_STRIP_H
#define CF_FIGURE_STRIP_H

#define STRIP_MAX_RUNS 64

/* argv[1] is "strip". Returns an exit code of exit_codes.h. */
int strip_main(int argc, char **argv);

#endif
