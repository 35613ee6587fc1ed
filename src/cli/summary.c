/* summary.c - the summary table and the writers of summary.h. Only values that depend on the
 * scene go in a summary, so two runs of one scene print identical bytes. */
#include "summary.h"

#include <inttypes.h>
#include <string.h>

#include "json.h"

static const char *scene_text(const summary_values *v) { return v->scene; }
static const char *status_text(const summary_values *v) { return v->status; }
static const char *version_text(const summary_values *v)
{
    (void)v;
    return CF_VERSION_STRING;
}
static const char *outcome_text(const summary_values *v)
{
    return cf_outcome_name(v->result.outcome);
}

#define AT(field) offsetof(cf_result, field)

const summary_field summary_fields[] = {
    {"scene", SUM_TEXT, 0, scene_text, 0, "the scene file that was run"},
    {"status", SUM_TEXT, 0, status_text, 1, "ok; a sweep's row holds a failed run's error instead"},
    {"version", SUM_TEXT, 0, version_text, 0, "the version of clayfilm that ran it"},
    {"outcome", SUM_TEXT, 0, outcome_text, 1, "what completed first: crack, peel, both or none"},
    {"t_crack", SUM_INT, AT(t_crack), NULL, 1,
     "timestep a crack split the film down to row 1 (0: never)"},
    {"t_peel", SUM_INT, AT(t_peel), NULL, 1,
     "timestep the film peeled off the substrate (0: never)"},
    {"t_hcrack", SUM_INT, AT(t_hcrack), NULL, 1,
     "timestep a horizontal crack cut a piece off row 1 (0: never)"},
    {"breaks", SUM_INT, AT(breaks), NULL, 1,
     "springs broken in the run (one row each in events.csv)"},
    {"pieces", SUM_INT, AT(pieces), NULL, 1,
     "pieces of the film of any size, loose nodes included"},
    {"cracks_top", SUM_INT, AT(cracks_top), NULL, 1,
     "openings in the top row: the cracks seen from above"},
    {"cracks_through", SUM_INT, AT(cracks_through), NULL, 1,
     "clusters of broken springs reaching every row"},
    {"cracks_half", SUM_INT, AT(cracks_half), NULL, 1,
     "clusters of broken springs reaching half the rows"},
    {"cracks_pieces", SUM_INT, AT(cracks_pieces), NULL, 1,
     "large pieces (>= 2H nodes) minus one: cracks that split it"},
    {"widths", SUM_WIDTHS, 0, NULL, 0, "widths of the top-row openings, left to right (-: none)"},
    {"steps", SUM_INT, AT(steps), NULL, 1, "timesteps done"},
    {"updates", SUM_I64, AT(updates), NULL, 1, "relaxation updates done, all timesteps"},
    {"fmax", SUM_REAL, AT(fmax), NULL, 0, "largest node force after the last relaxation"},
    {"hash", SUM_HASH, AT(hash), NULL, 1, "hash of the final state: equal on every machine"},
};

const int summary_field_count = (int)(sizeof summary_fields / sizeof summary_fields[0]);

const summary_field *summary_field_named(const char *name)
{
    int i;
    for (i = 0; i < summary_field_count; i++)
        if (!strcmp(summary_fields[i].name, name)) return &summary_fields[i];
    return NULL;
}

void summary_of_sim(summary_values *v, const char *scene_path, const cf_sim *sim)
{
    v->scene = scene_path;
    v->status = "ok";
    cf_result_get(sim, &v->result);
    v->nwidths = 0;
    v->widths = cf_crack_widths(sim, &v->nwidths);
}

static int int_at(const summary_values *v, const summary_field *d)
{
    int x;
    memcpy(&x, (const unsigned char *)&v->result + d->offset, sizeof x);
    return x;
}

static int64_t i64_at(const summary_values *v, const summary_field *d)
{
    int64_t x;
    memcpy(&x, (const unsigned char *)&v->result + d->offset, sizeof x);
    return x;
}

static double real_at(const summary_values *v, const summary_field *d)
{
    double x;
    memcpy(&x, (const unsigned char *)&v->result + d->offset, sizeof x);
    return x;
}

static uint64_t hash_at(const summary_values *v, const summary_field *d)
{
    uint64_t x;
    memcpy(&x, (const unsigned char *)&v->result + d->offset, sizeof x);
    return x;
}

/* The value of d as text and in CSV (which hold the same spellings). */
static void plain_value(FILE *f, const summary_values *v, const summary_field *d)
{
    int i;
    switch (d->type) {
    case SUM_TEXT: fputs(d->text(v), f); break;
    case SUM_INT: fprintf(f, "%d", int_at(v, d)); break;
    case SUM_I64: fprintf(f, "%" PRId64, i64_at(v, d)); break;
    case SUM_REAL: fprintf(f, "%.3e", real_at(v, d)); break;
    case SUM_HASH: fprintf(f, "0x%016" PRIx64, hash_at(v, d)); break;
    case SUM_WIDTHS:
        if (!v->widths || v->nwidths <= 0) fputs(" -", f);
        for (i = 0; v->widths && i < v->nwidths; i++) fprintf(f, " %.6f", v->widths[i]);
        break;
    }
}

int summary_write_text(FILE *f, const summary_values *v)
{
    int i;
    for (i = 0; i < summary_field_count; i++) {
        const summary_field *d = &summary_fields[i];
        fprintf(f, d->type == SUM_WIDTHS ? "%s:" : "%s: ", d->name);
        plain_value(f, v, d);
        fputc('\n', f);
    }
    return ferror(f) ? -1 : 0;
}

int summary_write_json(FILE *f, const summary_values *v)
{
    char hex[24];
    int i, k;
    for (i = 0; i < summary_field_count; i++) {
        const summary_field *d = &summary_fields[i];
        fprintf(f, "%s  \"%s\": ", i ? ",\n" : "{\n", d->name);
        switch (d->type) {
        case SUM_TEXT: json_write_string(f, d->text(v)); break;
        case SUM_INT: fprintf(f, "%d", int_at(v, d)); break;
        case SUM_I64: fprintf(f, "%" PRId64, i64_at(v, d)); break;
        case SUM_REAL: fprintf(f, "%.17g", real_at(v, d)); break;
        case SUM_HASH:
            snprintf(hex, sizeof hex, "0x%016" PRIx64, hash_at(v, d));
            json_write_string(f, hex);
            break;
        case SUM_WIDTHS:
            fputc('[', f);
            for (k = 0; v->widths && k < v->nwidths; k++)
                fprintf(f, "%s%.17g", k ? ", " : "", v->widths[k]);
            fputc(']', f);
            break;
        }
    }
    fputs("\n}\n", f);
    return ferror(f) ? -1 : 0;
}

void summary_write_csv_header(FILE *f, int (*taken)(const char *name, const void *ctx),
                              const void *ctx)
{
    int i;
    for (i = 0; i < summary_field_count; i++)
        if (summary_fields[i].in_csv)
            fprintf(f, ",%s%s", taken && taken(summary_fields[i].name, ctx) ? "result_" : "",
                    summary_fields[i].name);
}

void summary_write_csv_row(FILE *f, const summary_values *v)
{
    const int ok = !strcmp(v->status, "ok");
    int i;
    for (i = 0; i < summary_field_count; i++) {
        const summary_field *d = &summary_fields[i];
        if (!d->in_csv) continue;
        fputc(',', f);
        if (ok || d->text == status_text) plain_value(f, v, d);
    }
}

void summary_write_help(FILE *f)
{
    int i;
    for (i = 0; i < summary_field_count; i++)
        fprintf(f, "  %-15s %s\n", summary_fields[i].name, summary_fields[i].meaning);
}
