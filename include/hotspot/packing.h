/* Packing non-overlapping circular pores into the slab (DESIGN §6): random
 * sequential addition, largest first, periodic in x (or walled), contained
 * in y, with a minimum surface gap; deterministic for a seed; jamming is
 * reported, never looped on. */
#ifndef HOTSPOT_PACKING_H
#define HOTSPOT_PACKING_H

#include <gsl/gsl_rng.h>
#include <stddef.h>

#include "hotspot/distribution.h"
#include "hotspot/error.h"

typedef struct {
    double x, y, r; /* m */
} hs_pore;
_Static_assert(sizeof(hs_pore) == 3 * sizeof(double), "pores travel as (x, y, r) rows");

typedef struct {
    double width, height; /* m */
    int periodic_x;       /* 1: x wraps; 0: pores are contained in x as well */
    double min_gap;       /* m */
    size_t max_trials;    /* positions tried per pore before declaring a jam */
} hs_pack_params;

typedef struct {
    hs_pore *pores; /* largest first */
    size_t n;
    size_t trials;   /* positions tried in all */
    size_t rejected; /* of which overlapped */
} hs_packing;

typedef struct {
    double area_target;    /* porosity x slab area, m^2 */
    double area_sampled;   /* sum of pi d^2 / 4 */
    double tolerance_area; /* one smallest pore: |target - sampled| < this */
    size_t fill_pores;     /* drawn conditioned on the remaining deficit */
} hs_sample_stats;

/* Diameters (descending) whose total area meets target_area to within one
 * smallest pore: draws from dist until the next would overshoot, then fills
 * the deficit with draws conditioned on fitting it (exact inverse CDF). */
hs_status hs_sample_diameters(const hs_distribution *dist, double target_area, gsl_rng *rng,
                              double **diameters, size_t *n, hs_sample_stats *stats, hs_error *err);

/* Place diameters (descending) by random sequential addition. */
hs_status hs_pack(const hs_pack_params *p, const double *diameters, size_t n, gsl_rng *rng,
                  hs_packing *out, hs_error *err);

void hs_packing_free(hs_packing *p);

#endif
