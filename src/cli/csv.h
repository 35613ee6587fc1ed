/* csv.h - one reader for the CSV files the CLI writes itself (a sweep's results.csv and
 * runs/K.csv, a run's nodes.csv, springs.csv and events.csv): a header read by name, typed
 * fields, and errors that name the file and the line.
 *
 * The format is the CLI's own, not general CSV: fields are separated by commas and never
 * quoted (the CLI writes no comma inside a field), a line ends with \n (a \r before it is
 * dropped; the last line may lack it), and every data line has as many fields as the header.
 * A line longer than CSV_MAX_LINE characters, a NUL byte, an empty line or a line with another
 * number of fields is an error, never cut or split into two rows.
 *
 * The reader allocates nothing: a csv_reader holds the header, the current line (as read and
 * split) and the field pointers in fixed arrays, three lines' worth, so the caller can place it
 * on the stack or in static memory. Reading goes one row at a time, so a file of any length is
 * read in that space.
 *
 *     csv_reader r;
 *     int col_x;
 *     if (csv_open(&r, path, NULL, err, n) || csv_column_need(&r, "x", 0, &col_x, err, n)) ...
 *     while ((got = csv_next(&r, err, n)) > 0)
 *         if (csv_double(&r, col_x, &x, err, n)) ...
 *     csv_close(&r);
 *
 * Files without a header line (a sweep's runs/K.csv) are read with the header given as text. */
#ifndef CF_CSV_H
#define CF_CSV_H

#include <stddef.h>
#include <stdio.h>

#define CSV_MAX_LINE 4096  /* characters of one line, its \r\n excluded */
#define CSV_MAX_FIELDS 64  /* fields of one line */
#define CSV_MAX_PATH 4096  /* the path kept for messages */

typedef struct csv_reader {
    FILE *f;
    char path[CSV_MAX_PATH];
    long line;                        /* number of the line last read (1 = the first line) */
    char header[CSV_MAX_LINE + 1];    /* the header, split in place into names */
    const char *name[CSV_MAX_FIELDS];
    int columns;
    char raw[CSV_MAX_LINE + 1];       /* the current data line as read, without its newline */
    char text[CSV_MAX_LINE + 1];      /* the same, split in place into fields */
    const char *field[CSV_MAX_FIELDS];
} csv_reader;

/* Open path and split its header. header_text NULL: the first line of the file is the header;
 * else header_text is (a file without a header line: data starts on line 1). 0, or -1 with
 * "path: ..." or "path:1: ..." in err (nothing left open). */
int csv_open(csv_reader *r, const char *path, const char *header_text, char *err,
             size_t errlen);

/* 0 when the header is exactly `names` (comma separated, e.g. "index,row,column,x,y"); else -1
 * with "path:1: expected the header NAMES" in err. */
int csv_header_is(const csv_reader *r, const char *names, char *err, size_t errlen);

/* Index of the first column named `name` at or after column `from`, or -1 (a name that appears
 * twice is found the second time by searching from past the first). */
int csv_column(const csv_reader *r, const char *name, int from);

/* csv_column, or -1 with "path:1: no column 'NAME'" in err. */
int csv_column_need(const csv_reader *r, const char *name, int from, int *col, char *err,
                    size_t errlen);

/* Read the next data line: 1 (its fields are in r->field[0 .. r->columns - 1]), 0 at the end
 * of the file, or -1 with "path:LINE: ..." in err. */
int csv_next(csv_reader *r, char *err, size_t errlen);

/* The current data line as read, without its newline (to copy a row on unchanged, as a merge
 * of rows does). */
const char *csv_raw(const csv_reader *r);

/* Field `col` of the current line as text ("" for an empty field). */
const char *csv_text(const csv_reader *r, int col);

/* Field `col` as a whole decimal number in [min, max], or as a finite double (the whole field
 * must parse). 0, or -1 with "path:LINE: column 'NAME': 'TEXT' is not ..." in err. */
int csv_long(const csv_reader *r, int col, long min, long max, long *out, char *err,
             size_t errlen);
int csv_double(const csv_reader *r, int col, double *out, char *err, size_t errlen);

/* A message about the current line: "path:LINE: " followed by the formatted text. Returns -1,
 * so that a caller can `return csv_error(...)`. */
int csv_error(const csv_reader *r, char *err, size_t errlen, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

void csv_close(csv_reader *r);

#endif
