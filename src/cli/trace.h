/* trace.h - trace files: the state hash of a run after every timestep and, with --trace-every
 * N, every N updates inside its relaxations (include/clayfilm.h, TRACING), written by
 * `clayfilm run SCENE --trace FILE` and read by `clayfilm diff`, which names the first point at
 * which two runs part. Two builds that trace the same scene write the same bytes but for the
 * scene line, until they part.
 *
 *     clayfilm trace 1
 *     scene: PATH                  the scene file, as given (not compared)
 *     every: N                     0: the timesteps' ends only
 *     from: F                      no record before timestep F (--trace-from; 0: from the start)
 *     timestep,update,at,hash
 *     0,0,start,HASH               the state the run starts from (a checkpoint's T on --resume)
 *     1,100,relax,HASH             inside timestep 1, once its count reached 100
 *     1,250,step,HASH              the end of timestep 1 (its breaks done), after 250 updates
 *     ...
 *     end: ok                      or "end: STATUS at timestep T" for a run that failed,
 *                                  "end: stopped at timestep T" for one cut short (--dump-at)
 *
 * HASH is cf_state_hash as 16 lower-case hex digits. A file is written to a temporary name and
 * renamed when the run ends (output.c), also when it ends with a numerical fault: the trace up
 * to the fault is what a diverging port needs. */
#ifndef CF_TRACE_FILE_H
#define CF_TRACE_FILE_H

#include <stdint.h>
#include <stdio.h>

#include "clayfilm.h"
#include "lines.h"
#include "output.h"

#define TRACE_MAGIC "clayfilm trace " /* the first line: this and TRACE_FORMAT */
#define TRACE_FORMAT 1

/* Where a record was taken. */
typedef enum trace_at { TRACE_START = 0, TRACE_RELAX = 1, TRACE_STEP = 2 } trace_at;

typedef struct trace_record {
    long timestep;
    int64_t update;  /* the timestep's count (TRACE_STEP: the updates it took; TRACE_START: 0) */
    trace_at at;
    uint64_t hash;
    long line;       /* where it was read (trace_next) */
} trace_record;

/* The trace of a run being written. */
typedef struct trace_plan {
    out_file out;
    char dir[OUT_PATH_MAX];
    int64_t every;
    long from;
    cf_trace_record *buffer; /* malloc'ed: the core fills it during each cf_step */
    size_t capacity;
    int64_t step_start;      /* the run's updates before the timestep being taken */
} trace_plan;

/* Open the trace at path and write its header and the start record of sim (made from scene s,
 * read from scene_path); every = 0: the timesteps' ends only; records from timestep `from` on.
 * 0, or -1 with the message in err (nothing is left behind). */
int trace_begin(trace_plan *p, const char *path, long every, long from, const char *scene_path,
                const cf_scene *s, cf_sim *sim, char *err, size_t errlen);

/* After every cf_step: the records the core made in it, then the timestep's end when it
 * returned CF_OK. 0, or -1 with the message in err (a write error, or a buffer the timestep
 * filled: the records past it are lost, so the trace is given up). */
int trace_after_step(trace_plan *p, cf_sim *sim, cf_status st, char *err, size_t errlen);

/* The end line (st: how the run ended; stopped: cut short at the --dump-at point), then the
 * file in place. 0, or -1 with err. */
int trace_end(trace_plan *p, const cf_sim *sim, cf_status st, int stopped, char *err,
              size_t errlen);

/* Remove what trace_begin left if trace_end was not reached; free the buffer (safe after
 * trace_end, and on a zeroed plan). */
void trace_free(trace_plan *p);

/* A trace file being read, one record at a time. */
typedef struct trace_reader {
    lines in;
    int64_t every;
    long from;
    trace_record start;
    char end[256];  /* the end line's text after "end: ", once read ("" before) */
} trace_reader;

/* Open path and read its header and start record. 0, or -1 with "path:LINE: ..." in err. */
int trace_open(trace_reader *r, const char *path, char *err, size_t errlen);

/* The next record: 1, 0 at the end line (r->end then holds it), -1 with "path:LINE: ..." in
 * err. */
int trace_next(trace_reader *r, trace_record *rec, char *err, size_t errlen);

void trace_close(trace_reader *r);

/* "relax" for TRACE_RELAX, ... */
const char *trace_at_name(trace_at at);

#endif
