/* csv.c - the reader of the CLI's own CSV files (the format and the limits are in csv.h). */
#define _POSIX_C_SOURCE 200809L
#include "csv.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

static void say(char *err, size_t errlen, const char *fmt, va_list ap)
{
    if (err && errlen) vsnprintf(err, errlen, fmt, ap);
}

static int fail(char *err, size_t errlen, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
static int fail(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    say(err, errlen, fmt, ap);
    va_end(ap);
    return -1;
}

int csv_error(const csv_reader *r, char *err, size_t errlen, const char *fmt, ...)
{
    size_t used;
    va_list ap;
    if (!err || !errlen) return -1;
    snprintf(err, errlen, "%s:%ld: ", r->path, r->line);
    used = strlen(err);
    va_start(ap, fmt);
    say(err + used, errlen - used, fmt, ap);
    va_end(ap);
    return -1;
}

/* One line into buf[CSV_MAX_LINE + 1] without its \n or \r\n, byte by byte so that a NUL byte
 * or an over-long line is reported rather than cut: 1, 0 at the end of the file (nothing
 * read), or -1 with err set. r->line is the number of this line. */
static int read_line(csv_reader *r, char *buf, char *err, size_t errlen)
{
    size_t len = 0;
    int c;
    while ((c = getc(r->f)) != EOF && c != '\n') {
        if (c == '\0') return csv_error(r, err, errlen, "NUL byte: not a text file");
        if (len == CSV_MAX_LINE)
            return csv_error(r, err, errlen, "line longer than %d characters", CSV_MAX_LINE);
        buf[len++] = (char)c;
    }
    if (c == EOF && ferror(r->f))
        return csv_error(r, err, errlen, "read error: %s", strerror(errno));
    if (c == EOF && len == 0) return 0;
    if (len > 0 && buf[len - 1] == '\r') len--;
    buf[len] = '\0';
    return 1;
}

/* Split s in place at the commas into out[]; the number of fields, or -1 if more than
 * CSV_MAX_FIELDS. */
static int split(char *s, const char **out)
{
    int n = 0;
    for (;;) {
        char *comma = strchr(s, ',');
        if (n == CSV_MAX_FIELDS) return -1;
        out[n++] = s;
        if (!comma) return n;
        *comma = '\0';
        s = comma + 1;
    }
}

int csv_open(csv_reader *r, const char *path, const char *header_text, char *err,
             size_t errlen)
{
    int got, i;
    memset(r, 0, sizeof *r);
    snprintf(r->path, sizeof r->path, "%s", path);
    if (!(r->f = fopen(path, "rb")))
        return fail(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    if (header_text) {
        if (strlen(header_text) > CSV_MAX_LINE) {
            csv_close(r);
            return fail(err, errlen, "%s: header longer than %d characters", path, CSV_MAX_LINE);
        }
        strcpy(r->header, header_text);
    } else {
        r->line = 1;
        if ((got = read_line(r, r->header, err, errlen)) <= 0) {
            if (got == 0) fail(err, errlen, "%s:1: empty file: no header line", path);
            csv_close(r);
            return -1;
        }
    }
    r->columns = split(r->header, r->name);
    if (r->columns < 0) {
        csv_close(r);
        return fail(err, errlen, "%s:1: more than %d columns", path, CSV_MAX_FIELDS);
    }
    for (i = 0; i < r->columns; i++)
        if (!r->name[i][0]) {
            csv_close(r);
            return fail(err, errlen, "%s:1: column %d has no name", path, i + 1);
        }
    return 0;
}

int csv_header_is(const csv_reader *r, const char *names, char *err, size_t errlen)
{
    const char *p = names;
    int i;
    for (i = 0; i < r->columns; i++) {
        const size_t n = strlen(r->name[i]);
        if (strncmp(p, r->name[i], n) || (p[n] != ',' && p[n] != '\0') ||
            (p[n] == '\0') != (i + 1 == r->columns))
            return fail(err, errlen, "%s:1: expected the header %s", r->path, names);
        p += n + (p[n] == ',');
    }
    return 0;
}

int csv_column(const csv_reader *r, const char *name, int from)
{
    int i;
    for (i = from < 0 ? 0 : from; i < r->columns; i++)
        if (!strcmp(r->name[i], name)) return i;
    return -1;
}

int csv_column_need(const csv_reader *r, const char *name, int from, int *col, char *err,
                    size_t errlen)
{
    *col = csv_column(r, name, from);
    if (*col < 0) return fail(err, errlen, "%s:1: no column '%s'", r->path, name);
    return 0;
}

int csv_next(csv_reader *r, char *err, size_t errlen)
{
    int got, n;
    r->line++;
    if ((got = read_line(r, r->text, err, errlen)) <= 0) return got;
    if (!r->text[0]) return csv_error(r, err, errlen, "empty line");
    strcpy(r->raw, r->text);
    n = split(r->text, r->field);
    if (n != r->columns)
        return csv_error(r, err, errlen, "%s%d fields, the header has %d", n < 0 ? "more than " : "",
                         n < 0 ? CSV_MAX_FIELDS : n, r->columns);
    return 1;
}

const char *csv_raw(const csv_reader *r) { return r->raw; }

const char *csv_text(const csv_reader *r, int col)
{
    return col >= 0 && col < r->columns && r->field[col] ? r->field[col] : "";
}

int csv_long(const csv_reader *r, int col, long min, long max, long *out, char *err,
             size_t errlen)
{
    const char *s = csv_text(r, col);
    char *end;
    long v;
    errno = 0;
    v = strtol(s, &end, 10);
    if (!((s[0] >= '0' && s[0] <= '9') || (s[0] == '-' && s[1] >= '0' && s[1] <= '9')) || *end ||
        errno || v < min || v > max)
        return csv_error(r, err, errlen, "column '%s': '%s' is not a whole number in [%ld, %ld]",
                         r->name[col], s, min, max);
    *out = v;
    return 0;
}

int csv_double(const csv_reader *r, int col, double *out, char *err, size_t errlen)
{
    const char *s = csv_text(r, col);
    char *end;
    double v;
    v = strtod(s, &end);
    if (!s[0] || *end || s[0] == ' ' || v != v || v - v != 0.0)
        return csv_error(r, err, errlen, "column '%s': '%s' is not a finite number",
                         r->name[col], s);
    *out = v;
    return 0;
}

void csv_close(csv_reader *r)
{
    if (r->f) fclose(r->f);
    r->f = NULL;
}
