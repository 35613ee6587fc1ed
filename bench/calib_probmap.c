/* calib_probmap.c - the probability map of a perturbed slip table: given the results.csv files
 * of several sweeps over the same cells (vth, S2, td) that differ only in small changes of
 * quantities the paper leaves unstated (k, ftol, tie_tol, S2 by one ulp, ...), count in each
 * cell how often the film cracks, peels or completes both, and draw every cell as a stacked bar
 * of those fractions (SVG), with the paper's outcome as a strip under each row when a paper
 * phase file is given. A cell every sample agrees on is a feature of the model; a mixed cell
 * is a knife edge. stdout gets the same map as text: per row the majority letter of each cell
 * and a second line marking the mixed cells, then the tallies against the paper.
 *
 * Cells are keyed by vth (as written), S2 (to 4 decimals, so one-ulp neighbours share a cell)
 * and td; the columns are found by name in each CSV header. The paper file has the format of
 * `clayfilm merge`'s phase.txt: lines `vth=V S2=X | letters |`, one letter per td in order
 * (p peel, c crack, b both; x: crack or both agree, as `clayfilm score` reads the paper).
 * Usage: calib_probmap OUT.svg [--paper PAPER.phase] RESULTS.csv... */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXROWS 16  /* (vth, S2) rows */
#define MAXTD 128   /* td columns */
#define MAXFIELD 64 /* CSV fields per line */
#define NKIND 5     /* crack, peel, both, none, error */

static const char kind_letter[NKIND] = {'c', 'p', 'b', 'n', 'E'};
static const char *const kind_fill[NKIND] = {"#d62728", "#1f77b4", "#9467bd", "#dddddd",
                                             "#000000"};

typedef struct row {
    char vth[32];
    double s2;
    char paper[MAXTD + 1]; /* paper's letters by td column, 0 if none given */
} row;

static row rows[MAXROWS];
static int nrows;
static long td_val[MAXTD];
static int ntd;
static int count[MAXROWS][MAXTD][NKIND];

static int kind_of(const char *status, const char *outcome)
{
    if (strcmp(status, "ok")) return 4;
    if (!strcmp(outcome, "crack")) return 0;
    if (!strcmp(outcome, "peel")) return 1;
    if (!strcmp(outcome, "both")) return 2;
    return 3;
}

static double round4(double x) { return (double)(long)(x * 1e4 + 0.5) / 1e4; }

static int row_index(const char *vth, double s2)
{
    int i;
    s2 = round4(s2);
    for (i = 0; i < nrows; i++)
        if (!strcmp(rows[i].vth, vth) && rows[i].s2 == s2) return i;
    if (nrows == MAXROWS || strlen(vth) >= sizeof rows[0].vth) return -1;
    strcpy(rows[nrows].vth, vth);
    rows[nrows].s2 = s2;
    rows[nrows].paper[0] = '\0';
    return nrows++;
}

static int td_index(long td)
{
    int i;
    for (i = 0; i < ntd; i++)
        if (td_val[i] == td) return i;
    if (ntd == MAXTD) return -1;
    td_val[ntd] = td;
    return ntd++;
}

static int split(char *line, char **f)
{
    int n = 0;
    char *s = line;
    line[strcspn(line, "\r\n")] = '\0';
    while (n < MAXFIELD) {
        f[n++] = s;
        s = strchr(s, ',');
        if (!s) break;
        *s++ = '\0';
    }
    return n;
}

static int read_results(const char *path)
{
    char line[4096];
    char *f[MAXFIELD];
    int n, i, c_vth = -1, c_s2 = -1, c_td = -1, c_status = -1, c_outcome = -1;
    FILE *in = fopen(path, "r");
    if (!in || !fgets(line, sizeof line, in)) {
        fprintf(stderr, "calib_probmap: cannot read %s\n", path);
        if (in) fclose(in);
        return -1;
    }
    n = split(line, f);
    for (i = 0; i < n; i++) {
        if (!strcmp(f[i], "vth")) c_vth = i;
        if (!strcmp(f[i], "S2")) c_s2 = i;
        if (!strcmp(f[i], "td")) c_td = i;
        if (!strcmp(f[i], "status")) c_status = i;
        if (!strcmp(f[i], "outcome")) c_outcome = i;
    }
    if (c_vth < 0 || c_s2 < 0 || c_td < 0 || c_status < 0 || c_outcome < 0) {
        fprintf(stderr, "calib_probmap: %s: header lacks vth, S2, td, status or outcome\n", path);
        fclose(in);
        return -1;
    }
    while (fgets(line, sizeof line, in)) {
        int r, t;
        if (split(line, f) != n) {
            fprintf(stderr, "calib_probmap: %s: a row with %d fields expected\n", path, n);
            fclose(in);
            return -1;
        }
        r = row_index(f[c_vth], strtod(f[c_s2], 0));
        t = td_index(strtol(f[c_td], 0, 10));
        if (r < 0 || t < 0) {
            fprintf(stderr, "calib_probmap: %s: more than %d rows or %d td\n", path, MAXROWS,
                    MAXTD);
            fclose(in);
            return -1;
        }
        count[r][t][kind_of(f[c_status], f[c_outcome])]++;
    }
    fclose(in);
    return 0;
}

/* td columns and rows in ascending order (counts move with them). */
static void sort_cells(void)
{
    int i, j, k, r;
    for (i = 0; i < ntd; i++)
        for (j = i + 1; j < ntd; j++)
            if (td_val[j] < td_val[i]) {
                long t = td_val[i];
                td_val[i] = td_val[j];
                td_val[j] = t;
                for (r = 0; r < nrows; r++)
                    for (k = 0; k < NKIND; k++) {
                        int c = count[r][i][k];
                        count[r][i][k] = count[r][j][k];
                        count[r][j][k] = c;
                    }
            }
    /* rows: vth in order of first appearance, S2 ascending within it (stable insertion) */
    for (i = 1; i < nrows; i++)
        for (j = i; j > 0 && !strcmp(rows[j].vth, rows[j - 1].vth) &&
                    rows[j].s2 < rows[j - 1].s2;
             j--) {
            row tr = rows[j];
            int tc[MAXTD][NKIND];
            rows[j] = rows[j - 1];
            rows[j - 1] = tr;
            memcpy(tc, count[j], sizeof tc);
            memcpy(count[j], count[j - 1], sizeof tc);
            memcpy(count[j - 1], tc, sizeof tc);
        }
}

static int read_paper(const char *path)
{
    char line[1024];
    FILE *in = fopen(path, "r");
    if (!in) {
        fprintf(stderr, "calib_probmap: cannot read %s\n", path);
        return -1;
    }
    while (fgets(line, sizeof line, in)) {
        char vth[32], *bar, *end;
        double s2;
        int r;
        if (line[0] == '#' || sscanf(line, "vth=%31s S2=%lf", vth, &s2) != 2) continue;
        bar = strchr(line, '|');
        end = bar ? strchr(bar + 1, '|') : 0;
        if (!end) continue;
        for (r = 0; r < nrows; r++)
            if (!strcmp(rows[r].vth, vth) && rows[r].s2 == round4(s2)) break;
        if (r == nrows) continue;
        bar++;
        while (*bar == ' ') bar++;
        if (end - bar > MAXTD) end = bar + MAXTD;
        memcpy(rows[r].paper, bar, (size_t)(end - bar));
        rows[r].paper[end - bar] = '\0';
        end = rows[r].paper + strlen(rows[r].paper);
        while (end > rows[r].paper && end[-1] == ' ') *--end = '\0';
    }
    fclose(in);
    return 0;
}

/* The paper's letter for td column t: the phase file's letters run over td = 1, 2, ... */
static char paper_at(int r, int t)
{
    const long td = td_val[t];
    if (!rows[r].paper[0] || td < 1 || td > (long)strlen(rows[r].paper)) return 0;
    return rows[r].paper[td - 1];
}

/* Does the paper's letter p accept outcome kind k? */
static int paper_accepts(char p, int k)
{
    return p == kind_letter[k] || (p == 'x' && (k == 0 || k == 2));
}

static int majority(int r, int t, int *total)
{
    int k, best = 0;
    *total = 0;
    for (k = 0; k < NKIND; k++) {
        *total += count[r][t][k];
        if (count[r][t][k] > count[r][t][best]) best = k;
    }
    return best;
}

static void write_svg(FILE *o)
{
    const double cw = 10.0, ch = 36.0, gap = 14.0, left = 120.0, top = 40.0;
    const double width = left + cw * ntd + 20.0, height = top + (ch + gap) * nrows + 70.0;
    int r, t, k;
    fprintf(o,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
            "width=\"%.0f\" height=\"%.0f\" font-family=\"sans-serif\" font-size=\"10\">\n",
            width > 640.0 ? width : 640.0, height);
    fprintf(o, "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
    {
        int most = 0, total;
        for (r = 0; r < nrows; r++)
            for (t = 0; t < ntd; t++) {
                majority(r, t, &total);
                if (total > most) most = total;
            }
        fprintf(o, "<text x=\"4\" y=\"16\" font-size=\"12\">share of crack (red), both "
                   "(purple), peel (blue) in each cell over %d perturbed tables; strip under a "
                   "row: the paper</text>\n",
                most);
    }
    for (r = 0; r < nrows; r++) {
        const double y = top + (ch + gap) * r;
        fprintf(o, "<text x=\"4\" y=\"%.1f\">%s S2=%.4g</text>\n", y + ch / 2 + 4,
                strcmp(rows[r].vth, "inf") ? "slip" : "no slip", rows[r].s2);
        for (t = 0; t < ntd; t++) {
            const double x = left + cw * t;
            double y0 = y;
            int total;
            const char p = paper_at(r, t);
            majority(r, t, &total);
            if (total == 0) continue;
            /* crack on top, then both, peel, none, error */
            {
                static const int order[NKIND] = {0, 2, 1, 3, 4};
                for (k = 0; k < NKIND; k++) {
                    const int c = count[r][t][order[k]];
                    const double hgt = ch * c / total;
                    if (!c) continue;
                    fprintf(o,
                            "<rect x=\"%.1f\" y=\"%.2f\" width=\"%.1f\" height=\"%.2f\" "
                            "fill=\"%s\"/>\n",
                            x, y0, cw - 1.0, hgt, kind_fill[order[k]]);
                    y0 += hgt;
                }
            }
            if (p) { /* x (crack or both): half red, half purple */
                const char *fill = p == 'c' || p == 'x' ? kind_fill[0] : p == 'p' ? kind_fill[1]
                                 : p == 'b' ? kind_fill[2] : "#ffffff";
                fprintf(o,
                        "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"5\" fill=\"%s\"/>\n",
                        x, y + ch + 2.0, cw - 1.0, fill);
                if (p == 'x')
                    fprintf(o,
                            "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"5\" "
                            "fill=\"%s\"/>\n",
                            x + (cw - 1.0) / 2, y + ch + 2.0, (cw - 1.0) / 2, kind_fill[2]);
            }
        }
    }
    for (t = 0; t < ntd; t++)
        if (td_val[t] == 1 || td_val[t] % 10 == 0)
            fprintf(o, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%ld</text>\n",
                    left + cw * t + cw / 2, top + (ch + gap) * nrows + 6.0, td_val[t]);
    fprintf(o, "<text x=\"%.1f\" y=\"%.1f\">t_d (columns)</text>\n</svg>\n", left,
            top + (ch + gap) * nrows + 24.0);
}

int main(int argc, char **argv)
{
    const char *paper = 0;
    int i, r, t, robust_agree = 0, robust_differ = 0, mixed = 0, mixed_with_paper = 0, cells = 0;
    char tmp[1024];
    FILE *o;
    if (argc < 3) {
        fprintf(stderr, "usage: calib_probmap OUT.svg [--paper PAPER.phase] RESULTS.csv...\n");
        return 2;
    }
    for (i = 2; i < argc; i++) {
        if (!strcmp(argv[i], "--paper") && i + 1 < argc) {
            paper = argv[++i];
            continue;
        }
        if (read_results(argv[i])) return 2;
    }
    sort_cells();
    if (paper && read_paper(paper)) return 2;
    for (r = 0; r < nrows; r++) {
        char maj[MAXTD + 1], mask[MAXTD + 1];
        for (t = 0; t < ntd; t++) {
            int total, k;
            const int m = majority(r, t, &total);
            const char p = paper_at(r, t);
            const int unanimous = total > 0 && count[r][t][m] == total;
            maj[t] = total ? kind_letter[m] : '?';
            mask[t] = unanimous ? ' ' : '^';
            if (!total) continue;
            cells++;
            if (!unanimous) mixed++;
            if (!p) continue;
            if (unanimous && paper_accepts(p, m)) robust_agree++;
            else if (unanimous) robust_differ++;
            else
                for (k = 0; k < NKIND; k++)
                    if (paper_accepts(p, k) && count[r][t][k] > 0) {
                        mixed_with_paper++;
                        break;
                    }
        }
        maj[ntd] = mask[ntd] = '\0';
        printf("vth=%s S2=%.4g | %s |\n%*s | %s |\n", rows[r].vth, rows[r].s2, maj,
               (int)(strlen(rows[r].vth) + 12), "", mask);
    }
    printf("cells %d, unanimous %d, mixed %d", cells, cells - mixed, mixed);
    if (paper)
        printf("; unanimous and the paper's %d, unanimous and not the paper's %d, mixed with "
               "the paper's among the outcomes %d",
               robust_agree, robust_differ, mixed_with_paper);
    printf("\n");
    if (snprintf(tmp, sizeof tmp, "%s.tmp", argv[1]) >= (int)sizeof tmp) return 2;
    o = fopen(tmp, "w");
    if (!o) {
        fprintf(stderr, "calib_probmap: cannot write %s\n", tmp);
        return 2;
    }
    write_svg(o);
    if (fclose(o) || rename(tmp, argv[1])) {
        fprintf(stderr, "calib_probmap: cannot write %s\n", argv[1]);
        return 2;
    }
    return 0;
}
