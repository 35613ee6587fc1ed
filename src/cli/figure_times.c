/* figure_times.c - times.svg from a sweep's results.csv (figure_times.h). */
#define _POSIX_C_SOURCE 200809L
#include "figure_times.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"
#include "output.h"
#include "svg.h"

#define MAX_ROWS 100000
#define MAX_GROUPS 8       /* curves beyond these share the last colour */
#define PW 560.0           /* plot area */
#define PH 320.0
#define LEFT 70.0
#define TOP 40.0
#define DODGE 3.0          /* px between the curves of neighbouring groups */

typedef struct row {
    double x;
    int t[2];              /* t_crack, t_peel; 0 = none (or failed run) */
    int group;
} row;

typedef struct table {
    char xkey[64];
    int ngroups;
    char group[MAX_GROUPS + 1][256];
    long nrows;
    row *rows;
    int numeric;           /* 1 if every x value is a finite number */
    int overflow;          /* 1 if more than MAX_GROUPS combinations share the last colour */
} table;

static const char *const palette[MAX_GROUPS] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd",
                                                 "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

static int find_group(table *t, const char *name)
{
    int g;
    for (g = 0; g < t->ngroups; g++)
        if (!strcmp(t->group[g], name)) return g;
    if (t->ngroups == MAX_GROUPS) {
        t->overflow = 1;
        return MAX_GROUPS - 1;
    }
    snprintf(t->group[t->ngroups], sizeof t->group[0], "%s", name);
    return t->ngroups++;
}

/* results.csv into t: the x key is the last column before `status` (the last swept key), the
 * group of a row its values of the keys before that. */
static int load(table *t, const char *path, char *err, size_t errlen)
{
    static csv_reader r; /* static: its line buffers are too large for a deep stack */
    int status, tc, tp, i, got = 0;
    memset(t, 0, sizeof *t);
    if (csv_open(&r, path, NULL, err, errlen)) return -1;
    if (csv_column_need(&r, "status", 1, &status, err, errlen) ||
        csv_column_need(&r, "t_crack", status + 1, &tc, err, errlen) ||
        csv_column_need(&r, "t_peel", status + 1, &tp, err, errlen)) {
        csv_close(&r);
        return -1;
    }
    snprintf(t->xkey, sizeof t->xkey, "%s", status >= 2 ? r.name[status - 1] : "run");
    t->rows = malloc(sizeof *t->rows * MAX_ROWS);
    if (!t->rows) {
        csv_close(&r);
        return snprintf(err, errlen, "out of memory"), -1;
    }
    t->numeric = 1;
    while (t->nrows < MAX_ROWS && (got = csv_next(&r, err, errlen)) > 0) {
        char name[256] = "", *end;
        row *w = &t->rows[t->nrows];
        const int ok = !strcmp(csv_text(&r, status), "ok");
        long v[2] = {0, 0};
        size_t used = 0;
        for (i = 1; i < status - 1 && used + 1 < sizeof name; i++)
            used += (size_t)snprintf(name + used, sizeof name - used, "%s%s = %s",
                                     i > 1 ? ", " : "", r.name[i], csv_text(&r, i));
        w->group = find_group(t, name);
        w->x = strtod(csv_text(&r, status >= 2 ? status - 1 : 0), &end);
        if (*end || w->x != w->x || w->x - w->x != 0.0) t->numeric = 0;
        if (ok && (csv_long(&r, tc, 0, 2147483647L, &v[0], err, errlen) ||
                   csv_long(&r, tp, 0, 2147483647L, &v[1], err, errlen))) {
            csv_close(&r);
            return -1;
        }
        w->t[0] = (int)v[0];
        w->t[1] = (int)v[1];
        t->nrows++;
    }
    csv_close(&r);
    if (got < 0) return -1;
    if (!t->numeric) /* categorical x: position in the group's order */
        for (i = 0; i < (int)t->nrows; i++) {
            long k, pos = 0;
            for (k = 0; k < i; k++) pos += t->rows[k].group == t->rows[i].group;
            t->rows[i].x = (double)pos;
        }
    return 0;
}

/* A tick step of 1, 2 or 5 times a power of ten giving 4 to 10 ticks over span (no libm). */
static double tick_step(double span)
{
    double p = 1.0;
    if (span <= 0.0) return 1.0;
    while (p * 10.0 <= span) p *= 10.0;
    while (p > span) p /= 10.0;
    if (span / p < 4.0) return p / 2.0 > 0.0 && span / (p / 2.0) <= 10.0 ? p / 2.0 : p / 5.0;
    return span / p > 10.0 ? (span / (2.0 * p) > 10.0 ? 5.0 * p : 2.0 * p) : p;
}

static void write_svg(FILE *o, const table *t, const char *title)
{
    double xmin = 0.0, xmax = 1.0, ymax = 1.0, step, v;
    long i;
    int g, k;
    for (i = 0; i < t->nrows; i++) {
        const row *r = &t->rows[i];
        if (!i || r->x < xmin) xmin = r->x;
        if (!i || r->x > xmax) xmax = r->x;
        for (k = 0; k < 2; k++)
            if (r->t[k] > ymax) ymax = r->t[k];
    }
    if (xmax <= xmin) xmax = xmin + 1.0;
    step = tick_step(ymax);
    ymax = step * (double)(long)(ymax / step + 0.999999);
    fprintf(o, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
               "width=\"%.0f\" height=\"%.0f\" font-family=\"sans-serif\" font-size=\"11\">\n<title>",
            LEFT + PW + 20.0, TOP + PH + 70.0 + 16.0 * (t->ngroups + 1 + (t->ngroups > 1)));
    svg_escape(o, title);
    fprintf(o, "</title>\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
               "<text x=\"%.1f\" y=\"20\" font-size=\"13\">", LEFT);
    svg_escape(o, title);
    fprintf(o, "</text>\n<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" "
               "stroke=\"black\"/>\n", LEFT, TOP, PW, PH);
    for (v = 0.0; v <= ymax + 0.5 * step; v += step) { /* y ticks and grid */
        const double y = TOP + PH - PH * v / ymax;
        fprintf(o, "<line x1=\"%.1f\" y1=\"%.2f\" x2=\"%.1f\" y2=\"%.2f\" stroke=\"#ddd\"/>\n"
                   "<text x=\"%.1f\" y=\"%.2f\" text-anchor=\"end\">%g</text>\n",
                LEFT, y, LEFT + PW, y, LEFT - 4.0, y + 4.0, v);
    }
    step = tick_step(xmax - xmin);
    for (v = step * (double)(long)(xmin / step); v <= xmax + 1e-9 * step; v += step) {
        const double x = LEFT + PW * (v - xmin) / (xmax - xmin);
        if (v < xmin - 1e-9 * step) continue;
        fprintf(o, "<line x1=\"%.2f\" y1=\"%.1f\" x2=\"%.2f\" y2=\"%.1f\" stroke=\"black\"/>\n"
                   "<text x=\"%.2f\" y=\"%.1f\" text-anchor=\"middle\">%g</text>\n",
                x, TOP + PH, x, TOP + PH + 4.0, x, TOP + PH + 16.0, v);
    }
    fprintf(o, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">", LEFT + PW / 2.0, TOP + PH + 32.0);
    svg_escape(o, t->xkey);
    fprintf(o, "%s</text>\n<text transform=\"translate(18 %.1f) rotate(-90)\" text-anchor=\"middle\">"
               "completion timestep</text>\n", t->numeric ? "" : " (in order; not numeric)",
            TOP + PH / 2.0);
    for (g = 0; g < t->ngroups; g++)
        for (k = 0; k < 2; k++) {
            const char *cls = k ? "tp" : "tc";
            const double dodge = DODGE * ((double)g - 0.5 * (double)(t->ngroups - 1));
            fprintf(o, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"1.5\"%s points=\"",
                    palette[g], k ? " stroke-dasharray=\"5,3\"" : "");
            for (i = 0; i < t->nrows; i++) {
                const row *r = &t->rows[i];
                if (r->group != g || r->t[k] <= 0) continue;
                fprintf(o, "%.2f,%.2f ", LEFT + PW * (r->x - xmin) / (xmax - xmin) + dodge,
                        TOP + PH - PH * r->t[k] / ymax);
            }
            fprintf(o, "\"/>\n");
            for (i = 0; i < t->nrows; i++) {
                const row *r = &t->rows[i];
                const double x = LEFT + PW * (r->x - xmin) / (xmax - xmin) + dodge,
                             y = TOP + PH - PH * r->t[k] / ymax;
                if (r->group != g || r->t[k] <= 0) continue;
                if (k) fprintf(o, "<rect class=\"%s\" x=\"%.2f\" y=\"%.2f\" width=\"6\" height=\"6\" "
                                  "fill=\"none\" stroke=\"%s\"/>\n", cls, x - 3.0, y - 3.0, palette[g]);
                else fprintf(o, "<circle class=\"%s\" cx=\"%.2f\" cy=\"%.2f\" r=\"3\" fill=\"%s\"/>\n",
                             cls, x, y, palette[g]);
            }
        }
    v = TOP + PH + 52.0;
    fprintf(o, "<text x=\"%.1f\" y=\"%.1f\">solid, circles: t_crack (a crack through the film); "
               "dashed, squares: t_peel (peeled off); never = no point</text>\n", LEFT, v);
    if (t->ngroups > 1) {
        v += 16.0;
        fprintf(o, "<text x=\"%.1f\" y=\"%.1f\">each colour is drawn %g px right of the one "
                   "above it, so that equal values stay visible</text>\n", LEFT, v, DODGE);
    }
    for (g = 0; g < t->ngroups; g++) {
        v += 16.0;
        fprintf(o, "<rect x=\"%.1f\" y=\"%.1f\" width=\"14\" height=\"4\" fill=\"%s\"/>\n"
                   "<text x=\"%.1f\" y=\"%.1f\">", LEFT, v - 6.0, palette[g], LEFT + 20.0, v);
        svg_escape(o, t->group[g][0] ? t->group[g] : "all runs");
        fprintf(o, "%s</text>\n", g == MAX_GROUPS - 1 && t->overflow ? " (and the further combinations)" : "");
    }
    fprintf(o, "</svg>\n");
}

int times_write(const char *dir, char *err, size_t errlen)
{
    char path[OUT_PATH_MAX + 32], title[OUT_PATH_MAX + 64];
    table t;
    out_file o;
    int rc = -1;
    snprintf(path, sizeof path, "%s/results.csv", dir);
    if (load(&t, path, err, errlen)) {
        free(t.rows);
        return -1;
    }
    snprintf(title, sizeof title, "completion times of %s", path);
    memset(&o, 0, sizeof o);
    if (out_open(&o, dir, "times.svg", err, errlen)) goto done;
    write_svg(o.f, &t, title);
    if (out_finish(&o, err, errlen) || out_commit(&o, dir, err, errlen)) goto done;
    rc = 0;
done:
    out_abort(&o);
    free(t.rows);
    return rc;
}
