/* sweep.c - the command lines of `clayfilm sweep` and `clayfilm merge` (sweep.h): the options,
 * then the job: the runs here (sweep_pool.c), one run (sweep_rows.c), the job lists
 * (sweep_jobs.c) or the merge (sweep_merge.c). */
#include "sweep.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exit_codes.h"
#include "output.h"
#include "sweep_jobs.h"
#include "sweep_merge.h"
#include "sweep_pool.h"
#include "sweep_rows.h"
#include "sweep_spec.h"
#include "text.h"

static int usage(const char *msg)
{
    fprintf(stderr,
            "clayfilm: %s\n"
            "usage: clayfilm sweep SPEC --out DIR [-j N | --list | --slurm | --only K]\n"
            "       clayfilm merge SPEC --out DIR\n", msg);
    return EXIT_CF_USAGE;
}

int sweep_main(int argc, char **argv)
{
    const char *spec = NULL, *dir = NULL;
    char err[3 * OUT_PATH_MAX];
    unsigned long long n;
    long only = -1;
    int i, jobs = 1, list = 0, slurm = 0, code;
    sweep *w;
    for (i = 2; i < argc; i++) {
        const char *o = argv[i];
        int has = i + 1 < argc;
        if (!strcmp(o, "--out") && has) dir = argv[++i];
        else if (!strcmp(o, "-j") && has) {
            if (text_whole(argv[++i], 1024, &n)) return usage("-j takes a whole number 1..1024");
            jobs = (int)n;
        } else if (!strcmp(o, "--only") && has) {
            if (text_whole(argv[++i], SWEEP_MAX_RUNS, &n))
                return usage("--only takes a run number K >= 0");
            only = (long)n;
        } else if (!strcmp(o, "--list")) list = 1;
        else if (!strcmp(o, "--slurm")) slurm = 1;
        else if (o[0] != '-' && !spec) spec = o;
        else return usage("bad or incomplete argument");
    }
    if (!spec || !dir) return usage("a sweep needs SPEC and --out DIR");
    if (list + slurm + (only >= 0) + (jobs != 1) > 1)
        return usage("-j, --list, --slurm and --only exclude each other");
    if (!strcmp(argv[1], "merge") && (list || slurm || only >= 0 || jobs != 1))
        return usage("merge takes only SPEC and --out DIR");
    if (!(w = malloc(sizeof *w))) return EXIT_CF_INPUT;
    if (sweep_load(w, spec, err, sizeof err)) {
        fprintf(stderr, "clayfilm: %s\n", err);
        free(w);
        return EXIT_CF_INPUT;
    }
    if (out_mkdir(dir, err, sizeof err)) {
        fprintf(stderr, "clayfilm: %s\n", err);
        free(w);
        return EXIT_CF_OUTPUT;
    }
    if (!strcmp(argv[1], "merge")) code = sweep_merge(w, dir);
    else if (only >= 0 && only < w->runs)
        code = sweep_run_done(w, dir, only) ? EXIT_CF_OK : sweep_run_row(w, dir, only);
    else if (only >= 0) code = usage("--only K needs 0 <= K < number of runs");
    else if (list) sweep_jobs_list(stdout, w, argv[0], dir), code = EXIT_CF_OK;
    else if (slurm) sweep_jobs_slurm(stdout, w, argv[0], dir), code = EXIT_CF_OK;
    else code = sweep_pool_run(w, dir, jobs);
    free(w);
    return code;
}
