/* check_golden.c - suite "golden": the quick golden set (the scenes named in golden/QUICK) run
 * through the CLI, each compared line by line with golden/NAME.expected. The expected file is
 * the CLI's stdout for `clayfilm run golden/NAME.scene` without its `scene:` line (the path as
 * typed is the only thing that depends on how the CLI was called); see golden/README.md. On a
 * mismatch the test prints the actual summary and the first lines that differ, so a reviewer
 * can tell a harmless change from a broken one without rerunning anything.
 *
 * The CLI is $CFT_CLAYFILM if set, else the clayfilm beside this cftest binary (so build/cov/
 * cftest runs build/cov/clayfilm: the goldens then also check that the coverage and sanitizer
 * builds give the same bits), else build/clayfilm. Run from the repository root. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "runner.h"
#include "util.h"

#define GOLDEN_DIR "golden"
#define MAX_NAMES 64
#define NAME_LEN 128
#define OUT_CAP 65536

static const char *current; /* the scene the running test checks */
static char actual[OUT_CAP], expected[OUT_CAP];

static const char *cli(void) { return cft_clayfilm(); }

/* Names listed in golden/QUICK: one per line, '#' comments, blanks ignored. -1 if unreadable. */
static int quick_names(char names[][NAME_LEN], int cap)
{
    char line[512];
    int n = 0;
    FILE *f = fopen(GOLDEN_DIR "/QUICK", "r");
    if (!f) return -1;
    while (fgets(line, sizeof line, f)) {
        char *p = line, *e;
        char *hash = strchr(line, '#');
        if (hash) *hash = '\0';
        while (*p == ' ' || *p == '\t') p++;
        e = p + strlen(p);
        while (e > p && (e[-1] == '\n' || e[-1] == '\r' || e[-1] == ' ' || e[-1] == '\t')) *--e = '\0';
        if (!*p) continue;
        if (n < cap && strlen(p) < NAME_LEN) {
            strcpy(names[n], p);
            n++;
        }
    }
    fclose(f);
    return n;
}

/* Remove every line that starts with "scene:" (in place). */
static void drop_scene_lines(char *s)
{
    char *r = s, *w = s;
    while (*r) {
        char *nl = strchr(r, '\n');
        size_t len = nl ? (size_t)(nl - r) + 1 : strlen(r);
        if (strncmp(r, "scene:", 6) != 0) {
            memmove(w, r, len);
            w += len;
        }
        r += len;
    }
    *w = '\0';
}

/* Print the first few lines that differ (line by line). */
static void show_diff(const char *want, const char *got)
{
    int line = 1, shown = 0;
    while ((*want || *got) && shown < 8) {
        const char *we = strchr(want, '\n'), *ge = strchr(got, '\n');
        size_t wl = we ? (size_t)(we - want) : strlen(want), gl = ge ? (size_t)(ge - got) : strlen(got);
        if (wl != gl || memcmp(want, got, wl)) {
            printf("    line %d: expected '%.*s'\n", line, (int)wl, want);
            printf("    line %d: actual   '%.*s'\n", line, (int)gl, got);
            shown++;
        }
        want += wl + (we ? 1 : 0);
        got += gl + (ge ? 1 : 0);
        line++;
    }
}

static void test_scene(cft *t)
{
    char cmd[8192], path[512];
    FILE *p;
    size_t n = 0;
    int rc;
    CFT_REQUIRE(t, snprintf(path, sizeof path, GOLDEN_DIR "/%s.expected", current) < (int)sizeof path,
                "name too long");
    CFT_REQUIRE(t, cft_slurp(path, expected, sizeof expected) > 0, "%s missing or empty: run "
                "`make golden-update` and review the diff", path);
    CFT_REQUIRE(t, snprintf(cmd, sizeof cmd, "'%s' run " GOLDEN_DIR "/%s.scene </dev/null", cli(),
                            current) < (int)sizeof cmd, "command too long");
    p = popen(cmd, "r");
    CFT_REQUIRE(t, p, "cannot run %s", cmd);
    while (n < sizeof actual - 1) {
        size_t got = fread(actual + n, 1, sizeof actual - 1 - n, p);
        if (got == 0) break;
        n += got;
    }
    actual[n] = '\0';
    rc = pclose(p);
    CFT_CHECK(t, cft_exit_status(rc) == 0, "%s exited with status %d", cmd, cft_exit_status(rc));
    drop_scene_lines(actual);
    if (strcmp(actual, expected) != 0) {
        CFT_CHECK(t, 0, "%s: output differs from %s; actual output:", current, path);
        fputs(actual, stdout);
        if (n && actual[strlen(actual) - 1] != '\n') fputc('\n', stdout);
        show_diff(expected, actual);
    }
    CFT_CHECK(t, strstr(actual, "\nhash: 0x") || !strncmp(actual, "hash: 0x", 8), "%s: no hash "
              "line in the output", current);
}

/* Every golden/NAME.scene has its NAME.expected, every expected its scene, and every name in
 * QUICK is a scene. */
static void test_files(cft *t)
{
    char names[MAX_NAMES][NAME_LEN], path[512];
    int n = quick_names(names, MAX_NAMES), k, scenes = 0;
    DIR *d;
    struct dirent *e;
    CFT_REQUIRE(t, n > 0, GOLDEN_DIR "/QUICK missing or empty");
    for (k = 0; k < n; k++) {
        FILE *f;
        if (snprintf(path, sizeof path, GOLDEN_DIR "/%s.scene", names[k]) >= (int)sizeof path) continue;
        f = fopen(path, "r");
        CFT_CHECK(t, f != 0, "QUICK names %s, but %s does not exist", names[k], path);
        if (f) fclose(f);
    }
    d = opendir(GOLDEN_DIR);
    CFT_REQUIRE(t, d, "cannot open " GOLDEN_DIR "/");
    while ((e = readdir(d)) != NULL) {
        const size_t len = strlen(e->d_name);
        const char *ext = 0, *other = 0;
        FILE *f;
        if (len > 6 && !strcmp(e->d_name + len - 6, ".scene")) ext = ".scene", other = ".expected";
        else if (len > 9 && !strcmp(e->d_name + len - 9, ".expected")) ext = ".expected", other = ".scene";
        if (!ext) continue;
        if (!strcmp(ext, ".scene")) scenes++;
        if (snprintf(path, sizeof path, GOLDEN_DIR "/%.*s%s", (int)(len - strlen(ext)), e->d_name,
                     other) >= (int)sizeof path)
            continue;
        f = fopen(path, "r");
        CFT_CHECK(t, f != 0, GOLDEN_DIR "/%s has no %s", e->d_name, path);
        if (f) fclose(f);
    }
    closedir(d);
    CFT_CHECK(t, scenes >= n, "%d scenes, %d quick names", scenes, n);
}

void suite_golden(cft *t)
{
    static char names[MAX_NAMES][NAME_LEN];
    char test_name[NAME_LEN + 16];
    int n, k;
    cft_run(t, "golden/files_consistent", CFT_QUICK, test_files);
    if (t->tier < CFT_FULL) return;
    n = quick_names(names, MAX_NAMES);
    for (k = 0; k < n; k++) {
        current = names[k];
        if (snprintf(test_name, sizeof test_name, "golden/%s", names[k]) >= (int)sizeof test_name)
            continue;
        cft_run(t, test_name, CFT_FULL, test_scene);
    }
}
