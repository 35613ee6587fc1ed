/* check_reference.c - suite "reference": the paper's relaxation against equilibria computed by an
 * independent code (LAMMPS, conjugate gradient, max force < 1e-12; verify/data/).
 *
 * Setup, as in verify/data/README.md: the undeformed unit lattice, substrate fixed, the
 * top row's horizontal springs at d_1 = cf_dry_length(b, r, 1), every other spring at 1, relaxed
 * with the force criterion. It is built through the private struct (no drying schedule, no
 * breaking) so that only the relaxation is compared.
 *
 * Step size. The paper's dt = 0.005 needs ~2.3e7 updates for L = 20, H = 8 and ~3e8 for L = 80,
 * H = 12 at max force 1e-7. The update x <- x + F dt^2 is gradient descent on the energy with
 * step dt^2, and the Hessian of the energy is at most 8 (each spring contributes at most k = 1
 * per end, four springs per node), so any dt^2 < 2/8 descends monotonically along the same
 * gradient flow. dt = 0.45 (dt^2 = 0.2025) is used here: about 8100x fewer updates than the
 * paper's dt, ending 3.9e-9 from its end point on L = 20 at 1e-7.
 * verlet/energy_descent_below_limit checks the descent; this suite checks the end point.
 *
 * Tolerances. The lattice has soft modes: the README reports that minimisers stopped at max
 * force 1e-7 differ from the reference by up to ~4e-6 (L = 20) and ~7e-5 (L = 80), i.e. the
 * position error is about c * fmax with c ~ 40 (L = 20) and ~700 (L = 80). We converge to a much
 * smaller ftol and allow 3 c ftol, with c taken from the README (not from our own output). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "runner.h"
#include "sim.h"
#include "util.h"

#define REF_DT 0.45

typedef struct ref_pos {
    int L, H, nodes;
    double *x, *y;
} ref_pos;

typedef struct ref_bond {
    int spring; /* our canonical index */
    double r0, len, strain;
} ref_bond;

typedef struct ref_bonds {
    int count;
    ref_bond *b;
} ref_bonds;

/* Read pos_L*_H*.csv: header "i,j,x,y", then one line per node. 0 on any format error (with a
 * message); every node must appear exactly once. */
static int read_positions(cft *t, const char *path, int L, int H, ref_pos *p)
{
    FILE *f = fopen(path, "r");
    char line[256];
    unsigned char *seen;
    int count = 0, ok = 1, n;
    p->L = L;
    p->H = H;
    p->nodes = L * (H + 1);
    p->x = calloc((size_t)p->nodes, sizeof *p->x);
    p->y = calloc((size_t)p->nodes, sizeof *p->y);
    seen = calloc((size_t)p->nodes, 1);
    if (!f || !p->x || !p->y || !seen) {
        cft_fail(t, __FILE__, __LINE__, "cannot open %s", path);
        if (f) fclose(f);
        free(seen);
        return 0;
    }
    if (!fgets(line, sizeof line, f) || strcmp(line, "i,j,x,y\n") != 0) {
        cft_fail(t, __FILE__, __LINE__, "%s: header is not 'i,j,x,y'", path);
        ok = 0;
    }
    while (ok && fgets(line, sizeof line, f)) {
        int i, j, used = 0;
        double x, y;
        if (sscanf(line, "%d,%d,%lf,%lf%n", &i, &j, &x, &y, &used) != 4 ||
            (line[used] != '\n' && line[used] != '\0') || i < 0 || i >= L || j < 0 || j > H ||
            seen[j * L + i]) {
            cft_fail(t, __FILE__, __LINE__, "%s: bad or repeated line '%s'", path, line);
            ok = 0;
            break;
        }
        seen[j * L + i] = 1;
        p->x[j * L + i] = x;
        p->y[j * L + i] = y;
        count++;
    }
    fclose(f);
    if (ok && count != p->nodes) {
        cft_fail(t, __FILE__, __LINE__, "%s: %d nodes, want %d", path, count, p->nodes);
        ok = 0;
    }
    /* the substrate is fixed at the unit lattice */
    for (n = 0; ok && n < L; n++)
        if (p->x[n] != (double)n || p->y[n] != 0.0) {
            cft_fail(t, __FILE__, __LINE__, "%s: substrate node %d at (%g, %g)", path, n, p->x[n],
                     p->y[n]);
            ok = 0;
        }
    free(seen);
    return ok;
}

/* Read bonds_*.csv: header "a_i,a_j,b_i,b_j,kind,row,r0,len,strain". Each bond is mapped to our
 * canonical spring index from the order documented in clayfilm.h, then cross-checked against
 * cf_spring_info's end nodes. */
static int read_bonds(cft *t, const char *path, const cf_sim *sim, ref_bonds *rb)
{
    FILE *f = fopen(path, "r");
    char line[256];
    unsigned char *seen = calloc((size_t)sim->springs, 1);
    const int L = sim->L, H = sim->H;
    int ok = 1;
    rb->count = 0;
    rb->b = calloc((size_t)sim->springs, sizeof *rb->b);
    if (!f || !seen || !rb->b) {
        cft_fail(t, __FILE__, __LINE__, "cannot open %s", path);
        if (f) fclose(f);
        free(seen);
        return 0;
    }
    if (!fgets(line, sizeof line, f) || strcmp(line, "a_i,a_j,b_i,b_j,kind,row,r0,len,strain\n")) {
        cft_fail(t, __FILE__, __LINE__, "%s: unexpected header", path);
        ok = 0;
    }
    while (ok && fgets(line, sizeof line, f)) {
        int ai, aj, bi, bj, row, s, used = 0;
        char kind;
        double r0, len, strain;
        cf_spring_state st;
        if (sscanf(line, "%d,%d,%d,%d,%c,%d,%lf,%lf,%lf%n", &ai, &aj, &bi, &bj, &kind, &row, &r0,
                   &len, &strain, &used) != 9 || (line[used] != '\n' && line[used] != '\0')) {
            cft_fail(t, __FILE__, __LINE__, "%s: bad line '%s'", path, line);
            ok = 0;
            break;
        }
        if (kind == 'h' && bi == ai + 1 && bj == aj && aj >= 1 && aj <= H && ai >= 0 && bi < L)
            s = (aj - 1) * (L - 1) + ai;
        else if (kind == 'v' && bi == ai && bj == aj + 1 && aj >= 0 && aj < H && ai >= 0 && ai < L)
            s = H * (L - 1) + aj * L + ai;
        else {
            cft_fail(t, __FILE__, __LINE__, "%s: not a spring of the lattice: '%s'", path, line);
            ok = 0;
            break;
        }
        cf_spring_info(sim, s, &st);
        if (st.a != aj * L + ai || st.b != bj * L + bi || seen[s]) {
            cft_fail(t, __FILE__, __LINE__, "%s: bond '%s' maps to spring %d (%d-%d)%s", path,
                     line, s, st.a, st.b, seen[s] ? ", seen twice" : "");
            ok = 0;
            break;
        }
        seen[s] = 1;
        rb->b[rb->count].spring = s;
        rb->b[rb->count].r0 = r0;
        rb->b[rb->count].len = len;
        rb->b[rb->count].strain = strain;
        rb->count++;
    }
    fclose(f);
    free(seen);
    if (ok && rb->count != sim->springs) {
        cft_fail(t, __FILE__, __LINE__, "%s: %d bonds, want %d", path, rb->count, sim->springs);
        ok = 0;
    }
    return ok;
}

static cf_sim *make_setup(cft_sim *sb, int L, int H, double dt)
{
    cf_scene s;
    cft_film_scene(&s, L, H);
    s.dt = dt;
    s.criterion = CF_CRIT_FORCE;
    s.max_updates = 1000000; /* 15x what L = 80 needs: a broken core fails, not hangs */
    if (!cft_sim_open(sb, &s)) return 0;
    cft_dry_top_row(sb->sim, cf_dry_length(s.b, s.r, 1));
    return sb->sim;
}

/* max over nodes of max(|x - x_ref|, |y - y_ref|) */
static double max_pos_diff(const cf_sim *sim, const ref_pos *p)
{
    double m = 0.0;
    int n;
    for (n = 0; n < sim->nodes; n++) {
        m = fmax(m, fabs(sim->x[n] - p->x[n]));
        m = fmax(m, fabs(sim->y[n] - p->y[n]));
    }
    return m;
}

/* Relax to ftol and compare positions with the reference within `allow`. */
static void relax_and_compare(cft *t, cf_sim *sim, const ref_pos *p, double ftol, double allow,
                              double *diff, int64_t *updates)
{
    cf_status st;
    sim->sc.ftol = ftol;
    st = cfi_relax(sim);
    *updates += sim->last_relax.updates;
    *diff = max_pos_diff(sim, p);
    CFT_CHECK(t, st == CF_OK, "L%d H%d ftol %g: cfi_relax returned %s", sim->L, sim->H, ftol,
              cf_status_name(st));
    CFT_CHECK(t, *diff < allow, "L%d H%d ftol %g: max position difference %.3g > %.3g allowed",
              sim->L, sim->H, ftol, *diff, allow);
    if (t->verbose)
        printf("    L%d H%d dt %g ftol %g: %lld updates in all, max |dx| %.3g (allowed %.3g)\n",
               sim->L, sim->H, sim->sc.dt, ftol, (long long)*updates, *diff, allow);
}

/* Energy and strains of our state against the reference bonds: natural lengths must be the
 * same doubles (the reference used d_1 = 0.9534281832640076), lengths and strains agree within
 * `sallow`, and the energies within `eallow` (energy is second order in the position error at a
 * minimum, so it agrees far better than the positions). */
static void compare_bonds(cft *t, const cf_sim *sim, const ref_bonds *rb, double sallow,
                          double eallow, double *e_ours, double *e_ref, double *smax_ours,
                          double *smax_ref, double *sdiff)
{
    int q;
    *e_ours = *e_ref = *smax_ours = *smax_ref = *sdiff = 0.0;
    for (q = 0; q < rb->count; q++) {
        const ref_bond *b = &rb->b[q];
        const double len = cfi_spring_length(sim, b->spring), l0 = sim->l0[b->spring];
        const double strain = (len - l0) / l0;
        CFT_CHECK(t, l0 == b->r0, "spring %d: natural length %.17g, reference %.17g", b->spring,
                  l0, b->r0);
        *e_ours += 0.5 * (len - l0) * (len - l0);
        *e_ref += 0.5 * (b->len - b->r0) * (b->len - b->r0);
        if (fabs(strain) > fabs(*smax_ours)) *smax_ours = strain;
        if (fabs(b->strain) > fabs(*smax_ref)) *smax_ref = b->strain;
        *sdiff = fmax(*sdiff, fabs(strain - b->strain));
        *sdiff = fmax(*sdiff, fabs(len - b->len));
    }
    CFT_CHECK(t, *sdiff < sallow, "L%d H%d: max strain/length difference %.3g > %.3g", sim->L,
              sim->H, *sdiff, sallow);
    CFT_CHECK(t, fabs(*e_ours - *e_ref) < eallow, "L%d H%d: energy %.12g, reference %.12g",
              sim->L, sim->H, *e_ours, *e_ref);
    CFT_CHECK(t, fabs(*smax_ours - *smax_ref) < sallow, "L%d H%d: max strain %.12g, reference "
              "%.12g", sim->L, sim->H, *smax_ours, *smax_ref);
    if (t->verbose)
        printf("    L%d H%d: energy %.12g (reference %.12g, |dE| %.3g), max strain %.12g "
               "(reference %.12g), max |strain or length difference| %.3g\n", sim->L, sim->H,
               *e_ours, *e_ref, fabs(*e_ours - *e_ref), *smax_ours, *smax_ref, *sdiff);
}

/* L = 20, H = 8: the zero-energy state. At the paper's tolerance (1e-7) the README's ~4e-6
 * applies (allow 3x); converged to 1e-12 (the reference stopped at 8.6e-14) allow 3 * 40 * 1e-12.
 * A second step size (dt = 0.3) must land on the same point: the end point belongs to the
 * gradient flow, not to the step. */
static void test_L20_H8(cft *t)
{
    ref_pos p;
    ref_bonds rb;
    cft_sim sb, sb2;
    cf_sim *sim = make_setup(&sb, 20, 8, REF_DT), *sim2;
    double diff, e, er, sm, smr, sd;
    int64_t upd = 0, upd2 = 0;
    int n;
    CFT_REQUIRE(t, sim, "cf_init");
    CFT_REQUIRE(t, read_positions(t, CFT_DATA_DIR "/pos_L20_H8.csv", 20, 8, &p),
                "reference positions");
    CFT_REQUIRE(t, read_bonds(t, CFT_DATA_DIR "/bonds_L20_H8.csv", sim, &rb),
                "reference bonds");
    /* the start is far from the reference: the comparison is not vacuous */
    CFT_CHECK(t, max_pos_diff(sim, &p) > 0.1, "the undeformed lattice is already at the "
              "reference (%.3g)", max_pos_diff(sim, &p));
    relax_and_compare(t, sim, &p, 1e-7, 3.0 * 4e-6, &diff, &upd);
    relax_and_compare(t, sim, &p, 1e-12, 3.0 * 40.0 * 1e-12, &diff, &upd);
    /* zero energy: strains ~ 1e-12 or below on both sides */
    compare_bonds(t, sim, &rb, 3.0 * 3.0 * 40.0 * 1e-12, 1e-18, &e, &er, &sm, &smr, &sd);
    CFT_CHECK(t, e < 1e-20 && er < 1e-20, "not the zero-energy state: E %.3g, reference %.3g", e,
              er);

    sim2 = make_setup(&sb2, 20, 8, 0.3);
    CFT_REQUIRE(t, sim2, "cf_init");
    relax_and_compare(t, sim2, &p, 1e-12, 3.0 * 40.0 * 1e-12, &diff, &upd2);
    diff = 0.0;
    for (n = 0; n < sim->nodes; n++)
        diff = fmax(diff, fmax(fabs(sim->x[n] - sim2->x[n]), fabs(sim->y[n] - sim2->y[n])));
    CFT_CHECK(t, diff < 2.0 * 3.0 * 40.0 * 1e-12, "dt 0.45 and dt 0.3 end %.3g apart", diff);
    if (t->verbose) printf("    dt 0.45 vs dt 0.3: max |dx| %.3g\n", diff);
    cft_sim_close(&sb2);
    cft_sim_close(&sb);
    free(p.x);
    free(p.y);
    free(rb.b);
}

/* L = 80, H = 12: a strained equilibrium (energy 9.4757e-3, max strain 1.387e-2). At 1e-7 the
 * README's ~7e-5 applies (allow 3x); converged to 1e-10, allow 3 * 700 * 1e-10 = 2.1e-7 in
 * position; lengths and strains are first order in the position error (|d strain| <=
 * 2 sqrt 2 |dx| / l, l >= 0.95: allow 3 * 2.1e-7), and the energy second order (allow 1e-11,
 * ~1e-9 relative). */
static void test_L80_H12(cft *t)
{
    ref_pos p;
    ref_bonds rb;
    cft_sim sb;
    cf_sim *sim = make_setup(&sb, 80, 12, REF_DT);
    double diff, e, er, sm, smr, sd;
    int64_t upd = 0;
    CFT_REQUIRE(t, sim, "cf_init");
    CFT_REQUIRE(t, read_positions(t, CFT_DATA_DIR "/pos_L80_H12.csv", 80, 12, &p),
                "reference positions");
    CFT_REQUIRE(t, read_bonds(t, CFT_DATA_DIR "/bonds_L80_H12.csv", sim, &rb),
                "reference bonds");
    CFT_CHECK(t, max_pos_diff(sim, &p) > 0.1, "the undeformed lattice is already at the reference");
    relax_and_compare(t, sim, &p, 1e-7, 3.0 * 7e-5, &diff, &upd);
    relax_and_compare(t, sim, &p, 1e-10, 3.0 * 700.0 * 1e-10, &diff, &upd);
    compare_bonds(t, sim, &rb, 3.0 * 3.0 * 700.0 * 1e-10, 1e-11, &e, &er, &sm, &smr, &sd);
    cft_sim_close(&sb);
    free(p.x);
    free(p.y);
    free(rb.b);
}

void suite_reference(cft *t)
{
    cft_run(t, "reference/lammps_L20_H8", CFT_QUICK, test_L20_H8);
    cft_run(t, "reference/lammps_L80_H12", CFT_FULL, test_L80_H12);
}
