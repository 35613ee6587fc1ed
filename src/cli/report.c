/* report.c - the run summary and the break history, in the formats documented in report.h.
 * Only values that depend on the scene go here, so two runs of one scene print identical bytes. */
#include "report.h"

#include <inttypes.h>

int report_summary(FILE *f, const char *scene_path, const cf_sim *sim)
{
    cf_result r;
    const double *w;
    int nw = 0, i;
    cf_result_get(sim, &r);
    w = cf_crack_widths(sim, &nw);
    fprintf(f, "scene: %s\n", scene_path);
    fprintf(f, "status: ok\n");
    fprintf(f, "version: %s\n", CF_VERSION_STRING);
    fprintf(f, "outcome: %s\n", cf_outcome_name(r.outcome));
    fprintf(f, "t_crack: %d\n", r.t_crack);
    fprintf(f, "t_peel: %d\n", r.t_peel);
    fprintf(f, "t_hcrack: %d\n", r.t_hcrack);
    fprintf(f, "breaks: %d\n", r.breaks);
    fprintf(f, "pieces: %d\n", r.pieces);
    fprintf(f, "cracks_top: %d\n", r.cracks_top);
    fprintf(f, "cracks_through: %d\n", r.cracks_through);
    fprintf(f, "cracks_half: %d\n", r.cracks_half);
    fprintf(f, "cracks_pieces: %d\n", r.cracks_pieces);
    fprintf(f, "widths:");
    if (!w || nw <= 0) fprintf(f, " -");
    for (i = 0; w && i < nw; i++) fprintf(f, " %.6f", w[i]);
    fprintf(f, "\n");
    fprintf(f, "steps: %d\n", r.steps);
    fprintf(f, "updates: %" PRId64 "\n", r.updates);
    fprintf(f, "fmax: %.3e\n", r.fmax);
    fprintf(f, "hash: 0x%016" PRIx64 "\n", r.hash);
    return ferror(f) ? -1 : 0;
}

int report_events(FILE *f, const cf_sim *sim, int L)
{
    static const char kind_letter[] = {'h', 'v', 'a'};
    const cf_break_event *ev;
    int n = 0, k;
    ev = cf_breaks(sim, &n);
    if (L < 1) return -1;
    fprintf(f, "timestep,kind,spring,i,j,strain,updates\n");
    for (k = 0; ev && k < n; k++) {
        cf_spring_state ss;
        if (cf_spring_info(sim, ev[k].spring, &ss) != CF_OK) return -1;
        fprintf(f, "%d,%c,%d,%d,%d,%.17g,%" PRId64 "\n", ev[k].timestep,
                (unsigned)ss.kind < 3 ? kind_letter[ss.kind] : '?', ev[k].spring, ss.a % L,
                ss.a / L, ev[k].strain, ev[k].updates);
    }
    return ferror(f) ? -1 : 0;
}
