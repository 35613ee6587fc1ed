/* run_scene.c - the firmware's program: one scene (scene_set.h, which verify/cortex_m4_run.sh
 * writes from a golden scene file) in a static workspace of exactly cf_workspace_bytes(), run to
 * the end on the Cortex-M4's soft-double arithmetic. It prints the summary in the CLI's format
 * (so it can be compared line by line with golden/NAME.expected), then "cm4:" lines: sizes,
 * stack high-water mark, and the timer ticks of the run and of a calibration loop of known
 * instruction count (counter.c). Built with CM4_PROBE it only prints the workspace size, which
 * the real build then takes as CM4_WORKSPACE_BYTES: measured on this very ABI. */
#include "clayfilm.h"
#include "counter.h"
#include "scene_set.h"
#include "semihost.h"
#include "startup.h"

#ifdef CM4_PROBE
#define CM4_WORKSPACE_BYTES 1u
#endif
#ifndef CM4_WORKSPACE_BYTES
#error "CM4_WORKSPACE_BYTES: the exact cf_workspace_bytes() of this scene on this ABI"
#endif
#define CM4_SPIN 33554432u /* calibration loop iterations: 2^26 instructions */

static unsigned char cm4_workspace[CM4_WORKSPACE_BYTES];

static void line_int(const char *key, int64_t v)
{
    sh_line l;
    l.n = 0;
    sh_line_str(&l, key);
    sh_line_i64(&l, v);
    sh_line_end(&l);
}

static void summary(const cf_sim *sim)
{
    cf_result r;
    sh_line l;
    const double *w;
    int nw = 0, i;
    cf_result_get(sim, &r);
    w = cf_crack_widths(sim, &nw);
    sh_puts("status: ok\nversion: " CF_VERSION_STRING "\noutcome: ");
    sh_puts(cf_outcome_name(r.outcome));
    sh_puts("\n");
    line_int("t_crack: ", r.t_crack);
    line_int("t_peel: ", r.t_peel);
    line_int("t_hcrack: ", r.t_hcrack);
    line_int("breaks: ", r.breaks);
    line_int("pieces: ", r.pieces);
    line_int("cracks_top: ", r.cracks_top);
    line_int("cracks_through: ", r.cracks_through);
    line_int("cracks_half: ", r.cracks_half);
    line_int("cracks_pieces: ", r.cracks_pieces);
    l.n = 0;
    sh_line_str(&l, "widths:");
    if (!w || nw <= 0) sh_line_str(&l, " -");
    for (i = 0; w && i < nw; i++) {
        sh_line_str(&l, " ");
        sh_line_fixed6(&l, w[i]);
    }
    sh_line_end(&l);
    line_int("steps: ", r.steps);
    line_int("updates: ", r.updates);
    sh_line_str(&l, "fmax: ");
    sh_line_exp3(&l, r.fmax);
    sh_line_end(&l);
    sh_line_str(&l, "hash: 0x");
    sh_line_hex16(&l, r.hash);
    sh_line_end(&l);
}

int main(void)
{
    cf_scene s;
    cf_sim *sim = 0;
    size_t need = 0;
    cf_status st;
    counter c;
    uint64_t spin_ticks, run_ticks;
    cf_scene_default(&s);
    cm4_scene_set(&s);
    st = cf_workspace_bytes(&s, &need);
    line_int("cm4: workspace_bytes: ", (int64_t)need);
#ifdef CM4_PROBE
    return st == CF_OK ? 0 : 2;
#endif
    if (st != CF_OK || need != sizeof cm4_workspace) {
        line_int("cm4: error: the static workspace has ", (int64_t)sizeof cm4_workspace);
        return 2;
    }
    st = cf_init(&s, cm4_workspace, sizeof cm4_workspace, &sim);
    if (st != CF_OK) {
        sh_puts("cm4: error: cf_init: ");
        sh_puts(cf_status_name(st));
        sh_puts("\n");
        return 2;
    }
    counter_start(&c);
    counter_spin(CM4_SPIN);
    spin_ticks = counter_ticks(&c);
    counter_start(&c);
    while (st == CF_OK && !cf_done(sim)) {
        st = cf_step(sim);
        (void)counter_ticks(&c);
    }
    run_ticks = counter_ticks(&c);
    if (st != CF_OK) {
        sh_puts("cm4: error: the run failed: ");
        sh_puts(cf_status_name(st));
        sh_puts("\n");
        return 3;
    }
    summary(sim);
    line_int("cm4: L: ", s.L);
    line_int("cm4: H: ", s.H);
    line_int("cm4: nodes: ", cf_node_count(sim));
    line_int("cm4: springs: ", cf_spring_count(sim));
    line_int("cm4: stack_used: ", (int64_t)cm4_stack_used());
    line_int("cm4: stack_size: ", (int64_t)cm4_stack_size());
    line_int("cm4: spin_instructions: ", 2 * (int64_t)CM4_SPIN);
    line_int("cm4: spin_ticks: ", (int64_t)spin_ticks);
    line_int("cm4: run_ticks: ", (int64_t)run_ticks);
    return 0;
}
