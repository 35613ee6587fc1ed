/* figure_strip.c - the `strip` command (figure_strip.h). */
#include "figure_strip.h"

#include <stdio.h>
#include <string.h>

#include "exit_codes.h"
#include "film_data.h"
#include "output.h"
#include "svg.h"

/* OUT.svg as a directory and a file name for the atomic writer. */
static int split_path(const char *path, char *dir, char *name, size_t n)
{
    const char *slash = strrchr(path, '/');
    if (!slash) {
        snprintf(dir, n, ".");
        snprintf(name, n, "%s", path);
    } else {
        snprintf(dir, n, "%.*s", slash == path ? 1 : (int)(slash - path), path);
        snprintf(name, n, "%s", slash + 1);
    }
    return name[0] ? 0 : -1;
}

int strip_main(int argc, char **argv)
{
    static film_data films[STRIP_MAX_RUNS];
    char err[2 * OUT_PATH_MAX + 256], dir[OUT_PATH_MAX], name[OUT_PATH_MAX];
    const int n = argc - 3;
    out_file o;
    int i, code = EXIT_CF_OK;
    if (argc < 4 || n > STRIP_MAX_RUNS || split_path(argv[2], dir, name, sizeof dir)) {
        fprintf(stderr, "clayfilm: usage: clayfilm strip OUT.svg RUNDIR... (1 to %d run "
                "directories written by `clayfilm run --out`)\n", STRIP_MAX_RUNS);
        return EXIT_CF_USAGE;
    }
    for (i = 0; i < n; i++)
        if (film_load_dir(&films[i], argv[3 + i], err, sizeof err)) {
            fprintf(stderr, "clayfilm strip: %s\n", err);
            while (i-- > 0) film_free(&films[i]);
            return EXIT_CF_INPUT;
        }
    memset(&o, 0, sizeof o);
    if (out_open(&o, dir, name, err, sizeof err)) goto fail;
    if (svg_write_strip(o.f, films, n, argv[2])) {
        snprintf(err, sizeof err, "cannot write '%s'", o.tmp);
        goto fail;
    }
    if (out_finish(&o, err, sizeof err) || out_commit(&o, dir, err, sizeof err)) goto fail;
    goto done;
fail:
    fprintf(stderr, "clayfilm strip: %s\n", err);
    code = EXIT_CF_OUTPUT;
done:
    out_abort(&o);
    for (i = 0; i < n; i++) film_free(&films[i]);
    return code;
}
