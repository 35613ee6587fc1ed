/* checkpoint.c - the complete run state as portable bytes, and back (clayfilm.h, "Checkpoints").
 *
 * One walk over the state, run_fields(), serves every direction (size, save, load), so save and
 * restore cannot disagree about which fields exist or their order. Each field is little-endian,
 * doubles as their IEEE bits: the bytes do not depend on struct layout or host byte order.
 *
 *   header   u32 magic "CFCK", u32 version, u64 length of the whole checkpoint
 *   scene    every cf_scene field (compared on restore, never loaded: the sim already has it)
 *   state    L, H, every run scalar, then x y fx fy sfx sfy l0 k broken, history, widths
 *   trailer  u64 FNV-1a 64 of every byte before it
 *
 * Everything that affects the future of a run is saved, including what cf_init() would
 * recompute (d_min, layer_step_sat) and the forces, so a solver that reads them resumes exactly.
 * Scratch (parent, scratch, the solver scratch) is not: every user fills it before reading. A
 * new field of cf_scene or struct cf_sim that outlives a timestep must be added here, and
 * CF_CHECKPOINT_VERSION raised if the bytes change (verify/check_checkpoint.c trips when the
 * size of either struct changes). */
#include "sim.h"

#define CK_MAGIC 0x4b434643u /* "CFCK" read as little-endian bytes */
#define CK_HEADER 16u
#define CK_TRAILER 8u

enum ck_mode { CK_SIZE, CK_SAVE, CK_LOAD, CK_COMPARE };

typedef struct ck_cursor {
    enum ck_mode mode;
    unsigned char *out;      /* CK_SAVE */
    const unsigned char *in; /* CK_LOAD, CK_COMPARE */
    size_t at, end;
    int short_read;          /* a read past end: truncated */
    int differs;             /* CK_COMPARE: a value differs from the one in memory */
} ck_cursor;

/* The core of every field: `bytes` low bytes of *v, little-endian. */
static void io_bits(ck_cursor *c, uint64_t *v, unsigned bytes)
{
    unsigned i;
    uint64_t got = 0;
    if (c->mode == CK_SIZE) { c->at += bytes; return; }
    if (c->short_read || c->end - c->at < bytes) { c->short_read = 1; return; }
    for (i = 0; i < bytes; i++) {
        if (c->mode == CK_SAVE) c->out[c->at + i] = (unsigned char)(*v >> (8 * i));
        else got |= (uint64_t)c->in[c->at + i] << (8 * i);
    }
    c->at += bytes;
    if (c->mode == CK_LOAD) *v = got;
    if (c->mode == CK_COMPARE && got != (*v & (bytes == 8 ? ~0ull : (1ull << (8 * bytes)) - 1)))
        c->differs = 1;
}

static void io_int(ck_cursor *c, int *v)
{
    uint64_t u = (uint32_t)*v;
    io_bits(c, &u, 4);
    if (c->mode == CK_LOAD) *v = (int)(int32_t)(uint32_t)u;
}

static void io_i64(ck_cursor *c, int64_t *v)
{
    uint64_t u = (uint64_t)*v;
    io_bits(c, &u, 8);
    if (c->mode == CK_LOAD) *v = (int64_t)u;
}

static void io_dbl(ck_cursor *c, double *v)
{
    union { double d; uint64_t u; } b;
    b.d = *v;
    io_bits(c, &b.u, 8);
    if (c->mode == CK_LOAD) *v = b.d;
}

static void io_u8(ck_cursor *c, unsigned char *v)
{
    uint64_t u = *v;
    io_bits(c, &u, 1);
    if (c->mode == CK_LOAD) *v = (unsigned char)u;
}

/* The enum fields (int32_t) travel as 4 bytes; the scene is only saved or compared, never
 * loaded. */
#define IO_ENUM(c, field) do { int e_ = (int)(field); io_int((c), &e_); } while (0)

static void scene_fields(ck_cursor *c, cf_scene *s)
{
    io_int(c, &s->L);
    io_int(c, &s->H);
    io_dbl(c, &s->S1);
    io_dbl(c, &s->S2);
    io_int(c, &s->td);
    io_dbl(c, &s->b);
    io_dbl(c, &s->r);
    io_dbl(c, &s->dry_tol);
    io_dbl(c, &s->dt);
    io_dbl(c, &s->ftol);
    IO_ENUM(c, s->criterion);
    IO_ENUM(c, s->breaks);
    io_int(c, &s->adhesion_dries);
    io_int(c, &s->tension_only);
    io_dbl(c, &s->tie_tol);
    io_dbl(c, &s->vth);
    io_dbl(c, &s->slip_ky);
    IO_ENUM(c, s->slip_rule);
    IO_ENUM(c, s->stop);
    io_int(c, &s->max_steps);
    io_i64(c, &s->max_updates);
    IO_ENUM(c, s->solver);
    io_i64(c, &s->fixed_updates);
    IO_ENUM(c, s->dry_schedule);
    IO_ENUM(c, s->slip_site);
    IO_ENUM(c, s->peel_rule);
    io_int(c, &s->flow_m);
    io_dbl(c, &s->substrate_k);
    io_dbl(c, &s->k);
}

static void doubles(ck_cursor *c, double *a, int n)
{
    int i;
    for (i = 0; i < n && !c->short_read; i++) io_dbl(c, a + i);
}

/* A count read from the bytes must fit the workspace before anything is indexed by it. */
static int count_ok(int n, int max) { return n >= 0 && n <= max; }

/* The run's update count: a run relaxes at most once per timestep and once per break, each
 * relaxation at most max_updates updates. More than that no run of the scene makes, and a count
 * near the int64_t limit would overflow when the next timestep adds to it. T and n_breaks are
 * checked first: the bound is below (max_steps + springs) x CF_MAX_UPDATES, which fits. */
static int updates_ok(const cf_sim *sim)
{
    return sim->updates >= 0 &&
           sim->updates <= ((int64_t)sim->T + sim->n_breaks) * sim->sc.max_updates;
}

/* The state after the scene. Returns 0, or -1 when a loaded value is out of range. */
static int run_fields(ck_cursor *c, cf_sim *sim)
{
    int L = sim->L, H = sim->H, err = (int)sim->error, i;
    io_int(c, &L);
    io_int(c, &H);
    if (c->mode == CK_LOAD && (L != sim->L || H != sim->H)) return -1;
    io_int(c, &sim->T);
    io_i64(c, &sim->updates);
    io_int(c, &sim->n_breaks);
    io_int(c, &sim->t_crack);
    io_int(c, &sim->t_peel);
    io_int(c, &sim->t_hcrack);
    io_int(c, &sim->done);
    io_int(c, &err);
    io_int(c, &sim->dirty);
    io_dbl(c, &sim->d_min);
    io_int(c, &sim->layer_step_sat);
    io_i64(c, &sim->last_relax.updates);
    io_dbl(c, &sim->last_relax.fmax_first);
    io_dbl(c, &sim->last_relax.fmax_prev);
    io_dbl(c, &sim->last_relax.fmax_last);
    io_dbl(c, &sim->fmax);
    io_int(c, &sim->pieces);
    io_int(c, &sim->cracks_top);
    io_int(c, &sim->cracks_through);
    io_int(c, &sim->cracks_half);
    io_int(c, &sim->cracks_pieces);
    io_int(c, &sim->n_widths);
    if (c->mode == CK_LOAD) {
        if (c->short_read) return 0;
        if (!count_ok(sim->n_breaks, sim->springs) || !count_ok(sim->n_widths, L) ||
            !count_ok(sim->T, sim->sc.max_steps) || err < CF_OK || err > CF_ERR_DONE ||
            (sim->done != 0 && sim->done != 1) || (sim->dirty != 0 && sim->dirty != 1) ||
            !updates_ok(sim))
            return -1;
        sim->error = (cf_status)err;
    }
    doubles(c, sim->x, sim->nodes);
    doubles(c, sim->y, sim->nodes);
    doubles(c, sim->fx, sim->nodes);
    doubles(c, sim->fy, sim->nodes);
    doubles(c, sim->sfx, sim->springs);
    doubles(c, sim->sfy, sim->springs);
    doubles(c, sim->l0, sim->springs);
    doubles(c, sim->k, sim->springs);
    for (i = 0; i < sim->springs && !c->short_read; i++) io_u8(c, sim->broken + i);
    for (i = 0; i < sim->n_breaks && !c->short_read; i++) {
        cf_break_event *e = sim->history + i;
        io_int(c, &e->timestep);
        io_int(c, &e->spring);
        io_dbl(c, &e->strain);
        io_i64(c, &e->updates);
        if (c->mode == CK_LOAD && !c->short_read && !count_ok(e->spring, sim->springs - 1))
            return -1;
    }
    doubles(c, sim->widths, sim->n_widths);
    if (c->mode == CK_LOAD)
        for (i = 0; i < sim->springs; i++)
            if (sim->broken[i] > 1) return -1;
    return 0;
}

cf_status cf_checkpoint_bytes(const cf_sim *sim, size_t *bytes)
{
    ck_cursor c;
    cf_scene sc;
    if (bytes) *bytes = 0;
    if (!sim || !bytes) return CF_ERR_ARG;
    c.mode = CK_SIZE;
    c.at = CK_HEADER;
    c.short_read = c.differs = 0;
    sc = sim->sc;
    scene_fields(&c, &sc);
    (void)run_fields(&c, (cf_sim *)sim); /* CK_SIZE touches nothing */
    *bytes = c.at + CK_TRAILER;
    return CF_OK;
}

cf_status cf_checkpoint_save(const cf_sim *sim, void *buf, size_t bytes, size_t *written)
{
    ck_cursor c;
    cf_scene sc;
    size_t need;
    uint64_t v;
    if (written) *written = 0;
    if (!sim || !buf || cf_checkpoint_bytes(sim, &need) != CF_OK) return CF_ERR_ARG;
    if (bytes < need) return CF_ERR_WORKSPACE;
    c.mode = CK_SAVE;
    c.out = (unsigned char *)buf;
    c.in = 0;
    c.at = 0;
    c.end = need;
    c.short_read = c.differs = 0;
    v = CK_MAGIC;
    io_bits(&c, &v, 4);
    v = CF_CHECKPOINT_VERSION;
    io_bits(&c, &v, 4);
    v = (uint64_t)need;
    io_bits(&c, &v, 8);
    sc = sim->sc;
    scene_fields(&c, &sc);
    (void)run_fields(&c, (cf_sim *)sim); /* CK_SAVE only reads the sim */
    v = cf_fnv1a64(CF_FNV1A64_INIT, c.out, c.at);
    io_bits(&c, &v, 8);
    if (written) *written = c.at;
    return CF_OK;
}

cf_status cf_checkpoint_restore(cf_sim *sim, const void *buf, size_t bytes)
{
    ck_cursor c;
    cf_scene sc;
    uint64_t magic = 0, version = 0, length = 0, sum = 0;
    if (!sim || !buf) return CF_ERR_ARG;
    c.mode = CK_LOAD;
    c.out = 0;
    c.in = (const unsigned char *)buf;
    c.at = 0;
    c.end = bytes;
    c.short_read = c.differs = 0;
    io_bits(&c, &magic, 4);
    io_bits(&c, &version, 4);
    io_bits(&c, &length, 8);
    if (c.short_read) /* shorter than the header: a cut checkpoint, or not one at all */
        return magic == CK_MAGIC || bytes < 4 ? CF_ERR_CKPT_CORRUPT : CF_ERR_CKPT_FORMAT;
    if (magic != CK_MAGIC || version != CF_CHECKPOINT_VERSION) return CF_ERR_CKPT_FORMAT;
    if (length != (uint64_t)bytes || bytes < CK_HEADER + CK_TRAILER) return CF_ERR_CKPT_CORRUPT;
    c.at = bytes - CK_TRAILER;
    io_bits(&c, &sum, 8);
    if (sum != cf_fnv1a64(CF_FNV1A64_INIT, c.in, bytes - CK_TRAILER))
        return CF_ERR_CKPT_CORRUPT;
    /* Intact bytes: the scene first, compared against the sim's, before anything is loaded. */
    c.end = bytes - CK_TRAILER;
    c.at = CK_HEADER;
    c.mode = CK_COMPARE;
    sc = sim->sc;
    scene_fields(&c, &sc);
    if (c.short_read) return CF_ERR_CKPT_CORRUPT;
    if (c.differs) return CF_ERR_CKPT_SCENE;
    c.mode = CK_LOAD;
    if (run_fields(&c, sim) != 0 || c.short_read || c.at != c.end) {
        sim->error = CF_ERR_CKPT_CORRUPT; /* half loaded: the sim must not run */
        return CF_ERR_CKPT_CORRUPT;
    }
    return CF_OK;
}
