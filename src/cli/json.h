/* json.h - the run summary as one JSON object (the keys of report_summary, same meaning):
 *   {"scene": "PATH", "status": "ok", "version": "0.1.0", "outcome": "crack", "t_crack": 5,
 *    ..., "widths": [2.809898...], "steps": 159, "updates": 2409132, "fmax": 0.0113...,
 *    "hash": "0x64ea3be28abc2626"}
 * Integers as integers, reals with %.17g (they read back to the same double), the 64-bit hash
 * as a hex string (a JSON number would lose bits in most readers). */
#ifndef CF_JSON_H
#define CF_JSON_H

#include <stdio.h>

#include "clayfilm.h"

/* Returns 0, or -1 on a stream error. */
int json_write_summary(FILE *f, const char *scene_path, const cf_sim *sim);

/* s as a JSON string literal, with quotes, backslashes and control characters escaped. */
void json_write_string(FILE *f, const char *s);

#endif
