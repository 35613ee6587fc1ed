/* trace.c - trace files (format in trace.h): written during a run from the records the core
 * leaves in the buffer it was handed, and read back one record at a time, so that a diff of
 * two traces of any length needs the memory of two lines. */
#define _POSIX_C_SOURCE 200809L
#include "trace.h"

#include <errno.h>
#include <inttypes.h>
#include <stdlib.h>
#include <string.h>

#include "lines.h"

#define TRACE_HEADER "timestep,update,at,hash"
/* Records one timestep may leave before the core reports the rest as lost: 24 MiB of them. */
#define TRACE_MAX_BUFFER ((size_t)1 << 20)

static const char *const at_names[] = {"start", "relax", "step"};

const char *trace_at_name(trace_at at) { return at_names[at]; }

static void put(FILE *f, long timestep, int64_t update, trace_at at, uint64_t hash)
{
    fprintf(f, "%ld,%" PRId64 ",%s,%016" PRIx64 "\n", timestep, update, at_names[at], hash);
}

/* The buffer one timestep can fill: each of its relaxations (one, or one more per break under
 * breaks = until_stable) makes at most max_updates / every + 1 records. */
static size_t buffer_records(const cf_scene *s, int springs, int64_t every)
{
    const double per_relax = (double)(s->max_updates / every) + 1.0;
    const double relaxations = s->breaks == CF_BREAK_UNTIL_STABLE ? (double)springs + 1.0 : 1.0;
    const double n = per_relax * relaxations;
    return n < (double)TRACE_MAX_BUFFER ? (size_t)n : TRACE_MAX_BUFFER;
}

int trace_begin(trace_plan *p, const char *path, long every, long from, const char *scene_path,
                const cf_scene *s, cf_sim *sim, char *err, size_t errlen)
{
    const char *name;
    cf_result r;
    memset(p, 0, sizeof *p);
    if (out_split_path(path, "trace", p->dir, &name, err, errlen)) return -1;
    p->every = every;
    p->from = from;
    if (every > 0) {
        p->capacity = buffer_records(s, cf_spring_count(sim), every);
        p->buffer = malloc(p->capacity * sizeof *p->buffer);
        if (!p->buffer) {
            snprintf(err, errlen, "trace '%s': cannot allocate a buffer of %lu records", path,
                     (unsigned long)p->capacity);
            return -1;
        }
    }
    if (out_open(&p->out, p->dir, name, err, errlen)) {
        trace_free(p);
        return -1;
    }
    /* A path with a newline would break the header line. */
    if (strchr(scene_path, '\n')) scene_path = "<scene>";
    fprintf(p->out.f, "%s%d\nscene: %s\nevery: %ld\nfrom: %ld\n%s\n", TRACE_MAGIC, TRACE_FORMAT,
            scene_path, every, from, TRACE_HEADER);
    cf_result_get(sim, &r);
    put(p->out.f, r.steps, 0, TRACE_START, r.hash);
    p->step_start = r.updates;
    /* The records start with the timestep `from` (or the first the run takes). */
    if (every > 0 && r.steps + 1 >= from) cf_trace_set(sim, p->buffer, p->capacity, every);
    return 0;
}

int trace_after_step(trace_plan *p, cf_sim *sim, cf_status st, char *err, size_t errlen)
{
    size_t n = 0, i;
    uint64_t lost = 0;
    const cf_trace_record *rec = cf_trace_take(sim, &n, &lost);
    cf_result r;
    cf_result_get(sim, &r);
    if (lost) {
        snprintf(err, errlen, "trace: timestep %d made more than %lu records (%" PRIu64
                 " lost): trace it with a larger --trace-every", r.steps,
                 (unsigned long)p->capacity, lost);
        return -1;
    }
    for (i = 0; i < n; i++) put(p->out.f, rec[i].timestep, rec[i].update, TRACE_RELAX, rec[i].hash);
    if (st == CF_OK && r.steps >= p->from)
        put(p->out.f, r.steps, r.updates - p->step_start, TRACE_STEP, r.hash);
    p->step_start = r.updates;
    if (p->every > 0 && r.steps + 1 == p->from)
        cf_trace_set(sim, p->buffer, p->capacity, p->every);
    if (ferror(p->out.f)) {
        snprintf(err, errlen, "cannot write the trace '%s': %s", p->out.tmp, strerror(errno));
        return -1;
    }
    return 0;
}

int trace_end(trace_plan *p, const cf_sim *sim, cf_status st, int stopped, char *err,
              size_t errlen)
{
    cf_result r;
    cf_result_get(sim, &r);
    if (st != CF_OK) fprintf(p->out.f, "end: %s at timestep %d\n", cf_status_name(st), r.steps);
    else if (stopped) fprintf(p->out.f, "end: stopped at timestep %d\n", r.steps);
    else fprintf(p->out.f, "end: ok\n");
    if (out_finish(&p->out, err, errlen) || out_commit(&p->out, p->dir, err, errlen)) return -1;
    return 0;
}

void trace_free(trace_plan *p)
{
    out_abort(&p->out);
    free(p->buffer);
    p->buffer = NULL;
}

/* ---- reading ---------------------------------------------------------------------------- */

/* One record line: "T,U,AT,HASH". */
static int parse_record(lines *r, trace_record *rec, char *err, size_t errlen)
{
    char *f[4] = {0}, *p = r->text;
    long long v;
    unsigned long long h;
    int i, a;
    for (i = 0; i < 4; i++) {
        f[i] = p;
        p = strchr(p, ',');
        if (i < 3 && !p) break;
        if (p) *p++ = '\0';
    }
    if (i < 4 || p)
        return lines_error(r, err, errlen, "expected 4 fields: %s", TRACE_HEADER);
    if (lines_whole(f[0], 100000000, &v))
        return lines_error(r, err, errlen, "timestep '%s': a whole number in 0..100000000", f[0]);
    rec->timestep = (long)v;
    if (lines_whole(f[1], INT64_MAX, &v))
        return lines_error(r, err, errlen, "update '%s': a whole number", f[1]);
    rec->update = (int64_t)v;
    for (a = 0; a < 3 && strcmp(f[2], at_names[a]); a++) continue;
    if (a == 3) return lines_error(r, err, errlen, "at '%s': start, relax or step", f[2]);
    rec->at = (trace_at)a;
    if (lines_hex64(f[3], &h))
        return lines_error(r, err, errlen, "hash '%s': 16 lower-case hex digits", f[3]);
    rec->hash = (uint64_t)h;
    return 0;
}

int trace_open(trace_reader *r, const char *path, char *err, size_t errlen)
{
    lines *in = &r->in;
    long long v;
    int got;
    memset(r, 0, sizeof *r);
    if (lines_open(in, path, err, errlen)) return -1;
    got = lines_next(in, err, errlen);
    if (got < 0) goto fail;
    if (got == 0 || strncmp(in->text, TRACE_MAGIC, strlen(TRACE_MAGIC)) ||
        lines_whole(in->text + strlen(TRACE_MAGIC), 1000, &v) || v != TRACE_FORMAT) {
        in->line = 1;
        lines_error(in, err, errlen, "not a clayfilm trace (its first line is '%s%d')",
                    TRACE_MAGIC, TRACE_FORMAT);
        goto fail;
    }
    if ((got = lines_next(in, err, errlen)) <= 0 || strncmp(in->text, "scene: ", 7)) {
        if (got >= 0) lines_error(in, err, errlen, "expected 'scene: PATH'");
        goto fail;
    }
    if (lines_number(in, "every", 1000000000, &v, err, errlen)) goto fail;
    r->every = (int64_t)v;
    if (lines_number(in, "from", 100000000, &v, err, errlen)) goto fail;
    r->from = (long)v;
    if ((got = lines_next(in, err, errlen)) <= 0 || strcmp(in->text, TRACE_HEADER)) {
        if (got >= 0) lines_error(in, err, errlen, "expected the header %s", TRACE_HEADER);
        goto fail;
    }
    if ((got = lines_next(in, err, errlen)) <= 0) {
        if (got == 0) lines_error(in, err, errlen, "truncated: expected the start record");
        goto fail;
    }
    if (parse_record(in, &r->start, err, errlen)) goto fail;
    if (r->start.at != TRACE_START || r->start.update != 0) {
        lines_error(in, err, errlen, "the first record must be the start: T,0,start,HASH");
        goto fail;
    }
    return 0;
fail:
    trace_close(r);
    return -1;
}

int trace_next(trace_reader *r, trace_record *rec, char *err, size_t errlen)
{
    lines *in = &r->in;
    int got;
    if (r->end[0]) return 0;
    got = lines_next(in, err, errlen);
    if (got < 0) return -1;
    if (got == 0) return lines_error(in, err, errlen, "truncated: no 'end:' line");
    if (!strncmp(in->text, "end: ", 5) && in->text[5]) {
        snprintf(r->end, sizeof r->end, "%.200s", in->text + 5);
        got = lines_next(in, err, errlen);
        if (got < 0) return -1;
        if (got > 0) return lines_error(in, err, errlen, "a line after the 'end:' line");
        return 0;
    }
    if (parse_record(in, rec, err, errlen)) return -1;
    if (rec->at == TRACE_START) return lines_error(in, err, errlen, "a second start record");
    rec->line = in->line;
    return 1;
}

void trace_close(trace_reader *r) { lines_close(&r->in); }
