/* json.h - text as a JSON string literal, for the CLI's JSON outputs (the summary, summary.h;
 * the score, score.h). JSON must be valid UTF-8, and a scene path may hold any bytes. */
#ifndef CF_JSON_H
#define CF_JSON_H

#include <stdio.h>

/* s with its quotes, backslashes and control characters escaped; valid UTF-8 passes through,
 * any other byte becomes \ufffd. */
void json_write_string(FILE *f, const char *s);

#endif
