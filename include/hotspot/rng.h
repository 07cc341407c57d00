/* The random number state: explicit, seeded, never global (GSL's MT19937). */
#ifndef HOTSPOT_RNG_H
#define HOTSPOT_RNG_H

#include <gsl/gsl_rng.h>

/* A Mersenne Twister seeded with seed; NULL if out of memory. */
gsl_rng *hs_rng_new(unsigned long seed);

#endif
