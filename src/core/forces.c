/* forces.c - the kernel every solver runs on: the net spring forces and the paper's update
 * x <- x + F h (docs/model.md, Relaxation), with the sliding rule of slip (docs/model.md, Slip),
 * and the toolkit the solvers share (one checked force evaluation, the start and end record of
 * a relaxation, the solver scratch). Every value is computed by the same expression, from the
 * same operands, as the plain scalar formulation (bench/relax_ref.c), so every build gives the
 * same bits:
 *   spring s on its end a from b:  c = (k (|d| - l)) / |d|,  d = x_b - x_a,  F_s = (c d_x, c d_y)
 *   node:                          F = ((right - left) + up) - down, a missing spring = +0.0
 *   move:                          x = x + F h
 *
 * Speed (docs/performance.md, "What the kernel does"): one sqrt and one division per spring are
 * the bottleneck, and a vector unit does W lanes of them in about the time of one, so:
 *  - every loop body handles exactly W lanes over restrict pointers, with no branch (a loop of
 *    known length W vectorises with no remainder, under -O2 and for SSE2 and NEON too); a lane
 *    picks between two loaded values with a mask from a table (pick, drop), since a select
 *    between loads becomes a branch around a load; a run whose length is not a multiple of W
 *    ends with a chunk moved back to overlap the one before (same inputs, same bits);
 *  - one run per kind of spring, and one for the node sums of rows 1..H-1: a chunk that crosses
 *    a row end picks its end nodes per lane (hspan_chunk, sum_chunk), and row ends are found by
 *    arithmetic, since a mispredicted branch flushes the queued sqrt and divisions;
 *  - fmax: lane l keeps the max of its f2 (NaN-blind, like the scalar `if (f2 > fmax2)`) and
 *    z[l] = sum of (f2 - f2), +0 while every f2 is finite and NaN once one is not; both are
 *    exact in any order, so they vectorise (fmax_of reproduces the scalar result).
 * Lattices narrower than NARROW nodes take a plain path: a chunk could span three rows there. */
#include "forces.h"

#include <math.h>


#define W 8       /* lanes per chunk: one AVX-512 vector, two AVX2, four SSE2 or NEON */
#if W != 8
#error "the lane mask tables are written out for W = 8"
#endif
#define NARROW 10 /* L below this takes the plain path (a chunk spans at most two rows) */

/* Lane masks, so that a chunk picks between two loaded values with bit operations: a select
 * between loaded values would be turned into a branch around the load, which only an ISA with
 * masked loads can vectorise. prefix[t] has lanes 0..t-1 set, onehot[t] lane t (none for t = W);
 * a masked-out double is +0.0, the value a missing spring contributes. */
#define ONES 0xffffffffffffffffull
static const uint64_t prefix[W + 1][W] = {
    {0, 0, 0, 0, 0, 0, 0, 0},
    {ONES, 0, 0, 0, 0, 0, 0, 0},
    {ONES, ONES, 0, 0, 0, 0, 0, 0},
    {ONES, ONES, ONES, 0, 0, 0, 0, 0},
    {ONES, ONES, ONES, ONES, 0, 0, 0, 0},
    {ONES, ONES, ONES, ONES, ONES, 0, 0, 0},
    {ONES, ONES, ONES, ONES, ONES, ONES, 0, 0},
    {ONES, ONES, ONES, ONES, ONES, ONES, ONES, 0},
    {ONES, ONES, ONES, ONES, ONES, ONES, ONES, ONES}};
static const uint64_t onehot[W + 1][W] = {
    {ONES, 0, 0, 0, 0, 0, 0, 0},
    {0, ONES, 0, 0, 0, 0, 0, 0},
    {0, 0, ONES, 0, 0, 0, 0, 0},
    {0, 0, 0, ONES, 0, 0, 0, 0},
    {0, 0, 0, 0, ONES, 0, 0, 0},
    {0, 0, 0, 0, 0, ONES, 0, 0},
    {0, 0, 0, 0, 0, 0, ONES, 0},
    {0, 0, 0, 0, 0, 0, 0, ONES},
    {0, 0, 0, 0, 0, 0, 0, 0}};

typedef union bits64 { double d; uint64_t u; } bits64; /* -ffreestanding: no memcpy builtin */

/* mask set: a, else b (exact: the bits of one of them). */
static double pick(uint64_t mask, double a, double b)
{
    bits64 x, y;
    x.d = a;
    y.d = b;
    x.u = (x.u & mask) | (y.u & ~mask);
    return x.d;
}

/* mask set: +0.0, else a. */
static double drop(uint64_t mask, double a)
{
    bits64 x;
    x.d = a;
    x.u &= ~mask;
    return x.d;
}

static int min_int(int a, int b) { return a < b ? a : b; }

/* A chunk inlined into the loop over chunks, so that the lanes of fmax stay in registers. */
#if defined(__GNUC__)
#define CHUNK static inline __attribute__((always_inline)) void
#else
#define CHUNK static void
#endif

/* The running max node force squared, W lanes; see the top of the file. */
typedef struct fmax_acc {
    double m[W]; /* max of f2 in the lane, NaN-blind */
    double z[W]; /* +0 while every f2 of the lane is finite, NaN once one is not */
    double m1, z1; /* the same for the nodes done one by one (kept apart from the lanes: a
                    * scalar store then a vector load of the same lanes would stall) */
} fmax_acc;

static void note_f2(fmax_acc *a, double f2) /* one node */
{
    a->m1 = f2 > a->m1 ? f2 : a->m1;
    a->z1 = a->z1 + (f2 - f2);
}

/* ---- springs ---------------------------------------------------------------------------- */

/* W springs whose end a is node 0..W-1 of xa, ya and whose end b is a + stride, into sfx, sfy.
 * A broken spring has k = 0 and gives c d = +-0. */
static void spring_chunk(int stride, const double *restrict xa, const double *restrict ya,
                         const double *restrict l0, const double *restrict k, double *restrict sfx,
                         double *restrict sfy)
{
    int l;
    for (l = 0; l < W; l++) {
        const double dx = xa[l + stride] - xa[l], dy = ya[l + stride] - ya[l];
        const double len = SQRT(dx * dx + dy * dy);
        const double c = (k[l] * (len - l0[l])) / len;
        sfx[l] = c * dx;
        sfy[l] = c * dy;
    }
}

/* W horizontal springs in canonical order that may run from the end of one row into the next:
 * lanes l with in_row[l] set have their end a at node l of x0, y0, the others at node l + 1
 * (past the last node of the row, which is the end a of no spring). x0[0..W+1] are all read. */
static void hspan_chunk(const uint64_t *restrict in_row, const double *restrict x0,
                        const double *restrict y0, const double *restrict l0,
                        const double *restrict k, double *restrict sfx, double *restrict sfy)
{
    int l;
    for (l = 0; l < W; l++) {
        const double p = x0[l], q = x0[l + 1], r = x0[l + 2];
        const double py = y0[l], qy = y0[l + 1], ry = y0[l + 2];
        const double dx = pick(in_row[l], q, r) - pick(in_row[l], p, q);
        const double dy = pick(in_row[l], qy, ry) - pick(in_row[l], py, qy);
        const double len = SQRT(dx * dx + dy * dy);
        const double c = (k[l] * (len - l0[l])) / len;
        sfx[l] = c * dx;
        sfy[l] = c * dy;
    }
}

/* `count` consecutive springs (end a = node 0, 1, ... of xa, ya; end b = a + stride). */
static void spring_run(int count, int stride, const double *xa, const double *ya, const double *l0,
                       const double *k, double *sfx, double *sfy)
{
    int s;
    if (count < W) {
        for (s = 0; s < count; s++) {
            const double dx = xa[s + stride] - xa[s], dy = ya[s + stride] - ya[s];
            const double len = SQRT(dx * dx + dy * dy);
            const double c = (k[s] * (len - l0[s])) / len;
            sfx[s] = c * dx;
            sfy[s] = c * dy;
        }
        return;
    }
    for (s = 0;; s += W) {
        if (s > count - W) s = count - W; /* the last chunk overlaps the one before */
        spring_chunk(stride, xa + s, ya + s, l0 + s, k + s, sfx + s, sfy + s);
        if (s == count - W) return;
    }
}

/* Every spring into sfx, sfy: the horizontal ones in one run (row by row on the plain path),
 * then the vertical ones, adhesion first, in one run. The horizontal chunk at spring
 * s0 = (j-1)(L-1) + i0, i.e. (i0, j) -> (i0 + 1, j), starts at node j L + i0; the last chunk, in
 * the top row, is an ordinary one moved back to overlap the one before. */
static void all_springs(cf_sim *sim)
{
    const int L = sim->L, H = sim->H, nh = sim->n_horizontal;
    const double *x = sim->x, *y = sim->y;
    int s0, j, i0, wrap;
    if (L < NARROW) {
        for (j = 1; j <= H; j++) {
            s0 = (j - 1) * (L - 1);
            spring_run(L - 1, 1, x + j * L, y + j * L, sim->l0 + s0, sim->k + s0, sim->sfx + s0,
                       sim->sfy + s0);
        }
    } else {
        for (s0 = 0, j = 1, i0 = 0; s0 + W < nh; s0 += W) {
            hspan_chunk(prefix[min_int(L - 1 - i0, W)], x + j * L + i0, y + j * L + i0,
                        sim->l0 + s0, sim->k + s0, sim->sfx + s0, sim->sfy + s0);
            i0 += W;
            wrap = i0 >= L - 1; /* arithmetic, not a branch */
            i0 -= wrap * (L - 1);
            j += wrap;
        }
        s0 = nh - W;
        spring_chunk(1, x + H * L + (L - 1 - W), y + H * L + (L - 1 - W), sim->l0 + s0,
                     sim->k + s0, sim->sfx + s0, sim->sfy + s0);
    }
    spring_run(H * L, L, x, y, sim->l0 + nh, sim->k + nh, sim->sfx + nh, sim->sfy + nh);
}

/* ---- node sums -------------------------------------------------------------------------- */

/* Sample node n (column i, row j), alone: the plain path and the peeled nodes. */
static void node_one(cf_sim *sim, int n, int i, int j, fmax_acc *a)
{
    const int L = sim->L, s = (j - 1) * (L - 1) + i, v = sim->n_horizontal + n;
    const double *sfx = sim->sfx, *sfy = sim->sfy;
    const double rx = i < L - 1 ? sfx[s] : 0.0, ry = i < L - 1 ? sfy[s] : 0.0;
    const double lx = i > 0 ? sfx[s - 1] : 0.0, ly = i > 0 ? sfy[s - 1] : 0.0;
    const double ux = j < sim->H ? sfx[v] : 0.0, uy = j < sim->H ? sfy[v] : 0.0;
    const double gx = ((rx - lx) + ux) - sfx[v - L];
    const double gy = ((ry - ly) + uy) - sfy[v - L];
    sim->fx[n] = gx;
    sim->fy[n] = gy;
    note_f2(a, gx * gx + gy * gy);
}

/* W consecutive nodes of rows 1..H-1 that may run from one row into the next: lanes with
 * in_row set are in the row of lane 0, the others in the next row. hx, hy point at the
 * horizontal spring to the right of lane 0; in the next row a lane's right spring is one index
 * lower (that row's springs start one node later). The lane in the last column has no right
 * spring (last_col set), the lane in column 0 no left spring (first_col set): +0.0. ux..dny:
 * the vertical springs up and down of lane 0, in node order. hx[-2..W-1] are all read. */
CHUNK sum_chunk(const uint64_t *restrict in_row, const uint64_t *restrict last_col,
                const uint64_t *restrict first_col, const double *restrict hx,
                const double *restrict hy, const double *restrict ux, const double *restrict uy,
                const double *restrict dnx, const double *restrict dny, double *restrict gx,
                double *restrict gy, double *restrict m, double *restrict z)
{
    int l;
    for (l = 0; l < W; l++) {
        const double rx = drop(last_col[l], pick(in_row[l], hx[l], hx[l - 1]));
        const double ry = drop(last_col[l], pick(in_row[l], hy[l], hy[l - 1]));
        const double lx = drop(first_col[l], pick(in_row[l], hx[l - 1], hx[l - 2]));
        const double ly = drop(first_col[l], pick(in_row[l], hy[l - 1], hy[l - 2]));
        const double sx = ((rx - lx) + ux[l]) - dnx[l];
        const double sy = ((ry - ly) + uy[l]) - dny[l];
        const double f2 = sx * sx + sy * sy;
        gx[l] = sx;
        gy[l] = sy;
        m[l] = f2 > m[l] ? f2 : m[l];
        z[l] = z[l] + (f2 - f2);
    }
}

/* sum_chunk at node n = (c0, j) of rows 1..H-1, n >= L + W, n + W <= H L. Lanes 0..L-c0-1
 * are in row j; lane L-c0-1 is in the last column if it is a lane; column 0 is lane 0 when
 * c0 = 0, else lane L-c0 if it is a lane. */
CHUNK sum_at(cf_sim *sim, int n, int c0, int j, double *m, double *z)
{
    const int L = sim->L, nh = sim->n_horizontal, s = (j - 1) * (L - 1) + c0;
    const double *vx = sim->sfx + nh, *vy = sim->sfy + nh;
    sum_chunk(prefix[min_int(L - c0, W)], onehot[min_int(L - c0, W + 1) - 1],
              onehot[c0 == 0 ? 0 : min_int(L - c0, W)], sim->sfx + s, sim->sfy + s, vx + n,
              vy + n, vx + n - L, vy + n - L, sim->fx + n, sim->fy + n, m, z);
}

/* W nodes of one row, all in columns 1..L-2: ((r - l) + u) - d, or with u = +0.0 in the top
 * row (top set), which has no spring up (ux, uy are then not read). */
static void row_chunk(int top, const double *restrict hx, const double *restrict hy,
                      const double *restrict ux, const double *restrict uy,
                      const double *restrict dnx, const double *restrict dny,
                      double *restrict gx, double *restrict gy, double *restrict m,
                      double *restrict z)
{
    int l;
    if (top) {
        for (l = 0; l < W; l++) {
            const double sx = ((hx[l] - hx[l - 1]) + 0.0) - dnx[l];
            const double sy = ((hy[l] - hy[l - 1]) + 0.0) - dny[l];
            const double f2 = sx * sx + sy * sy;
            gx[l] = sx;
            gy[l] = sy;
            m[l] = f2 > m[l] ? f2 : m[l];
            z[l] = z[l] + (f2 - f2);
        }
    } else {
        for (l = 0; l < W; l++) {
            const double sx = ((hx[l] - hx[l - 1]) + ux[l]) - dnx[l];
            const double sy = ((hy[l] - hy[l - 1]) + uy[l]) - dny[l];
            const double f2 = sx * sx + sy * sy;
            gx[l] = sx;
            gy[l] = sy;
            m[l] = f2 > m[l] ? f2 : m[l];
            z[l] = z[l] + (f2 - f2);
        }
    }
}

/* sum_at from node n = (c0, j) to the end of rows 1..H-1, the last chunk overlapping the one
 * before (none when n >= H L already). */
static void sums_from(cf_sim *sim, int n, int c0, int j, fmax_acc *a)
{
    const int L = sim->L, hl = sim->H * L;
    double m[W], z[W]; /* local, so that they can live in registers across the chunks */
    int wrap, l;
    for (l = 0; l < W; l++) m[l] = a->m[l], z[l] = a->z[l];
    for (; n < hl; n += W) {
        if (n > hl - W) { /* the last chunk overlaps the one before */
            n = hl - W;
            j = n / L;
            c0 = n - j * L;
        }
        sum_at(sim, n, c0, j, m, z);
        c0 += W;
        wrap = c0 >= L; /* arithmetic, not a branch */
        c0 -= wrap * L;
        j += wrap;
    }
    for (l = 0; l < W; l++) a->m[l] = m[l], a->z[l] = z[l];
}

/* What sums_from leaves: node (0, 1) and a row_chunk over columns 1..W of row 1 (when chunked),
 * rows 1..H-1 node by node (when not), and the top row: row_chunks over columns 1..L-2, the
 * last overlapping the one before, and its two end nodes alone. */
static void sums_edges(cf_sim *sim, int chunked, fmax_acc *a)
{
    const int L = sim->L, H = sim->H, nh = sim->n_horizontal, hl = H * L, sh = (H - 1) * (L - 1);
    const double *hx = sim->sfx, *hy = sim->sfy, *vx = sim->sfx + nh, *vy = sim->sfy + nh;
    double *fx = sim->fx, *fy = sim->fy;
    int i, j;
    if (chunked) {
        node_one(sim, L, 0, 1, a);
        row_chunk(0, hx + 1, hy + 1, vx + L + 1, vy + L + 1, vx + 1, vy + 1, fx + L + 1,
                  fy + L + 1, a->m, a->z);
    } else {
        for (j = 1; j < H; j++)
            for (i = 0; i < L; i++) node_one(sim, j * L + i, i, j, a);
    }
    for (i = 1;; i += W) {
        if (i > L - 1 - W) i = L - 1 - W; /* the last chunk overlaps the one before */
        row_chunk(1, hx + sh + i, hy + sh + i, 0, 0, vx + hl - L + i, vy + hl - L + i, fx + hl + i,
                  fy + hl + i, a->m, a->z);
        if (i == L - 1 - W) break;
    }
    node_one(sim, hl, 0, H, a);
    node_one(sim, hl + L - 1, L - 1, H, a);
}

/* The net force on every sample node, into fx, fy. Plain path: node by node. Otherwise rows
 * 1..H-1 in one run of sum_chunk from node L + W on (from there every hx[-2] read is a spring),
 * then sums_edges. Rows 1..H-1 with fewer than 2 W nodes go node by node. */
static void all_sums(cf_sim *sim, fmax_acc *a)
{
    const int L = sim->L, H = sim->H, chunked = H * L - L >= 2 * W;
    int i, j;
    if (L < NARROW) {
        for (j = 1; j <= H; j++)
            for (i = 0; i < L; i++) node_one(sim, j * L + i, i, j, a);
        return;
    }
    if (chunked) sums_from(sim, L + W, W, 1, a);
    sums_edges(sim, chunked, a);
}

/* Force on substrate node i from the substrate springs (substrate_k > 0 only), added to *gx,
 * *gy as ((right - left)), each spring c d with c = (k (|d| - 1)) / |d| as in the sample. */
static void substrate_springs(const cf_sim *sim, int i, double *gx, double *gy)
{
    const double ks = sim->sc.substrate_k * sim->sc.k, *x = sim->x, *y = sim->y;
    double rx = 0.0, ry = 0.0, lx = 0.0, ly = 0.0;
    if (i < sim->L - 1) {
        const double dx = x[i + 1] - x[i], dy = y[i + 1] - y[i], len = SQRT(dx * dx + dy * dy);
        const double c = (ks * (len - 1.0)) / len;
        rx = c * dx;
        ry = c * dy;
    }
    if (i > 0) {
        const double dx = x[i] - x[i - 1], dy = y[i] - y[i - 1], len = SQRT(dx * dx + dy * dy);
        const double c = (ks * (len - 1.0)) / len;
        lx = c * dx;
        ly = c * dy;
    }
    *gx = *gx + (rx - lx);
    *gy = *gy + (ry - ly);
}

/* Substrate nodes with slip: the adhesion spring pulls, a harmonic spring of stiffness slip_ky
 * holds y near 0, substrate springs (substrate_k > 0) join neighbours, and x moves only while
 * |Fx| exceeds vth (gate: under the full Fx; Coulomb: under Fx - sign(Fx) vth). Their effective
 * force counts towards fmax. */
static void slip_sums(cf_sim *sim, fmax_acc *a)
{
    const int L = sim->L, nh = sim->n_horizontal;
    const double vth = sim->sc.vth, ky = sim->sc.slip_ky * sim->sc.k;
    const int coulomb = sim->sc.slip_rule == CF_SLIP_COULOMB, springs = sim->sc.substrate_k > 0.0;
    int i;
    for (i = 0; i < L; i++) {
        double gx = sim->sfx[nh + i];
        double gy = sim->sfy[nh + i] - ky * sim->y[i];
        if (springs) substrate_springs(sim, i, &gx, &gy);
        if (FABS(gx) <= vth) gx = 0.0;
        else if (coulomb) gx = gx > 0.0 ? gx - vth : gx + vth;
        sim->fx[i] = gx;
        sim->fy[i] = gy;
        note_f2(a, gx * gx + gy * gy);
    }
}

/* Slip on the sample's bottom row instead of the substrate (slip_site = bottom): the substrate
 * nodes stay fixed; a row-1 node is pinned horizontally while |Fx| <= vth and slides under Fx
 * (gate) or Fx - sign(Fx) vth (Coulomb) otherwise; vertically it moves as any sample node.
 * Only this option takes this scalar path, so the chunked sums stay as they are. Returns the
 * max f2 over rows 1..H with the gated forces, or their sum when that is not finite (as
 * fmax_of: the caller reports NaN or divergence the same way). */
static double bottom_slip(cf_sim *sim)
{
    const int L = sim->L;
    const double vth = sim->sc.vth;
    const int coulomb = sim->sc.slip_rule == CF_SLIP_COULOMB;
    double fmax2 = 0.0, acc = 0.0;
    int n;
    for (n = L; n < 2 * L; n++) {
        double gx = sim->fx[n];
        if (FABS(gx) <= vth) gx = 0.0;
        else if (coulomb) gx = gx > 0.0 ? gx - vth : gx + vth;
        sim->fx[n] = gx;
    }
    for (n = L; n < sim->nodes; n++) {
        const double f2 = sim->fx[n] * sim->fx[n] + sim->fy[n] * sim->fy[n];
        fmax2 = f2 > fmax2 ? f2 : fmax2;
        acc += f2;
    }
    return acc - acc == 0.0 ? fmax2 : acc;
}

/* What the scalar formulation (bench/relax_ref.c) returns. It keeps fmax2 = max of f2 (NaN-blind)
 * and acc = sum of f2 over rows 1..H, then row 0 with slip, and returns acc when acc is NaN or
 * inf, fmax2 otherwise. Every f2 finite and fmax2 at most the divergence limit: a sum of at most
 * 4096^2 of them cannot overflow, acc is finite, the answer is fmax2. Otherwise recompute acc, in
 * that order, from fx, fy (f2 is recomputed from the same doubles) and decide as it does. */
static double fmax_of(const cf_sim *sim, const fmax_acc *a)
{
    double fmax2 = a->m1, z = a->z1;
    int l, n;
    for (l = 0; l < W; l++) {
        fmax2 = a->m[l] > fmax2 ? a->m[l] : fmax2;
        z = z + a->z[l];
    }
    if (z == 0.0 && fmax2 <= CF_FORCE_LIMIT * CF_FORCE_LIMIT) return fmax2;
    {
        const double *fx = sim->fx, *fy = sim->fy;
        double acc = 0.0;
        for (n = sim->L; n < sim->nodes; n++) acc += fx[n] * fx[n] + fy[n] * fy[n];
        if (sim->slip)
            for (n = 0; n < sim->L; n++) acc += fx[n] * fx[n] + fy[n] * fy[n];
        return acc - acc == 0.0 ? fmax2 : acc;
    }
}

/* Forces at the current positions into sfx, sfy (every spring) and fx, fy (every node that can
 * move); returns the max node force squared over those nodes, or what the scalar formulation
 * returns in its place (fmax_of). */
double cfi_forces(cf_sim *sim)
{
    fmax_acc a;
    int l;
    for (l = 0; l < W; l++) a.m[l] = a.z[l] = 0.0;
    a.m1 = a.z1 = 0.0;
    all_springs(sim);
    all_sums(sim, &a);
    if (sim->slip_bottom) return bottom_slip(sim);
    if (sim->slip) slip_sums(sim, &a);
    return fmax_of(sim, &a);
}

/* ---- the update and the solvers' toolkit ------------------------------------------------- */

/* x <- x + F h for W nodes. */
static void move_chunk(double h, double *restrict x, double *restrict y,
                       const double *restrict fx, const double *restrict fy)
{
    int l;
    for (l = 0; l < W; l++) {
        x[l] = x[l] + fx[l] * h;
        y[l] = y[l] + fy[l] * h;
    }
}

/* x <- x + F h for every node that can move: rows 1..H, and row 0 too with slip. A move is
 * not idempotent, so the chunks do not overlap: the last few nodes are moved one by one. */
void cfi_update_positions(cf_sim *sim, double h)
{
    const int first = sim->slip ? 0 : sim->L, count = sim->nodes - first;
    double *x = sim->x + first, *y = sim->y + first;
    const double *fx = sim->fx + first, *fy = sim->fy + first;
    int n;
    for (n = 0; n + W <= count; n += W) move_chunk(h, x + n, y + n, fx + n, fy + n);
    for (; n < count; n++) {
        x[n] = x[n] + fx[n] * h;
        y[n] = y[n] + fy[n] * h;
    }
}

/* The start of every solver's relaxation: cfi_evaluate, recorded as the relaxation's first. */
cf_status cfi_relax_begin(cf_sim *sim, double *f2, double *f)
{
    const cf_status st = cfi_evaluate(sim, f2, f);
    sim->last_relax.fmax_first = *f;
    return st;
}

/* The end of every solver's relaxation: its record (n updates or evaluations, the last two
 * force maxima), the run's update count and the max force it left. */
void cfi_relax_end(cf_sim *sim, int64_t n, double prev, double f)
{
    sim->last_relax.updates = n;
    sim->last_relax.fmax_prev = prev;
    sim->last_relax.fmax_last = f;
    sim->updates += n;
    sim->fmax = f;
}

/* Array a of the solver scratch (`nodes` doubles, 16-byte aligned; the solver table in relax.c
 * says how many a solver has). */
double *cfi_solver_scratch(cf_sim *sim, int a)
{
    return sim->solver_scratch + (size_t)a * (size_t)sim->solver_stride;
}
