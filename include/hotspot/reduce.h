/* Reduction of one snapshot (DESIGN §9): temperature histograms of the
 * shocked material, hot-spot potency and band metrics, connected hot spots
 * and their sizes, the 1-Wasserstein distance between two histograms, and the
 * report writers of DESIGN §10. Pure computation on cell arrays; reading the
 * snapshot from HDF5 is the caller's.
 *
 * A cell counts only if it is material (1 - void > HS_MATERIAL_MIN) and
 * shocked (shocked > HS_SHOCKED_MIN); it then weighs a = (1 - void) dx^2 of
 * material area and m = density dx^2 of mass (per unit depth). Void and
 * unshocked material are excluded everywhere. */
#ifndef HOTSPOT_REDUCE_H
#define HOTSPOT_REDUCE_H

#include <stdbool.h>
#include <stddef.h>
#include <math.h>
#include <stdint.h>

#include <cjson/cJSON.h>

#include "hotspot/error.h"

#define HS_MATERIAL_MIN 1e-6
#define HS_SHOCKED_MIN 0.5

/* A borrowed view of one snapshot: square cells, row-major [ny][nx], cell
 * (i, j) at index j nx + i, centre ((i + 1/2) dx, (j + 1/2) dx). */
typedef struct {
    size_t nx, ny;
    double dx;                                 /* m */
    bool periodic_x;                           /* the slab is periodic across x (labelling wraps) */
    const double *temperature;                 /* K */
    const double *void_fraction;               /* 0..1; material fraction phi = 1 - void */
    const double *density;                     /* mixture density m/V, kg/m^3 */
    const double *shocked;                     /* 0..1 */
    const double *heat_plastic, *heat_viscous; /* J/kg; either may be NULL (no tallies) */
    size_t n_extra; /* cells after the nx ny grid's: sub-grid parcels (hotspot/subgrid.h),
                       counted in histograms and metrics, never labelled as hot spots */
} hs_snapshot_view;

/* All the cells a histogram counts: the grid's and the parcels. */
static inline size_t hs_view_cells(const hs_snapshot_view *s)
{
    return s->nx * s->ny + s->n_extra;
}

/* HS_EINPUT naming a missing array, a bad dx or a grid too large to label. */
hs_status hs_snapshot_view_check(const hs_snapshot_view *s, hs_error *err);

/* Whether cell k enters the reduction (material and shocked). */
static inline bool hs_cell_counts(const hs_snapshot_view *s, size_t k)
{
    return 1.0 - s->void_fraction[k] > HS_MATERIAL_MIN && s->shocked[k] > HS_SHOCKED_MIN;
}

enum { HS_MAX_BANDS = 8 };

struct hs_subgrid_table;

typedef struct {
    double bin_width;        /* K, default 8.5 (the paper's) */
    double threshold_offset; /* K above the bulk temperature, default 50 */
    size_t n_bands;          /* bands [lo, hi) K, sorted, non-overlapping; hi may be INFINITY */
    double band_lo[HS_MAX_BANDS], band_hi[HS_MAX_BANDS];
    /* the sub-grid hot-spot table (hotspot/subgrid.h) and its file, or NULL: off */
    const struct hs_subgrid_table *subgrid;
    const char *subgrid_path;
    /* the model takes the pores under this many cells across; NaN (the
     * default): the run's [mesh] resolve */
    double subgrid_resolve;
} hs_reduce_options;

/* bin 8.5 K, offset 50 K, bands 400-600, 600-1000, 1000-inf K, the run's resolve. */
void hs_reduce_options_default(hs_reduce_options *o);
/* HS_EINPUT with a message naming the offending value or band. */
hs_status hs_reduce_options_check(const hs_reduce_options *o, hs_error *err);

/* Temperature histogram of the shocked material, uniform bins of bin_width
 * from floor(Tmin / bw) bw up past Tmax. n = 0 when no cell counts. */
typedef struct {
    size_t n;
    double bin_width;              /* K */
    double *T_lo, *T_hi;           /* [n], K; T_hi = T_lo + 1 (one array of n + 1 edges) */
    double *area;                  /* [n], m^2 of material */
    double *mass;                  /* [n], kg per m of depth */
    double area_total, mass_total; /* direct sums over the counted cells */
    double *area_subgrid;          /* [n] or NULL: the sub-grid parcels' share of area */
} hs_histogram;

hs_status hs_histogram_build(hs_histogram *h, const hs_snapshot_view *s, double bin_width,
                             hs_error *err);
/* The same with the bins' edges at origin + k bin_width (hs_histogram_build:
 * origin 0 K). */
hs_status hs_histogram_build_at(hs_histogram *h, const hs_snapshot_view *s, double bin_width,
                                double origin, hs_error *err);
void hs_histogram_free(hs_histogram *h);
/* 1-Wasserstein distance (K) between the area-normalised histograms,
 * integral of |CDF_a - CDF_b| with CDFs linear within bins; any bin edges.
 * NaN if either is empty. */
double hs_histogram_wasserstein1(const hs_histogram *a, const hs_histogram *b);

typedef struct {
    double lo, hi;  /* K */
    double area;    /* m^2 of counted cells with lo <= T < hi */
    double potency; /* sum a T, K m^2 */
} hs_band;

/* Hot area and potency at another threshold (the cut's sensitivity). */
typedef struct {
    double threshold, hot_area, potency; /* K, m^2, K m^2 */
} hs_threshold_point;

/* The threshold's sensitivity is reported at threshold -/+ this (K). */
#define HS_THRESHOLD_DELTA 10.0

/* Bands above the bulk (K over it): 50-200, 200-600, 600 and over, so a
 * comparison does not rest on where the bulk lies (HNS's c0, s and cv are
 * estimates). */
enum { HS_EXCESS_BANDS = 3 };
static const double HS_EXCESS_BAND_K[HS_EXCESS_BANDS + 1] = {50.0, 200.0, 600.0, INFINITY};

/* Area-weighted quantiles of the counted cells' temperature that
 * metrics.json reports, so a reader sees whether a change lies in the
 * matrix (the low quantiles) or in the hot tail (the high ones). */
enum { HS_QUANTILES = 5 };
static const double HS_QUANTILE_P[HS_QUANTILES] = {0.10, 0.25, 0.50, 0.75, 0.90};

/* Sums over hot cells (counted, T >= threshold) unless said otherwise. */
typedef struct {
    double bulk_T;         /* K: mode of the area-weighted distribution (hs_bulk_temperature) */
    double bulk_T_bin;     /* K: centre of the highest area bin (tie: lower T), for reference */
    double bulk_bandwidth; /* K: the kernel density estimate's bandwidth */
    double quantile_T[HS_QUANTILES]; /* K: at HS_QUANTILE_P of the counted area */
    double threshold;      /* K: bulk_T + threshold_offset */
    hs_threshold_point at_minus, at_plus; /* at threshold -/+ HS_THRESHOLD_DELTA */
    double hot_area;                      /* m^2 */
    double potency;                       /* sum a T, K m^2 */
    double excess_potency;                /* sum a (T - bulk_T), K m^2 */
    size_t n_bands;
    hs_band band[HS_MAX_BANDS];                /* over all counted cells */
    /* the bands with the bulk taken out: [bulk + HS_EXCESS_BAND_K[b], bulk +
     * HS_EXCESS_BAND_K[b + 1]) K, the last open */
    hs_band excess_band[HS_EXCESS_BANDS];
    double heat_plastic, heat_viscous;         /* sum m q, J per m of depth */
    double plastic_fraction, viscous_fraction; /* of their sum; NaN if it is 0 */
    double shocked_area, shocked_mass, mean_T; /* all counted cells; mean area weighted */
} hs_metrics;

/* The bulk temperature (src/reduce/bulk.c): the mode of the area-weighted
 * temperature distribution of the counted cells by an Epanechnikov kernel
 * density estimate (Silverman's robust bandwidth, at least HS_BULK_H_MIN),
 * searched within HS_BULK_WINDOW bins of width bin_width around seed, the
 * centre of the histogram's highest bin; it does not depend on the bins'
 * origin. quantile_T (HS_QUANTILES values, or NULL) gets the area-weighted
 * quantiles at HS_QUANTILE_P: the lowest cell temperature whose cumulative
 * area reaches that share of the whole. All NaN for a NaN seed (an empty
 * histogram). */
#define HS_BULK_H_MIN 0.1  /* K */
#define HS_BULK_WINDOW 3.0 /* bins either side */
hs_status hs_bulk_temperature(const hs_snapshot_view *s, double seed, double bin_width,
                              double *T_bulk, double *h, double *quantile_T, hs_error *err);

/* The sums of hs_metrics_compute (areas, potencies, bands, heats, at the
 * thresholds of whole) over cells [k0, k1) of s only: a part's share. */
void hs_metrics_part(hs_metrics *part, const hs_metrics *whole, const hs_snapshot_view *s,
                     size_t k0, size_t k1);

/* Owns no memory. An empty histogram gives NaN temperatures and zero sums. */
hs_status hs_metrics_compute(hs_metrics *m, const hs_snapshot_view *s, const hs_histogram *h,
                             const hs_reduce_options *o, hs_error *err);

/* Connected components of mask (8-connected; across x when periodic_x, never
 * across y). label[k] = component in 0..n-1 numbered by first cell in
 * row-major order, -1 outside the mask. Union-find; no scratch memory. */
hs_status hs_label_components(size_t nx, size_t ny, bool periodic_x, const bool *mask,
                              int32_t *label, size_t *n_components, hs_error *err);

typedef struct {
    size_t cells;
    double area;     /* m^2 */
    double mean_T;   /* K, area weighted */
    double peak_T;   /* K */
    double potency;  /* sum a T, K m^2 */
    double x, y;     /* area-weighted centroid, m; x in [0, nx dx) */
    double diameter; /* equivalent, sqrt(4 area / pi), m */
    bool subgrid;    /* a sub-grid hot spot (its cells: the pore's parcels at or over the cut) */
} hs_hotspot;

/* Diameter bins: 10 per decade from 1 nm to 10 um. */
enum { HS_HOTSPOT_SIZE_BINS = 40 };
#define HS_HOTSPOT_D_MIN 1e-9
#define HS_HOTSPOT_BINS_PER_DECADE 10

typedef struct {
    size_t n;
    hs_hotspot *spot; /* [n], sorted by area, descending */
    int32_t *label;   /* [ny nx]: index into spot, -1 where not hot */
    double size_lo[HS_HOTSPOT_SIZE_BINS], size_hi[HS_HOTSPOT_SIZE_BINS]; /* m */
    size_t size_count[HS_HOTSPOT_SIZE_BINS];
    size_t n_smaller, n_larger; /* outside the bins */
} hs_hotspots;

/* Hot spots: components of counted cells with T >= threshold. */
hs_status hs_hotspots_find(hs_hotspots *h, const hs_snapshot_view *s, double threshold,
                           hs_error *err);
/* Append n sub-grid hot spots: pore p's parcels are the view's extra cells
 * [nx ny + first[p], + count[p]) and it lies at (x[p], y[p]); its hot spot
 * is its parcels at or over threshold (none: no spot). Sorted by area
 * after the resolved ones; the size distribution counts both. */
hs_status hs_hotspots_add_parcels(hs_hotspots *h, const hs_snapshot_view *s, double threshold,
                                  size_t n, const double *x, const double *y, const size_t *first,
                                  const size_t *count, hs_error *err);
void hs_hotspots_free(hs_hotspots *h);

/* Writers (DESIGN §10): plain fopen/fclose; the caller places files atomically. */
hs_status hs_write_histogram_csv(const char *path, const hs_histogram *h, hs_error *err);
hs_status hs_write_hotspots_csv(const char *path, const hs_hotspots *h, hs_error *err);
/* metrics.json as a cJSON object (caller deletes), NULL when out of memory;
 * spots may be NULL (no "hotspots" key). Non-finite numbers become null. */
cJSON *hs_metrics_json(const hs_metrics *m, const hs_hotspots *spots, const hs_reduce_options *o);
hs_status hs_write_json(const char *path, const cJSON *json, hs_error *err);
/* A JSON file parsed (cJSON_Delete it), NULL when it cannot be read or parsed. */
cJSON *hs_read_json(const char *path);
/* One part's sums (resolved or sub-grid) as a JSON object. */
cJSON *hs_part_json(const hs_metrics *m, size_t n_spots);

#endif
