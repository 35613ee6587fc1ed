/* main.c - build/clayfilm: runs one scene file and reports the result. The command line, the
 * exit codes (exit_codes.h) and the all-or-nothing output rule are documented in usage_text
 * and usage_commands. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "checkpoint.h"
#include "clayfilm.h"
#include "exit_codes.h"
#include "figure_snapshots.h"
#include "figure_strip.h"
#include "json.h"
#include "output.h"
#include "progress.h"
#include "report.h"
#include "run_files.h"
#include "scene_file.h"
#include "score.h"
#include "ledger.h"
#include "svg.h"
#include "sweep.h"

static const char usage_text[] =
    "usage: clayfilm run SCENE [--set KEY=VALUE ...] [--out DIR] [--workspace BYTES]\n"
    "                  [--checkpoint FILE [--checkpoint-every N]]\n"
    "                  [--snapshots T1,T2,...] [--json] [--progress]\n"
    "       clayfilm run --resume FILE [SCENE [--set ...]] [--out DIR] [--checkpoint ...]\n"
    "       clayfilm sweep SPEC --out DIR [-j N | --list | --slurm | --only K]\n"
    "       clayfilm merge SPEC --out DIR\n"
    "       clayfilm strip OUT.svg RUNDIR...\n"
    "       clayfilm score [--table RESULTS.csv [--spec SPEC]]\n"
    "                      [--crossover RESULTS.csv [--spec SPEC]]\n"
    "                      [--counts FILE [--spec SPEC]]... [--count-field FIELD] [--json]\n"
    "       clayfilm --help | --version\n"
    "\n"
    "Runs the spring-network model of a drying clay film on the scene file SCENE\n"
    "(`key = value` lines, # comments; scenes/default.scene lists every key with its\n"
    "default and range) and prints the result as `key: value` lines on stdout.\n"
    "\n"
    "  --set KEY=VALUE    override one scene key after SCENE is read; repeatable,\n"
    "                     applied in order; the result is validated again\n"
    "  --out DIR          also write DIR/summary.txt (the summary and the exact scene),\n"
    "                     DIR/summary.json (the summary as JSON), DIR/events.csv (one row\n"
    "                     per broken spring), DIR/nodes.csv and DIR/springs.csv (the final\n"
    "                     positions and spring states), DIR/final.lammpstrj (a LAMMPS dump\n"
    "                     for OVITO) and DIR/final.svg (a picture of the final state); DIR\n"
    "                     is created if missing; old files are replaced only by a complete run\n"
    "  --snapshots T,...  with --out: also DIR/step_T.svg, the film after timestep T (0 = before\n"
    "                     the first), for each T the run reaches; at most 64 timesteps. With\n"
    "                     --resume, every T must be at or after the checkpoint's timestep\n"
    "                     (else exit 2): the copies live in memory only, so a resumed run\n"
    "                     cannot draw the film before its checkpoint\n"
    "  --json             print the summary on stdout as one JSON object instead\n"
    "  --progress         a progress line on stderr (timestep, updates, breaks, elapsed) once\n"
    "                     a run takes over a second; the default when stderr is a terminal\n"
    "  --workspace BYTES  hand cf_init exactly BYTES of workspace instead of the size\n"
    "                     cf_workspace_bytes reports (to test the too-small error)\n"
    "  --checkpoint FILE  every N timesteps (--checkpoint-every N, default 100) and at the\n"
    "                     end, save the whole run state and the scene to FILE (written to a\n"
    "                     temporary file, fsync'ed and renamed: a killed run leaves the\n"
    "                     previous checkpoint intact); a failed write stops the run (exit 4)\n"
    "  --resume FILE      continue the run saved in FILE: same future, same final hash and\n"
    "                     outputs as a run never stopped (except step_T.svg for T before the\n"
    "                     checkpoint, see --snapshots). The scene comes from FILE; a SCENE\n"
    "                     given too must be the same scene (else exit 2). Checkpoints go on\n"
    "                     into FILE at its interval unless --checkpoint says otherwise.\n"
    "                     A truncated, corrupted, other-version or other-scene FILE: exit 2\n"
    "  --help             this text;  --version  the version\n"
    "\n";

/* The rest of --help: the other commands and the exit codes (one string would pass the 4095
 * characters C99 promises). */
static const char usage_commands[] =
    "sweep: SPEC is a scene file whose values may be lists (`S2 = 0.04, 0.05`) or integer\n"
    "ranges (`td = 1..80`, `1..80:5`); run K of the grid writes DIR/runs/K.csv (a finished\n"
    "run is skipped). -j N runs N at a time here; --list prints one command per run for GNU\n"
    "parallel; --slurm prints a SLURM job-array script; --only K runs one. merge writes\n"
    "DIR/results.csv, DIR/phase.txt and DIR/phase.svg (outcome against the last swept key)\n"
    "and DIR/times.svg (t_crack and t_peel against the last swept key).\n"
    "strip: the final films of runs written by `run --out RUNDIR`, stacked in one picture.\n"
    "score: results against the paper's claims, each part optional: --table, the slip\n"
    "table (L = 20, H = 8, S1 = 0.1, td = 1..80, S2 = 0.04..0.07, vth = 1e-4 and inf: 640\n"
    "cells, any subset; \"both\" agrees only at S2 = 0.05 with slip from td = 75); --crossover,\n"
    "the td = 1 peel-to-crack cross-over in S2 (paper 0.06-0.065 with slip, 0.065-0.07\n"
    "without); --counts, the dried L = 80 films at H = 4, 8, 12 (paper 9, 7, 6 cracks, read\n"
    "as --count-field, default cracks_top) from a results.csv or a run summary. --spec after\n"
    "a part names the sweep's spec (or the run's scene), which holds the values that are\n"
    "not columns. Prints each part, the misses marked, and `verdict: reproduced` (>= 95% of\n"
    "the 640 cells, both cross-overs inside, counts exact) or `verdict: not reproduced (...)`;\n"
    "--json prints it as one JSON object. Exit 0 when scored, 2 on bad input (file:line).\n"
    "\n"
    "exit codes:\n"
    "  0  success\n"
    "  1  usage error (bad arguments)\n"
    "  2  bad input (scene file unreadable, bad key, value or range, workspace too small)\n"
    "  3  numerical failure (NaN, divergence, update limit, timestep limit)\n"
    "  4  output error (cannot write DIR or stdout)\n"
    "On any error nothing is written to DIR and the problem is reported on stderr.\n";

/* The options of `run`. Add a new option in three places: a field here, its name in
 * value_options (if it takes a value), and its case in parse_args. */
typedef struct args {
    const char *scene;
    const char *out;
    int have_workspace;
    size_t workspace;
    const char *checkpoint, *resume; /* checkpoint.c */
    long checkpoint_every;
    const char *snapshots; /* --snapshots T1,T2,...: figure_snapshots.c fills *snaps */
    snap_set *snaps;
    int progress, json;    /* --progress, --json */
} args;

/* Options followed by a value: parse_args checks the value is there, apply_sets skips it. */
static const char *const value_options[] = {"--set", "--out", "--workspace", "--checkpoint",
                                            "--checkpoint-every", "--resume", "--snapshots",
                                            NULL};

static int takes_value(const char *o)
{
    int i;
    for (i = 0; value_options[i]; i++)
        if (!strcmp(o, value_options[i])) return 1;
    return 0;
}

static int usage_error(const char *fmt, const char *what)
{
    fprintf(stderr, "clayfilm: ");
    fprintf(stderr, fmt, what);
    fprintf(stderr, "\n(clayfilm --help for usage)\n");
    return EXIT_CF_USAGE;
}

static int parse_size(const char *text, size_t *out)
{
    char *end;
    unsigned long long v;
    if (text[0] < '0' || text[0] > '9') return -1; /* strtoull would accept and negate "-1" */
    errno = 0;
    v = strtoull(text, &end, 10);
    if (*end || errno == ERANGE || v > SIZE_MAX) return -1;
    *out = (size_t)v;
    return 0;
}

/* Syntax only; --set values are applied later, in order, by apply_sets. -1 means exit 0. */
static int parse_args(int argc, char **argv, args *a)
{
    int i;
    memset(a, 0, sizeof *a);
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            fputs(usage_text, stdout);
            fputs(usage_commands, stdout);
            return -1;
        }
        if (!strcmp(argv[i], "--version")) {
            printf("clayfilm %s\n", CF_VERSION_STRING);
            return -1;
        }
    }
    if (argc < 2) return usage_error("%s", "missing command");
    if (strcmp(argv[1], "run")) return usage_error("unknown command '%s' (the command is run)", argv[1]);
    for (i = 2; i < argc; i++) {
        const char *o = argv[i];
        if (takes_value(o) && i + 1 >= argc) return usage_error("%s needs an argument", o);
        if (!strcmp(o, "--set")) {
            const char *kv = argv[++i];
            if (!strchr(kv, '=') || kv[0] == '=')
                return usage_error("--set '%s': expected KEY=VALUE", kv);
        } else if (!strcmp(o, "--out")) {
            if (a->out) return usage_error("%s given twice", o);
            a->out = argv[++i];
            if (!a->out[0]) return usage_error("%s", "--out needs a directory name");
        } else if (!strcmp(o, "--workspace")) {
            if (parse_size(argv[++i], &a->workspace))
                return usage_error("--workspace '%s': expected a number of bytes", argv[i]);
            a->have_workspace = 1;
        } else if (!strcmp(o, "--checkpoint") || !strcmp(o, "--resume")) {
            const char **dst = o[2] == 'c' ? &a->checkpoint : &a->resume;
            if (*dst) return usage_error("%s given twice", o);
            *dst = argv[++i];
            if (!**dst) return usage_error("%s needs a file name", o);
        } else if (!strcmp(o, "--checkpoint-every")) {
            size_t n;
            if (parse_size(argv[++i], &n) || n < 1 || n > 100000000)
                return usage_error("--checkpoint-every '%s': expected 1..100000000 timesteps",
                                   argv[i]);
            a->checkpoint_every = (long)n;
        } else if (!strcmp(o, "--snapshots")) {
            a->snapshots = argv[++i];
            if (snap_parse(NULL, a->snapshots))
                return usage_error("--snapshots '%s': expected timesteps T1,T2,... (at most 64, "
                                   "each in 0..100000000)", a->snapshots);
        } else if (!strcmp(o, "--progress")) {
            a->progress = 1;
        } else if (!strcmp(o, "--json")) {
            a->json = 1;
        } else if (o[0] == '-' && o[1]) {
            return usage_error("unknown option '%s'", o);
        } else if (a->scene) {
            return usage_error("more than one scene file ('%s')", o);
        } else {
            a->scene = o;
        }
    }
    if (!a->scene && !a->resume) return usage_error("%s", "run needs a scene file");
    if (!a->scene && a->resume)
        for (i = 2; i < argc; i++)
            if (!strcmp(argv[i], "--set"))
                return usage_error("%s", "--set with --resume needs a SCENE to apply it to");
    if (a->snapshots && !a->out) return usage_error("%s", "--snapshots needs --out DIR");
    if (a->checkpoint_every && !a->checkpoint && !a->resume)
        return usage_error("%s", "--checkpoint-every needs --checkpoint FILE");
    return 0;
}

static int apply_sets(int argc, char **argv, cf_scene *s)
{
    char err[2 * OUT_PATH_MAX + 256];
    int i;
    for (i = 2; i + 1 < argc; i++) {
        const char *kv;
        if (strcmp(argv[i], "--set")) {
            if (takes_value(argv[i])) i++;
            continue;
        }
        kv = argv[++i];
        if (scene_set_pair(s, kv, err, sizeof err)) {
            fprintf(stderr, "clayfilm: --set %s: %s\n", kv, err);
            return -1;
        }
    }
    return 0;
}

/* cf_run, one timestep at a time, so that per-timestep work (progress, checkpoints,
 * snapshots) can follow each cf_step. Returns EXIT_CF_OK, or the exit code of the first fault
 * after saying what it was: a numerical fault of the run (EXIT_CF_NUMERIC), or a checkpoint
 * that could not be written (EXIT_CF_OUTPUT: going on would run for hours without the
 * protection asked for; the previous checkpoint is intact and no output file is open yet). */
static int run_steps(const args *a, const ckpt_plan *ck, cf_sim *sim)
{
    char err[2 * OUT_PATH_MAX + 256];
    progress prog;
    int code = EXIT_CF_OK;
    progress_begin(&prog, a->progress);
    snap_take(a->snaps, sim, ck->scene_path); /* --snapshots 0: the film before timestep 1 */
    while (!cf_done(sim)) {
        const cf_status st = cf_step(sim);
        if (st != CF_OK) {
            cf_result r;
            cf_result_get(sim, &r);
            progress_end(&prog, sim);
            fprintf(stderr, "clayfilm: %s: run failed at timestep %d: %s (max node force %.3e)\n",
                    ck->scene_path, r.steps, cf_status_name(st), r.fmax);
            return EXIT_CF_NUMERIC;
        }
        if (ckpt_after_step(ck, sim, err, sizeof err)) {
            code = EXIT_CF_OUTPUT;
            break;
        }
        snap_take(a->snaps, sim, ck->scene_path);
        progress_step(&prog, sim);
    }
    progress_end(&prog, sim);
    if (code != EXIT_CF_OK) fprintf(stderr, "clayfilm: %s\n", err);
    return code;
}

/* --resume: the snapshot copies live only in memory, so those before the checkpoint's timestep
 * were lost with the run that took them. 0 if every asked timestep is at or after it; else -1,
 * with a message naming them. */
static int snaps_before_resume(const snap_set *snaps, const cf_sim *sim, const char *file)
{
    cf_result r;
    char list[64 * 12] = "";
    int i;
    if (!snaps || !snaps->count) return 0;
    cf_result_get(sim, &r);
    if (snaps->steps[0] >= r.steps) return 0; /* steps are increasing */
    for (i = 0; i < snaps->count && snaps->steps[i] < r.steps; i++)
        sprintf(list + strlen(list), "%s%d", i ? ", " : "", snaps->steps[i]);
    fprintf(stderr, "clayfilm: --snapshots: %s %s %s before timestep %d, where the checkpoint "
            "%s resumes; a resumed run cannot draw the film before its checkpoint (snapshots "
            "are kept in memory only): ask for timesteps from %d on, or rerun the scene from "
            "the start\n", i > 1 ? "timesteps" : "timestep", list, i > 1 ? "are" : "is",
            r.steps, file, r.steps);
    return -1;
}

static int run(const args *a, int argc, char **argv)
{
    char err[2 * OUT_PATH_MAX + 256];
    cf_scene s;
    cf_sim *sim = NULL;
    cf_status st;
    size_t need = 0, bytes;
    void *mem;
    int code = EXIT_CF_OK;
    ckpt_file resume; /* --resume: the scene, its path and the saved state */
    ckpt_plan ck;
    const char *scene_path = a->scene;

    err[0] = '\0';
    cf_scene_default(&s);
    memset(&resume, 0, sizeof resume);
    if (a->resume && ckpt_read(a->resume, &resume, err, sizeof err)) {
        fprintf(stderr, "clayfilm: %s\n", err);
        return EXIT_CF_INPUT;
    }
    if (a->resume && !a->scene) {
        s = resume.scene;
        scene_path = resume.scene_path;
    } else if (scene_load(a->scene, &s, err, sizeof err) || apply_sets(argc, argv, &s) ||
               scene_check(&s, "scene after --set", err, sizeof err)) {
        if (err[0]) fprintf(stderr, "clayfilm: %s\n", err); /* apply_sets printed its own */
        ckpt_free(&resume);
        return EXIT_CF_INPUT;
    }
    ck.path = a->checkpoint ? a->checkpoint : a->resume;
    ck.every = a->checkpoint_every ? a->checkpoint_every : a->resume && !a->checkpoint
                                                               ? resume.every : 100;
    ck.scene_path = scene_path;
    ck.scene = &s;
    st = cf_workspace_bytes(&s, &need);
    if (st != CF_OK) {
        fprintf(stderr, "clayfilm: %s: cannot size the workspace: %s\n", scene_path,
                cf_status_name(st));
        ckpt_free(&resume);
        return EXIT_CF_INPUT;
    }
    /* Check the output directory before a run that may take hours, not after it. */
    if (a->out && out_dir_usable(a->out, err, sizeof err)) {
        fprintf(stderr, "clayfilm: %s\n", err);
        ckpt_free(&resume);
        return EXIT_CF_OUTPUT;
    }
    bytes = a->have_workspace ? a->workspace : need;
    mem = malloc(bytes ? bytes : 1);
    if (!mem) {
        fprintf(stderr, "clayfilm: cannot allocate a workspace of %lu bytes\n",
                (unsigned long)bytes);
        ckpt_free(&resume);
        return EXIT_CF_INPUT;
    }
    st = cf_init(&s, mem, bytes, &sim);
    if (st == CF_ERR_WORKSPACE) {
        fprintf(stderr, "clayfilm: workspace too small: %lu bytes given, this scene needs %lu\n",
                (unsigned long)bytes, (unsigned long)need);
        code = EXIT_CF_INPUT;
    } else if (st != CF_OK) {
        fprintf(stderr, "clayfilm: %s: cf_init failed: %s\n", scene_path, cf_status_name(st));
        code = EXIT_CF_INPUT;
    } else if (a->resume && ckpt_restore(a->resume, sim, &resume, err, sizeof err)) {
        fprintf(stderr, "clayfilm: %s\n", err);
        code = EXIT_CF_INPUT;
    } else if (a->resume && snaps_before_resume(a->snaps, sim, a->resume)) {
        code = EXIT_CF_INPUT;
    } else if ((code = run_steps(a, &ck, sim)) != EXIT_CF_OK) {
        /* run_steps said what went wrong */
    } else if (a->out && run_files_write(a->out, scene_path, &s, sim, a->snaps, err, sizeof err)) {
        fprintf(stderr, "clayfilm: %s\n", err);
        code = EXIT_CF_OUTPUT;
    } else if ((a->json ? json_write_summary(stdout, scene_path, sim)
                        : report_summary(stdout, scene_path, sim)) || fflush(stdout)) {
        fprintf(stderr, "clayfilm: cannot write the summary to stdout\n");
        code = EXIT_CF_OUTPUT;
    }
    ckpt_free(&resume);
    free(mem);
    return code;
}

int main(int argc, char **argv)
{
    args a;
    snap_set snaps; /* the --snapshots copies, filled during the run */
    int rc;
    if (argc >= 2 && (!strcmp(argv[1], "sweep") || !strcmp(argv[1], "merge")))
        return sweep_main(argc, argv);
    if (argc >= 2 && !strcmp(argv[1], "strip")) return strip_main(argc, argv);
    if (argc >= 2 && !strcmp(argv[1], "score")) return score_main(argc, argv);
    if (argc >= 2 && !strcmp(argv[1], "ledger")) return ledger_main(argc, argv);
    rc = parse_args(argc, argv, &a);
    if (rc < 0) return fflush(stdout) ? EXIT_CF_OUTPUT : EXIT_CF_OK;
    if (rc > 0) return rc;
    memset(&snaps, 0, sizeof snaps);
    if (a.snapshots) snap_parse(&snaps, a.snapshots); /* checked by parse_args */
    a.snaps = &snaps;
    rc = run(&a, argc, argv);
    snap_free(&snaps);
    return rc;
}
