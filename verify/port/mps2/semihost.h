/* semihost.h - output and exit through Arm semihosting (the debugger or qemu prints what the
 * program writes), and the few number formats the run summary needs, without a C library. */
#ifndef CM4_SEMIHOST_H
#define CM4_SEMIHOST_H

#include <stdint.h>

void sh_puts(const char *s);        /* write a NUL-terminated string as it is */
void sh_exit(int code);             /* end the program (qemu exits with code) */

/* A line under construction: append, then sh_line_end writes it with a newline. */
typedef struct sh_line {
    char buf[160];
    unsigned n;
} sh_line;
void sh_line_str(sh_line *l, const char *s);
void sh_line_u64(sh_line *l, uint64_t v);          /* decimal */
void sh_line_i64(sh_line *l, int64_t v);           /* decimal, with a sign when negative */
void sh_line_hex16(sh_line *l, uint64_t v);        /* 16 hex digits, lower case */
void sh_line_fixed6(sh_line *l, double x);         /* printf's %.6f */
void sh_line_exp3(sh_line *l, double x);           /* printf's %.3e */
void sh_line_end(sh_line *l);

#endif
