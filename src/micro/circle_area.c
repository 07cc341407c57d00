/* Exact disk-rectangle intersection area.
 *
 * With the disk centred at the origin, the area is the integral over x of the
 * chord length clipped to [y0, y1]: min(y1, s) - max(y0, -s), s = sqrt(r^2-x^2).
 * On each interval between the breakpoints where s(x) = |y0| or |y1| the
 * integrand is one of y1-y0, y1+s, s-y0, 2s or 0, and the integral of s has
 * the closed form S(x) = (x s + r^2 asin(x/r)) / 2. */
#include "hotspot/circle_area.h"

#include <math.h>

static double chord_integral(double r, double x)
{
    const double c = fmin(fmax(x / r, -1.0), 1.0);
    return 0.5 * r * r * (c * sqrt(fmax(0.0, 1.0 - c * c)) + asin(c));
}

static void insert_sorted(double *pts, int *n, double v)
{
    int k = (*n)++;
    while (k > 0 && pts[k - 1] > v) {
        pts[k] = pts[k - 1];
        --k;
    }
    pts[k] = v;
}

double hs_circle_rect_area(double cx, double cy, double r, double x0, double x1, double y0,
                           double y1)
{
    if (r <= 0.0)
        return 0.0;
    const double a = fmax(x0 - cx, -r), b = fmin(x1 - cx, r);
    const double lo = y0 - cy, hi = y1 - cy;
    if (a >= b || lo >= hi || lo >= r || hi <= -r)
        return 0.0;

    double pts[6];
    int n = 0;
    insert_sorted(pts, &n, a);
    insert_sorted(pts, &n, b);
    const double ys[2] = {lo, hi};
    for (int k = 0; k < 2; ++k) {
        if (fabs(ys[k]) < r) {
            const double xb = sqrt(r * r - ys[k] * ys[k]);
            if (-xb > a && -xb < b)
                insert_sorted(pts, &n, -xb);
            if (xb > a && xb < b)
                insert_sorted(pts, &n, xb);
        }
    }

    double area = 0.0;
    for (int k = 0; k + 1 < n; ++k) {
        const double u = pts[k], v = pts[k + 1];
        if (v <= u)
            continue;
        const double m = 0.5 * (u + v);
        const double s = sqrt(fmax(0.0, r * r - m * m));
        const int top_is_arc = s<hi, bottom_is_arc = -s> lo;
        const double top = top_is_arc ? s : hi, bottom = bottom_is_arc ? -s : lo;
        if (top <= bottom)
            continue;
        const double arcs = chord_integral(r, v) - chord_integral(r, u);
        const double width = v - u;
        area += (top_is_arc ? arcs : hi * width) - (bottom_is_arc ? -arcs : lo * width);
    }
    return area;
}
