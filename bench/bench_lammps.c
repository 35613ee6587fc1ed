/* bench_lammps.c - LAMMPS as a peer for one equilibrium (issue 6 item 4). From a scene it takes
 * the state of timestep 1 before relaxing (natural lengths of cfi_drying_apply(T = 1), undeformed
 * lattice), writes it as a LAMMPS data file (every intact spring a harmonic bond, K = 1/2 so that
 * the force is k (r - l) with k = 1; one bond type per distinct natural length; substrate atoms
 * held by fix setforce 0, i.e. no slip), minimises it with LAMMPS (min_style cg, as the
 * reference equilibria of verify/data/ were made), and relaxes the same state with our
 * solver flow (criterion force, flow_m = the largest the stability bound allows). Both stop at
 * max force FTOL (LAMMPS: max force component, norm max; ours: max node force norm, which is
 * stricter by up to sqrt 2). It prints both times, force evaluations, the ratios per force
 * evaluation and per equilibrium, and the max position difference between the two end points.
 * Our time is CPU time of cfi_relax; LAMMPS's is its "Loop time" of the minimisation (wall time,
 * startup and file reading excluded), measured in the same run of this program.
 * Usage: bench_lammps SCENE [KEY=VALUE ...] [--ftol F] [--dir DIR] [--lmp PATH] [--reps N] */
#define _POSIX_C_SOURCE 200809L
#include "bench.h"
#include "scene_file.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define MAX_TYPES 64

static int write_inputs(const cf_sim *sim, const char *dir, double ftol)
{
    char path[512];
    double types[MAX_TYPES];
    int nt = 0, s, n, bonds = 0;
    FILE *f;
    for (s = 0; s < sim->springs; s++) {
        int k;
        if (sim->broken[s]) continue;
        bonds++;
        for (k = 0; k < nt && types[k] != sim->l0[s]; k++) {}
        if (k == nt) {
            if (nt == MAX_TYPES) return -1;
            types[nt++] = sim->l0[s];
        }
    }
    snprintf(path, sizeof path, "%s/data.film", dir);
    f = fopen(path, "w");
    if (!f) return -1;
    fprintf(f, "clayfilm state, L %d H %d\n\n%d atoms\n%d bonds\n2 atom types\n%d bond types\n\n",
            sim->L, sim->H, sim->nodes, bonds, nt);
    fprintf(f, "-5 %d xlo xhi\n-5 %d ylo yhi\n-0.5 0.5 zlo zhi\n\nMasses\n\n1 1\n2 1\n\nAtoms\n\n",
            sim->L + 5, sim->H + 5);
    for (n = 0; n < sim->nodes; n++)
        fprintf(f, "%d 1 %d %.17g %.17g 0\n", n + 1, n < sim->L ? 1 : 2, sim->x[n], sim->y[n]);
    fprintf(f, "\nBonds\n\n");
    for (s = 0, bonds = 0; s < sim->springs; s++) {
        int a, b, k;
        if (sim->broken[s]) continue;
        for (k = 0; types[k] != sim->l0[s]; k++) {}
        cfi_spring_nodes(sim, s, &a, &b);
        fprintf(f, "%d %d %d %d\n", ++bonds, k + 1, a + 1, b + 1);
    }
    fclose(f);
    snprintf(path, sizeof path, "%s/in.film", dir);
    f = fopen(path, "w");
    if (!f) return -1;
    fprintf(f, "units lj\ndimension 2\nboundary f f p\natom_style bond\nread_data data.film\n"
               "bond_style harmonic\n");
    for (s = 0; s < nt; s++) fprintf(f, "bond_coeff %d 0.5 %.17g\n", s + 1, types[s]);
    fprintf(f,
            "pair_style zero 1.0\npair_coeff * *\nspecial_bonds lj 1 1 1\n"
            "comm_modify cutoff 3.0\ngroup sub type 1\nfix hold sub setforce 0.0 0.0 0.0\n"
            "fix e2d all enforce2d\nthermo 100000\nmin_style cg\n"
            "min_modify line forcezero norm max dmax 0.1\n"
            "minimize 0.0 %.17g 10000000 100000000\n"
            "write_dump all custom pos.txt id x y modify sort id format float %%.17g\n",
            ftol);
    fclose(f);
    return 0;
}

/* "Loop time of T on ..." and "Iterations, force evaluations = I E" from the LAMMPS log. */
static int read_log(const char *dir, double *t, long *evals)
{
    char path[512], line[512];
    FILE *f;
    int got = 0;
    snprintf(path, sizeof path, "%s/lmp.log", dir);
    f = fopen(path, "r");
    if (!f) return -1;
    while (fgets(line, sizeof line, f)) {
        long it;
        if (sscanf(line, "Loop time of %lf", t) == 1) got |= 1;
        if (sscanf(line, "  Iterations, force evaluations = %ld %ld", &it, evals) == 2) got |= 2;
    }
    fclose(f);
    return got == 3 ? 0 : -1;
}

static double max_diff_dump(const char *dir, const cf_sim *sim)
{
    char path[512], line[512];
    FILE *f;
    double m = 0.0;
    int items = 0;
    snprintf(path, sizeof path, "%s/pos.txt", dir);
    f = fopen(path, "r");
    if (!f) return -1.0;
    while (fgets(line, sizeof line, f)) {
        int id;
        double x, y;
        if (!strncmp(line, "ITEM: ATOMS", 11)) {
            items = 1;
            continue;
        }
        if (!items || sscanf(line, "%d %lf %lf", &id, &x, &y) != 3) continue;
        if (id < 1 || id > sim->nodes) continue;
        x = fmax(fabs(x - sim->x[id - 1]), fabs(y - sim->y[id - 1]));
        if (x > m) m = x;
    }
    fclose(f);
    return m;
}

int main(int argc, char **argv)
{
    cf_scene s;
    cf_sim *sim;
    void *mem;
    size_t bytes;
    char err[512], cmd[1200];
    const char *scene = 0, *dir = "build/bench-solvers/lammps", *lmp = "lmp";
    double ftol = 1e-7, ours[16], theirs[16], t_ours, t_theirs, dx = -1.0;
    long ev_theirs = 0;
    int64_t ev_ours = 0;
    int i, reps = 3, r, sat, bound_m;
    cf_scene_default(&s);
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--ftol") && i + 1 < argc)
            ftol = strtod(argv[++i], 0);
        else if (!strcmp(argv[i], "--dir") && i + 1 < argc)
            dir = argv[++i];
        else if (!strcmp(argv[i], "--lmp") && i + 1 < argc)
            lmp = argv[++i];
        else if (!strcmp(argv[i], "--reps") && i + 1 < argc)
            reps = atoi(argv[++i]);
        else if (!scene) {
            scene = argv[i];
            if (scene_load(scene, &s, err, sizeof err)) {
                fprintf(stderr, "%s\n", err);
                return 2;
            }
        } else {
            if (scene_set_pair(&s, argv[i], err, sizeof err)) {
                fprintf(stderr, "%s\n", err);
                return 2;
            }
        }
    }
    if (!scene || reps < 1 || reps > 15) {
        fprintf(stderr, "usage: bench_lammps SCENE [KEY=VALUE ...] [--ftol F] [--dir DIR] [--lmp "
                        "PATH] [--reps N<=15]\n");
        return 2;
    }
    s.vth = HUGE_VAL; /* the peer holds the substrate fixed */
    s.criterion = CF_CRIT_FORCE;
    s.ftol = ftol;
    s.solver = CF_SOLVER_FLOW;
    bound_m = (int)(1.999 / (8.0 * s.dt * s.dt)); /* the largest step below the stability bound */
    s.flow_m = bound_m;
    if (cf_workspace_bytes(&s, &bytes) != CF_OK) {
        fprintf(stderr, "invalid scene\n");
        return 2;
    }
    mem = malloc(bytes);
    snprintf(cmd, sizeof cmd, "mkdir -p '%s'", dir);
    if (!mem || system(cmd) != 0) return 2;
    for (r = 0; r < reps; r++) {
        double t0;
        if (cf_init(&s, mem, bytes, &sim) != CF_OK) return 2;
        cfi_drying_apply(sim, 1, &sat); /* white-box: the state cf_step(T = 1) relaxes */
        if (r == 0 && write_inputs(sim, dir, ftol)) {
            fprintf(stderr, "cannot write %s\n", dir);
            return 2;
        }
        t0 = bench_cpu_seconds();
        if (cfi_relax(sim) != CF_OK) {
            fprintf(stderr, "cfi_relax failed\n");
            return 1;
        }
        ours[r] = bench_cpu_seconds() - t0;
        ev_ours = sim->last_relax.updates + 1;
        snprintf(cmd, sizeof cmd, "cd '%s' && '%s' -in in.film -log lmp.log -screen none", dir,
                 lmp);
        if (system(cmd) != 0 || read_log(dir, &theirs[r], &ev_theirs)) {
            fprintf(stderr, "LAMMPS failed: see %s/lmp.log\n", dir);
            return 1;
        }
        if (r == 0) dx = max_diff_dump(dir, sim);
    }
    for (i = 1; i < reps; i++) { /* medians by insertion sort */
        double a = ours[i], b = theirs[i];
        int j;
        for (j = i; j > 0 && ours[j - 1] > a; j--) ours[j] = ours[j - 1];
        ours[j] = a;
        for (j = i; j > 0 && theirs[j - 1] > b; j--) theirs[j] = theirs[j - 1];
        theirs[j] = b;
    }
    t_ours = ours[reps / 2];
    t_theirs = theirs[reps / 2];
    printf("%s L %d H %d ftol %.0e: ours (flow, flow_m %d) %.4f s, %lld force evaluations; "
           "LAMMPS cg %.4f s, %ld force evaluations; ours/theirs per equilibrium %.3f, per force "
           "evaluation %.3f; end points %.3e apart (medians of %d)\n",
           scene, s.L, s.H, ftol, bound_m, t_ours, (long long)ev_ours, t_theirs, ev_theirs,
           t_ours / t_theirs, (t_ours / (double)ev_ours) / (t_theirs / (double)ev_theirs), dx,
           reps);
    free(mem);
    return 0;
}
