/* semihost.c - Arm semihosting calls (bkpt 0xab, operation in r0, argument in r1) and number
 * formatting for the summary lines, so the firmware needs no printf (newlib's would pull in its
 * allocator for %e). The two floating formats round one product x * 10^k to an integer, ties to
 * even: they print what printf prints except when that product lands within an ulp of a
 * rounding boundary; the hash line, not these, is the bit-for-bit comparison. */
#include "semihost.h"

#define SYS_WRITE0 0x04
#define SYS_EXIT_EXTENDED 0x20
#define ADP_STOPPED_APPLICATION_EXIT 0x20026

static int sh_call(int op, const void *arg)
{
    register int r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void sh_puts(const char *s) { (void)sh_call(SYS_WRITE0, s); }

void sh_exit(int code)
{
    /* The extended form carries the exit code (the plain SYS_EXIT only "stopped" or not). */
    uint32_t block[2];
    block[0] = ADP_STOPPED_APPLICATION_EXIT;
    block[1] = (uint32_t)code;
    (void)sh_call(SYS_EXIT_EXTENDED, block);
    for (;;) {
    }
}

static void put_char(sh_line *l, char c)
{
    if (l->n + 1 < sizeof l->buf) l->buf[l->n++] = c;
}

void sh_line_str(sh_line *l, const char *s)
{
    while (*s) put_char(l, *s++);
}

void sh_line_u64(sh_line *l, uint64_t v)
{
    char d[20];
    int n = 0;
    do {
        d[n++] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v);
    while (n) put_char(l, d[--n]);
}

void sh_line_i64(sh_line *l, int64_t v)
{
    if (v < 0) {
        put_char(l, '-');
        sh_line_u64(l, (uint64_t)0 - (uint64_t)v);
    } else {
        sh_line_u64(l, (uint64_t)v);
    }
}

void sh_line_hex16(sh_line *l, uint64_t v)
{
    int i;
    for (i = 15; i >= 0; i--) put_char(l, "0123456789abcdef"[(v >> (4 * i)) & 15u]);
}

/* x >= 0 rounded to an integer, ties to even (the rounding printf applies). */
static uint64_t round_even(double x)
{
    uint64_t n = (uint64_t)x;
    double f = x - (double)n;
    if (f > 0.5 || (f == 0.5 && (n & 1u))) n++;
    return n;
}

static void put_digits(sh_line *l, uint64_t v, int width)
{
    char d[20];
    int n = 0;
    while (n < width || v) {
        d[n++] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    }
    while (n) put_char(l, d[--n]);
}

void sh_line_fixed6(sh_line *l, double x)
{
    uint64_t n;
    if (x < 0) {
        put_char(l, '-');
        x = -x;
    }
    n = round_even(x * 1e6);
    sh_line_u64(l, n / 1000000u);
    put_char(l, '.');
    put_digits(l, n % 1000000u, 6);
}

void sh_line_exp3(sh_line *l, double x)
{
    int e = 3;
    uint64_t n;
    if (x < 0) {
        put_char(l, '-');
        x = -x;
    }
    if (x == 0) {
        sh_line_str(l, "0.000e+00");
        return;
    }
    /* Scale by an exact power of ten so that 1000 <= x 10^(3-e) < 10000: one rounding. */
    {
        double p = 1.0, v = x;
        if (x < 1000.0) {
            while (x * (p * 10.0) < 10000.0 && e > -300) {
                p *= 10.0;
                e--;
            }
            v = x * p;
        } else {
            while (x / (p * 10.0) >= 1000.0 && e < 300) {
                p *= 10.0;
                e++;
            }
            v = x / p;
        }
        n = round_even(v);
    }
    if (n >= 10000u) {
        n /= 10u; /* 9999.5 and up rounded to 10000: exactly 1000 */
        e++;
    }
    sh_line_u64(l, n / 1000u);
    put_char(l, '.');
    put_digits(l, n % 1000u, 3);
    put_char(l, 'e');
    put_char(l, e < 0 ? '-' : '+');
    put_digits(l, (uint64_t)(e < 0 ? -e : e), 2);
}

void sh_line_end(sh_line *l)
{
    l->buf[l->n++] = '\n';
    l->buf[l->n] = '\0';
    sh_puts(l->buf);
    l->n = 0;
}
