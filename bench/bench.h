/* bench.h - what the benchmark programs in bench/ share (not part of the library or the tests). */
#ifndef CF_BENCH_H
#define CF_BENCH_H

#include "sim.h"

/* bench_bound.c, compiled with the flags of the build being measured: q[i] = b[i] / sqrt(a[i]). */
void bench_bound_loop(int n, const double *restrict a, const double *restrict b, double *restrict q);
/* The same loop compiled with -O3 for the baseline ISA (SSE2 on x86-64), in the portable build. */
void bench_bound_sse2(int n, const double *restrict a, const double *restrict b, double *restrict q);

/* relax_ref.c: the relaxation before the vectorised kernel, renamed (mk/bench.mk). */
double ref_forces(cf_sim *sim);
cf_status ref_relax(cf_sim *sim);

#endif
