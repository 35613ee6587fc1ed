/* bench_kernel.c - `make bench`: the relaxation kernel against its bound, in one run.
 *
 * For each scene: make the state (a dried L = 20, H = 8 film, or an L = 80, H = 12 film after a
 * few timesteps) with cf_run/cf_step, checking its cf_state_hash against the value the original
 * code gave; then time, interleaved and repeated, from that same snapshot of the workspace:
 *   bound  the sqrt + division loop of bench_bound.c over the scene's springs (one sqrt and one
 *          division per spring, as many springs as the lattice has, as many passes as updates),
 *          compiled with this build's flags and again at -O3 for the baseline ISA (2-lane SSE2
 *          on x86-64, which -O2 does not vectorise but the kernel's chunks do): the faster;
 *   kernel cfi_relax (src/core/relax_paper.c) doing a fixed number of updates;
 *   before ref_relax (bench/relax_ref.c: the code before the vectorised kernel), the same updates;
 * and print medians in ns per sample node (H L of them) and update, the ratio kernel/bound and
 * the cf_state_hash after the updates, which must equal the original code's (a fast wrong build
 * is caught: the exit status is 1 on any mismatch). CPU time, because the machine is shared.
 * Usage: bench_kernel [reps [build-name]] (default 7 repetitions). */
#define _POSIX_C_SOURCE 199309L
#include "bench.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static const char *build_name = "?";

typedef struct bench_case {
    const char *name;
    int L, H;
    int steps;          /* timesteps made before timing; 0 = cf_run to the dried state */
    int64_t updates;    /* updates per timed repetition */
    uint64_t made_hash; /* cf_state_hash of the state made, by the original code */
    uint64_t hash;      /* cf_state_hash after the timed updates, by the original code */
} bench_case;

/* Hashes computed by the code before the vectorised kernel (git aa49526, bench/relax_ref.c). */
static const bench_case cases[] = {
    {"L=20 H=8, dried", 20, 8, 0, 200000, 0x42e249feda5e3b4bull, 0x6e239d0d50549840ull},
    {"L=80 H=12, T=3", 80, 12, 3, 40000, 0x850a1fb97f9a75ffull, 0x35b76ac5f493ac75ull},
};

#define MAX_REPS 101

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* Median, min and max of t[0..n). */
static void stats(const double *t, int n, double *med, double *lo, double *hi)
{
    double s[MAX_REPS];
    memcpy(s, t, (size_t)n * sizeof *s);
    qsort(s, (size_t)n, sizeof *s, cmp_double);
    *med = n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
    *lo = s[0];
    *hi = s[n - 1];
}

static int run_case(const bench_case *c, int reps)
{
    cf_scene s;
    cf_sim *sim;
    size_t bytes;
    unsigned char *mem, *snap;
    double *a, *b, *q, t_bound[MAX_REPS], t_sse2[MAX_REPS], t_new[MAX_REPS], t_ref[MAX_REPS];
    double med, lo, hi, med_b, lo_b, hi_b, med_2, lo_2, hi_2, med_r, lo_r, hi_r, per, t0, bound;
    uint64_t made, h_new = 0, h_ref = 0;
    int r, i, n, bad = 0, T;
    int64_t u;
    cf_status st;

    cf_scene_default(&s);
    s.L = c->L;
    s.H = c->H;
    if (cf_workspace_bytes(&s, &bytes) != CF_OK) return 1;
    mem = malloc(bytes);
    snap = malloc(bytes);
    if (!mem || !snap || cf_init(&s, mem, bytes, &sim) != CF_OK) return 1;

    /* the state to time from, made by the kernel under test */
    t0 = bench_cpu_seconds();
    if (c->steps == 0) st = cf_run(sim);
    else for (T = 0, st = CF_OK; T < c->steps && st == CF_OK; T++) st = cf_step(sim);
    made = cf_state_hash(sim);
    printf("%s: state made in %.2f s CPU (%lld updates), hash %016llx", c->name,
           bench_cpu_seconds() - t0, (long long)sim->updates, (unsigned long long)made);
    if (st != CF_OK) { printf(" FAILED: %s\n", cf_status_name(st)); return 1; }
    if (c->made_hash && made != c->made_hash) {
        printf(" MISMATCH: the original code gives %016llx\n", (unsigned long long)c->made_hash);
        bad = 1;
    } else printf(c->made_hash ? " (= original)\n" : " (no reference recorded)\n");

    /* every repetition: exactly c->updates updates (criterion force, a tolerance never met) */
    sim->sc.criterion = CF_CRIT_FORCE;
    sim->sc.ftol = 1e-300;
    sim->sc.max_updates = c->updates;
    memcpy(snap, mem, bytes);

    /* the bound's input: the squared length and the extension of every spring of this state */
    n = sim->springs;
    a = malloc((size_t)n * sizeof *a);
    b = malloc((size_t)n * sizeof *b);
    q = malloc((size_t)n * sizeof *q);
    if (!a || !b || !q) return 1;
    for (i = 0; i < n; i++) {
        const double len = cfi_spring_length(sim, i);
        a[i] = len * len;
        b[i] = sim->k[i] * (len - sim->l0[i]);
    }

    for (r = 0; r < reps; r++) {
        t0 = bench_cpu_seconds();
        for (u = 0; u < c->updates; u++) bench_bound_loop(n, a, b, q);
        t_bound[r] = bench_cpu_seconds() - t0;
        t0 = bench_cpu_seconds();
        for (u = 0; u < c->updates; u++) bench_bound_sse2(n, a, b, q);
        t_sse2[r] = bench_cpu_seconds() - t0;
        memcpy(mem, snap, bytes);
        t0 = bench_cpu_seconds();
        st = cfi_relax(sim);
        t_new[r] = bench_cpu_seconds() - t0;
        if (st != CF_ERR_UPDATE_LIMIT || sim->last_relax.updates != c->updates) bad = 1;
        if (r > 0 && cf_state_hash(sim) != h_new) bad = 1;
        h_new = cf_state_hash(sim);

        memcpy(mem, snap, bytes);
        t0 = bench_cpu_seconds();
        st = ref_relax(sim);
        t_ref[r] = bench_cpu_seconds() - t0;
        if (st != CF_ERR_UPDATE_LIMIT) bad = 1;
        h_ref = cf_state_hash(sim);
    }

    per = 1e9 / ((double)c->updates * (double)c->L * (double)c->H); /* s -> ns per node-update */
    stats(t_bound, reps, &med_b, &lo_b, &hi_b);
    stats(t_sse2, reps, &med_2, &lo_2, &hi_2);
    stats(t_new, reps, &med, &lo, &hi);
    stats(t_ref, reps, &med_r, &lo_r, &hi_r);
    printf("  %lld updates x %d sample nodes, %d springs (%.3f sqrt+div per node), median of %d, "
           "[min, max]:\n", (long long)c->updates, c->L * c->H, n, (double)n / (c->L * c->H), reps);
    /* the bound: the faster of the two loops (both use only this build's instruction set) */
    bound = med_2 < med_b ? med_2 : med_b;
    printf("  sqrt+div, this build     %7.3f ns/node-update [%.3f, %.3f] (%.3f ns per pair)\n",
           med_b * per, lo_b * per, hi_b * per, med_b * 1e9 / ((double)c->updates * n));
    printf("  sqrt+div, -O3 base ISA   %7.3f ns/node-update [%.3f, %.3f] (%.3f ns per pair)\n",
           med_2 * per, lo_2 * per, hi_2 * per, med_2 * 1e9 / ((double)c->updates * n));
    printf("  bound  %7.3f ns/node-update (the faster of the two)\n", bound * per);
    printf("  kernel %7.3f ns/node-update [%.3f, %.3f]   kernel/bound %.2f\n", med * per, lo * per,
           hi * per, med / bound);
    printf("  before %7.3f ns/node-update [%.3f, %.3f]   before/kernel %.2f\n", med_r * per,
           lo_r * per, hi_r * per, med_r / med);
    printf("  hash after the updates %016llx", (unsigned long long)h_new);
    if (h_new != h_ref) {
        printf(" MISMATCH: the code before gives %016llx\n", (unsigned long long)h_ref);
        bad = 1;
    } else if (c->hash && h_new != c->hash) {
        printf(" MISMATCH: the original code gave %016llx\n", (unsigned long long)c->hash);
        bad = 1;
    } else printf(c->hash ? " (= original)\n" : " (= before; no constant recorded)\n");
    printf("RESULT %s | build %s | bound %.3f | kernel %.3f | before %.3f | ratio %.2f | %s\n",
           c->name, build_name, bound * per, med * per, med_r * per, med / bound,
           bad ? "MISMATCH" : "hash ok");
    free(a);
    free(b);
    free(q);
    free(mem);
    free(snap);
    return bad;
}

int main(int argc, char **argv)
{
    int reps = argc > 1 ? atoi(argv[1]) : 7, bad = 0;
    size_t i;
    if (reps < 1 || reps > MAX_REPS) {
        fprintf(stderr, "bench_kernel: reps in [1, %d]\n", MAX_REPS);
        return 2;
    }
    if (argc > 2) build_name = argv[2];
    printf("bench_kernel, build: %s\n", build_name);
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) bad |= run_case(&cases[i], reps);
    return bad;
}
