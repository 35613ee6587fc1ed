/* ledger_figures.c - the figures of make paper drawn from a ledger_data: the phase diagram
 * (Fig. 2: S2 against t_d, crack, peel and both, the boundary as a line), slip and no slip side
 * by side; and Fig. 4, t_p and t_c against S2 at t_d = 1 and 80 with the fitted quadratics.
 * Plain SVG through stdio; the axes are the grid's own values (a column per t_d, a row per S2),
 * so the dense S2 = 0.04..0.07 rows of the slip table stay readable beside 0.1..0.5. */
#include "ledger.h"

#include "svg.h"

#define CELL_W 26
#define CELL_H 18
#define MARGIN_L 60
#define MARGIN_T 70
#define PANEL_GAP 70
#define PANEL_MIN_W 240 /* a panel of few t_d still holds its title */
#define FIG_MIN_W 900   /* the caption and the legend */

static const char *cell_colour(unsigned o)
{
    return o == PAPER_PEEL ? "#3b6fd1" : o == PAPER_CRACK ? "#d13b3b" : o == PAPER_BOTH ? "#8e44ad"
         : o == PHASE_NONE ? "#999999" : "#ffffff";
}

static int row_of(const phase_grid *g, double S2)
{
    int r;
    for (r = 0; r < g->nS2; r++)
        if (g->S2[r] == S2) return r;
    return 0;
}

static void phase_panel(FILE *f, const phase_grid *g, int slip, int x0, const char *title)
{
    const int h = g->nS2 * CELL_H, y0 = MARGIN_T;
    int r, c, open = 0;
    fprintf(f, "<text x=\"%d\" y=\"%d\" font-size=\"14\">", x0, y0 - 12);
    svg_escape(f, title);
    fputs("</text>\n", f);
    for (r = 0; r < g->nS2; r++) {
        const int y = y0 + h - (r + 1) * CELL_H;
        fprintf(f, "<text x=\"%d\" y=\"%d\" font-size=\"10\" text-anchor=\"end\">%g</text>\n",
                x0 - 4, y + CELL_H - 5, g->S2[r]);
        for (c = 0; c < g->ntd; c++)
            fprintf(f, "<rect class=\"cell\" x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" "
                    "fill=\"%s\" stroke=\"#dddddd\"/>\n", x0 + c * CELL_W, y, CELL_W, CELL_H,
                    cell_colour(g->cell[slip][r][c]));
    }
    for (c = 0; c < g->ntd; c++)
        fprintf(f, "<text x=\"%d\" y=\"%d\" font-size=\"10\" text-anchor=\"middle\">%d</text>\n",
                x0 + c * CELL_W + CELL_W / 2, y0 + h + 14, g->td[c]);
    fprintf(f, "<text x=\"%d\" y=\"%d\" font-size=\"12\" text-anchor=\"middle\">t_d</text>\n",
            x0 + g->ntd * CELL_W / 2, y0 + h + 30);
    fprintf(f, "<text x=\"%d\" y=\"%d\" font-size=\"12\" text-anchor=\"middle\" "
            "transform=\"rotate(-90 %d %d)\">S2</text>\n", x0 - 44, y0 + h / 2, x0 - 44, y0 + h / 2);
    /* the boundary: in each column with one, midway between the rows of its peel and crack;
     * the line breaks where a column has none */
    for (c = 0; c < g->ntd; c++) {
        phase_walk w;
        phase_walk_column(g, slip, c, &w);
        if (w.steps != 1 || w.reversals) {
            if (open) fputs("\"/>\n", f);
            open = 0;
            continue;
        }
        {
            const double mid = (row_of(g, w.low) + row_of(g, w.high) + 1) / 2.0;
            const double y = y0 + h - mid * CELL_H, x = x0 + c * CELL_W + CELL_W / 2.0;
            if (!open) fputs("<polyline class=\"boundary\" fill=\"none\" stroke=\"black\" "
                             "stroke-width=\"3\" points=\"", f);
            fprintf(f, "%.1f,%.1f ", x, y);
            open = 1;
        }
    }
    if (open) fputs("\"/>\n", f);
}

int ledger_write_phase_svg(FILE *f, const ledger_data *d)
{
    const phase_grid *g = &d->phase;
    const int pw = g->ntd * CELL_W < PANEL_MIN_W ? PANEL_MIN_W : g->ntd * CELL_W;
    const int w = 2 * (MARGIN_L + pw) + PANEL_GAP < FIG_MIN_W ? FIG_MIN_W : 2 * (MARGIN_L + pw) + PANEL_GAP;
    const int h = MARGIN_T + g->nS2 * CELL_H + 80;
    static const struct { unsigned o; const char *name; } legend[] = {
        {PAPER_PEEL, "peel first (phase I)"}, {PAPER_CRACK, "crack first (phase II)"},
        {PAPER_BOTH, "both in one timestep"}, {PHASE_NONE, "neither / failed"},
        {PHASE_MISSING, "not run"}};
    size_t i;
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
            "width=\"%d\" height=\"%d\" font-family=\"sans-serif\">\n<title>phase diagram</title>\n"
            "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n", w, h);
    fputs("<text x=\"10\" y=\"20\" font-size=\"15\">Phase diagram, L = 20, H = 8, S1 = 0.1: "
          "outcome at the first completion</text>\n<text x=\"10\" y=\"38\" font-size=\"12\">"
          "black line: the boundary (peel below, crack above); preset ", f);
    svg_escape(f, d->preset);
    fputs("</text>\n", f);
    phase_panel(f, g, 0, MARGIN_L, "slip (vth = 1e-4)");
    phase_panel(f, g, 1, 2 * MARGIN_L + pw + PANEL_GAP, "no slip (vth = inf)");
    for (i = 0; i < sizeof legend / sizeof legend[0]; i++) {
        const int x = 10 + (int)i * 170, y = h - 18;
        fprintf(f, "<rect x=\"%d\" y=\"%d\" width=\"14\" height=\"12\" fill=\"%s\" "
                "stroke=\"#999999\"/><text x=\"%d\" y=\"%d\" font-size=\"11\">%s</text>\n", x,
                y - 10, cell_colour(legend[i].o), x + 18, y, legend[i].name);
    }
    fputs("</svg>\n", f);
    return ferror(f) ? -1 : 0;
}

/* ---- Fig. 4 ---- */

#define PLOT_W 560
#define PLOT_H 340
#define PX0 70
#define PY0 50

typedef struct plot_axes {
    double xmin, xmax, ymax;
} plot_axes;

static double px(const plot_axes *a, double x) { return PX0 + (x - a->xmin) / (a->xmax - a->xmin) * PLOT_W; }
static double py(const plot_axes *a, double y) { return PY0 + PLOT_H - y / a->ymax * PLOT_H; }

int ledger_write_peeltime_svg(FILE *f, const ledger_data *d)
{
    static const char *const colour[PAPER_TP_TDS] = {"#3b6fd1", "#e07b00"};
    plot_axes a = {0, 0.2, 10};
    int k, i, t, first = 1;
    for (k = 0; k < PAPER_TP_TDS; k++)
        for (i = 0; i < d->tp_n[k]; i++) {
            const ledger_point *p = &d->tp[k][i];
            if (first || p->S2 < a.xmin) a.xmin = p->S2;
            if (first || p->S2 > a.xmax) a.xmax = p->S2;
            if (p->t_peel > a.ymax) a.ymax = p->t_peel;
            if (p->t_crack > a.ymax) a.ymax = p->t_crack;
            first = 0;
        }
    if (!(a.xmax > a.xmin)) a.xmax = a.xmin + 1;
    a.ymax *= 1.1;
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
            "width=\"%d\" height=\"%d\" font-family=\"sans-serif\">\n<title>peeling time</title>\n"
            "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n", PX0 + PLOT_W + 40,
            PY0 + PLOT_H + 90);
    fputs("<text x=\"10\" y=\"18\" font-size=\"15\">t_p (dots, fitted lines) and t_c (squares) "
          "against S2</text>\n<text x=\"10\" y=\"34\" font-size=\"12\">L = 20, H = 8, S1 = 0.1; "
          "preset ", f);
    svg_escape(f, d->preset);
    fputs("</text>\n", f);
    fprintf(f, "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"none\" stroke=\"black\"/>\n",
            PX0, PY0, PLOT_W, PLOT_H);
    for (t = 0; t <= 4; t++) {
        const double xv = a.xmin + (a.xmax - a.xmin) * t / 4, yv = a.ymax * t / 4;
        fprintf(f, "<text x=\"%.1f\" y=\"%d\" font-size=\"10\" text-anchor=\"middle\">%.3g</text>\n",
                px(&a, xv), PY0 + PLOT_H + 14, xv);
        fprintf(f, "<text x=\"%d\" y=\"%.1f\" font-size=\"10\" text-anchor=\"end\">%.0f</text>\n",
                PX0 - 4, py(&a, yv) + 3, yv);
    }
    fprintf(f, "<text x=\"%d\" y=\"%d\" font-size=\"12\" text-anchor=\"middle\">S2</text>\n",
            PX0 + PLOT_W / 2, PY0 + PLOT_H + 32);
    fprintf(f, "<text x=\"16\" y=\"%d\" font-size=\"12\" transform=\"rotate(-90 16 %d)\" "
            "text-anchor=\"middle\">timesteps</text>\n", PY0 + PLOT_H / 2, PY0 + PLOT_H / 2);
    for (k = 0; k < PAPER_TP_TDS; k++) {
        const paper_fit *q = &d->fit[k];
        double lo = 0, hi = 0;
        int n = 0;
        for (i = 0; i < d->tp_n[k]; i++) {
            const ledger_point *p = &d->tp[k][i];
            if (p->outcome == PAPER_PEEL || p->outcome == PAPER_BOTH) {
                fprintf(f, "<circle class=\"tp\" cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"%s\"/>\n",
                        px(&a, p->S2), py(&a, p->t_peel), colour[k]);
                if (!n++) lo = p->S2;
                hi = p->S2;
            }
            if (p->outcome == PAPER_CRACK || p->outcome == PAPER_BOTH)
                fprintf(f, "<rect class=\"tc\" x=\"%.1f\" y=\"%.1f\" width=\"7\" height=\"7\" "
                        "fill=\"none\" stroke=\"%s\"/>\n", px(&a, p->S2) - 3.5,
                        py(&a, p->t_crack) - 3.5, colour[k]);
        }
        if (q->ok) {
            fprintf(f, "<polyline class=\"fit\" fill=\"none\" stroke=\"%s\" stroke-width=\"2\" "
                    "points=\"", colour[k]);
            for (t = 0; t <= 40; t++) {
                const double x = lo + (hi - lo) * t / 40;
                fprintf(f, "%.1f,%.1f ", px(&a, x), py(&a, q->coef[0] + q->coef[1] * x + q->coef[2] * x * x));
            }
            fputs("\"/>\n", f);
        }
        fprintf(f, "<circle cx=\"%d\" cy=\"%d\" r=\"4\" fill=\"%s\"/><text x=\"%d\" y=\"%d\" "
                "font-size=\"11\">t_d = %d", PX0 + 10, PY0 + PLOT_H + 50 + 18 * k, colour[k],
                PX0 + 20, PY0 + PLOT_H + 54 + 18 * k, paper_tp_td[k]);
        if (q->ok) fprintf(f, ": t_p = %.4g %+.4g S2 %+.4g S2^2, R^2 = %.3f", q->coef[0],
                           q->coef[1], q->coef[2], q->r2);
        fputs("</text>\n", f);
    }
    fputs("</svg>\n", f);
    return ferror(f) ? -1 : 0;
}
