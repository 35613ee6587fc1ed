/* json.c - the run summary as JSON (see json.h). */
#include "json.h"

#include <inttypes.h>

#include "utf8.h"

void json_write_string(FILE *f, const char *s)
{
    const unsigned char *p = (const unsigned char *)s;
    fputc('"', f);
    while (p && *p) {
        const unsigned char c = *p;
        if (c >= 0x80) { /* valid UTF-8 passes through; any other byte becomes U+FFFD */
            const int n = utf8_length(p);
            if (n) fwrite(p, 1, (size_t)n, f);
            else fputs("\\ufffd", f);
            p += n ? n : 1;
            continue;
        }
        if (c == '"' || c == '\\') fprintf(f, "\\%c", c);
        else if (c == '\n') fputs("\\n", f);
        else if (c == '\t') fputs("\\t", f);
        else if (c < 0x20) fprintf(f, "\\u%04x", c);
        else fputc(c, f);
        p++;
    }
    fputc('"', f);
}

static void key_int(FILE *f, const char *key, long long v)
{
    fprintf(f, ",\n  \"%s\": %lld", key, v);
}

int json_write_summary(FILE *f, const char *scene_path, const cf_sim *sim)
{
    cf_result r;
    const double *w;
    int nw = 0, i;
    cf_result_get(sim, &r);
    w = cf_crack_widths(sim, &nw);
    fprintf(f, "{\n  \"scene\": ");
    json_write_string(f, scene_path);
    fprintf(f, ",\n  \"status\": \"ok\",\n  \"version\": ");
    json_write_string(f, CF_VERSION_STRING);
    fprintf(f, ",\n  \"outcome\": ");
    json_write_string(f, cf_outcome_name(r.outcome));
    key_int(f, "t_crack", r.t_crack);
    key_int(f, "t_peel", r.t_peel);
    key_int(f, "t_hcrack", r.t_hcrack);
    key_int(f, "breaks", r.breaks);
    key_int(f, "pieces", r.pieces);
    key_int(f, "cracks_top", r.cracks_top);
    key_int(f, "cracks_through", r.cracks_through);
    key_int(f, "cracks_half", r.cracks_half);
    key_int(f, "cracks_pieces", r.cracks_pieces);
    fprintf(f, ",\n  \"widths\": [");
    for (i = 0; w && i < nw; i++) fprintf(f, "%s%.17g", i ? ", " : "", w[i]);
    fprintf(f, "]");
    key_int(f, "steps", r.steps);
    key_int(f, "updates", (long long)r.updates);
    fprintf(f, ",\n  \"fmax\": %.17g,\n  \"hash\": \"0x%016" PRIx64 "\"\n}\n", r.fmax, r.hash);
    return ferror(f) ? -1 : 0;
}
