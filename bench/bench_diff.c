/* bench_diff.c - the kernel in src/core/relax_paper.c against the code before it
 * (bench/relax_ref.c), bit for bit, on states a run rarely reaches: random positions and natural
 * lengths, broken springs (exact +-0 spring forces, the sign-of-zero paths of the node sums),
 * coincident nodes (NaN), nodes far away (max force above the divergence limit, f2 = inf, a sum
 * of f2 that overflows), every slip rule, both criteria, stable and unstable dt (set in the sim,
 * past what cf_scene_validate accepts), small and not so small L and H.
 * Compares the return value of cfi_forces, every force array, and after a short cfi_relax also the
 * positions, the status and the relaxation record. Exit status 1 on the first difference. */
#define _POSIX_C_SOURCE 199309L /* bench.h: clock_gettime */
#include "bench.h"
#include "forces.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint64_t rng_state;

static double uniform(void) /* [0, 1), a 64-bit LCG: the same sequence on every host */
{
    rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(rng_state >> 11) * (1.0 / 9007199254740992.0);
}

enum { MODE_PLAIN, MODE_BROKEN, MODE_NAN, MODE_FAR, MODE_HUGE, MODE_INF, MODE_COUNT };

/* Put sim in a state determined by seed and mode. */
static void setup(cf_sim *sim, uint64_t seed, int mode)
{
    const int L = sim->L, H = sim->H;
    int i, j, s;
    rng_state = seed;
    for (j = 0; j <= H; j++)
        for (i = 0; i < L; i++) {
            const int n = j * L + i;
            const double jitter = j == 0 && !sim->slip ? 0.0 : 0.3;
            sim->x[n] = (double)i + jitter * (uniform() - 0.5);
            sim->y[n] = (double)j + jitter * (uniform() - 0.5);
            sim->fx[n] = uniform() - 0.5; /* stale forces: the first evaluation overwrites them */
            sim->fy[n] = uniform() - 0.5;
        }
    for (s = 0; s < sim->springs; s++) {
        sim->l0[s] = 0.6 + 0.4 * uniform();
        sim->k[s] = 1.0;
        sim->broken[s] = 0;
        if (mode == MODE_BROKEN ? uniform() < 0.5 : uniform() < 0.05) {
            sim->k[s] = 0.0;
            sim->broken[s] = 1;
        }
    }
    if (mode == MODE_BROKEN && uniform() < 0.5) /* also an exact rest state in some rows */
        for (j = 1; j <= H; j++)
            if (uniform() < 0.5)
                for (i = 0; i < L; i++) {
                    sim->x[j * L + i] = (double)i;
                    sim->y[j * L + i] = (double)j;
                }
    if (mode == MODE_NAN) { /* a node on top of its right or upper neighbour: |d| = 0 */
        const int n = L + (int)(uniform() * (double)((H - 1) * L + L - 1));
        const int m = uniform() < 0.5 || n + L >= sim->nodes ? n + 1 : n + L;
        sim->x[n] = sim->x[m];
        sim->y[n] = sim->y[m];
    }
    if (mode == MODE_FAR) { /* forces far above the divergence limit */
        const int n = L + (int)(uniform() * (double)(H * L));
        sim->x[n] += 1e7 * (uniform() + 0.5);
    }
    if (mode == MODE_HUGE) /* every f2 finite, their sum overflowing */
        for (j = 1; j <= H; j++)
            for (i = 0; i < L; i++)
                sim->x[j * L + i] = (double)((i + j) % 2) * 1e153 * (1.0 + uniform());
    if (mode == MODE_INF) { /* one |d|^2 = inf */
        const int n = L + (int)(uniform() * (double)(H * L));
        sim->y[n] = 1e200;
    }
}

static int same(const void *a, const void *b, size_t n) { return memcmp(a, b, n) == 0; }

static int compare(const cf_sim *a, const cf_sim *b, const char *what)
{
    const size_t nn = (size_t)a->nodes * sizeof(double), ns = (size_t)a->springs * sizeof(double);
    const char *d = 0;
    if (!same(a->x, b->x, nn)) d = "x";
    else if (!same(a->y, b->y, nn)) d = "y";
    else if (!same(a->fx, b->fx, nn)) d = "fx";
    else if (!same(a->fy, b->fy, nn)) d = "fy";
    else if (!same(a->sfx, b->sfx, ns)) d = "sfx";
    else if (!same(a->sfy, b->sfy, ns)) d = "sfy";
    else if (a->updates != b->updates || a->last_relax.updates != b->last_relax.updates)
        d = "updates";
    else if (!same(&a->last_relax.fmax_first, &b->last_relax.fmax_first, sizeof(double))
             || !same(&a->last_relax.fmax_prev, &b->last_relax.fmax_prev, sizeof(double))
             || !same(&a->last_relax.fmax_last, &b->last_relax.fmax_last, sizeof(double))
             || !same(&a->fmax, &b->fmax, sizeof(double)))
        d = "relaxation record";
    if (d) printf("bench_diff: %s differs in %s\n", what, d);
    return d != 0;
}

typedef struct tally { long cases, nan, diverged, overflow; } tally;

/* One state: cfi_forces and then a cfi_relax from it, in the kernel and in the reference. 0 when
 * bit-identical, 1 (after a message) when not, 2 when it could not be set up. */
static int one_case(int L, int H, double vth, int rule, int mode, uint64_t seed, tally *t)
{
    static const double dts[] = {0.005, 0.3, 0.9, 1.5};
    cf_scene s;
    size_t bytes;
    void *ma, *mb;
    cf_sim *a, *b;
    double fa, fb;
    cf_status sa, sb;
    char what[160];
    int bad = 0;
    cf_scene_default(&s);
    s.L = L;
    s.H = H;
    s.vth = vth;
    s.slip_rule = rule ? CF_SLIP_COULOMB : CF_SLIP_GATE;
    s.slip_ky = 1.0 + 3.0 * (double)rule;
    s.criterion = (seed / 3) % 2 ? CF_CRIT_FORCE : CF_CRIT_STAGNATION;
    s.max_updates = 1 + (int64_t)((seed / 11) % 300);
    s.ftol = (seed / 7) % 2 ? 1e-7 : 1e-3;
    if (cf_workspace_bytes(&s, &bytes) != CF_OK) {
        printf("bench_diff: scene L=%d H=%d rejected\n", L, H);
        return 2;
    }
    ma = malloc(bytes);
    mb = malloc(bytes);
    if (!ma || !mb || cf_init(&s, ma, bytes, &a) != CF_OK || cf_init(&s, mb, bytes, &b) != CF_OK)
        return 2;
    /* dt past the stability bound (which cf_scene_validate rejects) too, for the divergence */
    a->sc.dt = b->sc.dt = dts[(seed / 5) % 4];
    setup(a, seed, mode);
    setup(b, seed, mode);
    sprintf(what, "L=%d H=%d vth=%g rule=%d mode=%d seed=%llu", L, H, vth, rule, mode,
            (unsigned long long)seed);
    fa = cfi_forces(a);
    fb = ref_forces(b);
    if (!same(&fa, &fb, sizeof fa)) {
        printf("bench_diff: %s: cfi_forces returns %a, the reference %a\n", what, fa, fb);
        bad = 1;
    }
    if (!bad) bad = compare(a, b, what);
    if (fa != fa) t->nan++;
    else if (fa > CF_FORCE_LIMIT * CF_FORCE_LIMIT) t->diverged++;
    if (fa == HUGE_VAL) { /* inf although every f2 is finite: the sum overflowed */
        int n, finite = 1;
        for (n = a->slip ? 0 : a->L; n < a->nodes; n++) {
            const double f2 = a->fx[n] * a->fx[n] + a->fy[n] * a->fy[n];
            if (!(f2 <= 1.79769313486231570815e308)) finite = 0;
        }
        t->overflow += finite;
    }
    if (!bad) {
        sa = cfi_relax(a);
        sb = ref_relax(b);
        if (sa != sb) {
            printf("bench_diff: %s: cfi_relax returns %s, the reference %s\n", what,
                   cf_status_name(sa), cf_status_name(sb));
            bad = 1;
        }
        if (!bad) bad = compare(a, b, what);
    }
    t->cases++;
    free(ma);
    free(mb);
    return bad;
}

int main(void)
{
    static const int Ls[] = {2, 3, 4, 5, 7, 8, 9, 10, 11, 16, 17, 18, 19, 20, 24, 25, 33, 41};
    static const int Hs[] = {1, 2, 3, 4, 8};
    static const double vths[] = {HUGE_VAL, 0.0, 1e-4, 0.05, 1e9};
    size_t li, hi, vi;
    int mode, rule, st;
    tally t = {0, 0, 0, 0};
    for (li = 0; li < sizeof Ls / sizeof Ls[0]; li++)
        for (hi = 0; hi < sizeof Hs / sizeof Hs[0]; hi++)
            for (vi = 0; vi < sizeof vths / sizeof vths[0]; vi++)
                for (mode = 0; mode < MODE_COUNT; mode++)
                    for (rule = 0; rule < 2; rule++) {
                        const uint64_t seed = 1 + li * 1000003u + hi * 10007u + vi * 101u
                                              + (uint64_t)mode * 7u + (uint64_t)rule;
                        st = one_case(Ls[li], Hs[hi], vths[vi], rule, mode, seed, &t);
                        if (st) return st;
                    }
    printf("bench_diff: %ld states, cfi_forces and a cfi_relax from each bit-identical to the "
           "reference (%ld NaN, %ld above the force limit, %ld with every f2 finite and their sum "
           "inf)\n", t.cases, t.nan, t.diverged, t.overflow);
    return 0;
}
