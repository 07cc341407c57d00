/* Exact disk-rectangle areas against GSL adaptive quadrature of the clipped
 * chord length, and tilings that must sum to pi r^2. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_rng.h>
#include <math.h>

#include "check.h"
#include "hotspot/circle_area.h"

typedef struct {
    double cx, cy, r, y0, y1;
} chord_args;

/* Clipped chord length at x = cx + r sin(t), times dx/dt: the substitution
 * removes the square-root ends, leaving only kinks at the break points. */
static double clipped_chord(double t, void *p)
{
    const chord_args *a = p;
    const double s = a->r * cos(t), y = a->cy;
    const double top = fmin(a->y1, y + s), bottom = fmax(a->y0, y - s);
    return top > bottom ? (top - bottom) * a->r * cos(t) : 0.0;
}

static double reference_area(chord_args a, double x0, double x1, gsl_integration_workspace *w)
{
    const double lo = fmax(x0, a.cx - a.r), hi = fmin(x1, a.cx + a.r);
    if (!(hi > lo))
        return 0.0;
    double pts[8];
    size_t np = 0;
    pts[np++] = asin((lo - a.cx) / a.r);
    const double ys[2] = {a.y0, a.y1};
    for (int k = 0; k < 2; ++k)
        if (fabs(ys[k] - a.cy) < a.r) {
            const double h = sqrt(a.r * a.r - pow(ys[k] - a.cy, 2));
            for (int sg = -1; sg <= 1; sg += 2) {
                const double x = a.cx + sg * h;
                if (x > lo && x < hi)
                    pts[np++] = asin((x - a.cx) / a.r);
            }
        }
    pts[np++] = asin((hi - a.cx) / a.r);
    for (size_t p = 1; p < np; ++p)
        for (size_t q = p; q > 0 && pts[q - 1] > pts[q]; --q) {
            const double t = pts[q];
            pts[q] = pts[q - 1];
            pts[q - 1] = t;
        }
    gsl_function f = {clipped_chord, &a};
    double ref, abserr;
    gsl_integration_qagp(&f, pts, np, 1e-14, 1e-12, 1000, w, &ref, &abserr);
    return ref;
}

int main(void)
{
    CHECK_NEAR(hs_circle_rect_area(0, 0, 1, -2, 2, -2, 2), M_PI, 1e-14);
    CHECK_NEAR(hs_circle_rect_area(0, 0, 1, 0, 2, 0, 2), M_PI / 4, 1e-14);
    CHECK_NEAR(hs_circle_rect_area(0, 0, 1, 5, 6, 0, 1), 0.0, 0.0);
    CHECK_NEAR(hs_circle_rect_area(0, 0, 1, -0.1, 0.1, -0.1, 0.1), 0.04, 1e-15);

    gsl_set_error_handler_off();
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 7);
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
    double worst = 0.0;
    for (int t = 0; t < 2000; ++t) {
        chord_args a = {gsl_rng_uniform(rng), gsl_rng_uniform(rng), 0.05 + gsl_rng_uniform(rng), 0,
                        0};
        const double x0 = 2 * gsl_rng_uniform(rng) - 0.5, x1 = x0 + 1.5 * gsl_rng_uniform(rng);
        a.y0 = 2 * gsl_rng_uniform(rng) - 0.5;
        a.y1 = a.y0 + 1.5 * gsl_rng_uniform(rng);
        const double ref = reference_area(a, x0, x1, w);
        const double got = hs_circle_rect_area(a.cx, a.cy, a.r, x0, x1, a.y0, a.y1);
        worst = fmax(worst, fabs(got - ref));
    }
    CHECK(worst < 1e-12, "worst |exact - quadrature| = %g", worst);

    /* A tiling of cells sums to the disk area. */
    for (int t = 0; t < 20; ++t) {
        const double cx = gsl_rng_uniform(rng), cy = gsl_rng_uniform(rng);
        const double r = 0.1 + 2 * gsl_rng_uniform(rng), h = 0.13;
        double sum = 0.0;
        for (int j = -30; j < 30; ++j)
            for (int i = -30; i < 30; ++i)
                sum += hs_circle_rect_area(cx, cy, r, i * h, (i + 1) * h, j * h, (j + 1) * h);
        CHECK_NEAR(sum, M_PI * r * r, 1e-12 * r * r);
    }
    gsl_integration_workspace_free(w);
    gsl_rng_free(rng);
    return check_report("circle_area");
}
