/* calib_front.c - the Pareto front of the calibration search as a hand-written SVG: each
 * point is one reading of the unstated quantities, x = its L = 80 crack-count error (sum over
 * H = 4, 8, 12 of |count - paper|), y = the share of slip-table cells that agree with the
 * paper; a point is on the front when no other point is at least as good in both and better in
 * one. Full 640-cell tables and reduced grids do not compare, so each grid size gets its own
 * colour and its own front.
 * Input CSV (a # line is a comment): name,agree,cells,count_error
 * stdout gets the front as a markdown table, numbered as in the figure (docs/reproduction.md
 * includes it, so that its numbers come from here).
 * Usage: calib_front FRONT.csv OUT.svg > FRONT.md */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXP 256
#define MAXG 4
#define W 880.0
#define HT 540.0
#define X0 70.0
#define X1 600.0
#define Y0 30.0
#define Y1 470.0

typedef struct point {
    char name[48];
    int agree, cells, err, front, grid, label;
} point;

static point p[MAXP];
static int np, grid_cells[MAXG], ngrid;
static const char *const colours[MAXG] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd"};
static int max_err = 1;
#define ERR_CAP 30 /* errors beyond this sit on the right edge, marked */
static double lo_share = 1.0;

static int read_front(const char *path)
{
    char line[512];
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    while (fgets(line, sizeof line, f)) {
        char name[48];
        int a, c, e, g;
        if (line[0] == '#' || line[0] == '\n') continue;
        if (sscanf(line, "%47[^,],%d,%d,%d", name, &a, &c, &e) != 4 || c <= 0 || a < 0 ||
            a > c || e < 0) {
            fprintf(stderr, "calib_front: %s: bad line: %s", path, line);
            fclose(f);
            return -1;
        }
        if (np == MAXP) break;
        for (g = 0; g < ngrid && grid_cells[g] != c; g++) {}
        if (g == ngrid) {
            if (ngrid == MAXG) {
                fprintf(stderr, "calib_front: more than %d grid sizes\n", MAXG);
                fclose(f);
                return -1;
            }
            grid_cells[ngrid++] = c;
        }
        strcpy(p[np].name, name);
        p[np].agree = a;
        p[np].cells = c;
        p[np].err = e;
        p[np].grid = g;
        if (e > max_err) max_err = e;
        if ((double)a / c < lo_share) lo_share = (double)a / c;
        np++;
    }
    fclose(f);
    return 0;
}

static double share(int i) { return (double)p[i].agree / p[i].cells; }
static double px(int err)
{
    return X0 + (X1 - X0) * (err < max_err ? err : max_err) / (max_err + 1.0);
}
static double py(double s) { return Y1 - (Y1 - Y0) * (s - lo_share) / (1.0 - lo_share); }

int main(int argc, char **argv)
{
    int i, j, g, e, nlab = 0;
    char tmp[1024];
    FILE *o;
    if (argc != 3 || read_front(argv[1]) || np == 0) {
        fprintf(stderr, "usage: calib_front FRONT.csv OUT.svg (name,agree,cells,count_error)\n");
        return 2;
    }
    lo_share = (double)(int)(lo_share * 20.0) / 20.0; /* down to a multiple of 5% */
    if (lo_share >= 0.95) lo_share = 0.9;
    if (max_err > ERR_CAP) max_err = ERR_CAP;
    for (i = 0; i < np; i++) {
        p[i].front = 1;
        for (j = 0; j < np; j++)
            if (j != i && p[j].grid == p[i].grid && p[j].err <= p[i].err &&
                share(j) >= share(i) && (p[j].err < p[i].err || share(j) > share(i)))
                p[i].front = 0;
    }
    if (snprintf(tmp, sizeof tmp, "%s.tmp", argv[2]) >= (int)sizeof tmp) return 2;
    o = fopen(tmp, "w");
    if (!o) {
        fprintf(stderr, "calib_front: cannot write %s\n", tmp);
        return 2;
    }
    fprintf(o,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%g\" height=\"%g\" "
            "font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"%g\" height=\"%g\" "
            "fill=\"white\"/>\n",
            W, HT, W, HT);
    for (e = 0; e <= max_err; e++) {
        fprintf(o, "<line x1=\"%.1f\" y1=\"%g\" x2=\"%.1f\" y2=\"%g\" stroke=\"#eee\"/>\n",
                px(e), Y0, px(e), Y1);
        if (max_err <= 15 || e % 5 == 0 || e == max_err)
            fprintf(o, "<text x=\"%.1f\" y=\"%g\" text-anchor=\"middle\">%s%d</text>\n",
                    px(e), Y1 + 15, e == ERR_CAP ? "&gt;= " : "", e);
    }
    for (i = 0; i <= (int)((1.0 - lo_share) * 20.0 + 0.5); i++) {
        const double s = lo_share + 0.05 * i;
        fprintf(o, "<line x1=\"%g\" y1=\"%.1f\" x2=\"%g\" y2=\"%.1f\" stroke=\"#eee\"/>\n", X0,
                py(s), X1, py(s));
        fprintf(o, "<text x=\"%g\" y=\"%.1f\" text-anchor=\"end\">%.0f%%</text>\n", X0 - 4,
                py(s) + 4, 100.0 * s);
    }
    fprintf(o, "<line x1=\"%g\" y1=\"%.1f\" x2=\"%g\" y2=\"%.1f\" stroke=\"#888\" "
               "stroke-dasharray=\"4 3\"/><text x=\"%g\" y=\"%.1f\" fill=\"#888\">goal 95%%</text>\n",
            X0, py(0.95), X1, py(0.95), X1 - 60, py(0.95) - 3);
    fprintf(o, "<rect x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\" fill=\"none\" "
               "stroke=\"black\"/>\n",
            X0, Y0, X1 - X0, Y1 - Y0);
    fprintf(o, "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">L = 80 crack-count error: sum "
               "over H = 4, 8, 12 of |count - paper| (paper 9 / 7 / 6)</text>\n",
            (X0 + X1) / 2, HT - 35);
    fprintf(o, "<text x=\"15\" y=\"%g\" transform=\"rotate(-90 15 %g)\" "
               "text-anchor=\"middle\">slip-table cells as the paper's</text>\n",
            (Y0 + Y1) / 2, (Y0 + Y1) / 2);
    for (g = 0; g < ngrid; g++) {
        int last = -1, first = 1;
        double last_y = 0.0;
        fprintf(o, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"1.5\" points=\"",
                colours[g]);
        for (;;) { /* the front in order of count error: a staircase */
            int best = -1;
            for (i = 0; i < np; i++)
                if (p[i].front && p[i].grid == g && p[i].err > last &&
                    (best < 0 || p[i].err < p[best].err))
                    best = i;
            if (best < 0) break;
            if (!first) fprintf(o, " %.1f,%.1f", px(p[best].err), last_y);
            fprintf(o, "%s%.1f,%.1f", first ? "" : " ", px(p[best].err), py(share(best)));
            first = 0;
            last = p[best].err;
            p[best].label = ++nlab; /* numbered along the front */
            last_y = py(share(best));
        }
        fprintf(o, "\"/>\n");
        for (i = 0; i < np; i++) {
            if (p[i].grid != g) continue;
            fprintf(o,
                    "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%d\" fill=\"%s\" stroke=\"%s\" "
                    "stroke-width=\"1.5\"/>\n",
                    px(p[i].err), py(share(i)), p[i].front ? 4 : 3,
                    p[i].front ? colours[g] : "white", colours[g]);
            if (p[i].label) { /* a number by the point, the name in the list on the right */
                fprintf(o, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\" fill=\"%s\">%d</text>\n",
                        px(p[i].err) + 5, py(share(i)) - 5, colours[g], p[i].label);
                fprintf(o, "<text x=\"%g\" y=\"%d\" font-size=\"10\" fill=\"%s\">%d: %s, "
                           "%d/%d, error %d</text>\n",
                        X1 + 12, 150 + 14 * p[i].label, colours[g], p[i].label, p[i].name, p[i].agree,
                        p[i].cells, p[i].err);
            }
        }
        fprintf(o,
                "<circle cx=\"%g\" cy=\"%d\" r=\"4\" fill=\"%s\"/><text x=\"%g\" y=\"%d\">table "
                "of %d cells</text>\n",
                X1 + 20, 50 + 18 * g, colours[g], X1 + 30, 54 + 18 * g, grid_cells[g]);
    }
    fprintf(o, "<text x=\"%g\" y=\"%d\">filled, named: on the front</text>\n", X1 + 12,
            60 + 18 * ngrid);
    fprintf(o, "<text x=\"%g\" y=\"%d\">ring: dominated</text>\n</svg>\n", X1 + 12,
            75 + 18 * ngrid);
    if (fclose(o) || rename(tmp, argv[2])) {
        fprintf(stderr, "calib_front: cannot write %s\n", argv[2]);
        return 2;
    }
    printf("| on the front | reading | table of | cells as the paper's | count error |\n"
           "|---|---|---|---|---|\n");
    for (j = 1; j <= nlab; j++)
        for (i = 0; i < np; i++)
            if (p[i].label == j)
                printf("| %d | %s | %d cells | %d (%.1f%%) | %d |\n", j, p[i].name, p[i].cells,
                       p[i].agree, 100.0 * share(i), p[i].err);
    return fflush(stdout) ? 2 : 0;
}
