/* relax_cg.c - solver cg: nonlinear conjugate gradient (Polak-Ribiere+) for criterion force
 * only (no slip), with a line search that needs no energy. Where it lands against the paper's
 * scheme: docs/performance.md, "Criterion force: FIRE and nonlinear CG".
 *
 * Direction d = F + beta d_old, beta = max(0, F.(F - F_old) / F_old.F_old) (PR+: beta = 0 is a
 * steepest-descent restart); if d is not downhill (F.d <= 0) it restarts with d = F.
 * Line search: the slope of the energy along d at x + t d is -s(t), s(t) = F(x + t d).d, and
 * s(0) > 0. The search keeps lo (s > 0, downhill still) and, once found, hi (s < 0, uphill), and
 * takes secant steps: between lo and hi (kept at least a tenth of the bracket from either end),
 * or past lo by extrapolation from the last two points (at most 4 times as far; doubling where
 * the slope is not falling). A bracket from s > 0 to s < 0 holds a minimum along d, the first
 * one from x: without the energy no sufficient-decrease test is made, and the bracket is what
 * keeps the search at a minimum and not a maximum. The step is accepted when |s(t)| <= ETA s(0)
 * (the curvature condition of strong Wolfe, the usual choice for CG), or when t reaches the
 * step cap. On a quadratic energy s is linear in t and the secant step is exact.
 * Step cap: no node moves by more than DMAX lattice spacings in one line search (LAMMPS's dmax):
 * a long step across the floppy film could reach another equilibrium. The first trial step is
 * the last search's final step (or 1, the first time), capped. A line search that has not
 * converged after LS_MAX evaluations takes its last point and restarts with d = F.
 * Stops at the first evaluation with fmax < ftol. Sums over nodes in canonical order.
 * `updates` counts force evaluations after the first. */
#include "forces.h"

#include <math.h>

#define ETA 0.1
#define DMAX 0.1
#define LS_MAX 20

/* Vectors over the free nodes (rows 1..H, no slip), split in x and y arrays. */
static double dot(int count, const double *ax, const double *ay, const double *bx,
                  const double *by)
{
    double s = 0.0;
    int i;
    for (i = 0; i < count; i++) s += ax[i] * bx[i] + ay[i] * by[i];
    return s;
}

static double max_abs(int count, const double *ax, const double *ay)
{
    double m = 0.0;
    int i;
    for (i = 0; i < count; i++) {
        const double u = FABS(ax[i]) > FABS(ay[i]) ? FABS(ax[i]) : FABS(ay[i]);
        m = u > m ? u : m;
    }
    return m;
}

/* The next trial step: secant between lo and hi when bracketed, kept inside the bracket;
 * otherwise extrapolated past lo from (pa, ps), in (1.1 lo, min(4 lo, tmax)]. */
static double next_step(double lo, double slo, int bracketed, double hi, double shi, double pa,
                        double ps, double tmax)
{
    double t;
    if (bracketed) {
        const double w = hi - lo;
        t = lo + w * (slo / (slo - shi));
        if (t < lo + 0.1 * w) t = lo + 0.1 * w;
        if (t > hi - 0.1 * w) t = hi - 0.1 * w;
        return t;
    }
    t = ps > slo ? lo + slo * ((lo - pa) / (ps - slo)) : 4.0 * lo; /* slope falling: secant */
    if (t < 1.1 * lo) t = 1.1 * lo;
    if (!(t <= 4.0 * lo)) t = 4.0 * lo; /* NaN too: the bound holds whatever the secant */
    return t < tmax ? t : tmax;
}

cf_status cfi_relax_cg(cf_sim *sim)
{
    const double tol = sim->sc.ftol;
    const int64_t cap = sim->sc.max_updates;
    const int first = sim->L, count = sim->nodes - first;
    double *restrict x = sim->x + first, *restrict y = sim->y + first;
    const double *restrict fx = sim->fx + first, *restrict fy = sim->fy + first;
    double *restrict dx = cfi_solver_scratch(sim, 0) + first;
    double *restrict dy = cfi_solver_scratch(sim, 1) + first;
    double *restrict ox = cfi_solver_scratch(sim, 2) + first;
    double *restrict oy = cfi_solver_scratch(sim, 3) + first;
    double *restrict gx = cfi_solver_scratch(sim, 4) + first;
    double *restrict gy = cfi_solver_scratch(sim, 5) + first;
    double f2, f, prev, t_last = 1.0;
    int64_t n = 0;
    int i;
    cf_status st = cfi_relax_begin(sim, &f2, &f);
    prev = f;
    for (i = 0; i < count; i++) {
        dx[i] = gx[i] = fx[i];
        dy[i] = gy[i] = fy[i];
    }
    while (st == CF_OK && !(f < tol)) {
        double s0 = dot(count, fx, fy, dx, dy), tmax, t, lo = 0.0, slo, hi = 0.0, shi = 0.0;
        double pa = 0.0, ps = 0.0, beta, gg;
        double t_eval = 0.0; /* the last step evaluated: a failed search ends there */
        int ls, bracketed = 0, accepted = 0;
        if (!(s0 > 0.0)) { /* not downhill: restart along F */
            for (i = 0; i < count; i++) {
                dx[i] = fx[i];
                dy[i] = fy[i];
            }
            s0 = dot(count, fx, fy, dx, dy);
        }
        slo = s0;
        ps = s0;
        tmax = DMAX / max_abs(count, dx, dy); /* max |d| >= fmax / sqrt 2 > 0 */
        t = t_last < tmax ? t_last : tmax;
        for (i = 0; i < count; i++) {
            ox[i] = x[i];
            oy[i] = y[i];
        }
        for (ls = 0; ls < LS_MAX; ls++) {
            double s;
            if (n >= cap) { st = CF_ERR_UPDATE_LIMIT; break; }
            for (i = 0; i < count; i++) {
                x[i] = ox[i] + t * dx[i];
                y[i] = oy[i] + t * dy[i];
            }
            n++;
            t_eval = t;
            prev = f;
            st = cfi_evaluate(sim, &f2, &f);
            cfi_trace_point(sim, n);
            if (st != CF_OK) break;
            s = dot(count, fx, fy, dx, dy);
            if (f < tol || FABS(s) <= ETA * s0 || (s > 0.0 && t >= tmax)) {
                accepted = 1;
                break;
            }
            if (s > 0.0) {
                pa = lo;
                ps = slo;
                lo = t;
                slo = s;
            } else {
                bracketed = 1;
                hi = t;
                shi = s;
            }
            t = next_step(lo, slo, bracketed, hi, shi, pa, ps, tmax);
        }
        if (st != CF_OK) break;
        t_last = t_eval; /* = t when accepted */
        /* PR+ from the old force g to the new F; a failed line search restarts along F */
        gg = dot(count, gx, gy, gx, gy);
        beta = accepted ? (dot(count, fx, fy, fx, fy) - dot(count, fx, fy, gx, gy)) / gg : 0.0;
        if (!(beta > 0.0)) beta = 0.0;
        for (i = 0; i < count; i++) {
            dx[i] = fx[i] + beta * dx[i];
            dy[i] = fy[i] + beta * dy[i];
            gx[i] = fx[i];
            gy[i] = fy[i];
        }
    }
    cfi_relax_end(sim, n, prev, f);
    return st;
}
