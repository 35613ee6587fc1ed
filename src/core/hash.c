/* hash.c - 64-bit FNV-1a, and the canonical hash of the state built on it: the state
 * serialised field by field as little-endian bytes, so it depends on neither struct padding
 * nor host byte order. */
#include "sim.h"

#define FNV_PRIME 0x100000001b3ull

uint64_t cf_fnv1a64(uint64_t h, const void *bytes, size_t n)
{
    const unsigned char *p = (const unsigned char *)bytes;
    size_t i;
    if (!p) return h;
    for (i = 0; i < n; i++) {
        h ^= p[i];
        h *= FNV_PRIME;
    }
    return h;
}

static uint64_t mix_u64(uint64_t h, uint64_t v, int bytes)
{
    int i;
    for (i = 0; i < bytes; i++) {
        h ^= (v >> (8 * i)) & 0xffu;
        h *= FNV_PRIME;
    }
    return h;
}

static uint64_t mix_double(uint64_t h, double d)
{
    union { double d; uint64_t u; } b;
    b.d = d;
    return mix_u64(h, b.u, 8);
}

uint64_t cf_state_hash(const cf_sim *sim)
{
    uint64_t h = CF_FNV1A64_INIT;
    int n;
    if (!sim) return 0;
    h = mix_u64(h, (uint32_t)sim->L, 4);
    h = mix_u64(h, (uint32_t)sim->H, 4);
    h = mix_u64(h, (uint32_t)sim->T, 4);
    h = mix_u64(h, (uint64_t)sim->updates, 8);
    h = mix_u64(h, (uint32_t)sim->n_breaks, 4);
    h = mix_u64(h, (uint32_t)sim->t_crack, 4);
    h = mix_u64(h, (uint32_t)sim->t_peel, 4);
    h = mix_u64(h, (uint32_t)sim->t_hcrack, 4);
    for (n = 0; n < sim->nodes; n++) h = mix_double(h, sim->x[n]);
    for (n = 0; n < sim->nodes; n++) h = mix_double(h, sim->y[n]);
    for (n = 0; n < sim->springs; n++) h = mix_u64(h, sim->broken[n], 1);
    return h;
}
