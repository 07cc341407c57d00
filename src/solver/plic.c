/* Piecewise-linear interface calculation for one material and void: the
 * Youngs normal, the forward problem (area of a half-plane in a rectangle)
 * and its exact inverse (the line constant for a given fraction).
 *
 * Both area problems reduce to one canonical form. Reflecting the rectangle
 * so that the normal components are non-negative puts the corner where n.x is
 * least, lo, at the origin; in coordinates X = x/w, Y = y/h of the unit square
 * the material is {m1 X + m2 Y <= a} with m1 = min(|nx| w, |ny| h),
 * m2 = max(...), a = alpha - lo in [0, m1 + m2]. The volume is symmetric,
 * V(m1 + m2 - a) = 1 - V(a), so only a <= (m1 + m2) / 2 is evaluated, where it
 * is a triangle (a < m1) or a trapezoid (m1 <= a <= m2). Working in the
 * unnormalised m1, m2 (no division by m1 + m2) keeps nx = 0 or ny = 0 in the
 * trapezoid branch with no special case.
 *
 * The area is exactly 0 for alpha <= lo and exactly (x1-x0)(y1-y0) for
 * alpha >= hi (the corner where n.x is greatest), and the inverse returns lo
 * and hi, computed by the same function, for frac <= 0 and frac >= 1. A zero
 * normal (a uniform 3 x 3 block) has no interface: n.x = 0 everywhere, the
 * region is all or nothing, and the inverse rounds frac to 0 or 1 at one half.
 *
 * References:
 *   D. L. Youngs, "Time-dependent multi-material flow with large fluid
 *   distortion", in Numerical Methods for Fluid Dynamics, Morton & Baines
 *   (eds.), Academic Press (1982) 273-285.
 *   W. J. Rider and D. B. Kothe, "Reconstructing volume tracking", J. Comput.
 *   Phys. 141 (1998) 112-152 (Youngs' gradient as the mean of corner-node
 *   gradients).
 *   R. Scardovelli and S. Zaleski, "Analytical relations connecting linear
 *   interfaces and volume fractions in rectangular grids", J. Comput. Phys.
 *   164 (2000) 228-237 (SZ below; their 2-D forward and inverse relations). */
#include "hotspot/plic.h"

#include <math.h>

#include "hotspot/minmax.h"


/* The values of n.x at the corners of [x0,x1]x[y0,y1] where it is least and
 * greatest, without branching on the signs of nx, ny. The inverse and the
 * forward problem call this same function, so an alpha returned as lo or hi
 * compares exactly equal in the area. */
static inline void corner_range(double nx, double ny, double x0, double x1, double y0, double y1,
                                double *lo, double *hi)
{
    const double ax = nx * x0, bx = nx * x1, ay = ny * y0, by = ny * y1;
    *lo = hs_min(ax, bx) + hs_min(ay, by);
    *hi = hs_max(ax, bx) + hs_max(ay, by);
}

/* Fraction of the unit square under m1 X + m2 Y <= a, 0 <= m1 <= m2,
 * 0 <= a <= m1 + m2, m2 > 0. Both branch values are formed and one selected,
 * so the compiler may blend rather than jump; the guarded divisor keeps the
 * unused triangle finite when m1 = 0 (no floating-point exception). */
static inline double canonical_volume(double m1, double m2, double a)
{
    const double s = m1 + m2, d = 2.0 * m1 * m2;
    const double b = hs_min(a, s - a);                     /* SZ symmetry: V(s - a) = 1 - V(a) */
    const double triangle = b * b / (d > 0.0 ? d : 1.0); /* SZ, a < m1 */
    const double trapezoid = (b - 0.5 * m1) / m2;        /* SZ, m1 <= a <= m2 */
    const double v = b < m1 ? triangle : trapezoid;
    return a > 0.5 * s ? 1.0 - v : v;
}

/* The inverse of canonical_volume for 0 < v < 1 (SZ inverse problem): with
 * V1 = m1 / (2 m2) the volume at a = m1, a = sqrt(2 m1 m2 v) below V1 and
 * a = m2 v + m1 / 2 between V1 and 1/2; the upper half by symmetry. */
static inline double canonical_alpha(double m1, double m2, double v)
{
    const double s = m1 + m2;
    const double u = hs_min(v, 1.0 - v);
    const double triangle = sqrt(2.0 * m1 * m2 * u); /* u < V1 */
    const double trapezoid = m2 * u + 0.5 * m1;      /* V1 <= u <= 1/2 */
    const double b = 2.0 * m2 * u < m1 ? triangle : trapezoid;
    return v > 0.5 ? s - b : b;
}

void hs_plic_normal(const double f[9], double dx, double dy, double *nx, double *ny)
{
    /* Youngs' stencil: the mean of the four corner-node gradients, e.g.
     * df/dx at (i+1/2, j+1/2) = (f[i+1,j] + f[i+1,j+1] - f[i,j] - f[i,j+1]) / 2dx,
     * which sums to 1-2-1 weighted central differences (Rider & Kothe). */
    const double gx = ((f[2] + 2.0 * f[5] + f[8]) - (f[0] + 2.0 * f[3] + f[6])) / (8.0 * dx);
    const double gy = ((f[6] + 2.0 * f[7] + f[8]) - (f[0] + 2.0 * f[1] + f[2])) / (8.0 * dy);
    const double g = hypot(gx, gy);
    if (!(g >= 1e-12 / fmin(dx, dy))) {
        *nx = 0.0;
        *ny = 0.0;
        return;
    }
    *nx = -gx / g; /* n points from material (f = 1) toward void */
    *ny = -gy / g;
}

double hs_plic_alpha(double nx, double ny, double w, double h, double frac)
{
    double lo, hi;
    corner_range(nx, ny, 0.0, w, 0.0, h, &lo, &hi);
    if (!(hi > lo))
        return frac >= 0.5 ? 0.0 : -1.0; /* zero normal: {0 <= alpha} is all or nothing */
    if (frac >= 1.0)
        return hi;
    if (frac <= 0.0)
        return lo;
    const double p = fabs(nx) * w, q = fabs(ny) * h;
    return lo + canonical_alpha(hs_min(p, q), hs_max(p, q), frac);
}

double hs_plic_area(double nx, double ny, double alpha, double x0, double x1, double y0, double y1)
{
    const double w = x1 - x0, h = y1 - y0;
    if (!(w > 0.0 && h > 0.0))
        return 0.0;
    double lo, hi;
    corner_range(nx, ny, x0, x1, y0, y1, &lo, &hi);
    if (alpha >= hi)
        return w * h;
    if (alpha <= lo)
        return 0.0;
    const double p = fabs(nx) * w, q = fabs(ny) * h;
    const double m1 = hs_min(p, q), m2 = hs_max(p, q);
    const double a = hs_min(alpha - lo, m1 + m2); /* reflected so that n >= 0 */
    return canonical_volume(m1, m2, a) * w * h;
}
