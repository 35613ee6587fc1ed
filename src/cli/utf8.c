/* utf8.c - well-formed UTF-8 sequences (see utf8.h). */
#include "utf8.h"

int utf8_length(const unsigned char *s)
{
    const unsigned char c = s[0];
    int n, i;
    unsigned long cp;
    if (c >= 0xc2 && c <= 0xdf) n = 2, cp = c & 0x1fu;
    else if (c >= 0xe0 && c <= 0xef) n = 3, cp = c & 0x0fu;
    else if (c >= 0xf0 && c <= 0xf4) n = 4, cp = c & 0x07u;
    else return 0; /* a continuation byte, 0xc0/0xc1 (overlong), 0xf5..0xff */
    for (i = 1; i < n; i++) {
        if ((s[i] & 0xc0u) != 0x80u) return 0; /* also stops at the terminating NUL */
        cp = cp << 6 | (s[i] & 0x3fu);
    }
    if ((n == 3 && cp < 0x800) || (n == 4 && (cp < 0x10000 || cp > 0x10ffff)) ||
        (cp >= 0xd800 && cp <= 0xdfff))
        return 0;
    return n;
}

