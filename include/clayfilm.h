/* clayfilm.h - the one public header of clayfilm, a spring-network model of a drying clay film
 * that cracks or peels off its substrate (Sadhukhan et al., "Desiccation of a clay film:
 * Cracking versus peeling").
 *
 * MEMORY POLICY. The library never allocates. It uses no malloc/free, no VLAs, no stdio and no
 * mutable globals. All state lives in one caller-provided workspace:
 *
 *     cf_scene s;  cf_scene_default(&s);  s.L = 20;  s.H = 8;
 *     size_t n;    cf_workspace_bytes(&s, &n);          // exact size, alignment slack included
 *     void *mem = <any n bytes>;  cf_sim *sim;
 *     if (cf_init(&s, mem, n, &sim) == CF_OK) st = cf_run(sim);
 *
 * A buffer smaller than cf_workspace_bytes() is rejected with CF_ERR_WORKSPACE; there is no
 * fallback. The library keeps no pointer to the scene struct passed in (it copies it).
 *
 * NULL POINTERS. One rule for every function: a NULL pointer argument is never dereferenced.
 *  - A function that returns a cf_status returns CF_ERR_ARG for a NULL sim, scene or buffer and
 *    for a NULL required output; an output it was given is set to 0 (or NULL) first
 *    (cf_workspace_bytes, cf_init, cf_checkpoint_bytes, cf_checkpoint_save).
 *  - A function that returns a value returns 0 for a NULL sim or scene (cf_done,
 *    cf_node_count, cf_spring_count, cf_state_hash, cf_dry_saturated_timestep) or NULL
 *    (cf_breaks, cf_crack_widths, cf_positions_x, cf_positions_y), with its *count set to 0;
 *    cf_fnv1a64 returns h unchanged for NULL bytes.
 *  - cf_result_get(NULL, out) fills *out with the empty result (every field 0, outcome
 *    CF_OUTCOME_NONE); with a NULL out it writes nothing. cf_scene_default(NULL) does nothing.
 *  - Outputs marked "optional" may be NULL, and are then not written: cf_scene_validate's field
 *    and why, cf_checkpoint_save's written, the count of cf_breaks and cf_crack_widths, the
 *    count and lost of cf_trace_take. Every other output is required.
 *  - The two switches of TRACING below are the one place where NULL is a value: a NULL buffer
 *    with every = 0 turns the records off (cf_trace_set), a NULL capture the capture
 *    (cf_capture_set). A NULL buffer with every >= 1 is CF_ERR_ARG, as a NULL sim is.
 *    The sim keeps both pointers (the one exception to "keeps no pointer"): the buffer and the
 *    capture must outlive the steps that may fill them, or be switched off first.
 * verify/check_api.c calls every function of this header with NULLs and checks these answers.
 *
 * DETERMINISM. Every result is a function of the scene alone: fixed summation order, no FMA
 * contraction (build with -ffp-contract=off), no libm transcendental (cf_exp/cf_log are our own,
 * built from + - * / only), IEEE-754 sqrt and division. See docs/model.md for the model and
 * every choice in it, docs/porting.md for what a target must provide.
 */
#ifndef CLAYFILM_H
#define CLAYFILM_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CF_VERSION_STRING "0.1.0"

/* Status codes. CF_OK is 0; bad data and numerical faults are distinct codes. */
typedef enum cf_status {
    CF_OK = 0,
    CF_ERR_ARG,          /* a NULL pointer (see NULL POINTERS above), or a scene not made by
                          * this header's cf_scene_default() */
    CF_ERR_RANGE,        /* a scene field is out of its documented range */
    CF_ERR_WORKSPACE,    /* the workspace is smaller than cf_workspace_bytes() */
    CF_ERR_NAN,          /* a force or position became NaN or infinite */
    CF_ERR_DIVERGED,     /* the max node force exceeded CF_FORCE_LIMIT: the step is unstable */
    CF_ERR_UPDATE_LIMIT, /* a relaxation needed more than scene.max_updates updates */
    CF_ERR_STEP_LIMIT,   /* the run needed more than scene.max_steps timesteps */
    CF_ERR_DONE,         /* cf_step() called on a run that has already ended */
    CF_ERR_CKPT_FORMAT,  /* not a clayfilm checkpoint, or another format version */
    CF_ERR_CKPT_CORRUPT, /* a checkpoint that is truncated or fails its checksum or checks */
    CF_ERR_CKPT_SCENE    /* a checkpoint of another scene than the one the sim was made from */
} cf_status;

/* Relaxation termination (docs/model.md, Relaxation). */
typedef enum cf_criterion {
    CF_CRIT_FORCE = 0,     /* (a) max over free nodes of |net force| < ftol */
    CF_CRIT_STAGNATION = 1, /* (b) |fmax(k) - fmax(k-1)| < ftol between successive updates */
    CF_CRIT_STAGNATION_REL = 2 /* (b) read as a relative change: |fmax(k) - fmax(k-1)| <
                                * ftol fmax(k-1) (docs/model.md, open choice 30) */
} cf_criterion;

/* Breaking per timestep (docs/model.md, Breaking). */
typedef enum cf_break_mode {
    CF_BREAK_ONE = 0,         /* at most one spring per timestep (the paper read literally) */
    CF_BREAK_UNTIL_STABLE = 1 /* break the worst, relax, repeat until no candidate is left */
} cf_break_mode;

/* When a run ends (docs/model.md, Outcomes; open choice 8). */
typedef enum cf_stop {
    CF_STOP_DRIED = 0, /* the final dried state: drying saturated and a timestep broke nothing */
    CF_STOP_FIRST = 1, /* as soon as a crack or peeling completes (which comes first?) */
    CF_STOP_BOTH = 2   /* as soon as both have completed, or at the dried state */
} cf_stop;

/* How a substrate node slides when slip is on (docs/model.md, Slip). */
typedef enum cf_slip_rule {
    CF_SLIP_GATE = 0,   /* pinned while |Fx| <= vth, moves under the full Fx otherwise */
    CF_SLIP_COULOMB = 1 /* pinned while |Fx| <= vth, moves under Fx - sign(Fx) vth otherwise */
} cf_slip_rule;

/* Drying schedule of the layers (docs/model.md, Drying; open choice 32). */
typedef enum cf_dry_schedule {
    CF_DRY_LAG = 0,  /* layer p at step max(0, T - (H - p) td): every started layer shrinks */
    CF_DRY_FRONT = 1 /* only the front layer shrinks in a timestep: the front sweeps down from the
                      * top, td timesteps per layer, and starts again at the top (docs/model.md) */
} cf_dry_schedule;

/* Which nodes slide when slip is on (docs/model.md, Slip; open choice 33). */
typedef enum cf_slip_site {
    CF_SLIP_SUBSTRATE = 0, /* the substrate nodes (row 0) slide, held vertically by slip_ky */
    CF_SLIP_BOTTOM = 1     /* the substrate is fixed; the sample's bottom row (row 1) obeys the
                            * sliding rule horizontally (moves freely vertically) */
} cf_slip_site;

/* When peeling completes (docs/model.md, Outcomes; open choice 34). */
typedef enum cf_peel_rule {
    CF_PEEL_ALL = 0, /* no adhesion spring is intact */
    CF_PEEL_SIDE = 1 /* judged per side of a crack: some piece of the sample that reaches row 1
                      * has no intact adhesion spring (docs/model.md) */
} cf_peel_rule;

/* Relaxation solver. */
typedef enum cf_solver {
    CF_SOLVER_PAPER = 0, /* x <- x + F dt^2 (the paper's "simplified Verlet"), unit mass */
    CF_SOLVER_FLOW = 1,  /* the same flow x' = F by steps x <- x + F m dt^2, m up to flow_m,
                            shrunk towards 1 where the criterion is predicted to stop; its
                            `updates` count steps, i.e. force evaluations (relax_flow.c) */
    CF_SOLVER_FIRE = 2,  /* FIRE (Bitzek et al. 2006), criterion force only, no slip; `updates`
                            count force evaluations (relax_fire.c) */
    CF_SOLVER_CG = 3,    /* nonlinear conjugate gradient, Polak-Ribiere+, secant line search;
                            criterion force only, no slip; `updates` as fire (relax_cg.c) */
    CF_SOLVER_FLOW2 = 4, /* flow with second-order steps of m paper updates (two force
                            evaluations each; relax_flow.c); `updates` count evaluations */
    CF_SOLVER_NEWTON = 5 /* Newton with the projected (per-spring semi-definite) Hessian plus
                            a Levenberg shift, banded Cholesky, steps of at most 0.1 spacing;
                            criterion force only, no slip; `updates` as fire (relax_newton.c) */
} cf_solver;

/* What completed first. */
typedef enum cf_outcome {
    CF_OUTCOME_NONE = 0,  /* neither a crack nor peeling completed */
    CF_OUTCOME_CRACK = 1, /* a crack completed before peeling (or peeling never did) */
    CF_OUTCOME_PEEL = 2,  /* peeling completed before a crack (or a crack never did) */
    CF_OUTCOME_BOTH = 3   /* both completed in the same timestep */
} cf_outcome;

/* Spring kinds. */
typedef enum cf_spring_kind {
    CF_SPRING_HORIZONTAL = 0, /* (i,j)-(i+1,j), rows j = 1..H */
    CF_SPRING_VERTICAL = 1,   /* (i,j)-(i,j+1), j = 1..H-1 */
    CF_SPRING_ADHESION = 2    /* (i,0)-(i,1): substrate to the bottom sample row */
} cf_spring_kind;

#define CF_MAX_SIDE 4096           /* largest L and largest H + 1 */
#define CF_FORCE_LIMIT 1.0e6       /* a max node force above this is divergence */
#define CF_MAX_UPDATES 10000000000 /* largest max_updates: a whole run's count fits int64_t */

/* A scene: everything that determines a run. Make one with cf_scene_default(), change fields,
 * check with cf_scene_validate(). Lengths are in lattice spacings; unit mass; time in the
 * paper's units. Fields are grouped as docs/model.md presents the model; the default of each
 * is in parentheses. Fields that hold an enum are int32_t (an enum's size depends on the ABI:
 * arm-none-eabi makes them short); the comment names the enum. */
typedef struct cf_scene {
    uint32_t magic;          /* CF_SCENE_MAGIC, set by cf_scene_default(): it carries the
                                layout version and size of this struct, so a scene made by a
                                program compiled against another clayfilm.h is CF_ERR_ARG */

    /* Lattice (docs/model.md, Geometry). */
    int L;                   /* nodes per row, 2..CF_MAX_SIDE (20) */
    int H;                   /* sample rows above the substrate, 1..CF_MAX_SIDE-1 (8) */

    /* Springs and the force scale (docs/model.md, Springs and the force scale). */
    double k;                /* the stiffness of every spring, which pulls with k (len - l),
                                (0, 1000] (1). slip_ky and substrate_k are in units of k; dt,
                                ftol and vth are absolute, so a run with k equals the unit-k
                                run with dt sqrt(k), ftol / k and vth / k (bit for bit when k
                                is a power of 4); the stability bounds of dt and flow_m carry
                                a factor k */

    /* Drying (docs/model.md, Drying). */
    int td;                  /* timesteps each layer lags the one above, 1..100000 (1) */
    int adhesion_dries;      /* 1: adhesion springs dry as a layer 0, td behind layer 1 (0) */
    double b;                /* drying rate b of d_n = exp(b (r^-n - 1) / ln r), (0, 10] (0.05) */
    double r;                /* drying ratio r, (1, 100], with b / ln r <= 7 (1.1) */
    double dry_tol;          /* a layer is saturated when d_n - d_min < dry_tol, (0, 1) (1e-7) */
    int32_t dry_schedule;    /* cf_dry_schedule: which layers shrink in a timestep (lag) */

    /* Relaxation (docs/model.md, Relaxation). */
    int32_t criterion;       /* cf_criterion: when a relaxation stops (stagnation) */
    double dt;               /* relaxation step; positions move by F dt^2, dt^2 k bound < 2
                                with bound = max(8, 2 + slip_ky + 4 substrate_k) with slip on
                                the substrate, else 8: the stability bound (0.005) */
    double ftol;             /* force tolerance of every criterion, (0, 1) (1e-7) */
    int64_t max_updates;     /* update cap per relaxation; CF_ERR_UPDATE_LIMIT, [1, 1e10] (1e9) */
    int64_t fixed_updates;   /* 0: relax until the criterion holds; N >= 1: every relaxation
                                applies exactly N updates, criterion ignored, [0, 1e9]
                                (docs/model.md, open choice 31) (0) */

    /* Breaking (docs/model.md, Breaking). */
    int32_t breaks;          /* cf_break_mode: one break per timestep or until stable (one) */
    int tension_only;        /* 1: break when strain > S; 0: when |strain| > S (1) */
    double S1;               /* breaking strain of every non-adhesion spring, (0, 1e6] (0.1) */
    double S2;               /* breaking strain of the adhesion springs, (0, 1e6] (0.05) */
    double tie_tol;          /* relative strain tolerance for ties, [0, 1e-2] (1e-9) */

    /* Slip (docs/model.md, Slip). */
    int32_t slip_rule;       /* cf_slip_rule: how a sliding node moves (gate) */
    int32_t slip_site;       /* cf_slip_site: which row slides (substrate) */
    double vth;              /* slip threshold V_th >= 0; +inf = no slip (inf) */
    double slip_ky;          /* vertical stiffness holding slipping substrate nodes, in units
                                of k, (0, 1e6] (1) */
    double substrate_k;      /* springs of natural length 1 joining neighbouring substrate
                                nodes, which never dry or break: stiffness in units of k, 0 =
                                none, [0, 1e6]; they act only while the substrate slides, so
                                substrate_k > 0 requires vth finite and slip_site = substrate
                                (docs/model.md, open choice 35) (0) */

    /* End of the run (docs/model.md, Outcomes). */
    int32_t stop;            /* cf_stop: when the run ends (dried) */
    int32_t peel_rule;       /* cf_peel_rule: when peeling completes (all) */
    int max_steps;           /* timestep cap; reaching it is CF_ERR_STEP_LIMIT, >= 1 (100000) */

    /* Solver. */
    int32_t solver;          /* cf_solver: the relaxation solver (paper) */
    int flow_m;              /* solvers flow, flow2: largest step, in paper updates,
                                1..1000000, with flow_m dt^2 k bound <= 1 for stagnation,
                                stagnation_rel or fixed_updates > 0 (every mode decays
                                monotonically) and < 2 for force alone (stable); bound as for
                                dt with slip (vth finite), else 8 (100) */
} cf_scene;

/* The magic of this header's cf_scene: 'C', the layout version and sizeof(cf_scene). Raise the
 * layout version whenever a field is added, removed, moved or retyped: the size alone misses
 * a field that fills padding. */
#define CF_SCENE_LAYOUT 2u
#define CF_SCENE_MAGIC (0x43000000u | (CF_SCENE_LAYOUT << 16) | (uint32_t)sizeof(cf_scene))

/* One broken spring, in the order they broke. */
typedef struct cf_break_event {
    int timestep;          /* T at which it broke, 1.. */
    int spring;            /* canonical spring index (see cf_spring_info) */
    double strain;         /* its strain when it broke, (len - l) / l */
    int64_t updates;       /* cumulative relaxation updates of the run when it broke */
} cf_break_event;

/* Summary of a run so far (final once cf_run() returned CF_OK). */
typedef struct cf_result {
    int32_t outcome;       /* cf_outcome: what completed first */
    int t_crack;           /* timestep a (vertical) crack completed, 0 = never */
    int t_peel;            /* timestep peeling completed, 0 = never */
    int t_hcrack;          /* timestep a horizontal crack (piece off row 1) appeared, 0 = never */
    int steps;             /* timesteps done */
    int64_t updates;       /* relaxation updates done, all timesteps */
    int breaks;            /* springs broken */
    int pieces;            /* connected pieces of the sample (rows 1..H, intact springs) */
    int cracks_top;        /* openings in the top row: runs of broken top-row springs */
    int cracks_through;    /* clusters of broken springs reaching every sample row */
    int cracks_half;       /* clusters of broken springs reaching at least ceil(H/2) rows */
    int cracks_pieces;     /* pieces with at least 2H nodes, minus one (0 if none) */
    double fmax;           /* max node force at the end of the last relaxation */
    uint64_t hash;         /* canonical hash of the state (cf_state_hash) */
} cf_result;

typedef struct cf_sim cf_sim; /* opaque; lives inside the workspace */

/* Fill *s with the defaults listed beside each field, and the magic. cf_scene_default passes
 * the magic of the caller's clayfilm.h: a scene of another layout or size than the library's
 * gets that magic alone (nothing else is written, the struct may be smaller), which
 * cf_scene_validate() and cf_init() reject with CF_ERR_ARG. */
void cf_scene_default_for(cf_scene *s, uint32_t magic);
#define cf_scene_default(s) cf_scene_default_for((s), CF_SCENE_MAGIC)

/* CF_OK, or CF_ERR_ARG / CF_ERR_RANGE with *field set to the offending field's name and *why to
 * its allowed range (both static strings; field and why optional). On CF_OK both are set to "". */
cf_status cf_scene_validate(const cf_scene *s, const char **field, const char **why);

/* Bytes of workspace cf_init() needs for this scene, alignment slack included. */
cf_status cf_workspace_bytes(const cf_scene *s, size_t *bytes);

/* Build the undeformed lattice in mem (any alignment) and point *sim at it. */
cf_status cf_init(const cf_scene *s, void *mem, size_t bytes, cf_sim **sim);

/* One timestep: dry, relax, break (and relax again in CF_BREAK_UNTIL_STABLE mode), classify.
 * Returns CF_OK while the run goes on, CF_ERR_DONE once it has ended, or an error. An error is
 * final: the state is not relaxed, so every later call returns the same error. */
cf_status cf_step(cf_sim *sim);

/* Step until the run ends; CF_OK when it ended normally. */
cf_status cf_run(cf_sim *sim);

/* 1 when the run has ended by its stop rule. */
int cf_done(const cf_sim *sim);

/* The summary so far (crack counts and hash are computed on the current state). */
void cf_result_get(const cf_sim *sim, cf_result *out);

/* The break history: *count events, oldest first (pointer into the workspace; count optional). */
const cf_break_event *cf_breaks(const cf_sim *sim, int *count);

/* Widths of the top-row openings, left to right: *count values (cracks_top of them), each the
 * horizontal gap between the two nodes that bound the opening, in lattice spacings (count
 * optional). */
const double *cf_crack_widths(const cf_sim *sim, int *count);

/* Canonical order. Node (i,j), column i = 0..L-1, row j = 0..H (row 0 = substrate), has index
 * j*L + i. Springs: first the horizontal ones, row by row (j = 1..H) and left to right,
 * index (j-1)(L-1) + i; then the vertical ones from row j to j+1, j = 0..H-1 (j = 0 are the
 * adhesion springs), index H(L-1) + jL + i. */
int cf_node_count(const cf_sim *sim);
int cf_spring_count(const cf_sim *sim);

/* Current positions: arrays of cf_node_count() doubles. */
const double *cf_positions_x(const cf_sim *sim);
const double *cf_positions_y(const cf_sim *sim);

/* Spring k into *out (required): its end nodes a < b, kind, row of node a, natural length,
 * current length, strain (len - l) / l, and whether it is broken. CF_ERR_ARG for a k outside
 * 0..cf_spring_count() - 1 (out is then not written). */
typedef struct cf_spring_state {
    int a, b;
    int32_t kind; /* cf_spring_kind */
    int row;
    double natural;
    double length;
    double strain;
    int broken;
} cf_spring_state;
cf_status cf_spring_info(const cf_sim *sim, int k, cf_spring_state *out);

/* Canonical 64-bit FNV-1a hash of the state, serialised field by field (little-endian bytes):
 * L, H, steps, updates, breaks, t_crack, t_peel, t_hcrack, every x then every y (IEEE bits),
 * then one byte per spring (1 = broken). Independent of struct layout and host byte order. */
uint64_t cf_state_hash(const cf_sim *sim);

/* 64-bit FNV-1a of n bytes, continuing from h (CF_FNV1A64_INIT for a fresh hash): the hash of
 * the state and of checkpoints, public so that programs using the library hash alike. */
#define CF_FNV1A64_INIT 0xcbf29ce484222325ull
uint64_t cf_fnv1a64(uint64_t h, const void *bytes, size_t n);

/* The drying law and its deterministic building blocks (+ - * / only; |error| < 1 ulp on the
 * domain used, checked against libm in verify/). */
double cf_exp(double x);              /* e^x; 0 below -745.1332, +inf above 709.78 */
double cf_log(double x);              /* ln x for x > 0; NaN for x < 0, -inf at 0 */
double cf_dry_length(double b, double r, int n); /* d_n = exp(b (r^-n - 1) / ln r), d_0 = 1 */
double cf_dry_min(double b, double r);            /* d_min = exp(-b / ln r) */
/* The first n with d_n - d_min < tol (the saturation step of one layer); at most 10^7. */
int cf_dry_saturation_step(double b, double r, double tol);
/* The first timestep at which the whole film is saturated, under the scene's dry_schedule
 * (docs/model.md, Drying): the lowest drying layer has reached cf_dry_saturation_step. No run
 * ends by drying before it; a run with stop = dried ends at the first timestep from it on that
 * breaks nothing. 0 for a NULL scene or one cf_scene_validate rejects. */
int64_t cf_dry_saturated_timestep(const cf_scene *s);

/* Checkpoints: the complete state of a run as portable bytes (little-endian, field by field,
 * IEEE bits of doubles), so a run can be stopped and continued, on this host or another, with
 * the same future bit for bit. The bytes carry a magic, CF_CHECKPOINT_VERSION, their length,
 * every scene field and an FNV-1a 64 checksum. Restore into a sim fresh from cf_init() with the
 * same scene:  cf_init(&s, mem, n, &sim);  st = cf_checkpoint_restore(sim, buf, len);
 * CF_ERR_CKPT_FORMAT (magic or version), CF_ERR_CKPT_CORRUPT (truncated or checksum) and
 * CF_ERR_CKPT_SCENE (scene differs) are detected before anything is loaded. A value out of range
 * inside intact bytes (a count, a spring index, a flag, an update count above (T + breaks) x
 * max_updates, which no run makes; only a faulty writer makes one) is found while loading: the
 * restore returns CF_ERR_CKPT_CORRUPT and leaves the sim half loaded and unusable (its error is
 * set, so cf_step returns CF_ERR_CKPT_CORRUPT); cf_init it again. */
#define CF_CHECKPOINT_VERSION 2
cf_status cf_checkpoint_bytes(const cf_sim *sim, size_t *bytes); /* exact size of a save */
/* Write the state into buf (at least cf_checkpoint_bytes); *written = bytes used (optional). */
cf_status cf_checkpoint_save(const cf_sim *sim, void *buf, size_t bytes, size_t *written);
cf_status cf_checkpoint_restore(cf_sim *sim, const void *buf, size_t bytes);

/* TRACING: where two builds part. The state hash at points inside the relaxations, and one copy
 * of the full state at a chosen point, handed out as data: the core never calls the caller. The
 * caller hands the sim a buffer, steps, and drains it after each cf_step:
 *
 *     cf_trace_record rec[CAP];  cf_trace_set(sim, rec, CAP, 100);
 *     while (cf_step(sim) == CF_OK) { recs = cf_trace_take(sim, &n, &lost); ...n records... }
 *
 * A point is counted as cf_result.updates counts the solver's work: paper updates under
 * solver paper; under flow, flow2, fire, cg and newton, force evaluations after each
 * relaxation's first (cf_solver says which). Timestep T's count starts at 0 when T begins and
 * runs on through all of T's relaxations (several under breaks = until_stable). With `every`
 * = N >= 1, a record is made at the first point of T at which the count reaches each multiple of
 * N (exactly the multiple under paper; a solver that counts two evaluations per step may pass
 * one by a point), with the hash computed there and only there: with tracing off the kernel
 * runs as fast as without it. The timesteps' own ends are the caller's to hash (cf_state_hash
 * after cf_step); the records hold only the points inside.
 * A FULL BUFFER is not written past: the records that found it full are counted (cf_trace_take's
 * *lost), never silently dropped. Size it for one timestep (records are taken after each
 * cf_step): relaxations x max_updates / every + 1 at most. The records and the capture change
 * no bit of the run; a checkpoint saves neither (set them again after a restore). */
typedef struct cf_trace_record {
    int timestep;     /* T, 1.. */
    int64_t update;   /* the count of timestep T at this point, >= 1 */
    uint64_t hash;    /* cf_state_hash of the state here (its `updates`: the run's so far) */
} cf_trace_record;

/* Records every `every` updates into buf[0..capacity) from the next cf_step on; every = 0 (buf
 * may then be NULL) turns them off. CF_ERR_ARG for a NULL sim, or a NULL buf with every >= 1;
 * CF_ERR_RANGE for every < 0, or capacity 0 with every >= 1 (nothing is changed then). Drops
 * any record not yet taken. */
cf_status cf_trace_set(cf_sim *sim, cf_trace_record *buf, size_t capacity, int64_t every);

/* The records made since the last take (in the buffer given to cf_trace_set, oldest first):
 * *count of them, and *lost, the records that found the buffer full (both optional). Empties
 * the buffer. NULL, with *count and *lost 0, for a NULL sim or with records off. */
const cf_trace_record *cf_trace_take(cf_sim *sim, size_t *count, uint64_t *lost);

/* A copy of the full state at one point of the run, into the caller's arrays. */
typedef struct cf_capture {
    /* Where, set by the caller: timestep T >= 1, and update U >= 1 for the first point of T at
     * which T's count (as the records count) reaches U, or U = 0 for the end of T (after its
     * breaks, the state cf_step leaves). A point T never reaches is never taken. */
    int timestep;
    int64_t update;
    /* The caller's arrays: cf_node_count() doubles for x and y, cf_spring_count() for natural
     * (natural lengths) and broken (1 = broken), in the canonical order. */
    double *x, *y, *natural;
    unsigned char *broken;
    /* Written by the core at the point, which it then sets taken = 1 (0 until then). */
    int taken;
    int64_t at_update;      /* T's count there: >= update (U = 0: the count T ended with) */
    int64_t updates;        /* the run's updates there */
    int breaks, t_crack, t_peel, t_hcrack; /* as cf_result, there */
    uint64_t hash;          /* cf_state_hash there */
} cf_capture;

/* Take *c once its point is reached (c->taken set to 0 here); NULL: no capture. CF_ERR_ARG for a
 * NULL sim or a NULL array in *c, CF_ERR_RANGE for timestep < 1 or update < 0 (nothing is changed then). */
cf_status cf_capture_set(cf_sim *sim, cf_capture *c);

/* Names for printing (static strings). */
const char *cf_status_name(cf_status st);
const char *cf_outcome_name(cf_outcome o);

#ifdef __cplusplus
}
#endif

#endif /* CLAYFILM_H */
