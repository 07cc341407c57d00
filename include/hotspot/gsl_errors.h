/* GSL's errors as hotspot's (issue 15): GSL's default handler aborts the
 * program. hs_gsl_errors_install replaces it, once at start-up, with one
 * that records the first error (per thread) and lets the GSL call return
 * its error code; the stage that called GSL then takes the record as an
 * hs_error with hs_gsl_error_take. */
#ifndef HOTSPOT_GSL_ERRORS_H
#define HOTSPOT_GSL_ERRORS_H

#include <stdbool.h>

#include "hotspot/error.h"

void hs_gsl_errors_install(void);
/* If GSL reported an error on this thread since the last take: fill err
 * with "where: GSL: reason (file:line)" (status HS_ERUN), clear the record
 * and return true. */
bool hs_gsl_error_take(hs_error *err, const char *where);

#endif
