/* ledger_write.c - the ledger (one row per claim of paper_claims[]: the paper's statement, our
 * measured figure, the verdict from the claim's rule, the command that made it) as markdown and
 * CSV; the tables behind it (the fits with their uncertainty, the phase diagram's boundary, the
 * points of Fig. 4, the counts, the solver check, the slip table as clayfilm score prints it);
 * and the expansion of docs/reproduction.md's template. */
#define _POSIX_C_SOURCE 200809L
#include "ledger.h"

#include <errno.h>
#include <string.h>

#define MEASURED_MAX 1024

/* The command that made a claim's numbers: make paper with the preset, then the runs' files. */
static void claim_command(const ledger_data *d, const paper_claim *c, char *out, size_t n)
{
    snprintf(out, n, "make %s PRESET=%s (paper/%s)", d->quick ? "paper-quick" : "paper",
             d->preset, c->files);
}

static void counts(const ledger_data *d, int tally[3])
{
    char measured[MEASURED_MAX];
    int i;
    tally[0] = tally[1] = tally[2] = 0;
    for (i = 0; i < paper_claim_count; i++)
        tally[paper_claims[i].verdict(&d->m, measured, (int)sizeof measured)]++;
}

/* Markdown table cell: '|' would end the cell. */
void ledger_md_cell(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (*s == '|') fputs("\\|", f);
        else fputc(*s, f);
    }
}

int ledger_write_md(FILE *f, const ledger_data *d)
{
    char measured[MEASURED_MAX], cmd[LEDGER_PATH + 256];
    int i, tally[3];
    counts(d, tally);
    fprintf(f, "### Ledger: preset `%s`%s\n\n", d->preset, d->quick ? " (quick grids)" : "");
    fprintf(f, "%d claims: %d reproduced, %d partly, %d not reproduced. Each verdict is computed "
            "by the claim's rule (src/cli/paper.c) from the measured figure beside it.\n\n",
            paper_claim_count, tally[PAPER_REPRODUCED], tally[PAPER_PARTLY],
            tally[PAPER_NOT_REPRODUCED]);
    fprintf(f, "| claim | where | the paper says | we measure | verdict | rule | command |\n");
    fprintf(f, "|---|---|---|---|---|---|---|\n");
    for (i = 0; i < paper_claim_count; i++) {
        const paper_claim *c = &paper_claims[i];
        const paper_verdict v = c->verdict(&d->m, measured, (int)sizeof measured);
        claim_command(d, c, cmd, sizeof cmd);
        fprintf(f, "| `%s` | %s | ", c->id, c->figure);
        ledger_md_cell(f, c->says);
        fputs(" | ", f);
        ledger_md_cell(f, measured);
        fprintf(f, " | **%s** | ", paper_verdict_name(v));
        ledger_md_cell(f, c->rule);
        fputs(" | `", f);
        ledger_md_cell(f, cmd);
        fputs("` |\n", f);
    }
    return ferror(f) ? -1 : 0;
}

void ledger_csv_field(FILE *f, const char *s, int last)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"') fputc('"', f);
        fputc(*s, f);
    }
    fputs(last ? "\"\n" : "\",", f);
}

int ledger_write_csv(FILE *f, const ledger_data *d)
{
    char measured[MEASURED_MAX], cmd[LEDGER_PATH + 256];
    int i;
    fprintf(f, "%s\n", LEDGER_CSV_HEADER);
    for (i = 0; i < paper_claim_count; i++) {
        const paper_claim *c = &paper_claims[i];
        const paper_verdict v = c->verdict(&d->m, measured, (int)sizeof measured);
        claim_command(d, c, cmd, sizeof cmd);
        ledger_csv_field(f, d->preset, 0);
        ledger_csv_field(f, c->id, 0);
        ledger_csv_field(f, c->figure, 0);
        ledger_csv_field(f, paper_verdict_name(v), 0);
        ledger_csv_field(f, measured, 0);
        ledger_csv_field(f, c->says, 0);
        ledger_csv_field(f, c->rule, 0);
        ledger_csv_field(f, cmd, 1);
    }
    return ferror(f) ? -1 : 0;
}

static char phase_letter(unsigned o)
{
    return o == PAPER_PEEL ? 'p' : o == PAPER_CRACK ? 'c' : o == PAPER_BOTH ? 'b'
         : o == PHASE_NONE ? 'n' : '.';
}

static void tables_phase(FILE *f, const ledger_data *d)
{
    static const char *const slip_name[PHASE_SLIPS] = {"slip (vth = 1e-4)", "no slip (vth = inf)"};
    const phase_grid *g = &d->phase;
    int s, r, c;
    fprintf(f, "#### Phase diagram (Fig. 2): outcome at the first completion\n\n"
            "p peel (phase I), c crack (phase II), b both in the same timestep, n neither or a "
            "failed run, . not run. Boundary: for each t_d, midway between the S2 of the one "
            "step from peel to crack in increasing S2 (both, neither and missing cells passed "
            "over); - when the column has no such step, or more than one, or a step back.\n\n");
    for (s = 0; s < PHASE_SLIPS; s++) {
        fprintf(f, "%s:\n\n```\n%8s", slip_name[s], "S2 \\ td");
        for (c = 0; c < g->ntd; c++) fprintf(f, " %3d", g->td[c]);
        fputc('\n', f);
        for (r = g->nS2 - 1; r >= 0; r--) {
            fprintf(f, "%8g", g->S2[r]);
            for (c = 0; c < g->ntd; c++) fprintf(f, "   %c", phase_letter(g->cell[s][r][c]));
            fputc('\n', f);
        }
        fprintf(f, "%8s", "boundary");
        for (c = 0; c < g->ntd; c++) {
            double b;
            if (phase_boundary(g, s, c, &b)) fprintf(f, " %.3g", b);
            else fputs("   -", f);
        }
        fputs("\n```\n\n", f);
    }
}

static void tables_fit(FILE *f, const ledger_data *d)
{
    int k, i;
    fprintf(f, "#### Peeling time (Fig. 4): t_p = A + B S2 + C S2^2\n\n"
            "Least squares over the runs that peel first (or peel and crack in the same "
            "timestep); standard errors from the covariance s^2 (X^T X)^-1, s^2 = RSS / (n - 3).\n\n"
            "| t_d | points | A | B | C | RMS | R^2 |\n|---|---|---|---|---|---|---|\n");
    for (k = 0; k < PAPER_TP_TDS; k++) {
        const paper_fit *p = &d->fit[k];
        if (!p->ok) {
            fprintf(f, "| %d | %d | - | - | - | - | - |\n", paper_tp_td[k], p->n);
            continue;
        }
        fprintf(f, "| %d | %d | %.4g ± %.2g | %.4g ± %.2g | %.4g ± %.2g | %.3g | %.4f |\n",
                paper_tp_td[k], p->n, p->coef[0], p->se[0], p->coef[1], p->se[1], p->coef[2],
                p->se[2], p->rms, p->r2);
    }
    fprintf(f, "\nThe points (outcome at the first completion; t_peel, t_crack: 0 when that "
            "did not complete first):\n\n| S2 |");
    for (k = 0; k < PAPER_TP_TDS; k++) fprintf(f, " t_d = %d: outcome, t_peel, t_crack |", paper_tp_td[k]);
    fputs("\n|---|", f);
    for (k = 0; k < PAPER_TP_TDS; k++) fputs("---|", f);
    fputc('\n', f);
    for (i = 0; i < d->tp_n[0] || i < d->tp_n[1]; i++) {
        const ledger_point *p0 = i < d->tp_n[0] ? &d->tp[0][i] : &d->tp[1][i];
        fprintf(f, "| %g |", p0->S2);
        for (k = 0; k < PAPER_TP_TDS; k++) {
            int j;
            for (j = 0; j < d->tp_n[k] && d->tp[k][j].S2 != p0->S2; j++) {}
            if (j == d->tp_n[k]) fputs(" - |", f);
            else fprintf(f, " %c, %g, %g |", phase_letter(d->tp[k][j].outcome), d->tp[k][j].t_peel,
                         d->tp[k][j].t_crack);
        }
        fputc('\n', f);
    }
    fputc('\n', f);
}

static void tables_counts(FILE *f, const ledger_data *d)
{
    const paper_measured *m = &d->m;
    int k;
    fprintf(f, "#### Crack counts (Fig. 3): L = 80, dried\n\n| H | paper | ours (%s) | mean "
            "width of the top-row openings |\n|---|---|---|---|\n", PAPER_COUNT_FIELD);
    for (k = 0; k < PAPER_COUNT_COUNT; k++) {
        if (m->counts_have[k])
            fprintf(f, "| %d | %d | %ld | %.2f |\n", paper_counts[k].H, paper_counts[k].cracks,
                    m->count[k], m->mean_width[k]);
        else
            fprintf(f, "| %d | %d | - | - |\n", paper_counts[k].H, paper_counts[k].cracks);
    }
    fprintf(f, "\nTaper: %d top-row openings, %d wider at the top than at the bottom row, %d "
            "wider at the bottom (or as wide); %d wider on the side of their first break.\n\n",
            m->taper_cracks, m->taper_down, m->taper_up, m->taper_matched);
}

static void tables_checks(FILE *f, const ledger_data *d)
{
    int c;
    fprintf(f, "#### The fast solver against solver = paper (paper/check.list)\n\n"
            "| run | agrees | first difference |\n|---|---|---|\n");
    for (c = 0; c < d->checks; c++) {
        const ledger_check *k = &d->check[c];
        fprintf(f, "| check_%s | %s | %s |\n", k->name, !k->have ? "not run" : k->agree ? "yes" : "no",
                k->have && !k->agree ? k->differs : "-");
    }
    fputc('\n', f);
}

int ledger_write_tables(FILE *f, const ledger_data *d)
{
    fprintf(f, "### Tables: preset `%s`%s\n\n", d->preset, d->quick ? " (quick grids)" : "");
    tables_fit(f, d);
    tables_phase(f, d);
    tables_counts(f, d);
    tables_checks(f, d);
    if (d->score.table.path || d->score.crossover.path) {
        fprintf(f, "#### The slip table and the t_d = 1 cross-overs, as `clayfilm score` scores "
                "them\n\n```\n");
        if (score_print_text(f, &d->score)) return -1;
        fputs("```\n", f);
    }
    return ferror(f) ? -1 : 0;
}

int ledger_expand(FILE *f, const char *template_path, const char *dir, char *err, size_t errlen)
{
    char line[4096];
    long lineno = 0;
    FILE *t = fopen(template_path, "r");
    if (!t) {
        snprintf(err, errlen, "%s: cannot open: %s", template_path, strerror(errno));
        return -1;
    }
    while (fgets(line, sizeof line, t)) {
        lineno++;
        if (!strncmp(line, "@include ", 9)) {
            char path[LEDGER_PATH + 256], *name = line + 9, *end = name + strlen(name);
            FILE *in;
            int ch;
            while (end > name && (end[-1] == '\n' || end[-1] == ' ')) *--end = '\0';
            snprintf(path, sizeof path, "%s/%s", dir, name);
            if (!(in = fopen(path, "r"))) {
                snprintf(err, errlen, "%s:%ld: cannot open %s: %s", template_path, lineno, path,
                         strerror(errno));
                fclose(t);
                return -1;
            }
            while ((ch = fgetc(in)) != EOF) fputc(ch, f);
            fclose(in);
        } else {
            fputs(line, f);
        }
    }
    fclose(t);
    return ferror(f) ? (snprintf(err, errlen, "cannot write"), -1) : 0;
}
