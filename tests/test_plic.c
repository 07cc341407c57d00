/* PLIC geometry against independent references: the forward area against
 * Sutherland-Hodgman clipping of the rectangle (exact, to round-off) and a
 * brute-force column sum; the inverse by the round trip area(alpha(frac));
 * additivity over split rectangles; the Youngs normal of straight lines and
 * of a circle. Random cases come from an explicit, seeded generator. */
#include <math.h>
#include <stdint.h>

#include "check.h"
#include "hotspot/plic.h"

typedef struct {
    uint64_t s;
} test_rng;

/* splitmix64 (Steele, Lea & Flood 2014): a uniform double in [0, 1). */
static double uniform(test_rng *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return (double)((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
}

static double uniform_in(test_rng *r, double a, double b)
{
    return a + (b - a) * uniform(r);
}

typedef struct {
    double nx, ny, alpha, x0, x1, y0, y1;
} plic_case;

/* A random unit normal, one time in four axis-aligned or at 45 degrees. */
static void random_normal(test_rng *r, double *nx, double *ny)
{
    const double t = uniform(r) < 0.25 ? floor(uniform_in(r, 0.0, 8.0)) * M_PI / 4.0
                                       : uniform_in(r, 0.0, 2.0 * M_PI);
    *nx = cos(t);
    *ny = sin(t);
    if (fabs(*nx) < 1e-15)
        *nx = 0.0;
    if (fabs(*ny) < 1e-15)
        *ny = 0.0;
}

/* A random rectangle and a line that crosses it (or just misses it). */
static plic_case random_case(test_rng *r)
{
    plic_case c;
    random_normal(r, &c.nx, &c.ny);
    c.x0 = uniform_in(r, -2.0, 2.0);
    c.x1 = c.x0 + uniform_in(r, 0.01, 3.0);
    c.y0 = uniform_in(r, -2.0, 2.0);
    c.y1 = c.y0 + uniform_in(r, 0.01, 3.0);
    const double xs[2] = {c.x0, c.x1}, ys[2] = {c.y0, c.y1};
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
            lo = fmin(lo, c.nx * xs[i] + c.ny * ys[j]);
            hi = fmax(hi, c.nx * xs[i] + c.ny * ys[j]);
        }
    c.alpha = uniform_in(r, lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo));
    return c;
}

/* Sutherland-Hodgman: clip the rectangle to n.x <= alpha, then the shoelace
 * area of the polygon left. */
static double clipped_area(plic_case c)
{
    const double px[4] = {c.x0, c.x1, c.x1, c.x0}, py[4] = {c.y0, c.y0, c.y1, c.y1};
    double qx[8], qy[8];
    int m = 0;
    for (int k = 0; k < 4; ++k) {
        const int l = (k + 1) % 4;
        const double dk = c.nx * px[k] + c.ny * py[k] - c.alpha;
        const double dl = c.nx * px[l] + c.ny * py[l] - c.alpha;
        if (dk <= 0.0) {
            qx[m] = px[k];
            qy[m++] = py[k];
        }
        if ((dk < 0.0 && dl > 0.0) || (dk > 0.0 && dl < 0.0)) {
            const double t = dk / (dk - dl);
            qx[m] = px[k] + t * (px[l] - px[k]);
            qy[m++] = py[k] + t * (py[l] - py[k]);
        }
    }
    double a = 0.0;
    for (int k = 0; k < m; ++k) {
        const int l = (k + 1) % m;
        a += qx[k] * qy[l] - qx[l] * qy[k];
    }
    return 0.5 * fabs(a);
}

/* Brute force: midpoint sum over n columns of the clipped column height,
 * columns across x when the line is flatter than 45 degrees, else across y
 * (the transposed case), so a kink costs O(1/n^2), not a step of O(1/n). */
static double column_area(plic_case c, int n)
{
    if (fabs(c.ny) < fabs(c.nx))
        return column_area((plic_case){c.ny, c.nx, c.alpha, c.y0, c.y1, c.x0, c.x1}, n);
    const double dx = (c.x1 - c.x0) / n;
    double a = 0.0;
    for (int i = 0; i < n; ++i) {
        const double x = c.x0 + (i + 0.5) * dx, y = (c.alpha - c.nx * x) / c.ny;
        const double lo = c.ny > 0.0 ? c.y0 : fmax(c.y0, y);
        const double hi = c.ny > 0.0 ? fmin(c.y1, y) : c.y1;
        a += fmax(0.0, hi - lo) * dx;
    }
    return a;
}

static double area_of(plic_case c)
{
    return hs_plic_area(c.nx, c.ny, c.alpha, c.x0, c.x1, c.y0, c.y1);
}

static void test_forward(test_rng *r)
{
    double worst_clip = 0.0, worst_column = 0.0;
    for (int k = 0; k < 20000; ++k) {
        const plic_case c = random_case(r);
        const double full = (c.x1 - c.x0) * (c.y1 - c.y0);
        const double a = area_of(c);
        worst_clip = fmax(worst_clip, fabs(a - clipped_area(c)) / full);
        if (k < 200)
            worst_column = fmax(worst_column, fabs(a - column_area(c, 100000)) / full);
        CHECK(a >= 0.0 && a <= full, "area %g outside [0, %g]", a, full);
    }
    printf("forward: max |area - clipped| / wh = %.2e, max |area - columns| / wh = %.2e\n",
           worst_clip, worst_column);
    CHECK(worst_clip <= 1e-12, "clipping reference %.3g", worst_clip);
    CHECK(worst_column <= 1e-8, "column reference %.3g", worst_column);

    /* a known case: the lower-left triangle of the unit square under x + y <= 1 */
    CHECK_NEAR(hs_plic_area(M_SQRT1_2, M_SQRT1_2, M_SQRT1_2, 0, 1, 0, 1), 0.5, 1e-15);
    CHECK_NEAR(hs_plic_area(1.0, 0.0, 0.25, 0, 1, 0, 2), 0.5, 0.0);
    CHECK_NEAR(hs_plic_area(0.0, -1.0, -0.5, 0, 3, 0, 1), 1.5, 0.0);
    CHECK(hs_plic_area(0.6, 0.8, 5.0, 1, 1, 0, 1) == 0.0, "empty rectangle");
}

static void test_additivity(test_rng *r)
{
    double worst = 0.0;
    for (int k = 0; k < 20000; ++k) {
        plic_case c = random_case(r);
        const double full = (c.x1 - c.x0) * (c.y1 - c.y0);
        const double whole = area_of(c);
        const double xm = uniform_in(r, c.x0, c.x1), ym = uniform_in(r, c.y0, c.y1);
        plic_case left = c, right = c, below = c, above = c;
        left.x1 = right.x0 = xm;
        below.y1 = above.y0 = ym;
        worst = fmax(worst, fabs(area_of(left) + area_of(right) - whole) / full);
        worst = fmax(worst, fabs(area_of(below) + area_of(above) - whole) / full);
    }
    printf("additivity: max |split sum - whole| / wh = %.2e\n", worst);
    CHECK(worst <= 1e-12, "additivity %.3g", worst);
}

static void test_round_trip(test_rng *r)
{
    const double fracs[] = {0.0, 1e-12, 0.3, 0.5, 1.0 - 1e-12, 1.0};
    double worst = 0.0;
    for (int k = 0; k < 4000; ++k) {
        double nx, ny;
        random_normal(r, &nx, &ny);
        if (k < 8) {
            nx = cos(k * M_PI / 4.0); /* the axis-aligned and 45-degree normals, exactly */
            ny = sin(k * M_PI / 4.0);
            nx = fabs(nx) < 1e-15 ? 0.0 : nx;
            ny = fabs(ny) < 1e-15 ? 0.0 : ny;
        }
        const double w = uniform_in(r, 0.01, 3.0), h = uniform_in(r, 0.01, 3.0);
        for (size_t i = 0; i < sizeof fracs / sizeof fracs[0]; ++i) {
            const double f = fracs[i] + (i == 2 ? 0.4 * uniform(r) : 0.0);
            const double alpha = hs_plic_alpha(nx, ny, w, h, f);
            const double a = hs_plic_area(nx, ny, alpha, 0.0, w, 0.0, h);
            worst = fmax(worst, fabs(a - f * w * h) / (w * h));
            if (f == 0.0)
                CHECK(a == 0.0, "frac 0 gives area %.3g (n = %g, %g)", a, nx, ny);
            if (f == 1.0)
                CHECK(a == w * h, "frac 1 gives area %.17g of %.17g", a, w * h);
        }
        CHECK(hs_plic_area(nx, ny, hs_plic_alpha(nx, ny, w, h, -0.5), 0, w, 0, h) == 0.0,
              "frac < 0");
        CHECK(hs_plic_area(nx, ny, hs_plic_alpha(nx, ny, w, h, 1.5), 0, w, 0, h) == w * h,
              "frac > 1");
    }
    printf("round trip: max |area(alpha(f)) - f wh| / wh = %.2e\n", worst);
    CHECK(worst <= 1e-12, "round trip %.3g", worst);

    /* a zero normal (uniform block) is all or nothing */
    CHECK(hs_plic_area(0, 0, hs_plic_alpha(0, 0, 1, 1, 0.0), 0, 1, 0, 1) == 0.0, "zero n, f 0");
    CHECK(hs_plic_area(0, 0, hs_plic_alpha(0, 0, 1, 1, 1.0), 0, 1, 0, 1) == 1.0, "zero n, f 1");
}

/* Degrees between two unit vectors. */
static double angle_between(double ax, double ay, double bx, double by)
{
    return fabs(atan2(ax * by - ay * bx, ax * bx + ay * by)) * 180.0 / M_PI;
}

/* Exact fractions of the straight line n.x = n.p on the 3 x 3 block whose
 * centre cell is [0,dx]x[0,dy], then the Youngs normal's angle error. */
static double line_error(double theta, double px, double py, double dx, double dy)
{
    const double nx = cos(theta), ny = sin(theta), alpha = nx * px + ny * py;
    double f[9];
    for (int b = 0; b < 3; ++b)
        for (int a = 0; a < 3; ++a)
            f[3 * b + a] =
                hs_plic_area(nx, ny, alpha, (a - 1) * dx, a * dx, (b - 1) * dy, b * dy) / (dx * dy);
    double mx, my;
    hs_plic_normal(f, dx, dy, &mx, &my);
    return angle_between(nx, ny, mx, my);
}

static void test_normal_line(void)
{
    const double aspect[3] = {1.0, 2.0, 0.5};
    double worst[3] = {0.0, 0.0, 0.0};
    for (int q = 0; q < 3; ++q) {
        const double dx = 0.1, dy = 0.1 / aspect[q];
        for (int deg = 0; deg < 360; ++deg)
            for (int o = -9; o <= 9; ++o) {
                /* lines across the centre cell, shifted from its centre along
                 * n by up to 0.45 of its width along n (0.5 reaches a corner) */
                const double t = deg * M_PI / 180.0, nx = cos(t), ny = sin(t);
                const double s = 0.05 * o * (fabs(nx) * dx + fabs(ny) * dy);
                const double px = 0.5 * dx + s * nx, py = 0.5 * dy + s * ny;
                worst[q] = fmax(worst[q], line_error(t, px, py, dx, dy));
            }
    }
    printf("Youngs, straight lines: max angle error %.2f deg (dx = dy), %.2f (dx = 2dy), "
           "%.2f (dx = dy/2)\n",
           worst[0], worst[1], worst[2]);
    CHECK(worst[0] <= 4.0, "square cells %.3g deg", worst[0]);
    CHECK(worst[1] <= 7.0 && worst[2] <= 7.0, "2:1 cells %.3g, %.3g deg", worst[1], worst[2]);

    /* axis-aligned and diagonal lines are reproduced exactly by symmetry */
    for (int k = 0; k < 8; ++k)
        CHECK(line_error(k * M_PI / 4.0, 0.05, 0.05, 0.1, 0.1) < 1e-10, "k = %d", k);

    const double uniform_block[9] = {0.4, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4};
    double mx, my;
    hs_plic_normal(uniform_block, 0.1, 0.1, &mx, &my);
    CHECK(mx == 0.0 && my == 0.0, "uniform block gives (%g, %g)", mx, my);
}

/* Fraction of the disk (cx, cy, r) in a cell: midpoint sum of clipped chords. */
static double disk_fraction(double cx, double cy, double rad, double x0, double x1, double y0,
                            double y1)
{
    enum { columns = 4000 };
    const double dx = (x1 - x0) / columns;
    double a = 0.0;
    for (int i = 0; i < columns; ++i) {
        const double x = x0 + (i + 0.5) * dx - cx;
        if (fabs(x) >= rad)
            continue;
        const double s = sqrt(rad * rad - x * x);
        a += fmax(0.0, fmin(y1, cy + s) - fmax(y0, cy - s)) * dx;
    }
    return a / ((x1 - x0) * (y1 - y0));
}

static void test_normal_circle(void)
{
    const double cx = 0.037, cy = -0.021, rad = 0.3, h = 0.05;
    double worst = 0.0;
    int mixed = 0;
    for (int j = -8; j < 8; ++j)
        for (int i = -8; i < 8; ++i) {
            double f[9];
            for (int b = 0; b < 3; ++b)
                for (int a = 0; a < 3; ++a)
                    f[3 * b + a] = disk_fraction(cx, cy, rad, (i + a - 1) * h, (i + a) * h,
                                                 (j + b - 1) * h, (j + b) * h);
            if (!(f[4] > 1e-9 && f[4] < 1.0 - 1e-9))
                continue;
            ++mixed;
            double nx, ny;
            hs_plic_normal(f, h, h, &nx, &ny);
            const double rx = (i + 0.5) * h - cx, ry = (j + 0.5) * h - cy, rr = hypot(rx, ry);
            const double err = angle_between(rx / rr, ry / rr, nx, ny);
            worst = fmax(worst, err);
            CHECK(err < 90.0, "cell (%d, %d): normal points into the disk", i, j);
        }
    printf("Youngs, circle r/h = %.0f: %d mixed cells, max angle to the outward radius %.2f "
           "deg\n",
           rad / h, mixed, worst);
    CHECK(mixed > 20, "%d mixed cells", mixed);
    CHECK(worst <= 6.0, "circle %.3g deg", worst);
}

int main(void)
{
    test_rng r = {20240611u};
    test_forward(&r);
    test_additivity(&r);
    test_round_trip(&r);
    test_normal_line();
    test_normal_circle();
    return check_report("plic");
}
