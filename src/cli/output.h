/* output.h - all-or-nothing output files: each is written to DIR/.NAME.tmp.PID, flushed and
 * fsync'ed, and only renamed over DIR/NAME when every file of the run was written. */
#ifndef CF_OUTPUT_H
#define CF_OUTPUT_H

#include <stddef.h>
#include <stdio.h>

#define OUT_PATH_MAX 4096

typedef struct out_file {
    char tmp[OUT_PATH_MAX];   /* DIR/.NAME.tmp.PID */
    char final[OUT_PATH_MAX]; /* DIR/NAME */
    FILE *f;                  /* open while writing; NULL once closed */
    int pending;              /* 1 while tmp exists and has not been renamed */
} out_file;

/* "a/b/c.txt" -> dir "a/b", name "c.txt"; "c.txt" -> ".", "c.txt" (dir holds OUT_PATH_MAX
 * characters). A path that names no file: -1, with "WHAT path '...': not a file name" in err. */
int out_split_path(const char *path, const char *what, char *dir, const char **name, char *err,
                   size_t errlen);

/* Fail early (before a long run) when DIR could not be created or written. */
int out_dir_usable(const char *dir, char *err, size_t errlen);

/* Create DIR if missing (one level). */
int out_mkdir(const char *dir, char *err, size_t errlen);

/* Open DIR/.NAME.tmp.PID for writing; o->f is the stream to write to. */
int out_open(out_file *o, const char *dir, const char *name, char *err, size_t errlen);

/* Flush, fsync and close the temporary file, reporting any write error seen on the stream. */
int out_finish(out_file *o, char *err, size_t errlen);

/* Rename the finished temporary file to its final name, then fsync the directory. */
int out_commit(out_file *o, const char *dir, char *err, size_t errlen);

/* Close and remove the temporary file if it still exists; safe to call at any time. */
void out_abort(out_file *o);

#endif
