/* check_figures.c - suite "figures": the pictures and data files of `run --out` (run_files.h),
 * `strip`, merge's times.svg and phase.svg, --json and --progress, through the real CLI. Every
 * SVG must be well-formed XML (xml_check.h) and hold exactly the marks its data says: one
 * "broken" tick per broken spring, one "spring" line per intact one, one "slip" line per
 * displaced substrate node, one point per completion time. Scratch: CFT_TMP/figures. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>

#include "exit_codes.h"
#include "figure_times.h"
#include "json_check.h"
#include "runner.h"
#include "csv.h"
#include "scene_file.h"
#include "util.h"
#include "xml_check.h"

#define DIR CFT_TMP "/figures"
#define BIG (1 << 20)

static char text[BIG], other[BIG], json_text[BIG];

static void fresh(void) { (void)cft_fresh_dir(DIR); }

/* clayfilm ARGS with stdout/stderr to DIR/stdout.txt, DIR/stderr.txt; its exit code. */
static int cli(const char *args) { return cft_cli(DIR, args); }

static long slurp_to(const char *path, char *b) { return cft_slurp(path, b, BIG); }

static long slurp(const char *path) { return slurp_to(path, text); }

static int lines(const char *s) { return cft_count_lines(s); }

/* The SVG at path is well-formed; its text is left in `text`. */
static int svg_ok(cft *t, const char *path)
{
    char err[256];
    if (slurp(path) <= 0) {
        CFT_CHECK(t, 0, "%s: missing or empty", path);
        return 0;
    }
    if (xml_well_formed(text, err, sizeof err)) {
        CFT_CHECK(t, 0, "%s: not well-formed XML: %s", path, err);
        return 0;
    }
    CFT_CHECK(t, strstr(text, "<svg xmlns=\"http://www.w3.org/2000/svg\"") != NULL, "%s: no svg root", path);
    return 1;
}

static void test_xml_checker(cft *t)
{
    static const char *const good[] = {
        "<a/>", "<?xml version=\"1.0\"?>\n<a b='1' c=\"&amp;&#60;&#x3c;\"><!-- x --><b>t &lt;</b></a>\n"};
    static const char *const bad[] = {
        "", "<a>", "<a></b>", "<a/><b/>", "<a b=1/>", "<a b=\"1\" b=\"2\"/>", "<a>&nbsp;</a>",
        "<a>x & y</a>", "<a b=\"<\"/>", "text<a/>", "<a><b></a></b>", "<a b=\"1\"c=\"2\"/>",
        "<!DOCTYPE a><a/>", "<a><!-- x </a>"};
    char err[256];
    size_t i;
    for (i = 0; i < sizeof good / sizeof good[0]; i++)
        CFT_CHECK(t, xml_well_formed(good[i], err, sizeof err) == 0, "rejected %s: %s", good[i], err);
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++)
        CFT_CHECK(t, xml_well_formed(bad[i], err, sizeof err) != 0, "accepted '%s'", bad[i]);
    CFT_CHECK(t, xml_count("<g><line class=\"x\"/><line  class=\"y\"/><circle class=\"x\"/></g>",
                           "line", "x") == 1, "xml_count by tag and class");
    CFT_CHECK(t, xml_count("<g><line class=\"x\"/><circle class=\"x\"/></g>", NULL, "x") == 2,
              "xml_count by class");
}

static void test_json_checker(cft *t)
{
    static const char *const bad[] = {"", "[]", "{", "{\"a\":}", "{\"a\":1,}", "{\"a\":01}",
                                      "{\"a\":\"\\q\"}", "{\"a\":1} x", "{a:1}", "{\"a\":.5}"};
    json_doc d;
    char err[256], s[64];
    double v;
    size_t i;
    CFT_REQUIRE(t, json_parse("{\"a\": [1, -2.5e-3, {\"b\": null}], \"s\": \"x\\\"\\n\\u0041\", "
                              "\"n\": 0.1}", &d, err, sizeof err) == 0, "%s", err);
    CFT_CHECK(t, d.count == 3 && json_number(&d, "n", &v) == 0 && v == 0.1, "number member");
    CFT_CHECK(t, json_string(&d, "s", s, sizeof s) == 0 && !strcmp(s, "x\"\nA"), "string: %s", s);
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++)
        CFT_CHECK(t, json_parse(bad[i], &d, err, sizeof err) != 0, "accepted '%s'", bad[i]);
}

/* Count data rows of CSV text whose column `col` (0-based) equals `want`. */
static int csv_count(const char *csv, int col, const char *want)
{
    const char *p = strchr(csv, '\n');
    int n = 0;
    while (p && p[1]) {
        const char *f = p + 1;
        int c;
        for (c = 0; c < col && f; c++) {
            f = strchr(f, ',');
            if (f) f++;
        }
        if (f && !strncmp(f, want, strlen(want)) && (f[strlen(want)] == ',' || f[strlen(want)] == '\n'))
            n++;
        p = strchr(p + 1, '\n');
    }
    return n;
}

/* One run of the small scene with snapshots: every file, every picture, every count. */
static void test_run_files(cft *t)
{
    char err[256], path[256], outcome[64], scene_text[BIG / 16];
    static const int snaps[] = {0, 3, 5};
    json_doc d;
    double v;
    int breaks, springs, nodes, i;
    const char *p;
    cf_scene s;
    fresh();
    CFT_REQUIRE(t, cli("run scenes/small.scene --out " DIR "/out --snapshots 5,0,3,5 --json") == 0,
                "run failed");
    CFT_CHECK(t, slurp(DIR "/stderr.txt") == 0, "stderr of a non-tty run is not empty: %s", text);
    /* --json: stdout is one JSON object, the same as summary.json, and agrees with summary.txt */
    slurp_to(DIR "/stdout.txt", json_text); /* d points into json_text */
    CFT_REQUIRE(t, json_parse(json_text, &d, err, sizeof err) == 0, "stdout JSON: %s\n%s", err,
                json_text);
    slurp_to(DIR "/out/summary.json", other);
    CFT_CHECK(t, !strcmp(json_text, other), "summary.json differs from --json stdout");
    CFT_REQUIRE(t, json_number(&d, "breaks", &v) == 0, "no breaks number");
    breaks = (int)v;
    CFT_CHECK(t, json_string(&d, "outcome", outcome, sizeof outcome) == 0 &&
                     json_string(&d, "scene", path, sizeof path) == 0 &&
                     !strcmp(path, "scenes/small.scene"), "outcome/scene strings");
    slurp(DIR "/out/summary.txt");
    snprintf(path, sizeof path, "\nbreaks: %d\n", breaks);
    CFT_CHECK(t, strstr(text, path) != NULL, "summary.txt disagrees with the JSON breaks");
    snprintf(path, sizeof path, "\noutcome: %s\n", outcome);
    CFT_CHECK(t, strstr(text, path) != NULL, "summary.txt disagrees with the JSON outcome");
    CFT_CHECK(t, json_number(&d, "updates", &v) == 0 && (p = strstr(text, "\nupdates: ")) &&
                     v == strtod(p + 10, NULL), "updates: JSON and summary.txt differ");
    /* nodes.csv and springs.csv: headers, row counts, broken springs = breaks = events.csv */
    cf_scene_default(&s);
    CFT_REQUIRE(t, scene_load("scenes/small.scene", &s, err, sizeof err) == 0, "%s", err);
    nodes = (s.H + 1) * s.L;
    springs = s.H * (s.L - 1) + s.H * s.L;
    slurp(DIR "/out/nodes.csv");
    CFT_CHECK(t, !strncmp(text, "index,row,column,x,y\n", 21) && lines(text) == nodes + 1,
              "nodes.csv: %d lines for %d nodes", lines(text), nodes);
    slurp(DIR "/out/springs.csv");
    CFT_CHECK(t, !strncmp(text, "index,kind,a,b,natural,length,strain,broken,break_timestep\n", 59) &&
                     lines(text) == springs + 1, "springs.csv: %d lines for %d springs",
              lines(text), springs);
    CFT_CHECK(t, csv_count(text, 7, "1") == breaks, "springs.csv: %d broken, summary %d",
              csv_count(text, 7, "1"), breaks);
    CFT_CHECK(t, csv_count(text, 1, "a") == s.L, "springs.csv: adhesion springs");
    slurp_to(DIR "/out/events.csv", other);
    for (p = strchr(other, '\n'); p && p[1]; p = strchr(p + 1, '\n')) {
        int step, spring;
        const char *row = text; /* springs.csv line spring + 2 starts after newline spring + 1 */
        if (sscanf(p + 1, "%d,%*c,%d", &step, &spring) != 2) continue;
        for (i = 0; i <= spring && row; i++) row = strchr(row + 1, '\n');
        int idx = -1, a, b, broken = 0, when = 0;
        char kind;
        double nat, len, strain;
        CFT_CHECK(t, row && sscanf(row + 1, "%d,%c,%d,%d,%lf,%lf,%lf,%d,%d", &idx, &kind, &a, &b, &nat,
                                   &len, &strain, &broken, &when) == 9 && idx == spring &&
                         broken == 1 && when == step,
                  "events.csv: spring %d broke at %d; springs.csv row: %d broken %d at %d", spring,
                  step, idx, broken, when);
    }
    /* %.17g: nodes.csv reads back to the very doubles of the same run done here */
    {
        cft_sim w;
        cf_sim *sim = cft_sim_open(&w, &s);
        int n = 0, same = 0;
        CFT_REQUIRE(t, sim && cf_run(sim) == CF_OK, "in-process run failed");
        slurp(DIR "/out/nodes.csv");
        for (p = strchr(text, '\n'); p && p[1] && n < nodes; p = strchr(p + 1, '\n'), n++) {
            double x, y;
            int idx, row, col;
            if (sscanf(p + 1, "%d,%d,%d,%lf,%lf", &idx, &row, &col, &x, &y) == 5 && idx == n &&
                row == n / s.L && col == n % s.L && x == cf_positions_x(sim)[n] &&
                y == cf_positions_y(sim)[n])
                same++;
        }
        CFT_CHECK(t, same == nodes, "nodes.csv: %d of %d positions read back exactly", same, nodes);
        cft_sim_close(&w);
    }
    slurp(DIR "/out/final.lammpstrj");
    snprintf(path, sizeof path, "ITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS ff ff ff\n", nodes);
    CFT_CHECK(t, !strncmp(text, "ITEM: TIMESTEP\n", 15) && strstr(text, path) &&
                     strstr(text, "ITEM: ATOMS id type x y z\n") && lines(text) == 9 + nodes,
              "final.lammpstrj: %.200s", text);
    /* final.svg: one tick per broken spring, one line per intact one, no slip (vth = inf) */
    if (svg_ok(t, DIR "/out/final.svg")) {
        CFT_CHECK(t, xml_count(text, "line", "broken") == breaks, "final.svg: %d broken marks, %d breaks",
                  xml_count(text, "line", "broken"), breaks);
        CFT_CHECK(t, xml_count(text, "line", "spring") == springs - breaks, "final.svg: intact springs");
        CFT_CHECK(t, xml_count(text, "line", "slip") == 0, "final.svg: slip marks without slip");
        CFT_CHECK(t, xml_count(text, "circle", "node") == nodes - s.L, "final.svg: nodes");
        CFT_CHECK(t, xml_count(text, "g", "legend") == 1 && strstr(text, "spring strain"), "legend");
        CFT_CHECK(t, !strstr(text, "substrate slip") && !xml_count(text, "line", "legend-slip"),
                  "final.svg: a slip legend in a picture without slip");
    }
    /* step_T.svg: the breaks of timesteps 1..T only */
    slurp_to(DIR "/out/events.csv", other);
    for (i = 0; i < 3; i++) {
        int want = 0, k;
        for (p = strchr(other, '\n'); p && p[1]; p = strchr(p + 1, '\n'))
            if (atoi(p + 1) <= snaps[i]) want++;
        snprintf(path, sizeof path, DIR "/out/step_%d.svg", snaps[i]);
        if (!svg_ok(t, path)) continue;
        k = xml_count(text, "line", "broken");
        CFT_CHECK(t, k == want, "%s: %d broken marks, events.csv says %d by then", path, k, want);
        snprintf(scene_text, sizeof scene_text, "timestep %d, %d broken springs", snaps[i], want);
        CFT_CHECK(t, strstr(text, scene_text) != NULL, "%s: caption lacks '%s'", path, scene_text);
    }
    CFT_CHECK(t, slurp(DIR "/out/step_1.svg") < 0, "a snapshot nobody asked for");
}

/* With slip on, the substrate nodes that moved get one slip line each. */
static void test_slip_marks(cft *t)
{
    int moved = 0, n = 0;
    const char *p;
    fresh();
    CFT_REQUIRE(t, cli("run scenes/small.scene --set vth=1e-4 --set stop=first --out " DIR "/out") == 0,
                "slip run failed");
    slurp(DIR "/out/nodes.csv");
    for (p = strchr(text, '\n'); p && p[1]; p = strchr(p + 1, '\n')) {
        int idx, row, col;
        double x, y;
        if (sscanf(p + 1, "%d,%d,%d,%lf,%lf", &idx, &row, &col, &x, &y) == 5 && row == 0) {
            moved += x != (double)col || y != 0.0;
            n++;
        }
    }
    CFT_CHECK(t, n == 12 && moved > 0, "slip run: %d of %d substrate nodes moved", moved, n);
    if (svg_ok(t, DIR "/out/final.svg")) {
        CFT_CHECK(t, xml_count(text, "line", "slip") == moved, "%d slip marks, %d nodes moved",
                  xml_count(text, "line", "slip"), moved);
        CFT_CHECK(t, strstr(text, "largest substrate slip") != NULL, "no slip caption");
        CFT_CHECK(t, xml_count(text, "line", "legend-slip") == 1, "no slip mark in the legend");
    }
}

/* In b, at the start of line `line` (1-based) past `commas` commas (-1: at the end of the
 * line), insert `ins` or, with overwrite, put its first character over the one there. */
static void edit_row(char *b, int line, int commas, const char *ins, int overwrite)
{
    char *p = b;
    int i;
    for (i = 1; i < line && p; i++) if ((p = strchr(p, '\n')) != NULL) p++;
    if (!p) return;
    if (commas < 0) p = strchr(p, '\n');
    else for (i = 0; i < commas && p; i++) if ((p = strchr(p, ',')) != NULL) p++;
    if (!p) return;
    if (overwrite) *p = ins[0];
    else {
        memmove(p + strlen(ins), p, strlen(p) + 1);
        memcpy(p, ins, strlen(ins));
    }
}

/* strip of a copy of run DIR/h2 whose FILE has one edit (edit_row): exit 2, a message with
 * needle, no picture. */
static void strip_rejects(cft *t, const char *file, int line, int commas, const char *ins,
                          int overwrite, const char *needle)
{
    char path[256];
    FILE *f;
    (void)system("rm -rf '" DIR "/bad' && mkdir '" DIR "/bad' && cp '" DIR "/h2/nodes.csv' '" DIR
                 "/h2/springs.csv' '" DIR "/h2/summary.txt' '" DIR "/bad/'");
    snprintf(path, sizeof path, DIR "/h2/%s", file);
    slurp_to(path, other);
    edit_row(other, line, commas, ins, overwrite);
    snprintf(path, sizeof path, DIR "/bad/%s", file);
    if ((f = fopen(path, "wb")) != NULL) {
        fputs(other, f);
        fclose(f);
    }
    CFT_CHECK(t, cli("strip " DIR "/bad.svg " DIR "/bad") == EXIT_CF_INPUT &&
                     slurp(DIR "/stderr.txt") > 0 && strstr(text, needle),
              "strip of %s edited at line %d (%.20s): want exit 2 and '%s', got: %s", file, line,
              ins, needle, text);
    CFT_CHECK(t, slurp(DIR "/bad.svg") < 0, "a failed strip wrote its picture");
}

/* strip: two finished runs in one picture; bad arguments fail with the documented codes. */
static void test_strip(cft *t)
{
    int b2 = 0, b3 = 0;
    const char *p;
    fresh();
    CFT_REQUIRE(t, cli("run scenes/small.scene --set H=2 --set stop=first --out " DIR "/h2") == 0 &&
                       cli("run scenes/small.scene --set stop=first --out " DIR "/h3") == 0,
                "runs failed");
    slurp(DIR "/h2/summary.txt");
    if ((p = strstr(text, "\nbreaks: "))) b2 = atoi(p + 9);
    slurp(DIR "/h3/summary.txt");
    if ((p = strstr(text, "\nbreaks: "))) b3 = atoi(p + 9);
    CFT_REQUIRE(t, cli("strip " DIR "/strip.svg " DIR "/h2 " DIR "/h3") == 0, "strip failed");
    if (svg_ok(t, DIR "/strip.svg")) {
        CFT_CHECK(t, xml_count(text, "g", "film") == 2, "strip: %d panels", xml_count(text, "g", "film"));
        CFT_CHECK(t, xml_count(text, "line", "broken") == b2 + b3, "strip: %d marks, %d + %d breaks",
                  xml_count(text, "line", "broken"), b2, b3);
        CFT_CHECK(t, strstr(text, "H = 2,") && strstr(text, "H = 3,"), "strip captions");
        CFT_CHECK(t, xml_count(text, "g", "legend") == 1, "strip: one legend");
    }
    CFT_CHECK(t, cli("strip " DIR "/x.svg") == EXIT_CF_USAGE, "strip without runs");
    CFT_CHECK(t, cli("strip " DIR "/x.svg " DIR "/nothere") == EXIT_CF_INPUT &&
                     slurp(DIR "/stderr.txt") > 0 && strstr(text, DIR "/nothere"),
              "strip of a missing run: %s", text);
    CFT_CHECK(t, slurp(DIR "/x.svg") < 0, "a failed strip wrote its picture");
    CFT_CHECK(t, cli("strip /nonexistent-dir/x.svg " DIR "/h2") == EXIT_CF_OUTPUT, "strip to a bad path");
    /* malformed rows: trailing garbage, broken not 0/1, an over-long line (a valid row padded
     * with leading zeros past the reader's limit: it must not be split into two rows) */
    {
        static char zeros[CSV_MAX_LINE + 2];
        memset(zeros, '0', sizeof zeros - 1);
        strip_rejects(t, "nodes.csv", 2, -1, "junk", 0,
                      DIR "/bad/nodes.csv:2: column 'y': '0junk' is not a finite number");
        strip_rejects(t, "nodes.csv", 3, -1, ",0", 0, DIR "/bad/nodes.csv:3: 6 fields, the header has 5");
        strip_rejects(t, "springs.csv", 2, -1, ",7", 0,
                      DIR "/bad/springs.csv:2: 10 fields, the header has 9");
        strip_rejects(t, "springs.csv", 4, -1, " x", 0,
                      DIR "/bad/springs.csv:4: column 'break_timestep': '0 x' is not");
        strip_rejects(t, "springs.csv", 2, 7, "2", 1,
                      DIR "/bad/springs.csv:2: column 'broken': '2' is not a whole number in [0, 1]");
        strip_rejects(t, "springs.csv", 3, 7, "1", 0, DIR "/bad/springs.csv:3: column 'broken': '10'");
        strip_rejects(t, "springs.csv", 3, 1, "x", 1, DIR "/bad/springs.csv:3: column 'kind': 'x'");
        strip_rejects(t, "nodes.csv", 3, 3, zeros, 0,
                      DIR "/bad/nodes.csv:3: line longer than 4096 characters");
        strip_rejects(t, "springs.csv", 3, 4, zeros, 0,
                      DIR "/bad/springs.csv:3: line longer than 4096 characters");
        strip_rejects(t, "nodes.csv", 2, 0, "x", 1, DIR "/bad/nodes.csv:2: column 'index': 'x'");
        strip_rejects(t, "nodes.csv", 3, 0, "9", 1, DIR "/bad/nodes.csv:3: node 9 at row 0, column 1");
        /* the untouched copy is accepted: the edits are what is rejected */
        (void)system("cp " DIR "/h2/nodes.csv " DIR "/h2/springs.csv " DIR "/bad/");
        CFT_CHECK(t, cli("strip " DIR "/bad.svg " DIR "/bad") == 0, "strip of the unedited copy");
    }
}

/* 1 if s is well-formed UTF-8 (RFC 3629), written independently of json.c. */
static int utf8_valid(const char *s)
{
    const unsigned char *p = (const unsigned char *)s;
    while (*p) {
        unsigned long cp;
        int n, i;
        if (*p < 0x80) { p++; continue; }
        n = (*p & 0xe0) == 0xc0 ? 2 : (*p & 0xf0) == 0xe0 ? 3 : (*p & 0xf8) == 0xf0 ? 4 : 0;
        if (!n) return 0;
        cp = *p & (0x7fu >> n);
        for (i = 1; i < n; i++) {
            if ((p[i] & 0xc0) != 0x80) return 0;
            cp = cp << 6 | (p[i] & 0x3fu);
        }
        if ((n == 2 && cp < 0x80) || (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000) ||
            cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff))
            return 0;
        p += n;
    }
    return 1;
}

/* A scene path that is not UTF-8 (0xff, a cut 3-byte sequence) gives valid JSON: the valid
 * bytes pass through (the e-acute), each invalid byte becomes \ufffd. */
static void test_json_path_bytes(cft *t)
{
    static const char path[] = DIR "/caf\xc3\xa9-\xff-\xe2\x82.scene";
    char err[256], cmd[512];
    const char *raw;
    size_t len;
    json_doc d;
    fresh();
    snprintf(cmd, sizeof cmd, "cp scenes/small.scene '%s'", path);
    CFT_REQUIRE(t, system(cmd) == 0, "cannot create %s", path);
    snprintf(cmd, sizeof cmd, "run '%s' --set stop=first --json", path);
    CFT_REQUIRE(t, cli(cmd) == 0, "run of the scene with a non-UTF-8 name failed");
    slurp_to(DIR "/stdout.txt", json_text);
    CFT_REQUIRE(t, json_parse(json_text, &d, err, sizeof err) == 0, "JSON: %s\n%s", err, json_text);
    CFT_CHECK(t, utf8_valid(json_text), "the JSON is not UTF-8: %s", json_text);
    CFT_CHECK(t, json_raw(&d, "scene", &raw, &len) == 0 &&
                     len == strlen("\"" DIR "/caf\xc3\xa9-\\ufffd-\\ufffd\\ufffd.scene\"") &&
                     !strncmp(raw, "\"" DIR "/caf\xc3\xa9-\\ufffd-\\ufffd\\ufffd.scene\"", len),
              "scene member: %.200s", json_text);
    /* the SVG captions carry the same path: XML must be UTF-8 too */
    snprintf(cmd, sizeof cmd, "run '%s' --set stop=first --out " DIR "/bytes", path);
    CFT_REQUIRE(t, cli(cmd) == 0, "run --out of the scene with a non-UTF-8 name failed");
    CFT_REQUIRE(t, slurp(DIR "/bytes/final.svg") > 0, "no final.svg");
    CFT_CHECK(t, xml_well_formed(text, err, sizeof err) == 0, "final.svg: %s", err);
    CFT_CHECK(t, utf8_valid(text), "final.svg is not UTF-8");
    CFT_CHECK(t, strstr(text, "caf\xc3\xa9-&#xFFFD;-&#xFFFD;&#xFFFD;.scene") != NULL,
              "final.svg caption does not show the path with U+FFFD for the invalid bytes");
}

/* merge of a tiny sweep: phase.svg has a cell per run, times.svg a point per completion. */
static void test_sweep_figures(cft *t)
{
    FILE *f;
    int tc = 0, tp = 0;
    const char *p;
    fresh();
    f = fopen(DIR "/grid.spec", "w");
    CFT_REQUIRE(t, f != NULL, "cannot write the spec");
    fputs("L = 6\nH = 2\nstop = both\nS2 = 0.01, 0.05\ntd = 1..3\n", f);
    fclose(f);
    CFT_REQUIRE(t, cli("sweep " DIR "/grid.spec --out " DIR "/out -j 2") == 0 &&
                       cli("merge " DIR "/grid.spec --out " DIR "/out") == 0, "sweep + merge failed");
    slurp(DIR "/out/results.csv");
    for (p = strchr(text, '\n'); p && p[1]; p = strchr(p + 1, '\n')) {
        int run, tcr, tpe;
        double s2;
        char td[16];
        if (sscanf(p + 1, "%d,%lf,%15[^,],ok,%*[a-z],%d,%d", &run, &s2, td, &tcr, &tpe) == 5) {
            tc += tcr > 0;
            tp += tpe > 0;
        }
    }
    CFT_CHECK(t, tc + tp > 0, "the sweep completed nothing: %s", text);
    if (svg_ok(t, DIR "/out/times.svg")) {
        CFT_CHECK(t, xml_count(text, "circle", "tc") == tc && xml_count(text, "rect", "tp") == tp,
                  "times.svg: %d/%d points, results.csv %d/%d", xml_count(text, "circle", "tc"),
                  xml_count(text, "rect", "tp"), tc, tp);
        CFT_CHECK(t, strstr(text, ">td<") && strstr(text, "S2 = 0.01") && strstr(text, "S2 = 0.05"),
                  "times.svg: axis or legend labels");
    }
    if (svg_ok(t, DIR "/out/phase.svg")) {
        static const char *const swatch[] = {"legend-c", "legend-p", "legend-b", "legend-n",
                                             "legend-E"};
        double width = 0.0, height = 0.0;
        size_t i;
        CFT_CHECK(t, xml_count(text, "rect", "cell-c") + xml_count(text, "rect", "cell-p") +
                             xml_count(text, "rect", "cell-b") + xml_count(text, "rect", "cell-n") == 6,
                  "phase.svg: not one cell per run");
        CFT_CHECK(t, sscanf(strstr(text, "<svg "), "<svg xmlns=\"http://www.w3.org/2000/svg\" "
                            "width=\"%lf\" height=\"%lf\"", &width, &height) == 2,
                  "phase.svg: no size");
        for (i = 0; i < sizeof swatch / sizeof swatch[0]; i++) { /* inside the picture */
            char pat[64];
            double x = -1, y = -1, w = 0, h = 0;
            snprintf(pat, sizeof pat, "<rect class=\"%s\"", swatch[i]);
            p = strstr(text, pat);
            CFT_CHECK(t, xml_count(text, "rect", swatch[i]) == 1 && p &&
                             sscanf(p + strlen(pat), " x=\"%lf\" y=\"%lf\" width=\"%lf\" "
                                    "height=\"%lf\"", &x, &y, &w, &h) == 4 && x >= 0 && y >= 0 &&
                             x + w <= width && y + h <= height,
                      "phase.svg: swatch %s missing or outside the %gx%g picture (%g,%g %gx%g)",
                      swatch[i], width, height, x, y, w, h);
        }
    }
}

/* times.svg of two groups with equal completion times (a hand-made results.csv, the S2 = 0.02
 * curve under the 0.03 one): every point of both stays visible, at a position of its own, and
 * a crack time equal to a peel time shows inside the open square. */
static void test_times_equal_series(cft *t)
{
    static const char header[] = "run,S2,td,status,outcome,t_crack,t_peel,t_hcrack,breaks,"
                                 "pieces,cracks_top,cracks_through,cracks_half,cracks_pieces,"
                                 "steps,updates,hash,scene_id\n";
    char err[256], seen[16][32];
    const char *p;
    int n = 0, i, j, dup = 0;
    FILE *f;
    fresh();
    f = fopen(DIR "/results.csv", "wb");
    CFT_REQUIRE(t, f != NULL, "cannot write the fixture");
    fputs(header, f);
    for (i = 0; i < 6; i++)
        fprintf(f, "%d,%s,%d,ok,both,%d,%d,0,5,2,1,1,1,1,9,99,0x1,0x2\n", i, i < 3 ? "0.02" : "0.03",
                1 + i % 3, 5 + i % 3, 5 + i % 3);
    fclose(f);
    CFT_REQUIRE(t, times_write(DIR, err, sizeof err) == 0, "times_write: %s", err);
    CFT_REQUIRE(t, svg_ok(t, DIR "/times.svg"), "times.svg");
    CFT_CHECK(t, xml_count(text, "circle", "tc") == 6 && xml_count(text, "rect", "tp") == 6,
              "times.svg: %d crack and %d peel points, want 6 and 6",
              xml_count(text, "circle", "tc"), xml_count(text, "rect", "tp"));
    for (p = strstr(text, "<circle class=\"tc\""); p && n < 16;
         p = strstr(p + 1, "<circle class=\"tc\"")) {
        double cx, cy;
        if (sscanf(p, "<circle class=\"tc\" cx=\"%lf\" cy=\"%lf\"", &cx, &cy) == 2)
            snprintf(seen[n++], sizeof seen[0], "%.2f,%.2f", cx, cy);
    }
    for (i = 0; i < n; i++)
        for (j = i + 1; j < n; j++) dup += !strcmp(seen[i], seen[j]);
    CFT_CHECK(t, n == 6 && dup == 0, "times.svg: %d of %d crack points drawn on another", dup, n);
    CFT_CHECK(t, !strstr(text, "class=\"tp\"") || !strstr(strstr(text, "class=\"tp\""),
                                                          "fill=\"white\""),
              "times.svg: a filled square hides the crack point inside it");
}

/* cf_dry_saturated_timestep against real runs that break nothing (S1 = S2 = 1e6): such a run
 * ends at the very timestep the film saturates, under either schedule, with and without the
 * adhesion springs drying, whether td divides the layer's saturation step or not, and when a
 * dry_tol wider than 1 - d_min makes the undried film count as saturated. */
static void test_saturated_timestep(cft *t)
{
    static const struct { int H, td, adhesion, front; double dry_tol; } c[] = {
        {3, 1, 0, 0, 1e-7}, {4, 3, 0, 0, 1e-7}, {3, 2, 1, 0, 1e-7}, {3, 1, 0, 1, 1e-7},
        {3, 4, 0, 1, 1e-7}, {3, 4, 1, 1, 1e-7}, {2, 157, 0, 1, 1e-7}, {3, 5, 0, 1, 1e-3},
        {1, 7, 0, 0, 1e-3}, {3, 2, 0, 0, 0.5}, {3, 2, 1, 1, 0.5}}; /* 0.5 > 1 - d_min: dry at T = 1 */
    size_t i;
    for (i = 0; i < sizeof c / sizeof c[0]; i++) {
        cf_scene s;
        cft_sim w;
        cf_result r;
        cf_scene_default(&s);
        s.L = 5;
        s.H = c[i].H;
        s.td = c[i].td;
        s.adhesion_dries = c[i].adhesion;
        s.dry_schedule = c[i].front ? CF_DRY_FRONT : CF_DRY_LAG;
        s.dry_tol = c[i].dry_tol;
        s.S1 = s.S2 = 1e6;
        s.fixed_updates = 1;
        CFT_REQUIRE(t, cft_sim_open(&w, &s) != NULL, "case %d: cf_init", (int)i);
        CFT_CHECK(t, cf_run(w.sim) == CF_OK, "case %d: the run failed", (int)i);
        cf_result_get(w.sim, &r);
        CFT_CHECK(t, r.breaks == 0 && (int64_t)r.steps == cf_dry_saturated_timestep(&s),
                  "case %d (H %d, td %d, adhesion_dries %d, %s): the run saturated at timestep "
                  "%d (%d breaks), cf_dry_saturated_timestep says %ld", (int)i, s.H, s.td,
                  s.adhesion_dries, c[i].front ? "front" : "lag", r.steps, r.breaks,
                  (long)cf_dry_saturated_timestep(&s));
        cft_sim_close(&w);
        s.b = -1.0;
        CFT_CHECK(t, cf_dry_saturated_timestep(&s) == 0, "an invalid scene gave a timestep");
    }
}

/* The lines of --progress-every 0 on stderr: one per timestep, then the last again ended by a
 * newline, each "timestep T of >= N (P%, ...)" with N where drying saturates the film and P of
 * N, or "(dried: ...)" from N on; with stop = first the line says the run may end sooner. */
static void check_progress_lines(cft *t, int L, int H, int stop_first)
{
    char args[512], err[256], want[128];
    const char *p;
    cf_scene s;
    int64_t n;
    int steps = -1, lines = 0, last = 0;
    cf_scene_default(&s);
    CFT_REQUIRE(t, scene_load("scenes/small.scene", &s, err, sizeof err) == 0, "%s", err);
    s.L = L;
    s.H = H;
    if (stop_first) s.stop = CF_STOP_FIRST;
    n = cf_dry_saturated_timestep(&s);
    snprintf(args, sizeof args, "run scenes/small.scene --set L=%d --set H=%d%s --progress-every 0",
             L, H, stop_first ? " --set stop=first" : "");
    CFT_REQUIRE(t, cli(args) == 0, "%s failed", args);
    slurp_to(DIR "/stdout.txt", other);
    CFT_REQUIRE(t, (p = strstr(other, "\nsteps: ")) && sscanf(p, "\nsteps: %d", &steps) == 1,
                "no steps in the summary");
    slurp(DIR "/stderr.txt");
    for (p = strchr(text, '\r'); p; p = strchr(p + 1, '\r')) {
        int step = -1, of = -1, pct = -1;
        lines++;
        if (sscanf(p, "\rtimestep %d of >= %d", &step, &of) != 2) {
            CFT_CHECK(t, 0, "%s: not a progress line: %.80s", args, p + 1);
            break;
        }
        CFT_CHECK(t, of == n, "%s: 'of >= %d', drying saturates at %ld", args, of, (long)n);
        CFT_CHECK(t, step == last + 1 || (step == steps && last == steps),
                  "%s: timestep %d after %d", args, step, last);
        last = step;
        snprintf(want, sizeof want, "of >= %d%s (", of,
                 stop_first ? " (sooner at the first crack or peel)" : "");
        CFT_CHECK(t, !strncmp(strstr(p, "of >= "), want, strlen(want)), "%s: %.100s", args, p + 1);
        p = strstr(p, want) ? strstr(p, want) + strlen(want) : p;
        if (step < n)
            CFT_CHECK(t, sscanf(p, "%d%%, ", &pct) == 1 && pct == (int)(100 * step / n) &&
                             (strstr(p, " left),") || strstr(p, "estimating")),
                      "%s: timestep %d: %.60s", args, step, p);
        else
            CFT_CHECK(t, !strncmp(p, "dried: ", 7), "%s: timestep %d: %.60s", args, step, p);
    }
    CFT_CHECK(t, lines == steps + 1 && last == steps, "%s: %d progress lines for %d timesteps",
              args, lines, steps);
    CFT_CHECK(t, text[0] && text[strlen(text) - 1] == '\n', "%s: the last line is not ended",
              args);
}

/* The progress line appears with --progress on a run over a second, and never otherwise;
 * --progress-every forces its pace, so its lines are checked however fast the machine is. */
static void test_progress(cft *t)
{
    struct timespec t0, t1;
    double took;
    fresh();
    check_progress_lines(t, 6, 2, 0);
    check_progress_lines(t, 12, 3, 1);
    CFT_CHECK(t, cli("run scenes/small.scene --progress-every x") == EXIT_CF_USAGE &&
                     cli("run scenes/small.scene --progress-every -1") == EXIT_CF_USAGE,
              "--progress-every takes seconds >= 0 only");
    /* without --progress (and no tty) stderr stays empty: test_run_files checks it */
    clock_gettime(CLOCK_MONOTONIC, &t0);
    CFT_REQUIRE(t, cli("run scenes/small.scene --set stop=first --progress") == 0, "run failed");
    clock_gettime(CLOCK_MONOTONIC, &t1);
    took = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    slurp(DIR "/stderr.txt");
    if (took > 1.5) /* the default pace shows a line only after a second */
        CFT_CHECK(t, strstr(text, "\rtimestep ") && strstr(text, " updates, ") &&
                         strstr(text, " breaks, ") && text[strlen(text) - 1] == '\n',
                  "--progress line after %.1f s: '%s'", took, text);
    else
        CFT_CHECK(t, text[0] == '\0' || strstr(text, "\rtimestep "), "stderr: %s", text);
    slurp_to(DIR "/stdout.txt", other);
    CFT_CHECK(t, !strncmp(other, "scene: ", 7), "--progress changed stdout");
    CFT_CHECK(t, cli("run scenes/small.scene --snapshots 1,x --out " DIR "/o") == EXIT_CF_USAGE &&
                     slurp(DIR "/stderr.txt") > 0 && strstr(text, "--snapshots '1,x'"),
              "bad --snapshots: %s", text);
    CFT_CHECK(t, cli("run scenes/small.scene --snapshots -1 --out " DIR "/o") == EXIT_CF_USAGE,
              "--snapshots -1");
    CFT_CHECK(t, cli("run scenes/small.scene --snapshots 1") == EXIT_CF_USAGE &&
                     slurp(DIR "/stderr.txt") > 0 && strstr(text, "needs --out"),
              "--snapshots without --out: %s", text);
}

void suite_figures(cft *t)
{
    cft_run(t, "figures/xml_checker", CFT_QUICK, test_xml_checker);
    cft_run(t, "figures/json_checker", CFT_QUICK, test_json_checker);
    cft_run(t, "figures/run_files_and_snapshots", CFT_QUICK, test_run_files);
    cft_run(t, "figures/slip_marks", CFT_QUICK, test_slip_marks);
    cft_run(t, "figures/strip", CFT_QUICK, test_strip);
    cft_run(t, "figures/json_path_bytes", CFT_QUICK, test_json_path_bytes);
    cft_run(t, "figures/sweep_times_and_phase", CFT_QUICK, test_sweep_figures);
    cft_run(t, "figures/times_equal_series_visible", CFT_QUICK, test_times_equal_series);
    cft_run(t, "figures/progress_and_options", CFT_QUICK, test_progress);
    cft_run(t, "figures/saturated_timestep", CFT_QUICK, test_saturated_timestep);
}
