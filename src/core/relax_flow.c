/* relax_flow.c - solvers flow and flow2: the paper's relaxation in larger steps. The paper's
 * update x <- x + F h0, h0 = dt^2, is forward Euler of the flow x' = F(x); flow takes Euler
 * steps h = m h0, m = 1..flow_m, flow2 second-order steps of m paper updates, and both stop
 * where the paper's scheme would (docs/performance.md, "Solver flow", "Solver flow2", "flow with
 * the other readings", says how and how well).
 *
 * Stops. stagnation: d = (fmax(k) - fmax(k-1)) / m estimates the paper's per-update change, and
 * the solver stops when |d| < ftol (stagnation_rel: < ftol fmax(k-1)); m is chosen so that a
 * step covers at most half the predicted distance to that stop (next_m), down to single paper
 * updates. force: m doubles up to flow_m. fixed_updates = N: the steps add up to exactly N paper
 * updates, halving towards the end. A step of m = 1 is the paper's update bit for bit, and the
 * first step of every relaxation is one, so flow_m = 1 is the paper's run.
 * flow2: x1 = x + h F(x), x <- x + h ((1 - c) F(x) + c F(x1)), c = (m - 1) / (2 m), which is m
 * paper updates to second order in h0 (two evaluations, both counted); its amplification of a
 * mode, 1 - z + c z^2 with z = h lambda, lies in [0, 1) for z <= 1 and in (-1, 1) for z < 2, so
 * flow's bounds hold. flow2 goes back to a step's start and takes single paper updates where the
 * paper's stop may lie inside the step: the stagnation test met by a long step, d changing sign
 * between two steps, or (gate rule) a switch between pinned and sliding of the node with the max
 * force (gate_switch), looked for at the predictor and at the end of the step.
 * Invariants: cf_scene_validate allows only flow_m dt^2 bound <= 1 (stagnation, stagnation_rel,
 * fixed_updates: every mode decays without oscillating, as under the paper's scheme) or < 2
 * (force: stable); a sliding node's own stiffness is within the bound, so a step never throws
 * it past its rest point or, under Coulomb, past the threshold. `updates` counts force
 * evaluations after the first, not paper updates. */
#include "forces.h"

#include <math.h>

static int gate_switch(cf_sim *sim, double f2_start, double f2_end);

/* flow2: one second-order step of h = m dt^2 (m > 1), from the forces at the current positions
 * (in fx, fy; f2 their max squared). Scratch arrays 0-3 hold the start positions and
 * forces. *switched: with gate, whether gate_switch saw a switch at the predictor's point
 * (a node that slides there for a single update and is pinned again at the end of the step is
 * seen only there). */
static cf_status move2(cf_sim *sim, double h, double c, int gate, double f2, int *switched)
{
    const int first = sim->slip ? 0 : sim->L, count = sim->nodes - first;
    double *restrict x = sim->x + first, *restrict y = sim->y + first;
    const double *restrict fx = sim->fx + first, *restrict fy = sim->fy + first;
    double *restrict x0 = cfi_solver_scratch(sim, 0) + first;
    double *restrict y0 = cfi_solver_scratch(sim, 1) + first;
    double *restrict gx = cfi_solver_scratch(sim, 2) + first;
    double *restrict gy = cfi_solver_scratch(sim, 3) + first;
    const double a = 1.0 - c;
    cf_status st;
    int n;
    for (n = 0; n < count; n++) {
        x0[n] = x[n];
        y0[n] = y[n];
        gx[n] = fx[n];
        gy[n] = fy[n];
        x[n] = x[n] + fx[n] * h;
        y[n] = y[n] + fy[n] * h;
    }
    {
        const double f2_mid = cfi_forces(sim);
        st = cfi_check_force(f2_mid);
        if (st != CF_OK) return st;
        *switched = gate && gate_switch(sim, f2, f2_mid);
    }
    for (n = 0; n < count; n++) {
        x[n] = x0[n] + h * (a * gx[n] + c * fx[n]);
        y[n] = y0[n] + h * (a * gy[n] + c * fy[n]);
    }
    return CF_OK;
}

/* flow2: back to the start of the last step (saved by move2). */
static void restore(cf_sim *sim)
{
    const int first = sim->slip ? 0 : sim->L, count = sim->nodes - first;
    double *restrict x = sim->x + first, *restrict y = sim->y + first;
    const double *restrict x0 = cfi_solver_scratch(sim, 0) + first;
    const double *restrict y0 = cfi_solver_scratch(sim, 1) + first;
    int n;
    for (n = 0; n < count; n++) {
        x[n] = x0[n];
        y[n] = y0[n];
    }
}

/* flow2, gate rule: did a node under the sliding rule (row 1 with slip_site = bottom, else the
 * substrate) switch between pinned and sliding from the start of the step to the current forces
 * while it held the max force at one of the two (f2_start, f2_end: the max node force squared
 * there)? When the node with the max force switches, fmax jumps in one update by about
 * vth^2 / (2 fmax) (its Fx, zeroed while pinned, is at least vth once sliding), and the paper's
 * |fmax(k) - fmax(k-1)| < ftol can fire at that update, since the jump can be of the order of
 * ftol. A step of m updates sums the jump with m updates of change and cannot see it. (Coulomb
 * starts a node from Fx - vth = 0: no jump.) The start forces are those move2 saved; a pinned
 * node's Fx is exactly 0 (forces.c zeroes it). */
static int gate_switch(cf_sim *sim, double f2_start, double f2_end)
{
    const int first = sim->slip_bottom ? sim->L : 0, L = sim->L;
    const double *gx = cfi_solver_scratch(sim, 2), *gy = cfi_solver_scratch(sim, 3);
    const double *fx = sim->fx, *fy = sim->fy;
    int n;
    for (n = first; n < first + L; n++)
        if ((gx[n] == 0.0) != (fx[n] == 0.0) && (gx[n] * gx[n] + gy[n] * gy[n] == f2_start ||
                                                 fx[n] * fx[n] + fy[n] * fy[n] == f2_end))
            return 1;
    return 0;
}

/* a b < 0 without the product, which underflows to -0 once |a b| is below the smallest
 * subnormal (changes of fmax on a film of tiny k): so flow does not depend on the force scale. */
static int opposite_signs(double a, double b) { return a < 0.0 ? b > 0.0 : a > 0.0 && b < 0.0; }

/* The next step, in paper updates. d, d_prev: per-update change of fmax over the last two
 * steps (m_last, m_prev updates long; d_prev valid when have_prev). thr: the stagnation
 * threshold on |d| now (ftol, or ftol fmax for the relative reading). */
static int64_t next_m(int stagnation, int64_t mmax, double thr, double d, int64_t m_last,
                      double d_prev, int64_t m_prev, int have_prev)
{
    const int64_t grow = 2 * m_last < mmax ? 2 * m_last : mmax;
    double r, u;
    if (!stagnation || !have_prev) return grow;
    /* d is the average over the last step, i.e. at its midpoint: the midpoints are
     * (m_last + m_prev) / 2 updates apart, and now is m_last / 2 past the last one. */
    r = (d - d_prev) / (0.5 * (double)(m_last + m_prev));
    if (!opposite_signs(d, r)) return grow; /* |d| not shrinking: no stop ahead on this trend */
    u = (FABS(d) - thr) / FABS(r) - 0.5 * (double)m_last;
    if (u < 2.0) return 1;
    u *= 0.5;
    return u >= (double)grow ? grow : (int64_t)u;
}

cf_status cfi_relax_flow(cf_sim *sim)
{
    const double dt2 = sim->sc.dt * sim->sc.dt, tol = sim->sc.ftol;
    const int64_t fixed = sim->sc.fixed_updates; /* > 0: exactly that many paper updates */
    const int stagnation = fixed == 0 && sim->sc.criterion != CF_CRIT_FORCE;
    const int relative = sim->sc.criterion == CF_CRIT_STAGNATION_REL;
    const int second = sim->sc.solver == CF_SOLVER_FLOW2;
    const int64_t cap = sim->sc.max_updates;
    const int gate = second && (sim->slip || sim->slip_bottom) &&
                     sim->sc.slip_rule == CF_SLIP_GATE;
    int64_t mcap = sim->sc.flow_m; /* flow2: 1 once the stop is being refined */
    double f2, f2_prev = 0.0, f, prev, d = 0.0, d_prev = 0.0;
    int64_t n = 0, m = 1, m_prev = 1, done = 0; /* done: paper updates' worth (fixed_updates) */
    int64_t singles = 0; /* flow2, gate: single updates left before long steps resume */
    int switched_mid = 0; /* flow2, gate: gate_switch at the last step's predictor */
    int have_prev = 0;
    cf_status st = cfi_relax_begin(sim, &f2, &f);
    prev = f;
    while (st == CF_OK) {
        if (fixed > 0) {
            if (done >= fixed) break;
        } else if (f < tol)
            break;
        /* m = 1: the paper's |fmax(k) - fmax(k-1)| < ftol (relative: < ftol fmax(k-1))
         * exactly, as (x * 1.0 == x) */
        const int stop_in = stagnation && n > 0 &&
                            (FABS(f - prev) < (relative ? tol * prev : tol) * (double)m ||
                             (second && m > 1 && have_prev && opposite_signs(d, d_prev)));
        const int switched = gate && stagnation && m > 1 &&
                             (switched_mid || gate_switch(sim, f2_prev, f2));
        if (stop_in || switched) {
            if (!(second && m > 1)) break;
            /* flow2: the paper's stop lies inside this step of m updates (the prediction
             * missed it), or may (a gate switch): back to the step's start, then single
             * updates to find it; after a gate switch, only over the step's m updates */
            singles = stop_in ? 0 : m;
            if (n >= cap) { st = CF_ERR_UPDATE_LIMIT; break; } /* no evaluation left to go back */
            restore(sim);
            n++;
            st = cfi_evaluate(sim, &f2, &f);
            cfi_trace_point(sim, n);
            if (st != CF_OK) break;
            mcap = 1;
            m = 1;
        } else if (singles > 0 && --singles == 0)
            mcap = sim->sc.flow_m; /* past the switch without a stop: long steps again */
        if (n > 0) {
            int64_t m_next = next_m(stagnation, mcap, relative ? tol * f : tol, d, m, d_prev,
                                    m_prev, have_prev);
            /* fixed_updates: never past N, and the last steps halve down to single paper
             * updates, as the prediction does before a stagnation stop */
            if (fixed > 0 && m_next > (fixed - done) / 2)
                m_next = fixed - done < 2 ? 1 : (fixed - done) / 2;
            d_prev = d;
            have_prev = 1;
            m_prev = m;
            m = m_next;
        }
        /* the next step's evaluations (two for a second-order one) must fit under the cap */
        if (n + (second && m > 1 ? 2 : 1) > cap) { st = CF_ERR_UPDATE_LIMIT; break; }
        if (second && m > 1) {
            st = move2(sim, (double)m * dt2, (double)(m - 1) / (double)(2 * m), gate, f2,
                       &switched_mid);
            n++; /* the predictor's evaluation */
            if (st != CF_OK) break;
        } else
            cfi_update_positions(sim, (double)m * dt2);
        n++;
        done += m;
        prev = f;
        f2_prev = f2;
        st = cfi_evaluate(sim, &f2, &f);
        cfi_trace_point(sim, n);
        d = (f - prev) / (double)m;
    }
    cfi_relax_end(sim, n, prev, f);
    return st;
}
