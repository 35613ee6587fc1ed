/* relax_fire.c - solver fire: FIRE, the "fast inertial relaxation engine" of Bitzek, Koskinen,
 * Gaehler, Moseler and Gumbsch (Phys. Rev. Lett. 97, 170201, 2006), for criterion force only
 * (no slip). Where it lands against the paper's scheme: docs/performance.md, "Criterion force:
 * FIRE and nonlinear CG".
 *
 * Unit-mass dynamics whose velocity is steered towards the force and reset to zero whenever it
 * points uphill (power P = F.v <= 0), with an adaptive time step. The MD step is semi-implicit
 * Euler (v += F dt, then x += v dt), with the velocity mixing after the kick and the half step
 * back on P <= 0, as in "FIRE 2.0" (Guenole et al., Comput. Mater. Sci. 175, 109584, 2020),
 * which found it more robust than velocity Verlet for FIRE. Parameters: the standard ones of
 * both papers. The time step is FIRE's own, not the scene's dt: dt_max = 0.5 keeps
 * dt omega_max <= 0.5 sqrt 8 < 2, inside the stability bound of the MD step for the stiffest
 * mode (omega_max^2 <= 8 k, the bound of cf_scene_validate), with margin for the inertia.
 * From rest, FIRE's trajectory is damped dynamics steered along F that restarts from rest at
 * every uphill step, so it descends the same energy from the same start as the paper's flow;
 * that it reaches the same minimum of a non-convex energy is not guaranteed.
 * Stops at the first evaluation with fmax < ftol. Sums run over nodes in canonical order.
 * `updates` counts force evaluations after the first. */
#include "forces.h"

#include <math.h>

#define N_MIN 5
#define F_INC 1.1
#define F_DEC 0.5
#define ALPHA_START 0.1
#define F_ALPHA 0.99
#define DT_START 0.05
#define DT_MAX (10.0 * DT_START)
#define DT_MIN (0.02 * DT_START)

cf_status cfi_relax_fire(cf_sim *sim)
{
    const double tol = sim->sc.ftol;
    const int64_t cap = sim->sc.max_updates;
    const int first = sim->L, count = sim->nodes - first; /* rows 1..H move (no slip) */
    double *restrict x = sim->x + first, *restrict y = sim->y + first;
    const double *restrict fx = sim->fx + first, *restrict fy = sim->fy + first;
    double *restrict vx = cfi_solver_scratch(sim, 0) + first;
    double *restrict vy = cfi_solver_scratch(sim, 1) + first;
    /* The MD time steps are in units of 1 / sqrt(k): the stiffest mode's omega^2 is 8 k. */
    const double unit = 1.0 / SQRT(sim->sc.k);
    const double dt_max = DT_MAX * unit, dt_min = DT_MIN * unit;
    double f2, f, prev, dt = DT_START * unit, alpha = ALPHA_START;
    int64_t n = 0;
    int i, since_uphill = 0;
    cf_status st = cfi_relax_begin(sim, &f2, &f);
    prev = f;
    for (i = 0; i < count; i++) vx[i] = vy[i] = 0.0;
    while (st == CF_OK) {
        double p = 0.0, vv = 0.0, ff = 0.0, scale;
        if (f < tol) break;
        if (n >= cap) { st = CF_ERR_UPDATE_LIMIT; break; }
        for (i = 0; i < count; i++) p += fx[i] * vx[i] + fy[i] * vy[i];
        if (n == 0) {
            /* at rest: P = 0 is not uphill, keep dt_start */
        } else if (p > 0.0) {
            if (++since_uphill > N_MIN) {
                dt = dt * F_INC < dt_max ? dt * F_INC : dt_max;
                alpha *= F_ALPHA;
            }
        } else {
            /* uphill: half a step back, stop, shrink the step, steer fully again */
            for (i = 0; i < count; i++) {
                x[i] = x[i] - 0.5 * dt * vx[i];
                y[i] = y[i] - 0.5 * dt * vy[i];
                vx[i] = vy[i] = 0.0;
            }
            since_uphill = 0;
            dt = dt * F_DEC > dt_min ? dt * F_DEC : dt_min;
            alpha = ALPHA_START;
        }
        /* kick, then mix: v <- (1 - alpha) v + alpha |v| F / |F|, then drift */
        for (i = 0; i < count; i++) {
            vx[i] = vx[i] + fx[i] * dt;
            vy[i] = vy[i] + fy[i] * dt;
            vv += vx[i] * vx[i] + vy[i] * vy[i];
            ff += fx[i] * fx[i] + fy[i] * fy[i];
        }
        scale = alpha * SQRT(vv) / SQRT(ff); /* ff >= fmax^2 >= tol^2 > 0 */
        for (i = 0; i < count; i++) {
            vx[i] = (1.0 - alpha) * vx[i] + scale * fx[i];
            vy[i] = (1.0 - alpha) * vy[i] + scale * fy[i];
            x[i] = x[i] + vx[i] * dt;
            y[i] = y[i] + vy[i] * dt;
        }
        n++;
        prev = f;
        st = cfi_evaluate(sim, &f2, &f);
        cfi_trace_point(sim, n);
    }
    cfi_relax_end(sim, n, prev, f);
    return st;
}
