/* checkpoint.c - checkpoint files (format in checkpoint.h): written atomically, read back with
 * every check a file that was truncated, corrupted, of another version or of another scene
 * needs, each with its own message. */
#define _POSIX_C_SOURCE 200809L
#include "checkpoint.h"

#include <errno.h>
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exit_codes.h"
#include "scene_file.h"

#define CKPT_MAGIC_LINE "clayfilm checkpoint "
#define CKPT_SUM_TAG "checksum: "
#define CKPT_SUM_LINE 27 /* "checksum: " + 16 hex digits + "\n" */
#define CKPT_HEADER_MAX (OUT_PATH_MAX + 256)

/* "a/b/c.ckpt" -> dir "a/b", name "c.ckpt"; "c.ckpt" -> ".", "c.ckpt". */
static int split_path(const char *path, char *dir, const char **name, char *err, size_t errlen)
{
    const char *slash = strrchr(path, '/');
    if (strlen(path) + 64 >= OUT_PATH_MAX || (slash && !slash[1]) || !path[0]) {
        snprintf(err, errlen, "checkpoint path '%.200s': not a file name", path);
        return -1;
    }
    if (!slash) {
        strcpy(dir, ".");
        *name = path;
    } else if (slash == path) {
        strcpy(dir, "/");
        *name = path + 1;
    } else {
        memcpy(dir, path, (size_t)(slash - path));
        dir[slash - path] = '\0';
        *name = slash + 1;
    }
    return 0;
}

/* The file's bytes before the checksum line, in one buffer (header, scene text, state). */
static unsigned char *build_body(const char *scene_path, long every, const cf_scene *s,
                                 const cf_sim *sim, size_t *len, char *err, size_t errlen)
{
    char *scene_text = NULL, header[CKPT_HEADER_MAX];
    size_t scene_len = 0, state_len = 0, written = 0;
    unsigned char *body = NULL;
    FILE *m;
    int hl;
    /* A path with a newline would break the header; the summary then says "<scene>". */
    if (strchr(scene_path, '\n') || strlen(scene_path) >= OUT_PATH_MAX) scene_path = "<scene>";
    m = open_memstream(&scene_text, &scene_len);
    if (!m) goto oom;
    scene_write(m, s);
    if (fclose(m) != 0 || !scene_text) goto oom;
    if (cf_checkpoint_bytes(sim, &state_len) != CF_OK) goto oom;
    hl = snprintf(header, sizeof header,
                  "%s%d\nscene: %s\nevery: %ld\nscene-bytes: %lu\nstate-bytes: %lu\n\n",
                  CKPT_MAGIC_LINE, CKPT_FORMAT, scene_path, every, (unsigned long)scene_len,
                  (unsigned long)state_len);
    if (hl < 0 || (size_t)hl >= sizeof header) goto oom;
    *len = (size_t)hl + scene_len + state_len;
    body = malloc(*len);
    if (!body) goto oom;
    memcpy(body, header, (size_t)hl);
    memcpy(body + hl, scene_text, scene_len);
    if (cf_checkpoint_save(sim, body + hl + scene_len, state_len, &written) != CF_OK ||
        written != state_len) {
        free(body);
        body = NULL;
        goto oom;
    }
    free(scene_text);
    return body;
oom:
    free(scene_text);
    snprintf(err, errlen, "cannot build the checkpoint in memory (%lu bytes of state)",
             (unsigned long)state_len);
    return NULL;
}

int ckpt_write(const char *path, const char *scene_path, long every, const cf_scene *s,
               const cf_sim *sim, char *err, size_t errlen)
{
    char dir[OUT_PATH_MAX];
    const char *name;
    out_file o;
    size_t len = 0;
    unsigned char *body;
    int rc = -1;
    memset(&o, 0, sizeof o);
    if (split_path(path, dir, &name, err, errlen)) return -1;
    body = build_body(scene_path, every, s, sim, &len, err, errlen);
    if (!body) return -1;
    if (out_open(&o, dir, name, err, errlen)) goto done;
    if (fwrite(body, 1, len, o.f) != len) {
        snprintf(err, errlen, "cannot write the checkpoint '%s'", o.tmp);
        goto done;
    }
    fprintf(o.f, "%s%016" PRIx64 "\n", CKPT_SUM_TAG,
            cf_fnv1a64(CF_FNV1A64_INIT, body, len));
    if (out_finish(&o, err, errlen) || out_commit(&o, dir, err, errlen)) goto done;
    rc = 0;
done:
    out_abort(&o);
    free(body);
    return rc;
}

/* The whole file into memory (*n bytes, plus a NUL for the text parts). */
static unsigned char *slurp(const char *path, size_t *n, char *err, size_t errlen)
{
    unsigned char *b = NULL, *nb;
    size_t cap = 0, got;
    FILE *f = fopen(path, "rb");
    *n = 0;
    if (!f) {
        snprintf(err, errlen, "cannot open checkpoint '%s': %s", path, strerror(errno));
        return NULL;
    }
    for (;;) {
        if (*n + 1 >= cap) {
            cap = cap ? 2 * cap : 65536;
            nb = realloc(b, cap);
            if (!nb) {
                snprintf(err, errlen, "checkpoint '%s': out of memory", path);
                free(b);
                fclose(f);
                return NULL;
            }
            b = nb;
        }
        got = fread(b + *n, 1, cap - 1 - *n, f);
        *n += got;
        if (got == 0) break;
    }
    if (ferror(f)) {
        snprintf(err, errlen, "cannot read checkpoint '%s': %s", path, strerror(errno));
        free(b);
        fclose(f);
        return NULL;
    }
    fclose(f);
    b[*n] = '\0';
    return b;
}

/* The value of header line `key: ` at *at; advances past the newline. */
static const char *header_value(const char *b, size_t n, size_t *at, const char *key)
{
    const size_t kl = strlen(key);
    const char *eol;
    if (*at + kl > n || strncmp(b + *at, key, kl)) return NULL;
    eol = memchr(b + *at, '\n', n - *at);
    if (!eol) return NULL;
    *at += kl;
    {
        const char *v = b + *at;
        *at = (size_t)(eol - b) + 1;
        return v;
    }
}

static int parse_ulong(const char *v, unsigned long *out)
{
    char *end;
    if (*v < '0' || *v > '9') return -1;
    errno = 0;
    *out = strtoul(v, &end, 10);
    return errno || *end != '\n' ? -1 : 0;
}

/* The checks and the parse of ckpt_read on raw[0..n) (raw[n] = NUL), which it frees. */
static int parse_owned(unsigned char *raw, size_t n, const char *path, ckpt_file *f, char *err,
                       size_t errlen)
{
    char perr[2 * SCENE_MAX_LINE + 256];
    size_t at = 0, plen;
    unsigned long version, every, scene_len, state_len;
    const char *v, *b = (const char *)raw, *path_v;
    char *text;
    uint64_t want;
    if (n < strlen(CKPT_MAGIC_LINE) || strncmp(b, CKPT_MAGIC_LINE, strlen(CKPT_MAGIC_LINE))) {
        snprintf(err, errlen, "'%s' is not a clayfilm checkpoint (no '%s' line)", path,
                 CKPT_MAGIC_LINE "N");
        goto bad;
    }
    at = strlen(CKPT_MAGIC_LINE);
    if (!memchr(b + at, '\n', n - at) || parse_ulong(b + at, &version)) {
        snprintf(err, errlen, "'%s': checkpoint format version unreadable", path);
        goto bad;
    }
    if (version != CKPT_FORMAT) {
        snprintf(err, errlen, "'%s': checkpoint format version %lu, this clayfilm reads "
                 "version %d only", path, version, CKPT_FORMAT);
        goto bad;
    }
    at = (size_t)((const char *)memchr(b + at, '\n', n - at) - b) + 1;
    path_v = v = header_value(b, n, &at, "scene: ");
    /* header_value found the newline; memchr, not strchr: the line may hold a NUL byte */
    plen = v ? (size_t)((const char *)memchr(v, '\n', n - (size_t)(v - b)) - v) : 0;
    if (!v || plen >= sizeof f->scene_path ||
        !(v = header_value(b, n, &at, "every: ")) || parse_ulong(v, &every) ||
        !(v = header_value(b, n, &at, "scene-bytes: ")) || parse_ulong(v, &scene_len) ||
        !(v = header_value(b, n, &at, "state-bytes: ")) || parse_ulong(v, &state_len) ||
        at >= n || b[at] != '\n') {
        snprintf(err, errlen, "'%s': checkpoint header truncated or corrupted", path);
        goto bad;
    }
    at++;
    if (scene_len > (unsigned long)SCENE_MAX_FILE_BYTES || n < at ||
        state_len > n || n - at != scene_len + state_len + CKPT_SUM_LINE) {
        snprintf(err, errlen, "'%s': truncated or corrupted checkpoint (%lu bytes, the header "
                 "announces %lu)", path, (unsigned long)n,
                 (unsigned long)(at + scene_len + state_len + CKPT_SUM_LINE));
        goto bad;
    }
    if (strncmp(b + n - CKPT_SUM_LINE, CKPT_SUM_TAG, strlen(CKPT_SUM_TAG)) ||
        sscanf(b + n - CKPT_SUM_LINE + strlen(CKPT_SUM_TAG), "%16" SCNx64, &want) != 1 ||
        want != cf_fnv1a64(CF_FNV1A64_INIT, raw, n - CKPT_SUM_LINE)) {
        snprintf(err, errlen, "'%s': corrupted checkpoint (checksum mismatch)", path);
        goto bad;
    }
    memcpy(f->scene_path, path_v, plen);
    f->scene_path[plen] = '\0';
    if (strlen(f->scene_path) != plen) {
        snprintf(err, errlen, "'%s': checkpoint header holds a NUL byte", path);
        goto bad;
    }
    text = malloc(scene_len + 1);
    if (!text) {
        snprintf(err, errlen, "checkpoint '%s': out of memory", path);
        goto bad;
    }
    memcpy(text, b + at, scene_len);
    text[scene_len] = '\0';
    cf_scene_default(&f->scene);
    if (strlen(text) != scene_len ||
        scene_parse_text(text, "checkpoint scene", &f->scene, perr, sizeof perr)) {
        snprintf(err, errlen, "'%s': the scene in the checkpoint is not valid: %s", path,
                 strlen(text) != scene_len ? "NUL byte" : perr);
        free(text);
        goto bad;
    }
    free(text);
    f->every = (long)every;
    f->state_bytes = state_len;
    f->state = malloc(state_len ? state_len : 1);
    if (!f->state) {
        snprintf(err, errlen, "checkpoint '%s': out of memory", path);
        goto bad;
    }
    memcpy(f->state, raw + at + scene_len, state_len);
    free(raw);
    return 0;
bad:
    free(raw);
    return -1;
}

int ckpt_read(const char *path, ckpt_file *f, char *err, size_t errlen)
{
    size_t n;
    unsigned char *raw;
    memset(f, 0, sizeof *f);
    raw = slurp(path, &n, err, errlen);
    return raw ? parse_owned(raw, n, path, f, err, errlen) : -1;
}

int ckpt_parse(const void *data, size_t n, const char *name, ckpt_file *f, char *err,
               size_t errlen)
{
    unsigned char *raw = malloc(n + 1);
    memset(f, 0, sizeof *f);
    if (!raw) {
        snprintf(err, errlen, "checkpoint '%s': out of memory", name);
        return -1;
    }
    memcpy(raw, data, n);
    raw[n] = '\0';
    return parse_owned(raw, n, name, f, err, errlen);
}

void ckpt_free(ckpt_file *f)
{
    free(f->state);
    f->state = NULL;
}

int ckpt_restore(const char *path, cf_sim *sim, const ckpt_file *f, char *err, size_t errlen)
{
    const cf_status st = cf_checkpoint_restore(sim, f->state, f->state_bytes);
    switch (st) {
    case CF_OK: return 0;
    case CF_ERR_CKPT_SCENE:
        snprintf(err, errlen, "'%s': the checkpoint is of another scene (a scene given with "
                 "--resume must be the one the checkpointed run used)", path);
        break;
    case CF_ERR_CKPT_FORMAT:
        snprintf(err, errlen, "'%s': checkpoint state of another format (this clayfilm reads "
                 "state version %d)", path, CF_CHECKPOINT_VERSION);
        break;
    default:
        snprintf(err, errlen, "'%s': checkpoint state rejected: %s", path, cf_status_name(st));
        break;
    }
    return -1;
}

int ckpt_after_step(const ckpt_plan *p, const cf_sim *sim, char *err, size_t errlen)
{
    char why[2 * OUT_PATH_MAX + 256];
    cf_result r;
    if (!p->path || !p->path[0] || p->every <= 0) return 0;
    cf_result_get(sim, &r);
    if (r.steps % p->every != 0 && !cf_done(sim)) return 0;
    if (ckpt_write(p->path, p->scene_path, p->every, p->scene, sim, why, sizeof why) == 0) return 0;
    snprintf(err, errlen, "checkpoint at timestep %d: %s", r.steps, why);
    return -1;
}
