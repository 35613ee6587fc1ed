/* film_data.c - film_data from a live simulation, or from the CSV files of a finished run
 * (read with csv.c, the reader of the CLI's own CSV files). */
#define _POSIX_C_SOURCE 200809L
#include "film_data.h"

#include <stdlib.h>
#include <string.h>

#include "csv.h"

static int alloc_film(film_data *f, int nodes, int springs)
{
    f->nodes = nodes;
    f->springs = springs;
    f->x = malloc(sizeof *f->x * (size_t)(nodes > 0 ? nodes : 1));
    f->y = malloc(sizeof *f->y * (size_t)(nodes > 0 ? nodes : 1));
    f->sp = malloc(sizeof *f->sp * (size_t)(springs > 0 ? springs : 1));
    if (f->x && f->y && f->sp) return 0;
    film_free(f);
    return -1;
}

void film_free(film_data *f)
{
    free(f->x);
    free(f->y);
    free(f->sp);
    f->x = f->y = NULL;
    f->sp = NULL;
}

int film_from_sim(film_data *f, const cf_sim *sim, const char *label)
{
    const double *x = cf_positions_x(sim), *y = cf_positions_y(sim);
    const cf_break_event *ev;
    cf_result r;
    int k, n = 0;
    memset(f, 0, sizeof *f);
    if (alloc_film(f, cf_node_count(sim), cf_spring_count(sim))) return -1;
    for (k = 0; k < f->nodes; k++) {
        f->x[k] = x[k];
        f->y[k] = y[k];
    }
    for (k = 0; k < f->springs; k++) {
        cf_spring_state ss;
        film_spring *s = &f->sp[k];
        cf_spring_info(sim, k, &ss);
        s->a = ss.a;
        s->b = ss.b;
        s->kind = (int)ss.kind;
        s->natural = ss.natural;
        s->length = ss.length;
        s->strain = ss.strain;
        s->broken = ss.broken;
        s->break_step = 0;
        if (ss.kind == CF_SPRING_ADHESION && !f->L) f->L = ss.b - ss.a; /* (i,0)-(i,1) */
    }
    ev = cf_breaks(sim, &n);
    for (k = 0; ev && k < n; k++)
        if (ev[k].spring >= 0 && ev[k].spring < f->springs) f->sp[ev[k].spring].break_step = ev[k].timestep;
    cf_result_get(sim, &r);
    f->step = r.steps;
    f->breaks = r.breaks;
    if (f->L <= 0 || f->nodes % f->L) {
        film_free(f);
        return -1;
    }
    f->H = f->nodes / f->L - 1;
    snprintf(f->label, sizeof f->label, "%s", label ? label : "");
    return 0;
}

#define NODES_HEADER "index,row,column,x,y"
#define SPRINGS_HEADER "index,kind,a,b,natural,length,strain,broken,break_timestep"
#define MAX_NODES 100000000L
#define MAX_SPRINGS 300000000L

/* DIR/NAME opened with its header checked. */
static int open_state(csv_reader *r, const char *dir, const char *name, const char *header,
                      char *err, size_t errlen)
{
    char path[4096];
    FILE *f;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (!(f = fopen(path, "rb"))) {
        snprintf(err, errlen, "%s: cannot open (did `clayfilm run --out %s` finish?)", path, dir);
        return -1;
    }
    fclose(f);
    if (csv_open(r, path, NULL, err, errlen)) return -1;
    if (csv_header_is(r, header, err, errlen)) {
        csv_close(r);
        return -1;
    }
    return 0;
}

/* The lattice of nodes.csv: its rows counted, and the largest row and column. */
static int lattice_size(csv_reader *r, const char *dir, long *nodes, long *max_row,
                        long *max_col, char *err, size_t errlen)
{
    long v;
    int got;
    *nodes = 0;
    *max_row = *max_col = -1;
    if (open_state(r, dir, "nodes.csv", NODES_HEADER, err, errlen)) return -1;
    while ((got = csv_next(r, err, errlen)) > 0) {
        if (++*nodes > MAX_NODES) {
            csv_close(r);
            return csv_error(r, err, errlen, "more than %ld nodes", MAX_NODES);
        }
        if (csv_long(r, 1, 0, CF_MAX_SIDE, &v, err, errlen)) break;
        if (v > *max_row) *max_row = v;
        if (csv_long(r, 2, 0, CF_MAX_SIDE - 1, &v, err, errlen)) break;
        if (v > *max_col) *max_col = v;
    }
    csv_close(r);
    return got == 0 ? 0 : -1;
}

/* nodes.csv into f: rows in index order 0..nodes-1, each at its (row, column). */
static int read_nodes(csv_reader *r, film_data *f, const char *dir, char *err, size_t errlen)
{
    long idx, row, col, n = 0;
    int got;
    if (open_state(r, dir, "nodes.csv", NODES_HEADER, err, errlen)) return -1;
    while ((got = csv_next(r, err, errlen)) > 0) {
        if (csv_long(r, 0, 0, f->nodes - 1, &idx, err, errlen) ||
            csv_long(r, 1, 0, f->H, &row, err, errlen) ||
            csv_long(r, 2, 0, f->L - 1, &col, err, errlen) ||
            csv_double(r, 3, &f->x[n], err, errlen) || csv_double(r, 4, &f->y[n], err, errlen))
            break;
        if (idx != n || idx != row * f->L + col) {
            got = csv_error(r, err, errlen, "node %ld at row %ld, column %ld: expected node %ld "
                            "in index order, index = row L + column", idx, row, col, n);
            break;
        }
        n++;
    }
    csv_close(r);
    return got == 0 ? 0 : -1;
}

/* springs.csv into f: rows in index order, every field in its range. */
static int read_springs(csv_reader *r, film_data *f, const char *dir, char *err, size_t errlen)
{
    long idx, a, b, broken, when, n = 0;
    int got;
    if (open_state(r, dir, "springs.csv", SPRINGS_HEADER, err, errlen)) return -1;
    while ((got = csv_next(r, err, errlen)) > 0) {
        film_spring *s = &f->sp[n];
        const char *kind = csv_text(r, 1);
        if (n >= f->springs) {
            got = csv_error(r, err, errlen, "more springs than the %d of the lattice", f->springs);
            break;
        }
        if (csv_long(r, 0, 0, f->springs - 1, &idx, err, errlen) ||
            csv_long(r, 2, 0, f->nodes - 1, &a, err, errlen) ||
            csv_long(r, 3, 0, f->nodes - 1, &b, err, errlen) ||
            csv_double(r, 4, &s->natural, err, errlen) ||
            csv_double(r, 5, &s->length, err, errlen) ||
            csv_double(r, 6, &s->strain, err, errlen) ||
            csv_long(r, 7, 0, 1, &broken, err, errlen) ||
            csv_long(r, 8, 0, 2147483647L, &when, err, errlen))
            break;
        if (idx != n) {
            got = csv_error(r, err, errlen, "spring %ld: expected spring %ld (index order)", idx, n);
            break;
        }
        if (strlen(kind) != 1 || !strchr("hva", kind[0])) {
            got = csv_error(r, err, errlen, "column 'kind': '%s' is not h, v or a", kind);
            break;
        }
        s->kind = kind[0] == 'h' ? CF_SPRING_HORIZONTAL : kind[0] == 'v' ? CF_SPRING_VERTICAL
                                                                          : CF_SPRING_ADHESION;
        s->a = (int)a;
        s->b = (int)b;
        s->broken = (int)broken;
        s->break_step = (int)when;
        f->breaks += s->broken;
        n++;
    }
    csv_close(r);
    return got == 0 ? 0 : -1;
}

/* Rows of springs.csv, checked only as CSV (the values are read by read_springs). */
static int count_springs(csv_reader *r, const char *dir, long *springs, char *err, size_t errlen)
{
    int got;
    *springs = 0;
    if (open_state(r, dir, "springs.csv", SPRINGS_HEADER, err, errlen)) return -1;
    while ((got = csv_next(r, err, errlen)) > 0)
        if (++*springs > MAX_SPRINGS) {
            got = csv_error(r, err, errlen, "more than %ld springs", MAX_SPRINGS);
            break;
        }
    csv_close(r);
    return got == 0 ? 0 : -1;
}

/* Caption: DIR, then the outcome and completion times from DIR/summary.txt when present (the
 * timesteps run are in the panel's second line). */
static void make_label(film_data *f, const char *dir)
{
    char path[4096], line[512], outcome[24] = "", tc[16] = "?", tp[16] = "?";
    FILE *in;
    snprintf(path, sizeof path, "%s/summary.txt", dir);
    if ((in = fopen(path, "r")) != NULL) {
        while (fgets(line, sizeof line, in)) {
            line[strcspn(line, "\n")] = '\0';
            if (!strncmp(line, "outcome: ", 9)) snprintf(outcome, sizeof outcome, "%.20s", line + 9);
            if (!strncmp(line, "t_crack: ", 9)) snprintf(tc, sizeof tc, "%.12s", line + 9);
            if (!strncmp(line, "t_peel: ", 8)) snprintf(tp, sizeof tp, "%.12s", line + 8);
            if (!strncmp(line, "steps: ", 7)) f->step = atoi(line + 7);
        }
        fclose(in);
    }
    if (outcome[0])
        snprintf(f->label, sizeof f->label, "%.120s: L = %d, H = %d, outcome %s (t_crack %s, "
                 "t_peel %s)", dir, f->L, f->H, outcome, tc, tp);
    else
        snprintf(f->label, sizeof f->label, "%.200s: L = %d, H = %d", dir, f->L, f->H);
}

int film_load_dir(film_data *f, const char *dir, char *err, size_t errlen)
{
    static csv_reader r; /* static: its line buffers are too large for a deep stack */
    long nodes, springs, max_row, max_col;
    int k;
    memset(f, 0, sizeof *f);
    if (lattice_size(&r, dir, &nodes, &max_row, &max_col, err, errlen) ||
        count_springs(&r, dir, &springs, err, errlen))
        return -1;
    if (max_row < 1 || max_col < 1 || nodes != (max_row + 1) * (max_col + 1)) {
        snprintf(err, errlen, "%s/nodes.csv: not a (H+1) x L lattice", dir);
        return -1;
    }
    if (alloc_film(f, (int)nodes, (int)springs)) {
        snprintf(err, errlen, "%s: out of memory", dir);
        return -1;
    }
    f->L = (int)max_col + 1;
    f->H = (int)max_row;
    if (read_nodes(&r, f, dir, err, errlen) || read_springs(&r, f, dir, err, errlen)) {
        film_free(f);
        return -1;
    }
    for (k = 0; k < f->springs; k++)
        if (f->sp[k].break_step > f->step) f->step = f->sp[k].break_step;
    make_label(f, dir);
    return 0;
}
