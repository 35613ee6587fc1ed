/* relax.c - the relaxation dispatcher: one table of solvers, indexed by cf_solver, each with its
 * relax function and the solver scratch it needs. The only core file that calls a solver. */
#include "sim.h"

typedef struct solver_entry {
    cf_status (*relax)(cf_sim *sim);
    int (*scratch_arrays)(int L, int H); /* node arrays of scratch for an L x H film; 0: none */
} solver_entry;

static const solver_entry solvers[] = {
    /* CF_SOLVER_PAPER  */ {cfi_relax_paper, 0},
    /* CF_SOLVER_FLOW   */ {cfi_relax_flow, 0},
    /* CF_SOLVER_FIRE   */ {cfi_relax_fire, cfi_fire_scratch_arrays},
    /* CF_SOLVER_CG     */ {cfi_relax_cg, cfi_cg_scratch_arrays},
    /* CF_SOLVER_FLOW2  */ {cfi_relax_flow, cfi_flow2_scratch_arrays},
    /* CF_SOLVER_NEWTON */ {cfi_relax_newton, cfi_newton_scratch_arrays}};
typedef char solvers_cover_cf_solver[sizeof solvers / sizeof solvers[0] == CF_SOLVER_NEWTON + 1
                                         ? 1 : -1];

int cfi_solver_scratch_arrays(const cf_scene *s)
{
    const solver_entry *e = &solvers[s->solver];
    return e->scratch_arrays ? e->scratch_arrays(s->L, s->H) : 0;
}

cf_status cfi_relax(cf_sim *sim) { return solvers[sim->sc.solver].relax(sim); }
