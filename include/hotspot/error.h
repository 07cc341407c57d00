/* Errors as values (GSL's GSL_ERROR style): library functions return an
 * hs_status and fill an hs_error with a one-line message that names what was
 * wrong and where (file, line, key, accepted range). Only the CLI prints it
 * and exits. */
#ifndef HOTSPOT_ERROR_H
#define HOTSPOT_ERROR_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    HS_OK = 0,
    HS_ERUN = 1,   /* a run failed: I/O, jamming, guard, library failure */
    HS_EINPUT = 2, /* bad input: config, distribution, CLI arguments */
    HS_ESTOPPED = 3, /* stopped by SIGINT/SIGTERM/SIGHUP at the end of a step, checkpoint written */
} hs_status;

enum { HS_ERROR_MSG = 512 };

typedef struct {
    hs_status status;
    char msg[HS_ERROR_MSG];
} hs_error;

/* Record a status and a printf-style message; returns the status so that a
 * caller can write `return hs_fail(err, HS_EINPUT, "...")`. err may be NULL. */
hs_status hs_fail(hs_error *err, hs_status status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Prefix the existing message with context ("pack: ..."). */
hs_status hs_wrap(hs_error *err, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

#ifdef __cplusplus
}
#endif
#endif
