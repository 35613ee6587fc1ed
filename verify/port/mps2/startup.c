/* startup.c - reset and fault handling for a Cortex-M4 without a C runtime: the vector table,
 * copying .data from flash and clearing .bss (symbols of mps2_an386.ld), turning the FPU on
 * (the hard-float ABI passes doubles in its registers even though a single-precision FPU does
 * no double arithmetic), painting the stack so its high-water mark can be read afterwards, then
 * main() and a semihosting exit with its status. */
#include <stdint.h>

#include "semihost.h"
#include "startup.h"

extern uint32_t cm4_data_load[], cm4_data_start[], cm4_data_end[];
extern uint32_t cm4_bss_start[], cm4_bss_end[];
extern uint32_t cm4_stack_limit[], cm4_stack_top[];

int main(void);
void cm4_reset(void);
static void cm4_fault(void);

#define CPACR (*(volatile uint32_t *)0xE000ED88u)
#define STACK_PAINT 0x5afe57acu

/* Initial stack pointer, then the handlers of the 15 system exceptions (no interrupt is
 * enabled, so no device vectors follow). */
typedef struct cm4_vector_table {
    void *initial_sp;
    void (*handler[15])(void);
} cm4_vector_table;

__attribute__((section(".vectors"), used)) static const cm4_vector_table cm4_vectors = {
    cm4_stack_top,
    {cm4_reset, cm4_fault, cm4_fault, cm4_fault, cm4_fault, cm4_fault, 0, 0, 0, 0, cm4_fault,
     cm4_fault, 0, cm4_fault, cm4_fault},
};

static void cm4_fault(void)
{
    sh_puts("cm4: fault exception\n");
    sh_exit(70);
}

/* Paint from the stack limit up to a little below the live frame of this function. */
static void paint_stack(void)
{
    uint32_t *p = cm4_stack_limit, *sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    while (p < sp - 16) *p++ = STACK_PAINT;
}

uint32_t cm4_stack_used(void)
{
    const uint32_t *p = cm4_stack_limit;
    while (p < cm4_stack_top && *p == STACK_PAINT) p++;
    return (uint32_t)((cm4_stack_top - p) * sizeof *p);
}

uint32_t cm4_stack_size(void) { return (uint32_t)((cm4_stack_top - cm4_stack_limit) * 4u); }

void cm4_reset(void)
{
    uint32_t *src = cm4_data_load, *dst = cm4_data_start;
    while (dst < cm4_data_end) *dst++ = *src++;
    for (dst = cm4_bss_start; dst < cm4_bss_end; dst++) *dst = 0;
    CPACR |= 0xFu << 20; /* CP10 and CP11: full access */
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    paint_stack();
    sh_exit(main());
}
