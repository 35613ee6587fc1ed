/* fracture.c - which spring breaks next (docs/model.md, Breaking), with the deterministic tie rule:
 *  1. candidates: intact springs whose strain (tension_only) or |strain| exceeds the threshold,
 *     S2 for adhesion springs and S1 for all others;
 *  2. ties: every candidate whose measure m satisfies m >= m_max - tie_tol * m_max "shares" the
 *     highest strain (floating-point mirror images differ in the last bits);
 *  3. among those, the one whose undeformed midpoint is nearest the horizontal centre (L-1)/2
 *     breaks; distances are compared exactly as integers |2 x_mid - (L - 1)|;
 *  4. an exact tie in distance (a mirror pair, or springs in different rows) goes to the lowest
 *     canonical index: lower row first, then the left one. (Horizontal springs come before
 *     vertical ones in the canonical order, but a horizontal and a vertical spring are never at
 *     the same distance: |2 x_mid - (L-1)| has the parity of L for one and not the other.) */
#include "sim.h"

#include <math.h>

static double measure(const cf_sim *sim, int s)
{
    const double e = cfi_spring_strain(sim, s);
    return sim->sc.tension_only ? e : fabs(e);
}

static double threshold(const cf_sim *sim, int s)
{
    return cfi_spring_kind_of(sim, s) == CF_SPRING_ADHESION ? sim->sc.S2 : sim->sc.S1;
}

/* Twice the undeformed midpoint's distance from the centre: an exact integer. */
static int centre_distance2(const cf_sim *sim, int s)
{
    int a, b, d;
    cfi_spring_nodes(sim, s, &a, &b);
    d = (a % sim->L) + (b % sim->L) - (sim->L - 1);
    return d < 0 ? -d : d;
}

int cfi_break_candidate(const cf_sim *sim)
{
    double m_max = 0.0, cut;
    int s, best = -1, best_d = 0, any = 0;
    for (s = 0; s < sim->springs; s++) {
        double m;
        if (sim->broken[s]) continue;
        m = measure(sim, s);
        if (m > threshold(sim, s)) {
            if (!any || m > m_max) m_max = m;
            any = 1;
        }
    }
    if (!any) return -1;
    cut = m_max - sim->sc.tie_tol * m_max;
    for (s = 0; s < sim->springs; s++) { /* ascending s: the first at a distance wins (rule 4) */
        double m;
        int d;
        if (sim->broken[s]) continue;
        m = measure(sim, s);
        if (!(m > threshold(sim, s)) || m < cut) continue;
        d = centre_distance2(sim, s);
        if (best < 0 || d < best_d) {
            best = s;
            best_d = d;
        }
    }
    return best;
}

void cfi_break_spring(cf_sim *sim, int s)
{
    cf_break_event *e = &sim->history[sim->n_breaks++];
    e->timestep = sim->T;
    e->spring = s;
    e->strain = cfi_spring_strain(sim, s);
    e->updates = sim->updates;
    sim->broken[s] = 1;
    sim->k[s] = 0.0;
    sim->dirty = 1;
}
