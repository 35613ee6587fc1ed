/* bench_equilibrium.c - criterion force (full equilibrium, docs/model.md, Relaxation): where do the solvers
 * land, against the paper scheme at the paper's dt and against the LAMMPS equilibria of
 * verify/data/ (conjugate gradient to max force 1e-12)? The relaxation is timestep 1 of
 * the default scene (t_d = 1): the top row's horizontal springs at d_1, every other spring at 1,
 * substrate fixed, which is the reference's setup; nothing breaks at T = 1.
 * Usage: bench_equilibrium L H [--ftol F] [--csv FILE] CONFIG ...
 *   CONFIG: paper (dt = 0.005, the reference for "dx paper"; slow: 2.3e7 updates at L=20 H=8)
 *           | flow:M (solver flow, flow_m = M) | flow2:M | fire | cg | newton
 *           | dt:X (the paper's scheme at dt = X)
 * Prints per config: CPU time, updates (force evaluations less one), max |position difference|
 * from the first config's end point and from the LAMMPS one (when its file exists). */
#define _POSIX_C_SOURCE 199309L
#include "bench.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* LAMMPS positions (i,j,x,y rows) into x, y in canonical order; -1 when there is no file. */
static int load_reference(int L, int H, double *x, double *y)
{
    char path[128], line[256];
    FILE *f;
    int n = 0;
    snprintf(path, sizeof path, "verify/data/pos_L%d_H%d.csv", L, H);
    f = fopen(path, "r");
    if (!f) return -1;
    while (fgets(line, sizeof line, f)) {
        int i, j;
        double px, py;
        if (sscanf(line, "%d,%d,%lf,%lf", &i, &j, &px, &py) != 4) continue;
        if (i < 0 || i >= L || j < 0 || j > H) continue;
        x[j * L + i] = px;
        y[j * L + i] = py;
        n++;
    }
    fclose(f);
    return n == (H + 1) * L ? 0 : -1;
}

static double max_diff(int n, const double *x, const double *y, const double *u, const double *v)
{
    double m = 0.0;
    int i;
    for (i = 0; i < n; i++) {
        const double d = fmax(fabs(x[i] - u[i]), fabs(y[i] - v[i]));
        if (d > m) m = d;
    }
    return m;
}

int main(int argc, char **argv)
{
    int L, H, nodes, i, have_ref, have_first = 0;
    double ftol = 1e-7, *rx, *ry, *fx0, *fy0;
    const char *csv = 0;
    FILE *out = 0;
    if (argc < 4) {
        fprintf(stderr,
                "usage: bench_equilibrium L H [--ftol F] [--csv FILE] "
                "paper|flow:M|flow2:M|fire|cg|newton|dt:X ...\n");
        return 2;
    }
    L = atoi(argv[1]);
    H = atoi(argv[2]);
    nodes = (H + 1) * L;
    rx = malloc(sizeof(double) * (size_t)nodes);
    ry = malloc(sizeof(double) * (size_t)nodes);
    fx0 = malloc(sizeof(double) * (size_t)nodes);
    fy0 = malloc(sizeof(double) * (size_t)nodes);
    if (!rx || !ry || !fx0 || !fy0) return 2;
    have_ref = load_reference(L, H, rx, ry) == 0;
    for (i = 3; i < argc; i++) {
        cf_scene s;
        cf_sim *sim;
        void *mem;
        size_t bytes;
        cf_status st;
        double t0, t1, dref, dfirst;
        if (!strcmp(argv[i], "--ftol") && i + 1 < argc) {
            ftol = strtod(argv[++i], 0);
            continue;
        }
        if (!strcmp(argv[i], "--csv") && i + 1 < argc) {
            csv = argv[++i];
            out = fopen(csv, "a");
            if (!out) return 2;
            continue;
        }
        cf_scene_default(&s);
        s.L = L;
        s.H = H;
        s.criterion = CF_CRIT_FORCE;
        s.ftol = ftol;
        if (!strncmp(argv[i], "flow:", 5)) {
            s.solver = CF_SOLVER_FLOW;
            s.flow_m = atoi(argv[i] + 5);
        } else if (!strncmp(argv[i], "flow2:", 6)) {
            s.solver = CF_SOLVER_FLOW2;
            s.flow_m = atoi(argv[i] + 6);
        } else if (!strcmp(argv[i], "fire"))
            s.solver = CF_SOLVER_FIRE;
        else if (!strcmp(argv[i], "cg"))
            s.solver = CF_SOLVER_CG;
        else if (!strcmp(argv[i], "newton"))
            s.solver = CF_SOLVER_NEWTON;
        else if (!strncmp(argv[i], "dt:", 3))
            s.dt = strtod(argv[i] + 3, 0);
        else if (strcmp(argv[i], "paper")) {
            fprintf(stderr, "bad config %s\n", argv[i]);
            return 2;
        }
        if (cf_workspace_bytes(&s, &bytes) != CF_OK) {
            fprintf(stderr, "invalid: %s\n", argv[i]);
            return 2;
        }
        mem = malloc(bytes);
        if (!mem || cf_init(&s, mem, bytes, &sim) != CF_OK) return 2;
        t0 = bench_cpu_seconds();
        st = cf_step(sim);
        t1 = bench_cpu_seconds();
        if (!have_first) {
            memcpy(fx0, sim->x, sizeof(double) * (size_t)nodes);
            memcpy(fy0, sim->y, sizeof(double) * (size_t)nodes);
            have_first = 1;
        }
        dfirst = max_diff(nodes, sim->x, sim->y, fx0, fy0);
        dref = have_ref ? max_diff(nodes, sim->x, sim->y, rx, ry) : -1.0;
        printf("L%dH%d %-10s ftol %.0e time %9.4f s updates %11lld fmax %.2e dx_first %.3e "
               "dx_lammps %.3e breaks %d %s\n",
               L, H, argv[i], ftol, t1 - t0, (long long)sim->updates, sim->fmax, dfirst, dref,
               sim->n_breaks, cf_status_name(st));
        if (out)
            fprintf(out, "L%dH%d,%s,%.0e,%.4f,%lld,%.3e,%.3e,%.3e,%d,%s\n", L, H, argv[i], ftol,
                    t1 - t0, (long long)sim->updates, sim->fmax, dfirst, dref, sim->n_breaks,
                    cf_status_name(st));
        free(mem);
    }
    if (out) fclose(out);
    free(rx);
    free(ry);
    free(fx0);
    free(fy0);
    return 0;
}
