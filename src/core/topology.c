/* topology.c - pieces of the sample by union-find over intact springs, completion of a crack,
 * of peeling and of a horizontal crack (docs/model.md, Outcomes), and crack counts by four
 * definitions (docs/model.md, Crack counts and widths):
 *   cracks_top     openings in the top row: maximal runs of broken top-row springs;
 *   cracks_through clusters of broken springs that reach every sample row;
 *   cracks_half    clusters of broken springs that reach at least ceil(H/2) rows;
 *   cracks_pieces  pieces of at least 2H nodes, minus one.
 * Clusters of broken springs live on the dual lattice: a broken spring is the dual edge that
 * crosses it, and two broken springs are in one cluster when their dual edges share a vertex.
 * A cluster "reaches" row j when it holds a broken horizontal spring of row j. Adhesion springs
 * are not part of any cluster (losing them is peeling, not cracking). */
#include "sim.h"

static int find(int *parent, int a)
{
    while (parent[a] != a) {
        parent[a] = parent[parent[a]]; /* path halving */
        a = parent[a];
    }
    return a;
}

/* The smaller root index becomes the root, so the forest does not depend on union order. */
static void unite(int *parent, int a, int b)
{
    a = find(parent, a);
    b = find(parent, b);
    if (a < b) parent[b] = a;
    else if (b < a) parent[a] = b;
}

/* Pieces of the sample (rows 1..H) through intact horizontal and vertical springs. bottom[root]
 * has bit 1 when the piece has a node in row 1, bit 2 when an intact adhesion spring holds one
 * of them; *detached = some piece with a node in row 1 is held by none (peel_rule = side). */
static void sample_pieces(cf_sim *sim, int *cracked, int *hcracked, int *detached)
{
    const int L = sim->L, H = sim->H, nh = sim->n_horizontal;
    int *parent = sim->parent, *size = sim->scratch, *bottom = sim->scratch + sim->nodes;
    int n, i, j, bottom_pieces = 0;
    sim->pieces = 0;
    sim->cracks_pieces = 0;
    *hcracked = 0;
    *detached = 0;
    for (n = L; n < sim->nodes; n++) parent[n] = n, size[n] = 0, bottom[n] = 0;
    for (j = 1; j <= H; j++)
        for (i = 0; i < L - 1; i++)
            if (!sim->broken[(j - 1) * (L - 1) + i]) unite(parent, j * L + i, j * L + i + 1);
    for (j = 1; j < H; j++)
        for (i = 0; i < L; i++)
            if (!sim->broken[nh + j * L + i]) unite(parent, j * L + i, (j + 1) * L + i);
    for (n = L; n < sim->nodes; n++) {
        const int root = find(parent, n);
        size[root]++;
        if (n < 2 * L) bottom[root] |= sim->broken[nh + n - L] ? 1 : 3;
    }
    for (n = L; n < sim->nodes; n++) {
        if (parent[n] != n) continue;
        sim->pieces++;
        if (bottom[n]) bottom_pieces++;
        else *hcracked = 1;
        if (bottom[n] == 1) *detached = 1;
        if (size[n] >= 2 * H) sim->cracks_pieces++;
    }
    if (sim->cracks_pieces > 0) sim->cracks_pieces--;
    *cracked = bottom_pieces >= 2;
}

/* Runs of broken springs in the top row, and the gap each leaves between its bounding nodes
 * (positions move after the break, so run.c refreshes this at the end of every timestep). */
void cfi_top_openings(cf_sim *sim)
{
    const int L = sim->L, top = sim->H * L;
    const unsigned char *brk = sim->broken + (sim->H - 1) * (L - 1);
    int i = 0;
    sim->cracks_top = 0;
    while (i < L - 1) {
        int first;
        if (!brk[i]) { i++; continue; }
        first = i;
        while (i < L - 1 && brk[i]) i++;
        sim->widths[sim->cracks_top++] = sim->x[top + i] - sim->x[top + first];
    }
    sim->n_widths = sim->cracks_top;
}

/* Clusters of broken sample springs on the dual lattice: vertex (a, c), a = 0..L at x = a - 1/2,
 * c = 0..H at y = c + 1/2, index c (L + 1) + a. */
static void broken_clusters(cf_sim *sim)
{
    const int L = sim->L, H = sim->H, nh = sim->n_horizontal, W = L + 1;
    const int nd = W * (H + 1), half = (H + 1) / 2;
    int *parent = sim->parent, *rows = sim->scratch, *last = sim->scratch + nd;
    int n, i, j;
    for (n = 0; n < nd; n++) parent[n] = n, rows[n] = 0, last[n] = 0;
    for (j = 1; j <= H; j++)
        for (i = 0; i < L - 1; i++)
            if (sim->broken[(j - 1) * (L - 1) + i]) unite(parent, (j - 1) * W + i + 1, j * W + i + 1);
    for (j = 1; j < H; j++)
        for (i = 0; i < L; i++)
            if (sim->broken[nh + j * L + i]) unite(parent, j * W + i, j * W + i + 1);
    sim->cracks_through = sim->cracks_half = 0;
    for (j = 1; j <= H; j++) { /* rows in order, so last[] counts each row once per cluster */
        for (i = 0; i < L - 1; i++) {
            int root;
            if (!sim->broken[(j - 1) * (L - 1) + i]) continue;
            root = find(parent, (j - 1) * W + i + 1);
            if (last[root] == j) continue;
            last[root] = j;
            rows[root]++;
            if (rows[root] == H) sim->cracks_through++;
            if (rows[root] == half) sim->cracks_half++;
        }
    }
}

/* Peeling: no adhesion spring intact (peel_rule = all), or, judged per side of a crack
 * (peel_rule = side), some piece of the sample that reaches row 1 is held by no intact adhesion
 * spring: before any crack this is the same as `all`; after one, a side that has lifted off
 * counts although the other side still holds. */
void cfi_topology_update(cf_sim *sim, int *cracked, int *peeled, int *hcracked)
{
    int i, detached;
    sample_pieces(sim, cracked, hcracked, &detached);
    cfi_top_openings(sim);
    broken_clusters(sim);
    if (sim->sc.peel_rule == CF_PEEL_SIDE) {
        *peeled = detached;
        return;
    }
    *peeled = 1;
    for (i = 0; i < sim->L; i++)
        if (!sim->broken[sim->n_horizontal + i]) { *peeled = 0; break; }
}
