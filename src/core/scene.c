/* scene.c - the scene's defaults, its validation (field name and allowed range for every
 * error), and printable names of the library's enums. */
#include "sim.h"

#include <float.h>
#include <math.h>

void cf_scene_default_for(cf_scene *s, uint32_t magic)
{
    if (!s) return;
    s->magic = magic;
    if (magic != CF_SCENE_MAGIC) return; /* another layout: its fields are not ours to write */
    s->L = 20;
    s->H = 8;
    s->S1 = 0.1;
    s->S2 = 0.05;
    s->td = 1;
    s->b = 0.05;
    s->r = 1.1;
    s->dry_tol = 1e-7;
    s->dt = 0.005;
    s->ftol = 1e-7;
    s->criterion = CF_CRIT_STAGNATION;
    s->breaks = CF_BREAK_ONE;
    s->adhesion_dries = 0;
    s->tension_only = 1;
    s->tie_tol = 1e-9;
    s->vth = HUGE_VAL; /* +inf on IEEE-754: no slip */
    s->slip_ky = 1.0;
    s->slip_rule = CF_SLIP_GATE;
    s->stop = CF_STOP_DRIED;
    s->max_steps = 100000;
    s->max_updates = 1000000000;
    s->solver = CF_SOLVER_PAPER;
    s->fixed_updates = 0;
    s->dry_schedule = CF_DRY_LAG;
    s->slip_site = CF_SLIP_SUBSTRATE;
    s->peel_rule = CF_PEEL_ALL;
    s->substrate_k = 0.0;
    s->flow_m = 100;
    s->k = 1.0;
}

/* Gershgorin bound on the stiffness matrix's largest eigenvalue: a sample node has at most four
 * unit springs (8 while no spring is compressed below half its natural length); a slipping
 * substrate node has one spring and the vertical hold. Gradient descent with step h = dt^2 is
 * stable for h * bound < 2; beyond it a run can end with a "result" before the growth shows
 * (the stagnation criterion stops on any two equal successive force maxima). */
static double stiffness_bound(const cf_scene *s)
{
    const double k = s->k > 0.0 ? s->k : 1.0; /* an out-of-range k is reported on its own key */
    /* substrate springs (only on a sliding substrate): two more per substrate node, each
     * adding at most 2 substrate_k to the row sum */
    const double springs = s->slip_site == CF_SLIP_SUBSTRATE ? 4.0 * s->substrate_k : 0.0;
    const double slip = s->vth <= DBL_MAX ? (2.0 + s->slip_ky) + springs : 0.0;
    return k * (slip > 8.0 ? slip : 8.0);
}

static int in_open_closed(double v, double lo, double hi) { return v > lo && v <= hi; }

#define REJECT(name, range)                  \
    do {                                     \
        if (field) *field = (name);          \
        if (why) *why = (range);             \
        return CF_ERR_RANGE;                 \
    } while (0)

cf_status cf_scene_validate(const cf_scene *s, const char **field, const char **why)
{
    if (field) *field = "";
    if (why) *why = "";
    if (!s) { if (why) *why = "scene is NULL"; return CF_ERR_ARG; }
    if (s->magic != CF_SCENE_MAGIC) {
        if (field) *field = "magic";
        if (why)
            *why = s->magic >> 24 == CF_SCENE_MAGIC >> 24
                       ? "scene made against another clayfilm.h (its cf_scene has another "
                         "layout or size): rebuild the program with this library's header"
                       : "scene not made by cf_scene_default()";
        return CF_ERR_ARG;
    }
    if (s->L < 2 || s->L > CF_MAX_SIDE) REJECT("L", "an integer in [2, 4096]");
    if (s->H < 1 || s->H > CF_MAX_SIDE - 1) REJECT("H", "an integer in [1, 4095]");
    if (!in_open_closed(s->S1, 0.0, 1e6)) REJECT("S1", "a number in (0, 1e6]");
    if (!in_open_closed(s->S2, 0.0, 1e6)) REJECT("S2", "a number in (0, 1e6]");
    if (s->td < 1 || s->td > 100000) REJECT("td", "an integer in [1, 100000]");
    if (!in_open_closed(s->b, 0.0, 10.0)) REJECT("b", "a number in (0, 10]");
    if (!in_open_closed(s->r, 1.0, 100.0)) REJECT("r", "a number in (1, 100]");
    /* d_min = exp(-b / ln r) must stay a length: much below 1e-3 strains lose all meaning */
    if (!(s->b <= 7.0 * cf_log(s->r)))
        REJECT("r", "a number in (1, 100] with b / ln r <= 7 "
                    "(d_min = exp(-b / ln r) >= e^-7, about 9.1e-4)");
    if (!(s->dry_tol > 0.0 && s->dry_tol < 1.0)) REJECT("dry_tol", "a number in (0, 1)");
    if (!in_open_closed(s->k, 0.0, 1000.0)) REJECT("k", "a number in (0, 1000]");
    if (!(s->dt > 0.0 && s->dt * s->dt * stiffness_bound(s) < 2.0))
        REJECT("dt", "a number with dt^2 k bound < 2, bound = max(8, 2 + slip_ky + 4 "
                     "substrate_k) with slip on the substrate, else 8 (dt < 0.5 at k = 1): "
                     "larger steps make x <- x + F dt^2 unstable");
    if (!(s->ftol > 0.0 && s->ftol < 1.0)) REJECT("ftol", "a number in (0, 1)");
    if (s->criterion != CF_CRIT_FORCE && s->criterion != CF_CRIT_STAGNATION &&
        s->criterion != CF_CRIT_STAGNATION_REL)
        REJECT("criterion", "force, stagnation or stagnation_rel");
    if (s->breaks != CF_BREAK_ONE && s->breaks != CF_BREAK_UNTIL_STABLE)
        REJECT("breaks", "one or until_stable");
    if (s->adhesion_dries != 0 && s->adhesion_dries != 1) REJECT("adhesion_dries", "0 or 1");
    if (s->tension_only != 0 && s->tension_only != 1) REJECT("tension_only", "0 or 1");
    if (!(s->tie_tol >= 0.0 && s->tie_tol <= 1e-2)) REJECT("tie_tol", "a number in [0, 0.01]");
    if (!(s->vth >= 0.0)) REJECT("vth", "a number >= 0, or inf (no slip)");
    if (!in_open_closed(s->slip_ky, 0.0, 1e6)) REJECT("slip_ky", "a number in (0, 1e6]");
    if (s->slip_rule != CF_SLIP_GATE && s->slip_rule != CF_SLIP_COULOMB)
        REJECT("slip_rule", "gate or coulomb");
    if (s->stop != CF_STOP_DRIED && s->stop != CF_STOP_FIRST && s->stop != CF_STOP_BOTH)
        REJECT("stop", "dried, first or both");
    if (s->max_steps < 1 || s->max_steps > 100000000)
        REJECT("max_steps", "an integer in [1, 100000000]");
    /* a whole run's count, at most (max_steps + springs) x max_updates, must fit an int64_t */
    if (s->max_updates < 1 || s->max_updates > CF_MAX_UPDATES)
        REJECT("max_updates", "an integer in [1, 1e10]");
    if (s->solver != CF_SOLVER_PAPER && s->solver != CF_SOLVER_FLOW &&
        s->solver != CF_SOLVER_FIRE && s->solver != CF_SOLVER_CG &&
        s->solver != CF_SOLVER_FLOW2 && s->solver != CF_SOLVER_NEWTON)
        REJECT("solver", "paper, flow, fire, cg, flow2 or newton");
    /* fire, cg and newton minimise: they have no stagnation reading (their force maxima do not
     * follow the paper's trajectory) and no slip gate (FIRE's inertia would carry a pinned node
     * on, a line search or a Hessian needs F to be a gradient). Reported on the other key, so
     * that a scene file may set `solver` before `criterion`. */
    if (s->solver == CF_SOLVER_FIRE || s->solver == CF_SOLVER_CG ||
        s->solver == CF_SOLVER_NEWTON) {
        if (s->criterion != CF_CRIT_FORCE)
            REJECT("criterion", "force with solver fire, cg or newton (they minimise: no "
                                "stagnation reading)");
        if (s->fixed_updates != 0) REJECT("fixed_updates", "0 with solver fire, cg or newton");
        if (s->vth <= DBL_MAX) REJECT("vth", "inf (no slip) with solver fire, cg or newton");
    }
    if (s->fixed_updates < 0 || s->fixed_updates > 1000000000)
        REJECT("fixed_updates", "an integer in [0, 1000000000] (0: relax by the criterion)");
    if (s->dry_schedule != CF_DRY_LAG && s->dry_schedule != CF_DRY_FRONT)
        REJECT("dry_schedule", "lag or front");
    if (s->slip_site != CF_SLIP_SUBSTRATE && s->slip_site != CF_SLIP_BOTTOM)
        REJECT("slip_site", "substrate or bottom");
    if (s->peel_rule != CF_PEEL_ALL && s->peel_rule != CF_PEEL_SIDE)
        REJECT("peel_rule", "all or side");
    if (!(s->substrate_k >= 0.0 && s->substrate_k <= 1e6))
        REJECT("substrate_k", "a number in [0, 1e6] (0: no substrate springs)");
    /* The substrate springs join substrate nodes, which move only when the substrate slides:
     * anywhere else they would be silently ignored. Blamed on the other key, so that a scene
     * file may set substrate_k before vth or slip_site. */
    if (s->substrate_k > 0.0 && !(s->vth <= DBL_MAX))
        REJECT("vth", "a finite number >= 0 when substrate_k > 0 (substrate springs act only "
                      "while the substrate slides)");
    if (s->substrate_k > 0.0 && s->slip_site != CF_SLIP_SUBSTRATE)
        REJECT("slip_site", "substrate when substrate_k > 0 (the springs join the substrate "
                            "nodes, which do not move with slip_site = bottom)");
    if (s->flow_m < 1 || s->flow_m > 1000000) REJECT("flow_m", "an integer in [1, 1000000]");
    if (s->solver == CF_SOLVER_FLOW || s->solver == CF_SOLVER_FLOW2) {
        /* Stagnation (absolute or relative) compares force maxima of successive steps, which
         * means what it means for the paper's scheme only while every mode decays
         * monotonically: h bound <= 1. The same for fixed_updates, whose end state should have
         * every mode of the paper's sign. Only criterion force alone needs no more than
         * stability. Every reading (criterion, fixed_updates, slip_site) is taken by flow and
         * flow2 alike (relax_flow.c says how each matches the paper's scheme). */
        const double h = (double)s->flow_m * s->dt * s->dt * stiffness_bound(s);
        if (s->criterion == CF_CRIT_FORCE && s->fixed_updates == 0 ? !(h < 2.0) : !(h <= 1.0))
            REJECT("flow_m", "an integer in [1, 1000000] with flow_m dt^2 bound <= 1 (criterion "
                             "stagnation or stagnation_rel, or fixed_updates > 0) or < 2 "
                             "(criterion force, fixed_updates = 0); bound = k max(8, 2 + "
                             "slip_ky + 4 substrate_k) with slip (vth finite), else 8 k");
    }
    return CF_OK;
}

const char *cf_status_name(cf_status st)
{
    switch (st) {
    case CF_OK: return "ok";
    case CF_ERR_ARG: return "bad argument";
    case CF_ERR_RANGE: return "value out of range";
    case CF_ERR_WORKSPACE: return "workspace too small";
    case CF_ERR_NAN: return "NaN or infinite force";
    case CF_ERR_DIVERGED: return "relaxation diverged";
    case CF_ERR_UPDATE_LIMIT: return "relaxation update limit reached";
    case CF_ERR_STEP_LIMIT: return "timestep limit reached";
    case CF_ERR_DONE: return "run already ended";
    case CF_ERR_CKPT_FORMAT: return "not a checkpoint of this format version";
    case CF_ERR_CKPT_CORRUPT: return "checkpoint truncated or corrupted";
    case CF_ERR_CKPT_SCENE: return "checkpoint of another scene";
    }
    return "unknown status";
}

const char *cf_outcome_name(cf_outcome o)
{
    switch (o) {
    case CF_OUTCOME_NONE: return "none";
    case CF_OUTCOME_CRACK: return "crack";
    case CF_OUTCOME_PEEL: return "peel";
    case CF_OUTCOME_BOTH: return "both";
    }
    return "unknown";
}
