/* relax.c - the relaxation dispatcher: one table of solvers, indexed by cf_solver, each with its
 * relax function and the solver scratch it needs. The only core file that calls a solver. */
#include "sim.h"

typedef struct solver_entry {
    cf_status (*relax)(cf_sim *sim);
    int scratch_arrays;                   /* node arrays of scratch, whatever the film */
    int (*sized_scratch)(int L, int H);   /* or, when they depend on it, for an L x H film */
} solver_entry;

static const solver_entry solvers[] = {
    /* CF_SOLVER_PAPER  */ {cfi_relax_paper, 0, 0},
    /* CF_SOLVER_FLOW   */ {cfi_relax_flow, 0, 0},
    /* CF_SOLVER_FIRE   */ {cfi_relax_fire, 2, 0}, /* the velocities */
    /* CF_SOLVER_CG     */ {cfi_relax_cg, 6, 0},   /* direction, line-search origin, old force */
    /* CF_SOLVER_FLOW2  */ {cfi_relax_flow, 4, 0}, /* positions and forces at a step's start */
    /* CF_SOLVER_NEWTON */ {cfi_relax_newton, 0, cfi_newton_scratch_arrays}};
typedef char solvers_cover_cf_solver[sizeof solvers / sizeof solvers[0] == CF_SOLVER_NEWTON + 1
                                         ? 1 : -1];

int cfi_solver_scratch_arrays(const cf_scene *s)
{
    const solver_entry *e = &solvers[s->solver];
    return e->sized_scratch ? e->sized_scratch(s->L, s->H) : e->scratch_arrays;
}

cf_status cfi_relax(cf_sim *sim) { return solvers[sim->sc.solver].relax(sim); }
