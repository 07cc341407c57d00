/* Snapshot reduction (src/reduce, DESIGN §9): histogram totals equal the
 * shocked material area and mass; a synthetic field of hot squares gives its
 * bulk temperature, potencies, bands, heat split and hot spots exactly;
 * spots join across the periodic x edge and diagonally, never across y; the
 * union-find labelling induces the same partition as a brute-force flood
 * fill on random masks; the 1-Wasserstein distance is 0 on itself, k bins
 * for a shift of k bins and matches a fine-grid quadrature; bad options are
 * named; the writers produce what they promise. */
#include <cjson/cJSON.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hotspot/clock.h"
#include "hotspot/reduce.h"
#include "hotspot/rng.h"

/* |a - b| <= tol |b| */
#define CHECK_REL(a, b, tol)                                                                       \
    CHECK(fabs((double)(a) - (double)(b)) <= (tol)*fabs((double)(b)),                              \
          "%s = %.15g, %s = %.15g, rel %.3g > %.3g", #a, (double)(a), #b, (double)(b),             \
          fabs((double)(a) - (double)(b)) / fabs((double)(b)), (double)(tol))

/* A snapshot's cell fields, owned. */
typedef struct {
    size_t nx, ny;
    double dx;
    double *T, *vf, *rho, *shocked, *hp, *hv;
} field;

static field field_new(size_t nx, size_t ny, double dx, double T, double rho)
{
    const size_t n = nx * ny;
    field f = {.nx = nx, .ny = ny, .dx = dx};
    f.T = malloc(n * sizeof *f.T);
    f.rho = malloc(n * sizeof *f.rho);
    f.shocked = malloc(n * sizeof *f.shocked);
    f.vf = calloc(n, sizeof *f.vf);
    f.hp = calloc(n, sizeof *f.hp);
    f.hv = calloc(n, sizeof *f.hv);
    for (size_t k = 0; k < n; ++k) {
        f.T[k] = T;
        f.rho[k] = rho;
        f.shocked[k] = 1.0;
    }
    return f;
}

static void field_free(field *f)
{
    free(f->T);
    free(f->vf);
    free(f->rho);
    free(f->shocked);
    free(f->hp);
    free(f->hv);
}

static hs_snapshot_view view_of(const field *f, bool periodic_x)
{
    return (hs_snapshot_view){.nx = f->nx,
                              .ny = f->ny,
                              .dx = f->dx,
                              .periodic_x = periodic_x,
                              .temperature = f->T,
                              .void_fraction = f->vf,
                              .density = f->rho,
                              .shocked = f->shocked,
                              .heat_plastic = f->hp,
                              .heat_viscous = f->hv};
}

/* Fill the square [i0, i0 + w) x [j0, j0 + w) with T and the tallies. */
static void square(field *f, size_t i0, size_t j0, size_t w, double T, double hp, double hv)
{
    for (size_t j = j0; j < j0 + w; ++j)
        for (size_t i = i0; i < i0 + w; ++i) {
            f->T[j * f->nx + i] = T;
            f->hp[j * f->nx + i] = hp;
            f->hv[j * f->nx + i] = hv;
        }
}

static size_t count_lines(const char *path, char *first, size_t first_size)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    char line[1024];
    size_t n = 0;
    while (fgets(line, sizeof line, f)) {
        if (n++ == 0 && first) {
            snprintf(first, first_size, "%s", line);
            first[strcspn(first, "\n")] = '\0';
        }
    }
    fclose(f);
    return n;
}

/* (1) Random void, mixed and unshocked cells: the bins sum to the shocked
 * material area and mass, each bin holds exactly its cells, the range is
 * aligned to the bin width and covers the data. */
static void test_histogram_totals(gsl_rng *r)
{
    field f = field_new(70, 45, 1e-8, 0.0, 0.0);
    double area = 0.0, mass = 0.0;
    for (size_t k = 0; k < f.nx * f.ny; ++k) {
        const double u = gsl_rng_uniform(r);
        f.vf[k] = u < 0.25 ? 1.0 : u < 0.45 ? gsl_rng_uniform(r) : 0.0;
        f.shocked[k] = gsl_rng_uniform(r) < 0.8 ? 1.0 : 0.3;
        f.T[k] = 300.0 + 900.0 * gsl_rng_uniform(r);
        f.rho[k] = 1744.0 * (1.0 - f.vf[k]) * (1.0 + 0.3 * gsl_rng_uniform(r));
        if (1.0 - f.vf[k] > 1e-6 && f.shocked[k] > 0.5) {
            area += (1.0 - f.vf[k]) * f.dx * f.dx;
            mass += f.rho[k] * f.dx * f.dx;
        }
    }
    hs_snapshot_view v = view_of(&f, false);
    hs_histogram h;
    hs_error err;
    CHECK_OK(hs_histogram_build(&h, &v, 8.5, &err), err);
    double sa = 0.0, sm = 0.0, worst = 0.0;
    for (size_t b = 0; b < h.n; ++b) {
        sa += h.area[b];
        sm += h.mass[b];
        worst = fmax(worst, fabs(h.T_hi[b] - h.T_lo[b] - 8.5));
    }
    CHECK_REL(sa, area, 1e-12);
    CHECK_REL(sm, mass, 1e-12);
    CHECK_REL(h.area_total, area, 1e-12);
    CHECK_REL(h.mass_total, mass, 1e-12);
    CHECK(worst < 1e-9, "bin widths off by %g K", worst);
    CHECK_NEAR(remainder(h.T_lo[0], 8.5), 0.0, 1e-9);
    /* each bin holds the area of its own cells */
    double *direct = calloc(h.n, sizeof *direct);
    double tmin = INFINITY, tmax = -INFINITY;
    for (size_t k = 0; k < f.nx * f.ny; ++k)
        if (hs_cell_counts(&v, k)) {
            direct[(size_t)floor((f.T[k] - h.T_lo[0]) / 8.5)] += (1.0 - f.vf[k]) * f.dx * f.dx;
            tmin = fmin(tmin, f.T[k]);
            tmax = fmax(tmax, f.T[k]);
        }
    double bin_err = 0.0;
    for (size_t b = 0; b < h.n; ++b)
        bin_err = fmax(bin_err, fabs(direct[b] - h.area[b]) / area);
    CHECK(bin_err < 1e-14, "bin areas differ from direct sums by %g of the total", bin_err);
    CHECK(h.T_lo[0] <= tmin && h.T_hi[h.n - 1] > tmax, "range [%g, %g) misses [%g, %g]", h.T_lo[0],
          h.T_hi[h.n - 1], tmin, tmax);
    free(direct);
    printf("histogram: %zu bins [%.1f, %.1f) K, area %.6e m2 (direct %.6e), mass %.6e kg/m\n", h.n,
           h.T_lo[0], h.T_hi[h.n - 1], sa, area, sm);

    CHECK_OK(hs_write_histogram_csv("reduce_histogram.csv", &h, &err), err);
    char header[256] = "";
    CHECK(count_lines("reduce_histogram.csv", header, sizeof header) == h.n + 1, "csv lines");
    CHECK(strcmp(header, "T_lo_K,T_hi_K,area_m2,mass_kg") == 0, "header '%s'", header);
    CHECK(hs_write_histogram_csv("no_such_dir/h.csv", &h, &err) == HS_ERUN &&
              strstr(err.msg, "no_such_dir/h.csv"),
          "unwritable path: %s", err.msg);

    /* W1 of a histogram with itself */
    CHECK_NEAR(hs_histogram_wasserstein1(&h, &h), 0.0, 1e-12);

    f.T[7] = NAN;
    f.vf[7] = 0.0;
    f.shocked[7] = 1.0;
    hs_histogram bad;
    CHECK(hs_histogram_build(&bad, &v, 8.5, &err) == HS_EINPUT && strstr(err.msg, "i=7, j=0"),
          "NaN temperature: %s", err.msg);
    hs_histogram_free(&h);
    field_free(&f);
}

/* (2) Bulk 430 K with hot squares of 700 K and 1200 K, pure and half void
 * cells inside and beside them, an unshocked 2000 K strip: every metric and
 * every spot is known in closed form. */
static void test_synthetic(bool periodic)
{
    const double dx = 2e-8, dx2 = dx * dx, rho = 1900.0, T_bulk = 430.0;
    field f = field_new(80, 60, dx, T_bulk, rho);
    for (size_t k = 0; k < f.nx * f.ny; ++k)
        f.hp[k] = 7e4;                       /* bulk: not hot, outside the split */
    square(&f, 10, 10, 6, 700.0, 1e5, 3e5);  /* A: 36 cells, one void, one half void */
    square(&f, 40, 30, 4, 1200.0, 2e5, 2e5); /* B: 16 cells, a void cell beside */
    square(&f, 60, 45, 3, 700.0, 0.0, 5e5);  /* C: 9 cells */
    const size_t void_in = 12 * f.nx + 12, half = 13 * f.nx + 13, void_out = 31 * f.nx + 44;
    f.vf[void_in] = f.vf[void_out] = 1.0;
    f.T[void_in] = f.T[void_out] = 5000.0;
    f.vf[half] = 0.5;
    f.rho[half] = 0.5 * rho;
    for (size_t j = 55; j < f.ny; ++j)
        for (size_t i = 0; i < f.nx; ++i) {
            f.shocked[j * f.nx + i] = 0.0;
            f.T[j * f.nx + i] = 2000.0;
        }
    const double area_A = 34.5 * dx2, area_B = 16.0 * dx2, area_C = 9.0 * dx2;
    const double shocked = (80.0 * 55.0 - 2.5) * dx2, hot = area_A + area_B + area_C;
    const double bulk_area = shocked - hot;

    hs_snapshot_view v = view_of(&f, periodic);
    hs_reduce_options o;
    hs_reduce_options_default(&o);
    hs_error err;
    hs_histogram h;
    hs_metrics m;
    hs_hotspots spots;
    CHECK_OK(hs_histogram_build(&h, &v, o.bin_width, &err), err);
    CHECK_OK(hs_metrics_compute(&m, &v, &h, &o, &err), err);
    CHECK_OK(hs_hotspots_find(&spots, &v, m.threshold, &err), err);

    CHECK_NEAR(m.bulk_T, T_bulk, 0.5 * o.bin_width);
    CHECK_NEAR(m.threshold, m.bulk_T + 50.0, 1e-12);
    CHECK_REL(m.shocked_area, shocked, 1e-12);
    CHECK_REL(m.shocked_mass, shocked * rho, 1e-12);
    CHECK_REL(m.mean_T,
              (T_bulk * bulk_area + 700.0 * (area_A + area_C) + 1200.0 * area_B) / shocked, 1e-12);
    CHECK_REL(m.hot_area, hot, 1e-12);
    CHECK_REL(m.potency, 700.0 * (area_A + area_C) + 1200.0 * area_B, 1e-12);
    CHECK_REL(m.excess_potency,
              (700.0 - m.bulk_T) * (area_A + area_C) + (1200.0 - m.bulk_T) * area_B, 1e-12);
    CHECK(m.n_bands == 3, "%zu bands", m.n_bands);
    CHECK_REL(m.band[0].area, bulk_area, 1e-12);
    CHECK_REL(m.band[0].potency, T_bulk * bulk_area, 1e-12);
    CHECK_REL(m.band[1].area, area_A + area_C, 1e-12);
    CHECK_REL(m.band[1].potency, 700.0 * (area_A + area_C), 1e-12);
    CHECK_REL(m.band[2].area, area_B, 1e-12);
    CHECK_REL(m.band[2].potency, 1200.0 * area_B, 1e-12);

    /* the split of the excess heat over hot cells: m = rho dx^2 (1 - void) here */
    const double plastic = rho * (1e5 * area_A + 2e5 * area_B);
    const double viscous = rho * (3e5 * area_A + 2e5 * area_B + 5e5 * area_C);
    CHECK_REL(m.heat_plastic, plastic, 1e-12);
    CHECK_REL(m.heat_viscous, viscous, 1e-12);
    CHECK_REL(m.plastic_fraction, plastic / (plastic + viscous), 1e-12);
    CHECK_REL(m.viscous_fraction, viscous / (plastic + viscous), 1e-12);

    CHECK(spots.n == 3, "%zu hot spots, expected 3", spots.n);
    if (spots.n == 3) {
        const hs_hotspot *A = &spots.spot[0], *B = &spots.spot[1], *C = &spots.spot[2];
        double ax = 0.0, ay = 0.0; /* A's centroid by direct sums */
        for (size_t j = 10; j < 16; ++j)
            for (size_t i = 10; i < 16; ++i) {
                const double a = (1.0 - f.vf[j * f.nx + i]) * dx2;
                ax += a * (i + 0.5) * dx;
                ay += a * (j + 0.5) * dx;
            }
        CHECK_REL(A->area, area_A, 1e-12);
        CHECK(A->cells == 35 && B->cells == 16 && C->cells == 9, "cells %zu %zu %zu", A->cells,
              B->cells, C->cells);
        CHECK_REL(B->area, area_B, 1e-12);
        CHECK_REL(C->area, area_C, 1e-12);
        CHECK(A->peak_T == 700.0 && B->peak_T == 1200.0 && C->peak_T == 700.0, "peaks %g %g %g",
              A->peak_T, B->peak_T, C->peak_T);
        CHECK_REL(A->mean_T, 700.0, 1e-12);
        CHECK_REL(B->potency, 1200.0 * area_B, 1e-12);
        CHECK_REL(A->x, ax / area_A, 1e-12);
        CHECK_REL(A->y, ay / area_A, 1e-12);
        CHECK_REL(B->x, 42.0 * dx, 1e-12);
        CHECK_REL(B->y, 32.0 * dx, 1e-12);
        CHECK_REL(C->x, 61.5 * dx, 1e-12);
        CHECK_REL(C->y, 46.5 * dx, 1e-12);
        CHECK_REL(B->diameter, sqrt(4.0 * area_B / M_PI), 1e-15);
        /* the size distribution against a linear search of the bins */
        size_t expected[HS_HOTSPOT_SIZE_BINS] = {0}, misplaced = 0;
        for (size_t k = 0; k < spots.n; ++k)
            for (size_t b = 0; b < HS_HOTSPOT_SIZE_BINS; ++b)
                if (spots.size_lo[b] <= spots.spot[k].diameter &&
                    spots.spot[k].diameter < spots.size_hi[b])
                    ++expected[b];
        for (size_t b = 0; b < HS_HOTSPOT_SIZE_BINS; ++b)
            misplaced += expected[b] != spots.size_count[b];
        CHECK(misplaced == 0 && spots.n_smaller == 0 && spots.n_larger == 0, "%zu size bins differ",
              misplaced);
        CHECK_REL(spots.size_lo[0], 1e-9, 1e-15);
        CHECK_REL(spots.size_hi[HS_HOTSPOT_SIZE_BINS - 1], 1e-5, 1e-12);
        CHECK(spots.label[void_in] == -1 && spots.label[half] == 0 &&
                  spots.label[41 + 31 * f.nx] == 1,
              "label map");
    }
    if (!periodic) {
        printf("synthetic: bulk %.2f K, threshold %.2f K, hot area %.4e m2, potency %.6e K m2, "
               "excess %.6e K m2\n",
               m.bulk_T, m.threshold, m.hot_area, m.potency, m.excess_potency);
        printf("synthetic: bands %.4e/%.4e/%.4e m2, plastic %.4f viscous %.4f, %zu spots: ",
               m.band[0].area, m.band[1].area, m.band[2].area, m.plastic_fraction,
               m.viscous_fraction, spots.n);
        for (size_t s = 0; s < spots.n; ++s)
            printf("%.2f cells at (%.1f, %.1f) dx%s", spots.spot[s].area / dx2,
                   spots.spot[s].x / dx, spots.spot[s].y / dx, s + 1 < spots.n ? "; " : "\n");

        /* the reports */
        cJSON *json = hs_metrics_json(&m, &spots, &o);
        CHECK(json != NULL, "metrics json");
        CHECK_OK(hs_write_json("reduce_metrics.json", json, &err), err);
        cJSON_Delete(json);
        FILE *in = fopen("reduce_metrics.json", "r");
        char text[16384] = "";
        const size_t len = in ? fread(text, 1, sizeof text - 1, in) : 0;
        if (in)
            fclose(in);
        text[len] = '\0';
        cJSON *back = cJSON_Parse(text);
        CHECK(back != NULL, "metrics.json parses");
        const cJSON *bands = cJSON_GetObjectItem(back, "bands");
        const cJSON *heat = cJSON_GetObjectItem(back, "excess_heat");
        const cJSON *hs = cJSON_GetObjectItem(back, "hotspots");
        CHECK(cJSON_GetArraySize(bands) == 3 &&
                  cJSON_IsNull(cJSON_GetObjectItem(cJSON_GetArrayItem(bands, 2), "hi_K")),
              "bands, last hi_K null");
        CHECK_REL(cJSON_GetObjectItem(back, "potency_K_m2")->valuedouble, m.potency, 1e-14);
        CHECK_REL(cJSON_GetObjectItem(heat, "plastic_fraction")->valuedouble, m.plastic_fraction,
                  1e-14);
        CHECK(cJSON_GetObjectItem(hs, "count")->valueint == 3, "hotspots.count");
        CHECK(cJSON_GetArraySize(cJSON_GetObjectItem(cJSON_GetObjectItem(hs, "size_distribution"),
                                                     "diameter_lo_m")) == HS_HOTSPOT_SIZE_BINS,
              "size distribution bins");
        CHECK_REL(cJSON_GetObjectItem(hs, "largest_area_m2")->valuedouble, area_A, 1e-14);
        cJSON_Delete(back);
        CHECK_OK(hs_write_hotspots_csv("reduce_hotspots.csv", &spots, &err), err);
        char header[256] = "";
        CHECK(count_lines("reduce_hotspots.csv", header, sizeof header) == 4, "hotspots lines");
        CHECK(strcmp(header, "id,area_m2,cells,mean_T_K,peak_T_K,potency_K_m2,centroid_x_m,"
                             "centroid_y_m,diameter_m,subgrid") == 0,
              "header '%s'", header);
    }
    hs_hotspots_free(&spots);
    hs_histogram_free(&h);
    field_free(&f);
}

static size_t spots_of(const field *f, bool periodic, hs_hotspots *spots)
{
    hs_snapshot_view v = view_of(f, periodic);
    hs_error err;
    CHECK_OK(hs_hotspots_find(spots, &v, 500.0, &err), err);
    return spots->n;
}

/* (3) A region across the periodic x edge is one spot centred on the edge,
 * two without the wrap; diagonal contact joins, also across the edge; the
 * bottom and top rows never join. */
static void test_wrap_and_diagonal(void)
{
    const double dx = 1e-8;
    field f = field_new(30, 20, dx, 430.0, 1900.0);
    const double width = 30 * dx;
    for (size_t j = 5; j < 9; ++j) {
        const size_t cols[4] = {28, 29, 0, 1};
        for (size_t c = 0; c < 4; ++c)
            f.T[j * f.nx + cols[c]] = 900.0;
    }
    hs_hotspots s;
    CHECK(spots_of(&f, true, &s) == 1, "wrapped region: %zu spots, expected 1", s.n);
    if (s.n == 1) {
        CHECK(fmin(s.spot[0].x, width - s.spot[0].x) < 1e-9 * dx, "centroid x = %g of width %g",
              s.spot[0].x, width);
        CHECK_REL(s.spot[0].y, 7.0 * dx, 1e-12);
        CHECK_REL(s.spot[0].area, 16.0 * dx * dx, 1e-12);
        printf("wrap: periodic 1 spot at x = %.3g m (width %.3g m)", s.spot[0].x, width);
    }
    hs_hotspots_free(&s);
    CHECK(spots_of(&f, false, &s) == 2, "unwrapped: %zu spots, expected 2", s.n);
    if (s.n == 2) {
        const double x0 = fmin(s.spot[0].x, s.spot[1].x), x1 = fmax(s.spot[0].x, s.spot[1].x);
        CHECK_REL(x0, 1.0 * dx, 1e-12);
        CHECK_REL(x1, 29.0 * dx, 1e-12);
        printf("; not periodic 2 spots at x = %.3g, %.3g m\n", x0, x1);
    }
    hs_hotspots_free(&s);

    field g = field_new(30, 20, dx, 430.0, 1900.0);
    g.T[5 * g.nx + 5] = g.T[6 * g.nx + 6] = 900.0;    /* diagonal pair */
    g.T[10 * g.nx + 29] = g.T[11 * g.nx + 0] = 900.0; /* diagonal across the x edge */
    g.T[0 * g.nx + 15] = g.T[19 * g.nx + 15] = 900.0; /* bottom and top rows */
    CHECK(spots_of(&g, true, &s) == 4, "diagonals periodic: %zu spots, expected 4", s.n);
    hs_hotspots_free(&s);
    CHECK(spots_of(&g, false, &s) == 5, "diagonals not periodic: %zu spots, expected 5", s.n);
    hs_hotspots_free(&s);
    field_free(&g);
    field_free(&f);
}

/* Brute-force flood fill with an explicit stack: the reference labelling. */
static size_t flood_fill(size_t nx, size_t ny, bool periodic, const bool *mask, int32_t *label)
{
    const size_t n = nx * ny;
    size_t *stack = malloc((n ? n : 1) * sizeof *stack), c = 0;
    for (size_t k = 0; k < n; ++k)
        label[k] = -1;
    for (size_t seed = 0; seed < n; ++seed) {
        if (!mask[seed] || label[seed] >= 0)
            continue;
        size_t top = 0;
        stack[top++] = seed;
        label[seed] = (int32_t)c;
        while (top) {
            const size_t k = stack[--top];
            const long i = (long)(k % nx), j = (long)(k / nx);
            for (long dj = -1; dj <= 1; ++dj)
                for (long di = -1; di <= 1; ++di) {
                    long ii = i + di;
                    const long jj = j + dj;
                    if (periodic)
                        ii = (ii + (long)nx) % (long)nx;
                    if (ii < 0 || ii >= (long)nx || jj < 0 || jj >= (long)ny)
                        continue;
                    const size_t q = (size_t)jj * nx + (size_t)ii;
                    if (mask[q] && label[q] < 0) {
                        label[q] = (int32_t)c;
                        stack[top++] = q;
                    }
                }
        }
        ++c;
    }
    free(stack);
    return c;
}

/* Do two labellings induce the same classes (a bijection between labels)? */
static bool same_partition(size_t n, size_t nc, const int32_t *a, const int32_t *b)
{
    int32_t *ab = malloc((nc ? nc : 1) * sizeof *ab), *ba = malloc((nc ? nc : 1) * sizeof *ba);
    for (size_t c = 0; c < nc; ++c)
        ab[c] = ba[c] = -1;
    bool same = true;
    for (size_t k = 0; k < n && same; ++k) {
        if (a[k] < 0 || b[k] < 0) {
            same = a[k] == b[k];
            continue;
        }
        if (a[k] >= (int32_t)nc || b[k] >= (int32_t)nc) {
            same = false;
            continue;
        }
        if (ab[a[k]] < 0 && ba[b[k]] < 0) {
            ab[a[k]] = b[k];
            ba[b[k]] = a[k];
        }
        same = ab[a[k]] == b[k] && ba[b[k]] == a[k];
    }
    free(ab);
    free(ba);
    return same;
}

/* (4) Union-find against the flood fill on random masks of many shapes and
 * densities, periodic and not; and hs_hotspots_find's (sorted) label map. */
static void test_labelling_vs_flood_fill(gsl_rng *r)
{
    const size_t shapes[][2] = {{1, 1}, {1, 9},   {9, 1},   {2, 2},     {2, 7},
                                {3, 3}, {13, 17}, {64, 50}, {200, 300}, {301, 97}};
    const double density[] = {0.05, 0.3, 0.45, 0.6, 0.9};
    size_t cases = 0, mismatches = 0, components = 0;
    for (size_t s = 0; s < sizeof shapes / sizeof shapes[0]; ++s)
        for (size_t d = 0; d < sizeof density / sizeof density[0]; ++d)
            for (int periodic = 0; periodic < 2; ++periodic) {
                const size_t nx = shapes[s][0], ny = shapes[s][1], n = nx * ny;
                bool *mask = malloc(n * sizeof *mask);
                int32_t *uf = malloc(n * sizeof *uf), *ff = malloc(n * sizeof *ff);
                for (size_t k = 0; k < n; ++k)
                    mask[k] = gsl_rng_uniform(r) < density[d];
                size_t nc = 0;
                hs_error err;
                CHECK_OK(hs_label_components(nx, ny, periodic, mask, uf, &nc, &err), err);
                const size_t nf = flood_fill(nx, ny, periodic, mask, ff);
                /* numbered by first cell in scan order, as the header promises */
                int32_t next = 0;
                bool ordered = true;
                for (size_t k = 0; k < n; ++k)
                    if (uf[k] >= next)
                        ordered = ordered && uf[k] == next++;
                ++cases;
                components += nf;
                if (nc != nf || !same_partition(n, nf, uf, ff) || !ordered) {
                    ++mismatches;
                    fprintf(stderr,
                            "label mismatch: %zu x %zu, density %g, periodic %d: %zu vs %zu\n", nx,
                            ny, density[d], periodic, nc, nf);
                }
                free(mask);
                free(uf);
                free(ff);
            }
    CHECK(mismatches == 0, "%zu of %zu labellings differ from the flood fill", mismatches, cases);
    printf("labelling: %zu random masks, %zu components, all equal to the flood fill\n", cases,
           components);

    field f = field_new(120, 90, 1e-8, 430.0, 1900.0);
    bool *hot = malloc(f.nx * f.ny * sizeof *hot);
    int32_t *ff = malloc(f.nx * f.ny * sizeof *ff);
    for (size_t k = 0; k < f.nx * f.ny; ++k) {
        f.T[k] = 430.0 + 600.0 * gsl_rng_uniform(r);
        f.vf[k] = gsl_rng_uniform(r) < 0.2 ? 1.0 : 0.0;
        f.shocked[k] = gsl_rng_uniform(r) < 0.9 ? 1.0 : 0.0;
        hot[k] = f.vf[k] < 1.0 && f.shocked[k] > 0.5 && f.T[k] >= 700.0;
    }
    for (int periodic = 0; periodic < 2; ++periodic) {
        hs_snapshot_view v = view_of(&f, periodic);
        hs_hotspots s;
        hs_error err;
        CHECK_OK(hs_hotspots_find(&s, &v, 700.0, &err), err);
        const size_t nf = flood_fill(f.nx, f.ny, periodic, hot, ff);
        CHECK(s.n == nf && same_partition(f.nx * f.ny, nf, s.label, ff),
              "hot spots (periodic %d): %zu vs flood fill %zu", periodic, s.n, nf);
        bool sorted = true;
        for (size_t k = 1; k < s.n; ++k)
            sorted = sorted && s.spot[k].area <= s.spot[k - 1].area;
        CHECK(sorted, "spots not sorted by area");
        hs_hotspots_free(&s);
    }
    free(hot);
    free(ff);
    field_free(&f);
}

/* A histogram over given edges (lo + k width) and areas. */
static hs_histogram make_histogram(size_t n, double lo, double width, const double *area)
{
    hs_histogram h = {
        n,   width, malloc((n + 1) * sizeof(double)), NULL, malloc(2 * n * sizeof(double)), NULL,
        0.0, 0.0, NULL};
    h.T_hi = h.T_lo + 1;
    h.mass = h.area + n;
    for (size_t k = 0; k <= n; ++k)
        h.T_lo[k] = lo + (double)k * width;
    for (size_t k = 0; k < n; ++k) {
        h.area[k] = h.mass[k] = area[k];
        h.area_total += area[k];
    }
    return h;
}

/* CDF of h at T, summed directly. */
static double direct_cdf(const hs_histogram *h, double T)
{
    double F = 0.0;
    for (size_t k = 0; k < h->n; ++k)
        F += h->area[k] * fmin(1.0, fmax(0.0, (T - h->T_lo[k]) / (h->T_hi[k] - h->T_lo[k])));
    return F / h->area_total;
}

/* (5) W1: shifts of k bins, symmetry, and a midpoint quadrature of
 * |F_a - F_b| on a fine grid for histograms of different, unaligned ranges. */
static void test_wasserstein(gsl_rng *r)
{
    const double bw = 8.5, one = 2.0, five = 5.0;
    double worst = 0.0;
    for (int k = 0; k <= 6; ++k) {
        hs_histogram a = make_histogram(1, 425.0, bw, &one);
        hs_histogram b = make_histogram(1, 425.0 + k * bw, bw, &five);
        worst = fmax(worst, fabs(hs_histogram_wasserstein1(&a, &b) - k * bw));
        worst = fmax(worst, fabs(hs_histogram_wasserstein1(&b, &a) - k * bw));
        hs_histogram_free(&a);
        hs_histogram_free(&b);
    }
    CHECK(worst < 1e-10, "shifted single bins: W1 off by %g K", worst);

    const double offsets[] = {85.0, 3.7, -40.0};
    for (size_t c = 0; c < 3; ++c) {
        double wa[30], wb[50];
        for (size_t k = 0; k < 30; ++k)
            wa[k] = gsl_rng_uniform(r) < 0.2 ? 0.0 : gsl_rng_uniform(r);
        for (size_t k = 0; k < 50; ++k)
            wb[k] = gsl_rng_uniform(r);
        hs_histogram a = make_histogram(30, 340.0, bw, wa);
        hs_histogram b = make_histogram(50, 340.0 + offsets[c], bw, wb);
        const double w = hs_histogram_wasserstein1(&a, &b);
        const double lo = fmin(a.T_lo[0], b.T_lo[0]), hi = fmax(a.T_hi[29], b.T_hi[49]);
        const size_t N = 400000;
        const double step = (hi - lo) / (double)N;
        double q = 0.0;
        for (size_t k = 0; k < N; ++k) {
            const double T = lo + ((double)k + 0.5) * step;
            q += fabs(direct_cdf(&a, T) - direct_cdf(&b, T)) * step;
        }
        CHECK_REL(w, q, 1e-7);
        CHECK_NEAR(hs_histogram_wasserstein1(&b, &a), w, 1e-12 * w);
        printf("wasserstein: offset %+.1f K: W1 = %.9f K, fine grid %.9f K\n", offsets[c], w, q);
        hs_histogram_free(&a);
        hs_histogram_free(&b);
    }
    hs_histogram empty = {0};
    CHECK(isnan(hs_histogram_wasserstein1(&empty, &empty)), "empty histograms give NaN");
}

/* (6) Options: the defaults pass; a bad bin width, reversed, empty,
 * overlapping or unsorted bands and too many bands are named. */
static void test_options(void)
{
    hs_reduce_options o;
    hs_error err;
    hs_reduce_options_default(&o);
    CHECK_OK(hs_reduce_options_check(&o, &err), err);
    CHECK(o.bin_width == 8.5 && o.threshold_offset == 50.0 && o.n_bands == 3 && isinf(o.band_hi[2]),
          "defaults");
    const double widths[] = {0.0, -8.5, NAN, INFINITY};
    for (size_t k = 0; k < 4; ++k) {
        hs_reduce_options_default(&o);
        o.bin_width = widths[k];
        CHECK(hs_reduce_options_check(&o, &err) == HS_EINPUT && strstr(err.msg, "bin_width"),
              "bin_width %g: %s", widths[k], err.msg);
    }
    struct {
        double lo1, hi1;
        const char *what;
    } bad[] = {{1000.0, 600.0, "reversed"},
               {600.0, 600.0, "empty"},
               {550.0, 1000.0, "overlapping"},
               {100.0, 300.0, "unsorted"}};
    for (size_t k = 0; k < 4; ++k) {
        hs_reduce_options_default(&o);
        o.band_lo[1] = bad[k].lo1;
        o.band_hi[1] = bad[k].hi1;
        o.band_lo[2] = 2000.0;
        const hs_status s = hs_reduce_options_check(&o, &err);
        CHECK(s == HS_EINPUT && strstr(err.msg, "band 2") && strstr(err.msg, "accepted"),
              "%s band: %s", bad[k].what, err.msg);
        if (k == 2)
            printf("options: %s\n", err.msg);
    }
    hs_reduce_options_default(&o);
    o.n_bands = HS_MAX_BANDS + 1;
    CHECK(hs_reduce_options_check(&o, &err) == HS_EINPUT, "too many bands");
    field f = field_new(4, 4, 1e-8, 430.0, 1900.0);
    hs_snapshot_view v = view_of(&f, false);
    hs_histogram h;
    hs_metrics m;
    CHECK_OK(hs_histogram_build(&h, &v, 8.5, &err), err);
    o.n_bands = 3;
    o.band_hi[0] = 300.0;
    CHECK(hs_metrics_compute(&m, &v, &h, &o, &err) == HS_EINPUT && strstr(err.msg, "band 1"),
          "metrics with a reversed band: %s", err.msg);
    hs_histogram_free(&h);

    /* two equal peaks: the bulk is the lower one's temperature */
    for (size_t k = 0; k < 16; ++k)
        f.T[k] = k % 2 ? 700.0 : 430.0;
    hs_reduce_options_default(&o);
    CHECK_OK(hs_histogram_build(&h, &v, 8.5, &err), err);
    CHECK_OK(hs_metrics_compute(&m, &v, &h, &o, &err), err);
    CHECK_NEAR(m.bulk_T, 430.0, 1e-6);
    hs_histogram_free(&h);

    /* nothing shocked: an empty histogram, NaN temperatures, no spots, nulls in JSON */
    for (size_t k = 0; k < 16; ++k)
        f.shocked[k] = 0.0;
    hs_hotspots s;
    hs_reduce_options_default(&o);
    CHECK_OK(hs_histogram_build(&h, &v, 8.5, &err), err);
    CHECK_OK(hs_metrics_compute(&m, &v, &h, &o, &err), err);
    CHECK_OK(hs_hotspots_find(&s, &v, m.threshold, &err), err);
    CHECK(h.n == 0 && isnan(m.bulk_T) && isnan(m.quantile_T[2]) && m.hot_area == 0.0 && s.n == 0,
          "empty snapshot");
    cJSON *json = hs_metrics_json(&m, &s, &o);
    CHECK(json && cJSON_IsNull(cJSON_GetObjectItem(json, "bulk_temperature_K")), "null bulk");
    cJSON_Delete(json);
    hs_hotspots_free(&s);
    hs_histogram_free(&h);
    field_free(&f);
}

/* (6b) The bulk temperature does not depend on the bins' origin: a
 * shocked matrix around 415 K (sd 8 K) with a hot tail above 465 K, binned
 * from origin 0 and from half a bin further. The bulk moves by under 1 K
 * and sits at the matrix's mode; the highest bin's centre (the estimator it
 * replaces) moves by a bin's fraction, which is what makes the test able to
 * fail. The threshold sensitivity brackets the hot area. */
static void test_bulk_origin(gsl_rng *r)
{
    const double T_mode = 415.0;
    field f = field_new(300, 200, 4e-8, T_mode, 1900.0);
    for (size_t k = 0; k < f.nx * f.ny; ++k)
        f.T[k] = gsl_rng_uniform(r) < 0.9 ? T_mode + 8.0 * gsl_ran_gaussian(r, 1.0)
                                          : 465.0 + gsl_ran_exponential(r, 80.0);
    hs_snapshot_view v = view_of(&f, false);
    hs_reduce_options o;
    hs_reduce_options_default(&o);
    hs_error err;
    hs_metrics m[2];
    for (int s = 0; s < 2; ++s) {
        hs_histogram h;
        CHECK_OK(hs_histogram_build_at(&h, &v, o.bin_width, 0.5 * s * o.bin_width, &err), err);
        const double edges = (h.T_lo[0] - 0.5 * s * o.bin_width) / o.bin_width;
        CHECK_NEAR(edges, round(edges), 1e-9); /* the edges sit at origin + k bin_width */
        CHECK_OK(hs_metrics_compute(&m[s], &v, &h, &o, &err), err);
        hs_histogram_free(&h);
    }
    const double moved = m[1].bulk_T - m[0].bulk_T, moved_bin = m[1].bulk_T_bin - m[0].bulk_T_bin;
    printf("bulk vs bin origin: %.4f -> %.4f K (moved %.2e K, h %.2f K); highest bin's centre "
           "%.2f -> %.2f K\n",
           m[0].bulk_T, m[1].bulk_T, moved, m[0].bulk_bandwidth, m[0].bulk_T_bin, m[1].bulk_T_bin);
    CHECK(fabs(moved) < 1.0, "bulk moved %g K with the bins' origin", moved);
    CHECK(fabs(moved_bin) > 1.0, "the highest bin's centre moved only %g K", moved_bin);
    CHECK_NEAR(m[0].bulk_T, T_mode, 1.0);
    CHECK(m[0].at_minus.hot_area > m[0].hot_area && m[0].hot_area > m[0].at_plus.hot_area &&
              m[0].at_minus.potency > m[0].potency && m[0].potency > m[0].at_plus.potency,
          "threshold -/+ 10 K brackets the hot area and potency");
    CHECK_NEAR(m[0].at_plus.threshold - m[0].at_minus.threshold, 2.0 * HS_THRESHOLD_DELTA, 1e-9);
    /* every cell has the same area here, so each area-weighted quantile is
     * one of the two sorted values GSL's quantile interpolates between */
    const size_t n = f.nx * f.ny;
    double *sorted = malloc(n * sizeof *sorted);
    CHECK(sorted != NULL, "out of memory");
    if (sorted) {
        memcpy(sorted, f.T, n * sizeof *sorted);
        gsl_sort(sorted, 1, n);
        for (size_t q = 0; q < HS_QUANTILES; ++q) {
            const size_t lo = (size_t)floor((double)(n - 1) * HS_QUANTILE_P[q]);
            const double gsl_q =
                gsl_stats_quantile_from_sorted_data(sorted, 1, n, HS_QUANTILE_P[q]);
            CHECK(sorted[lo] <= gsl_q && gsl_q <= sorted[lo + 1] &&
                      sorted[lo] <= m[0].quantile_T[q] && m[0].quantile_T[q] <= sorted[lo + 1],
                  "quantile %.2f: %.6f K, GSL %.6f K, bracket [%.6f, %.6f]", HS_QUANTILE_P[q],
                  m[0].quantile_T[q], gsl_q, sorted[lo], sorted[lo + 1]);
        }
        free(sorted);
    }
    field_free(&f);
}

/* (6c) The quantiles weigh each cell by its material area: a half-void
 * 400 K half of the slab holds a third of the material, so the median is
 * the 500 K half's (a count of cells would put it at 400 K). */
static void test_quantiles_weighted(void)
{
    field f = field_new(10, 10, 1e-8, 500.0, 1900.0);
    for (size_t j = 0; j < f.ny; ++j)
        for (size_t i = 0; i < 5; ++i) {
            f.T[j * f.nx + i] = 400.0;
            f.vf[j * f.nx + i] = 0.5;
        }
    hs_snapshot_view v = view_of(&f, false);
    hs_reduce_options o;
    hs_reduce_options_default(&o);
    hs_error err;
    hs_histogram h;
    hs_metrics m;
    CHECK_OK(hs_histogram_build(&h, &v, o.bin_width, &err), err);
    CHECK_OK(hs_metrics_compute(&m, &v, &h, &o, &err), err);
    const double want[HS_QUANTILES] = {400.0, 400.0, 500.0, 500.0, 500.0};
    for (size_t q = 0; q < HS_QUANTILES; ++q)
        CHECK_NEAR(m.quantile_T[q], want[q], 1e-12);
    cJSON *json = hs_metrics_json(&m, NULL, &o);
    const cJSON *qs = cJSON_GetObjectItem(json, "temperature_quantiles"),
                *T = cJSON_GetObjectItem(qs, "T_K"), *p = cJSON_GetObjectItem(qs, "p");
    CHECK(cJSON_GetArraySize(T) == HS_QUANTILES && cJSON_GetArraySize(p) == HS_QUANTILES &&
              cJSON_GetArrayItem(T, 2)->valuedouble == 500.0 &&
              cJSON_GetArrayItem(p, 2)->valuedouble == 0.5,
          "metrics.json temperature_quantiles");
    cJSON_Delete(json);
    hs_histogram_free(&h);
    field_free(&f);
}

/* (7) Timing on the paper's grid size: 750 x 1250 cells with void and a
 * hot tail. */
static void test_timing(gsl_rng *r)
{
    field f = field_new(750, 1250, 1e-8, 430.0, 1900.0);
    for (size_t k = 0; k < f.nx * f.ny; ++k) {
        const double u = gsl_rng_uniform(r);
        f.vf[k] = u < 0.15 ? 1.0 : u < 0.2 ? gsl_rng_uniform(r) : 0.0;
        f.T[k] = gsl_rng_uniform(r) < 0.1 ? 500.0 + 1000.0 * gsl_rng_uniform(r)
                                          : 430.0 + 10.0 * gsl_rng_uniform(r);
        f.shocked[k] = k < f.nx * 1000 ? 1.0 : 0.0;
    }
    hs_snapshot_view v = view_of(&f, true);
    hs_reduce_options o;
    hs_reduce_options_default(&o);
    hs_error err;
    hs_histogram h;
    hs_metrics m;
    hs_hotspots s;
    const double t0 = hs_now();
    CHECK_OK(hs_histogram_build(&h, &v, o.bin_width, &err), err);
    const double t1 = hs_now();
    CHECK_OK(hs_metrics_compute(&m, &v, &h, &o, &err), err);
    const double t2 = hs_now();
    CHECK_OK(hs_hotspots_find(&s, &v, m.threshold, &err), err);
    const double t3 = hs_now();
    printf("timing 750x1250: histogram %.1f ms, metrics %.1f ms, hot spots (labelling) %.1f ms; "
           "%zu spots, bulk %.2f K\n",
           1e3 * (t1 - t0), 1e3 * (t2 - t1), 1e3 * (t3 - t2), s.n, m.bulk_T);
    hs_hotspots_free(&s);
    hs_histogram_free(&h);
    field_free(&f);
}

int main(void)
{
    gsl_rng *r = hs_rng_new(20240611);
    test_histogram_totals(r);
    test_synthetic(false);
    test_synthetic(true);
    test_wrap_and_diagonal();
    test_labelling_vs_flood_fill(r);
    test_wasserstein(r);
    test_options();
    test_bulk_origin(r);
    test_quantiles_weighted();
    test_timing(r);
    gsl_rng_free(r);
    return check_report("reduce");
}
