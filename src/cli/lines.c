/* lines.c - a text file line by line (lines.h). */
#define _POSIX_C_SOURCE 200809L
#include "lines.h"

#include "text.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

int lines_open(lines *r, const char *path, char *err, size_t errlen)
{
    memset(r, 0, sizeof *r);
    snprintf(r->path, sizeof r->path, "%s", path);
    r->f = fopen(path, "rb");
    if (!r->f) {
        snprintf(err, errlen, "cannot open '%s': %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

int lines_error(const lines *r, char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    int n = snprintf(err, errlen, "%s:%ld: ", r->path, r->line);
    if (n >= 0 && (size_t)n < errlen) {
        va_start(ap, fmt);
        vsnprintf(err + n, errlen - (size_t)n, fmt, ap);
        va_end(ap);
    }
    return -1;
}

int lines_next(lines *r, char *err, size_t errlen)
{
    size_t len;
    if (!fgets(r->text, (int)sizeof r->text, r->f)) {
        if (ferror(r->f)) return lines_error(r, err, errlen, "read error: %s", strerror(errno));
        return 0;
    }
    r->line++;
    len = strlen(r->text);
    if (len && r->text[len - 1] == '\n') r->text[--len] = '\0';
    else if (!feof(r->f)) return lines_error(r, err, errlen, "line too long or holds a NUL byte");
    if (len && r->text[len - 1] == '\r') r->text[--len] = '\0';
    return 1;
}

int lines_whole(const char *text, long long max, long long *out)
{
    unsigned long long v;
    if (max < 0 || text_whole(text, (unsigned long long)max, &v)) return -1;
    *out = (long long)v;
    return 0;
}

int lines_hex64(const char *text, unsigned long long *out)
{
    if (strlen(text) != 16 || strspn(text, "0123456789abcdef") != 16) return -1;
    *out = strtoull(text, NULL, 16);
    return 0;
}

int lines_number(lines *r, const char *key, long long max, long long *out, char *err,
                 size_t errlen)
{
    const size_t k = strlen(key);
    const int got = lines_next(r, err, errlen);
    if (got < 0) return -1;
    if (got == 0) return lines_error(r, err, errlen, "truncated: expected '%s: N'", key);
    if (strncmp(r->text, key, k) || strncmp(r->text + k, ": ", 2) ||
        lines_whole(r->text + k + 2, max, out))
        return lines_error(r, err, errlen, "expected '%s: N' with N a whole number in 0..%lld",
                           key, max);
    return 0;
}

void lines_close(lines *r)
{
    if (r->f) fclose(r->f);
    r->f = NULL;
}
