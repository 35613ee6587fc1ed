/* sweep_jobs.c - the job lists of a sweep (sweep_jobs.h). */
#include "sweep_jobs.h"

#include "sweep_rows.h"

void sweep_jobs_list(FILE *f, const sweep *w, const char *exe, const char *dir)
{
    long run;
    for (run = 0; run < w->runs; run++)
        if (!sweep_run_done(w, dir, run))
            fprintf(f, "%s sweep %s --out %s --only %ld\n", exe, w->spec, dir, run);
}

void sweep_jobs_slurm(FILE *f, const sweep *w, const char *exe, const char *dir)
{
    fprintf(f, "#!/bin/bash\n"
               "#SBATCH --job-name=clayfilm-sweep\n"
               "#SBATCH --array=0-%ld\n"
               "#SBATCH --ntasks=1\n"
               "#SBATCH --cpus-per-task=1\n"
               "# One array task per run; a finished run is skipped, so resubmitting resumes.\n"
               "exec %s sweep %s --out %s --only \"$SLURM_ARRAY_TASK_ID\"\n",
            w->runs - 1, exe, w->spec, dir);
}
