/* Hot spots (DESIGN §9): connected regions of shocked material at or above
 * the threshold, 8-connected, across the periodic x edge when the slab is
 * periodic, never across y. Labelling is two-pass union-find (Hoshen &
 * Kopelman 1976; Wu, Otoo & Suzuki 2009) held in the label array itself.
 * Per spot: area, mean and peak temperature, potency, centroid and
 * equivalent diameter; and the distribution of diameters. */
#include <math.h>
#include <stdlib.h>

#include "hotspot/reduce.h"

/* Root of x; parent[x] <= x always (roots are the smallest index of their
 * tree) and path halving keeps it so. */
static inline int32_t uf_find(int32_t *parent, int32_t x)
{
    while (parent[x] != x) {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    return x;
}

static inline void uf_union(int32_t *parent, int32_t a, int32_t b)
{
    a = uf_find(parent, a);
    b = uf_find(parent, b);
    if (a < b)
        parent[b] = a;
    else if (b < a)
        parent[a] = b;
}

hs_status hs_label_components(size_t nx, size_t ny, bool periodic_x, const bool *mask,
                              int32_t *label, size_t *n_components, hs_error *err)
{
    *n_components = 0;
    if (ny != 0 && nx > (size_t)INT32_MAX / ny)
        return hs_fail(err, HS_EINPUT, "label: %zu x %zu cells; accepted: at most %d in all", nx,
                       ny, (int)INT32_MAX);
    const size_t n = nx * ny;
    for (size_t k = 0; k < n; ++k)
        label[k] = mask[k] ? (int32_t)k : -1;
    /* Pass 1: join each cell to the neighbours the row-major scan has
     * passed (W, SW, S, SE); with the x wrap this is every 8-neighbour pair
     * once. Every parent is initialised, so a wrapped W not yet scanned is fine. */
    for (size_t j = 0; j < ny; ++j)
        for (size_t i = 0; i < nx; ++i) {
            const size_t k = j * nx + i;
            if (!mask[k])
                continue;
            const bool has_w = periodic_x || i > 0, has_e = periodic_x || i + 1 < nx;
            const size_t iw = i > 0 ? i - 1 : nx - 1, ie = i + 1 < nx ? i + 1 : 0;
            if (has_w && mask[j * nx + iw])
                uf_union(label, (int32_t)k, (int32_t)(j * nx + iw));
            if (j == 0)
                continue;
            const size_t s = (j - 1) * nx;
            if (has_w && mask[s + iw])
                uf_union(label, (int32_t)k, (int32_t)(s + iw));
            if (mask[s + i])
                uf_union(label, (int32_t)k, (int32_t)(s + i));
            if (has_e && mask[s + ie])
                uf_union(label, (int32_t)k, (int32_t)(s + ie));
        }
    /* Pass 2: number the roots in scan order. A parent precedes its child,
     * so it already holds its final number, stored as -2 - id meanwhile. */
    int32_t c = 0;
    for (size_t k = 0; k < n; ++k) {
        if (label[k] < 0)
            continue;
        const int32_t p = label[k];
        label[k] = p == (int32_t)k ? -2 - c++ : label[p];
    }
    for (size_t k = 0; k < n; ++k)
        if (label[k] <= -2)
            label[k] = -2 - label[k];
    *n_components = (size_t)c;
    return HS_OK;
}

void hs_hotspots_free(hs_hotspots *h)
{
    free(h->spot);
    free(h->label);
    *h = (hs_hotspots){0};
}

/* Per-component sums of pass 1 (and the unwrapped x of pass 2). */
typedef struct {
    double a, aT, peak, ax, ay, a_sin, a_cos, x_ref;
    size_t cells, id;
} hs_spot_sums;

static int by_area_descending(const void *pa, const void *pb)
{
    const hs_spot_sums *a = pa, *b = pb;
    if (a->a != b->a)
        return a->a < b->a ? 1 : -1;
    return a->id < b->id ? -1 : a->id > b->id;
}

static int by_spot_area_descending(const void *a, const void *b)
{
    const double x = ((const hs_hotspot *)a)->area, y = ((const hs_hotspot *)b)->area;
    return (x < y) - (x > y);
}

static void size_distribution(hs_hotspots *h)
{
    h->n_smaller = h->n_larger = 0;
    for (size_t b = 0; b < HS_HOTSPOT_SIZE_BINS; ++b)
        h->size_count[b] = 0;
    for (size_t b = 0; b < HS_HOTSPOT_SIZE_BINS; ++b) {
        h->size_lo[b] = HS_HOTSPOT_D_MIN * pow(10.0, (double)b / HS_HOTSPOT_BINS_PER_DECADE);
        h->size_hi[b] = HS_HOTSPOT_D_MIN * pow(10.0, (double)(b + 1) / HS_HOTSPOT_BINS_PER_DECADE);
    }
    for (size_t s = 0; s < h->n; ++s) {
        const double d = h->spot[s].diameter;
        if (d < h->size_lo[0]) {
            ++h->n_smaller;
            continue;
        }
        if (d >= h->size_hi[HS_HOTSPOT_SIZE_BINS - 1]) {
            ++h->n_larger;
            continue;
        }
        /* the log gives the bin to rounding; the edges decide */
        long b = lround(floor(HS_HOTSPOT_BINS_PER_DECADE * log10(d / HS_HOTSPOT_D_MIN)));
        b = b < 0 ? 0 : b >= HS_HOTSPOT_SIZE_BINS ? HS_HOTSPOT_SIZE_BINS - 1 : b;
        while (b > 0 && d < h->size_lo[b])
            --b;
        while (b + 1 < HS_HOTSPOT_SIZE_BINS && d >= h->size_hi[b])
            ++b;
        ++h->size_count[b];
    }
}

hs_status hs_hotspots_find(hs_hotspots *h, const hs_snapshot_view *s, double threshold,
                           hs_error *err)
{
    *h = (hs_hotspots){0};
    hs_status st = hs_snapshot_view_check(s, err);
    if (st)
        return st;
    const size_t nx = s->nx, ncell = s->nx * s->ny;
    const double dx = s->dx, dx2 = dx * dx, width = (double)nx * dx;
    const size_t nalloc = ncell ? ncell : 1; /* malloc(0) may be NULL */
    bool *hot = malloc(nalloc * sizeof *hot);
    h->label = malloc(nalloc * sizeof *h->label);
    hs_spot_sums *sum = NULL;
    size_t *rank = NULL;
    double *column_sincos = malloc(2 * (nx ? nx : 1) * sizeof *column_sincos);
    if (!hot || !h->label || !column_sincos)
        goto oom;
    for (size_t k = 0; k < ncell; ++k)
        hot[k] = hs_cell_counts(s, k) && s->temperature[k] >= threshold;
    size_t nc = 0;
    if ((st = hs_label_components(nx, s->ny, s->periodic_x, hot, h->label, &nc, err)))
        goto fail;
    sum = calloc(nc ? nc : 1, sizeof *sum);
    rank = malloc((nc ? nc : 1) * sizeof *rank);
    if (!sum || !rank)
        goto oom;

    /* Across a periodic edge the centroid x is found in two passes: the
     * circular mean of x (Fisher 1993, §2.2) places the spot on the ring,
     * then the area-weighted mean of x unwrapped about it is exact for any
     * spot narrower than half the slab. */
    const double to_angle = 2.0 * M_PI / width;
    for (size_t i = 0; i < nx; ++i) {
        column_sincos[2 * i] = sin(to_angle * ((double)i + 0.5) * dx);
        column_sincos[2 * i + 1] = cos(to_angle * ((double)i + 0.5) * dx);
    }
    for (size_t k = 0; k < ncell; ++k) {
        if (h->label[k] < 0)
            continue;
        hs_spot_sums *c = &sum[h->label[k]];
        const double a = (1.0 - s->void_fraction[k]) * dx2, T = s->temperature[k];
        const double x = ((double)(k % nx) + 0.5) * dx, y = ((double)(k / nx) + 0.5) * dx;
        c->peak = c->cells++ ? fmax(c->peak, T) : T;
        c->a += a;
        c->aT += a * T;
        c->ay += a * y;
        if (s->periodic_x) {
            c->a_sin += a * column_sincos[2 * (k % nx)];
            c->a_cos += a * column_sincos[2 * (k % nx) + 1];
        } else {
            c->ax += a * x;
        }
    }
    if (s->periodic_x) {
        for (size_t c = 0; c < nc; ++c)
            sum[c].x_ref = atan2(sum[c].a_sin, sum[c].a_cos) / to_angle;
        for (size_t k = 0; k < ncell; ++k) {
            if (h->label[k] < 0)
                continue;
            hs_spot_sums *c = &sum[h->label[k]];
            const double a = (1.0 - s->void_fraction[k]) * dx2;
            const double d = ((double)(k % nx) + 0.5) * dx - c->x_ref;
            c->ax += a * (d - width * round(d / width));
        }
    }

    for (size_t c = 0; c < nc; ++c)
        sum[c].id = c;
    qsort(sum, nc, sizeof *sum, by_area_descending);
    h->spot = malloc((nc ? nc : 1) * sizeof *h->spot);
    if (!h->spot)
        goto oom;
    h->n = nc;
    for (size_t r = 0; r < nc; ++r) {
        const hs_spot_sums *c = &sum[r];
        double x = c->x_ref + c->ax / c->a;
        if (s->periodic_x) {
            x = fmod(x, width);
            x = x < 0.0 ? x + width : x;
        }
        h->spot[r] = (hs_hotspot){.cells = c->cells,
                                  .area = c->a,
                                  .mean_T = c->aT / c->a,
                                  .peak_T = c->peak,
                                  .potency = c->aT,
                                  .x = x,
                                  .y = c->ay / c->a,
                                  .diameter = sqrt(4.0 * c->a / M_PI)};
        rank[c->id] = r;
    }
    for (size_t k = 0; k < ncell; ++k)
        if (h->label[k] >= 0)
            h->label[k] = (int32_t)rank[h->label[k]];
    size_distribution(h);
    free(column_sincos);
    free(hot);
    free(sum);
    free(rank);
    return HS_OK;

oom:
    st = hs_fail(err, HS_ERUN, "hotspots: out of memory for %zu x %zu cells", nx, s->ny);
fail:
    free(column_sincos);
    free(hot);
    free(sum);
    free(rank);
    hs_hotspots_free(h);
    return st;
}

hs_status hs_hotspots_add_parcels(hs_hotspots *h, const hs_snapshot_view *s, double threshold,
                                  size_t n, const double *x, const double *y, const size_t *first,
                                  const size_t *count, hs_error *err)
{
    hs_hotspot *more = realloc(h->spot, (h->n + n + 1) * sizeof *more);
    if (!more)
        return hs_fail(err, HS_ERUN, "hotspots: out of memory for %zu sub-grid hot spots", n);
    h->spot = more;
    const size_t base = s->nx * s->ny, resolved = h->n;
    const double dx2 = s->dx * s->dx;
    for (size_t p = 0; p < n; ++p) {
        hs_hotspot spot = {.x = x[p], .y = y[p], .subgrid = true};
        for (size_t k = base + first[p]; k < base + first[p] + count[p]; ++k) {
            const double T = s->temperature[k];
            if (!hs_cell_counts(s, k) || !(T >= threshold))
                continue;
            const double a = (1.0 - s->void_fraction[k]) * dx2;
            spot.peak_T = spot.cells++ ? fmax(spot.peak_T, T) : T;
            spot.area += a;
            spot.potency += a * T;
        }
        if (!spot.cells)
            continue;
        spot.mean_T = spot.potency / spot.area;
        spot.diameter = sqrt(4.0 * spot.area / M_PI);
        h->spot[h->n++] = spot;
    }
    qsort(h->spot + resolved, h->n - resolved, sizeof *h->spot, by_spot_area_descending);
    size_distribution(h);
    return HS_OK;
}
