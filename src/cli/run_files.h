/* run_files.h - everything `clayfilm run --out DIR` writes, all or nothing (output.h):
 *   summary.txt      the key: value summary, then the exact scene (a valid scene file)
 *   summary.json     the same summary as one JSON object (json.h)
 *   events.csv       one row per broken spring (report.h)
 *   nodes.csv, springs.csv, final.lammpstrj   the final state (state_files.h)
 *   final.svg        a picture of the final state (svg.h)
 *   step_<T>.svg     a picture at each timestep T of --snapshots that the run reached
 * Every file is complete on disk before any old one is replaced. */
#ifndef CF_RUN_FILES_H
#define CF_RUN_FILES_H

#include <stddef.h>

#include "clayfilm.h"
#include "figure_snapshots.h"

/* snaps may be NULL. Returns 0, or -1 with a message in err (nothing replaced). A snapshot
 * timestep the run did not reach (it ended before) is reported on stderr and skipped; main.c
 * refuses, before the run, timesteps before the checkpoint of a --resume. */
int run_files_write(const char *dir, const char *scene_path, const cf_scene *s, const cf_sim *sim,
                    const snap_set *snaps, char *err, size_t errlen);

#endif
