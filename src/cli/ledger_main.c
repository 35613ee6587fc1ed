/* ledger_main.c - `clayfilm ledger`: the command line of the ledger (ledger.h).
 *   clayfilm ledger DIR --preset PRESET [--checks "NAME ..."] [--quick]
 *       measures DIR and writes DIR/ledger.md, ledger.csv, tables.md, phase.svg, peeltime.svg
 *       (each through a temporary file, then renamed); prints the ledger's totals
 *   clayfilm ledger --expand TEMPLATE DIR
 *       prints TEMPLATE with each "@include NAME" line replaced by DIR/NAME
 *   clayfilm ledger --combine OUT NAME...
 *       the ledgers OUT/NAME/ledger.csv side by side: OUT/ledger.md and OUT/ledger.csv */
#define _POSIX_C_SOURCE 200809L
#include "ledger.h"

#include <stdlib.h>
#include <string.h>

#include "exit_codes.h"

#define ERR_MAX 8192

typedef int (*writer_fn)(FILE *f, const ledger_data *d);

static int write_atomic(const char *dir, const char *name, writer_fn fn, const ledger_data *d)
{
    char path[LEDGER_PATH + 64], tmp[LEDGER_PATH + 80];
    FILE *f;
    int bad;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    if (!(f = fopen(tmp, "w"))) {
        fprintf(stderr, "clayfilm ledger: cannot write %s\n", tmp);
        return -1;
    }
    bad = fn(f, d);
    bad |= fclose(f) != 0;
    if (bad || rename(tmp, path)) {
        remove(tmp);
        fprintf(stderr, "clayfilm ledger: cannot write %s\n", path);
        return -1;
    }
    return 0;
}

static int usage(const char *what)
{
    fprintf(stderr, "clayfilm ledger: %s\nusage: clayfilm ledger DIR --preset PRESET [--checks "
            "\"NAME ...\"] [--quick]\n       clayfilm ledger --expand TEMPLATE DIR\n"
            "       clayfilm ledger --combine OUT NAME...\n", what);
    return EXIT_CF_USAGE;
}

static int parse_checks(ledger_data *d, const char *list)
{
    const char *p = list;
    while (*p) {
        size_t n;
        while (*p == ' ') p++;
        n = strcspn(p, " ");
        if (!n) break;
        if (d->checks == LEDGER_MAX_CHECKS || n >= sizeof d->check[0].name) return -1;
        memcpy(d->check[d->checks].name, p, n);
        d->check[d->checks++].name[n] = '\0';
        p += n;
    }
    return 0;
}

int ledger_main(int argc, char **argv)
{
    static char err[ERR_MAX], missing[ERR_MAX];
    ledger_data *d;
    int i, code = EXIT_CF_OK;
    if (argc == 5 && !strcmp(argv[2], "--expand")) {
        if (ledger_expand(stdout, argv[3], argv[4], err, sizeof err) || fflush(stdout)) {
            fprintf(stderr, "clayfilm ledger: %s\n", err);
            return EXIT_CF_INPUT;
        }
        return EXIT_CF_OK;
    }
    if (argc >= 4 && !strcmp(argv[2], "--combine")) {
        if (ledger_combine(argv[3], argv + 4, argc - 4, err, sizeof err)) {
            fprintf(stderr, "clayfilm ledger: %s\n", err);
            return EXIT_CF_INPUT;
        }
        printf("ledger: wrote %s/ledger.md and %s/ledger.csv (%d preset%s)\n", argv[3], argv[3],
               argc - 4, argc - 4 == 1 ? "" : "s");
        return EXIT_CF_OK;
    }
    if (argc < 3 || argv[2][0] == '-') return usage("give the directory make paper wrote");
    if (!(d = calloc(1, sizeof *d))) {
        fprintf(stderr, "clayfilm ledger: out of memory\n");
        return EXIT_CF_INPUT;
    }
    snprintf(d->dir, sizeof d->dir, "%s", argv[2]);
    for (i = 3; i < argc; i++) {
        if (!strcmp(argv[i], "--quick")) d->quick = 1;
        else if (!strcmp(argv[i], "--preset") && i + 1 < argc)
            snprintf(d->preset, sizeof d->preset, "%s", argv[++i]);
        else if (!strcmp(argv[i], "--checks") && i + 1 < argc) {
            if (parse_checks(d, argv[++i])) {
                free(d);
                return usage("--checks: too many names, or a name too long");
            }
        } else {
            free(d);
            return usage("unknown argument");
        }
    }
    if (!d->preset[0]) {
        free(d);
        return usage("--preset PRESET is needed (the ledger names it)");
    }
    if (ledger_measure(d, missing, sizeof missing, err, sizeof err)) {
        fprintf(stderr, "clayfilm ledger: %s\n", err);
        code = EXIT_CF_INPUT;
    } else if (write_atomic(d->dir, "ledger.md", ledger_write_md, d) ||
               write_atomic(d->dir, "ledger.csv", ledger_write_csv, d) ||
               write_atomic(d->dir, "tables.md", ledger_write_tables, d) ||
               write_atomic(d->dir, "phase.svg", ledger_write_phase_svg, d) ||
               write_atomic(d->dir, "peeltime.svg", ledger_write_peeltime_svg, d)) {
        code = EXIT_CF_OUTPUT;
    } else {
        char measured[1024];
        int tally[3] = {0, 0, 0};
        for (i = 0; i < paper_claim_count; i++)
            tally[paper_claims[i].verdict(&d->m, measured, (int)sizeof measured)]++;
        if (missing[0]) fprintf(stderr, "clayfilm ledger: not measured (no files): %s\n", missing);
        printf("ledger %s: %d claims, %d reproduced, %d partly, %d not reproduced; wrote %s/ledger.md\n",
               d->preset, paper_claim_count, tally[PAPER_REPRODUCED], tally[PAPER_PARTLY],
               tally[PAPER_NOT_REPRODUCED], d->dir);
    }
    free(d);
    return code;
}
