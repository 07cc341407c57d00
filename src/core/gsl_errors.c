/* See include/hotspot/gsl_errors.h. */
#include "hotspot/gsl_errors.h"

#include <gsl/gsl_errno.h>
#include <stdio.h>

static _Thread_local struct {
    bool set;
    int code;
    char text[256];
} pending;

static void record(const char *reason, const char *file, int line, int code)
{
    if (pending.set)
        return; /* keep the first: later ones usually follow from it */
    pending.set = true;
    pending.code = code;
    snprintf(pending.text, sizeof pending.text, "%s (%s:%d)", reason, file, line);
}

void hs_gsl_errors_install(void)
{
    gsl_set_error_handler(record);
}

bool hs_gsl_error_take(hs_error *err, const char *where)
{
    if (!pending.set)
        return false;
    pending.set = false;
    hs_fail(err, HS_ERUN, "%s: GSL: %s", where, pending.text);
    return true;
}
