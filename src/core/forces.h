/* forces.h - the interface of forces.c: the kernel every solver runs on and the toolkit they
 * share. Included by forces.c and the solvers (and white-box tests), not by the rest of the
 * core, which has no business with forces. */
#ifndef CF_FORCES_H
#define CF_FORCES_H

#include "sim.h"

/* The kernel: forces at the current positions into fx, fy (and sfx, sfy); returns
 * the max node force squared over the nodes that can move. */
double cfi_forces(cf_sim *sim);
/* The kernel: x <- x + F h for every node that can move (rows 1..H, and row 0 with
 * slip): the paper's update with h = dt^2 (flow takes it with h = m dt^2). */
void cfi_update_positions(cf_sim *sim, double h);
/* The toolkit of every solver: a force evaluation at the start of a relaxation,
 * recorded as its fmax_first (cfi_evaluate below); the record of its end (n updates or
 * evaluations, the last two force maxima, the run's update count); array a of the solver
 * scratch. */
cf_status cfi_relax_begin(cf_sim *sim, double *f2, double *f);
void cfi_relax_end(cf_sim *sim, int64_t n, double prev, double f);
double *cfi_solver_scratch(cf_sim *sim, int a);

/* The toolkit's two functions that a solver calls once per update, defined here so that they
 * inline into its loop as they would in forces.c. A max node force squared that is NaN (or from
 * an infinite force) or beyond CF_FORCE_LIMIT is a fault of the relaxation, never a state to go
 * on from: CF_ERR_NAN or CF_ERR_DIVERGED. */
static inline cf_status cfi_check_force(double f2)
{
    if (f2 != f2) return CF_ERR_NAN;
    if (f2 > CF_FORCE_LIMIT * CF_FORCE_LIMIT) return CF_ERR_DIVERGED;
    return CF_OK;
}

/* One force evaluation of any solver: the forces at the current positions (cfi_forces), their
 * max node force squared (*f2) and plain (*f), and the fault they show, if any: every
 * evaluation is checked, so no solver can go on from a NaN or a diverged state. */
static inline cf_status cfi_evaluate(cf_sim *sim, double *f2, double *f)
{
    *f2 = cfi_forces(sim);
    *f = SQRT(*f2);
    return cfi_check_force(*f2);
}

/* A point of the trace (include/clayfilm.h, TRACING): every solver calls it after each update
 * or evaluation it counts, with n its count so far in this relaxation. One comparison, false
 * whenever nothing is asked of the point (trace.next is then CFI_NEVER). */
static inline void cfi_trace_point(cf_sim *sim, int64_t n)
{
    if (sim->updates + n >= sim->trace.next) cfi_trace_note(sim, sim->updates + n);
}

#endif
