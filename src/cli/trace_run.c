/* trace_run.c - the trace and the dump of one run (trace_run.h). */
#include "trace_run.h"

#include <inttypes.h>
#include <stdio.h>
#include <string.h>

#include "exit_codes.h"

int trace_run_begin(trace_run *t, const trace_request *req, const char *scene_path,
                    const cf_scene *s, cf_sim *sim, char *err, size_t errlen)
{
    memset(t, 0, sizeof *t);
    t->req = req;
    if (req->trace_path) {
        if (trace_begin(&t->trace, req->trace_path, req->every, req->from, scene_path, s, sim,
                        err, errlen))
            return EXIT_CF_OUTPUT;
        t->tracing = 1;
    }
    if (req->dump_path) {
        if (dump_begin(&t->dump, req->dump_path, req->dump_timestep, req->dump_update,
                       scene_path, s, sim, err, errlen))
            return EXIT_CF_INPUT;
        t->dumping = 1;
    }
    return EXIT_CF_OK;
}

int trace_run_after_step(trace_run *t, cf_sim *sim, cf_status st, int *stop, char *err,
                         size_t errlen)
{
    int got;
    *stop = 0;
    if (t->tracing && trace_after_step(&t->trace, sim, st, err, errlen)) return EXIT_CF_OUTPUT;
    if (!t->dumping || st != CF_OK) return EXIT_CF_OK;
    got = dump_after_step(&t->dump, sim, err, errlen);
    if (got < 0) return t->dump.capture.taken ? EXIT_CF_OUTPUT : EXIT_CF_INPUT;
    if (got > 0) {
        *stop = 1;
        printf("dump: %s (timestep %d, update %" PRId64 ")\n", t->req->dump_path,
               t->dump.capture.timestep, t->dump.capture.at_update);
    }
    return EXIT_CF_OK;
}

int trace_run_end(trace_run *t, const cf_sim *sim, cf_status st, int stopped, char *err,
                  size_t errlen)
{
    int code = EXIT_CF_OK;
    if (t->tracing && trace_end(&t->trace, sim, st, stopped, err, errlen)) code = EXIT_CF_OUTPUT;
    trace_run_abort(t);
    return code;
}

void trace_run_abort(trace_run *t)
{
    trace_free(&t->trace);
    dump_free(&t->dump);
    t->tracing = t->dumping = 0;
}
