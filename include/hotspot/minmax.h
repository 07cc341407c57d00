/* min and max as plain comparisons for the hot loops: they compile to
 * minsd/maxsd, where fmin/fmax are library calls (for their NaN rules).
 * Unlike fmin/fmax they promise nothing about NaN: a NaN second argument
 * comes back, a NaN first one does not. The guards, not these, catch NaN. */
#ifndef HOTSPOT_MINMAX_H
#define HOTSPOT_MINMAX_H

static inline double hs_min(double a, double b)
{
    return a < b ? a : b;
}

static inline double hs_max(double a, double b)
{
    return a > b ? a : b;
}

#endif
