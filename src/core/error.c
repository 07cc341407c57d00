/* Error values: see include/hotspot/error.h. */
#include "hotspot/error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

hs_status hs_fail(hs_error *err, hs_status status, const char *fmt, ...)
{
    if (err) {
        err->status = status;
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
    }
    return status;
}

hs_status hs_wrap(hs_error *err, const char *fmt, ...)
{
    if (!err)
        return HS_ERUN;
    char prefix[HS_ERROR_MSG];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(prefix, sizeof prefix, fmt, ap);
    va_end(ap);
    char old[HS_ERROR_MSG];
    memcpy(old, err->msg, sizeof old);
    snprintf(err->msg, sizeof err->msg, "%s: %s", prefix, old);
    return err->status;
}
