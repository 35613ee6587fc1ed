/* check_sweep.c - suite "sweep": `clayfilm sweep` and `clayfilm merge` through the real CLI: grid
 * expansion and numbering, one row per run, a rerun is a no-op, --list and --slurm, the merged
 * results and phase tables, and spec errors that name file, line and key. */
#define _POSIX_C_SOURCE 200809L
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "csv.h"
#include "exit_codes.h"
#include "runner.h"
#include "util.h"

#define DIR CFT_TMP "/sweep"
#define BIG (1 << 17)

static char text[BIG];

/* clayfilm ARGS with stdout/stderr into DIR; its exit code. */
static int sh(const char *cmd) { return cft_cli(DIR, cmd); }

static long slurp(const char *path) { return cft_slurp(path, text, BIG); }

static int lines(const char *s) { return cft_count_lines(s); }

static void write_file(const char *path, const char *body) { (void)cft_write_text(path, body); }

static void fresh(void) { (void)cft_fresh_dir(DIR); }

static const char spec[] =
    "# a 2 x 2 grid of tiny films\n"
    "L = 6\nH = 2\nstop = first\n"
    "S2 = 0.01, 0.3   # peels at the low value\n"
    "td = 1..2\n";

static void test_grid_rows_and_rerun(cft *t)
{
    struct stat st0, st1;
    fresh();
    write_file(DIR "/grid.spec", spec);
    CFT_REQUIRE(t, sh("sweep " DIR "/grid.spec --out " DIR "/out -j 2") == 0,
                "sweep failed");
    CFT_CHECK(t, slurp(DIR "/out/runs/3.csv") > 0, "run 3 wrote no row");
    /* run 3 = S2 second value, td second value (last key fastest) */
    CFT_CHECK(t, !strncmp(text, "3,0.3,2,ok,", 11), "row 3: %s", text);
    CFT_CHECK(t, slurp(DIR "/out/runs/0.csv") > 0 && !strncmp(text, "0,0.01,1,ok,", 12),
              "row 0: %s", text);
    CFT_CHECK(t, slurp(DIR "/out/runs/4.csv") < 0, "a fifth row exists");
    CFT_REQUIRE(t, stat(DIR "/out/runs/0.csv", &st0) == 0, "no row file");
    CFT_CHECK(t, sh("sweep " DIR "/grid.spec --out " DIR "/out -j 2") == 0,
              "rerun failed");
    slurp(DIR "/stderr.txt");
    CFT_CHECK(t, strstr(text, "4 already done (0 of them failed), 0 ran") != NULL, "rerun was not a no-op: %s", text);
    CFT_CHECK(t, stat(DIR "/out/runs/0.csv", &st1) == 0 && st1.st_mtime == st0.st_mtime &&
                     st1.st_ino == st0.st_ino, "rerun rewrote a finished row");
    CFT_CHECK(t, sh("sweep " DIR "/grid.spec --out " DIR "/out --list") == 0 &&
                     slurp(DIR "/stdout.txt") == 0, "--list after completion: %s", text);
}

static void test_list_slurm_only(cft *t)
{
    fresh();
    write_file(DIR "/grid.spec", spec);
    CFT_REQUIRE(t, sh("sweep " DIR "/grid.spec --out " DIR "/out --list") == 0,
                "--list failed");
    slurp(DIR "/stdout.txt");
    CFT_CHECK(t, lines(text) == 4 && strstr(text, "--only 3\n"), "--list: %s", text);
    CFT_CHECK(t, sh("sweep " DIR "/grid.spec --out " DIR "/out --slurm") == 0 &&
                     slurp(DIR "/stdout.txt") > 0 && strstr(text, "#SBATCH --array=0-3") &&
                     strstr(text, "$SLURM_ARRAY_TASK_ID"), "--slurm: %s", text);
    CFT_CHECK(t, sh("sweep " DIR "/grid.spec --out " DIR "/out --only 2") == 0,
              "--only 2 failed");
    CFT_CHECK(t, slurp(DIR "/out/runs/2.csv") > 0 && slurp(DIR "/out/runs/1.csv") < 0,
              "--only 2 ran other runs or none");
    CFT_CHECK(t, sh("sweep " DIR "/grid.spec --out " DIR "/out --only 4") ==
                     EXIT_CF_USAGE, "--only past the grid accepted");
    /* merge with runs missing: an error, and the tables still say which */
    CFT_CHECK(t, sh("merge " DIR "/grid.spec --out " DIR "/out") != 0,
              "merge with 3 runs missing succeeded");
    CFT_CHECK(t, slurp(DIR "/out/phase.txt") > 0 && strstr(text, "?"), "phase: %s", text);
}

static void test_merge_tables(cft *t)
{
    fresh();
    write_file(DIR "/grid.spec", spec);
    CFT_REQUIRE(t, sh("sweep " DIR "/grid.spec --out " DIR "/out -j 2") == 0 &&
                       sh("merge " DIR "/grid.spec --out " DIR "/out") == 0,
                "sweep + merge failed");
    CFT_CHECK(t, slurp(DIR "/out/results.csv") > 0 && lines(text) == 5 &&
                     !strncmp(text, "run,S2,td,status,outcome,", 25), "results.csv: %s", text);
    CFT_CHECK(t, slurp(DIR "/out/phase.txt") > 0 && strstr(text, "# columns: td = 1 2\n") &&
                     strstr(text, "S2=0.01 | pp | peel for all") &&
                     strstr(text, "S2=0.3 | nn | none for all"), "phase.txt: %s", text);
    CFT_CHECK(t, slurp(DIR "/out/phase.svg") > 0 && strstr(text, "<svg") &&
                     strstr(text, "</svg>") && strstr(text, "class=\"cell-"), "phase.svg: %.200s",
              text);
}

static void test_spec_errors(cft *t)
{
    static const struct { const char *body, *needle; } bad[] = {
        {"L = 6\nwibble = 1, 2\n", ":2: unknown key 'wibble'"},
        {"L = 6\nS3 = 0.1, 0.2\n", ":2: unknown key 'S3' (did you mean 'S2' or 'S1'?)"},
        {"L = 6\ntd = 5..2\n", ":2: key 'td': bad range"},
        {"L = 6\nS2 = 0.1, -1\n", ":2: key 'S2'"},
        {"L = 6\nL = 7\n", "given twice"},
        {"L = 6\nH\n", ":2: 'H': expected 'key = value'"},
        {"L = 6\nS2 = 0.1,,0.2\n", ":2: key 'S2': empty list item"},
        {"dt = 0.15\nslip_ky = 100\nvth = inf, 1e-4\n", "run 1"},
    };
    size_t i;
    fresh();
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        int rc;
        write_file(DIR "/bad.spec", bad[i].body);
        rc = sh("sweep " DIR "/bad.spec --out " DIR "/out");
        slurp(DIR "/stderr.txt");
        CFT_CHECK(t, rc == EXIT_CF_INPUT, "case %d exited %d", (int)i, rc);
        CFT_CHECK(t, strstr(text, bad[i].needle) != NULL, "case %d: stderr lacks \"%s\": %s",
                  (int)i, bad[i].needle, text);
    }
    { /* a NUL byte is an error, as in scene files (the spec shares their line reader) */
        static const char nul_body[] = "L = 6\nS2 = 0.1\0, 0.2\n";
        FILE *f = fopen(DIR "/bad.spec", "wb");
        int rc;
        CFT_REQUIRE(t, f && fwrite(nul_body, 1, sizeof nul_body - 1, f) == sizeof nul_body - 1,
                    "cannot write the NUL spec");
        fclose(f);
        rc = sh("sweep " DIR "/bad.spec --out " DIR "/out");
        slurp(DIR "/stderr.txt");
        CFT_CHECK(t, rc == EXIT_CF_INPUT && strstr(text, ":2: NUL byte"), "NUL spec: rc %d: %s",
                  rc, text);
    }
}

/* final.svg of a run: the elements the picture promises, balanced tags, one circle per node. */
static void test_final_svg(cft *t)
{
    const char *p;
    int circles = 0, open_g = 0, close_g = 0;
    fresh();
    CFT_REQUIRE(t, sh("run scenes/small.scene --set stop=first --set vth=1e-4 "
                      "--out " DIR "/run") == 0, "run failed");
    CFT_REQUIRE(t, slurp(DIR "/run/final.svg") > 0, "no final.svg");
    CFT_CHECK(t, !strncmp(text, "<?xml", 5) && strstr(text, "</svg>\n"), "not a whole SVG");
    CFT_CHECK(t, strstr(text, "class=\"substrate\"") && strstr(text, "class=\"spring\"") &&
                     strstr(text, "class=\"broken\"") && strstr(text, "class=\"slip\""),
              "groups missing");
    for (p = text; (p = strstr(p, "<circle")) != NULL; p++) circles++;
    for (p = text; (p = strstr(p, "<g ")) != NULL; p++) open_g++;
    for (p = text; (p = strstr(p, "</g>")) != NULL; p++) close_g++;
    CFT_CHECK(t, circles == 12 * 3, "%d node circles, want 36 (L=12, H=3)", circles);
    CFT_CHECK(t, open_g == close_g, "%d <g> and %d </g>", open_g, close_g);
    CFT_CHECK(t, strstr(text, "<line class=\"broken\"") != NULL,
              "a cracked film with no broken-spring marks"); /* counts: check_figures.c */
}

/* A row counts only for the scene it came from; a failed run is a failure, also on resume. */
static void test_stale_and_failed_rows(cft *t)
{
    fresh();
    write_file(DIR "/grid.spec", spec);
    CFT_REQUIRE(t, sh("sweep " DIR "/grid.spec --out " DIR "/out -j 2") == 0,
                "sweep failed");
    /* the same grid size with other values: every old row is stale */
    write_file(DIR "/grid.spec", "L = 6\nH = 2\nstop = first\nS2 = 0.3, 0.01\ntd = 1..2\n");
    CFT_CHECK(t, sh("merge " DIR "/grid.spec --out " DIR "/out") != 0,
              "merge accepted rows computed from another spec");
    CFT_CHECK(t, slurp(DIR "/stderr.txt") > 0 && strstr(text, "computed from another spec"),
              "stale rows not named: %s", text);
    CFT_CHECK(t, sh("sweep " DIR "/grid.spec --out " DIR "/out -j 2") == 0 &&
                     slurp(DIR "/stderr.txt") > 0 && strstr(text, "0 already done"),
              "stale rows were reused: %s", text);
    CFT_CHECK(t, sh("merge " DIR "/grid.spec --out " DIR "/out") == 0 &&
                     slurp(DIR "/out/phase.txt") > 0 && strstr(text, "S2=0.01 | pp"),
              "phase after the rerun: %s", text);
    /* a run that hits the update cap: its row holds the status only, and stays a failure */
    write_file(DIR "/fail.spec", "L = 6\nH = 2\nmax_updates = 10\nS2 = 0.3, 0.5\n");
    CFT_CHECK(t, sh("sweep " DIR "/fail.spec --out " DIR "/fail") == EXIT_CF_NUMERIC,
              "a failing sweep did not exit %d", EXIT_CF_NUMERIC);
    CFT_CHECK(t, slurp(DIR "/fail/runs/0.csv") > 0 &&
                     !strncmp(text, "0,0.3,relaxation update limit reached,,,", 40),
              "failed row: %s", text);
    CFT_CHECK(t, sh("sweep " DIR "/fail.spec --out " DIR "/fail") == EXIT_CF_NUMERIC,
              "resuming a failed sweep exited 0");
    CFT_CHECK(t, sh("merge " DIR "/fail.spec --out " DIR "/fail") != 0 &&
                     slurp(DIR "/fail/phase.txt") > 0 && strstr(text, "| EE |"),
              "merge of failed runs: %s", text);
    CFT_CHECK(t, sh("sweep " DIR "/grid.spec --out " DIR "/out --only abc") ==
                     EXIT_CF_USAGE, "--only abc accepted");
    CFT_CHECK(t, sh("sweep " DIR "/grid.spec --out " DIR "/out -j 2x") ==
                     EXIT_CF_USAGE, "-j 2x accepted");
    CFT_CHECK(t, sh("sweep " DIR "/grid.spec --out " DIR "/out --list --slurm") ==
                     EXIT_CF_USAGE, "--list with --slurm accepted");
}

/* cf_fnv1a64 on the published FNV-1a 64 test vectors, whole and in pieces; a row's scene_id is
 * it over the run's "key=value\n" lines, in spec order. */
static void test_scene_id_hash(cft *t)
{
    static const struct { const char *text; uint64_t want; } vec[] = {
        {"", 0xcbf29ce484222325ull}, {"a", 0xaf63dc4c8601ec8cull},
        {"foobar", 0x85944171f73967e8ull}};
    char want_id[40], ids[4][80];
    size_t i;
    for (i = 0; i < sizeof vec / sizeof vec[0]; i++)
        CFT_CHECK(t, cf_fnv1a64(CF_FNV1A64_INIT, vec[i].text, strlen(vec[i].text)) == vec[i].want,
                  "FNV-1a 64 of '%s'", vec[i].text);
    CFT_CHECK(t, cf_fnv1a64(cf_fnv1a64(CF_FNV1A64_INIT, "foo", 3), "bar", 3) ==
                     0x85944171f73967e8ull, "FNV-1a 64 in two pieces");
    fresh();
    write_file(DIR "/grid.spec", spec);
    CFT_REQUIRE(t, sh("sweep " DIR "/grid.spec --out " DIR "/out --only 3") == 0, "--only 3");
    /* run 3: S2 = 0.3, td = 2 (the last key fastest), and the single values */
    snprintf(ids[0], sizeof ids[0], "L=6\nH=2\nstop=first\nS2=0.3\ntd=2\n");
    snprintf(want_id, sizeof want_id, ",0x%016" PRIx64 "\n",
             cf_fnv1a64(CF_FNV1A64_INIT, ids[0], strlen(ids[0])));
    CFT_CHECK(t, slurp(DIR "/out/runs/3.csv") > 0 && strstr(text, want_id) &&
                     strlen(strstr(text, want_id)) == strlen(want_id),
              "row 3 does not end with the scene id %s: %s", want_id, text);
}

/* Merge alone, on the landed sweep goldens: their rows put back as row files give the landed
 * results.csv and phase table byte for byte (the header, the rows as read and copied on, the
 * scene ids of the spec, the letters and their changes). */
static void test_merge_landed_goldens(cft *t)
{
    static const char *const names[] = {"slip_table", "s2_crossover_td1", "slip_table_full"};
    static char want[1 << 17];
    char path[512], cmd[1024];
    size_t i;
    fresh();
    for (i = 0; i < sizeof names / sizeof names[0]; i++) {
        FILE *in, *out;
        char line[4096];
        long run = -1, n;
        int rc, k;
        snprintf(path, sizeof path, "golden/sweeps/%s.results.csv", names[i]);
        in = fopen(path, "rb");
        CFT_REQUIRE(t, in != NULL, "cannot open %s", path);
        snprintf(path, sizeof path, DIR "/%s", names[i]);
        mkdir(path, 0777);
        snprintf(path, sizeof path, DIR "/%s/runs", names[i]);
        mkdir(path, 0777);
        while (fgets(line, sizeof line, in))
            if (run++ >= 0) {
                snprintf(path, sizeof path, DIR "/%s/runs/%ld.csv", names[i], run - 1);
                out = fopen(path, "wb");
                CFT_REQUIRE(t, out != NULL, "cannot write %s", path);
                fputs(line, out);
                fclose(out);
            }
        fclose(in);
        snprintf(cmd, sizeof cmd, "merge golden/sweeps/%s.spec --out " DIR "/%s", names[i],
                 names[i]);
        rc = sh(cmd);
        CFT_CHECK(t, rc == 0, "%s: merge exited %d", names[i], rc);
        for (k = 0; k < 2; k++) { /* results.csv, then phase.txt */
            snprintf(path, sizeof path, "golden/sweeps/%s.%s", names[i], k ? "phase" : "results.csv");
            in = fopen(path, "rb");
            n = in ? (long)fread(want, 1, sizeof want - 1, in) : -1;
            if (in) fclose(in);
            want[n > 0 ? n : 0] = '\0';
            snprintf(path, sizeof path, DIR "/%s/%s", names[i], k ? "phase.txt" : "results.csv");
            CFT_CHECK(t, n > 0 && slurp(path) == n && !strcmp(text, want),
                      "%s differs from golden/sweeps/%s.%s", path, names[i],
                      k ? "phase" : "results.csv");
        }
    }
}

/* A swept scene key named like a summary field (breaks) leaves no two columns of one name:
 * the key keeps its name before status (what score reads as keys), the result is
 * result_breaks; the rows still merge, and times.svg is still drawn from them. */
static void test_header_unambiguous(cft *t)
{
    char err[256];
    csv_reader r;
    int i, j, status;
    fresh();
    write_file(DIR "/breaks.spec", "L = 6\nH = 2\nstop = first\nS2 = 0.01, 0.3\n"
                                   "breaks = one, until_stable\n");
    CFT_REQUIRE(t, sh("sweep " DIR "/breaks.spec --out " DIR "/out -j 2") == 0 &&
                       sh("merge " DIR "/breaks.spec --out " DIR "/out") == 0,
                "sweep + merge of a spec sweeping breaks failed");
    CFT_REQUIRE(t, csv_open(&r, DIR "/out/results.csv", NULL, err, sizeof err) == 0, "%s", err);
    status = csv_column(&r, "status", 0);
    for (i = 0; i < r.columns; i++)
        for (j = i + 1; j < r.columns; j++)
            CFT_CHECK(t, strcmp(r.name[i], r.name[j]), "column '%s' twice (%d and %d)", r.name[i],
                      i + 1, j + 1);
    CFT_CHECK(t, status > 0 && csv_column(&r, "breaks", 0) > 0 &&
                     csv_column(&r, "breaks", 0) < status &&
                     csv_column(&r, "result_breaks", 0) > status,
              "the key breaks before status, the result as result_breaks after it");
    for (i = 0; i < 4; i++) CFT_CHECK(t, csv_next(&r, err, sizeof err) == 1, "row %d: %s", i, err);
    csv_close(&r);
    CFT_CHECK(t, slurp(DIR "/out/times.svg") > 0 && strstr(text, "</svg>"), "no times.svg");
}

void suite_sweep(cft *t)
{
    cft_run(t, "sweep/stale_and_failed_rows", CFT_QUICK, test_stale_and_failed_rows);
    cft_run(t, "svg/final_state", CFT_QUICK, test_final_svg);
    cft_run(t, "sweep/grid_rows_and_rerun", CFT_QUICK, test_grid_rows_and_rerun);
    cft_run(t, "sweep/list_slurm_only", CFT_QUICK, test_list_slurm_only);
    cft_run(t, "sweep/merge_tables", CFT_QUICK, test_merge_tables);
    cft_run(t, "sweep/spec_errors", CFT_QUICK, test_spec_errors);
    cft_run(t, "sweep/scene_id_hash", CFT_QUICK, test_scene_id_hash);
    cft_run(t, "sweep/merge_landed_goldens", CFT_QUICK, test_merge_landed_goldens);
    cft_run(t, "sweep/header_unambiguous", CFT_QUICK, test_header_unambiguous);
}
