/* lines.h - a text file read line by line, with errors that name the file and the line: the
 * reader of the trace and dump files (trace.c, dump.c). A line is at most LINES_MAX
 * characters; a longer one, or one holding a NUL, is an error, never cut in two. */
#ifndef CF_LINES_H
#define CF_LINES_H

#include <stddef.h>
#include <stdio.h>

#define LINES_MAX 4200 /* characters of one line: a scene path of OUT_PATH_MAX and its key */

typedef struct lines {
    FILE *f;
    char path[4096];
    long line;            /* number of the line last read (1 = the first) */
    char text[LINES_MAX + 2];
} lines;

/* Open path. 0, or -1 with "cannot open 'path': why" in err. */
int lines_open(lines *r, const char *path, char *err, size_t errlen);

/* The next line into r->text, without its \n (and a \r before it): 1, 0 at the end of the
 * file, -1 with "path:LINE: ..." in err. */
int lines_next(lines *r, char *err, size_t errlen);

/* "path:LINE: " and the formatted text into err; returns -1. */
int lines_error(const lines *r, char *err, size_t errlen, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* The next line must be "KEY: N" with N a whole number in [0, max]: 0, or -1 with err. */
int lines_number(lines *r, const char *key, long long max, long long *out, char *err,
                 size_t errlen);

/* text_whole (text.h) for the signed counters of these files: 0, or -1. */
int lines_whole(const char *text, long long max, long long *out);

/* 16 lower-case hex digits, the whole of text: 0, or -1. */
int lines_hex64(const char *text, unsigned long long *out);

void lines_close(lines *r);

#endif
