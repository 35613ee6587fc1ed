/* svg.c - draws films as SVG pictures (see svg.h for what is drawn). y grows upwards in the
 * model and downwards in SVG, hence the flip in panel_y(). */
#include "svg.h"

#include <math.h>

#include "utf8.h"

#define MARGIN 16.0
#define CAPTION 30.0      /* caption band above each panel */
#define BAND 14.0         /* substrate band below row 0 */
#define LEGEND 56.0       /* legend band at the bottom */
#define MIN_WIDTH 620.0   /* the legend's width */

typedef struct panel {
    double ox, oy;        /* top-left corner of the panel in the picture */
    double scale;         /* pixels per lattice spacing */
    double width, height; /* of the whole panel */
    const film_data *fd;
} panel;

static double scale_for(const film_data *fd)
{
    double s = 24.0;
    if (fd->L > 1 && 1200.0 / (fd->L - 1) < s) s = 1200.0 / (fd->L - 1);
    if (fd->H > 0 && 800.0 / fd->H < s) s = 800.0 / fd->H;
    return s < 0.5 ? 0.5 : s;
}

static void panel_init(panel *p, const film_data *fd, double oy)
{
    p->fd = fd;
    p->ox = 0.0;
    p->oy = oy;
    p->scale = scale_for(fd);
    p->width = 2.0 * MARGIN + p->scale * (fd->L > 1 ? fd->L - 1 : 1);
    /* one spacing of head room above row H: a peeled or curled film rises */
    p->height = CAPTION + p->scale * (fd->H + 1) + BAND + MARGIN;
}

static double panel_x(const panel *p, double x) { return p->ox + MARGIN + p->scale * x; }
static double panel_y(const panel *p, double y)
{
    return p->oy + CAPTION + p->scale * (p->fd->H + 1 - y);
}

/* Linear between grey (170,170,170) at 0 and red (215,25,28) at +full or blue (43,131,186) at
 * -full; rounding by +0.5 and truncation so every platform gives the same integers. */
void svg_strain_colour(double e, int *r, int *g, int *b)
{
    double t = e / SVG_STRAIN_FULL;
    const double grey = 170.0;
    double tr, tg, tb;
    if (t != t) t = 0.0;
    if (t > 1.0) t = 1.0;
    if (t < -1.0) t = -1.0;
    if (t >= 0.0) { tr = 215.0; tg = 25.0; tb = 28.0; }
    else { tr = 43.0; tg = 131.0; tb = 186.0; t = -t; }
    *r = (int)(grey + (tr - grey) * t + 0.5);
    *g = (int)(grey + (tg - grey) * t + 0.5);
    *b = (int)(grey + (tb - grey) * t + 0.5);
}

void svg_escape(FILE *f, const char *s)
{
    const unsigned char *p = (const unsigned char *)s;
    while (p && *p) {
        const unsigned char c = *p;
        if (c >= 0x80) { /* XML must be valid UTF-8: any other byte becomes U+FFFD */
            const int n = utf8_length(p);
            if (n) fwrite(p, 1, (size_t)n, f);
            else fputs("&#xFFFD;", f);
            p += n ? n : 1;
            continue;
        }
        if (c == '<') fputs("&lt;", f);
        else if (c == '>') fputs("&gt;", f);
        else if (c == '&') fputs("&amp;", f);
        else if (c == '"') fputs("&quot;", f);
        else if (c < 0x20 && c != '\t' && c != '\n') fputs("&#xFFFD;", f); /* not XML chars */
        else fputc(c, f);
        p++;
    }
}

static void line(FILE *f, const char *cls, double x1, double y1, double x2, double y2)
{
    fprintf(f, "<line class=\"%s\" x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"/>\n", cls, x1, y1,
            x2, y2);
}

static void draw_springs(FILE *f, const panel *p)
{
    const film_data *fd = p->fd;
    const double w = p->scale / 6.0 < 0.5 ? 0.5 : p->scale / 6.0;
    int k;
    fprintf(f, "<g stroke-width=\"%.2f\" stroke-linecap=\"round\">\n", w);
    for (k = 0; k < fd->springs; k++) {
        const film_spring *s = &fd->sp[k];
        int r, g, b;
        if (s->broken) continue;
        svg_strain_colour(s->strain, &r, &g, &b);
        fprintf(f, "<line class=\"spring\" x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" "
                   "stroke=\"rgb(%d,%d,%d)\"/>\n",
                panel_x(p, fd->x[s->a]), panel_y(p, fd->y[s->a]), panel_x(p, fd->x[s->b]),
                panel_y(p, fd->y[s->b]), r, g, b);
    }
    fprintf(f, "</g>\n");
}

/* A tick across the broken spring at the midpoint of its two nodes, 0.6 spacings long. */
static void draw_broken(FILE *f, const panel *p)
{
    const film_data *fd = p->fd;
    int k;
    fprintf(f, "<g stroke=\"black\" stroke-width=\"%.2f\">\n", p->scale / 8.0 < 0.5 ? 0.5 : p->scale / 8.0);
    for (k = 0; k < fd->springs; k++) {
        const film_spring *s = &fd->sp[k];
        const double mx = 0.5 * (fd->x[s->a] + fd->x[s->b]), my = 0.5 * (fd->y[s->a] + fd->y[s->b]);
        if (!s->broken) continue;
        if (s->kind == CF_SPRING_HORIZONTAL)
            line(f, "broken", panel_x(p, mx), panel_y(p, my - 0.3), panel_x(p, mx), panel_y(p, my + 0.3));
        else
            line(f, "broken", panel_x(p, mx - 0.3), panel_y(p, my), panel_x(p, mx + 0.3), panel_y(p, my));
    }
    fprintf(f, "</g>\n");
}

/* Slip is small (hundredths of a spacing): each line is drawn `*magnify` times its length, a
 * power of ten chosen so the largest is 0.05..0.5 spacings long. Returns the largest |x - i|. */
static double draw_slip(FILE *f, const panel *p, double *magnify)
{
    const film_data *fd = p->fd;
    const double y = panel_y(p, 0.0) + 0.5 * BAND;
    double most = 0.0, m = 1.0;
    int n;
    for (n = 0; n < fd->L; n++) {
        const double dx = fd->x[n] - (double)n;
        if (fabs(dx) > most) most = fabs(dx);
    }
    while (most > 0.0 && most * m * 10.0 <= 0.5 && m < 1e6) m *= 10.0;
    *magnify = m;
    fprintf(f, "<g stroke=\"#1a9641\" stroke-width=\"3\" stroke-linecap=\"round\">\n");
    for (n = 0; n < fd->L; n++) {
        const double dx = fd->x[n] - (double)n;
        if (dx == 0.0 && fd->y[n] == 0.0) continue;
        line(f, "slip", panel_x(p, (double)n), y, panel_x(p, (double)n + m * dx), y);
    }
    fprintf(f, "</g>\n");
    return most;
}

/* 1 when a substrate node of fd has left its rest position (i, 0): there is slip to draw. */
static int has_slip(const film_data *fd)
{
    int n;
    for (n = 0; n < fd->L; n++)
        if (fd->x[n] != (double)n || fd->y[n] != 0.0) return 1;
    return 0;
}

static void draw_nodes(FILE *f, const panel *p)
{
    const film_data *fd = p->fd;
    int n;
    if (p->scale < 4.0) return; /* dots would hide the springs */
    fprintf(f, "<g fill=\"#333\">\n");
    for (n = fd->L; n < fd->nodes; n++)
        fprintf(f, "<circle class=\"node\" cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\"/>\n",
                panel_x(p, fd->x[n]), panel_y(p, fd->y[n]), p->scale / 7.5);
    fprintf(f, "</g>\n");
}

static void draw_panel(FILE *f, const panel *p)
{
    const film_data *fd = p->fd;
    double slip, magnify;
    fprintf(f, "<g class=\"film\">\n");
    fprintf(f, "<rect class=\"substrate\" x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.1f\" "
               "fill=\"#c8a070\"/>\n", p->ox, panel_y(p, 0.0), p->width, BAND);
    draw_springs(f, p);
    draw_broken(f, p);
    slip = draw_slip(f, p, &magnify);
    draw_nodes(f, p);
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"12\">", p->ox + MARGIN, p->oy + 14.0);
    svg_escape(f, fd->label);
    fprintf(f, "</text>\n<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\" fill=\"#555\">timestep %d, "
               "%d broken springs", p->ox + MARGIN, p->oy + 26.0, fd->step, fd->breaks);
    if (slip > 0.0 && magnify > 1.0)
        fprintf(f, ", largest substrate slip %.3g spacings (green, drawn %g times longer)", slip,
                magnify);
    else if (slip > 0.0)
        fprintf(f, ", largest substrate slip %.3g spacings (green)", slip);
    fprintf(f, "</text>\n</g>\n");
}

/* The strain scale as a gradient bar with its end values, and the marks' meanings; the slip
 * mark's only when some panel shows slip. */
static void draw_legend(FILE *f, double oy, int slip)
{
    const double x0 = MARGIN, bar = 160.0;
    int i;
    fprintf(f, "<g class=\"legend\" font-size=\"10\">\n<defs><linearGradient id=\"strain\">\n");
    for (i = 0; i <= 4; i++) {
        int r, g, b;
        svg_strain_colour(SVG_STRAIN_FULL * (i - 2) / 2.0, &r, &g, &b);
        fprintf(f, "<stop offset=\"%d%%\" stop-color=\"rgb(%d,%d,%d)\"/>\n", 25 * i, r, g, b);
    }
    fprintf(f, "</linearGradient></defs>\n");
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">spring strain (length - natural) / natural</text>\n",
            x0, oy + 12.0);
    fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"10\" fill=\"url(#strain)\"/>\n",
            x0, oy + 18.0, bar);
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">&lt;= -%g</text>\n", x0, oy + 42.0, SVG_STRAIN_FULL);
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">0</text>\n", x0 + bar / 2.0, oy + 42.0);
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">&gt;= +%g</text>\n", x0 + bar,
            oy + 42.0, SVG_STRAIN_FULL);
    fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\" "
               "stroke-width=\"1.5\"/>\n", x0 + bar + 30.0, oy + 17.0, x0 + bar + 30.0, oy + 29.0);
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">broken spring</text>\n", x0 + bar + 36.0, oy + 27.0);
    fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"20\" height=\"10\" fill=\"#c8a070\"/>\n",
            x0 + bar + 120.0, oy + 18.0);
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">substrate (row 0)</text>\n", x0 + bar + 145.0, oy + 27.0);
    if (slip) {
        fprintf(f, "<line class=\"legend-slip\" x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
                   "stroke=\"#1a9641\" stroke-width=\"2\"/>\n", x0 + bar + 250.0, oy + 23.0,
                x0 + bar + 270.0, oy + 23.0);
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">substrate slip</text>\n", x0 + bar + 276.0,
                oy + 27.0);
    }
    fprintf(f, "</g>\n");
}

int svg_write_strip(FILE *f, const film_data *films, int count, const char *title)
{
    double width = MIN_WIDTH, height = 0.0;
    panel p;
    int i, slip = 0;
    for (i = 0; i < count; i++) {
        panel_init(&p, &films[i], height);
        if (p.width > width) width = p.width;
        height += p.height;
        slip |= has_slip(&films[i]);
    }
    height += LEGEND;
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
               "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\">\n<title>",
            width, height, width, height);
    svg_escape(f, title);
    fprintf(f, "</title>\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
    for (height = 0.0, i = 0; i < count; i++) {
        panel_init(&p, &films[i], height);
        draw_panel(f, &p);
        height += p.height;
    }
    draw_legend(f, height, slip);
    fprintf(f, "</svg>\n");
    return ferror(f) ? -1 : 0;
}

int svg_write_film(FILE *f, const film_data *fd, const char *title)
{
    return svg_write_strip(f, fd, 1, title);
}

int svg_write_state(FILE *f, const cf_sim *sim, const char *title)
{
    film_data fd;
    int rc;
    if (film_from_sim(&fd, sim, title)) return -1;
    rc = svg_write_film(f, &fd, title);
    film_free(&fd);
    return rc;
}
