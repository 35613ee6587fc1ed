/* run_files.c - the files of `run --out DIR` (list in run_files.h). Each is written to its
 * temporary file in turn; only when all are finished are they renamed, in the same order. */
#include "run_files.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "output.h"
#include "report.h"
#include "scene_file.h"
#include "state_files.h"
#include "summary.h"
#include "svg.h"

#define FIXED_FILES 7

typedef struct run_ctx {
    const char *scene_path;
    const cf_scene *s;
    const cf_sim *sim;
    const film_data *final;
} run_ctx;

/* Write file number k (0..FIXED_FILES-1) to f. */
static int write_fixed(int k, FILE *f, const run_ctx *c)
{
    summary_values v;
    summary_of_sim(&v, c->scene_path, c->sim);
    switch (k) {
    case 0: return report_events(f, c->sim, c->s->L);
    case 1:
        if (summary_write_text(f, &v)) return -1;
        fprintf(f, "\n# The exact scene of this run (a valid scene file):\n");
        scene_write(f, c->s);
        return ferror(f) ? -1 : 0;
    case 2: return summary_write_json(f, &v);
    case 3: return state_write_nodes(f, c->final);
    case 4: return state_write_springs(f, c->final);
    case 5: return state_write_lammps(f, c->final);
    default: return svg_write_film(f, c->final, c->scene_path);
    }
}

static const char *const fixed_name[FIXED_FILES] = {
    "events.csv", "summary.txt", "summary.json", "nodes.csv", "springs.csv", "final.lammpstrj",
    "final.svg"};

int run_files_write(const char *dir, const char *scene_path, const cf_scene *s, const cf_sim *sim,
                    const snap_set *snaps, char *err, size_t errlen)
{
    const int nsnap = snaps ? snaps->count : 0;
    out_file *o;
    film_data final;
    run_ctx c;
    int k, rc = -1;
    char label[300];
    if (snaps && snaps->failed) {
        snprintf(err, errlen, "out of memory for the --snapshots copies");
        return -1;
    }
    snprintf(label, sizeof label, "%.200s: final state", scene_path);
    if (film_from_sim(&final, sim, label)) {
        snprintf(err, errlen, "out of memory for the final state");
        return -1;
    }
    o = calloc((size_t)(FIXED_FILES + nsnap), sizeof *o);
    if (!o) {
        film_free(&final);
        snprintf(err, errlen, "out of memory for the output files");
        return -1;
    }
    c.scene_path = scene_path;
    c.s = s;
    c.sim = sim;
    c.final = &final;
    if (out_mkdir(dir, err, errlen)) goto done;
    for (k = 0; k < FIXED_FILES + nsnap; k++) {
        char name[64];
        int bad;
        const int i = k - FIXED_FILES;
        if (i >= 0 && !snaps->taken[i]) { /* main.c refuses timesteps before a --resume */
            if (snaps->steps[i] > final.step)
                fprintf(stderr, "clayfilm: --snapshots: the run ended at timestep %d, before "
                        "reaching timestep %d: no step_%d.svg\n", final.step, snaps->steps[i],
                        snaps->steps[i]);
            else
                fprintf(stderr, "clayfilm: --snapshots: timestep %d was not recorded in this "
                        "run: no step_%d.svg\n", snaps->steps[i], snaps->steps[i]);
            continue;
        }
        if (i < 0) snprintf(name, sizeof name, "%s", fixed_name[k]);
        else snprintf(name, sizeof name, "step_%d.svg", snaps->steps[i]);
        if (out_open(&o[k], dir, name, err, errlen)) goto done;
        bad = i < 0 ? write_fixed(k, o[k].f, &c)
                    : svg_write_film(o[k].f, &snaps->film[i], scene_path);
        if (bad) {
            snprintf(err, errlen, "cannot write '%s'", o[k].tmp);
            goto done;
        }
        if (out_finish(&o[k], err, errlen)) goto done;
    }
    for (k = 0; k < FIXED_FILES + nsnap; k++)
        if (o[k].pending && out_commit(&o[k], dir, err, errlen)) goto done;
    rc = 0;
done:
    for (k = 0; k < FIXED_FILES + nsnap; k++) out_abort(&o[k]);
    free(o);
    film_free(&final);
    return rc;
}
