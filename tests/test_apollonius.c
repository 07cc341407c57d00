/* hs_apollonius_gaps against an O(n^2) brute force (minimum image when
 * periodic in x): hand-made disks with known gaps, random disjoint disks whose
 * radii span two decades, nearest neighbours across the periodic edge, a sparse
 * set that forces full periodic copies, a degenerate lattice, and overlaps
 * (pairs, random sets, contained and duplicate disks). */
#include "hotspot/adapters/apollonius.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include "check.h"

/* Knuth's MMIX LCG; the top 53 bits give a double in [0, 1). */
static uint64_t lcg_state;

static double lcg_uniform(void)
{
    lcg_state = lcg_state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(lcg_state >> 11) * 0x1.0p-53;
}

/* dx reduced to the minimum image, formed as the adapter forms it. */
static double min_image_dx(double dx, double width, int periodic_x)
{
    if (periodic_x) {
        if (dx > 0.5 * width)
            dx -= width;
        else if (dx < -0.5 * width)
            dx += width;
    }
    return dx;
}

static double pair_gap(const double *xyr, size_t i, size_t j, double width, int periodic_x)
{
    double dx = min_image_dx(xyr[3 * i] - xyr[3 * j], width, periodic_x);
    double dy = xyr[3 * i + 1] - xyr[3 * j + 1];
    return hypot(dx, dy) - (xyr[3 * i + 2] + xyr[3 * j + 2]);
}

/* Nearest other disk by surface gap; ties go to the lower index. */
static double brute(const double *xyr, size_t n, double width, int periodic_x, double *gap,
                    size_t *nearest)
{
    double min_gap = HUGE_VAL;
    for (size_t i = 0; i < n; ++i) {
        gap[i] = HUGE_VAL;
        nearest[i] = SIZE_MAX;
        for (size_t j = 0; j < n; ++j) {
            if (j == i)
                continue;
            double g = pair_gap(xyr, i, j, width, periodic_x);
            if (g < gap[i]) {
                gap[i] = g;
                nearest[i] = j;
            }
        }
        if (gap[i] < min_gap)
            min_gap = gap[i];
    }
    return min_gap;
}

/* n disjoint disks in [0, width) x [0, height), radii log-uniform in
 * [r_lo, r_hi], placed largest first by rejection; disjoint under the minimum
 * image too, so one set serves the periodic and the open case. */
static size_t random_disks(double *xyr, size_t n, double width, double height, double r_lo,
                           double r_hi, uint64_t seed)
{
    lcg_state = seed;
    double *r = malloc(n * sizeof *r);
    for (size_t i = 0; i < n; ++i)
        r[i] = r_lo * pow(r_hi / r_lo, lcg_uniform());
    for (size_t i = 1; i < n; ++i) /* insertion sort, descending */
        for (size_t k = i; k > 0 && r[k] > r[k - 1]; --k) {
            double t = r[k];
            r[k] = r[k - 1];
            r[k - 1] = t;
        }
    size_t placed = 0;
    for (size_t i = 0; i < n; ++i) {
        for (int attempt = 0; attempt < 10000; ++attempt) {
            double *d = xyr + 3 * placed;
            d[0] = width * lcg_uniform();
            d[1] = r[i] + (height - 2.0 * r[i]) * lcg_uniform();
            d[2] = r[i];
            int ok = 1;
            for (size_t j = 0; j < placed && ok; ++j)
                ok = pair_gap(xyr, placed, j, width, 1) > 0.0;
            if (ok) {
                ++placed;
                break;
            }
        }
    }
    free(r);
    return placed;
}

/* n disks that may overlap but never contain one another (minimum image):
 * none is hidden, so every gap, negative ones too, is still exact. */
static void overlapping_disks(double *xyr, size_t n, double width, double height, double r_lo,
                              double r_hi, uint64_t seed)
{
    lcg_state = seed;
    size_t placed = 0;
    while (placed < n) {
        double *d = xyr + 3 * placed;
        d[0] = width * lcg_uniform();
        d[1] = height * lcg_uniform();
        d[2] = r_lo * pow(r_hi / r_lo, lcg_uniform());
        int ok = 1;
        for (size_t j = 0; j < placed && ok; ++j) {
            double dx = min_image_dx(d[0] - xyr[3 * j], width, 1);
            ok = hypot(dx, d[1] - xyr[3 * j + 1]) > fabs(d[2] - xyr[3 * j + 2]);
        }
        placed += (size_t)ok;
    }
}

/* Run the adapter and the brute force on the same disks and compare all. */
static void compare(const char *what, const double *xyr, size_t n, double width, int periodic_x,
                    hs_apollonius_stats *st_out)
{
    double *g = malloc((n + 1) * sizeof *g), *gb = malloc((n + 1) * sizeof *gb);
    size_t *nb = malloc((n + 1) * sizeof *nb), *nbb = malloc((n + 1) * sizeof *nbb);
    hs_apollonius_stats st;
    hs_error err = {0};
    CHECK_OK(hs_apollonius_gaps(xyr, n, width, periodic_x, g, nb, &st, &err), err);
    double min_b = brute(xyr, n, width, periodic_x, gb, nbb);

    int bad = 0;
    for (size_t i = 0; i < n; ++i) {
        int same = nb[i] == nbb[i] && fabs(g[i] - gb[i]) <= 1e-12 * fabs(gb[i]);
        if (!same && bad++ < 5)
            fprintf(stderr, "%s: disk %zu: gap %.17g to %zu, brute %.17g to %zu\n", what, i, g[i],
                    nb[i], gb[i], nbb[i]);
    }
    CHECK(bad == 0, "%s: %d of %zu disks differ from brute force", what, bad, n);
    CHECK(st.n_pores == n, "%s: n_pores %zu", what, st.n_pores);
    CHECK(st.n_hidden == 0, "%s: n_hidden %zu", what, st.n_hidden);
    CHECK(fabs(st.min_gap - min_b) <= 1e-12 * fabs(min_b), "%s: min_gap %.17g, brute %.17g", what,
          st.min_gap, min_b);
    CHECK(st.min_pair[0] < st.min_pair[1] && st.min_pair[1] < n &&
              fabs(pair_gap(xyr, st.min_pair[0], st.min_pair[1], width, periodic_x) - min_b) <=
                  1e-12 * fabs(min_b),
          "%s: min_pair (%zu, %zu)", what, st.min_pair[0], st.min_pair[1]);
    /* A planar graph, or one on a cylinder, has at most 3n edges. */
    CHECK(st.n_pairs >= n - 1 && st.n_pairs <= 3 * n, "%s: n_pairs %zu for %zu disks", what,
          st.n_pairs, n);
    CHECK_NEAR(st.mean_degree, 2.0 * (double)st.n_pairs / (double)n, 1e-12);
    CHECK(periodic_x || st.n_images == 0, "%s: %zu images", what, st.n_images);
    if (st_out)
        *st_out = st;
    free(g);
    free(gb);
    free(nb);
    free(nbb);
}

static void test_hand_made(void)
{
    /* gaps: 0-1: 1, 0-2: 2.5, 1-2: 3.5, 1-3: 4, 0-3: 7, 2-3: hypot(10, 4) - 2.5 */
    const double xyr[] = {0, 0, 1, 3, 0, 1, 0, 4, 0.5, 10, 0, 2};
    double g[4];
    size_t nb[4];
    hs_apollonius_stats st;
    hs_error err = {0};
    CHECK_OK(hs_apollonius_gaps(xyr, 4, 0.0, 0, g, nb, &st, &err), err);
    const double want_g[] = {1.0, 1.0, 2.5, 4.0};
    const size_t want_nb[] = {1, 0, 0, 1};
    for (int i = 0; i < 4; ++i) {
        CHECK_NEAR(g[i], want_g[i], 1e-14);
        CHECK(nb[i] == want_nb[i], "disk %d: nearest %zu, want %zu", i, nb[i], want_nb[i]);
    }
    CHECK_NEAR(st.min_gap, 1.0, 1e-14);
    CHECK(st.min_pair[0] == 0 && st.min_pair[1] == 1, "min_pair (%zu, %zu)", st.min_pair[0],
          st.min_pair[1]);
    CHECK(st.n_pores == 4 && st.n_images == 0 && st.n_hidden == 0, "counts %zu %zu %zu", st.n_pores,
          st.n_images, st.n_hidden);
    CHECK(st.n_pairs >= 3 && st.n_pairs <= 6, "n_pairs %zu", st.n_pairs);
    compare("hand-made", xyr, 4, 0.0, 0, NULL);

    /* NULL outputs are allowed. */
    CHECK_OK(hs_apollonius_gaps(xyr, 4, 0.0, 0, NULL, NULL, &st, &err), err);
    CHECK_NEAR(st.min_gap, 1.0, 1e-14);
}

static void test_small_n(void)
{
    hs_apollonius_stats st;
    hs_error err = {0};
    CHECK_OK(hs_apollonius_gaps(NULL, 0, 0.0, 0, NULL, NULL, &st, &err), err);
    CHECK(st.n_pores == 0 && st.n_pairs == 0 && st.n_hidden == 0 && st.mean_degree == 0.0,
          "empty: %zu %zu %zu %g", st.n_pores, st.n_pairs, st.n_hidden, st.mean_degree);
    CHECK(st.min_gap == HUGE_VAL, "empty: min_gap %g", st.min_gap);

    const double one[] = {1.0, 2.0, 0.5};
    double g;
    size_t nb;
    for (int periodic = 0; periodic <= 1; ++periodic) {
        CHECK_OK(hs_apollonius_gaps(one, 1, 10.0, periodic, &g, &nb, &st, &err), err);
        CHECK(g == HUGE_VAL && nb == SIZE_MAX, "one disk (periodic %d): gap %g, nearest %zu",
              periodic, g, nb);
        CHECK(st.n_pairs == 0 && st.min_gap == HUGE_VAL && st.min_pair[0] == SIZE_MAX,
              "one disk (periodic %d): %zu pairs, min_gap %g", periodic, st.n_pairs, st.min_gap);
    }

    const double two[] = {0, 0, 1, 0, 5, 2};
    double g2[2];
    size_t nb2[2];
    CHECK_OK(hs_apollonius_gaps(two, 2, 0.0, 0, g2, nb2, &st, &err), err);
    CHECK_NEAR(g2[0], 2.0, 1e-14);
    CHECK_NEAR(g2[1], 2.0, 1e-14);
    CHECK(nb2[0] == 1 && nb2[1] == 0 && st.n_pairs == 1, "two disks: %zu %zu, %zu pairs", nb2[0],
          nb2[1], st.n_pairs);

    /* Collinear centres: a one-dimensional graph. */
    const double line[] = {0, 0, 0.5, 2, 0, 0.5, 5, 0, 0.5, 9, 0, 0.5};
    compare("collinear", line, 4, 0.0, 0, NULL);

    /* Bad input is refused, not guessed at. */
    CHECK(hs_apollonius_gaps(one, 1, 0.0, 1, &g, &nb, &st, &err) == HS_EINPUT,
          "periodic width 0 accepted");
    const double nan_disk[] = {NAN, 0, 1};
    CHECK(hs_apollonius_gaps(nan_disk, 1, 0.0, 0, &g, &nb, &st, &err) == HS_EINPUT,
          "NaN centre accepted");
    const double neg_disk[] = {0, 0, -1};
    CHECK(hs_apollonius_gaps(neg_disk, 1, 0.0, 0, &g, &nb, &st, &err) == HS_EINPUT,
          "negative radius accepted");
}

static void test_random(void)
{
    enum { N = 300 };
    static double xyr[3 * N];
    const double width = 10.0, height = 10.0;
    size_t n = random_disks(xyr, N, width, height, 0.005, 0.5, 12345);
    CHECK(n == N, "placed %zu of %d disks", n, N);
    hs_apollonius_stats st;
    compare("random open", xyr, n, width, 0, &st);
    compare("random periodic", xyr, n, width, 1, &st);
    CHECK(st.n_images > 0, "random periodic: no images");

    /* A second seed with smaller disks. */
    n = random_disks(xyr, N, width, height, 0.002, 0.2, 987654321);
    compare("random small open", xyr, n, width, 0, NULL);
    compare("random small periodic", xyr, n, width, 1, NULL);
}

static void test_periodic_edge(void)
{
    /* 0 and 1 face each other across x = 0 = 10: periodic gap 0.9 - 0.5, while
     * the open-slab nearest of 0 is 2 at 2.5 - 0.6. Inputs outside [0, 10)
     * are reduced modulo the width. */
    const double xyr[] = {10.5, 5, 0.3, -0.4, 5.1, 0.2, 3, 5, 0.3};
    double g[3];
    size_t nb[3];
    hs_apollonius_stats st;
    hs_error err = {0};
    CHECK_OK(hs_apollonius_gaps(xyr, 3, 10.0, 1, g, nb, &st, &err), err);
    double across = hypot(0.9, 0.1) - 0.5;
    CHECK_NEAR(g[0], across, 1e-12);
    CHECK_NEAR(g[1], across, 1e-12);
    CHECK_NEAR(g[2], 1.9, 1e-12);
    CHECK(nb[0] == 1 && nb[1] == 0 && nb[2] == 0, "nearest %zu %zu %zu", nb[0], nb[1], nb[2]);
    CHECK_NEAR(st.min_gap, across, 1e-12);
    CHECK(st.min_pair[0] == 0 && st.min_pair[1] == 1, "min_pair (%zu, %zu)", st.min_pair[0],
          st.min_pair[1]);
    CHECK(st.n_images > 0, "no images");

    const double reduced[] = {0.5, 5, 0.3, 9.6, 5.1, 0.2, 3, 5, 0.3};
    compare("edge periodic", reduced, 3, 10.0, 1, NULL);
    CHECK_OK(hs_apollonius_gaps(reduced, 3, 10.0, 0, g, nb, &st, &err), err);
    CHECK(nb[0] == 2 && nb[1] == 2, "open slab: nearest %zu %zu", nb[0], nb[1]);

    /* Two small disks far apart: the image band must grow well past 4 r_max. */
    const double sparse[] = {1, 0, 0.01, 9, 0.5, 0.01};
    CHECK_OK(hs_apollonius_gaps(sparse, 2, 10.0, 1, g, nb, &st, &err), err);
    CHECK_NEAR(g[0], hypot(2.0, 0.5) - 0.02, 1e-12);
    CHECK(nb[0] == 1 && nb[1] == 0, "sparse: nearest %zu %zu", nb[0], nb[1]);

    /* A tall, narrow, sparse slab: gaps exceed the width, so full copies. */
    enum { M = 20 };
    static double tall[3 * M];
    size_t m = random_disks(tall, M, 2.0, 200.0, 0.01, 0.1, 4242);
    compare("tall sparse periodic", tall, m, 2.0, 1, &st);
    CHECK(st.n_images == 2 * m, "tall sparse: %zu images for %zu disks", st.n_images, m);
}

static void test_lattice(void)
{
    /* Equal disks on an integer lattice: every gap is exactly 0.5 and many
     * tangent circles touch four disks, the degenerate case exact predicates
     * are for. Ties go to the lower index on both sides. */
    enum { S = 12 };
    static double xyr[3 * S * S];
    for (int i = 0; i < S; ++i)
        for (int j = 0; j < S; ++j) {
            double *d = xyr + 3 * (i * S + j);
            d[0] = i;
            d[1] = j;
            d[2] = 0.25;
        }
    hs_apollonius_stats st;
    compare("lattice open", xyr, S * S, (double)S, 0, &st);
    CHECK(st.min_gap == 0.5, "lattice open: min_gap %.17g", st.min_gap);
    compare("lattice periodic", xyr, S * S, (double)S, 1, &st);
    CHECK(st.min_gap == 0.5, "lattice periodic: min_gap %.17g", st.min_gap);
}

static void test_overlap(void)
{
    double g[3];
    size_t nb[3];
    hs_apollonius_stats st;
    hs_error err = {0};

    /* Overlapping pair: a negative gap, seen in min_gap. */
    const double pair[] = {0, 0, 1, 1.5, 0, 1, 5, 5, 1};
    CHECK_OK(hs_apollonius_gaps(pair, 3, 0.0, 0, g, nb, &st, &err), err);
    CHECK_NEAR(g[0], -0.5, 1e-14);
    CHECK(nb[0] == 1 && nb[1] == 0, "overlap: nearest %zu %zu", nb[0], nb[1]);
    CHECK(st.min_gap < 0.0, "overlap: min_gap %g", st.min_gap);
    CHECK(st.min_pair[0] == 0 && st.min_pair[1] == 1, "overlap: min_pair (%zu, %zu)",
          st.min_pair[0], st.min_pair[1]);

    /* An overlap across the periodic edge. */
    const double edge[] = {0.2, 0, 0.5, 9.9, 0, 0.5, 5, 0, 0.5};
    CHECK_OK(hs_apollonius_gaps(edge, 3, 10.0, 1, g, nb, &st, &err), err);
    CHECK_NEAR(st.min_gap, 0.3 - 1.0, 1e-12);
    CHECK(nb[0] == 1 && nb[1] == 0, "edge overlap: nearest %zu %zu", nb[0], nb[1]);

    /* A disk inside another is hidden, and its gap is negative. */
    const double inside[] = {0, 0, 2, 0.5, 0, 0.5, 6, 0, 1};
    CHECK_OK(hs_apollonius_gaps(inside, 3, 0.0, 0, g, nb, &st, &err), err);
    CHECK(st.n_hidden >= 1, "inside: n_hidden %zu", st.n_hidden);
    CHECK(g[1] < 0.0 && nb[1] == 0, "inside: gap %g to %zu", g[1], nb[1]);
    CHECK(g[0] < 0.0 && nb[0] == 1, "inside: container gap %g to %zu", g[0], nb[0]);
    CHECK_NEAR(g[1], 0.5 - 2.5, 1e-14);
    CHECK(st.min_gap < 0.0, "inside: min_gap %g", st.min_gap);

    /* A duplicate is hidden by its twin, at gap -2r. */
    const double twin[] = {1, 1, 0.5, 1, 1, 0.5, 4, 1, 0.5};
    CHECK_OK(hs_apollonius_gaps(twin, 3, 0.0, 0, g, nb, &st, &err), err);
    CHECK(st.n_hidden == 1, "twin: n_hidden %zu", st.n_hidden);
    CHECK_NEAR(st.min_gap, -1.0, 1e-14);
    CHECK(st.min_pair[0] == 0 && st.min_pair[1] == 1, "twin: min_pair (%zu, %zu)", st.min_pair[0],
          st.min_pair[1]);

    /* The same inside a periodic slab, with the container across the edge. */
    const double wrap[] = {9.5, 0, 2, 0.2, 0, 0.5, 5, 0, 1};
    CHECK_OK(hs_apollonius_gaps(wrap, 3, 10.0, 1, g, nb, &st, &err), err);
    CHECK(st.n_hidden == 1, "wrap inside: n_hidden %zu", st.n_hidden);
    CHECK(g[1] < 0.0 && nb[1] == 0, "wrap inside: gap %g to %zu", g[1], nb[1]);
    CHECK(st.min_gap < 0.0, "wrap inside: min_gap %g", st.min_gap);
}

static void test_random_overlap(void)
{
    enum { N = 200 };
    static double xyr[3 * N];
    overlapping_disks(xyr, N, 10.0, 10.0, 0.05, 1.0, 2024);
    hs_apollonius_stats st;
    compare("overlap open", xyr, N, 10.0, 0, &st);
    CHECK(st.min_gap < 0.0, "overlap open: min_gap %g", st.min_gap);
    compare("overlap periodic", xyr, N, 10.0, 1, &st);
    CHECK(st.min_gap < 0.0, "overlap periodic: min_gap %g", st.min_gap);
}

int main(void)
{
    test_hand_made();
    test_small_n();
    test_random();
    test_periodic_edge();
    test_lattice();
    test_overlap();
    test_random_overlap();
    return check_report("apollonius");
}
