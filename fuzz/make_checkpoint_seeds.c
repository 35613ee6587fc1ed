/* make_checkpoint_seeds.c - writes checkpoints of the fuzz_checkpoint scene at timesteps
 * 0, 1, 2, 4, 8 and at the end into the directory argv[1]: the seed corpus of fuzz_checkpoint. */
#include <stdio.h>
#include <stdlib.h>

#include "clayfilm.h"

void fuzz_checkpoint_scene(cf_scene *s);

int main(int argc, char **argv)
{
    static const int at[] = {0, 1, 2, 4, 8, 1000};
    cf_scene s;
    size_t need, n, got;
    void *mem;
    cf_sim *sim;
    int k, T = 0;
    if (argc != 2) return 2;
    fuzz_checkpoint_scene(&s);
    if (cf_workspace_bytes(&s, &need) != CF_OK || !(mem = malloc(need)) ||
        cf_init(&s, mem, need, &sim) != CF_OK)
        return 1;
    for (k = 0; k < 6; k++) {
        char path[4096];
        unsigned char *b;
        FILE *f;
        while (T < at[k] && !cf_done(sim) && cf_step(sim) == CF_OK) T++;
        cf_checkpoint_bytes(sim, &n);
        b = malloc(n);
        if (!b || cf_checkpoint_save(sim, b, n, &got) != CF_OK) return 1;
        snprintf(path, sizeof path, "%s/ckpt_T%d", argv[1], T);
        f = fopen(path, "wb");
        if (!f || fwrite(b, 1, n, f) != n || fclose(f)) return 1;
        free(b);
    }
    free(mem);
    return 0;
}
