/* sweep_rows.h - a sweep's row files: run K's result as the one line of DIR/runs/K.csv (the
 * columns of results.csv, which has them under a header), written atomically once the run
 * ended, and read back with whether it is there for this very scene. */
#ifndef CF_SWEEP_ROWS_H
#define CF_SWEEP_ROWS_H

#include <stddef.h>
#include <stdio.h>

#include "sweep_spec.h"

/* What DIR/runs/K.csv holds for run K of a spec: a row counts only for the scene it was
 * computed from (its run number and scene id match), and a failed run's row is final too. */
typedef enum row_state { ROW_MISSING, ROW_STALE, ROW_OK, ROW_FAILED } row_state;

/* The columns as one line without its newline: `run`, the swept keys, the summary's CSV
 * fields (summary.h; one that has a swept key's name is result_NAME), `scene_id`. */
void sweep_header(const sweep *w, char *buf, size_t n);

/* Run `run` and write its row (a numerical failure is recorded as the row's status). An exit
 * code of exit_codes.h, after a message on stderr when not EXIT_CF_OK. */
int sweep_run_row(const sweep *w, const char *dir, long run);

/* The state of run `run`'s row; with line given, the row as read (without its newline). */
row_state sweep_row_read(const sweep *w, const char *dir, long run, char *line, size_t n,
                         char *status, char *outcome, size_t field_len);

/* 1 when run `run` has a final row (ok or failed) for this scene. */
int sweep_run_done(const sweep *w, const char *dir, long run);

#endif
