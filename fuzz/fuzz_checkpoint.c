/* fuzz_checkpoint.c - libFuzzer target: cf_checkpoint_restore on arbitrary bytes. The checksum
 * would stop almost every input at the door, so the harness reseals it (rewrites the trailer
 * for the bytes it got) to reach the checks behind it: a restore of nonsense must return a
 * status, never read or write outside the workspace (ASan), and a restored state must be safe
 * to step. Seeds: real checkpoints of a small scene (make fuzz writes them). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "clayfilm.h"
#include "sim.h" /* white-box: a lower update cap for the steps after a restore */

#define REQUIRE(c) do { if (!(c)) { fprintf(stderr, "property failed: %s\n", #c); abort(); } } while (0)

/* The scene the seeds were made from (fuzz/make_checkpoint_seeds.c writes the same one). */
void fuzz_checkpoint_scene(cf_scene *s);
void fuzz_checkpoint_scene(cf_scene *s)
{
    cf_scene_default(s);
    s->L = 6;
    s->H = 3;
    s->S2 = 0.02;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static void *mem;
    static size_t need;
    unsigned char *b = malloc(size ? size : 1);
    cf_scene s;
    cf_sim *sim;
    cf_status st;
    int T;
    REQUIRE(b != NULL);
    memcpy(b, data, size);
    if (size >= 16) { /* reseal: the length field and the trailer, as a writer would */
        uint64_t h;
        int i;
        for (i = 0; i < 8; i++) b[8 + i] = (unsigned char)((uint64_t)size >> (8 * i));
        h = cf_fnv1a64(CF_FNV1A64_INIT, b, size - 8 >= 16 ? size - 8 : 16);
        if (size >= 24)
            for (i = 0; i < 8; i++) b[size - 8 + i] = (unsigned char)(h >> (8 * i));
    }
    fuzz_checkpoint_scene(&s);
    if (!mem) {
        REQUIRE(cf_workspace_bytes(&s, &need) == CF_OK);
        mem = malloc(need);
        REQUIRE(mem != NULL);
    }
    REQUIRE(cf_init(&s, mem, need, &sim) == CF_OK);
    st = cf_checkpoint_restore(sim, b, size);
    REQUIRE(st == CF_OK || st == CF_ERR_CKPT_FORMAT || st == CF_ERR_CKPT_CORRUPT ||
            st == CF_ERR_CKPT_SCENE);
    if (st == CF_OK) {
        cf_result r;
        /* The cap is not part of what is checked here, and nonsense states relax slowly. */
        sim->sc.max_updates = 500;
        for (T = 0; T < 3; T++)
            if (cf_step(sim) != CF_OK) break;
        cf_result_get(sim, &r);
    }
    free(b);
    return 0;
}
