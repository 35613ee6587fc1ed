/* dump.c - state dumps (format in dump.h): the core's capture of one point written out, and a
 * dump read back with every double as its bits. */
#define _POSIX_C_SOURCE 200809L
#include "dump.h"

#include <inttypes.h>
#include <stdlib.h>
#include <string.h>

#include "lines.h"
#include "output.h"

const char *const dump_counter_names[DUMP_COUNTERS] = {
    "timestep", "update", "at_update", "updates", "breaks", "t_crack", "t_peel", "t_hcrack"};

#define NODE_HEADER "node,column,row,x_bits,x,y_bits,y"
#define SPRING_HEADER "spring,a,b,natural_bits,natural,broken"
#define MAX_TIMESTEP 100000000

static uint64_t bits_of(double d)
{
    uint64_t u;
    memcpy(&u, &d, sizeof u);
    return u;
}

static double double_of(uint64_t u)
{
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

int dump_parse_point(const char *text, int *timestep, int64_t *update)
{
    char t[32];
    const char *colon = strchr(text, ':');
    long long v, u = 0;
    size_t n = colon ? (size_t)(colon - text) : strlen(text);
    if (n == 0 || n >= sizeof t) return -1;
    memcpy(t, text, n);
    t[n] = '\0';
    if (lines_whole(t, MAX_TIMESTEP, &v) || v < 1) return -1;
    if (colon && (lines_whole(colon + 1, INT64_MAX, &u) || u < 1)) return -1;
    *timestep = (int)v;
    *update = (int64_t)u;
    return 0;
}

int dump_begin(dump_plan *p, const char *path, int timestep, int64_t update,
               const char *scene_path, const cf_scene *s, cf_sim *sim, char *err,
               size_t errlen)
{
    const size_t nodes = (size_t)cf_node_count(sim), springs = (size_t)cf_spring_count(sim);
    cf_capture *c = &p->capture;
    memset(p, 0, sizeof *p);
    p->path = path;
    p->scene_path = scene_path;
    p->L = s->L;
    p->H = s->H;
    c->timestep = timestep;
    c->update = update;
    c->x = malloc(nodes * sizeof *c->x);
    c->y = malloc(nodes * sizeof *c->y);
    c->natural = malloc(springs * sizeof *c->natural);
    c->broken = malloc(springs);
    if (!c->x || !c->y || !c->natural || !c->broken || cf_capture_set(sim, c) != CF_OK) {
        snprintf(err, errlen, "--dump-at: cannot allocate the copy of the state (%lu nodes)",
                 (unsigned long)nodes);
        dump_free(p);
        return -1;
    }
    return 0;
}

static void write_dump(FILE *f, const dump_plan *p, const cf_sim *sim)
{
    const cf_capture *c = &p->capture;
    const int nodes = cf_node_count(sim), springs = cf_spring_count(sim);
    const int64_t counter[DUMP_COUNTERS] = {c->timestep, c->update,  c->at_update, c->updates,
                                            c->breaks,   c->t_crack, c->t_peel,    c->t_hcrack};
    int i;
    fprintf(f, "%s%d\nscene: %s\nL: %d\nH: %d\n", DUMP_MAGIC, DUMP_FORMAT,
            strchr(p->scene_path, '\n') ? "<scene>" : p->scene_path, p->L, p->H);
    for (i = 0; i < DUMP_COUNTERS; i++)
        fprintf(f, "%s: %" PRId64 "\n", dump_counter_names[i], counter[i]);
    fprintf(f, "hash: %016" PRIx64 "\n%s\n", c->hash, NODE_HEADER);
    for (i = 0; i < nodes; i++)
        fprintf(f, "%d,%d,%d,%016" PRIx64 ",%.17g,%016" PRIx64 ",%.17g\n", i, i % p->L, i / p->L,
                bits_of(c->x[i]), c->x[i], bits_of(c->y[i]), c->y[i]);
    fprintf(f, "%s\n", SPRING_HEADER);
    for (i = 0; i < springs; i++) {
        cf_spring_state st;
        cf_spring_info(sim, i, &st);
        fprintf(f, "%d,%d,%d,%016" PRIx64 ",%.17g,%d\n", i, st.a, st.b, bits_of(c->natural[i]),
                c->natural[i], c->broken[i]);
    }
    fprintf(f, "end\n");
}

int dump_after_step(dump_plan *p, const cf_sim *sim, char *err, size_t errlen)
{
    const cf_capture *c = &p->capture;
    char dir[OUT_PATH_MAX];
    const char *name;
    out_file o;
    cf_result r;
    if (!c->taken) {
        cf_result_get(sim, &r);
        if (r.steps == c->timestep) {
            snprintf(err, errlen, "--dump-at %d:%" PRId64 ": timestep %d ended after fewer "
                     "updates (its end: --dump-at %d)", c->timestep, c->update, c->timestep,
                     c->timestep);
            return -1;
        }
        if (cf_done(sim)) {
            snprintf(err, errlen, "--dump-at: the run ended at timestep %d, before timestep %d",
                     r.steps, c->timestep);
            return -1;
        }
        return 0;
    }
    memset(&o, 0, sizeof o);
    if (out_split_path(p->path, "dump", dir, &name, err, errlen) ||
        out_open(&o, dir, name, err, errlen))
        return -1;
    write_dump(o.f, p, sim);
    if (out_finish(&o, err, errlen) || out_commit(&o, dir, err, errlen)) {
        out_abort(&o);
        return -1;
    }
    return 1;
}

void dump_free(dump_plan *p)
{
    free(p->capture.x);
    free(p->capture.y);
    free(p->capture.natural);
    free(p->capture.broken);
    memset(&p->capture, 0, sizeof p->capture);
}

/* ---- reading ---------------------------------------------------------------------------- */

/* Split r->text at commas into exactly n fields. */
static int fields(lines *r, char **f, int n, const char *header, char *err, size_t errlen)
{
    char *p = r->text;
    int i;
    for (i = 0; i < n; i++) {
        f[i] = p;
        p = strchr(p, ',');
        if (!p) break;
        *p++ = '\0';
    }
    if (i != n - 1 || p) return lines_error(r, err, errlen, "expected %d fields: %s", n, header);
    return 0;
}

/* Field `what` of a row: a whole number that must equal `want` (the row's place). */
static int check_whole(lines *r, const char *text, const char *what, long long want, char *err,
                       size_t errlen)
{
    long long v;
    if (lines_whole(text, INT64_MAX, &v) || v != want)
        return lines_error(r, err, errlen, "%s '%s': expected %lld", what, text, want);
    return 0;
}

static int hex_field(lines *r, const char *text, const char *what, uint64_t *out, char *err,
                     size_t errlen)
{
    unsigned long long v;
    if (lines_hex64(text, &v))
        return lines_error(r, err, errlen, "%s '%s': 16 lower-case hex digits", what, text);
    *out = (uint64_t)v;
    return 0;
}

static int expect_line(lines *r, const char *want, char *err, size_t errlen)
{
    const int got = lines_next(r, err, errlen);
    if (got < 0) return -1;
    if (got == 0) return lines_error(r, err, errlen, "truncated: expected '%s'", want);
    if (strcmp(r->text, want)) return lines_error(r, err, errlen, "expected '%s'", want);
    return 0;
}

static int read_rows(lines *r, dump_state *d, char *err, size_t errlen)
{
    char *f[7] = {0}; /* fields() sets them; gcc -O3 cannot see it */
    int i, got;
    uint64_t b = 0;
    if (expect_line(r, NODE_HEADER, err, errlen)) return -1;
    for (i = 0; i < d->nodes; i++) {
        if ((got = lines_next(r, err, errlen)) <= 0)
            return got < 0 ? -1 : lines_error(r, err, errlen, "truncated: node %d of %d missing",
                                              i, d->nodes);
        if (fields(r, f, 7, NODE_HEADER, err, errlen) ||
            check_whole(r, f[0], "node", i, err, errlen) ||
            check_whole(r, f[1], "column", i % d->L, err, errlen) ||
            check_whole(r, f[2], "row", i / d->L, err, errlen) ||
            hex_field(r, f[3], "x_bits", &d->x[i], err, errlen) ||
            hex_field(r, f[5], "y_bits", &d->y[i], err, errlen))
            return -1;
    }
    if (expect_line(r, SPRING_HEADER, err, errlen)) return -1;
    for (i = 0; i < d->springs; i++) {
        if ((got = lines_next(r, err, errlen)) <= 0)
            return got < 0 ? -1 : lines_error(r, err, errlen,
                                              "truncated: spring %d of %d missing", i, d->springs);
        if (fields(r, f, 6, SPRING_HEADER, err, errlen) ||
            check_whole(r, f[0], "spring", i, err, errlen) ||
            hex_field(r, f[3], "natural_bits", &b, err, errlen))
            return -1;
        d->natural[i] = b;
        if (strcmp(f[5], "0") && strcmp(f[5], "1"))
            return lines_error(r, err, errlen, "broken '%s': 0 or 1", f[5]);
        d->broken[i] = f[5][0] == '1';
    }
    if (expect_line(r, "end", err, errlen)) return -1;
    if ((got = lines_next(r, err, errlen)) != 0)
        return got < 0 ? -1 : lines_error(r, err, errlen, "a line after 'end'");
    return 0;
}

int dump_read(const char *path, dump_state *d, char *err, size_t errlen)
{
    lines r;
    long long v;
    unsigned long long h;
    int i, got;
    memset(d, 0, sizeof *d);
    snprintf(d->path, sizeof d->path, "%s", path);
    if (lines_open(&r, path, err, errlen)) return -1;
    got = lines_next(&r, err, errlen);
    if (got < 0) goto fail;
    if (got == 0 || strncmp(r.text, DUMP_MAGIC, strlen(DUMP_MAGIC)) ||
        lines_whole(r.text + strlen(DUMP_MAGIC), 1000, &v) || v != DUMP_FORMAT) {
        r.line = 1;
        lines_error(&r, err, errlen, "not a clayfilm dump (its first line is '%s%d')",
                    DUMP_MAGIC, DUMP_FORMAT);
        goto fail;
    }
    if ((got = lines_next(&r, err, errlen)) <= 0 || strncmp(r.text, "scene: ", 7)) {
        if (got >= 0) lines_error(&r, err, errlen, "expected 'scene: PATH'");
        goto fail;
    }
    if (lines_number(&r, "L", CF_MAX_SIDE, &v, err, errlen)) goto fail;
    d->L = (int)v;
    if (lines_number(&r, "H", CF_MAX_SIDE - 1, &v, err, errlen)) goto fail;
    d->H = (int)v;
    if (d->L < 2 || d->H < 1) {
        lines_error(&r, err, errlen, "L >= 2 and H >= 1 (a film has them)");
        goto fail;
    }
    for (i = 0; i < DUMP_COUNTERS; i++) {
        if (lines_number(&r, dump_counter_names[i], INT64_MAX, &v, err, errlen)) goto fail;
        d->counter[i] = (int64_t)v;
    }
    if ((got = lines_next(&r, err, errlen)) <= 0 || strncmp(r.text, "hash: ", 6) ||
        lines_hex64(r.text + 6, &h)) {
        if (got >= 0) lines_error(&r, err, errlen, "expected 'hash: ' and 16 hex digits");
        goto fail;
    }
    d->hash = (uint64_t)h;
    d->nodes = (d->H + 1) * d->L;
    d->springs = d->H * (d->L - 1) + d->H * d->L;
    d->x = malloc((size_t)d->nodes * sizeof *d->x);
    d->y = malloc((size_t)d->nodes * sizeof *d->y);
    d->natural = malloc((size_t)d->springs * sizeof *d->natural);
    d->broken = malloc((size_t)d->springs);
    if (!d->x || !d->y || !d->natural || !d->broken) {
        snprintf(err, errlen, "%s: out of memory for %d nodes", path, d->nodes);
        goto fail;
    }
    if (read_rows(&r, d, err, errlen)) goto fail;
    lines_close(&r);
    return 0;
fail:
    lines_close(&r);
    dump_state_free(d);
    return -1;
}

void dump_state_free(dump_state *d)
{
    free(d->x);
    free(d->y);
    free(d->natural);
    free(d->broken);
    d->x = d->y = d->natural = NULL;
    d->broken = NULL;
}

double dump_double(uint64_t bits) { return double_of(bits); }
