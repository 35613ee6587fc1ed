/* report.c - the break history of a run as events.csv (the format is in report.h). */
#include "report.h"

#include <inttypes.h>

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
