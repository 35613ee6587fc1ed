/* sweep.h - parameter sweeps: a grid of independent runs from one spec file, run locally in
 * parallel, listed as one command per line (GNU parallel) or as a SLURM job array, each writing
 * one CSV row; and the merge of the rows into a results table and a phase table.
 *
 * A sweep spec is a scene file in which any value may be a list: `S2 = 0.04, 0.05, 0.06` or an
 * integer range `td = 1..80` (or `1..80:5` with a step). Runs are numbered 0..N-1 with the last
 * swept key varying fastest. Run K writes DIR/runs/K.csv (written to a temporary file, then
 * renamed); a run whose file exists is done, so a rerun or a resume is a no-op for it. A spec
 * that sets no key is an error (its one run would be the default scene).
 *
 * The jobs, a file each: the spec and its grid (sweep_spec.c), the row files (sweep_rows.c),
 * the local process pool (sweep_pool.c), the job lists for GNU parallel and SLURM
 * (sweep_jobs.c), the merge into tables (sweep_merge.c) and its figures (figure_phase.c,
 * figure_times.c); this command line in sweep.c. */
#ifndef CF_SWEEP_H
#define CF_SWEEP_H

#define SWEEP_MAX_KEYS 32      /* keys in a spec */
#define SWEEP_MAX_VALUES 4096  /* values of one key after expansion */
#define SWEEP_MAX_VALUE_LEN 64 /* characters of one value */
#define SWEEP_MAX_RUNS 10000000

/* `clayfilm sweep ...` and `clayfilm merge ...`: argv[1] is "sweep" or "merge". Returns an exit
 * code of exit_codes.h. */
int sweep_main(int argc, char **argv);

#endif
