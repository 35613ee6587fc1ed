/* sweep_spec.h - a sweep's spec read into its grid (the format and the numbering of runs are in
 * sweep.h): the keys with their values, the scene of each run, and the id of that scene that
 * a row carries. */
#ifndef CF_SWEEP_SPEC_H
#define CF_SWEEP_SPEC_H

#include <stddef.h>
#include <stdint.h>

#include "clayfilm.h"
#include "sweep.h"

typedef struct sweep_key {
    char name[SWEEP_MAX_VALUE_LEN];
    int line;
    int count;
    char values[SWEEP_MAX_VALUES][SWEEP_MAX_VALUE_LEN];
} sweep_key;

typedef struct sweep {
    const char *spec;
    int nkeys;
    long runs;
    sweep_key keys[SWEEP_MAX_KEYS];
} sweep;

/* Read the spec at path into *w (about 8 MB: allocate it), checking every value and every
 * run's scene. 0, or -1 with "path:LINE: key 'K': ..." in err. */
int sweep_load(sweep *w, const char *path, char *err, size_t errlen);

/* Index of key i's value in run `run`: mixed radix, the last key fastest. */
int sweep_value_index(const sweep *w, int i, long run);

/* Key i's value in run `run`. */
const char *sweep_value(const sweep *w, int i, long run);

/* 1 when key i takes more than one value (it is a column of the rows). */
int sweep_swept(const sweep *w, int i);

/* The last swept key (the columns of the phase table), or -1 when none is. */
int sweep_last_swept(const sweep *w);

/* The scene of run `run`: the defaults, then each key's value. 0, or -1 with err set. */
int sweep_scene(const sweep *w, long run, cf_scene *s, char *err, size_t errlen);

/* FNV-1a 64 of "key=value\n" for every key of the run, in spec order: identifies the scene a
 * row came from. */
uint64_t sweep_scene_id(const sweep *w, long run);

#endif
