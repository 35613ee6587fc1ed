/* fuzz_checkpoint_file.c - libFuzzer target: the CLI's checkpoint file reader (ckpt_parse, the
 * body of `clayfilm run --resume FILE`) on arbitrary bytes. The harness rewrites the last line
 * as a correct "checksum: " line for the bytes before it, so inputs get past the checksum to
 * the header, size and scene-text checks. Properties: a rejected file has a message naming it;
 * an accepted one has a valid scene, and restoring its state into a fresh sim of that scene
 * returns a status (never a crash: ASan). Seeds: checkpoint files written by make fuzz. */
#define _POSIX_C_SOURCE 200809L
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "checkpoint.h"

#define REQUIRE(c) do { if (!(c)) { fprintf(stderr, "property failed: %s\n", #c); abort(); } } while (0)
#define SUM_LINE 27

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char err[8192], line[SUM_LINE + 1];
    unsigned char *b = malloc(size + SUM_LINE);
    ckpt_file f;
    size_t n = size;
    REQUIRE(b != NULL);
    memcpy(b, data, size);
    /* reseal: replace a trailing checksum line (or append one) */
    if (n >= SUM_LINE && !memcmp(b + n - SUM_LINE, "checksum: ", 10)) n -= SUM_LINE;
    snprintf(line, sizeof line, "checksum: %016" PRIx64 "\n",
             cf_fnv1a64(CF_FNV1A64_INIT, b, n));
    memcpy(b + n, line, SUM_LINE);
    n += SUM_LINE;
    err[0] = '\0';
    if (ckpt_parse(b, n, "fuzz.ckpt", &f, err, sizeof err) != 0) {
        REQUIRE(err[0] != '\0' && strstr(err, "fuzz.ckpt") != NULL);
    } else {
        size_t need = 0;
        cf_sim *sim;
        void *mem;
        REQUIRE(cf_scene_validate(&f.scene, NULL, NULL) == CF_OK);
        REQUIRE(cf_workspace_bytes(&f.scene, &need) == CF_OK);
        if (need < ((size_t)64 << 20) && (mem = malloc(need)) != NULL) {
            REQUIRE(cf_init(&f.scene, mem, need, &sim) == CF_OK);
            (void)ckpt_restore("fuzz.ckpt", sim, &f, err, sizeof err);
            free(mem);
        }
        ckpt_free(&f);
    }
    free(b);
    return 0;
}
