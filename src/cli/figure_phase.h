/* figure_phase.h - phase.svg: a sweep's outcomes as a table of coloured cells, one row per
 * combination of the keys before the last swept key, one column per value of that key, with
 * the colours' meanings as swatches inside the picture. Cells carry the class cell-c (crack,
 * red), cell-p (peel, blue), cell-b (both, purple), cell-n (none, grey), cell-E (the run
 * failed) or cell-q (no row yet), the last two black; the legend's swatches the classes
 * legend-c, legend-p, legend-b, legend-n and legend-E. */
#ifndef CF_FIGURE_PHASE_H
#define CF_FIGURE_PHASE_H

#include <stddef.h>
#include <stdio.h>

typedef struct phase_table {
    const char *title;         /* the spec's path */
    long rows, cols;
    const char *letters;       /* rows * cols letters, row by row: c p b n E ? */
    const char *col_key;       /* the key of the columns, or NULL */
    /* The label of row r ("S2=0.05 vth=inf ") and of column c (the key's value), into buf. */
    void (*row_label)(const void *ctx, long r, char *buf, size_t n);
    void (*col_label)(const void *ctx, long c, char *buf, size_t n);
    const void *ctx;
} phase_table;

/* 0, or -1 on a stream error. */
int figure_phase_write(FILE *f, const phase_table *t);

#endif
