/* Packing (DESIGN §6): the spatial hash agrees with brute force; packs do
 * not overlap (brute force, periodic images included), stay inside in y,
 * meet the target porosity within one smallest pore, are deterministic for
 * a seed, and a target beyond jamming is an error, not a hang. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hotspot/packing.h"
#include "hotspot/rng.h"
#include "hotspot/spatial_hash.h"

static double min_image(double dx, double w, int periodic)
{
    if (periodic)
        dx -= w * round(dx / w);
    return dx;
}

static double brute_min_gap(const hs_pore *p, size_t n, double w, int periodic)
{
    double g = INFINITY;
    for (size_t a = 0; a < n; ++a)
        for (size_t b = a + 1; b < n; ++b) {
            const double dx = min_image(p[a].x - p[b].x, w, periodic), dy = p[a].y - p[b].y;
            g = fmin(g, hypot(dx, dy) - p[a].r - p[b].r);
        }
    return g;
}

static hs_packing pack(const hs_distribution *d, double w, double h, double phi, int periodic,
                       double gap, unsigned long seed, hs_sample_stats *ss, hs_status *status,
                       hs_error *err)
{
    gsl_rng *rng = hs_rng_new(seed);
    double *diam = NULL;
    size_t n = 0;
    hs_packing p = {0};
    *status = hs_sample_diameters(d, phi * w * h, rng, &diam, &n, ss, err);
    if (*status == HS_OK) {
        hs_pack_params pp = {w, h, periodic, gap, 20000};
        *status = hs_pack(&pp, diam, n, rng, &p, err);
    }
    free(diam);
    gsl_rng_free(rng);
    return p;
}

int main(void)
{
    hs_error err;
    /* Hash queries against brute force, sizes over three decades. */
    {
        const double w = 10.0;
        enum { M = 3000 };
        hs_pore *p = calloc(M, sizeof *p);
        gsl_rng *rng = hs_rng_new(5);
        for (size_t k = 0; k < M; ++k)
            p[k] = (hs_pore){w * gsl_rng_uniform(rng), w * gsl_rng_uniform(rng),
                             0.3 * pow(10.0, -3.0 * (double)k / M)};
        for (int periodic = 0; periodic <= 1; ++periodic) {
            hs_spatial_hash h;
            CHECK(hs_hash_init(&h, p, M, 2 * p[M - 1].r, w, periodic) == 0, "hash init");
            size_t mismatches = 0;
            for (size_t k = 0; k < M; ++k) {
                /* Query before insertion: brute force over the disks already in. */
                for (int q = 0; q < 3; ++q) {
                    const double x = w * gsl_rng_uniform(rng), y = w * gsl_rng_uniform(rng);
                    const double r = p[k].r, gap = 0.01 * gsl_rng_uniform(rng);
                    bool brute = false;
                    for (size_t o = 0; o < k && !brute; ++o) {
                        const double dx = min_image(p[o].x - x, w, periodic), dy = p[o].y - y;
                        brute = hypot(dx, dy) < p[o].r + r + gap;
                    }
                    mismatches += brute != hs_hash_overlaps(&h, x, y, r, gap);
                }
                hs_hash_insert(&h, k);
            }
            CHECK(mismatches == 0, "hash vs brute force (periodic %d): %zu mismatches", periodic,
                  mismatches);
            hs_hash_free(&h);
        }
        gsl_rng_free(rng);
        free(p);
    }

    hs_distribution d;
    CHECK_OK(hs_dist_make(&d, HS_DIST_LOGNORMAL, 71e-9, 0.688, &err), err);
    CHECK_OK(hs_dist_truncate(&d, 10e-9, 2e-6, &err), err);

    /* A 5% HNS-like pack: no overlap, inside, porosity met. */
    for (int periodic = 0; periodic <= 1; ++periodic) {
        const double w = 4e-6, h = 5e-6, gap = periodic ? 0.0 : 2e-9;
        hs_sample_stats ss;
        hs_status s;
        hs_packing p = pack(&d, w, h, 0.05, periodic, gap, 1, &ss, &s, &err);
        CHECK_OK(s, err);
        double area = 0.0;
        bool inside = true, sorted = true;
        for (size_t k = 0; k < p.n; ++k) {
            area += M_PI * p.pores[k].r * p.pores[k].r;
            inside = inside && p.pores[k].y - p.pores[k].r >= 0 && p.pores[k].y + p.pores[k].r <= h;
            if (!periodic)
                inside =
                    inside && p.pores[k].x - p.pores[k].r >= 0 && p.pores[k].x + p.pores[k].r <= w;
            sorted = sorted && (k == 0 || p.pores[k].r <= p.pores[k - 1].r);
        }
        CHECK(inside, "pores stay inside (periodic %d)", periodic);
        CHECK(sorted, "largest first");
        const double g = brute_min_gap(p.pores, p.n, w, periodic);
        CHECK(g >= gap, "brute-force min gap %.3g m >= %.3g m (periodic %d)", g, gap, periodic);
        CHECK(fabs(area - 0.05 * w * h) < ss.tolerance_area,
              "porosity error %.3g m^2 within one smallest pore %.3g m^2",
              fabs(area - 0.05 * w * h), ss.tolerance_area);
        CHECK(p.n > 50, "%zu pores", p.n);
        hs_packing again = pack(&d, w, h, 0.05, periodic, gap, 1, &ss, &s, &err);
        CHECK(again.n == p.n && memcmp(again.pores, p.pores, p.n * sizeof *p.pores) == 0,
              "same seed, same packing");
        hs_packing other = pack(&d, w, h, 0.05, periodic, gap, 2, &ss, &s, &err);
        CHECK(other.n != p.n || memcmp(other.pores, p.pores, p.n * sizeof *p.pores) != 0,
              "another seed, another packing");
        hs_packing_free(&p);
        hs_packing_free(&again);
        hs_packing_free(&other);
    }

    /* Periodic packs use the seam: some pore crosses x = 0 or x = w. */
    {
        hs_distribution mono;
        CHECK_OK(hs_dist_make(&mono, HS_DIST_MONODISPERSE, 200e-9, 0, &err), err);
        hs_sample_stats ss;
        hs_status s;
        hs_packing p = pack(&mono, 2e-6, 2e-6, 0.3, 1, 0.0, 4, &ss, &s, &err);
        CHECK_OK(s, err);
        size_t crossing = 0;
        for (size_t k = 0; k < p.n; ++k)
            crossing += p.pores[k].x < p.pores[k].r || p.pores[k].x > 2e-6 - p.pores[k].r;
        CHECK(crossing > 0, "pores cross the periodic seam");
        CHECK(brute_min_gap(p.pores, p.n, 2e-6, 1) >= 0.0, "no overlap across the seam");
        hs_packing_free(&p);

        /* Beyond the random-sequential-addition jamming limit (0.547 for equal
         * disks): a clear error. */
        hs_packing j = pack(&mono, 2e-6, 2e-6, 0.70, 1, 0.0, 4, &ss, &s, &err);
        CHECK(s == HS_EINPUT && strstr(err.msg, "jammed"), "jamming reported: %s", err.msg);
        CHECK(j.pores == NULL, "nothing returned on a jam");
    }

    /* A target under one pore is an error. */
    {
        hs_sample_stats ss;
        hs_status s;
        hs_distribution big;
        CHECK_OK(hs_dist_make(&big, HS_DIST_MONODISPERSE, 1e-6, 0, &err), err);
        pack(&big, 2e-6, 2e-6, 0.01, 1, 0.0, 4, &ss, &s, &err);
        CHECK(s == HS_EINPUT && strstr(err.msg, "smaller than one pore"), "%s", err.msg);
    }
    return check_report("packing");
}
