/* cortex_m4_main.c - the smallest real program on the core for a Cortex-M4 (bare metal, no heap):
 * default scene at L = 20, H = 8 in a static workspace, a few timesteps. `make cortex-m4` links
 * it against the core built with -ffreestanding and reports flash and RAM. It lives in
 * verify/port/, so it is not part of cftest. CM4_WORKSPACE_BYTES is the exact
 * cf_workspace_bytes() for L = 20, H = 8 on this ABI, measured by mk/port.mk; main() checks it
 * at run time too. */
#include "clayfilm.h"

#ifndef CM4_WORKSPACE_BYTES
#define CM4_WORKSPACE_BYTES 65536u
#endif
#ifndef CM4_STEPS
#define CM4_STEPS 3
#endif

static unsigned char cm4_workspace[CM4_WORKSPACE_BYTES];

/* Results a debugger can read; volatile so the work is not optimised away. */
volatile uint64_t cm4_hash;
volatile int cm4_status;

int main(void)
{
    cf_scene s;
    size_t need = 0;
    cf_sim *sim = 0;
    cf_result r;
    cf_status st;
    int i;
    cf_scene_default(&s);
    s.L = 20;
    s.H = 8;
    st = cf_workspace_bytes(&s, &need);
    if (st != CF_OK || need > sizeof cm4_workspace) return cm4_status = 1;
    st = cf_init(&s, cm4_workspace, sizeof cm4_workspace, &sim);
    if (st != CF_OK) return cm4_status = 2;
    for (i = 0; i < CM4_STEPS && st == CF_OK; i++) st = cf_step(sim);
    cf_result_get(sim, &r);
    cm4_hash = r.hash;
    cm4_status = (int)st;
    return st == CF_OK || st == CF_ERR_DONE ? 0 : 3;
}
