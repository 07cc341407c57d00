/* All-or-nothing output sets: see include/hotspot/io/outputs.h. */
#include "hotspot/io/outputs.h"

#include "hotspot/textfile.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

void hs_outputs_init(hs_outputs *o)
{
    o->n = 0;
}

const char *hs_outputs_add(hs_outputs *o, const char *final_path)
{
    if (o->n == HS_MAX_OUTPUTS)
        return NULL;
    snprintf(o->final[o->n], sizeof o->final[o->n], "%s", final_path);
    snprintf(o->temp[o->n], sizeof o->temp[o->n], "%s.part%ld", final_path, (long)getpid());
    return o->temp[o->n++];
}

hs_status hs_outputs_commit(hs_outputs *o, hs_error *err)
{
    for (size_t k = 0; k < o->n; ++k)
        if (hs_is_input_file(o->final[k])) {
            hs_fail(err, HS_EINPUT, "%s: is one of this command's inputs; not replaced (choose "
                    "another output name)", o->final[k]);
            hs_outputs_abort(o);
            return HS_EINPUT;
        }
    for (size_t k = 0; k < o->n; ++k)
        if (rename(o->temp[k], o->final[k]) != 0) {
            hs_fail(err, HS_ERUN, "%s: cannot move into place: %s", o->final[k], strerror(errno));
            for (size_t q = k; q < o->n; ++q)
                unlink(o->temp[q]);
            return HS_ERUN;
        }
    o->n = 0;
    return HS_OK;
}

void hs_outputs_abort(hs_outputs *o)
{
    for (size_t k = 0; k < o->n; ++k)
        unlink(o->temp[k]);
    o->n = 0;
}

hs_status hs_write_text(const char *path, const char *text, hs_error *err)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return hs_fail(err, HS_ERUN, "%s: cannot write: %s", path, strerror(errno));
    fputs(text, f);
    if (fclose(f) != 0)
        return hs_fail(err, HS_ERUN, "%s: write failed: %s", path, strerror(errno));
    return HS_OK;
}
