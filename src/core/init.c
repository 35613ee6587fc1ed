/* init.c - a simulation from a scene: the workspace it needs and the run at its start. Asks
 * each stage for its part (scene.c validates, relax.c says how much solver scratch, lattice.c
 * lays out and builds the lattice, drying.c gives the drying constants, topology.c classifies the
 * intact film), so no stage calls a later one. */
#include "sim.h"

cf_status cf_workspace_bytes(const cf_scene *s, size_t *bytes)
{
    uint64_t total;
    cf_status st;
    if (!bytes) return CF_ERR_ARG;
    *bytes = 0;
    st = cf_scene_validate(s, 0, 0);
    if (st != CF_OK) return st;
    total = cfi_lattice_bytes(s->L, s->H, cfi_solver_scratch_arrays(s));
    if (total > (uint64_t)SIZE_MAX) return CF_ERR_RANGE; /* too big for a 32-bit target */
    *bytes = (size_t)total;
    return CF_OK;
}

cf_status cf_init(const cf_scene *s, void *mem, size_t bytes, cf_sim **out)
{
    size_t need;
    cf_sim *sim;
    int ok;
    cf_status st;
    if (!out) return CF_ERR_ARG;
    *out = 0;
    if (!mem) return CF_ERR_ARG;
    st = cf_workspace_bytes(s, &need);
    if (st != CF_OK) return st;
    if (bytes < need) return CF_ERR_WORKSPACE;
    sim = cfi_lattice_build(s, cfi_solver_scratch_arrays(s), mem);
    sim->T = 0;
    sim->updates = 0;
    sim->n_breaks = 0;
    sim->t_crack = sim->t_peel = sim->t_hcrack = 0;
    sim->done = 0;
    sim->error = CF_OK;
    sim->dirty = 0;
    sim->d_min = cf_dry_min(s->b, s->r);
    sim->layer_step_sat = cf_dry_saturation_step(s->b, s->r, s->dry_tol);
    sim->last_relax.updates = 0;
    sim->last_relax.fmax_first = sim->last_relax.fmax_prev = sim->last_relax.fmax_last = 0.0;
    sim->fmax = 0.0;
    cfi_trace_off(sim);
    cfi_topology_update(sim, &ok, &ok, &ok);
    *out = sim;
    return CF_OK;
}
