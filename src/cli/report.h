/* report.h - the break history of a finished run as CSV (its summary: summary.h). */
#ifndef CF_REPORT_H
#define CF_REPORT_H

#include <stdio.h>

#include "clayfilm.h"

/* events.csv: header `timestep,kind,spring,i,j,strain,updates`, one row per break, oldest first;
 * kind is h/v/a, (i,j) is node a = j*L + i of the spring (L of the scene). Returns 0, or -1 on
 * a stream error. */
int report_events(FILE *f, const cf_sim *sim, int L);

#endif
