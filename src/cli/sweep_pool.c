/* sweep_pool.c - the local process pool of a sweep (sweep_pool.h). A child per run keeps one
 * run's crash or memory from touching the others, and the row files make the pool restartable:
 * a finished run is skipped. */
#define _POSIX_C_SOURCE 200809L
#include "sweep_pool.h"

#include <stdio.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "exit_codes.h"
#include "sweep_rows.h"

int sweep_pool_run(const sweep *w, const char *dir, int jobs)
{
    long run, skipped = 0, ran = 0, failed = 0, failed_before = 0;
    int active = 0, status;
    for (run = 0; run < w->runs || active > 0;) {
        if (run < w->runs && active < jobs) {
            pid_t pid;
            const row_state rs = sweep_row_read(w, dir, run, NULL, 0, NULL, NULL, 0);
            if (rs == ROW_OK || rs == ROW_FAILED) {
                skipped++;
                failed_before += rs == ROW_FAILED;
                run++;
                continue;
            }
            fflush(NULL);
            pid = fork();
            if (pid < 0) {
                perror("clayfilm sweep: fork");
                while (active > 0 && wait(&status) > 0) active--;
                return EXIT_CF_OUTPUT;
            }
            if (pid == 0) _exit(sweep_run_row(w, dir, run));
            active++;
            run++;
            continue;
        }
        if (wait(&status) > 0) {
            active--;
            ran++;
            if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) failed++;
        }
    }
    fprintf(stderr, "clayfilm sweep: %ld runs: %ld already done (%ld of them failed), %ld ran, "
            "%ld failed\n", w->runs, skipped, failed_before, ran, failed);
    return failed || failed_before ? EXIT_CF_NUMERIC : EXIT_CF_OK;
}
