/* relax_ref.c - the reference for bench/: relax_paper.c as it was before the vectorised kernel
 * (git aa49526), frozen. bench/ compiles it with cf_forces and cf_relax renamed to ref_forces and
 * ref_relax (mk/bench.mk) and checks that the kernel in src/core gives the same bits; the timing
 * of this file is the "before" column of docs/performance.md. Do not change it.
 *
 * Original header: */
/* relax_paper.c - the paper's relaxation (docs/model.md, Relaxation): net spring forces, the update
 * x <- x + F dt^2 (unit mass, "simplified Verlet"), both termination criteria, and slip of the
 * substrate nodes (docs/model.md, Slip). Flat loops over the canonical arrays, fixed summation order. */
#include "sim.h"

#include <math.h>

/* Force of spring s on its end a from b: k (|d| - l) d / |d|, d = x_b - x_a, for `count`
 * consecutive springs whose end a is node a0, a0 + 1, ... and whose end b is a + stride. One
 * sqrt and one division per spring; a broken spring has k = 0 and contributes exact zeros. */
static void spring_forces(cf_sim *sim, int s0, int a0, int count, int stride)
{
    const double *x = sim->x + a0, *y = sim->y + a0;
    const double *l0 = sim->l0 + s0, *k = sim->k + s0;
    double *sfx = sim->sfx + s0, *sfy = sim->sfy + s0;
    int s;
    for (s = 0; s < count; s++) {
        const double dx = x[s + stride] - x[s], dy = y[s + stride] - y[s];
        const double len = sqrt(dx * dx + dy * dy);
        const double c = (k[s] * (len - l0[s])) / len;
        sfx[s] = c * dx;
        sfy[s] = c * dy;
    }
}

double cf_forces(cf_sim *sim)
{
    const int L = sim->L, H = sim->H, nh = sim->n_horizontal;
    const double *sfx = sim->sfx, *sfy = sim->sfy;
    double *fx = sim->fx, *fy = sim->fy;
    double fmax2 = 0.0, acc = 0.0;
    int i, j;

    for (j = 1; j <= H; j++) spring_forces(sim, (j - 1) * (L - 1), j * L, L - 1, 1);
    spring_forces(sim, nh, 0, H * L, L); /* all vertical springs, adhesion first */

    /* Net force on sample node (i,j), j = 1..H, summed in the fixed order
     * ((right - left) + up) - down, where a missing spring contributes +0.0. */
    for (j = 1; j <= H; j++) {
        const double *hrow = sfx + (j - 1) * (L - 1), *hrowy = sfy + (j - 1) * (L - 1);
        const double *vup = sfx + nh + j * L, *vupy = sfy + nh + j * L;
        const double *vdn = sfx + nh + (j - 1) * L, *vdny = sfy + nh + (j - 1) * L;
        const int top = j == H;
        for (i = 0; i < L; i++) {
            const double rx = i < L - 1 ? hrow[i] : 0.0, ry = i < L - 1 ? hrowy[i] : 0.0;
            const double lx = i > 0 ? hrow[i - 1] : 0.0, ly = i > 0 ? hrowy[i - 1] : 0.0;
            const double ux = top ? 0.0 : vup[i], uy = top ? 0.0 : vupy[i];
            const double gx = ((rx - lx) + ux) - vdn[i];
            const double gy = ((ry - ly) + uy) - vdny[i];
            const double f2 = gx * gx + gy * gy;
            fx[j * L + i] = gx;
            fy[j * L + i] = gy;
            acc += f2;
            if (f2 > fmax2) fmax2 = f2;
        }
    }

    /* Substrate nodes with slip: the adhesion spring pulls, a harmonic spring of stiffness
     * slip_ky holds y near 0, and x moves only while |Fx| exceeds vth (gate: under the full Fx;
     * Coulomb: under Fx - sign(Fx) vth). Their effective force counts towards fmax. */
    if (sim->slip) {
        const double vth = sim->sc.vth, ky = sim->sc.slip_ky;
        const int coulomb = sim->sc.slip_rule == CF_SLIP_COULOMB;
        for (i = 0; i < L; i++) {
            double gx = sfx[nh + i];
            const double gy = sfy[nh + i] - ky * sim->y[i];
            double f2;
            if (fabs(gx) <= vth) gx = 0.0;
            else if (coulomb) gx = gx > 0.0 ? gx - vth : gx + vth;
            f2 = gx * gx + gy * gy;
            fx[i] = gx;
            fy[i] = gy;
            acc += f2;
            if (f2 > fmax2) fmax2 = f2;
        }
    }
    /* acc is NaN or inf exactly when some force is; fmax2 alone can lose a NaN */
    return acc - acc == 0.0 ? fmax2 : acc;
}

/* x <- x + F dt^2 for every node that can move: rows 1..H, and row 0 too with slip. */
static void update_positions(cf_sim *sim, double dt2)
{
    const int first = sim->slip ? 0 : sim->L;
    double *x = sim->x, *y = sim->y;
    const double *fx = sim->fx, *fy = sim->fy;
    int n;
    for (n = first; n < sim->nodes; n++) {
        x[n] += fx[n] * dt2;
        y[n] += fy[n] * dt2;
    }
}

static cf_status check_force(double f2)
{
    if (f2 != f2) return CF_ERR_NAN;
    if (f2 > CF_FORCE_LIMIT * CF_FORCE_LIMIT) return CF_ERR_DIVERGED;
    return CF_OK;
}

/* Relax until the criterion holds. fmax(k) is the max node force after k updates.
 *   force:      stop at the first k with fmax(k) < ftol;
 *   stagnation: stop at the first k >= 1 with |fmax(k) - fmax(k-1)| < ftol, or at fmax(k) < ftol
 *               (a state at rest is relaxed under either reading).
 * No update is applied at the stopping k. */
cf_status cf_relax(cf_sim *sim)
{
    const double dt2 = sim->sc.dt * sim->sc.dt, tol = sim->sc.ftol;
    const int stagnation = sim->sc.criterion == CF_CRIT_STAGNATION;
    const int64_t cap = sim->sc.max_updates;
    double f2 = cf_forces(sim), f, prev;
    int64_t n = 0;
    cf_status st = check_force(f2);
    f = sqrt(f2);
    prev = f;
    sim->last_relax.fmax_first = f;
    while (st == CF_OK) {
        if (f < tol) break;
        if (stagnation && n > 0 && fabs(f - prev) < tol) break;
        if (n >= cap) { st = CF_ERR_UPDATE_LIMIT; break; }
        update_positions(sim, dt2);
        n++;
        prev = f;
        f2 = cf_forces(sim);
        st = check_force(f2);
        f = sqrt(f2);
    }
    sim->last_relax.updates = n;
    sim->last_relax.fmax_prev = prev;
    sim->last_relax.fmax_last = f;
    sim->updates += n;
    sim->fmax = f;
    return st;
}
