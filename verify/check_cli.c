/* check_cli.c - suite_cli: build/clayfilm end to end, run from the repository root. Every error
 * class must exit with its documented code, say what is wrong on stderr and leave --out alone;
 * a good run must write complete files and repeat byte for byte. Scratch space: CFT_TMP (runner.h). */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>

#include "exit_codes.h"
#include "runner.h"
#include "scene_file.h"
#include "summary.h"
#include "util.h"

#define TMP_ROOT CFT_TMP
#define BIG 65536

static char out_a[BIG], out_b[BIG], buf[BIG];

/* Empty dir of files and of directories of files (the scratch layout is two levels deep). */
static void clean_dir(const char *dir)
{
    char path[1024];
    struct dirent *e;
    struct stat st;
    DIR *d = opendir(dir);
    if (!d) return;
    while ((e = readdir(d)) != NULL) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) clean_dir(path);
        remove(path);
    }
    closedir(d);
}

/* A fresh CFT_TMP/NAME with an out/ directory holding the sentinel keep.txt. */
static void fresh(const char *name, char *dir, size_t n)
{
    char path[1024];
    FILE *f;
    mkdir("build", 0777);
    mkdir(TMP_ROOT, 0777);
    snprintf(dir, n, "%s/%s", TMP_ROOT, name);
    mkdir(dir, 0777);
    clean_dir(dir);
    snprintf(path, sizeof path, "%s/out", dir);
    mkdir(path, 0777);
    snprintf(path, sizeof path, "%s/out/keep.txt", dir);
    f = fopen(path, "wb");
    if (f) {
        fputs("sentinel\n", f);
        fclose(f);
    }
}

/* build/clayfilm ARGS, stdout and stderr to DIR/stdout.txt and DIR/stderr.txt; exit code. */
static int run_cli(const char *dir, const char *args) { return cft_cli(dir, args); }

/* Contents of DIR/NAME into b (NUL-terminated); -1 if missing. */
static long slurp(const char *dir, const char *name, char *b, size_t cap)
{
    char path[1024];
    b[0] = '\0';
    if (snprintf(path, sizeof path, "%s/%s", dir, name) >= (int)sizeof path) return -1;
    return cft_slurp(path, b, cap);
}

/* Entries of DIR/out besides keep.txt (temporary files count: none may be left behind). */
static int out_extra(const char *dir)
{
    char path[1024];
    struct dirent *e;
    int n = 0;
    DIR *d;
    snprintf(path, sizeof path, "%s/out", dir);
    d = opendir(path);
    if (!d) return -1;
    while ((e = readdir(d)) != NULL)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..") && strcmp(e->d_name, "keep.txt")) n++;
    closedir(d);
    return n;
}

/* DIR/NAME with the text body; 0, or -1 when it cannot be written. */
static int write_scene(const char *dir, const char *name, const char *body)
{
    char path[1024];
    FILE *f;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (!(f = fopen(path, "wb"))) return -1;
    fputs(body, f);
    return fclose(f) ? -1 : 0;
}

/* The common checks of a failed run: code, stderr naming the problem, --out untouched. */
static void expect_failure(cft *t, const char *dir, const char *args, int code,
                           const char *needle1, const char *needle2)
{
    int rc = run_cli(dir, args);
    CFT_CHECK(t, rc == code, "'%s' exited %d, want %d", args, rc, code);
    slurp(dir, "stderr.txt", buf, sizeof buf);
    CFT_CHECK(t, strstr(buf, needle1) != NULL, "'%s': stderr lacks \"%s\": %s", args, needle1, buf);
    CFT_CHECK(t, !needle2 || strstr(buf, needle2), "'%s': stderr lacks \"%s\": %s", args, needle2,
              buf);
    slurp(dir, "stdout.txt", buf, sizeof buf);
    CFT_CHECK(t, buf[0] == '\0', "'%s': a failed run printed on stdout: %s", args, buf);
    CFT_CHECK(t, out_extra(dir) == 0, "'%s': files appeared in --out", args);
    slurp(dir, "out/keep.txt", buf, sizeof buf);
    CFT_CHECK(t, !strcmp(buf, "sentinel\n"), "'%s': keep.txt changed", args);
}

static void test_help_version(cft *t)
{
    char dir[256];
    fresh("cli-help", dir, sizeof dir);
    CFT_CHECK(t, run_cli(dir, "--help") == 0, "--help did not exit 0");
    slurp(dir, "stdout.txt", buf, sizeof buf);
    CFT_CHECK(t, strstr(buf, "usage: clayfilm run SCENE") && strstr(buf, "--workspace") &&
                     strstr(buf, "4  output error"), "--help text: %s", buf);
    CFT_CHECK(t, run_cli(dir, "--version") == 0, "--version did not exit 0");
    slurp(dir, "stdout.txt", buf, sizeof buf);
    CFT_CHECK(t, !strcmp(buf, "clayfilm " CF_VERSION_STRING "\n"), "--version: %s", buf);
}

/* --help holds the key list and the summary fields, made from their tables. */
static void test_help_lists(cft *t)
{
    static char help[BIG];
    char dir[256], want[512], val[64];
    const char *p;
    cf_scene d;
    int i;
    fresh("cli-help-lists", dir, sizeof dir);
    CFT_REQUIRE(t, run_cli(dir, "--help") == 0, "--help did not exit 0");
    slurp(dir, "stdout.txt", help, sizeof help);
    cf_scene_default(&d);
    for (i = 0; i < scene_key_count(); i++) {
        char lhs[128];
        scene_value_text(&d, i, val, sizeof val);
        snprintf(lhs, sizeof lhs, "\n  %s = ", scene_key_name(i));
        CFT_CHECK(t, strstr(help, lhs) && strstr(help, scene_key_help(i)),
                  "--help lacks the key %s or its help '%s'", scene_key_name(i),
                  scene_key_help(i));
    }
    for (i = 0; i < summary_field_count; i++) {
        snprintf(want, sizeof want, "\n  %-15s %s\n", summary_fields[i].name,
                 summary_fields[i].meaning);
        CFT_CHECK(t, strstr(help, want) != NULL, "--help lacks the summary field line '%s'",
                  want + 1);
    }
    p = strstr(help, "\nscene keys");
    CFT_REQUIRE(t, p != NULL, "--help has no scene key list");
    for (i = (int)(p - help); help[i]; i++) { /* the lists fit a terminal */
        int len = 0;
        while (help[i + len] && help[i + len] != '\n') len++;
        CFT_CHECK(t, len <= 80, "--help line of %d characters: %.*s", len, len, help + i);
        i += len;
        if (!help[i]) break;
    }
}

/* man/clayfilm.1's section NAME: [*begin, *end), the text from its .SH line to the next. */
static int man_section(cft *t, const char *name, const char **begin, const char **end)
{
    static char man[1 << 17];
    char head[64];
    FILE *f = fopen("man/clayfilm.1", "rb");
    size_t n;
    if (!f) {
        CFT_CHECK(t, 0, "cannot open man/clayfilm.1");
        return -1;
    }
    n = fread(man, 1, sizeof man - 1, f);
    fclose(f);
    man[n] = '\0';
    snprintf(head, sizeof head, "\n.SH %s\n", name);
    *begin = strstr(man, head);
    *end = *begin ? strstr(*begin + 1, "\n.SH ") : NULL;
    CFT_CHECK(t, *begin && *end, "man/clayfilm.1: no section %s, or it is the last", name);
    return *begin && *end ? 0 : -1;
}

/* The line at p (up to its newline) without troff's escapes (\- is a minus, \e a backslash);
 * returns the start of the next line, or NULL at the end. */
static const char *man_line(const char *p, char *out, size_t n)
{
    size_t k = 0;
    for (; *p && *p != '\n'; p++)
        if (k + 1 < n) {
            if (p[0] == '\\' && (p[1] == '-' || p[1] == 'e')) {
                out[k++] = p[1] == '-' ? '-' : '\\';
                p++;
            } else {
                out[k++] = *p;
            }
        }
    out[k] = '\0';
    return *p ? p + 1 : NULL;
}

/* SCENE KEYS names exactly the key table's keys, in its order, each with the default of
 * cf_scene_default() (read back through the table) and its line of help. */
static void test_man_keys(cft *t)
{
    char line[512], help[512], key[64], val[128], dflt[64], got[64], err[512];
    const char *p, *end;
    cf_scene d, probe;
    int i;
    if (man_section(t, "SCENE KEYS", &p, &end)) return;
    cf_scene_default(&d);
    for (i = 0; i < scene_key_count(); i++) {
        const char *b = strstr(p, "\n.TP\n.B \"");
        CFT_REQUIRE(t, b && b < end, "SCENE KEYS ends before key %s", scene_key_name(i));
        b = man_line(b + 9, line, sizeof line);
        CFT_REQUIRE(t, b && sscanf(line, "%63s = %127[^\"]\"", key, val) == 2, "entry: %s", line);
        CFT_CHECK(t, !strcmp(key, scene_key_name(i)), "SCENE KEYS entry %d is '%s', the table "
                  "has '%s' there", i + 1, key, scene_key_name(i));
        probe = d;
        scene_value_text(&d, i, dflt, sizeof dflt);
        got[0] = '\0';
        if (scene_set(&probe, scene_key_name(i), val, err, sizeof err) == 0)
            scene_value_text(&probe, i, got, sizeof got);
        CFT_CHECK(t, !strcmp(got, dflt), "SCENE KEYS: %s = %s, but the default is %s", key, val,
                  dflt);
        p = man_line(b, help, sizeof help);
        scene_key_line(i, line, sizeof line);
        CFT_CHECK(t, !strcmp(help, line), "SCENE KEYS: %s says \"%s\", the table \"%s\"", key,
                  help, line);
        CFT_REQUIRE(t, p != NULL, "SCENE KEYS: the man page ends");
        p--; /* at the newline before the next entry */
    }
    p = strstr(p, "\n.TP\n.B \"");
    CFT_CHECK(t, !p || p > end, "SCENE KEYS lists more keys than the table");
}

/* SUMMARY FIELDS: the summary table's fields, in order, with their meaning. */
static void test_man_summary(cft *t)
{
    char want[512], text_of[512];
    const char *p, *end;
    int i;
    if (man_section(t, "SUMMARY FIELDS", &p, &end)) return;
    for (i = 0; i < summary_field_count; i++) {
        const char *q;
        snprintf(want, sizeof want, "\n.TP\n.B %s\n", summary_fields[i].name);
        q = strstr(p, want);
        CFT_CHECK(t, q && q < end, "SUMMARY FIELDS lacks %s after the fields before it",
                  summary_fields[i].name);
        if (!q || q > end) continue;
        man_line(q + strlen(want), text_of, sizeof text_of);
        CFT_CHECK(t, !strcmp(text_of, summary_fields[i].meaning), "SUMMARY FIELDS: %s says "
                  "\"%s\", the table \"%s\"", summary_fields[i].name, text_of,
                  summary_fields[i].meaning);
        p = q + 1;
    }
}

/* A misspelt command names the commands and the nearest one. */
static void test_unknown_command(cft *t)
{
    char dir[256];
    fresh("cli-command", dir, sizeof dir);
    CFT_CHECK(t, run_cli(dir, "swep x") == EXIT_CF_USAGE, "swep: not a usage error");
    slurp(dir, "stderr.txt", buf, sizeof buf);
    CFT_CHECK(t, strstr(buf, "unknown command 'swep' (did you mean 'sweep'?") &&
                     strstr(buf, "run, sweep, merge, strip, score"), "swep: %s", buf);
    CFT_CHECK(t, run_cli(dir, "mrege x") == EXIT_CF_USAGE && slurp(dir, "stderr.txt", buf,
                                                                     sizeof buf) > 0 &&
                     strstr(buf, "(did you mean 'merge'?"), "mrege: %s", buf);
    CFT_CHECK(t, run_cli(dir, "frobnicate x") == EXIT_CF_USAGE &&
                     slurp(dir, "stderr.txt", buf, sizeof buf) > 0 && !strstr(buf, "did you") &&
                     strstr(buf, "run, sweep, merge, strip, score"), "frobnicate: %s", buf);
    CFT_CHECK(t, run_cli(dir, "") == EXIT_CF_USAGE && slurp(dir, "stderr.txt", buf, sizeof buf) &&
                     strstr(buf, "run, sweep, merge, strip, score"), "no command: %s", buf);
}

/* A path the tutorial writes to, or passes on: "tut/..." or /dev/null after the quotes, a ';'
 * after it and a $PWD/ in front are dropped. 1 when it stays in the working folder. */
static int inside_tut(const char *word)
{
    char w[512];
    size_t n;
    snprintf(w, sizeof w, "%s", word[0] == '"' ? word + 1 : word);
    n = strlen(w);
    if (n && w[n - 1] == ';') w[--n] = '\0';
    if (n && w[n - 1] == '"') w[n - 1] = '\0';
    if (!strncmp(w, "$PWD/", 5)) memmove(w, w + 5, strlen(w + 5) + 1);
    return !strcmp(w, "/dev/null") || !strncmp(w, "tut/", 4) || !strcmp(w, "tut");
}

/* docs/tutorial.md: its commands write under tut/ only (every --out, redirection, strip
 * picture and tool directory, and no other absolute path), and before its first step it
 * names the optional tools that later steps use. */
static void test_tutorial_folder(cft *t)
{
    static char doc[1 << 16];
    static const char *const optional[] = {"python3", "pandas", "gnuplot", "chromium"};
    static const char *const writes[] = {"--out", ">", "--user-data-dir=", "--screenshot=",
                                         "DESTDIR=", "TMPDIR="};
    char line[2048];
    const char *first_step, *p;
    FILE *f = fopen("docs/tutorial.md", "rb");
    size_t n;
    int in_sh = 0, commands = 0;
    CFT_REQUIRE(t, f != NULL, "cannot open docs/tutorial.md");
    n = fread(doc, 1, sizeof doc - 1, f);
    fclose(f);
    doc[n] = '\0';
    first_step = strstr(doc, "\n## 1.");
    CFT_REQUIRE(t, first_step != NULL, "docs/tutorial.md has no '## 1.'");
    for (n = 0; n < sizeof optional / sizeof optional[0]; n++) {
        const char *used = strstr(first_step, optional[n]), *said = strstr(doc, optional[n]);
        CFT_CHECK(t, !used || (said && said < first_step),
                  "the tutorial uses %s but does not say before its first step that it is "
                  "optional", optional[n]);
    }
    CFT_CHECK(t, strstr(doc, "optional") && strstr(doc, "optional") < first_step,
              "the tutorial says which tools are optional only after its first step");
    for (p = doc; *p; p += strlen(line) + (p[strlen(line)] == '\n')) {
        char *word, *save = NULL, prev[512] = "";
        size_t len = strcspn(p, "\n");
        if (len >= sizeof line) len = sizeof line - 1;
        memcpy(line, p, len);
        line[len] = '\0';
        if (!strncmp(line, "```", 3)) {
            in_sh = !in_sh && !strcmp(line, "```sh");
            continue;
        }
        if (!in_sh) continue;
        commands++;
        {
            char copy[2048];
            snprintf(copy, sizeof copy, "%s", line);
            int quoted = 0; /* inside a '...' program (awk, python3): not a path */
            for (word = strtok_r(copy, " \t", &save); word; word = strtok_r(NULL, " \t", &save)) {
                size_t k;
                const char *bare = word[0] == '"' ? word + 1 : word, *q;
                int quotes = 0;
                for (q = word; *q; q++) quotes += *q == '\'';
                if (quoted || quotes) {
                    quoted ^= quotes & 1;
                    prev[0] = '\0';
                    continue;
                }
                CFT_CHECK(t, bare[0] != '/' || inside_tut(word),
                          "tutorial: '%s' names a path outside its folder: %s", word, line);
                for (k = 0; k < sizeof writes / sizeof writes[0]; k++) {
                    const size_t wl = strlen(writes[k]);
                    if (writes[k][wl - 1] == '=' && !strncmp(word, writes[k], wl))
                        CFT_CHECK(t, inside_tut(word + wl), "tutorial: %s outside tut/: %s",
                                  writes[k], line);
                    if (writes[k][wl - 1] != '=' && !strcmp(prev, writes[k]))
                        CFT_CHECK(t, inside_tut(word), "tutorial: %s %s outside tut/: %s",
                                  writes[k], word, line);
                }
                if (!strcmp(prev, "strip"))
                    CFT_CHECK(t, inside_tut(word), "tutorial: strip writes %s: %s", word, line);
                snprintf(prev, sizeof prev, "%s", word);
            }
        }
    }
    CFT_CHECK(t, commands > 10, "tutorial: %d command lines found", commands);
}

static void test_usage_errors(cft *t)
{
    char dir[256];
    fresh("cli-usage", dir, sizeof dir);
    CFT_CHECK(t, run_cli(dir, "") == EXIT_CF_USAGE, "no arguments");
    CFT_CHECK(t, run_cli(dir, "run") == EXIT_CF_USAGE, "run without a scene");
    CFT_CHECK(t, run_cli(dir, "frobnicate x") == EXIT_CF_USAGE, "unknown command");
    expect_failure(t, dir, "run scenes/small.scene --bogus --out " CFT_TMP "/cli-usage/out",
                   EXIT_CF_USAGE, "--bogus", NULL);
    expect_failure(t, dir, "run scenes/small.scene --set L --out " CFT_TMP "/cli-usage/out",
                   EXIT_CF_USAGE, "KEY=VALUE", NULL);
    expect_failure(t, dir, "run scenes/small.scene --workspace -5 --out " CFT_TMP "/cli-usage/out",
                   EXIT_CF_USAGE, "--workspace", NULL);
}

static void test_bad_values(cft *t)
{
    char dir[256];
    fresh("cli-values", dir, sizeof dir);
    expect_failure(t, dir, "run scenes/small.scene --set L=abc --out " CFT_TMP "/cli-values/out",
                   EXIT_CF_INPUT, "--set L=abc", "'abc' is not an integer");
    expect_failure(t, dir, "run scenes/small.scene --set S2=-1 --out " CFT_TMP "/cli-values/out",
                   EXIT_CF_INPUT, "--set S2=-1", "out of range");
    expect_failure(t, dir, "run " CFT_TMP "/cli-values/none.scene --out " CFT_TMP "/cli-values/out",
                   EXIT_CF_INPUT, "none.scene", "cannot open");
}

/* Bad scene files: exit 2 naming the file, the line and the key, nothing written. A file
 * without any key is one of them: nothing runs. */
static void test_bad_scene_files(cft *t)
{
    static const struct { const char *body, *needle; } c[] = {
        {"L = 12\nH = 3\nwibble = 1\n", "bad.scene:3: unknown key 'wibble'"},
        {"# a scene that forgot its keys\n\n",
         "scene file '" CFT_TMP "/cli-bad-scene/bad.scene' sets no key"}};
    char dir[256];
    size_t i;
    fresh("cli-bad-scene", dir, sizeof dir);
    for (i = 0; i < sizeof c / sizeof c[0]; i++) {
        CFT_REQUIRE(t, write_scene(dir, "bad.scene", c[i].body) == 0, "cannot write %s/bad.scene",
                    dir);
        expect_failure(t, dir, "run " CFT_TMP "/cli-bad-scene/bad.scene --out " CFT_TMP
                       "/cli-bad-scene/out", EXIT_CF_INPUT, c[i].needle, NULL);
    }
}

static void test_workspace(cft *t)
{
    char dir[256], err[256], need_text[64];
    cf_scene s;
    size_t need = 0;
    fresh("cli-workspace", dir, sizeof dir);
    cf_scene_default(&s);
    CFT_REQUIRE(t, scene_load("scenes/small.scene", &s, err, sizeof err) == 0, "%s", err);
    CFT_REQUIRE(t, cf_workspace_bytes(&s, &need) == CF_OK, "cf_workspace_bytes failed");
    snprintf(need_text, sizeof need_text, "needs %lu", (unsigned long)need);
    expect_failure(t, dir, "run scenes/small.scene --workspace 100 --out " CFT_TMP "/cli-workspace/out",
                   EXIT_CF_INPUT, "too small", need_text);
}

/* A numerical failure after a good run: the good files stay exactly as they were. */
static void test_numeric_keeps_old(cft *t)
{
    char dir[256], path[512];
    FILE *f;
    fresh("cli-numeric", dir, sizeof dir);
    snprintf(path, sizeof path, "%s/out/events.csv", dir);
    f = fopen(path, "wb");
    CFT_REQUIRE(t, f != NULL, "cannot write %s", path);
    fputs("OLD\n", f);
    fclose(f);
    CFT_CHECK(t, run_cli(dir, "run scenes/small.scene --set max_steps=1 --out "
                              CFT_TMP "/cli-numeric/out") == EXIT_CF_NUMERIC,
              "max_steps=1 did not exit %d", EXIT_CF_NUMERIC);
    slurp(dir, "stderr.txt", buf, sizeof buf);
    CFT_CHECK(t, strstr(buf, "timestep limit"), "stderr: %s", buf);
    CFT_CHECK(t, run_cli(dir, "run scenes/small.scene --set max_updates=1 --out "
                              CFT_TMP "/cli-numeric/out") == EXIT_CF_NUMERIC,
              "max_updates=1 did not exit %d", EXIT_CF_NUMERIC);
    slurp(dir, "out/events.csv", buf, sizeof buf);
    CFT_CHECK(t, !strcmp(buf, "OLD\n"), "a failed run replaced events.csv: %s", buf);
    CFT_CHECK(t, out_extra(dir) == 1, "files other than events.csv appeared in --out");
}

static void test_output_errors(cft *t)
{
    char dir[256];
    fresh("cli-output", dir, sizeof dir);
    expect_failure(t, dir, "run scenes/small.scene --out " CFT_TMP "/cli-output/out/keep.txt",
                   EXIT_CF_OUTPUT, "not a directory", NULL);
    expect_failure(t, dir, "run scenes/small.scene --out " CFT_TMP "/cli-output/no/such",
                   EXIT_CF_OUTPUT, CFT_TMP "/cli-output/no", NULL);
}

static int lines_of(const char *s)
{
    int n = 0;
    for (; *s; s++) n += *s == '\n';
    return n;
}

/* Lines of s that begin a CSV data row (everything after the header). */
static int data_rows(const char *s)
{
    int n = -1;
    for (; *s; s++)
        if (*s == '\n') n++;
    return n;
}

static void test_good_run(cft *t)
{
    char dir[256], err[512], ev_a[BIG];
    const char *p, *scene_part;
    cf_scene want, got;
    int breaks = -1, i;
    fresh("cli-good", dir, sizeof dir);
    CFT_REQUIRE(t, run_cli(dir, "run scenes/small.scene --out " CFT_TMP "/cli-good/out") == 0,
                "good run failed: %s", (slurp(dir, "stderr.txt", buf, sizeof buf), buf));
    slurp(dir, "stdout.txt", out_a, sizeof out_a);
    CFT_CHECK(t, !strncmp(out_a, "scene: scenes/small.scene\nstatus: ok\n", 37), "stdout: %s",
              out_a);
    for (p = out_a, i = 0; i < summary_field_count; i++) { /* the table's fields, in order */
        char key[64];
        snprintf(key, sizeof key, "%s%s:", i ? "\n" : "", summary_fields[i].name);
        p = p ? strstr(p, key) : NULL;
        CFT_CHECK(t, p != NULL, "summary line '%s' missing or out of order: %s", key, out_a);
    }
    CFT_CHECK(t, lines_of(out_a) == summary_field_count, "%d summary lines for %d fields",
              lines_of(out_a), summary_field_count);
    p = strstr(out_a, "\nbreaks: ");
    CFT_CHECK(t, p && sscanf(p, "\nbreaks: %d", &breaks) == 1, "no breaks line");
    slurp(dir, "out/events.csv", ev_a, sizeof ev_a);
    CFT_CHECK(t, !strncmp(ev_a, "timestep,kind,spring,i,j,strain,updates\n", 40),
              "events.csv header: %.60s", ev_a);
    CFT_CHECK(t, data_rows(ev_a) == breaks, "events.csv has %d rows, summary says %d breaks",
              data_rows(ev_a), breaks);
    CFT_CHECK(t, out_extra(dir) == 7, /* the files of run_files.h; check_figures.c reads them */
              "--out should hold keep.txt and the 7 files of src/cli/run_files.h only");

    /* summary.txt = the stdout summary, then a scene dump that reads back to the scene run. */
    slurp(dir, "out/summary.txt", buf, sizeof buf);
    CFT_CHECK(t, !strncmp(buf, out_a, strlen(out_a)), "summary.txt does not start with stdout");
    scene_part = strstr(buf, "\n# The exact scene");
    CFT_REQUIRE(t, scene_part != NULL, "summary.txt has no scene dump");
    cf_scene_default(&want);
    cf_scene_default(&got);
    CFT_REQUIRE(t, scene_load("scenes/small.scene", &want, err, sizeof err) == 0, "%s", err);
    CFT_CHECK(t, scene_parse_text(scene_part, "summary.txt", &got, err, sizeof err) == 0, "%s",
              err);
    CFT_CHECK(t, got.L == want.L && got.H == want.H && got.S2 == want.S2 && got.vth == want.vth &&
                     got.max_updates == want.max_updates, "scene dump differs from the scene");

    /* Again, into the same directory: identical bytes, and still no stray files. */
    CFT_REQUIRE(t, run_cli(dir, "run scenes/small.scene --out " CFT_TMP "/cli-good/out") == 0,
                "second run failed");
    slurp(dir, "stdout.txt", out_b, sizeof out_b);
    CFT_CHECK(t, !strcmp(out_a, out_b), "stdout differs between runs:\n%s\n---\n%s", out_a, out_b);
    slurp(dir, "out/events.csv", buf, sizeof buf);
    CFT_CHECK(t, !strcmp(ev_a, buf), "events.csv differs between runs");
    CFT_CHECK(t, out_extra(dir) == 7, "stray files after the second run");
}

/* --set applies in order on top of the file, and the dump records the result. */
static void test_set_applies(cft *t)
{
    char dir[256];
    fresh("cli-set", dir, sizeof dir);
    CFT_REQUIRE(t, run_cli(dir, "run scenes/small.scene --set stop=first --set S2=1 --set S2=0.07 "
                                "--out " CFT_TMP "/cli-set/out") == 0,
                "run with --set failed: %s", (slurp(dir, "stderr.txt", buf, sizeof buf), buf));
    slurp(dir, "out/summary.txt", buf, sizeof buf);
    CFT_CHECK(t, strstr(buf, "\nstop = first\n") && strstr(buf, "\nS2 = 0.070000000000000007\n"),
              "overrides not recorded: %s", buf);
}

void suite_cli(cft *t)
{
    cft_run(t, "cli/help_version", CFT_QUICK, test_help_version);
    cft_run(t, "cli/help_lists_keys_and_fields", CFT_QUICK, test_help_lists);
    cft_run(t, "cli/man_page_scene_keys", CFT_QUICK, test_man_keys);
    cft_run(t, "cli/man_page_summary_fields", CFT_QUICK, test_man_summary);
    cft_run(t, "cli/unknown_command_suggests", CFT_QUICK, test_unknown_command);
    cft_run(t, "cli/tutorial_stays_in_its_folder", CFT_QUICK, test_tutorial_folder);
    cft_run(t, "cli/usage_errors", CFT_QUICK, test_usage_errors);
    cft_run(t, "cli/bad_values", CFT_QUICK, test_bad_values);
    cft_run(t, "cli/bad_scene_files", CFT_QUICK, test_bad_scene_files);
    cft_run(t, "cli/workspace_too_small", CFT_QUICK, test_workspace);
    cft_run(t, "cli/numeric_failure_keeps_old_files", CFT_QUICK, test_numeric_keeps_old);
    cft_run(t, "cli/output_errors", CFT_QUICK, test_output_errors);
    cft_run(t, "cli/good_run_repeats", CFT_QUICK, test_good_run);
    cft_run(t, "cli/set_applies_in_order", CFT_QUICK, test_set_applies);
}
