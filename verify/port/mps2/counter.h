/* counter.h - a free-running count of elapsed emulated time on the MPS2 board, which under
 * qemu's -icount is a count of executed instructions (counter.c says how). */
#ifndef CM4_COUNTER_H
#define CM4_COUNTER_H

#include <stdint.h>

typedef struct counter {
    uint32_t last;  /* hardware value at the last read */
    uint64_t total; /* ticks since counter_start */
} counter;

void counter_start(counter *c);
/* Timer ticks since counter_start(); call it at least once every 2^32 ticks (2.7e12
 * instructions under -icount shift=0) so that no wrap of the hardware counter is missed. */
uint64_t counter_ticks(counter *c);
/* A loop of exactly 2 * iterations instructions (subs, bne), for calibrating ticks. */
void counter_spin(uint32_t iterations);

#endif
