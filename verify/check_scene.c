/* check_scene.c - suite_scene: the scene file parser and writer (src/cli/scene_file.c). Each
 * error class must fail AND name the line and the key, since that is what a user acts on. */
#define _POSIX_C_SOURCE 200809L /* mkdir */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "runner.h"
#include "scene_file.h"

#define ERRLEN 512

/* Parse text on top of the defaults; returns scene_parse_text's result, message in err. */
static int parse(const char *text, cf_scene *s, char *err)
{
    cf_scene_default(s);
    err[0] = '\0';
    return scene_parse_text(text, "t.scene", s, err, ERRLEN);
}

/* Key by key, through the key table: struct padding is not part of a scene, and the canonical
 * spelling (%.17g for doubles) is the same exactly when the values are. */
static int scenes_equal(const cf_scene *a, const cf_scene *b)
{
    char va[64], vb[64];
    int i;
    if (a->magic != b->magic) return 0;
    for (i = 0; i < scene_key_count(); i++) {
        scene_value_text(a, i, va, sizeof va);
        scene_value_text(b, i, vb, sizeof vb);
        if (strcmp(va, vb)) return 0;
    }
    return 1;
}

static void test_good(cft *t)
{
    cf_scene s;
    char err[ERRLEN];
    const char *text = "# a comment line\n"
                       "\n"
                       "L = 40\n"
                       "  H=5   # trailing comment\n"
                       "S2 = 0.065\r\n"
                       "\tcriterion = force\n"
                       "breaks = until_stable\n"
                       "adhesion_dries = yes\n"
                       "tension_only = false\n"
                       "vth = 1e-4\n"
                       "slip_rule = coulomb\n"
                       "stop = first\n"
                       "max_updates = 5000000000\n"
                       "td = 30"; /* no final newline */
    CFT_REQUIRE(t, parse(text, &s, err) == 0, "good text rejected: %s", err);
    CFT_CHECK(t, s.L == 40, "L = %d", s.L);
    CFT_CHECK(t, s.H == 5, "H = %d", s.H);
    CFT_CHECK(t, s.S2 == 0.065, "S2 = %.17g", s.S2);
    CFT_CHECK(t, s.S1 == 0.1, "S1 kept its default, got %.17g", s.S1);
    CFT_CHECK(t, s.criterion == CF_CRIT_FORCE, "criterion = %d", (int)s.criterion);
    CFT_CHECK(t, s.breaks == CF_BREAK_UNTIL_STABLE, "breaks = %d", (int)s.breaks);
    CFT_CHECK(t, s.adhesion_dries == 1, "adhesion_dries = %d", s.adhesion_dries);
    CFT_CHECK(t, s.tension_only == 0, "tension_only = %d", s.tension_only);
    CFT_CHECK(t, s.vth == 1e-4, "vth = %.17g", s.vth);
    CFT_CHECK(t, s.slip_rule == CF_SLIP_COULOMB, "slip_rule = %d", (int)s.slip_rule);
    CFT_CHECK(t, s.stop == CF_STOP_FIRST, "stop = %d", (int)s.stop);
    CFT_CHECK(t, s.max_updates == (int64_t)5000000000LL, "max_updates beyond int range");
    CFT_CHECK(t, s.td == 30, "td on a last line without newline = %d", s.td);
}

/* text must be rejected with a message containing every one of the needles. */
static void expect_error(cft *t, const char *text, const char *n1, const char *n2,
                         const char *n3)
{
    cf_scene s;
    char err[ERRLEN];
    int rc = parse(text, &s, err);
    CFT_CHECK(t, rc != 0, "accepted: \"%s\"", text);
    CFT_CHECK(t, !n1 || strstr(err, n1), "message for \"%s\" lacks \"%s\": %s", text, n1, err);
    CFT_CHECK(t, !n2 || strstr(err, n2), "message for \"%s\" lacks \"%s\": %s", text, n2, err);
    CFT_CHECK(t, !n3 || strstr(err, n3), "message for \"%s\" lacks \"%s\": %s", text, n3, err);
}

static void test_errors(cft *t)
{
    expect_error(t, "L = 20\nfoo = 1\n", "t.scene:2:", "'foo'", "unknown");
    expect_error(t, "L = 20\nH = 4\n# x\nL = 30\n", "t.scene:4:", "'L'", "line 1");
    expect_error(t, "H = 4\nL = abc\n", "t.scene:2:", "'L'", "not an integer");
    expect_error(t, "\n\n\nS2 = -1\n", "t.scene:4:", "'S2'", "out of range (must be");
    expect_error(t, "S2 = nan\n", "t.scene:1:", "'S2'", "not a number");
    expect_error(t, "S2 = NAN\n", "t.scene:1:", "'S2'", "not a number");
    expect_error(t, "H = 3\nL = 1.5\n", "t.scene:2:", "'L'", "not an integer");
    expect_error(t, "H = 3\nL 20\n", "t.scene:2:", "L 20", "expected 'key = value'");
    expect_error(t, "S2 = 0.1x\n", "t.scene:1:", "'S2'", "'0.1x'");
    expect_error(t, "S2 = 0.1 0.2\n", "t.scene:1:", "'S2'", NULL);
    expect_error(t, "S2 =\n", "t.scene:1:", "'S2'", "missing value");
    expect_error(t, "= 3\n", "t.scene:1:", "no key", NULL);
    expect_error(t, "L = 99999999999\n", "t.scene:1:", "'L'", "range of int");
    expect_error(t, "L = 0x14\n", "t.scene:1:", "'L'", "not an integer");
    expect_error(t, "S1 = inf\n", "t.scene:1:", "'S1'", "not finite");
    expect_error(t, "S1 = 1e999\n", "t.scene:1:", "'S1'", "overflows");
    expect_error(t, "vth = -1\n", "t.scene:1:", "'vth'", "out of range");
    expect_error(t, "vth = -inf\n", "t.scene:1:", "'vth'", "out of range");
    expect_error(t, "criterion = Force\n", "t.scene:1:", "'criterion'", "force|stagnation");
    expect_error(t, "tension_only = 2\n", "t.scene:1:", "'tension_only'", "boolean");
    expect_error(t, "l = 20\n", "t.scene:1:", "'l'", "unknown"); /* keys are case-sensitive */
    expect_error(t, "max_updates = 0\n", "t.scene:1:", "'max_updates'", "out of range");
}

static void test_inf_and_comments(cft *t)
{
    cf_scene s;
    char err[ERRLEN];
    CFT_CHECK(t, parse("vth = 0.001\nvth2 = 1\n", &s, err) != 0, "vth2 accepted");
    CFT_REQUIRE(t, parse("vth = inf\n", &s, err) == 0, "vth = inf rejected: %s", err);
    CFT_CHECK(t, isinf(s.vth) && s.vth > 0, "vth = inf gave %g", s.vth);
    CFT_REQUIRE(t, parse("vth = 0  # no threshold\nS2 = 0.07# tight\n", &s, err) == 0,
                "trailing comments rejected: %s", err);
    CFT_CHECK(t, s.vth == 0.0 && s.S2 == 0.07, "trailing comment changed values: %g %g", s.vth,
              s.S2);
    CFT_CHECK(t, parse("", &s, err) == 0, "empty text rejected: %s", err);
    CFT_CHECK(t, parse("# only\n\n   \n", &s, err) == 0, "comment-only text rejected: %s", err);
}

/* A scene file that sets no key (empty, blank, comments only) is an error, not the default
 * film; a text (a checkpoint's or a summary's scene) may still be empty. */
static void test_file_sets_no_key(cft *t)
{
    static const char *const bodies[] = {"", "\n\n", "# nothing here\n  # nor here\n"};
    cf_scene s;
    char err[ERRLEN];
    size_t i;
    mkdir(CFT_TMP, 0777);
    for (i = 0; i < sizeof bodies / sizeof bodies[0]; i++) {
        FILE *f = fopen(CFT_TMP "/scene-test-empty.scene", "wb");
        CFT_REQUIRE(t, f != NULL, "cannot create " CFT_TMP "/scene-test-empty.scene");
        fputs(bodies[i], f);
        fclose(f);
        cf_scene_default(&s);
        err[0] = '\0';
        CFT_CHECK(t, scene_load(CFT_TMP "/scene-test-empty.scene", &s, err, sizeof err) != 0,
                  "scene file %d (no key) accepted", (int)i);
        CFT_CHECK(t, strstr(err, "scene file '" CFT_TMP "/scene-test-empty.scene' sets no key"),
                  "message: %s", err);
        f = fopen(CFT_TMP "/scene-test-empty.scene", "rb");
        CFT_REQUIRE(t, f != NULL, "cannot reopen the scene");
        CFT_CHECK(t, scene_read(f, "x.scene", &s, err, sizeof err) != 0 &&
                         strstr(err, "'x.scene' sets no key"), "scene_read: %s", err);
        fclose(f);
    }
    remove(CFT_TMP "/scene-test-empty.scene");
}

/* An unknown key names the nearest keys: ties closest character first, case ignored, and no
 * guess for a word nothing resembles. */
static void test_unknown_suggests(cft *t)
{
    static const struct { const char *key, *want; } c[] = {
        {"S3", "unknown key 'S3' (did you mean 'S2' or 'S1'?)"},
        {"l", "unknown key 'l' (did you mean 'L'?)"},
        {"max_step", "(did you mean 'max_steps'?)"},
        {"critrion", "(did you mean 'criterion'?)"},
        {"dryschedule", "(did you mean 'dry_schedule'?)"},
        {"wibble", "unknown key 'wibble' (scenes/default.scene lists every key)"},
        {"x", "unknown key 'x' (scenes/default.scene lists every key)"}};
    cf_scene s;
    char err[ERRLEN];
    size_t i;
    for (i = 0; i < sizeof c / sizeof c[0]; i++) {
        cf_scene_default(&s);
        err[0] = '\0';
        CFT_CHECK(t, scene_set(&s, c[i].key, "1", err, sizeof err) != 0 && strstr(err, c[i].want),
                  "%s: want \"%s\", got \"%s\"", c[i].key, c[i].want, err);
    }
}

/* scene_write must print a scene file that reads back to the identical scene. */
static void test_roundtrip(cft *t)
{
    cf_scene a, b;
    char err[ERRLEN], text[4096];
    size_t n;
    FILE *f = tmpfile();
    CFT_REQUIRE(t, f != NULL, "tmpfile failed");
    CFT_REQUIRE(t, parse("S2 = 0.1234567890123456789\nvth = 1e-4\nb = 0.3\ndt = 1e-3\n"
                         "criterion = force\nstop = both\nmax_updates = 9876543210\n",
                         &a, err) == 0, "setup rejected: %s", err);
    scene_write(f, &a);
    rewind(f);
    n = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[n] = '\0';
    CFT_REQUIRE(t, parse(text, &b, err) == 0, "scene_write output rejected: %s\n%s", err, text);
    CFT_CHECK(t, scenes_equal(&a, &b), "round trip changed the scene:\n%s", text);
    CFT_CHECK(t, strstr(text, "vth = 0.0001") != NULL, "vth not canonical:\n%s", text);
    cf_scene_default(&a);
    f = tmpfile();
    CFT_REQUIRE(t, f != NULL, "tmpfile failed");
    scene_write(f, &a);
    rewind(f);
    n = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[n] = '\0';
    CFT_CHECK(t, strstr(text, "vth = inf\n") != NULL, "default vth not written as inf:\n%s", text);
    CFT_CHECK(t, parse(text, &b, err) == 0 && scenes_equal(&a, &b), "default round trip: %s", err);
}

static void test_set(cft *t)
{
    cf_scene s;
    char err[ERRLEN];
    cf_scene_default(&s);
    CFT_CHECK(t, scene_set(&s, "S2", "0.06", err, sizeof err) == 0 && s.S2 == 0.06,
              "S2=0.06: %s", err);
    CFT_CHECK(t, scene_set(&s, "S2", "-1", err, sizeof err) != 0, "S2=-1 accepted");
    CFT_CHECK(t, strstr(err, "'S2'") && strstr(err, "-1") && strstr(err, "out of range"),
              "S2=-1 message: %s", err);
    CFT_CHECK(t, s.S2 == 0.06, "a rejected value changed the scene: S2 = %g", s.S2);
    CFT_CHECK(t, scene_set(&s, "nope", "1", err, sizeof err) != 0 && strstr(err, "'nope'"),
              "unknown key: %s", err);
    CFT_CHECK(t, scene_set(&s, "L", "abc", err, sizeof err) != 0 && strstr(err, "'L'"),
              "L=abc: %s", err);
    CFT_CHECK(t, scene_set(&s, "L", "16", err, sizeof err) == 0 && s.L == 16, "L=16: %s", err);
}

/* The final whole-scene check names the source and the key. */
static void test_check(cft *t)
{
    cf_scene s;
    char err[ERRLEN];
    cf_scene_default(&s);
    CFT_CHECK(t, scene_check(&s, "x.scene", err, sizeof err) == 0, "default invalid: %s", err);
    s.H = 0;
    CFT_CHECK(t, scene_check(&s, "x.scene", err, sizeof err) != 0, "H = 0 passed");
    CFT_CHECK(t, strstr(err, "x.scene") && strstr(err, "'H'"), "message: %s", err);
    s.magic = 0;
    CFT_CHECK(t, scene_check(&s, "x.scene", err, sizeof err) != 0, "no magic passed");
}

/* scenes/default.scene must list every key of the table, once (scene_load refuses a key twice
 * and any other), at exactly cf_scene_default()'s value. */
static void test_default_file(cft *t)
{
    cf_scene s, d;
    char err[ERRLEN], text[16384], pat[64];
    FILE *f;
    size_t n;
    int i;
    cf_scene_default(&s);
    cf_scene_default(&d);
    CFT_REQUIRE(t, scene_load("scenes/default.scene", &s, err, sizeof err) == 0, "%s", err);
    CFT_CHECK(t, scenes_equal(&s, &d), "scenes/default.scene differs from cf_scene_default()");
    f = fopen("scenes/default.scene", "rb");
    CFT_REQUIRE(t, f != NULL, "cannot reopen scenes/default.scene");
    n = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[n] = '\0';
    for (i = 0; i < scene_key_count(); i++) {
        const char *at;
        snprintf(pat, sizeof pat, "\n%s = ", scene_key_name(i));
        at = strstr(text, pat);
        CFT_CHECK(t, at != NULL, "default.scene lacks key %s", scene_key_name(i));
        CFT_CHECK(t, !at || !strstr(at + 1, pat), "default.scene sets %s twice",
                  scene_key_name(i));
    }
    cf_scene_default(&s);
    CFT_CHECK(t, scene_load("scenes/small.scene", &s, err, sizeof err) == 0, "%s", err);
    CFT_CHECK(t, s.L == 12 && s.H == 3, "small.scene: L = %d, H = %d", s.L, s.H);
}

static void test_load_errors(cft *t)
{
    cf_scene s;
    char err[ERRLEN];
    FILE *f;
    long i;
    cf_scene_default(&s);
    CFT_CHECK(t, scene_load("build/no/such.scene", &s, err, sizeof err) != 0, "missing file");
    CFT_CHECK(t, strstr(err, "build/no/such.scene") != NULL, "message: %s", err);
    mkdir(CFT_TMP, 0777);
    f = fopen(CFT_TMP "/scene-test-big.scene", "wb");
    CFT_REQUIRE(t, f != NULL, "cannot create " CFT_TMP "/scene-test-big.scene");
    for (i = 0; i <= SCENE_MAX_FILE_BYTES / 16; i++) fputs("# padding......\n", f);
    fclose(f);
    CFT_CHECK(t, scene_load(CFT_TMP "/scene-test-big.scene", &s, err, sizeof err) != 0,
              "file over the size limit accepted");
    CFT_CHECK(t, strstr(err, "larger than"), "message: %s", err);
    remove(CFT_TMP "/scene-test-big.scene");
    f = fopen(CFT_TMP "/scene-test-err.scene", "wb");
    CFT_REQUIRE(t, f != NULL, "cannot create " CFT_TMP "/scene-test-err.scene");
    fputs("L = 20\n\nS2 = -1\n", f);
    fclose(f);
    CFT_CHECK(t, scene_load(CFT_TMP "/scene-test-err.scene", &s, err, sizeof err) != 0, "S2=-1");
    CFT_CHECK(t, strstr(err, CFT_TMP "/scene-test-err.scene:3: key 'S2'"), "message: %s", err);
    remove(CFT_TMP "/scene-test-err.scene");
}

void suite_scene(cft *t)
{
    cft_run(t, "scene/parse_good", CFT_QUICK, test_good);
    cft_run(t, "scene/errors_name_line_and_key", CFT_QUICK, test_errors);
    cft_run(t, "scene/inf_and_comments", CFT_QUICK, test_inf_and_comments);
    cft_run(t, "scene/write_roundtrip", CFT_QUICK, test_roundtrip);
    cft_run(t, "scene/set", CFT_QUICK, test_set);
    cft_run(t, "scene/check", CFT_QUICK, test_check);
    cft_run(t, "scene/default_file", CFT_QUICK, test_default_file);
    cft_run(t, "scene/load_errors", CFT_QUICK, test_load_errors);
    cft_run(t, "scene/file_sets_no_key", CFT_QUICK, test_file_sets_no_key);
    cft_run(t, "scene/unknown_key_suggests", CFT_QUICK, test_unknown_suggests);
}
