/* relax_flow.c - solver flow: the paper's relaxation (relax_paper.c) in larger steps.
 *
 * The paper's update x <- x + F dt^2 is forward Euler, with step h0 = dt^2, of the overdamped
 * flow x' = F(x). This solver integrates the same flow with steps h = m h0, m = 1..flow_m, and
 * stops where the paper's scheme would:
 *  - criterion stagnation: the paper stops at the first update with |fmax(k) - fmax(k-1)| < ftol.
 *    After a step of m updates' worth, d = (fmax(k) - fmax(k-1)) / m estimates that per-update
 *    change, and the solver stops when |d| < ftol (for m = 1 the paper's own test, bit for bit).
 *    Since a long step could jump past the first such update, m is chosen from a prediction:
 *    d of the last two steps gives its rate of change r per update; the distance in updates to
 *    |d| = ftol is extrapolated linearly, and the next step covers at most half of it (down to
 *    m = 1, exact paper updates, for the last few). Where |d| is not shrinking, m doubles, up to
 *    flow_m. d decays roughly exponentially, so the linear (secant) extrapolation reaches the
 *    tolerance early: it errs towards small steps.
 *  - criterion stagnation_rel: the same with the threshold ftol fmax(k-1) (per update: stop when
 *    |d| < ftol fmax(k-1); m = 1 is the paper's test bit for bit), and the prediction aims at
 *    the threshold ftol fmax of now. That threshold moves too, by ftol d per update, which the
 *    prediction leaves out: while fmax falls the threshold falls and the stop comes later than
 *    predicted (small steps again); while it rises, earlier by a factor 1 + ftol d / |r|, far
 *    inside the halving of the predicted distance unless |d| itself changes at a relative rate
 *    below ftol.
 *  - criterion force: fmax < ftol does not depend on the step; m doubles up to flow_m (Euler at
 *    a fixed large stable step).
 *  - fixed_updates = N: no test at all, as in the paper's scheme; the steps add up to exactly N
 *    paper updates: m doubles up to flow_m but never beyond half of what is left, so the steps
 *    halve towards the end and the last one or two are single paper updates (the relaxation's
 *    fmax_prev is then fmax one paper update before the end, as for the paper's scheme).
 * The first step of every relaxation is m = 1, so a relaxation that the paper's scheme stops
 * after one update (as it does late in a run) is the paper's, bit for bit; with flow_m = 1 every
 * step is, and the whole run is the paper scheme's (verify/check_solvers.c and, for
 * the readings, check_readings.c check the hash).
 * Steps are taken only where cf_scene_validate allows them: flow_m dt^2 times the stiffness
 * bound <= 1 for stagnation, stagnation_rel and fixed_updates (every mode decays without
 * oscillating, as under the paper's scheme: successive maxima compare as they do there, and
 * after N updates' worth no mode has the wrong sign), < 2 for force (stable).
 * Slip: cfi_forces applies the sliding rule (slip_site = substrate: a substrate node; bottom: the
 * x of a row-1 node) at the start of each step, as the paper's scheme does at each update. A
 * sliding node's own x stiffness k (its neighbours held) is within the bound, so h k <= 1: under
 * the gate (driven by Fx) a step leaves Fx' = Fx (1 - h k), of the same sign; under Coulomb
 * (driven by Fx - vth) Fx' >= vth. A large step never throws a node past its rest point or,
 * under Coulomb, past the threshold; the gate stops it up to h k |Fx| late in force (the paper:
 * h0 k |Fx|), the same O(m h0) error as everywhere else.
 * `updates` counts steps, i.e. force evaluations after the first, not paper updates.
 *
 * Solver flow2: the same, but a step of m > 1 updates is second order (Heun-like):
 *   x1 = x + h F(x),  x <- x + h ((1 - c) F(x) + c F(x1)),  h = m dt^2,  c = (m - 1) / (2 m),
 * two force evaluations, both counted in `updates`. For the linearised flow x' = -A x, m paper
 * updates multiply by (1 - h0 A)^m = 1 - m h0 A + m (m - 1)/2 h0^2 A^2 - ..., and this step by
 * 1 - h A + c h^2 A^2: the same to second order in h0 A (c m^2 = m (m - 1)/2), so the error
 * against the paper's end point falls from O(m) to O(m^2 h0) per unit flow time. A step of m = 1
 * is the paper's update, bit for bit, as in flow. Its amplification g(z) = 1 - z + c z^2 of a
 * mode with z = h lambda lies in [0, 1) for z <= 1 and in (-1, 1) for z < 2 (c <= 1/2, and
 * c >= 1/4 for m >= 2), so flow's bounds on flow_m hold unchanged.
 * With the trajectory that close, the stopping update dominates the error: where a step of
 * m > 1 meets the stagnation test (the prediction above missed the stop), or where the per-update
 * change d of the max force changes sign between two steps (fmax turned from falling to rising or
 * back: |d| passed through zero inside the step, so the paper's |fmax(k) - fmax(k-1)| < ftol may
 * have fired there although neither end of the step shows it), flow2 goes back to the step's
 * start and takes single paper updates until the paper's own test fires (at most m more
 * evaluations, plus one to recompute the forces there, all counted).
 * Gate rule (either slip site): where the node with the max force switches between pinned and
 * sliding, fmax jumps within one update and the paper's test may fire on the jump (gate_switch
 * says when; it is frequent with slip_site = bottom, whose row-1 nodes carry the adhesion
 * springs' large forces). flow2 checks for such a switch at the step's predictor and end, goes
 * back and takes the step's m updates singly; if the paper's test has not fired by then, long
 * steps resume. (In every run measured the predictor's check is the one that fires: removing
 * the end's check changed no test, hash or update count. It stays for a node that switches
 * between the predictor's point and the end of a step, which the predictor cannot see.)
 * flow (no saved start) cannot go back: it steps over these stops, which is why it departs
 * from the paper's break history more often with slip_site = bottom (docs/performance.md,
 * "flow with the other readings"). */
#include "sim.h"

#include <math.h>

static int gate_switch(cf_sim *sim, double f2_start, double f2_end);

/* flow2: one second-order step of h = m dt^2 (m > 1), from the forces at the current positions
 * (in fx, fy; f2 their max squared). Scratch: cf_solver_aux arrays 0-3 hold the start positions
 * and forces. *switched: with gate, whether gate_switch saw a switch at the predictor's point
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
 * |fmax(k) - fmax(k-1)| < ftol can fire at that update: with vth = 1e-4 the jump is ~2e-7 at
 * fmax 0.025, against ftol = 1e-7. A step of m updates sums the jump with m updates of change
 * and cannot see it. (Coulomb starts a node from Fx - vth = 0: no jump.) The start forces are
 * those move2 saved; a pinned node's Fx is exactly 0 (relax_paper.c zeroes it). */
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
    if (!(d * r < 0.0)) return grow; /* |d| not shrinking: no stop ahead on this trend */
    u = (FABS(d) - thr) / FABS(r) - 0.5 * (double)m_last;
    if (u < 2.0) return 1;
    u *= 0.5;
    return u >= (double)grow ? grow : (int64_t)u;
}

/* Scratch of flow2 (flow has none): the positions and forces at the start of a step. */
int cfi_flow2_scratch_arrays(int L, int H)
{
    (void)L;
    (void)H;
    return 4;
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
                             (second && m > 1 && have_prev && d * d_prev < 0.0));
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
        d = (f - prev) / (double)m;
    }
    cfi_relax_end(sim, n, prev, f);
    return st;
}
