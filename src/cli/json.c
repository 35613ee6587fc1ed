/* json.c - JSON string literals (json.h). */
#include "json.h"

#include "utf8.h"

void json_write_string(FILE *f, const char *s)
{
    const unsigned char *p = (const unsigned char *)s;
    fputc('"', f);
    while (p && *p) {
        const unsigned char c = *p;
        if (c >= 0x80) { /* valid UTF-8 passes through; any other byte becomes U+FFFD */
            const int n = utf8_length(p);
            if (n) fwrite(p, 1, (size_t)n, f);
            else fputs("\\ufffd", f);
            p += n ? n : 1;
            continue;
        }
        if (c == '"' || c == '\\') fprintf(f, "\\%c", c);
        else if (c == '\n') fputs("\\n", f);
        else if (c == '\t') fputs("\\t", f);
        else if (c < 0x20) fprintf(f, "\\u%04x", c);
        else fputc(c, f);
        p++;
    }
    fputc('"', f);
}
