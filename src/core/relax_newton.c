/* relax_newton.c - solver newton: a shifted, projected-Hessian Newton method with a banded
 * Cholesky solve, for criterion force only (no slip: the substrate is fixed). Why it is built
 * so, and what it costs: docs/performance.md, "Criterion force: projected-Hessian Newton".
 *
 * Step. With F the net force (= -grad E) at x and K the Hessian of the spring energy, each
 * iteration solves (K+ + mu I) s = F and moves x <- x + t s (t <= 1). K+ is K with every
 * spring's block made positive semi-definite: a spring with d = x_b - x_a, len = |d|, u = d/len
 * has the block k [u u^T + (1 - l0/len)(I - u u^T)] on (a, a) and (b, b), minus it on (a, b),
 * and its transverse factor 1 - l0/len, negative when the spring is compressed, is clipped to 0.
 * K+ is a sum of semi-definite terms, so K+ + mu I is positive definite for every mu > 0 (zero
 * modes, a piece cut off by cracks or the floppy shear of the lattice, get mu; broken springs
 * have k = 0 and add nothing).
 * Why it stays in the gradient flow's basin: (K + mu I) s = F is one linearised backward-Euler
 * step of the paper's flow x' = F(x) with time step 1/mu. Every relaxation starts with the short
 * step MU_START; mu falls only while the energy model predicts the step well (Levenberg-
 * Marquardt with Nielsen's update: K. Madsen, H. B. Nielsen, O. Tingleff, "Methods for
 * non-linear least squares problems", 2004, eq. 2.21), and never below MU_MIN, which keeps a
 * whole run on the paper's path along the floppy directions after a break (the price: the
 * softest modes converge linearly):
 *   predicted decrease  pred = t F.s - t^2/2 s.K+.s,  s.K+.s = F.s - mu s.s,
 *   actual decrease     act = E(x) - E(x + t s),  rho = act / pred,
 *   rho > 0: accept, mu <- mu max(1/3, 1 - (2 rho - 1)^3), nu = 2 (mu >= MU_MIN);
 *   else:    reject (back to x), mu <- mu nu, nu <- 2 nu.
 * Where pred is below the rounding of the energy sum (NOISE E), act is noise: the step is
 * accepted when it lowers the sum of squared node forces instead. No node moves by more than
 * DMAX in one step (t < 1 scales it down, as CG's line search): a long step across the floppy
 * film could reach another equilibrium. A factorization that meets a pivot below mu/2 (in
 * exact arithmetic each is at least mu: only rounding, or a Hessian that is not what it should
 * be, gets there) is retried with mu * MU_RAISE; beyond MU_MAX, or when rejected steps raise mu
 * beyond it (ftol below what rounding lets the forces reach), the relaxation stops with
 * CF_ERR_DIVERGED rather than spend every evaluation up to max_updates.
 *
 * Band. The unknowns are the positions of rows 1..H, node-major (x_n, y_n), the nodes column by
 * column when H <= L (node (i, j) at i H + j - 1: neighbours 1 or H apart) and row by row
 * otherwise ((j - 1) L + i): the half-bandwidth is bw = 2 min(L, H) + 1. The lower band is
 * stored by rows, row r holding columns r - bw .. r: n (bw + 1) doubles for n = 2 H L unknowns.
 * Cholesky by rows (Banachiewicz), n bw^2 / 2 multiply-adds, in a fixed order.
 * Scratch: arrays 0-1 the right-hand side and step (n doubles), 2-3 the positions before a
 * trial step, 4.. the band.
 *
 * Stops at the first force evaluation with fmax < ftol, whether its step is then accepted or
 * not. `updates` counts force evaluations after the first, a rejected step's (and the one that
 * restores the forces at the point it returns to) included. */
#include "forces.h"

#include <math.h>

#define MU_START 1.0 /* first step: backward Euler over one time unit of the flow */
#define MU_MIN 1e-2  /* floor of the shift: pseudo-time steps of at most 1/MU_MIN */
#define MU_MAX 1e12  /* a Hessian no shift below this factors: give up */
#define MU_RAISE 10.0 /* after a failed factorization */
#define DMAX 0.1     /* max node displacement per step, lattice spacings */
#define NOISE 1e-13  /* relative rounding of the energy sum (hundreds of ulps) */

/* The linear system: band of K+ + mu I and how nodes map to unknowns. */
typedef struct newton_band {
    double *a;     /* n rows of bw + 1: (r, c), r - bw <= c <= r, at r (bw + 1) + c - r + bw */
    int n, bw;     /* unknowns 2 H L, half-bandwidth 2 min(L, H) + 1 */
    int L, H, by_column;
} newton_band;

static int min_int(int a, int b) { return a < b ? a : b; }

static int half_bandwidth(int L, int H) { return 2 * min_int(L, H) + 1; }

/* Scratch node arrays solver newton needs (relax.c's table): right-hand side (2 arrays of
 * (H + 1) L doubles hold the 2 H L unknowns), saved positions (2), and the band. */
int cfi_newton_scratch_arrays(int L, int H)
{
    const uint64_t nodes = (uint64_t)(H + 1) * (uint64_t)L;
    const uint64_t band = 2 * (uint64_t)H * (uint64_t)L * (uint64_t)(half_bandwidth(L, H) + 1);
    return 4 + (int)((band + nodes - 1) / nodes);
}

/* First unknown (x; y is the next) of node n of rows 1..H. */
static int unknown_of(const newton_band *b, int n)
{
    if (!b->by_column) return 2 * (n - b->L);
    return 2 * ((n % b->L) * b->H + n / b->L - 1);
}

static double *entry(const newton_band *b, int r, int c)
{
    return b->a + (size_t)r * (size_t)(b->bw + 1) + (size_t)(c - r + b->bw);
}

/* The projected block k [u u^T + max(0, 1 - l0/len)(I - u u^T)] of spring a-b, added on (a, a)
 * and (b, b) and subtracted on (a, b); a < 0 is a substrate node (fixed: no unknowns). */
static void add_spring(newton_band *b, int a, int bn, double k, double l0, double dx, double dy)
{
    const double len = SQRT(dx * dx + dy * dy), ux = dx / len, uy = dy / len;
    const double tr = 1.0 - l0 / len, t = tr > 0.0 ? tr : 0.0; /* the projection */
    const double kxx = k * (t + (1.0 - t) * ux * ux), kyy = k * (t + (1.0 - t) * uy * uy);
    const double kxy = k * ((1.0 - t) * ux * uy);
    const int q = unknown_of(b, bn);
    *entry(b, q, q) += kxx;
    *entry(b, q + 1, q) += kxy;
    *entry(b, q + 1, q + 1) += kyy;
    if (a >= 0) {
        const int p = unknown_of(b, a), r = p > q ? p : q, c = p > q ? q : p;
        *entry(b, p, p) += kxx;
        *entry(b, p + 1, p) += kxy;
        *entry(b, p + 1, p + 1) += kyy;
        *entry(b, r, c) -= kxx; /* (x, x), (y, x), (x, y), (y, y) of the off-diagonal block */
        *entry(b, r + 1, c) -= kxy;
        *entry(b, r, c + 1) -= kxy;
        *entry(b, r + 1, c + 1) -= kyy;
    }
}

/* K+ + mu I at the current positions: horizontal springs row by row, then vertical ones (the
 * adhesion springs first), canonical order. */
static void assemble(newton_band *b, const cf_sim *sim, double mu)
{
    const int L = sim->L, H = sim->H, nh = sim->n_horizontal;
    const double *x = sim->x, *y = sim->y;
    const size_t total = (size_t)b->n * (size_t)(b->bw + 1);
    size_t e;
    int i, j, r;
    for (e = 0; e < total; e++) b->a[e] = 0.0;
    for (r = 0; r < b->n; r++) *entry(b, r, r) = mu;
    for (j = 1; j <= H; j++)
        for (i = 0; i + 1 < L; i++) {
            const int s = (j - 1) * (L - 1) + i, n = j * L + i;
            if (sim->k[s] != 0.0)
                add_spring(b, n, n + 1, sim->k[s], sim->l0[s], x[n + 1] - x[n], y[n + 1] - y[n]);
        }
    for (i = 0; i < H * L; i++) {
        const int s = nh + i;
        if (sim->k[s] != 0.0)
            add_spring(b, i < L ? -1 : i, i + L, sim->k[s], sim->l0[s], x[i + L] - x[i],
                       y[i + L] - y[i]);
    }
}

/* In place: the band becomes its Cholesky factor G (K+ + mu I = G G^T). 0 when a pivot falls
 * below mu / 2 (or is NaN), 1 otherwise. */
static int factor(newton_band *b, double mu)
{
    const int n = b->n, bw = b->bw;
    int r, c, k;
    for (r = 0; r < n; r++) {
        const int c0 = r - bw > 0 ? r - bw : 0;
        for (c = c0; c <= r; c++) {
            const double *gr = entry(b, r, c0), *gc = entry(b, c, c0);
            double s = *entry(b, r, c);
            for (k = 0; k < c - c0; k++) s -= gr[k] * gc[k];
            if (c < r) {
                *entry(b, r, c) = s / *entry(b, c, c);
            } else {
                if (!(s >= 0.5 * mu)) return 0;
                *entry(b, r, r) = SQRT(s);
            }
        }
    }
    return 1;
}

/* v <- (G G^T)^-1 v: forward, then backward substitution. */
static void solve(const newton_band *b, double *v)
{
    const int n = b->n, bw = b->bw;
    int r, c;
    for (r = 0; r < n; r++) {
        const int c0 = r - bw > 0 ? r - bw : 0;
        double s = v[r];
        for (c = c0; c < r; c++) s -= *entry(b, r, c) * v[c];
        v[r] = s / *entry(b, r, r);
    }
    for (r = n - 1; r >= 0; r--) {
        const int c1 = r + bw < n - 1 ? r + bw : n - 1;
        double s = v[r];
        for (c = r + 1; c <= c1; c++) s -= *entry(b, c, r) * v[c];
        v[r] = s / *entry(b, r, r);
    }
}

/* E = sum over springs of k (len - l0)^2 / 2, canonical order. */
static double energy(const cf_sim *sim)
{
    const int L = sim->L, H = sim->H, nh = sim->n_horizontal;
    const double *x = sim->x, *y = sim->y;
    double e = 0.0;
    int i, j;
    for (j = 1; j <= H; j++)
        for (i = 0; i + 1 < L; i++) {
            const int s = (j - 1) * (L - 1) + i, n = j * L + i;
            const double dx = x[n + 1] - x[n], dy = y[n + 1] - y[n];
            const double d = SQRT(dx * dx + dy * dy) - sim->l0[s];
            e += sim->k[s] * d * d;
        }
    for (i = 0; i < H * L; i++) {
        const double dx = x[i + L] - x[i], dy = y[i + L] - y[i];
        const double d = SQRT(dx * dx + dy * dy) - sim->l0[nh + i];
        e += sim->k[nh + i] * d * d;
    }
    return 0.5 * e;
}

/* Sum of squared node forces over rows 1..H. */
static double force_sq(const cf_sim *sim)
{
    double s = 0.0;
    int n;
    for (n = sim->L; n < sim->nodes; n++) s += sim->fx[n] * sim->fx[n] + sim->fy[n] * sim->fy[n];
    return s;
}

/* The step s into v (unknown order) for the forces at the current positions; *fs = F.s,
 * *ss = s.s, *dmax2 = the largest node displacement squared. 0 if no mu <= MU_MAX factors. */
static int newton_step(newton_band *b, const cf_sim *sim, double *mu, double *v, double *fs,
                       double *ss, double *dmax2)
{
    int n;
    for (;;) {
        assemble(b, sim, *mu);
        if (factor(b, *mu)) break;
        *mu *= MU_RAISE;
        if (*mu > MU_MAX) return 0;
    }
    for (n = sim->L; n < sim->nodes; n++) {
        const int q = unknown_of(b, n);
        v[q] = sim->fx[n];
        v[q + 1] = sim->fy[n];
    }
    solve(b, v);
    *fs = *ss = *dmax2 = 0.0;
    for (n = sim->L; n < sim->nodes; n++) {
        const int q = unknown_of(b, n);
        const double d2 = v[q] * v[q] + v[q + 1] * v[q + 1];
        *fs += sim->fx[n] * v[q] + sim->fy[n] * v[q + 1];
        *ss += d2;
        *dmax2 = d2 > *dmax2 ? d2 : *dmax2;
    }
    return 1;
}

cf_status cfi_relax_newton(cf_sim *sim)
{
    const double tol = sim->sc.ftol;
    const int64_t cap = sim->sc.max_updates;
    const int first = sim->L, count = sim->nodes - first;
    double *restrict v = cfi_solver_scratch(sim, 0);
    double *restrict x0 = cfi_solver_scratch(sim, 2) + first;
    double *restrict y0 = cfi_solver_scratch(sim, 3) + first;
    double *restrict x = sim->x + first, *restrict y = sim->y + first;
    double f2, f, prev;
    double mu = MU_START, nu = 2.0;
    newton_band b;
    int64_t n = 0;
    int i;
    cf_status st = cfi_relax_begin(sim, &f2, &f);
    double e = energy(sim), ff = force_sq(sim); /* of the forces cfi_relax_begin left */
    b.a = cfi_solver_scratch(sim, 4);
    b.L = sim->L;
    b.H = sim->H;
    b.by_column = sim->H <= sim->L;
    b.bw = half_bandwidth(sim->L, sim->H);
    b.n = 2 * count;
    prev = f;
    while (st == CF_OK && !(f < tol)) {
        double fs, ss, dmax2, t = 1.0, pred, act, e_new, ff_new;
        int accept;
        if (n >= cap) { st = CF_ERR_UPDATE_LIMIT; break; }
        if (!newton_step(&b, sim, &mu, v, &fs, &ss, &dmax2)) { st = CF_ERR_DIVERGED; break; }
        if (dmax2 > DMAX * DMAX) t = DMAX / SQRT(dmax2);
        pred = t * fs - 0.5 * t * t * (fs - mu * ss);
        for (i = 0; i < count; i++) {
            const int q = unknown_of(&b, first + i);
            x0[i] = x[i];
            y0[i] = y[i];
            x[i] = x[i] + t * v[q];
            y[i] = y[i] + t * v[q + 1];
        }
        n++;
        prev = f;
        st = cfi_evaluate(sim, &f2, &f);
        cfi_trace_point(sim, n);
        if (st != CF_OK || f < tol) break;
        e_new = energy(sim);
        ff_new = force_sq(sim);
        act = e - e_new;
        accept = pred > NOISE * e ? act > 0.0 : ff_new < ff;
        if (accept) {
            const double rho = pred > NOISE * e ? act / pred : 1.0, c = 2.0 * rho - 1.0;
            const double shrink = 1.0 - c * c * c;
            mu *= shrink > 1.0 / 3.0 ? shrink : 1.0 / 3.0;
            mu = mu > MU_MIN ? mu : MU_MIN;
            nu = 2.0;
            e = e_new;
            ff = ff_new;
            continue;
        }
        /* rejected: back to the point before the step, with a larger shift */
        for (i = 0; i < count; i++) {
            x[i] = x0[i];
            y[i] = y0[i];
        }
        mu *= nu;
        nu *= 2.0;
        /* No evaluation left, or no shift gives a step that lowers the energy (also where ftol
         * is below what rounding lets the forces reach): an error at the restored point, whose
         * max force is the one before the step (fx, fy still hold the trial's). */
        if (n >= cap || mu > MU_MAX) {
            st = n >= cap ? CF_ERR_UPDATE_LIMIT : CF_ERR_DIVERGED;
            f = prev;
            break;
        }
        n++;
        prev = f;
        f2 = cfi_forces(sim); /* the forces there again: the same bits as before the step */
        f = SQRT(f2);
        cfi_trace_point(sim, n);
    }
    cfi_relax_end(sim, n, prev, f);
    return st;
}
