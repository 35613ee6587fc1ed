/* svg.c - draws a film's state as an SVG picture (see svg.h). One lattice spacing is SCALE
 * pixels; y grows upwards in the model and downwards in SVG, hence the flip in py(). */
#include "svg.h"

#include <math.h>

#define SCALE 12.0
#define MARGIN 16.0

typedef struct frame { double height; } frame;

static double px(double x) { return MARGIN + SCALE * x; }
static double py(const frame *fr, double y) { return fr->height - MARGIN - SCALE * (y + 1.0); }

/* strain -> colour: blue (-0.2 or less) .. grey (0) .. red (+0.2 or more) */
static void strain_colour(double e, int *r, int *g, int *b)
{
    double t = e / 0.2;
    if (t > 1.0) t = 1.0;
    if (t < -1.0) t = -1.0;
    if (t >= 0.0) { *r = 150 + (int)(105 * t); *g = 150 - (int)(130 * t); *b = 150 - (int)(130 * t); }
    else { *r = 150 + (int)(130 * t); *g = 150 + (int)(130 * t); *b = 150 - (int)(105 * t); }
}

void svg_escape(FILE *f, const char *s)
{
    for (; s && *s; s++) {
        if (*s == '<') fputs("&lt;", f);
        else if (*s == '>') fputs("&gt;", f);
        else if (*s == '&') fputs("&amp;", f);
        else fputc(*s, f);
    }
}

int svg_write_state(FILE *f, const cf_sim *sim, const char *title)
{
    const double *x = cf_positions_x(sim), *y = cf_positions_y(sim);
    const int nodes = cf_node_count(sim), springs = cf_spring_count(sim);
    int L = 0, H, k, n;
    double width;
    frame fr;
    cf_spring_state ss;
    /* L is the node distance of an adhesion spring, (i,0)-(i,1) */
    for (k = 0; k < springs; k++) {
        cf_spring_info(sim, k, &ss);
        if (ss.kind == CF_SPRING_ADHESION) { L = ss.b - ss.a; break; }
    }
    if (L <= 0) return -1;
    H = nodes / L - 1;
    width = 2.0 * MARGIN + SCALE * (L - 1);
    fr.height = 2.0 * MARGIN + SCALE * (H + 1) + 20.0;
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
               "viewBox=\"0 0 %.0f %.0f\">\n", width, fr.height, width, fr.height);
    fprintf(f, "<title>");
    svg_escape(f, title);
    fprintf(f, "</title>\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
    fprintf(f, "<text x=\"%.1f\" y=\"12\" font-family=\"sans-serif\" font-size=\"11\">", MARGIN);
    svg_escape(f, title);
    fprintf(f, "</text>\n");
    fprintf(f, "<rect class=\"substrate\" x=\"0\" y=\"%.1f\" width=\"%.0f\" height=\"%.1f\" "
               "fill=\"#b08050\"/>\n", py(&fr, 0.0), width, fr.height - py(&fr, 0.0));
    fprintf(f, "<g class=\"springs\" stroke-width=\"2\" stroke-linecap=\"round\">\n");
    for (k = 0; k < springs; k++) {
        int r, g, b;
        cf_spring_info(sim, k, &ss);
        if (ss.broken) continue;
        strain_colour(ss.strain, &r, &g, &b);
        fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"rgb(%d,%d,%d)\"/>\n",
                px(x[ss.a]), py(&fr, y[ss.a]), px(x[ss.b]), py(&fr, y[ss.b]), r, g, b);
    }
    fprintf(f, "</g>\n<g class=\"broken\" stroke=\"black\" stroke-width=\"1.5\">\n");
    for (k = 0; k < springs; k++) {
        double my;
        cf_spring_info(sim, k, &ss);
        if (!ss.broken) continue;
        my = 0.5 * (y[ss.a] + y[ss.b]);
        if (ss.kind == CF_SPRING_HORIZONTAL) /* a tick across the spring */
            fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"/>\n",
                    px(0.5 * (x[ss.a] + x[ss.b])), py(&fr, my - 0.3),
                    px(0.5 * (x[ss.a] + x[ss.b])), py(&fr, my + 0.3));
        else
            fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"/>\n",
                    px(x[ss.a] - 0.3), py(&fr, 0.5 * (y[ss.a] + y[ss.b])),
                    px(x[ss.a] + 0.3), py(&fr, 0.5 * (y[ss.a] + y[ss.b])));
    }
    fprintf(f, "</g>\n<g class=\"slip\" stroke=\"green\" stroke-width=\"2\">\n");
    for (n = 0; n < L; n++)
        if (x[n] != (double)n)
            fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"/>\n", px((double)n),
                    py(&fr, 0.0) + 4.0, px(x[n]), py(&fr, 0.0) + 4.0);
    fprintf(f, "</g>\n<g class=\"nodes\" fill=\"#333\">\n");
    for (n = L; n < nodes; n++)
        fprintf(f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"1.6\"/>\n", px(x[n]), py(&fr, y[n]));
    fprintf(f, "</g>\n</svg>\n");
    return ferror(f) ? -1 : 0;
}
