/* diff.c - `clayfilm diff A B`: where two runs part. On two traces (trace.h), the first record
 * at which they differ and the point to dump both runs at; on two dumps (dump.h), the first
 * node and field that differ and by how many ulps, the first natural length and the first break
 * that differ, and the counters. Exit 0 when identical, 1 when they differ, 2 on bad input. */
#define _POSIX_C_SOURCE 200809L
#include "diff.h"

#include <inttypes.h>
#include <stdio.h>
#include <string.h>

#include "dump.h"
#include "trace.h"

enum { DIFF_SAME = 0, DIFF_DIFFER = 1, DIFF_BAD = 2 };

static const char usage[] =
    "usage: clayfilm diff TRACE_A TRACE_B   (traces of `run --trace FILE`)\n"
    "       clayfilm diff DUMP_A DUMP_B     (dumps of `run --dump-at T[:U] FILE`)\n"
    "Two traces: the first timestep and update at which they part, and the point to dump both\n"
    "runs at (`dump at: T` or `T:U`). Two dumps: the first node and field that differ and by\n"
    "how many ulps, the first natural length and break that differ, and the counters.\n"
    "Exit 0 when identical, 1 when they differ, 2 on bad input (file:line).\n";

/* ---- traces ----------------------------------------------------------------------------- */

/* The first timestep both traces cover: past each start, and from each --trace-from on. */
static long first_timestep(const trace_reader *r)
{
    const long past_start = r->start.timestep + 1;
    return r->from > past_start ? r->from : past_start;
}

/* The next record at or after timestep `from`: 1, 0 at the end, -1 on bad input. The earlier
 * starting trace's end of timestep `anchor_t` (where the other starts) goes into *anchor. */
static int next_from(trace_reader *r, long from, long anchor_t, trace_record *anchor,
                     trace_record *rec, char *err, size_t errlen)
{
    for (;;) {
        const int got = trace_next(r, rec, err, errlen);
        if (got <= 0) return got;
        if (rec->timestep >= from) return 1;
        if (rec->at == TRACE_STEP && rec->timestep == anchor_t) *anchor = *rec;
    }
}

static void print_record(const char *side, const trace_reader *r, const trace_record *rec)
{
    if (rec)
        printf("%s: %ld,%" PRId64 ",%s,%016" PRIx64 " (%s:%ld)\n", side, rec->timestep,
               rec->update, trace_at_name(rec->at), rec->hash, r->in.path, rec->line);
    else
        printf("%s: end: %s (%s:%ld)\n", side, r->end, r->in.path, r->in.line);
}

/* The point to dump both runs at for the first differing records (either may be NULL: that
 * trace ended): T:U at the earlier of the two, which both runs reach (a relaxation that ended
 * at U has its last point there); the end of the timestep T when both are its end at the same
 * count, where only the breaks can differ. */
static void print_dump_point(const trace_record *a, const trace_record *b)
{
    const trace_record *e = !a ? b : !b ? a : (b->timestep < a->timestep ||
                                               (b->timestep == a->timestep &&
                                                b->update < a->update)) ? b : a;
    const int both_ends = a && b && a->at == TRACE_STEP && b->at == TRACE_STEP &&
                          a->timestep == b->timestep && a->update == b->update;
    if (!e) printf("dump at: none (both traces end here)\n");
    else if (e->at == TRACE_START && e->timestep < 1)
        printf("dump at: none (the runs start from different states)\n");
    else if (both_ends || e->update == 0 || e->at == TRACE_START)
        printf("dump at: %ld\n", e->timestep);
    else printf("dump at: %ld:%" PRId64 "\n", e->timestep, e->update);
}

static void print_last(const trace_record *last)
{
    if (!last) printf("last agreement: none\n");
    else if (last->at == TRACE_START) printf("last agreement: the start (timestep %ld)\n",
                                             last->timestep);
    else printf("last agreement: timestep %ld, update %" PRId64 " (%s)\n", last->timestep,
                last->update, last->at == TRACE_STEP ? "its end" : "inside");
}

static int same(const trace_record *a, const trace_record *b)
{
    return a->timestep == b->timestep && a->update == b->update && a->at == b->at &&
           a->hash == b->hash;
}

static int diff_traces(const char *pa, const char *pb)
{
    char err[2 * 4096 + 256];
    trace_reader a, b;
    trace_record ra, rb, last, anchor;
    long from;
    int ga, gb, have_last = 0, rc = DIFF_BAD;
    long n = 0;
    trace_reader *later;
    if (trace_open(&a, pa, err, sizeof err)) {
        fprintf(stderr, "clayfilm diff: %s\n", err);
        return DIFF_BAD;
    }
    if (trace_open(&b, pb, err, sizeof err)) {
        fprintf(stderr, "clayfilm diff: %s\n", err);
        trace_close(&a);
        return DIFF_BAD;
    }
    if (a.every != b.every) {
        fprintf(stderr, "clayfilm diff: the traces are not comparable: %s has a record every "
                "%" PRId64 " updates, %s every %" PRId64 " (trace both with the same "
                "--trace-every)\n", pa, a.every, pb, b.every);
        goto done;
    }
    from = first_timestep(&a) > first_timestep(&b) ? first_timestep(&a) : first_timestep(&b);
    /* The starts: the same state when they are at the same timestep; else the later start
     * against the earlier trace's end of that timestep, if it has one. */
    later = a.start.timestep == b.start.timestep ? NULL
            : a.start.timestep > b.start.timestep ? &a : &b;
    anchor.at = TRACE_START; /* none found yet */
    ga = next_from(&a, from, later == &b ? b.start.timestep : -1, &anchor, &ra, err, sizeof err);
    gb = ga < 0 ? 0 : next_from(&b, from, later == &a ? a.start.timestep : -1, &anchor, &rb, err,
                                sizeof err);
    if (ga < 0 || gb < 0) {
        fprintf(stderr, "clayfilm diff: %s\n", err);
        goto done;
    }
    if (later ? anchor.at == TRACE_STEP && anchor.hash != later->start.hash
              : a.start.hash != b.start.hash) {
        printf("first difference: the start (timestep %ld)\n", later ? later->start.timestep
                                                                      : a.start.timestep);
        print_record("a", &a, later == &b ? &anchor : &a.start);
        print_record("b", &b, later == &a ? &anchor : &b.start);
        print_last(NULL);
        print_dump_point(later ? &later->start : &a.start, NULL);
        rc = DIFF_DIFFER;
        goto done;
    }
    last = later ? later->start : a.start; /* the starts agree */
    have_last = 1;
    for (;;) {
        if (ga == 0 && gb == 0) {
            if (strcmp(a.end, b.end)) {
                printf("first difference: the end (after %ld records)\n", n);
                print_record("a", &a, NULL);
                print_record("b", &b, NULL);
                if (have_last) print_last(&last);
                else print_last(NULL);
                printf("dump at: none (the runs end differently)\n");
                rc = DIFF_DIFFER;
            } else {
                printf("identical: %ld records from timestep %ld (every %" PRId64 "), end: %s\n",
                       n, from, a.every, a.end);
                rc = DIFF_SAME;
            }
            goto done;
        }
        if (ga == 0 || gb == 0 || !same(&ra, &rb)) {
            const trace_record *x = ga ? &ra : NULL, *y = gb ? &rb : NULL;
            const trace_record *e = x ? x : y;
            printf("first difference: timestep %ld, update %" PRId64 "\n", e->timestep,
                   e->update);
            print_record("a", &a, x);
            print_record("b", &b, y);
            print_last(have_last ? &last : NULL);
            print_dump_point(x, y);
            rc = DIFF_DIFFER;
            goto done;
        }
        last = ra;
        have_last = 1;
        n++;
        ga = trace_next(&a, &ra, err, sizeof err);
        gb = ga < 0 ? 0 : trace_next(&b, &rb, err, sizeof err);
        if (ga < 0 || gb < 0) {
            fprintf(stderr, "clayfilm diff: %s\n", err);
            rc = DIFF_BAD;
            goto done;
        }
    }
done:
    trace_close(&a);
    trace_close(&b);
    return rc;
}

/* ---- dumps ------------------------------------------------------------------------------ */

/* Distance in ulps between two doubles given as bits: the count of doubles between them (+0
 * and -0 are 1 apart). *nan = 1 when either is a NaN (the distance is then meaningless). */
static uint64_t ulps(uint64_t a, uint64_t b, int *nan)
{
    const uint64_t sign = (uint64_t)1 << 63, exp_mask = (uint64_t)0x7ff << 52;
    const uint64_t frac = ((uint64_t)1 << 52) - 1;
    uint64_t ka, kb;
    *nan = ((a & exp_mask) == exp_mask && (a & frac)) || ((b & exp_mask) == exp_mask && (b & frac));
    ka = a & sign ? ~a : a | sign; /* monotone: order of the doubles = order of the keys */
    kb = b & sign ? ~b : b | sign;
    return ka > kb ? ka - kb : kb - ka;
}

static void print_ulps(uint64_t a, uint64_t b)
{
    int nan;
    const uint64_t u = ulps(a, b, &nan);
    if (nan) printf("NaN");
    else printf("%" PRIu64 " ulp%s", u, u == 1 ? "" : "s");
}

static void print_value(const char *side, const char *field, uint64_t bits, const char *path)
{
    printf("%s: %s %016" PRIx64 " (%.17g) (%s)\n", side, field, bits, dump_double(bits), path);
}

/* One array of doubles: the number that differ, the first and the farthest. */
typedef struct array_diff {
    int count, first, far;
    uint64_t far_ulps;
} array_diff;

static void compare_doubles(const uint64_t *a, const uint64_t *b, int n, array_diff *d)
{
    int i, nan;
    d->count = 0;
    d->first = d->far = -1;
    d->far_ulps = 0;
    for (i = 0; i < n; i++) {
        uint64_t u;
        if (a[i] == b[i]) continue;
        u = ulps(a[i], b[i], &nan);
        if (nan) u = UINT64_MAX;
        if (d->count++ == 0) d->first = i;
        if (u > d->far_ulps || d->far < 0) {
            d->far_ulps = u;
            d->far = i;
        }
    }
}

static int diff_dumps(const char *pa, const char *pb)
{
    char err[4096 + 256];
    dump_state a, b;
    array_diff dx, dy, dn;
    int i, first_break = -1, breaks = 0, counters = 0, differ;
    if (dump_read(pa, &a, err, sizeof err)) {
        fprintf(stderr, "clayfilm diff: %s\n", err);
        return DIFF_BAD;
    }
    if (dump_read(pb, &b, err, sizeof err)) {
        fprintf(stderr, "clayfilm diff: %s\n", err);
        dump_state_free(&a);
        return DIFF_BAD;
    }
    if (a.L != b.L || a.H != b.H) {
        fprintf(stderr, "clayfilm diff: dumps of different films: %s has L = %d, H = %d; %s "
                "L = %d, H = %d\n", pa, a.L, a.H, pb, b.L, b.H);
        dump_state_free(&a);
        dump_state_free(&b);
        return DIFF_BAD;
    }
    compare_doubles(a.x, b.x, a.nodes, &dx);
    compare_doubles(a.y, b.y, a.nodes, &dy);
    compare_doubles(a.natural, b.natural, a.springs, &dn);
    for (i = 0; i < a.springs; i++)
        if (a.broken[i] != b.broken[i] && breaks++ == 0) first_break = i;
    for (i = 0; i < DUMP_COUNTERS; i++) counters += a.counter[i] != b.counter[i];
    differ = dx.count || dy.count || dn.count || breaks || counters || a.hash != b.hash;
    if (!differ) {
        printf("identical: timestep %" PRId64 ", update %" PRId64 " (%d nodes, %d springs)\n",
               a.counter[DUMP_TIMESTEP], a.counter[DUMP_AT_UPDATE], a.nodes, a.springs);
        dump_state_free(&a);
        dump_state_free(&b);
        return DIFF_SAME;
    }
    /* The first node in the canonical order, x before y at the same node. */
    if (dx.count || dy.count) {
        const int node = dy.first < 0 || (dx.first >= 0 && dx.first <= dy.first) ? dx.first
                                                                                 : dy.first;
        const int is_x = dx.first == node;
        const uint64_t va = is_x ? a.x[node] : a.y[node], vb = is_x ? b.x[node] : b.y[node];
        printf("first difference: node %d (column %d, row %d), %s, ", node, node % a.L,
               node / a.L, is_x ? "x" : "y");
        print_ulps(va, vb);
        printf("\n");
        print_value("a", is_x ? "x" : "y", va, pa);
        print_value("b", is_x ? "x" : "y", vb, pb);
    } else if (dn.count) {
        printf("first difference: spring %d, natural length, ", dn.first);
        print_ulps(a.natural[dn.first], b.natural[dn.first]);
        printf("\n");
        print_value("a", "natural", a.natural[dn.first], pa);
        print_value("b", "natural", b.natural[dn.first], pb);
    } else if (breaks) {
        printf("first difference: spring %d, broken in %s only\n", first_break,
               a.broken[first_break] ? "a" : "b");
    } else {
        printf("first difference: the counters\n");
    }
    printf("nodes differing: x %d, y %d of %d", dx.count, dy.count, a.nodes);
    if (dx.count || dy.count) {
        const int use_x = dx.count && (!dy.count || dx.far_ulps >= dy.far_ulps);
        const array_diff *f = use_x ? &dx : &dy;
        printf(" (farthest: node %d, %s, ", f->far, use_x ? "x" : "y");
        if (use_x) print_ulps(a.x[f->far], b.x[f->far]);
        else print_ulps(a.y[f->far], b.y[f->far]);
        printf(")");
    }
    printf("\nnatural lengths differing: %d of %d", dn.count, a.springs);
    if (dn.count) {
        printf(" (first: spring %d, ", dn.first);
        print_ulps(a.natural[dn.first], b.natural[dn.first]);
        printf(")");
    }
    printf("\nfirst break difference: ");
    if (first_break < 0) printf("none\n");
    else printf("spring %d (broken in %s, intact in %s; springs differing: %d)\n", first_break,
                a.broken[first_break] ? "a" : "b", a.broken[first_break] ? "b" : "a", breaks);
    printf("counters differing:");
    if (!counters) printf(" none");
    for (i = 0; i < DUMP_COUNTERS; i++)
        if (a.counter[i] != b.counter[i])
            printf(" %s (a %" PRId64 ", b %" PRId64 ")", dump_counter_names[i], a.counter[i],
                   b.counter[i]);
    printf("\nhash: a %016" PRIx64 ", b %016" PRIx64 "\n", a.hash, b.hash);
    dump_state_free(&a);
    dump_state_free(&b);
    return DIFF_DIFFER;
}

/* ---- the command ------------------------------------------------------------------------ */

/* What the file at path is, from its first line: 'T' trace, 'D' dump, 0 neither (err says). */
static int kind_of(const char *path, char *err, size_t errlen)
{
    char line[64] = "";
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "cannot open '%s'", path);
        return 0;
    }
    if (!fgets(line, sizeof line, f)) line[0] = '\0';
    fclose(f);
    if (!strncmp(line, TRACE_MAGIC, strlen(TRACE_MAGIC))) return 'T';
    if (!strncmp(line, DUMP_MAGIC, strlen(DUMP_MAGIC))) return 'D';
    snprintf(err, errlen, "%s:1: neither a clayfilm trace nor a dump (its first line is '%s%d' "
             "or '%s%d')", path, TRACE_MAGIC, TRACE_FORMAT, DUMP_MAGIC, DUMP_FORMAT);
    return 0;
}

int diff_main(int argc, char **argv)
{
    char err[4096 + 256];
    int ka, kb;
    if (argc == 3 && (!strcmp(argv[2], "--help") || !strcmp(argv[2], "-h"))) {
        fputs(usage, stdout);
        return fflush(stdout) ? DIFF_BAD : DIFF_SAME;
    }
    if (argc != 4) {
        fprintf(stderr, "clayfilm diff: expected two files\n%s", usage);
        return DIFF_BAD;
    }
    ka = kind_of(argv[2], err, sizeof err);
    if (!ka) {
        fprintf(stderr, "clayfilm diff: %s\n", err);
        return DIFF_BAD;
    }
    kb = kind_of(argv[3], err, sizeof err);
    if (!kb) {
        fprintf(stderr, "clayfilm diff: %s\n", err);
        return DIFF_BAD;
    }
    if (ka != kb) {
        fprintf(stderr, "clayfilm diff: %s is a %s, %s a %s: compare two traces or two dumps\n",
                argv[2], ka == 'T' ? "trace" : "dump", argv[3], kb == 'T' ? "trace" : "dump");
        return DIFF_BAD;
    }
    return ka == 'T' ? diff_traces(argv[2], argv[3]) : diff_dumps(argv[2], argv[3]);
}
