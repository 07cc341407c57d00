/* Statistics of a placed set of pores: the size histogram against the
 * target distribution (log-spaced bins, expected counts from the truncated
 * CDF), the Kolmogorov-Smirnov distance, and nearest-gap quantiles (GSL). */
#include <gsl/gsl_histogram.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hotspot/microstructure.h"

void hs_micro_statistics(const hs_distribution *dist, const hs_pore *pores, size_t n,
                         const double *nearest_gap, hs_micro_stats *s)
{
    hs_apollonius_stats graph = s->graph;
    memset(s, 0, sizeof *s);
    s->graph = graph;
    if (n == 0)
        return;
    double *d = malloc(n * sizeof *d);
    for (size_t k = 0; k < n; ++k)
        d[k] = 2.0 * pores[k].r;
    gsl_sort(d, 1, n);
    double lo = d[0], hi = d[n - 1];
    if (dist && dist->lo > 0.0)
        lo = fmin(lo, dist->lo);
    if (dist && isfinite(dist->hi))
        hi = fmax(hi, dist->hi);
    if (!(hi > lo)) {
        lo *= 0.9;
        hi *= 1.1;
    }
    s->n_bins = HS_SIZE_BINS;
    gsl_histogram *h = gsl_histogram_alloc(s->n_bins);
    double edges[HS_SIZE_BINS + 1];
    for (size_t b = 0; b <= s->n_bins; ++b)
        edges[b] = lo * pow(hi / lo, (double)b / (double)s->n_bins);
    edges[s->n_bins] = nextafter(hi, INFINITY);
    gsl_histogram_set_ranges(h, edges, s->n_bins + 1);
    for (size_t k = 0; k < n; ++k)
        gsl_histogram_increment(h, d[k]);
    for (size_t b = 0; b < s->n_bins; ++b) {
        gsl_histogram_get_range(h, b, &s->bin_lo[b], &s->bin_hi[b]);
        s->count[b] = gsl_histogram_get(h, b);
        s->expected[b] = dist ? (double)n * hs_dist_mass(dist, s->bin_lo[b], s->bin_hi[b]) : 0.0;
    }
    gsl_histogram_free(h);
    if (dist) {
        double D = 0.0;
        for (size_t k = 0; k < n; ++k) {
            const double F = hs_dist_cdf(dist, d[k]);
            D = fmax(D, fmax(F - (double)k / (double)n, (double)(k + 1) / (double)n - F));
        }
        s->ks_distance = D;
    }
    free(d);

    double *g = malloc(n * sizeof *g);
    size_t m = 0;
    for (size_t k = 0; k < n; ++k)
        if (nearest_gap && isfinite(nearest_gap[k]))
            g[m++] = nearest_gap[k];
    if (m > 0) {
        gsl_sort(g, 1, m);
        s->gap_min = g[0];
        s->gap_p10 = gsl_stats_quantile_from_sorted_data(g, 1, m, 0.10);
        s->gap_median = gsl_stats_median_from_sorted_data(g, 1, m);
        s->gap_p90 = gsl_stats_quantile_from_sorted_data(g, 1, m, 0.90);
        s->gap_mean = gsl_stats_mean(g, 1, m);
    }
    free(g);
}
