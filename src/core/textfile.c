/* Whole-line reading of input files: see include/hotspot/textfile.h. */
#include "hotspot/textfile.h"

#include <errno.h>
#include <stdbool.h>
#include <string.h>
#include <sys/stat.h>

/* The files read so far (device and inode), so that no output replaces one
 * of them. */
enum { MAX_INPUTS = 64 };
static struct {
    dev_t dev;
    ino_t ino;
} inputs[MAX_INPUTS];
static size_t n_inputs;

static void remember_input(const struct stat *st)
{
    for (size_t k = 0; k < n_inputs; ++k)
        if (inputs[k].dev == st->st_dev && inputs[k].ino == st->st_ino)
            return;
    if (n_inputs < MAX_INPUTS) {
        inputs[n_inputs].dev = st->st_dev;
        inputs[n_inputs].ino = st->st_ino;
        ++n_inputs;
    }
}

bool hs_is_input_file(const char *path)
{
    struct stat st;
    if (stat(path, &st) != 0)
        return false;
    for (size_t k = 0; k < n_inputs; ++k)
        if (inputs[k].dev == st.st_dev && inputs[k].ino == st.st_ino)
            return true;
    return false;
}

hs_status hs_input_file_check(const char *path, hs_error *err)
{
    struct stat st;
    if (path[0] == '\0')
        return hs_fail(err, HS_EINPUT, "an empty file name");
    if (stat(path, &st) != 0)
        return hs_fail(err, HS_EINPUT, "%s: cannot open: %s", path, strerror(errno));
    if (S_ISDIR(st.st_mode))
        return hs_fail(err, HS_EINPUT, "%s: is a folder, expected a file", path);
    if (!S_ISREG(st.st_mode))
        return hs_fail(err, HS_EINPUT, "%s: not a regular file (a device or pipe?)", path);
    remember_input(&st);
    return HS_OK;
}

hs_status hs_lines_open(hs_lines *r, const char *path, hs_error *err)
{
    r->file = NULL;
    r->line = 0;
    r->text[0] = '\0';
    snprintf(r->path, sizeof r->path, "%s", path);
    hs_status st = hs_input_file_check(path, err);
    if (st != HS_OK)
        return st;
    r->file = fopen(path, "r");
    if (!r->file)
        return hs_fail(err, HS_EINPUT, "%s: cannot open: %s", path, strerror(errno));
    return HS_OK;
}

int hs_lines_next(hs_lines *r, hs_error *err)
{
    if (!r->file)
        return 0;
    size_t n = 0;
    bool nul = false;
    int c;
    while ((c = getc_unlocked(r->file)) != EOF && c != '\n') {
        if (n == HS_LINE_MAX - 2) {
            hs_fail(err, HS_EINPUT, "%s:%d: line longer than %d characters", r->path, r->line + 1,
                    HS_LINE_MAX - 2);
            return -1;
        }
        nul |= c == '\0';
        r->text[n++] = (char)c;
    }
    r->text[n] = '\0';
    if (ferror(r->file)) {
        hs_fail(err, HS_EINPUT, "%s:%d: cannot read: %s", r->path, r->line + 1, strerror(errno));
        return -1;
    }
    if (c == EOF && n == 0)
        return 0;
    ++r->line;
    if (nul) {
        hs_fail(err, HS_EINPUT, "%s:%d: a NUL byte in the line (not a text file?)", r->path,
                r->line);
        return -1;
    }
    if (n > 0 && r->text[n - 1] == '\r')
        r->text[n - 1] = '\0';
    return 1;
}

void hs_lines_close(hs_lines *r)
{
    if (r->file)
        fclose(r->file);
    r->file = NULL;
}
