/* film_data.c - film_data from a live simulation or from the CSV files of a finished run. */
#define _POSIX_C_SOURCE 200809L
#include "film_data.h"

#include <stdlib.h>
#include <string.h>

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

/* Rows of a CSV file with a fixed header, read with a callback per data line. */
typedef int (*row_fn)(film_data *f, const char *line, long lineno);

#define CSV_LINE 1024 /* longest line, its newline included, of nodes.csv and springs.csv */

/* One line of in into line[CSV_LINE]: 1, 0 at the end of the file, or -1 (a message naming path
 * and lineno in err) when the line does not fit: it is never split into two rows. */
static int csv_line(FILE *in, char *line, const char *path, long lineno, char *err, size_t errlen)
{
    size_t n;
    if (!fgets(line, CSV_LINE, in)) return 0;
    n = strlen(line);
    if (n + 1 == CSV_LINE && line[n - 1] != '\n') {
        snprintf(err, errlen, "%s:%ld: line longer than %d characters", path, lineno, CSV_LINE - 2);
        return -1;
    }
    return 1;
}

/* The row's fields ended at line + used: only the end of the line may follow. */
static int row_end(const char *line, int used)
{
    return used > 0 && (!strcmp(line + used, "\n") || !line[used]);
}

static int read_csv(film_data *f, const char *dir, const char *name, const char *header, row_fn fn,
                    char *err, size_t errlen)
{
    char path[4096], line[CSV_LINE];
    long lineno = 1;
    int got;
    FILE *in;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (!(in = fopen(path, "r"))) {
        snprintf(err, errlen, "%s: cannot open (did `clayfilm run --out %s` finish?)", path, dir);
        return -1;
    }
    if ((got = csv_line(in, line, path, 1, err, errlen)) < 0) {
        fclose(in);
        return -1;
    }
    if (!got || strcmp(line, header)) {
        snprintf(err, errlen, "%s:1: expected the header %.*s", path, (int)strlen(header) - 1, header);
        fclose(in);
        return -1;
    }
    while ((got = csv_line(in, line, path, lineno + 1, err, errlen)) > 0) {
        lineno++;
        if (fn(f, line, lineno)) {
            snprintf(err, errlen, "%s:%ld: malformed row (expected %.*s)", path, lineno,
                     (int)strlen(header) - 1, header);
            fclose(in);
            return -1;
        }
    }
    if (got < 0) {
        fclose(in);
        return -1;
    }
    fclose(in);
    return 0;
}

/* nodes.csv rows must come in index order 0..nodes-1. */
static int node_row(film_data *f, const char *line, long lineno)
{
    int idx, row, col, used = 0;
    double x, y;
    if (sscanf(line, "%d,%d,%d,%lf,%lf%n", &idx, &row, &col, &x, &y, &used) != 5 ||
        !row_end(line, used))
        return -1;
    if (idx != lineno - 2 || idx >= f->nodes || row < 0 || col < 0 || col >= f->L ||
        idx != row * f->L + col)
        return -1;
    f->x[idx] = x;
    f->y[idx] = y;
    return 0;
}

static int spring_row(film_data *f, const char *line, long lineno)
{
    film_spring *s;
    char kind;
    int idx, used = 0;
    if (lineno - 2 >= f->springs) return -1;
    s = &f->sp[lineno - 2];
    if (sscanf(line, "%d,%c,%d,%d,%lf,%lf,%lf,%d,%d%n", &idx, &kind, &s->a, &s->b, &s->natural,
               &s->length, &s->strain, &s->broken, &s->break_step, &used) != 9 ||
        !row_end(line, used) || (s->broken != 0 && s->broken != 1) || s->break_step < 0)
        return -1;
    s->kind = kind == 'h' ? CF_SPRING_HORIZONTAL : kind == 'v' ? CF_SPRING_VERTICAL
            : kind == 'a' ? CF_SPRING_ADHESION : -1;
    if (idx != lineno - 2 || s->kind < 0 || s->a < 0 || s->b < 0 || s->a >= f->nodes ||
        s->b >= f->nodes)
        return -1;
    if (s->broken) f->breaks++;
    return 0;
}

/* Count the data rows of DIR/NAME, and for nodes.csv the largest row and column. -1 if the
 * file cannot be opened, -2 (message in err) if a line is too long. */
static long count_rows(const char *dir, const char *name, int *max_row, int *max_col, char *err,
                       size_t errlen)
{
    char path[4096], line[CSV_LINE];
    long n = 0;
    int got;
    FILE *in;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (!(in = fopen(path, "r"))) return -1;
    while ((got = csv_line(in, line, path, n + 1, err, errlen)) > 0) {
        int idx, row, col;
        if (n++ && max_row && sscanf(line, "%d,%d,%d", &idx, &row, &col) == 3) {
            if (row > *max_row) *max_row = row;
            if (col > *max_col) *max_col = col;
        }
    }
    fclose(in);
    return got < 0 ? -2 : n - 1;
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
    int max_row = -1, max_col = -1, k;
    long nodes, springs;
    memset(f, 0, sizeof *f);
    nodes = count_rows(dir, "nodes.csv", &max_row, &max_col, err, errlen);
    springs = nodes == -2 ? -2 : count_rows(dir, "springs.csv", NULL, NULL, err, errlen);
    if (nodes == -2 || springs == -2) return -1; /* a line too long: err names it */
    if (nodes < 0 || springs < 0) {
        snprintf(err, errlen, "%s: no nodes.csv or springs.csv (written by `clayfilm run --out`)", dir);
        return -1;
    }
    if (max_row < 1 || max_col < 1 || nodes != (long)(max_row + 1) * (max_col + 1) ||
        nodes > 100000000L || springs > 300000000L) {
        snprintf(err, errlen, "%s/nodes.csv: not a (H+1) x L lattice", dir);
        return -1;
    }
    if (alloc_film(f, (int)nodes, (int)springs)) {
        snprintf(err, errlen, "%s: out of memory", dir);
        return -1;
    }
    f->L = max_col + 1;
    f->H = max_row;
    if (read_csv(f, dir, "nodes.csv", "index,row,column,x,y\n", node_row, err, errlen) ||
        read_csv(f, dir, "springs.csv", "index,kind,a,b,natural,length,strain,broken,break_timestep\n",
                 spring_row, err, errlen)) {
        film_free(f);
        return -1;
    }
    for (k = 0; k < f->springs; k++)
        if (f->sp[k].break_step > f->step) f->step = f->sp[k].break_step;
    make_label(f, dir);
    return 0;
}
