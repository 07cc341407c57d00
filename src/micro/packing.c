/* Random sequential addition of pores, largest first (DESIGN §6).
 *
 * Sizes first: diameters are drawn until the next would overshoot the target
 * pore area, then the remaining deficit D is filled by draws conditioned on
 * d <= sqrt(4 D / pi) (exact, by the inverse CDF on that range) until D is
 * under one smallest pore. Then places: each pore tries uniform positions
 * until one keeps min_gap to every placed pore (spatial hash) or max_trials
 * run out, which is a jam and an error. Everything is drawn from the one
 * seeded stream, so a seed fixes the packing. */
#include "hotspot/packing.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>

#include "hotspot/spatial_hash.h"

static int descending(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x < y) - (x > y);
}

static double disk_area(double d)
{
    return 0.25 * M_PI * d * d;
}

/* Append to a growing array; false when out of memory. */
static bool push(double **d, size_t *count, size_t *cap, double x)
{
    if (*count == *cap) {
        double *grown = realloc(*d, 2 * *cap * sizeof **d);
        if (!grown)
            return false;
        *d = grown;
        *cap *= 2;
    }
    (*d)[(*count)++] = x;
    return true;
}

hs_status hs_sample_diameters(const hs_distribution *dist, double target_area, gsl_rng *rng,
                              double **diameters, size_t *n, hs_sample_stats *stats, hs_error *err)
{
    size_t cap = 1024, count = 0;
    double *d = malloc(cap * sizeof *d);
    if (!d)
        return hs_fail(err, HS_ERUN, "sample: out of memory");
    double sum = 0.0, smallest = INFINITY;
    for (;;) {
        const double x = hs_dist_sample(dist, rng);
        smallest = fmin(smallest, x);
        if (sum + disk_area(x) > target_area)
            break;
        if (!push(&d, &count, &cap, x)) {
            free(d);
            return hs_fail(err, HS_ERUN, "sample: out of memory at %zu pores", count);
        }
        sum += disk_area(x);
    }
    const double support_min = hs_dist_support_min(dist);
    const double d_tol = support_min > 0.0 ? support_min : smallest;
    const double tol = disk_area(d_tol);
    size_t fill = 0;
    for (;;) {
        const double deficit = target_area - sum;
        if (deficit < tol)
            break;
        const double d_fit = sqrt(4.0 * deficit / M_PI);
        if (!(hs_dist_mass(dist, 0.0, d_fit) > 0.0))
            break;
        const double x = hs_dist_sample_range(dist, 0.0, d_fit, rng);
        if (!push(&d, &count, &cap, x)) {
            free(d);
            return hs_fail(err, HS_ERUN, "sample: out of memory at %zu pores", count);
        }
        sum += disk_area(x);
        ++fill;
    }
    if (count == 0) {
        free(d);
        return hs_fail(err, HS_EINPUT,
                       "the target pore area %.4g m^2 is smaller than one pore of the "
                       "distribution (%.4g m^2): raise [pores] porosity or the slab size",
                       target_area, tol);
    }
    qsort(d, count, sizeof *d, descending);
    *diameters = d;
    *n = count;
    if (stats) {
        stats->area_target = target_area;
        stats->area_sampled = sum;
        stats->tolerance_area = tol;
        stats->fill_pores = fill;
    }
    return HS_OK;
}

hs_status hs_pack(const hs_pack_params *p, const double *diameters, size_t n, gsl_rng *rng,
                  hs_packing *out, hs_error *err)
{
    out->pores = NULL;
    out->n = 0;
    out->trials = 0;
    out->rejected = 0;
    if (n > UINT32_MAX - 1)
        return hs_fail(err, HS_EINPUT, "pack: %zu pores is beyond this build's limit", n);
    const double reach_x = p->periodic_x ? 0.0 : 1.0;
    for (size_t k = 0; k < n; ++k) {
        const double d = diameters[k];
        if (k > 0 && d > diameters[k - 1])
            return hs_fail(err, HS_ERUN, "pack: diameters must come largest first");
        if (d + p->min_gap > p->height || d + p->min_gap > p->width)
            return hs_fail(err, HS_EINPUT, "pack: a pore of %g m does not fit the %g x %g m slab",
                           d, p->width, p->height);
    }
    hs_pore *pores = calloc(n ? n : 1, sizeof *pores);
    if (!pores)
        return hs_fail(err, HS_ERUN, "pack: out of memory for %zu pores", n);
    hs_spatial_hash hash;
    if (hs_hash_init(&hash, pores, n, n ? diameters[n - 1] : 1.0, p->width, p->periodic_x)) {
        free(pores);
        return hs_fail(err, HS_ERUN, "pack: out of memory for the spatial hash");
    }
    const double slab_area = p->width * p->height;
    double placed_area = 0.0;
    hs_status st = HS_OK;
    for (size_t k = 0; k < n; ++k) {
        const double r = 0.5 * diameters[k];
        const double x_lo = reach_x * r, x_span = p->width - 2.0 * reach_x * r;
        const double y_lo = r, y_span = p->height - 2.0 * r;
        bool placed = false;
        for (size_t t = 0; t < p->max_trials && !placed; ++t) {
            const double x = x_lo + x_span * gsl_rng_uniform(rng);
            const double y = y_lo + y_span * gsl_rng_uniform(rng);
            ++out->trials;
            if (hs_hash_overlaps(&hash, x, y, r, p->min_gap)) {
                ++out->rejected;
                continue;
            }
            pores[k] = (hs_pore){x, y, r};
            hs_hash_insert(&hash, k);
            placed_area += M_PI * r * r;
            placed = true;
        }
        if (!placed) {
            double total = 0.0;
            for (size_t q = 0; q < n; ++q)
                total += disk_area(diameters[q]);
            st = hs_fail(err, HS_EINPUT,
                         "pack: jammed: pore %zu of %zu (d = %.4g m) found no place in %zu "
                         "tries at porosity %.4f of the %.4f asked; lower [pores] porosity, "
                         "min_gap or d_max",
                         k + 1, n, diameters[k], p->max_trials, placed_area / slab_area,
                         total / slab_area);
            break;
        }
    }
    hs_hash_free(&hash);
    if (st != HS_OK) {
        free(pores);
        return st;
    }
    out->pores = pores;
    out->n = n;
    return HS_OK;
}

void hs_packing_free(hs_packing *p)
{
    free(p->pores);
    p->pores = NULL;
    p->n = 0;
}
