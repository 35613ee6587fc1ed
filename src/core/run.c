/* run.c - one timestep of the model (dry, relax, break, classify), the run loop and its stop
 * rules, and the summary of a run. */
#include "sim.h"

static void record_completion(cf_sim *sim)
{
    int cracked, peeled, hcracked;
    cfi_topology_update(sim, &cracked, &peeled, &hcracked);
    if (cracked && !sim->t_crack) sim->t_crack = sim->T;
    if (peeled && !sim->t_peel) sim->t_peel = sim->T;
    if (hcracked && !sim->t_hcrack) sim->t_hcrack = sim->T;
}

/* Break springs for this timestep: one, or (until_stable) break-relax until no candidate. */
static cf_status break_springs(cf_sim *sim, int *broke)
{
    *broke = 0;
    for (;;) {
        const int s = cfi_break_candidate(sim);
        cf_status st;
        if (s < 0) return CF_OK;
        cfi_break_spring(sim, s);
        ++*broke;
        if (sim->sc.breaks == CF_BREAK_ONE) return CF_OK;
        st = cfi_relax(sim);
        sim->dirty = 0;
        if (st != CF_OK) return st;
    }
}

/* A fault leaves the state unrelaxed: the run cannot go on from it, so the error sticks. */
static cf_status fail(cf_sim *sim, cf_status st)
{
    sim->error = st;
    return st;
}

cf_status cf_step(cf_sim *sim)
{
    int saturated, broke, T;
    cf_status st;
    if (!sim) return CF_ERR_ARG;
    if (sim->error != CF_OK) return sim->error;
    if (sim->done) return CF_ERR_DONE;
    T = sim->T + 1;
    if (T > sim->sc.max_steps) return fail(sim, CF_ERR_STEP_LIMIT);
    sim->T = T;
    cfi_trace_step_begin(sim);
    if (cfi_drying_apply(sim, T, &saturated)) sim->dirty = 1;
    /* Nothing changed since the last relaxation: the state still satisfies the criterion. */
    if (sim->dirty) {
        st = cfi_relax(sim);
        sim->dirty = 0;
        if (st != CF_OK) return fail(sim, st);
    }
    st = break_springs(sim, &broke);
    if (broke) record_completion(sim);
    else cfi_top_openings(sim); /* the widths follow the nodes even when nothing broke */
    if (st != CF_OK) return fail(sim, st);
    if (sim->sc.stop == CF_STOP_FIRST && (sim->t_crack || sim->t_peel)) sim->done = 1;
    if (sim->sc.stop == CF_STOP_BOTH && sim->t_crack && sim->t_peel) sim->done = 1;
    if (saturated && !broke) sim->done = 1;
    cfi_trace_step_end(sim);
    return CF_OK;
}

cf_status cf_run(cf_sim *sim)
{
    if (!sim) return CF_ERR_ARG;
    while (!sim->done) {
        const cf_status st = cf_step(sim);
        if (st != CF_OK) return st;
    }
    return CF_OK;
}

int cf_done(const cf_sim *sim) { return sim ? sim->done : 0; }

static cf_outcome outcome_of(int t_crack, int t_peel)
{
    if (t_crack && t_peel) {
        if (t_crack == t_peel) return CF_OUTCOME_BOTH;
        return t_crack < t_peel ? CF_OUTCOME_CRACK : CF_OUTCOME_PEEL;
    }
    if (t_crack) return CF_OUTCOME_CRACK;
    return t_peel ? CF_OUTCOME_PEEL : CF_OUTCOME_NONE;
}

void cf_result_get(const cf_sim *sim, cf_result *out)
{
    static const cf_result empty; /* every field 0: outcome CF_OUTCOME_NONE, fmax +0.0 */
    if (!out) return;
    if (!sim) {
        *out = empty;
        return;
    }
    out->outcome = outcome_of(sim->t_crack, sim->t_peel);
    out->t_crack = sim->t_crack;
    out->t_peel = sim->t_peel;
    out->t_hcrack = sim->t_hcrack;
    out->steps = sim->T;
    out->updates = sim->updates;
    out->breaks = sim->n_breaks;
    out->pieces = sim->pieces;
    out->cracks_top = sim->cracks_top;
    out->cracks_through = sim->cracks_through;
    out->cracks_half = sim->cracks_half;
    out->cracks_pieces = sim->cracks_pieces;
    out->fmax = sim->fmax;
    out->hash = cf_state_hash(sim);
}

const cf_break_event *cf_breaks(const cf_sim *sim, int *count)
{
    if (count) *count = sim ? sim->n_breaks : 0;
    return sim ? sim->history : 0;
}

const double *cf_crack_widths(const cf_sim *sim, int *count)
{
    if (count) *count = sim ? sim->n_widths : 0;
    return sim ? sim->widths : 0;
}
