/* drying.c - the drying law d_n = exp(b (r^-n - 1) / ln r) and the layer front with its t_d lag
 * (docs/model.md, Drying). Computed with cf_exp/cf_log only, so every target gets the same bits. */
#include "sim.h"

/* d_n = exp(b (r^-n - 1) / ln r), evaluated as exp((b * (p - 1)) / ln r) with p = exp(-n ln r).
 * d_0 = 1 exactly. */
double cf_dry_length(double b, double r, int n)
{
    double lnr, p;
    if (n <= 0) return 1.0;
    lnr = cf_log(r);
    p = cf_exp(-(double)n * lnr);
    return cf_exp((b * (p - 1.0)) / lnr);
}

/* d_min = lim d_n = exp(-b / ln r). */
double cf_dry_min(double b, double r)
{
    return cf_exp(-b / cf_log(r));
}

/* First n with d_n - d_min < tol. d_n decreases monotonically, so a linear scan is exact;
 * it stops at 10^7 steps (which only absurd scenes reach; the step cap then ends the run). */
int cf_dry_saturation_step(double b, double r, double tol)
{
    double dmin = cf_dry_min(b, r);
    int n;
    for (n = 0; n < 10000000; n++) {
        if (cf_dry_length(b, r, n) - dmin < tol) return n;
    }
    return n;
}

/* The lowest drying layer is the last to saturate; its step is lag_step or front_step below,
 * solved for the first T >= 1 at which it reaches n_sat. */
int64_t cf_dry_saturated_timestep(const cf_scene *s)
{
    int64_t n_sat, q, td;
    if (!s || cf_scene_validate(s, 0, 0) != CF_OK) return 0;
    n_sat = cf_dry_saturation_step(s->b, s->r, s->dry_tol);
    q = s->H - (s->adhesion_dries ? 0 : 1); /* layers above the lowest one */
    td = s->td;
    if (n_sat == 0) return 1;
    if (s->dry_schedule != CF_DRY_FRONT) return n_sat + q * td;
    /* front: a sweep of C = (q + 1) td timesteps gives the lowest layer its td steps at the end
     * of the sweep, so a whole number of sweeps ends on n_sat = a td exactly */
    if (n_sat % td == 0) return (n_sat / td) * (q + 1) * td;
    return (n_sat / td) * (q + 1) * td + q * td + n_sat % td;
}

/* Drying step of layer p (1..H) at timestep T, lag schedule: the top layer is at T, each layer
 * below lags t_d timesteps; layer 0 (the adhesion springs, when they dry) lags once more. */
static int lag_step(const cf_sim *sim, int p, int T)
{
    int64_t n = (int64_t)T - (int64_t)(sim->H - p) * sim->sc.td;
    return n > 0 ? (int)n : 0;
}

/* Front schedule (docs/model.md, open choice 32): only the front layer shrinks in a
 * timestep. The front is at the top layer for timesteps 1..td, one layer lower for the next td,
 * and so on down to the lowest drying layer; then it starts again at the top. A sweep takes
 * C = (H - lowest + 1) td timesteps and gives every layer td drying steps, so after T timesteps
 * layer p (q = H - p layers below the top) is at step (T / C) td + clamp(T mod C - q td, 0, td).
 * A layer's step never decreases, and every layer reaches saturation. */
static int front_step(const cf_sim *sim, int p, int T, int lowest)
{
    const int64_t td = sim->sc.td, q = sim->H - p, cycle = (int64_t)(sim->H - lowest + 1) * td;
    int64_t in = (int64_t)T % cycle - q * td;
    in = in < 0 ? 0 : in > td ? td : in;
    return (int)(((int64_t)T / cycle) * td + in);
}

static int layer_step(const cf_sim *sim, int p, int T)
{
    const int lowest = sim->sc.adhesion_dries ? 0 : 1;
    return sim->sc.dry_schedule == CF_DRY_FRONT ? front_step(sim, p, T, lowest)
                                                : lag_step(sim, p, T);
}

int cfi_drying_apply(cf_sim *sim, int T, int *saturated)
{
    const int L = sim->L, H = sim->H;
    const int lowest = sim->sc.adhesion_dries ? 0 : 1;
    int p, i, changed = 0;
    for (p = lowest; p <= H; p++) {
        double d = cf_dry_length(sim->sc.b, sim->sc.r, layer_step(sim, p, T));
        /* layer p: horizontal springs of row p (none for p = 0), vertical springs p -> p+1 */
        if (p >= 1) {
            double *h = sim->l0 + (p - 1) * (L - 1);
            for (i = 0; i < L - 1; i++) {
                changed |= h[i] != d;
                h[i] = d;
            }
        }
        if (p < H) {
            double *v = sim->l0 + sim->n_horizontal + p * L;
            for (i = 0; i < L; i++) {
                changed |= v[i] != d;
                v[i] = d;
            }
        }
    }
    *saturated = layer_step(sim, lowest, T) >= sim->layer_step_sat;
    return changed;
}
