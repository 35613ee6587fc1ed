/* bench_bound.c - the bound for the relaxation kernel: the machine's throughput for the square
 * roots and divisions an update needs (one of each per spring, about two per node). The loop does
 * exactly that and nothing else, over arrays that stay in cache, with the same dependency shape
 * as the kernel (the division waits for its square root; springs are independent). mk/bench.mk
 * compiles this file with the flags of the build being measured, so the bound and the kernel
 * use the same instruction set; BOUND_NAME renames the function for a second variant. */
#define _POSIX_C_SOURCE 199309L /* bench.h: clock_gettime */
#include "bench.h"

#include <math.h>

#ifndef BOUND_NAME
#define BOUND_NAME bench_bound_loop
#endif

/* q[i] = b[i] / sqrt(a[i]) for i < n (a > 0: the squared lengths of the springs). */
void BOUND_NAME(int n, const double *restrict a, const double *restrict b, double *restrict q)
{
    int i;
    for (i = 0; i < n; i++) q[i] = b[i] / sqrt(a[i]);
}
