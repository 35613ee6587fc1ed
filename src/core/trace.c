/* trace.c - the state hash at points inside the relaxations, and one copy of the full state at a
 * chosen point (include/clayfilm.h, TRACING): the caller's buffer and capture, filled as the
 * solvers pass the points. The solvers only compare their count with trace.next (forces.h);
 * everything else happens here, and only at a point that was asked for. */
#include "sim.h"

/* The count `d` past `base` (both >= 0), or CFI_NEVER when that is beyond int64_t: a point so
 * far (a caller's `every` or capture update near the limit) is never reached. */
static int64_t point_after(int64_t base, int64_t d)
{
    return d < CFI_NEVER - base ? base + d : CFI_NEVER;
}

/* The nearer of the two points still asked for in this timestep. */
static void update_next(cfi_trace_state *t)
{
    t->next = t->next_record < t->capture_at ? t->next_record : t->capture_at;
}

void cfi_trace_off(cf_sim *sim)
{
    cfi_trace_state *t = &sim->trace;
    t->records = 0;
    t->capacity = t->filled = 0;
    t->lost = 0;
    t->every = 0;
    t->capture = 0;
    t->step_base = sim->updates;
    t->next_record = t->capture_at = t->next = CFI_NEVER;
}

void cfi_trace_step_begin(cf_sim *sim)
{
    cfi_trace_state *t = &sim->trace;
    const cf_capture *c = t->capture;
    t->step_base = sim->updates;
    t->next_record = t->every > 0 ? point_after(t->step_base, t->every) : CFI_NEVER;
    t->capture_at = c && !c->taken && c->timestep == sim->T && c->update > 0
                        ? point_after(t->step_base, c->update) : CFI_NEVER;
    update_next(t);
}

/* The state at the run's update count `at` into the caller's capture. */
static void take(cf_sim *sim, cf_capture *c, int64_t at)
{
    int n;
    for (n = 0; n < sim->nodes; n++) {
        c->x[n] = sim->x[n];
        c->y[n] = sim->y[n];
    }
    for (n = 0; n < sim->springs; n++) {
        c->natural[n] = sim->l0[n];
        c->broken[n] = sim->broken[n];
    }
    c->at_update = at - sim->trace.step_base;
    c->updates = at;
    c->breaks = sim->n_breaks;
    c->t_crack = sim->t_crack;
    c->t_peel = sim->t_peel;
    c->t_hcrack = sim->t_hcrack;
    c->hash = cfi_state_hash_at(sim, at);
    c->taken = 1;
}

void cfi_trace_step_end(cf_sim *sim)
{
    cf_capture *c = sim->trace.capture;
    if (c && !c->taken && c->timestep == sim->T && c->update == 0) take(sim, c, sim->updates);
}

void cfi_trace_note(cf_sim *sim, int64_t at)
{
    cfi_trace_state *t = &sim->trace;
    if (at >= t->next_record) {
        if (t->filled < t->capacity) {
            cf_trace_record *r = &t->records[t->filled++];
            r->timestep = sim->T;
            r->update = at - t->step_base;
            r->hash = cfi_state_hash_at(sim, at);
        } else
            t->lost++;
        /* the next multiple of `every` past `at` (a solver may step over one) */
        t->next_record = point_after(at, t->every - (at - t->step_base) % t->every);
    }
    if (at >= t->capture_at) {
        take(sim, t->capture, at);
        t->capture_at = CFI_NEVER;
    }
    update_next(t);
}

cf_status cf_trace_set(cf_sim *sim, cf_trace_record *buf, size_t capacity, int64_t every)
{
    cfi_trace_state *t;
    if (!sim || (every > 0 && !buf)) return CF_ERR_ARG;
    if (every < 0 || (every > 0 && capacity == 0)) return CF_ERR_RANGE;
    t = &sim->trace;
    t->records = every > 0 ? buf : 0;
    t->capacity = every > 0 ? capacity : 0;
    t->every = every;
    t->filled = 0;
    t->lost = 0;
    return CF_OK;
}

const cf_trace_record *cf_trace_take(cf_sim *sim, size_t *count, uint64_t *lost)
{
    const cf_trace_record *r = sim ? sim->trace.records : 0;
    if (count) *count = sim ? sim->trace.filled : 0;
    if (lost) *lost = sim ? sim->trace.lost : 0;
    if (sim) {
        sim->trace.filled = 0;
        sim->trace.lost = 0;
    }
    return r;
}

cf_status cf_capture_set(cf_sim *sim, cf_capture *c)
{
    if (!sim || (c && (!c->x || !c->y || !c->natural || !c->broken))) return CF_ERR_ARG;
    if (c && (c->timestep < 1 || c->update < 0)) return CF_ERR_RANGE;
    if (c) c->taken = 0;
    sim->trace.capture = c;
    return CF_OK;
}
