/* fuzz_scene.c - libFuzzer target: the scene file reader and validator on arbitrary bytes.
 * Properties checked on every input (a failed one aborts, which the fuzzer reports as a crash):
 *   - a rejected input has a non-empty message naming the source;
 *   - an accepted scene passes cf_scene_validate and cf_workspace_bytes;
 *   - scene_write of it reads back to the same text (the canonical form is a fixed point);
 *   - a small accepted scene runs a few timesteps without a crash (faults are status codes),
 *     and its checkpoint restores into another workspace and saves to the same bytes.
 * Build and run: make fuzz-smoke (short), make fuzz (>= 1e6 executions); see mk/fuzz.mk. */
#define _POSIX_C_SOURCE 200809L
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "clayfilm.h"
#include "scene_file.h"

#define REQUIRE(c) do { if (!(c)) { fprintf(stderr, "property failed: %s\n", #c); abort(); } } while (0)

/* scene_write into a malloc'ed NUL-terminated string. */
static char *written(const cf_scene *s)
{
    char *text = NULL;
    size_t n = 0;
    FILE *m = open_memstream(&text, &n);
    REQUIRE(m != NULL);
    scene_write(m, s);
    REQUIRE(fclose(m) == 0);
    return text;
}

/* A few timesteps of a small scene, with the update cap lowered so no input can take long. */
static void run_a_little(cf_scene s)
{
    size_t need = 0, ck = 0, got = 0;
    void *mem, *mem2;
    unsigned char *bytes, *bytes2;
    cf_sim *sim, *sim2;
    int T;
    if ((long)s.L * (s.H + 1) > 60) return;
    if (s.max_updates > 300) s.max_updates = 300;
    if (s.max_steps > 3) s.max_steps = 3;
    REQUIRE(cf_workspace_bytes(&s, &need) == CF_OK);
    mem = malloc(need);
    mem2 = malloc(need);
    REQUIRE(mem && mem2);
    REQUIRE(cf_init(&s, mem, need, &sim) == CF_OK);
    for (T = 0; T < 3; T++) {
        const cf_status st = cf_step(sim);
        REQUIRE(st >= CF_OK && st <= CF_ERR_DONE);
        if (st != CF_OK) break;
    }
    REQUIRE(cf_checkpoint_bytes(sim, &ck) == CF_OK);
    bytes = malloc(ck);
    bytes2 = malloc(ck);
    REQUIRE(bytes && bytes2);
    REQUIRE(cf_checkpoint_save(sim, bytes, ck, &got) == CF_OK && got == ck);
    REQUIRE(cf_init(&s, mem2, need, &sim2) == CF_OK);
    REQUIRE(cf_checkpoint_restore(sim2, bytes, ck) == CF_OK);
    REQUIRE(cf_checkpoint_save(sim2, bytes2, ck, &got) == CF_OK && !memcmp(bytes, bytes2, ck));
    free(bytes);
    free(bytes2);
    free(mem);
    free(mem2);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char err[4096];
    cf_scene s, back;
    size_t need = 0;
    char *text, *text2;
    FILE *f;
    int rc;
    if (size == 0) return 0; /* fmemopen refuses an empty buffer; "" is an all-defaults scene */
    f = fmemopen((void *)data, size, "rb");
    REQUIRE(f != NULL);
    cf_scene_default(&s);
    err[0] = '\0';
    rc = scene_read(f, "fuzz.scene", &s, err, sizeof err);
    fclose(f);
    if (rc != 0) {
        REQUIRE(err[0] != '\0' && strstr(err, "fuzz.scene") != NULL);
        return 0;
    }
    REQUIRE(cf_scene_validate(&s, NULL, NULL) == CF_OK);
    REQUIRE(cf_workspace_bytes(&s, &need) == CF_OK && need > 0);
    text = written(&s);
    cf_scene_default(&back);
    REQUIRE(scene_parse_text(text, "written", &back, err, sizeof err) == 0);
    text2 = written(&back);
    REQUIRE(!strcmp(text, text2));
    free(text);
    free(text2);
    run_a_little(s);
    return 0;
}
