/* ledger.h - `clayfilm ledger DIR`: the paper's claims (paper.h, paper_claims[]) against the runs
 * make paper wrote into DIR (mk/paper.mk), as a ledger of verdicts and the figures and tables
 * behind it. ledger_measure.c reads the runs into a ledger_data, paper.c's rules give the
 * verdicts, ledger_write.c writes ledger.md, ledger.csv and tables.md, ledger_figures.c the
 * phase diagram and the peeling-time figure as SVG, ledger_combine.c the presets' ledgers side
 * by side.
 *
 * DIR holds sweeps/NAME/results.csv for NAME in table, crossover, phase, peeltime, saturation;
 * runs/NAME/ (clayfilm run --out) for stages_crack, stages_crack_first, stages_peel,
 * counts_H4, counts_H8, counts_H12, and check_X and paper_check_X for each solver check X. */
#ifndef CF_LEDGER_H
#define CF_LEDGER_H

#include <stddef.h>
#include <stdio.h>

#include "paper.h"
#include "paper_fit.h"
#include "paper_phase.h"
#include "score.h"

#define LEDGER_MAX_CHECKS 16
#define LEDGER_MAX_POINTS 256
#define LEDGER_PATH 4096

/* One point of Fig. 4: S2, the outcome at the first completion, t_peel and t_crack. */
typedef struct ledger_point {
    double S2;
    unsigned outcome;
    double t_peel, t_crack;
} ledger_point;

typedef struct ledger_check {
    char name[64];
    int have, agree;
    char differs[160];  /* what differs first, when not agreeing */
} ledger_check;

typedef struct ledger_data {
    char dir[LEDGER_PATH], preset[LEDGER_PATH];
    int quick;
    paper_measured m;
    phase_grid phase;                       /* phase.spec's t_d columns, table.spec's rows too */
    int tp_n[PAPER_TP_TDS];
    ledger_point tp[PAPER_TP_TDS][LEDGER_MAX_POINTS]; /* S2 increasing */
    paper_fit fit[PAPER_TP_TDS];
    int checks;
    ledger_check check[LEDGER_MAX_CHECKS];
    score_state score;                      /* the slip table and the cross-overs, as scored */
} ledger_data;

/* Fill d from d->dir (d->dir, preset, quick and the check names set by the caller). Parts whose
 * files are missing keep their have flags 0 and are listed in missing (a ';'-separated list);
 * a file that is there but malformed is an error: -1 with "file:line: ..." in err. */
int ledger_measure(ledger_data *d, char *missing, size_t missing_len, char *err, size_t errlen);

/* The figures (ledger_figures.c): the phase diagram, slip and no slip, with the boundary; t_p
 * and t_c against S2 with the fits. 0, or -1 on a stream error. */
int ledger_write_phase_svg(FILE *f, const ledger_data *d);
int ledger_write_peeltime_svg(FILE *f, const ledger_data *d);

/* The ledger as markdown and CSV, and the tables (ledger_write.c). 0, or -1 on a stream error.
 * LEDGER_CSV_HEADER is ledger.csv's first line, which ledger_combine.c reads back. */
#define LEDGER_CSV_HEADER "preset,claim,where,verdict,measured,paper_says,rule,command"
int ledger_write_md(FILE *f, const ledger_data *d);
int ledger_write_csv(FILE *f, const ledger_data *d);
int ledger_write_tables(FILE *f, const ledger_data *d);

/* s as the text of a markdown table cell ('|' escaped), and as one quoted CSV field followed by
 * ',' or, when last, by the end of the line (ledger_write.c; ledger_combine.c writes its files
 * with them too). */
void ledger_md_cell(FILE *f, const char *s);
void ledger_csv_field(FILE *f, const char *s, int last);

/* TEMPLATE copied to f with each line "@include NAME" replaced by the file DIR/NAME: how
 * docs/reproduction.md is made from its template and the ledger. 0, or -1 with err set. */
int ledger_expand(FILE *f, const char *template_path, const char *dir, char *err, size_t errlen);

/* The ledgers of several presets, OUT/NAME/ledger.csv for each of the n names, side by side
 * (ledger_combine.c): OUT/ledger.md has one row per claim and one verdict column per preset,
 * OUT/ledger.csv every row of every preset. 0, or -1 with err set (nothing written unless every
 * ledger reads). */
#define LEDGER_COMBINE_MAX_PRESETS 8
#define LEDGER_COMBINE_MAX_CLAIMS 32
int ledger_combine(const char *out, char *const *names, int n, char *err, size_t errlen);

/* `clayfilm ledger ...`: argv[1] is "ledger". An exit code of exit_codes.h. */
int ledger_main(int argc, char **argv);

#endif
