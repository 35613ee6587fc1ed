/* output.c - all-or-nothing output files (see output.h): a failed run never leaves a
 * half-written file behind and never replaces a good file from an earlier run. */
#define _POSIX_C_SOURCE 200809L
#include "output.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

static int fail(char *err, size_t errlen, const char *what, const char *path)
{
    snprintf(err, errlen, "%s '%s': %s", what, path, strerror(errno));
    return -1;
}

int out_split_path(const char *path, const char *what, char *dir, const char **name, char *err,
                   size_t errlen)
{
    const char *slash = strrchr(path, '/');
    if (strlen(path) + 64 >= OUT_PATH_MAX || (slash && !slash[1]) || !path[0]) {
        snprintf(err, errlen, "%s path '%.200s': not a file name", what, path);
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

int out_dir_usable(const char *dir, char *err, size_t errlen)
{
    struct stat st;
    char parent[OUT_PATH_MAX];
    char *slash;
    if (strlen(dir) + 64 >= OUT_PATH_MAX) {
        snprintf(err, errlen, "output directory path too long (%lu characters): '%.64s...'",
                 (unsigned long)strlen(dir), dir);
        return -1;
    }
    if (stat(dir, &st) == 0) {
        if (!S_ISDIR(st.st_mode)) {
            snprintf(err, errlen, "output path '%s' exists and is not a directory", dir);
            return -1;
        }
        return access(dir, W_OK | X_OK) == 0 ? 0 : fail(err, errlen, "cannot write to", dir);
    }
    if (errno != ENOENT) return fail(err, errlen, "cannot use output directory", dir);
    /* Missing: out_mkdir will create one level, so its parent must exist and be writable. */
    strcpy(parent, dir);
    while (strlen(parent) > 1 && parent[strlen(parent) - 1] == '/') parent[strlen(parent) - 1] = 0;
    slash = strrchr(parent, '/');
    if (!slash) strcpy(parent, ".");
    else if (slash == parent) parent[1] = '\0';
    else *slash = '\0';
    if (access(parent, W_OK | X_OK) != 0)
        return fail(err, errlen, "cannot create output directory in", parent);
    return 0;
}

int out_mkdir(const char *dir, char *err, size_t errlen)
{
    struct stat st;
    if (mkdir(dir, 0777) == 0) return 0;
    if (errno == EEXIST && stat(dir, &st) == 0 && S_ISDIR(st.st_mode)) return 0;
    return fail(err, errlen, "cannot create output directory", dir);
}

int out_open(out_file *o, const char *dir, const char *name, char *err, size_t errlen)
{
    int n1, n2;
    memset(o, 0, sizeof *o);
    n1 = snprintf(o->tmp, sizeof o->tmp, "%s/.%s.tmp.%ld", dir, name, (long)getpid());
    n2 = snprintf(o->final, sizeof o->final, "%s/%s", dir, name);
    if (n1 < 0 || n2 < 0 || (size_t)n1 >= sizeof o->tmp || (size_t)n2 >= sizeof o->final) {
        snprintf(err, errlen, "output path too long in '%s'", dir);
        return -1;
    }
    o->f = fopen(o->tmp, "wb");
    if (!o->f) return fail(err, errlen, "cannot create", o->tmp);
    o->pending = 1;
    return 0;
}

int out_finish(out_file *o, char *err, size_t errlen)
{
    int bad = ferror(o->f) || fflush(o->f) != 0;
    if (!bad && fsync(fileno(o->f)) != 0) bad = 1;
    if (fclose(o->f) != 0) bad = 1;
    o->f = NULL;
    return bad ? fail(err, errlen, "cannot write", o->tmp) : 0;
}

int out_commit(out_file *o, const char *dir, char *err, size_t errlen)
{
    int fd;
    if (rename(o->tmp, o->final) != 0) return fail(err, errlen, "cannot rename to", o->final);
    o->pending = 0;
    /* The rename is durable only once the directory entry is on disk. */
    fd = open(dir, O_RDONLY);
    if (fd >= 0) {
        (void)fsync(fd);
        close(fd);
    }
    return 0;
}

void out_abort(out_file *o)
{
    if (o->f) fclose(o->f);
    o->f = NULL;
    if (o->pending) remove(o->tmp);
    o->pending = 0;
}
