/* bench_solvers.c - solvers against the paper's scheme on one scene (docs/performance.md).
 * Every configuration runs in lockstep with the paper scheme, timestep by timestep: while its
 * break history (timestep, spring) is the paper's, the relaxed states are compared after each
 * timestep (max |position difference| over nodes, max |strain difference| over springs intact in
 * both); the run's error is the max over those timesteps, so it is an endpoint error of every
 * relaxation, not only of the last. Time: CPU time of the cf_step calls (the machine is shared),
 * median of --reps runs (the lockstep run is the first). `evals` are force evaluations less one
 * per relaxation: cf_result.updates for both solvers (see relax_flow.c).
 * `times`: the weaker identity of same_times (break timesteps and spring kinds).
 * Usage: bench_solvers [--reps N] [--steps N] [--csv FILE] [--name NAME] SCENE [KEY=VALUE ...]
 *                      -- CONFIG ...       CONFIG: paper | flow:M (solver flow, flow_m = M)
 *                                          | flow2:M (solver flow2: second-order steps)
 *                                          | fire | cg | newton (criterion force only)
 * --steps N stops every run after N timesteps (for scenes whose full paper run is too slow). */
#define _POSIX_C_SOURCE 199309L
#include "bench.h"
#include "scene_file.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define MAX_CONFIGS 16
#define MAX_REPS 15

typedef struct config {
    char text[32];
    cf_scene sc;
    cf_sim *sim;
    void *mem;
    double t[MAX_REPS];
    int nt;
    int same;           /* break history equal to the paper's so far */
    double dx, dstrain; /* max over the compared timesteps */
    cf_status st;
} config;

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(const double *v, int n)
{
    double s[MAX_REPS];
    int i;
    for (i = 0; i < n; i++) s[i] = v[i];
    qsort(s, (size_t)n, sizeof s[0], cmp_double);
    return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

static int make_sim(config *c)
{
    size_t bytes;
    if (cf_workspace_bytes(&c->sc, &bytes) != CF_OK) return -1;
    free(c->mem);
    c->mem = malloc(bytes);
    return c->mem && cf_init(&c->sc, c->mem, bytes, &c->sim) == CF_OK ? 0 : -1;
}

static int running(const config *c, int steps)
{
    return c->st == CF_OK && !cf_done(c->sim) && (steps <= 0 || c->sim->T < steps);
}

static void step_timed(config *c, double *acc)
{
    const double t0 = bench_cpu_seconds();
    c->st = cf_step(c->sim);
    *acc += bench_cpu_seconds() - t0;
}

static int same_history(const cf_sim *a, const cf_sim *b)
{
    int i;
    if (a->n_breaks != b->n_breaks) return 0;
    for (i = 0; i < a->n_breaks; i++)
        if (a->history[i].timestep != b->history[i].timestep ||
            a->history[i].spring != b->history[i].spring)
            return 0;
    return 1;
}

/* Weaker than same_history: the breaks come at the same timesteps and break the same kinds of
 * spring, not necessarily the same springs (a mirror image, the other edge of a peel front). */
static int same_times(const cf_sim *a, const cf_sim *b)
{
    int i;
    if (a->n_breaks != b->n_breaks || a->T != b->T) return 0;
    for (i = 0; i < a->n_breaks; i++)
        if (a->history[i].timestep != b->history[i].timestep ||
            cfi_spring_kind_of(a, a->history[i].spring) !=
                cfi_spring_kind_of(b, b->history[i].spring))
            return 0;
    return 1;
}

/* The relaxed states after the same timestep: max position and strain differences. */
static void compare(const cf_sim *ref, config *c)
{
    const cf_sim *s = c->sim;
    int n;
    for (n = 0; n < ref->nodes; n++) {
        const double d = fmax(fabs(s->x[n] - ref->x[n]), fabs(s->y[n] - ref->y[n]));
        if (d > c->dx) c->dx = d;
    }
    for (n = 0; n < ref->springs; n++) {
        if (ref->broken[n] || s->broken[n]) continue;
        {
            const double d = fabs(cfi_spring_strain(s, n) - cfi_spring_strain(ref, n));
            if (d > c->dstrain) c->dstrain = d;
        }
    }
}

static int parse_config(config *c, const cf_scene *base, const char *text)
{
    cf_scene s = *base;
    if (strlen(text) >= sizeof c->text) return -1;
    strcpy(c->text, text);
    if (!strcmp(text, "paper"))
        s.solver = CF_SOLVER_PAPER;
    else if (!strncmp(text, "flow:", 5)) {
        s.solver = CF_SOLVER_FLOW;
        s.flow_m = atoi(text + 5);
    } else if (!strncmp(text, "flow2:", 6)) {
        s.solver = CF_SOLVER_FLOW2;
        s.flow_m = atoi(text + 6);
    } else if (!strcmp(text, "fire"))
        s.solver = CF_SOLVER_FIRE;
    else if (!strcmp(text, "cg"))
        s.solver = CF_SOLVER_CG;
    else if (!strcmp(text, "newton"))
        s.solver = CF_SOLVER_NEWTON;
    else
        return -1;
    if (cf_scene_validate(&s, 0, 0) != CF_OK) return -1;
    c->sc = s;
    return 0;
}

int main(int argc, char **argv)
{
    static config cfg[MAX_CONFIGS + 1]; /* cfg[0]: the paper reference */
    cf_scene base;
    char err[512];
    const char *csv = 0, *name = 0, *scene = 0;
    int reps = 3, steps = 0, nc = 0, i, r, c;
    FILE *out;
    cf_scene_default(&base);
    for (i = 1; i < argc && strcmp(argv[i], "--"); i++) {
        if (!strcmp(argv[i], "--reps") && i + 1 < argc)
            reps = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--steps") && i + 1 < argc)
            steps = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--csv") && i + 1 < argc)
            csv = argv[++i];
        else if (!strcmp(argv[i], "--name") && i + 1 < argc)
            name = argv[++i];
        else if (!scene) {
            scene = argv[i];
            if (scene_load(scene, &base, err, sizeof err)) {
                fprintf(stderr, "%s\n", err);
                return 2;
            }
        } else {
            if (scene_set_pair(&base, argv[i], err, sizeof err)) {
                fprintf(stderr, "%s\n", err);
                return 2;
            }
        }
    }
    if (!scene || i >= argc || reps < 1 || reps > MAX_REPS) {
        fprintf(stderr,
                "usage: bench_solvers [--reps N<=15] [--steps N] [--csv FILE] [--name NAME] "
                "SCENE [KEY=VALUE ...] -- paper|flow:M|flow2:M|fire|cg|newton ...\n");
        return 2;
    }
    if (parse_config(&cfg[0], &base, "paper")) {
        fprintf(stderr, "bad scene\n");
        return 2;
    }
    for (i++; i < argc && nc < MAX_CONFIGS; i++) {
        if (parse_config(&cfg[nc + 1], &base, argv[i])) {
            fprintf(stderr, "bench_solvers: bad or invalid config %s for this scene\n", argv[i]);
            return 2;
        }
        nc++;
    }
    /* Run 1: everything in lockstep with the paper scheme. */
    for (c = 0; c <= nc; c++) {
        if (make_sim(&cfg[c])) {
            fprintf(stderr, "init failed\n");
            return 2;
        }
        cfg[c].same = 1;
        cfg[c].t[0] = 0.0;
        cfg[c].nt = 1;
        cfg[c].st = CF_OK;
    }
    while (running(&cfg[0], steps)) {
        step_timed(&cfg[0], &cfg[0].t[0]);
        for (c = 1; c <= nc; c++) {
            config *k = &cfg[c];
            if (!running(k, steps)) {
                k->same = k->same && !running(&cfg[0], steps);
                continue;
            }
            step_timed(k, &k->t[0]);
            if (k->same) k->same = k->st == CF_OK && same_history(cfg[0].sim, k->sim);
            if (k->same) compare(cfg[0].sim, k);
        }
    }
    for (c = 1; c <= nc; c++) { /* finish the others (their histories differ if they go on) */
        config *k = &cfg[c];
        if (running(k, steps)) k->same = 0;
        while (running(k, steps)) step_timed(k, &k->t[0]);
        if (k->st == CF_ERR_DONE) k->st = CF_OK;
        k->same = k->same && same_history(cfg[0].sim, k->sim) && k->sim->T == cfg[0].sim->T;
    }
    if (cfg[0].st == CF_ERR_DONE) cfg[0].st = CF_OK;
    /* More runs for the timing, each configuration alone. */
    for (r = 1; r < reps; r++)
        for (c = 0; c <= nc; c++) {
            config k = cfg[c];
            double t = 0.0;
            k.mem = 0;
            if (make_sim(&k)) return 2;
            k.st = CF_OK;
            while (running(&k, steps)) step_timed(&k, &t);
            free(k.mem);
            cfg[c].t[cfg[c].nt++] = t;
        }
    out = csv ? fopen(csv, "a") : stdout;
    if (!out) {
        fprintf(stderr, "cannot open %s\n", csv);
        return 2;
    }
    for (c = 0; c <= nc; c++) {
        cf_result res;
        const config *k = &cfg[c];
        cf_result_get(k->sim, &res);
        const char *times = c == 0 ? "ref" : same_times(cfg[0].sim, k->sim) ? "same" : "differs";
        const int flow = k->sc.solver == CF_SOLVER_FLOW || k->sc.solver == CF_SOLVER_FLOW2;
        fprintf(out, "%s,%s,%d,%d,%.4f,%.4f,%lld,%.3e,%.3e,%s,%d,%016llx,%s,%s\n",
                name ? name : scene, k->text, flow ? k->sc.flow_m : 0, res.steps,
                median(k->t, k->nt), k->t[0], (long long)res.updates, k->dx, k->dstrain,
                c == 0    ? "ref"
                : k->same ? "same"
                          : "differs",
                res.breaks, (unsigned long long)res.hash, cf_status_name(k->st), times);
        if (csv)
            printf("%-16s %-10s steps %4d  time %8.3f s  evals %10lld  dx %.2e  dstrain %.2e  "
                   "history %-7s times %-7s hash %016llx %s\n",
                   name ? name : scene, k->text, res.steps, median(k->t, k->nt),
                   (long long)res.updates, k->dx, k->dstrain,
                   c == 0    ? "ref"
                   : k->same ? "same"
                             : "differs",
                   times, (unsigned long long)res.hash, cf_status_name(k->st));
    }
    if (csv) fclose(out);
    for (c = 0; c <= nc; c++) free(cfg[c].mem);
    return 0;
}
