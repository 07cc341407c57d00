/* What the fuzz targets share: the input written to a file of this
 * process's own (the readers take paths, and refuse anything but regular
 * files), and GSL's errors recorded instead of aborting, as in the
 * program. */
#ifndef HOTSPOT_FUZZ_COMMON_H
#define HOTSPOT_FUZZ_COMMON_H

#include <stdint.h>
#include <stdio.h>
#include <unistd.h>

#include "hotspot/gsl_errors.h"

static inline const char *fuzz_file(const uint8_t *data, size_t size, const char *suffix)
{
    static char path[64];
    snprintf(path, sizeof path, "/tmp/hotspot-fuzz-%ld%s", (long)getpid(), suffix);
    FILE *f = fopen(path, "wb");
    if (!f)
        return NULL;
    fwrite(data, 1, size, f);
    fclose(f);
    return path;
}

static inline void fuzz_init(void)
{
    static int done;
    if (!done) {
        hs_gsl_errors_install();
        done = 1;
    }
}

#endif
