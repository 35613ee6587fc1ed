/* figure_phase.c - phase.svg (figure_phase.h). */
#include "figure_phase.h"

#include "svg.h"

#define CELL_W 14.0
#define CELL_H 18.0
#define LEFT 170.0  /* the row labels */
#define TOP 40.0
#define WIDTH 520.0 /* at least the legend's */

typedef struct outcome_class {
    char letter, css;          /* the letter of phase.txt, the class suffix */
    const char *fill, *label;
} outcome_class;

static const outcome_class classes[] = {
    {'c', 'c', "#d62728", "crack"}, {'p', 'p', "#1f77b4", "peel"},
    {'b', 'b', "#9467bd", "both"},  {'n', 'n', "#dddddd", "none"},
    {'E', 'E', "#000000", "failed or missing"}, {'?', 'q', "#000000", NULL},
};
#define CLASS_COUNT ((int)(sizeof classes / sizeof classes[0]))

static const outcome_class *class_of(char letter)
{
    int i;
    for (i = 0; i < CLASS_COUNT - 1 && classes[i].letter != letter; i++) continue;
    return &classes[i];
}

/* One swatch per class with a label, in a row from x = 4 (the missing cells share the
 * failed ones' black). */
static void legend(FILE *f, double y)
{
    int i;
    fprintf(f, "<g class=\"legend\">\n");
    for (i = 0; i < CLASS_COUNT; i++) {
        const double x = 4.0 + 100.0 * i;
        if (!classes[i].label) continue;
        fprintf(f, "<rect class=\"legend-%c\" x=\"%.1f\" y=\"%.1f\" width=\"12\" height=\"12\" "
                   "fill=\"%s\" stroke=\"#999\"/>\n<text x=\"%.1f\" y=\"%.1f\">%s</text>\n",
                classes[i].css, x, y, classes[i].fill, x + 16.0, y + 10.0, classes[i].label);
    }
    fprintf(f, "</g>\n");
}

int figure_phase_write(FILE *f, const phase_table *t)
{
    char label[4096];
    const double width = LEFT + CELL_W * (double)t->cols + 20.0;
    const double bottom = TOP + CELL_H * (double)t->rows;
    long r, c;
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
               "width=\"%.0f\" height=\"%.0f\" font-family=\"sans-serif\" font-size=\"10\">\n",
            width > WIDTH ? width : WIDTH, bottom + 84.0);
    fprintf(f, "<title>phase table of ");
    svg_escape(f, t->title);
    fprintf(f, "</title>\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
               "<text x=\"4\" y=\"14\" font-size=\"12\">");
    svg_escape(f, t->title);
    fprintf(f, "</text>\n");
    for (r = 0; r < t->rows; r++) {
        const double y = TOP + CELL_H * (double)r;
        t->row_label(t->ctx, r, label, sizeof label);
        fprintf(f, "<text x=\"4\" y=\"%.1f\">", y + 13.0);
        svg_escape(f, label);
        fprintf(f, "</text>\n");
        for (c = 0; c < t->cols; c++) {
            const outcome_class *k = class_of(t->letters[r * t->cols + c]);
            fprintf(f, "<rect class=\"cell-%c\" x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" "
                       "height=\"%.1f\" fill=\"%s\" stroke=\"white\"/>\n",
                    k->css, LEFT + CELL_W * (double)c, y, CELL_W, CELL_H, k->fill);
        }
    }
    for (c = 0; t->col_key && c < t->cols; c++) {
        const double x = LEFT + CELL_W * (double)c + 4.0;
        t->col_label(t->ctx, c, label, sizeof label);
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" transform=\"rotate(90 %.1f %.1f)\">", x,
                bottom + 4.0, x, bottom + 4.0);
        svg_escape(f, label);
        fprintf(f, "</text>\n");
    }
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">", LEFT, bottom + 50.0);
    svg_escape(f, t->col_key ? t->col_key : "-");
    fprintf(f, " (columns)</text>\n");
    legend(f, bottom + 62.0);
    fprintf(f, "</svg>\n");
    return ferror(f) ? -1 : 0;
}
