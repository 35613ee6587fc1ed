/* counter.c - timer 1 of the board's CMSDK dual timer (APB, 0x40002000) free-running, 32 bits,
 * clock divided by 16, read back into a 64-bit count. qemu clocks the board's timers from its
 * virtual clock, which -icount shift=0 advances by exactly 1 ns per executed instruction, so
 * ticks times a fixed number of instructions per tick is the instruction count; counter_spin
 * gives the program that number without trusting the board's clock frequency. */
#include "counter.h"

#define DUALTIMER1 ((volatile uint32_t *)0x40002000u)
#define T_LOAD 0
#define T_VALUE 1
#define T_CONTROL 2
#define CTRL_ENABLE (1u << 7)
#define CTRL_32BIT (1u << 1)
#define CTRL_DIV16 (1u << 2)

void counter_start(counter *c)
{
    DUALTIMER1[T_CONTROL] = 0;
    DUALTIMER1[T_LOAD] = 0xFFFFFFFFu;
    DUALTIMER1[T_CONTROL] = CTRL_ENABLE | CTRL_32BIT | CTRL_DIV16; /* free-running */
    c->last = DUALTIMER1[T_VALUE];
    c->total = 0;
}

uint64_t counter_ticks(counter *c)
{
    uint32_t now = DUALTIMER1[T_VALUE];
    c->total += (uint32_t)(c->last - now); /* counts down; the unsigned difference spans a wrap */
    c->last = now;
    return c->total;
}

void counter_spin(uint32_t iterations)
{
    __asm__ volatile("1:\n\tsubs %0, %0, #1\n\tbne 1b" : "+r"(iterations) : : "cc");
}
