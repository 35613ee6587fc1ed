/* dump.h - state dumps: the full state of a run at one point, written by `clayfilm run SCENE
 * --dump-at T[:U] FILE` (the run stops there) and read by `clayfilm diff`, which names the
 * first node and field in which two dumps differ and by how many ulps. Every double is written
 * as its IEEE-754 bits (16 hex digits, what diff compares) and in decimal (%.17g, to read).
 *
 *     clayfilm dump 1
 *     scene: PATH                        the scene file, as given (not compared)
 *     L: 20
 *     H: 8
 *     timestep: 12                       the point: T
 *     update: 300                        U asked for (0: the end of timestep T)
 *     at_update: 300                     T's count where it was taken (include/clayfilm.h)
 *     updates: 123456                    the counters there, as the summary names them
 *     breaks: 3
 *     t_crack: 0
 *     t_peel: 0
 *     t_hcrack: 0
 *     hash: 0123456789abcdef             cf_state_hash there
 *     node,column,row,x_bits,x,y_bits,y  then (H + 1) L rows in the canonical order
 *     spring,a,b,natural_bits,natural,broken   then H (L - 1) + H L rows
 *     end
 */
#ifndef CF_DUMP_H
#define CF_DUMP_H

#define DUMP_MAGIC "clayfilm dump " /* the first line: this and DUMP_FORMAT */
#define DUMP_FORMAT 1

#include <stddef.h>
#include <stdint.h>

#include "clayfilm.h"

/* The counters of a dump, in the order of the file (dump_counter_names). */
enum { DUMP_TIMESTEP, DUMP_UPDATE, DUMP_AT_UPDATE, DUMP_UPDATES, DUMP_BREAKS, DUMP_T_CRACK,
       DUMP_T_PEEL, DUMP_T_HCRACK, DUMP_COUNTERS };
extern const char *const dump_counter_names[DUMP_COUNTERS];

/* A dump to take during a run. */
typedef struct dump_plan {
    const char *path, *scene_path;
    cf_capture capture;  /* its arrays malloc'ed */
    int L, H;
} dump_plan;

/* Parse "T" or "T:U" (T >= 1, U >= 1; T alone: the end of timestep T). 0, or -1. */
int dump_parse_point(const char *text, int *timestep, int64_t *update);

/* Ask sim for the capture at (timestep, update) of the run of scene s. 0, or -1 with err. */
int dump_begin(dump_plan *p, const char *path, int timestep, int64_t update,
               const char *scene_path, const cf_scene *s, cf_sim *sim, char *err,
               size_t errlen);

/* After every cf_step that returned CF_OK: 1 once the dump is written (the run stops), 0 while
 * its point is ahead, -1 with err when it cannot be written or the run passed the point
 * without reaching it (timestep T ended before U updates, or the run ended before T). */
int dump_after_step(dump_plan *p, const cf_sim *sim, char *err, size_t errlen);

void dump_free(dump_plan *p);

/* A dump read back: the doubles as their bits. */
typedef struct dump_state {
    char path[4096];
    int L, H, nodes, springs;
    int64_t counter[DUMP_COUNTERS];
    uint64_t hash;
    uint64_t *x, *y, *natural; /* malloc'ed */
    unsigned char *broken;
} dump_state;

/* Read path. 0, or -1 with "path:LINE: ..." in err (d freed). */
int dump_read(const char *path, dump_state *d, char *err, size_t errlen);
void dump_state_free(dump_state *d);

/* The double whose IEEE-754 bits these are. */
double dump_double(uint64_t bits);

#endif
