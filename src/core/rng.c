/* Seeded random streams: one gsl_rng per consumer, passed explicitly. */
#include "hotspot/rng.h"

gsl_rng *hs_rng_new(unsigned long seed)
{
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    if (r)
        gsl_rng_set(r, seed);
    return r;
}
