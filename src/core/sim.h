/* sim.h - private to the core (and to white-box tests in verify/): the simulation state that
 * lives in the workspace, and the functions the core's files share. Those are cfi_: global
 * only so that the library's objects can call each other, and no part of the API
 * (verify/check_symbols.sh lets the library export no other cf_ name than clayfilm.h's). */
#ifndef CF_SIM_H
#define CF_SIM_H

#include "clayfilm.h"

/* One relaxation's record, kept for instrumented checks (verify/) and the summary. */
typedef struct cf_relax_record {
    int64_t updates;   /* updates applied by the last relaxation */
    double fmax_first; /* max node force when it started */
    double fmax_prev;  /* max node force one update before it stopped (= first if 0 updates) */
    double fmax_last;  /* max node force where it stopped */
} cf_relax_record;

/* What the caller asked to be traced (cf_trace_set, cf_capture_set) and where the current
 * timestep stands (trace.c). */
typedef struct cfi_trace_state {
    int64_t next;         /* the run's update count at which the solvers call cfi_trace_note:
                           * the nearer of next_record and capture_at (forces.h) */
    int64_t step_base;    /* the run's update count when the current timestep began */
    cf_trace_record *records; /* the caller's buffer, capacity records, filled of them */
    size_t capacity, filled;
    uint64_t lost;        /* records that found the buffer full since the last take */
    int64_t every;        /* 0: no records */
    int64_t next_record;  /* the run's update count of the next record */
    cf_capture *capture;  /* the caller's, or NULL */
    int64_t capture_at;   /* the run's update count of a capture inside this timestep */
} cfi_trace_state;

/* "Never" for the update counts above. */
#define CFI_NEVER INT64_MAX

struct cf_sim {
    cf_scene sc;       /* a copy of the scene */
    int L, H;
    int nodes;         /* (H+1) L */
    int springs;       /* H(L-1) + H L */
    int n_horizontal;  /* H(L-1): springs [0, n_horizontal) are horizontal */
    int slip;          /* 1 when vth is finite: substrate nodes move */

    /* Arrays in the workspace, canonical order (see clayfilm.h). */
    double *x, *y;     /* node positions */
    double *fx, *fy;   /* net force on each node at the current positions */
    double *sfx, *sfy; /* force of each spring on its lower-index end a, from b */
    double *l0;        /* natural length of each spring */
    double *k;         /* stiffness: 1 intact, 0 broken (so the force loop has no branch) */
    unsigned char *broken;
    int *parent;       /* union-find scratch: max(nodes, (L+1)(H+1)) entries */
    int *scratch;      /* per-piece / per-cluster scratch: twice the length of parent */
    cf_break_event *history; /* springs entries */
    double *widths;    /* L entries */
    double *solver_scratch; /* the solver's scratch node arrays (relax.c's table), the last
                             * arrays of the workspace; see cfi_solver_scratch */

    /* Run state. */
    int T;             /* timesteps done */
    int64_t updates;
    int n_breaks;
    int t_crack, t_peel, t_hcrack;
    int done;
    cf_status error;   /* the first error of the run: cf_step returns it from then on */
    int dirty;         /* lengths changed or a spring broke since the last relaxation */
    double d_min;
    int layer_step_sat; /* the drying step at which a layer counts as saturated */
    cf_relax_record last_relax;
    double fmax;       /* max node force at the end of the last relaxation */

    /* Derived results of the current state (refreshed by cfi_topology_update). */
    int pieces, cracks_top, cracks_through, cracks_half, cracks_pieces, n_widths;

    int slip_bottom;   /* 1 when vth is finite and slip_site = bottom: the substrate is fixed
                        * and row 1 obeys the sliding rule horizontally (forces.c) */
    int solver_stride; /* doubles from one solver scratch array to the next */
    cfi_trace_state trace; /* not run state: no checkpoint or hash sees it */
};

/* The core is built -ffreestanding, which turns off the compiler's builtins: sqrt and fabs
 * would be calls into libm (one per spring and update), and a call cannot be vectorised. The
 * builtins are the same IEEE-754 operations (sqrt correctly rounded, fabs a sign-bit clear),
 * inlined as instructions where the target has them and calls to libm where it has not. */
#if defined(__GNUC__)
#define SQRT __builtin_sqrt
#define FABS __builtin_fabs
#else
#include <math.h>
#define SQRT sqrt
#define FABS fabs
#endif

/* lattice.c: the workspace an L x H film needs with `scratch_arrays` node arrays of solver
 * scratch, alignment slack included, and the undeformed lattice of scene s built in mem (any
 * alignment; the sim is returned, run state left to the caller). */
uint64_t cfi_lattice_bytes(int L, int H, int scratch_arrays);
cf_sim *cfi_lattice_build(const cf_scene *s, int scratch_arrays, void *mem);
/* lattice.c: geometry, spring index <-> nodes. */
void cfi_spring_nodes(const cf_sim *sim, int s, int *a, int *b);
cf_spring_kind cfi_spring_kind_of(const cf_sim *sim, int s);
double cfi_spring_length(const cf_sim *sim, int s);
double cfi_spring_strain(const cf_sim *sim, int s); /* (len - l) / l */

/* drying.c: set every natural length for timestep T; returns 1 if any length changed.
 * *saturated = 1 when every layer is within dry_tol of d_min. */
int cfi_drying_apply(cf_sim *sim, int T, int *saturated);

/* forces.h: the kernel and the toolkit of the solvers (forces.c). */

/* relax.c, the dispatcher: relax with the scene's solver (fills sim->last_relax), and the node
 * arrays of solver scratch a scene's solver needs. */
cf_status cfi_relax(cf_sim *sim);
int cfi_solver_scratch_arrays(const cf_scene *s);

/* The solvers, leaves that use the kernel and toolkit only; relax.c's table calls them. Each
 * relaxes until its criterion holds; newton's scratch depends on the film (its band). */
cf_status cfi_relax_paper(cf_sim *sim);  /* relax_paper.c */
cf_status cfi_relax_flow(cf_sim *sim);   /* relax_flow.c: solvers flow and flow2 */
cf_status cfi_relax_fire(cf_sim *sim);   /* relax_fire.c */
cf_status cfi_relax_cg(cf_sim *sim);     /* relax_cg.c */
cf_status cfi_relax_newton(cf_sim *sim); /* relax_newton.c */
int cfi_newton_scratch_arrays(int L, int H);

/* hash.c: cf_state_hash as if the run's update count were `updates` (inside a relaxation the
 * count moves on before sim->updates, which its end adds to). */
uint64_t cfi_state_hash_at(const cf_sim *sim, int64_t updates);

/* trace.c: tracing off (cf_init); where a timestep begins and ends (cf_step); a point inside a
 * relaxation at which the run's update count is `at` >= trace.next (cfi_trace_point, forces.h). */
void cfi_trace_off(cf_sim *sim);
void cfi_trace_step_begin(cf_sim *sim);
void cfi_trace_step_end(cf_sim *sim);
void cfi_trace_note(cf_sim *sim, int64_t at);

/* fracture.c: the spring that breaks next, or -1 when no spring exceeds its threshold. */
int cfi_break_candidate(const cf_sim *sim);
void cfi_break_spring(cf_sim *sim, int s);

/* topology.c: recompute pieces, completion flags and crack counts of the current state.
 * *cracked = a (vertical) crack exists, *peeled = no adhesion spring intact,
 * *hcracked = a piece has no node in row 1. */
void cfi_topology_update(cf_sim *sim, int *cracked, int *peeled, int *hcracked);
/* topology.c: the top-row openings and their widths at the current positions. */
void cfi_top_openings(cf_sim *sim);

#endif
