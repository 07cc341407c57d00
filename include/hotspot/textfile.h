/* Reading the text files a user hands us (configurations, distributions,
 * pore lists): only regular files are opened (a folder or a device such as
 * /dev/urandom is refused), and lines are read whole, up to HS_LINE_MAX - 2
 * characters: a longer line, or one holding a NUL byte, is refused with its
 * line number, never split into pieces that would each be parsed. */
#ifndef HOTSPOT_TEXTFILE_H
#define HOTSPOT_TEXTFILE_H

#include <stdbool.h>
#include <stdio.h>

#include "hotspot/error.h"
#include "hotspot/keys.h"

enum { HS_LINE_MAX = 4096 };

typedef struct {
    FILE *file;
    char path[HS_PATH_MAX];
    int line;               /* of the last line read, from 1 */
    char text[HS_LINE_MAX]; /* the last line read, its newline removed */
} hs_lines;

/* Open path for reading: HS_EINPUT with one line when it cannot be opened or
 * is not a regular file. */
hs_status hs_lines_open(hs_lines *r, const char *path, hs_error *err);
/* The next line into r->text: 1 when read, 0 at the end of the file, -1 on
 * an error (line too long, a NUL byte, a read error), described in err. */
int hs_lines_next(hs_lines *r, hs_error *err);
void hs_lines_close(hs_lines *r);

/* Check that path names a regular file that can be read (what
 * hs_lines_open checks, for readers that open files themselves). */
hs_status hs_input_file_check(const char *path, hs_error *err);

/* Whether path is one of the files that passed hs_input_file_check (the
 * same file, by device and inode): outputs must not replace their inputs. */
bool hs_is_input_file(const char *path);

#endif
