/* trace_run.h - the trace and the dump of one `clayfilm run` (--trace FILE, --trace-every N,
 * --trace-from T, --dump-at T[:U] FILE): what the run loop calls before its first cf_step, after
 * each, and at its end, so that it needs to know nothing of trace.c and dump.c. */
#ifndef CF_TRACE_RUN_H
#define CF_TRACE_RUN_H

#include <stddef.h>
#include <stdint.h>

#include "clayfilm.h"
#include "dump.h"
#include "trace.h"

/* What the command line asked for: NULL paths for neither. */
typedef struct trace_request {
    const char *trace_path;
    long every, from;             /* --trace-every (0: timesteps only), --trace-from */
    const char *dump_path;
    int dump_timestep;            /* --dump-at T[:U] */
    int64_t dump_update;          /* 0: the end of timestep T */
} trace_request;

typedef struct trace_run {
    const trace_request *req;
    trace_plan trace;
    dump_plan dump;
    int tracing, dumping;
} trace_run;

/* Open the trace, ask for the dump. EXIT_CF_OK, or the exit code with the message in err. */
int trace_run_begin(trace_run *t, const trace_request *req, const char *scene_path,
                    const cf_scene *s, cf_sim *sim, char *err, size_t errlen);

/* After each cf_step (st its status): the timestep's records, and the dump once its point is
 * passed (*stop = 1: the dump is written and the run stops). EXIT_CF_OK, or the exit code with
 * the message in err. */
int trace_run_after_step(trace_run *t, cf_sim *sim, cf_status st, int *stop, char *err,
                         size_t errlen);

/* The end of the run (st: its status, CF_OK or the numerical fault it ended with; stopped: by
 * the dump): the trace is put in place. EXIT_CF_OK, or EXIT_CF_OUTPUT with the message in err.
 * Frees everything. */
int trace_run_end(trace_run *t, const cf_sim *sim, cf_status st, int stopped, char *err,
                  size_t errlen);

/* A run given up for another reason (a trace, dump or checkpoint that could not be written, a
 * dump point never reached): the trace file is left as it was. Frees everything; after
 * trace_run_begin, whatever it returned, one of the two must be called. */
void trace_run_abort(trace_run *t);

#endif
