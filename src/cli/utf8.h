/* utf8.h - well-formed UTF-8, for text that goes into JSON and XML outputs (a scene path may
 * hold any bytes; both formats require valid UTF-8). */
#ifndef CF_UTF8_H
#define CF_UTF8_H

/* The length (2..4) of the well-formed UTF-8 sequence at s (RFC 3629: no overlong form, no
 * surrogate, nothing above U+10FFFF), or 0 if the bytes there are not one (s[0] >= 0x80). */
int utf8_length(const unsigned char *s);

#endif
