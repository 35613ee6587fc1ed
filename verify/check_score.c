/* check_score.c - suite "score": `clayfilm score` through the real CLI on tables written here
 * from the paper's rule written out by hand (independently of src/cli/paper.c), and the CSV
 * reader (src/cli/csv.c) on files that are well and badly formed.
 *
 * The paper's table written out scores 640 of 640 and `reproduced`; one flipped cell scores
 * 639 with its mark in the right column; "both" agrees only at S2 = 0.05 with slip from
 * t_d = 75; a missing cell is reported as missing; a duplicate cell, a malformed file and
 * another film exit 2 naming the file and line; the cross-over rule on monotone and
 * non-monotone rows; the counts; --json parses. The landed slip_table_full golden is scored
 * with the rule applied here to its phase table, and against the figure the docs state. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"
#include "exit_codes.h"
#include "json_check.h"
#include "runner.h"
#include "score.h"
#include "util.h"

#define DIR CFT_TMP "/score"
#define BIG 65536

static char out[BIG], errtext[BIG];

static void fresh(void) { (void)cft_fresh_dir(DIR); }

/* clayfilm score ARGS; stdout into out[], stderr into errtext[]; the exit code. */
static int score(const char *args)
{
    char cmd[4096];
    int rc;
    snprintf(cmd, sizeof cmd, "score %s", args);
    rc = cft_cli(DIR, cmd);
    cft_slurp(DIR "/stdout.txt", out, sizeof out);
    cft_slurp(DIR "/stderr.txt", errtext, sizeof errtext);
    return rc;
}

/* The slip table's rule, written out here on its own: slip, S2 in
 * hundredths (4..7), t_d. */
static const char *paper_rule_by_hand(int slip, int s2, int td)
{
    switch (s2) {
    case 4: return "peel";
    case 5: return slip && td >= 75 ? "crack" : "peel";
    case 6: return td <= (slip ? 30 : 34) ? "peel" : "crack";
    default: return "crack";
    }
}

/* 1 when `outcome` agrees with that rule in the cell ("both" only at S2 = 0.05 with
 * slip from t_d = 75). */
static int agrees_by_hand(int slip, int s2, int td, const char *outcome)
{
    if (!strcmp(outcome, "both")) return slip && s2 == 5 && td >= 75;
    return !strcmp(outcome, paper_rule_by_hand(slip, s2, td));
}

/* A table as written to results.csv: one outcome text per cell ("" = leave the cell out,
 * "E" = a failed run). */
typedef struct table {
    char cell[2][4][80][16];
} table;

static table tab;

static void table_from_rule(table *t)
{
    int v, k, d;
    for (v = 0; v < 2; v++)
        for (k = 0; k < 4; k++)
            for (d = 0; d < 80; d++) strcpy(t->cell[v][k][d], paper_rule_by_hand(v == 0, 4 + k, d + 1));
}

/* results.csv with L, H, S1 as columns (no spec needed); `extra` is appended as more rows. */
static void write_table(const char *path, const table *t, const char *extra)
{
    FILE *f = fopen(path, "wb");
    long run = 0;
    int v, k, d;
    if (!f) return;
    fputs("run,L,H,S1,vth,S2,td,status,outcome,t_crack,t_peel,t_hcrack,breaks,pieces,"
          "cracks_top,cracks_through,cracks_half,cracks_pieces,steps,updates,hash,scene_id\n", f);
    for (v = 0; v < 2; v++)
        for (k = 0; k < 4; k++)
            for (d = 0; d < 80; d++) {
                const char *o = t->cell[v][k][d];
                if (!o[0]) continue;
                fprintf(f, "%ld,20,8,0.1,%s,0.0%d,%d,", run++, v ? "inf" : "1e-4", 4 + k, d + 1);
                if (!strcmp(o, "E")) fputs("diverged,,,,,,,,,,,,,,0x1\n", f);
                else fprintf(f, "ok,%s,1,1,0,10,1,1,1,1,1,10,1000,0x0,0x1\n", o);
            }
    if (extra) fputs(extra, f);
    fclose(f);
}

/* The paper's t_d = 1 cross-overs, on S2 = 0.04..0.08 in steps of 0.005:
 * slip peels up to 0.06 and cracks from 0.065, no slip up to 0.065 and from 0.07. */
static const char *const xo_S2[] = {"0.04", "0.045", "0.05", "0.055", "0.06", "0.065", "0.07",
                                    "0.075", "0.08"};
static void write_crossover(const char *path, const char *slip_row, const char *noslip_row)
{
    FILE *f = fopen(path, "wb");
    const char *rows[2];
    int v, i;
    long run = 0;
    rows[0] = slip_row ? slip_row : "pppppcccc";
    rows[1] = noslip_row ? noslip_row : "ppppppccc";
    if (!f) return;
    fputs("run,vth,S2,status,outcome,t_crack\n", f);
    for (v = 0; v < 2; v++)
        for (i = 0; rows[v][i]; i++) {
            const char c = rows[v][i];
            fprintf(f, "%ld,%s,%s,", run++, v ? "inf" : "1e-4", xo_S2[i]);
            if (c == 'E') fputs("diverged,,\n", f);
            else fprintf(f, "ok,%s,1\n", c == 'p' ? "peel" : c == 'c' ? "crack" : c == 'b' ? "both"
                                                             : "none");
        }
    fclose(f);
}

/* The spec of that cross-over sweep: the film and t_d fixed, vth and S2 varied. */
static const char xo_spec[] = "L = 20\nH = 8\nS1 = 0.1\ntd = 1\nstop = first\n"
                              "vth = 1e-4, inf\nS2 = 0.04..0.08\n";

static void write_counts(const char *path, int h4, int h8, int h12)
{
    char body[1024];
    snprintf(body, sizeof body,
             "run,H,status,outcome,breaks,cracks_top,cracks_through\n"
             "0,4,ok,crack,39,%d,1\n1,8,ok,crack,72,%d,2\n2,12,ok,crack,119,%d,3\n", h4, h8, h12);
    cft_write_text(path, body);
}

#define TABLE DIR "/table.csv"
#define XO DIR "/xo.csv"
#define XO_SPEC DIR "/xo.spec"
#define COUNTS DIR "/counts.csv"
#define COUNTS_SPEC DIR "/counts.spec"
#define ALL "--table " TABLE " --crossover " XO " --spec " XO_SPEC " --counts " COUNTS \
            " --spec " COUNTS_SPEC

static void write_paper(void)
{
    fresh();
    table_from_rule(&tab);
    write_table(TABLE, &tab, NULL);
    write_crossover(XO, NULL, NULL);
    cft_write_text(XO_SPEC, xo_spec);
    write_counts(COUNTS, 9, 7, 6);
    cft_write_text(COUNTS_SPEC, "L = 80\nH = 4, 8, 12\n");
}

/* The line of out[] that starts (after blanks) with `label` and, from there on, contains `and`;
 * NULL if none. */
static const char *line_with(const char *label, const char *and)
{
    const char *p = out;
    while (p && *p) {
        const char *eol = strchr(p, '\n'), *q = p;
        while (*q == ' ') q++;
        if (!strncmp(q, label, strlen(label))) {
            const char *hit = strstr(q, and);
            if (hit && (!eol || hit < eol)) return q;
        }
        p = eol ? eol + 1 : NULL;
    }
    return NULL;
}

/* The marker line after the `ours` line of row `label`, as 80 characters ("" if none). */
static void marks_of_row(const char *label, char *marks)
{
    const char *p = line_with(label, "paper |"), *bar;
    int i;
    marks[0] = 0;
    if (!p || !(p = strchr(p, '\n')) || !(p = strchr(p + 1, '\n'))) return;
    p++;
    bar = strchr(p, '|');
    if (!bar || (strchr(p, '\n') && bar > strchr(p, '\n')) || strncmp(p, "   ", 3)) return;
    for (i = 0; i < 80 && bar[2 + i] && bar[2 + i] != '\n'; i++) marks[i] = bar[2 + i];
    marks[i] = 0;
}

static void test_paper_table_scores_all(cft *t)
{
    write_paper();
    CFT_REQUIRE(t, score(ALL) == EXIT_CF_OK, "exit code, stderr: %s", errtext);
    CFT_CHECK(t, strstr(out, "cells present: 640 of 640 (0 missing)") != NULL, "%s", out);
    CFT_CHECK(t, strstr(out, "agreement: 640 of 640 (100.0%)") != NULL, "%s", out);
    CFT_CHECK(t, line_with("ours | pppppcccc |", "paper 0.06..0.065: inside") != NULL,
              "slip cross-over: %s", out);
    CFT_CHECK(t, line_with("ours | ppppppccc |", "paper 0.065..0.07: inside") != NULL,
              "no-slip cross-over: %s", out);
    CFT_CHECK(t, strstr(out, "total absolute error 0 over 3 of 3 films: exact") != NULL, "%s",
              out);
    CFT_CHECK(t, strstr(out, "\nverdict: reproduced\n") != NULL, "verdict: %s", out);
}

static void test_flipped_cell(cft *t)
{
    char marks[128], want[81];
    write_paper();
    strcpy(tab.cell[0][2][30], "peel"); /* slip, S2 = 0.06, t_d = 31: the paper cracks */
    write_table(TABLE, &tab, NULL);
    CFT_REQUIRE(t, score(ALL) == EXIT_CF_OK, "exit code, stderr: %s", errtext);
    CFT_CHECK(t, strstr(out, "agreement: 639 of 640 (99.8%)") != NULL, "%s", out);
    CFT_CHECK(t, line_with("", "| 79 of 80") != NULL, "row count: %s", out);
    marks_of_row("vth=1e-4 S2=0.06", marks);
    memset(want, ' ', 80);
    want[30] = '^';
    want[80] = 0;
    CFT_CHECK(t, !strcmp(marks, want), "marks of the row: '%s'", marks);
    marks_of_row("vth=1e-4 S2=0.05", marks);
    CFT_CHECK(t, marks[0] == 0, "a row without misses has marks: '%s'", marks);
    CFT_CHECK(t, strstr(out, "\nverdict: reproduced\n") != NULL, "639 is above 95%%: %s", out);
}

/* Each case: a cell set to an outcome, and whether it must agree (from agrees_by_hand). */
static void test_both_only_where_simultaneous(cft *t)
{
    static const struct { int v, k, td; const char *outcome; } cases[] = {
        {0, 1, 75, "both"}, {0, 1, 80, "both"}, {0, 1, 74, "both"}, {1, 1, 75, "both"},
        {0, 3, 10, "both"}, {1, 2, 40, "both"}, {0, 0, 1, "both"},  {0, 1, 76, "crack"},
        {0, 2, 31, "none"}, {1, 3, 5, "E"},
    };
    size_t i;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char want[64];
        const int agrees = strcmp(cases[i].outcome, "E") && strcmp(cases[i].outcome, "none") &&
                           agrees_by_hand(cases[i].v == 0, 4 + cases[i].k, cases[i].td,
                                        cases[i].outcome);
        write_paper();
        strcpy(tab.cell[cases[i].v][cases[i].k][cases[i].td - 1], cases[i].outcome);
        write_table(TABLE, &tab, NULL);
        CFT_REQUIRE(t, score("--table " TABLE) == EXIT_CF_OK, "case %d: stderr %s", (int)i,
                    errtext);
        snprintf(want, sizeof want, "agreement: %d of 640", agrees ? 640 : 639);
        CFT_CHECK(t, strstr(out, want) != NULL, "case %d (%s at td %d): want %s: %s", (int)i,
                  cases[i].outcome, cases[i].td, want, out);
    }
    /* the failed run is listed with its status */
    CFT_CHECK(t, strstr(out, "failed runs (misses):") && strstr(out, "S2=0.07 td=5: diverged"),
              "failed run not listed: %s", out);
}

static void test_missing_and_outside(cft *t)
{
    char extra[256];
    write_paper();
    tab.cell[1][0][41][0] = 0; /* no slip, S2 = 0.04, t_d = 42 */
    snprintf(extra, sizeof extra, "900,20,8,0.1,1e-4,0.045,3,ok,peel,1,1,0,10,1,1,1,1,1,10,1000,"
             "0x0,0x1\n901,20,8,0.1,1e-4,0.05,81,ok,peel,1,1,0,10,1,1,1,1,1,10,1000,0x0,0x1\n");
    write_table(TABLE, &tab, extra);
    CFT_REQUIRE(t, score("--table " TABLE) == EXIT_CF_OK, "stderr %s", errtext);
    CFT_CHECK(t, strstr(out, "cells present: 639 of 640 (1 missing)") != NULL, "%s", out);
    CFT_CHECK(t, strstr(out, "agreement: 639 of 640") != NULL, "%s", out);
    CFT_CHECK(t, strstr(out, "not cells of the table (not scored): 2") != NULL, "%s", out);
    {
        const char *row = line_with("", "| 79 of 80");
        const char *bar = row ? strchr(row, '|') : NULL;
        CFT_CHECK(t, bar && bar[2 + 41] == '?' && bar[2 + 40] == 'p', "missing cell: %.100s",
                  row ? row : out);
    }
    /* a subset: ten cells */
    cft_write_text(TABLE, "run,L,H,S1,vth,S2,td,status,outcome\n");
    {
        FILE *f = fopen(TABLE, "ab");
        int d;
        for (d = 1; f && d <= 10; d++) fprintf(f, "%d,20,8,0.1,inf,0.06,%d,ok,peel\n", d, d);
        if (f) fclose(f);
    }
    CFT_REQUIRE(t, score("--table " TABLE) == EXIT_CF_OK, "subset: %s", errtext);
    CFT_CHECK(t, strstr(out, "cells present: 10 of 640 (630 missing)") &&
                     strstr(out, "agreement: 10 of 640 (1.6%)"), "subset: %s", out);
}

static void test_bad_input_exits_2(cft *t)
{
    static const struct { const char *body, *where, *what; } cases[] = {
        {"run,L,H,S1,vth,S2,td,status,outcome\n0,20,8,0.1,inf,0.06,3,ok,peel\n"
         "1,20,8,0.1,inf,0.06,4,ok,crack\n2,20,8,0.1,inf,0.06,3,ok,crack\n",
         "table.csv:4:", "given twice (first at " DIR "/table.csv:2)"},
        {"run,L,H,S1,vth,S2,td,status,outcome\n0,20,8,0.1,inf,0.06,3,ok,cracked\n",
         "table.csv:2:", "unknown outcome 'cracked'"},
        {"run,L,H,S1,vth,S2,td,outcome\n0,20,8,0.1,inf,0.06,3,peel\n", "table.csv:1:",
         "no column 'status'"},
        {"run,L,H,S1,vth,S2,td,status,outcome\n0,20,8,0.1,inf,0.06,3,ok\n", "table.csv:2:",
         "8 fields, the header has 9"},
        {"run,L,H,S1,vth,S2,td,status,outcome\n0,40,8,0.1,inf,0.06,3,ok,peel\n", "table.csv:2:",
         "L = 40, H = 8, S1 = 0.1 is not the film of the paper's table"},
        {"run,L,H,S1,vth,S2,td,status,outcome\n0,20,8,0.1,inf,0.06,x3,ok,peel\n",
         "table.csv:2:", "key 'td'"},
        {"run,H,S1,vth,S2,td,status,outcome\n0,8,0.1,inf,0.06,3,ok,peel\n", "table.csv:1:",
         "no column 'L', and no --spec"},
        {"run,L,H,S1,vth,S2,td,bogus,status,outcome\n0,20,8,0.1,inf,0.06,3,1,ok,peel\n",
         "table.csv:1:", "column 'bogus' (before 'status') is not a scene key"},
        {"", "table.csv:1:", "empty file"},
        {"run,L,H,S1,vth,S2,td,status,outcome\n\n", "table.csv:2:", "empty line"},
    };
    size_t i;
    fresh();
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        cft_write_text(TABLE, cases[i].body);
        CFT_CHECK(t, score("--table " TABLE) == EXIT_CF_INPUT, "case %d: exit code", (int)i);
        CFT_CHECK(t, strstr(errtext, cases[i].where) && strstr(errtext, cases[i].what),
                  "case %d: want '%s' and '%s' in: %s", (int)i, cases[i].where, cases[i].what,
                  errtext);
        CFT_CHECK(t, out[0] == 0, "case %d: a score was printed: %s", (int)i, out);
    }
    /* a failed run is not bad input */
    cft_write_text(TABLE, "run,L,H,S1,vth,S2,td,status,outcome\n0,20,8,0.1,inf,0.06,3,diverged,\n");
    CFT_CHECK(t, score("--table " TABLE) == EXIT_CF_OK && strstr(out, "td=3: diverged"),
              "failed row: %s %s", out, errtext);
    /* usage errors */
    CFT_CHECK(t, score("") == EXIT_CF_USAGE, "no part accepted");
    CFT_CHECK(t, score("--spec " XO_SPEC " --table " TABLE) == EXIT_CF_USAGE, "--spec first");
    CFT_CHECK(t, score("--table " TABLE " --table " TABLE) == EXIT_CF_USAGE, "two tables");
    CFT_CHECK(t, score("--counts " COUNTS " --count-field hash") == EXIT_CF_USAGE,
              "hash as a count field");
}

/* Cross-over rows, each against what the rule in score.h gives, worked out by hand. */
static void test_crossover_rule(cft *t)
{
    static const struct { const char *row, *says; } slip[] = {
        {"pppppcccc", "peel->crack at S2 0.06..0.065; paper 0.06..0.065: inside"},
        {"ppppbcccc", "peel->crack at S2 0.055..0.065; paper 0.06..0.065: outside"},
        {"ppppppccc", "peel->crack at S2 0.065..0.07; paper 0.06..0.065: outside"},
        {"pppnpcccc", "peel->crack at S2 0.06..0.065; paper 0.06..0.065: inside"},
        {"ppcppcccc", "peel->crack at S2 0.045..0.05, 0.06..0.065; crack->peel at S2 0.05..0.055;"
                      " paper 0.06..0.065: no single cross-over"},
        {"cppppcccc", "peel->crack at S2 0.06..0.065; crack->peel at S2 0.04..0.045; paper "
                      "0.06..0.065: no single cross-over"},
        {"cccpppppp", "crack->peel at S2 0.05..0.055; no peel->crack; paper 0.06..0.065: no "
                      "single cross-over"},
        {"ppppppppp", "no peel->crack; paper 0.06..0.065: no single cross-over"},
        {"ppppEcccc", "peel->crack at S2 0.055..0.065; paper 0.06..0.065: outside"},
    };
    size_t i;
    write_paper();
    for (i = 0; i < sizeof slip / sizeof slip[0]; i++) {
        char want[64];
        write_crossover(XO, slip[i].row, NULL);
        CFT_REQUIRE(t, score("--crossover " XO " --spec " XO_SPEC) == EXIT_CF_OK, "%s",
                    errtext);
        snprintf(want, sizeof want, "ours | %s |", slip[i].row);
        CFT_CHECK(t, line_with(want, slip[i].says) != NULL, "row %s: want '%s' in: %s",
                  slip[i].row, slip[i].says, out);
        CFT_CHECK(t, line_with("ours | ppppppccc |", "paper 0.065..0.07: inside") != NULL,
                  "no-slip row: %s", out);
        CFT_CHECK(t, strstr(out, "verdict: not reproduced (no table scored; ") &&
                         !strstr(out, "cross-over vth=inf") &&
                         !strstr(out, "cross-over vth=1e-4") == !!strstr(slip[i].says, ": inside"),
                  "row %s: verdict %s", slip[i].row, out);
    }
    /* rows at another t_d are left out and counted; a point given twice is bad input */
    cft_write_text(XO_SPEC, "L = 20\nH = 8\nS1 = 0.1\nvth = 1e-4, inf\nS2 = 0.04..0.08\ntd = 1, 2\n");
    cft_write_text(XO, "run,vth,S2,td,status,outcome\n0,1e-4,0.06,1,ok,peel\n1,1e-4,0.06,2,ok,crack\n"
                   "2,1e-4,0.065,1,ok,crack\n");
    CFT_CHECK(t, score("--crossover " XO " --spec " XO_SPEC) == EXIT_CF_OK &&
                     strstr(out, "rows at another td or vth (not scored): 1") &&
                     line_with("ours | pc |", "inside"), "td = 2 row: %s %s", out, errtext);
    cft_write_text(XO, "run,vth,S2,td,status,outcome\n0,1e-4,0.06,1,ok,peel\n1,1e-4,0.06,1,ok,crack\n");
    CFT_CHECK(t, score("--crossover " XO " --spec " XO_SPEC) == EXIT_CF_INPUT &&
                     strstr(errtext, "xo.csv:3: the point vth=1e-4 td=1 S2=0.06 given twice"),
              "duplicate point: %s", errtext);
    /* without the spec the film is unknown: bad input */
    write_crossover(XO, NULL, NULL);
    CFT_CHECK(t, score("--crossover " XO) == EXIT_CF_INPUT && strstr(errtext, "xo.csv:1: no column"),
              "no spec: %s", errtext);
}

static void test_counts(cft *t)
{
    write_paper();
    write_counts(COUNTS, 9, 8, 4);
    CFT_REQUIRE(t, score("--counts " COUNTS " --spec " COUNTS_SPEC) == EXIT_CF_OK, "%s", errtext);
    CFT_CHECK(t, strstr(out, "H = 8 : 8, paper 7") && strstr(out, "H = 12: 4, paper 6") &&
                     strstr(out, "total absolute error 3 over 3 of 3 films: not exact"),
              "off by 1 and 2: %s", out);
    CFT_CHECK(t, strstr(out, "counts not exact (3 of 3 films, off by 3 in total)") != NULL,
              "verdict: %s", out);
    /* the count field is chosen: cracks_through holds 1, 2, 3 */
    CFT_REQUIRE(t, score("--counts " COUNTS " --spec " COUNTS_SPEC " --count-field cracks_through")
                       == EXIT_CF_OK, "%s", errtext);
    CFT_CHECK(t, strstr(out, "counts: cracks_through") &&
                     strstr(out, "total absolute error 16 over 3 of 3 films"), "%s", out);
    /* the scene key `breaks` as a column and the result `breaks` after `status` */
    cft_write_text(COUNTS, "run,H,breaks,status,outcome,breaks,cracks_top\n0,4,one,ok,crack,39,9\n"
                       "1,8,until_stable,ok,crack,72,7\n2,12,one,ok,crack,119,6\n");
    CFT_CHECK(t, score("--counts " COUNTS " --spec " COUNTS_SPEC) == EXIT_CF_OK &&
                     strstr(out, "total absolute error 0 over 3 of 3 films: exact"),
              "breaks twice: %s %s", out, errtext);
    cft_write_text(COUNTS, "run,H,breaks,status,outcome,breaks,cracks_top\n0,4,39,ok,crack,39,9\n");
    CFT_CHECK(t, score("--counts " COUNTS " --spec " COUNTS_SPEC) == EXIT_CF_INPUT &&
                     strstr(errtext, "counts.csv:2: key 'breaks'"), "breaks = 39: %s", errtext);
    /* summaries: one printed by `clayfilm run` with its scene file, one summary.txt with the
     * scene inside; a missing film; L = 40 is another film */
    cft_write_text(DIR "/h4.expected", "status: ok\noutcome: crack\ncracks_top: 9\nhash: 0x1\n");
    cft_write_text(DIR "/h4.scene", "L = 80\nH = 4\n");
    cft_write_text(DIR "/h8.txt", "scene: x.scene\nstatus: ok\noutcome: crack\ncracks_top: 7\n\n"
                              "# The exact scene of this run (a valid scene file):\nL = 80\nH = 8\n");
    CFT_REQUIRE(t, score("--counts " DIR "/h4.expected --spec " DIR "/h4.scene --counts " DIR
                         "/h8.txt") == EXIT_CF_OK, "%s", errtext);
    CFT_CHECK(t, strstr(out, "H = 4 : 9, paper 9") && strstr(out, "H = 8 : 7, paper 7") &&
                     strstr(out, "H = 12: missing, paper 6") &&
                     strstr(out, "total absolute error 0 over 2 of 3 films: not exact"),
              "summaries: %s", out);
    cft_write_text(DIR "/h8bad.txt", "status: ok\noutcome: crack\ncracks_top: 7\n\nL = 80\nH = 8\nH = 9\n");
    CFT_CHECK(t, score("--counts " DIR "/h8bad.txt") == EXIT_CF_INPUT &&
                     strstr(errtext, "h8bad.txt:7: key 'H'"), "scene line: %s", errtext);
    CFT_CHECK(t, score("--counts " DIR "/h4.expected") == EXIT_CF_INPUT &&
                     strstr(errtext, "give the scene file with --spec"), "no scene: %s", errtext);
    CFT_CHECK(t, score("--counts " DIR "/h4.expected --spec " DIR "/h4.scene --counts " DIR
                       "/h4.expected --spec " DIR "/h4.scene") == EXIT_CF_INPUT &&
                     strstr(errtext, "the film L=80 H=4 given twice"), "twice: %s", errtext);
    cft_write_text(DIR "/h4.scene", "L = 40\nH = 4\n");
    CFT_CHECK(t, score("--counts " DIR "/h4.expected --spec " DIR "/h4.scene") == EXIT_CF_INPUT &&
                     strstr(errtext, "L = 40 is not the film"), "L = 40: %s", errtext);
}

static void test_json(cft *t)
{
    json_doc d, table_doc, counts_doc;
    char err[256], verdict[64];
    const char *raw;
    size_t len;
    double v;
    static char sub[BIG];
    write_paper();
    strcpy(tab.cell[1][1][9], "crack"); /* no slip, S2 = 0.05, t_d = 10: the paper peels */
    write_table(TABLE, &tab, NULL);
    write_counts(COUNTS, 9, 7, 7);
    CFT_REQUIRE(t, score(ALL " --json") == EXIT_CF_OK, "%s", errtext);
    CFT_REQUIRE(t, json_parse(out, &d, err, sizeof err) == 0, "%s: %s", err, out);
    CFT_CHECK(t, json_string(&d, "verdict", verdict, sizeof verdict) == 0 &&
                     !strcmp(verdict, "not reproduced"), "verdict %s", verdict);
    CFT_CHECK(t, json_raw(&d, "reproduced", &raw, &len) == 0 && !strncmp(raw, "false", len),
              "reproduced");
    CFT_REQUIRE(t, json_raw(&d, "table", &raw, &len) == 0 && len < BIG, "no table");
    memcpy(sub, raw, len);
    sub[len] = 0;
    CFT_REQUIRE(t, json_parse(sub, &table_doc, err, sizeof err) == 0, "table: %s", err);
    CFT_CHECK(t, json_number(&table_doc, "agree", &v) == 0 && v == 639, "agree %g", v);
    CFT_CHECK(t, json_number(&table_doc, "present", &v) == 0 && v == 640, "present %g", v);
    CFT_CHECK(t, strstr(sub, "\"vth\": \"inf\", \"slip\": false, \"S2\": 0.05,") &&
                     strstr(sub, "\"agree\": 79, \"misses\": [10]}"), "row: %s", sub);
    CFT_REQUIRE(t, json_raw(&d, "counts", &raw, &len) == 0 && len < BIG, "no counts");
    memcpy(sub, raw, len);
    sub[len] = 0;
    CFT_REQUIRE(t, json_parse(sub, &counts_doc, err, sizeof err) == 0, "counts: %s", err);
    CFT_CHECK(t, json_number(&counts_doc, "total_abs_error", &v) == 0 && v == 1, "error %g", v);
    CFT_CHECK(t, json_raw(&d, "crossover", &raw, &len) == 0 &&
                     strstr(raw, "\"crossovers\": [[0.06, 0.065]]") &&
                     strstr(raw, "\"inside\": true"), "crossover");
    CFT_CHECK(t, json_raw(&d, "failures", &raw, &len) == 0 && strstr(raw, "counts not exact") &&
                     !strstr(raw, "table"), "failures: %.*s", (int)len, raw);
}

/* The landed golden, scored by the command and by the rule applied here to its phase table
 * (golden/sweeps/slip_table_full.phase, written by `clayfilm merge`); docs/reproduction.md
 * states 420 of 640. */
static void test_landed_golden(cft *t)
{
    static char phase[BIG];
    const char *p;
    char want[64];
    int agree = 0, rows = 0;
    fresh();
    CFT_REQUIRE(t, cft_slurp("golden/sweeps/slip_table_full.phase", phase, sizeof phase) > 0, "no phase table");
    for (p = phase; (p = strstr(p, "\nvth=")) != NULL; p++) {
        const int slip = !strncmp(p + 5, "1e-4", 4);
        const char *s2 = strstr(p, "S2=0.0"), *bar = strchr(p, '|');
        int d;
        CFT_REQUIRE(t, s2 && bar, "phase row");
        for (d = 0; d < 80; d++) {
            const char c = bar[2 + d];
            agree += agrees_by_hand(slip, s2[6] - '0', d + 1, c == 'p' ? "peel" : c == 'c' ? "crack"
                                                       : c == 'b' ? "both" : "none");
        }
        rows++;
    }
    CFT_CHECK(t, rows == 8, "%d phase rows", rows);
    CFT_CHECK(t, agree == 420, "the rule here gives %d of 640 on the golden, the docs 420", agree);
    CFT_REQUIRE(t, score("--table golden/sweeps/slip_table_full.results.csv --spec "
                         "golden/sweeps/slip_table_full.spec") == EXIT_CF_OK, "%s", errtext);
    snprintf(want, sizeof want, "agreement: %d of 640 (", agree);
    CFT_CHECK(t, strstr(out, want) && strstr(out, "cells present: 640 of 640"), "%s", out);
    CFT_REQUIRE(t, score("--crossover golden/sweeps/s2_crossover_td1.results.csv --spec "
                         "golden/sweeps/s2_crossover_td1.spec") == EXIT_CF_OK, "%s", errtext);
    /* the golden's phase: peel up to 0.035, both at 0.04, crack from 0.045, with and without
     * slip (golden/sweeps/s2_crossover_td1.phase) */
    CFT_CHECK(t, line_with("ours | ppppbcccccccc |", "peel->crack at S2 0.035..0.045; paper "
                           "0.06..0.065: outside") &&
                     line_with("ours | ppppbcccccccc |", "paper 0.065..0.07: outside"), "%s", out);
}

/* The claims as data: the spans of each row cover t_d = 1..80 once, and every cell accepts
 * what the rule written here says (with "both" where the paper says simultaneous). */
static void test_paper_data(cft *t)
{
    static const char *const outcomes[] = {"peel", "crack", "both"};
    static const unsigned bits[] = {PAPER_PEEL, PAPER_CRACK, PAPER_BOTH};
    int r, td, i, o;
    CFT_CHECK(t, PAPER_TABLE_CELLS == 640 && PAPER_TABLE_TDS == 80, "640 cells");
    for (r = 0; r < PAPER_TABLE_ROWS; r++) {
        const double vth = paper_table_vth[r / PAPER_S2_COUNT], S2 = paper_table_S2[r % PAPER_S2_COUNT];
        CFT_CHECK(t, paper_table_row(vth, S2) == r, "row %d", r);
        for (td = 1; td <= 80; td++) {
            unsigned accept = 0;
            int spans = 0;
            for (i = 0; i < paper_table_span_count; i++) {
                const paper_span *s = &paper_table_spans[i];
                if (s->vth == vth && s->S2 == S2 && td >= s->td_first && td <= s->td_last)
                    spans++, accept = s->accept;
            }
            CFT_CHECK(t, spans == 1, "row %d td %d: %d spans", r, td, spans);
            CFT_CHECK(t, paper_table_accepts(vth, S2, td) == accept, "row %d td %d", r, td);
            for (o = 0; o < 3; o++)
                CFT_CHECK(t, !!(accept & bits[o]) ==
                                 agrees_by_hand(r < PAPER_S2_COUNT, 4 + r % PAPER_S2_COUNT, td,
                                              outcomes[o]),
                          "row %d td %d: %s", r, td, outcomes[o]);
        }
    }
    CFT_CHECK(t, paper_table_accepts(1e-4, 0.045, 3) == 0 && paper_table_accepts(1e-4, 0.05, 81) == 0 &&
                     paper_table_accepts(1e-3, 0.05, 3) == 0 && paper_table_row(1e-4, 0.045) < 0,
              "outside the table");
    CFT_CHECK(t, paper_crossovers[0].vth == 1e-4 && paper_crossovers[0].S2_peel == 0.06 &&
                     paper_crossovers[0].S2_crack == 0.065 && paper_crossovers[1].vth > 1e308 &&
                     paper_crossovers[1].S2_peel == 0.065 && paper_crossovers[1].S2_crack == 0.07,
              "cross-overs");
    CFT_CHECK(t, paper_counts[0].H == 4 && paper_counts[0].cracks == 9 && paper_counts[1].H == 8 &&
                     paper_counts[1].cracks == 7 && paper_counts[2].H == 12 &&
                     paper_counts[2].cracks == 6 && paper_counts[2].L == 80, "counts");
}

/* The CSV reader on its own. */
static void test_csv_reader(cft *t)
{
    static csv_reader r;
    char err[512], line[CSV_MAX_LINE + 8];
    long v;
    double x;
    int col, got;
    FILE *f;
    fresh();
    cft_write_text(DIR "/a.csv", "run,breaks,status,breaks,x\r\n0,one,ok,7,1.5\n1,until_stable,"
                             "diverged,,2e-3");
    CFT_REQUIRE(t, csv_open(&r, DIR "/a.csv", NULL, err, sizeof err) == 0, "%s", err);
    CFT_CHECK(t, r.columns == 5 && csv_column(&r, "breaks", 0) == 1 &&
                     csv_column(&r, "breaks", 2) == 3 && csv_column(&r, "nope", 0) == -1,
              "columns by name");
    CFT_CHECK(t, csv_header_is(&r, "run,breaks,status,breaks,x", err, sizeof err) == 0 &&
                     csv_header_is(&r, "run,breaks,status,breaks", err, sizeof err) < 0 &&
                     csv_header_is(&r, "run,breaks,status,breaks,x,y", err, sizeof err) < 0 &&
                     csv_header_is(&r, "run,break,status,breaks,x", err, sizeof err) < 0,
              "header_is");
    CFT_CHECK(t, csv_column_need(&r, "y", 0, &col, err, sizeof err) < 0 &&
                     strstr(err, "a.csv:1: no column 'y'"), "need: %s", err);
    CFT_REQUIRE(t, csv_next(&r, err, sizeof err) == 1, "row 1: %s", err);
    CFT_CHECK(t, !strcmp(csv_raw(&r), "0,one,ok,7,1.5"), "raw line: %s", csv_raw(&r));
    CFT_CHECK(t, csv_long(&r, 3, 0, 10, &v, err, sizeof err) == 0 && v == 7, "long");
    CFT_CHECK(t, csv_long(&r, 3, 0, 6, &v, err, sizeof err) < 0 &&
                     strstr(err, "a.csv:2: column 'breaks': '7' is not a whole number in [0, 6]"),
              "range: %s", err);
    CFT_CHECK(t, csv_double(&r, 4, &x, err, sizeof err) == 0 && x == 1.5, "double");
    CFT_CHECK(t, csv_double(&r, 1, &x, err, sizeof err) < 0 && strstr(err, "a.csv:2:"), "text");
    CFT_REQUIRE(t, csv_next(&r, err, sizeof err) == 1, "row 2 (no final newline): %s", err);
    CFT_CHECK(t, !strcmp(csv_text(&r, 3), "") && csv_long(&r, 3, 0, 9, &v, err, sizeof err) < 0 &&
                     csv_double(&r, 4, &x, err, sizeof err) == 0 && x == 2e-3, "empty field");
    CFT_CHECK(t, csv_next(&r, err, sizeof err) == 0, "end of file");
    csv_close(&r);
    /* a line one character too long, a NUL byte, too many fields, a given header */
    memset(line, 'a', CSV_MAX_LINE + 1);
    line[CSV_MAX_LINE + 1] = 0;
    f = fopen(DIR "/b.csv", "wb");
    if (f) {
        fprintf(f, "a\n%.*s\n%s\n", CSV_MAX_LINE, line, line);
        fclose(f);
    }
    CFT_REQUIRE(t, csv_open(&r, DIR "/b.csv", NULL, err, sizeof err) == 0, "%s", err);
    CFT_CHECK(t, csv_next(&r, err, sizeof err) == 1 && strlen(csv_text(&r, 0)) == CSV_MAX_LINE,
              "a line of the longest length: %s", err);
    got = csv_next(&r, err, sizeof err);
    CFT_CHECK(t, got < 0 && strstr(err, "b.csv:3: line longer than"), "too long: %d %s", got, err);
    csv_close(&r);
    f = fopen(DIR "/c.csv", "wb");
    if (f) {
        fwrite("a,b\n1,2\n3\0,4\n", 1, 13, f);
        fclose(f);
    }
    CFT_REQUIRE(t, csv_open(&r, DIR "/c.csv", NULL, err, sizeof err) == 0, "%s", err);
    CFT_CHECK(t, csv_next(&r, err, sizeof err) == 1, "c row 1");
    CFT_CHECK(t, csv_next(&r, err, sizeof err) < 0 && strstr(err, "c.csv:3: NUL byte"), "%s", err);
    csv_close(&r);
    cft_write_text(DIR "/d.csv", "1,2,3\n4,5,6,7\n");
    CFT_REQUIRE(t, csv_open(&r, DIR "/d.csv", "i,j,k", err, sizeof err) == 0, "%s", err);
    CFT_CHECK(t, csv_next(&r, err, sizeof err) == 1 && r.line == 1 && !strcmp(csv_text(&r, 2), "3"),
              "given header: data from line 1");
    CFT_CHECK(t, csv_next(&r, err, sizeof err) < 0 && strstr(err, "d.csv:2: 4 fields, the header has 3"),
              "%s", err);
    csv_close(&r);
    CFT_CHECK(t, csv_open(&r, DIR "/none.csv", NULL, err, sizeof err) < 0 && strstr(err, "cannot open"),
              "missing file");
}

void suite_score(cft *t)
{
    cft_run(t, "score/paper_table_scores_all", CFT_QUICK, test_paper_table_scores_all);
    cft_run(t, "score/flipped_cell", CFT_QUICK, test_flipped_cell);
    cft_run(t, "score/both_only_where_simultaneous", CFT_QUICK, test_both_only_where_simultaneous);
    cft_run(t, "score/missing_and_outside", CFT_QUICK, test_missing_and_outside);
    cft_run(t, "score/bad_input_exits_2", CFT_QUICK, test_bad_input_exits_2);
    cft_run(t, "score/crossover_rule", CFT_QUICK, test_crossover_rule);
    cft_run(t, "score/counts", CFT_QUICK, test_counts);
    cft_run(t, "score/json", CFT_QUICK, test_json);
    cft_run(t, "score/landed_golden", CFT_QUICK, test_landed_golden);
    cft_run(t, "score/paper_data", CFT_QUICK, test_paper_data);
    cft_run(t, "score/csv_reader", CFT_QUICK, test_csv_reader);
}
