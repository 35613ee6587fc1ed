/* startup.h - what startup.c tells the program about its stack. */
#ifndef CM4_STARTUP_H
#define CM4_STARTUP_H

#include <stdint.h>

uint32_t cm4_stack_used(void); /* bytes of the stack ever written (high-water mark) */
uint32_t cm4_stack_size(void); /* bytes reserved for it by the linker script */

#endif
