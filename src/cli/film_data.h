/* film_data.h - a film's state as plain data (node positions and spring states), taken from a
 * live cf_sim or read back from the nodes.csv / springs.csv a run wrote, so that one drawing
 * code (svg.c) serves snapshots during a run, the final picture and a strip of finished runs. */
#ifndef CF_FILM_DATA_H
#define CF_FILM_DATA_H

#include <stddef.h>
#include <stdio.h>

#include "clayfilm.h"

typedef struct film_spring {
    int a, b;          /* node indices, canonical order (clayfilm.h) */
    int kind;          /* cf_spring_kind */
    double natural;    /* current natural length */
    double length;     /* current length |x_b - x_a| */
    double strain;     /* (length - natural) / natural */
    int broken;        /* 1 once broken */
    int break_step;    /* timestep it broke, 0 if intact */
} film_spring;

typedef struct film_data {
    int L, H;          /* nodes per row, sample rows; (H + 1) L nodes, node (i,j) = j L + i */
    int nodes, springs;
    int step;          /* timesteps done when taken */
    int breaks;        /* broken springs */
    double *x, *y;     /* positions; the substrate rests at (i, 0), sample nodes at (i, j) */
    film_spring *sp;
    char label[256];   /* caption of the picture */
} film_data;

/* A copy of the state of sim (heap memory; film_free releases it). Returns 0, or -1 when out of
 * memory or when the lattice has no adhesion spring to read L from. */
int film_from_sim(film_data *f, const cf_sim *sim, const char *label);

/* Read DIR/nodes.csv and DIR/springs.csv (the formats of state_files.h); the label is DIR and,
 * when DIR/summary.txt is there, its outcome and steps. Returns 0, or -1 with a message naming
 * the file and line. */
int film_load_dir(film_data *f, const char *dir, char *err, size_t errlen);

void film_free(film_data *f);

#endif
