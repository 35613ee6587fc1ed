/* bench_pareto.c - the time/error plot of bench_solvers' CSV, hand-written SVG: x = the max
 * strain difference from the paper scheme (log), y = median CPU time (log), one colour per
 * scene, a filled dot where the break history is the paper's and a ring where it is not, and
 * each scene's Pareto front (no other run of that scene is both faster and closer) as a line.
 * Runs with error 0 (the paper scheme itself, flow_m = 1) sit on the left edge, marked "= 0".
 * Usage: bench_pareto solvers.csv out.svg */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXP 256
#define W 760.0
#define H 520.0
#define X0 80.0 /* plot area */
#define X1 600.0
#define Y0 30.0
#define Y1 460.0

typedef struct point {
    char scene[32], config[32];
    double t, err;
    int same, front;
} point;

static point p[MAXP];
static int np;

static const char *const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};

static void copy(char *dst, const char *src, size_t n) /* bounded, always terminated */
{
    size_t i;
    for (i = 0; i + 1 < n && src[i]; i++) dst[i] = src[i];
    dst[i] = '\0';
}

static int read_csv(const char *path)
{
    char line[1024];
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    while (fgets(line, sizeof line, f) && np < MAXP) {
        char *fld[16];
        int n = 0;
        char *s = line;
        if (!strncmp(line, "scene,", 6)) continue;
        while (n < 16) {
            fld[n++] = s;
            s = strchr(s, ',');
            if (!s) break;
            *s++ = '\0';
        }
        if (n < 13) continue;
        copy(p[np].scene, fld[0], sizeof p[np].scene);
        copy(p[np].config, fld[1], sizeof p[np].config);
        p[np].t = strtod(fld[4], 0);
        p[np].err = strtod(fld[8], 0);
        p[np].same = strcmp(fld[9], "differs") != 0;
        np++;
    }
    fclose(f);
    return 0;
}

static double lo_x, hi_x, lo_y, hi_y; /* decades */

static double px(double e)
{
    const double v = e > 0.0 ? log10(e) : lo_x;
    return X0 + (X1 - X0) * (v - lo_x) / (hi_x - lo_x);
}

static double py(double t)
{
    const double v = log10(t > 1e-4 ? t : 1e-4);
    return Y1 - (Y1 - Y0) * (v - lo_y) / (hi_y - lo_y);
}

int main(int argc, char **argv)
{
    char scenes[8][32];
    int ns = 0, i, j, s;
    double emin = 1e300, emax = 0.0, tmin = 1e300, tmax = 0.0;
    FILE *o;
    if (argc != 3 || read_csv(argv[1])) {
        fprintf(stderr, "usage: bench_pareto CSV SVG\n");
        return 2;
    }
    for (i = 0; i < np; i++) {
        for (s = 0; s < ns && strcmp(scenes[s], p[i].scene); s++) {}
        if (s == ns && ns < 8) copy(scenes[ns++], p[i].scene, 32);
        if (p[i].err > 0.0 && p[i].err < emin) emin = p[i].err;
        if (p[i].err > emax) emax = p[i].err;
        if (p[i].t < tmin) tmin = p[i].t;
        if (p[i].t > tmax) tmax = p[i].t;
    }
    if (emax <= 0.0) emin = emax = 1e-6;
    lo_x = floor(log10(emin)) - 1.0; /* one decade of room for the error-0 points */
    hi_x = ceil(log10(emax));
    lo_y = floor(log10(tmin > 1e-4 ? tmin : 1e-4));
    hi_y = ceil(log10(tmax));
    if (hi_y <= lo_y) hi_y = lo_y + 1.0;
    if (hi_x <= lo_x) hi_x = lo_x + 1.0;
    /* Pareto front per scene: no other run of the scene is at most as slow and as far, and
     * strictly better in one. */
    for (i = 0; i < np; i++) {
        p[i].front = 1;
        for (j = 0; j < np; j++)
            if (j != i && !strcmp(p[i].scene, p[j].scene) && p[j].t <= p[i].t &&
                p[j].err <= p[i].err && (p[j].t < p[i].t || p[j].err < p[i].err))
                p[i].front = 0;
    }
    o = fopen(argv[2], "w");
    if (!o) {
        fprintf(stderr, "cannot write %s\n", argv[2]);
        return 2;
    }
    fprintf(o,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%g\" height=\"%g\" "
            "font-family=\"sans-serif\" font-size=\"11\">\n",
            W, H);
    fprintf(o, "<rect width=\"%g\" height=\"%g\" fill=\"white\"/>\n", W, H);
    for (i = (int)lo_x; i <= (int)hi_x; i++) {
        const double x = px(pow(10.0, i));
        fprintf(o, "<line x1=\"%.1f\" y1=\"%g\" x2=\"%.1f\" y2=\"%g\" stroke=\"#ddd\"/>\n", x, Y0,
                x, Y1);
        if (i == (int)lo_x)
            fprintf(o, "<text x=\"%.1f\" y=\"%g\" text-anchor=\"middle\">= 0</text>\n", x, Y1 + 15);
        else
            fprintf(o, "<text x=\"%.1f\" y=\"%g\" text-anchor=\"middle\">1e%d</text>\n", x, Y1 + 15,
                    i);
    }
    for (i = (int)lo_y; i <= (int)hi_y; i++) {
        const double y = py(pow(10.0, i));
        fprintf(o, "<line x1=\"%g\" y1=\"%.1f\" x2=\"%g\" y2=\"%.1f\" stroke=\"#ddd\"/>\n", X0, y,
                X1, y);
        fprintf(o, "<text x=\"%g\" y=\"%.1f\" text-anchor=\"end\">%g s</text>\n", X0 - 4, y + 4,
                pow(10.0, i));
    }
    fprintf(o,
            "<rect x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\" fill=\"none\" stroke=\"black\"/>\n",
            X0, Y0, X1 - X0, Y1 - Y0);
    fprintf(o,
            "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">max strain difference from the paper "
            "scheme (over every timestep while the break history agrees)</text>\n",
            (X0 + X1) / 2, H - 30);
    fprintf(o,
            "<text x=\"15\" y=\"%g\" transform=\"rotate(-90 15 %g)\" text-anchor=\"middle\">CPU "
            "time of the run (median)</text>\n",
            (Y0 + Y1) / 2, (Y0 + Y1) / 2);
    for (s = 0; s < ns; s++) {
        const char *col = colours[s % 5];
        double last_e = -1.0;
        int first = 1;
        /* the front, in order of error */
        fprintf(o, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"1.5\" points=\"", col);
        for (;;) {
            int best = -1;
            for (i = 0; i < np; i++)
                if (p[i].front && !strcmp(p[i].scene, scenes[s]) && p[i].err > last_e &&
                    (best < 0 || p[i].err < p[best].err))
                    best = i;
            if (best < 0) break;
            fprintf(o, "%s%.1f,%.1f", first ? "" : " ", px(p[best].err), py(p[best].t));
            first = 0;
            last_e = p[best].err;
        }
        fprintf(o, "\"/>\n");
        for (i = 0, j = 0; i < np; i++) {
            if (strcmp(p[i].scene, scenes[s])) continue;
            fprintf(o,
                    "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"%s\" stroke=\"%s\" "
                    "stroke-width=\"1.5\"/>\n",
                    px(p[i].err), py(p[i].t), p[i].same ? col : "white", col);
            /* the error-0 runs share a point: their labels go one under the other */
            fprintf(o, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"9\" fill=\"%s\">%s</text>\n",
                    px(p[i].err) + 6, py(p[i].t) - 4 + (p[i].err > 0.0 ? 0 : 10 * j++), col,
                    p[i].config);
        }
        fprintf(
            o,
            "<circle cx=\"%g\" cy=\"%d\" r=\"4\" fill=\"%s\"/><text x=\"%g\" y=\"%d\">%s</text>\n",
            X1 + 20, 50 + 18 * s, col, X1 + 30, 54 + 18 * s, scenes[s]);
    }
    fprintf(o, "<text x=\"%g\" y=\"%d\">filled: same break history</text>\n", X1 + 12,
            60 + 18 * ns);
    fprintf(o, "<text x=\"%g\" y=\"%d\">ring: history differs</text>\n", X1 + 12, 75 + 18 * ns);
    fprintf(o, "<text x=\"%g\" y=\"%d\">line: Pareto front</text>\n", X1 + 12, 90 + 18 * ns);
    fprintf(o, "</svg>\n");
    fclose(o);
    return 0;
}
