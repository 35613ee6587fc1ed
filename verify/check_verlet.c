/* check_verlet.c - suite "verlet": the paper's force and update ("simplified Verlet",
 * x <- x + F dt^2, unit mass) checked to the last bit against forces written out here by hand,
 * the force against minus the gradient of the energy, and energy descent below the stability
 * limit (white box, through sim.h).
 *
 * The hand computation follows the evaluation order documented in relax_paper.c, so equality is
 * exact (compared bit for bit): per spring d = x_b - x_a, len = sqrt(dx dx + dy dy),
 * c = (k (len - l)) / len, f = c d (the force on the lower-index end a); per sample node
 * g = ((right - left) + up) - down, a missing spring contributing +0.0. A different order or
 * formula is caught by the bit comparison; a wrong formula also by the order-free checks. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "forces.h" /* white-box: the kernel, and sim.h */
#include "runner.h"
#include "util.h"

static cf_sim *make_sim(cft_sim *sb, int L, int H, double dt)
{
    cf_scene s;
    cft_film_scene(&s, L, H);
    s.dt = dt;
    s.criterion = CF_CRIT_FORCE;
    return cft_sim_open(sb, &s);
}

/* Force of a spring on end a = (xa, ya) from end b, the formula of docs/model.md (Springs and the
 * force scale), k (|d| - l) d / |d|, in the documented evaluation order. */
static void spring_force(double xa, double ya, double xb, double yb, double k, double l,
                         double *fx, double *fy)
{
    const double dx = xb - xa, dy = yb - ya;
    const double len = sqrt(dx * dx + dy * dy);
    const double c = (k * (len - l)) / len;
    *fx = c * dx;
    *fy = c * dy;
}

/* The same force evaluated in another order, k (len - l) (d / len): equal up to rounding. */
static void spring_force_alt(double xa, double ya, double xb, double yb, double k, double l,
                             double *fx, double *fy)
{
    const double dx = xb - xa, dy = yb - ya;
    const double len = hypot(dx, dy);
    *fx = k * (len - l) * (dx / len);
    *fy = k * (len - l) * (dy / len);
}

typedef void (*force_fn)(double, double, double, double, double, double, double *, double *);

/* Net force on every sample node by hand (substrate nodes: 0), and the max of fx^2 + fy^2. */
static double hand_forces(const cf_sim *sim, const double *x, const double *y, force_fn f,
                          double *fx, double *fy)
{
    const int L = sim->L, H = sim->H;
    double fmax2 = 0.0;
    int i, j;
    for (i = 0; i < L; i++) fx[i] = fy[i] = 0.0;
    for (j = 1; j <= H; j++) {
        for (i = 0; i < L; i++) {
            const int n = j * L + i;
            double rx = 0.0, ry = 0.0, lx = 0.0, ly = 0.0, ux = 0.0, uy = 0.0, dx, dy, f2;
            int s;
            if (i < L - 1) {
                s = cft_h_index(L, i, j);
                f(x[n], y[n], x[n + 1], y[n + 1], sim->k[s], sim->l0[s], &rx, &ry);
            }
            if (i > 0) {
                s = cft_h_index(L, i - 1, j);
                f(x[n - 1], y[n - 1], x[n], y[n], sim->k[s], sim->l0[s], &lx, &ly);
            }
            if (j < H) {
                s = cft_v_index(L, H, i, j);
                f(x[n], y[n], x[n + L], y[n + L], sim->k[s], sim->l0[s], &ux, &uy);
            }
            s = cft_v_index(L, H, i, j - 1);
            f(x[n - L], y[n - L], x[n], y[n], sim->k[s], sim->l0[s], &dx, &dy);
            fx[n] = ((rx - lx) + ux) - dx;
            fy[n] = ((ry - ly) + uy) - dy;
            f2 = fx[n] * fx[n] + fy[n] * fy[n];
            if (f2 > fmax2) fmax2 = f2;
        }
    }
    return fmax2;
}

/* Perturb every node by up to +-amp (substrate nodes too: they are fixed, not at the origin),
 * and give every spring a natural length in [lo, hi]. */
static void perturb(cf_sim *sim, uint64_t seed, double amp, double lo, double hi)
{
    int n, s;
    for (n = 0; n < sim->nodes; n++) {
        sim->x[n] += amp * (2.0 * cft_lcg_uniform(&seed) - 1.0);
        sim->y[n] += amp * (2.0 * cft_lcg_uniform(&seed) - 1.0);
    }
    for (s = 0; s < sim->springs; s++) sim->l0[s] = lo + (hi - lo) * cft_lcg_uniform(&seed);
}

/* Compare the core's forces with the hand computation: bits for every sample node, the
 * returned max squared force, and zero force stored for the fixed substrate. */
static void check_forces_exact(cft *t, cf_sim *sim, const char *what)
{
    double *fx = malloc((size_t)sim->nodes * sizeof *fx), *fy = malloc((size_t)sim->nodes * sizeof *fy);
    double want2, got2;
    int n, bad = 0;
    CFT_REQUIRE(t, fx && fy, "malloc");
    want2 = hand_forces(sim, sim->x, sim->y, spring_force, fx, fy);
    got2 = cfi_forces(sim);
    for (n = sim->L; n < sim->nodes; n++) {
        if (!cft_same_bits(sim->fx[n], fx[n]) || !cft_same_bits(sim->fy[n], fy[n])) {
            if (bad++ < 5)
                cft_fail(t, __FILE__, __LINE__, "%s: node %d force (%.17g, %.17g), by hand "
                         "(%.17g, %.17g)", what, n, sim->fx[n], sim->fy[n], fx[n], fy[n]);
        }
    }
    CFT_CHECK(t, cft_same_bits(got2, want2), "%s: cfi_forces returned max f^2 %.17g, by hand %.17g",
              what, got2, want2);
    for (n = 0; n < sim->L; n++) /* a checkpoint carries these too */
        if ((!cft_same_bits(sim->fx[n], 0.0) || !cft_same_bits(sim->fy[n], 0.0)) && bad++ < 5)
            cft_fail(t, __FILE__, __LINE__, "%s: fixed substrate node %d has force (%.17g, %.17g)",
                     what, n, sim->fx[n], sim->fy[n]);
    free(fx);
    free(fy);
}

/* ---------------------------------------------------------------------------------------- */

/* L = 2, H = 1: two sample nodes, one horizontal and two adhesion springs; every force is
 * written out literally. */
static void test_forces_L2H1(cft *t)
{
    cft_sim sb;
    cf_sim *sim = make_sim(&sb, 2, 1, 0.005);
    double h_x, h_y, a0x, a0y, a1x, a1y, g;
    CFT_REQUIRE(t, sim, "cf_init");
    /* nodes: 0 = (0,0), 1 = (1,0) substrate; 2 = (0,1), 3 = (1,1) sample */
    sim->x[2] = 0.1;   sim->y[2] = 1.05;
    sim->x[3] = 0.93;  sim->y[3] = 0.98;
    sim->l0[0] = 0.95; /* horizontal (0,1)-(1,1) */
    sim->l0[1] = 1.0;  /* adhesion (0,0)-(0,1) */
    sim->l0[2] = 0.97; /* adhesion (1,0)-(1,1) */
    spring_force(0.1, 1.05, 0.93, 0.98, 1.0, 0.95, &h_x, &h_y);
    spring_force(0.0, 0.0, 0.1, 1.05, 1.0, 1.0, &a0x, &a0y);
    spring_force(1.0, 0.0, 0.93, 0.98, 1.0, 0.97, &a1x, &a1y);
    cfi_forces(sim);
    /* node 2: right = horizontal, no left, no up (top row), down = adhesion 0 */
    g = ((h_x - 0.0) + 0.0) - a0x;
    CFT_CHECK(t, cft_same_bits(sim->fx[2], g), "node 2 fx %.17g, want %.17g", sim->fx[2], g);
    g = ((h_y - 0.0) + 0.0) - a0y;
    CFT_CHECK(t, cft_same_bits(sim->fy[2], g), "node 2 fy %.17g, want %.17g", sim->fy[2], g);
    /* node 3: no right, left = horizontal, down = adhesion 1 */
    g = ((0.0 - h_x) + 0.0) - a1x;
    CFT_CHECK(t, cft_same_bits(sim->fx[3], g), "node 3 fx %.17g, want %.17g", sim->fx[3], g);
    g = ((0.0 - h_y) + 0.0) - a1y;
    CFT_CHECK(t, cft_same_bits(sim->fy[3], g), "node 3 fy %.17g, want %.17g", sim->fy[3], g);
    /* the per-spring record: force on end a */
    CFT_CHECK(t, cft_same_bits(sim->sfx[0], h_x) && cft_same_bits(sim->sfy[0], h_y), "sfx/sfy of spring 0");
    CFT_CHECK(t, cft_same_bits(sim->sfx[1], a0x) && cft_same_bits(sim->sfy[1], a0y), "sfx/sfy of spring 1");
    CFT_CHECK(t, cft_same_bits(sim->sfx[2], a1x) && cft_same_bits(sim->sfy[2], a1y), "sfx/sfy of spring 2");
    /* the net force on the sample balances the substrate's reactions (a0, a1 act on the
     * substrate ends): an order-free check of the signs */
    CFT_CHECK(t, fabs((sim->fx[2] + sim->fx[3]) + (a0x + a1x)) < 1e-15 &&
                 fabs((sim->fy[2] + sim->fy[3]) + (a0y + a1y)) < 1e-15,
              "sample forces do not balance the substrate reactions");
    check_forces_exact(t, sim, "L2H1");
    cft_sim_close(&sb);
}

/* L = 3, H = 2: the interior node (1,1) has all four springs; written out literally. */
static void test_forces_four_springs(cft *t)
{
    cft_sim sb;
    cf_sim *sim = make_sim(&sb, 3, 2, 0.005);
    static const double px[9] = {0.0, 1.0, 2.0, 0.03, 1.08, 1.96, -0.05, 0.97, 2.1};
    static const double py[9] = {0.0, 0.0, 0.0, 0.95, 1.02, 1.01, 2.04, 1.93, 2.0};
    double rx, ry, lx, ly, ux, uy, dx, dy, gx, gy;
    int n, s;
    CFT_REQUIRE(t, sim, "cf_init");
    for (n = 0; n < 9; n++) { sim->x[n] = px[n]; sim->y[n] = py[n]; }
    for (s = 0; s < sim->springs; s++) sim->l0[s] = 0.9 + 0.01 * s; /* all different */
    /* node 4 = (1,1). right: h(1,1) = spring 2 (row 1 has springs 0, 1; row 2 has 2, 3)...
     * canonical: horizontal (j-1)(L-1)+i: h(0,1) = 0, h(1,1) = 1, h(0,2) = 2, h(1,2) = 3;
     * vertical H(L-1)+jL+i = 4 + 3j + i: adhesion (1,0)-(1,1) = 5, (1,1)-(1,2) = 8 */
    spring_force(px[4], py[4], px[5], py[5], 1.0, sim->l0[1], &rx, &ry); /* right */
    spring_force(px[3], py[3], px[4], py[4], 1.0, sim->l0[0], &lx, &ly); /* left */
    spring_force(px[4], py[4], px[7], py[7], 1.0, sim->l0[8], &ux, &uy); /* up */
    spring_force(px[1], py[1], px[4], py[4], 1.0, sim->l0[5], &dx, &dy); /* down (adhesion) */
    gx = ((rx - lx) + ux) - dx;
    gy = ((ry - ly) + uy) - dy;
    cfi_forces(sim);
    CFT_CHECK(t, cft_same_bits(sim->fx[4], gx), "node (1,1) fx %.17g, want %.17g", sim->fx[4], gx);
    CFT_CHECK(t, cft_same_bits(sim->fy[4], gy), "node (1,1) fy %.17g, want %.17g", sim->fy[4], gy);
    /* the order matters at this level: a different order gives different bits here, so the
     * check above really pins the documented order (if these happened to agree the data
     * would not discriminate) */
    CFT_CHECK(t, !cft_same_bits(gx, ((rx + ux) - lx) - dx) || !cft_same_bits(gy, ((ry + uy) - ly) - dy) ||
                 !cft_same_bits(gx, rx - (lx - (ux - dx))) || !cft_same_bits(gy, ry - (ly - (uy - dy))),
              "test data does not discriminate summation orders");
    check_forces_exact(t, sim, "L3H2");
    cft_sim_close(&sb);
}

/* Random perturbed lattices, with broken springs (k = 0): all nodes bit-exact, and within
 * rounding of a differently evaluated formula (hypot, d / len first). */
static void check_forces_random(cft *t, int L, int H, uint64_t c)
{
    {
        cft_sim sb;
        cf_sim *sim = make_sim(&sb, L, H, 0.005);
        double *fx, *fy, scale = 0.0;
        char what[64];
        int n, s;
        uint64_t seed = 77 + c;
        CFT_REQUIRE(t, sim, "cf_init");
        perturb(sim, 1000 + c, 0.2, 0.6, 1.1);
        for (s = 0; s < sim->springs; s++)
            if (cft_lcg_uniform(&seed) < 0.15) { sim->k[s] = 0.0; sim->broken[s] = 1; }
        sprintf(what, "random L%d H%d", sim->L, sim->H);
        check_forces_exact(t, sim, what);
        fx = malloc((size_t)sim->nodes * sizeof *fx);
        fy = malloc((size_t)sim->nodes * sizeof *fy);
        CFT_REQUIRE(t, fx && fy, "malloc");
        hand_forces(sim, sim->x, sim->y, spring_force_alt, fx, fy);
        for (n = sim->L; n < sim->nodes; n++) scale = fmax(scale, fabs(fx[n]) + fabs(fy[n]));
        CFT_CHECK(t, scale > 0.05, "%s: forces too small to test (%g)", what, scale);
        for (n = sim->L; n < sim->nodes; n++)
            CFT_CHECK(t, fabs(sim->fx[n] - fx[n]) <= 1e-15 && fabs(sim->fy[n] - fy[n]) <= 1e-15,
                      "%s node %d: (%.17g, %.17g) vs other order (%.17g, %.17g)", what, n,
                      sim->fx[n], sim->fy[n], fx[n], fy[n]);
        free(fx);
        free(fy);
        cft_sim_close(&sb);
    }
}

/* Every width from 2 to 34 nodes and 1 to 3 rows: the force loops may be blocked or vectorised
 * (chunks of several springs or nodes, boundary columns peeled, a last chunk overlapping the one
 * before, chunks running across row ends), and every such case must give the same bits as the
 * plain loop written here. Plus a few larger lattices, the paper's among them. */
static void test_forces_random(cft *t)
{
    static const int big[][2] = {{20, 8}, {37, 5}, {64, 2}, {80, 12}, {81, 4}};
    int L, H;
    size_t c;
    for (L = 2; L <= 34; L++)
        for (H = 1; H <= 3; H++) check_forces_random(t, L, H, (uint64_t)(100 * L + H));
    for (c = 0; c < sizeof big / sizeof big[0]; c++)
        check_forces_random(t, big[c][0], big[c][1], 7 + c);
}

/* A broken spring (k = 0) exerts exactly nothing: forces equal those of the lattice with that
 * spring's end nodes pulled by the others only (checked by zeroing its natural length too: a
 * k = 0 spring is force-free whatever its length). */
static void test_broken_spring_no_force(cft *t)
{
    cft_sim sb;
    cf_sim *sim = make_sim(&sb, 4, 3, 0.005);
    int s, n;
    double *fx, *fy;
    CFT_REQUIRE(t, sim, "cf_init");
    perturb(sim, 4242, 0.1, 0.8, 1.0);
    fx = malloc((size_t)sim->nodes * sizeof *fx);
    fy = malloc((size_t)sim->nodes * sizeof *fy);
    CFT_REQUIRE(t, fx && fy, "malloc");
    s = cft_h_index(4, 1, 2); /* a middle horizontal spring */
    sim->k[s] = 0.0;
    sim->broken[s] = 1;
    cfi_forces(sim);
    memcpy(fx, sim->fx, (size_t)sim->nodes * sizeof *fx);
    memcpy(fy, sim->fy, (size_t)sim->nodes * sizeof *fy);
    sim->l0[s] = 0.1; /* would pull hard if intact */
    cfi_forces(sim);
    for (n = 0; n < sim->nodes; n++)
        CFT_CHECK(t, sim->fx[n] == fx[n] && sim->fy[n] == fy[n], "node %d: a broken spring's "
                  "natural length changed the force", n);
    CFT_CHECK(t, sim->sfx[s] == 0.0 && sim->sfy[s] == 0.0, "broken spring force (%g, %g)",
              sim->sfx[s], sim->sfy[s]);
    free(fx);
    free(fy);
    cft_sim_close(&sb);
}

/* One update x <- x + F dt^2, bit-exact. It goes through cfi_relax with max_updates = 1 and a
 * force tolerance no state meets (1e-300), so cfi_relax must apply exactly one update and
 * return CF_ERR_UPDATE_LIMIT: that exercises the core's own update (a static function) rather
 * than a copy of it. The expected positions are x0 + F0 * (dt * dt) with F0 by hand. */
static void check_updates(cft *t, int L, int H, double dt, int updates, uint64_t seed)
{
    /* seed 0: no perturbation, the state after drying step 1 (top row at d_1). Its column-0
     * nodes sit at x = 0 exactly, so x + F dt^2 is the product F * dt^2 itself, unrounded by
     * the addition: that pins dt^2 = dt * dt (a perturbed x ~ 1 would hide a last-bit
     * difference of the product, such as (F dt) dt). */
    cft_sim sb;
    cf_sim *sim = make_sim(&sb, L, H, dt);
    double *x, *y, *fx, *fy, first2 = 0.0, last2 = 0.0;
    const double dt2 = dt * dt;
    int n, u, bad = 0;
    cf_status st;
    CFT_REQUIRE(t, sim, "cf_init");
    if (seed) perturb(sim, seed, 0.1, 0.85, 1.0);
    else
        for (n = 0; n < L - 1; n++) sim->l0[cft_h_index(L, n, H)] = cf_dry_length(0.05, 1.1, 1);
    x = malloc((size_t)sim->nodes * sizeof *x);
    y = malloc((size_t)sim->nodes * sizeof *y);
    fx = malloc((size_t)sim->nodes * sizeof *fx);
    fy = malloc((size_t)sim->nodes * sizeof *fy);
    CFT_REQUIRE(t, x && y && fx && fy, "malloc");
    memcpy(x, sim->x, (size_t)sim->nodes * sizeof *x);
    memcpy(y, sim->y, (size_t)sim->nodes * sizeof *y);
    /* the hand loop, on copies of the positions */
    for (u = 0; u < updates; u++) {
        const double f2 = hand_forces(sim, x, y, spring_force, fx, fy);
        if (u == 0) first2 = f2;
        for (n = L; n < sim->nodes; n++) {
            x[n] += fx[n] * dt2;
            y[n] += fy[n] * dt2;
        }
    }
    last2 = hand_forces(sim, x, y, spring_force, fx, fy);
    sim->sc.ftol = 1e-300;
    sim->sc.max_updates = updates;
    st = cfi_relax(sim);
    CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT, "cfi_relax with cap %d returned %s", updates,
              cf_status_name(st));
    CFT_CHECK(t, sim->last_relax.updates == updates, "applied %lld updates, want %d",
              (long long)sim->last_relax.updates, updates);
    CFT_CHECK(t, sim->updates == updates, "sim->updates = %lld", (long long)sim->updates);
    for (n = 0; n < sim->nodes; n++) {
        if (!cft_same_bits(sim->x[n], x[n]) || !cft_same_bits(sim->y[n], y[n])) {
            if (bad++ < 5)
                cft_fail(t, __FILE__, __LINE__, "L%d H%d dt %g, %d updates: node %d at "
                         "(%.17g, %.17g), by hand (%.17g, %.17g)", L, H, dt, updates, n,
                         sim->x[n], sim->y[n], x[n], y[n]);
        }
    }
    /* the substrate did not move (no slip) */
    for (n = 0; n < L; n++)
        CFT_CHECK(t, sim->x[n] == x[n] && sim->y[n] == y[n], "substrate node %d moved", n);
    /* the record, and the forces left at the final positions */
    CFT_CHECK(t, cft_same_bits(sim->last_relax.fmax_first, sqrt(first2)), "fmax_first %.17g, want "
              "%.17g", sim->last_relax.fmax_first, sqrt(first2));
    CFT_CHECK(t, cft_same_bits(sim->last_relax.fmax_last, sqrt(last2)), "fmax_last %.17g, want %.17g",
              sim->last_relax.fmax_last, sqrt(last2));
    for (n = L; n < sim->nodes; n++)
        CFT_CHECK(t, cft_same_bits(sim->fx[n], fx[n]) && cft_same_bits(sim->fy[n], fy[n]),
                  "force at the final positions, node %d", n);
    free(x);
    free(y);
    free(fx);
    free(fy);
    cft_sim_close(&sb);
}

static void test_one_update(cft *t)
{
    check_updates(t, 2, 1, 0.005, 1, 11);
    check_updates(t, 3, 1, 0.005, 1, 12);
    check_updates(t, 3, 2, 0.3, 1, 13);
    check_updates(t, 4, 2, 0.005, 1, 0);
    check_updates(t, 4, 2, 0.3, 1, 0);
}

static void test_many_updates(cft *t)
{
    int L;
    check_updates(t, 5, 3, 0.005, 200, 21);
    check_updates(t, 6, 4, 0.3, 200, 22);
    check_updates(t, 5, 3, 0.005, 200, 0);
    check_updates(t, 5, 3, 0.3, 200, 0);
    /* widths around any chunking of the node loops */
    for (L = 2; L <= 26; L++) {
        check_updates(t, L, 2, 0.3, 5, (uint64_t)(300 + L));
        check_updates(t, L, 3, 0.3, 5, 0);
    }
    check_updates(t, 80, 12, 0.3, 5, 0);
    check_updates(t, 80, 12, 0.005, 5, 555);
}

/* The forces on the substrate nodes with slip on the substrate, by hand, into fx[0..L-1], fy:
 * node i feels its adhesion spring's force on end a and the vertical hold -ky y (ky = slip_ky
 * k, k = 1 here), plus, with substrate_k > 0, ((right - left)) of its substrate springs
 * (stiffness substrate_k k, natural length 1; none left of node 0 or right of node L - 1);
 * horizontally it is pinned while |Fx| <= vth (gate: otherwise the full Fx; Coulomb:
 * Fx - sign(Fx) vth). Counts the pinned and moving nodes; returns the max f2. */
static double hand_substrate_forces(const cf_sim *sim, double *fx, double *fy, int *pinned,
                                    int *moving)
{
    const int L = sim->L, H = sim->H;
    const double vth = sim->sc.vth, ky = sim->sc.slip_ky;
    double fmax2 = 0.0;
    int i;
    for (i = 0; i < L; i++) {
        const int s = cft_v_index(L, H, i, 0);
        double ax, ay, gx, f2;
        spring_force(sim->x[i], sim->y[i], sim->x[i + L], sim->y[i + L], sim->k[s], sim->l0[s],
                     &ax, &ay);
        gx = ax;
        ay = ay - ky * sim->y[i];
        if (sim->sc.substrate_k > 0.0) {
            const double ks = sim->sc.substrate_k * sim->sc.k;
            double rx = 0.0, ry = 0.0, lx = 0.0, ly = 0.0;
            if (i < L - 1)
                spring_force(sim->x[i], sim->y[i], sim->x[i + 1], sim->y[i + 1], ks, 1.0, &rx, &ry);
            if (i > 0)
                spring_force(sim->x[i - 1], sim->y[i - 1], sim->x[i], sim->y[i], ks, 1.0, &lx, &ly);
            gx = gx + (rx - lx);
            ay = ay + (ry - ly);
        }
        if (fabs(gx) <= vth) { gx = 0.0; ++*pinned; }
        else {
            ++*moving;
            if (sim->sc.slip_rule == CF_SLIP_COULOMB) gx = gx > 0.0 ? gx - vth : gx + vth;
        }
        fx[i] = gx;
        fy[i] = ay;
        f2 = fx[i] * fx[i] + fy[i] * fy[i];
        if (f2 > fmax2) fmax2 = f2;
    }
    return fmax2;
}

/* Slip on: substrate node i feels its adhesion spring's force on end a and the vertical hold
 * -ky y; horizontally it is pinned while |Fx| <= vth (gate: otherwise the full Fx; Coulomb:
 * Fx - sign(Fx) vth). These forces count towards the max, and the substrate then moves by
 * F dt^2 like every other node. By hand, bit for bit. vth NaN: vth is |Fx| of substrate node
 * L / 2 exactly, and that node must be pinned. */
static void check_slip(cft *t, int L, int H, cf_slip_rule rule, double vth, double ky, double ks,
                       int *pinned, int *moving)
{
    cf_scene sc;
    cft_sim w;
    cf_sim *sim;
    double *fx, *fy, want2, got2, dt2, f2;
    double *x0, *y0;
    const int on_node = vth != vth; /* NaN: vth = |Fx| of substrate node L / 2 */
    int n;
    cf_status st;
    cft_film_scene(&sc, L, H);
    sc.vth = on_node ? 0.01 : vth;
    sc.slip_ky = ky;
    sc.slip_rule = rule;
    sc.substrate_k = ks;
    sc.dt = ks > 0.0 ? 0.2 : 0.3; /* dt^2 (2 + ky + 4 ks) < 2 */
    sc.criterion = CF_CRIT_FORCE;
    sim = cft_sim_open(&w, &sc);
    CFT_REQUIRE(t, sim, "cf_init");
    perturb(sim, 4000 + (uint64_t)L, 0.1, 0.85, 1.0);
    fx = malloc((size_t)sim->nodes * sizeof *fx);
    fy = malloc((size_t)sim->nodes * sizeof *fy);
    x0 = malloc((size_t)sim->nodes * sizeof *x0);
    y0 = malloc((size_t)sim->nodes * sizeof *y0);
    CFT_REQUIRE(t, fx && fy && x0 && y0, "malloc");
    if (on_node) { /* vth = |Fx| of substrate node L / 2 exactly: the gate (vth 0) passes it */
        int p = 0, m = 0;
        sim->sc.vth = 0.0;
        sim->sc.slip_rule = CF_SLIP_GATE;
        hand_substrate_forces(sim, fx, fy, &p, &m);
        sim->sc.vth = vth = fabs(fx[L / 2]);
        sim->sc.slip_rule = rule;
    }
    want2 = hand_forces(sim, sim->x, sim->y, spring_force, fx, fy);
    f2 = hand_substrate_forces(sim, fx, fy, pinned, moving);
    if (f2 > want2) want2 = f2;
    got2 = cfi_forces(sim);
    for (n = 0; n < sim->nodes; n++)
        CFT_CHECK(t, cft_same_bits(sim->fx[n], fx[n]) && cft_same_bits(sim->fy[n], fy[n]), "slip %s "
                  "L%d: node %d force (%.17g, %.17g), by hand (%.17g, %.17g)",
                  rule == CF_SLIP_COULOMB ? "coulomb" : "gate", L, n, sim->fx[n], sim->fy[n],
                  fx[n], fy[n]);
    CFT_CHECK(t, cft_same_bits(got2, want2), "slip: max f^2 %.17g, by hand %.17g", got2, want2);
    CFT_CHECK(t, !on_node || sim->fx[L / 2] == 0.0, "slip L%d: substrate node %d at |Fx| = vth "
              "moves", L, L / 2);
    /* one update moves the substrate too */
    memcpy(x0, sim->x, (size_t)sim->nodes * sizeof *x0);
    memcpy(y0, sim->y, (size_t)sim->nodes * sizeof *y0);
    sim->sc.ftol = 1e-300;
    sim->sc.max_updates = 1;
    st = cfi_relax(sim);
    CFT_CHECK(t, st == CF_ERR_UPDATE_LIMIT, "slip update: %s", cf_status_name(st));
    dt2 = sim->sc.dt * sim->sc.dt;
    for (n = 0; n < sim->nodes; n++)
        CFT_CHECK(t, cft_same_bits(sim->x[n], x0[n] + fx[n] * dt2) &&
                     cft_same_bits(sim->y[n], y0[n] + fy[n] * dt2), "slip update: node %d", n);
    free(fx);
    free(fy);
    free(x0);
    free(y0);
    cft_sim_close(&w);
}

static void test_slip_forces(cft *t)
{
    static const int widths[] = {2, 3, 9, 10, 11, 17, 20, 33};
    size_t w;
    int gp = 0, gm = 0, cp = 0, cm = 0;
    for (w = 0; w < sizeof widths / sizeof widths[0]; w++) {
        check_slip(t, widths[w], 2, CF_SLIP_GATE, 0.01, 1.0, 0.0, &gp, &gm);
        check_slip(t, widths[w], 3, CF_SLIP_COULOMB, 0.01, 3.0, 0.0, &cp, &cm);
    }
    CFT_CHECK(t, gp > 0 && gm > 0 && cp > 0 && cm > 0, "the data does not exercise both "
              "branches: gate %d pinned, %d moving; coulomb %d pinned, %d moving", gp, gm, cp, cm);
    if (t->verbose) printf("    substrate nodes: gate %d pinned, %d moving; coulomb %d pinned, "
                           "%d moving\n", gp, gm, cp, cm);
}

/* What the scalar formulation returns for the max node force squared (bench/relax_ref.c, and
 * the comment of fmax_of in forces.c), from forces by hand: acc = the sum of f2 = fx^2 + fy^2
 * over rows 1..H in node order, then over row 0 with slip; fmax2 = their max, NaN-blind; the
 * answer is acc when acc is NaN or inf (some force is, or the sum overflows), fmax2 otherwise.
 * *acc and *fmax2 say which kind of state the test made. */
static double scalar_max_rule(const cf_sim *sim, const double *fx, const double *fy, double *acc,
                              double *fmax2)
{
    int n;
    *acc = 0.0;
    *fmax2 = 0.0;
    for (n = sim->L; n < sim->nodes + (sim->slip ? sim->L : 0); n++) {
        const int m = n < sim->nodes ? n : n - sim->nodes; /* row 0 last */
        const double f2 = fx[m] * fx[m] + fy[m] * fy[m];
        *acc += f2;
        if (f2 > *fmax2) *fmax2 = f2;
    }
    return *acc - *acc == 0.0 ? *fmax2 : *acc;
}

/* cfi_forces' return against scalar_max_rule on the forces by hand (NaN: any NaN); returns
 * the rule's acc and fmax2. */
static void check_max_rule(cft *t, cf_sim *sim, const char *what, double *acc, double *fmax2)
{
    double *fx = malloc((size_t)sim->nodes * sizeof *fx), *fy = malloc((size_t)sim->nodes * sizeof *fy);
    double want, got;
    int pinned = 0, moving = 0;
    CFT_REQUIRE(t, fx && fy, "malloc");
    hand_forces(sim, sim->x, sim->y, spring_force, fx, fy);
    if (sim->slip) hand_substrate_forces(sim, fx, fy, &pinned, &moving);
    want = scalar_max_rule(sim, fx, fy, acc, fmax2);
    got = cfi_forces(sim);
    CFT_CHECK(t, want != want ? got != got : cft_same_bits(got, want),
              "%s: cfi_forces returned %.17g, the scalar rule %.17g (sum of f2 %.17g, max %.17g)",
              what, got, want, *acc, *fmax2);
    free(fx);
    free(fy);
}

/* Node (i, j) of a fresh L x H film (slip on the substrate when vth is finite, gate, slip_ky 1)
 * moved by (dx, dy), a second node (i2, j2) by (dx2, dy2). */
static cf_sim *displaced(cft_sim *sb, int L, int H, double vth, int i, int j, double dx,
                         double dy, int i2, int j2, double dx2, double dy2)
{
    cf_scene s;
    cf_sim *sim;
    cft_film_scene(&s, L, H);
    s.vth = vth;
    s.criterion = CF_CRIT_FORCE;
    sim = cft_sim_open(sb, &s);
    if (!sim) return NULL;
    sim->x[cft_node(L, i, j)] += dx;
    sim->y[cft_node(L, i, j)] += dy;
    sim->x[cft_node(L, i2, j2)] += dx2;
    sim->y[cft_node(L, i2, j2)] += dy2;
    return sim;
}

/* The max node force squared off the fast path: beyond the divergence limit, a sum of f2 that
 * overflows, a NaN force. A node of an unbroken lattice moved by D far from its neighbours
 * feels about 4 D (two springs along the move, two across it, each about D: len = D to the last
 * bit, c = 1) and each of its 4 neighbours about D. On L = 12, H = 4 (the chunked sums):
 *  - one node moved 1e6 in x: its f2 is about 1.6e13 > CF_FORCE_LIMIT^2 = 1e12, the sum about
 *    2e13 is finite: the answer is the max, not the sum;
 *  - D^2 = 7e306: a node moved by D in y in row 1 and one in x in row 3; each f2 is at most
 *    16 D^2 = 1.1e308, finite, but the sum 40 D^2 = 2.8e308 overflows: the answer is +inf (the
 *    neighbours' forces have the opposite sign of the moved node's, so a product of one node's
 *    component with its neighbour's is about -4 D^2, and a sum with it stays finite);
 *  - node (0, 1) moved by D in x, D^2 = 1.56e307: it feels -3 D (no left spring), f2 = 9 D^2,
 *    and its two neighbours D each: the sum, 11 D^2 = 1.716e308, is finite and the answer the
 *    max, 9 D^2 (one more D^2 in the sum would overflow it); the same with slip on the bottom
 *    row, whose sum is bottom_slip's;
 *  - with slip on the bottom row, nodes (3, 2) moved by D in y and (6, 3) in x, D^2 = 7e306 as
 *    above: the sum overflows, the answer +inf (bottom_slip's sum of f2 >= 0; no fx of row 1
 *    moves off 0, so the gate pins nothing the hand forces have);
 *  - a node at x = NaN: the answer is NaN (fmax2, NaN-blind, would be finite). */
static void test_max_force_scalar_rule(cft *t)
{
    const double d = sqrt(7e306), lim2 = CF_FORCE_LIMIT * CF_FORCE_LIMIT;
    cft_sim sb;
    cf_sim *sim;
    double acc, fmax2;
    sim = displaced(&sb, 12, 4, HUGE_VAL, 5, 2, 1e6, 0.0, 5, 2, 0.0, 0.0);
    CFT_REQUIRE(t, sim, "cf_init");
    check_max_rule(t, sim, "beyond the limit", &acc, &fmax2);
    CFT_CHECK(t, fmax2 > lim2 && acc > fmax2 && acc < 1e300, "beyond the limit: not the state "
              "meant (sum %.17g, max %.17g)", acc, fmax2);
    cft_sim_close(&sb);
    sim = displaced(&sb, 12, 4, HUGE_VAL, 3, 1, 0.0, d, 6, 3, d, 0.0);
    CFT_REQUIRE(t, sim, "cf_init");
    check_max_rule(t, sim, "sum overflows", &acc, &fmax2);
    CFT_CHECK(t, fmax2 > 1e308 && fmax2 <= DBL_MAX && acc == HUGE_VAL, "sum overflows: not the "
              "state meant (sum %.17g, max %.17g)", acc, fmax2);
    cft_sim_close(&sb);
    sim = displaced(&sb, 12, 4, HUGE_VAL, 0, 1, sqrt(1.56e307), 0.0, 0, 1, 0.0, 0.0);
    CFT_REQUIRE(t, sim, "cf_init");
    check_max_rule(t, sim, "corner", &acc, &fmax2);
    CFT_CHECK(t, fmax2 > 1.4e308 && acc < DBL_MAX && acc + fmax2 / 9.0 == HUGE_VAL, "corner: not "
              "the state meant (sum %.17g, max %.17g)", acc, fmax2);
    cft_sim_close(&sb);
    {
        cf_scene s; /* the same with slip on the bottom row (gate, vth 1: row 1's fx are 0 or D) */
        cft_film_scene(&s, 12, 4);
        s.vth = 1.0;
        s.slip_site = CF_SLIP_BOTTOM;
        s.criterion = CF_CRIT_FORCE;
        sim = cft_sim_open(&sb, &s);
        CFT_REQUIRE(t, sim && sim->slip_bottom, "cf_init");
        sim->x[cft_node(12, 0, 1)] += sqrt(1.56e307);
        check_max_rule(t, sim, "corner, bottom slip", &acc, &fmax2);
        CFT_CHECK(t, fmax2 > 1.4e308 && acc < DBL_MAX && acc + fmax2 / 9.0 == HUGE_VAL, "corner, "
                  "bottom slip: not the state meant (sum %.17g, max %.17g)", acc, fmax2);
        cft_sim_close(&sb);
        sim = cft_sim_open(&sb, &s);
        CFT_REQUIRE(t, sim && sim->slip_bottom, "cf_init");
        sim->y[cft_node(12, 3, 2)] += d;
        sim->x[cft_node(12, 6, 3)] += d;
        check_max_rule(t, sim, "sum overflows, bottom slip", &acc, &fmax2);
        CFT_CHECK(t, fmax2 > 1e308 && fmax2 <= DBL_MAX && acc == HUGE_VAL, "sum overflows, "
                  "bottom slip: not the state meant (sum %.17g, max %.17g)", acc, fmax2);
        cft_sim_close(&sb);
    }
    sim = displaced(&sb, 12, 4, HUGE_VAL, 5, 2, 0.0, 0.0, 5, 2, 0.0, 0.0);
    CFT_REQUIRE(t, sim, "cf_init");
    sim->x[cft_node(12, 5, 2)] = NAN;
    check_max_rule(t, sim, "NaN", &acc, &fmax2);
    CFT_CHECK(t, acc != acc && fmax2 <= lim2, "NaN: not the state meant (sum %.17g, max %.17g)",
              acc, fmax2);
    cft_sim_close(&sb);
}

/* The same with slip on the substrate (gate, vth = 1, slip_ky = 1): row 0 is summed last. A
 * substrate node moved by D in y feels -2 D (its adhesion spring, -D, and the hold -slip_ky y),
 * f2 = 4 D^2, and the node above it D^2; moved by D in x, it feels -D (> vth: it slides), and
 * the node above it +D, f2 = D^2 each. Its substrate neighbours feel nothing (no substrate
 * springs).
 *  - the two end nodes of row 0 moved by D in y, D^2 = 2.5e307: rows 1..H sum to 5e307, row 0
 *    adds 2 x 1e308: +inf, from row 0 alone;
 *  - nodes 2 and 8 of row 0 moved by D in x, D^2 = 7e307: rows 1..H sum to 1.4e308, row 0 adds
 *    2 x 7e307: +inf, from row 0's x components;
 *  - node (0, 1) moved by D in x, D^2 = 1e307: it feels -3 D (no left spring), f2 = 9e307,
 *    and three neighbours D each (one of them substrate node 0, which slides): the sum, 1.2e308,
 *    is finite and the answer the max, 9 D^2 (counting node (0, 1) twice would overflow). */
static void test_max_force_scalar_rule_slip(cft *t)
{
    const double dy = sqrt(2.5e307), dx = sqrt(7e307), d1 = sqrt(1e307);
    cft_sim sb;
    cf_sim *sim;
    double acc, fmax2;
    sim = displaced(&sb, 12, 2, 1.0, 0, 0, 0.0, dy, 11, 0, 0.0, dy);
    CFT_REQUIRE(t, sim && sim->slip, "cf_init");
    check_max_rule(t, sim, "slip, y", &acc, &fmax2);
    CFT_CHECK(t, fmax2 <= DBL_MAX && acc == HUGE_VAL, "slip, y: not the state meant (sum %.17g, "
              "max %.17g)", acc, fmax2);
    cft_sim_close(&sb);
    sim = displaced(&sb, 12, 2, 1.0, 2, 0, dx, 0.0, 8, 0, dx, 0.0);
    CFT_REQUIRE(t, sim, "cf_init");
    check_max_rule(t, sim, "slip, x", &acc, &fmax2);
    CFT_CHECK(t, fmax2 <= DBL_MAX && acc == HUGE_VAL, "slip, x: not the state meant (sum %.17g, "
              "max %.17g)", acc, fmax2);
    cft_sim_close(&sb);
    sim = displaced(&sb, 12, 2, 1.0, 0, 1, d1, 0.0, 0, 1, 0.0, 0.0);
    CFT_REQUIRE(t, sim, "cf_init");
    check_max_rule(t, sim, "slip, corner", &acc, &fmax2);
    CFT_CHECK(t, fmax2 > 8e307 && acc < DBL_MAX && acc + fmax2 == HUGE_VAL, "slip, corner: not "
              "the state meant (sum %.17g, max %.17g)", acc, fmax2);
    cft_sim_close(&sb);
}

/* Stiffnesses of the adhesion springs of nodes (0, 1) .. (34, 1) for test_max_force_near_overflow
 * (found by a search in exact IEEE arithmetic; every natural length 0). */
static const double chain_k[35] = {
    0x1.fffffffffffffp+25, 0x1.6a09e667f3bcdp+52, 0x1.6a09e667f3bcbp+52, 0x1.6a09e667f3bcdp+79,
    0x1.6a09e667f3bcbp+79, 0x1.6a09e667f3bcdp+106, 0x1.6a09e667f3bcbp+106, 0x1.6a09e667f3bcdp+133,
    0x1.6a09e667f3bcbp+133, 0x1.6a09e667f3bcdp+160, 0x1.6a09e667f3bcbp+160, 0x1.6a09e667f3bcdp+187,
    0x1.6a09e667f3bcbp+187, 0x1.6a09e667f3bcdp+214, 0x1.6a09e667f3bcbp+214, 0x1.6a09e667f3bcdp+241,
    0x1.6a09e667f3bcbp+241, 0x1.6a09e667f3bcdp+268, 0x1.6a09e667f3bcbp+268, 0x1.6a09e667f3bcdp+295,
    0x1.6a09e667f3bcbp+295, 0x1.6a09e667f3bcdp+322, 0x1.6a09e667f3bcbp+322, 0x1.6a09e667f3bcdp+349,
    0x1.6a09e667f3bcbp+349, 0x1.6a09e667f3bcdp+376, 0x1.6a09e667f3bcbp+376, 0x1.6a09e667f3bcdp+403,
    0x1.6a09e667f3bcbp+403, 0x1.6a09e667f3bcdp+430, 0x1.6a09e667f3bcbp+430, 0x1.6a09e667f3bcdp+457,
    0x1.6a09e667f3bcbp+457, 0x1.6a09e667f3bcdp+484, 0x1.6a09e667f3bcbp+484,
};

/* The sum of f2 in fmax_of's recomputing path (and bottom_slip's) starts at 0: a state whose
 * sum rounds to DBL_MAX, finite, but would overflow from any start that is not lost in the first
 * rounding. On L = 40, H = 1, adhesion spring i (i < 35) has natural length 0 and stiffness
 * chain_k[i] = g, so node (i, 1) feels (0, -g) and f2 = fl(g^2); the others have no force. The
 * f2, in node order: 2^52 - 1; then for u' = 2^53, 2^107, ..., 2^917 (17 levels, times 2^54
 * each) m u' and (2^53 - 1 - m) u', m = 2^52 + 1. A partial sum u'/2 - u (2^52 - 1 with u = 1
 * at first, then (2^53 - 1) u) plus m u' is just under a midpoint: it rounds down to m u', and
 * the next term brings it to (2^53 - 1) u' exactly; started at 1, the first partial sum is
 * 2^52, and every later one lands on the midpoint, rounds up to the even (m + 1) u', then is
 * 2^53 u'. After the last level the sum is 2^970 - 2^917 (from 1: 2^970). Node
 * (35, 1) then hangs 3 right of and 4 above its substrate node (len 5 exactly), pulled with
 * f2 = DBL_MAX: the sum is DBL_MAX + 2^970 - 2^917, which rounds to DBL_MAX (from 1: exactly
 * the midpoint DBL_MAX + 2^970, which rounds to even, +inf). The answer: the max, DBL_MAX,
 * CF_ERR_DIVERGED; the same with slip on the bottom row (gate, vth 1: no row-1 fx is in
 * (0, 1]). */
static void test_max_force_near_overflow(cft *t)
{
    int site;
    for (site = 0; site < 2; site++) {
        cf_scene s;
        cft_sim sb;
        cf_sim *sim;
        double acc, fmax2;
        int i;
        cft_film_scene(&s, 40, 1);
        s.criterion = CF_CRIT_FORCE;
        if (site) {
            s.vth = 1.0;
            s.slip_site = CF_SLIP_BOTTOM;
        }
        sim = cft_sim_open(&sb, &s);
        CFT_REQUIRE(t, sim && sim->slip_bottom == site && !sim->slip, "cf_init");
        for (i = 0; i < 36; i++) {
            const int a = cft_v_index(40, 1, i, 0);
            sim->l0[a] = 0.0;
            sim->k[a] = i < 35 ? chain_k[i] : 0x1.9999999999999p+509; /* f2 = DBL_MAX */
        }
        sim->x[35] = 32.0;
        sim->y[35] = -3.0;
        check_max_rule(t, sim, site ? "bottom slip" : "no slip", &acc, &fmax2);
        CFT_CHECK(t, acc == DBL_MAX && fmax2 == DBL_MAX, "%s: not the state meant (sum %.17g, "
                  "max %.17g)", site ? "bottom slip" : "no slip", acc, fmax2);
        cft_sim_close(&sb);
    }
}

/* A NaN in any one spring (its natural length: c = (k (len - NaN)) / len is NaN, and so is the
 * force on both its ends) makes the max node force squared NaN, CF_ERR_NAN (forces.h: NaN is a
 * fault, never a state to go on from), whichever lane of the chunked sums, peeled node or plain
 * loop its two end nodes fall in: every spring of a film with chunked sums (L = 16, H = 4: the
 * two ends of a vertical spring in rows 2..3 share a lane, so a lane alone holds the NaN), one
 * summed node by node (L = 12, H = 2), one on the plain path (L = 5, H = 3) and one with slip
 * on the substrate (L = 12, H = 3, the substrate nodes' forces too). The undeformed film around
 * it has no force at all, so no other lane's max is above 0. */
static void test_nan_in_any_spring(cft *t)
{
    static const int films[][3] = {{16, 4, 0}, {12, 2, 0}, {5, 3, 0}, {12, 3, 1}};
    size_t f;
    for (f = 0; f < sizeof films / sizeof films[0]; f++) {
        cft_sim sb;
        cf_sim *sim = displaced(&sb, films[f][0], films[f][1], films[f][2] ? 0.5 : HUGE_VAL, 0, 1,
                                0.0, 0.0, 0, 1, 0.0, 0.0);
        int s, missed = 0;
        CFT_REQUIRE(t, sim && sim->slip == films[f][2], "cf_init");
        CFT_CHECK(t, cfi_forces(sim) == 0.0, "L%d H%d: the undeformed film has a force",
                  sim->L, sim->H);
        for (s = 0; s < sim->springs; s++) {
            double f2;
            sim->l0[s] = NAN;
            f2 = cfi_forces(sim);
            if (cfi_check_force(f2) != CF_ERR_NAN && missed++ < 5)
                cft_fail(t, __FILE__, __LINE__, "L%d H%d%s: spring %d NaN, max f^2 %.17g",
                         sim->L, sim->H, sim->slip ? " slip" : "", s, f2);
            sim->l0[s] = 1.0;
        }
        CFT_CHECK(t, missed == 0, "L%d H%d: %d springs' NaN not reported", sim->L, sim->H, missed);
        cft_sim_close(&sb);
    }
}

/* cf_init lays the undeformed lattice (docs/model.md, Geometry) into the workspace, whatever
 * the buffer held (here 0xA5 bytes): node (i, j) at (i, j), every spring intact with natural
 * length 1 and stiffness k, no crack width. Its spring and node forces are those a force
 * evaluation gives there: every spring at its natural length, c = (k (1 - 1)) / 1 = +0, so every
 * force is +0.0 and an evaluation changes no bit (a checkpoint of the fresh film carries them). */
static void test_fresh_lattice(cft *t)
{
    static const int films[][2] = {{12, 3}, {5, 2}};
    size_t f;
    for (f = 0; f < sizeof films / sizeof films[0]; f++) {
        const int L = films[f][0], H = films[f][1];
        cf_scene s;
        cf_sim *sim = NULL;
        size_t bytes = 0;
        void *mem;
        int n, bad = 0;
        cft_film_scene(&s, L, H);
        s.k = 2.5;
        CFT_REQUIRE(t, cf_workspace_bytes(&s, &bytes) == CF_OK && (mem = malloc(bytes)) != NULL,
                    "workspace");
        memset(mem, 0xA5, bytes);
        CFT_REQUIRE(t, cf_init(&s, mem, bytes, &sim) == CF_OK, "cf_init");
        for (n = 0; n < sim->nodes; n++)
            if (!cft_same_bits(sim->x[n], (double)(n % L)) || !cft_same_bits(sim->y[n], (double)(n / L)) ||
                !cft_same_bits(sim->fx[n], 0.0) || !cft_same_bits(sim->fy[n], 0.0))
                if (bad++ < 3)
                    cft_fail(t, __FILE__, __LINE__, "L%d H%d node %d: at (%g, %g), force (%g, %g)",
                             L, H, n, sim->x[n], sim->y[n], sim->fx[n], sim->fy[n]);
        for (n = 0; n < sim->springs; n++)
            if (!cft_same_bits(sim->sfx[n], 0.0) || !cft_same_bits(sim->sfy[n], 0.0) ||
                sim->l0[n] != 1.0 || sim->k[n] != 2.5 || sim->broken[n] != 0)
                if (bad++ < 6)
                    cft_fail(t, __FILE__, __LINE__, "L%d H%d spring %d: force (%g, %g), natural "
                             "length %g, k %g, broken %d", L, H, n, sim->sfx[n], sim->sfy[n],
                             sim->l0[n], sim->k[n], sim->broken[n]);
        for (n = 0; n < L; n++)
            if (!cft_same_bits(sim->widths[n], 0.0) && bad++ < 9)
                cft_fail(t, __FILE__, __LINE__, "L%d H%d: crack width %d is %g", L, H, n,
                         sim->widths[n]);
        CFT_CHECK(t, cft_same_bits(cfi_forces(sim), 0.0), "L%d H%d: the fresh lattice has a force",
                  L, H);
        for (n = 0; n < sim->springs; n++)
            if ((!cft_same_bits(sim->sfx[n], 0.0) || !cft_same_bits(sim->sfy[n], 0.0)) && bad++ < 12)
                cft_fail(t, __FILE__, __LINE__, "L%d H%d spring %d: evaluated force (%g, %g)", L, H,
                         n, sim->sfx[n], sim->sfy[n]);
        CFT_CHECK(t, bad == 0, "L%d H%d: %d values of the fresh lattice wrong", L, H, bad);
        free(mem);
    }
}

static uint64_t round16(uint64_t n) { return (n + 15u) & ~(uint64_t)15u; }

/* The workspace the kernel's arrays live in, as docs/porting.md lays it out: struct cf_sim,
 * then per node 4 doubles (x, y, fx, fy), per spring 4 doubles (sfx, sfy, l0, k), a break event
 * and a byte, L doubles of crack widths, 3 ints per dual-lattice vertex ((L + 1)(H + 1): parent,
 * then 2 of scratch), the solver's scratch node arrays, each array on a 16-byte boundary, plus
 * 16 bytes of slack to align any base. Springs: H (L - 1) horizontal and H L vertical
 * (docs/model.md, Geometry). cf_workspace_bytes is that sum, and each array starts where the
 * sum before it ends. On LP64, struct cf_sim is 536 bytes and L = 20, H = 8 with solver paper
 * needs 26,560 bytes (docs/porting.md): 544 + 4 x 1440 + 4 x 2496 + 7488 + 160 + 768 + 1520 +
 * 320 + 16. The films give every rounding a remainder: L = 9, H = 1 has 17 springs, so its
 * byte array of broken flags is 1 past a multiple of 16. */
static void test_workspace_layout(cft *t)
{
    static const int films[][3] = {{20, 8, CF_SOLVER_PAPER}, {2, 1, CF_SOLVER_PAPER},
                                   {5, 1, CF_SOLVER_FIRE}, {12, 3, CF_SOLVER_CG},
                                   {37, 5, CF_SOLVER_FLOW2}, {9, 4, CF_SOLVER_NEWTON},
                                   {9, 1, CF_SOLVER_FIRE}};
    size_t f;
    for (f = 0; f < sizeof films / sizeof films[0]; f++) {
        const int L = films[f][0], H = films[f][1];
        const uint64_t nodes = (uint64_t)(H + 1) * L, springs = (uint64_t)H * (L - 1) + (uint64_t)H * L;
        const uint64_t duals = (uint64_t)(L + 1) * (H + 1), node8 = round16(8 * nodes);
        const uint64_t spring8 = round16(8 * springs);
        uint64_t at = round16(sizeof(struct cf_sim)), want;
        cf_scene s;
        cft_sim sb;
        cf_sim *sim;
        size_t bytes = 0;
        const unsigned char *base;
        cft_film_scene(&s, L, H);
        s.solver = (cf_solver)films[f][2];
        s.criterion = CF_CRIT_FORCE;
        CFT_REQUIRE(t, cf_workspace_bytes(&s, &bytes) == CF_OK, "L%d H%d: cf_workspace_bytes", L, H);
        sim = cft_sim_open(&sb, &s);
        CFT_REQUIRE(t, sim, "L%d H%d: cf_init", L, H);
        base = (const unsigned char *)sim;
#define AT(p, size, name)                                                                          \
    do {                                                                                           \
        CFT_CHECK(t, (uint64_t)((const unsigned char *)(p) - base) == at, "L%d H%d: %s at %lld, "   \
                  "the layout says %llu", L, H, name, (long long)((const unsigned char *)(p) - base), \
                  (unsigned long long)at);                                                         \
        at += (size);                                                                              \
    } while (0)
        AT(sim->x, node8, "x");
        AT(sim->y, node8, "y");
        AT(sim->fx, node8, "fx");
        AT(sim->fy, node8, "fy");
        AT(sim->sfx, spring8, "sfx");
        AT(sim->sfy, spring8, "sfy");
        AT(sim->l0, spring8, "l0");
        AT(sim->k, spring8, "k");
        AT(sim->history, round16(sizeof(cf_break_event) * springs), "history");
        AT(sim->widths, round16(8 * (uint64_t)L), "widths");
        AT(sim->parent, round16(4 * duals), "parent");
        AT(sim->scratch, round16(8 * duals), "scratch");
        AT(sim->broken, round16(springs), "broken");
        AT(sim->solver_scratch, (uint64_t)cfi_solver_scratch_arrays(&s) * node8, "solver scratch");
#undef AT
        want = at + 16;
        CFT_CHECK(t, (uint64_t)bytes == want, "L%d H%d solver %d: cf_workspace_bytes %llu, the "
                  "layout %llu", L, H, films[f][2], (unsigned long long)bytes,
                  (unsigned long long)want);
        CFT_CHECK(t, sim->solver_stride == (int)(node8 / 8), "L%d H%d: solver stride %d", L, H,
                  sim->solver_stride);
        if (f == 0 && sizeof(struct cf_sim) == 536)
            CFT_CHECK(t, bytes == 26560, "L20 H8 on LP64: %llu bytes, docs/porting.md says 26,560",
                      (unsigned long long)bytes);
        cft_sim_close(&sb);
    }
}

/* The same with springs in the substrate row (substrate_k > 0, docs/model.md, Slip): every
 * node of a perturbed film, the substrate too, bit for bit against the hand computation, the two
 * end nodes (one substrate spring each) among them; substrate_k 0.5, 1 and 2 (dt 0.2 keeps
 * dt^2 (2 + slip_ky + 4 substrate_k) below 2). And films (with and without substrate springs)
 * whose vth is exactly |Fx| of the middle substrate node, which must then be pinned (the bound
 * is <=). */
static void test_substrate_spring_forces(cft *t)
{
    static const int widths[] = {2, 3, 9, 10, 11, 17};
    size_t w;
    int gp = 0, gm = 0, cp = 0, cm = 0;
    for (w = 0; w < sizeof widths / sizeof widths[0]; w++) {
        check_slip(t, widths[w], 2, CF_SLIP_GATE, 0.01, 1.0, 0.5, &gp, &gm);
        check_slip(t, widths[w], 3, CF_SLIP_COULOMB, 0.01, 2.0, 2.0, &cp, &cm);
        check_slip(t, widths[w], 2, CF_SLIP_GATE, NAN, 1.0, 0.0, &gp, &gm);
        check_slip(t, widths[w], 3, CF_SLIP_COULOMB, NAN, 2.0, 1.0, &cp, &cm);
    }
    CFT_CHECK(t, gp > 0 && gm > 0 && cp > 0 && cm > 0, "the data does not exercise both "
              "branches: gate %d pinned, %d moving; coulomb %d pinned, %d moving", gp, gm, cp, cm);
}

/* Slip on the sample's bottom row (slip_site = bottom, docs/model.md, Slip): the substrate is
 * fixed, a row-1 node keeps its force in y and is pinned in x while |Fx| <= vth, else feels Fx
 * (gate) or Fx - sign(Fx) vth (Coulomb). On a perturbed film, every node's force bit for bit
 * against the hand computation, and the max f^2 the scalar rule's. vth is set to |Fx| of one
 * row-1 node exactly, which must then be pinned (the bound is <=), so the data has nodes on
 * both sides of it and one on it. */
static void check_bottom_slip(cft *t, int L, int H, cf_slip_rule rule, int *pinned, int *moving)
{
    cf_scene sc;
    cft_sim w;
    cf_sim *sim;
    double *fx, *fy, acc, fmax2, want, got, vth;
    int n, bad = 0;
    cft_film_scene(&sc, L, H);
    sc.vth = 0.01;
    sc.slip_site = CF_SLIP_BOTTOM;
    sc.slip_rule = rule;
    sc.criterion = CF_CRIT_FORCE;
    sim = cft_sim_open(&w, &sc);
    CFT_REQUIRE(t, sim && sim->slip_bottom && !sim->slip, "cf_init");
    perturb(sim, 6000 + (uint64_t)(L * H), 0.1, 0.85, 1.0);
    fx = malloc((size_t)sim->nodes * sizeof *fx);
    fy = malloc((size_t)sim->nodes * sizeof *fy);
    CFT_REQUIRE(t, fx && fy, "malloc");
    hand_forces(sim, sim->x, sim->y, spring_force, fx, fy);
    vth = sim->sc.vth = fabs(fx[L + L / 2]);
    for (n = L; n < 2 * L; n++) {
        if (fabs(fx[n]) <= vth) { fx[n] = 0.0; ++*pinned; }
        else {
            ++*moving;
            if (rule == CF_SLIP_COULOMB) fx[n] = fx[n] > 0.0 ? fx[n] - vth : fx[n] + vth;
        }
    }
    want = scalar_max_rule(sim, fx, fy, &acc, &fmax2);
    got = cfi_forces(sim);
    for (n = L; n < sim->nodes; n++)
        if ((!cft_same_bits(sim->fx[n], fx[n]) || !cft_same_bits(sim->fy[n], fy[n])) && bad++ < 5)
            cft_fail(t, __FILE__, __LINE__, "bottom slip %s L%d H%d: node %d force (%.17g, %.17g), "
                     "by hand (%.17g, %.17g)", rule == CF_SLIP_COULOMB ? "coulomb" : "gate", L, H,
                     n, sim->fx[n], sim->fy[n], fx[n], fy[n]);
    CFT_CHECK(t, cft_same_bits(got, want), "bottom slip L%d H%d: max f^2 %.17g, by hand %.17g", L,
              H, got, want);
    CFT_CHECK(t, sim->fx[L + L / 2] == 0.0, "bottom slip L%d H%d: the node at |Fx| = vth moves",
              L, H);
    free(fx);
    free(fy);
    cft_sim_close(&w);
}

static void test_bottom_slip_forces(cft *t)
{
    static const int widths[] = {2, 3, 9, 10, 11, 17, 20};
    size_t w;
    int gp = 0, gm = 0, cp = 0, cm = 0;
    for (w = 0; w < sizeof widths / sizeof widths[0]; w++) {
        check_bottom_slip(t, widths[w], 2, CF_SLIP_GATE, &gp, &gm);
        check_bottom_slip(t, widths[w], 3, CF_SLIP_COULOMB, &cp, &cm);
    }
    CFT_CHECK(t, gp > 7 && gm > 0 && cp > 7 && cm > 0, "the data does not exercise both "
              "branches: gate %d pinned, %d moving; coulomb %d pinned, %d moving", gp, gm, cp, cm);
}

/* F = -grad E by central differences: E(x + h e) - E(x - h e) over 2h, h = 1e-5. Truncation
 * error ~ h^2 E''' ~ 1e-10 and rounding ~ eps E / h ~ 1e-11 for these lattices, so 1e-8 is a
 * safe bound; a wrong sign, a missing spring or a factor 2 shows as ~1e-2 or more. */
static void test_force_is_minus_gradient(cft *t)
{
    cft_sim sb;
    cf_sim *sim = make_sim(&sb, 5, 3, 0.005);
    const double h = 1e-5;
    double worst = 0.0, fscale = 0.0;
    int n, s, c;
    uint64_t seed = 5;
    CFT_REQUIRE(t, sim, "cf_init");
    perturb(sim, 99, 0.15, 0.6, 1.05);
    for (s = 0; s < sim->springs; s++)
        if (cft_lcg_uniform(&seed) < 0.1) { sim->k[s] = 0.0; sim->broken[s] = 1; }
    cfi_forces(sim);
    for (n = sim->L; n < sim->nodes; n++) {
        for (c = 0; c < 2; c++) {
            double *q = c == 0 ? sim->x : sim->y;
            const double q0 = q[n], f = c == 0 ? sim->fx[n] : sim->fy[n];
            double ep, em, g;
            q[n] = q0 + h;
            ep = cft_energy(sim);
            q[n] = q0 - h;
            em = cft_energy(sim);
            q[n] = q0;
            g = (ep - em) / (2.0 * h);
            worst = fmax(worst, fabs(f + g));
            fscale = fmax(fscale, fabs(f));
            CFT_CHECK(t, fabs(f + g) < 1e-8, "node %d %c: force %.12g, -dE/dq %.12g", n,
                      c == 0 ? 'x' : 'y', f, -g);
        }
    }
    CFT_CHECK(t, fscale > 0.05, "forces too small to test (%g)", fscale);
    if (t->verbose) printf("    max |F + grad E| = %.3g (max |F| %.3g)\n", worst, fscale);
    cft_sim_close(&sb);
}

/* Energy descent: the update is gradient descent with step dt^2, and every spring's Hessian
 * block is at most k = 1 in the stretch direction, so the Hessian of E is at most 8 (4 springs
 * per node, 2 ends per spring): for dt^2 < 2/8, E never increases, from any state. Run `count`
 * single updates (cfi_relax, cap 1) and return the number of updates where E increased beyond
 * rounding. */
static int energy_increases(cft *t, double dt, int count, double *e_first, double *e_last)
{
    cft_sim sb;
    cf_sim *sim = make_sim(&sb, 6, 4, 0.005);
    double e, prev;
    int u, up = 0;
    if (!sim) { cft_fail(t, __FILE__, __LINE__, "cf_init"); return -1; }
    sim->sc.dt = dt; /* the control's dt is one cf_scene_validate refuses */
    perturb(sim, 31337, 0.15, 0.7, 1.0);
    sim->sc.ftol = 1e-300;
    sim->sc.max_updates = 1;
    prev = *e_first = cft_energy(sim);
    for (u = 0; u < count; u++) {
        const cf_status st = cfi_relax(sim);
        if (st != CF_ERR_UPDATE_LIMIT) { up += count; break; } /* diverged: counts as increase */
        e = cft_energy(sim);
        /* rounding of E: each term (len - l)^2 / 2 carries an error of about
         * 2 eps len |len - l|, which near a minimum is large relative to E itself; the sum
         * over springs of |len - l| is at most sqrt(2 E springs) */
        if (e > prev + 1e-14 * prev + 8.0 * 2.2e-16 * sqrt(2.0 * prev * sim->springs)) up++;
        prev = e;
    }
    *e_last = prev;
    cft_sim_close(&sb);
    return up;
}

static void test_energy_descent(cft *t)
{
    static const double dts[] = {0.005, 0.1, 0.3, 0.49}; /* dt^2 up to 0.2401 < 0.25 */
    size_t i;
    for (i = 0; i < sizeof dts / sizeof dts[0]; i++) {
        double e0 = 0.0, e1 = 0.0; /* set by energy_increases (gcc -O3 cannot see it) */
        const int up = energy_increases(t, dts[i], 1500, &e0, &e1);
        CFT_CHECK(t, up == 0, "dt = %g: energy increased in %d of 1500 updates", dts[i], up);
        CFT_CHECK(t, e1 < e0, "dt = %g: energy did not decrease (%.6g -> %.6g)", dts[i], e0, e1);
        if (t->verbose) printf("    dt %g: E %.6g -> %.6g after 1500 updates\n", dts[i], e0, e1);
    }
    /* control: above the limit of this lattice (its largest Hessian eigenvalue is about 3.7,
     * so dt^2 = 0.64 > 2/3.7) the same check must see the energy go up */
    {
        double e0 = 0.0, e1 = 0.0; /* set by energy_increases (gcc -O3 cannot see it) */
        const int up = energy_increases(t, 0.8, 1500, &e0, &e1);
        CFT_CHECK(t, up > 0, "dt = 0.8: energy never increased: the descent check has no teeth");
        if (t->verbose) printf("    control dt 0.8: energy increased in %d updates\n", up);
    }
}

/* cf_init takes a workspace of any alignment (clayfilm.h) and puts every array on a 16-byte
 * boundary inside it (docs/porting.md: 16 bytes of slack align any base). So at each of the 16
 * byte offsets from a 16-byte boundary, with exactly cf_workspace_bytes bytes, the struct and
 * every array start on a boundary, the struct within the slack (at most 15 bytes in), and the
 * last array ends inside the workspace. Offsets other than 0 and 8 tell the shift to the next
 * boundary (16 - r) from the remainder itself (r): off 4 would land 4 bytes in, 8 past one. */
static void test_workspace_any_alignment(cft *t)
{
    cf_scene s;
    size_t need = 0;
    unsigned char *raw, *mem;
    int off;
    cft_film_scene(&s, 9, 4);
    s.solver = CF_SOLVER_CG; /* solver scratch last in the layout: its end is the workspace's */
    s.criterion = CF_CRIT_FORCE;
    CFT_REQUIRE(t, cf_workspace_bytes(&s, &need) == CF_OK, "cf_workspace_bytes");
    raw = malloc(need + 32);
    CFT_REQUIRE(t, raw != NULL, "malloc");
    mem = raw + (16 - (uintptr_t)raw % 16) % 16;
    for (off = 0; off < 16; off++) {
        unsigned char *const base = mem + off;
        cf_sim *sim = NULL;
        const unsigned char *at, *end;
        memset(base, 0xa5, need);
        CFT_REQUIRE(t, cf_init(&s, base, need, &sim) == CF_OK && sim, "offset %d: cf_init", off);
        at = (const unsigned char *)sim;
        CFT_CHECK(t, (uintptr_t)at % 16 == 0 && at >= base && at - base < 16, "offset %d: the "
                  "struct %ld bytes in, address %% 16 = %d", off, (long)(at - base),
                  (int)((uintptr_t)at % 16));
        CFT_CHECK(t, (uintptr_t)sim->x % 16 == 0 && (uintptr_t)sim->sfx % 16 == 0 &&
                  (uintptr_t)sim->broken % 16 == 0 && (uintptr_t)sim->solver_scratch % 16 == 0,
                  "offset %d: an array off a 16-byte boundary", off);
        end = (const unsigned char *)(sim->solver_scratch +
                                      (size_t)cfi_solver_scratch_arrays(&s) * sim->solver_stride);
        CFT_CHECK(t, end <= base + need, "offset %d: the last array ends %ld bytes past the "
                  "workspace", off, (long)(end - (base + need)));
    }
    free(raw);
}

/* The top row's end nodes are summed alone, never in a chunk (the chunk past column L - 2 would
 * read the first adhesion spring as the end node's right spring). On L = 17 and L = 25
 * (L - 1 a multiple of W = 8, where the chunks end exactly at column L - 2), H = 1, substrate
 * nodes 0 and L - 1 moved by +2 and -2 in x: only the two end nodes feel a force, c (-+2, -1)
 * with c = (sqrt 5 - 1) / sqrt 5, f2 = 5 c^2; a chunk that took column L - 1 would give it
 * the first adhesion spring's pull minus its own, c (-4, 0), f2 = 16 c^2, more than any node
 * has. cfi_forces' max equals the scalar rule's on forces by hand. */
static void test_top_row_end_nodes_alone(cft *t)
{
    static const int widths[] = {17, 25};
    size_t w;
    for (w = 0; w < sizeof widths / sizeof widths[0]; w++) {
        const int L = widths[w];
        cft_sim sb;
        double acc, fmax2;
        cf_sim *sim = displaced(&sb, L, 1, HUGE_VAL, 0, 0, 2.0, 0.0, L - 1, 0, -2.0, 0.0);
        CFT_REQUIRE(t, sim, "cf_init");
        check_max_rule(t, sim, L == 17 ? "L 17" : "L 25", &acc, &fmax2);
        cft_sim_close(&sb);
    }
}

/* The top row has no spring up, and its sums add u = +0.0 in its place (forces.c, row_chunk and
 * node_one): ((r - l) + 0.0) - d. That +0.0 turns a -0 of r - l into +0. A top-row spring
 * broken by hand (k = 0) and compressed (natural length 2 at length 1: c = (0 (1 - 2)) / 1 =
 * -0) gives r = -0 on node (5, H); its left spring and the one below are at rest (+0), so
 * fx = ((-0 - +0) + 0.0) - +0 = +0 exactly, on the chunked top row of L = 12 as on the plain
 * path of L = 9 (node by node). */
static void test_top_row_signed_zero(cft *t)
{
    static const int widths[] = {12, 9};
    size_t w;
    for (w = 0; w < sizeof widths / sizeof widths[0]; w++) {
        const int L = widths[w], H = 2, s = cft_h_index(L, 5, H), n = cft_node(L, 5, H);
        cft_sim sb;
        cf_sim *sim = make_sim(&sb, L, H, 0.005);
        CFT_REQUIRE(t, sim, "cf_init");
        cft_break_by_hand(sim, s);
        sim->l0[s] = 2.0;
        cfi_forces(sim);
        CFT_CHECK(t, cft_same_bits(sim->sfx[s], -0.0), "L %d: the broken compressed spring's "
                  "force %g is not -0", L, sim->sfx[s]);
        CFT_CHECK(t, cft_same_bits(sim->fx[n], 0.0), "L %d: node (5, %d) fx %g (sign bit %d), "
                  "want +0", L, H, sim->fx[n], signbit(sim->fx[n]) != 0);
        cft_sim_close(&sb);
    }
}

void suite_verlet(cft *t)
{
    cft_run(t, "verlet/forces_L2H1_by_hand", CFT_QUICK, test_forces_L2H1);
    cft_run(t, "verlet/forces_four_spring_node", CFT_QUICK, test_forces_four_springs);
    cft_run(t, "verlet/forces_random_lattices_bits", CFT_QUICK, test_forces_random);
    cft_run(t, "verlet/broken_spring_no_force", CFT_QUICK, test_broken_spring_no_force);
    cft_run(t, "verlet/top_row_signed_zero", CFT_QUICK, test_top_row_signed_zero);
    cft_run(t, "verlet/one_update_bits", CFT_QUICK, test_one_update);
    cft_run(t, "verlet/200_updates_bits", CFT_QUICK, test_many_updates);
    cft_run(t, "verlet/slip_substrate_forces_bits", CFT_QUICK, test_slip_forces);
    cft_run(t, "verlet/substrate_spring_forces_bits", CFT_QUICK, test_substrate_spring_forces);
    cft_run(t, "verlet/slip_bottom_forces_bits", CFT_QUICK, test_bottom_slip_forces);
    cft_run(t, "verlet/max_force_scalar_rule", CFT_QUICK, test_max_force_scalar_rule);
    cft_run(t, "verlet/max_force_scalar_rule_slip", CFT_QUICK, test_max_force_scalar_rule_slip);
    cft_run(t, "verlet/max_force_near_overflow", CFT_QUICK, test_max_force_near_overflow);
    cft_run(t, "verlet/top_row_end_nodes_alone", CFT_QUICK, test_top_row_end_nodes_alone);
    cft_run(t, "verlet/nan_in_any_spring", CFT_QUICK, test_nan_in_any_spring);
    cft_run(t, "verlet/fresh_lattice", CFT_QUICK, test_fresh_lattice);
    cft_run(t, "verlet/workspace_layout", CFT_QUICK, test_workspace_layout);
    cft_run(t, "verlet/workspace_any_alignment", CFT_QUICK, test_workspace_any_alignment);
    cft_run(t, "verlet/force_is_minus_gradient", CFT_QUICK, test_force_is_minus_gradient);
    cft_run(t, "verlet/energy_descent_below_limit", CFT_QUICK, test_energy_descent);
}
