/* util.h - helpers that two or more test files share, so that each is written once: files and
 * runs of the CLI, scenes, the lattice's canonical indices, comparing runs, one relaxation by
 * hand, and the checks the solvers of criterion force (fire, cg) have in common. White box: some
 * take struct cf_sim apart (src/core/sim.h). A helper that one file needs stays in that file. */
#ifndef CF_VERIFY_UTIL_H
#define CF_VERIFY_UTIL_H

#include <stddef.h>
#include <stdint.h>

#include "clayfilm.h"
#include "runner.h"
#include "sim.h"

/* ---- files and the CLI -------------------------------------------------------------------- */

/* The file at path into buf (at most cap - 1 bytes, NUL-terminated; buf is "" on failure): its
 * length, or -1 when it cannot be opened. */
long cft_slurp(const char *path, char *buf, size_t cap);

/* Write n bytes (or the string text) to path, replacing it: 0 on success. */
int cft_write_bytes(const char *path, const void *bytes, size_t n);
int cft_write_text(const char *path, const char *text);

/* Lines of s (newline characters). */
int cft_count_lines(const char *s);

/* Make dir an empty directory (under CFT_TMP, whose parents it creates): 0 on success. */
int cft_fresh_dir(const char *dir);

/* The exit status of a command from system()'s or pclose()'s return value; -1 when it did not
 * exit normally. */
int cft_exit_status(int rc);

/* The CLI under test with ARGS, stdin from /dev/null, stdout and stderr into DIR/stdout.txt and
 * DIR/stderr.txt: its exit status. */
int cft_cli(const char *dir, const char *args);

/* ---- scenes ------------------------------------------------------------------------------- */

/* The default scene with an L x H film. */
void cft_film_scene(cf_scene *s, int L, int H);

/* The small film, L = 12, H = 3 with every other key at its default (scenes/small.scene): a
 * whole run is 159 timesteps and about 2.4e6 updates. */
void cft_small_film(cf_scene *s);

/* A scene file (through the CLI's reader, over the defaults), or golden/NAME.scene: 0 when it
 * loads. */
int cft_load_scene(const char *path, cf_scene *s);
int cft_load_golden(const char *name, cf_scene *s);

/* ---- the lattice (canonical order of include/clayfilm.h) ---------------------------------- */

int cft_node(int L, int i, int j);           /* node (i, j); row 0 is the substrate */
int cft_h_index(int L, int i, int j);        /* horizontal spring (i, j)-(i+1, j), j >= 1 */
int cft_v_index(int L, int H, int i, int j); /* vertical spring (i, j)-(i, j+1); j = 0: adhesion */

/* Break spring s as a break does (broken, no stiffness), without recording an event. */
void cft_break_by_hand(cf_sim *sim, int s);

/* Set the natural length of the top row's horizontal springs to l (the state after drying step
 * 1 when l = d_1, every other spring left at its length). */
void cft_dry_top_row(cf_sim *sim, double l);

/* ---- runs and their comparison ------------------------------------------------------------ */

/* One node on its adhesion spring alone: a 2 x 1 film of scene s (which sets the solver,
 * criterion, ftol, k, cap) with its horizontal spring broken by hand and node (0, 1) at height
 * y. The solver checks below relax it with cfi_relax. */
cf_sim *cft_one_node_open(cft_sim *w, const cf_scene *s, double y);

/* What a relaxation leaves in last_relax: the one node relaxed in n > 2 evaluations, and the
 * same relaxation capped at n - 1, which must stop there with the update limit, its last fmax
 * the full run's fmax_prev bit for bit (the runs are the same up to there); and from the film at
 * rest (no force), no evaluation and both readings the start's fmax, 0. */
void cft_check_readings(cft *t, const char *what, const cf_scene *s, double y);

/* The solver writes nothing outside its workspace: the one node relaxed in a workspace of
 * exactly cf_workspace_bytes() bytes at each of the 16 alignments of its start, between canaries
 * of 64 bytes that must stay as they were; it ends CF_OK after `updates` evaluations (0: any
 * number > 0). A 2 x 1 film has 4 nodes, so no padding follows the last array: a write one past
 * it lands in the alignment slack, or past the caller's buffer. */
void cft_check_inside_workspace(cft *t, const char *what, const cf_scene *s, double y,
                                int64_t updates);


/* a and b are the same double, bit for bit (0.0 and -0.0 differ, a NaN equals its own bits). */
int cft_same_bits(double a, double b);

/* The largest coordinate difference, max |ax - bx|, |ay - by| over nodes [from, to). */
double cft_max_distance(const double *ax, const double *ay, const double *bx, const double *by,
                        int from, int to);
/* The same over every node of two sims of one lattice. */
double cft_max_dx(const cf_sim *a, const cf_sim *b);
/* The arrays no relaxation may change (l0, k, broken, the substrate's x and y), copied into a
 * malloc'ed buffer (NULL when out of memory; the caller frees it), and whether sim's arrays are
 * still those bytes. */
unsigned char *cft_fixed_arrays_copy(const cf_sim *sim);
int cft_fixed_arrays_same(const cf_sim *sim, const unsigned char *copy);

/* Step until timestep T or the end of the run: 0, or the failing step's status. */
int cft_step_to(cf_sim *sim, int T);

/* Every substrate node exactly at its lattice site (i, 0). */
int cft_substrate_at_rest(const cf_sim *sim);

/* Elastic energy, sum over springs of k (len - l)^2 / 2 (broken springs have k = 0), and the
 * largest net force on a sample node, both recomputed here from the positions (hypot for the
 * force: independent of the core's order and of its force arrays). */
double cft_energy(const cf_sim *sim);
double cft_max_force_from_positions(const cf_sim *sim);

/* A fixed-seed 64-bit LCG (Knuth's MMIX constants): the next state, and a uniform double in
 * [0, 1) from its top 53 bits. */
uint64_t cft_lcg_next(uint64_t *state);
double cft_lcg_uniform(uint64_t *state);

/* ---- one relaxation by hand --------------------------------------------------------------- */

/* Open s in w and do what cf_step does before its first relaxation (T = 1, drying step 1), then
 * relax once: the sim (left open for its positions; close w) or NULL, with the status in *st. */
cf_sim *cft_relax_t1(cft_sim *w, const cf_scene *s, cf_status *st);

/* The same, closed again: the updates of that relaxation (-1 if s cannot be opened), its status
 * and its record. */
int64_t cft_t1_updates(const cf_scene *s, cf_status *st, cf_relax_record *rec);

/* Timestep 1 of the default scene (L = 20, H = 8) under criterion force at ftol, relaxed by
 * `solver` (flow_m for flow): its positions into *x, *y (the caller frees them) and its max
 * force into *fmax; the evaluations, or -1 on a failure. */
int64_t cft_equilibrium(cf_solver solver, int flow_m, double ftol, double **x, double **y,
                        double *fmax);

/* ---- solvers of criterion force only (fire, cg) ------------------------------------------- */

/* Timestep 1 of the default scene at ftol 1e-11: `solver` reaches the equilibrium that flow at
 * its largest stable step reaches (the paper scheme's: docs/performance.md) within 1e-9, below
 * ftol, in at most max_evals evaluations. */
void cft_check_equilibrium(cft *t, cf_solver solver, const char *name, int64_t max_evals);

/* The whole run of golden/small_force with `solver`: the pinned hash, and the paper scheme's 7
 * adhesion breaks at its timesteps in 159 timesteps. Which spring of a mirror pair breaks is not
 * held to the paper's: at T = 10 the two candidates' strains agree to ~1e-10 at equilibrium, and
 * which one leads at ftol 1e-7 depends on the path (docs/performance.md). */
void cft_check_small_force(cft *t, cf_solver solver, const char *name, uint64_t hash);

/* What a solver of criterion force only refuses, on the key that makes it wrong (stagnation on
 * criterion, slip on vth, fixed_updates on fixed_updates: so that a scene file may name the
 * solver first), the errors it must return (an evaluation cap of 20 is CF_ERR_UPDATE_LIMIT after
 * exactly 20, a NaN position CF_ERR_NAN), and its workspace under criterion force: the paper
 * scheme's plus scratch_arrays node arrays. */
void cft_check_force_only(cft *t, cf_solver solver, const char *name, int scratch_arrays);

/* Relaxations far from equilibrium: an 8 x 2 film under `solver` (criterion force, ftol 1e-9),
 * stepped past its first breaks, then `count` times restored and every sample node moved by up
 * to `amp` in x and y (seeded, reproducible) and relaxed (cfi_relax). Each must end CF_OK with
 * the max force, recomputed from the positions, below ftol, or with CF_ERR_UPDATE_LIMIT after
 * at most max_updates evaluations; any other end fails, and so do more than max_evals
 * evaluations in all. Returns how many ended CF_OK. */
int cft_check_perturbed(cft *t, cf_solver solver, const char *name, int count, double amp,
                        int64_t max_evals);

#endif
