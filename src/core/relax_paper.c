/* relax_paper.c - the paper's relaxation (docs/model.md, Relaxation): the update
 * x <- x + F dt^2 of the kernel (forces.c), repeated until the scene's criterion holds. */
#include "forces.h"

/* Relax until the criterion holds. fmax(k) is the max node force after k updates.
 *   force:      stop at the first k with fmax(k) < ftol;
 *   stagnation: stop at the first k >= 1 with |fmax(k) - fmax(k-1)| < ftol, or at fmax(k) < ftol
 *               (a state at rest is relaxed under either reading);
 *   stagnation_rel: the same with |fmax(k) - fmax(k-1)| < ftol fmax(k-1) (a relative change);
 *   fixed_updates = N >= 1: stop at k = N whatever the criterion (an error still stops it).
 * No update is applied at the stopping k. */
cf_status cfi_relax_paper(cf_sim *sim)
{
    const double dt2 = sim->sc.dt * sim->sc.dt, tol = sim->sc.ftol;
    const int stagnation = sim->sc.criterion != CF_CRIT_FORCE;
    const int relative = sim->sc.criterion == CF_CRIT_STAGNATION_REL;
    const int64_t cap = sim->sc.max_updates, fixed = sim->sc.fixed_updates;
    double f2, f, prev;
    int64_t n = 0;
    cf_status st = cfi_relax_begin(sim, &f2, &f);
    prev = f;
    while (st == CF_OK) {
        if (fixed > 0) {
            if (n >= fixed) break;
        } else {
            if (f < tol) break;
            if (stagnation && n > 0 && FABS(f - prev) < (relative ? tol * prev : tol)) break;
        }
        if (n >= cap) { st = CF_ERR_UPDATE_LIMIT; break; }
        cfi_update_positions(sim, dt2);
        n++;
        prev = f;
        st = cfi_evaluate(sim, &f2, &f);
        cfi_trace_point(sim, n);
    }
    cfi_relax_end(sim, n, prev, f);
    return st;
}
