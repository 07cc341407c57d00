/* Exact area of the intersection of a disk with an axis-aligned rectangle:
 * the voxelizer's deposit for pores too small for the level set, and the
 * reference its level-set path is tested against. */
#ifndef HOTSPOT_CIRCLE_AREA_H
#define HOTSPOT_CIRCLE_AREA_H

/* Area of {(x, y): (x-cx)^2 + (y-cy)^2 <= r^2, x0 <= x <= x1, y0 <= y <= y1}. */
double hs_circle_rect_area(double cx, double cy, double r, double x0, double x1, double y0,
                           double y1);

#endif
