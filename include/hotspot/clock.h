/* Wall-clock seconds for stage timings in reports. */
#ifndef HOTSPOT_CLOCK_H
#define HOTSPOT_CLOCK_H

#include <time.h>

static inline double hs_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

#endif
