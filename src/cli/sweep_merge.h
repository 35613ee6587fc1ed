/* sweep_merge.h - `clayfilm merge`: a sweep's rows into its tables and figures. DIR/results.csv
 * holds every row in run order under the header (sweep_rows.h); DIR/phase.txt the outcome of
 * each run as one letter (c crack, p peel, b both, n none, E failed or of another spec,
 * ? missing) with the keys before the last swept key as rows and that key's values as columns,
 * and where along a row the outcome changes; DIR/phase.svg the same table as a picture
 * (figure_phase.h) and DIR/times.svg the completion times (figure_times.h). The four are
 * written even when runs are missing, so that a partial sweep can be looked at. */
#ifndef CF_SWEEP_MERGE_H
#define CF_SWEEP_MERGE_H

#include "sweep_spec.h"

/* EXIT_CF_OK when every run has an ok row; EXIT_CF_NUMERIC when one is missing, failed or of
 * another spec (the files are written all the same); EXIT_CF_OUTPUT when a file could not be
 * written (none is replaced then). */
int sweep_merge(const sweep *w, const char *dir);

#endif
