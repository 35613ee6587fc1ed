/* lattice.c - the workspace layout, the undeformed lattice in canonical order (docs/model.md,
 * Geometry), and read access to nodes and springs. It takes the solver scratch it lays out as a
 * count (init.c asks relax.c), so it depends on no later stage. */
#include "sim.h"

#include <float.h>
#include <math.h>

/* Every array starts on a 16-byte boundary (room for vector loads of doubles). */
#define CF_ALIGN 16u

typedef struct layout {
    uint64_t sim, x, y, fx, fy, sfx, sfy, l0, k, history, widths, parent, scratch, broken, total;
    uint64_t aux, aux_stride; /* solver scratch last: none for paper and flow */
} layout;

static uint64_t round_up(uint64_t n) { return (n + (CF_ALIGN - 1)) & ~(uint64_t)(CF_ALIGN - 1); }

/* Offsets of every array from the aligned base; all sizes fit in 64 bits for L, H <= 4096. */
static void plan(int L, int H, int aux, layout *p)
{
    const uint64_t nodes = (uint64_t)(H + 1) * (uint64_t)L;
    const uint64_t springs = (uint64_t)H * (uint64_t)(L - 1) + (uint64_t)H * (uint64_t)L;
    const uint64_t nuf = (uint64_t)(L + 1) * (uint64_t)(H + 1); /* nodes or dual vertices */
    uint64_t at = 0;
#define TAKE(field, bytes) (p->field = at, at = round_up(at + (bytes)))
    TAKE(sim, sizeof(cf_sim));
    TAKE(x, nodes * sizeof(double));
    TAKE(y, nodes * sizeof(double));
    TAKE(fx, nodes * sizeof(double));
    TAKE(fy, nodes * sizeof(double));
    TAKE(sfx, springs * sizeof(double));
    TAKE(sfy, springs * sizeof(double));
    TAKE(l0, springs * sizeof(double));
    TAKE(k, springs * sizeof(double));
    TAKE(history, springs * sizeof(cf_break_event));
    TAKE(widths, (uint64_t)L * sizeof(double));
    TAKE(parent, nuf * sizeof(int));
    TAKE(scratch, 2 * nuf * sizeof(int));
    TAKE(broken, springs);
    p->aux_stride = round_up(nodes * sizeof(double));
    TAKE(aux, (uint64_t)aux * p->aux_stride);
#undef TAKE
    p->total = at + CF_ALIGN; /* slack to align an arbitrary base */
}

uint64_t cfi_lattice_bytes(int L, int H, int scratch_arrays)
{
    layout p;
    plan(L, H, scratch_arrays, &p);
    return p.total;
}

/* The struct sits at offset 0 of the aligned base (plan). */
cf_sim *cfi_lattice_build(const cf_scene *s, int scratch_arrays, void *mem)
{
    layout p;
    unsigned char *base = (unsigned char *)mem;
    cf_sim *sim;
    int n, i, j;
    plan(s->L, s->H, scratch_arrays, &p);
    base += (CF_ALIGN - (uintptr_t)base % CF_ALIGN) % CF_ALIGN;

    sim = (cf_sim *)(void *)(base + p.sim);
    sim->sc = *s;
    sim->L = s->L;
    sim->H = s->H;
    sim->nodes = (s->H + 1) * s->L;
    sim->n_horizontal = s->H * (s->L - 1);
    sim->springs = sim->n_horizontal + s->H * s->L;
    sim->slip = s->vth <= DBL_MAX && s->slip_site == CF_SLIP_SUBSTRATE;
    sim->slip_bottom = s->vth <= DBL_MAX && s->slip_site == CF_SLIP_BOTTOM;
    sim->x = (double *)(void *)(base + p.x);
    sim->y = (double *)(void *)(base + p.y);
    sim->fx = (double *)(void *)(base + p.fx);
    sim->fy = (double *)(void *)(base + p.fy);
    sim->sfx = (double *)(void *)(base + p.sfx);
    sim->sfy = (double *)(void *)(base + p.sfy);
    sim->l0 = (double *)(void *)(base + p.l0);
    sim->k = (double *)(void *)(base + p.k);
    sim->history = (cf_break_event *)(void *)(base + p.history);
    sim->widths = (double *)(void *)(base + p.widths);
    sim->parent = (int *)(void *)(base + p.parent);
    sim->scratch = (int *)(void *)(base + p.scratch);
    sim->broken = base + p.broken;
    sim->solver_scratch = (double *)(void *)(base + p.aux);
    sim->solver_stride = (int)(p.aux_stride / sizeof(double));

    for (j = 0; j <= s->H; j++) {
        for (i = 0; i < s->L; i++) {
            n = j * s->L + i;
            sim->x[n] = (double)i;
            sim->y[n] = (double)j;
            sim->fx[n] = 0.0;
            sim->fy[n] = 0.0;
        }
    }
    for (n = 0; n < sim->springs; n++) {
        sim->sfx[n] = 0.0;
        sim->sfy[n] = 0.0;
        sim->l0[n] = 1.0;
        sim->k[n] = s->k;
        sim->broken[n] = 0;
    }
    for (i = 0; i < s->L; i++) sim->widths[i] = 0.0;
    return sim;
}

void cfi_spring_nodes(const cf_sim *sim, int s, int *a, int *b)
{
    if (s < sim->n_horizontal) {
        int j = s / (sim->L - 1) + 1, i = s % (sim->L - 1);
        *a = j * sim->L + i;
        *b = *a + 1;
    } else {
        *a = s - sim->n_horizontal; /* vertical spring from node a up to a + L */
        *b = *a + sim->L;
    }
}

double cfi_spring_length(const cf_sim *sim, int s)
{
    int a, b;
    double dx, dy;
    cfi_spring_nodes(sim, s, &a, &b);
    dx = sim->x[b] - sim->x[a];
    dy = sim->y[b] - sim->y[a];
    return sqrt(dx * dx + dy * dy);
}

/* strain = (len - l) / l against the current natural length l (docs/model.md, open choice 3) */
double cfi_spring_strain(const cf_sim *sim, int s)
{
    return (cfi_spring_length(sim, s) - sim->l0[s]) / sim->l0[s];
}

cf_spring_kind cfi_spring_kind_of(const cf_sim *sim, int s)
{
    if (s < sim->n_horizontal) return CF_SPRING_HORIZONTAL;
    return s - sim->n_horizontal < sim->L ? CF_SPRING_ADHESION : CF_SPRING_VERTICAL;
}

int cf_node_count(const cf_sim *sim) { return sim ? sim->nodes : 0; }
int cf_spring_count(const cf_sim *sim) { return sim ? sim->springs : 0; }
const double *cf_positions_x(const cf_sim *sim) { return sim ? sim->x : 0; }
const double *cf_positions_y(const cf_sim *sim) { return sim ? sim->y : 0; }

cf_status cf_spring_info(const cf_sim *sim, int k, cf_spring_state *out)
{
    if (!sim || !out || k < 0 || k >= sim->springs) return CF_ERR_ARG;
    cfi_spring_nodes(sim, k, &out->a, &out->b);
    out->kind = cfi_spring_kind_of(sim, k);
    out->row = out->a / sim->L;
    out->natural = sim->l0[k];
    out->length = cfi_spring_length(sim, k);
    out->strain = cfi_spring_strain(sim, k);
    out->broken = sim->broken[k];
    return CF_OK;
}
