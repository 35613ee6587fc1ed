/* workspace_bytes.c - print cf_workspace_bytes() for the (L, H) pairs on the command line, and
 * with --run also run cf_scene_default() at that size to the end and print its hash. Built by
 * mk/port.mk for the host and for the bare-metal ARM EABI (the Cortex-M4's data layout and
 * soft-double arithmetic, run under qemu-arm with semihosting), so the Cortex-M4 figures are
 * measured on the target's own ABI. It lives in verify/port/, so it is not part of cftest.
 * Usage: workspace_bytes [--run] L H [L H ...] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "clayfilm.h"
#include "sim.h"

int main(int argc, char **argv)
{
    int i, run = 0, bad = 0;
    printf("layout: sizeof(void *) = %u, sizeof(cf_scene) = %u, sizeof(struct cf_sim) = %u, "
           "sizeof(cf_break_event) = %u\n",
           (unsigned)sizeof(void *), (unsigned)sizeof(cf_scene), (unsigned)sizeof(struct cf_sim),
           (unsigned)sizeof(cf_break_event));
    for (i = 1; i < argc; i++) {
        cf_scene s;
        size_t n = 0;
        cf_status st;
        if (!strcmp(argv[i], "--run")) { run = 1; continue; }
        if (i + 1 >= argc) { fprintf(stderr, "usage: workspace_bytes [--run] L H ...\n"); return 2; }
        cf_scene_default(&s);
        s.L = atoi(argv[i]);
        s.H = atoi(argv[i + 1]);
        i++;
        st = cf_workspace_bytes(&s, &n);
        if (st != CF_OK) {
            printf("L=%d H=%d workspace_bytes: %s\n", s.L, s.H, cf_status_name(st));
            bad = 1;
            continue;
        }
        printf("L=%d H=%d workspace_bytes=%lu\n", s.L, s.H, (unsigned long)n);
        if (run) {
            void *mem = malloc(n);
            cf_sim *sim = 0;
            cf_result r;
            if (!mem) { printf("  out of memory\n"); bad = 1; continue; }
            st = cf_init(&s, mem, n, &sim);
            if (st == CF_OK) st = cf_run(sim);
            if (sim) {
                cf_result_get(sim, &r);
                printf("L=%d H=%d run: %s steps=%d updates=%lu breaks=%d outcome=%s hash: %08lx%08lx\n",
                       s.L, s.H, cf_status_name(st), r.steps, (unsigned long)r.updates, r.breaks,
                       cf_outcome_name(r.outcome), (unsigned long)(r.hash >> 32),
                       (unsigned long)(r.hash & 0xfffffffful));
            } else {
                printf("L=%d H=%d run: %s\n", s.L, s.H, cf_status_name(st));
            }
            if (st != CF_OK) bad = 1;
            free(mem);
        }
    }
    return bad;
}
