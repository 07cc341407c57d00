/* Temperature histograms of the shocked material and the metrics read from
 * them (DESIGN §9): bulk temperature at the main peak (bulk.c), hot-spot potency
 * sum A T and its excess form sum A (T - T_bulk), band potencies, the split of
 * the excess heat between plastic work and viscous heating; and the
 * 1-Wasserstein distance between two histograms (Villani 2009, eq. (6.3) in
 * one dimension: W1 = integral |F_a - F_b| dT). Binning by GSL's
 * gsl_histogram over arrays this module owns. */
#include <gsl/gsl_histogram.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "hotspot/reduce.h"

/* More bins than this means a broken temperature field, not a histogram. */
enum { HS_HISTOGRAM_MAX_BINS = 10000000 };

void hs_reduce_options_default(hs_reduce_options *o)
{
    *o = (hs_reduce_options){.bin_width = 8.5,
                             .threshold_offset = 50.0,
                             .n_bands = 3,
                             .band_lo = {400.0, 600.0, 1000.0},
                             .band_hi = {600.0, 1000.0, INFINITY},
                             .subgrid_resolve = NAN};
}

#define HS_BANDS_ACCEPTED                                                                          \
    "accepted: bands [lo, hi) K with finite lo < hi (hi may be inf), sorted ascending, "           \
    "not overlapping"

hs_status hs_reduce_options_check(const hs_reduce_options *o, hs_error *err)
{
    if (!(o->bin_width > 0.0) || !isfinite(o->bin_width))
        return hs_fail(err, HS_EINPUT, "reduce: bin_width = %g K; accepted: finite and > 0 K",
                       o->bin_width);
    if (!isfinite(o->threshold_offset))
        return hs_fail(err, HS_EINPUT, "reduce: threshold_offset = %g K; accepted: finite K",
                       o->threshold_offset);
    if (o->n_bands > HS_MAX_BANDS)
        return hs_fail(err, HS_EINPUT, "reduce: %zu bands; accepted: at most %d", o->n_bands,
                       (int)HS_MAX_BANDS);
    for (size_t b = 0; b < o->n_bands; ++b) {
        const double lo = o->band_lo[b], hi = o->band_hi[b];
        if (!isfinite(lo) || !(lo < hi))
            return hs_fail(err, HS_EINPUT,
                           "reduce: band %zu of %zu [%g, %g) K is empty or reversed; %s", b + 1,
                           o->n_bands, lo, hi, HS_BANDS_ACCEPTED);
        if (b > 0 && lo < o->band_hi[b - 1])
            return hs_fail(err, HS_EINPUT,
                           "reduce: band %zu of %zu [%g, %g) K overlaps or precedes band %zu "
                           "[%g, %g) K; %s",
                           b + 1, o->n_bands, lo, hi, b, o->band_lo[b - 1], o->band_hi[b - 1],
                           HS_BANDS_ACCEPTED);
    }
    return HS_OK;
}

hs_status hs_snapshot_view_check(const hs_snapshot_view *s, hs_error *err)
{
    const char *missing = !s->temperature     ? "temperature"
                          : !s->void_fraction ? "void_fraction"
                          : !s->density       ? "density"
                          : !s->shocked       ? "shocked"
                                              : NULL;
    if (missing && s->nx * s->ny > 0)
        return hs_fail(err, HS_EINPUT, "reduce: snapshot has no %s field", missing);
    if (!(s->dx > 0.0) || !isfinite(s->dx))
        return hs_fail(err, HS_EINPUT, "reduce: dx = %g m; accepted: finite and > 0", s->dx);
    if (s->ny != 0 && s->nx > (size_t)INT32_MAX / s->ny)
        return hs_fail(err, HS_EINPUT, "reduce: %zu x %zu cells; accepted: at most %d in all",
                       s->nx, s->ny, (int)INT32_MAX);
    return HS_OK;
}

void hs_histogram_free(hs_histogram *h)
{
    free(h->T_lo);
    free(h->area);
    free(h->area_subgrid);
    *h = (hs_histogram){0};
}

hs_status hs_histogram_build(hs_histogram *h, const hs_snapshot_view *s, double bin_width,
                             hs_error *err)
{
    return hs_histogram_build_at(h, s, bin_width, 0.0, err);
}

hs_status hs_histogram_build_at(hs_histogram *h, const hs_snapshot_view *s, double bin_width,
                                double origin, hs_error *err)
{
    *h = (hs_histogram){.bin_width = bin_width};
    hs_status st = hs_snapshot_view_check(s, err);
    if (st)
        return st;
    if (!(bin_width > 0.0) || !isfinite(bin_width))
        return hs_fail(err, HS_EINPUT, "histogram: bin_width = %g K; accepted: finite and > 0 K",
                       bin_width);
    if (!isfinite(origin))
        return hs_fail(err, HS_EINPUT, "histogram: bin origin = %g K; accepted: finite K", origin);
    const size_t ncell = hs_view_cells(s);
    double tmin = INFINITY, tmax = -INFINITY;
    for (size_t k = 0; k < ncell; ++k) {
        if (!hs_cell_counts(s, k))
            continue;
        const double T = s->temperature[k];
        if (!isfinite(T))
            return hs_fail(err, HS_EINPUT, "histogram: temperature %g K at cell (i=%zu, j=%zu)", T,
                           k % s->nx, k / s->nx);
        tmin = fmin(tmin, T);
        tmax = fmax(tmax, T);
    }
    if (tmin > tmax)
        return HS_OK; /* nothing shocked */

    /* [lo, lo + n bw) holds [tmin, tmax]: gsl bins are half open. */
    double lo = origin + floor((tmin - origin) / bin_width) * bin_width;
    if (lo > tmin)
        lo -= bin_width;
    const double nbins = floor((tmax - lo) / bin_width) + 1.0;
    if (nbins >= HS_HISTOGRAM_MAX_BINS)
        return hs_fail(err, HS_EINPUT,
                       "histogram: temperatures %g..%g K need %.0f bins of %g K; at most %d", tmin,
                       tmax, nbins, bin_width, (int)HS_HISTOGRAM_MAX_BINS);
    size_t n = (size_t)nbins;
    if (!(lo + (double)n * bin_width > tmax))
        ++n;

    double *edge = malloc((n + 1) * sizeof *edge);
    double *weight = calloc(2 * n, sizeof *weight);
    if (!edge || !weight) {
        free(edge);
        free(weight);
        return hs_fail(err, HS_ERUN, "histogram: out of memory for %zu bins", n);
    }
    gsl_histogram by_area = {.n = n, .range = edge, .bin = weight};
    gsl_histogram by_mass = {.n = n, .range = edge, .bin = weight + n};
    gsl_histogram_set_ranges_uniform(&by_area, lo, lo + (double)n * bin_width);

    const double dx2 = s->dx * s->dx;
    for (size_t k = 0; k < ncell; ++k) {
        if (!hs_cell_counts(s, k))
            continue;
        const double a = (1.0 - s->void_fraction[k]) * dx2, m = s->density[k] * dx2;
        if (gsl_histogram_accumulate(&by_area, s->temperature[k], a) ||
            gsl_histogram_accumulate(&by_mass, s->temperature[k], m)) {
            hs_fail(err, HS_ERUN, "histogram: %g K fell outside [%g, %g) K", s->temperature[k],
                    edge[0], edge[n]);
            free(edge);
            free(weight);
            return HS_ERUN;
        }
        h->area_total += a;
        h->mass_total += m;
    }
    h->n = n;
    h->T_lo = edge;
    h->T_hi = edge + 1;
    h->area = weight;
    h->mass = weight + n;
    return HS_OK;
}

/* The area-normalised CDF of a histogram, linear within bins, read at
 * increasing temperatures. */
typedef struct {
    const hs_histogram *h;
    double total;
    size_t k;     /* first bin not wholly below the last T read */
    double below; /* area of bins 0..k-1 */
} hs_cdf_cursor;

static double cdf_at(hs_cdf_cursor *c, double T)
{
    const hs_histogram *h = c->h;
    while (c->k < h->n && T >= h->T_hi[c->k])
        c->below += h->area[c->k++];
    double F = c->below;
    if (c->k < h->n && T > h->T_lo[c->k])
        F += h->area[c->k] * (T - h->T_lo[c->k]) / (h->T_hi[c->k] - h->T_lo[c->k]);
    return F / c->total;
}

static double hist_total(const hs_histogram *h)
{
    double t = 0.0;
    for (size_t k = 0; k < h->n; ++k)
        t += h->area[k];
    return t;
}

/* Edge e of h's n + 1 edges; +inf past the last. */
static inline double edge_at(const hs_histogram *h, size_t e)
{
    return e > h->n ? INFINITY : e == 0 ? h->T_lo[0] : h->T_hi[e - 1];
}

double hs_histogram_wasserstein1(const hs_histogram *a, const hs_histogram *b)
{
    hs_cdf_cursor ca = {a, hist_total(a), 0, 0.0}, cb = {b, hist_total(b), 0, 0.0};
    if (a->n == 0 || b->n == 0 || !(ca.total > 0.0) || !(cb.total > 0.0))
        return NAN;
    /* Both CDFs are linear between consecutive edges of either histogram, so
     * |F_a - F_b| integrates exactly on the merged edges (split at a sign
     * change); outside the merged range both are 0 or both 1. */
    size_t ea = 0, eb = 0;
    double T0 = fmin(edge_at(a, 0), edge_at(b, 0)), d0 = 0.0, w = 0.0;
    while (ea <= a->n || eb <= b->n) {
        const double T = fmin(edge_at(a, ea), edge_at(b, eb));
        ea += edge_at(a, ea) == T;
        eb += edge_at(b, eb) == T;
        const double d = cdf_at(&ca, T) - cdf_at(&cb, T), L = T - T0;
        if (d0 * d >= 0.0)
            w += 0.5 * L * (fabs(d0) + fabs(d));
        else
            w += 0.5 * L * (d0 * d0 + d * d) / (fabs(d0) + fabs(d));
        T0 = T;
        d0 = d;
    }
    return w;
}

static void sums(hs_metrics *m, const hs_snapshot_view *s, size_t k0, size_t k1);

hs_status hs_metrics_compute(hs_metrics *m, const hs_snapshot_view *s, const hs_histogram *h,
                             const hs_reduce_options *o, hs_error *err)
{
    *m = (hs_metrics){.bulk_T = NAN,
                      .bulk_T_bin = NAN,
                      .bulk_bandwidth = NAN,
                      .threshold = NAN,
                      .at_minus.threshold = NAN,
                      .at_plus.threshold = NAN,
                      .mean_T = NAN};
    hs_status st = hs_reduce_options_check(o, err);
    if (st || (st = hs_snapshot_view_check(s, err)))
        return st;
    m->n_bands = o->n_bands;
    for (size_t b = 0; b < o->n_bands; ++b)
        m->band[b] = (hs_band){o->band_lo[b], o->band_hi[b], 0.0, 0.0};
    /* The main peak: the first highest area bin (a tie goes to the lower
     * T), for reference; the bulk is the distribution's mode near it */
    size_t peak = 0;
    for (size_t k = 1; k < h->n; ++k)
        if (h->area[k] > h->area[peak])
            peak = k;
    if (h->n > 0)
        m->bulk_T_bin = 0.5 * (h->T_lo[peak] + h->T_hi[peak]);
    if ((st = hs_bulk_temperature(s, m->bulk_T_bin, h->bin_width, &m->bulk_T, &m->bulk_bandwidth,
                                  m->quantile_T, err)))
        return st;
    m->threshold = m->bulk_T + o->threshold_offset;
    for (size_t b = 0; b < HS_EXCESS_BANDS; ++b)
        m->excess_band[b] = (hs_band){m->bulk_T + HS_EXCESS_BAND_K[b],
                                      m->bulk_T + HS_EXCESS_BAND_K[b + 1], 0.0, 0.0};
    m->at_minus.threshold = m->threshold - HS_THRESHOLD_DELTA;
    m->at_plus.threshold = m->threshold + HS_THRESHOLD_DELTA;

    sums(m, s, 0, hs_view_cells(s));
    return HS_OK;
}

void hs_metrics_part(hs_metrics *part, const hs_metrics *whole, const hs_snapshot_view *s,
                     size_t k0, size_t k1)
{
    *part = *whole;
    part->at_minus.hot_area = part->at_minus.potency = 0.0;
    part->at_plus.hot_area = part->at_plus.potency = 0.0;
    part->hot_area = part->potency = part->excess_potency = 0.0;
    part->heat_plastic = part->heat_viscous = 0.0;
    part->shocked_area = part->shocked_mass = 0.0;
    part->mean_T = NAN;
    for (size_t b = 0; b < part->n_bands; ++b)
        part->band[b].area = part->band[b].potency = 0.0;
    for (size_t b = 0; b < HS_EXCESS_BANDS; ++b)
        part->excess_band[b].area = part->excess_band[b].potency = 0.0;
    sums(part, s, k0, k1 < hs_view_cells(s) ? k1 : hs_view_cells(s));
}

/* The sums of m (its thresholds and bands set) over cells [k0, k1). */
static void sums(hs_metrics *m, const hs_snapshot_view *s, size_t k0, size_t k1)
{
    const double dx2 = s->dx * s->dx;
    double sum_aT = 0.0;
    for (size_t k = k0; k < k1; ++k) {
        if (!hs_cell_counts(s, k))
            continue;
        const double T = s->temperature[k];
        const double a = (1.0 - s->void_fraction[k]) * dx2, mass = s->density[k] * dx2;
        m->shocked_area += a;
        m->shocked_mass += mass;
        sum_aT += a * T;
        for (size_t b = 0; b < m->n_bands; ++b)
            if (m->band[b].lo <= T && T < m->band[b].hi) {
                m->band[b].area += a;
                m->band[b].potency += a * T;
            }
        for (size_t b = 0; b < HS_EXCESS_BANDS; ++b)
            if (m->excess_band[b].lo <= T && T < m->excess_band[b].hi) {
                m->excess_band[b].area += a;
                m->excess_band[b].potency += a * T;
            }
        if (T >= m->at_minus.threshold) {
            m->at_minus.hot_area += a;
            m->at_minus.potency += a * T;
        }
        if (T >= m->at_plus.threshold) {
            m->at_plus.hot_area += a;
            m->at_plus.potency += a * T;
        }
        if (!(T >= m->threshold))
            continue;
        m->hot_area += a;
        m->potency += a * T;
        m->excess_potency += a * (T - m->bulk_T);
        if (s->heat_plastic)
            m->heat_plastic += mass * s->heat_plastic[k];
        if (s->heat_viscous)
            m->heat_viscous += mass * s->heat_viscous[k];
    }
    if (m->shocked_area > 0.0)
        m->mean_T = sum_aT / m->shocked_area;
    const double heat = m->heat_plastic + m->heat_viscous;
    m->plastic_fraction = heat != 0.0 ? m->heat_plastic / heat : NAN;
    m->viscous_fraction = heat != 0.0 ? m->heat_viscous / heat : NAN;
}
