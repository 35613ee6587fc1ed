/* bench.h - what the benchmark programs in bench/ share (not part of the library or the tests). */
#ifndef CF_BENCH_H
#define CF_BENCH_H

#include <time.h>

#include "sim.h"

/* CPU time of this process in seconds (CLOCK_PROCESS_CPUTIME_ID: a loaded machine's other jobs
 * do not count). Each program defines _POSIX_C_SOURCE before its first include. */
static inline double bench_cpu_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* bench_bound.c, compiled with the flags of the build being measured: q[i] = b[i] / sqrt(a[i]). */
void bench_bound_loop(int n, const double *restrict a, const double *restrict b, double *restrict q);
/* The same loop compiled with -O3 for the baseline ISA (SSE2 on x86-64), in the portable build. */
void bench_bound_sse2(int n, const double *restrict a, const double *restrict b, double *restrict q);

/* relax_ref.c: the relaxation before the vectorised kernel, renamed (mk/bench.mk). */
double ref_forces(cf_sim *sim);
cf_status ref_relax(cf_sim *sim);

#endif
