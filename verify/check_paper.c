/* check_paper.c - suite "paper": make paper's ledger (ledger.h) and what it is built on.
 *
 * The claims' rules (paper.c) on hand-made numbers: each rule says reproduced, partly and not
 * reproduced where its words say so. The fit (paper_fit.c): an exact quadratic recovered with
 * standard errors ~ 0; a four-point set with a known residual against the coefficients, standard
 * errors, RMS and R^2 worked out by hand. The boundary (paper_phase.c) on a hand-made phase
 * table: a clean step, a step across a "both", a reversal. The ledger through the real CLI on a
 * tiny fixture directory written here; the presets' ledgers side by side on two hand-made
 * ledgers. And docs/reproduction.md: it must be exactly its
 * template expanded with the committed ledger (docs/paper/), so it cannot drift from what the
 * code computed. Scratch: CFT_TMP/paper. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "ledger.h"
#include "paper.h"
#include "paper_fit.h"
#include "paper_phase.h"
#include "runner.h"
#include "util.h"
#include "xml_check.h"

#define DIR CFT_TMP "/paper"
#define BIG (1 << 20)

static char text[BIG], other[BIG];

static const paper_claim *claim(const char *id)
{
    int i;
    for (i = 0; i < paper_claim_count; i++)
        if (!strcmp(paper_claims[i].id, id)) return &paper_claims[i];
    return NULL;
}

static paper_verdict verdict(const char *id, const paper_measured *m)
{
    char measured[1024];
    const paper_claim *c = claim(id);
    return c ? c->verdict(m, measured, (int)sizeof measured) : (paper_verdict)-1;
}

static void test_rules_counts(cft *t)
{
    paper_measured m;
    memset(&m, 0, sizeof m);
    CFT_CHECK(t, verdict("counts", &m) == PAPER_NOT_REPRODUCED, "no films: not reproduced");
    m.counts_have[0] = m.counts_have[1] = m.counts_have[2] = 1;
    m.count[0] = 9, m.count[1] = 7, m.count[2] = 6;
    m.mean_width[0] = 3.5, m.mean_width[1] = 4.3, m.mean_width[2] = 5.0;
    CFT_CHECK(t, verdict("counts", &m) == PAPER_REPRODUCED, "9/7/6: reproduced");
    CFT_CHECK(t, verdict("counts_fewer_wider", &m) == PAPER_REPRODUCED, "fewer and wider");
    m.count[0] = 11, m.count[2] = 7; /* off by 3 */
    CFT_CHECK(t, verdict("counts", &m) == PAPER_PARTLY, "off by 3: partly");
    m.count[1] = 8; /* off by 4 */
    CFT_CHECK(t, verdict("counts", &m) == PAPER_NOT_REPRODUCED, "off by 4: not");
    m.count[0] = 9, m.count[1] = 7, m.count[2] = 6, m.mean_width[2] = 4.0;
    CFT_CHECK(t, verdict("counts_fewer_wider", &m) == PAPER_PARTLY, "fewer, not wider: partly");
    m.count[2] = 7;
    CFT_CHECK(t, verdict("counts_fewer_wider", &m) == PAPER_NOT_REPRODUCED, "neither: not");
}

static void test_rules_times(cft *t)
{
    paper_measured m;
    int k;
    memset(&m, 0, sizeof m);
    for (k = 0; k < PAPER_TP_TDS; k++) {
        m.fit[k].ok = 1, m.fit[k].n = 6, m.fit[k].r2 = 0.96;
        m.tp_points[k] = 6, m.tp_steps[k] = 5, m.tp_rising[k] = 5;
        m.tp_first[k] = 10, m.tp_last[k] = 20;
    }
    CFT_CHECK(t, verdict("peel_time_fit", &m) == PAPER_REPRODUCED, "R^2 0.96 at both");
    CFT_CHECK(t, verdict("peel_time_rises", &m) == PAPER_REPRODUCED, "never falls");
    m.fit[1].r2 = 0.9;
    CFT_CHECK(t, verdict("peel_time_fit", &m) == PAPER_PARTLY, "R^2 0.9: partly");
    m.fit[1].r2 = 0.79;
    CFT_CHECK(t, verdict("peel_time_fit", &m) == PAPER_NOT_REPRODUCED, "R^2 0.79: not");
    m.fit[1].r2 = 0.99, m.fit[1].n = 3;
    CFT_CHECK(t, verdict("peel_time_fit", &m) == PAPER_NOT_REPRODUCED, "3 points: no residual");
    m.tp_rising[0] = 4; /* 4 of 5 >= 2/3 */
    CFT_CHECK(t, verdict("peel_time_rises", &m) == PAPER_PARTLY, "4 of 5 steps: partly");
    m.tp_rising[0] = 3; /* 3 of 5 < 2/3 */
    CFT_CHECK(t, verdict("peel_time_rises", &m) == PAPER_NOT_REPRODUCED, "3 of 5 steps: not");
    m.tp_rising[0] = 5, m.tp_last[1] = 10;
    CFT_CHECK(t, verdict("peel_time_rises", &m) == PAPER_NOT_REPRODUCED, "ends no higher: not");
    m.tp_common = 4, m.tp_above = 4;
    CFT_CHECK(t, verdict("peel_time_order", &m) == PAPER_REPRODUCED, "80 above 1 everywhere");
    m.tp_above = 3;
    CFT_CHECK(t, verdict("peel_time_order", &m) == PAPER_PARTLY, "3 of 4: partly");
    m.tp_above = 2;
    CFT_CHECK(t, verdict("peel_time_order", &m) == PAPER_NOT_REPRODUCED, "half: not");
    m.tc_points = 3, m.tc_min = 9, m.tc_max = 9.9, m.tc_mean = 9.5; /* spread 9.5% */
    CFT_CHECK(t, verdict("crack_time_flat", &m) == PAPER_REPRODUCED, "spread 9.5%%");
    m.tc_max = 11; /* 21% */
    CFT_CHECK(t, verdict("crack_time_flat", &m) == PAPER_PARTLY, "spread 21%%: partly");
    m.tc_max = 12; /* 31.6% */
    CFT_CHECK(t, verdict("crack_time_flat", &m) == PAPER_NOT_REPRODUCED, "spread 32%%: not");
    m.tc_max = 9.9, m.tc_points = 2;
    CFT_CHECK(t, verdict("crack_time_flat", &m) == PAPER_NOT_REPRODUCED, "2 points: not");
}

static void test_rules_phase_and_slip(cft *t)
{
    paper_measured m;
    memset(&m, 0, sizeof m);
    m.phase_have = 1, m.phase_peel = 10, m.phase_crack = 10, m.phase_columns = 8;
    m.phase_bounded = 6; /* 75% */
    CFT_CHECK(t, verdict("phase_regions", &m) == PAPER_REPRODUCED, "6 of 8 bounded");
    m.phase_bounded = 5;
    CFT_CHECK(t, verdict("phase_regions", &m) == PAPER_PARTLY, "5 of 8: partly");
    m.phase_peel = 0;
    CFT_CHECK(t, verdict("phase_regions", &m) == PAPER_NOT_REPRODUCED, "no peel: not");
    m.td_rows_single = 0, m.td_rows_changing = 2;
    CFT_CHECK(t, verdict("phase_transition_td", &m) == PAPER_PARTLY, "changes, not once: partly");
    m.td_rows_single = 1;
    CFT_CHECK(t, verdict("phase_transition_td", &m) == PAPER_REPRODUCED, "one row steps once");
    m.table_have = 1, m.table_present = 640, m.table_agree = 608; /* 95% */
    CFT_CHECK(t, verdict("slip_table", &m) == PAPER_REPRODUCED, "608 of 640");
    m.table_agree = 607;
    CFT_CHECK(t, verdict("slip_table", &m) == PAPER_PARTLY, "607 of 640: partly");
    m.table_agree = 479; /* below 75% */
    CFT_CHECK(t, verdict("slip_table", &m) == PAPER_NOT_REPRODUCED, "479 of 640: not");
    m.cross_have[0] = m.cross_have[1] = 1;
    m.cross_single[0] = m.cross_single[1] = 1;
    m.cross_inside[0] = m.cross_inside[1] = 1;
    CFT_CHECK(t, verdict("slip_crossover", &m) == PAPER_REPRODUCED, "both inside");
    CFT_CHECK(t, verdict("phase_transition_s2", &m) == PAPER_REPRODUCED, "both single");
    m.cross_inside[1] = 0;
    m.cross_low[0] = 0.035, m.cross_high[0] = 0.045, m.cross_low[1] = 0.04, m.cross_high[1] = 0.045;
    CFT_CHECK(t, verdict("slip_crossover", &m) == PAPER_PARTLY, "slip lower: partly");
    m.cross_low[1] = 0.035;
    CFT_CHECK(t, verdict("slip_crossover", &m) == PAPER_NOT_REPRODUCED, "slip moves nothing: not");
    m.cross_single[1] = 0;
    CFT_CHECK(t, verdict("phase_transition_s2", &m) == PAPER_PARTLY, "one single: partly");
    m.sat_have = 1, m.sat_runs = 3, m.sat_same_counts = 1, m.sat_same_state = 0;
    CFT_CHECK(t, verdict("phase_saturation", &m) == PAPER_PARTLY, "same counts only: partly");
    m.check_runs = 4, m.check_agree = 3, m.check_results = 3;
    CFT_CHECK(t, verdict("fast_solver", &m) == PAPER_NOT_REPRODUCED, "3 of 4 agree: not");
    m.check_results = 4;
    CFT_CHECK(t, verdict("fast_solver", &m) == PAPER_PARTLY,
              "3 of 4 histories, 4 of 4 outcomes: partly");
    m.check_agree = 4;
    CFT_CHECK(t, verdict("fast_solver", &m) == PAPER_REPRODUCED, "4 of 4");
    m.check_runs = 0, m.check_agree = 0, m.check_results = 0;
    CFT_CHECK(t, verdict("fast_solver", &m) == PAPER_NOT_REPRODUCED, "none compared: not");
}

static void test_rules_stages(cft *t)
{
    paper_measured m;
    memset(&m, 0, sizeof m);
    m.crack_have = 1, m.crack_outcome = PAPER_CRACK, m.gap_first = 0.01, m.gap_dried = 0.03;
    CFT_CHECK(t, verdict("stages_crack", &m) == PAPER_REPRODUCED, "gap widens");
    m.gap_dried = 0.01;
    CFT_CHECK(t, verdict("stages_crack", &m) == PAPER_PARTLY, "gap does not widen: partly");
    m.crack_outcome = PAPER_PEEL;
    CFT_CHECK(t, verdict("stages_crack", &m) == PAPER_NOT_REPRODUCED, "peels: not");
    m.peel_have = 1, m.peel_outcome = PAPER_PEEL, m.peel_t_peel = 27, m.peel_first_break = 3;
    m.peel_t_crack = 0, m.peel_max_slip = 0.001;
    CFT_CHECK(t, verdict("stages_peel", &m) == PAPER_REPRODUCED, "peel after a started crack");
    m.peel_max_slip = 0.02;
    CFT_CHECK(t, verdict("stages_peel", &m) == PAPER_PARTLY, "slides: partly");
    m.peel_max_slip = 0.001, m.peel_t_crack = 20;
    CFT_CHECK(t, verdict("stages_peel", &m) == PAPER_PARTLY, "cracks through first: partly");
    m.taper_cracks = 10, m.taper_down = 6, m.taper_up = 4, m.taper_matched = 8;
    CFT_CHECK(t, verdict("crack_taper", &m) == PAPER_REPRODUCED, "both ways, 8 of 10 match");
    m.taper_matched = 7;
    CFT_CHECK(t, verdict("crack_taper", &m) == PAPER_PARTLY, "7 of 10 match: partly");
    m.taper_up = 0, m.taper_down = 10, m.taper_matched = 10;
    CFT_CHECK(t, verdict("crack_taper", &m) == PAPER_PARTLY, "one way only: partly");
}

static void test_fit_exact(cft *t)
{
    double x[10], y[10];
    paper_fit f;
    int i;
    for (i = 0; i < 10; i++) {
        x[i] = 0.02 * (i + 1);
        y[i] = 2 - 30 * x[i] + 400 * x[i] * x[i];
    }
    paper_fit_quadratic(x, y, 10, &f);
    CFT_REQUIRE(t, f.ok, "fit failed");
    CFT_CHECK(t, fabs(f.coef[0] - 2) < 1e-9 && fabs(f.coef[1] + 30) < 1e-8 &&
              fabs(f.coef[2] - 400) < 1e-7, "coefficients %.17g %.17g %.17g", f.coef[0],
              f.coef[1], f.coef[2]);
    CFT_CHECK(t, f.se[0] < 1e-9 && f.se[1] < 1e-7 && f.se[2] < 1e-6, "standard errors %g %g %g",
              f.se[0], f.se[1], f.se[2]);
    CFT_CHECK(t, f.rms < 1e-12 && fabs(f.r2 - 1) < 1e-12, "rms %g r2 %.17g", f.rms, f.r2);
}

/* x = -1, 0, 1, 2, y = 1 + x + x^2 plus 0.5 (-1, 3, -3, 1), the one residual direction
 * orthogonal to 1, x and x^2 at these points: the fit is exactly 1 + x + x^2, RSS = 5,
 * s^2 = 5, (X^T X)^-1 has the diagonal 44/80, 36/80, 20/80 (X^T X = [4 2 6; 2 6 8; 6 8 18],
 * determinant 80), so the standard errors are sqrt(2.75), 1.5, sqrt(1.25); RMS sqrt(5/4);
 * TSS 29 (mean 3), R^2 = 24/29. */
static void test_fit_by_hand(cft *t)
{
    const double x[4] = {-1, 0, 1, 2}, y[4] = {0.5, 2.5, 1.5, 7.5};
    paper_fit f;
    paper_fit_quadratic(x, y, 4, &f);
    CFT_REQUIRE(t, f.ok, "fit failed");
    CFT_CHECK(t, fabs(f.coef[0] - 1) < 1e-12 && fabs(f.coef[1] - 1) < 1e-12 &&
              fabs(f.coef[2] - 1) < 1e-12, "coefficients %.17g %.17g %.17g", f.coef[0],
              f.coef[1], f.coef[2]);
    CFT_CHECK(t, fabs(f.se[0] - sqrt(2.75)) < 1e-12 && fabs(f.se[1] - 1.5) < 1e-12 &&
              fabs(f.se[2] - sqrt(1.25)) < 1e-12, "standard errors %.17g %.17g %.17g", f.se[0],
              f.se[1], f.se[2]);
    CFT_CHECK(t, fabs(f.rms - sqrt(1.25)) < 1e-12, "rms %.17g", f.rms);
    CFT_CHECK(t, fabs(f.r2 - 24.0 / 29.0) < 1e-12, "r2 %.17g", f.r2);
    paper_fit_quadratic(x, y, 2, &f);
    CFT_CHECK(t, !f.ok, "2 points cannot be fitted");
}

/* t_d = 1: p p c c (boundary 0.05); t_d = 10: p b c c (the both passed over: 0.04); t_d = 20:
 * c p c c (a step back, then one step: no boundary). Row S2 = 0.02: p, p, c (one step in t_d);
 * row 0.04: p, b, p (no change). Added out of order: S2 must come out increasing. */
static void test_boundary(cft *t)
{
    static phase_grid g;
    static const int td[3] = {1, 10, 20};
    static const struct { double S2; int td; unsigned o; } cells[] = {
        {0.06, 1, PAPER_CRACK}, {0.02, 1, PAPER_PEEL}, {0.08, 1, PAPER_CRACK}, {0.04, 1, PAPER_PEEL},
        {0.02, 10, PAPER_PEEL}, {0.04, 10, PAPER_BOTH}, {0.06, 10, PAPER_CRACK}, {0.08, 10, PAPER_CRACK},
        {0.02, 20, PAPER_CRACK}, {0.04, 20, PAPER_PEEL}, {0.06, 20, PAPER_CRACK}, {0.08, 20, PAPER_CRACK},
        {0.04, 5, PAPER_PEEL} /* not a column: ignored */};
    phase_walk w;
    double b = -1;
    size_t i;
    phase_init(&g, td, 3);
    for (i = 0; i < sizeof cells / sizeof cells[0]; i++)
        CFT_REQUIRE(t, phase_add(&g, 0, cells[i].S2, cells[i].td, cells[i].o) == 0, "add %zu", i);
    CFT_REQUIRE(t, g.nS2 == 4 && g.S2[0] == 0.02 && g.S2[3] == 0.08, "S2 rows %d", g.nS2);
    CFT_CHECK(t, phase_boundary(&g, 0, 0, &b) && fabs(b - 0.05) < 1e-15, "t_d = 1: %g", b);
    CFT_CHECK(t, phase_boundary(&g, 0, 1, &b) && fabs(b - 0.04) < 1e-15, "t_d = 10: %g", b);
    CFT_CHECK(t, !phase_boundary(&g, 0, 2, &b), "t_d = 20 has a step back");
    CFT_CHECK(t, !phase_boundary(&g, 1, 0, &b), "no slip: empty, no boundary");
    phase_walk_row(&g, 0, 0, &w);
    CFT_CHECK(t, w.steps == 1 && !w.reversals && w.low == 10 && w.high == 20, "row 0.02: %d %d %g %g",
              w.steps, w.reversals, w.low, w.high);
    phase_walk_row(&g, 0, 1, &w);
    CFT_CHECK(t, w.steps == 0 && w.reversals == 0, "row 0.04: %d %d", w.steps, w.reversals);
}

static void fresh(void) { (void)cft_fresh_dir(DIR); }

static int put(const char *path, const char *content) { return cft_write_text(path, content); }

static long slurp(const char *path, char *b) { return cft_slurp(path, b, BIG); }

static int cli(const char *args) { return cft_cli(DIR, args); }

/* The ledger row of claim id in ledger.csv: its verdict field. */
static int csv_verdict(const char *csv, const char *id, char *out, size_t n)
{
    char key[96];
    const char *p;
    snprintf(key, sizeof key, ",\"%s\",", id);
    if (!(p = strstr(csv, key))) return -1;
    p = strchr(p + strlen(key), ',');
    if (!p || p[1] != '"') return -1;
    p += 2;
    snprintf(out, n, "%.*s", (int)strcspn(p, "\""), p);
    return 0;
}

/* A fixture with two sweeps only: the t_d = 1 cross-overs (slip 0.06-0.065 inside the paper's,
 * no slip 0.06-0.065 outside 0.065-0.07) and six Fig. 4 points per t_d on a quadratic. */
static void test_ledger_fixture(cft *t)
{
    static const char cross[] =
        "run,vth,S2,status,outcome,t_crack,t_peel,t_hcrack,breaks,pieces,cracks_top,"
        "cracks_through,cracks_half,cracks_pieces,steps,updates,hash,scene_id\n"
        "0,1e-4,0.055,ok,peel,0,7,0,1,1,0,0,0,0,7,1,0x1,0x1\n"
        "1,1e-4,0.06,ok,peel,0,7,0,1,1,0,0,0,0,7,1,0x1,0x1\n"
        "2,1e-4,0.065,ok,crack,9,0,0,1,1,1,1,1,1,9,1,0x1,0x1\n"
        "3,inf,0.055,ok,peel,0,7,0,1,1,0,0,0,0,7,1,0x1,0x1\n"
        "4,inf,0.06,ok,peel,0,7,0,1,1,0,0,0,0,7,1,0x1,0x1\n"
        "5,inf,0.065,ok,crack,9,0,0,1,1,1,1,1,1,9,1,0x1,0x1\n";
    /* t_d 1 and 40, S2 0.03 and 0.05: with slip p -> c in both columns, without slip all crack */
    static const char phase[] =
        "run,vth,S2,td,status,outcome,t_crack,t_peel,t_hcrack,breaks,pieces,cracks_top,"
        "cracks_through,cracks_half,cracks_pieces,steps,updates,hash,scene_id\n"
        "0,1e-4,0.03,1,ok,peel,0,7,0,1,1,0,0,0,0,7,1,0x1,0x1\n"
        "1,1e-4,0.03,40,ok,peel,0,7,0,1,1,0,0,0,0,7,1,0x1,0x1\n"
        "2,1e-4,0.05,1,ok,crack,9,0,0,1,1,1,1,1,1,9,1,0x1,0x1\n"
        "3,1e-4,0.05,40,ok,crack,9,0,0,1,1,1,1,1,1,9,1,0x1,0x1\n"
        "4,inf,0.03,1,ok,crack,9,0,0,1,1,1,1,1,1,9,1,0x1,0x1\n"
        "5,inf,0.03,40,ok,crack,9,0,0,1,1,1,1,1,1,9,1,0x1,0x1\n"
        "6,inf,0.05,1,ok,crack,9,0,0,1,1,1,1,1,1,9,1,0x1,0x1\n"
        "7,inf,0.05,40,ok,crack,9,0,0,1,1,1,1,1,1,9,1,0x1,0x1\n";
    static const char spec[] = "L = 20\nH = 8\nS1 = 0.1\ntd = 1\nvth = 1e-4, inf\n"
                               "S2 = 0.055, 0.06, 0.065\n";
    char csv_text[256], v[64];
    FILE *f;
    int i, k, rows = 0;
    fresh();
    mkdir(DIR "/fx", 0777);
    mkdir(DIR "/fx/specs", 0777);
    mkdir(DIR "/fx/sweeps", 0777);
    mkdir(DIR "/fx/sweeps/crossover", 0777);
    mkdir(DIR "/fx/sweeps/peeltime", 0777);
    mkdir(DIR "/fx/sweeps/phase", 0777);
    CFT_REQUIRE(t, put(DIR "/fx/sweeps/crossover/results.csv", cross) == 0 &&
                   put(DIR "/fx/specs/crossover.spec", spec) == 0 &&
                   put(DIR "/fx/sweeps/phase/results.csv", phase) == 0, "cannot write the fixture");
    f = fopen(DIR "/fx/sweeps/peeltime/results.csv", "w");
    CFT_REQUIRE(t, f != NULL, "cannot write peeltime");
    fputs("run,td,S2,status,outcome,t_crack,t_peel,t_hcrack,breaks,pieces,cracks_top,"
          "cracks_through,cracks_half,cracks_pieces,steps,updates,hash,scene_id\n", f);
    for (k = 0; k < 2; k++)
        for (i = 0; i < 6; i++) {
            const double S2 = 0.02 + 0.01 * i, tp = (k ? 100 : 10) + 1000 * S2 * S2;
            fprintf(f, "%d,%d,%g,ok,peel,0,%.17g,0,1,1,0,0,0,0,1,1,0x1,0x1\n", rows++,
                    k ? 80 : 1, S2, tp);
        }
    fclose(f);
    CFT_REQUIRE(t, cli("ledger " DIR "/fx --preset paper/lead.scene") == 0, "ledger failed: %s",
                (slurp(DIR "/stderr.txt", text), text));
    CFT_REQUIRE(t, slurp(DIR "/fx/ledger.csv", text) > 0, "no ledger.csv");
    for (i = 0, rows = 0; text[i]; i++) rows += text[i] == '\n';
    CFT_CHECK(t, rows == paper_claim_count + 1, "%d lines for %d claims", rows, paper_claim_count);
    CFT_CHECK(t, csv_verdict(text, "phase_transition_s2", v, sizeof v) == 0 &&
              !strcmp(v, "reproduced"), "phase_transition_s2: %s", v);
    CFT_CHECK(t, csv_verdict(text, "slip_crossover", v, sizeof v) == 0 &&
              !strcmp(v, "not reproduced"), "slip_crossover (no slip outside, slip not lower): %s", v);
    CFT_CHECK(t, csv_verdict(text, "peel_time_fit", v, sizeof v) == 0 && !strcmp(v, "reproduced"),
              "peel_time_fit on a quadratic: %s", v);
    CFT_CHECK(t, csv_verdict(text, "peel_time_order", v, sizeof v) == 0 &&
              !strcmp(v, "reproduced"), "peel_time_order: %s", v);
    CFT_CHECK(t, csv_verdict(text, "counts", v, sizeof v) == 0 && !strcmp(v, "not reproduced"),
              "counts without films: %s", v);
    CFT_REQUIRE(t, slurp(DIR "/fx/ledger.md", other) > 0, "no ledger.md");
    CFT_CHECK(t, strstr(other, "| `counts` |") && strstr(other, "no data"), "ledger.md rows");
    CFT_REQUIRE(t, slurp(DIR "/fx/tables.md", other) > 0, "no tables.md");
    snprintf(csv_text, sizeof csv_text, "| 1 | 6 | 10 ± ");
    CFT_CHECK(t, strstr(other, csv_text) != NULL, "fit row of t_d = 1 (A = 10, se ~ 0)");
    CFT_CHECK(t, cli("ledger " DIR "/fx") == 1, "no --preset: usage error");
    CFT_REQUIRE(t, slurp(DIR "/fx/phase.svg", other) > 0, "no phase.svg");
    CFT_CHECK(t, xml_well_formed(other, csv_text, sizeof csv_text) == 0, "phase.svg: %s", csv_text);
    CFT_CHECK(t, xml_count(other, "rect", "cell") == 2 * 2 * 2, "phase.svg: %d cells, want 8",
              xml_count(other, "rect", "cell"));
    CFT_CHECK(t, xml_count(other, "polyline", "boundary") == 1, "phase.svg: %d boundary lines "
              "(slip: a step in both columns; no slip: none)", xml_count(other, "polyline", "boundary"));
    CFT_CHECK(t, csv_verdict(text, "phase_regions", v, sizeof v) == 0 && !strcmp(v, "partly"),
              "phase_regions (2 of 4 columns bounded): %s", v);
    CFT_REQUIRE(t, slurp(DIR "/fx/peeltime.svg", other) > 0, "no peeltime.svg");
    CFT_CHECK(t, xml_well_formed(other, csv_text, sizeof csv_text) == 0, "peeltime.svg: %s", csv_text);
    CFT_CHECK(t, xml_count(other, "circle", "tp") == 12 && xml_count(other, "polyline", "fit") == 2,
              "peeltime.svg: %d points, %d fits", xml_count(other, "circle", "tp"),
              xml_count(other, "polyline", "fit"));
}

/* The presets side by side (ledger_combine.c) on two hand-made ledgers: the second lists the
 * claims in another order and lacks one; a doubled quote is one quote; a row that is not a
 * ledger row is an error that leaves the combined ledger written before as it was. */
static void test_ledger_combine(cft *t)
{
    static const char hdr[] = "preset,claim,where,verdict,measured,paper_says,rule,command\n";
    static const char one[] =
        "\"scenes/a.scene\",\"counts\",\"Fig. 3\",\"reproduced\",\"9 / 7 / 6\",\"9, 7 and 6 "
        "\"\"cracks\"\"\",\"r\",\"c\"\n"
        "\"scenes/a.scene\",\"slip_table\",\"table\",\"partly\",\"80%\",\"the table\",\"r\",\"c\"\n";
    static const char two[] =
        "\"scenes/b.scene\",\"slip_table\",\"table\",\"reproduced\",\"96%\",\"the table\",\"r\","
        "\"c\"\n";
    int i, rows;
    fresh();
    mkdir(DIR "/cmb", 0777);
    mkdir(DIR "/cmb/a", 0777);
    mkdir(DIR "/cmb/b", 0777);
    mkdir(DIR "/cmb/bad", 0777);
    snprintf(text, BIG, "%s%s", hdr, one);
    snprintf(other, BIG, "%s%s", hdr, two);
    CFT_REQUIRE(t, put(DIR "/cmb/a/ledger.csv", text) == 0 &&
                   put(DIR "/cmb/b/ledger.csv", other) == 0, "cannot write the fixture");
    snprintf(text, BIG, "%s\"scenes/c.scene\",\"counts\",\"Fig. 3\",\"partly\n", hdr);
    CFT_REQUIRE(t, put(DIR "/cmb/bad/ledger.csv", text) == 0, "cannot write the fixture");
    CFT_REQUIRE(t, cli("ledger --combine " DIR "/cmb a b") == 0, "combine failed: %s",
                (slurp(DIR "/stderr.txt", text), text));
    CFT_REQUIRE(t, slurp(DIR "/cmb/ledger.md", text) > 0, "no ledger.md");
    CFT_CHECK(t, strstr(text, "| claim | where | the paper says | `scenes/a.scene` | "
                              "`scenes/b.scene` |\n|---|---|---|---|---|\n") != NULL,
              "the header names both presets:\n%s", text);
    CFT_CHECK(t, strstr(text, "| `counts` | Fig. 3 | 9, 7 and 6 \"cracks\" | **reproduced**: "
                              "9 / 7 / 6 | (not in this ledger) |\n") != NULL,
              "counts: a's verdict, none from b:\n%s", text);
    CFT_CHECK(t, strstr(text, "| `slip_table` | table | the table | **partly**: 80% | "
                              "**reproduced**: 96% |\n") != NULL,
              "slip_table matched by id across the orders:\n%s", text);
    CFT_CHECK(t, strstr(text, "- `scenes/a.scene` (a/ledger.md): 1 reproduced, 1 partly, 0 not "
                              "reproduced\n- `scenes/b.scene` (b/ledger.md): 1 reproduced, 0 "
                              "partly, 0 not reproduced\n") != NULL, "the tallies:\n%s", text);
    CFT_REQUIRE(t, slurp(DIR "/cmb/ledger.csv", other) > 0, "no ledger.csv");
    for (i = 0, rows = 0; other[i]; i++) rows += other[i] == '\n';
    CFT_CHECK(t, rows == 4 && !strncmp(other, hdr, strlen(hdr)) &&
              strstr(other + 1, "preset,") == NULL, "ledger.csv: one header, 3 rows:\n%s", other);
    CFT_CHECK(t, strstr(other, "\"9, 7 and 6 \"\"cracks\"\"\"") != NULL,
              "ledger.csv: the quote doubled again:\n%s", other);
    CFT_CHECK(t, cli("ledger --combine " DIR "/cmb a bad") == 2, "a broken row: input error");
    CFT_CHECK(t, slurp(DIR "/stderr.txt", other) > 0 && strstr(other, "bad/ledger.csv:2:"),
              "the error names the file and line: %s", other);
    CFT_CHECK(t, slurp(DIR "/cmb/ledger.md", other) > 0 && !strcmp(text, other),
              "a failed combine keeps the ledger.md written before");
    CFT_CHECK(t, cli("ledger --combine " DIR "/cmb a missing") == 2, "a missing ledger: error");
}

/* docs/reproduction.md must be its template expanded with docs/paper/ (make paper-docs). */
static void test_reproduction_doc(cft *t)
{
    fresh();
    CFT_REQUIRE(t, cli("ledger --expand docs/reproduction.md.in docs/paper") == 0,
                "expansion failed: %s", (slurp(DIR "/stderr.txt", text), text));
    CFT_REQUIRE(t, slurp(DIR "/stdout.txt", text) > 0, "empty expansion");
    CFT_REQUIRE(t, slurp("docs/reproduction.md", other) > 0, "no docs/reproduction.md");
    CFT_CHECK(t, !strcmp(text, other), "docs/reproduction.md differs from its template expanded "
              "with docs/paper/: run make paper-docs (or fix the template)");
}

void suite_paper(cft *t)
{
    cft_run(t, "paper/rules_counts", CFT_QUICK, test_rules_counts);
    cft_run(t, "paper/rules_times", CFT_QUICK, test_rules_times);
    cft_run(t, "paper/rules_phase_and_slip", CFT_QUICK, test_rules_phase_and_slip);
    cft_run(t, "paper/rules_stages", CFT_QUICK, test_rules_stages);
    cft_run(t, "paper/fit_exact", CFT_QUICK, test_fit_exact);
    cft_run(t, "paper/fit_by_hand", CFT_QUICK, test_fit_by_hand);
    cft_run(t, "paper/boundary", CFT_QUICK, test_boundary);
    cft_run(t, "paper/ledger_fixture", CFT_QUICK, test_ledger_fixture);
    cft_run(t, "paper/ledger_combine", CFT_QUICK, test_ledger_combine);
    cft_run(t, "paper/reproduction_doc", CFT_QUICK, test_reproduction_doc);
}
