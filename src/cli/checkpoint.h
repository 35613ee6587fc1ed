/* checkpoint.h - checkpoint files of `clayfilm run --checkpoint FILE --checkpoint-every N` and
 * `clayfilm run --resume FILE`. A file holds a text header, the exact scene as a scene file
 * (scene_write), the core's portable state bytes (cf_checkpoint_save) and a checksum line:
 *
 *     clayfilm checkpoint 1
 *     scene: PATH            (the scene file the run started from; reported by the summary)
 *     every: N               (the checkpoint interval, kept by a resumed run)
 *     scene-bytes: S
 *     state-bytes: M
 *     <blank line><S bytes of scene text><M bytes of state>checksum: <16 hex digits>\n
 *
 * The checksum is FNV-1a 64 of every byte before "checksum: ". A file is written to a temporary
 * name in the same directory, fsync'ed and renamed (output.c), so a killed run leaves either the
 * previous checkpoint or the new one, never a half-written file in place of a good one. */
#ifndef CF_CKPT_FILE_H
#define CF_CKPT_FILE_H

#include <stddef.h>

#include "clayfilm.h"
#include "output.h"

#define CKPT_FORMAT 1

/* A checkpoint file read back. */
typedef struct ckpt_file {
    cf_scene scene;               /* parsed from the file's scene text */
    char scene_path[OUT_PATH_MAX]; /* the scene file the run started from */
    long every;                   /* checkpoint interval of the run that wrote it */
    unsigned char *state;         /* malloc'ed core bytes for cf_checkpoint_restore */
    size_t state_bytes;
} ckpt_file;

/* Write the checkpoint of sim (run from scene s, read from scene_path) to path, atomically. */
int ckpt_write(const char *path, const char *scene_path, long every, const cf_scene *s,
               const cf_sim *sim, char *err, size_t errlen);

/* Read and check path: format line, version, sizes (truncation), checksum, scene text. On error
 * err says which, naming the file. ckpt_free releases f->state (safe on a zeroed f). */
int ckpt_read(const char *path, ckpt_file *f, char *err, size_t errlen);
/* ckpt_read on n bytes in memory (messages name them `name`): for fuzz/fuzz_checkpoint_file.c. */
int ckpt_parse(const void *data, size_t n, const char *name, ckpt_file *f, char *err,
               size_t errlen);
void ckpt_free(ckpt_file *f);

/* cf_checkpoint_restore with a message for each rejection. */
int ckpt_restore(const char *path, cf_sim *sim, const ckpt_file *f, char *err, size_t errlen);

/* The per-timestep hook of the run loop, after a cf_step that returned CF_OK: every `every`
 * timesteps and when the run has ended, write the checkpoint; 0, or -1 if that failed, with the
 * message in err. A NULL or empty path or every <= 0 disables it. */
typedef struct ckpt_plan {
    const char *path;
    long every;
    const char *scene_path;
    const cf_scene *scene;
} ckpt_plan;
int ckpt_after_step(const ckpt_plan *p, const cf_sim *sim, char *err, size_t errlen);

#endif
