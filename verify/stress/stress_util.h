/* stress_util.h - shared helpers of the stress programs (verify/stress/, make stress): a sim in a
 * malloc'ed workspace, a wall clock, a run loop with a per-timestep hook, and the elastic energy.
 * White-box: the programs include sim.h to reach what the public API hides (dt beyond the
 * validator's bound, one-ulp perturbations of the lattice). */
#ifndef CF_STRESS_UTIL_H
#define CF_STRESS_UTIL_H

#include "clayfilm.h"
#include "sim.h"

typedef struct stress_sim {
    void *mem;
    cf_sim *sim;
} stress_sim;

/* cf_init of s (validated) into w; NULL with a message on stderr if it cannot. */
cf_sim *stress_open(stress_sim *w, const cf_scene *s);
void stress_close(stress_sim *w);

/* A scene from a file, or exit(2) with the parser's message. */
void stress_load(const char *path, cf_scene *s);

double stress_now(void); /* seconds, monotonic */

/* Step until done, an error, or max_steps; hook (may be NULL) after every CF_OK step.
 * Returns the final status: CF_OK when the run ended by its stop rule. */
cf_status stress_run(cf_sim *sim, int max_steps, void (*hook)(cf_sim *, void *), void *ctx);

/* 1/2 sum over intact springs of (len - l0)^2: the elastic energy (unit stiffness). */
double stress_energy(const cf_sim *sim);
/* Largest |strain| of an intact spring, and largest |coordinate| of a node. */
double stress_max_strain(const cf_sim *sim);
double stress_max_coord(const cf_sim *sim);

/* One-line summary of a finished or failed run: status outcome steps breaks updates time. */
void stress_print_result(const char *label, const cf_sim *sim, cf_status st, double seconds);

#endif
