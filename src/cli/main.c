/* main.c - build/clayfilm: the table of commands, and the command `run`. argv is read once:
 * argv[1] names the command, whose function reads the rest; `run` parses its options into one
 * struct (run_options, from the table run_option_defs) and then runs. The command line, the
 * exit codes (exit_codes.h) and the all-or-nothing output rule are documented in usage_text
 * and usage_commands. */
#define _POSIX_C_SOURCE 200809L
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "checkpoint.h"
#include "clayfilm.h"
#include "exit_codes.h"
#include "figure_snapshots.h"
#include "figure_strip.h"
#include "ledger.h"
#include "output.h"
#include "progress.h"
#include "run_files.h"
#include "scene_file.h"
#include "score.h"
#include "summary.h"
#include "sweep.h"
#include "text.h"

static const char usage_text[] =
    "usage: clayfilm run SCENE [--set KEY=VALUE ...] [--out DIR] [--workspace BYTES]\n"
    "                  [--checkpoint FILE [--checkpoint-every N]]\n"
    "                  [--snapshots T1,T2,...] [--json] [--progress] [--progress-every S]\n"
    "       clayfilm run --resume FILE [SCENE [--set ...]] [--out DIR] [--checkpoint ...]\n"
    "       clayfilm sweep SPEC --out DIR [-j N | --list | --slurm | --only K]\n"
    "       clayfilm merge SPEC --out DIR\n"
    "       clayfilm strip OUT.svg RUNDIR...\n"
    "       clayfilm score [--table RESULTS.csv [--spec SPEC]]\n"
    "                      [--crossover RESULTS.csv [--spec SPEC]]\n"
    "                      [--counts FILE [--spec SPEC]]... [--count-field FIELD] [--json]\n"
    "       clayfilm ledger DIR --preset PRESET [--checks \"NAME ...\"] [--quick]\n"
    "       clayfilm ledger --expand TEMPLATE DIR | --combine OUT NAME...\n"
    "       clayfilm --help | --version\n"
    "\n"
    "Runs the spring-network model of a drying clay film on the scene file SCENE\n"
    "(`key = value` lines, # comments; the keys are listed below, scenes/default.scene\n"
    "gives each with its range) and prints the result as `key: value` lines on stdout\n"
    "(the summary fields below).\n"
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
    "  --progress         a progress line on stderr (timestep T of >= N, where drying\n"
    "                     saturates, with the share done and the time left; updates,\n"
    "                     breaks, elapsed) once a run takes over a second; the default when\n"
    "                     stderr is a terminal\n"
    "  --progress-every S the progress line after S seconds and then every S seconds\n"
    "                     (0: after every timestep); implies --progress\n"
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
    "ledger: the verdict on each of the paper's claims from the files `make paper` wrote\n"
    "in DIR for one preset (DIR/ledger.md, DIR/ledger.csv, DIR/tables.md and the figures);\n"
    "--expand prints TEMPLATE with each `@include NAME` line replaced by DIR/NAME\n"
    "(docs/reproduction.md is docs/reproduction.md.in expanded);\n"
    "--combine writes OUT/ledger.md, each claim's verdict for the presets NAME... side by side.\n"
    "\n"
    "exit codes:\n"
    "  0  success\n"
    "  1  usage error (bad arguments)\n"
    "  2  bad input (unreadable scene, bad key, value or range, workspace too small)\n"
    "  3  numerical failure (NaN, divergence, update limit, timestep limit)\n"
    "  4  output error (cannot write DIR or stdout)\n"
    "On any error nothing is written to DIR and the problem is reported on stderr.\n";

static int run_main(int argc, char **argv);

/* The commands: argv[1] picks one, which gets all of argv. */
typedef struct command {
    const char *name;
    int (*main)(int argc, char **argv);
} command;

static const command commands[] = {
    {"run", run_main},     {"sweep", sweep_main}, {"merge", sweep_main},
    {"strip", strip_main}, {"score", score_main}, {"ledger", ledger_main},
};
#define COMMAND_COUNT ((int)(sizeof commands / sizeof commands[0]))

static const char *command_name(int i, const void *ctx)
{
    (void)ctx;
    return commands[i].name;
}

/* The options of `run`. A new option is a field here and a line in run_option_defs. */
#define RUN_MAX_SETS 1024

typedef struct run_options {
    const char *scene;
    const char *out;
    const char *sets[RUN_MAX_SETS]; /* --set KEY=VALUE, in order */
    int nsets;
    size_t workspace;               /* --workspace BYTES; have_workspace: given */
    int have_workspace;
    const char *checkpoint, *resume; /* checkpoint.c */
    long checkpoint_every;
    const char *snapshots;          /* --snapshots T1,T2,...: figure_snapshots.c fills snaps */
    snap_set *snaps;
    int json, progress;
    double progress_every;          /* --progress-every S; < 0: not given */
    int help, version;
} run_options;

/* How an option's value is read, and the type of its field in run_options. */
typedef enum option_kind {
    OPT_FLAG,      /* no value; int set to 1 */
    OPT_TEXT,      /* const char *, not empty, at most once */
    OPT_SET,       /* appended to sets[] */
    OPT_BYTES,     /* size_t, a whole number; sets have_workspace */
    OPT_TIMESTEPS, /* long, 1..100000000 */
    OPT_SECONDS,   /* double, 0..86400 */
    OPT_SNAPSHOTS  /* const char *, a list snap_parse accepts */
} option_kind;

typedef struct option_def {
    const char *name;
    option_kind kind;
    size_t field; /* offsetof in run_options */
} option_def;

#define FIELD(f) offsetof(run_options, f)

static const option_def run_option_defs[] = {
    {"--set", OPT_SET, FIELD(sets)},
    {"--out", OPT_TEXT, FIELD(out)},
    {"--workspace", OPT_BYTES, FIELD(workspace)},
    {"--checkpoint", OPT_TEXT, FIELD(checkpoint)},
    {"--checkpoint-every", OPT_TIMESTEPS, FIELD(checkpoint_every)},
    {"--resume", OPT_TEXT, FIELD(resume)},
    {"--snapshots", OPT_SNAPSHOTS, FIELD(snapshots)},
    {"--json", OPT_FLAG, FIELD(json)},
    {"--progress", OPT_FLAG, FIELD(progress)},
    {"--progress-every", OPT_SECONDS, FIELD(progress_every)},
    {"--help", OPT_FLAG, FIELD(help)},
    {"-h", OPT_FLAG, FIELD(help)},
    {"--version", OPT_FLAG, FIELD(version)},
};
#define RUN_OPTION_COUNT ((int)(sizeof run_option_defs / sizeof run_option_defs[0]))

static int usage_error(const char *fmt, const char *what)
{
    fprintf(stderr, "clayfilm: ");
    fprintf(stderr, fmt, what);
    fprintf(stderr, "\n(clayfilm --help for usage)\n");
    return EXIT_CF_USAGE;
}

static int print_help(void)
{
    fputs(usage_text, stdout);
    fputs(usage_commands, stdout);
    fputs("\nscene keys, with their defaults (scenes/default.scene gives their ranges):\n",
          stdout);
    scene_write_help(stdout);
    fputs("\nsummary fields (`run` prints them as `key: value` lines, --json as one object; a\n"
          "sweep's results.csv has those from status to hash as columns):\n", stdout);
    summary_write_help(stdout);
    return fflush(stdout) ? EXIT_CF_OUTPUT : EXIT_CF_OK;
}

/* One option and its value (argv[*i + 1], *i advanced past it) into o; 0, or an exit code
 * after a message. */
static int take_option(const option_def *d, int argc, char **argv, int *i, run_options *o)
{
    unsigned char *field = (unsigned char *)o + d->field;
    const char *v;
    unsigned long long n;
    if (d->kind == OPT_FLAG) {
        *(int *)(void *)field = 1;
        return 0;
    }
    if (*i + 1 >= argc) return usage_error("%s needs an argument", d->name);
    v = argv[++*i];
    switch (d->kind) {
    case OPT_SET:
        if (!strchr(v, '=') || v[0] == '=') return usage_error("--set '%s': expected KEY=VALUE", v);
        if (o->nsets == RUN_MAX_SETS) return usage_error("%s", "more than 1024 --set options");
        o->sets[o->nsets++] = v;
        return 0;
    case OPT_TEXT:
    case OPT_SNAPSHOTS: {
        const char **slot = (const char **)(void *)field;
        if (*slot && d->kind == OPT_TEXT) return usage_error("%s given twice", d->name);
        if (!v[0]) return usage_error("%s needs a file or directory name", d->name);
        if (d->kind == OPT_SNAPSHOTS && snap_parse(NULL, v))
            return usage_error("--snapshots '%s': expected timesteps T1,T2,... (at most 64, "
                               "each in 0..100000000)", v);
        *slot = v;
        return 0;
    }
    case OPT_BYTES:
        if (text_whole(v, SIZE_MAX, &n))
            return usage_error("--workspace '%s': expected a number of bytes", v);
        o->workspace = (size_t)n;
        o->have_workspace = 1;
        return 0;
    case OPT_TIMESTEPS:
        if (text_whole(v, 100000000, &n) || n < 1)
            return usage_error("--checkpoint-every '%s': expected 1..100000000 timesteps", v);
        *(long *)(void *)field = (long)n;
        return 0;
    case OPT_SECONDS: {
        char *end;
        const double s = strtod(v, &end);
        if (v[0] < '0' || v[0] > '9' || *end || !(s >= 0.0 && s <= 86400.0))
            return usage_error("--progress-every '%s': expected seconds in 0..86400", v);
        *(double *)(void *)field = s;
        return 0;
    }
    default: return 0;
    }
}

/* argv[2..] of `run` into o, once; then the rules between options. 0, -1 when --help or
 * --version answered (exit 0), or an exit code after a message. */
static int parse_run_options(int argc, char **argv, run_options *o)
{
    int i, k, rc;
    memset(o, 0, sizeof *o);
    o->progress_every = -1.0;
    for (i = 2; i < argc; i++) {
        const char *a = argv[i];
        for (k = 0; k < RUN_OPTION_COUNT && strcmp(a, run_option_defs[k].name); k++) continue;
        if (k < RUN_OPTION_COUNT) {
            if ((rc = take_option(&run_option_defs[k], argc, argv, &i, o)) != 0) return rc;
        } else if (a[0] == '-' && a[1]) {
            return usage_error("unknown option '%s'", a);
        } else if (o->scene) {
            return usage_error("more than one scene file ('%s')", a);
        } else {
            o->scene = a;
        }
    }
    if (o->help) return print_help() == EXIT_CF_OK ? -1 : EXIT_CF_OUTPUT;
    if (o->version) {
        printf("clayfilm %s\n", CF_VERSION_STRING);
        return -1;
    }
    if (!o->scene && !o->resume) return usage_error("%s", "run needs a scene file");
    if (!o->scene && o->nsets)
        return usage_error("%s", "--set with --resume needs a SCENE to apply it to");
    if (o->snapshots && !o->out) return usage_error("%s", "--snapshots needs --out DIR");
    if (o->checkpoint_every && !o->checkpoint && !o->resume)
        return usage_error("%s", "--checkpoint-every needs --checkpoint FILE");
    return 0;
}

static int apply_sets(const run_options *o, cf_scene *s)
{
    char err[2 * OUT_PATH_MAX + 256];
    int i;
    for (i = 0; i < o->nsets; i++)
        if (scene_set_pair(s, o->sets[i], err, sizeof err)) {
            fprintf(stderr, "clayfilm: --set %s: %s\n", o->sets[i], err);
            return -1;
        }
    return 0;
}

/* cf_run, one timestep at a time, so that per-timestep work (progress, checkpoints,
 * snapshots) can follow each cf_step. Returns EXIT_CF_OK, or the exit code of the first fault
 * after saying what it was: a numerical fault of the run (EXIT_CF_NUMERIC), or a checkpoint
 * that could not be written (EXIT_CF_OUTPUT: going on would run for hours without the
 * protection asked for; the previous checkpoint is intact and no output file is open yet). */
static int run_steps(const run_options *o, const ckpt_plan *ck, cf_sim *sim)
{
    char err[2 * OUT_PATH_MAX + 256];
    progress prog;
    int code = EXIT_CF_OK;
    progress_begin(&prog, o->progress, o->progress_every, ck->scene, sim);
    snap_take(o->snaps, sim, ck->scene_path); /* --snapshots 0: the film before timestep 1 */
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
        snap_take(o->snaps, sim, ck->scene_path);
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

static int run(const run_options *o)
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
    summary_values summary;
    const char *scene_path = o->scene;

    err[0] = '\0';
    cf_scene_default(&s);
    memset(&resume, 0, sizeof resume);
    if (o->resume && ckpt_read(o->resume, &resume, err, sizeof err)) {
        fprintf(stderr, "clayfilm: %s\n", err);
        return EXIT_CF_INPUT;
    }
    if (o->resume && !o->scene) {
        s = resume.scene;
        scene_path = resume.scene_path;
    } else if (scene_load(o->scene, &s, err, sizeof err) || apply_sets(o, &s) ||
               scene_check(&s, "scene after --set", err, sizeof err)) {
        if (err[0]) fprintf(stderr, "clayfilm: %s\n", err); /* apply_sets printed its own */
        ckpt_free(&resume);
        return EXIT_CF_INPUT;
    }
    ck.path = o->checkpoint ? o->checkpoint : o->resume;
    ck.every = o->checkpoint_every ? o->checkpoint_every : o->resume && !o->checkpoint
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
    if (o->out && out_dir_usable(o->out, err, sizeof err)) {
        fprintf(stderr, "clayfilm: %s\n", err);
        ckpt_free(&resume);
        return EXIT_CF_OUTPUT;
    }
    bytes = o->have_workspace ? o->workspace : need;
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
    } else if (o->resume && ckpt_restore(o->resume, sim, &resume, err, sizeof err)) {
        fprintf(stderr, "clayfilm: %s\n", err);
        code = EXIT_CF_INPUT;
    } else if (o->resume && snaps_before_resume(o->snaps, sim, o->resume)) {
        code = EXIT_CF_INPUT;
    } else if ((code = run_steps(o, &ck, sim)) != EXIT_CF_OK) {
        /* run_steps said what went wrong */
    } else if (o->out && run_files_write(o->out, scene_path, &s, sim, o->snaps, err, sizeof err)) {
        fprintf(stderr, "clayfilm: %s\n", err);
        code = EXIT_CF_OUTPUT;
    } else {
        summary_of_sim(&summary, scene_path, sim);
        if ((o->json ? summary_write_json(stdout, &summary)
                     : summary_write_text(stdout, &summary)) || fflush(stdout)) {
            fprintf(stderr, "clayfilm: cannot write the summary to stdout\n");
            code = EXIT_CF_OUTPUT;
        }
    }
    ckpt_free(&resume);
    free(mem);
    return code;
}

static int run_main(int argc, char **argv)
{
    static run_options o; /* static: the --set list */
    snap_set snaps;       /* the --snapshots copies, filled during the run */
    int rc = parse_run_options(argc, argv, &o);
    if (rc < 0) return fflush(stdout) ? EXIT_CF_OUTPUT : EXIT_CF_OK;
    if (rc > 0) return rc;
    memset(&snaps, 0, sizeof snaps);
    if (o.snapshots) snap_parse(&snaps, o.snapshots); /* checked by parse_run_options */
    o.snaps = &snaps;
    rc = run(&o);
    snap_free(&snaps);
    return rc;
}

int main(int argc, char **argv)
{
    char near[128], all[256] = "";
    int i;
    for (i = 0; i < COMMAND_COUNT; i++)
        snprintf(all + strlen(all), sizeof all - strlen(all), "%s%s", i ? ", " : "",
                 commands[i].name);
    if (argc < 2) {
        fprintf(stderr, "clayfilm: missing command (the commands are %s)\n", all);
        fprintf(stderr, "(clayfilm --help for usage)\n");
        return EXIT_CF_USAGE;
    }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) return print_help();
    if (!strcmp(argv[1], "--version")) {
        printf("clayfilm %s\n", CF_VERSION_STRING);
        return fflush(stdout) ? EXIT_CF_OUTPUT : EXIT_CF_OK;
    }
    for (i = 0; i < COMMAND_COUNT; i++)
        if (!strcmp(argv[1], commands[i].name)) return commands[i].main(argc, argv);
    if (text_suggest(argv[1], command_name, NULL, COMMAND_COUNT, near, sizeof near))
        fprintf(stderr, "clayfilm: unknown command '%s' (did you mean %s? the commands are "
                "%s)\n", argv[1], near, all);
    else
        fprintf(stderr, "clayfilm: unknown command '%s' (the commands are %s)\n", argv[1], all);
    fprintf(stderr, "(clayfilm --help for usage)\n");
    return EXIT_CF_USAGE;
}
