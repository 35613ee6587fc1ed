/* scene_file.h - scene files (`key = value` lines) to and from a cf_scene, for the CLI and tests.
 * Every function returns 0 on success and -1 on an error, with a one-line message in err that
 * names the source, the line and the key. Keys are the cf_scene field names (see clayfilm.h). */
#ifndef CF_SCENE_FILE_H
#define CF_SCENE_FILE_H

#include <stddef.h>
#include <stdio.h>

#include "clayfilm.h"

#define SCENE_MAX_FILE_BYTES (1L << 20) /* scene_load refuses larger files */
#define SCENE_MAX_LINE 1024             /* longest line, newline excluded */

/* Set one field from text, checking type then range. err gets "key 'K': <problem>", or for a
 * key that does not exist "unknown key 'K' (did you mean 'N'?)". */
int scene_set(cf_scene *s, const char *key, const char *value, char *err, size_t errlen);

/* scene_set on one `KEY=VALUE` argument (as --set takes it); err as scene_set's, or "'TEXT':
 * expected KEY=VALUE" when there is no '=' or no key. */
int scene_set_pair(cf_scene *s, const char *kv, char *err, size_t errlen);

/* Apply the lines of text on top of *s (which should come from cf_scene_default()), then
 * validate the whole scene. name is used in messages ("name:LINE: key 'K': ..."). Each key may
 * appear once. On error *s may be partly changed. */
int scene_parse_text(const char *text, const char *name, cf_scene *s, char *err, size_t errlen);

/* scene_parse_text on the contents of a file of at most SCENE_MAX_FILE_BYTES, which must set
 * at least one key: "scene file 'PATH' sets no key" otherwise. */
int scene_load(const char *path, cf_scene *s, char *err, size_t errlen);

/* scene_load on an open stream (messages name it `name`): the same reader, for callers that
 * hold the bytes in memory (fuzz/fuzz_scene.c reads them through fmemopen). */
int scene_read(FILE *f, const char *name, cf_scene *s, char *err, size_t errlen);

/* The line reader of scene files, shared with sweep specs: '#' starts a comment, blank lines are
 * skipped, every other line must be `key = value` (both trimmed, key not empty); lines are at
 * most SCENE_MAX_LINE characters, a file at most SCENE_MAX_FILE_BYTES with no NUL byte. fn gets
 * each pair with its source name and line number and returns 0, or -1 with a message in err
 * (which then ends the read). Each returns 0, or -1 with err set. */
typedef int (*scene_pair_fn)(void *ctx, const char *name, int lineno, char *key, char *value,
                             char *err, size_t errlen);
int scene_file_pairs(const char *path, scene_pair_fn fn, void *ctx, char *err, size_t errlen);
int scene_stream_pairs(FILE *f, const char *name, scene_pair_fn fn, void *ctx, char *err,
                       size_t errlen);
int scene_text_pairs(const char *text, const char *name, scene_pair_fn fn, void *ctx, char *err,
                     size_t errlen);

/* cf_scene_validate with a message "name: key 'K': value V out of range (...)". */
int scene_check(const cf_scene *s, const char *name, char *err, size_t errlen);

/* Print every key as `key = value`, in canonical order and form (doubles %.17g, vth inf when
 * infinite): the output is itself a scene file that reproduces *s exactly. */
void scene_write(FILE *f, const cf_scene *s);

/* The keys, one table (scene_file.c), in canonical order: key i = 0..scene_key_count()-1 has
 * its name, one line of help, and for an enum key the spelling of each value 0, 1, ... (NULL
 * past the last, and for other keys). Every function here reads the same table. */
int scene_key_count(void);
const char *scene_key_name(int i);
const char *scene_key_help(int i);
const char *scene_key_spelling(int i, int value);

/* The canonical spelling of key i's value in *s, as scene_write prints it. */
void scene_value_text(const cf_scene *s, int i, char *buf, size_t n);

/* Key i's line of help: its help, and for an enum key its spellings in parentheses, ", "
 * between them (what --help prints and the man page's SCENE KEYS holds). */
void scene_key_line(int i, char *buf, size_t n);

/* --help's list of keys: `key = default` and its line of help, one line each, indented. */
void scene_write_help(FILE *f);

#endif
